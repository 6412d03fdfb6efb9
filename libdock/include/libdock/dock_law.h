/**
 * @file dock_law.h
 * @brief Dispatcher over the seven docking guidance laws: one method id, a tagged union of the
 *        laws' parameters and one of their states, and the common validate / init / reset / step
 *        calls that forward to the law selected by the tag.
 *
 * Method ids and names (docs/design.md; the names are the ones used on the command line and in
 * logs):
 *   1 pure-pursuit (survey III-A)   2 pgcc (III-B)        3 cross-track (III-C)   4 fuzzy (III-D)
 *   5 touchdown (III-E)             6 sideslip (III-F)    7 sliding-path (III-G)
 *
 * Usage: dock_law_default_params(method, dt_s, &p) -> (edit p.u.<law>) -> dock_law_init(&s, &p)
 * -> dock_law_step(&s, &p, &in, &out) every dt_s. The state records the method it was initialised
 * for; a step with params of another method is refused with DOCK_E_STATE (safe output written).
 * Like the laws, the state never points at the params.
 */
#ifndef LIBDOCK_DOCK_LAW_H
#define LIBDOCK_DOCK_LAW_H

#include "libdock/dock_types.h"
#include "libdock/pure_pursuit.h"
#include "libdock/pgcc.h"
#include "libdock/cross_track.h"
#include "libdock/fuzzy.h"
#include "libdock/touchdown.h"
#include "libdock/sideslip.h"
#include "libdock/sliding_path.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Guidance method ids (stable: they appear in logs and seeds). 0 is not a method. */
typedef enum {
    DOCK_METHOD_PURE_PURSUIT = 1,  /**< "pure-pursuit" */
    DOCK_METHOD_PGCC = 2,          /**< "pgcc": pursuit guidance with current compensation */
    DOCK_METHOD_CROSS_TRACK = 3,   /**< "cross-track" */
    DOCK_METHOD_FUZZY = 4,         /**< "fuzzy" */
    DOCK_METHOD_TOUCHDOWN = 5,     /**< "touchdown": touchdown alignment */
    DOCK_METHOD_SIDESLIP = 6,      /**< "sideslip": sideslip compensation */
    DOCK_METHOD_SLIDING_PATH = 7   /**< "sliding-path" */
} dock_method_t;

#define DOCK_METHOD_FIRST DOCK_METHOD_PURE_PURSUIT  /**< smallest method id */
#define DOCK_METHOD_LAST DOCK_METHOD_SLIDING_PATH   /**< largest method id */
#define DOCK_METHOD_COUNT 7                         /**< number of methods */

/** Parameters of one law, tagged by its method. */
typedef struct {
    dock_method_t method;                      /**< selects the member of u */
    union {
        dock_pure_pursuit_params_t pure_pursuit;
        dock_pgcc_params_t pgcc;
        dock_cross_track_params_t cross_track;
        dock_fuzzy_params_t fuzzy;
        dock_touchdown_params_t touchdown;
        dock_sideslip_params_t sideslip;
        dock_sliding_path_params_t sliding_path;
    } u;
} dock_law_params_t;

/** State of one law, tagged by the method it was initialised for. */
typedef struct {
    dock_method_t method;                      /**< selects the member of u; 0 before init */
    union {
        dock_pure_pursuit_state_t pure_pursuit;
        dock_pgcc_state_t pgcc;
        dock_cross_track_state_t cross_track;
        dock_fuzzy_state_t fuzzy;
        dock_touchdown_state_t touchdown;
        dock_sideslip_state_t sideslip;
        dock_sliding_path_state_t sliding_path;
    } u;
} dock_law_state_t;

/**
 * Fills params with the law's defaults (dock_<law>_default_params) and sets its step to dt_s.
 * @param method  the law
 * @param dt_s    guidance step [s], finite, 0 < dt_s <= DOCK_MAX_DT_S
 * @param params  out (left untouched on error)
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; DOCK_E_PARAM_NONFINITE / DOCK_E_PARAM_RANGE
 *         (bad dt_s); or the law's own error.
 */
dock_status_t dock_law_default_params(dock_method_t method, float dt_s, dock_law_params_t *params);

/**
 * Validates params with the law selected by params->method.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; or the law's validate result.
 */
dock_status_t dock_law_validate(const dock_law_params_t *params);

/**
 * Validates params and resets the state of the law selected by params->method; the state is
 * tagged with that method. On error the state's tag is set to 0 (not initialised) when state is
 * not NULL, so a later step is refused.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; or the law's init result.
 */
dock_status_t dock_law_init(dock_law_state_t *state, const dock_law_params_t *params);

/**
 * Resets an initialised state (integrators, modes, held heading) of the law it was initialised for.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (never initialised); or the law's reset result.
 */
dock_status_t dock_law_reset(dock_law_state_t *state);

/**
 * One guidance step of the law selected by params->method.
 * On any error output (when not NULL) holds a safe output (dock_common.h) and the state is left
 * untouched. If the method is unknown, or the state was initialised for another method (or never),
 * the safe output holds the measured heading (0 if not finite) with surge DOCK_SAFE_SURGE_MPS.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; DOCK_E_STATE (state not initialised for
 *         this method); or the law's step result.
 */
dock_status_t dock_law_step(dock_law_state_t *state, const dock_law_params_t *params,
                            const dock_input_t *input, dock_output_t *output);

/**
 * Method id from its name ("pure-pursuit", "pgcc", "cross-track", "fuzzy", "touchdown",
 * "sideslip", "sliding-path"; exact, case-sensitive).
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD (out untouched).
 */
dock_status_t dock_method_from_name(const char *name, dock_method_t *out);

/**
 * Name of a method id (a static string).
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD (out untouched).
 */
dock_status_t dock_method_name(dock_method_t method, const char **out);

#ifdef __cplusplus
}
#endif

#endif /* LIBDOCK_DOCK_LAW_H */
