"""The report folder of a prioritisation study: the ranking as CSV and Markdown, and PNG
charts (benefit-cost by treatment; the network by IRI before and after the package;
corridor travel-time distributions before and after)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from ..scenario import provenance
from . import prioritize as pz

if TYPE_CHECKING:  # the study's result type only: the study imports this module to write
    from .prioritize_study import StudyResult

COLUMNS = ["rank", "treatment", "chosen", "significant", "cost", "vehicle_hours_saved_per_year",
           "vehicle_hours_saved_ci_low", "vehicle_hours_saved_ci_high", "fuel_l_saved",
           "benefit_per_year", "present_value", "npv", "bcr", "bcr_ci_low", "bcr_ci_high", "seeds"]


def write(r, m1: pd.DataFrame, m2: pd.DataFrame) -> dict:
    import matplotlib
    matplotlib.use("Agg")
    d = r.out_dir / "report"
    d.mkdir(parents=True, exist_ok=True)
    files = {"ranking_csv": d / "ranking.csv", "ranking_md": d / "ranking.md"}
    r.ranking.to_csv(files["ranking_csv"], index=False)
    files["ranking_md"].write_text(markdown(r))
    files["summary"] = write_summary(r, d / "summary.json")
    files["bcr_png"] = bcr_chart(r, d / "benefit_cost.png")
    files["network_png"] = network_chart(r, d / "network_iri_before_after.png")
    tt = d / "travel_times_before_after.png"
    if len(m2):
        files["travel_times_png"] = travel_time_chart(m1, m2, tt)
    else:
        tt.unlink(missing_ok=True)  # no package: no "after" (nor one from an earlier study)
    return files



def summary_json(r: StudyResult) -> dict:
    pk = r.package.iloc[0].to_dict() if len(r.package) else {}
    return {"study": r.study.name, "budget": r.study.budget, "currency": r.study.money.currency,
            "chosen": r.chosen, "package": {k: pk.get(k) for k in (
                "cost", "benefit", "benefit_per_year", "present_value", "npv", "bcr",
                "vehicle_hours_saved_per_year")}, "min_bcr": r.study.min_bcr,
            "sum_of_singles": r.sum_of_singles if r.chosen else {},
            "failed_runs": r.failed_runs, "versions": provenance.versions()}


def write_summary(r: StudyResult, path: Path) -> Path:
    path.write_text(json.dumps(summary_json(r), indent=2, default=float) + "\n")
    return path

def _fmt(v, nd=0):
    return "–" if v is None or (isinstance(v, float) and not np.isfinite(v)) else f"{v:,.{nd}f}"


def _ci(row, col, scale=1.0, nd=0):
    lo, hi = row.get(f"{col}_ci_low"), row.get(f"{col}_ci_high")
    if lo is None or not np.isfinite(lo):
        return ""
    return f" [{_fmt(lo * scale, nd)}, {_fmt(hi * scale, nd)}]"


def _stat(col: str) -> str:
    return "p85" if col.startswith("change_p85_s[") else "mean"


def markdown(r) -> str:
    st, cur = r.study, r.study.money.currency
    by = {t.name: t for t in st.treatments}
    corridor_cols = [c for c in r.ranking.columns
                     if c.startswith(("change_mean_s[", "change_p85_s["))
                     and not c.endswith(("_low", "_high"))]
    lines = [f"# {st.name}: treatments ranked by benefit-cost ratio", "",
             f"Base scenario `{st.base.name}`, seeds {list(st.seeds)}; analysis period "
             f"{st.period_h:g} h, {st.periods_per_year:g} periods a year; value of time "
             f"{st.money.value_of_time_per_vehicle_h:g} {cur} per vehicle-hour"
             + (f" ({', '.join(f'{k}: {v:g}' for k, v in st.money.by_type)})"
                if st.money.by_type else "")
             + f"; discount rate {st.money.discount_rate:g}; budget {_fmt(st.budget)} {cur}.",
             "Intervals are 95 % across seeds (paired by seed with the base case).", "",
             "| rank | treatment | edges | IRI before → after | cost | vehicle-h saved / year "
             "| fuel saved / period [l] | "
             + " | ".join(f"Δ {_stat(c)} {c[c.index('[') + 1:-1]} [s]" for c in corridor_cols)
             + " | BCR | benefit > 0 (95 %) | chosen |",
             "|" + "---|" * (9 + len(corridor_cols))]
    for row in r.ranking.to_dict("records"):
        t = by[row["treatment"]]
        per_year = st.periods_per_year
        lines.append(
            f"| {row['rank']} | {t.name} | {', '.join(t.edges)} | "
            f"{min(t.iri_before):.1f}–{max(t.iri_before):.1f} → {t.iri_after_m_per_km:.1f} | "
            f"{_fmt(t.cost)} | {_fmt(row['vehicle_hours_saved'] * per_year, 0)}"
            f"{_ci(row, 'vehicle_hours_saved', per_year)} | {_fmt(row['fuel_l_saved'], 1)} | "
            + " | ".join(f"{row[c]:+.1f}{_ci(row, c, nd=1)}" for c in corridor_cols)
            + f" | {row['bcr']:.2f}{_ci(row, 'bcr', nd=2)} | "
            f"{'yes' if row['significant'] else 'no'} | {'yes' if row['chosen'] else ''} |")
    lines += ["", "## The package within the budget", ""]
    unsure = int((~r.ranking["significant"] & (r.ranking["benefit"] > 0)).sum())
    if unsure:
        lines += [f"{unsure} treatment(s) have a positive mean benefit whose 95 % interval "
                  f"across the {len(st.seeds)} seeds includes zero"
                  + (" and are not funded (`only_significant = true`)"
                     if st.only_significant else "") + ". More seeds narrow the intervals.",
                  ""]
    below = int((r.ranking["bcr"] < st.min_bcr).sum())
    lines += [f"The package maximises net present value with BCR >= {st.min_bcr:g} "
              f"(`min_bcr`); {below} of {len(r.ranking)} treatment(s) are below that ratio.",
              ""]
    if not r.chosen:
        lines.append("No treatment qualifies within the budget.")
    else:
        pk, ss = r.package.iloc[0], r.sum_of_singles
        lines += [f"Chosen: {', '.join(r.chosen)} (cost {_fmt(ss['cost'])} {cur} of "
                  f"{_fmt(st.budget)}).", "",
                  "| | run together | sum of the singles |", "|---|---|---|",
                  f"| vehicle-hours saved per year | {_fmt(pk['vehicle_hours_saved_per_year'])}"
                  f"{_ci(pk, 'vehicle_hours_saved', st.periods_per_year)} | "
                  f"{_fmt(ss['vehicle_hours_saved_per_year'])} |",
                  f"| benefit per year [{cur}] | {_fmt(pk['benefit_per_year'])} | "
                  f"{_fmt(ss['benefit_per_year'])} |",
                  f"| present value [{cur}] | {_fmt(pk['present_value'])} | "
                  f"{_fmt(ss['present_value'])} |",
                  f"| benefit-cost ratio | {pk['bcr']:.2f}{_ci(pk, 'bcr', nd=2)} | "
                  f"{ss['present_value'] / ss['cost']:.2f} |", "",
                  "Treatments interact on a network (traffic reroutes, a smoother link draws "
                  "traffic), so the package run together is the figure to fund by."]
    if r.failed_runs:
        lines += ["", f"**{r.failed_runs} run(s) failed**; see `singles/manifest.csv` and "
                      "`package/manifest.csv`. Seeds without both runs are left out."]
    fuel = st.fuel
    lines += ["", "## Fuel", "",
              "SUMO's emission model gives each vehicle's fuel from its speed and acceleration."
              + (f" The NCHRP Report 720 roughness adjustment is on: fuel on an edge × (1 + "
                 f"{fuel.percent_per_m_per_km:g} %/(m/km) × max(IRI − "
                 f"{fuel.reference_iri_m_per_km:g}, 0))." if fuel.enabled else
                 " The NCHRP Report 720 roughness adjustment is off."),
              "Fuel is a benefit in money only with `money.fuel_price_per_l`"
              + (f" ({st.money.fuel_price_per_l:g} {cur}/l here)."
                 if st.money.fuel_price_per_l is not None else " (not set here).")]
    return "\n".join(lines) + "\n"


def bcr_chart(r, path: Path) -> Path:
    import matplotlib.pyplot as plt
    rk = r.ranking.iloc[::-1]
    fig, ax = plt.subplots(figsize=(8, 0.5 * len(rk) + 1.6))
    colors = ["tab:green" if c else "tab:gray" for c in rk["chosen"]]
    lo = (rk["bcr"] - rk["bcr_ci_low"]).fillna(0).clip(lower=0)
    hi = (rk["bcr_ci_high"] - rk["bcr"]).fillna(0).clip(lower=0)
    ax.barh(rk["treatment"], rk["bcr"], xerr=[lo, hi], color=colors, capsize=3)
    ax.axvline(1.0, color="k", lw=0.8, ls="--")
    ax.set_xlabel("benefit-cost ratio (95 % interval across seeds); green: in the package")
    ax.set_title(f"{r.study.name}: budget {r.study.budget:,.0f} {r.study.money.currency}")
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def network_chart(r, path: Path) -> Path:
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    from .. import network
    from ..scenario import scenario_file as scenario
    from ..simulation.rerun_log import IRI_SCALE, iri_colors
    base = scenario.load(r.study.base, r.study.base_set)
    edges, before = pz.scenario_iri(base)
    after = before.copy()
    for t in r.study.treatments:
        if t.name in r.chosen:
            after.loc[list(t.edges)] = np.minimum(after.loc[list(t.edges)], t.iri_after_m_per_km)
    net = network.load_net(base.net)
    ids = edges.loc[edges["road"], "edge_id"].tolist()
    shapes = [np.asarray(net.getEdge(e).getShape(), float) for e in ids]
    xy = np.vstack(shapes)
    w, h = np.ptp(xy[:, 0]) or 1.0, np.ptp(xy[:, 1]) or 1.0
    wide = w / h > 1.6  # a corridor: one map above the other
    fig, axes = plt.subplots(2 if wide else 1, 1 if wide else 2, sharex=True, sharey=True,
                             figsize=(11, 2 * min(11 * h / w, 5) + 1.2) if wide else (13, 6))
    for ax, iri, title in ((axes[0], before, "today"), (axes[1], after, "after the package")):
        lc = LineCollection(shapes, colors=iri_colors(iri.loc[ids].to_numpy()) / 255.0,
                            linewidths=2.2)
        ax.add_collection(lc)
        ax.autoscale()
        ax.set_aspect("equal")
        ax.set_title(f"IRI {title}")
        ax.set_xticks([])
        ax.set_yticks([])
    handles = [plt.Line2D([], [], color=np.array(c) / 255.0, lw=3, label=f"{v:g}")
               for v, c in IRI_SCALE[:-1]]
    fig.legend(handles=handles, title="IRI [m/km]", loc="center right")
    fig.tight_layout(rect=(0, 0, 0.92, 1))
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def travel_time_chart(m1: pd.DataFrame, m2: pd.DataFrame, path: Path) -> Path:
    import matplotlib.pyplot as plt

    def pooled(m, variant):
        rows = m[m["variant"] == variant]["_travel_times"].tolist()
        return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame(
            columns=["corridor", "travel_time_s"])

    b, p = pooled(m1, pz.BASE), pooled(m2, pz.PACKAGE)
    corridors = sorted(set(b["corridor"]) | set(p["corridor"]))
    fig, axes = plt.subplots(1, max(len(corridors), 1), figsize=(5.5 * max(len(corridors), 1),
                                                                4), squeeze=False)
    for ax, c in zip(axes[0], corridors):
        x0 = b.loc[b["corridor"] == c, "travel_time_s"]
        x1 = p.loc[p["corridor"] == c, "travel_time_s"]
        bins = np.histogram_bin_edges(pd.concat([x0, x1]), bins=30)
        ax.hist(x0, bins=bins, alpha=0.55, label=f"today (mean {x0.mean():.0f} s)")
        ax.hist(x1, bins=bins, alpha=0.55, label=f"package (mean {x1.mean():.0f} s)")
        ax.set_title(c)
        ax.set_xlabel("travel time [s], all seeds")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
