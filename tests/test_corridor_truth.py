"""Corridors that tell the truth, through real SUMO: departures inside, nobody routed,
traversals cut short by teleports, arrivals and the end of the run."""

import pandas as pd
import pytest
from conftest import REPO

from sumo_mobility import scenario, simulation

pytestmark = pytest.mark.sumo

NET = REPO / "networks" / "iri_test_road" / "iri_test_road.net.xml"


def _run(tmp_path, body: str, corridors, end=900.0, **sumo):
    rou = tmp_path / "r.rou.xml"
    rou.write_text(f'<routes>\n<vType id="car" vClass="passenger"/>\n'
                   f'<vType id="lorry" vClass="truck"/>\n{body}\n</routes>\n')
    raw = {"name": "truth", "sumo": {"net": str(NET), "routes": [str(rou)], "end_s": end,
                                     "seed": 1, **sumo},
           "iri": {"default_m_per_km": 1.0}, "vehicle": {"preset": "physical"},
           "corridors": corridors, "rerun": {"mode": "off"}}
    s = scenario.from_dict(raw, tmp_path, tmp_path / "s.toml")
    return simulation.run(s, tmp_path / "out")


def test_departures_inside_the_first_edge_count_flagged_and_empty_corridors_warn(tmp_path):
    body = ('<vehicle id="start" type="car" depart="0" departPos="0"><route edges="slow_test '
            'slow_exit"/></vehicle>\n'
            '<vehicle id="inside" type="car" depart="0" departPos="2000"><route '
            'edges="slow_test slow_exit"/></vehicle>\n'
            '<vehicle id="through" type="lorry" depart="0"><route edges="slow_approach slow_test '
            'slow_exit"/></vehicle>')
    r = _run(tmp_path, body, [{"name": "test", "edges": ["slow_test"]},
                              {"name": "nobody", "edges": ["hill_test"]}])
    tt = r.travel_times.set_index("vehicle_id")
    assert set(tt.index) == {"start", "inside", "through"}
    assert bool(tt.loc["inside", "departed_inside"]) and not tt.loc["start", "departed_inside"]
    assert tt.loc["inside", "length_m"] < 3100 < tt.loc["start", "length_m"]
    summ = r.corridor_summary.set_index("corridor")
    assert summ.loc["test", "routed"] == 3 and summ.loc["test", "departed_inside"] == 1
    assert summ.loc["test", "warning"] == "" or pd.isna(summ.loc["test", "warning"])
    assert summ.loc["nobody", "routed"] == 0 and "no vehicle" in summ.loc["nobody", "warning"]
    by_type = pd.read_csv(r.files["corridor_summary_by_type"])
    got = by_type.set_index(["corridor", "vehicle_class"])["count"].to_dict()
    assert got == {("test", "passenger"): 2, ("test", "truck"): 1}


def test_traversals_cut_short_are_counted_by_reason(tmp_path):
    # a broken-down lorry blocks the single lane: the cars behind it are teleported; one car
    # leaves the road before the corridor's end; one is still on it when the run ends
    body = ('<vehicle id="broken" type="lorry" depart="0"><route edges="fast_approach fast_test '
            'fast_exit"/><stop lane="fast_test_0" endPos="600" duration="2000"/></vehicle>\n'
            '<vehicle id="early" type="car" depart="0" arrivalPos="50"><route edges="slow_approach '
            'slow_test slow_exit"/></vehicle>\n'
            '<flow id="queued" type="car" begin="5" end="45" period="10" from="fast_approach" '
            'to="fast_exit"/>\n'
            '<vehicle id="late" type="car" depart="200"><route edges="slow_approach slow_test '
            'slow_exit"/></vehicle>')
    r = _run(tmp_path, body, [{"name": "fast", "edges": ["fast_test", "fast_exit"]},
                              {"name": "slow", "edges": ["slow_test", "slow_exit"]}],
             end=500.0, time_to_teleport_s=20.0)
    summ = r.corridor_summary.set_index("corridor")
    assert r.stats["teleports"] >= 1
    assert summ.loc["fast", "cut_teleport"] >= 1
    assert summ.loc["fast", "cut_end_of_run"] >= 1  # the broken-down lorry itself
    assert summ.loc["slow", "cut_arrival"] == 1 and summ.loc["slow", "cut_end_of_run"] == 1
    assert summ.loc["slow", "count"] == 0 and "none completed" in summ.loc["slow", "warning"]
