#!/usr/bin/python3
"""Convert the P1 studies' pebble positions into granrad packing CSVs and check them.

    make_p1_packings.py [--stats-only]

Reads data/reference/debeer/p1_full_800.csv and p1_radiation_800.csv (copies of the shared De
Beer files, provenance in data/reference/debeer/README.md) and writes
data/packings/debeer_p1_full.csv and data/packings/debeer_p1_radiation.csv: '#' provenance
lines, then `id,x,y,z,r`, id = the 0-based row of the P1 file, x, y, z copied verbatim (the
same decimal strings, so a granrad run on them can be matched to the P1 pebbles to < 1e-9 m),
r = 0.03. Prints, for each, the containment in the 0.42 m cube and the overlap statistics
(sphere-wall and sphere-sphere), which are also written into the comment lines.

Positions are NOT modified: pebbles that cross a wall are reported, not moved (see the
README: granrad's scene check rejects a sphere that leaves the domain).
"""
import os
import sys

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
REF = os.path.join(ROOT, "data", "reference", "debeer")
OUT = os.path.join(ROOT, "data", "packings")
R = 0.03
L = 0.42
COMMIT = "796db42"
SOURCES = {
    "debeer_p1_full.csv": ("p1_full_800.csv",
                           "raw-publications-data/ESR5/radiation/validation_pebbleBedVacuum/fullHeatTransfer/800",
                           "P1 model, radiation + contact conduction, 800 C case (332 pebbles)"),
    "debeer_p1_radiation.csv": ("p1_radiation_800.csv",
                                "raw-publications-data/ESR5/radiation/validation_pebbleBedVacuum/radiationOnly/800",
                                "P1 model, radiation only, 800 C case (330 pebbles; the 400 C radiation-only run "
                                "has identical positions)"),
}


def read_p1(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        if header != ["x_m", "y_m", "z_m", "T_K"]:
            sys.exit(f"{path}: unexpected header {header}")
        for n, line in enumerate(f, start=2):
            v = line.strip().split(",")
            if len(v) != 4:
                sys.exit(f"{path}: line {n}: expected 4 values")
            rows.append(v)
    return rows


def stats(p):
    """Containment and overlap statistics of spheres of radius R at centres p (N x 3), in m."""
    s = {"n": len(p)}
    wall = []  # (penetration, index, wall name)
    names = [("x=0", "x=0.42"), ("y=0", "y=0.42"), ("z=0", "z=0.42")]
    for a in range(3):
        lo = R - p[:, a]
        hi = p[:, a] + R - L
        for i in range(len(p)):
            if lo[i] > 0:
                wall.append((lo[i], i, names[a][0]))
            if hi[i] > 0:
                wall.append((hi[i], i, names[a][1]))
    s["wall"] = wall
    d = np.sqrt(((p[:, None, :] - p[None, :, :]) ** 2).sum(-1))
    iu = np.triu_indices(len(p), 1)
    gap = d[iu] - 2 * R
    ov = -gap[gap < 0]
    s["pair_overlaps"] = ov
    s["pairs_over_1mm"] = [(float(-gap[k]), int(iu[0][k]), int(iu[1][k])) for k in np.where(gap < -1e-3)[0]]
    s["bbox"] = (p.min(0) - R, p.max(0) + R)
    # porosity of the part of the bed inside the cube is not computed (spheres cross the lid).
    return s


def describe(s):
    lines = []
    lo, hi = s["bbox"]
    lines.append(f"sphere bounding box [m]: x [{lo[0]:.5f}, {hi[0]:.5f}], y [{lo[1]:.5f}, {hi[1]:.5f}], "
                 f"z [{lo[2]:.5f}, {hi[2]:.5f}] (cube: [0, 0.42]^3)")
    wall = s["wall"]
    top = [w for w in wall if w[2] == "z=0.42"]
    side = [w for w in wall if w[2] != "z=0.42"]
    lines.append(f"above the lid z = 0.42 m: {len(top)} pebbles (ids {', '.join(str(w[1]) for w in sorted(top, key=lambda w: w[1]))}), "
                 f"reaching up to z + r = {L + max([w[0] for w in top], default=0):.4f} m")
    pen = np.array([w[0] for w in side]) if side else np.zeros(0)
    lines.append(f"crossing the floor or a side wall: {len(set(w[1] for w in side))} pebbles, {len(side)} wall contacts, "
                 f"penetration mean {1e3 * pen.mean() if len(pen) else 0:.3f} mm, max {1e3 * pen.max() if len(pen) else 0:.3f} mm, "
                 f"{int((pen > 1e-3).sum())} deeper than 1 mm")
    deep = sorted([w for w in side if w[0] > 1e-3], key=lambda w: -w[0])
    if deep:
        lines.append("  deeper than 1 mm: " + ", ".join(f"id {w[1]} {w[2]} {1e3 * w[0]:.2f} mm" for w in deep))
    ov = s["pair_overlaps"]
    if len(ov):
        lines.append(f"pebble-pebble overlaps: {len(ov)} pairs, mean {1e3 * ov.mean():.3f} mm, median {1e3 * np.median(ov):.3f} mm, "
                     f"95th percentile {1e3 * np.percentile(ov, 95):.3f} mm, max {1e3 * ov.max():.3f} mm, "
                     f"{len(s['pairs_over_1mm'])} pairs deeper than 1 mm, mean coordination {2 * len(ov) / s['n']:.2f}")
    else:
        lines.append("pebble-pebble overlaps: none")
    return lines


def main():
    stats_only = "--stats-only" in sys.argv[1:]
    for out, (src, path, what) in SOURCES.items():
        rows = read_p1(os.path.join(REF, src))
        p = np.array([[float(v) for v in r[:3]] for r in rows])
        s = stats(p)
        info = describe(s)
        print(f"== {out} (from {src})")
        for l in info:
            print("  " + l)
        deep_pairs = sorted(s["pairs_over_1mm"], key=lambda t: -t[0])
        if deep_pairs:
            print("  pairs deeper than 1 mm (id, id, overlap mm): " +
                  "; ".join(f"{i},{j},{1e3 * o:.2f}" for o, i, j in deep_pairs))
        if stats_only:
            continue
        with open(os.path.join(OUT, out), "w") as f:
            f.write(f"# De Beer (2014) pebble bed: pebble centres of the {what}\n")
            f.write(f"# from CFDEMproject/MATHEGRAM_ESR_DELIVERABLES commit {COMMIT}, {path}\n")
            f.write(f"# (copy: data/reference/debeer/{src}); id = 0-based row of that file; x, y, z copied verbatim [m];\n")
            f.write("# r = 0.03 m; x from the heated wall, z vertical (floor z = 0). Made by benchmarks/debeer/make_p1_packings.py.\n")
            f.write("# Positions are the P1 DEM's (soft contacts): not moved, so some spheres cross the cube's walls:\n")
            for l in info:
                f.write("#   " + l + "\n")
            f.write("# A granrad scene in the [0, 0.42]^3 cube rejects the spheres that leave it: see data/reference/debeer/README.md.\n")
            f.write("id,x,y,z,r\n")
            for i, r in enumerate(rows):
                f.write(f"{i},{r[0]},{r[1]},{r[2]},0.03\n")
        print(f"  wrote {os.path.join(OUT, out)}")


if __name__ == "__main__":
    main()
