"""Road-user cost curves and their arithmetic on synthetic tables: no SUMO."""

import math
import warnings

import numpy as np
import pandas as pd
import pytest

from sumo_mobility.maintenance import road_user_cost as ruc
from sumo_mobility.maintenance.road_user_cost import ClassCosts, RoadUserCostError, UnitCosts

LEVELS = (1.0, 2.0, 4.0)


def _table(level: float, seed: int) -> pd.DataFrame:
    """A run's energy table: two edges, two classes; hours rise with IRI, km don't."""
    rows = []
    for edge, k in (("a", 1.0), ("b", 2.0)):
        for cls, m in (("car", 1.0), ("heavy_truck", 0.1)):
            rows.append({"edge_id": edge, "vehicle_class": cls, "iri_m_per_km": level,
                         "vehicle_km": 10.0 * k * m,
                         "vehicle_h": k * m * (1.0 + 0.1 * level) + 0.01 * seed,
                         "fuel_l": k * m * (2.0 + 0.05 * level ** 2)})
    return pd.DataFrame(rows)


def _curves(edges=("a", "b", "c")):
    tables = [(lv, s, _table(lv, s)) for lv in LEVELS for s in (1, 2)]
    return ruc.build_curves(ruc.seed_means(tables), edges)


def test_exact_at_the_levels_and_linear_between():
    c = _curves()
    n = len(c.keys)
    for lv in LEVELS:
        rows, clamped = c.at(np.full(n, lv))
        want = pd.concat([_table(lv, 1), _table(lv, 2)]).groupby(
            ["edge_id", "vehicle_class"], as_index=False)[list(ruc.QUANTITIES)].mean()
        got = rows.merge(want, on=["edge_id", "vehicle_class"], suffixes=("", "_want"))
        for q in ruc.QUANTITIES:
            np.testing.assert_allclose(got[q], got[q + "_want"], rtol=1e-12)
        assert not clamped.any()
    mid, _ = c.at(np.full(n, 3.0))  # halfway between 2 and 4
    lo, _ = c.at(np.full(n, 2.0))
    hi, _ = c.at(np.full(n, 4.0))
    np.testing.assert_allclose(mid["fuel_l"], (lo["fuel_l"] + hi["fuel_l"]) / 2)


def test_monotone_where_the_levels_are():
    c = _curves()
    x = np.linspace(0.5, 5.0, 40)
    hours = np.array([c.at(np.full(len(c.keys), v))[0]["vehicle_h"].to_numpy() for v in x])
    assert (np.diff(hours, axis=0) >= -1e-12).all()


def test_clamped_beyond_the_ends_with_a_flag_and_a_warning():
    c = _curves()
    rows, clamped = c.at(np.array([0.2, 9.0, 4.0, 1.0]))
    first, _ = c.at(np.full(4, 1.0))
    last, _ = c.at(np.full(4, 4.0))
    assert clamped.tolist() == [True, True, False, False]
    assert rows["vehicle_h"][0] == first["vehicle_h"][0]
    assert rows["vehicle_h"][1] == last["vehicle_h"][1]
    with pytest.warns(UserWarning, match=r"outside the curves' levels 1\.\.4.*'b'"):
        sc = ruc.cost_state(c, {"a": 2.0, "b": 7.5}, UnitCosts())
    assert sc.clamped_edges == ("b",)
    assert sc.rows.loc[sc.rows.edge_id == "b", "clamped"].all()


def test_an_edge_missing_from_one_run_counts_as_zero_there():
    t1 = _table(1.0, 1)
    t2 = _table(1.0, 2)
    t2 = t2[~((t2.edge_id == "b") & (t2.vehicle_class == "heavy_truck"))]
    means = ruc.seed_means([(1.0, 1, t1), (1.0, 2, t2), (2.0, 1, t1), (2.0, 2, t1)])
    row = means[(means.level == 1.0) & (means.edge_id == "b")
                & (means.vehicle_class == "heavy_truck")]
    assert row["vehicle_km"].item() == pytest.approx(t1.loc[3, "vehicle_km"] / 2)
    assert (means["n_seeds"] == 2).all()


def test_cost_arithmetic_by_hand():
    car = ClassCosts(value_of_time_per_vehicle_h=10.0, repair_per_vehicle_km=0.1,
                     repair_rise_percent=((3.0, 0.0), (4.0, 10.0), (5.0, 40.0)),
                     tyre_per_vehicle_km=0.02, tyre_percent_per_m_per_km=1.0)
    unit = UnitCosts(fuel_price_per_l=2.0, car=car)
    rows = pd.DataFrame({"edge_id": ["a", "a", "a"], "vehicle_class": ["car"] * 3,
                         "iri_m_per_km": [2.0, 4.5, 6.0], "vehicle_h": [1.0, 1.0, 1.0],
                         "fuel_l": [3.0, 3.0, 3.0], "vehicle_km": [10.0, 10.0, 10.0]})
    out = ruc.cost_rows(rows, unit)
    # IRI 2: flat repair; tyres +1 %
    assert out.loc[0, "cost"] == pytest.approx(10.0 + 6.0 + 0.1 * 10 + 0.02 * 1.01 * 10)
    # IRI 4.5: repair +25 % (halfway 10..40); tyres +3.5 %
    assert out.loc[1, "repair_cost"] == pytest.approx(0.1 * 1.25 * 10)
    assert out.loc[1, "tyre_cost"] == pytest.approx(0.02 * 1.035 * 10)
    # IRI 6: beyond the last point the slope 30 %/(m/km) goes on: +70 %
    assert out.loc[2, "repair_cost"] == pytest.approx(0.1 * 1.70 * 10)
    assert (out["time_cost"] == 10.0).all() and (out["fuel_cost"] == 6.0).all()


def test_repair_is_flat_to_iri_3_then_rises_steeply():
    c = UnitCosts().car
    r = c.repair_per_km(np.array([0.5, 1.0, 2.0, 3.0, 4.0, 5.0]))
    assert np.allclose(r[:4], c.repair_per_vehicle_km)
    assert r[4] > r[3] and (r[5] - r[4]) > (r[4] - r[3])


def test_state_cost_is_the_sum_of_its_rows_and_edges_without_traffic_cost_nothing():
    c = _curves()
    unit = UnitCosts()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sc = ruc.cost_state(c, {"a": 1.0, "b": 2.0, "c": 3.0}, unit)
    assert sc.total == pytest.approx(sc.rows["cost"].sum())
    assert set(sc.rows.edge_id) == {"a", "b"}
    assert sc.by_class().sum() == pytest.approx(sc.total)
    s = c.summary(unit)
    assert set(s.level) == set(LEVELS) and math.isfinite(s["cost"].sum())


@pytest.mark.parametrize("levels, match", [
    ([], "at least two"), ([2.0], "at least two"), ([1.0, 25.0], r"levels\[1\].*25\.0"),
    ([-1.0, 2.0], r"levels\[0\].*-1\.0"), ([1.0, float("nan")], "nan"), (None, "None")])
def test_bad_levels(levels, match):
    with pytest.raises(RoadUserCostError, match=match):
        ruc.check_levels(levels)


def test_bad_states():
    c = _curves()
    with pytest.raises(RoadUserCostError, match=r"not in the network: \['zz'\]"):
        ruc.cost_state(c, {"a": 1.0, "b": 1.0, "zz": 2.0}, UnitCosts())
    with pytest.raises(RoadUserCostError, match=r"edge 'a'.*21\.0"):
        ruc.cost_state(c, {"a": 21.0, "b": 1.0}, UnitCosts())
    with pytest.raises(RoadUserCostError, match=r"no IRI for 1 edge.*\['b'\]"):
        ruc.cost_state(c, {"a": 1.0}, UnitCosts())


def test_bad_unit_costs_name_field_and_value():
    with pytest.raises(RoadUserCostError, match=r"ClassCosts\.repair_per_vehicle_km.*-1"):
        ClassCosts(15.0, -1.0)
    with pytest.raises(RoadUserCostError, match=r"UnitCosts\.fuel_price_per_l.*nan"):
        UnitCosts(fuel_price_per_l=float("nan"))
    with pytest.raises(RoadUserCostError, match="increasing IRI"):
        ClassCosts(15.0, 0.1, ((4.0, 10.0), (3.0, 0.0)))
    with pytest.raises(RoadUserCostError, match="'tram'"):
        UnitCosts().of("tram")


def test_a_section_costs_what_it_adds_to_the_state_and_scales_to_a_year():
    c = _curves()
    unit = UnitCosts()
    whole = ruc.cost_state(c, {"a": 2.0, "b": 3.0}, unit)
    a = whole.rows[whole.rows.edge_id == "a"]["cost"].sum()
    assert ruc.section_cost(c, ["a"], 2.0, unit) == pytest.approx(a)
    assert ruc.section_cost(c, "c", 2.0, unit) == 0.0  # an edge without traffic
    f = ruc.programme_cost(c, unit, {"S1": ["a", "b"]}, periods_per_year=500)
    assert f("S1", 3, 2.5) == pytest.approx(500 * ruc.section_cost(c, ["a", "b"], 2.5, unit))
    assert f("S1", 0, 4.0) > f("S1", 0, 1.0)
    with pytest.raises(RoadUserCostError, match=r"not in the network: \['q'\]"):
        ruc.programme_cost(c, unit, {"S1": ["q"]}, 500)
    with pytest.raises(RoadUserCostError, match="periods_per_year.*0"):
        ruc.programme_cost(c, unit, {"S1": ["a"]}, 0)
    with pytest.raises(RoadUserCostError, match="'S9'"):
        f("S9", 0, 2.0)
