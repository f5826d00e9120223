"""The ``sumo-mobility`` command line.  Logging is configured here and nowhere else."""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

log = logging.getLogger("sumo_mobility")


class UserError(Exception):
    """An error in the user's input, reported without a traceback."""


def _cmd_paper(args) -> int:
    from . import calibration, paper_report, paper_tables, presets

    tables = paper_tables.load(args.paper_dir)
    cal = calibration.calibrate(tables, fit_on=args.fit_on)
    if args.write_presets:
        Path(args.write_presets).write_text(presets.to_json(cal))
        log.info("presets written to %s", args.write_presets)
    if args.plots:
        from . import plots
        out = Path(args.plots)
        out.mkdir(parents=True, exist_ok=True)
        plots.step_responses(cal, out / "step_responses.png")
        plots.model_vs_paper(cal, out / "model_vs_paper.png")
        log.info("plots written to %s", out)
    if args.json:
        print(json.dumps(paper_report.to_dict(cal), indent=2))
    else:
        print(paper_report.to_text(cal))
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="sumo-mobility", description=__doc__.splitlines()[0])
    ap.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("paper", help="fit the model to the paper's tables and report cell by cell")
    p.add_argument("--paper-dir", help="folder with table1.csv, table2.csv, "
                   "diagonal_table_vs_text.csv (default: ../shared/paper)")
    p.add_argument("--fit-on", choices=("diagonal", "full"), default="diagonal",
                   help="Table 2 cells to fit: the 12 Table 1 pairs (default) or all 48")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--plots", metavar="DIR", help="write step_responses.png, model_vs_paper.png")
    p.add_argument("--write-presets", metavar="FILE", help="write the fitted presets as JSON")
    p.set_defaults(func=_cmd_paper)
    return ap


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.INFO,
                        format="%(levelname)s %(name)s: %(message)s", stream=sys.stderr)
    try:
        return args.func(args)
    except (UserError, ValueError, FileNotFoundError) as exc:
        print(f"sumo-mobility {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
