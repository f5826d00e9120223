"""How long the 200-section synthetic study's solve takes, on its own level runs (issue 14,
point 8): the appraisal (road-user costs from the curves, per section and IRI) and HiGHS.

Run the study first (its level runs are reused, nothing is simulated here):
    sumo-mobility programme scenarios/programme_synthetic_grid.toml \\
        --out out/programme_synthetic_grid
    python bench/programme_synthetic_solve.py [OUT]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from sumo_mobility.studies import cost_runs as cr
from sumo_mobility.studies import programme_study as ps

ROOT = Path(__file__).resolve().parent.parent
STUDY = ROOT / "scenarios" / "programme_synthetic_grid.toml"


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0]) if argv else ROOT / "out" / "programme_synthetic_grid"
    st = ps.load(STUDY)
    lv, curves = cr.run_levels(st.base, out / "levels", st.levels, st.seeds, st.base_set)
    t = time.perf_counter()
    r = ps.solve(st, ps.programme_of(st, curves))
    print(f"{len(st.sections)} sections, {st.period_yr} years; level runs made now: {lv.ran}")
    print(f"solve() {time.perf_counter() - t:.1f} s wall: enumeration, appraisal and model "
          f"{r.build_time_s:.1f} s, HiGHS {r.solve_time_s:.2f} s; {r.n_strategies} strategies,"
          f" {r.n_eligible} with BCR >= {st.min_bcr:g}; {r.status}, NPV {r.npv:,.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
