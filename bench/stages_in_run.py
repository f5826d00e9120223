"""Stages 1 and 2 inside one run: the way they were done against the way they are now.

A diagnostic for issue 15, with no target.  Between fresh processes this machine's speed
swings by a fifth, more than one stage's change.  This script compares inside one
simulation instead: it steps a saved bench grid with the controller and, step by step,
alternates two ways of doing the same work, which leave the fleet in the same state either
way (every other step does both, untimed, and checks that):

    rows       the arrivals' rows: bisection of a Python list of the fleet's departure
               serials, and a sort (before: ``Fleet.rows_of`` without the extension),
               against one call of the extension ``_fleet_rows`` (now)
    drop       the arrivals' rows leave the fleet: the lists' deletions and one compiled loop
               for the blocks (``step_kernels.compact_rows``; before: ``Fleet.drop``
               without the extension), against one call of the extension (now), with
               the column views made by each way's rule (below)
    departing  a departure's seven getters (type, route, route index, lane position,
               speed, lane, speed factor), per departing vehicle: SWIG's bindings from
               Python (before: ``PythonCalls.departing``), against the C++ loop (now)
    views      the fleet's column views after its size changed: made anew, 30-odd numpy
               calls (before: ``Fleet._views`` with an empty cache), against those kept
               for that size (now; the cache filled by the steps before, as in a run)
    first look stage 2 and stage 3 up to the corridors' events (each vehicle's speed and
               odometer, the next edge of those past their edge's end, and those that
               moved on entered onto it): getSpeed from the C++ loop, then three compiled
               loops (``step_kernels.odometers``, ``past_edge_end``, ``moved_on``), the
               few route-index and lane getters, Python's lookups of the movers' edges
               and lanes and a fourth compiled loop (``enter_edges``) (before: the calls
               of ``PythonCalls.sense`` with the loop's getSpeed), against one call of
               the C++ loop (``CompiledCalls.sense``, ``Controller.sumo_speeds`` now)

Each is timed just after SUMO's step, where the controller meets it.  Prints the median
over the steps of each way [µs per step; departing: per departing vehicle] and their ratio.

Needs the grids that ``controller_overhead.py --state-dir DIR`` saves.

Run: python bench/stages_in_run.py --state-dir /tmp/ctrl_bench_states [--size 1000]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path
from types import SimpleNamespace

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import controller_overhead as co  # noqa: E402  (the grids, sizes and scenario of that bench)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--state-dir", type=Path, required=True)
    ap.add_argument("--size", type=int, default=1000, choices=sorted(co.SIZES))
    ap.add_argument("--preset", default="physical", choices=co.PRESETS)
    ap.add_argument("--steps", type=int, default=240)
    ap.add_argument("--settle", type=int, default=100, help="steps before the timed ones")
    a = ap.parse_args(argv)
    from sumo_mobility import simulation
    from sumo_mobility.simulation import controller as controller_mod
    from sumo_mobility.simulation import fleet as fleet_mod
    from sumo_mobility.simulation import sumo_calls

    cfg = a.state_dir / f"g{a.size}"
    session = simulation.Session(co._scenario(cfg, a.preset, cfg / "state.xml.gz", 3000), None,
                                 write=False)
    pc = time.perf_counter
    times: dict = {f"{what} {way}": [] for what in ("rows", "drop", "views", "departing",
                                                    "first look")
                   for way in ("before", "now")}
    way = ["now"]
    real_rows_of, real_drop = fleet_mod.Fleet.rows_of, fleet_mod.Fleet.drop
    real_views = fleet_mod.Fleet._views
    real_speeds = controller_mod.Controller.sumo_speeds
    before = {}  # the first look's calls before, made once the run has its calls

    class Before(sumo_calls.PythonCalls):  # the five pieces, getSpeed from the C++ loop
        def __init__(self, lib, compiled):
            super().__init__(lib)
            self.get_speeds = compiled.get_speeds

    def sumo_speeds(self):
        f, dt, ballistic = self.fleet, self.dt, self.ballistic
        if "calls" not in before:
            if self.calls.kind != "compiled":
                raise SystemExit("the first look needs the C++ loop: build the extension")
            before["calls"] = Before(self.lib, self.calls)
        written = ("odo", "end_odo", "polling", "route_index", "edge", "entry_odo")
        if way[0] == "check":  # both ways, the one before on copies of the columns it writes
            twin = SimpleNamespace(ids=f.ids, v_prev=f.v_prev, corridors=f.corridors,
                                   **{c: getattr(f, c).copy() for c in written})
            want = before["calls"].sense(twin, dt, ballistic, self.tracks)
            seen = self.calls.sense(f, dt, ballistic, self.tracks)
            if not (all(np.array_equal(a, b) for a, b in zip(seen[:3], want[:3]))
                    and seen[3:] == want[3:]
                    and all(np.array_equal(getattr(f, c), getattr(twin, c)) for c in written)):
                raise SystemExit("the two ways give different first looks")
            return seen
        calls = before["calls"] if way[0] == "before" else self.calls
        t0 = pc()
        seen = calls.sense(f, dt, ballistic, self.tracks)
        times[f"first look {way[0]}"].append(pc() - t0)
        return seen

    def python_way(fleet, on: bool) -> None:  # the fleet without the extension, or back
        fleet.__dict__["_native"] = None if on else fleet_mod._fleet_rows

    def rows_of(self, ids):
        if way[0] == "check":
            rows = real_rows_of(self, ids)
            python_way(self, True)
            want = real_rows_of(self, ids)
            python_way(self, False)
            if rows != want:
                raise SystemExit(f"the two ways find different rows for {list(ids)}")
            return rows
        python_way(self, way[0] == "before")
        t0 = pc()
        rows = real_rows_of(self, ids)
        times[f"rows {way[0]}"].append(pc() - t0)
        python_way(self, False)
        return rows

    def drop(self, gone):
        if not len(gone):
            return
        if way[0] == "check":  # both ways, the Python one on copies: the same fleet left
            twin = SimpleNamespace(ids=list(self.ids), _serials=list(self._serials),
                                   _serial_of=dict(self._serial_of), _kernels=self._kernels,
                                   _blocks={k: b.copy() for k, b in self._blocks.items()})
            n = len(self)
            fleet_mod.Fleet._drop_in_python(twin, np.asarray(gone, np.int64), n)
            real_drop(self, gone)
            m = len(self)
            if (twin.ids, twin._serials, twin._serial_of) != (self.ids, self._serials,
                                                               self._serial_of):
                raise SystemExit("the two drops leave different lists")
            for k, b in self._blocks.items():
                if not np.array_equal(b[:m] if k == "z" else b[:, :m],
                                      twin._blocks[k][:m] if k == "z" else
                                      twin._blocks[k][:, :m],
                                      equal_nan=b.dtype.kind == "f"):  # NaN: none sent yet
                    raise SystemExit(f"the two drops differ in block {k}")
            return
        python_way(self, way[0] == "before")
        t0 = pc()
        real_drop(self, gone)
        times[f"drop {way[0]}"].append(pc() - t0)
        python_way(self, False)

    def views(self):
        if way[0] == "check":
            return real_views(self)
        kept = self._view_cache
        if way[0] == "before":  # made anew: an empty cache for this call, the kept one back
            self.__dict__["_view_cache"] = {}
        t0 = pc()
        real_views(self)
        times[f"views {way[0]}"].append(pc() - t0)
        self.__dict__["_view_cache"] = kept

    class Departing:  # the run's calls, a departure's getters timed each way
        def __init__(self, compiled, python):
            self.compiled, self.python = compiled, python

        def __getattr__(self, name):
            return getattr(self.compiled, name)

        def departing(self, ids):
            if way[0] == "check":
                got = self.compiled.departing(ids)
                if got != self.python.departing(ids):
                    raise SystemExit(f"the two ways get different departures {list(ids)}")
                return got
            t0 = pc()
            got = (self.python if way[0] == "before" else self.compiled).departing(ids)
            times[f"departing {way[0]}"].append((pc() - t0) / len(ids))
            return got

    session.start()
    session.adopt_running()
    session.ctl.calls = Departing(session.ctl.calls, sumo_calls.PythonCalls(session.lib))
    if session.ctl.fleet.kind != "compiled":
        raise SystemExit("rows and drop need the extension _fleet_rows: build it")
    for _ in range(a.settle):  # settle (the compiled loops loaded, the views' cache filled)
        session.step()
    fleet_mod.Fleet.rows_of, fleet_mod.Fleet.drop = rows_of, drop
    fleet_mod.Fleet._views = views
    controller_mod.Controller.sumo_speeds = sumo_speeds
    try:
        for k in range(a.steps):  # before, check, now, check, …
            way[0] = ("before", "check", "now", "check")[k % 4]
            session.step()
    finally:
        fleet_mod.Fleet.rows_of, fleet_mod.Fleet.drop = real_rows_of, real_drop
        fleet_mod.Fleet._views = real_views
        controller_mod.Controller.sumo_speeds = real_speeds
        session.close()
    print(f"{a.size} vehicles, {a.preset}, {a.steps} steps (a quarter each way, timed; half "
          f"checked); just after SUMO's step, "
          f"median µs per step [min–max]:")
    for what in ("rows", "drop", "views", "departing", "first look"):
        b, n = times[f"{what} before"], times[f"{what} now"]
        print(f"  {what:10s} before {statistics.median(b) * 1e6:7.1f} [{min(b) * 1e6:.1f}–"
              f"{max(b) * 1e6:.1f}] ({len(b)} steps), now {statistics.median(n) * 1e6:7.1f} "
              f"[{min(n) * 1e6:.1f}–{max(n) * 1e6:.1f}] ({len(n)}); now/before "
              f"{statistics.median(n) / statistics.median(b):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
