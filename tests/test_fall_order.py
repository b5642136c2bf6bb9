"""A continuous fall written to the micrometre stays on the line fall_profile laid between its cells' centres.

fall._on_micrometres once lowered every height by a whole micrometre where the gradient put it exactly on one
(its guard against the floats' noise was a thousandth of a micrometre), so along pieces laid at exactly the
gradient each point sank a micrometre more than the last; a line that had to reach a cell's centre at the
gradient then passed under it, into a cell its body may not take, and score rejected the route.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from pipetool.fall import _on_micrometres, gradients

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"


def test_heights_the_gradient_puts_on_whole_micrometres_stay_there():
    """Dra3's line in the scene below: from its port at 1.95 m it falls exactly 1 % to 1.75 m, the centre of
    the lowest cell it may use at x = 2.1 m; written, it must stay there, not a micrometre or two under it."""
    m = 0.01
    ideal = [(20.45, 0.0, 1.95), (20.45, 1.65, 1.9335), (2.1, 1.65, 1.75), (2.05, 1.65, 1.35), (0.0, 1.65, 0.9)]
    out = _on_micrometres(ideal, m)
    assert [p[2] for p in out] == [p[2] for p in ideal]
    assert min(g for g in gradients(out) if g is not None) >= m - 1e-12
    # A long chain of pieces at the gradient over whole micrometres does not drift down either.
    chain = [(0.05 * k, 0.0, 2.0 - m * 0.05 * k) for k in range(60)]
    out = _on_micrometres(chain, m)
    assert np.abs(np.array([p[2] for p in out]) - np.array([p[2] for p in chain])).max() < 1e-6
    assert min(g for g in gradients(out) if g is not None) >= m - 1e-12


def test_sequential_astar_layout_of_ten_pipes_scores_clean():
    """The 10-pipe apartments storey routed by A* in plain order (no negotiation): dra3's fall once passed
    cell [21, 16, 16], in gas1's way, 2 micrometres under the centre of the cell above it."""
    sys.path.insert(0, str(BENCH))  # the hold-out families measure the product and are not part of it
    try:
        from holdout import FAMILIES
    finally:
        sys.path.remove(str(BENCH))
    from pipetool.generate import storey_pipes
    from pipetool.objective import PRESETS
    from pipetool.router import route_scene
    from pipetool.scoring import score_routes
    from pipetool.solvers.exact import AStar

    scene = storey_pipes(FAMILIES["apartments"].make(778, 2), 10, seed=2)
    lay = route_scene(scene, AStar(), PRESETS["length+elbow"], "x.yaml", negotiation=False)
    bad = [(s.pipe, s.problems) for s in score_routes(scene, lay) if s.status == "invalid"]
    assert bad == []
    dra3 = next(r for r in lay.routes if r.pipe == "dra3")
    assert dra3.note.startswith("min_slope 0.01: a continuous fall"), dra3.note
    assert min(g for g in gradients(dra3.points) if g is not None) >= 0.01 - 1e-12


def _zigzag(m: float, n: int = 40, touch: int = 30, k: int = 5, cell: float = 0.05):
    """A route of n columns at cell height k whose plan turns at every column (so every column's centre is a
    bend point of the line), and ports so that the highest line falls exactly m from the start until it
    crosses out of column `touch` at the centre of cell k (it must not be lower there), then more steeply to
    the end. (cells, usable (all of it), cell, start, end, the plan cell of column `touch`.)"""
    ij = [(0, 0)]
    for c in range(1, n):
        i, j = ij[-1]
        ij.append((i + 1, j) if c % 2 else (i, j + 1))
    cells = np.array([(i, j, k) for i, j in ij])
    usable = np.ones((ij[-1][0] + 1, ij[-1][1] + 1, k + 5), dtype=bool)
    z0 = (k + 0.5) * cell + m * (touch + 1) * cell  # the port is half a cell from column 0's centre
    start = (0.0, 0.5 * cell, z0)
    (pi, pj), (li, lj) = ij[-2], ij[-1]
    end = ((li + 0.5 + (li - pi) / 2) * cell, (lj + 0.5 + (lj - pj) / 2) * cell, z0 - m * (n + 0.5) * cell - 0.01)
    return cells, usable, cell, start, end, ij[touch]


def _score(pts, cells, usable, cell, m, start, end) -> list[str]:
    """score's own check of a drain's written points (scoring._fall_problems) against `usable`."""
    from types import SimpleNamespace

    from pipetool.scoring import _fall_problems

    return _fall_problems(np.asarray(pts, dtype=np.float64), np.array([start, end]), cells,
                          SimpleNamespace(cell=cell), usable, m)


def test_a_line_the_rounding_would_take_under_a_centre_it_must_reach_is_not_written():
    """At min_slope 0.012345 a 5 cm piece falls 617.25 micrometres: written to the micrometre, each of the 30
    bends before the line has to reach a cell's centre (the cell under it taken) sinks it under a micrometre
    more, well past score's tolerance, into the taken cell. fall_profile must not write that line (the route
    then stays stepped), or must write one that scores clean. At 1 % (500 micrometres a piece) the same route
    gets its line, and it scores clean."""
    from pipetool.fall import POINT_TOL, fall_problems, fall_profile
    from pipetool.scoring import _POINT_TOL

    assert POINT_TOL == _POINT_TOL  # fall_profile checks its lines to score's tolerance
    for m in (0.012345, 0.01):
        cells, usable, cell, start, end, (ti, tj) = _zigzag(m)
        usable[ti, tj, :5] = False  # no cell under the route where the line must reach the centre of its cell
        pts, why, held = fall_profile(cells, usable, cell, m, start, end)
        if pts is None:
            assert m != 0.01, why
            assert "score's check" in why and "passes cell" in why, why
            assert len(held) == 0
            continue
        assert _score(pts, cells, usable, cell, m, start, end) == []
        assert min(g for g in gradients(pts) if g is not None) >= m - 1e-12
        if m == 0.01:
            # fall.fall_problems is score's check: a bend 30 micrometres low is the same problem to both.
            low = [list(p) for p in pts]
            low[31][2] -= 30e-6
            assert fall_problems(low, cells, usable, cell, m, ports=(start, end)) == \
                _score(low, cells, usable, cell, m, start, end) != []


def test_the_cells_a_written_line_brackets_are_kept_off_by_the_pipes_laid_after_it():
    """Where the rounding takes a line past a cell's centre by more than score's tolerance but still within
    usable cells (here the third cell under the route, out of the line's band but free), the cells fall_profile
    says the line holds include those the written line brackets, as score and --keep take them."""
    from pipetool.fall import POINT_TOL, bracket_cells, fall_profile, plan_positions, route_columns

    m = 0.012345
    cells, usable, cell, start, end, _ = _zigzag(m, k=5)
    cells[31:, 2] = 4  # after column 30 the route is a cell lower, so the line may go on down
    start = (start[0], start[1], start[2] - 2 * cell)  # it must reach the centre of cell 3, its band's bottom
    end = (end[0], end[1], end[2] - 2 * cell)
    pts, why, held = fall_profile(cells, usable, cell, m, start, end)
    assert pts is not None, why
    assert _score(pts, cells, usable, cell, m, start, end) == []
    cols = route_columns(cells)
    s_pts, arc, off = plan_positions(pts, cols, cell, POINT_TOL)
    assert off is None
    written = {(i, j, k) for i, j, lo, hi in bracket_cells(pts, s_pts, arc, cols, cell, usable.shape[2], POINT_TOL)
               for k in range(lo, hi + 1)}
    assert written - set(map(tuple, held.tolist())) == set()
