/**
 * @file dock_law.c
 * @brief Dispatcher over the guidance laws (dock_law.h): forwards each call to the law
 *        selected by the method tag. The name table and the switches are generated from
 *        DOCK_LAWS. No heap, no stdio, no libc string functions.
 */
#include "libdock/dock_law.h"

#include <stddef.h>

#include "dock_law_core.h"
#include "libdock/dock_common.h"
#include "libdock/dock_params.h"

/** Longest name ("pure-pursuit", "sliding-path") plus its NUL. */
#define DOCK_METHOD_NAME_SIZE 13

/** Names indexed by method id (index 0 unused). A char array, not a table of pointers, so that
 *  it is plain read-only data even in position-independent code (no relocations, no RAM). */
#define DOCK_LAW_NAME_ROW_(id, tag, prefix, name) , name
static const char k_method_names[][DOCK_METHOD_NAME_SIZE] = {"" DOCK_LAWS(DOCK_LAW_NAME_ROW_)};
/* one name per method id and index 0 (a negative array size fails the build) */
typedef char
    dock_check_names[(sizeof(k_method_names) == ((size_t)(DOCK_METHOD_COUNT + 1) * DOCK_METHOD_NAME_SIZE)) ? 1 : -1];

/* Every name fits its row with its NUL (a negative array size fails the build). */
#define DOCK_LAW_NAME_FITS_(id, tag, prefix, name)                                                                     \
    typedef char dock_check_name_##prefix[(sizeof(name) <= (size_t)DOCK_METHOD_NAME_SIZE) ? 1 : -1];
DOCK_LAWS(DOCK_LAW_NAME_FITS_)

dock_status_t dock_law_default_params(dock_method_t method, float dt_s, dock_law_params_t *params)
{
    dock_status_t status = DOCK_OK;
    const dock_param_desc_t *rows = NULL;
    uint32_t count = 0u;
    if (params == NULL) {
        status = DOCK_E_NULL;
    } else {
        status = dock_law_param_table(method, &rows, &count);
    }
    if (status == DOCK_OK) {
        status = dock_dt_check(dt_s);
    }
    if (status == DOCK_OK) {
        /* The law's rows on its member of the union (every member starts at &params->u); row 0
         * is dt_s, checked above. */
        (void)dock_param_table_defaults(rows, count, &params->u);
        (void)dock_param_table_set(rows, count, &params->u, 0u, dt_s);
        params->method = method;
    }
    return status;
}

dock_status_t dock_law_validate(const dock_law_params_t *params)
{
    return dock_law_param_check(params, NULL);
}

#define DOCK_LAW_INIT_CASE_(id, tag, prefix, name)                                                                     \
    case DOCK_METHOD_##tag:                                                                                            \
        status = dock_##prefix##_init(&state->u.prefix, &params->u.prefix);                                            \
        break;

dock_status_t dock_law_init(dock_law_state_t *state, const dock_law_params_t *params)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        /* Untagged and unmarked until the law's init succeeds (every law state starts with the
         * core, so u.core.init_marker is the marker of whichever law the state held). */
        state->method = (dock_method_t)0;
        state->u.core.init_marker = 0u;
        if (params == NULL) {
            status = DOCK_E_NULL;
        } else {
            switch (params->method) {
                DOCK_LAWS(DOCK_LAW_INIT_CASE_)
            default:
                status = DOCK_E_UNKNOWN_METHOD;
                break;
            }
        }
        if (status == DOCK_OK) {
            state->method = params->method;
        }
    }
    return status;
}

#define DOCK_LAW_RESET_CASE_(id, tag, prefix, name)                                                                    \
    case DOCK_METHOD_##tag:                                                                                            \
        status = dock_##prefix##_reset(&state->u.prefix);                                                              \
        break;

dock_status_t dock_law_reset(dock_law_state_t *state)
{
    dock_status_t status = DOCK_OK;
    if (state == NULL) {
        status = DOCK_E_NULL;
    } else {
        switch (state->method) {
            DOCK_LAWS(DOCK_LAW_RESET_CASE_)
        default:
            status = DOCK_E_STATE;
            break;
        }
    }
    return status;
}

#define DOCK_LAW_STEP_CASE_(id, tag, prefix, name)                                                                     \
    case DOCK_METHOD_##tag:                                                                                            \
        status = dock_##prefix##_step(&state->u.prefix, &params->u.prefix, input, output);                             \
        break;

dock_status_t dock_law_step(dock_law_state_t *state, const dock_law_params_t *params, const dock_input_t *input,
                            dock_output_t *output)
{
    dock_status_t status = DOCK_OK;
    uint8_t dispatched = 0u;
    if ((state == NULL) || (params == NULL) || (input == NULL) || (output == NULL)) {
        status = DOCK_E_NULL;
    } else if (dock_method_known(params->method) == 0u) {
        status = DOCK_E_UNKNOWN_METHOD;
    } else if (state->method != params->method) {
        status = DOCK_E_STATE;
    } else {
        dispatched = 1u;
        switch (params->method) {
            DOCK_LAWS(DOCK_LAW_STEP_CASE_)
        default:
            status = DOCK_E_UNKNOWN_METHOD;
            dispatched = 0u;
            break;
        }
    }
    /* Errors found here (not by the law): hold the measured heading (the law's own held heading
     * belongs to a state we refuse to read). The law writes its own safe output on its errors. */
    if ((dispatched == 0u) && (status != DOCK_OK)) {
        (void)dock_law_step_reject(NULL, input, output, status);
    }
    return status;
}

dock_status_t dock_method_from_name(const char *name, dock_method_t *out)
{
    dock_status_t status = DOCK_E_UNKNOWN_METHOD;
    if ((name == NULL) || (out == NULL)) {
        status = DOCK_E_NULL;
    } else {
        int32_t m;
        for (m = DOCK_METHOD_FIRST; m <= DOCK_METHOD_LAST; m++) {
            if ((status != DOCK_OK) && (dock_text_equal(name, k_method_names[m]) != 0u)) {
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
    } else if (dock_method_known(method) == 0u) {
        status = DOCK_E_UNKNOWN_METHOD;
    } else {
        *out = k_method_names[method];
    }
    return status;
}
