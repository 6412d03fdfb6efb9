#!/usr/bin/env bash
# End-to-end check of dock-sweep's resume: SIGKILL a small sweep half-way, tear its last event by
# hand, resume it, and compare its result set with an uninterrupted sweep in another directory.
#
#   sweep_kill_resume.sh DOCK_SWEEP WORKDIR PYTHON LCMTYPES_PYTHON_DIR [--throttle-ms N]
#
# DOCK_SWEEP: the real dock-sweep or dock-sweep-fake. PYTHON: an interpreter with `lcm`;
# LCMTYPES_PYTHON_DIR: the directory holding the generated `dock` Python package. The throttle
# (dock-sweep's testing option) slows the killed sweep so that the kill lands half-way. The reference
# sweep is repeated on 1 thread, and the result sets must be the same.
# Sweep: Level 1, pure-pursuit + pgcc, 2 x 2 currents (+-0.1 m/s), 1 trial, start (-40, 0, 0): 8 runs.
set -euo pipefail

if [[ $# -lt 4 ]]; then
  echo "usage: $0 DOCK_SWEEP WORKDIR PYTHON LCMTYPES_PYTHON_DIR [--throttle-ms N]" >&2
  exit 2
fi
bin=$1 work=$2 py=$3 pydir=$4
shift 4
throttle=("$@")

fail() { echo "FAIL: $*" >&2; for f in "$work"/*.err; do [[ -f $f ]] && { echo "--- $f" >&2; cat "$f" >&2; }; done; exit 1; }

rm -rf "$work"
mkdir -p "$work"
sweep=(--levels 1 --methods pure-pursuit,pgcc --grid -0.1,0.1 --trials 1 --start -40,0,0 --jobs 2)
total=8

# Python helpers: count the events of a log; compare the result sets of two logs, each result as
# its encoded bytes with wall_time_s cleared (NaN-safe), keyed by its identity. The loader reads the
# framing itself and fails on anything but complete RUN_RESULT events; "count-torn" accepts one
# incomplete last event (a kill inside a write) and says so.
results_py='
import struct, sys
sys.path.insert(0, sys.argv[1])
from dock import run_result_t

def load(path, torn_ok=False):
    data = open(path, "rb").read()
    out, pos = {}, 0
    while pos < len(data):
        if len(data) - pos < 28:
            if torn_ok:
                print("torn header at byte %d" % pos, file=sys.stderr)
                break
            sys.exit("%s: torn event header at byte %d" % (path, pos))
        sync, _num, _ts, chlen, dlen = struct.unpack_from(">IqqII", data, pos)
        if sync != 0xEDA1DA01 or not 0 < chlen <= 256:
            sys.exit("%s: bad event header at byte %d" % (path, pos))
        end = pos + 28 + chlen + dlen
        if end > len(data):
            if torn_ok:
                print("torn event at byte %d" % pos, file=sys.stderr)
                break
            sys.exit("%s: torn event at byte %d" % (path, pos))
        channel = data[pos + 28:pos + 28 + chlen].decode("ascii")
        if channel != "RUN_RESULT":
            sys.exit("%s: event on channel %s at byte %d" % (path, channel, pos))
        r = run_result_t.decode(data[pos + 28 + chlen:end])  # raises on a payload of another type
        key = (r.level, r.method_id, r.current_index, r.trial)
        if key in out:
            sys.exit("%s: run %s appears twice" % (path, key))
        r.wall_time_s = 0.0
        out[key] = r.encode()
        pos = end
    return out

if sys.argv[2].startswith("count"):
    print(len(load(sys.argv[3], torn_ok=sys.argv[2] == "count-torn")))
else:
    a, b = load(sys.argv[3]), load(sys.argv[4])
    if set(a) != set(b):
        sys.exit("different runs: only in first %s, only in second %s" % (sorted(set(a) - set(b)), sorted(set(b) - set(a))))
    diff = [k for k in a if a[k] != b[k]]
    if diff:
        sys.exit("different results for %s" % sorted(diff))
    print(len(a))
'
count_torn() { "$py" -c "$results_py" "$pydir" count-torn "$1"; }
count() { "$py" -c "$results_py" "$pydir" count "$1"; }
compare() { "$py" -c "$results_py" "$pydir" compare "$1" "$2"; }

# 1. the uninterrupted reference
t0=$(date +%s.%N)
"$bin" --out "$work/ref" "${sweep[@]}" --quiet 2>"$work/ref.err" || fail "reference sweep failed"
t1=$(date +%s.%N)
n_ref=$(count "$work/ref/results.lcmlog")
[[ $n_ref -eq $total ]] || fail "reference sweep has $n_ref results, want $total"
echo "reference: $n_ref runs in $(echo "$t1 - $t0" | bc) s; $(tail -n 1 "$work/ref.err")"

# 1b. the same sweep on one thread: the results must not depend on the number of threads
"$bin" --out "$work/ref1" "${sweep[@]}" --jobs 1 --quiet 2>"$work/ref1.err" || fail "one-thread reference sweep failed"
n=$(compare "$work/ref/results.lcmlog" "$work/ref1/results.lcmlog") || fail "2-job and 1-job result sets differ"
echo "jobs: 2-job and 1-job sweeps hold the same $n results"

grep -q "2 threads" "$work/ref.err" || fail "the sweep did not run 2 threads"

# 1c. the manifest is JSON that a standard parser reads, with the request in it
"$py" - "$work/ref/manifest.json" <<'PY' || fail "manifest.json does not describe the request"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["format"] == "libdock-sweep-manifest" and m["manifest_version"] == 2, m
assert m["result_schema_version"] == 3 and m["law_settings"] == [] and m["station_estimate"] == "fixes", m
assert m["levels"] == [1] and m["methods"] == ["pure-pursuit", "pgcc"] and m["method_ids"] == [1, 2], m
assert m["currents_u_mps"] == [-0.1, 0.1] and m["currents_v_mps"] == [-0.1, 0.1], m
assert m["trials"] == 1 and m["run_count"] == 8 and m["start"]["x_m"] == -40, m
PY

# 2-4. the same sweep, throttled, killed with SIGKILL once its first results are on disk, its log
# torn by hand, resumed with the same command, and compared with the reference.
dir="$work/kill"
"$bin" --out "$dir" "${sweep[@]}" "${throttle[@]}" --quiet 2>"$work/killed.err" &
pid=$!
for _ in $(seq 1 6000); do
  [[ -s "$dir/results.lcmlog" ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.02
done
[[ -z $(pgrep -P "$pid" || true) ]] || fail "the sweep has child processes"
kill -KILL "$pid" 2>/dev/null || fail "the sweep ended before it could be killed (raise --throttle-ms)"
rc=0
wait "$pid" 2>/dev/null || rc=$?
[[ $rc -eq 137 ]] || fail "killed sweep exited with $rc, want 137 (SIGKILL)"
n_killed=$(count_torn "$dir/results.lcmlog") || fail "the killed sweep's log is damaged beyond a torn tail"
if [[ $n_killed -lt 1 || $n_killed -ge $total ]]; then
  fail "killed sweep left $n_killed of $total results; the kill must land half-way (adjust --throttle-ms)"
fi
size_killed=$(stat -c %s "$dir/results.lcmlog")
[[ $(count "$dir/results.lcmlog") -eq $n_killed ]] || fail "the killed sweep left a torn event (batches are fsynced whole)"
# tear the tail as a kill inside a write would: append the first 100 bytes of an event
head -c 100 "$dir/results.lcmlog" >"$work/tail.bin"
cat "$work/tail.bin" >>"$dir/results.lcmlog"
echo "killed at $n_killed of $total results on disk ($size_killed bytes), torn tail of 100 bytes appended"

# 3. resume with the same command (no throttle): the torn bytes go aside, then the file is cut
"$bin" --out "$dir" "${sweep[@]}" 2>"$work/resume.err" || fail "resume failed"
grep -q "torn event" "$work/resume.err" || fail "resume did not report the torn event"
grep -q "copied the 100 damaged bytes to $dir/results.lcmlog.damaged-1 and cut the file to $size_killed bytes" \
  "$work/resume.err" || fail "resume did not copy the tail aside and cut to $size_killed bytes"
cmp -s "$work/tail.bin" "$dir/results.lcmlog.damaged-1" || fail "the copied-aside bytes are not the torn tail"
grep -q "resuming .*: $n_killed of $total runs already finished, $((total - n_killed)) to run" "$work/resume.err" ||
  fail "resume did not skip the $n_killed finished runs"
echo "resume: $(grep 'cut the file' "$work/resume.err")"
echo "resume: $(tail -n 1 "$work/resume.err")"

# 4. same set of results as the uninterrupted sweep
n=$(compare "$work/ref/results.lcmlog" "$dir/results.lcmlog") || fail "result sets differ"
echo "compare: the resumed sweep and the reference hold the same $n results (wall_time_s ignored)"

# 5. running the finished sweep again runs nothing and leaves the log as it was
cp "$work/kill/results.lcmlog" "$work/before.lcmlog"
"$bin" --out "$work/kill" "${sweep[@]}" --quiet 2>"$work/again.err" || fail "re-run of a finished sweep failed"
grep -q "($total resumed, 0 run now)" "$work/again.err" || fail "re-run executed runs again"
cmp -s "$work/before.lcmlog" "$work/kill/results.lcmlog" || fail "re-run changed the results log"

# 6. a different request against the directory is refused with exit code 3
rc=0
"$bin" --out "$work/kill" --levels 1 --methods pure-pursuit,pgcc --grid -0.1,0.1 --trials 2 --start -40,0,0 \
  --quiet 2>"$work/mismatch.err" || rc=$?
[[ $rc -eq 3 ]] || fail "mismatching request exited with $rc, want 3"
grep -q "trials: manifest 1, request 2" "$work/mismatch.err" || fail "mismatch message does not name the field"
cmp -s "$work/before.lcmlog" "$work/kill/results.lcmlog" || fail "mismatching request changed the results log"

echo "PASS: kill at $n_killed/$total, torn tail copied aside and cut, resumed to the reference's $n results"
