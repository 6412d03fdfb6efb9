"""`dock-tools sensitivity`: what each error source does to each law (docs/fidelity.md, "Sensitivity").

A study is a list of rows, each one settings list (`--set TABLE.PARAM=VALUE` of dock-sweep: the
laws' and the sensors' rows of one table and parser, docs/parameters.md) run as its own sweep of
dock-sweep's engine at each level of the study: STUDY/L<level>/<row>/ is an ordinary results
directory (manifest.json + results.lcmlog), so every row resumes like any sweep, and a finished row
is not run again. STUDY/study.json records the study (levels, grid, trials, rows and their
settings); a second run with another study in the same directory is refused.

The rows (default_rows): the default; "all off" (every error source at x0, which leaves the laws
the information of Level 1 at the level's docking speed) and "truth" (the navigation's truth, the
reference "all off" must reach); each error source alone at x0, x3 and x10 of its default with
every other source at its default (x1 is the default row); the assumptions that have no source at
x0.5 and x2; the survey simulator's USBL (usbl.model=stonefish) over its sound-velocity term s from
0 to 0.2; and the sliding path's own assumptions. A multiplier of a source whose default is 0 (the
baseline error) is taken of a reference value instead, named in the row.

Output per level: a table (Markdown, CSV) of every row's score per law, and a figure with one panel
per source (score against the multiplier, one line per law). `dock-tools report STUDY` shows both.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from dataclasses import asdict, dataclass, field

from . import safe_write
from .constants import METHOD_NAMES

STUDY_FORMAT = "libdock-sensitivity-study"
STUDY_VERSION = 1
STUDY_FILE = "study.json"
PROGRAM = "dock-tools sensitivity"


class StudyError(Exception):
    """A study directory or definition that cannot be used (one line)."""


@dataclass
class Row:
    name: str                 # directory name of the row's sweeps (L<level>/<name>)
    source: str               # the panel: an error source, an assumption, or "reference"
    multiplier: float | None  # x0, x1, x3, x10 (sources), x0.5, x2 (assumptions); None: not a multiple
    label: str                # what the row sets, for the table
    settings: list = field(default_factory=list)  # "table.param=value" texts, as --set takes them


def _num(v):
    """Shortest text that reads back as the same double (Python's repr of a float)."""
    v = float(v)
    return "0" if v == 0.0 else repr(v)


def _scaled(defaults, names, k):
    return [f"{n}={_num(defaults[n] * k)}" for n in names]


# The error sources: (name, label, parameters scaled together, reference value when the default
# is 0 or None). docs/fidelity.md describes each.
SOURCES = [
    ("usbl-phase", "USBL phase noise", ["usbl.phase_sigma_rad"], None),
    ("usbl-tof", "USBL time-of-flight noise", ["usbl.tof_sigma_s"], None),
    ("sound-speed", "USBL sound-speed error (per run)", ["usbl.sound_speed_sigma_mps"], None),
    ("baseline", "USBL baseline error (x of 1e-4 m, the Stonefish example)", ["usbl.baseline_error_m"], 1.0e-4),
    ("heading-noise", "AHRS heading noise", ["ahrs.heading_sigma_rad"], None),
    ("heading-bias", "AHRS heading bias (per run)", ["ahrs.heading_bias_sigma_rad"], None),
    ("lever-arm", "USBL lever arm", ["usbl.lever_arm_x_m", "usbl.lever_arm_y_m", "usbl.lever_arm_z_m"], None),
    ("dropouts", "USBL dropouts", ["usbl.dropout_prob_base", "usbl.dropout_prob_per_m"], None),
    ("dvl-noise", "DVL bottom-track noise", ["dvl.bottom_sigma_mps", "dvl.altitude_sigma_m"], None),
    ("current-estimate", "DVL water-track noise (the current estimate)", ["dvl.water_sigma_mps"], None),
]
MULTIPLIERS = (0.0, 3.0, 10.0)
# What "off" means for the field of view and line of sight (no multiple of a geometry).
FOV_OFF = ["usbl.occlusion=off", "usbl.min_elevation_rad=-1.5707963267948966",
           "usbl.transponder_min_elevation_rad=-1.5707963267948966"]
# Every other noise the sensors have, zero in "all off" too (not a source of its own).
OTHER_NOISE = ["usbl.depth_sigma_m", "ahrs.yaw_rate_sigma_radps", "depth.depth_sigma_m"]
STONEFISH_S = (0.0, 0.01, 0.05, 0.1, 0.2)


def default_rows(defaults):
    """The study's rows; defaults: {"table.param": default value} of the sensor tables."""
    rows = [Row("default", "reference", 1.0, "every default")]
    off = []
    for name, label, params, ref in SOURCES:
        off += [f"{p}=0" for p in params]
    off += FOV_OFF + [f"{p}=0" for p in OTHER_NOISE] + ["navigation.prior_sigma_m=1e-06"]
    rows.append(Row("all-off", "reference", 0.0, "every error source at x0 (the information of Level 1)", off))
    rows.append(Row("truth", "reference", None, "the navigation passes the truth (Level 1's information)",
                    ["navigation.information=truth"]))
    for name, label, params, ref in SOURCES:
        base = {p: (ref if ref is not None else defaults[p]) for p in params}
        mults = (1.0, 3.0, 10.0) if ref is not None else MULTIPLIERS
        for k in mults:
            settings = _scaled(base, params, k)
            rows.append(Row(f"{name}-x{k:g}", name, k, f"{label} x{k:g}", settings))
    rows.append(Row("fov-occlusion-off", "fov-occlusion", 0.0,
                    "no field-of-view limit and no line-of-sight test (x1: the default)", list(FOV_OFF)))
    # the survey simulator's USBL: its sound-velocity term s (a fraction of each coordinate, per
    # fix and axis, as its code adds it), the documented example's other values
    for s in STONEFISH_S:
        rows.append(Row(f"stonefish-s{s:g}", "stonefish-s", s, f"usbl.model=stonefish, s = {s:g}",
                        ["usbl.model=stonefish", f"usbl.sf_sound_velocity_sigma={_num(s)}"]))
    rows.append(Row("stonefish-documented", "stonefish-s", None,
                    "usbl.model=stonefish with the documented example (s = 1.0 as its code reads it)",
                    ["usbl.model=stonefish"]))
    # assumptions without a source, x0.5 and x2
    for k in (0.5, 2.0):
        rows.append(Row(f"mouth-radius-x{k:g}", "mouth-radius", k, f"funnel mouth radius x{k:g}",
                        _scaled(defaults, ["station.mouth_radius_m"], k)))
        rows.append(Row(f"lever-arm-x{k:g}", "lever-arm-assumption", k, f"USBL lever arm x{k:g}",
                        _scaled(defaults, ["usbl.lever_arm_x_m", "usbl.lever_arm_y_m", "usbl.lever_arm_z_m"], k)))
    rows.append(Row("transponder-mouth", "transponder", None, "transponder at the mouth centre (-0.7, 0, 0)",
                    ["usbl.transponder_x_m=-0.7"]))
    rows.append(Row("transponder-above-rim", "transponder", None,
                    "transponder above the mouth rim (-0.7, 0, -0.6)",
                    ["usbl.transponder_x_m=-0.7", "usbl.transponder_z_m=-0.6"]))
    # the sliding path's Level 3 result (docs/fidelity.md, "Why sliding path fails at Level 3")
    for x in (-0.7, -1.5):
        rows.append(Row(f"sp-target{x:g}", "sliding-path", None, f"sliding-path line end x = {x:g} m",
                        [f"sliding-path.slide_target_x_m={_num(x)}"]))
    for k in (0.5, 2.0):
        rows.append(Row(f"sp-zones-x{k:g}", "sliding-path", k,
                        f"sliding-path SRG zones phi_dock/2, phi_dock/4 x{k:g}",
                        _scaled(defaults, ["sliding-path.srg_enter_half_width_m",
                                           "sliding-path.srg_leave_half_width_m"], k)))
    rows.append(Row("sp-nose", "sliding-path", None, "the navigation's reference point at the nose (0.8 m)",
                    ["navigation.reference_x_m=0.8"]))
    return rows


def defaults_from_native(nat):
    """{"table.param": default} of every sensor, navigation and station row (the C++ tables)."""
    out = {}
    for table in nat.setting_table_names():
        for row in nat.setting_table(table):
            out[f"{table}.{row['name']}"] = row["default"]
    return out


# --- the study file ----------------------------------------------------------------------------

def study_json(levels, grid, trials, rows):
    return {"format": STUDY_FORMAT, "study_version": STUDY_VERSION, "levels": list(levels), "grid": grid,
            "trials": trials, "methods": [METHOD_NAMES[m] for m in sorted(METHOD_NAMES)],
            "rows": [asdict(r) for r in rows]}


def load_study(path):
    """Reads STUDY/study.json; StudyError naming the file when it is not a study."""
    p = os.path.join(path, STUDY_FILE)
    try:
        with open(p, "rb") as fh:
            raw = fh.read((1 << 20) + 1)
    except FileNotFoundError:
        raise StudyError(f"{p}: no such file (not a sensitivity study)") from None
    if len(raw) > (1 << 20):
        raise StudyError(f"{p}: larger than 1 MiB, not a study file")
    try:
        d = json.loads(raw.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise StudyError(f"{p}: not valid JSON ({exc})") from None
    if not isinstance(d, dict) or d.get("format") != STUDY_FORMAT:
        raise StudyError(f"{p}: \"format\" is not \"{STUDY_FORMAT}\"")
    if d.get("study_version") != STUDY_VERSION:
        raise StudyError(f"{p}: study_version {d.get('study_version')!r} (this program reads {STUDY_VERSION})")
    try:
        d["rows"] = [Row(**r) for r in d["rows"]]
        levels = [int(x) for x in d["levels"]]
    except (KeyError, TypeError, ValueError) as exc:
        raise StudyError(f"{p}: malformed ({exc})") from None
    if not levels or any(lv not in (1, 2, 3) for lv in levels):
        raise StudyError(f"{p}: levels {levels} (each 1, 2 or 3)")
    names = [r.name for r in d["rows"]]
    if len(set(names)) != len(names) or any(not n or "/" in n or n.startswith(".") for n in names):
        raise StudyError(f"{p}: row names must be distinct directory names")
    d["levels"] = levels
    return d


def is_study(path):
    return os.path.isfile(os.path.join(os.fspath(path), STUDY_FILE))


def row_dir(study_dir, level, row):
    return os.path.join(study_dir, f"L{level}", row.name)


def sweep_args(study, level, row):
    """dock-sweep's command line of one row at one level."""
    args = ["--out", None, "--levels", str(level), "--methods", "all", "--grid", study["grid"],
            "--trials", str(study["trials"]), "--quiet"]
    for s in row.settings:
        args += ["--set", s]
    return args


# --- tables and figures ------------------------------------------------------------------------

def collect(study_dir, study, reading="survey"):
    """{level: [(row, {method: score}, docked)]} of the rows whose sweep exists and is complete;
    a row not yet run (or partial) is listed with None."""
    from .logio import LogError
    from .sweep import SweepError, summarise_sweep
    from . import tables
    out = {}
    for level in study["levels"]:
        rows = []
        for row in study["rows"]:
            d = row_dir(study_dir, level, row)
            scores = None
            docked = None
            if os.path.isdir(d) and os.path.exists(os.path.join(d, "results.lcmlog")):
                try:
                    _, s = summarise_sweep(d, reading=reading)
                except (LogError, SweepError):  # a row still starting (no result yet): not run yet
                    rows.append((row, None, None))
                    continue
                lr = [r for r in tables.level_rows(s, 0)] if len(s.levels) else []
                if lr and all(r["runs"] == r["expected_runs"] for r in lr):
                    scores = {r["method"]: r["score"] for r in lr}
                    docked = sum(r["docked"] for r in lr)
            rows.append((row, scores, docked))
        out[level] = rows
    return out


def _cell(v):
    return "n/a" if v is None or not math.isfinite(v) else f"{v:.3f}"


def markdown_level(level, rows, methods):
    default = next((sc for r, sc, _ in rows if r.name == "default" and sc), None)
    out = [f"### Level {level}: score per law, each row alone (in brackets: minus the default row)", "",
           "| row | " + " | ".join(methods) + " | docked |", "|---|" + "---|" * (len(methods) + 1)]
    for row, sc, docked in rows:
        if sc is None:
            out.append(f"| {row.label} | " + " | ".join("not run" for _ in methods) + " | |")
            continue
        cells = []
        for m in methods:
            v = sc.get(m)
            if default and row.name != "default" and v is not None and default.get(m) is not None:
                cells.append(f"{_cell(v)} ({v - default[m]:+.3f})")
            else:
                cells.append(_cell(v))
        out.append(f"| {row.label} | " + " | ".join(cells) + f" | {docked} |")
    return "\n".join(out) + "\n"


def csv_level(level, rows, methods):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["level", "row", "source", "multiplier", "settings"] + methods + ["docked"])
    for row, sc, docked in rows:
        w.writerow([level, row.name, row.source, "" if row.multiplier is None else f"{row.multiplier:g}",
                    ";".join(row.settings)] + [("" if sc is None or sc.get(m) is None else f"{sc[m]:.6f}") for m in methods] +
                   ["" if docked is None else docked])
    return buf.getvalue()


def figure_level(level, rows, methods, out, png_name):
    """One panel per source that has multiples (x0 .. x10 or x0.5 .. x2): score against the
    multiplier, one line per law; the default row is every panel's x1. Written as the PNG
    `png_name` of the safe_write.OutputDir `out`; returns its path, or None when no panel has data."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    default = next((sc for r, sc, _ in rows if r.name == "default"), None)
    panels = {}
    for row, sc, _ in rows:
        if row.source in ("reference",) or row.multiplier is None or sc is None:
            continue
        panels.setdefault(row.source, []).append((row.multiplier, sc))
    names = list(panels)
    if not names:
        return None
    ncol = 4
    nrow = (len(names) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.4 * ncol, 2.7 * nrow + 0.6), squeeze=False, sharey=True)
    colours = plt.get_cmap("tab10")
    for k, name in enumerate(names):
        ax = axes[k // ncol][k % ncol]
        pts = list(panels[name])
        if default is not None and name != "stonefish-s" and all(m != 1.0 for m, _ in pts):
            pts.append((1.0, default))
        pts.sort(key=lambda p: p[0])
        xs = list(range(len(pts)))
        for j, m in enumerate(methods):
            if all(m in p[1] for p in pts):
                ax.plot(xs, [p[1][m] for p in pts], "o-", ms=3, lw=1.2, color=colours(j % 10), label=m)
        ax.set_xticks(xs, [(f"s={p[0]:g}" if name == "stonefish-s" else f"x{p[0]:g}") for p in pts], fontsize=7)
        ax.set_title(name, fontsize=9)
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    for k in range(len(names), nrow * ncol):
        axes[k // ncol][k % ncol].axis("off")
    axes[0][0].set_ylabel("score")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(methods), fontsize=8)
    fig.suptitle(f"Level {level}: score against each error source's multiplier (others at their defaults)",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 0.96))
    from .plots import save_png
    return save_png(fig, out, png_name, dpi=110)


def study_inputs(study_dir, study):
    """The files a study's outputs are made from (study.json, each row's manifest and results log
    that exist): the write rule never writes over one of them (safe_write)."""
    out = [os.path.join(study_dir, STUDY_FILE)]
    for level in study["levels"]:
        for row in study["rows"]:
            for name in ("manifest.json", "results.lcmlog"):
                out.append(os.path.join(row_dir(study_dir, level, row), name))
    return [p for p in out if os.path.exists(p)]


def write_outputs(study_dir, study, out_dir=None, reading="survey"):
    """Writes tables/sensitivity_level<L>.md/.csv and figures/sensitivity_level<L>.png under the
    write rule (every name checked before the first is written; safe_write.OutputRefused names a
    refused path); returns {"tables": [...], "figures": {level: path}, "markdown": {level: text}}."""
    out_dir = out_dir or study_dir
    methods = list(study["methods"])
    got = collect(study_dir, study, reading)
    inputs = study_inputs(study_dir, study)
    res = {"tables": [], "figures": {}, "markdown": {}}
    with safe_write.output_dir(os.path.join(out_dir, "tables"), inputs) as tables_dir, \
            safe_write.output_dir(os.path.join(out_dir, "figures"), inputs) as figures_dir:
        tables_dir.check_all([f"sensitivity_level{level}.{ext}" for level in got for ext in ("md", "csv")])
        figures_dir.check_all([f"sensitivity_level{level}.png" for level in got])
        for level, rows in got.items():
            md = markdown_level(level, rows, methods)
            res["markdown"][level] = md
            for ext, text in (("md", md), ("csv", csv_level(level, rows, methods))):
                res["tables"].append(tables_dir.write_text(f"sensitivity_level{level}.{ext}", text))
            fig = figure_level(level, rows, methods, figures_dir, f"sensitivity_level{level}.png")
            if fig:
                res["figures"][level] = fig
    return res


# --- running a study ---------------------------------------------------------------------------

def prepare(study_dir, study):
    """Writes study.json, or checks that the one there describes the same study (StudyError)."""
    os.makedirs(study_dir, exist_ok=True)
    p = os.path.join(study_dir, STUDY_FILE)
    text = json.dumps(study, indent=1) + "\n"
    if os.path.exists(p):
        old = load_study(study_dir)
        new = dict(study)
        new["rows"] = [Row(**r) for r in study["rows"]]
        for key in ("grid", "trials", "rows"):
            if old[key] != new[key]:
                raise StudyError(f"{p}: describes another study ({key} differ); use another --out directory")
        if not set(new["levels"]) <= set(old["levels"]):
            raise StudyError(f"{p}: describes a study of levels {', '.join(str(x) for x in old['levels'])}; "
                             f"use another --out directory for others")
        return
    safe_write.write_text(p, text)


def select_rows(rows, names):
    """The rows named (comma-separated; "all": every row), in study order; StudyError for an unknown name."""
    if not names or names == "all":
        return rows
    want = [n.strip() for n in names.split(",") if n.strip()]
    known = {r.name for r in rows}
    bad = [n for n in want if n not in known]
    if bad:
        raise StudyError(f"--rows: no row {', '.join(bad)} (--list shows the rows)")
    return [r for r in rows if r.name in want]


def run(opts):
    """Runs (or resumes) a study on dock-sweep's engine (dock-tools sweep's driver, one cluster for
    every row), then writes its tables and figures. Returns the exit code."""
    from . import dask_sweep as ds
    try:
        nat = ds.native()
    except ds.SweepSetupError as exc:
        ds.say(f"error: {exc}")
        return ds.EXIT_CLUSTER
    try:
        levels = sorted({int(x) for x in str(opts.levels).split(",")})
        if any(lv not in (1, 2, 3) for lv in levels):
            raise StudyError(f"--levels: {opts.levels} (each 1, 2 or 3)")
        if opts.trials < 1:
            raise StudyError("--trials: must be at least 1")
        all_rows = default_rows(defaults_from_native(nat))
        rows = select_rows(all_rows, opts.rows)
    except (StudyError, ValueError) as exc:
        ds.say(f"{PROGRAM}: {exc}")
        return ds.EXIT_USAGE
    # the study is every row (study.json records them all); --rows and --levels choose what runs now
    study = study_json(levels, opts.grid, opts.trials, all_rows)
    if opts.list:
        for r in rows:
            print(f"{r.name:28s} {r.source:22s} {r.label}" + (f"  [{' '.join(r.settings)}]" if r.settings else ""))
        return ds.EXIT_OK
    try:
        prepare(opts.out, study)
    except (StudyError, OSError, safe_write.OutputRefused) as exc:
        ds.say(f"{PROGRAM}: {exc}")
        return ds.EXIT_DIRECTORY
    study = load_study(opts.out)
    wanted = {r.name for r in rows}
    client = cluster = None
    rc = ds.EXIT_OK
    try:
        if opts.scheduler != "local" or opts.scheduler_file:
            client = ds.connect(ds.check_scheduler_address(opts.scheduler) if not opts.scheduler_file else None,
                                opts.scheduler_file, ds.seconds_option("--connect-timeout", opts.connect_timeout,
                                                                       ds.MAX_CONNECT_TIMEOUT_S))
        for level in levels:
            for row in study["rows"]:
                if row.name not in wanted:
                    continue
                args = sweep_args(study, level, row)
                args[1] = row_dir(opts.out, level, row)
                if not opts.quiet:
                    ds.say(f"level {level}, row {row.name}: {' '.join(row.settings) or 'the defaults'}")
                if client is None:
                    n = opts.jobs or ds.local_worker_count()
                    client, cluster = ds.start_local_cluster(n, None, ds.quiet_dask_logs(not opts.dask_logs))
                rc = ds.main(opts, args, client=client)
                if rc != ds.EXIT_OK:
                    return rc
    except ds.SweepSetupError as exc:
        ds.say(f"error: {exc}")
        return ds.EXIT_CLUSTER
    finally:
        ds._close(client, cluster)
    try:
        res = write_outputs(opts.out, study)
    except safe_write.OutputRefused as exc:  # the sweeps are kept; the tables can be written again
        ds.say(f"{PROGRAM}: {exc}")
        return ds.EXIT_DIRECTORY
    for p in res["tables"]:
        if p.endswith(".md"):
            ds.say(f"wrote {p}")
    return rc


def write_report(study_dir, out_dir, reading="survey"):
    """The study's offline HTML page (index.html in out_dir) with its tables and figures."""
    import datetime as _dt
    from .report import _environment
    study = load_study(study_dir)
    with safe_write.output_dir(out_dir, study_inputs(study_dir, study)) as od:
        od.check("index.html")  # refused before the tables and figures are written
    res = write_outputs(study_dir, study, out_dir, reading)
    methods = list(study["methods"])
    got = collect(study_dir, study, reading)
    blocks = []
    for level, rows in got.items():
        default = next((sc for r, sc, _ in rows if r.name == "default" and sc), None)
        body = []
        for row, sc, docked in rows:
            cells = [row.label]
            for m in methods:
                v = None if sc is None else sc.get(m)
                if sc is None:
                    cells.append("not run")
                elif default and row.name != "default" and v is not None and default.get(m) is not None:
                    cells.append(f"{_cell(v)} ({v - default[m]:+.3f})")
                else:
                    cells.append(_cell(v))
            cells.append("" if docked is None else str(docked))
            body.append(cells)
        fig = res["figures"].get(level)
        blocks.append({"level": level, "head": ["row"] + methods + ["docked"], "rows": body,
                       "figure": os.path.relpath(fig, out_dir) if fig else None})
    context = {
        "study_path": os.path.abspath(study_dir),
        "written": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "levels": ", ".join(str(x) for x in study["levels"]), "grid": study["grid"], "trials": study["trials"],
        "n_rows": len(study["rows"]), "reading": reading, "level_blocks": blocks,
        "row_list": [{"name": r.name, "source": r.source, "settings": " ".join(r.settings) or "(defaults)"}
                     for r in study["rows"]],
        "table_files": [os.path.relpath(p, out_dir) for p in res["tables"]],
    }
    html = _environment().get_template("study.html.j2").render(**context)
    return safe_write.write_text(os.path.join(out_dir, "index.html"), html, study_inputs(study_dir, study))
