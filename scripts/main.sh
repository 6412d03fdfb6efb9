#!/usr/bin/env bash
# The README's main job: set up (idempotent), build, run the default sweep, write the report.
#   bash scripts/main.sh                       # results/default, TRIALS trials (default below)
#   TRIALS=3 OUT=results/quick bash scripts/main.sh
# The default sweep is every level (1, 2, 3), every method of libdock's table (the survey's seven
# and ours) and the protocol's 9 x 9 current grid with a few trials each, sized to take about 10
# minutes on a 2-core machine. Re-running the
# same command resumes an interrupted sweep (finished runs are skipped) and rewrites the report.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
build="${BUILD_DIR:-$here/build}"
out="${OUT:-$here/results/default}"
trials="${TRIALS:-10}"
jobs="$(nproc 2>/dev/null || echo 2)"

bash "$here/scripts/setup.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$jobs" --target dock-sweep dock-sim

echo "main: sweep of levels 1,2,3, every method, 9x9 currents, $trials trials into $out"
"$build/sil/dock-sweep" --out "$out" --levels 1,2,3 --methods all --grid protocol --trials "$trials"
"$here/.venv/bin/dock-tools" report "$out" --out "$out/report"
echo "main: report at $out/report/index.html (tables: $out/report/scores.md)"
