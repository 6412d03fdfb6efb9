"""LCM on the wire between processes (docs/sil-loop.md, "Three ways a run's messages travel").

usage: wire_runs.py GROUP --dock-sim PATH --dock-vehicle PATH --types DIR --work DIR [--lcm-jar JAR]

Every process of a group runs inside a private network namespace that holds only loopback
(`unshare -n`, `ip link set lo up`, and a multicast route on lo for udpm): nothing the runs send
can leave the machine. The script re-executes itself there (exit 77, skipped, when the namespace
cannot be made) and refuses to go on if the namespace has any interface but lo.

Groups (one ctest each):
  cli      the new options' usage errors and a URL LCM refuses (no traffic)
  live     a live run on udpm received in full by a subscriber process (every event of the run's
           log, same channel, same bytes, same order); the tap leaves the log byte-identical
  split    the split run (dock-vehicle + dock-sim --vehicle external, udpm) against the
           in-process run for three laws at Level 2: same summary, byte-identical logs, and the
           wall time of each
  faults   no vehicle, no plant, a vehicle running another law or settings, the vehicle killed
           mid-run and the plant killed mid-run: each its outcome or exit status and message, in
           bounded time
  tcpq     LCM's TCP hub from lcm.jar: a live run as fast as it goes received in full, and a split
           run equal to the in-process run
  pil      dock-vehicle --pil: the split run with the law on the Cortex-M4F firmware equals the
           in-process PIL run; a firmware that never answers ends both as link_fault at t = 0
  java     the Java classes of lcmtypes/ (dock_lcmtypes.jar) decode a run's log: every event,
           encoded back to its bytes, the same counts and RUN_RESULT as Python's reader (no traffic)
"""

import argparse
import os
import re
import socket
import subprocess
import sys
import tempfile
import time

NETNS_ENV = "LIBDOCK_WIRE_NETNS"
SKIP = 77
UDPM = "udpm://239.255.76.67:7667?ttl=0"
# A recording subscriber's own URL: the same group with a 4 MiB socket buffer (the namespace's
# net.core.rmem_max allows it), so that a busy moment on the shared machine does not drop datagrams.
UDPM_RECORDER = UDPM + "&recv_buf_size=4194304"
TCPQ_PORT = 7700
TCPQ = "tcpq://127.0.0.1:%d" % TCPQ_PORT
# Slack on every wall-clock bound: the machine is shared and loaded.
SLACK_S = 5.0


def fail(msg):
    print("wire_runs.py: FAIL: " + msg, file=sys.stderr)
    sys.exit(1)


def enter_private_network():
    """Re-executes this script inside `unshare -n` with lo up (and multicast routed to lo)."""
    if os.environ.get(NETNS_ENV) == "1":
        names = sorted(name for _, name in socket.if_nameindex())
        if names != ["lo"]:
            fail("not in a private network namespace (interfaces %s): refusing to send LCM traffic" % names)
        return
    probe = subprocess.run(["unshare", "-n", "true"], capture_output=True, text=True)
    if probe.returncode != 0:
        print("wire_runs.py: skipped: a private network namespace is needed (unshare -n, as root): "
              + probe.stderr.strip(), file=sys.stderr)
        sys.exit(SKIP)
    os.environ[NETNS_ENV] = "1"
    script = 'ip link set lo up && ip route add 224.0.0.0/4 dev lo && exec "$0" "$@"'
    os.execvp("unshare", ["unshare", "-n", "sh", "-c", script, sys.executable, os.path.abspath(__file__)]
              + sys.argv[1:])


class Env:
    def __init__(self, args):
        self.sim = args.dock_sim
        self.vehicle = args.dock_vehicle
        self.types = args.types
        self.work = args.work
        self.jar = args.lcm_jar
        self.java_classes = args.java_classes
        self.pil_mute = args.pil_mute
        os.makedirs(self.work, exist_ok=True)

    def path(self, name):
        return os.path.join(self.work, "%d-%s" % (os.getpid(), name))


def summary_without_wall(text):
    line = text.strip().splitlines()[0]
    return re.sub(r" wall_time=\S+ s", "", line)


def run(cmd, timeout=300, expect=None):
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    wall = time.monotonic() - t0
    if expect is not None and p.returncode != expect:
        fail("%s: exit %d (want %d)\nstdout: %s\nstderr: %s" % (" ".join(cmd), p.returncode, expect, p.stdout,
                                                                p.stderr))
    return p, wall


def start(cmd):
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def finish(proc, timeout, what):
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, err = proc.communicate()
        fail("%s did not end within %.0f s\nstdout: %s\nstderr: %s" % (what, timeout, out, err))
    return proc.returncode, out, err


def log_events(path):
    import lcm
    log = lcm.EventLog(path, "r")
    events = [(e.channel, bytes(e.data)) for e in log]
    log.close()
    return events


SUBSCRIBER = r'''
import sys, time, pickle, lcm
url, out_path, limit_s = sys.argv[1], sys.argv[2], float(sys.argv[3])
lc = lcm.LCM(url)
got, state = [], {"ping": False, "done": False}
def on_msg(channel, data):
    if channel == "WIRE_TEST_PING":
        state["ping"] = True
        return
    got.append((channel, bytes(data)))
    if channel == "RUN_RESULT":
        state["done"] = True
sub = lc.subscribe(".*", on_msg)
sub.set_queue_capacity(0)
t0 = time.monotonic()
while not state["ping"]:  # our own ping back: the transport delivers to us
    lc.publish("WIRE_TEST_PING", b"ping")
    lc.handle_timeout(100)
    if time.monotonic() - t0 > 20:
        sys.exit("subscriber: no ping came back")
print("ready", flush=True)
t0 = time.monotonic()
while not state["done"] and time.monotonic() - t0 < limit_s:
    lc.handle_timeout(200)
pickle.dump(got, open(out_path, "wb"))
print("received %d" % len(got), flush=True)
'''


def start_subscriber(env, url, out_path, limit_s):
    p = subprocess.Popen([sys.executable, "-c", SUBSCRIBER, url, out_path, str(limit_s)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=dict(os.environ, PYTHONPATH=env.types))
    line = p.stdout.readline()
    if line.strip() != "ready":
        p.kill()
        fail("subscriber did not start: %r %s" % (line, p.stderr.read()))
    return p


def check_live(env, url, extra, label, subscriber_url=None):
    """A live run received in full by a subscriber in another process."""
    import pickle
    log = env.path("live-%s.lcmlog" % label.split(",")[0])
    got_path = env.path("live-%s.pickle" % label.split(",")[0])
    sub = start_subscriber(env, subscriber_url or url, got_path, 300)
    cmd = [env.sim, "--method", "cross-track", "--level", "2", "--current", "0.2,-0.3", "--trial", "7",
           "--start", "-60,0,0", "--log", log, "--zero-wall-time", "--lcm-url", url] + extra
    p, wall = run(cmd, expect=0)
    code, out, err = finish(sub, 60, "the subscriber")
    if code != 0:
        fail("subscriber exit %d: %s" % (code, err))
    got = pickle.load(open(got_path, "rb"))
    want = log_events(log)
    wire_line = [ln for ln in p.stdout.splitlines() if ln.startswith("wire: ")]
    if len(wire_line) != 1:
        fail("no wire: line in %r" % p.stdout)
    sent = int(re.search(r"sent=(\d+) messages", wire_line[0]).group(1))
    if sent != len(want):
        fail("%s: dock-sim says it sent %d messages, its log holds %d events" % (label, sent, len(want)))
    if len(got) != len(want):
        fail("%s: the subscriber got %d messages, the log holds %d events" % (label, len(got), len(want)))
    for i, (g, w) in enumerate(zip(got, want)):
        if g != w:
            fail("%s: message %d differs: %s (%d bytes) vs the log's %s (%d bytes)"
                 % (label, i, g[0], len(g[1]), w[0], len(w[1])))
    nbytes = sum(len(d) for _, d in want)
    print("  %s: %d messages (%d bytes of payload) received in full, in order; %s"
          % (label, len(got), nbytes, wire_line[0]))
    return log


def group_cli(env):
    cases = [
        ([env.sim, "--method", "pgcc", "--vehicle", "external"], 2, "--vehicle external: needs --lcm-url"),
        ([env.sim, "--method", "pgcc", "--vehicle", "outside", "--lcm-url", "memq://"], 2, "--vehicle"),
        ([env.sim, "--method", "pgcc", "--lcm-url", "memq://", "--realtime", "0"], 2, "--realtime"),
        ([env.sim, "--method", "pgcc", "--lcm-url", "memq://", "--realtime", "x"], 2, "--realtime"),
        ([env.sim, "--method", "pgcc", "--lcm-url="], 2, "--lcm-url"),
        ([env.sim, "--method", "pgcc", "--vehicle", "external", "--lcm-url", "memq://", "--pil"], 2,
         "dock-vehicle --pil"),
        ([env.sim, "--method", "pgcc", "--lcm-url", "memq://", "--peer-timeout", "0"], 2, "--peer-timeout"),
        ([env.sim, "--method", "pgcc", "--lcm-url", "nosuch://x", "--start", "-10,0,0"], 3,
         "LCM refused the URL 'nosuch://x'"),
        ([env.vehicle], 2, "--method is required"),
        ([env.vehicle, "--method", "pgcc"], 2, "--lcm-url is required"),
        ([env.vehicle, "--method", "pgcc", "--lcm-url", "memq://", "--set", "pure-pursuit.lookahead_m=20"], 2,
         "not a parameter of --method pgcc"),
        ([env.vehicle, "--method", "nosuch", "--lcm-url", "memq://"], 2, "--method"),
        ([env.vehicle, "--method", "pgcc", "--lcm-url", "nosuch://x"], 3, "LCM refused the URL"),
    ]
    for cmd, code, text in cases:
        p, _ = run(cmd, timeout=60, expect=code)
        if text not in p.stderr or len(p.stderr.strip().splitlines()) > 2:
            fail("%s: stderr %r lacks %r or is not one line (+ the help hint)" % (" ".join(cmd), p.stderr, text))
    # --realtime without a value: factor 1 (a short run: 2 s simulated, about 2 s of wall time)
    p, wall = run([env.sim, "--method", "pgcc", "--start", "-10,0,0", "--time-limit", "2", "--realtime",
                   "--lcm-url", "memq://"], timeout=60, expect=0)
    if not 1.8 <= wall <= 2.0 + SLACK_S:
        fail("--realtime (factor 1) took %.2f s for 2 s of simulated time" % wall)
    for prog in (env.sim, env.vehicle):
        p, _ = run([prog, "--help"], timeout=60, expect=0)
        for opt in ("--lcm-url", "--connect-timeout", "--peer-timeout") + (("--realtime", "--vehicle")
                                                                          if prog == env.sim else ("--pil",)):
            if opt not in p.stdout:
                fail("%s --help does not list %s" % (prog, opt))
    print("  %d usage cases, --realtime 1: 2 s simulated in %.2f s, --help lists the options" % (len(cases), wall))


def group_live(env):
    log_tap = check_live(env, UDPM, ["--realtime", "20"], "udpm, --realtime 20", UDPM_RECORDER)
    plain = env.path("plain.lcmlog")
    run([env.sim, "--method", "cross-track", "--level", "2", "--current", "0.2,-0.3", "--trial", "7",
         "--start", "-60,0,0", "--log", plain, "--zero-wall-time"], expect=0)
    if open(plain, "rb").read() != open(log_tap, "rb").read():
        fail("the log with the live tap differs from the log without it")
    print("  the log with the live tap is byte-identical to the log without it")


def split_pair(env, url, method, level, current, trial, extra_sim=(), extra_vehicle=(), label=""):
    """The in-process run and the split run of one identity: summaries, logs, wall times."""
    base = [env.sim, "--method", method, "--level", str(level), "--current", current, "--trial", str(trial),
            "--start", "-60,0,0", "--zero-wall-time"]
    log_a = env.path("inproc-%s-%s.lcmlog" % (method, label))
    log_b = env.path("split-%s-%s.lcmlog" % (method, label))
    pa, wall_a = run(base + ["--log", log_a] + list(extra_sim), expect=0)
    veh = start([env.vehicle, "--lcm-url", url, "--method", method, "--connect-timeout", "60"] + list(extra_vehicle))
    pb, wall_b = run(base + ["--log", log_b, "--vehicle", "external", "--lcm-url", url, "--connect-timeout", "60"],
                     expect=0)
    code, vout, verr = finish(veh, 60, "dock-vehicle")
    if code != 0:
        fail("dock-vehicle exit %d: %s" % (code, verr))
    sa, sb = summary_without_wall(pa.stdout), summary_without_wall(pb.stdout)
    if sa != sb:
        fail("%s: split run %r differs from the in-process run %r" % (method, sb, sa))
    outcome = re.search(r"outcome=(\w+)", sa).group(1)
    if ("outcome=%s " % outcome) not in vout:
        fail("dock-vehicle's summary %r does not report the outcome %s" % (vout, outcome))
    a, b = open(log_a, "rb").read(), open(log_b, "rb").read()
    if a != b:
        fail("%s: the split run's log (%d bytes) is not byte-identical to the in-process log (%d bytes)"
             % (method, len(b), len(a)))
    ticks = re.search(r"ticks=(\d+)", pb.stdout).group(1)
    print("  %-12s L%d %s t%d %s: %s, logs byte-identical (%d bytes), %s ticks; wall %.3f s in-process, "
          "%.3f s split (ratio %.1f)" % (method, level, current, trial, label, outcome, len(a), ticks, wall_a, wall_b,
                                        wall_b / wall_a if wall_a > 0 else float("nan")))


def group_split(env):
    for method, current, trial in (("cross-track", "0.2,-0.3", 7), ("sliding-path", "0.1,-0.2", 3),
                                   ("pgcc", "-0.1,0.3", 8)):
        split_pair(env, UDPM, method, 2, current, trial, label="udpm")


def expect_lines(text, pattern, what):
    if not re.search(pattern, text):
        fail("%s: %r does not match %r" % (what, text, pattern))


def group_faults(env):
    # no vehicle on the wire: the plant gives up after its connect timeout, before the run
    p, wall = run([env.sim, "--method", "pgcc", "--vehicle", "external", "--lcm-url", UDPM, "--connect-timeout",
                   "0.5"], timeout=60, expect=3)
    expect_lines(p.stderr, r"no vehicle answered SIM_START on udpm://\S+ within 500 ms", "no vehicle")
    if wall > 0.5 + SLACK_S:
        fail("no vehicle: %.2f s" % wall)
    print("  no vehicle: exit 3 after %.2f s: %s" % (wall, p.stderr.strip()))
    # no plant: the vehicle gives up after its connect timeout
    p, wall = run([env.vehicle, "--method", "pgcc", "--lcm-url", UDPM, "--connect-timeout", "0.5"], timeout=60,
                  expect=4)
    expect_lines(p.stderr, r"no SIM_START on udpm://\S+ within 500 ms", "no plant")
    if wall > 0.5 + SLACK_S:
        fail("no plant: %.2f s" % wall)
    print("  no plant: exit 4 after %.2f s: %s" % (wall, p.stderr.strip()))
    # a vehicle that runs another law, or other settings: refused before the run, both say why
    for vehicle_args, reason in ((["--method", "pgcc"], r"the run asks for method cross-track \(id 3\), this "
                                                        r"vehicle runs pgcc \(id 2\)"),
                                 (["--method", "cross-track", "--set", "cross-track.kp_rad_per_m=0.25"],
                                  r"the run asks for law settings '', this vehicle has 'cross-track.kp_rad_per_m=0.25'")):
        veh = start([env.vehicle, "--lcm-url", UDPM, "--connect-timeout", "30"] + vehicle_args)
        time.sleep(0.2)
        if veh.poll() is not None:
            fail("dock-vehicle %s ended at once: %s" % (vehicle_args, veh.communicate()))
        p, wall = run([env.sim, "--method", "cross-track", "--vehicle", "external", "--lcm-url", UDPM,
                       "--connect-timeout", "30"], timeout=60, expect=3)
        code, vout, verr = finish(veh, 30, "dock-vehicle")
        expect_lines(p.stderr, "refused the run: " + reason, "refused (plant)")
        expect_lines(verr, "refused the run: " + reason, "refused (vehicle)")
        if code != 3:
            fail("refused: dock-vehicle exit %d" % code)
        print("  refused: both exit 3: %s" % verr.strip())
    kill_vehicle(env)
    kill_plant(env)


def wait_for_ticks(proc_start, seconds):
    time.sleep(max(0.0, seconds - (time.monotonic() - proc_start)))


def kill_vehicle(env):
    """The vehicle process killed mid-run: the plant ends the run as vehicle_lost within its timeout."""
    import lcm
    sys.path.insert(0, env.types)
    from dock import run_result_t
    log = env.path("kill-vehicle.lcmlog")
    veh = start([env.vehicle, "--lcm-url", UDPM, "--method", "pure-pursuit", "--connect-timeout", "30"])
    t0 = time.monotonic()
    sim = start([env.sim, "--method", "pure-pursuit", "--start", "-100,0,0", "--vehicle", "external", "--lcm-url",
                 UDPM, "--realtime", "10", "--peer-timeout", "1000", "--connect-timeout", "30", "--log", log])
    wait_for_ticks(t0, 2.0)
    if veh.poll() is not None or sim.poll() is not None:
        fail("kill vehicle: a process ended before the kill: %s %s" % (veh.communicate(), sim.communicate()))
    veh.kill()
    t_kill = time.monotonic()
    veh.wait()
    code, out, err = finish(sim, 1.0 + SLACK_S + 10, "dock-sim after the vehicle was killed")
    after = time.monotonic() - t_kill
    if code != 0:
        fail("kill vehicle: dock-sim exit %d: %s" % (code, err))
    expect_lines(out, r"outcome=vehicle_lost ", "kill vehicle (summary)")
    expect_lines(err, r"dock-sim: vehicle lost at t = \d+\.\d+ s: no reply to tick \d+ \(t = \d+\.\d+ s\) within "
                      r"1000 ms", "kill vehicle (stderr)")
    if after > 1.0 + SLACK_S:
        fail("kill vehicle: dock-sim ended %.2f s after the kill (timeout 1 s)" % after)
    events = log_events(log)
    if events[-1][0] != "RUN_RESULT":
        fail("kill vehicle: the log's last event is %s" % events[-1][0])
    r = run_result_t.decode(events[-1][1])
    if r.outcome != 6 or r.outcome_name != "vehicle_lost" or not 5.0 < r.sim_time_s < 100.0:
        fail("kill vehicle: RUN_RESULT outcome %d %s at %.2f s" % (r.outcome, r.outcome_name, r.sim_time_s))
    print("  vehicle killed at %.1f s of wall time: vehicle_lost at t = %.2f s, %.2f s after the kill; %s"
          % (t_kill - t0, r.sim_time_s, after, err.strip()))


def kill_plant(env):
    """The plant process killed mid-run: the vehicle exits 4 (plant lost) within its timeout."""
    veh = start([env.vehicle, "--lcm-url", UDPM, "--method", "pure-pursuit", "--connect-timeout", "30",
                 "--peer-timeout", "1000"])
    t0 = time.monotonic()
    sim = start([env.sim, "--method", "pure-pursuit", "--start", "-100,0,0", "--vehicle", "external", "--lcm-url",
                 UDPM, "--realtime", "10", "--connect-timeout", "30"])
    wait_for_ticks(t0, 2.0)
    if veh.poll() is not None or sim.poll() is not None:
        fail("kill plant: a process ended before the kill")
    sim.kill()
    t_kill = time.monotonic()
    sim.wait()
    code, out, err = finish(veh, 1.0 + SLACK_S + 10, "dock-vehicle after the plant was killed")
    after = time.monotonic() - t_kill
    if code != 4:
        fail("kill plant: dock-vehicle exit %d (want 4): %s" % (code, err))
    expect_lines(err, r"dock-vehicle: the plant stopped: no SIM_STEP within 10\d\d ms after tick \d+ \(\d+ ticks "
                      r"served\)", "kill plant")
    if after > 1.0 + SLACK_S:
        fail("kill plant: dock-vehicle ended %.2f s after the kill" % after)
    print("  plant killed at %.1f s of wall time: dock-vehicle exit 4, %.2f s after the kill: %s"
          % (t_kill - t0, after, err.strip()))


def start_hub(env):
    if not env.jar:
        fail("the tcpq group needs --lcm-jar")
    hub = subprocess.Popen(["java", "-cp", env.jar, "lcm.lcm.TCPService", str(TCPQ_PORT)],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while True:
        try:
            socket.create_connection(("127.0.0.1", TCPQ_PORT), timeout=1).close()
            return hub
        except OSError:
            if hub.poll() is not None or time.monotonic() - t0 > 60:
                hub.kill()
                fail("the LCM TCP hub did not start: %s" % hub.stderr.read())
            time.sleep(0.1)


def group_tcpq(env):
    hub = start_hub(env)
    try:
        check_live(env, TCPQ, [], "tcpq, as fast as it goes")
        split_pair(env, TCPQ, "touchdown", 2, "-0.4,0.2", 1, label="tcpq")
    finally:
        hub.kill()
        hub.wait()


def group_pil(env):
    split_pair(env, UDPM, "touchdown", 1, "0,0.3", 0, extra_sim=["--pil"], extra_vehicle=["--pil"], label="pil")
    # A firmware that boots and never answers: the law's start-up times out (5 s) on the first
    # tick, in one process and in the vehicle process alike (the first tick waits the connect
    # timeout, 10 s, not the 2 s reply timeout, for that start-up).
    if not env.pil_mute:
        fail("the pil group needs --pil-mute")
    base = [env.sim, "--method", "touchdown", "--start", "-60,0,0", "--zero-wall-time"]
    pa, _ = run(base + ["--pil", env.pil_mute], timeout=120, expect=0)
    veh = start([env.vehicle, "--lcm-url", UDPM, "--method", "touchdown", "--pil", env.pil_mute,
                 "--connect-timeout", "60"])
    pb, wall = run(base + ["--vehicle", "external", "--lcm-url", UDPM], timeout=120, expect=0)
    code, vout, verr = finish(veh, 60, "dock-vehicle")
    sa, sb = summary_without_wall(pa.stdout), summary_without_wall(pb.stdout)
    if sa != sb or "outcome=link_fault " not in sa or "sim_time=0.00 s" not in sa:
        fail("mute firmware: split %r, in one process %r" % (sb, sa))
    expect_lines(pb.stderr, r"dock-sim: link fault at t = 0\.00 s: the vehicle's PIL link failed: PIL: no reply to HELLO",
                 "mute firmware (plant)")
    if code != 0 or "outcome=link_fault" not in vout or "link_fault: " not in vout:
        fail("mute firmware: dock-vehicle exit %d: %s %s" % (code, vout, verr))
    print("  a mute firmware: link_fault at t = 0 in both, the split run in %.2f s: %s"
          % (wall, pb.stderr.strip()))


def group_java(env):
    import struct
    from dock import run_result_t
    if not (env.jar and env.java_classes):
        fail("the java group needs --lcm-jar and --java-classes")
    log = env.path("java.lcmlog")
    p, _ = run([env.sim, "--method", "sideslip", "--level", "2", "--current", "0.3,0.3", "--trial", "2", "--start",
                "-60,0,0", "--log", log, "--zero-wall-time"], expect=0)
    cp = os.pathsep.join([env.jar, env.java_classes])
    j, wall = run(["java", "-cp", cp, "LogReader", log], timeout=120, expect=0)
    events = log_events(log)
    counts = {}
    for channel, _ in events:
        counts[channel] = counts.get(channel, 0) + 1
    r = run_result_t.decode(events[-1][1])
    bits = lambda v: struct.pack(">d", v).hex()
    want = ["channel %s %d" % (c, counts[c]) for c in sorted(counts)]
    want.append("run_result method=%s outcome=%s mouth_crossed=%d mouth_nose_y_m=%s mouth_heading_rad=%s "
                "sim_time_s=%s" % (r.method, r.outcome_name, r.mouth_crossed, bits(r.mouth_nose_y_m),
                                   bits(r.mouth_heading_rad), bits(r.sim_time_s)))
    if j.stdout.splitlines() != want:
        fail("the Java reader printed\n%s\nPython's reader reads\n%s" % (j.stdout, "\n".join(want)))
    if ("outcome=%s " % r.outcome_name) not in p.stdout:
        fail("dock-sim printed %r, the log's RUN_RESULT says %s" % (p.stdout, r.outcome_name))
    print("  the Java classes decode all %d events of %d channels and encode them back to their bytes; counts and "
          "RUN_RESULT equal Python's (java %.2f s)" % (len(events), len(counts), wall))


GROUPS = {"cli": group_cli, "live": group_live, "split": group_split, "faults": group_faults, "tcpq": group_tcpq,
          "pil": group_pil, "java": group_java}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("group", choices=sorted(GROUPS))
    ap.add_argument("--dock-sim", required=True)
    ap.add_argument("--dock-vehicle", required=True)
    ap.add_argument("--types", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--lcm-jar", default="")
    ap.add_argument("--pil-mute", default="", help="the PIL test image that boots and never answers")
    ap.add_argument("--java-classes", default="", help="class path of dock_lcmtypes.jar and LogReader.class")
    args = ap.parse_args()
    enter_private_network()
    sys.path.insert(0, args.types)
    env = Env(args)
    print("wire_runs.py %s (network namespace: %s)" % (args.group, ", ".join(n for _, n in socket.if_nameindex())))
    GROUPS[args.group](env)
    print("wire_runs.py %s: OK" % args.group)


if __name__ == "__main__":
    main()
