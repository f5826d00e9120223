"""The model layer: pure numpy and scipy, no SUMO and no I/O, tested in milliseconds.

- :mod:`.params`: frozen parameter dataclasses, unit-suffixed, validated;
- :mod:`.driveline`: the paper's chain, governor → engine → gear train → differential → wheel;
- :mod:`.mobility`: eq. 13 with the IRI as damping (the paper's readings);
- :mod:`.stepper`: the exact batched step of that linear system;
- :mod:`.driver`: the pedal a driver presses toward a desired speed;
- :mod:`.response`: step responses and the paper's measures (distance, times);
- :mod:`.roadload`, :mod:`.physical`, :mod:`.vehicle_classes`: the physical mode;
- :mod:`.presets`: named parameter sets (``presets.json``).
"""
