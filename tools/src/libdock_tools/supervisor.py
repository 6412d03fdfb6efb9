"""The go-around supervisor against the single attempt (docs/go-around.md): two sweeps of the same
request, one without and one with `--supervisor go-around`, compared per level and method.

Per (level, method): the score of each sweep (docs/scoring.md; with the supervisor the final
attempt's g, as the run result records it), the docked counts, and the cost of the supervisor:
the mean simulated time and the mean surge-thruster effort (run result `thruster_effort_ns`) of
each sweep, the mean number of attempts and the runs that went around at least once.
"""

import math
from dataclasses import dataclass

import numpy as np

from .constants import METHOD_NAMES, OUTCOME_CODES
from .sweep import SweepError, load_sweep, summarise

_KEY = ("level", "method_id", "current_index", "trial")


@dataclass
class Comparison:
    rows: list            # one dict per (level, method), see compare()
    runs: int             # runs paired by identity
    unpaired: int         # runs of either sweep without their twin in the other
    notes: list


def _check_pair(mb, ms):
    """The two manifests must describe the same request but for the supervisor."""
    if "supervisor" in mb:
        raise SweepError("the first sweep (the single attempt) has a supervisor; give the sweep without it first")
    if ms.get("supervisor") != "go-around":
        raise SweepError("the second sweep was not run with --supervisor go-around")
    for k in ("levels", "method_ids", "currents_u_mps", "currents_v_mps", "trials", "start", "law_settings",
              "station_estimate", "guidance"):
        if mb.get(k) != ms.get(k):
            raise SweepError(f"the sweeps differ in '{k}' (not the same request with and without the supervisor)")


def _index(results):
    return {tuple(int(r[k]) for k in _KEY): i for i, r in enumerate(results)}


def compare(bare_dir, supervised_dir) -> Comparison:
    """Compares a sweep without the supervisor (bare_dir) with the same sweep with it."""
    b, s = load_sweep(bare_dir), load_sweep(supervised_dir)
    _check_pair(b.manifest, s.manifest)
    sb, ss = summarise(b.results, b.manifest), summarise(s.results, s.manifest)
    ib, isup = _index(b.results), _index(s.results)
    both = sorted(set(ib) & set(isup))
    unpaired = len(set(ib) ^ set(isup))
    docked = OUTCOME_CODES["docked"]
    rows = []
    for li, level in enumerate(sb.levels):
        for mi, method in enumerate(sb.methods):
            keys = [k for k in both if k[0] == int(level) and k[1] == int(method)]
            if not keys:
                continue
            rb = b.results[[ib[k] for k in keys]]
            rs = s.results[[isup[k] for k in keys]]
            att = rs["attempts"].astype(float)
            went = att > 1
            rows.append({
                "level": int(level), "method": METHOD_NAMES[int(method)], "runs": len(keys),
                "score_single": float(sb.score[li, mi]), "score_go_around": float(ss.score[li, mi]),
                "docked_single": int(np.sum(rb["outcome"] == docked)),
                "docked_go_around": int(np.sum(rs["outcome"] == docked)),
                "time_single_s": float(np.mean(rb["sim_time_s"])), "time_go_around_s": float(np.mean(rs["sim_time_s"])),
                "effort_single_ns": float(np.mean(rb["thruster_effort_ns"])),
                "effort_go_around_ns": float(np.mean(rs["thruster_effort_ns"])),
                "mean_attempts": float(np.mean(att)), "went_around": int(np.sum(went)),
                "docked_after_going_around": int(np.sum(went & (rs["outcome"] == docked))),
                "max_attempts": int(np.max(att)),
            })
    return Comparison(rows, len(both), unpaired, sb.notes + ss.notes)


def _f(v, fmt):
    return "n/a" if not math.isfinite(v) else format(v, fmt)


def markdown(c: Comparison) -> str:
    """The comparison as one Markdown table per level."""
    out = []
    for level in sorted({r["level"] for r in c.rows}):
        out.append(f"### Level {level}\n")
        out.append("| method | runs | score single | score go-around | docked single | docked go-around | "
                   "went around (docked) | mean attempts | time single [s] | time go-around [s] | "
                   "effort single [kN s] | effort go-around [kN s] |")
        out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        for r in (r for r in c.rows if r["level"] == level):
            out.append(
                f"| {r['method']} | {r['runs']} | {_f(r['score_single'], '.4f')} | {_f(r['score_go_around'], '.4f')} | "
                f"{r['docked_single']} | {r['docked_go_around']} | {r['went_around']} ({r['docked_after_going_around']}) | "
                f"{r['mean_attempts']:.2f} | {r['time_single_s']:.1f} | {r['time_go_around_s']:.1f} | "
                f"{r['effort_single_ns'] / 1e3:.2f} | {r['effort_go_around_ns'] / 1e3:.2f} |")
        out.append("")
    out.append(f"runs paired: {c.runs}; without a twin: {c.unpaired}")
    return "\n".join(out) + "\n"


GO_AROUND_MODES = (90, 91, 92)  # DOCK_MODE_GA_STOP, _TURN, _OUTBOUND (libdock/dock_types.h)
MOUTH_X_M = -0.70                # the mouth plane in {D} (docs/vehicle-and-station-sources.md)


@dataclass
class GoAroundTrace:
    approaches: int               # 1 + the guidance steps that leave OUTBOUND
    contact_samples: int          # PLANT_TRUTH samples in contact while the supervisor drives
    contact_samples_total: int    # PLANT_TRUTH samples in contact over the whole run
    nose_max_going_around_m: float  # largest nose x while the supervisor drives, -inf if it never does


def trace_run_log(path) -> GoAroundTrace:
    """What a run's event log (dock-sim --log, dock-sweep --log-run) tells of the go-around: the
    supervisor's mode from GUIDANCE_REF holds until the next guidance step, and every PLANT_TRUTH
    sample in between is judged by it."""
    from .logio import read_events
    _, ev, _ = read_events(path, channels=["GUIDANCE_REF", "PLANT_TRUTH"])
    refs = sorted((int(g.utime), int(g.mode)) for g in ev["GUIDANCE_REF"])
    times = np.array([t for t, _ in refs], dtype=np.int64)
    modes = np.array([m for _, m in refs], dtype=np.int64)
    approaches = 1 + int(np.sum((modes[:-1] == 92) & (modes[1:] != 92))) if len(modes) else 1
    contact = going = total = 0
    nose_max = -math.inf
    for p in ev["PLANT_TRUTH"]:
        i = int(np.searchsorted(times, int(p.utime), side="right")) - 1
        around = i >= 0 and int(modes[i]) in GO_AROUND_MODES
        touching = int(p.contact_count) > 0
        total += touching
        if around:
            going += 1
            contact += touching
            nose_max = max(nose_max, float(p.nose_m[0]))
    return GoAroundTrace(approaches, contact, total, nose_max)
