"""Survey data onto a network: IRI points matched to the nearest edge running the same way,
or IRI per OSM way joined onto the edges built from it."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .edges import NetworkError, edge_table, load_net, parse_iri

DEFAULT_MATCH_DISTANCE_M = 15.0
#: points matched per block of the point-by-segment distance matrix: bounds its memory to
#: this many rows whatever the survey's size [-]
MATCH_BLOCK_POINTS = 512
#: a gap between consecutive survey points longer than this is a break in the survey, not
#: road the points stand for [m]
SURVEY_BREAK_M = 50.0

@dataclass(frozen=True)
class MatchReport:
    """What mapping survey data onto a network did."""

    per_edge: pd.DataFrame  # edge_id, iri_m_per_km, n_points, weight_m
    points_total: int
    points_matched: int
    edges_without_data: list
    point_edge: tuple = ()  # the edge each point matched, None where none was near enough

    def summary(self) -> str:
        return (f"{self.points_matched} of {self.points_total} points matched to "
                f"{len(self.per_edge)} edges; {len(self.edges_without_data)} road edges got none")


def _segments(net, edge_ids):
    starts, ends, owner = [], [], []
    for i, eid in enumerate(edge_ids):
        shape = np.asarray(net.getEdge(eid).getShape(), float)
        starts.append(shape[:-1])
        ends.append(shape[1:])
        owner.append(np.full(len(shape) - 1, i))
    return np.concatenate(starts), np.concatenate(ends), np.concatenate(owner)


def _nearest_segments(xy, a, b, heading=None, seg_heading=None, max_angle_deg=60.0):
    """Index of and distance to the nearest segment of each point (vectorised, chunked)."""
    d = b - a
    len2 = np.maximum((d ** 2).sum(1), 1e-12)
    best = np.full(len(xy), -1)
    best_dist = np.full(len(xy), np.inf)
    cos_max = math.cos(math.radians(max_angle_deg))
    for lo in range(0, len(xy), MATCH_BLOCK_POINTS):
        p = xy[lo:lo + MATCH_BLOCK_POINTS, None, :]
        t = np.clip(((p - a) * d).sum(-1) / len2, 0.0, 1.0)
        dist = np.hypot(*(a + t[..., None] * d - p).transpose(2, 0, 1))
        if heading is not None:
            h = heading[lo:lo + MATCH_BLOCK_POINTS]
            agree = (h[:, None, :] * seg_heading[None]).sum(-1) >= cos_max
            # points without a heading (NaN) may take any direction
            dist = np.where(agree | np.isnan(h[:, :1]), dist, np.inf)
        j = dist.argmin(1)
        best[lo:lo + MATCH_BLOCK_POINTS] = j
        best_dist[lo:lo + MATCH_BLOCK_POINTS] = dist[np.arange(len(j)), j]
    return best, best_dist


def _point_weights_and_heading(points: pd.DataFrame, xy: np.ndarray):
    """Length each point stands for [m] and its unit heading, from survey order if known."""
    n = len(points)
    weight = np.ones(n)
    heading = np.full((n, 2), np.nan)
    if "trip" not in points.columns:
        return weight, heading
    for _, idx in points.groupby("trip", sort=False).indices.items():
        idx = np.sort(idx) if "trip_dist_m" not in points.columns else \
            idx[np.argsort(points["trip_dist_m"].to_numpy()[idx], kind="stable")]
        p = xy[idx]
        if len(idx) < 2:
            continue
        step = np.diff(p, axis=0)
        gap = np.hypot(step[:, 0], step[:, 1])
        # each point stands for half the gap on either side, gaps longer than
        # SURVEY_BREAK_M are breaks in the survey
        g = np.where(gap <= SURVEY_BREAK_M, gap, 0.0)
        weight[idx] = np.concatenate([[0], g / 2]) + np.concatenate([g / 2, [0]])
        fwd = np.vstack([step, step[-1:]])
        norm = np.hypot(fwd[:, 0], fwd[:, 1])[:, None]
        heading[idx] = np.where(norm > 0, fwd / np.maximum(norm, 1e-9), np.nan)
    weight = np.where(weight > 0, weight, 1.0)
    return weight, heading


def iri_from_points(net_path, points: pd.DataFrame,
                    max_distance_m: float = DEFAULT_MATCH_DISTANCE_M) -> MatchReport:
    """Map IRI points to the nearest edge within ``max_distance_m`` and average per edge.

    Points have ``lat``/``lon`` (converted through the network's own projection) or
    ``x``/``y`` in network coordinates, and ``iri_m_per_km``.  With a ``trip`` column
    (and ``trip_dist_m``) the survey order gives each point a heading, and a point only
    matches an edge running the same way (within 60°), so the two directions of a road
    are told apart; it also gives each point the length of road it stands for, the
    weight of the per-edge mean.  Without it every point weighs the same.
    """
    if "iri_m_per_km" not in points.columns:
        raise NetworkError(f"points: need an 'iri_m_per_km' column; have {list(points.columns)}")
    net = load_net(net_path)
    if {"x", "y"} <= set(points.columns):
        xy = points[["x", "y"]].to_numpy(float)
    elif {"lat", "lon"} <= set(points.columns):
        try:
            x, y = net.convertLonLat2XY(points["lon"].to_numpy(float),
                                        points["lat"].to_numpy(float))
        except RuntimeError as exc:
            raise NetworkError(f"{net_path}: {exc}") from exc
        xy = np.column_stack([x, y])
    else:
        raise NetworkError("points: need lat/lon or x/y columns")
    iri = np.array([parse_iri(v, f"points: row {i + 2}") for i, v in
                    enumerate(points["iri_m_per_km"])])
    edges = edge_table(net_path)
    road = edges[edges["road"]]["edge_id"].tolist()
    a, b, owner = _segments(net, road)
    seg_dir = (b - a) / np.maximum(np.hypot(*(b - a).T), 1e-9)[:, None]
    weight, heading = _point_weights_and_heading(points, xy)
    seg, dist = _nearest_segments(xy, a, b, heading, seg_dir)
    ok = dist <= max_distance_m
    per = pd.DataFrame({"edge_id": np.asarray(road)[owner[seg[ok]]], "iri": iri[ok],
                        "w": weight[ok]})
    per["wi"] = per["iri"] * per["w"]
    g = per.groupby("edge_id").agg(wi=("wi", "sum"), w=("w", "sum"), n=("iri", "size"))
    out = pd.DataFrame({"edge_id": g.index, "iri_m_per_km": (g["wi"] / g["w"]).to_numpy(),
                        "n_points": g["n"].to_numpy(), "weight_m": g["w"].to_numpy()})
    without = sorted(set(road) - set(out["edge_id"]))
    assigned = tuple(road[owner[j]] if m else None for j, m in zip(seg, ok))
    return MatchReport(out.reset_index(drop=True), len(points), int(ok.sum()), without, assigned)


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
    edges = edge_table(net_path)
    road = edges[edges["road"]]
    hit = road[road["osm_way_id"].isin(table)]
    out = pd.DataFrame({"edge_id": hit["edge_id"].to_numpy(),
                        "iri_m_per_km": [parse_iri(table[w], f"ways: osm_way_id {w}")
                                         for w in hit["osm_way_id"]],
                        "n_points": 1, "weight_m": hit["length_m"].to_numpy()})
    used = set(hit["osm_way_id"])
    return MatchReport(out, len(ways), sum(1 for w in table if w in used),
                       sorted(set(road["edge_id"]) - set(out["edge_id"])))
