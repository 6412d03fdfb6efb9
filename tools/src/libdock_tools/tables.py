"""Score tables, one per level (method, score, per-trial score mean and std, run counts), the
Level 2 minus Level 1 differences and the sensitivity of the scores to the entrance reading.

Markdown and CSV. The definitions printed under the tables come from definitions.py.
"""

from __future__ import annotations

import csv
import io

import numpy as np

from . import definitions, safe_write
from .analysis import READINGS
from .constants import method_name

COLUMNS = ["method", "method_id", "score", "trial_mean", "trial_std", "n_maps", "runs", "expected_runs",
           "docked", "missed", "timeout", "stuck", "diverged", "guidance_fault", "vehicle_lost", "link_fault",
           "other", "mean_m_l_Ns"]


def level_rows(summary, level_index):
    """Rows (dicts) of one level's table, in method-id order."""
    s = summary
    rows = []
    for j, mid in enumerate(s.methods):
        c = dict(zip(s.count_names, (int(n) for n in s.counts[level_index, j])))
        rows.append({
            "method": method_name(mid), "method_id": int(mid),
            "score": float(s.score[level_index, j]),
            "trial_mean": float(s.score_mean[level_index, j]),
            "trial_std": float(s.score_std[level_index, j]),
            "n_maps": int(s.n_trial_maps[level_index, j]),
            "runs": int(s.runs[level_index, j]), "expected_runs": int(s.expected_runs[level_index, j]),
            **c,
            "mean_m_l_Ns": float(s.mean_m_l[level_index, j]),
        })
    return rows


def _fmt(v, nd=3):
    if isinstance(v, float):
        return "n/a" if not np.isfinite(v) else f"{v:.{nd}f}"
    return str(v)


def g_rule_text(summary):
    """One line: the reading g was computed in and what the non-docked rule did."""
    if summary.literal_g:
        return f"g in reading '{summary.reading}', eq. (46) alone (--literal-g), also for runs that did not dock."
    return (f"g in reading '{summary.reading}'; runs that did not dock get min(g, 0): {summary.capped} of them "
            f"had a positive g set to 0.")


def definitions_text(summary):
    return definitions.text(summary.reading, summary.literal_g).rstrip("\n")


def markdown_table(summary, level_index, with_definition=True):
    rows = level_rows(summary, level_index)
    lvl = int(summary.levels[level_index])
    head = ["method", "score", "trial mean", "trial std", "n maps", "runs", "docked", "missed", "timeout",
            "stuck", "diverged", "fault", "mean m_l [N s]"]
    out = [f"### Level {lvl}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        runs = f"{r['runs']}/{r['expected_runs']}"
        cells = [r["method"], _fmt(r["score"]), _fmt(r["trial_mean"]), _fmt(r["trial_std"]), str(r["n_maps"]),
                 runs, str(r["docked"]), str(r["missed"]), str(r["timeout"]), str(r["stuck"]),
                 str(r["diverged"]), str(r["guidance_fault"]), _fmt(r["mean_m_l_Ns"], 2)]
        out.append("| " + " | ".join(cells) + " |")
    if with_definition:
        out += ["", definitions_text(summary), "", g_rule_text(summary)]
    return "\n".join(out) + "\n"


def delta_rows(summary, level_a=1, level_b=2):
    """Per method: score(level_b) - score(level_a) with its sd and se (definitions.DELTA_DEFINITION).
    Empty when either level is missing."""
    lv = [int(x) for x in summary.levels]
    if level_a not in lv or level_b not in lv:
        return []
    ia, ib = lv.index(level_a), lv.index(level_b)
    rows = []
    for j, mid in enumerate(summary.methods):
        sa, sb = float(summary.score[ia, j]), float(summary.score[ib, j])
        da, db = float(summary.score_std[ia, j]), float(summary.score_std[ib, j])
        na, nb = int(summary.n_trial_maps[ia, j]), int(summary.n_trial_maps[ib, j])
        sd = float(np.hypot(da, db)) if np.isfinite(da) and np.isfinite(db) else float("nan")
        se = (float(np.sqrt(da * da / na + db * db / nb)) if na > 0 and nb > 0 and np.isfinite(sd)
              else float("nan"))
        rows.append({"method": method_name(mid), "method_id": int(mid), f"score_L{level_a}": sa,
                     f"score_L{level_b}": sb, "delta": sb - sa, "sd": sd, "se": se})
    return rows


def markdown_delta(summary, level_a=1, level_b=2):
    rows = delta_rows(summary, level_a, level_b)
    if not rows:
        return ""
    out = [f"### Level {level_b} minus Level {level_a}", "",
           f"| method | L{level_a} score | L{level_b} score | L{level_b} - L{level_a} | sd | se |", "|---|---|---|---|---|---|"]
    for r in rows:
        out.append(f"| {r['method']} | {_fmt(r[f'score_L{level_a}'])} | {_fmt(r[f'score_L{level_b}'])} | "
                   f"{r['delta']:+.3f} | {_fmt(r['sd'])} | {_fmt(r['se'])} |")
    return "\n".join(out) + "\n"


def sensitivity_rows(by_reading):
    """by_reading: {reading: Summary} of the same runs. Rows per (level, method): score per reading."""
    first = next(iter(by_reading.values()))
    rows = []
    for i, lvl in enumerate(first.levels):
        for j, mid in enumerate(first.methods):
            row = {"level": int(lvl), "method": method_name(mid), "method_id": int(mid)}
            for reading, s in by_reading.items():
                row[reading] = float(s.score[i, j])
            rows.append(row)
    return rows


def markdown_sensitivity(by_reading):
    readings = [r for r in READINGS if r in by_reading]
    out = ["### Score in each reading of the entrance", "",
           "| level | method | " + " | ".join(readings) + " |", "|---|---|" + "---|" * len(readings)]
    for r in sensitivity_rows(by_reading):
        out.append(f"| {r['level']} | {r['method']} | " + " | ".join(_fmt(r[x]) for x in readings) + " |")
    return "\n".join(out) + "\n"


def csv_table(summary, level_index):
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=["level"] + COLUMNS, lineterminator="\n")
    w.writeheader()
    for r in level_rows(summary, level_index):
        r = {k: (_fmt(v, 6) if isinstance(v, float) else v) for k, v in r.items()}
        w.writerow({"level": int(summary.levels[level_index]), **r})
    return buf.getvalue()


def table_names(summary):
    """The file names write_tables writes for a summary."""
    return [f"scores_level{int(lvl)}.{ext}" for lvl in summary.levels for ext in ("md", "csv")] + ["scores.md"]


def write_tables(summary, out, by_reading=None, inputs=()):
    """Writes scores_level<N>.md / .csv per level, and scores.md with all levels, the Level 2 minus
    Level 1 table and (when by_reading is given) the sensitivity table, into `out` (a directory
    path or a safe_write.OutputDir; every name checked before the first is written). inputs: the
    files the tables were computed from (never replaced). Returns the paths."""
    paths = []
    defs = definitions_text(summary) + "\n\n" + g_rule_text(summary) + "\n"
    allmd = ["# Scores per level", ""]
    with safe_write.as_output_dir(out, inputs) as od:
        od.check_all(table_names(summary))
        for i, lvl in enumerate(summary.levels):
            md = markdown_table(summary, i, with_definition=False)
            for ext, text in (("md", md + "\n" + defs), ("csv", csv_table(summary, i))):
                paths.append(od.write_text(f"scores_level{int(lvl)}.{ext}", text))
            allmd += [md]
        delta = markdown_delta(summary)
        if delta:
            allmd += [delta]
        if by_reading:
            allmd += [markdown_sensitivity(by_reading)]
        allmd += [defs]
        if summary.notes:
            allmd += ["Notes:", ""] + [f"- {n}" for n in summary.notes] + [""]
        paths.append(od.write_text("scores.md", "\n".join(allmd)))
    return paths
