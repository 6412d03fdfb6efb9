/**
 * Check suite "go_around": the go-around supervisor (go_around.h) around every law of the
 * dispatcher. One TCase per behaviour:
 *  - params: the defaults, the table (rows cover the struct, dt_s first, defaults inside the
 *    bounds), every row x its out-of-range and non-finite values refused by check, validate, init
 *    and step with the row's status and index, the two rules between parameters, the rows listed in
 *    docs/parameters.md with their ranges;
 *  - predictor: g_p on hand-made states (golden values by hand, below), an entry it must accept and
 *    a miss it must refuse, the state that never reaches the mouth plane;
 *  - phases: the gate's distance by hand, with and without a current; a hand-fed sequence through
 *    the gate (refused), STOP, TURN, OUTBOUND and the hand-back: the outputs, modes, flags, the
 *    held heading, the side of the turn, the attempt counter and the law's reset;
 *  - attempts: a closed loop (a kinematic vehicle that turns in place) whose gate refuses every
 *    entry goes around exactly max_attempts - 1 times for max_attempts 1..4 and every law, then
 *    commits; while going around its nose never reaches the mouth plane; the counter never exceeds
 *    max_attempts;
 *  - pass_through: with max_attempts 1 the supervised outputs equal the bare law's (heading,
 *    surge, mode, flags but DOCK_FLAG_GO_AROUND_COMMITTED) at every step, for every law;
 *  - contract: NULLs, never-initialised and corrupted states, a law state of another method, an
 *    unknown method, bad law params, every input field x NaN / +-Inf / out of range in each phase:
 *    the status, the safe output (the last output's heading and mode, surge 0, INPUT_INVALID), both
 *    states byte for byte untouched; reset equals a fresh init; the queries.
 */
#include <check.h>
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core_test_util.h"
#include "libdock/dock_angle.h"
#include "libdock/dock_common.h"
#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/go_around.h"

#define N_LAWS DOCK_METHOD_COUNT

static dock_method_t method_of(int i)
{
    return (dock_method_t)(DOCK_METHOD_FIRST + i);
}

static const char *name_of(dock_method_t m)
{
    const char *n = "?";
    (void)dock_method_name(m, &n);
    return n;
}

/* A supervisor with the defaults and the law m with its defaults, both initialised. */
static void setup(dock_method_t m, dock_go_around_state_t *gs, dock_go_around_params_t *gp, dock_law_state_t *ls,
                  dock_law_params_t *lp)
{
    memset(gs, 0, sizeof *gs);
    memset(ls, 0, sizeof *ls);
    ck_assert_int_eq(dock_go_around_default_params(gp), DOCK_OK);
    ck_assert_int_eq(dock_law_default_params(m, 0.1f, lp), DOCK_OK);
    ck_assert_int_eq(dock_law_init(ls, lp), DOCK_OK);
    ck_assert_int_eq(dock_go_around_init(gs, gp), DOCK_OK);
}

/* ---- params ------------------------------------------------------------------------------------ */

START_TEST(defaults)
{
    dock_go_around_params_t p;
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    memset(&p, 0xA5, sizeof p);
    ck_assert_int_eq(dock_go_around_default_params(&p), DOCK_OK);
    ck_assert_float_eq(p.dt_s, 0.1f);
    ck_assert_float_eq(p.gate_margin_m, 1.5f);
    ck_assert_float_eq(p.stop_decel_mps2, 0.15f);
    ck_assert_float_eq(p.mouth_x_m, -0.70f);
    ck_assert_float_eq(p.nose_offset_m, 0.80f);
    ck_assert_float_eq(p.accept_g_min, 0.0f);
    ck_assert_float_eq(p.max_attempts, 3.0f);
    ck_assert_float_eq(p.standoff_m, 30.0f);
    ck_assert_float_eq(p.stop_speed_mps, 0.05f);
    ck_assert_float_eq(p.turn_rate_radps, 0.2f);
    ck_assert_float_eq(p.out_lookahead_m, 5.5f);
    ck_assert_float_eq(p.out_sigma, 0.5f);
    ck_assert_float_eq(p.out_integral_limit_m, 25.0f);
    ck_assert_int_eq(dock_go_around_validate(&p), DOCK_OK);
    /* the table covers the struct, one float per row, dt_s first, defaults inside the bounds */
    ck_assert_int_eq(dock_go_around_param_table(&rows, &count), DOCK_OK);
    ck_assert_uint_eq(count * sizeof(float), sizeof(dock_go_around_params_t));
    ck_assert_str_eq(rows[0].name, "dt_s");
    {
        uint32_t r;
        for (r = 0u; r < count; ++r) {
            float v = 0.0f;
            ck_assert_uint_eq(rows[r].offset, r * sizeof(float));
            ck_assert(rows[r].min_value <= rows[r].default_value && rows[r].default_value <= rows[r].max_value);
            ck_assert_int_eq(dock_param_table_get(rows, count, &p, r, &v), DOCK_OK);
            ck_assert_float_eq(v, rows[r].default_value);
        }
    }
    ck_assert_int_eq(dock_go_around_param_table(NULL, &count), DOCK_E_NULL);
    ck_assert_int_eq(dock_go_around_param_table(&rows, NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_go_around_default_params(NULL), DOCK_E_NULL);
    ck_assert_int_eq(dock_go_around_validate(NULL), DOCK_E_NULL);
}
END_TEST

/* Every row x (NaN, +-Inf, just and far outside each bound): check names the row and the status;
 * validate and init refuse (init clears the marker); a step with those params is refused with the
 * safe output and both states untouched. */
START_TEST(bad_rows)
{
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    int probes = 0;
    ck_assert_int_eq(dock_go_around_param_table(&rows, &count), DOCK_OK);
    for (r = 0u; r < count; ++r) {
        float v[7];
        dock_status_t want[7];
        int n = 0;
        int k;
        v[n] = NAN;
        want[n++] = DOCK_E_PARAM_NONFINITE;
        v[n] = INFINITY;
        want[n++] = DOCK_E_PARAM_NONFINITE;
        v[n] = -INFINITY;
        want[n++] = DOCK_E_PARAM_NONFINITE;
        v[n] = nextafterf(rows[r].min_value, -INFINITY);
        want[n++] = DOCK_E_PARAM_RANGE;
        v[n] = -FLT_MAX;
        want[n++] = DOCK_E_PARAM_RANGE;
        v[n] = nextafterf(rows[r].max_value, INFINITY);
        want[n++] = DOCK_E_PARAM_RANGE;
        v[n] = FLT_MAX;
        want[n++] = DOCK_E_PARAM_RANGE;
        for (k = 0; k < n; ++k) {
            dock_go_around_params_t p;
            dock_go_around_state_t s;
            dock_go_around_state_t s_before;
            dock_law_params_t lp;
            dock_law_state_t ls;
            dock_law_state_t ls_before;
            dock_output_t out;
            int32_t bad = 99;
            const dock_input_t in = core_input(-40.0f, 1.0f, 0.1f, 0.0f, 0.0f, 1.0f);
            setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
            memcpy((unsigned char *)&p + rows[r].offset, &v[k], sizeof(float));
            ck_assert_int_eq(dock_go_around_param_check(&p, &bad), want[k]);
            ck_assert_int_eq(bad, (int32_t)r);
            ck_assert_int_eq(dock_go_around_validate(&p), want[k]);
            s_before = s;
            ls_before = ls;
            ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), want[k]);
            ck_assert(memcmp(&s, &s_before, sizeof s) == 0);
            ck_assert(memcmp(&ls, &ls_before, sizeof ls) == 0);
            ck_assert_float_eq(out.surge_ref_mps, 0.0f);
            ck_assert_uint_eq(out.flags, DOCK_FLAG_INPUT_INVALID);
            ck_assert_int_eq(dock_go_around_init(&s, &p), want[k]);
            ck_assert_uint_eq(s.core.init_marker, 0u);
            ++probes;
        }
    }
    ck_assert_int_eq(probes, (int)count * 7);
}
END_TEST

START_TEST(rules)
{
    dock_go_around_params_t p;
    int32_t bad = 99;
    (void)dock_go_around_default_params(&p);
    /* max_attempts must be an integer: 2.5 is refused at its row (6), 2 accepted */
    p.max_attempts = 2.5f;
    ck_assert_int_eq(dock_go_around_param_check(&p, &bad), DOCK_E_PARAM_RANGE);
    ck_assert_int_eq(bad, 6);
    p.max_attempts = 2.0f;
    ck_assert_int_eq(dock_go_around_param_check(&p, &bad), DOCK_OK);
    ck_assert_int_eq(bad, -1);
    /* the stand-off point farther out than the gate's margin: standoff > margin + nose - mouth_x
     * = 1.5 + 0.8 + 0.7 = 3 m with the defaults; 3 itself is refused, 3.01 accepted */
    p.standoff_m = 3.0f;
    ck_assert_int_eq(dock_go_around_param_check(&p, &bad), DOCK_E_PARAM_ORDER);
    ck_assert_int_eq(bad, -1);
    p.standoff_m = 3.01f;
    ck_assert_int_eq(dock_go_around_param_check(&p, &bad), DOCK_OK);
    p.gate_margin_m = 2.0f; /* 2 + 0.8 + 0.7 = 3.5 > 3.01 */
    ck_assert_int_eq(dock_go_around_validate(&p), DOCK_E_PARAM_ORDER);
    ck_assert_int_eq(dock_go_around_param_check(NULL, &bad), DOCK_E_NULL);
    ck_assert_int_eq(bad, -1);
}
END_TEST

/* The rows of the supervisor in docs/parameters.md with the range as the contract suite writes it. */
START_TEST(docs_rows)
{
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    uint32_t r;
    static char text[65536];
    FILE *f = fopen(LIBDOCK_SOURCE_DIR "/docs/parameters.md", "r");
    size_t n;
    char *part;
    ck_assert_msg(f != NULL, "cannot read docs/parameters.md");
    n = fread(text, 1, sizeof text - 1u, f);
    (void)fclose(f);
    text[n] = '\0';
    part = strstr(text, "\n### Go-around supervisor");
    ck_assert_msg(part != NULL, "docs/parameters.md has no section '### Go-around supervisor'");
    {
        char *end = strstr(part + 1, "\n#");
        if (end != NULL) {
            *end = '\0';
        }
    }
    ck_assert_int_eq(dock_go_around_param_table(&rows, &count), DOCK_OK);
    for (r = 0u; r < count; ++r) {
        char want[160];
        char range[64];
        const int lo_pos = rows[r].min_value == DOCK_PARAM_MIN_POSITIVE;
        if (lo_pos) {
            (void)snprintf(range, sizeof range, "(0, %g]", (double)rows[r].max_value);
        } else {
            (void)snprintf(range, sizeof range, "[%g, %g]", (double)rows[r].min_value, (double)rows[r].max_value);
        }
        (void)snprintf(want, sizeof want, "\n| `%s` |", rows[r].name);
        {
            const char *line = strstr(part, want);
            const char *eol;
            char row_text[2048];
            char cell[80];
            ck_assert_msg(line != NULL, "docs/parameters.md: no row `%s` in the go-around section", rows[r].name);
            eol = strchr(line + 1, '\n');
            (void)snprintf(row_text, sizeof row_text, "%.*s", (int)((eol != NULL) ? (eol - line) : (long)strlen(line)),
                           line);
            (void)snprintf(cell, sizeof cell, "| %s |", range);
            ck_assert_msg(strstr(row_text, cell) != NULL, "docs/parameters.md: row `%s` does not give the range %s",
                          rows[r].name, range);
        }
    }
}
END_TEST

/* ---- the predictor ------------------------------------------------------------------------------ */

/* Golden values computed by hand from go_around.h (defaults: L = 0.8 m, mouth plane x = -0.7 m),
 * speed 1 m/s over ground; c = cos psi, s = sin psi:
 *  1. on the axis, heading 0, v = (1, 0): y_e = 0, {B} at (-1.5, 0), alpha_o = 0, e = 0: g = 1.
 *  2. 1 m off, heading 0, v = (1, 0): nose (-5.7, 1), t = 5, y_e = 1, {B} (-1.5, 1);
 *     alpha_o = atan2(-1, 1.5) = -0.5880026, e = 0.5880026, signs agree (w 1):
 *     g = 1 - 0.5880026 x 1.5880026 = 0.0662503 (outside the 0.5 m rim, yet g > 0).
 *  3. on the axis heading 0.3 rad, v = (c, s) = (0.9553365, 0.2955202): nose (-5.735731, 0.236416),
 *     t = 5.035731 / 0.9553365 = 5.271159, y_e = 0.236416 + 0.2955202 x 5.271159 = 1.794150;
 *     {B} (-1.464269, 1.557734), alpha_o = atan2(-1.557734, 1.464269) = -0.8163164,
 *     e = 0.3 + 0.8163164 = 1.1163164 (w 1): g = 1 - 1.1163164 x 1.8163164 = -1.0275839.
 *  4. crabbing: 0.5 m off, heading -0.1, v = (1, 0) (the current carries it along x):
 *     s = -0.0998334, c = 0.9950042: nose (-5.703997, 0.420133), t = 5.003997, y_e = 0.420133;
 *     {B} (-1.496003, 0.5), alpha_o = atan2(-0.5, 1.496003) = -0.3225518, e = -0.1 + 0.3225518
 *     = 0.2225518 (w 1): g = 1 - 0.2225518 x 1.3225518 = 0.7056637.
 *  5. w2: 0.6 m off, heading -0.5, v = (1, 0): c = 0.8775826, s = -0.4794255: nose
 *     (-5.797934, 0.216460), t = 5.097934, y_e = 0.216460; {B} (-1.402066, 0.6), alpha_o =
 *     atan2(-0.6, 1.402066) = -0.4043581, e = -0.5 + 0.4043581 = -0.0956419 < 0 < y_e: w 3.05,
 *     g = 1 - 3.05 x 0.0956419 x 1.4043581 = 0.5903379.
 *  6. moving away (v_x = -0.2) or still (v_x = 0.001): never reaches the plane: g = -1. */
typedef struct {
    const char *what;
    float x, y, psi, vx, vy;
    float g;
} predict_case_t;

static const predict_case_t PREDICT_CASES[] = {
    {"on the axis", -6.5f, 0.0f, 0.0f, 1.0f, 0.0f, 1.0f},
    {"1 m off, parallel", -6.5f, 1.0f, 0.0f, 1.0f, 0.0f, 0.0662503f},
    {"heading 0.3 rad off", -6.5f, 0.0f, 0.3f, 0.9553365f, 0.2955202f, -1.0275839f},
    {"crabbing 0.1 rad, 0.5 m off", -6.5f, 0.5f, -0.1f, 1.0f, 0.0f, 0.7056637f},
    {"w2: turned past the centre", -6.5f, 0.6f, -0.5f, 1.0f, 0.0f, 0.5903379f},
    {"moving away", -6.5f, 0.0f, 0.0f, -0.2f, 0.0f, -1.0f},
    {"closing at 1 mm/s", -6.5f, 0.0f, 0.0f, 0.001f, 0.0f, -1.0f},
};

START_TEST(predict_values)
{
    const predict_case_t *c = &PREDICT_CASES[_i];
    dock_go_around_params_t p;
    dock_input_t in = core_input(c->x, c->y, c->psi, 0.0f, 0.0f, 1.0f);
    float g = 99.0f;
    in.vel_x_mps = c->vx;
    in.vel_y_mps = c->vy;
    (void)dock_go_around_default_params(&p);
    ck_assert_int_eq(dock_go_around_predict(&p, &in, &g), DOCK_OK);
    ck_assert_msg(fabsf(g - c->g) <= 2e-6f, "%s: g %.8f, want %.7f", c->what, (double)g, (double)c->g);
}
END_TEST

START_TEST(predict_errors)
{
    dock_go_around_params_t p;
    dock_input_t in = core_input(-6.5f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    float g = 99.0f;
    (void)dock_go_around_default_params(&p);
    ck_assert_int_eq(dock_go_around_predict(NULL, &in, &g), DOCK_E_NULL);
    ck_assert_int_eq(dock_go_around_predict(&p, NULL, &g), DOCK_E_NULL);
    ck_assert_int_eq(dock_go_around_predict(&p, &in, NULL), DOCK_E_NULL);
    in.vel_y_mps = NAN;
    ck_assert_int_eq(dock_go_around_predict(&p, &in, &g), DOCK_E_INPUT_NONFINITE);
    in.vel_y_mps = 60.0f;
    ck_assert_int_eq(dock_go_around_predict(&p, &in, &g), DOCK_E_INPUT_RANGE);
    ck_assert_float_eq(g, 99.0f);
}
END_TEST

/* The gate accepts an entry it must accept (case 1, the axis) and goes on with the law; it refuses
 * a miss it must refuse (case 3) and stops. */
START_TEST(gate_accepts_and_refuses)
{
    dock_go_around_params_t p;
    dock_go_around_state_t s;
    dock_law_params_t lp;
    dock_law_state_t ls;
    dock_output_t out;
    int32_t phase = -1;
    /* the gate at 1 m/s, no current: d_gate = 1.5 + 1^2 / (2 x 0.15) = 4.8333 m before the mouth
     * plane (nose x >= -5.5333). Nose 4.9 m before it: the law drives, no prediction */
    dock_input_t in = core_input(-6.4f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_PURSUIT);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_APPROACH);
    ck_assert_float_eq(s.predicted_g, 0.0f);
    /* at the gate (nose 4.7 m before the mouth) on the axis: committed, the law's output with
     * the committed flag */
    in = core_input(-6.2f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_COMMITTED);
    ck_assert_float_eq(s.predicted_g, 1.0f);
    ck_assert_int_eq(out.mode, DOCK_MODE_PURSUIT);
    ck_assert_float_eq(out.surge_ref_mps, 1.0f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_GO_AROUND_COMMITTED);
    /* a miss: heading 0.3 rad at the gate (g_p about -1, case 3 of the predictor): refused, STOP */
    setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
    in = core_input(-6.2f, 0.0f, 0.3f, 0.0f, 0.0f, 1.0f); /* nose x = -5.436 */
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_STOP);
    {
        float g = 0.0f;
        ck_assert_int_eq(dock_go_around_predict(&p, &in, &g), DOCK_OK);
        ck_assert_float_eq(s.predicted_g, g);
        ck_assert(g < -0.5f);
    }
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_STOP);
    ck_assert(fabsf(out.heading_ref_rad - 0.3f) <= 1e-7f);
    ck_assert_float_eq(out.surge_ref_mps, 0.0f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_GO_AROUND | DOCK_FLAG_MODE_CHANGED);
    /* the same miss on the last attempt is let through (committed) */
    setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
    p.max_attempts = 1.0f;
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_COMMITTED);
    /* a current towards the station moves the gate out: (0.3, 0) m/s at 1 m/s along the body adds
     * u_c (u / a + pi / r) = 0.3 (1 / 0.15 + pi / 0.2) = 0.3 x 22.374629 = 6.712389 m, d_gate =
     * 11.545722 m; a cross current does not. Nose 5.836 m before the mouth: at the gate with the
     * along current only */
    {
        dock_input_t c = core_input(-7.3f, 0.0f, 0.3f, 0.0f, 0.0f, 1.0f);
        const float nose_x = -7.3f + 0.8f * cosf(0.3f); /* -6.536: 5.836 m before the mouth */
        ck_assert(nose_x < -0.7f - 4.8334f && nose_x > -0.7f - 11.5457f);
        setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &c, &out), DOCK_OK);
        ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
        ck_assert_int_eq(phase, DOCK_GO_AROUND_APPROACH);
        c.current_y_mps = 0.3f; /* the estimates only: the velocity along the body stays 1 m/s */
        setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &c, &out), DOCK_OK);
        ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
        ck_assert_int_eq(phase, DOCK_GO_AROUND_APPROACH);
        c.current_y_mps = 0.0f;
        c.current_x_mps = 0.3f;
        setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &c, &out), DOCK_OK);
        ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
        ck_assert_int_eq(phase, DOCK_GO_AROUND_STOP);
    }
    /* heading 1 rad on the axis (e_alpha about 1, g_p < 0): refused just before the mouth plane,
     * let through with the nose at it (never backs out of the funnel) */
    setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
    in = core_input(-1.2f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f); /* nose x = -1.2 + 0.8 cos 1 = -0.768 < -0.7 */
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_STOP);
    ck_assert(s.predicted_g < 0.0f);
    setup(DOCK_METHOD_PURE_PURSUIT, &s, &p, &ls, &lp);
    in = core_input(-1.1f, 0.0f, 1.0f, 0.0f, 0.0f, 1.0f); /* nose x = -0.668 >= -0.7 */
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_COMMITTED);
}
END_TEST

/* ---- the abort manoeuvre's phases, fed by hand -------------------------------------------------- */

START_TEST(phases_by_hand)
{
    dock_go_around_params_t p;
    dock_go_around_state_t s;
    dock_law_params_t lp;
    dock_law_state_t ls;
    dock_output_t out;
    int32_t phase = -1;
    uint32_t attempts = 0u;
    dock_input_t in;
    setup(DOCK_METHOD_CROSS_TRACK, &s, &p, &ls, &lp);
    /* 1. refused at the gate (nose x -5.436, d_gate 4.833 m at 1 m/s), 0.3 m to port of the axis:
     * STOP, heading held at the measured 0.3 rad, surge 0, the turn to come on the port side (-1) */
    in = core_input(-6.2f, -0.3f, 0.3f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_STOP);
    ck_assert_float_eq(out.surge_ref_mps, 0.0f);
    ck_assert_int_eq(s.turn_sign, -1);
    /* 2. still moving forward (0.4 m/s along the body): STOP again, no mode change */
    in = core_input(-6.0f, -0.3f, 0.32f, 0.0f, 0.0f, 1.0f);
    in.vel_x_mps = 0.4f * cosf(0.32f);
    in.vel_y_mps = 0.4f * sinf(0.32f);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_STOP);
    ck_assert_float_eq(out.heading_ref_rad, s.hold_heading_rad); /* held, not the new 0.32 */
    ck_assert(fabsf(s.hold_heading_rad - 0.3f) <= 1e-7f);
    ck_assert_float_eq(out.surge_ref_mps, 0.0f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_GO_AROUND);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_STOP);
    /* 3. 0.04 m/s along the body (<= stop_speed_mps 0.05): the STOP output once more, then TURN */
    in.vel_x_mps = 0.04f * cosf(0.32f);
    in.vel_y_mps = 0.04f * sinf(0.32f);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_STOP);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_TURN);
    /* 4. heading 0.3, y = -0.3, y_int 0: the outbound heading pi - atan(0.3 / 5.5) = 3.0871012 is
     * 2.787 rad away (more than a quarter turn): TURN, heading reference a quarter turn to port,
     * wrap(0.3 - pi/2) = -1.2707963, surge 0 */
    in = core_input(-6.0f, -0.3f, 0.3f, 0.0f, 0.0f, 1.0f);
    in.vel_x_mps = 0.0f;
    in.vel_y_mps = 0.0f;
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_TURN);
    ck_assert_msg(fabsf(out.heading_ref_rad - (-1.2707963f)) <= 2e-6f, "%.8f", (double)out.heading_ref_rad);
    ck_assert_float_eq(out.surge_ref_mps, 0.0f);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_GO_AROUND | DOCK_FLAG_MODE_CHANGED);
    /* 5. heading -1.6: wrap(3.0871012 + 1.6) = -1.5960841, still beyond a quarter turn: TURN */
    in.heading_rad = -1.6f;
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_TURN);
    /* 6. heading -1.7: wrap(3.0871012 + 1.7) = -1.4960841, within a quarter turn: OUTBOUND in
     * the same step, heading 3.0871012 (ILOS on the path along -x: pi - atan((-y + 0.5 y_int) /
     * 5.5) with -y = 0.3, y_int 0), surge u_dock cos(-1.4960841) = 0.0746427 */
    in.heading_rad = -1.7f;
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_OUTBOUND);
    ck_assert_msg(fabsf(out.heading_ref_rad - 3.0871012f) <= 2e-6f, "%.8f", (double)out.heading_ref_rad);
    ck_assert_msg(fabsf(out.surge_ref_mps - 0.0746427f) <= 2e-6f, "%.8f", (double)out.surge_ref_mps);
    ck_assert_uint_eq(out.flags, DOCK_FLAG_GO_AROUND | DOCK_FLAG_MODE_CHANGED);
    /* the integral moved: dy_int/dt = Delta y / ((y + sigma y_int)^2 + Delta^2) with y = 0.3:
     * 5.5 x 0.3 / (0.09 + 30.25) = 0.0543837 per s, x 0.1 s = 0.00543837 m */
    ck_assert_msg(fabsf(s.ilos.y_int_m - 0.00543837f) <= 1e-7f, "%.8f", (double)s.ilos.y_int_m);
    ck_assert_int_eq(dock_go_around_attempts(&s, &attempts), DOCK_OK);
    ck_assert_uint_eq(attempts, 1u);
    /* 7a. still inside the stand-off (x = -29.9): OUTBOUND */
    in = core_input(-29.9f, 0.0f, 3.1f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_GA_OUTBOUND);
    /* 7. at the stand-off point: the law (reset) drives again, attempt 2, its first step */
    in = core_input(-30.0f, 0.5f, 3.1f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    ck_assert_int_eq(out.mode, DOCK_MODE_CROSS_TRACK);
    ck_assert_float_eq(out.surge_ref_mps, 1.0f);
    ck_assert_uint_eq(out.flags & DOCK_FLAG_MODE_CHANGED, DOCK_FLAG_MODE_CHANGED);
    ck_assert_uint_eq(out.flags & (DOCK_FLAG_GO_AROUND | DOCK_FLAG_GO_AROUND_COMMITTED), 0u);
    ck_assert_int_eq(dock_go_around_attempts(&s, &attempts), DOCK_OK);
    ck_assert_uint_eq(attempts, 2u);
    ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, DOCK_GO_AROUND_APPROACH);
    /* the law was reset: its integrator starts again from 0 (one PID step from a fresh state) */
    {
        dock_law_state_t fresh;
        dock_output_t fresh_out;
        memset(&fresh, 0, sizeof fresh); /* as setup's (the union's bytes past the law's member) */
        ck_assert_int_eq(dock_law_init(&fresh, &lp), DOCK_OK);
        ck_assert_int_eq(dock_law_step(&fresh, &lp, &in, &fresh_out), DOCK_OK);
        ck_assert(memcmp(&fresh, &ls, sizeof fresh) == 0);
        ck_assert(core_output_same(&fresh_out, &out));
    }
}
END_TEST

/* ---- closed loop: the attempt counter's bound ----------------------------------------------------- */

/* A kinematic vehicle that turns in place (unlike kinematic_vehicle.h's): heading first-order
 * (tau 1 s, |r| <= 0.3 rad/s), speed over ground along the body x axis following the surge
 * reference (0 included) with the low-level controller's 0.15 m/s^2 slew, no current, Euler at
 * 0.1 s. */
typedef struct {
    double x, y, psi, u, r;
} astern_vehicle_t;

static void av_step(astern_vehicle_t *v, const dock_output_t *o, double dt)
{
    double e = (double)o->heading_ref_rad - v->psi;
    const double du_max = 0.15 * dt;
    double du = (double)o->surge_ref_mps - v->u;
    e = atan2(sin(e), cos(e));
    v->r = e / 1.0;
    v->r = (v->r > 0.3) ? 0.3 : ((v->r < -0.3) ? -0.3 : v->r);
    v->psi = atan2(sin(v->psi + v->r * dt), cos(v->psi + v->r * dt));
    du = (du > du_max) ? du_max : ((du < -du_max) ? -du_max : du);
    v->u += du;
    v->x += v->u * cos(v->psi) * dt;
    v->y += v->u * sin(v->psi) * dt;
}

static dock_input_t av_input(const astern_vehicle_t *v)
{
    dock_input_t in;
    memset(&in, 0, sizeof in);
    in.x_m = (float)v->x;
    in.y_m = (float)v->y;
    in.heading_rad = (float)v->psi;
    in.vel_x_mps = (float)(v->u * cos(v->psi));
    in.vel_y_mps = (float)(v->u * sin(v->psi));
    in.yaw_rate_radps = (float)v->r;
    in.dock_speed_mps = 1.0f;
    return in;
}

/* Runs law m supervised from (-40, 1.5) heading 0.2 at 1 m/s with a gate that refuses every entry
 * (accept_g_min = 1: g <= 1 always) until the nose reaches the mouth plane committed; checks the
 * phases, the counter and that no go-around reaches the mouth plane. Returns the attempts. */
static uint32_t refused_loop(dock_method_t m, float max_attempts, int *aborts_out)
{
    dock_go_around_params_t p;
    dock_go_around_state_t s;
    dock_law_params_t lp;
    dock_law_state_t ls;
    astern_vehicle_t v = {-40.0, 1.5, 0.2, 1.0, 0.0};
    int k;
    int aborts = 0;
    int handbacks = 0;
    int32_t last_phase = DOCK_GO_AROUND_APPROACH;
    uint32_t attempts = 0u;
    double closest = -1.0e9; /* the nose's largest x while going around */
    setup(m, &s, &p, &ls, &lp);
    p.accept_g_min = 1.0f;
    p.max_attempts = max_attempts;
    for (k = 0; k < 20000; ++k) {
        const dock_input_t in = av_input(&v);
        dock_output_t out;
        int32_t phase = -1;
        const double nose_x = v.x + 0.8 * cos(v.psi);
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
        ck_assert_int_eq(dock_go_around_phase(&s, &phase), DOCK_OK);
        ck_assert_int_eq(dock_go_around_attempts(&s, &attempts), DOCK_OK);
        ck_assert_uint_le(attempts, (uint32_t)max_attempts);
        if ((phase == DOCK_GO_AROUND_STOP) && (last_phase == DOCK_GO_AROUND_APPROACH)) {
            ++aborts;
            ck_assert_int_eq(out.mode, DOCK_MODE_GA_STOP);
            ck_assert_uint_ne(out.flags & DOCK_FLAG_MODE_CHANGED, 0u);
        }
        if ((phase == DOCK_GO_AROUND_APPROACH) && (last_phase == DOCK_GO_AROUND_OUTBOUND)) {
            ++handbacks;
            ck_assert(v.x <= -30.0);
        }
        if ((phase == DOCK_GO_AROUND_STOP) || (phase == DOCK_GO_AROUND_TURN) || (phase == DOCK_GO_AROUND_OUTBOUND)) {
            ck_assert_msg(nose_x < -0.7, "%s: the nose reached the mouth plane while going around (x %.3f)", name_of(m),
                          nose_x);
            ck_assert_uint_ne(out.flags & DOCK_FLAG_GO_AROUND, 0u);
            ck_assert(out.surge_ref_mps >= 0.0f && out.surge_ref_mps <= 1.0f); /* never astern */
            if (phase != DOCK_GO_AROUND_OUTBOUND) {
                ck_assert_float_eq(out.surge_ref_mps, 0.0f);
            }
            closest = (nose_x > closest) ? nose_x : closest;
        }
        last_phase = phase;
        if ((phase == DOCK_GO_AROUND_COMMITTED) && (nose_x >= -0.7)) {
            break;
        }
        av_step(&v, &out, 0.1);
    }
    ck_assert_msg(k < 20000, "%s: never reached the mouth plane", name_of(m));
    ck_assert_int_eq(last_phase, DOCK_GO_AROUND_COMMITTED);
    ck_assert_int_eq(handbacks, aborts);
    if (aborts > 0) {
        printf("go_around: %-12s max_attempts %.0f: %d go-arounds, the nose at most %.2f m before the mouth "
               "plane while going around\n",
               name_of(m), (double)max_attempts, aborts, -0.7 - closest);
    }
    *aborts_out = aborts;
    return attempts;
}

START_TEST(attempt_bound)
{
    const dock_method_t m = method_of(_i);
    int n;
    for (n = 1; n <= 4; ++n) {
        int aborts = -1;
        const uint32_t attempts = refused_loop(m, (float)n, &aborts);
        ck_assert_msg(attempts == (uint32_t)n, "%s, max_attempts %d: %u attempts", name_of(m), n, attempts);
        ck_assert_int_eq(aborts, n - 1);
    }
}
END_TEST

/* ---- pass-through ----------------------------------------------------------------------------- */

START_TEST(pass_through)
{
    const dock_method_t m = method_of(_i);
    dock_go_around_params_t p;
    dock_go_around_state_t s;
    dock_law_params_t lp;
    dock_law_state_t ls;
    dock_law_state_t bare;
    astern_vehicle_t v = {-60.0, 4.0, 0.3, 1.0, 0.0};
    int k;
    int committed = 0;
    setup(m, &s, &p, &ls, &lp);
    p.max_attempts = 1.0f;
    memset(&bare, 0, sizeof bare); /* as setup's (the union's bytes past the law's member) */
    ck_assert_int_eq(dock_law_init(&bare, &lp), DOCK_OK);
    for (k = 0; k < 3000; ++k) {
        const dock_input_t in = av_input(&v);
        dock_output_t a;
        dock_output_t b;
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &a), DOCK_OK);
        ck_assert_int_eq(dock_law_step(&bare, &lp, &in, &b), DOCK_OK);
        committed += ((a.flags & DOCK_FLAG_GO_AROUND_COMMITTED) != 0u) ? 1 : 0;
        a.flags &= ~DOCK_FLAG_GO_AROUND_COMMITTED;
        ck_assert_msg(core_output_same(&a, &b), "%s: step %d differs from the bare law", name_of(m), k);
        ck_assert(memcmp(&ls, &bare, sizeof ls) == 0);
        av_step(&v, &b, 0.1);
        if (v.x > 2.0) {
            break;
        }
    }
    ck_assert_int_gt(committed, 0);
}
END_TEST

/* ---- the contract ------------------------------------------------------------------------------- */

/* The safe output of a rejected step: the last output's heading and mode when the state is
 * trusted, surge 0, only DOCK_FLAG_INPUT_INVALID. */
static void check_safe(const dock_output_t *out, float heading, int32_t mode)
{
    ck_assert_float_eq(out->heading_ref_rad, heading);
    ck_assert_int_eq(out->mode, mode);
    ck_assert_float_eq(out->surge_ref_mps, DOCK_SAFE_SURGE_MPS);
    ck_assert_uint_eq(out->flags, DOCK_FLAG_INPUT_INVALID);
}

START_TEST(nulls)
{
    const dock_method_t m = method_of(_i);
    dock_go_around_params_t p;
    dock_go_around_state_t s;
    dock_go_around_state_t s0;
    dock_law_params_t lp;
    dock_law_state_t ls;
    dock_law_state_t ls0;
    dock_output_t out;
    const dock_input_t in = core_input(-40.0f, 1.0f, 0.2f, 0.0f, 0.0f, 1.0f);
    setup(m, &s, &p, &ls, &lp);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    s0 = s;
    ls0 = ls;
    ck_assert_int_eq(dock_go_around_step(NULL, &p, &ls, &lp, &in, &out), DOCK_E_NULL);
    check_safe(&out, 0.2f, DOCK_MODE_UNINIT); /* no state: the measured heading */
    ck_assert_int_eq(dock_go_around_step(&s, NULL, &ls, &lp, &in, &out), DOCK_E_NULL);
    check_safe(&out, s0.core.last_heading_ref_rad, s0.core.mode);
    ck_assert_int_eq(dock_go_around_step(&s, &p, NULL, &lp, &in, &out), DOCK_E_NULL);
    check_safe(&out, s0.core.last_heading_ref_rad, s0.core.mode);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, NULL, &in, &out), DOCK_E_NULL);
    check_safe(&out, s0.core.last_heading_ref_rad, s0.core.mode);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, NULL, &out), DOCK_E_NULL);
    ck_assert_float_eq(out.heading_ref_rad, s0.core.last_heading_ref_rad);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, NULL), DOCK_E_NULL);
    ck_assert(memcmp(&s, &s0, sizeof s) == 0);
    ck_assert(memcmp(&ls, &ls0, sizeof ls) == 0);
    ck_assert_int_eq(dock_go_around_init(NULL, &p), DOCK_E_NULL);
    ck_assert_int_eq(dock_go_around_init(&s, NULL), DOCK_E_NULL);
    ck_assert_uint_eq(s.core.init_marker, 0u);
    ck_assert_int_eq(dock_go_around_reset(NULL), DOCK_E_NULL);
    {
        uint32_t a = 0u;
        int32_t ph = 0;
        ck_assert_int_eq(dock_go_around_attempts(NULL, &a), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_attempts(&s, NULL), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_phase(NULL, &ph), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_phase(&s0, NULL), DOCK_E_NULL);
        ck_assert_int_eq(dock_go_around_attempts(&s, &a), DOCK_E_STATE); /* init above failed */
        ck_assert_int_eq(dock_go_around_phase(&s, &ph), DOCK_E_STATE);
    }
}
END_TEST

START_TEST(bad_states)
{
    const dock_method_t m = method_of(_i);
    dock_go_around_params_t p;
    dock_go_around_state_t s;
    dock_go_around_state_t s0;
    dock_law_params_t lp;
    dock_law_state_t ls;
    dock_law_state_t ls0;
    dock_output_t out;
    const dock_input_t in = core_input(-40.0f, 1.0f, 0.2f, 0.0f, 0.0f, 1.0f);
    int k;
    /* never initialised: zeros, 0xA5; then corrupted fields of an initialised state */
    for (k = 0; k < 6; ++k) {
        setup(m, &s, &p, &ls, &lp);
        if (k == 0) {
            memset(&s, 0, sizeof s);
        } else if (k == 1) {
            memset(&s, 0xA5, sizeof s);
        } else if (k == 2) {
            s.phase = 5; /* past DOCK_GO_AROUND_OUTBOUND */
        } else if (k == 3) {
            s.attempts = 0u;
        } else if (k == 4) {
            s.attempts = 10u;
        } else {
            s.ilos.y_int_m = NAN;
        }
        s0 = s;
        ls0 = ls;
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_E_STATE);
        check_safe(&out, 0.2f, DOCK_MODE_UNINIT);
        ck_assert(memcmp(&s, &s0, sizeof s) == 0);
        ck_assert(memcmp(&ls, &ls0, sizeof ls) == 0);
    }
    /* the law's state of another method, an unknown method, bad law params */
    setup(m, &s, &p, &ls, &lp);
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_OK);
    s0 = s;
    ls0 = ls;
    {
        dock_law_params_t other;
        const dock_method_t o = (m == DOCK_METHOD_PGCC) ? DOCK_METHOD_PURE_PURSUIT : DOCK_METHOD_PGCC;
        ck_assert_int_eq(dock_law_default_params(o, 0.1f, &other), DOCK_OK);
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &other, &in, &out), DOCK_E_STATE);
        check_safe(&out, s0.core.last_heading_ref_rad, s0.core.mode);
        other = lp;
        other.method = (dock_method_t)0;
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &other, &in, &out), DOCK_E_UNKNOWN_METHOD);
        other.method = (dock_method_t)(DOCK_METHOD_LAST + 1);
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &other, &in, &out), DOCK_E_UNKNOWN_METHOD);
        other = lp;
        other.u.pure_pursuit.dt_s = NAN; /* row 0 of every law (dt_s first: the union's first float) */
        ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &other, &in, &out), DOCK_E_PARAM_NONFINITE);
        check_safe(&out, s0.core.last_heading_ref_rad, s0.core.mode);
    }
    ck_assert(memcmp(&s, &s0, sizeof s) == 0);
    ck_assert(memcmp(&ls, &ls0, sizeof ls) == 0);
    /* the law's own state refused by the law (marker cleared): the law's status, the
     * supervisor's safe output, both states untouched */
    ls.u.core.init_marker = 0u;
    ls0 = ls;
    ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), DOCK_E_STATE);
    check_safe(&out, s0.core.last_heading_ref_rad, s0.core.mode);
    ck_assert(memcmp(&s, &s0, sizeof s) == 0);
    ck_assert(memcmp(&ls, &ls0, sizeof ls) == 0);
}
END_TEST

/* Brings a fresh supervised law m into phase `want` by hand-fed steps (as phases_by_hand). */
static void drive_to(dock_method_t m, int32_t want, dock_go_around_state_t *s, dock_go_around_params_t *p,
                     dock_law_state_t *ls, dock_law_params_t *lp, dock_input_t *last)
{
    dock_output_t out;
    int32_t phase = -1;
    setup(m, s, p, ls, lp);
    *last = core_input(-40.0f, 1.0f, 0.2f, 0.0f, 0.0f, 1.0f);
    ck_assert_int_eq(dock_go_around_step(s, p, ls, lp, last, &out), DOCK_OK);
    if (want == DOCK_GO_AROUND_COMMITTED) {
        *last = core_input(-6.2f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);
        ck_assert_int_eq(dock_go_around_step(s, p, ls, lp, last, &out), DOCK_OK);
    } else if (want != DOCK_GO_AROUND_APPROACH) {
        *last = core_input(-6.2f, 0.0f, 0.3f, 0.0f, 0.0f, 1.0f); /* refused: STOP */
        ck_assert_int_eq(dock_go_around_step(s, p, ls, lp, last, &out), DOCK_OK);
        if (want != DOCK_GO_AROUND_STOP) {
            *last = core_input(-6.0f, 0.5f, 0.3f, 0.0f, 0.0f, 1.0f); /* stopped: TURN next */
            last->vel_x_mps = 0.0f;
            last->vel_y_mps = 0.0f;
            ck_assert_int_eq(dock_go_around_step(s, p, ls, lp, last, &out), DOCK_OK);
            ck_assert_int_eq(dock_go_around_step(s, p, ls, lp, last, &out), DOCK_OK); /* TURN */
        }
        if (want == DOCK_GO_AROUND_OUTBOUND) {
            last->heading_rad = 3.0f; /* pointing out: OUTBOUND */
            ck_assert_int_eq(dock_go_around_step(s, p, ls, lp, last, &out), DOCK_OK);
        }
    }
    ck_assert_int_eq(dock_go_around_phase(s, &phase), DOCK_OK);
    ck_assert_int_eq(phase, want);
}

START_TEST(bad_input)
{
    const dock_method_t m = method_of(_i);
    int32_t want;
    int checked = 0;
    for (want = DOCK_GO_AROUND_APPROACH; want <= DOCK_GO_AROUND_OUTBOUND; ++want) {
        int f;
        for (f = 0; f < CORE_N_INPUT_FIELDS; ++f) {
            const float probes[] = {NAN, INFINITY, -INFINITY, CORE_INPUT_FIELDS[f].out_of_range};
            const dock_status_t expect[] = {DOCK_E_INPUT_NONFINITE, DOCK_E_INPUT_NONFINITE, DOCK_E_INPUT_NONFINITE,
                                            DOCK_E_INPUT_RANGE};
            int k;
            for (k = 0; k < 4; ++k) {
                dock_go_around_params_t p;
                dock_go_around_state_t s;
                dock_go_around_state_t s0;
                dock_law_params_t lp;
                dock_law_state_t ls;
                dock_law_state_t ls0;
                dock_input_t in;
                dock_output_t out;
                if (isnan(probes[k]) && (k == 3)) {
                    continue; /* the heading has no range */
                }
                drive_to(m, want, &s, &p, &ls, &lp, &in);
                s0 = s;
                ls0 = ls;
                *core_input_field(&in, f) = probes[k];
                ck_assert_int_eq(dock_go_around_step(&s, &p, &ls, &lp, &in, &out), expect[k]);
                check_safe(&out, s0.core.last_heading_ref_rad, s0.core.mode);
                ck_assert_msg(memcmp(&s, &s0, sizeof s) == 0, "%s: state changed (%s)", name_of(m),
                              CORE_INPUT_FIELDS[f].name);
                ck_assert(memcmp(&ls, &ls0, sizeof ls) == 0);
                ++checked;
            }
        }
    }
    ck_assert_int_eq(checked, 5 * (CORE_N_INPUT_FIELDS * 4 - 1));
}
END_TEST

START_TEST(reset_is_fresh_init)
{
    const dock_method_t m = method_of(_i);
    dock_go_around_params_t p;
    dock_go_around_state_t s;
    dock_go_around_state_t fresh;
    dock_law_params_t lp;
    dock_law_state_t ls;
    dock_input_t in;
    drive_to(m, DOCK_GO_AROUND_OUTBOUND, &s, &p, &ls, &lp, &in);
    memset(&fresh, 0xA5, sizeof fresh);
    ck_assert_int_eq(dock_go_around_init(&fresh, &p), DOCK_OK);
    ck_assert_int_eq(dock_go_around_reset(&s), DOCK_OK);
    ck_assert(memcmp(&s, &fresh, sizeof s) == 0);
    ck_assert_int_eq(s.phase, DOCK_GO_AROUND_APPROACH);
    ck_assert_uint_eq(s.attempts, 1u);
    ck_assert_int_eq(s.core.mode, DOCK_MODE_UNINIT);
}
END_TEST

static Suite *go_around_suite(void)
{
    Suite *s = suite_create("go_around");
    TCase *tc = tcase_create("params");
    tcase_add_test(tc, defaults);
    tcase_add_test(tc, bad_rows);
    tcase_add_test(tc, rules);
    tcase_add_test(tc, docs_rows);
    suite_add_tcase(s, tc);
    tc = tcase_create("predictor");
    tcase_add_loop_test(tc, predict_values, 0, (int)(sizeof PREDICT_CASES / sizeof PREDICT_CASES[0]));
    tcase_add_test(tc, predict_errors);
    tcase_add_test(tc, gate_accepts_and_refuses);
    suite_add_tcase(s, tc);
    tc = tcase_create("phases");
    tcase_add_test(tc, phases_by_hand);
    suite_add_tcase(s, tc);
    tc = tcase_create("attempts");
    tcase_add_loop_test(tc, attempt_bound, 0, N_LAWS);
    suite_add_tcase(s, tc);
    tc = tcase_create("pass_through");
    tcase_add_loop_test(tc, pass_through, 0, N_LAWS);
    suite_add_tcase(s, tc);
    tc = tcase_create("contract");
    tcase_add_loop_test(tc, nulls, 0, N_LAWS);
    tcase_add_loop_test(tc, bad_states, 0, N_LAWS);
    tcase_add_loop_test(tc, bad_input, 0, N_LAWS);
    tcase_add_loop_test(tc, reset_is_fresh_init, 0, N_LAWS);
    suite_add_tcase(s, tc);
    return s;
}

int main(void)
{
    SRunner *sr = srunner_create(go_around_suite());
    int failed;
    srunner_run_all(sr, CK_NORMAL);
    failed = srunner_ntests_failed(sr);
    srunner_free(sr);
    return (failed == 0) ? EXIT_SUCCESS : EXIT_FAILURE;
}
