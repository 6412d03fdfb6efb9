"""Reading LCM event logs: a sweep's results log and a single run's log.

Every event of an LCM log is framed as (all integers big-endian)::

    uint32 sync word 0xEDA1DA01 | int64 event number | int64 timestamp [us]
    | int32 channel length | int32 data length | channel bytes | data bytes

`lcm.EventLog` (LCM 1.5.3) does not report damage: on a truncated or corrupt file its
`read_next_event()` just returns None, as if the log had ended (checked on this machine, see
docs/tools.md).

A results log is read by `read_results` under the reader contract that dock-sweep's reader
(sil/sweep/results_log.cpp) implements too, tested on both sides with the same corrupt fixtures
(docs/sweep.md, "Reading back"):
- an event is valid when its header is sound (sync word, channel 1..256 bytes, data at most
  1 MiB, within the file), it is on RUN_RESULT, its payload decodes to exactly its length as
  dock.run_result_t, every field passes `check_result_fields`, and, with a manifest, the run is
  one of the manifest's (`check_result_against`);
- after an invalid event, reading goes on at the next sync word, so the valid events behind a
  damaged one are used; each damaged range is reported as a `LogWarning` naming the file, the byte
  offset and the reason;
- a log whose first event is not valid is refused (`LogError`), and so is a schema 1 or schema 2
  event;
- an empty file, or one whose only event is torn, has nothing to read (`EmptyLogError`, a
  LogError); a missing file is a `LogError`.
A run's log (`read_run_log`) is checked for framing by `scan_frames` and read with lcm.EventLog:
a bad sync word or an implausible header anywhere, or an event whose bytes do not decode as its
channel's type, is a LogError; an incomplete LAST event is a LogWarning.
"""

from __future__ import annotations

import decimal
import math
import operator
import os
import struct
import warnings
from dataclasses import dataclass, field

import lcm
import numpy as np

from ._lcm import dock as _dock
from . import formats
from .constants import METHOD_NAMES, OUTCOME_NAMES, RUN_METHOD_NAMES

SYNC_WORD = 0xEDA1DA01
SYNC_BYTES = struct.pack(">I", SYNC_WORD)
_HEADER = struct.Struct(">IqqII")
HEADER_SIZE = _HEADER.size  # 28 bytes
MAX_CHANNEL_LENGTH = 256     # LCM channel names are short (LCM limits them to 63 characters)
MAX_DATA_LENGTH = 1 << 28    # 256 MiB: anything larger is a damaged length field (run logs)
RESULTS_CHANNEL = "RUN_RESULT"

# The results log's limits: formats/run_result_limits.json (dock-sweep reads the same table).
_LIMITS = formats.result_limits()
MAX_RESULT_CHANNEL_LENGTH = _LIMITS["event"]["max_channel_bytes"]
MAX_RESULT_DATA_LENGTH = _LIMITS["event"]["max_data_bytes"]  # a RUN_RESULT event is about 393 bytes
# The layout version of dock.run_result_t these tools read (lcmtypes/run_result_t.lcm;
# sil::kRunResultSchemaVersion), from the table.
RESULT_SCHEMA_VERSION = _LIMITS["schema_version"]
# LCM fingerprints of the older layouts of dock.run_result_t: schema 1 (before schema 2 recorded
# the vehicle's {B} pose at each section) and schema 2 (before schema 3 recorded the attempts and
# the thruster effort). Such events are refused by name, not reported as damage.
RUN_RESULT_SCHEMA1_FINGERPRINT = bytes.fromhex(_LIMITS["schema1_fingerprint"])
RUN_RESULT_SCHEMA2_FINGERPRINT = bytes.fromhex(_LIMITS["schema2_fingerprint"])
_OLD_SCHEMAS = {
    RUN_RESULT_SCHEMA1_FINGERPRINT: "a schema 1 RUN_RESULT (written by an older libdock, before the entrance recorded "
                                    "the vehicle's {B} pose)",
    RUN_RESULT_SCHEMA2_FINGERPRINT: "a schema 2 RUN_RESULT (written by an older libdock, before the run result "
                                    "recorded its attempts and thruster effort)",
}


def old_schema_text(payload):
    """The refusal text of a payload in an older run_result_t layout, or None."""
    what = _OLD_SCHEMAS.get(bytes(payload[:8]))
    return None if what is None else (f"{what}; these tools read schema {RESULT_SCHEMA_VERSION}: re-run the sweep "
                                      f"or the run with this version")

# Channel -> generated message type (docs/design.md, lcmtypes/*.lcm).
CHANNEL_TYPES = {
    "NAV_ESTIMATE": _dock.nav_estimate_t,
    "PLANT_TRUTH": _dock.plant_truth_t,
    "USBL_FIX": _dock.usbl_fix_t,
    "DVL": _dock.dvl_t,
    "AHRS_DEPTH": _dock.ahrs_depth_t,
    "GUIDANCE_REF": _dock.guidance_ref_t,
    "THRUSTER_CMD": _dock.thruster_cmd_t,
    "THRUSTERS": _dock.thrusters_t,
    "SECTION_CROSSING": _dock.section_crossing_t,
    "RUN_RESULT": _dock.run_result_t,
}


class LogError(Exception):
    """A log file that cannot be used: names the file and, where known, the byte offset."""

    def __init__(self, path, offset, message):
        self.path = os.fspath(path)
        self.offset = offset
        self.message = message
        where = f" at byte {offset}" if offset is not None else ""
        super().__init__(f"{self.path}: {message}{where}")


class EmptyLogError(LogError):
    """A results log with no complete event (empty, or one event torn by a stopped writer): nothing
    to read, nothing refused; dock-sweep resumes such a log from the start."""


class LogWarning(UserWarning):
    """Damage that the reader worked around (an incomplete last event)."""


@dataclass
class FrameIndex:
    """Where each complete event of a log lies. Arrays have one entry per complete event."""

    path: str
    size: int
    offsets: np.ndarray       # byte offset of each event's sync word
    event_numbers: np.ndarray
    utimes: np.ndarray        # event timestamps [us]
    channels: list            # channel name of each event
    data_offsets: np.ndarray
    data_lengths: np.ndarray
    truncated_at: int | None = None   # offset of an incomplete last event, if any
    warnings: list = field(default_factory=list)

    def __len__(self):
        return len(self.offsets)


def _read_bytes(path) -> bytes:
    path = os.fspath(path)
    if not os.path.exists(path):
        raise LogError(path, None, "no such file")
    if os.path.isdir(path):
        raise LogError(path, None, "is a directory, not a log file")
    try:
        with open(path, "rb") as fh:
            return fh.read()
    except OSError as exc:
        raise LogError(path, None, f"cannot read ({exc.strerror})") from None


def scan_frames(path) -> FrameIndex:
    """Checks the event framing of a whole log and indexes its events.

    Raises LogError for a missing / empty / corrupt file; an incomplete last event is reported as
    a LogWarning (also kept in `FrameIndex.warnings`) and left out of the index.
    """
    path = os.fspath(path)
    data = _read_bytes(path)
    size = len(data)
    if size == 0:
        raise LogError(path, 0, "empty file (no events)")
    offsets, numbers, utimes, channels, doffs, dlens = [], [], [], [], [], []
    truncated_at = None
    unpack = _HEADER.unpack_from
    o = 0
    while o < size:
        remaining = size - o
        if remaining < HEADER_SIZE:
            head = data[o:o + 4]
            if SYNC_BYTES.startswith(head):
                truncated_at = o
                break
            raise LogError(path, o, f"bad sync word 0x{head.hex()} (expected 0x{SYNC_WORD:08X})")
        sync, evnum, utime, chlen, dlen = unpack(data, o)
        if sync != SYNC_WORD:
            raise LogError(path, o, f"bad sync word 0x{sync:08X} (expected 0x{SYNC_WORD:08X}): corrupt event")
        if chlen == 0 or chlen > MAX_CHANNEL_LENGTH:
            raise LogError(path, o, f"implausible channel-name length {chlen}: corrupt event header")
        if dlen > MAX_DATA_LENGTH:
            raise LogError(path, o, f"implausible data length {dlen}: corrupt event header")
        end = o + HEADER_SIZE + chlen + dlen
        if end > size:
            # Incomplete: fine only if nothing that looks like another event follows.
            nxt = data.find(SYNC_BYTES, o + HEADER_SIZE)
            if nxt != -1:
                raise LogError(path, o, f"event length ({chlen} + {dlen} bytes) runs past the next "
                                        f"sync word at byte {nxt}: corrupt event header")
            truncated_at = o
            break
        try:
            channel = data[o + HEADER_SIZE:o + HEADER_SIZE + chlen].decode("ascii")
        except UnicodeDecodeError:
            raise LogError(path, o, "channel name is not ASCII: corrupt event") from None
        offsets.append(o)
        numbers.append(evnum)
        utimes.append(utime)
        channels.append(channel)
        doffs.append(o + HEADER_SIZE + chlen)
        dlens.append(dlen)
        o = end
    idx = FrameIndex(path, size, np.asarray(offsets, np.int64), np.asarray(numbers, np.int64),
                     np.asarray(utimes, np.int64), channels, np.asarray(doffs, np.int64),
                     np.asarray(dlens, np.int64), truncated_at)
    if truncated_at is not None:
        msg = (f"{path}: incomplete last event at byte {truncated_at} ({size - truncated_at} bytes; "
               f"the writer was probably stopped mid-write): using the {len(idx)} complete events before it")
        idx.warnings.append(msg)
        warnings.warn(LogWarning(msg), stacklevel=2)
    return idx


def first_channel(path):
    """The channel name of a log's first event, or None when the file does not start with a sound
    event header (too short, another sync word, an implausible channel length, not ASCII). Reads
    only the first header: a results log starts with RUN_RESULT, a run's log with another channel."""
    path = os.fspath(path)
    try:
        with open(path, "rb") as fh:
            head = fh.read(HEADER_SIZE + MAX_CHANNEL_LENGTH)
    except OSError as exc:
        raise LogError(path, None, f"cannot read ({exc.strerror})") from None
    if len(head) < HEADER_SIZE:
        return None
    sync, _num, _ts, chlen, _dlen = _HEADER.unpack_from(head, 0)
    if sync != SYNC_WORD or not 0 < chlen <= MAX_CHANNEL_LENGTH or len(head) < HEADER_SIZE + chlen:
        return None
    try:
        return head[HEADER_SIZE:HEADER_SIZE + chlen].decode("ascii")
    except UnicodeDecodeError:
        return None


def read_events(path, channels=None, index: FrameIndex | None = None):
    """Reads and decodes the events of a log with lcm.EventLog and the generated types.

    channels: iterable of channel names to keep (the filter runs before decoding); None keeps
    every known channel. Returns (index, {channel: [decoded messages]}, {channel: [event i]}).
    Unknown channels are skipped. An event that does not decode as its channel's type is a
    LogError at that event's offset.
    """
    path = os.fspath(path)
    if index is None:
        index = scan_frames(path)
    wanted = set(CHANNEL_TYPES) if channels is None else set(channels)
    unknown = wanted - set(CHANNEL_TYPES)
    if unknown:
        raise ValueError(f"unknown channel(s): {', '.join(sorted(unknown))}")
    out = {ch: [] for ch in wanted}
    which = {ch: [] for ch in wanted}
    decoders = {ch: CHANNEL_TYPES[ch].decode for ch in wanted}
    try:
        log = lcm.EventLog(path, "r")
    except (OSError, ValueError, RuntimeError) as exc:
        raise LogError(path, None, f"lcm.EventLog cannot open it ({exc})") from None
    try:
        n = len(index)
        for i in range(n):
            ev = log.read_next_event()
            if ev is None or ev.channel != index.channels[i]:
                raise LogError(path, int(index.offsets[i]),
                               f"lcm.EventLog stopped or disagreed with the framing at event {i}")
            ch = ev.channel
            dec = decoders.get(ch)
            if dec is None:
                continue
            if ch == "RUN_RESULT" and old_schema_text(ev.data) is not None:
                raise LogError(path, int(index.offsets[i]), f"event {i} is {old_schema_text(ev.data)}")
            try:
                out[ch].append(dec(ev.data))
            except Exception as exc:  # generated decoders raise ValueError / struct.error
                raise LogError(path, int(index.offsets[i]),
                               f"event {i} on channel {ch} does not decode as "
                               f"{CHANNEL_TYPES[ch].__name__} ({exc or type(exc).__name__})") from None
            which[ch].append(i)
    finally:
        log.close()
    return index, out, which


_NP_TYPES = {"int8_t": "i1", "int16_t": "i2", "int32_t": "i4", "int64_t": "i8", "float": "f4",
             "double": "f8", "boolean": "?", "byte": "u1"}


def message_dtype(lcm_type, string_lengths=None) -> np.dtype:
    """numpy structured dtype of a generated LCM type: fixed arrays as sub-arrays, each string field
    as U<n> with n = string_lengths[name] (default 32; to_structured passes the longest it holds)."""
    lengths = string_lengths or {}
    fields = []
    for name, tname, dims in zip(lcm_type.__slots__, lcm_type.__typenames__, lcm_type.__dimensions__):
        base = f"U{max(1, int(lengths.get(name, 32)))}" if tname == "string" else _NP_TYPES[tname]
        if dims:
            fields.append((name, base, tuple(int(d) for d in dims)))
        else:
            fields.append((name, base))
    return np.dtype(fields)


def to_structured(messages, lcm_type) -> np.ndarray:
    """Decoded messages -> one numpy structured array (one row per message). Each string field is
    as wide as the longest value it holds, so no string is cut (a law_settings text is often longer
    than 32 characters)."""
    getter = operator.attrgetter(*lcm_type.__slots__)
    rows = [getter(m) for m in messages]
    lengths = {name: max((len(r[i]) for r in rows), default=1)
               for i, (name, tname) in enumerate(zip(lcm_type.__slots__, lcm_type.__typenames__))
               if tname == "string"}
    dt = message_dtype(lcm_type, lengths)
    return np.array(rows, dtype=dt) if rows else np.zeros(0, dt)


RESULT_DTYPE = message_dtype(_dock.run_result_t)  # nominal (strings U32); read_results sizes strings to the data


# --- the results-log reader contract --------------------------------------------------------

_RR = _dock.run_result_t
_RR_TYPES = dict(zip(_RR.__slots__, _RR.__typenames__))
_RR_DOUBLES = [n for n, t in _RR_TYPES.items() if t == "double"]
_RR_STRINGS = [n for n, t in _RR_TYPES.items() if t == "string"]
_RR_EMPTY_LEN = len(_RR().encode())  # encoded size with every string empty
_METHOD_NAMES = RUN_METHOD_NAMES  # libdock's table (constants.py, checked against dock_law.h by a test) and hold
_OUTCOME_NAMES = tuple(OUTCOME_NAMES[k] for k in sorted(OUTCOME_NAMES))  # sil/outcome.hpp, checked by a test


class LimitsTableError(Exception):
    """formats/run_result_limits.json names something dock.run_result_t does not have."""


def _field(name):
    if name not in _RR_TYPES:
        raise LimitsTableError(f"run_result_limits.json names a field '{name}' that dock.run_result_t does not have")
    return name


def _rows(rows):
    out = []
    for row in rows:
        fields = [_field(f) for f in row["fields"]]
        for f in fields:
            if _RR_TYPES[f] == "string":
                raise LimitsTableError(f"run_result_limits.json: a range row names the string field '{f}'")
            if _RR_TYPES[f] in ("double", "float") and "{value}" in row["message"]:
                raise LimitsTableError(f"run_result_limits.json: {{value}} in the message of a row over the "
                                       f"non-integer field '{f}'")
        out.append((fields, row.get("min"), bool(row.get("min_exclusive", False)), row.get("max"),
                    bool(row.get("max_exclusive", False)), bool(row.get("abs", False)), row["message"]))
    return out


_IDENTITY_ROWS = _rows(_LIMITS["identity"])
_VALUE_ROWS = _rows(_LIMITS["values"])
_SECTIONS = [(_field(s["flag"]), [n for n in _RR.__slots__ if n.startswith(s["prefix"]) and n != s["flag"]],
              s["message"]) for s in _LIMITS["sections"]]
_STATION_ESTIMATES = tuple(_LIMITS["station_estimate"]["names"])
_LEVEL1_ESTIMATE = _LIMITS["station_estimate"]["level1"]
# the setting that gives the laws the truth at Levels 2/3 (sil/sensing/sensing_settings.hpp)
TRUTH_INFORMATION_SETTING = _LIMITS["station_estimate"]["truth_setting"]
_METHOD_IDS = {name: mid for mid, name in METHOD_NAMES.items()}
_ESTIMATE_LIST = ", ".join(_STATION_ESTIMATES[:-1]) + " or " + _STATION_ESTIMATES[-1]
_AGAINST = _LIMITS["against_manifest"]
_ATTEMPTS = _AGAINST["attempts"]
LEVEL1_START_M = _AGAINST["level1_start_perturbation_m"]                   # Level 1 start perturbation [m]
LEVEL1_HEADING_RAD = _AGAINST["level1_heading_perturbation_deg"] * math.pi / 180.0  # and heading [rad]


def _check_rows(rows, r):
    for fields, lo, lo_x, hi, hi_x, use_abs, message in rows:
        for f in fields:
            raw = getattr(r, f)
            v = abs(raw) if use_abs else raw
            low = lo is not None and (not v > lo if lo_x else not v >= lo)
            high = hi is not None and (not v < hi if hi_x else not v <= hi)
            if low or high:
                return message.replace("{value}", str(int(raw)))
    return ""


def check_result_fields(r) -> str:
    """The checks every result read back must pass by itself, in the order of the limits table
    (formats/run_result_limits.json; sil::check_result_fields): '' when it passes, else the first
    failed rule."""
    problem = _check_rows(_IDENTITY_ROWS, r)
    if problem:
        return problem
    name = _METHOD_NAMES.get(r.method_id)
    if name is None:
        return f"method id {r.method_id} is not 1..{len(METHOD_NAMES)} or 0 (hold)"
    if r.method != name:
        return f"method name '{printable(r.method)}' is not that of method id {r.method_id}"
    if not 0 <= r.outcome < len(_OUTCOME_NAMES):
        return f"outcome code {r.outcome} is not 0..{len(_OUTCOME_NAMES) - 1}"
    if r.outcome_name != _OUTCOME_NAMES[r.outcome]:
        return f"outcome name '{printable(r.outcome_name)}' is not that of outcome code {r.outcome}"
    if r.mouth_crossed not in (0, 1) or r.throat_crossed not in (0, 1):
        return f"crossing flags must be 0 or 1 (mouth {r.mouth_crossed}, throat {r.throat_crossed})"
    if r.outcome == 0 and not (r.mouth_crossed and r.throat_crossed):
        return "a docked run that did not cross both sections"
    if r.throat_crossed and not r.mouth_crossed:
        return "throat crossed without the mouth"
    for f in _RR_DOUBLES:
        if not math.isfinite(getattr(r, f)):
            return "a value that is not finite"
    for flag, fields, message in _SECTIONS:
        if not getattr(r, flag) and any(getattr(r, f) != 0.0 for f in fields):
            return message
    problem = _check_rows(_VALUE_ROWS, r)
    if problem:
        return problem
    if r.station_estimate not in _STATION_ESTIMATES:
        return f"station estimate '{printable(r.station_estimate)}' is not {_ESTIMATE_LIST}"
    if (r.level == 1 or TRUTH_INFORMATION_SETTING in r.law_settings) != (r.station_estimate == _LEVEL1_ESTIMATE):
        return (f"station estimate '{printable(r.station_estimate)}' at level {r.level} ({_LEVEL1_ESTIMATE} at level 1 "
                f"only, or with {TRUTH_INFORMATION_SETTING})")
    return ""


def _wrap_pi(a):
    return math.atan2(math.sin(a), math.cos(a))


def supervisor_max_attempts(manifest) -> int:
    """Most approaches a run of the manifest may make (formats/run_result_limits.json,
    against_manifest.attempts): without a supervisor the table's count, else its max_attempts (its
    setting, or the table's copy of the go-around row's default)."""
    if "supervisor" not in manifest:
        return _ATTEMPTS["without_supervisor"]
    prefix = _ATTEMPTS["supervisor_setting"] + "="
    for s in manifest.get("supervisor_settings", []):
        if s.startswith(prefix):
            return int(float(s[len(prefix):]))
    return _ATTEMPTS["supervisor_default"]


def format_number(v) -> str:
    """A double as dock-sweep's messages write it (sil::format_number, std::to_chars): the shortest
    digits that read back as the same double, fixed or scientific, whichever is shorter (fixed on a
    tie), e.g. -41, 0.1, 1e-05."""
    v = float(v)
    if not math.isfinite(v):
        return "nan" if v != v else ("-inf" if v < 0 else "inf")
    if v == 0.0:
        return "-0" if math.copysign(1.0, v) < 0 else "0"
    sign, digits, exp = decimal.Decimal(repr(abs(v))).as_tuple()
    digits = list(digits)
    while len(digits) > 1 and digits[-1] == 0:
        digits.pop()
        exp += 1
    n, ds = len(digits), "".join(map(str, digits))
    e10 = exp + n - 1
    sci = ds[0] + ("." + ds[1:] if n > 1 else "") + ("e-" if e10 < 0 else "e+") + f"{abs(e10):02d}"
    if exp >= 0:
        fixed = ds + "0" * exp
    elif -exp < n:
        fixed = ds[:n + exp] + "." + ds[n + exp:]
    else:
        fixed = "0." + "0" * (-exp - n) + ds
    return ("-" if v < 0 else "") + (fixed if len(fixed) <= len(sci) else sci)


def printable(text) -> str:
    """Text (str, as UTF-8, or bytes) with every byte outside printable ASCII written as \\xNN, as
    dock-sweep's messages quote input (sil::printable)."""
    raw = text.encode("utf-8") if isinstance(text, str) else bytes(text)
    return "".join(chr(b) if 0x20 <= b < 0x7F else f"\\x{b:02x}" for b in raw)


MOUTH_PLANE_X_M = -0.70   # sil::run_caps::kMouthPlaneXM: the start rule's mouth plane in {D}
NOSE_AHEAD_M = 0.8        # L/2 of sil::run_caps::kVehicleLengthM: the nose ahead of {B}


def start_state_count(manifest) -> int:
    """Start states per (level, method, current) of a checked manifest: 1 for a protocol sweep."""
    g = manifest.get("start_grid") if "kind" in manifest else None
    return 1 if g is None else len(g["distances_m"]) * len(g["offsets_m"]) * len(g["headings_deg"])


def region_start_axes(manifest, start_index):
    """(distance [m], offset [m], heading [deg]) of a region study's start state
    (start_index = (i_d * n_o + i_o) * n_h + i_h, sil::region_start_pose)."""
    g = manifest["start_grid"]
    no, nh = len(g["offsets_m"]), len(g["headings_deg"])
    return (g["distances_m"][start_index // (no * nh)], g["offsets_m"][(start_index // nh) % no],
            g["headings_deg"][start_index % nh])


def region_start_pose(manifest, start_index):
    """{B}'s start (x [m], y [m], heading [rad]) of a region study's start state, as dock-sweep
    computes it (sil::region_start_pose): entrance-region: the nose at (-0.70 - d, y), {B} 0.8 m
    behind it along the heading; region-of-attraction: {B} at (-d, y)."""
    d, y, h_deg = region_start_axes(manifest, start_index)
    h = h_deg * math.pi / 180.0
    if manifest["kind"] == "entrance-region":
        return MOUTH_PLANE_X_M - d - NOSE_AHEAD_M * math.cos(h), y - NOSE_AHEAD_M * math.sin(h), h
    return -d, y, h


def check_result_against(r, manifest) -> str:
    """The checks against a sweep's manifest (a dict from sweep.load_manifest, version 2), with the
    table's tolerances: sil::check_result_against. '' when it passes, else the reason."""
    key = f"{r.level}:{_METHOD_NAMES.get(r.method_id, r.method_id)}:{r.current_index}:{r.trial}"
    u, v = manifest["currents_u_mps"], manifest["currents_v_mps"]
    starts = start_state_count(manifest)
    if (r.level not in manifest["levels"] or r.method_id not in manifest["method_ids"]
            or not 0 <= r.current_index < len(u) * len(v) or not 0 <= r.trial < manifest["trials"] * starts):
        return f"run {key} is not part of this sweep"
    cu, cv = u[r.current_index // len(v)], v[r.current_index % len(v)]
    tol = _AGAINST["current_tolerance_mps"]
    if not (abs(cu - r.current_x_mps) <= tol and abs(cv - r.current_y_mps) <= tol):
        return (f"run {key} has current {format_number(r.current_x_mps)},{format_number(r.current_y_mps)}, not the "
                f"grid's {format_number(cu)},{format_number(cv)}")
    if "kind" in manifest:  # a region study: the start state's pose, not perturbed
        x, y, h = region_start_pose(manifest, r.trial % starts)
        st = {"x_m": x, "y_m": y, "heading_rad": h}
        dp, dh = _AGAINST["start_tolerance_m"], _AGAINST["heading_tolerance_rad"]
    else:
        st = manifest["start"]
        dp = LEVEL1_START_M + _AGAINST["start_tolerance_m"] if r.level == 1 else _AGAINST["start_tolerance_m"]
        dh = (LEVEL1_HEADING_RAD + _AGAINST["heading_tolerance_rad"] if r.level == 1
              else _AGAINST["heading_tolerance_rad"])
    if not (abs(r.start_x_m - st["x_m"]) <= dp and abs(r.start_y_m - st["y_m"]) <= dp
            and abs(_wrap_pi(r.start_heading_rad - st["heading_rad"])) <= dh):
        return (f"run {key} started at {format_number(r.start_x_m)},{format_number(r.start_y_m)}, not at the "
                f"manifest's start")
    truth = r.level == 1 or TRUTH_INFORMATION_SETTING in manifest["law_settings"]
    estimate = _LEVEL1_ESTIMATE if truth else manifest["station_estimate"]
    if r.station_estimate != estimate:
        return f"run {key} has station estimate '{printable(r.station_estimate)}', the manifest '{estimate}'"
    most = supervisor_max_attempts(manifest)
    if r.attempts > most:
        return f"run {key} " + _ATTEMPTS["message"].replace("{value}", str(r.attempts)).replace("{most}", str(most))
    # a run carries its own method's rows and every row of the bench's tables (sensors, navigation,
    # station), in the manifest's order (sil::make_run_spec)
    prefix = _METHOD_NAMES[r.method_id] + "."
    settings = ";".join(s for s in manifest["law_settings"]
                        if s.startswith(prefix) or s.split(".", 1)[0] not in _METHOD_IDS)
    if r.law_settings != settings:
        return f"run {key} has law settings '{printable(r.law_settings)}', the manifest '{settings}'"
    return ""


@dataclass
class DamagedRange:
    offset: int
    length: int
    reason: str


@dataclass
class ResultsScan:
    """What reading a results log found (sil::ResultsLogScan)."""
    messages: list            # valid run_result_t messages, in file order
    offsets: list             # byte offset of each valid event
    lengths: list             # byte length of each valid event
    damaged: list             # DamagedRange, in file order
    size: int
    first_event_valid: bool = False
    torn_only: bool = False   # the whole file is one event torn by a stopped writer
    first_event_problem: str = ""


def scan_results_bytes(data: bytes, path, manifest=None) -> ResultsScan:
    """The reader contract on the bytes of a results log (see the module comment). Raises LogError
    for a schema 1 or schema 2 event."""
    size = len(data)
    scan = ResultsScan([], [], [], [], size)
    unpack = _HEADER.unpack_from
    decode = _RR.decode
    chan = RESULTS_CHANNEL.encode()
    pos = 0
    while pos < size:
        left = size - pos
        torn = False
        problem = ""
        if left < HEADER_SIZE:
            torn = data.find(SYNC_BYTES, pos + 1) == -1 and SYNC_BYTES.startswith(data[pos:pos + 4])
            problem = f"torn event header ({left} of {HEADER_SIZE} bytes)"
        else:
            sync, _num, _ts, chlen, dlen = unpack(data, pos)
            if sync != SYNC_WORD:
                problem = "bad sync word"
            elif not 0 < chlen <= MAX_RESULT_CHANNEL_LENGTH or dlen > MAX_RESULT_DATA_LENGTH:
                c, d = struct.unpack_from(">ii", data, pos + 20)
                problem = f"implausible event lengths (channel {c}, data {d})"
            else:
                total = HEADER_SIZE + chlen + dlen
                channel = data[pos + HEADER_SIZE:pos + HEADER_SIZE + min(chlen, left - HEADER_SIZE)]
                if left < total:
                    torn = data.find(SYNC_BYTES, pos + 1) == -1 and chan.startswith(channel)
                    problem = f"torn event ({left} of {total} bytes)"
                elif channel != chan:
                    problem = f"event on channel '{printable(channel)}', not {RESULTS_CHANNEL}"
                else:
                    payload = data[pos + HEADER_SIZE + chlen:pos + total]
                    if old_schema_text(payload) is not None:
                        raise LogError(path, pos, old_schema_text(payload))
                    try:
                        r = decode(payload)
                        exact = _RR_EMPTY_LEN + sum(len(getattr(r, f).encode("utf-8")) for f in _RR_STRINGS) == dlen
                    except Exception:  # generated decoders raise ValueError / struct.error / UnicodeDecodeError
                        r, exact = None, False
                    if not exact:
                        problem = "event does not decode as dock.run_result_t"
                    else:
                        problem = check_result_fields(r)
                        if not problem and manifest:
                            problem = check_result_against(r, manifest)
                        if not problem:
                            if pos == 0:
                                scan.first_event_valid = True
                            scan.messages.append(r)
                            scan.offsets.append(pos)
                            scan.lengths.append(total)
                            pos += total
                            continue
        nxt = data.find(SYNC_BYTES, pos + 1)
        nxt = size if nxt == -1 else nxt
        if pos == 0:
            scan.first_event_problem = problem
            scan.torn_only = torn
        scan.damaged.append(DamagedRange(pos, nxt - pos, problem))
        pos = nxt
    return scan


def read_results(path, manifest=None) -> tuple[np.ndarray, FrameIndex]:
    """Reads a results log under the reader contract into a structured array with the fields of
    dock.run_result_t (valid events only, file order). manifest: the sweep's manifest (sweep.load_manifest)
    to check each run against, or None. Raises LogError for a file that cannot be used (missing,
    empty, first event not valid, schema 1 or 2); warns (LogWarning) for each damaged range left out."""
    path = os.fspath(path)
    data = _read_bytes(path)
    if not data:
        raise EmptyLogError(path, 0, "empty file (no events)")
    scan = scan_results_bytes(data, path, manifest)
    if not scan.first_event_valid:
        if scan.torn_only:
            raise EmptyLogError(path, 0, f"no complete event: {scan.first_event_problem}")
        raise LogError(path, 0, f"first event is not a valid result{' of this sweep' if manifest else ''} "
                                f"({scan.first_event_problem})")
    notes = []
    truncated_at = None
    for d in scan.damaged:
        if d.offset + d.length == scan.size and d.reason.startswith("torn"):
            truncated_at = d.offset
            notes.append(f"{path}: incomplete last event at byte {d.offset} ({d.length} bytes; {d.reason}; the writer "
                         f"was probably stopped mid-write): using the {len(scan.messages)} valid events")
        else:
            notes.append(f"{path}: {d.reason} at byte {d.offset} ({d.length} bytes): left out, as dock-sweep does")
    for n in notes:
        warnings.warn(LogWarning(n), stacklevel=2)
    offs = np.asarray(scan.offsets, np.int64)
    lens = np.asarray(scan.lengths, np.int64)
    ch = len(RESULTS_CHANNEL)
    idx = FrameIndex(path, scan.size, offs,
                     np.asarray([struct.unpack_from(">q", data, o + 4)[0] for o in scan.offsets], np.int64),
                     np.asarray([struct.unpack_from(">q", data, o + 12)[0] for o in scan.offsets], np.int64),
                     [RESULTS_CHANNEL] * len(offs), offs + HEADER_SIZE + ch, lens - HEADER_SIZE - ch,
                     truncated_at, notes)
    return to_structured(scan.messages, _dock.run_result_t), idx


@dataclass
class RunLog:
    """A single run's log: one structured array per channel, plus the final RUN_RESULT if any."""

    path: str
    channels: dict
    result: np.ndarray | None
    index: FrameIndex

    def __getitem__(self, channel):
        return self.channels[channel]

    def count(self, channel):
        return len(self.channels.get(channel, ()))


def check_one_run(index: FrameIndex):
    """A run's log holds one run: its event numbers increase (LCM numbers a log's events 0, 1, 2, ...)
    and it has at most one RUN_RESULT. LogError otherwise: two logs joined, or a sweep's results log
    (one RUN_RESULT per run)."""
    path = index.path
    results = [i for i, ch in enumerate(index.channels) if ch == "RUN_RESULT"]
    if len(results) > 1:
        whole = len(results) == len(index)
        raise LogError(path, int(index.offsets[results[1]]),
                       f"{len(results)} RUN_RESULT events: this is not one run's log "
                       + ("but a sweep's results log (score it with dock-tools score; a run's log comes from "
                          "dock-sim --log or dock-sweep --log-run)" if whole else "(two logs joined?)"))
    back = np.flatnonzero(np.diff(index.event_numbers) <= 0)
    if back.size:
        i = int(back[0]) + 1
        raise LogError(path, int(index.offsets[i]),
                       f"event {i} is numbered {int(index.event_numbers[i])} after {int(index.event_numbers[i - 1])}: "
                       f"a second log starts here (two logs joined?); inspect reads one run's log")


def read_run_log(path, channels=None) -> RunLog:
    """Reads a dock-sim run log into arrays per channel (check_one_run: exactly one run)."""
    index = scan_frames(path)
    check_one_run(index)
    index, msgs, _ = read_events(path, channels, index)
    arrays = {ch: to_structured(m, CHANNEL_TYPES[ch]) for ch, m in msgs.items()}
    res = arrays.get("RUN_RESULT")
    result = res[-1] if res is not None and len(res) else None
    if not any(len(a) for a in arrays.values()):
        raise LogError(path, None, f"none of its {len(index)} events is on a known channel "
                                   f"({', '.join(CHANNEL_TYPES)})")
    return RunLog(os.fspath(path), arrays, result, index)
