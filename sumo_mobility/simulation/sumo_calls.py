"""The controller's per-vehicle calls into SUMO, made in one C++ loop a step where it can.

Every step the controller asks SUMO each running vehicle's speed, the route index of the few
past their edge's end and the lane and position of those that moved onto a next edge, and
sends the commands that changed; each departing vehicle it asks seven things (its type,
route, route index, lane, position, speed and speed factor).  From Python each call pays
libsumo's SWIG wrapper as well as SUMO's own work: a third of the issue's call floor at 1,000
vehicles
(``bench/controller_overhead.py`` measures the floor both ways).  The extension
``_sumo_calls`` (``_sumo_calls.cpp``, built when the package is installed where a C++
compiler is) makes the same calls, with the same arguments, from a C++ loop straight into
libsumo's functions, so a run's results are the same bit for bit either way.

The loop also does the little arithmetic between the getters (each vehicle's odometer, and
whether it is past its edge's end), so that the step's first look at its vehicles is one
call: :meth:`CompiledCalls.sense`.  Right after SUMO's step, each distinct piece of work
pays for caches SUMO has emptied (``bench/cold_after_step.py``), so one call costs less than
the five it replaces (``step_kernels.odometers``, ``past_edge_end`` and ``moved_on``, and
two kinds of getter).  :meth:`PythonCalls.sense` is those five, and gives the same values.

:func:`vehicle_calls` gives that where it can: with libsumo (not TraCI, for sumo-gui), with
the extension built, and with the libsumo loaded holding the functions the loop calls;
otherwise the same calls are made from Python.  The environment variable
``SUMO_MOBILITY_CALLS`` chooses: ``auto`` (the default), ``python`` (from Python, even where
the loop is built) or ``compiled`` (the loop, or an error saying why it can't be had).
"""

from __future__ import annotations

import ctypes
import logging
import os
from collections import deque
from typing import NamedTuple

import numpy as np

from .errors import SimulationError

log = logging.getLogger(__name__)

#: the environment variable that chooses where the calls are made from, and its values
ENV_VAR = "SUMO_MOBILITY_CALLS"
CHOICES = ("auto", "python", "compiled")


def sumo_call(lib, domain: str, name: str):
    """The function behind ``lib.<domain>.<name>``: libsumo's own binding where there is
    one (``libsumo.vehicle.getSpeed`` is a Python wrapper around
    ``libsumo._libsumo.vehicle_getSpeed``; called per vehicle and step, the wrapper costs
    about a fifth of the call), else the API's function (TraCI, for sumo-gui)."""
    raw = getattr(getattr(lib, "_libsumo", None), f"{domain}_{name}", None)
    return raw if callable(raw) else getattr(getattr(lib, domain), name)


def _drain(calls) -> None:
    """Make every call of an iterator of calls (``map``), at C speed."""
    deque(calls, maxlen=0)


#: a departing vehicle's getters, in the order of :meth:`PythonCalls.departing`'s tuples
DEPARTING = ("getTypeID", "getRoute", "getRouteIndex", "getLanePosition", "getSpeed",
             "getLaneID", "getSpeedFactor")


class Tracks(NamedTuple):
    """What the step's first look reads to move a vehicle onto its next route edge."""

    routes: dict  #: vehicle id → its route's edge indices (a tuple of ints)
    lane_edge: dict  #: lane id → its edge's index
    lane_length: dict  #: lane id → its length [m]
    edge_length: list  #: each edge's length [m] (for a lane not in ``lane_length``)


class Sensed(NamedTuple):
    """What the step's first look at its vehicles found (:meth:`PythonCalls.sense`)."""

    speeds: np.ndarray  #: each vehicle's speed after SUMO's step [m/s]
    moved: np.ndarray  #: the distance SUMO's position update moved it [m]
    odo0: np.ndarray  #: its odometer before the step [m]
    #: (row, route index, edge's end odometer [m]) of each vehicle on a corridor's route
    #: that got past its edge's end, as they were then
    crossed: list
    #: (row, route index left, route index entered, entry odometer [m]) of each vehicle on
    #: a corridor's route that moved on to a next route edge (its columns updated)
    entered: list
    #: (row, route index, lane id, lane position [m]) of each that moved on to a route
    #: index whose edge, on the route known, isn't its lane's: SUMO replaced the route
    stale: list


def edge_at(route: tuple, r: int) -> int:
    """The edge index at route index ``r`` of a route's edge indices (-1 past its end: SUMO
    replaced the route); ``_sumo_calls.cpp``'s ``Tracks::edge_at`` is its twin."""
    return route[r] if r < len(route) else -1


def enter_edges(fleet, on: list) -> list:
    """Vehicles that moved on enter their next edges (``on``: row, route index, edge index,
    lane position [m], lane length [m] of each; ``step_kernels.enter_edges``); returns the
    :attr:`Sensed.entered` tuples of those whose routes run a corridor."""
    if not on:
        return []
    from . import step_kernels  # here, not at the top: numba's import takes most of a second
    f = fleet
    rows, r1, edge, pos, length = zip(*on)
    at, r0, entry = step_kernels.enter_edges(
        np.array(rows, np.int64), np.array(r1, np.int64), np.array(edge, np.int64),
        np.array(pos), np.array(length), f.odo, f.corridors, f.route_index, f.edge,
        f.entry_odo, f.end_odo, f.polling)
    return [(rows[j], int(r0[j]), r1[j], float(entry[j])) for j in at.tolist()]


class PythonCalls:
    """The calls from Python, one binding call per vehicle (libsumo's or TraCI's)."""

    kind = "python"

    def __init__(self, lib):
        self._get_speed = sumo_call(lib, "vehicle", "getSpeed")
        self._get_route_index = sumo_call(lib, "vehicle", "getRouteIndex")
        self._get_lane_id = sumo_call(lib, "vehicle", "getLaneID")
        self._get_lane_position = sumo_call(lib, "vehicle", "getLanePosition")
        self._set = {"speed": sumo_call(lib, "vehicle", "setSpeed"),
                     "speed_factor": sumo_call(lib, "vehicle", "setSpeedFactor")}
        self._departing = tuple(sumo_call(lib, "vehicle", name) for name in DEPARTING)
        # here, not at the top: numba's import takes most of a second (step_kernels)
        from . import step_kernels
        self._kernels = step_kernels

    def get_speeds(self, ids: list) -> np.ndarray:
        """Each vehicle's speed [m/s], in the order of ``ids``."""
        return np.fromiter(map(self._get_speed, ids), float, len(ids))

    def departing(self, ids) -> list:
        """A departure's getters (:data:`DEPARTING`) of each vehicle of ``ids``."""
        return [tuple(get(vid) for get in self._departing) for vid in ids]

    def sense(self, fleet, dt: float, ballistic: bool, tracks: Tracks) -> Sensed:
        """Stage 2 and stage 3 up to the corridors' events: each vehicle's speed
        (``getSpeed``), the distance SUMO's position update moved it and its odometer,
        advanced (``fleet.odo``); of those past their edge's end (marked ``fleet.polling``)
        the route index (``getRouteIndex``), and of those that moved on to a next route
        index the lane and position (``getLaneID``, ``getLanePosition``); those whose lane
        is on their route's edge there enter it (``fleet.route_index``, ``edge``,
        ``entry_odo``, ``end_odo``, ``polling``), the others are listed as stale."""
        f, k = fleet, self._kernels
        ids = f.ids
        speeds = self.get_speeds(ids)
        moved, odo0 = k.odometers(speeds, f.v_prev, f.odo, dt, ballistic)
        poll, crossed = k.past_edge_end(f.odo, f.end_odo, f.polling, f.corridors)
        crossed_now = list(zip(crossed.tolist(), f.route_index[crossed].tolist(),
                               f.end_odo[crossed].tolist()))
        r1 = np.fromiter(map(self._get_route_index, map(ids.__getitem__, poll.tolist())),
                         np.int64, poll.size)
        _at, movers, r1 = k.moved_on(poll, r1, f.route_index)
        entered, stale = self._onto_next_edges(f, tracks, movers.tolist(), r1.tolist())
        return Sensed(speeds, moved, odo0, crossed_now, entered, stale)

    def _onto_next_edges(self, fleet, tracks: Tracks, rows: list, r1: list) -> tuple:
        """Fleet rows ``rows``, moved on to route indices ``r1``: (entered, stale) of
        :class:`Sensed`, those entered moved onto their edges (:func:`enter_edges`)."""
        f = fleet
        which = list(map(f.ids.__getitem__, rows))
        lanes = list(map(self._get_lane_id, which))
        pos = list(map(self._get_lane_position, which))
        on, stale = [], []  # each onto its route's next edge, or SUMO replaced the route
        for i, vid, r, lane, x in zip(rows, which, r1, lanes, pos):
            edge = edge_at(tracks.routes[vid], r)
            if tracks.lane_edge.get(lane, -2) == edge:
                on.append((i, r, edge, x, tracks.lane_length.get(lane,
                                                                  tracks.edge_length[edge])))
            else:
                stale.append((i, r, lane, x))
        return enter_edges(f, on), stale

    def send(self, kind: str, ids: list, rows: np.ndarray, values: np.ndarray,
             sent: np.ndarray) -> None:
        """``setSpeed`` (kind "speed") or ``setSpeedFactor`` ("speed_factor") of
        ``values[k]`` to vehicle ``ids[rows[k]]``, in the order of ``rows``; each value
        noted in ``sent[rows[k]]``."""
        _drain(map(self._set[kind], map(ids.__getitem__, rows.tolist()), values.tolist()))
        sent[rows] = values


class CompiledCalls:
    """The same calls from the C++ loop of ``_sumo_calls``; its errors (SUMO's, such as a
    vehicle unknown) are raised as libsumo's ``TraCIException``, as the bindings raise."""

    kind = "compiled"

    def __init__(self, lib, module):
        self._m, self._error = module, lib.TraCIException
        self._send = {"speed": module.send_speeds, "speed_factor": module.send_speed_factors}

    def departing(self, ids) -> list:
        try:
            return self._m.departing(ids)
        except RuntimeError as exc:
            raise self._error(str(exc)) from None

    def get_speeds(self, ids: list) -> np.ndarray:
        out = np.empty(len(ids))
        try:
            self._m.get_speeds(ids, out)
        except RuntimeError as exc:
            raise self._error(str(exc)) from None
        return out

    def sense(self, fleet, dt: float, ballistic: bool, tracks: Tracks) -> Sensed:
        f = fleet
        speeds, moved, odo0 = np.empty((3, len(f.ids)))  # one allocation
        try:
            crossed, entered, stale = self._m.sense(
                f.ids, (f.v_prev, f.odo, f.end_odo, f.polling, f.corridors, f.route_index,
                        f.edge, f.entry_odo), dt, ballistic, tracks, speeds, moved, odo0)
        except RuntimeError as exc:
            raise self._error(str(exc)) from None
        return Sensed(speeds, moved, odo0, crossed, entered, stale)

    def send(self, kind: str, ids: list, rows: np.ndarray, values: np.ndarray,
             sent: np.ndarray) -> None:
        try:
            self._send[kind](ids, rows, values, sent)
        except RuntimeError as exc:
            raise self._error(str(exc)) from None


#: libsumo::Vehicle's functions the loop calls, by their C++ (Itanium ABI) names in
#: _libsumo.so: ``static double getSpeed(const std::string&)`` and so on, in the order
#: ``_sumo_calls.bind`` takes them
_STRING_ARG = "ERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE"
SYMBOLS = {name: f"_ZN7libsumo7Vehicle{len(name)}{name}{_STRING_ARG}{extra}"
           for name, extra in (("getSpeed", ""), ("getRouteIndex", ""), ("getLaneID", ""),
                               ("getLanePosition", ""), ("setSpeed", "d"),
                               ("setSpeedFactor", "d"), ("getTypeID", ""), ("getRoute", ""),
                               ("getSpeedFactor", ""))}


def compiled_module(lib) -> tuple:
    """(the ``_sumo_calls`` extension bound to ``lib``'s C++ functions, None), or (None, why
    not): ``lib`` is not libsumo, or the extension is not built, or the libsumo loaded
    lacks a function it calls."""
    path = getattr(getattr(lib, "_libsumo", None), "__file__", None)
    if path is None:  # TraCI (sumo-gui): the calls cross a socket, one at a time
        return None, f"{getattr(lib, '__name__', lib)} is not libsumo"
    try:
        from . import _sumo_calls
    except ImportError as exc:
        return None, f"the extension sumo_mobility.simulation._sumo_calls: {exc}"
    try:
        # the very library SWIG's calls reach, already loaded (its symbols stay local:
        # made global, they would stand in for other libraries' of the same names)
        loaded = ctypes.CDLL(path, mode=getattr(os, "RTLD_NOLOAD", 0))
        addresses = [ctypes.cast(getattr(loaded, symbol), ctypes.c_void_p).value
                     for symbol in SYMBOLS.values()]
    except (OSError, AttributeError) as exc:
        return None, f"{path} lacks a function the loop calls: {exc}"
    _sumo_calls.bind(*addresses)
    return _sumo_calls, None


def vehicle_calls(lib):
    """The controller's per-vehicle calls for ``lib``, as :data:`ENV_VAR` chooses (see the
    module docstring): compiled where it can, else from Python."""
    choice = os.environ.get(ENV_VAR, "auto") or "auto"
    if choice not in CHOICES:
        raise SimulationError(f"environment variable {ENV_VAR}={choice!r}: not one of "
                              f"{', '.join(CHOICES)}; unset it for the default, auto")
    if choice == "python":
        return PythonCalls(lib)
    module, why = compiled_module(lib)
    if module is not None:
        return CompiledCalls(lib, module)
    if choice == "compiled":
        raise SimulationError(f"{ENV_VAR}=compiled, but the controller's calls can't be made "
                              f"from C++: {why}. With a C++ compiler (g++), reinstall the "
                              f"package (python -m pip install -e .) to build the extension, "
                              f"or unset {ENV_VAR}")
    log.debug("the controller's calls from Python: %s", why)
    return PythonCalls(lib)
