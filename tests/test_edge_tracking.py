"""Edge tracking on a network whose lanes differ in length, and the routes' shared indices.

The controller knows each vehicle's edge from its route and odometer: it asks SUMO for the
lane (``getLaneID``) only on edges whose lanes differ in length, which netconvert never
makes but a network edited by hand or by another tool can have.  A run of its own (libsumo
is one simulation per process, so these don't share the stage tests' observed run).
"""

from __future__ import annotations

import os

import numpy as np
import pytest
from conftest import REPO

from sumo_mobility import simulation
from sumo_mobility.simulation import controller as ctl_mod

pytestmark = pytest.mark.sumo


UNEVEN_NODES = ('<nodes><node id="z" x="-200" y="0"/><node id="a" x="0" y="0"/>'
                '<node id="b" x="300" y="0" type="traffic_light"/><node id="c" x="600" y="0"/>'
                '</nodes>')
UNEVEN_EDGES = ('<edges><edge id="za" from="z" to="a" numLanes="2" speed="13.9"/>'
                '<edge id="ab" from="a" to="b" numLanes="2" speed="13.9"/>'
                '<edge id="bc" from="b" to="c" numLanes="2" speed="13.9"/></edges>')
#: lane ab_1 is written shorter than ab_0 (netconvert gives an edge's lanes one length; a
#: network edited by hand or by another tool may not)
SHORT_LANE_M = 250.0


def _uneven_lanes_scenario(tmp_path, preset: str):
    import re
    import subprocess

    from sumo_mobility import network
    from sumo_mobility.scenario import Scenario, VehicleSpec
    (tmp_path / "n.nod.xml").write_text(UNEVEN_NODES)
    (tmp_path / "n.edg.xml").write_text(UNEVEN_EDGES)
    net = tmp_path / "n.net.xml"
    subprocess.run([network.sumo_binary("netconvert"), "-n", str(tmp_path / "n.nod.xml"),
                    "-e", str(tmp_path / "n.edg.xml"), "-o", str(net)], check=True,
                   capture_output=True)
    text, k = re.subn(r'(<lane id="ab_1" [^>]*length=")[0-9.]+"', rf'\g<1>{SHORT_LANE_M}"',
                      net.read_text())
    assert k == 1
    net.write_text(text)
    (tmp_path / "r.rou.xml").write_text(
        '<routes><route id="r" edges="za ab bc"/><flow id="f" route="r" begin="0" end="150" '
        'period="3" departLane="random" departSpeed="max"/></routes>')
    return Scenario(name="uneven", source=None, net=net, routes=(tmp_path / "r.rou.xml",),
                    step_length_s=1.0, end_s=300.0, seed=3, iri_default_m_per_km=2.5,
                    vehicle=VehicleSpec(preset), pedal_mode="driver")


@pytest.mark.parametrize("preset", ["paper", "physical"])
def test_a_vehicle_leaves_its_edge_at_the_end_of_the_lane_it_entered_on(tmp_path, preset):
    """The odometer reading at which a vehicle leaves its edge is its entry plus the length
    of the lane it entered on: the lanes' shared length where they have one, else (ab_1,
    shorter, entered from za) that lane's own.  The fleet's count by who drives stays its
    rows'."""
    s = _uneven_lanes_scenario(tmp_path, preset)
    session = simulation.Session(s, None, write=False)
    seen: dict = {}  # vehicle -> the edge it was last seen entering
    checked = {"ab_0": 0, "ab_1": 0, "other": 0}

    def observe(t, fleet, commands):
        ctl, V, lanes = session.ctl, session.lib.vehicle, session.net.lane_length
        assert ctl.running_by_mode == np.bincount(fleet.mode, minlength=3).tolist()
        names = session.net.edges["edge_id"].to_numpy()
        for i, vid in enumerate(fleet.ids):
            edge = names[fleet.edge[i]]
            if seen.get(vid) == edge or fleet.polling[i]:
                continue
            seen[vid] = edge
            lane = V.getLaneID(vid)
            assert fleet.end_odo[i] - fleet.entry_odo[i] == pytest.approx(lanes[lane],
                                                                          abs=1e-9)
            checked[lane if edge == "ab" else "other"] += 1

    session.add_observer(observe)
    session.run_to_end()
    assert min(checked.values()) >= 5, checked


def test_vehicles_on_one_route_share_its_edge_indices(tmp_path, monkeypatch):
    """A route's edge indices are worked out once and shared, immutable (a tuple); the
    cache of them stays within its bound; a route edge the network lacks is an error
    naming both."""
    session = simulation.Session(_uneven_lanes_scenario(tmp_path, "physical"), None,
                                 write=False)
    session.prepare()
    ctl = session.ctl
    a = ctl._route_edges("v1", ("ab", "bc"))
    assert ctl._route_edges("v2", ("ab", "bc")) is a
    assert a == (session.net.index["ab"], session.net.index["bc"])
    assert isinstance(a, tuple) and ctl.routes["v2"] is a
    monkeypatch.setattr(ctl_mod, "ROUTE_CACHE_SIZE", 2)
    for route in [("ab",), ("bc",), ("ab", "bc"), ("bc",)]:
        ctl._route_edges("v", route)
        assert len(ctl._route_rows) <= 2
    with pytest.raises(simulation.SimulationError, match=r"'v9'.*'zz'.*not in the network"):
        ctl._route_edges("v9", ("ab", "zz"))


def _grid(end_s: float, *sumo_args: str):
    from sumo_mobility import scenario
    from sumo_mobility.scenario import with_changes
    s = scenario.load(REPO / "scenarios" / "synthetic_grid.toml", [])
    return with_changes(s, end_s=end_s, sumo_args=tuple(s.sumo_args) + sumo_args)


def _run_checking_edges(s, act=None) -> dict:
    """Run ``s``; after every step, each vehicle on a normal edge (past none's end) must be
    on the edge the controller tracks.  ``act(t, session)`` may change routes between steps
    as a user's TraCI code would.  Returns counts of what was checked and seen."""
    session = simulation.Session(s, None, write=False)
    seen = {"checked": 0, "routes_changed": 0}
    first_route: dict = {}

    def observe(t, fleet, commands):
        V = session.lib.vehicle
        names = session.net.edges["edge_id"].to_numpy()
        for i, vid in enumerate(fleet.ids):
            route = V.getRoute(vid)
            if first_route.setdefault(vid, route) != route:
                first_route[vid] = route
                seen["routes_changed"] += 1
            road = V.getRoadID(vid)
            if not road.startswith(":") and not fleet.polling[i]:
                assert names[fleet.edge[i]] == road, (t, vid)
                seen["checked"] += 1
        if act is not None:
            act(t, session)

    session.add_observer(observe)
    session.run_to_end()
    seen["session"] = session
    return seen


@pytest.fixture(params=["compiled", "python"])
def calls(request, monkeypatch):
    """Where the step's calls and lookups are made from: the C++ loop, or Python."""
    from sumo_mobility.simulation import sumo_calls as sc
    if request.param == "compiled":
        module, why = sc.compiled_module(pytest.importorskip("libsumo"))
        if module is None:
            assert os.environ.get("CI") != "true", f"under CI=true the loop must be built: {why}"
            pytest.skip(f"the compiled calls are not built here ({why})")
    monkeypatch.setenv(sc.ENV_VAR, request.param)
    return request.param


def test_vehicles_sumos_rerouting_device_reroutes_are_tracked_on_their_new_routes(calls):
    """SUMO's rerouting device replaces routes mid-run (and reuses their ids): each vehicle
    is still tracked on the edge SUMO has it on, and the run doesn't fail, whether the
    step's lookups are made in the C++ loop or in Python."""
    seen = _run_checking_edges(_grid(400.0, "--device.rerouting.probability", "1",
                                     "--device.rerouting.period", "20",
                                     "--device.rerouting.adaptation-steps", "10"))
    assert seen["routes_changed"] >= 20, seen
    assert seen["checked"] > 10_000
    assert seen["session"].stats.versions["controller_calls"] == calls


def test_routes_a_user_replaces_over_traci_are_followed(calls):
    """``changeTarget`` (the route keeps the edges driven) and ``setRoute`` (the route starts
    again at the current edge, its index back to 0), between steps, mid-edge."""
    done = {"target": 0, "route": 0}

    def act(t, session):
        if not 150.0 <= t < 170.0:
            return
        V, sim = session.lib.vehicle, session.lib.simulation
        edges = list(session.net.edges["edge_id"])
        for k, vid in enumerate(session.ctl.fleet.ids[:40]):
            road = V.getRoadID(vid)
            if road.startswith(":"):
                continue
            target = edges[(k * 37 + int(t)) % len(edges)]
            path = sim.findRoute(road, target).edges
            if len(path) < 3 or V.getRoute(vid)[-1] == target:
                continue
            if k % 2:
                V.changeTarget(vid, target)
                done["target"] += 1
            else:
                V.setRoute(vid, path)
                done["route"] += 1

    seen = _run_checking_edges(_grid(400.0), act)
    assert min(done.values()) >= 10, done
    assert seen["routes_changed"] >= 20, seen


def test_a_corridor_left_on_a_new_route_is_cut_short_and_one_kept_is_timed():
    """A vehicle under way along a corridor whose new route leaves it is counted as cut
    (by an arrival: it left before the corridor's end) and has no travel time; one whose
    new route goes on along it is timed as before."""
    from sumo_mobility import scenario
    from sumo_mobility.scenario import with_changes
    s = with_changes(scenario.load(REPO / "scenarios" / "urban_corridor.toml", []),
                     end_s=900.0)
    names = [c.name for c in s.corridors]
    ci = names.index("main_eastbound")
    moved = {"leave": [], "stay": []}

    def act(t, session):
        if t != 300.0:
            return
        V, trav = session.lib.vehicle, session.ctl.trav
        for vid in session.ctl.fleet.ids:
            if V.getRoadID(vid) == "E1" and trav.is_open(vid, ci):
                group = "leave" if len(moved["leave"]) <= len(moved["stay"]) else "stay"
                V.changeTarget(vid, "N3out" if group == "leave" else "Eout")
                moved[group].append(vid)

    seen = _run_checking_edges(s, act)
    assert min(len(g) for g in moved.values()) >= 2, moved
    session = seen["session"]
    tt = session.trav.travel_times()
    timed = set(tt.loc[tt["corridor"] == "main_eastbound", "vehicle_id"])
    assert not timed & set(moved["leave"])
    assert set(moved["stay"]) <= timed
    assert session.trav.cut["arrival"][ci] >= len(moved["leave"])
