"""Fixtures of the tools' tests: synthetic LCM logs written with lcm.EventLog and the generated
types, so the tests do not depend on dock-sim / dock-sweep."""

import json
import math
import os
import struct

import lcm
import matplotlib
import pytest

matplotlib.use("Agg")

from libdock_tools._lcm import dock  # noqa: E402

METHODS = {1: "pure-pursuit", 2: "pgcc", 3: "cross-track", 4: "fuzzy", 5: "touchdown", 6: "sideslip",
           7: "sliding-path"}
OUTCOMES = {0: "docked", 1: "missed", 2: "timeout", 3: "stuck", 4: "diverged", 5: "guidance_fault"}


def result_msg(**kw):
    """A run_result_t with plausible defaults, overridden by keyword arguments."""
    m = dock.run_result_t()
    m.schema_version = 3
    m.attempts = 1
    m.method_id = kw.pop("method_id", 1)
    m.method = METHODS.get(m.method_id, "unknown")
    m.level = 1
    m.current_index = -1
    m.dock_speed_mps = 1.0
    m.start_x_m = -300.0
    m.outcome = kw.pop("outcome", 0)
    m.outcome_name = OUTCOMES[m.outcome]
    m.mouth_crossed = 1
    m.mouth_nose_x_m = -0.7
    m.mouth_speed_mps = 1.0
    m.throat_crossed = 1
    m.throat_speed_mps = 0.8
    m.vehicle_mass_kg = 52.0
    m.time_limit_s = 900.0
    m.sim_time_s = 310.0
    for k, v in kw.items():
        if not hasattr(m, k):
            raise AttributeError(k)
        setattr(m, k, v)
    if "station_estimate" not in kw:
        m.station_estimate = "truth" if m.level == 1 else "fixes"
    # Unless given, {B} (the CG) lies half the hull length (0.8 m) behind the nose along the
    # heading, and the course over ground is the heading (no crab).
    if "mouth_cg_x_m" not in kw:
        m.mouth_cg_x_m = m.mouth_nose_x_m - 0.8 * math.cos(m.mouth_heading_rad)
    if "mouth_cg_y_m" not in kw:
        m.mouth_cg_y_m = m.mouth_nose_y_m - 0.8 * math.sin(m.mouth_heading_rad)
    if "mouth_course_rad" not in kw:
        m.mouth_course_rad = m.mouth_heading_rad
    # a section not crossed has all its fields 0 (the results reader checks it, docs/sweep.md)
    for section in ("mouth", "throat"):
        if not getattr(m, f"{section}_crossed"):
            for f in m.__slots__:
                if f.startswith(section + "_") and f != f"{section}_crossed" and f not in kw:
                    setattr(m, f, 0.0)
    return m


def write_log(path, events):
    """events: iterable of (channel, message-or-bytes, utime)."""
    log = lcm.EventLog(str(path), "w", overwrite=True)
    for ch, msg, t in events:
        log.write_event(int(t), ch, msg if isinstance(msg, bytes) else msg.encode())
    log.close()
    return str(path)


def write_results(path, msgs):
    return write_log(path, [("RUN_RESULT", m, i * 1000) for i, m in enumerate(msgs)])


def event_offsets(path):
    """Byte offsets of each event, parsed here independently of the library (28-byte header:
    sync u32, event number i64, timestamp i64, channel length u32, data length u32)."""
    data = open(path, "rb").read()
    offs, o = [], 0
    while o < len(data):
        _, _, _, cl, dl = struct.unpack_from(">IqqII", data, o)
        offs.append(o)
        o += 28 + cl + dl
    return offs


def write_sweep(dirpath, msgs, manifest):
    os.makedirs(dirpath, exist_ok=True)
    write_results(os.path.join(dirpath, "results.lcmlog"), msgs)
    with open(os.path.join(dirpath, "manifest.json"), "w") as fh:
        json.dump(manifest, fh)
    return str(dirpath)


@pytest.fixture
def small_sweep(tmp_path):
    """Level 1, 3 x 3 grid u, v in {-0.1, 0, 0.1}, 2 trials, two methods:
    pure-pursuit always ideal (nose on the axis, heading 0: g = 1);
    pgcc always a timeout (never crossed: g = -1)."""
    cur = [-0.1, 0.0, 0.1]
    msgs = []
    for mid in (1, 2):
        for iu, u in enumerate(cur):
            for iv, v in enumerate(cur):
                for t in range(2):
                    common = dict(method_id=mid, level=1, current_x_mps=u, current_y_mps=v,
                                  current_index=iu * 3 + iv, trial=t, seed=1000 * mid + 10 * (iu * 3 + iv) + t)
                    if mid == 1:
                        msgs.append(result_msg(outcome=0, mouth_nose_y_m=0.0, mouth_heading_rad=0.0,
                                               thruster_impulse_ns=5.0, **common))
                    else:
                        msgs.append(result_msg(outcome=2, mouth_crossed=0, throat_crossed=0, **common))
    manifest = sweep_manifest([1], [1, 2], cur, 2)
    return write_sweep(tmp_path / "sweep", msgs, manifest)


def sweep_manifest(levels, method_ids, currents, trials, start_x_m=-300.0):
    """The manifest dock-sweep writes (version 2, sil/sweep/sweep_manifest.cpp) for a request."""
    return {"format": "libdock-sweep-manifest", "manifest_version": 2, "result_schema_version": 3,
            "levels": levels, "methods": [METHODS[m] for m in method_ids], "method_ids": method_ids,
            "currents_u_mps": currents, "currents_v_mps": currents, "trials": trials,
            "start": {"x_m": start_x_m, "y_m": 0.0, "heading_rad": 0.0, "heading_deg": 0.0},
            "law_settings": [], "station_estimate": "fixes",
            "run_count": len(levels) * len(method_ids) * len(currents) ** 2 * trials,
            "results_log": "results.lcmlog"}

