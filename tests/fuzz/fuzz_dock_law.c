/**
 * libFuzzer target over every guidance law's step, through the dispatcher (libdock/dock_law.h).
 *
 * The fuzz input is decoded as:
 *   byte 0      method: LIBDOCK_FUZZ_METHOD (a method name or id, read once at start) forces it;
 *               otherwise byte 0 % 9 (0 and 8 are invalid ids, to exercise the dispatcher);
 *   byte 1      parameter mode (% 4): 0 defaults; 1 defaults with 1-4 float slots replaced by
 *               fuzzed values; 2 defaults with every float slot scaled by one fuzzed factor;
 *               3 the whole parameter struct from raw input bytes;
 *   byte 2      time step: one of 8 steps in (0, 10] s, or a fuzzed value;
 *   then ops    (% 16) 0 reset, 1 re-init, 2-15 a step whose 9 input fields are each a realistic
 *               value, a special value (NaN, +-Inf, +-0, FLT_MAX, denormals, huge, limits) or raw
 *               bits.
 * Aborts (a libFuzzer crash) when, after any step:
 *   - the status is not one of the dock_status_t values;
 *   - an output is NaN or Inf, or the heading reference is outside [-pi, pi];
 *   - the output mode is not a dock_mode_t value;
 *   - an error status comes without DOCK_FLAG_INPUT_INVALID, or changes any byte of the state.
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
    NAN, -NAN, INFINITY, -INFINITY, 0.0f, -0.0f, FLT_MAX, -FLT_MAX, FLT_MIN, -FLT_MIN,
    1.0e-45f, -1.0e-45f, 1.0e30f, -1.0e30f, 1.0e5f, -1.0e5f, 100000.01f, -100000.01f, 50.0f, 50.0001f,
    -50.0001f, 3.14159265f, -3.14159265f, 6.2831853f, 1.0e-7f, -1.0e-7f, 1.0f, -1.0f, 0.3f, -0.3f,
    1.0e10f, 10.0f, 10.0001f, 0.7f, -0.7f, 1.54f};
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

static size_t law_params_size(dock_method_t m)
{
    size_t n = sizeof(((dock_law_params_t *)0)->u);
    switch (m) {
    case DOCK_METHOD_PURE_PURSUIT: n = sizeof(dock_pure_pursuit_params_t); break;
    case DOCK_METHOD_PGCC: n = sizeof(dock_pgcc_params_t); break;
    case DOCK_METHOD_CROSS_TRACK: n = sizeof(dock_cross_track_params_t); break;
    case DOCK_METHOD_FUZZY: n = sizeof(dock_fuzzy_params_t); break;
    case DOCK_METHOD_TOUCHDOWN: n = sizeof(dock_touchdown_params_t); break;
    case DOCK_METHOD_SIDESLIP: n = sizeof(dock_sideslip_params_t); break;
    case DOCK_METHOD_SLIDING_PATH: n = sizeof(dock_sliding_path_params_t); break;
    default: break;
    }
    return n;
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
           ((mode > DOCK_MODE_FUZZY_SECTION_BASE) && (mode <= DOCK_MODE_FUZZY_SECTION_BASE + 15));
}

static void fail(const char *what, int method, int step, dock_status_t st, const dock_input_t *in,
                 const dock_output_t *out)
{
    fprintf(stderr,
            "fuzz_dock_law: %s (method %d, step %d, status %d)\n"
            "  input  x %.9g y %.9g psi %.9g vel (%.9g, %.9g) r %.9g current (%.9g, %.9g) u_dock %.9g\n"
            "  output heading_ref %.9g surge_ref %.9g mode %d flags 0x%x\n",
            what, method, step, (int)st, (double)in->x_m, (double)in->y_m, (double)in->heading_rad,
            (double)in->vel_x_mps, (double)in->vel_y_mps, (double)in->yaw_rate_radps,
            (double)in->current_x_mps, (double)in->current_y_mps, (double)in->dock_speed_mps,
            (double)out->heading_ref_rad, (double)out->surge_ref_mps, (int)out->mode, (unsigned)out->flags);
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
                fprintf(stderr, "fuzz_dock_law: LIBDOCK_FUZZ_METHOD=%s is not a method name or id 1..7\n", env);
                exit(2);
            }
            g_forced_method = (int)v;
        }
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const float k_steps[8] = {0.01f, 0.02f, 0.05f, 0.1f, 0.2f, 0.5f, 1.0f, 10.0f};
    reader_t r = {data, size, 0u};
    dock_law_params_t params;
    dock_law_state_t state;
    int method;
    uint8_t pmode;
    uint8_t dt_sel;
    float dt_s;
    int n_ops = 0;
    uint8_t b0 = rd_u8(&r);

    method = (g_forced_method != 0) ? g_forced_method : (int)(b0 % 9u);
    pmode = (uint8_t)(rd_u8(&r) % 4u);
    dt_sel = rd_u8(&r);
    dt_s = (dt_sel < 200u) ? k_steps[dt_sel % 8u] : rd_value(&r, 1.0f, 2.0f);

    memset(&params, 0, sizeof params);
    memset(&state, 0, sizeof state);
    if (dock_law_default_params((dock_method_t)method, dt_s, &params) != DOCK_OK) {
        /* Unknown method or bad step: build the params by hand so the step path still runs. */
        (void)dock_law_default_params((dock_method_t)(((method + 6) % 7) + 1), 0.1f, &params);
        params.method = (dock_method_t)method;
    }
    if (pmode != 0u) {
        size_t nbytes = law_params_size(params.method);
        size_t nfloat = nbytes / sizeof(float);
        unsigned char *raw = (unsigned char *)&params.u;
        if ((pmode == 1u) && (nfloat > 0u)) {
            int n = 1 + (int)(rd_u8(&r) % 4u);
            int i;
            for (i = 0; i < n; i++) {
                size_t slot = (size_t)rd_u8(&r) % nfloat;
                float v = rd_value(&r, 1.0f, 20.0f);
                memcpy(raw + slot * sizeof(float), &v, sizeof v);
            }
        } else if ((pmode == 2u) && (nfloat > 0u)) {
            float k = rd_value(&r, 1.0f, 10.0f);
            size_t i;
            for (i = 0; i < nfloat; i++) {
                float v;
                memcpy(&v, raw + i * sizeof(float), sizeof v);
                v *= k;
                memcpy(raw + i * sizeof(float), &v, sizeof v);
            }
        } else {
            size_t i;
            for (i = 0; i < nbytes; i++) {
                raw[i] = rd_u8(&r);
            }
        }
    }
    (void)dock_law_init(&state, &params);

    while ((r.pos < r.size) && (n_ops < 2000)) {
        uint8_t op = (uint8_t)(rd_u8(&r) % 16u);
        n_ops++;
        if (op == 0u) {
            dock_status_t st = dock_law_reset(&state);
            if (!status_known(st)) {
                dock_input_t z;
                dock_output_t o;
                memset(&z, 0, sizeof z);
                memset(&o, 0, sizeof o);
                fail("reset returned a status outside dock_status_t", method, n_ops, st, &z, &o);
            }
        } else if (op == 1u) {
            (void)dock_law_init(&state, &params);
        } else {
            dock_input_t in = rd_input(&r);
            dock_output_t out;
            dock_law_state_t before;
            dock_status_t st;
            memcpy(&before, &state, sizeof state);
            memset(&out, 0x7f, sizeof out); /* garbage: the step must write every field */
            st = dock_law_step(&state, &params, &in, &out);
            if (!status_known(st)) {
                fail("status outside dock_status_t", method, n_ops, st, &in, &out);
            }
            if (!isfinite(out.heading_ref_rad) || !isfinite(out.surge_ref_mps)) {
                fail("non-finite output", method, n_ops, st, &in, &out);
            }
            if (fabsf(out.heading_ref_rad) > DOCK_PI_F) {
                fail("heading reference outside [-pi, pi]", method, n_ops, st, &in, &out);
            }
            if (!mode_known(out.mode)) {
                fail("output mode is not a dock_mode_t", method, n_ops, st, &in, &out);
            }
            if (st != DOCK_OK) {
                if ((out.flags & DOCK_FLAG_INPUT_INVALID) == 0u) {
                    fail("error status without DOCK_FLAG_INPUT_INVALID", method, n_ops, st, &in, &out);
                }
                if (memcmp(&before, &state, sizeof state) != 0) {
                    fail("error status but the state changed", method, n_ops, st, &in, &out);
                }
            }
        }
    }
    return 0;
}
