"""Survey files read for matching: CSV (points, per-OSM-way tables, segments along edges)
in chunks, and GIS files (GeoJSON, GeoPackage: points or lines, any CRS) through geopandas
and pyogrio, with IRI in m/km or in/mi.

A survey is held as a few numbers per point (about 40 bytes), never as the file's full
table: a CSV is read :data:`CSV_CHUNK_ROWS` rows at a time with only the columns matching
needs, a GIS file :data:`GIS_CHUNK_FEATURES` features at a time.  Every bad input is a
:class:`NetworkError` naming the file, the line or feature, the column and the value.
docs/surveys.md describes the formats.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from .edges import IRI_MAX_M_PER_KM, NetworkError
from .iri import read_csv_checked
from .survey import checked_iri

#: 1 in/mi in m/km: 0.0254 m per 1.609344 km (both exact by definition)
M_PER_KM_PER_IN_PER_MI = 0.0254 / 1.609344
IRI_UNITS = {"m/km": 1.0, "in/mi": M_PER_KM_PER_IN_PER_MI}
#: the IRI columns recognised by name, and their unit
IRI_COLUMNS = {"iri_m_per_km": "m/km", "iri_in_per_mi": "in/mi"}
#: rows of a survey CSV read at a time: bounds the memory of the raw table [-]
CSV_CHUNK_ROWS = 200_000
#: features of a GIS file read at a time [-]
GIS_CHUNK_FEATURES = 100_000
#: other names surveys give the coordinate columns
POINT_SYNONYMS = {"latitude": "lat", "longitude": "lon", "Latitude": "lat", "Longitude": "lon",
                  "lng": "lon", "long": "lon", "X": "x", "Y": "y"}
GIS_SUFFIXES = (".geojson", ".json", ".gpkg")
SURVEY_FORMATS = ("a survey is a CSV of points (lat/lon, or x/y in the network's "
                  "coordinates), of OSM ways (osm_way_id) or of segments along edges (edges, "
                  "from_m, to_m), or a GeoJSON/GeoPackage of points or lines, each with an "
                  "IRI column (iri_m_per_km or iri_in_per_mi, or --iri-column with "
                  "--iri-unit); see docs/surveys.md")
GIS_EXTRA = "pip install 'sumo-mobility[gis]'"


@dataclass(frozen=True)
class Survey:
    """A survey file as matching needs it; IRI always in m/km.

    ``kind`` is ``points`` (``table``: lat/lon or x/y, iri_m_per_km, maybe trip and
    trip_dist_m), ``lines`` (``lines``: WGS84 (lon, lat) arrays [deg], ``iri``), ``ways``
    (``table``: osm_way_id, iri_m_per_km) or ``ranges`` (``table``: edges, from_m, to_m,
    iri_m_per_km).  ``source`` names the file (and a GIS file's CRS) in messages.
    """

    kind: str
    source: str
    table: pd.DataFrame | None = None
    lines: list = field(default_factory=list)
    iri: np.ndarray | None = None


def read_survey(path, *, iri_column: str | None = None, iri_unit: str | None = None,
                layer: str | None = None) -> Survey:
    """The survey at ``path``: CSV by its columns, GeoJSON/GeoPackage by its geometry."""
    path = Path(path)
    if iri_unit is not None and iri_unit not in IRI_UNITS:
        raise NetworkError(f"IRI unit {iri_unit!r} is not known; give one of "
                           f"{', '.join(IRI_UNITS)}")
    if not path.is_file():
        raise NetworkError(f"{path}: survey file not found")
    if path.suffix.lower() in GIS_SUFFIXES:
        return _read_gis(path, layer, iri_column, iri_unit)
    if layer is not None:
        raise NetworkError(f"{path}: --layer is for GeoPackage files; a CSV has no layers")
    return _read_csv(path, iri_column, iri_unit)


def _iri_column(columns, iri_column, iri_unit, where: str, extra=()) -> tuple[str, str]:
    """The IRI column of a survey and its unit; ``extra`` are more m/km names tried last."""
    if iri_column is not None:
        if iri_column not in columns:
            raise NetworkError(f"{where}: has no column {iri_column!r} (--iri-column); has "
                               f"{list(columns)}")
        unit = iri_unit or IRI_COLUMNS.get(iri_column)
        if unit is None:
            raise NetworkError(f"{where}: say the unit of column {iri_column!r} with "
                               f"--iri-unit m/km or --iri-unit in/mi")
    else:
        have = [c for c in IRI_COLUMNS if c in columns] or [c for c in extra if c in columns]
        if not have:
            raise NetworkError(f"{where}: no IRI column (iri_m_per_km or iri_in_per_mi); has "
                               f"{list(columns)}; name yours with --iri-column and "
                               f"--iri-unit")
        if len(have) > 1:
            raise NetworkError(f"{where}: has IRI columns {have}; keep one, or pick one with "
                               f"--iri-column")
        iri_column = have[0]
        unit = IRI_COLUMNS.get(iri_column, "m/km")
        if iri_unit is not None and iri_unit != unit:
            raise NetworkError(f"{where}: column {iri_column!r} is in {unit} by its name, "
                               f"but --iri-unit says {iri_unit}; rename the column, or drop "
                               f"--iri-unit")
    return iri_column, unit


def _to_m_per_km(raw: pd.Series, unit: str, where_row) -> np.ndarray:
    """IRI values converted to m/km and validated; the error gives the value as written."""
    v = pd.to_numeric(raw, errors="coerce").to_numpy(float)
    if unit == "m/km":
        return checked_iri(raw, where_row)
    m = v * IRI_UNITS[unit]
    bad = ~(np.isfinite(m) & (m >= 0) & (m <= IRI_MAX_M_PER_KM))
    if bad.any():
        i = int(bad.argmax())
        said = raw.iloc[i]
        said = said.item() if isinstance(said, np.generic) else said
        why = ("is not a number" if not np.isfinite(v[i]) else "is negative" if m[i] < 0
               else f"is {m[i]:.3g} m/km, above {IRI_MAX_M_PER_KM:g}")
        raise NetworkError(f"{where_row(i)}: IRI {said!r} in/mi {why}; give IRI in in/mi "
                           f"(1 in/mi = {M_PER_KM_PER_IN_PER_MI:.8f} m/km) from 0 to "
                           f"{IRI_MAX_M_PER_KM / M_PER_KM_PER_IN_PER_MI:.0f}")
    return m


# --- CSV ------------------------------------------------------------------------------------

def _csv(path: Path, **kw):
    """``pd.read_csv`` with its errors as one line naming the file."""
    return read_csv_checked(path, "survey CSV", SURVEY_FORMATS, **kw)


def _chunks(reader, path: Path):
    """The chunks of a chunked ``read_csv``, a malformed line mid-file a ``NetworkError``."""
    it = iter(reader)
    while True:
        try:
            chunk = next(it)
        except StopIteration:
            return
        except (pd.errors.ParserError, UnicodeDecodeError) as exc:
            said = " ".join(str(exc).split()).replace("Error tokenizing data. C error: ", "")
            raise NetworkError(f"{path}: the survey CSV is not well-formed ({said}); every "
                               f"row needs the header's fields, no more, in UTF-8") from None
        yield chunk


def _read_csv(path: Path, iri_column, iri_unit) -> Survey:
    header = list(_csv(path, nrows=0).columns)
    # a synonym stands for its column unless the file has that column too
    canon = {c: POINT_SYNONYMS[c] if POINT_SYNONYMS.get(c, c) not in header else c
             for c in header}
    names = set(canon.values())
    if "edges" in names:
        return _read_ranges(path, header, canon, iri_column, iri_unit)
    if {"lat", "lon"} <= names or {"x", "y"} <= names:
        return _read_points(path, header, canon, iri_column, iri_unit)
    if "osm_way_id" in names:
        return _read_ways(path, header, iri_column, iri_unit)
    raise NetworkError(f"{path}: has columns {header}; {SURVEY_FORMATS}")


def _numbers(chunk: pd.DataFrame, col: str, path: Path, first_line: int, what: str,
             empty_ok: bool = False) -> np.ndarray:
    raw = chunk[col]
    v = pd.to_numeric(raw, errors="coerce").to_numpy(float)
    bad = ~np.isfinite(v) & (raw.notna().to_numpy() if empty_ok else True)
    if bad.any():
        i = int(bad.argmax())
        said = "is empty" if pd.isna(raw.iloc[i]) else f"{raw.iloc[i]!r} is not a finite number"
        raise NetworkError(f"{path}: line {first_line + i}, column {col}: {said}; give {what}")
    return v


def _read_points(path: Path, header, canon, iri_column, iri_unit) -> Survey:
    by_canon = {v: k for k, v in canon.items()}
    iri_col, unit = _iri_column(header, iri_column, iri_unit, str(path))
    # x/y first, as iri_from_points takes them: a file with both is in the network's frame
    coords = ["x", "y"] if {"x", "y"} <= set(by_canon) else ["lat", "lon"]
    trip = [c for c in ("trip", "trip_dist_m") if c in by_canon]
    usecols = [by_canon[c] for c in coords + trip] + [iri_col]
    cols = {c: [] for c in coords + trip + ["iri_m_per_km"]}
    trips: dict = {}  # trip name → code, across chunks
    line = 2
    reader = _csv(path, usecols=usecols, dtype={by_canon.get("trip", "trip"): str},
                  chunksize=CSV_CHUNK_ROWS)
    for chunk in _chunks(reader, path):
        for c in coords:
            cols[c].append(_numbers(chunk, by_canon[c], path, line,
                                    "every point its coordinates (lat/lon in degrees WGS84, "
                                    "or x/y in the network's metres)"))
        if "trip_dist_m" in by_canon:
            cols["trip_dist_m"].append(_numbers(chunk, by_canon["trip_dist_m"], path, line,
                                                "each point's distance along its trip [m]"))
        if "trip" in by_canon:
            codes, uniques = pd.factorize(chunk[by_canon["trip"]])
            glob = np.array([trips.setdefault(u, len(trips)) for u in uniques] + [np.nan])
            cols["trip"].append(glob[codes])  # -1 → NaN: no trip
        first = line
        cols["iri_m_per_km"].append(_to_m_per_km(
            chunk[iri_col].reset_index(drop=True), unit,
            lambda i, f=first: f"{path}: line {f + i}, column {iri_col}"))
        line += len(chunk)
    table = pd.DataFrame({c: np.concatenate(v) if v else np.empty(0) for c, v in cols.items()})
    return Survey("points", str(path), table=table)


def _read_ways(path: Path, header, iri_column, iri_unit) -> Survey:
    iri_col, unit = _iri_column(header, iri_column, iri_unit, str(path), extra=("iri_mean",))
    t = _csv(path, usecols=["osm_way_id", iri_col], dtype={"osm_way_id": str})
    iri = _to_m_per_km(t[iri_col], unit, lambda i: f"{path}: line {i + 2}, column {iri_col}")
    return Survey("ways", str(path), table=pd.DataFrame({"osm_way_id": t["osm_way_id"],
                                                         "iri_m_per_km": iri}))


def _read_ranges(path: Path, header, canon, iri_column, iri_unit) -> Survey:
    iri_col, unit = _iri_column(header, iri_column, iri_unit, str(path))
    use = ["edges", iri_col] + [c for c in ("from_m", "to_m") if c in header]
    t = _csv(path, usecols=use, dtype={"edges": str})
    iri = _to_m_per_km(t[iri_col], unit, lambda i: f"{path}: line {i + 2}, column {iri_col}")
    out = pd.DataFrame({"edges": t["edges"], "iri_m_per_km": iri})
    for c in ("from_m", "to_m"):
        out[c] = (_numbers(t, c, path, 2, f"a distance along the edge [m] (or leave {c} empty)",
                           empty_ok=True) if c in t.columns else np.nan)
    return Survey("ranges", str(path), table=out)


# --- GIS ------------------------------------------------------------------------------------

def _gis():
    """pyogrio (and geopandas, which reads through it), or an error naming the extra."""
    try:
        import geopandas  # noqa: F401
        import pyogrio
    except ImportError as exc:
        raise NetworkError(f"GIS surveys need geopandas and pyogrio ({exc.name} is missing): "
                           f"{GIS_EXTRA}") from None
    return pyogrio


def _geojson_crs_member(path: Path) -> str | None:
    """The CRS a GeoJSON's old-style ``crs`` member names, if any.  GDAL ignores a name it
    can't resolve and reads the file as WGS84; we check it ourselves so a bad one is an
    error, not a survey silently put in the wrong place."""
    if path.suffix.lower() == ".gpkg":
        return None
    with open(path, "rb") as f:
        head = f.read(1 << 16).decode("utf-8", "replace")
    m = re.search(r'"crs"\s*:\s*\{[^{}]*"properties"\s*:\s*\{[^{}]*"name"\s*:\s*"([^"]+)"',
                  head)
    return m.group(1) if m else None


def _file_crs(path: Path, pyogrio, layer):
    """The layer's CRS as pyproj reads it; a missing or unknown one is an error naming it."""
    import pyproj
    named = _geojson_crs_member(path)
    if named is not None:
        try:
            pyproj.CRS.from_user_input(named)
        except pyproj.exceptions.CRSError:
            raise NetworkError(f"{path}: its CRS {named!r} (the GeoJSON 'crs' member) is not "
                               f"a known coordinate reference system; give an EPSG code, e.g. "
                               f"'EPSG:25832', or drop the member for WGS84 (RFC 7946)") from None
    try:
        info = pyogrio.read_info(path, layer=layer)
    except Exception as exc:  # pyogrio's DataSourceError, DataLayerError
        raise NetworkError(f"{path}: not a readable GIS file ({type(exc).__name__}: "
                           f"{' '.join(str(exc).split())})") from None
    if info["crs"] is None:
        raise NetworkError(f"{path}: layer {info['layer_name']!r} has no CRS (coordinate "
                           f"reference system), so its coordinates can't be placed on the "
                           f"network; set the file's true CRS, e.g. `ogr2ogr -a_srs "
                           f"EPSG:4326 fixed.gpkg {path.name}`")
    try:
        crs = pyproj.CRS.from_user_input(info["crs"])
    except pyproj.exceptions.CRSError:
        raise NetworkError(f"{path}: its CRS {info['crs']!r} is not a known coordinate "
                           f"reference system; set the file's true CRS (an EPSG code)") from None
    return crs, info


def _read_gis(path: Path, layer, iri_column, iri_unit) -> Survey:
    pyogrio = _gis()
    crs, info = _file_crs(path, pyogrio, layer)
    name = crs.to_string()
    source = f"{path} (CRS {name})"
    fields = list(info["fields"])
    iri_col, unit = _iri_column(fields, iri_column, iri_unit, str(path))
    extra = [c for c in ("trip", "trip_dist_m") if c in fields]
    n = info["features"]
    step = GIS_CHUNK_FEATURES if n and n > 0 else None
    points, lines, iri, first = [], [], [], 1
    for skip in range(0, n, step) if step else [0]:
        kw = {"skip_features": skip, "max_features": step} if step else {}
        try:
            gdf = pyogrio.read_dataframe(path, layer=layer, columns=[iri_col] + extra, **kw)
        except Exception as exc:  # pyogrio's DataSourceError, DataLayerError, FieldError
            raise NetworkError(f"{path}: not a readable GIS file ({type(exc).__name__}: "
                               f"{' '.join(str(exc).split())})") from None
        try:
            gdf = gdf.to_crs(4326)
        except Exception as exc:  # pyproj's CRSError, ProjError
            raise NetworkError(f"{source}: can't be converted to WGS84 ({exc}); set the "
                               f"file's true CRS") from None
        values = _to_m_per_km(gdf[iri_col].reset_index(drop=True), unit,
                              lambda i, f=first: f"{path}: feature {f + i}, column {iri_col}")
        _gis_chunk(gdf, values, extra, points, lines, iri, source, first)
        first += len(gdf)
    if points and lines:
        raise NetworkError(f"{source}: holds both points and lines; give one kind per file "
                           f"(or per --layer)")
    if lines:
        return Survey("lines", source, lines=lines, iri=np.concatenate(iri))
    table = pd.concat(points, ignore_index=True) if points else \
        pd.DataFrame(columns=["lon", "lat", "iri_m_per_km"])
    return Survey("points", source, table=table)


def _gis_chunk(gdf, values, extra, points, lines, iri, source, first) -> None:
    """One chunk's features into ``points`` (tables) or ``lines`` and ``iri`` (arrays)."""
    import shapely
    geom = gdf.geometry.to_numpy()
    kind = shapely.get_type_id(geom)  # 0 point, 1 linestring, 4 multipoint, 5 multilinestring
    bad = ~np.isin(kind, (0, 1, 4, 5))
    if bad.any():
        i = int(bad.argmax())
        what = "no geometry" if geom[i] is None else f"a {geom[i].geom_type}"
        raise NetworkError(f"{source}: feature {first + i} has {what}; a survey's features "
                           f"are points or lines")
    parts, owner = shapely.get_parts(geom, return_index=True)
    empty = shapely.is_empty(parts)
    if empty.any():
        raise NetworkError(f"{source}: feature {first + int(owner[empty.argmax()])} has an "
                           f"empty geometry; drop it")
    coords, of_part = shapely.get_coordinates(parts, return_index=True)
    if not np.isfinite(coords).all():
        i = int(owner[of_part[~np.isfinite(coords).all(1)][0]])
        raise NetworkError(f"{source}: feature {first + i} has coordinates the CRS can't "
                           f"convert to WGS84; is the file's CRS its true one?")
    if np.isin(kind, (0, 4)).all():
        t = pd.DataFrame({"lon": coords[:, 0], "lat": coords[:, 1],
                          "iri_m_per_km": values[owner]})
        for c in extra:
            t[c] = gdf[c].to_numpy()[owner]
        points.append(t)
        return
    if np.isin(kind, (0, 4)).any():
        raise NetworkError(f"{source}: holds both points and lines; give one kind per file "
                           f"(or per --layer)")
    cut = np.flatnonzero(np.diff(of_part)) + 1
    lines.extend(np.split(coords, cut))
    iri.append(values[owner])
