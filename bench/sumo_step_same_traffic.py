"""Is SUMO's step slower beside the controller, or is it the traffic the controller makes?

A diagnostic for issue 15, with no target.  In ``controller_overhead.py`` SUMO's own step
takes longer inside the controller's run than in plain stepping of the same saved grid, most
with the paper preset.  Two things differ there: the controller's work between SUMO's steps
(cold caches for SUMO), and the traffic itself (the paper's model drives the vehicles, and
the physical mode lowers speed factors on rough edges).  This script separates them.  Each
repeat is a pair of fresh processes:

    ours   loads the bench grid, runs the controller for ``--lead`` steps so that its model
           makes its own traffic, saves that state, then times SUMO's step over K more steps
           of the controller's run;
    plain  loads the state ``ours`` saved and times plain stepping over the same K steps;
    grid   plain stepping of the bench grid itself: ``--lead`` steps, then K timed.

``ours`` and ``plain`` start from the same traffic: their paired ratio is what the
controller's presence costs SUMO's step, with the traffic held equal.  ``plain`` against
``grid`` is what the traffic the controller made costs it.

Needs the grids that ``controller_overhead.py --state-dir DIR`` saves.

Run: python bench/sumo_step_same_traffic.py --state-dir /tmp/ctrl_bench_states [--size 5000]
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

sys.path.insert(0, str(Path(__file__).resolve().parent))
import controller_overhead as co  # noqa: E402  (the grids, sizes and scenario of that bench)

TIMED_STEPS = 20


def child(mode: str, size: int, preset: str, state_dir: Path, saved: Path, lead: int) -> float:
    """SUMO's step [µs per running vehicle] over the timed steps."""
    from sumo_mobility import simulation
    cfg = state_dir / f"g{size}"
    pc = time.perf_counter
    if mode == "ours":
        session = simulation.Session(co._scenario(cfg, preset, cfg / "state.xml.gz", 3000),
                                     None, write=False)
        session.start()
        session.adopt_running()
        for _ in range(lead):
            session.step()
        lib = session.lib
        lib.simulation.saveState(str(saved))
        real_step, spent = lib.simulationStep, [0.0]

        class TimedStep:  # session.lib: SUMO's own step timed inside the controller's run
            def __getattr__(self, name):
                return getattr(lib, name)

            def simulationStep(self, *args):
                t0 = pc()
                real_step(*args)
                spent[0] += pc() - t0

        session.lib = TimedStep()
        running = 0
        for _ in range(TIMED_STEPS):
            session.step()
            running += len(session.ctl.fleet)
        session.lib = lib
        session.close()
        return spent[0] / running * 1e6
    start = saved if mode == "plain" else cfg / "state.xml.gz"
    session = simulation.Session(co._scenario(cfg, preset, start, 3000), None, write=False)
    session.prepare()
    lib = session.lib
    lib.start(session.cmd)
    for _ in range(lead if mode == "grid" else 0):
        lib.simulationStep()
    spent, running = 0.0, 0
    for _ in range(TIMED_STEPS):
        t0 = pc()
        lib.simulationStep()
        spent += pc() - t0
        running += lib.vehicle.getIDCount()
    lib.close()
    session.close()
    return spent / running * 1e6


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--state-dir", type=Path, required=True)
    ap.add_argument("--size", type=int, default=5000, choices=sorted(co.SIZES))
    ap.add_argument("--presets", nargs="*", default=list(co.PRESETS))
    ap.add_argument("--repeats", type=int, default=8)
    ap.add_argument("--lead", type=int, default=30, help="controller steps before the copy")
    ap.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.child:
        mode, preset, saved = a.child
        print(json.dumps(child(mode, a.size, preset, a.state_dir, Path(saved), a.lead)))
        return 0

    def run(mode: str, preset: str, saved: Path) -> float:
        out = subprocess.run([sys.executable, __file__, "--state-dir", str(a.state_dir),
                              "--size", str(a.size), "--lead", str(a.lead), "--child", mode,
                              preset, str(saved)], capture_output=True, text=True, check=True)
        return json.loads(out.stdout.strip().splitlines()[-1])

    print(f"{a.size}-vehicle grid, {a.repeats} repeats of (grid, ours, then plain from the "
          f"state ours saved after {a.lead} steps), {TIMED_STEPS} timed steps each; load "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} cores. SUMO's step, µs per vehicle:")
    with tempfile.TemporaryDirectory() as tmp:
        for preset in a.presets:
            ours, plain, grid = [], [], []
            for r in range(a.repeats):
                saved = Path(tmp) / f"{preset}_{r}.xml.gz"
                grid.append(run("grid", preset, saved))
                ours.append(run("ours", preset, saved))
                plain.append(run("plain", preset, saved))
            ratio = [o / p for o, p in zip(ours, plain)]
            traffic = [p / g for p, g in zip(plain, grid)]
            print(f"  {preset:8s} ours {statistics.median(ours):.3f} [{min(ours):.3f}–"
                  f"{max(ours):.3f}], plain from the same traffic "
                  f"{statistics.median(plain):.3f} [{min(plain):.3f}–{max(plain):.3f}]; "
                  f"paired ours/plain {statistics.median(ratio):.3f} [{min(ratio):.3f}–"
                  f"{max(ratio):.3f}]")
            print(f"  {'':8s} grid {statistics.median(grid):.3f} [{min(grid):.3f}–"
                  f"{max(grid):.3f}]; paired plain-from-ours/grid (the traffic) "
                  f"{statistics.median(traffic):.3f} [{min(traffic):.3f}–{max(traffic):.3f}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
