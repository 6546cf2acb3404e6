#!/usr/bin/env bash
# The shell-conduction benchmark: same as `bash benchmarks/run_benchmarks.sh shell [ARGS]`
# (writes benchmarks/results/shell_bench.csv; see that script for the options).
exec bash "$(dirname "${BASH_SOURCE[0]}")/run_benchmarks.sh" shell "$@"
