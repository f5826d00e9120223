"""A fork server for a local batch: one process that has imported what a run needs, once,
and forks one child per run: ``python -m sumo_mobility.studies.forkserver BATCH_PID``.

A run in a fresh Python process spends most of a short run starting: the interpreter, then
numpy, scipy, pandas, sumolib, libsumo and this package (0.7-1.2 s here).  The server pays
that once per batch; each run is then a ``fork`` of it (a few milliseconds), still one
process per run, so a run that crashes (libsumo taking its process down, ``os._exit``, a
segfault) kills only its own process.  libsumo is imported in the server but never started
there: each child starts its own simulation.  Rerun is not imported in the server (its
runtime starts threads at import, and threads don't survive a fork); a run that records
imports it itself.

The child is the run as :mod:`sumo_mobility.studies.worker` runs it: its folder as working
directory, its stderr into the folder's ``stderr.txt``, the heartbeat, the batch's one-thread
environment; it dies with the server (``PR_SET_PDEATHSIG``), and the server dies with the
batch (the same, its stdin closing, and a check of its parent).

The protocol, one JSON object per line.  To the server (its stdin):
``{"run": id, "argv": [SPEC, OUT, DISPATCHED_AT]}`` forks a run;
``{"kill": pid}`` kills one of its runs (only a child not yet reaped: no pid is reused).
From the server (its stdout): ``{"ready": pid, "threads": n, "libsumo_loaded": false}``
once; ``{"run": id, "pid": pid}`` for each fork (``pid`` null, with an ``error``, where the
fork failed); ``{"exit": pid, "rc": rc}`` for each run
that ended, ``rc`` as :class:`subprocess.Popen` gives it (``-N``: killed by signal N).
"""

from __future__ import annotations

import contextlib
import gc
import importlib
import json
import os
import select
import signal
import subprocess
import sys
import threading
import time
import traceback
from pathlib import Path

#: what the server imports before its first fork: everything a run imports (measured by
#: the modules a run adds to sys.modules), but Rerun (see the module's docstring)
PRELOAD = ("numpy", "scipy", "pandas", "pandas.io.formats.csvs", "pyproj", "xml.dom.minidom",
           "xml.sax.expatreader", "sumolib", "sumolib.net", "traci", "libsumo",
           "sumo_mobility.scenario.sweep", "sumo_mobility.simulation",
           "sumo_mobility.simulation.session", "sumo_mobility.simulation.run_folder",
           "sumo_mobility.simulation.step_kernels", "sumo_mobility.simulation._sumo_calls",
           "sumo_mobility.studies.worker")

#: how long the batch waits for the server to have imported everything [s]
READY_TIMEOUT_S = 120.0
#: how long a request for a fork may take to be answered [s]
FORK_TIMEOUT_S = 30.0


class ForkServerError(RuntimeError):
    """The server could not start, or is gone: the batch starts its runs as processes of
    their own instead."""


# -- the server -----------------------------------------------------------------------------

#: the server's end of its pipe to the batch (its stdout, moved aside: anything an import
#: prints goes to stderr, not into the protocol)
_PROTO = 1


def _send(msg: dict) -> None:
    data = (json.dumps(msg) + "\n").encode()
    while data:
        data = data[os.write(_PROTO, data):]


def serve(parent: int) -> int:
    global _PROTO
    _PROTO = os.dup(1)
    os.dup2(2, 1)
    from .worker import _die_with_parent
    _die_with_parent(parent)  # SIGKILL when the batch dies; gone already: exit
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the batch stops us (stdin closing)
    for name in PRELOAD:
        with contextlib.suppress(ImportError):
            importlib.import_module(name)
    with contextlib.suppress(Exception):  # cached: each run records them
        from ..scenario import provenance
        provenance.versions()
    with contextlib.suppress(Exception):  # compiled (or loaded from numba's cache) once here
        from ..simulation import step_kernels
        step_kernels.warm()
    loaded = "libsumo" in sys.modules and sys.modules["libsumo"].isLoaded()
    # what the server holds is never collected, so a child's collections don't scan it (and
    # don't copy every page of it for writing to its GC headers)
    gc.collect()
    gc.freeze()
    wake_r, wake_w = os.pipe()
    for fd in (wake_r, wake_w):
        os.set_blocking(fd, False)
    signal.set_wakeup_fd(wake_w)
    signal.signal(signal.SIGCHLD, lambda *_: None)
    me = os.getpid()
    _send({"ready": me, "threads": len(os.listdir("/proc/self/task")),
           "libsumo_loaded": bool(loaded)})
    live: set[int] = set()
    buf = b""
    try:
        while True:
            try:
                ready, _, _ = select.select([0, wake_r], [], [], 1.0)
            except InterruptedError:
                ready = []
            if wake_r in ready:
                with contextlib.suppress(BlockingIOError):
                    while os.read(wake_r, 512):
                        pass
            _reap(live)
            if os.getppid() != parent:  # the batch is gone (no PDEATHSIG here)
                return 1
            if 0 not in ready:
                continue
            data = os.read(0, 65536)
            if not data:  # the batch closed our stdin: it is done, or gone
                return 0
            buf += data
            while b"\n" in buf:
                line, buf = buf.split(b"\n", 1)
                req = json.loads(line)
                if "log" in req:  # the batch's folder is known now: stderr goes there
                    _log_to(req["log"])
                    continue
                if "kill" in req:
                    if req["kill"] in live:
                        with contextlib.suppress(ProcessLookupError):
                            os.kill(req["kill"], signal.SIGKILL)
                    continue
                sys.stdout.flush()
                sys.stderr.flush()
                try:
                    pid = os.fork()
                except OSError as exc:  # no memory, no pids: this run starts otherwise
                    _send({"run": req["run"], "pid": None, "error": str(exc)})
                    continue
                if pid == 0:
                    _child(req["argv"], me, (wake_r, wake_w, _PROTO))  # never returns
                live.add(pid)
                _send({"run": req["run"], "pid": pid})
    finally:
        for pid in live:  # the batch is done or gone: no run goes on without it
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        for pid in list(live):
            with contextlib.suppress(ChildProcessError):
                os.waitpid(pid, 0)


def _log_to(path: str) -> None:
    """The server's stderr (and its stdout, which imports may print to) into file ``path``,
    from its pipe to the batch; the batch has written what came down the pipe before."""
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
    except OSError as exc:  # the pipe stays: the batch keeps reading it
        print(f"fork server: can't write its log to {path}: {exc}", file=sys.stderr)
        return
    os.dup2(fd, 2)
    os.dup2(fd, 1)
    os.close(fd)


def _reap(live: set[int]) -> None:
    while live:
        try:
            pid, status = os.waitpid(-1, os.WNOHANG)
        except ChildProcessError:
            return
        if pid == 0:
            return
        live.discard(pid)
        _send({"exit": pid, "rc": os.waitstatus_to_exitcode(status)})


def _child(argv: list[str], server: int, fds: tuple[int, ...]) -> None:
    """The forked run: what ``python -m sumo_mobility.studies.worker`` does, in a process
    that has imported it all already."""
    rc = 1
    try:
        signal.set_wakeup_fd(-1)
        for fd in fds:
            os.close(fd)
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        work = Path(argv[1])
        null = os.open(os.devnull, os.O_RDWR)
        err = os.open(work / "stderr.txt", os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        os.dup2(null, 0)
        os.dup2(null, 1)  # the server's pipe to the batch is not ours to write
        os.dup2(err, 2)
        os.close(null)
        os.close(err)
        os.chdir(work)
        from . import worker
        rc = worker.main([*argv[:3], str(server)])
    except SystemExit as exc:
        rc = exc.code if isinstance(exc.code, int) else 1
    except BaseException:  # noqa: BLE001 - reported in the run's stderr, as a process would
        with contextlib.suppress(Exception):
            traceback.print_exc()
        rc = 1
    finally:
        with contextlib.suppress(Exception):
            sys.stdout.flush()
            sys.stderr.flush()
        os._exit(rc)


# -- the batch's side -----------------------------------------------------------------------

class Run:
    """A forked run, as the batch waits on it: the part of :class:`subprocess.Popen` that
    :func:`sumo_mobility.studies.batch.execute` uses (``pid``, ``poll``, ``wait``, ``kill``)."""

    def __init__(self, server: ForkServer):
        self._server = server
        self._forked = threading.Event()
        self._ended = threading.Event()
        self.pid: int | None = None
        self.returncode: int | None = None

    def poll(self) -> int | None:
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        if not self._ended.wait(timeout):
            raise subprocess.TimeoutExpired(f"run {self.pid}", timeout)
        return self.returncode

    def kill(self) -> None:
        if self.returncode is None and self.pid is not None:
            self._server.kill(self.pid)

    def _end(self, rc: int) -> None:
        self.returncode = rc
        self._ended.set()


class ForkServer:
    """The server as the batch holds it: started at construction, waited for there or (with
    ``wait=False``) at :meth:`wait_ready` or the first :meth:`start`, one :meth:`start` per
    run, :meth:`close` at the end of the batch.  Start it from the thread that lives as long
    as the batch: it dies with that thread (PDEATHSIG).

    ``stderr_path``: the server's stderr; None: a pipe read here, until :meth:`log_to` names
    the file (a batch starts its server before it knows its folder, so that the server's
    imports overlap with the sweep's loading)."""

    def __init__(self, env: dict | None = None, stderr_path: Path | None = None,
                 wait: bool = True):
        self._t0 = time.perf_counter()
        self._err = open(stderr_path, "wb") if stderr_path is not None else None
        self._early = bytearray()  # what the pipe brought before log_to (the last bytes)
        try:
            self.proc = subprocess.Popen(
                [sys.executable, "-m", "sumo_mobility.studies.forkserver", str(os.getpid())],
                stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=self._err if self._err is not None else subprocess.PIPE,
                env=env, start_new_session=True, cwd=os.path.abspath(os.sep))
        except OSError as exc:
            self._close_err()
            raise ForkServerError(f"the fork server could not start: {exc}") from exc
        self._lock = threading.Lock()  # the runs' state
        self._wlock = threading.Lock()  # the pipe to the server (never under _lock)
        self._rlock = threading.Lock()  # the wait for its readiness
        self._elock = threading.Lock()  # its stderr, while it comes down the pipe
        self._next = 0
        self._waiting: dict[int, Run] = {}  # request id -> run not yet forked
        self._live: dict[int, Run] = {}  # pid -> run not yet reaped
        self.alive = True
        self.ready = False
        self.startup_s: float | None = None
        self._drainer = None
        if self._err is None:
            self._drainer = threading.Thread(target=self._drain, name="forkserver-stderr",
                                             daemon=True)
            self._drainer.start()
        if wait:
            self.wait_ready()

    def wait_ready(self) -> None:
        """Wait for the server to have imported everything (once); :class:`ForkServerError`
        if it did not start."""
        with self._rlock:
            if self.ready:
                return
            if not self.alive:
                raise ForkServerError("the fork server is gone")
            try:
                line = self._ready_line()
            except BaseException:  # Ctrl-C while it imports: it goes with the batch
                self._kill()
                raise
            try:
                hello = json.loads(line)
                self.pid, self.threads = hello["ready"], hello["threads"]
                self.libsumo_loaded = hello["libsumo_loaded"]
            except (ValueError, KeyError, TypeError):
                self._kill()  # and what it said read to the end
                raise ForkServerError(f"the fork server did not start: {self._said(line)}"
                                      ) from None
            self.startup_s = time.perf_counter() - self._t0
            self.ready = True
            threading.Thread(target=self._read, name="forkserver-reader", daemon=True).start()

    def log_to(self, path: Path) -> None:
        """From now on the server's stderr goes to file ``path``, after what came before."""
        with self._elock:
            if self._err is not None:
                return
            self._err = open(path, "ab")
            self._err.write(self._early)
            self._err.flush()
        self._write({"log": str(path)})

    def _drain(self) -> None:
        """The server's stderr while it is a pipe: kept (the last 64 KiB) until log_to names
        a file, then written there."""
        for chunk in iter(lambda: self.proc.stderr.read1(65536), b""):
            with self._elock:
                if self._err is not None and not self._err.closed:
                    self._err.write(chunk)
                    self._err.flush()
                else:
                    self._early += chunk
                    del self._early[:-65536]

    def _ready_line(self) -> bytes:
        fd = self.proc.stdout.fileno()
        ready, _, _ = select.select([fd], [], [], READY_TIMEOUT_S)
        return self.proc.stdout.readline() if ready else b""

    def _said(self, line: bytes) -> str:
        err = bytes(self._early)
        if self._err is not None:
            with contextlib.suppress(OSError, ValueError):
                if not self._err.closed:
                    self._err.flush()
                err = Path(self._err.name).read_bytes()
        tail = " | ".join(err.decode(errors="replace").strip().splitlines()[-3:])
        return tail or line.decode(errors="replace").strip() or "no answer"

    def start(self, argv: list[str]) -> Run:
        """Fork a run of ``argv`` (SPEC, OUT, DISPATCHED_AT); :class:`ForkServerError` if
        the server is gone."""
        self.wait_ready()
        run = Run(self)
        with self._lock:
            if not self.alive:
                raise ForkServerError("the fork server is gone")
            rid, self._next = self._next, self._next + 1
            self._waiting[rid] = run
        self._write({"run": rid, "argv": argv})
        if not run._forked.wait(FORK_TIMEOUT_S):
            with self._lock:
                self._waiting.pop(rid, None)
            if run.pid is None:  # a server that doesn't answer is ended, a late fork with it
                self.proc.kill()
                raise ForkServerError(f"the fork server did not answer in {FORK_TIMEOUT_S:g} s")
        if run.pid is None:
            raise ForkServerError("the fork server could not fork the run")
        return run

    def kill(self, pid: int) -> None:
        with self._lock:
            ours = self.alive and pid in self._live
        if ours:
            self._write({"kill": pid})

    def _write(self, msg: dict) -> None:
        with self._wlock:
            try:
                self.proc.stdin.write((json.dumps(msg) + "\n").encode())
                self.proc.stdin.flush()
            except (OSError, ValueError):  # its pipe is closed: the reader sees it gone
                pass

    def _read(self) -> None:
        for line in self.proc.stdout:
            try:
                msg = json.loads(line)
            except ValueError:
                continue
            with self._lock:
                if "exit" in msg:
                    run = self._live.pop(msg["exit"], None)
                    if run is not None:
                        run._end(msg["rc"])
                elif "run" in msg:
                    run = self._waiting.pop(msg["run"], None)
                    if run is not None:
                        run.pid = msg["pid"]
                        if run.pid is not None:
                            self._live[run.pid] = run
                        run._forked.set()
        self._gone()

    def _gone(self) -> None:
        """The server ended (or died): its runs died with it (PDEATHSIG)."""
        with self._lock:
            self.alive = False
            for run in self._live.values():
                run._end(-signal.SIGKILL)
            for run in self._waiting.values():
                run._forked.set()
            self._live.clear()
            self._waiting.clear()

    def close(self) -> None:
        """End the server (its runs with it) and wait for it; one still importing is killed
        (nothing of it is needed)."""
        if not self.ready:
            self._kill()
            return
        with self._wlock, contextlib.suppress(OSError, ValueError):
            self.proc.stdin.close()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self._close_err()

    def _kill(self) -> None:
        self.alive = False
        self.proc.kill()
        self.proc.wait()
        with self._wlock, contextlib.suppress(OSError, ValueError):
            self.proc.stdin.close()
        if self._drainer is not None:  # its pipe ends with it: what it said is all read
            self._drainer.join(timeout=READY_TIMEOUT_S)
        self._close_err()

    def _close_err(self) -> None:
        with self._elock:
            if self._err is not None:
                self._err.close()


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    return serve(int(args[0]))


if __name__ == "__main__":
    rc = main()
    # the server holds nothing to write back: no interpreter teardown of every module it
    # imported (a tenth of a second the batch would wait for at its end)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(rc)
