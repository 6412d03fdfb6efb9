#!/usr/bin/env bash
# Install proof: `cmake --install` the built libdock (its own subdirectory of the build, so only
# libdock's rules run) into a fresh temporary prefix, check what landed there, then configure,
# build and run tests/embedded/consumer, which finds it with find_package(libdock REQUIRED),
# links libdock::libdock and runs one step of every law.
#   install_consumer.sh <cmake> <libdock-binary-dir> <consumer-source-dir> <work-dir> [<c-compiler>]
set -euo pipefail
if [ "$#" -lt 4 ]; then
  echo "usage: $0 <cmake> <libdock-binary-dir> <consumer-source-dir> <work-dir> [<c-compiler>]" >&2
  exit 2
fi
cmake_bin="$1"
libdock_bin="$2"
consumer_src="$3"
work="$4"
cc="${5:-}"
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"

echo "== cmake --install $libdock_bin --prefix $prefix"
"$cmake_bin" --install "$libdock_bin" --prefix "$prefix"

status=0
lib="$(find "$prefix" -name libdock.a | head -n1)"
cfg="$(find "$prefix" -name libdockConfig.cmake | head -n1)"
[ -n "$lib" ] || { echo "FAIL libdock.a not installed"; status=1; }
[ -n "$cfg" ] || { echo "FAIL libdockConfig.cmake not installed"; status=1; }
for h in dock_types.h dock_law.h libdock.h; do
  [ -f "$prefix/include/libdock/$h" ] || { echo "FAIL include/libdock/$h not installed"; status=1; }
done
[ "$status" -eq 0 ] || exit 1

echo "== configure + build the consumer (find_package(libdock REQUIRED))"
cc_arg=()
[ -z "$cc" ] || cc_arg=(-DCMAKE_C_COMPILER="$cc")
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
"$cmake_bin" -S "$consumer_src" -B "$work/consumer-build" "${generator[@]}" "${cc_arg[@]}" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
"$cmake_bin" --build "$work/consumer-build"
found="$(grep -E '^libdock_DIR:' "$work/consumer-build/CMakeCache.txt" | cut -d= -f2-)"
echo "   libdock_DIR = $found"
case "$found" in
  "$prefix"/*) ;;
  *) echo "FAIL the consumer found libdock outside the temporary prefix"; exit 1 ;;
esac

echo "== run the consumer"
"$work/consumer-build/libdock_consumer"
