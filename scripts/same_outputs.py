"""Run every shipped scenario and compare its travel-time tables with another checkout's.

A refactoring must not change what a run computes. This script runs each scenario under
``scenarios/`` that has a ``[sumo]`` table, in a fresh process of the checkout it is pointed at,
and compares ``travel_times.csv`` and ``corridor_summary.csv`` byte for byte.

    python scripts/same_outputs.py run /tmp/before --checkout /path/to/old/checkout
    python scripts/same_outputs.py run /tmp/after
    python scripts/same_outputs.py compare /tmp/before /tmp/after

``--checkout`` runs the package found in that folder (``python -m sumo_mobility.cli`` puts the
current folder first on ``sys.path``), so the old commit needs no install of its own.
"""

from __future__ import annotations

import argparse
import hashlib
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
TABLES = ("travel_times.csv", "corridor_summary.csv")


def shipped_scenarios(root: Path) -> list[Path]:
    return sorted(p for p in (root / "scenarios").glob("*.toml")
                  if any(line.strip() == "[sumo]" for line in p.read_text().splitlines()))


def run_all(out: Path, checkout: Path) -> int:
    out.mkdir(parents=True, exist_ok=True)
    for scen in shipped_scenarios(checkout):
        t0 = time.monotonic()
        cmd = [sys.executable, "-m", "sumo_mobility.cli", "run", str(scen), "--out",
               str(out / scen.stem), "--no-progress", "--rerun", "off", "--force"]
        proc = subprocess.run(cmd, cwd=checkout, capture_output=True, text=True)
        if proc.returncode != 0:
            print(f"{scen.name}: failed ({proc.returncode})\n{proc.stderr}", file=sys.stderr)
            return 1
        print(f"{scen.name}: {time.monotonic() - t0:.1f} s", flush=True)
    return 0


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16] if path.exists() else "missing"


def compare(a: Path, b: Path) -> int:
    bad = 0
    for run in sorted(p.name for p in a.iterdir() if p.is_dir()):
        for table in TABLES:
            da, db = digest(a / run / table), digest(b / run / table)
            same = da == db and da != "missing"
            bad += not same
            print(f"{run:28s} {table:22s} {da}  {db}  {'identical' if same else 'DIFFERENT'}")
    print(f"{'all identical' if not bad else f'{bad} table(s) differ'}")
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    p = sub.add_parser("run")
    p.add_argument("out", type=Path)
    p.add_argument("--checkout", type=Path, default=HERE)
    p = sub.add_parser("compare")
    p.add_argument("a", type=Path)
    p.add_argument("b", type=Path)
    args = ap.parse_args(argv)
    if args.cmd == "run":
        return run_all(args.out.resolve(), args.checkout.resolve())
    return compare(args.a, args.b)


if __name__ == "__main__":
    sys.exit(main())
