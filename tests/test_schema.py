"""The one schema of scenario, sweep and study files (sumo_mobility/scenario/schema.py): the
docs and JSON Schemas made from it are fresh, the shipped files validate against them, the
loaders read exactly the keys it declares, and a typo names the key meant in every file kind.
No SUMO runs here."""

import ast
import dataclasses
import json
import math
import re
from pathlib import Path

import pytest
from conftest import REPO

from sumo_mobility.errors import SumoMobilityError
from sumo_mobility.scenario import rerun_options, schema
from sumo_mobility.scenario import scenario_file as scn
from sumo_mobility.scenario import sweep as swp
from sumo_mobility.studies import prioritize as pz
from sumo_mobility.studies import programme_study as ps

DOCS = REPO / "docs"
SC = REPO / "scenarios"
KIND_OF = {"sweep_": "sweep", "prioritize_": "prioritize", "programme_": "programme"}
BY_NAME = {k.name: k for k in schema.KINDS_OF_FILE}


def kind_of(path: Path) -> schema.FileKind:
    return BY_NAME[next((v for k, v in KIND_OF.items() if path.name.startswith(k)), "scenario")]


SHIPPED = sorted(SC.glob("*.toml"))


# -- the generated files -----------------------------------------------------------------------

def test_the_generated_docs_and_json_schemas_are_fresh():
    stale = schema.stale(DOCS)
    assert not stale, (f"{[str(p) for p in stale]} are stale: run "
                       "python -m sumo_mobility.scenario --write docs")


def test_check_exits_non_zero_when_stale_and_write_makes_them_fresh(tmp_path):
    assert schema.main(["--check", str(tmp_path)]) == 1
    assert schema.main(["--write", str(tmp_path)]) == 0
    assert schema.main(["--check", str(tmp_path)]) == 0
    ref = tmp_path / "scenario-reference.md"
    ref.write_text(ref.read_text().replace("step_length_s", "step_s"))
    assert schema.main(["--check", str(tmp_path)]) == 1


def test_the_reference_lists_every_key_with_its_unit_and_default():
    text = (DOCS / "scenario-reference.md").read_text()
    for kind in schema.KINDS_OF_FILE:
        assert f"## {kind.title}" in text
        for dotted in kind.leaves():
            if kind.field(dotted).kind in ("table", "tables"):
                continue  # a heading of its own
            assert f"`{dotted.rsplit('.', 1)[-1]}`" in text, (kind.name, dotted)
    assert "| `step_length_s` | number | s | the config's, else 1.0 | 0.001 … 10 |" in text
    assert "| `timeout_s` | number | s | `10.0` | > 0 |" in text


# -- a small validator for the subset of JSON Schema the module emits ----------------------------

KEYWORDS = {"$schema", "$id", "title", "description", "type", "enum", "minimum", "maximum",
            "exclusiveMinimum", "exclusiveMaximum", "default", "properties", "required",
            "additionalProperties", "items"}
JSON_TYPES = {"string": str, "number": (int, float), "integer": int, "boolean": bool,
              "array": list, "object": dict}


def keywords(node) -> set:
    if not isinstance(node, dict):
        return set()
    out = set(node)
    for key in ("items", "additionalProperties"):
        out |= keywords(node.get(key))
    for sub in node.get("properties", {}).values():
        out |= keywords(sub)
    return out


def errors(node: dict, value, where="") -> list:
    """Where ``value`` breaks ``node`` (only the keywords in KEYWORDS)."""
    kind = node.get("type")
    if kind and (not isinstance(value, JSON_TYPES[kind])
                 or (kind in ("number", "integer") and isinstance(value, bool))):
        return [f"{where or '<root>'}: {value!r} is not of type {kind}"]
    out = []
    if "enum" in node and value not in node["enum"]:
        out.append(f"{where}: {value!r} not in {node['enum']}")
    checks = {"minimum": lambda v, b: v >= b, "maximum": lambda v, b: v <= b,
              "exclusiveMinimum": lambda v, b: v > b, "exclusiveMaximum": lambda v, b: v < b}
    for key, ok in checks.items():
        if key in node and isinstance(value, (int, float)) and not ok(value, node[key]):
            out.append(f"{where}: {value!r} breaks {key} {node[key]}")
    if isinstance(value, dict):
        props = node.get("properties", {})
        out += [f"{where}: needs {k!r}" for k in node.get("required", []) if k not in value]
        for k, v in value.items():
            if k in props:
                out += errors(props[k], v, f"{where}.{k}".lstrip("."))
            elif node.get("additionalProperties") is False:
                out.append(f"{where}: {k!r} is not allowed")
            elif isinstance(node.get("additionalProperties"), dict):
                out += errors(node["additionalProperties"], v, f"{where}.{k}".lstrip("."))
    if isinstance(value, list) and "items" in node:
        for i, v in enumerate(value):
            out += errors(node["items"], v, f"{where}[{i}]")
    return out


def json_schema(kind: schema.FileKind) -> dict:
    return json.loads((DOCS / "schema" / f"{kind.name}.schema.json").read_text())


@pytest.mark.parametrize("kind", schema.KINDS_OF_FILE, ids=lambda k: k.name)
def test_each_json_schema_uses_only_the_keywords_checked_here(kind):
    s = json_schema(kind)
    assert s["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert keywords(s) <= KEYWORDS, keywords(s) - KEYWORDS
    assert s["additionalProperties"] is False  # every file kind forbids other top-level keys
    try:
        import jsonschema  # only where it is installed: no new dependency
    except ImportError:
        return
    jsonschema.Draft202012Validator.check_schema(s)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_every_shipped_file_validates_against_its_json_schema_and_the_schema(path):
    raw = scn.read_toml(path)
    kind = kind_of(path)
    assert errors(json_schema(kind), raw) == []
    kind.validate(raw, path)  # and the loaders' own key/type layer
    try:
        import jsonschema  # a second opinion where it is installed
    except ImportError:
        return
    jsonschema.validate(raw, json_schema(kind))


def test_the_json_schema_validator_here_is_not_vacuous():
    s = json_schema(schema.SCENARIO)
    bad = {"sumo": {"step_lenght_s": 1.0, "seed": 1.5}, "pedal": {"mode": "floor_it"},
           "rerun": {"every_n_steps": 0}, "corridors": [{"name": "c", "frm": "x"}],
           "vehicle": {"types": {"car": {"preset": 3}}}}
    said = "\n".join(errors(s, bad))
    for word in ("'step_lenght_s' is not allowed", "sumo.seed", "floor_it", "every_n_steps",
                 "'frm' is not allowed", "vehicle.types.car.preset"):
        assert word in said, (word, said)


# -- the loaders read what the schema declares, and nothing else --------------------------------

#: the keys each loader accepted before the schema (the hand-written tables it replaced):
#: accepted files stay accepted, rejected ones rejected
BEFORE = {
    "scenario": {"name": str, "corridors": list,
                 "sumo": {"config": str, "net": str, "routes": list, "additional": list,
                          "step_length_s": float, "begin_s": float, "end_s": float, "seed": int,
                          "time_to_teleport_s": float, "demand_scale": float, "args": list},
                 "iri": {"csv": str, "default_m_per_km": float, "scale": float, "override": dict,
                         "uniform_m_per_km": float, "reference_m_per_km": float},
                 "vehicle": {"preset": str, "overrides": dict, "types": dict, "classes": dict},
                 "pedal": {"mode": str, "force_N": float, "types": dict,
                           "driver_gain_N_per_m_s": float, "max_N": float},
                 "controller": {"enabled": bool},
                 "output": {"dir": str, "vehroute_exit_times": bool, "compare_paper": bool,
                            "trips": bool},
                 "rerun": {"mode": str, "address": str, "every_n_steps": int,
                           "series_vehicles": int, "timeout_s": float, "on_unreachable": str}},
    "corridors": {"name", "edges", "from", "to"}, "vehicle.types.*": {"preset", "overrides"},
    "sweep": {"name", "base", "set", "grid", "variants", "batch"},
    "variants": {"name", "scenario", "set"}, "sweep batch": {"timeout_s", "stall_s"},
    "prioritize": {"name", "base", "seeds", "set", "period", "money", "fuel", "budget",
                   "min_bcr", "only_significant", "treatments", "batch"},
    "period": {"hours", "per_year"},
    "money": {"currency", "value_of_time_per_vehicle_h", "value_of_time_per_vehicle_h_by_type",
              "fuel_price_per_l", "discount_rate", "service_life_years"},
    "fuel": {"nchrp720_adjustment", "percent_per_m_per_km", "percent_per_m_per_km_by_type",
             "reference_iri_m_per_km"},
    "treatments": {"name", "edges", "corridor", "street", "iri_after_m_per_km", "cost",
                   "service_life_years"},
    "programme": {"name", "base", "set", "seeds", "levels", "period_yr", "discount_rate",
                  "traffic_growth_per_yr", "carry_over", "budget_per_yr", "budgets",
                  "max_poor_share", "min_bcr", "max_works", "check_years", "periods_per_year",
                  "routine_cost_per_lane_km_yr", "deterioration", "money", "treatments",
                  "sections", "sections_from", "conflicts", "routine_cost"},
    "programme treatments": {"name", "unit_cost_per_m2", "iri_after_m_per_km",
                             "service_life_yr", "window"},
    "sections": {"name", "edges", "width_m", "windows", "strategies"},
    "programme money": {"currency", "value_of_time_scale", "fuel_price_per_l"},
}


def names(kind: schema.FileKind, dotted: str = "") -> set:
    f = kind.field(dotted) if dotted else kind.root
    return {x.name for x in f.fields}


def test_the_schema_holds_exactly_the_keys_the_loaders_accepted_before():
    assert scn.SCHEMA == BEFORE["scenario"]
    assert names(schema.SCENARIO, "corridors") == BEFORE["corridors"]
    assert names(schema.SCENARIO, "vehicle.types.*") == BEFORE["vehicle.types.*"]
    assert names(schema.SWEEP) == BEFORE["sweep"] == set(swp.SWEEP_KEYS)
    assert names(schema.SWEEP, "variants") == BEFORE["variants"] == set(swp.VARIANT_KEYS)
    assert names(schema.SWEEP, "batch") == BEFORE["sweep batch"] == set(swp.BATCH_KEYS)
    assert names(schema.PRIORITIZE) == BEFORE["prioritize"] == pz.KEYS
    for table, const in (("period", pz.PERIOD_KEYS), ("money", pz.MONEY_KEYS),
                         ("fuel", pz.FUEL_KEYS), ("treatments", pz.TREATMENT_KEYS)):
        assert names(schema.PRIORITIZE, table) == BEFORE[table] == const
    assert names(schema.PROGRAMME) == BEFORE["programme"] == ps.KEYS
    assert names(schema.PROGRAMME, "treatments") == BEFORE["programme treatments"] \
        == ps.TREATMENT_KEYS
    assert names(schema.PROGRAMME, "sections") == BEFORE["sections"] == ps.SECTION_KEYS
    assert names(schema.PROGRAMME, "money") == BEFORE["programme money"] == ps.MONEY_KEYS


def string_constants(path: Path) -> set:
    return {n.value for n in ast.walk(ast.parse(path.read_text()))
            if isinstance(n, ast.Constant) and isinstance(n.value, str)}


PKG = REPO / "sumo_mobility"
LOADERS = {"scenario": [PKG / "scenario" / "scenario_file.py"],
           "sweep": [PKG / "scenario" / "sweep.py"],
           "prioritize": [PKG / "studies" / "prioritize.py"],
           "programme": [PKG / "studies" / "programme_study.py"]}


@pytest.mark.parametrize("kind", schema.KINDS_OF_FILE, ids=lambda k: k.name)
def test_every_key_the_schema_declares_is_read_by_its_loader(kind):
    """A key in the schema (and so in the docs) that its loader never names is not read."""
    said = set().union(*(string_constants(p) for p in LOADERS[kind.name]))
    rerun = {f.name for f in dataclasses.fields(rerun_options.RerunOptions)}
    unread = [d for d in kind.leaves() if d.rsplit(".", 1)[-1] not in said
              and not (kind is schema.SCENARIO and d.startswith("rerun.")
                       and d.split(".")[1] in rerun)]
    assert not unread, f"{kind.name}: declared but never read: {unread}"


def test_the_documented_defaults_are_the_code_s(tmp_path):
    p = tmp_path / "s.toml"
    p.write_text(f'[sumo]\nnet = "{REPO}/networks/straight_1000m/straight_1000m.net.xml"\n'
                 f'routes = ["{REPO}/scenarios/paper_1000m.rou.xml"]\n')
    s = scn.load(p)
    d = schema.SCENARIO.default
    assert (s.iri_scale, s.iri_reference_m_per_km) == (d("iri.scale"), d("iri.reference_m_per_km"))
    assert (s.vehicle.preset, s.pedal_mode, s.pedal_force_N, s.driver_gain_N_per_m_s,
            s.pedal_max_N) == (d("vehicle.preset"), d("pedal.mode"), d("pedal.force_N"),
                               d("pedal.driver_gain_N_per_m_s"), d("pedal.max_N"))
    assert s.controller == d("controller.enabled") and s.sumo_args == tuple(d("sumo.args"))
    assert (s.vehroute_exit_times, s.compare_paper, s.trips) == (
        d("output.vehroute_exit_times"), d("output.compare_paper"), d("output.trips"))
    assert dataclasses.asdict(s.rerun) == {k: d(f"rerun.{k}") if k != "address" else None
                                           for k in dataclasses.asdict(s.rerun)}
    assert s.step_length_s == 1.0 and s.time_to_teleport_s == 300.0 and s.demand_scale == 1.0
    assert schema.SWEEP.default("batch.stall_s") == swp.STALL_S
    money, fuel, p_ = pz.Money(), pz.FuelAdjustment(), schema.PRIORITIZE.default
    assert (money.currency, money.value_of_time_per_vehicle_h, money.discount_rate,
            money.service_life_years) == (p_("money.currency"),
                                          p_("money.value_of_time_per_vehicle_h"),
                                          p_("money.discount_rate"),
                                          p_("money.service_life_years"))
    assert (fuel.enabled, fuel.percent_per_m_per_km, fuel.reference_iri_m_per_km) == (
        p_("fuel.nchrp720_adjustment"), p_("fuel.percent_per_m_per_km"),
        p_("fuel.reference_iri_m_per_km"))
    from sumo_mobility.maintenance.road_user_cost import UnitCosts
    from sumo_mobility.studies.cost_runs import DEFAULT_LEVELS
    g = schema.PROGRAMME.default
    assert g("deterioration.rate_per_yr") == ps.FLEXIBLE_RATE_PER_YR
    assert tuple(g("levels")) == DEFAULT_LEVELS
    assert (g("money.currency"), g("money.fuel_price_per_l")) == (UnitCosts().currency,
                                                                  UnitCosts().fuel_price_per_l)


# -- one error style, the likely key named in every file kind -----------------------------------

SCENARIO_TEXT = f'''
[sumo]
net = "{REPO}/networks/straight_1000m/straight_1000m.net.xml"
routes = ["{REPO}/scenarios/paper_1000m.rou.xml"]
'''
SWEEP_TEXT = f'base = "{SC / "paper_track.toml"}"\n'
STUDY_TEXT = (SC / "prioritize_urban_corridor.toml").read_text().replace(
    'base = "urban_corridor.toml"', f'base = "{SC / "urban_corridor.toml"}"')
PROGRAMME_TEXT = (SC / "programme_urban_corridor.toml").read_text().replace(
    'base = "urban_corridor.toml"', f'base = "{SC / "urban_corridor.toml"}"').replace(
    'sections_from = "prioritize_urban_corridor.toml"',
    f'sections_from = "{SC / "prioritize_urban_corridor.toml"}"')


def _sweep_load(p):
    return swp.load(p)


@pytest.mark.parametrize("load, text, old, new, said", [
    (scn.load, SCENARIO_TEXT, "[sumo]\n", "[sumo]\nsed = 3\n",
     "unknown key 'sumo.sed' (did you mean 'sumo.seed'?)"),
    (scn.load, SCENARIO_TEXT, "[sumo]\n", "nmae = 'x'\n[sumo]\n",
     "unknown key 'nmae' (did you mean 'name'?)"),
    (scn.load, SCENARIO_TEXT + "[vehicle.types.car]\npresett = 'paper'\n", "", "",
     "unknown key 'vehicle.types.car.presett' (did you mean 'vehicle.types.car.preset'?)"),
    (_sweep_load, SWEEP_TEXT, "base", "bsae", "unknown key 'bsae' (did you mean 'base'?)"),
    (_sweep_load, SWEEP_TEXT + "[batch]\ntimeuot_s = 60\n", "", "",
     "unknown key 'batch.timeuot_s' (did you mean 'batch.timeout_s'?)"),
    (_sweep_load, SWEEP_TEXT + "[[variants]]\nnmae = 'a'\n", "", "",
     "unknown key 'variants[0].nmae' (did you mean 'variants[0].name'?)"),
    (pz.load, STUDY_TEXT, "budget =", "budgte =",
     "unknown key 'budgte' (did you mean 'budget'?)"),
    (pz.load, STUDY_TEXT, "currency =", "curency =",
     "unknown key 'money.curency' (did you mean 'money.currency'?)"),
    (pz.load, STUDY_TEXT, "cost = 90000.0", "cots = 90000.0",
     "unknown key \"treatments[4] 'Main St block 4, thin overlay'.cots\" (did you mean "
     "\"treatments[4] 'Main St block 4, thin overlay'.cost\"?)"),
    (ps.load, PROGRAMME_TEXT, "period_yr =", "period_years =",
     "unknown key 'period_years' (did you mean 'period_yr'?)"),
    (ps.load, PROGRAMME_TEXT, "value_of_time_scale", "value_of_time_scal",
     "unknown key 'money.value_of_time_scal' (did you mean 'money.value_of_time_scale'?)"),
], ids=["scenario", "scenario top", "scenario type", "sweep", "sweep batch", "sweep variant",
        "prioritize", "prioritize money", "prioritize treatment", "programme",
        "programme money"])
def test_an_unknown_key_names_the_file_the_key_meant_and_the_keys_there_are(
        tmp_path, load, text, old, new, said):
    p = tmp_path / "bad.toml"
    p.write_text(text.replace(old, new, 1) if old else text)
    with pytest.raises(SumoMobilityError) as err:
        load(p)
    msg = str(err.value)
    assert msg.startswith(f"{p}: ") and said in msg and "; known: [" in msg, msg
    assert isinstance(err.value, ValueError)


@pytest.mark.parametrize("load, text, old, new, said", [
    (scn.load, SCENARIO_TEXT, "[sumo]\n", "[sumo]\nadditional = ['a.xml', 3]\n",
     "sumo.additional[1] must be a string, got 3"),
    (scn.load, SCENARIO_TEXT + "[pedal.types]\ncar = 'hard'\n", "", "",
     "pedal.types.car must be a number, got 'hard'"),
    (scn.load, SCENARIO_TEXT, "[sumo]", "corridors = [3]\n[sumo]",
     "corridors[0] must be a table, got 3"),
    (_sweep_load, SWEEP_TEXT + "[batch]\nstall_s = 'long'\n", "", "",
     "batch.stall_s must be a number, got 'long'"),
    (pz.load, STUDY_TEXT, "budget = 450000.0", "budget = 'lots'",
     "budget must be a number, got 'lots'"),
    (ps.load, PROGRAMME_TEXT, "carry_over = true", "carry_over = 1",
     "carry_over must be true or false, got 1"),
    (scn.load, SCENARIO_TEXT, "[sumo]", "rerun = 'off'\n[sumo]",
     "[rerun] must be a table, got 'off'"),
], ids=["array item", "map value", "table in a list", "sweep", "prioritize", "programme",
        "table"])
def test_a_value_of_the_wrong_type_names_the_file_the_key_and_the_value(
        tmp_path, load, text, old, new, said):
    p = tmp_path / "bad.toml"
    p.write_text(text.replace(old, new, 1) if old else text)
    with pytest.raises(SumoMobilityError, match=re.escape(f"{p}: {said}")):
        load(p)


def test_numbers_are_finite_and_bools_are_not_numbers():
    for bad in (math.inf, math.nan, True):
        with pytest.raises(schema.ScenarioError, match="x.y must be a number"):
            schema.typed(bad, "number", "f.toml", "x.y")
    assert schema.typed(3, "number", "f.toml", "x", convert=True) == 3.0
    with pytest.raises(schema.ScenarioError, match="must be an integer, got False"):
        schema.typed(False, "integer", "f.toml", "x")


def test_scenario_settings_and_table_settings():
    assert "sumo.step_length_s" in schema.scenario_settings() and "name" in \
        schema.scenario_settings()
    assert schema.is_table_setting("iri.override") and not schema.is_table_setting("iri.scale")
    schema.check_setting("iri.override.E2", "f", "grid")  # edge ids are the user's
    with pytest.raises(schema.ScenarioError, match="did you mean 'pedal.force_N'"):
        schema.check_setting("pedal.forse_N", "f", "grid")


@pytest.mark.parametrize("changes", [{"mode": "film"}, {"every_n_steps": 0},
                                     {"mode": "connect", "address": "localhost:1"}])
def test_rerun_options_errors_are_ours_and_still_value_errors(changes):
    with pytest.raises(rerun_options.RerunOptionsError) as err:
        rerun_options.RerunOptions(**changes)
    assert isinstance(err.value, SumoMobilityError) and isinstance(err.value, ValueError)
