/**
 * libFuzzer target over every guidance law's step, through the dispatcher (libdock/dock_law.h),
 * and over the go-around supervisor (libdock/go_around.h) wrapping the same law.
 *
 * The fuzz input is decoded as:
 *   byte 0      method: LIBDOCK_FUZZ_METHOD (a method name or id, read once at start) forces it;
 *               otherwise byte 0 % (DOCK_METHOD_COUNT + 2) (0 and DOCK_METHOD_COUNT + 1 are invalid
 *               ids, to exercise the dispatcher);
 *   byte 1      parameter mode (% 4), on the law's parameter table (dock_params.h): 0 defaults;
 *               1 defaults with 1-4 rows replaced by fuzzed values (written past the row check);
 *               2 defaults with every row scaled by one fuzzed factor; 3 the whole parameter
 *               struct (its size from the table of the laws) from raw input bytes;
 *   byte 2      time step: one of 8 steps in (0, 10] s, or a fuzzed value;
 *   then ops    (% 16) 0 reset, 1 re-init, 2 dock_law_param_set of a fuzzed row and value,
 *               3-12 a step whose 9 input fields are each a realistic value, a special value
 *               (NaN, +-Inf, +-0, FLT_MAX, denormals, huge, limits) or raw bits;
 *               the supervisor (its params start at the defaults, its state initialised with them):
 *               13 a fuzzed value written into a fuzzed row of its params (past the row check),
 *               14 its re-init, 15 a supervised step (dock_go_around_step on the law's state and
 *               params) with a fuzzed input as in 3-12.
 * Aborts (a libFuzzer crash) when, after any step (the law's or the supervised one):
 *   - the status is not one of the dock_status_t values;
 *   - an output is NaN or Inf, or the heading reference is outside [-pi, pi];
 *   - the output mode is not a dock_mode_t value;
 *   - an error status comes without DOCK_FLAG_INPUT_INVALID, or changes any byte of the state
 *     (a supervised step: the supervisor's state, and the law's but where go_around.h allows it,
 *     a step begun in OUTBOUND that reset the law at the stand-off point);
 *   - a supervised step that drives itself (DOCK_FLAG_GO_AROUND) asks for astern surge;
 * or after a param_set: it wrote the params while returning an error, or dock_law_validate and
 * dock_law_param_check disagree, or the row they name is not a row of the table; or after a
 * supervisor row write: dock_go_around_validate and dock_go_around_param_check disagree, or the
 * row named is not a row of the supervisor's table.
 * ASan and UBSan (-fno-sanitize-recover) turn memory errors and undefined behaviour into crashes.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "libdock/dock_angle.h"
#include "libdock/dock_law.h"
#include "libdock/dock_params.h"
#include "libdock/go_around.h"

int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int g_forced_method = 0; /* 0: taken from the input */

typedef struct {
    const uint8_t *data;
    size_t size;
    size_t pos;
} reader_t;

static uint8_t rd_u8(reader_t *r)
{
    uint8_t v = 0u;
    if (r->pos < r->size) {
        v = r->data[r->pos];
        r->pos++;
    }
    return v;
}

static uint32_t rd_u32(reader_t *r)
{
    uint32_t v = 0u;
    int i;
    for (i = 0; i < 4; i++) {
        v = (v << 8) | (uint32_t)rd_u8(r);
    }
    return v;
}

static float rd_raw_float(reader_t *r)
{
    uint32_t bits = rd_u32(r);
    float f;
    memcpy(&f, &bits, sizeof f);
    return f;
}

static const float k_special[] = {
    NAN,      -NAN,     INFINITY,  -INFINITY,   0.0f,         -0.0f,      FLT_MAX, -FLT_MAX,   FLT_MIN,
    -FLT_MIN, 1.0e-45f, -1.0e-45f, 1.0e30f,     -1.0e30f,     1.0e5f,     -1.0e5f, 100000.01f, -100000.01f,
    50.0f,    50.0001f, -50.0001f, 3.14159265f, -3.14159265f, 6.2831853f, 1.0e-7f, -1.0e-7f,   1.0f,
    -1.0f,    0.3f,     -0.3f,     1.0e10f,     10.0f,        10.0001f,   0.7f,    -0.7f,      1.54f};
#define N_SPECIAL (sizeof k_special / sizeof k_special[0])

/* A value: realistic (centre + half_range * int16 / 32768), special, or raw bits. */
static float rd_value(reader_t *r, float centre, float half_range)
{
    uint8_t sel = rd_u8(r);
    float v;
    if (sel < 112u) {
        int16_t q = (int16_t)(uint16_t)(((uint16_t)rd_u8(r) << 8) | (uint16_t)rd_u8(r));
        v = centre + half_range * ((float)q / 32768.0f);
    } else if (sel < 176u) {
        v = k_special[(size_t)rd_u8(r) % N_SPECIAL];
    } else {
        v = rd_raw_float(r);
    }
    return v;
}

static dock_input_t rd_input(reader_t *r)
{
    dock_input_t in;
    in.x_m = rd_value(r, -150.0f, 200.0f);
    in.y_m = rd_value(r, 0.0f, 30.0f);
    in.heading_rad = rd_value(r, 0.0f, 4.0f);
    in.vel_x_mps = rd_value(r, 0.5f, 1.5f);
    in.vel_y_mps = rd_value(r, 0.0f, 1.0f);
    in.yaw_rate_radps = rd_value(r, 0.0f, 0.6f);
    in.current_x_mps = rd_value(r, 0.0f, 0.6f);
    in.current_y_mps = rd_value(r, 0.0f, 0.6f);
    in.dock_speed_mps = rd_value(r, 0.7f, 0.8f);
    return in;
}

/* sizeof each law's params struct, indexed by method id (generated from the table of the laws). */
#define FUZZ_PARAMS_SIZE_(id, tag, prefix, name) sizeof(dock_##prefix##_params_t),
static const size_t k_params_size[DOCK_METHOD_COUNT + 1] = {0u, DOCK_LAWS(FUZZ_PARAMS_SIZE_)};

/* The float of one row of the law's table in params, or NULL for a CHOICE row. */
static float *row_float(dock_law_params_t *params, const dock_param_desc_t *row)
{
    return (row->kind == DOCK_PARAM_REAL) ? (float *)(void *)((unsigned char *)&params->u + row->offset) : NULL;
}

static int status_known(dock_status_t st)
{
    return ((int)st <= 0) && ((int)st >= (int)DOCK_E_UNKNOWN_METHOD);
}

static int mode_known(int32_t mode)
{
    return (mode == DOCK_MODE_UNINIT) || (mode == DOCK_MODE_PURSUIT) || (mode == DOCK_MODE_CROSS_TRACK) ||
           (mode == DOCK_MODE_TD_CROSS_TRACK) || (mode == DOCK_MODE_TD_FINAL_ALIGN) ||
           ((mode >= DOCK_MODE_SS_CROSS_TRACK) && (mode <= DOCK_MODE_SS_FINAL)) ||
           ((mode >= DOCK_MODE_SP_APPROACH) && (mode <= DOCK_MODE_SP_SLIDE_SRG)) ||
           ((mode > DOCK_MODE_FUZZY_SECTION_BASE) && (mode <= DOCK_MODE_FUZZY_SECTION_BASE + 15)) ||
           (mode == DOCK_MODE_AE_APPROACH) || (mode == DOCK_MODE_AE_INSIDE) ||
           ((mode >= DOCK_MODE_GA_STOP) && (mode <= DOCK_MODE_GA_OUTBOUND));
}

static void fail(const char *what, int method, int step, dock_status_t st, const dock_input_t *in,
                 const dock_output_t *out)
{
    fprintf(stderr,
            "fuzz_dock_law: %s (method %d, step %d, status %d)\n"
            "  input  x %.9g y %.9g psi %.9g vel (%.9g, %.9g) r %.9g current (%.9g, %.9g) u_dock %.9g\n"
            "  output heading_ref %.9g surge_ref %.9g mode %d flags 0x%x\n",
            what, method, step, (int)st, (double)in->x_m, (double)in->y_m, (double)in->heading_rad,
            (double)in->vel_x_mps, (double)in->vel_y_mps, (double)in->yaw_rate_radps, (double)in->current_x_mps,
            (double)in->current_y_mps, (double)in->dock_speed_mps, (double)out->heading_ref_rad,
            (double)out->surge_ref_mps, (int)out->mode, (unsigned)out->flags);
    abort();
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    const char *env = getenv("LIBDOCK_FUZZ_METHOD");
    (void)argc;
    (void)argv;
    if ((env != NULL) && (env[0] != '\0')) {
        dock_method_t m;
        if (dock_method_from_name(env, &m) == DOCK_OK) {
            g_forced_method = (int)m;
        } else {
            char *end = NULL;
            long v = strtol(env, &end, 10);
            if ((end == NULL) || (*end != '\0') || (v < DOCK_METHOD_FIRST) || (v > DOCK_METHOD_LAST)) {
                fprintf(stderr, "fuzz_dock_law: LIBDOCK_FUZZ_METHOD=%s is not a method name or id %d..%d\n", env,
                        DOCK_METHOD_FIRST, DOCK_METHOD_LAST);
                exit(2);
            }
            g_forced_method = (int)v;
        }
    }
    return 0;
}

/* The params of the run: the method's defaults (or, for an invalid id or step, another law's
 * defaults carrying the invalid id), then changed as parameter mode pmode says. */
static void fuzz_params(reader_t *r, int method, uint8_t pmode, float dt_s, dock_law_params_t *params)
{
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    int has_table;
    memset(params, 0, sizeof *params);
    if (dock_law_default_params((dock_method_t)method, dt_s, params) != DOCK_OK) {
        (void)dock_law_default_params((dock_method_t)(((method + 6) % 7) + 1), 0.1f, params);
        params->method = (dock_method_t)method;
    }
    /* the table of the method the params carry (an invalid id has none: raw bytes only) */
    has_table = (dock_law_param_table(params->method, &rows, &count) == DOCK_OK);
    if ((pmode == 1u) && has_table) {
        int n = 1 + (int)(rd_u8(r) % 4u);
        int i;
        for (i = 0; i < n; i++) {
            float *f = row_float(params, &rows[(size_t)rd_u8(r) % count]);
            float v = rd_value(r, 1.0f, 20.0f);
            if (f != NULL) {
                *f = v;
            }
        }
    } else if ((pmode == 2u) && has_table) {
        float k = rd_value(r, 1.0f, 10.0f);
        uint32_t i;
        for (i = 0u; i < count; i++) {
            float *f = row_float(params, &rows[i]);
            if (f != NULL) {
                *f *= k;
            }
        }
    } else if (pmode != 0u) { /* 3, or 1-2 for an invalid id: raw bytes */
        const int m = (int)params->method;
        const size_t nbytes =
            ((m >= DOCK_METHOD_FIRST) && (m <= DOCK_METHOD_LAST)) ? k_params_size[m] : sizeof params->u;
        unsigned char *raw = (unsigned char *)&params->u;
        size_t i;
        for (i = 0; i < nbytes; i++) {
            raw[i] = rd_u8(r);
        }
    } else {
        /* defaults */
    }
}

/* op 2: dock_law_param_set of a fuzzed row and value, then the checks of the file comment. */
static void op_param_set(reader_t *r, dock_law_params_t *params, int method, int n_op)
{
    const dock_law_params_t before = *params;
    const uint32_t index = (uint32_t)rd_u8(r) % 32u; /* past the longest table too */
    const float v = rd_value(r, 1.0f, 20.0f);
    const dock_status_t st = dock_law_param_set(params, index, v);
    int32_t bad = -2;
    const dock_status_t chk = dock_law_param_check(params, &bad);
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    dock_input_t z;
    dock_output_t o;
    memset(&z, 0, sizeof z);
    memset(&o, 0, sizeof o);
    if (!status_known(st) || !status_known(chk)) {
        fail("param_set / param_check returned a status outside dock_status_t", method, n_op, st, &z, &o);
    }
    if ((st != DOCK_OK) && (memcmp(&before, params, sizeof before) != 0)) {
        fail("param_set wrote the params on an error", method, n_op, st, &z, &o);
    }
    if (dock_law_validate(params) != chk) {
        fail("dock_law_validate and dock_law_param_check disagree", method, n_op, chk, &z, &o);
    }
    if ((bad >= 0) && ((dock_law_param_table(params->method, &rows, &count) != DOCK_OK) || ((uint32_t)bad >= count) ||
                       (chk == DOCK_OK))) {
        fail("param_check named a row outside the table (or on success)", method, n_op, chk, &z, &o);
    }
    if ((bad < -1) || ((chk == DOCK_E_PARAM_NONFINITE) && (bad < 0))) {
        fail("param_check gave no row for a non-finite parameter", method, n_op, chk, &z, &o);
    }
}

/* The checks of every step's output and status (file comment). */
static void check_step(int method, int n_op, dock_status_t st, const dock_input_t *in, const dock_output_t *out)
{
    if (!status_known(st)) {
        fail("status outside dock_status_t", method, n_op, st, in, out);
    }
    if (!isfinite(out->heading_ref_rad) || !isfinite(out->surge_ref_mps)) {
        fail("non-finite output", method, n_op, st, in, out);
    }
    if (fabsf(out->heading_ref_rad) > DOCK_PI_F) {
        fail("heading reference outside [-pi, pi]", method, n_op, st, in, out);
    }
    if (!mode_known(out->mode)) {
        fail("output mode is not a dock_mode_t", method, n_op, st, in, out);
    }
    if ((st != DOCK_OK) && ((out->flags & DOCK_FLAG_INPUT_INVALID) == 0u)) {
        fail("error status without DOCK_FLAG_INPUT_INVALID", method, n_op, st, in, out);
    }
}

/* ops 3-12: one step with a fuzzed input, then the checks of the file comment. */
static void op_step(reader_t *r, dock_law_state_t *state, const dock_law_params_t *params, int method, int n_op)
{
    dock_input_t in = rd_input(r);
    dock_output_t out;
    dock_law_state_t before;
    dock_status_t st;
    memcpy(&before, state, sizeof before);
    memset(&out, 0x7f, sizeof out); /* garbage: the step must write every field */
    st = dock_law_step(state, params, &in, &out);
    check_step(method, n_op, st, &in, &out);
    if ((st != DOCK_OK) && (memcmp(&before, state, sizeof before) != 0)) {
        fail("error status but the state changed", method, n_op, st, &in, &out);
    }
}

/* The supervisor of a run: its params, its state. */
typedef struct {
    dock_go_around_params_t params;
    dock_go_around_state_t state;
} fuzz_supervisor_t;

/* op 13: a fuzzed value into a fuzzed row of the supervisor's params (every row a float), then the
 * checks of the file comment. */
static void op_supervisor_row(reader_t *r, fuzz_supervisor_t *sup, int method, int n_op)
{
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    int32_t bad = -2;
    dock_status_t chk;
    dock_input_t z;
    dock_output_t o;
    memset(&z, 0, sizeof z);
    memset(&o, 0, sizeof o);
    if ((dock_go_around_param_table(&rows, &count) != DOCK_OK) || (count == 0u)) {
        fail("the supervisor has no parameter table", method, n_op, DOCK_E_NULL, &z, &o);
    } else {
        const dock_param_desc_t *row = &rows[(size_t)rd_u8(r) % count];
        const float v = rd_value(r, row->default_value, 10.0f);
        memcpy((unsigned char *)&sup->params + row->offset, &v, sizeof v);
        chk = dock_go_around_param_check(&sup->params, &bad);
        if (!status_known(chk) || (dock_go_around_validate(&sup->params) != chk)) {
            fail("dock_go_around_validate and dock_go_around_param_check disagree", method, n_op, chk, &z, &o);
        }
        if ((bad < -1) || ((bad >= 0) && (((uint32_t)bad >= count) || (chk == DOCK_OK)))) {
            fail("dock_go_around_param_check named a row outside its table (or on success)", method, n_op, chk, &z, &o);
        }
    }
}

/* op 15: one supervised step with a fuzzed input, then the checks of the file comment. */
static void op_supervised_step(reader_t *r, fuzz_supervisor_t *sup, dock_law_state_t *law_state,
                               const dock_law_params_t *params, int method, int n_op)
{
    dock_input_t in = rd_input(r);
    dock_output_t out;
    dock_go_around_state_t sup_before;
    dock_law_state_t law_before;
    dock_status_t st;
    memcpy(&sup_before, &sup->state, sizeof sup_before);
    memcpy(&law_before, law_state, sizeof law_before);
    memset(&out, 0x7f, sizeof out);
    st = dock_go_around_step(&sup->state, &sup->params, law_state, params, &in, &out);
    check_step(method, n_op, st, &in, &out);
    if ((st != DOCK_OK) && (memcmp(&sup_before, &sup->state, sizeof sup_before) != 0)) {
        fail("supervised step: error status but the supervisor's state changed", method, n_op, st, &in, &out);
    }
    if ((st != DOCK_OK) && (sup_before.phase != (int32_t)DOCK_GO_AROUND_OUTBOUND) &&
        (memcmp(&law_before, law_state, sizeof law_before) != 0)) {
        fail("supervised step: error status but the law's state changed", method, n_op, st, &in, &out);
    }
    if ((st == DOCK_OK) && ((out.flags & DOCK_FLAG_GO_AROUND) != 0u) && !(out.surge_ref_mps >= 0.0f)) {
        fail("supervised step: astern surge while the supervisor drives", method, n_op, st, &in, &out);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const float k_steps[8] = {0.01f, 0.02f, 0.05f, 0.1f, 0.2f, 0.5f, 1.0f, 10.0f};
    reader_t r = {data, size, 0u};
    dock_law_params_t params;
    dock_law_state_t state;
    fuzz_supervisor_t sup;
    int n_ops = 0;
    const uint8_t b0 = rd_u8(&r);
    const int method = (g_forced_method != 0) ? g_forced_method : (int)(b0 % (uint8_t)(DOCK_METHOD_COUNT + 2));
    const uint8_t pmode = (uint8_t)(rd_u8(&r) % 4u);
    const uint8_t dt_sel = rd_u8(&r);
    const float dt_s = (dt_sel < 200u) ? k_steps[dt_sel % 8u] : rd_value(&r, 1.0f, 2.0f);
    fuzz_params(&r, method, pmode, dt_s, &params);
    memset(&state, 0, sizeof state);
    (void)dock_law_init(&state, &params);
    (void)dock_go_around_default_params(&sup.params);
    memset(&sup.state, 0, sizeof sup.state);
    (void)dock_go_around_init(&sup.state, &sup.params);
    while ((r.pos < r.size) && (n_ops < 2000)) {
        const uint8_t op = (uint8_t)(rd_u8(&r) % 16u);
        n_ops++;
        if (op == 0u) {
            const dock_status_t st = dock_law_reset(&state);
            if (!status_known(st)) {
                dock_input_t z;
                dock_output_t o;
                memset(&z, 0, sizeof z);
                memset(&o, 0, sizeof o);
                fail("reset returned a status outside dock_status_t", method, n_ops, st, &z, &o);
            }
        } else if (op == 1u) {
            (void)dock_law_init(&state, &params);
        } else if (op == 2u) {
            op_param_set(&r, &params, method, n_ops);
        } else if (op == 13u) {
            op_supervisor_row(&r, &sup, method, n_ops);
        } else if (op == 14u) {
            (void)dock_go_around_init(&sup.state, &sup.params);
        } else if (op == 15u) {
            op_supervised_step(&r, &sup, &state, &params, method, n_ops);
        } else {
            op_step(&r, &state, &params, method, n_ops);
        }
    }
    return 0;
}
