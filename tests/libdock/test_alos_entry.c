/* Check suite of the ALOS entry law (ours; libdock/alos_entry.h, docs/alos-entry.md): its
 * defaults, each phase's equations by hand, the branch hysteresis, the phase switch and what it
 * freezes, its own state check, and the crab estimate converging in the kinematic closed loop.
 * What every law keeps (NULLs, init marker, bad input and parameters, reset) is the law contract
 * suite (test_law_contract.c).
 *
 * Golden values: the equations (M1)-(M4), (A1)-(A3), (E1) of alos_entry.h evaluated by hand in
 * double precision (the arithmetic is in each comment); tan(0.4) = 0.42279322. */
#include <check.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "kinematic_vehicle.h"
#include "libdock/alos_entry.h"

#define TAN_04 0.42279322f /* tan(0.4), the crab limit of hand_params */

/* The numbers the hand derivations use (the defaults may be tuned; these stay). */
static dock_alos_entry_params_t hand_params(void)
{
    dock_alos_entry_params_t p;
    ck_assert_int_eq(dock_alos_entry_default_params(&p), DOCK_OK);
    p.lookahead_m = 6.0f;
    p.adapt_gain_rad_per_m_s = 0.002f;
    p.adapt_limit_rad = 0.35f;
    p.crab_limit_rad = 0.4f;
    p.astern_band_rad = 0.07f;
    p.heading_limit_rad = 1.0471976f; /* pi/3 */
    p.mouth_x_m = -0.7f;
    p.nose_offset_m = 0.8f;
    p.entry_offset_max_m = 0.6f;
    p.surge_max_mps = 1.5f;
    p.surge_plan = DOCK_ALOS_ENTRY_SURGE_CRAB_LIMITED;
    p.entry_line = DOCK_ALOS_ENTRY_LINE_AIMED;
    ck_assert_int_eq(dock_alos_entry_validate(&p), DOCK_OK);
    return p;
}

/* One step from a fresh state; returns the state after it. */
static dock_alos_entry_state_t first_step(const dock_alos_entry_params_t *p, const dock_input_t *in, dock_output_t *out)
{
    dock_alos_entry_state_t s;
    ck_assert_int_eq(dock_alos_entry_init(&s, p), DOCK_OK);
    ck_assert_int_eq(dock_alos_entry_step(&s, p, in, out), DOCK_OK);
    return s;
}

/* ---- params ---------------------------------------------------------------------------------- */

START_TEST(defaults)
{
    dock_alos_entry_params_t p;
    memset(&p, 0xff, sizeof p);
    ck_assert_int_eq(dock_alos_entry_default_params(&p), DOCK_OK);
    ck_assert_float_eq(p.dt_s, 0.1f);
    ck_assert_float_eq(p.lookahead_m, DOCK_ALOS_ENTRY_DEFAULT_LOOKAHEAD_M);
    ck_assert_float_eq(p.adapt_gain_rad_per_m_s, DOCK_ALOS_ENTRY_DEFAULT_ADAPT_GAIN);
    ck_assert_float_eq(p.adapt_limit_rad, DOCK_ALOS_ENTRY_DEFAULT_ADAPT_LIMIT_RAD);
    ck_assert_float_eq(p.crab_limit_rad, DOCK_ALOS_ENTRY_DEFAULT_CRAB_LIMIT_RAD);
    ck_assert_float_eq(p.astern_band_rad, DOCK_ALOS_ENTRY_DEFAULT_ASTERN_BAND_RAD);
    ck_assert_float_eq_tol(p.heading_limit_rad, 1.0471976f, 1e-6f);
    ck_assert_float_eq(p.mouth_x_m, -0.7f);
    ck_assert_float_eq(p.nose_offset_m, 0.8f);
    ck_assert_float_eq(p.entry_offset_max_m, DOCK_ALOS_ENTRY_DEFAULT_ENTRY_OFFSET_MAX_M);
    ck_assert_float_eq(p.surge_max_mps, 1.5f);
    ck_assert_int_eq(p.surge_plan, DOCK_ALOS_ENTRY_SURGE_CRAB_LIMITED);
    ck_assert_int_eq(p.entry_line, DOCK_ALOS_ENTRY_LINE_AIMED);
    ck_assert_int_eq(dock_alos_entry_validate(&p), DOCK_OK);
}
END_TEST

/* ---- managed surge and the entry line ------------------------------------------------------- */

/* Ahead (M1)-(M2): u_dock 1, current (0, 0.2): a = 1, 0.2 <= 1 * 0.4228: u_x = 1,
 * psi_ff = atan2(-0.2, 1) = -0.19739556. (E1): y_t = -1.5 tan(-0.19739556) = 1.5 * 0.2 = 0.3 m.
 * On the line (y = 0.3, e = 0, b_hat 0): psi_d = psi_ff. (M4) at psi = psi_ff: cos = 0.98058068,
 * sin = -0.19611614, v_c^B = 0.2 cos = 0.19611614, surge = (1 - 0.19611614^2) / 0.98058068
 * = 0.96153846 / 0.98058068 = 0.98058068 (the body-x ground speed of 1.0198 m/s through the water
 * along the heading plus u_c^B = 0.2 sin psi = -0.0392). */
START_TEST(ahead_on_the_entry_line)
{
    const dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-100.0f, 0.3f, -0.19739556f, 0.0f, 0.2f, 1.0f);
    dock_output_t out;
    const dock_alos_entry_state_t s = first_step(&p, &in, &out);
    ck_assert_int_eq(out.mode, DOCK_MODE_AE_APPROACH);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    ck_assert_float_eq_tol(s.entry_y_m, 0.3f, 1e-6f);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.19739556f, 1e-6f);
    ck_assert_float_eq_tol(out.surge_ref_mps, 0.98058068f, 1e-6f);
    ck_assert_float_eq_tol(s.b_hat_rad, 0.0f, 1e-7f);
    ck_assert_uint_eq(s.astern, 0u);
}
END_TEST

/* Astern (M1)-(M2): u_dock 0.3, current (0.45, 0.05): a = -0.15 < 0 (the along current exceeds
 * u_dock), the body against its through-water velocity (-0.15, -0.05):
 * psi_ff = atan2(0.05, 0.15) = atan(1/3) = 0.32175055 <= 0.4: astern at u_x = 0.3.
 * (E1): y_t = -1.5 / 3 = -0.5 m (upstream: the nose points downstream to the centre).
 * (M4) at psi = 0.32175055 (cos 3/sqrt(10) = 0.94868330, sin 1/sqrt(10) = 0.31622777):
 * v_c^B = -0.45 * 0.31622777 + 0.05 * 0.94868330 = -0.09486833,
 * surge = (0.3 - 0.09486833 * 0.31622777) / 0.94868330 = 0.27 / 0.94868330 = 0.28460499, i.e.
 * u_r = surge - u_c^B = 0.28460499 - 0.44271887 = -0.15811388 m/s: astern through the water.
 * Then 1 m to the +y side of the line (e = 1): astern, the heading correction changes sign (A1):
 * psi_d = 0.32175055 + atan(1/6) = 0.32175055 + 0.16514868 = 0.48689923; b_hat advances by
 * 0.1 * 0.002 * 6 * 1 / sqrt(37) = 0.00019728. */
START_TEST(astern_when_the_along_current_exceeds_u_dock)
{
    const dock_alos_entry_params_t p = hand_params();
    dock_input_t in = core_input(-100.0f, -0.5f, 0.32175055f, 0.45f, 0.05f, 0.3f);
    dock_output_t out;
    dock_alos_entry_state_t s = first_step(&p, &in, &out);
    ck_assert_int_eq(out.mode, DOCK_MODE_AE_APPROACH);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED | DOCK_FLAG_CURRENT_EXCEEDS_SPEED);
    ck_assert_uint_eq(s.astern, 1u);
    ck_assert_float_eq_tol(s.entry_y_m, -0.5f, 1e-6f);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.32175055f, 1e-6f);
    ck_assert_float_eq_tol(out.surge_ref_mps, 0.28460499f, 1e-6f);
    in.y_m = 0.5f;
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_CURRENT_EXCEEDS_SPEED);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.48689923f, 1e-6f);
    ck_assert_float_eq_tol(s.b_hat_rad, 0.00019728f, 1e-8f);
}
END_TEST

/* The astern band: u_dock 0.3, current (0.45, 0.07): a = -0.15, the astern heading
 * atan2(0.07, 0.15) = 0.43662716 lies between the crab limit 0.4 and 0.4 + 0.07 = 0.47. From a
 * fresh state (not astern) the plan is ahead at the crab limit (M3): psi_ff = -0.4,
 * u_x = 0.45 + 0.07 / 0.42279322 = 0.61556557 m/s (DOCK_FLAG_CRAB_LIMITED). After an astern step
 * (current (0.45, 0.05)) it stays astern at psi_ff = 0.43662716. At 0.08 (atan(0.08 / 0.15)
 * = 0.48995733 > 0.47) it leaves: ahead, -0.4. */
START_TEST(astern_band)
{
    const dock_alos_entry_params_t p = hand_params();
    dock_input_t in = core_input(-100.0f, 0.0f, 0.0f, 0.45f, 0.07f, 0.3f);
    dock_output_t out;
    dock_alos_entry_state_t s = first_step(&p, &in, &out);
    ck_assert_uint_eq(s.astern, 0u);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_CRAB_LIMITED, DOCK_FLAG_CRAB_LIMITED);
    /* on the line y_t = -1.5 tan(-0.4) = 0.63418983, clamped to 0.6; from y = 0: e = -0.6,
     * psi_d = -0.4 + atan(0.1) = -0.4 + 0.09966865 = -0.30033135 */
    ck_assert_float_eq_tol(s.entry_y_m, 0.6f, 1e-6f);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.30033135f, 1e-6f);
    /* heading 0: surge = u_x = 0.61556557 */
    ck_assert_float_eq_tol(out.surge_ref_mps, 0.61556557f, 1e-6f);

    in.current_y_mps = 0.05f;
    in.y_m = -0.5f; /* on the astern line (y_t = -1.5 tan(atan(1/3)) = -0.5): e = 0, b_hat stays 0 */
    s = first_step(&p, &in, &out);
    ck_assert_uint_eq(s.astern, 1u);
    in.current_y_mps = 0.07f;
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_uint_eq(s.astern, 1u);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_CRAB_LIMITED, 0u);
    /* y_t = -1.5 * 7/15 = -0.7, clamped to -0.6; y = -0.5: e = 0.1 astern:
     * psi_d = 0.43662716 + atan(0.1 / 6) = 0.43662716 + 0.01666513 = 0.45329229 */
    ck_assert_float_eq_tol(s.entry_y_m, -0.6f, 1e-6f);
    ck_assert_float_eq_tol(out.heading_ref_rad, 0.45329229f, 1e-6f);
    in.current_y_mps = 0.08f;
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_uint_eq(s.astern, 0u);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_CRAB_LIMITED, DOCK_FLAG_CRAB_LIMITED);
}
END_TEST

/* At the crab limit (M3), Level 3: u_dock 0.3, current (0, 0.4): a = 0.3, 0.3 * 0.4228 = 0.1268
 * < 0.4: psi_ff = -0.4, u_x = 0.4 / 0.42279322 = 0.94608897 m/s (faster than u_dock: the flag).
 * (E1): y_t = 1.5 * 0.42279322 = 0.63418983, clamped to 0.6. (M4) at psi = -0.4 (cos 0.92106099,
 * sin -0.38941834): v_c^B = 0.4 * 0.92106099 = 0.36842440,
 * surge = (0.94608897 - 0.36842440 * 0.38941834) / 0.92106099 = 0.80261758 / 0.92106099
 * = 0.87140565 (through the water 0.4 / sin 0.4 = 1.02718318 along the body, plus
 * u_c^B = 0.4 sin(-0.4) = -0.15577). */
START_TEST(crab_limit_raises_the_speed)
{
    const dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-100.0f, 0.6f, -0.4f, 0.0f, 0.4f, 0.3f);
    dock_output_t out;
    const dock_alos_entry_state_t s = first_step(&p, &in, &out);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED | DOCK_FLAG_CRAB_LIMITED | DOCK_FLAG_CURRENT_EXCEEDS_SPEED);
    ck_assert_float_eq_tol(s.entry_y_m, 0.6f, 1e-6f);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.4f, 1e-6f);
    ck_assert_float_eq_tol(out.surge_ref_mps, 0.87140565f, 1e-6f);
}
END_TEST

/* surge_plan = dock_speed: the same input holds u_x = 0.3 with any crab:
 * psi_ff = atan2(-0.4, 0.3) = -0.92729522; y_t = 1.5 * 4/3 = 2, clamped to 0.6 (e = 0).
 * (M4) at psi = -0.92729522 (cos 0.6, sin -0.8): v_c^B = 0.24, surge = (0.3 - 0.192) / 0.6 = 0.18. */
START_TEST(dock_speed_plan)
{
    dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-100.0f, 0.6f, -0.92729522f, 0.0f, 0.4f, 0.3f);
    dock_output_t out;
    p.surge_plan = DOCK_ALOS_ENTRY_SURGE_DOCK_SPEED;
    {
        const dock_alos_entry_state_t s = first_step(&p, &in, &out);
        ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED | DOCK_FLAG_CURRENT_EXCEEDS_SPEED);
        ck_assert_float_eq_tol(s.entry_y_m, 0.6f, 1e-6f);
        ck_assert_float_eq_tol(out.heading_ref_rad, -0.92729522f, 1e-6f);
        ck_assert_float_eq_tol(out.surge_ref_mps, 0.18f, 1e-6f);
    }
}
END_TEST

/* entry_line = axis: the line is y = 0. Current (0, 0.2), u_dock 1, y = 0.3: e = 0.3,
 * psi_d = -0.19739556 - atan(0.3 / 6) = -0.19739556 - 0.04995840 = -0.24735396. */
START_TEST(axis_line)
{
    dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-100.0f, 0.3f, 0.0f, 0.0f, 0.2f, 1.0f);
    dock_output_t out;
    p.entry_line = DOCK_ALOS_ENTRY_LINE_AXIS;
    {
        const dock_alos_entry_state_t s = first_step(&p, &in, &out);
        ck_assert_float_eq(s.entry_y_m, 0.0f);
        ck_assert_float_eq_tol(out.heading_ref_rad, -0.24735396f, 1e-6f);
    }
}
END_TEST

/* ---- ALOS ------------------------------------------------------------------------------------ */

/* No current, 8 m off the axis, u_dock 1, heading 0 (Delta 6, gamma 0.002, dt 0.1):
 * step 1: psi_ff = 0, b_hat = 0, y_t = 0, e = 8: psi_d = -atan(8/6) = -0.92729522;
 *         b_hat = 0.1 * 0.002 * 6 * 8 / sqrt(36 + 64) = 0.00096; surge 1 (heading 0).
 * step 2: psi_e = -0.00096, y_t = -1.5 tan(-0.00096) = 0.00144000, e = 7.99856000:
 *         psi_d = -0.00096 - atan(7.99856 / 6) = -0.92816881;
 *         b_hat = 0.00096 + 0.0002 * 6 * 7.99856 / sqrt(36 + 7.99856^2) = 0.00191994. */
START_TEST(alos_by_hand)
{
    const dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-100.0f, 8.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    dock_output_t out;
    dock_alos_entry_state_t s = first_step(&p, &in, &out);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.92729522f, 1e-6f);
    ck_assert_float_eq_tol(s.b_hat_rad, 0.00096f, 1e-8f);
    ck_assert_float_eq_tol(out.surge_ref_mps, 1.0f, 1e-7f);
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq_tol(s.entry_y_m, 0.00144f, 1e-8f);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.92816881f, 1e-6f);
    ck_assert_float_eq_tol(s.b_hat_rad, 0.00191994f, 1e-8f);
    ck_assert_uint_eq(out.flags, 0u);
}
END_TEST

/* The projection: |b_hat| <= adapt_limit, flagged. adapt_limit 0.001: after step 1 (0.00096)
 * not yet; step 2 would give 0.00191994: clamped to 0.001, DOCK_FLAG_INTEGRATOR_LIMITED. */
START_TEST(adaptation_limit)
{
    dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-100.0f, 8.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    dock_output_t out;
    dock_alos_entry_state_t s;
    p.adapt_limit_rad = 0.001f;
    s = first_step(&p, &in, &out);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_INTEGRATOR_LIMITED, 0u);
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_float_eq(s.b_hat_rad, 0.001f);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_INTEGRATOR_LIMITED, DOCK_FLAG_INTEGRATOR_LIMITED);
}
END_TEST

/* Limits: 1 km off the line the LOS term is -atan(1000 / 6) = -1.5648 rad: clamped to the
 * heading limit -pi/3; a surge limit of 0.5 m/s clamps u_dock 1 (flagged). */
START_TEST(heading_and_surge_limits)
{
    dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-100.0f, 1000.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    dock_output_t out;
    p.surge_max_mps = 0.5f;
    (void)first_step(&p, &in, &out);
    ck_assert_float_eq_tol(out.heading_ref_rad, -1.0471976f, 1e-6f);
    ck_assert_float_eq(out.surge_ref_mps, 0.5f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED | DOCK_FLAG_OUTPUT_SATURATED);
}
END_TEST

/* ---- the phase switch (A3) ------------------------------------------------------------------- */

/* Current (0, 0.2), u_dock 1, heading psi_ff = -0.19739556 (cos 0.98058068): the nose is at the
 * mouth plane when x_B = -0.7 - 0.8 * 0.98058068 = -1.48446454. At x = -1.49 (nose -0.70554):
 * approach; at -1.48 (nose -0.69554): inside, with the line (0.3) and b_hat frozen. Inside, with
 * y = 0.5 and the current estimate moved to (0, 0.3): psi_ff = atan2(-0.3, 1) = -0.29145679,
 * e = 0.5 - 0.3 = 0.2: psi_d = -0.29145679 - atan(0.2 / 6) = -0.29145679 - 0.03332099
 * = -0.32477778; y_t and b_hat unchanged. Latched: pushed back to x = -5 it stays inside. */
START_TEST(inside_phase_freezes_line_and_estimate)
{
    const dock_alos_entry_params_t p = hand_params();
    dock_input_t in = core_input(-1.49f, 0.3f, -0.19739556f, 0.0f, 0.2f, 1.0f);
    dock_output_t out;
    dock_alos_entry_state_t s = first_step(&p, &in, &out);
    float b_hat;
    ck_assert_int_eq(out.mode, DOCK_MODE_AE_APPROACH);
    in.x_m = -1.48f;
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_AE_INSIDE);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_MODE_CHANGED);
    b_hat = s.b_hat_rad;
    in.y_m = 0.5f;
    in.current_y_mps = 0.3f;
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_AE_INSIDE);
    ck_assert_uint_eq(out.flags, 0u);
    ck_assert_float_eq_tol(out.heading_ref_rad, -0.32477778f, 1e-6f);
    ck_assert_float_eq_tol(s.entry_y_m, 0.3f, 1e-6f);
    ck_assert_float_eq(s.b_hat_rad, b_hat);
    in.x_m = -5.0f;
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_AE_INSIDE);
    /* reset: back to the approach */
    ck_assert_int_eq(dock_alos_entry_reset(&s), DOCK_OK);
    ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_AE_APPROACH);
}
END_TEST

/* ---- the law's own state check --------------------------------------------------------------- */

START_TEST(corrupt_state_refused)
{
    const dock_alos_entry_params_t p = hand_params();
    const dock_input_t in = core_input(-50.0f, 1.0f, 0.2f, 0.0f, 0.1f, 1.0f);
    dock_alos_entry_state_t s;
    dock_output_t out;
    static const struct {
        const char *what;
        int field; /* 0 b_hat, 1 entry_y, 2 astern */
        float value;
    } cases[] = {
        {"b_hat NaN", 0, NAN},
        {"b_hat beyond pi/2", 0, 1.6f},
        {"entry line +Inf", 1, INFINITY},
        {"entry line too far", 1, 2.0e5f},
        {"branch flag 2", 2, 2.0f},
    };
    size_t k;
    for (k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
        dock_alos_entry_state_t before;
        ck_assert_int_eq(dock_alos_entry_init(&s, &p), DOCK_OK);
        ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
        if (cases[k].field == 0) {
            s.b_hat_rad = cases[k].value;
        } else if (cases[k].field == 1) {
            s.entry_y_m = cases[k].value;
        } else {
            s.astern = (uint8_t)cases[k].value;
        }
        before = s;
        ck_assert_msg(dock_alos_entry_step(&s, &p, &in, &out) == DOCK_E_STATE, "%s accepted", cases[k].what);
        ck_assert_msg(memcmp(&before, &s, sizeof s) == 0, "%s: state written", cases[k].what);
        ck_assert(core_output_ok(&out));
        ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
        ck_assert_float_eq(out.surge_ref_mps, 0.0f);
    }
}
END_TEST

/* ---- closed loop: the crab estimate converges ------------------------------------------------ */

/* The heading that holds a path parallel to the axis in the kinematic vehicle (kinematic_vehicle.h:
 * u_w = surge_ref - u_c^B along the body, no sway) when the law's surge (M4) is computed with a
 * current estimate (0, v_est) while the true current is (0, v): u_w(psi) = 1 / cos psi
 * + (v_est - v) sin psi (u_dock 1), and the lateral ground speed u_w sin psi + v must be 0.
 * Solved by bisection on [-0.8, 0] (the left end gives a negative lateral speed, the right end
 * +v > 0), independent of the law's code. */
static double steady_heading(double v, double v_est)
{
    double lo = -0.8, hi = 0.0;
    int k;
    for (k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        const double lateral = (1.0 / cos(mid) + (v_est - v) * sin(mid)) * sin(mid) + v;
        if (lateral < 0.0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    return 0.5 * (lo + hi);
}

/* True current (0, 0.3), the law told (0, 0.2) (a current estimate 0.1 m/s short): the
 * feed-forward (M2) gives atan2(-0.2, 1) = -0.19739556, the vehicle needs psi* = steady_heading
 * (-0.2841 rad); ALOS's b_hat must converge to psi_ff - psi* (0.087 rad) and the vehicle to the
 * entry line y_t = -1.5 tan(psi*) (0.44 m). From (-300, 0) heading 0 the slow mode of the
 * linearised loop has the time constant 1 / (gamma Delta) = 83 s (docs/alos-entry.md); checked at
 * x = -20 m after about 280 s: |b_hat - b*| <= 0.01 rad, |y - y_t| <= 0.05 m, and the lateral
 * speed over ground below 0.01 m/s. */
START_TEST(crab_estimate_converges)
{
    const dock_alos_entry_params_t p = hand_params();
    dock_alos_entry_state_t s;
    kv_params_t vp = kv_default_params(0.0, 0.3);
    kv_state_t v;
    const double psi_star = steady_heading(0.3, 0.2);
    const double b_star = atan2(-0.2, 1.0) - psi_star;
    const double y_star = -1.5 * tan(psi_star);
    int k;
    ck_assert_int_eq(dock_alos_entry_init(&s, &p), DOCK_OK);
    kv_reset(&v, &vp, -300.0, 0.0, 0.0);
    for (k = 0; (k < 20000) && (v.x_m < -20.0); ++k) {
        dock_input_t in = kv_input(&v, &vp);
        dock_output_t out;
        in.current_y_mps = 0.2f; /* the estimate */
        ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
        kv_step(&v, &vp, (double)out.heading_ref_rad, (double)out.surge_ref_mps, 0.1);
    }
    ck_assert(v.x_m >= -20.0);
    ck_assert_msg(fabs((double)s.b_hat_rad - b_star) <= 0.01, "b_hat %g, expected %g", (double)s.b_hat_rad, b_star);
    ck_assert_msg(fabs(v.y_m - y_star) <= 0.05, "y %g, entry line %g", v.y_m, y_star);
    ck_assert_msg(fabs(v.vy_mps) <= 0.01, "lateral speed %g", v.vy_mps);
    ck_assert_double_eq_tol((double)s.entry_y_m, y_star, 0.05);
}
END_TEST

/* With the true current (Level 1 in the kinematic vehicle, which has no sway) the feed-forward is
 * exact: b_hat stays near 0 and the speed over ground along x is the planned u_x. Level 3 at the
 * crab limit: u_dock 0.3, current (0, 0.4): u_x = 0.94608897 (M3), heading -0.4, y -> 0.6. */
START_TEST(crab_limited_closed_loop)
{
    const dock_alos_entry_params_t p = hand_params();
    dock_alos_entry_state_t s;
    kv_params_t vp = kv_default_params(0.0, 0.4);
    kv_state_t v;
    int k;
    vp.dock_speed_mps = 0.3;
    ck_assert_int_eq(dock_alos_entry_init(&s, &p), DOCK_OK);
    kv_reset(&v, &vp, -300.0, 0.0, 0.0);
    for (k = 0; (k < 20000) && (v.x_m < -20.0); ++k) {
        const dock_input_t in = kv_input(&v, &vp);
        dock_output_t out;
        ck_assert_int_eq(dock_alos_entry_step(&s, &p, &in, &out), DOCK_OK);
        kv_step(&v, &vp, (double)out.heading_ref_rad, (double)out.surge_ref_mps, 0.1);
    }
    ck_assert(v.x_m >= -20.0);
    ck_assert_msg(fabs((double)s.b_hat_rad) <= 0.005, "b_hat %g", (double)s.b_hat_rad);
    ck_assert_double_eq_tol(v.vx_mps, 0.94608897, 0.005);
    ck_assert_double_eq_tol(v.psi_rad, -0.4, 0.005);
    ck_assert_double_eq_tol(v.y_m, 0.6, 0.02);
}
END_TEST

static Suite *alos_entry_suite(void)
{
    Suite *s = suite_create("alos_entry");
    TCase *tc_params = tcase_create("params");
    TCase *tc_surge = tcase_create("managed_surge");
    TCase *tc_alos = tcase_create("alos");
    TCase *tc_phase = tcase_create("phases");
    TCase *tc_state = tcase_create("state_check");
    TCase *tc_loop = tcase_create("closed_loop");
    tcase_add_test(tc_params, defaults);
    tcase_add_test(tc_surge, ahead_on_the_entry_line);
    tcase_add_test(tc_surge, astern_when_the_along_current_exceeds_u_dock);
    tcase_add_test(tc_surge, astern_band);
    tcase_add_test(tc_surge, crab_limit_raises_the_speed);
    tcase_add_test(tc_surge, dock_speed_plan);
    tcase_add_test(tc_surge, axis_line);
    tcase_add_test(tc_alos, alos_by_hand);
    tcase_add_test(tc_alos, adaptation_limit);
    tcase_add_test(tc_alos, heading_and_surge_limits);
    tcase_add_test(tc_phase, inside_phase_freezes_line_and_estimate);
    tcase_add_test(tc_state, corrupt_state_refused);
    tcase_add_test(tc_loop, crab_estimate_converges);
    tcase_add_test(tc_loop, crab_limited_closed_loop);
    tcase_set_timeout(tc_loop, 60.0);
    suite_add_tcase(s, tc_params);
    suite_add_tcase(s, tc_surge);
    suite_add_tcase(s, tc_alos);
    suite_add_tcase(s, tc_phase);
    suite_add_tcase(s, tc_state);
    suite_add_tcase(s, tc_loop);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(alos_entry_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
