"""The ``sumo-mobility`` command line.  Logging is configured here and nowhere else."""

from __future__ import annotations

import argparse
import json
import logging
import os
import signal
import sys
import threading
import warnings
from pathlib import Path

from . import stops
from .errors import SumoMobilityError

log = logging.getLogger("sumo_mobility")
_PACKAGE = Path(__file__).resolve().parent




class UserError(SumoMobilityError):
    """An error in the user's input, reported without a traceback."""


def _cmd_paper(args) -> int:
    from .model import presets
    from .paper import calibration
    from .paper import report as paper_report
    from .paper import tables as paper_tables

    tables = paper_tables.load(args.paper_dir)
    cal = calibration.calibrate(tables, fit_on=args.fit_on)
    if args.write_presets:
        Path(args.write_presets).write_text(presets.to_json(cal))
        log.info("presets written to %s", args.write_presets)
    if args.plots:
        from .paper import plots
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


def _cmd_batch(args) -> int:
    from .scenario.scenario_file import parse_set
    from .studies import batch

    r = batch.run_batch(args.sweep, args.out, jobs=args.jobs, scheduler=args.scheduler,
                        resume=args.resume, progress=not args.no_progress,
                        any_version=args.resume_any_version,
                        set_values=parse_set(args.set),
                        fork_server=not args.no_fork_server)
    m = r.manifest
    where = f"on {args.scheduler}" if args.scheduler else f"{args.jobs or 'all cores'} at a time"
    print(f"{len(m)} runs: {int((m['status'] == 'ok').sum())} complete, {r.failed} failed "
          f"({r.ran} run now, {where}; {r.skipped} already complete)")
    for row in m[m["status"] == "failed"].itertuples():
        print(f"  failed {row.run_id} {row.variant or ''}: {row.error}", file=sys.stderr)
    print(f"written: {r.out_dir / 'results.csv'}, {r.out_dir / 'results.parquet'}, "
          f"{r.out_dir / 'manifest.csv'}")
    return 0 if r.failed == 0 else 1


def _cmd_batch_report(args) -> int:
    from .studies import batch_report
    df, files = batch_report.report(args.dir, args.out)
    _print_table(batch_report.overview(df), "{:.1f}")
    print("\nplots: " + ", ".join(map(str, files)))
    return 0


def _seeds(text: str | None) -> list[int] | None:
    if not text:
        return None
    try:
        return [int(x) for x in text.split(",")]
    except ValueError:
        raise UserError(f"--seeds {text!r}: give whole numbers separated by commas, "
                        f"e.g. --seeds 1,2,3") from None


def _cmd_prioritize(args) -> int:
    from .scenario.scenario_file import parse_set
    from .studies import prioritize_study as study

    r = study.run_study(args.file, args.out, jobs=args.jobs, scheduler=args.scheduler,
                        resume=args.resume, progress=not args.no_progress,
                        any_version=args.resume_any_version,
                        set_values=parse_set(args.set),
                        seeds=_seeds(args.seeds))
    cur = r.study.money.currency
    cols = ["rank", "treatment", "cost", "vehicle_hours_saved_per_year", "benefit_per_year",
            "bcr", "bcr_ci_low", "bcr_ci_high", "significant", "chosen"]
    print(f"{r.study.name}: {len(r.study.treatments)} treatments, seeds "
          f"{list(r.study.seeds)}, budget {r.study.budget:,.0f} {cur}\n")
    _print_table(r.ranking[cols])
    if r.chosen:
        pk, ss = r.package.iloc[0], r.sum_of_singles
        print(f"\npackage within the budget: {', '.join(r.chosen)} "
              f"(cost {ss['cost']:,.0f} {cur})")
        print(f"  run together: {pk['vehicle_hours_saved_per_year']:,.0f} vehicle-h/year, "
              f"benefit {pk['benefit_per_year']:,.0f} {cur}/year, BCR {pk['bcr']:.2f}")
        print(f"  sum of singles: {ss['vehicle_hours_saved_per_year']:,.0f} vehicle-h/year, "
              f"benefit {ss['benefit_per_year']:,.0f} {cur}/year, "
              f"BCR {ss['present_value'] / ss['cost']:.2f}")
    else:
        print(f"\nno treatment qualifies within the budget (BCR >= min_bcr = "
              f"{r.study.min_bcr:g}, and a benefit distinguishable from zero across the seeds "
              f"unless only_significant = false)")
    print(f"\nreport: {r.out_dir / 'report'}")
    if r.failed_runs:
        print(f"{r.failed_runs} run(s) failed; see the manifests", file=sys.stderr)
    return 0 if r.failed_runs == 0 else 1


def _cmd_programme(args) -> int:
    from .scenario.scenario_file import parse_set
    from .studies import programme_study as ps

    r = ps.run(args.study, args.out, set_values=parse_set(args.set), jobs=args.jobs,
               progress=not args.no_progress)
    res, cur = r.result, r.study.unit.currency
    print(f"{r.study.name}: {len(r.study.sections)} sections, {r.study.period_yr} years, "
          f"{res.status}")
    for s in res.sections:
        print(f"  {s.section_id}: {s.strategy.name} (NPV {s.npv:,.0f} {cur})")
    eirr = f"{res.eirr:.1%}" if res.eirr == res.eirr else "n/a"
    print(f"NPV {res.npv:,.0f} {cur}, BCR {res.bcr:.2f}, EIRR {eirr}")
    for c in r.checks:
        print(f"  check {c.state}: simulated {c.simulated:,.2f}, predicted {c.predicted:,.2f}, "
              f"gap {100 * c.gap:+.2f} %{'  FLAGGED' if c.flagged else ''}")
    print(f"runs: {r.runs}; {r.wall_s:.1f} s")
    print(f"report: {r.out_dir / 'report.md'}")
    return 0


def _print_corridors(summary) -> None:
    main = ["corridor", "count", "length_m", "iri_mean_m_per_km", "mean_s", "median_s", "p85_s",
            "p95_s", "mean_speed_m_s"]
    _print_table(summary[[c for c in main if c in summary.columns]])
    cut = [c for c in summary.columns if c.startswith("cut_")]
    for row in summary.to_dict("records"):
        if row.get("warning"):
            print(f"  warning: corridor {row['corridor']!r}: {row['warning']}")
            log.warning("corridor %r: %s", row["corridor"], row["warning"])
        lost = {c[4:]: row[c] for c in cut if row[c]}
        inside = row.get("departed_inside", 0)
        if lost or inside:
            parts = [f"{n} cut short by {k.replace('_', ' ')}" for k, n in lost.items()]
            parts += [f"{inside} departed inside its first edge"] if inside else []
            print(f"  {row['corridor']}: " + ", ".join(parts))


def _print_table(df, floatfmt="{:.2f}") -> None:
    import pandas as pd
    with pd.option_context("display.width", 160, "display.max_columns", 30,
                           "display.float_format", floatfmt.format):
        print(df.to_string(index=False))


def _cmd_run(args) -> int:
    from .scenario.scenario_file import parse_set
    from .simulation import runner

    sets = list(args.set)
    if args.rerun:
        sets.append(f"rerun.mode={args.rerun}")
    if args.rerun_address:
        sets.append(f'rerun.address="{args.rerun_address}"')
    if args.rerun_every is not None:
        sets.append(f"rerun.every_n_steps={args.rerun_every}")
    s = runner.resolve(args.scenario, parse_set(sets), plain=args.plain)
    out = Path(args.out) if args.out else runner.default_out_dir(s)
    from . import simulation
    gui = simulation.GuiOptions(args.gui_delay) if args.gui else None
    r = simulation.run(s, out, progress=not args.no_progress, gui=gui, force=args.force)
    st = r.stats
    if not s.controller:
        model = "plain SUMO, "
    elif s.vehicle.physical:
        model = f"physical mode (reference IRI {s.iri_reference_m_per_km:g} m/km), "
    else:
        model = f"driveline model, preset {s.vehicle.preset!r}, pedal {s.pedal_mode}, "
    print(f"{s.name}: {model}step {s.step_length_s:g} s, seed {st['seed']}")
    if s.controller and "driven_by" in st:
        print("  driven by: " + ", ".join(f"{k} {v}" for k, v in st["driven_by"].items()))
    print(f"  vehicles departed {st['departed']}, arrived {st['arrived']}, "
          f"max running {st['max_running']}, collisions {st['collisions']}, "
          f"teleports {st['teleports']}; {st['steps']} steps in {st['wall_s']:.1f} s wall")
    if len(r.corridor_summary):
        print("\nCorridor travel times [s]")
        _print_corridors(r.corridor_summary)
    if s.compare_paper:
        from .paper import compare as paper_compare
        from .paper import tables as paper_tables
        try:
            tables = paper_tables.load(args.paper_dir)
        except FileNotFoundError as exc:
            log.warning("no paper tables to compare with: %s", exc)
            tables = None
        print("\n1000 m times: SUMO with the controller vs the pure model (same preset and step)"
              " vs the paper's Table 2 (text where it differs)")
        _print_table(paper_compare.compare(r, tables), floatfmt="{:.3f}")
    print(f"\nwritten: {', '.join(str(p) for p in r.files.values())}")
    return 0


def _cmd_iri_show(args) -> int:
    from . import network
    t = network.edge_table(args.net)
    if args.gui:
        import tempfile

        from .simulation import gui
        with tempfile.TemporaryDirectory() as d:
            settings = gui.write_settings(Path(d) / gui.SETTINGS_FILE)
            shot = gui.show_network(Path(args.net), settings,
                                    Path(args.screenshot) if args.screenshot else None)
        if shot is not None:
            print(f"written: {shot}")
        return 0
    cols = ["edge_id", "name", "length_m", "lanes", "speed_m_s", "iri_m_per_km"]
    if args.csv:
        t[["edge_id", "iri_m_per_km"]].to_csv(sys.stdout, index=False)
    else:
        _print_table(t[cols])
        have = t["iri_m_per_km"].notna()
        print(f"\n{have.sum()} of {len(t)} edges carry IRI"
              + (f"; mean {t.loc[have, 'iri_m_per_km'].mean():.2f}, range "
                 f"{t.loc[have, 'iri_m_per_km'].min():.2f}..{t.loc[have, 'iri_m_per_km'].max():.2f}"
                 f" m/km" if have.any() else ""))
    return 0


def _cmd_iri_apply(args) -> int:
    from . import network
    table = network.read_iri_csv(args.csv)
    out = network.apply_iri(args.net, table, args.output, source=str(args.csv))
    print(f"{len(table)} edges given IRI from {args.csv}; written {out}")
    return 0


def _cmd_iri_from_points(args) -> int:
    import gc

    from . import network
    from .network import survey, survey_files
    for opt, v in (("--max-distance", args.max_distance), ("--sample-step", args.sample_step)):
        if not 0 < v < float("inf"):
            raise UserError(f"{opt} {v:g}: give a distance in metres above 0")
    data = survey_files.read_survey(args.points, iri_column=args.iri_column,
                                    iri_unit=args.iri_unit, layer=args.layer)
    d = args.max_distance
    if data.kind == "points":
        rep = survey.iri_from_points(args.net, data.table, max_distance_m=d, source=data.source)
        how = f"nearest edge within {d:g} m"
    elif data.kind == "lines":
        rep = survey.iri_from_lines(args.net, data.lines, data.iri, max_distance_m=d,
                                    sample_m=args.sample_step, source=data.source)
        how = f"lines sampled every {args.sample_step:g} m, nearest edge within {d:g} m"
    elif data.kind == "ranges":
        rep = survey.iri_from_edge_ranges(args.net, data.table, source=data.source)
        how = "segments along edges"
    else:
        rep = survey.iri_from_ways(args.net, data.table)
        how = "OSM way id (origId)"
    print(f"{args.points} → {args.net} by {how}: {rep.summary()}")
    if rep.edges_without_data:
        shown = rep.edges_without_data[:30]
        print(f"  road edges with no data: {', '.join(shown)}"
              + (f" (and {len(rep.edges_without_data) - 30} more)"
                 if len(rep.edges_without_data) > 30 else ""))
    if rep.per_edge.empty:
        raise UserError(f"{args.points}: no point matched any edge within {d:g} m: nothing "
                        f"to write; check the survey's coordinates, or raise --max-distance")
    if args.csv_out:
        rep.per_edge.to_csv(args.csv_out, index=False)
    # sumolib's network is a web of cycles (edges ↔ nodes): collected now, before the copy
    # of the network is written, it lowers the command's peak memory by a fifth
    gc.collect()
    out = network.apply_iri(args.net, rep.per_edge[["edge_id", "iri_m_per_km"]], args.output)
    print(f"written {out}")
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

    p = sub.add_parser("run", help="run a scenario with the driveline model in control of SUMO")
    p.add_argument("scenario", help="scenario file (TOML)")
    p.add_argument("--out", help="output folder (default: the scenario's, else out/NAME)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="change a scenario setting, e.g. --set vehicle.preset=distance")
    p.add_argument("--plain", action="store_true", help="plain SUMO: the controller off")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--paper-dir", help="paper tables for compare_paper (default ../shared/paper)")
    p.add_argument("--rerun", choices=("off", "save", "spawn", "connect"),
                   help="Rerun logs: save a .rrd in the output folder (default), spawn a "
                        "viewer, connect to one, or off")
    p.add_argument("--rerun-address", help="viewer address for --rerun connect, e.g. "
                   "rerun+http://127.0.0.1:9876/proxy")
    p.add_argument("--rerun-every", type=_at_least_one, metavar="N",
                   help="log vehicles every N steps (N >= 1)")
    p.add_argument("--force", action="store_true", help="write into an --out that holds "
                   "files other than an earlier run's (files of the same names are replaced)")
    p.add_argument("--gui", action="store_true", help="watch the run in sumo-gui (the same "
                   "controller through TraCI; edges coloured by IRI, vehicles by speed)")
    p.add_argument("--gui-delay", type=float, metavar="MS",
                   help="with --gui: sumo-gui's delay between steps [ms]")
    p.set_defaults(func=_cmd_run)

    p = sub.add_parser("batch", help="run a sweep: every run in its own process, here or on "
                       "a Dask cluster")
    p.add_argument("sweep", help="sweep file (TOML)")
    _batch_options(p, "change a setting in every run, e.g. --set sumo.end_s=600")
    p.add_argument("--no-fork-server", action="store_true",
                   help="start each local run as a fresh Python process (as Dask workers "
                        "do), not forked from a server that imported everything once")
    p.set_defaults(func=_cmd_batch)

    p = sub.add_parser("batch-report", help="print a batch's results and plot them as PNG")
    p.add_argument("dir", help="a batch output folder")
    p.add_argument("--out", help="where the plots go (default DIR/report)")
    p.set_defaults(func=_cmd_batch_report)

    p = sub.add_parser("prioritize", help="rank resurfacing treatments by benefit-cost and "
                       "pick the best package within a budget")
    p.add_argument("file", help="study file (TOML)")
    _batch_options(p, "change a setting of the base scenario, e.g. --set sumo.end_s=900")
    p.add_argument("--seeds", help="comma-separated seeds instead of the file's, e.g. 1,2")
    p.set_defaults(func=_cmd_prioritize)

    p = sub.add_parser("programme", help="a multi-year works programme study: sections, "
                       "deterioration, yearly budgets, NPV; reports in --out")
    p.add_argument("study", help="programme study file (TOML)")
    p.add_argument("--out", help="output folder (default out/NAME); run again to resume")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="change a study setting, e.g. --set period_yr=5 or "
                        "--set set.sumo.end_s=600 (the base scenario)")
    p.add_argument("--jobs", "-j", type=_at_least_one,
                   help="SUMO processes at a time, >= 1 (default: the cores)")
    p.add_argument("--no-progress", action="store_true",
                   help="no progress bars for the level and check runs")
    p.set_defaults(func=_cmd_programme)

    iri = sub.add_parser("iri", help="IRI on networks: show, apply, from-points")
    isub = iri.add_subparsers(dest="iri_command", required=True)
    p = isub.add_parser("show", help="the edges of a network with their IRI")
    p.add_argument("net")
    p.add_argument("--csv", action="store_true", help="edge_id,iri_m_per_km as CSV")
    p.add_argument("--gui", action="store_true", help="open it in sumo-gui, coloured by IRI")
    p.add_argument("--screenshot", metavar="PNG", help="with --gui: save the view to PNG "
                   "and close")
    p.set_defaults(func=_cmd_iri_show)
    p = isub.add_parser("apply", help="write IRI from a CSV (edge_id,iri_m_per_km) into a network")
    p.add_argument("net")
    p.add_argument("csv")
    p.add_argument("-o", "--output", required=True)
    p.set_defaults(func=_cmd_iri_apply)
    p = isub.add_parser("from-points", help="IRI from a survey onto a network: points or "
                        "lines (CSV, GeoJSON, GeoPackage), per OSM way, or along edges "
                        "(docs/surveys.md)")
    p.add_argument("net")
    p.add_argument("points", help="survey file: .csv, .geojson/.json or .gpkg")
    p.add_argument("-o", "--output", required=True)
    p.add_argument("--max-distance", type=float, default=15.0,
                   help="largest point-to-edge distance that matches [m] (default 15)")
    p.add_argument("--csv-out", help="also write the per-edge result as CSV")
    p.add_argument("--iri-column", help="the survey's IRI column, if not iri_m_per_km or "
                   "iri_in_per_mi (then give --iri-unit)")
    p.add_argument("--iri-unit", choices=("m/km", "in/mi"),
                   help="unit of --iri-column (1 in/mi = 0.0157828 m/km)")
    p.add_argument("--layer", help="GeoPackage layer (default: the only or first one)")
    p.add_argument("--sample-step", type=float, default=5.0,
                   help="survey lines are matched as points this far apart [m] (default 5)")
    p.set_defaults(func=_cmd_iri_from_points)
    return ap


def _at_least_one(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1, got {n}")
    return n


def _batch_options(p, set_help: str) -> None:
    """What every command that runs through the batch runner takes."""
    p.add_argument("--out", help="output folder (default out/NAME)")
    p.add_argument("--jobs", "-j", type=_at_least_one,
                   help="processes at a time, >= 1 (default: the cores)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="a Dask scheduler, e.g. "
                   "tcp://127.0.0.1:8786: run there instead of here")
    p.add_argument("--resume", action="store_true",
                   help="keep complete runs in --out, run the rest")
    p.add_argument("--resume-any-version", action="store_true",
                   help="with --resume: pool runs made by other versions of SUMO or of "
                        "sumo-mobility (refused by default)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help=set_help)
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


class Terminated(BaseException):
    """SIGTERM, raised where the program is, so that runs close SUMO and clean up."""


class Interrupted(KeyboardInterrupt):
    """SIGINT.  Its own class, not KeyboardInterrupt itself: CPython remembers a bare
    KeyboardInterrupt that passed through any ``PyRun_String`` call (as extension modules
    make) and then kills the process with SIGINT at exit, even though we caught it, so
    ``python -m sumo_mobility.cli`` would not exit 130."""


def _on_sigterm(signum, frame):
    raise stops.note(Terminated())  # noted: a compiled call may lose it (see stops)


def _on_sigint(signum, frame):
    raise stops.note(Interrupted())


#: Exit codes (the table is in docs/errors.md)
EXIT_OK, EXIT_RUNS_FAILED, EXIT_BAD_INPUT, EXIT_BUG = 0, 1, 2, 3
EXIT_SIGINT, EXIT_SIGTERM = 130, 143


def _warning_to_log(message, category, filename, lineno, file=None, line=None) -> None:
    """A warning as one line of the log, not Python's report of the source line that raised
    it: ours (data the library had to bend, say) as the message alone, another package's
    with its kind and where it was raised."""
    if Path(filename).resolve().is_relative_to(_PACKAGE):
        log.warning("%s", message)
    else:
        logging.getLogger("py.warnings").warning("%s: %s (%s:%s)", category.__name__, message,
                                                 filename, lineno)


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.INFO,
                        format="%(levelname)s %(name)s: %(message)s", stream=sys.stderr)
    with warnings.catch_warnings():
        warnings.showwarning = _warning_to_log
        return _main(args)


def _main(args) -> int:
    previous = {}
    if threading.current_thread() is threading.main_thread():  # only it may set handlers
        previous = {sig: signal.signal(sig, handler) for sig, handler in
                    ((signal.SIGTERM, _on_sigterm), (signal.SIGINT, _on_sigint))}
    try:
        return args.func(args)
    except SumoMobilityError as exc:  # ours: the message names the file, key, value and fix
        print(f"sumo-mobility {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:  # `… | head` closed our output: not an error of the user's
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_OK
    except OSError as exc:  # a file or folder the system refused, outside our own checks
        where = f" {exc.filename}" if exc.filename else ""
        print(f"sumo-mobility {args.command}: error:{where} {exc.strerror or exc}; check that "
              f"the file exists and that its folder can be written", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        stops.clear()
        print(f"sumo-mobility {args.command}: interrupted (Ctrl-C); SUMO stopped, earlier "
              f"results left as they were", file=sys.stderr)
        return EXIT_SIGINT
    except Terminated:
        stops.clear()
        print(f"sumo-mobility {args.command}: terminated (SIGTERM); SUMO stopped, earlier "
              f"results left as they were", file=sys.stderr)
        return EXIT_SIGTERM
    except Exception:  # a bug of ours, not the user's: the traceback is what we need
        log.exception("sumo-mobility %s: internal error (please report it with this "
                      "traceback)", args.command)
        return EXIT_BUG
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


if __name__ == "__main__":
    sys.exit(main())
