"""The simulation layer: one libsumo run of a Scenario, and the only importer of libsumo.

- :mod:`.session`: :class:`Session`, one live simulation (start, step, close);
- :mod:`.controller`: the controller's step, stage by stage, as the paper's block diagram;
- :mod:`.fleet`: per-vehicle state, one row per running vehicle;
- :mod:`.net_arrays`: the network as arrays by edge, built from one parse per run;
- :mod:`.corridors`: corridor traversals, travel times and their summary;
- :mod:`.sumo_command`: the SUMO command line of a run;
- :mod:`.run_folder`: :func:`run`, one run into its folder, atomically;
- :mod:`.result`, :mod:`.outputs`: the typed result and the files written from it;
- :mod:`.trips`: SUMO's own trip outputs read back;
- :mod:`.rerun_log`, :mod:`.gui`: Rerun recordings and sumo-gui;
- :mod:`.paths`: paths as outputs and recordings show them (never absolute);
- :mod:`.lockfile`: one run (or batch) per folder at a time;
- :mod:`.runner`: ``sumo_mobility.run``, a scenario path or object in, a result out.
"""

from .errors import SimulationError  # noqa: F401
from .result import RunResult, RunStats, StepCommands  # noqa: F401
from .run_folder import FAILED_FILE, OWN_FILE, min_free_bytes, run  # noqa: F401
from .session import GuiOptions, Observer, Session  # noqa: F401
