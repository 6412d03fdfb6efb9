/**
 * @file pil_server.h
 * @brief The firmware's request handler (docs/pil.md): takes received bytes, runs the libdock law
 *        they ask for through dock_law.h and dock_params.h (alone, or wrapped in the go-around
 *        supervisor of go_around.h), and builds the reply frame. Portable C99: the board (UART,
 *        counter, stack, faults) comes in through pil_board_t, so the host tests compile this file
 *        too and run it against the host link's protocol code.
 */
#ifndef PIL_SERVER_H
#define PIL_SERVER_H

#include <stdint.h>

#include "libdock/dock_law.h"
#include "libdock/go_around.h"
#include "pil_frame.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What the server needs from the board. */
typedef struct {
    uint32_t core_clock_hz;                                    /**< processor clock [Hz] */
    uint8_t counter_kind;                                      /**< PIL_COUNTER_* */
    uint32_t (*counter_read)(void);                            /**< the counter's raw value */
    uint32_t (*counter_elapsed)(uint32_t start, uint32_t end); /**< counts from start to end */
    uint32_t stack_bytes;                                      /**< size of the stack region [bytes] */
    void (*stack_paint)(void);                                 /**< paints the free stack below the caller's frame */
    uint32_t (*stack_depth_now)(void);                         /**< bytes from the stack top to the current SP */
    uint32_t (*stack_used)(void); /**< bytes from the top to the deepest overwritten paint */
    void (*hang)(void);           /**< PIL_FAULT_HANG: never returns */
    void (*hardfault)(void);      /**< PIL_FAULT_HARDFAULT: never returns */
} pil_board_t;

typedef struct {
    const pil_board_t *board;
    pil_parser_t parser;
    dock_law_params_t params;
    dock_law_state_t state;
    dock_go_around_params_t ga_params; /**< the supervisor's (after a SUPERVISOR request) */
    dock_go_around_state_t ga_state;
    int configured;            /**< 1 after a CONFIG whose law initialised */
    int supervised;            /**< 1 after a SUPERVISOR request whose supervisor initialised; 0 after CONFIG */
    int have_seq;              /**< 1 once a request set the sequence */
    uint16_t expected_seq;     /**< sequence number the next request must carry */
    uint8_t armed_fault;       /**< PIL_FAULT_* to commit at the next STEP, 0 none */
    uint32_t counter_overhead; /**< counts of an empty measurement, subtracted from each step */
    uint32_t stack_max_used;   /**< deepest stack use seen [bytes] */
    uint8_t tx[PIL_MAX_FRAME]; /**< the reply frame */
} pil_server_t;

/** Binds the board and measures the counter's overhead. */
void pil_server_init(pil_server_t *s, const pil_board_t *board);

/**
 * Feeds one received byte.
 * @return the length of a frame to send, now in s->tx (0: nothing to send yet).
 */
uint32_t pil_server_push(pil_server_t *s, uint8_t byte);

#ifdef __cplusplus
}
#endif

#endif /* PIL_SERVER_H */
