"""`dock-tools report`: one offline HTML page tying the tables, the figures and the definitions together.

The page (index.html) references its PNGs by relative path; they are written beside it, so the
folder can be copied and opened without a network.
"""

from __future__ import annotations

import datetime as _dt
import html
import json
import os

import numpy as np

from . import plots, tables
from .constants import MOUTH_RADIUS_M, MOUTH_X_M, THROAT_RADIUS_M, TUBE_LENGTH_M, W1, W2, method_name

_CSS = """
body { font-family: sans-serif; max-width: 1150px; margin: 1em auto; color: #222; }
table { border-collapse: collapse; margin: 0.5em 0 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 3px 7px; text-align: right; }
th:first-child, td:first-child { text-align: left; }
th { background: #eee; }
img { max-width: 100%; border: 1px solid #ddd; margin: 4px 0; }
.def { background: #f7f7f2; border-left: 4px solid #aa8; padding: 0.4em 1em; }
.note { color: #844; }
code { background: #f0f0f0; padding: 0 3px; }
"""

DEFINITIONS_HTML = f"""
<div class="def">
<p><b>Geometric value g</b> (survey eqs. 43-46, reading of docs/conventions.md). At the first crossing of
the entrance section (the mouth plane, x = {MOUTH_X_M:.2f} m) by the vehicle's nose, with nose position
(x<sub>e</sub>, y<sub>e</sub>) and heading &alpha;:
&alpha;<sub>o</sub> = atan2(&minus;y<sub>e</sub>, &minus;x<sub>e</sub>) (bearing to the station centre),
e<sub>&alpha;</sub> = wrap(&alpha; &minus; &alpha;<sub>o</sub>),
w = w<sub>1</sub> = {W1:g} when sgn(y<sub>e</sub>) = sgn(e<sub>&alpha;</sub>), else w<sub>2</sub> = {W2:g};
g = 1 &minus; w |e<sub>&alpha;</sub>| (1 + |&alpha;<sub>o</sub>|), angles in radians.
A run whose nose never crossed the entrance plane (timeout, or stuck / diverged before it) has g = &minus;1.
A crossing outside the mouth rim (|y<sub>e</sub>| &gt; {MOUTH_RADIUS_M:.2f} m: the vehicle did not enter) gets
min(g, 0), so that g &le; 0 whenever the vehicle does not enter, as the survey designed g (the printed formula
alone gives g up to 1 to a vehicle aimed at the centre from beside the rim); <code>--literal-g</code> turns this off.</p>
<p><b>Mean map</b> g&#772;(v<sub>c</sub>): the mean of g over the trials at each current of the grid.</p>
<p><b>Score</b>: the volume under max(g&#772;, 0) over the current grid divided by the volume of g&#772; = 1
over the same grid. <b>Integration rule</b>: the 2-D trapezoid rule on the grid points (the exact volume
under the bilinear interpolant): weights w<sub>ij</sub> = w<sub>i</sub> w<sub>j</sub> with 1-D weights
&Delta;/2 at the two ends of an axis and &Delta; inside, so score = &Sigma; w<sub>ij</sub> max(g&#772;<sub>ij</sub>, 0)
/ &Sigma; w<sub>ij</sub>. All g&#772; = 1 gives 1; all g&#772; &le; 0 gives 0. A grid point without runs counts as 0.</p>
<p><b>Score mean and standard deviation</b>: per-trial map k holds the g of trial k at every current;
its score is computed with the same rule. "trial mean" and "trial std" are the mean and the sample
standard deviation (ddof = 1) of these per-trial scores over the complete per-trial maps ("n maps").
Because of the max(&middot;, 0), the trial mean differs from the score of the mean map.</p>
<p><b>Collision analysis</b> (eqs. 39-42): m<sub>s1</sub> = M|v<sub>1</sub>|, m<sub>s2</sub> = M|v<sub>2</sub>| at the mouth
and throat crossings, m<sub>T</sub> the thrusters' surge impulse between them,
m<sub>l</sub> = m<sub>T</sub> + m<sub>s1</sub> &minus; m<sub>s2</sub>; "mean m_l" averages runs that crossed both sections.</p>
<p><b>Station geometry</b> (our assumption, docs/vehicle-and-station-sources.md): mouth plane x = {MOUTH_X_M:.2f} m,
mouth radius {MOUTH_RADIUS_M:.2f} m, throat radius {THROAT_RADIUS_M:.2f} m at x = 0, tube radius
{THROAT_RADIUS_M:.2f} m, length {TUBE_LENGTH_M:.1f} m. Colour maps: 'hot' reversed, black = perfect entrance
(g = 1), white = failure (g &le; 0).</p>
</div>
"""


def _html_table(summary, i):
    rows = tables.level_rows(summary, i)
    head = ["method", "score", "trial mean", "trial std", "n maps", "runs / expected", "docked", "missed",
            "timeout", "stuck", "diverged", "mean m_l [N s]"]
    f = lambda v, nd=3: "n/a" if not np.isfinite(v) else f"{v:.{nd}f}"  # noqa: E731
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    for r in rows:
        cells = [r["method"], f(r["score"]), f(r["trial_mean"]), f(r["trial_std"]), r["n_maps"],
                 f"{r['runs']} / {r['expected_runs']}", r["docked"], r["missed"], r["timeout"], r["stuck"],
                 r["diverged"], f(r["mean_m_l_Ns"], 2)]
        out.append("<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def write_report(sweep, summary, out_dir):
    """Writes index.html, the tables (md/csv) and every figure into out_dir. Returns index.html's path."""
    os.makedirs(out_dir, exist_ok=True)
    figs = plots.all_figures(summary, out_dir)
    tpaths = tables.write_tables(summary, out_dir)
    s = summary
    total_runs = int(s.runs.sum())
    expected = int(s.expected_runs.sum())
    counts = s.counts.sum(axis=(0, 1))
    rel = lambda p: html.escape(os.path.relpath(p, out_dir))  # noqa: E731
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'><title>libdock docking study report</title>",
        f"<style>{_CSS}</style></head><body>",
        "<h1>libdock docking study report</h1>",
        f"<p>Sweep: <code>{html.escape(os.path.abspath(sweep.path))}</code>; written "
        f"{_dt.datetime.now(_dt.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}.</p>",
        "<h2>Runs</h2>",
        f"<p>{total_runs} runs used of {expected} the grid asks for "
        f"({len(s.levels)} levels x {len(s.methods)} methods x {len(s.u)} x {len(s.v)} currents x "
        f"{s.expected_trials} trials); outcomes: "
        + ", ".join(f"{n} {int(c)}" for n, c in zip(s.count_names, counts)) + ".</p>",
        f"<p>Duplicates dropped: {s.duplicates}; runs off the grid: {s.off_grid}. "
        f"{html.escape(tables.g_rule_text(s))}</p>",
    ]
    if s.notes:
        parts.append("<ul>" + "".join(f"<li class='note'>{html.escape(n)}</li>" for n in s.notes) + "</ul>")
    if sweep.manifest:
        mtxt = json.dumps(sweep.manifest, indent=1, default=str)
        if len(mtxt) > 4000:
            mtxt = mtxt[:4000] + "\n..."
        parts.append(f"<details><summary>manifest.json</summary><pre>{html.escape(mtxt)}</pre></details>")
    parts += ["<h2>Definitions</h2>", DEFINITIONS_HTML, "<h2>Scores per level</h2>"]
    for i, lvl in enumerate(s.levels):
        parts += [f"<h3>Level {int(lvl)}</h3>", _html_table(s, i)]
    parts.append("<p>Tables as files: " + ", ".join(f"<a href='{rel(p)}'>{rel(p)}</a>" for p in tpaths) + "</p>")
    parts += ["<h2>Score summary (cf. survey Fig. 21)</h2>", f"<img src='{rel(figs['scores'])}' alt='scores'>",
              "<h2>Geometric value for our station (cf. survey Fig. 19)</h2>",
              f"<img src='{rel(figs['gmap'])}' alt='g map'>",
              "<h2>Geometric value against the collision analysis</h2>",
              "<p>Each point is a run whose nose crossed both the mouth and the throat planes; the survey "
              "chose the weights w1, w2 so that g follows the momentum lost m_l.</p>",
              f"<img src='{rel(figs['collision'])}' alt='g against m_l'>",
              "<h2>Mean geometric value over the current grid (cf. survey Figs. 22-27)</h2>"]
    for i, lvl in enumerate(s.levels):
        parts.append(f"<h3>Level {int(lvl)}</h3>")
        for j, mid in enumerate(s.methods):
            name = f"gbar_level{int(lvl)}_{method_name(mid)}"
            if name in figs:
                parts.append(f"<h4>{html.escape(method_name(mid))}</h4><img src='{rel(figs[name])}' alt='{name}'>")
            else:
                parts.append(f"<h4>{html.escape(method_name(mid))}</h4><p class='note'>no runs</p>")
    parts.append("</body></html>")
    path = os.path.join(out_dir, "index.html")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(parts))
    return path
