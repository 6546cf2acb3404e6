#!/bin/bash
# Self-test of compare_debeer.py (not part of CTest): run from anywhere,
#   bash benchmarks/debeer/test_compare.sh
# 1. Feeds each 800 C P1 file itself, reformatted as a fake granrad particles.csv, with
#    --packing: the pebble-by-pebble RMS against P1 must be 0 (every pebble matched), and the
#    granrad-vs-experiment RMS must equal the P1-vs-experiment baseline the script prints (the
#    same rule on the same pebbles), for every x rule.
# 2. Bad input: a non-numeric temperature, a missing column, a duplicate id and a file that is
#    not there must each give exit status 1, a message naming the file (and the row), and no
#    output directory (nor a leftover temporary one).
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
py=/usr/bin/python3
cmp="$py $here/compare_debeer.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
ok() { echo "ok   - $*"; }
bad() { echo "FAIL - $*"; fail=1; }

fake() {  # P1 file -> fake granrad particles.csv (T_surface = P1's T)
  $py - "$1" "$2" <<'EOF'
import sys
src, dst = sys.argv[1], sys.argv[2]
rows = [l.strip().split(",") for l in open(src)][1:]
with open(dst, "w") as f:
    f.write("# fake granrad particles.csv made from %s\n" % src)
    f.write("id,set,x,y,z,r,T_surface,T_surface_extrapolated,T_centre,Q_rad,Q_conv,Q_contact,passes\n")
    for i, v in enumerate(rows):
        f.write(f"{i + 1000},bed,{v[0]},{v[1]},{v[2]},0.03,{v[3]},{v[3]},{v[3]},0,0,0,0\n")
EOF
}

for variant in full radiation; do
  fake "$root/data/reference/debeer/p1_${variant}_800.csv" "$tmp/p1_$variant.csv"
  for method in window quadratic bins; do
    out="$tmp/out_${variant}_$method"
    log=$($cmp --granrad "$tmp/p1_$variant.csv" --case 800 --variant $variant --packing p1_$variant \
          --x-method $method --out "$out" 2>&1)
    rc=$?
    if [ $rc -ne 0 ]; then bad "$variant/$method: exit $rc: $log"; continue; fi
    for f in pebbles.csv comparison.json pebbles_T_vs_x.png; do
      [ -s "$out/$f" ] || bad "$variant/$method: $f missing"
    done
    printed=$(echo "$log" | sed -n 's/^baseline P1 vs experiment.*rms \([^ ]*\) K.*/\1/p')
    $py - "$out/comparison.json" "$printed" "$variant/$method" <<'EOF' || fail=1
import json, sys
r = json.load(open(sys.argv[1])); printed = float(sys.argv[2]); tag = sys.argv[3]
g = r["granrad_vs_p1"]; ge = r["granrad_vs_experiment"]; pe = r["p1_vs_experiment"]
checks = [
    ("pebble by pebble", g["method"].startswith("pebble by pebble")),
    ("all matched", g["n_matched"] == r["n_p1"] == r["n_granrad"] and g["n_unmatched_granrad"] == 0),
    ("rms vs P1 = 0", g["rms_K"] == 0.0 and g["max_abs_K"] == 0.0),
    ("granrad-vs-exp rms = P1-vs-exp rms", ge["rms_K"] == pe["rms_K"] and ge["mean_K"] == pe["mean_K"]),
    ("printed baseline = json", abs(printed - pe["rms_K"]) <= 1e-5 * pe["rms_K"]),
    ("matched-subset P1 = baseline", r["p1_matched_vs_experiment"]["rms_K"] == pe["rms_K"]),
]
bad = [n for n, c in checks if not c]
print(("FAIL - %s: %s" % (tag, ", ".join(bad))) if bad else
      "ok   - %s: rms vs P1 %g K over %d pebbles; vs experiment granrad %.4f K = baseline %.4f K (printed %s)"
      % (tag, g["rms_K"], g["n"], ge["rms_K"], pe["rms_K"], sys.argv[2]))
sys.exit(1 if bad else 0)
EOF
  done
done

# Bad input.
src="$tmp/p1_full.csv"
check_bad() {  # name file expected-substring...
  local name=$1 file=$2; shift 2
  local out="$tmp/bad_$name"
  local log
  log=$($cmp --granrad "$file" --case 800 --variant full --packing p1_full --out "$out" 2>&1)
  local rc=$?
  local okk=1
  [ $rc -eq 1 ] || { bad "$name: exit status $rc, expected 1"; okk=0; }
  for s in "$@"; do
    echo "$log" | grep -qF -- "$s" || { bad "$name: message lacks '$s': $log"; okk=0; }
  done
  [ -e "$out" ] && { bad "$name: output directory written"; okk=0; }
  ls -a "$tmp" | grep -q "^\.bad_$name\.tmp-" && { bad "$name: temporary directory left"; okk=0; }
  [ $okk -eq 1 ] && ok "$name: exit 1, '$(echo "$log" | tail -1)'"
}
sed '10s/,bed,\([^,]*\),\([^,]*\),\([^,]*\),0.03,[^,]*,/,bed,\1,\2,\3,0.03,hot,/' "$src" > "$tmp/nan.csv"
check_bad non-numeric "$tmp/nan.csv" "$tmp/nan.csv" "row 8 (line 10)" "T_surface" "'hot'"
sed 's/^id,set,x,y,z,r,T_surface,/id,set,x,y,z,r,T_s,/' "$src" > "$tmp/nocol.csv"
check_bad missing-column "$tmp/nocol.csv" "$tmp/nocol.csv" "T_surface"
sed '12s/^[0-9]*,/1000,/' "$src" > "$tmp/dup.csv"
check_bad duplicate-id "$tmp/dup.csv" "$tmp/dup.csv" "row 10" "duplicate id 1000"
sed '20s/,0,0,0,0$/,0,0/' "$src" > "$tmp/short.csv"
check_bad short-row "$tmp/short.csv" "$tmp/short.csv" "row 18 (line 20)" "expected 13 values"
check_bad no-file "$tmp/nothere.csv" "$tmp/nothere.csv" "cannot open"

# An existing output directory is replaced only by a complete new one.
mkdir -p "$tmp/keep" && echo old > "$tmp/keep/marker"
$cmp --granrad "$tmp/nan.csv" --case 800 --variant full --out "$tmp/keep" >/dev/null 2>&1
[ -f "$tmp/keep/marker" ] && ok "bad input leaves an existing output directory untouched" || bad "existing output clobbered"

if [ $fail -eq 0 ]; then echo "test_compare.sh: all passed"; else echo "test_compare.sh: FAILED"; fi
exit $fail
