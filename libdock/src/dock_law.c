/**
 * @file dock_law.c
 * @brief Dispatcher over the seven guidance laws (dock_law.h): forwards each call to the law
 *        selected by the method tag. No heap, no stdio, no libc string functions.
 */
#include "libdock/dock_law.h"

#include <stddef.h>

#include "libdock/dock_common.h"

/** Longest name ("pure-pursuit", "sliding-path") plus its NUL. */
#define DOCK_METHOD_NAME_SIZE 13

/** Names indexed by method id (index 0 unused). A char array, not a table of pointers, so that
 *  it is plain read-only data even in position-independent code (no relocations, no RAM). */
static const char k_method_names[DOCK_METHOD_COUNT + 1][DOCK_METHOD_NAME_SIZE] = {
    "", "pure-pursuit", "pgcc", "cross-track", "fuzzy", "touchdown", "sideslip", "sliding-path"};

/** 1 when method is one of the seven ids. */
static uint8_t method_known(dock_method_t method)
{
    return (uint8_t)(((int)method >= (int)DOCK_METHOD_FIRST) && ((int)method <= (int)DOCK_METHOD_LAST));
}

/** 1 when the two strings are equal (both NUL-terminated). */
static uint8_t names_equal(const char *a, const char *b)
{
    uint32_t i = 0u;
    while ((a[i] != '\0') && (a[i] == b[i])) {
        i++;
    }
    return (uint8_t)(a[i] == b[i]);
}

dock_status_t dock_law_default_params(dock_method_t method, float dt_s, dock_law_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else if (method_known(method) == 0u) {
        status = DOCK_E_UNKNOWN_METHOD;
    } else {
        status = dock_dt_check(dt_s);
    }
    if (status == DOCK_OK) {
        switch (method) {
        case DOCK_METHOD_PURE_PURSUIT:
            status = dock_pure_pursuit_default_params(&params->u.pure_pursuit);
            params->u.pure_pursuit.dt_s = dt_s;
            break;
        case DOCK_METHOD_PGCC:
            status = dock_pgcc_default_params(&params->u.pgcc);
            params->u.pgcc.dt_s = dt_s;
            break;
        case DOCK_METHOD_CROSS_TRACK:
            status = dock_cross_track_default_params(&params->u.cross_track);
            params->u.cross_track.dt_s = dt_s;
            break;
        case DOCK_METHOD_FUZZY:
            status = dock_fuzzy_default_params(&params->u.fuzzy);
            params->u.fuzzy.dt_s = dt_s;
            break;
        case DOCK_METHOD_TOUCHDOWN:
            status = dock_touchdown_default_params(&params->u.touchdown);
            params->u.touchdown.dt_s = dt_s;
            break;
        case DOCK_METHOD_SIDESLIP:
            status = dock_sideslip_default_params(&params->u.sideslip);
            params->u.sideslip.dt_s = dt_s;
            break;
        case DOCK_METHOD_SLIDING_PATH:
            status = dock_sliding_path_default_params(&params->u.sliding_path);
            params->u.sliding_path.dt_s = dt_s;
            break;
        default:
            status = DOCK_E_UNKNOWN_METHOD;
            break;
        }
        params->method = method;
    }
    return status;
}

dock_status_t dock_law_validate(const dock_law_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else {
        switch (params->method) {
        case DOCK_METHOD_PURE_PURSUIT:
            status = dock_pure_pursuit_validate(&params->u.pure_pursuit);
            break;
        case DOCK_METHOD_PGCC:
            status = dock_pgcc_validate(&params->u.pgcc);
            break;
        case DOCK_METHOD_CROSS_TRACK:
            status = dock_cross_track_validate(&params->u.cross_track);
            break;
        case DOCK_METHOD_FUZZY:
            status = dock_fuzzy_validate(&params->u.fuzzy);
            break;
        case DOCK_METHOD_TOUCHDOWN:
            status = dock_touchdown_validate(&params->u.touchdown);
            break;
        case DOCK_METHOD_SIDESLIP:
            status = dock_sideslip_validate(&params->u.sideslip);
            break;
        case DOCK_METHOD_SLIDING_PATH:
            status = dock_sliding_path_validate(&params->u.sliding_path);
            break;
        default:
            status = DOCK_E_UNKNOWN_METHOD;
            break;
        }
    }
    return status;
}

dock_status_t dock_law_init(dock_law_state_t *state, const dock_law_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if ((state == NULL) || (params == NULL)) {
        status = DOCK_E_NULL;
    } else {
        state->method = (dock_method_t)0;
        switch (params->method) {
        case DOCK_METHOD_PURE_PURSUIT:
            status = dock_pure_pursuit_init(&state->u.pure_pursuit, &params->u.pure_pursuit);
            break;
        case DOCK_METHOD_PGCC:
            status = dock_pgcc_init(&state->u.pgcc, &params->u.pgcc);
            break;
        case DOCK_METHOD_CROSS_TRACK:
            status = dock_cross_track_init(&state->u.cross_track, &params->u.cross_track);
            break;
        case DOCK_METHOD_FUZZY:
            status = dock_fuzzy_init(&state->u.fuzzy, &params->u.fuzzy);
            break;
        case DOCK_METHOD_TOUCHDOWN:
            status = dock_touchdown_init(&state->u.touchdown, &params->u.touchdown);
            break;
        case DOCK_METHOD_SIDESLIP:
            status = dock_sideslip_init(&state->u.sideslip, &params->u.sideslip);
            break;
        case DOCK_METHOD_SLIDING_PATH:
            status = dock_sliding_path_init(&state->u.sliding_path, &params->u.sliding_path);
            break;
        default:
            status = DOCK_E_UNKNOWN_METHOD;
            break;
        }
        if (status == DOCK_OK) {
            state->method = params->method;
        }
    }
    return status;
}

dock_status_t dock_law_reset(dock_law_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        switch (state->method) {
        case DOCK_METHOD_PURE_PURSUIT:
            status = dock_pure_pursuit_reset(&state->u.pure_pursuit);
            break;
        case DOCK_METHOD_PGCC:
            status = dock_pgcc_reset(&state->u.pgcc);
            break;
        case DOCK_METHOD_CROSS_TRACK:
            status = dock_cross_track_reset(&state->u.cross_track);
            break;
        case DOCK_METHOD_FUZZY:
            status = dock_fuzzy_reset(&state->u.fuzzy);
            break;
        case DOCK_METHOD_TOUCHDOWN:
            status = dock_touchdown_reset(&state->u.touchdown);
            break;
        case DOCK_METHOD_SIDESLIP:
            status = dock_sideslip_reset(&state->u.sideslip);
            break;
        case DOCK_METHOD_SLIDING_PATH:
            status = dock_sliding_path_reset(&state->u.sliding_path);
            break;
        default:
            status = DOCK_E_STATE;
            break;
        }
    }
    return status;
}

dock_status_t dock_law_step(dock_law_state_t *state, const dock_law_params_t *params,
                            const dock_input_t *input, dock_output_t *output)
{
    dock_status_t status = DOCK_OK;
    uint8_t dispatched = 0u;
    if ((state == NULL) || (params == NULL) || (input == NULL) || (output == NULL)) {
        status = DOCK_E_NULL;
    } else if (method_known(params->method) == 0u) {
        status = DOCK_E_UNKNOWN_METHOD;
    } else if (state->method != params->method) {
        status = DOCK_E_STATE;
    } else {
        dispatched = 1u;
        switch (params->method) {
        case DOCK_METHOD_PURE_PURSUIT:
            status = dock_pure_pursuit_step(&state->u.pure_pursuit, &params->u.pure_pursuit, input, output);
            break;
        case DOCK_METHOD_PGCC:
            status = dock_pgcc_step(&state->u.pgcc, &params->u.pgcc, input, output);
            break;
        case DOCK_METHOD_CROSS_TRACK:
            status = dock_cross_track_step(&state->u.cross_track, &params->u.cross_track, input, output);
            break;
        case DOCK_METHOD_FUZZY:
            status = dock_fuzzy_step(&state->u.fuzzy, &params->u.fuzzy, input, output);
            break;
        case DOCK_METHOD_TOUCHDOWN:
            status = dock_touchdown_step(&state->u.touchdown, &params->u.touchdown, input, output);
            break;
        case DOCK_METHOD_SIDESLIP:
            status = dock_sideslip_step(&state->u.sideslip, &params->u.sideslip, input, output);
            break;
        case DOCK_METHOD_SLIDING_PATH:
            status = dock_sliding_path_step(&state->u.sliding_path, &params->u.sliding_path, input, output);
            break;
        default:
            status = DOCK_E_UNKNOWN_METHOD;
            dispatched = 0u;
            break;
        }
    }
    /* Errors found here (not by the law): hold the measured heading (the law's own held heading
     * belongs to a state we refuse to read). The law writes its own safe output on its errors. */
    if ((dispatched == 0u) && (status != DOCK_OK) && (output != NULL)) {
        (void)dock_safe_output(0.0f, 0u, input, (int32_t)DOCK_MODE_UNINIT, output);
    }
    return status;
}

dock_status_t dock_method_from_name(const char *name, dock_method_t *out)
{
    dock_status_t status = DOCK_E_UNKNOWN_METHOD;
    if ((name == NULL) || (out == NULL)) {
        status = DOCK_E_NULL;
    } else {
        int m;
        for (m = (int)DOCK_METHOD_FIRST; m <= (int)DOCK_METHOD_LAST; m++) {
            if ((status != DOCK_OK) && (names_equal(name, k_method_names[m]) != 0u)) {
                *out = (dock_method_t)m;
                status = DOCK_OK;
            }
        }
    }
    return status;
}

dock_status_t dock_method_name(dock_method_t method, const char **out)
{
    dock_status_t status = DOCK_OK;
    if (out == NULL) {
        status = DOCK_E_NULL;
    } else if (method_known(method) == 0u) {
        status = DOCK_E_UNKNOWN_METHOD;
    } else {
        *out = k_method_names[(int)method];
    }
    return status;
}
