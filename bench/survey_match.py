"""Survey matching at city scale: `sumo-mobility iri from-points` on a generated city grid.

Run: python bench/survey_match.py                        (100,000 and 1,000,000 points)
     python bench/survey_match.py --repeats 5 --tree /path/to/other/checkout --sizes 100000

The grid is netgenerate's 60 × 60 junctions, 100 m apart, at its defaults (14,160 edges:
every street both ways, one lane each, turnarounds included); the survey points are spread
uniformly over it (x/y in the network's coordinates, IRI 1-6 m/km, seed 15), as a CSV.
Each measurement is the whole command in a fresh process: the imports, reading the survey,
parsing the network, matching, and writing the network's copy with the IRI.  Wall time by
perf_counter around the process, peak memory as the child's own maximum resident set
(``os.wait4``'s rusage).

The repeats are interleaved (100,000 points, then 1,000,000, then again), so that drifts in
the machine's load hit both; every figure is the median of the repeats, printed with its
spread (min–max) and the 1-minute load average over the runs.  The 100,000-point case has
the targets (≤ 10 s, ≤ 400 MB: issue 15); the million-point case is for the record.
``--tree`` runs another checkout's code instead (its package on PYTHONPATH), e.g. the one
before the index, to measure the "before".
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from gridgen import netgenerate_binary  # noqa: E402

GRID_JUNCTIONS = 60
GRID_EDGE_M = 100.0
SIZES = (100_000, 1_000_000)
TARGET_SIZE = 100_000
TARGET_TIME_S = 10.0
TARGET_RSS_MB = 400.0


def make_grid(d: Path) -> Path:
    net = d / "grid.net.xml"
    subprocess.run([netgenerate_binary(), "--grid", f"--grid.number={GRID_JUNCTIONS}",
                    f"--grid.length={GRID_EDGE_M}", "--seed=1",
                    "-o", str(net)], check=True, capture_output=True)
    return net


def make_points(d: Path, n: int) -> Path:
    """``n`` points spread uniformly over the grid's area, with IRI 1-6 m/km."""
    rng = np.random.default_rng(15)
    side = (GRID_JUNCTIONS - 1) * GRID_EDGE_M
    path = d / f"points_{n}.csv"
    pd.DataFrame({"x": rng.uniform(0, side, n).round(2), "y": rng.uniform(0, side, n).round(2),
                  "iri_m_per_km": rng.uniform(1, 6, n).round(3)}).to_csv(path, index=False)
    return path


def run_once(net: Path, points: Path, out: Path, tree: str | None) -> dict:
    """The command in a fresh process: wall time [s], peak RSS [MB], what it printed."""
    env = dict(os.environ)
    if tree:
        env["PYTHONPATH"] = os.pathsep.join([tree, env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    cmd = [sys.executable, "-m", "sumo_mobility.cli", "iri", "from-points", str(net),
           str(points), "-o", str(out)]
    load0 = os.getloadavg()[0]
    t0 = time.perf_counter()
    # cwd away from the checkout: `python -m` puts the cwd first on sys.path, before --tree
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env,
                            cwd=out.parent)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    stdout, stderr = proc.stdout.read().decode(), proc.stderr.read().decode()
    proc.stdout.close()
    proc.stderr.close()
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {proc.returncode}:\n{stderr[-3000:]}")
    return {"wall_s": wall, "rss_mb": usage.ru_maxrss / 1024,  # Linux: KiB
            "load": max(load0, os.getloadavg()[0]), "said": stdout.splitlines()[0]}


def spread(xs, fmt="{:.2f}") -> str:
    return f"[{fmt.format(min(xs))}–{fmt.format(max(xs))}]"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--sizes", type=int, nargs="+", default=list(SIZES))
    ap.add_argument("--tree", help="run this checkout's sumo_mobility instead (PYTHONPATH)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="survey_match_") as tmp:
        d = Path(tmp)
        net = make_grid(d)
        edges = sum(1 for line in open(net) if "<edge " in line and 'function="' not in line)
        points = {n: make_points(d, n) for n in args.sizes}
        print(f"grid: netgenerate {GRID_JUNCTIONS} x {GRID_JUNCTIONS}, {GRID_EDGE_M:g} m, "
              f"{edges:,} edges, {net.stat().st_size / 2**20:.1f} MiB; code: "
              f"{args.tree or 'this checkout'}; {os.cpu_count()} cores")
        runs = {n: [] for n in args.sizes}
        for _ in range(args.repeats):
            for n in args.sizes:
                runs[n].append(run_once(net, points[n], d / "out.net.xml", args.tree))
    print(f"\n{args.repeats} interleaved fresh-process repeats; medians [min–max]")
    for n, rs in runs.items():
        wall, rss = [r["wall_s"] for r in rs], [r["rss_mb"] for r in rs]
        print(f"{n:>9,} points: {statistics.median(wall):6.2f} s {spread(wall)}, peak RSS "
              f"{statistics.median(rss):6.1f} MB {spread(rss, '{:.1f}')}, load "
              f"{spread([r['load'] for r in rs])}")
        print(f"           {rs[0]['said'].split(': ', 1)[1]}")
    if TARGET_SIZE in runs:
        t = statistics.median(r["wall_s"] for r in runs[TARGET_SIZE])
        m = statistics.median(r["rss_mb"] for r in runs[TARGET_SIZE])
        print(f"TARGET survey_match_time: measured {t:.2f} s, target {TARGET_TIME_S:g} s, "
              f"{'met' if t <= TARGET_TIME_S else 'missed'}")
        print(f"TARGET survey_match_rss: measured {m:.0f} MB, target {TARGET_RSS_MB:g} MB, "
              f"{'met' if m <= TARGET_RSS_MB else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
