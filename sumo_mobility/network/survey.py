"""Survey data onto a network: IRI points or lines matched to the nearest edge running the
same way, IRI per OSM way joined onto the edges built from it, or IRI given along a
sequence of edges.

The network is parsed once (:func:`read_net`: edges, lanes and the projection, without
connections or junction logic), and the points are matched through a spatial index
(:mod:`.nearest`), so a city survey takes seconds.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .edges import IRI_MAX_M_PER_KM, NetworkError, edge_table_of, parse_iri
from .nearest import SegmentIndex

DEFAULT_MATCH_DISTANCE_M = 15.0
#: a gap between consecutive survey points longer than this is a break in the survey, not
#: road the points stand for [m]
SURVEY_BREAK_M = 50.0
#: a survey line is matched as points this far apart along it, each standing for its share
#: of the line's length [m]
LINE_SAMPLE_M = 5.0


@dataclass(frozen=True)
class MatchReport:
    """What mapping survey data onto a network did."""

    per_edge: pd.DataFrame  # edge_id, iri_m_per_km, n_points, weight_m
    points_total: int
    points_matched: int
    edges_without_data: list
    point_edge: tuple = ()  # the edge each point matched, None where none was near enough
    what: str = "points"  # what points_total counts: points, line pieces, segments, ways

    def summary(self) -> str:
        return (f"{self.points_matched} of {self.points_total} {self.what} matched to "
                f"{len(self.per_edge)} edges; {len(self.edges_without_data)} road edges got none")


def read_net(net_path):
    """The sumolib network at ``net_path``: edges, lanes, nodes and the projection only.

    Matching needs no connections, junction logic or signal programs; leaving them out
    makes the parse about three times faster and smaller than :func:`.edges.load_net`'s
    (1.1 s and 96 MB against 3 s and 140 MB on a 14,160-edge grid).
    """
    import sumolib
    path = Path(net_path)
    if not path.is_file():
        raise NetworkError(f"{path}: network file not found")
    try:
        return sumolib.net.readNet(str(path), withPrograms=False, withConnections=False,
                                   withFoes=False, withInternal=False)
    except Exception as exc:  # sumolib raises SAX and assorted errors on bad XML
        raise NetworkError(f"{path}: not a readable SUMO network ({type(exc).__name__}: {exc})") \
            from exc


def _road_index(net, edge_ids) -> SegmentIndex:
    """The straight pieces of the edges' shapes, in edge order then shape order."""
    starts, ends, owner = [], [], []
    for i, eid in enumerate(edge_ids):
        shape = np.asarray(net.getEdge(eid).getShape(), float)
        starts.append(shape[:-1])
        ends.append(shape[1:])
        owner.append(np.full(len(shape) - 1, i))
    return SegmentIndex(np.concatenate(starts), np.concatenate(ends), np.concatenate(owner))


def _point_weights_and_heading(points: pd.DataFrame, xy: np.ndarray):
    """Length each point stands for [m] and its unit heading, from survey order if known.

    A trip's points are ordered by ``trip_dist_m`` (file order where equal or absent); a
    point heads to the next one, the last along the step before it.  Points without a
    trip, or alone in theirs, weigh 1 and have no heading (NaN).
    """
    n = len(points)
    weight = np.ones(n)
    heading = np.full((n, 2), np.nan)
    if "trip" not in points.columns or n < 2:
        return weight, heading
    trip = pd.factorize(points["trip"])[0]  # -1 where the trip is missing
    along = (points["trip_dist_m"].to_numpy(float) if "trip_dist_m" in points.columns
             else np.arange(n, dtype=float))
    order = np.lexsort((along, trip))  # stable: file order breaks ties
    order = order[trip[order] >= 0]
    if len(order) < 2:
        return weight, heading
    t, p = trip[order], xy[order]
    same = t[1:] == t[:-1]  # step k joins sorted points k and k+1 of one trip
    step = np.diff(p, axis=0)
    gap = np.hypot(step[:, 0], step[:, 1])
    # each point stands for half the gap on either side; gaps longer than SURVEY_BREAK_M
    # are breaks in the survey
    g = np.where(same & (gap <= SURVEY_BREAK_M), gap, 0.0)
    w = np.concatenate([[0], g / 2]) + np.concatenate([g / 2, [0]])
    last, first = np.r_[~same, True], np.r_[True, ~same]
    k = np.arange(len(order))
    fwd = step[np.clip(np.where(last, k - 1, k), 0, len(step) - 1)]
    fwd[first & last] = np.nan  # alone in its trip: no heading
    norm = np.hypot(fwd[:, 0], fwd[:, 1])[:, None]
    heading[order] = np.where(norm > 0, fwd / np.maximum(norm, 1e-9), np.nan)
    weight[order] = w
    return np.where(weight > 0, weight, 1.0), heading


def checked_iri(values, where_row) -> np.ndarray:
    """IRI values [m/km] as floats, each validated as :func:`.edges.parse_iri` does;
    ``where_row(i)`` names the file and row of value ``i`` in the error."""
    raw = pd.Series(values).reset_index(drop=True)
    v = pd.to_numeric(raw, errors="coerce").to_numpy(float)
    bad = ~(np.isfinite(v) & (v >= 0) & (v <= IRI_MAX_M_PER_KM))
    if bad.any():  # the first bad value, with parse_iri's message
        i = int(bad.argmax())
        parse_iri(raw.iloc[i], where_row(i))
        # to_numeric refused what float() takes: validate one by one
        v = np.array([parse_iri(x, where_row(j)) for j, x in enumerate(raw)], float)
    return v


def _network_xy(net, net_path, points: pd.DataFrame, source: str) -> np.ndarray:
    """The points in the network's coordinates [m], from x/y or lat/lon (its projection)."""
    if {"x", "y"} <= set(points.columns):
        xy = points[["x", "y"]].to_numpy(float)
    elif {"lat", "lon"} <= set(points.columns):
        lonlat = points[["lon", "lat"]].to_numpy(float)
        xy = lonlat_to_xy(net, net_path, lonlat)
    else:
        raise NetworkError(f"{source}: need lat/lon or x/y columns; have "
                           f"{list(points.columns)}")
    bad = ~np.isfinite(xy).all(1)
    if bad.any():
        i = int(bad.argmax())
        raise NetworkError(f"{source}: row {i + 2}: coordinates {tuple(points.iloc[i][:2])} "
                           f"are not finite numbers; give every point its coordinates")
    return xy


def lonlat_to_xy(net, net_path, lonlat: np.ndarray) -> np.ndarray:
    """WGS84 (lon, lat) [deg] → the network's (x, y) [m], through its own projection."""
    if not net.hasGeoProj():
        raise NetworkError(f"{net_path}: has no geo-projection (its <location> has "
                           f"projParameter=\"!\"), so lat/lon or GIS surveys can't be placed "
                           f"on it; give x/y in the network's coordinates, or build the "
                           f"network with a projection (netconvert --proj.utm)")
    try:
        x, y = net.convertLonLat2XY(lonlat[:, 0], lonlat[:, 1])
    except RuntimeError as exc:
        raise NetworkError(f"{net_path}: {exc}") from exc
    return np.column_stack([x, y])


def _check_on_network(net, xy: np.ndarray, max_distance_m: float, source: str) -> None:
    """A survey none of whose points is near the network is in the wrong coordinates
    (a wrong CRS, lat/lon swapped, x/y of another frame): say so, rather than match none."""
    if not len(xy):
        return
    x0, y0, x1, y1 = net.getBoundary()
    m = max_distance_m
    near = ((xy[:, 0] >= x0 - m) & (xy[:, 0] <= x1 + m)
            & (xy[:, 1] >= y0 - m) & (xy[:, 1] <= y1 + m))
    if not near.any():
        lo, hi = xy.min(0), xy.max(0)
        raise NetworkError(
            f"{source}: none of its {len(xy)} points lies on the network's area "
            f"(x {x0:.0f}..{x1:.0f}, y {y0:.0f}..{y1:.0f} m; the points span x "
            f"{lo[0]:.0f}..{hi[0]:.0f}, y {lo[1]:.0f}..{hi[1]:.0f}); check the survey's "
            f"CRS (a GIS file's), that lat and lon are not swapped, or that x/y are in the "
            f"network's own coordinates")


def _per_edge(road, edge_of, iri, weight) -> pd.DataFrame:
    """The weighted mean IRI per edge [m/km], the count and the weight [m] behind it."""
    per = pd.DataFrame({"edge_id": np.asarray(road, dtype=object)[edge_of], "iri": iri,
                        "w": weight})
    per["wi"] = per["iri"] * per["w"]
    g = per.groupby("edge_id").agg(wi=("wi", "sum"), w=("w", "sum"), n=("iri", "size"))
    return pd.DataFrame({"edge_id": g.index.astype(str),
                         "iri_m_per_km": (g["wi"] / g["w"]).to_numpy(),
                         "n_points": g["n"].to_numpy(), "weight_m": g["w"].to_numpy()})


def _match(net, net_path, xy, iri, weight, heading, max_distance_m, source,
           what="points") -> MatchReport:
    """Each point onto its nearest road edge running its way, and the mean per edge."""
    _check_on_network(net, xy, max_distance_m, source)
    edges = edge_table_of(net, net_path)
    road = edges.loc[edges["road"], "edge_id"].tolist()
    index = _road_index(net, road)
    seg, _ = index.nearest(xy, heading, max_distance_m)
    ok = seg >= 0
    edge_of = np.where(ok, index.owner[np.maximum(seg, 0)], -1)
    out = _per_edge(road, edge_of[ok], iri[ok], weight[ok])
    names = np.asarray(road + [None], dtype=object)  # -1 (no match) → None
    without = sorted(set(road) - set(out["edge_id"]))
    return MatchReport(out, len(xy), int(ok.sum()), without, tuple(names[edge_of]), what)


def iri_from_points(net_path, points: pd.DataFrame,
                    max_distance_m: float = DEFAULT_MATCH_DISTANCE_M, *,
                    source: str = "points") -> MatchReport:
    """Map IRI points to the nearest edge within ``max_distance_m`` and average per edge.

    Points have ``lat``/``lon`` (WGS84, converted through the network's own projection)
    or ``x``/``y`` in network coordinates [m], and ``iri_m_per_km``.  With a ``trip``
    column (and ``trip_dist_m``) the survey order gives each point a heading, and a point
    only matches an edge running the same way (within 60°), so the two directions of a
    road are told apart; it also gives each point the length of road it stands for, the
    weight of the per-edge mean.  Without it every point weighs the same.  Ties go to the
    first edge in the network file (see :mod:`.nearest`).  ``source`` names the survey
    in errors.
    """
    if "iri_m_per_km" not in points.columns:
        raise NetworkError(f"{source}: need an 'iri_m_per_km' column; have "
                           f"{list(points.columns)}")
    net = read_net(net_path)
    xy = _network_xy(net, net_path, points, source)
    iri = checked_iri(points["iri_m_per_km"], lambda i: f"{source}: row {i + 2}")
    weight, heading = _point_weights_and_heading(points, xy)
    return _match(net, net_path, xy, iri, weight, heading, max_distance_m, source)


def _sample_line(p: np.ndarray, sample_m: float):
    """Points every ``sample_m`` or less along a polyline [m]: their positions, unit
    headings and the length each stands for; None for a line of no length."""
    step = np.diff(p, axis=0)
    piece = np.hypot(step[:, 0], step[:, 1])
    cum = np.r_[0.0, np.cumsum(piece)]
    if not cum[-1] > 0:
        return None
    n = max(1, int(np.ceil(cum[-1] / sample_m)))
    s = (np.arange(n) + 0.5) * (cum[-1] / n)
    # side="right" never picks a zero-length piece
    k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(piece) - 1)
    xy = p[k] + ((s - cum[k]) / piece[k])[:, None] * step[k]
    return xy, step[k] / piece[k][:, None], np.full(n, cum[-1] / n)


def iri_from_lines(net_path, lines, iri, max_distance_m: float = DEFAULT_MATCH_DISTANCE_M, *,
                   lonlat: bool = True, sample_m: float = LINE_SAMPLE_M,
                   source: str = "lines") -> MatchReport:
    """Map IRI measured along lines (polylines, each with one value [m/km]) onto edges.

    Each line is a (k, 2) array, WGS84 (lon, lat) [deg] if ``lonlat`` else network x/y
    [m], its vertices in the direction of travel.  A line is cut into equal pieces of at
    most ``sample_m``; each piece's midpoint is matched as a point heading along the line
    (the direction filter of :func:`iri_from_points`) and weighs its length, so an edge's
    value is the length-weighted mean of the lines along it.  ``n_points`` counts pieces.
    """
    net = read_net(net_path)
    iri = checked_iri(iri, lambda i: f"{source}: feature {i + 1}")
    xy, heading, weight, value = [], [], [], []
    for i, line in enumerate(lines):
        p = np.asarray(line, float)[:, :2]
        p = lonlat_to_xy(net, net_path, p) if lonlat else p
        if len(p) < 2 or not np.isfinite(p).all():
            raise NetworkError(f"{source}: feature {i + 1}: a line needs two or more "
                               f"vertices with finite coordinates; has {len(p)}")
        sampled = _sample_line(p, sample_m)
        if sampled is None:
            raise NetworkError(f"{source}: feature {i + 1}: the line has no length (all "
                               f"its vertices coincide); drop it or give it its vertices")
        xy.append(sampled[0])
        heading.append(sampled[1])
        weight.append(sampled[2])
        value.append(np.full(len(sampled[0]), iri[i]))
    if not xy:
        raise NetworkError(f"{source}: holds no lines")
    return _match(net, net_path, np.concatenate(xy), np.concatenate(value),
                  np.concatenate(weight), np.concatenate(heading), max_distance_m, source,
                  "line pieces")


def _range_pieces(net, where: str, edges, from_m, to_m):
    """(edge id, covered length [m]) of one segment given along a sequence of edges."""
    ids = str(edges).split() if isinstance(edges, str) else []
    if not ids:
        raise NetworkError(f"{where}: column edges is empty; give the edge ids the segment "
                           f"runs along, in driving order, separated by spaces")
    unknown = [e for e in ids if not net.hasEdge(e)]
    if unknown:
        raise NetworkError(f"{where}: column edges: edge id(s) not in the network: "
                           f"{unknown[:10]}; give the network's own (non-internal) edge ids")
    chain = [net.getEdge(e) for e in ids]
    for e1, e2 in zip(chain, chain[1:]):
        if e1.getToNode() is not e2.getFromNode():
            raise NetworkError(f"{where}: column edges: {e2.getID()!r} does not start where "
                               f"{e1.getID()!r} ends (node {e1.getToNode().getID()!r}); list "
                               f"the edges in driving order, each starting where the last ends")
    lengths = [e.getLength() for e in chain]
    start = 0.0 if np.isnan(from_m) else float(from_m)
    end = lengths[-1] if np.isnan(to_m) else float(to_m)
    for col, v, e, length in (("from_m", start, ids[0], lengths[0]),
                              ("to_m", end, ids[-1], lengths[-1])):
        if not 0 <= v <= length:
            raise NetworkError(f"{where}: column {col}: {v!r} m is outside edge {e!r} "
                               f"(0..{length:.2f} m); give a distance along that edge")
    if len(ids) == 1 and not start < end:
        raise NetworkError(f"{where}: from_m {start!r} is not before to_m {end!r} on edge "
                           f"{ids[0]!r}; the segment must run forwards along the edge")
    out = []
    for k, (eid, length) in enumerate(zip(ids, lengths)):
        lo = start if k == 0 else 0.0
        hi = end if k == len(ids) - 1 else length
        if hi > lo:
            out.append((eid, hi - lo))
    return out


def iri_from_edge_ranges(net_path, ranges: pd.DataFrame, *, source: str = "edge ranges"
                         ) -> MatchReport:
    """IRI of segments given along sequences of edges, onto those edges.

    Each row is one segment: ``edges`` (edge ids in driving order, separated by spaces,
    as a SUMO route writes them), ``from_m`` (where it starts along the first edge [m],
    empty or absent: 0), ``to_m`` (where it ends along the last edge [m], empty or
    absent: that edge's length) and ``iri_m_per_km``.  An edge's value is the mean of the
    segments over it, weighted by the length each covers; ``n_points`` counts segments.
    """
    for col in ("edges", "iri_m_per_km"):
        if col not in ranges.columns:
            raise NetworkError(f"{source}: need an {col!r} column; have {list(ranges.columns)}")
    net = read_net(net_path)
    iri = checked_iri(ranges["iri_m_per_km"], lambda i: f"{source}: line {i + 2}")
    bounds = {}
    for col in ("from_m", "to_m"):
        raw = ranges[col] if col in ranges.columns else pd.Series(np.nan, index=ranges.index)
        v = pd.to_numeric(raw, errors="coerce").to_numpy(float)
        bad = np.isnan(v) & raw.notna().to_numpy()
        if bad.any():
            i = int(bad.argmax())
            raise NetworkError(f"{source}: line {i + 2}: column {col}: {raw.iloc[i]!r} is not "
                               f"a number; give a distance along the edge [m], or leave it "
                               f"empty")
        bounds[col] = v
    ids, value, weight = [], [], []
    for i, edges in enumerate(ranges["edges"]):
        for eid, length in _range_pieces(net, f"{source}: line {i + 2}", edges,
                                         bounds["from_m"][i], bounds["to_m"][i]):
            ids.append(eid)
            value.append(iri[i])
            weight.append(length)
    edges = edge_table_of(net, net_path)
    road = edges.loc[edges["road"], "edge_id"].tolist()
    known = edges["edge_id"].tolist()
    pos = {e: i for i, e in enumerate(known)}
    out = _per_edge(known, np.array([pos[e] for e in ids], dtype=np.int64),
                    np.asarray(value, float), np.asarray(weight, float))
    return MatchReport(out, len(ranges), len(ranges), sorted(set(road) - set(out["edge_id"])),
                       what="segments")


def iri_from_ways(net_path, ways: pd.DataFrame, value_column: str | None = None) -> MatchReport:
    """Join IRI per OSM way onto the edges built from it (``origId``, or the edge id's base)."""
    if "osm_way_id" not in ways.columns:
        raise NetworkError(f"ways: need an 'osm_way_id' column; have {list(ways.columns)}")
    col = value_column or next((c for c in ("iri_m_per_km", "iri_mean") if c in ways.columns),
                               None)
    if col is None or col not in ways.columns:
        raise NetworkError(f"ways: need an 'iri_m_per_km' or 'iri_mean' column; "
                           f"have {list(ways.columns)}")
    table = dict(zip(ways["osm_way_id"].astype(str), ways[col]))
    edges = edge_table_of(read_net(net_path), net_path)
    road = edges[edges["road"]]
    hit = road[road["osm_way_id"].isin(table)]
    out = pd.DataFrame({"edge_id": hit["edge_id"].to_numpy(),
                        "iri_m_per_km": [parse_iri(table[w], f"ways: osm_way_id {w}")
                                         for w in hit["osm_way_id"]],
                        "n_points": 1, "weight_m": hit["length_m"].to_numpy()})
    used = set(hit["osm_way_id"])
    return MatchReport(out, len(ways), sum(1 for w in table if w in used),
                       sorted(set(road["edge_id"]) - set(out["edge_id"])), what="ways")
