"""Scenario files (TOML) → validated, frozen :class:`Scenario`.

Paths in a scenario file are relative to the file.  Every key is checked: a typo
or an unknown key is an error that names it (and suggests the likely one).  The keys and
their types are those :data:`.schema.SCENARIO` declares (the reference docs come from it);
this module checks the values: files that must exist, presets, ranges with their reasons,
the user's .sumocfg, corridors.
"""

from __future__ import annotations

import copy
import difflib
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

if sys.version_info >= (3, 11):
    import tomllib
else:  # Python 3.10
    import tomli as tomllib

from ..model import presets
from ..model.params import ModelParams
from . import schema, sumocfg
from .rerun_options import RerunOptions
from .schema import PEDAL_MAX_N, PEDAL_MODES, STEP_RANGE_S, ScenarioError  # noqa: F401

#: memory a running vehicle takes in SUMO and in our arrays, generously [bytes]
BYTES_PER_VEHICLE = 64 * 1024


@dataclass(frozen=True)
class Corridor:
    """A named, ordered list of edges; or from- and to-edges with the route between them."""

    name: str
    edges: tuple = ()
    from_edge: str | None = None
    to_edge: str | None = None


@dataclass(frozen=True)
class VehicleSpec:
    preset: str = "paper"
    overrides: tuple = ()  # (name, value) pairs, flat ModelParams / PhysicalParams names

    @property
    def physical(self) -> bool:
        return presets.is_physical(self.preset)

    @property
    def vehicle_class(self) -> str | None:
        """The physical class the preset names (``physical_bus``), or None."""
        return presets.PHYSICAL_CLASSES.get(self.preset)

    def model(self, vehicle_class: str | None = None):
        return presets.get(self.preset, vehicle_class, **dict(self.overrides))


@dataclass(frozen=True)
class Scenario:
    """Everything one run needs; a run is a function of this and nothing else."""

    name: str
    source: Path | None
    net: Path
    routes: tuple
    additional: tuple = ()
    sumocfg: Path | None = None
    # SUMO's options as the run will have them: the scenario file's, else the config's,
    # else SUMO's defaults (None: SUMO's default, which is not a fixed value here)
    step_length_s: float = 1.0
    begin_s: float = 0.0
    end_s: float | None = None  # None: until every vehicle has left (SUMO's default)
    seed: int | None = None  # None: SUMO's default seed
    time_to_teleport_s: float = 300.0
    demand_scale: float = 1.0  # SUMO's --scale: every vehicle and flow in the demand, times this
    #: the Scenario fields the scenario file (or --set) sets: only these are passed to SUMO,
    #: everything else comes from the .sumocfg as plain ``sumo -c`` reads it
    explicit: frozenset = frozenset()
    #: every option the .sumocfg sets, file options resolved ((name, value) pairs)
    config_options: tuple = ()
    sumo_args: tuple = ()
    iri_csv: Path | None = None
    iri_default_m_per_km: float | None = None
    iri_scale: float = 1.0
    iri_override: tuple = ()  # (edge_id, value)
    iri_uniform_m_per_km: float | None = None  # every edge at this IRI (override still wins)
    #: the IRI of a good road [m/km]: the physical mode drives as plain SUMO does there
    iri_reference_m_per_km: float = 1.0
    #: extra vClass → physical class (or "sumo") pairs, beside the built-in vClass rule
    vehicle_classes: tuple = ()
    vehicle: VehicleSpec = field(default_factory=VehicleSpec)
    vehicle_types: tuple = ()  # (vtype id, VehicleSpec)
    pedal_mode: str = "constant"
    pedal_force_N: float = 100.0
    pedal_types: tuple = ()  # (vtype id, force [N])
    driver_gain_N_per_m_s: float = 40.0
    pedal_max_N: float = 200.0
    controller: bool = True
    corridors: tuple = ()
    output_dir: Path | None = None
    vehroute_exit_times: bool = False
    compare_paper: bool = False
    trips: bool = False  # SUMO's tripinfo and per-edge fuel: vehicle-hours and fuel by type
    rerun: RerunOptions = field(default_factory=RerunOptions)

    def model_for_type(self, vtype: str) -> ModelParams:
        return dict(self.vehicle_types).get(vtype, self.vehicle).model()

    def spec_for_type(self, vtype: str) -> tuple[VehicleSpec, bool]:
        """The vehicle spec of a vType and whether the scenario names the vType itself."""
        types = dict(self.vehicle_types)
        return (types[vtype], True) if vtype in types else (self.vehicle, False)


#: the keys of a scenario file and their Python types, ``{section: {key: type}}``, from the
#: schema (:mod:`.schema` declares every key, its unit, default and meaning)
SCHEMA = schema.python_types()


def _where(src, key):
    return f"{src}: {key}"


def _typed(value, kind, src, key):
    """``value`` as ``kind`` (float, int, str...), else an error naming the file, key, value."""
    name = {float: "number", int: "integer", str: "string", bool: "boolean", list: "array",
            dict: "table"}[kind]
    return schema.typed(value, name, src, key, convert=True)


def _validate(raw: dict, src) -> None:
    """Every key and type (numbers made floats); the checks of values follow in from_dict."""
    schema.SCENARIO.validate(raw, src, convert=True)


def _path(base: Path, value: str, src, key: str, must_exist: bool = True) -> Path:
    p = (base / value).resolve()
    if must_exist and not p.exists():
        raise ScenarioError(f"{_where(src, key)}: file {value!r} not found (looked at {p})")
    return p


#: Scenario field → (the SUMO option it sets, its type, SUMO's default)
SUMO_OPTIONS = {"step_length_s": ("step-length", float, 1.0), "begin_s": ("begin", float, 0.0),
                "end_s": ("end", float, None), "seed": ("seed", int, None),
                "time_to_teleport_s": ("time-to-teleport", float, 300.0),
                "demand_scale": ("scale", float, 1.0)}
#: scenario keys of [sumo] → Scenario fields
SUMO_KEYS = {"step_length_s": "step_length_s", "begin_s": "begin_s", "end_s": "end_s",
             "seed": "seed", "time_to_teleport_s": "time_to_teleport_s",
             "demand_scale": "demand_scale"}


def _from_sumocfg(cfg: Path, src) -> dict:
    """The options of a .sumocfg, file options resolved; net, routes and additional as paths."""
    try:
        options = sumocfg.read_config(cfg)
    except sumocfg.ConfigError as exc:
        raise ScenarioError(f"{exc} (the sumo.config of {src})") from exc
    out: dict[str, Any] = {"options": options}
    for opt, key in (("route-files", "routes"), ("additional-files", "additional")):
        if opt in options:
            out[key] = [Path(v) for v in options[opt].split(",") if v.strip()]
    if "net-file" not in options:
        raise ScenarioError(f"{cfg}: has no <net-file> (referenced from {src})")
    out["net"] = Path(options["net-file"])
    return out


def _sumo_values(sumo: dict, config: dict, src, cfg=None) -> tuple[dict, frozenset]:
    """Each SUMO option's value for the run, and which of them the scenario file sets."""
    values, explicit = {}, set()
    for key, field_name in SUMO_KEYS.items():
        opt, kind, default = SUMO_OPTIONS[field_name]
        if key in sumo:
            values[field_name] = kind(sumo[key])
            explicit.add(field_name)
        elif opt in config:
            raw = config[opt]
            try:
                values[field_name] = kind(float(raw)) if kind is int else kind(raw)
            except ValueError:
                raise ScenarioError(f"{cfg}: <{opt} value={raw!r}/> is not a number (the "
                                    f"sumo.config of {src}); fix it there, or set "
                                    f"sumo.{key} in the scenario") from None
        else:
            values[field_name] = default
    if values["end_s"] is not None and values["end_s"] < 0:
        values["end_s"] = None  # SUMO's -1: no end
    return values, frozenset(explicit)


def _vehicle_spec(table: dict, src, key: str) -> VehicleSpec:
    """A preset and its overrides (their keys and types checked by the schema)."""
    preset = table.get("preset", "paper")
    if not isinstance(preset, str) or preset not in presets.all_names():
        hint = difflib.get_close_matches(str(preset), presets.all_names(), n=1)
        also = f" (did you mean {hint[0]!r}?)" if hint else ""
        raise ScenarioError(f"{_where(src, key + '.preset')}: unknown vehicle preset "
                            f"{preset!r}{also}; known: {presets.all_names()}")
    overrides = table.get("overrides") or {}
    if not isinstance(overrides, dict):
        raise ScenarioError(f"{_where(src, key + '.overrides')} must be a table, "
                            f"got {overrides!r}")
    spec = VehicleSpec(preset=preset, overrides=tuple(sorted(overrides.items())))
    try:
        spec.model()
    except ValueError as exc:
        raise ScenarioError(f"{_where(src, key + '.overrides')}: {exc}") from exc
    return spec


def _vehicle_classes(table: dict, src) -> tuple:
    from ..model.params import VEHICLE_CLASSES
    allowed = (*VEHICLE_CLASSES, "sumo")
    out = []
    for vclass, cls in (table or {}).items():
        if cls not in allowed:
            raise ScenarioError(f"{_where(src, f'vehicle.classes.{vclass}')} must be one of "
                                f"{list(allowed)}, got {cls!r}")
        out.append((str(vclass), cls))
    return tuple(sorted(out))


def _name(value, src) -> str:
    """A scenario name is a plain file name: it names the output folder."""
    text = str(value)
    if not text or text in (".", "..") or any(c in text for c in '/\\\0') \
            or text != text.strip():
        raise ScenarioError(f"{_where(src, 'name')} must be a plain file name (it names the "
                            f"output folder), got {value!r}")
    return text


def _rerun_table(table: dict, src) -> dict:
    every = table.get("every_n_steps", 2)
    if isinstance(every, int) and every < 1:
        raise ScenarioError(f"{_where(src, 'rerun.every_n_steps')} must be >= 1, got {every!r}")
    series = table.get("series_vehicles", 0)
    if isinstance(series, int) and series < 0:
        raise ScenarioError(f"{_where(src, 'rerun.series_vehicles')} must be >= 0, "
                            f"got {series!r}")
    return table


def _demand_count(routes) -> float:
    """Vehicles the route files would insert (vehicles, trips, flows over their span)."""
    n = 0.0
    for path in routes:
        for _, el in ET.iterparse(str(path), events=("start",)):
            if el.tag in ("vehicle", "trip", "person"):
                n += 1
            elif el.tag == "flow":
                if el.get("number"):
                    n += float(el.get("number"))
                else:
                    span = float(el.get("end", 3600)) - float(el.get("begin", 0))
                    for key, per_s in (("vehsPerHour", 1 / 3600), ("perHour", 1 / 3600),
                                       ("period", None), ("probability", 1.0)):
                        if el.get(key):
                            v = float(el.get(key).split("(")[-1].rstrip(")")) \
                                if key == "period" and "(" in el.get(key) else float(el.get(key))
                            n += span / v if per_s is None else span * v * per_s
                            break
            el.clear()
    return n


def _check_demand_memory(routes, scale: float, src) -> None:
    """A scaled demand must fit in half the memory: vehicles × scale × bytes per vehicle."""
    try:
        vehicles = _demand_count(routes) * scale
    except (ET.ParseError, ValueError, OSError):
        return  # SUMO reports a bad route file itself
    avail = _available_memory()
    need = vehicles * BYTES_PER_VEHICLE
    if avail and need > avail / 2:
        raise ScenarioError(
            f"{_where(src, 'sumo.demand_scale')}={scale!r} asks for about {vehicles:,.0f} "
            f"vehicles, which need about {need / 2**30:.1f} GiB at "
            f"{BYTES_PER_VEHICLE // 1024} KiB each; half this machine's available memory is "
            f"{avail / 2**31:.1f} GiB: lower the scale")


def _available_memory() -> int | None:
    try:
        for line in open("/proc/meminfo"):
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    except OSError:
        return None
    return None


def _reference_iri(value, src) -> float:
    if not 0.0 <= value <= 20.0:
        raise ScenarioError(f"{_where(src, 'iri.reference_m_per_km')} must be within 0..20 m/km "
                            f"(a good road is about 1), got {value!r}")
    return value


def _corridors(items, src) -> tuple:
    if not items and isinstance(items, list):
        raise ScenarioError(f"{src}: corridors = [] names no corridor; add [[corridors]] "
                            f"tables (name and edges), or leave the key out")
    out, seen = [], set()
    for i, c in enumerate(items):
        key = f"corridors[{i}]"  # a table of known keys: the schema checked it
        name = c.get("name")
        if not name:
            raise ScenarioError(f"{_where(src, key)}: needs a 'name'")
        if name in seen:
            raise ScenarioError(f"{_where(src, key)}: corridor name {name!r} used twice")
        seen.add(name)
        edges = tuple(map(str, c.get("edges", ())))
        if edges and ("from" in c or "to" in c):
            raise ScenarioError(f"{_where(src, key)}: give 'edges' or 'from'/'to', not both")
        if not edges and not ("from" in c and "to" in c):
            raise ScenarioError(f"{_where(src, key)}: needs 'edges' or both 'from' and 'to'")
        out.append(Corridor(name, edges, c.get("from"), c.get("to")))
    return tuple(out)


def from_dict(raw: dict, base: Path, src="<scenario>") -> Scenario:
    raw = copy.deepcopy(raw)
    _validate(raw, src)
    sumo = raw.get("sumo", {})
    cfg = None
    fromcfg: dict[str, Any] = {}
    if "config" in sumo:
        cfg = _path(base, sumo["config"], src, "sumo.config")
        fromcfg = _from_sumocfg(cfg, src)
    if "net" in sumo:
        net = _path(base, sumo["net"], src, "sumo.net")
    elif "net" in fromcfg:
        net = fromcfg["net"].resolve()
    else:
        raise ScenarioError(f"{src}: needs sumo.net or sumo.config")
    if "routes" in sumo:
        routes = tuple(_path(base, r, src, "sumo.routes") for r in sumo["routes"])
    else:
        routes = tuple(p.resolve() for p in fromcfg.get("routes", ()))
    if not routes:
        raise ScenarioError(f"{src}: no route files (sumo.routes or the config's route-files)")
    for r in routes:
        if not r.exists():
            raise ScenarioError(f"{src}: route file {r} not found")
    additional = tuple(_path(base, a, src, "sumo.additional") for a in sumo["additional"]) \
        if "additional" in sumo else tuple(p.resolve() for p in fromcfg.get("additional", ()))

    values, explicit = _sumo_values(sumo, fromcfg.get("options", {}), src, cfg)
    step, begin, end = values["step_length_s"], values["begin_s"], values["end_s"]
    if not STEP_RANGE_S[0] <= step <= STEP_RANGE_S[1]:
        raise ScenarioError(f"{_where(src, 'sumo.step_length_s')} must be within "
                            f"{STEP_RANGE_S[0]:g}..{STEP_RANGE_S[1]:g} s (SUMO's car-following "
                            f"models are made for steps of a few tenths to one second), "
                            f"got {step!r}")
    if end is not None and not end > begin:
        raise ScenarioError(f"{_where(src, 'sumo.end_s')}={end!r} must be after begin_s={begin!r}")
    demand = values["demand_scale"]
    if not demand >= 0:
        raise ScenarioError(f"{_where(src, 'sumo.demand_scale')} must be >= 0, got {demand!r}")
    if demand > 1.0:
        _check_demand_memory(routes, demand, src)
    iri = raw.get("iri", {})
    veh = raw.get("vehicle", {})
    vehicle = _vehicle_spec({k: v for k, v in veh.items() if k not in ("types", "classes")},
                            src, "vehicle")
    types = tuple(sorted((str(t), _vehicle_spec(spec, src, f"vehicle.types.{t}"))
                         for t, spec in (veh.get("types") or {}).items()))
    pedal = raw.get("pedal", {})
    mode = pedal.get("mode", "constant")
    if mode not in PEDAL_MODES:
        raise ScenarioError(f"{_where(src, 'pedal.mode')} must be one of {PEDAL_MODES}, "
                            f"got {mode!r}")
    pmax = pedal.get("max_N", 200.0)
    if not 1.0 <= pmax <= PEDAL_MAX_N:
        raise ScenarioError(f"{_where(src, 'pedal.max_N')} must be within 1..{PEDAL_MAX_N:g} N "
                            f"(a driver's leg; the bank holds one exact step per newton), "
                            f"got {pmax!r}")
    gain = pedal.get("driver_gain_N_per_m_s", 40.0)
    if not 0.0 < gain <= 10_000.0:
        raise ScenarioError(f"{_where(src, 'pedal.driver_gain_N_per_m_s')} must be within "
                            f"0..10000 N/(m/s), got {gain!r}")
    force = pedal.get("force_N", 100.0)
    ptypes = tuple(sorted((str(t), _typed(v, float, src, f"pedal.types.{t}"))
                          for t, v in (pedal.get("types") or {}).items()))
    for key, v in [("pedal.force_N", force)] + [(f"pedal.types.{t}", v) for t, v in ptypes]:
        if not 0 <= v <= pmax:
            raise ScenarioError(f"{_where(src, key)} must be within 0..{pmax:g} N, got {v!r}")
    out = raw.get("output", {})
    try:
        scenario = Scenario(
            name=_name(raw.get("name", Path(str(src)).stem), src),
            source=Path(src) if src else None,
            net=net, routes=routes, additional=additional, sumocfg=cfg,
            step_length_s=step, begin_s=begin, end_s=end, seed=values["seed"],
            time_to_teleport_s=values["time_to_teleport_s"], demand_scale=demand,
            explicit=explicit,
            config_options=tuple(sorted(fromcfg.get("options", {}).items())),
            sumo_args=tuple(map(str, sumo.get("args", ()))),
            iri_csv=_path(base, iri["csv"], src, "iri.csv") if "csv" in iri else None,
            iri_default_m_per_km=iri.get("default_m_per_km"),
            iri_scale=iri.get("scale", 1.0),
            iri_override=tuple(sorted((str(k), v) for k, v in (iri.get("override") or {}).items())),
            iri_uniform_m_per_km=iri.get("uniform_m_per_km"),
            iri_reference_m_per_km=_reference_iri(iri.get("reference_m_per_km", 1.0), src),
            vehicle_classes=_vehicle_classes(veh.get("classes"), src),
            vehicle=vehicle, vehicle_types=types, pedal_mode=mode, pedal_force_N=force,
            pedal_types=ptypes,
            driver_gain_N_per_m_s=pedal.get("driver_gain_N_per_m_s", 40.0), pedal_max_N=pmax,
            controller=raw.get("controller", {}).get("enabled", True),
            corridors=_corridors(raw["corridors"], src) if "corridors" in raw else (),
            output_dir=_path(base, out["dir"], src, "output.dir", must_exist=False)
            if "dir" in out else None,
            vehroute_exit_times=out.get("vehroute_exit_times", False),
            compare_paper=out.get("compare_paper", False),
            trips=out.get("trips", False),
            rerun=RerunOptions(**_rerun_table(raw.get("rerun", {}), src)))
    except ScenarioError:
        raise  # already names the file
    except ValueError as exc:
        raise ScenarioError(f"{src}: {exc}") from exc
    return scenario


def parse_set(assignments) -> list[tuple[str, Any]]:
    """``key=value`` strings (values read as TOML, else taken as text)."""
    out = []
    for a in assignments or ():
        if "=" not in a:
            raise ScenarioError(f"--set {a!r}: expected key=value")
        key, text = a.split("=", 1)
        try:
            value = tomllib.loads(f"v = {text}")["v"]
        except tomllib.TOMLDecodeError:
            value = text
        out.append((key.strip(), value))
    return out


def _apply_set(raw: dict, key: str, value, src) -> None:
    parts = key.split(".")
    node = raw
    for p in parts[:-1]:
        node = node.setdefault(p, {})
        if not isinstance(node, dict):
            raise ScenarioError(f"--set {key}: {p!r} is not a table in {src}")
    if isinstance(value, dict) and isinstance(node.get(parts[-1]), dict):
        node[parts[-1]] = {**node[parts[-1]], **value}  # a table adds to the file's table
    else:
        node[parts[-1]] = value


def read_toml(path, what: str = "scenario") -> dict:
    """A TOML file as a table; a missing or malformed file is an error naming it."""
    path = Path(path)
    if not path.is_file():
        raise ScenarioError(f"{path}: {what} file not found")
    try:
        return tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML ({exc})") from exc


def load(path, overrides=()) -> Scenario:
    """Read a scenario file; ``overrides`` are (dotted key, value) pairs applied first."""
    path = Path(path)
    raw = read_toml(path)
    for key, value in overrides:
        _apply_set(raw, key, value, path)
    return from_dict(raw, path.parent.resolve(), src=path)


def with_changes(s: Scenario, **changes) -> Scenario:
    names = {f.name for f in fields(Scenario)}
    bad = sorted(set(changes) - names)
    if bad:
        raise ScenarioError(f"unknown scenario field(s): {bad}")
    sumo_set = set(changes) & set(SUMO_OPTIONS)
    if sumo_set:  # a SUMO option changed here is the scenario's own, passed to SUMO
        changes["explicit"] = s.explicit | sumo_set
    return replace(s, **changes)
