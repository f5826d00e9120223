"""The physical mode's vehicle physics: road load, traction limits, the exact speed step.

Road load on a road of roughness IRI [m/km] and grade θ:

    R(v) = m·g·(Crr + ΔCrr(IRI, v))·cos θ + ½·ρ·CdA·v² + m·g·sin θ
    ΔCrr = max(IRI − IRI_ref, 0)·(crr_per_iri + crr_v2_per_iri_s2_m2·v²)

so R = A + B·v² with A and B fixed over a step, and a held tractive force F gives
m·dv/dt = F − A − B·v², a Riccati equation with a closed-form solution
(:func:`quadratic_step`).  The step is exact for a held force; the power limit
F ≤ η·P/v is the one term that changes with v inside a step, and a predictor-corrector
evaluates it at the step's mean speed (second order; 1 s and 0.1 s steps give 1000 m
times within 0.1 %).  Explicit Euler would not do: at 1 s it would overshoot the power
limit at low speed, where P/v is steep, by several m/s².

The driver's side is here too: the speed a driver chooses on a rough road
(:func:`desired_speed_factor`), and the speed the vehicle can hold on a road of that
roughness and grade (:func:`top_speed_m_s`).  Every function works elementwise on numpy arrays,
with parameters given as a :class:`~sumo_mobility.model.params.RoadLoadParams` or as a
:class:`RoadArrays` holding one entry per vehicle.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from .params import RoadLoadParams

G_M_S2 = 9.80665
#: Below this speed the power limit P/v is taken at this speed [m/s] (adhesion binds there).
POWER_LIMIT_FLOOR_M_S = 0.5
_TINY = 1e-12


@dataclass(frozen=True)
class RoadArrays:
    """The numeric fields of :class:`RoadLoadParams` as arrays, one entry per vehicle."""

    mass_kg: np.ndarray
    cda_m2: np.ndarray
    crr: np.ndarray
    power_W: np.ndarray
    drivetrain_efficiency: np.ndarray
    driven_axle_share: np.ndarray
    tyre_friction: np.ndarray
    air_density_kg_m3: np.ndarray
    crr_per_iri: np.ndarray
    crr_v2_per_iri_s2_m2: np.ndarray
    speed_drop_per_iri: np.ndarray
    arvmax_mm_s: np.ndarray
    vrough_a0: np.ndarray
    powertrain_efficiency: np.ndarray
    fuel_lhv_MJ_per_l: np.ndarray

    @classmethod
    def of(cls, params, index=None) -> "RoadArrays":
        """Arrays of ``params[index]`` (all of them when ``index`` is None)."""
        idx = np.arange(len(params)) if index is None else np.asarray(index, int)
        return cls(**{f.name: np.array([getattr(p, f.name) for p in params], float)[idx]
                      for f in fields(cls)})

    def take(self, index) -> "_Taken":
        """The entries at ``index``, each gathered when first read (a step reads few)."""
        return _Taken(self, index)


class _Taken:
    """A lazy gather of :class:`RoadArrays`: the same fields, at some rows."""

    def __init__(self, arrays: RoadArrays, index):
        self._arrays, self._index = arrays, index

    def __getattr__(self, name):
        value = getattr(self._arrays, name)[self._index]
        setattr(self, name, value)
        return value

    def take(self, index) -> "_Taken":
        return _Taken(self._arrays, np.arange(len(self._arrays.mass_kg))[self._index][index])


def _grade_terms(grade):
    """cos θ and sin θ of a grade given as rise over run [-]."""
    grade = np.asarray(grade, float)
    c = 1.0 / np.sqrt(1.0 + grade * grade)
    return c, grade * c


def rolling_coefficient(p, iri, v_m_s, iri_ref: float):
    """Crr + ΔCrr(IRI, v) [-]: the good road's coefficient, raised by roughness above IRI_ref."""
    rough = np.maximum(np.asarray(iri, float) - iri_ref, 0.0)
    v = np.asarray(v_m_s, float)
    return p.crr + rough * (p.crr_per_iri + p.crr_v2_per_iri_s2_m2 * v * v)


def load_coefficients(p, iri, grade, iri_ref: float):
    """(A [N], B [N·s²/m²]) of the road load R(v) = A + B·v², for v ≥ 0."""
    cos, sin = _grade_terms(grade)
    rough = np.maximum(np.asarray(iri, float) - iri_ref, 0.0)
    weight = p.mass_kg * G_M_S2
    a = weight * cos * (p.crr + rough * p.crr_per_iri) + weight * sin
    b = 0.5 * p.air_density_kg_m3 * p.cda_m2 + weight * cos * rough * p.crr_v2_per_iri_s2_m2
    return a, b


def road_load_N(p, v_m_s, iri, grade, iri_ref: float):
    """R(v) [N]: rolling resistance, aerodynamic drag and grade at speed ``v_m_s``."""
    a, b = load_coefficients(p, iri, grade, iri_ref)
    v = np.asarray(v_m_s, float)
    return a + b * v * v


def roughness_load_N(p, v_m_s, iri, grade, iri_ref: float):
    """The part of R(v) [N] that roughness adds: m·g·ΔCrr(IRI, v)·cos θ."""
    cos, _ = _grade_terms(grade)
    v = np.asarray(v_m_s, float)
    rough = np.maximum(np.asarray(iri, float) - iri_ref, 0.0)
    return p.mass_kg * G_M_S2 * cos * rough * (p.crr_per_iri + p.crr_v2_per_iri_s2_m2 * v * v)


def traction_limit_N(p, v_m_s, grade=0.0):
    """The most tractive force the vehicle has at speed v [N]: adhesion, then power."""
    cos, _ = _grade_terms(grade)
    adhesion = p.tyre_friction * p.driven_axle_share * p.mass_kg * G_M_S2 * cos
    v = np.maximum(np.asarray(v_m_s, float), POWER_LIMIT_FLOOR_M_S)
    return np.minimum(adhesion, p.drivetrain_efficiency * p.power_W / v)


def quadratic_step(v0, c, b, dt: float):
    """Exact (speed [m/s], distance [m]) after ``dt`` of dv/dt = c − b·v², v ≥ 0, from ``v0``.

    c [m/s²] is the held net force per unit mass at v = 0 and b [1/m] the quadratic
    term.  For c > 0 the speed tends to √(c/b) along a tanh; for c ≤ 0 it falls along
    a tan and stops where it reaches zero (rolling resistance doesn't push backwards).
    """
    v0, c, b = np.broadcast_arrays(*(np.asarray(x, float) for x in (v0, c, b)))
    b = np.maximum(b, _TINY)
    vt = np.sqrt(np.maximum(np.abs(c), _TINY) / b)  # the terminal (or characteristic) speed
    k = b * vt  # the rate √(b·|c|) [1/s]
    r = v0 / vt
    kt = k * dt
    up = c > 0
    # c > 0: v = vt·tanh(kt + atanh r), x = ln(cosh kt + r·sinh kt)/b, in overflow-free form
    e = np.exp(-2.0 * np.where(up, kt, 0.0))
    th = (1.0 - e) / (1.0 + e)
    v_up = vt * (r + th) / (1.0 + r * th)
    x_up = (np.where(up, kt, 0.0) + np.log(0.5 * ((1.0 + r) + (1.0 - r) * e))) / b
    # c ≤ 0: v = vt·tan(atan r − kt) until it stops at t* = atan(r)/k
    phi = np.arctan(r)
    tau = np.minimum(kt, phi)
    v_dn = vt * np.tan(phi - tau)
    x_dn = np.log(np.maximum(np.cos(phi - tau) / np.cos(phi), 1.0)) / b
    v1 = np.where(up, v_up, np.maximum(v_dn, 0.0))
    x1 = np.where(up, x_up, x_dn)
    return v1, x1


def speed_step(p, v0, force_N, iri, grade, dt: float, iri_ref: float):
    """One exact step of the road-load model under a demanded tractive force [N].

    The force applied is the demand bounded by :func:`traction_limit_N`, taken at the
    step's mean speed (predictor-corrector).  Returns (speed [m/s], distance [m],
    applied force [N]).
    """
    a, b = load_coefficients(p, iri, grade, iri_ref)
    m = p.mass_kg
    demand = np.maximum(np.asarray(force_N, float), 0.0)
    f = np.minimum(demand, traction_limit_N(p, v0, grade))
    v1, _ = quadratic_step(v0, (f - a) / m, b / m, dt)
    f = np.minimum(demand, traction_limit_N(p, 0.5 * (v0 + v1), grade))
    v1, x1 = quadratic_step(v0, (f - a) / m, b / m, dt)
    return v1, x1, f


def vrough_m_s(p, iri):
    """The roughness speed limit ARVMAX/(a0·IRI) [m/s] (HDM-4's form; inf on a perfect road)."""
    iri = np.asarray(iri, float)
    with np.errstate(divide="ignore"):
        return np.where(iri > 0, p.arvmax_mm_s / (p.vrough_a0 * np.maximum(iri, _TINY)), np.inf)


def desired_speed_factor(p, iri, v_base_m_s, iri_ref: float):
    """The share of the speed a driver would choose on a good road that is kept at this IRI.

    The chosen speed falls by ``speed_drop_per_iri`` of itself per m/km above the
    reference IRI (a relative rule, so that at lower speeds the drop is smaller in
    km/h), and never exceeds the roughness speed limit VROUGH.  The two combine as a
    plain minimum: VROUGH binds only on very rough roads and so is not counted twice.
    At or below the reference IRI the factor is exactly 1.
    """
    return speed_factor_of(speed_terms(p, iri, iri_ref), v_base_m_s)


def speed_terms(p, iri, iri_ref: float):
    """(rougher than the reference, the field rule's factor, VROUGH [m/s]) of a road: what
    :func:`desired_speed_factor` needs of it, worked out once per edge and model by a run."""
    rough = np.maximum(np.asarray(iri, float) - iri_ref, 0.0)
    field = np.maximum(1.0 - p.speed_drop_per_iri * rough, 0.0)
    return rough > 0, field, vrough_m_s(p, iri)


def speed_factor_of(terms, v_base_m_s):
    """:func:`desired_speed_factor` on a road of :func:`speed_terms` ``terms``."""
    rougher, field, vrough = terms
    v = np.maximum(np.asarray(v_base_m_s, float), _TINY)
    return np.where(rougher, np.minimum(field, vrough / v), 1.0)


def top_speed_m_s(p, iri, grade, iri_ref: float, iterations: int = 30):
    """The highest speed the vehicle can hold on this road [m/s]: traction limit = road load.

    Power binds at speed, where η·P/v = A + B·v² (a cubic, solved by Newton's method from
    above, where it converges monotonically onto the largest root); adhesion binds on a
    grade too steep for it, where the vehicle can't hold any speed (0).
    """
    a, b = load_coefficients(p, iri, grade, iri_ref)
    power = p.drivetrain_efficiency * p.power_W
    v = np.cbrt(power / b) + np.sqrt(np.abs(a) / b) + 1.0  # above every root
    for _ in range(iterations):
        v = v - (b * v ** 3 + a * v - power) / (3.0 * b * v * v + a)
    cos, _ = _grade_terms(grade)
    adhesion = p.tyre_friction * p.driven_axle_share * p.mass_kg * G_M_S2 * cos
    by_adhesion = np.sqrt(np.maximum(adhesion - a, 0.0) / b)
    return np.minimum(np.maximum(v, 0.0), by_adhesion)


def step_force_N(p, v0, v1, dx_m, iri, grade, iri_ref: float):
    """The tractive force [N] that makes a step from v0 to v1 over ``dx_m``: m·Δ(v²)/(2·dx)
    plus R at the mean speed (negative where the vehicle brakes)."""
    v0, v1, dx = (np.asarray(x, float) for x in (v0, v1, dx_m))
    safe = np.where(dx > _TINY, dx, 1.0)
    inertia = np.where(dx > _TINY, p.mass_kg * (v1 * v1 - v0 * v0) / (2.0 * safe), 0.0)
    return inertia + road_load_N(p, 0.5 * (v0 + v1), iri, grade, iri_ref)


def load_terms(p, iri, grade, iri_ref: float):
    """(A [N], B [N·s²/m²], K [N]) of a road: R(v) = A + B·v², and roughness's part of it
    m·g·cos θ·max(IRI − IRI_ref, 0)·(crr_per_iri + crr_v2_per_iri·v²) = K·(…).

    They depend on the road and the vehicle alone, so a run works them out once per edge
    and model; :func:`step_energy_J` then needs no square root or grade term per step.
    """
    a, b = load_coefficients(p, iri, grade, iri_ref)
    cos, _ = _grade_terms(grade)
    rough = np.maximum(np.asarray(iri, float) - iri_ref, 0.0)
    return a, b, p.mass_kg * G_M_S2 * cos * rough


def step_energy_J(p, terms, v0, v1, dx_m):
    """(force [N], wheel energy [J], of which roughness [J]) of a step from v0 to v1 over
    ``dx_m`` on a road of :func:`load_terms` ``terms``: the force of :func:`step_force_N`,
    the same arithmetic in the same order (so the same values, bit for bit).

    Energy counts only where the force is positive: braking returns nothing to the tank.
    """
    a, b, k = terms
    v0, v1, dx = (np.asarray(x, float) for x in (v0, v1, dx_m))
    safe = np.where(dx > _TINY, dx, 1.0)
    inertia = np.where(dx > _TINY, p.mass_kg * (v1 * v1 - v0 * v0) / (2.0 * safe), 0.0)
    vm = 0.5 * (v0 + v1)
    force = inertia + (a + b * vm * vm)
    work = np.maximum(force, 0.0) * dx
    rough = np.where(force > 0,
                     k * (p.crr_per_iri + p.crr_v2_per_iri_s2_m2 * vm * vm) * dx, 0.0)
    return force, work, rough


def tractive_energy_J(p, v0, v1, dx_m, iri, grade, iri_ref: float):
    """(force [N], wheel energy [J], of which roughness [J]) of a step from v0 to v1
    (:func:`step_energy_J` on the road's :func:`load_terms`)."""
    return step_energy_J(p, load_terms(p, iri, grade, iri_ref), v0, v1, dx_m)


def fuel_l(p, wheel_energy_J):
    """Fuel [l] for a wheel energy [J] at the class's average powertrain efficiency."""
    return np.asarray(wheel_energy_J, float) / (p.powertrain_efficiency
                                                * p.fuel_lhv_MJ_per_l * 1e6)


def steady_speed_m_s(p, force_N, iri, grade, iri_ref: float):
    """The speed a held tractive force [N] settles at (0 where it can't overcome A)."""
    a, b = load_coefficients(p, iri, grade, iri_ref)
    return np.sqrt(np.maximum(np.asarray(force_N, float) - a, 0.0) / b)


__all__ = ["G_M_S2", "RoadArrays", "RoadLoadParams", "rolling_coefficient", "load_coefficients",
           "road_load_N", "roughness_load_N", "traction_limit_N", "quadratic_step", "speed_step",
           "vrough_m_s", "desired_speed_factor", "speed_terms", "speed_factor_of",
           "top_speed_m_s", "step_force_N", "load_terms", "step_energy_J", "tractive_energy_J",
           "fuel_l", "steady_speed_m_s"]
