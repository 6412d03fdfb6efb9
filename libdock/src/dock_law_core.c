/**
 * @file dock_law_core.c
 * @brief The functions every law has in the same form, written once here and generated for each
 *        law of DOCK_LAWS (dock_law.h):
 *  - dock_<law>_default_params: the defaults of the law's parameter rows;
 *  - dock_<law>_validate: the law's check (its rows, then its cross-parameter rule; the law's
 *    file), without the row index;
 *  - dock_<law>_reset: every field of the state 0 (mode DOCK_MODE_UNINIT, no held heading,
 *    integrators and phase data zero), then the law's init marker;
 *  - dock_<law>_init: the one init path: the check, then reset; a failed check clears the marker
 *    (a later step returns DOCK_E_STATE) and writes nothing else.
 * Every law's reset is "all zero": +0.0f is the all-zero bit pattern of an IEEE 754 float, the
 * representation libdock assumes on every target (its non-finite checks rely on it too).
 */
#include <stddef.h>
#include <string.h>

#include "dock_law_core.h"

/* Compile-time checks (a negative array size fails the build):
 *  - the method ids of DOCK_LAWS are 1, 2, ... in row order (the name and table arrays are
 *    indexed by id), and every name fits the dispatcher's name table;
 *  - every law's state starts with its core and every law's params with dt_s (the shared row). */
#define DOCK_LAW_POSITION_(id, tag, prefix, name) DOCK_LAW_POSITION_##tag,
enum { DOCK_LAW_POSITION_NONE_ = 0, DOCK_LAWS(DOCK_LAW_POSITION_) DOCK_LAW_POSITION_END_ };
#define DOCK_LAW_LAYOUT_CHECK_(id, tag, prefix, name)                                                                  \
    typedef char dock_check_id_##prefix[((id) == (int)DOCK_LAW_POSITION_##tag) ? 1 : -1];                              \
    typedef char dock_check_core_##prefix[(offsetof(dock_##prefix##_state_t, core) == 0u) ? 1 : -1];                   \
    typedef char dock_check_dt_##prefix[(offsetof(dock_##prefix##_params_t, dt_s) == 0u) ? 1 : -1];
DOCK_LAWS(DOCK_LAW_LAYOUT_CHECK_)
typedef char dock_check_count[(DOCK_METHOD_COUNT == ((int)DOCK_LAW_POSITION_END_ - 1)) ? 1 : -1];

/* The four functions, for one law. */
#define DOCK_LAW_COMMON_FUNCTIONS_(id, tag, prefix, name)                                                              \
    dock_status_t dock_##prefix##_default_params(dock_##prefix##_params_t *params)                                     \
    {                                                                                                                  \
        return dock_param_table_defaults(dock_##prefix##_param_rows.rows, dock_##prefix##_param_rows.count, params);   \
    }                                                                                                                  \
                                                                                                                       \
    dock_status_t dock_##prefix##_validate(const dock_##prefix##_params_t *params)                                     \
    {                                                                                                                  \
        return dock_##prefix##_check(params, NULL);                                                                    \
    }                                                                                                                  \
                                                                                                                       \
    dock_status_t dock_##prefix##_reset(dock_##prefix##_state_t *state)                                                \
    {                                                                                                                  \
        dock_status_t status = DOCK_E_NULL;                                                                            \
        if (state != NULL) {                                                                                           \
            (void)memset(state, 0, sizeof(*state));                                                                    \
            state->core.init_marker = DOCK_##tag##_INIT_MARKER;                                                        \
            status = DOCK_OK;                                                                                          \
        }                                                                                                              \
        return status;                                                                                                 \
    }                                                                                                                  \
                                                                                                                       \
    dock_status_t dock_##prefix##_init(dock_##prefix##_state_t *state, const dock_##prefix##_params_t *params)         \
    {                                                                                                                  \
        dock_status_t status = DOCK_E_NULL;                                                                            \
        if (state != NULL) {                                                                                           \
            status = dock_##prefix##_check(params, NULL);                                                              \
            if (status == DOCK_OK) {                                                                                   \
                status = dock_##prefix##_reset(state);                                                                 \
            } else {                                                                                                   \
                state->core.init_marker = 0u;                                                                          \
            }                                                                                                          \
        }                                                                                                              \
        return status;                                                                                                 \
    }

DOCK_LAWS(DOCK_LAW_COMMON_FUNCTIONS_)

#if DOCK_PARAM_NAMES
const char *const dock_law_derivative_source_names[2] = {"error_difference", "measured_rate"};
#else
const char *const dock_law_derivative_source_names[2] = {NULL, NULL};
#endif
