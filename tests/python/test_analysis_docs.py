"""docs/analysis.md: its three worked examples run as written (the shell lines through dock-tools'
own entry point, the Python blocks executed) on a synthetic sweep laid out as the page expects, each
result checked against the tools' own scoring or an independent numpy computation; its column
tables equal to what the code produces."""

import os
import re
import shlex

import numpy as np
import pytest

from libdock_tools import cli, columns, frames, synth
from libdock_tools._lcm import dock
from libdock_tools.constants import METHOD_NAMES
from libdock_tools.logio import CHANNEL_TYPES, read_results, to_structured
from libdock_tools.sweep import summarise_sweep

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
DOC = os.path.join(ROOT, "docs", "analysis.md")

CURRENTS = (-0.4, -0.2, 0.0, 0.2, 0.4)
LEVELS = (1, 2, 3)
METHODS = (1, 6, 7)
TRIALS = 3


def doc_text():
    return open(DOC, encoding="utf-8").read()


def example(name):
    """The (shell lines, python code) of the example marked <!-- example: name --> in the page."""
    text = doc_text()
    start = text.index(f"<!-- example: {name} -->")
    end = text.find("<!-- example:", start + 1)
    part = text[start:end if end != -1 else len(text)]
    sh = re.findall(r"```sh\n(.*?)```", part, re.S)
    py = re.findall(r"```python\n(.*?)```", part, re.S)
    assert len(py) == 1, f"example {name}: expected one python block"
    lines = [ln for block in sh for ln in block.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    return lines, py[0]


@pytest.fixture
def study(tmp_path, monkeypatch):
    """A synthetic sweep at results/default (3 levels x 3 methods x 5 x 5 currents x 3 trials =
    675 runs) in a fresh working directory, as the page's examples expect it."""
    monkeypatch.chdir(tmp_path)
    synth.write_sweep_dir("results/default", levels=LEVELS, methods=METHODS, currents=CURRENTS, trials=TRIALS)
    return tmp_path


def run_example(name, capsys):
    lines, code = example(name)
    for ln in lines:
        argv = shlex.split(ln)
        assert argv[0] == "dock-tools", ln
        assert cli.main(argv[1:]) == 0, (ln, capsys.readouterr().err)
    ns = {"__name__": f"analysis_example_{name}"}
    exec(compile(code, f"docs/analysis.md:{name}", "exec"), ns)
    return ns


def test_example_score_table_equals_dock_tools_tables(study, capsys):
    ns = run_example("score-table", capsys)
    mine = ns["mine"]
    # the example compared itself with tables/*.csv; check it against the summary, unrounded, too
    _, s = summarise_sweep("results/default")
    assert len(mine) == len(LEVELS) * len(METHODS)
    for i, lvl in enumerate(s.levels):
        for j, mid in enumerate(s.methods):
            row = mine[(mine.level == lvl) & (mine.method_id == mid)].iloc[0]
            assert row.score == pytest.approx(s.score[i, j], abs=1e-12)
            assert row.trial_mean == pytest.approx(s.score_mean[i, j], abs=1e-12)
            assert row.trial_std == pytest.approx(s.score_std[i, j], abs=1e-12)
            assert row.n_maps == s.n_trial_maps[i, j] and row.runs == s.runs[i, j]
            assert row.docked == s.counts[i, j, 0] and row.timeout == s.counts[i, j, 2]
            assert row.mean_m_l_Ns == pytest.approx(s.mean_m_l[i, j], abs=1e-9)
    assert "score" in capsys.readouterr().out


def test_example_duckdb_worst_currents(study, capsys):
    ns = run_example("duckdb-worst", capsys)
    worst = ns["worst"]
    # the tools' own mean map of sliding-path: the three lowest g_bar of each level, ties by current
    _, s = summarise_sweep("results/default")
    j = list(s.methods).index(7)
    expect = []
    for i, lvl in enumerate(s.levels):
        cells = sorted((s.gbar[i, j, iu, iv], u, v, int(s.nruns[i, j, iu, iv]))
                       for iu, u in enumerate(s.u) for iv, v in enumerate(s.v))
        expect += [(int(lvl),) + c for c in cells[:3]]
    assert len(worst) == 3 * len(LEVELS)
    for (lvl, g, u, v, n), row in zip(expect, worst.itertuples()):
        assert (row.level, row.runs) == (lvl, n)
        assert row.u_c_mps == pytest.approx(u) and row.v_c_mps == pytest.approx(v)
        assert row.g_bar == pytest.approx(g, abs=1e-12)
    # docked counted independently from the results log
    r, _ = read_results("results/default/results.lcmlog")
    for row in worst.itertuples():
        sel = ((r["level"] == row.level) & (r["method_id"] == 7) & (np.abs(r["current_x_mps"] - row.u_c_mps) < 1e-9)
               & (np.abs(r["current_y_mps"] - row.v_c_mps) < 1e-9))
        assert row.docked == int((r["outcome"][sel] == 0).sum())
    # the manifest read back from the Parquet file's metadata by DuckDB
    assert ns["manifest"]["trials"] == TRIALS and ns["manifest"]["synthetic"] is True
    assert "runs asked for" in capsys.readouterr().out


def test_example_heading_per_level(study, capsys):
    ns = run_example("heading-spread", capsys)
    spread = ns["spread"]
    r, _ = read_results("results/default/results.lcmlog")
    for lvl in LEVELS:
        for mid in METHODS:
            sel = (r["level"] == lvl) & (r["method_id"] == mid) & (r["mouth_crossed"] == 1)
            deg = np.degrees(r["mouth_heading_rad"][sel])
            row = spread.loc[(lvl, METHOD_NAMES[mid])]
            assert row["count"] == sel.sum()
            assert row["mean"] == pytest.approx(round(float(deg.mean()), 2), abs=0.0051)
            assert row["std"] == pytest.approx(round(float(deg.std(ddof=1)), 2), abs=0.0051)
            assert row["95%"] == pytest.approx(round(float(np.percentile(deg, 95)), 2), abs=0.0051)


# --- the column tables of the page ------------------------------------------------------------------

def lcm_comments(type_name):
    """{field: comment} from lcmtypes/<type>.lcm, the [unit] dropped."""
    out = {}
    for line in open(os.path.join(ROOT, "lcmtypes", f"{type_name}.lcm"), encoding="utf-8"):
        m = re.match(r"\s*[\w]+\s+(\w+)(\[\d+\])?;\s*//\s*(.*)$", line)
        if m:
            out[m.group(1)] = re.sub(r"\s*\[[^\]]*\]", "", m.group(3)).strip()
    return out


def runs_table():
    empty = to_structured([], dock.run_result_t)
    cols = frames.runs_frame(empty, {"guidance": "host"})[0].columns
    lcm = lcm_comments("run_result_t")
    rows = ["| column | unit | what |", "|---|---|---|"]
    for c in cols:
        what = columns.DIMENSIONLESS[c][1] if c in columns.DIMENSIONLESS else lcm[c]
        rows.append(f"| `{c}` | {columns.unit_of(c)} | {what.replace('|', chr(92) + '|')} |")
    return "\n".join(rows)


def channel_list():
    out = []
    for ch, t in CHANNEL_TYPES.items():
        if ch == "RUN_RESULT":
            continue
        cols = frames.channel_frame(to_structured([], t), t).columns
        out.append(f"- `{ch}` (`dock.{t.__name__}`): " + ", ".join(f"`{c}`" for c in cols))
    return "\n".join(out)


def block(name):
    text = doc_text()
    m = re.search(rf"<!-- {name}:begin -->\n(.*?)\n<!-- {name}:end -->", text, re.S)
    assert m, f"docs/analysis.md has no {name} block"
    return m.group(1)


def test_runs_column_table_is_the_codes():
    assert block("runs-columns") == runs_table()


def test_channel_column_list_is_the_codes():
    assert block("channel-columns") == channel_list()


if __name__ == "__main__":  # prints the blocks, to paste into the page after a change
    print(runs_table())
    print()
    print(channel_list())
