"""Writes the corrupt results logs of the reader contract (docs/sweep.md, "Reading back") and
expected.json, from clean.events and manifest.json beside this script (a 16-run sweep of
dock-sweep-fake: level 1, pgcc + touchdown, 2 x 2 currents +-0.1 m/s, 2 trials, start -40,0,0).

Each fixture is one known edit of the clean log, and its expectation follows from the edit alone:
which events stay valid (every event but the edited one, in file order), where the damaged range
starts and why, or that the log is refused. Both readers are tested against expected.json:
tests/sil/test_results_log.cpp (dock-sweep's reader) and tests/python/test_logio.py (the tools').

    python tests/data/contract/make_fixtures.py     # rewrites the fixtures (needs libdock_tools)
"""

import json
import os
import struct

from libdock_tools._lcm import dock

HERE = os.path.dirname(os.path.abspath(__file__))
CHANNEL = b"RUN_RESULT"


def frames(data):
    out, pos = [], 0
    while pos < len(data):
        _, _, _, cl, dl = struct.unpack_from(">IqqII", data, pos)
        out.append((pos, 28 + cl + dl))
        pos += 28 + cl + dl
    return out


def event(channel, payload, number):
    return struct.pack(">Iqqii", 0xEDA1DA01, number, number, len(channel), len(payload)) + channel + payload


def main():
    clean = open(os.path.join(HERE, "clean.events"), "rb").read()
    ev = frames(clean)
    msgs = [dock.run_result_t.decode(clean[o + 38:o + n]) for o, n in ev]
    keys = [[m.level, m.method_id, m.current_index, m.trial] for m in msgs]
    docked = [i for i, m in enumerate(msgs) if m.outcome == 0]
    assert len(ev) == 16 and docked[0] != 0 and docked[1] > 2

    def without(i):
        return [k for j, k in enumerate(keys) if j != i]

    def with_msg(i, **kw):
        m = dock.run_result_t.decode(clean[ev[i][0] + 38:ev[i][0] + ev[i][1]])
        for k, v in kw.items():
            setattr(m, k, v)
        return clean[:ev[i][0]] + event(CHANNEL, m.encode(), i) + clean[ev[i][0] + ev[i][1]:]

    cases = {}

    def case(name, data, accepted=None, damaged=(), refused=None):
        open(os.path.join(HERE, name + ".events"), "wb").write(data)
        cases[name] = {"refused": refused, "accepted": accepted, "damaged": [list(d) for d in damaged]}

    last = ev[-1][0]
    case("torn-tail", clean[:last + 60], keys[:-1], [(last, "torn event (60 of")])
    case("torn-header", clean[:last + 13], keys[:-1], [(last, "torn event header (13 of 28 bytes)")])
    bad = bytearray(clean)
    bad[ev[3][0]] ^= 0xFF
    case("bad-sync-middle", bytes(bad), without(3), [(ev[3][0], "bad sync word")])
    bad = bytearray(clean)
    bad[ev[5][0] + 24:ev[5][0] + 28] = (5_000_000).to_bytes(4, "big")
    case("bad-length-middle", bytes(bad), without(5), [(ev[5][0], "implausible event lengths")])
    d = docked[1]
    case("outcome-99-middle", with_msg(d, outcome=99), without(d), [(ev[d][0], "outcome code 99 is not 0..7")])
    case("nan-middle", with_msg(d, sim_time_s=float("nan")), without(d), [(ev[d][0], "not finite")])
    case("docked-not-crossed-middle", with_msg(d, throat_crossed=0, throat_time_s=0.0), without(d),
         [(ev[d][0], "a docked run that did not cross both sections")])
    case("start-moved-middle", with_msg(d, start_x_m=-41.0), without(d), [(ev[d][0], "not at the manifest's start")])
    case("trial-beyond-middle", with_msg(d, trial=2), without(d), [(ev[d][0], "is not part of this sweep")])
    plant = event(b"PLANT_TRUTH", dock.plant_truth_t().encode(), 0)
    at = ev[2][0]
    case("foreign-event-middle", clean[:at] + plant + clean[at:], keys, [(at, "event on channel 'PLANT_TRUTH'")])
    case("foreign-first", plant + clean, refused="event on channel 'PLANT_TRUTH', not RUN_RESULT")
    case("outcome-99-first", with_msg(0, outcome=99), refused="outcome code 99 is not 0..7")
    case("torn-only", clean[:50], [], [(0, "torn event (50 of")])
    json.dump(cases, open(os.path.join(HERE, "expected.json"), "w"), indent=1, sort_keys=True)
    print(f"{len(cases)} fixtures written to {HERE}")


if __name__ == "__main__":
    main()
