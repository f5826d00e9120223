"""A multi-year road works programme, chosen exactly by a mixed-integer programme.

:mod:`sumo_mobility.studies.prioritize` picks single treatments for one budget.  A road agency
plans differently: every section has several *strategies* over an analysis period
(do nothing, resurface in year 2, reconstruct in year 6, …), the money comes in yearly
budgets, some sections can't be closed in the same year, and the network must stay in
a stated condition.  Those choices interact through the budgets and targets, so they
are made together: one binary x[s,k] per section s and strategy k, and
``scipy.optimize.milp`` (HiGHS) maximises the programme's NPV

    max  Σ NPV[s,k]·x[s,k]
    s.t. Σ_k x[s,k] = 1                                  every section s
         Σ cost[s,k,t]·x[s,k] + c[t] − c[t−1] ≤ B[t]      every year t (c = carry-over ≥ 0)
         Σ poorkm[s,k,t]·x[s,k] ≤ P[t]·lane-km            every year t with a target
         Σ_k w[a,k,t]·x[a,k] + Σ_k w[b,k,t]·x[b,k] ≤ 1    every conflicting pair, every year

with strategies whose BCR versus do-nothing is below ``min_bcr`` left out.  The
solution is exact to HiGHS's gap, which the result reports: works that fit a budget
exactly are all funded, and targets hold in every year or the error names the year.

Condition: IRI(t) = IRI₀·exp(rate·(t − t₀)) from the last works (t₀, IRI after) or from
today; year t's IRI is the value at the start of the year, after that year's works.
Benefits are road-user cost savings against do-nothing from a function of (section,
year, IRI); this part ships a linear placeholder (:func:`placeholder_road_user_cost`),
the simulation-based curves come later.  Years are 0 … period_yr − 1 throughout.
See docs/programme.md.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Callable, Mapping, Sequence

import numpy as np
import pandas as pd
from scipy import sparse
from scipy.optimize import Bounds, LinearConstraint, milp

from ..errors import SumoMobilityError
from . import economics as eco

#: FHWA's IRI bands for pavement condition (23 CFR 490.313, the national performance
#: measures): good below 95 in/mi, poor above 170 in/mi, fair between; 1 in/mi = 1/63.36
#: m/km.  The bands are as the issue and FHWA's guidance state them; the CFR text itself
#: could not be checked here.
GOOD_BELOW_M_PER_KM = 95 / 63.36   # 1.4994 m/km, shown as 1.50
POOR_ABOVE_M_PER_KM = 170 / 63.36  # 2.6831 m/km, shown as 2.68

#: The placeholder road-user cost, ``vkm·(A + B·IRI)``: A [currency/veh-km] and
#: B [currency/veh-km per m/km].  NOT from any source: round numbers of a plausible order
#: (B/A ≈ 3 % per m/km) for synthetic instances and the bench only.  Real studies pass their
#: own ``road_user_cost`` (part (b) derives it from the simulation).
PLACEHOLDER_RUC_PER_VEH_KM = 0.30
PLACEHOLDER_RUC_PER_VEH_KM_PER_IRI = 0.01

#: HiGHS wall-time cap [s] unless the caller sets one; a capped run reports its gap.
DEFAULT_TIME_LIMIT_S = 60.0


class ProgrammeError(SumoMobilityError, ValueError):
    """Bad programme input, or targets no programme can meet; the message names the entry."""


def _number(owner: str, name: str, value, *, low=None, strict=False, integer=False) -> float:
    ok = isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, bool)
    ok = ok and math.isfinite(value) and (not integer or float(value).is_integer())
    if ok and low is not None:
        ok = value > low if strict else value >= low
    if not ok:
        kind = "an integer" if integer else "a finite number"
        bound = "" if low is None else f" {'>' if strict else '>='} {low:g}"
        raise ProgrammeError(f"{owner}.{name} must be {kind}{bound}, got {value!r}")
    return int(value) if integer else float(value)


@dataclass(frozen=True)
class Treatment:
    """A catalogue entry; on a section it costs area × unit cost and sets the IRI.

    name : the treatment's name (unique in a catalogue)
    unit_cost_per_m2 : cost per m² of carriageway [currency/m²]
    iri_after_m_per_km : the IRI just after the works [m/km]
    service_life_yr : the life the residual value is written off over [yr]
    """

    name: str
    unit_cost_per_m2: float
    iri_after_m_per_km: float
    service_life_yr: float

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ProgrammeError(f"Treatment.name must be a non-empty string, got {self.name!r}")
        who = f"Treatment({self.name!r})"
        _number(who, "unit_cost_per_m2", self.unit_cost_per_m2, low=0, strict=True)
        _number(who, "iri_after_m_per_km", self.iri_after_m_per_km, low=0, strict=True)
        _number(who, "service_life_yr", self.service_life_yr, low=0, strict=True)


@dataclass(frozen=True)
class Section:
    """A homogeneous road section.

    section_id : its id (unique in a programme)
    length_m : length [m]
    width_m : carriageway width [m]; area = length × width [m²] prices the works
    lanes : number of lanes [-]; lane-km weigh the condition shares
    iri_m_per_km : IRI at the start of year 0 [m/km]
    iri_rate_per_yr : r in IRI(t) = IRI₀·exp(r·t) after each reset [1/yr]; a fitted rate
        (``sumo_mobility.maintenance.deterioration``) is passed in as this number
    aadt_veh_per_day : annual average daily traffic in year 0 [veh/day]; only the
        placeholder road-user cost uses it
    """

    section_id: str
    length_m: float
    width_m: float
    lanes: int
    iri_m_per_km: float
    iri_rate_per_yr: float
    aadt_veh_per_day: float = 0.0

    def __post_init__(self):
        if not isinstance(self.section_id, str) or not self.section_id:
            raise ProgrammeError(
                f"Section.section_id must be a non-empty string, got {self.section_id!r}")
        who = f"Section({self.section_id!r})"
        _number(who, "length_m", self.length_m, low=0, strict=True)
        _number(who, "width_m", self.width_m, low=0, strict=True)
        _number(who, "lanes", self.lanes, low=1, integer=True)
        _number(who, "iri_m_per_km", self.iri_m_per_km, low=0, strict=True)
        _number(who, "iri_rate_per_yr", self.iri_rate_per_yr, low=0)
        _number(who, "aadt_veh_per_day", self.aadt_veh_per_day, low=0)

    @property
    def area_m2(self) -> float:
        return self.length_m * self.width_m

    @property
    def lane_km(self) -> float:
        return self.length_m / 1000.0 * self.lanes

    def cost_of(self, treatment: Treatment) -> float:
        """What ``treatment`` costs on this section [currency]."""
        return self.area_m2 * treatment.unit_cost_per_m2


@dataclass(frozen=True)
class Strategy:
    """What one section gets over the period: works as (year, treatment), in year order.

    section_id : the section
    works : ((year, Treatment), …); empty is do-nothing.  At most one works per year.
    """

    section_id: str
    works: tuple = ()

    def __post_init__(self):
        works = tuple((w[0], w[1]) for w in self.works)
        for y, t in works:
            if isinstance(y, bool) or not isinstance(y, (int, np.integer)) or y < 0:
                raise ProgrammeError(f"Strategy({self.section_id!r}).works: the year must be "
                                     f"an integer >= 0, got {y!r}")
            if not isinstance(t, Treatment):
                raise ProgrammeError(f"Strategy({self.section_id!r}).works: year {y} needs a "
                                     f"Treatment, got {t!r}")
        works = tuple(sorted(works, key=lambda w: w[0]))
        years = [y for y, _ in works]
        if len(set(years)) != len(years):
            raise ProgrammeError(f"Strategy({self.section_id!r}).works has two works in one "
                                 f"year: {years}")
        object.__setattr__(self, "works", tuple((int(y), t) for y, t in works))

    @property
    def is_do_nothing(self) -> bool:
        return not self.works

    @property
    def name(self) -> str:
        if not self.works:
            return "do-nothing"
        return " + ".join(f"{t.name}@{y}" for y, t in self.works)


def placeholder_road_user_cost(section: Section, year: int, iri_m_per_km: float) -> float:
    """PLACEHOLDER road-user cost of a section in a year at base-year traffic [currency/yr].

    vkm × (A + B·IRI), vkm = AADT × 365 × length [km]; A and B are
    ``PLACEHOLDER_RUC_PER_VEH_KM`` and ``…_PER_IRI``, which come from no source.  For
    synthetic instances and benches only; the programme applies the traffic growth.
    """
    vkm = section.aadt_veh_per_day * 365.0 * section.length_m / 1000.0
    return vkm * (PLACEHOLDER_RUC_PER_VEH_KM + PLACEHOLDER_RUC_PER_VEH_KM_PER_IRI * iri_m_per_km)


def _window(value, where: str, period_yr: int) -> tuple[int, int]:
    ok = isinstance(value, (tuple, list)) and len(value) == 2 and all(
        isinstance(v, (int, np.integer)) and not isinstance(v, bool) for v in value)
    if not ok or value[0] > value[1]:
        raise ProgrammeError(f"{where} must be (first_year, last_year) with first <= last, "
                             f"got {value!r}")
    if value[1] < 0 or value[0] > period_yr - 1:
        raise ProgrammeError(f"{where}, {tuple(value)!r}, never opens inside the analysis "
                             f"period, years 0..{period_yr - 1}")
    return int(value[0]), int(value[1])


def iri_path(section: Section, strategy: Strategy, period_yr: int) -> np.ndarray:
    """The IRI at the start of each year, after that year's works [m/km].

    A works that would leave the section rougher than it is that year is an error naming
    the section, treatment and year; :func:`enumerate_strategies` never generates one.
    """
    iri = np.empty(period_yr)
    base, t0, due = section.iri_m_per_km, 0, dict(strategy.works)
    for t in range(period_yr):
        if t in due:
            before = base * math.exp(section.iri_rate_per_yr * (t - t0))
            after = due[t].iri_after_m_per_km
            if after > before:
                raise ProgrammeError(
                    f"section {section.section_id!r}, strategy {strategy.name!r}: treatment "
                    f"{due[t].name!r} in year {t} leaves IRI {after:g} m/km, rougher than the "
                    f"{before:.3f} m/km the section has then (enumeration skips such works)")
            base, t0 = after, t
        iri[t] = base * math.exp(section.iri_rate_per_yr * (t - t0))
    return iri


def enumerate_strategies(section: Section, catalogue: Sequence[Treatment], period_yr: int,
                         windows: Mapping[str, tuple[int, int]] | None = None,
                         max_works: int = 1) -> tuple[list[Strategy], int]:
    """Do-nothing and every sequence of up to ``max_works`` works in distinct years.

    windows : treatment name → (first_year, last_year), inclusive; a treatment without one
        may go in any year.  A window that never opens inside the period is an error.
    Returns the strategies and how many (treatment, year) options were skipped because the
    treatment would leave the section rougher than it is that year: that is never worth
    paying for, but with a window spanning years it is often true early and false later,
    so it is not an error here (an explicitly given strategy doing it is).
    """
    windows = dict(windows or {})
    names = {t.name for t in catalogue}
    open_years = {}
    for t in catalogue:
        where = f"section {section.section_id!r}: the window of treatment {t.name!r}"
        lo, hi = _window(windows[t.name], where, period_yr) if t.name in windows \
            else (0, period_yr - 1)
        open_years[t.name] = range(max(lo, 0), min(hi, period_yr - 1) + 1)
    unknown = sorted(set(windows) - names)
    if unknown:
        raise ProgrammeError(f"section {section.section_id!r}: windows name treatments not in "
                             f"the catalogue: {unknown}")
    out, skipped = [Strategy(section.section_id)], 0
    rate = section.iri_rate_per_yr

    def extend(prefix: tuple, first: int, base: float, t0: int) -> None:
        nonlocal skipped
        for tr in catalogue:
            for y in open_years[tr.name]:
                if y < first:
                    continue
                if tr.iri_after_m_per_km > base * math.exp(rate * (y - t0)):
                    skipped += 1
                    continue
                works = prefix + ((y, tr),)
                out.append(Strategy(section.section_id, works))
                if len(works) < max_works:
                    extend(works, y + 1, tr.iri_after_m_per_km, y)

    extend((), 0, section.iri_m_per_km, 0)
    return out, skipped


@dataclass(frozen=True)
class Programme:
    """Everything the solver needs.  Years are 0 … period_yr − 1; money in constant prices.

    sections : the sections (ids unique)
    catalogue : the treatments (names unique)
    period_yr : analysis period [yr]
    discount_rate : fraction per year (0.06 = 6 %)
    budget_by_yr : year → capital budget [currency]; a year not listed gets nothing (it can
        spend carried-over money); None = no budget constraint at all
    carry_over : unspent budget rolls into the next year (no interest)
    traffic_growth_per_yr : fraction per year; year t's road-user cost is the function's
        value × (1 + g)^t (set 0 if your function already grows traffic)
    routine_cost_per_lane_km_yr : routine maintenance [currency/(lane-km·yr)], a number or a
        function of the year's IRI [m/km]
    max_poor_share : most of the lane-km allowed above ``POOR_ABOVE_M_PER_KM`` [fraction],
        one number for every year or year → fraction; None = no target
    conflicts : pairs of section ids that can't both get works in the same year
    road_user_cost : (section, year, IRI [m/km]) → cost to road users [currency/yr] at
        base-year traffic; defaults to the PLACEHOLDER
    windows : treatment name, or (section id, treatment name), → (first_year, last_year) in
        which the enumeration may place it; the per-section entry wins
    strategies : section id → its strategies, instead of enumerating them (do-nothing is
        added if missing); sections not listed are enumerated
    max_works : most works per enumerated strategy
    """

    sections: tuple
    catalogue: tuple
    period_yr: int
    discount_rate: float
    budget_by_yr: Mapping[int, float] | None = None
    carry_over: bool = False
    traffic_growth_per_yr: float = 0.0
    routine_cost_per_lane_km_yr: float | Callable[[float], float] = 0.0
    max_poor_share: float | Mapping[int, float] | None = None
    conflicts: tuple = ()
    road_user_cost: Callable[[Section, int, float], float] = placeholder_road_user_cost
    windows: Mapping = field(default_factory=dict)
    strategies: Mapping[str, Sequence[Strategy]] | None = None
    max_works: int = 1

    def __post_init__(self):
        set_ = lambda name, value: object.__setattr__(self, name, value)  # noqa: E731
        set_("sections", tuple(self.sections))
        set_("catalogue", tuple(self.catalogue))
        n = _number("Programme", "period_yr", self.period_yr, low=1, integer=True)
        _number("Programme", "discount_rate", self.discount_rate, low=-1, strict=True)
        _number("Programme", "traffic_growth_per_yr", self.traffic_growth_per_yr, low=-1,
                strict=True)
        _number("Programme", "max_works", self.max_works, low=1, integer=True)
        self._check_entries()
        set_("budget_by_yr", self._budgets(n))
        set_("max_poor_share", self._targets(n))
        set_("conflicts", self._conflicts())
        set_("windows", self._windows(n))
        set_("strategies", self._strategies())
        if not callable(self.road_user_cost):
            raise ProgrammeError(f"Programme.road_user_cost must be callable, "
                                 f"got {self.road_user_cost!r}")
        r = self.routine_cost_per_lane_km_yr
        if not callable(r):
            _number("Programme", "routine_cost_per_lane_km_yr", r, low=0)

    def _check_entries(self) -> None:
        if not self.sections:
            raise ProgrammeError("Programme.sections is empty")
        for kind, items, key, klass in (("sections", self.sections, "section_id", Section),
                                        ("catalogue", self.catalogue, "name", Treatment)):
            bad = [x for x in items if not isinstance(x, klass)]
            if bad:
                raise ProgrammeError(f"Programme.{kind} must hold {klass.__name__}s, "
                                     f"got {bad[0]!r}")
            ids = [getattr(x, key) for x in items]
            dup = sorted({i for i in ids if ids.count(i) > 1})
            if dup:
                raise ProgrammeError(f"Programme.{kind}: {key} repeated: {dup}")

    def _budgets(self, n: int):
        if self.budget_by_yr is None:
            return None
        out = {}
        for year, amount in dict(self.budget_by_yr).items():
            if isinstance(year, bool) or not isinstance(year, (int, np.integer)) \
                    or not 0 <= year < n:
                raise ProgrammeError(f"Programme.budget_by_yr: year {year!r} is outside the "
                                     f"analysis period, years 0..{n - 1} (period_yr={n})")
            out[int(year)] = _number("Programme", f"budget_by_yr[{year}]", amount, low=0)
        return MappingProxyType(out)

    def _targets(self, n: int):
        p = self.max_poor_share
        if p is None:
            return None
        items = p.items() if isinstance(p, Mapping) else ((y, p) for y in range(n))
        out = {}
        for year, share in items:
            if isinstance(year, bool) or not isinstance(year, (int, np.integer)) \
                    or not 0 <= year < n:
                raise ProgrammeError(f"Programme.max_poor_share: year {year!r} is outside the "
                                     f"analysis period, years 0..{n - 1}")
            share = _number("Programme", f"max_poor_share[{year}]", share, low=0)
            if share > 1:
                raise ProgrammeError(f"Programme.max_poor_share[{year}] is a fraction of the "
                                     f"lane-km, 0..1, got {share!r}")
            out[int(year)] = share
        return MappingProxyType(out)

    def _conflicts(self) -> tuple:
        ids = {s.section_id for s in self.sections}
        out = []
        for pair in self.conflicts:
            if not (isinstance(pair, (tuple, list)) and len(pair) == 2):
                raise ProgrammeError(f"Programme.conflicts: each entry is a pair of section "
                                     f"ids, got {pair!r}")
            a, b = pair
            for x in (a, b):
                if x not in ids:
                    raise ProgrammeError(f"Programme.conflicts: {tuple(pair)!r} names section "
                                         f"{x!r}, which is not in the programme")
            if a == b:
                raise ProgrammeError(f"Programme.conflicts: {tuple(pair)!r} pairs a section "
                                     f"with itself")
            out.append((a, b))
        return tuple(dict.fromkeys(tuple(sorted(p)) for p in out))

    def _windows(self, n: int):
        ids, names = {s.section_id for s in self.sections}, {t.name for t in self.catalogue}
        out = {}
        for key, value in dict(self.windows).items():
            sid, name = key if isinstance(key, tuple) else (None, key)
            if name not in names:
                raise ProgrammeError(f"Programme.windows[{key!r}]: treatment {name!r} is not "
                                     f"in the catalogue")
            if sid is not None and sid not in ids:
                raise ProgrammeError(f"Programme.windows[{key!r}]: section {sid!r} is not in "
                                     f"the programme")
            who = f"the window of treatment {name!r}" + (f" for section {sid!r}" if sid else
                                                         " (every section)")
            out[key] = _window(value, f"Programme.windows[{key!r}]: {who}", n)
        return MappingProxyType(out)

    def _strategies(self):
        if self.strategies is None:
            return None
        ids = {s.section_id for s in self.sections}
        out = {}
        for sid, strategies in dict(self.strategies).items():
            if sid not in ids:
                raise ProgrammeError(f"Programme.strategies[{sid!r}]: no such section")
            strategies = tuple(strategies)
            if not strategies:
                raise ProgrammeError(f"section {sid!r} has no strategies: "
                                     f"Programme.strategies[{sid!r}] is empty (leave the "
                                     f"section out to enumerate it from the catalogue)")
            for s in strategies:
                if not isinstance(s, Strategy) or s.section_id != sid:
                    raise ProgrammeError(f"Programme.strategies[{sid!r}] holds {s!r}, not a "
                                         f"Strategy of section {sid!r}")
                late = [y for y, _ in s.works if y >= self.period_yr]
                if late:
                    raise ProgrammeError(f"section {sid!r}, strategy {s.name!r}: works in "
                                         f"year {late[0]}, outside the analysis period, years "
                                         f"0..{self.period_yr - 1}")
            if not any(s.is_do_nothing for s in strategies):
                strategies = (Strategy(sid),) + strategies
            out[sid] = strategies
        return MappingProxyType(out)

    def windows_for(self, section_id: str) -> dict:
        """Treatment name → window for one section (its own entries over the global ones)."""
        out = {k: v for k, v in self.windows.items() if not isinstance(k, tuple)}
        out.update({k[1]: v for k, v in self.windows.items()
                    if isinstance(k, tuple) and k[0] == section_id})
        return out

    @property
    def lane_km(self) -> float:
        return sum(s.lane_km for s in self.sections)


@dataclass(frozen=True, eq=False)
class Appraisal:
    """Every strategy of one section, valued against its do-nothing (row 0).

    Arrays are (strategies, years) unless stated; money in constant prices [currency].

    capital : works cost in each year (undiscounted)
    works : True where the strategy has works that year
    iri : IRI at the start of each year, after its works [m/km]
    road_user : road-user cost each year, traffic growth applied
    routine : routine maintenance each year
    residual : (strategies,) straight-line residual value of the last works at the end
    saving : road-user + routine saving against do-nothing each year
    pv_capital, pv_benefit, npv, bcr : (strategies,) at ``discount_rate`` to year 0;
        pv_benefit includes the discounted residual value
    skipped_rougher : enumerated options dropped because they'd roughen the section
    """

    section: Section
    strategies: tuple
    capital: np.ndarray
    works: np.ndarray
    iri: np.ndarray
    road_user: np.ndarray
    routine: np.ndarray
    residual: np.ndarray
    saving: np.ndarray
    pv_capital: np.ndarray
    pv_benefit: np.ndarray
    npv: np.ndarray
    bcr: np.ndarray
    skipped_rougher: int = 0

    def flows(self, k: int) -> np.ndarray:
        """Net flows of strategy k against do-nothing, years 0 … N (N: residual value)."""
        return np.append(self.saving[k] - self.capital[k], self.residual[k])

    def poor_lane_km(self) -> np.ndarray:
        return np.where(self.iri > POOR_ABOVE_M_PER_KM, self.section.lane_km, 0.0)

    def incremental(self) -> tuple[int, list]:
        """Defender–challenger incremental BCR of this section's strategies (PV terms)."""
        return eco.incremental_bcr(self.pv_capital, self.pv_benefit)


def _routine(programme: Programme, section: Section, iri: np.ndarray) -> np.ndarray:
    r = programme.routine_cost_per_lane_km_yr
    per = np.array([float(r(v)) for v in iri]) if callable(r) else np.full(iri.shape, float(r))
    if not np.all(np.isfinite(per)) or np.any(per < 0):
        raise ProgrammeError(f"Programme.routine_cost_per_lane_km_yr gave {per.tolist()!r} for "
                             f"section {section.section_id!r}; it must be finite and >= 0")
    return per * section.lane_km


def _road_user(programme: Programme, section: Section, iri: np.ndarray) -> np.ndarray:
    out = np.empty(iri.shape)
    for t, v in enumerate(iri):
        c = programme.road_user_cost(section, t, float(v))
        if isinstance(c, bool) or not isinstance(c, (int, float, np.integer, np.floating)) \
                or not math.isfinite(c):
            raise ProgrammeError(f"Programme.road_user_cost(section {section.section_id!r}, "
                                 f"year {t}, IRI {v:.3f}) returned {c!r}, not a finite number")
        out[t] = c
    return out * (1.0 + programme.traffic_growth_per_yr) ** np.arange(iri.size)


def appraise(programme: Programme, section: Section, strategies: Sequence[Strategy],
             skipped_rougher: int = 0) -> Appraisal:
    """Cost, condition and economics of each strategy of a section (do-nothing first)."""
    strategies = sorted(strategies, key=lambda s: not s.is_do_nothing)
    if not strategies or not strategies[0].is_do_nothing:  # the baseline of every saving
        strategies.insert(0, Strategy(section.section_id))
    other = [st for st in strategies if st.section_id != section.section_id]
    if other:
        raise ProgrammeError(f"section {section.section_id!r} was given a strategy of section "
                             f"{other[0].section_id!r}")
    n, rate = programme.period_yr, programme.discount_rate
    iri = np.array([iri_path(section, s, n) for s in strategies])
    capital, works = np.zeros(iri.shape), np.zeros(iri.shape, bool)
    residual = np.zeros(len(strategies))
    for k, s in enumerate(strategies):
        for y, tr in s.works:
            capital[k, y], works[k, y] = section.cost_of(tr), True
        if s.works:
            y, tr = s.works[-1]
            residual[k] = eco.residual_value(section.cost_of(tr), tr.service_life_yr, n - y)
    road_user = np.array([_road_user(programme, section, row) for row in iri])
    routine = np.array([_routine(programme, section, row) for row in iri])
    saving = (road_user[0] + routine[0]) - (road_user + routine)
    d = eco.discount_factors(rate, n)
    pv_capital = capital @ d
    pv_benefit = saving @ d + residual * (1.0 + rate) ** -n
    npv = pv_benefit - pv_capital
    bcr = np.array([eco.bcr(b, c) for b, c in zip(pv_benefit, pv_capital)])
    return Appraisal(section, tuple(strategies), capital, works, iri, road_user, routine,
                     residual, saving, pv_capital, pv_benefit, npv, bcr, skipped_rougher)


def appraise_all(programme: Programme) -> tuple[Appraisal, ...]:
    """Enumerate (or take) and value every section's strategies."""
    out = []
    for s in programme.sections:
        given = (programme.strategies or {}).get(s.section_id)
        if given is not None:
            strategies, skipped = list(given), 0
        else:
            strategies, skipped = enumerate_strategies(
                s, programme.catalogue, programme.period_yr, programme.windows_for(s.section_id),
                programme.max_works)
        out.append(appraise(programme, s, strategies, skipped))
    return tuple(out)


@dataclass(frozen=True, eq=False)
class Model:
    """The MILP as ``scipy.optimize.milp`` takes it, and what its columns mean.

    columns : (section index, strategy index) of each binary column; carry-over columns
        (one per year but the last) follow them
    npv_scale : the objective is −NPV / npv_scale (keeps HiGHS's numbers near 1)
    rows : name of each constraint row (``one:<id>``, ``budget:<t>``, ``poor:<t>``,
        ``conflict:<a>|<b>:<t>``)
    """

    c: np.ndarray
    integrality: np.ndarray
    bounds: Bounds
    constraints: LinearConstraint
    columns: tuple
    n_carry: int
    npv_scale: float
    rows: tuple
    appraisals: tuple
    eligible: tuple  # per section: indices of the strategies that may be chosen
    build_time_s: float

    def milp_args(self, relax: bool = False) -> dict:
        """Keyword arguments of ``milp``; ``relax`` drops integrality (the LP relaxation)."""
        integrality = np.zeros_like(self.integrality) if relax else self.integrality
        return dict(c=self.c, integrality=integrality, bounds=self.bounds,
                    constraints=self.constraints)


def _eligible(a: Appraisal, min_bcr: float) -> list[int]:
    # Do-nothing (row 0) always; NaN BCRs (no cost, no benefit) fail the comparison.
    return [0] + [k for k in range(1, len(a.strategies)) if a.bcr[k] >= min_bcr]


def build_model(programme: Programme, min_bcr: float = 1.0, appraisals=None,
                target_years=None) -> Model:
    """The MILP of the programme (see the module docstring).

    target_years : the condition-target years to impose (default: all of them); the
        diagnosis of an infeasible programme imposes them a few at a time.
    """
    t_start = time.perf_counter()
    _number("solve", "min_bcr", min_bcr, low=0)
    apps = appraise_all(programme) if appraisals is None else appraisals
    n = programme.period_yr
    eligible = tuple(_eligible(a, min_bcr) for a in apps)
    columns = tuple((s, k) for s, ks in enumerate(eligible) for k in ks)
    nx = len(columns)
    budgets = programme.budget_by_yr
    n_carry = n - 1 if (budgets is not None and programme.carry_over) else 0
    npv = np.array([apps[s].npv[k] for s, k in columns])
    npv_scale = max(float(np.max(np.abs(npv))), 1.0)
    c = np.concatenate([-npv / npv_scale, np.zeros(n_carry)])

    rows, cols, vals, lo, hi, names = [], [], [], [], [], []

    def add_row(name, entries, low, high, scale=1.0):
        r = len(names)
        for j, v in entries:
            rows.append(r)
            cols.append(j)
            vals.append(v / scale)
        lo.append(low / scale)
        hi.append(high / scale)
        names.append(name)

    start = 0
    for s, ks in enumerate(eligible):
        add_row(f"one:{apps[s].section.section_id}", [(start + i, 1.0) for i in range(len(ks))],
                1.0, 1.0)
        start += len(ks)
    cost = np.array([apps[s].capital[k] for s, k in columns]).reshape(nx, n)
    if budgets is not None:
        for t in range(n):
            entries = [(j, cost[j, t]) for j in range(nx) if cost[j, t] > 0]
            if n_carry:
                if t < n - 1:
                    entries.append((nx + t, 1.0))  # carried out of year t
                if t > 0:
                    entries.append((nx + t - 1, -1.0))  # carried into year t
            b = budgets.get(t, 0.0)
            # Rows scaled to order 1 so HiGHS's absolute tolerances act relatively.
            scale = max(b, max((v for _, v in entries), default=1.0), 1.0)
            add_row(f"budget:{t}", entries, -np.inf, b, scale)
    targets = programme.max_poor_share or {}
    years = sorted(targets) if target_years is None else sorted(target_years)
    total_km = programme.lane_km
    poor = np.array([apps[s].poor_lane_km()[k] for s, k in columns]).reshape(nx, n)
    for t in years:
        entries = [(j, poor[j, t]) for j in range(nx) if poor[j, t] > 0]
        add_row(f"poor:{t}", entries, -np.inf, targets[t] * total_km, total_km)
    index = {a.section.section_id: i for i, a in enumerate(apps)}
    by_section = {}
    for j, (s, _) in enumerate(columns):
        by_section.setdefault(s, []).append(j)
    for a, b in programme.conflicts:
        ja, jb = by_section[index[a]], by_section[index[b]]
        for t in range(n):
            entries = [(j, 1.0) for j in ja + jb
                       if apps[columns[j][0]].works[columns[j][1], t]]
            if {columns[j][0] for j, _ in entries} == {index[a], index[b]}:
                add_row(f"conflict:{a}|{b}:{t}", entries, -np.inf, 1.0)

    a_mat = sparse.csr_array((vals, (rows, cols)), shape=(len(names), nx + n_carry))
    integrality = np.concatenate([np.ones(nx), np.zeros(n_carry)])
    bounds = Bounds(np.zeros(nx + n_carry), np.concatenate([np.ones(nx),
                                                           np.full(n_carry, np.inf)]))
    return Model(c, integrality, bounds, LinearConstraint(a_mat, lo, hi), columns, n_carry,
                 npv_scale, tuple(names), apps, eligible, time.perf_counter() - t_start)


@dataclass(frozen=True)
class SectionResult:
    """The chosen strategy of one section and its economics against do-nothing.

    section_id : the section
    strategy : the chosen strategy
    pv_capital : discounted works cost [currency]
    pv_benefit : discounted road-user and routine savings plus residual value [currency]
    npv : pv_benefit − pv_capital [currency]
    bcr : pv_benefit / pv_capital [-] (NaN for do-nothing)
    npv_per_cost : npv / pv_capital [-] (NaN for do-nothing)
    eirr : rate where the NPV is 0 [fraction/yr]; NaN with ``eirr_reason`` when none
    eirr_reason : why the EIRR is NaN, or a note; empty otherwise
    capital_by_yr : works cost per year, undiscounted [currency]
    iri_by_yr : IRI per year with the strategy [m/km]
    iri_do_nothing_by_yr : IRI per year if nothing is done [m/km]
    """

    section_id: str
    strategy: Strategy
    pv_capital: float
    pv_benefit: float
    npv: float
    bcr: float
    npv_per_cost: float
    eirr: float
    eirr_reason: str
    capital_by_yr: tuple
    iri_by_yr: tuple
    iri_do_nothing_by_yr: tuple


@dataclass(frozen=True, eq=False)
class ProgrammeResult:
    """The solved programme.  Money in constant prices [currency]; shares of lane-km [-].

    sections : one SectionResult per section, in the programme's order
    spend_by_yr : works spending per year, undiscounted
    budget_by_yr : new money per year (inf: no budget constraint)
    available_by_yr : budget plus carry-over in (= budget without carry-over)
    carry_out_by_yr : what rolls into the next year (0 without carry-over)
    budget_use_by_yr : spend / available [-] (NaN where nothing was available or no budget)
    npv, pv_capital, pv_benefit : totals over the sections [currency]
    bcr, npv_per_cost : of the whole programme [-]
    eirr, eirr_reason : of the summed flows [fraction/yr]
    good_share_by_yr, fair_share_by_yr, poor_share_by_yr : with the programme
    good_share_do_nothing_by_yr, … : with nothing done (FHWA bands)
    max_poor_share_by_yr : the targets (NaN where none)
    status : "optimal", "time limit: feasible, not proven optimal", …
    solver_message : HiGHS's own status text
    mip_gap : (primal − dual bound)/|primal| at the end [-]; 0 is proven optimal
    solve_time_s : wall time of HiGHS [s]
    build_time_s : wall time of enumeration, appraisal and the model [s]
    n_strategies, n_eligible : strategies enumerated/given and those that passed min_bcr
    n_skipped_rougher : enumerated works dropped as they'd leave a section rougher
    min_bcr : the eligibility threshold used
    placeholder_road_user_cost : True when the PLACEHOLDER road-user cost was used
    appraisals : every section's strategies valued (:class:`Appraisal`), for reports
    """

    sections: tuple
    spend_by_yr: tuple
    budget_by_yr: tuple
    available_by_yr: tuple
    carry_out_by_yr: tuple
    budget_use_by_yr: tuple
    npv: float
    pv_capital: float
    pv_benefit: float
    bcr: float
    npv_per_cost: float
    eirr: float
    eirr_reason: str
    good_share_by_yr: tuple
    fair_share_by_yr: tuple
    poor_share_by_yr: tuple
    good_share_do_nothing_by_yr: tuple
    fair_share_do_nothing_by_yr: tuple
    poor_share_do_nothing_by_yr: tuple
    max_poor_share_by_yr: tuple
    status: str
    solver_message: str
    mip_gap: float
    solve_time_s: float
    build_time_s: float
    n_strategies: int
    n_eligible: int
    n_skipped_rougher: int
    min_bcr: float
    placeholder_road_user_cost: bool
    appraisals: tuple = field(default=(), repr=False)

    @property
    def strategy_by_section(self) -> dict:
        return {r.section_id: r.strategy for r in self.sections}

    def table(self) -> pd.DataFrame:
        """One row per section: strategy and economics."""
        return pd.DataFrame([{
            "section_id": r.section_id, "strategy": r.strategy.name,
            "pv_capital": r.pv_capital, "pv_benefit": r.pv_benefit, "npv": r.npv,
            "bcr": r.bcr, "npv_per_cost": r.npv_per_cost, "eirr": r.eirr,
            "eirr_reason": r.eirr_reason} for r in self.sections])

    def alternatives(self, section_id: str) -> pd.DataFrame:
        """Every strategy of one section: PV terms, NPV, BCR, eligibility, whether chosen,
        and the incremental BCR against the defender it was compared with (cost order)."""
        a = next((x for x in self.appraisals if x.section.section_id == section_id), None)
        if a is None:
            raise ProgrammeError(f"no section {section_id!r} in this result")
        chosen = self.strategy_by_section[section_id]
        _, steps = a.incremental()
        step = {st.challenger: st for st in steps}
        df = pd.DataFrame({
            "strategy": [st.name for st in a.strategies], "pv_capital": a.pv_capital,
            "pv_benefit": a.pv_benefit, "npv": a.npv, "bcr": a.bcr,
            "eligible": [k == 0 or bool(a.bcr[k] >= self.min_bcr)
                         for k in range(len(a.strategies))],
            "chosen": [st == chosen for st in a.strategies],
            "defender": [a.strategies[step[k].defender].name if k in step else ""
                         for k in range(len(a.strategies))],
            "ibcr": [step[k].ibcr if k in step else math.nan for k in range(len(a.strategies))]})
        return df.sort_values("pv_capital", kind="stable").reset_index(drop=True)

    def years_table(self) -> pd.DataFrame:
        """One row per year: money and condition with and without the programme."""
        cols = ("spend_by_yr", "budget_by_yr", "available_by_yr", "carry_out_by_yr",
                "budget_use_by_yr", "good_share_by_yr", "fair_share_by_yr", "poor_share_by_yr",
                "good_share_do_nothing_by_yr", "fair_share_do_nothing_by_yr",
                "poor_share_do_nothing_by_yr", "max_poor_share_by_yr")
        df = pd.DataFrame({c.removesuffix("_by_yr"): getattr(self, c) for c in cols})
        df.index.name = "year"
        return df


def _shares(iri: np.ndarray, lane_km: np.ndarray) -> tuple[tuple, tuple, tuple]:
    """(good, fair, poor) shares of lane-km per year from IRI (sections, years)."""
    total = lane_km.sum()
    good = (iri < GOOD_BELOW_M_PER_KM).T @ lane_km / total
    poor = (iri > POOR_ABOVE_M_PER_KM).T @ lane_km / total
    return tuple(good), tuple(1.0 - good - poor), tuple(poor)


def _status(res) -> str:
    if res.status == 0:
        return "optimal"
    if res.status == 1:
        return ("time limit: feasible, not proven optimal" if res.x is not None
                else "time limit: no feasible programme found")
    return {2: "infeasible", 3: "unbounded"}.get(res.status, "solver failure")


def _options(time_limit_s: float, mip_rel_gap: float) -> dict:
    _number("solve", "time_limit_s", time_limit_s, low=0, strict=True)
    _number("solve", "mip_rel_gap", mip_rel_gap, low=0)
    return {"time_limit": float(time_limit_s), "mip_rel_gap": float(mip_rel_gap),
            "disp": False, "presolve": True}


def _least_poor_share(programme: Programme, model: Model, year: int, options: dict):
    """A lower bound on the poor share of ``year`` the budgets and conflicts allow, and
    whether it is the proven least (a small MILP without the targets)."""
    poor = np.array([model.appraisals[s].poor_lane_km()[k, year] for s, k in model.columns])
    args = model.milp_args()
    args["c"] = np.concatenate([poor / programme.lane_km, np.zeros(model.n_carry)])
    keep = [i for i, r in enumerate(model.rows) if not r.startswith("poor:")]
    args["constraints"] = LinearConstraint(model.constraints.A.tocsr()[keep],
                                           np.asarray(model.constraints.lb)[keep],
                                           np.asarray(model.constraints.ub)[keep])
    res = milp(**args, options=options)
    if res.status == 0:
        return float(res.fun), True
    bound = getattr(res, "mip_dual_bound", None)  # a time-limited run still bounds it
    return (float(bound) if bound is not None else -math.inf), False


def _diagnose(programme: Programme, model: Model, min_bcr: float, options: dict) -> str:
    """Why no programme meets the targets, naming the year (called only when infeasible).

    Three steps, cheapest first: a year no choice of strategies can meet whatever the
    money; a year the budgets and conflicts can't meet on its own; the first year whose
    target can't be met together with the earlier ones.  All of it within one more
    ``time_limit``.
    """
    targets, apps = programme.max_poor_share, model.appraisals
    km, deadline = programme.lane_km, time.perf_counter() + options["time_limit"]

    def within_time() -> dict | None:
        left = deadline - time.perf_counter()
        return {**options, "time_limit": left} if left > 0 else None

    def what(t: int) -> str:
        return f"the condition target of year {t} (at most {targets[t]:.1%} of lane-km poor)"

    for t in sorted(targets):
        # Even the least poor eligible strategy of every section must fit.
        least = sum(a.poor_lane_km()[ks, t].min() for a, ks in zip(apps, model.eligible)) / km
        if least > targets[t] + 1e-12:
            every = sum(a.poor_lane_km()[:, t].min() for a in apps) / km
            hint = (f"; with every strategy (min_bcr=0) it would be {every:.1%}"
                    if every < least - 1e-12 else "")
            return (f"{what(t)} can't be met: with the strategies of BCR >= {min_bcr:g} the "
                    f"least poor share that year is {least:.1%}, whatever the budget{hint}")
    gave_up = ("the condition targets can't all be met within the budgets and conflicts "
               "(HiGHS proved it), but which year is at fault was not found within "
               f"time_limit_s={options['time_limit']:g}")
    for t in sorted(targets):
        opts = within_time()
        if opts is None:
            return gave_up
        best, proven = _least_poor_share(programme, model, t, opts)
        if best > targets[t] + 1e-9:
            share = f"is {best:.1%}" if proven else f"is at least {best:.1%}"
            return (f"{what(t)} can't be met within the budgets and conflicts: the least "
                    f"poor share they allow that year {share}")
    met = []
    for t in sorted(targets):
        opts = within_time()
        if opts is None:
            return gave_up
        trial = build_model(programme, min_bcr, apps, target_years=met + [t])
        args = trial.milp_args()
        args["c"] = np.zeros_like(args["c"])  # only feasibility matters here
        res = milp(**args, options=opts)
        if res.status == 2:
            return (f"{what(t)} can't be met together with those of years {met} within the "
                    f"budgets and conflicts: each can be met alone, not all of them")
        if res.x is None:
            return gave_up
        met.append(t)
    return "HiGHS reports the programme infeasible, but no target year is at fault (a bug?)"


def check_targets(programme: Programme, min_bcr: float = 0.0,
                  time_limit_s: float = DEFAULT_TIME_LIMIT_S) -> None:
    """Raise ``ProgrammeError`` naming the year if no programme can meet the condition
    targets within the budgets and conflicts: a feasibility problem (no objective), so it
    needs no road-user costs and is quick, e.g. before the runs that give them."""
    if not programme.max_poor_share:
        return
    options = _options(time_limit_s, 0.0)
    model = build_model(programme, min_bcr)
    args = model.milp_args()
    args["c"] = np.zeros_like(args["c"])  # only feasibility matters here
    res = milp(**args, options=options)
    if res.status == 2:
        raise ProgrammeError(_diagnose(programme, model, min_bcr, options))


def solve(programme: Programme, min_bcr: float = 1.0,
          time_limit_s: float = DEFAULT_TIME_LIMIT_S,
          mip_rel_gap: float = 0.0) -> ProgrammeResult:
    """The programme of the largest NPV that keeps to the budgets, targets and conflicts.

    min_bcr : strategies below this BCR against do-nothing are not eligible (do-nothing
        always is); with the default 1 that is every strategy of negative NPV, which matters
        when a condition target would otherwise force one in
    time_limit_s : HiGHS's wall-time cap; a capped run returns its best programme with
        ``status`` and ``mip_gap`` saying so
    mip_rel_gap : HiGHS stops when the gap is at most this (0: proven optimal)
    Raises ``ProgrammeError`` naming the year when the condition targets can't be met.
    """
    options = _options(time_limit_s, mip_rel_gap)
    model = build_model(programme, min_bcr)
    t0 = time.perf_counter()
    res = milp(**model.milp_args(), options=options)
    solve_time = time.perf_counter() - t0
    if res.status == 2:
        raise ProgrammeError(_diagnose(programme, model, min_bcr, options))
    if res.x is None:
        raise ProgrammeError(f"HiGHS found no programme ({_status(res)}; {res.message}); "
                             f"raise time_limit_s (now {time_limit_s:g} s)")
    return _result(programme, model, res, solve_time, min_bcr)


def select_works(npv, cost, budget: float, conflicts=(),
                 time_limit_s: float = DEFAULT_TIME_LIMIT_S) -> list[int]:
    """The one-year programme: which candidate works to fund from one ``budget``.

    It is :func:`solve`'s MILP with one year and one works per candidate: "exactly one of
    (do nothing, the works)" is a single binary x[i], so the programme reduces to

        max Σ npv[i]·x[i]   s.t.  Σ cost[i]·x[i] ≤ budget,  x[a] + x[b] ≤ 1 per conflict

    solved by HiGHS to a proven optimum (no rounding of costs, any number of candidates).
    Candidates whose ``npv`` is not positive are never funded; the caller leaves out those
    below its BCR rule by giving them NPV 0.  Returns the funded indices, sorted.
    """
    npv, cost = np.asarray(npv, float), np.asarray(cost, float)
    if npv.shape != cost.shape or npv.ndim != 1:
        raise ProgrammeError(f"select_works: npv and cost must be lists of the same length, "
                             f"got {npv.shape} and {cost.shape}")
    _number("select_works", "budget", budget, low=0)
    cand = [i for i in range(npv.size) if npv[i] > 0 and cost[i] <= budget]
    if not cand:
        return []
    pos = {i: j for j, i in enumerate(cand)}
    scale = max(float(np.max(npv[cand])), 1.0)
    rows = [cost[cand] / max(budget, 1.0)]  # scaled to order 1, as build_model's budget rows
    hi = [budget / max(budget, 1.0)]
    for a, b in {tuple(sorted(p)) for p in conflicts}:
        if a in pos and b in pos:
            row = np.zeros(len(cand))
            row[[pos[a], pos[b]]] = 1.0
            rows.append(row)
            hi.append(1.0)
    res = milp(-npv[cand] / scale, integrality=np.ones(len(cand)),
               bounds=Bounds(0.0, 1.0),
               constraints=LinearConstraint(np.array(rows), -np.inf, np.array(hi)),
               options=_options(time_limit_s, 0.0))
    if res.x is None:
        raise ProgrammeError(f"HiGHS found no selection ({_status(res)}; {res.message})")
    picked = sorted(cand[j] for j in np.flatnonzero(res.x > 0.5))
    # HiGHS's feasibility tolerance is relative; the budget itself is never exceeded
    if cost[picked].sum() > budget * (1 + 1e-9) + 1e-6:
        raise ProgrammeError(f"HiGHS's selection costs {cost[picked].sum():.2f}, over the "
                             f"budget {budget:.2f} (a bug)")
    return picked


def _chosen(model: Model, x: np.ndarray) -> list[int]:
    picks = [-1] * len(model.appraisals)
    for j, (s, k) in enumerate(model.columns):
        if x[j] > 0.5:
            if picks[s] != -1:
                raise ProgrammeError(f"HiGHS chose two strategies for section "
                                     f"{model.appraisals[s].section.section_id!r} (a bug)")
            picks[s] = k
    return picks


def _section_result(a: Appraisal, k: int) -> SectionResult:
    e = eco.eirr(a.flows(k)) if k else eco.Eirr(math.nan, "do-nothing: no flows")
    return SectionResult(
        a.section.section_id, a.strategies[k], float(a.pv_capital[k]),
        float(a.pv_benefit[k]), float(a.npv[k]), float(a.bcr[k]),
        eco.npv_per_cost(float(a.npv[k]), float(a.pv_capital[k])), e.rate, e.reason,
        tuple(a.capital[k]), tuple(a.iri[k]), tuple(a.iri[0]))


def _money_by_year(programme: Programme, spend: np.ndarray):
    n = programme.period_yr
    if programme.budget_by_yr is None:
        inf = (math.inf,) * n
        return inf, inf, (0.0,) * n, (math.nan,) * n
    budget = np.array([programme.budget_by_yr.get(t, 0.0) for t in range(n)])
    available, carry = np.empty(n), np.zeros(n)
    for t in range(n):
        available[t] = budget[t] + (carry[t - 1] if t and programme.carry_over else 0.0)
        if programme.carry_over:
            carry[t] = max(available[t] - spend[t], 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        use = np.where(available > 0, spend / np.where(available > 0, available, 1.0), math.nan)
    return tuple(budget), tuple(available), tuple(carry), tuple(use)


def _check_feasible(programme: Programme, spend, available, poor_share, picks, model) -> None:
    # The rounded choice must keep every constraint; HiGHS's tolerances are absolute
    # on the scaled rows, so allow a relative 1e-6 here.
    if programme.budget_by_yr is not None:
        for t, (s, a) in enumerate(zip(spend, available)):
            if s > a * (1 + 1e-6) + 1e-6:
                raise ProgrammeError(f"the solver's programme overspends year {t}: {s:.2f} "
                                     f"of {a:.2f} (a bug)")
    for t, share in (programme.max_poor_share or {}).items():
        if poor_share[t] > share + 1e-6:
            raise ProgrammeError(f"the solver's programme misses the target of year {t} (a bug)")
    index = {a.section.section_id: i for i, a in enumerate(model.appraisals)}
    for a, b in programme.conflicts:
        wa = model.appraisals[index[a]].works[picks[index[a]]]
        wb = model.appraisals[index[b]].works[picks[index[b]]]
        if np.any(wa & wb):
            raise ProgrammeError(f"the solver's programme treats {a!r} and {b!r} in one year "
                                 f"(a bug)")


def _result(programme: Programme, model: Model, res, solve_time: float,
            min_bcr: float) -> ProgrammeResult:
    apps, n = model.appraisals, programme.period_yr
    picks = _chosen(model, res.x)
    sections = [_section_result(a, k) for a, k in zip(apps, picks)]
    spend = np.sum([a.capital[k] for a, k in zip(apps, picks)], axis=0)
    budget, available, carry, use = _money_by_year(programme, spend)
    lane_km = np.array([a.section.lane_km for a in apps])
    with_ = _shares(np.array([a.iri[k] for a, k in zip(apps, picks)]), lane_km)
    without = _shares(np.array([a.iri[0] for a in apps]), lane_km)
    _check_feasible(programme, spend, available, with_[2], picks, model)
    flows = np.sum([a.flows(k) for a, k in zip(apps, picks)], axis=0)
    total = eco.eirr(flows) if np.any(flows) else eco.Eirr(math.nan, "do-nothing everywhere")
    pv_c = float(sum(r.pv_capital for r in sections))
    pv_b = float(sum(r.pv_benefit for r in sections))
    targets = programme.max_poor_share or {}
    gap = float(res.mip_gap) if getattr(res, "mip_gap", None) is not None else math.nan
    return ProgrammeResult(
        tuple(sections), tuple(spend), budget, available, carry, use, pv_b - pv_c, pv_c, pv_b,
        eco.bcr(pv_b, pv_c), eco.npv_per_cost(pv_b - pv_c, pv_c), total.rate, total.reason,
        *with_, *without, tuple(targets.get(t, math.nan) for t in range(n)), _status(res),
        str(res.message), gap, solve_time, model.build_time_s,
        sum(len(a.strategies) for a in apps), sum(len(e) for e in model.eligible),
        sum(a.skipped_rougher for a in apps), float(min_bcr),
        programme.road_user_cost is placeholder_road_user_cost, apps)


__all__ = ["GOOD_BELOW_M_PER_KM", "POOR_ABOVE_M_PER_KM", "PLACEHOLDER_RUC_PER_VEH_KM",
           "PLACEHOLDER_RUC_PER_VEH_KM_PER_IRI", "Appraisal", "Model", "Programme",
           "ProgrammeError", "ProgrammeResult", "Section", "SectionResult", "Strategy",
           "Treatment", "appraise", "appraise_all", "build_model", "enumerate_strategies",
           "iri_path", "placeholder_road_user_cost", "select_works", "check_targets", "solve"]
