"""One writer at a time: an exclusive lock file naming its holder, with safe take-over of a
stale one.  Batches and studies lock their folder with it (``ROOT/.lock``) and a single
run locks its output folder (``.NAME.lock`` beside it: the folder itself is swapped in by
rename, so its lock can't live inside it).

The lock file is created with ``O_CREAT | O_EXCL``, so of two writers starting at once
exactly one gets it; it holds {pid, host, started} and is removed when the writer ends.
Creating it is also the check that the place can be written, before any work starts.

A stale lock (of this host, its process gone; or unreadable and older than
:data:`GARBAGE_LOCK_STALE_S`) is taken over: under an ``flock`` of the lock's folder (so
that two take-overs can't both win; the kernel lets go of it if we die) the lock is read
again and, still the same and still stale, replaced by ours (written to a temporary name,
then ``os.replace``), then read back to confirm it is ours.  A lock of another host is
never taken over: its pid means nothing here.  A pid reused by an unrelated process since
makes a stale lock look held; the message then says to remove it by hand.
"""

from __future__ import annotations

import contextlib
import json
import logging
import os
import socket
import time
import uuid
from datetime import datetime
from pathlib import Path

from ..errors import SumoMobilityError

try:
    import fcntl
except ImportError:  # not POSIX: take-overs of stale locks are not serialised
    fcntl = None

log = logging.getLogger(__name__)

#: a lock file that can't be read as one (its process died while writing it, say) is stale
#: when it is older than this [s]; a younger one may be a lock being written at this moment
GARBAGE_LOCK_STALE_S = 60.0
#: the longest wait for another process's take-over of a stale lock to finish [s]
TAKE_OVER_WAIT_S = 10.0
#: how often the lock may change under us while we try to take it before we give up
ATTEMPTS = 5
#: the lock files this process holds: a lock naming our pid that isn't among them was
#: left by an earlier process with the same pid (a restarted container)
_HELD: set = set()


class LockError(SumoMobilityError, RuntimeError):
    """The lock is held, or its place can't be written."""


class LockFile:
    """An exclusive lock at ``path`` for a ``what`` (a batch, a study, a run) working in
    ``place``.  ``fix`` is what the user can do instead of waiting ("give another --out"),
    ``unwritable_fix`` what to do when the place can't be written.  Failures raise ``error``
    (a subclass of Exception taking one message)."""

    def __init__(self, path: Path, *, what: str, place: Path, fix: str,
                 unwritable_fix: str = "give --out a folder you can write to, or make this "
                                       "one writable",
                 error: type[Exception] = LockError):
        self.path, self.what, self.place, self.fix = Path(path), what, Path(place), fix
        self.unwritable_fix = unwritable_fix
        self.error = error
        self._mine: bytes | None = None

    def __enter__(self) -> LockFile:
        self.acquire()
        return self

    def __exit__(self, *exc) -> None:
        self.release()

    def acquire(self) -> None:
        """Take the lock, or raise naming its holder (or why the place can't be written)."""
        me = (json.dumps({"pid": os.getpid(), "host": socket.gethostname(),
                          "started": datetime.now().astimezone().isoformat(timespec="seconds")})
              + "\n").encode()
        for _ in range(ATTEMPTS):
            if self._create(me):
                self._took(me)
                return
            seen = self._read()
            if seen is None:  # released meanwhile: try again
                continue
            holder, stale = self._judge(*seen)
            if stale is None:
                raise self.error(self._held(holder))
            if self._take_over(seen, me):
                log.warning("%s: took over a stale lock (%s)", self.path, stale)
                self._took(me)
                return
        raise self.error(f"{self.path}: the lock kept changing while this {self.what} tried to "
                         f"take it; another is starting here: try again in a moment")

    def held(self) -> bool:
        """Whether the lock file is still the one this object wrote."""
        if self._mine is None:
            return False
        try:
            return self.path.read_bytes() == self._mine
        except OSError:
            return False

    def release(self) -> None:
        """Remove the lock if it is still ours."""
        if self._mine is None:
            return
        try:
            if self.path.read_bytes() == self._mine:
                self.path.unlink()
        except OSError:
            pass
        self._mine = None
        _HELD.discard(os.path.abspath(self.path))

    def _took(self, me: bytes) -> None:
        self._mine = me
        _HELD.add(os.path.abspath(self.path))

    # -- the parts

    def _unwritable(self, exc: OSError) -> Exception:
        return self.error(f"{self.place}: can't write there ({exc.strerror or exc}); "
                          f"{self.unwritable_fix}. Nothing has run.")

    def _create(self, me: bytes) -> bool:
        try:
            fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
        except FileExistsError:
            return False
        except OSError as exc:
            raise self._unwritable(exc) from None
        try:
            try:
                os.write(fd, me)
            finally:
                os.close(fd)
        except OSError as exc:  # a full disk, say
            self.path.unlink(missing_ok=True)
            raise self._unwritable(exc) from None
        return True

    def _read(self) -> tuple[bytes, float] | None:
        """The lock's content and modification time; None if there is no lock."""
        try:
            mtime = self.path.stat().st_mtime
        except FileNotFoundError:
            return None
        except OSError:
            return b"", time.time()
        try:
            return self.path.read_bytes(), mtime
        except FileNotFoundError:
            return None
        except OSError:  # unreadable: judged as garbage, by its age
            return b"", mtime

    def _judge(self, data: bytes, mtime: float) -> tuple[dict | None, str | None]:
        """(the holder as read, or None; why the lock is stale, or None if it is held)."""
        try:
            h = json.loads(data)
            ok = (isinstance(h, dict) and isinstance(h.get("pid"), int)
                  and not isinstance(h["pid"], bool) and h["pid"] > 0
                  and isinstance(h.get("host"), str))
        except ValueError:
            ok = False
        if not ok:
            age = time.time() - mtime
            if age > GARBAGE_LOCK_STALE_S:
                return None, f"not a lock's content, and {age:.0f} s old"
            return None, None
        if h["host"] != socket.gethostname():
            return h, None  # another host's: never ours to judge
        if h["pid"] == os.getpid():  # ours: held by this process, or left by a namesake
            if os.path.abspath(self.path) in _HELD:  # a restarted container reuses pids
                return h, None
            return h, f"it names this process ({h['pid']}), which does not hold it"
        try:
            os.kill(h["pid"], 0)
        except ProcessLookupError:
            return h, f"its process {h['pid']} on this host is gone"
        except OSError:  # alive, another user's (EPERM); or no such check here (Windows)
            pass
        return h, None

    def _held(self, h: dict | None) -> str:
        lock = self.path
        if h is None:
            return (f"{self.place}: {lock} exists but isn't readable as a lock (it is being "
                    f"written at this moment, or is damaged); try again in a minute (a damaged "
                    f"one is then taken over), or remove it if no {self.what} works there")
        who = f"pid {h['pid']} on host {h['host']}, started {h.get('started', '(unknown)')}"
        if h["host"] != socket.gethostname():
            return (f"{self.place}: a {self.what} on another host works in this folder "
                    f"({who}; {lock}). A lock of another host is never taken over "
                    f"automatically: wait for it to finish, or, if that process is gone, "
                    f"remove {lock}")
        return (f"{self.place}: another {self.what} is working in this folder ({who}; {lock}). "
                f"Wait for it to finish or {self.fix}; if process {h['pid']} is no "
                f"longer that {self.what}, remove {lock}")

    def _take_over(self, seen: tuple[bytes, float], me: bytes) -> bool:
        with self._serialised():
            now = self._read()
            if now != seen or self._judge(*now)[1] is None:
                return False  # changed or no longer stale: judged again from the start
            tmp = self.path.with_name(f"{self.path.name}.{os.getpid()}."
                                      f"{uuid.uuid4().hex[:8]}.tmp")
            try:
                tmp.write_bytes(me)
                os.replace(tmp, self.path)
            except OSError as exc:
                tmp.unlink(missing_ok=True)
                raise self._unwritable(exc) from None
        now = self._read()
        return now is not None and now[0] == me

    @contextlib.contextmanager
    def _serialised(self):
        """An exclusive flock of the lock's folder for the take-over, waited for at most
        TAKE_OVER_WAIT_S.  Where the folder can't be flocked (some network filesystems)
        the take-over is not serialised: two processes taking over one stale lock in the
        same instant could then both go on; the read-back after the replace narrows that
        window but does not close it."""
        fd = None
        if fcntl is not None:
            try:
                fd = os.open(self.path.parent, os.O_RDONLY)
            except OSError:
                fd = None
        try:
            deadline = time.monotonic() + TAKE_OVER_WAIT_S
            while fd is not None:
                try:
                    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    break
                except BlockingIOError:
                    if time.monotonic() > deadline:
                        raise self.error(
                            f"{self.path}: another process has been taking over this stale "
                            f"lock for {TAKE_OVER_WAIT_S:g} s without finishing; try again"
                        ) from None
                    time.sleep(0.05)
                except OSError:  # no flock here
                    break
            yield
        finally:
            if fd is not None:
                os.close(fd)  # lets go of the flock
