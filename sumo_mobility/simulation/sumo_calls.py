"""The controller's per-vehicle calls into SUMO, made in one C++ loop a step where it can.

Every step the controller asks SUMO each running vehicle's speed, the route index of the few
past their edge's end and the lane and position of those that moved onto a next edge, and
sends the commands that changed.  From Python each call pays libsumo's SWIG wrapper as well
as SUMO's own work: a third of the issue's call floor at 1,000 vehicles
(``bench/controller_overhead.py`` measures the floor both ways).  The extension
``_sumo_calls`` (``_sumo_calls.cpp``, built when the package is installed where a C++
compiler is) makes the same calls, in the same order and with the same arguments, from a C++
loop straight into libsumo's functions, so a run's results are the same bit for bit either
way.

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

    def get_speeds(self, ids: list) -> np.ndarray:
        """Each vehicle's speed [m/s], in the order of ``ids``."""
        return np.fromiter(map(self._get_speed, ids), float, len(ids))

    def get_route_indices(self, ids: list, rows: np.ndarray) -> np.ndarray:
        """The route index of the vehicles ``ids[rows]``."""
        return np.fromiter(map(self._get_route_index, map(ids.__getitem__, rows.tolist())),
                           np.int64, rows.size)

    def get_lanes(self, ids: list, rows: np.ndarray) -> tuple[list, np.ndarray]:
        """The lane of each vehicle ``ids[rows]`` (a list of lane ids) and its position on
        it [m]."""
        which = list(map(ids.__getitem__, rows.tolist()))
        return (list(map(self._get_lane_id, which)),
                np.fromiter(map(self._get_lane_position, which), float, rows.size))

    def send(self, kind: str, ids: list, rows: np.ndarray, values: np.ndarray) -> None:
        """``setSpeed`` (kind "speed") or ``setSpeedFactor`` ("speed_factor") of
        ``values[k]`` to vehicle ``ids[rows[k]]``, in the order of ``rows``."""
        _drain(map(self._set[kind], map(ids.__getitem__, rows.tolist()), values.tolist()))


class CompiledCalls:
    """The same calls from the C++ loop of ``_sumo_calls``; its errors (SUMO's, such as a
    vehicle unknown) are raised as libsumo's ``TraCIException``, as the bindings raise."""

    kind = "compiled"

    def __init__(self, lib, module):
        self._m, self._error = module, lib.TraCIException
        self._set = {"speed": module.set_speeds, "speed_factor": module.set_speed_factors}

    def get_speeds(self, ids: list) -> np.ndarray:
        out = np.empty(len(ids))
        try:
            self._m.get_speeds(ids, out)
        except RuntimeError as exc:
            raise self._error(str(exc)) from None
        return out

    def get_route_indices(self, ids: list, rows: np.ndarray) -> np.ndarray:
        out = np.empty(rows.size, np.int64)
        try:
            self._m.get_route_indices(ids, rows, out)
        except RuntimeError as exc:
            raise self._error(str(exc)) from None
        return out

    def get_lanes(self, ids: list, rows: np.ndarray) -> tuple[list, np.ndarray]:
        pos = np.empty(rows.size)
        try:
            return self._m.get_lanes(ids, rows, pos), pos
        except RuntimeError as exc:
            raise self._error(str(exc)) from None

    def send(self, kind: str, ids: list, rows: np.ndarray, values: np.ndarray) -> None:
        try:
            self._set[kind](ids, rows, values)
        except RuntimeError as exc:
            raise self._error(str(exc)) from None


#: libsumo::Vehicle's functions the loop calls, by their C++ (Itanium ABI) names in
#: _libsumo.so: ``static double getSpeed(const std::string&)`` and so on, in the order
#: ``_sumo_calls.bind`` takes them
_STRING_ARG = "ERKNSt7__cxx1112basic_stringIcSt11char_traitsIcESaIcEEE"
SYMBOLS = {name: f"_ZN7libsumo7Vehicle{len(name)}{name}{_STRING_ARG}{extra}"
           for name, extra in (("getSpeed", ""), ("getRouteIndex", ""), ("getLaneID", ""),
                               ("getLanePosition", ""), ("setSpeed", "d"),
                               ("setSpeedFactor", "d"))}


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
