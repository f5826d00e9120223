"""Fitting the paper's free constants to its tables, reading by reading.

What the paper fixes: τn = 30/π, τr = 0.25, β = 2 driving wheels, α = 4 wheels,
the chain's structure and Table 1's forces.  What it leaves out and we choose:

* the governor's dynamics (natural frequency 15 rad/s, damping ratio 0.7: a 2 %
  settling time of about 0.4 s) and rack gain d/b = 0.2 mm/N (50 N → 10 mm);
* the engine lag τe/Ke = 0.3 s;
* the reference body: frontal area 2.2 m², wheel radius 0.30 m, air density
  1.225 kg/m³ (a mid-size car at sea level).

What we fit: Ke, from the chain's static gain against Table 1 (a linear chain has
one gain for every row); then, per reading, the vehicle mass and where it
matters the drag coefficient, to Table 2's 1000 m times (log-time residuals,
``scipy.optimize.least_squares`` within ``MASS_BOUNDS_KG`` and ``CD_BOUNDS``).

By default the fit uses Table 2's diagonal, the 12 cells whose pedal force and
tractive force are a Table 1 pair: only those are states the chain can reach
(any pedal force yields one tractive force).  The other 36 cells are reported,
and are out of sample.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from scipy.optimize import least_squares

from ..model.mobility import SPEED_TARGET_M_S, steady_speed_paper_m_s
from ..model.params import (
    GovernorParams,
    ModelParams,
    TransmissionParams,
    VehicleParams,
    engine_for_static_gain,
)
from ..model.response import DISTANCE_M, event_times

MASS_BOUNDS_KG = (500.0, 40000.0)  # a small car to a loaded truck
CD_BOUNDS = (0.2, 1.5)  # streamlined car to a bluff truck body
GOVERNOR = GovernorParams.from_dynamics(natural_freq_rad_s=15.0, damping_ratio=0.7,
                                        static_gain_mm_per_N=0.2)
ENGINE_LAG_S = 0.3
REFERENCE_VEHICLE = VehicleParams(mass_kg=1500.0, frontal_area_m2=2.2, drag_coefficient=0.35,
                                  air_density_kg_m3=1.225, wheel_radius_m=0.30)

DESCRIPTIONS = {
    "paper": "literal eq. 13: speed output, distance its integral; time to 1000 m",
    "settling47": "eq. 13 as speed with the steady speed fixed at 47 m/s; the time is the "
                  "2 % settling time of v(t)",
    "distance": "eq. 13's output read as distance, c dropped: Mv·dv/dt = α·Ft − Mv·IRI·v; "
                "time to 1000 m",
    "distance_drag": "eq. 13's output read as distance with c kept (c pulls on the distance "
                     "travelled); time to 1000 m",
}
FREE = {"paper": ("mass_kg", "drag_coefficient"), "settling47": ("mass_kg",),
        "distance": ("mass_kg",), "distance_drag": ("drag_coefficient",)}
BOUNDS = {"mass_kg": MASS_BOUNDS_KG, "drag_coefficient": CD_BOUNDS}


def chain_gain_fit(table1: pd.DataFrame) -> tuple[float, np.ndarray]:
    """The static gain K minimising Σ(K·Fy/Ft − 1)² over Table 1, and each row's error."""
    r = table1["pedal_force_N"].to_numpy(float) / table1["tractive_force_N"].to_numpy(float)
    k = float(np.sum(r) / np.sum(r * r))
    return k, k * r - 1.0


def base_model(static_gain: float, reading: str = "paper") -> ModelParams:
    """The reference model with the chain scaled to ``static_gain`` [N/N]."""
    tr = TransmissionParams()
    engine = engine_for_static_gain(GOVERNOR, tr, REFERENCE_VEHICLE, static_gain, ENGINE_LAG_S)
    p = ModelParams(governor=GOVERNOR, engine=engine, transmission=tr, vehicle=REFERENCE_VEHICLE,
                    reading=reading)
    return apply_constraints(p)


def apply_constraints(p: ModelParams) -> ModelParams:
    """``settling47`` ties the drag coefficient to a steady speed of exactly 47 m/s."""
    if p.reading != "settling47":
        return p
    v = p.vehicle
    cd = (2.0 * v.wheels_alpha * v.driving_wheels_beta
          / (SPEED_TARGET_M_S * v.air_density_kg_m3 * v.frontal_area_m2 * v.wheel_radius_m ** 2))
    return p.with_values(drag_coefficient=cd)


def cell_times(p: ModelParams, cells: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """(model_s, mobility_only_s) per cell: the pedal step through the chain, and Ft straight in."""
    n = len(cells)
    iri = cells["iri_m_per_km"].to_numpy(float)
    # the ratio α·β/(Ko·Av·Rw²), the literal reading's steady speed, is where the
    # distance_drag reading comes to rest [m]
    if p.reading == "distance_drag" and steady_speed_paper_m_s(p) < DISTANCE_M:
        return np.full(n, np.inf), np.full(n, np.inf)
    model = event_times([p] * n, iri, cells["pedal_force_N"].to_numpy(float))
    only = event_times([p] * n, iri, cells["tractive_force_N"].to_numpy(float), mobility_only=True)
    return model, only


def _log_rms(model_s, paper_s) -> float | None:
    err = np.log(np.asarray(model_s, float) / np.asarray(paper_s, float))
    return float(np.sqrt(np.mean(err ** 2))) if np.all(np.isfinite(err)) else None


@dataclass(frozen=True)
class ReadingFit:
    name: str
    description: str
    params: ModelParams
    free: tuple
    rows: pd.DataFrame
    rms_log_error_diagonal: float | None
    rms_log_error_full: float | None
    remark: str = ""


@dataclass(frozen=True)
class Calibration:
    static_gain: float
    table1_errors: np.ndarray
    table1: pd.DataFrame
    fit_on: str
    readings: list = field(default_factory=list)

    def best(self) -> ReadingFit:
        ok = [r for r in self.readings if r.rms_log_error_diagonal is not None]
        return min(ok, key=lambda r: r.rms_log_error_diagonal)


def fit_reading(reading: str, static_gain: float, table2: pd.DataFrame,
                fit_on: str = "diagonal") -> ReadingFit:
    base = base_model(static_gain, reading)
    cells = table2[table2["is_diagonal"]] if fit_on == "diagonal" else table2
    names = FREE[reading]
    remark = ""
    if reading == "distance_drag":
        lo = base.with_values(drag_coefficient=CD_BOUNDS[0])
        p, farthest = lo, steady_speed_paper_m_s(lo)  # where it comes to rest [m]
        if farthest < DISTANCE_M:
            remark = (f"never reaches {DISTANCE_M:.0f} m: within the bounds it comes to rest at "
                      f"{farthest:.0f} m at most (Cd = {CD_BOUNDS[0]}); not fitted")
    if not remark:
        def params_of(x):
            return apply_constraints(base.with_values(**dict(zip(names, np.exp(x)))))

        def residuals(x):
            model, _ = cell_times(params_of(x), cells)
            return np.log(np.minimum(model, 1e6) / cells["paper_s"].to_numpy(float))

        lo = np.log([BOUNDS[n][0] for n in names])
        hi = np.log([BOUNDS[n][1] for n in names])
        x0 = np.log([float(np.sqrt(BOUNDS[n][0] * BOUNDS[n][1])) for n in names])
        sol = least_squares(residuals, x0, bounds=(lo, hi), x_scale=1.0, diff_step=1e-4)
        p = params_of(sol.x)
        at = [n for n, x, a, b in zip(names, sol.x, lo, hi) if np.isclose(x, a) or np.isclose(x, b)]
        if at:
            remark = f"fit stopped at the bound of {', '.join(at)}"
    rows = table_rows(p, table2)
    diag = rows[rows["is_diagonal"]]
    return ReadingFit(reading, DESCRIPTIONS[reading], p, names, rows,
                      _log_rms(diag["model_s"], diag["paper_s"]),
                      _log_rms(rows["model_s"], rows["paper_s"]), remark)


def table_rows(p: ModelParams, table2: pd.DataFrame) -> pd.DataFrame:
    rows = table2.copy()
    model, only = cell_times(p, rows)
    rows["model_s"] = model
    rows["mobility_only_s"] = only
    rows["log_error_model"] = np.log(model / rows["paper_s"])
    rows["log_error_mobility_only"] = np.log(only / rows["paper_s"])
    # From rest, 1000 m at never more than 47 m/s takes longer than 1000/47 s.
    rows["feasible_at_47"] = rows["paper_s"] > DISTANCE_M / SPEED_TARGET_M_S
    return rows


def calibrate(tables, fit_on: str = "diagonal", readings=tuple(DESCRIPTIONS)) -> Calibration:
    if fit_on not in ("diagonal", "full"):
        raise ValueError(f"fit_on must be 'diagonal' or 'full', got {fit_on!r}")
    k, errors = chain_gain_fit(tables.table1)
    fits = [fit_reading(r, k, tables.table2, fit_on) for r in readings]
    return Calibration(k, errors, tables.table1, fit_on, fits)
