"""Corridors on a network: the edges of each, given in driving order or routed from/to."""

from __future__ import annotations

from pathlib import Path

from .edges import NetworkError


def corridor_edges(corridors, sumonet, net_path: Path, source) -> list[tuple[str, ...]]:
    """The edge ids of each corridor (objects with ``name``, ``edges``, ``from_edge`` and
    ``to_edge``): its own list, checked to be drivable in order, or SUMO's shortest path."""
    out = []
    for c in corridors:
        if c.edges:
            _check_contiguous(source, c.name, c.edges, sumonet, net_path)
            out.append(tuple(c.edges))
        else:
            out.append(_shortest(source, c, sumonet, net_path))
    return out


def _shortest(source, c, sumonet, net_path) -> tuple[str, ...]:
    for e in (c.from_edge, c.to_edge):
        if not sumonet.hasEdge(e):
            raise NetworkError(f"{source}: corridor {c.name!r}: edge {e!r} not in {net_path}")
    path, _ = sumonet.getShortestPath(sumonet.getEdge(c.from_edge), sumonet.getEdge(c.to_edge))
    if not path:
        raise NetworkError(f"{source}: corridor {c.name!r}: no route from {c.from_edge!r} to "
                           f"{c.to_edge!r}")
    return tuple(e.getID() for e in path)


def _check_contiguous(source, name: str, ids, sumonet, net_path) -> None:
    """Each edge of a corridor must lead onto the next: one a vehicle can drive in order."""
    unknown = [e for e in ids if not sumonet.hasEdge(e)]
    if unknown:
        raise NetworkError(f"{source}: corridor {name!r}: edge(s) {unknown} not in {net_path}")
    for a, b in zip(ids, ids[1:]):
        nxt = sumonet.getEdge(a).getOutgoing()
        if sumonet.getEdge(b) not in nxt:
            hint = " (listed in reverse order?)" if sumonet.getEdge(a) in \
                sumonet.getEdge(b).getOutgoing() else ""
            raise NetworkError(
                f"{source}: corridor {name!r}: edge {a!r} does not lead onto {b!r}{hint}; "
                f"list the edges in driving order, each connected to the next (edges from "
                f"{a!r}: {sorted(e.getID() for e in nxt)[:8]}), or give from/to instead")
