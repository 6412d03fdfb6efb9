/**
 * @file pid_test_util.h
 * @brief Helpers shared by the Check suites of dock_pid (test_pid.c, test_pid_limits.c): the two
 *        variants (dock_pid_step, dock_pid_step_rate), the tables whose rows run for one variant or
 *        both, and the parameter struct by its gains. Header-only, test code only.
 */
#ifndef LIBDOCK_TESTS_PID_TEST_UTIL_H
#define LIBDOCK_TESTS_PID_TEST_UTIL_H

#include <check.h>
#include <stddef.h>
#include <stdint.h>

#include "libdock/dock_pid.h"

/* ---- the two variants: every behaviour they share is tested on both ------------------------- */

typedef enum { PID_DIFF = 0, PID_RATE = 1, PID_N_VARIANTS = 2 } pid_variant_t;

#define RUN_DIFF (1u << PID_DIFF) /**< the case runs for dock_pid_step */
#define RUN_RATE (1u << PID_RATE) /**< the case runs for dock_pid_step_rate */
#define RUN_BOTH (RUN_DIFF | RUN_RATE)

static const char *const VARIANT_NAME[PID_N_VARIANTS] = {"dock_pid_step", "dock_pid_step_rate"};

/* One step of either variant. error_rate is read by dock_pid_step_rate only (dock_pid_step
 * differences the errors itself). */
static inline dock_status_t pid_step_v(pid_variant_t v, dock_pid_state_t *s, const dock_pid_params_t *p, float error,
                                       float error_rate, float dt_s, float *u, uint32_t *f)
{
    return (v == PID_RATE) ? dock_pid_step_rate(s, p, error, error_rate, dt_s, u, f)
                           : dock_pid_step(s, p, error, dt_s, u, f);
}

/* Tables whose rows run for one variant or both: loop index i of tcase_add_loop_test counts the
 * (row, variant) runs in order. `variants` points at row 0's mask, stride is the row size. */
static inline int pid_run_count(const unsigned *variants, size_t stride, int n_rows)
{
    int runs = 0;
    int r;
    for (r = 0; r < n_rows; ++r) {
        const unsigned m = *(const unsigned *)(const void *)((const char *)variants + ((size_t)r * stride));
        runs += (int)(m & RUN_DIFF) + (int)((m & RUN_RATE) >> PID_RATE);
    }
    return runs;
}

static inline int pid_run_pick(const unsigned *variants, size_t stride, int n_rows, int i, pid_variant_t *v)
{
    int left = i;
    int r;
    for (r = 0; r < n_rows; ++r) {
        const unsigned m = *(const unsigned *)(const void *)((const char *)variants + ((size_t)r * stride));
        int k;
        for (k = 0; k < PID_N_VARIANTS; ++k) {
            if ((m & (1u << k)) != 0u) {
                if (left == 0) {
                    *v = (pid_variant_t)k;
                    return r;
                }
                --left;
            }
        }
    }
    ck_abort_msg("loop index %d past the table", i);
    return -1;
}

#define N_ROWS(t)     ((int)(sizeof(t) / sizeof((t)[0])))
#define RUNS(t)       pid_run_count(&(t)[0].variants, sizeof((t)[0]), N_ROWS(t))
#define PICK(t, i, v) (&(t)[pid_run_pick(&(t)[0].variants, sizeof((t)[0]), N_ROWS(t), (i), (v))])

static inline dock_pid_params_t pid_params(float kp, float ki, float kd, float ilim, float olim)
{
    dock_pid_params_t p;
    p.kp = kp;
    p.ki = ki;
    p.kd = kd;
    p.integral_limit = ilim;
    p.output_limit = olim;
    p.d_filter_tau_s = 0.0f;
    return p;
}

#endif /* LIBDOCK_TESTS_PID_TEST_UTIL_H */
