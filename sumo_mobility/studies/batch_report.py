"""A batch's results as a printed overview and PNG plots: travel time against the swept
setting (IRI first), one line per combination of the other settings, seeds pooled."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pandas as pd

from .batch import BatchError, load_results

SEED_KEY = "sumo.seed"


def _varied(root: Path) -> list[str]:
    plan = root / "plan.json"
    if not plan.is_file():
        raise BatchError(f"{root}: no plan.json (is this a batch output folder?)")
    return json.loads(plan.read_text())["varied"]


def _groups(df: pd.DataFrame, varied: list[str]) -> list[str]:
    keys = [k for k in varied if k != SEED_KEY and k in df and df[k].nunique(dropna=False) > 1]
    if "variant" in df and df["variant"].nunique() > 1:
        keys = ["variant"] + keys
    return keys


def overview(df: pd.DataFrame, varied: list[str] | None = None) -> pd.DataFrame:
    """Per corridor and setting (seeds pooled): runs, traversals, mean and p85 travel time
    (means over the seeds) and the spread of the mean across seeds."""
    varied = varied if varied is not None else list(df.attrs.get("varied", []))
    keys = _groups(df, varied) + ["corridor"]
    g = df.groupby(keys, dropna=False, sort=False)
    out = g.agg(runs=("run_id", "size"), traversals=("count", "sum"),
                mean_s=("mean_s", "mean"), p85_s=("p85_s", "mean"),
                mean_s_sd=("mean_s", "std")).reset_index()
    return out


def _x_key(df: pd.DataFrame, keys: list[str]) -> str | None:
    numeric = [k for k in keys if k != "variant" and pd.api.types.is_numeric_dtype(df[k])]
    if not numeric:
        return None
    iri = [k for k in numeric if k.startswith("iri.")]
    return (iri or sorted(numeric, key=lambda k: -df[k].nunique()))[0]


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def report(root, out=None) -> tuple[pd.DataFrame, list[Path]]:
    """Plot every corridor's mean travel time against the swept setting; return the
    results table and the files written."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    root = Path(root)
    df = load_results(root)
    varied = _varied(root)
    df.attrs["varied"] = varied
    out = Path(out) if out is not None else root / "report"
    out.mkdir(parents=True, exist_ok=True)
    if df.empty:
        raise BatchError(f"{root}: no complete runs to report")
    ov = overview(df, varied)
    keys = _groups(df, varied)
    x = _x_key(df, keys)
    files = []
    for corridor, c in ov.groupby("corridor", sort=False):
        fig, ax = plt.subplots(figsize=(9.5, 4.8))
        if x is not None:
            lines = [k for k in keys if k != x]
            for label, d in (c.groupby(lines, sort=False) if lines else [("", c)]):
                d = d.sort_values(x)
                name = ", ".join(f"{k}={v}" for k, v in zip(
                    lines, label if isinstance(label, tuple) else (label,))) if lines else None
                ax.errorbar(d[x], d["mean_s"], yerr=d["mean_s_sd"].fillna(0.0), marker="o",
                            capsize=3, label=name)
            ax.set_xlabel(x)
        else:
            labels = [", ".join(str(r[k]) for k in keys) or "run" for _, r in c.iterrows()]
            ax.bar(labels, c["mean_s"], yerr=c["mean_s_sd"].fillna(0.0), capsize=3)
            ax.tick_params(axis="x", rotation=30)
        seeds = df[SEED_KEY].nunique() if SEED_KEY in df else 1
        ax.set_ylabel("mean travel time [s]")
        ax.set_title(f"{corridor}: mean over {seeds} seed(s), bars = sd across seeds")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
        ax.grid(alpha=0.3)
        fig.tight_layout()
        path = out / f"{_safe(corridor)}_mean_s{'_vs_' + _safe(x) if x else ''}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        files.append(path)
    ov.to_csv(out / "overview.csv", index=False)
    return df, files
