"""The simulation layer: one libsumo run of a Scenario, and the only importer of libsumo.

- :mod:`.session`: :class:`Session` (start, step, close) and :func:`run`;
- :mod:`.controller`: the controller's step, stage by stage, as the paper's block diagram;
- :mod:`.fleet`: per-vehicle state, one row per running vehicle;
- :mod:`.net_arrays`: the network as arrays by edge, built from one parse per run;
- :mod:`.corridors`: corridor traversals, travel times and their summary;
- :mod:`.sumo_command`: the SUMO command line of a run;
- :mod:`.run_folder`: a run's folder, written atomically;
- :mod:`.outputs`, :mod:`.trips`: the run's tables and SUMO's own outputs read back;
- :mod:`.rerun_log`, :mod:`.gui`: Rerun recordings and sumo-gui;
- :mod:`.lockfile`: one run (or batch) per folder at a time.
"""

from .session import (  # noqa: F401
    GuiOptions,
    Observer,
    RunResult,
    Session,
    SimulationError,
    StepCommands,
    min_free_bytes,
    run,
)
