"""Column names and units of the data frames (docs/analysis.md, "Columns").

One rule for every frame: a column that holds a physical quantity ends in its unit's suffix (the
project's naming, as in the LCM types: `_m`, `_mps`, `_rad`, ...), and `unit_of` reads the unit
from that suffix. The columns that hold no physical quantity (identities, names, codes, flags,
counts, and the dimensionless g and thruster setpoints) are listed by name in DIMENSIONLESS with
what they are. A column in neither is a mistake that the tests catch.

The fixed-size arrays of the LCM types are flattened into one column per element, named in
ARRAY_COLUMNS (a new array field in lcmtypes/ needs its row there). A `utime` field (simulated
microseconds since the run's start) becomes `utime_us` (the exact integer) and `time_s` (seconds,
float); `utime_measured` likewise `utime_measured_us` and `time_measured_s`.
"""

from __future__ import annotations

# (suffix, unit), longest first so that `_m2ps2` is matched before `_s` and `_ns` before `_s`.
UNIT_SUFFIXES = (
    ("_m2ps2", "m^2/s^2"),
    ("_radps", "rad/s"),
    ("_mps", "m/s"),
    ("_rps", "rev/s"),
    ("_rad", "rad"),
    ("_m2", "m^2"),
    ("_kg", "kg"),
    ("_ns", "N s"),
    ("_nm", "N m"),
    ("_us", "us"),
    ("_m", "m"),
    ("_s", "s"),
    ("_n", "N"),
)

# Units of the columns that hold no physical quantity: "1" a dimensionless number, "count" a
# count, "-" not a quantity (an identity, a name, a code, a flag or a text).
DIMENSIONLESS = {
    # runs (dock.run_result_t and the columns load_runs adds)
    "schema_version": ("-", "layout version of dock.run_result_t (3)"),
    "level": ("-", "benchmark level 1, 2 or 3"),
    "method": ("-", "method name (pure-pursuit ... sliding-path); in GUIDANCE_REF the dock_method_t id"),
    "method_id": ("-", "dock_method_t id of the method"),
    "current_index": ("-", "index of the current in the grid: i_u * len(currents_v_mps) + i_v"),
    "trial": ("-", "trial number within its current"),
    "seed": ("-", "the seed every random draw of the run derives from"),
    "law_settings": ("-", "law parameters set away from their defaults, 'method.param=value' joined by ';'"),
    "station_estimate": ("-", "where the guidance's station position came from: truth, fixes, fixes-gated, filtered"),
    "outcome": ("-", "outcome code: 0 docked, 1 missed, 2 timeout, 3 stuck, 4 diverged, 5 guidance_fault"),
    "outcome_name": ("-", "outcome name"),
    "mouth_crossed": ("-", "flag: 1 when the nose crossed the mouth plane (section 1)"),
    "throat_crossed": ("-", "flag: 1 when the nose crossed the throat plane (section 2)"),
    "contact_steps": ("count", "plant steps with vehicle-station contact"),
    "attempts": ("count", "approaches begun: 1 without the go-around supervisor, else 1..max_attempts"),
    "g_survey": ("1", "geometric value g (eq. 46), reading 'survey'; min(g, 0) when not docked, -1 when not crossed"),
    "g_nose": ("1", "geometric value g (eq. 46), reading 'nose'; same rules"),
    "g_course": ("1", "geometric value g (eq. 46), reading 'course'; same rules"),
    "guidance": ("-", "where the laws ran: host (the library on the host) or pil (the firmware in QEMU)"),
    # run-log channels
    "mode": ("-", "law phase (dock_mode_t)"),
    "flags": ("-", "bit set of DOCK_FLAG_*"),
    "status": ("-", "dock_status_t of the guidance step (0 = DOCK_OK)"),
    "bottom_valid": ("-", "flag: DVL bottom lock"),
    "water_valid": ("-", "flag: DVL water track"),
    "usbl_fixes_used": ("count", "USBL fixes accepted by the filter so far"),
    "usbl_fixes_rejected": ("count", "USBL fixes rejected by the outlier gate so far"),
    "is_outlier": ("-", "flag: the sensor model drew an outlier"),
    "contact_count": ("count", "vehicle-station contact points this step"),
    "section": ("-", "1 the mouth plane, 2 the throat plane"),
    "setpoint_port": ("1", "normalised setpoint of the port surge thruster, -1..1"),
    "setpoint_starboard": ("1", "normalised setpoint of the starboard surge thruster, -1..1"),
    "setpoint_heave": ("1", "normalised setpoint of the heave thruster, -1..1"),
}

_XYZ = ("x", "y", "z")
_COV = ("xx", "xy", "yx", "yy")  # row-major 2 x 2
_THRUSTERS = ("port", "starboard", "heave")  # index 0, 1, 2 (lcmtypes/thrusters_t.lcm)


def _nu(prefix):
    return tuple(f"{prefix}_{c}_mps" for c in "uvw") + tuple(f"{prefix}_{c}_radps" for c in "pqr")


# (LCM type name, array field) -> the column name of each element, in index order.
ARRAY_COLUMNS = {
    ("plant_truth_t", "pos_m"): tuple(f"pos_{c}_m" for c in _XYZ),
    ("plant_truth_t", "rpy_rad"): ("roll_rad", "pitch_rad", "heading_rad"),
    ("plant_truth_t", "nu_ground"): _nu("nu_ground"),   # body velocity over ground u, v, w, p, q, r
    ("plant_truth_t", "nu_water"): _nu("nu_water"),     # body velocity through the water
    ("plant_truth_t", "nose_m"): tuple(f"nose_{c}_m" for c in _XYZ),
    ("plant_truth_t", "current_mps"): tuple(f"current_{c}_mps" for c in _XYZ),
    ("dvl_t", "bottom_vel_mps"): tuple(f"bottom_vel_{c}_mps" for c in _XYZ),  # body frame
    ("dvl_t", "water_vel_mps"): tuple(f"water_vel_{c}_mps" for c in _XYZ),
    ("nav_estimate_t", "pos_cov_m2"): tuple(f"pos_cov_{c}_m2" for c in _COV),
    ("nav_estimate_t", "current_cov_m2ps2"): tuple(f"current_cov_{c}_m2ps2" for c in _COV),
    ("thruster_cmd_t", "setpoint"): tuple(f"setpoint_{t}" for t in _THRUSTERS),
    ("thrusters_t", "setpoint"): tuple(f"setpoint_{t}" for t in _THRUSTERS),
    ("thrusters_t", "rotor_rps"): tuple(f"rotor_{t}_rps" for t in _THRUSTERS),
    ("thrusters_t", "thrust_n"): tuple(f"thrust_{t}_n" for t in _THRUSTERS),
}


def unit_of(name):
    """The unit of a column: from its suffix, else from DIMENSIONLESS; None for a name in neither."""
    for suffix, unit in UNIT_SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return unit
    entry = DIMENSIONLESS.get(name)
    return entry[0] if entry else None


def units_of(names):
    """{column: unit} for the given columns (unit_of; '' for a name the rule does not know)."""
    return {n: unit_of(n) or "" for n in names}


def time_columns(field):
    """(integer column, seconds column) of a utime field: utime -> (utime_us, time_s)."""
    rest = field[len("utime"):]
    return f"utime{rest}_us", f"time{rest}_s"


def array_columns(type_name, field, size):
    """The element columns of an array field; KeyError when ARRAY_COLUMNS has no row for it."""
    names = ARRAY_COLUMNS[(type_name, field)]
    if len(names) != size:
        raise ValueError(f"{type_name}.{field} has {size} elements, ARRAY_COLUMNS names {len(names)}")
    return names
