"""Pure numpy analysis of docking runs: geometric value g, collision analysis, mean maps, score.

All functions take and return numpy arrays (any shape, broadcast), never loop over runs.
Readings of the survey's equations: docs/conventions.md and docs/scoring.md.
"""

from __future__ import annotations

import numpy as np

from .constants import G_NOT_CROSSED, OUTCOME_CODES, OUTCOME_NAMES, W1, W2


def wrap_angle(a):
    """Wraps angles to [-pi, pi)."""
    a = np.asarray(a, dtype=float)
    return (a + np.pi) % (2.0 * np.pi) - np.pi


# Readings of the entrance (docs/scoring.md): which pose of the vehicle eqs. (43)-(45) take.
#   survey: {B} (the CG) for alpha_o, alpha = the heading psi_B (eq. 43 is written in {B}'s pose);
#   nose:   the nose's position for alpha_o, alpha = the heading (the reading of earlier versions);
#   course: {B} for alpha_o, alpha = the course over ground.
# In every reading the side of eq. (45) is the nose's y (the part that meets the funnel).
READINGS = ("survey", "nose", "course")
DEFAULT_READING = "survey"


def check_reading(reading):
    """Raises ValueError for an unknown reading name."""
    if reading not in READINGS:
        raise ValueError(f"unknown reading {reading!r} (valid: {', '.join(READINGS)})")
    return reading


def entrance_inputs(rows, reading=DEFAULT_READING):
    """(x, y, alpha, side_y) of eqs. (43)-(45) at the mouth crossing, from result rows (a structured
    array or a mapping of arrays with the run_result_t field names), for one reading."""
    check_reading(reading)
    side = rows["mouth_nose_y_m"]
    if reading == "nose":
        return rows["mouth_nose_x_m"], rows["mouth_nose_y_m"], rows["mouth_heading_rad"], side
    alpha = rows["mouth_heading_rad"] if reading == "survey" else rows["mouth_course_rad"]
    return rows["mouth_cg_x_m"], rows["mouth_cg_y_m"], alpha, side


def entrance_terms(x, y, alpha, side_y=None, w1=W1, w2=W2):
    """The terms of eqs. (43)-(45) (docs/conventions.md).

    alpha_o = atan2(-y, -x): bearing from the registered position to the station centre;
    e_alpha = wrap(alpha - alpha_o); w = w1 where sgn(side_y) = sgn(e_alpha), else w2, side_y the
    side of the centre line on which the vehicle meets the funnel (default: y itself).
    (np.sign(0) = 0: on the centre line side_y = 0 any e_alpha != 0 gets w2.)
    Returns (alpha_o, e_alpha, w).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    side = y if side_y is None else np.asarray(side_y, dtype=float)
    alpha_o = np.arctan2(-y, -x)
    e_alpha = wrap_angle(np.asarray(alpha, dtype=float) - alpha_o)
    w = np.where(np.sign(side) == np.sign(e_alpha), w1, w2)
    return alpha_o, e_alpha, w


def geometric_value(x, y, alpha, crossed=None, w1=W1, w2=W2, side_y=None, docked=None):
    """Geometric value g of eq. (46): g = 1 - w |e_alpha| (1 + |alpha_o|), angles in radians.

    crossed: bool array; where False (the nose never crossed the entrance plane) g = -1. A
    crossing with non-finite values also gives -1.
    docked: bool array; where False (the run did not dock) g is min(g, 0): the survey designed g
    so that g <= 0 when the vehicle does not enter (docs/scoring.md). None keeps the formula's value
    (the literal reading).
    """
    alpha_o, e_alpha, w = entrance_terms(x, y, alpha, side_y, w1, w2)
    g = 1.0 - w * np.abs(e_alpha) * (1.0 + np.abs(alpha_o))
    if docked is not None:
        g = np.where(np.asarray(docked).astype(bool), g, np.minimum(g, 0.0))
    ok = np.isfinite(g)
    if crossed is not None:
        ok &= np.asarray(crossed).astype(bool)
    return np.where(ok, g, G_NOT_CROSSED)


def entrance_g(rows, reading=DEFAULT_READING, literal=False, w1=W1, w2=W2):
    """g of every run in rows for one reading; literal: no min(g, 0) for runs that did not dock."""
    x, y, alpha, side = entrance_inputs(rows, reading)
    docked = None if literal else (np.asarray(rows["outcome"]) == OUTCOME_CODES["docked"])
    return geometric_value(x, y, alpha, np.asarray(rows["mouth_crossed"]) != 0, w1, w2, side, docked)


def collision_analysis(mass_kg, v1_mps, v2_mps, thruster_impulse_ns, valid=None):
    """Collision analysis, eqs. (39)-(42).

    m_s1 = M |v1|, m_s2 = M |v2| (momentum at the mouth and throat crossings),
    m_l = m_T + m_s1 - m_s2 (momentum lost to collisions and friction), all in N s.
    valid: bool array (both sections crossed); elsewhere the results are NaN.
    Returns a dict of arrays m_s1, m_s2, m_T, m_l.
    """
    M = np.asarray(mass_kg, dtype=float)
    m_s1 = M * np.abs(np.asarray(v1_mps, dtype=float))
    m_s2 = M * np.abs(np.asarray(v2_mps, dtype=float))
    m_T = np.asarray(thruster_impulse_ns, dtype=float) * np.ones_like(m_s1)
    m_l = m_T + m_s1 - m_s2
    out = {"m_s1": m_s1, "m_s2": m_s2, "m_T": m_T, "m_l": m_l}
    if valid is not None:
        v = np.asarray(valid).astype(bool)
        out = {k: np.where(v, a, np.nan) for k, a in out.items()}
    return out


def trapezoid_weights(values):
    """1-D trapezoid-rule weights of the sample points `values` (sorted, any spacing).

    Interior points weigh half the distance between their neighbours, end points half the
    distance to their one neighbour. A single point weighs 1 (a degenerate axis: the score then
    integrates along the other axis only).
    """
    x = np.asarray(values, dtype=float)
    if x.ndim != 1 or x.size == 0:
        raise ValueError("grid axis must be a non-empty 1-D array")
    if x.size == 1:
        return np.ones(1)
    if np.any(np.diff(x) <= 0):
        raise ValueError("grid axis must be strictly increasing")
    w = np.empty_like(x)
    w[0] = (x[1] - x[0]) / 2.0
    w[-1] = (x[-1] - x[-2]) / 2.0
    w[1:-1] = (x[2:] - x[:-2]) / 2.0
    return w


def score(gbar, u_values, v_values):
    """Score of mean map(s) gbar[..., iu, iv] over the current grid (u_values x v_values).

    score = sum_ij W_ij max(gbar_ij, 0) / sum_ij W_ij, with W_ij = wu_i wv_j the 2-D trapezoid
    weights: the volume under the bilinear surface through max(gbar, 0) divided by the volume of
    gbar = 1 over the same grid. A grid point without runs (NaN) counts as 0 (a failure).
    All ones gives 1, all g <= 0 gives 0. Leading axes are kept (one score per map).
    """
    g = np.asarray(gbar, dtype=float)
    W = np.outer(trapezoid_weights(u_values), trapezoid_weights(v_values))
    if g.shape[-2:] != W.shape:
        raise ValueError(f"map shape {g.shape[-2:]} does not match the grid {W.shape}")
    pos = np.where(np.isfinite(g), np.maximum(g, 0.0), 0.0)
    return np.tensordot(pos, W, axes=([-2, -1], [0, 1])) / W.sum()


def outcome_counts(outcome):
    """Counts of each outcome code: dict name -> int (docked ... guidance_fault, vehicle_lost, other)."""
    o = np.asarray(outcome, dtype=np.int64)
    known = (o >= 0) & (o < len(OUTCOME_NAMES))
    c = np.bincount(o[known], minlength=len(OUTCOME_NAMES))
    out = {OUTCOME_NAMES[k]: int(c[k]) for k in range(len(OUTCOME_NAMES))}
    out["other"] = int((~known).sum())
    return out
