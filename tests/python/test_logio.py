"""Reading logs: round trip, channel filter, and every bad-file case (missing, empty, truncated
mid-event, truncated mid-header, corrupt sync word in the middle, damaged length, wrong channel
contents) under the results reader contract (docs/sweep.md, "Reading back"); the manifest checks. The offsets expected are found with the test's own frame parser (conftest.event_offsets)."""

import os
import subprocess
import sys

import numpy as np
import pytest

from libdock_tools import logio
from libdock_tools._lcm import dock
from libdock_tools.logio import LogError, LogWarning

from conftest import event_offsets, result_msg, write_log, write_results


def five_results(tmp_path, name="r.lcmlog"):
    msgs = [result_msg(trial=i, mouth_nose_y_m=0.01 * i, current_x_mps=0.1) for i in range(5)]
    return write_results(tmp_path / name, msgs)


def test_round_trip_values(tmp_path):
    p = five_results(tmp_path)
    r, idx = logio.read_results(p)
    assert len(r) == 5 and len(idx) == 5
    assert r["trial"].tolist() == [0, 1, 2, 3, 4]
    assert r["mouth_nose_y_m"] == pytest.approx([0.0, 0.01, 0.02, 0.03, 0.04])
    assert r["method"][0] == "pure-pursuit"
    assert idx.truncated_at is None


def test_channel_filter_skips_other_channels(tmp_path):
    nav = dock.nav_estimate_t()
    nav.x_m = -5.0
    p = write_log(tmp_path / "mix.lcmlog", [("NAV_ESTIMATE", nav, 0), ("RUN_RESULT", result_msg(trial=7), 1),
                                            ("SOMETHING_ELSE", b"\x00\x01", 2)])
    run = logio.read_run_log(p)
    assert run.count("NAV_ESTIMATE") == 1 and run["NAV_ESTIMATE"]["x_m"][0] == -5.0
    assert run.result["trial"] == 7
    # a run's log is not a results log: its first event is on another channel (defect 1's case)
    with pytest.raises(LogError, match="first event is not a valid result .event on channel 'NAV_ESTIMATE'") as ei:
        logio.read_results(p)
    assert ei.value.offset == 0


def test_missing_file(tmp_path):
    with pytest.raises(LogError, match="no such file") as ei:
        logio.read_results(tmp_path / "nope.lcmlog")
    assert "nope.lcmlog" in str(ei.value)


def test_empty_file(tmp_path):
    p = tmp_path / "empty.lcmlog"
    p.write_bytes(b"")
    with pytest.raises(LogError, match="empty file") as ei:
        logio.read_results(p)
    assert ei.value.offset == 0


def test_truncated_last_event_is_a_warning_and_complete_events_are_used(tmp_path):
    p = five_results(tmp_path)
    offs = event_offsets(p)
    data = open(p, "rb").read()
    cut = offs[4] + 40                       # inside the 5th event's data
    (tmp_path / "t.lcmlog").write_bytes(data[:cut])
    with pytest.warns(LogWarning, match=f"at byte {offs[4]}"):
        r, idx = logio.read_results(tmp_path / "t.lcmlog")
    assert len(r) == 4 and idx.truncated_at == offs[4]
    assert r["trial"].tolist() == [0, 1, 2, 3]


def test_truncated_inside_the_header(tmp_path):
    p = five_results(tmp_path)
    offs = event_offsets(p)
    data = open(p, "rb").read()
    for cut in (offs[4] + 2, offs[4] + 10):  # in the sync word / in the header
        (tmp_path / "t.lcmlog").write_bytes(data[:cut])
        with pytest.warns(LogWarning):
            r, idx = logio.read_results(tmp_path / "t.lcmlog")
        assert len(r) == 4 and idx.truncated_at == offs[4]


def test_corrupt_sync_word_in_the_middle_is_left_out_and_the_rest_used(tmp_path):
    p = five_results(tmp_path)
    offs = event_offsets(p)
    data = bytearray(open(p, "rb").read())
    data[offs[2]] ^= 0xFF
    (tmp_path / "c.lcmlog").write_bytes(bytes(data))
    with pytest.warns(LogWarning, match=f"c.lcmlog: bad sync word at byte {offs[2]} \\({offs[3] - offs[2]} bytes\\)"):
        r, idx = logio.read_results(tmp_path / "c.lcmlog")
    assert r["trial"].tolist() == [0, 1, 3, 4]      # the events behind the damaged one are kept
    assert idx.offsets.tolist() == [offs[0], offs[1], offs[3], offs[4]]


def test_damaged_length_in_the_middle_is_damage_not_a_truncation(tmp_path):
    p = five_results(tmp_path)
    offs = event_offsets(p)
    data = bytearray(open(p, "rb").read())
    data[offs[1] + 24:offs[1] + 28] = (10_000_000).to_bytes(4, "big")  # data length of event 1
    (tmp_path / "d.lcmlog").write_bytes(bytes(data))
    with pytest.warns(LogWarning, match=f"implausible event lengths .channel 10, data 10000000. at byte {offs[1]}"):
        r, idx = logio.read_results(tmp_path / "d.lcmlog")
    assert r["trial"].tolist() == [0, 2, 3, 4] and idx.truncated_at is None
    # a plausible but wrong length (runs into the next event): the reader resyncs at the next sync word
    data = bytearray(open(p, "rb").read())
    data[offs[1] + 24:offs[1] + 28] = (offs[2] - offs[1] - 28 - 10 + 50).to_bytes(4, "big")
    (tmp_path / "d2.lcmlog").write_bytes(bytes(data))
    with pytest.warns(LogWarning, match=f"does not decode as dock.run_result_t at byte {offs[1]}"):
        r, _ = logio.read_results(tmp_path / "d2.lcmlog")
    assert r["trial"].tolist() == [0, 2, 3, 4]


def test_garbage_file(tmp_path):
    p = tmp_path / "g.lcmlog"
    p.write_bytes(b"this is not an LCM log at all" * 4)
    with pytest.raises(LogError, match="bad sync word") as ei:
        logio.read_results(p)
    assert ei.value.offset == 0


def test_wrong_channel_contents(tmp_path):
    # A nav_estimate_t written on RUN_RESULT: the fingerprint does not match run_result_t.
    good = result_msg()
    nav = dock.nav_estimate_t()
    p = write_log(tmp_path / "w.lcmlog", [("RUN_RESULT", good, 0), ("RUN_RESULT", nav, 1)])
    offs = event_offsets(p)
    with pytest.warns(LogWarning, match=f"does not decode as dock.run_result_t at byte {offs[1]}"):
        r, _ = logio.read_results(p)
    assert len(r) == 1
    # A run_result_t cut short (right fingerprint, too few bytes) as the first event: refused
    p = write_log(tmp_path / "w2.lcmlog", [("RUN_RESULT", good.encode()[:30], 0)])
    with pytest.raises(LogError, match="does not decode") as ei:
        logio.read_results(p)
    assert ei.value.offset == 0
    # ... and one with bytes after its end (decodes, but not to exactly its length)
    p = write_log(tmp_path / "w3.lcmlog", [("RUN_RESULT", good, 0), ("RUN_RESULT", good.encode() + b"\x00", 1)])
    with pytest.warns(LogWarning, match="does not decode"):
        r, _ = logio.read_results(p)
    assert len(r) == 1


def test_no_result_events(tmp_path):
    nav = dock.nav_estimate_t()
    p = write_log(tmp_path / "n.lcmlog", [("NAV_ESTIMATE", nav, 0)])
    with pytest.raises(LogError, match="event on channel 'NAV_ESTIMATE', not RUN_RESULT"):
        logio.read_results(p)


def test_directory_instead_of_file(tmp_path):
    with pytest.raises(LogError, match="directory"):
        logio.read_results(tmp_path)


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "libdock_tools.cli", *args], capture_output=True, text=True,
                          env={**os.environ, "MPLBACKEND": "Agg"})


def test_cli_errors_name_file_and_offset_without_traceback(tmp_path):
    p = five_results(tmp_path)
    data = bytearray(open(p, "rb").read())
    data[1] ^= 0x55                              # the first event's sync word
    bad = tmp_path / "bad.lcmlog"
    bad.write_bytes(bytes(data))
    cp = _cli("score", str(bad))
    assert cp.returncode == 2
    assert "bad.lcmlog: first event is not a valid result (bad sync word) at byte 0" in cp.stderr, cp.stderr
    assert "Traceback" not in cp.stderr and len(cp.stderr.strip().splitlines()) == 1
    cp = _cli("inspect", str(tmp_path / "missing.lcmlog"))
    assert cp.returncode == 2 and "missing.lcmlog: no such file" in cp.stderr and "Traceback" not in cp.stderr
    cp = _cli("report", str(tmp_path / "no-such-dir"))
    assert cp.returncode == 2 and "no such sweep directory" in cp.stderr


def test_cli_truncated_results_warns_and_scores(tmp_path):
    p = five_results(tmp_path)
    offs = event_offsets(p)
    data = open(p, "rb").read()
    (tmp_path / "results.lcmlog").write_bytes(data[:offs[4] + 5])
    cp = _cli("score", "--json", str(tmp_path))
    assert cp.returncode == 0, cp.stderr
    assert f"incomplete last event at byte {offs[4]}" in cp.stderr
    assert '"runs": 4' in cp.stdout


def test_run_log_with_wrong_contents_on_a_channel(tmp_path):
    # PLANT_TRUTH carrying a guidance_ref_t: the run-log reader names the event's offset.
    tr = dock.plant_truth_t()
    p = write_log(tmp_path / "run.lcmlog", [("PLANT_TRUTH", tr, 0), ("PLANT_TRUTH", dock.guidance_ref_t(), 1)])
    offs = event_offsets(p)
    with pytest.raises(LogError, match="does not decode as plant_truth_t") as ei:
        logio.read_run_log(p)
    assert ei.value.offset == offs[1]
    # the results reader refuses a log whose first event is on another channel
    with pytest.raises(LogError, match="event on channel 'PLANT_TRUTH'"):
        logio.read_results(p)


def test_scoring_benchmark_runs_on_a_small_study(tmp_path):
    from libdock_tools.bench import format_bench, run_bench
    # 1 level x 2 methods x 3 x 3 currents x 2 trials = 36 runs
    r = run_bench(work_dir=str(tmp_path / "b"), repeats=1, keep=True, levels=(1,), methods=(1, 2),
                  currents=[-0.1, 0.0, 0.1], trials=2)
    assert r["runs"] == 36 and r["scored_runs"] == 36
    assert r["total_s"] > 0 and "read + score" in format_bench(r)
    assert (tmp_path / "b" / "results.lcmlog").is_file()


@pytest.mark.parametrize("schema", [1, 2])
def test_old_schema_results_are_refused_by_name(tmp_path, schema):
    # Real schema 1 and schema 2 events (tests/data/README.md): refused with a message naming the
    # schema, not reported as damage; by the results reader and by the run-log reader.
    here = os.path.dirname(os.path.abspath(__file__))
    p = os.path.join(here, "..", "data", f"results-schema{schema}.events")
    with pytest.raises(LogError, match=f"schema {schema} RUN_RESULT.*these tools read schema 3") as ei:
        logio.read_results(p)
    assert ei.value.offset == 0
    with pytest.raises(LogError, match=f"event 0 is a schema {schema} RUN_RESULT"):
        logio.read_run_log(p)


# --- the reader contract on the shared fixtures (tests/data/contract, also read by test_results_log.cpp)

CONTRACT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "contract")


def _contract_cases():
    import json
    return sorted(json.load(open(os.path.join(CONTRACT, "expected.json"))).items())


@pytest.mark.parametrize("name,want", _contract_cases())
def test_reader_contract_fixture(name, want):
    from libdock_tools.sweep import load_manifest
    manifest, _ = load_manifest(CONTRACT)
    path = os.path.join(CONTRACT, name + ".events")
    if want["refused"]:
        with pytest.raises(LogError, match="first event is not a valid result of this sweep") as ei:
            logio.read_results(path, manifest)
        assert want["refused"] in str(ei.value) and ei.value.offset == 0
        return
    if not want["accepted"]:
        with pytest.raises(logio.EmptyLogError, match=want["damaged"][0][1].replace("(", r"\(")):
            logio.read_results(path, manifest)
        return
    with warnings_caught() as caught:
        r, idx = logio.read_results(path, manifest)
    keys = [[int(x["level"]), int(x["method_id"]), int(x["current_index"]), int(x["trial"])] for x in r]
    assert keys == want["accepted"]
    notes = [str(w.message) for w in caught]
    assert len(notes) == len(want["damaged"])
    for note, (offset, reason) in zip(notes, want["damaged"]):
        assert f"at byte {offset}" in note and reason in note, note


def warnings_caught():
    import warnings
    cm = warnings.catch_warnings(record=True)

    class _Ctx:
        def __enter__(self):
            self.list = cm.__enter__()
            warnings.simplefilter("always", LogWarning)
            return self.list

        def __exit__(self, *exc):
            return cm.__exit__(*exc)
    return _Ctx()


def test_manifest_checks_by_format_and_version(tmp_path):
    import json
    from libdock_tools.sweep import SweepError, load_manifest
    good = json.load(open(os.path.join(CONTRACT, "manifest.json")))
    assert load_manifest(CONTRACT)[0]["trials"] == 2

    def refused(text, match):
        (tmp_path / "manifest.json").write_bytes(text if isinstance(text, bytes) else json.dumps(text).encode())
        with pytest.raises(SweepError, match=match):
            load_manifest(str(tmp_path))
    refused({**good, "manifest_version": 1}, "manifest_version 1 .written by an older dock-sweep")
    refused({**good, "manifest_version": "2"}, '"manifest_version" is not an integer')
    refused({**good, "format": "x"}, '"format" is not')
    refused({**good, "trials": "2"}, '"trials" is not an integer')
    refused({**good, "trials": True}, '"trials" is not an integer')
    refused({**good, "levels": [1, 4]}, '"levels" is not a list')
    refused({**good, "methods": ["pgcc", "fuzzy"]}, '"methods" and "method_ids" disagree')
    refused({**good, "law_settings": [3]}, '"law_settings"')
    refused({**good, "station_estimate": "gps"}, '"station_estimate"')
    refused({**good, "run_count": 17}, "run_count 17 does not match its own request .16.")
    refused({**good, "start": [0, 0]}, '"start" is not an object')
    refused([1, 2], "not a JSON object")
    refused(b"[" * 30000, "nested 30000 levels deep, more than the 16")
    refused(b'{"format": "\xff"}', "not UTF-8")
    refused(b"{not json", r"not valid JSON \(line 1")
    # the go-around supervisor (docs/go-around.md): only "go-around", its settings with it, also on PIL
    sup = {**good, "supervisor": "go-around", "supervisor_settings": ["go-around.max_attempts=2"]}
    (tmp_path / "manifest.json").write_text(json.dumps(sup))
    assert load_manifest(str(tmp_path))[0]["supervisor"] == "go-around"
    refused({**sup, "supervisor": "loop"}, '"supervisor" is not "go-around"')
    refused({**sup, "supervisor_settings": ["pgcc.lookahead_m=3"]}, '"supervisor_settings" is not a list')
    (tmp_path / "manifest.json").write_text(json.dumps({**sup, "guidance": "pil", "pil_firmware_sha256": "a" * 64}))
    assert load_manifest(str(tmp_path))[0]["guidance"] == "pil"
    refused({**good, "supervisor": "go-around"}, '"supervisor" without "supervisor_settings"')
    refused({**good, "result_schema_version": 2}, 'result_schema_version 2 .written by an older dock-sweep')
    refused({**good, "supervisor_settings": []}, '"supervisor_settings" without "supervisor"')


def test_cli_one_line_for_a_deeply_nested_manifest(tmp_path):
    # Defect 4, the tools' side: a manifest of 30,000 nested '[' printed a Python traceback
    d = tmp_path / "s"
    d.mkdir()
    (d / "manifest.json").write_bytes(b"[" * 30000)
    (d / "results.lcmlog").write_bytes(open(os.path.join(CONTRACT, "clean.events"), "rb").read())
    cp = _cli("score", str(d))
    assert cp.returncode == 2 and "Traceback" not in cp.stderr
    assert cp.stderr.strip().count("\n") == 0 and "manifest.json: nested 30000 levels deep" in cp.stderr, cp.stderr


def test_outcome_99_is_not_scored(tmp_path):
    # Defect 6, the tools' side: a run with an invalid outcome code counted in the score; now it is left out with a
    # note naming its offset (the contract fixture outcome-99-middle)
    import shutil
    d = tmp_path / "s"
    d.mkdir()
    shutil.copy(os.path.join(CONTRACT, "manifest.json"), d / "manifest.json")
    shutil.copy(os.path.join(CONTRACT, "outcome-99-middle.events"), d / "results.lcmlog")
    cp = _cli("score", "--json", str(d))
    assert cp.returncode == 0, cp.stderr
    assert '"runs": 15' in cp.stdout and "outcome code 99 is not 0..7 at byte" in cp.stderr


def test_long_strings_are_not_cut(tmp_path):
    # Two --set rows of one law give a law_settings text of 77 characters; a string field is as
    # wide as its longest value, so the reader keeps every character (it once cut them at 32).
    long = "sliding-path.slide_target_x_m=-1.5;sliding-path.srg_surge_reference=converted"
    assert len(long) == 77
    msgs = [result_msg(trial=0, method_id=7, law_settings=long), result_msg(trial=1, method_id=7)]
    r, _ = logio.read_results(write_results(tmp_path / "r.lcmlog", msgs))
    assert r["law_settings"].tolist() == [long, ""]
    assert r["method"].tolist() == ["sliding-path", "sliding-path"]
    empty = logio.to_structured([], dock.run_result_t)
    assert len(empty) == 0 and "law_settings" in empty.dtype.names
