"""How much slower is Python's work just after SUMO's step than the same work repeated?

A diagnostic for issue 15, with no target.  Inside the controller's run, small numpy calls
take many times what they take in a loop (``Fleet.rows_of`` on a step's arrivals: tens of µs
against about 2).  This script steps a saved bench grid with libsumo and, after each
``simulationStep``, times each probe twice in a row: the first run finds the caches as SUMO's
step left them, the second finds them warm.  The difference is the price of touching code and
data again after SUMO, which any controller pays once per distinct thing it touches per step.
Sixteen numpy calls are timed on fleet-size arrays, then the same calls on other arrays: the
second set finds the code warm (the first just ran it) and its data as cold, which splits
the price into its code and its data parts.

With ``--one-per-step`` each step runs one probe (in turn), so that every probe is the first
thing after SUMO's step, as a controller's first piece of work is.  The probes then include
one call of a compiled loop (``step_kernels.moved_on`` on 3 rows), one call of the C++
loop's extension (``send_speeds`` with no vehicles), one small ``np.array`` and a loop of
Python over a dict: what each kind of piece costs a step, cold, and again.

Needs the grids that ``controller_overhead.py --state-dir DIR`` saves.

Run: python bench/cold_after_step.py --state-dir /tmp/ctrl_bench_states [--size 1000]
                                     [--one-per-step]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import controller_overhead as co  # noqa: E402  (the grids, sizes and scenario of that bench)


def _sixteen_calls(a, b, idx, table, acc):
    """Sixteen distinct small numpy calls, of the kinds a controller's step makes."""
    import numpy as np
    x = a >= b
    y = np.flatnonzero(x)
    w = np.minimum(a * 2.0 + b, 3.0)
    np.add.at(acc, idx, a)
    return (table[idx], np.where(x, a, b), np.clip(a, 0.1, 0.9), (np.abs(a - b) > 0.5).any(),
            np.concatenate([a, b]), np.take(table, idx), np.maximum(w, 0.0), np.isnan(b),
            a[y], np.sqrt(b))


def _kinds_of_piece(session, n: int) -> dict:
    """One piece of each kind a controller's step is made of."""
    import numpy as np

    from sumo_mobility.simulation import step_kernels, sumo_calls
    step_kernels.warm()
    rows, route = np.array([3, 50, 400], np.int64), np.zeros(n, np.int64)
    table = {"a": 1, "b": 2}
    out = {"a compiled loop's call (moved_on, 3 rows)":
           lambda: step_kernels.moved_on(rows, rows, route),
           "np.array of 3 ints": lambda: np.array([3, 50, 400], np.int64),
           "a Python loop of 3 dict lookups": lambda: [table[k] for k in ("a", "b", "a")]}
    module, _why = sumo_calls.compiled_module(session.lib)
    if module is not None:
        none, empty = np.zeros(0, np.int64), np.zeros(0)
        out["a call of the C++ loop (send_speeds, no vehicle)"] = \
            lambda: module.send_speeds([], none, empty, empty)
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--state-dir", type=Path, required=True)
    ap.add_argument("--size", type=int, default=1000, choices=sorted(co.SIZES))
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--one-per-step", action="store_true",
                    help="one probe a step, each in turn the first thing after SUMO's step")
    a = ap.parse_args(argv)
    import numpy as np

    from sumo_mobility import simulation
    cfg = a.state_dir / f"g{a.size}"
    session = simulation.Session(co._scenario(cfg, "physical", cfg / "state.xml.gz", 3000),
                                 None, write=False)
    session.start()
    session.adopt_running()
    fleet, lib = session.ctl.fleet, session.lib
    small = np.arange(10.0)
    n = len(fleet)
    rng = np.random.default_rng(1)
    arrays = [(rng.random(n), rng.random(n), rng.integers(0, 1000, n), rng.random(1000),
               np.zeros(5000)) for _ in range(2)]
    probes = {
        "np.add on 10 numbers": lambda: np.add(small, 1.0),
        "16 numpy calls on fleet-size arrays": lambda: _sixteen_calls(*arrays[0]),
        "the same calls on other arrays": lambda: _sixteen_calls(*arrays[1]),
        "Fleet.rows_of of one running vehicle": lambda: fleet.rows_of(fleet.ids[:1]),
        "sum(range(1000)) (pure Python)": lambda: sum(range(1000)),
    }
    if a.one_per_step:
        probes.update(_kinds_of_piece(session, n))
    cold = {k: [] for k in probes}
    warm = {k: [] for k in probes}
    pc = time.perf_counter
    real_step = lib.simulationStep
    step_no = [0]

    class ProbedStep:  # session.lib: SUMO's step, then the probes, then the controller's step
        def __getattr__(self, name):
            return getattr(lib, name)

        def simulationStep(self, *args):
            real_step(*args)
            names = list(probes)
            if a.one_per_step:  # in turn
                names = [names[step_no[0] % len(names)]]
            step_no[0] += 1
            for name in names:
                probe = probes[name]
                t0 = pc()
                probe()
                t1 = pc()
                probe()
                t2 = pc()
                cold[name].append(t1 - t0)
                warm[name].append(t2 - t1)

    session.lib = ProbedStep()
    for _ in range(a.steps):
        session.step()
    session.lib = lib
    session.close()
    print(f"{a.size}-vehicle grid, {a.steps} steps; µs, median [min–max], each probe run "
          f"twice straight after a SUMO step:")
    for name in probes:
        c = [x * 1e6 for x in cold[name]]
        w = [x * 1e6 for x in warm[name]]
        print(f"  {name:50s} first {statistics.median(c):7.2f} [{min(c):.2f}–{max(c):.2f}]"
              f"   again {statistics.median(w):6.2f} [{min(w):.2f}–{max(w):.2f}]"
              f"   ratio {statistics.median(c) / statistics.median(w):5.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
