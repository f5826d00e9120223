"""Survey matching: the spatial index against the brute force it replaced, on the real LiRA
survey (Copenhagen), and every survey format written from that survey: CSV read in chunks,
GeoJSON and GeoPackage points and lines in other CRSs, IRI in in/mi, segments along edges;
with the errors of bad input."""

import json
import math
import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from conftest import SHARED, skip_or_fail

from sumo_mobility import network
from sumo_mobility.cli import main
from sumo_mobility.network import NetworkError, survey, survey_files

LIRA_POINTS = SHARED / "data" / "copenhagen_lira_iri" / "lira_true_iri_points.csv"
IN_PER_MI = 0.0254 / 1.609344  # m/km


# --- the brute force that matched before the index (0.1), kept as the reference ------------

def _brute_segments(net, edge_ids):
    starts, ends, owner = [], [], []
    for i, eid in enumerate(edge_ids):
        shape = np.asarray(net.getEdge(eid).getShape(), float)
        starts.append(shape[:-1])
        ends.append(shape[1:])
        owner.append(np.full(len(shape) - 1, i))
    return np.concatenate(starts), np.concatenate(ends), np.concatenate(owner)


def _brute_nearest(xy, a, b, heading=None, seg_heading=None, max_angle_deg=60.0):
    """Every point against every segment, 512 points at a time."""
    d = b - a
    len2 = np.maximum((d ** 2).sum(1), 1e-12)
    best = np.full(len(xy), -1)
    best_dist = np.full(len(xy), np.inf)
    cos_max = math.cos(math.radians(max_angle_deg))
    for lo in range(0, len(xy), 512):
        p = xy[lo:lo + 512, None, :]
        t = np.clip(((p - a) * d).sum(-1) / len2, 0.0, 1.0)
        dist = np.hypot(*(a + t[..., None] * d - p).transpose(2, 0, 1))
        if heading is not None:
            h = heading[lo:lo + 512]
            agree = (h[:, None, :] * seg_heading[None]).sum(-1) >= cos_max
            dist = np.where(agree | np.isnan(h[:, :1]), dist, np.inf)
        j = dist.argmin(1)
        best[lo:lo + 512] = j
        best_dist[lo:lo + 512] = dist[np.arange(len(j)), j]
    return best, best_dist


def _brute_weights_and_heading(points, xy):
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
        g = np.where(gap <= 50.0, gap, 0.0)
        weight[idx] = np.concatenate([[0], g / 2]) + np.concatenate([g / 2, [0]])
        fwd = np.vstack([step, step[-1:]])
        norm = np.hypot(fwd[:, 0], fwd[:, 1])[:, None]
        heading[idx] = np.where(norm > 0, fwd / np.maximum(norm, 1e-9), np.nan)
    return np.where(weight > 0, weight, 1.0), heading


def _brute_force(net_path, points, max_distance_m):
    """(the edge of each point or None, per-edge table) as the matcher of 0.1 gave them."""
    net = network.load_net(net_path)
    x, y = net.convertLonLat2XY(points["lon"].to_numpy(float), points["lat"].to_numpy(float))
    xy = np.column_stack([x, y])
    edges = network.edge_table(net_path)
    road = edges[edges["road"]]["edge_id"].tolist()
    a, b, owner = _brute_segments(net, road)
    seg_dir = (b - a) / np.maximum(np.hypot(*(b - a).T), 1e-9)[:, None]
    weight, heading = _brute_weights_and_heading(points, xy)
    seg, dist = _brute_nearest(xy, a, b, heading, seg_dir)
    ok = dist <= max_distance_m
    per = pd.DataFrame({"edge_id": np.asarray(road)[owner[seg[ok]]],
                        "iri": points["iri_m_per_km"].to_numpy(float)[ok], "w": weight[ok]})
    per["wi"] = per["iri"] * per["w"]
    g = per.groupby("edge_id").agg(wi=("wi", "sum"), w=("w", "sum"), n=("iri", "size"))
    table = pd.DataFrame({"edge_id": g.index, "iri_m_per_km": (g["wi"] / g["w"]).to_numpy(),
                          "n_points": g["n"].to_numpy(), "weight_m": g["w"].to_numpy()})
    return [road[owner[j]] if m else None for j, m in zip(seg, ok)], table


# --- a network along the whole LiRA survey ---------------------------------------------------

@pytest.fixture(scope="module")
def lira(tmp_path_factory):
    """A UTM network along all three LiRA trips: per trip, one edge per run of points on one
    OSM way (its shape through those points) and its twin the other way; and the survey."""
    pts = pd.read_csv(LIRA_POINTS)
    pts = pts[pts["iri_m_per_km"] <= network.IRI_MAX_M_PER_KM].reset_index(drop=True)
    nodes, edges, runs = {}, [], []
    for trip, t in pts.groupby("trip", sort=True):
        t = t.sort_values("trip_dist_m")
        run = (t["osm_way_id"] != t["osm_way_id"].shift()).cumsum().to_numpy()
        starts = list(np.flatnonzero(np.r_[True, run[1:] != run[:-1]])) + [len(t) - 1]
        for a, b in zip(starts[:-1], starts[1:]):
            if b - a < 2:
                continue
            seg = t.iloc[a:b + 1]
            na, nb = f"{trip}_{a}", f"{trip}_{b}"
            nodes[na] = (seg.lon.iloc[0], seg.lat.iloc[0])
            nodes[nb] = (seg.lon.iloc[-1], seg.lat.iloc[-1])
            # every third survey point shapes the edge: fewer segments for the brute force
            fwd = list(zip(seg.lon, seg.lat))
            fwd = fwd[:-1:3] + fwd[-1:]
            eid = f"{trip}_w{len(runs)}"
            for e, frm, to, shape in ((eid, na, nb, fwd), ("-" + eid, nb, na, fwd[::-1])):
                edges.append(f'<edge id="{e}" from="{frm}" to="{to}" shape="'
                             + " ".join(f"{x},{y}" for x, y in shape) + '"/>')
            runs.append({"edge_id": eid, "trip": trip, "from": na, "to": nb,
                         "lon": seg.lon.to_numpy(), "lat": seg.lat.to_numpy(),
                         "iri": seg.iri_m_per_km.to_numpy()})
    d = tmp_path_factory.mktemp("lira")
    (d / "n.nod.xml").write_text("<nodes>" + "".join(
        f'<node id="{k}" x="{x}" y="{y}"/>' for k, (x, y) in nodes.items()) + "</nodes>")
    (d / "n.edg.xml").write_text("<edges>" + "".join(edges) + "</edges>")
    net = d / "lira.net.xml"
    subprocess.run([network.sumo_binary("netconvert"), "-n", str(d / "n.nod.xml"),
                    "-e", str(d / "n.edg.xml"), "--proj.utm", "--no-turnarounds", "-o",
                    str(net)], check=True, capture_output=True)
    return net, pts, runs, d


def _brute_force_case(pts):
    """Trip 1ccf, and a fifth of trip 85e7 moved 22 m north (some now off every edge): the
    brute force is points × segments, so the case is kept to a few thousand points."""
    moved = pts[pts["trip"] == "85e7"].iloc[::5].assign(trip="85e7_moved")
    moved["lat"] += 0.0002
    return pd.concat([pts[pts["trip"] == "1ccf"], moved], ignore_index=True)


@pytest.mark.parametrize("max_distance_m, with_heading",
                         [(15.0, True), (40.0, False)])
def test_index_matches_equal_the_brute_force_on_the_lira_survey(lira, max_distance_m,
                                                                with_heading):
    net, pts, _, _ = lira
    pts = _brute_force_case(pts)
    pts = pts if with_heading else pts.drop(columns=["trip"])
    want_edges, want = _brute_force(net, pts, max_distance_m)
    rep = survey.iri_from_points(net, pts, max_distance_m=max_distance_m)
    assert list(rep.point_edge) == want_edges  # point by point, the same edge (or none)
    pd.testing.assert_frame_equal(rep.per_edge, want, check_exact=True)
    # the case is not trivial: points off every edge at 15 m, and without headings some
    # points on the twin running the other way
    assigned = pd.Series(rep.point_edge).dropna()
    assert (assigned.size < len(pts)) == (max_distance_m < 20)
    assert assigned.str.startswith("-").any() == (not with_heading)


def test_heading_keeps_lira_trips_on_their_own_direction(lira):
    net, pts, _, _ = lira
    rep = survey.iri_from_points(net, pts)
    plain = survey.iri_from_points(net, pts.drop(columns=["trip"]))
    ours = pd.Series(rep.point_edge).dropna()
    # each trip drove the edges built from it forwards: none of its points on a twin
    assert not ours.str.startswith("-").any()
    assert pd.Series(plain.point_edge).dropna().str.startswith("-").any()


def test_weights_and_headings_equal_the_per_trip_loop(lira):
    net, pts, _, _ = lira
    shuffled = pts.sample(frac=1.0, random_state=3).reset_index(drop=True)
    shuffled.loc[::97, "trip"] = None  # points without a trip stand alone
    xy = np.column_stack(network.load_net(net).convertLonLat2XY(shuffled["lon"].to_numpy(),
                                                                 shuffled["lat"].to_numpy()))
    w, h = survey._point_weights_and_heading(shuffled, xy)
    w0, h0 = _brute_weights_and_heading(shuffled, xy)
    assert np.array_equal(w, w0) and np.array_equal(h, h0, equal_nan=True)


def test_a_survey_csv_is_read_in_chunks_to_the_same_match(lira, tmp_path, monkeypatch):
    net, pts, _, _ = lira
    csv = tmp_path / "survey.csv"
    pts.rename(columns={"lat": "latitude", "lon": "longitude"}).to_csv(csv, index=False)
    monkeypatch.setattr(survey_files, "CSV_CHUNK_ROWS", 1000)  # trips span the chunks
    s = survey_files.read_survey(csv)
    assert s.kind == "points" and list(s.table.columns) == [
        "lat", "lon", "trip", "trip_dist_m", "iri_m_per_km"]
    got = survey.iri_from_points(net, s.table, source=s.source)
    want = survey.iri_from_points(net, pts)
    assert got.point_edge == want.point_edge
    pd.testing.assert_frame_equal(got.per_edge, want.per_edge, check_exact=True)


# --- GIS files --------------------------------------------------------------------------------

GIS_REASON = "needs geopandas and pyogrio: pip install 'sumo-mobility[gis]'"


@pytest.fixture(scope="module")
def gpd():
    try:
        import geopandas
        import pyogrio  # noqa: F401
    except ImportError:
        skip_or_fail(GIS_REASON)
    return geopandas


def _points_frame(gpd, pts, crs):
    g = gpd.GeoDataFrame(pts[["trip", "trip_dist_m"]].copy(),
                         geometry=gpd.points_from_xy(pts["lon"], pts["lat"]), crs="EPSG:4326")
    return g.to_crs(crs)


def test_geopackage_points_in_utm_with_iri_in_in_per_mi(gpd, lira, tmp_path):
    net, pts, _, _ = lira
    g = _points_frame(gpd, pts, "EPSG:25832")  # ETRS89 / UTM 32N, Denmark's own
    g["iri_in_per_mi"] = pts["iri_m_per_km"].to_numpy() / IN_PER_MI
    g.to_file(tmp_path / "survey.gpkg", layer="lira")
    s = survey_files.read_survey(tmp_path / "survey.gpkg")
    assert s.kind == "points" and "EPSG:25832" in s.source
    got = survey.iri_from_points(net, s.table, source=s.source)
    want = survey.iri_from_points(net, pts)
    assert got.point_edge == want.point_edge
    pd.testing.assert_frame_equal(got.per_edge, want.per_edge, rtol=1e-9)


def test_geojson_points_through_the_cli(gpd, lira, tmp_path, capsys):
    net, pts, _, _ = lira
    g = _points_frame(gpd, pts, "EPSG:4326")
    g["IRI"] = pts["iri_m_per_km"].to_numpy()
    g.to_file(tmp_path / "survey.geojson")
    out = tmp_path / "out.net.xml"
    assert main(["iri", "from-points", str(net), str(tmp_path / "survey.geojson"), "-o",
                 str(out), "--iri-column", "IRI", "--iri-unit", "m/km",
                 "--csv-out", str(tmp_path / "per_edge.csv")]) == 0
    want = survey.iri_from_points(net, pts)
    assert f"{want.points_matched} of {len(pts)} points matched" in capsys.readouterr().out
    got = pd.read_csv(tmp_path / "per_edge.csv", dtype={"edge_id": str})
    pd.testing.assert_frame_equal(got, want.per_edge, rtol=1e-12)
    iri = network.edge_table(out).set_index("edge_id")["iri_m_per_km"]
    assert iri[got["edge_id"]].to_numpy() == pytest.approx(got["iri_m_per_km"], rel=1e-5)


@pytest.mark.parametrize("fmt", ["geojson", "gpkg"])
def test_survey_lines_in_web_mercator_land_on_their_edges(gpd, lira, tmp_path, fmt):
    import shapely
    net, _, runs, _ = lira
    runs = [r for r in runs if r["trip"] == "1ccf"]  # trips share roads; one trip's lines
    lines = gpd.GeoDataFrame(
        {"iri_m_per_km": [r["iri"].mean() for r in runs]},
        geometry=[shapely.LineString(np.column_stack([r["lon"], r["lat"]])) for r in runs],
        crs="EPSG:4326").to_crs("EPSG:3857")
    path = tmp_path / f"lines.{fmt}"
    lines.to_file(path)
    s = survey_files.read_survey(path)
    assert s.kind == "lines" and len(s.lines) == len(runs)
    rep = survey.iri_from_lines(net, s.lines, s.iri, source=s.source)
    got = rep.per_edge.set_index("edge_id")["iri_m_per_km"]
    # along the direction of travel only: no line lands on a twin
    assert not got.index.str.startswith("-").any()
    # an edge built along a run gets that run's mean, save pieces near its ends that land
    # on the run before or after it
    mean = [r["iri"].mean() for r in runs]
    own = pd.Series({r["edge_id"]: mean[k] for k, r in enumerate(runs)})
    near = pd.DataFrame({"lo": [min(mean[max(k - 1, 0):k + 2]) for k in range(len(runs))],
                         "hi": [max(mean[max(k - 1, 0):k + 2]) for k in range(len(runs))]},
                        index=own.index)
    mine = got[got.index.isin(own.index)]
    assert len(mine) >= 0.9 * len(runs)
    exact = np.isclose(mine, own[mine.index], rtol=1e-9, atol=0)
    between = mine.between(near.loc[mine.index, "lo"] - 1e-9, near.loc[mine.index, "hi"] + 1e-9)
    assert exact.mean() >= 0.5 and between.mean() >= 0.9, (exact.mean(), between.mean())
    # the weights are the lines' lengths in the network's metres
    sumo_net = survey.read_net(net)
    xy = [survey.lonlat_to_xy(sumo_net, net, np.column_stack([r["lon"], r["lat"]])) for r in runs]
    total = sum(np.hypot(*np.diff(p, axis=0).T).sum() for p in xy)
    assert 0.9 * total <= rep.per_edge["weight_m"].sum() <= total + 1e-6


# --- segments along edges ---------------------------------------------------------------------

def test_segments_along_edges_split_by_the_length_they_cover(lira, tmp_path, capsys):
    net, _, runs, _ = lira
    length = network.edge_table(net).set_index("edge_id")["length_m"]
    rows = []  # from the middle of each edge to the middle of the next one it leads to
    for r, nxt in zip(runs, runs[1:]):
        if r["to"] == nxt["from"]:
            rows.append({"edges": f"{r['edge_id']} {nxt['edge_id']}",
                         "from_m": length[r["edge_id"]] / 2, "to_m": length[nxt["edge_id"]] / 2,
                         "iri_in_per_mi": (r["iri"].mean() + nxt["iri"].mean()) / 2 / IN_PER_MI})
    rows.append({"edges": runs[0]["edge_id"], "from_m": None, "to_m": 10.0,
                 "iri_in_per_mi": 100.0})  # one edge, from its start
    csv = tmp_path / "ranges.csv"
    pd.DataFrame(rows).to_csv(csv, index=False)
    assert len(rows) > 20
    out = tmp_path / "out.net.xml"
    assert main(["iri", "from-points", str(net), str(csv), "-o", str(out), "--csv-out",
                 str(tmp_path / "per_edge.csv")]) == 0
    assert "segments along edges" in capsys.readouterr().out
    got = pd.read_csv(tmp_path / "per_edge.csv").set_index("edge_id")
    # expected, by hand: each half of an edge carries the segment over it
    parts = {}
    for row in rows:
        ids = row["edges"].split()
        v = row["iri_in_per_mi"] * IN_PER_MI
        if len(ids) == 1:
            parts.setdefault(ids[0], []).append((v, row["to_m"]))
        else:
            parts.setdefault(ids[0], []).append((v, length[ids[0]] - row["from_m"]))
            parts.setdefault(ids[1], []).append((v, row["to_m"]))
    assert sorted(got.index) == sorted(parts)
    for eid, p in parts.items():
        w = sum(x for _, x in p)
        assert got.loc[eid, "iri_m_per_km"] == pytest.approx(sum(v * x for v, x in p) / w,
                                                             rel=1e-12)
        assert got.loc[eid, "weight_m"] == pytest.approx(w, rel=1e-12)
        assert got.loc[eid, "n_points"] == len(p)


# --- bad input: one line naming file, line or feature, column and value ----------------------

def _cli_error(capsys, net, path, *extra):
    assert main(["iri", "from-points", str(net), str(path), "-o", str(path) + ".net.xml",
                 *extra]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1
    return err


@pytest.mark.parametrize("body, extra, said", [
    ("lat,lon,iri_m_per_km\n55.7,12.5,2.0\n55.7,12.5,abc\n", (),
     r"survey.csv: line 3, column iri_m_per_km: IRI 'abc' is not a number"),
    ("lat,lon,iri_in_per_mi\n55.7,12.5,2000\n", (),
     r"line 2, column iri_in_per_mi: IRI 2000 in/mi is 31.6 m/km, above 20"),
    ("lat,lon,IRI\n55.7,12.5,2.0\n", ("--iri-column", "IRI"),
     r"say the unit of column 'IRI' with --iri-unit"),
    ("lat,lon,roughness\n55.7,12.5,2.0\n", (), r"no IRI column \(iri_m_per_km or iri_in_per_mi\)"),
    ("lat,lon,iri_m_per_km\n55.7,,2.0\n", (), r"line 2, column lon: is empty"),
    ("lat,lon,iri_m_per_km\n12.5,55.7,2.0\n", (), r"none of its 1 points lies on the network"),
    ("edges,from_m,iri_m_per_km\nnowhere,0,2.0\n", (),
     r"line 2: column edges: edge id\(s\) not in the network: \['nowhere'\]"),
])
def test_bad_survey_csv_is_one_line_naming_it(lira, tmp_path, capsys, body, extra, said):
    net = lira[0]
    csv = tmp_path / "survey.csv"
    csv.write_text(body)
    assert re.search(said, _cli_error(capsys, net, csv, *extra))


def test_bad_edge_ranges_name_the_line_and_the_fix(lira, tmp_path, capsys):
    net, _, runs, _ = lira
    a, b = runs[0]["edge_id"], runs[5]["edge_id"]
    csv = tmp_path / "r.csv"
    csv.write_text(f"edges,from_m,to_m,iri_m_per_km\n{a},0,1e6,2.0\n")
    assert f"column to_m: 1000000.0 m is outside edge '{a}'" in _cli_error(capsys, net, csv)
    csv.write_text(f"edges,from_m,to_m,iri_m_per_km\n{a},0,5,2.0\n{a} {b},0,5,2.0\n")
    err = _cli_error(capsys, net, csv)
    assert f"line 3: column edges: '{b}' does not start where '{a}' ends" in err


def test_gis_file_without_or_with_a_bad_crs_is_an_error_naming_it(gpd, lira, tmp_path, capsys):
    net, pts, _, _ = lira
    g = _points_frame(gpd, pts.head(50), "EPSG:4326")
    g["iri_m_per_km"] = pts["iri_m_per_km"].head(50).to_numpy()
    with pytest.warns(UserWarning, match="crs"):  # geopandas warns of it too
        g.set_crs(None, allow_override=True).to_file(tmp_path / "nocrs.gpkg")
    err = _cli_error(capsys, net, tmp_path / "nocrs.gpkg")
    assert "nocrs.gpkg: layer 'nocrs' has no CRS" in err and "ogr2ogr -a_srs" in err
    g.to_file(tmp_path / "bad.geojson")
    doc = json.loads((tmp_path / "bad.geojson").read_text())
    doc["crs"] = {"type": "name", "properties": {"name": "EPSG:999999"}}
    (tmp_path / "bad.geojson").write_text(json.dumps(doc))
    assert "its CRS 'EPSG:999999'" in _cli_error(capsys, net, tmp_path / "bad.geojson")
    # lon/lat declared as UTM: the CRS is named where the points land off the network
    g.set_crs("EPSG:25832", allow_override=True).to_file(tmp_path / "wrong.gpkg")
    err = _cli_error(capsys, net, tmp_path / "wrong.gpkg")
    assert "wrong.gpkg (CRS EPSG:25832): none of its 50 points lies on the network" in err
    poly = gpd.GeoDataFrame({"iri_m_per_km": [2.0]}, geometry=[g.geometry.iloc[0].buffer(1e-4)],
                            crs="EPSG:4326")
    poly.to_file(tmp_path / "poly.geojson")
    assert "feature 1 has a Polygon" in _cli_error(capsys, net, tmp_path / "poly.geojson")


def test_a_gis_survey_without_the_extra_says_how_to_install_it(lira, tmp_path, capsys,
                                                               monkeypatch):
    (tmp_path / "s.geojson").write_text('{"type": "FeatureCollection", "features": []}')
    monkeypatch.setitem(sys.modules, "pyogrio", None)  # as if not installed
    err = _cli_error(capsys, lira[0], tmp_path / "s.geojson")
    assert "GIS surveys need geopandas and pyogrio" in err
    assert "pip install 'sumo-mobility[gis]'" in err


def test_unit_conversion_is_exact():
    assert survey_files.M_PER_KM_PER_IN_PER_MI == 0.0254 / 1.609344
    assert survey_files.M_PER_KM_PER_IN_PER_MI == pytest.approx(0.015782828282828, rel=1e-12)
    with pytest.raises(NetworkError, match="IRI unit 'mm/m' is not known"):
        survey_files.read_survey(LIRA_POINTS, iri_unit="mm/m")
