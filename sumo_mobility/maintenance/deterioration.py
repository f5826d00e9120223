"""Roughness (IRI) progression between treatments, fitted on LTPP visits.

A prioritisation study values a treatment by the IRI it leaves behind; without a
progression model that IRI would stay frozen for the treatment's whole life.  Here
roughness grows as in the environmental term of HDM-4's roughness model (Paterson 1987,
World Bank; Odoki and Kerali 2000, HDM-4 Vol. 4)::

    IRI(t) = IRI_start · exp(m · t)
    m = rate_per_yr + freeze_coef·(FI − FI_ref)/1000 + precip_coef·(P − P_ref)/1000
                    + traffic_coef·(AADTT − AADTT_ref)/1000,   m ≥ 0

with t in years since the start (or the last treatment), FI the freezing index
[°C·days], P the annual precipitation [mm] and AADTT the trucks a day in the lane.  A
treatment resets IRI to its "after" value and the road deteriorates from there.

The rate is fitted within pavement lives (a site and one LTPP construction number: a new
number is a treatment), each life with an intercept of its own, so only the change of
IRI along a life informs the rate, never the difference between sites; that also makes
the fit indifferent to where a life's age is counted from, which matters because for
about half of the LTPP lives the age is counted from the first visit, not construction.
Validation holds out whole sites (:func:`validate`), since visits of one site are not
independent of each other.

Nothing here prints or runs SUMO: ``bench/deterioration_fit.py`` is the report.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import SumoMobilityError


class DeteriorationError(SumoMobilityError, ValueError):
    """Bad parameters, treatments or input data; the message names the field and value."""


#: pavement families with a file each in the LTPP extract
FAMILIES = ("flexible", "rigid")
#: columns the fit cannot do without
REQUIRED = ("STATE_CODE", "SHRP_ID", "CONSTRUCTION_NO", "MEAN_IRI", "AGE_YR",
            "FREEZE_INDEX_YR", "TOTAL_ANN_PRECIP")
#: sparse in LTPP (about a fifth of the visits): used by the traffic fit only
TRAFFIC = "AADTT_LTPPLN"
#: the covariates' scale: a coefficient is the rate's change per 1000 of these
SCALE = 1000.0
#: at 0.5/yr IRI would double in 1.4 years; a larger rate is a percent typed as a fraction
MAX_RATE_PER_YR = 0.5


def _finite(obj, name: str, low: float | None = None, high: float | None = None) -> None:
    value = getattr(obj, name)
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) \
        and math.isfinite(value)
    if ok and low is not None:
        ok = value >= low
    if ok and high is not None:
        ok = value <= high
    if not ok:
        bounds = ""
        if low is not None:
            bounds = f" >= {low:g}" if high is None else f" within {low:g}..{high:g}"
        raise DeteriorationError(
            f"{type(obj).__name__}.{name} must be a finite number{bounds}, got {value!r}")


@dataclass(frozen=True)
class ProgressionParams:
    """The rate m of IRI(t) = IRI_start·exp(m·t) and how it depends on the site.

    rate_per_yr : m at the reference conditions [1/yr]
    freeze_coef_per_yr_per_kCd : change of m per 1000 °C·days of freezing index [1/yr]
    precip_coef_per_yr_per_m : change of m per 1000 mm (1 m) of annual precipitation [1/yr]
    traffic_coef_per_yr_per_ktrucks_day : change of m per 1000 trucks/day in the lane [1/yr]
    freeze_ref_Cd : reference freezing index [°C·days]
    precip_ref_mm : reference annual precipitation [mm]
    aadtt_ref_trucks_day : reference trucks a day in the lane [1/day]
    """

    rate_per_yr: float
    freeze_coef_per_yr_per_kCd: float = 0.0
    precip_coef_per_yr_per_m: float = 0.0
    traffic_coef_per_yr_per_ktrucks_day: float = 0.0
    freeze_ref_Cd: float = 0.0
    precip_ref_mm: float = 0.0
    aadtt_ref_trucks_day: float = 0.0

    def __post_init__(self):
        _finite(self, "rate_per_yr", 0.0, MAX_RATE_PER_YR)
        for name in ("freeze_coef_per_yr_per_kCd", "precip_coef_per_yr_per_m",
                     "traffic_coef_per_yr_per_ktrucks_day"):
            _finite(self, name)
        for name in ("freeze_ref_Cd", "precip_ref_mm", "aadtt_ref_trucks_day"):
            _finite(self, name, 0.0)

    def flat(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


def _array(name: str, value, low: float | None = None, strict: bool = False) -> np.ndarray:
    try:
        a = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise DeteriorationError(f"{name} must be numbers, got {value!r}") from None
    bad = ~np.isfinite(a)
    if low is not None:
        bad |= (a <= low) if strict else (a < low)
    if np.any(bad):
        rel = ">" if strict else ">="
        what = "" if low is None else f" {rel} {low:g}"
        raise DeteriorationError(
            f"{name} must be finite{what}, got {np.atleast_1d(a[bad])[:5].tolist()}")
    return a


def rate(params: ProgressionParams, freeze_index_Cd=None, precip_mm=None,
         aadtt_trucks_day=None) -> np.ndarray:
    """The rate m [1/yr] at the given conditions (None: the reference), vectorised.

    Clipped at 0: without a treatment roughness does not fall, whatever a linear
    covariate term says far outside the fitted range.
    """
    m = np.asarray(params.rate_per_yr, float)
    for value, name, coef, ref in (
            (freeze_index_Cd, "freeze_index_Cd", params.freeze_coef_per_yr_per_kCd,
             params.freeze_ref_Cd),
            (precip_mm, "precip_mm", params.precip_coef_per_yr_per_m, params.precip_ref_mm),
            (aadtt_trucks_day, "aadtt_trucks_day", params.traffic_coef_per_yr_per_ktrucks_day,
             params.aadtt_ref_trucks_day)):
        if value is not None:
            m = m + coef * (_array(name, value, 0.0) - ref) / SCALE
    return np.maximum(m, 0.0)


def predict(params: ProgressionParams, iri_start_m_per_km, years, **conditions) -> np.ndarray:
    """IRI [m/km] ``years`` after a start at ``iri_start_m_per_km``, without treatment.

    Arguments broadcast against each other (e.g. a column of sections against a row of
    years); ``conditions`` are those of :func:`rate`.
    """
    start = _array("iri_start_m_per_km", iri_start_m_per_km, 0.0, strict=True)
    t = _array("years", years, 0.0)
    return start * np.exp(rate(params, **conditions) * t)


def trajectory(params: ProgressionParams, iri_start_m_per_km, years, treatments=None,
               **conditions) -> np.ndarray:
    """IRI [m/km] of sections at the analysis ``years``, with treatments reset to their IRI.

    iri_start_m_per_km : IRI at year 0, a number or one per section (shape S)
    years : the years [yr since the start] at which IRI is wanted, 1-D (length T)
    treatments : ``{year: iri_after}``; at that year IRI becomes ``iri_after`` (a number
        or one per section) and grows again from there
    conditions : those of :func:`rate`, a number or one per section

    Returns an array of shape S + (T,); a treatment year is in effect at that year.
    """
    t = _array("years", years, 0.0)
    if t.ndim != 1:
        raise DeteriorationError(f"years must be 1-D, got shape {t.shape}")
    start = _array("iri_start_m_per_km", iri_start_m_per_km, 0.0, strict=True)
    if treatments is not None and not isinstance(treatments, dict):
        raise DeteriorationError(f"treatments must be a dict {{year: iri_after}}, got "
                                 f"{treatments!r}")
    resets = []
    for year, after in (treatments or {}).items():
        if np.ndim(year) != 0:
            raise DeteriorationError(f"a treatment year must be one number, got {year!r}")
        resets.append((float(_array(f"treatment year {year!r}", year, 0.0)),
                       _array(f"iri_after of the treatment in year {year!r}", after, 0.0,
                              strict=True)))
    resets.sort(key=lambda r: r[0])
    m = rate(params, **conditions)
    shapes = [start.shape, m.shape] + [np.shape(after) for _, after in resets]
    try:
        shape = np.broadcast_shapes(*shapes)
    except ValueError:
        raise DeteriorationError(f"the start IRI, the conditions and the treatments' IRI "
                                 f"must have one value per section, got shapes {shapes}") from None
    reset_year = np.array([0.0] + [y for y, _ in resets])
    reset_iri = np.stack([np.broadcast_to(start, shape)]
                         + [np.broadcast_to(a, shape) for _, a in resets], axis=-1)
    # side="right": in a treatment's own year the road already has its new surface
    last = np.searchsorted(reset_year, t, side="right") - 1
    since = t - reset_year[last]
    return reset_iri[..., last] * np.exp(np.broadcast_to(m, shape)[..., None] * since)


# ---------------------------------------------------------------------------- data


def load_ltpp(path) -> pd.DataFrame:
    """One LTPP IRI extract (one row per visit) checked and tidied for the fit.

    Adds SITE ("state-SHRP") and LIFE ("state-SHRP-construction number").  Rows
    missing a required value are dropped and counted in ``attrs["dropped_rows"]``; a
    value that is not a number, an IRI <= 0 or a negative age is an error naming the
    file, the column and the line.
    """
    path = Path(path)
    try:
        raw = pd.read_csv(path, low_memory=False)
    except FileNotFoundError:
        raise DeteriorationError(f"{path}: no such file") from None
    except pd.errors.EmptyDataError:
        raise DeteriorationError(f"{path}: the file is empty; expected an LTPP IRI "
                                 f"extract with columns {', '.join(REQUIRED)}") from None
    except (pd.errors.ParserError, UnicodeDecodeError, OSError) as e:
        raise DeteriorationError(f"{path}: not readable as CSV ({e})") from None
    missing = [c for c in REQUIRED if c not in raw.columns]
    if missing:
        raise DeteriorationError(
            f"{path}: missing column(s) {', '.join(missing)}; the roughness fit needs "
            f"{', '.join(REQUIRED)} (and {TRAFFIC} for the traffic term): use an LTPP "
            f"extract such as shared/data/ltpp_iri/flexible_iri_raw_merged.csv")
    if raw.empty:
        raise DeteriorationError(f"{path}: has a header but no visits")
    cols = list(REQUIRED) + ([TRAFFIC] if TRAFFIC in raw.columns else [])
    out = pd.DataFrame(index=raw.index)
    for c in cols:
        out[c] = _numeric_column(path, raw[c], c)
    keep = out[list(REQUIRED)].notna().all(axis=1)
    out = out[keep].copy()
    _check_range(path, out, "MEAN_IRI", out["MEAN_IRI"] <= 0, "> 0 (its logarithm is fitted)")
    for name in ("AGE_YR", "FREEZE_INDEX_YR", "TOTAL_ANN_PRECIP", TRAFFIC):
        if name in out.columns:
            _check_range(path, out, name, out[name] < 0, ">= 0")
    if out.empty:
        raise DeteriorationError(f"{path}: no visit has all of {', '.join(REQUIRED)}")
    if TRAFFIC not in out.columns:
        out[TRAFFIC] = np.nan
    site = out["STATE_CODE"].astype(np.int64).astype(str) + "-" \
        + out["SHRP_ID"].astype(np.int64).astype(str)
    out["SITE"] = site
    out["LIFE"] = site + "-" + out["CONSTRUCTION_NO"].astype(np.int64).astype(str)
    out = out.sort_values(["LIFE", "AGE_YR"], kind="stable").reset_index(drop=True)
    out.attrs.update(source=str(path), dropped_rows=int((~keep).sum()), rows=len(raw))
    return out


def _numeric_column(path: Path, column: pd.Series, name: str) -> pd.Series:
    values = pd.to_numeric(column, errors="coerce")
    bad = values.isna() & column.notna() & (column.astype(str).str.strip() != "")
    if bad.any():
        i = bad.idxmax()  # the frame's index is the data row: +2 for the header and 1-based
        raise DeteriorationError(
            f"{path}: column {name} must hold numbers; line {i + 2} has {column[i]!r} "
            f"({int(bad.sum())} such line(s))")
    return values.astype(float)


def _check_range(path: Path, frame: pd.DataFrame, name: str, bad: pd.Series, want: str):
    if bad.any():
        i = bad.idxmax()
        raise DeteriorationError(f"{path}: {name} must be {want}; line {i + 2} has "
                                 f"{frame.at[i, name]!r} ({int(bad.sum())} such line(s))")


def lives(visits: pd.DataFrame) -> pd.DataFrame:
    """One row per pavement life: its site, visits, age span and mean conditions."""
    g = visits.groupby("LIFE", sort=True)
    return pd.DataFrame({
        "SITE": g["SITE"].first(), "n_visits": g.size(),
        "span_yr": g["AGE_YR"].max() - g["AGE_YR"].min(),
        "freeze_Cd": g["FREEZE_INDEX_YR"].mean(), "precip_mm": g["TOTAL_ANN_PRECIP"].mean(),
        # a life's traffic is the mean of the years counted; NaN if none was
        "aadtt": g[TRAFFIC].mean()})


# ---------------------------------------------------------------------------- fit


#: the fitted terms in the order of the design matrix, and the parameter each gives
TERMS = (("rate", "rate_per_yr"), ("freeze", "freeze_coef_per_yr_per_kCd"),
         ("precip", "precip_coef_per_yr_per_m"),
         ("traffic", "traffic_coef_per_yr_per_ktrucks_day"))


@dataclass(frozen=True)
class FitResult:
    """A fitted :class:`ProgressionParams` and what it was fitted on.

    stderr : standard error of each fitted parameter, clustered by site [1/yr]
    fitted : the parameters fitted; a condition the same on every life is not (its
        coefficient stays 0)
    resid_sd_log : residual standard deviation of log IRI within lives [-]
    """

    params: ProgressionParams
    stderr: dict
    traffic: bool
    fitted: tuple
    n_visits: int
    n_lives: int
    n_sites: int
    resid_sd_log: float


def fit_lives(visits: pd.DataFrame, traffic: bool = False) -> pd.DataFrame:
    """The lives a fit uses: two visits or more at different ages (and traffic if asked)."""
    table = lives(visits)
    use = (table["n_visits"] >= 2) & (table["span_yr"] > 0)
    if traffic:
        use &= table["aadtt"].notna()
    return table[use]


def fit(visits: pd.DataFrame, traffic: bool = False) -> FitResult:
    """Least squares of log IRI on age with an intercept per life (the within estimator).

    log IRI_ij = a_i + m_i·t_ij + e_ij with m_i = rate + Σ coef·(x_i − ref)/1000, x_i the
    life's mean conditions and ref their mean over the fitted lives; without ``traffic``
    the traffic term is left out (0), with it only lives with a traffic count are fitted.
    """
    table = fit_lives(visits, traffic)
    if table["SITE"].nunique() < 2:
        raise DeteriorationError(
            f"the fit needs lives of at least 2 sites with 2 visits or more"
            f"{' and a traffic count' if traffic else ''}; got {len(table)} life(s) of "
            f"{table['SITE'].nunique()} site(s)")
    v = visits[visits["LIFE"].isin(table.index)]
    life = pd.Categorical(v["LIFE"], categories=table.index).codes
    site = pd.factorize(v["SITE"])[0]
    t = v["AGE_YR"].to_numpy(float)
    y = np.log(v["MEAN_IRI"].to_numpy(float))
    x = {"freeze": table["freeze_Cd"], "precip": table["precip_mm"], "traffic": table["aadtt"]}
    refs = {k: float(s.mean()) for k, s in x.items() if k != "traffic" or traffic}
    # a condition the same on every life (one agency's one climate) cannot be fitted
    terms = ["rate"] + [name for name, _ in TERMS[1:]
                        if name in refs and float(x[name].std(ddof=0)) > 1e-9 * SCALE]
    per_life = np.column_stack([np.ones(len(table))] + [
        (x[name].to_numpy(float) - refs[name]) / SCALE for name in terms[1:]])
    # the life intercepts are removed by centring y and t on each life's means
    tc = t - _group_mean(t, life)
    design = tc[:, None] * per_life[life]
    coef, *_ = np.linalg.lstsq(design, y - _group_mean(y, life), rcond=None)
    resid = y - _group_mean(y, life) - design @ coef
    if np.linalg.matrix_rank(design) < design.shape[1]:
        raise DeteriorationError(f"the terms {terms} cannot be told apart on these lives "
                                 f"(their conditions vary together); fit fewer")
    se = _cluster_se(design, resid, site)
    names = dict(TERMS)
    values = {names[n]: float(c) for n, c in zip(terms, coef)}
    if values["rate_per_yr"] < 0:
        raise DeteriorationError(f"the fitted rate_per_yr is {values['rate_per_yr']:.4g}: "
                                 f"IRI falls along these lives, no deterioration to fit")
    params = ProgressionParams(
        **values, freeze_ref_Cd=refs["freeze"], precip_ref_mm=refs["precip"],
        aadtt_ref_trucks_day=refs.get("traffic", 0.0))
    dof = len(y) - len(table) - len(terms)
    return FitResult(params, {names[n]: float(s) for n, s in zip(terms, se)}, traffic,
                     tuple(names[n] for n in terms),
                     len(y), len(table), int(site.max()) + 1,
                     float(np.sqrt(resid @ resid / max(dof, 1))))


def _group_mean(values: np.ndarray, group: np.ndarray) -> np.ndarray:
    return (np.bincount(group, values) / np.bincount(group))[group]


def _cluster_se(design: np.ndarray, resid: np.ndarray, cluster: np.ndarray) -> np.ndarray:
    """Standard errors robust to any correlation within a cluster (a site's visits).

    The sandwich (X'X)⁻¹·(Σ_g s_g s_g')·(X'X)⁻¹ with s_g a site's summed scores and the
    small-sample factor G/(G−1).
    """
    n_clusters = int(cluster.max()) + 1
    scores = np.column_stack([np.bincount(cluster, design[:, j] * resid, n_clusters)
                              for j in range(design.shape[1])])
    bread = np.linalg.inv(design.T @ design)
    cov = bread @ (scores.T @ scores) @ bread * n_clusters / max(n_clusters - 1, 1)
    return np.sqrt(np.diag(cov))


def network_rate_m_per_km_yr(visits: pd.DataFrame, traffic: bool = False) -> float:
    """The network's mean annual IRI change [m/km/yr]: the within-life slope of IRI on age.

    The linear counterpart of :func:`fit` without covariates, pooled over the same
    lives, so long lives weigh as much as their visits say and a pair of visits days
    apart cannot dominate as it would in a mean of per-life slopes.
    """
    table = fit_lives(visits, traffic)
    v = visits[visits["LIFE"].isin(table.index)]
    life = pd.Categorical(v["LIFE"], categories=table.index).codes
    t = v["AGE_YR"].to_numpy(float)
    iri = v["MEAN_IRI"].to_numpy(float)
    tc = t - _group_mean(t, life)
    return float(tc @ (iri - _group_mean(iri, life)) / (tc @ tc))


# ---------------------------------------------------------------------------- validation


#: the methods :func:`validate` scores, on the same held-out visits
METHODS = {
    "model": "this model: the population rate, the life's own level from its first k visits",
    "model_from_last": "this model from the last early visit (as predict() is used: from "
                       "today's IRI)",
    "own_rate": "baseline (a): a line through the life's first k visits, carried forward",
    "network_rate": "baseline (b): the training lives' mean IRI change per year, from the "
                    "last early visit",
    "no_change": "for reference: IRI stays at the last early visit",
    "linear_model": "for reference: the model with a linear form (the network's rate, the "
                    "life's level from its first k visits)",
}


@dataclass(frozen=True)
class Score:
    rmse_m_per_km: float
    mae_m_per_km: float


@dataclass(frozen=True)
class Validation:
    """Site-held-out errors on the later visits of held-out lives.

    points : one row per predicted visit: LIFE, SITE, fold, horizon_yr (since the last
        early visit), MEAN_IRI and one column of predictions per method
    folds : the held-out sites of each fold
    train_sites : the sites each fold was fitted on
    """

    k: int
    traffic: bool
    scores: dict
    points: pd.DataFrame
    folds: tuple
    train_sites: tuple
    fits: tuple

    @property
    def n_lives(self) -> int:
        return int(self.points["LIFE"].nunique())

    @property
    def n_sites(self) -> int:
        return int(self.points["SITE"].nunique())


def site_folds(sites, n_folds: int = 5, seed: int = 0) -> tuple:
    """The sites split into ``n_folds`` disjoint groups, shuffled by ``seed``: reproducible."""
    unique = np.array(sorted(set(sites)))
    if not 2 <= n_folds <= unique.size:
        raise DeteriorationError(f"n_folds must be within 2..{unique.size} (the number of "
                                 f"sites), got {n_folds!r}")
    order = np.random.default_rng(seed).permutation(unique.size)
    return tuple(frozenset(unique[part].tolist())
                 for part in np.array_split(order, n_folds))


def validate(visits: pd.DataFrame, k: int = 3, n_folds: int = 5, seed: int = 0,
             traffic: bool = False) -> Validation:
    """Fit on the other folds' sites, predict each held-out life's visits after its first k.

    A held-out life needs more than k visits (and a traffic count when ``traffic``); its
    conditions (climate, traffic) are taken as known, as an agency knows its roads'.
    """
    if not isinstance(k, int) or k < 2:
        raise DeteriorationError(f"k must be an integer >= 2 (a rate needs two visits), "
                                 f"got {k!r}")
    folds = site_folds(visits["SITE"], n_folds, seed)
    table = lives(visits)
    rows, fits, trains = [], [], []
    for i, test in enumerate(folds):
        train = visits[~visits["SITE"].isin(test)]
        result = fit(train, traffic)
        slope = network_rate_m_per_km_yr(train, traffic)
        fits.append(result)
        trains.append(frozenset(train["SITE"]))
        held = table[table["SITE"].isin(test) & (table["n_visits"] > k)]
        if traffic:
            held = held[held["aadtt"].notna()]
        for life, group in visits[visits["LIFE"].isin(held.index)].groupby("LIFE"):
            cond = held.loc[life]
            m = float(rate(result.params, freeze_index_Cd=cond["freeze_Cd"],
                           precip_mm=cond["precip_mm"],
                           aadtt_trucks_day=cond["aadtt"] if traffic else None))
            rows.append(_predict_life(group, k, m, slope).assign(fold=i))
    if not rows:
        raise DeteriorationError(f"no held-out life has more than k={k} visits")
    points = pd.concat(rows, ignore_index=True)
    scores = {name: _score(points[name] - points["MEAN_IRI"]) for name in METHODS}
    return Validation(k, traffic, scores, points, folds, tuple(trains), tuple(fits))


def _predict_life(group: pd.DataFrame, k: int, m: float, slope: float) -> pd.DataFrame:
    t = group["AGE_YR"].to_numpy(float)
    iri = group["MEAN_IRI"].to_numpy(float)
    te, ie, tl = t[:k], iri[:k], t[k:]
    level = np.mean(np.log(ie) - m * te)  # the life's log IRI at t = 0, by least squares
    line = np.polyfit(te, ie, 1)
    return pd.DataFrame({
        "LIFE": group["LIFE"].iloc[0], "SITE": group["SITE"].iloc[0],
        "horizon_yr": tl - te[-1], "MEAN_IRI": iri[k:],
        "model": np.exp(level + m * tl),
        "model_from_last": ie[-1] * np.exp(m * (tl - te[-1])),
        "own_rate": np.polyval(line, tl),
        "network_rate": ie[-1] + slope * (tl - te[-1]),
        "no_change": np.full(tl.size, ie[-1]),
        "linear_model": np.mean(ie - slope * te) + slope * tl,
    })


def _score(err: pd.Series) -> Score:
    e = err.to_numpy(float)
    return Score(float(np.sqrt(np.mean(e * e))), float(np.mean(np.abs(e))))


def paired_rmse_difference(points: pd.DataFrame, a: str, b: str, n_boot: int = 2000,
                           seed: int = 0) -> tuple[float, float, float]:
    """RMSE(a) − RMSE(b) [m/km] on the same points and its 95 % interval.

    The interval resamples whole sites (a site's visits share its errors), so it says
    whether a difference between two methods is more than which sites were held out.
    """
    site = pd.factorize(points["SITE"])[0]
    sq = {n: np.bincount(site, (points[n] - points["MEAN_IRI"]).to_numpy(float) ** 2)
          for n in (a, b)}
    count = np.bincount(site).astype(float)
    draws = np.random.default_rng(seed).multinomial(
        count.size, np.full(count.size, 1.0 / count.size), size=n_boot)
    n = draws @ count
    diff = np.sqrt(draws @ sq[a] / n) - np.sqrt(draws @ sq[b] / n)
    point = math.sqrt(sq[a].sum() / count.sum()) - math.sqrt(sq[b].sum() / count.sum())
    lo, hi = np.percentile(diff, [2.5, 97.5])
    return float(point), float(lo), float(hi)


def with_traffic(visits: pd.DataFrame) -> pd.DataFrame:
    """The visits of the lives with a traffic count in at least one year."""
    counted = visits.groupby("LIFE")[TRAFFIC].transform(lambda s: s.notna().any())
    return visits[counted.astype(bool)]


def scores_by_horizon(points: pd.DataFrame, edges_yr=(0.0, 2.0, 5.0, np.inf)) -> pd.DataFrame:
    """RMSE [m/km] of each method by how far ahead the visit is, with the points counted."""
    bins = pd.cut(points["horizon_yr"], list(edges_yr), right=False)
    out = {name: points.groupby(bins, observed=False)
           .apply(lambda g, n=name: float(np.sqrt(np.mean((g[n] - g["MEAN_IRI"]) ** 2)))
                  if len(g) else np.nan) for name in METHODS}
    out["n_points"] = points.groupby(bins, observed=False).size()
    return pd.DataFrame(out)


__all__ = ["DeteriorationError", "FAMILIES", "REQUIRED", "TRAFFIC", "ProgressionParams",
           "rate", "predict", "trajectory", "load_ltpp", "lives", "fit", "fit_lives",
           "FitResult", "network_rate_m_per_km_yr", "METHODS", "Score", "Validation",
           "site_folds", "validate", "scores_by_horizon", "paired_rmse_difference",
           "with_traffic"]
