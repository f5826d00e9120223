"""One run into its folder, atomically: a run that fails or is interrupted leaves the earlier
results intact.

The run works in a folder of its own beside the final one (``.NAME.partial-*``) and moves its
files in with two renames only when it is complete.  It replaces only files an earlier run of
ours wrote there (listed in ``OWN_FILE``), and those of them it doesn't write again go, so
that the folder holds one run's results; a folder holding other files is refused unless
``force`` (and those files are kept).  Two runs into one folder at once: the second is
refused (a lock file).  Space and writability are checked before SUMO starts.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Sequence

from ..scenario import Scenario
from . import lockfile
from .errors import SimulationError
from .result import RunResult
from .session import GuiOptions, Observer, Session


def run(s: Scenario, out_dir=None, *, progress: bool = False, write: bool = True,
        observers: Sequence[Observer] = (), gui: GuiOptions | None = None,
        force: bool = False) -> RunResult:
    """Run one scenario and return its travel times, summary and statistics.

    With ``out_dir`` the run is as safe as a batch run: it works in a folder of its own
    beside ``out_dir`` and moves its files in only when it is complete, so a run that fails
    or is interrupted leaves the earlier results intact (and ``run_failed.json`` saying
    what happened).  It replaces only files an earlier run of ours wrote there (those it
    doesn't write again go): a folder holding other files is refused unless ``force``.
    Two runs into one folder at once: the second is refused.  Space and writability are
    checked before SUMO starts.
    """
    if out_dir is None or not write:
        return _run(s, out_dir, progress=progress, write=write, observers=observers, gui=gui)
    final = Path(out_dir).resolve()
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SimulationError(f"--out {final}: its folder can't be made ({exc.strerror}); "
                              f"give a writable --out") from None
    with lockfile.LockFile(final.parent / f".{final.name}.lock", what="run", place=final,
                           fix="give another --out", error=SimulationError):
        for stale in final.parent.glob(f".{final.name}.partial-*"):  # a killed run's
            shutil.rmtree(stale, ignore_errors=True)
        _recover(final)
        ours = _check_out_dir(final, force)
        work = Path(tempfile.mkdtemp(prefix=f".{final.name}.partial-", dir=final.parent))
        try:
            r = _run(s, work, progress=progress, write=write, observers=observers, gui=gui)
            written = {p.name for p in work.iterdir()}
            _write_json(work / OWN_FILE, {"scenario": s.name, "finished": time.time(),
                                          "files": sorted(written)})
            name_final_folder(work, final)
            _swap_in(work, final, stale=ours - written)
        except OSError as exc:  # a full or read-only disk while the run wrote
            _record_failure(final, s, exc)
            raise SimulationError(f"--out {final}: could not write the run ({exc.strerror}: "
                                  f"{exc.filename}); the earlier results there are intact; "
                                  f"free some space or give another --out") from exc
        except BaseException as exc:  # a failure, Ctrl-C, SIGTERM: recorded, then raised
            _record_failure(final, s, exc)
            raise
        finally:
            shutil.rmtree(work, ignore_errors=True)
    r.out_dir = final
    r.files = {k: final / Path(v).relative_to(work) if Path(v).is_relative_to(work) else v
               for k, v in r.files.items()}
    return r


#: What a run of ours leaves in its folder: the list of its files, or a failure's record.
OWN_FILE = ".sumo_mobility_run.json"
FAILED_FILE = "run_failed.json"
#: A run's folder needs at least this much free space before it starts [bytes]: the
#: largest shipped run (Bologna, with Rerun logging and SUMO's outputs) writes about 30 MB.
MIN_FREE_BYTES = 100 * 1024 * 1024


def _check_out_dir(final: Path, force: bool) -> set:
    """The names of our earlier files in ``final``; refuses a file, a foreign folder, a full
    or read-only place."""
    if final.exists() and not final.is_dir():
        raise SimulationError(f"--out {final} is a file; give a folder (it is created)")
    ours: set = set()
    if final.is_dir():
        own = final / OWN_FILE
        if own.is_file():
            try:
                ours = set(json.loads(own.read_text()).get("files", []))
            except (ValueError, OSError):
                ours = set()
        foreign = sorted(p.name for p in final.iterdir()
                         if p.name not in ours | {OWN_FILE, FAILED_FILE})
        if foreign and not force:
            more = f" (and {len(foreign) - 5} more)" if len(foreign) > 5 else ""
            raise SimulationError(f"--out {final} holds files that are not a run's of ours: "
                                  f"{foreign[:5]}{more}; give another --out, or --force to "
                                  f"write into it anyway (files of the same names are replaced)")
    parent = final.parent
    try:
        parent.mkdir(parents=True, exist_ok=True)
        probe = Path(tempfile.mkstemp(prefix=".write-probe-", dir=parent)[1])
        probe.unlink()
    except OSError as exc:
        raise SimulationError(f"--out {final}: its folder {parent} can't be written "
                              f"({exc.strerror}); give a writable --out") from None
    free, need = shutil.disk_usage(parent).free, min_free_bytes()
    if free < need:
        raise SimulationError(f"--out {final}: only {free / 2**20:.0f} MiB free on its disk, "
                              f"a run needs {need / 2**20:.0f} MiB; free some space or give "
                              f"another --out (SUMO_MOBILITY_MIN_FREE_BYTES lowers the floor)")
    return ours


def min_free_bytes() -> int:
    """The free space a run needs before it starts [bytes]: MIN_FREE_BYTES, or the
    environment's SUMO_MOBILITY_MIN_FREE_BYTES."""
    raw = os.environ.get("SUMO_MOBILITY_MIN_FREE_BYTES")
    try:
        return MIN_FREE_BYTES if raw is None else int(raw)
    except ValueError:
        raise SimulationError(f"SUMO_MOBILITY_MIN_FREE_BYTES={raw!r} is not a whole number of "
                              f"bytes; unset it or give one, e.g. 1000000") from None


#: SUMO's XML outputs name the options that made them in a comment at their top; it ends
#: within this many bytes (the configuration of a large scenario fills a few kB)
HEADER_BYTES = 256 * 1024
#: a log up to this size is rewritten with the final folder's name; a larger one is left
LOG_REWRITE_BYTES = 8 * 1024 * 1024


def name_final_folder(work: Path, final: Path) -> None:
    """SUMO wrote the work folder's path into its outputs' headers (the options' comment of
    each XML output) and its log: name the final folder there instead, so that a run's files
    say where they are.  The XML files are patched in place, byte for byte the same length
    (each line of the comment padded with spaces at its end): a large output is not
    rewritten."""
    old, new = str(work).encode(), str(final).encode()
    for path in work.rglob("*"):
        if path.suffix == ".xml" and path.is_file():
            _patch_xml_header(path, old, new)
        elif path.name.endswith("log.txt") and path.is_file() \
                and path.stat().st_size <= LOG_REWRITE_BYTES:
            text = path.read_bytes()
            if old in text:
                tmp = path.with_name(path.name + ".part")
                tmp.write_bytes(text.replace(old, new))
                os.replace(tmp, path)


def _patch_xml_header(path: Path, old: bytes, new: bytes) -> None:
    """Each line of the first comment of XML file ``path`` naming ``old`` names ``new``
    instead, padded with spaces at its end to its length (``new`` is the shorter)."""
    with open(path, "r+b") as f:
        head = f.read(HEADER_BYTES)
        start, end = head.find(b"<!--"), head.find(b"-->")
        if start < 0 or end < start or old not in head[start:end]:
            return
        lines = head[start:end].split(b"\n")
        renamed = [line.replace(old, new) for line in lines]
        if any(len(b) > len(a) for a, b in zip(lines, renamed)):
            return  # a longer name can't be patched in place: the header is left as it is
        f.seek(start)
        f.write(b"\n".join(b + b" " * (len(a) - len(b)) for a, b in zip(lines, renamed)))


def _previous(final: Path) -> Path:
    return final.parent / f".{final.name}.previous"


def _recover(final: Path) -> None:
    """Finish what a run killed while swapping its folder in left: the earlier results
    come back if the new ones never arrived."""
    prev = _previous(final)
    if prev.exists():
        if final.exists():
            shutil.rmtree(prev, ignore_errors=True)
        else:
            os.rename(prev, final)


def _swap_in(work: Path, final: Path, stale: set = frozenset()) -> None:
    """Make ``work`` the run folder in two renames.  Files of the earlier folder that this
    run did not write are linked in first (the user's, kept with --force), except
    ``stale``: an earlier run's own files this run did not write again (a ``.rrd`` of a run
    that logged Rerun, before one that doesn't), which would pass for this run's."""
    if final.is_dir():
        for item in final.iterdir():
            target = work / item.name
            if target.exists() or item.name in stale or item.name == FAILED_FILE:
                continue
            if item.is_dir():
                shutil.copytree(item, target, copy_function=os.link)
            else:
                os.link(item, target)
        os.rename(final, _previous(final))
    os.rename(work, final)
    shutil.rmtree(_previous(final), ignore_errors=True)


def _write_json(path: Path, data: dict) -> None:
    tmp = path.with_name(path.name + ".part")
    tmp.write_text(json.dumps(data, indent=2, default=str) + "\n")
    os.replace(tmp, path)


def _record_failure(final: Path, s: Scenario, exc: BaseException) -> None:
    try:
        final.mkdir(parents=True, exist_ok=True)
        _write_json(final / FAILED_FILE, {
            "scenario": s.name, "failed_at": time.time(), "error": type(exc).__name__,
            "message": str(exc) or type(exc).__name__,
            "note": "the other files here are the last complete run's, if any"})
    except OSError:  # a full or read-only disk: the error itself is what the user needs
        pass


def _run(s: Scenario, out_dir, *, progress: bool, write: bool, observers, gui) -> RunResult:
    session = Session(s, out_dir, write=write, observers=observers, gui=gui)
    session.run_to_end(progress)
    return session.result(write)


