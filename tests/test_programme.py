"""The programme solver against brute force, the old exact-fit bug, and bad input (issue 14a)."""

import itertools
import math

import numpy as np
import pytest

from sumo_mobility.maintenance import economics as eco
from sumo_mobility.maintenance import programme as pg
from sumo_mobility.maintenance.programme import (
    Programme,
    ProgrammeError,
    Section,
    Strategy,
    Treatment,
    solve,
)

N_YEARS = 5
CATALOGUE = (Treatment("reseal", 6.0, 1.6, 6.0), Treatment("overlay", 22.0, 1.2, 12.0),
             Treatment("reconstruct", 70.0, 1.0, 25.0))


def _ruc(coef):
    """A seeded synthetic road-user cost: convex in IRI, per section."""
    def cost(section, year, iri):
        a, b = coef[section.section_id]
        return a * iri + b * iri ** 2
    return cost


def random_case(seed, carry):
    """4–6 sections × 2–4 strategies × 5 years, with budgets, and often targets and conflicts.

    Returns the programme and the min_bcr to solve it with (0 or 1: at 0 a target can
    force a strategy of negative NPV in).
    """
    rng = np.random.default_rng(seed)
    n_s = int(rng.integers(4, 7))
    sections = [Section(f"S{i}", float(rng.uniform(400, 2500)), 7.0, int(rng.choice([2, 4])),
                        float(rng.uniform(1.8, 3.6)), float(rng.uniform(0.03, 0.15)))
                for i in range(n_s)]
    strategies, coef = {}, {}
    for s in sections:
        chosen, size = [()], int(rng.integers(2, 5))  # a list: a set's order would vary by run
        while len(chosen) < size:
            first = (int(rng.integers(0, N_YEARS)), CATALOGUE[int(rng.integers(0, 3))])
            works = (first,)
            if rng.random() < 0.3 and first[0] < N_YEARS - 1:
                # a second works, no rougher than the first leaves it
                smoother = [t for t in CATALOGUE if t.iri_after_m_per_km <= first[1].iri_after_m_per_km]
                works += ((int(rng.integers(first[0] + 1, N_YEARS)), smoother[int(rng.integers(len(smoother)))]),)
            if works not in chosen:
                chosen.append(works)
        strategies[s.section_id] = [Strategy(s.section_id, w) for w in chosen]
        # road-user cost scaled to the section's works, so BCRs spread around 1
        scale = s.area_m2 * float(np.exp(rng.uniform(np.log(0.3), np.log(30.0))))
        coef[s.section_id] = (scale * 0.5, scale * 0.1)
    total = sum(s.area_m2 * 22.0 for s in sections)
    budget = {t: float(total * rng.uniform(0.1, 0.6)) for t in range(N_YEARS) if rng.random() < 0.85}
    conflicts = []
    if rng.random() < 0.8:
        pairs = list(itertools.combinations([s.section_id for s in sections], 2))
        picks = rng.choice(len(pairs), size=int(rng.integers(1, 4)), replace=False)
        conflicts = [pairs[i] for i in picks]
    min_bcr = float(rng.choice([0.0, 1.0]))
    p = Programme(sections, CATALOGUE, N_YEARS, discount_rate=float(rng.uniform(0.0, 0.12)),
                  budget_by_yr=budget, carry_over=False, conflicts=conflicts,
                  road_user_cost=_ruc(coef), strategies=strategies, traffic_growth_per_yr=0.02)
    if rng.random() < 0.75:
        # Targets between the least poor share the budgets allow and the share of the best
        # programme without targets, so they bind; now and then just below the least, so
        # that some cases are infeasible.  (Drawn without carry-over, so both variants of a
        # seed share them.)
        tab = _tables(p, min_bcr)
        share = tab["poor"][tab["ok"]] / p.lane_km
        least, best = share.min(axis=0), share[np.argmax(tab["value"][tab["ok"]])]
        targets = {}
        room = [t for t in range(N_YEARS) if best[t] > least[t] + 1e-9] or list(range(N_YEARS))
        for t in rng.choice(room, size=min(len(room), int(rng.integers(1, 4))), replace=False):
            if rng.random() < 0.15 and least[t] > 0:
                targets[int(t)] = float(least[t] * 0.9)
            else:
                targets[int(t)] = float(least[t] + rng.uniform(0.0, 0.9) * (best[t] - least[t]))
        p = Programme(**{**vars(p), "max_poor_share": targets})
    return min_bcr, Programme(**{**vars(p), "carry_over": carry})


def iri_by_hand(section, strategy, n):
    out, base, t0, works = [], section.iri_m_per_km, 0, dict(strategy.works)
    for t in range(n):
        if t in works:
            base, t0 = works[t].iri_after_m_per_km, t
        out.append(base * math.exp(section.iri_rate_per_yr * (t - t0)))
    return np.array(out)


def _tables(p, min_bcr):
    """Every combination of eligible strategies: its spend, poor lane-km, NPV, feasibility.

    Costs, IRI and poor lane-km are recomputed here from the strategies; budgets with
    carry-over are checked in their cumulative form (spend to date <= budget to date),
    independent of the MILP's carry variables.  NPVs come from the appraisal.
    """
    apps = pg.appraise_all(p)
    n, km = p.period_yr, p.lane_km
    per = []
    for a in apps:
        ks = [0] + [k for k in range(1, len(a.strategies)) if a.bcr[k] >= min_bcr]
        cost = np.zeros((len(ks), n))
        works = np.zeros((len(ks), n), bool)
        poor = np.zeros((len(ks), n))
        for i, k in enumerate(ks):
            st = a.strategies[k]
            for y, tr in st.works:
                cost[i, y] += a.section.length_m * a.section.width_m * tr.unit_cost_per_m2
                works[i, y] = True
            poor[i] = (iri_by_hand(a.section, st, n) > pg.POOR_ABOVE_M_PER_KM) * a.section.length_m / 1000 * a.section.lanes
        per.append((ks, cost, works, poor, a.npv[ks]))
    combos = np.array(list(itertools.product(*[range(len(x[0])) for x in per])))
    pick = lambda i, arr: arr[combos[:, i]]
    spend = sum(pick(i, x[1]) for i, x in enumerate(per))
    poor = sum(pick(i, x[3]) for i, x in enumerate(per))
    value = sum(pick(i, x[4]) for i, x in enumerate(per))
    ok = np.ones(len(combos), bool)
    if p.budget_by_yr is not None:
        b = np.array([p.budget_by_yr.get(t, 0.0) for t in range(n)])
        tol = 1e-9 * max(b.max(), 1.0)
        if p.carry_over:
            ok &= np.all(np.cumsum(spend, axis=1) <= np.cumsum(b) + tol, axis=1)
        else:
            ok &= np.all(spend <= b + tol, axis=1)
    targeted = ok.copy()
    for t, share in (p.max_poor_share or {}).items():
        targeted &= poor[:, t] <= share * km + 1e-9
    index = {a.section.section_id: i for i, a in enumerate(apps)}
    for a, b in p.conflicts:
        ia, ib = index[a], index[b]
        clash = np.any(pick(ia, per[ia][2]) & pick(ib, per[ib][2]), axis=1)
        ok &= ~clash
        targeted &= ~clash
    strategy = np.array([[per[i][0][j] for i, j in enumerate(c)] for c in combos])
    return dict(ok=ok, feasible=targeted, poor=poor, value=value, strategy=strategy)


def brute_force(p, min_bcr=1.0):
    """(best NPV or None, the feasible choices as strategy-index tuples, best NPV unconstrained)."""
    tab = _tables(p, min_bcr)
    ok = tab["feasible"]
    best = tab["value"][ok].max() if ok.any() else None
    return best, {tuple(c) for c in tab["strategy"][ok]}, tab["value"].max()


def chosen_indices(p, result):
    apps = pg.appraise_all(p)
    return tuple(next(k for k, st in enumerate(a.strategies) if st == r.strategy)
                 for a, r in zip(apps, result.sections))


@pytest.mark.parametrize("carry", [False, True], ids=["no-carry", "carry"])
@pytest.mark.parametrize("seed", range(40))
def test_milp_matches_brute_force(seed, carry):
    min_bcr, p = random_case(seed, carry)
    best, feasible, _ = brute_force(p, min_bcr)
    if best is None:
        with pytest.raises(ProgrammeError, match=r"condition target of year \d+"):
            solve(p, min_bcr=min_bcr)
        return
    r = solve(p, min_bcr=min_bcr)
    assert r.status == "optimal"
    tol = 1e-6 * max(1.0, sum(abs(x) for a in pg.appraise_all(p) for x in a.npv))
    assert r.npv == pytest.approx(best, abs=tol)
    assert chosen_indices(p, r) in feasible


def test_the_random_cases_exercise_every_constraint():
    """Budgets bind, carry-over and targets change the optimum, some cases are infeasible."""
    binding = carry_matters = infeasible = target_binds = 0
    for seed in range(40):
        (m, p0), (_, p1) = random_case(seed, False), random_case(seed, True)
        b0, _, free = brute_force(p0, m)
        b1, _, _ = brute_force(p1, m)
        infeasible += b0 is None
        if b0 is not None:
            binding += b0 < free - 1e-6
            carry_matters += b1 > b0 + 1e-6
            untargeted = Programme(**{**vars(p0), "max_poor_share": None})
            target_binds += brute_force(untargeted, m)[0] > b0 + 1e-6
    assert min(binding, carry_matters, infeasible, target_binds) >= 3, \
        (binding, carry_matters, infeasible, target_binds)


def _one_treatment(cost_each, n, budget, min_bcr=1.0, **kw):
    """n sections, each with one treatment in year 0 costing ``cost_each``, BCR well above 1."""
    tr = Treatment("overlay", cost_each / (1234.5 * 7.3), 1.2, 12.0)
    sections = [Section(f"S{i}", 1234.5, 7.3, 2, 3.0, 0.05) for i in range(n)]
    strategies = {s.section_id: [Strategy(s.section_id, ((0, tr),))] for s in sections}
    ruc = lambda s, t, iri: 100_000.0 * iri
    p = Programme(sections, (tr,), 10, 0.06, budget_by_yr=budget, strategies=strategies,
                  road_user_cost=ruc, **kw)
    return p, solve(p, min_bcr=min_bcr)


def test_exact_budget_fit_funds_all_three():
    # The old bug: three treatments of 100,000 each under a budget of 300,000.
    p, r = _one_treatment(100_000.0, 3, {0: 300_000.0})
    assert [s.strategy.name for s in r.sections] == ["overlay@0"] * 3
    assert r.spend_by_yr[0] == pytest.approx(300_000.0, rel=1e-12)
    assert r.budget_use_by_yr[0] == pytest.approx(1.0, rel=1e-12)
    # ... and one unit less funds two.
    _, r = _one_treatment(100_000.0, 3, {0: 299_999.0})
    assert sum(not s.strategy.is_do_nothing for s in r.sections) == 2


def _two_sections(bcr_weak_ruc=0.8):
    """S0's overlay has BCR ≈ 2.5, S1's ≈ bcr_weak_ruc; money for both."""
    tr = Treatment("overlay", 10.0, 1.0, 5.0)  # worn out by the end: no residual value
    sections = [Section("S0", 1000.0, 10.0, 2, 3.0, 0.0), Section("S1", 1000.0, 10.0, 2, 3.0, 0.0)]
    strategies = {s.section_id: [Strategy(s.section_id, ((0, tr),))] for s in sections}
    # rate 0: PV capital 100,000; benefit = 2 IRI × slope × 5 years
    slope = {"S0": 25_000.0, "S1": 10_000.0 * bcr_weak_ruc}
    ruc = lambda s, t, iri: slope[s.section_id] * iri
    return sections, (tr,), strategies, ruc


def test_bcr_below_one_is_not_funded_with_budget_to_spare():
    sections, cat, strategies, ruc = _two_sections(0.8)
    p = Programme(sections, cat, 5, 0.0, budget_by_yr={0: 1e9}, strategies=strategies,
                  road_user_cost=ruc)
    apps = pg.appraise_all(p)
    assert apps[0].bcr[1] == pytest.approx(2.5) and apps[1].bcr[1] == pytest.approx(0.8)
    r = solve(p)
    assert r.strategy_by_section["S0"].name == "overlay@0"
    assert r.strategy_by_section["S1"].is_do_nothing
    assert r.bcr == pytest.approx(2.5)


def test_min_bcr_excludes_and_a_target_can_force_a_weak_strategy():
    sections, cat, strategies, ruc = _two_sections(1.2)
    base = dict(sections=sections, catalogue=cat, period_yr=5, discount_rate=0.0,
                strategies=strategies, road_user_cost=ruc)
    assert solve(Programme(**base)).strategy_by_section["S1"].name == "overlay@0"
    assert solve(Programme(**base), min_bcr=1.5).strategy_by_section["S1"].is_do_nothing
    # A target of no poor lane-km needs both overlays; a BCR-0.8 one only with min_bcr=0.
    sections, cat, strategies, ruc = _two_sections(0.8)
    p = Programme(sections, cat, 5, 0.0, strategies=strategies, road_user_cost=ruc,
                  max_poor_share={0: 0.0})
    with pytest.raises(ProgrammeError, match=r"year 0 \(at most 0.0% of lane-km poor\).*"
                                             r"least poor share that year is 50.0%.*min_bcr=0"):
        solve(p)
    r = solve(p, min_bcr=0.0)
    assert all(s.strategy.name == "overlay@0" for s in r.sections)
    assert r.npv == pytest.approx(150_000.0 - 20_000.0)


def test_alternatives_table_has_the_incremental_bcr():
    sections, cat, strategies, ruc = _two_sections(0.8)
    strategies["S0"].append(Strategy("S0", ((2, cat[0]),)))
    r = solve(Programme(sections, cat, 5, 0.0, strategies=strategies, road_user_cost=ruc))
    t = r.alternatives("S0")
    # cost order: do-nothing (0), overlay@2 and overlay@0 (both 100,000 at rate 0)
    assert t.strategy.tolist() == ["do-nothing", "overlay@0", "overlay@2"]
    assert t.ibcr[1] == pytest.approx(2.5) and t.defender[1] == "do-nothing"
    assert t.chosen.tolist() == [False, True, False]
    assert not r.alternatives("S1").eligible[1]
    with pytest.raises(ProgrammeError, match="no section 'S9'"):
        r.alternatives("S9")


def test_appraisal_by_hand():
    """NPV, BCR, residual value and EIRR of one strategy, computed line by line."""
    tr = Treatment("overlay", 20.0, 1.0, 10.0)
    s = Section("A", 1000.0, 5.0, 2, 3.0, 0.1)
    rate, n = 0.05, 6
    ruc = lambda sec, t, iri: 20_000.0 * iri
    p = Programme([s], (tr,), n, rate, road_user_cost=ruc, routine_cost_per_lane_km_yr=lambda iri: 50.0 * iri,
                  traffic_growth_per_yr=0.03, strategies={"A": [Strategy("A", ((2, tr),))]})
    a = pg.appraise_all(p)[0]
    t = np.arange(n)
    dn = 3.0 * np.exp(0.1 * t)
    w = np.where(t < 2, dn, 1.0 * np.exp(0.1 * (t - 2)))
    assert a.iri[0] == pytest.approx(dn) and a.iri[1] == pytest.approx(w)
    saving = 20_000.0 * (dn - w) * 1.03 ** t + 50.0 * 2.0 * (dn - w)  # 2 lane-km
    cost = 1000.0 * 5.0 * 20.0
    residual = cost * (1 - (n - 2) / 10.0)
    pv_b = sum(saving / 1.05 ** t) + residual / 1.05 ** n
    pv_c = cost / 1.05 ** 2
    assert a.residual[1] == pytest.approx(residual)
    assert a.npv[1] == pytest.approx(pv_b - pv_c, rel=1e-12)
    assert a.bcr[1] == pytest.approx(pv_b / pv_c, rel=1e-12)
    r = solve(p)
    assert r.sections[0].strategy.name == "overlay@2"
    flows = np.append(saving - np.where(t == 2, cost, 0.0), residual)
    assert r.sections[0].eirr == pytest.approx(eco.eirr(flows).rate, abs=1e-10)
    assert eco.npv(flows, np.zeros(n + 1), r.sections[0].eirr) == pytest.approx(0.0, abs=1e-6)


def test_carry_over_lets_a_later_year_spend_an_earlier_years_money():
    tr = Treatment("overlay", 15.0, 1.0, 12.0)  # 150,000 on the section
    s = Section("A", 1000.0, 10.0, 2, 3.0, 0.05)
    kw = dict(strategies={"A": [Strategy("A", ((1, tr),))]},
              road_user_cost=lambda sec, t, iri: 100_000.0 * iri, budget_by_yr={0: 100_000.0, 1: 100_000.0})
    assert solve(Programme([s], (tr,), 5, 0.05, **kw)).sections[0].strategy.is_do_nothing
    r = solve(Programme([s], (tr,), 5, 0.05, carry_over=True, **kw))
    assert r.sections[0].strategy.name == "overlay@1"
    assert r.available_by_yr[:2] == (100_000.0, 200_000.0)
    assert r.carry_out_by_yr[:2] == (100_000.0, 50_000.0)


def test_conflicting_sections_are_not_treated_in_the_same_year():
    tr = Treatment("overlay", 15.0, 1.0, 12.0)
    sections = [Section(x, 1000.0, 10.0, 2, 3.0, 0.05) for x in ("A", "B")]
    strategies = {x: [Strategy(x, ((y, tr),)) for y in range(3)] for x in ("A", "B")}
    kw = dict(strategies=strategies, road_user_cost=lambda sec, t, iri: 100_000.0 * iri)
    r = solve(Programme(sections, (tr,), 5, 0.05, **kw))
    assert [s.strategy.name for s in r.sections] == ["overlay@0", "overlay@0"]
    r = solve(Programme(sections, (tr,), 5, 0.05, conflicts=[("A", "B")], **kw))
    assert sorted(s.strategy.name for s in r.sections) == ["overlay@0", "overlay@1"]


def test_result_reports_condition_shares_and_solver_state():
    tr = Treatment("overlay", 15.0, 1.0, 12.0)
    sections = [Section("A", 1000.0, 10.0, 2, 3.0, 0.0), Section("B", 3000.0, 10.0, 2, 2.0, 0.0),
                Section("C", 1000.0, 10.0, 2, 1.2, 0.0, aadt_veh_per_day=100.0)]
    p = Programme(sections, (tr,), 4, 0.05, road_user_cost=lambda s, t, iri: 100_000.0 * iri,
                  strategies={"A": [Strategy("A", ((1, tr),))], "B": [Strategy("B")],
                              "C": [Strategy("C")]})
    r = solve(p)
    # 10 lane-km: A (2) poor until its overlay in year 1, B (6) fair, C (2) good
    assert r.poor_share_do_nothing_by_yr == pytest.approx((0.2,) * 4)
    assert r.poor_share_by_yr == pytest.approx((0.2, 0.0, 0.0, 0.0))
    assert r.good_share_by_yr == pytest.approx((0.2, 0.4, 0.4, 0.4))
    assert r.fair_share_by_yr == pytest.approx((0.6,) * 4)
    assert r.status == "optimal" and r.mip_gap <= 1e-6 and r.solve_time_s >= 0
    assert not r.placeholder_road_user_cost
    assert math.isnan(r.sections[1].bcr) and "do-nothing" in r.sections[1].eirr_reason
    assert math.isinf(r.budget_by_yr[0]) and len(r.years_table()) == 4


def test_placeholder_road_user_cost_is_flagged_and_linear():
    s = Section("A", 2000.0, 7.0, 2, 2.0, 0.05, aadt_veh_per_day=1000.0)
    vkm = 1000.0 * 365 * 2.0
    assert pg.placeholder_road_user_cost(s, 0, 3.0) == pytest.approx(
        vkm * (pg.PLACEHOLDER_RUC_PER_VEH_KM + 3.0 * pg.PLACEHOLDER_RUC_PER_VEH_KM_PER_IRI))
    r = solve(Programme([s], CATALOGUE, 10, 0.06))
    assert r.placeholder_road_user_cost


def test_enumeration_counts_windows_and_skips_rougher_works():
    s = Section("A", 1000.0, 7.0, 2, 1.5, 0.1)  # reseal (1.6) is rougher until year 1
    got, skipped = pg.enumerate_strategies(s, CATALOGUE, 5)
    assert skipped == 1 and len(got) == 1 + 3 * 5 - 1
    assert not any(st.works == ((0, CATALOGUE[0]),) for st in got)
    got, _ = pg.enumerate_strategies(s, CATALOGUE, 5, windows={"reconstruct": (3, 9)})
    assert sorted(y for st in got for y, t in st.works if t.name == "reconstruct") == [3, 4]
    two, _ = pg.enumerate_strategies(s, CATALOGUE[1:], 3, max_works=2)
    # overlay/reconstruct in 3 years: 6 singles, and pairs in later years no rougher after
    assert len(two) == 1 + 6 + len([1 for (y1, a), (y2, b) in itertools.product(
        itertools.product(range(3), CATALOGUE[1:]), repeat=2) if y2 > y1 and
        b.iri_after_m_per_km <= a.iri_after_m_per_km * math.exp(0.1 * (y2 - y1))])


# --- bad input: each names the entry and the value -------------------------------------

def _small(**kw):
    s = [Section("S1", 1000.0, 7.0, 2, 3.0, 0.05), Section("S2", 800.0, 7.0, 2, 2.5, 0.05)]
    return Programme(**{**dict(sections=s, catalogue=CATALOGUE, period_yr=15, discount_rate=0.06), **kw})


def test_budget_year_outside_the_period():
    with pytest.raises(ProgrammeError, match=r"budget_by_yr: year 15 is outside the analysis "
                                             r"period, years 0\.\.14"):
        _small(budget_by_yr={0: 1e5, 15: 1e5})


def test_treatment_cost_not_positive():
    with pytest.raises(ProgrammeError, match=r"Treatment\('free'\)\.unit_cost_per_m2 must be a "
                                             r"finite number > 0, got 0\.0"):
        Treatment("free", 0.0, 1.0, 10.0)
    with pytest.raises(ProgrammeError, match=r"unit_cost_per_m2 .*got -5"):
        Treatment("paid", -5, 1.0, 10.0)


def test_explicit_strategy_making_a_section_rougher():
    tr = Treatment("reseal", 6.0, 2.8, 6.0)
    p = _small(strategies={"S2": [Strategy("S2", ((1, tr),))]})
    with pytest.raises(ProgrammeError, match=r"section 'S2', strategy 'reseal@1': treatment "
                                             r"'reseal' in year 1 leaves IRI 2.8 m/km, rougher "
                                             r"than the 2.628 m/km"):
        solve(p)


def test_section_with_no_strategies():
    with pytest.raises(ProgrammeError, match=r"section 'S2' has no strategies"):
        _small(strategies={"S2": []})


def test_window_that_never_opens():
    with pytest.raises(ProgrammeError, match=r"windows\[\('S1', 'overlay'\)\]: the window of "
                                             r"treatment 'overlay' for section 'S1', \(15, 20\), "
                                             r"never opens inside the analysis period, years 0\.\.14"):
        _small(windows={("S1", "overlay"): (15, 20)})
    with pytest.raises(ProgrammeError, match=r"section 'S1': the window of treatment 'reseal', "
                                             r"\(-3, -1\), never opens"):
        pg.enumerate_strategies(_small().sections[0], CATALOGUE, 15, windows={"reseal": (-3, -1)})


@pytest.mark.parametrize("how", ["solve", "check_targets"])
def test_targets_no_programme_can_meet_name_the_year(how):
    """solve and check_targets (the feasibility check before any run) say the same."""
    run = (lambda p: solve(p, min_bcr=0.0)) if how == "solve" else \
        (lambda p: pg.check_targets(p, min_bcr=0.0))
    # Every treatment is barred before year 2, so in year 1 S1 (2 of the 3.6 lane-km) is poor.
    p = _small(windows={"reseal": (2, 14), "overlay": (2, 14), "reconstruct": (2, 14)},
               max_poor_share={1: 0.2, 5: 0.2}, routine_cost_per_lane_km_yr=0.0)
    with pytest.raises(ProgrammeError, match=r"target of year 1 \(at most 20.0% of lane-km "
                                             r"poor\) can't be met.*least poor share that year is "
                                             r"55.6%"):
        run(p)
    # Possible in year 5, but not with 1,000 a year.
    p = _small(max_poor_share={5: 0.2}, budget_by_yr={t: 1000.0 for t in range(15)})
    with pytest.raises(ProgrammeError, match=r"target of year 5 .* within the budgets and "
                                             r"conflicts: the least poor share they allow that "
                                             r"year is 100.0%"):
        run(p)
    # ... and with the money it is possible: check_targets passes where solve solves
    p = _small(max_poor_share={5: 0.2})
    run(p)


def test_targets_each_possible_but_not_together_name_the_year():
    # Year 1 needs the reseal (the only works by then); it wears out fast, so year 3 needs
    # the overlay; a section takes one strategy.
    reseal, overlay = Treatment("reseal", 5.0, 2.0, 5.0), Treatment("overlay", 20.0, 1.0, 12.0)
    s = Section("A", 1000.0, 7.0, 2, 3.0, 0.3)
    p = Programme([s], (reseal, overlay), 5, 0.05, max_poor_share={1: 0.0, 3: 0.0},
                  strategies={"A": [Strategy("A", ((1, reseal),)), Strategy("A", ((3, overlay),))]})
    with pytest.raises(ProgrammeError, match=r"target of year 3 \(at most 0.0% of lane-km poor\) "
                                             r"can't be met together with those of years \[1\]"):
        solve(p, min_bcr=0.0)
    assert solve(Programme(**{**vars(p), "max_poor_share": {1: 0.0}}), min_bcr=0.0) \
        .sections[0].strategy.name == "reseal@1"


def test_a_time_limited_solve_reports_its_state():
    min_bcr, p = random_case(3, True)
    r = solve(p, min_bcr=min_bcr, time_limit_s=30.0)
    assert r.status == "optimal" and r.mip_gap == pytest.approx(0.0, abs=1e-9)
    with pytest.raises(ProgrammeError, match=r"time_limit_s must be a finite number > 0, got 0"):
        solve(p, time_limit_s=0)


@pytest.mark.parametrize("kw, match", [
    (dict(period_yr=0), r"Programme.period_yr must be an integer >= 1, got 0"),
    (dict(discount_rate=float("nan")), r"Programme.discount_rate must be a finite number > -1"),
    (dict(budget_by_yr={2: -1.0}), r"budget_by_yr\[2\] must be a finite number >= 0, got -1.0"),
    (dict(max_poor_share=1.5), r"max_poor_share\[0\] is a fraction of the lane-km, 0..1, got 1.5"),
    (dict(conflicts=[("S1", "S9")]), r"conflicts: \('S1', 'S9'\) names section 'S9'"),
    (dict(windows={"resurf": (0, 3)}), r"windows\['resurf'\]: treatment 'resurf' is not in the catalogue"),
])
def test_other_bad_programme_input(kw, match):
    with pytest.raises(ProgrammeError, match=match):
        _small(**kw)


def test_bad_section_values_name_the_field():
    with pytest.raises(ProgrammeError, match=r"Section\('X'\)\.length_m must be a finite number > 0, got 0"):
        Section("X", 0, 7.0, 2, 2.0, 0.05)
    with pytest.raises(ProgrammeError, match=r"Section\('X'\)\.lanes must be an integer >= 1, got 1.5"):
        Section("X", 100.0, 7.0, 1.5, 2.0, 0.05)


def test_poor_band_is_fhwas_170_in_per_mi():
    assert pg.POOR_ABOVE_M_PER_KM == pytest.approx(2.68, abs=0.005)
    assert pg.GOOD_BELOW_M_PER_KM == pytest.approx(1.50, abs=0.005)


@pytest.mark.parametrize("seed", range(12))
def test_select_works_is_the_one_year_programme(seed):
    """prioritize's package (select_works) and the programme's solve agree on programmes of
    one year with one works per section, conflicts included."""
    rng = np.random.default_rng(100 + seed)
    n = int(rng.integers(5, 12))
    sections = [Section(f"S{i}", float(rng.uniform(300, 2000)), 7.0, 2,
                        float(rng.uniform(2.0, 5.0)), 0.05) for i in range(n)]
    tr = Treatment("overlay", 22.0, 1.2, 12.0)
    strategies = {s.section_id: [Strategy(s.section_id, ((0, tr),))] for s in sections}
    coef = {s.section_id: (s.area_m2 * float(rng.uniform(0.5, 8.0)), 0.0) for s in sections}
    budget = float(sum(s.cost_of(tr) for s in sections) * rng.uniform(0.2, 0.7))
    pairs = list(itertools.combinations(range(n), 2))
    conflicts = [pairs[i] for i in rng.choice(len(pairs), size=3, replace=False)]
    p = Programme(sections, (tr,), 1, 0.06, budget_by_yr={0: budget}, strategies=strategies,
                  road_user_cost=_ruc(coef),
                  conflicts=[(f"S{a}", f"S{b}") for a, b in conflicts])
    r = solve(p, min_bcr=1.0)
    want = [i for i, s in enumerate(r.sections) if not s.strategy.is_do_nothing]
    apps = pg.appraise_all(p)
    npv = np.array([a.npv[1] if a.bcr[1] >= 1.0 else 0.0 for a in apps])
    cost = np.array([a.pv_capital[1] for a in apps])
    got = pg.select_works(npv, cost, budget, conflicts)
    assert got == want
    assert cost[got].sum() <= budget


def test_select_works_rejects_mismatched_input():
    with pytest.raises(pg.ProgrammeError, match="same length"):
        pg.select_works([1.0, 2.0], [1.0], 10.0)
    with pytest.raises(pg.ProgrammeError, match="budget"):
        pg.select_works([1.0], [1.0], -1.0)
