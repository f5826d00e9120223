import numpy as np
import pytest
from scipy import signal

from sumo_mobility.model import presets
from sumo_mobility.model.mobility import ACCEL, N_STATES, SPEED, full_system
from sumo_mobility.model.params import READINGS, ModelParams
from sumo_mobility.model.response import event_times, stepped_times
from sumo_mobility.model.stepper import DiscreteBank, correct_speed, initial_state, step


def _model(reading):
    base = presets.get("distance")
    return base.with_values(reading=reading, mass_kg=1500.0, drag_coefficient=0.6)


@pytest.mark.parametrize("reading", READINGS)
@pytest.mark.parametrize("dt", [1.0, 0.1])
def test_discrete_step_matches_lsim_at_the_sample_times(reading, dt):
    p, iri, pedal = _model(reading), 3.0, 120.0
    a, b = full_system(p, iri, pedal)
    t = np.arange(0, 40 + dt / 2, dt)
    _, y, _ = signal.lsim((a, b[:, None], np.eye(N_STATES), np.zeros((N_STATES, 1))),
                          np.full(t.size, pedal), t)
    bank = DiscreteBank.build([p], [iri], [pedal], dt)
    row = bank.index([0], [0], [0])
    z, got = initial_state(1), [np.zeros(N_STATES)]
    for _ in t[1:]:
        z = step(bank, z, row, np.array([pedal]))
        got.append(z[0])
    scale = np.abs(y).max(axis=0) + 1e-12
    assert np.max(np.abs(np.array(got) - y) / scale) < 1e-8


def test_batch_rows_are_independent_vehicles():
    models = [presets.get("distance"), presets.get("paper")]
    iri, ped = np.array([2.0, 3.5, 2.0, 6.0]), np.array([50.0, 200.0, 130.0, 80.0])
    which = np.array([0, 1, 1, 0])
    bank = DiscreteBank.build(models, iri, ped, 0.5)
    rows = bank.index(which, bank.iri_index(iri), bank.pedal_index(ped))
    z = initial_state(4)
    for _ in range(30):
        z = step(bank, z, rows, ped)
    for i in range(4):
        one = DiscreteBank.build([models[which[i]]], [iri[i]], [ped[i]], 0.5)
        zi = initial_state(1)
        for _ in range(30):
            zi = step(one, zi, np.array([0]), ped[i:i + 1])
        assert np.allclose(z[i], zi[0], rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("name", presets.names())
def test_1000m_time_does_not_depend_on_the_step(name):
    p = presets.get(name)
    iri = np.repeat([2.0, 3.0, 3.5], 4)
    ped = np.tile([50.0, 100.0, 150.0, 200.0], 3)
    times = np.array([stepped_times([p] * 12, iri, ped, dt) for dt in (1.0, 0.5, 0.1, 0.01)])
    assert np.all(np.isfinite(times))
    assert np.ptp(times, axis=0).max() < 0.01  # the tolerance
    exact = event_times([p] * 12, iri, ped, settling=[False] * 12)
    assert np.abs(times - exact).max() < 0.01


def test_explicit_euler_would_be_unstable_at_one_second():
    # The reason the stepper is exact: the spectral radius of I + A·dt exceeds 1.
    a, _ = full_system(presets.get("distance"), 3.0, 100.0)
    assert np.max(np.abs(np.linalg.eigvals(np.eye(N_STATES) + a * 1.0))) > 1.0


def _run_with_switch(p, dt, t_switch=20.0, t_end=40.0, pedal=150.0):
    bank = DiscreteBank.build([p], [2.0, 3.5], [pedal], dt)
    smooth, rough = bank.index([0], [0], [0]), bank.index([0], [1], [0])
    z, out = initial_state(1), [initial_state(1)[0]]
    for k in range(int(round(t_end / dt))):
        z = step(bank, z, rough if k * dt >= t_switch - 1e-9 else smooth, np.array([pedal]))
        out.append(z[0])
    return np.array(out)


@pytest.mark.parametrize("name", presets.names())
def test_iri_change_mid_run_keeps_speed_continuous(name):
    p = presets.get(name)
    coarse, fine = _run_with_switch(p, 0.5), _run_with_switch(p, 0.01)
    # States carry over the switch: coarse and fine steps agree at the coarse times.
    assert np.allclose(coarse, fine[::50], rtol=1e-8, atol=1e-6)
    # And the speed is continuous: over each 0.01 s it moves no more than the largest
    # possible rate allows (|dv/dt| <= α·Ft/Mv + IRI·v + |a| on either road).
    v, a = fine[:, SPEED], fine[:, ACCEL]
    ft = p.chain_static_gain * 150.0
    rate = p.vehicle.wheels_alpha * ft / p.vehicle.mass_kg + 3.5 * np.abs(v).max() + np.abs(a).max()
    assert np.abs(np.diff(v)).max() <= rate * 0.01
    switch = int(round(20.0 / 0.01))
    assert abs(v[switch + 1] - v[switch]) <= rate * 0.01
    stays_smooth = _run_with_switch(p, 0.5, t_switch=np.inf)
    assert v[-1] < stays_smooth[-1, SPEED]  # the rougher road does slow it down
    if p.reading == "distance":  # to the rough road's terminal speed
        assert v[-1] == pytest.approx(p.vehicle.wheels_alpha * ft / (p.vehicle.mass_kg * 3.5),
                                      rel=1e-3)


def test_speed_correction_is_taken_up_without_wind_up():
    p, dt, pedal = presets.get("distance"), 1.0, np.array([100.0, 100.0])
    bank = DiscreteBank.build([p], [3.0], pedal, dt)
    rows = bank.index([0, 0], [0, 0], [0, 0])
    z = initial_state(2)
    for k in range(60):
        z = step(bank, z, rows, pedal)
        if 10 <= k < 30:  # a red light holds vehicle 1 at rest
            correct_speed(z, [1], 0.0, 0.0)
    assert z[1, SPEED] <= z[0, SPEED] + 1e-9  # released from rest, it does not leap ahead
    held = z.copy()
    z = step(bank, z, rows, pedal)
    assert abs(z[1, SPEED] - held[1, SPEED]) < 10.0 * dt  # no jump on release
    for _ in range(60):
        z = step(bank, z, rows, pedal)
    assert z[1, SPEED] == pytest.approx(z[0, SPEED], rel=1e-6)  # same terminal speed after
    assert z[1, ACCEL] == pytest.approx(0.0, abs=1e-6)


def test_bank_rejects_an_iri_it_was_not_built_for():
    bank = DiscreteBank.build([ModelParams()], [2.0, 3.0], [100.0], 1.0)
    with pytest.raises(ValueError, match="2.5"):
        bank.iri_index([2.0, 2.5])


def test_bank_rejects_a_bad_step():
    with pytest.raises(ValueError, match="dt_s"):
        DiscreteBank.build([ModelParams()], [2.0], [100.0], 0.0)
