"""Batch start-up and scaling: a sweep of short runs on 1 and on 2 processes.

Run: python bench/batch_scaling.py [--runs 200] [--end-s 200] [--repeats 5]
                                   [--spawn-runs 10] [--scenario scenarios/paper_track.toml]
                                   [--compare /path/to/other/checkout]

The sweep is --runs runs of the paper track (scenarios/paper_track.toml, --end-s simulated
seconds, seeds 1..N), each run in a process of its own as ``sumo-mobility batch`` runs it:
forked from the batch's fork server.  Each repeat is a batch in a fresh Python process
(``--child``), and the repeats are interleaved: 1 process, 2 processes, then the spawn path
(``fork_server=False``: a fresh Python process per run, as before the fork server and as on
Dask) with --spawn-runs runs on 1 process, in an order that rotates from repeat to repeat.

Printed per configuration: the median over the repeats (and the [min-max] spread) of

- each batch's median start-up per run: from the run's dispatch (the batch handing it to a
  process) to its first ``simulationStep``, the run's process (or fork), its imports, the
  scenario, the Session and SUMO loading network and demand included;
- runs per second: runs / the batch's wall time (the fork server's own start-up, once per
  batch, included);
- the fork server's start-up (its imports, once per batch);
- the CPU time per run of all the batch's processes (batch, fork server, runs): the work,
  whatever else the machine does;
- the machine's 1-minute load average before and after each batch.

``--compare TREE`` also runs the 1- and 2-process batches with another checkout's package,
interleaved with this one's in every repeat, and prints them beside, with the ratio of
runs per second now/before paired by repeat (no target).  Last, the cost of a fork of a
process that holds what the fork server imports (the fork, and the fork with the child's
exit and its reaping; medians of 20), which every run pays.

A target missed within the spread is reported as missed, so each ``TARGET`` line gives the
worst repeat: ``startup_per_run`` the largest of the batches' median start-ups (1 and 2
processes), ``speedup_2_processes`` the smallest of the repeats' (runs/s on 2) / (runs/s
on 1), the two batches of one repeat being neighbours in time (their order alternating from
repeat to repeat).  The medians are printed above them.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

STARTUP_TARGET = 0.15  # s per run
SPEEDUP_TARGET = 1.8


def make_sweep(d: Path, scenario: Path, runs: int, end_s: float) -> Path:
    seeds = ", ".join(str(i) for i in range(1, runs + 1))
    p = d / "scaling.toml"
    p.write_text(f'name = "scaling"\nbase = "{scenario.as_posix()}"\n[set]\n'
                 f'"sumo.end_s" = {end_s}\n[grid]\n"sumo.seed" = [{seeds}]\n')
    return p


def child(args) -> int:
    """One batch, in this fresh process: prints its figures as one JSON line."""
    if args.tree:  # another checkout's package (its fork server gets it by PYTHONPATH)
        sys.path.insert(0, args.tree)
    from sumo_mobility.studies import batch
    with tempfile.TemporaryDirectory(prefix="scaling_") as tmp:
        sweep = make_sweep(Path(tmp), Path(args.scenario).resolve(), args.runs, args.end_s)
        load0 = os.getloadavg()[0]
        cpu0 = _cpu()
        t0 = time.perf_counter()
        r = batch.run_batch(sweep, Path(tmp) / "out", jobs=args.jobs,
                            fork_server=args.mode == "fork")
        wall = time.perf_counter() - t0
        cpu = _cpu() - cpu0
        load1 = os.getloadavg()[0]
        if not r.complete:
            print(r.manifest[["run_id", "status", "error"]].to_string(), file=sys.stderr)
            return 1
        m = r.manifest
        print(json.dumps({"wall_s": wall, "runs": len(m),
                          "startup_s": m["startup_s"].tolist(),
                          "run_s": m["duration_s"].tolist(),
                          "server_s": r.fork_server_s, "load": [load0, load1],
                          "cpu_per_run_s": cpu / len(m)}))
    return 0


def _cpu() -> float:
    """CPU time [s] of this process and of every process it (or they) waited for: the
    batch, its fork server and the runs."""
    import resource
    return sum(r.ru_utime + r.ru_stime for r in (resource.getrusage(resource.RUSAGE_SELF),
                                                 resource.getrusage(resource.RUSAGE_CHILDREN)))


def fork_cost() -> dict:
    """In this fresh process: the imports of the fork server, then 20 forks timed."""
    import gc
    import importlib

    from sumo_mobility.simulation import step_kernels
    from sumo_mobility.studies import forkserver
    for name in forkserver.PRELOAD:
        importlib.import_module(name)
    step_kernels.warm()
    gc.collect()
    gc.freeze()
    fork, whole = [], []
    for _ in range(20):
        t0 = time.perf_counter()
        pid = os.fork()
        if pid == 0:
            os._exit(0)
        t1 = time.perf_counter()
        os.waitpid(pid, 0)
        fork.append(t1 - t0)
        whole.append(time.perf_counter() - t0)
    with open("/proc/self/statm") as f:
        rss = int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")
    return {"fork_s": statistics.median(fork), "whole_s": statistics.median(whole),
            "rss_mb": rss / 2**20}


def one(mode: str, jobs: int, runs: int, args, tree: str | None = None) -> dict:
    cmd = [sys.executable, __file__, "--child", mode, "--jobs", str(jobs), "--runs", str(runs),
           "--end-s", str(args.end_s), "--scenario", args.scenario]
    if tree:
        cmd += ["--tree", tree]
    p = subprocess.run(cmd, capture_output=True, text=True, env={**os.environ,
                       "PYTHONPATH": tree or str(HERE.parent)})
    if p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{p.stderr[-3000:]}")
    return json.loads(p.stdout.strip().splitlines()[-1])


def spread(xs) -> str:
    return f"[{min(xs):.3f}-{max(xs):.3f}]"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=200)
    ap.add_argument("--end-s", type=float, default=200.0)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--spawn-runs", type=int, default=10,
                    help="runs of the spawn path's batch, for the figure before (0: none)")
    ap.add_argument("--scenario", default=str(HERE.parent / "scenarios" / "paper_track.toml"))
    ap.add_argument("--compare", type=Path, help="another checkout, run interleaved")
    ap.add_argument("--child", choices=["fork", "spawn", "fork-cost"])
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--tree", help=argparse.SUPPRESS)  # a child's checkout (--compare)
    args = ap.parse_args(argv)
    if args.child == "fork-cost":
        print(json.dumps(fork_cost()))
        return 0
    if args.child:
        args.mode = args.child
        return child(args)

    configs = [("fork", 1, args.runs), ("fork", 2, args.runs)]
    before = [("fork", 1, args.runs, "before"), ("fork", 2, args.runs, "before")] \
        if args.compare else []
    if args.spawn_runs:
        configs.append(("spawn", 1, args.spawn_runs))
    res: dict = {c: [] for c in configs + before}
    # the 1- and 2-process batches of a checkout run next to each other, so that the speed-up
    # is paired within half a minute; the pairs (and the spawn batch) rotate, and within a
    # pair the order alternates
    units = [configs[:2]] + ([before] if before else []) + [[c] for c in configs[2:]]
    t_all = time.perf_counter()
    for rep in range(args.repeats):
        k = rep % len(units)
        for unit in units[k:] + units[:k]:
            for c in (unit if rep % 2 == 0 else unit[::-1]):
                tree = str(args.compare.resolve()) if len(c) == 4 else None
                res[c].append(one(*c[:3], args, tree))
    print(f"{Path(args.scenario).name}, {args.end_s:g} s simulated per run; {os.cpu_count()} "
          f"cores; {args.repeats} interleaved fresh-process repeats of each batch; "
          f"medians [min-max] over the repeats; {time.perf_counter() - t_all:.0f} s in all")
    rps = {}
    for c in configs + before:
        mode, jobs, runs = c[:3]
        rs = res[c]
        st = [statistics.median(r["startup_s"]) for r in rs]
        rate = [r["runs"] / r["wall_s"] for r in rs]
        loads = [x for r in rs for x in r["load"]]
        rps[c] = rate
        srv = [r["server_s"] for r in rs if r["server_s"] is not None]
        what = "fork server" if mode == "fork" else "spawn (a fresh Python per run)"
        if len(c) == 4:
            what += f", before ({args.compare})"
        print(f"{runs:4d} runs on {jobs} process(es), {what}:")
        print(f"      start-up per run {statistics.median(st):.3f} s {spread(st)} "
              f"(within a batch: p10-p90 of all runs "
              f"{_pct([x for r in rs for x in r['startup_s']])})")
        print(f"      {statistics.median(rate):.2f} runs/s {spread(rate)}; run in its process "
              f"{statistics.median([statistics.median(r['run_s']) for r in rs]):.3f} s; CPU "
              f"per run {statistics.median([r['cpu_per_run_s'] for r in rs]):.3f} s (all "
              f"processes); load {spread(loads)}")
        if srv:
            print(f"      fork server start-up {statistics.median(srv):.2f} s {spread(srv)}, "
                  f"once per batch")
    one_c, two_c = configs[0], configs[1]
    speedups = [b / a for a, b in zip(rps[one_c], rps[two_c])]
    speedup = statistics.median(speedups)
    st_all = [statistics.median(r["startup_s"]) for c in (one_c, two_c) for r in res[c]]
    print(f"speed-up on 2 processes, per repeat: {', '.join(f'{x:.2f}' for x in speedups)}; "
          f"median {speedup:.2f}")
    if before:
        was = [b / a for a, b in zip(rps[before[0]], rps[before[1]])]
        print(f"  before: {', '.join(f'{x:.2f}' for x in was)}")
        for now_c, was_c in zip((one_c, two_c), before):
            ratio = [a / b for a, b in zip(rps[now_c], rps[was_c])]
            print(f"  runs/s on {now_c[1]} process(es), now/before paired by repeat: "
                  f"{statistics.median(ratio):.3f} {spread(ratio)}")
    cost = json.loads(subprocess.run(
        [sys.executable, __file__, "--child", "fork-cost"], capture_output=True, text=True,
        check=True, env={**os.environ, "PYTHONPATH": str(HERE.parent)}).stdout)
    print(f"a fork of a process holding the fork server's imports ({cost['rss_mb']:.0f} MB "
          f"resident): {cost['fork_s'] * 1e3:.1f} ms, with the child's exit and its reaping "
          f"{cost['whole_s'] * 1e3:.1f} ms (medians of 20)")
    # a target missed within the spread is missed: each line gives the worst repeat (the
    # median is printed above)
    print(f"TARGET startup_per_run: measured {max(st_all):.3f} s, target {STARTUP_TARGET} s, "
          f"{'met' if max(st_all) <= STARTUP_TARGET else 'missed'}")
    print(f"TARGET speedup_2_processes: measured {min(speedups):.2f}, target {SPEEDUP_TARGET}, "
          f"{'met' if min(speedups) >= SPEEDUP_TARGET else 'missed'}")
    return 0


def _pct(xs) -> str:
    xs = sorted(xs)
    return f"{xs[len(xs) // 10]:.3f}-{xs[(9 * len(xs)) // 10]:.3f} s"


if __name__ == "__main__":
    sys.exit(main())
