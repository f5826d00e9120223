"""Cost of Rerun logging at its default settings: the controller with logging off and on.

Run: python bench/rerun_overhead.py [--repeats 4]

On the same warmed-up generated grid (about 1,000 vehicles running) the controller runs
K steps with logging off and with logging on (default settings: a .rrd file, vehicles
every 2nd step, 50 vehicle series), alternating, all in one process: libsumo runs
simulations one after another in a process, and measuring both sides in the same process
keeps out the process-to-process spread of this machine (plain stepping of one state
varies 6-14 ms per step between processes here).  The fastest of each side counts.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

from controller_overhead import SIZES, _scenario  # noqa: E402

TARGET = 0.15


def measure(cfg_dir: Path, logging_on: bool) -> dict:
    from sumo_mobility import simulation
    from sumo_mobility.rerun_log import RerunOptions
    from sumo_mobility.scenario import with_changes
    _, _, warm, k = SIZES[1000]
    s = with_changes(_scenario(cfg_dir, warm + k + 10),
                     rerun=RerunOptions(mode="save" if logging_on else "off"))
    out = Path(tempfile.mkdtemp(prefix="rrd_bench_"))
    session = simulation.Session(s, out, write=True)
    session.start()
    for _ in range(warm):
        session.lib.simulationStep()
    session.adopt_running()
    running, t0, c0 = 0, time.perf_counter(), time.process_time()
    for _ in range(k):
        session.step()
        running += len(session.ctl.fleet)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    session.close()
    session.result()  # flushes and closes the .rrd
    size = sum(p.stat().st_size for p in out.glob("*.rrd"))
    shutil.rmtree(out)
    return {"wall_s": wall, "cpu_s": cpu, "steps": k, "mean_running": running / k,
            "rrd_bytes": size}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=4)
    args = ap.parse_args(argv)
    from gridgen import make_grid
    junctions, vph, warm, k = SIZES[1000]
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "grid"
        make_grid(d, junctions=junctions, vehicles_per_hour=vph, end_s=warm + k + 10)
        runs = {False: [], True: []}
        for _ in range(args.repeats):
            for on in (False, True):
                runs[on].append(measure(d, on))
    best = {on: min(v, key=lambda x: x["wall_s"]) for on, v in runs.items()}
    off, on = (best[m]["wall_s"] / best[m]["steps"] * 1e3 for m in (False, True))
    added = on / off - 1.0
    mb = best[True]["rrd_bytes"] / 1e6
    cpu_off, cpu_on = (best[m]["cpu_s"] / best[m]["steps"] * 1e3 for m in (False, True))
    print(f"process CPU time (all threads) of those runs: off {cpu_off:.2f}, on {cpu_on:.2f} "
          f"ms/step")
    print(f"~{best[False]['mean_running']:.0f} vehicles running, {k} steps: logging off "
          f"{off:.2f} ms/step, on {on:.2f} ms/step (fastest of {args.repeats} each, "
          f"alternating); .rrd {mb:.1f} MB for {k} steps ({mb / k * 1e3:.0f} kB per step)")
    print(f"TARGET rerun_logging_added: measured {added:.3f}, target <= {TARGET}, "
          f"{'met' if added <= TARGET else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
