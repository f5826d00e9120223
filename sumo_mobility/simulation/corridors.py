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
                       "pedal_force_N", "vehicle_class", "departed_inside"]
#: why a traversal that began did not finish: a teleport, an arrival (or a route change)
#: before the corridor's end, or the end of the run
CUT_REASONS = ("teleport", "arrival", "end_of_run")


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
    """Collects entries and exits and builds the tables at the end.

    It also counts, per corridor, the vehicles whose route runs it (``routed``) and the
    traversals that began and did not finish, by reason (``cut``), so that a corridor
    nobody drives, or one whose traversals were cut short, says so.
    """

    def __init__(self, corridors: list[CompiledCorridor]):
        self.corridors = corridors
        # (vehicle, corridor index) -> (entry_s, entry_odo, pedal at entry [N], inside)
        self.open: dict[tuple, tuple] = {}
        self.rows: list[tuple] = []
        self.types: dict[str, tuple] = {}  # vehicle -> (vType, vClass)
        self.routed = np.zeros(len(corridors), int)
        self.cut = {r: np.zeros(len(corridors), int) for r in CUT_REASONS}
        self.on_exit = None  # called with (corridor, exit_s, travel_time_s)

    def route_runs(self, ci: int) -> None:
        self.routed[ci] += 1

    def enter(self, vid: str, ci: int, t: float, odo: float, vtype: str,
              pedal_N: float = float("nan"), *, vclass: str = "",
              departed_inside: bool = False) -> None:
        self.open[(vid, ci)] = (t, odo, pedal_N, departed_inside)
        self.types[vid] = (vtype, vclass)

    def exit(self, vid: str, ci: int, t: float, odo: float) -> None:
        start = self.open.pop((vid, ci), None)
        if start is None:
            return
        c = self.corridors[ci]
        tt = t - start[0]
        vtype, vclass = self.types.get(vid, ("", ""))
        self.rows.append((vid, vtype, c.name, start[0], t, tt,
                          odo - start[1], (odo - start[1]) / tt if tt > 0 else np.nan,
                          c.iri_mean_m_per_km, start[2], vclass, start[3]))
        if self.on_exit is not None:
            self.on_exit(c.name, t, tt)

    def is_open(self, vid: str, ci: int) -> bool:
        """Whether vehicle ``vid`` is under way along corridor ``ci``."""
        return (vid, ci) in self.open

    def cut_short(self, vid: str, ci: int, reason: str) -> None:
        """Vehicle ``vid`` left corridor ``ci`` before its end (its route was replaced)."""
        if self.open.pop((vid, ci), None) is not None:
            self.cut[reason][ci] += 1

    def abandon(self, vid: str, reason: str = "arrival") -> None:
        """A vehicle that left (arrived, teleported) with a corridor half done: not a
        traversal, but counted as cut short for ``reason``."""
        # by key, not a scan of every open traversal (a city's corridors hold thousands)
        for ci in range(len(self.corridors)):
            if self.open.pop((vid, ci), None) is not None:
                self.cut[reason][ci] += 1

    def close(self) -> None:
        """The run ended: traversals still open were cut short by its end."""
        for key in list(self.open):
            self.cut["end_of_run"][key[1]] += 1
            del self.open[key]

    def travel_times(self) -> pd.DataFrame:
        df = pd.DataFrame(self.rows, columns=TRAVEL_TIME_COLUMNS)
        return df.sort_values(["corridor", "entry_s", "vehicle_id"], kind="stable") \
            .reset_index(drop=True)


def _stats(tt: np.ndarray, sp: np.ndarray) -> dict:
    have = tt.size > 0
    return {"count": int(tt.size),
            "mean_s": float(tt.mean()) if have else np.nan,
            "median_s": float(np.median(tt)) if have else np.nan,
            "p85_s": float(np.percentile(tt, 85)) if have else np.nan,
            "p95_s": float(np.percentile(tt, 95)) if have else np.nan,
            "mean_speed_m_s": float(sp.mean()) if have else np.nan}


def warning(routed: int, count: int) -> str:
    """What a corridor's numbers can't be trusted for, or ''."""
    if routed == 0:
        return "no vehicle's route runs this corridor"
    if count == 0:
        return f"{routed} vehicles were routed along it but none completed a traversal"
    return ""


def summary(travel_times: pd.DataFrame, corridors: list[CompiledCorridor],
            log: "TraversalLog | None" = None) -> pd.DataFrame:
    """Per corridor: count, mean, median, p85, p95, mean speed; with ``log``, also how
    many vehicles were routed along it, the traversals cut short by reason, and a warning
    where the corridor has nothing to say."""
    rows = []
    for ci, c in enumerate(corridors):
        mine = travel_times["corridor"] == c.name
        st = _stats(travel_times.loc[mine, "travel_time_s"].to_numpy(),
                    travel_times.loc[mine, "mean_speed_m_s"].to_numpy())
        row = {"corridor": c.name, "count": st.pop("count"), "length_m": c.length_m,
               "iri_mean_m_per_km": c.iri_mean_m_per_km, **st}
        if log is not None:
            row["routed"] = int(log.routed[ci])
            row.update({f"cut_{r}": int(log.cut[r][ci]) for r in CUT_REASONS})
            row["departed_inside"] = int(travel_times.loc[mine, "departed_inside"].sum())
            row["warning"] = warning(row["routed"], row["count"])
        rows.append(row)
    columns = ["corridor", "count", "length_m", "iri_mean_m_per_km", "mean_s", "median_s",
               "p85_s", "p95_s", "mean_speed_m_s"]
    if log is not None:
        columns += ["routed", *(f"cut_{r}" for r in CUT_REASONS), "departed_inside", "warning"]
    return pd.DataFrame(rows, columns=columns)  # the columns even without corridors


def summary_by_type(travel_times: pd.DataFrame) -> pd.DataFrame:
    """Per corridor, vehicle class and vehicle type: count, mean, median, p85, p95."""
    rows = []
    keys = ["corridor", "vehicle_class", "vehicle_type"]
    for key, g in travel_times.groupby(keys, sort=True):
        rows.append({**dict(zip(keys, key)), **_stats(g["travel_time_s"].to_numpy(),
                                                      g["mean_speed_m_s"].to_numpy())})
    return pd.DataFrame(rows, columns=keys + ["count", "mean_s", "median_s", "p85_s", "p95_s",
                                              "mean_speed_m_s"])
