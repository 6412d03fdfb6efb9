"""Results as pandas data frames (docs/analysis.md): one row per run of a sweep (`load_runs`), one
frame per channel of a run's log with one row per message (`load_run_log`).

Both stand on the tools' readers: `load_runs` on `sweep.load_sweep` (the manifest checks and the
results-log reader contract of logio.read_results), `load_run_log` on `logio.read_run_log`, so the
frames hold exactly the events the scores are computed from. Column names carry their units
(columns.py); the g columns are computed by analysis.entrance_g, the function the scores use.
"""

from __future__ import annotations

import os
import warnings

import numpy as np
import pandas as pd

from . import analysis, columns
from .logio import CHANNEL_TYPES, LogWarning, read_run_log
from .sweep import load_sweep

# A run's identity (docs/sweep.md): rows are unique and sorted by it.
IDENTITY = ("level", "method_id", "current_index", "trial")
# The first columns of the runs frame: who the run is; the rest of dock.run_result_t follows in
# the type's order, then the g of each reading, then the sweep's settings.
LEADING = ("level", "method", "method_id", "current_index", "current_x_mps", "current_y_mps", "trial", "seed")
G_COLUMNS = {reading: f"g_{reading}" for reading in analysis.READINGS}

_RESULT_TYPE = CHANNEL_TYPES["RUN_RESULT"]


def _column(a):
    """A numpy column as pandas should hold it: text as pandas' string dtype, numbers as they are."""
    return pd.array(a, dtype="str") if a.dtype.kind == "U" else a


def _unique_identities(results):
    """Indices of the rows to keep: the last of each identity in file order (the scores' rule for a
    run written twice), sorted by identity. Returns (indices, number dropped)."""
    n = len(results)
    if n == 0:
        return np.zeros(0, np.int64), 0
    keys = [results[f].astype(np.int64) for f in IDENTITY]
    order = np.lexsort([np.arange(n)] + keys[::-1])
    ids = np.stack([k[order] for k in keys])
    last = np.ones(n, bool)
    last[:-1] = (ids[:, 1:] != ids[:, :-1]).any(axis=0)
    keep = order[last]
    return keep, n - len(keep)


def runs_frame(results, manifest=None, unique=True):
    """One row per run from result rows (a structured array with the fields of dock.run_result_t,
    as logio.read_results returns). unique: runs that share an identity keep the last one and rows
    are sorted by identity (False: every row, in the given order). Returns (frame, notes)."""
    notes = []
    keep, dropped = _unique_identities(results) if unique else (np.arange(len(results)), 0)
    if dropped:
        notes.append(f"{dropped} duplicate runs (same level, method, current index, trial): the last one in the log "
                     f"is kept, as the scores do")
    r = results[keep]
    fields = list(_RESULT_TYPE.__slots__)
    cols = {name: _column(r[name]) for name in LEADING}
    cols.update((name, _column(r[name])) for name in fields if name not in cols)
    for reading, name in G_COLUMNS.items():
        cols[name] = analysis.entrance_g(r, reading)
    if manifest:
        cols["guidance"] = pd.array([manifest.get("guidance", "host")] * len(r), dtype="str")
    return pd.DataFrame(cols, copy=False), notes


def _expected_runs(manifest):
    return int(manifest["run_count"]) if manifest and "run_count" in manifest else None


def load_runs(path):
    """One row per run of a sweep: a pandas DataFrame.

    path: a sweep directory (manifest.json + results.lcmlog, as dock-sweep writes it) or a results
    .lcmlog. The columns: every field of dock.run_result_t (units in the names; identity first),
    g in each reading (g_survey, g_nose, g_course: docs/scoring.md, runs that did not dock get
    min(g, 0)), and the sweep's `guidance` (host or pil) when there is a manifest. One row per
    identity (level, method_id, current_index, trial), sorted by it.

    DataFrame.attrs: source (the sweep directory), manifest (the checked manifest, {} without one),
    runs, expected_runs (the manifest's run_count or None), complete, law_settings,
    station_estimate, guidance (the manifest's; None without one), units ({column: unit}) and notes
    (damage the reader worked around, duplicates, a partial sweep). Each note is also issued as a
    logio.LogWarning. Raises sweep.SweepError / logio.LogError for input that cannot be used.
    """
    sw = load_sweep(path)
    manifest = sw.manifest or {}
    frame, notes = runs_frame(sw.results, manifest)
    notes = list(sw.warnings) + notes
    expected = _expected_runs(manifest)
    complete = expected is not None and len(frame) == expected
    if expected is not None and not complete:
        share = 100.0 * len(frame) / expected if expected else 0.0
        notes.append(f"partial sweep: {len(frame)} of the manifest's {expected} runs ({share:.1f}%); "
                     f"the frame holds those {len(frame)}")
    frame.attrs.update({
        "source": os.path.abspath(sw.path), "manifest": manifest, "runs": len(frame), "expected_runs": expected,
        "complete": complete, "law_settings": list(manifest.get("law_settings", [])) if manifest else None,
        "station_estimate": manifest.get("station_estimate") if manifest else None,
        "guidance": manifest.get("guidance", "host") if manifest else None,
        "units": columns.units_of(frame.columns), "notes": notes,
    })
    for n in notes:
        warnings.warn(LogWarning(n), stacklevel=2)
    return frame


def channel_frame(arr, lcm_type):
    """One row per message from a structured array of one channel (logio.to_structured): fixed
    arrays flattened into one column per element (columns.ARRAY_COLUMNS), utime as utime_us and
    time_s (simulated seconds) first."""
    type_name = lcm_type.__name__
    cols = {}
    for name, dims in zip(lcm_type.__slots__, lcm_type.__dimensions__):
        if name == "utime" or name.startswith("utime_"):
            us, sec = columns.time_columns(name)
            cols[sec] = arr[name].astype(np.float64) / 1e6
            cols[us] = arr[name].astype(np.int64)
        elif dims:
            sub = arr[name]
            for k, col in enumerate(columns.array_columns(type_name, name, int(dims[0]))):
                cols[col] = np.ascontiguousarray(sub[:, k])
        else:
            cols[name] = _column(arr[name])
    times = [c for c in cols if c.startswith("time") and c.endswith("_s")]
    order = times + [c for c in cols if c not in times]
    return pd.DataFrame({c: cols[c] for c in order}, copy=False)


def load_run_log(path, channels=None):
    """One pandas DataFrame per channel of a run's log (dock-sim --log, a sweep's runs/*.lcmlog):
    {channel: frame}, for the known channels that hold at least one event, in the contract's
    channel order. One row per event, time in simulated seconds (time_s) first, arrays flattened,
    units in the names (columns.py). The RUN_RESULT frame has the runs frame's columns (g included).

    channels: names to keep (None: every known channel). Each frame's attrs: source, channel,
    lcm_type, units. Damage follows logio.read_run_log: a corrupt event is a LogError, an
    incomplete last event a LogWarning (the complete events are used); events on channels the
    tools do not know are skipped with a LogWarning saying how many.
    """
    run = read_run_log(path, channels)
    known = set(CHANNEL_TYPES)
    unknown = sum(1 for ch in run.index.channels if ch not in known)
    if unknown:
        names = sorted({ch for ch in run.index.channels if ch not in known})
        warnings.warn(LogWarning(f"{run.path}: {unknown} events on channels these tools do not read "
                                 f"({', '.join(names)}): left out"), stacklevel=2)
    out = {}
    for ch, lcm_type in CHANNEL_TYPES.items():
        arr = run.channels.get(ch)
        if arr is None or len(arr) == 0:
            continue
        frame = runs_frame(arr, unique=False)[0] if ch == "RUN_RESULT" else channel_frame(arr, lcm_type)
        frame.attrs.update({"source": os.path.abspath(run.path), "channel": ch, "lcm_type": f"dock.{lcm_type.__name__}",
                            "units": columns.units_of(frame.columns)})
        out[ch] = frame
    return out
