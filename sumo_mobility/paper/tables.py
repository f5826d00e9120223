"""The paper's Table 1 and Table 2, read from the transcriptions in ``shared/paper``.

The tables are not copied into the package: they are read where the project
keeps them, ``../shared/paper`` beside the checkout, or wherever
``SUMO_MOBILITY_PAPER_DIR`` or an explicit path points.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ..errors import SumoMobilityError


class PaperTableError(SumoMobilityError, ValueError):
    """A paper table that can't be read; the message names the file and the column."""

ENV_VAR = "SUMO_MOBILITY_PAPER_DIR"
FILES = ("table1.csv", "table2.csv", "diagonal_table_vs_text.csv")


def find_paper_dir(explicit: str | os.PathLike | None = None) -> Path:
    """The folder with the table CSVs; a clear ``FileNotFoundError`` lists where it looked."""
    candidates = []
    if explicit is not None:
        candidates.append(Path(explicit))
    elif os.environ.get(ENV_VAR):
        candidates.append(Path(os.environ[ENV_VAR]))
    else:
        here = Path(__file__).resolve().parent
        candidates += [here.parent.parent / "shared" / "paper",
                       Path.cwd().parent / "shared" / "paper", Path.cwd() / "shared" / "paper"]
    for c in candidates:
        if all((c / f).is_file() for f in FILES):
            return c
    raise FileNotFoundError(
        f"paper tables ({', '.join(FILES)}) not found in: {', '.join(map(str, candidates))}; "
        f"pass --paper-dir or set {ENV_VAR}")


@dataclass(frozen=True)
class PaperTables:
    table1: pd.DataFrame  # pedal_force_N, tractive_force_N
    table2: pd.DataFrame  # one row per cell, with is_diagonal and text_s
    source: Path


def _require(df: pd.DataFrame, path: Path, columns: list[str]) -> None:
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise PaperTableError(f"{path}: missing column(s) {missing}")
    for c in columns:
        if df[c].isna().any():
            raise PaperTableError(f"{path}: column {c!r} has empty values in rows "
                             f"{df.index[df[c].isna()].tolist()}")


def load(paper_dir: str | os.PathLike | None = None) -> PaperTables:
    d = find_paper_dir(paper_dir)
    t1 = pd.read_csv(d / "table1.csv")
    _require(t1, d / "table1.csv", ["pedal_force_N", "tractive_force_N"])
    t2 = pd.read_csv(d / "table2.csv")
    _require(t2, d / "table2.csv",
             ["tractive_force_N", "iri_m_per_km", "pedal_force_N", "time_s", "is_table1_pair"])
    diag = pd.read_csv(d / "diagonal_table_vs_text.csv")
    _require(diag, d / "diagonal_table_vs_text.csv",
             ["iri", "pedal_force_N", "tractive_force_N", "text_primary_s"])
    t2 = t2.rename(columns={"time_s": "paper_s"})
    t2["is_diagonal"] = t2["is_table1_pair"].astype(bool)
    text = diag.rename(columns={"iri": "iri_m_per_km", "text_primary_s": "text_s"})[
        ["iri_m_per_km", "pedal_force_N", "tractive_force_N", "text_s"]]
    t2 = t2.merge(text, on=["iri_m_per_km", "pedal_force_N", "tractive_force_N"], how="left")
    keep = ["tractive_force_N", "iri_m_per_km", "pedal_force_N", "paper_s", "is_diagonal",
            "text_s", "raw_as_printed", "note"]
    return PaperTables(t1, t2[[c for c in keep if c in t2.columns]], d)
