#!/usr/bin/python3
"""Fit the P1 studies' pebble positions into granrad's 0.42 m cube by removal, not by moving.

    fit_p1_packings.py

Reads data/packings/debeer_p1_full.csv and debeer_p1_radiation.csv (the P1 positions, verbatim;
made by make_p1_packings.py) and writes debeer_p1_full_fit.csv and debeer_p1_radiation_fit.csv:
the same rows (same ids, same decimal strings, so pebble-by-pebble matching stays exact) without
the pebbles that reach through the lid z = 0.42 m by more than 2 mm (3 of the full packing's
332, 19 of the radiation-only packing's 330). The P1 CFD mesh was the 0.42 m cube, so those
pebbles stood partly outside the P1 model's radiation domain too. The remaining pebbles reach
through the floor and side walls by at most 1.95 mm (soft P1 DEM contacts): the De Beer scenes
on these packings set max_wall_overlap = 0.002 m.
"""
import os

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PACK = os.path.join(ROOT, "data", "packings")
LID, REACH = 0.42, 0.002

for name in ("debeer_p1_full", "debeer_p1_radiation"):
    src = os.path.join(PACK, name + ".csv")
    comments, header, rows = [], None, []
    with open(src) as f:
        for line in f:
            if line.startswith("#"):
                comments.append(line)
            elif header is None:
                header = line.strip().split(",")
            elif line.strip():
                rows.append(line)
    iz, ir, iid = header.index("z"), header.index("r"), header.index("id")
    keep, dropped = [], []
    for line in rows:
        v = line.strip().split(",")
        (dropped if float(v[iz]) + float(v[ir]) > LID + REACH else keep).append((v[iid], line))
    out = os.path.join(PACK, name + "_fit.csv")
    tmp = out + ".tmp"
    with open(tmp, "w") as f:
        f.write(f"# {name}.csv without the {len(dropped)} pebbles reaching more than {REACH * 1000:g} mm through the lid "
                f"z = {LID} m (ids {' '.join(i for i, _ in dropped)}); made by benchmarks/debeer/fit_p1_packings.py\n")
        f.writelines(comments)
        f.write(",".join(header) + "\n")
        f.writelines(line for _, line in keep)
    os.replace(tmp, out)
    print(f"{out}: {len(keep)} pebbles kept, {len(dropped)} dropped (ids {' '.join(i for i, _ in dropped)})")
