"""The nearest road segment of many points at once, through a spatial index (shapely's
STRtree), with the direction-of-travel filter and a deterministic tie-break.

A point's candidates are the segments the index finds within the match distance; only
those get the exact distance, so the cost grows with the points and their neighbours, not
with points × segments.  The distance, the heading test and the tie-break are the same
arithmetic as the brute-force matcher this replaced, so the two choose the same segment
for every point (``tests/test_survey.py`` checks it on the LiRA survey).

Tie-break: of the segments at the smallest distance, the first in the index's order wins:
edges in the network file's order, and each edge's segments from its start.
"""

from __future__ import annotations

import math

import numpy as np

#: points queried against the index at a time: bounds the candidate pairs held at once
#: (about 2-6 per point on a city grid at 15 m) whatever the survey's size [-]
QUERY_BLOCK_POINTS = 65_536
#: a point with a heading matches only segments running within this angle of it [deg]
MAX_HEADING_DEG = 60.0
#: the index is asked a little beyond the match distance, so that a segment GEOS puts a
#: rounding error past it is still a candidate; the exact test below decides [m]
QUERY_MARGIN_M = 1e-6


class SegmentIndex:
    """The straight pieces of edges' shapes in network coordinates [m], indexed.

    ``a`` and ``b`` are the (n, 2) start and end points, ``owner`` the (n,) position of
    each piece's edge in the caller's edge list.  Order matters: it is the tie-break.
    """

    def __init__(self, a: np.ndarray, b: np.ndarray, owner: np.ndarray):
        import shapely  # deferred: only survey matching needs it, not every run's start

        self.a, self.owner = a, owner
        self.d = b - a
        self.len2 = np.maximum((self.d ** 2).sum(1), 1e-12)
        # zero-length pieces get direction (0, 0): no heading agrees with them
        self.direction = self.d / np.maximum(np.hypot(*self.d.T), 1e-9)[:, None]
        self.tree = shapely.STRtree(shapely.linestrings(np.stack([a, b], axis=1)))

    def nearest(self, xy: np.ndarray, heading: np.ndarray | None, max_distance_m: float):
        """Index of the nearest segment within ``max_distance_m`` of each point (-1 if
        none) and its distance [m] (inf if none).

        ``heading`` is (n, 2) unit vectors, NaN where a point's direction is unknown: such
        a point may match a segment running either way.
        """
        best = np.full(len(xy), -1, dtype=np.int64)
        best_dist = np.full(len(xy), np.inf)
        for lo in range(0, len(xy), QUERY_BLOCK_POINTS):
            block = slice(lo, lo + QUERY_BLOCK_POINTS)
            h = None if heading is None else heading[block]
            seg, dist = self._nearest_block(xy[block], h, max_distance_m)
            best[block], best_dist[block] = seg, dist
        return best, best_dist

    def _nearest_block(self, xy, heading, max_distance_m):
        import shapely

        pt, seg = self.tree.query(shapely.points(xy), predicate="dwithin",
                                  distance=max_distance_m + QUERY_MARGIN_M)
        dist = self._distance(xy[pt], seg)
        keep = dist <= max_distance_m
        if heading is not None:
            h = heading[pt]
            agree = (h[:, 0] * self.direction[seg, 0] + h[:, 1] * self.direction[seg, 1]
                     >= math.cos(math.radians(MAX_HEADING_DEG)))
            keep &= agree | np.isnan(h[:, 0])
        pt, seg, dist = pt[keep], seg[keep], dist[keep]
        # per point: smallest distance first, then the lowest segment index
        order = np.lexsort((seg, dist, pt))
        pt, seg, dist = pt[order], seg[order], dist[order]
        first = np.r_[True, pt[1:] != pt[:-1]]
        best = np.full(len(xy), -1, dtype=np.int64)
        best_dist = np.full(len(xy), np.inf)
        best[pt[first]], best_dist[pt[first]] = seg[first], dist[first]
        return best, best_dist

    def _distance(self, p, seg):
        """Distance [m] from each point to its paired segment: the projection clipped to
        the segment, in the brute-force matcher's order of operations."""
        a, d = self.a[seg], self.d[seg]
        t = np.clip(((p[:, 0] - a[:, 0]) * d[:, 0] + (p[:, 1] - a[:, 1]) * d[:, 1])
                    / self.len2[seg], 0.0, 1.0)
        return np.hypot(a[:, 0] + t * d[:, 0] - p[:, 0], a[:, 1] + t * d[:, 1] - p[:, 1])
