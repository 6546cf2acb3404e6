#!/usr/bin/env bash
# Builds dom_sweep_bench (Release) and runs it; the CSV goes to benchmarks/results/dom_sweep.csv
# (committed; docs/performance.md explains the columns and shows the table).
#   bash benchmarks/run_benchmarks.sh                 # full run, best of 10 rounds
#   REPEATS=5 bash benchmarks/run_benchmarks.sh --quick
# Environment: BUILD_DIR (default <repo>/build), REPEATS (default 10). Extra arguments are passed
# to dom_sweep_bench (--quick: only the 0.01 m mesh; the CSV then holds only those rows). Run on an otherwise idle machine: the
# load average is printed before and after (stderr) so that noisy runs can be recognised.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
REPEATS="${REPEATS:-10}"
OUT="$ROOT/benchmarks/results/dom_sweep.csv"

LOG="$(mktemp)"
if ! { cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release &&
       cmake --build "$BUILD_DIR" -j 2 --target dom_sweep_bench; } >"$LOG" 2>&1; then
  cat "$LOG" >&2
  echo "run_benchmarks.sh: build failed (log above)" >&2
  rm -f "$LOG"
  exit 1
fi
rm -f "$LOG"

mkdir -p "$(dirname "$OUT")"
TMP="$(mktemp "${OUT}.XXXXXX")"
trap 'rm -f "$TMP"' EXIT
echo "before: $(uptime)" >&2
"$BUILD_DIR/benchmarks/dom_sweep_bench" --repeats "$REPEATS" "$@" | tee "$TMP"
echo "after:  $(uptime)" >&2
chmod 644 "$TMP"
mv "$TMP" "$OUT"
trap - EXIT
echo "wrote $OUT" >&2
