#!/bin/bash
# The gas scenarios of the paper (II convection, III + contacts, IV + radiation) on the three DEM
# beds: data/scenes/scenario{2,3,4}_{dilute,moderate,dense}.toml, each run to its statistically
# steady state (or its end time), timed, and summarised from its summary.json into
#   gas_scenarios.csv in benchmarks/results/
# (scene, particles, steps, simulated time, steady, wall seconds, gas solves and outer iterations,
# seconds in the gas solver, fallbacks to a transient window, enthalpy updates on the frozen flow
# and their seconds, mass and enthalpy balances of the last gas solution, the particles'
# outlet temperature, the window-mean heat by radiation and convection, git hash).
# Usage: bash benchmarks/gas/run_scenarios.sh [build-dir] [--quick] [--only NAME] [--jobs N]
#   build-dir  default: build, as in the README; nothing is built here
#   --jobs N   run N scenes at a time (default 1; each run is serial, so N = 2 uses both cores
#              of a 2-core machine; wall times then include the other run's memory traffic)
#   --quick    every scene shortened to 4 particle steps, CSV into a temporary directory that is
#              removed: checks that all nine scenes run (about a minute)
#   --only N   run only the scenes whose name contains N (e.g. dense, scenario4)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BUILD=$ROOT/build
QUICK=0
ONLY=
JOBS=1
while [ $# -gt 0 ]; do
  case $1 in
    --quick) QUICK=1 ;;
    --only) ONLY=$2; shift ;;
    --jobs) JOBS=$2; shift ;;
    *) BUILD=$1 ;;
  esac
  shift
done
GRANRAD=$BUILD/granrad
[ -x "$GRANRAD" ] || { echo "run_scenarios.sh: $GRANRAD not found: build first (README)" >&2; exit 1; }
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
CSV=$ROOT/benchmarks/results/gas_scenarios.csv
[ $QUICK = 1 ] && CSV=$OUT/gas_scenarios.csv
GIT=$(cd "$ROOT" && git describe --always --dirty 2>/dev/null || echo unknown)
echo "scene,particles,steps,time_s,steady,wall_s,gas_solves,gas_iterations,gas_seconds,gas_fallbacks,energy_updates,energy_seconds,mass_balance_relative,enthalpy_balance_relative,pressure_drop_Pa,outlet_T_mean_K,outlet_T_std_K,heat_radiation_W,heat_convection_W,git" > "$OUT/header.csv"
[[ $JOBS =~ ^[1-9][0-9]*$ ]] || { echo "run_scenarios.sh: --jobs needs a positive integer, got '$JOBS'" >&2; exit 1; }
run_one() {
  local scene=$1 name run_scene t0 t1 wall
  name=$(basename "$scene" .toml)
  run_scene=$scene
  if [ $QUICK = 1 ]; then
    # 4 steps: end = 4 dt, no steady criterion; packing paths made absolute
    run_scene=$OUT/$name.toml
    /usr/bin/python3 - "$scene" "$run_scene" <<'PY'
import re, sys
src, dst = sys.argv[1], sys.argv[2]
text = open(src).read()
dt = float(re.search(r"^dt = ([0-9.eE+-]+)", text, re.M).group(1))
text = re.sub(r"^end = .*$", f"end = {4 * dt}", text, flags=re.M)
text = re.sub(r"^until_steady = .*\n", "", text, flags=re.M)
text = re.sub(r"^steady_tolerance = .*\n", "", text, flags=re.M)
text = text.replace('packing = "../packings/', 'packing = "' + src.rsplit("/scenes/", 1)[0] + '/packings/')
open(dst, "w").write(text)
PY
  fi
  t0=$(date +%s.%N)
  "$GRANRAD" run "$run_scene" --out "$OUT/$name" --quiet
  t1=$(date +%s.%N)
  wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  /usr/bin/python3 - "$OUT/$name/summary.json" "$name" "$wall" "$GIT" > "$OUT/$name.row" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
g, t, p = d["gas"], d["time"], d["particles"]
h = p["heat_last_window"]
print(",".join(str(x) for x in [sys.argv[2], p["count"], t["steps"], t["end_s"], t["steady"], sys.argv[3], g["solves"],
                                g["iterations"], round(g["seconds"], 3), g.get("fallbacks", 0),
                                g.get("energy_updates", 0), round(g.get("energy_seconds", 0), 3),
                                "%.3g" % g["mass_balance_relative"],
                                "%.3g" % g["enthalpy_balance_relative"], "%.4g" % g["pressure_drop_Pa"],
                                "%.2f" % p["outlet"]["surface_T_mean_K"], "%.2f" % p["outlet"]["surface_T_std_K"],
                                "%.4g" % h["radiation_W"], "%.4g" % h["convection_W"], sys.argv[4]]))
PY
  echo "  $name: $wall s" >&2
}
names=()
for scene in "$ROOT"/data/scenes/scenario[234]_*.toml; do
  name=$(basename "$scene" .toml)
  [ -n "$ONLY" ] && [[ $name != *$ONLY* ]] && continue
  names+=("$name")
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n; done
  echo "  $name: started $(date -u +%H:%M:%S)" >&2
  run_one "$scene" &
done
# A failed run stops the script (set -e) with its own message; its row is then missing.
for pid in $(jobs -rp); do wait "$pid"; done
# The CSV is assembled only when every run finished, and moved into place in one step.
cp "$OUT/header.csv" "$OUT/all.csv"
for name in "${names[@]}"; do
  [ -f "$OUT/$name.row" ] || { echo "run_scenarios.sh: $name did not finish" >&2; exit 1; }
  cat "$OUT/$name.row" >> "$OUT/all.csv"
done
cp "$OUT/all.csv" "$CSV.tmp"
mv "$CSV.tmp" "$CSV"
/usr/bin/python3 "$ROOT/benchmarks/print_csv.py" "$CSV"
