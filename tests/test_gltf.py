"""GLB output as glTF viewers read it: Y-up, in metres, every vertex and index bufferView with its target, and
the Khronos glTF validator (npm `gltf-validator`, installed by `make test` into build/node) reporting
nothing: no error, warning, info or hint."""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import tiny_scene

ROOT = Path(__file__).resolve().parents[1]
VALIDATOR = ROOT / "build" / "node" / "node_modules" / "gltf-validator"
SCRIPT = Path(__file__).parent / "tools" / "gltf_validate.js"


def _json(path: Path) -> dict:
    data = path.read_bytes()
    n, _ = struct.unpack_from("<II", data, 12)
    return json.loads(data[20:20 + n])


@pytest.fixture
def glb(cli, write_yaml, tmp_path) -> Path:
    p = write_yaml(tiny_scene(pipes=[{"id": "p1", "start": [0.0, 0.15, 0.25], "end": [1.0, 0.15, 0.25]},
                                     {"id": "p2", "start": [0.0, 0.45, 0.15], "end": [1.0, 0.45, 0.35],
                                      "diameter": 0.1}]))
    lay = tmp_path / "l.layout.yaml"
    assert cli("route", p, "--out", lay).exit_code == 0
    out = tmp_path / "x.glb"
    r = cli("render", lay, "--out", out)
    assert r.exit_code == 0, r.output
    return out


def test_glb_is_y_up_with_buffer_view_targets(glb):
    import trimesh

    doc = _json(glb)
    root = doc["nodes"][doc["scenes"][0]["nodes"][0]]
    assert doc["scenes"][0]["nodes"] == [len(doc["nodes"]) - 1] and root["rotation"] == pytest.approx(
        [-0.5 ** 0.5, 0, 0, 0.5 ** 0.5])
    assert sorted(root["children"]) == list(range(len(doc["nodes"]) - 1))
    for mesh in doc["meshes"]:
        for prim in mesh["primitives"]:
            for acc in prim["attributes"].values():
                assert doc["bufferViews"][doc["accessors"][acc]["bufferView"]]["target"] == 34962
            assert doc["bufferViews"][doc["accessors"][prim["indices"]]["bufferView"]]["target"] == 34963
            assert doc["accessors"][prim["indices"]]["componentType"] == 5123  # 16-bit: every mesh here is small
    # Read back with the root's rotation applied: the 0.5 m room height runs along +y and its 0.6 m depth along
    # -z (the port markers stick out of the room along x only).
    scene = trimesh.load(glb, force="scene")
    # The same meshes as trimesh's own export, whose indices are 32-bit.
    from pipetool.layout import layout_scene, load_layout
    from pipetool.render import build_model

    lay = load_layout(glb.with_name("l.layout.yaml"))
    raw = trimesh.load(trimesh.util.wrap_as_stream(build_model(layout_scene(lay, str(glb)), [lay])[0].export(
        file_type="glb")), file_type="glb", force="scene")
    assert set(raw.geometry) == set(scene.geometry)
    for name, mesh in raw.geometry.items():
        assert np.array_equal(mesh.faces, scene.geometry[name].faces), name
    lo, hi = scene.bounds
    assert np.allclose([lo[1], hi[1], lo[2], hi[2]], [0.0, 0.5, -0.6, 0.0], atol=0.03)


def test_khronos_validator_finds_nothing(glb):
    if not (VALIDATOR / "package.json").exists() or shutil.which("node") is None:
        pytest.skip("the Khronos glTF validator is not installed (make test installs it with npm into build/node)")
    r = subprocess.run(["node", str(SCRIPT), str(glb)], capture_output=True, text=True, timeout=60,
                       env={"NODE_PATH": str(VALIDATOR.parent), "PATH": "/usr/bin:/bin"})
    assert r.returncode == 0, r.stderr
    report = json.loads(r.stdout)
    assert (report["errors"], report["warnings"], report["infos"], report["hints"]) == (0, 0, 0, 0), report["messages"]


PLAIN_PAGE = """<!doctype html><html><body style="margin:0;background:#fff">
<canvas id="c" width="480" height="360"></canvas>
<script>{bundle}</script>
<script>
// A plain three.js scene: GLTFLoader, one ambient light, an orthographic camera. None of pipetool's viewer.
const {{ THREE, GLTFLoader }} = globalThis.PIPETOOL_THREE;
const bytes = Uint8Array.from(atob("{glb}"), (c) => c.charCodeAt(0));
const renderer = new THREE.WebGLRenderer({{ canvas: document.getElementById("c"), preserveDrawingBuffer: true }});
renderer.setClearColor(0xffffff);
const scene = new THREE.Scene();
scene.add(new THREE.AmbientLight(0xffffff, Math.PI));  // irradiance pi: a Lambertian surface shows its base colour
new GLTFLoader().parse(bytes.buffer, "", (gltf) => {{
  scene.add(gltf.scene);
  const box = new THREE.Box3().setFromObject(gltf.scene);
  const c = box.getCenter(new THREE.Vector3()), s = box.getSize(new THREE.Vector3());
  const view = "{view}";
  const w = (view === "top" ? s.x : s.x) * 0.55, h = (view === "top" ? s.z : s.y) * 0.55;
  const cam = new THREE.OrthographicCamera(-w, w, h, -h, 0.01, 1000);
  if (view === "top") {{ cam.position.set(c.x, box.max.y + 10, c.z); cam.up.set(0, 0, -1); }}
  else {{ cam.position.set(c.x, c.y, box.max.z + 10); }}  // the front: from the scene's -y side
  cam.lookAt(c);
  renderer.render(scene, cam);
  document.documentElement.dataset.ready = "1";
}}, (e) => {{ document.documentElement.dataset.error = String(e); }});
</script></body></html>"""


def test_a_plain_three_js_page_shows_the_glb_in_the_legend_colours(cli, write_yaml, tmp_path):
    """GLTFLoader and an ambient light, nothing of ours: each pipe shows in its system's colour (the PNG's and
    the legend's), not the tan of sRGB bytes read as linear nor the black of a metallic default; from the front
    the pipes show through the room's translucent wall."""
    import base64
    import io

    from test_viewer import _chromium

    exe = _chromium()
    sync_playwright = pytest.importorskip("playwright.sync_api").sync_playwright
    from PIL import Image

    from pipetool.render import SYSTEM_COLOURS, WALL_COLOUR

    pipes = [{"id": s, "start": [0.0, y, z], "end": [3.0, y, z], "system": s}
             for s, y, z in (("water", 0.45, 0.25), ("heating", 1.05, 0.55), ("gas", 1.55, 0.85))]
    p = write_yaml({"format": "pipetool/scene-1", "name": "three", "cell": 0.1, "room": [3.0, 2.0, 1.2],
                    "obstacles": [], "pipes": pipes})
    lay, out = tmp_path / "l.layout.yaml", tmp_path / "x.glb"
    assert cli("route", p, "--out", lay).exit_code == 0
    assert cli("render", lay, "--out", out).exit_code == 0
    bundle = (ROOT / "pipetool" / "viewer" / "three.bundle.min.js").read_text()
    glb = base64.b64encode(out.read_bytes()).decode()
    shots = {}
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=exe, args=["--enable-unsafe-swiftshader"])
        try:
            for view in ("top", "front"):
                page_path = tmp_path / f"{view}.html"
                page_path.write_text(PLAIN_PAGE.format(bundle=bundle, glb=glb, view=view))
                pg = browser.new_page(viewport={"width": 480, "height": 360})
                pg.goto(page_path.as_uri())
                pg.wait_for_selector("html[data-ready], html[data-error]", timeout=30_000)
                assert pg.get_attribute("html", "data-error") is None, pg.get_attribute("html", "data-error")
                shots[view] = np.asarray(Image.open(io.BytesIO(pg.locator("#c").screenshot())).convert("RGB"))
                pg.close()
        finally:
            browser.close()

    def near(img, rgb, tol=12) -> int:
        return int((np.abs(img.astype(int) - np.asarray(rgb[:3])).max(axis=2) <= tol).sum())

    for s in ("water", "heating", "gas"):  # each pipe, 3 m by 0.1 m, is about 430 x 20 pixels from above
        assert near(shots["top"], SYSTEM_COLOURS[s]) > 2000, (s, near(shots["top"], SYSTEM_COLOURS[s]))
    # From the front the wall at y = 0 (alpha 40 of 255) lies over every pipe: they show through it, blended.
    a = WALL_COLOUR[3] / 255
    for s in ("water", "heating", "gas"):
        seen = (1 - a) * np.asarray(SYSTEM_COLOURS[s][:3]) + a * np.asarray(WALL_COLOUR[:3])
        assert near(shots["front"], seen, tol=25) > 2000, s
