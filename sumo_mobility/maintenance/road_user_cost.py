"""Road-user costs per edge as functions of the edge's IRI, from a few simulated levels.

Every candidate treatment run through SUMO on its own does not scale to a network of 200
sections, and seed noise hides small benefits.  Instead the network is simulated at a few
uniform IRI levels (every edge at 1, 2, 3, 4, 6 m/km, say, × seeds); per edge and vehicle
class the seed means of vehicle-hours, fuel and vehicle-km become *curves* in the edge's
IRI, and any network state (IRI per edge, e.g. a programme's year t) is costed from them
without a new run.  This module is the arithmetic only: no SUMO, no processes
(:mod:`sumo_mobility.studies.cost_runs` makes the runs and checks the curves against direct runs).

The curve form is piecewise-linear interpolation between the simulated levels, constant
beyond the first and last level (such a value is *clamped* and reported so):

- it is exact at the levels, the only points the simulation measured;
- it assumes no shape: the time and fuel responses to roughness in the physical mode are
  not known to be linear or smooth, and a low-order fit would spread one level's seed
  noise over the others;
- where the level means are monotone in IRI, so is the curve (no overshoot);
- extrapolating beyond the levels would invent a trend the runs never showed, so it is
  refused in favour of the nearest level, with a flag.

Cost of an edge and class, with c its unit costs (:class:`UnitCosts`)::

    cost = VOT_c · vehicle_h + fuel price · fuel_l
           + (repair_c(IRI) + tyre_c(IRI)) · vehicle_km

Fuel already holds its roughness share in the physical mode (the rolling resistance is
calibrated to NCHRP Report 720's fuel percentages, docs/physical-mode.md), so no fuel
adjustment is applied here; repair-and-maintenance and tyre wear follow NCHRP 720 as
:class:`ClassCosts` describes.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, fields

import numpy as np
import pandas as pd

from ..errors import SumoMobilityError

#: the physical mode's vehicle classes (columns of energy_by_edge.csv)
CLASSES = ("car", "light_truck", "bus", "heavy_truck")
#: what a curve gives per edge and class, as energy_by_edge.csv names it
QUANTITIES = ("vehicle_h", "fuel_l", "vehicle_km")
#: the IRI range the scenario accepts [m/km]
IRI_MIN_M_PER_KM, IRI_MAX_M_PER_KM = 0.0, 20.0
COST_COLUMNS = ("time_cost", "fuel_cost", "repair_cost", "tyre_cost", "cost")


class RoadUserCostError(SumoMobilityError, ValueError):
    """Bad input to the road-user costs: the message names the value and the field."""


def _finite(obj, name: str, low: float = 0.0) -> None:
    value = getattr(obj, name)
    if (isinstance(value, bool) or not isinstance(value, (int, float))
            or not math.isfinite(value) or value < low):
        raise RoadUserCostError(f"{type(obj).__name__}.{name} must be a finite number >= "
                                f"{low:g}, got {value!r}")


# -- unit costs ---------------------------------------------------------------------------

#: NCHRP 720's repair-and-maintenance rise, as (IRI [m/km], % above the cost at IRI <= 3):
#: "no effect of roughness up to IRI of 3 m/km ... up to 4 m/km increases R&M cost by 10 % for
#: PC and HT. At IRI of 5 m/km, this increase is up to 40 % for PC and 50 % for HT" (Zaabar &
#: Chatti, "Effect of pavement conditions on fuel consumption, tire wear and repair and
#: maintenance costs", the paper summarising NCHRP Report 720; read in its abstract, not in
#: the report's tables).  Beyond IRI 5 the last slope goes on (our assumption).
REPAIR_RISE_CAR = ((3.0, 0.0), (4.0, 10.0), (5.0, 40.0))
REPAIR_RISE_HEAVY = ((3.0, 0.0), (4.0, 10.0), (5.0, 50.0))


@dataclass(frozen=True)
class ClassCosts:
    """One vehicle class's unit costs.

    value_of_time_per_vehicle_h : money per vehicle-hour [currency/h]
    repair_per_vehicle_km : repair and maintenance on a smooth road (IRI <= 3) [currency/km]
    repair_rise_percent : (IRI [m/km], rise [%]) points, linear between, flat before the
        first, the last slope beyond the last
    tyre_per_vehicle_km : tyre wear at ``tyre_reference_iri_m_per_km`` [currency/km]
    tyre_percent_per_m_per_km : tyre wear's rise per m/km above the reference [%/(m/km)]
    tyre_reference_iri_m_per_km : IRI of the tyre cost given [m/km]
    """

    value_of_time_per_vehicle_h: float
    repair_per_vehicle_km: float
    repair_rise_percent: tuple = REPAIR_RISE_CAR
    tyre_per_vehicle_km: float = 0.0
    # NCHRP 720 summary (Zaabar & Chatti, abstract as above): "an increase in IRI of 1 m/km
    # increases TW of PC and HT by 1 % at 88 km/h"; taken for every speed (our assumption)
    tyre_percent_per_m_per_km: float = 1.0
    tyre_reference_iri_m_per_km: float = 1.0

    def __post_init__(self):
        for f in fields(self):
            if f.name != "repair_rise_percent":
                _finite(self, f.name)
        pts = self.repair_rise_percent
        iri = [p[0] for p in pts] if all(isinstance(p, tuple) and len(p) == 2 for p in pts) \
            else None
        if not pts or iri is None or list(iri) != sorted(set(iri)):
            raise RoadUserCostError(f"ClassCosts.repair_rise_percent must be (IRI, percent) "
                                    f"points in increasing IRI, got {pts!r}")

    def repair_per_km(self, iri_m_per_km) -> np.ndarray:
        """Repair and maintenance [currency/km] at ``iri_m_per_km`` (vectorised)."""
        x = np.asarray(iri_m_per_km, float)
        px = np.array([p[0] for p in self.repair_rise_percent])
        py = np.array([p[1] for p in self.repair_rise_percent])
        rise = np.interp(x, px, py)
        if len(px) >= 2:  # beyond the last point: its slope goes on
            slope = (py[-1] - py[-2]) / (px[-1] - px[-2])
            rise = np.where(x > px[-1], py[-1] + slope * (x - px[-1]), rise)
        return self.repair_per_vehicle_km * (1.0 + rise / 100.0)

    def tyre_per_km(self, iri_m_per_km) -> np.ndarray:
        """Tyre wear [currency/km] at ``iri_m_per_km`` (vectorised; not below the reference's)."""
        above = np.maximum(np.asarray(iri_m_per_km, float) - self.tyre_reference_iri_m_per_km,
                           0.0)
        return self.tyre_per_vehicle_km * (1.0 + self.tyre_percent_per_m_per_km / 100.0 * above)


@dataclass(frozen=True)
class UnitCosts:
    """Money values of the road-user costs; every default is illustrative (put in your
    agency's), with where it comes from.

    fuel_price_per_l : [currency/l]
    """

    currency: str = "EUR"
    # scenarios/prioritize_urban_corridor.toml (illustrative there too)
    fuel_price_per_l: float = 1.80
    # value of time: 15 EUR/vehicle-h (prioritize.Money's default) for cars and light trucks,
    # 45 for heavy trucks (the study files' value for trucks), buses as heavy trucks (our
    # assumption: a bus's passengers are not counted).  Repair and tyre costs per km on a
    # smooth road: *recalled, not verified* orders of magnitude of US owner surveys (AAA's
    # "Your Driving Costs" for cars, about 0.09 USD/mile maintenance and 0.01 USD/mile tyres;
    # ATRI's operational costs of trucking for heavy trucks, about 0.17 USD/mile repair and
    # 0.04 USD/mile tyres), taken 1:1 in EUR per km after dividing by 1.6.  Light trucks and
    # buses between: our assumption.
    car: ClassCosts = ClassCosts(15.0, 0.055, REPAIR_RISE_CAR, 0.008)
    light_truck: ClassCosts = ClassCosts(15.0, 0.070, REPAIR_RISE_CAR, 0.012)
    bus: ClassCosts = ClassCosts(45.0, 0.100, REPAIR_RISE_HEAVY, 0.025)
    heavy_truck: ClassCosts = ClassCosts(45.0, 0.105, REPAIR_RISE_HEAVY, 0.025)

    def __post_init__(self):
        _finite(self, "fuel_price_per_l")
        for name in CLASSES:
            if not isinstance(getattr(self, name), ClassCosts):
                raise RoadUserCostError(f"UnitCosts.{name} must be a ClassCosts, got "
                                        f"{getattr(self, name)!r}")

    def of(self, vehicle_class: str) -> ClassCosts:
        if vehicle_class not in CLASSES:
            raise RoadUserCostError(f"vehicle class {vehicle_class!r} is not one of {CLASSES}")
        return getattr(self, vehicle_class)


def cost_rows(rows: pd.DataFrame, unit: UnitCosts) -> pd.DataFrame:
    """``rows`` (vehicle_class, iri_m_per_km and the QUANTITIES) with their costs added:
    time, fuel, repair, tyre and their sum ``cost`` [currency].  The same arithmetic costs
    simulated tables and predicted ones."""
    out = rows.copy()
    iri = out["iri_m_per_km"].to_numpy(float)
    vot, repair, tyre = (np.zeros(len(out)) for _ in range(3))
    for cls in out["vehicle_class"].unique():
        c, m = unit.of(cls), (out["vehicle_class"] == cls).to_numpy()
        vot[m] = c.value_of_time_per_vehicle_h
        repair[m] = c.repair_per_km(iri[m])
        tyre[m] = c.tyre_per_km(iri[m])
    out["time_cost"] = vot * out["vehicle_h"].to_numpy(float)
    out["fuel_cost"] = unit.fuel_price_per_l * out["fuel_l"].to_numpy(float)
    out["repair_cost"] = repair * out["vehicle_km"].to_numpy(float)
    out["tyre_cost"] = tyre * out["vehicle_km"].to_numpy(float)
    out["cost"] = out[list(COST_COLUMNS[:-1])].sum(axis=1)
    return out


# -- levels and curves -------------------------------------------------------------------

def check_iri(value, what: str) -> float:
    """``value`` as an IRI [m/km] within 0..20, else an error naming ``what`` and the value."""
    if (isinstance(value, bool) or not isinstance(value, (int, float, np.floating))
            or not math.isfinite(value)
            or not IRI_MIN_M_PER_KM <= value <= IRI_MAX_M_PER_KM):
        raise RoadUserCostError(f"{what} must be an IRI within {IRI_MIN_M_PER_KM:g}.."
                                f"{IRI_MAX_M_PER_KM:g} m/km, got {value!r}")
    return float(value)


def check_levels(levels) -> tuple:
    """The IRI levels sorted: at least two distinct ones (a curve needs two points), each
    within 0..20 m/km."""
    try:
        items = list(levels)
    except TypeError:
        raise RoadUserCostError(f"levels must be a list of IRI values, got {levels!r}") from None
    out = sorted({check_iri(v, f"levels[{i}]") for i, v in enumerate(items)})
    if len(out) < 2:
        raise RoadUserCostError(f"levels must hold at least two distinct IRI values (a curve "
                                f"is drawn between them), got {items!r}")
    return tuple(out)


def seed_means(tables) -> pd.DataFrame:
    """The seed mean of each quantity per level, edge and class, from ``tables``: an
    iterable of (level, seed, energy table).  An edge and class absent from one run's table
    had no traffic there: it counts as 0 in that run's mean, not as a missing run."""
    frames = []
    for level, seed, table in tables:
        t = table.groupby(["edge_id", "vehicle_class"], as_index=False)[list(QUANTITIES)].sum()
        frames.append(t.assign(level=float(level), seed=seed))
    if not frames:
        raise RoadUserCostError("no run tables to average")
    runs = pd.concat(frames, ignore_index=True)
    keys = runs[["edge_id", "vehicle_class"]].drop_duplicates()
    per_level = runs.groupby("level")["seed"].unique()
    full = pd.concat([keys.assign(level=lv, seed=s) for lv, seeds in per_level.items()
                      for s in seeds], ignore_index=True)
    full = full.merge(runs, on=["edge_id", "vehicle_class", "level", "seed"], how="left")
    full[list(QUANTITIES)] = full[list(QUANTITIES)].fillna(0.0)
    means = full.groupby(["level", "edge_id", "vehicle_class"], as_index=False).agg(
        **{q: (q, "mean") for q in QUANTITIES}, n_seeds=("seed", "nunique"))
    return means


@dataclass(frozen=True, eq=False)
class Curves:
    """Per (edge, class) row, each quantity at each level: ``values[q]`` has shape
    (rows, levels).  ``edges`` are the network's edges (an edge without traffic has no row
    and costs nothing)."""

    levels_m_per_km: tuple
    keys: pd.DataFrame  # edge_id, vehicle_class: the rows
    values: dict = field(repr=False)
    edges: tuple = ()
    #: :func:`class_sums` by edge set, filled as sections are costed (the curves don't change)
    sums_cache: dict = field(default_factory=dict, repr=False, compare=False)

    def at(self, iri_per_row) -> tuple[pd.DataFrame, np.ndarray]:
        """The quantities of every row at its IRI (one per row), and which rows were clamped
        (their IRI outside the levels: the nearest level's value)."""
        x = np.asarray(iri_per_row, float)
        lv = np.asarray(self.levels_m_per_km)
        i = np.clip(np.searchsorted(lv, x, side="right") - 1, 0, len(lv) - 2)
        w = np.clip((x - lv[i]) / (lv[i + 1] - lv[i]), 0.0, 1.0)
        rows = np.arange(len(x))
        out = self.keys.copy().reset_index(drop=True)
        out["iri_m_per_km"] = x
        for q in QUANTITIES:
            y = self.values[q]
            out[q] = y[rows, i] * (1.0 - w) + y[rows, i + 1] * w
        return out, (x < lv[0]) | (x > lv[-1])

    def subset(self, edge_ids) -> "Curves":
        """The curves of these edges only (a section's): costing a section then touches its
        own rows, not the network's."""
        mask = self.keys["edge_id"].isin([str(e) for e in edge_ids]).to_numpy()
        return Curves(self.levels_m_per_km, self.keys[mask].reset_index(drop=True),
                      {q: v[mask] for q, v in self.values.items()}, self.edges)

    def summary(self, unit: UnitCosts) -> pd.DataFrame:
        """The network at each uniform level: per class the totals of the quantities and
        the cost (what the curves say at their own points)."""
        frames = []
        for lv in self.levels_m_per_km:
            rows, _ = self.at(np.full(len(self.keys), lv))
            frames.append(cost_rows(rows, unit).assign(level=lv))
        tab = pd.concat(frames, ignore_index=True)
        return tab.groupby(["level", "vehicle_class"], as_index=False)[
            [*QUANTITIES, "cost"]].sum()


def build_curves(means: pd.DataFrame, edges=()) -> Curves:
    """Curves from :func:`seed_means`' table; every level needs every row (as
    :func:`seed_means` makes it)."""
    levels = check_levels(means["level"].unique())
    keys = means[["edge_id", "vehicle_class"]].drop_duplicates().sort_values(
        ["edge_id", "vehicle_class"]).reset_index(drop=True)
    values = {}
    for q in QUANTITIES:
        wide = means.pivot_table(index=["edge_id", "vehicle_class"], columns="level", values=q)
        wide = wide.reindex(pd.MultiIndex.from_frame(keys))[list(levels)]
        if wide.isna().any().any():
            raise RoadUserCostError(f"the level table lacks {q} for some edge and class at some "
                                    f"level; build it with seed_means")
        values[q] = wide.to_numpy(float)
    known = tuple(edges) or tuple(keys["edge_id"].unique())
    stray = sorted(set(keys["edge_id"]) - set(known))
    if stray:
        raise RoadUserCostError(f"the runs' tables name edges not in the network: {stray[:10]}")
    return Curves(levels, keys, values, known)


# -- costing a network state ---------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class StateCost:
    """A network state's predicted road-user cost.

    rows : per edge and class: IRI, quantities, costs, ``clamped``
    total : the sum of ``rows.cost`` [currency]
    clamped_edges : edges whose IRI lies outside the curves' levels
    """

    rows: pd.DataFrame
    total: float
    clamped_edges: tuple

    def by_class(self) -> pd.Series:
        return self.rows.groupby("vehicle_class")["cost"].sum()


def check_state(state, edges, what: str = "state") -> dict:
    """``state`` ({edge: IRI} or a Series) as a dict of floats; an edge not in ``edges``
    or an IRI outside 0..20 is an error naming it."""
    items = dict(state.items()) if hasattr(state, "items") else None
    if items is None:
        raise RoadUserCostError(f"{what} must map edge ids to IRI, got {state!r}")
    unknown = sorted(str(k) for k in items if str(k) not in set(edges))
    if unknown:
        raise RoadUserCostError(f"{what} names {len(unknown)} edge(s) not in the network: "
                                f"{unknown[:10]}")
    return {str(k): check_iri(v, f"{what}, edge {k!r}") for k, v in items.items()}


def cost_state(curves: Curves, state, unit: UnitCosts, what: str = "state") -> StateCost:
    """The road-user cost of the network at ``state`` (IRI of every edge with traffic),
    from the curves: no run.  An IRI outside the levels takes the nearest level's value
    and is warned about."""
    iri = check_state(state, curves.edges, what)
    missing = sorted(set(curves.keys["edge_id"]) - set(iri))
    if missing:
        raise RoadUserCostError(f"{what} gives no IRI for {len(missing)} edge(s) with traffic: "
                                f"{missing[:10]}")
    x = curves.keys["edge_id"].map(iri).to_numpy(float)
    rows, clamped = curves.at(x)
    rows = cost_rows(rows, unit)
    rows["clamped"] = clamped
    edges = tuple(sorted(rows.loc[clamped, "edge_id"].unique()))
    if edges:
        lv = curves.levels_m_per_km
        warnings.warn(f"{what}: {len(edges)} edge(s) outside the curves' levels {lv[0]:g}.."
                      f"{lv[-1]:g} m/km take the nearest level's values: {list(edges[:10])}",
                      stacklevel=2)
    return StateCost(rows, float(rows["cost"].sum()), edges)


def _names(edges) -> list:
    return [str(e) for e in ([edges] if isinstance(edges, str) else edges)]


def class_sums(curves: Curves, edges) -> tuple[tuple, np.ndarray]:
    """A section's curve: its rows' quantities summed per vehicle class, (levels, classes,
    QUANTITIES).  All its rows take the section's IRI, so the interpolation weights are
    shared and the sum costs what the rows cost one by one (:func:`sums_cost`)."""
    key = frozenset(str(e) for e in edges)
    if key not in curves.sums_cache:
        curves.sums_cache[key] = _class_sums(curves, key)
    return curves.sums_cache[key]


def _class_sums(curves: Curves, edges) -> tuple[tuple, np.ndarray]:
    sub = curves.subset(edges)
    classes = tuple(sorted(sub.keys["vehicle_class"].unique()))
    idx = sub.keys["vehicle_class"].map({c: i for i, c in enumerate(classes)}).to_numpy()
    m = np.zeros((len(curves.levels_m_per_km), len(classes), len(QUANTITIES)))
    for k, q in enumerate(QUANTITIES):
        for c in range(len(classes)):
            m[:, c, k] = sub.values[q][idx == c].sum(axis=0)
    return classes, m


def sums_cost(levels, classes: tuple, m: np.ndarray, iri, unit: UnitCosts) -> np.ndarray:
    """Road-user cost [currency per period] of summed quantities ``m`` (..., levels,
    classes, QUANTITIES) at each IRI of ``iri``: (..., len(iri)).  IRIs outside the levels
    take the nearest level's quantities, as :meth:`Curves.at` does."""
    lv, x = np.asarray(levels, float), np.atleast_1d(np.asarray(iri, float))
    i = np.clip(np.searchsorted(lv, x, side="right") - 1, 0, len(lv) - 2)
    w = np.clip((x - lv[i]) / (lv[i + 1] - lv[i]), 0.0, 1.0)[:, None, None]
    v = np.take(m, i, axis=-3) * (1.0 - w) + np.take(m, i + 1, axis=-3) * w
    vot = np.array([unit.of(c).value_of_time_per_vehicle_h for c in classes])
    per_km = np.array([unit.of(c).repair_per_km(x) + unit.of(c).tyre_per_km(x)
                       for c in classes]).reshape(len(classes), x.size).T
    h, fuel, km = (v[..., k] for k in range(len(QUANTITIES)))
    return (h * vot + fuel * unit.fuel_price_per_l + km * per_km).sum(axis=-1)


def _uniform_cost(curves: Curves, x: float, unit: UnitCosts) -> float:
    classes, m = class_sums(curves, curves.keys["edge_id"].unique())
    return float(sums_cost(curves.levels_m_per_km, classes, m, [x], unit)[0])


def section_cost(curves: Curves, edges, iri_m_per_km: float, unit: UnitCosts) -> float:
    """The road-user cost of a section (its ``edges``) with all of them at one IRI, per
    simulated period, from the curves: what the section adds to a network state's cost
    (the curves assume an edge's cost depends on its own IRI only)."""
    x = check_iri(iri_m_per_km, "iri_m_per_km")
    names = _names(edges)
    unknown = sorted(set(names) - set(curves.edges))
    if unknown:
        raise RoadUserCostError(f"section edges not in the network: {unknown[:10]}")
    return _uniform_cost(curves.subset(names), x, unit)


def programme_cost(curves: Curves, unit: UnitCosts, section_edges: dict,
                   periods_per_year: float):
    """A ``road_user_cost(section, year, IRI)`` for
    :class:`sumo_mobility.maintenance.programme.Programme`: the section's cost per simulated
    period (:func:`section_cost`) times ``periods_per_year`` (e.g. 500 peak hours a year for
    a one-hour scenario).
    ``section_edges`` maps each section id to its edges."""
    if not (isinstance(periods_per_year, (int, float)) and math.isfinite(periods_per_year)
            and periods_per_year > 0):
        raise RoadUserCostError(f"periods_per_year must be a finite number > 0, got "
                                f"{periods_per_year!r}")
    known = set(curves.edges)
    for sid, edges in section_edges.items():  # unknown edges fail here, not mid-solve
        unknown = sorted(set(_names(edges)) - known)
        if unknown:
            raise RoadUserCostError(f"section_edges[{sid!r}]: edges not in the network: "
                                    f"{unknown[:10]}")
    # each section's curve summed once: a programme costs thousands of (section, IRI)
    own = {sid: class_sums(curves, _names(edges)) for sid, edges in section_edges.items()}
    levels = curves.levels_m_per_km

    def road_user_cost(section, year: int, iri_m_per_km: float) -> float:
        sid = getattr(section, "section_id", section)
        if sid not in own:
            raise RoadUserCostError(f"section {sid!r} has no edges in section_edges")
        x = check_iri(iri_m_per_km, "iri_m_per_km")
        classes, m = own[sid]
        return periods_per_year * float(sums_cost(levels, classes, m, [x], unit)[0])

    return road_user_cost


__all__ = ["CLASSES", "QUANTITIES", "COST_COLUMNS", "RoadUserCostError", "ClassCosts",
           "UnitCosts", "cost_rows", "check_iri", "check_levels", "seed_means", "Curves",
           "build_curves", "StateCost", "check_state", "cost_state", "section_cost",
           "programme_cost", "class_sums", "sums_cost"]
