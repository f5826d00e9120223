"""SUMO in the loop, through real libsumo: the controller, corridor times, shipped scenarios."""

import subprocess

import numpy as np
import pandas as pd
import pytest
import sumolib
from conftest import REPO

from sumo_mobility import network, scenario, simulation
from sumo_mobility.model import presets
from sumo_mobility.model.response import stepped_times
from sumo_mobility.scenario import with_changes

SC = REPO / "scenarios"
pytestmark = pytest.mark.sumo


def _run(path, out=None, **changes):
    s = scenario.load(path) if not isinstance(path, scenario.Scenario) else path
    return simulation.run(with_changes(s, **changes) if changes else s, out)


@pytest.mark.parametrize("preset", presets.names())
@pytest.mark.parametrize("dt", [1.0, 0.1])
def test_paper_1000m_through_sumo_equals_the_pure_model(preset, dt):
    s = scenario.load(SC / "paper_1000m.toml", [("vehicle.preset", preset),
                                                ("sumo.step_length_s", dt)])
    r = simulation.run(s, None)
    tt = r.travel_times
    assert len(tt) == 12 and r.stats["collisions"] == 0
    pure = stepped_times([presets.get(preset)] * 12, tt["iri_mean_m_per_km"],
                         tt["pedal_force_N"], dt)
    assert np.abs(tt["travel_time_s"].to_numpy() - pure).max() < 0.1  # the tolerance
    assert sorted(tt["pedal_force_N"].unique()) == [50, 100, 150, 200]


def _vehroute_exits(path):
    out = {}
    for v in sumolib.xml.parse(str(path), "vehicle"):
        r = v.route[0]
        if r.exitTimes:
            out[v.id] = dict(zip(r.edges.split(), map(float, r.exitTimes.split())))
    return out


@pytest.fixture(scope="module")
def corridor_without_internal_links(tmp_path_factory):
    """The shipped corridor rebuilt without junction-internal lanes: leaving the approach
    edge is then the same moment as entering the corridor, which SUMO's exit times record."""
    d = tmp_path_factory.mktemp("nointernal")
    src = REPO / "networks" / "urban_corridor"
    net = d / "corridor.net.xml"
    subprocess.run([network.sumo_binary("netconvert"), "-n", str(src / "urban_corridor.nod.xml"),
                    "-e", str(src / "urban_corridor.edg.xml"), "-o", str(net),
                    "--no-internal-links", "true", "--no-turnarounds", "true",
                    "--tls.cycle.time", "80", "--no-warnings", "true"], check=True)
    return net


@pytest.mark.parametrize("internal", [False, True])
def test_corridor_times_match_sumos_exit_times_within_one_step(tmp_path, internal,
                                                                corridor_without_internal_links):
    s = scenario.load(SC / "urban_corridor.toml")
    s = with_changes(s, end_s=1500.0, vehroute_exit_times=True,
                     net=s.net if internal else corridor_without_internal_links)
    r = simulation.run(s, tmp_path)
    exits = _vehroute_exits(tmp_path / "vehroutes.xml")
    tt = r.travel_times
    assert len(tt) > 100
    before = {"main_eastbound": "Ein", "main_westbound": "Win"}
    last = {"main_eastbound": "E5", "main_westbound": "W0"}
    n_entry = 0
    for row in tt.itertuples():
        sumo = exits[row.vehicle_id]
        assert abs(row.exit_s - sumo[last[row.corridor]]) <= s.step_length_s + 1e-9
        if not internal:
            n_entry += 1
            assert abs(row.entry_s - sumo[before[row.corridor]]) <= s.step_length_s + 1e-9
    assert internal or n_entry == len(tt)


@pytest.fixture(scope="module")
def corridor_runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("corridor")
    return {"base": _run(SC / "urban_corridor.toml", d / "base"),
            "again": _run(SC / "urban_corridor.toml", d / "again"),
            "resurfaced": _run(SC / "urban_corridor_resurfaced.toml", d / "resurfaced"),
            "plain": _run(SC / "urban_corridor.toml", d / "plain", controller=False),
            "seed7": _run(SC / "urban_corridor.toml", d / "seed7", seed=7)}


@pytest.mark.slow
def test_urban_corridor_runs_clean(corridor_runs):
    for name, r in corridor_runs.items():
        st = r.stats
        assert st["collisions"] == 0 and st["teleports"] == 0, name
        assert st["departed"] == st["arrived"] > 2000 and st["running_at_end"] == 0
        assert set(r.corridor_summary["corridor"]) == {"main_eastbound", "main_westbound"}
        assert (r.corridor_summary["count"] > 300).all()


@pytest.mark.slow
def test_same_scenario_and_seed_give_the_same_travel_times(corridor_runs):
    pd.testing.assert_frame_equal(corridor_runs["base"].travel_times,
                                  corridor_runs["again"].travel_times)
    assert not corridor_runs["base"].travel_times.equals(corridor_runs["seed7"].travel_times)


@pytest.mark.slow
def test_resurfacing_the_worst_segments_shortens_corridor_times(corridor_runs):
    base = corridor_runs["base"].corridor_summary.set_index("corridor")
    res = corridor_runs["resurfaced"].corridor_summary.set_index("corridor")
    assert (res["iri_mean_m_per_km"] < base["iri_mean_m_per_km"]).all()
    assert (res["mean_s"] < base["mean_s"]).all()


@pytest.mark.slow
def test_plain_sumo_is_one_option_away_and_differs(corridor_runs):
    plain, model = corridor_runs["plain"], corridor_runs["base"]
    assert plain.stats["commands_sent"] == 0 and model.stats["commands_sent"] > 0
    assert not np.isclose(plain.corridor_summary["mean_s"], model.corridor_summary["mean_s"]).all()


@pytest.mark.slow
def test_outputs_are_written(corridor_runs):
    r = corridor_runs["base"]
    tt = pd.read_csv(r.files["travel_times"])
    assert len(tt) == len(r.travel_times)
    assert {"vehicle_id", "corridor", "entry_s", "exit_s", "travel_time_s", "mean_speed_m_s",
            "iri_mean_m_per_km"} <= set(tt.columns)
    summ = pd.read_csv(r.files["corridor_summary"])
    assert {"count", "mean_s", "median_s", "p85_s", "p95_s"} <= set(summ.columns)
    # the summary is what the rows say
    east = tt[tt["corridor"] == "main_eastbound"]["travel_time_s"]
    row = summ.set_index("corridor").loc["main_eastbound"]
    assert row["p85_s"] == pytest.approx(np.percentile(east, 85))


def test_fleet_holds_exactly_the_running_vehicles():
    seen = []
    s = with_changes(scenario.load(SC / "urban_corridor.toml"), end_s=900.0)
    session = simulation.Session(s, None)

    def observe(t, fleet, commands):
        seen.append((len(fleet), session.lib.vehicle.getIDCount(), len(fleet.v_prev)))

    session.add_observer(observe)
    session.run_to_end()
    assert len(seen) > 800
    assert all(a == b == c for a, b, c in seen)
    assert max(a for a, _, _ in seen) > 50


ROUTES_HELD = """<routes>
  <vType id="slow" maxSpeed="5" accel="100" decel="100" sigma="0"/>
  <vType id="fast" maxSpeed="100" accel="100" decel="100" sigma="0">
    <param key="pedal_force_N" value="200"/></vType>
  <vehicle id="leader" type="slow" depart="0" departPos="60" departSpeed="5">
    <route edges="t01_run"/></vehicle>
  <vehicle id="follower" type="fast" depart="0" departPos="0" departSpeed="0">
    <route edges="t01_run t01_out"/></vehicle>
</routes>"""


def test_a_held_vehicle_follows_the_real_speed_and_does_not_jump_when_released(tmp_path):
    routes = tmp_path / "held.rou.xml"
    routes.write_text(ROUTES_HELD)
    s = with_changes(scenario.load(SC / "paper_1000m.toml"), routes=(routes,), corridors=())
    trace = []

    def observe(t, fleet, commands):
        # SUMO's speed in the step just done, and the model's speed after its own step
        if "follower" in fleet.ids:
            i = fleet.ids.index("follower")
            trace.append((fleet.v_prev[i], fleet.z[i, 4], "leader" in fleet.ids))

    r = simulation.run(s, None, observers=[observe])
    assert r.stats["collisions"] == 0
    v = np.array([t[0] for t in trace])
    behind = np.array([t[2] for t in trace])
    held = v[behind][20:]  # once it has caught up, the leader's 5 m/s holds it
    assert held.max() <= 5.0 + 1e-6
    release = int(np.flatnonzero(~behind)[0])
    # A wound-up model would be far ahead of SUMO by now (tens of m/s); this one starts
    # from the real speed and gains what one step of the paper's dynamics gives.
    assert v[release] - v[release - 1] < 3.0
    assert np.all(np.diff(v[release:release + 10]) >= -1e-9)
    assert v[release + 9] > v[release] + 5.0  # and it does accelerate away


@pytest.mark.slow
def test_bologna_runs_to_completion_without_collisions(tmp_path):
    r = _run(SC / "bologna_acosta.toml", tmp_path)
    st = r.stats
    assert st["collisions"] == 0
    assert st["departed"] > 8000 and st["steps"] >= 4400
    summ = r.corridor_summary.set_index("corridor")
    assert summ.loc["costa_eastbound", "count"] > 300 and summ.loc["costa_westbound", "count"] > 10
    # the run's network carries the IRI of the scenario's CSV
    applied = network.edge_table(tmp_path / "network_with_iri.net.xml")
    csv = pd.read_csv(SC / "bologna_acosta_iri.csv", dtype={"edge_id": str})
    assert dict(zip(applied["edge_id"], applied["iri_m_per_km"])) == \
        dict(zip(csv["edge_id"], csv["iri_m_per_km"]))


def test_a_sumo_error_is_reported_with_what_sumo_said(tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes><vehicle id="v" depart="0"><route edges="t01_run no_such_edge"/>'
                   '</vehicle></routes>')
    s = with_changes(scenario.load(SC / "paper_1000m.toml"), routes=(bad,), corridors=())
    with pytest.raises(simulation.SimulationError, match="no_such_edge"):
        simulation.run(s, None)
    # and libsumo is closed again: the next run in this process works
    assert len(_run(SC / "paper_1000m.toml").travel_times) == 12


def test_a_bad_pedal_param_names_the_vehicle_type(tmp_path):
    bad = tmp_path / "bad.rou.xml"
    bad.write_text('<routes><vType id="floored"><param key="pedal_force_N" value="900"/></vType>'
                   '<vehicle id="v" type="floored" depart="0"><route edges="t01_run"/></vehicle>'
                   '</routes>')
    s = with_changes(scenario.load(SC / "paper_1000m.toml"), routes=(bad,), corridors=())
    with pytest.raises(simulation.SimulationError, match="floored.*900"):
        simulation.run(s, None)


def test_a_corridor_with_an_unknown_edge_is_named():
    s = scenario.load(SC / "paper_1000m.toml")
    s = with_changes(s, corridors=(scenario.Corridor("bad", ("t01_run", "zz_top")),))
    with pytest.raises(ValueError, match="bad.*zz_top"):
        simulation.run(s, None)


def test_from_to_corridor_takes_the_route_between():
    s = scenario.load(SC / "urban_corridor.toml")
    s = with_changes(s, end_s=700.0, corridors=(scenario.Corridor("ft", (), "E1", "E4"),))
    r = simulation.run(s, None)
    assert len(r.travel_times) > 20
    assert r.corridor_summary["length_m"].iloc[0] == pytest.approx(
        network.edge_table(s.net).set_index("edge_id").loc[["E1", "E2", "E3", "E4"],
                                                          "length_m"].sum())


def test_without_an_output_folder_nothing_is_written_beside_the_config():
    s = with_changes(scenario.load(SC / "bologna_acosta.toml"), end_s=120.0)
    before = set(s.sumocfg.parent.iterdir())
    r = simulation.run(s, None)
    assert r.stats["departed"] > 0 and r.files == {}
    assert set(s.sumocfg.parent.iterdir()) == before  # its tripinfo and log went elsewhere


def test_a_run_parses_its_network_once_and_constructing_a_session_does_nothing(tmp_path):
    """The constructor has no side effects; start() parses the .net.xml once (sumolib)."""
    from unittest import mock
    s = with_changes(scenario.load(SC / "urban_corridor.toml"), end_s=60.0)
    out = tmp_path / "run"
    with mock.patch.object(sumolib.net, "readNet", wraps=sumolib.net.readNet) as read:
        session = simulation.Session(s, out)
        assert read.call_count == 0 and not out.exists() and not session.prepared
        session.run_to_end()
        session.result()
    assert read.call_count == 1
    assert (out / "travel_times.csv").is_file()
