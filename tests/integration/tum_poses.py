"""TUM trajectories for the integration tests' checks (python3 - ... <<'PY' blocks; lib.sh puts this folder on
PYTHONPATH): read a file as the daemon and the simulator write it, and map the LIO world onto the truth's.

A pose is (stamp_ns, [x, y, z], [qx, qy, qz, qw]); stamps are exact (nine decimals, integer arithmetic)."""


def read_tum(path):
    """The poses of a TUM file; comment and blank lines skipped. Asserts eight fields and nine decimals."""
    rows = []
    for line in open(path):
        if line.startswith('#') or not line.strip():
            continue
        f = line.split()
        assert len(f) == 8, f"{path}: a line without 8 fields: {line!r}"
        sec, _, frac = f[0].partition('.')
        assert len(frac) == 9, f"{path}: stamp {f[0]} has not 9 decimals"
        rows.append((int(sec) * 10**9 + int(frac), [float(x) for x in f[1:4]], [float(x) for x in f[4:8]]))
    return rows


def rot(q):  # x y z w -> 3x3
    x, y, z, w = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def mul(A, v): return [sum(A[i][k] * v[k] for k in range(3)) for i in range(3)]
def mulT(A, v): return [sum(A[k][i] * v[k] for k in range(3)) for i in range(3)]


def aligner(p_est, q_est, p_truth, q_truth):
    """LIO world -> truth world, T_truth(t0) * T_est(t0)^-1, from the two poses at one time t0 (the LIO world
    frame is the body at initialisation, so it is aligned on a pose of both)."""
    Rt, Re = rot(q_truth), rot(q_est)
    return lambda p: [a + b for a, b in zip(mul(Rt, mulT(Re, [x - y for x, y in zip(p, p_est)])), p_truth)]


def _jacobi_eigen(S, sweeps=50):
    """Eigenvalues and eigenvectors (columns) of a small symmetric matrix, by cyclic Jacobi rotations."""
    n = len(S)
    A = [row[:] for row in S]
    V = [[float(i == j) for j in range(n)] for i in range(n)]
    for _ in range(sweeps):
        off = sum(A[i][j] ** 2 for i in range(n) for j in range(n) if i != j)
        if off < 1e-30:
            break
        for p in range(n):
            for q in range(p + 1, n):
                if abs(A[p][q]) < 1e-300:
                    continue
                theta = (A[q][q] - A[p][p]) / (2 * A[p][q])
                t = (1 if theta >= 0 else -1) / (abs(theta) + (theta * theta + 1) ** 0.5)
                c = 1 / (t * t + 1) ** 0.5
                s = t * c
                for k in range(n):
                    akp, akq = A[k][p], A[k][q]
                    A[k][p], A[k][q] = c * akp - s * akq, s * akp + c * akq
                for k in range(n):
                    apk, aqk = A[p][k], A[q][k]
                    A[p][k], A[q][k] = c * apk - s * aqk, s * apk + c * aqk
                for k in range(n):
                    vkp, vkq = V[k][p], V[k][q]
                    V[k][p], V[k][q] = c * vkp - s * vkq, s * vkp + c * vkq
    return [A[i][i] for i in range(n)], V


def fit_rigid(src, dst):
    """The rotation R (3x3) and translation t minimising sum |R src_i + t - dst_i|^2 (Horn's closed form with
    unit quaternions, 1987), written out here so the tests do not depend on the code they check."""
    n = len(src)
    cs = [sum(p[k] for p in src) / n for k in range(3)]
    cd = [sum(p[k] for p in dst) / n for k in range(3)]
    M = [[0.0] * 3 for _ in range(3)]
    for a, b in zip(src, dst):
        a = [a[k] - cs[k] for k in range(3)]
        b = [b[k] - cd[k] for k in range(3)]
        for i in range(3):
            for j in range(3):
                M[i][j] += a[i] * b[j]
    (Sxx, Sxy, Sxz), (Syx, Syy, Syz), (Szx, Szy, Szz) = M
    N = [[Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx],
         [Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz],
         [Szx - Sxz, Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy],
         [Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz]]
    values, vectors = _jacobi_eigen(N)
    best = max(range(4), key=lambda i: values[i])
    w, x, y, z = (vectors[k][best] for k in range(4))
    R = rot([x, y, z, w])
    t = [cd[i] - sum(R[i][k] * cs[k] for k in range(3)) for i in range(3)]
    return R, t


def world_from_lio(est, truth):
    """LIO world -> truth world as (R, t): T_truth(t) * T_est(t)^-1 at every estimated pose's stamp (truth
    interpolated linearly, the nearer orientation), averaged: the rotations as sign-aligned quaternions, the
    translation as the mean of p_truth - R p_est. Positions alone would not do: a straight walk leaves the
    rotation about its line unobserved. Estimated poses outside the truth's span are skipped."""
    import bisect
    tt = [r[0] for r in truth]
    pairs = []
    for stamp, pe, qe in est:
        i = bisect.bisect_left(tt, stamp)
        if i == 0 or i >= len(tt):
            continue
        (ta, pa, qa), (tb, pb, qb) = truth[i - 1], truth[i]
        w = (stamp - ta) / (tb - ta)
        pairs.append((pe, qe, [a + w * (b - a) for a, b in zip(pa, pb)], qa if w < 0.5 else qb))
    assert len(pairs) >= 10, f"only {len(pairs)} estimated poses inside the truth's span"
    quats = []
    for pe, qe, pt, qt in pairs:
        R = [[sum(rot(qt)[i][k] * rot(qe)[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
        quats.append(_quaternion(R))
    ref = quats[0]
    acc = [0.0] * 4
    for q in quats:
        sign = 1 if sum(a * b for a, b in zip(q, ref)) >= 0 else -1
        acc = [a + sign * b for a, b in zip(acc, q)]
    norm = sum(a * a for a in acc) ** 0.5
    R = rot([a / norm for a in acc])
    t = [sum(pt[i] - sum(R[i][k] * pe[k] for k in range(3)) for pe, _, pt, _ in pairs) / len(pairs) for i in range(3)]
    return R, t


def _quaternion(R):
    """[x, y, z, w] of a rotation matrix (Shepperd's method)."""
    tr = R[0][0] + R[1][1] + R[2][2]
    if tr > 0:
        s = (tr + 1) ** 0.5 * 2
        return [(R[2][1] - R[1][2]) / s, (R[0][2] - R[2][0]) / s, (R[1][0] - R[0][1]) / s, s / 4]
    i = max(range(3), key=lambda k: R[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = (1 + R[i][i] - R[j][j] - R[k][k]) ** 0.5 * 2
    q = [0.0] * 4
    q[i] = s / 4
    q[j] = (R[j][i] + R[i][j]) / s
    q[k] = (R[k][i] + R[i][k]) / s
    q[3] = (R[k][j] - R[j][k]) / s
    return q


def compose(Ra, ta, Rb, tb):
    """(Ra, ta) after (Rb, tb)."""
    R = [[sum(Ra[i][k] * Rb[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return R, [sum(Ra[i][k] * tb[k] for k in range(3)) + ta[i] for i in range(3)]


def inverse(R, t):
    Rt = [[R[j][i] for j in range(3)] for i in range(3)]
    return Rt, [-sum(Rt[i][k] * t[k] for k in range(3)) for i in range(3)]


def check_covers(estimate_path, truth_path, first_pose_within_s, last_pose_within_s=0.5, min_rate_hz=8.0):
    """The estimate tracks the recording: stamps increase, quaternions are unit, the first pose comes within
    first_pose_within_s of the truth's start and the last within last_pose_within_s of its end, at least
    min_rate_hz poses a second in between. Returns a one-line summary; asserts otherwise."""
    import math
    est, truth = read_tum(estimate_path), read_tum(truth_path)
    t0, t1 = truth[0][0] * 1e-9, truth[-1][0] * 1e-9
    e0, e1 = est[0][0] * 1e-9, est[-1][0] * 1e-9
    assert all(b[0] > a[0] for a, b in zip(est, est[1:])), "estimate stamps do not increase"
    assert all(abs(math.sqrt(sum(x * x for x in q)) - 1) < 1e-3 for _, _, q in est), "quaternions not unit"
    assert e0 <= t0 + first_pose_within_s, f"first pose {e0 - t0:.2f} s after the start"
    assert e1 >= t1 - last_pose_within_s, f"last pose {t1 - e1:.2f} s before the end"
    assert len(est) >= min_rate_hz * (e1 - e0), f"{len(est)} poses over {e1 - e0:.1f} s"
    return f"estimate {e0 - t0:.2f} .. {e1 - t0:.2f} s of 0 .. {t1 - t0:.2f} s, {len(est)} poses"
