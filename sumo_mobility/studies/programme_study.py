"""A multi-year works programme study, from a TOML file to an agency's reports.

:mod:`sumo_mobility.maintenance.programme` chooses the programme and
:mod:`sumo_mobility.studies.cost_runs` draws the road-user cost curves; this module joins them
for a network and writes what an agency reads.  The order matters because the simulation
is the slow part:

1. the study file is read and checked against the base scenario's network *before* any
   run, so bad input costs nothing (each error names the file, the entry and the value);
2. the network runs at a few uniform IRI levels (``OUT/levels``, resumable: a study
   interrupted mid-way resumes without re-running finished runs) and the curves are drawn;
3. the programme is solved (NPV, BCR >= ``min_bcr``, budgets per year, targets);
4. its network state is simulated directly in the check years (``OUT/states``, resumable)
   and the gap between simulated and predicted road-user cost is reported, over 10 %
   flagged: the curves assume an edge's cost depends on its own IRI only;
5. the sensitivity re-solves without new runs: only money and discounting change.

Sections are homogeneous groups of edges.  A section's IRI is the lane-km weighted mean of
its edges' IRI today; it grows as IRI0·exp(r·t) (docs/deterioration.md) and every edge of
the section takes the section's IRI in the cost curves and in the check runs.  Edges in no
section grow at the same rate from their own IRI and are never treated.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import SumoMobilityError
from ..maintenance import programme as pg
from ..maintenance import road_user_cost as ruc
from ..scenario import scenario_file as scn
from ..scenario import schema
from . import benefit_bootstrap as bb
from . import cost_runs as cr
from .prioritize import _number, scenario_iri

#: The LTPP-fitted progression rate of flexible pavements, m0 of IRI = IRI0·exp(m0·t)
#: [1/yr] (docs/deterioration.md, "flexible"); a study sets its own with
#: ``deterioration.rate_per_yr``.
FLEXIBLE_RATE_PER_YR = 0.0294
#: carriageway width per lane when a section gives no ``width_m`` [m] (a common urban lane)
LANE_WIDTH_M = 3.5
#: the relative change of each sensitivity parameter, down and up
SENSITIVITY_STEP = 0.20

#: the keys of a programme study file and of its tables (:data:`schema.PROGRAMME` declares
#: them all, with their types, units, defaults and meanings, and checks them)
KEYS = {f.name for f in schema.PROGRAMME.root.fields}
TREATMENT_KEYS = {f.name for f in schema.PROGRAMME.field("treatments").fields}
SECTION_KEYS = {f.name for f in schema.PROGRAMME.field("sections").fields}
MONEY_KEYS = {f.name for f in schema.PROGRAMME.field("money").fields}


class ProgrammeStudyError(SumoMobilityError, ValueError):
    """A programme study that can't run; the message names the file, the entry and the value."""


@dataclass(frozen=True)
class StudySection:
    """A section and the edges it is made of (``section.iri_m_per_km`` is today's)."""

    section: pg.Section
    edges: tuple


@dataclass(frozen=True, eq=False)
class ProgrammeStudy:
    """A study file, read and checked (nothing run yet)."""

    name: str
    source: Path
    base: Path
    base_set: tuple
    seeds: tuple
    levels: tuple
    sections: tuple                 # StudySection
    catalogue: tuple                # pg.Treatment
    period_yr: int
    discount_rate: float
    traffic_growth_per_yr: float
    carry_over: bool
    budget_by_yr: dict
    max_poor_share: float | None
    min_bcr: float
    max_works: int
    check_years: tuple
    periods_per_year: float
    routine_cost_per_lane_km_yr: float
    rate_per_yr: float
    rate_source: str
    unit: ruc.UnitCosts
    iri_today: dict                 # every edge of the network: IRI [m/km]
    conflicts: tuple = ()
    windows: dict = dataclasses.field(default_factory=dict)     # pg.Programme.windows
    strategies: dict = dataclasses.field(default_factory=dict)  # section id → (Strategy, ...)
    #: routine cost against IRI, ((IRI [m/km], ...), (cost [currency/(lane km yr)], ...)),
    #: or () for the flat ``routine_cost_per_lane_km_yr``
    routine_by_iri: tuple = ()

    def options(self) -> dict:
        return {"base": str(self.base), "set": dict(self.base_set), "seeds": list(self.seeds),
                "levels": list(self.levels), "period_yr": self.period_yr,
                "discount_rate": self.discount_rate,
                "traffic_growth_per_yr": self.traffic_growth_per_yr,
                "carry_over": self.carry_over,
                "budget_by_yr": {str(k): v for k, v in self.budget_by_yr.items()},
                "max_poor_share": self.max_poor_share, "min_bcr": self.min_bcr,
                "max_works": self.max_works, "check_years": list(self.check_years),
                "periods_per_year": self.periods_per_year,
                "routine_cost_per_lane_km_yr": self.routine_cost_per_lane_km_yr,
                "routine_cost_by_iri": [list(v) for v in self.routine_by_iri],
                "windows": {(k if isinstance(k, str) else "/".join(k)): list(v)
                            for k, v in self.windows.items()},
                "strategies": {k: [x.name for x in v] for k, v in self.strategies.items()},
                "rate_per_yr": self.rate_per_yr, "rate_source": self.rate_source,
                "currency": self.unit.currency,
                "catalogue": [dataclasses.asdict(t) for t in self.catalogue]}


# -- reading ------------------------------------------------------------------------------

def _err(src, where, msg) -> ProgrammeStudyError:
    return ProgrammeStudyError(f"{src}: {where}: {msg}")


def _num(v, src, where, **kw) -> float:
    try:
        return _number(v, src, where, **kw)
    except ValueError as exc:
        raise ProgrammeStudyError(str(exc)) from None


def _flag(v, src, where) -> bool:
    if not isinstance(v, bool):
        raise _err(src, where, f"must be true or false, got {v!r}")
    return v


def _int(v, src, where, low) -> int:
    if isinstance(v, bool) or not isinstance(v, int) or v < low:
        raise _err(src, where, f"must be a whole number >= {low}, got {v!r}")
    return int(v)


def _treatments(raw, src) -> tuple:
    items = raw.get("treatments")
    if not isinstance(items, list) or not items:
        raise _err(src, "treatments", "needs [[treatments]] (name, unit_cost_per_m2, "
                                      "iri_after_m_per_km, service_life_yr)")
    out = []
    for i, t in enumerate(items):
        where = f"treatments[{i}] {t.get('name', '')!r}"  # known keys (the schema checked)
        missing = sorted(TREATMENT_KEYS - {"window"} - set(t))
        if missing:
            raise _err(src, where, f"needs {missing}")
        cost = _num(t["unit_cost_per_m2"], src, f"{where}.unit_cost_per_m2", low=0,
                    strict=True, why="a treatment's cost per m² of carriageway, > 0")
        after = _num(t["iri_after_m_per_km"], src, f"{where}.iri_after_m_per_km", low=0,
                     strict=True)
        life = _num(t["service_life_yr"], src, f"{where}.service_life_yr", low=0, strict=True)
        out.append(pg.Treatment(str(t["name"]), cost, after, life))
    names = [t.name for t in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise _err(src, "treatments", f"names repeated: {dup}")
    return tuple(out)


def _section_specs(raw, src) -> list:
    """[(name, edges, width or None)] from ``sections`` or the prioritize study's blocks."""
    if "sections" in raw:
        items = raw["sections"]
        if not isinstance(items, list) or not items:
            raise _err(src, "sections", f"must be a non-empty list of {{name, edges, width_m}},"
                                        f" got {items!r}")
        out = []
        for i, s in enumerate(items):
            where = f"sections[{i}] {s.get('name', '') if isinstance(s, dict) else ''!r}"
            if "name" not in s:  # a table of known keys: the schema checked it
                raise _err(src, where, f"must be a table with name and edges, got {s!r}")
            edges = s.get("edges")
            if not isinstance(edges, list) or not edges:
                raise _err(src, f"{where}.edges", f"a section needs at least one edge, got "
                                                  f"{edges!r}")
            width = None if "width_m" not in s else _num(
                s["width_m"], src, f"{where}.width_m", low=0, strict=True)
            out.append((str(s["name"]), tuple(str(e) for e in edges), width))
        return out
    if "sections_from" not in raw:
        raise _err(src, "sections", "give [[sections]] (name, edges, width_m) or "
                                    "sections_from = a prioritize study file")
    return _blocks_of(src.parent / raw["sections_from"], src)


def _blocks_of(path: Path, src) -> list:
    """A section per distinct set of edges among a prioritize study's treatments (named by
    the first treatment over it): its blocks and cross streets."""
    raw = scn.read_toml(path, "prioritize study")
    if "base" not in raw:
        raise _err(src, "sections_from", f"{path} names no base scenario")
    base = scn.load((path.parent / raw["base"]).resolve())
    edges, _ = scenario_iri(base)
    out, seen = [], set()
    for t in raw.get("treatments", []):
        if "edges" in t:
            ids = tuple(str(e) for e in t["edges"])
        elif "street" in t:
            ids = tuple(edges.loc[edges["name"] == t["street"], "edge_id"])
        else:
            raise _err(src, "sections_from", f"{path}: treatment {t.get('name')!r} gives no "
                                             f"edges or street")
        if ids and frozenset(ids) not in seen:  # named by the first treatment over them
            seen.add(frozenset(ids))
            out.append((str(t["name"]), ids, None))
    return out


def _sections(specs, src, edges: pd.DataFrame, iri: pd.Series, rate: float) -> tuple:
    table = edges.set_index("edge_id")
    out, used = [], {}
    for name, ids, width in specs:
        where = f"section {name!r}"
        unknown = [e for e in ids if e not in table.index]
        if unknown:
            raise _err(src, f"{where}.edges", f"edge id(s) not in the network: {unknown}")
        again = [e for e in ids if e in used]
        if again:
            raise _err(src, f"{where}.edges", f"edge {again[0]!r} is already in section "
                                              f"{used[again[0]]!r}; a section's edges are its own")
        used.update({e: name for e in ids})
        rows = table.loc[list(ids)]
        lane_m = rows["length_m"] * rows["lanes"]
        # lanes: the lane-metres over the longest edge (two directions of one lane: 2); the
        # length then carries the lane-metres exactly, so lane-km and area are exact for
        # any mix of parallel and consecutive edges
        lanes = max(1, round(float(lane_m.sum()) / float(rows["length_m"].max())))
        length = float(lane_m.sum()) / lanes
        iri0 = float((iri.loc[list(ids)] * lane_m).sum() / lane_m.sum())
        sec = pg.Section(name, length, width or lanes * LANE_WIDTH_M, lanes, iri0, rate)
        out.append(StudySection(sec, tuple(ids)))
    names = [s.section.section_id for s in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise _err(src, "sections", f"names repeated: {dup}")
    return tuple(out)


def _window(v, src, where, n: int) -> tuple:
    if not (isinstance(v, list) and len(v) == 2 and all(
            isinstance(y, int) and not isinstance(y, bool) for y in v)) or v[0] > v[1]:
        raise _err(src, where, f"must be [first_year, last_year] with first <= last, got "
                               f"{v!r}")
    if v[1] < 0 or v[0] > n - 1:
        raise _err(src, where, f"{v!r} never opens inside the analysis period, years "
                               f"0..{n - 1} (period_yr = {n}); widen it or drop it")
    return int(v[0]), int(v[1])


def _windows(raw, src, n: int) -> dict:
    """pg.Programme.windows: treatment → window from ``treatments[].window``, and
    (section, treatment) → window from ``sections[].windows``."""
    out = {}
    for i, t in enumerate(raw.get("treatments") or []):
        if "window" in t:
            out[str(t["name"])] = _window(t["window"], src, f"treatments[{i}] "
                                          f"{t['name']!r}.window", n)
    names = {str(t["name"]) for t in raw.get("treatments") or []}
    for i, sec in enumerate(raw.get("sections") or []):
        for name, v in (sec.get("windows") or {}).items():
            where = f"sections[{i}] {sec['name']!r}.windows.{name}"
            if name not in names:
                raise _err(src, where, f"no treatment {name!r} in the catalogue "
                                       f"{sorted(names)}")
            out[(str(sec["name"]), name)] = _window(v, src, where, n)
    return out


def _strategy(text, sid: str, catalogue: dict, src, where, n: int) -> pg.Strategy:
    """"overlay@2 + rebuild@7" (as Strategy.name writes it) → a Strategy."""
    if not isinstance(text, str) or not text.strip():
        raise _err(src, where, f"a strategy is a string such as \"overlay@2\" or "
                               f"\"preventive@0 + overlay@6\", got {text!r}")
    if text.strip() == "do-nothing":
        return pg.Strategy(sid)
    works = []
    for part in text.split("+"):
        name, at, year = part.strip().rpartition("@")
        if not at or name not in catalogue or not year.strip().isdigit():
            raise _err(src, where, f"{part.strip()!r} in {text!r} is not treatment@year "
                                   f"with a treatment of {sorted(catalogue)} and a year "
                                   f"0..{n - 1}")
        if int(year) > n - 1:
            raise _err(src, where, f"{part.strip()!r}: year {int(year)} is outside the "
                                   f"analysis period, years 0..{n - 1}")
        works.append((int(year), catalogue[name]))
    try:
        return pg.Strategy(sid, tuple(works))
    except pg.ProgrammeError as exc:
        raise _err(src, where, f"{text!r}: {exc}") from None


def _strategies(raw, src, catalogue: tuple, n: int) -> dict:
    by_name = {t.name: t for t in catalogue}
    out = {}
    for i, sec in enumerate(raw.get("sections") or []):
        if "strategies" not in sec:
            continue
        where = f"sections[{i}] {sec['name']!r}.strategies"
        given = sec["strategies"]
        if not isinstance(given, list) or not given:
            raise _err(src, where, f"a section with no strategies: got {given!r}; give at "
                                   f"least one (e.g. [\"overlay@2\"]) or leave the key out to "
                                   f"enumerate them from the catalogue")
        out[str(sec["name"])] = tuple(_strategy(t, str(sec["name"]), by_name, src,
                                                f"{where}[{k}]", n)
                                      for k, t in enumerate(given))
    return out


def _routine_by_iri(raw, src) -> tuple:
    r = raw.get("routine_cost")
    if r is None:
        return ()
    if "routine_cost_per_lane_km_yr" in raw:
        raise _err(src, "routine_cost", "give [routine_cost] or routine_cost_per_lane_km_yr, "
                                        "not both")
    iri = [_num(v, src, f"routine_cost.iri_m_per_km[{k}]", low=0)
           for k, v in enumerate(r["iri_m_per_km"])]
    cost = [_num(v, src, f"routine_cost.per_lane_km_yr[{k}]", low=0)
            for k, v in enumerate(r["per_lane_km_yr"])]
    if len(iri) != len(cost) or not iri:
        raise _err(src, "routine_cost", f"iri_m_per_km ({len(iri)} values) and "
                                        f"per_lane_km_yr ({len(cost)}) must have the same, "
                                        f"non-zero length")
    if any(b <= a for a, b in zip(iri, iri[1:])):
        raise _err(src, "routine_cost.iri_m_per_km", f"must rise strictly, got {iri!r}")
    return tuple(iri), tuple(cost)


def routine_cost(st: ProgrammeStudy):
    """The programme's routine cost [currency/(lane km yr)]: flat, or linear in IRI between
    the study's points and flat beyond them."""
    if not st.routine_by_iri:
        return st.routine_cost_per_lane_km_yr
    xs, ys = (np.asarray(v, float) for v in st.routine_by_iri)
    return lambda iri: float(np.interp(iri, xs, ys))


def _check_programme(st: ProgrammeStudy) -> None:
    """Build the programme with a zero road-user cost and solve it without the BCR rule:
    windows, given strategies and targets are checked before any run.  A target no
    programme can meet even then fails here, naming the year."""
    p = programme_of(st, None)
    for x in st.sections:
        sid = x.section.section_id
        try:
            if sid in st.strategies:
                for strat in st.strategies[sid]:
                    pg.iri_path(x.section, strat, st.period_yr)
            else:
                pg.enumerate_strategies(x.section, p.catalogue, p.period_yr,
                                        p.windows_for(sid), p.max_works)
        except pg.ProgrammeError as exc:
            raise _err(st.source, f"section {sid!r}", str(exc)) from None
    if st.max_poor_share is not None:
        try:
            pg.check_targets(p, min_bcr=0.0)
        except pg.ProgrammeError as exc:
            raise _err(st.source, "max_poor_share", f"{exc} (max_poor_share = "
                                                    f"{st.max_poor_share!r}; raise the "
                                                    f"budgets or relax the target)") from None


def _budgets(raw, src, n: int) -> dict:
    every = raw.get("budget_per_yr")
    out = {} if every is None else {
        t: _num(every, src, "budget_per_yr", low=0) for t in range(n)}
    given = raw.get("budgets") or {}
    if not isinstance(given, dict):
        raise _err(src, "budgets", f"must be a table of year = amount, got {given!r}")
    for key, amount in given.items():
        try:
            year = int(key)
        except ValueError:
            year = None
        if year is None or not 0 <= year < n:
            raise _err(src, f"budgets.{key}", f"year {key!r} is outside the analysis period, "
                                              f"years 0..{n - 1} (period_yr = {n})")
        out[year] = _num(amount, src, f"budgets.{key}", low=0)
    if not out:
        raise _err(src, "budget_per_yr", "give budget_per_yr or [budgets] (year = amount)")
    return out


def _unit(raw, src) -> ruc.UnitCosts:
    m = raw.get("money") or {}  # its keys and types checked by the schema
    unit = ruc.UnitCosts()
    scale = _num(m.get("value_of_time_scale", 1.0), src, "money.value_of_time_scale", low=0)
    fuel = _num(m.get("fuel_price_per_l", unit.fuel_price_per_l), src,
                "money.fuel_price_per_l", low=0)
    return scale_vot(dataclasses.replace(unit, currency=str(m.get("currency", unit.currency)),
                                         fuel_price_per_l=fuel), scale)


def scale_vot(unit: ruc.UnitCosts, factor: float) -> ruc.UnitCosts:
    """``unit`` with every class's value of time × ``factor``."""
    return dataclasses.replace(unit, **{
        c: dataclasses.replace(unit.of(c), value_of_time_per_vehicle_h=factor
                               * unit.of(c).value_of_time_per_vehicle_h) for c in ruc.CLASSES})


def load(path, set_values=()) -> ProgrammeStudy:
    """Read and check a study file (``set_values``: (dotted key, value) pairs of the study
    file, e.g. ("period_yr", 5) or ("set.sumo.end_s", 600)); nothing runs."""
    src = Path(path)
    raw = scn.read_toml(src, "programme study")
    for key, value in set_values:
        scn._apply_set(raw, key, value, src)
    schema.PROGRAMME.validate(raw, src, ProgrammeStudyError)  # every key and type
    if "base" not in raw:
        raise _err(src, "base", "needs base = the scenario of today's network")
    base = (src.parent / raw["base"]).resolve()
    from ..scenario.sweep import _flatten
    base_set = tuple(_flatten(raw.get("set") or {}))
    s = scn.load(base, base_set)
    edges, iri = scenario_iri(s)
    n = _int(raw.get("period_yr", 10), src, "period_yr", 1)
    det = raw.get("deterioration") or {}
    rate = _num(det.get("rate_per_yr", FLEXIBLE_RATE_PER_YR), src,
                "deterioration.rate_per_yr", low=0)
    rate_source = ("given in the study file" if "rate_per_yr" in det else
                   "LTPP flexible-pavement fit, m0 (docs/deterioration.md)")
    sections = _sections(_section_specs(raw, src), src, edges, iri, rate)
    checks = raw.get("check_years", [0, n // 2])
    if not isinstance(checks, list) or len(checks) < 2 or any(
            isinstance(y, bool) or not isinstance(y, int) or not 0 <= y < n for y in checks):
        raise _err(src, "check_years", f"needs at least two years within 0..{n - 1}, got "
                                       f"{checks!r}")
    target = raw.get("max_poor_share")
    if target is not None:
        target = _num(target, src, "max_poor_share", low=0, high=1)
    try:
        levels = ruc.check_levels(raw.get("levels", cr.DEFAULT_LEVELS))
        seeds = cr._check_seeds(raw.get("seeds", [1, 2]))
    except ValueError as exc:
        raise _err(src, "levels/seeds", str(exc)) from None
    names = {x.section.section_id for x in sections}
    conflicts = tuple(tuple(p) for p in raw.get("conflicts", []))
    for p in conflicts:
        if len(p) != 2 or not set(p) <= names:
            raise _err(src, "conflicts", f"{list(p)!r} must be two section names of "
                                         f"{sorted(names)}")
    catalogue = _treatments(raw, src)
    st = ProgrammeStudy(
        str(raw.get("name", src.stem)), src, base, base_set, seeds, levels, sections,
        catalogue, n,
        _num(raw.get("discount_rate", 0.06), src, "discount_rate", low=-0.5, strict=True,
             high=0.5),
        _num(raw.get("traffic_growth_per_yr", 0.0), src, "traffic_growth_per_yr", low=-0.5,
             strict=True, high=0.5),
        _flag(raw.get("carry_over", True), src, "carry_over"), _budgets(raw, src, n), target,
        _num(raw.get("min_bcr", 1.0), src, "min_bcr", low=0),
        _int(raw.get("max_works", 1), src, "max_works", 1), tuple(sorted(set(checks))),
        _num(raw.get("periods_per_year", 500.0), src, "periods_per_year", low=0, strict=True,
             why="how many simulated periods a year has (500 for a peak hour on 2 x 250 days)"),
        _num(raw.get("routine_cost_per_lane_km_yr", 0.0), src, "routine_cost_per_lane_km_yr",
             low=0),
        rate, rate_source, _unit(raw, src), {str(k): float(v) for k, v in iri.items()},
        conflicts, _windows(raw, src, n), _strategies(raw, src, catalogue, n),
        _routine_by_iri(raw, src))
    _check_programme(st)
    return st


# -- the programme -----------------------------------------------------------------------

def programme_of(st: ProgrammeStudy, curves: ruc.Curves | None,
                 unit: ruc.UnitCosts | None = None, discount_rate: float | None = None,
                 cost_factor: float = 1.0, memo: dict | None = None) -> pg.Programme:
    """The solver's programme; the sensitivity passes other money values here.  Without
    ``curves`` the road-user cost is zero (the checks before any run).  ``memo`` shares the
    road-user costs between programmes of the same curves and unit costs."""
    unit = unit or st.unit
    catalogue = tuple(dataclasses.replace(t, unit_cost_per_m2=t.unit_cost_per_m2 * cost_factor)
                      for t in st.catalogue)
    edges = {x.section.section_id: list(x.edges) for x in st.sections}
    road_user = _memo(ruc.programme_cost(curves, unit, edges, st.periods_per_year),
                      {} if memo is None else memo) if curves is not None else _no_cost
    return pg.Programme(
        tuple(x.section for x in st.sections), catalogue, st.period_yr,
        st.discount_rate if discount_rate is None else discount_rate,
        budget_by_yr=st.budget_by_yr, carry_over=st.carry_over,
        traffic_growth_per_yr=st.traffic_growth_per_yr,
        routine_cost_per_lane_km_yr=routine_cost(st),
        max_poor_share=st.max_poor_share, conflicts=st.conflicts,
        road_user_cost=road_user, max_works=st.max_works, windows=st.windows,
        strategies=st.strategies or None)


def _no_cost(section, year: int, iri_m_per_km: float) -> float:
    return 0.0


def _memo(road_user_cost, seen: dict):
    """``road_user_cost`` remembered by (section, IRI) in ``seen``: the curves' cost doesn't
    depend on the year (the programme applies traffic growth), and strategies share most
    IRI values, so the appraisal would otherwise cost the same state thousands of times."""

    def cached(section, year: int, iri_m_per_km: float) -> float:
        key = (section.section_id, float(iri_m_per_km))
        if key not in seen:
            seen[key] = road_user_cost(section, year, iri_m_per_km)
        return seen[key]

    return cached


def solve(st: ProgrammeStudy, programme: pg.Programme) -> pg.ProgrammeResult:
    try:
        return pg.solve(programme, min_bcr=st.min_bcr)
    except pg.ProgrammeError as exc:
        raise _err(st.source, "max_poor_share" if "target" in str(exc) else "programme",
                   f"{exc} (max_poor_share = {st.max_poor_share!r}; raise the budgets or "
                   f"relax the target)") from None


def state_in_year(st: ProgrammeStudy, result: pg.ProgrammeResult, year: int) -> dict:
    """The network's IRI in ``year`` under the programme (after that year's works): a
    section's edges at the section's IRI, other edges grown from today's."""
    grow = math.exp(st.rate_per_yr * year)
    state = {e: round(min(v * grow, ruc.IRI_MAX_M_PER_KM), 4) for e, v in st.iri_today.items()}
    for x, r in zip(st.sections, result.sections):
        state.update({e: round(float(r.iri_by_yr[year]), 4) for e in x.edges})
    return state


def fixed_npv(programme: pg.Programme, chosen: dict) -> float:
    """The NPV of given strategies ({section: Strategy}) under ``programme``'s money, the
    treatments matched by name (so a cost change reaches them)."""
    return sum(float(a.npv[-1]) for a in _fixed(programme, chosen))


def fixed_bcrs(programme: pg.Programme, chosen: dict) -> dict:
    """The BCR of each given strategy with works under ``programme``'s money."""
    return {a.section.section_id: float(a.bcr[-1]) for a in _fixed(programme, chosen)
            if len(a.strategies) > 1}


def _fixed(programme: pg.Programme, chosen: dict) -> list:
    by_name = {t.name: t for t in programme.catalogue}
    out = []
    for s in programme.sections:
        works = tuple((y, by_name[t.name]) for y, t in chosen[s.section_id].works)
        out.append(pg.appraise(programme, s, [pg.Strategy(s.section_id, works)]))
    return out


def within_budgets(programme: pg.Programme, chosen: dict) -> bool:
    """Whether the given strategies' works fit ``programme``'s yearly budgets (with its
    carry-over): a cost rise can make the chosen programme unaffordable."""
    by_name = {t.name: t for t in programme.catalogue}
    spend = [0.0] * programme.period_yr
    for s in programme.sections:
        for y, t in chosen[s.section_id].works:
            spend[y] += s.cost_of(by_name[t.name])
    carry = 0.0
    for t, amount in enumerate(spend):
        available = programme.budget_by_yr.get(t, 0.0) + carry
        if amount > available * (1 + 1e-9) + 1e-6:
            return False
        carry = available - amount if programme.carry_over else 0.0
    return True


def sensitivity(st: ProgrammeStudy, curves: ruc.Curves, base: pg.ProgrammeResult,
                memo: dict | None = None) -> pd.DataFrame:
    """Value of time, discount rate and works costs ±20 %, re-solved from the same curves
    (no new runs): the chosen programme's NPV, whether it still fits the budgets and keeps
    BCR >= min_bcr, the optimum's NPV and which sections' strategies change.

    The optimum is solved under the same rules as the base (budgets, targets, min_bcr), so
    it is at least the chosen programme's NPV wherever the chosen programme still keeps
    them; where it doesn't, ``chosen_within_budgets`` or ``chosen_meets_min_bcr`` says so.
    """
    chosen = base.strategy_by_section
    # road-user costs don't change with the discount rate or the works costs
    shared = {} if memo is None else memo
    rows = []
    for param in ("value_of_time", "discount_rate", "works_costs"):
        for sign in (-1, 1):
            f = 1.0 + sign * SENSITIVITY_STEP
            kw = {"value_of_time": {"unit": scale_vot(st.unit, f), "memo": {}},
                  "discount_rate": {"discount_rate": st.discount_rate * f, "memo": shared},
                  "works_costs": {"cost_factor": f, "memo": shared}}[param]
            p = programme_of(st, curves, **kw)
            try:
                new = pg.solve(p, min_bcr=st.min_bcr)
                alt = new.strategy_by_section
                changed = {k: alt[k].name for k in alt if alt[k].name != chosen[k].name}
                opt = new.npv
            except pg.ProgrammeError as exc:
                changed, opt = {"(no feasible programme)": str(exc)}, math.nan
            bcrs = fixed_bcrs(p, chosen)
            rows.append({"parameter": param, "change_percent": 100 * sign * SENSITIVITY_STEP,
                         "npv_chosen_programme": fixed_npv(p, chosen),
                         "chosen_within_budgets": within_budgets(p, chosen),
                         "chosen_meets_min_bcr": all(b >= st.min_bcr for b in bcrs.values()),
                         "npv_optimal": opt, "optimum_changes": bool(changed),
                         "new_strategies": "; ".join(f"{k}: {v}" for k, v in changed.items())})
    return pd.DataFrame(rows)


#: the widest change the switch-point search looks at, and its bisection steps (the point
#: is found to 50 % / 2**7, under half a per cent)
SWITCH_RANGE = 0.50
SWITCH_STEPS = 7


def switch_points(st: ProgrammeStudy, curves: ruc.Curves, base: pg.ProgrammeResult,
                  memo: dict | None = None) -> pd.DataFrame:
    """Where a change of each sensitivity parameter first alters the optimal programme:
    per parameter and direction, the smallest change up to ±``SWITCH_RANGE`` at which the
    optimum's strategies differ, found by bisection (it assumes one switch in the range;
    "none" where the optimum at the range's end is the same programme), and the strategies
    just past it."""
    chosen = {k: v.name for k, v in base.strategy_by_section.items()}
    shared = {} if memo is None else memo

    def optimum(param: str, f: float) -> dict | None:
        kw = {"value_of_time": {"unit": scale_vot(st.unit, f), "memo": {}},
              "discount_rate": {"discount_rate": st.discount_rate * f, "memo": shared},
              "works_costs": {"cost_factor": f, "memo": shared}}[param]
        try:
            r = pg.solve(programme_of(st, curves, **kw), min_bcr=st.min_bcr)
        except pg.ProgrammeError:
            return None
        return {k: v.name for k, v in r.strategy_by_section.items()}

    rows = []
    for param in ("value_of_time", "discount_rate", "works_costs"):
        for sign in (-1, 1):
            far = optimum(param, 1 + sign * SWITCH_RANGE)
            row = {"parameter": param, "direction": "down" if sign < 0 else "up",
                   "switch_percent": math.nan, "new_strategies": ""}
            if far != chosen:
                lo, hi, past = 0.0, SWITCH_RANGE, far
                for _ in range(SWITCH_STEPS):
                    mid = (lo + hi) / 2
                    got = optimum(param, 1 + sign * mid)
                    if got == chosen:
                        lo = mid
                    else:
                        hi, past = mid, got
                row["switch_percent"] = 100 * sign * hi
                row["new_strategies"] = ("(no feasible programme)" if past is None else
                                         "; ".join(f"{k}: {v}" for k, v in past.items()
                                                   if v != chosen[k]))
            rows.append(row)
    return pd.DataFrame(rows)


# -- running -----------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class StudyRun:
    """A programme study's result (its report is in ``out_dir``)."""

    study: ProgrammeStudy  #: the study file, as read
    #: the chosen programme: per section its strategy, costs and benefits (present values in
    #: the study's currency), NPV, BCR [-], EIRR [1/year], and the budgets used per year
    result: pg.ProgrammeResult
    curves: ruc.Curves  #: road-user cost per edge and class as a function of IRI [m/km]
    checks: tuple  #: the curves' prediction against direct runs, per network state
    #: per state against today: simulated and predicted change of road-user cost
    changes: pd.DataFrame
    #: the programme's NPV under changed inputs (discount rate, value of time, growth...)
    sensitivity: pd.DataFrame
    #: per parameter and direction, the change [%] at which the optimum first changes
    switches: pd.DataFrame
    #: per section: the tested strategy's PV benefit with its 95 % interval from a
    #: bootstrap over the seeds [currency], and whether it can be told from zero
    benefits: pd.DataFrame
    runs: dict  #: simulation runs made and resumed, per batch [-]
    out_dir: Path  #: the study folder: levels/, states/, the report
    files: tuple  #: the report's files
    wall_s: float  #: wall time of the whole study [s]


def run(path, out=None, set_values=(), jobs=None, progress: bool = False) -> StudyRun:
    """The whole study into ``out`` (default out/NAME); see the module docstring.
    ``progress`` shows the level and check batches' progress bars."""
    t0 = time.perf_counter()
    st = load(path, set_values)
    out = Path(out) if out is not None else Path("out") / st.name
    lv, curves = cr.run_levels(st.base, out / "levels", st.levels, st.seeds, st.base_set,
                               jobs=jobs, progress=progress)
    memo = {}  # road-user cost by (section, IRI), shared with the sensitivity
    result = solve(st, programme_of(st, curves, memo=memo))
    states = {"today": dict(st.iri_today),
              **{f"year{y}": state_in_year(st, result, y) for y in st.check_years}}
    sv, tables = cr.run_states(st.base, out / "states", states, st.seeds, st.base_set,
                               jobs=jobs, progress=progress)
    full = cr.full_states(st.base, states)
    checks = cr.check(curves, tables, full, st.unit)
    changes = cr.changes_table(checks, "today")
    sens = sensitivity(st, curves, result, memo)
    switches = switch_points(st, curves, result, memo)
    sums = bb.section_sums(cr.level_tables(lv),
                           {x.section.section_id: x.edges for x in st.sections})
    benefits = bb.intervals(result, sums, st.unit, st.discount_rate,
                            st.traffic_growth_per_yr, st.periods_per_year)
    runs = {"levels_ran": lv.ran, "levels_resumed": lv.skipped, "states_ran": sv.ran,
            "states_resumed": sv.skipped}
    from . import programme_report
    partial = StudyRun(st, result, curves, checks, changes, sens, switches, benefits, runs,
                       out, (), 0.0)
    files = programme_report.write_all(partial, time.perf_counter() - t0)
    return dataclasses.replace(partial, files=files, wall_s=time.perf_counter() - t0)


__all__ = ["FLEXIBLE_RATE_PER_YR", "LANE_WIDTH_M", "ProgrammeStudy", "ProgrammeStudyError",
           "StudyRun", "StudySection", "fixed_npv", "load", "programme_of", "run", "scale_vot",
           "sensitivity", "solve", "state_in_year", "switch_points", "within_budgets"]
