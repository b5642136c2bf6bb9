"""Compile pipetool's numba kernels into numba's cache before the test workers start (tests/conftest.py runs
this, two chains side by side, in the controlling process only).

On a fresh clone numba's cache is empty, and every test worker, every `pipetool` a test starts and every Ray
worker compiles the kernels it meets for itself until one of them has written them: the same kernels compiled
several times over on two cores. Run once here, the suite then loads them. Each chain is a few small runs of
the CLI that meet the kernels the suite's tests do (a run that meets none loads nothing and costs its start-up
only); a kernel a chain misses is compiled by the first test that needs it, as before.

    python tests/tools/warm_kernels.py rooms|learned    # one chain
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

BIG = {
    "format": "pipetool/scene-1", "name": "warm-big", "cell": 0.1, "room": [40.0, 8.0, 3.0],
    "obstacles": [{"kind": "column", "min": [20.0, 0.0, 0.0], "max": [20.4, 6.0, 3.0]}],
    "pipes": [{"id": "w", "start": [0.0, 1.05, 2.55], "end": [40.0, 7.05, 2.55], "diameter": 0.1},
              {"id": "d", "start": [0.0, 3.05, 2.85], "end": [40.0, 5.05, 1.05], "diameter": 0.1,
               "system": "drainage", "min_slope": 0.01}],
}


def _pipetool(*args: str, cwd: Path) -> None:
    # Exit 3 (a pipe not routed) still compiled what it met; anything else is the suite's to report.
    subprocess.run([sys.executable, "-m", "pipetool", *args], cwd=cwd, capture_output=True, timeout=600)


def rooms(d: Path) -> None:
    """The exact searches: rooms with several pipes, drainage and networks (astar, dijkstra, both trees), and
    a grid over the corridor's size with a drainage pipe."""
    _pipetool("gen", "--n", "1", "--seed", "3", "--pipes", "2", "--networks", "1", "--terminals", "3", "--out", "s",
              cwd=d)
    for method in ("astar", "dijkstra"):
        _pipetool("route", "s/room_0000.yaml", "--method", method, "--out", f"{method}.layout.yaml", cwd=d)
    _pipetool("route", "s/room_0000.yaml", "--tree", "fast", "--out", "fast.layout.yaml", cwd=d)
    (d / "big.yaml").write_text(yaml.safe_dump(BIG, sort_keys=False))
    _pipetool("route", "big.yaml", "--out", "big.layout.yaml", "--weights", "length+elbow+install", cwd=d)


def learned(d: Path) -> None:
    """The learned router (its guide, features and beam) on a paper room and a room with several pipes, and
    scoring and rendering of them."""
    _pipetool("gen", "--n", "1", "--seed", "4", "--out", "p", cwd=d)
    _pipetool("gen", "--n", "1", "--seed", "5", "--pipes", "3", "--out", "m", cwd=d)
    for scene in ("p", "m"):
        _pipetool("route", f"{scene}/room_0000.yaml", "--method", "drl", "--out", f"{scene}.layout.yaml", cwd=d)
        _pipetool("score", f"{scene}.layout.yaml", cwd=d)
    _pipetool("render", "m.layout.yaml", "--out", "m.glb", cwd=d)


def main(chain: str) -> None:
    with tempfile.TemporaryDirectory(prefix="pipetool-warm-") as tmp:
        {"rooms": rooms, "learned": learned}[chain](Path(tmp))


if __name__ == "__main__":
    main(sys.argv[1])
