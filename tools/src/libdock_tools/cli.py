"""dock-tools: command-line entry point (argparse subcommands).

Errors a user can act on go to stderr as one line naming the file, exit code 2; no traceback,
whatever the input (set DOCK_TOOLS_TRACEBACK=1 to see one for an unexpected error).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import warnings

EXIT_ERROR = 2


def _say_notes(notes):
    for n in notes:
        print(f"dock-tools: note: {n}", file=sys.stderr)


def _summary(args):
    from .sweep import summarise_sweep
    sw, s = summarise_sweep(args.sweep_dir, reading=args.reading, literal_g=args.literal_g)
    _say_notes(s.notes)
    return sw, s


def cmd_score(args):
    import numpy as np

    from . import tables
    _, s = _summary(args)
    if args.json:
        out = {"levels": {}}
        for i, lvl in enumerate(s.levels):
            out["levels"][str(int(lvl))] = [
                {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in row.items()}
                for row in tables.level_rows(s, i)]
        out["runs"] = int(s.runs.sum())
        out["expected_runs"] = int(s.expected_runs.sum())
        out["reading"] = s.reading
        out["literal_g"] = s.literal_g
        out["capped"] = s.capped
        out["level2_minus_level1"] = [
            {k: (None if isinstance(v, float) and not np.isfinite(v) else v) for k, v in row.items()}
            for row in tables.delta_rows(s)]
        print(json.dumps(out, indent=1))
    else:
        for i in range(len(s.levels)):
            print(tables.markdown_table(s, i, with_definition=False))
        delta = tables.markdown_delta(s)
        if delta:
            print(delta)
        print(tables.definitions_text(s))
        print()
        print(tables.g_rule_text(s))
        print(f"\nruns: {int(s.runs.sum())} of {int(s.expected_runs.sum())}")
    return 0


def _out(args, default_sub):
    return args.out or os.path.join(args.sweep_dir if os.path.isdir(args.sweep_dir)
                                    else os.path.dirname(os.path.abspath(args.sweep_dir)), default_sub)


def cmd_plots(args):
    from . import plots
    sw, s = _summary(args)
    figs = plots.all_figures(s, _out(args, "plots"), sw.inputs)
    for p in figs.values():
        print(p)
    return 0


def _all_readings(sweep, summary):
    """{reading: Summary} of the same runs, for the sensitivity table."""
    from .analysis import READINGS
    from .sweep import summarise
    out = {}
    for r in READINGS:
        out[r] = summary if r == summary.reading else summarise(sweep.results, sweep.manifest, r, summary.literal_g)
    return out


def cmd_tables(args):
    from . import tables
    sw, s = _summary(args)
    for p in tables.write_tables(s, _out(args, "tables"), _all_readings(sw, s), sw.inputs):
        print(p)
    return 0


def cmd_definitions(args):
    from . import definitions
    print(definitions.text(args.reading, args.literal_g), end="")
    return 0


def cmd_report(args):
    from . import report, sensitivity
    if sensitivity.is_study(args.sweep_dir):  # a sensitivity study: its tables and figures
        path = sensitivity.write_report(args.sweep_dir, _out(args, "report"), args.reading)
        print(f"report: {os.path.abspath(path)}")
        return 0
    sw, s = _summary(args)
    path = report.write_report(sw, s, _out(args, "report"), _all_readings(sw, s))
    print(f"report: {os.path.abspath(path)}")
    return 0


def cmd_inspect(args):
    from .inspect_run import inspect_log
    png, lines = inspect_log(args.log, args.out)
    for line in lines:
        print(line)
    print(f"figure: {os.path.abspath(png)}")
    return 0


def cmd_go_around(args):
    from . import supervisor
    c = supervisor.compare(args.single, args.go_around)
    _say_notes(c.notes)
    print(supervisor.markdown(c), end="")
    if args.logs:
        import glob
        paths = sorted(glob.glob(os.path.join(args.logs, "*.lcmlog")))
        traces = [(p, supervisor.trace_run_log(p)) for p in paths]
        went = [(p, t) for p, t in traces if t.approaches > 1]
        touched = [(p, t) for p, t in went if t.contact_samples > 0]
        nose = max((t.nose_max_going_around_m for _, t in went), default=float("nan"))
        print(f"\nrun logs read: {len(paths)}, {len(went)} went around; contact while going around in {len(touched)}; "
              f"largest nose x while going around {nose:.2f} m (mouth plane at {supervisor.MOUTH_X_M} m)")
        for p, t in touched:
            print(f"  contact while going around: {os.path.basename(p)}: {t.contact_samples} plant samples "
                  f"(of {t.contact_samples_total} in contact over the run), {t.approaches} approaches")
        if touched:
            return 1
    return 0


def cmd_gmap(args):
    from . import plots
    print(plots.gmap_figure(args.out))  # the path written
    return 0


def cmd_bench(args):
    from .bench import format_bench, run_bench
    r = run_bench(work_dir=args.keep, repeats=args.repeats, keep=bool(args.keep))
    print(format_bench(r))
    return 0 if r["total_s"] < r["goal_s"] or not args.check else 1


def cmd_export(args):
    from .export import export
    paths, notes = export(args.source, args.out, args.format)
    _say_notes(notes)
    for p in paths:
        print(p)
    return 0


def cmd_bench_export(args):
    from .bench import format_frame_bench, run_frame_bench
    r = run_frame_bench(sweep_dir=args.sweep, work_dir=args.keep, repeats=args.repeats, keep=bool(args.keep),
                        trials=args.trials)
    print(format_frame_bench(r))
    return 0 if r["load_runs_s"] < r["goal_s"] or not args.check else 1


def cmd_sweep(args):
    from . import dask_sweep
    return dask_sweep.main(args, args.sweep_args)


def cmd_sensitivity(args):
    from . import sensitivity
    return sensitivity.run(args)


class _SweepHelp(argparse.Action):
    """-h / --help of `sweep`: its own options, then dock-sweep's (from the same C++ code)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        from . import dask_sweep
        text = parser.format_help()
        try:
            text += "\ndock-sweep's options, taken as they are (parsed by dock-sweep's own code):\n\n"
            text += dask_sweep.native().sweep_help()
        except dask_sweep.SweepSetupError as exc:
            text += f"\n(dock-sweep's options cannot be listed: {exc})\n"
        print(text, end="")
        parser.exit(0)


def _sweep_parser(sub):
    desc = ("run (or resume) dock-sweep's sweep on a Dask cluster: the same request options and results "
            "directory as dock-sweep (either program resumes the other's); docs/distributed.md. Exit codes: "
            "dock-sweep's (0 done, 1 run error / interrupted, 2 usage, 3 directory refused or I/O), 4 the "
            "cluster did not answer or start, 5 the scheduler was lost during the sweep.")
    sp = sub.add_parser("sweep", help="run a sweep on a Dask cluster (dock-sweep's options)", description=desc,
                        add_help=False, allow_abbrev=False,
                        usage="dock-tools sweep [--scheduler local|tcp://HOST:PORT] [driver options] --out DIR "
                              "[dock-sweep options]")
    sp.add_argument("-h", "--help", action=_SweepHelp, help="show this help and dock-sweep's options, then exit")
    _driver_options(sp)
    sp.set_defaults(func=cmd_sweep, sweep_args=[])
    return sp


def _driver_options(sp):
    """The Dask driver's own options (dock-tools sweep and sensitivity)."""
    from . import dask_sweep as ds
    sp.add_argument("--scheduler", default="local", metavar="local|tcp://HOST:PORT",
                    help="'local' (default): a cluster on 127.0.0.1 with one single-threaded worker process per "
                         "core (--jobs N sets the count); or the address of a running scheduler")
    sp.add_argument("--scheduler-file", metavar="FILE",
                    help="a running scheduler's file (dask scheduler --scheduler-file FILE), instead of --scheduler")
    sp.add_argument("--batch-size", metavar="N",
                    help=f"most runs per task, 1..{ds.MAX_BATCH_SIZE} (default {ds.MAX_BATCH}; smaller batches "
                         f"near the end)")
    sp.add_argument("--connect-timeout", default=str(ds.DEFAULT_CONNECT_TIMEOUT_S), metavar="S",
                    help=f"seconds, in (0, {ds.MAX_CONNECT_TIMEOUT_S:g}], for a running scheduler to answer, for a "
                         f"scheduler file to appear and for a lost scheduler to come back "
                         f"(default {ds.DEFAULT_CONNECT_TIMEOUT_S:g})")
    sp.add_argument("--worker-wait", default=str(ds.DEFAULT_WORKER_WAIT_S), metavar="S",
                    help=f"stop when the cluster has had no worker for S seconds, in (0, {ds.MAX_WORKER_WAIT_S:g}] "
                         f"(default {ds.DEFAULT_WORKER_WAIT_S:g})")
    sp.add_argument("--dashboard", nargs="?", const="127.0.0.1:8787", metavar="HOST:PORT",
                    help="--scheduler local: serve Dask's dashboard (needs bokeh, refused without it; default off; "
                         "127.0.0.1:8787 when no address is given)")
    sp.add_argument("--dask-logs", "--verbose", action="store_true", dest="dask_logs",
                    help="let Dask's own warnings and errors through (default: the driver's messages only)")


def _sensitivity_parser(sub):
    desc = ("run (or resume) the sensitivity study: each error source alone at x0, x3, x10 of its default, "
            "the assumptions at x0.5 and x2, 'all off' and 'truth', one dock-sweep sweep per row and level in "
            "OUT/L<level>/<row>/ (resumable; docs/fidelity.md), then its tables and figures; `dock-tools "
            "report OUT` shows them. Exit codes as dock-tools sweep.")
    sp = sub.add_parser("sensitivity", help="what each error source does to each law (a study of sweeps)",
                        description=desc)
    sp.add_argument("--out", required=True, metavar="DIR", help="the study's directory (created when missing)")
    sp.add_argument("--levels", default="2,3", metavar="LIST", help="levels of the study (default 2,3)")
    sp.add_argument("--rows", default="all", metavar="NAMES", help="comma-separated row names (default all; "
                    "--list shows them)")
    sp.add_argument("--trials", type=int, default=1, metavar="N", help="trials per current (default 1)")
    sp.add_argument("--grid", default="protocol", metavar="SPEC", help="dock-sweep's --grid (default protocol)")
    sp.add_argument("--jobs", type=int, metavar="N", help="local worker processes (default: the cores)")
    sp.add_argument("--list", action="store_true", help="print the rows and their settings, then exit")
    sp.add_argument("--quiet", action="store_true", help="no line per row")
    _driver_options(sp)
    sp.set_defaults(func=cmd_sensitivity)
    return sp


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} is not >= 1")
    return value


def _g_options(sp):
    from .analysis import DEFAULT_READING, READINGS
    sp.add_argument("--reading", choices=READINGS, default=DEFAULT_READING,
                    help="which pose of the vehicle eqs. (43)-(45) take: survey ({B}'s position and heading, "
                         "the default), nose (the nose's position), course ({B}'s position, the course over "
                         "ground as alpha); docs/scoring.md")
    sp.add_argument("--literal-g", action="store_true",
                    help="use eq. (46) as printed also for runs that did not dock "
                         "(default: those get min(g, 0), docs/scoring.md)")


def build_parser():
    p = argparse.ArgumentParser(prog="dock-tools", description="Analyse libdock SIL docking runs: scores, "
                                "tables, figures, HTML report, single-run inspection.")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def sweep_cmd(name, func, help_, out_help=None):
        sp = sub.add_parser(name, help=help_, description=help_)
        sp.add_argument("sweep_dir", help="sweep directory (manifest.json + results.lcmlog) or a results .lcmlog")
        if out_help:
            sp.add_argument("--out", metavar="DIR", help=out_help)
        _g_options(sp)
        sp.set_defaults(func=func)
        return sp

    sp = sweep_cmd("score", cmd_score, "print the score table of every level")
    sp.add_argument("--json", action="store_true", help="print JSON instead of Markdown")
    sweep_cmd("tables", cmd_tables, "write the score tables (Markdown and CSV) per level",
              "output directory (default <sweep-dir>/tables)")
    sweep_cmd("plots", cmd_plots, "write the figures (g map, score summary, g_bar maps per method and level)",
              "output directory (default <sweep-dir>/plots)")
    sweep_cmd("report", cmd_report, "write an offline HTML report with tables, figures and definitions",
              "output directory (default <sweep-dir>/report)")
    sp = sub.add_parser("definitions", help="print the definitions of g, the score and the tables' columns",
                        description="print the definitions of g, the score and the tables' columns")
    _g_options(sp)
    sp.set_defaults(func=cmd_definitions)
    sp = sub.add_parser("inspect", help="plot and summarise one run's log (dock-sim)",
                        description="plot and summarise one run's log (dock-sim)")
    sp.add_argument("log", help="a single-run .lcmlog")
    sp.add_argument("--out", metavar="DIR", help="where to write the PNG (default: beside the log)")
    sp.set_defaults(func=cmd_inspect)
    sp = sub.add_parser("gmap", help="draw g over entrance offset and heading (survey Fig. 19)")
    sp.add_argument("--out", metavar="FILE|DIR", default="gmap.png",
                    help="PNG path ending in .png, or a directory to write gmap.png in (default gmap.png)")
    sp.set_defaults(func=cmd_gmap)
    desc = ("compare a sweep without the go-around supervisor with the same sweep run with --supervisor go-around: "
            "scores, docked runs, attempts, time and thruster effort per level and method (docs/go-around.md)")
    sp = sub.add_parser("go-around", help="the supervisor's sweep against the single attempt", description=desc)
    sp.add_argument("single", help="the sweep directory without the supervisor")
    sp.add_argument("go_around", help="the same request's sweep directory with --supervisor go-around")
    sp.add_argument("--logs", metavar="DIR", help="also read the run logs in DIR (dock-sweep --log-run) and check "
                                                  "that no run touched the station while going around (exit 1 if one did)")
    sp.set_defaults(func=cmd_go_around)
    sp = sub.add_parser("bench-score", help="time reading + scoring a synthetic full-study results log "
                                            "(every method of the table: 97,200 runs)")
    sp.add_argument("--repeats", type=int, default=3, help="timed repetitions, best reported (default 3)")
    sp.add_argument("--keep", metavar="DIR", help="write the synthetic sweep here and keep it")
    sp.add_argument("--check", action="store_true", help="exit 1 when the 10 s goal is missed")
    sp.set_defaults(func=cmd_bench)
    desc = ("write the runs of a sweep as one Parquet or CSV file (one row per run), or a run's log as one file "
            "per channel (one row per message); docs/analysis.md")
    sp = sub.add_parser("export", help="the runs of a sweep, or a run's log, as Parquet or CSV tables",
                        description=desc)
    sp.add_argument("source", help="a sweep directory or its results .lcmlog (the runs), or a run's .lcmlog "
                                   "(dock-sim --log: the channels)")
    sp.add_argument("--out", metavar="PATH",
                    help="the runs: FILE.parquet or FILE.csv (default <sweep-dir>/runs.parquet); a run's log: a "
                         "directory, one <CHANNEL>.parquet|csv per channel (default <log>-channels beside the log)")
    sp.add_argument("--format", choices=("parquet", "csv"),
                    help="a run's log: the files' format (default parquet); the runs: the default file's format "
                         "(an --out file's extension decides otherwise)")
    sp.set_defaults(func=cmd_export)
    sp = sub.add_parser("bench-export", help="time load_runs against the scoring read, and the export, on a "
                                             "synthetic 97,200-run results log (or --sweep DIR)")
    sp.add_argument("--sweep", metavar="DIR", help="measure this sweep directory instead of a synthetic one")
    sp.add_argument("--trials", type=_positive_int, default=50,
                    help="trials per current of the synthetic sweep (default 50: 97,200 runs with the eight methods; 10: 19,440)")
    sp.add_argument("--repeats", type=_positive_int, default=3, help="timed repetitions, best reported (default 3)")
    sp.add_argument("--keep", metavar="DIR", help="write the synthetic sweep and the exports here and keep them")
    sp.add_argument("--check", action="store_true", help="exit 1 when load_runs misses the 10 s goal")
    sp.set_defaults(func=cmd_bench_export)
    _sweep_parser(sub)
    _sensitivity_parser(sub)
    return p


def _sweep_only_parser():
    """The parser of `dock-tools sweep` alone: the sweep starts without the scoring modules' imports
    (numpy, LCM), so that its signal handling is in place a few tens of milliseconds after start."""
    p = argparse.ArgumentParser(prog="dock-tools")
    _sweep_parser(p.add_subparsers(dest="command", required=True, metavar="COMMAND"))
    return p


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["sweep"]:
        return _main_sweep(argv)
    from .logio import LogError, LogWarning
    from .safe_write import OutputRefused
    from .sweep import SweepError
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if args.func is cmd_sweep:  # an abbreviation or an option before the command: the slow path
        return _main_sweep(argv)
    if extra:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    warnings.simplefilter("ignore", LogWarning)  # the readers' warnings are printed as notes
    warnings.showwarning = _warning_as_note       # any other (matplotlib, numpy): one line, no source line
    try:
        return args.func(args)
    except BrokenPipeError:  # output piped into e.g. `head`: stop quietly
        _quiet_stdout()
        return 1
    except (LogError, SweepError, OutputRefused) as exc:
        print(f"dock-tools: error: {exc}", file=sys.stderr)
    except OSError as exc:
        name = f"{exc.filename}: " if exc.filename else ""
        print(f"dock-tools: error: {name}{exc.strerror or exc}", file=sys.stderr)
    except ValueError as exc:
        print(f"dock-tools: error: {_one_line(exc)}", file=sys.stderr)
    except KeyboardInterrupt:
        print("dock-tools: interrupted", file=sys.stderr)
    except (RecursionError, MemoryError) as exc:  # input the readers' caps did not foresee
        print(f"dock-tools: error: {_input_of(args)}: input too large or too deeply nested "
              f"({type(exc).__name__})", file=sys.stderr)
    except Exception as exc:  # noqa: BLE001 - the promise is one line, never a traceback
        _unexpected(exc, _input_of(args))
    return EXIT_ERROR


def _main_sweep(argv):
    """`dock-tools sweep`: dock-sweep's exit codes (dask_sweep), one line for anything unexpected."""
    args, extra = _sweep_only_parser().parse_known_args(argv)
    args.sweep_args = extra  # dock-sweep's options, parsed by its own code
    try:
        return args.func(args)
    except BrokenPipeError:
        _quiet_stdout()
        return 1
    except KeyboardInterrupt:  # before the sweep's own handler was installed
        print("dock-tools sweep: interrupted", file=sys.stderr)
        return 1
    except Exception as exc:  # noqa: BLE001 - the promise is one line, never a traceback
        _unexpected(exc, "dock-tools sweep")
    return EXIT_ERROR


def _warning_as_note(message, category, filename, lineno, file=None, line=None):
    print(f"dock-tools: note: {category.__name__}: {_one_line(message)}", file=sys.stderr)


def _quiet_stdout():
    try:
        sys.stdout = open(os.devnull, "w")
    except OSError:
        pass


def _unexpected(exc, where):
    if os.environ.get("DOCK_TOOLS_TRACEBACK"):
        raise exc
    print(f"dock-tools: error: {where}: unexpected {type(exc).__name__}: {_one_line(exc)} "
          f"(DOCK_TOOLS_TRACEBACK=1 shows where)", file=sys.stderr)


def _one_line(exc):
    return " ".join(str(exc).split())


def _input_of(args):
    """The file or directory a command was given (for messages)."""
    return (getattr(args, "sweep_dir", None) or getattr(args, "log", None) or getattr(args, "source", None)
            or "dock-tools")


if __name__ == "__main__":
    sys.exit(main())
