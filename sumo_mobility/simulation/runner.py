"""Running a scenario from Python: ``sumo_mobility.run(...)`` returns the tables."""

from __future__ import annotations

from pathlib import Path

from ..scenario import scenario_file as scn


def resolve(scenario, set_values=(), plain: bool = False) -> scn.Scenario:
    """A :class:`Scenario` from a path or a Scenario, with ``key=value`` changes applied."""
    if isinstance(scenario, scn.Scenario):
        s = scenario
        if set_values:
            raise scn.ScenarioError("set_values apply to scenario files; use "
                                    "scenario.with_changes() on a Scenario")
    else:
        pairs = scn.parse_set(set_values) if set_values and isinstance(
            next(iter(set_values)), str) else list(set_values)
        s = scn.load(scenario, pairs)
    return scn.with_changes(s, controller=False) if plain else s


def default_out_dir(s: scn.Scenario) -> Path:
    return s.output_dir if s.output_dir is not None else Path("out") / s.name


def run(scenario, out=None, *, set_values=(), plain: bool = False, progress: bool = False):
    """Run a scenario (a path or a :class:`Scenario`); return a ``RunResult``.

    ``result.travel_times`` and ``result.corridor_summary`` are pandas DataFrames; the
    same tables are written as CSV to ``out`` (default ``out/<scenario name>``).
    """
    from .run_folder import run as run_scenario
    s = resolve(scenario, set_values, plain)
    return run_scenario(s, Path(out) if out is not None else default_out_dir(s),
                          progress=progress)
