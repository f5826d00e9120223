"""One batch run in a process of its own:
``python -m sumo_mobility.studies.worker SPEC OUT [SPAWNED_AT [BATCH_PID]]``.

A local batch forks it from its fork server (:mod:`sumo_mobility.studies.forkserver`),
which calls :func:`main` in the child; a Dask task starts it as that command.

libsumo runs one simulation per process and can take the whole process down with it, so
the batch runner starts this for every run and reads what it leaves in OUT:
``result.json`` (written last: its presence means the run is complete) with the run's
tables beside it, or ``error.json`` when the run raised.  A process that dies leaves
neither; the runner then records how it died.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import threading
import time
import traceback
from pathlib import Path

from ..scenario.sweep import HEARTBEAT_S


def _die_with_parent(parent: int | None) -> None:
    """Linux: take this process down when the batch that started it dies, so a killed
    batch leaves no run going on behind it.  ``parent`` is the batch's pid: a parent
    already gone shows as another (often 1, or a subreaper), while a batch that is
    itself pid 1 (a container's entry point) is no reason to stop."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass  # no prctl (macOS): the heartbeat's check below still ends us
    if _orphaned(parent):
        os._exit(1)


def _orphaned(parent: int | None) -> bool:
    return parent is not None and os.getppid() != parent


#: the file a run's process touches every HEARTBEAT_S while it is alive and able to run
#: Python: SUMO holds the interpreter through each of its calls, so a SUMO stuck in one
#: call stops the beat, and the batch (:func:`sumo_mobility.studies.batch.execute`) kills the run
HEARTBEAT_FILE = "heartbeat"


def _beat(path: Path, parent: int | None) -> None:
    """Touch ``path`` every HEARTBEAT_S, in a daemon thread, for as long as we live and
    the batch that started us does."""
    def beat():
        while True:
            if _orphaned(parent):  # where PR_SET_PDEATHSIG doesn't exist
                os._exit(1)
            try:
                path.touch()
            except OSError:  # a full disk, say: the run itself will report it
                pass
            time.sleep(HEARTBEAT_S)
    threading.Thread(target=beat, name="heartbeat", daemon=True).start()


def write_json(path: Path, data: dict) -> None:
    """Atomically: a temporary file, then a rename."""
    tmp = path.with_name(path.name + ".part")
    tmp.write_text(json.dumps(data, indent=2, default=str) + "\n")
    os.replace(tmp, path)


def run_spec(spec: dict, out: Path, spawned_at: float) -> dict:
    from .. import simulation
    from ..scenario.sweep import RunSpec
    rs = RunSpec.from_json(spec)
    if rs.error:
        raise RuntimeError(rs.error)
    s = rs.scenario()
    r = simulation.run(s, out, force=True)  # the batch owns this folder and its files
    st = r.stats.as_dict()
    return {"run_id": rs.run_id, "status": "ok", "pid": os.getpid(),
            "started_at": spawned_at, "finished_at": time.time(),
            # from the run's dispatch to its first simulationStep: the process (or its
            # fork), imports, the scenario, the Session, SUMO loading network and demand
            "startup_s": r.stats.first_step_at - spawned_at,
            "stats": st}


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    spec_path, out = Path(args[0]), Path(args[1])
    spawned_at = float(args[2]) if len(args) > 2 else time.time()
    parent = int(args[3]) if len(args) > 3 else None
    _die_with_parent(parent)
    _beat(out / HEARTBEAT_FILE, parent)
    spec = json.loads(spec_path.read_text())
    try:
        result = run_spec(spec, out, spawned_at)
    except Exception as exc:  # recorded by the runner with the run's settings
        write_json(out / "error.json", {
            "run_id": spec["run_id"], "status": "failed", "error": f"{type(exc).__name__}: {exc}",
            "traceback": traceback.format_exc(limit=8)})
        return 1
    write_json(out / "result.json", result)
    return 0


if __name__ == "__main__":
    sys.exit(main())
