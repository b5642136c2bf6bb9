"""Headless renders (OSMesa) and GLB export."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("pyrender")
pytest.importorskip("trimesh")

from pipetool.render import PIPE_COLOURS, SYSTEM_COLOURS, ISO_DIRECTIONS, YFOV, camera_pose, project  # noqa: E402

from conftest import tiny_scene  # noqa: E402


@pytest.fixture
def routed(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    a, b = tmp_path / "a.layout.yaml", tmp_path / "b.layout.yaml"
    assert cli("route", p, "--method", "astar", "--out", a).exit_code == 0
    assert cli("route", p, "--method", "dijkstra", "--weights", "length", "--out", b).exit_code == 0
    return p, a, b


def glb_colours(path) -> dict[str, tuple[int, int, int]]:
    """The sRGB colour (0-255) each named node of a GLB is drawn in: its material's linear base colour (read
    from the file, unrounded), converted back."""
    import json
    import struct

    data = path.read_bytes()
    n, _ = struct.unpack_from("<II", data, 12)
    doc = json.loads(data[20:20 + n])
    out = {}
    for node in doc["nodes"]:
        if "mesh" in node:
            prim = doc["meshes"][node["mesh"]]["primitives"][0]
            f = np.asarray(doc["materials"][prim["material"]]["pbrMetallicRoughness"]["baseColorFactor"][:3])
            srgb = np.where(f <= 0.0031308, f * 12.92, 1.055 * f ** (1 / 2.4) - 0.055)
            out[node["name"]] = tuple(int(round(v * 255)) for v in srgb)
    return out

def test_png_of_a_tiny_scene(cli, routed, tmp_path):
    from PIL import Image

    _, a, _ = routed
    out = tmp_path / "x.png"
    r = cli("render", a, "--out", out, "--size", "320x240")
    assert r.exit_code == 0, r.output
    img = np.asarray(Image.open(out).convert("RGB")).astype(int)
    assert img.shape == (240, 320, 3)
    assert img.std() > 10  # not blank
    own = np.array(SYSTEM_COLOURS["other"][:3])  # one layout: its pipe in its system's colour
    near = (np.abs(img - own).sum(axis=2) < 90).sum()  # shaded pipe pixels stay close to its colour
    assert near > 30


def corners_in_ndc(room, pose, yfov, aspect):
    corners = np.array([[x, y, z, 1.0] for x in (0, room[0]) for y in (0, room[1]) for z in (0, room[2])])
    cam = np.linalg.inv(pose) @ corners.T          # camera looks down its -z
    x, y, z = cam[0], cam[1], -cam[2]
    assert (z > 0).all()
    f = 1 / math.tan(yfov / 2)
    return f * x / z / aspect, f * y / z            # normalised device coordinates


@pytest.mark.parametrize("room", [(1.0, 0.6, 0.5), (60.0, 20.0, 3.2), (4.0, 12.0, 3.0)])
def test_camera_frames_the_room_to_fill_the_picture(room):
    """Every view sees all eight corners of the room, centred, and the room reaches the image's edges on one
    axis (within the margin): a 60 m x 20 m storey fills the width of a top view."""
    w, h = 320, 240
    for yfov in (YFOV, math.radians(40)):
        frames(room, w, h, yfov)
    top = camera_pose((60.0, 20.0, 3.2), "top", YFOV, w / h)
    u, _ = corners_in_ndc((60.0, 20.0, 3.2), top, YFOV, w / h)
    assert u.max() - u.min() > 1.9  # the storey spans the width, not half of it


def frames(room, w, h, yfov):
    for view, d in [("top", None), ("front", None), ("side", None)] + [("iso", d) for d in ISO_DIRECTIONS]:
        pose = camera_pose(room, view, yfov, w / h, d)
        u, v = corners_in_ndc(room, pose, yfov, w / h)
        assert (np.abs(u) <= 1).all() and (np.abs(v) <= 1).all(), view
        assert max(np.abs(u).max(), np.abs(v).max()) > 0.95, (view, d)  # filled
        assert abs(u.max() + u.min()) < 0.01 and abs(v.max() + v.min()) < 0.01, (view, d)  # centred
        px = project(pose, [[0, 0, 0], room], yfov, (w, h))  # pixels agree with the NDC above
        assert np.allclose(px[:, 0], (np.array([u[0], u[-1]]) + 1) / 2 * w)


def two_systems(tmp_path, cli, write_yaml):
    scene = write_yaml(tiny_scene(room=[2.0, 1.2, 0.6], obstacles=[], pipes=[
        {"id": "w1", "start": [0.0, 0.25, 0.25], "end": [2.0, 0.25, 0.25], "diameter": 0.1, "system": "water"},
        {"id": "d1", "start": [0.0, 0.95, 0.35], "end": [2.0, 0.75, 0.35], "diameter": 0.1,
         "system": "drainage"}]))
    lay = tmp_path / "two.layout.yaml"
    assert cli("route", scene, "--out", lay).exit_code == 0
    return lay


def test_one_layout_is_coloured_by_system_with_a_legend_per_system(cli, write_yaml, tmp_path):
    import trimesh

    from pipetool.layout import layout_scene, load_layout
    from pipetool.render import build_model

    lay = two_systems(tmp_path, cli, write_yaml)
    layout = load_layout(lay)
    _, legend = build_model(layout_scene(layout, str(lay)), [layout])
    systems = [(i.label, i.colour) for i in legend if i.label not in ("hanger", "no support")]
    assert systems[2:] == [("water", SYSTEM_COLOURS["water"]), ("drainage", SYSTEM_COLOURS["drainage"])]
    out = tmp_path / "two.glb"
    assert cli("render", lay, "--out", out).exit_code == 0
    assert trimesh.load(out, force="scene").graph.nodes_geometry  # trimesh reads it
    colour = {n: c for n, c in glb_colours(out).items() if n.startswith("pipe_")}
    assert colour == {"pipe_astar_w1": SYSTEM_COLOURS["water"][:3], "pipe_astar_d1": SYSTEM_COLOURS["drainage"][:3]}
    assert len({c[:3] for c in SYSTEM_COLOURS.values()}) == len(SYSTEM_COLOURS)  # every system its own colour


def test_labels_tag_each_pipe_in_a_top_view(cli, write_yaml, tmp_path):
    from PIL import Image

    from pipetool.layout import layout_scene, load_layout
    from pipetool.render import build_model, view_size

    lay = two_systems(tmp_path, cli, write_yaml)
    size = (480, 320)
    imgs = {}
    for labels in (False, True):
        out = tmp_path / f"l{labels}.png"
        r = cli("render", lay, "--out", out, "--view", "top", "--size", "480x320", *(["--labels"] if labels else []))
        assert r.exit_code == 0, r.output
        imgs[labels] = np.asarray(Image.open(out).convert("RGB")).astype(int)
    changed = np.abs(imgs[True] - imgs[False]).sum(axis=2) > 60
    layout = load_layout(lay)
    _, legend = build_model(layout_scene(layout, str(lay)), [layout])
    inner = view_size(size, legend, title=False)  # the legend column on the left, the model beside it
    offset = np.array([size[0] - inner[0], size[1] - inner[1]])
    assert offset[0] > 0 and offset[1] == 0
    pose = camera_pose((2.0, 1.2, 0.6), "top", YFOV, inner[0] / inner[1])
    for r in load_layout(lay).routes:  # a tag at the middle of each pipe's longest run, and nowhere else
        pts = np.asarray(r.points)
        k = int(np.argmax(np.linalg.norm(np.diff(pts, axis=0), axis=1)))
        x, y = project(pose, (pts[k] + pts[k + 1]) / 2, YFOV, inner)[0] + offset
        assert changed[int(y) - 4:int(y) + 5, int(x) - 4:int(x) + 5].any(), r.pipe
    assert changed.sum() < 0.05 * changed.size
    # The legend has a column of its own: below its entries, and right of them, nothing but white.
    strip = imgs[True][:, :offset[0]]
    entries = int(max(12, size[1] // 48) * (0.5 + 1.5 * len(legend)))
    assert (strip[entries:] == 255).all() and (strip[:, int(strip.shape[1] * 0.9):] == 255).all()
    r = cli("render", lay, "--out", tmp_path / "x.glb", "--labels")
    assert r.exit_code == 2 and "--labels" in r.stderr and not (tmp_path / "x.glb").exists()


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
    colour = glb_colours(out).get
    assert colour(pipes[0]) == PIPE_COLOURS[0][:3] and colour(pipes[1]) == PIPE_COLOURS[1][:3]  # 2nd translucent
    lo, hi = geom["floor"].bounds
    assert np.allclose(hi[:2] - lo[:2], [1.0, 0.6])  # metres


def test_render_errors(cli, routed, write_yaml, tmp_path):
    p, a, _ = routed
    r = cli("render", a, "--out", tmp_path / "x.jpg")
    assert r.exit_code == 2 and r.stderr == f"Error: --out: {tmp_path / 'x.jpg'} must end in .png, .glb or .html\n"
    for size in ("big", "160x120", "319x240", "320x239"):
        r = cli("render", a, "--out", tmp_path / "x.png", "--size", size)
        assert r.exit_code == 2 and "320 to 8192 wide and 240 to 8192 high" in r.stderr, size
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
