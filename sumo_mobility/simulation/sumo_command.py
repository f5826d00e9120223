"""The SUMO command line of a run: the user's config as ``sumo -c`` reads it, plus only what
the scenario sets, with every output sent to the run folder under its own name."""

from __future__ import annotations

import subprocess
import tempfile
from pathlib import Path

import pandas as pd

from .. import network
from ..scenario import SUMO_OPTIONS, Scenario, sumocfg
from . import gui as gui_settings
from . import trips

SUMO_LOG = "sumo_log.txt"  # SUMO's log, where the config names none
SUMO_INPUTS = "sumo_inputs"  # additional files rewritten so that their outputs land here
#: options whose effective values every run records
RECORDED_OPTIONS = ("begin", "end", "step-length", "seed", "time-to-teleport", "scale",
                    "step-method.ballistic", "collision.action", "collision.check-junctions")
#: how long SUMO may take to tell why it refuses a command line [s]
SUMO_CHECK_TIMEOUT_S = 60


def sumo_command(s: Scenario, out_dir: Path, scratch: Path) -> list[str]:
    """The ``sumo`` command line of ``s``, its outputs in ``out_dir``, redirected additional
    files in ``scratch``."""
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


def gui_command(s: Scenario, cmd: list[str], where: Path, iri: pd.Series,
                delay_ms: float | None) -> list[str]:
    """sumo-gui on a copy of the network that carries every edge's IRI, with view settings
    that colour edges by it and vehicles by speed (files written to ``where``)."""
    net = network.apply_iri(s.net, pd.DataFrame({"edge_id": iri.index,
                                                 "iri_m_per_km": iri.to_numpy()}),
                            where / "network_with_iri.net.xml")
    config = dict(s.config_options).get("gui-settings-file")
    settings = gui_settings.write_settings(where / gui_settings.SETTINGS_FILE,
                                           Path(config) if config else None, delay_ms=delay_ms)
    opts = sumocfg.parse_args(cmd[3:] if cmd[1:2] == ["-c"] else cmd[1:])
    opts.update({"net-file": str(net), "gui-settings-file": str(settings),
                 "start": "true", "quit-on-end": "true"})
    opts.setdefault("window-size", ",".join(map(str, gui_settings.WINDOW_SIZE)))
    if delay_ms is not None:
        opts["delay"] = repr(float(delay_ms))
    head = [network.sumo_binary("sumo-gui")] + (cmd[1:3] if cmd[1:2] == ["-c"] else [])
    return head + sumocfg.command(opts)


def sumo_says(cmd: list[str]) -> str:
    """SUMO's own error message for a command it refuses: the same options checked by the
    ``sumo`` program, which writes the configuration it would run and stops."""
    with tempfile.TemporaryDirectory() as d:
        check = [network.sumo_binary("sumo"), *cmd[1:], "--save-configuration",
                 str(Path(d) / "check.sumocfg")]
        try:
            run = subprocess.run(check, capture_output=True, text=True,
                                 timeout=SUMO_CHECK_TIMEOUT_S)
        except (OSError, subprocess.TimeoutExpired):
            return ""
    lines = [ln.strip() for ln in (run.stderr + run.stdout).splitlines()
             if ln.startswith("Error:")]
    return " ".join(lines)


def log_path(cmd: list[str]) -> Path | None:
    """SUMO's log file named on the command line, if any."""
    if "--log" in cmd:
        return Path(cmd[cmd.index("--log") + 1])
    return None
