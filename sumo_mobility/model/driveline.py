"""The driveline chain of eq. 1-10: pedal force Fy [N] → tractive force Ft [N].

Each stage is a ``scipy.signal.TransferFunction`` built from the parameters, so the
chain can be inspected and simulated with SciPy's own tools; the stepper uses the
equivalent physical state-space form of :func:`chain_state_space`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # scipy.signal takes 0.7 s to import; a batch run never needs it
    from scipy import signal

from .params import ModelParams, PhysicalParams


def governor_tf(p: ModelParams) -> signal.TransferFunction:
    """G1(s) = d / (s² + a·s + b): pedal force [N] → fuel-rack travel [mm] (eq. 2)."""
    g = p.governor
    return scipy_signal().TransferFunction([g.d_mm_per_N_s2], [1.0, g.a_per_s, g.b_per_s2])


def engine_tf(p: ModelParams) -> signal.TransferFunction:
    """G2(s) = 1 / (τe·s + Ke): rack travel [mm] → engine speed [rpm] (eq. 5)."""
    e = p.engine
    return scipy_signal().TransferFunction([1.0], [e.tau_e_mm_s_per_rpm, e.ke_mm_per_rpm])


def gear_train_tf(p: ModelParams) -> signal.TransferFunction:
    """G3(s) = 1/τn: engine speed [rpm] → primary-shaft speed ω1 [rad/s] (eq. 6)."""
    return scipy_signal().TransferFunction([1.0 / p.transmission.tau_n_rpm_s_per_rad], [1.0])


def differential_tf(p: ModelParams) -> signal.TransferFunction:
    """G4(s) = τr: ω1 → secondary-shaft speed ω2 [rad/s] (eq. 7-8)."""
    return scipy_signal().TransferFunction([p.transmission.tau_r_ratio], [1.0])


def wheel_tf(p: ModelParams) -> signal.TransferFunction:
    """G5(s) = Rw/β: ω2 → tractive force Ft [N] (eq. 10)."""
    return scipy_signal().TransferFunction([p.wheel_gain], [1.0])


def stages(p: ModelParams) -> dict[str, signal.TransferFunction]:
    return {"governor": governor_tf(p), "engine": engine_tf(p), "gear_train": gear_train_tf(p),
            "differential": differential_tf(p), "wheel": wheel_tf(p)}


def series(*tfs: signal.TransferFunction) -> signal.TransferFunction:
    """The series connection of transfer functions (their product)."""
    num, den = np.array([1.0]), np.array([1.0])
    for tf in tfs:
        num, den = np.polymul(num, tf.num), np.polymul(den, tf.den)
    return scipy_signal().TransferFunction(num, den)


def chain_tf(p: ModelParams) -> signal.TransferFunction:
    """Ft(s)/Fy(s), the whole chain of Figure 7."""
    return series(*stages(p).values())


def static_gain(tf: signal.TransferFunction) -> float:
    """G(0) = num(0)/den(0)."""
    return float(np.polyval(tf.num, 0.0) / np.polyval(tf.den, 0.0))


def chain_state_space(p: ModelParams | PhysicalParams) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C) of the chain in physical states [rack mm, rack rate mm/s, engine rpm].

    The output row C gives Ft [N]; unlike ``tf2ss`` every state keeps its meaning,
    so a vehicle's chain state survives a change of road (IRI) untouched.
    """
    g, e = p.governor, p.engine
    a = np.array([[0.0, 1.0, 0.0],
                  [-g.b_per_s2, -g.a_per_s, 0.0],
                  [1.0 / e.tau_e_mm_s_per_rpm, 0.0, -e.ke_mm_per_rpm / e.tau_e_mm_s_per_rpm]])
    b = np.array([0.0, g.d_mm_per_N_s2, 0.0])
    c = np.array([0.0, 0.0, p.wheel_gain / p.transmission.tau_n_rpm_s_per_rad
                  * p.transmission.tau_r_ratio])
    return a, b, c


def scipy_signal():
    from scipy import signal
    return signal
