/* The firmware's request handler: see pil_server.h and docs/pil.md. */
#include "pil_server.h"

#include <string.h>

#include "libdock/dock_params.h"
#include "libdock/go_around.h"

static uint32_t reply(pil_server_t *s, uint8_t type, uint16_t seq, const uint8_t *payload, uint32_t len)
{
    return pil_frame_encode(type, seq, payload, len, s->tx, (uint32_t)sizeof s->tx);
}

static uint32_t reply_error(pil_server_t *s, uint16_t seq, uint16_t code, uint8_t type)
{
    uint8_t p[PIL_LEN_ERROR];
    pil_put_u16(&p[0], code);
    pil_put_u16(&p[2], s->expected_seq);
    p[4] = type;
    p[5] = 0u;
    return reply(s, (uint8_t)PIL_MSG_ERROR, seq, p, PIL_LEN_ERROR);
}

static void note_stack(pil_server_t *s)
{
    const uint32_t used = s->board->stack_used();
    if (used > s->stack_max_used) {
        s->stack_max_used = used;
    }
}

/* HELLO: version check, the board's description; starts a session (not configured). */
static uint32_t on_hello(pil_server_t *s, const pil_frame_t *f)
{
    uint8_t p[PIL_LEN_HELLO_REPLY];
    uint32_t n;
    if (f->len != PIL_LEN_HELLO) {
        n = reply_error(s, f->seq, PIL_ERR_LENGTH, f->type);
    } else if (pil_get_u16(f->payload) != PIL_PROTOCOL_VERSION) {
        n = reply_error(s, f->seq, PIL_ERR_VERSION, f->type);
    } else {
        s->configured = 0;
        note_stack(s);
        memset(p, 0, sizeof p);
        pil_put_u16(&p[0], (uint16_t)PIL_PROTOCOL_VERSION);
        pil_put_u16(&p[2], (uint16_t)PIL_MAX_PAYLOAD);
        pil_put_u32(&p[4], s->board->core_clock_hz);
        p[8] = s->board->counter_kind;
        p[9] = (uint8_t)DOCK_METHOD_COUNT;
        pil_put_u32(&p[12], s->counter_overhead);
        pil_put_u32(&p[16], s->board->stack_bytes);
        pil_put_u32(&p[20], s->stack_max_used);
        n = reply(s, (uint8_t)(PIL_MSG_HELLO | PIL_MSG_REPLY), f->seq, p, PIL_LEN_HELLO_REPLY);
    }
    return n;
}

/* The pairs' shape of a CONFIG or SUPERVISOR payload (u8 id, u8 n, n pairs): the length. */
static int pairs_length_ok(const pil_frame_t *f)
{
    return f->len >= PIL_LEN_CONFIG_HEAD && (f->len - PIL_LEN_CONFIG_HEAD) % PIL_LEN_CONFIG_PAIR == 0u &&
           (uint32_t)f->payload[1] == (f->len - PIL_LEN_CONFIG_HEAD) / PIL_LEN_CONFIG_PAIR;
}

/* Every index of a table of count rows exactly once among the payload's pairs. */
static uint16_t pairs_cover(const pil_frame_t *f, uint32_t count)
{
    uint16_t err = PIL_ERR_NONE;
    uint64_t seen = 0u;
    uint32_t i;
    if (count > 64u || (uint32_t)f->payload[1] != count) {
        err = PIL_ERR_CONFIG;
    } else {
        for (i = 0u; i < count && err == PIL_ERR_NONE; i++) {
            const uint32_t index = pil_get_u16(&f->payload[PIL_LEN_CONFIG_HEAD + i * PIL_LEN_CONFIG_PAIR]);
            if (index >= count || (seen & ((uint64_t)1u << index)) != 0u) {
                err = PIL_ERR_CONFIG;
            } else {
                seen |= (uint64_t)1u << index;
            }
        }
    }
    return err;
}

/* The CONFIG payload's shape: length, pair count = the law's table size, every index once.
 * Returns PIL_ERR_NONE or the error code; *table and *count describe the law. */
static uint16_t config_shape(const pil_frame_t *f, const dock_param_desc_t **table, uint32_t *count)
{
    uint16_t err = PIL_ERR_NONE;
    if (!pairs_length_ok(f)) {
        err = PIL_ERR_LENGTH;
    } else if (dock_law_param_table((dock_method_t)f->payload[0], table, count) != DOCK_OK) {
        err = PIL_ERR_CONFIG;
    } else {
        err = pairs_cover(f, *count);
    }
    return err;
}

/* CONFIG: every row of the law's descriptor table exactly once, set through dock_law_param_set
 * on the law's defaults, then dock_law_param_check and dock_law_init. */
static uint32_t on_config(pil_server_t *s, const pil_frame_t *f)
{
    const dock_param_desc_t *table = NULL;
    uint32_t count = 0u;
    uint32_t n;
    uint32_t i;
    dock_status_t st;
    int32_t bad_index = -1;
    uint8_t p[PIL_LEN_CONFIG_REPLY];
    const uint16_t err = config_shape(f, &table, &count);

    if (err != PIL_ERR_NONE) {
        n = reply_error(s, f->seq, err, f->type);
    } else {
        s->configured = 0;
        s->supervised = 0; /* a new law runs alone until a SUPERVISOR request */
        st = dock_law_default_params((dock_method_t)f->payload[0], 0.1f, &s->params);
        for (i = 0u; i < count && st == DOCK_OK; i++) {
            const uint8_t *pair = &f->payload[PIL_LEN_CONFIG_HEAD + i * PIL_LEN_CONFIG_PAIR];
            const uint32_t index = pil_get_u16(pair);
            st = dock_law_param_set(&s->params, index, pil_get_f32(&pair[2]));
            if (st != DOCK_OK) {
                bad_index = (int32_t)index;
            }
        }
        if (st == DOCK_OK) {
            st = dock_law_param_check(&s->params, &bad_index);
        }
        if (st == DOCK_OK) {
            st = dock_law_init(&s->state, &s->params);
        }
        s->configured = (st == DOCK_OK) ? 1 : 0;
        pil_put_u16(&p[0], (uint16_t)(int16_t)st);
        pil_put_u16(&p[2], (uint16_t)(int16_t)bad_index);
        pil_put_u16(&p[4], (uint16_t)count);
        n = reply(s, (uint8_t)(PIL_MSG_CONFIG | PIL_MSG_REPLY), f->seq, p, PIL_LEN_CONFIG_REPLY);
    }
    return n;
}

/* SUPERVISOR: after a successful CONFIG, PIL_SUPERVISOR_NONE with no pairs (the law alone) or
 * PIL_SUPERVISOR_GO_AROUND with every row of the supervisor's table exactly once, set through
 * dock_param_table_set on its defaults, then dock_go_around_init. The law is not touched. */
static uint32_t on_supervisor(pil_server_t *s, const pil_frame_t *f)
{
    const dock_param_desc_t *table = NULL;
    uint32_t count = 0u;
    uint32_t n;
    uint32_t i;
    uint16_t err = PIL_ERR_NONE;
    dock_status_t st = DOCK_OK;
    int32_t bad_index = -1;
    uint8_t p[PIL_LEN_SUPERVISOR_REPLY];

    (void)dock_go_around_param_table(&table, &count);
    if (!pairs_length_ok(f)) {
        err = PIL_ERR_LENGTH;
    } else if (!s->configured) {
        err = PIL_ERR_NOT_CONFIGURED;
    } else if (f->payload[0] == PIL_SUPERVISOR_NONE) {
        err = (f->payload[1] == 0u) ? PIL_ERR_NONE : PIL_ERR_CONFIG;
    } else if (f->payload[0] == PIL_SUPERVISOR_GO_AROUND) {
        err = pairs_cover(f, count);
    } else {
        err = PIL_ERR_CONFIG;
    }
    if (err != PIL_ERR_NONE) {
        n = reply_error(s, f->seq, err, f->type);
    } else {
        s->supervised = 0;
        if (f->payload[0] == PIL_SUPERVISOR_GO_AROUND) {
            st = dock_go_around_default_params(&s->ga_params);
            for (i = 0u; i < count && st == DOCK_OK; i++) {
                const uint8_t *pair = &f->payload[PIL_LEN_SUPERVISOR_HEAD + i * PIL_LEN_CONFIG_PAIR];
                const uint32_t index = pil_get_u16(pair);
                st = dock_param_table_set(table, count, &s->ga_params, index, pil_get_f32(&pair[2]));
                if (st != DOCK_OK) {
                    bad_index = (int32_t)index;
                }
            }
            if (st == DOCK_OK) {
                st = dock_go_around_param_check(&s->ga_params, &bad_index);
            }
            if (st == DOCK_OK) {
                st = dock_go_around_init(&s->ga_state, &s->ga_params);
            }
            s->supervised = (st == DOCK_OK) ? 1 : 0;
        }
        pil_put_u16(&p[0], (uint16_t)(int16_t)st);
        pil_put_u16(&p[2], (uint16_t)(int16_t)bad_index);
        pil_put_u16(&p[4], (uint16_t)count);
        n = reply(s, (uint8_t)(PIL_MSG_SUPERVISOR | PIL_MSG_REPLY), f->seq, p, PIL_LEN_SUPERVISOR_REPLY);
    }
    return n;
}

/* dock_input_t from the STEP payload, field by field (no struct layout on the wire). */
static void step_input(const uint8_t *q, dock_input_t *in)
{
    in->x_m = pil_get_f32(&q[0]);
    in->y_m = pil_get_f32(&q[4]);
    in->heading_rad = pil_get_f32(&q[8]);
    in->vel_x_mps = pil_get_f32(&q[12]);
    in->vel_y_mps = pil_get_f32(&q[16]);
    in->yaw_rate_radps = pil_get_f32(&q[20]);
    in->current_x_mps = pil_get_f32(&q[24]);
    in->current_y_mps = pil_get_f32(&q[28]);
    in->dock_speed_mps = pil_get_f32(&q[32]);
}

/* One law step, measured: the counter around dock_law_step (or, supervised, dock_go_around_step
 * wrapping it), the stack painted below this frame before it. Writes the STEP reply payload. */
static void measured_step(pil_server_t *s, const dock_input_t *in, uint8_t *p)
{
    dock_output_t out;
    dock_status_t st;
    uint32_t t0;
    uint32_t t1;
    uint32_t ticks;
    uint32_t depth;
    uint32_t used;

    memset(&out, 0, sizeof out);
    s->board->stack_paint();
    depth = s->board->stack_depth_now();
    t0 = s->board->counter_read();
    if (s->supervised) {
        st = dock_go_around_step(&s->ga_state, &s->ga_params, &s->state, &s->params, in, &out);
    } else {
        st = dock_law_step(&s->state, &s->params, in, &out);
    }
    t1 = s->board->counter_read();
    used = s->board->stack_used();
    if (used > s->stack_max_used) {
        s->stack_max_used = used;
    }
    ticks = s->board->counter_elapsed(t0, t1);
    ticks = (ticks > s->counter_overhead) ? ticks - s->counter_overhead : 0u;

    pil_put_u16(&p[0], (uint16_t)(int16_t)st);
    pil_put_u16(&p[2], 0u);
    pil_put_f32(&p[4], out.heading_ref_rad);
    pil_put_f32(&p[8], out.surge_ref_mps);
    pil_put_u32(&p[12], (uint32_t)out.mode);
    pil_put_u32(&p[16], out.flags);
    pil_put_u32(&p[20], ticks);
    pil_put_u32(&p[24], (used > depth) ? used - depth : 0u);
    pil_put_u32(&p[28], s->stack_max_used);
}

/* STEP: an armed fault first (hang, hard fault), then the step; corrupt / wrong-sequence faults
 * act on the reply. */
static uint32_t on_step(pil_server_t *s, const pil_frame_t *f)
{
    dock_input_t in;
    uint8_t p[PIL_LEN_STEP_REPLY];
    uint32_t n;
    const uint8_t fault = s->armed_fault;

    if (f->len != PIL_LEN_STEP) {
        n = reply_error(s, f->seq, PIL_ERR_LENGTH, f->type);
    } else if (!s->configured) {
        n = reply_error(s, f->seq, PIL_ERR_NOT_CONFIGURED, f->type);
    } else {
        s->armed_fault = 0u;
        if (fault == PIL_FAULT_HANG) {
            s->board->hang();
        } else if (fault == PIL_FAULT_HARDFAULT) {
            s->board->hardfault();
        } else {
            /* the other faults act on the reply below */
        }
        step_input(f->payload, &in);
        measured_step(s, &in, p);
        n = reply(s, (uint8_t)(PIL_MSG_STEP | PIL_MSG_REPLY),
                  (fault == PIL_FAULT_WRONG_SEQUENCE) ? (uint16_t)(f->seq + 1u) : f->seq, p, PIL_LEN_STEP_REPLY);
        if (fault == PIL_FAULT_CORRUPT_REPLY && n > 0u) {
            s->tx[n - 1u] = (uint8_t)~s->tx[n - 1u];
        }
    }
    return n;
}

static uint32_t on_reset(pil_server_t *s, const pil_frame_t *f)
{
    uint8_t p[PIL_LEN_RESET_REPLY];
    uint32_t n;
    if (f->len != PIL_LEN_RESET) {
        n = reply_error(s, f->seq, PIL_ERR_LENGTH, f->type);
    } else if (!s->configured) {
        n = reply_error(s, f->seq, PIL_ERR_NOT_CONFIGURED, f->type);
    } else {
        dock_status_t st = dock_law_reset(&s->state);
        if (st == DOCK_OK && s->supervised) {
            st = dock_go_around_reset(&s->ga_state);
        }
        pil_put_u16(&p[0], (uint16_t)(int16_t)st);
        n = reply(s, (uint8_t)(PIL_MSG_RESET | PIL_MSG_REPLY), f->seq, p, PIL_LEN_RESET_REPLY);
    }
    return n;
}

static uint32_t on_inject(pil_server_t *s, const pil_frame_t *f)
{
    uint32_t n;
    if (f->len != PIL_LEN_INJECT) {
        n = reply_error(s, f->seq, PIL_ERR_LENGTH, f->type);
    } else if (f->payload[0] < 1u || f->payload[0] > PIL_FAULT_LAST) {
        n = reply_error(s, f->seq, PIL_ERR_INJECT, f->type);
    } else {
        s->armed_fault = f->payload[0];
        n = reply(s, (uint8_t)(PIL_MSG_INJECT | PIL_MSG_REPLY), f->seq, f->payload, PIL_LEN_INJECT_REPLY);
    }
    return n;
}

/* A frame with a good CRC: flags, sequence, then the request. */
static uint32_t on_frame(pil_server_t *s, const pil_frame_t *f)
{
    uint32_t n;
    if (f->type == PIL_MSG_HELLO || !s->have_seq) {
        s->have_seq = 1;
        s->expected_seq = f->seq;
    }
    if (f->flags != 0u) {
        n = reply_error(s, f->seq, PIL_ERR_FLAGS, f->type);
    } else if (f->seq != s->expected_seq) {
        n = reply_error(s, f->seq, PIL_ERR_SEQUENCE, f->type);
    } else {
        s->expected_seq = (uint16_t)(f->seq + 1u);
        switch (f->type) {
        case PIL_MSG_HELLO:
            n = on_hello(s, f);
            break;
        case PIL_MSG_CONFIG:
            n = on_config(s, f);
            break;
        case PIL_MSG_STEP:
            n = on_step(s, f);
            break;
        case PIL_MSG_RESET:
            n = on_reset(s, f);
            break;
        case PIL_MSG_INJECT:
            n = on_inject(s, f);
            break;
        case PIL_MSG_SUPERVISOR:
            n = on_supervisor(s, f);
            break;
        default:
            n = reply_error(s, f->seq, PIL_ERR_TYPE, f->type);
            break;
        }
    }
    return n;
}

void pil_server_init(pil_server_t *s, const pil_board_t *board)
{
    uint32_t t0;
    uint32_t t1;
    memset(s, 0, sizeof *s);
    s->board = board;
    pil_parser_reset(&s->parser);
    t0 = board->counter_read();
    t1 = board->counter_read();
    s->counter_overhead = board->counter_elapsed(t0, t1);
    note_stack(s);
}

uint32_t pil_server_push(pil_server_t *s, uint8_t byte)
{
    pil_frame_t f;
    uint32_t n = 0u;
    const pil_parse_result_t r = pil_parser_push(&s->parser, byte, &f);
    if (r == PIL_PARSE_FRAME) {
        n = on_frame(s, &f);
    } else if (r == PIL_PARSE_BAD_CRC) {
        n = reply_error(s, f.seq, PIL_ERR_CRC, f.type);
    } else if (r == PIL_PARSE_BAD_LENGTH) {
        n = reply_error(s, f.seq, PIL_ERR_LENGTH, f.type);
    } else {
        /* more bytes needed */
    }
    return n;
}
