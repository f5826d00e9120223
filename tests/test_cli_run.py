import pandas as pd
import pytest
from conftest import REPO, SHARED

from sumo_mobility import network
from sumo_mobility.cli import main

COLOGNE = SHARED / "data" / "resco_cologne3" / "cologne3.net.xml"


@pytest.mark.sumo
def test_run_paper_1000m_prints_the_comparison_and_writes_tables(tmp_path, capsys):
    assert main(["run", str(REPO / "scenarios" / "paper_1000m.toml"), "--out", str(tmp_path),
                 "--no-progress", "--set", "sumo.step_length_s=0.5"]) == 0
    out = capsys.readouterr().out
    assert "collisions 0" in out and "1000 m times" in out and "paper_s" in out
    assert "step 0.5 s" in out
    tt = pd.read_csv(tmp_path / "travel_times.csv")
    assert len(tt) == 12
    assert (tmp_path / "corridor_summary.csv").exists() and (tmp_path / "run_stats.json").exists()


def test_run_with_a_typo_is_an_error_not_a_traceback(capsys):
    assert main(["run", str(REPO / "scenarios" / "paper_1000m.toml"),
                 "--set", "pedal.forse_N=20"]) == 2
    err = capsys.readouterr().err
    assert "pedal.forse_N" in err and "did you mean" in err and "Traceback" not in err


def test_iri_show_apply_and_from_points(tmp_path, capsys):
    assert main(["iri", "show", str(COLOGNE), "--csv"]) == 0
    shown = capsys.readouterr().out.splitlines()
    assert shown[0] == "edge_id,iri_m_per_km" and len(shown) == 49
    edges = network.edge_table(COLOGNE)
    csv = tmp_path / "iri.csv"
    pd.DataFrame({"edge_id": edges["edge_id"], "iri_m_per_km": 2.75}).to_csv(csv, index=False)
    out_net = tmp_path / "c.net.xml"
    assert main(["iri", "apply", str(COLOGNE), str(csv), "-o", str(out_net)]) == 0
    assert (network.edge_table(out_net)["iri_m_per_km"] == 2.75).all()
    # points in network x/y on two edges' centre lines
    net = network.load_net(COLOGNE)
    rows = []
    for eid in edges["edge_id"][:2]:
        (x0, y0), (x1, y1) = net.getEdge(eid).getShape()[0], net.getEdge(eid).getShape()[-1]
        rows.append({"x": (x0 + x1) / 2, "y": (y0 + y1) / 2, "iri_m_per_km": 4.5})
    pts = tmp_path / "pts.csv"
    pd.DataFrame(rows).to_csv(pts, index=False)
    out2 = tmp_path / "p.net.xml"
    assert main(["iri", "from-points", str(COLOGNE), str(pts), "-o", str(out2),
                 "--csv-out", str(tmp_path / "per_edge.csv")]) == 0
    printed = capsys.readouterr().out
    assert "2 of 2 points matched" in printed and "road edges with no data" in printed
    got = network.edge_table(out2)
    assert (got["iri_m_per_km"] == 4.5).sum() >= 1 and got["iri_m_per_km"].isna().sum() >= 40


def test_iri_apply_with_unknown_edges_lists_them(tmp_path, capsys):
    csv = tmp_path / "iri.csv"
    csv.write_text("edge_id,iri_m_per_km\nghost_edge,2.0\n")
    assert main(["iri", "apply", str(COLOGNE), str(csv), "-o", str(tmp_path / "o.net.xml")]) == 2
    assert "ghost_edge" in capsys.readouterr().err
