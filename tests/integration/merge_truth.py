"""The truth of what each view of `thermolio-analyze merge` sees, computed apart from the merge: every session's
saved map.ply taken into the simulator's world by that session's own trajectory fit (tum_poses.world_from_lio,
not the registration the merge made), cut into cubes (cells) of the merge's patch size, and the area of a set of
cells counted the way the issue states coverage (m^2 of surface) without normals from the maps: per cell, the
axis along which the points around it spread least is the surface's normal axis (the scenes' surfaces are
axis-aligned, but for the ramp's 5 deg, the columns and the lamp posts; from the cell and its 26 neighbours, as
a cell may hold a single voxel of a far surface), and each run of consecutive cells
along that axis in one column counts one cell face (a surface 1-2 cm thick, or one on a cell boundary, occupies
two cells of a column). Pure Python (no numpy)."""
import math

from tum_poses import read_tum, world_from_lio


def world_fit(session_dir, truth_dir):
    return world_from_lio(read_tum(f"{session_dir}/trajectory.tum"), read_tum(f"{truth_dir}/trajectory.tum"))


def to_world(R, t, points):
    (a, b, c), (d, e, f), (g, h, i) = R
    tx, ty, tz = t
    return [(a * x + b * y + c * z + tx, d * x + e * y + f * z + ty, g * x + h * y + i * z + tz) for x, y, z in points]


def cells_of(points, cell_m):
    """{cell: [n, sx, sy, sz, sxx, syy, szz]} of world points."""
    cells = {}
    for x, y, z in points:
        k = (math.floor(x / cell_m), math.floor(y / cell_m), math.floor(z / cell_m))
        c = cells.get(k)
        if c is None:
            cells[k] = [1, x, y, z, x * x, y * y, z * z]
        else:
            c[0] += 1
            c[1] += x; c[2] += y; c[3] += z
            c[4] += x * x; c[5] += y * y; c[6] += z * z
    return cells


_OFFSETS = [(i, j, l) for i in (-1, 0, 1) for j in (-1, 0, 1) for l in (-1, 0, 1)]


def normal_axis(cells, k):
    """The axis of least spread of the points in the cell and its 26 neighbours (z when they are fewer than 3)."""
    m = [0.0] * 7
    x, y, z = k
    for i, j, l in _OFFSETS:
        c = cells.get((x + i, y + j, z + l))
        if c is not None:
            for a in range(7):
                m[a] += c[a]
    n = m[0]
    if n < 3:
        return 2
    var = [m[4 + a] / n - (m[1 + a] / n) ** 2 for a in range(3)]
    return min(range(3), key=lambda a: var[a])


def area_m2(cells, keep, cell_m):
    """Area of the cells whose key `keep` accepts: one cell face per run along each cell's normal axis."""
    columns = []
    for k, c in cells.items():
        if not keep(k):
            continue
        a = normal_axis(cells, k)
        columns.append((a, k[(a + 1) % 3], k[(a + 2) % 3], k[a]))
    columns.sort()
    runs, prev = 0, None
    for col in columns:
        if prev is None or col[:3] != prev[:3] or col[3] != prev[3] + 1:
            runs += 1
        prev = col
    return runs * cell_m * cell_m


def near(cells, k, tolerance):
    x, y, z = k
    r = range(-tolerance, tolerance + 1)
    return any((x + i, y + j, z + l) in cells for i in r for j in r for l in r)
