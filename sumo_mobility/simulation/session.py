"""One live simulation: start SUMO, step it with the controller in control, close it.

libsumo runs one simulation per process.  A :class:`Session` owns its lifecycle: the
constructor only records what to run; :meth:`Session.start` prepares the run (the IRI
written into the run's network, the network parsed once, the SUMO command line, the Rerun
stream) and starts SUMO; :meth:`Session.step` advances SUMO one step and runs the
controller's stages (:mod:`.controller`); :meth:`Session.close` always closes SUMO, and
:meth:`Session.result` gives the tables.  SUMO's errors become :class:`SimulationError`.
"""

from __future__ import annotations

import os
import shutil
import signal
import tempfile
import threading
import time
from dataclasses import dataclass
from itertools import chain
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from .. import network, stops
from ..scenario import Scenario, provenance
from . import corridors as corr
from . import net_arrays, outputs, sumo_command, trips
from .controller import Controller
from .errors import SimulationError
from .fleet import PAPER, Fleet
from .paths import portable_command
from .result import RunResult, RunStats, StepCommands
from .sumo_calls import sumo_call

__all__ = ["GuiOptions", "Observer", "RunResult", "Session", "SimulationError", "StepCommands"]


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


#: An observer: called after every step with the time of the state SUMO shows [s], the
#: fleet (one row per running vehicle: :class:`~sumo_mobility.simulation.fleet.Fleet`) and
#: the step's :class:`StepCommands`.  It may read SUMO (``session.lib``) but must not step it.
Observer = Callable[[float, Fleet, StepCommands], None]


class Session:
    """One live simulation: ``start()``, then ``step()`` until ``done()``, then ``close()``
    and ``result()``.  :func:`~sumo_mobility.simulation.run` is that loop.

    Between steps your own code may drive SUMO through ``session.lib`` (the libsumo module,
    TraCI's API): signals, rerouting, an RL agent; the controller takes the vehicles' state
    as SUMO shows it each step.  ``observers`` are called after every step (see
    :data:`Observer`).  The constructor has no side effects: nothing is read, written or
    started before :meth:`start` (or :meth:`prepare`); ``session.lib`` is the API module.
    """

    def __init__(self, s: Scenario, out_dir=None, *, write: bool = True,
                 observers: Sequence[Observer] = (), gui: GuiOptions | None = None):
        self.s = s
        self.observers: list[Observer] = list(observers)
        self.gui = gui
        self.write = write
        self.out_dir = Path(out_dir).resolve() if out_dir is not None else None
        # sumo-gui runs in a process of its own, driven through TraCI (the same API)
        self.lib = _libsumo() if gui is None else _traci()
        self.prepared = self.started = False
        self.logger = None
        self._scratch: str | None = None
        self.trip_tables: dict = {}
        self._trip_error: Exception | None = None
        self.stats = RunStats(scenario=s.name, seed=s.seed, step_length_s=s.step_length_s,
                              controller=s.controller)

    # -- preparing and starting ----------------------------------------------------------
    def prepare(self) -> None:
        """Everything before SUMO starts: the run's network with its IRI, one parse of it,
        the corridors, the controller, the SUMO command line and the Rerun stream."""
        if self.prepared:
            return
        s = self.s
        if self.out_dir is not None:
            self.out_dir.mkdir(parents=True, exist_ok=True)
        net_path = self._network_with_iri()
        self.net, self.iri = net_arrays.prepare(s, net_path)
        edge_ids = network.corridor_edges(s.corridors, self.net.sumonet, net_path, s.source)
        self.corridors = [corr.compile_corridor(c.name, ids, self.net.edges, self.iri)
                          for c, ids in zip(s.corridors, edge_ids)]
        self.trav = corr.TraversalLog(self.corridors)
        self.ctl = Controller(s, self.lib, self.net, self.corridors, self.trav)
        # a scratch folder for redirected additional files, and for SUMO's own outputs when
        # there is no run folder; removed at close
        self._scratch = tempfile.mkdtemp(prefix="sumo_")
        self.cmd = self._command()
        self._open_logger()
        self.prepared = True

    def _network_with_iri(self) -> Path:
        """The network the run reads: the scenario's, or, with an IRI CSV and a run folder,
        a copy that carries the IRI it ran with (through ``iri apply``)."""
        s = self.s
        if s.iri_csv is not None and s.iri_uniform_m_per_km is None \
                and self.out_dir is not None and self.write:
            return network.apply_iri(s.net, network.read_iri_csv(s.iri_csv),
                                     self.out_dir / "network_with_iri.net.xml",
                                     source=str(s.iri_csv))
        return s.net

    def _command(self) -> list[str]:
        # additional files redirected to the run folder are kept there, so that the command
        # recorded in run_stats.json can be run again
        inputs = (self.out_dir / sumo_command.SUMO_INPUTS) \
            if self.out_dir is not None and self.write \
            else Path(self._scratch) / sumo_command.SUMO_INPUTS
        cmd = sumo_command.sumo_command(self.s, self._where(), inputs)
        if self.gui is not None:
            cmd = sumo_command.gui_command(self.s, cmd, self._where(), self.iri,
                                           self.gui.delay_ms)
        return cmd

    def _where(self) -> Path:
        return self.out_dir or Path(self._scratch)

    def _open_logger(self) -> None:
        """The Rerun stream; with no output folder nothing is written: a .rrd only where
        there is a run folder."""
        s = self.s
        if not (self.write and (s.rerun.mode in ("spawn", "connect")
                                or (s.rerun.mode == "save" and self.out_dir is not None))):
            return
        from .rerun_log import RerunLogger
        try:
            self.logger = RerunLogger(s.rerun, s, self.out_dir)
        except BaseException:  # no viewer: nothing of this run may stay behind
            shutil.rmtree(self._scratch, ignore_errors=True)
            raise
        self.logger.log_settings(s, self.ctl.declared_models())
        self.logger.log_network(self.net.sumonet, self.net.edges, self.iri)
        self.ctl.logger = self.logger
        self.trav.on_exit = self.logger.log_traversal

    def start(self) -> None:
        self.prepare()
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
            said = sumo_command.sumo_says(self.cmd)
            where = f" (config {self.s.sumocfg})" if self.s.sumocfg is not None else ""
            raise SimulationError(f"SUMO could not start {self.s.name!r}{where}: "
                                  f"{said or exc}; command: {' '.join(self.cmd)}") from exc
        self.started = True
        # what every step asks of SUMO, bound once (libsumo's own bindings: a step's fixed cost)
        self._each_step = tuple(sumo_call(lib, "simulation", name) for name in (
            "getTime", "getArrivedIDList", "getCollidingVehiclesNumber",
            "getStartingTeleportIDList", "getDepartedIDList"))
        self.ctl.ballistic = lib.simulation.getOption("step-method.ballistic") == "true"
        self._record_options()
        known = set(lib.vehicletype.getIDList())
        for vtype, _ in self.s.vehicle_types:  # a vType named in the scenario must fit its mode
            if vtype in known:
                self.ctl.vehicle_type(vtype)

    def _record_options(self) -> None:
        """The command line and the options SUMO runs with, into the run's statistics."""
        get, effective = self.lib.simulation.getOption, {}
        named = set(dict(self.s.config_options)) | {t[2:] for t in self.cmd if t.startswith("--")}
        for name in sorted(named | set(sumo_command.RECORDED_OPTIONS)):
            try:
                effective[name] = get(name)
            except Exception:  # an option this SUMO can't report (gui-only ones)
                continue
        where, st = self._where(), self.stats
        base = Path(self.s.source).parent if self.s.source else None
        st.sumo_command = portable_command(self.cmd, where, base)
        st.sumo_options = {k: portable_command([v], where, base)[0]
                           for k, v in effective.items()}
        st.seed = int(effective["seed"]) if "seed" in effective else self.s.seed
        st.versions = {**provenance.versions(), "sumo_reported": self.lib.getVersion()[1],
                       # where the per-vehicle calls were made from (the same results)
                       "controller_calls": self.ctl.calls.kind,
                       # where the fleet's arrivals were found and dropped (the same too)
                       "fleet_rows": self.ctl.fleet.kind}
        end = float(effective.get("end", -1))
        self._end_s = end if end >= 0 else None

    # -- stepping ------------------------------------------------------------------------
    def done(self) -> bool:
        sim = self.lib.simulation
        end = getattr(self, "_end_s", self.s.end_s)
        return (end is not None and sim.getTime() >= end - 1e-9) or (
            self.stats.steps > 0 and sim.getMinExpectedNumber() == 0)

    def adopt_running(self) -> int:
        """Take control of vehicles already running (a controller attached mid-run)."""
        ids = [v for v in self.lib.vehicle.getIDList() if v not in set(self.ctl.fleet.ids)]
        if ids:
            self.ctl.departures(ids, self.lib.simulation.getTime() - self.s.step_length_s)
        return len(ids)

    def add_observer(self, observer: Observer) -> None:
        self.observers.append(observer)

    def run_to_end(self, progress: bool = False) -> None:
        """Start (if not yet), step until done, and always close; :meth:`result` follows."""
        bar = _progress(self.s, progress)
        wall0 = time.perf_counter()
        if not self.started:
            self.start()
        self.stats.start_s = time.perf_counter() - wall0
        # the wall-clock moment of the first simulationStep, for a batch's start-up measure
        # (an attribute beside the fields: not written to run_stats.json)
        self.stats.first_step_at = time.time()
        try:
            while not self.done():
                self.step()
                if bar is not None:
                    bar.update(self.s.step_length_s)
        finally:
            if bar is not None:
                bar.close()
            self.close()
        self.stats.wall_s = time.perf_counter() - wall0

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
        lib, s, ctl, st = self.lib, self.s, self.ctl, self.stats
        ctl.record, ctl.sent = bool(self.observers), []
        get_time, get_arrived, get_colliding, get_teleporting, get_departed = self._each_step
        try:
            lib.simulationStep()
            st.steps += 1
            t_state = get_time() - s.step_length_s  # the state shown: the step just done
            arrived = get_arrived()
            st.collisions += get_colliding()
            teleported = get_teleporting()
            departed = get_departed()
            st.commands_sent += ctl.step(t_state, arrived, teleported, departed)
            st.arrived += len(arrived)
            st.teleports += len(teleported)
            st.departed += len(departed)
            n = len(ctl.fleet)
            st.max_running = max(st.max_running, n)
            if self.logger is not None and n:
                self._log(t_state)
        except SimulationError:
            raise
        except Exception as exc:
            stop = stops.take()
            if stop is not None:  # a stop's exception wrapped by a compiled call: the stop
                raise stop from None
            raise SimulationError(f"SUMO failed in {s.name!r} at t={get_time():g} s: "
                                  f"{exc}") from exc
        if stops.PENDING:  # a stop's exception lost inside a compiled call: raised here
            raise stops.take()
        return t_state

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

    # -- closing ---------------------------------------------------------------------------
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
                try:
                    self.trip_tables = {
                        "trips_by_type": trips.trips_by_type(self._where(), waiting),
                        "fuel_by_edge": trips.fuel_by_edge(self._where(), self.iri)}
                except Exception as exc:  # raised by result(), not over a run's own error
                    self._trip_error = exc
        if self.prepared:
            self.stats.sumo_warnings = _count_warnings(sumo_command.log_path(self.cmd))
        if self._scratch is not None:
            shutil.rmtree(self._scratch, ignore_errors=True)
            self._scratch = None

    def result(self, write: bool = True) -> RunResult:
        if self._trip_error is not None:
            raise SimulationError(f"{self.s.name!r}: SUMO's trip outputs could not be read: "
                                  f"{self._trip_error}") from self._trip_error
        st = self.stats
        st.running_at_end = len(self.ctl.fleet)
        st.driven_by = dict(self.ctl.driven_by)
        st.iri_reference_m_per_km = self.s.iri_reference_m_per_km
        self.trav.close()
        tt = self.trav.travel_times()
        tables = {"corridor_summary_by_type": corr.summary_by_type(tt), **self.trip_tables}
        if self.ctl.phys_models:
            tables["energy_by_edge"] = self.ctl.energy_table()
        r = RunResult(self.s, tt, corr.summary(tt, self.corridors, self.trav), st,
                      self.out_dir, tables=tables)
        if write and self.out_dir is not None:
            r.files = outputs.write_run(r, self.out_dir)
        if self.logger is not None:
            self.logger.finish(r.corridor_summary, st.as_dict())
            if self.logger.path is not None:
                r.files["rerun"] = self.logger.path
            self.logger = None
        return r


def _python_signal_handlers() -> dict:
    if threading.current_thread() is not threading.main_thread():
        return {}
    return {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}


def _restore_signal_handlers(handlers: dict) -> None:
    for sig, handler in handlers.items():
        if handler is not None:
            signal.signal(sig, handler)


def _count_warnings(log: Path | None) -> int | None:
    """Lines of SUMO's log that are warnings (None where there is no log to read)."""
    if log is None or not log.is_file():
        return None
    with open(log, errors="replace") as f:
        return sum(1 for line in f if line.startswith("Warning:"))


def _progress(s: Scenario, enabled: bool):
    if not enabled:
        return None
    from tqdm import tqdm
    total = None if s.end_s is None else s.end_s - s.begin_s
    return tqdm(total=total, unit="sim s", desc=s.name, leave=False, disable=None,
                bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} sim s "
                           "[{elapsed}<{remaining}]")
