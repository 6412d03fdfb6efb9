#!/usr/bin/env bash
# Bit-identity check of the SIL's outputs between two builds (a refactor must not change them).
#   bash bench/identity_check.sh BUILD_A BUILD_B [WORK_DIR]
# Runs, with each build's dock-sim and dock-sweep, for the methods both builds have (the names
# each dock-sim lists for an unknown method, from its libdock's table of the laws):
#   - three single runs per method with an event log (--zero-wall-time), at Levels 1, 2 and 3 on
#     currents chosen to cross the funnel in different ways (docked, rim hits, misses);
#   - one small sweep (3 levels x those methods x 2 x 2 currents x 1 trial, start -60,0,0);
# and compares the logs byte for byte, and the sweep's results event by event with wall_time_s
# zeroed (a sweep's results carry real wall times). Prints one line per file; exit 0 when every
# file is identical, 1 otherwise.
set -euo pipefail
a="$(cd "$1" && pwd)"; b="$(cd "$2" && pwd)"
work="${3:-$(mktemp -d)}"
mkdir -p "$work/a" "$work/b"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
py="$here/.venv/bin/python"

runs=(
  "pure-pursuit 1 0.0,0.0 0"   "pgcc 1 0.2,-0.3 1"        "cross-track 1 -0.3,0.3 2"
  "fuzzy 1 0.1,0.2 3"          "touchdown 1 0.3,0.4 4"    "sideslip 1 0.0,-0.2 5"
  "sliding-path 1 -0.2,0.1 6"  "pure-pursuit 2 0.1,0.1 7" "pgcc 2 -0.1,0.3 8"
  "cross-track 2 0.2,-0.3 7"   "fuzzy 2 0.0,-0.4 9"       "touchdown 2 -0.4,0.2 1"
  "sideslip 2 0.3,0.3 2"       "sliding-path 2 0.1,-0.2 3" "pure-pursuit 3 0.0,0.2 4"
  "pgcc 3 0.4,0.0 5"           "cross-track 3 -0.2,-0.2 6" "fuzzy 3 0.2,0.1 7"
  "touchdown 3 0.1,0.4 8"      "sideslip 3 -0.3,-0.1 9"   "sliding-path 3 0.4,-0.3 0"
  "alos-entry 1 0.2,0.3 1"     "alos-entry 2 -0.3,0.2 2"  "alos-entry 3 0.4,0.1 3"
)
# The method names of a build: dock-sim's usage error for an unknown method lists them.
methods_of() {
  "$1/sil/dock-sim" --method '?' 2>&1 | sed -n 's/.*(valid: \(.*\))$/\1/p' | head -n 1
}
read -r -a methods_a <<<"$(methods_of "$a")"
read -r -a methods_b <<<"$(methods_of "$b")"
common=()
for m in "${methods_a[@]}"; do
  for n in "${methods_b[@]}"; do [ "$m" = "$n" ] && common+=("$m"); done
done
[ "${#common[@]}" -gt 0 ] || { echo "identity_check: no method common to both builds" >&2; exit 2; }
echo "methods of both builds: ${common[*]}"
has_method() { local m; for m in "${common[@]}"; do [ "$m" = "$1" ] && return 0; done; return 1; }
fail=0
for spec in "${runs[@]}"; do
  read -r m l c t <<<"$spec"
  has_method "$m" || continue
  name="$m-L$l-$c-t$t.lcmlog"
  for side in a b; do
    bin="$([ "$side" = a ] && echo "$a" || echo "$b")/sil/dock-sim"
    "$bin" --method "$m" --level "$l" --current "$c" --trial "$t" --start -60,0,0 \
      --zero-wall-time --log "$work/$side/$name" >/dev/null
  done
  if cmp -s "$work/a/$name" "$work/b/$name"; then echo "identical  $name"; else echo "DIFFERENT  $name"; fail=1; fi
done

for side in a b; do
  bin="$([ "$side" = a ] && echo "$a" || echo "$b")/sil/dock-sweep"
  rm -rf "$work/$side/sweep"
  "$bin" --out "$work/$side/sweep" --levels 1,2,3 --methods "$(IFS=,; echo "${common[*]}")" --grid -0.3,0.3 --trials 1 \
    --start -60,0,0 --quiet >/dev/null
done
if cmp -s "$work/a/sweep/manifest.json" "$work/b/sweep/manifest.json"; then
  echo "identical  sweep/manifest.json"
else echo "DIFFERENT  sweep/manifest.json"; fail=1; fi
if "$py" - "$work/a/sweep/results.lcmlog" "$work/b/sweep/results.lcmlog" <<'PY'
import sys, lcm
sys.path.insert(0, "")
from libdock_tools._lcm.dock import run_result_t
def load(path):
    out = {}
    for ev in lcm.EventLog(path, "r"):
        r = run_result_t.decode(ev.data)
        key = (r.level, r.method_id, r.current_index, r.trial)
        r.wall_time_s = 0.0
        out[key] = r.encode()
    return out
x, y = load(sys.argv[1]), load(sys.argv[2])
sys.exit(0 if x == y and len(x) > 0 else 1)
PY
then echo "identical  sweep/results.lcmlog (wall_time_s zeroed, order ignored)"
else echo "DIFFERENT  sweep/results.lcmlog"; fail=1; fi
echo "work dir: $work"
exit "$fail"
