"""Roughness progression fitted on LTPP, and how well it predicts sites it never saw.

Run: python bench/deterioration_fit.py [--data DIR] [--files raw_merged|clean] [--k 3]
                                       [--folds 5] [--seed 0]

For each pavement family (flexible, rigid) of the LTPP extract in shared/data/ltpp_iri:

- the data: visits, pavement lives (a site and one construction number) and sites;
- the fit of IRI(t) = IRI_start·exp(m·t) with m = rate + freeze and precipitation terms
  on all lives, with standard errors clustered by site;
- the traffic term: a second fit on the lives with a truck count (AADTT), next to the
  climate-only fit on the same lives;
- the validation: sites split into --folds folds; each held-out life with more than --k
  visits is given its first k, and its later visits are predicted by the model and by the
  baselines on exactly the same points (RMSE and MAE in m/km, by horizon too, and the
  model's RMSE less the network baseline's with a 95 % interval resampling sites);
- the same with k = 2 and on the other file, to show what those choices change.

A report, not a timing bench: no TARGET line.  It takes a few seconds.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from sumo_mobility.maintenance import deterioration as det  # noqa: E402

DATA = REPO.parent / "shared" / "data" / "ltpp_iri"
LABELS = {"rate_per_yr": "rate m0 [1/yr]",
          "freeze_coef_per_yr_per_kCd": "freeze [1/yr per 1000 °C·d]",
          "precip_coef_per_yr_per_m": "precip [1/yr per 1000 mm]",
          "traffic_coef_per_yr_per_ktrucks_day": "traffic [1/yr per 1000 trucks/d]"}


def describe(family: str, visits) -> None:
    table = det.lives(visits)
    used = det.fit_lives(visits)
    n = table["n_visits"]
    a = visits.attrs
    print(f"\n{family}: {Path(a['source']).name}: {a['rows']} visits, {a['dropped_rows']} "
          f"dropped (a required value missing), {len(visits)} kept: {len(table)} lives of "
          f"{table['SITE'].nunique()} sites")
    print(f"  visits per life: 1: {int((n == 1).sum())}, 2: {int((n == 2).sum())}, 3: "
          f"{int((n == 3).sum())}, 4+: {int((n >= 4).sum())} (max {int(n.max())}); "
          f"fitted: {len(used)} lives with 2+ visits")
    span = used["span_yr"]
    print(f"  years covered by a fitted life: median {span.median():.1f}, 90th percentile "
          f"{span.quantile(0.9):.1f}, max {span.max():.1f}; IRI {visits['MEAN_IRI'].min():.2f}"
          f"..{visits['MEAN_IRI'].max():.2f} m/km (median {visits['MEAN_IRI'].median():.2f})")
    traffic = det.fit_lives(visits, traffic=True)
    print(f"  lives with a truck count (AADTT_LTPPLN): {int(table['aadtt'].notna().sum())}, of "
          f"them fitted: {len(traffic)}; visits with one: "
          f"{visits[det.TRAFFIC].notna().mean():.0%}")


def data_checks(path: Path, other: Path, visits) -> None:
    """What the fit relies on and what the doc says of the files, checked on them."""
    raw = pd.read_csv(path, low_memory=False, usecols=det.REQUIRED[:3] + ("VISIT_DATE",
                                                                          "AGE_YR", "MEAN_IRI"))
    key = list(det.REQUIRED[:3])
    date = pd.to_datetime(raw["VISIT_DATE"])
    g = raw.assign(DATE=date).groupby(key)
    gap = ((raw["AGE_YR"] - g["AGE_YR"].transform("min"))
           - (date - g["DATE"].transform("min")).dt.days / 365.25).abs().max()
    print(f"  age differences within a life = visit-date differences, to {gap:.1e} yr")
    alt = pd.read_csv(other, low_memory=False, usecols=key + ["VISIT_DATE", "MEAN_IRI"])
    small, big = (alt, raw) if len(alt) < len(raw) else (raw, alt)
    inside = len(small.merge(big[key + ["VISIT_DATE", "MEAN_IRI"]]))
    alt_v = det.load_ltpp(other)
    print(f"  {other.name}: {len(alt_v)} visits ({len(alt_v) / len(visits):.0%} of these), "
          f"lives with 4+ visits {int((det.lives(alt_v)['n_visits'] >= 4).sum())}; "
          f"{inside} of the smaller file's {len(small)} visits are in the larger, same IRI")
    used = visits[visits["LIFE"].isin(det.fit_lives(visits).index)]
    change = used.groupby("LIFE")["MEAN_IRI"].pct_change().dropna()
    print(f"  IRI falls more than 15 % from one visit to the next within a life at "
          f"{(change < -0.15).sum()} of {len(change)} steps ({(change < -0.15).mean():.1%})")


def in_use(result: det.FitResult, visits) -> None:
    """The fitted rate in words: over the LTPP conditions, and what it does to a road."""
    p = result.params
    table = det.fit_lives(visits)
    m = det.rate(p, freeze_index_Cd=table["freeze_Cd"], precip_mm=table["precip_mm"])
    q = lambda s: np.percentile(s, [5, 95])  # noqa: E731
    own = [np.polyfit(g["AGE_YR"], np.log(g["MEAN_IRI"]), 1)[0]
           for _, g in visits.groupby("LIFE")
           if len(g) >= 3 and g["AGE_YR"].max() - g["AGE_YR"].min() >= 3]
    fi, pr, mm, o10 = q(table["freeze_Cd"]), q(table["precip_mm"]), q(m), \
        np.percentile(own, [10, 90])
    after = det.predict(p, 1.0, [10.0, 20.0])
    print(f"  rate over the fitted lives' conditions (5th..95th percentile): {mm[0]:.4f}.."
          f"{mm[1]:.4f}/yr, at FI {fi[0]:.0f}..{fi[1]:.0f} °C·d and P {pr[0]:.0f}..{pr[1]:.0f} "
          f"mm; the lives' own log-IRI slopes (3+ visits over 3+ years, {len(own)} lives): "
          f"{o10[0]:+.4f}..{o10[1]:+.4f}/yr (10th..90th)")
    print(f"  from 1.0 m/km: {after[0]:.2f} after 10 years, {after[1]:.2f} after 20; doubling in "
          f"{math.log(2) / p.rate_per_yr:.1f} years; the network's mean change on all lives "
          f"{det.network_rate_m_per_km_yr(visits):.4f} m/km/yr")


def coefficients(label: str, result: det.FitResult) -> None:
    p = result.params.flat()
    print(f"  {label}: {result.n_visits} visits, {result.n_lives} lives, {result.n_sites} sites;"
          f" residual sd of log IRI {result.resid_sd_log:.3f}")
    for name, se in result.stderr.items():
        print(f"    {LABELS[name]:<34} {p[name]:+.4f} ± {se:.4f}  (t = {p[name] / se:+.1f})")
    refs = f"FI {p['freeze_ref_Cd']:.0f} °C·d, P {p['precip_ref_mm']:.0f} mm"
    if result.traffic:
        refs += f", AADTT {p['aadtt_ref_trucks_day']:.0f} trucks/d"
    print(f"    reference conditions (means over the fitted lives): {refs}")


def table(validation: det.Validation, label: str) -> None:
    pts = validation.points
    print(f"  {label}: {len(pts)} later visits of {validation.n_lives} held-out lives at "
          f"{validation.n_sites} sites; {pts['horizon_yr'].min():.2f}.."
          f"{pts['horizon_yr'].max():.1f} years ahead (median {pts['horizon_yr'].median():.1f})")
    print(f"    {'method':<16} {'RMSE':>6} {'MAE':>6}   RMSE − network_rate [95 % CI]")
    for name, s in validation.scores.items():
        extra = ""
        if name != "network_rate":
            d, lo, hi = det.paired_rmse_difference(pts, name, "network_rate")
            extra = f"   {d:+.3f} [{lo:+.3f}, {hi:+.3f}]"
        print(f"    {name:<16} {s.rmse_m_per_km:6.3f} {s.mae_m_per_km:6.3f}{extra}")


def horizons(validation: det.Validation) -> None:
    by = det.scores_by_horizon(validation.points)
    names = ["model", "model_from_last", "own_rate", "network_rate", "no_change"]
    print("    RMSE by horizon   " + " ".join(f"{n:>15}" for n in names) + "   points")
    for interval, row in by.iterrows():
        print(f"    {str(interval):<17} " + " ".join(f"{row[n]:15.3f}" for n in names)
              + f"   {int(row['n_points']):6d}")


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, default=DATA)
    ap.add_argument("--files", choices=("raw_merged", "clean"), default="raw_merged")
    ap.add_argument("--k", type=int, default=3)
    ap.add_argument("--folds", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    other = "clean" if args.files == "raw_merged" else "raw_merged"

    print("Form (HDM-4 environmental term, Paterson 1987): IRI(t) = IRI_start·exp(m·t),")
    print("  m = m0 + b_FI·(FI − FI_ref)/1000 + b_P·(P − P_ref)/1000 [+ b_T·(AADTT − ref)/1000]")
    print("  fitted on log IRI with an intercept per pavement life (within one construction")
    print("  number); FI, P, AADTT are each life's mean; ± is a standard error clustered by site")
    print("Methods:")
    for name, text in det.METHODS.items():
        print(f"  {name:<16} {text}")

    for family in det.FAMILIES:
        path = args.data / f"{family}_iri_{args.files}.csv"
        visits = det.load_ltpp(path)
        describe(family, visits)
        data_checks(path, args.data / f"{family}_iri_{other}.csv", visits)
        print(" coefficients:")
        everything = det.fit(visits)
        coefficients("climate, all fitted lives", everything)
        in_use(everything, visits)
        subset = det.with_traffic(visits)
        coefficients("traffic subset, climate only", det.fit(subset))
        coefficients("traffic subset, with traffic", det.fit(subset, traffic=True))
        alt = det.fit(det.load_ltpp(args.data / f"{family}_iri_{other}.csv"))
        print(f"  on {family}_iri_{other}.csv instead: rate m0 {alt.params.rate_per_yr:+.4f} ± "
              f"{alt.stderr['rate_per_yr']:.4f} ({alt.n_lives} lives)")

        print(f" validation ({args.folds} folds by site, seed {args.seed}, k = {args.k}):")
        main_val = det.validate(visits, args.k, args.folds, args.seed)
        rates = [f.params.rate_per_yr for f in main_val.fits]
        table(main_val, "all lives, climate model")
        print(f"    fold fits: rate m0 {min(rates):.4f}..{max(rates):.4f}")
        horizons(main_val)
        k2 = 2 if args.k != 2 else 3
        v2 = det.validate(visits, k2, args.folds, args.seed)
        print(f"  with k = {k2}: " + ", ".join(
            f"{n} {s.rmse_m_per_km:.3f}" for n, s in v2.scores.items()) + f" (RMSE, "
            f"{len(v2.points)} visits of {v2.n_lives} lives)")
        a = det.validate(subset, args.k, args.folds, args.seed)
        b = det.validate(subset, args.k, args.folds, args.seed, traffic=True)
        assert np.array_equal(a.points["MEAN_IRI"], b.points["MEAN_IRI"])
        print(f"  traffic subset, the same {len(a.points)} visits of {a.n_lives} lives: RMSE "
              f"model without traffic {a.scores['model'].rmse_m_per_km:.3f}, with traffic "
              f"{b.scores['model'].rmse_m_per_km:.3f}; network_rate "
              f"{b.scores['network_rate'].rmse_m_per_km:.3f}, own_rate "
              f"{b.scores['own_rate'].rmse_m_per_km:.3f}")
    print(f"\ndone in {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
