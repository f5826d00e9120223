"""Stop signals (Ctrl-C, SIGTERM) that a run must not lose.

The CLI's handlers raise their exception where the program is, so that a run closes SUMO
and cleans up.  Inside a numba kernel's call that can go wrong: the kernel, boxing its
results, runs a little Python (numba's ``_numba_unpickle``), the handler runs there, and
numba hands its exception back inside two ``SystemError`` ("returned a result with an
exception set"), or loses it and returns normally (both seen in a real run).  So a handler
notes its exception here before raising it (:func:`note`), a run's step raises a stop still
noted (:func:`take`), and whoever handles the stop clears it (:func:`clear`).
"""

from __future__ import annotations

#: the stop a handler raised that nobody has handled yet (one at most)
PENDING: list[BaseException] = []


def note(exc: BaseException) -> BaseException:
    """Note ``exc``, the exception a stop signal's handler raises; returns it."""
    PENDING[:] = [exc]
    return exc


def take() -> BaseException | None:
    """The stop noted and not yet handled (now handled), or None."""
    return PENDING.pop() if PENDING else None


def clear() -> None:
    """The stop is handled."""
    PENDING.clear()
