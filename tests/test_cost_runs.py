"""Road-user cost curves from real SUMO runs through the batch runner, reduced: the urban
corridor at 3 IRI levels × 2 seeds, 600 s, and the check on 2 network states."""

import json
import math
from pathlib import Path

import pytest

from sumo_mobility.maintenance.road_user_cost import RoadUserCostError, UnitCosts
from sumo_mobility.studies import cost_runs as cr

ROOT = Path(__file__).resolve().parent.parent
BASE = ROOT / "scenarios" / "urban_corridor.toml"
SET = (("sumo.end_s", 600),)
LEVELS, SEEDS = (1.0, 3.0, 6.0), (1, 2)
MAIN_ST = ["E1", "E2", "E3", "E4", "W1", "W2", "W3", "W4"]


def _states():
    today = cr.network_iri(BASE).to_dict()
    return {"today": today, "treated": {e: 1.0 for e in MAIN_ST}}


@pytest.fixture(scope="module")
def done(tmp_path_factory):
    out = tmp_path_factory.mktemp("ruc")
    return out, cr.study(BASE, out, _states(), LEVELS, SEEDS, SET)


@pytest.mark.sumo
def test_curves_and_the_check_on_two_states(done):
    _, st = done
    assert st.curves.levels_m_per_km == LEVELS
    assert st.level_batch.ran == len(LEVELS) * len(SEEDS)
    assert {"car", "heavy_truck"} <= set(st.curves.keys["vehicle_class"])
    summary = st.curves.summary(UnitCosts())
    cars = summary[summary.vehicle_class == "car"].set_index("level")
    # rougher roads cost the cars more (time and repair both rise from IRI 1 to 6)
    assert cars.loc[6.0, "cost"] > cars.loc[1.0, "cost"]
    assert [c.state for c in st.checks] == ["today", "treated"]
    for c in st.checks:
        assert math.isfinite(c.gap) and c.simulated > 0 and c.predicted > 0
        assert c.n_seeds == 2 and c.flagged == (abs(c.gap) > cr.GAP_FLAG)
        assert c.gap == pytest.approx((c.predicted - c.simulated) / c.simulated)
    table = cr.checks_table(st.checks)
    assert list(table.state) == ["today", "treated"]
    ch = cr.changes_table(st.checks)
    today, treated = st.checks
    assert ch.loc[0, "simulated_change"] == pytest.approx(treated.simulated - today.simulated)
    assert ch.loc[0, "predicted_change"] == pytest.approx(treated.predicted - today.predicted)
    # treating Main St back to IRI 1 saves road users money, simulated and predicted
    assert ch.loc[0, "simulated_change"] < 0 and ch.loc[0, "predicted_change"] < 0
    assert math.isfinite(ch.loc[0, "simulated_se"]) and ch.loc[0, "simulated_se"] >= 0
    assert ch.loc[0, "flagged"] == (abs(ch.loc[0, "gap_percent"]) > 100 * cr.GAP_FLAG)
    assert cr.changes_table(st.checks, threshold=0.0).loc[0, "flagged"]
    comp = cr.components_table(st.curves, st.tables, st.states, UnitCosts())
    total = comp[comp.component == "cost"].set_index("state")
    assert total.loc["today", "simulated"] == pytest.approx(today.simulated)
    assert total.loc["treated", "predicted"] == pytest.approx(treated.predicted)
    with pytest.raises(cr.CostRunsError, match="'nope'"):
        cr.changes_table(st.checks, "nope")


@pytest.mark.sumo
def test_resume_reruns_nothing_and_the_flag_follows_the_threshold(done):
    out, _ = done
    again = cr.study(BASE, out, _states(), LEVELS, SEEDS, SET)
    assert again.level_batch.ran == 0 and again.state_batch.ran == 0
    assert [c.simulated for c in again.checks] == [c.simulated for c in done[1].checks]
    _, tables = cr.run_states(BASE, out / "states", _states(), SEEDS, SET)
    full = cr.full_states(BASE, _states())
    strict = cr.check(again.curves, tables, full, UnitCosts(), threshold=0.0)
    loose = cr.check(again.curves, tables, full, UnitCosts(), threshold=10.0)
    assert all(c.flagged for c in strict if c.gap != 0.0)
    assert not any(c.flagged for c in loose)


def test_bad_input_is_refused_before_any_run(tmp_path):
    with pytest.raises(RoadUserCostError, match=r"levels must hold at least two.*\[\]"):
        cr.study(BASE, tmp_path, _states(), levels=[], seeds=SEEDS, set_values=SET)
    with pytest.raises(RoadUserCostError, match=r"levels\[1\].*30"):
        cr.run_levels(BASE, tmp_path, levels=[1.0, 30.0], seeds=SEEDS, set_values=SET)
    with pytest.raises(RoadUserCostError, match=r"state 'x'.*not in the network: \['nope'\]"):
        cr.full_states(BASE, {"x": {"E1": 2.0, "nope": 3.0}})
    with pytest.raises(cr.CostRunsError, match="physical mode"):
        cr.run_levels(BASE, tmp_path, set_values=SET + (("vehicle.preset", "paper"),))
    with pytest.raises(cr.CostRunsError, match="seeds"):
        cr.run_levels(BASE, tmp_path, seeds=[], set_values=SET)
    other = tmp_path / "other"
    (other / "runs" / "r1").mkdir(parents=True)
    (other / "plan.json").write_text(json.dumps(
        {"runs": [{"base": str(ROOT / "scenarios" / "paper_track.toml")}]}))
    with pytest.raises(cr.CostRunsError, match=r"another base scenario.*paper_track\.toml"):
        cr.run_levels(BASE, other, LEVELS, SEEDS, SET)
    assert not (tmp_path / "runs").exists()


@pytest.mark.sumo
def test_two_names_for_one_state_are_simulated_once(tmp_path):
    """A programme without works in year 0: its year-0 state is today's.  The batch
    refuses a sweep that repeats a run, so the study used to stop there."""
    today = cr.network_iri(BASE).to_dict()
    res, tables = cr.run_states(BASE, tmp_path, {"today": today, "year0": dict(today)},
                                seeds=(1,), set_values=(("sumo.end_s", 200),))
    assert res.ran == 1 and set(tables) == {"today", "year0"}
    assert tables["today"] is tables["year0"] and len(tables["today"]) == 1
