"""Edge tracking on a network whose lanes differ in length, and the routes' shared indices.

The controller knows each vehicle's edge from its route and odometer: it asks SUMO for the
lane (``getLaneID``) only on edges whose lanes differ in length, which netconvert never
makes but a network edited by hand or by another tool can have.  A run of its own (libsumo
is one simulation per process, so these don't share the stage tests' observed run).
"""

from __future__ import annotations

import numpy as np
import pytest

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
    session.start()
    try:
        while not session.done():
            session.step()
    finally:
        session.close()
    assert np.isnan(session.net.lane_length_of_edge[session.net.index["ab"]])
    assert session.net.lane_length_of_edge[session.net.index["bc"]] == lanes_of(s.net, "bc_0")
    assert min(checked.values()) >= 5, checked


def lanes_of(net_path, lane_id: str) -> float:
    from sumo_mobility import network
    return network.load_net(net_path).getLane(lane_id).getLength()


def test_vehicles_on_one_route_share_its_edge_indices(tmp_path, monkeypatch):
    """A route's edge indices are worked out once and shared, read-only; the cache of them
    stays within its bound; a route edge the network lacks is an error naming both."""
    session = simulation.Session(_uneven_lanes_scenario(tmp_path, "physical"), None,
                                 write=False)
    session.prepare()
    ctl = session.ctl
    a = ctl._route_edges("v1", ("ab", "bc"))
    assert ctl._route_edges("v2", ("ab", "bc")) is a
    assert a.tolist() == [session.net.index["ab"], session.net.index["bc"]]
    assert not a.flags.writeable
    monkeypatch.setattr(ctl_mod, "ROUTE_CACHE_SIZE", 2)
    for route in [("ab",), ("bc",), ("ab", "bc"), ("bc",)]:
        ctl._route_edges("v", route)
        assert len(ctl._route_rows) <= 2
    with pytest.raises(simulation.SimulationError, match=r"'v9'.*'zz'.*not in the network"):
        ctl._route_edges("v9", ("ab", "zz"))
