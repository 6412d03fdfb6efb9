"""A sweep directory (manifest.json + results.lcmlog) and its summary: mean maps, scores, counts.

The summary is computed with array indexing (np.bincount on flattened keys, fancy assignment),
never a Python loop over runs. Definitions: docs/scoring.md.
"""

from __future__ import annotations

import json
import os
import warnings
from dataclasses import dataclass, field

import numpy as np

from . import analysis, formats
from .constants import HOLD_METHOD_ID, METHOD_IDS, METHOD_NAMES, OUTCOME_CODES, OUTCOME_NAMES, RUN_METHOD_NAMES
from .logio import RESULT_SCHEMA_VERSION, LogError, LogWarning, format_number, read_results

GRID_DECIMALS = 6  # currents are matched to grid values after rounding to 1e-6 m/s


class SweepError(Exception):
    """A sweep directory that cannot be used (message names the file)."""


@dataclass
class Sweep:
    path: str
    manifest: dict
    results: np.ndarray
    warnings: list = field(default_factory=list)
    inputs: list = field(default_factory=list)   # the files read (results log, manifest): never written


def _find_results(path):
    path = os.fspath(path)
    if os.path.isdir(path):
        rpath = os.path.join(path, "results.lcmlog")
        if os.path.islink(rpath):
            raise SweepError(f"{rpath}: a symbolic link; a sweep directory holds its own files (dock-sweep refuses "
                             f"links there too): put the file itself there, or name the log file directly")
        return path, rpath
    if os.path.isfile(path) and path.endswith(".lcmlog"):
        return os.path.dirname(path) or ".", path
    if not os.path.exists(path):
        raise SweepError(f"{path}: no such sweep directory")
    raise SweepError(f"{path}: not a sweep directory (expected a directory with manifest.json and results.lcmlog)")


MANIFEST_FORMAT = "libdock-sweep-manifest"
MANIFEST_VERSION = 2                 # the layout dock-sweep writes (docs/sweep.md, "Files")
# The size and nesting limits, the keys, types and ranges: formats/sweep_manifest.schema.json.
MAX_MANIFEST_BYTES, MAX_MANIFEST_DEPTH = formats.manifest_limits()
MAX_GRID_POINTS = 32767              # current_index is an int16 in run_result_t
AXIS_TOLERANCE_MPS = 1e-9            # grid values are 1e-9 m/s apart at least


def json_nesting_depth(text):
    """Deepest nesting of '[' / '{' outside strings (a linear scan: json.loads recurses per level)."""
    depth = deepest = 0
    in_string = escaped = False
    for c in text:
        if in_string:
            if escaped:
                escaped = False
            elif c == "\\":
                escaped = True
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
        elif c in "[{":
            depth += 1
            deepest = max(deepest, depth)
        elif c in "]}":
            depth -= 1
    return deepest


def _is_int(v):
    return isinstance(v, int) and not isinstance(v, bool)


def manifest_problem(m) -> str:
    """'' when a parsed manifest is one these tools can read, else the first rule broken, in the
    order dock-sweep reads it (sil::parse_manifest): the format name, manifest_version 2 (1 refused
    by name), result_schema_version 2 refused by name, the schema (formats/sweep_manifest.schema.json: every key, type and range, the law
    settings' methods), then the schema's x-libdock-rules: names and ids agree, the axes ascend,
    grid_size and run_count are their own request's. (dock-sweep also reads each law setting
    through libdock's parameter table, which the tools do not carry: docs/sweep.md.)"""
    if not isinstance(m, dict):
        return "not a JSON object"
    if "format" not in m:
        return 'missing "format"'
    if not isinstance(m["format"], str):
        return '"format" is not a string'
    if m["format"] != MANIFEST_FORMAT:
        return f'"format" is not "{MANIFEST_FORMAT}"'
    if "manifest_version" not in m:
        return 'missing "manifest_version"'
    version = m["manifest_version"]
    if not _is_int(version):
        return '"manifest_version" is not an integer'
    if version == 1:
        return ("manifest_version 1 (written by an older dock-sweep, before law settings and the station estimate "
                "were recorded); these tools read version 2: re-run the sweep with this version")
    if version != MANIFEST_VERSION:
        return f"manifest_version {version} (these tools read {MANIFEST_VERSION})"
    schema = m.get("result_schema_version")
    if _is_int(schema) and schema == 2:
        return ("result_schema_version 2 (written by an older dock-sweep, before the run result recorded its attempts "
                f"and thruster effort); these tools read {RESULT_SCHEMA_VERSION}: re-run the sweep with this version")
    problem = formats.manifest_schema_problem(m)
    if problem:
        return problem
    ids, names = m["method_ids"], m["methods"]
    if len(names) != len(ids) or any(RUN_METHOD_NAMES[i] != n for i, n in zip(ids, names)):
        return '"methods" and "method_ids" disagree'
    for key in ("currents_u_mps", "currents_v_mps"):
        axis = m[key]
        if any(not b - a >= AXIS_TOLERANCE_MPS for a, b in zip(axis, axis[1:])):
            return f'"{key}" does not ascend'
    starts = 1
    if "kind" in m:  # a region study (docs/regions.md)
        g = m["start_grid"]
        for key in ("distances_m", "offsets_m", "headings_deg"):
            axis = g[key]
            if any(not b - a >= AXIS_TOLERANCE_MPS for a, b in zip(axis, axis[1:])):
                return f'"start_grid"."{key}" does not ascend'
        starts = len(g["distances_m"]) * len(g["offsets_m"]) * len(g["headings_deg"])
        if g["start_states"] != starts:
            return f"start_grid.start_states {g['start_states']} does not match its own axes ({starts})"
    grid = len(m["currents_u_mps"]) * len(m["currents_v_mps"])
    if grid > MAX_GRID_POINTS:
        return f"the current grid has more than {MAX_GRID_POINTS} points"
    if "grid_size" in m and m["grid_size"] != grid:
        return f"grid_size {m['grid_size']} does not match its own axes ({grid})"
    count = len(m["levels"]) * len(ids) * grid * starts * m["trials"]
    if m["run_count"] != count:
        return f"run_count {m['run_count']} does not match its own request ({count})"
    return _kind_problem(m, starts)


def _kind_problem(m, starts) -> str:
    """The region kinds' rules (sil::validate_request's validate_kind, as the manifest reader
    reports them: 'the request it describes is invalid: ...')."""
    bad = "the request it describes is invalid: "
    ids = m["method_ids"]
    if "kind" not in m:
        if HOLD_METHOD_ID in ids:
            return bad + "method hold runs in an entrance-region study only"
        return ""
    entrance = m["kind"] == "entrance-region"
    for d in m["start_grid"]["distances_m"]:  # the schema's 0.5 m is the entrance's nose rule; {B} needs 2.5 m
        if not entrance and not d >= 2.5 - 1e-12:
            return bad + f"start distances value {format_number(d)} is not within 2.5..5000"
    if entrance and len(m["start_grid"]["distances_m"]) != 1:
        return bad + f"an entrance-region study has one start distance (got {len(m['start_grid']['distances_m'])})"
    if starts * m["trials"] > 2147483647:
        return bad + "the start grid has too many states (at most 1000000)"
    for i in ids:
        if entrance and i != HOLD_METHOD_ID:
            return bad + f"an entrance-region study runs method hold only (no law); got {RUN_METHOD_NAMES[i]}"
        if not entrance and i == HOLD_METHOD_ID:
            return bad + "method hold runs in an entrance-region study only"
    if entrance and "supervisor" in m:
        return bad + "an entrance-region study runs no law for the go-around supervisor to wrap"
    if entrance and m.get("guidance") == "pil":
        return bad + "an entrance-region study runs no law on --pil"
    return ""


def check_manifest(m, mpath):
    """Checks a parsed manifest (manifest_problem); returns it. Raises SweepError naming the file
    and the rule."""
    problem = manifest_problem(m)
    if problem:
        raise SweepError(f"{mpath}: {problem}")
    return m


def parse_manifest_text(raw: bytes):
    """(manifest, '') or (None, reason) for a manifest's bytes, read as dock-sweep reads them: the
    size and nesting limits before parsing, nlohmann-json's reading of the text, then
    manifest_problem."""
    if len(raw) > MAX_MANIFEST_BYTES:
        return None, f"{len(raw)} bytes, more than the {MAX_MANIFEST_BYTES} a manifest may have"
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        return None, f"not valid JSON (not UTF-8 text: byte {exc.start})"
    depth = json_nesting_depth(text)
    if depth > MAX_MANIFEST_DEPTH:
        return None, f"nested {depth} levels deep, more than the {MAX_MANIFEST_DEPTH} a manifest may have"
    try:
        m = formats.parse_json(text)
    except json.JSONDecodeError as exc:
        return None, f"not valid JSON (line {exc.lineno}, column {exc.colno}: {exc.msg})"
    except ValueError as exc:  # NaN, an overflowing number, an integer with too many digits
        return None, f"not valid JSON ({exc})"
    problem = manifest_problem(m)
    return (None, problem) if problem else (m, "")


def load_manifest(sweep_dir):
    """Reads and checks <sweep_dir>/manifest.json (parse_manifest_text); returns ({}, note) when it
    is absent. Size and nesting depth are checked before the JSON is parsed."""
    mpath = os.path.join(sweep_dir, "manifest.json")
    if os.path.islink(mpath):
        raise SweepError(f"{mpath}: a symbolic link; a sweep directory holds its own files (dock-sweep refuses "
                         f"links there too): put the file itself there")
    if not os.path.lexists(mpath):
        return {}, f"{mpath}: no manifest; the grid, levels and methods are taken from the results"
    try:
        with open(mpath, "rb") as fh:
            raw = fh.read(MAX_MANIFEST_BYTES + 1)
    except OSError as exc:
        raise SweepError(f"{mpath}: cannot read ({exc.strerror})") from None
    if len(raw) > MAX_MANIFEST_BYTES:
        raise SweepError(f"{mpath}: longer than {MAX_MANIFEST_BYTES} bytes, not a manifest")
    m, problem = parse_manifest_text(raw)
    if problem:
        raise SweepError(f"{mpath}: {problem}")
    return m, None


def load_sweep(path) -> Sweep:
    """Loads a sweep directory (or a results.lcmlog path). Raises SweepError / LogError."""
    sweep_dir, rpath = _find_results(path)
    manifest, mwarn = load_manifest(sweep_dir)
    notes = [mwarn] if mwarn else []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", LogWarning)
        results, index = read_results(rpath, manifest or None)
    for w in caught:
        if issubclass(w.category, LogWarning):
            notes.append(str(w.message))
        else:
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    notes += unconfirmed_claims(manifest, results, os.path.join(sweep_dir, "manifest.json"))
    return Sweep(sweep_dir, manifest, results, notes, [rpath, os.path.join(sweep_dir, "manifest.json")])


def unconfirmed_claims(manifest, results, mpath):
    """Notes on what a manifest says that its results cannot confirm, away from the defaults: where
    the laws ran (run_result_t does not record it) and the station estimate of a sweep without a
    Level 2 or 3 run (Level 1 runs use the truth). dock-sweep compares both with its command line;
    the tools have only the results, so they say so instead of scoring in silence."""
    notes = []
    if not manifest:
        return notes
    guidance = manifest.get("guidance", "host")
    if guidance != "host":
        notes.append(f'{mpath}: "guidance": "{guidance}" is the manifest\'s word: the results do not record '
                     f"where the laws ran")
    estimate = manifest.get("station_estimate", "fixes")
    if estimate != "fixes" and len(results) and not (results["level"] != 1).any():
        notes.append(f'{mpath}: "station_estimate": "{estimate}" is the manifest\'s word: no Level 2 or 3 run '
                     f"confirms it (Level 1 runs use the truth)")
    return notes


# --- the manifest's description of the study --------------------------------------------------

def _axis(values):
    a = np.unique(np.round(np.asarray(values, dtype=float), GRID_DECIMALS))
    return a


def grid_from_manifest(manifest):
    """(u_values, v_values) of the current grid of a checked manifest (load_manifest), or None
    without one (a dict without the two axes: summarise called on bare results)."""
    if not manifest or "currents_u_mps" not in manifest or "currents_v_mps" not in manifest:
        return None
    return _axis(manifest["currents_u_mps"]), _axis(manifest["currents_v_mps"])


def _manifest_ids(manifest, key, names=None):
    """The sorted ids of a checked manifest's "levels" / "method_ids" (or "methods" by name), or None."""
    vals = manifest.get(key) if manifest else None
    if not vals:
        return None
    if names is not None:
        if not all(v in names for v in vals):
            return None
        vals = [names[v] for v in vals]
    return np.unique(np.asarray(vals, dtype=np.int64))


def _manifest_trials(manifest):
    """Trials per current of a checked manifest, or None."""
    return manifest.get("trials") if manifest else None


# --- summary ------------------------------------------------------------------------------------

@dataclass
class Summary:
    levels: np.ndarray          # (L,) level numbers
    methods: np.ndarray         # (M,) method ids
    u: np.ndarray               # (NU,) current x values of the grid [m/s]
    v: np.ndarray               # (NV,) current y values of the grid [m/s]
    trials: np.ndarray          # (T,) trial numbers seen
    expected_trials: int        # trials per current the study asks for
    g: np.ndarray               # (N,) g of each (deduplicated, on-grid) run
    gbar: np.ndarray            # (L, M, NU, NV) mean g per current, NaN where no run
    nruns: np.ndarray           # (L, M, NU, NV) runs per current
    trial_maps: np.ndarray      # (L, M, NU, NV, T) g of each trial, NaN where missing
    score: np.ndarray           # (L, M) score of the mean map, NaN where the method has no runs
    trial_scores: np.ndarray    # (L, M, T) score of each complete per-trial map, NaN otherwise
    score_mean: np.ndarray      # (L, M) mean of trial_scores
    score_std: np.ndarray       # (L, M) sample std (ddof=1) of trial_scores
    n_trial_maps: np.ndarray    # (L, M) complete per-trial maps used for mean / std
    counts: np.ndarray          # (L, M, K) outcome counts, K = docked missed timeout stuck diverged other
    runs: np.ndarray            # (L, M) runs
    expected_runs: np.ndarray   # (L, M) NU * NV * expected_trials
    mean_m_l: np.ndarray        # (L, M) mean momentum lost m_l over runs that crossed both sections [N s]
    duplicates: int = 0
    off_grid: int = 0
    notes: list = field(default_factory=list)
    run_m_l: np.ndarray = None  # (N,) m_l of each run in g's order, NaN unless both sections crossed [N s]
    run_level: np.ndarray = None  # (N,) level of each run in g's order
    reading: str = analysis.DEFAULT_READING  # the entrance reading g was computed in (analysis.READINGS)
    literal_g: bool = False      # True: eq. (46) alone; False: min(g, 0) for every run that did not dock
    capped: int = 0              # runs that did not dock whose positive g was set to 0

    @property
    def count_names(self):
        return [OUTCOME_NAMES[k] for k in range(len(OUTCOME_NAMES))] + ["other"]


def summarise(results: np.ndarray, manifest: dict | None = None, reading=analysis.DEFAULT_READING,
              literal_g=False) -> Summary:
    """Mean maps, scores (docs/scoring.md) and counts per level and method, vectorised.

    reading: which pose of the vehicle eqs. (43)-(45) take (analysis.READINGS); literal_g: no
    min(g, 0) for the runs that did not dock.
    """
    analysis.check_reading(reading)
    r = results
    notes = []
    if len(r) == 0:
        raise SweepError("no runs to summarise")
    grid = grid_from_manifest(manifest)
    cx = np.round(r["current_x_mps"].astype(float), GRID_DECIMALS)
    cy = np.round(r["current_y_mps"].astype(float), GRID_DECIMALS)
    if grid is None:
        u, v = _axis(cx), _axis(cy)
    else:
        u, v = grid
    levels = _manifest_ids(manifest, "levels")
    lv_seen = np.unique(r["level"].astype(np.int64))
    levels = lv_seen if levels is None else np.union1d(levels, lv_seen)
    methods = _manifest_ids(manifest, "method_ids")
    if methods is None:
        methods = _manifest_ids(manifest, "methods", METHOD_IDS)
    md_seen = np.unique(r["method_id"].astype(np.int64))
    methods = md_seen if methods is None else np.union1d(methods, md_seen)

    iu = np.clip(np.searchsorted(u, cx), 0, len(u) - 1)
    iv = np.clip(np.searchsorted(v, cy), 0, len(v) - 1)
    on_grid = (np.abs(u[iu] - cx) < 1e-9) & (np.abs(v[iv] - cy) < 1e-9)
    off_grid = int((~on_grid).sum())
    if off_grid:
        notes.append(f"{off_grid} runs have a current off the grid and are left out")
    # A PIL link or emulator failure is not the law's outcome: counted, left out of g and the scores
    # (dock-sweep runs such a run again when it resumes; its later result is the one scored).
    link = on_grid & (r["outcome"] == OUTCOME_CODES["link_fault"])
    if link.any():
        notes.append(f"{int(link.sum())} runs ended by a PIL link fault (not the law's doing) are left out of the "
                     f"scores; dock-sweep runs them again when it resumes")
    link_rows = link.copy()
    on_grid = on_grid & ~link
    li = np.searchsorted(levels, r["level"].astype(np.int64))
    mi = np.searchsorted(methods, r["method_id"].astype(np.int64))
    li_all, mi_all = li, mi
    trial_vals = r["trial"].astype(np.int64)
    trials = np.unique(trial_vals[on_grid]) if on_grid.any() else np.zeros(0, np.int64)
    ti = np.searchsorted(trials, trial_vals)
    L, M, NU, NV, T = len(levels), len(methods), len(u), len(v), max(len(trials), 1)
    ti = np.clip(ti, 0, T - 1)

    # Deduplicate (a resumed sweep may have written a run twice): keep the last occurrence.
    key = np.ravel_multi_index((li, mi, iu, iv, ti), (L, M, NU, NV, T))
    key = np.where(on_grid, key, -1)
    rev_unique, rev_first = np.unique(key[::-1], return_index=True)
    keep = np.zeros(len(r), bool)
    keep[len(r) - 1 - rev_first] = True
    keep &= on_grid
    duplicates = int(on_grid.sum() - keep.sum())
    if duplicates:
        notes.append(f"{duplicates} duplicate runs (same level, method, current, trial): the last one is used")

    rk = r[keep]
    li, mi, iu, iv, ti = li[keep], mi[keep], iu[keep], iv[keep], ti[keep]
    g = analysis.entrance_g(rk, reading, literal=literal_g)
    capped = 0
    if not literal_g:
        g_lit = analysis.entrance_g(rk, reading, literal=True)
        capped = int(((rk["outcome"] != OUTCOME_CODES["docked"]) & (g_lit > 0.0)).sum())
    cell = np.ravel_multi_index((li, mi, iu, iv), (L, M, NU, NV))
    ncell = L * M * NU * NV
    nruns = np.bincount(cell, minlength=ncell).reshape(L, M, NU, NV)
    gsum = np.bincount(cell, weights=g, minlength=ncell).reshape(L, M, NU, NV)
    with np.errstate(invalid="ignore", divide="ignore"):
        gbar = np.where(nruns > 0, gsum / np.maximum(nruns, 1), np.nan)

    trial_maps = np.full((L, M, NU, NV, T), np.nan)
    trial_maps[li, mi, iu, iv, ti] = g

    runs = nruns.sum(axis=(2, 3))
    sc = np.where(runs > 0, analysis.score(gbar, u, v), np.nan)
    tm = np.moveaxis(trial_maps, -1, 2)              # (L, M, T, NU, NV)
    complete = np.isfinite(tm).all(axis=(-2, -1))    # (L, M, T)
    tscores = np.where(complete, analysis.score(tm, u, v), np.nan)
    n_tm = complete.sum(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        smean = np.where(n_tm > 0, np.nansum(np.where(complete, tscores, 0.0), axis=-1) / np.maximum(n_tm, 1), np.nan)
        dev = np.where(complete, tscores - smean[..., None], 0.0)
        sstd = np.where(n_tm > 1, np.sqrt((dev ** 2).sum(axis=-1) / np.maximum(n_tm - 1, 1)), np.nan)

    K = len(OUTCOME_NAMES) + 1
    oc = rk["outcome"].astype(np.int64)
    oc = np.where((oc >= 0) & (oc < K - 1), oc, K - 1)
    counts = np.bincount(np.ravel_multi_index((li, mi, oc), (L, M, K)),
                         minlength=L * M * K).reshape(L, M, K)
    if link_rows.any():
        counts[..., OUTCOME_CODES["link_fault"]] += np.bincount(
            np.ravel_multi_index((li_all[link_rows], mi_all[link_rows]), (L, M)), minlength=L * M).reshape(L, M)

    both = (rk["mouth_crossed"] != 0) & (rk["throat_crossed"] != 0)
    col = analysis.collision_analysis(rk["vehicle_mass_kg"], rk["mouth_speed_mps"], rk["throat_speed_mps"],
                                      rk["thruster_impulse_ns"], both)
    lm = np.ravel_multi_index((li, mi), (L, M))
    ml_ok = np.isfinite(col["m_l"])
    n_ml = np.bincount(lm[ml_ok], minlength=L * M).reshape(L, M)
    s_ml = np.bincount(lm[ml_ok], weights=col["m_l"][ml_ok], minlength=L * M).reshape(L, M)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_ml = np.where(n_ml > 0, s_ml / np.maximum(n_ml, 1), np.nan)

    exp_trials = _manifest_trials(manifest) or int(len(trials))
    expected = np.full((L, M), NU * NV * exp_trials, dtype=np.int64)
    incomplete = runs < expected
    if incomplete.any():
        notes.append(f"{int(incomplete.sum())} of {L * M} (level, method) pairs have fewer runs than "
                     f"the grid asks for ({NU} x {NV} currents x {exp_trials} trials); "
                     f"missing grid points count as failures in the score")
    return Summary(levels, methods, u, v, trials, exp_trials, g, gbar, nruns, trial_maps, sc, tscores,
                   smean, sstd, n_tm, counts, runs, expected, mean_ml, duplicates, off_grid, notes,
                   col["m_l"], rk["level"].astype(np.int64), reading, literal_g, capped)


def summarise_sweep(path, reading=analysis.DEFAULT_READING, literal_g=False):
    """load_sweep + summarise; returns (sweep, summary). A region study (docs/regions.md) is not
    scored over the current grid: SweepError names `dock-tools regions`."""
    sw = load_sweep(path)
    if sw.manifest and "kind" in sw.manifest:
        raise SweepError(f"{sw.path}: a region study ({sw.manifest['kind']}, docs/regions.md), not a scored "
                         f"sweep: read it with `dock-tools regions` or `dock-tools report`")
    s = summarise(sw.results, sw.manifest, reading, literal_g)
    s.notes = sw.warnings + s.notes
    return sw, s
