"""The physical mode through real SUMO: the base kept at the reference IRI, roughness slows."""

import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest
from conftest import REPO

from sumo_mobility import scenario, simulation
from sumo_mobility.model import vehicle_classes

pytestmark = pytest.mark.sumo

NET = REPO / "networks" / "iri_test_road" / "iri_test_road.net.xml"
SC = REPO / "scenarios"


def _routes(tmp_path, body: str, name="r.rou.xml"):
    path = tmp_path / name
    path.write_text(f"<routes>\n{body}\n</routes>\n")
    return path


def _flow(vtype_attrs: str, road="fast", n=10, period=60, params="") -> str:
    return (f'<vType id="v" {vtype_attrs}>{params}</vType>\n'
            f'<flow id="f" type="v" begin="0" end="{n * period}" period="{period}" '
            f'from="{road}_approach" to="{road}_exit" departSpeed="0"/>')


def _road(tmp_path, routes, *, iri=1.0, road="fast", preset="physical", sumo_args=(),
          types=None, end=1500.0, **extra):
    raw = {"name": "road", "sumo": {"net": str(NET), "routes": [str(routes)], "end_s": end,
                                    "seed": 3, "args": list(sumo_args)},
           "iri": {"override": {f"{road}_test": iri}},
           "vehicle": {"preset": preset, "types": types or {}},
           "corridors": [{"name": "test", "edges": [f"{road}_test"]}],
           "rerun": {"mode": "off"}, **extra}
    return scenario.from_dict(raw, tmp_path, tmp_path / "s.toml")


def _fcd(path):
    return [(ts.get("time"), v.get("id"), v.get("x"), v.get("speed"))
            for ts in ET.parse(path).getroot() for v in ts]


def test_at_the_reference_iri_a_vehicles_trajectory_is_plain_sumos(tmp_path):
    rou = _routes(tmp_path, _flow('vClass="passenger"', n=1))
    runs = {}
    for kind in ("plain", "physical"):
        fcd = tmp_path / f"{kind}.fcd.xml"
        s = _road(tmp_path, rou, sumo_args=["--fcd-output", str(fcd)])
        r = simulation.run(scenario.with_changes(s, controller=kind == "physical"), None)
        runs[kind] = (_fcd(fcd), r)
    plain, model = runs["plain"][0], runs["physical"][0]
    assert len(plain) > 200 and plain == model
    assert runs["physical"][1].stats["driven_by"]["physical"] == 1


def test_on_the_urban_corridor_at_the_reference_the_run_is_plain_sumos():
    s = scenario.load(SC / "urban_corridor.toml", [("iri.uniform_m_per_km", 1.0),
                                                   ("sumo.end_s", 900.0),
                                                   ("rerun.mode", "off")])
    assert s.vehicle.physical
    model = simulation.run(s, None)
    plain = simulation.run(scenario.with_changes(s, controller=False), None)
    cols = ["vehicle_id", "corridor", "entry_s", "exit_s", "travel_time_s"]
    assert len(plain.travel_times) > 50
    pd.testing.assert_frame_equal(model.travel_times[cols], plain.travel_times[cols])
    for key in ("departed", "arrived", "teleports", "collisions"):
        assert model.stats[key] == plain.stats[key]
    assert model.stats["driven_by"]["physical"] == model.stats["departed"]


def test_roughness_only_slows_and_costs_energy(tmp_path):
    rou = _routes(tmp_path, _flow('vClass="passenger"', n=8))
    speed, energy = [], []
    for iri in (1.0, 3.0, 6.0):
        r = simulation.run(_road(tmp_path, rou, iri=iri), None)
        tt = r.travel_times
        speed.append(tt["length_m"].sum() / tt["travel_time_s"].sum())
        e = r.tables["energy_by_edge"].set_index("edge_id").loc["fast_test"]
        energy.append(e["roughness_energy_MJ"])
        assert e["vehicle_km"] == pytest.approx(8 * 5.0, rel=0.01)
    assert speed[0] > speed[1] > speed[2]
    assert energy[0] == 0.0 and energy[2] > energy[1] > 0.0
    plain = simulation.run(scenario.with_changes(_road(tmp_path, rou, iri=6.0),
                                                 controller=False), None)
    tp = plain.travel_times
    assert tp["length_m"].sum() / tp["travel_time_s"].sum() >= speed[2]


def test_energy_at_a_held_speed_rises_by_the_calibrated_share(tmp_path):
    rou = _routes(tmp_path, _flow('vClass="passenger" maxSpeed="15.56" sigma="0" speedDev="0"',
                                  n=4))
    held = {"speed_drop_per_iri": 0.0, "arvmax_mm_s": 2000.0}
    per_km = []
    for iri in (1.0, 3.0):
        s = _road(tmp_path, rou, iri=iri)
        s = scenario.with_changes(s, vehicle=scenario.VehicleSpec("physical",
                                                                  tuple(held.items())))
        e = simulation.run(s, None).tables["energy_by_edge"].set_index("edge_id")
        per_km.append(e.loc["fast_test", "wheel_energy_MJ"] / e.loc["fast_test", "vehicle_km"])
    pct = 100 * (per_km[1] / per_km[0] - 1) / 2.0
    assert pct == pytest.approx(2.5, abs=0.05)


def test_the_vclass_rule_leaves_bicycles_and_trams_to_sumo(tmp_path):
    body = ('<vType id="bike" vClass="bicycle"/><vType id="car" vClass="passenger"/>\n'
            '<vType id="lorry" vClass="truck"/>\n'
            + "".join(f'<flow id="{t}" type="{t}" begin="0" end="300" period="100" '
                      f'from="slow_approach" to="slow_exit"/>\n' for t in ("bike", "car", "lorry")))
    rou = _routes(tmp_path, body)
    r = simulation.run(_road(tmp_path, rou, road="slow", end=300.0), None)
    assert r.stats["driven_by"] == {"sumo": 3, "paper": 0, "physical": 6}
    assert set(r.tables["energy_by_edge"]["vehicle_class"]) == {"car", "heavy_truck"}
    # the paper's readings follow the same rule
    r = simulation.run(_road(tmp_path, rou, road="slow", end=300.0, preset="paper"), None)
    assert r.stats["driven_by"] == {"sumo": 3, "paper": 6, "physical": 0}
    # a class named for it puts it under the mode
    s = _road(tmp_path, rou, road="slow", end=300.0,
              types={"bike": {"preset": "physical_car", "overrides": {"mass_kg": 90.0}}})
    assert simulation.run(s, None).stats["driven_by"]["physical"] == 9


def test_a_vtype_put_under_the_physical_mode_without_parameters_is_an_error(tmp_path):
    rou = _routes(tmp_path, '<vType id="bike" vClass="bicycle"/>\n<flow id="f" type="bike" '
                            'begin="0" end="100" period="50" from="slow_approach" to="slow_exit"/>')
    s = _road(tmp_path, rou, road="slow", types={"bike": {"preset": "physical"}})
    with pytest.raises(simulation.SimulationError,
                       match=r"vehicle\.types\.bike.*'bicycle'.*physical_car"):
        simulation.run(s, None)


def test_vtype_params_override_the_coefficients(tmp_path):
    energy = {}
    for mass, params in (("light", ""), ("heavy", '<param key="mass_kg" value="3000"/>')):
        rou = _routes(tmp_path, _flow('vClass="passenger"', n=3, params=params), f"{mass}.xml")
        e = simulation.run(_road(tmp_path, rou, end=900.0), None).tables["energy_by_edge"]
        energy[mass] = e["wheel_energy_MJ"].sum()
    assert energy["heavy"] > 1.3 * energy["light"]
    rou = _routes(tmp_path, _flow('vClass="passenger"', n=1,
                                  params='<param key="cda_m2" value="abc"/>'), "bad.xml")
    with pytest.raises(simulation.SimulationError, match=r"vType 'v'.*cda_m2.*'abc'"):
        simulation.run(_road(tmp_path, rou), None)


def test_a_heavy_truck_climbs_slower_than_plain_sumo_lets_it(tmp_path):
    rou = _routes(tmp_path, _flow('vClass="truck"', road="hill", n=3))
    s = _road(tmp_path, rou, road="hill", end=900.0)
    model = simulation.run(s, None)
    plain = simulation.run(scenario.with_changes(s, controller=False), None)
    assert model.travel_times["travel_time_s"].mean() > \
        1.02 * plain.travel_times["travel_time_s"].mean()
    e = model.tables["energy_by_edge"].set_index("edge_id")
    hill = e.loc["hill_test", "wheel_energy_MJ"] / e.loc["hill_test", "vehicle_km"]
    assert e.loc["hill_test", "grade"] == pytest.approx(0.05)
    truck = vehicle_classes.road_defaults("heavy_truck")
    climb = truck.mass_kg * 9.80665 * 0.05 * 1000 / 1e6  # MJ per km of the potential energy
    assert climb < hill < 1.5 * climb


def test_the_energy_table_is_written_beside_the_run(tmp_path):
    rou = _routes(tmp_path, _flow('vClass="passenger"', n=2))
    r = simulation.run(_road(tmp_path, rou, iri=3.0, end=600.0), tmp_path / "out")
    table = pd.read_csv(r.files["energy_by_edge"])
    assert list(table.columns) == ["edge_id", "vehicle_class", "iri_m_per_km", "grade",
                                   "vehicle_km", "vehicle_h", "wheel_energy_MJ",
                                   "roughness_energy_MJ", "fuel_l"]
    # the hours are the time the vehicles spent there: their mean speed is a driven one
    mean_kmh = table["vehicle_km"] / table["vehicle_h"]
    assert np.all(mean_kmh > 10) and np.all(mean_kmh < 100 * 1.25), mean_kmh
    assert np.all(table["fuel_l"] > 0) and np.all(table["roughness_energy_MJ"] >= 0)
    # fuel per 100 km of a car at these speeds is a plausible car's
    assert 3 < 100 * table["fuel_l"].sum() / table["vehicle_km"].sum() < 15
