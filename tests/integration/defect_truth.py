"""The simulator's defects as the truth of anomaly detection (tests of `thermolio-analyze anomalies`): read from
a run's truth folder (its verbatim scene.yaml), measured the way the issue states its targets, and matched
with what the detector reported in the session's LIO frame.

Truth measures of a defect (sim/scenes/README.md: full weight to half_width - edge/2, zero at half_width +
edge/2, so the half-weight contour is at half_width):
  centroid   centre_m of a patch, the midpoint of from_m .. to_m of a streak or crack
  area       of the half-weight contour: pi r^2 + 2 r L (L the segment's length; r = radius_m, width_m / 2)
  length     L + 2 r
"""
import csv
import math

import yaml

from tum_poses import inverse


def _vec(d, key):
    return [float(x) for x in d[key]] if key in d else None


def read_defects(truth_dir):
    scene = yaml.safe_load(open(f"{truth_dir}/scene.yaml"))
    out = []
    for i, d in enumerate(scene.get("defects") or []):
        kind = d["kind"]
        if "centre_m" in d:
            a = b = _vec(d, "centre_m")
        else:
            a, b = _vec(d, "from_m"), _vec(d, "to_m")
        r = float(d["width_m"]) / 2 if kind == "crack" else float(d.get("radius_m", 0.5))
        seg = math.dist(a, b)
        out.append({
            "index": i, "kind": kind, "surface": d["surface"], "from": a, "to": b, "half_width_m": r,
            "centroid_m": [(x + y) / 2 for x, y in zip(a, b)],
            "area_m2": math.pi * r * r + 2 * r * seg, "length_m": seg + 2 * r,
            "delta_t_c": float(d["delta_t_c"]), "normal": _vec(d, "normal") or [0.0, 0.0, 0.0],
        })
    return out


def apply(R, t, p):
    return [sum(R[i][k] * p[k] for k in range(3)) + t[i] for i in range(3)]


def distance_to_segment(p, a, b):
    ab = [y - x for x, y in zip(a, b)]
    L2 = sum(x * x for x in ab)
    s = 0.0 if L2 == 0 else max(0.0, min(1.0, sum((pi - ai) * abi for pi, ai, abi in zip(p, a, ab)) / L2))
    return math.dist(p, [ai + s * abi for ai, abi in zip(a, ab)])


def coverage(defects, map_csv, R_world_lio, t_world_lio, voxel_size_m, surface_tolerance_m=0.05):
    """Fraction of each defect's half-weight footprint the map holds voxels in (2D cells of the voxel size on the
    defect's face), from an exported CSV of the map (x_m, y_m, z_m first). A defect the rig never saw cannot be
    found: recall counts the covered ones."""
    cells = [set() for _ in defects]
    reader = csv.reader(open(map_csv))
    next(reader)
    boxes = []
    for d in defects:
        r = d["half_width_m"] + 0.05
        lo = [min(x, y) - r for x, y in zip(d["from"], d["to"])]
        hi = [max(x, y) + r for x, y in zip(d["from"], d["to"])]
        boxes.append((lo, hi))
    for row in reader:
        w = apply(R_world_lio, t_world_lio, [float(row[0]), float(row[1]), float(row[2])])
        for k, (d, (lo, hi)) in enumerate(zip(defects, boxes)):
            if not all(l <= x <= h for l, x, h in zip(lo, w, hi)):
                continue
            n = d["normal"]
            if any(n) and abs(sum((wi - ci) * ni for wi, ci, ni in zip(w, d["centroid_m"], n))) > surface_tolerance_m:
                continue
            if distance_to_segment(w, d["from"], d["to"]) <= d["half_width_m"]:
                cells[k].add(tuple(int(math.floor(x / voxel_size_m)) for x in w))
    # A face of area A holds about A / voxel^2 cells (one of the three axes is the face's normal).
    return [min(1.0, len(c) * voxel_size_m ** 2 / d["area_m2"]) for c, d in zip(cells, defects)]


def match(defects, anomalies, R_world_lio, t_world_lio, max_distance_m=0.35):
    """Each anomaly (in the LIO frame) to the truth defect nearest its centroid (distance to the defect's segment
    minus its half width, so a long streak matches along its length), within max_distance_m. Returns
    (matches {defect index: [anomaly, ...]}, unmatched anomalies); an anomaly's world centroid is added as
    'centroid_world_m'."""
    matches, unmatched = {}, []
    for a in anomalies:
        w = apply(R_world_lio, t_world_lio, a["centroid_m"])
        a = dict(a, centroid_world_m=w)
        best, best_d = None, max_distance_m
        for d in defects:
            dist = max(0.0, distance_to_segment(w, d["from"], d["to"]) - d["half_width_m"])
            if dist <= best_d:
                best, best_d = d, dist
        if best is None:
            unmatched.append(a)
        else:
            matches.setdefault(best["index"], []).append(a)
    return matches, unmatched


def face_axes(normal):
    """Two unit tangents of a face: horizontal and (for a wall) vertical; for a floor or ceiling x and y."""
    n = normal
    if abs(n[2]) > 0.9:
        return [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]
    h = [-n[1], n[0], 0.0]
    norm = math.hypot(h[0], h[1])
    return [h[0] / norm, h[1] / norm, 0.0], [0.0, 0.0, 1.0]


def clip_to_faces(defects, truth_dir, step_m=0.01):
    """Each defect's half-weight footprint clipped to its surface's face (the rising damp's disc stops at the
    ground; a streak from the parapet at the wall's top), for boxes without rotation: its area and centroid
    replace the unclipped ones. Defects on other shapes are left as they are."""
    scene = yaml.safe_load(open(f"{truth_dir}/scene.yaml"))
    surfaces = {s["name"]: s for s in scene["surfaces"]}
    for d in defects:
        s = surfaces.get(d["surface"])
        if not s or s.get("shape") != "box" or any(float(a) for a in s.get("rotation_deg", [0, 0, 0])) or not any(d["normal"]):
            continue
        lo = [float(p) - float(z) / 2 for p, z in zip(s["position_m"], s["size_m"])]
        hi = [float(p) + float(z) / 2 for p, z in zip(s["position_m"], s["size_m"])]
        u, v = face_axes(d["normal"])
        r = d["half_width_m"]
        reach = math.dist(d["from"], d["to"]) / 2 + r
        c = d["centroid_m"]
        count, acc = 0, [0.0, 0.0, 0.0]
        k = int(reach / step_m) + 1
        for i in range(-k, k + 1):
            for j in range(-k, k + 1):
                p = [c[m] + i * step_m * u[m] + j * step_m * v[m] for m in range(3)]
                if distance_to_segment(p, d["from"], d["to"]) > r:
                    continue
                if not all(l - 1e-6 <= x <= h + 1e-6 for l, x, h in zip(lo, p, hi)):
                    continue
                count += 1
                acc = [a + x for a, x in zip(acc, p)]
        if count:
            d["area_m2"] = count * step_m * step_m
            d["centroid_m"] = [a / count for a in acc]
    return defects


def reference_points(d, distance_m):
    """Points on the defect's face around it, distance_m beyond its half-weight edge: where its surface is
    itself."""
    u, v = face_axes(d["normal"]) if any(d["normal"]) else ([1.0, 0, 0], [0, 1.0, 0])
    c = d["centroid_m"]
    reach = math.dist(d["from"], d["to"]) / 2 + d["half_width_m"] + distance_m
    return [[c[m] + sx * reach * u[m] + sy * reach * v[m] for m in range(3)]
            for sx, sy in ((1, 0), (-1, 0), (0, 1), (0, -1))]
