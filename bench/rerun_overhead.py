"""Cost of Rerun logging at its default settings: the controller with logging off and on.

Run: python bench/rerun_overhead.py [--repeats 3]

Same method as controller_overhead.py (fresh process per measurement, the same
warmed-up grid of about 1,000 running vehicles, interleaved repeats, fastest counts);
logging saves a .rrd (vehicles every step, 50 vehicle series), whose size is printed.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from controller_overhead import SIZES, measure  # noqa: E402

TARGET = 0.15


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args(argv)
    from gridgen import make_grid
    size = 1000
    junctions, vph, warm, k = SIZES[size]
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "grid"
        make_grid(d, junctions=junctions, vehicles_per_hour=vph, end_s=warm + k + 10)
        runs = {"ours": [], "ours_rerun": []}
        for _ in range(args.repeats):
            for m in runs:
                runs[m].append(measure(m, size, d))
    best = {m: min(v, key=lambda x: x["wall_s"]) for m, v in runs.items()}
    off, on = (best[m]["wall_s"] / best[m]["steps"] * 1e3 for m in ("ours", "ours_rerun"))
    added = on / off - 1.0
    mb = best["ours_rerun"]["rrd_bytes"] / 1e6
    print(f"~{best['ours']['mean_running']:.0f} vehicles running, {k} steps: logging off "
          f"{off:.2f} ms/step, on {on:.2f} ms/step; .rrd {mb:.1f} MB for {k} steps "
          f"({mb / k * 1e3:.0f} kB per step)")
    print(f"TARGET rerun_logging_added: measured {added:.3f}, target <= {TARGET}, "
          f"{'met' if added <= TARGET else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
