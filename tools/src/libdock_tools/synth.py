"""Synthetic sweeps for the scoring benchmark and for trying the tools without the simulator.

The numbers are made up (a seeded random model of entrance offsets and headings that worsen with
the current); they exercise the readers and the maths, they are not results.
"""

from __future__ import annotations

import json
import os
import tempfile

import lcm
import numpy as np

from . import safe_write
from ._lcm.dock import run_result_t
from .logio import RESULT_SCHEMA_VERSION
from .constants import (CURRENT_VALUES_MPS, LEVELS, METHOD_NAMES, MOUTH_RADIUS_M, MOUTH_X_M,
                        OUTCOME_NAMES, THROAT_X_M, TRIALS_PER_CURRENT)


def synth_runs(levels=LEVELS, methods=tuple(METHOD_NAMES), currents=CURRENT_VALUES_MPS,
               trials=TRIALS_PER_CURRENT, seed=12345):
    """Column arrays of a synthetic study (one entry per run), in sweep order."""
    L, M, C, T = np.meshgrid(np.asarray(levels), np.asarray(methods), np.arange(len(currents) ** 2),
                             np.arange(trials), indexing="ij")
    L, M, C, T = L.ravel(), M.ravel(), C.ravel(), T.ravel()
    n = L.size
    cur = np.asarray(currents, float)
    cx, cy = cur[C // len(cur)], cur[C % len(cur)]
    rng = np.random.default_rng(seed)
    speed = np.where(L == 3, 0.3, 1.0)
    badness = (np.hypot(cx, cy) / speed) * (0.4 + 0.1 * M) + 0.05 * L
    crossed = rng.random(n) > np.clip(badness - 0.3, 0.0, 0.95)
    y_e = rng.normal(0.0, 0.05 + 0.3 * badness)
    alpha = rng.normal(0.0, 0.05 + 0.2 * badness) - 0.3 * np.arctan2(y_e, -MOUTH_X_M)
    inside = np.abs(y_e) < MOUTH_RADIUS_M
    outcome = np.where(~crossed, 2, np.where(inside, 0, 1))
    v1 = speed * (0.9 + 0.1 * rng.random(n))
    v2 = v1 * np.where(inside, 0.6 + 0.3 * rng.random(n), 0.0)
    cols = {
        "level": L, "method_id": M, "current_x_mps": cx, "current_y_mps": cy, "current_index": C,
        "trial": T, "seed": (L * 1_000_000 + M * 100_000 + C * 100 + T).astype(np.int64),
        "dock_speed_mps": speed, "outcome": outcome, "mouth_crossed": crossed.astype(np.int8),
        "mouth_nose_x_m": np.where(crossed, MOUTH_X_M, 0.0), "mouth_nose_y_m": np.where(crossed, y_e, 0.0),
        "mouth_heading_rad": np.where(crossed, alpha, 0.0),
        "mouth_cg_x_m": np.where(crossed, MOUTH_X_M - 0.8 * np.cos(alpha), 0.0),
        "mouth_cg_y_m": np.where(crossed, y_e - 0.8 * np.sin(alpha), 0.0),
        "mouth_course_rad": np.where(crossed, alpha + rng.normal(0.0, 0.02, n), 0.0), "mouth_crab_rad": np.zeros(n),
        "mouth_speed_mps": np.where(crossed, v1, 0.0), "mouth_time_s": np.where(crossed, 300.0 / speed, 0.0),
        "throat_crossed": (crossed & inside).astype(np.int8), "throat_nose_x_m": np.full(n, THROAT_X_M),
        "throat_speed_mps": np.where(crossed & inside, v2, 0.0), "vehicle_mass_kg": np.full(n, 52.0),
        "thruster_impulse_ns": np.where(crossed & inside, 20.0 * rng.random(n), 0.0),
    }
    return cols


def results_log_bytes(cols):
    """The bytes of a results log of the columns (write_results_log into a private directory)."""
    with tempfile.TemporaryDirectory(prefix="dock-synth-") as tmp:
        path = os.path.join(tmp, "results.lcmlog")
        write_results_log(path, cols)
        with open(path, "rb") as fh:
            return fh.read()


def write_results_log(path, cols):
    """Writes the columns as RUN_RESULT events (one per run) with lcm.EventLog, which opens `path`
    by name and truncates it: give it a path in a directory of your own (results_log_bytes)."""
    n = len(cols["level"])
    log = lcm.EventLog(os.fspath(path), "w", overwrite=True)
    names = list(cols)
    lists = [np.asarray(cols[k]).tolist() for k in names]
    msg = run_result_t()
    msg.schema_version = RESULT_SCHEMA_VERSION
    msg.attempts = 1
    msg.start_x_m = -300.0
    msg.time_limit_s = 900.0
    for i in range(n):
        for k, col in zip(names, lists):
            setattr(msg, k, col[i])
        msg.method = METHOD_NAMES.get(msg.method_id, "unknown")
        msg.outcome_name = OUTCOME_NAMES.get(msg.outcome, "unknown")
        msg.station_estimate = "truth" if msg.level == 1 else "fixes"
        log.write_event(i * 1000, "RUN_RESULT", msg.encode())
    log.close()
    return n


SWEEP_FILES = ("manifest.json", "results.lcmlog")


def _refuse_real_sweep(od):
    """A directory already holding a sweep that is not synthetic (its manifest lacks
    "synthetic": true, or a results log has no manifest) is not written over."""
    have = [n for n in SWEEP_FILES if os.path.lexists(od.file_path(n))]
    if not have:
        return
    manifest = None
    try:
        with open(od.file_path("manifest.json"), "rb") as fh:
            manifest = json.loads(fh.read(1 << 20))
    except (OSError, ValueError):
        pass
    if not (isinstance(manifest, dict) and manifest.get("synthetic") is True):
        raise safe_write.OutputRefused(od.file_path(have[0]), "a sweep's file that is not synthetic: the synthetic "
                                       "sweep is written only into a new directory or over a synthetic one")


def write_sweep_dir(out_dir, seed=12345, **kw):
    """A synthetic sweep directory (manifest.json + results.lcmlog), written under the write rule
    into a new directory or over an earlier synthetic sweep (never over a real one). Returns the
    run count."""
    cols = synth_runs(seed=seed, **kw)
    n = len(cols["level"])
    cur = [float(c) for c in kw.get("currents", CURRENT_VALUES_MPS)]
    methods = [int(m) for m in kw.get("methods", METHOD_NAMES)]
    levels = [int(x) for x in kw.get("levels", LEVELS)]
    trials = int(kw.get("trials", TRIALS_PER_CURRENT))
    manifest = {  # dock-sweep's manifest, version 2 (docs/sweep.md), marked synthetic
        "format": "libdock-sweep-manifest", "manifest_version": 2, "result_schema_version": RESULT_SCHEMA_VERSION,
        "synthetic": True,
        "levels": levels, "methods": [METHOD_NAMES[m] for m in methods], "method_ids": methods,
        "currents_u_mps": cur, "currents_v_mps": cur, "trials": trials,
        "start": {"x_m": -300.0, "y_m": 0.0, "heading_rad": 0.0, "heading_deg": 0.0},
        "law_settings": [], "station_estimate": "fixes",
        "run_count": len(levels) * len(methods) * len(cur) ** 2 * trials,
        "results_log": "results.lcmlog", "results_channel": "RUN_RESULT",
    }
    with safe_write.output_dir(out_dir) as od:
        _refuse_real_sweep(od)
        od.check_all(SWEEP_FILES)
        od.write_bytes("results.lcmlog", results_log_bytes(cols))
        od.write_text("manifest.json", json.dumps(manifest, indent=2))
    return n
