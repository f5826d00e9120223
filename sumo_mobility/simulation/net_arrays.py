"""The network of a run as arrays indexed by edge, built from one parse of its .net.xml.

The controller looks up each vehicle's edge by index every step (length, speed limit, IRI,
grade), so the edge table becomes numpy arrays once, here; the sumolib network of the same
parse stays for what needs geometry (corridor routing, Rerun).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .. import network
from ..scenario import Scenario


@dataclass
class NetArrays:
    """The network as arrays indexed by edge, built once per run."""

    edges: pd.DataFrame  #: network.edge_table's rows, in edge-index order
    index: dict[str, int]  #: edge id → edge index
    length: np.ndarray  #: per edge [m]
    speed: np.ndarray  #: per edge, its speed limit [m/s]
    iri: np.ndarray  #: per edge, the IRI the run uses [m/km]
    iri_level: np.ndarray  #: per edge, its index in the bank's IRI levels
    grade: np.ndarray  #: per edge, its mean grade (rise over length) [-]
    lane_length: dict[str, float]  #: lane id → length [m]
    lane_edge: dict[str, int]  #: lane id → its edge's index
    sumonet: object = None  #: the sumolib network (geometry for routing and logging)


def prepare(s: Scenario, net_path: Path) -> tuple[NetArrays, pd.Series]:
    """The run's network arrays and every edge's IRI [m/km] (by edge id), from one parse."""
    net = network.load_net(net_path)
    edges = network.edge_table_of(net, net_path)
    iri = scenario_iri(s, edges, net_path)
    lanes = {lane.getID(): lane.getLength() for e in net.getEdges() for lane in e.getLanes()}
    index = {e: i for i, e in enumerate(edges["edge_id"])}
    lane_edge = {lane.getID(): index[e.getID()] for e in net.getEdges() if e.getID() in index
                 for lane in e.getLanes()}
    return NetArrays(edges, index, _read_only(edges["length_m"]),
                     _read_only(edges["speed_m_s"]), _read_only(iri.loc[edges["edge_id"]]),
                     np.zeros(len(edges), np.int64), _read_only(edges["grade"]), lanes,
                     lane_edge, net), iri


def _read_only(column: pd.Series) -> np.ndarray:
    """A column as an array of its own, read-only: the same type whatever pandas' version
    hands out (a compiled stage is compiled for one)."""
    a = np.array(column, np.float64)
    a.flags.writeable = False
    return a


def scenario_iri(s: Scenario, edges: pd.DataFrame, net_path: Path) -> pd.Series:
    """Every edge's IRI for a run of ``s`` [m/km], by edge id: the scenario's ``[iri]`` keys
    over the network's own params (see ``network.resolve_iri`` for the precedence)."""
    try:
        return network.resolve_iri(edges, net_path, csv=s.iri_csv,
                                   override=dict(s.iri_override),
                                   default=s.iri_default_m_per_km, scale=s.iri_scale,
                                   uniform=s.iri_uniform_m_per_km)
    except network.NetworkError as exc:  # name the scenario whose [iri] keys these are
        raise network.NetworkError(f"{s.source}: {exc}") from None
