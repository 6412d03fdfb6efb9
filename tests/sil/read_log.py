"""Reads a dock-sim event log back with Python's lcm.EventLog (the analysis tools' reader) and
plays it with lcm-logplayer (onto a private memq:// URL: no network).

usage: read_log.py DOCK_SIM LCMTYPES_PYTHON_DIR WORK_DIR
Runs one short Level 2 run with --log, then checks: the file opens with lcm.EventLog, the
timestamps are simulated time (start at 0, non-decreasing, the last equals sim_time), every
channel of the loop is present, RUN_RESULT is the last event and decodes with the generated
dock.run_result_t to the outcome dock-sim printed; lcm-logplayer -v plays every event, RUN_RESULT
last. Exit 0 on success, 1 with a message otherwise.
"""
import os
import subprocess
import sys


def fail(msg):
    print("read_log.py: " + msg, file=sys.stderr)
    sys.exit(1)


def main():
    if len(sys.argv) != 4:
        fail("usage: read_log.py DOCK_SIM LCMTYPES_PYTHON_DIR WORK_DIR")
    dock_sim, types_dir, work = sys.argv[1:]
    sys.path.insert(0, types_dir)
    import lcm
    from dock import run_result_t

    path = os.path.join(work, "read_log_py_%d.lcmlog" % os.getpid())
    out = subprocess.run([dock_sim, "--method", "sliding-path", "--level", "2", "--current", "0.1,0.2",
                          "--start", "-30,0,0", "--log", path, "--zero-wall-time"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        fail("dock-sim exit %d: %s" % (out.returncode, out.stderr))
    player = os.path.join(os.path.dirname(os.path.dirname(lcm.__file__)), "bin", "lcm-logplayer")
    try:
        log = lcm.EventLog(path, "r")
        events = [(e.timestamp, e.channel, e.data) for e in log]
        log.close()
        played = subprocess.run([player, "-v", "-s", "10000", "-l", "memq://", path], capture_output=True,
                                text=True, timeout=120)
    finally:
        if os.path.exists(path):
            os.remove(path)
    if len(events) < 100:
        fail("only %d events" % len(events))
    if events[0][0] != 0:
        fail("first timestamp %d, want 0 (simulated time)" % events[0][0])
    for (t0, _, _), (t1, _, _) in zip(events, events[1:]):
        if t1 < t0:
            fail("timestamps go backwards: %d -> %d" % (t0, t1))
    channels = {c for _, c, _ in events}
    want = {"NAV_ESTIMATE", "PLANT_TRUTH", "USBL_FIX", "DVL", "AHRS_DEPTH", "GUIDANCE_REF", "THRUSTER_CMD",
            "THRUSTERS", "RUN_RESULT"}
    if not want <= channels:
        fail("missing channels: %s" % sorted(want - channels))
    t_last, chan_last, data_last = events[-1]
    if chan_last != "RUN_RESULT":
        fail("last event on %s, want RUN_RESULT" % chan_last)
    r = run_result_t.decode(data_last)
    if ("outcome=%s" % r.outcome_name) not in out.stdout:
        fail("RUN_RESULT outcome %s does not match dock-sim's line: %s" % (r.outcome_name, out.stdout))
    if t_last != round(r.sim_time_s * 1e6):
        fail("RUN_RESULT stamped %d, sim_time_s %.6f" % (t_last, r.sim_time_s))
    if r.wall_time_s != 0.0:
        fail("wall_time_s %r with --zero-wall-time" % r.wall_time_s)
    lines = [ln for ln in played.stdout.splitlines() if " Channel " in ln]
    if played.returncode != 0:
        fail("lcm-logplayer exit %d: %s" % (played.returncode, played.stderr))
    if len(lines) != len(events):
        fail("lcm-logplayer played %d events, lcm.EventLog read %d" % (len(lines), len(events)))
    if "RUN_RESULT" not in lines[-1]:
        fail("lcm-logplayer's last event: %s" % lines[-1])
    print("read_log.py: %d events, %d channels, outcome %s" % (len(events), len(channels), r.outcome_name))


if __name__ == "__main__":
    main()
