#!/usr/bin/env bash
# End-to-end check of a region study on the sweep engine (docs/regions.md): a small entrance-region
# sweep killed with SIGKILL half-way and resumed equals an uninterrupted one (and one on one
# thread); a resume with other start axes is refused (exit 3, the log unchanged); one run replayed
# alone from its identity (--log-run) gives the sweep's result; bad lines exit 2 with nothing
# written.
#
#   region_sweep_resume.sh DOCK_SWEEP WORKDIR PYTHON LCMTYPES_PYTHON_DIR [--throttle-ms N]
#
# Sweep: Level 1, hold, current (0, 0.3), 3 offsets x 4 headings at 3 m: 12 runs.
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
sweep=(--kind entrance-region --levels 1 --grid-u 0 --grid-v 0.3 --start-offsets -0.4:0.4:0.4
       --start-headings -15,-5,5,15 --jobs 2)
total=12

# Python helpers: the result set of a results log (each result's bytes with wall_time_s cleared,
# keyed by its identity; anything but whole RUN_RESULT events fails), "torn" accepting one torn
# last event; "last FILE" prints the last RUN_RESULT of a run's log the same way.
results_py='
import struct, sys
sys.path.insert(0, sys.argv[1])
from dock import run_result_t

def events(path, torn_ok=False):
    data = open(path, "rb").read()
    pos = 0
    while pos < len(data):
        if len(data) - pos < 28:
            if torn_ok:
                return
            sys.exit("%s: torn event header at byte %d" % (path, pos))
        sync, _num, _ts, chlen, dlen = struct.unpack_from(">IqqII", data, pos)
        if sync != 0xEDA1DA01 or not 0 < chlen <= 256:
            sys.exit("%s: bad event header at byte %d" % (path, pos))
        end = pos + 28 + chlen + dlen
        if end > len(data):
            if torn_ok:
                return
            sys.exit("%s: torn event at byte %d" % (path, pos))
        yield data[pos + 28:pos + 28 + chlen].decode("ascii"), data[pos + 28 + chlen:end]
        pos = end

def load(path, torn_ok=False):
    out = {}
    for channel, payload in events(path, torn_ok):
        if channel != "RUN_RESULT":
            sys.exit("%s: event on channel %s" % (path, channel))
        r = run_result_t.decode(payload)
        key = (r.level, r.method_id, r.current_index, r.trial)
        if key in out:
            sys.exit("%s: run %s appears twice" % (path, key))
        r.wall_time_s = 0.0
        out[key] = r.encode()
    return out

cmd = sys.argv[2]
if cmd in ("count", "count-torn"):
    print(len(load(sys.argv[3], torn_ok=cmd == "count-torn")))
elif cmd == "compare":
    a, b = load(sys.argv[3]), load(sys.argv[4])
    if set(a) != set(b):
        sys.exit("different runs: %s against %s" % (sorted(set(a) ^ set(b)), ""))
    diff = [k for k in a if a[k] != b[k]]
    if diff:
        sys.exit("different results for %s" % sorted(diff))
    print(len(a))
elif cmd == "replay":  # the last RUN_RESULT of a run log against the results log entry of its key
    results = load(sys.argv[3])
    last = [p for c, p in events(sys.argv[4]) if c == "RUN_RESULT"][-1]
    r = run_result_t.decode(last)
    r.wall_time_s = 0.0
    key = (r.level, r.method_id, r.current_index, r.trial)
    if key != tuple(int(v) for v in sys.argv[5].split(",")):
        sys.exit("the log holds run %s" % (key,))
    if results[key] != r.encode():
        sys.exit("the replayed run %s differs from the sweep result" % (key,))
    print("%s %s" % (key, r.outcome_name))
'
count_torn() { "$py" -c "$results_py" "$pydir" count-torn "$1"; }
count() { "$py" -c "$results_py" "$pydir" count "$1"; }
compare() { "$py" -c "$results_py" "$pydir" compare "$1" "$2"; }

# 1. the uninterrupted reference, and the same on one thread
"$bin" --out "$work/ref" "${sweep[@]}" --quiet 2>"$work/ref.err" || fail "reference sweep failed"
[[ $(count "$work/ref/results.lcmlog") -eq $total ]] || fail "the reference has not $total results"
"$bin" --out "$work/ref1" "${sweep[@]}" --jobs 1 --quiet 2>"$work/ref1.err" || fail "one-thread sweep failed"
compare "$work/ref/results.lcmlog" "$work/ref1/results.lcmlog" >/dev/null || fail "2-job and 1-job result sets differ"
"$py" - "$work/ref/manifest.json" <<'PY' || fail "manifest.json does not describe the region study"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["kind"] == "entrance-region" and "start" not in m, m
assert m["methods"] == ["hold"] and m["method_ids"] == [0] and m["trials"] == 1 and m["run_count"] == 12, m
g = m["start_grid"]
assert g["distances_m"] == [3.0] and g["offsets_m"] == [-0.4, 0.0, 0.4], g
assert g["headings_deg"] == [-15.0, -5.0, 5.0, 15.0] and g["start_states"] == 12, g
PY
echo "reference: $total runs; $(tail -n 1 "$work/ref.err")"

# 2. killed half-way, a torn tail appended, resumed: the reference's result set
dir="$work/kill"
"$bin" --out "$dir" "${sweep[@]}" "${throttle[@]}" --quiet 2>"$work/killed.err" &
pid=$!
for _ in $(seq 1 6000); do
  [[ -s "$dir/results.lcmlog" ]] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.02
done
kill -KILL "$pid" 2>/dev/null || fail "the sweep ended before it could be killed (raise --throttle-ms)"
rc=0
wait "$pid" 2>/dev/null || rc=$?
[[ $rc -eq 137 ]] || fail "killed sweep exited with $rc, want 137"
n_killed=$(count_torn "$dir/results.lcmlog") || fail "the killed sweep's log is damaged beyond a torn tail"
[[ $n_killed -ge 1 && $n_killed -lt $total ]] || fail "the kill left $n_killed of $total results"
head -c 100 "$dir/results.lcmlog" >>"$dir/results.lcmlog"
"$bin" --out "$dir" "${sweep[@]}" 2>"$work/resume.err" || fail "resume failed"
grep -q "resuming .*: $n_killed of $total runs already finished" "$work/resume.err" || fail "resume did not skip"
n=$(compare "$work/ref/results.lcmlog" "$dir/results.lcmlog") || fail "resumed and uninterrupted result sets differ"
echo "killed at $n_killed of $total, resumed: the same $n results as the reference"

# 3. a resume with other start axes is refused, nothing changed
cp "$dir/results.lcmlog" "$work/before.lcmlog"
rc=0
"$bin" --out "$dir" --kind entrance-region --levels 1 --grid-u 0 --grid-v 0.3 --start-offsets -0.4:0.4:0.2 \
  --start-headings -15,-5,5,15 --quiet 2>"$work/mismatch.err" || rc=$?
[[ $rc -eq 3 ]] || fail "a resume with other offsets exited with $rc, want 3"
grep -q "start offsets: manifest \[-0.4, 0, 0.4\], request \[-0.4, -0.2, 0, 0.2, 0.4\]" "$work/mismatch.err" ||
  fail "the refusal does not name the start offsets"
rc=0
"$bin" --out "$dir" --kind region-of-attraction --levels 1 --methods pgcc --grid-u 0 --grid-v 0.3 --quiet \
  2>"$work/mismatch2.err" || rc=$?
[[ $rc -eq 3 ]] || fail "a resume as another kind exited with $rc, want 3"
cmp -s "$work/before.lcmlog" "$dir/results.lcmlog" || fail "a refused resume changed the results log"

# 4. one run replayed alone from its identity: start index 7 = (0 * 3 + 1) * 4 + 3 (offset 0,
# heading +15 deg); level 1, hold (id 0), current index 0, trial 7
"$bin" --out "$work/ref" "${sweep[@]}" --log-run 1:hold:0:7 --quiet 2>"$work/replay.err" || fail "--log-run failed"
log="$work/ref/runs/L1_hold_c0_t7.lcmlog"
[[ -f $log ]] || fail "no run log at $log: $(ls "$work/ref/runs" 2>&1)"
got=$("$py" -c "$results_py" "$pydir" replay "$work/ref/results.lcmlog" "$log" 1,0,0,7) || fail "replay differs"
compare "$work/ref/results.lcmlog" "$work/ref1/results.lcmlog" >/dev/null || fail "the replay changed the results log"
echo "replay: run $got from its identity alone equals the sweep's result"

# 5. bad lines: exit 2, nothing created
for args in "--kind regions" "--kind entrance-region --methods pgcc" "--kind entrance-region --start -40,0,0" \
  "--kind entrance-region --full" "--start-offsets -1:1:0.5 --trials 1" "--kind entrance-region --start-headings 0:10:3" \
  "--kind entrance-region --start-distance 0.4" "--kind entrance-region --start-distances 20:40:10" \
  "--kind region-of-attraction --start-distance 3" "--kind entrance-region --supervisor go-around" \
  "--kind region-of-attraction --methods hold" "--kind entrance-region --start-offsets ''"; do
  rc=0
  eval "\"\$bin\" --out \"\$work/bad\" $args --quiet" 2>"$work/bad.err" || rc=$?
  [[ $rc -eq 2 ]] || fail "'$args' exited with $rc, want 2: $(cat "$work/bad.err")"
  [[ ! -e $work/bad ]] || fail "'$args' created the directory"
  [[ -s $work/bad.err ]] || fail "'$args' said nothing"
done
echo "bad lines: 12 refused with exit 2, nothing written"
echo "PASS"
