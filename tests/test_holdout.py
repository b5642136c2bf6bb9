"""Hold-out room families (benchmarks/holdout.py): reproducible, valid, and shaped as each family promises."""

from __future__ import annotations

import functools
import sys
from pathlib import Path

import pytest
from scipy import ndimage

from pipetool.errors import UsageError
from pipetool.grid import blocked_grid, pipe_ports
from pipetool.scene import dump_scene, port_faces, scene_from_dict, scene_to_dict

BENCH = Path(__file__).resolve().parents[1] / "benchmarks"
sys.path.insert(0, str(BENCH))  # the hold-out families measure the product and are not part of it
from holdout import DOOR_H, FAMILIES, MIN_APART, holdout_room  # noqa: E402

SAMPLE = (1, 2, 3)


@functools.lru_cache(maxsize=None)
def room(family: str, seed: int, index: int):
    return holdout_room(family, seed, index)


def test_families_listed():
    assert list(FAMILIES)[:4] == ["maze", "floor50", "plantroom", "apartments"]
    for name, f in FAMILIES.items():
        assert f.name == name and f.rooms >= 100
        assert f.description and "\n" not in f.description


@pytest.mark.parametrize("family", list(FAMILIES))
def test_deterministic_and_distinct(family):
    a = scene_to_dict(room(family, 0, 1))
    again = FAMILIES[family].make(0, 1)
    assert scene_to_dict(again) == a
    if family != "maze":  # its thousand boxes take a second to write
        assert dump_scene(again) == dump_scene(room(family, 0, 1))
    assert scene_to_dict(room(family, 0, 2)) != a
    assert scene_to_dict(room(family, 1, 1)) != a


@pytest.mark.parametrize("family", list(FAMILIES))
def test_one_clear_connected_pipe(family):
    for i in SAMPLE:
        s = room(family, 0, i)
        assert s.name == f"{family}_{i:04d}"
        assert scene_from_dict(scene_to_dict(s)) == s  # passes the scene checks unchanged
        assert len(s.pipes) == 1
        p = s.pipes[0]
        assert (p.id, p.diameter, p.system, p.clearance, p.min_slope) == ("p1", 0.1, "other", 0.0, None)
        fa, fb = port_faces(p.start, s.room), port_faces(p.end, s.room)
        assert len(fa) == 1 and len(fb) <= 1 and fa != fb
        blocked = blocked_grid(s)
        a, b = (port.ijk for port in pipe_ports(s, p))
        assert not blocked[a] and not blocked[b]
        labels, _ = ndimage.label(~blocked)
        assert labels[a] == labels[b] != 0
        assert sum(abs(u - v) for u, v in zip(a, b)) >= MIN_APART
        for o in s.obstacles:
            assert all(0 <= o.min[k] < o.max[k] <= s.room[k] for k in range(3))
            for v in (*o.min, *o.max):
                assert abs(v * 10 - round(v * 10)) < 1e-9 and v == round(v, 4)


def test_maze_needs_detours():
    from pipetool.objective import PRESETS
    from pipetool.problem import SceneProblems
    from pipetool.solvers.exact import AStar

    longer = 0
    for i in SAMPLE:
        s = room("maze", 0, i)
        assert s.shape == (100, 100, 100) and s.room == (10.0, 10.0, 10.0)
        assert {o.kind for o in s.obstacles} <= {"wall", "slab", "other"}
        assert {"wall", "slab"} <= {o.kind for o in s.obstacles}
        fa, fb = port_faces(s.pipes[0].start, s.room), port_faces(s.pipes[0].end, s.room)
        assert fa[0][0] == fb[0][0] and fa[0][1] != fb[0][1]  # opposite faces
        p = SceneProblems(s).problem(0)
        r = AStar().solve(p, PRESETS["length"])
        assert r.cells is not None
        longer += len(r.cells) - 1 > sum(abs(u - v) for u, v in zip(p.start.ijk, p.end.ijk))
    assert longer >= 1


def test_maze_walls_are_a_lattice():
    s = room("maze", 0, 1)
    blocked = blocked_grid(s)
    full = [int((blocked.sum(axis=tuple(b for b in range(3) if b != a)) > 0.8 * 100 * 100).sum()) for a in range(3)]
    assert all(k >= 4 for k in full)  # at least four thin, mostly solid planes across each axis
    assert 0.15 < blocked.mean() < 0.4


def test_floor50_size_and_ports():
    for i in SAMPLE[:2]:
        s = room("floor50", 0, i)
        assert s.room == (50.0, 50.0, 4.0) and s.shape == (500, 500, 40)
        a, b = (port.ijk for port in pipe_ports(s, s.pipes[0]))
        assert sum(abs(u - v) for u, v in zip(a, b)) >= 200
        kinds = [o.kind for o in s.obstacles]
        assert kinds.count("column") >= 25 and "wall" in kinds and "beam" in kinds


def test_plantroom_is_crowded():
    for i in SAMPLE:
        s = room("plantroom", 0, i)
        assert 8.0 <= s.room[0] <= 15.0 and 6.0 <= s.room[1] <= 12.0 and 3.5 <= s.room[2] <= 5.0
        assert 0.25 <= blocked_grid(s).mean() <= 0.40
        kinds = {o.kind for o in s.obstacles}
        assert {"equipment", "duct", "column"} <= kinds


def test_apartments_rooms_open_only_through_doors():
    for i in SAMPLE:
        s = room("apartments", 0, i)
        assert 20.0 <= s.room[0] <= 30.0 and 8.0 <= s.room[1] <= 12.0 and 2.8 <= s.room[2] <= 3.2
        a, b = (port.ijk for port in pipe_ports(s, s.pipes[0]))
        assert a[0] in (0, s.shape[0] - 1)
        top = ~blocked_grid(s)[:, :, DOOR_H:]  # above the doors, partitions close every room
        labels, _ = ndimage.label(top)
        la, lb = labels[a[0], a[1], 0], labels[b[0], b[1], 0]
        assert la and lb and la != lb


def test_unknown_family():
    with pytest.raises(UsageError, match="unknown family"):
        holdout_room("office", 0, 1)


def test_import_is_light():
    import subprocess
    import sys

    code = (f"import sys; sys.path.insert(0, {str(BENCH)!r}); import holdout; "
            f"print('numba' in sys.modules, 'pipetool.grid' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


def test_the_hold_out_families_are_not_in_the_package_and_training_never_reads_them():
    import pipetool

    pkg = Path(pipetool.__file__).parent
    assert not (pkg / "holdout.py").exists()
    for p in pkg.rglob("*.py"):
        text = p.read_text()
        assert "import holdout" not in text and "from holdout" not in text, p
