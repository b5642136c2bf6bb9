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
