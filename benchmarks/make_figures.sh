#!/usr/bin/env bash
# Regenerate the study results and the charts of docs/verification.md:
#   build dom_study (own build directory), run all four studies into benchmarks/results/,
#   draw docs/figures/*.png with benchmarks/plot_verification.py.
# usage: bash benchmarks/make_figures.sh [BUILD_DIR]     (default: build-figures in the repository)
# Needs the packages of setup.sh and Debian's python3-matplotlib (/usr/bin/python3).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build-figures}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j 2 --target dom_study
start=$(date +%s)
"$build/benchmarks/dom_study" all --out "$root/benchmarks/results"
echo "study: $(( $(date +%s) - start )) s"
/usr/bin/python3 "$here/plot_verification.py" "$root/benchmarks/results" "$root/docs/figures"
