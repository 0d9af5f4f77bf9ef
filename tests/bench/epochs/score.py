"""Scores `thermolio-analyze epochs` against the simulator's truth (used by tests/integration/test_analyze_epochs.sh
and tests/bench/epochs/run.sh; pure Python, no numpy).

    score.py --sim BIN/thermolio-sim --out OUT_DIR --truth NAME=FILE.truth ... [--sample 20000]
             [--map-floor] [--json FIGURES]

OUT_DIR is the command's --out (epochs.json, cells.csv, delta_A_B.ply); one --truth per session, by the
session's folder name. The reference session's LIO frame is mapped onto the world with its trajectory and the
truth's (tum_poses.world_from_lio); the other sessions are taken to be in that frame, as the command took them
(with the same seed and trajectory the LIO frames of the epochs are identical). The truth is asked with
`thermolio-sim truth-temperature` at each session's middle stamp (epochs.json mid_ns).

Figures:
- per consecutive pair, from a sample of its dT cloud (delta_A_B.ply): RMSE, bias, median and 95th percentile
  of |measured dT - true dT| over the cells on a surface other than glass; the same split into the large
  surfaces (those holding a tenth of the sample: the facade, the ground) and the small objects (jambs, lamp
  posts, planters, columns, steps: faces a few centimetres across, which the maps cannot resolve); glass
  apart (the renderer mirrors the sky in it, so the camera sees no surface temperature there); per true class;
- with --map-floor, the same from the two sessions' own map voxels paired by their exact position (the maps'
  own dT error, which the comparison cannot undercut; only where the frames are identical);
- per epoch and true class, from a sample of the cells every epoch saw (cells.csv): the mean measured
  temperature against the mean true temperature of the same cells;
- per epoch and class of the command's own segmentation: epochs.json's curve mean against the true mean of
  the sampled cells the command put in that class.
"""
import argparse
import csv
import json
import math
import os
import random
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "integration"))
from ply_vertices import read_ply  # noqa: E402
from tum_poses import read_tum, world_from_lio  # noqa: E402


def read_ply_cells(path):
    """(x, y, z, temperature) per vertex of a binary little-endian PLY as mapio writes it."""
    return read_ply(path, ("x", "y", "z", "temperature"))


def ask_truth(sim, truth_dir, stamp_ns, points, tolerance_m):
    """thermolio-sim truth-temperature for world points at one stamp: (temperature or nan, class, surface)."""
    query = "".join(f"{stamp_ns} {x:.5f} {y:.5f} {z:.5f}\n" for x, y, z in points)
    out = subprocess.run([sim, "truth-temperature", "--truth", truth_dir, "--tolerance-m", str(tolerance_m)],
                         input=query, capture_output=True, text=True, check=True).stdout
    rows = [l.split() for l in out.splitlines() if l and not l.startswith("#")]
    assert len(rows) == len(points), f"{len(rows)} truth answers for {len(points)} queries"
    return [(float(r[4]), r[7], r[5]) if r[4] != "nan" else (math.nan, None, None) for r in rows]


def rmse(errors):
    return math.sqrt(sum(e * e for e in errors) / len(errors)) if errors else math.nan


def mean(values):
    return sum(values) / len(values) if values else math.nan


def percentile(sorted_values, pct):
    if not sorted_values:
        return math.nan
    rank = pct / 100 * (len(sorted_values) - 1)
    lo = int(rank)
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (rank - lo) * (sorted_values[hi] - sorted_values[lo])


def dt_figures(measured_dt, ta, tb, min_class_cells):
    """Measured dT against the truth's; ta, tb: the truth's answers at the two epochs, per sample."""
    errors, glass, per_class, per_surface, off_surface = [], [], {}, {}, 0
    for m, (xa, ka, sa), (xb, _, _) in zip(measured_dt, ta, tb):
        if math.isnan(xa) or math.isnan(xb):
            off_surface += 1
            continue
        e = m - (xb - xa)
        (glass if ka == "window" else errors).append(e)
        per_class.setdefault(ka, []).append(e)
        if ka != "window":
            per_surface.setdefault(sa, []).append(e)
    large = {k for k, v in per_surface.items() if len(v) >= 0.1 * len(errors)}
    on_large = [e for k in large for e in per_surface[k]]
    on_small = [e for k, v in per_surface.items() if k not in large for e in v]
    absolute = sorted(abs(e) for e in errors)
    return {"sampled": len(measured_dt), "off_surface": off_surface, "cells": len(errors),
            "rmse_c": rmse(errors), "bias_c": mean(errors),
            "median_abs_c": percentile(absolute, 50), "p95_abs_c": percentile(absolute, 95),
            "above_1c_share": sum(e > 1 for e in absolute) / max(1, len(absolute)),
            "large_surfaces": sorted(large), "large_cells": len(on_large), "large_rmse_c": rmse(on_large),
            "small_cells": len(on_small), "small_rmse_c": rmse(on_small),
            "glass_cells": len(glass), "glass_rmse_c": rmse(glass), "glass_bias_c": mean(glass),
            "classes": {k: {"cells": len(v), "rmse_c": rmse(v), "bias_c": mean(v)}
                        for k, v in sorted(per_class.items()) if len(v) >= min_class_cells}}


def print_dt(title, rows):
    print(title)
    print(f"  {'pair':16s} {'cells':>6s} {'RMSE':>6s} {'bias':>6s} {'med|e|':>6s} {'p95|e|':>6s} {'>1C':>6s} | "
          f"{'large':>6s} {'RMSE':>6s} | {'small':>5s} {'RMSE':>6s} | {'glass':>5s} {'RMSE':>6s} | per true class RMSE")
    for f in rows:
        classes = ", ".join(f"{k} {v['rmse_c']:.2f}" for k, v in f["classes"].items())
        print(f"  {f['later'] + ' - ' + f['earlier']:16s} {f['cells']:6d} {f['rmse_c']:6.3f} {f['bias_c']:+6.3f} "
              f"{f['median_abs_c']:6.3f} {f['p95_abs_c']:6.3f} {100 * f['above_1c_share']:5.1f}% | "
              f"{f['large_cells']:6d} {f['large_rmse_c']:6.3f} | {f['small_cells']:5d} {f['small_rmse_c']:6.2f} | "
              f"{f['glass_cells']:5d} {f['glass_rmse_c']:6.2f} | {classes}")


def read_map_voxels(session_dir):
    """position (rounded to 0.1 mm) -> temperature of a session's map.ply."""
    return {(round(x, 4), round(y, 4), round(z, 4)): t for x, y, z, t in read_ply_cells(os.path.join(session_dir, "map.ply"))}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sim", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--truth", action="append", required=True, help="NAME=FILE.truth")
    ap.add_argument("--sample", type=int, default=20000)
    ap.add_argument("--tolerance-m", type=float, default=0.05)
    ap.add_argument("--min-class-cells", type=int, default=200, help="classes with fewer sampled cells are left out")
    ap.add_argument("--map-floor", action="store_true", help="also the maps' own dT error, voxels paired exactly")
    ap.add_argument("--json")
    a = ap.parse_args()
    truth = dict(t.split("=", 1) for t in a.truth)
    report = json.load(open(os.path.join(a.out, "epochs.json")))
    sessions = report["sessions"]
    names = [s["name"] for s in sessions]
    assert set(names) <= set(truth), f"no --truth for {sorted(set(names) - set(truth))}"
    by_name = {s["name"]: s for s in sessions}
    ref = by_name[report["reference"]]
    R, t = world_from_lio(read_tum(os.path.join(ref["folder"], "trajectory.tum")),
                          read_tum(os.path.join(truth[ref["name"]], "trajectory.tum")))

    def world(p):
        return [sum(R[i][k] * p[k] for k in range(3)) + t[i] for i in range(3)]

    def ask(name, points):
        return ask_truth(a.sim, truth[name], by_name[name]["mid_ns"], points, a.tolerance_m)

    rng = random.Random(1)
    figures = {"pairs": [], "map_floor": [], "epochs": {}, "segmented_classes": {}}

    # dT per consecutive pair, from its cloud (and, with --map-floor, from the maps' voxels).
    for pair in report["pairs"]:
        if not pair["consecutive"]:
            continue
        cloud = read_ply_cells(os.path.join(a.out, pair["delta_cloud"]))
        assert len(cloud) == pair["cells"], f"{pair['delta_cloud']}: {len(cloud)} cells, epochs.json {pair['cells']}"
        sample = rng.sample(cloud, min(a.sample, len(cloud)))
        points = [world(c[:3]) for c in sample]
        f = dt_figures([c[3] for c in sample], ask(pair["earlier"], points), ask(pair["later"], points),
                       a.min_class_cells)
        f.update({"earlier": pair["earlier"], "later": pair["later"]})
        figures["pairs"].append(f)
        if a.map_floor:
            va, vb = (read_map_voxels(by_name[n]["folder"]) for n in (pair["earlier"], pair["later"]))
            both = [k for k in va if k in vb]
            if len(both) < 0.8 * min(len(va), len(vb)):
                print(f"map floor {pair['earlier']}/{pair['later']}: only {len(both)} of {len(va)} voxels share a "
                      "position: the frames differ, no floor")
                continue
            keys = rng.sample(both, min(a.sample, len(both)))
            points = [world(k) for k in keys]
            f = dt_figures([vb[k] - va[k] for k in keys], ask(pair["earlier"], points), ask(pair["later"], points),
                           a.min_class_cells)
            f.update({"earlier": pair["earlier"], "later": pair["later"]})
            figures["map_floor"].append(f)

    # Per epoch and class: the cells every epoch saw.
    with open(os.path.join(a.out, "cells.csv")) as fh:
        rows = list(csv.reader(fh))
    header, rows = rows[0], rows[1:]
    columns = [header.index(n + "_c") for n in names]
    common = [r for r in rows if all(r[i] != "nan" for i in columns)]
    sample = rng.sample(common, min(a.sample, len(common)))
    points = [world([float(r[0]), float(r[1]), float(r[2])]) for r in sample]
    curves = report["curves"]["classes"]
    for e, (n, col) in enumerate(zip(names, columns)):
        by_truth, by_label = {}, {}
        for r, (x, k, _) in zip(sample, ask(n, points)):
            if math.isnan(x):
                continue
            by_truth.setdefault(k, []).append((float(r[col]), x))
            by_label.setdefault(r[3], []).append(x)
        figures["epochs"][n] = {
            k: {"cells": len(v), "measured_mean_c": mean([m for m, _ in v]), "true_mean_c": mean([x for _, x in v]),
                "error_c": mean([m for m, _ in v]) - mean([x for _, x in v])}
            for k, v in sorted(by_truth.items()) if len(v) >= a.min_class_cells}
        figures["segmented_classes"][n] = {
            k: {"cells": len(v), "reported_mean_c": curves[k][e]["mean_c"], "true_mean_c": mean(v),
                "error_c": curves[k][e]["mean_c"] - mean(v)}
            for k, v in sorted(by_label.items()) if k in curves and len(v) >= a.min_class_cells}

    print_dt(f"dT against the truth ({a.sample} cells sampled per pair; glass apart; |e| = |measured - true dT|):",
             figures["pairs"])
    if figures["pairs"]:
        print("  large surfaces: " + ", ".join(figures["pairs"][0]["large_surfaces"]))
    if figures["map_floor"]:
        print_dt("the maps' own dT against the truth (voxels paired by position; what no comparison undercuts):",
                 figures["map_floor"])
    print("mean temperature per true class, measured and measured - true (degC), over the cells every epoch saw:")
    classes = sorted({k for v in figures["epochs"].values() for k in v})
    print("  " + f"{'class':8s}" + "".join(f" {n:>16s}" for n in names))
    for k in classes:
        line = f"  {k:8s}"
        for n in names:
            v = figures["epochs"][n].get(k)
            line += f" {v['measured_mean_c']:7.2f} {v['error_c']:+7.3f}" if v else f" {'-':>16s}"
        print(line)
    print("epochs.json's class means (the command's segmentation) - true mean of those cells (degC; sampled cells):")
    for n in names:
        print(f"  {n}: " + ", ".join(f"{k} {v['error_c']:+.3f} ({v['cells']})"
                                     for k, v in figures["segmented_classes"][n].items()))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(figures, fh, indent=1)


if __name__ == "__main__":
    main()
