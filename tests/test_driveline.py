import numpy as np
import pytest
from scipy import signal

from sumo_mobility.model import driveline, presets
from sumo_mobility.model.params import ModelParams
from sumo_mobility.paper import calibration


@pytest.mark.parametrize("name", presets.names())
def test_chain_static_gain_is_the_product_of_the_stages(name):
    p = presets.get(name)
    parts = [driveline.static_gain(tf) for tf in driveline.stages(p).values()]
    assert driveline.static_gain(driveline.chain_tf(p)) == pytest.approx(np.prod(parts), rel=1e-12)
    assert p.chain_static_gain == pytest.approx(np.prod(parts), rel=1e-12)


def test_state_space_chain_equals_the_transfer_function_chain():
    p = presets.get("paper")
    a, b, c = driveline.chain_state_space(p)
    t = np.linspace(0, 3, 301)
    _, y_ss = signal.step((a, b[:, None], c[None, :], np.zeros((1, 1))), T=t)
    _, y_tf = signal.step(driveline.chain_tf(p), T=t)
    assert np.allclose(y_ss, y_tf, rtol=1e-8, atol=1e-6 * y_tf.max())


def test_table1_reproduced_within_2_percent_every_row(paper_tables):
    k, err = calibration.chain_gain_fit(paper_tables.table1)
    assert np.all(np.abs(err) <= 0.02), err
    # the shipped presets carry that gain
    for name in presets.names():
        ft = presets.get(name).chain_static_gain * paper_tables.table1["pedal_force_N"]
        rel = ft / paper_tables.table1["tractive_force_N"] - 1
        assert np.all(np.abs(rel) <= 0.02), (name, rel.tolist())


def _settling_time(tf, band=0.02):
    t = np.linspace(0, 5, 50001)
    _, y = signal.step(tf, T=t)
    final = driveline.static_gain(tf)
    outside = np.flatnonzero(np.abs(y - final) > band * abs(final))
    return t[outside[-1] + 1]


def test_time_constants_are_physically_plausible():
    p = presets.get("paper")
    assert _settling_time(driveline.governor_tf(p)) < 0.6  # "well under a second"
    assert 0.1 <= p.engine.lag_s <= 0.9  # an engine lag of tenths of a second
    assert _settling_time(driveline.chain_tf(p)) < 2.0


def test_literal_reading_steady_speed_ignores_force_and_iri():
    from sumo_mobility.model.mobility import mobility_tf, steady_speed_paper_m_s
    p = ModelParams()
    for iri, ft in [(2.0, 4500.0), (3.5, 17750.0), (6.0, 9000.0)]:
        assert ft * driveline.static_gain(mobility_tf(p, iri, ft)) == pytest.approx(
            steady_speed_paper_m_s(p), rel=1e-12)
