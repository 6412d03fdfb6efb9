"""`dock-tools report`: one offline HTML page tying the tables, the figures and the definitions together.

The page (index.html) is rendered from templates/report.html.j2 with Jinja2 (autoescape on: every
value is escaped by the template engine) and references its PNGs by relative path; they are written
beside it, so the folder can be copied and opened without a network.
"""

from __future__ import annotations

import datetime as _dt
import json
import os

import jinja2
import numpy as np

from . import definitions, plots, safe_write, tables
from .constants import MOUTH_RADIUS_M, MOUTH_X_M, THROAT_RADIUS_M, TUBE_LENGTH_M, method_label, method_name

MANIFEST_SHOWN_CHARS = 4000


def _environment():
    return jinja2.Environment(loader=jinja2.PackageLoader("libdock_tools", "templates"),
                              autoescape=jinja2.select_autoescape(["html", "j2"], default=True),
                              undefined=jinja2.StrictUndefined, keep_trailing_newline=True)


def _f(v, nd=3):
    return "n/a" if not np.isfinite(v) else f"{v:.{nd}f}"


def _level_table(summary, i):
    head = ["method", "score", "trial mean", "trial std", "n maps", "runs / expected", "docked", "missed",
            "timeout", "stuck", "diverged", "fault", "mean m_l [N s]"]
    rows = [[r["label"], _f(r["score"]), _f(r["trial_mean"]), _f(r["trial_std"]), r["n_maps"],
             f"{r['runs']} / {r['expected_runs']}", r["docked"], r["missed"], r["timeout"], r["stuck"],
             r["diverged"], r["guidance_fault"], _f(r["mean_m_l_Ns"], 2)]
            for r in tables.level_rows(summary, i)]
    return {"level": int(summary.levels[i]), "head": head, "rows": rows}


def render_report(sweep, summary, figures, table_files, by_reading=None, sections=(), go_around=None):
    """The report's HTML text (figures / table_files: paths relative to the report's folder);
    sections: region studies' sections (regions.section), go_around: regions.go_around_section."""
    s = summary
    counts = s.counts.sum(axis=(0, 1))
    manifest_text = ""
    if sweep.manifest:
        manifest_text = json.dumps(sweep.manifest, indent=1, default=str)
        if len(manifest_text) > MANIFEST_SHOWN_CHARS:
            manifest_text = manifest_text[:MANIFEST_SHOWN_CHARS] + "\n..."
    sensitivity = None
    if by_reading:
        readings = list(by_reading)
        sensitivity = {"readings": readings,
                       "rows": [[r["level"], r["label"]] + [_f(r[x]) for x in readings]
                                for r in tables.sensitivity_rows(by_reading)]}
    method_maps = []
    for i, lvl in enumerate(s.levels):
        ms = []
        for mid in s.methods:
            key = f"gbar_level{int(lvl)}_{method_name(mid)}"
            ms.append({"name": method_label(mid), "figure": figures.get(key), "alt": key})
        method_maps.append({"level": int(lvl), "methods": ms})
    context = {
        "sweep_path": os.path.abspath(sweep.path),
        "written": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        "total_runs": int(s.runs.sum()), "expected_runs": int(s.expected_runs.sum()),
        "n_levels": len(s.levels), "n_methods": len(s.methods), "n_u": len(s.u), "n_v": len(s.v),
        "trials": s.expected_trials,
        "outcome_counts": [(n, int(c)) for n, c in zip(s.count_names, counts)],
        "duplicates": s.duplicates, "off_grid": s.off_grid, "g_rule": tables.g_rule_text(s),
        "notes": list(s.notes), "manifest_text": manifest_text,
        "definitions": definitions.all_definitions(s.reading, s.literal_g),
        "geometry": {"mouth_x": f"{MOUTH_X_M:.2f}", "mouth_radius": f"{MOUTH_RADIUS_M:.2f}",
                     "throat_radius": f"{THROAT_RADIUS_M:.2f}", "tube_length": f"{TUBE_LENGTH_M:.1f}"},
        "reading": s.reading,
        "level_tables": [_level_table(s, i) for i in range(len(s.levels))],
        "table_files": table_files,
        "delta_rows": [[r["label"], _f(r["score_L1"]), _f(r["score_L2"]), f"{r['delta']:+.3f}", _f(r["sd"]),
                        _f(r["se"])] for r in tables.delta_rows(s)],
        "sensitivity": sensitivity,
        "figures": figures,
        "method_maps": method_maps,
        "ours_note": tables.OURS_NOTE if any(method_label(m) != method_name(m) for m in s.methods) else "",
        "sections": list(sections), "go_around": go_around,
    }
    return _environment().get_template("report.html.j2").render(**context)


REPORT_PAGE = "index.html"


def write_report(sweep, summary, out_dir, by_reading=None, region_dirs=(), go_around=None):
    """Writes index.html, the tables (md/csv) and every figure into out_dir under the write rule
    (safe_write; the sweep's results log and manifest are its inputs, never replaced; every name is
    checked before the first is written). Returns index.html's path.
    by_reading: {reading: Summary} of the same runs for the sensitivity table. region_dirs: region
    studies (docs/regions.md), each a section with its outputs in out_dir/region<k>/; go_around:
    (single_dir, go_around_dir), the go-around comparison's section (docs/go-around.md)."""
    from . import regions
    studies = [regions.load_study(d, summary.reading) for d in region_dirs]  # every input read before anything is written
    ga = regions.go_around_section(*go_around) if go_around else None
    inputs = tuple(getattr(sweep, "inputs", ())) + tuple(p for st in studies for p in st.inputs)
    with safe_write.output_dir(out_dir, inputs) as od:
        od.check_all(list(plots.figure_names(summary).values()) + tables.table_names(summary) + [REPORT_PAGE])
        sections = []
        for k, st in enumerate(studies):
            o = regions.write_outputs(st, os.path.join(od.path, f"region{k + 1}"))
            sections.append(regions.section(o, lambda p: os.path.relpath(p, od.path)))
        figs = plots.all_figures(summary, od)
        tpaths = tables.write_tables(summary, od, by_reading)
        rel = {k: os.path.relpath(p, od.path) for k, p in figs.items()}
        html_text = render_report(sweep, summary, rel, [os.path.relpath(p, od.path) for p in tpaths], by_reading,
                                  sections, ga)
        return od.write_text(REPORT_PAGE, html_text)
