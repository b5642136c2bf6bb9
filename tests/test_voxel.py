"""The voxelizer: an element blocks every cell it reaches into by more than TOUCH_TOL_M, and no other."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from pipetool.voxel import TOUCH_TOL_M, merge_boxes, voxelize

CELL = 0.1
FACES = np.array([(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (2, 3, 7), (2, 7, 6),
                  (1, 2, 6), (1, 6, 5), (0, 4, 7), (0, 7, 3)])


def box_mesh(lo, hi, rot=np.eye(3), about=(0.5, 0.5, 0.5)) -> np.ndarray:
    """(12, 3, 3) triangles of the box lo-hi (metres), turned by `rot` about `about`."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    c = np.array([[x0, y0, z0], [x1, y0, z0], [x1, y1, z0], [x0, y1, z0],
                  [x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]], dtype=float)
    c = (c - about) @ np.asarray(rot).T + about
    return c[FACES]


def reached(lo, hi, shape=(10, 10, 10)) -> np.ndarray:
    """The cells an axis-aligned box reaches into by more than TOUCH_TOL_M, by arithmetic."""
    out = np.zeros(shape, dtype=bool)
    ranges = []
    for a, b, n in zip(lo, hi, shape):
        first = int(np.floor((a + TOUCH_TOL_M) / CELL))
        last = int(np.ceil((b - TOUCH_TOL_M) / CELL)) - 1
        ranges.append(slice(max(first, 0), min(last, n - 1) + 1))
    out[tuple(ranges)] = True
    return out


def test_a_pane_thinner_than_a_cell_blocks_the_cells_it_passes_through():
    pane = box_mesh((0.512, 0.1, 0.2), (0.536, 0.9, 0.8))  # 24 mm, between two cell centres
    assert not voxelize(pane, (10, 10, 10), (0, 0, 0), CELL, touch=False).any()  # the old rule: nothing
    got = voxelize(pane, (10, 10, 10), (0, 0, 0), CELL)
    assert (got == reached((0.512, 0.1, 0.2), (0.536, 0.9, 0.8))).all() and got.sum() == 8 * 6


def test_faces_on_cell_boundaries_block_only_the_cells_inside():
    lo, hi = (0.2, 0.3, 0.0), (0.6, 0.5, 0.7)
    got = voxelize(box_mesh(lo, hi), (10, 10, 10), (0, 0, 0), CELL)
    want = np.zeros((10, 10, 10), dtype=bool)
    want[2:6, 3:5, 0:7] = True
    assert (got == want).all()
    # Within the tolerance of a boundary (float noise, or a face drawn a hair off it) blocks nothing more.
    got = voxelize(box_mesh((0.2 - 0.0004, 0.3, 0.0), (0.6 + 0.0009, 0.5, 0.7)), (10, 10, 10), (0, 0, 0), CELL)
    assert (got == want).all()


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.0, 0.95), min_size=3, max_size=3), st.lists(st.floats(0.003, 0.5), min_size=3,
                                                                        max_size=3))
def test_an_axis_aligned_box_blocks_exactly_the_cells_it_reaches_into(lo, size):
    hi = [min(a + s, 1.0) for a, s in zip(lo, size)]
    got = voxelize(box_mesh(lo, hi), (10, 10, 10), (0, 0, 0), CELL)
    want = reached(lo, hi)
    assert (got == want).all()
    if got.any():
        boxes = merge_boxes(got)
        back = np.zeros_like(got)
        for i0, j0, k0, i1, j1, k1 in boxes:
            back[i0:i1 + 1, j0:j1 + 1, k0:k1 + 1] = True
        assert (back == got).all()


def test_a_turned_slab_blocks_every_cell_it_reaches_and_few_more():
    """Against sampling: every cell that holds a point of the solid well inside it (2 % of a cell from its faces)
    is blocked, and what is blocked beyond those is a thin rim (cells the solid only grazes)."""
    rng = np.random.default_rng(3)
    for seed in range(4):
        q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
        lo, hi = np.array([0.2, 0.45, 0.3]), np.array([0.8, 0.55, 0.7])  # 10 cm thick
        got = voxelize(box_mesh(lo, hi, q), (10, 10, 10), (0, 0, 0), CELL)
        pts = (rng.uniform(lo, hi, (300_000, 3)) - 0.5) @ q.T + 0.5
        frac = np.mod(pts / CELL, 1.0)
        deep = pts[((frac > 0.02) & (frac < 0.98)).all(axis=1)]
        sampled = np.zeros_like(got)
        sampled[tuple(np.floor(deep / CELL).astype(int).T)] = True
        assert not (sampled & ~got).any(), seed
        assert (got & ~sampled).sum() <= 0.15 * got.sum(), seed
