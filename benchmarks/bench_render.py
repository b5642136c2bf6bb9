"""Render timing: one generated room with two overlaid layouts, PNG 1280x960 and GLB, after start-up.

Medians of 5 renders in one process (the first, which creates the OSMesa context, is reported apart).
Writes benchmarks/results/bench_render.json.
"""

from __future__ import annotations

import json
import statistics
import tempfile
import time
from pathlib import Path

import pipetool.render as R
from pipetool.methods import make_solver
from pipetool.objective import PRESETS
from pipetool.generate import generate_room
from pipetool.router import route_scene

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    scene = generate_room(2024, 0)
    layouts = [route_scene(scene, make_solver(m), PRESETS["length+elbow+install"], "x.yaml") for m in ("astar", "dijkstra")]
    png, glb = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(6):
            t0 = time.perf_counter()
            model, legend = R.build_model(scene, layouts, ["astar", "dijkstra"])
            R.render_png(model, legend, scene.room, Path(tmp) / "x.png", (1280, 960), "iso")
            png.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            model, _ = R.build_model(scene, layouts, ["astar", "dijkstra"])
            R.save_glb(model, Path(tmp) / "x.glb")
            glb.append(time.perf_counter() - t0)
    res = {"png_first_s": png[0], "png_median_s": statistics.median(png[1:]), "glb_median_s": statistics.median(glb),
           "size": [1280, 960], "obstacles": len(scene.obstacles)}
    (ROOT / "benchmarks" / "results" / "bench_render.json").write_text(json.dumps(res, indent=2) + "\n")
    print(f"render one room ({len(scene.obstacles)} obstacles, 2 layouts) to PNG 1280x960: median "
          f"{res['png_median_s']:.2f} s (first, with the OSMesa context: {res['png_first_s']:.2f} s); "
          f"GLB: {res['glb_median_s']:.2f} s")


if __name__ == "__main__":
    main()
