"""Test vectors of the PIL wire contract (docs/pil.md), computed independently of both
implementations: the CRC with Python's zlib.crc32, the fields with struct (little-endian,
IEEE 754 binary32). The host link (sil/pil/pil_protocol.cpp) and the firmware's framing
(firmware/src/pil_frame.c, compiled for the host) are both checked against the file.

usage: make_vectors.py OUT            write the vectors
       make_vectors.py --check FILE   exit 1 unless FILE is what this script writes

Line formats (hex without spaces; '-' for an empty payload):
  crc    <data hex> <crc32 hex>
  frame  <name> <type hex> <seq> <payload hex> <frame hex>
  bad    <name> <reason> <bytes hex>       reason: crc | length | sync | flags
  step   <9 floats, comma-separated> <payload hex>   a STEP request payload (dock_input_t order)
  config <method> <index:value,...> <payload hex>
  stepreply <status,reserved,heading,surge,mode,flags,counter,stack_step,stack_max> <payload hex>
"""
import struct
import sys
import zlib

SYNC = b"\xa5\x5a"


def crc(data):
    return zlib.crc32(data) & 0xFFFFFFFF


def frame(ftype, seq, payload, flags=0):
    body = struct.pack("<BBHH", ftype, flags, seq, len(payload)) + payload
    return SYNC + body + struct.pack("<I", crc(body))


def hx(b):
    return b.hex() if b else "-"


def vectors():
    out = ["# PIL wire contract test vectors (tests/pil/make_vectors.py; docs/pil.md). Do not edit."]
    # CRC-32/ISO-HDLC: the catalogue's check value and a few more.
    for data in [b"123456789", b"", b"\x00", b"\xff\xff\xff\xff", bytes(range(256))]:
        out.append("crc %s %08x" % (hx(data), crc(data)))
    # Requests and replies of every type.
    step_in = [-300.0, 10.0, 0.25, 1.125, -0.5, 0.0625, 0.1, 0.2, 1.0]
    step_payload = struct.pack("<9f", *step_in)
    config_pairs = [(0, 0.1), (1, 5.0)]
    config_payload = struct.pack("<BB", 1, len(config_pairs)) + b"".join(struct.pack("<Hf", i, v) for i, v in config_pairs)
    # SUPERVISOR (protocol version 2): the go-around supervisor (1) with two (row, value) pairs
    supervisor_pairs = [(0, 0.1), (6, 2.0)]
    supervisor_payload = struct.pack("<BB", 1, len(supervisor_pairs)) + b"".join(
        struct.pack("<Hf", i, v) for i, v in supervisor_pairs)
    hello_reply = struct.pack("<HHIBBHIII", 2, 240, 25000000, 2, 7, 0, 19, 4096, 180)
    step_reply_fields = (0, 0, -1.5, 0.75, 2, 0x21, 1110, 80, 240)
    step_reply = struct.pack("<hHffiIIII", *step_reply_fields)
    frames = [
        ("hello", 0x01, 1, struct.pack("<H", 2)),
        ("hello_reply", 0x81, 1, hello_reply),
        ("config", 0x02, 2, config_payload),
        ("config_reply", 0x82, 2, struct.pack("<hhH", 0, -1, 2)),
        ("step", 0x03, 3, step_payload),
        ("step_reply", 0x83, 3, step_reply),
        ("reset", 0x04, 65535, b""),
        ("reset_reply", 0x84, 65535, struct.pack("<h", 0)),
        ("inject", 0x05, 0, b"\x03"),
        ("supervisor", 0x06, 5, supervisor_payload),
        ("supervisor_reply", 0x86, 5, struct.pack("<hhH", -2, 6, 13)),
        ("error", 0x7F, 7, struct.pack("<HHBB", 1, 7, 3, 0)),
        ("fault", 0x7E, 9, struct.pack("<8I", 3, 0x10000, 0x40000000, 0, 0, 0x160, 0x4DF, 0x61000000)),
        ("max_payload", 0x03, 4660, bytes((i * 7) & 0xFF for i in range(240))),
    ]
    for name, ftype, seq, payload in frames:
        out.append("frame %s %02x %d %s %s" % (name, ftype, seq, hx(payload), hx(frame(ftype, seq, payload))))
    good = frame(0x03, 3, step_payload)
    bad_crc = bytearray(good)
    bad_crc[10] ^= 0x01  # one payload bit
    out.append("bad payload_bit crc %s" % hx(bytes(bad_crc)))
    bad_crc2 = bytearray(good)
    bad_crc2[-1] ^= 0x80  # one CRC bit
    out.append("bad crc_bit crc %s" % hx(bytes(bad_crc2)))
    # A header that announces 241 payload bytes (one over the maximum).
    out.append("bad too_long length %s" % hx(SYNC + struct.pack("<BBHH", 0x03, 0, 3, 241)))
    out.append("bad no_sync sync %s" % hx(b"\x00" + good))
    out.append("bad half_sync sync %s" % hx(b"\xa5\x00" + good[2:]))
    out.append("bad flags flags %s" % hx(frame(0x03, 3, step_payload, flags=1)))
    # Payloads on their own.
    out.append("step %s %s" % (",".join(repr(v) for v in step_in), hx(step_payload)))
    out.append("config 1 %s %s" % (",".join("%d:%r" % p for p in config_pairs), hx(config_payload)))
    out.append("supervisor 1 %s %s" % (",".join("%d:%r" % p for p in supervisor_pairs), hx(supervisor_payload)))
    out.append("stepreply %s %s" % (",".join(repr(v) for v in step_reply_fields), hx(step_reply)))
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        with open(sys.argv[2]) as f:
            have = f.read()
        if have != vectors():
            print("make_vectors.py: %s differs from the vectors this script computes" % sys.argv[2], file=sys.stderr)
            return 1
        return 0
    if len(sys.argv) == 2:
        with open(sys.argv[1], "w") as f:
            f.write(vectors())
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
