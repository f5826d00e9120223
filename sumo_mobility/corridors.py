"""Corridor travel times: which part of a route is a corridor, and the tables of traversals.

No SUMO here: the simulation reports edge entry and exit events; this module turns
them into ``travel_times`` (one row per vehicle and corridor) and
``corridor_summary`` (count, mean, median, 85th and 95th percentile per corridor).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

TRAVEL_TIME_COLUMNS = ["vehicle_id", "vehicle_type", "corridor", "entry_s", "exit_s",
                       "travel_time_s", "length_m", "mean_speed_m_s", "iri_mean_m_per_km",
                       "pedal_force_N"]


@dataclass(frozen=True)
class CompiledCorridor:
    name: str
    edges: tuple  # edge ids, in order
    length_m: float
    iri_mean_m_per_km: float  # length-weighted over its edges


def compile_corridor(name, edge_ids, edges: pd.DataFrame, iri: pd.Series) -> CompiledCorridor:
    table = edges.set_index("edge_id")
    unknown = [e for e in edge_ids if e not in table.index]
    if unknown:
        raise ValueError(f"corridor {name!r}: edge id(s) not in the network: {unknown}")
    lengths = table.loc[list(edge_ids), "length_m"].to_numpy(float)
    values = iri.loc[list(edge_ids)].to_numpy(float)
    return CompiledCorridor(name, tuple(edge_ids), float(lengths.sum()),
                            float((lengths * values).sum() / lengths.sum()))


def find_in_route(route: tuple, corridor_edges: tuple) -> int | None:
    """Index in ``route`` where the corridor's edges start as a contiguous run, or None."""
    n = len(corridor_edges)
    first = corridor_edges[0]
    for k, e in enumerate(route):
        if e == first and tuple(route[k:k + n]) == corridor_edges:
            return k
    return None


class TraversalLog:
    """Collects entries and exits and builds the tables at the end."""

    def __init__(self, corridors: list[CompiledCorridor]):
        self.corridors = corridors
        # (vehicle, corridor index) -> (entry_s, entry_odo, pedal held at entry [N])
        self.open: dict[tuple, tuple] = {}
        self.rows: list[tuple] = []
        self.types: dict[str, str] = {}
        self.on_exit = None  # called with (corridor, exit_s, travel_time_s)

    def enter(self, vid: str, ci: int, t: float, odo: float, vtype: str,
              pedal_N: float = float("nan")) -> None:
        self.open[(vid, ci)] = (t, odo, pedal_N)
        self.types[vid] = vtype

    def exit(self, vid: str, ci: int, t: float, odo: float) -> None:
        start = self.open.pop((vid, ci), None)
        if start is None:
            return
        c = self.corridors[ci]
        tt = t - start[0]
        self.rows.append((vid, self.types.get(vid, ""), c.name, start[0], t, tt,
                          odo - start[1], (odo - start[1]) / tt if tt > 0 else np.nan,
                          c.iri_mean_m_per_km, start[2]))
        if self.on_exit is not None:
            self.on_exit(c.name, t, tt)

    def abandon(self, vid: str) -> None:
        """A vehicle that left (arrived, teleported) with a corridor half done does not count."""
        for key in [k for k in self.open if k[0] == vid]:
            del self.open[key]

    def travel_times(self) -> pd.DataFrame:
        df = pd.DataFrame(self.rows, columns=TRAVEL_TIME_COLUMNS)
        return df.sort_values(["corridor", "entry_s", "vehicle_id"], kind="stable") \
            .reset_index(drop=True)


def summary(travel_times: pd.DataFrame, corridors: list[CompiledCorridor]) -> pd.DataFrame:
    rows = []
    for c in corridors:
        tt = travel_times.loc[travel_times["corridor"] == c.name, "travel_time_s"].to_numpy()
        sp = travel_times.loc[travel_times["corridor"] == c.name, "mean_speed_m_s"].to_numpy()
        have = tt.size > 0
        rows.append({"corridor": c.name, "count": int(tt.size), "length_m": c.length_m,
                     "iri_mean_m_per_km": c.iri_mean_m_per_km,
                     "mean_s": float(tt.mean()) if have else np.nan,
                     "median_s": float(np.median(tt)) if have else np.nan,
                     "p85_s": float(np.percentile(tt, 85)) if have else np.nan,
                     "p95_s": float(np.percentile(tt, 95)) if have else np.nan,
                     "mean_speed_m_s": float(sp.mean()) if have else np.nan})
    return pd.DataFrame(rows)
