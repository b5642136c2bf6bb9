"""Triangle meshes to voxels, and voxels to axis-aligned boxes.

A cell is solid when the element reaches into it: its centre lies inside the closed mesh (by the parity of the
crossings of a vertical ray through the centre), or one of the mesh's triangles passes through the cell
(a separating-axis test against the cell shrunk by TOUCH_TOL on every side, so that a face lying on a cell
boundary blocks only the cells it bounds). A 24 mm pane or a 50 mm door leaf thus blocks every cell it
passes through, and a pipe in a free cell never clips an element. The greedy merge then covers the solid
cells with boxes that block exactly those cells (the scene's boxes block by centre, and these lie on cell
boundaries).
"""

from __future__ import annotations

from .jit import numba
import numpy as np

# Ray positions are nudged off the lattice by these fractions of a cell, so that no ray passes exactly
# through a mesh edge or vertex lying on a cell boundary or centre line (IFC geometry often does).
_NUDGE = (1.3e-6, 2.9e-6)


@numba.njit(cache=True)
def _crossings(tri, nx, ny, nudge_x, nudge_y, out_ij, out_z, n):
    """Append (column, z) for each crossing of the vertical rays through the cell centres (i + 0.5 + nudge,
    j + 0.5 + nudge) with the triangles tri (m, 3, 3), in grid units. Returns the new count."""
    for t in range(tri.shape[0]):
        x0, y0, z0 = tri[t, 0, 0], tri[t, 0, 1], tri[t, 0, 2]
        x1, y1, z1 = tri[t, 1, 0], tri[t, 1, 1], tri[t, 1, 2]
        x2, y2, z2 = tri[t, 2, 0], tri[t, 2, 1], tri[t, 2, 2]
        det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if det == 0.0:
            continue  # vertical in plan: a ray never crosses it
        lo_i = max(int(np.floor(min(x0, x1, x2) - 0.5)), 0)
        hi_i = min(int(np.ceil(max(x0, x1, x2) - 0.5)), nx - 1)
        lo_j = max(int(np.floor(min(y0, y1, y2) - 0.5)), 0)
        hi_j = min(int(np.ceil(max(y0, y1, y2) - 0.5)), ny - 1)
        for i in range(lo_i, hi_i + 1):
            px = i + 0.5 + nudge_x
            for j in range(lo_j, hi_j + 1):
                py = j + 0.5 + nudge_y
                a = ((x1 - px) * (y2 - py) - (x2 - px) * (y1 - py)) / det
                b = ((x2 - px) * (y0 - py) - (x0 - px) * (y2 - py)) / det
                c = 1.0 - a - b
                if a < 0.0 or b < 0.0 or c < 0.0:
                    continue
                if n == out_z.size:
                    return -1  # the caller grows the buffers and calls again
                out_ij[n] = i * ny + j
                out_z[n] = a * z0 + b * z1 + c * z2
                n += 1
    return n


@numba.njit(cache=True)
def _fill(ij, z, nz, out):
    """Mark the cells whose centre (k + 0.5) lies between consecutive pairs of sorted crossings per column."""
    order = np.argsort(ij)  # by column; z is sorted within each column below
    ij = ij[order]
    z = z[order]
    ny = out.shape[1]
    start = 0
    n = ij.size
    while start < n:
        end = start
        while end < n and ij[end] == ij[start]:
            end += 1
        zs = np.sort(z[start:end])
        i = ij[start] // ny
        j = ij[start] - i * ny
        for p in range(0, zs.size - 1, 2):
            k0 = max(int(np.ceil(zs[p] - 0.5)), 0)
            k1 = min(int(np.floor(zs[p + 1] - 0.5)), nz - 1)
            for k in range(k0, k1 + 1):
                out[i, j, k] = True
        start = end


#: How far (metres) an element must reach into a cell to block it: less is float noise or a face drawn on the
#: cell boundary, not an element in the cell.
TOUCH_TOL_M = 0.001


@numba.njit(cache=True)
def _axis_apart(ax, ay, az, v0, v1, v2, h) -> bool:
    """Whether the axis (ax, ay, az) separates the triangle (vertices relative to the cell's centre) from the
    cube of half-size h about the origin."""
    p0 = ax * v0[0] + ay * v0[1] + az * v0[2]
    p1 = ax * v1[0] + ay * v1[1] + az * v1[2]
    p2 = ax * v2[0] + ay * v2[1] + az * v2[2]
    r = h * (abs(ax) + abs(ay) + abs(az))
    return min(p0, p1, p2) > r or max(p0, p1, p2) < -r


@numba.njit(cache=True)
def _touched(tri, h, out):
    """Mark every cell (unit cubes, grid units) that a triangle of tri (m, 3, 3) passes through, each cell
    shrunk to half-size h about its centre: the separating-axis test of a triangle and a box (the box's three
    axes, the triangle's normal, and the nine cross products of their edges)."""
    nx, ny, nz = out.shape
    v0 = np.empty(3)
    v1 = np.empty(3)
    v2 = np.empty(3)
    for t in range(tri.shape[0]):
        lo_i = max(int(np.floor(min(tri[t, 0, 0], tri[t, 1, 0], tri[t, 2, 0]))), 0)
        hi_i = min(int(np.floor(max(tri[t, 0, 0], tri[t, 1, 0], tri[t, 2, 0]))), nx - 1)
        lo_j = max(int(np.floor(min(tri[t, 0, 1], tri[t, 1, 1], tri[t, 2, 1]))), 0)
        hi_j = min(int(np.floor(max(tri[t, 0, 1], tri[t, 1, 1], tri[t, 2, 1]))), ny - 1)
        lo_k = max(int(np.floor(min(tri[t, 0, 2], tri[t, 1, 2], tri[t, 2, 2]))), 0)
        hi_k = min(int(np.floor(max(tri[t, 0, 2], tri[t, 1, 2], tri[t, 2, 2]))), nz - 1)
        e0 = tri[t, 1] - tri[t, 0]
        e1 = tri[t, 2] - tri[t, 1]
        e2 = tri[t, 0] - tri[t, 2]
        nrm = np.cross(e0, e1)
        for i in range(lo_i, hi_i + 1):
            for j in range(lo_j, hi_j + 1):
                for k in range(lo_k, hi_k + 1):
                    if out[i, j, k]:
                        continue
                    c = (i + 0.5, j + 0.5, k + 0.5)
                    for d in range(3):
                        v0[d] = tri[t, 0, d] - c[d]
                        v1[d] = tri[t, 1, d] - c[d]
                        v2[d] = tri[t, 2, d] - c[d]
                    # The box's axes: the triangle's extent against the shrunk cell.
                    apart = False
                    for d in range(3):
                        if min(v0[d], v1[d], v2[d]) > h or max(v0[d], v1[d], v2[d]) < -h:
                            apart = True
                            break
                    if apart or _axis_apart(nrm[0], nrm[1], nrm[2], v0, v1, v2, h):
                        continue
                    for e in (e0, e1, e2):  # the edges crossed with the x, y and z axes
                        if (_axis_apart(0.0, -e[2], e[1], v0, v1, v2, h)
                                or _axis_apart(e[2], 0.0, -e[0], v0, v1, v2, h)
                                or _axis_apart(-e[1], e[0], 0.0, v0, v1, v2, h)):
                            apart = True
                            break
                    if not apart:
                        out[i, j, k] = True


def voxelize(triangles: np.ndarray, shape: tuple[int, int, int], origin, cell: float,
             touch: bool = True) -> np.ndarray:
    """(nx, ny, nz) bool: the cells a closed triangle mesh reaches into (the module's rule), or with
    touch=False only those whose centres lie inside it. triangles: (m, 3, 3) xyz in metres; origin: the
    grid's minimum corner in the same coordinates."""
    out = np.zeros(shape, dtype=bool)
    if len(triangles) == 0:
        return out
    tri = (np.asarray(triangles, dtype=np.float64) - np.asarray(origin, dtype=np.float64)) / cell
    if touch:
        _touched(tri, 0.5 - TOUCH_TOL_M / cell, out)
    cap = max(1024, 8 * len(tri))
    while True:
        ij = np.empty(cap, dtype=np.int64)
        z = np.empty(cap, dtype=np.float64)
        n = _crossings(tri, shape[0], shape[1], _NUDGE[0], _NUDGE[1], ij, z, 0)
        if n >= 0:
            break
        cap *= 4
    if n:
        _fill(ij[:n], z[:n], shape[2], out)
    return out


@numba.njit(cache=True)
def _merge(solid, taken, boxes):
    nx, ny, nz = solid.shape
    n = 0
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                if not solid[i, j, k] or taken[i, j, k]:
                    continue
                # Grow along z, then y, then x, while every cell of the new slab is solid and free.
                k1 = k
                while k1 + 1 < nz and solid[i, j, k1 + 1] and not taken[i, j, k1 + 1]:
                    k1 += 1
                j1 = j
                while j1 + 1 < ny:
                    ok = True
                    for kk in range(k, k1 + 1):
                        if not solid[i, j1 + 1, kk] or taken[i, j1 + 1, kk]:
                            ok = False
                            break
                    if not ok:
                        break
                    j1 += 1
                i1 = i
                while i1 + 1 < nx:
                    ok = True
                    for jj in range(j, j1 + 1):
                        for kk in range(k, k1 + 1):
                            if not solid[i1 + 1, jj, kk] or taken[i1 + 1, jj, kk]:
                                ok = False
                                break
                        if not ok:
                            break
                    if not ok:
                        break
                    i1 += 1
                taken[i:i1 + 1, j:j1 + 1, k:k1 + 1] = True
                if n == boxes.shape[0]:
                    return -1
                boxes[n, 0] = i
                boxes[n, 1] = j
                boxes[n, 2] = k
                boxes[n, 3] = i1
                boxes[n, 4] = j1
                boxes[n, 5] = k1
                n += 1
    return n


def merge_boxes(solid: np.ndarray) -> np.ndarray:
    """(b, 6) int [i0, j0, k0, i1, j1, k1] inclusive cell ranges: disjoint boxes whose union is exactly the
    solid cells, grown greedily along z, then y, then x."""
    cap = 1024
    while True:
        boxes = np.empty((cap, 6), dtype=np.int64)
        n = _merge(solid, np.zeros(solid.shape, dtype=bool), boxes)
        if n >= 0:
            return boxes[:n]
        cap *= 4
