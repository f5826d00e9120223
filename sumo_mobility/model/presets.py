"""Named parameter sets fitted by ``sumo-mobility paper`` and shipped with the package.

``presets.json`` is written by ``sumo-mobility paper --write-presets``; a test
refits from the paper's tables and checks that it still matches.
"""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

from .params import VEHICLE_CLASSES, ModelParams, PhysicalParams

PRESETS_FILE = "presets.json"
#: The physical mode's preset family: the class follows each vType's vClass.
PHYSICAL = "physical"
#: The physical mode with the class named: ``physical_car``, ``physical_heavy_truck``, …
PHYSICAL_CLASSES = {f"{PHYSICAL}_{c}": c for c in VEHICLE_CLASSES}


@lru_cache(maxsize=1)
def _raw() -> dict:
    return json.loads(resources.files(__package__).joinpath(PRESETS_FILE).read_text())


def names() -> list[str]:
    """The paper's readings fitted to its tables (``paper``, ``settling47``, ``distance``)."""
    return sorted(_raw()["presets"])


def all_names() -> list[str]:
    """Every preset a scenario may name: the paper's readings and the physical family."""
    return names() + [PHYSICAL] + sorted(PHYSICAL_CLASSES)


def is_physical(name: str) -> bool:
    return name == PHYSICAL or name in PHYSICAL_CLASSES


def get(name: str, vehicle_class: str | None = None, **overrides):
    """The preset ``name`` with optional flat overrides (``mass_kg=1200``).

    A paper reading gives a :class:`ModelParams`; the physical family a
    :class:`PhysicalParams` of ``vehicle_class`` (``physical_<class>`` names it;
    plain ``physical`` takes it from the argument, by default a car).
    """
    if is_physical(name):
        from .vehicle_classes import physical_defaults
        cls = PHYSICAL_CLASSES.get(name) or vehicle_class or "car"
        p: ModelParams | PhysicalParams = physical_defaults(cls)
        return p.with_values(**overrides) if overrides else p
    presets = _raw()["presets"]
    if name not in presets:
        raise ValueError(f"unknown vehicle preset {name!r}; known: {all_names()}")
    p = ModelParams.from_flat(presets[name]["params"])
    return p.with_values(**overrides) if overrides else p


def to_json(calibration) -> str:
    """The presets file for a :class:`~sumo_mobility.paper.calibration.Calibration`."""
    out = {"fit_on": calibration.fit_on, "static_gain_N_per_N": calibration.static_gain,
           "presets": {}}
    for r in calibration.readings:
        if r.rms_log_error_diagonal is None:
            continue  # a reading that cannot reproduce the table is not offered as a vehicle
        out["presets"][r.name] = {"description": r.description, "params": r.params.flat(),
                                  "rms_log_error_diagonal": r.rms_log_error_diagonal,
                                  "rms_log_error_full": r.rms_log_error_full}
    return json.dumps(out, indent=2, sort_keys=True) + "\n"
