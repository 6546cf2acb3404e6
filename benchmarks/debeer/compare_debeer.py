#!/usr/bin/python3
"""Compare granrad's De Beer pebble temperatures with the experiment and the P1 model.

    compare_debeer.py --granrad particles.csv --case 800|400 --variant full|radiation
                      [--packing p1_full|p1_radiation] [--x-method window|quadratic|bins]
                      [--column T_surface] [--match-tol 1e-6] [--reference DIR] --out DIR

Writes DIR/pebbles.csv, DIR/comparison.json and DIR/pebbles_T_vs_x.png (all three or none:
they are written into a temporary directory beside DIR that is then renamed to DIR).

Rules (data/reference/debeer/README.md, "Comparison rules"):
- Against the experiment, every model is judged by one x rule: the model's pebbles give a
  temperature at each measured x, compared with the mean of the readings at that x. Default
  `window`: the mean of the pebbles whose centre lies within +-15 mm of x (one pebble layer
  wide, centred on the thermocouple). `quadratic`: a least-squares T(x) = a + b x + c x^2 over
  all pebbles, evaluated at x. `bins`: the mean of the fixed 0.06 m bin (from the heated wall)
  that holds x. P1's own pebbles, judged by the same rule, give the baseline.
- Against P1: with --packing (granrad ran on the P1 positions) pebble by pebble, each granrad
  pebble matched to the nearest P1 centre, required closer than --match-tol (1e-6 m) and one
  to one; otherwise by x: both models' x-rule values at the layer centres x = 0.03, 0.09, ...,
  0.39 m.
Exit status 0 on success, 1 on bad input or arguments (one message naming the file and row).
"""
import argparse
import json
import math
import os
import shutil
import sys
import tempfile

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEFAULT_REF = os.path.join(ROOT, "data", "reference", "debeer")
L = 0.42
WINDOW_HALF_WIDTH = 0.015
BIN_WIDTH = 0.06
LAYER_X = [0.03 + 0.06 * k for k in range(7)]
PACKINGS = {"p1_full": "full", "p1_radiation": "radiation"}


class InputError(Exception):
    pass


def read_csv(path, required, what):
    """Rows of a CSV (skipping blank and '#' lines) as dicts of floats for the `required` columns.
    Returns (header, rows, lines) with lines the 1-based file line of each row."""
    try:
        f = open(path, newline="")
    except OSError as e:
        raise InputError(f"{path}: cannot open the {what}: {e.strerror}")
    with f:
        header = None
        rows, lines = [], []
        row = 0
        for lineno, line in enumerate(f, start=1):
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            fields = [v.strip() for v in s.split(",")]
            if header is None:
                header = fields
                missing = [c for c in required if c not in header]
                if missing:
                    raise InputError(f"{path}: line {lineno}: header lacks column(s) {', '.join(missing)} "
                                     f"(the {what} needs {', '.join(required)}; header is '{s}')")
                if len(set(header)) != len(header):
                    raise InputError(f"{path}: line {lineno}: duplicate column in the header '{s}'")
                continue
            row += 1
            where = f"{path}: row {row} (line {lineno})"
            if len(fields) != len(header):
                raise InputError(f"{where}: expected {len(header)} values, got {len(fields)}")
            rec = {}
            for c in required:
                v = fields[header.index(c)]
                try:
                    d = float(v)
                except ValueError:
                    d = float("nan")
                if not math.isfinite(d):
                    raise InputError(f"{where}: column '{c}': not a finite number: '{v}'")
                rec[c] = d
            rows.append(rec)
            lines.append(lineno)
        if header is None:
            raise InputError(f"{path}: empty {what} (no header)")
        if not rows:
            raise InputError(f"{path}: no data rows in the {what}")
    return header, rows, lines


def read_granrad(path, column):
    _, rows, lines = read_csv(path, ["id", "x", "y", "z", column], "granrad particles.csv")
    seen = {}
    out = []
    for k, (r, lineno) in enumerate(zip(rows, lines), start=1):
        where = f"{path}: row {k} (line {lineno})"
        if r["id"] != int(r["id"]) or r["id"] < 0:
            raise InputError(f"{where}: column 'id': not a non-negative integer: {r['id']}")
        i = int(r["id"])
        if i in seen:
            raise InputError(f"{where}: duplicate id {i} (first in row {seen[i]})")
        seen[i] = k
        if not r[column] > 0:
            raise InputError(f"{where}: column '{column}': temperature must be positive [K], got {r[column]}")
        for a in "xyz":
            if not (-0.05 <= r[a] <= L + 0.05):
                raise InputError(f"{where}: column '{a}' = {r[a]} m is far outside the 0.42 m De Beer box "
                                 f"(is this a De Beer run?)")
        out.append({"id": i, "x": r["x"], "y": r["y"], "z": r["z"], "T": r[column], "row": k})
    return out


def read_p1(path):
    _, rows, _ = read_csv(path, ["x_m", "y_m", "z_m", "T_K"], "P1 reference file")
    return [{"i": k, "x": r["x_m"], "y": r["y_m"], "z": r["z_m"], "T": r["T_K"]} for k, r in enumerate(rows)]


def read_experiment(path):
    _, rows, _ = read_csv(path, ["x_m", "T_K", "repeat"], "experiment file")
    readings = [(r["x_m"], r["T_K"], int(r["repeat"])) for r in rows]
    xs = sorted(set(x for x, _, _ in readings))
    positions = []
    for x in xs:
        Ts = [T for xx, T, _ in readings if xx == x]
        positions.append({"x": x, "T_exp": sum(Ts) / len(Ts), "readings": Ts})
    return readings, positions


# ---------------------------------------------------------------- x rules
def quadratic_fit(xs, Ts):
    import numpy as np
    c = np.polyfit(np.asarray(xs), np.asarray(Ts), 2)
    return lambda x: float(np.polyval(c, x)), [float(v) for v in c[::-1]]


def rule_values(method, pebbles, at):
    """The x rule: for each x in `at`, (value, number of pebbles used). Raises InputError if a
    window or bin holds no pebble."""
    xs = [p["x"] for p in pebbles]
    Ts = [p["T"] for p in pebbles]
    out = []
    if method == "quadratic":
        if len(pebbles) < 3:
            raise InputError("the quadratic fit needs at least 3 pebbles")
        f, _ = quadratic_fit(xs, Ts)
        return [(f(x), len(pebbles)) for x in at]
    for x0 in at:
        if method == "window":
            sel = [T for x, T in zip(xs, Ts) if abs(x - x0) <= WINDOW_HALF_WIDTH + 1e-12]
        else:  # bins
            k = min(int(x0 / BIN_WIDTH), int(round(L / BIN_WIDTH)) - 1)
            sel = [T for x, T in zip(xs, Ts) if min(max(int(x / BIN_WIDTH), 0), int(round(L / BIN_WIDTH)) - 1) == k]
        if not sel:
            raise InputError(f"no pebble in the {method} around x = {x0} m: cannot evaluate the x rule there")
        out.append((sum(sel) / len(sel), len(sel)))
    return out


def stats(devs):
    n = len(devs)
    if n == 0:
        return {"n": 0, "rms_K": None, "mean_K": None, "max_abs_K": None}
    return {"n": n, "rms_K": math.sqrt(sum(d * d for d in devs) / n), "mean_K": sum(devs) / n,
            "max_abs_K": max(abs(d) for d in devs)}


def vs_experiment(method, pebbles, positions, readings):
    vals = rule_values(method, pebbles, [p["x"] for p in positions])
    per = []
    for p, (v, n) in zip(positions, vals):
        per.append({"x_m": p["x"], "T_exp_K": p["T_exp"], "T_model_K": v, "n_pebbles": n, "dev_K": v - p["T_exp"]})
    res = stats([q["dev_K"] for q in per])
    by_x = {p["x"]: v for p, (v, _) in zip(positions, vals)}
    res["rms_all_readings_K"] = stats([by_x[x] - T for x, T, _ in readings])["rms_K"]
    res["per_position"] = per
    return res


def match(granrad, p1, tol):
    """Nearest P1 centre for each granrad pebble; returns ({granrad index: p1 index}, unmatched list)."""
    import numpy as np
    G = np.array([[p["x"], p["y"], p["z"]] for p in granrad])
    P = np.array([[p["x"], p["y"], p["z"]] for p in p1])
    d = np.sqrt(((G[:, None, :] - P[None, :, :]) ** 2).sum(-1))
    j = d.argmin(1)
    dmin = d[np.arange(len(G)), j]
    pairs, unmatched, taken = {}, [], {}
    for g in np.argsort(dmin):
        g = int(g)
        if dmin[g] < tol and int(j[g]) not in taken:
            pairs[g] = int(j[g])
            taken[int(j[g])] = g
        else:
            unmatched.append({"id": granrad[g]["id"], "x": granrad[g]["x"], "y": granrad[g]["y"], "z": granrad[g]["z"],
                              "nearest_p1_row": int(j[g]), "distance_m": float(dmin[g]),
                              "reason": "too far" if dmin[g] >= tol else "P1 pebble already matched"})
    unmatched.sort(key=lambda u: u["id"])
    return pairs, unmatched


# ---------------------------------------------------------------- outputs
def fmt(v):
    return "" if v is None else repr(float(v)) if not isinstance(v, int) else str(v)


def write_pebbles(path, granrad, pairs, p1):
    with open(path, "w") as f:
        f.write("id,x,y,z,T_granrad,T_p1,dT\n")
        for g, p in enumerate(granrad):
            Tp = p1[pairs[g]]["T"] if g in pairs else None
            dT = p["T"] - Tp if Tp is not None else None
            f.write(f"{p['id']},{p['x']!r},{p['y']!r},{p['z']!r},{p['T']!r},{fmt(Tp)},{fmt(dT)}\n")


def plot(path, args, granrad, p1, readings, res):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 5.5))
    ax.scatter([p["x"] for p in p1], [p["T"] for p in p1], s=14, marker="^", facecolors="none",
               edgecolors="tab:orange", linewidths=0.8, zorder=3, label=f"P1 pebbles ({len(p1)})")
    ax.scatter([p["x"] for p in granrad], [p["T"] for p in granrad], s=9, color="tab:blue",
               label=f"granrad pebbles ({len(granrad)}, {args.column})")
    ex = res.get("granrad_vs_experiment")
    if ex:
        px = [q["x_m"] for q in ex["per_position"]]
        ax.plot(px, [q["T_model_K"] for q in ex["per_position"]], "-", color="tab:blue", lw=1.2,
                label=f"granrad, {args.x_method} rule at the measured x")
        ax.plot(px, [q["T_model_K"] for q in res["p1_vs_experiment"]["per_position"]], "--", color="tab:orange", lw=1.2,
                label=f"P1, {args.x_method} rule at the measured x")
    if readings:
        first = [(x, T) for x, T, r in readings if r == 0]
        rep = [(x, T) for x, T, r in readings if r != 0]
        ax.plot([x for x, _ in first], [T for _, T in first], "s", color="k", ms=7, label="experiment (De Beer 2014)")
        if rep:
            ax.plot([x for x, _ in rep], [T for _, T in rep], "x", color="tab:red", ms=9, mew=2,
                    label="experiment, repeat reading")
    ax.set_xlabel("x, distance from the heated wall [m]")
    ax.set_ylabel("pebble temperature [K]")
    ax.set_xlim(0, L)
    name = "radiation + contact conduction" if args.variant == "full" else "radiation only"
    t = f"De Beer pebble bed, {args.case} C case, {name}"
    if ex:
        t += (f"\nRMS vs experiment: granrad {ex['rms_K']:.1f} K, P1 {res['p1_vs_experiment']['rms_K']:.1f} K"
              f" ({args.x_method} rule)")
    ax.set_title(t, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def publish(tmp, out):
    """Rename the finished temporary directory to `out`, replacing an existing one."""
    if os.path.exists(out):
        old = out.rstrip("/") + ".old-" + str(os.getpid())
        os.rename(out, old)
        os.rename(tmp, out)
        shutil.rmtree(old)
    else:
        os.rename(tmp, out)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--granrad", required=True, help="granrad's particles.csv")
    ap.add_argument("--case", required=True, type=int, choices=[400, 800], help="hot-wall temperature [C]")
    ap.add_argument("--variant", required=True, choices=["full", "radiation"])
    ap.add_argument("--packing", choices=sorted(PACKINGS), help="granrad ran on these P1 positions: compare pebble by pebble")
    ap.add_argument("--x-method", default="window", choices=["window", "quadratic", "bins"])
    ap.add_argument("--column", default="T_surface", help="granrad temperature column (default T_surface)")
    ap.add_argument("--match-tol", type=float, default=1e-6, help="position match tolerance [m] (default 1e-6)")
    ap.add_argument("--reference", default=DEFAULT_REF, help="directory of the reference CSVs")
    ap.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    if not args.match_tol > 0:
        raise InputError(f"--match-tol must be positive, got {args.match_tol}")

    granrad = read_granrad(args.granrad, args.column)
    p1_path = os.path.join(args.reference, f"p1_{args.variant}_{args.case}.csv")
    p1 = read_p1(p1_path)
    exp_path = os.path.join(args.reference, f"experiment_{args.case}C.csv")
    readings, positions = (read_experiment(exp_path) if os.path.exists(exp_path) else ([], []))

    res = {
        "case_C": args.case, "variant": args.variant, "granrad_file": os.path.abspath(args.granrad),
        "granrad_column": args.column, "n_granrad": len(granrad), "n_p1": len(p1),
        "p1_file": os.path.abspath(p1_path), "experiment_file": os.path.abspath(exp_path) if readings else None,
        "packing": args.packing,
        "x_rule": {"method": args.x_method,
                   "description": {"window": f"mean of the pebbles with |x_centre - x| <= {WINDOW_HALF_WIDTH} m",
                                   "quadratic": "least-squares T(x) = c0 + c1 x + c2 x^2 over all pebbles, evaluated at x",
                                   "bins": f"mean of the pebbles in the fixed {BIN_WIDTH} m bin (from x = 0) holding x"}[args.x_method]},
        "deviation": "model minus reference [K]; rms = sqrt(mean(dev^2)), mean = mean(dev)",
    }
    if args.x_method == "quadratic":
        res["x_rule"]["granrad_coefficients"] = quadratic_fit([p["x"] for p in granrad], [p["T"] for p in granrad])[1]
        res["x_rule"]["p1_coefficients"] = quadratic_fit([p["x"] for p in p1], [p["T"] for p in p1])[1]

    # Against P1.
    pairs = {}
    if args.packing:
        if PACKINGS[args.packing] != args.variant:
            print(f"warning: --packing {args.packing} but --variant {args.variant}: the P1 {args.variant} run used "
                  f"another packing; expect unmatched pebbles", file=sys.stderr)
        pairs, unmatched = match(granrad, p1, args.match_tol)
        if not pairs:
            raise InputError(f"{args.granrad}: no granrad pebble lies within {args.match_tol} m of a pebble of {p1_path} "
                             f"(did granrad run on the {args.packing} packing? for case {args.case} "
                             f"variant {args.variant}? drop --packing to compare by x)"
                             + (" - note: the P1 400 C full run used its own packing (p1_full_400.csv), not the "
                                "800 C positions of data/packings/debeer_p1_full.csv" if args.case == 400 and args.variant == "full" else ""))
        devs = [granrad[g]["T"] - p1[j]["T"] for g, j in pairs.items()]
        s = stats(devs)
        s.update({"method": f"pebble by pebble, nearest P1 centre closer than {args.match_tol} m, one to one",
                  "n_matched": len(pairs), "n_unmatched_granrad": len(unmatched),
                  "n_unmatched_p1": len(p1) - len(pairs), "unmatched": unmatched})
        res["granrad_vs_p1"] = s
        if unmatched:
            print(f"warning: {len(unmatched)} granrad pebble(s) not matched to a P1 pebble "
                  f"(ids {', '.join(str(u['id']) for u in unmatched[:10])}{' ...' if len(unmatched) > 10 else ''})",
                  file=sys.stderr)
    else:
        g = rule_values(args.x_method, granrad, LAYER_X)
        p = rule_values(args.x_method, p1, LAYER_X)
        s = stats([a[0] - b[0] for a, b in zip(g, p)])
        s.update({"method": f"by x: {args.x_method} rule of both models at x = {', '.join(f'{x:.2f}' for x in LAYER_X)} m",
                  "per_x": [{"x_m": x, "T_granrad_K": a[0], "T_p1_K": b[0], "dev_K": a[0] - b[0]}
                            for x, a, b in zip(LAYER_X, g, p)]})
        res["granrad_vs_p1"] = s

    # Against the experiment, one rule for both models.
    if readings:
        res["experiment"] = {"n_positions": len(positions), "n_readings": len(readings),
                             "reference_value": "mean of the readings at each x (rms_all_readings_K: every reading)"}
        res["granrad_vs_experiment"] = vs_experiment(args.x_method, granrad, positions, readings)
        res["p1_vs_experiment"] = vs_experiment(args.x_method, p1, positions, readings)
        res["p1_vs_experiment"]["note"] = "baseline: P1's own pebbles judged by the same x rule"
        if args.packing:
            same = [p1[j] for j in sorted(pairs.values())]
            r = vs_experiment(args.x_method, same, positions, readings)
            r["note"] = "P1 on exactly the matched pebbles, same x rule (equals the baseline when every pebble matches)"
            res["p1_matched_vs_experiment"] = r
    else:
        res["experiment"] = None
        res["granrad_vs_experiment"] = None
        res["p1_vs_experiment"] = None
        res["experiment_note"] = f"no experiment file {exp_path} (only the 800 C measurements are public)"

    out = os.path.abspath(args.out)
    parent = os.path.dirname(out)
    os.makedirs(parent, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="." + os.path.basename(out) + ".tmp-", dir=parent)
    try:
        write_pebbles(os.path.join(tmp, "pebbles.csv"), granrad, pairs, p1)
        with open(os.path.join(tmp, "comparison.json"), "w") as f:
            json.dump(res, f, indent=2)
            f.write("\n")
        plot(os.path.join(tmp, "pebbles_T_vs_x.png"), args, granrad, p1, readings, res)
        publish(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise

    gp = res["granrad_vs_p1"]
    print(f"De Beer {args.case} C, {args.variant}: {len(granrad)} granrad pebbles, {len(p1)} P1 pebbles")
    print(f"granrad vs P1 ({gp['method']}): rms {gp['rms_K']:.6g} K, mean {gp['mean_K']:.6g} K, n {gp['n']}")
    if readings:
        ge, pe = res["granrad_vs_experiment"], res["p1_vs_experiment"]
        print(f"granrad vs experiment ({args.x_method} rule): rms {ge['rms_K']:.6g} K, mean {ge['mean_K']:.6g} K, "
              f"n {ge['n']} positions")
        print(f"baseline P1 vs experiment ({args.x_method} rule): rms {pe['rms_K']:.6g} K, mean {pe['mean_K']:.6g} K, "
              f"n {pe['n']} positions")
    else:
        print(res["experiment_note"])
    print(f"wrote {out}/{{pebbles.csv, comparison.json, pebbles_T_vs_x.png}}")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except InputError as e:
        print(f"compare_debeer.py: error: {e}", file=sys.stderr)
        sys.exit(1)
