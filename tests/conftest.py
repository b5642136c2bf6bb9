from __future__ import annotations

import os

os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")  # before any test module imports pyrender or OpenGL
# Test clusters' nodes, and their drivers, on the loopback address only (Ray reads this when it is imported).
os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"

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
        return self.runner.invoke(app, [str(a) for a in args], catch_exceptions=False, prog_name="pipetool")


@pytest.fixture
def cli() -> Run:
    return Run()


@pytest.fixture(scope="session")
def ray_cluster():
    """A real two-node Ray cluster on this machine (ray.cluster_utils.Cluster: a head and a worker node, one CPU
    each, on the loopback address), with this process connected as its driver; shut down after the session.
    Tests that use it are marked xdist_group("ray"), so one test worker starts it."""
    ray = pytest.importorskip("ray", reason="Ray is not installed (make installs pipetool[ray])")
    from ray.cluster_utils import Cluster

    os.environ.setdefault("RAY_DEDUP_LOGS", "0")
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 1, "node_ip_address": "127.0.0.1",
                                                            "include_dashboard": False})
    cluster.add_node(num_cpus=1, node_ip_address="127.0.0.1")
    cluster.wait_for_nodes()
    ray.init(address=cluster.address, log_to_driver=False, _node_ip_address="127.0.0.1")
    try:
        yield cluster
    finally:
        ray.shutdown()
        cluster.shutdown()


def assert_same_on_one_and_two_threads(monkeypatch, scene, weights, label=None) -> None:
    """route_scene's layout of `scene` with A* on one thread and on two (the lone routes side by side, the
    search one pipe ahead) has the same routes."""
    import pipetool.router as router
    from pipetool.methods import make_solver

    layouts = []
    for threads in (1, 2):
        monkeypatch.setattr(router, "workers", lambda threads=threads: threads)
        layouts.append(router.route_scene(scene, make_solver("astar"), weights, "x"))
    one, two = ([(r.pipe, r.status, None if r.cells is None else r.cells.tolist()) for r in lay.routes]
                for lay in layouts)
    assert one == two, label


def pytest_configure(config):
    """With test workers (-n): compile numba's kernels into its cache first, in two processes side by side
    (tests/tools/warm_kernels.py), so that the workers and the commands they start load them instead of each
    compiling them again. Nothing to do on a warm cache but start-up; PIPETOOL_NO_WARM=1 skips it."""
    import subprocess
    import sys

    if hasattr(config, "workerinput") or not getattr(config.option, "numprocesses", None):
        return
    if os.environ.get("PIPETOOL_NO_WARM") == "1" or _kernels_cached():
        return
    tool = Path(__file__).parent / "tools" / "warm_kernels.py"
    chains = [subprocess.Popen([sys.executable, str(tool), chain]) for chain in ("rooms", "learned")]
    for p in chains:
        p.wait()


def _kernels_cached() -> bool:
    """Whether numba's cache beside the sources was written after the last change to any module with kernels
    (a fresh clone has none): then the workers only load kernels, and warming would cost its start-ups."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return False
    pkg = Path(__file__).resolve().parents[1] / "pipetool"
    sources = [p.stat().st_mtime for p in pkg.rglob("*.py") if "numba.njit" in p.read_text()]
    index = [p.stat().st_mtime for p in pkg.rglob("__pycache__/*.nbi")]
    return bool(index) and max(index) >= max(sources)
