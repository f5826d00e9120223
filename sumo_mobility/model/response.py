"""Step responses of the model and the times the paper tabulates, computed exactly.

A batch of experiments (model, IRI, pedal or tractive force) is stepped on a
coarse grid with the exact discretisation; the event (1000 m reached, or the
last exit from the 2 % band around the steady speed) is then located inside its
grid interval with ``brentq`` on the exact continuous solution, so the result does
not depend on the grid.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
from scipy.optimize import brentq

from .driveline import chain_state_space
from .mobility import (
    POS,
    SETTLING_READINGS,
    SPEED,
    STATES,
    full_system,
    mobility_only_system,
    steady_speed_paper_m_s,
)
from .params import ModelParams
from .stepper import discretize

DISTANCE_M = 1000.0
#: A settling cell is decided only after this many grid steps more inside the band than it
#: took to enter it: a response that only grazes the band early on (an overshoot on its way
#: in) is not taken for settled [-].
SETTLE_CONFIRM_STEPS = 40
SETTLING_BAND = 0.02
GRID_DT_S = 0.5
T_MAX_S = 5000.0


def _systems(models, iri, force, mobility_only):
    build = mobility_only_system if mobility_only else full_system
    pairs = [build(p, i, f) for p, i, f in zip(models, iri, force)]
    return np.array([s[0] for s in pairs]), np.array([s[1] for s in pairs])


def _exact(a, b, u, z0, tau):
    if tau <= 0:
        return z0
    phi, gam = discretize(a, b, tau)
    return phi @ z0 + gam * u


def _refine(a, b, u, z0, dt, fun):
    """Root of fun(z(τ)) on [0, dt] from state z0, the continuous solution."""
    return brentq(lambda tau: fun(_exact(a, b, u, z0, tau)), 0.0, dt, xtol=1e-9, rtol=1e-12)


def event_times(models: Sequence[ModelParams], iri, force, *, mobility_only: bool = False,
                settling: Sequence[bool] | None = None, distance_m: float = DISTANCE_M,
                band: float = SETTLING_BAND, grid_dt_s: float = GRID_DT_S,
                t_max_s: float = T_MAX_S) -> np.ndarray:
    """The tabulated time [s] of each experiment: from rest, a force step at t = 0.

    models, iri, force : one entry per experiment; ``force`` is the pedal force [N]
        through the whole chain, or with ``mobility_only`` the tractive force [N]
    settling : per experiment, True for the 2 % settling time of v(t), False for the
        time to ``distance_m``; by default each model's reading decides
    Returns ``inf`` where the event does not happen within ``t_max_s``.
    """
    models = list(models)
    n = len(models)
    iri = np.broadcast_to(np.asarray(iri, float), (n,))
    force = np.broadcast_to(np.asarray(force, float), (n,))
    settle = np.asarray([p.reading in SETTLING_READINGS for p in models] if settling is None
                        else settling, bool)
    vss = np.array([steady_speed_paper_m_s(p) for p in models])
    a, b = _systems(models, iri, force, mobility_only)
    phi, gam = discretize(a, b, grid_dt_s)
    gu = gam * force[:, None]
    z = np.zeros((n, a.shape[-1]))
    out = np.full(n, np.inf)
    last_out = np.zeros(n, int)  # last grid index at which a settling cell is outside the band
    z_last_out = np.zeros_like(z)
    entered = np.full(n, -1)
    done = np.zeros(n, bool)
    n_steps = int(np.ceil(t_max_s / grid_dt_s))
    for k in range(n_steps):
        z_new = np.einsum("nij,nj->ni", phi, z) + gu
        crossed = ~done & ~settle & (z_new[:, POS] >= distance_m)
        for i in np.flatnonzero(crossed):
            out[i] = k * grid_dt_s + _refine(a[i], b[i], force[i], z[i], grid_dt_s,
                                             lambda s: s[POS] - distance_m)
        done |= crossed
        inside = np.abs(z_new[:, SPEED] - vss) <= band * vss
        st = settle & ~done
        outside = st & ~inside
        last_out[outside] = k + 1
        z_last_out[outside] = z_new[outside]
        entered[st & inside & (entered < 0)] = k + 1
        # A settling cell is decided once it has stayed inside for as long again as it took
        # (and SETTLE_CONFIRM_STEPS more).
        decided = st & inside & (entered > 0) & (k + 1 >= 2 * last_out + SETTLE_CONFIRM_STEPS)
        for i in np.flatnonzero(decided):
            out[i] = last_out[i] * grid_dt_s + _refine(
                a[i], b[i], force[i], z_last_out[i], grid_dt_s,
                lambda s, v=vss[i]: abs(s[SPEED] - v) - band * v)
        done |= decided
        z = z_new
        if done.all():
            break
    return out


def step_response(p: ModelParams, iri: float, pedal_N: float, t_s: np.ndarray) -> dict:
    """Sampled response of every state (and Ft) to a pedal step, for plots and checks."""
    t_s = np.asarray(t_s, float)
    a, b = full_system(p, iri, pedal_N)
    z = np.zeros(a.shape[0])
    rows = [z]
    for dt in np.diff(t_s):
        phi, gam = discretize(a, b, dt)
        z = phi @ z + gam * pedal_N
        rows.append(z)
    states = np.array(rows)
    _, _, c = chain_state_space(p)
    out = {name: states[:, j] for j, name in enumerate(STATES)}
    out["tractive_force_N"] = states[:, :3] @ c
    out["t_s"] = t_s
    return out


def stepped_times(models: Sequence[ModelParams], iri, pedal_N, dt_s: float, *,
                  distance_m: float = DISTANCE_M, t_max_s: float = T_MAX_S) -> np.ndarray:
    """Time to ``distance_m`` [s] of each experiment, run with the batched stepper.

    This is the path a SUMO run takes: one exact step of length ``dt_s`` for all
    vehicles at once, the crossing located inside the last step from the exact
    end states (:func:`~sumo_mobility.model.stepper.hermite_crossing`).
    """
    from .stepper import DiscreteBank, hermite_crossing, initial_state, step

    models = list(models)
    n = len(models)
    iri = np.broadcast_to(np.asarray(iri, float), (n,))
    pedal = np.broadcast_to(np.asarray(pedal_N, float), (n,)).copy()
    distinct = list(dict.fromkeys(models))
    bank = DiscreteBank.build(distinct, iri, pedal, dt_s)
    rows = bank.index([distinct.index(p) for p in models], bank.iri_index(iri),
                      bank.pedal_index(pedal))
    z = initial_state(n)
    out = np.full(n, np.inf)
    for k in range(int(np.ceil(t_max_s / dt_s))):
        z_new = step(bank, z, rows, pedal)
        hit = ~np.isfinite(out) & (z_new[:, POS] >= distance_m)
        if hit.any():
            out[hit] = k * dt_s + hermite_crossing(z[hit, POS], z[hit, SPEED], z_new[hit, POS],
                                                   z_new[hit, SPEED], distance_m, dt_s)
        z = z_new
        if np.isfinite(out).all():
            break
    return out
