"""One libsumo simulation: the controller loop, corridor recording, the run's outputs.

This is the only module that imports libsumo, and libsumo runs one simulation per
process: :func:`run` starts it, steps it and always closes it.

Each step, after SUMO has moved the vehicles:

1. arrivals leave the fleet arrays, departures join them (type, route, lane position);
2. every running vehicle's speed is read (``vehicle.getSpeed``, the one getter read
   for all vehicles: the edge is known from the route and an odometer kept from
   SUMO's own position update, so ``getRouteIndex`` is read only for vehicles past
   the end of their edge);
3. where SUMO drove slower than commanded (a leader, a light, a junction), the
   model's speed and acceleration take SUMO's values, so nothing winds up;
4. the batched model advances one exact step with each vehicle's IRI and pedal;
5. each vehicle is sent the speed that makes SUMO's position update reproduce the
   model's distance over the step, and only where that command changed (it persists).
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import time
from dataclasses import dataclass, field
from itertools import chain
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
import pandas as pd

from .. import network
from ..errors import SumoMobilityError
from ..model import roadload as rl
from ..model import vehicle_classes
from ..model.driver import chain_steady_state, driver_pedal, feedforward_gain
from ..model.mobility import ENGINE, N_STATES, POS, SPEED
from ..model.params import VEHICLE_CLASSES
from ..model.stepper import DiscreteBank, correct_speed, step
from ..scenario import provenance, sumocfg
from ..scenario.scenario_file import SUMO_OPTIONS, Scenario
from . import corridors as corr
from . import lockfile, trips
from .fleet import PAPER, PHYSICAL, SUMO, Fleet

#: speedMode bits: 0 safe speed, 2 maximum deceleration, 3 right of way, 4 brake for red
#: lights; speed limits are kept (bit 6 off).  SUMO's safe speed also bounds each step's
#: gain by the vType's ``accel``: the model drives within the vehicle type's capability,
#: which keeps SUMO's gap acceptance at junctions true to what the vehicle can do.
SPEED_MODE = 0b0011101
MODE_NAMES = ("sumo", "paper", "physical")  # by the fleet's mode codes
SUMO_LOG = "sumo_log.txt"  # SUMO's log, where the config names none
#: the most a vehicle SUMO drives can gain in its last step, beyond its last speed (a
#: generous acceleration) [m/s²]: further from the end than that, it arrived before it
ARRIVAL_ACCEL_M_S2 = 5.0
SUMO_INPUTS = "sumo_inputs"  # additional files rewritten so that their outputs land here
#: options whose effective values every run records
RECORDED_OPTIONS = ("begin", "end", "step-length", "seed", "time-to-teleport", "scale",
                    "step-method.ballistic", "collision.action", "collision.check-junctions")
#: A command closer than this to the last one sent is not sent again [m/s].
COMMAND_TOLERANCE_M_S = 1e-4
HELD_TOLERANCE_M_S = 1e-6
#: A speed factor closer than this to the vehicle's current one is not sent [-].
SPEED_FACTOR_TOLERANCE = 1e-9


class SimulationError(SumoMobilityError, RuntimeError):
    """SUMO failed or refused the scenario; the message says what SUMO said."""


@dataclass
class RunResult:
    scenario: Scenario
    travel_times: pd.DataFrame
    corridor_summary: pd.DataFrame
    stats: dict
    out_dir: Path | None = None
    files: dict = field(default_factory=dict)
    tables: dict = field(default_factory=dict)  # more tables by name (output.trips)


def _libsumo():
    import libsumo
    return libsumo


def _traci():
    try:
        import traci
    except ImportError as exc:
        raise SimulationError("--gui drives sumo-gui through TraCI: python -m pip install "
                              "traci==1.28.0") from exc
    return traci


@dataclass(frozen=True)
class GuiOptions:
    """sumo-gui for a run: delay_ms is sumo-gui's delay between steps [ms] (None: the
    config's gui-settings-file's, else sumo-gui's own default of none)."""

    delay_ms: float | None = None


@dataclass
class _Net:
    """The network as arrays indexed by edge, built once per run."""

    edges: pd.DataFrame
    index: dict
    length: np.ndarray
    speed: np.ndarray
    iri: np.ndarray
    iri_level: np.ndarray  # per edge, its index in the bank's IRI levels
    grade: np.ndarray  # per edge, its mean grade (rise over length) [-]
    lane_length: dict  # lane id -> length
    sumonet: object = None  # the sumolib network (geometry for logging)


def _prepare_net(s: Scenario, net_path: Path) -> tuple[_Net, pd.Series]:
    edges = network.edge_table(net_path)
    try:
        iri = network.resolve_iri(edges, net_path, csv=s.iri_csv,
                                  override=dict(s.iri_override),
                                  default=s.iri_default_m_per_km, scale=s.iri_scale,
                                  uniform=s.iri_uniform_m_per_km)
    except network.NetworkError as exc:  # name the scenario whose [iri] keys these are
        raise network.NetworkError(f"{s.source}: {exc}") from None
    net = network.load_net(net_path)
    lanes = {lane.getID(): lane.getLength() for e in net.getEdges() for lane in e.getLanes()}
    return _Net(edges, {e: i for i, e in enumerate(edges["edge_id"])},
                edges["length_m"].to_numpy(float), edges["speed_m_s"].to_numpy(float),
                iri.loc[edges["edge_id"]].to_numpy(float), np.zeros(len(edges), int),
                edges["grade"].to_numpy(float), lanes, net), iri


def _corridors(s: Scenario, net: _Net, net_path: Path, iri: pd.Series):
    out = []
    sumonet = net.sumonet
    for c in s.corridors:
        ids = c.edges
        if not ids:
            for e in (c.from_edge, c.to_edge):
                if not sumonet.hasEdge(e):
                    raise network.NetworkError(f"{s.source}: corridor {c.name!r}: edge {e!r} "
                                               f"not in {net_path}")
            path, _ = sumonet.getShortestPath(sumonet.getEdge(c.from_edge),
                                              sumonet.getEdge(c.to_edge))
            if not path:
                raise network.NetworkError(f"{s.source}: corridor {c.name!r}: no route from "
                                           f"{c.from_edge!r} to {c.to_edge!r}")
            ids = tuple(e.getID() for e in path)
        else:
            _check_contiguous(s, c.name, ids, sumonet, net_path)
        out.append(corr.compile_corridor(c.name, ids, net.edges, iri))
    return out


def _check_contiguous(s: Scenario, name: str, ids, sumonet, net_path) -> None:
    """Each edge of a corridor must lead onto the next: one a vehicle can drive in order."""
    unknown = [e for e in ids if not sumonet.hasEdge(e)]
    if unknown:
        raise network.NetworkError(f"{s.source}: corridor {name!r}: edge(s) {unknown} not in "
                                   f"{net_path}")
    for a, b in zip(ids, ids[1:]):
        nxt = sumonet.getEdge(a).getOutgoing()
        if sumonet.getEdge(b) not in nxt:
            hint = " (listed in reverse order?)" if sumonet.getEdge(a) in \
                sumonet.getEdge(b).getOutgoing() else ""
            raise network.NetworkError(
                f"{s.source}: corridor {name!r}: edge {a!r} does not lead onto {b!r}{hint}; "
                f"list the edges in driving order, each connected to the next (edges from "
                f"{a!r}: {sorted(e.getID() for e in nxt)[:8]}), or give from/to instead")


def _sumo_command(s: Scenario, out_dir: Path, scratch: Path) -> list[str]:
    """The SUMO command line of a run: the user's config as ``sumo -c`` reads it, plus only
    what the scenario sets, with every output sent to the run folder under its own name."""
    config = dict(s.config_options)
    opts: dict[str, str | None] = {}
    if s.sumocfg is None or str(s.net) != config.get("net-file"):
        opts["net-file"] = str(s.net)
    routes = ",".join(map(str, s.routes))
    if s.sumocfg is None or routes != config.get("route-files"):
        opts["route-files"] = routes
    additional = [sumocfg.redirect_additional(a, out_dir, scratch) for a in s.additional]
    if s.trips:
        args, add = trips.sumo_args(out_dir, [*s.routes, *s.additional], s.begin_s, s.end_s)
        opts.update(sumocfg.parse_args(args))
        additional.append(add)
    add_text = ",".join(map(str, additional))
    if add_text != config.get("additional-files", ""):
        opts["additional-files"] = add_text
    for name in sorted(s.explicit):
        opts[SUMO_OPTIONS[name][0]] = repr(getattr(s, name)) if name != "seed" else str(s.seed)
    # outputs the config names go to the run folder, not next to the (maybe read-only) config
    for name, path in sumocfg.output_options(config, out_dir).items():
        opts.setdefault(name, path)  # those we set for our own tables replace the config's
    opts.setdefault("log", str(out_dir / SUMO_LOG))
    opts.update({"no-step-log": "true", "duration-log.disable": "true"})  # console only
    if s.vehroute_exit_times:
        opts.update({"vehroute-output": str(out_dir / "vehroutes.xml"),
                     "vehroute-output.exit-times": "true",
                     "vehroute-output.write-unfinished": "true"})
    opts.update(sumocfg.parse_args(s.sumo_args))  # sumo.args may override any option
    return ["sumo"] + (["-c", str(s.sumocfg)] if s.sumocfg is not None else []) \
        + sumocfg.command(opts)


def _relative(cmd: list[str], folder: Path) -> list[str]:
    """The command with absolute paths written relative to ``folder``."""
    def rel(token: str) -> str:
        parts = token.split(",")
        if not all(p.startswith("/") for p in parts):
            return token
        return ",".join(os.path.relpath(p, folder) for p in parts)
    return [rel(t) for t in cmd]


class _Controller:
    """The per-step work of one run, holding the fleet and the precomputed tables.

    Each vehicle is driven by one of three: SUMO alone (vClasses without parameters),
    the paper's readings (a speed command from the exact model step) or the physical
    mode (SUMO's own choice, capped where roughness and physics say so).
    """

    def __init__(self, s: Scenario, lib, net: _Net, comp: list, log_: corr.TraversalLog):
        self.s, self.lib, self.net, self.corridors, self.trav = s, lib, net, comp, log_
        self.dt = s.step_length_s
        self.fleet = Fleet()
        self.routes: dict[str, np.ndarray] = {}
        self.route_corridors: dict[str, list] = {}
        self.types: dict[str, str] = {}
        self.type_info: dict[str, tuple] = {}
        specs = [s.vehicle] + [spec for _, spec in s.vehicle_types]
        self.models = list(dict.fromkeys(sp.model() for sp in specs if not sp.physical))
        self.phys_models: list = []
        self.road: rl.RoadArrays | None = None
        if s.pedal_mode == "driver":
            levels = np.arange(0.0, s.pedal_max_N + 1.0, 1.0)
        else:
            levels = np.array([s.pedal_force_N] + [f for _, f in s.pedal_types])
        self.bank = DiscreteBank.build(self.models, net.iri, levels, self.dt) \
            if s.controller and self.models else None
        if self.bank is not None:
            net.iri_level[:] = self.bank.iri_index(net.iri)
        self.ff = np.array([feedforward_gain(p) for p in self.models])
        # Ft = (Rw/β)·τr/τn · engine speed: the chain's output row, per model
        self.ft_gain = np.array([p.wheel_gain * p.transmission.tau_r_ratio
                                 / p.transmission.tau_n_rpm_s_per_rad for p in self.models])
        n_edges, n_cls = len(net.length), len(VEHICLE_CLASSES)
        #: per edge and physical class: vehicle-m, vehicle-s, wheel energy [J], its roughness
        #: part [J], fuel [l]
        self.energy = {k: np.zeros((n_edges, n_cls))
                       for k in ("distance_m", "time_s", "wheel_J", "roughness_J", "fuel_l")}
        self.driven_by = dict.fromkeys(MODE_NAMES, 0)  # departures by who drives them
        self.record = False  # keep this step's commands for the observers
        self.sent: list[tuple[str, str, float]] = []  # (kind, vehicle, value) this step
        self.ballistic = False
        self.logger = None

    def declared_models(self) -> list:
        """The models the scenario names (physical ones as their class defaults)."""
        specs = [self.s.vehicle] + [spec for _, spec in self.s.vehicle_types]
        return self.models + list(dict.fromkeys(sp.model(sp.vehicle_class) for sp in specs
                                                if sp.physical))

    # -- departures and arrivals -------------------------------------------------------
    def _who_drives(self, vtype: str) -> tuple[int, object]:
        """(mode, model) of a vType by the vClass rule; an explicit misfit is an error."""
        s, VT = self.s, self.lib.vehicletype
        if not s.controller:
            return SUMO, None
        spec, explicit = s.spec_for_type(vtype)
        vclass = VT.getVehicleClass(vtype)
        extra = dict(s.vehicle_classes)
        cls = spec.vehicle_class or extra.get(vclass) or vehicle_classes.class_of(vclass)
        if cls == "sumo" and not explicit:
            return SUMO, None
        if not spec.physical:
            if vclass in vehicle_classes.SUMO_ONLY_VCLASSES and not explicit \
                    and vclass not in extra:
                return SUMO, None
            return PAPER, spec.model()
        if cls in (None, "sumo"):
            if explicit:
                raise SimulationError(
                    f"{s.source}: vehicle.types.{vtype}: vType {vtype!r} has vClass {vclass!r}, "
                    f"which has no physical-mode parameters; name its class with preset = "
                    f"'physical_car' (or physical_light_truck, physical_bus, "
                    f"physical_heavy_truck), or map the vClass in [vehicle.classes]")
            return SUMO, None
        params = spec.model(cls)
        own = self._vtype_params(vtype, params)
        return PHYSICAL, params.with_values(**own) if own else params

    def _vtype_params(self, vtype: str, params) -> dict:
        """Physical-mode coefficients a vType carries as ``<param key=… value=…/>``."""
        out = {}
        get = self.lib.vehicletype.getParameter
        for key in params.flat():
            if key in ("reading", "vehicle_class"):
                continue
            raw = get(vtype, key)
            if raw:
                try:
                    out[key] = float(raw)
                except ValueError:
                    raise SimulationError(f"{self.s.source}: vType {vtype!r} (in its route or "
                                          f"additional files): param {key}={raw!r} is not a "
                                          f"number") from None
        try:
            params.with_values(**out)
        except ValueError as exc:
            raise SimulationError(f"{self.s.source}: vType {vtype!r} (in its route or "
                                  f"additional files): {exc}") from None
        return out

    def _type(self, vtype: str) -> tuple:
        info = self.type_info.get(vtype)
        if info is None:
            lib, s = self.lib, self.s
            mode, model = self._who_drives(vtype)
            pedal = dict(s.pedal_types).get(vtype)
            if pedal is None:
                raw = lib.vehicletype.getParameter(vtype, "pedal_force_N")
                try:
                    pedal = float(raw) if raw else s.pedal_force_N
                except ValueError:
                    raise SimulationError(f"{s.source}: vType {vtype!r} (in its route or "
                                          f"additional files): param pedal_force_N={raw!r} "
                                          f"is not a number") from None
                if not 0 <= pedal <= s.pedal_max_N:
                    raise SimulationError(f"{s.source}: vType {vtype!r}: param "
                                          f"pedal_force_N={raw!r} is outside "
                                          f"0..{s.pedal_max_N:g} N (pedal.max_N)")
            if mode == PAPER:
                index = self.models.index(model)
                if s.pedal_mode == "constant" and not np.isclose(self.bank.pedal_levels,
                                                                 pedal).any():
                    # a type's own pedal force (vType param) joins the exact discretisations
                    self.bank = DiscreteBank.build(self.models, self.net.iri,
                                                   np.append(self.bank.pedal_levels, pedal),
                                                   self.dt)
            elif mode == PHYSICAL:
                if model not in self.phys_models:
                    # a new physical vehicle joins the per-model arrays (once per vType)
                    self.phys_models.append(model)
                    self.road = rl.RoadArrays.of([p.road for p in self.phys_models])
                    self.phys_class = np.array([VEHICLE_CLASSES.index(p.road.vehicle_class)
                                                for p in self.phys_models])
                    self.phys_gain = np.array([p.chain_static_gain for p in self.phys_models])
                index = self.phys_models.index(model)
            else:
                index = -1
            info = (mode, index, pedal, lib.vehicletype.getMaxSpeed(vtype),
                    lib.vehicletype.getVehicleClass(vtype))
            self.type_info[vtype] = info
        return info

    def depart(self, ids, t_state: float) -> None:
        net, V = self.net, self.lib.vehicle
        n = len(ids)
        z = np.zeros((n, N_STATES))
        cols = {k: np.zeros(n) for k in ("mode", "model", "pedal", "pedal_const", "v_prev",
                                         "entry_odo", "end_odo", "v_max", "speed_factor",
                                         "route_index", "edge", "sampled")}
        for i, vid in enumerate(ids):
            vtype = V.getTypeID(vid)
            mode, model, pedal, vmax, vclass = self._type(vtype)
            route = V.getRoute(vid)
            try:
                ridx = np.array([net.index[e] for e in route])
            except KeyError as exc:
                raise SimulationError(f"vehicle {vid!r}: route edge {exc} not in the network") \
                    from None
            ri = V.getRouteIndex(vid)
            pos = V.getLanePosition(vid)
            speed = V.getSpeed(vid)
            self.routes[vid] = ridx
            self.types[vid] = vtype
            lane_len = net.lane_length.get(V.getLaneID(vid), net.length[ridx[ri]])
            cols["mode"][i], cols["model"][i] = mode, model
            self.driven_by[MODE_NAMES[mode]] += 1
            cols["pedal_const"][i], cols["v_max"][i] = pedal, vmax
            cols["pedal"][i] = pedal if mode == PAPER else np.nan
            cols["v_prev"][i] = speed
            cols["route_index"][i], cols["edge"][i] = ri, ridx[ri]
            cols["entry_odo"][i], cols["end_odo"][i] = -pos, lane_len - pos
            cols["speed_factor"][i] = V.getSpeedFactor(vid)
            z[i, SPEED] = speed
            if mode == PAPER and speed > 0:  # entering moving, the engine is already loaded
                z[i, :3] = chain_steady_state(self.models[model], pedal)
            mine = []
            for ci, c in enumerate(self.corridors):
                k0 = corr.find_in_route(route, c.edges)
                if k0 is not None:
                    mine.append((ci, k0, k0 + len(c.edges) - 1))
                    self.trav.route_runs(ci)
                    if ri == k0:  # departs on the corridor's first edge: counts from here,
                        # flagged unless it starts at the very start of the edge
                        inside = pos > 1e-6
                        self.trav.enter(vid, ci, t_state, 0.0 if inside else -pos, vtype,
                                        pedal if mode == PAPER and self.s.pedal_mode
                                        == "constant" else np.nan, vclass=vclass,
                                        departed_inside=inside)
            self.route_corridors[vid] = mine
            if self.logger is not None:
                cols["sampled"][i] = self.logger.wants_series(vid)
            if mode == PAPER:
                V.setSpeedMode(vid, SPEED_MODE)
        self.fleet.append(list(ids), z=z, v_sent=np.full(n, np.nan), odo=np.zeros(n),
                          polling=np.zeros(n, bool), ft=np.zeros(n), sf_sent=np.full(n, np.nan),
                          sf_edge=np.full(n, -1), **cols)
    def arrive(self, ids, t0: float) -> None:
        gone = set(ids)
        f = self.fleet
        rows = f.rows_of(gone)
        mask = np.ones(len(f), bool)
        mask[rows] = False
        for i in rows:
            vid = f.ids[i]
            last = len(self.routes[vid]) - 1
            for ci, _k0, k1 in self.route_corridors.get(vid, ()):
                if k1 == last and f.route_index[i] == k1:
                    # it left the network during the step: at the end of the corridor's last
                    # edge if that was within a step's reach (an arrivalPos short of the end
                    # is an arrival off the corridor); its last command dates the exit
                    commanded = np.isfinite(f.v_sent[i])
                    v = f.v_sent[i] if commanded else f.v_prev[i]
                    left = f.end_odo[i] - f.odo[i]
                    reach = v * self.dt + (0.0 if commanded else
                                           ARRIVAL_ACCEL_M_S2 * self.dt * self.dt)
                    if left > reach + 1e-6:
                        continue
                    frac = left / (v * self.dt) if v > 0 else 1.0
                    self.trav.exit(vid, ci, t0 + min(max(frac, 0.0), 1.0) * self.dt,
                                   f.end_odo[i])
        if self.logger is not None:
            for i in rows[f.sampled[rows]]:
                self.logger.flush_series(f.ids[i])
        for vid in gone:
            self.routes.pop(vid, None)
            self.route_corridors.pop(vid, None)
            self.types.pop(vid, None)
            self.trav.abandon(vid)
        self.fleet.keep(mask)

    # -- edges and corridors -----------------------------------------------------------
    def _route_advanced(self, i: int, vid: str, r0: int, r1: int, t0: float, odo0: float) -> None:
        """The front moved from route edge r0 onto r1 during the step ending now."""
        f, net, V = self.fleet, self.net, self.lib.vehicle
        pos = V.getLanePosition(vid)
        lane_len = net.lane_length.get(V.getLaneID(vid))
        route = self.routes[vid]
        odo = f.odo[i]
        entry = odo - pos
        f.route_index[i], f.edge[i] = r1, route[r1]
        f.entry_odo[i] = entry
        f.end_odo[i] = entry + (lane_len if lane_len is not None else net.length[route[r1]])
        f.polling[i] = False
        for ci, k0, k1 in self.route_corridors.get(vid, ()):
            if r0 < k0 <= r1:  # entered the corridor's first edge (maybe skipped past it)
                back = net.length[route[k0:r1]].sum()
                self.trav.enter(vid, ci, self._time_at(entry - back, t0, odo0, odo), entry - back,
                                self.types[vid], f.pedal[i],
                                vclass=self.type_info[self.types[vid]][4])
            if r0 < k1 < r1:  # and its last edge too was passed within the step
                end = entry - net.length[route[k1 + 1:r1]].sum()
                self.trav.exit(vid, ci, self._time_at(end, t0, odo0, odo), end)

    def _time_at(self, target: float, t0: float, odo0: float, odo1: float) -> float:
        """When the odometer passed ``target`` in the step from t0 (SUMO moves linearly)."""
        if odo1 - odo0 <= 1e-12:
            return t0 + self.dt
        frac = min(max((target - odo0) / (odo1 - odo0), 0.0), 1.0)
        return t0 + frac * self.dt

    def track_edges(self, t0: float, odo0: np.ndarray) -> None:
        f = self.fleet
        crossed = np.flatnonzero(~f.polling & (f.odo >= f.end_odo))
        for i in crossed:
            vid = self.fleet.ids[i]
            for ci, _k0, k1 in self.route_corridors.get(vid, ()):
                if f.route_index[i] == k1:
                    self.trav.exit(vid, ci, self._time_at(f.end_odo[i], t0, odo0[i], f.odo[i]),
                                   f.end_odo[i])
        f.polling[crossed] = True
        poll = np.flatnonzero(f.polling)
        if poll.size:
            get = self.lib.vehicle.getRouteIndex
            for i in poll:
                vid = f.ids[i]
                r1 = get(vid)
                if r1 != f.route_index[i] and r1 >= 0:
                    self._route_advanced(i, vid, int(f.route_index[i]), r1, t0, odo0[i])

    # -- the model -----------------------------------------------------------------------
    def control(self, speeds: np.ndarray, moved: np.ndarray) -> int:
        """One controller step over the fleet; returns the number of commands sent.

        speeds : SUMO's speed of each vehicle after the step just done [m/s]
        moved : the distance each moved in it [m] (0 for vehicles that just departed)
        """
        mode = self.fleet.mode
        sent = 0
        paper = mode == PAPER
        if paper.any():
            sent += self._paper_stage(slice(None) if paper.all() else np.flatnonzero(paper),
                                      speeds)
        physical = np.flatnonzero(mode == PHYSICAL)
        if physical.size:
            sent += self._physical_stage(physical, speeds, moved)
        return sent

    def _paper_stage(self, rows, speeds: np.ndarray) -> int:
        """The paper's readings: pedal → exact model step → the speed that drives its distance."""
        f, s, dt, bank = self.fleet, self.s, self.dt, self.bank
        z, v, v_sent = f.z[rows], speeds[rows], f.v_sent[rows]
        held = np.abs(v - v_sent) > HELD_TOLERANCE_M_S  # NaN (no command yet) is False
        if held.any():
            # the model has no brake: SUMO's braking is the driver's, not a drivetrain state
            # that should persist once released, so only a non-negative acceleration is kept
            correct_speed(z, held, v[held], np.maximum((v[held] - f.v_prev[rows][held]) / dt,
                                                       0.0))
        odo = f.odo[rows]
        z[:, POS] = odo
        edge, model = f.edge[rows], f.model[rows]
        if s.pedal_mode == "driver":
            v_des = np.minimum(f.v_max[rows], f.speed_factor[rows] * self.net.speed[edge])
            pedal = driver_pedal(v_des, z[:, SPEED], self.net.iri[edge], self.ff[model],
                                 s.driver_gain_N_per_m_s, s.pedal_max_N)
            pidx = bank.pedal_index(pedal)
            pedal = bank.pedal_levels[pidx]
        else:
            pedal = f.pedal[rows]
            pidx = bank.pedal_index(pedal)
        z_new = step(bank, z, bank.index(model, self.net.iri_level[edge], pidx), pedal)
        dx = z_new[:, POS] - odo
        cmd = (2.0 * dx / dt - v) if self.ballistic else dx / dt
        cmd = np.maximum(cmd, 0.0)
        f.z[rows] = z_new
        f.pedal[rows] = pedal
        f.ft[rows] = self.ft_gain[model] * z_new[:, ENGINE]
        send = np.flatnonzero(~(np.abs(cmd - v_sent) <= COMMAND_TOLERANCE_M_S))
        which = np.arange(len(f))[rows][send]
        set_speed, ids = self.lib.vehicle.setSpeed, f.ids
        for i, c in zip(which, cmd[send]):
            set_speed(ids[i], c)
        f.v_sent[which] = cmd[send]
        if self.record:
            self.sent += [("speed", ids[i], float(c)) for i, c in zip(which, cmd[send])]
        return send.size

    def _physical_stage(self, rows: np.ndarray, speeds: np.ndarray, moved: np.ndarray) -> int:
        """The physical mode: account the step SUMO made, then bound the next one.

        The energy of the step just made comes from the road load; the pedal is the one
        whose steady tractive force that is.  Then the driver's chosen speed follows the
        roughness and grade of the edge (a speed factor, sent on entering an edge).
        SUMO keeps everything else: acceleration, sigma, car-following, lane changes.
        """
        f, ref = self.fleet, self.s.iri_reference_m_per_km
        model, edge = f.model[rows], f.edge[rows]
        road = self.road.take(model)
        v0, v1, dx = f.v_prev[rows], speeds[rows], moved[rows]
        iri, grade = self.net.iri[edge], self.net.grade[edge]
        force, work, rough = rl.tractive_energy_J(road, v0, v1, dx, iri, grade, ref)
        cls = self.phys_class[model]
        acc = self.energy
        np.add.at(acc["distance_m"], (edge, cls), dx)
        np.add.at(acc["time_s"], (edge, cls), self.s.step_length_s)  # queued ones too
        np.add.at(acc["wheel_J"], (edge, cls), work)
        np.add.at(acc["roughness_J"], (edge, cls), rough)
        np.add.at(acc["fuel_l"], (edge, cls), rl.fuel_l(road, work))
        f.ft[rows] = force
        f.pedal[rows] = np.clip(force / self.phys_gain[model], 0.0, self.s.pedal_max_N)
        return self._choose_speed(rows, road, edge, iri, grade)

    def _choose_speed(self, rows, road, edge, iri, grade) -> int:
        """Send each vehicle entering an edge the speed factor of that edge's roughness.

        The speed SUMO would choose there, min(vType maxSpeed, limit × speedFactor), is
        kept as the driver's share of it on this roughness, and no higher than the speed
        the vehicle's power can hold on this edge's roughness and grade.  Where neither
        binds (a good road, a grade the engine takes) the vehicle's own factor stays.
        """
        f = self.fleet
        new = f.sf_edge[rows] != edge
        if not new.any():
            return 0
        r, e = rows[new], edge[new]
        lane = self.net.speed[e]
        sf0 = f.speed_factor[r]
        v_base = np.minimum(f.v_max[r], lane * sf0)
        mine = road.take(new)
        ref = self.s.iri_reference_m_per_km
        v_des = v_base * rl.desired_speed_factor(mine, iri[new], v_base, ref)
        v_des = np.minimum(v_des, rl.top_speed_m_s(mine, iri[new], grade[new], ref))
        sf = np.where(v_des < v_base, v_des / lane, sf0)
        f.sf_edge[r] = e
        now = np.where(np.isnan(f.sf_sent[r]), sf0, f.sf_sent[r])
        send = np.flatnonzero(np.abs(sf - now) > SPEED_FACTOR_TOLERANCE)
        set_factor, ids = self.lib.vehicle.setSpeedFactor, f.ids
        for k in send:
            set_factor(ids[r[k]], sf[k])
        f.sf_sent[r[send]] = sf[send]
        if self.record:
            self.sent += [("speed_factor", ids[r[k]], float(sf[k])) for k in send]
        return send.size

    def energy_table(self) -> pd.DataFrame:
        """Per edge and physical class: vehicle-km, vehicle-hours (the steps a vehicle of
        the class spent on the edge, standing ones included), wheel energy, its roughness
        part, fuel."""
        acc = self.energy
        e, c = np.nonzero((acc["distance_m"] > 0) | (acc["time_s"] > 0))
        return pd.DataFrame({
            "edge_id": self.net.edges["edge_id"].to_numpy()[e],
            "vehicle_class": np.array(VEHICLE_CLASSES, dtype=object)[c],
            "iri_m_per_km": self.net.iri[e], "grade": self.net.grade[e],
            "vehicle_km": acc["distance_m"][e, c] / 1000.0,
            "vehicle_h": acc["time_s"][e, c] / 3600.0,
            "wheel_energy_MJ": acc["wheel_J"][e, c] / 1e6,
            "roughness_energy_MJ": acc["roughness_J"][e, c] / 1e6,
            "fuel_l": acc["fuel_l"][e, c]})


def _python_signal_handlers() -> dict:
    if threading.current_thread() is not threading.main_thread():
        return {}
    return {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}


def _restore_signal_handlers(handlers: dict) -> None:
    for sig, handler in handlers.items():
        if handler is not None:
            signal.signal(sig, handler)


def _sumo_says(cmd: list[str]) -> str:
    """SUMO's own error message for a command it refuses: the same options checked by the
    ``sumo`` program, which writes the configuration it would run and stops."""
    with tempfile.TemporaryDirectory() as d:
        check = [network.sumo_binary("sumo"), *cmd[1:], "--save-configuration",
                 str(Path(d) / "check.sumocfg")]
        try:
            run = subprocess.run(check, capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired):
            return ""
    lines = [ln.strip() for ln in (run.stderr + run.stdout).splitlines()
             if ln.startswith("Error:")]
    return " ".join(lines)


def _count_warnings(log: Path | None) -> int | None:
    """Lines of SUMO's log that are warnings (None where there is no log to read)."""
    if log is None or not log.is_file():
        return None
    with open(log, errors="replace") as f:
        return sum(1 for line in f if line.startswith("Warning:"))


def _translate(exc: Exception, what: str) -> SimulationError:
    return SimulationError(f"SUMO {what}: {exc}")


@dataclass(frozen=True)
class StepCommands:
    """What the controller sent SUMO in one step.

    speed : vehicle id → speed commanded with ``setSpeed`` [m/s] (the paper's readings)
    speed_factor : vehicle id → speed factor sent with ``setSpeedFactor`` [-] (physical mode)
    """

    speed: dict
    speed_factor: dict


#: An observer: called after every step with the time of the state SUMO shows [s], the
#: fleet (one row per running vehicle: :class:`~sumo_mobility.simulation.fleet.Fleet`) and the
#: step's :class:`StepCommands`.  It may read SUMO (``session.lib``) but must not step it.
Observer = Callable[[float, Fleet, StepCommands], None]


class Session:
    """One live simulation: ``start()``, then ``step()`` until ``done()``, then ``close()``
    and ``result()``.  :func:`run` is that loop.

    Between steps your own code may drive SUMO through ``session.lib`` (the libsumo module,
    TraCI's API): signals, rerouting, an RL agent; the controller takes the vehicles' state
    as SUMO shows it each step.  ``observers`` are called after every step (see
    :data:`Observer`).
    """

    def __init__(self, s: Scenario, out_dir=None, *, write: bool = True,
                 observers: Sequence[Observer] = (), gui: GuiOptions | None = None):
        self.s = s
        self.observers: list[Observer] = list(observers)
        self.gui = gui
        # sumo-gui runs in a process of its own, driven through TraCI (the same API)
        self.lib = _libsumo() if gui is None else _traci()
        self.out_dir = Path(out_dir).resolve() if out_dir is not None else None
        if self.out_dir is not None:
            self.out_dir.mkdir(parents=True, exist_ok=True)
        net_path = s.net
        if s.iri_csv is not None and s.iri_uniform_m_per_km is None and self.out_dir is not None \
                and write:
            # the run's own network carries the IRI it ran with (through `iri apply`)
            net_path = network.apply_iri(s.net, network.read_iri_csv(s.iri_csv),
                                         self.out_dir / "network_with_iri.net.xml",
                                         source=str(s.iri_csv))
        self.net, iri = _prepare_net(s, net_path)
        self.iri, self.trip_tables, self._trip_error = iri, {}, None
        self.corridors = _corridors(s, self.net, net_path, iri)
        self.trav = corr.TraversalLog(self.corridors)
        self.ctl = _Controller(s, self.lib, self.net, self.corridors, self.trav)
        # a scratch folder for redirected additional files, and for SUMO's own outputs when
        # there is no run folder; removed at close
        self._scratch = tempfile.mkdtemp(prefix="sumo_")
        # additional files redirected to the run folder are kept there, so that the command
        # recorded in run_stats.json can be run again
        inputs = (self.out_dir / SUMO_INPUTS) if self.out_dir is not None and write \
            else Path(self._scratch) / SUMO_INPUTS
        self.cmd = _sumo_command(s, self.out_dir or Path(self._scratch), inputs)
        if gui is not None:
            self.cmd = self._gui_command(iri)
        self.logger = None
        # with no output folder nothing is written: a .rrd only where there is a run folder
        if write and (s.rerun.mode in ("spawn", "connect")
                      or (s.rerun.mode == "save" and self.out_dir is not None)):
            from .rerun_log import RerunLogger
            try:
                self.logger = RerunLogger(s.rerun, s, self.out_dir)
            except BaseException:  # no viewer: nothing of this run may stay behind
                shutil.rmtree(self._scratch, ignore_errors=True)
                raise
            self.logger.log_settings(s, self.ctl.declared_models())
            self.logger.log_network(self.net.sumonet, self.net.edges, iri)
            self.ctl.logger = self.logger
            self.trav.on_exit = self.logger.log_traversal
        self.stats = {"scenario": s.name, "seed": s.seed, "step_length_s": s.step_length_s,
                      "controller": s.controller, "departed": 0, "arrived": 0,
                      "collisions": 0, "teleports": 0, "max_running": 0, "steps": 0,
                      "commands_sent": 0}
        self.started = False

    def _gui_command(self, iri: pd.Series) -> list[str]:
        """sumo-gui on a copy of the network that carries every edge's IRI, with view
        settings that colour edges by it and vehicles by speed."""
        from . import gui as gui_settings
        where = self.out_dir or Path(self._scratch)
        net = network.apply_iri(self.s.net, pd.DataFrame({"edge_id": iri.index,
                                                          "iri_m_per_km": iri.to_numpy()}),
                                where / "network_with_iri.net.xml")
        config = dict(self.s.config_options).get("gui-settings-file")
        settings = gui_settings.write_settings(where / gui_settings.SETTINGS_FILE,
                                               Path(config) if config else None,
                                               delay_ms=self.gui.delay_ms)
        opts = sumocfg.parse_args(self.cmd[3:] if self.cmd[1:2] == ["-c"] else self.cmd[1:])
        opts.update({"net-file": str(net), "gui-settings-file": str(settings),
                     "start": "true", "quit-on-end": "true"})
        opts.setdefault("window-size", ",".join(map(str, gui_settings.WINDOW_SIZE)))
        if self.gui.delay_ms is not None:
            opts["delay"] = repr(float(self.gui.delay_ms))
        head = [network.sumo_binary("sumo-gui")] + (self.cmd[1:3] if self.cmd[1:2] == ["-c"]
                                                    else [])
        return head + sumocfg.command(opts)

    def start(self) -> None:
        lib = self.lib
        if self.gui is None and getattr(lib, "isLoaded", lambda: False)():
            lib.close()  # libsumo runs one simulation per process
        handlers = _python_signal_handlers()
        try:
            if self.gui is None:
                lib.start(self.cmd)
            else:
                lib.start(self.cmd, label=f"sumo_mobility_{os.getpid()}_{id(self)}")
            _restore_signal_handlers(handlers)  # SUMO installs its own: Ctrl-C must stop us
        except Exception as exc:
            said = _sumo_says(self.cmd)
            where = f" (config {self.s.sumocfg})" if self.s.sumocfg is not None else ""
            raise SimulationError(f"SUMO could not start {self.s.name!r}{where}: "
                                  f"{said or exc}; command: {' '.join(self.cmd)}") from exc
        self.started = True
        self.ctl.ballistic = lib.simulation.getOption("step-method.ballistic") == "true"
        self._record_options()
        known = set(lib.vehicletype.getIDList())
        for vtype, _ in self.s.vehicle_types:  # a vType named in the scenario must fit its mode
            if vtype in known:
                self.ctl._type(vtype)

    def _record_options(self) -> None:
        """The command line and the options SUMO runs with, into the run's statistics."""
        get, effective = self.lib.simulation.getOption, {}
        named = set(dict(self.s.config_options)) | {t[2:] for t in self.cmd if t.startswith("--")}
        for name in sorted(named | set(RECORDED_OPTIONS)):
            try:
                effective[name] = get(name)
            except Exception:  # an option this SUMO can't report (gui-only ones)
                continue
        where = self.out_dir or Path(self._scratch)
        self.stats["sumo_command"] = _relative(self.cmd, where)
        self.stats["sumo_options"] = {k: _relative([v], where)[0] for k, v in effective.items()}
        self.stats["seed"] = int(effective["seed"]) if "seed" in effective else self.s.seed
        self.stats["versions"] = {**provenance.versions(),
                                  "sumo_reported": self.lib.getVersion()[1]}
        end = float(effective.get("end", -1))
        self._end_s = end if end >= 0 else None

    def done(self) -> bool:
        sim = self.lib.simulation
        end = getattr(self, "_end_s", self.s.end_s)
        return (end is not None and sim.getTime() >= end - 1e-9) or (
            self.stats["steps"] > 0 and sim.getMinExpectedNumber() == 0)

    def adopt_running(self) -> int:
        """Take control of vehicles already running (a controller attached mid-run)."""
        ids = [v for v in self.lib.vehicle.getIDList() if v not in set(self.ctl.fleet.ids)]
        if ids:
            self.ctl.depart(ids, self.lib.simulation.getTime() - self.s.step_length_s)
        return len(ids)

    def add_observer(self, observer: Observer) -> None:
        self.observers.append(observer)

    def run_to_end(self, progress: bool = False) -> None:
        """Start (if not yet), step until done, and always close; :meth:`result` follows."""
        bar = _progress(self.s, progress)
        wall0 = time.perf_counter()
        if not self.started:
            self.start()
        self.stats["start_s"] = time.perf_counter() - wall0
        try:
            while not self.done():
                self.step()
                if bar is not None:
                    bar.update(self.s.step_length_s)
        finally:
            if bar is not None:
                bar.close()
            self.close()
        self.stats["wall_s"] = time.perf_counter() - wall0

    def step(self) -> float:
        """Advance SUMO one step and control it; returns the time of the state now shown [s]."""
        t = self._step()
        if self.observers:
            sent = self.ctl.sent
            cmds = StepCommands({v: x for k, v, x in sent if k == "speed"},
                                {v: x for k, v, x in sent if k == "speed_factor"})
            for observe in self.observers:
                observe(t, self.ctl.fleet, cmds)
        return t

    def _step(self) -> float:
        lib, s, ctl, stats = self.lib, self.s, self.ctl, self.stats
        ctl.record, ctl.sent = bool(self.observers), []
        sim, V, dt = lib.simulation, lib.vehicle, s.step_length_s
        try:
            lib.simulationStep()
            stats["steps"] += 1
            t_state = sim.getTime() - dt  # the state SUMO shows is that of the step just done
            arrived = sim.getArrivedIDList()
            if arrived:
                ctl.arrive(arrived, t_state - dt)
                stats["arrived"] += len(arrived)
            stats["collisions"] += sim.getCollidingVehiclesNumber()
            tele = sim.getStartingTeleportIDList()
            if tele:
                stats["teleports"] += len(tele)
                for vid in tele:
                    self.trav.abandon(vid, "teleport")
            f = ctl.fleet
            n_old = len(f)
            speeds = moved = np.empty(0)
            if n_old:
                get = V.getSpeed
                speeds = np.array([get(v) for v in f.ids], float)
                odo0 = f.odo.copy()
                moved = (0.5 * (speeds + f.v_prev) if ctl.ballistic else speeds) * dt
                f.odo += moved
                ctl.track_edges(t_state - dt, odo0)
            departed = sim.getDepartedIDList()
            if departed:
                ctl.depart(departed, t_state)
                stats["departed"] += len(departed)
            f = ctl.fleet
            if s.controller and len(f):
                # new vehicles are commanded in the step they appear, from their depart speed
                n_new = len(f) - n_old
                stats["commands_sent"] += ctl.control(
                    np.concatenate([speeds, f.v_prev[n_old:]]),
                    np.concatenate([moved, np.zeros(n_new)]))
            f.v_prev[:n_old] = speeds
            stats["max_running"] = max(stats["max_running"], len(f))
            if self.logger is not None and len(f):
                self._log(t_state)
            return t_state
        except SimulationError:
            raise
        except Exception as exc:
            raise _translate(exc, f"failed in {s.name!r} at t={sim.getTime():g} s") from exc

    def _log(self, t_state: float) -> None:
        """Vehicles (every N steps) and the sampled vehicles' series (every step)."""
        f, lg, V = self.ctl.fleet, self.logger, self.lib.vehicle
        speed = np.where(f.mode == PAPER, f.v_sent, f.v_prev)
        if lg.want_step():
            xy = np.fromiter(chain.from_iterable(map(V.getPosition, f.ids)), float,
                             2 * len(f)).reshape(len(f), 2)
            lg.log_vehicles(t_state, f.ids, xy, np.nan_to_num(speed))
        rows = np.flatnonzero(f.sampled)
        if rows.size:
            lg.record_series(t_state, [f.ids[i] for i in rows], speed[rows], f.ft[rows],
                             f.pedal[rows], self.net.iri[f.edge[rows]])

    def _still_waiting(self) -> list[tuple[str, float]]:
        """(type, hours waited so far) of each vehicle due but not yet inserted."""
        V = self.lib.vehicle
        try:
            return [(V.getTypeID(v), V.getDepartDelay(v) / 3600.0)
                    for v in self.lib.simulation.getPendingVehicles()]
        except Exception:  # the simulation died: the run fails anyway
            return []

    def close(self) -> None:
        if self.started:
            waiting = self._still_waiting() if self.s.trips else []
            try:
                self.lib.close()
            except Exception:  # already closed by the failure
                pass
            self.started = False
            if self.s.trips:  # SUMO has written them at close; read before the scratch goes
                where = self.out_dir or Path(self._scratch)
                try:
                    self.trip_tables = {"trips_by_type": trips.trips_by_type(where, waiting),
                                        "fuel_by_edge": trips.fuel_by_edge(where, self.iri)}
                except Exception as exc:  # raised by result(), not over a run's own error
                    self._trip_error = exc
        self.stats["sumo_warnings"] = _count_warnings(self._log_path())
        if self._scratch is not None:
            shutil.rmtree(self._scratch, ignore_errors=True)
            self._scratch = None

    def _log_path(self) -> Path | None:
        if "--log" in self.cmd:
            return Path(self.cmd[self.cmd.index("--log") + 1])
        return None

    def result(self, write: bool = True) -> "RunResult":
        if self._trip_error is not None:
            raise SimulationError(f"{self.s.name!r}: SUMO's trip outputs could not be read: "
                                  f"{self._trip_error}") from self._trip_error
        self.stats["running_at_end"] = len(self.ctl.fleet)
        self.stats["driven_by"] = dict(self.ctl.driven_by)
        self.stats["iri_reference_m_per_km"] = self.s.iri_reference_m_per_km
        self.trav.close()
        tt = self.trav.travel_times()
        tables = {"corridor_summary_by_type": corr.summary_by_type(tt), **self.trip_tables}
        if self.ctl.phys_models:
            tables["energy_by_edge"] = self.ctl.energy_table()
        r = RunResult(self.s, tt, corr.summary(tt, self.corridors, self.trav), self.stats,
                      self.out_dir,
                      tables=tables)
        if write and self.out_dir is not None:
            r.files = _write(r, self.out_dir)
        if self.logger is not None:
            self.logger.finish(r.corridor_summary, self.stats)
            if self.logger.path is not None:
                r.files["rerun"] = self.logger.path
            self.logger = None
        return r


def run(s: Scenario, out_dir=None, *, progress: bool = False, write: bool = True,
        observers: Sequence[Observer] = (), gui: GuiOptions | None = None,
        force: bool = False) -> RunResult:
    """Run one scenario and return its travel times, summary and statistics.

    With ``out_dir`` the run is as safe as a batch run: it works in a folder of its own
    beside ``out_dir`` and moves its files in only when it is complete, so a run that fails
    or is interrupted leaves the earlier results intact (and ``run_failed.json`` saying
    what happened).  It replaces only files an earlier run of ours wrote there: a folder
    holding other files is refused unless ``force``.  Two runs into one folder at once:
    the second is refused.  Space and writability are checked before SUMO starts.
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
                                          "files": sorted((ours - {FAILED_FILE}) | written)})
            _swap_in(work, final)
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


def _swap_in(work: Path, final: Path) -> None:
    """Make ``work`` the run folder in two renames: files of the earlier folder that this
    run did not write (the user's, with --force, or an earlier run's) are linked in first,
    so nothing but what this run wrote is replaced."""
    if final.is_dir():
        for item in final.iterdir():
            target = work / item.name
            if target.exists() or item.name == FAILED_FILE:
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


def _progress(s: Scenario, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm
    total = None if s.end_s is None else s.end_s - s.begin_s
    return tqdm(total=total, unit="sim s", desc=s.name, leave=False, disable=None,
                bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} sim s "
                           "[{elapsed}<{remaining}]")


def _write(r: RunResult, out_dir: Path) -> dict:
    files = {"travel_times": out_dir / "travel_times.csv",
             "corridor_summary": out_dir / "corridor_summary.csv",
             "stats": out_dir / "run_stats.json"}
    r.travel_times.to_csv(files["travel_times"], index=False)
    r.corridor_summary.to_csv(files["corridor_summary"], index=False)
    files["stats"].write_text(json.dumps(r.stats, indent=2, default=float) + "\n")
    for name, df in r.tables.items():
        files[name] = out_dir / f"{name}.csv"
        df.to_csv(files[name], index=False)
    return files

