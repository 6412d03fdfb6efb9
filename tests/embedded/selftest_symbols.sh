#!/usr/bin/env bash
# Self-test of check_symbols.sh, so that the symbol check is known to be able to fail:
# an archive that calls malloc/free/printf/strcpy/strlen/sin must be rejected with each symbol
# named, and an archive that calls only sinf/atan2f must pass.
#   selftest_symbols.sh <cc> <ar> <nm> <work-dir>
set -euo pipefail
cc="$1"; ar_tool="$2"; nm_tool="$3"; work="$4"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$work" && mkdir -p "$work"
"$cc" -O0 -fno-builtin -c "$here/bad_symbols.c" -o "$work/bad.o"
"$cc" -O2 -c "$here/good_symbols.c" -o "$work/good.o"
"$ar_tool" rcs "$work/libbad.a" "$work/bad.o"
"$ar_tool" rcs "$work/libgood.a" "$work/good.o"
status=0
if bash "$here/check_symbols.sh" "$nm_tool" "$work/libbad.a" > "$work/bad.txt"; then
  echo "FAIL check_symbols accepted an archive that uses malloc/printf"
  status=1
fi
cat "$work/bad.txt"
for want in "FAIL heap symbol: malloc" "FAIL heap symbol: free" "FAIL not a libm float function or a libgcc helper: sin" \
            "FAIL not a libm float function or a libgcc helper: strcpy"; do
  grep -qxF "$want" "$work/bad.txt" || { echo "FAIL missing report line: $want"; status=1; }
done
# printf("%s\n") may be compiled to puts: either is stdio.
grep -qE '^FAIL stdio symbol: (printf|puts)$' "$work/bad.txt" || { echo "FAIL printf/puts not reported"; status=1; }
if ! bash "$here/check_symbols.sh" "$nm_tool" "$work/libgood.a"; then
  echo "FAIL check_symbols rejected an archive that uses only sinf/atan2f"
  status=1
fi
[ "$status" -eq 0 ] && echo "selftest_symbols: OK"
exit "$status"
