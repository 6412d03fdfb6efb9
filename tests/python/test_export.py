"""`dock-tools export`: the runs of a sweep through Parquet and CSV back to the results log field by
field, the files' metadata (manifest, export record, units), a partial sweep, a run's log as one
file per channel, and bad input (not a sweep, torn logs, unwritable outputs, a wrong --out) as the
tools' one-line errors with nothing written."""

import json
import os

import pandas as pd
import pyarrow.parquet as pq
import pytest

from libdock_tools import cli, columns
from libdock_tools._lcm import dock
from libdock_tools.constants import METHOD_NAMES
from libdock_tools.export import EXPORT_KEY, MANIFEST_KEY

from conftest import decode_log, event_offsets, varied_manifest, varied_results, write_log, write_sweep
from test_frames import load_quiet, run_log_events

RESULT_FIELDS = list(dock.run_result_t.__slots__)


def run(capsys, *argv):
    rc = cli.main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def one_line_error(err):
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("dock-tools: error: ") and "Traceback" not in err, err
    return lines[0]


def log_messages(sweep_dir):
    return [dock.run_result_t.decode(p) for _, p in decode_log(os.path.join(sweep_dir, "results.lcmlog"))]


def assert_equals_log(df, msgs):
    """Every field of every run of the log equals its row (exact, floats included)."""
    assert len(df) == len(msgs)
    ident = df.set_index(["level", "method_id", "current_index", "trial"])
    assert ident.index.is_unique
    for m in msgs:
        row = ident.loc[(m.level, m.method_id, m.current_index, m.trial)]
        for f in RESULT_FIELDS:
            if f not in ("level", "method_id", "current_index", "trial"):
                assert row[f] == getattr(m, f), (f, row[f], getattr(m, f))


def test_parquet_round_trip(varied_sweep, tmp_path, capsys):
    out = tmp_path / "out" / "runs.parquet"
    rc, stdout, err = run(capsys, "export", varied_sweep, "--out", str(out))
    assert rc == 0 and stdout.strip() == str(out) and err == ""
    back = pd.read_parquet(out)
    assert_equals_log(back, log_messages(varied_sweep))
    frame = load_quiet(varied_sweep)
    pd.testing.assert_frame_equal(back, frame, check_like=False)   # dtypes too (int8 ..., str)
    schema = pq.read_schema(out)
    manifest = json.load(open(os.path.join(varied_sweep, "manifest.json")))
    assert json.loads(schema.metadata[MANIFEST_KEY]) == manifest
    info = json.loads(schema.metadata[EXPORT_KEY])
    assert info["format"] == "libdock-runs" and info["rows"] == 72 and info["expected_runs"] == 72
    assert info["complete"] is True and info["notes"] == [] and info["source"] == os.path.abspath(varied_sweep)
    for f in schema:
        assert f.metadata[b"unit"].decode() == columns.unit_of(f.name), f.name
    assert back.attrs["manifest"] == manifest   # pandas' own key gives attrs back


def test_csv_round_trip(varied_sweep, tmp_path, capsys):
    out = tmp_path / "runs.csv"
    rc, stdout, err = run(capsys, "export", varied_sweep, "--out", str(out))
    assert rc == 0 and stdout.strip() == str(out)
    back = pd.read_csv(out, keep_default_na=False)   # keeps the empty law_settings as ''
    assert list(back.columns) == list(load_quiet(varied_sweep).columns)
    assert_equals_log(back, log_messages(varied_sweep))
    pd.testing.assert_frame_equal(back, load_quiet(varied_sweep), check_dtype=False)
    assert open(out).readline().startswith('"level","method","method_id","current_index"')


def test_default_out_and_the_same_bytes_twice(varied_sweep, capsys):
    rc, stdout, _ = run(capsys, "export", varied_sweep)
    path = os.path.join(varied_sweep, "runs.parquet")
    assert rc == 0 and stdout.strip() == path
    first = open(path, "rb").read()
    rc, _, _ = run(capsys, "export", varied_sweep)
    assert rc == 0 and open(path, "rb").read() == first
    rc, stdout, _ = run(capsys, "export", varied_sweep, "--format", "csv")
    assert rc == 0 and stdout.strip() == os.path.join(varied_sweep, "runs.csv")


def test_results_log_named_directly(varied_sweep, tmp_path, capsys):
    rc, _, _ = run(capsys, "export", os.path.join(varied_sweep, "results.lcmlog"), "--out", str(tmp_path / "r.parquet"))
    assert rc == 0 and len(pd.read_parquet(tmp_path / "r.parquet")) == 72


def test_partial_sweep_exports_what_it_holds_and_says_so(tmp_path, capsys):
    d = write_sweep(tmp_path / "part", varied_results()[:30], varied_manifest())
    out = tmp_path / "part.parquet"
    rc, _, err = run(capsys, "export", d, "--out", str(out))
    assert rc == 0
    assert "dock-tools: note: partial sweep: 30 of the manifest's 72 runs (41.7%)" in err
    info = json.loads(pq.read_schema(out).metadata[EXPORT_KEY])
    assert info["rows"] == 30 and info["expected_runs"] == 72 and info["complete"] is False
    assert any(n.startswith("partial sweep") for n in info["notes"])
    assert len(pd.read_parquet(out)) == 30


def test_torn_results_tail_is_a_note(varied_sweep, tmp_path, capsys):
    log = os.path.join(varied_sweep, "results.lcmlog")
    offs = event_offsets(log)
    data = open(log, "rb").read()
    open(log, "wb").write(data[:offs[-1] + 60])
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(tmp_path / "r.parquet"))
    assert rc == 0 and f"incomplete last event at byte {offs[-1]}" in err
    assert len(pd.read_parquet(tmp_path / "r.parquet")) == 71


@pytest.mark.parametrize("fmt", ["parquet", "csv"])
def test_run_log_one_file_per_channel(tmp_path, capsys, fmt):
    p = write_log(tmp_path / "run.lcmlog", run_log_events())
    out = tmp_path / "chan"
    rc, stdout, err = run(capsys, "export", p, "--out", str(out), "--format", fmt)
    assert rc == 0, err
    assert "SOMETHING_ELSE" in err   # the unknown channel's events are noted
    counts = {}
    for ch, _ in decode_log(p):
        counts[ch] = counts.get(ch, 0) + 1
    del counts["SOMETHING_ELSE"]
    assert sorted(os.listdir(out)) == sorted(f"{ch}.{fmt}" for ch in counts)
    assert stdout.split() == [str(out / f"{ch}.{fmt}") for ch in stdout_order(counts)]
    for ch, n in counts.items():
        path = out / f"{ch}.{fmt}"
        back = pd.read_parquet(path) if fmt == "parquet" else pd.read_csv(path, keep_default_na=False)
        assert len(back) == n, ch
        if fmt == "parquet":
            info = json.loads(pq.read_schema(path).metadata[EXPORT_KEY])
            assert info["channel"] == ch and info["rows"] == n and info["format"] == "libdock-channel"
    nav = pd.read_parquet(out / "NAV_ESTIMATE.parquet") if fmt == "parquet" else pd.read_csv(out / "NAV_ESTIMATE.csv")
    assert nav.utime_us.tolist() == [7, 100_007, 200_007, 300_007]


def stdout_order(counts):
    from libdock_tools.logio import CHANNEL_TYPES
    return [ch for ch in CHANNEL_TYPES if ch in counts]


def test_run_log_default_out(tmp_path, capsys):
    p = write_log(tmp_path / "run7.lcmlog", run_log_events())
    rc, stdout, _ = run(capsys, "export", p)
    assert rc == 0 and os.path.isfile(tmp_path / "run7-channels" / "PLANT_TRUTH.parquet")


# --- bad input: one line, exit 2, nothing written -----------------------------------------------------

def test_not_a_sweep(tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    rc, _, err = run(capsys, "export", str(empty), "--out", str(tmp_path / "r.parquet"))
    assert rc == 2 and "results.lcmlog: no such file" in one_line_error(err)
    rc, _, err = run(capsys, "export", str(tmp_path / "nothing-here"))
    assert rc == 2 and "no such sweep directory or log file" in one_line_error(err)
    text = tmp_path / "notes.lcmlog"
    text.write_text("not a log at all\n")
    rc, _, err = run(capsys, "export", str(text), "--out", str(tmp_path / "r.parquet"))
    assert rc == 2 and "first event is not a valid result" in one_line_error(err)
    assert not os.path.exists(tmp_path / "r.parquet")


def test_torn_logs(tmp_path, capsys, varied_sweep):
    log = os.path.join(varied_sweep, "results.lcmlog")
    offs = event_offsets(log)
    data = open(log, "rb").read()
    open(log, "wb").write(data[:offs[1] - 10])   # the only event torn
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(tmp_path / "r.parquet"))
    assert rc == 2 and "no complete event" in one_line_error(err)
    p = write_log(tmp_path / "run.lcmlog", run_log_events())
    data = bytearray(open(p, "rb").read())
    o = event_offsets(p)[5]
    data[o + 20:o + 24] = (1 << 30).to_bytes(4, "big")   # an implausible channel length in the middle
    open(p, "wb").write(bytes(data))
    rc, _, err = run(capsys, "export", p, "--out", str(tmp_path / "chan"))
    assert rc == 2 and f"at byte {o}" in one_line_error(err)
    assert not os.path.exists(tmp_path / "r.parquet") and not os.path.exists(tmp_path / "chan")


def test_unwritable_outputs(varied_sweep, tmp_path, capsys):
    # a link at the output path: refused, its target untouched
    target = tmp_path / "target.parquet"
    target.write_bytes(b"keep")
    link = tmp_path / "link.parquet"
    link.symlink_to(target)
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(link))
    assert rc == 2 and "a symbolic link" in one_line_error(err) and target.read_bytes() == b"keep"
    # a directory where the file would go
    (tmp_path / "dir.parquet").mkdir()
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(tmp_path / "dir.parquet"))
    assert rc == 2 and "not a regular file" in one_line_error(err)
    # a parent that is a file
    (tmp_path / "plain").write_text("x")
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(tmp_path / "plain" / "r.parquet"))
    assert rc == 2 and one_line_error(err)
    # the input itself (named by another path), and the manifest
    log = os.path.join(varied_sweep, "results.lcmlog")
    before = open(log, "rb").read()
    os.link(log, tmp_path / "same.csv")
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(tmp_path / "same.csv"))
    assert rc == 2 and "is one of this command's inputs" in one_line_error(err)
    assert open(log, "rb").read() == before
    # a run log's channel file that is a link: refused before any file is written
    p = write_log(tmp_path / "run.lcmlog", run_log_events())
    out = tmp_path / "chan"
    out.mkdir()
    (out / "THRUSTERS.parquet").symlink_to(target)
    rc, _, err = run(capsys, "export", p, "--out", str(out))
    assert rc == 2 and "THRUSTERS.parquet: a symbolic link" in one_line_error(err)
    assert sorted(os.listdir(out)) == ["THRUSTERS.parquet"] and target.read_bytes() == b"keep"


def test_wrong_out_for_the_input(varied_sweep, tmp_path, capsys):
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(tmp_path / "runs.txt"))
    assert rc == 2 and "FILE.parquet or FILE.csv" in one_line_error(err)
    rc, _, err = run(capsys, "export", varied_sweep, "--out", str(tmp_path / "runs.csv"), "--format", "parquet")
    assert rc == 2 and "disagree" in one_line_error(err)
    p = write_log(tmp_path / "run.lcmlog", run_log_events())
    rc, _, err = run(capsys, "export", p, "--out", str(tmp_path / "x.parquet"))
    assert rc == 2 and "--out names a directory" in one_line_error(err)
    assert not os.path.exists(tmp_path / "runs.txt") and not os.path.exists(tmp_path / "x.parquet")
    with pytest.raises(SystemExit) as ei:
        cli.main(["export", varied_sweep, "--format", "xlsx"])
    assert ei.value.code == 2


def test_bench_export_on_a_given_sweep(varied_sweep, capsys):
    rc, out, err = run(capsys, "bench-export", "--sweep", varied_sweep, "--repeats", "2")
    assert rc == 0, err
    lines = out.splitlines()
    assert lines[0].startswith(f"data-frame benchmark: 72 RUN_RESULT events") and f"sweep {varied_sweep}" in lines[0]
    assert "72 rows x 55 columns" in lines[2] and "per pair: " in lines[3]
    assert lines[4].startswith("  CPU time of this process") and "ratio" in lines[4]
    assert lines[5].startswith("  export Parquet (load + write): ") and lines[6].startswith("  export CSV")
    assert sorted(os.listdir(varied_sweep)) == ["manifest.json", "results.lcmlog"]   # nothing written there
    for bad in (["--trials", "0"], ["--repeats", "-1"], ["--trials", "ten"]):
        with pytest.raises(SystemExit) as ei:
            cli.main(["bench-export", *bad])
        assert ei.value.code == 2


def test_bench_export_figures(tmp_path):
    from libdock_tools.bench import run_frame_bench
    r = run_frame_bench(work_dir=str(tmp_path), repeats=1, keep=True, trials=1)
    assert r["synthetic"] and r["runs"] == r["rows"] == 3 * 81 * len(METHOD_NAMES) and r["columns"] == 55
    assert r["ratio"] == pytest.approx(r["load_runs_s"] / r["read_s"]) and len(r["pair_ratios"]) == 1
    assert r["ratio_cpu"] == pytest.approx(r["load_runs_cpu_s"] / r["read_cpu_s"])
    for fmt in ("parquet", "csv"):
        assert r[f"{fmt}_bytes"] == os.path.getsize(tmp_path / f"runs.{fmt}") > 0
        assert r[f"{fmt}_export_s"] > 0 and r[f"{fmt}_read_s"] > 0
