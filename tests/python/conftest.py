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
from libdock_tools.constants import METHOD_NAMES  # noqa: E402

METHODS = dict(METHOD_NAMES)  # libdock's table, as the tools hold it (checked by test_constants.py)
OUTCOMES = {0: "docked", 1: "missed", 2: "timeout", 3: "stuck", 4: "diverged", 5: "guidance_fault",
            6: "vehicle_lost", 7: "link_fault"}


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



LONG_SETTINGS = ["sliding-path.slide_target_x_m=-1.5", "sliding-path.srg_surge_reference=converted"]


def varied_results(levels=(1, 2), method_ids=(1, 7), currents=(-0.1, 0.0, 0.1), trials=2, seed=7):
    """Results of a small study whose every double field varies (seeded), with docked, missed and
    timeout runs, and sliding-path runs that carry two law settings (77 characters). Order: trial
    major, as dock-sweep writes."""
    import random
    rng = random.Random(seed)
    msgs = []
    for t in range(trials):
        for lvl in levels:
            for mid in method_ids:
                for iu, u in enumerate(currents):
                    for iv, v in enumerate(currents):
                        ci = iu * len(currents) + iv
                        outcome = rng.choice([0, 0, 1, 2])
                        crossed = outcome != 2
                        inside = outcome == 0
                        kw = dict(method_id=mid, level=lvl, current_x_mps=u, current_y_mps=v, current_index=ci,
                                  trial=t, seed=rng.randrange(1 << 62), outcome=outcome,
                                  dock_speed_mps=1.0 if lvl < 3 else 0.3,
                                  start_x_m=-300.0 + (rng.uniform(-0.5, 0.5) if lvl == 1 else 0.0),
                                  start_y_m=rng.uniform(-0.5, 0.5) if lvl == 1 else 0.0,
                                  start_heading_rad=rng.uniform(-0.017, 0.017) if lvl == 1 else 0.0,
                                  law_settings=";".join(LONG_SETTINGS) if mid == 7 else "",
                                  mouth_crossed=int(crossed), throat_crossed=int(inside),
                                  vehicle_mass_kg=52.0 + rng.random(), peak_contact_force_n=rng.uniform(0, 300),
                                  contact_steps=rng.randrange(0, 500), final_x_m=rng.uniform(-2, 1),
                                  final_y_m=rng.uniform(-1, 1), final_heading_rad=rng.uniform(-1, 1),
                                  sim_time_s=rng.uniform(200, 900), wall_time_s=rng.uniform(0.1, 2.0))
                        if crossed:
                            h = rng.gauss(0.0, 0.2)
                            kw.update(mouth_time_s=rng.uniform(200, 800), mouth_nose_y_m=rng.gauss(0.0, 0.3),
                                      mouth_nose_z_m=rng.gauss(0.0, 0.05), mouth_heading_rad=h,
                                      mouth_course_rad=h + rng.gauss(0.0, 0.05), mouth_crab_rad=rng.gauss(0, 0.05),
                                      mouth_speed_mps=rng.uniform(0.2, 1.2))
                        if inside:
                            kw.update(throat_time_s=kw["mouth_time_s"] + 1.0, throat_nose_x_m=0.0,
                                      throat_nose_y_m=rng.gauss(0.0, 0.05), throat_nose_z_m=rng.gauss(0.0, 0.02),
                                      throat_cg_x_m=-0.8, throat_cg_y_m=rng.gauss(0.0, 0.05),
                                      throat_heading_rad=rng.gauss(0, 0.1), throat_course_rad=rng.gauss(0, 0.1),
                                      throat_crab_rad=rng.gauss(0, 0.02), throat_speed_mps=rng.uniform(0.1, 0.9),
                                      thruster_impulse_ns=rng.uniform(0, 30))
                        msgs.append(result_msg(**kw))
    return msgs


def varied_manifest(levels=(1, 2), method_ids=(1, 7), currents=(-0.1, 0.0, 0.1), trials=2, **extra):
    m = sweep_manifest(list(levels), list(method_ids), list(currents), trials)
    m["law_settings"] = list(LONG_SETTINGS) if 7 in method_ids else []
    m.update(extra)
    return m


@pytest.fixture
def varied_sweep(tmp_path):
    """A sweep directory of varied_results (2 levels x 2 methods x 9 currents x 2 trials = 72 runs)."""
    return write_sweep(tmp_path / "varied", varied_results(), varied_manifest())


def decode_log(path):
    """(channel, payload bytes) of every complete event, parsed here independently of the library."""
    data = open(path, "rb").read()
    out, o = [], 0
    while o + 28 <= len(data):
        _, _, _, cl, dl = struct.unpack_from(">IqqII", data, o)
        if o + 28 + cl + dl > len(data):
            break
        out.append((data[o + 28:o + 28 + cl].decode(), data[o + 28 + cl:o + 28 + cl + dl]))
        o += 28 + cl + dl
    return out
