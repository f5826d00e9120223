"""Controller overhead: plain libsumo stepping vs our controller vs a naive TraCI controller.

Run: python bench/controller_overhead.py            (about 100, 1,000 and 5,000 vehicles)
     python bench/controller_overhead.py --sizes 1000

Every measurement runs in a fresh process of its own (libsumo is one simulation per
process) from the same warmed-up state of a generated signalised grid: W steps of
plain stepping fill the network, then K steps are timed in the mode under test:

(a) plain    libsumo.simulationStep() alone
(b) ours     sumo_mobility's controller (driver pedal, the exact batched model step)
(c) traci    the same model driven the naive way over TraCI's socket: per vehicle
             getSpeed, getRoadID, getLanePosition and setSpeed each step; client and
             SUMO server pinned to one core (taskset -c 0)
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

# junctions per side, vehicles per hour, warm-up steps, timed steps
SIZES = {100: (4, 1500, 500, 300), 1000: (10, 11500, 500, 300), 5000: (20, 40000, 600, 60)}
TARGET_RATIO = 1.3
TARGET_TRACI = 20.0


def _scenario(cfg_dir: Path, end_s: float):
    from sumo_mobility.scenario import Scenario, VehicleSpec
    return Scenario(name="grid", source=None, net=cfg_dir / "grid.net.xml",
                    routes=(cfg_dir / "grid.rou.xml",), step_length_s=1.0, end_s=end_s, seed=1,
                    iri_default_m_per_km=2.5, vehicle=VehicleSpec("paper"), pedal_mode="driver",
                    sumo_args=("--ignore-route-errors", "true", "--no-warnings", "true"))


def child(mode: str, size: int, cfg_dir: Path) -> dict:
    from sumo_mobility import simulation
    from sumo_mobility.scenario import with_changes
    from sumo_mobility.simulation.rerun_log import RerunOptions
    _, _, warm, k = SIZES[size]
    s = _scenario(cfg_dir, warm + k + 10)
    out = None
    if mode == "ours_rerun":  # the controller with Rerun logging at its default settings
        s = with_changes(s, rerun=RerunOptions())
        out = Path(tempfile.mkdtemp(prefix="rrd_bench_"))
    session = simulation.Session(s, out, write=out is not None)
    if mode == "traci":
        session.prepare()  # the command line and the controller's tables, SUMO not started
        return _child_traci(session, warm, k)
    lib = session.lib
    session.start()
    for _ in range(warm):
        lib.simulationStep()
    running = 0
    if mode in ("ours", "ours_rerun"):
        session.adopt_running()
        t0 = time.perf_counter()
        for _ in range(k):
            session.step()
            running += len(session.ctl.fleet)
    else:
        t0 = time.perf_counter()
        for _ in range(k):
            lib.simulationStep()
            running += lib.vehicle.getIDCount()
    wall = time.perf_counter() - t0
    session.close()
    extra = {}
    if out is not None:
        session.result()
        extra["rrd_bytes"] = sum(p.stat().st_size for p in out.glob("*.rrd"))
        shutil.rmtree(out)
    return {"wall_s": wall, "steps": k, "mean_running": running / k, **extra}


def _child_traci(session, warm: int, k: int) -> dict:
    import numpy as np
    import traci

    from sumo_mobility.model.driver import driver_pedal, feedforward_gain
    from sumo_mobility.model.stepper import step as model_step
    from sumo_mobility.network import sumo_binary
    from sumo_mobility.simulation.controller import SPEED_MODE
    if getattr(traci, "isLibsumo", lambda: False)() or os.environ.get("LIBSUMO_AS_TRACI"):
        raise SystemExit("traci is libsumo here (LIBSUMO_AS_TRACI): the baseline would be fake")
    os.sched_setaffinity(0, {0})
    traci.start(["taskset", "-c", "0", sumo_binary("sumo")] + session.cmd[1:])
    traci.simulationStep(float(warm))
    ctl = session.ctl
    bank, net = ctl.bank, ctl.net
    edge_of = net.index
    ff = feedforward_gain(ctl.models[0])
    z = {}
    V = traci.vehicle
    running = 0
    t0 = time.perf_counter()
    for _ in range(k):
        traci.simulationStep()
        ids = V.getIDList()
        speed = np.array([V.getSpeed(v) for v in ids])
        edge = [V.getRoadID(v) for v in ids]
        _pos = [V.getLanePosition(v) for v in ids]
        e = np.array([edge_of.get(x, 0) for x in edge])
        state = np.array([z.get(v, np.zeros(6)) for v in ids]).reshape(len(ids), 6)
        state[:, 4] = speed
        iri = net.iri[e]
        pedal = driver_pedal(net.speed[e], speed, iri, ff, 40.0, 200.0)
        pidx = bank.pedal_index(pedal)
        rows = bank.index(np.zeros(len(ids), int), net.iri_level[e], pidx)
        new = model_step(bank, state, rows, bank.pedal_levels[pidx])
        cmd = np.maximum(new[:, 3] - state[:, 3], 0.0)
        for v, c, zz in zip(ids, cmd, new):
            if v not in z:
                V.setSpeedMode(v, SPEED_MODE)
            V.setSpeed(v, float(c))
            z[v] = zz
        running += len(ids)
    wall = time.perf_counter() - t0
    traci.close()
    return {"wall_s": wall, "steps": k, "mean_running": running / k}


def measure(mode: str, size: int, cfg_dir: Path) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "LIBSUMO_AS_TRACI"}
    out = subprocess.run([sys.executable, __file__, "--child", mode, str(size), str(cfg_dir)],
                         capture_output=True, text=True, env=env)
    if out.returncode != 0:
        raise RuntimeError(f"{mode} at {size}: {out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="*", default=list(SIZES))
    ap.add_argument("--repeats", type=int, default=3,
                    help="plain and ours are measured this often, interleaved; the fastest counts")
    ap.add_argument("--child", nargs=3, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:
        mode, size, cfg_dir = args.child
        print(json.dumps(child(mode, int(size), Path(cfg_dir))))
        return 0
    from gridgen import make_grid
    targets = []
    print("mode per-step wall times [ms]; (c) TraCI pinned to one core (client and server)")
    print(f"{'target':>7} {'running':>9} {'(a) plain':>10} {'(b) ours':>10} {'(c) traci':>10} "
          f"{'b/a':>6} {'(c-a)/(b-a)':>12}")
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes:
            junctions, vph, warm, k = SIZES[size]
            d = Path(tmp) / f"g{size}"
            make_grid(d, junctions=junctions, vehicles_per_hour=vph, end_s=warm + k + 10)
            runs = {"plain": [], "ours": []}
            for _ in range(args.repeats):  # interleaved, so drifts in machine load hit both
                for m in runs:
                    runs[m].append(measure(m, size, d))
            # the least disturbed of the repeats counts (as timeit does): noise only adds time
            r = {m: min(v, key=lambda x: x["wall_s"]) for m, v in runs.items()}
            r["traci"] = measure("traci", size, d)  # two orders slower: once is enough
            a, b, c = (r[m]["wall_s"] / r[m]["steps"] * 1e3 for m in ("plain", "ours", "traci"))
            ratio, traci_x = b / a, (c - a) / (b - a) if b > a else float("inf")
            print(f"{size:>7} {r['ours']['mean_running']:>9.0f} {a:>10.2f} {b:>10.2f} {c:>10.2f} "
                  f"{ratio:>6.3f} {traci_x:>12.1f}   (running: plain "
                  f"{r['plain']['mean_running']:.0f}, traci {r['traci']['mean_running']:.0f})")
            if size >= 1000:
                targets.append((f"controller_over_plain_{size}", ratio, f"<= {TARGET_RATIO}",
                                ratio <= TARGET_RATIO))
                targets.append((f"traci_added_over_ours_added_{size}", traci_x,
                                f">= {TARGET_TRACI:g}", traci_x >= TARGET_TRACI))
    if any(x == float("inf") for _, x, _, _ in targets):
        print("(inf: our controller added no measurable time over plain stepping there)")
    for name, x, target, ok in targets:
        print(f"TARGET {name}: measured {x:.3f}, target {target}, {'met' if ok else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
