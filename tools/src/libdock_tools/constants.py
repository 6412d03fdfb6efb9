"""Numbers and names shared by the tools: station geometry, method / mode / outcome names, weights.

Sources:
- Station geometry: our assumption (docs/vehicle-and-station-sources.md): mouth plane 0.70 m in
  front of the station centre, mouth radius 0.50 m, straight cone to a throat of radius 0.16 m at
  the centre (x = 0), then a tube of radius 0.16 m and length 1.6 m.
- Weights w1 = 1, w2 = 3.05 of eq. (45): the survey, Section IV-C-2.
- Method ids: libdock/include/libdock/dock_law.h (dock_method_t); mode ids:
  libdock/include/libdock/dock_types.h (dock_mode_t); outcome codes: lcmtypes/run_result_t.lcm.
  tests/python/test_constants.py checks each copy against its source.
- The survey's seven methods: survey Section III (the specification); a law of libdock's table
  that is not one of them is ours (alos-entry: docs/alos-entry.md) and is marked so.
- Benchmark grid: survey Section V / docs/conventions.md (9 x 9 currents, 50 trials, 3 levels).
"""

from __future__ import annotations

import numpy as np

# --- docking station (frame {D}, metres) -------------------------------------------------------
MOUTH_X_M = -0.70        # x of the funnel mouth plane (entrance section, section 1)
MOUTH_RADIUS_M = 0.50    # inner radius of the mouth
THROAT_X_M = 0.0         # x of the throat plane (section 2), the station centre
THROAT_RADIUS_M = 0.16   # radius of the throat and of the tube
TUBE_LENGTH_M = 1.6      # length of the tube behind the throat

# --- geometric value, eqs. (43)-(46) ----------------------------------------------------------
W1 = 1.0                 # weight when sgn(y_e) = sgn(e_alpha) (nose turned away from the centre line)
W2 = 3.05                # weight otherwise
G_NOT_CROSSED = -1.0     # g of a run that never crossed the entrance plane (docs/conventions.md)

# --- methods (dock_method_t) ------------------------------------------------------------------
METHOD_NAMES = {
    1: "pure-pursuit",
    2: "pgcc",
    3: "cross-track",
    4: "fuzzy",
    5: "touchdown",
    6: "sideslip",
    7: "sliding-path",
    8: "alos-entry",
}
METHOD_IDS = {name: mid for mid, name in METHOD_NAMES.items()}
METHOD_ID_MAX = max(METHOD_NAMES)
# the bench's method without a law (sil::kHoldMethodId, docs/regions.md): not a row of libdock's
# table, not scored; only an entrance-region study runs it
HOLD_METHOD_ID = 0
HOLD_METHOD_NAME = "hold"
RUN_METHOD_NAMES = {HOLD_METHOD_ID: HOLD_METHOD_NAME, **METHOD_NAMES}  # what a run result may name
# the seven of survey Section III, in its order (a fact of the specification, not of libdock's table)
SURVEY_METHODS = ("pure-pursuit", "pgcc", "cross-track", "fuzzy", "touchdown", "sideslip", "sliding-path")

# --- outcomes (run_result_t.outcome) ----------------------------------------------------------
OUTCOME_NAMES = {0: "docked", 1: "missed", 2: "timeout", 3: "stuck", 4: "diverged", 5: "guidance_fault",
                 6: "vehicle_lost",  # 6: a split run's vehicle process stopped answering
                 7: "link_fault"}  # 7: the PIL link or its emulator failed, not the law: left out of the scores
OUTCOME_CODES = {name: code for code, name in OUTCOME_NAMES.items()}

# --- law phases (dock_mode_t) -----------------------------------------------------------------
MODE_NAMES = {
    0: "uninit",
    1: "pursuit",
    2: "cross-track",
    10: "td-cross-track",
    11: "td-final-align",
    20: "ss-cross-track",
    21: "ss-slide-out",
    22: "ss-parallel",
    23: "ss-final",
    30: "sp-approach",
    31: "sp-slide-ilos",
    32: "sp-slide-srg",
    60: "ae-approach",
    61: "ae-inside",
    90: "ga-stop",          # the go-around supervisor (go_around.h, docs/go-around.md)
    91: "ga-turn",
    92: "ga-outbound",
}
FUZZY_SECTION_BASE = 40  # fuzzy: mode 40 + k when section k (1..15) fires strongest


def mode_name(mode: int) -> str:
    """Readable name of a dock_mode_t value (unknown values are named by their number)."""
    mode = int(mode)
    if mode in MODE_NAMES:
        return MODE_NAMES[mode]
    if FUZZY_SECTION_BASE + 1 <= mode <= FUZZY_SECTION_BASE + 15:
        return f"fuzzy-section-{mode - FUZZY_SECTION_BASE}"
    return f"mode-{mode}"


def method_name(method_id: int) -> str:
    return RUN_METHOD_NAMES.get(int(method_id), f"method-{int(method_id)}")


def method_origin(method_id: int) -> str:
    """'survey' for the survey's seven laws, 'ours' for another law of the table."""
    return "survey" if method_name(method_id) in SURVEY_METHODS else "ours"


def method_label(method_id: int) -> str:
    """The method's name as tables, the report and plots show it: a law that is not one of the
    survey's seven is marked '(ours)'."""
    name = method_name(method_id)
    return name if method_origin(method_id) == "survey" else f"{name} (ours)"


# --- benchmark protocol -----------------------------------------------------------------------
LEVELS = (1, 2, 3)
CURRENT_VALUES_MPS = np.round(np.arange(-4, 5) * 0.1, 10)  # -0.4 ... 0.4 step 0.1
TRIALS_PER_CURRENT = 50
FULL_STUDY_RUNS = len(CURRENT_VALUES_MPS) ** 2 * TRIALS_PER_CURRENT * len(METHOD_NAMES) * len(LEVELS)  # 97,200

# --- LCM channels -----------------------------------------------------------------------------
CHANNELS = (
    "NAV_ESTIMATE", "PLANT_TRUTH", "USBL_FIX", "DVL", "AHRS_DEPTH", "GUIDANCE_REF",
    "THRUSTER_CMD", "THRUSTERS", "SECTION_CROSSING", "RUN_RESULT",
)
