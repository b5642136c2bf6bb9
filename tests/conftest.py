from __future__ import annotations

import os

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")  # before any test module imports pyrender or OpenGL

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
import yaml  # noqa: E402
from typer.testing import CliRunner  # noqa: E402

from pipetool.cli import app  # noqa: E402


def tiny_scene(**over) -> dict:
    """A 1.0 x 0.6 x 0.5 m room with one column and a pipe from wall x=0 to wall x=X."""
    doc = {
        "format": "pipetool/scene-1",
        "name": "tiny",
        "cell": 0.1,
        "room": [1.0, 0.6, 0.5],
        "obstacles": [{"kind": "column", "min": [0.4, 0.0, 0.0], "max": [0.6, 0.3, 0.5]}],
        "pipes": [{"id": "p1", "start": [0.0, 0.15, 0.25], "end": [1.0, 0.15, 0.25], "diameter": 0.1}],
    }
    doc.update(over)
    return doc


@pytest.fixture
def write_yaml(tmp_path: Path):
    def write(doc, name: str = "scene.yaml") -> Path:
        p = tmp_path / name
        p.write_text(doc if isinstance(doc, str) else yaml.safe_dump(doc, sort_keys=False))
        return p

    return write


class Run:
    def __init__(self):
        self.runner = CliRunner()

    def __call__(self, *args: str):
        return self.runner.invoke(app, [str(a) for a in args], catch_exceptions=False)


@pytest.fixture
def cli() -> Run:
    return Run()
