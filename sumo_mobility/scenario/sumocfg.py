"""A user's SUMO configuration, read as ``sumo -c`` reads it, and their outputs redirected.

Offline XML only (no libsumo).  Three jobs:

- :func:`read_config`: every option a ``.sumocfg`` sets, with its file options resolved
  against the config's folder, so a run can pass SUMO only what the scenario changes and
  leave the rest to the config;
- :func:`output_options`: the config's outputs, each sent to the run folder under the
  user's own file name (SUMO writes a relative output name next to the config);
- :func:`redirect_additional`: an additional file that defines outputs (detectors,
  meandata, probes) copied to a scratch folder with those outputs pointing into the run
  folder and its other relative paths made absolute, so nothing lands beside the user's
  files.  Files without outputs are passed as they are.

``--output-prefix`` can't do this: SUMO prepends it to the last path component of each
name, so an absolute run folder becomes ``<config folder>//run/folder/name``.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from pathlib import Path

#: Output file options of SUMO 1.28 (type FILE in ``sumo --save-template``'s output, report
#: and routing sections; inputs such as ``fcd-output.filter-edges.input-file`` excluded).
from ..errors import SumoMobilityError

OUTPUT_OPTIONS = (
    "netstate-dump", "emission-output", "battery-output", "elechybrid-output",
    "chargingstations-output", "overheadwiresegments-output", "substations-output",
    "fcd-output", "person-fcd-output", "full-output", "queue-output", "vtk-output",
    "amitran-output", "summary-output", "person-summary-output", "tripinfo-output",
    "personinfo-output", "vehroute-output", "personroute-output", "link-output",
    "railsignal-block-output", "railsignal-vehicle-output", "bt-output", "lanechange-output",
    "stop-output", "collision-output", "edgedata-output", "lanedata-output",
    "statistic-output", "deadlock-output", "save-state.prefix", "save-state.files",
    "device.rerouting.output", "device.taxi.dispatch-algorithm.output",
    "device.taxi.idle-algorithm.output", "log", "message-log", "error-log")
#: Input file options whose relative values are relative to the config's folder.
INPUT_OPTIONS = ("net-file", "route-files", "additional-files", "weight-files", "load-state",
                 "fcd-output.filter-edges.input-file", "device.ssm.filter-edges.input-file",
                 "gui-settings-file")
#: Synonyms a config may use for them.
SYNONYMS = {"n": "net-file", "net": "net-file", "r": "route-files", "routes": "route-files",
            "a": "additional-files", "additional": "additional-files",
            "tripinfo": "tripinfo-output", "vehroutes": "vehroute-output",
            "summary": "summary-output", "netstate": "netstate-dump",
            "netstate-output": "netstate-dump", "fcd": "fcd-output", "l": "log",
            "log-file": "log", "b": "begin", "e": "end"}
#: Additional-file elements and the attribute each writes its output to.
OUTPUT_ELEMENTS = {
    "e1Detector": "file", "inductionLoop": "file", "e2Detector": "file",
    "laneAreaDetector": "file", "multiLaneAreaDetector": "file", "e3Detector": "file",
    "entryExitDetector": "file", "instantInductionLoop": "file", "edgeData": "file",
    "laneData": "file", "edgeRelations": "file", "tazRelations": "file", "routeProbe": "file",
    "vTypeProbe": "file", "calibrator": "output", "routeCalibrator": "output",
    "timedEvent": "dest"}
#: Attributes of other elements that name input files relative to the additional file.
INPUT_ATTRIBUTES = ("file", "href")


class ConfigError(SumoMobilityError, ValueError):
    """A configuration or additional file that can't be read; the message names it."""


def _parse(path: Path) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ConfigError(f"{path}: not a readable SUMO XML file ({exc})") from exc


def read_config(cfg: Path) -> dict[str, str]:
    """Every option the config sets, by its long name, as text; file options resolved
    against the config's folder (lists stay comma-separated)."""
    cfg = Path(cfg)
    root = _parse(cfg)
    out = {}
    for el in root.iter():
        value = el.get("value")
        if value is None or el is root:
            continue
        name = SYNONYMS.get(el.tag, el.tag)
        if name in INPUT_OPTIONS or name in OUTPUT_OPTIONS:
            value = ",".join(str((cfg.parent / v.strip()).resolve()) if v.strip() else ""
                             for v in value.split(","))
        out[name] = value
    return out


def output_options(config: dict, run_dir: Path) -> dict[str, str]:
    """The config's output options, each redirected to ``run_dir`` under its own name."""
    return {name: str(Path(run_dir) / Path(value).name) for name, value in config.items()
            if name in OUTPUT_OPTIONS and value}


def redirect_additional(path: Path, run_dir: Path, scratch: Path) -> Path:
    """``path`` itself when it writes nothing; else a copy in ``scratch`` whose outputs go to
    ``run_dir`` under the names the file gives them (relative to its folder, as SUMO takes
    them) and whose other relative file references point at the originals."""
    path, scratch = Path(path), Path(scratch)
    root = _parse(path)
    changed = False
    for el in root.iter():
        out_attr = OUTPUT_ELEMENTS.get(el.tag)
        out_value = el.get(out_attr) if out_attr else None
        if out_attr and out_value:
            rel = Path(out_value)
            target = Path(run_dir) / (rel.name if rel.is_absolute() else rel)
            # relative to the copy (SUMO reads it so), so that the run folder can move
            el.set(out_attr, os.path.relpath(target, scratch))
            changed = True
        for attr in INPUT_ATTRIBUTES:
            value = el.get(attr)
            if attr != out_attr and value and not Path(value).is_absolute():
                el.set(attr, str((path.parent / value).resolve()))
    if not changed:
        return path
    Path(scratch).mkdir(parents=True, exist_ok=True)
    copy = Path(scratch) / path.name
    ET.ElementTree(root).write(copy, encoding="UTF-8", xml_declaration=True)
    return copy


def parse_args(args) -> dict[str, str | None]:
    """``--opt value`` / ``--opt=value`` / ``--flag`` tokens as {long name: value}."""
    out: dict[str, str | None] = {}
    args = list(args)
    i = 0
    while i < len(args):
        tok = args[i]
        if not tok.startswith("-") or tok == "-":
            raise ConfigError(f"sumo.args: {tok!r} is not an option (options start with '-'); "
                              f"give them as [\"--name\", \"value\", …]")
        name = tok.lstrip("-")
        if "=" in name:
            name, value = name.split("=", 1)
        elif i + 1 < len(args) and not args[i + 1].startswith("--"):
            value = args[i + 1]
            i += 1
        else:
            value = None  # a flag: SUMO reads it as true
        out[SYNONYMS.get(name, name)] = value
        i += 1
    return out


def command(options: dict) -> list[str]:
    """The command-line tokens of {option: value}; a value of None is a bare flag."""
    out = []
    for name, value in options.items():
        out.append(f"--{name}")
        if value is not None:
            out.append(str(value))
    return out


__all__ = ["OUTPUT_OPTIONS", "ConfigError", "read_config", "output_options",
           "redirect_additional", "parse_args", "command"]
