/**
 * @file pil_wire.h
 * @brief The processor-in-the-loop wire contract (docs/pil.md): frame layout, message types,
 *        payload sizes, error codes and injectable faults. C99, no code: the firmware
 *        (firmware/src) and the host link (sil/pil/pil_protocol.cpp) each implement it and are
 *        tested against the same frames (tests/pil/vectors.txt).
 *
 * Frame (all multi-byte fields little-endian, floats IEEE 754 binary32):
 *   offset 0  u8   sync 0xA5
 *          1  u8   sync 0x5A
 *          2  u8   type (PIL_MSG_*)
 *          3  u8   flags, 0 (a frame with flags != 0 is refused: PIL_ERR_FLAGS)
 *          4  u16  sequence number
 *          6  u16  payload length L, 0..PIL_MAX_PAYLOAD
 *          8  L    payload
 *        8+L  u32  CRC-32 of bytes 2 .. 8+L-1 (type through the payload's last byte)
 * CRC-32: the ISO-HDLC / zlib CRC (polynomial 0x04C11DB7, reflected: 0xEDB88320, initial value
 * 0xFFFFFFFF, final XOR 0xFFFFFFFF); check value CRC("123456789") = 0xCBF43926.
 */
#ifndef DOCK_PIL_WIRE_H
#define DOCK_PIL_WIRE_H

/* Version 2 adds PIL_MSG_SUPERVISOR (the go-around supervisor around the law); the frame is
 * unchanged. The firmware speaks only its own version (PIL_ERR_VERSION otherwise). */
#define PIL_PROTOCOL_VERSION 2u

#define PIL_SYNC0        0xA5u
#define PIL_SYNC1        0x5Au
#define PIL_HEADER_BYTES 8u
#define PIL_CRC_BYTES    4u
#define PIL_MAX_PAYLOAD  240u
#define PIL_MAX_FRAME    (PIL_HEADER_BYTES + PIL_MAX_PAYLOAD + PIL_CRC_BYTES)
#define PIL_CRC32_CHECK  0xCBF43926u /**< CRC-32 of the nine ASCII bytes "123456789" */

/* Message types. A request from the host has the high bit clear; the firmware answers with the
 * request's type | PIL_MSG_REPLY and the request's sequence number, or with PIL_MSG_ERROR. */
#define PIL_MSG_REPLY      0x80u
#define PIL_MSG_HELLO      0x01u /**< host: u16 protocol version */
#define PIL_MSG_CONFIG     0x02u /**< host: u8 method, u8 n, n x (u16 parameter index, f32 value) */
#define PIL_MSG_STEP       0x03u /**< host: dock_input_t, 9 x f32 in field order */
#define PIL_MSG_RESET      0x04u /**< host: empty */
#define PIL_MSG_INJECT     0x05u /**< host: u8 fault (PIL_FAULT_*), taking effect at the next STEP */
#define PIL_MSG_SUPERVISOR 0x06u /**< host, after CONFIG: u8 PIL_SUPERVISOR_*, u8 n, n x (u16 index, f32) */
#define PIL_MSG_FAULT      0x7Eu /**< firmware, unsolicited: a processor fault report (then silence) */
#define PIL_MSG_ERROR      0x7Fu /**< firmware: a request it refused (u16 code, u16 expected seq, u8 type, u8 0) */

/* Payload lengths [bytes]. */
#define PIL_LEN_HELLO            2u
#define PIL_LEN_HELLO_REPLY      24u
#define PIL_LEN_CONFIG_HEAD      2u
#define PIL_LEN_CONFIG_PAIR      6u
#define PIL_MAX_CONFIG_PAIRS     ((PIL_MAX_PAYLOAD - PIL_LEN_CONFIG_HEAD) / PIL_LEN_CONFIG_PAIR) /* 39 */
#define PIL_LEN_CONFIG_REPLY     6u
#define PIL_LEN_STEP             36u
#define PIL_LEN_STEP_REPLY       32u
#define PIL_LEN_RESET            0u
#define PIL_LEN_RESET_REPLY      2u
#define PIL_LEN_INJECT           1u
#define PIL_LEN_INJECT_REPLY     1u
#define PIL_LEN_SUPERVISOR_HEAD  2u
#define PIL_LEN_SUPERVISOR_REPLY 6u
#define PIL_LEN_FAULT            32u
#define PIL_LEN_ERROR            6u

/* Supervisors of a SUPERVISOR request: none (the law alone, as after every CONFIG) or the
 * go-around supervisor (libdock/go_around.h) with every row of its table. */
#define PIL_SUPERVISOR_NONE      0u
#define PIL_SUPERVISOR_GO_AROUND 1u

/* Counter kinds of the HELLO reply: what a STEP reply's counter field counts. */
#define PIL_COUNTER_DWT_CYCLES    1u /**< DWT CYCCNT: core clock cycles */
#define PIL_COUNTER_SYSTICK_TICKS 2u /**< SysTick on the processor clock, down-counting, 24 bits */

/* Error codes of a PIL_MSG_ERROR frame: X(name, value, text). */
#define PIL_ERROR_CODES(X)                                                                                             \
    X(PIL_ERR_CRC, 1, "bad CRC")                                                                                       \
    X(PIL_ERR_LENGTH, 2, "payload length over the maximum or wrong for the type")                                      \
    X(PIL_ERR_TYPE, 3, "unknown message type")                                                                         \
    X(PIL_ERR_SEQUENCE, 4, "sequence number is not the previous one + 1")                                              \
    X(PIL_ERR_NOT_CONFIGURED, 5, "STEP, RESET or SUPERVISOR before a successful CONFIG")                               \
    X(PIL_ERR_CONFIG, 6,                                                                                               \
      "CONFIG or SUPERVISOR names an unknown method or supervisor, an index twice or not every index")                 \
    X(PIL_ERR_FLAGS, 7, "flags byte is not 0")                                                                         \
    X(PIL_ERR_VERSION, 8, "unsupported protocol version")                                                              \
    X(PIL_ERR_INJECT, 9, "unknown fault to inject")

#define PIL_ERROR_ENUM_ROW(name, value, text) name = value,
typedef enum { PIL_ERROR_CODES(PIL_ERROR_ENUM_ROW) PIL_ERR_NONE = 0 } pil_error_code_t;
#undef PIL_ERROR_ENUM_ROW

/* Faults the firmware can be told to commit at the next STEP (tests of the link). */
#define PIL_FAULT_CORRUPT_REPLY  1u /**< the STEP reply's CRC is inverted */
#define PIL_FAULT_HANG           2u /**< the firmware stops answering (loops with nothing sent) */
#define PIL_FAULT_HARDFAULT      3u /**< an undefined instruction: the fault handler sends PIL_MSG_FAULT */
#define PIL_FAULT_WRONG_SEQUENCE 4u /**< the STEP reply carries the request's sequence number + 1 */
#define PIL_FAULT_LAST           4u

#endif /* DOCK_PIL_WIRE_H */
