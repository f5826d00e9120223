"""Road-user cost curves of the urban corridor and their check against direct runs.

Run: python bench/ruc_check.py [--out out/ruc_check] [--seeds 1 2 3 4] [--end-s 4200]

The corridor's every edge at IRI 1, 2, 3, 4, 6 and 8 m/km × seeds, the full hour of
demand and its drain (``sumo.end_s`` 4200, the scenario's own), through the batch runner
into ``--out/levels``; the curves from the seed means.  Then three network states simulated
directly with the same seeds (``--out/states``):

- ``today``: the corridor's IRI as shipped (1.5 .. 5.9 m/km);
- ``year10``: grown 10 years without treatment at the LTPP-fitted flexible rate
  0.0294/yr (docs/deterioration.md), IRI·exp(0.0294·10), i.e. ×1.34 (up to 7.9 m/km);
- ``year10_main_st_treated``: year 10, with Main St blocks 1-4 (E1..E4, W1..W4) back to
  1.0 m/km and the rest as in year 10: the mixed state the separability is least sure of.

Prints the curves' summary (the network per class at each uniform level) and per state the
simulated and predicted road-user cost, their gap and the flag (|gap| > 10 %).  Run it again
with the same ``--out`` and it resumes: finished runs are not run again.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from sumo_mobility.maintenance import deterioration as det  # noqa: E402
from sumo_mobility.maintenance.road_user_cost import UnitCosts  # noqa: E402
from sumo_mobility.studies import cost_runs as cr  # noqa: E402

BASE = REPO / "scenarios" / "urban_corridor.toml"
LEVELS = (1.0, 2.0, 3.0, 4.0, 6.0, 8.0)
RATE_PER_YR = 0.0294  # the flexible LTPP fit's m0 (docs/deterioration.md)
MAIN_ST = ("E1", "E2", "E3", "E4", "W1", "W2", "W3", "W4")


def states(years: float = 10.0) -> dict:
    today = cr.network_iri(BASE)
    grown = det.predict(det.ProgressionParams(rate_per_yr=RATE_PER_YR), today.to_numpy(),
                        years)
    later = {e: round(float(v), 3) for e, v in zip(today.index, grown)}
    return {"today": today.to_dict(), f"year{years:g}": later,
            f"year{years:g}_main_st_treated": {**later, **{e: 1.0 for e in MAIN_ST}}}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=REPO / "out" / "ruc_check")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4])
    ap.add_argument("--levels", type=float, nargs="+", default=list(LEVELS))
    ap.add_argument("--end-s", type=float, default=None,
                    help="sumo.end_s (default: the scenario's own, 4200 s)")
    ap.add_argument("--jobs", type=int, default=None)
    args = ap.parse_args(argv)
    set_values = (("sumo.end_s", args.end_s),) if args.end_s else ()
    unit = UnitCosts()
    t0 = time.perf_counter()
    st = cr.study(BASE, args.out, states(), args.levels, args.seeds, set_values, unit,
                  jobs=args.jobs)
    took = time.perf_counter() - t0
    pd.set_option("display.width", 140)
    print(f"curves: {BASE.name}, levels {list(st.curves.levels_m_per_km)} m/km x seeds "
          f"{args.seeds}, {len(st.curves.keys)} edge-class rows; {st.level_batch.ran} runs "
          f"now, {st.level_batch.skipped} resumed")
    print(st.curves.summary(unit).round(3).to_string(index=False))
    print(f"\ncheck: {st.state_batch.ran} runs now, {st.state_batch.skipped} resumed; "
          f"costs in {unit.currency} for the simulated period")
    print(cr.checks_table(st.checks).round(3).to_string(index=False))
    for c in st.checks:
        print(f"GAP {c.state}: simulated {c.simulated:.2f}, predicted {c.predicted:.2f}, "
              f"gap {100 * c.gap:+.2f} % (seed sd {100 * c.simulated_sd / c.simulated:.2f} %)"
              f"{'  FLAGGED' if c.flagged else ''}")
    print("\nchange from today (what a programme's benefits are made of):")
    print(cr.changes_table(st.checks).round(3).to_string(index=False))
    comp = cr.components_table(st.curves, st.tables, st.states, unit)
    wide = comp.pivot_table(index="component", columns="state",
                            values=["simulated", "predicted"], sort=False)
    first = st.checks[0].state
    change = pd.DataFrame({(how, s): wide[(how, s)] - wide[(how, first)]
                           for how in ("simulated", "predicted")
                           for s in [c.state for c in st.checks[1:]]})
    print(f"\nchange from {first} by component:")
    print(change.round(2).to_string())
    print(f"took {took:.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
