"""The physical mode as one vehicle model: pedal → the paper's chain → Ft → road load.

The chain (governor, engine, gear train, differential, wheel; eq. 1-10) is linear and
does not depend on the vehicle's speed, so its step is an exact zero-order hold for any
pedal force: no table of pedal levels, so one newton of pedal resolves whatever force
it makes.  The same hold also gives the exact mean of Ft over the step, which drives
the road-load step of :mod:`sumo_mobility.model.roadload` (exact for a held force, bounded
by power and adhesion).

Batched over vehicles: one gather of each vehicle's model and one matrix product per
step.  The pure experiments (time to a distance from rest, a cruise at a desired
speed) are built on the same step and tested for independence of the step length.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from . import roadload as rl
from .driveline import chain_state_space
from .params import PhysicalParams
from .stepper import discretize, hermite_crossing

N_CHAIN = 3  # rack [mm], rack rate [mm/s], engine speed [rpm]


@dataclass(frozen=True)
class ChainBank:
    """Exact hold of each model's chain over ``dt_s``, with the integral of Ft over the step.

    phi, gamma : chain states z ← phi·z + gamma·u  [(M, 3, 3), (M, 3)]
    int_phi, int_gamma : ∫Ft dt over the step = int_phi·z + int_gamma·u  [(M, 3), (M,)]
    gain : each model's static gain Ft/Fy [N/N]
    """

    models: tuple
    dt_s: float
    phi: np.ndarray
    gamma: np.ndarray
    int_phi: np.ndarray
    int_gamma: np.ndarray
    gain: np.ndarray
    road: rl.RoadArrays

    @classmethod
    def build(cls, models: Sequence[PhysicalParams], dt_s: float) -> "ChainBank":
        if not dt_s > 0:
            raise ValueError(f"dt_s must be > 0, got {dt_s!r}")
        a_aug, b_aug = [], []
        for p in models:
            a, b, c = chain_state_space(p)
            aa = np.zeros((N_CHAIN + 1, N_CHAIN + 1))  # the last state integrates Ft
            aa[:N_CHAIN, :N_CHAIN] = a
            aa[N_CHAIN, :N_CHAIN] = c
            a_aug.append(aa)
            b_aug.append(np.append(b, 0.0))
        phi, gamma = discretize(np.array(a_aug), np.array(b_aug), dt_s)
        return cls(tuple(models), float(dt_s), phi[:, :N_CHAIN, :N_CHAIN], gamma[:, :N_CHAIN],
                   phi[:, N_CHAIN, :N_CHAIN], gamma[:, N_CHAIN],
                   np.array([p.chain_static_gain for p in models]),
                   rl.RoadArrays.of([p.road for p in models]))


@dataclass
class PhysicalState:
    """Per-vehicle state of the physical mode, one row per vehicle."""

    chain: np.ndarray  # (N, 3)
    speed_m_s: np.ndarray
    position_m: np.ndarray

    @classmethod
    def at_rest(cls, n: int) -> "PhysicalState":
        return cls(np.zeros((n, N_CHAIN)), np.zeros(n), np.zeros(n))


def step(bank: ChainBank, model: np.ndarray, state: PhysicalState, pedal_N, iri, grade,
         iri_ref: float) -> np.ndarray:
    """Advance every vehicle one step in place; returns the applied tractive force [N]."""
    u = np.asarray(pedal_N, float)
    z = state.chain
    ft_mean = (np.einsum("nj,nj->n", bank.int_phi[model], z) + bank.int_gamma[model] * u) \
        / bank.dt_s
    state.chain = np.einsum("nij,nj->ni", bank.phi[model], z) + bank.gamma[model] * u[:, None]
    road = bank.road.take(model)
    v1, dx, f = rl.speed_step(road, state.speed_m_s, ft_mean, iri, grade, bank.dt_s, iri_ref)
    state.speed_m_s, state.position_m = v1, state.position_m + dx
    return f


def driver_pedal(bank: ChainBank, model, v_desired, v, iri, grade, iri_ref: float,
                 gain_N_per_m_s: float, max_N: float) -> np.ndarray:
    """Pedal [N]: the one that holds the desired speed on this road, plus a correction."""
    road = bank.road.take(model)
    hold = rl.road_load_N(road, v_desired, iri, grade, iri_ref) / bank.gain[model]
    return np.clip(hold + gain_N_per_m_s * (np.asarray(v_desired) - v), 0.0, max_N)


def time_to_distance(p: PhysicalParams, iri, *, distance_m: float, dt_s: float,
                     pedal_N=None, desired_m_s=None, grade=0.0, iri_ref: float = 1.0,
                     driver_gain_N_per_m_s: float = 40.0, max_N: float | None = None,
                     t_max_s: float = 3600.0) -> np.ndarray:
    """Time [s] from rest to ``distance_m`` for each IRI, under a held pedal or a driver.

    With ``desired_m_s`` the driver aims at that speed reduced by roughness
    (:func:`roadload.desired_speed_factor`).  The crossing inside the last step is the
    cubic Hermite interpolant of the exact end points.  NaN where it never gets there.
    """
    iri = np.atleast_1d(np.asarray(iri, float))
    n = iri.size
    bank = ChainBank.build([p], dt_s)
    model = np.zeros(n, int)
    st = PhysicalState.at_rest(n)
    max_N = p.reference_pedal_N if max_N is None else max_N
    if desired_m_s is not None:
        v_des = desired_m_s * rl.desired_speed_factor(p.road, iri, desired_m_s, iri_ref)
    out = np.full(n, np.nan)
    t = 0.0
    while t < t_max_s and np.isnan(out).any():
        if desired_m_s is None:
            u = np.broadcast_to(np.asarray(pedal_N, float), (n,))
        else:
            u = driver_pedal(bank, model, v_des, st.speed_m_s, iri, grade, iri_ref,
                             driver_gain_N_per_m_s, max_N)
        x0, v0 = st.position_m.copy(), st.speed_m_s.copy()
        step(bank, model, st, u, iri, grade, iri_ref)
        crossed = np.isnan(out) & (st.position_m >= distance_m)
        if crossed.any():
            out[crossed] = t + hermite_crossing(x0[crossed], v0[crossed], st.position_m[crossed],
                                                st.speed_m_s[crossed], distance_m, dt_s)
        t += dt_s
    return out


__all__ = ["ChainBank", "PhysicalState", "step", "driver_pedal", "time_to_distance"]
