"""The input files of a scenario: everything a run reads, so it can run on a machine that
doesn't share this one's paths (a Dask worker: see :mod:`sumo_mobility.studies.batch`).

The closure of a resolved scenario is its TOML file, its SUMO configuration, network,
route, additional and IRI files, and the files those name as inputs: the net-file,
route-files, additional-files (and other input files) of a ``.sumocfg``, and
``<include href="..."/>`` in route and additional files, followed recursively.  Outputs a
file names (``file=`` of detectors, edge data...) are not inputs.  Files named in XML that
don't exist are left out (SUMO says so when it runs); the scenario's own files were checked
when it was loaded.
"""

from __future__ import annotations

import gzip
import os
import xml.etree.ElementTree as ET
from pathlib import Path

#: the options of a .sumocfg that name input files, and whether they may hold <include>s
#: (``sumo -c`` reads them all; the scenario itself only takes the first three)
CONFIG_INPUTS = {"net-file": False, "route-files": True, "additional-files": True,
                 "weight-files": False, "load-state": False,
                 "fcd-output.filter-edges.input-file": False,
                 "device.ssm.filter-edges.input-file": False}
#: the short names a config may use for them
CONFIG_SYNONYMS = {"n": "net-file", "net": "net-file", "r": "route-files",
                   "routes": "route-files", "a": "additional-files",
                   "additional": "additional-files"}


def _open(path: Path):
    return gzip.open(path, "rb") if path.suffix == ".gz" else open(path, "rb")


def _tag(el) -> str:
    return el.tag.rsplit("}", 1)[-1] if isinstance(el.tag, str) else ""


def _key(path: Path) -> tuple:
    st = path.stat()
    return str(path), st.st_size, st.st_mtime_ns


def includes(path: Path, cache: dict | None = None) -> list[Path]:
    """The files ``<include href="..."/>`` names in an XML file (relative to its folder).

    Read as a stream, so a large route file isn't held in memory; a file that isn't
    readable XML names what was read before the error (SUMO reports the error itself)."""
    path = Path(path)
    key = _key(path)
    if cache is not None and key in cache:
        return cache[key]
    found = []
    try:
        with _open(path) as f:
            for _, el in ET.iterparse(f, events=("end",)):
                if _tag(el) == "include" and el.get("href"):
                    found.append((path.parent / el.get("href")).resolve())
                el.clear()
    except (ET.ParseError, OSError, EOFError):
        pass
    if cache is not None:
        cache[key] = found
    return found


def config_inputs(cfg: Path) -> list[tuple[str, Path]]:
    """(option, file) for the input files a ``.sumocfg`` names; values are comma-separated
    and relative to the configuration's folder."""
    cfg = Path(cfg)
    try:
        root = ET.parse(cfg).getroot()
    except (ET.ParseError, OSError):
        return []
    out = []
    for el in root.iter():
        opt = CONFIG_SYNONYMS.get(_tag(el), _tag(el))
        value = el.get("value")
        if opt in CONFIG_INPUTS and value:
            out += [(opt, (cfg.parent / v.strip()).resolve())
                    for v in value.split(",") if v.strip()]
    return out


def input_files(s, cache: dict | None = None) -> list[Path]:
    """Every input file of a resolved :class:`~sumo_mobility.scenario.Scenario`: absolute,
    resolved, each once, the scenario's own first.  ``cache`` (a dict kept across calls)
    saves reading the same XML file again for the next run of a sweep."""
    found: dict[Path, None] = {}  # ordered, without repeats

    def add(p) -> Path:
        p = Path(p).resolve()
        found.setdefault(p)
        return p

    own = [s.source, s.sumocfg, s.net, *s.routes, *s.additional, s.iri_csv]
    for p in own:
        if p is not None and Path(p).is_file():
            add(p)
    may_include = [Path(p).resolve() for p in (*s.routes, *s.additional)]
    if s.sumocfg is not None and Path(s.sumocfg).is_file():
        for opt, p in config_inputs(s.sumocfg):
            if p.is_file():
                add(p)
                if CONFIG_INPUTS[opt]:
                    may_include.append(p)
    scanned = set()
    while may_include:
        p = may_include.pop()
        if p in scanned or not p.is_file():
            continue
        scanned.add(p)
        for inc in includes(p, cache):
            if inc.is_file():
                add(inc)
                may_include.append(inc)
    return list(found)


def common_root(paths) -> Path:
    """The deepest folder holding every one of ``paths`` (files)."""
    paths = [Path(p) for p in paths]
    if not paths:
        raise ValueError("no files")
    return Path(os.path.commonpath([str(p.parent) for p in paths]))
