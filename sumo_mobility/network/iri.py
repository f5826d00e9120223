"""IRI tables for a run: read and validate an ``edge_id,iri_m_per_km`` CSV, and resolve
every edge's IRI from the network's params, a CSV, overrides and defaults."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from .edges import IRI_MAX_M_PER_KM, NetworkError, parse_iri


def read_table(path, what: str, fix: str) -> pd.DataFrame:
    """A CSV as a table; an empty, non-UTF-8 or ragged file is an error naming it and ``fix``."""
    path = Path(path)
    if not path.is_file():
        raise NetworkError(f"{path}: {what} not found")
    return read_csv_checked(path, what, fix, dtype={"edge_id": str, "osm_way_id": str})


def read_csv_checked(path, what: str, fix: str, **kw):
    """``pd.read_csv(path, **kw)`` (UTF-8); an empty, non-UTF-8 or ragged file is one
    ``NetworkError`` naming the file, ``what`` it is and ``fix``."""
    try:
        return pd.read_csv(path, encoding="utf-8", **kw)
    except pd.errors.EmptyDataError:
        raise NetworkError(f"{path}: the {what} is empty; {fix}") from None
    except UnicodeDecodeError as exc:
        raise NetworkError(f"{path}: the {what} is not UTF-8 text (byte {exc.start}); save it "
                           f"as UTF-8 CSV; {fix}") from None
    except pd.errors.ParserError as exc:
        said = " ".join(str(exc).split()).replace("Error tokenizing data. C error: ", "")
        raise NetworkError(f"{path}: the {what} is not a well-formed CSV ({said}); every row "
                           f"needs the header's fields, no more; {fix}") from None


IRI_CSV_FIX = "it needs a header line 'edge_id,iri_m_per_km' and one row per edge"


def read_iri_csv(path) -> pd.DataFrame:
    """An ``edge_id,iri_m_per_km`` CSV, validated row by row (file, line, value in errors)."""
    path = Path(path)
    df = read_table(path, "IRI CSV", IRI_CSV_FIX)
    missing = [c for c in ("edge_id", "iri_m_per_km") if c not in df.columns]
    if missing:
        raise NetworkError(f"{path}: missing column(s) {missing}; has {list(df.columns)}; "
                           f"{IRI_CSV_FIX}")
    values = [parse_iri(v, f"{path}: line {i + 2}, edge {e!r}")
              for i, (e, v) in enumerate(zip(df["edge_id"], df["iri_m_per_km"]))]
    dup = df["edge_id"][df["edge_id"].duplicated()].unique().tolist()
    if dup:
        raise NetworkError(f"{path}: edge id(s) listed twice: {dup[:20]}")
    return pd.DataFrame({"edge_id": df["edge_id"].astype(str), "iri_m_per_km": values})


def check_known(edges: pd.DataFrame, ids, source: str) -> None:
    unknown = sorted(set(map(str, ids)) - set(edges["edge_id"]))
    if unknown:
        more = f" (and {len(unknown) - 20} more)" if len(unknown) > 20 else ""
        raise NetworkError(f"{source}: {len(unknown)} edge id(s) not in the network: "
                           f"{unknown[:20]}{more}")


def resolve_iri(edges: pd.DataFrame, net_path, *, csv=None, override=None, default=None,
                scale: float = 1.0, uniform=None) -> pd.Series:
    """The IRI [m/km] of every edge for a run, indexed by edge id.

    Precedence: ``override`` (a mapping) over ``uniform`` (one value for every edge) over
    ``csv`` (a file) over the network's own params; edges that still have none take
    ``default``, else the run stops with an error listing them.  ``scale`` multiplies
    the result (what-if studies).
    """
    iri = edges.set_index("edge_id")["iri_m_per_km"].copy()
    if uniform is not None:
        iri[:] = parse_iri(uniform, "iri.uniform_m_per_km")
        csv = None
    if csv is not None:
        table = read_iri_csv(csv)
        check_known(edges, table["edge_id"], str(csv))
        iri.loc[table["edge_id"].to_numpy()] = table["iri_m_per_km"].to_numpy()
    if override:
        check_known(edges, override.keys(), "iri.override")
        for k, v in override.items():
            iri.loc[str(k)] = parse_iri(v, f"iri.override, edge {k!r}")
    need = edges.set_index("edge_id")["road"]
    lacking = iri.index[iri.isna() & need]
    if len(lacking):
        if default is None:
            more = f" (and {len(lacking) - 20} more)" if len(lacking) > 20 else ""
            raise NetworkError(
                f"{net_path}: {len(lacking)} road edge(s) have no IRI and no default is set: "
                f"{list(lacking[:20])}{more}; set iri.default_m_per_km (or "
                f"iri.uniform_m_per_km), give iri.csv or iri.override, or put iri params on "
                f"the network with `sumo-mobility iri apply`")
        iri.loc[lacking] = parse_iri(default, "iri.default_m_per_km")
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale >= 0):
        raise NetworkError(f"iri.scale must be a number >= 0, got {scale!r}")
    iri = iri.fillna(0.0) * scale
    too_high = iri[iri > IRI_MAX_M_PER_KM]
    if len(too_high):
        raise NetworkError(f"iri.scale={scale!r} puts edge {too_high.index[0]!r} at "
                           f"{too_high.iloc[0]:.2f} m/km, above {IRI_MAX_M_PER_KM:g}")
    return iri


