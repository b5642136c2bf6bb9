"""Write tests/golden/golden.json: tiny scenes with their optimal cost and the (length, elbows, installation
sum) of every optimal route, per preset, found by brute force (tests/bruteforce.py), never by the routers.

    .venv/bin/python tests/golden/make_golden.py
"""

from __future__ import annotations

import json
import random
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from bruteforce import install_distance, optimal_routes  # noqa: E402

from pipetool.grid import blocked_grid, pipe_ports  # noqa: E402
from pipetool.objective import PRESETS  # noqa: E402
from pipetool.occupancy import usable_cells  # noqa: E402
from pipetool.scene import OBSTACLE_KINDS, SUPPORT_KINDS, scene_from_dict  # noqa: E402

N_SCENES = 24


def random_scene(rng: random.Random, n: int) -> dict:
    nx, ny, nz = rng.randint(4, 6), rng.randint(3, 4), rng.randint(2, 3)
    obstacles = []
    for _ in range(rng.randint(0, 3)):
        lo = [rng.randint(1, nx - 2), rng.randint(0, ny - 1), rng.randint(0, nz - 1)]
        hi = [min(lo[0] + rng.randint(1, 2), nx - 1), min(lo[1] + rng.randint(1, 2), ny), min(lo[2] + rng.randint(1, 2), nz)]
        obstacles.append({"kind": rng.choice(OBSTACLE_KINDS), "min": [v / 10 for v in lo], "max": [v / 10 for v in hi]})
    kinds = [k for k in SUPPORT_KINDS if rng.random() < 0.4] or ["wall"]
    if n % 4 == 0:
        kinds = ["column", "beam", "wall"]
    sy, sz, ey, ez = (rng.randint(0, ny - 1), rng.randint(0, nz - 1), rng.randint(0, ny - 1), rng.randint(0, nz - 1))
    pipe = {"id": "p", "start": [0.0, (sy + 0.5) / 10, (sz + 0.5) / 10], "end": [nx / 10, (ey + 0.5) / 10, (ez + 0.5) / 10]}
    if n % 3 == 1:  # an interior end with a required heading
        pipe["end"] = [(nx - 1.5) / 10, (ey + 0.5) / 10, (ez + 0.5) / 10]
        pipe["end_dir"] = rng.choice(["+x", "-y", "+y", "+z", "-z"])
    return {"format": "pipetool/scene-1", "name": f"golden_{n:02d}", "cell": 0.1, "room": [nx / 10, ny / 10, nz / 10],
            "supports": kinds, "obstacles": obstacles, "pipes": [pipe]}


def solve(doc: dict):
    scene = scene_from_dict(doc)
    ports = [pipe_ports(scene, p) for p in scene.pipes]
    usable = usable_cells(blocked_grid(scene), ports, 0)
    d = install_distance(scene)
    out = {}
    for name, w in PRESETS.items():
        r = optimal_routes(usable, d, *ports[0], w)
        if r is None:
            return None
        out[name] = {"cost": round(r[0], 6), "optima": sorted(list(t) for t in r[1])}
    return out


def main() -> None:
    rng = random.Random(20261214)
    table = []
    while len(table) < N_SCENES:
        doc = random_scene(rng, len(table))
        try:
            expected = solve(doc)
        except Exception as e:  # an invalid draw (a port in an obstacle), or too many routes: draw again
            print(f"skipped: {e}", file=sys.stderr)
            continue
        if expected is None:
            continue
        table.append({"scene": doc, "expected": expected})
        print(f"{doc['name']}: {expected['length+elbow+install']['cost']}", file=sys.stderr)
    (HERE / "golden.json").write_text(json.dumps(table, indent=1) + "\n")


if __name__ == "__main__":
    main()
