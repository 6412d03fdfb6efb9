#!/usr/bin/env bash
# Builds and runs the libFuzzer target over dock_law_step (tests/fuzz/fuzz_dock_law.c).
#   run_fuzz.sh build <source-dir> <work-dir>
#       compiles every libdock/src/*.c and the target with clang (14) and
#       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all into <work-dir>/fuzz_dock_law
#   run_fuzz.sh run <work-dir> <method-name>|any <seconds> <seed>
#       one bounded run with the method forced (LIBDOCK_FUZZ_METHOD), or, with "any", taken from
#       the input's first byte (the ids of the table of the laws and the invalid ids 0 and
#       DOCK_METHOD_COUNT + 1); corpus in <work-dir>/corpus/<method>, crash artifacts in
#       <work-dir>/artifacts/; libFuzzer's -seed is <seed> (tests/fuzz/CMakeLists.txt: the method
#       id from the table of the laws, DOCK_METHOD_COUNT + 1 for any),
#       so a run starts from the same random state every time. Fails on any crash, leak, timeout
#       or sanitizer report. Prints the number of executions.
set -euo pipefail
cmd="${1:-}"
case "$cmd" in
  build)
    [ "$#" -eq 3 ] || { echo "usage: $0 build <source-dir> <work-dir>" >&2; exit 2; }
    src="$(cd "$2" && pwd)"
    work="$3"
    clang_bin="${LIBDOCK_FUZZ_CC:-}"
    if [ -z "$clang_bin" ]; then
      for c in clang-14 clang; do
        if command -v "$c" > /dev/null; then clang_bin="$c"; break; fi
      done
    fi
    if [ -z "$clang_bin" ]; then
      echo "run_fuzz: clang not found (Debian: clang libclang-rt-14-dev, see scripts/setup.sh)" >&2
      exit 2
    fi
    mkdir -p "$work/obj"
    flags=(-std=c99 -g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
           -fno-sanitize-recover=all -I"$src/libdock/include"
           -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Wfloat-equal -Wstrict-prototypes)
    echo "run_fuzz: $("$clang_bin" --version | head -n1)"
    objs=()
    n=0
    for f in "$src"/libdock/src/*.c; do
      o="$work/obj/$(basename "$f" .c).o"
      "$clang_bin" "${flags[@]}" -c "$f" -o "$o"
      objs+=("$o")
      n=$((n + 1))
    done
    "$clang_bin" "${flags[@]}" -Wno-float-equal -c "$src/tests/fuzz/fuzz_dock_law.c" -o "$work/obj/fuzz_dock_law.o"
    "$clang_bin" -fsanitize=fuzzer,address,undefined "$work/obj/fuzz_dock_law.o" "${objs[@]}" -lm \
      -o "$work/fuzz_dock_law"
    echo "run_fuzz: built $work/fuzz_dock_law from $n libdock source(s)"
    ;;
  run)
    [ "$#" -eq 5 ] || { echo "usage: $0 run <work-dir> <method-name>|any <seconds> <seed>" >&2; exit 2; }
    work="$2"
    method="$3"
    seconds="$4"
    seed="$5"
    bin="$work/fuzz_dock_law"
    [ -x "$bin" ] || { echo "run_fuzz: $bin not built (run the fuzz.build test first)" >&2; exit 2; }
    [[ "$seed" =~ ^[0-9]+$ ]] || { echo "run_fuzz: seed '$seed' is not a number" >&2; exit 2; }
    corpus="$work/corpus/$method"
    mkdir -p "$corpus" "$work/artifacts"
    log="$work/fuzz-$method.log"
    set +e
    forced="$method"
    [ "$method" != "any" ] || forced=""
    LIBDOCK_FUZZ_METHOD="$forced" \
    ASAN_OPTIONS="abort_on_error=1:detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
      "$bin" -max_total_time="$seconds" -seed="$seed" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$work/artifacts/$method-" "$corpus" > "$log" 2>&1
    rc=$?
    set -e
    runs="$(grep -oE 'Done [0-9]+ runs' "$log" | grep -oE '[0-9]+' | tail -n1 || true)"
    units="$(find "$corpus" -type f | wc -l)"
    if [ "$rc" -ne 0 ] || [ -z "$runs" ]; then
      tail -n 60 "$log"
      echo "run_fuzz: $method FAILED (exit $rc); artifacts in $work/artifacts/"
      exit 1
    fi
    grep -E '^(stat::|#[0-9]+ +DONE)' "$log" || true
    echo "run_fuzz: $method: $runs executions in $seconds s, corpus $units unit(s), no crash"
    ;;
  *)
    echo "usage: $0 build <source-dir> <work-dir> | run <work-dir> <method-name>|any <seconds> <seed>" >&2
    exit 2
    ;;
esac
