"""A run's tables written into its folder, from the typed result."""

from __future__ import annotations

import json
from pathlib import Path

from .result import RunResult


def write_run(r: RunResult, out_dir: Path) -> dict[str, Path]:
    """travel_times.csv, corridor_summary.csv, run_stats.json and one CSV per further table;
    returns each file by name."""
    files = {"travel_times": out_dir / "travel_times.csv",
             "corridor_summary": out_dir / "corridor_summary.csv",
             "stats": out_dir / "run_stats.json"}
    r.travel_times.to_csv(files["travel_times"], index=False)
    r.corridor_summary.to_csv(files["corridor_summary"], index=False)
    files["stats"].write_text(json.dumps(r.stats.as_dict(), indent=2, default=float) + "\n")
    for name, df in r.tables.items():
        files[name] = out_dir / f"{name}.csv"
        df.to_csv(files[name], index=False)
    return files
