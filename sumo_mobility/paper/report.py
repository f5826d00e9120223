"""The ``sumo-mobility paper`` report: the calibration as text and as JSON."""

from __future__ import annotations

import math

import numpy as np

from ..model.mobility import SPEED_TARGET_M_S
from ..model.response import DISTANCE_M
from .calibration import BOUNDS, CD_BOUNDS, MASS_BOUNDS_KG, Calibration

ROW_FIELDS = ("iri_m_per_km", "pedal_force_N", "tractive_force_N", "paper_s", "text_s",
              "is_diagonal", "model_s", "mobility_only_s", "feasible_at_47", "note")
INFEASIBLE = (f"faster than the paper's {SPEED_TARGET_M_S:.0f} m/s allows: from rest, "
              f"{DISTANCE_M:.0f} m at <= {SPEED_TARGET_M_S:.0f} m/s takes more than "
              f"{DISTANCE_M / SPEED_TARGET_M_S:.1f} s, so no reading that keeps to "
              f"{SPEED_TARGET_M_S:.0f} m/s can reproduce it")


def _num(x):
    if x is None:
        return None
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    x = float(x)
    return x if math.isfinite(x) else None


def _row(r) -> dict:
    out = {k: _num(r[k]) if k != "note" else None for k in ROW_FIELDS}
    notes = [str(r["note"])] if isinstance(r.get("note"), str) else []
    if not r["feasible_at_47"]:
        notes.append(INFEASIBLE)
    out["note"] = "; ".join(notes) or None
    return out


def to_dict(cal: Calibration) -> dict:
    return {
        "static_gain_N_per_N": cal.static_gain,
        "table1": [{"pedal_force_N": _num(fy), "tractive_force_N": _num(ft),
                    "model_tractive_force_N": cal.static_gain * fy, "relative_error": _num(e)}
                   for fy, ft, e in zip(cal.table1["pedal_force_N"], cal.table1["tractive_force_N"],
                                        cal.table1_errors)],
        "fit_on": cal.fit_on,
        "bounds": {"mass_kg": list(MASS_BOUNDS_KG), "drag_coefficient": list(CD_BOUNDS)},
        "best_reading": cal.best().name,
        "readings": [{
            "name": r.name, "description": r.description, "params": r.params.flat(),
            "free_parameters": list(r.free),
            "rms_log_error_diagonal": r.rms_log_error_diagonal,
            "rms_log_error_full": r.rms_log_error_full,
            "remark": r.remark or None,
            "rows": [_row(row) for _, row in r.rows.iterrows()],
        } for r in cal.readings],
    }


def _cell(t, paper):
    if not np.isfinite(t):
        return f"{'never':>7} {'':>7}"
    return f"{t:7.1f} {100 * (t / paper - 1):+6.0f}%"


def to_text(cal: Calibration) -> str:
    lines = ["Table 1: chain static gain Ft/Fy (a linear chain has one gain for all rows)",
             f"  fitted K = {cal.static_gain:.3f} N/N"]
    for fy, ft, e in zip(cal.table1["pedal_force_N"], cal.table1["tractive_force_N"],
                         cal.table1_errors):
        lines.append(f"  Fy {fy:5.0f} N  paper Ft {ft:7.0f} N  model {cal.static_gain * fy:8.1f} N"
                     f"  error {100 * e:+5.2f}%")
    lines += ["", f"Readings fitted on the Table 2 {cal.fit_on} (log-time least squares; bounds: "
              + ", ".join(f"{k} {v[0]:g}..{v[1]:g}" for k, v in BOUNDS.items()) + ")"]
    for r in cal.readings:
        f = r.params.flat()
        rms = lambda x: "n/a" if x is None else f"{x:.4f}"  # noqa: E731
        lines.append(f"  {r.name:<14} RMS log error: diagonal {rms(r.rms_log_error_diagonal)}, "
                     f"full {rms(r.rms_log_error_full)}   mass_kg={f['mass_kg']:.1f} "
                     f"drag_coefficient={f['drag_coefficient']:.3f}")
        lines.append(f"  {'':<14} {r.description}")
        if r.remark:
            lines.append(f"  {'':<14} NOTE: {r.remark}")
    names = [r.name for r in cal.readings]
    head = "   Ft N  IRI  Fy N  paper   text " + "".join(f"| {n:^15}" for n in names)
    for title, mask_diag, col in (
            ("Diagonal (Table 1 pairs), pedal step through the chain (model_s)", True, "model_s"),
            ("Diagonal, a step in Ft straight into the mobility model (mobility_only_s)", True,
             "mobility_only_s"),
            ("Every Table 2 cell, pedal step through the chain (model_s); * = diagonal", False,
             "model_s")):
        lines += ["", title, head]
        base = cal.readings[0].rows
        for i, row in base.iterrows():
            if mask_diag and not row["is_diagonal"]:
                continue
            text = f"{row['text_s']:6.1f}" if (isinstance(row["text_s"], float)
                                                and np.isfinite(row["text_s"])
                                                and row["text_s"] != row["paper_s"]) else "      "
            mark = "*" if row["is_diagonal"] and not mask_diag else " "
            cells = "".join(f"| {_cell(r.rows.loc[i, col], row['paper_s'])}" for r in cal.readings)
            flag = "  <- (a)" if not row["feasible_at_47"] else ""
            lines.append(f"{mark}{row['tractive_force_N']:6.0f} {row['iri_m_per_km']:4.1f} "
                         f"{row['pedal_force_N']:5.0f} {row['paper_s']:6.1f} {text} {cells}{flag}")
    lines += ["", "(a) " + INFEASIBLE + "; a reading without that cap (distance) can."]
    lines += ["", f"Best reading on the diagonal: {cal.best().name}"
              f" (RMS log error {cal.best().rms_log_error_diagonal:.4f})"]
    return "\n".join(lines)
