#!/usr/bin/env bash
# Cross-compile proof: builds libdock for a Cortex-M4F with Debian's arm-none-eabi-gcc through the
# toolchain file users use (cmake/arm-none-eabi.cmake), at -O2 with -fstack-usage and the full
# warning set + -Werror, into a libdock.a; then
#   - checks every object is Cortex-M4 / FPv4-SP-D16 / hard-float ABI (readelf -A),
#   - checks every libdock/src/*.c was compiled,
#   - runs the heap/stdio symbol check on the Arm archive,
#   - prints arm-none-eabi-size of every member and the total,
#   - prints the -fstack-usage figure of every function and fails if a *_step function uses more
#     than LIBDOCK_STEP_STACK_LIMIT (256) bytes or has a dynamic (or bounded dynamic) frame,
#   - prints the worst-case stack of every *_step through its libdock callees (-fcallgraph-info=su,
#     stack_depth.py; libm frames not included) and fails on the same limit; the go-around
#     supervisor's step, which wraps a law's step, gets the limit plus its own 64 bytes
#     (LIBDOCK_SUPERVISOR_STACK_BYTES, docs/go-around.md);
#   - builds it again with the parameter names and units compiled in (-DLIBDOCK_PARAM_NAMES=ON;
#     the cross build leaves them out by default) and prints what they cost in flash.
#   cross_compile.sh <source-dir> <work-dir>
set -euo pipefail
if [ "$#" -ne 2 ]; then
  echo "usage: $0 <source-dir> <work-dir>" >&2
  exit 2
fi
src="$(cd "$1" && pwd)"
work="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
limit="${LIBDOCK_STEP_STACK_LIMIT:-256}"
supervisor_bytes="${LIBDOCK_SUPERVISOR_STACK_BYTES:-64}"
prefix="${ARM_NONE_EABI_PREFIX:-arm-none-eabi-}"
for t in gcc ar nm size readelf; do
  if ! command -v "${prefix}$t" > /dev/null; then
    echo "cross_compile: ${prefix}$t not found (Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi, see scripts/setup.sh)" >&2
    exit 2
  fi
done

warnings="-std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wshadow -Wdouble-promotion -Wfloat-equal -Wstrict-prototypes"
rm -rf "$work"
mkdir -p "$work"
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
echo "== configure (toolchain file cmake/arm-none-eabi.cmake)"
cmake -S "$src/libdock" -B "$work/build" "${generator[@]}" \
  -DCMAKE_TOOLCHAIN_FILE="$src/cmake/arm-none-eabi.cmake" \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG -fstack-usage -fcallgraph-info=su $warnings" > "$work/configure.log" 2>&1 \
  || { cat "$work/configure.log"; echo "cross_compile: configure failed"; exit 1; }
echo "== build"
cmake --build "$work/build" --verbose > "$work/build.log" 2>&1 \
  || { cat "$work/build.log"; echo "cross_compile: build failed"; exit 1; }
grep -m1 -- "-fstack-usage" "$work/build.log" | sed 's/^/   /' || true

archive="$(find "$work/build" -name 'libdock.a' | head -n1)"
if [ -z "$archive" ]; then
  echo "cross_compile: no libdock.a produced"
  exit 1
fi
status=0

echo "== objects: Arm attributes"
objdir="$work/objects"
mkdir -p "$objdir"
(cd "$objdir" && "${prefix}ar" x "$archive")
nobj=0
for o in "$objdir"/*.o "$objdir"/*.obj; do
  [ -e "$o" ] || continue
  nobj=$((nobj + 1))
  attrs="$("${prefix}readelf" -A "$o")"
  if ! grep -q 'Tag_CPU_name: "7E-M"' <<< "$attrs" || ! grep -q 'Tag_FP_arch: VFPv4-D16' <<< "$attrs" \
     || ! grep -q 'Tag_ABI_VFP_args: VFP registers' <<< "$attrs" || ! grep -q 'Tag_THUMB_ISA_use: Thumb-2' <<< "$attrs"; then
    echo "FAIL $(basename "$o") is not built for Cortex-M4 + FPv4-SP-D16 + hard-float + Thumb-2:"
    sed 's/^/   /' <<< "$attrs"
    status=1
  fi
done
nsrc="$(find "$src/libdock/src" -maxdepth 1 -name '*.c' | wc -l)"
echo "   $nobj object(s) in libdock.a, $nsrc source(s) in libdock/src"
if [ "$nobj" -ne "$nsrc" ] || [ "$nsrc" -eq 0 ]; then
  echo "FAIL not every libdock/src/*.c is in the Arm libdock.a (libdock/CMakeLists.txt module list?)"
  status=1
fi

echo "== symbols needed by the Arm libdock.a"
bash "$here/check_symbols.sh" "${prefix}nm" "$archive" || status=1

echo "== bare-metal link: arm_link_main.c + libdock.a + newlib libm (nosys.specs, --gc-sections)"
elf="$work/arm_link_check.elf"
if "${prefix}gcc" -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb -O2 $warnings \
     -ffunction-sections -fdata-sections -I"$src/libdock/include" "$here/arm_link_main.c" "$archive" -lm \
     --specs=nosys.specs -Wl,--gc-sections -Wl,-Map="$work/arm_link_check.map" -o "$elf" > "$work/link.log" 2>&1; then
  "${prefix}size" "$elf" | sed 's|'"$work"'/||; s/^/   /'
  # Size of the libdock functions and data kept in the image (nm -S of the symbols libdock defines).
  kept=0
  ours="$("${prefix}nm" --defined-only "$archive" | awk 'NF == 3 {print $3}' | sort -u)"
  while read -r _addr size _type name; do
    if grep -qxF "$name" <<< "$ours"; then kept=$((kept + 16#$size)); fi
  done < <("${prefix}nm" -S "$elf" | awk 'NF == 4')
  echo "   (the image includes newlib's startup and libm.) libdock functions + data kept in it: $kept bytes"
else
  cat "$work/link.log"
  echo "FAIL the Arm libdock.a does not link into a bare-metal image"
  status=1
fi

echo "== code size (${prefix}size, bytes)"
"${prefix}size" -t "$archive" | sed 's|'"$work"'/build/||'

echo "== stack usage (-fstack-usage, bytes; limit for *_step: $limit)"
mapfile -t sus < <(find "$work/build" -name '*.su' | sort)
if [ "${#sus[@]}" -ne "$nsrc" ]; then
  echo "FAIL expected $nsrc .su files, found ${#sus[@]}"
  status=1
fi
nstep=0
printf '   %-40s %6s  %s\n' "function" "bytes" "kind"
while IFS=$'\t' read -r loc bytes kind; do
  fn="${loc##*:}"
  mark=""
  if [[ "$fn" == *_step ]]; then
    nstep=$((nstep + 1))
    if [[ "$kind" == *dynamic* ]]; then
      mark="  <- FAIL: dynamic stack"
      status=1
    elif [ "$bytes" -gt "$limit" ]; then
      mark="  <- FAIL: over $limit bytes"
      status=1
    fi
  fi
  printf '   %-40s %6s  %s%s\n' "$fn" "$bytes" "$kind" "$mark"
done < <(cat "${sus[@]}" | sort -t$'\t' -k1,1)
echo "   $nstep *_step function(s) checked"
if [ "$nstep" -eq 0 ]; then
  echo "FAIL no *_step function found"
  status=1
fi

echo "== worst-case stack of every *_step through its libdock callees (-fcallgraph-info=su; limit $limit)"
mapfile -t cis < <(find "$work/build" -name '*.ci' | sort)
if ! command -v python3 > /dev/null; then
  echo "FAIL python3 not found (needed by stack_depth.py; Debian: python3)"
  status=1
elif [ "${#cis[@]}" -ne "$nsrc" ]; then
  echo "FAIL expected $nsrc .ci files, found ${#cis[@]}"
  status=1
else
  python3 "$here/stack_depth.py" "$limit" --limit "dock_go_around_step=$((limit + supervisor_bytes))" "${cis[@]}" ||
    status=1
fi
echo "== flash cost of the parameter names (LIBDOCK_PARAM_NAMES=ON against the default OFF)"
if cmake -S "$src/libdock" -B "$work/build-names" "${generator[@]}" \
     -DCMAKE_TOOLCHAIN_FILE="$src/cmake/arm-none-eabi.cmake" -DCMAKE_BUILD_TYPE=Release -DLIBDOCK_PARAM_NAMES=ON \
     -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG $warnings" > "$work/configure-names.log" 2>&1 \
   && cmake --build "$work/build-names" > "$work/build-names.log" 2>&1; then
  names_archive="$(find "$work/build-names" -name 'libdock.a' | head -n1)"
  off_total="$("${prefix}size" -t "$archive" | awk 'END {print $1 + $2}')"
  on_total="$("${prefix}size" -t "$names_archive" | awk 'END {print $1 + $2}')"
  echo "   text + data of libdock.a: $off_total bytes without names, $on_total with: $((on_total - off_total)) bytes"
else
  cat "$work/configure-names.log" "$work/build-names.log"
  echo "FAIL the Arm build with LIBDOCK_PARAM_NAMES=ON"
  status=1
fi

if [ "$status" -ne 0 ]; then
  echo "cross_compile: FAILED"
else
  echo "cross_compile: OK"
fi
exit "$status"
