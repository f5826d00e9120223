"""Exact, batched time-stepping of many vehicles at once.

A step holds the pedal force constant (zero-order hold) and advances every
vehicle by the exact solution of its linear system, z ← Φ·z + Γ·u with
Φ = e^{A·dt}.  Φ and Γ depend only on the vehicle's model, the IRI under it and,
for the speed readings, the held pedal level; the :class:`DiscreteBank` computes
them once for a grid of those, so a step is one gather and one batched
matrix-vector product.  Explicit Euler would be unstable at dt = 1 s: the fast
pole of the mobility model sits near −IRI and the governor's near −10 s⁻¹.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Sequence

import numpy as np
from scipy.linalg import expm

from .mobility import ACCEL, N_STATES, POS, SPEED, full_system
from .params import ModelParams

PEDAL_DEPENDENT = ("paper", "settling47", "distance_drag")


def discretize(a: np.ndarray, b: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold (Φ, Γ) of ẋ = A·x + B·u over ``dt``, batched over leading axes.

    Uses the augmented matrix exponential expm([[A, B], [0, 0]]·dt) = [[Φ, Γ], [0, 1]].
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    n = a.shape[-1]
    m = np.zeros(a.shape[:-2] + (n + 1, n + 1))
    m[..., :n, :n] = a * dt
    m[..., :n, n] = b * dt
    e = expm(m)
    return e[..., :n, :n], e[..., :n, n]


@dataclass(frozen=True)
class DiscreteBank:
    """Φ and Γ for every (model, IRI level, pedal level) at one step length.

    models : the distinct parameter sets in use
    iri_levels : the IRI values [m/km] vehicles can be on (a network's edge IRIs)
    pedal_levels : the pedal forces [N] a vehicle may hold over a step
    dt_s : the step [s]
    """

    models: tuple
    iri_levels: np.ndarray
    pedal_levels: np.ndarray
    dt_s: float
    phi: np.ndarray  # (models·iri·pedal, n, n)
    gamma: np.ndarray  # (models·iri·pedal, n)

    @classmethod
    def build(cls, models: Sequence[ModelParams], iri_levels, pedal_levels, dt_s: float):
        if not dt_s > 0:
            raise ValueError(f"dt_s must be > 0, got {dt_s!r}")
        iri = np.unique(np.asarray(iri_levels, float))
        ped = np.unique(np.asarray(pedal_levels, float))
        if iri.size == 0 or ped.size == 0:
            raise ValueError("the bank needs at least one IRI level and one pedal level")
        if iri.min() < 0:
            raise ValueError(f"IRI levels must be >= 0, got {iri.min()!r}")
        n = N_STATES
        phi = np.empty((len(models), iri.size, ped.size, n, n))
        gamma = np.empty((len(models), iri.size, ped.size, n))
        for mi, p in enumerate(models):
            # Only the speed readings' c depends on the held pedal; others share one Φ.
            used = ped if p.reading in PEDAL_DEPENDENT else ped[:1]
            systems = [full_system(p, i, u) for i in iri for u in used]
            f, g = discretize(np.array([s[0] for s in systems]), np.array([s[1] for s in systems]),
                              dt_s)
            phi[mi] = f.reshape(iri.size, used.size, n, n)
            gamma[mi] = g.reshape(iri.size, used.size, n)
        return cls(tuple(models), iri, ped, float(dt_s), phi.reshape(-1, n, n),
                   gamma.reshape(-1, n))

    @cached_property
    def _unit_grid(self) -> bool:  # the levels never change: worked out once
        ped = self.pedal_levels
        return ped.size > 2 and ped[0] == 0.0 and bool(np.all(np.diff(ped) == 1.0))

    def iri_index(self, iri) -> np.ndarray:
        """Index of each IRI value in ``iri_levels``; a value not in the bank is an error."""
        iri = np.asarray(iri, float)
        idx = np.clip(np.searchsorted(self.iri_levels, iri), 0, self.iri_levels.size - 1)
        bad = ~np.isclose(self.iri_levels[idx], iri, rtol=0, atol=1e-9)
        if np.any(bad):
            raise ValueError(f"IRI value(s) not in the bank: {np.unique(iri[bad])[:10].tolist()}")
        return idx

    def pedal_index(self, pedal_N) -> np.ndarray:
        """Index of the nearest pedal level to each pedal force [N]."""
        ped = self.pedal_levels
        x = np.asarray(pedal_N, float)
        if self._unit_grid:  # levels 0, 1, 2, … N: the nearest is the rounded force
            return np.clip(np.rint(x), 0, ped.size - 1).astype(np.int64)
        hi = np.clip(np.searchsorted(ped, x), 1, max(ped.size - 1, 1)) if ped.size > 1 else \
            np.zeros(x.shape, int)
        if ped.size == 1:
            return hi
        lo = hi - 1
        return np.where(np.abs(ped[hi] - x) < np.abs(x - ped[lo]), hi, lo)

    def index(self, model_idx, iri_idx, pedal_idx) -> np.ndarray:
        """Flat row of (model, IRI level, pedal level) in ``phi``/``gamma``."""
        ni, npd = self.iri_levels.size, self.pedal_levels.size
        return (np.asarray(model_idx) * ni + np.asarray(iri_idx)) * npd + np.asarray(pedal_idx)


def step(bank: DiscreteBank, z: np.ndarray, row: np.ndarray, pedal_N: np.ndarray) -> np.ndarray:
    """Advance the states ``z`` (N, n) of N vehicles by one exact step.

    row : each vehicle's flat bank row (:meth:`DiscreteBank.index`)
    pedal_N : the pedal force each vehicle holds over the step [N]
    """
    # np.take gathers the same rows as bank.phi[row], in fewer passes over memory
    return (np.einsum("nij,nj->ni", np.take(bank.phi, row, axis=0), z)
            + np.take(bank.gamma, row, axis=0) * pedal_N[:, None])


def correct_speed(z: np.ndarray, rows, speed_m_s, accel_m_s2) -> None:
    """Overwrite the speed and acceleration of some vehicles with the ones traffic allowed.

    The chain states are left as they are: the engine keeps its state while the
    body follows the speed SUMO imposed, so nothing winds up and a released vehicle
    continues from the real speed.
    """
    z[rows, SPEED] = speed_m_s
    z[rows, ACCEL] = accel_m_s2


def hermite_crossing(p0, v0, p1, v1, target, dt):
    """Time after the step's start [s] at which position reaches ``target``.

    The position over the step is the cubic Hermite interpolant of the end points'
    positions and speeds, which the exact step gives; its root is found by a few
    Newton iterations started from the linear estimate.  Vectorised.
    """
    p0, v0, p1, v1, target = (np.asarray(x, float) for x in (p0, v0, p1, v1, target))
    span = np.where(p1 > p0, p1 - p0, 1.0)
    s = np.clip((target - p0) / span, 0.0, 1.0)
    m0, m1 = v0 * dt, v1 * dt
    for _ in range(8):
        s2, s3 = s * s, s * s * s
        h = ((2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1
             + (s3 - s2) * m1 - target)
        dh = (6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * p1 \
            + (3 * s2 - 2 * s) * m1
        s = np.clip(s - h / np.where(np.abs(dh) > 1e-12, dh, 1e-12), 0.0, 1.0)
    return s * dt


def initial_state(n_vehicles: int, speed_m_s=0.0) -> np.ndarray:
    """States of vehicles at rest (or at a given speed) with the chain unloaded."""
    z = np.zeros((n_vehicles, N_STATES))
    z[:, SPEED] = speed_m_s
    return z


__all__ = ["DiscreteBank", "discretize", "step", "correct_speed", "hermite_crossing",
           "initial_state", "POS", "SPEED", "ACCEL"]
