"""Headless renders (OSMesa) and GLB export."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("pyrender")
pytest.importorskip("trimesh")

from pipetool.render import PIPE_COLOURS, camera_pose, ISO_DIRECTIONS  # noqa: E402

from conftest import tiny_scene  # noqa: E402


@pytest.fixture
def routed(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    a, b = tmp_path / "a.layout.yaml", tmp_path / "b.layout.yaml"
    assert cli("route", p, "--method", "astar", "--out", a).exit_code == 0
    assert cli("route", p, "--method", "dijkstra", "--weights", "length", "--out", b).exit_code == 0
    return p, a, b


def test_png_of_a_tiny_scene(cli, routed, tmp_path):
    from PIL import Image

    _, a, _ = routed
    out = tmp_path / "x.png"
    r = cli("render", a, "--out", out, "--size", "320x240")
    assert r.exit_code == 0, r.output
    img = np.asarray(Image.open(out).convert("RGB")).astype(int)
    assert img.shape == (240, 320, 3)
    assert img.std() > 10  # not blank
    red = np.array(PIPE_COLOURS[0][:3])
    near = (np.abs(img - red).sum(axis=2) < 90).sum()  # shaded pipe pixels stay close to its colour
    assert near > 30


def test_camera_sees_the_whole_room():
    room = (1.0, 0.6, 0.5)
    w, h, yfov = 320, 240, math.radians(40)
    corners = np.array([[x, y, z, 1.0] for x in (0, room[0]) for y in (0, room[1]) for z in (0, room[2])])
    for view in ("top", "front", "side"):
        dirs = [None]
        for d in (ISO_DIRECTIONS if view == "iso" else dirs):
            pose = camera_pose(room, view, yfov, w / h, d)
            cam = np.linalg.inv(pose) @ corners.T          # camera looks down its -z
            x, y, z = cam[0], cam[1], -cam[2]
            assert (z > 0).all()
            f = 1 / math.tan(yfov / 2)
            u, v = f * x / z / (w / h), f * y / z            # normalised device coordinates
            assert (np.abs(u) <= 1).all() and (np.abs(v) <= 1).all(), view
    for d in ISO_DIRECTIONS:
        pose = camera_pose(room, "iso", yfov, w / h, d)
        cam = np.linalg.inv(pose) @ corners.T
        z = -cam[2]
        f = 1 / math.tan(yfov / 2)
        assert (np.abs(f * cam[0] / z / (w / h)) <= 1).all() and (np.abs(f * cam[1] / z) <= 1).all()


def test_overlay_and_glb_round_trip(cli, routed, tmp_path):
    import trimesh

    _, a, b = routed
    out = tmp_path / "x.glb"
    r = cli("render", a, b, "--out", out)
    assert r.exit_code == 0, r.output
    back = trimesh.load(out, force="scene")
    names = set(back.graph.nodes_geometry)
    assert {"floor", "obstacle_0_column", "start_p1", "end_p1"} <= names
    pipes = sorted(n for n in names if n.startswith("pipe_"))
    assert pipes == ["pipe_astar (length+elbow+install)_p1", "pipe_dijkstra (length)_p1"]
    geom = {n: back.geometry[back.graph[n][1]] for n in names}
    colour = lambda n: tuple(int(v) for v in np.asarray(geom[n].visual.vertex_colors)[0][:3])  # noqa: E731
    assert colour(pipes[0]) == PIPE_COLOURS[0][:3] and colour(pipes[1]) == PIPE_COLOURS[1][:3]  # 2nd translucent
    lo, hi = geom["floor"].bounds
    assert np.allclose(hi[:2] - lo[:2], [1.0, 0.6])  # metres


def test_render_errors(cli, routed, write_yaml, tmp_path):
    p, a, _ = routed
    r = cli("render", a, "--out", tmp_path / "x.jpg")
    assert r.exit_code == 2 and r.stderr == f"Error: --out: {tmp_path / 'x.jpg'} must end in .png or .glb\n"
    r = cli("render", a, "--out", tmp_path / "x.png", "--size", "big")
    assert r.exit_code == 2
    other = write_yaml(tiny_scene(name="other", room=[1.2, 0.6, 0.5]), "other.yaml")
    r = cli("render", other, a, "--out", tmp_path / "x.png")
    assert r.exit_code == 1 and r.stderr.startswith(f"Error: {a}: scene_sha256: other is another scene than the one this layout was routed on, or has changed since (file ")


def test_missing_osmesa_is_a_clear_error(cli, routed, tmp_path, monkeypatch):
    import ctypes.util

    real = ctypes.util.find_library
    monkeypatch.setattr(ctypes.util, "find_library", lambda name: None if name == "OSMesa" else real(name))
    _, a, _ = routed
    r = cli("render", a, "--out", tmp_path / "x.png")
    assert r.exit_code == 1
    assert r.stderr == ("Error: render: the OSMesa library (headless OpenGL) is not installed; install it with "
                        "`sudo apt-get install libosmesa6` (make installs it for you)\n")
    assert not (tmp_path / "x.png").exists()
