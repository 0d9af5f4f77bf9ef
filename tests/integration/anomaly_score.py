"""Scores `thermolio-analyze anomalies --json` against the simulator's defects (defect_truth.py), in two steps
around `thermolio-sim truth-temperature` (the true contrast of each defect at the session's time):

  python3 anomaly_score.py queries TRUTH_DIR SESSION_DIR > queries.txt
  thermolio-sim truth-temperature --truth TRUTH_DIR < queries.txt > answers.txt
  python3 anomaly_score.py score TRUTH_DIR SESSION_DIR ANOMALIES.json MAP.csv answers.txt [--json OUT]

A defect is eligible when the map covers >= 50 % of its footprint, its true |contrast| is >= 0.5 degC and it
is >= 0.05 m^2 (a crack: >= 0.3 m long), as the issue states its targets. Prints a table and the figures;
--json writes them (recall, precision, false_alarms_per_100m2, centroid and area errors, kind rate)."""
import json
import math
import statistics
import sys

from defect_truth import clip_to_faces, coverage, match, read_defects, reference_points
from tum_poses import read_tum, world_from_lio


def queries(truth_dir, session_dir):
    m = json.load(open(f"{session_dir}/session.json"))
    stamp = (m["start_ns"] + m["end_ns"]) // 2
    for d in clip_to_faces(read_defects(truth_dir), truth_dir):
        for p in [d["centroid_m"]] + reference_points(d, 0.3):
            print(stamp, *p)


def score(truth_dir, session_dir, anomalies_path, map_csv, answers_path, out_json=None):
    result = json.load(open(anomalies_path))
    R, t = world_from_lio(read_tum(f"{session_dir}/trajectory.tum"), read_tum(f"{truth_dir}/trajectory.tum"))
    defects = clip_to_faces(read_defects(truth_dir), truth_dir)
    answers = [l.split() for l in open(answers_path) if not l.startswith('#')]
    assert len(answers) == 5 * len(defects), f"{len(answers)} truth answers for {len(defects)} defects"
    for k, d in enumerate(defects):
        temps = [float(r[4]) for r in answers[5 * k: 5 * k + 5]]
        refs = [x for x in temps[1:] if math.isfinite(x)]
        d["contrast_c"] = temps[0] - statistics.median(refs) if refs and math.isfinite(temps[0]) else 0.0
    cov = coverage(defects, map_csv, R, t, result["voxel_size_m"])
    matches, unmatched = match(defects, result["anomalies"], R, t)
    print(f"{'defect':26s} {'cover':>5s} {'contrast':>8s} {'area':>6s} | found")
    eligible, found, centroid_err, area_err, kinds_right = [], [], [], [], 0
    for d, c in zip(defects, cov):
        big_enough = d["length_m"] >= 0.3 if d["kind"] == "crack" else d["area_m2"] >= 0.05
        is_eligible = c >= 0.5 and abs(d["contrast_c"]) >= 0.5 and big_enough
        got = matches.get(d["index"], [])
        best = max(got, key=lambda a: a["area_m2"]) if got else None
        line = f"{d['kind'] + ' ' + d['surface']:26s} {c:5.2f} {d['contrast_c']:+8.2f} {d['area_m2']:6.3f} | "
        if best:
            e = math.dist(best["centroid_world_m"], d["centroid_m"])
            line += (f"{best['kind']} centroid {100 * e:.1f} cm, area {best['area_m2']:.3f} m2, length "
                     f"{best['length_m']:.2f}/{d['length_m']:.2f} m, dT {best['delta_temperature_c']:+.2f}")
        print(line + ("" if is_eligible else "   (not eligible: unseen, below 0.5 C or too small)"))
        if not is_eligible:
            continue
        eligible.append(d)
        if best:
            found.append(d)
            kinds_right += best["kind"] == d["kind"]
            centroid_err.append(math.dist(best["centroid_world_m"], d["centroid_m"]))
            if d["kind"] != "crack":
                area_err.append(abs(best["area_m2"] - d["area_m2"]) / d["area_m2"])
    n = len(result["anomalies"])
    true_detections = sum(len(v) for v in matches.values())
    figures = {
        "defects": len(defects), "eligible": len(eligible), "found": len(found),
        "recall": len(found) / len(eligible) if eligible else float("nan"),
        "anomalies": n, "on_defects": true_detections,
        "precision": true_detections / n if n else float("nan"),
        "false_alarms": len(unmatched), "examined_area_m2": result["examined_area_m2"],
        "false_alarms_per_100m2": 100 * len(unmatched) / result["examined_area_m2"],
        "centroid_error_median_m": statistics.median(centroid_err) if centroid_err else float("nan"),
        "centroid_error_max_m": max(centroid_err) if centroid_err else float("nan"),
        "area_error_median": statistics.median(area_err) if area_err else float("nan"),
        "area_error_max": max(area_err) if area_err else float("nan"),
        "kinds_right": kinds_right, "kind_rate": kinds_right / len(found) if found else float("nan"),
        "set_aside": len(result["set_aside"]),
    }
    f = figures
    print(f"recall {f['recall']:.2f} ({f['found']}/{f['eligible']} eligible defects; target >= 0.95)")
    print(f"precision {f['precision']:.2f} ({true_detections}/{n} anomalies on a defect; target >= 0.90)")
    print(f"false alarms {f['false_alarms']} on {f['examined_area_m2']:.0f} m2 examined: "
          f"{f['false_alarms_per_100m2']:.1f} per 100 m2")
    print(f"centroid error median {100 * f['centroid_error_median_m']:.1f} cm, max {100 * f['centroid_error_max_m']:.1f} cm "
          "(target <= 3 cm)")
    print(f"area error median {100 * f['area_error_median']:.0f} %, max {100 * f['area_error_max']:.0f} % (target <= 20 %)")
    print(f"kind right {kinds_right}/{len(found)} (target >= 80 %)")
    print(f"set aside as reflections: {f['set_aside']}")
    for a in sorted(unmatched, key=lambda a: -a["area_m2"])[:10]:
        w = a["centroid_world_m"]
        print(f"  false alarm {a['kind']} at world ({w[0]:.2f}, {w[1]:.2f}, {w[2]:.2f}), {a['area_m2']:.3f} m2, "
              f"dT {a['delta_temperature_c']:+.2f}")
    if out_json:
        json.dump(figures, open(out_json, "w"), indent=2)
    return figures


if __name__ == "__main__":
    if sys.argv[1] == "queries":
        queries(*sys.argv[2:4])
    elif sys.argv[1] == "score":
        args = sys.argv[2:]
        out = None
        if "--json" in args:
            i = args.index("--json")
            out = args[i + 1]
            args = args[:i] + args[i + 2:]
        score(*args, out_json=out)
    else:
        sys.exit(f"usage: {sys.argv[0]} queries|score ...")
