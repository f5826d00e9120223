from pathlib import Path

import pytest
from conftest import REPO

from sumo_mobility import scenario
from sumo_mobility.scenario import ScenarioError

SHIPPED = sorted(p for p in (REPO / "scenarios").glob("*.toml")
                 if not p.name.startswith(("sweep_", "prioritize_", "programme_")))
SWEEPS = sorted((REPO / "scenarios").glob("sweep_*.toml"))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_scenarios_load(path):
    s = scenario.load(path)
    assert s.net.exists() and all(r.exists() for r in s.routes)


@pytest.mark.parametrize("path", SWEEPS, ids=lambda p: p.name)
def test_shipped_sweeps_plan_every_run(path):
    from sumo_mobility.scenario import sweep
    sw = sweep.load(path)
    assert sw.runs and not any(r.error for r in sw.runs)
    assert len({r.run_id for r in sw.runs}) == len(sw.runs)


def _write(tmp_path, text, name="s.toml"):
    p = tmp_path / name
    p.write_text(text)
    return p


BASE = f'''
[sumo]
net = "{REPO}/networks/straight_1000m/straight_1000m.net.xml"
routes = ["{REPO}/scenarios/paper_1000m.rou.xml"]
'''


@pytest.mark.parametrize("extra, words", [
    ("[sumo]\nstep_lenght_s = 1.0\n", "'sumo.step_lenght_s' (did you mean 'sumo.step_length_s'?)"),
    ("[pedals]\nmode = 'driver'\n", "unknown key 'pedals'"),
    ("[vehicle]\npreset = 'fast'\n", "unknown vehicle preset 'fast'"),
    ("[vehicle]\noverrides = { mas_kg = 1.0 }\n", "mas_kg"),
    ("[vehicle]\noverrides = { mass_kg = -5.0 }\n", "mass_kg"),
    ("[pedal]\nmode = 'floor_it'\n", "pedal.mode"),
    ("[pedal]\nforce_N = 250.0\n", "pedal.force_N must be within 0..200"),
    ("[iri]\nscale = 'big'\n", "iri.scale must be a number"),
    ("[[corridors]]\nname = 'c'\n", "needs 'edges' or both 'from' and 'to'"),
    ("[[corridors]]\nname = 'c'\nedges = ['a']\nfrm = 'x'\n", "'corridors[0].frm'"),
    ("[vehicle.types.car]\npresett = 'paper'\n",
     "'vehicle.types.car.presett' (did you mean 'vehicle.types.car.preset'?)"),
    ("[sumo]\nadditional = [3]\n", "sumo.additional[0] must be a string, got 3"),
    ("[pedal.types]\ncar = 'hard'\n", "pedal.types.car must be a number, got 'hard'"),
])
def test_scenario_errors_name_file_key_and_value(tmp_path, extra, words):
    text = BASE.replace("[sumo]\n", "[sumo]\n" + extra.split("\n", 1)[1]) \
        if extra.startswith("[sumo]") else BASE + extra
    p = _write(tmp_path, text)
    with pytest.raises(ScenarioError) as err:
        scenario.load(p)
    assert str(p) in str(err.value) and words in str(err.value)


def test_missing_files_are_named(tmp_path):
    p = _write(tmp_path, BASE.replace("paper_1000m.rou.xml", "nope.rou.xml"))
    with pytest.raises(ScenarioError, match=r"sumo\.routes.*nope\.rou\.xml"):
        scenario.load(p)


def test_paths_are_relative_to_the_scenario_file(tmp_path):
    sub = tmp_path / "deep"
    sub.mkdir()
    (sub / "r.rou.xml").write_text("<routes/>")
    p = _write(sub, BASE.split("routes")[0] + 'routes = ["r.rou.xml"]\n')
    assert scenario.load(p).routes == (sub / "r.rou.xml",)


def test_set_overrides_and_their_typos():
    path = REPO / "scenarios" / "paper_1000m.toml"
    s = scenario.load(path, scenario.parse_set(["sumo.step_length_s=0.1",
                                                "vehicle.preset=distance"]))
    assert s.step_length_s == 0.1 and s.vehicle.preset == "distance"
    with pytest.raises(ScenarioError, match="vehicle.presett"):
        scenario.load(path, scenario.parse_set(["vehicle.presett=distance"]))


def test_sumocfg_supplies_net_routes_and_additional():
    s = scenario.load(REPO / "scenarios" / "bologna_acosta.toml")
    assert s.sumocfg is not None and s.net.name == "acosta_buslanes.net.xml"
    assert {r.name for r in s.routes} == {"acosta.rou.xml", "acosta_busses.rou.xml"}
    # the config runs as it is, detectors included (their output goes to the run folder)
    assert [a.name for a in s.additional] == ["acosta_vtypes.add.xml", "acosta_detectors.add.xml",
                                              "acosta_bus_stops.add.xml", "acosta_tls.add.xml"]
    assert not s.explicit - {"end_s", "seed"}
    assert Path(s.iri_csv).name == "bologna_acosta_iri.csv"
