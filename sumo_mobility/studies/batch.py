"""Batch runs of a sweep: every run in a process of its own, here or on a Dask cluster.

Output folder::

    plan.json                 the sweep's runs, their ids and settings
    runs/<run id>/            one complete run: result.json (written last), the run's
                              corridor_summary.csv, travel_times.csv, run_stats.json,
                              spec.json (what it ran) and SUMO's stderr
    failed/<run id>.json      a run that failed: its settings, the error, how long it took
    manifest.csv, .json       every run of the plan: status, duration, start-up, error
    results.csv, .parquet     one row per complete run and corridor
    .lock                     while a batch works in the folder: its pid, host and start
                              time (:class:`FolderLock`); a second batch is refused

A run is worked on in ``.work/`` and moved into ``runs/`` by one rename when it is
complete, so a batch killed at any moment leaves only complete runs there; ``resume``
skips those and runs the rest (failed runs included).

On a Dask cluster the workers need not share this machine's paths: each run's input
files (:func:`sumo_mobility.scenario.closure.input_files`) go with it, content-addressed: the task
gets the run's spec and {path relative to its files' common folder: sha256}, and each
distinct file is sent to the cluster once for the whole batch, however many runs read it.
A worker lays the files out in a scratch folder (from a cache of its own, by sha256), runs
the spec pointed at them and returns what the run wrote; only this machine writes the
batch folder.
"""

from __future__ import annotations

import asyncio
import contextlib
import csv
import errno
import hashlib
import io
import json
import logging
import os
import pickle
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

import pandas as pd

from ..errors import SumoMobilityError
from ..scenario import closure, provenance
from ..scenario import sweep as swp
from ..scenario.scenario_file import ScenarioError
from ..simulation import lockfile
from .forkserver import ForkServer, ForkServerError
from .worker import HEARTBEAT_FILE, write_json

VERSIONS_FILE = "versions.json"  # the versions that made the folder's runs
LOCK_FILE = ".lock"  # held while a batch works in the folder

log = logging.getLogger(__name__)

STATS_COLUMNS = ("departed", "arrived", "teleports", "collisions")
SUMMARY_COLUMNS = ("count", "length_m", "iri_mean_m_per_km", "mean_s", "median_s", "p85_s",
                   "p95_s", "mean_speed_m_s")


class BatchError(SumoMobilityError, RuntimeError):
    """A batch that can't start (its output folder, its scheduler)."""


@dataclass
class BatchResult:
    """What a batch did, and its tables (also written as CSV in ``out_dir``)."""

    out_dir: Path  #: the batch folder: runs/<run_id>/, manifest.csv, results.csv
    #: one row per run: run_id, variant, the swept values, status (ok, failed, pending),
    #: duration_s and startup_s [s], the error of a failed run
    manifest: pd.DataFrame
    #: one row per run and corridor: run_id, variant, the swept values, the corridor
    #: summary (SUMMARY_COLUMNS: count; mean, median, p85, p95 travel time [s]) and the
    #: run's statistics (STATS_COLUMNS)
    results: pd.DataFrame
    ran: int  #: runs made by this call [-]
    skipped: int  #: complete runs found and kept (``--resume``) [-]
    #: on a Dask cluster: what was sent (``blobs``, ``blob_bytes``: the distinct input files,
    #: once each; ``task_bytes``: each run's spec and file list, pickled)
    shipped: dict | None = None
    #: a local batch: how long its fork server took to start (imports, once) [s]; None
    #: where runs started as processes of their own (Dask, ``fork_server=False``, no fork)
    fork_server_s: float | None = None

    @property
    def failed(self) -> int:
        return int((self.manifest["status"] == "failed").sum())

    @property
    def complete(self) -> bool:
        return bool((self.manifest["status"] == "ok").all())


# -- one run, in a process of its own -------------------------------------------------------

#: how often a waiting batch looks at its runs' processes [s]
POLL_S = 0.5


class Children:
    """The run processes a batch has going, so that an interrupted batch stops them all
    at once rather than waiting for each to end."""

    def __init__(self):
        self._live: set = set()
        self._lock = threading.Lock()
        self.stopping = False

    def add(self, p: subprocess.Popen) -> None:
        with self._lock:
            if self.stopping:  # started as the batch was being stopped
                p.kill()
            self._live.add(p)

    def discard(self, p: subprocess.Popen) -> None:
        with self._lock:
            self._live.discard(p)

    def kill_all(self) -> None:
        with self._lock:
            self.stopping = True
            for p in self._live:
                p.kill()


def execute(spec: dict, work: Path, timeout_s: float | None, stall_s: float = swp.STALL_S,
            children: Children | None = None, server: ForkServer | None = None) -> dict:
    """Run ``spec`` in a process of its own writing into ``work``: a fork of ``server``
    (:mod:`sumo_mobility.studies.forkserver`), else a fresh Python process.  Wait for it to
    end, for at most ``timeout_s`` (None: no limit) and for as long as it shows signs of
    life: a run whose heartbeat (see :mod:`sumo_mobility.studies.worker`) stops for
    ``stall_s`` is killed."""
    dispatched = time.time()  # the run's start-up is counted from here
    (work / "spec.json").write_text(json.dumps(spec, indent=2) + "\n")
    argv = [str(work / "spec.json"), str(work), repr(dispatched)]
    t0 = time.perf_counter()
    with open(work / "stderr.txt", "wb") as err:
        p = None
        if server is not None:
            try:
                p = server.start(argv)
            except ForkServerError:  # gone: this run and the rest start as before
                p = None
        if p is None:
            p = subprocess.Popen([sys.executable, "-m", "sumo_mobility.studies.worker", *argv,
                                  str(os.getpid())], cwd=work, stdout=subprocess.DEVNULL,
                                 stderr=err, env=_one_thread_env())
        if children is not None:
            children.add(p)
        try:
            rc, ended = _wait_alive(p, work / HEARTBEAT_FILE, t0, timeout_s, stall_s)
        finally:
            if p.poll() is None:  # this thread was stopped: its run goes with it
                p.kill()
                p.wait()
            if children is not None:
                children.discard(p)
    return {"rc": rc, "timed_out": ended == "timed out", "stalled": ended == "stalled",
            "stall_s": stall_s, "duration_s": time.perf_counter() - t0}


def _wait_alive(p, beat: Path, t0: float, timeout_s: float | None,
                stall_s: float) -> tuple[int, str | None]:
    """(exit status, None) when the run ended by itself; else it is killed and the reason
    is "timed out" or "stalled".

    A beat is a change of the heartbeat's mtime, and the time since the last one is told
    by this machine's monotonic clock: a wall clock that jumps (a laptop's sleep, an NTP
    step, a file server's skew) must not make a live run look stalled."""
    seen, since = None, time.monotonic()
    while True:
        try:
            return p.wait(timeout=POLL_S), None
        except subprocess.TimeoutExpired:
            pass
        if timeout_s is not None and time.perf_counter() - t0 > timeout_s:
            reason = "timed out"
        else:
            try:
                mtime = beat.stat().st_mtime_ns
            except OSError:  # not beating yet, or its folder being renamed this instant
                mtime = seen
            if mtime != seen:
                seen, since = mtime, time.monotonic()
            if time.monotonic() - since <= stall_s:
                continue
            reason = "stalled"
        p.kill()
        return p.wait(), reason


def _one_thread_env() -> dict:
    """A run is one core's work: BLAS thread pools in N runs at once on N cores fight
    each other (measured here: 2 runs on 2 cores took 9x longer each with them)."""
    env = dict(os.environ)
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        env.setdefault(var, "1")
    return env


def remote_run(spec: dict, timeout_s: float | None, inputs: dict | None = None,
               blobs: dict | None = None, stall_s: float = swp.STALL_S) -> dict:
    """The task a Dask worker runs: the run in a child process in a scratch folder,
    returned as the files it wrote (the client writes them into the batch folder).

    With ``inputs`` ({"root": the client's folder, "files": {relative path: sha256}}) and
    ``blobs`` ({sha256: content}), the run's input files are laid out under the scratch
    folder first and the spec's paths under ``root`` point there instead: the worker needs
    none of the client's paths.  Without them, the worker reads the spec's paths itself."""
    with tempfile.TemporaryDirectory(prefix="sumo_mobility_run_") as d:
        work, run = Path(d), spec
        if inputs is not None:
            here = Path(d) / "inputs"
            materialise(here, inputs["files"], blobs or {})
            run = relocate(spec, Path(inputs["root"]), here)
            work = Path(d) / "run"
            work.mkdir()
        out = execute(run, work, timeout_s, stall_s)
        files = {p.name: p.read_bytes() for p in work.iterdir()
                 if p.is_file() and p.name != HEARTBEAT_FILE}
        if inputs is not None:  # the run folder as a local run leaves it: the client's paths
            files["spec.json"] = (json.dumps(spec, indent=2) + "\n").encode()
            for name in ("error.json", "stderr.txt"):
                if name in files:
                    files[name] = files[name].replace(str(here).encode(),
                                                      inputs["root"].encode())
        out["files"] = files
    return out


#: a Dask worker's input files, by sha256, kept across runs and batches
BLOB_CACHE = "sumo_mobility_blobs"


def materialise(dest: Path, files: dict, blobs: dict) -> None:
    """Lay out ``files`` ({relative path: sha256}) under ``dest`` from ``blobs``
    ({sha256: bytes}) through the worker's cache: a file already there isn't written again
    and is linked into place (a copy where links don't work)."""
    cache = Path(tempfile.gettempdir()) / BLOB_CACHE
    cache.mkdir(mode=0o700, exist_ok=True)
    for rel, sha in files.items():
        parts = PurePosixPath(rel).parts
        if PurePosixPath(rel).is_absolute() or ".." in parts or not parts:
            raise ValueError(f"input file {rel!r}: not a path inside the run's folder")
        data = blobs[sha]
        blob = cache / sha
        if not (blob.is_file() and blob.stat().st_size == len(data)):
            if hashlib.sha256(data).hexdigest() != sha:
                raise ValueError(f"input file {rel!r}: content doesn't match its sha256 {sha}")
            tmp = cache / f"{sha}.{uuid.uuid4().hex[:8]}.part"
            tmp.write_bytes(data)
            os.replace(tmp, blob)
        target = dest.joinpath(*parts)
        target.parent.mkdir(parents=True, exist_ok=True)
        try:
            os.link(blob, target)
        except OSError:
            shutil.copyfile(blob, target)


def relocate(spec: dict, root: Path, to: Path) -> dict:
    """``spec`` with its base and every absolute path under ``root`` in its overrides
    moved to the same place under ``to``."""
    def move(v):
        if isinstance(v, str) and os.path.isabs(v):
            p = Path(os.path.normpath(v))
            return str(to / p.relative_to(root)) if p.is_relative_to(root) else v
        if isinstance(v, (list, tuple)):
            return [move(x) for x in v]
        if isinstance(v, dict):
            return {k: move(x) for k, x in v.items()}
        return v

    return {**spec, "base": move(spec["base"]),
            "overrides": [[k, move(v)] for k, v in spec["overrides"]]}


# -- shipping a run's input files --------------------------------------------------------------

def _label(spec: swp.RunSpec) -> str:
    return spec.variant or ", ".join(f"{k}={v}" for k, v in spec.settings) or "run"


_sha256 = swp.file_sha256


def run_inputs(spec: swp.RunSpec, hashes: dict | None = None,
               scans: dict | None = None) -> tuple[dict, dict]:
    """What a run takes to a worker: ({"root": folder, "files": {relative path: sha256}},
    {sha256: the file here}).  A missing input file is a :class:`BatchError` naming it."""
    hashes = {} if hashes is None else hashes
    where = f"run {spec.run_id} ({_label(spec)})"
    try:
        paths = closure.input_files(spec.scenario(), scans)
    except ScenarioError as exc:  # a file the plan read is gone (or changed)
        raise BatchError(f"{where}: can't gather its input files: {exc}") from exc
    root = closure.common_root(paths)
    files, where_is = {}, {}
    for p in paths:
        try:
            sha = _sha256(p, hashes)
        except OSError as exc:
            raise BatchError(f"{where}: input file {p} is missing or unreadable on this "
                             f"machine ({exc.strerror or exc})") from exc
        files[p.relative_to(root).as_posix()] = sha
        where_is.setdefault(sha, p)
    return {"root": str(root), "files": files}, where_is


# -- the batch folder -----------------------------------------------------------------------

def check_jobs(jobs) -> None:
    """``jobs`` is None (one per core) or a whole number >= 1."""
    if jobs is not None and (isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1):
        raise BatchError(f"jobs must be >= 1, got {jobs!r}: the number of runs at a time "
                         "(leave --jobs out for one per core)")


class FolderLock(lockfile.LockFile):
    """``ROOT/.lock``: one batch (or study) at a time in a folder, which is created if
    need be (:mod:`sumo_mobility.simulation.lockfile` has how the lock works)."""

    def __init__(self, root: Path, what: str = "batch"):
        self.root = Path(root)
        super().__init__(self.root / LOCK_FILE, what=what, place=self.root,
                         fix="give another --out", error=BatchError)

    def acquire(self) -> None:
        if self.root.exists() and not self.root.is_dir():
            raise BatchError(f"{self.root}: is a file, not a folder; give --out a folder (it is "
                             "created if need be)")
        try:
            self.root.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise BatchError(f"{self.root}: can't create this folder ({exc.strerror or exc}); "
                             "give --out a folder you can write to. Nothing has run.") from None
        super().acquire()


class Folder:
    def __init__(self, root: Path):
        self.root = Path(root)
        self.runs, self.failed, self.work = (self.root / n for n in ("runs", "failed", ".work"))
        self.lock = FolderLock(self.root)

    def prepare(self, resume: bool, any_version: bool = False) -> None:
        """Take the folder's lock (creating the folder), then check and set it up; the
        lock is held until :meth:`unlock`, and let go of here if this raises."""
        self.lock.acquire()
        try:
            has_results = any(p.exists() and any(p.iterdir()) for p in (self.runs, self.failed))
            if has_results and not resume:
                raise BatchError(f"{self.root}: already holds a batch's results; use --resume "
                                 "to continue it, or another --out")
            if has_results and not any_version:
                self._check_versions()
            try:
                for p in (self.runs, self.failed, self.work):
                    p.mkdir(parents=True, exist_ok=True)
                if not has_results or any_version:
                    write_json(self.root / VERSIONS_FILE, provenance.versions())
            except OSError as exc:
                raise self.lock._unwritable(exc) from None
            # runs a killed batch left half done; only now, with the lock held: another
            # batch's runs in progress are never cleared
            for stale in self.work.iterdir():
                shutil.rmtree(stale, ignore_errors=True)
        except BaseException:
            self.unlock()
            raise

    def unlock(self) -> None:
        """Clear the work folder (only runs in progress live there) while the lock is still
        ours, and let go of the lock whatever happens meanwhile."""
        try:
            if self.lock.held():
                shutil.rmtree(self.work, ignore_errors=True)
        finally:
            self.lock.release()

    def _check_versions(self) -> None:
        """Refuse to pool runs that another version of SUMO or of this package made."""
        path = self.root / VERSIONS_FILE
        recorded = json.loads(path.read_text()) if path.is_file() else {}
        diff = provenance.mismatch(recorded)
        if diff:
            said = ", ".join(f"{k} {a or 'unrecorded'} there, {b} here"
                             for k, (a, b) in diff.items())
            raise BatchError(f"{self.root}: its runs were made by other versions ({said}); "
                             f"resume into another --out, or pass --resume-any-version to mix "
                             f"them anyway")

    def complete(self, run_id: str) -> bool:
        return (self.runs / run_id / "result.json").is_file()

    def new_work(self, run_id: str) -> Path:
        d = self.work / f"{run_id}-{uuid.uuid4().hex[:8]}"
        d.mkdir()
        return d

    def finish(self, spec: swp.RunSpec, work: Path, outcome: dict) -> str:
        """Move a complete run into place (one rename) or record its failure."""
        (work / HEARTBEAT_FILE).unlink(missing_ok=True)  # its process has ended
        if outcome["rc"] == 0 and (work / "result.json").is_file():
            final = self.runs / spec.run_id
            if final.exists():
                shutil.rmtree(final)
            os.rename(work, final)
            (self.failed / f"{spec.run_id}.json").unlink(missing_ok=True)
            return "ok"
        self.record_failure(spec, _error_text(work, outcome), outcome.get("duration_s"))
        shutil.rmtree(work, ignore_errors=True)
        return "failed"

    def record_failure(self, spec: swp.RunSpec, error: str, duration_s=0.0) -> None:
        """The failed run with everything needed to run it again by hand."""
        write_json(self.failed / f"{spec.run_id}.json", {
            "run_id": spec.run_id, "status": "failed", "variant": spec.variant,
            "settings": dict(spec.settings), "overrides": [list(kv) for kv in spec.overrides],
            "base": spec.base, "duration_s": duration_s, "error": error})


def _error_text(work: Path, outcome: dict) -> str:
    err = work / "error.json"
    if err.is_file():
        return json.loads(err.read_text())["error"]
    rc = outcome["rc"]
    if outcome.get("timed_out"):
        how = "timed out and was killed"
    elif outcome.get("stalled"):
        how = (f"showed no sign of life for {outcome['stall_s']:g} s (its heartbeat stopped) "
               f"and was killed; raise batch.stall_s if one SUMO call of this scenario can "
               f"take that long")
    elif rc < 0:
        how = f"process died of signal {signal.Signals(-rc).name}"
    else:
        how = f"process exited with status {rc}"
    tail = ""
    log = work / "stderr.txt"
    if log.is_file():
        lines = log.read_text(errors="replace").strip().splitlines()
        tail = "; last output: " + " | ".join(lines[-5:]) if lines else ""
    return how + tail


# -- running ----------------------------------------------------------------------------------

def run_batch(sweep, out=None, *, jobs: int | None = None, scheduler: str | None = None,
              resume: bool = False, progress: bool = False, set_values=(),
              connect_timeout_s: float = 20.0, any_version: bool = False,
              fork_server: bool = True) -> BatchResult:
    """Run every run of a sweep (a path or a :class:`~sumo_mobility.scenario.sweep.Sweep`).

    ``jobs`` processes at a time on this machine (default: the number of cores), or on the
    Dask cluster at ``scheduler`` (``tcp://host:port``).  Returns the manifest and the
    results table, which are also written to ``out`` (default ``out/<sweep name>``).
    A local run is a fork of the batch's fork server (:mod:`.forkserver`; Linux), or with
    ``fork_server=False`` a fresh Python process, as Dask workers start theirs.
    """
    check_jobs(jobs)
    # the fork server imports while the sweep loads (its folder is known only then); it
    # starts here, in the thread that waits for the whole batch: it dies with this thread
    server = _fork_server() if fork_server and not scheduler else None
    try:
        sw = sweep if isinstance(sweep, swp.Sweep) else swp.load(sweep, set_values)
        folder = Folder((Path(out) if out is not None else Path("out") / sw.name).resolve())
        folder.prepare(resume, any_version)  # from here the folder is locked: see finally
        if server is not None:
            server.log_to(folder.work / "forkserver.txt")
        return _run_batch(sw, folder, jobs, scheduler, progress, connect_timeout_s, server)
    finally:
        if server is not None:
            server.close()


def _run_batch(sw: swp.Sweep, folder: Folder, jobs, scheduler, progress: bool,
               connect_timeout_s: float, server: ForkServer | None) -> BatchResult:
    """run_batch's runs in ``folder``, prepared (and locked: unlocked here, whatever
    happens)."""
    try:
        write_json(folder.root / "plan.json", {"sweep": sw.name, "source": str(sw.source),
                                               "varied": list(sw.varied),
                                               "runs": [r.to_json() for r in sw.runs]})
        todo = [r for r in sw.runs if not folder.complete(r.run_id)]
        skipped = len(sw.runs) - len(todo)
        for r in [r for r in todo if r.error]:  # bad input: recorded without a process
            folder.record_failure(r, r.error)
        todo = [r for r in todo if not r.error]
        bar = _Progress(len(sw.runs), skipped, len(sw.runs) - skipped - len(todo), sw.name,
                        progress)
        shipped = server_s = None
        try:
            _check_free_space(folder.root)
            if scheduler:
                shipped = _run_on_dask(todo, folder, scheduler, (sw.timeout_s, sw.stall_s),
                                       bar, connect_timeout_s)
            else:
                server_s = _run_here(todo, folder,
                                     jobs if jobs is not None else os.cpu_count() or 1,
                                     sw.timeout_s, sw.stall_s, bar, server)
        finally:
            bar.close()
        manifest, results = tables(folder.root, sw)
    except OSError as exc:  # a full disk, say, while the batch wrote a run or its tables
        what = f"{exc.strerror or exc}" + (f": {exc.filename}" if exc.filename else "")
        full = exc.errno in (errno.ENOSPC, getattr(errno, "EDQUOT", errno.ENOSPC))
        fix = "free some space, then " if full else ""
        raise BatchError(f"{folder.root}: the batch stopped ({what}); its complete runs are "
                         f"kept: {fix}run it again with --resume") from exc
    finally:
        folder.unlock()
    return BatchResult(folder.root, manifest, results, ran=len(todo), skipped=skipped,
                       shipped=shipped, fork_server_s=server_s)


def _check_free_space(root: Path) -> None:
    """The batch folder must have room for a run's outputs before any starts."""
    from ..simulation import min_free_bytes  # the single run's rule, and its override
    need = min_free_bytes()
    free = shutil.disk_usage(root).free
    if free < need:
        raise BatchError(f"{root}: only {free / 2**20:.0f} MiB free, and a run needs about "
                         f"{need / 2**20:.0f} MiB; free some space or give another --out. "
                         f"Nothing has run.")


def _run_here(todo, folder: Folder, jobs: int, timeout_s, stall_s, bar,
              server: ForkServer | None) -> float | None:
    """The runs on this machine, ``jobs`` at a time, forked by ``server`` (None: each a
    process of its own); returns the fork server's start-up [s] (None: none was used)."""
    check_jobs(jobs)
    children = Children()
    if server is not None and todo:
        try:
            server.wait_ready()
        except ForkServerError as exc:
            log.warning("%s; each run starts a Python process of its own instead", exc)
            server = None
    if not todo:
        return None
    try:
        with ThreadPoolExecutor(max_workers=jobs) as pool:  # threads that wait on processes
            futures = {}
            try:  # queueing included: a stop while runs are queued must not run them all
                for spec in todo:
                    work = folder.new_work(spec.run_id)
                    futures[pool.submit(execute, spec.to_json(), work, timeout_s, stall_s,
                                        children, server)] = (spec, work)
                pending = set(futures)
                while pending:
                    done, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for f in done:
                        spec, work = futures[f]
                        bar.update(folder.finish(spec, work, f.result()))
            except BaseException:  # Ctrl-C, SIGTERM, a full disk: the runs going stop now
                for f in futures:
                    f.cancel()
                children.kill_all()
                raise
    finally:
        if server is not None:
            server.close()  # its runs have all ended: the batch's tables come next
    return server.startup_s if server is not None else None


def _fork_server() -> ForkServer | None:
    """The batch's fork server (Linux), started and not waited for, or None: its runs then
    start as processes of their own, as before (and as on Dask)."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        return ForkServer(env=_one_thread_env(), wait=False)
    except ForkServerError as exc:
        log.warning("%s; each run starts a Python process of its own instead", exc)
        return None


def _run_on_dask(todo, folder: Folder, address: str, bounds, bar,
                 connect_timeout_s: float) -> dict:
    timeout_s, stall_s = bounds
    try:
        from distributed import Client
    except ImportError as exc:
        raise BatchError("--scheduler needs Dask distributed: "
                         "python -m pip install 'sumo-mobility[dask]'") from exc
    hashes, scans = {}, {}  # every run's inputs gathered (and checked) before any goes out
    shipping = {spec.run_id: run_inputs(spec, hashes, scans) for spec in todo}
    try:
        client = Client(address, timeout=f"{connect_timeout_s}s")
    except (OSError, TimeoutError) as exc:
        raise BatchError(f"no Dask scheduler reachable at {address!r}: {exc}") from exc
    sent = {"runs": len(todo), "blobs": 0, "blob_bytes": 0, "task_bytes": []}
    with client:
        blobs = {}  # sha256 -> the future of its content on the cluster, sent once
        futures = {}
        for spec in todo:
            inputs, where_is = shipping[spec.run_id]
            for sha, path in where_is.items():
                if sha not in blobs:
                    data = path.read_bytes()
                    if hashlib.sha256(data).hexdigest() != sha:
                        raise BatchError(f"run {spec.run_id} ({_label(spec)}): input file "
                                         f"{path} changed while the batch was starting")
                    key = f"sumo-mobility-blob-{sha}"
                    try:
                        blobs[sha] = client.scatter({key: data}, hash=False)[key]
                    except (OSError, TimeoutError) as exc:
                        fix = (f"; no worker joined within {connect_timeout_s:g} s: start "
                               f"workers (dask worker {address}) and run the batch again"
                               if "No valid workers" in str(exc) else "")
                        raise BatchError(f"{address}: could not send the input file {path} "
                                         f"to a worker: {type(exc).__name__}: {exc}{fix}"
                                         ) from exc
                    sent["blobs"] += 1
                    sent["blob_bytes"] += len(data)
            args = (spec.to_json(), timeout_s, inputs)
            sent["task_bytes"].append(len(pickle.dumps(args)))
            futures[client.submit(remote_run, *args, {sha: blobs[sha] for sha in where_is},
                                  stall_s, pure=False,
                                  key=f"sumo-mobility-{spec.run_id}-{uuid.uuid4().hex[:6]}")
                    ] = spec
        try:
            for f in _finished(client, address, futures):
                _take(folder, futures[f], f, bar)
        except BaseException:  # Ctrl-C, a lost cluster: the tasks not started never start
            with contextlib.suppress(Exception):
                client.cancel(list(futures), force=True)
            raise
    return sent


def _take(folder: Folder, spec, future, bar) -> None:
    """A finished Dask task's run into the batch folder (or its failure record)."""
    work = folder.new_work(spec.run_id)
    try:
        outcome = future.result()
    except (Exception, asyncio.CancelledError) as exc:  # a worker lost, say
        outcome = {"rc": 1, "duration_s": None}
        said = " ".join(str(exc).split())
        (work / "error.json").write_text(json.dumps(
            {"error": f"Dask task failed ({type(exc).__name__}: {said}); its worker "
                      f"or its input files on the cluster were lost: run the batch "
                      f"again with --resume"}))
    for name, data in outcome.pop("files", {}).items():
        (work / name).write_bytes(data)
    bar.update(folder.finish(spec, work, outcome))


#: a batch whose cluster has had no worker for this long stops [s]: its runs would wait
#: for one forever
NO_WORKERS_S = 120.0


def _finished(client, address: str, futures):
    """The futures as they finish (or fail, or are cancelled).  Each run is bounded on its
    worker (its time-out and heartbeat); here the wait is bounded by the cluster: a lost
    scheduler, or no worker for NO_WORKERS_S, ends the batch with a message (the finished
    runs are kept)."""
    pending, alone_since = set(futures), None
    while pending:
        done = {f for f in pending if f.done()}
        if done:
            pending -= done
            alone_since = None
            yield from done
            continue
        time.sleep(4 * POLL_S)
        if client.status not in ("running", "connecting"):
            raise BatchError(f"{address}: lost the Dask scheduler (client {client.status}) with "
                             f"{len(pending)} run(s) not finished; the finished ones are kept: "
                             f"run the batch again with --resume")
        try:
            workers = len(client.scheduler_info().get("workers", {}))
        except (OSError, TimeoutError):
            workers = 0
        if workers:
            alone_since = None
        elif alone_since is None:
            alone_since = time.monotonic()
        elif time.monotonic() - alone_since > NO_WORKERS_S:
            raise BatchError(f"{address}: the Dask cluster has had no worker for "
                             f"{NO_WORKERS_S:g} s with {len(pending)} run(s) not finished; "
                             f"start workers (dask worker {address}) and run the batch again "
                             f"with --resume")


class _Progress:
    def __init__(self, total: int, skipped: int, failed: int, name: str, enabled: bool):
        self.done, self.failed, self.total = skipped, failed, total
        self.bar = None
        if enabled:
            from tqdm import tqdm
            self.bar = tqdm(total=total, initial=skipped + failed, desc=name, unit="run",
                            disable=None)
            self._show()

    def _show(self):
        left = self.total - self.done - self.failed
        self.bar.set_postfix_str(f"done {self.done}, failed {self.failed}, remaining {left}")

    def update(self, status: str) -> None:
        if status == "ok":
            self.done += 1
        else:
            self.failed += 1
        if self.bar is not None:
            self.bar.update(1)
            self._show()

    def close(self):
        if self.bar is not None:
            self.bar.close()


# -- the tables ---------------------------------------------------------------------------

def _cell(v):
    return json.dumps(v, sort_keys=True) if isinstance(v, (dict, list, tuple)) else v


def tables(root: Path, sw: swp.Sweep) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Manifest and results of the sweep's runs as they are on disk; both are written."""
    folder = Folder(root)
    man, done, summaries = [], [], []
    for spec in sw.runs:
        settings = {k: _cell(v) for k, v in spec.settings}
        rec = {"run_id": spec.run_id, "variant": spec.variant, **settings}
        res = folder.runs / spec.run_id / "result.json"
        fail = folder.failed / f"{spec.run_id}.json"
        if res.is_file():
            r = json.loads(res.read_text())
            man.append({**rec, "status": "ok",
                        "duration_s": r["finished_at"] - r["started_at"],
                        "startup_s": r["startup_s"], "error": ""})
            done.append({_RUN: len(done), **rec,
                         **{k: r["stats"].get(k) for k in STATS_COLUMNS}})
            summaries.append(folder.runs / spec.run_id / "corridor_summary.csv")
        elif fail.is_file():
            f = json.loads(fail.read_text())
            man.append({**rec, "status": "failed", "duration_s": f.get("duration_s"),
                        "startup_s": None, "error": f["error"]})
        else:
            man.append({**rec, "status": "pending", "duration_s": None, "startup_s": None,
                        "error": ""})
    manifest = _numeric(pd.DataFrame(man))
    cols = ["run_id", "variant", *sw.varied, "corridor", *SUMMARY_COLUMNS, *STATS_COLUMNS]
    # a row per corridor of each run (its statistics repeated), or one with no corridor
    runs = pd.DataFrame(done, columns=[_RUN, "run_id", "variant", *sw.varied, *STATS_COLUMNS])
    rows = runs.merge(_read_summaries(summaries), on=_RUN, how="left", sort=False)
    results = _numeric(rows[cols].reset_index(drop=True))
    manifest.to_csv(root / "manifest.csv", index=False)
    write_json(root / "manifest.json", {"sweep": sw.name, "versions": provenance.versions(),
                                        "runs": manifest.to_dict("records")})
    _atomic_table(results, root / "results.csv", lambda df, p: df.to_csv(p, index=False))
    _atomic_table(results, root / "results.parquet",
                  lambda df, p: df.to_parquet(p, index=False))
    return manifest, results


#: the results' column of a run's position among the complete runs, while they are joined
_RUN = "__run"


def _read_summaries(paths: list[Path]) -> pd.DataFrame:
    """The corridor summaries of runs ``paths`` (the columns the results keep, and ``_RUN``:
    the run's position in ``paths``) as one table: their records copied as text into one CSV,
    parsed by one ``read_csv`` (one parse of a few lines each would cost more than the
    reading).  An empty file (a run without corridors, as earlier commits wrote it) and a
    column a run's file lacks (an earlier commit's) are empty values."""
    keep = ("corridor", *SUMMARY_COLUMNS)
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow((_RUN, *keep))
    for k, path in enumerate(paths):
        with open(path, newline="", encoding="utf-8") as fh:
            records = csv.reader(fh)
            header = next(records, None)
            if header is None:
                continue
            at = [header.index(c) if c in header else None for c in keep]
            for rec in records:
                out.writerow((k, *("" if i is None else rec[i] for i in at)))
    buf.seek(0)
    return pd.read_csv(buf, dtype={_RUN: "int64"})


def _numeric(df: pd.DataFrame) -> pd.DataFrame:
    for c in df.columns:
        if df[c].dtype == object:
            conv = pd.to_numeric(df[c], errors="coerce")
            if conv.notna().sum() == df[c].notna().sum() and df[c].notna().any():
                df[c] = conv
    return df


def _atomic_table(df: pd.DataFrame, path: Path, write) -> None:
    tmp = path.with_name(path.name + ".part")
    write(df, tmp)
    os.replace(tmp, path)


def load_results(root) -> pd.DataFrame:
    root = Path(root)
    p = root / "results.parquet"
    if not p.is_file():
        raise BatchError(f"{root}: no results.parquet (is this a batch output folder?)")
    return pd.read_parquet(p)
