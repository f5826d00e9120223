"""Economics against cases computable by hand (issue 14, part a)."""

import math

import numpy as np
import pytest

from sumo_mobility.maintenance import economics as eco


def test_discount_factors_year_zero_is_undiscounted():
    assert eco.discount_factors(0.10, 3) == pytest.approx([1.0, 1 / 1.1, 1 / 1.21], rel=1e-15)
    assert eco.discount_factors(0.0, 4).tolist() == [1.0, 1.0, 1.0, 1.0]


def test_present_value_at_rate_zero_is_the_sum():
    flows = [-300.0, 20.5, 70.25, 1e4, -3.0]
    assert eco.present_value(flows, 0.0) == pytest.approx(sum(flows), rel=1e-15)


def test_present_value_and_npv_by_hand():
    # 121 two years out at 10 % is worth 100 today; 110 one year out too.
    assert eco.present_value([0, 0, 121], 0.10) == pytest.approx(100.0, rel=1e-14)
    assert eco.npv([0, 110], [100, 0], 0.10) == pytest.approx(0.0, abs=1e-12)
    assert eco.npv([0, 0, 242], [100, 0, 0], 0.10) == pytest.approx(100.0, rel=1e-14)


@pytest.mark.parametrize("flows, rate", [
    ([-100, 110], 0.10),
    ([-100, 0, 121], 0.10),
    ([-1, 1, 1], (1 + math.sqrt(5)) / 2 - 1),  # x = 1/(1+r) solves x² + x − 1 = 0
    ([-1000, 0, 0, 0, 0, 1000 * 1.5 ** 5], 0.5),
])
def test_eirr_of_flows_with_a_known_rate(flows, rate):
    e = eco.eirr(flows)
    assert e.rate == pytest.approx(rate, abs=1e-10)
    assert e.reason == ""


def test_eirr_of_an_annuity():
    # Pay P now, receive A for 10 years where P is the annuity's PV at 7 %: the EIRR is 7 %.
    a, r, n = 1000.0, 0.07, 10
    p = a * (1 - (1 + r) ** -n) / r
    assert eco.eirr([-p] + [a] * n).rate == pytest.approx(r, abs=1e-10)


@pytest.mark.parametrize("flows, why", [
    ([10, 20, 30], "no flow is negative"),
    ([-10, -20, 0], "no flow is positive"),
    ([0, 0, 0], "all flows are zero"),
    ([-100, 1], "does not change sign"),  # its rate, −99 %, is below the bracket
])
def test_eirr_without_a_root_is_nan_with_a_reason(flows, why):
    e = eco.eirr(flows)
    assert math.isnan(e.rate)
    assert why in e.reason


def test_eirr_with_two_roots_reports_the_lowest_and_says_so():
    # −1 + 5x − 6x² = 0 at x = 1/2 and 1/3: rates of 100 % and 200 %.
    e = eco.eirr([-1, 5, -6])
    assert e.rate == pytest.approx(1.0, abs=1e-10)
    assert "2 rates" in e.reason and "200.0000%" in e.reason


def test_bcr_and_npv_per_cost():
    assert eco.bcr(150.0, 100.0) == 1.5
    assert eco.bcr(5.0, 0.0) == math.inf
    assert math.isnan(eco.bcr(0.0, 0.0))
    with pytest.raises(ValueError, match="pv_costs"):
        eco.bcr(1.0, -1.0)
    assert eco.npv_per_cost(50.0, 100.0) == 0.5
    assert math.isnan(eco.npv_per_cost(0.0, 0.0))


def test_bad_rate_is_an_error_naming_it():
    with pytest.raises(ValueError, match="rate must be a finite number > -1.*-1.5"):
        eco.discount_factors(-1.5, 3)


def test_incremental_bcr_by_hand():
    # costs and benefits (PV) of do-nothing and three alternatives, in cost order.
    chosen, steps = eco.incremental_bcr([0, 100, 250, 300], [0, 180, 400, 410])
    assert [(s.challenger, s.defender) for s in steps] == [(1, 0), (2, 1), (3, 2)]
    assert [s.ibcr for s in steps] == pytest.approx([1.8, 220 / 150, 0.2])
    assert [s.accepted for s in steps] == [True, True, False]
    assert chosen == 2


def test_incremental_bcr_compares_with_the_defender_not_the_previous():
    # 1 fails against do-nothing (0.9), so 2 is compared with do-nothing: 260/200 = 1.3.
    chosen, steps = eco.incremental_bcr([200, 0, 100], [260, 0, 90])
    assert [(s.challenger, s.defender) for s in steps] == [(2, 1), (0, 1)]
    assert steps[1].ibcr == pytest.approx(1.3)
    assert chosen == 0


def test_incremental_bcr_at_threshold_one_picks_the_largest_npv():
    rng = np.random.default_rng(7)
    for _ in range(200):
        c = np.concatenate([[0.0], rng.uniform(10, 1000, 5)])
        b = np.concatenate([[0.0], c[1:] * rng.uniform(0.3, 2.5, 5)])
        chosen, _ = eco.incremental_bcr(c, b)
        assert chosen == int(np.argmax(b - c))


def test_residual_value_is_straight_line():
    assert eco.residual_value(1000.0, 10.0, 4.0) == pytest.approx(600.0)
    assert eco.residual_value(1000.0, 10.0, 0.0) == 1000.0
    assert eco.residual_value(1000.0, 10.0, 12.0) == 0.0
    with pytest.raises(ValueError, match="service_life_yr > 0"):
        eco.residual_value(1000.0, 0.0, 1.0)


def test_eirr_stays_inside_the_bracket_it_is_given():
    from sumo_mobility.maintenance import economics as eco
    r = eco.eirr([-100.0, 155.0], bracket=(0.6, 1.0))  # the root, 55 %, is outside
    assert r.rate != r.rate and "60%" in r.reason
