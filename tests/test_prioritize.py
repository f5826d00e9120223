"""Prioritisation: the money and the choice (pure), and whole studies through the batch
runner with real SUMO runs."""

import itertools
import json

import numpy as np
import pandas as pd
import pytest
from conftest import REPO

from sumo_mobility.scenario import ScenarioError
from sumo_mobility.studies import prioritize as pz
from sumo_mobility.studies import prioritize_study as study

SC = REPO / "scenarios"

TRACK_STUDY = f'''
name = "track"
base = "{(SC / 'paper_track.toml').as_posix()}"
seeds = [1, 2]
budget = 100.0
[set]
"iri.override.t01_run" = 3.5
[period]
hours = 1.0
per_year = 1000
[money]
value_of_time_per_vehicle_h = 20.0
'''


def treatment(name, edges, after, cost):
    return (f'[[treatments]]\nname = "{name}"\nedges = {json.dumps(edges)}\n'
            f'iri_after_m_per_km = {after}\ncost = {cost}\n')


@pytest.fixture(scope="module")
def track(tmp_path_factory):
    """One vehicle over the 1000 m track at IRI 3.5: resurfaced to 2.5 or 1.5, a treatment
    that changes nothing, and one on a track nobody drives."""
    d = tmp_path_factory.mktemp("track")
    f = d / "track.toml"
    f.write_text(TRACK_STUDY + treatment("nothing", ["t01_run"], 3.5, 10.0)
                 + treatment("unused track", ["t05_run"], 1.0, 10.0)
                 + treatment("to 2.5", ["t01_run"], 2.5, 40.0)
                 + treatment("to 1.5", ["t01_run"], 1.5, 50.0))
    return study.run_study(f, d / "out", jobs=2)


def row(r, name):
    return r.ranking.set_index("treatment").loc[name]


@pytest.mark.sumo
def test_a_treatment_that_changes_nothing_has_no_benefit_and_ranks_last(track):
    nothing = row(track, "nothing")
    # the same seed gives the same run: the benefit is zero, not just within the noise
    assert nothing["benefit"] == 0.0 and nothing["vehicle_hours_saved"] == 0.0
    positive = track.ranking[track.ranking["benefit"] > 0]
    assert len(positive) == 2 and nothing["rank"] > positive["rank"].max()


@pytest.mark.sumo
def test_a_treatment_on_edges_nobody_uses_has_no_benefit(track):
    unused = row(track, "unused track")
    assert unused["benefit"] == 0.0 and unused["fuel_l_saved"] == 0.0
    assert not unused["chosen"]


@pytest.mark.sumo
def test_benefits_rise_with_the_iri_reduction(track):
    half, full = row(track, "to 2.5"), row(track, "to 1.5")
    assert 0 < half["vehicle_hours_saved"] < full["vehicle_hours_saved"]
    assert 0 < half["benefit"] < full["benefit"]
    # on an open test track the smoother road lets the vehicle go faster, and SUMO's
    # emission model burns more fuel at speed: fuel is reported, and here it rises
    assert full["fuel_l_saved"] < half["fuel_l_saved"] < 0


@pytest.mark.sumo
def test_the_package_is_within_budget_and_is_run_together(track):
    # "to 2.5" and "to 1.5" share their edge: one or the other; "to 1.5" gives more
    assert track.chosen == ["to 1.5"]
    pk = track.package.iloc[0]
    assert pk["cost"] <= track.study.budget
    # one treatment: the package run is that treatment's run, so the benefit is the same
    assert pk["benefit"] == pytest.approx(row(track, "to 1.5")["benefit"], rel=1e-12)


@pytest.mark.sumo
def test_money_follows_the_stated_formula(track):
    full = row(track, "to 1.5")
    st = track.study
    assert full["benefit"] == pytest.approx(full["vehicle_hours_saved"] * 20.0)  # no fuel price
    annuity = (1 - 1.04 ** -10) / 0.04  # default discount rate and life
    assert full["present_value"] == pytest.approx(full["benefit"] * st.periods_per_year
                                                  * annuity)
    assert full["bcr"] == pytest.approx(full["present_value"] / 50.0)


def test_paired_benefits_by_type_and_fuel_price():
    """Per seed: (base - treated) hours by type times their values, plus fuel times price."""
    st = pz.Study(name="s", source=REPO, base=REPO, base_set=(), seeds=(1, 2), period_h=1.0,
                  periods_per_year=10.0,
                  money=pz.Money(value_of_time_per_vehicle_h=10.0, by_type=(("truck", 40.0),),
                                 fuel_price_per_l=2.0, discount_rate=0.0),
                  fuel=pz.FuelAdjustment(), budget=100.0, treatments=())
    m = pd.DataFrame([
        {"variant": "base", "seed": 1, "vehicle_hours": 3.0, "time_cost": 2 * 10 + 1 * 40,
         "fuel_l": 10.0},
        {"variant": "base", "seed": 2, "vehicle_hours": 3.2, "time_cost": 2.2 * 10 + 1 * 40,
         "fuel_l": 11.0},
        {"variant": "t", "seed": 1, "vehicle_hours": 2.5, "time_cost": 1.8 * 10 + 0.7 * 40,
         "fuel_l": 9.0},
        {"variant": "t", "seed": 2, "vehicle_hours": 2.9, "time_cost": 2.1 * 10 + 0.8 * 40,
         "fuel_l": 10.5}])
    d = pz.paired(m, "t", st)
    assert list(d["benefit"]) == pytest.approx([(60 - 46) + 2.0, (62 - 53) + 1.0])
    ev = pz.evaluate(m, st, {"t": (50.0, 5.0)}).iloc[0]
    assert ev["benefit"] == pytest.approx(13.0)
    assert ev["present_value"] == pytest.approx(13.0 * 10.0 * 5.0)  # r = 0: life x annual
    # two seeds: the t interval is mean +- t(0.975, 1) * sd / sqrt(2) = 12.706 * 2.828 / 1.414
    assert ev["benefit_ci_high"] - 13.0 == pytest.approx(12.7062 * np.std([16, 10], ddof=1)
                                                         / np.sqrt(2), rel=1e-4)


@pytest.mark.sumo
def test_the_report_folder(track):
    d = track.out_dir / "report"
    for name in ("ranking.csv", "ranking.md", "summary.json", "benefit_cost.png",
                 "network_iri_before_after.png", "travel_times_before_after.png"):
        assert (d / name).is_file() and (d / name).stat().st_size > 0, name
    assert list(pd.read_csv(d / "ranking.csv")["treatment"]) == list(track.ranking["treatment"])
    assert "NCHRP Report 720" in (d / "ranking.md").read_text()


# -- the fuel adjustment ---------------------------------------------------------------------

def test_nchrp720_adjustment_is_two_percent_per_m_per_km_above_the_reference():
    f = pd.DataFrame({"vehicle_type": ["*", "*", "car", "car"], "edge_id": ["a", "b"] * 2,
                      "fuel_l": [10.0, 10.0, 10.0, 10.0], "iri_m_per_km": [1.0, 4.0, 1.0, 4.0]})
    on = pz.FuelAdjustment(enabled=True, percent_per_m_per_km=2.0, reference_iri_m_per_km=1.0)
    assert pz.adjusted_fuel(f, on) == pytest.approx(10.0 + 10.0 * (1 + 0.02 * 3.0))
    assert pz.adjusted_fuel(f, pz.FuelAdjustment(enabled=False)) == pytest.approx(20.0)
    trucks = pz.FuelAdjustment(by_type=(("car", 1.0),))
    assert pz.adjusted_fuel(f, trucks) == pytest.approx(10.0 + 10.0 * 1.03)


# -- the choice ------------------------------------------------------------------------------

@pytest.mark.parametrize("seed", range(8))
def test_the_choice_never_exceeds_the_budget_and_is_the_best(seed):
    rng = np.random.default_rng(seed)
    n = 9
    values, costs = rng.uniform(-1, 10, n), rng.uniform(1, 10, n)
    budget = float(rng.uniform(5, 30))
    conflicts = [(0, 1), (2, 3)]
    got = pz.choose(values, costs, budget, conflicts)
    assert costs[got].sum() <= budget
    best = max((c for k in range(n + 1) for c in itertools.combinations(range(n), k)
                if costs[list(c)].sum() <= budget and not {0, 1} <= set(c)
                and not {2, 3} <= set(c)), key=lambda c: values[list(c)].clip(0).sum())
    assert values[got].sum() == pytest.approx(values[list(best)].clip(0).sum())
    assert all(values[i] > 0 for i in got)


def _subset_sums(values, costs):
    """The total value and cost of every subset of the items (2**n of each)."""
    v, c = np.zeros(1), np.zeros(1)
    for vi, ci in zip(values, costs):
        v, c = np.concatenate([v, v + vi]), np.concatenate([c, c + ci])
    return v, c


def _brute_force_best(values, costs, budget) -> float:
    """The best total value of any subset within ``budget``, by enumerating every subset:
    all 2**40 of 40 items, as the pairs of a subset of each half (meet in the middle)."""
    half = len(values) // 2
    av, ac = _subset_sums(values[:half], costs[:half])
    bv, bc = _subset_sums(values[half:], costs[half:])
    order = np.argsort(bc, kind="stable")
    bc, best_b = bc[order], np.maximum.accumulate(bv[order])  # best of the second half by cost
    fits = ac <= budget
    j = np.searchsorted(bc, budget - ac[fits], side="right") - 1  # >= 0: the empty subset
    return float((av[fits] + best_b[j]).max())


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_choice_with_many_candidates_is_the_brute_force_best(seed):
    """The package is the programme's MILP for one year: the best of all 2**40 subsets of
    40 candidates, within the budget, and with a conflict the best subset that keeps it."""
    rng = np.random.default_rng(seed)
    values, costs = rng.uniform(0, 10, 40), rng.uniform(1, 10, 40)
    budget = 57.3
    got = pz.choose(values, costs, budget)
    assert len(got) == len(set(got)) and costs[got].sum() <= budget
    assert values[got].sum() == pytest.approx(_brute_force_best(values, costs, budget),
                                              rel=1e-12)
    # x0 and x1 conflict: the best either leaves out 0 or leaves out 1
    pair = sorted(got[:2])
    keep = [np.delete(np.arange(40), i) for i in pair]
    best = max(_brute_force_best(values[k], costs[k], budget) for k in keep)
    got = pz.choose(values, costs, budget, [tuple(pair)])
    assert not set(pair) <= set(got) and costs[got].sum() <= budget
    assert values[got].sum() == pytest.approx(best, rel=1e-12)


def test_works_that_fit_the_budget_exactly_are_all_funded():
    """The old dynamic programme rounded each cost up to 1/10,000 of the budget: three
    works of 100,000 under 300,000 weighed 10,002 units and one was dropped."""
    got = pz.choose([5.0, 5.0, 5.0] + [0.1] * 21, [100_000.0] * 3 + [1.0] * 21, 300_000.0)
    assert got[:3] == [0, 1, 2]


def test_the_package_maximises_net_present_value_not_benefits():
    """With budget to spare, a treatment whose benefits are less than its cost adds a
    negative NPV and is left out, whatever min_bcr says."""
    ev = pd.DataFrame({"present_value": [300.0, 42.0], "bcr": [3.0, 0.42],
                       "cost": [100.0, 100.0]})
    values = pz.package_values(ev, min_bcr=0.0)
    assert values.tolist() == [200.0, -58.0]
    assert pz.choose(values, ev["cost"], 1e9) == [0]


# -- bad files ---------------------------------------------------------------------------------

@pytest.mark.parametrize("extra, words", [
    (treatment("ghost", ["t01_run", "nope"], 1.0, 10.0), r"treatments\[0\] 'ghost'.*nope"),
    (treatment("free", ["t01_run"], 1.0, -5.0), r"treatments\[0\] 'free'.*cost.*-5"),
    (treatment("worse", ["t01_run"], 4.0, 10.0),
     r"treatments\[0\] 'worse'.*4 is above the IRI before.*t01_run.*3.5"),
    (treatment("x", ["t01_run"], 1.0, 10.0) + treatment("x", ["t02_run"], 1.0, 10.0),
     "distinct"),
    ('[[treatments]]\nname = "where"\niri_after_m_per_km = 1.0\ncost = 1.0\n',
     r"'where'.*needs 'edges', 'corridor' or 'street'"),
    ('[[treatments]]\nname = "st"\nstreet = "Nowhere Road"\niri_after_m_per_km = 1.0\n'
     'cost = 1.0\n', "Nowhere Road"),
])
def test_a_bad_treatment_is_an_error_naming_it(tmp_path, extra, words):
    f = tmp_path / "bad.toml"
    f.write_text(TRACK_STUDY + extra)
    with pytest.raises(ScenarioError, match=words):
        pz.load(f)


def test_a_money_value_for_an_unknown_vehicle_type_is_named(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text(TRACK_STUDY.replace("value_of_time_per_vehicle_h = 20.0",
                                     "value_of_time_per_vehicle_h_by_type = { lorry = 40.0 }")
                 + treatment("t", ["t01_run"], 1.0, 10.0))
    with pytest.raises(ScenarioError, match=r"lorry.*not in the demand.*car"):
        pz.load(f)


# -- the shipped studies ------------------------------------------------------------------------

@pytest.mark.sumo
@pytest.mark.slow
def test_the_shipped_urban_corridor_study_runs(tmp_path):
    r = study.run_study(SC / "prioritize_urban_corridor.toml", tmp_path, jobs=2,
                        set_values=[("sumo.end_s", 600.0)], seeds=[1, 2])
    assert len(r.ranking) == 7 and r.failed_runs == 0
    assert r.package.empty == (not r.chosen)
    costs = {t.name: t.cost for t in r.study.treatments}
    assert sum(costs[n] for n in r.chosen) <= r.study.budget
    assert not {"Main St block 4 (a4-a5)", "Main St block 4, thin overlay"} <= set(r.chosen)
    assert (tmp_path / "report" / "ranking.md").is_file()


def test_the_shipped_bologna_study_is_valid():
    st = pz.load(SC / "prioritize_bologna.toml")
    assert len(st.treatments) == 5 and st.seeds == (1, 2, 3, 4)
    assert all(t.iri_after_m_per_km <= min(t.iri_before) for t in st.treatments)
    assert dict(st.money.by_type)["bus"] == 120.0


@pytest.mark.sumo
def test_trip_outputs_give_vehicle_hours_and_fuel_in_litres():
    from sumo_mobility import scenario, simulation
    s = scenario.load(SC / "urban_corridor.toml", [("sumo.end_s", 600.0),
                                                    ("output.trips", True)])
    r = simulation.run(s, None)
    tbt, fbe = r.tables["trips_by_type"], r.tables["fuel_by_edge"]
    assert set(tbt["vehicle_type"]) == {"car", "truck"}
    car = tbt.set_index("vehicle_type").loc["car"]
    # SUMO's HBEFA fuel for cars in signalised urban traffic: a few to 20 l/100 km; a unit
    # slip (ml, mg) would be off by 1000
    assert 4.0 < car["fuel_l"] / car["distance_km"] * 100 < 25.0
    assert car["vehicles"] >= r.stats["arrived"] * 0.5 and car["vehicle_hours"] > 0
    every = fbe[fbe["vehicle_type"] == "*"]["fuel_l"].sum()
    typed = fbe[fbe["vehicle_type"] != "*"]["fuel_l"].sum()
    assert typed == pytest.approx(every, rel=1e-6)
    # the edge outputs leave out fuel burnt inside junctions: a little below the trips' total
    assert 0.8 * tbt["fuel_l"].sum() < every <= tbt["fuel_l"].sum() * 1.001


@pytest.mark.sumo
@pytest.mark.parametrize("key", ["output.trips", "output.vehroute_exit_times"])
def test_our_outputs_replace_those_a_sumocfg_names(key, tmp_path):
    """The Bologna .sumocfg names its own tripinfo output; SUMO refuses an option given
    twice, so ours replace the config's (for vehroutes too)."""
    from sumo_mobility import scenario, simulation
    s = scenario.load(SC / "bologna_acosta.toml", [("sumo.end_s", 30.0), (key, True),
                                                    ("rerun.mode", "off")])
    r = simulation.run(s, tmp_path)
    assert r.stats["departed"] > 0
    option, ours = {"output.trips": ("--tripinfo-output", "tripinfo.xml"),
                    "output.vehroute_exit_times": ("--vehroute-output", "vehroutes.xml")}[key]
    cmd = r.stats["sumo_command"]
    assert cmd.count(option) == 1 and cmd[cmd.index(option) + 1].endswith(ours)  # ours only
    if key == "output.trips":
        assert (tmp_path / "tripinfo.xml").is_file() and len(r.tables["trips_by_type"])
    else:  # every vehicle that departed, finished or not, with a time per edge it left
        import sumolib
        vehicles = list(sumolib.xml.parse(str(tmp_path / "vehroutes.xml"), "vehicle"))
        assert len(vehicles) == r.stats["departed"]
        left = 0
        for v in vehicles:
            edges, times = v.route[0].edges.split(), v.route[0].exitTimes.split()
            assert len(times) == len(edges), v.id
            done = [float(t) for t in times if t != "-1"]  # -1: not left by the end
            assert times[:len(done)] == [t for t in times if t != "-1"], v.id  # edges in order
            assert done == sorted(done), v.id
            assert all(float(v.depart) <= t <= s.end_s for t in done), v.id
            left += len(done)
        assert left > 0


def test_min_bcr_keeps_poor_treatments_out_of_the_package():
    """min_bcr above 1 leaves out treatments that would add NPV: 1.5 drops the one at 1.2."""
    ev = pd.DataFrame({"present_value": [300.0, 120.0, 100.0], "bcr": [3.0, 1.2, 2.0],
                       "cost": [100.0, 100.0, 50.0]})
    assert pz.choose(pz.package_values(ev), ev["cost"], 250.0) == [0, 1, 2]
    assert pz.choose(pz.package_values(ev, 1.5), ev["cost"], 250.0) == [0, 2]


@pytest.mark.sumo
def test_vehicle_hours_count_the_vehicles_still_waiting_to_enter():
    """Demand x 12: SUMO can't insert it all; the wait of those still outside counts."""
    from sumo_mobility import scenario, simulation
    s = scenario.load(SC / "urban_corridor.toml", [("sumo.end_s", 300.0), ("output.trips", True),
                                                    ("sumo.demand_scale", 12.0)])
    t = simulation.run(s, None).tables["trips_by_type"].set_index("vehicle_type")
    car = t.loc["car"]
    assert car["waiting_vehicles"] > 100
    # each waits at most the period, and on average a good part of it
    assert 0 < car["waiting_hours"] < car["waiting_vehicles"] * 300 / 3600
    assert car["vehicle_hours"] == pytest.approx(car["trip_hours"] + car["waiting_hours"])


def test_only_benefits_distinguishable_from_zero_are_funded_by_default():
    ev = pd.DataFrame({"present_value": [300.0, 200.0], "bcr": [3.0, 2.0],
                       "benefit_ci_low": [1.0, -4.0], "cost": [100.0, 100.0]})
    assert list(pz.significant(ev)) == [True, False]
    assert pz.choose(pz.package_values(ev, only_significant=True), ev["cost"], 250.0) == [0]
    assert pz.choose(pz.package_values(ev), ev["cost"], 250.0) == [0, 1]
    one_seed = ev.assign(benefit_ci_low=np.nan)  # no interval: never "significant"
    assert not pz.significant(one_seed).any()
