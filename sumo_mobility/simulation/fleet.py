"""Per-vehicle state as a struct of numpy arrays, one row per running vehicle.

Rows are appended when vehicles depart and dropped when they arrive, so the
arrays hold exactly the running vehicles and never grow over a long run.
"""

from __future__ import annotations

from itertools import compress

import numpy as np

from ..model.mobility import N_STATES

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
}


class Fleet:
    def __init__(self):
        self.ids: list[str] = []
        self.cols = {k: np.zeros((0,) + shape, dtype) for k, (dtype, shape) in COLUMNS.items()}

    def __len__(self) -> int:
        return len(self.ids)

    def __getattr__(self, name):
        try:
            return self.__dict__["cols"][name]
        except KeyError:
            raise AttributeError(name) from None

    def __setattr__(self, name, value):
        # in-place updates (f.odo += x) come back through here and must land in the columns
        if name in COLUMNS:
            self.__dict__["cols"][name] = value
        else:
            super().__setattr__(name, value)

    def append(self, ids: list[str], **values) -> None:
        missing = set(COLUMNS) - set(values)
        if missing:
            raise ValueError(f"Fleet.append: missing columns {sorted(missing)}")
        self.ids.extend(ids)
        for k, v in values.items():
            dtype, shape = COLUMNS[k]
            arr = np.asarray(v, dtype).reshape((len(ids),) + shape)
            self.cols[k] = np.concatenate([self.cols[k], arr])

    def rows_of(self, ids) -> np.ndarray:
        """Row of each id (ids not in the fleet are skipped)."""
        where = dict(zip(self.ids, range(len(self.ids))))
        return np.fromiter((where[v] for v in ids if v in where), np.int64)

    def keep(self, mask: np.ndarray) -> None:
        self.ids = list(compress(self.ids, mask))
        for k in self.cols:
            self.cols[k] = self.cols[k][mask]
