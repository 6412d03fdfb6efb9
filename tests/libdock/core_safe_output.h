/**
 * @file core_safe_output.h
 * @brief The safe-output test case shared by the suites of the laws tested through a core_law_t
 *        (pure pursuit, PGCC, cross-track, touchdown): NaN / Inf / out-of-range in every input
 *        field at chosen steps of a valid sequence (core_check_bad_field), a bad first step, NULL
 *        arguments and extreme inputs. Header-only, test code only; it defines Check tests, so
 *        include it in one suite file, after core_test_util.h.
 */
#ifndef LIBDOCK_TESTS_CORE_SAFE_OUTPUT_H
#define LIBDOCK_TESTS_CORE_SAFE_OUTPUT_H

#include <check.h>

#include "core_test_util.h"

#define CORE_SAFE_MAX_STEPS 16 /* core_check_bad_step's limit on the sequence length */
#define CORE_SAFE_MAX_AT 4

/** What a suite supplies: its law, its valid sequence and where the bad inputs go. */
typedef struct {
    core_law_t (*law)(void);             /**< the law under test (sets the suite's parameters) */
    void (*sequence)(dock_input_t *seq); /**< fills seq[0 .. n) with valid inputs */
    int n;                               /**< length of the sequence, 1 .. CORE_SAFE_MAX_STEPS */
    int at[CORE_SAFE_MAX_AT];            /**< steps (1 .. n) at which each bad input replaces the
                                              valid one */
    int n_at;
} core_safe_output_t;

/* Set once by core_add_safe_output_tests, before the runner forks the tests. */
static core_safe_output_t g_core_safe;

START_TEST(bad_field)
{
    const core_law_t l = g_core_safe.law();
    dock_input_t seq[CORE_SAFE_MAX_STEPS];
    int k;
    ck_assert(g_core_safe.n >= 1 && g_core_safe.n <= CORE_SAFE_MAX_STEPS);
    ck_assert(g_core_safe.n_at >= 1 && g_core_safe.n_at <= CORE_SAFE_MAX_AT);
    g_core_safe.sequence(seq);
    for (k = 0; k < g_core_safe.n_at; ++k) {
        core_check_bad_field(&l, seq, g_core_safe.n, g_core_safe.at[k], _i);
    }
}
END_TEST

START_TEST(bad_first_step)
{
    const core_law_t l = g_core_safe.law();
    core_check_bad_first_step(&l);
}
END_TEST

START_TEST(nulls)
{
    const core_law_t l = g_core_safe.law();
    core_check_step_nulls(&l);
}
END_TEST

START_TEST(extremes)
{
    const core_law_t l = g_core_safe.law();
    core_check_extremes(&l);
}
END_TEST

/** Adds bad_field (one run per input field), bad_first_step, nulls and extremes to tc. */
static inline void core_add_safe_output_tests(TCase *tc, const core_safe_output_t *cfg)
{
    g_core_safe = *cfg;
    tcase_add_loop_test(tc, bad_field, 0, CORE_N_INPUT_FIELDS);
    tcase_add_test(tc, bad_first_step);
    tcase_add_test(tc, nulls);
    tcase_add_test(tc, extremes);
}

#endif /* LIBDOCK_TESTS_CORE_SAFE_OUTPUT_H */
