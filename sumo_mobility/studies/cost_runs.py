"""Road-user cost curves from batch runs, and their check against direct runs.

:mod:`sumo_mobility.maintenance.road_user_cost` costs any network state from curves drawn through a
few uniform IRI levels, on the assumption that an edge's vehicle-hours, fuel and
vehicle-km depend on its own IRI and not on its neighbours' (roughness slows a vehicle on
the edge it drives; queues spilling back from a slowed edge break that).  This module makes
the level runs and checks the assumption: it simulates chosen network states directly, with
the same seeds, and reports the gap between their simulated cost and the curves' prediction.

Output folder (the user's)::

    levels/     the batch of every edge at each IRI level × seeds
    states/     the batch of the states checked, × the same seeds

Both go through :func:`sumo_mobility.studies.batch.run_batch`, so a study interrupted mid-way
resumes without re-running its finished runs.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..maintenance.road_user_cost import (
    COST_COLUMNS,
    Curves,
    RoadUserCostError,
    UnitCosts,
    build_curves,
    check_levels,
    check_state,
    cost_rows,
    cost_state,
    seed_means,
)
from ..scenario import scenario_file as scn
from ..scenario import sweep as swp
from . import batch, prioritize

DEFAULT_LEVELS = (1.0, 2.0, 3.0, 4.0, 6.0)
#: a gap between simulated and predicted cost above this share is flagged
GAP_FLAG = 0.10
ENERGY_FILE = "energy_by_edge.csv"
LEVEL_KEY, SEED_KEY, OVERRIDE_KEY = "iri.uniform_m_per_km", "sumo.seed", "iri.override"


class CostRunsError(RoadUserCostError):
    """A study of road-user costs that can't run: its folder, its base, its runs."""


@dataclass(frozen=True)
class Check:
    """One network state: simulated against predicted road-user cost [currency].

    gap : (predicted - simulated) / simulated [-]
    simulated_sd : the simulated cost's standard deviation across seeds (the noise the
        gap is to be read against)
    flagged : |gap| > the threshold
    clamped_edges : edges whose IRI lay outside the curves' levels
    simulated_by_seed : ((seed, simulated cost), ...)
    """

    state: str
    simulated: float
    predicted: float
    gap: float
    simulated_sd: float
    n_seeds: int
    flagged: bool
    clamped_edges: tuple = ()
    simulated_by_seed: tuple = ()


@dataclass(frozen=True, eq=False)
class Study:
    """The curves, the checks, both batches, and what the check read: {state: [(seed,
    energy table)]} and {state: {edge: IRI}} (every edge)."""

    curves: Curves
    checks: tuple
    level_batch: batch.BatchResult
    state_batch: batch.BatchResult | None
    tables: dict = None
    states: dict = None


# -- the base and its folder ---------------------------------------------------------------

def network_iri(base) -> pd.Series:
    """The IRI a run of ``base`` drives on, by edge id (the network's every edge)."""
    _, iri = prioritize.scenario_iri(scn.load(base))
    return iri


def _check_base(base: Path, set_values) -> None:
    s = scn.load(base, tuple(set_values))
    if s.vehicle.preset != "physical":
        raise CostRunsError(f"{base}: vehicle.preset is {s.vehicle.preset!r}; road-user "
                            f"cost curves need the physical mode (its {ENERGY_FILE})")
    if s.iri_override:
        raise CostRunsError(f"{base}: sets iri.override (edges {[k for k, _ in s.iri_override][:5]}"
                            f"), which would win over the uniform IRI levels; remove it")


def _check_folder(folder: Path, base: Path) -> bool:
    """Whether ``folder`` holds runs to resume (complete or failed); a folder of another
    base's runs is an error naming both."""
    plan = folder / "plan.json"
    if plan.is_file():
        bases = {r.get("base") for r in json.loads(plan.read_text()).get("runs", [])}
        other = sorted(b for b in bases if b and Path(b).resolve() != base)
        if other:
            raise CostRunsError(f"{folder}: holds the runs of another base scenario "
                                f"({other[0]}), not {base}; give another folder")
    return any(d.is_dir() and any(d.iterdir()) for d in (folder / "runs", folder / "failed"))


def _run(raw: dict, folder: Path, base: Path, jobs, scheduler,
         progress: bool = False) -> batch.BatchResult:
    resume = _check_folder(folder, base)
    folder.mkdir(parents=True, exist_ok=True)
    sw = swp.from_dict(raw, folder / "sweep.toml")
    res = batch.run_batch(sw, folder, jobs=jobs, scheduler=scheduler, resume=resume,
                          progress=progress)
    if not res.complete:
        bad = res.manifest[res.manifest["status"] != "ok"]
        first = bad.iloc[0]
        raise CostRunsError(f"{folder}: {len(bad)} of {len(res.manifest)} runs did not complete "
                            f"(first: {first['run_id']}: {first.get('error', '')}); run it "
                            f"again to resume")
    return res


def _table(folder: Path, run_id: str) -> pd.DataFrame:
    path = folder / "runs" / run_id / ENERGY_FILE
    if not path.is_file():
        raise CostRunsError(f"{path}: missing; the run was not in the physical mode")
    return pd.read_csv(path)


# -- the level runs and the curves ----------------------------------------------------------

def run_levels(base, out, levels=DEFAULT_LEVELS, seeds=(1, 2), set_values=(), jobs=None,
               scheduler=None, progress: bool = False) -> tuple[batch.BatchResult, Curves]:
    """Every edge at each IRI level × seeds into ``out``; the curves from their seed means."""
    base = Path(base).resolve()
    levels, seeds = check_levels(levels), _check_seeds(seeds)
    _check_base(base, set_values)
    raw = {"name": "ruc_levels", "base": str(base), "set": dict(set_values),
           "grid": {LEVEL_KEY: list(levels), SEED_KEY: list(seeds)}}
    res = _run(raw, Path(out), base, jobs, scheduler, progress)
    return res, build_curves(seed_means(level_tables(res)), tuple(network_iri(base).index))


def level_tables(res: batch.BatchResult) -> list:
    """[(level, seed, energy table)] of a level batch's runs (what the curves average)."""
    return [(row[LEVEL_KEY], row[SEED_KEY], _table(res.out_dir, row["run_id"]))
            for _, row in res.manifest.iterrows()]


def _check_seeds(seeds) -> tuple:
    items = list(seeds) if isinstance(seeds, (list, tuple, range)) else None
    if not items or any(isinstance(s, bool) or not isinstance(s, int) for s in items) \
            or len(set(items)) != len(items):
        raise CostRunsError(f"seeds must be a non-empty list of distinct integers, got {seeds!r}")
    return tuple(items)


# -- the check ---------------------------------------------------------------------------

def full_states(base, states: dict) -> dict:
    """Each state ({edge: IRI}, some edges) completed with the base's IRI on the others;
    an edge not in the network or an IRI outside 0..20 is an error naming them."""
    if not isinstance(states, dict) or not states:
        raise CostRunsError(f"states must be a non-empty {{name: {{edge: IRI}}}}, got {states!r}")
    today = network_iri(base)
    out = {}
    for name, state in states.items():
        given = check_state(state, today.index, f"state {name!r}")
        out[str(name)] = {**{k: float(v) for k, v in today.items()}, **given}
    return out


def run_states(base, out, states: dict, seeds=(1, 2), set_values=(), jobs=None,
               scheduler=None, progress: bool = False) -> tuple[batch.BatchResult, dict]:
    """Each state simulated directly (``iri.override`` on every edge) × seeds; returns the
    batch and {state: [(seed, energy table), ...]}."""
    base = Path(base).resolve()
    seeds = _check_seeds(seeds)
    _check_base(base, set_values)
    full = full_states(base, states)
    # states with the same IRI everywhere (a programme without works in year 0 and today)
    # are one scenario: simulated once, and each name gets its runs
    alias, first = {}, {}
    for n, st in full.items():
        alias[n] = first.setdefault(json.dumps(st, sort_keys=True), n)
    raw = {"name": "ruc_states", "base": str(base), "set": dict(set_values),
           "grid": {SEED_KEY: list(seeds)},
           "variants": [{"name": n, "set": {OVERRIDE_KEY: st}} for n, st in full.items()
                        if alias[n] == n]}
    res = _run(raw, Path(out), base, jobs, scheduler, progress)
    tables = {n: [] for n in full if alias[n] == n}
    for _, row in res.manifest.iterrows():
        tables[row["variant"]].append((row[SEED_KEY], _table(res.out_dir, row["run_id"])))
    return res, {n: tables[alias[n]] for n in full}


def simulated_cost(table: pd.DataFrame, state: dict, unit: UnitCosts) -> float:
    """A run's road-user cost with the same unit costs as the prediction, each edge at
    the state's IRI."""
    rows = table.assign(iri_m_per_km=table["edge_id"].map(state).astype(float))
    return float(cost_rows(rows, unit)["cost"].sum())


def check(curves: Curves, tables: dict, states: dict, unit: UnitCosts,
          threshold: float = GAP_FLAG) -> tuple:
    """Per state: the seed mean of the simulated cost, the curves' prediction, the gap,
    flagged above ``threshold``."""
    out = []
    for name, runs in tables.items():
        by_seed = tuple((seed, simulated_cost(t, states[name], unit)) for seed, t in runs)
        sims = np.array([c for _, c in by_seed])
        pred = cost_state(curves, states[name], unit, f"state {name!r}")
        sim = float(sims.mean())
        gap = (pred.total - sim) / sim if sim > 0 else float("nan")
        out.append(Check(name, sim, pred.total, gap,
                         float(sims.std(ddof=1)) if len(sims) > 1 else float("nan"),
                         len(sims), bool(not abs(gap) <= threshold), pred.clamped_edges,
                         by_seed))
    return tuple(out)


def study(base, out, states: dict, levels=DEFAULT_LEVELS, seeds=(1, 2), set_values=(),
          unit: UnitCosts | None = None, jobs=None, scheduler=None,
          threshold: float = GAP_FLAG) -> Study:
    """The curves (``out/levels``) and their check on ``states`` (``out/states``)."""
    unit = unit or UnitCosts()
    levels_res, curves = run_levels(base, Path(out) / "levels", levels, seeds, set_values,
                                    jobs, scheduler)
    states_res, tables = run_states(base, Path(out) / "states", states, seeds, set_values,
                                    jobs, scheduler)
    full = full_states(base, states)
    return Study(curves, check(curves, tables, full, unit, threshold), levels_res, states_res,
                 tables, full)


def checks_table(checks) -> pd.DataFrame:
    return pd.DataFrame([{"state": c.state, "simulated": c.simulated, "predicted": c.predicted,
                          "gap_percent": 100.0 * c.gap,
                          "simulated_sd_percent": 100.0 * c.simulated_sd / c.simulated,
                          "seeds": c.n_seeds, "flagged": c.flagged,
                          "clamped_edges": len(c.clamped_edges)} for c in checks])


def components_table(curves: Curves, tables: dict, states: dict,
                     unit: UnitCosts) -> pd.DataFrame:
    """Per state and cost component (time, fuel, repair, tyre and the total), the simulated
    seed mean and the prediction: where a gap comes from."""
    rows = []
    for name, runs in tables.items():
        sim = sum(cost_rows(t.assign(iri_m_per_km=t["edge_id"].map(states[name])), unit)[
            list(COST_COLUMNS)].sum() for _, t in runs) / len(runs)
        with warnings.catch_warnings():  # check() has warned about clamping already
            warnings.simplefilter("ignore")
            pred = cost_state(curves, states[name], unit).rows[list(COST_COLUMNS)].sum()
        for comp in COST_COLUMNS:
            rows.append({"state": name, "component": comp, "simulated": float(sim[comp]),
                         "predicted": float(pred[comp])})
    return pd.DataFrame(rows)


def changes_table(checks, reference: str | None = None,
                  threshold: float = GAP_FLAG) -> pd.DataFrame:
    """Each state's change of cost from ``reference`` (default: the first state), simulated
    and predicted: the benefits a programme is judged by are such differences, and a small
    gap on totals can still be a large one on them.  ``gap_percent`` is (predicted -
    simulated) / |simulated| of the change."""
    checks = list(checks)
    if not checks:
        raise CostRunsError("no checks to compare")
    names = [c.state for c in checks]
    ref_name = names[0] if reference is None else reference
    if ref_name not in names:
        raise CostRunsError(f"reference state {ref_name!r} is not among the checks {names}")
    ref = checks[names.index(ref_name)]
    rows = []
    for c in checks:
        if c.state == ref_name:
            continue
        sim, pred = c.simulated - ref.simulated, c.predicted - ref.predicted
        mine, theirs = dict(c.simulated_by_seed), dict(ref.simulated_by_seed)
        paired = np.array([mine[k] - theirs[k] for k in mine if k in theirs])
        se = float(paired.std(ddof=1) / np.sqrt(len(paired))) if len(paired) > 1 \
            else float("nan")
        gap = (pred - sim) / abs(sim) if sim else float("nan")
        rows.append({"state": c.state, "reference": ref_name, "simulated_change": sim,
                     "simulated_se": se, "predicted_change": pred, "gap_percent": 100.0 * gap,
                     "flagged": bool(not abs(gap) <= threshold)})
    return pd.DataFrame(rows, columns=["state", "reference", "simulated_change",
                                       "simulated_se", "predicted_change", "gap_percent",
                                       "flagged"])


__all__ = ["DEFAULT_LEVELS", "GAP_FLAG", "CostRunsError", "Check", "Study", "network_iri",
           "run_levels", "full_states", "run_states", "simulated_cost", "check", "study",
           "checks_table", "changes_table", "components_table"]
