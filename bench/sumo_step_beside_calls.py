"""Does SUMO's own step get slower when a client calls into every vehicle between steps?

A diagnostic for issue 15, with no target.  `bench/controller_overhead.py` finds SUMO's own
``simulationStep`` slower inside the controller's run than in plain stepping (at 5,000
vehicles about 8.4 against 7.2 µs per vehicle).  This script steps the same saved grid state
in fresh processes, interleaved, with nothing but one kind of call per vehicle between the
steps, and times SUMO's step alone:

    plain     nothing between steps
    getspeed  getSpeed for every vehicle (the controller's floor)
    setspeed  setSpeed(getSpeed) for every vehicle (the paper preset's commands)
    factor    setSpeedFactor when a vehicle enters an edge (the physical mode's)

Needs the grids that ``controller_overhead.py --state-dir DIR`` saves.

Run: python bench/sumo_step_beside_calls.py --state-dir /tmp/ctrl_bench_states [--size 5000]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import controller_overhead as co  # noqa: E402  (the grids, sizes and scenario of that bench)

MODES = ("plain", "getspeed", "setspeed", "factor")


def child(mode: str, size: int, state_dir: Path) -> float:
    """SUMO's step [µs per running vehicle] over the bench's timed steps, with ``mode``'s
    calls between steps."""
    from sumo_mobility import simulation
    cfg = state_dir / f"g{size}"
    session = simulation.Session(co._scenario(cfg, "paper", cfg / "state.xml.gz", 3000), None,
                                 write=False)
    lib = session.lib
    session.prepare()
    lib.start(session.cmd)
    _, _, _, _, settle, k, _ = co.SIZES[size]
    for _ in range(settle):
        lib.simulationStep()
    v = lib.vehicle
    last, step_s, seen = {}, 0.0, 0
    for _ in range(k):
        t0 = time.perf_counter()
        lib.simulationStep()
        step_s += time.perf_counter() - t0
        ids = v.getIDList()
        seen += len(ids)
        if mode == "getspeed":
            for x in ids:
                v.getSpeed(x)
        elif mode == "setspeed":
            for x in ids:
                v.setSpeed(x, v.getSpeed(x))
        elif mode == "factor":
            for x in ids:
                road = v.getRoadID(x)
                if last.get(x) != road:
                    last[x] = road
                    v.setSpeedFactor(x, 0.99)
    lib.close()
    return step_s / seen * 1e6


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--state-dir", type=Path, required=True)
    ap.add_argument("--size", type=int, default=5000, choices=sorted(co.SIZES))
    ap.add_argument("--repeats", type=int, default=4)
    ap.add_argument("--child", nargs=1, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        print(json.dumps(child(a.child[0], a.size, a.state_dir)))
        return 0
    res = {m: [] for m in MODES}
    for r in range(a.repeats):
        for m in MODES[r % len(MODES):] + MODES[:r % len(MODES)]:  # the order rotates
            out = subprocess.run([sys.executable, __file__, "--state-dir", str(a.state_dir),
                                  "--size", str(a.size), "--child", m],
                                 capture_output=True, text=True, check=True)
            res[m].append(float(out.stdout.strip().splitlines()[-1]))
    print(f"{a.size} vehicles, {a.repeats} interleaved fresh-process repeats; load "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores; SUMO's step, µs per vehicle:")
    for m, xs in res.items():
        print(f"  {m:9s} median {statistics.median(xs):.3f} [{min(xs):.3f}–{max(xs):.3f}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
