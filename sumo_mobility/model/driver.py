"""Pedal force of a driver who presses the pedal (0..max N) to reach a desired speed.

Pure functions over arrays, one entry per vehicle.  The pedal is a feed-forward
term (the pedal whose steady speed on this road is the desired one, where the
reading has such a pedal) plus a proportional correction of the speed error.
In the speed readings the steady speed does not depend on the pedal at all, so
their feed-forward is zero and the driver works by the correction alone.
"""

from __future__ import annotations

import numpy as np

from .params import ModelParams


def feedforward_gain(p: ModelParams) -> float:
    """Pedal per unit of IRI and desired speed [N/((m/km)·(m/s))] for a steady speed.

    ``distance``: v∞ = α·K·Fy/(Mv·IRI), so Fy = Mv·IRI·v/(α·K).  Speed readings: 0.
    """
    if p.reading != "distance":
        return 0.0
    return p.vehicle.mass_kg / (p.vehicle.wheels_alpha * p.chain_static_gain)


def driver_pedal(v_desired, v, iri, ff_gain, gain_N_per_m_s: float, max_N: float):
    """Pedal force [N] of each vehicle, clipped to 0..``max_N``."""
    pedal = ff_gain * iri * v_desired + gain_N_per_m_s * (v_desired - v)
    return np.clip(pedal, 0.0, max_N)


def chain_steady_state(p: ModelParams, pedal_N) -> np.ndarray:
    """(rack mm, rack rate mm/s, engine rpm) of a chain that has held ``pedal_N`` for long."""
    pedal_N = np.asarray(pedal_N, float)
    rack = p.governor.static_gain_mm_per_N * pedal_N
    return np.stack([rack, np.zeros_like(rack), rack / p.engine.ke_mm_per_rpm], axis=-1)
