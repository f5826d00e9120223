"""Controller overhead: plain libsumo stepping vs our controller vs a naive TraCI controller.

Run: python bench/controller_overhead.py                  (about 1,000, 5,000 and 20,000 vehicles)
     python bench/controller_overhead.py --sizes 1000 --repeats 5
     python bench/controller_overhead.py --compare /path/to/other/checkout   (before/after)

Each size is a generated signalised grid, warmed up once by plain stepping and saved with
SUMO's ``saveState``; every measurement then runs in a fresh process of its own (libsumo is
one simulation per process) that loads that state, settles a few steps and times K steps:

(a) plain    libsumo.simulationStep() alone; and a second plain process beside it, which
             shows how far two identical processes differ (the noise under every paired
             ratio; printed, no target)
(b) ours     sumo_mobility's controller, driver pedal, for the paper preset (the model drives:
             setSpeed) and for the default physical mode (SUMO drives: energy booked, speed
             factors sent on entering an edge)
(c) traci    the same work done the naive way over TraCI's socket: per vehicle getSpeed,
             getRoadID and getLanePosition each step, then setSpeed for each vehicle (paper)
             or setSpeedFactor on entering an edge (physical); client and SUMO server
             pinned to one core (taskset -c 0)

In (b) the steps alternate: odd steps are timed as the controller's, even ones measure the
call floor in the same run, just after SUMO's step (caches as cold as the controller finds
them): one ``getSpeed`` per running vehicle, and the commands sent two steps before sent again
(``setSpeed``, or ``setSpeedFactor`` in the physical mode, each with the value SUMO already
holds, so the run is unchanged).  The floor per vehicle-step is the getter's cost plus the
command's cost times the commands the controller sends per vehicle-step.  The odd steps also
give the per-stage profile (perf_counter around each of the controller's stage methods) and
(a) is timed on the same odd steps.

Each repeat runs both (a), the two (b) and, with ``--compare``, the other checkout's two (b) in
lockstep: fresh processes alive at once, each loaded and settled, that take turns round by
round (a round is two steps: the timed one and the next), the order rotating, so that the
machine's swings, which last from a fraction of a second to minutes, hit every mode alike and
the paired ratios are paired within a third of a second or so at 1,000 vehicles.  The
processes that wait block on a pipe and use no CPU.  The TraCI children (c) run after each
lockstep, one at a time.  Every figure is the median of the repeats, printed with its spread
(min–max) and the load average.  A target's measured value is the worst of its estimates (the
median of the paired ratios, the ratio of the medians, and plain's step plus the added time
measured inside the run; for the floor, paired and in-run), and a target that value misses is
reported missed, however small the miss.  The paired estimates carry what the controller does
to SUMO's own step besides its own time (caches, and in the paper preset a different traffic:
the model, not SUMO, drives).
"""

from __future__ import annotations

import argparse
import functools
import inspect
import json
import os
import resource
import select
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent))

#: junctions per side, vehicles per hour, flows (None: gridgen's), warm-up steps, settle
#: steps, timed steps (ours and plain; half of ours measure the floor), TraCI's timed steps
SIZES = {1000: (10, 11500, None, 500, 4, 160, 16),
         5000: (20, 40000, None, 600, 4, 40, 4),
         20000: (30, 150000, 600, 540, 2, 8, 1)}
PRESETS = ("paper", "physical")
TARGET_RATIO = {1000: 1.15, 5000: 1.10, 20000: 1.15}
TARGET_FLOOR_X = 1.5
TARGET_ARRAY_BYTES = 2048
#: the child each lockstep mode runs (the others run their own name)
_CHILD_MODE = {"before": "ours", "plain_again": "plain"}
#: the longest a lockstep child may take to load, settle or run one round [s]
LOCKSTEP_TIMEOUT_S = 900
#: the controller's stage methods the profile times, grouped as printed (µs per vehicle)
STAGES = {
    # since the eighth round getRouteIndex, getLaneID and getLanePosition of the vehicles
    # past their edge's end are read in the same pass as the speeds (sumo_speeds), and
    # since the ninth those that moved on enter their next edge in it too
    "SUMO's getters (getSpeed, odometers, onto the next edge)": ("sumo_speeds",),
    "arrivals and departures": ("arrivals", "departures"),
    "edge tracking (corridor events, routes replaced)": ("track_edges",),
    # compiled loops (simulation/step_kernels.py): the paper's sync, pedal, step and
    # command; the physical mode's energy booking and speed factors (book_energy before the
    # eighth round: the factors then came under commands)
    "pedal, model step / energy booking": ("paper_model", "physical_model", "book_energy"),
    "commands (setSpeed / setSpeedFactor)": ("send_speeds", "send_speed_factors"),
}
WRAPPED = [m for ms in STAGES.values() for m in ms] + ["step"]


def _scenario(cfg_dir: Path, preset: str, state: Path | None, end_s: float):
    from sumo_mobility.scenario import Scenario, VehicleSpec
    args = ("--ignore-route-errors", "true", "--no-warnings", "true")
    if state is not None:
        args += ("--load-state", str(state))
    return Scenario(name="grid", source=None, net=cfg_dir / "grid.net.xml",
                    routes=(cfg_dir / "grid.rou.xml",), step_length_s=1.0, end_s=end_s, seed=1,
                    iri_default_m_per_km=2.5, vehicle=VehicleSpec(preset), pedal_mode="driver",
                    sumo_args=args)


def _fastest(lib, domain: str, name: str):
    """The cheapest binding of a libsumo call: its SWIG function, not the Python wrapper."""
    raw = getattr(getattr(lib, "_libsumo", None), f"{domain}_{name}", None)
    return raw if callable(raw) else getattr(getattr(lib, domain), name)


def _peak_rss_bytes() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # kB on Linux


# -- the children ---------------------------------------------------------------------------
def child_warm(size: int, cfg_dir: Path) -> dict:
    """Plain stepping from the start to the warmed-up state, saved for every other child."""
    import libsumo

    from sumo_mobility import simulation
    warm = SIZES[size][3]
    session = simulation.Session(_scenario(cfg_dir, "paper", None, 3000), None, write=False)
    session.prepare()
    libsumo.start(session.cmd)
    for _ in range(warm):
        libsumo.simulationStep()
    libsumo.simulation.saveState(str(cfg_dir / "state.xml.gz"))
    n = libsumo.vehicle.getIDCount()
    libsumo.close()
    session.close()
    return {"running": n}


class Gate:
    """A child's side of the lockstep: it says it is ready, then runs each round of two steps
    when the parent says go, and says when it is done (one byte each way on two pipes).
    Without pipes (a child run alone) every call returns at once."""

    def __init__(self, fds: str | None = None):
        self.go, self.done_fd = (int(x) for x in fds.split(",")) if fds else (None, None)

    def ready(self) -> None:
        self.done()

    def wait(self) -> None:
        if self.go is not None and os.read(self.go, 1) != b"g":
            raise SystemExit("the parent closed the lockstep's pipe")

    def done(self) -> None:
        if self.done_fd is not None:
            os.write(self.done_fd, b"d")


def child(mode: str, preset: str, size: int, cfg_dir: Path, gate: Gate | None = None) -> dict:
    import numpy as np

    from sumo_mobility import simulation
    from sumo_mobility.simulation import controller as ctl_mod
    _, _, _, _, settle, k, _ = SIZES[size]
    gate = gate or Gate()
    s = _scenario(cfg_dir, preset, cfg_dir / "state.xml.gz", 3000)
    pc = time.perf_counter
    session = simulation.Session(s, None, write=False)
    lib = session.lib
    if mode == "plain":
        session.prepare()
        lib.start(session.cmd)
        for _ in range(settle):
            lib.simulationStep()
        gate.ready()
        wall = running = 0.0
        for i in range(k):
            if i % 2 == 0:
                gate.wait()
            t0 = pc()
            lib.simulationStep()
            dt = pc() - t0
            if i % 2 == 0:  # the steps ours is timed on
                wall += dt
                running += lib.vehicle.getIDCount()
            else:
                gate.done()
        lib.close()
        session.close()
        timed = (k + 1) // 2
        return {"step_s": wall / timed, "running": running / timed, "rss": _peak_rss_bytes()}

    # (b) ours: the stage methods timed on the timed steps
    acc: dict = defaultdict(float)
    on = [False]

    def timed(name, f):
        @functools.wraps(f)
        def g(*a, **kw):
            if not on[0]:
                return f(*a, **kw)
            t0 = pc()
            try:
                return f(*a, **kw)
            finally:
                acc[name] += pc() - t0
        return g

    C = ctl_mod.Controller
    for name in WRAPPED:
        if hasattr(C, name):
            setattr(C, name, timed(name, getattr(C, name)))
    session.start()
    ctl = session.ctl
    session.adopt_running()
    floor = {f"{k}_{way}": 0 for k in ("get_s", "get_n", "set_s", "set_n")
             for way in ("py", "cx")}
    again: list = []  # (vehicle, the command SUMO holds) sent two steps before
    get_speed = _fastest(lib, "vehicle", "getSpeed")
    set_cmd = _fastest(lib, "vehicle", "setSpeed" if preset == "paper" else "setSpeedFactor")
    # the same calls from the controller's C++ loop, on alternate floor steps (None: the loop
    # is not built, or this checkout has none)
    compiled = getattr(ctl, "calls", None)
    compiled = compiled if getattr(compiled, "kind", "") == "compiled" else None
    kind = "speed" if preset == "paper" else "speed_factor"
    # the loop notes each command sent in a column of the fleet's now (a checkout before
    # that: no column)
    noted = compiled is not None and len(inspect.signature(compiled.send).parameters) == 5
    floor_steps = [0]
    real_step = lib.simulationStep

    class FloorPass:  # session.lib for the floor steps: SUMO's step, then the floor's calls
        def __getattr__(self, name):
            return getattr(lib, name)

        def simulationStep(self, *a):
            real_step(*a)
            # the running vehicles as the controller knows them (getIDList would walk
            # SUMO's vehicle map and warm the caches the getters then find cold)
            gone = set(lib.simulation.getArrivedIDList())
            ids = [v for v in ctl.fleet.ids if v not in gone]
            here = set(ids)
            pairs = [(v, c) for v, c in again if v in here]
            floor_steps[0] += 1
            way = "cx" if compiled is not None and floor_steps[0] % 2 == 0 else "py"
            if way == "py":  # as the issue counts it: libsumo's bindings, a call a vehicle
                t0 = pc()
                np.fromiter(map(get_speed, ids), float, len(ids))
                t1 = pc()
                for v, c in pairs:
                    set_cmd(v, c)
                t2 = pc()
            else:
                who = [v for v, _ in pairs]
                rows, values = np.arange(len(who)), np.array([c for _, c in pairs], float)
                note = (np.empty(len(who)),) if noted else ()
                t0 = pc()
                compiled.get_speeds(ids)
                t1 = pc()
                compiled.send(kind, who, rows, values, *note)
                t2 = pc()
            floor[f"get_s_{way}"] += t1 - t0
            floor[f"get_n_{way}"] += len(ids)
            floor[f"set_s_{way}"] += t2 - t1
            floor[f"set_n_{way}"] += len(pairs)

    class TimedStep:  # session.lib for the timed steps: SUMO's own step timed in the run
        def __getattr__(self, name):
            return getattr(lib, name)

        def simulationStep(self, *a):
            t0 = pc()
            real_step(*a)
            acc["sumo_step"] += pc() - t0

    def commands_now() -> tuple:
        f = ctl.fleet
        return list(f.ids), (f.v_sent if preset == "paper" else f.sf_sent).copy()

    for _ in range(settle):
        session.step()
    gate.ready()
    wall = running = sent = 0.0
    for i in range(k):
        f = ctl.fleet
        if i % 2 == 0:  # timed as the controller's step
            gate.wait()
            n0 = session.stats.commands_sent
            on[0] = True
            session.lib = TimedStep()
            t0 = pc()
            session.step()
            wall += pc() - t0
            session.lib = lib
            on[0] = False
            running += len(ctl.fleet)
            sent += session.stats.commands_sent - n0
        else:  # the floor, measured after SUMO's step; the commands this step sends recorded
            ids0, cmd0 = commands_now()
            session.lib = FloorPass()
            session.step()
            session.lib = lib
            ids1, cmd1 = commands_now()
            was = dict(zip(ids0, cmd0.tolist()))
            again = [(v, c) for v, c in zip(ids1, cmd1.tolist())
                     if c == c and not (v in was and was[v] == c)]
            gate.done()
    timed_steps = (k + 1) // 2
    f = ctl.fleet
    own = f.nbytes() if hasattr(f, "nbytes") else sum(a.nbytes for a in f.cols.values())
    # each vehicle's route: a tuple of edge indices now, an array before (shared by a
    # route's vehicles, counted for each of them)
    own += sum(r.nbytes if hasattr(r, "nbytes") else sys.getsizeof(r)
               for r in ctl.routes.values())
    n_now = len(f)
    session.close()
    per_vs = 1e6 / running
    sent_per_vs = sent / running
    def per_call_us(key: str, way: str) -> float:
        return floor[f"{key}_s_{way}"] / max(floor[f"{key}_n_{way}"], 1) * 1e6

    get_us, set_us = per_call_us("get", "py"), per_call_us("set", "py")
    out = {"step_s": wall / timed_steps, "running": running / timed_steps,
           "rss": _peak_rss_bytes(), "own_bytes_per_vehicle": own / max(n_now, 1),
           "stages_us": {m: acc[m] * per_vs for m in WRAPPED + ["sumo_step"]},
           "sent_per_vehicle_step": sent_per_vs, "get_us": get_us, "set_us": set_us,
           "floor_us": get_us + set_us * sent_per_vs, "calls": getattr(
               getattr(ctl, "calls", None), "kind", "python")}
    if floor["get_n_cx"]:
        out["floor_cx_us"] = per_call_us("get", "cx") + per_call_us("set", "cx") * sent_per_vs
    return out


def child_traci(preset: str, size: int, cfg_dir: Path) -> dict:
    import numpy as np
    import traci

    from sumo_mobility import simulation
    from sumo_mobility.model import roadload as rl
    from sumo_mobility.model.driver import driver_pedal, feedforward_gain
    from sumo_mobility.model.stepper import step as model_step
    from sumo_mobility.network import sumo_binary
    from sumo_mobility.simulation.controller import SPEED_MODE
    if getattr(traci, "isLibsumo", lambda: False)() or os.environ.get("LIBSUMO_AS_TRACI"):
        raise SystemExit("traci is libsumo here (LIBSUMO_AS_TRACI): the baseline would be fake")
    _, _, _, _, settle, _, k = SIZES[size]
    s = _scenario(cfg_dir, preset, cfg_dir / "state.xml.gz", 3000)
    session = simulation.Session(s, None, write=False)
    session.prepare()  # the command line and the controller's tables, SUMO not started
    os.sched_setaffinity(0, {0})
    traci.start(["taskset", "-c", "0", sumo_binary("sumo")] + session.cmd[1:])
    for _ in range(settle):
        traci.simulationStep()
    ctl = session.ctl
    net = ctl.net
    edge_of = net.index
    V = traci.vehicle
    z: dict = {}
    last_edge: dict = {}
    v_prev: dict = {}
    energy = np.zeros(len(net.length))
    if preset == "paper":
        bank = ctl.bank
        ff = feedforward_gain(ctl.models[0])
    else:
        road = rl.RoadArrays.of([s.vehicle.model("car").road])
    running = 0
    t0 = time.perf_counter()
    for _ in range(k):
        traci.simulationStep()
        ids = V.getIDList()
        speed = np.array([V.getSpeed(v) for v in ids])
        edge = [V.getRoadID(v) for v in ids]
        _pos = [V.getLanePosition(v) for v in ids]
        e = np.array([edge_of.get(x, 0) for x in edge])
        if preset == "paper":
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
        else:
            v0 = np.array([v_prev.get(v, x) for v, x in zip(ids, speed)])
            mine = road.take(np.zeros(len(ids), int))
            _, work, _ = rl.tractive_energy_J(mine, v0, speed, speed, net.iri[e], net.grade[e],
                                              s.iri_reference_m_per_km)
            np.add.at(energy, e, work)
            sf = rl.desired_speed_factor(mine, net.iri[e], net.speed[e],
                                         s.iri_reference_m_per_km)
            for v, x, ee, f in zip(ids, speed, edge, sf):
                if last_edge.get(v) != ee:
                    V.setSpeedFactor(v, float(f))
                    last_edge[v] = ee
                v_prev[v] = x
        running += len(ids)
    wall = time.perf_counter() - t0
    traci.close()
    session.close()
    return {"step_s": wall / k, "running": running / k}


# -- the parent -----------------------------------------------------------------------------
def _child_env() -> dict:
    return {k: v for k, v in os.environ.items() if k != "LIBSUMO_AS_TRACI"}


def measure(args: list[str], script: Path | str = __file__) -> dict:
    load0 = os.getloadavg()[0]
    out = subprocess.run([sys.executable, str(script), "--child", *args],
                         capture_output=True, text=True, env=_child_env())
    if out.returncode != 0:
        raise RuntimeError(f"{' '.join(args)}: {out.stderr[-3000:]}")
    r = json.loads(out.stdout.strip().splitlines()[-1])
    r["load"] = max(load0, os.getloadavg()[0])
    return r


class _Lockstep:
    """Children alive at once that take turns: each round, one after the other (the order
    rotating), every child runs its two steps while the others wait on their pipes."""

    def __init__(self, jobs: list, tmp: Path):
        self.children = []
        for n, (args, package) in enumerate(jobs):
            go_r, go_w = os.pipe()
            done_r, done_w = os.pipe()
            out, err = tmp / f"child{n}.out", tmp / f"child{n}.err"
            extra = ["--package", str(package)] if package else []
            with open(out, "w") as fo, open(err, "w") as fe:
                proc = subprocess.Popen(
                    [sys.executable, __file__, "--gate", f"{go_r},{done_w}", *extra,
                     "--child", *args], stdout=fo, stderr=fe, env=_child_env(),
                    pass_fds=(go_r, done_w))
            os.close(go_r)
            os.close(done_w)
            self.children.append((args, proc, go_w, done_r, out, err))

    def _heard(self, child) -> None:
        args, proc, _, done_r, _, err = child
        ready, _, _ = select.select([done_r], [], [], LOCKSTEP_TIMEOUT_S)
        if not ready or os.read(done_r, 1) != b"d":
            proc.kill()
            raise RuntimeError(f"{' '.join(args)}: no word from the child in "
                               f"{LOCKSTEP_TIMEOUT_S} s (exit {proc.poll()}): "
                               f"{err.read_text()[-3000:]}")

    def run(self, rounds: int) -> list[dict]:
        load0 = os.getloadavg()[0]
        try:
            for child in self.children:  # each loaded and settled
                self._heard(child)
            m = len(self.children)
            for r in range(rounds):
                for child in self.children[r % m:] + self.children[:r % m]:
                    os.write(child[2], b"g")
                    self._heard(child)
            results = []
            for args, proc, _, _, out, err in self.children:
                if proc.wait(timeout=LOCKSTEP_TIMEOUT_S) != 0:
                    raise RuntimeError(f"{' '.join(args)}: {err.read_text()[-3000:]}")
                results.append(json.loads(out.read_text().strip().splitlines()[-1]))
        finally:
            for _, proc, go_w, done_r, _, _ in self.children:
                if proc.poll() is None:
                    proc.kill()
                    proc.wait()
                os.close(go_w)
                os.close(done_r)
        load = max(load0, os.getloadavg()[0])
        for r in results:
            r["load"] = load
        return results


def med(xs) -> float:
    return statistics.median(xs)


def spread(xs, fmt="{:.3f}") -> str:
    return f"[{fmt.format(min(xs))}–{fmt.format(max(xs))}]"


def report_before(preset: str, ours: list, before: list, plain: list) -> None:
    """(b) with the other checkout's controller, from the same interleaved repeats."""
    ratio = [b["step_s"] / p["step_s"] for b, p in zip(before, plain)]
    step = [b["stages_us"]["step"] for b in before]
    in_run = [b["step_s"] / b["running"] * 1e6 - b["stages_us"]["sumo_step"] for b in before]
    now = [o["step_s"] / o["running"] * 1e6 - o["stages_us"]["sumo_step"] for o in ours]
    change = [n / b for n, b in zip(now, in_run)]
    print(f"    before (--compare), {preset}: b/a {med(ratio):.3f} {spread(ratio)}; "
          f"Controller.step {med(step):.3f} us per vehicle {spread(step)}; ours around it "
          f"in the run {med(in_run):.3f} {spread(in_run)}; now/before, paired by repeat, "
          f"{med(change):.3f} {spread(change)}")


def report_size(size: int, runs: dict, targets: list) -> None:
    plain = runs["plain"]
    n_rep = len(plain)
    print(f"\n== about {size:,} vehicles ({n_rep} interleaved repeats; medians [min–max]) ==")
    a = [r["step_s"] * 1e3 for r in plain]
    print(f"(a) plain libsumo: {med(a):8.2f} ms/step {spread(a, '{:.2f}')}, running "
          f"{med([r['running'] for r in plain]):.0f}, peak RSS "
          f"{med([r['rss'] for r in plain]) / med([r['running'] for r in plain]) / 1024:.1f} "
          f"KiB per running vehicle")
    if runs.get("plain_again"):
        aa = [b["step_s"] / p["step_s"] for b, p in zip(runs["plain_again"], plain)]
        print(f"    a second plain process in the same lockstep, paired by repeat: "
              f"{med(aa):.3f} {spread(aa)} (how far two identical processes differ)")
    for preset in PRESETS:
        ours, traci = runs[f"ours_{preset}"], runs.get(f"traci_{preset}", [])
        b = [r["step_s"] * 1e3 for r in ours]
        ratio = [o["step_s"] / p["step_s"] for o, p in zip(ours, plain)]
        added = [(o["step_s"] - p["step_s"]) / o["running"] * 1e6 for o, p in zip(ours, plain)]
        floor = [o["floor_us"] for o in ours]
        over_floor = [x / fl for x, fl in zip(added, floor)]
        rss = [o["rss"] / o["running"] / 1024 for o in ours]
        rss_added = [(o["rss"] - p["rss"]) / o["running"] / 1024 for o, p in zip(ours, plain)]
        own = [o["own_bytes_per_vehicle"] for o in ours]
        in_run = [o["step_s"] / o["running"] * 1e6 - o["stages_us"]["sumo_step"] for o in ours]
        print(f"(b) ours, {preset:8s}: {med(b):8.2f} ms/step {spread(b, '{:.2f}')}, running "
              f"{med([r['running'] for r in ours]):.0f}; b/a {med(ratio):.3f} {spread(ratio)}")
        print(f"    added per vehicle-step {med(added):.3f} us {spread(added)}; call floor "
              f"{med(floor):.3f} us {spread(floor)} (getSpeed "
              f"{med([o['get_us'] for o in ours]):.3f} us per vehicle + "
              f"{'setSpeed' if preset == 'paper' else 'setSpeedFactor'} "
              f"{med([o['set_us'] for o in ours]):.3f} us x "
              f"{med([o['sent_per_vehicle_step'] for o in ours]):.3f} sent per vehicle-step); "
              f"added/floor {med(over_floor):.2f} {spread(over_floor, '{:.2f}')}")
        cx = [o["floor_cx_us"] for o in ours if "floor_cx_us" in o]
        print(f"    the controller's calls: {', '.join(sorted({o['calls'] for o in ours}))}"
              + (f"; the floor's calls from its C++ loop {med(cx):.3f} us {spread(cx)}, "
                 f"{med(cx) / med(floor):.2f}x the floor from Python" if cx else ""))
        if traci:
            c_added = [(t["step_s"] * 1e3 - med(a)) / t["running"] * 1e3 for t in traci]
            print(f"(c) naive TraCI, {preset:8s}: "
                  f"{med([t['step_s'] * 1e3 for t in traci]):8.2f} ms/step; added per "
                  f"vehicle-step {med(c_added):.2f} us {spread(c_added, '{:.2f}')} (the peer's "
                  f"figure: {med(c_added) / med(in_run):.0f}x ours in the run)")
        print(f"    memory: peak RSS {med(rss):.1f} KiB per running vehicle {spread(rss, '{:.1f}')}"
              f", {med(rss_added):+.2f} KiB over plain {spread(rss_added, '{:+.2f}')}; the "
              f"controller's own arrays {med(own):.0f} B per vehicle")
        print(f"    per-stage profile [us per vehicle-step] ({preset}):")
        stage = {m: [o["stages_us"].get(m, 0.0) for o in ours] for m in WRAPPED}
        for label, methods in STAGES.items():
            x = [sum(o["stages_us"].get(m, 0.0) for m in methods) for o in ours]
            print(f"      {label:52s} {med(x):7.3f} {spread(x)}")
        other = [o["stages_us"]["step"] - sum(o["stages_us"].get(m, 0.0)
                                              for ms in STAGES.values() for m in ms)
                 for o in ours]
        print(f"      {'rest of Controller.step':52s} {med(other):7.3f} {spread(other)}")
        sess = [x - o["stages_us"]["step"] for x, o in zip(in_run, ours)]
        print(f"      {'Session.step around the controller':52s} {med(sess):7.3f} {spread(sess)}")
        print(f"      {'Controller.step':52s} {med(stage['step']):7.3f} {spread(stage['step'])}")
        if runs.get(f"before_{preset}"):
            report_before(preset, ours, runs[f"before_{preset}"], plain)
        sumo_in = [o["stages_us"]["sumo_step"] for o in ours]
        sumo_plain = [p["step_s"] / p["running"] * 1e6 for p in plain]
        print(f"    in the same run: SUMO's own step {med(sumo_in):.3f} us per vehicle "
              f"{spread(sumo_in)} (plain's {med(sumo_plain):.3f} {spread(sumo_plain)}), ours "
              f"around it {med(in_run):.3f} us per vehicle-step {spread(in_run)}, "
              f"{med([x / f for x, f in zip(in_run, floor)]):.2f}x the floor")
        # the cross-process figures swing with the machine's load; a target counts as met
        # only if every estimate meets it: the median of the paired ratios, the ratio of the
        # medians, and plain's step plus the added time measured inside the run
        plain_us = med([p["step_s"] / p["running"] * 1e6 for p in plain])
        ratios = (med(ratio), med(b) / med(a), (plain_us + med(in_run)) / plain_us)
        floors = (med(over_floor), med(in_run) / med(floor))
        print(f"    estimates: b/a {' | '.join(f'{x:.3f}' for x in ratios)} (paired median | "
              f"medians | plain + in-run added); added/floor "
              f"{' | '.join(f'{x:.2f}' for x in floors)} (paired | in-run)")
        # how much of the ratio target the calls the controller can't avoid take on their own
        print(f"    the call floor alone: plain + floor = "
              f"{(plain_us + med(floor)) / plain_us:.3f}x plain (target "
              f"{TARGET_RATIO[size]})")
        targets.append((f"controller_over_plain_{size}_{preset}", max(ratios),
                        f"<= {TARGET_RATIO[size]}", max(ratios) <= TARGET_RATIO[size]))
        targets.append((f"added_over_call_floor_{size}_{preset}", max(floors),
                        f"<= {TARGET_FLOOR_X}", max(floors) <= TARGET_FLOOR_X))
        targets.append((f"controller_arrays_bytes_per_vehicle_{size}_{preset}", med(own),
                        f"< {TARGET_ARRAY_BYTES}", med(own) < TARGET_ARRAY_BYTES))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="*", default=list(SIZES))
    ap.add_argument("--repeats", type=int, default=5, help="interleaved fresh-process repeats")
    ap.add_argument("--no-traci", action="store_true", help="leave out (c)")
    ap.add_argument("--state-dir", type=Path, help="keep the grids and their warmed-up states "
                    "here, and reuse them when there (the code compared doesn't change them)")
    ap.add_argument("--raw", type=Path, help="write every child's figures here (JSON)")
    ap.add_argument("--compare", type=Path, help="also time (b) with this other checkout's "
                    "controller (this bench's child importing it), in the same lockstep")
    ap.add_argument("--child", nargs="+", help=argparse.SUPPRESS)
    ap.add_argument("--gate", help=argparse.SUPPRESS)  # a lockstep child's pipes
    ap.add_argument("--package", help=argparse.SUPPRESS)  # the checkout a child imports
    args = ap.parse_args(argv)
    if args.child:
        if args.package:
            sys.path.insert(0, args.package)
        what, *rest = args.child
        if what == "warm":
            r = child_warm(int(rest[0]), Path(rest[1]))
        elif what == "traci":
            r = child_traci(rest[0], int(rest[1]), Path(rest[2]))
        else:
            r = child(what, rest[0], int(rest[1]), Path(rest[2]), Gate(args.gate))
        print(json.dumps(r))
        return 0
    import libsumo
    from gridgen import make_grid
    t_start = time.monotonic()
    print(f"libsumo {libsumo.getVersion()[1]}, {os.cpu_count()} cores, load average at start "
          f"{os.getloadavg()[0]:.2f}" + (f"; before: {args.compare}" if args.compare else ""))
    targets: list = []
    loads: list = []
    raw: dict = {}
    with tempfile.TemporaryDirectory() as tmp:
        for size in args.sizes:
            junctions, vph, flows, *_ = SIZES[size]
            d = (args.state_dir or Path(tmp)) / f"g{size}"
            if not (d / "state.xml.gz").is_file():
                # more origins than gridgen's 60 where given, to fill a large grid
                make_grid(d, junctions=junctions, vehicles_per_hour=vph, end_s=3000,
                          n_flows=flows or 60)
                measure(["warm", str(size), str(d)])
            # plain, ours and (--compare) before in lockstep; TraCI's children on their own
            # a second plain process beside the first: how far two identical processes
            # differ, the noise under every paired ratio (printed, no target)
            together = [("plain", "paper", None), ("plain_again", "paper", None),
                        *(("ours", p, None) for p in PRESETS)]
            if args.compare is not None:
                together += [("before", p, args.compare) for p in PRESETS]
            alone = [] if args.no_traci else list(PRESETS)  # TraCI's presets
            rounds = SIZES[size][5] // 2
            runs = defaultdict(list)
            for rep in range(args.repeats):
                jobs = [([_CHILD_MODE.get(mode, mode), preset, str(size), str(d)], package)
                        for mode, preset, package in together]
                shift = rep % len(jobs)  # who starts each round's turns rotates too
                order = list(range(len(jobs)))[shift:] + list(range(len(jobs)))[:shift]
                with tempfile.TemporaryDirectory() as lock_tmp:
                    results = _Lockstep([jobs[i] for i in order], Path(lock_tmp)).run(rounds)
                for i, r in zip(order, results):
                    mode, preset, _ = together[i]
                    loads.append(r["load"])
                    runs[mode if mode.startswith("plain") else f"{mode}_{preset}"].append(r)
                for preset in alone[rep % 2:] + alone[:rep % 2]:
                    r = measure(["traci", preset, str(size), str(d)])
                    loads.append(r["load"])
                    runs[f"traci_{preset}"].append(r)
            report_size(size, runs, targets)
            raw[size] = runs
    print(f"\nload average (1 min) during the runs: median {med(loads):.2f}, max {max(loads):.2f} "
          f"on {os.cpu_count()} cores; bench took {time.monotonic() - t_start:.0f} s")
    if args.raw is not None:
        args.raw.write_text(json.dumps(raw, indent=1))
    for name, x, target, ok in targets:
        print(f"TARGET {name}: measured {x:.3f}, target {target}, {'met' if ok else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
