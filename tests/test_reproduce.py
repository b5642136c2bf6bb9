"""`make reproduce` end to end on three rooms, into a temporary folder, and a second run that redoes nothing.

It runs the Makefile's chain with the pipetool this test runs under (NO_SETUP=1, PIPETOOL and PY given), so
the suite never creates a virtual environment or installs anything."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(shutil.which("make") is None, reason="needs make")


def test_reproduce_smoke(tmp_path):
    pipetool = Path(sys.executable).with_name("pipetool")
    assert pipetool.exists(), f"{pipetool}: the suite runs under an installed pipetool (make test installs it)"
    # JOBS=1: three rooms route faster in the command than in two pool workers that each start pipetool (the
    # pool itself is tested in test_hostile.py and test_cli.py).
    args = ["make", "-C", str(ROOT), "reproduce", "N=3", "JOBS=1", f"WORK={tmp_path}", "NO_SETUP=1",
            f"PIPETOOL={pipetool}", f"PY={sys.executable}"]
    r = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    renders = tmp_path / "renders"
    table = (renders / "table2.md").read_text()
    assert table.count("\n| ") == 1 + 9 and table.count("\n|---") == 1  # header, nine rows; separator
    for method in ("Dijkstra", "A*", "DRL"):
        assert f"| {method} | 1, 2, 3 |" in table
    assert "The paper's:" in table and "Ours:" in table
    csv_rows = (renders / "table2.csv").read_text().splitlines()
    assert csv_rows[0].startswith("algorithm,constraint,routes,success,length") and len(csv_rows) == 10
    assert (renders / "figure2.png").stat().st_size > 10_000
    assert (renders / "figure3.png").stat().st_size > 10_000
    assert len(list(renders.glob("room_*_*.png"))) == 9
    # The Figure 3 room in the interactive view, every method's route under the main constraint.
    view = (renders / "figure3.html").read_text()
    room = next(renders.glob("room_*_drl_length.png")).name[: -len("_drl_length.png")]
    assert f"Figure 3's room, {room}: DRL, A*, Dijkstra (length+elbow+install)" in view
    again = subprocess.run(["make", "-n", *args[1:]], capture_output=True, text=True, timeout=60)
    assert again.returncode == 0
    assert "pipetool" not in again.stdout, again.stdout  # nothing to regenerate: only the final `cat`


@pytest.mark.parametrize("target", ["demo-networks", "demo-order", "demo-ifc"])
def test_demos_draw_into_renders_only_with_the_default_demo_folder(tmp_path, target):
    """DEMO=elsewhere must not replace the README's pictures in renders/: they go under DEMO then."""
    def plan(*extra):
        r = subprocess.run(["make", "-C", str(ROOT), "-n", "-B", target, "NO_SETUP=1", "PIPETOOL=pipetool", "PY=python",
                            "IFC_MODEL=Makefile", *extra], capture_output=True, text=True, timeout=60)
        assert r.returncode == 0, r.stderr
        return [line for line in r.stdout.splitlines() if " render " in line]

    assert plan() and all("--out renders/" in line for line in plan())
    elsewhere = plan(f"DEMO={tmp_path}")
    assert elsewhere and all(f"--out {tmp_path}/" in line and "renders/" not in line for line in elsewhere)
