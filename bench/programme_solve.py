"""How long the exact programme solver takes on a network-sized instance (issue 14a).

Run: python bench/programme_solve.py [--repeats 5] [--seed 14] [--time-limit 60]
                                    [--budget-share 0.5] [--max-poor-share 0.49]

A seeded synthetic instance: 200 sections × 4 strategies (do-nothing and one of each
catalogue treatment, in a year drawn from those where it makes the section smoother)
× 15 years, with seeded synthetic road-user cost curves (no simulation), yearly budgets
at 50 % of what the unconstrained optimum would spend on average (they bind), carry-over,
a condition target (at most 49 % of lane-km poor in every year; it binds in the later
years, see the printed shares) and 40 conflicting pairs of near neighbours (within 8
places) whose strategies of BCR >= 1 have works years in common.  The two shares are
options: a tighter target makes HiGHS branch more.

Each repeat builds the model afresh (appraisal, enumeration of rows, HiGHS) and times the
whole ``programme.solve`` call; next to it, in the same repeat, the LP relaxation of the
same instance (``build_model`` + ``milp`` without integrality), so the MILP/LP ratio is a
figure that a loaded machine shifts less than the seconds.  Ends with the TARGET line; a
median under the target with a repeat above it is reported as missed.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import milp

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from sumo_mobility.maintenance import programme as pg  # noqa: E402

TARGET_S = 10.0  # issue 14: 200 sections × 4 strategies × 15 years in at most 10 s
N_SECTIONS, N_STRATEGIES, N_YEARS = 200, 4, 15
BUDGET_SHARE = 0.50  # of the unconstrained optimum's mean yearly spend
MAX_POOR_SHARE = 0.49
N_CONFLICTS = 40

#: Synthetic catalogue: unit costs [currency/m²] of a plausible order, from no source.
CATALOGUE = (pg.Treatment("reseal", 6.0, 1.8, 7.0),
             pg.Treatment("overlay", 22.0, 1.3, 12.0),
             pg.Treatment("reconstruct", 75.0, 1.0, 25.0))


def synthetic_ruc(coef: dict):
    """Seeded synthetic road-user cost per section: vkm·(a + b·IRI + c·max(IRI − 2.5, 0)²)."""
    def cost(section, year, iri):
        vkm, a, b, c = coef[section.section_id]
        return vkm * (a + b * iri + c * max(iri - 2.5, 0.0) ** 2)
    return cost


def instance(seed: int, budget_by_yr=None, max_poor_share=None) -> pg.Programme:
    rng = np.random.default_rng(seed)
    sections, strategies, coef = [], {}, {}
    for i in range(N_SECTIONS):
        lanes = int(rng.choice([2, 4], p=[0.7, 0.3]))
        s = pg.Section(f"S{i:03d}", float(rng.uniform(300, 3000)), 3.5 * lanes, lanes,
                       float(rng.uniform(0.9, 3.2)), float(rng.uniform(0.02, 0.06)))
        sections.append(s)
        options, _ = pg.enumerate_strategies(s, CATALOGUE, N_YEARS)
        by_treatment = {}
        for st in options[1:]:
            by_treatment.setdefault(st.works[0][1].name, []).append(st)
        picks = [g[int(rng.integers(len(g)))] for g in by_treatment.values()]
        rest = [st for st in options[1:] if st not in picks]
        while len(picks) < N_STRATEGIES - 1:  # a treatment never smoother: another year
            picks.append(rest.pop(int(rng.integers(len(rest)))))
        strategies[s.section_id] = [options[0]] + picks
        vkm = float(np.exp(rng.uniform(np.log(300), np.log(30_000)))) * 365 * s.length_m / 1000
        coef[s.section_id] = (vkm, float(rng.uniform(0.25, 0.35)), float(rng.uniform(0.001, 0.005)),
                              float(rng.uniform(0.0, 0.003)))
    p = pg.Programme(sections, CATALOGUE, N_YEARS, discount_rate=0.08,
                     budget_by_yr=budget_by_yr, carry_over=True, traffic_growth_per_yr=0.03,
                     routine_cost_per_lane_km_yr=lambda iri: 500.0 + 150.0 * iri,
                     max_poor_share=max_poor_share, road_user_cost=synthetic_ruc(coef),
                     strategies=strategies)
    # Conflicts between near neighbours whose eligible strategies (BCR >= 1) have works years
    # in common: other pairs could never clash and would add no row.
    years = {a.section.section_id: {int(y) for k in range(1, len(a.strategies)) if a.bcr[k] >= 1
                                    for y in np.nonzero(a.works[k])[0]}
             for a in pg.appraise_all(p)}
    ids = [s.section_id for s in sections]
    near = [(a, b) for i, a in enumerate(ids) for b in ids[i + 1:i + 9] if years[a] & years[b]]
    conflicts = [near[i] for i in sorted(rng.choice(len(near), N_CONFLICTS, replace=False))]
    return pg.Programme(**{**vars(p), "conflicts": conflicts})


def calibrated(seed: int, time_limit: float, budget_share: float, max_poor_share: float):
    """A maker of the instance with budgets at ``budget_share`` of the unconstrained
    optimum's mean yearly spend, the NPV without targets and the yearly budget."""
    free = pg.solve(instance(seed), time_limit_s=time_limit)
    yearly = budget_share * sum(free.spend_by_yr) / N_YEARS
    budgets = {t: yearly for t in range(N_YEARS)}
    untargeted = pg.solve(instance(seed, budgets), time_limit_s=time_limit)
    return (lambda: instance(seed, budgets, max_poor_share)), free.npv, untargeted.npv, yearly


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--seed", type=int, default=14)
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--budget-share", type=float, default=BUDGET_SHARE)
    ap.add_argument("--max-poor-share", type=float, default=MAX_POOR_SHARE)
    args = ap.parse_args(argv)
    make, free_npv, budget_npv, yearly = calibrated(args.seed, args.time_limit,
                                                    args.budget_share, args.max_poor_share)
    try:
        pg.solve(make(), time_limit_s=args.time_limit)  # warm-up, and the instance is feasible
    except pg.ProgrammeError as e:
        print(f"this instance has no programme: {e}")
        print(f"TARGET programme_solve_200x4x15: measured nan s, target <= {TARGET_S:g} s, missed")
        return 1
    load_before = os.getloadavg()
    milp_s, lp_s, results = [], [], []
    for i in range(args.repeats):
        p = make()
        t0 = time.perf_counter()
        r = pg.solve(p, time_limit_s=args.time_limit)
        milp_s.append(time.perf_counter() - t0)
        results.append(r)
        p = make()
        t0 = time.perf_counter()
        m = pg.build_model(p)
        lp = milp(**m.milp_args(relax=True), options={"time_limit": args.time_limit})
        lp_s.append(time.perf_counter() - t0)
        print(f"repeat {i + 1}: solve {milp_s[-1]:.3f} s (HiGHS {r.solve_time_s:.3f} s, build "
              f"{r.build_time_s:.3f} s), {r.status}, gap {r.mip_gap:.2e}; LP relaxation "
              f"{lp_s[-1]:.3f} s ({lp.message})", flush=True)
    load_after = os.getloadavg()
    r = results[-1]
    lp_bound = -lp.fun * m.npv_scale
    med, lo, hi = statistics.median(milp_s), min(milp_s), max(milp_s)
    lp_med = statistics.median(lp_s)
    print(f"\ninstance: {N_SECTIONS} sections x {N_STRATEGIES} strategies x {N_YEARS} years, "
          f"seed {args.seed}; {len(m.columns)} binaries after min_bcr (of {r.n_strategies}), "
          f"{m.n_carry} carry-over variables, {len(m.rows)} rows "
          f"({sum(x.startswith('conflict') for x in m.rows)} conflict rows)")
    print(f"budget {yearly:,.0f} a year ({args.budget_share:.0%} of the unconstrained optimum's "
          f"mean spend), carried over; spend/available by year: "
          + " ".join(f"{u:.0%}" for u in r.budget_use_by_yr))
    print(f"they bind: NPV without budgets {free_npv:,.0f}, with budgets {budget_npv:,.0f}, "
          f"with the target too {r.npv:,.0f}")
    print(f"poor share by year, target <= {args.max_poor_share:.0%}: "
          + " ".join(f"{x:.1%}" for x in r.poor_share_by_yr)
          + f"  (do-nothing: {min(r.poor_share_do_nothing_by_yr):.0%}.."
          f"{max(r.poor_share_do_nothing_by_yr):.0%})")
    print(f"NPV {r.npv:,.0f} (LP bound {lp_bound:,.0f}, {r.npv / lp_bound:.4f} of it), BCR "
          f"{r.bcr:.2f}, EIRR {r.eirr:.1%}; status {r.status}, gap {r.mip_gap:.2e}")
    print(f"solve wall time over {args.repeats} repeats: median {med:.3f} s, spread "
          f"{lo:.3f}..{hi:.3f} s; LP relaxation median {lp_med:.3f} s; MILP/LP ratio "
          f"{med / lp_med:.2f}")
    print(f"load average (1, 5, 15 min): before {', '.join(f'{x:.2f}' for x in load_before)}; "
          f"after {', '.join(f'{x:.2f}' for x in load_after)}; {os.cpu_count()} CPUs")
    ok = hi <= TARGET_S and all(x.status == "optimal" for x in results)
    print(f"TARGET programme_solve_200x4x15: measured {med:.3f} s, target <= {TARGET_S:g} s, "
          f"{'met' if ok else 'missed'}")
    return 0 if math.isfinite(med) else 1


if __name__ == "__main__":
    sys.exit(main())
