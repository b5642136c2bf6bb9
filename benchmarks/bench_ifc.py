"""`make bench-ifc`: a real building. Imports Level 2 of the shared HHS office model (IFC2X3, millimetres) at
0.1 m in fresh processes (time and peak memory, median of 3), then routes the 10 pipes of
examples/hhs-office-level2-ports.yaml across it with astar and checks the result with the scorer.
Writes benchmarks/results/bench_ifc.json. Imports on one core; routing on the cores the process may use
(at most 4).
"""

from __future__ import annotations

import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT.parent / "shared" / "data" / "ifc" / "hhs-office-construction.ifc"
PORTS = ROOT / "examples" / "hhs-office-level2-ports.yaml"

_CHILD = r"""
import json, os, sys, time
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
t = time.perf_counter()
from pipetool.ifc import import_storey, load_ports
from pipetool.scene import save_scene
pipes, coords = load_ports(sys.argv[2])
scene, s = import_storey(sys.argv[1], "Level 2", cell=0.1, pipes=pipes, coords=coords)
save_scene(scene, sys.argv[3])
wall = time.perf_counter() - t
print(json.dumps({"import_s": s.seconds, "wall_s_with_imports": wall, "peak_rss_mib": s.peak_mib,
                  "shape": s.shape, "boxes": s.boxes, "voxel_error": s.voxel_error,
                  "elements": dict(s.elements)}))
"""

_ROUTE = r"""
import json, os, sys, time
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
from pipetool.methods import make_solver
from pipetool.objective import PRESETS
from pipetool.router import route_scene
from pipetool.scene import load_scene
from pipetool.scoring import score_routes
from pipetool.solvers.exact import _warm
import numpy
_warm(); _warm(numpy.int64)
scene = load_scene(sys.argv[1])
t = time.perf_counter()
lay = route_scene(scene, make_solver("astar"), PRESETS["length+elbow+install"], sys.argv[1])
el = time.perf_counter() - t
scores = score_routes(scene, lay)
hwm = [int(l.split()[1]) / 1024 for l in open("/proc/self/status") if l.startswith("VmHWM:")][0]
print(json.dumps({"route_s": el, "routed": sum(r.routed for r in lay.routes), "pipes": len(lay.routes),
                  "clash_free": all(s.status != "invalid" for s in scores), "peak_rss_mib": hwm,
                  "iterations": lay.iterations}))
"""


def main() -> None:
    if not MODEL.exists():
        sys.exit(f"error: {MODEL} not found")
    env = dict(os.environ, NUMBA_NUM_THREADS="1")
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        scene = Path(tmp) / "level2.yaml"
        for i in range(3):
            r = subprocess.run([sys.executable, "-c", _CHILD, str(MODEL), str(PORTS), str(scene)], capture_output=True,
                               text=True, check=True, env=env, cwd=ROOT)
            runs.append(json.loads(r.stdout))
            last = runs[-1]
            print(f"  import {i + 1}/3: {last['import_s']:.1f} s, {last['peak_rss_mib']:.0f} MiB", file=sys.stderr)
        r = subprocess.run([sys.executable, "-c", _ROUTE, str(scene)], capture_output=True, text=True, check=True,
                           env=env, cwd=ROOT)
        route = json.loads(r.stdout)
    res = {"model": MODEL.name, "storey": "Level 2", "cell_m": 0.1,
           "import_median_s": statistics.median(r["import_s"] for r in runs),
           "import_peak_rss_mib_max": max(r["peak_rss_mib"] for r in runs),
           "grid": runs[0]["shape"], "boxes": runs[0]["boxes"], "voxel_error": runs[0]["voxel_error"],
           "elements": runs[0]["elements"], "imports": runs, "route_10_pipes": route}
    out = ROOT / "benchmarks" / "results" / "bench_ifc.json"
    out.write_text(json.dumps(res, indent=2) + "\n")
    g = res["grid"]
    print(f"import Level 2 at 0.1 m: median {res['import_median_s']:.1f} s, peak "
          f"{res['import_peak_rss_mib_max']:.0f} MiB; grid {g[0]} x {g[1]} x {g[2]}, {res['boxes']} boxes, "
          f"voxel error {res['voxel_error']}")
    print(f"10 pipes with astar: {route['routed']}/{route['pipes']} routed in {route['route_s']:.1f} s, clash-free: "
          f"{route['clash_free']}, peak {route['peak_rss_mib']:.0f} MiB")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
