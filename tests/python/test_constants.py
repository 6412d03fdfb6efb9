"""The tools' copies of ids and names agree with the C headers and the LCM definition they come from."""

import os
import re

from libdock_tools import constants

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def read(rel):
    with open(os.path.join(ROOT, rel), encoding="utf-8") as fh:
        return fh.read()


def test_modes_match_dock_types_h():
    ids = {int(v) for name, v in re.findall(r"DOCK_MODE_(\w+)\s*=\s*(\d+)", read("libdock/include/libdock/dock_types.h"))
           if name != "FUZZY_SECTION_BASE"}
    assert ids == set(constants.MODE_NAMES)
    base = re.search(r"DOCK_MODE_FUZZY_SECTION_BASE\s*=\s*(\d+)", read("libdock/include/libdock/dock_types.h"))
    assert int(base.group(1)) == constants.FUZZY_SECTION_BASE
    assert constants.mode_name(43) == "fuzzy-section-3" and constants.mode_name(99) == "mode-99"


def test_methods_match_dock_law_h():
    # The X-macro table DOCK_LAWS: X(id, TAG, prefix, "name"), one row per law.
    pairs = re.findall(r"X\((\d+),\s*\w+,\s*\w+,\s*\"([a-z-]+)\"\)", read("libdock/include/libdock/dock_law.h"))
    assert len(pairs) == len(constants.METHOD_NAMES)
    assert {int(i): n for i, n in pairs} == constants.METHOD_NAMES


def test_outcomes_match_run_result_lcm():
    line = next(ln for ln in read("lcmtypes/run_result_t.lcm").splitlines() if "int8_t  outcome;" in ln)
    found = {int(c): n for c, n in re.findall(r"(\d+) (\w+)", line.split("//", 1)[1])}
    assert found == constants.OUTCOME_NAMES


def test_full_study_size():
    # 9 x 9 currents x 50 trials x 3 levels = 12,150 runs per method (8 methods: 97,200)
    assert constants.FULL_STUDY_RUNS == 12150 * len(constants.METHOD_NAMES)


def test_survey_methods_are_the_first_rows():
    # the survey's seven (Section III) are the first rows of the table, in the survey's order; any
    # later row is ours and is labelled so
    n = len(constants.SURVEY_METHODS)
    assert n == 7
    assert [constants.METHOD_NAMES[i + 1] for i in range(n)] == list(constants.SURVEY_METHODS)
    assert all(constants.method_origin(i) == "survey" for i in range(1, n + 1))
    ours = [m for m in constants.METHOD_NAMES if m > n]
    assert [constants.method_label(m) for m in ours] == [constants.METHOD_NAMES[m] + " (ours)" for m in ours]
    assert constants.method_label(8) == "alos-entry (ours)"


def test_outcomes_match_outcome_hpp():
    # the C++ side's one list (sil/outcome.hpp, kOutcomeNames) and the tools' agree
    names = re.search(r"kOutcomeNames\[kOutcomeCount\] = \{([^}]*)\}", read("sil/run/outcome.hpp")).group(1)
    assert re.findall(r'"(\w+)"', names) == [constants.OUTCOME_NAMES[k] for k in sorted(constants.OUTCOME_NAMES)]
