#!/usr/bin/env bash
# Regenerate the particle-radiation study results and charts of docs/verification.md
# ("Particles and radiation"): build particle_study (own build directory), run all three
# studies into benchmarks/results/particle_*.csv, draw docs/figures/particle_*.png with
# benchmarks/plot_particles.py.
# usage: bash benchmarks/make_particle_figures.sh [BUILD_DIR]   (default: build-particle-figures)
# Needs the packages of setup.sh and Debian's python3-matplotlib (/usr/bin/python3).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="${1:-$root/build-particle-figures}"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j 2 --target particle_study
start=$(date +%s)
"$build/benchmarks/particle_study" all --out "$root/benchmarks/results"
echo "study: $(( $(date +%s) - start )) s"
/usr/bin/python3 "$here/plot_particles.py" "$root/benchmarks/results" "$root/docs/figures"
