"""One schema for the four files a user writes: scenario, sweep, prioritisation study and
programme study.  Every key is declared once here (name, type, unit, default, meaning and
the allowed values or range), and the same table does three jobs:

- the key/type layer of every loader (:meth:`FileKind.validate`): an unknown key, a table
  that isn't one, a value of the wrong type, each an error in one style that names the
  file, the dotted key (``sumo.step_length_s``, ``treatments[0] 'overlay'.cost``), the
  value, and for an unknown key the key most likely meant (difflib) and the keys there are;
- ``docs/scenario-reference.md``, every key of every file in a table per section;
- a JSON Schema per file (draft 2020-12, ``docs/schema/*.schema.json``) for editors.

``python -m sumo_mobility.scenario --write docs`` writes the docs, and ``--check docs``
exits 1 when they are stale (``tests/test_schema.py`` fails then too).

Why a small module of our own and not pydantic (``extra="forbid"``): pydantic would be a
new dependency of every install for what is a walk over a few nested tables; its messages
are its own (``Extra inputs are not permitted``), so keeping today's (the file, the dotted
key, the value, "did you mean") would mean rewriting each one anyway; and the reference
docs and the JSON Schema come from this same table, units and defaults included, which a
pydantic model holds only as free text.  The deeper checks (files that must exist,
presets, corridors, the user's .sumocfg, ranges with their reasons) stay with the loaders,
which call this module for the layer below.

A field marked ``checked=False`` is read by its loader in its own way (a study's ``name``
is taken as text whatever it is; a corridor's edges are read as text; ``iri.override``
values are checked against the network): the validator leaves it alone, the docs and the
JSON Schema still say what it should hold.
"""

from __future__ import annotations

import argparse
import difflib
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..errors import SumoMobilityError
from ..model import presets
from ..model.params import VEHICLE_CLASSES
from . import rerun_options as ro


class ScenarioError(SumoMobilityError, ValueError):
    """A scenario (or sweep or study file) that can't be run; the message names the file,
    the key and the value."""


# -- the bounds the loaders check, declared here so the docs show the same values -----------

PEDAL_MODES = ("constant", "driver")
#: the heaviest pedal force a scenario may give [N]: well above a driver's leg (about 1 kN);
#: the driver mode's bank holds one exact discretisation per newton up to it
PEDAL_MAX_N = 2000.0
#: step lengths SUMO's models are meant for [s]
STEP_RANGE_S = (0.001, 10.0)
#: a batch run whose process shows no sign of life for this long is killed [s]: its worker
#: beats every HEARTBEAT_S, and SUMO holds the interpreter through each of its calls, so a
#: SUMO stuck in one call stops the beat; one call (loading a network, one step) of the
#: largest shipped scenario takes under 3 s here, so 300 s leaves a large margin
STALL_S = 300.0
HEARTBEAT_S = 2.0  # how often a batch run's process touches its heartbeat [s]
STALL_MIN_S = 2 * HEARTBEAT_S
#: the IRI values a scenario gives [m/km]: 20 is beyond any road a vehicle drives on
IRI_MAX_M_PER_KM = 20.0
#: the vehicle classes a vClass may be mapped to (``sumo``: SUMO drives it unchanged)
CLASS_CHOICES = (*VEHICLE_CLASSES, "sumo")

#: the field kinds: how each reads in the docs, its JSON Schema type, its Python type
KINDS = {
    "string": ("string", "string", str), "number": ("number", "number", float),
    "integer": ("integer", "integer", int), "boolean": ("true/false", "boolean", bool),
    "array": ("list", "array", list), "table": ("table", "object", dict),
    "tables": ("list of tables", "array", list), "map": ("table", "object", dict),
}
_ARTICLE = {"string": "a string", "number": "a number", "integer": "an integer",
            "boolean": "true or false", "array": "a list", "table": "a table",
            "tables": "a list of tables", "map": "a table"}
NONE = object()  # "no default": required, or absent means something the meaning says


@dataclass(frozen=True)
class Field:
    """One key: a value (``string``, ``number``, ``integer``, ``boolean``, ``array`` of
    ``of``), a ``table`` of ``fields``, ``tables`` (TOML's ``[[name]]``: a list of tables of
    ``fields``) or a ``map`` (a table whose keys the user names, each value an ``of``)."""

    name: str
    kind: str
    meaning: str = ""
    unit: str = ""
    default: Any = NONE
    default_text: str = ""  # the default as the docs say it, where it isn't a plain value
    fields: tuple[Field, ...] = ()
    of: Field | None = None
    choices: tuple = ()
    low: float | None = None
    high: float | None = None
    low_open: bool = False  # low itself is out of range
    high_open: bool = False
    required: bool = False
    closed: bool = True  # a table: another key is an error
    checked: bool = True  # False: its loader reads it in its own way (module docstring)
    label: str = ""  # tables: the key that names an element in messages ("name")
    key_meaning: str = ""  # a map: what its keys are (a vehicle type id, an edge id)

    def field(self, name: str) -> Field | None:
        return next((f for f in self.fields if f.name == name), None)


def _f(name, kind, meaning, unit="", default=NONE, **kw) -> Field:
    return Field(name, kind, meaning, unit, default, **kw)


def _table(name, meaning, *fields, **kw) -> Field:
    return Field(name, "table", meaning, fields=tuple(fields), **kw)


def _text() -> Field:
    return Field("*", "string")


def _number() -> Field:
    return Field("*", "number")


# -- the key/type check ------------------------------------------------------------------

def unknown_key_message(src, prefix: str, bad: list, allowed) -> str:
    """``src: unknown key 'sumo.sed' (did you mean 'sumo.seed'?); known: [...]``."""
    allowed = sorted(allowed)
    said = []
    for key in bad:
        hint = difflib.get_close_matches(key, allowed, n=1)
        said.append(f"{prefix + key!r}" + (f" (did you mean {prefix + hint[0]!r}?)"
                                            if hint else ""))
    return (f"{src}: unknown key{'s' if len(bad) > 1 else ''} {', '.join(said)}; "
            f"known: {allowed}")


def type_message(src, key: str, kind: str, value) -> str:
    """``src: iri.scale must be a number, got 'big'``."""
    return f"{src}: {key} must be {_ARTICLE[kind]}, got {value!r}"


def typed(value, kind: str, src, key: str, error: type[Exception] = ScenarioError,
          convert: bool = False):
    """``value`` if it is of ``kind`` (a number finite, not a bool; an integer not a bool);
    with ``convert``, a number as a float.  Else an error naming the file, key and value."""
    ok = isinstance(value, KINDS[kind][2])
    if kind == "number":
        ok = not isinstance(value, bool) and isinstance(value, (int, float)) \
            and math.isfinite(value)
    elif kind == "integer":
        ok = ok and not isinstance(value, bool)
    if not ok:
        raise error(type_message(src, key, kind, value))
    return float(value) if kind == "number" and convert else value


def _check(f: Field, value, src, key: str, shown: str, error, convert: bool):
    """``value`` checked against ``f`` (``key``: dotted, for an unknown key's prefix;
    ``shown``: how messages name it)."""
    if not f.checked:
        return value
    if f.kind in ("table", "map") and not isinstance(value, dict):
        raise error(f"{src}: [{shown}] must be a table, got {value!r}")
    value = typed(value, f.kind, src, shown, error, convert)
    if f.kind == "table":
        _check_table(f, value, src, key, shown, error, convert)
    elif f.kind == "map" and f.of is not None:
        for name in value:
            value[name] = _check(f.of, value[name], src, f"{key}.{name}", f"{shown}.{name}",
                                 error, convert)
    elif f.kind == "array" and f.of is not None:
        for i, item in enumerate(value):
            value[i] = _check(f.of, item, src, f"{key}[{i}]", f"{shown}[{i}]", error, convert)
    elif f.kind == "tables":
        element = Field(f.name, "table", fields=f.fields, closed=f.closed)
        for i, item in enumerate(value):
            where = f"{shown}[{i}]"
            if f.label and isinstance(item, dict):
                where += f" {item.get(f.label, '')!r}"
            if not isinstance(item, dict):
                raise error(f"{src}: {where} must be a table, got {item!r}")
            _check_table(element, item, src, where, where, error, convert)
    return value


def _check_table(f: Field, table: dict, src, key: str, shown: str, error, convert) -> None:
    prefix = f"{key}." if key else ""
    if f.closed:
        bad = [k for k in table if f.field(k) is None]
        if bad:
            raise error(unknown_key_message(src, prefix, bad, [x.name for x in f.fields]))
    for sub in f.fields:
        if sub.name in table:
            table[sub.name] = _check(sub, table[sub.name], src, prefix + sub.name,
                                     (f"{shown}." if shown else "") + sub.name, error, convert)


@dataclass(frozen=True)
class FileKind:
    """A kind of file: its keys (``root``, a table) and what it is."""

    name: str  # "scenario": names the JSON Schema file
    title: str
    meaning: str
    root: Field

    def validate(self, raw: dict, src, error: type[Exception] = ScenarioError,
                 convert: bool = False) -> dict:
        """Check every key and type of ``raw`` in place (``convert``: numbers → float)."""
        _check_table(self.root, raw, src, "", "", error, convert)
        return raw

    def field(self, dotted: str) -> Field:
        """The field of ``sumo.step_length_s``, ``corridors.name`` or
        ``vehicle.types.*.preset``."""
        f = self.root
        for part in dotted.split("."):
            nxt = f.of if part == "*" else f.field(part)
            if nxt is None:
                raise KeyError(dotted)
            f = nxt
        return f

    def default(self, dotted: str):
        return self.field(dotted).default

    def leaves(self) -> list[str]:
        """Every key as a dotted path (``*`` for a name the user gives)."""
        out: list[str] = []

        def walk(f: Field, prefix: str) -> None:
            for sub in f.fields:
                out.append(prefix + sub.name)
                walk(sub, f"{prefix}{sub.name}.")
            if f.kind == "map" and f.of is not None and f.of.kind == "table":
                walk(f.of, f"{prefix}*.")
        walk(self.root, "")
        return out


# -- the scenario file --------------------------------------------------------------------

_PATH = "a path relative to this file"
_CFG = "the config's, else "

_VEHICLE_SPEC = (
    _f("preset", "string", "the vehicle model: the physical mode (`physical`, or a class's "
       "own `physical_car`, `physical_bus`, ...) or one of the paper's readings", default="paper",
       choices=tuple(presets.all_names())),
    _f("overrides", "map", "model parameters over the preset's, by their flat names "
       "(`mass_kg`, `cda_m2`, ...); checked against the model's bounds", default={},
       of=_number(), checked=False, key_meaning="parameter name"),
)

SCENARIO = FileKind("scenario", "Scenario file", "One run: a SUMO network and demand (or "
                    "your .sumocfg), the IRI on its edges, the vehicle model, corridors.", _table(
    "", "",
    _f("name", "string", "names the output folder (`out/<name>`); a plain file name",
       default_text="the file's name without `.toml`"),
    _table("sumo", "SUMO's inputs and options. An option given here is passed to SUMO; one "
           "not given comes from `config`, as `sumo -c` reads it.",
           _f("config", "string", "your SUMO configuration (.sumocfg), run as `sumo -c` runs "
              "it: net, routes, additional files and options come from it unless set here",
              _PATH, default_text="none"),
           _f("net", "string", "the network (.net.xml)", _PATH,
              default_text="the config's net-file"),
           _f("routes", "array", "the demand: route, trip and flow files", _PATH,
              default_text="the config's route-files", of=_text()),
           _f("additional", "array", "additional files (vTypes, detectors, signals, stops)",
              _PATH, default_text="the config's additional-files", of=_text()),
           _f("step_length_s", "number", "the simulation step", "s",
              default_text=_CFG + "1.0", low=STEP_RANGE_S[0], high=STEP_RANGE_S[1]),
           _f("begin_s", "number", "the simulation's begin time", "s",
              default_text=_CFG + "0.0"),
           _f("end_s", "number", "the simulation's end time; after `begin_s`, a negative value "
              "is no end", "s", default_text=_CFG + "none: until every vehicle has left"),
           _f("seed", "integer", "SUMO's random seed", default_text=_CFG + "SUMO's default"),
           _f("time_to_teleport_s", "number", "a vehicle stuck this long is teleported "
              "(SUMO's --time-to-teleport; negative: never)", "s", default_text=_CFG + "300.0"),
           _f("demand_scale", "number", "every vehicle and flow of the demand times this "
              "(SUMO's --scale); the scaled demand must fit in half the available memory",
              default_text=_CFG + "1.0", low=0.0),
           _f("args", "array", "more SUMO command-line arguments, as given", default=[],
              of=Field("*", "string", checked=False))),
    _table("iri", "The road roughness on each edge: `override` over `uniform_m_per_km` over "
           "`csv` over the network's own `iri` edge params over `default_m_per_km`; then "
           "`scale`.",
           _f("csv", "string", "a CSV of `edge_id,iri_m_per_km`", _PATH, default_text="none"),
           _f("default_m_per_km", "number", "the IRI of an edge nothing else gives one",
              "m/km", default_text="none: such an edge is an error", low=0.0,
              high=IRI_MAX_M_PER_KM),
           _f("scale", "number", "every edge's IRI times this", default=1.0, low=0.0),
           _f("override", "map", "the IRI of named edges", "m/km", default={}, of=_number(),
              checked=False, key_meaning="edge id"),
           _f("uniform_m_per_km", "number", "every edge at this IRI (`override` still wins)",
              "m/km", default_text="none", low=0.0, high=IRI_MAX_M_PER_KM),
           _f("reference_m_per_km", "number", "the IRI of a good road: the physical mode "
              "drives as plain SUMO does there", "m/km", default=1.0, low=0.0,
              high=IRI_MAX_M_PER_KM)),
    _table("vehicle", "The vehicle model of every vehicle, and of named vTypes.",
           *_VEHICLE_SPEC,
           _f("types", "map", "a vType's own model, by its id", default={},
              of=_table("*", "", *_VEHICLE_SPEC), key_meaning="vType id"),
           _f("classes", "map", "a vClass's physical class, beside the built-in vClass rule "
              "(`sumo`: SUMO drives it unchanged)", default={},
              of=Field("*", "string", choices=CLASS_CHOICES, checked=False),
              key_meaning="vClass")),
    _table("pedal", "The pedal of the paper's readings.",
           _f("mode", "string", "`constant`: the force each vType gives (param `pedal_force_N`) "
              "or `force_N`; `driver`: pressed toward the speed SUMO would choose",
              default="constant", choices=PEDAL_MODES),
           _f("force_N", "number", "the pedal force in the constant mode", "N", default=100.0,
              low=0.0, high=PEDAL_MAX_N, default_text="100.0 (at most `max_N`)"),
           _f("types", "map", "a vType's pedal force", "N", default={},
              of=Field("*", "number", low=0.0, high=PEDAL_MAX_N), key_meaning="vType id"),
           _f("driver_gain_N_per_m_s", "number", "the driver mode's pedal per m/s short of "
              "SUMO's speed", "N/(m/s)", default=40.0, low=0.0, low_open=True, high=10_000.0),
           _f("max_N", "number", "the heaviest pedal (a driver's leg; the driver mode's bank "
              "holds one exact step per newton)", "N", default=200.0, low=1.0,
              high=PEDAL_MAX_N)),
    _table("controller", "Whether the model drives.",
           _f("enabled", "boolean", "false: plain SUMO (as `--plain`)", default=True)),
    _f("corridors", "tables", "Named corridors whose travel times are measured: `edges` in "
       "order, or `from` and `to` with SUMO's route between them; names distinct; a given "
       "`corridors = []` is an error", default_text="none",
       fields=(_f("name", "string", "the corridor's name", required=True, checked=False),
               _f("edges", "array", "its edges in driving order, each leading onto the next",
                  of=Field("*", "string", checked=False)),
               _f("from", "string", "its first edge (with `to`, instead of `edges`)",
                  checked=False),
               _f("to", "string", "its last edge", checked=False))),
    _table("output", "What a run writes beside the standard outputs.",
           _f("dir", "string", "the run folder", _PATH, default_text="`out/<name>`"),
           _f("vehroute_exit_times", "boolean", "SUMO's vehroute output with exit times",
              default=False),
           _f("compare_paper", "boolean", "print the 1000 m times next to the pure model and "
              "the paper's Table 2", default=False),
           _f("trips", "boolean", "SUMO's tripinfo and per-edge fuel: vehicle-hours and fuel by "
              "type", default=False)),
    _table("rerun", "The Rerun recording of the run.",
           _f("mode", "string", "`off`, `save` (a .rrd in the run folder), `spawn` (a local "
              "viewer) or `connect` (a running viewer at `address`)", default="save",
              choices=ro.MODES),
           _f("address", "string", "for `connect`: `rerun+http://HOST:PORT/proxy`",
              default_text="none"),
           _f("every_n_steps", "integer", "log vehicle points every N steps", default=2,
              low=1),
           _f("series_vehicles", "integer", "how many vehicles (the first to depart) get time "
              "series", default=50, low=0),
           _f("timeout_s", "number", "the longest any wait on Rerun may take", "s",
              default=ro.TIMEOUT_S, low=0.0, low_open=True),
           _f("on_unreachable", "string", "for `connect` with no viewer there: `error` or "
              "`save` the .rrd instead", default="error", choices=ro.ON_UNREACHABLE)),
))


def scenario_settings() -> list[str]:
    """Every scenario key as ``--set`` and sweeps name it (``section.key``, or ``name``)."""
    return [f"{s.name}.{k.name}" for s in SCENARIO.root.fields if s.kind == "table"
            for k in s.fields] + [s.name for s in SCENARIO.root.fields if s.kind != "table"]


def check_setting(key: str, src, where: str, error: type[Exception] = ScenarioError) -> None:
    """A dotted key a sweep or ``--set`` changes must be a scenario setting: its section,
    and for a table its key (deeper parts are the user's: edge ids, vType ids...)."""
    parts = key.split(".")
    top = SCENARIO.root.field(parts[0])
    if top is None or (top.kind == "table" and (len(parts) < 2
                                                or top.field(parts[1]) is None)):
        hint = difflib.get_close_matches(key, scenario_settings(), n=1)
        also = f" (did you mean {hint[0]!r}?)" if hint else ""
        raise error(f"{src}: {where}: {key!r} is not a scenario setting{also}")


def is_table_setting(key: str) -> bool:
    """Settings whose value is itself a table (``iri.override``, ``vehicle.overrides``...)."""
    parts = key.split(".")
    top = SCENARIO.root.field(parts[0])
    sub = top.field(parts[1]) if top is not None and len(parts) == 2 else None
    return top is not None and top.kind == "table" and sub is not None and sub.kind == "map"


def python_types() -> dict:
    """The scenario's keys as ``{section: {key: type}}`` (``scenario_file.SCHEMA``)."""
    def py(f: Field):
        return KINDS[f.kind][2]
    return {f.name: {k.name: py(k) for k in f.fields} if f.kind == "table" else py(f)
            for f in SCENARIO.root.fields}


# -- the sweep file -----------------------------------------------------------------------

_SETTINGS = ("scenario settings as `--set` takes them (`\"sumo.seed\" = 3`, or nested "
             "tables `[set.sumo]`); a table-valued setting (`iri.override`) merges into the "
             "base's")

SWEEP = FileKind("sweep", "Sweep file", "A batch of runs: a base scenario and what varies "
                 "(`sumo-mobility batch`).", _table(
    "", "",
    _f("name", "string", "names the batch", default_text="the file's name without `.toml`",
       checked=False),
    _f("base", "string", "the scenario file every run starts from", _PATH, required=True),
    _f("set", "map", "applied to every run: " + _SETTINGS, default={},
       key_meaning="scenario setting"),
    _f("grid", "map", "every combination of these: each setting with a non-empty list of "
       "values", default={}, key_meaning="scenario setting"),
    _f("variants", "tables", "Named variants, crossed with the grid; two that resolve to the "
       "same scenario are an error", default_text="one run per grid point",
       fields=(_f("name", "string", "the variant's name (distinct)",
                  default_text="`variant<i>`", checked=False),
               _f("scenario", "string", "another base scenario for this variant", _PATH,
                  default_text="`base`"),
               _f("set", "map", "this variant's changes: " + _SETTINGS, default={},
                  key_meaning="scenario setting"))),
    _table("batch", "How the batch runs.",
           _f("timeout_s", "number", "a run taking longer is stopped", "s",
              default_text="none", low=0.0, low_open=True),
           _f("stall_s", "number", "a run whose process shows no sign of life this long is "
              f"killed; at least {STALL_MIN_S:g} s (twice the heartbeat)", "s",
              default=STALL_S, low=STALL_MIN_S)),
))


# -- the prioritisation study -------------------------------------------------------------

#: the keys both kinds of study open with
_STUDY_HEAD = (
    _f("name", "string", "names the study", default_text="the file's name without `.toml`",
       checked=False),
    _f("base", "string", "the scenario of today's network, IRI and demand", _PATH,
       required=True),
)

_CUR = "currency"

PRIORITIZE = FileKind("prioritize", "Prioritisation study file", "Which candidate "
                      "treatments to fund within a budget (`sumo-mobility prioritize`).", _table(
    "", "",
    *_STUDY_HEAD,
    _f("seeds", "array", "the seeds each case runs with (distinct), paired by seed",
       default_text="the base scenario's seed", of=Field("*", "integer", checked=False)),
    _f("set", "map", "changes to the base scenario: " + _SETTINGS, default={},
       key_meaning="scenario setting"),
    _table("period", "The simulated period and how it scales to a year.",
           _f("hours", "number", "the hours of demand the base scenario simulates", "h",
              default=1.0, low=0.0, low_open=True),
           _f("per_year", "number", "how many such periods a year has (500 for 2 peak hours "
              "on 250 working days)", default=1.0, low=0.0, low_open=True)),
    _table("money", "Money values.",
           _f("currency", "string", "the currency's name, in reports", default="EUR",
              checked=False),
           _f("value_of_time_per_vehicle_h", "number", "the value of a vehicle-hour",
              f"{_CUR}/h", default=15.0, low=0.0),
           _f("value_of_time_per_vehicle_h_by_type", "map", "a vehicle type's own value of "
              "a vehicle-hour (types of the demand)", f"{_CUR}/h", default={},
              of=Field("*", "number", low=0.0, checked=False), key_meaning="vType id"),
           _f("fuel_price_per_l", "number", "the price of fuel", f"{_CUR}/l",
              default_text="none: fuel is not valued", low=0.0),
           _f("discount_rate", "number", "the yearly discount rate as a fraction (0.04 for "
              "4 %)", default=0.04, low=-0.5, low_open=True, high=0.5),
           _f("service_life_years", "number", "a treatment's life, unless it gives its own",
              "yr", default=10.0, low=0.0, low_open=True)),
    _table("fuel", "The roughness adjustment of fuel (NCHRP Report 720), for the paper's "
           "readings; the physical mode takes it from its own energy.",
           _f("nchrp720_adjustment", "boolean", "apply it", default=True, checked=False),
           _f("percent_per_m_per_km", "number", "more fuel per m/km of IRI above the "
              "reference", "%/(m/km)", default=2.5, low=0.0),
           _f("percent_per_m_per_km_by_type", "map", "a vehicle type's own percentage",
              "%/(m/km)", default={}, of=Field("*", "number", low=0.0, checked=False),
              key_meaning="vType id"),
           _f("reference_iri_m_per_km", "number", "the IRI at which SUMO's fuel is taken",
              "m/km", default=1.0, low=0.0)),
    _f("budget", "number", "the money there is to spend", _CUR, required=True, low=0.0,
       low_open=True),
    _f("min_bcr", "number", "a treatment below this benefit-cost ratio is never funded (the "
       "package maximises net present value, so at 1 it funds nothing that loses money)",
       default=1.0, low=0.0),
    _f("only_significant", "boolean", "fund only treatments whose benefit's 95 % interval "
       "across seeds lies above zero", default=True),
    _f("treatments", "tables", "The candidates: the edges of `edges`, `corridor` (a corridor "
       "of the base scenario given by edges) and `street` (every edge of that name) get "
       "`iri_after_m_per_km` at `cost`; names distinct, not `base` or `package`",
       required=True, label="name",
       fields=(_f("name", "string", "the treatment's name", required=True, checked=False),
               _f("edges", "array", "edge ids", of=Field("*", "string", checked=False)),
               _f("corridor", "string", "a corridor of the base scenario", checked=False),
               _f("street", "string", "a street name of the network", checked=False),
               _f("iri_after_m_per_km", "number", "the IRI after treatment, not above any "
                  "edge's IRI before", "m/km", required=True, low=0.0),
               _f("cost", "number", "what it costs", _CUR, required=True, low=0.0,
                  low_open=True),
               _f("service_life_years", "number", "its life", "yr",
                  default_text="`money.service_life_years`", low=0.0, low_open=True))),
    _table("batch", "How the study's runs are run.",
           _f("timeout_s", "number", "a run taking longer is stopped", "s",
              default_text="none", low=0.0, low_open=True), closed=False),
))


# -- the programme study ------------------------------------------------------------------

PROGRAMME = FileKind("programme", "Programme study file", "A multi-year works programme on "
                     "sections of a network (`sumo-mobility programme`).", _table(
    "", "",
    *_STUDY_HEAD,
    _f("set", "map", "changes to the base scenario: " + _SETTINGS, default={},
       key_meaning="scenario setting"),
    _f("seeds", "array", "the seeds of the level and check runs (distinct)", default=[1, 2],
       of=Field("*", "integer", checked=False)),
    _f("levels", "array", "the uniform IRI levels the cost curves are drawn from", "m/km",
       default=[1.0, 2.0, 3.0, 4.0, 6.0], of=Field("*", "number", low=0.0,
                                                     high=IRI_MAX_M_PER_KM, checked=False)),
    _f("period_yr", "integer", "the analysis period", "yr", default=10, low=1),
    _f("discount_rate", "number", "the yearly discount rate as a fraction", default=0.06,
       low=-0.5, low_open=True, high=0.5),
    _f("traffic_growth_per_yr", "number", "the yearly growth of traffic as a fraction",
       "1/yr", default=0.0, low=-0.5, low_open=True, high=0.5),
    _f("carry_over", "boolean", "unspent money rolls into the next year", default=True),
    _f("budget_per_yr", "number", "the budget of every year", _CUR,
       default_text="none: give this or `budgets`", low=0.0),
    _f("budgets", "map", "the budget of given years (years 0 .. period_yr - 1), over "
       "`budget_per_yr`", _CUR, default={}, of=Field("*", "number", low=0.0, checked=False),
       key_meaning="year"),
    _f("max_poor_share", "number", "at most this share of lane-km poor in any year",
       default_text="none", low=0.0, high=1.0),
    _f("min_bcr", "number", "a strategy below this benefit-cost ratio is not chosen",
       default=1.0, low=0.0),
    _f("max_works", "integer", "the most works per section in the period", default=1, low=1),
    _f("check_years", "array", "the years whose network is simulated to check the curves (at "
       "least two, within the period)", "yr", default_text="`[0, period_yr // 2]`",
       of=Field("*", "integer", checked=False)),
    _f("periods_per_year", "number", "how many simulated periods a year has", default=500.0,
       low=0.0, low_open=True),
    _f("routine_cost_per_lane_km_yr", "number", "routine maintenance, the same at any IRI",
       f"{_CUR}/(lane km yr)", default=0.0, low=0.0),
    _table("routine_cost", "Routine maintenance that rises with roughness, instead of "
           "`routine_cost_per_lane_km_yr`: linear between the points, flat beyond them.",
           _f("iri_m_per_km", "array", "the IRI of each point (rising)", "m/km",
              required=True, of=Field("*", "number", low=0.0, checked=False)),
           _f("per_lane_km_yr", "array", "the routine cost at each point", f"{_CUR}/(lane km "
              "yr)", required=True, of=Field("*", "number", low=0.0, checked=False))),
    _table("deterioration", "How IRI grows: IRI0 * exp(rate_per_yr * t).",
           _f("rate_per_yr", "number", "the progression rate", "1/yr",
              default=0.0294, default_text="0.0294 (LTPP flexible-pavement fit)", low=0.0),
           closed=False),
    _table("money", "Money values, over road_user_cost.UnitCosts'.",
           _f("currency", "string", "the currency's name, in reports", default="EUR",
              checked=False),
           _f("value_of_time_scale", "number", "every class's value of time times this",
              default=1.0, low=0.0),
           _f("fuel_price_per_l", "number", "the price of fuel", f"{_CUR}/l", default=1.8,
              low=0.0)),
    _f("treatments", "tables", "The works catalogue; names distinct; every key required",
       required=True, label="name",
       fields=(_f("name", "string", "the treatment's name", required=True, checked=False),
               _f("unit_cost_per_m2", "number", "its cost per m² of carriageway",
                  f"{_CUR}/m²", required=True, low=0.0, low_open=True),
               _f("iri_after_m_per_km", "number", "the IRI after it", "m/km", required=True,
                  low=0.0, low_open=True),
               _f("service_life_yr", "number", "its life", "yr", required=True, low=0.0,
                  low_open=True),
               _f("window", "array", "the years it may go in, `[first, last]` inclusive, on "
                  "every section", "yr", default_text="any year",
                  of=Field("*", "integer", checked=False)))),
    _f("sections", "tables", "The sections, each a group of edges (an edge in one section "
       "at most); or `sections_from`", default_text="from `sections_from`", label="name",
       fields=(_f("name", "string", "the section's name (distinct)", required=True,
                  checked=False),
               _f("edges", "array", "its edges (at least one)", required=True,
                  of=Field("*", "string", checked=False)),
               _f("width_m", "number", "the carriageway's width", "m",
                  default_text="lanes × 3.5", low=0.0, low_open=True),
               _f("windows", "map", "this section's own windows, `treatment = [first, "
                  "last]`, over the treatment's `window`", "yr", default={},
                  of=Field("*", "array", of=Field("*", "integer"), checked=False),
                  key_meaning="treatment name"),
               _f("strategies", "array", "this section's strategies, written as the reports "
                  "write them: `\"overlay@2\"`, `\"preventive@0 + overlay@6\"`; do-nothing "
                  "is always one", default_text="every sequence of up to `max_works` works "
                  "from the catalogue", of=Field("*", "string", checked=False)))),
    _f("sections_from", "string", "a prioritisation study file: a section per distinct set of "
       "edges among its treatments", _PATH, default_text="none"),
    _f("conflicts", "array", "pairs of section names that exclude each other's works",
       default=[], of=Field("*", "array", of=Field("*", "string"), checked=False)),
))

KINDS_OF_FILE = (SCENARIO, SWEEP, PRIORITIZE, PROGRAMME)


# -- the docs and the JSON Schema -----------------------------------------------------------

def _toml(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, dict):
        return "{}" if not v else "{ " + ", ".join(f"{k} = {_toml(x)}" for k, x in v.items()) \
            + " }"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    return repr(v)


def _type_text(f: Field) -> str:
    if f.unit == _PATH:
        return "list of paths" if f.kind == "array" else "path"
    if f.kind == "array":
        return f"list of {KINDS[f.of.kind][0]}s" if f.of is not None else "list"
    if f.kind == "map":
        what = f"{KINDS[f.of.kind][0]}" if f.of is not None else "value"
        return f"table: {f.key_meaning or 'name'} → {what}"
    return KINDS[f.kind][0]


def _range_text(f: Field) -> str:
    f = f.of if f.kind in ("array", "map") and f.of is not None and not f.choices else f
    if f.choices:
        return "one of " + ", ".join(f"`{c}`" for c in f.choices)
    lo = None if f.low is None else f"{'>' if f.low_open else '≥'} {f.low:g}"
    hi = None if f.high is None else f"{'<' if f.high_open else '≤'} {f.high:g}"
    if lo and hi and not f.low_open and not f.high_open:
        return f"{f.low:g} … {f.high:g}"
    return ", ".join(x for x in (lo, hi) if x)


def _default_text(f: Field) -> str:
    if f.default_text:
        return f.default_text
    if f.required:
        return "required"
    return "—" if f.default is NONE else f"`{_toml(f.default)}`"


def _row(f: Field, prefix: str) -> str:
    unit = "" if f.unit == _PATH else f.unit
    meaning = f.meaning + (f" ({_PATH})" if f.unit == _PATH else "")
    cells = [f"`{prefix}{f.name}`", _type_text(f), unit, _default_text(f), _range_text(f),
             meaning]
    return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"


_HEAD = "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|"


def _sections(kind: FileKind) -> list[tuple[str, str, list[Field], str]]:
    """(heading, meaning, rows, key prefix) of each table of ``kind``, top level first."""
    top = [f for f in kind.root.fields if f.kind not in ("table", "tables")
           and not (f.kind == "map" and f.of is not None and f.of.kind == "table")]
    out = [("top level", "", top, "")] if top else []

    def walk(f: Field, heading: str, prefix: str) -> None:
        if f.kind == "table":
            closed = "" if f.closed else " Other keys are allowed, and not read."
            out.append((f"[{heading}]", f.meaning + closed, [x for x in f.fields if x.kind !=
                                                              "tables"], prefix))
        elif f.kind == "tables":
            out.append((f"[[{heading}]]", f.meaning, list(f.fields), prefix))
        for sub in f.fields:
            if sub.kind in ("table", "tables"):
                walk(sub, f"{heading}.{sub.name}", f"{prefix}{sub.name}.")
            elif sub.kind == "map" and sub.of is not None and sub.of.kind == "table":
                walk(sub.of, f"{heading}.{sub.name}.<{sub.key_meaning}>", "")

    for f in kind.root.fields:
        if f.kind in ("table", "tables"):
            walk(f, f.name, "")
    return out


def reference_markdown() -> str:
    lines = ["# Scenario, sweep and study files: every key", "",
             "Generated from `sumo_mobility/scenario/schema.py` by "
             "`python -m sumo_mobility.scenario --write docs`; do not edit by hand "
             "(`tests/test_schema.py` fails when this file is stale). Editors can check a "
             "file against the JSON Schema in `docs/schema/`.", "",
             "Every table is closed unless it says otherwise: a key it doesn't list is an "
             "error naming the key most likely meant. Paths are relative to the file that "
             "gives them. A default of — means the key is optional and absent by default.",
             ""]
    for kind in KINDS_OF_FILE:
        lines += [f"## {kind.title} (`docs/schema/{kind.name}.schema.json`)", "",
                  kind.meaning, ""]
        for heading, meaning, rows, prefix in _sections(kind):
            lines += [f"### {kind.name}: {heading}", ""]
            if meaning:
                lines += [meaning, ""]
            lines += [_HEAD] + [_row(f, prefix) for f in rows] + [""]
    return "\n".join(lines)


def _json_node(f: Field) -> dict:
    node: dict[str, Any] = {}
    text = f.meaning + (f" ({_PATH})" if f.unit == _PATH else f" [{f.unit}]" if f.unit
                        else "")
    if text:
        node["description"] = text
    node["type"] = KINDS[f.kind][1]
    if f.choices:
        node["enum"] = list(f.choices)
    for bound, key, open_key in ((f.low, "minimum", "exclusiveMinimum"),
                                 (f.high, "maximum", "exclusiveMaximum")):
        if bound is not None:
            node[open_key if (f.low_open if key == "minimum" else f.high_open) else key] = bound
    if f.default is not NONE:
        node["default"] = f.default
    if f.kind == "array" and f.of is not None:
        node["items"] = _json_node(f.of)
    elif f.kind == "map":
        node["additionalProperties"] = _json_node(f.of) if f.of is not None else True
    elif f.kind in ("table", "tables"):
        obj: dict[str, Any] = {"type": "object",
                               "properties": {x.name: _json_node(x) for x in f.fields}}
        required = [x.name for x in f.fields if x.required]
        if required:
            obj["required"] = required
        if f.closed:
            obj["additionalProperties"] = False
        if f.kind == "table":
            node.update(obj)
        else:
            node["items"] = obj
    return node


def json_schema(kind: FileKind) -> dict:
    node = _json_node(kind.root)
    node.pop("description", None)
    return {"$schema": "https://json-schema.org/draft/2020-12/schema",
            "title": f"sumo_mobility {kind.title.lower()}",
            "description": kind.meaning + " Generated from sumo_mobility/scenario/schema.py.",
            **node}


def generated(docs: Path) -> dict[Path, str]:
    """Every generated file under ``docs`` and its text."""
    out = {docs / "scenario-reference.md": reference_markdown()}
    for kind in KINDS_OF_FILE:
        out[docs / "schema" / f"{kind.name}.schema.json"] = \
            json.dumps(json_schema(kind), indent=2, ensure_ascii=False) + "\n"
    return out


def stale(docs: Path) -> list[Path]:
    """The generated files under ``docs`` that are missing or differ from the schema."""
    return [p for p, text in generated(docs).items()
            if not p.is_file() or p.read_text(encoding="utf-8") != text]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m sumo_mobility.scenario",
                                 description="write or check the reference docs and JSON "
                                             "Schemas generated from the file schema")
    group = ap.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", metavar="DOCS", type=Path, help="write them under DOCS")
    group.add_argument("--check", metavar="DOCS", type=Path,
                       help="exit 1 if those under DOCS are stale")
    args = ap.parse_args(argv)
    if args.write is not None:
        for path, text in generated(args.write).items():
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8")
            print(f"wrote {path}")
        return 0
    old = stale(args.check)
    for path in old:
        print(f"{path}: stale; run python -m sumo_mobility.scenario --write "
              f"{args.check}", file=sys.stderr)
    return 1 if old else 0


if __name__ == "__main__":
    sys.exit(main())
