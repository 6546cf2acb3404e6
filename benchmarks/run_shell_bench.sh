#!/usr/bin/env bash
# Builds shell_bench (Release) and runs it; the CSV goes to benchmarks/results/shell_bench.csv
# (committed; docs/performance.md, section "Particle shell conduction", explains it).
#   bash benchmarks/run_shell_bench.sh                 # full run, best of 10 rounds
#   REPEATS=3 bash benchmarks/run_shell_bench.sh --quick
# Environment: BUILD_DIR (default <repo>/build), REPEATS (default 10). Extra arguments are passed
# to shell_bench (--quick: only the 5000-particle case). Run on an otherwise idle machine: the
# load average is printed before and after (stderr) so that noisy runs can be recognised.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
REPEATS="${REPEATS:-10}"
OUT="$ROOT/benchmarks/results/shell_bench.csv"

LOG="$(mktemp)"
if ! { cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release &&
       cmake --build "$BUILD_DIR" -j 2 --target shell_bench; } >"$LOG" 2>&1; then
  cat "$LOG" >&2
  echo "run_shell_bench.sh: build failed (log above)" >&2
  rm -f "$LOG"
  exit 1
fi
rm -f "$LOG"

mkdir -p "$(dirname "$OUT")"
TMP="$(mktemp "${OUT}.XXXXXX")"
trap 'rm -f "$TMP"' EXIT
echo "before: $(uptime)" >&2
"$BUILD_DIR/benchmarks/shell_bench" --repeats "$REPEATS" "$@" | tee "$TMP"
echo "after:  $(uptime)" >&2
mv "$TMP" "$OUT"
trap - EXIT
echo "wrote $OUT" >&2
