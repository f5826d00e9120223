"""Benefit intervals of a programme's sections, by a bootstrap over the level runs' seeds.

The road-user cost curves are seed means of the level runs, and a section's benefit is a
difference between two points of its curve, so the runs' seed-to-seed noise is noise in the
benefit.  Drawing the seeds again with replacement and recomputing each section's saving
gives an interval for it; a section whose interval reaches zero is one whose benefit can't
be told from zero, and the report says so.

- **One draw for every level.**  The runs of one seed share their random demand, so a
  seed is drawn for all levels at once: pairing by seed is what makes a difference of
  levels precise, and the bootstrap keeps the pairing.
- **Only the road-user part varies.**  Routine savings and residual values don't depend on
  the runs; they are added back unchanged.
- **A section's curve is a sum.**  Its cost at one IRI is linear in its rows' quantities
  (vehicle-hours, fuel, vehicle-km, per vehicle class), and all its rows take the section's
  IRI, so the interpolation weights are shared: the section's curve is the per-class sum of
  its rows' quantities.  That gives what ``Curves.at`` and ``cost_rows`` give row by row
  (tested), at the cost of a few array operations per resample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..maintenance import economics as eco
from ..maintenance import programme as pg
from ..maintenance import road_user_cost as ruc

#: resamples of the seeds; percentile intervals of 95 % from 200 resamples are stable to
#: a few per cent of their width
N_RESAMPLES = 200
CONFIDENCE = 0.95
#: the bootstrap's own random seed: the same study gives the same intervals
RNG_SEED = 0


@dataclass(frozen=True, eq=False)
class SectionSums:
    """Each section's quantities per seed, level and vehicle class.

    q : (seeds, levels, sections, classes, QUANTITIES) [vehicle-h, l, vehicle-km per period]
    """

    seeds: tuple
    levels: np.ndarray
    sections: tuple
    classes: tuple
    q: np.ndarray

    def mean(self, draw=None) -> np.ndarray:
        """(levels, sections, classes, QUANTITIES): the mean over all seeds, or over the
        seed indices of ``draw`` (with repeats)."""
        return self.q.mean(axis=0) if draw is None else self.q[draw].mean(axis=0)


def section_sums(tables, section_edges: dict) -> SectionSums:
    """From the level runs' tables [(level, seed, energy table)] (``cost_runs.level_tables``);
    an edge and class absent from a run had no traffic there and count 0, as in
    ``road_user_cost.seed_means``."""
    seeds = tuple(sorted({s for _, s, _ in tables}))
    levels = np.array(sorted({float(lv) for lv, _, _ in tables}))
    sections = tuple(section_edges)
    owner = {str(e): i for i, sid in enumerate(sections) for e in section_edges[sid]}
    classes = tuple(sorted({c for _, _, t in tables for c in t["vehicle_class"].unique()}))
    q = np.zeros((len(seeds), len(levels), len(sections), len(classes), len(ruc.QUANTITIES)))
    seen = np.zeros((len(seeds), len(levels)), bool)
    for level, seed, table in tables:
        i, j = seeds.index(seed), int(np.searchsorted(levels, float(level)))
        seen[i, j] = True
        t = table[table["edge_id"].astype(str).isin(owner)]
        sec = t["edge_id"].astype(str).map(owner).to_numpy()
        cls = t["vehicle_class"].map(classes.index).to_numpy()
        for k, name in enumerate(ruc.QUANTITIES):
            np.add.at(q[i, j, :, :, k], (sec, cls), t[name].to_numpy(float))
    if not seen.all():
        raise ruc.RoadUserCostError("the level runs lack a (level, seed) pair: every level "
                                    "needs every seed for a paired bootstrap")
    return SectionSums(seeds, levels, sections, classes, q)


def cost_at(m: np.ndarray, levels: np.ndarray, classes: tuple, iri: np.ndarray,
            unit: ruc.UnitCosts) -> np.ndarray:
    """Road-user cost per period of one section at each IRI of ``iri`` [currency], from its
    quantities ``m`` (..., levels, classes, QUANTITIES): ``road_user_cost.sums_cost``."""
    return ruc.sums_cost(levels, classes, m, iri, unit)


def _tested(a: pg.Appraisal, chosen: int) -> int:
    """The strategy whose benefit is tested: the chosen one, or for a section left alone
    its best alternative (highest NPV), which is what an agency asks about next."""
    if chosen > 0 or len(a.strategies) == 1:
        return chosen
    return 1 + int(np.argmax(a.npv[1:]))


def intervals(result: pg.ProgrammeResult, sums: SectionSums, unit: ruc.UnitCosts,
              discount_rate: float, traffic_growth_per_yr: float, periods_per_year: float,
              n: int = N_RESAMPLES, seed: int = RNG_SEED) -> pd.DataFrame:
    """Per section: the tested strategy (chosen, or the best alternative of a section left
    alone), its PV road-user saving, PV benefit and NPV [currency] with the bootstrap's
    intervals, and whether the benefit can be told from zero.

    That test is on the road-user saving, the part the runs measure: a residual value
    (works late in the period keep most of their cost as residual) or a routine saving
    doesn't make the roads' users better off, so it can't make a benefit "significant"."""
    rng = np.random.default_rng(seed)
    ns = len(sums.seeds)
    draws = rng.integers(0, ns, size=(n, ns))
    boot = np.stack([sums.mean(d) for d in draws])  # (n, levels, sections, classes, Q)
    lo_q, hi_q = 100 * (1 - CONFIDENCE) / 2, 100 * (1 + CONFIDENCE) / 2
    rows = []
    for a, r in zip(result.appraisals, result.sections):
        k0 = a.strategies.index(r.strategy)
        k = _tested(a, k0)
        row = {"section_id": a.section.section_id, "strategy_tested": a.strategies[k].name,
               "chosen": k == k0, "n_seeds": ns}
        if k == 0:
            rows.append(row | {"pv_benefit": 0.0, "note": "no strategy with works"})
            continue
        years = a.iri.shape[1]
        factor = (periods_per_year * (1.0 + traffic_growth_per_yr) ** np.arange(years)
                  * eco.discount_factors(discount_rate, years))
        s = sums.sections.index(a.section.section_id)
        saving = ((cost_at(boot[:, :, s], sums.levels, sums.classes, a.iri[0], unit)
                   - cost_at(boot[:, :, s], sums.levels, sums.classes, a.iri[k], unit))
                  @ factor)
        # what the curves' own road-user saving is in the appraisal; the rest (routine,
        # residual) doesn't depend on the runs
        fixed = float(a.pv_benefit[k]) - float(
            (a.road_user[0] - a.road_user[k]) @ eco.discount_factors(discount_rate, years))
        low, high = (np.percentile(saving, [lo_q, hi_q]) if ns > 1 else (math.nan,) * 2)
        cost = float(a.pv_capital[k])
        row |= {"pv_benefit": float(a.pv_benefit[k]),
                "pv_road_user_saving": float(a.pv_benefit[k]) - fixed,
                "pv_road_user_saving_low": float(low), "pv_road_user_saving_high": float(high),
                "pv_benefit_low": fixed + float(low), "pv_benefit_high": fixed + float(high),
                "npv_low": fixed + float(low) - cost, "npv_high": fixed + float(high) - cost,
                "benefit_distinguishable": bool(ns > 1 and low > 0),
                "note": "" if ns > 1 else "one seed: no interval"}
        rows.append(row)
    return pd.DataFrame(rows)


__all__ = ["CONFIDENCE", "N_RESAMPLES", "RNG_SEED", "SectionSums", "cost_at", "intervals",
           "section_sums"]
