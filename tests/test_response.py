import numpy as np
import pytest

from sumo_mobility.model import presets
from sumo_mobility.model.response import event_times

IRIS = np.array([1.0, 1.5, 2.0, 3.0, 3.5, 5.0, 8.0])
PEDALS = np.array([30.0, 50.0, 100.0, 150.0, 200.0])


@pytest.mark.parametrize("name", presets.names())
@pytest.mark.parametrize("mobility_only", [False, True])
def test_time_never_falls_as_iri_rises_nor_rises_as_pedal_rises(name, mobility_only):
    p = presets.get(name)
    ii, pp = np.meshgrid(IRIS, PEDALS, indexing="ij")
    force = pp * (p.chain_static_gain if mobility_only else 1.0)
    # the 1000 m time, for every reading (settling47 tabulates a settling time instead)
    t = event_times([p] * ii.size, ii.ravel(), force.ravel(), mobility_only=mobility_only,
                    settling=[False] * ii.size).reshape(ii.shape)
    assert np.all(np.isfinite(t))
    assert np.all(np.diff(t, axis=0) >= -1e-9), "time fell as IRI rose"
    assert np.all(np.diff(t, axis=1) <= 1e-9), "time rose as pedal force rose"


@pytest.mark.parametrize("name", presets.names())
def test_event_times_do_not_depend_on_the_search_grid(name):
    p = presets.get(name)
    a = event_times([p] * 3, [2.0, 3.0, 3.5], [50.0, 100.0, 200.0], grid_dt_s=0.5)
    b = event_times([p] * 3, [2.0, 3.0, 3.5], [50.0, 100.0, 200.0], grid_dt_s=0.07)
    assert np.allclose(a, b, atol=1e-6)


def test_distance_reading_matches_its_closed_form():
    # Mobility only: v' = k·F − IRI·v from rest, x(t) = vT·(t − (1 − e^{−IRI·t})/IRI).
    from scipy.optimize import brentq
    p = presets.get("distance")
    iri, ft = 3.0, 8800.0
    vt = p.vehicle.wheels_alpha * ft / (p.vehicle.mass_kg * iri)
    t_exact = brentq(lambda t: vt * (t - (1 - np.exp(-iri * t)) / iri) - 1000.0, 1, 1000)
    t = event_times([p], [iri], [ft], mobility_only=True)[0]
    assert t == pytest.approx(t_exact, abs=1e-6)


def test_settling_time_is_monotone_where_the_response_does_not_oscillate():
    # Below IRI = 2·sqrt(c) eq. 13 is underdamped and v overshoots 47 m/s, so the
    # 2 % settling time may rise with force there; above it, it must not.
    from sumo_mobility.model.mobility import drag_rate
    p = presets.get("settling47")
    ii, pp = np.meshgrid(IRIS, PEDALS, indexing="ij")
    t = event_times([p] * ii.size, ii.ravel(), pp.ravel()).reshape(ii.shape)
    overdamped = ii ** 2 > 4 * drag_rate(p, p.chain_static_gain * pp)
    rows = overdamped.all(axis=1)
    assert rows.sum() >= 4
    assert np.all(np.diff(t[rows], axis=1) <= 1e-9)
    assert np.all(np.diff(t[:, :], axis=0)[rows[1:] & rows[:-1]] >= -1e-9)
