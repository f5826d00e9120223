"""Rerun logging of a run: the network by IRI, vehicles moving, series, corridor times.

Everything goes on a ``sim_time`` timeline (seconds of simulated time):

* ``network/edges``: every edge once, as static line strips coloured by IRI on
  ``IRI_SCALE`` (labels: edge id and IRI), with ``network/legend`` drawing the scale;
* ``vehicles``: all running vehicles as one batch of points per logged step, coloured
  by speed; each point carries its vehicle's class id, which the static annotation
  context of ``vehicles`` maps to the vehicle id (its label), so the ids are not sent
  again as strings with every frame;
* ``series/<vehicle>/{speed_m_s,tractive_force_N,pedal_force_N,iri_m_per_km}`` for a
  sample of vehicles, buffered and sent in bulk with ``send_columns`` when the vehicle
  leaves (the speed is the one the controller commanded);
* ``corridors/<name>/travel_time_s``: each completed traversal at its exit time, and
  ``corridors/summary`` at the end;
* ``settings``: the scenario and the model preset as a Markdown document.

Paths in a recording are never this machine's absolute paths (:func:`portable_path`):
relative to the scenario file's folder, as the scenario file names them, or ``~/...``.
The default layout (:meth:`RerunLogger._send_blueprint`) shows every entity above.

Nothing here waits without a bound (issue 13): before a run, ``connect`` checks that
something accepts a TCP connection at the viewer's address (a clear :class:`RerunError`, or a
.rrd in the run folder with ``on_unreachable = "save"``); at the end, the flush and the
disconnect wait at most ``timeout_s``, and a viewer that stopped reading is left behind with
one warning: the run's own results are written and returned all the same.
"""

from __future__ import annotations

import atexit
import json
import logging
import os
import socket
import threading
import time
from collections.abc import Mapping
from dataclasses import fields, is_dataclass
from pathlib import Path, PurePath

import numpy as np

from ..errors import SumoMobilityError
from ..scenario.rerun_options import (  # noqa: F401  (re-exported: the options live with the scenario)
    MODES,
    ON_UNREACHABLE,
    TIMEOUT_S,
    RerunOptions,
    viewer_endpoint,
)
from .paths import portable_path  # noqa: F401  (re-exported)

log = logging.getLogger(__name__)

#: At interpreter exit, once a stream had to be left behind, how long Rerun's own shutdown
#: (which flushes every stream without a bound) may still take for the other streams [s]:
#: they were closed by their runs already, so this only has to cover a moment's work.
EXIT_GRACE_S = 2.0
#: IRI colour scale [m/km]: good (green) to poor (red); the paper's 3.0 threshold is yellow.
IRI_SCALE = ((0.0, (26, 152, 80)), (2.0, (145, 207, 96)), (3.0, (254, 224, 80)),
             (4.5, (252, 141, 89)), (6.0, (215, 48, 39)), (10.0, (120, 0, 30)))
SPEED_SCALE_M_S = 20.0  # vehicles: dark blue at rest to bright yellow at this speed and above
#: SUMO's y axis points north (up), Rerun's 2D views point y down: y is logged negated.
FLIP_Y = np.array([1.0, -1.0])


class RerunError(SumoMobilityError, RuntimeError):
    """Rerun could not take the run's recording: the message names the address and the fix."""


def unreachable(address: str, timeout_s: float) -> str | None:
    """Why nothing accepts a TCP connection at the viewer's address within ``timeout_s``,
    or None if something does.  A plain connect, so that a missing viewer is found before
    the run: the SDK's ``connect_grpc`` does not fail (it retries for 5 s, then returns), and
    the recording stream would only give up at the run's end."""
    host, port = viewer_endpoint(address)
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            return None
    except socket.timeout:
        return f"{host}:{port} did not answer within {timeout_s:g} s"
    except OSError as exc:
        return f"{host}:{port}: {(exc.strerror or str(exc)).lower()}"


def unreachable_message(address: str, why: str) -> str:
    _, port = viewer_endpoint(address)
    also = " (or --set rerun.on_unreachable=save)" if _settable("on_unreachable") else ""
    return (f"no Rerun viewer at {address} ({why}); start one with `rerun --port {port}` "
            f"(or `rerun --serve-web --port {port}` for a web viewer) and run again, or save "
            f"the recording instead with --rerun save{also}")


def _settable(key: str) -> bool:
    """Whether scenario files (and --set) accept ``rerun.<key>``: a hint names only those."""
    from ..scenario import scenario_file as scenario
    return key in getattr(scenario, "SCHEMA", {}).get("rerun", {})


def iri_colors(iri: np.ndarray) -> np.ndarray:
    """RGB of each IRI on ``IRI_SCALE`` (piecewise linear)."""
    xs = np.array([x for x, _ in IRI_SCALE])
    cs = np.array([c for _, c in IRI_SCALE], float)
    iri = np.asarray(iri, float)
    return np.stack([np.interp(iri, xs, cs[:, k]) for k in range(3)], axis=-1).astype(np.uint8)


def speed_colors(speed: np.ndarray) -> np.ndarray:
    s = np.clip(np.asarray(speed, float) / SPEED_SCALE_M_S, 0.0, 1.0)[:, None]
    slow, fast = np.array([30, 40, 140.0]), np.array([255, 230, 40.0])
    return (slow + s * (fast - slow)).astype(np.uint8)


def portable(value, base: Path | None, run_dir: Path | None = None):
    """``value`` made fit for a recording, as plain JSON-able data: every path in it (a
    ``Path``, an absolute path as a string, a comma-separated list of those as SUMO options
    hold them, or a path relative to ``run_dir`` that leads out of it, as the SUMO command
    line names the scenario's files) as :func:`portable_path` gives it.  Dataclasses become
    dicts, tuples and sets lists; other values are left alone."""
    def walk(v):
        if isinstance(v, PurePath):
            return portable_path(v, base)
        if isinstance(v, str):
            return _portable_str(v, base, run_dir)
        if is_dataclass(v) and not isinstance(v, type):
            return {f.name: walk(getattr(v, f.name)) for f in fields(v)}
        if isinstance(v, Mapping):
            return {k: walk(x) for k, x in v.items()}
        if isinstance(v, (set, frozenset)):
            return sorted((walk(x) for x in v), key=str)
        if isinstance(v, (list, tuple)):
            return [walk(x) for x in v]
        return v
    return walk(value)


def _portable_str(s: str, base: Path | None, run_dir: Path | None) -> str:
    if "," in s:
        parts = s.split(",")
        if any(os.path.isabs(x.strip()) or x.strip().startswith("..") for x in parts):
            return ",".join(_portable_str(x.strip(), base, run_dir) for x in parts)
        return s
    if os.path.isabs(s):
        return portable_path(s, base)
    if run_dir is not None and s.startswith(".."):
        there = Path(os.path.normpath(run_dir / s))
        if run_dir not in there.parents and there.exists():
            return portable_path(there, base)
    return s


def _scenario_folder(scenario) -> Path | None:
    """The folder of the scenario's file (what its paths are relative to), if it has one."""
    src = getattr(scenario, "source", None)
    return Path(src).resolve().parent if src else None


class RerunLogger:
    """Logs one run to Rerun; the simulation calls it, it never calls SUMO."""

    def __init__(self, options: RerunOptions, scenario, out_dir: Path | None):
        import rerun as rr
        self.rr = rr
        self.opt = options
        self.mode = options.mode  # where the recording goes: "save" when connect fell back
        if options.mode == "connect":
            why = unreachable(options.address, options.timeout_s)
            if why is not None:
                if options.on_unreachable != "save":
                    raise RerunError(unreachable_message(options.address, why))
                if out_dir is None:
                    raise RerunError(unreachable_message(options.address, why)
                                     + "; rerun.on_unreachable 'save' needs an output folder")
                self.mode = "save"
                log.warning("no Rerun viewer at %s (%s): saving the recording as %s in the "
                            "run folder instead (rerun.on_unreachable = 'save')",
                            options.address, why, f"{scenario.name}.rrd")
        #: what paths in the recording are relative to: the scenario file's folder
        self.base = _scenario_folder(scenario)
        #: the run folder: the run's statistics name SUMO's files relative to it
        self.run_dir = Path(out_dir).resolve() if out_dir is not None else None
        self.rec = rr.RecordingStream("sumo_mobility",
                                      recording_id=f"{scenario.name}-seed{scenario.seed}")
        self.path = None
        if self.mode == "save":
            if out_dir is None:
                raise ValueError("rerun.mode 'save' needs an output folder")
            self.path = Path(out_dir) / f"{scenario.name}.rrd"
            self.rec.save(str(self.path))
        elif self.mode == "spawn":
            _bound_rerun_shutdown(options.timeout_s)
            self.rec.spawn()
        elif self.mode == "connect":
            _bound_rerun_shutdown(options.timeout_s)
            self.rec.connect_grpc(options.address)
        if self.mode != "save":  # a saved recording gets its layout at the end
            self._send_blueprint()
        self.series: dict[str, dict[str, list]] = {}
        self.class_of: dict[str, int] = {}  # vehicle id -> class id (1..65535)
        self._context_size = 0  # how many of them the logged annotation context holds
        self.sampled = 0
        self.sent_series: list[str] = []  # the sampled vehicles whose series went out
        self.steps = 0
        self._frames = _empty_frames()
        self.rec.log("vehicles", rr.Points2D.from_fields(radii=rr.Radius.ui_points(3.0)),
                     static=True)

    # -- once ----------------------------------------------------------------------------
    #: The sampled vehicles' series, each a tab of the default layout: (name, title) [unit].
    SERIES_TABS = (("speed_m_s", "sampled vehicles: speed [m/s]"),
                   ("tractive_force_N", "sampled vehicles: tractive force [N]"),
                   ("pedal_force_N", "sampled vehicles: pedal force [N]"),
                   ("iri_m_per_km", "sampled vehicles: IRI under the vehicle [m/km]"))

    def _send_blueprint(self, sampled: list[str] | None = None) -> None:
        """The default layout: the network and vehicles large, times and summary beside.

        The time series views span the whole run: the viewer's own default is a window of
        about a minute around the time cursor, and a viewer that opens a finished recording
        puts the cursor at its end, where the sampled vehicles (the first ones to depart)
        have long left; the panel showed empty axes.  With the ids of the ``sampled``
        vehicles (a saved recording gets its layout at the end, when they are known) each
        quantity has a tab of its own, in its own unit; without (a live viewer gets its
        layout at the start), one view shows all of ``series``."""
        import rerun.blueprint as rrb
        whole = rrb.TimeAxis(view_range=rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(),
                                                      end=rrb.TimeRangeBoundary.infinite()))
        # 50 vehicles by default: a legend would hide the plot
        quiet = rrb.PlotLegend(visible=False)
        if sampled is None:
            series = [rrb.TimeSeriesView(name="sampled vehicles: speed [m/s], forces [N], "
                                         "IRI [m/km]", origin="/series", axis_x=whole,
                                         plot_legend=quiet)]
        else:
            series = [rrb.TimeSeriesView(name=title, origin="/series", axis_x=whole,
                                         plot_legend=quiet,
                                         contents=[f"/series/{v}/{name}" for v in sampled])
                      for name, title in self.SERIES_TABS] if sampled else []
        self.rec.send_blueprint(rrb.Blueprint(
            rrb.Horizontal(
                rrb.Spatial2DView(name="network by IRI, vehicles by speed", origin="/",
                                  contents=["/network/**", "/vehicles"]),
                rrb.Vertical(
                    rrb.TimeSeriesView(name="corridor travel times [s]", origin="/corridors",
                                       axis_x=whole),
                    *([rrb.Tabs(*series)] if len(series) > 1 else series),
                    rrb.Tabs(rrb.TextDocumentView(origin="/corridors/summary"),
                             rrb.TextDocumentView(origin="/network/iri_scale"),
                             rrb.TextDocumentView(origin="/settings"))),
                column_shares=[3, 2]),
            rrb.SelectionPanel(state="collapsed"), rrb.BlueprintPanel(state="collapsed"),
            collapse_panels=False))

    def log_network(self, net, edges, iri) -> None:
        rr = self.rr
        ids = edges["edge_id"].tolist()
        strips = [np.asarray(net.getEdge(e).getShape(), float) * FLIP_Y for e in ids]
        values = iri.loc[ids].to_numpy(float)
        self.rec.log("network/edges", rr.LineStrips2D(
            strips, colors=iri_colors(values), radii=rr.Radius.ui_points(2.0),
            labels=[f"{e} · IRI {v:.2f}" for e, v in zip(ids, values)]), static=True)
        self._log_legend(np.vstack(strips))

    def _log_legend(self, xy: np.ndarray) -> None:
        rr = self.rr
        (x0, y0), (x1, _) = xy.min(0), xy.max(0)
        w = max(x1 - x0, 1.0)
        levels = np.arange(0.0, 8.5, 0.5)
        left, top, height = x0, y0 - 0.08 * w, 0.02 * w
        span = 0.5 * w / (levels.size - 1)
        segs = [[[left + i * span, top], [left + (i + 1) * span, top]]
                for i in range(levels.size - 1)]
        ticks = [0.0, 2.0, 3.0, 4.5, 6.0, 8.0]
        self.rec.log("network/legend/scale", rr.LineStrips2D(
            segs, colors=iri_colors(levels[:-1] + 0.25), radii=height / 2), static=True)
        self.rec.log("network/legend/ticks", rr.Points2D(
            [[left + t / 8.0 * 0.5 * w, top - height] for t in ticks], radii=0.0,
            labels=[f"{t:g}" for t in ticks]), static=True)
        self.rec.log("network/legend/title", rr.Points2D(
            [[left + 0.55 * w, top]], radii=0.0, labels=["IRI [m/km]: green good, red poor"]),
            static=True)
        scale = "\n".join(f"| {x:g} | rgb{c} |" for x, c in IRI_SCALE)
        self.rec.log("network/iri_scale", rr.TextDocument(
            "### IRI colour scale [m/km]\n\nPiecewise linear between these stops; "
            "3.0 m/km is the paper's recommended maximum.\n\n| IRI | colour |\n|---|---|\n"
            + scale, media_type=rr.MediaType.MARKDOWN), static=True)

    def log_settings(self, scenario, models) -> None:
        """The scenario and its models as a document; its paths relative to the scenario
        file's folder (see :func:`portable`), as the scenario file itself names them."""
        rr = self.rr
        s = {f.name: portable(getattr(scenario, f.name), self.base) for f in fields(scenario)}
        text = ["# Scenario `" + scenario.name + "`", "", "```json",
                json.dumps(s, indent=2, default=str), "```", "", "## Vehicle models", ""]
        for p in models:
            text += [f"### reading `{p.reading}`", "```json",
                     json.dumps(p.flat(), indent=2), "```"]
        self.rec.log("settings", rr.TextDocument("\n".join(text),
                                                 media_type=rr.MediaType.MARKDOWN), static=True)

    # -- each step -----------------------------------------------------------------------
    def want_step(self) -> bool:
        self.steps += 1
        return (self.steps - 1) % self.opt.every_n_steps == 0

    MAX_CLASS_IDS = 65535  # class ids are 16 bit

    FRAMES_PER_SEND = 32  # vehicle frames buffered per send_columns call

    def log_vehicles(self, t: float, ids, xy: np.ndarray, speed: np.ndarray) -> None:
        """Buffer one frame; frames go to Rerun in bulk, as one column chunk per
        ``FRAMES_PER_SEND`` frames: one ``log`` call per frame costs the recording
        stream far more than our own step does."""
        cls = self.class_of
        for v in ids:
            if v not in cls and len(cls) < self.MAX_CLASS_IDS:
                cls[v] = len(cls) + 1
        if not all(v in cls for v in ids):  # past 65,535 vehicles in one run: labels again
            self._send_frames()
            self.rec.set_time("sim_time", duration=t)
            self.rec.log("vehicles", self.rr.Points2D(
                xy * FLIP_Y, colors=speed_colors(speed), labels=list(ids)))
            return
        fb = self._frames
        fb["t"].append(t)
        fb["xy"].append(xy * FLIP_Y)
        fb["rgb"].append(speed_colors(speed))
        fb["cls"].append(np.fromiter((cls[v] for v in ids), np.uint16, len(ids)))
        if len(fb["t"]) >= self.FRAMES_PER_SEND:
            self._send_frames()

    def _send_frames(self) -> None:
        fb = self._frames
        if not fb["t"]:
            return
        rr = self.rr
        if self.mode != "save" and len(self.class_of) > self._context_size:
            self._log_context()  # a live viewer gets the labels as it goes
        lengths = np.fromiter((c.size for c in fb["cls"]), np.int64, len(fb["cls"]))
        self.rec.send_columns(
            "vehicles", indexes=[rr.TimeColumn("sim_time", duration=np.asarray(fb["t"]))],
            columns=rr.Points2D.columns(
                positions=np.concatenate(fb["xy"]).reshape(-1, 2),
                colors=np.concatenate(fb["rgb"]).reshape(-1, 3),
                class_ids=np.concatenate(fb["cls"])).partition(lengths))
        self._frames = _empty_frames()

    def _log_context(self) -> None:
        rr = self.rr
        self.rec.log("vehicles", rr.AnnotationContext(
            [rr.AnnotationInfo(id=c, label=v) for v, c in self.class_of.items()]), static=True)
        self._context_size = len(self.class_of)

    def wants_series(self, vid: str) -> bool:
        if self.sampled < self.opt.series_vehicles:
            self.sampled += 1
            self.series[vid] = {"t": [], "speed_m_s": [], "tractive_force_N": [],
                                "pedal_force_N": [], "iri_m_per_km": []}
            return True
        return False

    def record_series(self, t: float, vids, speed, ft, pedal, iri) -> None:
        for k, vid in enumerate(vids):
            b = self.series[vid]
            b["t"].append(t)
            b["speed_m_s"].append(speed[k])
            b["tractive_force_N"].append(ft[k])
            b["pedal_force_N"].append(pedal[k])
            b["iri_m_per_km"].append(iri[k])

    def flush_series(self, vid: str) -> None:
        b = self.series.pop(vid, None)
        if not b or not b["t"]:
            return
        rr = self.rr
        self.sent_series.append(vid)
        idx = [rr.TimeColumn("sim_time", duration=np.asarray(b["t"]))]
        for name in ("speed_m_s", "tractive_force_N", "pedal_force_N", "iri_m_per_km"):
            self.rec.send_columns(f"series/{vid}/{name}", indexes=idx,
                                  columns=rr.Scalars.columns(scalars=np.asarray(b[name])))

    def log_traversal(self, corridor: str, exit_s: float, travel_time_s: float) -> None:
        self.rec.set_time("sim_time", duration=exit_s)
        self.rec.log(f"corridors/{corridor}/travel_time_s", self.rr.Scalars(travel_time_s))

    # -- at the end ----------------------------------------------------------------------
    def finish(self, summary, stats) -> None:
        self._send_frames()
        self._log_context()
        for vid in list(self.series):
            self.flush_series(vid)
        if self.mode == "save":
            self._send_blueprint(self.sent_series)
        rr = self.rr
        md = summary.to_markdown(index=False, floatfmt=".1f") if _has_tabulate() else \
            "```\n" + summary.to_string(index=False) + "\n```"
        self.rec.log("corridors/summary", rr.TextDocument(
            "# Corridor travel times [s]\n\n" + md + "\n\n## Run\n\n```json\n"
            + json.dumps(portable(stats, self.base, self.run_dir), indent=2, default=float)
            + "\n```",
            media_type=rr.MediaType.MARKDOWN), static=True)
        self.close()

    def close(self) -> None:
        """Flush and disconnect, waiting at most ``timeout_s`` in all: a viewer that stopped
        reading gets one warning and is left behind (its stream is not waited for again, not
        even at exit), so the run still ends and returns its results."""
        deadline = time.monotonic() + self.opt.timeout_s
        closing = None
        try:
            why = _flush(self.rec, deadline)
            # the disconnect waits until a gRPC sink has sent everything (without a bound:
            # a flush that returned is no proof a stalled viewer took the data)
            closing = threading.Thread(target=self.rec.disconnect, daemon=True,
                                       name="rerun-disconnect")
            closing.start()
            closing.join(max(deadline - time.monotonic(), 0.0))
        except BaseException:  # Ctrl-C here: leave the stream, do not hang at exit
            _leave_behind(self.rec, closing, self.opt.timeout_s)
            raise
        if closing.is_alive():
            why = why or "the disconnect did not complete"
            _leave_behind(self.rec, closing, self.opt.timeout_s)
        if why is not None:
            log.warning("Rerun: %s did not take the end of the recording within %g s (%s); "
                        "moving on without it: the run's results are written, the recording "
                        "may lack its last part", self._sink_name(), self.opt.timeout_s, why)

    def _sink_name(self) -> str:
        if self.mode == "save":
            return f"the file {self.path.name}"
        if self.mode == "connect":
            return f"the viewer at {self.opt.address}"
        return "the spawned viewer"


def _flush(rec, deadline: float) -> str | None:
    """Flush ``rec`` until ``deadline``; None when done, else the SDK's last word on why not.
    In short slices, so that Ctrl-C is heard between them."""
    why = None
    while (left := deadline - time.monotonic()) > 0:
        try:
            rec.flush(timeout_sec=min(left, 0.25))
            return None
        except RuntimeError as exc:  # timed out, or the viewer could not be reached
            why = str(exc)
    return why or "flush timed out"


#: Streams whose viewer stopped reading, with the thread still waiting to disconnect them:
#: kept so that they are never dropped (dropping one waits for its viewer without a bound).
_LEFT_BEHIND: list = []
_exit_wait = {"installed": False, "s": 0.0}


def _leave_behind(rec, closing, timeout_s: float) -> None:
    _LEFT_BEHIND.append((rec, closing))
    _bound_rerun_shutdown(timeout_s)


def _bound_rerun_shutdown(timeout_s: float) -> None:
    """Replace Rerun's own at-exit shutdown (it flushes every stream without a bound, so one
    stalled viewer would hold the process at exit forever) by the same shutdown, waited for
    at most ``EXIT_GRACE_S`` once a stream was left behind, else at most the longest
    ``timeout_s`` of the live streams opened (one a Ctrl-C cut short still gets its time)."""
    _exit_wait["s"] = max(_exit_wait["s"], timeout_s)
    if _exit_wait["installed"]:
        return
    import rerun as rr
    rr.unregister_shutdown()
    atexit.register(_bounded_shutdown, rr.rerun_shutdown)
    _exit_wait["installed"] = True


def _bounded_shutdown(shutdown) -> None:
    t = threading.Thread(target=shutdown, daemon=True, name="rerun-shutdown")
    t.start()
    t.join(EXIT_GRACE_S if _LEFT_BEHIND else _exit_wait["s"])


def _empty_frames() -> dict[str, list]:
    return {"t": [], "xy": [], "rgb": [], "cls": []}


def _has_tabulate() -> bool:
    try:
        import tabulate  # noqa: F401
        return True
    except ImportError:
        return False

