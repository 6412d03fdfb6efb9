"""The tools read the formats from their one definitions (formats/): the package's copy is the
file, the schema's and the table's names are the tools' own lists, and the manifest edits of
issue 18, item 12 read as dock-sweep reads them (the same cases against dock-sweep's reader:
tests/corruption/format_agreement.py)."""

import json
import math
import os
import shutil

import pytest

from libdock_tools import constants, formats, logio
from libdock_tools._lcm import dock
from libdock_tools.sweep import SweepError, load_manifest, load_sweep, manifest_problem

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONTRACT = os.path.join(ROOT, "tests", "data", "contract")


def good():
    return json.load(open(os.path.join(CONTRACT, "manifest.json")))


@pytest.mark.parametrize("name", [formats.MANIFEST_SCHEMA_FILE, formats.RESULT_LIMITS_FILE])
def test_the_package_holds_the_definition_itself(name):
    # scripts/setup.sh copies formats/*.json into the package; a stale copy is a set-up to re-run
    with open(os.path.join(ROOT, "formats", name), encoding="utf-8") as fh:
        assert formats.read_definition(name) == fh.read(), f"re-run scripts/setup.sh: _formats/{name} is stale"


def test_the_schemas_lists_are_the_tools_lists():
    s = formats.manifest_schema()
    assert s["properties"]["methods"]["items"]["enum"] == ([constants.METHOD_NAMES[i] for i in sorted(constants.METHOD_NAMES)]
                                                           + [constants.HOLD_METHOD_NAME])
    assert s["properties"]["method_ids"]["items"]["maximum"] == len(constants.METHOD_NAMES)
    assert s["properties"]["method_ids"]["items"]["minimum"] == constants.HOLD_METHOD_ID
    settings_rules = [r for r in s["allOf"] if r["description"].startswith('"law_settings"')]
    assert [r["description"].split(" of ")[1].split(",")[0] for r in settings_rules] == list(constants.METHOD_IDS)
    # the law settings' pattern names every method of the table, then the bench's tables
    pattern = s["properties"]["law_settings"]["items"]["pattern"]
    tables = pattern[len("^("):pattern.index(")")].split("|")
    assert tables[:len(constants.METHOD_NAMES)] == list(constants.METHOD_IDS)
    assert tables[len(constants.METHOD_NAMES):] == ["usbl", "dvl", "ahrs", "depth", "navigation", "station"]
    assert set(s["required"]) <= set(s["properties"])
    # every property has the description the readers' messages are made of
    assert all("description" in p for p in s["properties"].values())


def test_the_limits_name_fields_of_the_lcm_type():
    lim = formats.result_limits()
    slots = set(dock.run_result_t.__slots__)
    for row in lim["identity"] + lim["values"]:
        assert set(row["fields"]) <= slots, row
    assert lim["station_estimate"]["field"] in slots
    assert all(s["flag"] in slots for s in lim["sections"])
    assert lim["schema_version"] == 3 and lim["event"]["max_data_bytes"] == logio.MAX_RESULT_DATA_LENGTH
    assert lim["against_manifest"]["attempts"]["field"] in slots


def test_a_row_of_the_table_is_what_the_reader_applies(monkeypatch):
    # the table is read, not copied: a row changed in it changes the verdict
    r = dock.run_result_t.decode(open(os.path.join(CONTRACT, "clean.events"), "rb").read()[38:])
    assert logio.check_result_fields(r) == ""
    rows = [(f, lo, lx, 10.0, hx, a, m) if f == ["sim_time_s"] else (f, lo, lx, hi, hx, a, m)
            for f, lo, lx, hi, hx, a, m in logio._VALUE_ROWS]
    monkeypatch.setattr(logio, "_VALUE_ROWS", rows)
    r.sim_time_s = 10.5
    assert logio.check_result_fields(r) == "negative sim time"


def test_ecmascript_end_of_string():
    # Python's '$' matches before a final newline; the schema's (valijson's std::regex) does not
    assert "is not a list" in manifest_problem({**good(), "law_settings": ["pgcc.lookahead_m=4\n"]})
    assert manifest_problem({**good(), "law_settings": ["pgcc.lookahead_m=4"]}) == ""


def test_integers_are_written_without_a_fraction():
    assert manifest_problem({**good(), "trials": 2.0}).startswith('"trials" is not an integer')
    assert manifest_problem({**good(), "result_schema_version": 3.0}).startswith('"result_schema_version" is not 3')


# --- issue 18, item 12: one reading of a manifest for the tools and dock-sweep ---------------------
def sweep_dir(tmp_path, **edit):
    d = tmp_path / "s"
    d.mkdir()
    shutil.copy(os.path.join(CONTRACT, "clean.events"), d / "results.lcmlog")
    m = good()
    m.update(edit)
    (d / "manifest.json").write_text(json.dumps(m, indent=2))
    return str(d)


def test_a_law_setting_spelt_otherwise_is_refused_as_dock_sweep_refuses_it(tmp_path):
    # it was: dock-sweep resumed ("4.0" read as 4), the tools refused the whole log at its first event
    with pytest.raises(SweepError, match=r'manifest.json: "law_settings" is not a list of distinct'):
        load_manifest(sweep_dir(tmp_path, law_settings=["pgcc.lookahead_m=4.0"]))


def test_a_setting_of_a_method_outside_the_request_is_refused(tmp_path):
    # it was: dock-sweep refused the request, the tools scored it
    with pytest.raises(SweepError, match=r'"law_settings" holds a setting of fuzzy, a method not in "methods"'):
        load_manifest(sweep_dir(tmp_path, law_settings=["fuzzy.max_rate_rad_s=0.2"]))


def test_what_the_results_cannot_confirm_is_said(tmp_path):
    # it was: scored without comment (dock-sweep refuses a resume of them by its command line)
    notes = load_sweep(sweep_dir(tmp_path, guidance="pil", station_estimate="fixes-gated")).warnings
    assert any('"guidance": "pil" is the manifest\'s word' in n for n in notes), notes
    assert any('"station_estimate": "fixes-gated" is the manifest\'s word: no Level 2 or 3 run' in n
               for n in notes), notes


def test_the_defaults_give_no_note(tmp_path):
    assert load_sweep(sweep_dir(tmp_path)).warnings == []


def test_a_misspelt_key_is_refused(tmp_path):
    # "guidnce": "pil" was ignored (the sweep read as host)
    with pytest.raises(SweepError, match=r'unknown key "guidnce"'):
        load_manifest(sweep_dir(tmp_path, guidnce="pil"))


def test_messages_write_numbers_as_dock_sweep_does():
    assert [logio.format_number(v) for v in (-41.0, 0.1, 1e-05, 0.0001, 5000.5, -0.0, 1e22, 123456789012345680.0)] \
        == ["-41", "0.1", "1e-05", "1e-04", "5000.5", "-0", "1e+22", "123456789012345680"]
    assert logio.format_number(math.pi) == repr(math.pi)
