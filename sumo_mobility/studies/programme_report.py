"""The reports of a programme study, for the agency that adopts the programme.

Every file is written whole or not at all (a temp file, then ``os.replace``), so a study
killed while reporting leaves the previous report, never half a new one.  The files:

programme.csv   year, section, treatment, cost, IRI before (predicted that year) and after
budget.csv      per year: budget, available (with carry-over), spent, carried, use
condition.csv   good/fair/poor lane-km shares per year, with and without (FHWA bands)
sections.csv    per section: strategy, PV cost and benefit, NPV, BCR, NPV/cost, EIRR, and
                the benefit's interval from a bootstrap over the seeds
alternatives.csv every strategy of every section, with its incremental BCR
check.csv       simulated vs predicted road-user cost per checked state, and the changes
sensitivity.csv value of time, discount rate, works costs ±20 %, re-solved without runs
switch_points.csv where a change of each of them first alters the optimal programme
summary.json    NPV, BCR, EIRR, status, the gap, versions, options
iri.png, tornado.png, sections.geojson, report.md
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .. import network
from ..maintenance import programme as pg
from ..scenario import provenance
from . import benefit_bootstrap as bb
from . import cost_runs as cr

if TYPE_CHECKING:  # the study's result type only: the study imports this module to write
    from .programme_study import StudyRun


def write_atomically(path: Path, write) -> Path:
    """``write(tmp_path)`` then os.replace onto ``path``: a reader never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    os.close(fd)
    try:
        write(Path(tmp))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def _csv(path: Path, df: pd.DataFrame) -> Path:
    return write_atomically(path, lambda p: df.to_csv(p, index=False))


def _text(path: Path, text: str) -> Path:
    return write_atomically(path, lambda p: p.write_text(text))


def _finite(x):
    return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else x


def programme_table(r: StudyRun) -> pd.DataFrame:
    """One row per works: the IRI before is the predicted one at the start of that year."""
    sec = {x.section.section_id: x.section for x in r.study.sections}
    rows = []
    for s in r.result.sections:
        section, base, t0 = sec[s.section_id], sec[s.section_id].iri_m_per_km, 0
        for y, tr in s.strategy.works:
            before = base * math.exp(section.iri_rate_per_yr * (y - t0))
            rows.append({"year": y, "section": s.section_id, "treatment": tr.name,
                         "cost": section.cost_of(tr), "iri_before_m_per_km": round(before, 3),
                         "iri_after_m_per_km": tr.iri_after_m_per_km})
            base, t0 = tr.iri_after_m_per_km, y
    cols = ["year", "section", "treatment", "cost", "iri_before_m_per_km", "iri_after_m_per_km"]
    return pd.DataFrame(rows, columns=cols).sort_values(["year", "section"], kind="stable")


def sections_table(r: StudyRun) -> pd.DataFrame:
    """The solver's section table with the bootstrap's benefit interval of each section's
    tested strategy (the chosen one, or the best alternative of a section left alone)."""
    cols = ["section_id", "strategy_tested", "pv_road_user_saving", "pv_road_user_saving_low",
            "pv_road_user_saving_high", "pv_benefit", "pv_benefit_low", "pv_benefit_high",
            "npv_low", "npv_high", "benefit_distinguishable", "note"]
    b = r.benefits.reindex(columns=cols).rename(columns={"pv_benefit": "tested_pv_benefit"})
    return r.result.table().merge(b, on="section_id", how="left")


def alternatives_table(r: StudyRun) -> pd.DataFrame:
    """Every strategy of every section with the incremental BCR against its defender."""
    frames = [r.result.alternatives(s.section_id).assign(section_id=s.section_id)
              for s in r.result.sections]
    df = pd.concat(frames, ignore_index=True)
    return df[["section_id", *[c for c in df.columns if c != "section_id"]]]


def not_distinguishable(r: StudyRun) -> list:
    """Sections with works whose benefit's interval reaches zero."""
    b = r.benefits
    if "benefit_distinguishable" not in b:
        return []
    m = b["chosen"] & b["pv_benefit_low"].notna() & ~b["benefit_distinguishable"].astype(bool)
    return list(b.loc[m & (b["strategy_tested"] != "do-nothing"), "section_id"])


def budget_table(r: StudyRun) -> pd.DataFrame:
    y = r.result.years_table().reset_index()
    return pd.DataFrame({"year": y["year"], "budget": y["budget"], "available": y["available"],
                         "spent": y["spend"], "carried": y["carry_out"],
                         "use": y["budget_use"]})


def condition_table(r: StudyRun) -> pd.DataFrame:
    y = r.result.years_table().reset_index()
    keep = ["year", "good_share", "fair_share", "poor_share", "good_share_do_nothing",
            "fair_share_do_nothing", "poor_share_do_nothing", "max_poor_share"]
    out = y[keep].copy()
    out.insert(1, "mean_iri_m_per_km", mean_iri(r, "iri_by_yr"))
    out.insert(2, "mean_iri_do_nothing_m_per_km", mean_iri(r, "iri_do_nothing_by_yr"))
    return out


def mean_iri(r: StudyRun, attr: str) -> np.ndarray:
    """The sections' lane-km weighted mean IRI per year [m/km]."""
    km = np.array([x.section.lane_km for x in r.study.sections])
    iri = np.array([getattr(s, attr) for s in r.result.sections])
    return km @ iri / km.sum()


def check_table(r: StudyRun) -> pd.DataFrame:
    t = cr.checks_table(r.checks).assign(kind="total")
    ch = r.changes.rename(columns={"simulated_change": "simulated",
                                   "predicted_change": "predicted"}).assign(kind="change")
    return pd.concat([t, ch], ignore_index=True)[
        ["kind", "state", "simulated", "predicted", "gap_percent", "flagged"]]


def geojson(r: StudyRun) -> dict:
    """The sections as LineStrings (one per edge, in a MultiLineString) with IRI today, the
    treatment and its year; WGS84 where the network has a projection."""
    st = r.study
    net = _net_of(st)
    shapes, projected = network.edge_shapes(net, [e for x in st.sections for e in x.edges])
    feats = []
    for x, s in zip(st.sections, r.result.sections):
        works = s.strategy.works
        props = {"section": x.section.section_id, "edges": list(x.edges),
                 "iri_today_m_per_km": round(x.section.iri_m_per_km, 3),
                 "strategy": s.strategy.name,
                 "treatment": works[0][1].name if works else None,
                 "year": works[0][0] if works else None,
                 "iri_end_m_per_km": round(float(s.iri_by_yr[-1]), 3),
                 "npv": round(s.npv, 2)}
        feats.append({"type": "Feature", "properties": props, "geometry": {
            "type": "MultiLineString", "coordinates": [[list(p) for p in shapes[e]]
                                                       for e in x.edges]}})
    fc = {"type": "FeatureCollection", "name": st.name, "features": feats,
          "properties": {"network": str(net), "wgs84": projected}}
    if not projected:
        fc["properties"]["note"] = (
            f"{Path(net).name} has no geographic projection (projParameter '!'): coordinates "
            f"are the network's own x/y in metres, NOT longitude/latitude; a GIS must place "
            f"them in a local frame")
        fc["crs"] = {"type": "name", "properties": {"name": "LOCAL_NETWORK_FRAME_METRES"}}
    return fc


def _net_of(st) -> Path:
    from ..scenario import scenario_file as scn
    return scn.load(st.base, st.base_set).net


def _plot_iri(r: StudyRun, path: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    years = np.arange(r.study.period_yr)
    fig, ax = plt.subplots(figsize=(7, 4))
    for s in r.result.sections:
        ax.plot(years, s.iri_by_yr, color="0.75", lw=0.8)
    ax.plot(years, mean_iri(r, "iri_by_yr"), lw=2.2, label="network, with the programme")
    ax.plot(years, mean_iri(r, "iri_do_nothing_by_yr"), lw=2.2, ls="--",
            label="network, do nothing")
    for y, name in ((pg.GOOD_BELOW_M_PER_KM, "good/fair"), (pg.POOR_ABOVE_M_PER_KM, "fair/poor")):
        ax.axhline(y, color="k", lw=0.6, ls=":")
        ax.text(years[-1], y, f" {name}", va="bottom", ha="right", fontsize=7)
    ax.set(xlabel="year", ylabel="IRI [m/km] (lane-km mean; grey: sections)",
           title=f"{r.study.name}: network IRI")
    ax.legend(fontsize=8)
    fig.tight_layout()
    write_atomically(path, lambda p: fig.savefig(p, format="png", dpi=110))
    plt.close(fig)
    return path


def _plot_tornado(r: StudyRun, path: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    s, base = r.sensitivity, r.result.npv
    params = list(dict.fromkeys(s["parameter"]))
    fig, ax = plt.subplots(figsize=(7, 3))
    for i, p in enumerate(params):
        rows = s[s.parameter == p]
        for _, row in rows.iterrows():
            v = row["npv_chosen_programme"] - base
            ax.barh(i, v, left=base, color="tab:red" if row["change_percent"] < 0 else
                    "tab:blue", alpha=0.8)
            mark = (" *" if row["optimum_changes"] else "") + \
                ("" if row["chosen_within_budgets"] else " (over budget)")
            ax.text(base + v, i, f" {row['change_percent']:+.0f} %{mark}", va="center",
                    fontsize=7)
    ax.axvline(base, color="k", lw=0.8)
    ax.set_yticks(range(len(params)), params)
    ax.set(xlabel=f"NPV of the chosen programme [{r.study.unit.currency}] (* the optimum "
                  f"changes)", title="sensitivity, ±20 %")
    fig.tight_layout()
    write_atomically(path, lambda p: fig.savefig(p, format="png", dpi=110))
    plt.close(fig)
    return path


def summary(r: StudyRun, wall_s: float) -> dict:
    res = r.result
    worst = max((abs(c.gap) for c in r.checks), default=math.nan)
    return {
        "name": r.study.name, "study": str(r.study.source), "npv": res.npv,
        "pv_capital": res.pv_capital, "pv_benefit": res.pv_benefit, "bcr": _finite(res.bcr),
        "eirr": _finite(res.eirr), "eirr_reason": res.eirr_reason, "status": res.status,
        "mip_gap": _finite(res.mip_gap), "currency": r.study.unit.currency,
        "sections": [{"section": s.section_id, "strategy": s.strategy.name, "npv": s.npv,
                      "bcr": _finite(s.bcr), "eirr": _finite(s.eirr)} for s in res.sections],
        "gap": {"max_abs_total_percent": 100 * worst,
                "flag_threshold_percent": 100 * cr.GAP_FLAG,
                "flagged": bool(any(c.flagged for c in r.checks)
                                or r.changes["flagged"].any()),
                "checks": [{"state": c.state, "simulated": c.simulated,
                            "predicted": c.predicted, "gap_percent": 100 * c.gap,
                            "flagged": c.flagged} for c in r.checks],
                "changes": json.loads(r.changes.to_json(orient="records"))},
        "benefit_not_distinguishable_from_zero": not_distinguishable(r),
        "bootstrap": {"resamples": bb.N_RESAMPLES, "confidence": bb.CONFIDENCE,
                      "rng_seed": bb.RNG_SEED},
        "runs": r.runs, "wall_s": round(wall_s, 2),
        "versions": provenance.versions(), "options": r.study.options()}


def _md_table(df: pd.DataFrame, fmt="{:,.2f}") -> str:
    def cell(v):
        if isinstance(v, (float, np.floating)):
            return "" if not math.isfinite(v) else fmt.format(v)
        return str(v)
    head = "| " + " | ".join(map(str, df.columns)) + " |"
    rule = "|" + "---|" * len(df.columns)
    body = ["| " + " | ".join(cell(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join([head, rule, *body])


def report_md(r: StudyRun, tables: dict, summ: dict) -> str:
    st, res, cur = r.study, r.result, r.study.unit.currency
    flagged = summ["gap"]["flagged"]
    lines = [
        f"# Works programme: {st.name}", "",
        f"Study `{st.source}`, base `{st.base.name}`, {len(st.sections)} sections, "
        f"{st.period_yr} years, discount rate {st.discount_rate:.1%}, traffic growth "
        f"{st.traffic_growth_per_yr:.1%}/yr, BCR >= {st.min_bcr:g}. Deterioration "
        f"IRI0·exp({st.rate_per_yr:g}·t) ({st.rate_source}). Road-user costs from curves at "
        f"IRI levels {list(st.levels)} × seeds {list(st.seeds)}, × {st.periods_per_year:g} "
        f"periods a year. **The treatment catalogue and unit values are illustrative**: put in "
        f"your agency's.", "",
        f"**NPV {res.npv:,.0f} {cur}**, BCR {res.bcr:.2f}, EIRR "
        + (f"{res.eirr:.1%}" if math.isfinite(res.eirr) else f"n/a ({res.eirr_reason})")
        + f", PV of works {res.pv_capital:,.0f} {cur}; solver: {res.status}.", "",
        "## Programme (programme.csv)", "",
        _md_table(tables["programme"]) if len(tables["programme"]) else "No works: nothing "
        "pays back at BCR >= min_bcr within the budgets.", "",
        "## Sections (sections.csv)", "",
        f"`*_low`–`*_high`: the {bb.CONFIDENCE:.0%} intervals of the tested strategy's PV "
        f"road-user saving, PV benefit and NPV from {bb.N_RESAMPLES} bootstrap resamples of "
        "the seeds (one draw for all levels); `benefit_distinguishable`: the road-user "
        "saving's interval lies above zero (residual values and routine savings don't count "
        "there). `strategy_tested` is the chosen strategy, or for a section left alone its "
        "best alternative. Every strategy with its incremental BCR is in alternatives.csv.",
        "", _md_table(tables["sections"]), "",
        (f"**Chosen works whose benefit can't be told from zero:** "
         f"{', '.join(summ['benefit_not_distinguishable_from_zero'])}."
         if summ["benefit_not_distinguishable_from_zero"] else
         "Every chosen works' benefit is above zero at this confidence (or nothing is "
         "chosen)."), "",
        "## Budget use (budget.csv)", "", _md_table(tables["budget"]), "",
        "## Condition, lane-km shares (condition.csv)", "",
        "FHWA bands: good < 1.50 m/km, poor > 2.68 m/km. ![IRI](iri.png)", "",
        _md_table(tables["condition"], "{:.3f}"), "",
        "## Check: simulated against predicted road-user cost (check.csv)", "",
        "The programme's network state simulated directly in the check years (and today), "
        "same seeds, cost per simulated period; gap = (predicted − simulated)/simulated, "
        f"flagged over {100 * cr.GAP_FLAG:g} %. The *changes* from today are what the "
        "benefits are made of; with few seeds their gap is mostly seed noise.", "",
        _md_table(tables["check"]), "",
        ("**FLAGGED: a gap is over 10 %; read the benefits with that error in mind.**"
         if flagged else "No gap over 10 %."), "",
        "## Sensitivity (sensitivity.csv), without re-simulating", "",
        "Each of value of time, discount rate and works costs −20 % and +20 %, re-solved from "
        "the same curves: `npv_chosen_programme` is this programme's NPV under the change, "
        "`chosen_within_budgets` whether it still fits the budgets, `npv_optimal` the new "
        "optimum's NPV, `new_strategies` the sections whose best strategy changes.", "",
        "![tornado](tornado.png)", "", _md_table(tables["sensitivity"]), "",
        "Where the optimum first changes (switch_points.csv): the smallest change of each "
        "parameter, up to ±50 %, at which the optimal programme differs, found by bisection "
        "to under half a per cent; empty where it holds over the whole range.", "",
        _md_table(tables["switch_points"], "{:+.1f}"), "",
        "## Files", "",
        "programme.csv, budget.csv, condition.csv, sections.csv, alternatives.csv, check.csv, "
        "sensitivity.csv, switch_points.csv, summary.json, iri.png, tornado.png, sections.geojson "
        "(" + ("WGS84" if summ.get("wgs84") else
               "the network has no projection: local x/y in metres, see its note") + ").",
        "", f"Runs: {r.runs}.", ""]
    return "\n".join(lines)


def write_all(r: StudyRun, wall_s: float) -> tuple:
    out = r.out_dir
    out.mkdir(parents=True, exist_ok=True)
    tables = {"programme": programme_table(r), "budget": budget_table(r),
              "condition": condition_table(r), "sections": sections_table(r),
              "check": check_table(r), "sensitivity": r.sensitivity,
              "switch_points": r.switches}
    files = [_csv(out / f"{k}.csv", v) for k, v in tables.items()]
    files.append(_csv(out / "alternatives.csv", alternatives_table(r)))
    gj = geojson(r)
    files.append(_text(out / "sections.geojson", json.dumps(gj, indent=1)))
    files += [_plot_iri(r, out / "iri.png"), _plot_tornado(r, out / "tornado.png")]
    summ = summary(r, wall_s)
    summ["wgs84"] = gj["properties"]["wgs84"]
    files.append(_text(out / "summary.json", json.dumps(summ, indent=2)))
    files.append(_text(out / "report.md", report_md(r, tables, summ)))
    return tuple(files)
