"""Per-vehicle state as a struct of numpy arrays, one row per running vehicle.

Rows are appended when vehicles depart and dropped when they arrive, so the
arrays hold exactly the running vehicles and never grow over a long run.

The columns live in a few preallocated blocks, one per dtype (the model states ``z`` in
one of their own), that grow by doubling: a departure writes into the spare rows, an
arrival compacts the blocks in place (one compiled loop, ``step_kernels.compact_rows``; the
order of the rows is kept).  Where the extension ``_fleet_rows`` is built (``_fleet_rows.cpp``),
an arrival's rows and their dropping are one call of it each, with the same results: a step
has few arrivals, and right after SUMO's step each distinct piece of work pays for cold
caches, so fewer pieces cost less than faster ones.

Each column, read as ``fleet.odo``, is a contiguous view of its block's first
``len(fleet)`` entries; assigning to it (``fleet.odo = x``, ``fleet.odo += x``) writes into
the block.  A view read before an ``append`` or ``keep`` is stale after it (take a
``.copy()`` to keep a snapshot).
"""

from __future__ import annotations

from bisect import bisect_left
from itertools import compress

import numpy as np

from ..model.mobility import N_STATES

try:  # optional, as the controller's C++ loop is (setup.py)
    from . import _fleet_rows
except ImportError:
    _fleet_rows = None

#: Who drives a vehicle: SUMO alone, the paper's readings (setSpeed), the physical mode.
SUMO, PAPER, PHYSICAL = 0, 1, 2

COLUMNS = {
    "z": (np.float64, (N_STATES,)),  # model states (see mobility.STATES)
    "mode": (np.int64, ()),  # SUMO, PAPER or PHYSICAL
    "model": (np.int64, ()),  # index into the run's distinct models of that mode
    "pedal": (np.float64, ()),  # pedal force held over the next step [N]
    "pedal_const": (np.float64, ()),  # constant-mode pedal [N]
    "v_sent": (np.float64, ()),  # last speed sent with setSpeed [m/s] (NaN: none yet)
    "v_prev": (np.float64, ()),  # SUMO's speed after the previous step [m/s]
    "odo": (np.float64, ()),  # distance driven since departure [m]
    "route_index": (np.int64, ()),
    "edge": (np.int64, ()),  # index into the run's edge table
    "entry_odo": (np.float64, ()),  # odometer where the front entered the current edge [m]
    "end_odo": (np.float64, ()),  # odometer where it leaves it [m]
    "polling": (np.bool_, ()),  # past the edge's end, waiting to see the next edge
    "v_max": (np.float64, ()),  # the vehicle type's maximum speed [m/s]
    "speed_factor": (np.float64, ()),
    "sampled": (np.bool_, ()),  # logs a time series (Rerun)
    "ft": (np.float64, ()),  # tractive force over the last step [N]
    "sf_sent": (np.float64, ()),  # speed factor last sent (physical mode; NaN: none)
    "sf_edge": (np.int64, ()),  # the edge that speed factor was chosen for (-1: none)
    "corridors": (np.bool_, ()),  # its route runs a corridor (events to record)
}
#: the scalar columns of each block, in block order (``z`` has a block of its own)
_BLOCKS = {dt: [k for k, (d, shape) in COLUMNS.items() if d is dt and shape == ()]
           for dt in (np.float64, np.int64, np.bool_)}
_INITIAL_CAPACITY = 64
#: the most fleet sizes whose column views are kept (2.8 KB of view objects each,
#: tracemalloc over 100 sizes)
_VIEW_CACHE_SIZES = 128


class Fleet:
    def __init__(self, native: bool | None = None):
        """native: rows found and dropped by the ``_fleet_rows`` extension (True: it must be
        built), or in Python and a compiled loop (False); None: the extension where built."""
        if native and _fleet_rows is None:
            raise ValueError("Fleet(native=True): the extension sumo_mobility.simulation."
                             "_fleet_rows is not built (reinstall the package with a C++ "
                             "compiler)")
        d = self.__dict__
        d["_native"] = None if native is False else _fleet_rows
        d["ids"] = []
        d["_n"] = 0
        d["_cap"] = 0
        d["_next_serial"] = 0
        d["_serial_of"] = {}  # vehicle id → its serial (departure order)
        # the serial of each row: ascending, the rows keep departure order (a list, so
        # that a step's few arrivals find their rows by bisection without numpy's calls)
        d["_serials"] = []
        d["_blocks"] = {}
        # here, not at the top: numba's import takes most of a second (step_kernels)
        from . import step_kernels
        d["_kernels"] = step_kernels
        self._allocate(_INITIAL_CAPACITY)

    # -- storage ---------------------------------------------------------------------------
    def _allocate(self, cap: int) -> None:
        """Blocks of ``cap`` rows, the running rows copied over; the views rebuilt."""
        n, old = self._n, self._blocks
        new = {"z": np.zeros((cap, N_STATES))}
        for dt, names in _BLOCKS.items():
            new[dt] = np.zeros((len(names), cap), dt)
        for key, blk in old.items():
            if key == "z":
                new[key][:n] = blk[:n]
            else:
                new[key][:, :n] = blk[:, :n]
        self.__dict__["_blocks"] = new
        self.__dict__["_column_blocks"] = [new[dt] for dt in _BLOCKS]
        self.__dict__["_view_cache"] = {}  # views of the old blocks: gone with them
        self.__dict__["_cap"] = cap
        self._views()

    def _views(self) -> None:
        """The column views of the first ``len(self)`` rows, as instance attributes.

        A step calls this twice, just after SUMO's step, where every distinct numpy call
        pays again for cold caches, and making the views is 30-odd numpy calls.  The
        fleet's size wanders within a few dozen of its mean, so the views of each size are
        kept (until the blocks are reallocated) and, met again, are one dict update."""
        d, n, cache = self.__dict__, self._n, self._view_cache
        views = cache.get(n)
        if views is None:
            if len(cache) >= _VIEW_CACHE_SIZES:  # a fleet on the move: stay bounded
                cache.clear()
            blocks = self._blocks
            views = cache[n] = {"z": blocks["z"][:n]}
            for dt, names in _BLOCKS.items():
                views.update(zip(names, blocks[dt][:, :n]))
        d.update(views)

    @property
    def kind(self) -> str:
        """Where the rows are found and dropped: "compiled" (the extension) or "python"."""
        return "python" if self._native is None else "compiled"

    def nbytes(self) -> int:
        """Bytes the fleet's arrays hold (capacity included)."""
        return sum(b.nbytes for b in self._blocks.values())

    # -- the public interface ---------------------------------------------------------------
    def __len__(self) -> int:
        return self._n

    @property
    def cols(self) -> dict:
        """Every column by name (views of the running rows)."""
        return {k: self.__dict__[k] for k in COLUMNS}

    def __setattr__(self, name, value):
        # f.odo = x writes into the block; f.odo += x comes back here with the view itself
        if name in COLUMNS:
            view = self.__dict__[name]
            if value is not view:
                view[...] = value
        else:
            super().__setattr__(name, value)

    def append(self, ids: list[str], **values) -> None:
        missing = set(COLUMNS) - set(values)
        if missing:
            raise ValueError(f"Fleet.append: missing columns {sorted(missing)}")
        k = len(ids)
        n0 = self._n
        n1 = n0 + k
        if n1 > self._cap:
            self._allocate(max(2 * self._cap, n1))
        blocks = self._blocks
        # each block's new rows in one conversion, from arrays or sequences of k values
        blocks["z"][n0:n1] = values["z"]
        for dtype, names in _BLOCKS.items():
            blocks[dtype][:, n0:n1] = [values[name] for name in names]
        s0 = self._next_serial
        serial = list(range(s0, s0 + k))  # one int object each, in the dict and the list
        self._serial_of.update(zip(ids, serial))
        self._serials.extend(serial)
        self.__dict__["_next_serial"] = s0 + k
        self.ids.extend(ids)
        self.__dict__["_n"] = n1
        self._views()

    def rows_of(self, ids) -> list[int]:
        """Rows of the ids, sorted (ids not in the fleet are skipped)."""
        serial_of, serials = self._serial_of, self._serials
        if self._native is not None:
            return self._native.rows_of(serial_of, serials, ids)
        return sorted(bisect_left(serials, serial_of[v]) for v in ids if v in serial_of)

    def keep(self, mask: np.ndarray) -> None:
        """Keep the rows where ``mask`` is true (in their order)."""
        self.drop(np.flatnonzero(~np.asarray(mask, bool)))

    def drop(self, gone) -> None:
        """Drop rows ``gone`` (sorted, distinct; a list, as ``rows_of`` gives, or an array);
        the others keep their order."""
        if not len(gone):
            return
        n, blocks = self._n, self._blocks
        if self._native is not None:
            self._native.drop(self.ids, self._serials, self._serial_of,
                              gone.tolist() if isinstance(gone, np.ndarray) else gone, n,
                              blocks["z"], self._column_blocks)
        else:
            self._drop_in_python(np.asarray(gone, np.int64), n)
        self.__dict__["_n"] = n - len(gone)
        self._views()

    def _drop_in_python(self, gone: np.ndarray, n: int) -> None:
        """The lists' items and the blocks' rows of ``gone`` dropped, without the extension."""
        ids, serial_of, serials = self.ids, self._serial_of, self._serials
        if gone.size < 64:  # a step's arrivals: delete them from the lists, last first
            for i in reversed(gone.tolist()):
                del serial_of[ids[i]]
                del ids[i]
                del serials[i]
        else:
            mask = np.ones(n, bool)
            mask[gone] = False
            for vid in compress(ids, ~mask):
                del serial_of[vid]
            ids[:] = compress(ids, mask)
            serials[:] = compress(serials, mask)
        blocks = self._blocks
        self._kernels.compact_rows(blocks["z"], blocks[np.float64], blocks[np.int64],
                                   blocks[np.bool_], gone, n)
