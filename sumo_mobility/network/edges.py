"""A SUMO network's normal edges as a table, read offline with sumolib.

This is where a network is parsed: :func:`load_net` once per run, and :func:`edge_table_of`
turns that parse into one row per edge (length, speed limit, lanes, grade, road flag and the
IRI param [m/km], ``<param key="iri" value="…"/>``).  Nothing here imports libsumo, so it
works without a running simulation.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import SumoMobilityError

IRI_KEY = "iri"
IRI_MAX_M_PER_KM = 20.0
#: Vehicle classes whose edges need an IRI (footpaths, rail and the like do not).
ROAD_CLASSES = ("passenger", "private", "taxi", "bus", "coach", "delivery", "truck", "trailer",
                "motorcycle", "moped", "evehicle", "emergency", "authority", "army", "vip",
                "hov", "custom1", "custom2")


class NetworkError(SumoMobilityError, ValueError):
    """A network, or IRI data for one, that can't be used; the message names file and value."""


def sumo_binary(name: str) -> str:
    """Path of a SUMO program (netconvert, sumo) from the eclipse-sumo package or the PATH."""
    try:
        import sumo
        exe = Path(sumo.SUMO_HOME) / "bin" / name
        if exe.exists():
            return str(exe)
    except ImportError:
        pass
    found = shutil.which(name)
    if not found:
        raise NetworkError(f"SUMO program {name!r} not found (install eclipse-sumo)")
    return found


def load_net(path):
    """The sumolib network at ``path``; a missing or malformed file is a ``NetworkError``."""
    import sumolib
    path = Path(path)
    if not path.is_file():
        raise NetworkError(f"{path}: network file not found")
    try:
        return sumolib.net.readNet(str(path), withPrograms=False)
    except Exception as exc:  # sumolib raises SAX and assorted errors on bad XML
        raise NetworkError(f"{path}: not a readable SUMO network ({type(exc).__name__}: {exc})") \
            from exc


def _orig_id(edge) -> str | None:
    oid = edge.getParam("origId")
    if oid is None:
        for lane in edge.getLanes():
            oid = lane.getParam("origId")
            if oid is not None:
                break
    return oid


def _osm_way(edge_id: str, orig_id: str | None) -> str:
    """The OSM way id behind an edge: origId if present, else the id without '-' and '#n'."""
    base = orig_id.split()[0] if orig_id else edge_id
    return base.lstrip("-").split("#")[0]


def parse_iri(raw, where: str) -> float:
    """A validated IRI [m/km] from a raw value; ``where`` says which file and edge it came from."""
    try:
        value = float(raw)
    except (TypeError, ValueError):
        raise NetworkError(f"{where}: IRI {raw!r} is not a number") from None
    if not math.isfinite(value):
        raise NetworkError(f"{where}: IRI {raw!r} is not a finite number")
    if value < 0:
        raise NetworkError(f"{where}: IRI {value!r} is negative")
    if value > IRI_MAX_M_PER_KM:
        raise NetworkError(f"{where}: IRI {value!r} is above {IRI_MAX_M_PER_KM:g} m/km")
    return value


EDGE_COLUMNS = ["edge_id", "length_m", "speed_m_s", "lanes", "grade", "road", "iri_m_per_km",
                "orig_id", "osm_way_id", "name"]


def edge_table(net_path) -> pd.DataFrame:
    """One row per normal edge: id, length, speed limit, lanes, road flag, IRI (NaN if none)."""
    return edge_table_of(load_net(net_path), net_path)


def edge_table_of(net, net_path) -> pd.DataFrame:
    """:func:`edge_table` of a network already parsed (``net``, read from ``net_path``)."""
    if not net.getEdges():
        raise NetworkError(f"{net_path}: holds no edges: is it a SUMO network (.net.xml, "
                           f"<net> with <edge> elements)? Give the network file, not routes "
                           f"or additional files")
    rows = []
    for e in net.getEdges():
        raw = e.getParam(IRI_KEY)
        iri = np.nan if raw is None else parse_iri(raw, f"{net_path}: edge {e.getID()!r}")
        oid = _orig_id(e)
        rows.append({"edge_id": e.getID(), "length_m": e.getLength(), "speed_m_s": e.getSpeed(),
                     "lanes": e.getLaneNumber(), "grade": _grade(e),
                     "road": any(e.allows(c) for c in ROAD_CLASSES),
                     "iri_m_per_km": iri, "orig_id": oid, "osm_way_id": _osm_way(e.getID(), oid),
                     "name": e.getName() or ""})
    return pd.DataFrame(rows)


def edge_shapes(net_path, edge_ids) -> tuple[dict, bool]:
    """Each edge's shape as [(lon, lat), …] in WGS84 through the network's projection, and
    True; a network without one gives its own frame's [(x, y), …] [m], and False."""
    net = load_net(net_path)
    known = {e.getID() for e in net.getEdges()}
    unknown = sorted(set(map(str, edge_ids)) - known)
    if unknown:
        raise NetworkError(f"{net_path}: edge id(s) not in the network: {unknown[:10]}")
    projected = bool(net.hasGeoProj())
    out = {}
    for eid in edge_ids:
        shape = net.getEdge(str(eid)).getShape()
        out[str(eid)] = [tuple(map(float, net.convertXY2LonLat(x, y))) if projected
                         else (float(x), float(y)) for x, y, *_ in shape]
    return out, projected


def _grade(edge) -> float:
    """Mean grade of an edge [-], rise over run between its end nodes (0 without z)."""
    a, b = edge.getFromNode().getCoord3D(), edge.getToNode().getCoord3D()
    run = math.hypot(b[0] - a[0], b[1] - a[1])
    return float((b[2] - a[2]) / run) if run > 0 else 0.0


