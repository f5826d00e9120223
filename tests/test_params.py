import math

import pytest

from sumo_mobility.model.params import (
    EngineParams,
    GovernorParams,
    ModelParams,
    TransmissionParams,
    VehicleParams,
)


@pytest.mark.parametrize("klass, field, value", [
    (VehicleParams, "mass_kg", -1500.0),
    (VehicleParams, "mass_kg", 0.0),
    (VehicleParams, "frontal_area_m2", float("nan")),
    (VehicleParams, "wheel_radius_m", -0.3),
    (VehicleParams, "air_density_kg_m3", math.inf),
    (EngineParams, "tau_e_mm_s_per_rpm", 0.0),
    (EngineParams, "ke_mm_per_rpm", -1e-6),
    (GovernorParams, "a_per_s", 0.0),
    (GovernorParams, "b_per_s2", -4.0),
    (TransmissionParams, "tau_r_ratio", 0.0),
])
def test_bad_parameter_names_field_and_value(klass, field, value):
    with pytest.raises(ValueError) as err:
        klass(**{field: value})
    assert field in str(err.value) and repr(value) in str(err.value)


def test_more_driving_wheels_than_wheels_is_an_error():
    with pytest.raises(ValueError, match="driving_wheels_beta"):
        VehicleParams(wheels_alpha=4, driving_wheels_beta=6)


def test_unknown_reading_and_unknown_flat_key():
    with pytest.raises(ValueError, match="reading"):
        ModelParams(reading="speedy")
    with pytest.raises(ValueError, match="mass_kgs"):
        ModelParams().with_values(mass_kgs=1000)


def test_flat_round_trip_keeps_every_parameter():
    p = ModelParams(reading="distance").with_values(mass_kg=1234.5, wheel_radius_m=0.31)
    assert ModelParams.from_flat(p.flat()) == p
    for name in ("mass_kg", "frontal_area_m2", "drag_coefficient", "air_density_kg_m3",
                 "wheel_radius_m", "wheels_alpha", "driving_wheels_beta"):
        assert name in p.flat()


def test_parameters_are_frozen():
    with pytest.raises(AttributeError):
        VehicleParams().mass_kg = 1.0
