"""PNG figures of the model: step responses, and model against the paper's Table 2."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..model.mobility import SPEED_TARGET_M_S
from ..model.response import DISTANCE_M, step_response


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def step_responses(cal, path: Path, iris=(2.0, 3.0, 3.5), pedals=(50, 100, 150, 200)) -> Path:
    """Tractive force, speed and distance after a pedal step, per fitted reading."""
    plt = _pyplot()
    fits = [r for r in cal.readings if r.rms_log_error_diagonal is not None]
    fig, axes = plt.subplots(len(fits) + 1, 2, figsize=(11, 3.2 * (len(fits) + 1)))
    t_chain = np.linspace(0, 2.0, 401)
    ax = axes[0, 0]
    for fy in pedals:
        ax.plot(t_chain, step_response(fits[0].params, 2.0, fy, t_chain)["tractive_force_N"],
                label=f"Fy {fy} N")
    ax.set(title="Driveline chain: Ft after a pedal step", xlabel="t [s]", ylabel="Ft [N]")
    ax.legend(fontsize=7)
    axes[0, 1].axis("off")
    for row, fit in zip(axes[1:], fits):
        t_end = float(np.nanmax(np.where(np.isfinite(fit.rows["model_s"]), fit.rows["model_s"], 0)))
        t = np.linspace(0, 1.2 * t_end, 600)
        for iri, style in zip(iris, ("-", "--", ":")):
            for fy, color in zip(pedals, ("C0", "C1", "C2", "C3")):
                r = step_response(fit.params, iri, fy, t)
                row[0].plot(t, r["speed_m_s"], style, color=color, lw=1,
                            label=f"IRI {iri}, {fy} N"
                            if iri == iris[0] or fy == pedals[0] else None)
                row[1].plot(t, r["position_m"], style, color=color, lw=1)
        row[0].set(title=f"{fit.name}: speed", xlabel="t [s]", ylabel="v [m/s]")
        row[1].axhline(1000, color="k", lw=0.5)
        row[1].set(title=f"{fit.name}: distance (- IRI 2.0, -- 3.0, : 3.5)", xlabel="t [s]",
                   ylabel="x [m]", ylim=(0, 1500))
        row[0].legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def model_vs_paper(cal, path: Path) -> Path:
    """Each reading's time against Table 2, diagonal cells filled, others hollow."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 6))
    lim = (5, 400)
    ax.plot(lim, lim, "k-", lw=0.7)
    for k, fit in enumerate(cal.readings):
        r = fit.rows
        if not np.isfinite(r["model_s"]).any():
            continue
        d = r["is_diagonal"].to_numpy()
        c = f"C{k}"
        label = f"{fit.name} (diag RMS {fit.rms_log_error_diagonal:.3f})"
        ax.scatter(r["paper_s"][d], r["model_s"][d], color=c, label=label, s=30)
        ax.scatter(r["paper_s"][~d], r["model_s"][~d], facecolors="none", edgecolors=c, s=18)
    ax.axvline(DISTANCE_M / SPEED_TARGET_M_S, color="grey", ls=":", lw=1)
    ax.text(DISTANCE_M / SPEED_TARGET_M_S * 0.97, 6,
            f"{DISTANCE_M:.0f} m at {SPEED_TARGET_M_S:.0f} m/s", rotation=90, ha="right",
            va="bottom",
            fontsize=7)
    ax.set(xscale="log", yscale="log", xlim=lim, ylim=lim, xlabel="paper Table 2 time [s]",
           ylabel="model time [s]", title="Model vs paper (filled: Table 1 pairs)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
