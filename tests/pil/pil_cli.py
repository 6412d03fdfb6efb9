"""The processor-in-the-loop options of the two programs (docs/pil.md).

usage: pil_cli.py DOCK_SIM DOCK_SWEEP LCMTYPES_PYTHON_DIR WORK_DIR FIRMWARE MUTE_FIRMWARE
Checks:
  - dock-sim --help and dock-sweep --help list --pil;
  - dock-sim --pil: exit 0, the summary line equal to the host run's but for wall_time, and a
    "pil:" line with the step count, instructions per step and the stack figures;
  - dock-sim --pil=/nonexistent/image.elf: a usage error (exit 2) naming the image;
  - dock-sweep --pil over 4 runs and the same sweep on the host: every result with the same
    identity and outcome, entrance values within 1e-6;
  - an image that is not an ARM ELF executable (a text file, a directory) refused by both programs
    before any run (exit 2, nothing created; it ran every run as guidance_fault);
  - the PIL sweep's manifest records the image's SHA-256 (checked with hashlib), and a resume with
    another image is refused naming both digests (exit 3, nothing changed; it ran nothing and
    called the sweep finished);
  - dock-sim --pil FIRMWARE --log FIRMWARE (the log over its input, directly or as a hard link):
    refused, exit 2, the image unchanged;
  - dock-sweep --pil --supervisor go-around (pure pursuit going around twice in (0.3, 0.4) m/s,
    PGCC committing at once) against the same sweep on the host: the same runs, outcomes, attempts
    and entrance values within 1e-6; the manifest records the supervisor and the image's SHA-256;
    the sweep killed (SIGKILL) after its first result and run again by the same command finishes
    the other run only; once more, it runs nothing;
  - dock-sweep --pil with the image that boots and never answers: each attempt a link failure
    (start-up), the run tried 3 times, then written as link_fault (outcome 7) and the sweep stopped
    (exit 1); the same command runs it again.
Exit 0 on success, 1 with a message otherwise.
"""
import hashlib
import os
import re
import shutil
import subprocess
import sys

TOL = 1e-6


def fail(msg):
    print("pil_cli.py: " + msg, file=sys.stderr)
    sys.exit(1)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600)


def results(path, run_result_t, lcm):
    out = {}
    log = lcm.EventLog(path, "r")
    for e in log:
        if e.channel == "RUN_RESULT":
            r = run_result_t.decode(e.data)
            out[(r.level, r.method_id, r.current_index, r.trial)] = r
    log.close()
    return out


def main():
    if len(sys.argv) != 7:
        fail("usage: pil_cli.py DOCK_SIM DOCK_SWEEP LCMTYPES_PYTHON_DIR WORK_DIR FIRMWARE MUTE_FIRMWARE")
    dock_sim, dock_sweep, types_dir, work, firmware, mute = sys.argv[1:]
    sys.path.insert(0, types_dir)
    import lcm
    from dock import run_result_t

    for prog in (dock_sim, dock_sweep):
        h = run([prog, "--help"])
        if h.returncode != 0 or "--pil" not in h.stdout:
            fail("%s --help does not list --pil" % prog)

    args = [dock_sim, "--method", "touchdown", "--current", "0,0.3", "--start", "-60,0,0", "--zero-wall-time"]
    host = run(args)
    pil = run(args + ["--pil"])
    if host.returncode != 0 or pil.returncode != 0:
        fail("dock-sim exit %d / %d: %s%s" % (host.returncode, pil.returncode, host.stderr, pil.stderr))
    lines = pil.stdout.splitlines()
    if len(lines) != 2 or lines[0] != host.stdout.strip():
        fail("dock-sim --pil printed\n%s\nthe host run\n%s" % (pil.stdout, host.stdout))
    m = re.match(r"pil: steps=(\d+) instructions/step mean=(\d+) min=(\d+) max=(\d+) stack_step_max=(\d+) B "
                 r"stack_hwm=(\d+)/4096 B startup=[0-9.]+ s link=[0-9.]+ s$", lines[1])
    if not m:
        fail("unexpected pil line: %s" % lines[1])
    steps, mean, lo, hi, stack_step, hwm = (int(g) for g in m.groups())
    if not (steps > 500 and 0 < lo <= mean <= hi and 0 < stack_step < hwm < 2048):
        fail("implausible pil figures: %s" % lines[1])

    bad = run(args + ["--pil=/nonexistent/image.elf"])
    first = bad.stderr.splitlines()[0] if bad.stderr else ""
    if bad.returncode != 2 or not first.startswith("dock-sim: --pil: ") or "/nonexistent/image.elf" not in first:
        fail("dock-sim --pil=/nonexistent/image.elf: exit %d, stderr %r" % (bad.returncode, bad.stderr))

    sweeps = {}
    for kind in ("host", "pil"):
        out = os.path.join(work, "pil_cli_sweep_%s_%d" % (kind, os.getpid()))
        shutil.rmtree(out, ignore_errors=True)
        cmd = [dock_sweep, "--out", out, "--trials", "1", "--levels", "1,2", "--methods", "pgcc,sliding-path",
               "--grid-u", "0.2", "--grid-v", "-0.2", "--start", "-60,0,0", "--jobs", "2", "--quiet"]
        s = run(cmd + (["--pil"] if kind == "pil" else []))
        if s.returncode != 0:
            fail("dock-sweep (%s) exit %d: %s" % (kind, s.returncode, s.stderr))
        sweeps[kind] = results(os.path.join(out, "results.lcmlog"), run_result_t, lcm)
        if kind == "pil":
            check_firmware_identity(dock_sweep, cmd, out, firmware, work)
        shutil.rmtree(out, ignore_errors=True)
    if len(sweeps["host"]) != 4 or sorted(sweeps["host"]) != sorted(sweeps["pil"]):
        fail("sweeps hold different runs: %s / %s" % (sorted(sweeps["host"]), sorted(sweeps["pil"])))
    fields = [f for f in run_result_t.__slots__ if f.startswith(("mouth_", "throat_"))]
    for key, a in sweeps["host"].items():
        b = sweeps["pil"][key]
        if a.outcome != b.outcome:
            fail("run %s: outcome %s on the host, %s in PIL" % (key, a.outcome_name, b.outcome_name))
        for f in fields:
            if abs(getattr(a, f) - getattr(b, f)) > TOL:
                fail("run %s: %s %r on the host, %r in PIL" % (key, f, getattr(a, f), getattr(b, f)))
    n_supervised = check_supervised_sweep(dock_sweep, firmware, work, run_result_t, lcm)
    check_images_refused(dock_sim, dock_sweep, args, work)
    check_log_over_the_firmware(dock_sim, args, firmware, work)
    check_link_failures_retried(dock_sweep, mute, work, run_result_t, lcm)
    print("pil_cli.py: dock-sim --pil and dock-sweep --pil agree with the host (%d sweep runs, %d supervised); "
          "images, the firmware's identity and the log over the firmware refused as they must be"
          % (len(sweeps["pil"]), n_supervised))
    return 0


def check_supervised_sweep(dock_sweep, firmware, work, run_result_t, lcm):
    import json
    import time
    fields = [f for f in run_result_t.__slots__ if f.startswith(("mouth_", "throat_"))]
    sweeps = {}
    for kind in ("host", "pil"):
        out = os.path.join(work, "pil_cli_supervised_%s_%d" % (kind, os.getpid()))
        shutil.rmtree(out, ignore_errors=True)
        cmd = [dock_sweep, "--out", out, "--trials", "1", "--levels", "1", "--methods", "pure-pursuit,pgcc",
               "--grid-u", "0.3", "--grid-v", "0.4", "--start", "-60,0,0", "--jobs", "1", "--quiet",
               "--supervisor", "go-around"] + (["--pil"] if kind == "pil" else [])
        if kind == "pil":
            # stopped after its first result, then resumed by the same command
            log = os.path.join(out, "results.lcmlog")
            p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            t0 = time.monotonic()
            while p.poll() is None and time.monotonic() - t0 < 300:
                if os.path.exists(log) and len(results(log, run_result_t, lcm)) >= 1:
                    p.kill()  # SIGKILL: the run in flight (and its QEMU, parent-death signal) dies
                    break
                time.sleep(0.05)
            p.communicate(timeout=300)
            first = results(log, run_result_t, lcm)
            if len(first) != 1:
                fail("supervised PIL sweep killed after its first result holds %d results" % len(first))
            s = run(cmd)
            if s.returncode != 0:
                fail("supervised PIL sweep resumed: exit %d, %s" % (s.returncode, s.stderr))
            again = results(log, run_result_t, lcm)
            if len(again) != 2 or any(k not in again for k in first):
                fail("supervised PIL sweep resumed holds %s after %s" % (sorted(again), sorted(first)))
            count = sum(1 for e in lcm.EventLog(log, "r") if e.channel == "RUN_RESULT")
            if count != 2:
                fail("supervised PIL sweep resumed: %d RUN_RESULT events for 2 runs" % count)
            before = snapshot(out)
            s = run(cmd)
            if s.returncode != 0 or snapshot(out) != before:
                fail("supervised PIL sweep run once more: exit %d or the directory changed" % s.returncode)
            manifest = json.load(open(os.path.join(out, "manifest.json")))
            want = hashlib.sha256(open(firmware, "rb").read()).hexdigest()
            if (manifest.get("supervisor") != "go-around" or manifest.get("guidance") != "pil" or
                    manifest.get("pil_firmware_sha256") != want):
                fail("supervised PIL manifest: %r %r %r" % (manifest.get("supervisor"), manifest.get("guidance"),
                                                            manifest.get("pil_firmware_sha256")))
        else:
            s = run(cmd)
            if s.returncode != 0:
                fail("supervised host sweep: exit %d, %s" % (s.returncode, s.stderr))
        sweeps[kind] = results(os.path.join(out, "results.lcmlog"), run_result_t, lcm)
        shutil.rmtree(out, ignore_errors=True)
    if len(sweeps["host"]) != 2 or sorted(sweeps["host"]) != sorted(sweeps["pil"]):
        fail("supervised sweeps hold different runs: %s / %s" % (sorted(sweeps["host"]), sorted(sweeps["pil"])))
    attempts = {}
    for key, a in sweeps["host"].items():
        b = sweeps["pil"][key]
        if a.outcome != b.outcome or a.attempts != b.attempts:
            fail("supervised run %s: outcome %s / %s, attempts %d / %d (host / PIL)" %
                 (key, a.outcome_name, b.outcome_name, a.attempts, b.attempts))
        for f in fields:
            if abs(getattr(a, f) - getattr(b, f)) > TOL:
                fail("supervised run %s: %s %r on the host, %r in PIL" % (key, f, getattr(a, f), getattr(b, f)))
        attempts[a.method_id] = a.attempts
    if attempts != {1: 3, 2: 1}:  # pure pursuit goes around twice, PGCC commits at once
        fail("supervised sweep attempts by method: %r" % attempts)
    return len(sweeps["pil"])


def check_link_failures_retried(dock_sweep, mute, work, run_result_t, lcm):
    out = os.path.join(work, "pil_cli_mute_%d" % os.getpid())
    shutil.rmtree(out, ignore_errors=True)
    cmd = [dock_sweep, "--out", out, "--trials", "1", "--levels", "1", "--methods", "pgcc", "--grid", "0",
           "--start", "-60,0,0", "--jobs", "1", "--quiet", "--pil=" + mute]
    for attempt in (1, 2):                   # the second: the same command runs it again
        s = run(cmd)
        tries = re.findall(r"run 1:pgcc:0:0: PIL link failure \(attempt (\d) of 3\)", s.stderr)
        if s.returncode != 1 or tries != ["1", "2", "3"] or "written as link_fault" not in s.stderr:
            fail("dock-sweep --pil with a silent image (%d): exit %d, %s" % (attempt, s.returncode, s.stderr))
        got = []
        log = lcm.EventLog(os.path.join(out, "results.lcmlog"), "r")
        for e in log:
            got.append(run_result_t.decode(e.data).outcome_name)
        log.close()
        if got != ["link_fault"] * attempt:
            fail("results after a link failure (%d): %s" % (attempt, got))
    shutil.rmtree(out, ignore_errors=True)


def snapshot(d):
    return {n: open(os.path.join(d, n), "rb").read() for n in sorted(os.listdir(d))
            if os.path.isfile(os.path.join(d, n)) and n != ".dock-sweep.lock"}


def check_firmware_identity(dock_sweep, cmd, out, firmware, work):
    import json
    manifest = json.load(open(os.path.join(out, "manifest.json")))
    want = hashlib.sha256(open(firmware, "rb").read()).hexdigest()
    if manifest.get("guidance") != "pil" or manifest.get("pil_firmware_sha256") != want:
        fail("the PIL manifest records %r, %r; the image's SHA-256 is %s" % (manifest.get("guidance"),
                                                                           manifest.get("pil_firmware_sha256"), want))
    other = os.path.join(work, "pil_cli_other_%d.elf" % os.getpid())
    shutil.copyfile(firmware, other)
    with open(other, "ab") as fh:            # still an ARM ELF executable: another identity
        fh.write(b"\0")
    before = snapshot(out)
    s = run(cmd + ["--pil=" + other])
    os.remove(other)
    theirs = hashlib.sha256(open(firmware, "rb").read() + b"\0").hexdigest()
    if s.returncode != 3 or ("PIL firmware (SHA-256): manifest %s, request %s" % (want, theirs)) not in s.stderr:
        fail("resume with another image: exit %d, %s" % (s.returncode, s.stderr))
    if snapshot(out) != before:
        fail("resume with another image changed the directory")


def check_images_refused(dock_sim, dock_sweep, sim_args, work):
    text = os.path.join(work, "pil_cli_notelf_%d.elf" % os.getpid())
    with open(text, "w") as fh:
        fh.write("not an ELF file\n")
    d = os.path.join(work, "pil_cli_imgdir_%d" % os.getpid())
    os.makedirs(d, exist_ok=True)
    try:
        for image, why in ((text, "is not an ELF file"), (d, "is a directory")):
            out = os.path.join(work, "pil_cli_never_%d" % os.getpid())
            s = run([dock_sweep, "--out", out, "--trials", "1", "--levels", "1", "--methods", "pgcc", "--grid", "0",
                     "--start", "-60,0,0", "--pil=" + image])
            if s.returncode != 2 or why not in s.stderr or os.path.exists(out):
                fail("dock-sweep --pil=%s: exit %d, %s" % (image, s.returncode, s.stderr))
            s = run(sim_args + ["--pil=" + image])
            if s.returncode != 2 or why not in s.stderr:
                fail("dock-sim --pil=%s: exit %d, %s" % (image, s.returncode, s.stderr))
    finally:
        os.remove(text)
        os.rmdir(d)


def check_log_over_the_firmware(dock_sim, sim_args, firmware, work):
    image = os.path.join(work, "pil_cli_fw_%d.elf" % os.getpid())
    shutil.copyfile(firmware, image)
    link = image + ".lcmlog"
    os.link(image, link)
    data = open(image, "rb").read()
    try:
        for log in (image, link):
            s = run(sim_args + ["--pil=" + image, "--log", log])
            if s.returncode != 2 or "is one of this program's inputs" not in s.stderr:
                fail("dock-sim --pil %s --log %s: exit %d, %s" % (image, log, s.returncode, s.stderr))
        if open(image, "rb").read() != data:
            fail("dock-sim --log over its firmware changed the image")
    finally:
        os.remove(link)
        os.remove(image)


if __name__ == "__main__":
    sys.exit(main())
