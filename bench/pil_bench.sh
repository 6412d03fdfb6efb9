#!/usr/bin/env bash
# bench_pil: the processor-in-the-loop figures of docs/pil.md.
#   pil_bench.sh PYTHON DOCK_SIM FIRMWARE_MAP PROBE_ELF HOST_PROBE QEMU WORK_DIR
#  1. the firmware's flash and RAM by origin (bench/pil_memory.py on the linker map);
#  2. the target facts and libm agreement (bench/pil_probe.c on the emulated Cortex-M4F and on
#     the host, compared by bench/pil_probe_compare.py);
#  3. every law's default Level 1 run (-300, 0, 0, no current) on the host and in PIL: outcome,
#     wall time, guidance steps, instructions per step (mean / max) and the stack figures;
#  4. the same runs in PIL with the go-around supervisor (docs/go-around.md: a law that commits at
#     once flies the run of step 3, so the difference is the supervisor's cost), and pure pursuit
#     at Level 1 in (0.3, 0.4) m/s from (-60, 0, 0), which goes around twice.
set -euo pipefail
if [ "$#" -ne 7 ]; then
  echo "usage: $0 PYTHON DOCK_SIM FIRMWARE_MAP PROBE_ELF HOST_PROBE QEMU WORK_DIR" >&2
  exit 2
fi
py="$1"; sim="$2"; map="$3"; probe="$4"; host_probe="$5"; qemu="$6"; work="$7"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mkdir -p "$work"
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'); $("$qemu" --version | head -n1)"
echo "== firmware memory"
"$py" "$here/pil_memory.py" "$map"
echo "== target facts and libm (QEMU mps2-an386, -icount shift=7)"
"$qemu" -M mps2-an386 -cpu cortex-m4 -nodefaults -no-user-config -display none -monitor none -net none \
  -semihosting-config enable=on,target=native -icount shift=7 -kernel "$probe" > "$work/probe-target.txt" 2> /dev/null
"$host_probe" > "$work/probe-host.txt"
"$py" "$here/pil_probe_compare.py" "$work/probe-target.txt" "$work/probe-host.txt" 7 25000000
echo "== every law, Level 1, start (-300, 0, 0), no current: host run, then PIL run"
# the laws of libdock's table: dock-sim's usage error for an unknown method lists them
read -r -a methods <<<"$("$sim" --method '?' 2>&1 | sed -n 's/.*(valid: \(.*\))$/\1/p' | head -n 1)"
[ "${#methods[@]}" -gt 0 ] || { echo "pil_bench: no method names from $sim" >&2; exit 2; }
for m in "${methods[@]}"; do
  h="$("$sim" --method "$m")"
  p="$("$sim" --method "$m" --pil)"
  printf '%-13s host: %s\n' "$m" "$(sed -E 's/.*(outcome=[a-z_]+).*(wall_time=[0-9.]+ s).*/\1 \2/' <<< "$h")"
  printf '%-13s PIL:  %s\n' "" "$(head -n1 <<< "$p" | sed -E 's/.*(outcome=[a-z_]+).*(wall_time=[0-9.]+ s).*/\1 \2/')"
  printf '%-13s       %s\n' "" "$(tail -n1 <<< "$p")"
done
echo "== the go-around supervisor in PIL: the runs above supervised, then pure pursuit going around"
for m in "${methods[@]}"; do
  p="$("$sim" --method "$m" --pil --supervisor go-around)"
  printf '%-13s PIL:  %s\n' "$m" "$(head -n1 <<< "$p" | sed -E 's/.*(outcome=[a-z_]+).*(attempts=[0-9]+).*(wall_time=[0-9.]+ s).*/\1 \2 \3/')"
  printf '%-13s       %s\n' "" "$(tail -n1 <<< "$p")"
done
p="$("$sim" --method pure-pursuit --current 0.3,0.4 --start -60,0,0 --pil --supervisor go-around)"
printf '%-13s PIL:  %s\n' "pure-pursuit" "$(head -n1 <<< "$p" | sed -E 's/.*(outcome=[a-z_]+).*(attempts=[0-9]+).*(wall_time=[0-9.]+ s).*/\1 \2 \3/') (0.3, 0.4) m/s from -60 m"
printf '%-13s       %s\n' "" "$(tail -n1 <<< "$p")"
