#!/usr/bin/python3
"""What the gas mesh does to the coupled scenario results: the paper's 6200 cells against a
mesh refined twice in every direction (49 600 cells), for the particles of a run as they are.

    gas_mesh_study.py GRANRAD RUN_DIR SCENE [--out CSV] [--refine 2] [--steps 10] [--fallback-window S]

RUN_DIR is the output directory of a run of SCENE (e.g. data/scenes/scenario4_dense.toml run to
its steady state); its particles.csv gives every sphere's position and surface temperature. The
study freezes them (no motion, --steps particle steps of 1 ms, so the particles do not change) and
solves the gas steady at each step (SIMPLE, the scene's settings; the films of Eqs. 8-10 and the
gas converge together over the steps), on the scene's mesh and on the
refined one, with the same sphere-cell overlaps recomputed on each mesh. It compares what the
particles see: the convective heat to them (total, gained, lost, and by bulk row of 0.02 m),
the gas temperature and slip at the spheres (through their Q_conv), the pressure drop and the
gas leaving through the outlet. Writes one CSV row per mesh (benchmarks/results/gas_mesh_study.csv
by default). docs/gas.md, "The gas mesh".
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile


def frozen_scene(scene_text, packing, refine, steps, fallback_window=0.0):
    t = scene_text
    t = re.sub(r'^packing = ".*"', f'packing = "{packing}"', t, flags=re.M)
    t = re.sub(r"^velocity = \[.*\]( *#.*)?$", "velocity = [0.0, 0.0, 0.0]", t, count=1, flags=re.M)
    t = re.sub(r"^temperature = 298.15 +# \[K\] enter at 298.15 K", "temperature = 298.15", t, flags=re.M)
    t = re.sub(r"^dt = 0.5 .*$", "dt = 0.001", t, count=1, flags=re.M)
    # `steps` steps of 1 ms with the gas solved at each: the particles' films (Eqs. 8-10, at the gas
    # state of the last solve) and the gas converge together while the spheres stay as they are.
    t = re.sub(r"^end = .*$", f"end = {steps * 0.001:g}", t, count=1, flags=re.M)
    t = re.sub(r"^every = (\d+) +# the flow every.*$", "every = 1", t, count=1, flags=re.M)
    t = re.sub(r"^energy_every = .*\n", "", t, flags=re.M)
    t = re.sub(r"^until_steady = .*\n", "", t, flags=re.M)
    t = re.sub(r"^steady_tolerance = .*\n", "", t, flags=re.M)
    # [motion] recycles at the outlet: frozen spheres never get there, drop the table.
    t = re.sub(r"^\[motion\]\n(?:[^\[\n].*\n|\n)*", "", t, flags=re.M)
    # The fallback would hide a failed steady solve: the study wants the steady state itself.
    for key in ("fallback_window", "fallback_dt", "pimple_relax_u"):
        t = re.sub(rf"^{key} = .*\n", "", t, flags=re.M)
    t = re.sub(r"^max_iterations = .*$", "max_iterations = 4000", t, flags=re.M)
    if fallback_window > 0:
        # Where the gas on this mesh has no steady state that SIMPLE finds, a transient window
        # from the last solution stands in for the steady solve (as in the scenes).
        t = re.sub(r"^max_iterations = .*$", "max_iterations = 500\n"
                   f"fallback_window = {fallback_window:g}\nfallback_dt = 0.05\npimple_relax_u = 0.6", t, flags=re.M)
    if refine > 1:
        t = re.sub(r"^x = \{ cells = (\d+) \}", lambda m: f"x = {{ cells = {int(m.group(1)) * refine} }}", t, flags=re.M)
        t = re.sub(r"^z = \{ cells = (\d+) \}", lambda m: f"z = {{ cells = {int(m.group(1)) * refine} }}", t, flags=re.M)
        t = re.sub(r"(\{ length = [0-9.]+, cells = )(\d+)", lambda m: m.group(1) + str(int(m.group(2)) * refine), t)
    return t


def rows_of(particles_csv):
    # convective heat by bulk row (row 1 at the top of the bed, 0.02 m rows in y in [0.1, 0.2])
    rows = [0.0] * 5
    with open(particles_csv) as f:
        for r in csv.DictReader(f):
            y = float(r["y"])
            k = min(4, max(0, int((0.2 - y) / 0.02)))
            rows[k] += float(r["Q_conv"])
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("granrad")
    ap.add_argument("run_dir")
    ap.add_argument("scene")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "results",
                                                  "gas_mesh_study.csv"))
    ap.add_argument("--refine", type=int, default=2)
    ap.add_argument("--steps", type=int, default=10, help="frozen steps (film and gas iterations)")
    ap.add_argument("--fallback-window", type=float, default=0.0,
                    help="[s] a failed steady solve is replaced by this much transient gas (0: it stops the study)")
    a = ap.parse_args()
    work = tempfile.mkdtemp()
    packing = os.path.join(work, "frozen.csv")
    # The moving bed's spheres that straddle the inlet or outlet face (entering or leaving when
    # the run ended) are left out: a frozen bed must lie inside the box.
    kept = dropped = 0
    with open(os.path.join(a.run_dir, "particles.csv")) as f, open(packing, "w") as g:
        g.write("x,y,z,r,T\n")
        for r in csv.DictReader(f):
            x, rad = float(r["x"]), float(r["r"])
            if x - rad < -1e-4 or x + rad > 0.4 + 1e-4:
                dropped += 1
                continue
            kept += 1
            g.write(f'{r["x"]},{r["y"]},{r["z"]},{r["r"]},{r["T_surface"]}\n')
    print(f"frozen bed: {kept} spheres, {dropped} straddling x = 0 or 0.4 m left out", file=sys.stderr)
    text = open(a.scene).read()
    git = subprocess.run(["git", "describe", "--always", "--dirty"], capture_output=True, text=True,
                         cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip() or "unknown"
    out_rows = []
    for refine in (1, a.refine):
        scene = os.path.join(work, f"frozen_r{refine}.toml")
        open(scene, "w").write(frozen_scene(text, packing, refine, a.steps, a.fallback_window))
        out = os.path.join(work, f"out_r{refine}")
        r = subprocess.run([a.granrad, "run", scene, "--out", out, "--quiet"], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"gas_mesh_study: refine {refine}: {r.stderr.strip()}")
        d = json.load(open(os.path.join(out, "summary.json")))
        g, h = d["gas"], d["particles"]["heat_last_step"]
        cells = d["mesh"]["cells"] if isinstance(d["mesh"].get("cells"), int) else None
        rows = rows_of(os.path.join(out, "particles.csv"))
        out_rows.append([refine, cells, g["iterations"], g.get("fallbacks", 0), round(g["seconds"], 2),
                         "%.6g" % h["convection_W"],
                         "%.6g" % h["convection_gained_W"], "%.6g" % h["convection_lost_W"]] +
                        ["%.6g" % q for q in rows] +
                        ["%.5g" % g["pressure_drop_Pa"], "%.6g" % g["enthalpy_out_W"], "%.3g" % g["mass_balance_relative"],
                         git])
        print(f"refine {refine}: {g['iterations']} outer iterations, {g.get('fallbacks', 0)} fallbacks, "
              f"{g['seconds']:.1f} s, convection "
              f"{h['convection_W']:.2f} W, rows {', '.join('%.2f' % q for q in rows)} W", file=sys.stderr)
    with open(a.out, "w") as f:
        f.write("refine,cells,gas_iterations,gas_fallbacks,gas_seconds,Q_conv_W,Q_conv_gained_W,Q_conv_lost_W,"
                "Q_conv_row1_W,Q_conv_row2_W,Q_conv_row3_W,Q_conv_row4_W,Q_conv_row5_W,pressure_drop_Pa,"
                "enthalpy_out_W,mass_balance_relative,git\n")
        for r in out_rows:
            f.write(",".join(str(x) for x in r) + "\n")
    print("wrote", a.out, file=sys.stderr)


main()
