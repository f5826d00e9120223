"""Frozen parameter dataclasses of the driveline and the vehicle.

Field names carry their units; docstrings give them in ``[ ]``.  Every class
validates itself on construction and raises :class:`ParamsError` (a ``ValueError``) quoting
the field and the value, so a bad preset or scenario fails where it is written.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields, replace
from typing import Any

from ..errors import SumoMobilityError

#: Mobility readings of eq. 12-13 (see :mod:`sumo_mobility.model.mobility`).
READINGS = ("paper", "settling47", "distance", "distance_drag")


class ParamsError(SumoMobilityError, ValueError):
    """A parameter set that can't be used; the message quotes the field and the value."""


def _check_positive(obj, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
            raise ParamsError(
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

    #: limits no road vehicle leaves; a value outside is a typo or a unit slip, not a vehicle
    BOUNDS = {"mass_kg": (50.0, 100_000.0), "frontal_area_m2": (0.1, 20.0),
              "drag_coefficient": (0.05, 5.0), "air_density_kg_m3": (0.5, 1.5),
              "wheel_radius_m": (0.1, 2.0), "wheels_alpha": (1.0, 40.0),
              "driving_wheels_beta": (1.0, 40.0)}

    def __post_init__(self):
        _check_positive(self, *(f.name for f in fields(self)))
        for name, (lo, hi) in self.BOUNDS.items():
            if not lo <= getattr(self, name) <= hi:
                raise ParamsError(f"VehicleParams.{name}={getattr(self, name)!r} is outside the "
                                 f"physical range {lo:g}..{hi:g}")
        if self.driving_wheels_beta > self.wheels_alpha:
            raise ParamsError(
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
            raise ParamsError(f"ModelParams.reading must be one of {READINGS}, "
                              f"got {self.reading!r}")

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
        parts: dict[str, Any] = {}
        for name, klass in (("governor", GovernorParams), ("engine", EngineParams),
                            ("transmission", TransmissionParams), ("vehicle", VehicleParams)):
            names = {f.name for f in fields(klass)}
            parts[name] = klass(**{k: float(values.pop(k)) for k in list(values) if k in names})
        reading = values.pop("reading", "paper")
        if values:
            raise ParamsError(f"unknown model parameter(s): {sorted(values)}")
        return cls(reading=reading, **parts)

    def with_values(self, **values) -> "ModelParams":
        """A copy with some flat parameters replaced (``mass_kg=1200``, ``reading=...``)."""
        flat = self.flat()
        unknown = sorted(set(values) - set(flat))
        if unknown:
            raise ParamsError(f"unknown model parameter(s): {unknown}")
        flat.update(values)
        return ModelParams.from_flat(flat)


def engine_for_static_gain(governor: GovernorParams, transmission: TransmissionParams,
                           vehicle: VehicleParams, static_gain: float,
                           lag_s: float) -> EngineParams:
    """The engine whose Ke makes the whole chain's static gain equal ``static_gain`` [N/N]."""
    if static_gain <= 0 or lag_s <= 0:
        raise ParamsError(f"static_gain and lag_s must be > 0, got {static_gain!r}, {lag_s!r}")
    ke = (governor.static_gain_mm_per_N / transmission.tau_n_rpm_s_per_rad
          * transmission.tau_r_ratio * vehicle.wheel_radius_m / vehicle.driving_wheels_beta
          / static_gain)
    return EngineParams(tau_e_mm_s_per_rpm=lag_s * ke, ke_mm_per_rpm=ke)


def _check_fraction(obj, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not isinstance(value, (int, float)) or not math.isfinite(value) or not 0 < value <= 1:
            raise ParamsError(f"{type(obj).__name__}.{name} must be within (0, 1], got {value!r}")


def _check_non_negative(obj, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise ParamsError(
                f"{type(obj).__name__}.{name} must be a finite number >= 0, got {value!r}")


#: Vehicle classes of the physical mode (see :mod:`sumo_mobility.model.vehicle_classes`).
VEHICLE_CLASSES = ("car", "light_truck", "bus", "heavy_truck")


@dataclass(frozen=True)
class RoadLoadParams:
    """Body, tyres, power and roughness response of one vehicle class (the physical mode).

    Road load: m·dv/dt = Ft − m·g·(crr + ΔCrr(IRI, v))·cos θ − ½·ρ·CdA·v² − m·g·sin θ,
    with ΔCrr = max(IRI − IRI_ref, 0)·(crr_per_iri + crr_v2_per_iri_s2_m2·v²).

    vehicle_class : one of ``VEHICLE_CLASSES`` (which defaults it came from)
    mass_kg : test mass m [kg]
    cda_m2 : drag area Cd·A [m²]
    crr : rolling-resistance coefficient on a good road [-]
    power_W : rated engine power [W]
    drivetrain_efficiency : engine → wheel efficiency [-]
    driven_axle_share : share of the weight on the driven wheels [-]
    tyre_friction : tyre-road adhesion coefficient μ [-]
    air_density_kg_m3 : ρ [kg/m³]
    crr_per_iri : speed-independent rise of Crr per m/km above the reference IRI [1/(m/km)]
    crr_v2_per_iri_s2_m2 : its speed² term [s²/m² per m/km]
    speed_drop_per_iri : relative drop of the driver's chosen speed per m/km above the
        reference IRI [1/(m/km)]
    arvmax_mm_s : maximum average rectified suspension velocity the driver accepts, the
        constant of the roughness speed limit VROUGH = ARVMAX/(a0·IRI) [mm/s]
    vrough_a0 : a0 of VROUGH [-]
    powertrain_efficiency : fuel energy → wheel energy, on average [-]
    fuel_lhv_MJ_per_l : lower heating value of the fuel [MJ/l]
    """

    vehicle_class: str = "car"
    mass_kg: float = 1644.0
    cda_m2: float = 0.833
    crr: float = 0.007
    power_W: float = 130_000.0
    drivetrain_efficiency: float = 0.92
    driven_axle_share: float = 0.61
    tyre_friction: float = 0.7
    air_density_kg_m3: float = 1.2
    crr_per_iri: float = 0.0
    crr_v2_per_iri_s2_m2: float = 0.0
    speed_drop_per_iri: float = 0.0
    arvmax_mm_s: float = 203.0
    vrough_a0: float = 0.966
    powertrain_efficiency: float = 0.2
    fuel_lhv_MJ_per_l: float = 32.0

    #: ΔCrr must stay >= 0 up to this speed [m/s] (150 km/h)
    TOP_SPEED_M_S = 150.0 / 3.6
    #: limits that no road vehicle leaves; a value outside is a typo, not a vehicle
    BOUNDS = {"mass_kg": (50.0, 100_000.0), "cda_m2": (0.05, 20.0), "crr": (1e-4, 0.05),
              "power_W": (1_000.0, 2_000_000.0), "air_density_kg_m3": (0.5, 1.5),
              "tyre_friction": (0.05, 1.5), "speed_drop_per_iri": (0.0, 0.1),
              "arvmax_mm_s": (10.0, 2_000.0), "vrough_a0": (0.1, 10.0),
              "fuel_lhv_MJ_per_l": (1.0, 100.0)}

    def __post_init__(self):
        if self.vehicle_class not in VEHICLE_CLASSES:
            raise ParamsError(f"RoadLoadParams.vehicle_class must be one of {VEHICLE_CLASSES}, "
                             f"got {self.vehicle_class!r}")
        _check_positive(self, "mass_kg", "cda_m2", "crr", "power_W", "air_density_kg_m3",
                        "tyre_friction", "arvmax_mm_s", "vrough_a0", "fuel_lhv_MJ_per_l")
        _check_fraction(self, "drivetrain_efficiency", "driven_axle_share",
                        "powertrain_efficiency")
        _check_non_negative(self, "crr_per_iri", "speed_drop_per_iri")
        v2 = self.crr_v2_per_iri_s2_m2
        if not (isinstance(v2, (int, float)) and math.isfinite(v2)) \
                or self.crr_per_iri + v2 * self.TOP_SPEED_M_S ** 2 < 0:
            raise ParamsError(
                f"RoadLoadParams.crr_v2_per_iri_s2_m2={v2!r} makes the roughness part of Crr "
                f"negative below {self.TOP_SPEED_M_S * 3.6:.0f} km/h (crr_per_iri="
                f"{self.crr_per_iri!r}); raise it to at least "
                f"{-self.crr_per_iri / self.TOP_SPEED_M_S ** 2:.3g}")
        for name, (lo, hi) in self.BOUNDS.items():
            value = getattr(self, name)
            if not lo <= value <= hi:
                raise ParamsError(f"RoadLoadParams.{name}={value!r} is outside the physical "
                                 f"range {lo:g}..{hi:g}")


@dataclass(frozen=True)
class PhysicalParams:
    """The physical mode's vehicle: the paper's pedal chain (eq. 1-10) driving a road load.

    The chain's static gain is set so that ``reference_pedal_N`` asks for the tyres'
    adhesion limit; the tractive force is bounded by power and adhesion
    (:mod:`sumo_mobility.model.roadload`).

    wheel_radius_m : Rw [m] of the wheel stage
    driving_wheels_beta : β [-] of the wheel stage
    reference_pedal_N : the pedal force [N] that asks for the adhesion limit
    """

    governor: GovernorParams = field(default_factory=GovernorParams)
    engine_lag_s: float = 0.3
    transmission: TransmissionParams = field(default_factory=TransmissionParams)
    wheel_radius_m: float = 0.30
    driving_wheels_beta: float = 2.0
    reference_pedal_N: float = 200.0
    road: RoadLoadParams = field(default_factory=RoadLoadParams)
    reading: str = "roadload"

    def __post_init__(self):
        _check_positive(self, "engine_lag_s", "wheel_radius_m", "driving_wheels_beta",
                        "reference_pedal_N")
        if self.reading != "roadload":
            raise ParamsError(f"PhysicalParams.reading must be 'roadload', got {self.reading!r}")

    @property
    def adhesion_limit_N(self) -> float:
        r = self.road
        return r.tyre_friction * r.driven_axle_share * r.mass_kg * 9.80665

    @property
    def chain_static_gain(self) -> float:
        """Ft/Fy at steady state [N/N]."""
        return self.adhesion_limit_N / self.reference_pedal_N

    @property
    def engine(self) -> EngineParams:
        """The engine whose Ke gives the chain its static gain, with the stated lag."""
        vehicle = VehicleParams(wheel_radius_m=self.wheel_radius_m,
                                driving_wheels_beta=self.driving_wheels_beta,
                                wheels_alpha=max(4.0, self.driving_wheels_beta))
        return engine_for_static_gain(self.governor, self.transmission, vehicle,
                                      self.chain_static_gain, self.engine_lag_s)

    @property
    def wheel_gain(self) -> float:
        return self.wheel_radius_m / self.driving_wheels_beta

    def flat(self) -> dict:
        out = {"reading": self.reading, "engine_lag_s": self.engine_lag_s,
               "wheel_radius_m": self.wheel_radius_m,
               "driving_wheels_beta": self.driving_wheels_beta,
               "reference_pedal_N": self.reference_pedal_N}
        out.update(asdict(self.governor))
        out.update(asdict(self.transmission))
        out.update(asdict(self.road))
        return out

    def with_values(self, **values) -> "PhysicalParams":
        """A copy with some flat parameters replaced (``mass_kg=1200``, ``cda_m2=0.7``)."""
        unknown = sorted(set(values) - set(self.flat()))
        if unknown:
            raise ParamsError(f"unknown physical-mode parameter(s): {unknown}; "
                             f"known: {sorted(self.flat())}")
        parts = {"governor": GovernorParams, "transmission": TransmissionParams,
                 "road": RoadLoadParams}
        changes = {}
        for name, klass in parts.items():
            names = {f.name for f in fields(klass)}
            mine = {k: v for k, v in values.items() if k in names}
            if mine:
                changes[name] = replace(getattr(self, name), **{
                    k: (v if k == "vehicle_class" else _number(klass, k, v))
                    for k, v in mine.items()})
        top: dict[str, Any] = {k: _number(PhysicalParams, k, v) for k, v in values.items()
               if k in ("engine_lag_s", "wheel_radius_m", "driving_wheels_beta",
                        "reference_pedal_N")}
        return replace(self, **changes, **top)


def _number(klass, name: str, value) -> float:
    if isinstance(value, bool):
        raise ParamsError(f"{klass.__name__}.{name} must be a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ParamsError(f"{klass.__name__}.{name} must be a number, got {value!r}") from None


__all__ = ["READINGS", "VEHICLE_CLASSES", "GovernorParams", "EngineParams",
           "TransmissionParams", "VehicleParams", "ModelParams", "RoadLoadParams",
           "PhysicalParams", "engine_for_static_gain", "replace"]
