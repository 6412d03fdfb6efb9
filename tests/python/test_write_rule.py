"""The write rule per writer (docs/tools.md, "Where outputs land"): for every output path each
dock-tools command writes, a symbolic link planted there and an input found there (a hard link of
the results log or the run log) are refused with one line naming the path, exit 2, nothing written
and nothing behind the link changed. Before the rule every one of these was followed: e.g.
`DIR/report/scores.md -> ../results.lcmlog` replaced the results log by Markdown (rc 0)."""

import os

import pytest

from libdock_tools import cli

from test_inspect import make_run_log

# What each command writes for conftest.small_sweep (Level 1; pure-pursuit and pgcc), from
# docs/tools.md: the g map, the score summary, the collision figure, one g_bar map per (level,
# method); one table per level as .md and .csv and scores.md; the report holds both and index.html.
FIGURES = ["gmap.png", "scores.png", "collision.png", "gbar_level1_pure-pursuit.png", "gbar_level1_pgcc.png"]
TABLES = ["scores_level1.md", "scores_level1.csv", "scores.md"]


def _names(kind):
    return {"report": FIGURES + TABLES + ["index.html"], "tables": TABLES, "plots": FIGURES}[kind]


def _tree(d):
    """{relative path: (is link, bytes or link target)} of everything under d."""
    out = {}
    for root, dirs, files in os.walk(d):
        for n in files + [x for x in dirs if os.path.islink(os.path.join(root, x))]:
            p = os.path.join(root, n)
            rel = os.path.relpath(p, d)
            out[rel] = (True, os.readlink(p)) if os.path.islink(p) else (False, open(p, "rb").read())
    return out


def _run(capsys, *argv):
    rc = cli.main(list(argv))
    err = capsys.readouterr().err
    return rc, err


@pytest.mark.parametrize("kind", ["report", "tables", "plots"])
@pytest.mark.parametrize("plant", ["link-to-log", "link-to-manifest", "hard-link-of-log"])
def test_sweep_writers_refuse_every_output_path(small_sweep, capsys, kind, plant):
    names = _names(kind)
    assert len(names) == {"report": 9, "tables": 3, "plots": 5}[kind]
    for name in names:
        out = os.path.join(small_sweep, kind)
        os.makedirs(out, exist_ok=True)
        target = os.path.join(out, name)
        if plant == "link-to-log":
            os.symlink("../results.lcmlog", target)
        elif plant == "link-to-manifest":
            os.symlink(os.path.join(small_sweep, "manifest.json"), target)
        else:
            os.link(os.path.join(small_sweep, "results.lcmlog"), target)
        before = _tree(small_sweep)
        rc, err = _run(capsys, kind, small_sweep)
        assert rc == 2, (name, err)
        assert err.count("\n") == 1 and err.startswith("dock-tools: error: ") and f"{kind}/{name}" in err, err
        assert ("symbolic link" in err) if plant.startswith("link") else ("inputs" in err), err
        # nothing written anywhere (every name is checked before the first is written), nothing changed
        assert _tree(small_sweep) == before, name
        os.unlink(target)


def test_report_the_issue_case(small_sweep, capsys):
    log = os.path.join(small_sweep, "results.lcmlog")
    data = open(log, "rb").read()
    os.makedirs(os.path.join(small_sweep, "report"))
    os.symlink("../results.lcmlog", os.path.join(small_sweep, "report", "scores.md"))
    rc, err = _run(capsys, "report", small_sweep)
    assert rc == 2 and "report/scores.md: a symbolic link to '../results.lcmlog'" in err
    assert open(log, "rb").read() == data
    # the link removed, the same command writes the report
    os.unlink(os.path.join(small_sweep, "report", "scores.md"))
    rc, err = _run(capsys, "report", small_sweep)
    assert rc == 0, err
    assert sorted(os.listdir(os.path.join(small_sweep, "report"))) == sorted(_names("report"))


def test_output_directory_that_is_a_link_is_refused(small_sweep, tmp_path, capsys):
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    for kind in ("report", "tables", "plots"):
        os.symlink(elsewhere, os.path.join(small_sweep, kind))
        rc, err = _run(capsys, kind, small_sweep)
        assert rc == 2 and f"{kind}: a symbolic link" in err, err
        assert os.listdir(elsewhere) == []


def test_inspect_refuses_its_input_and_a_link_at_its_output(tmp_path, capsys):
    log = make_run_log(tmp_path / "run.lcmlog")
    data = open(log, "rb").read()
    victim = tmp_path / "victim"
    victim.write_bytes(b"keep")
    for plant in ("link", "hard-link-of-log", "input-named-png"):
        png = tmp_path / "run.png"
        if plant == "link":
            os.symlink(victim, png)
            rc, err = _run(capsys, "inspect", log)
        elif plant == "hard-link-of-log":
            os.link(log, png)
            rc, err = _run(capsys, "inspect", log)
        else:  # the log itself is named run.png: its figure would be run.png
            os.link(log, png)
            rc, err = _run(capsys, "inspect", str(png))
        assert rc == 2 and "run.png" in err and err.count("\n") == 1, (plant, err)
        assert open(log, "rb").read() == data and victim.read_bytes() == b"keep"
        os.unlink(png)
    rc, err = _run(capsys, "inspect", log)
    assert rc == 0, err


def test_gmap_refuses_a_link_at_its_output(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    victim = tmp_path / "victim.lcmlog"
    victim.write_bytes(b"keep")
    for out in ("gmap.png", "sub/g.png"):
        os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
        os.symlink(victim, out)
        rc, err = _run(capsys, "gmap", "--out", out)
        assert rc == 2 and "symbolic link" in err and out in err, err
        assert victim.read_bytes() == b"keep"


def test_gmap_out_a_directory_or_a_name_without_png(tmp_path, capsys):
    # --out DIR writes DIR/gmap.png and prints that path (it wrote DIR.png beside the folder)
    d = tmp_path / "figs"
    d.mkdir()
    rc = cli.main(["gmap", "--out", str(d)])
    out = capsys.readouterr().out.strip()
    assert rc == 0 and out == str(d / "gmap.png") and (d / "gmap.png").is_file()
    assert not (tmp_path / "figs.png").exists()
    # a name without .png is refused by name (it wrote name.png and printed name)
    rc, err = _run(capsys, "gmap", "--out", str(tmp_path / "name"))
    assert rc == 2 and "--out" in err and "ending in .png" in err
    assert not (tmp_path / "name.png").exists() and not (tmp_path / "name").exists()
    # a path ending in / is a directory, made when missing
    rc = cli.main(["gmap", "--out", str(tmp_path / "new") + "/"])
    assert rc == 0 and (tmp_path / "new" / "gmap.png").is_file()
    capsys.readouterr()


def test_bench_keep_never_writes_over_a_real_sweep(small_sweep, capsys):
    before = _tree(small_sweep)
    rc, err = _run(capsys, "bench-score", "--repeats", "1", "--keep", small_sweep)
    assert rc == 2 and "not synthetic" in err, err
    assert _tree(small_sweep) == before


def test_bench_keep_refuses_links_and_rewrites_its_own(tmp_path, capsys):
    from libdock_tools import synth
    victim = tmp_path / "victim"
    victim.write_bytes(b"keep")
    small = dict(levels=(1,), methods=(1,), currents=(0.0,), trials=1)
    for name in ("results.lcmlog", "manifest.json"):
        d = tmp_path / f"keep-{name}"
        d.mkdir()
        os.symlink(victim, d / name)
        with pytest.raises(Exception, match="symbolic link|not synthetic"):
            synth.write_sweep_dir(str(d), **small)
        assert victim.read_bytes() == b"keep"
    d = tmp_path / "own"
    assert synth.write_sweep_dir(str(d), **small) == 1
    assert synth.write_sweep_dir(str(d), **small) == 1   # over its own synthetic sweep


def _sensitivity_study(tmp_path):
    """A one-level sensitivity study of two rows, both run (test_sensitivity's hand-made sweeps)."""
    from libdock_tools import sensitivity
    from libdock_tools.sensitivity import Row
    from test_sensitivity import _row_sweep
    rows = [Row("default", "reference", 1.0, "every default"), Row("a-x3", "a", 3.0, "a x3", ["x.y=3"])]
    d = str(tmp_path / "study")
    sensitivity.prepare(d, sensitivity.study_json([2], "-0.1:0.1:0.1", 1, rows))
    _row_sweep(os.path.join(d, "L2", "default"), 2, 0.0)
    _row_sweep(os.path.join(d, "L2", "a-x3"), 2, 0.2)
    return d


@pytest.mark.parametrize("name", ["tables/sensitivity_level2.md", "tables/sensitivity_level2.csv",
                                  "figures/sensitivity_level2.png", "index.html"])
@pytest.mark.parametrize("plant", ["link-to-log", "hard-link-of-log", "hard-link-of-study"])
def test_sensitivity_report_refuses_every_output_path(tmp_path, capsys, name, plant):
    d = _sensitivity_study(tmp_path)
    out = tmp_path / "rep"
    target = out / name
    os.makedirs(target.parent, exist_ok=True)
    log = os.path.join(d, "L2", "default", "results.lcmlog")
    if plant == "link-to-log":
        os.symlink(log, target)
    elif plant == "hard-link-of-log":
        os.link(log, target)
    else:
        os.link(os.path.join(d, "study.json"), target)
    before, before_out = _tree(d), _tree(str(out))
    rc, err = _run(capsys, "report", d, "--out", str(out))
    assert rc == 2, err
    assert err.count("\n") == 1 and err.startswith("dock-tools: error: ") and name in err, err
    assert ("symbolic link" in err) if plant.startswith("link") else ("inputs" in err), err
    assert _tree(d) == before and _tree(str(out)) == before_out  # nothing written, nothing changed
    os.unlink(target)
    rc, err = _run(capsys, "report", d, "--out", str(out))
    assert rc == 0, err
    assert os.path.getsize(out / "figures" / "sensitivity_level2.png") > 1000


def test_sensitivity_study_file_is_not_written_through_a_link(tmp_path):
    from libdock_tools import safe_write, sensitivity
    from libdock_tools.sensitivity import Row
    victim = tmp_path / "victim.txt"
    victim.write_text("keep")
    d = tmp_path / "study"
    d.mkdir()
    os.symlink(victim, d / "study.json")
    with pytest.raises((safe_write.OutputRefused, sensitivity.StudyError)):
        sensitivity.prepare(str(d), sensitivity.study_json([2], "protocol", 1, [Row("default", "reference", 1.0, "x")]))
    assert victim.read_text() == "keep"
