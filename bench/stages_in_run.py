"""Stages 1 and 2 inside one run: the numpy way they were against the compiled way now.

A diagnostic for issue 15, with no target.  Between fresh processes this machine's speed
swings by a fifth, more than one stage's change.  This script compares inside one
simulation instead: it steps a saved bench grid with the controller and, step by step,
alternates two ways of doing the same work, which leave the fleet in the same state either
way (every other step does both, untimed, and checks that):

    rows       the arrivals' rows: ``searchsorted`` of their departure serials in the
               fleet's serial column and a sort (before), against bisection of a Python
               list of the serials (``Fleet.rows_of`` now)
    compaction the fleet's blocks lose the arrivals' rows: a numpy slice assignment per run
               of rows and block (before), against one compiled loop
               (``step_kernels.compact_rows``, ``Fleet.drop`` now)
    first look stage 2 and stage 3's first look (each vehicle's speed and odometer, and the
               next edge of those past their edge's end): getSpeed from the C++ loop, then
               three compiled loops (``step_kernels.odometers``, ``past_edge_end``,
               ``moved_on``) and the few route-index and lane getters (before, the calls
               of ``PythonCalls.sense`` with the loop's getSpeed), against one call of the
               C++ loop (``CompiledCalls.sense``, ``Controller.sumo_speeds`` now)

Each is timed just after SUMO's step, where the controller meets it.  Prints the median
over the steps of each way [µs per step] and their ratio.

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


def rows_before(serial_of: dict, serial_column: np.ndarray, ids) -> np.ndarray:
    """The rows of ``ids`` as found before: searchsorted of their serials in the fleet's
    serial column (then an int64 column of its blocks), then sorted."""
    wanted = np.array([serial_of[v] for v in ids if v in serial_of], np.int64)
    return np.sort(np.searchsorted(serial_column, wanted))


def slide_before(blocks: dict, gone: np.ndarray, n: int) -> None:
    """The fleet's blocks lose rows ``gone`` as before: a slice assignment per run and block."""
    starts = (gone + 1).tolist()
    at = starts[0] - 1
    for a, b in zip(starts, gone[1:].tolist() + [n]):
        if b > a:
            for key, blk in blocks.items():
                if key == "z":
                    blk[at:at + b - a] = blk[a:b]
                else:
                    blk[:, at:at + b - a] = blk[:, a:b]
            at += b - a


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--state-dir", type=Path, required=True)
    ap.add_argument("--size", type=int, default=1000, choices=sorted(co.SIZES))
    ap.add_argument("--preset", default="physical", choices=co.PRESETS)
    ap.add_argument("--steps", type=int, default=240)
    a = ap.parse_args(argv)
    from sumo_mobility import simulation
    from sumo_mobility.simulation import controller as controller_mod
    from sumo_mobility.simulation import fleet as fleet_mod
    from sumo_mobility.simulation import sumo_calls

    cfg = a.state_dir / f"g{a.size}"
    session = simulation.Session(co._scenario(cfg, a.preset, cfg / "state.xml.gz", 3000), None,
                                 write=False)
    pc = time.perf_counter
    times: dict = {f"{what} {way}": [] for what in ("rows", "compaction", "first look")
                   for way in ("before", "now")}
    way = ["now"]
    real_rows_of, real_drop = fleet_mod.Fleet.rows_of, fleet_mod.Fleet.drop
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
        if way[0] == "check":  # both ways, the one before on copies of the columns it writes
            twin = SimpleNamespace(ids=f.ids, v_prev=f.v_prev, odo=f.odo.copy(),
                                   end_odo=f.end_odo, polling=f.polling.copy(),
                                   corridors=f.corridors, route_index=f.route_index)
            want = before["calls"].sense(twin, dt, ballistic)
            seen = self.calls.sense(f, dt, ballistic)
            if not (all(np.array_equal(a, b) for a, b in zip(seen, want))
                    and np.array_equal(f.odo, twin.odo)
                    and np.array_equal(f.polling, twin.polling)):
                raise SystemExit("the two ways give different first looks")
            return seen
        calls = before["calls"] if way[0] == "before" else self.calls
        t0 = pc()
        seen = calls.sense(f, dt, ballistic)
        times[f"first look {way[0]}"].append(pc() - t0)
        return seen

    def rows_of(self, ids):
        if way[0] == "check":
            rows = real_rows_of(self, ids)
            if not np.array_equal(rows, rows_before(self._serial_of,
                                                    np.array(self._serials), ids)):
                raise SystemExit(f"the two ways find different rows for {list(ids)}")
            return rows
        column = np.array(self._serials, np.int64)  # untimed: before, the fleet held it
        t0 = pc()
        rows = rows_before(self._serial_of, column, ids) if way[0] == "before" else \
            real_rows_of(self, ids)
        times[f"rows {way[0]}"].append(pc() - t0)
        return rows

    def drop(self, gone):
        gone = np.asarray(gone, np.int64)
        if not gone.size:
            return
        n = self._n
        if way[0] == "check":  # both ways on copies of the blocks: the same rows left
            ours = {k: b.copy() for k, b in self._blocks.items()}
            slide_before(ours, gone, n)
            real_drop(self, gone)
            m = len(self)
            for k, b in self._blocks.items():
                if not np.array_equal(b[:m] if k == "z" else b[:, :m],
                                      ours[k][:m] if k == "z" else ours[k][:, :m],
                                      equal_nan=b.dtype.kind == "f"):  # NaN: none sent yet
                    raise SystemExit(f"the two compactions differ in block {k}")
            return
        t0 = pc()
        if way[0] == "before":
            slide_before(self._blocks, gone, n)
        else:
            blocks = self._blocks
            self._kernels.compact_rows(blocks["z"], blocks[np.float64], blocks[np.int64],
                                       blocks[np.bool_], gone, n)
        times[f"compaction {way[0]}"].append(pc() - t0)
        ids, serial_of, serials = self.ids, self._serial_of, self._serials
        for i in reversed(gone.tolist()):  # the lists and views, as Fleet.drop keeps them
            del serial_of[ids[i]]
            del ids[i]
            del serials[i]
        self.__dict__["_n"] = n - gone.size
        self._views()

    session.start()
    session.adopt_running()
    for _ in range(4):  # settle (and load the compiled loops)
        session.step()
    fleet_mod.Fleet.rows_of, fleet_mod.Fleet.drop = rows_of, drop
    controller_mod.Controller.sumo_speeds = sumo_speeds
    try:
        for k in range(a.steps):  # before, check, now, check, …
            way[0] = ("before", "check", "now", "check")[k % 4]
            session.step()
    finally:
        fleet_mod.Fleet.rows_of, fleet_mod.Fleet.drop = real_rows_of, real_drop
        controller_mod.Controller.sumo_speeds = real_speeds
        session.close()
    print(f"{a.size} vehicles, {a.preset}, {a.steps} steps (a quarter each way, timed; half "
          f"checked); just after SUMO's step, "
          f"median µs per step [min–max]:")
    for what in ("rows", "compaction", "first look"):
        b, n = times[f"{what} before"], times[f"{what} now"]
        print(f"  {what:10s} before {statistics.median(b) * 1e6:7.1f} [{min(b) * 1e6:.1f}–"
              f"{max(b) * 1e6:.1f}] ({len(b)} steps), now {statistics.median(n) * 1e6:7.1f} "
              f"[{min(n) * 1e6:.1f}–{max(n) * 1e6:.1f}] ({len(n)}); now/before "
              f"{statistics.median(n) / statistics.median(b):.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
