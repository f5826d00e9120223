"""The physical mode's model, without SUMO: road load, the exact step, the driver, classes."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from sumo_mobility import scenario
from sumo_mobility.model import physical as ph
from sumo_mobility.model import roadload as rl
from sumo_mobility.model import vehicle_classes
from sumo_mobility.model.params import VEHICLE_CLASSES, PhysicalParams, RoadLoadParams

CAR = vehicle_classes.physical_defaults("car")
REF = 1.0


@pytest.mark.parametrize("cls", VEHICLE_CLASSES)
def test_road_load_terms(cls):
    r = vehicle_classes.road_defaults(cls)
    w = r.mass_kg * rl.G_M_S2
    assert rl.road_load_N(r, 0.0, REF, 0.0, REF) == pytest.approx(w * r.crr)
    v = 20.0
    drag = 0.5 * r.air_density_kg_m3 * r.cda_m2 * v * v
    assert rl.road_load_N(r, v, REF, 0.0, REF) == pytest.approx(w * r.crr + drag)
    grade = 0.04
    theta = math.atan(grade)
    assert rl.road_load_N(r, v, REF, grade, REF) == pytest.approx(
        w * r.crr * math.cos(theta) + drag + w * math.sin(theta))
    # roughness adds only above the reference, and more the rougher the road
    assert rl.roughness_load_N(r, v, 0.5, 0.0, REF) == 0.0
    loads = rl.road_load_N(r, v, np.array([1.0, 2.0, 4.0, 8.0]), 0.0, REF)
    assert np.all(np.diff(loads) > 0)


@pytest.mark.parametrize("cls", VEHICLE_CLASSES)
def test_roughness_raises_held_speed_load_by_the_nchrp720_percentages(cls):
    r = vehicle_classes.road_defaults(cls)
    for kmh, pct in vehicle_classes.NCHRP720_FUEL_PERCENT[cls]:
        v = kmh / 3.6
        rise = rl.road_load_N(r, v, REF + 1.0, 0.0, REF) / rl.road_load_N(r, v, REF, 0.0, REF)
        assert 100 * (rise - 1) == pytest.approx(pct, rel=1e-9)
    # and the roughness part of Crr stays >= 0 over every road speed
    v = np.linspace(0, 150 / 3.6, 50)
    assert np.all(rl.rolling_coefficient(r, 6.0, v, REF) >= r.crr)


@pytest.mark.parametrize("v0,c,b", [(0.0, 1.5, 3e-4), (30.0, 0.2, 4e-4), (10.0, -0.1, 3e-4),
                                    (25.0, -0.5, 1e-3), (5.0, 0.0, 5e-4), (40.0, 2.0, 2e-4),
                                    (0.0, -0.2, 3e-4), (1.0, -3.0, 3e-4)])
@pytest.mark.parametrize("dt", [1.0, 0.1, 7.0])
def test_quadratic_step_is_the_exact_solution(v0, c, b, dt):
    def rhs(t, y):
        v = y[0]
        dv = c - b * v * v if v > 0 or c > 0 else 0.0
        return [dv, max(v, 0.0)]

    def stop(t, y):
        return y[0]
    stop.terminal, stop.direction = True, -1
    sol = solve_ivp(rhs, (0, dt), [v0, 0.0], rtol=1e-11, atol=1e-12, events=stop)
    v_ref, x_ref = max(sol.y[0, -1], 0.0), sol.y[1, -1]
    v1, x1 = rl.quadratic_step(v0, c, b, dt)
    assert float(v1) == pytest.approx(v_ref, abs=1e-7)
    assert float(x1) == pytest.approx(x_ref, abs=1e-6)


def test_no_motion_from_rest_with_zero_pedal_on_a_flat_or_gentle_road():
    st = ph.PhysicalState.at_rest(3)
    bank = ph.ChainBank.build([CAR], 1.0)
    # flat, and a downhill gentler than rolling resistance: the car stays put
    grade = np.array([0.0, -0.5 * CAR.road.crr, -0.05])
    for _ in range(100):
        ph.step(bank, np.zeros(3, int), st, np.zeros(3), np.full(3, 3.0), grade, REF)
    assert st.speed_m_s[0] == 0.0 and st.position_m[0] == 0.0
    assert st.speed_m_s[1] == 0.0 and st.position_m[1] == 0.0
    assert st.speed_m_s[2] > 5.0  # a steep downhill rolls it away


def test_energy_balance_at_steady_speed():
    bank = ph.ChainBank.build([CAR], 1.0)
    st = ph.PhysicalState.at_rest(1)
    pedal, iri = np.array([8.0]), 3.0
    for _ in range(2000):
        f = ph.step(bank, np.zeros(1, int), st, pedal, iri, 0.0, REF)
    v = st.speed_m_s[0]
    # the held force is the chain's static force and equals the road load at that speed
    assert f[0] == pytest.approx(CAR.chain_static_gain * pedal[0], rel=1e-9)
    assert f[0] == pytest.approx(float(rl.road_load_N(CAR.road, v, iri, 0.0, REF)), rel=1e-6)
    assert v == pytest.approx(float(rl.steady_speed_m_s(CAR.road, f[0], iri, 0.0, REF)),
                              rel=1e-6)
    # and the energy to drive 1 km at that speed is the road load times the distance
    _, work, rough = rl.tractive_energy_J(CAR.road, v, v, 1000.0, iri, 0.0, REF)
    assert float(work) == pytest.approx(f[0] * 1000.0, rel=1e-6)
    assert float(rough) == pytest.approx(float(rl.roughness_load_N(CAR.road, v, iri, 0.0, REF))
                                     * 1000.0)


@pytest.mark.parametrize("cls", VEHICLE_CLASSES)
def test_speed_never_rises_with_iri(cls):
    p = vehicle_classes.physical_defaults(cls)
    iri = np.array([0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 9.0, 14.0])
    held = ph.time_to_distance(p, iri, distance_m=1000, dt_s=1.0, pedal_N=60.0)
    driven = ph.time_to_distance(p, iri, distance_m=3000, dt_s=1.0, desired_m_s=100 / 3.6)
    assert np.all(np.diff(held) >= 0) and np.all(np.diff(driven) >= 0)
    assert held[-1] > held[0] and driven[-1] > driven[0]
    keep = rl.desired_speed_factor(p.road, iri, 100 / 3.6, REF)
    assert np.all(np.diff(keep) <= 0) and keep[0] == keep[1] == 1.0


def test_the_drivers_slope_is_the_calibrated_field_slope_and_vrough_binds_only_when_very_rough():
    r = CAR.road
    v = 100 / 3.6
    kmh = 3.6 * v * rl.desired_speed_factor(r, np.array([1.0, 2.0, 3.0, 4.0]), v, REF)
    assert np.polyfit([1, 2, 3, 4], kmh, 1)[0] == pytest.approx(
        -100 * vehicle_classes.SPEED_DROP_PER_IRI, rel=1e-9)  # −0.56 km/h per m/km
    assert float(rl.vrough_m_s(r, 4.0)) > v  # VROUGH is no limit over the field range
    rough = 12.0
    assert float(rl.desired_speed_factor(r, rough, v, REF)) * v == pytest.approx(
        float(rl.vrough_m_s(r, rough)))


@pytest.mark.parametrize("cls", VEHICLE_CLASSES)
def test_grade_slows_a_held_pedal_and_raises_the_load(cls):
    p = vehicle_classes.physical_defaults(cls)
    t = [float(ph.time_to_distance(p, 2.0, distance_m=1000, dt_s=1.0, pedal_N=100.0,
                                   grade=g)[0]) for g in (-0.02, 0.0, 0.03, 0.06)]
    assert t == sorted(t)
    f = 0.5 * p.adhesion_limit_N
    v = [float(rl.steady_speed_m_s(p.road, f, 2.0, g, REF)) for g in (0.0, 0.03)]
    assert v[1] < v[0]


def test_traction_is_bounded_by_adhesion_then_power():
    r = CAR.road
    adhesion = r.tyre_friction * r.driven_axle_share * r.mass_kg * rl.G_M_S2
    assert float(rl.traction_limit_N(r, 1.0)) == pytest.approx(adhesion)
    v = 40.0
    assert float(rl.traction_limit_N(r, v)) == pytest.approx(
        r.drivetrain_efficiency * r.power_W / v)
    # a full pedal can't exceed them: top speed is where power meets the road load
    top = ph.time_to_distance(CAR, 1.0, distance_m=20_000, dt_s=1.0, pedal_N=200.0)
    assert np.isfinite(top).all()


@pytest.mark.parametrize("cls", VEHICLE_CLASSES)
def test_top_speed_is_where_the_traction_limit_meets_the_road_load(cls):
    r = vehicle_classes.road_defaults(cls)
    for iri, grade in ((1.0, 0.0), (4.0, 0.0), (1.0, 0.05), (2.0, -0.03)):
        v = float(rl.top_speed_m_s(r, iri, grade, REF))
        assert float(rl.traction_limit_N(r, v, grade)) == pytest.approx(
            float(rl.road_load_N(r, v, iri, grade, REF)), rel=1e-9)
        # just above it the vehicle decelerates, just below it still accelerates
        assert rl.traction_limit_N(r, 1.01 * v, grade) < rl.road_load_N(r, 1.01 * v, iri,
                                                                         grade, REF)
        assert rl.traction_limit_N(r, 0.99 * v, grade) > rl.road_load_N(r, 0.99 * v, iri,
                                                                         grade, REF)
    # every default class holds the limits of a good flat road: 130 km/h trucks, 100 buses
    assert float(rl.top_speed_m_s(r, REF, 0.0, REF)) > {"car": 150, "light_truck": 150,
                                                        "bus": 100, "heavy_truck": 130}[cls] / 3.6
    # a 32 t truck climbs 5 % at well under 100 km/h, and a grade steeper than its tyres hold
    # stops it
    if cls == "heavy_truck":
        assert float(rl.top_speed_m_s(r, REF, 0.05, REF)) < 70 / 3.6
        assert float(rl.top_speed_m_s(r, REF, 0.6, REF)) == 0.0


@pytest.mark.parametrize("cls", VEHICLE_CLASSES)
@pytest.mark.parametrize("distance,kind", [(1000.0, "pedal"), (5000.0, "driver")])
def test_the_step_does_not_matter(cls, distance, kind):
    p = vehicle_classes.physical_defaults(cls)
    iri = np.array([1.0, 2.5, 4.0, 8.0])
    args = {"pedal_N": 120.0} if kind == "pedal" else {"desired_m_s": 100 / 3.6}
    coarse = ph.time_to_distance(p, iri, distance_m=distance, dt_s=1.0, **args)
    fine = ph.time_to_distance(p, iri, distance_m=distance, dt_s=0.1, **args)
    assert np.all(np.isfinite(coarse))
    assert np.max(np.abs(coarse / fine - 1)) < 0.005  # issue 10: within 0.5 %


def test_batched_rows_are_independent_vehicles():
    models = [vehicle_classes.physical_defaults(c) for c in VEHICLE_CLASSES]
    bank = ph.ChainBank.build(models, 0.5)
    which = np.array([0, 3, 1, 2, 0])
    pedal = np.array([30.0, 150.0, 80.0, 200.0, 0.0])
    iri, grade = np.array([1.0, 3.0, 6.0, 2.0, 1.0]), np.array([0.0, 0.02, -0.01, 0.0, 0.0])
    st = ph.PhysicalState.at_rest(5)
    for _ in range(60):
        ph.step(bank, which, st, pedal, iri, grade, REF)
    for i in range(5):
        one = ph.ChainBank.build([models[which[i]]], 0.5)
        si = ph.PhysicalState.at_rest(1)
        for _ in range(60):
            ph.step(one, np.zeros(1, int), si, pedal[i:i + 1], iri[i:i + 1], grade[i:i + 1],
                    REF)
        assert si.speed_m_s[0] == pytest.approx(st.speed_m_s[i], rel=1e-12, abs=1e-12)
        assert si.position_m[0] == pytest.approx(st.position_m[i], rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("field", ["mass_kg", "cda_m2", "crr", "power_W"])
@pytest.mark.parametrize("value", [-1.0, 0.0, float("nan")])
def test_bad_coefficients_name_the_field_and_the_value(field, value):
    with pytest.raises(ValueError, match=rf"RoadLoadParams\.{field}.*{value!r}".replace(
            "(", r"\(")):
        CAR.with_values(**{field: value})
    with pytest.raises(ValueError, match=field):
        RoadLoadParams(**{field: value})


def test_a_scenario_with_a_bad_coefficient_or_reference_is_an_error_naming_the_key(tmp_path):
    net = tmp_path / "x.net.xml"
    net.write_text("<net/>")
    rou = tmp_path / "x.rou.xml"
    rou.write_text("<routes/>")
    base = {"sumo": {"net": str(net), "routes": [str(rou)]}}
    with pytest.raises(scenario.ScenarioError, match=r"vehicle\.overrides.*mass_kg.*-5"):
        scenario.from_dict({**base, "vehicle": {"preset": "physical",
                                                "overrides": {"mass_kg": -5.0}}},
                           tmp_path, "s.toml")
    with pytest.raises(scenario.ScenarioError, match=r"iri\.reference_m_per_km.*25"):
        scenario.from_dict({**base, "iri": {"reference_m_per_km": 25.0}}, tmp_path, "s.toml")
    with pytest.raises(scenario.ScenarioError, match=r"vehicle\.types\.bike\.preset.*physcal"):
        scenario.from_dict({**base, "vehicle": {"types": {"bike": {"preset": "physcal"}}}},
                           tmp_path, "s.toml")


def test_physical_params_round_trip_their_flat_names():
    p = CAR.with_values(mass_kg=1200.0, cda_m2=0.7, engine_lag_s=0.2)
    assert p.road.mass_kg == 1200.0 and p.road.cda_m2 == 0.7 and p.engine_lag_s == 0.2
    assert set(PhysicalParams().flat()) >= {"mass_kg", "cda_m2", "crr", "power_W", "a_per_s"}
    with pytest.raises(ValueError, match="unknown physical-mode parameter"):
        CAR.with_values(mass=1.0)


@pytest.mark.parametrize("gathered", [False, True], ids=["one model", "per vehicle"])
def test_a_steps_energy_from_per_edge_terms_is_the_road_loads_bit_for_bit(gathered):
    """The controller works each edge's road load out once (``load_terms``) and books every
    step from it (``step_energy_J``): the same force, energy and roughness part, bit for
    bit, as the road load and its roughness part evaluated per vehicle, and so for the
    speed a driver keeps (``speed_terms``, ``speed_factor_of``)."""
    arrays = rl.RoadArrays.of([vehicle_classes.road_defaults(c) for c in VEHICLE_CLASSES])
    rng = np.random.default_rng(11)
    n, n_edges = 4000, 300
    model = rng.integers(0, len(VEHICLE_CLASSES), n) if gathered else np.zeros(n, int)
    p = arrays.take(model)
    iri_e, grade_e = rng.uniform(0, 12, n_edges), rng.uniform(-0.08, 0.08, n_edges)
    edge = rng.integers(0, n_edges, n)
    v0, v1 = rng.uniform(0, 30, n), rng.uniform(0, 30, n)
    v1[::9] = 0.0
    dx = np.where(rng.random(n) < 0.1, 0.0, 0.5 * (v0 + v1))
    iri, grade = iri_e[edge], grade_e[edge]

    force, work, rough = rl.tractive_energy_J(p, v0, v1, dx, iri, grade, REF)
    np.testing.assert_array_equal(force, rl.step_force_N(p, v0, v1, dx, iri, grade, REF))
    np.testing.assert_array_equal(work, np.maximum(force, 0.0) * dx)
    vm = 0.5 * (v0 + v1)
    np.testing.assert_array_equal(
        rough, np.where(force > 0, rl.roughness_load_N(p, vm, iri, grade, REF) * dx, 0.0))
    # the terms per edge and model, then gathered per vehicle, as the controller does
    per_model = [rl.load_terms(arrays.take(np.full(n_edges, m)), iri_e, grade_e, REF)
                 for m in range(len(VEHICLE_CLASSES))]
    terms = tuple(np.array([t[k] for t in per_model])[model, edge] for k in range(3))
    for a, b in zip(rl.step_energy_J(p, terms, v0, v1, dx), (force, work, rough)):
        np.testing.assert_array_equal(a, b)

    rise = np.maximum(iri - REF, 0.0)
    field = np.maximum(1.0 - p.speed_drop_per_iri * rise, 0.0)
    expected = np.where(rise > 0, np.minimum(field, rl.vrough_m_s(p, iri)
                                             / np.maximum(v1, 1e-12)), 1.0)
    np.testing.assert_array_equal(rl.desired_speed_factor(p, iri, v1, REF), expected)
    speed = [rl.speed_terms(arrays.take(np.full(n_edges, m)), iri_e, REF)
             for m in range(len(VEHICLE_CLASSES))]
    gathered_terms = tuple(np.array([t[k] for t in speed])[model, edge] for k in range(3))
    np.testing.assert_array_equal(rl.speed_factor_of(gathered_terms, v1), expected)
