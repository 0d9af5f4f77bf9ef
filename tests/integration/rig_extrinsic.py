"""T_cam_lidar of a rig file, read and written as plain text (no code of the product), for the calibration
tests:
  rig_extrinsic.py perturb IN OUT DEG AX AY AZ DX DY DZ   OUT = IN with T_cam_lidar rotated DEG about the axis
                                                          (AX, AY, AZ) (applied on the left, camera frame) and
                                                          its translation moved by (DX, DY, DZ) m
  rig_extrinsic.py error A B                              prints "ROT_DEG EX EY EZ": A's T_cam_lidar against
                                                          B's (rotation angle, per-axis |translation| in m)"""
import math
import re
import sys

PATTERN = r"T_cam_lidar:\n\s*translation_m: \[([^\]]*)\]\n\s*rotation_xyzw: \[([^\]]*)\]"


def read(path):
    text = open(path).read()
    block = re.search(PATTERN, text)
    if not block:
        raise SystemExit(path + ": no extrinsics.T_cam_lidar with translation_m and rotation_xyzw")
    return text, block, [float(v) for v in block.group(1).split(",")], [float(v) for v in block.group(2).split(",")]


def perturb(src, dst, deg, axis, delta):
    text, block, t, (x, y, z, w) = read(src)
    n = math.sqrt(sum(a * a for a in axis))
    axis = [a / n for a in axis]
    h = math.radians(deg) / 2
    dx, dy, dz, dw = [a * math.sin(h) for a in axis] + [math.cos(h)]
    # q_delta * q (Hamilton, x y z w); the translation moves by delta.
    q = (dw * x + dx * w + dy * z - dz * y, dw * y - dx * z + dy * w + dz * x, dw * z + dx * y - dy * x + dz * w,
         dw * w - dx * x - dy * y - dz * z)
    t = [a + b for a, b in zip(t, delta)]
    out = (text[:block.start(1)] + "%r, %r, %r" % tuple(t) + text[block.end(1):block.start(2)] +
           "%r, %r, %r, %r" % q + text[block.end(2):])
    open(dst, "w").write(out)


def error(a, b):
    _, _, ta, qa = read(a)
    _, _, tb, qb = read(b)
    dot = abs(sum(p * q for p, q in zip(qa, qb)))
    return math.degrees(2 * math.acos(min(1.0, dot))), [abs(p - q) for p, q in zip(ta, tb)]


if __name__ == "__main__":
    if len(sys.argv) == 11 and sys.argv[1] == "perturb":
        v = [float(s) for s in sys.argv[4:]]
        perturb(sys.argv[2], sys.argv[3], v[0], v[1:4], v[4:7])
    elif len(sys.argv) == 4 and sys.argv[1] == "error":
        rot, t = error(sys.argv[2], sys.argv[3])
        print("%.4f %.4f %.4f %.4f" % (rot, *t))
    else:
        raise SystemExit(__doc__)
