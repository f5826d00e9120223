"""Frozen parameter dataclasses of the driveline and the vehicle.

Field names carry their units; docstrings give them in ``[ ]``.  Every class
validates itself on construction and raises ``ValueError`` quoting the field
and the value, so a bad preset or scenario fails where it is written.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields, replace

#: Mobility readings of eq. 12-13 (see :mod:`sumo_mobility.mobility`).
READINGS = ("paper", "settling47", "distance", "distance_drag")


def _check_positive(obj, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
            raise ValueError(
                f"{type(obj).__name__}.{name} must be a finite number > 0, got {value!r}"
            )


@dataclass(frozen=True)
class GovernorParams:
    """Governor G1(s) = d / (s² + a·s + b), pedal force [N] → rack travel [mm] (eq. 1-2).

    a_per_s : damping coefficient a [1/s]
    b_per_s2 : stiffness coefficient b [1/s²]
    d_mm_per_N_s2 : input gain d [mm/(N·s²)]; the static gain is d/b [mm/N]
    """

    a_per_s: float = 21.0
    b_per_s2: float = 225.0
    d_mm_per_N_s2: float = 45.0

    def __post_init__(self):
        _check_positive(self, "a_per_s", "b_per_s2", "d_mm_per_N_s2")

    @classmethod
    def from_dynamics(cls, natural_freq_rad_s: float, damping_ratio: float,
                      static_gain_mm_per_N: float) -> "GovernorParams":
        """Build from natural frequency [rad/s], damping ratio [-] and static gain [mm/N]."""
        b = natural_freq_rad_s ** 2
        return cls(a_per_s=2.0 * damping_ratio * natural_freq_rad_s, b_per_s2=b,
                   d_mm_per_N_s2=static_gain_mm_per_N * b)

    @property
    def static_gain_mm_per_N(self) -> float:
        return self.d_mm_per_N_s2 / self.b_per_s2


@dataclass(frozen=True)
class EngineParams:
    """Engine G2(s) = 1 / (τe·s + Ke), rack travel [mm] → engine speed [rpm] (eq. 3-5).

    tau_e_mm_s_per_rpm : τe [mm·s/rpm]; the engine lag is τe/Ke [s]
    ke_mm_per_rpm : self-regulation coefficient Ke [mm/rpm] (the paper calls it dimensionless)
    """

    tau_e_mm_s_per_rpm: float = 2.7e-6
    ke_mm_per_rpm: float = 9.0e-6

    def __post_init__(self):
        _check_positive(self, "tau_e_mm_s_per_rpm", "ke_mm_per_rpm")

    @property
    def lag_s(self) -> float:
        return self.tau_e_mm_s_per_rpm / self.ke_mm_per_rpm


@dataclass(frozen=True)
class TransmissionParams:
    """Gear train 1/τn (eq. 6) and differential τr (eq. 7-8).

    tau_n_rpm_s_per_rad : τn = 30/π [rpm·s/rad] (fixed by the paper)
    tau_r_ratio : differential speed ratio ω2/ω1 [-] (the paper: 4:1, so 0.25)
    """

    tau_n_rpm_s_per_rad: float = 30.0 / math.pi
    tau_r_ratio: float = 0.25

    def __post_init__(self):
        _check_positive(self, "tau_n_rpm_s_per_rad", "tau_r_ratio")


@dataclass(frozen=True)
class VehicleParams:
    """The vehicle body of eq. 9-13.

    mass_kg : vehicle mass Mv [kg]
    frontal_area_m2 : frontal area Av [m²]
    drag_coefficient : Cdr [-]
    air_density_kg_m3 : ρa [kg/m³]
    wheel_radius_m : Rw [m]; also the wheel stage Ft = (Rw/β)·ω2 (eq. 10)
    wheels_alpha : α, total number of wheels [-] (the paper: 4)
    driving_wheels_beta : β, number of driving wheels [-] (the paper: 2)
    """

    mass_kg: float = 1500.0
    frontal_area_m2: float = 2.2
    drag_coefficient: float = 0.35
    air_density_kg_m3: float = 1.225
    wheel_radius_m: float = 0.30
    wheels_alpha: float = 4.0
    driving_wheels_beta: float = 2.0

    def __post_init__(self):
        _check_positive(self, *(f.name for f in fields(self)))
        if self.driving_wheels_beta > self.wheels_alpha:
            raise ValueError(
                f"VehicleParams.driving_wheels_beta={self.driving_wheels_beta!r} exceeds "
                f"wheels_alpha={self.wheels_alpha!r}"
            )

    @property
    def ko_kg_m3(self) -> float:
        """Ko = Cdr·ρa/2 [kg/m³]."""
        return self.drag_coefficient * self.air_density_kg_m3 / 2.0

    @property
    def drag_term_kg_m(self) -> float:
        """Ko·Av·Rw² [kg·m], the constant in c = (Ko/Mv)·Av·Rw²·Ft/β."""
        return self.ko_kg_m3 * self.frontal_area_m2 * self.wheel_radius_m ** 2


@dataclass(frozen=True)
class ModelParams:
    """One complete vehicle model: driveline chain, body and mobility reading.

    reading : which reading of eq. 12-13 drives the vehicle, one of ``READINGS``
    """

    governor: GovernorParams = field(default_factory=GovernorParams)
    engine: EngineParams = field(default_factory=EngineParams)
    transmission: TransmissionParams = field(default_factory=TransmissionParams)
    vehicle: VehicleParams = field(default_factory=VehicleParams)
    reading: str = "paper"

    def __post_init__(self):
        if self.reading not in READINGS:
            raise ValueError(f"ModelParams.reading must be one of {READINGS}, got {self.reading!r}")

    @property
    def wheel_gain(self) -> float:
        """Rw/β of the wheel stage (eq. 10) [N·s/rad as the paper uses it]."""
        return self.vehicle.wheel_radius_m / self.vehicle.driving_wheels_beta

    @property
    def chain_static_gain(self) -> float:
        """Ft/Fy at steady state [N/N]: the product of the stages' gains."""
        return (self.governor.static_gain_mm_per_N / self.engine.ke_mm_per_rpm
                / self.transmission.tau_n_rpm_s_per_rad * self.transmission.tau_r_ratio
                * self.wheel_gain)

    def flat(self) -> dict:
        """Every parameter by its unit-suffixed name (the JSON form of a preset)."""
        out = {"reading": self.reading}
        for part in ("governor", "engine", "transmission", "vehicle"):
            out.update(asdict(getattr(self, part)))
        return out

    @classmethod
    def from_flat(cls, values: dict) -> "ModelParams":
        """Inverse of :meth:`flat`; an unknown key is a ``ValueError`` naming it."""
        values = dict(values)
        parts = {}
        for name, klass in (("governor", GovernorParams), ("engine", EngineParams),
                            ("transmission", TransmissionParams), ("vehicle", VehicleParams)):
            names = {f.name for f in fields(klass)}
            parts[name] = klass(**{k: float(values.pop(k)) for k in list(values) if k in names})
        reading = values.pop("reading", "paper")
        if values:
            raise ValueError(f"unknown model parameter(s): {sorted(values)}")
        return cls(reading=reading, **parts)

    def with_values(self, **values) -> "ModelParams":
        """A copy with some flat parameters replaced (``mass_kg=1200``, ``reading=...``)."""
        flat = self.flat()
        unknown = sorted(set(values) - set(flat))
        if unknown:
            raise ValueError(f"unknown model parameter(s): {unknown}")
        flat.update(values)
        return ModelParams.from_flat(flat)


def engine_for_static_gain(governor: GovernorParams, transmission: TransmissionParams,
                           vehicle: VehicleParams, static_gain: float,
                           lag_s: float) -> EngineParams:
    """The engine whose Ke makes the whole chain's static gain equal ``static_gain`` [N/N]."""
    if static_gain <= 0 or lag_s <= 0:
        raise ValueError(f"static_gain and lag_s must be > 0, got {static_gain!r}, {lag_s!r}")
    ke = (governor.static_gain_mm_per_N / transmission.tau_n_rpm_s_per_rad
          * transmission.tau_r_ratio * vehicle.wheel_radius_m / vehicle.driving_wheels_beta
          / static_gain)
    return EngineParams(tau_e_mm_s_per_rpm=lag_s * ke, ke_mm_per_rpm=ke)


__all__ = ["READINGS", "GovernorParams", "EngineParams", "TransmissionParams", "VehicleParams",
           "ModelParams", "engine_for_static_gain", "replace"]
