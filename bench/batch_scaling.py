"""Batch scaling: the same 8 runs on 1 and on 2 processes, in one invocation.

Run: python bench/batch_scaling.py [--end-s 900] [--repeats 1]

Each run is the urban corridor (scenarios/urban_corridor.toml) for --end-s simulated
seconds with its own seed, in a process of its own, as `sumo-mobility batch` runs it.
The 1-process and 2-process batches alternate (--repeats times each); the fastest of
each counts.  Also printed: each run's start-up cost in its worker process (Python
imports and reading the scenario, then SUMO loading the network and demand).
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

TARGET = 1.7
RUNS = 8


def make_sweep(d: Path, end_s: float) -> Path:
    base = (HERE.parent / "scenarios" / "urban_corridor.toml").as_posix()
    seeds = ", ".join(str(i) for i in range(1, RUNS + 1))
    p = d / "scaling.toml"
    p.write_text(f'name = "scaling"\nbase = "{base}"\n[set]\n"sumo.end_s" = {end_s}\n'
                 f'[grid]\n"sumo.seed" = [{seeds}]\n')
    return p


def measure(sweep: Path, jobs: int) -> dict:
    from sumo_mobility.studies import batch
    out = Path(tempfile.mkdtemp(prefix=f"scaling{jobs}_"))
    t0 = time.perf_counter()
    r = batch.run_batch(sweep, out, jobs=jobs)
    wall = time.perf_counter() - t0
    if not r.complete:
        raise RuntimeError(f"runs failed:\n{r.manifest[['run_id', 'status', 'error']]}")
    m = r.manifest
    shutil.rmtree(out)
    return {"wall_s": wall, "startup_s": m["startup_s"].tolist(),
            "run_s": m["duration_s"].tolist()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--end-s", type=float, default=900.0)
    ap.add_argument("--repeats", type=int, default=1)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        sweep = make_sweep(Path(tmp), args.end_s)
        res = {1: [], 2: []}
        for _ in range(args.repeats):
            for jobs in (1, 2):
                res[jobs].append(measure(sweep, jobs))
    best = {j: min(v, key=lambda x: x["wall_s"]) for j, v in res.items()}
    for j in (1, 2):
        b = best[j]
        print(f"{RUNS} runs on {j} process(es): {b['wall_s']:.1f} s wall; per run "
              f"{sum(b['run_s']) / RUNS:.2f} s, of which start-up "
              f"{sum(b['startup_s']) / RUNS:.2f} s (min {min(b['startup_s']):.2f}, "
              f"max {max(b['startup_s']):.2f})")
    speedup = best[1]["wall_s"] / best[2]["wall_s"]
    print(f"TARGET batch_speedup_2_processes: measured {speedup:.2f}, target >= {TARGET}, "
          f"{'met' if speedup >= TARGET else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
