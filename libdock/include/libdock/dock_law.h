/**
 * @file dock_law.h
 * @brief Dispatcher over the docking guidance laws: one method id, a tagged union of the
 *        laws' parameters and one of their states, and the common validate / init / reset / step
 *        calls that forward to the law selected by the tag.
 *
 * The laws are listed once, in DOCK_LAWS below; the method enum, the unions, the name table and
 * the dispatcher's switches are generated from it. Method ids and names (docs/design.md; the
 * names are the ones used on the command line and in logs) are stable: they appear in logs and
 * seeds.
 *
 * Usage: dock_law_default_params(method, dt_s, &p) -> (edit p.u.<law>, or dock_law_param_set of
 * dock_params.h) -> dock_law_init(&s, &p) -> dock_law_step(&s, &p, &in, &out) every dt_s. The
 * state records the method it was initialised for; a step with params of another method is
 * refused with DOCK_E_STATE (safe output written). Like the laws, the state never points at the
 * params.
 */
#ifndef LIBDOCK_DOCK_LAW_H
#define LIBDOCK_DOCK_LAW_H

#include "libdock/alos_entry.h"
#include "libdock/cross_track.h"
#include "libdock/dock_types.h"
#include "libdock/fuzzy.h"
#include "libdock/pgcc.h"
#include "libdock/pure_pursuit.h"
#include "libdock/sideslip.h"
#include "libdock/sliding_path.h"
#include "libdock/touchdown.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * The laws, one row each: X(id, TAG, prefix, "name").
 *   id      method id, 1..DOCK_METHOD_COUNT in row order (dock_method_t)
 *   TAG     enum tag: DOCK_METHOD_<TAG>, and the law's DOCK_<TAG>_INIT_MARKER
 *   prefix  C prefix: dock_<prefix>_params_t, dock_<prefix>_state_t, dock_<prefix>_step(), ...
 *           and the member of the dispatcher's unions
 *   name    the method's name on the command line and in logs
 * A new law is one row here plus its module (header, source, parameter rows).
 */
#define DOCK_LAWS(X)                                                                                                   \
    X(1, PURE_PURSUIT, pure_pursuit, "pure-pursuit") /* survey III-A */                                                \
    X(2, PGCC, pgcc, "pgcc")                         /* survey III-B */                                                \
    X(3, CROSS_TRACK, cross_track, "cross-track")    /* survey III-C */                                                \
    X(4, FUZZY, fuzzy, "fuzzy")                      /* survey III-D */                                                \
    X(5, TOUCHDOWN, touchdown, "touchdown")          /* survey III-E */                                                \
    X(6, SIDESLIP, sideslip, "sideslip")             /* survey III-F */                                                \
    X(7, SLIDING_PATH, sliding_path, "sliding-path") /* survey III-G */                                                \
    X(8, ALOS_ENTRY, alos_entry, "alos-entry")       /* ours: docs/alos-entry.md */

/* Generators of the declarations below (one use each). */
#define DOCK_LAW_ENUM_ROW_(id, tag, prefix, name)   DOCK_METHOD_##tag = (id),
#define DOCK_LAW_COUNT_ROW_(id, tag, prefix, name)  +1
#define DOCK_LAW_PARAMS_ROW_(id, tag, prefix, name) dock_##prefix##_params_t prefix;
#define DOCK_LAW_STATE_ROW_(id, tag, prefix, name)  dock_##prefix##_state_t prefix;

/** Guidance method ids (stable: they appear in logs and seeds). 0 is not a method. */
typedef enum { DOCK_LAWS(DOCK_LAW_ENUM_ROW_) } dock_method_t;

#define DOCK_METHOD_COUNT (0 DOCK_LAWS(DOCK_LAW_COUNT_ROW_)) /**< number of methods (7) */
#define DOCK_METHOD_FIRST 1                                  /**< smallest method id */
#define DOCK_METHOD_LAST  DOCK_METHOD_COUNT                  /**< largest method id */

/** Parameters of one law, tagged by its method. */
typedef struct {
    dock_method_t method; /**< selects the member of u */
    union {
        DOCK_LAWS(DOCK_LAW_PARAMS_ROW_)
    } u;
} dock_law_params_t;

/** State of one law, tagged by the method it was initialised for. */
typedef struct {
    dock_method_t method; /**< selects the member of u; 0 before init and after a failed init */
    union {
        dock_law_core_t core; /**< the first member of every law's state (their common initial sequence) */
        DOCK_LAWS(DOCK_LAW_STATE_ROW_)
    } u;
} dock_law_state_t;

/**
 * Fills params with the law's defaults (its parameter rows, dock_params.h) and sets its step to
 * dt_s.
 * @param method  the law
 * @param dt_s    guidance step [s], finite, 0 < dt_s <= DOCK_MAX_DT_S
 * @param params  out (left untouched on error)
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; DOCK_E_PARAM_NONFINITE / DOCK_E_PARAM_RANGE
 *         (bad dt_s).
 */
dock_status_t dock_law_default_params(dock_method_t method, float dt_s, dock_law_params_t *params);

/**
 * Validates params with the law selected by params->method (dock_law_param_check without the
 * row index).
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; or the law's validate result.
 */
dock_status_t dock_law_validate(const dock_law_params_t *params);

/**
 * Validates params and resets the state of the law selected by params->method; the state is
 * tagged with that method. On every error with state not NULL (params NULL, unknown method,
 * rejected params) the tag is set to 0 and the law's init marker (state->u.core.init_marker) is
 * cleared, so a later dock_law_step (or a step of the law itself on the member) is refused with
 * DOCK_E_STATE; nothing else of the state is written.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; or the law's init result.
 */
dock_status_t dock_law_init(dock_law_state_t *state, const dock_law_params_t *params);

/**
 * Resets an initialised state (integrators, modes, held heading) of the law it was initialised
 * for; the tag is kept.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_STATE (tag 0 or not a method: never initialised, or a
 *         failed init; the state is not written).
 */
dock_status_t dock_law_reset(dock_law_state_t *state);

/**
 * One guidance step of the law selected by params->method.
 * On any error output (when not NULL) holds a safe output (dock_common.h) and the state is left
 * untouched. If an argument is NULL, the method is unknown, or the state was initialised for
 * another method (or never), the dispatcher itself refuses the step and the safe output holds the
 * measured heading (0 if not finite or input is NULL) with surge DOCK_SAFE_SURGE_MPS and mode
 * DOCK_MODE_UNINIT; the law's own errors hold as dock_common.h says.
 * @return DOCK_OK; DOCK_E_NULL; DOCK_E_UNKNOWN_METHOD; DOCK_E_STATE (state not initialised for
 *         this method); or the law's step result.
 */
dock_status_t dock_law_step(dock_law_state_t *state, const dock_law_params_t *params, const dock_input_t *input,
                            dock_output_t *output);

/**
 * Method id from its name (the names of DOCK_LAWS: "pure-pursuit", "pgcc", "cross-track",
 * "fuzzy", "touchdown", "sideslip", "sliding-path"; exact, case-sensitive).
 * @return DOCK_OK; DOCK_E_NULL (out untouched); DOCK_E_UNKNOWN_METHOD (out untouched).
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
