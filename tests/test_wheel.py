"""Packaging (issue 10): a wheel built from the checkout, installed into a fresh virtual environment outside
it, runs `--version`, `--help` and `route --method drl` with the models it ships. Nothing is downloaded: the
wheel is built without build isolation, and the new environment borrows this one's dependencies through a
path entry (which does not activate this environment's editable install of pipetool)."""

from __future__ import annotations

import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from pipetool import __version__

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("wheel")
    # Built from a copy of the sources: setuptools builds in ./build, and two test workers building in the
    # checkout at once (xdist may give this module's tests to both) would collide there.
    src = d / "src"
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(".venv", ".git", "build", "*.egg-info", "layouts",
                                                             "scenes", "renders", "demo", "__pycache__", "*.ckpt.zip",
                                                             ".hypothesis", ".pytest_cache", "models"))
    shutil.copytree(ROOT / "pipetool" / "models", src / "pipetool" / "models",
                    ignore=shutil.ignore_patterns("*.ckpt.zip", "*.run.log.csv"))
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
                        "-q", "-w", str(d / "dist"), str(src)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    wheel = next((d / "dist").glob("pipetool-*.whl"))
    venv = d / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    r = subprocess.run([sys.executable, "-m", "pip", "--python", str(venv / "bin" / "python"), "install", "-q",
                        "--no-deps", "--no-index", str(wheel)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    site = Path(subprocess.run([str(venv / "bin" / "python"), "-c", "import sysconfig; print(sysconfig.get_path("
                                "'purelib'))"], capture_output=True, text=True, check=True).stdout.strip())
    (site / "_borrowed_deps.pth").write_text(sysconfig.get_path("purelib") + "\n")
    _share_kernel_cache(site / "pipetool")
    return d


def _share_kernel_cache(installed: Path) -> None:
    """Give the installed copy the checkout's numba cache, so that its commands load the kernels instead of
    compiling them all again (15-20 s: compiling is every other test's business, not packaging's). numba takes
    a cached kernel when the source file's modification time and size match its index: the installed sources
    are the checkout's bytes, so they get the checkout's times too."""
    import os

    for cache in (ROOT / "pipetool").rglob("__pycache__"):
        rel = cache.parent.relative_to(ROOT / "pipetool")
        kernels = list(cache.glob("*.nb[ic]"))
        if not kernels or not (installed / rel).is_dir():
            continue
        (installed / rel / "__pycache__").mkdir(exist_ok=True)
        for f in kernels:
            shutil.copy2(f, installed / rel / "__pycache__" / f.name)
        for src in cache.parent.glob("*.py"):
            there = installed / rel / src.name
            if there.exists() and there.read_bytes() == src.read_bytes():
                st = src.stat()
                os.utime(there, ns=(st.st_atime_ns, st.st_mtime_ns))


def _run(d: Path, *args: str) -> subprocess.CompletedProcess:
    work = d / "work"
    work.mkdir(exist_ok=True)
    return subprocess.run([str(d / "venv" / "bin" / "pipetool"), *args], cwd=work, capture_output=True, text=True,
                          timeout=300)


def test_the_wheel_ships_the_models_as_data(installed):
    wheel = next((installed / "dist").glob("pipetool-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    for preset in ("length", "length+elbow", "length+elbow+install"):
        assert f"pipetool/models/drl-{preset}.zip" in names
    assert not [n for n in names if n.startswith(("tests/", "benchmarks/"))]
    for part in ("three.bundle.min.js", "THREE-LICENSE", "viewer.js", "viewer.css", "__init__.py"):
        assert f"pipetool/viewer/{part}" in names


def test_installed_wheel_runs_outside_the_checkout(installed):
    py = installed / "venv" / "bin" / "python"
    where = subprocess.run([str(py), "-c", "import pipetool; print(pipetool.__file__)"], cwd=installed,
                           capture_output=True, text=True, check=True).stdout.strip()
    assert where.startswith(str(installed / "venv")), where
    r = _run(installed, "--version")
    assert r.returncode == 0 and r.stdout == f"pipetool {__version__}\n"
    r = _run(installed, "--help")
    assert r.returncode == 0 and "route" in r.stdout and "train" in r.stdout
    assert _run(installed, "gen", "--n", "1", "--seed", "7", "--out", "scenes").returncode == 0
    r = _run(installed, "route", "scenes/room_0000.yaml", "--method", "drl", "--out", "drl.layout.yaml")
    assert r.returncode == 0, r.stderr
    assert "routed 1/1 pipe(s)" in r.stderr
    r = _run(installed, "score", "drl.layout.yaml", "--json")
    assert r.returncode == 0 and '"status": "routed"' in r.stdout
    # The HTML view's parts (three.js, its licence, the viewer's script and style) are package data.
    r = _run(installed, "render", "drl.layout.yaml", "--out", "view.html")
    assert r.returncode == 0, r.stderr
    page = (installed / "work" / "view.html").read_text()
    assert "PIPETOOL_THREE" in page and "pipetoolViewer" in page and "Permission is hereby granted" in page
