#!/usr/bin/env bash
# Builds one benchmark (Release) and runs it; its CSV goes to benchmarks/results/ (committed;
# docs/performance.md explains the columns and shows the tables).
#   bash benchmarks/run_benchmarks.sh                 # DOM sweep: dom_sweep_bench -> dom_sweep.csv
#   bash benchmarks/run_benchmarks.sh shell           # shells: shell_bench -> shell_bench.csv
#   REPEATS=5 bash benchmarks/run_benchmarks.sh --quick
# Environment: BUILD_DIR (default <repo>/build), REPEATS (default 10). Other arguments are
# passed to the benchmark (--quick: dom_sweep_bench only the 0.01 m mesh, shell_bench only
# 5000 particles; the CSV then holds only those rows). Run on an otherwise idle machine: the
# load average is printed before and after (stderr) so that noisy runs can be recognised.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD_DIR="${BUILD_DIR:-$ROOT/build}"
REPEATS="${REPEATS:-10}"
TARGET=dom_sweep_bench
OUT="$ROOT/benchmarks/results/dom_sweep.csv"
if [ "${1:-}" = "shell" ]; then
  TARGET=shell_bench
  OUT="$ROOT/benchmarks/results/shell_bench.csv"
  shift
fi

LOG="$(mktemp)"
if ! { cmake -S "$ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release &&
       cmake --build "$BUILD_DIR" -j 2 --target "$TARGET"; } >"$LOG" 2>&1; then
  cat "$LOG" >&2
  echo "run_benchmarks.sh: build of $TARGET failed (log above)" >&2
  rm -f "$LOG"
  exit 1
fi
rm -f "$LOG"

mkdir -p "$(dirname "$OUT")"
TMP="$(mktemp "${OUT}.XXXXXX")"
trap 'rm -f "$TMP"' EXIT
echo "before: $(uptime)" >&2
"$BUILD_DIR/benchmarks/$TARGET" --repeats "$REPEATS" "$@" | tee "$TMP"
echo "after:  $(uptime)" >&2
chmod 644 "$TMP"
mv "$TMP" "$OUT"
trap - EXIT
echo "wrote $OUT" >&2
