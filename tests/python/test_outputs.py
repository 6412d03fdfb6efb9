"""Tables, figures and the HTML report produced from a synthetic sweep directory (conftest.small_sweep:
pure-pursuit ideal everywhere -> score 1; pgcc never crosses -> score 0, all 18 runs timeouts)."""

import csv
import html.parser
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from libdock_tools import plots, report, tables
from libdock_tools.sweep import SweepError, grid_from_manifest, summarise_sweep


def test_summary_of_the_small_sweep(small_sweep):
    sw, s = summarise_sweep(small_sweep)
    assert s.levels.tolist() == [1] and s.methods.tolist() == [1, 2]
    assert s.u.tolist() == [-0.1, 0.0, 0.1] and s.v.tolist() == [-0.1, 0.0, 0.1]
    assert s.runs.tolist() == [[18, 18]] and s.expected_runs.tolist() == [[18, 18]]
    assert s.score[0].tolist() == pytest.approx([1.0, 0.0])
    # every per-trial map is all ones (pure-pursuit) or all -1 (pgcc): scores 1, 1 and 0, 0; std 0
    assert s.score_mean[0].tolist() == pytest.approx([1.0, 0.0])
    assert s.score_std[0].tolist() == pytest.approx([0.0, 0.0])
    # docked, missed, timeout, stuck, diverged, guidance_fault, vehicle_lost, link_fault, other
    assert s.counts[0, 0].tolist() == [18, 0, 0, 0, 0, 0, 0, 0, 0]
    assert s.counts[0, 1].tolist() == [0, 0, 18, 0, 0, 0, 0, 0, 0]
    # m_l = m_T + M|v1| - M|v2| = 5 + 52 * 1.0 - 52 * 0.8 = 5 + 52 - 41.6 = 15.4 N s
    assert s.mean_m_l[0, 0] == pytest.approx(15.4)
    assert np.isnan(s.mean_m_l[0, 1])
    assert s.notes == []


def test_tables_markdown_and_csv(small_sweep, tmp_path):
    _, s = summarise_sweep(small_sweep)
    paths = tables.write_tables(s, tmp_path / "t")
    names = sorted(os.path.basename(p) for p in paths)
    assert names == ["scores.md", "scores_level1.csv", "scores_level1.md"]
    with open(tmp_path / "t" / "scores_level1.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["method"] for r in rows] == ["pure-pursuit", "pgcc"]
    assert float(rows[0]["score"]) == pytest.approx(1.0) and float(rows[1]["score"]) == 0.0
    assert rows[1]["timeout"] == "18" and rows[0]["docked"] == "18" and rows[0]["runs"] == "18"
    md = open(tmp_path / "t" / "scores_level1.md").read()
    assert "| pure-pursuit | 1.000 | 1.000 | 0.000 | 2 | 18/18 | 18 |" in md
    assert "| pgcc | 0.000 |" in md
    assert "trapezoid" in md and "ddof = 1" in md   # the definitions stand next to the table


class _Imgs(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.srcs = []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.srcs.append(dict(attrs)["src"])


def test_report(small_sweep, tmp_path):
    sw, s = summarise_sweep(small_sweep)
    out = tmp_path / "rep"
    from libdock_tools.cli import _all_readings
    path = report.write_report(sw, s, str(out), _all_readings(sw, s))
    text = open(path, encoding="utf-8").read()
    p = _Imgs()
    p.feed(text)
    # scores + gmap + collision + one g_bar figure per (level, method)
    assert len(p.srcs) == 5
    for src in p.srcs:
        assert not src.startswith(("http:", "https:", "/")), "report must be readable offline"
        f = out / src
        assert f.is_file() and open(f, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    assert "36 runs used of 36" in text
    assert "trapezoid" in text and "ddof = 1" in text and "alpha_o = atan2(-y, -x)" in text
    assert "reading &#39;survey&#39;" in text
    # the sensitivity table has one column per reading
    assert "<th>survey</th><th>nose</th><th>course</th>" in text
    assert "<td>pure-pursuit</td><td>1.000</td>" in text and "<td>pgcc</td><td>0.000</td>" in text


def _colour(png, rgb, tol=0.06):
    """Mask of the pixels of a PNG within tol of an RGB colour (channels in 0..1)."""
    import matplotlib.image
    img = matplotlib.image.imread(png)[..., :3]
    return np.abs(img - np.asarray(rgb)).max(axis=-1) < tol


BLACK, WHITE = (0.0, 0.0, 0.0), (1.0, 1.0, 1.0)


def test_figures_show_what_they_draw(small_sweep, tmp_path):
    """Each figure of the small sweep drawn as the model says (a blank or swapped plot fails):
    the colour map is hot_r over [0, 1], so g = 1 is black and g <= 0 white (plots.CMAP)."""
    _, s = summarise_sweep(small_sweep)
    figs = plots.all_figures(s, str(tmp_path / "f"))
    assert set(figs) == {"gmap", "scores", "collision", "gbar_level1_pure-pursuit", "gbar_level1_pgcc"}
    # pure-pursuit: g_bar = 1 at every current -> its 2-D map and 3-D surface are black; pgcc:
    # g_bar = -1 -> white cells (black only in the axes and the "-1.00" labels)
    pp, pg = figs["gbar_level1_pure-pursuit"], figs["gbar_level1_pgcc"]
    assert _colour(pp, BLACK).mean() > 0.15
    assert _colour(pg, BLACK).mean() < 0.03 and _colour(pg, WHITE).mean() > 0.85
    # g over (y_e, alpha) takes every value: black (g = 1 on the alpha_o line), hot_r(0.5) = (1, 0.349, 0)
    # in between, white where g <= 0
    gm = figs["gmap"]
    assert _colour(gm, BLACK).mean() > 0.003 and _colour(gm, (1.0, 0.349, 0.0)).mean() > 0.005
    assert _colour(gm, WHITE).mean() > 0.2
    # one level: the bars are viridis(0.15) = (0.273, 0.205, 0.502); pure-pursuit (first, score 1) has a
    # bar of height 1 of the axis' 1.05 (hundreds of pixel rows), pgcc (score 0) none: every column
    # with a tall run of bar pixels lies in the left half (the legend's patch is a few rows high)
    bar = _colour(figs["scores"], (0.273, 0.205, 0.502))
    tall = np.nonzero(bar.sum(axis=0) > 100)[0]
    assert len(tall) > 50 and tall.max() < bar.shape[1] / 2
    # collision: the 18 pure-pursuit runs through the throat, one point (m_l 15.4 N s, g 1) in C0 blue
    assert _colour(figs["collision"], (0.122, 0.467, 0.706), 0.05).sum() >= 5


def test_incomplete_sweep_is_flagged(small_sweep, tmp_path):
    # Manifest asks for 3 trials but only 2 were run: 18 of 27 runs, noted, score still computed.
    m = json.load(open(os.path.join(small_sweep, "manifest.json")))
    m["trials"] = 3
    m["run_count"] = 54
    json.dump(m, open(os.path.join(small_sweep, "manifest.json"), "w"))
    _, s = summarise_sweep(small_sweep)
    assert s.expected_runs.tolist() == [[27, 27]]
    assert any("fewer runs than the grid asks for" in n for n in s.notes)


def test_bad_manifest(small_sweep):
    open(os.path.join(small_sweep, "manifest.json"), "w").write("{not json")
    with pytest.raises(SweepError, match=r"manifest.json: not valid JSON \(line 1"):
        summarise_sweep(small_sweep)


def test_grid_from_manifest():
    # the manifest is read by format and version (sweep.check_manifest); the grid is its two axes
    assert grid_from_manifest({"currents_u_mps": [-0.1, 0.1], "currents_v_mps": [0]})[0].tolist() == [-0.1, 0.1]
    assert grid_from_manifest({}) is None


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "libdock_tools.cli", *args], capture_output=True, text=True,
                          cwd=cwd, env={**os.environ, "MPLBACKEND": "Agg"})


def test_cli_score_tables_plots_report_gmap(small_sweep, tmp_path):
    cp = _cli("score", "--json", small_sweep)
    assert cp.returncode == 0, cp.stderr
    d = json.loads(cp.stdout)
    assert [r["score"] for r in d["levels"]["1"]] == pytest.approx([1.0, 0.0]) and d["runs"] == 36
    cp = _cli("tables", small_sweep, "--out", str(tmp_path / "tab"))
    assert cp.returncode == 0 and (tmp_path / "tab" / "scores_level1.csv").is_file()
    cp = _cli("report", small_sweep)
    assert cp.returncode == 0, cp.stderr
    assert cp.stdout.strip() == f"report: {os.path.join(small_sweep, 'report', 'index.html')}"
    cp = _cli("gmap", "--out", str(tmp_path / "g.png"))
    assert cp.returncode == 0 and (tmp_path / "g.png").is_file()
    cp = _cli("plots", small_sweep, "--out", str(tmp_path / "pl"))
    assert cp.returncode == 0 and len(os.listdir(tmp_path / "pl")) == 5
    cp = _cli("nonsense")
    assert cp.returncode == 2 and "invalid choice" in cp.stderr


def test_docs_embed_the_definitions():
    # docs/scoring.md carries the same definitions text as the tables and the report
    from libdock_tools import definitions
    here = os.path.dirname(os.path.abspath(__file__))
    doc = open(os.path.join(here, "..", "..", "docs", "scoring.md"), encoding="utf-8").read()
    block = doc.split("<!-- definitions:begin -->\n", 1)[1].split("<!-- definitions:end -->", 1)[0]
    assert block == definitions.text()
