"""Vehicle mobility of eq. 11-13 and its readings, joined to the driveline chain.

Eq. 13 is V(s) = Ft·(α/Mv) / (s² + IRI·s + c), c = (Ko/Mv)·Av·Rw²·Ft/β.  The IRI
[m/km] is used as the paper uses it, as a damping rate [1/s].  The readings:

``paper``
    Literal: Ft is the input, speed the output, distance its integral.  Its steady
    speed is α·β/(Ko·Av·Rw²) whatever Ft and IRI are.  The tabulated time is the
    time to 1000 m.
``settling47``
    The same dynamics with Ko·Av·Rw² fixed so that the steady speed is 47 m/s (the
    paper: "from rest to a speed of 47 m/s"); the tabulated time is read as the
    2 % settling time of v(t).
``distance``
    The transfer function's output read as distance, c dropped:
    Mv·dv/dt = α·Ft − Mv·IRI·v.  The tabulated time is the time to 1000 m.
``distance_drag``
    The output read as distance with c kept: the c-term then pulls on the distance
    travelled since the start, so the vehicle settles at α·β/(Ko·Av·Rw²) metres.

c holds the tractive force of the pedal that is held over the step (its static
value, Ft = K·Fy), which keeps each step linear and exact.

All readings share one physical state vector (``STATES``); acceleration is a
state everywhere, in the distance readings an output that feeds nothing back.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # scipy.signal takes 0.7 s to import; a batch run never needs it
    from scipy import signal

from .driveline import chain_state_space, scipy_signal
from .params import ModelParams

STATES = ("rack_mm", "rack_rate_mm_s", "engine_rpm", "position_m", "speed_m_s", "accel_m_s2")
RACK, RACK_RATE, ENGINE, POS, SPEED, ACCEL = range(6)
N_STATES = len(STATES)
SPEED_TARGET_M_S = 47.0
#: Readings whose tabulated time is a settling time of v rather than a 1000 m time.
SETTLING_READINGS = ("settling47",)


def drag_rate(p: ModelParams, ft_N) -> np.ndarray:
    """c = (Ko/Mv)·Av·Rw²·Ft/β [1/s²] of eq. 13 for a held tractive force [N]."""
    v = p.vehicle
    return v.drag_term_kg_m * np.asarray(ft_N, dtype=float) / (v.driving_wheels_beta * v.mass_kg)


def steady_speed_paper_m_s(p: ModelParams) -> float:
    """α·β/(Ko·Av·Rw²): the literal reading's steady speed, the same for every Ft and IRI."""
    v = p.vehicle
    return v.wheels_alpha * v.driving_wheels_beta / v.drag_term_kg_m


def mobility_tf(p: ModelParams, iri: float, ft_N: float) -> signal.TransferFunction:
    """G_mob(s) = V(s)/Ft(s) of eq. 12-13 at a given IRI [m/km] and tractive force [N]."""
    v = p.vehicle
    return scipy_signal().TransferFunction([v.wheels_alpha / v.mass_kg],
                                   [1.0, float(iri), float(drag_rate(p, ft_N))])


def _mobility_rows(p: ModelParams, iri: float, c: float, ft_row: np.ndarray,
                   ft_dot_row: np.ndarray, n: int) -> np.ndarray:
    """Rows (POS, SPEED, ACCEL) of the state matrix; ``ft_row`` maps states to Ft."""
    k = p.vehicle.wheels_alpha / p.vehicle.mass_kg
    a = np.zeros((n, n))
    a[POS, SPEED] = 1.0
    if p.reading in ("paper", "settling47"):
        a[SPEED, ACCEL] = 1.0
        a[ACCEL] = k * ft_row
        a[ACCEL, ACCEL] -= iri
        a[ACCEL, SPEED] -= c
    else:  # distance readings: v' = k·Ft − IRI·v (− c·x), a = v' carried as an output state
        c_pos = c if p.reading == "distance_drag" else 0.0
        a[SPEED] = k * ft_row
        a[SPEED, SPEED] -= iri
        a[SPEED, POS] -= c_pos
        a[ACCEL] = k * ft_dot_row
        a[ACCEL, ACCEL] -= iri
        a[ACCEL, SPEED] -= c_pos
    return a


def full_system(p: ModelParams, iri: float, pedal_N: float) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) of chain + mobility over ``STATES`` with the pedal force [N] as input."""
    ac, bc, cc = chain_state_space(p)
    n = N_STATES
    ft_row, ft_dot_row = np.zeros(n), np.zeros(n)
    ft_row[:3] = cc
    ft_dot_row[:3] = cc @ ac  # Ft' = C·(A·z + B·u); B·u enters the engine row only via C·B = 0
    c = float(drag_rate(p, p.chain_static_gain * pedal_N))
    a = _mobility_rows(p, iri, c, ft_row, ft_dot_row, n)
    a[:3, :3] = ac
    b = np.zeros(n)
    b[:3] = bc
    return a, b


def mobility_only_system(p: ModelParams, iri: float, ft_N: float) -> tuple[np.ndarray, np.ndarray]:
    """(A, B) over ``STATES`` with a tractive force [N] applied straight to the mobility model.

    The chain rows are zero; the input enters where Ft would.  Used for the paper's
    "step in Ft" experiments (``mobility_only_s``).
    """
    n = N_STATES
    c = float(drag_rate(p, ft_N))
    zero = np.zeros(n)
    a = _mobility_rows(p, iri, c, zero, zero, n)
    b = np.zeros(n)
    k = p.vehicle.wheels_alpha / p.vehicle.mass_kg
    b[ACCEL if p.reading in ("paper", "settling47") else SPEED] = k
    return a, b
