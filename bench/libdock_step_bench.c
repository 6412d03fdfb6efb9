/**
 * Step-cost benchmark driver for libdock_callgrind.sh.
 *   libdock_step_bench <method-name> <max-steps> [current-x current-y]
 *   libdock_step_bench --supervised <method-name> <max-steps> [current-x current-y]
 *   libdock_step_bench --list      the method names, one a line, from the library's table of the laws
 * Flies the kinematic vehicle of tests/libdock/kinematic_vehicle.h (Level 1 inputs, dt 0.1 s,
 * u_dock 1 m/s) from (-300, 10) m, heading 0, through a uniform current (default (0.1, 0.3) m/s,
 * a cross current with a following component) until its reference point crosses the mouth plane
 * x = -0.70 m or max-steps steps were taken, calling dock_law_step once per step with the law's
 * default parameters. So the steps cover every phase of a realistic docking run.
 * With --supervised the law runs inside the go-around supervisor (go_around.h, dock_go_around_step)
 * with a gate that refuses every entry but the last (accept_g_min = 1): the run goes around twice
 * (stop, turn in place, outbound, the law again) before its third approach crosses the mouth, so
 * every phase of the supervisor is stepped.
 * Prints "steps <n> errors <n> y_e <m>"; callgrind counts only inside the step functions
 * (--toggle-collect), so the vehicle model's cost is not counted.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "kinematic_vehicle.h"
#include "libdock/dock_law.h"
#include "libdock/go_around.h"

#define BENCH_DT_S      0.1
#define BENCH_MOUTH_X_M (-0.70)

int main(int argc, char **argv)
{
    dock_method_t method;
    dock_law_params_t params;
    dock_law_state_t state;
    dock_go_around_params_t ga_params;
    dock_go_around_state_t ga_state;
    int supervised = 0;
    kv_params_t vp;
    kv_state_t vs;
    long max_steps;
    long n = 0;
    long errors = 0;
    double y_e = 0.0;
    int crossed = 0;
    if ((argc == 2) && (strcmp(argv[1], "--list") == 0)) {
        int m;
        for (m = DOCK_METHOD_FIRST; m <= DOCK_METHOD_LAST; m++) {
            const char *name = NULL;
            if (dock_method_name((dock_method_t)m, &name) != DOCK_OK) {
                return 1;
            }
            printf("%s\n", name);
        }
        return 0;
    }
    if ((argc >= 2) && (strcmp(argv[1], "--supervised") == 0)) {
        supervised = 1;
        argv++;
        argc--;
    }
    if ((argc != 3) && (argc != 5)) {
        fprintf(stderr, "usage: %s [--supervised] <method-name> <max-steps> [current-x current-y]\n", argv[0]);
        return 2;
    }
    if (dock_method_from_name(argv[1], &method) != DOCK_OK) {
        fprintf(stderr, "%s: unknown method '%s'\n", argv[0], argv[1]);
        return 2;
    }
    max_steps = strtol(argv[2], NULL, 10);
    vp = kv_default_params((argc == 5) ? atof(argv[3]) : 0.1, (argc == 5) ? atof(argv[4]) : 0.3);
    if ((dock_law_default_params(method, (float)BENCH_DT_S, &params) != DOCK_OK) ||
        (dock_law_init(&state, &params) != DOCK_OK)) {
        fprintf(stderr, "%s: cannot initialise %s with its defaults\n", argv[0], argv[1]);
        return 1;
    }
    (void)dock_go_around_default_params(&ga_params);
    ga_params.accept_g_min = 1.0f; /* g <= 1: every gate but the last attempt's refuses */
    if (dock_go_around_init(&ga_state, &ga_params) != DOCK_OK) {
        fprintf(stderr, "%s: cannot initialise the go-around supervisor\n", argv[0]);
        return 1;
    }
    kv_reset(&vs, &vp, -300.0, 10.0, 0.0);
    while ((n < max_steps) && !crossed) {
        dock_input_t in = kv_input(&vs, &vp);
        dock_output_t out;
        double x0 = vs.x_m;
        double y0 = vs.y_m;
        const dock_status_t st = supervised ? dock_go_around_step(&ga_state, &ga_params, &state, &params, &in, &out)
                                            : dock_law_step(&state, &params, &in, &out);
        if (st != DOCK_OK) {
            errors++;
        }
        kv_step(&vs, &vp, (double)out.heading_ref_rad, (double)out.surge_ref_mps, BENCH_DT_S);
        n++;
        if ((x0 < BENCH_MOUTH_X_M) && (vs.x_m >= BENCH_MOUTH_X_M)) {
            crossed = 1;
            y_e = y0 + (BENCH_MOUTH_X_M - x0) / (vs.x_m - x0) * (vs.y_m - y0);
        }
    }
    printf("steps %ld errors %ld y_e %.3f\n", n, errors, crossed ? y_e : 1.0e9);
    return (errors == 0) ? 0 : 1;
}
