"""The controller's step, stage by stage, as the paper's block diagram draws it.

After SUMO has moved the vehicles, :meth:`Controller.step` runs:

1. **arrivals and departures**: arrivals leave the fleet arrays (their corridor exits dated
   within the step), departures join them (type, route, lane position);
2. **SUMO's speeds**: one ``vehicle.getSpeed`` per running vehicle; the odometers advance
   by SUMO's own position update;
3. **the IRI under each vehicle**: the edge each vehicle is on (known from its route and
   odometer; ``getRouteIndex`` is read only for vehicles past the end of their edge), and
   the edge's IRI by array lookup;
4. **the pedal**: where SUMO drove slower than commanded (a leader, a light, a junction),
   the model's speed and acceleration first take SUMO's values (``stepper.correct_speed``,
   so nothing winds up); then the driver presses toward the speed SUMO would choose, or the
   type's constant pedal holds;
5. **the batched model step**: one exact step of every vehicle at once
   (``stepper.step``; the physical mode's road load for its vehicles);
6. **the commands**: the speed that makes SUMO's position update reproduce the model's
   distance over the step (the paper's readings), or the speed factor of the edge's
   roughness (the physical mode), sent only where it changed (both persist in SUMO).

Each vehicle is driven by one of three: SUMO alone (vClasses without parameters), the
paper's readings or the physical mode (SUMO's own choice, capped where roughness and
physics say so).

Stages 4–6 run as compiled loops over the vehicles (:mod:`.step_kernels`, one per mode, each
stage a function of its own there), with the arithmetic of the model layer's functions in
the same order, and so does the arithmetic of stages 1–3.  The calls made for every vehicle,
or for many (stages 2, 3 and 6), go through :mod:`.sumo_calls`: one C++ loop a step where it
is built, the same calls from Python where not; the rest stay here.
"""

from __future__ import annotations

from dataclasses import fields
from itertools import repeat

import numpy as np
import pandas as pd

from ..model import roadload as rl
from ..model import vehicle_classes
from ..model.driver import chain_steady_state, feedforward_gain
from ..model.mobility import N_STATES, SPEED
from ..model.params import VEHICLE_CLASSES
from ..model.stepper import DiscreteBank
from ..scenario import Scenario
from . import corridors as corr
from .errors import SimulationError
from .fleet import PAPER, PHYSICAL, SUMO, Fleet
from .net_arrays import NetArrays
from .sumo_calls import Sensed, Tracks, edge_at, enter_edges, sumo_call, vehicle_calls

#: speedMode bits: 0 safe speed, 2 maximum deceleration, 3 right of way, 4 brake for red
#: lights; speed limits are kept (bit 6 off).  SUMO's safe speed also bounds each step's
#: gain by the vType's ``accel``: the model drives within the vehicle type's capability,
#: which keeps SUMO's gap acceptance at junctions true to what the vehicle can do.
SPEED_MODE = 0b0011101
MODE_NAMES = ("sumo", "paper", "physical")  # by the fleet's mode codes
#: the most a vehicle SUMO drives can gain in its last step, beyond its last speed (a
#: generous acceleration) [m/s²]: further from the end than that, it arrived before it
ARRIVAL_ACCEL_M_S2 = 5.0
#: A command closer than this to the last one sent is not sent again [m/s].
COMMAND_TOLERANCE_M_S = 1e-4
#: SUMO's speed further than this from the command means SUMO held the vehicle [m/s].
HELD_TOLERANCE_M_S = 1e-6
#: A speed factor closer than this to the vehicle's current one is not sent [-].
SPEED_FACTOR_TOLERANCE = 1e-9
#: A vehicle departing further than this into its lane did not start at the corridor's
#: very start: its traversal is flagged ``departed_inside`` [m].
INSIDE_TOLERANCE_M = 1e-6
#: the fleet's columns a departure fills, in the order ``Controller._depart_one`` gives them
DEPARTURE_COLUMNS = ("z", "mode", "model", "pedal", "pedal_const", "v_prev", "entry_odo",
                     "end_odo", "v_max", "speed_factor", "route_index", "edge", "sampled",
                     "corridors")
#: distinct routes whose edge indices are kept for the next vehicle on them
ROUTE_CACHE_SIZE = 20_000
#: the driver-pedal mode's pedal levels are every newton from 0 to pedal.max_N [N]
DRIVER_PEDAL_STEP_N = 1.0


class _OneRoad:
    """The road-load parameters of one model for every vehicle: each field a scalar, which
    broadcasts to the same values elementwise as the gather of :meth:`RoadArrays.take`
    would give (so the same results, bit for bit), without the gathers."""

    def __init__(self, arrays: rl.RoadArrays, index: int):
        for field in fields(arrays):
            setattr(self, field.name, getattr(arrays, field.name)[index])

    def take(self, index) -> "_OneRoad":
        return self


class Controller:
    """The per-step work of one run, holding the fleet and the precomputed tables."""

    def __init__(self, s: Scenario, lib, net: NetArrays, comp: list, log_: corr.TraversalLog):
        self.s, self.lib, self.net, self.corridors, self.trav = s, lib, net, comp, log_
        self.dt = s.step_length_s
        #: each vehicle's route as edge indices (Python ints: a step looks up a few, and
        #: a tuple's lookup costs less than numpy's; shared by a route's vehicles)
        self.routes: dict[str, tuple] = {}
        self.route_corridors: dict[str, list] = {}
        self.types: dict[str, str] = {}
        self.type_info: dict[str, tuple] = {}
        specs = [s.vehicle] + [spec for _, spec in s.vehicle_types]
        self.models = list(dict.fromkeys(sp.model() for sp in specs if not sp.physical))
        self.phys_models: list = []
        self.road: rl.RoadArrays | None = None
        if s.pedal_mode == "driver":
            levels = np.arange(0.0, s.pedal_max_N + DRIVER_PEDAL_STEP_N, DRIVER_PEDAL_STEP_N)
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
        self._energy_flat = {k: a.reshape(-1) for k, a in self.energy.items()}  # views
        self.driven_by = dict.fromkeys(MODE_NAMES, 0)  # departures by who drives them
        self.running_by_mode = [0, 0, 0]  # the fleet's vehicles by who drives them
        self.record = False  # keep this step's commands for the observers
        self.sent: list[tuple[str, str, float]] = []  # (kind, vehicle, value) this step
        self.ballistic = False
        self.logger = None
        self._steady: dict = {}  # (model, pedal) → the chain's steady state
        # the per-vehicle calls of every step: getSpeed of each vehicle, getRouteIndex of
        # those past their edge's end, getLaneID and getLanePosition of those that moved
        # on, the commands (one C++ loop each where it can be had)
        self.calls = vehicle_calls(lib)
        # the fleet finds and drops its arrivals' rows in C++ where the calls are made
        # from there (one choice, ENV_VAR, for all of the step's compiled parts but numba's)
        self.fleet = Fleet(native=None if self.calls.kind == "compiled" else False)
        self._get_route = sumo_call(lib, "vehicle", "getRoute")  # a route SUMO replaced
        self._set_speed_mode = sumo_call(lib, "vehicle", "setSpeedMode")
        self._route_rows: dict[tuple, tuple] = {}  # a route's edges → their indices
        self._every_row = np.arange(0)  # a range, sliced for "all rows" as an index
        self._edge_length = net.length.tolist()  # per edge [m], for Python's lookups
        self.tracks = Tracks(self.routes, net.lane_edge, net.lane_length, self._edge_length)
        # here, not at the top: numba's import takes most of a second, and only a run
        # needs the compiled stages (not `sumo-mobility iri show`, say)
        from . import step_kernels
        self._kernels = step_kernels

    def declared_models(self) -> list:
        """The models the scenario names (physical ones as their class defaults)."""
        specs = [self.s.vehicle] + [spec for _, spec in self.s.vehicle_types]
        return self.models + list(dict.fromkeys(sp.model(sp.vehicle_class) for sp in specs
                                                if sp.physical))

    # -- the step ------------------------------------------------------------------------
    def step(self, t_state: float, arrived, teleported, departed) -> int:
        """The controller's step after SUMO's; returns the number of commands sent.

        t_state : the time of the state SUMO shows, that of the step just done [s]
        arrived, teleported, departed : SUMO's vehicle ids of this step
        """
        dt = self.dt
        if arrived:
            self.arrivals(arrived, t_state - dt)
        for vid in teleported:
            self.trav.abandon(vid, "teleport")
        f = self.fleet
        n_old = len(f)
        speeds = moved = np.empty(0)
        if n_old:
            seen = self.sumo_speeds()
            speeds, moved = seen.speeds, seen.moved
            self.track_edges(t_state - dt, seen)
        if departed:
            self.departures(departed, t_state)
        f = self.fleet
        sent = 0
        if self.s.controller and len(f):
            # new vehicles are commanded in the step they appear, from their depart speed
            n_new = len(f) - n_old
            if n_new:
                speeds_all = np.concatenate([speeds, f.v_prev[n_old:]])
                moved_all = np.concatenate([moved, np.zeros(n_new)])
            else:  # most steps: no one departed, and no numpy call for it
                speeds_all, moved_all = speeds, moved
            sent = self.control(speeds_all, moved_all)
        f.v_prev[:n_old] = speeds
        return sent

    # -- 1. arrivals and departures ------------------------------------------------------
    def vehicle_type(self, vtype: str) -> tuple:
        """(mode, model index, pedal [N], maxSpeed [m/s], vClass) of a vType, worked out the
        first time a vehicle of it departs.  A type's own constant pedal joins the bank of
        exact discretisations here: the one place the bank is rebuilt."""
        info = self.type_info.get(vtype)
        if info is None:
            mode, model = self._who_drives(vtype)
            pedal = self._type_pedal(vtype)
            if mode == PAPER:
                index = self.models.index(model)
                if self.s.pedal_mode == "constant":
                    self._add_pedal_level(pedal)
            elif mode == PHYSICAL:
                index = self._add_physical_model(model)
            else:
                index = -1
            VT = self.lib.vehicletype
            info = (mode, index, pedal, VT.getMaxSpeed(vtype), VT.getVehicleClass(vtype))
            self.type_info[vtype] = info
        return info

    def _type_pedal(self, vtype: str) -> float:
        """The constant pedal of a vType: the scenario's, its vType param, else pedal.force_N."""
        s = self.s
        pedal = dict(s.pedal_types).get(vtype)
        if pedal is not None:
            return pedal
        raw = self.lib.vehicletype.getParameter(vtype, "pedal_force_N")
        try:
            pedal = float(raw) if raw else s.pedal_force_N
        except ValueError:
            raise SimulationError(f"{s.source}: vType {vtype!r} (in its route or additional "
                                  f"files): param pedal_force_N={raw!r} is not a number") \
                from None
        if not 0 <= pedal <= s.pedal_max_N:
            raise SimulationError(f"{s.source}: vType {vtype!r}: param pedal_force_N={raw!r} "
                                  f"is outside 0..{s.pedal_max_N:g} N (pedal.max_N)")
        return pedal

    def _add_pedal_level(self, pedal: float) -> None:
        """A constant pedal the bank lacks joins its exact discretisations (bank rebuilt)."""
        if not np.isclose(self.bank.pedal_levels, pedal).any():
            self.bank = DiscreteBank.build(self.models, self.net.iri,
                                           np.append(self.bank.pedal_levels, pedal), self.dt)

    def _add_physical_model(self, model) -> int:
        """The index of a physical model; a new one joins the per-model arrays (once)."""
        if model not in self.phys_models:
            self.phys_models.append(model)
            self.road = rl.RoadArrays.of([p.road for p in self.phys_models])
            road = self.road  # the wheel energy of a litre, as roadload.fuel_l divides by it
            self.phys_wheel_J_per_l = road.powertrain_efficiency * road.fuel_lhv_MJ_per_l * 1e6
            # the speed each model can hold on each edge depends on the edge alone: once
            net, ref = self.net, self.s.iri_reference_m_per_km
            self.phys_top = np.array([rl.top_speed_m_s(_OneRoad(self.road, m), net.iri,
                                                       net.grade, ref)
                                      for m in range(len(self.phys_models))])
            # and so do its road load, (A, B, K), and what its roughness does to the speed
            # the driver chooses, per model and edge
            one_each = [_OneRoad(self.road, m) for m in range(len(self.phys_models))]
            self.phys_terms = tuple(np.array(t) for t in zip(*(
                rl.load_terms(p, net.iri, net.grade, ref) for p in one_each)))
            self.phys_speed_terms = tuple(np.array(t) for t in zip(*(
                rl.speed_terms(p, net.iri, ref) for p in one_each)))
            self.phys_class = np.array([VEHICLE_CLASSES.index(p.road.vehicle_class)
                                        for p in self.phys_models])
            self.phys_gain = np.array([p.chain_static_gain for p in self.phys_models])
        return self.phys_models.index(model)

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

    def departures(self, ids, t_state: float) -> None:
        """Departed vehicles join the fleet, each with its type, route and lane position."""
        n = len(ids)
        if not n:
            return
        # each vehicle's values as a row, then each column a sequence (the fleet makes each
        # of its blocks' new rows in one conversion: a departure step makes few numpy calls)
        cols = dict(zip(DEPARTURE_COLUMNS, zip(*map(self._depart_one, ids,
                                                    self.calls.departing(ids),
                                                    repeat(t_state, n)))))
        none, zero = [np.nan] * n, [0.0] * n
        self.fleet.append(list(ids), v_sent=none, odo=zero, polling=[False] * n, ft=zero,
                          sf_sent=none, sf_edge=[-1] * n, **cols)

    def _depart_one(self, vid: str, got: tuple, t_state: float) -> tuple:
        """A departed vehicle's values of :data:`DEPARTURE_COLUMNS` (its model state: at
        rest, or the chain's steady state where it enters moving), from its getters'
        values ``got`` (``sumo_calls.DEPARTING``)."""
        vtype, route, ri, pos, speed, lane, factor = got
        mode, model, pedal, vmax, vclass = self.vehicle_type(vtype)
        ridx = self._route_edges(vid, route)
        self.types[vid] = vtype
        lane_len = self.net.lane_length.get(lane, self._edge_length[ridx[ri]])
        self.driven_by[MODE_NAMES[mode]] += 1
        self.running_by_mode[mode] += 1
        z = [0.0] * N_STATES  # the model's state (mobility.STATES): at rest, at SUMO's speed
        z[SPEED] = speed
        if mode == PAPER and speed > 0:  # entering moving, the engine is already loaded
            steady = self._steady.get((model, pedal))
            if steady is None:
                steady = self._steady[model, pedal] = list(map(
                    float, chain_steady_state(self.models[model], pedal)))
            z[:3] = steady
        mine = self._corridors_of(vid, route, ri, pos, t_state, vtype,
                                  pedal if mode == PAPER else None, vclass)
        self.route_corridors[vid] = mine
        if mode == PAPER:
            self._set_speed_mode(vid, SPEED_MODE)
        sampled = self.logger is not None and self.logger.wants_series(vid)
        return (z, mode, model, pedal if mode == PAPER else np.nan, pedal, speed, -pos,
                lane_len - pos, vmax, factor, ri, ridx[ri], sampled, bool(mine))

    def _route_edges(self, vid: str, route: tuple) -> tuple:
        """The edge indices of a route (SUMO's edge ids), shared by the vehicles that
        drive the same one (a flow's); vehicle ``vid`` drives it from now on."""
        ridx = self._route_rows.get(route)
        if ridx is None:
            try:
                ridx = tuple(map(self.net.index.__getitem__, route))
            except KeyError as exc:
                raise SimulationError(f"vehicle {vid!r}: route edge {exc} not in the "
                                      f"network") from None
            if len(self._route_rows) >= ROUTE_CACHE_SIZE:  # rerouted runs: stay bounded
                self._route_rows.clear()
            self._route_rows[route] = ridx
        self.routes[vid] = ridx
        return ridx

    def _corridors_of(self, vid, route, ri, pos, t_state, vtype, paper_pedal, vclass) -> list:
        """(corridor, first and last route index) of each corridor the route runs; one it
        departs on the first edge of counts from here, flagged unless it starts at the very
        start of the edge."""
        mine = []
        for ci, c in enumerate(self.corridors):
            k0 = corr.find_in_route(route, c.edges)
            if k0 is None:
                continue
            mine.append((ci, k0, k0 + len(c.edges) - 1))
            self.trav.route_runs(ci)
            if ri == k0:
                inside = pos > INSIDE_TOLERANCE_M
                pedal = paper_pedal if paper_pedal is not None and self.s.pedal_mode \
                    == "constant" else np.nan
                self.trav.enter(vid, ci, t_state, 0.0 if inside else -pos, vtype, pedal,
                                vclass=vclass, departed_inside=inside)
        return mine

    def arrivals(self, ids, t0: float) -> None:
        """Arrived vehicles leave the fleet; a corridor they left the network on is exited."""
        f = self.fleet
        rows = f.rows_of(ids)  # a list, sorted
        routes, route_corridors, types, trav = (self.routes, self.route_corridors, self.types,
                                                self.trav)
        # a step's handful, in row order: Python's lookups, not a compiled loop's call
        count, info = self.running_by_mode, self.type_info
        for i in rows:
            vid = f.ids[i]
            count[info[types[vid]][0]] -= 1
            if route_corridors.get(vid):  # only a corridor's vehicle has exits
                self._exit_on_arrival(i, t0)
        if self.logger is not None:
            for i in rows:
                if f.sampled[i]:
                    self.logger.flush_series(f.ids[i])
        for vid in ids:
            routes.pop(vid, None)
            types.pop(vid, None)
            if route_corridors.pop(vid, None):  # no corridor, no traversal to abandon
                trav.abandon(vid)
        f.drop(rows)

    def _exit_on_arrival(self, i: int, t0: float) -> None:
        """It left the network during the step: at the end of a corridor's last edge if that
        was within a step's reach (an arrivalPos short of the end is an arrival off the
        corridor); its last command dates the exit."""
        f = self.fleet
        vid = f.ids[i]
        last = len(self.routes[vid]) - 1
        for ci, _k0, k1 in self.route_corridors.get(vid, ()):
            if k1 == last and f.route_index[i] == k1:
                commanded = np.isfinite(f.v_sent[i])
                v = f.v_sent[i] if commanded else f.v_prev[i]
                left = f.end_odo[i] - f.odo[i]
                reach = v * self.dt + (0.0 if commanded else
                                       ARRIVAL_ACCEL_M_S2 * self.dt * self.dt)
                if left > reach + 1e-6:
                    continue
                frac = left / (v * self.dt) if v > 0 else 1.0
                self.trav.exit(vid, ci, t0 + min(max(frac, 0.0), 1.0) * self.dt, f.end_odo[i])

    # -- 2. SUMO's speeds ----------------------------------------------------------------
    def sumo_speeds(self) -> Sensed:
        """Each running vehicle's speed after SUMO's step [m/s], the distance it moved [m]
        (SUMO's own position update) and its odometer before [m], the odometers advanced;
        and stage 3 up to the corridors' events: who got past its edge's end, and who
        moved on to a next route edge, entered (its columns updated), or stale (SUMO
        replaced its route) (``sumo_calls``' ``sense``, one C++ loop where it is built)."""
        return self.calls.sense(self.fleet, self.dt, self.ballistic, self.tracks)

    # -- 3. the edge, and the IRI, under each vehicle -------------------------------------
    def track_edges(self, t0: float, seen: Sensed) -> None:
        """Date the corridor entries and exits of the step from what :meth:`sumo_speeds`
        found (``seen``), and move the vehicles whose routes SUMO replaced onto theirs."""
        f, odo0, trav = self.fleet, seen.odo0, self.trav
        # a vehicle starts polling getRouteIndex at its edge's end and stops only when its
        # next edge (and end) is known
        for i, r, end in seen.crossed:  # a corridor's last edge left
            vid = f.ids[i]
            for ci, _k0, k1 in self.route_corridors[vid]:
                if r == k1:
                    trav.exit(vid, ci, self._time_at(end, t0, odo0[i], f.odo[i]), end)
        entered = seen.entered
        if seen.stale:  # in row order with the others', as if all had entered together
            entered = sorted(entered + self._follow_replaced_routes(seen.stale))
        for i, r0, r1, entry in entered:
            self._corridor_events(i, f.ids[i], r0, r1, t0, odo0[i], entry, f.odo[i])

    def _follow_replaced_routes(self, stale: list) -> list:
        """Vehicles that moved on to a route index whose edge, on the route known, isn't
        their lane's (``stale``: row, route index, lane, position): SUMO replaced their
        routes (a rerouting device, TraCI's ``changeTarget`` or ``setRoute``; route ids
        can't tell, SUMO reuses them).  Each takes its new route, and those that moved onto
        a next edge of it enter it; returns their ``Sensed.entered`` tuples (a replaced
        route can renumber the current edge, so some may not have moved on)."""
        f = self.fleet
        rows, r1, lanes, pos = map(list, zip(*stale))
        ids = [f.ids[i] for i in rows]
        for i, vid, r in zip(rows, ids, r1):
            self._take_new_route(i, vid, r)
        edge = [edge_at(self.routes[v], r) for v, r in zip(ids, r1)]
        lane_length = self.net.lane_length
        return enter_edges(f, [(i, r, e, x, lane_length.get(lane, self._edge_length[e]))
                               for i, r, e, lane, x in zip(rows, r1, edge, lanes, pos)
                               if r != f.route_index[i] and e >= 0])

    def _take_new_route(self, i: int, vid: str, r1: int) -> None:
        """Vehicle row ``i`` drives a replaced route now, at route index ``r1``: its edge
        indices, its last edge's index in the new route, and its corridors on it.  A
        corridor under way stays under way if the new route goes on along it; else it is
        cut short (counted as cut by an arrival: the corridor was left before its end)."""
        f = self.fleet
        route = self._get_route(vid)
        ridx = self._route_edges(vid, route)
        r_old = int(f.route_index[i])
        # a replaced route keeps the edges driven (changeTarget) or starts at the current
        # one (setRoute): the last edge known is the last match at or before r1
        match = np.flatnonzero(np.array(ridx[:r1 + 1], np.int64) == f.edge[i])
        r0 = int(match[-1]) if match.size else max(r1 - 1, 0)
        f.route_index[i] = r0
        mine, trav = {}, self.trav
        for ci, c in enumerate(self.corridors):
            k0 = corr.find_in_route(route, c.edges)
            if k0 is not None and k0 > r0:  # still ahead on the new route
                mine[ci] = (ci, k0, k0 + len(c.edges) - 1)
        for ci, k0, _k1 in self.route_corridors.get(vid, ()):
            if not trav.is_open(vid, ci):
                continue
            j, c = r_old - k0, self.corridors[ci]  # how far into the corridor it is
            rest = c.edges[j:]
            if tuple(route[r0:r0 + len(rest)]) == rest:
                mine[ci] = (ci, r0 - j, r0 - j + len(c.edges) - 1)
            else:
                trav.cut_short(vid, ci, "arrival")
        old = {ci for ci, _k0, _k1 in self.route_corridors.get(vid, ())}
        for ci in mine.keys() - old:
            trav.route_runs(ci)
        self.route_corridors[vid] = sorted(mine.values())
        f.corridors[i] = bool(mine)

    def _corridor_events(self, i: int, vid: str, r0: int, r1: int, t0: float, odo0: float,
                         entry: float, odo: float) -> None:
        """Corridor entries and exits of vehicle row ``i``, whose front moved from route
        edge r0 onto r1 (entering it at odometer ``entry``) in the step ending now."""
        f, net = self.fleet, self.net
        route = self.routes[vid]
        for ci, k0, k1 in self.route_corridors[vid]:
            if r0 < k0 <= r1:  # entered the corridor's first edge (maybe skipped past it)
                back = net.length[list(route[k0:r1])].sum()
                self.trav.enter(vid, ci, self._time_at(entry - back, t0, odo0, odo), entry - back,
                                self.types[vid], f.pedal[i],
                                vclass=self.type_info[self.types[vid]][4])
            if r0 < k1 < r1:  # and its last edge too was passed within the step
                end = entry - net.length[list(route[k1 + 1:r1])].sum()
                self.trav.exit(vid, ci, self._time_at(end, t0, odo0, odo), end)

    def _time_at(self, target: float, t0: float, odo0: float, odo1: float) -> float:
        """When the odometer passed ``target`` in the step from t0 (SUMO moves linearly)."""
        if odo1 - odo0 <= 1e-12:
            return t0 + self.dt
        frac = min(max((target - odo0) / (odo1 - odo0), 0.0), 1.0)
        return t0 + frac * self.dt

    # -- 4.–6. pedal, model step, commands, by who drives ---------------------------------
    def control(self, speeds: np.ndarray, moved: np.ndarray) -> int:
        """Stages 4–6 over the fleet; returns the number of commands sent.

        speeds : SUMO's speed of each vehicle after the step just done [m/s]
        moved : the distance each moved in it [m] (0 for vehicles that just departed)
        """
        count = self.running_by_mode
        sent = 0
        if count[PAPER]:
            sent += self.paper_stage(self._rows_of_mode(PAPER), speeds)
        if count[PHYSICAL]:
            sent += self.physical_stage(self._rows_of_mode(PHYSICAL), speeds, moved)
        return sent

    def _rows_of_mode(self, mode: int):
        """The fleet's rows of vehicles ``mode`` drives: all of them (a slice, so that
        each column is read as a view, not gathered), or their indices."""
        count = self.running_by_mode
        return slice(None) if count[mode] == len(self.fleet) else \
            np.flatnonzero(self.fleet.mode == mode)

    def paper_stage(self, rows, speeds: np.ndarray) -> int:
        """The paper's readings: pedal → exact model step → the speed that drives its distance."""
        which, cmd = self.paper_model(self._row_index(rows), speeds)
        return self.send_speeds(which, cmd)

    def paper_model(self, rows: np.ndarray, speeds: np.ndarray) -> tuple:
        """Stages 4–6 for fleet rows ``rows`` (``speeds``: SUMO's, by row), in one compiled
        loop (``step_kernels.paper_stage``): where SUMO held a vehicle the model takes its
        speed, the driver's pedal (or the type's constant one) on the bank's levels, one
        exact step of the model, the speed command.  Returns (the rows whose command
        changed, their commands [m/s])."""
        f, s, bank, net = self.fleet, self.s, self.bank, self.net
        return self._kernels.paper_stage(
            rows, f.z, speeds, f.odo, f.v_sent, f.v_prev, f.v_max, f.speed_factor, f.edge,
            f.model, f.pedal, f.ft, net.speed, net.iri, net.iri_level, self.ff, self.ft_gain,
            bank.phi, bank.gamma, bank.pedal_levels, bank._unit_grid, bank.iri_levels.size,
            s.pedal_mode == "driver", s.driver_gain_N_per_m_s, s.pedal_max_N, self.dt,
            self.ballistic, HELD_TOLERANCE_M_S, COMMAND_TOLERANCE_M_S)

    def send_speeds(self, which: np.ndarray, cmd: np.ndarray) -> int:
        """``setSpeed`` to the vehicles of rows ``which`` (it persists in SUMO)."""
        return self._send(which, cmd, self.fleet.v_sent, "speed")

    def _row_index(self, rows) -> np.ndarray:
        """Rows as an index array (``slice(None)``: all of them, a view of a cached range)."""
        if not isinstance(rows, slice):
            return rows
        n = len(self.fleet)
        if self._every_row.size < n:
            self._every_row = np.arange(max(2 * n, 64))
        return self._every_row[:n]

    def _send(self, which: np.ndarray, value: np.ndarray, sent_col, kind: str) -> int:
        """Send ``value`` to the vehicles of rows ``which`` (``kind``: "speed", setSpeed, or
        "speed_factor", setSpeedFactor), noting it in the fleet's ``sent_col``."""
        ids = self.fleet.ids
        self.calls.send(kind, ids, which, value, sent_col)
        if self.record:
            self.sent += [(kind, ids[i], c) for i, c in zip(which.tolist(), value.tolist())]
        return which.size

    def physical_stage(self, rows: np.ndarray, speeds: np.ndarray, moved: np.ndarray) -> int:
        """The physical mode: account the step SUMO made, then bound the next one.

        The energy of the step just made comes from the road load; the pedal is the one
        whose steady tractive force that is.  Then the driver's chosen speed follows the
        roughness and grade of the edge (a speed factor, sent on entering an edge).
        SUMO keeps everything else: acceleration, sigma, car-following, lane changes.
        """
        which, value = self.physical_model(self._row_index(rows), speeds, moved)
        return self.send_speed_factors(which, value)

    def physical_model(self, rows: np.ndarray, speeds: np.ndarray, moved: np.ndarray) -> tuple:
        """For fleet rows ``rows``, in one compiled loop (``step_kernels.physical_stage``):

        - the road load of the step SUMO made (``roadload.step_energy_J``), booked per edge
          and class; each vehicle's mean tractive force over it [N] and the pedal whose
          steady force that is (``step_kernels.book_energy``);
        - the speed factor of each vehicle entering an edge (``step_kernels.
          entering_speed_factors``): the speed SUMO would choose there, min(vType maxSpeed,
          limit × speedFactor), kept as the driver's share of it on this roughness
          (``roadload.speed_factor_of``), and no higher than the speed the vehicle's power
          can hold on this edge's roughness and grade (``roadload.top_speed_m_s``).  Where
          neither binds (a good road, a grade the engine takes) the vehicle's own factor
          stays.

        Returns (the rows whose speed factor changed, their factors)."""
        f, t, acc, road = self.fleet, self.phys_terms, self._energy_flat, self.road
        return self._kernels.physical_stage(
            rows, speeds, moved, f.v_prev, f.edge, f.model, t[0], t[1], t[2], road.mass_kg,
            road.crr_per_iri, road.crr_v2_per_iri_s2_m2, self.phys_wheel_J_per_l,
            self.phys_gain, self.phys_class, len(VEHICLE_CLASSES), self.s.step_length_s,
            self.s.pedal_max_N, acc["distance_m"], acc["time_s"], acc["wheel_J"],
            acc["roughness_J"], acc["fuel_l"], f.ft, f.pedal, f.sf_edge, f.speed_factor,
            f.sf_sent, f.v_max, self.net.speed, *self.phys_speed_terms, self.phys_top,
            SPEED_FACTOR_TOLERANCE)

    def send_speed_factors(self, which: np.ndarray, value: np.ndarray) -> int:
        """``setSpeedFactor`` to the vehicles of rows ``which`` (it persists in SUMO)."""
        if not which.size:
            return 0
        return self._send(which, value, self.fleet.sf_sent, "speed_factor")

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
