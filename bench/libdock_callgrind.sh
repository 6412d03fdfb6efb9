#!/usr/bin/env bash
# Instructions per step of every guidance law (valgrind --tool=callgrind, x86-64, libdock built at
# -O2 by bench/CMakeLists.txt) and the -fstack-usage frame of every *_step function, as a table.
#   libdock_callgrind.sh <libdock_step_bench> <dir-with-.su-files> [<out-dir>]
# Method: the bench driver flies one realistic docking run per law (kinematic vehicle, from
# (-300, 10) m through a (0.1, 0.3) m/s current to the mouth plane, at most 4000 steps).
# callgrind starts with collection off and toggles it on entry/exit of dock_<law>_step
# (--collect-atstart=no --toggle-collect), so the total Ir is the inclusive cost of every call of
# the law's step (its callees in libdock and libm included); divided by the number of steps it is
# the mean cost of one step. A second run toggles on dock_law_step: the cost through the
# dispatcher. A third toggles on dock_go_around_step with the law inside the go-around supervisor
# (libdock_step_bench --supervised: two go-arounds, then the approach to the mouth), its cost with
# the law's. Goals: <= 1000 instructions per step, <= 256 bytes of stack; the supervised step <=
# 1300 (the supervisor's own 300 on top of a law's budget, docs/go-around.md); exits 1 when a law
# misses one of them.
set -euo pipefail
if [ "$#" -lt 2 ]; then
  echo "usage: $0 <libdock_step_bench> <dir-with-.su-files> [<out-dir>]" >&2
  exit 2
fi
bench="$1"
sudir="$2"
out="${3:-$(dirname "$bench")/callgrind}"
max_steps="${LIBDOCK_BENCH_MAX_STEPS:-4000}"
goal_ir=1000
goal_stack=256
goal_supervised_ir=1300
command -v valgrind > /dev/null || { echo "libdock_callgrind: valgrind not found (Debian: valgrind)" >&2; exit 2; }
mkdir -p "$out"

# Total Ir collected in a callgrind output file.
total_ir() {
  awk '/^(summary|totals):/ {print $2; exit}' "$1"
}

# -fstack-usage frame of one function (bytes and kind), from the .su files.
stack_of() {
  local files
  mapfile -t files < <(find "$sudir" -name '*.su' | sort)
  awk -F'\t' -v fn="$1" '{n = split($1, a, ":"); if (a[n] == fn) {print $2 " " $3; exit}}' "${files[@]}"
}

# The laws, in id order, from the library's table (dock_method_name over the ids).
mapfile -t methods < <("$bench" --list)
[ "${#methods[@]}" -gt 0 ] || { echo "libdock_callgrind: $bench --list gave no method" >&2; exit 2; }
status=0
printf '%-13s %6s %12s %12s %12s %10s %11s  %s\n' "method" "steps" "Ir/step" "Ir/step" "Ir/step" "stack" "stack kind" "goal"
printf '%-13s %6s %12s %12s %12s %10s %11s  %s\n' "" "" "(law step)" "(dispatch)" "(go-around)" "[B]" "" \
  "(<= $goal_ir Ir, <= $goal_stack B; go-around <= $goal_supervised_ir Ir)"
for method in "${methods[@]}"; do
  fn="dock_${method//-/_}_step"
  cg_law="$out/callgrind.$method.law.out"
  cg_disp="$out/callgrind.$method.dispatch.out"
  res="$(valgrind --tool=callgrind --callgrind-out-file="$cg_law" --collect-atstart=no \
           --toggle-collect="$fn" "$bench" "$method" "$max_steps" 2> "$out/valgrind.$method.law.log")" \
    || { cat "$out/valgrind.$method.law.log"; echo "libdock_callgrind: $method run failed: $res"; exit 1; }
  valgrind --tool=callgrind --callgrind-out-file="$cg_disp" --collect-atstart=no \
    --toggle-collect=dock_law_step "$bench" "$method" "$max_steps" > /dev/null 2> "$out/valgrind.$method.dispatch.log" \
    || { cat "$out/valgrind.$method.dispatch.log"; echo "libdock_callgrind: $method dispatch run failed"; exit 1; }
  cg_sup="$out/callgrind.$method.go-around.out"
  res_sup="$(valgrind --tool=callgrind --callgrind-out-file="$cg_sup" --collect-atstart=no \
               --toggle-collect=dock_go_around_step "$bench" --supervised "$method" "$max_steps" \
               2> "$out/valgrind.$method.go-around.log")" \
    || { cat "$out/valgrind.$method.go-around.log"; echo "libdock_callgrind: $method supervised run failed: $res_sup"; exit 1; }
  steps="$(awk '{print $2}' <<< "$res")"
  steps_sup="$(awk '{print $2}' <<< "$res_sup")"
  echo "$steps" > "$out/steps.$method"
  ir_law="$(total_ir "$cg_law")"
  ir_disp="$(total_ir "$cg_disp")"
  ir_sup="$(total_ir "$cg_sup")"
  if [ -z "$ir_law" ] || [ "$ir_law" -eq 0 ] || [ "$steps" -eq 0 ]; then
    echo "libdock_callgrind: no cost collected for $fn (inlined or renamed?)"
    exit 1
  fi
  per_law=$((ir_law / steps))
  per_disp=$((ir_disp / steps))
  per_sup=$((ir_sup / steps_sup))
  read -r sbytes skind <<< "$(stack_of "$fn")"
  verdict="ok"
  if [ -z "${sbytes:-}" ]; then
    sbytes="?"; skind="missing"; verdict="NO .su FIGURE"; status=1
  elif [ "$per_law" -gt "$goal_ir" ] || [ "$sbytes" -gt "$goal_stack" ] || [[ "$skind" == *dynamic* ]] \
       || [ "$per_sup" -gt "$goal_supervised_ir" ]; then
    verdict="MISSED"; status=1
  fi
  printf '%-13s %6s %12s %12s %12s %10s %11s  %s\n' "$method" "$steps" "$per_law" "$per_disp" "$per_sup" "$sbytes" \
    "$skind" "$verdict"
done
if command -v callgrind_annotate > /dev/null; then
  echo
  echo "where the instructions go: inclusive Ir per step of the libdock functions each step calls"
  for method in "${methods[@]}"; do
    fn="dock_${method//-/_}_step"
    steps="$(cat "$out/steps.$method")"
    callgrind_annotate --inclusive=yes --threshold=100 "$out/callgrind.$method.law.out" 2> /dev/null \
      | awk -v steps="$steps" -v fn="$fn" '
          /:dock_[a-z0-9_]+ / {
            ir = $1; gsub(",", "", ir); name = $0; sub(/^.*:/, "", name); sub(/ .*$/, "", name);
            if (name != fn && name != "dock_law_step") parts = parts sprintf(" %s %d,", name, ir / steps)
          }
          END { sub(/,$/, "", parts); printf "  %-13s%s\n", substr(fn, 6, length(fn) - 10), parts }'
  done
fi
echo
echo "stack frames of every libdock function at -O2 on x86-64 (-fstack-usage; own frame, callees not included):"
find "$sudir" -name '*.su' -exec cat {} + | awk -F'\t' '{n = split($1, a, ":"); printf "  %-40s %5s  %s\n", a[n], $2, $3}'
echo "callgrind files: $out"
exit "$status"
