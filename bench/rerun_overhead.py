"""Cost of Rerun logging at its default settings, measured inside one simulation.

Run: python bench/rerun_overhead.py [--blocks 12] [--block-steps 64]

Plain stepping of one and the same state varies 6-14 ms per step between processes on
this machine, far more than the cost being measured, so comparing whole runs (even the
fastest of several) mostly measures the machine.  This bench therefore runs one warmed-up
generated grid (about 1,000 vehicles running) and switches logging on and off in blocks
of steps, in the order on, off, off, on, on, off, ... (ABBA, so that a slow drift in the
traffic or the machine cancels).  Logging is at its default settings (a .rrd file,
vehicles every 2nd step, 50 vehicle series).  Each "on" block ends by sending its
buffered vehicle frames and waiting until the recording stream has encoded and written
everything (``flush``), so the stream's background work is charged to the block that
caused it; a real run never waits like this, so the figure is an upper bound.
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


def _switch(session, logger) -> None:
    """Connect (logger) or disconnect (None) the Rerun logger of a running session."""
    session.logger = session.ctl.logger = logger
    session.trav.on_exit = logger.log_traversal if logger is not None else None


def measure(cfg_dir: Path, blocks: int, block_steps: int) -> dict:
    from sumo_mobility import simulation
    from sumo_mobility.scenario import with_changes
    from sumo_mobility.simulation.rerun_log import RerunOptions
    _, _, warm, _ = SIZES[1000]
    steps = blocks * block_steps
    s = with_changes(_scenario(cfg_dir, warm + steps + 10), rerun=RerunOptions(mode="save"))
    out = Path(tempfile.mkdtemp(prefix="rrd_bench_"))
    session = simulation.Session(s, out, write=True)
    session.start()
    logger = session.logger
    for _ in range(warm):
        session.lib.simulationStep()
    session.adopt_running()
    wall = {True: 0.0, False: 0.0}
    cpu = {True: 0.0, False: 0.0}
    running = 0
    for b in range(blocks):
        on = (b % 4) in (0, 3)
        _switch(session, logger if on else None)
        t0, c0 = time.perf_counter(), time.process_time()
        for _ in range(block_steps):
            session.step()
            running += len(session.ctl.fleet)
        if on:
            logger._send_frames()
            logger.rec.flush()
        wall[on] += time.perf_counter() - t0
        cpu[on] += time.process_time() - c0
    _switch(session, logger)
    session.close()
    session.result()  # flushes and closes the .rrd
    size = sum(p.stat().st_size for p in out.glob("*.rrd"))
    shutil.rmtree(out)
    on_steps = sum(block_steps for b in range(blocks) if (b % 4) in (0, 3))
    return {"on_ms": wall[True] / on_steps * 1e3,
            "off_ms": wall[False] / (steps - on_steps) * 1e3,
            "on_cpu_ms": cpu[True] / on_steps * 1e3,
            "off_cpu_ms": cpu[False] / (steps - on_steps) * 1e3,
            "mean_running": running / steps, "rrd_bytes": size, "on_steps": on_steps}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--blocks", type=int, default=12, help="a multiple of 4 [-]")
    ap.add_argument("--block-steps", type=int, default=64)
    args = ap.parse_args(argv)
    if args.blocks % 4:
        ap.error("--blocks must be a multiple of 4 (ABBA order)")
    from gridgen import make_grid
    junctions, vph, warm, _ = SIZES[1000]
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "grid"
        end = warm + args.blocks * args.block_steps + 10
        make_grid(d, junctions=junctions, vehicles_per_hour=vph, end_s=end)
        m = measure(d, args.blocks, args.block_steps)
    added = m["on_ms"] / m["off_ms"] - 1.0
    mb = m["rrd_bytes"] / 1e6
    print(f"~{m['mean_running']:.0f} vehicles running, {args.blocks} blocks of "
          f"{args.block_steps} steps (ABBA): logging off {m['off_ms']:.2f} ms/step, "
          f"on {m['on_ms']:.2f} ms/step")
    print(f"process CPU time (all threads): off {m['off_cpu_ms']:.2f}, on "
          f"{m['on_cpu_ms']:.2f} ms/step; .rrd {mb:.1f} MB for {m['on_steps']} logged steps")
    print(f"TARGET rerun_logging_added: measured {added:.3f}, target <= {TARGET}, "
          f"{'met' if added <= TARGET else 'missed'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
