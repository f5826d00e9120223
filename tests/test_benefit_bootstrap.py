"""The benefit bootstrap against the curves it resamples (no SUMO: seeded level tables)."""

import numpy as np
import pandas as pd
import pytest

from sumo_mobility.maintenance import programme as pg
from sumo_mobility.maintenance import road_user_cost as ruc
from sumo_mobility.studies import benefit_bootstrap as bb

LEVELS = (1.0, 3.0, 6.0)
EDGES = {"A": ("a1", "a2"), "B": ("b1",)}


def level_tables(seeds, slope_by_edge, noise, rng_seed=0):
    """Energy tables per (level, seed): vehicle-hours rising with IRI at each edge's slope,
    plus seed noise shared across levels (as one seed's demand is)."""
    rng = np.random.default_rng(rng_seed)
    out = []
    for seed in seeds:
        shift = {e: rng.normal(0, noise) for e in slope_by_edge}
        for lv in LEVELS:
            rows = []
            for e, slope in slope_by_edge.items():
                wobble = rng.normal(0, noise)  # the part of the noise not shared by levels
                for cls, n in (("car", 100.0), ("heavy_truck", 10.0)):
                    rows.append({"edge_id": e, "vehicle_class": cls,
                                 "vehicle_h": n * (1 + slope * lv + shift[e] + wobble),
                                 "fuel_l": n * 0.1 * (1 + 0.01 * lv), "vehicle_km": n})
            if seed == seeds[0] and lv == LEVELS[0]:
                rows = rows[1:]  # an edge and class without traffic in one run: counts 0
            out.append((lv, seed, pd.DataFrame(rows)))
    return out


def test_a_sections_sum_costs_what_the_curves_cost_row_by_row():
    tables = level_tables((1, 2, 3), {"a1": 0.05, "a2": 0.02, "b1": 0.0}, 0.01)
    curves = ruc.build_curves(ruc.seed_means(tables), ("a1", "a2", "b1"))
    sums = bb.section_sums(tables, EDGES)
    unit = ruc.UnitCosts()
    iri = np.array([0.5, 1.0, 2.2, 4.7, 6.0, 9.0])  # outside the levels too
    for s, sid in enumerate(sums.sections):
        got = bb.cost_at(sums.mean()[:, s], sums.levels, sums.classes, iri, unit)
        mask = curves.keys["edge_id"].isin(EDGES[sid]).to_numpy()
        want = []
        for x in iri:  # row by row, as the curves cost a network state
            rows, _ = curves.at(np.full(len(curves.keys), x))
            want.append(float(ruc.cost_rows(rows[mask], unit)["cost"].sum()))
        assert got == pytest.approx(want, rel=1e-12)
        assert [ruc.section_cost(curves, EDGES[sid], float(x), unit) for x in iri] == \
            pytest.approx(want, rel=1e-12)


def _programme(tables, sums, unit):
    curves = ruc.build_curves(ruc.seed_means(tables), ("a1", "a2", "b1"))
    sections = [pg.Section("A", 800.0, 7.0, 2, 4.0, 0.05), pg.Section("B", 800.0, 7.0, 2,
                                                                       4.0, 0.05)]
    tr = pg.Treatment("overlay", 1.0, 1.0, 10.0)
    p = pg.Programme(sections, (tr,), 5, 0.05, traffic_growth_per_yr=0.02,
                     budget_by_yr={0: 1e9},
                     strategies={s.section_id: [pg.Strategy(s.section_id, ((0, tr),))]
                                 for s in sections},
                     road_user_cost=ruc.programme_cost(curves, unit, EDGES, 300.0))
    return pg.solve(p, min_bcr=0.0)


def test_intervals_hold_the_estimate_and_tell_signal_from_noise():
    """Section A's vehicle-hours rise with IRI well above the seed noise; section B's don't
    rise at all: A's benefit is told from zero, B's isn't, and each interval holds the
    estimate from all seeds."""
    seeds = tuple(range(1, 7))
    tables = level_tables(seeds, {"a1": 0.05, "a2": 0.05, "b1": 0.0}, 0.01)
    sums, unit = bb.section_sums(tables, EDGES), ruc.UnitCosts()
    r = _programme(tables, sums, unit)
    b = bb.intervals(r, sums, unit, 0.05, 0.02, 300.0).set_index("section_id")
    for sid in "AB":
        assert b.loc[sid, "pv_benefit_low"] <= b.loc[sid, "pv_benefit"] \
            <= b.loc[sid, "pv_benefit_high"]
    assert b.loc["A", "benefit_distinguishable"]
    assert not b.loc["B", "benefit_distinguishable"]
    assert b.loc["B", "pv_road_user_saving_low"] < 0 < b.loc["B", "pv_road_user_saving_high"]
    # the residual value is in the benefit, not in the road-user saving the test is made on
    for sid in "AB":
        assert b.loc[sid, "pv_benefit"] - b.loc[sid, "pv_road_user_saving"] == pytest.approx(
            b.loc[sid, "pv_benefit_low"] - b.loc[sid, "pv_road_user_saving_low"])
        assert b.loc[sid, "pv_benefit"] > b.loc[sid, "pv_road_user_saving"]
    # the same study, the same intervals
    again = bb.intervals(r, sums, unit, 0.05, 0.02, 300.0).set_index("section_id")
    pd.testing.assert_frame_equal(b, again)


def test_one_seed_gives_no_interval():
    tables = level_tables((1,), {"a1": 0.05, "a2": 0.05, "b1": 0.05}, 0.01)
    sums, unit = bb.section_sums(tables, EDGES), ruc.UnitCosts()
    b = bb.intervals(_programme(tables, sums, unit), sums, unit, 0.05, 0.02, 300.0)
    assert b["pv_benefit_low"].isna().all() and not b["benefit_distinguishable"].any()
    assert (b["note"] == "one seed: no interval").all()


def test_a_missing_seed_at_a_level_is_refused():
    tables = level_tables((1, 2), {"a1": 0.05, "a2": 0.05, "b1": 0.0}, 0.01)[:-1]
    with pytest.raises(ruc.RoadUserCostError, match="every level needs every seed"):
        bb.section_sums(tables, EDGES)
