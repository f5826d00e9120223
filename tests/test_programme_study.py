"""A reduced programme study on the urban corridor through ``cli.main``, real SUMO: 3 IRI
levels × 1 seed, 600 s, a 4-year period; its reports, its resume and its bad input."""

import csv
import json
import math
from pathlib import Path

import pytest

from sumo_mobility import cli, network
from sumo_mobility.studies import programme_study as ps

ROOT = Path(__file__).resolve().parent.parent
SCEN = ROOT / "scenarios"
BOLOGNA_NET = ROOT.parent / "shared" / "data" / "bologna_acosta" / "acosta_buslanes.net.xml"

# Cheap works and many periods a year, so that a 600 s run's small savings fund some works.
STUDY = f"""
name = "reduced"
base = "{SCEN / 'urban_corridor.toml'}"
sections_from = "{SCEN / 'prioritize_urban_corridor.toml'}"
seeds = [1]
levels = [1.0, 3.0, 6.0]
period_yr = 4
discount_rate = 0.06
periods_per_year = 5000
budget_per_yr = 30000.0
check_years = [0, 2]
max_works = 1

[set.sumo]
end_s = 600

[[treatments]]
name = "preventive"
unit_cost_per_m2 = 4.0
iri_after_m_per_km = 2.2
service_life_yr = 4

[[treatments]]
name = "overlay"
unit_cost_per_m2 = 10.0
iri_after_m_per_km = 1.5
service_life_yr = 10
"""


def _write(folder: Path, text: str, name="study.toml") -> Path:
    path = folder / name
    path.write_text(text)
    return path


def _rows(path: Path) -> list:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _assert_refused(study: Path, tmp_path: Path, capsys, words) -> None:
    """The study is refused in one line (exit 2) naming it and ``words``, before any run."""
    code = cli.main(["programme", str(study), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1, err
    assert str(study) in err
    for w in words:
        assert w in err, (w, err)
    assert not (tmp_path / "out").exists()  # refused before any run


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    d = tmp_path_factory.mktemp("programme")
    study, out = _write(d, STUDY), d / "out"
    assert cli.main(["programme", str(study), "--out", str(out), "--no-progress"]) == 0
    return study, out


@pytest.mark.sumo
def test_outputs_exist_and_agree(done):
    _, out = done
    for f in ("programme.csv", "budget.csv", "condition.csv", "sections.csv",
              "alternatives.csv", "check.csv",
              "sensitivity.csv", "summary.json", "iri.png", "tornado.png", "sections.geojson",
              "report.md"):
        assert (out / f).is_file() and (out / f).stat().st_size > 0, f
    assert not list(out.glob(".*.*"))  # no temp file left behind
    works, budget = _rows(out / "programme.csv"), _rows(out / "budget.csv")
    assert works, "the reduced study should fund some works"
    spent = {int(r["year"]): float(r["spent"]) for r in budget}
    available = {int(r["year"]): float(r["available"]) for r in budget}
    for year in spent:
        cost = sum(float(w["cost"]) for w in works if int(w["year"]) == year)
        assert cost == pytest.approx(spent[year])
        assert cost <= available[year] * (1 + 1e-9)
    for w in works:
        assert float(w["iri_after_m_per_km"]) <= float(w["iri_before_m_per_km"])
    summary = json.loads((out / "summary.json").read_text())
    assert summary["npv"] == pytest.approx(sum(s["npv"] for s in summary["sections"]))
    assert summary["npv"] > 0 and summary["status"] == "optimal"
    assert "sumo-mobility" in summary["versions"] and summary["options"]["period_yr"] == 4
    checks = summary["gap"]["checks"]
    assert [c["state"] for c in checks] == ["today", "year0", "year2"]
    for c in checks:
        assert math.isfinite(c["gap_percent"])
        assert c["flagged"] == (abs(c["gap_percent"]) > 10)
    cond = _rows(out / "condition.csv")
    assert len(cond) == 4
    for r in cond:
        assert sum(float(r[k]) for k in ("good_share", "fair_share", "poor_share")) == \
            pytest.approx(1.0)
    sens = _rows(out / "sensitivity.csv")
    assert {r["parameter"] for r in sens} == {"value_of_time", "discount_rate", "works_costs"}
    # dearer works can only lower the NPV of the same programme
    cost = {float(r["change_percent"]): float(r["npv_chosen_programme"]) for r in sens
            if r["parameter"] == "works_costs"}
    assert cost[20.0] < summary["npv"] < cost[-20.0]
    # the optimum keeps the same rules: it is at least the chosen programme where that still
    # keeps them
    for r in sens:
        if r["chosen_within_budgets"] == "True" and r["chosen_meets_min_bcr"] == "True":
            assert float(r["npv_optimal"]) >= float(r["npv_chosen_programme"]) - 1e-6, r
    assert "NPV" in (out / "report.md").read_text()
    # one seed: no bootstrap interval, and the sections say so
    secs = _rows(out / "sections.csv")
    assert {r["section_id"] for r in secs} == {s["section"] for s in summary["sections"]}
    tested = [r for r in secs if r["strategy_tested"] != "do-nothing"]
    assert tested and all(r["note"] == "one seed: no interval" for r in tested)
    alts = _rows(out / "alternatives.csv")
    assert sum(r["strategy"] == "do-nothing" for r in alts) == len(secs)
    chosen = {(r["section_id"], r["strategy"]) for r in alts if r["chosen"] == "True"}
    assert chosen == {(r["section_id"], r["strategy"]) for r in secs}
    assert any(r["ibcr"] for r in alts)


@pytest.mark.sumo
def test_geojson_without_projection_says_so(done):
    _, out = done
    gj = json.loads((out / "sections.geojson").read_text())
    assert gj["type"] == "FeatureCollection" and len(gj["features"]) == 6
    assert gj["properties"]["wgs84"] is False and "NOT longitude/latitude" in \
        gj["properties"]["note"]
    for f in gj["features"]:
        assert f["geometry"]["type"] == "MultiLineString"
        for line in f["geometry"]["coordinates"]:
            assert len(line) >= 2
            for x, y in line:  # the corridor's own frame: 0..3000 x 0..600 m
                assert 0 <= x <= 3000 and 0 <= y <= 600


@pytest.mark.skipif(not BOLOGNA_NET.is_file(), reason="the Bologna network is not here")
def test_shapes_are_lon_lat_through_a_projection():
    shapes, projected = network.edge_shapes(BOLOGNA_NET, ["1"])
    assert projected
    for lon, lat in shapes["1"]:
        assert -180 <= lon <= 180 and -90 <= lat <= 90
        assert 11.2 < lon < 11.5 and 44.4 < lat < 44.6  # Bologna


@pytest.mark.sumo
def test_resume_runs_nothing(done, capsys):
    study, out = done
    assert cli.main(["programme", str(study), "--out", str(out)]) == 0
    runs = json.loads((out / "summary.json").read_text())["runs"]
    assert runs["levels_ran"] == 0 and runs["states_ran"] == 0
    assert runs["levels_resumed"] == 3 and runs["states_resumed"] == 3


@pytest.mark.sumo
def test_unreachable_target_names_the_year(done, capsys):
    study, out = done  # the level runs resume; the error comes from the solve
    code = cli.main(["programme", str(study), "--out", str(out), "--set", "max_poor_share=0.0",
                     "--set", "budget_per_yr=1.0"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert "year 0" in err and str(study) in err and "max_poor_share" in err


@pytest.mark.parametrize("change, words", [
    ('budgets = { "7" = 1000.0 }', ["budgets.7", "'7'", "outside the analysis period"]),
    ("", ["treatments[0] 'preventive'.unit_cost_per_m2", "got -4.0"]),
    ('sections = [{ name = "empty", edges = [] }]', ["section", "'empty'", "at least one edge"]),
    ('sections = [{ name = "odd", edges = ["E1", "nope"] }]', ["'odd'", "['nope']"]),
])
def test_bad_input_is_one_line_naming_file_entry_value(tmp_path, capsys, change, words):
    text = STUDY.replace("unit_cost_per_m2 = 4.0", "unit_cost_per_m2 = -4.0") if not change \
        else STUDY.replace("max_works = 1", f"max_works = 1\n{change}")
    if "sections =" in change:
        text = text.replace(f'sections_from = "{SCEN / "prioritize_urban_corridor.toml"}"\n', "")
    study = _write(tmp_path, text)
    _assert_refused(study, tmp_path, capsys, words)


def test_default_rate_is_the_flexible_fit(tmp_path):
    st = ps.load(_write(tmp_path, STUDY))  # it sets no rate
    assert st.rate_per_yr == ps.FLEXIBLE_RATE_PER_YR == 0.0294
    assert "docs/deterioration.md" in st.rate_source
    assert [x.edges for x in st.sections][:4] == [("E1", "W1"), ("E2", "W2"), ("E3", "W3"),
                                                 ("E4", "W4")]


def test_the_shipped_study_reads():
    st = ps.load(SCEN / "programme_urban_corridor.toml")
    assert len(st.sections) == 6 and st.period_yr == 10 and st.seeds == (1, 2, 3, 4)
    assert st.rate_per_yr == ps.FLEXIBLE_RATE_PER_YR
    assert {t.name for t in st.catalogue} == {"preventive", "overlay", "rebuild"}


OWN_SECTIONS = """
sections = [
  { name = "block 1", edges = ["E1", "W1"], windows = { overlay = [2, 3] } },
  { name = "block 4", edges = ["E4", "W4"], strategies = ["preventive@0", "overlay@1",
                                                          "preventive@0 + overlay@3"] },
]
"""


def _own(text=STUDY, extra=OWN_SECTIONS):
    text = text.replace(f'sections_from = "{SCEN / "prioritize_urban_corridor.toml"}"\n', "")
    return text.replace("max_works = 1", f"max_works = 2\n{extra}")


@pytest.mark.parametrize("old, new, words", [
    ("service_life_yr = 4\n", "service_life_yr = 4\nwindow = [6, 8]\n",
     ["treatments[0] 'preventive'.window", "[6, 8]", "never opens", "0..3"]),
    ('windows = { overlay = [2, 3] }', 'windows = { overlay = [5, 9] }',
     ["sections[0] 'block 1'.windows.overlay", "[5, 9]", "never opens"]),
    ('windows = { overlay = [2, 3] }', 'windows = { resurface = [1, 2] }',
     ["'block 1'.windows.resurface", "no treatment 'resurface'"]),
    ('"preventive@0", "overlay@1",', '', ["'block 4'"]),  # still valid: a control case
    ('strategies = ["preventive@0", "overlay@1",\n', 'strategies = [\n',
     ["'block 4'"]),
    ('"preventive@0 + overlay@3"]', '"overlay@0 + preventive@2"]',
     ["'block 4'", "preventive", "year 2", "rougher"]),
    ('"preventive@0 + overlay@3"]', '"resurface@1"]',
     ["'block 4'.strategies[2]", "'resurface@1'", "treatment@year"]),
    ('"preventive@0 + overlay@3"]', '"overlay@9"]', ["'block 4'.strategies[2]", "year 9"]),
    ("budget_per_yr = 30000.0", "budget_per_yr = 1.0\nmax_poor_share = 0.0",
     ["max_poor_share", "year 0"]),
    ("[set.sumo]", "[routine_cost]\niri_m_per_km = [3.0, 1.0]\nper_lane_km_yr = [10.0, 20.0]"
     "\n\n[set.sumo]", ["routine_cost.iri_m_per_km", "[3.0, 1.0]", "rise"]),
])
def test_bad_windows_strategies_and_targets_fail_before_any_run(tmp_path, capsys, old, new,
                                                                words):
    text = _own()
    assert old in text
    study = _write(tmp_path, text.replace(old, new, 1))
    if words == ["'block 4'"]:  # the control: these read
        ps.load(study)
        return
    _assert_refused(study, tmp_path, capsys, words)


def test_a_section_with_no_strategies_is_refused(tmp_path):
    text = _own().replace('strategies = ["preventive@0", "overlay@1",\n'
                          '                                                          '
                          '"preventive@0 + overlay@3"]', 'strategies = []')
    with pytest.raises(ps.ProgrammeStudyError, match=r"'block 4'.strategies.*no strategies"):
        ps.load(_write(tmp_path, text))


def test_windows_and_given_strategies_shape_the_alternatives(tmp_path):
    st = ps.load(_write(tmp_path, _own()))
    apps = {a.section.section_id: a for a in
            __import__("sumo_mobility.maintenance.programme", fromlist=["x"]).appraise_all(
                ps.programme_of(st, None))}
    years = {t.name: set() for t in st.catalogue}
    for s in apps["block 1"].strategies:
        for y, t in s.works:
            years[t.name].add(y)
    assert years["overlay"] and years["overlay"] <= {2, 3}   # the section's own window
    assert years["preventive"] == {0, 1, 2, 3}                # no window: any year
    names = [s.name for s in apps["block 4"].strategies]
    assert names == ["do-nothing", "preventive@0", "overlay@1", "preventive@0 + overlay@3"]


def test_routine_cost_by_iri_is_linear_between_points_and_flat_beyond(tmp_path):
    extra = OWN_SECTIONS + "[routine_cost]\niri_m_per_km = [2.0, 4.0]\n" \
                           "per_lane_km_yr = [100.0, 300.0]\n"
    st = ps.load(_write(tmp_path, _own(extra=extra)))
    f = ps.routine_cost(st)
    assert [f(1.0), f(2.0), f(3.0), f(4.0), f(9.0)] == [100.0, 100.0, 200.0, 300.0, 300.0]
    from sumo_mobility.maintenance import programme as pg
    a = pg.appraise_all(ps.programme_of(st, None))[0]
    lane_km = a.section.lane_km
    assert a.routine[0] == pytest.approx([f(v) * lane_km for v in a.iri[0]])
    assert st.options()["routine_cost_by_iri"] == [[2.0, 4.0], [100.0, 300.0]]


@pytest.mark.sumo
def test_switch_points_are_where_the_optimum_changes(done):
    """Resumed (no runs): at each reported switch point the optimum differs from the chosen
    programme, and just inside it, it doesn't."""
    from sumo_mobility.maintenance import programme as pg
    study, out = done
    r = ps.run(study, out)
    assert (out / "switch_points.csv").is_file()
    chosen = {k: v.name for k, v in r.result.strategy_by_section.items()}
    step = 100 * ps.SWITCH_RANGE / 2 ** ps.SWITCH_STEPS

    def optimum(param, percent):
        f = 1 + percent / 100
        kw = {"value_of_time": {"unit": ps.scale_vot(r.study.unit, f)},
              "discount_rate": {"discount_rate": r.study.discount_rate * f},
              "works_costs": {"cost_factor": f}}[param]
        res = pg.solve(ps.programme_of(r.study, r.curves, **kw), min_bcr=r.study.min_bcr)
        return {k: v.name for k, v in res.strategy_by_section.items()}

    assert len(r.switches) == 6
    found = r.switches.dropna(subset=["switch_percent"])
    assert len(found), "the reduced study's optimum should change somewhere within ±50 %"
    for row in found.itertuples():
        assert optimum(row.parameter, row.switch_percent) != chosen, row
        inside = row.switch_percent - math.copysign(step, row.switch_percent)
        assert optimum(row.parameter, inside) == chosen, row


BOLOGNA_REDUCED = ["levels=[1.0, 4.0]", "seeds=[1]", "set.sumo.end_s=300", "period_yr=3",
                   "check_years=[0, 2]", "max_works=1"]


@pytest.mark.sumo
@pytest.mark.skipif(not BOLOGNA_NET.is_file(), reason="the Bologna network is not here")
def test_the_bologna_study_runs_reduced(tmp_path):
    """The shipped Bologna study, reduced (2 levels × 1 seed, 300 s, 3 years): the real
    corridor's config runs, its six blocks are costed, and its GeoJSON is lon/lat."""
    args = ["programme", str(SCEN / "programme_bologna.toml"), "--out", str(tmp_path),
            "--no-progress"]
    for s in BOLOGNA_REDUCED:
        args += ["--set", s]
    assert cli.main(args) == 0
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert [s["section"] for s in summary["sections"]][0] == "Costa 1: west end (78[0]-53[0])"
    assert len(summary["sections"]) == 6 and summary["status"] == "optimal"
    assert summary["runs"]["levels_ran"] == 2
    gj = json.loads((tmp_path / "sections.geojson").read_text())
    assert gj["properties"]["wgs84"] is True
    for f in gj["features"]:
        for line in f["geometry"]["coordinates"]:
            for lon, lat in line:  # Bologna
                assert 11.2 < lon < 11.5 and 44.4 < lat < 44.6
