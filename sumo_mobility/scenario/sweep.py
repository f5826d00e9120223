"""Sweep files (TOML) → a plan of runs, each with a stable id.  No processes, no SUMO.

A sweep names a base scenario and what varies::

    name = "sweep_corridor"
    base = "urban_corridor.toml"          # relative to this file

    [set]                                 # applied to every run
    "rerun.mode" = "off"

    [grid]                                # every combination of these
    "iri.scale" = [0.5, 1.0, 1.5]
    "sumo.seed" = [1, 2, 3]

    [[variants]]                          # and/or named variants (crossed with the grid)
    name = "resurfaced"
    scenario = "urban_corridor_resurfaced.toml"   # optional: another base
    set = { "iri.override" = { E2 = 2.0 } }

Keys are scenario keys as ``--set`` takes them (``section.key``); any scenario setting can
vary.  A run's id is a hash of its resolved scenario (every setting, paths relative to the
sweep file, and the content of the files it reads), so the same run is recognised across
invocations and machines, and editing an input file makes it a new run.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import os
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from . import scenario_file as scn
from . import schema
from .scenario_file import ScenarioError
from .schema import HEARTBEAT_S, STALL_MIN_S, STALL_S  # noqa: F401  (declared with the keys)

#: the keys of a sweep file, of a variant and of [batch] (:data:`.schema.SWEEP` declares them)
SWEEP_KEYS = tuple(f.name for f in schema.SWEEP.root.fields)
VARIANT_KEYS = tuple(f.name for f in schema.SWEEP.field("variants").fields)
BATCH_KEYS = {f.name: float for f in schema.SWEEP.field("batch").fields}
#: a batch runs without Rerun logs unless the sweep asks for them
BATCH_DEFAULTS = (("rerun.mode", "off"),)


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep: a base scenario file and the changes made to it."""

    run_id: str
    index: int  # position in the sweep's plan
    variant: str
    settings: tuple  # (key, value): what this run varies, as table columns
    base: str  # the base scenario file, absolute
    overrides: tuple  # (key, value): everything applied to the base, in order
    error: str | None = None  # the scenario could not be resolved

    def scenario(self) -> scn.Scenario:
        return scn.load(self.base, self.overrides)

    def to_json(self) -> dict:
        return {"run_id": self.run_id, "index": self.index, "variant": self.variant,
                "settings": [list(kv) for kv in self.settings], "base": self.base,
                "overrides": [list(kv) for kv in self.overrides], "error": self.error}

    @classmethod
    def from_json(cls, d: dict) -> "RunSpec":
        return cls(d["run_id"], d["index"], d["variant"],
                   tuple(tuple(kv) for kv in d["settings"]), d["base"],
                   tuple(tuple(kv) for kv in d["overrides"]), d.get("error"))


@dataclass(frozen=True)
class Sweep:
    name: str
    source: Path
    runs: tuple
    varied: tuple  # the setting keys that vary, in order (table columns)
    timeout_s: float | None = None
    stall_s: float = STALL_S
    #: every (variant, settings, run id) planned; with shared duplicates, several name one run
    members: tuple = ()


def _is_table_setting(key: str) -> bool:
    """Settings whose value is itself a table (``iri.override``, ``vehicle.overrides``...)."""
    return schema.is_table_setting(key)


def _flatten(table: dict, prefix: str = "") -> list[tuple[str, Any]]:
    """Nested TOML tables → dotted keys, down to a setting; a table-valued setting keeps
    its table (merged into the base's, so edge ids with dots in them survive)."""
    out = []
    for k, v in table.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v and not _is_table_setting(key):
            out += _flatten(v, key + ".")
        else:
            out.append((key, v))
    return out


def _check_key(key: str, src, where: str) -> None:
    schema.check_setting(key, src, where)


def file_sha256(path: Path, cache: dict) -> str:
    """The SHA-256 of a file's content (hex), cached by path, size and modification time."""
    st = path.stat()
    key = (str(path), st.st_size, st.st_mtime_ns)
    if key not in cache:
        h = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        cache[key] = h.hexdigest()
    return cache[key]


def _hash_file(path: Path, cache: dict) -> str:
    return file_sha256(path, cache)[:16]


def canonical(s: scn.Scenario, root: Path, cache: dict | None = None) -> dict:
    """A scenario as plain JSON: paths relative to ``root``, with their files' hashes."""
    cache = {} if cache is None else cache

    def plain(v):
        if isinstance(v, Path):
            rel = Path(os.path.relpath(v, root)).as_posix()
            return {"path": rel, "sha256": _hash_file(v, cache)} if v.is_file() else rel
        if isinstance(v, (tuple, list)):
            return [plain(x) for x in v]
        if isinstance(v, (set, frozenset)):  # in an order that doesn't change per process
            return sorted((plain(x) for x in v), key=lambda x: json.dumps(x, default=str))
        if hasattr(v, "__dataclass_fields__"):
            return {f.name: plain(getattr(v, f.name)) for f in fields(v)}
        return v

    return {f.name: plain(getattr(s, f.name)) for f in fields(s)
            if f.name not in ("source", "output_dir", "config_options")}


def run_id(s: scn.Scenario, root: Path, cache: dict | None = None) -> str:
    text = json.dumps(canonical(s, root, cache), sort_keys=True, default=str)
    return "r" + hashlib.sha256(text.encode()).hexdigest()[:12]


def _grid(raw: dict, src) -> tuple[list, list]:
    grid = _flatten(raw.get("grid") or {})
    for key, values in grid:
        _check_key(key, src, "grid")
        if not isinstance(values, list) or not values:
            raise ScenarioError(f"{src}: grid.{key} must be a non-empty list of values, "
                                f"got {values!r}")
    keys = [k for k, _ in grid]
    return keys, [dict(zip(keys, combo)) for combo in itertools.product(*(v for _, v in grid))]


def _variants(raw: dict, src, base: Path) -> list:
    items = raw.get("variants") or [{"name": ""}]
    out, seen = [], set()
    for i, v in enumerate(items):
        where = f"variants[{i}]"
        name = str(v.get("name", f"variant{i}"))
        if name in seen:
            raise ScenarioError(f"{src}: {where}: variant name {name!r} used twice")
        seen.add(name)
        changes = _flatten(v.get("set") or {})
        for key, _ in changes:
            _check_key(key, src, f"{where}.set")
        path = (src.parent / v["scenario"]).resolve() if "scenario" in v else base
        if not path.is_file():
            raise ScenarioError(f"{src}: {where}.scenario: file {v['scenario']!r} not found "
                                f"(looked at {path})")
        out.append((name, path, changes))
    return out


def load(path, set_values=()) -> Sweep:
    """Read a sweep file; ``set_values`` are (key, value) pairs applied to every run last."""
    src = Path(path)
    return from_dict(scn.read_toml(src, "sweep"), src, set_values)


def from_dict(raw: dict, src: Path, set_values=(), share_duplicates: bool = False) -> Sweep:
    """A sweep from its parsed table; paths are relative to ``src``'s folder.

    Two variants that resolve to the same scenario are an error, unless
    ``share_duplicates``: then they share one run (``Sweep.members`` lists both)."""
    src = Path(src)
    schema.SWEEP.validate(raw, src)  # every key and type; the values are checked below
    if "base" not in raw:
        raise ScenarioError(f"{src}: needs 'base', the scenario file the runs start from")
    base = (src.parent / raw["base"]).resolve()
    if not base.is_file():
        raise ScenarioError(f"{src}: base: file {raw['base']!r} not found (looked at {base})")
    batch = raw.get("batch") or {}
    for key in BATCH_KEYS:
        v = batch.get(key)
        if v is not None and (isinstance(v, bool) or not isinstance(v, (int, float))
                              or not v > 0 or v == float("inf")):
            raise ScenarioError(f"{src}: batch.{key} must be a number of seconds > 0, "
                                f"got {v!r}")
    stall = batch.get("stall_s")
    if stall is not None and stall < STALL_MIN_S:
        raise ScenarioError(f"{src}: batch.stall_s must be at least {STALL_MIN_S:g} s (twice "
                            f"the {HEARTBEAT_S:g} s at which a run's process beats), got "
                            f"{stall!r}")
    timeout = batch.get("timeout_s")
    common = _flatten(raw.get("set") or {})
    for key, _ in common:
        _check_key(key, src, "set")
    for key, _ in set_values:
        _check_key(key, src, "--set")
    grid_keys, points = _grid(raw, src)
    variants = _variants(raw, src, base)
    varied = list(grid_keys)
    for _, _, changes in variants:
        varied += [k for k, _ in changes if k not in varied]
    runs: list[RunSpec] = []
    ids: dict[str, str] = {}
    cache: dict = {}
    members: list[tuple] = []
    for (vname, vbase, vchanges), point in itertools.product(variants, points):
        overrides = tuple(BATCH_DEFAULTS) + tuple(common) + tuple(vchanges) \
            + tuple(point.items()) + tuple(set_values)
        settings = tuple((k, dict(overrides).get(k)) for k in varied)
        label = vname or ", ".join(f"{k}={v}" for k, v in point.items()) or "run"
        try:
            rid, error = run_id(scn.load(vbase, overrides), src.parent.resolve(), cache), None
        except ScenarioError as exc:  # recorded as a failed run; the others go on
            text = json.dumps([str(vbase), overrides], default=str)
            rid = "r" + hashlib.sha256(text.encode()).hexdigest()[:12]
            error = f"{src}: run {label!r}: {exc}"
        members.append((vname, settings, rid))
        if rid in ids:
            if share_duplicates:
                continue
            raise ScenarioError(f"{src}: runs {ids[rid]!r} and {label!r} resolve to the same "
                                "scenario; a sweep must not repeat a run")
        ids[rid] = label
        runs.append(RunSpec(rid, len(runs), vname, settings, str(vbase), overrides, error))
    return Sweep(str(raw.get("name", src.stem)), src, tuple(runs), tuple(varied),
                 float(timeout) if timeout is not None else None,
                 float(batch.get("stall_s", STALL_S)), tuple(members))
