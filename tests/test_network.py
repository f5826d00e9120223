"""IRI on networks: read, validate, apply, and from survey points, on real networks and data."""

import subprocess

import numpy as np
import pandas as pd
import pytest
from conftest import REPO, SHARED

from sumo_mobility import network
from sumo_mobility.network import NetworkError

COLOGNE = SHARED / "data" / "resco_cologne3" / "cologne3.net.xml"
BOLOGNA = SHARED / "data" / "bologna_acosta" / "acosta_buslanes.net.xml"
LIRA = SHARED / "data" / "copenhagen_lira_iri"
CORRIDOR = REPO / "networks" / "urban_corridor" / "urban_corridor.net.xml"


def _netconvert(tmp_path, nodes: str, edges: str, *extra) -> str:
    (tmp_path / "n.nod.xml").write_text(nodes)
    (tmp_path / "n.edg.xml").write_text(edges)
    out = tmp_path / "n.net.xml"
    subprocess.run([network.sumo_binary("netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(out), *extra],
                   check=True, capture_output=True)
    return out


NODES = '<nodes><node id="a" x="0" y="0"/><node id="b" x="500" y="0"/><node id="c" x="900" y="0"/></nodes>'


def _two_edges(tmp_path, iri_a, iri_b=None):
    p = (lambda v: f'<param key="iri" value="{v}"/>' if v is not None else "")
    return _netconvert(tmp_path, NODES, f'<edges><edge id="A" from="a" to="b">{p(iri_a)}</edge>'
                       f'<edge id="B" from="b" to="c">{p(iri_b)}</edge></edges>')


def test_shipped_corridor_carries_iri_in_the_stated_range():
    t = network.edge_table(CORRIDOR)
    main = t[t["edge_id"].str.match(r"^[EW]\d$")]
    assert len(main) == 12 and main["iri_m_per_km"].notna().all()
    assert 1.4 <= main["iri_m_per_km"].min() and main["iri_m_per_km"].max() <= 6.0
    assert 2000 <= main[main["edge_id"].str.startswith("E")]["length_m"].sum() <= 3000


@pytest.mark.parametrize("value, words", [("-1.5", "negative"), ("abc", "not a number"),
                                          ("nan", "finite"), ("25", "above 20")])
def test_bad_iri_on_an_edge_names_file_edge_and_value(tmp_path, value, words):
    net = _two_edges(tmp_path, "2.0", value)
    with pytest.raises(NetworkError) as err:
        network.edge_table(net)
    msg = str(err.value)
    assert str(net) in msg and "'B'" in msg and value in msg and words in msg


def test_edges_without_iri_are_listed_unless_a_default_is_set(tmp_path):
    net = _two_edges(tmp_path, "2.0", None)
    edges = network.edge_table(net)
    with pytest.raises(NetworkError, match=r"1 road edge\(s\) have no IRI.*'B'"):
        network.resolve_iri(edges, net)
    iri = network.resolve_iri(edges, net, default=3.3)
    assert iri.to_dict() == {"A": 2.0, "B": 3.3}


def test_csv_and_override_take_precedence_and_scale_applies(tmp_path):
    net = _two_edges(tmp_path, "2.0", "2.0")
    csv = tmp_path / "iri.csv"
    csv.write_text("edge_id,iri_m_per_km\nA,4.0\n")
    iri = network.resolve_iri(network.edge_table(net), net, csv=csv, override={"B": 1.0},
                              scale=1.5)
    assert iri.to_dict() == {"A": 6.0, "B": 1.5}


@pytest.mark.parametrize("text, match", [
    ("edge,iri\nA,2\n", "missing column"),
    ("edge_id,iri_m_per_km\nA,2\nB,oops\n", r"line 3, edge 'B'.*'oops'"),
    ("edge_id,iri_m_per_km\nA,2\nA,3\n", "listed twice"),
    ("edge_id,iri_m_per_km\nA,-2\n", r"line 2.*negative"),
])
def test_bad_iri_csv_names_file_line_and_value(tmp_path, text, match):
    csv = tmp_path / "bad.csv"
    csv.write_text(text)
    with pytest.raises(NetworkError, match=match) as err:
        network.read_iri_csv(csv)
    assert str(csv) in str(err.value)


def test_apply_round_trips_on_a_real_network_and_changes_nothing_else(tmp_path):
    before = network.edge_table(COLOGNE)
    rng = np.random.default_rng(3)
    iri = pd.DataFrame({"edge_id": before["edge_id"],
                        "iri_m_per_km": np.round(rng.uniform(0.8, 7.5, len(before)), 3)})
    out = network.apply_iri(COLOGNE, iri, tmp_path / "cologne_iri.net.xml")
    after = network.edge_table(out)
    assert after.set_index("edge_id")["iri_m_per_km"].to_dict() == \
        iri.set_index("edge_id")["iri_m_per_km"].to_dict()
    cols = ["edge_id", "length_m", "speed_m_s", "lanes", "road"]
    pd.testing.assert_frame_equal(before[cols].sort_values("edge_id").reset_index(drop=True),
                                  after[cols].sort_values("edge_id").reset_index(drop=True))
    count = lambda p, tag: p.read_text().count(tag)  # noqa: E731
    for tag in ("<junction ", "<connection ", "<tlLogic "):
        assert count(COLOGNE, tag) == count(out, tag), tag


def test_apply_with_unknown_edges_lists_them(tmp_path):
    iri = pd.DataFrame({"edge_id": ["nope", "also_not"], "iri_m_per_km": [2.0, 3.0]})
    with pytest.raises(NetworkError, match=r"2 edge id\(s\) not in the network.*also_not"):
        network.apply_iri(COLOGNE, iri, tmp_path / "x.net.xml")


def test_malformed_network_is_a_clear_error(tmp_path):
    bad = tmp_path / "broken.net.xml"
    bad.write_text("<net><edge id='x'><lane")
    with pytest.raises(NetworkError, match="broken.net.xml.*not a readable SUMO network"):
        network.edge_table(bad)


def _points_along(net_path, edges, per_edge, values, rng):
    """Points on edges' centre lines, as lat/lon through the network's own projection."""
    net = network.load_net(net_path)
    rows = []
    for eid in edges:
        shape = np.asarray(net.getEdge(eid).getShape())
        seg = np.cumsum(np.r_[0, np.hypot(*np.diff(shape, axis=0).T)])
        for s in np.linspace(0.1, 0.9, per_edge) * seg[-1]:
            x, y = (np.interp(s, seg, shape[:, 0]), np.interp(s, seg, shape[:, 1]))
            lon, lat = net.convertXY2LonLat(x + rng.normal(0, 2), y + rng.normal(0, 2))
            rows.append({"lat": lat, "lon": lon, "iri_m_per_km": rng.choice(values),
                         "true_edge": eid})
    return pd.DataFrame(rows)


def test_points_map_to_their_edges_on_the_real_cologne_network():
    rng = np.random.default_rng(11)
    measured = pd.read_csv(LIRA / "lira_true_iri_points.csv")["iri_m_per_km"].to_numpy()
    measured = measured[measured <= network.IRI_MAX_M_PER_KM]
    edges = network.edge_table(COLOGNE)
    long = edges[edges["length_m"] > 60]["edge_id"].tolist()[:12]
    pts = _points_along(COLOGNE, long, 5, measured, rng)
    far = pd.DataFrame([{"lat": pts["lat"].iloc[0] + 0.05, "lon": pts["lon"].iloc[0],
                         "iri_m_per_km": 2.0, "true_edge": None}])  # 5.5 km off the network
    rep = network.iri_from_points(COLOGNE, pd.concat([pts, far], ignore_index=True))
    assert rep.points_total == len(pts) + 1 and rep.points_matched <= len(pts)
    got = rep.per_edge.set_index("edge_id")
    assigned = pd.Series(rep.point_edge[:len(pts)])
    assert rep.point_edge[-1] is None
    # Points 2 m off an edge's centre line land on it or on its twin in the other direction
    # (the two share a centre line; without a survey heading either is as near), save a few
    # near junctions, where the next edge can be nearer.
    twin = pts["true_edge"].map(lambda e: e[1:] if e.startswith("-") else "-" + e)
    own = (assigned == pts["true_edge"]) | (assigned == twin)
    assert own.mean() >= 0.95
    # each edge's value is the mean of exactly the points assigned to it (equal weights)
    for eid, mean in pts.groupby(assigned)["iri_m_per_km"].mean().items():
        assert got.loc[eid, "iri_m_per_km"] == pytest.approx(mean, rel=1e-12)
    assert set(rep.edges_without_data) == set(edges[edges["road"]]["edge_id"]) - set(got.index)


def _copenhagen_route_network(tmp_path, trip="1ccf"):
    """A network along one real LiRA survey trip: one edge per OSM way it drove, origId = way."""
    pts = pd.read_csv(LIRA / "lira_true_iri_points.csv")
    t = pts[pts["trip"] == trip].sort_values("trip_dist_m").reset_index(drop=True)
    run = (t["osm_way_id"] != t["osm_way_id"].shift()).cumsum()
    nodes, edges, k = [], [], 0
    starts = t.groupby(run).head(1).index.tolist() + [len(t) - 1]
    for i, (a, b) in enumerate(zip(starts[:-1], starts[1:])):
        if b - a < 2:
            continue
        seg = t.iloc[a:b + 1]
        nodes += [f'<node id="p{a}" x="{seg.lon.iloc[0]}" y="{seg.lat.iloc[0]}"/>',
                  f'<node id="p{b}" x="{seg.lon.iloc[-1]}" y="{seg.lat.iloc[-1]}"/>']
        shape = " ".join(f"{x},{y}" for x, y in zip(seg.lon, seg.lat))
        edges.append(f'<edge id="w{k}" from="p{a}" to="p{b}" shape="{shape}">'
                     f'<param key="origId" value="{seg.osm_way_id.iloc[0]}"/></edge>')
        k += 1
    nodes = list(dict.fromkeys(nodes))
    return _netconvert(tmp_path, "<nodes>" + "".join(nodes) + "</nodes>",
                       "<edges>" + "".join(edges) + "</edges>", "--proj.utm"), t


def test_real_copenhagen_survey_points_and_ways(tmp_path):
    net, trip = _copenhagen_route_network(tmp_path)
    pts = pd.read_csv(LIRA / "lira_true_iri_points.csv")
    rep = network.iri_from_points(net, pts[pts["trip"] == "1ccf"])
    # The network was drawn through these very points: nearly all must match.
    assert rep.points_matched >= 0.95 * len(trip)
    assert rep.per_edge["iri_m_per_km"].between(0, 20).all()
    # a length-weighted mean lies within its points' range, and counts them all
    sub = pts[pts["trip"] == "1ccf"].reset_index(drop=True)
    by_edge = sub.groupby(pd.Series(rep.point_edge))["iri_m_per_km"]
    for _, row in rep.per_edge.iterrows():
        vals = by_edge.get_group(row["edge_id"])
        assert vals.min() - 1e-12 <= row["iri_m_per_km"] <= vals.max() + 1e-12
        assert row["n_points"] == len(vals)
    # ways: the per-way CSV joins through origId
    ways = pd.read_csv(LIRA / "lira_true_iri_per_osm_way.csv")
    wrep = network.iri_from_ways(net, ways)
    edges = network.edge_table(net).set_index("edge_id")
    table = dict(zip(ways["osm_way_id"].astype(str), ways["iri_mean"]))
    assert len(wrep.per_edge) > 0
    for _, row in wrep.per_edge.iterrows():
        assert row["iri_m_per_km"] == pytest.approx(table[edges.loc[row["edge_id"], "osm_way_id"]])


def test_survey_heading_keeps_the_two_directions_apart(tmp_path):
    # two edges on one centre line, opposite ways; a survey driven west→east must land on A
    net = _netconvert(tmp_path, '<nodes><node id="a" x="0" y="0"/><node id="b" x="400" y="0"/>'
                      '</nodes>', '<edges><edge id="A" from="a" to="b"/>'
                      '<edge id="R" from="b" to="a"/></edges>')
    x = np.arange(20.0, 380.0, 9.0)
    pts = pd.DataFrame({"trip": "t", "x": x, "y": 0.0, "trip_dist_m": x,
                        "iri_m_per_km": np.linspace(1.0, 3.0, x.size)})
    rep = network.iri_from_points(net, pts)
    assert rep.per_edge["edge_id"].tolist() == ["A"] and rep.edges_without_data == ["R"]
    assert rep.per_edge["iri_m_per_km"].iloc[0] == pytest.approx(2.0)
