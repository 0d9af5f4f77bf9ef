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
