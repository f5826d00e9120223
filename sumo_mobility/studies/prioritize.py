"""Road-maintenance prioritisation: which treatments to fund within a budget.

A study file (TOML) names a base scenario, the seeds, the analysis period and how it scales
to a year, the money values, a budget and candidate treatments (edges → IRI after, cost).
The base case, each treatment alone, and then the chosen package run through the batch
runner (so a study resumes and survives failed runs like any batch).  Benefits are paired
by seed (the same seed in the base case and the treated case, so SUMO's randomness cancels
as far as it can) and summarised across seeds with a 95 % confidence interval.

Money per analysis period, per seed s::

    time benefit  = sum over vehicle types k of (VH_base,k - VH_treated,k) * VOT_k
    fuel benefit  = (F_base - F_treated) * fuel price          (if a fuel price is given)
    annual        = per period * periods per year
    present value = annual * (1 - (1 + r)^-n) / r              (r = discount rate, n = life)
    BCR           = present value / cost

VH is vehicle-hours from SUMO's tripinfo (trip time plus the wait to depart, unfinished
trips up to the end).  F is SUMO's own fuel (its emission model, from each vehicle's speed
and acceleration), optionally with the roughness adjustment of NCHRP Report 720 applied
edge by edge: ``F_e * (1 + p_k / 100 * max(IRI_e - IRI_ref, 0))``, see :func:`adjusted_fuel`.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .. import network
from ..maintenance import programme as pg
from ..scenario import scenario_file as scn
from ..scenario import schema
from ..scenario import sweep as swp
from ..scenario.scenario_file import ScenarioError
from ..simulation import net_arrays, trips

BASE = "base"
PACKAGE = "package"
#: the keys of a study file and of its tables (:data:`schema.PRIORITIZE` declares them all,
#: with their types, units, defaults and meanings, and checks them)
KEYS = {f.name for f in schema.PRIORITIZE.root.fields}
PERIOD_KEYS = {f.name for f in schema.PRIORITIZE.field("period").fields}
MONEY_KEYS = {f.name for f in schema.PRIORITIZE.field("money").fields}
FUEL_KEYS = {f.name for f in schema.PRIORITIZE.field("fuel").fields}
TREATMENT_KEYS = {f.name for f in schema.PRIORITIZE.field("treatments").fields}


@dataclass(frozen=True)
class Treatment:
    """One candidate: its edges get ``iri_after_m_per_km`` at ``cost``."""

    name: str
    edges: tuple
    iri_after_m_per_km: float
    cost: float
    service_life_years: float
    iri_before: tuple  # the base case's IRI on each edge [m/km]


@dataclass(frozen=True)
class Money:
    currency: str = "EUR"
    value_of_time_per_vehicle_h: float = 15.0
    by_type: tuple = ()  # (vehicle type, value of an hour [currency/h])
    fuel_price_per_l: float | None = None
    discount_rate: float = 0.04
    service_life_years: float = 10.0

    def vot(self, vtype: str) -> float:
        return dict(self.by_type).get(vtype, self.value_of_time_per_vehicle_h)

    def annuity(self, years: float) -> float:
        r = self.discount_rate
        return years if r == 0 else (1.0 - (1.0 + r) ** -years) / r


@dataclass(frozen=True)
class FuelAdjustment:
    """NCHRP Report 720: 2-3 % more fuel for cars per 1 m/km of IRI (2.5 %, the value the
    physical mode's rolling resistance is calibrated to).  Used for runs of the paper's
    readings; runs of the physical mode take the share from their own energy
    (:func:`physical_fuel`)."""

    enabled: bool = True
    percent_per_m_per_km: float = 2.5
    by_type: tuple = ()
    reference_iri_m_per_km: float = 1.0

    def percent(self, vtype: str) -> float:
        return dict(self.by_type).get(vtype, self.percent_per_m_per_km)


@dataclass(frozen=True, kw_only=True)
class Study:
    """A prioritisation study file, as read (``docs/scenario-reference.md`` has its keys)."""

    name: str  #: the study's name (its output folder's, by default)
    source: Path  #: the study file
    base: Path  #: the base scenario file every run starts from
    base_set: tuple  #: ``key=value`` changes applied to the base, as (key, value) pairs
    seeds: tuple  #: the seeds each variant runs with
    period_h: float  #: hours of demand the base scenario simulates [h]
    periods_per_year: float  #: such periods in a year [1/year]
    money: Money  #: values of time and fuel, discount rate, life
    fuel: FuelAdjustment  #: the fuel rise with roughness SUMO's model lacks
    budget: float  #: the money to spend, in the study's currency
    treatments: tuple  #: the candidate treatments (``Treatment``)
    timeout_s: float | None = None  #: a run's time limit [s] (None: none)
    min_bcr: float = 1.0  #: a treatment below this benefit-cost ratio is never funded [-]
    #: fund only treatments whose benefit's 95 % interval across seeds lies above zero
    only_significant: bool = True


# -- reading a study file -------------------------------------------------------------------

def scenario_iri(s: scn.Scenario) -> tuple[pd.DataFrame, pd.Series]:
    """The network's edge table and the IRI a run of ``s`` drives on, by edge id."""
    edges = network.edge_table(s.net)
    return edges, net_arrays.scenario_iri(s, edges, s.net)


def _err(src, where, msg) -> ScenarioError:
    return ScenarioError(f"{src}: {where}: {msg}")


def _number(v, src, where, *, low=None, strict=False, high=None, why=None) -> float:
    """``v`` as a float: a finite number >= ``low`` (> with ``strict``) and <= ``high``;
    else an error naming the file, the key and the value, then ``why`` (reason and fix)."""
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise _err(src, where, f"must be a number, got {v!r}")
    bad = None
    if low is not None and (v <= low if strict else v < low):
        bad = f"must be {'>' if strict else '>='} {low:g}, got {v!r}"
    elif high is not None and v > high:
        bad = f"must be <= {high:g}, got {v!r}"
    if bad:
        raise _err(src, where, bad + (f": {why}" if why else ""))
    return float(v)


#: bounds of money.discount_rate (a yearly rate, 0.04 for 4 %): -0.5 < r <= 0.5.  Outside
#: them the annuity (1 - (1 + r)^-n) / r is meaningless: at r = 1e6 every year after the
#: first is worth nothing and a treatment's life doesn't matter; towards r = -1 the far
#: future outweighs everything.  Real discount rates are a few per cent.
DISCOUNT_RATE_LOW, DISCOUNT_RATE_HIGH = -0.5, 0.5


def _flag(v, src, where) -> bool:
    if not isinstance(v, bool):
        raise _err(src, where, f"must be true or false, got {v!r}")
    return v


def _table(raw, key, src) -> dict:
    """A table of the study file (its keys and types checked by the schema), or {}."""
    return raw.get(key) or {}


def _types_map(t, key, src, types, low) -> tuple:
    m = t.get(key) or {}
    unknown = sorted(set(m) - set(types))
    if unknown:
        raise _err(src, key, f"vehicle type(s) {unknown} not in the demand; it has {types}")
    return tuple(sorted((k, _number(v, src, f"{key}.{k}", low=low)) for k, v in m.items()))


def _edges_of(t: dict, i: int, src, base: scn.Scenario, edges: pd.DataFrame) -> tuple:
    where = f"treatments[{i}] {t.get('name', '')!r}"
    picked = []
    if "edges" in t:
        ids = [str(e) for e in t["edges"]]
        unknown = [e for e in ids if e not in set(edges["edge_id"])]
        if unknown:
            raise _err(src, where, f"edge id(s) not in the network {base.net.name}: {unknown}")
        picked += ids
    if "corridor" in t:
        c = {c.name: c for c in base.corridors}.get(t["corridor"])
        if c is None:
            raise _err(src, where, f"corridor {t['corridor']!r} is not in the base scenario; "
                                   f"it has {[c.name for c in base.corridors]}")
        if not c.edges:
            raise _err(src, where, f"corridor {c.name!r} is given by from/to; list its edges")
        picked += list(c.edges)
    if "street" in t:
        ids = edges.loc[edges["name"] == t["street"], "edge_id"].tolist()
        if not ids:
            raise _err(src, where, f"no edge of the network is named {t['street']!r}")
        picked += ids
    if not picked:
        raise _err(src, where, "needs 'edges', 'corridor' or 'street'")
    return tuple(dict.fromkeys(picked))


def _treatment(t, i, src, base, edges, iri, scale, life) -> Treatment:
    where = f"treatments[{i}] {t.get('name', '')!r}"  # a table of known keys (the schema)
    for k in ("name", "iri_after_m_per_km", "cost"):
        if k not in t:
            raise _err(src, where, f"needs {k!r}")
    ids = _edges_of(t, i, src, base, edges)
    after = _number(t["iri_after_m_per_km"], src, f"{where}.iri_after_m_per_km", low=0)
    cost = _number(t["cost"], src, f"{where}.cost", low=0, strict=True)
    before = tuple(float(iri.loc[e]) for e in ids)
    worse = [(e, b) for e, b in zip(ids, before) if after > b + 1e-9]
    if worse:
        e, b = worse[0]
        raise _err(src, where, f"iri_after_m_per_km = {after:g} is above the IRI before "
                               f"treatment on edge {e!r} ({b:g} m/km)"
                               + (f" and {len(worse) - 1} more" if len(worse) > 1 else ""))
    if scale == 0 and after > 0:
        raise _err(src, where, "the base scenario has iri.scale = 0")
    years = _number(t.get("service_life_years", life), src, f"{where}.service_life_years",
                    low=0, strict=True)
    return Treatment(str(t["name"]), ids, after, cost, years, before)


def load(path, set_values=(), seeds=None) -> Study:
    """Read and check a study file against its base scenario's network and demand;
    ``set_values`` change the base scenario, ``seeds`` replace the file's seeds."""
    src = Path(path)
    raw = scn.read_toml(src, "study")
    schema.PRIORITIZE.validate(raw, src)  # every key and type; the values are checked below
    if "base" not in raw:
        raise ScenarioError(f"{src}: needs 'base', the scenario of today's network")
    base_path = (src.parent / raw["base"]).resolve()
    base_set = tuple(swp._flatten(raw.get("set") or {})) + tuple(set_values)
    base = scn.load(base_path, base_set)
    seeds = list(seeds) if seeds is not None else raw.get("seeds", [base.seed])
    if not (isinstance(seeds, list) and seeds and all(isinstance(x, int) for x in seeds)
            and len(set(seeds)) == len(seeds)):
        raise _err(src, "seeds", f"must be a list of distinct integers, got {seeds!r}")
    period = _table(raw, "period", src)
    money_t = _table(raw, "money", src)
    fuel_t = _table(raw, "fuel", src)
    types = trips.vtype_ids([*base.routes, *base.additional])
    money = Money(
        currency=str(money_t.get("currency", "EUR")),
        value_of_time_per_vehicle_h=_number(money_t.get("value_of_time_per_vehicle_h", 15.0),
                                            src, "money.value_of_time_per_vehicle_h", low=0),
        by_type=_types_map(money_t, "value_of_time_per_vehicle_h_by_type", src, types, 0),
        fuel_price_per_l=None if "fuel_price_per_l" not in money_t else _number(
            money_t["fuel_price_per_l"], src, "money.fuel_price_per_l", low=0),
        discount_rate=_number(
            money_t.get("discount_rate", 0.04), src, "money.discount_rate",
            low=DISCOUNT_RATE_LOW, strict=True, high=DISCOUNT_RATE_HIGH,
            why=f"a yearly rate as a fraction (0.04 for 4 %); outside {DISCOUNT_RATE_LOW:g} < r "
                f"<= {DISCOUNT_RATE_HIGH:g} the present value means nothing"),
        service_life_years=_number(money_t.get("service_life_years", 10.0), src,
                                   "money.service_life_years", low=0, strict=True))
    fuel = FuelAdjustment(
        enabled=bool(fuel_t.get("nchrp720_adjustment", True)),
        percent_per_m_per_km=_number(
            fuel_t.get("percent_per_m_per_km", FuelAdjustment.percent_per_m_per_km), src,
            "fuel.percent_per_m_per_km", low=0),
        by_type=_types_map(fuel_t, "percent_per_m_per_km_by_type", src, types, 0),
        reference_iri_m_per_km=_number(fuel_t.get("reference_iri_m_per_km", 1.0), src,
                                       "fuel.reference_iri_m_per_km", low=0))
    if "budget" not in raw:
        raise ScenarioError(f"{src}: needs 'budget'")
    budget = _number(raw["budget"], src, "budget", low=0, strict=True,
                     why=f"budget {raw['budget']!r} runs every simulation and funds nothing; "
                         f"give a budget > 0, the money there is to spend "
                         f"[{money.currency}]")
    edges, iri = scenario_iri(base)
    items = raw.get("treatments") or []
    if not isinstance(items, list) or not items:
        raise ScenarioError(f"{src}: needs [[treatments]]")
    ts = [_treatment(t, i, src, base, edges, iri, base.iri_scale, money.service_life_years)
          for i, t in enumerate(items)]
    names = [t.name for t in ts]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup or BASE in names or PACKAGE in names:
        raise ScenarioError(f"{src}: treatment names must be distinct and not "
                            f"{BASE!r}/{PACKAGE!r}: {dup or [BASE, PACKAGE]}")
    batch = raw.get("batch") or {}
    return Study(
        name=str(raw.get("name", src.stem)), source=src, base=base_path, base_set=base_set,
        seeds=tuple(seeds),
        period_h=_number(period.get("hours", 1.0), src, "period.hours", low=0, strict=True,
                         why="the hours of demand the base scenario simulates (1.0 for a "
                             "peak hour)"),
        periods_per_year=_number(
            period.get("per_year", 1.0), src, "period.per_year", low=0, strict=True,
            why="how many such periods a year has (500 for 2 peak hours on 250 working "
                "days); 0 makes every benefit, present value and BCR 0"),
        money=money, fuel=fuel, budget=budget, treatments=tuple(ts),
        timeout_s=batch.get("timeout_s"),
        min_bcr=_number(raw.get("min_bcr", 1.0), src, "min_bcr", low=0),
        only_significant=_flag(raw.get("only_significant", True), src, "only_significant"))


# -- the runs --------------------------------------------------------------------------------

def _override(treatments, scale: float) -> dict:
    """iri.override for these treatments; the base's iri.scale applies to overrides too,
    so the value given is the IRI the run ends up with."""
    out = {}
    for t in treatments:
        for e in t.edges:
            v = t.iri_after_m_per_km / scale if scale else 0.0
            out[e] = min(out.get(e, math.inf), v)
    return out


def sweep_of(study: Study, variants: dict) -> swp.Sweep:
    """The runs: each variant (name → treatments) over the study's seeds."""
    scale = scn.load(study.base, study.base_set).iri_scale
    raw = {"name": study.name, "base": str(study.base),
           "set": {**{k: v for k, v in study.base_set}, "output.trips": True},
           "grid": {"sumo.seed": list(study.seeds)},
           "variants": [{"name": name, "set": {"iri.override": _override(ts, scale)}}
                        if ts else {"name": name} for name, ts in variants.items()]}
    if study.timeout_s is not None:
        raw["batch"] = {"timeout_s": study.timeout_s}
    # a treatment that changes nothing is the base case: it shares the base case's runs
    return swp.from_dict(raw, study.source, share_duplicates=True)


def run_metrics(folder: Path, sw: swp.Sweep, study: Study) -> pd.DataFrame:
    """One row per complete run: variant, seed, vehicle-hours, fuel, money per period,
    and each corridor's mean and p85 travel time."""
    rows = []
    for variant, settings, run_id in sw.members:
        d = Path(folder) / "runs" / run_id
        if not (d / "result.json").is_file():
            continue
        tbt = pd.read_csv(d / "trips_by_type.csv")
        fbe = pd.read_csv(d / "fuel_by_edge.csv", dtype={"edge_id": str})
        ebe = d / "energy_by_edge.csv"
        physical = ebe.is_file() and study.fuel.enabled
        vh = dict(zip(tbt["vehicle_type"], tbt["vehicle_hours"]))
        row = {"variant": variant, "seed": dict(settings)["sumo.seed"],
               "run_id": run_id, "vehicle_hours": float(tbt["vehicle_hours"].sum()),
               "time_cost": sum(h * study.money.vot(k) for k, h in vh.items()),
               "fuel_l_sumo": float(fbe.loc[fbe["vehicle_type"] == trips.ALL_TYPES,
                                            "fuel_l"].sum()),
               "fuel_l": physical_fuel(fbe, pd.read_csv(ebe, dtype={"edge_id": str}))
               if physical else adjusted_fuel(fbe, study.fuel),
               "fuel_method": "physical mode" if physical else
               ("NCHRP 720 flat" if study.fuel.enabled else "SUMO")}
        for k, h in vh.items():
            row[f"vehicle_hours[{k}]"] = h
        summary = pd.read_csv(d / "corridor_summary.csv")
        for c in summary.itertuples():
            row[f"mean_s[{c.corridor}]"] = c.mean_s
            row[f"p85_s[{c.corridor}]"] = c.p85_s
        tt = pd.read_csv(d / "travel_times.csv")
        row["_travel_times"] = tt[["corridor", "travel_time_s"]]
        rows.append(row)
    return pd.DataFrame(rows)


def adjusted_fuel(fuel_by_edge: pd.DataFrame, adj: FuelAdjustment) -> float:
    """Fuel [l] with the NCHRP 720 roughness adjustment (or SUMO's own if disabled).

    Per vehicle type k and edge e: ``F_ke * (1 + p_k/100 * max(IRI_e - IRI_ref, 0))``.
    SUMO's emission model knows nothing of roughness: its fuel is taken as the fuel on a
    road at ``IRI_ref``.  Types are taken from the per-type edge outputs; where those do
    not add up to the all-vehicle output, the all-vehicle output with the default rate.
    """
    f = fuel_by_edge
    every = f[f["vehicle_type"] == trips.ALL_TYPES]
    typed = f[f["vehicle_type"] != trips.ALL_TYPES]
    if typed["fuel_l"].sum() < 0.999 * every["fuel_l"].sum():
        typed = every  # types defined elsewhere (a vTypeDistribution, say): the default rate
    if not adj.enabled:
        return float(typed["fuel_l"].sum())
    rough = np.maximum(typed["iri_m_per_km"].to_numpy(float) - adj.reference_iri_m_per_km, 0.0)
    pct = np.array([adj.percent(k) for k in typed["vehicle_type"]])
    return float((typed["fuel_l"].to_numpy(float) * (1.0 + pct / 100.0 * rough)).sum())


def physical_fuel(fuel_by_edge: pd.DataFrame, energy_by_edge: pd.DataFrame) -> float:
    """Fuel [l] with the roughness share the physical mode's own energy gives, per edge.

    ``F_e * W_e / (W_e - W_rough_e)``: SUMO's fuel on edge e (HBEFA, which follows the
    speeds driven but knows nothing of roughness) raised by the share of the wheel energy
    W_e that went into roughness's rolling resistance on that edge.  The mode's ΔCrr is
    calibrated to the same NCHRP 720 percentages as the flat adjustment, so at a held
    speed the two agree; in traffic the energy spent accelerating is not raised, which
    the flat percentage does.  Edges the mode did not drive keep SUMO's fuel.
    """
    every = fuel_by_edge[fuel_by_edge["vehicle_type"] == trips.ALL_TYPES]
    e = energy_by_edge.groupby("edge_id")[["wheel_energy_MJ", "roughness_energy_MJ"]].sum()
    base = (e["wheel_energy_MJ"] - e["roughness_energy_MJ"]).clip(lower=1e-12)
    factor = (e["wheel_energy_MJ"] / base).where(e["wheel_energy_MJ"] > 0, 1.0)
    f = every["edge_id"].map(factor).fillna(1.0).to_numpy(float)
    return float((every["fuel_l"].to_numpy(float) * f).sum())


# -- benefits --------------------------------------------------------------------------------

def _ci95(x: np.ndarray) -> tuple[float, float, float]:
    """Mean and the half-width of its 95 % confidence interval (Student t; NaN for n = 1)."""
    from scipy import stats
    x = np.asarray(x, float)
    m = float(x.mean())
    if x.size < 2:
        return m, math.nan, math.nan
    half = float(stats.t.ppf(0.975, x.size - 1) * x.std(ddof=1) / math.sqrt(x.size))
    return m, m - half, m + half


def paired(metrics: pd.DataFrame, variant: str, study: Study) -> pd.DataFrame:
    """Per seed: base minus ``variant`` (positive = saved), in the period's units."""
    b = metrics[metrics["variant"] == BASE].set_index("seed")
    t = metrics[metrics["variant"] == variant].set_index("seed")
    seeds = sorted(set(b.index) & set(t.index))
    b, t = b.loc[seeds], t.loc[seeds]
    price = study.money.fuel_price_per_l or 0.0
    out = pd.DataFrame(index=pd.Index(seeds, name="seed"))
    out["vehicle_hours_saved"] = b["vehicle_hours"] - t["vehicle_hours"]
    out["time_benefit"] = b["time_cost"] - t["time_cost"]
    out["fuel_l_saved"] = b["fuel_l"] - t["fuel_l"]
    out["fuel_benefit"] = out["fuel_l_saved"] * price
    out["benefit"] = out["time_benefit"] + out["fuel_benefit"]
    for c in [c for c in metrics.columns if c.startswith(("mean_s[", "p85_s["))]:
        out[f"change_{c}"] = t[c] - b[c]
    return out


def evaluate(metrics: pd.DataFrame, study: Study, items: dict) -> pd.DataFrame:
    """One row per variant in ``items`` (name → (cost, service life [years])): benefits per
    period and year with their 95 % intervals across seeds, present value, benefit-cost
    ratio (and its interval, from the benefit's)."""
    rows = []
    for name, (cost, life) in items.items():
        d = paired(metrics, name, study)
        if d.empty:
            continue
        row = {"treatment": name, "cost": cost, "seeds": len(d)}
        for col in d.columns:
            m, lo, hi = _ci95(d[col].to_numpy())
            row[col] = m
            row[f"{col}_ci_low"], row[f"{col}_ci_high"] = lo, hi
        per_year = study.periods_per_year
        row["vehicle_hours_saved_per_year"] = row["vehicle_hours_saved"] * per_year
        row["benefit_per_year"] = row["benefit"] * per_year
        pv = study.money.annuity(life) * per_year
        row["present_value"] = row["benefit"] * pv
        row["npv"] = row["present_value"] - cost
        row["bcr"] = row["present_value"] / cost
        row["bcr_ci_low"] = row["benefit_ci_low"] * pv / cost
        row["bcr_ci_high"] = row["benefit_ci_high"] * pv / cost
        rows.append(row)
    return pd.DataFrame(rows)


def singles(study: Study) -> dict:
    return {t.name: (t.cost, t.service_life_years) for t in study.treatments}


def package_item(study: Study, names) -> tuple[float, float]:
    """A package's cost and service life (its members' lives weighted by cost)."""
    ts = [t for t in study.treatments if t.name in set(names)]
    cost = sum(t.cost for t in ts)
    return cost, sum(t.cost * t.service_life_years for t in ts) / cost


def significant(ev: pd.DataFrame) -> pd.Series:
    """Benefit above zero with 95 % confidence across seeds (never with one seed)."""
    return ev["benefit_ci_low"].fillna(-np.inf) > 0


def package_values(ev: pd.DataFrame, min_bcr: float = 1.0,
                   only_significant: bool = False) -> np.ndarray:
    """What each treatment adds to a package: its net present value (present value of the
    benefits less the cost), or nothing below ``min_bcr`` or, with ``only_significant``,
    when its benefit can't be told from zero across the seeds.  The package maximises the
    sum within the budget, so with spare budget it still funds nothing that loses money."""
    keep = ev["bcr"] >= min_bcr
    if only_significant:
        keep &= significant(ev)
    npv = ev["present_value"] - ev["cost"]
    return npv.where(keep, 0.0).to_numpy(float)


def rank(ev: pd.DataFrame) -> pd.DataFrame:
    """Highest benefit-cost ratio first; ties by the larger benefit."""
    r = ev.sort_values(["bcr", "present_value"], ascending=False, kind="stable")
    r = r.reset_index(drop=True)
    r.insert(0, "rank", np.arange(1, len(r) + 1))
    return r


def choose(values, costs, budget: float, conflicts=()) -> list[int]:
    """The indices that maximise the total value with the total cost within ``budget``:
    the one-year case of the works programme, chosen exactly by the programme's MILP
    (:func:`sumo_mobility.maintenance.programme.select_works`) for any number of
    candidates.  Candidates with no positive value are never chosen; ``conflicts`` are
    pairs that exclude each other (treatments sharing an edge)."""
    try:
        return pg.select_works(values, costs, budget, conflicts)
    except pg.ProgrammeError as exc:
        raise ScenarioError(f"the package: {exc}") from None


def conflicts(study: Study) -> list[tuple[int, int]]:
    ts = study.treatments
    return [(i, j) for i, j in itertools.combinations(range(len(ts)), 2)
            if set(ts[i].edges) & set(ts[j].edges)]
