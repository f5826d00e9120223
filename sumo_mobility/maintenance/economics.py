"""Discounting, NPV, BCR, EIRR and residual value of road works, as pure functions.

The programme solver (:mod:`sumo_mobility.maintenance.programme`) values every strategy of every
section with these, and a reader checks a number by hand with the same few lines, so
they take plain sequences and floats and know nothing of sections or treatments.

Conventions (the ones the World Bank's roads cost-benefit tools use, and HDM-4's):

- year 0 is the first year of the analysis period and is not discounted; a flow in year
  t is worth ``flow / (1 + r)^t`` today.  A flow "at the end of the period" of N years
  (the residual value) sits at t = N.
- NPV = PV(benefits) − PV(costs).  What is a benefit and what a cost is the caller's
  choice; the solver puts the capital (works) cost on the cost side and nets everything
  else (road-user and routine-maintenance savings, residual value) into the benefits, so
  that BCR = 1 + NPV/cost and BCR ≥ 1 exactly when NPV ≥ 0.
- EIRR is the rate at which the NPV of the net flows is zero.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.optimize import brentq

#: EIRR search bracket [fraction/yr]: −90 % to 1000 %.  Below −90 % the discount factors of a
#: 20-year flow exceed 1e20 and NPV stops meaning anything; above 1000 % a project pays back
#: within weeks and the exact rate no longer matters to a decision.
EIRR_BRACKET = (-0.9, 10.0)


def _rate(rate: float, name: str = "rate") -> float:
    if isinstance(rate, bool) or not isinstance(rate, (int, float)) or not math.isfinite(rate) \
            or rate <= -1.0:
        raise ValueError(f"{name} must be a finite number > -1 (a fraction per year), "
                         f"got {rate!r}")
    return float(rate)


def discount_factors(rate: float, years: int) -> np.ndarray:
    """(1 + r)^-t for t = 0 … years−1 [-]; ``rate`` is a fraction per year (0.08 = 8 %)."""
    r = _rate(rate)
    if isinstance(years, bool) or not isinstance(years, (int, np.integer)) or years < 0:
        raise ValueError(f"years must be an integer >= 0, got {years!r}")
    return (1.0 + r) ** -np.arange(int(years), dtype=float)


def present_value(flows: Sequence[float], rate: float) -> float:
    """Σ flows[t]·(1 + r)^-t: the value today of a yearly flow starting in year 0."""
    f = np.asarray(flows, float)
    if f.ndim != 1:
        raise ValueError(f"flows must be one-dimensional, got shape {f.shape}")
    if not np.all(np.isfinite(f)):
        raise ValueError(f"flows must be finite, got {f.tolist()!r}")
    return float(f @ discount_factors(rate, f.size))


def npv(benefits: Sequence[float], costs: Sequence[float], rate: float) -> float:
    """PV(benefits) − PV(costs), both yearly from year 0 and of the same length."""
    b, c = np.asarray(benefits, float), np.asarray(costs, float)
    if b.shape != c.shape:
        raise ValueError(f"benefits and costs must be of the same length, got {b.size} "
                         f"and {c.size}")
    return present_value(b - c, rate)


def bcr(pv_benefits: float, pv_costs: float) -> float:
    """PV(benefits) / PV(costs) [-]; +inf for benefits at no cost, NaN for neither."""
    if pv_costs > 0:
        return pv_benefits / pv_costs
    if pv_costs == 0:
        # Do-nothing: nothing spent.  inf keeps "free benefits" above any threshold, NaN keeps
        # "nothing at all" out of averages and comparisons (NaN >= 1 is False).
        return math.inf if pv_benefits > 0 else math.nan
    raise ValueError(f"pv_costs must be >= 0, got {pv_costs!r}")


def npv_per_cost(npv_value: float, cost: float) -> float:
    """NPV / cost [-], the World Bank's ranking ratio; NaN when nothing is spent.

    HDM-4 divides by the discounted capital cost, roads-cba-py by the undiscounted cost of
    the works; pass whichever your report needs (the solver passes the discounted one).
    """
    if cost > 0:
        return npv_value / cost
    if cost == 0:
        return math.nan
    raise ValueError(f"cost must be >= 0, got {cost!r}")


@dataclass(frozen=True)
class Eirr:
    """An economic internal rate of return and why it is what it is.

    rate : the discount rate at which the NPV is zero [fraction/yr]; NaN when there is none
    reason : empty for a single root; otherwise why ``rate`` is NaN, or a note (several roots)
    """

    rate: float
    reason: str = ""


def eirr(flows: Sequence[float], bracket: tuple[float, float] = EIRR_BRACKET,
         grid_points: int = 400) -> Eirr:
    """The rate r at which Σ flows[t]·(1 + r)^-t = 0, by Brent's method on a bracket.

    The NPV is scanned on a grid over ``bracket`` for sign changes; each one is solved
    with ``scipy.optimize.brentq``.  No sign change (all flows of one sign, or benefits too
    small to repay the cost at −90 %) gives NaN and the reason.  A flow with several
    sign changes can have several roots (Descartes' rule); the lowest is reported and the
    reason lists them all, since "the" EIRR is then not defined.
    """
    f = np.asarray(flows, float)
    if f.ndim != 1 or not np.all(np.isfinite(f)):
        raise ValueError(f"flows must be a finite one-dimensional sequence, got {flows!r}")
    lo, hi = (_rate(b, "bracket") for b in bracket)
    if not lo < hi:
        raise ValueError(f"bracket must be (low, high) with low < high, got {bracket!r}")
    if np.all(f == 0):
        return Eirr(math.nan, "all flows are zero")
    if np.all(f >= 0):
        return Eirr(math.nan, "no flow is negative: the NPV is > 0 at every rate")
    if np.all(f <= 0):
        return Eirr(math.nan, "no flow is positive: the NPV is < 0 at every rate")
    t = np.arange(f.size, dtype=float)

    def value(r: float) -> float:
        return float(f @ (1.0 + r) ** -t)

    # A grid dense near the usual rates (−10 … 50 %), coarser beyond.
    parts = [np.linspace(lo, hi, grid_points // 2)]
    if max(lo, -0.1) < min(hi, 0.5):  # only inside the bracket
        parts.append(np.linspace(max(lo, -0.1), min(hi, 0.5), grid_points // 2))
    grid = np.unique(np.concatenate(parts))
    v = np.array([value(r) for r in grid])
    roots = [float(r) for r, x in zip(grid, v) if x == 0.0]
    change = np.nonzero(v[:-1] * v[1:] < 0)[0]
    roots += [brentq(value, grid[i], grid[i + 1], xtol=1e-12, rtol=1e-12) for i in change]
    roots = sorted(roots)
    if not roots:
        return Eirr(math.nan, f"the NPV does not change sign between {lo:.0%} and {hi:.0%} "
                              f"(NPV {v[0]:.4g} at {lo:.0%}, {v[-1]:.4g} at {hi:.0%})")
    if len(roots) > 1:
        listed = ", ".join(f"{r:.4%}" for r in roots)
        return Eirr(roots[0], f"{len(roots)} rates give NPV = 0 ({listed}); the lowest is given")
    return Eirr(roots[0])


@dataclass(frozen=True)
class IncrementalStep:
    """One comparison of the incremental analysis.

    challenger : index of the costlier alternative
    defender : index of the alternative it is compared with (the best so far)
    delta_pv_cost : PV(cost) of challenger − defender [currency]
    delta_pv_benefit : PV(benefit) of challenger − defender [currency]
    ibcr : delta_pv_benefit / delta_pv_cost [-] (±inf for an extra benefit at no extra cost)
    accepted : the challenger became the defender (ibcr ≥ the threshold)
    """

    challenger: int
    defender: int
    delta_pv_cost: float
    delta_pv_benefit: float
    ibcr: float
    accepted: bool


def incremental_bcr(pv_costs: Sequence[float], pv_benefits: Sequence[float],
                    threshold: float = 1.0) -> tuple[int, list[IncrementalStep]]:
    """Defender–challenger incremental benefit-cost analysis of mutually exclusive options.

    The options (a section's strategies, do-nothing among them with cost and benefit 0) are
    ordered by PV cost, cheapest first (ties: the larger benefit first).  The cheapest is
    the first defender.  Each costlier option in turn challenges it: its extra benefit over
    its extra cost is the incremental BCR; at ``threshold`` or above the challenger becomes
    the defender, otherwise it is dropped.  Each extra unit of money must buy at least
    ``threshold`` of extra benefit, so with threshold 1 the last defender is the option of
    the largest NPV (B − C) – the same choice a max-NPV rule makes, reached the way the
    World Bank's roads appraisal reports justify a costlier alternative over a cheaper one.

    Returns the index of the chosen option and the comparisons made, in order.
    """
    c, b = np.asarray(pv_costs, float), np.asarray(pv_benefits, float)
    if c.shape != b.shape or c.ndim != 1 or c.size == 0:
        raise ValueError(f"pv_costs and pv_benefits must be equal, non-empty sequences, "
                         f"got {c.size} and {b.size}")
    if not (np.all(np.isfinite(c)) and np.all(np.isfinite(b))):
        raise ValueError("pv_costs and pv_benefits must be finite")
    order = sorted(range(c.size), key=lambda i: (c[i], -b[i]))
    defender, steps = order[0], []
    for ch in order[1:]:
        dc, db = c[ch] - c[defender], b[ch] - b[defender]
        if dc > 0:
            ratio = db / dc
        else:  # same cost (order puts the larger benefit first, so db <= 0)
            ratio = math.copysign(math.inf, db) if db != 0 else math.nan
        ok = bool(ratio >= threshold)
        steps.append(IncrementalStep(ch, defender, float(dc), float(db), float(ratio), ok))
        if ok:
            defender = ch
    return defender, steps


def residual_value(cost: float, service_life_yr: float, age_yr: float) -> float:
    """Straight-line remaining value of works ``age_yr`` old [currency].

    cost × max(0, 1 − age/life): the part of the works' service life not yet used, valued
    at its share of what the works cost.  The caller discounts it from the end of the
    period.
    """
    if cost < 0 or not service_life_yr > 0 or age_yr < 0:
        raise ValueError(f"residual_value needs cost >= 0, service_life_yr > 0 and age_yr >= 0, "
                         f"got {cost!r}, {service_life_yr!r}, {age_yr!r}")
    return cost * max(0.0, 1.0 - age_yr / service_life_yr)


__all__ = ["EIRR_BRACKET", "Eirr", "IncrementalStep", "bcr", "discount_factors", "eirr",
           "incremental_bcr", "npv", "npv_per_cost", "present_value", "residual_value"]
