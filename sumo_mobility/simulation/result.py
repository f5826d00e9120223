"""What a run gives back: typed, with units, before any file is written from it."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import pandas as pd

from ..scenario import Scenario


@dataclass
class RunStats(Mapping):
    """A run's counts, timings and the options it ran with (``run_stats.json``).

    It reads as a mapping too (``stats["departed"]``), as the plain dict of 0.1 did.
    """

    scenario: str  #: the scenario's name
    seed: int  #: the seed SUMO ran with (the config's, if the scenario sets none)
    step_length_s: float  #: simulation step [s]
    controller: bool  #: whether the controller drove (False: plain SUMO)
    departed: int = 0  #: vehicles inserted [-]
    arrived: int = 0  #: vehicles that reached their destination [-]
    collisions: int = 0  #: collisions SUMO reported, summed over steps [-]
    teleports: int = 0  #: teleports SUMO started [-]
    max_running: int = 0  #: most vehicles running at once [-]
    steps: int = 0  #: simulation steps made [-]
    commands_sent: int = 0  #: setSpeed and setSpeedFactor calls sent [-]
    start_s: float | None = None  #: wall time to start SUMO (load network and demand) [s]
    wall_s: float | None = None  #: wall time of the whole run [s]
    #: the SUMO command line; the run's own files relative to the run folder, its inputs
    #: relative to the scenario file's folder (else ``~/...``): see ``paths.portable_path``
    sumo_command: list | None = None
    #: every option SUMO reports for the run (the config's, ours and RECORDED_OPTIONS),
    #: paths as in ``sumo_command``
    sumo_options: dict | None = None
    versions: dict | None = None  #: the packages that made the result, and SUMO's own
    sumo_warnings: int | None = None  #: warning lines in SUMO's log (None: no log)
    running_at_end: int | None = None  #: vehicles still running when the run ended [-]
    #: departures by who drove them: "sumo", "paper", "physical" [-]
    driven_by: dict | None = None
    iri_reference_m_per_km: float | None = None  #: the good road's IRI [m/km]

    def as_dict(self) -> dict[str, Any]:
        """The statistics as written to ``run_stats.json`` (unset timings left out)."""
        return {f.name: getattr(self, f.name) for f in fields(self)
                if getattr(self, f.name) is not None or f.name == "sumo_warnings"}

    def __getitem__(self, key: str) -> Any:
        out = self.as_dict()
        return out[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self.as_dict())

    def __len__(self) -> int:
        return len(self.as_dict())


@dataclass
class RunResult:
    """The tables and statistics of one run.

    The tables are pandas DataFrames first; the CSV files in ``out_dir`` are written from
    them.  Column units are in the column names (``_s``, ``_m_s``, ``_m_per_km``, ...).
    """

    scenario: Scenario  #: the scenario that ran
    #: one row per corridor traversal: vehicle, type, corridor, entry and exit [s],
    #: travel time [s], mean speed [m/s], mean IRI of the corridor [m/km], and whether it was
    #: cut short (teleport, arrival, end of run); columns: corridors.TRAVEL_TIME_COLUMNS
    travel_times: pd.DataFrame
    #: per corridor: count and travel-time statistics (mean, median, p85, p95 [s]) of the
    #: complete traversals, with the vehicles routed along it
    corridor_summary: pd.DataFrame
    stats: RunStats  #: counts, timings, options and versions
    out_dir: Path | None = None  #: the run folder (None: nothing written)
    #: each file written, by name: travel_times, corridor_summary, stats, every table, rerun
    files: dict[str, Path] = field(default_factory=dict)
    #: more tables by name: corridor_summary_by_type; energy_by_edge (physical mode:
    #: vehicle-km, vehicle-h, wheel and roughness energy [MJ], fuel [l] per edge and class);
    #: trips_by_type and fuel_by_edge (with output.trips)
    tables: dict[str, pd.DataFrame] = field(default_factory=dict)


@dataclass(frozen=True)
class StepCommands:
    """What the controller sent SUMO in one step.

    speed : vehicle id → speed commanded with ``setSpeed`` [m/s] (the paper's readings)
    speed_factor : vehicle id → speed factor sent with ``setSpeedFactor`` [-] (physical mode)
    """

    speed: dict[str, float]
    speed_factor: dict[str, float]
