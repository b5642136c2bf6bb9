"""`make bench-storey`: a whole storey (issue 13). Imports Level 2 of the shared HHS office model (657 x 539 x
32 cells of 0.1 m), places N pipes across it with generate.storey_pipes (ports on the four side faces and
beside columns; a fifth drainage at a 1 % min_slope; diameters 0.05-0.2 m; heating with 0.05 m clearance),
routes them with astar under the default weights in a fresh process per N, and checks the layout with the
scorer. Also times one 1 % drainage pipe across the storey. Prints how time and memory grow with N and
writes benchmarks/results/bench_storey.json.

  python benchmarks/bench_storey.py [--pipes 10,100,300] [--limit-s 900] [--cap-gib 12]

A run over --limit-s seconds, or over --cap-gib of resident memory (watched from outside), is stopped and
reported as such.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT.parent / "shared" / "data" / "ifc" / "hhs-office-construction.ifc"

_ROUTE = r"""
import json, sys, time
from pipetool.generate import storey_pipes
from pipetool.methods import make_solver
from pipetool.objective import DEFAULT_PRESET, PRESETS
from pipetool.router import route_scene
from pipetool.scene import load_scene, save_scene
from pipetool.scoring import score_routes
from pipetool.solvers.exact import _warm, _warm_slope
import numpy
for dt in (numpy.int32, numpy.int64):
    _warm(dt); _warm_slope(dt)
base, n, out = load_scene(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
if n > 0:
    scene = storey_pipes(base, n, seed=0)
else:  # one 1 % drainage pipe across the storey, from the west face near the top to the east face
    from dataclasses import replace
    from pipetool.scene import Pipe
    X, Y, Z = base.room
    pipe = Pipe(id="drain", start=(0.0, round(Y * 0.37, 1) + 0.05, round(Z - 0.35, 2)),
                end=(X, round(Y * 0.63, 1) + 0.05, 0.45), diameter=0.1, system="drainage", min_slope=0.01)
    scene = replace(base, pipes=(pipe,))
save_scene(scene, out)
scene = load_scene(out)
import pipetool.router as R
phases = {}
def timed(name, f):
    def wrap(*a, **k):
        t0 = time.perf_counter()
        try:
            return f(*a, **k)
        finally:
            phases[name] = phases.get(name, 0.0) + time.perf_counter() - t0
            print(f"{name}: {phases[name]:.1f} s", file=sys.stderr, flush=True)  # read if the run is stopped
    return wrap
R.SceneProblems = timed("prepare", R.SceneProblems)
R._solo_routes = timed("lone routes", R._solo_routes)
R.negotiate = timed("negotiation", R.negotiate)
R._ripup = timed("rip-up", R._ripup)
t = time.perf_counter()
lay = route_scene(scene, make_solver("astar"), PRESETS[DEFAULT_PRESET], out)
el = time.perf_counter() - t
phases["in order (the rest)"] = el - sum(phases.values())
scores = score_routes(scene, lay)
hwm = [int(l.split()[1]) / 1024 for l in open("/proc/self/status") if l.startswith("VmHWM:")][0]
failed = [r for r in lay.routes if not r.routed]
print(json.dumps({"pipes": len(lay.routes), "routed": len(lay.routes) - len(failed), "route_s": el,
                  "clash_free": all(s.status != "invalid" for s in scores), "peak_rss_mib": hwm,
                  "iterations": lay.iterations, "drainage_sloped": sum(1 for p in scene.pipes if p.min_slope),
                  "falls_continuous": sum(1 for s in scores if s.min_gradient is not None and s.min_gradient > 0),
                  "phases_s": {k: round(v, 2) for k, v in phases.items()},
                  "search_s": [r.metrics.time_s for r in lay.routes if r.routed],
                  "failed": [f"{r.pipe}: {r.reason}" for r in failed][:5]}))
"""


def _rss_mib(pid: int) -> float:
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return 0.0


def run(scene: Path, n: int, tmp: Path, limit_s: float, cap_mib: float) -> dict:
    out = tmp / f"storey_{n}.yaml"
    t = time.perf_counter()
    log = tmp / f"storey_{n}.log"
    with open(log, "w") as err:
        p = subprocess.Popen([sys.executable, "-c", _ROUTE, str(scene), str(n), str(out)], stdout=subprocess.PIPE,
                             stderr=err, text=True, cwd=ROOT)
        peak = 0.0
        while p.poll() is None:
            peak = max(peak, _rss_mib(p.pid))
            if time.perf_counter() - t > limit_s or peak > cap_mib:
                p.kill()
                p.wait()
                why = (f"stopped after {time.perf_counter() - t:.0f} s" +
                       (f" at {peak:.0f} MiB" if peak > cap_mib else ""))
                done = [line.strip() for line in log.read_text().splitlines() if line.strip()]
                return {"pipes": n, "stopped": why, "peak_rss_mib": peak, "phases_done": done}
            time.sleep(0.2)
        stdout = p.communicate()[0]
    stderr = log.read_text()
    if p.returncode != 0:
        return {"pipes": n, "stopped": f"exit {p.returncode}: {stderr.strip().splitlines()[-1:]}"}
    res = json.loads(stdout)
    res["wall_s"] = time.perf_counter() - t
    return res


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--pipes", default="10,100,300")
    ap.add_argument("--limit-s", type=float, default=900.0)
    ap.add_argument("--cap-gib", type=float, default=12.0)
    args = ap.parse_args()
    if not MODEL.exists():
        sys.exit(f"error: {MODEL} not found")
    sys.path.insert(0, str(ROOT))
    from pipetool.ifc import import_storey
    from pipetool.scene import save_scene

    results = {"model": MODEL.name, "storey": "Level 2", "cell_m": 0.1, "cores": os.cpu_count(), "runs": []}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        scene, summary = import_storey(MODEL, "Level 2", cell=0.1)
        save_scene(scene, tmp / "level2.yaml")
        results["grid"] = list(summary.shape)
        for n in [0] + [int(v) for v in args.pipes.split(",")]:
            r = run(tmp / "level2.yaml", n, tmp, args.limit_s, args.cap_gib * 1024)
            results["runs"].append(r)
            what = "one 1 % drainage pipe" if n == 0 else f"{n} pipes"
            if "stopped" in r:
                print(f"{what}: {r['stopped']}; phases finished: {'; '.join(r.get('phases_done', [])) or 'none'}",
                      flush=True)
            elif n == 0:
                print(f"{what} across the storey: {r['routed']}/1 routed, search {r['search_s'][0]:.2f} s, "
                      f"peak {r['peak_rss_mib']:.0f} MiB", flush=True)
            else:
                print(f"{what}: {r['routed']}/{r['pipes']} routed, clash-free {r['clash_free']}, route "
                      f"{r['route_s']:.1f} s (process {r['wall_s']:.1f} s), peak {r['peak_rss_mib']:.0f} MiB, "
                      f"negotiation iterations {r['iterations']}; "
                      + ", ".join(f"{k} {v:.1f} s" for k, v in r["phases_s"].items()), flush=True)
    out = ROOT / "benchmarks" / "results" / "bench_storey.json"
    # Runs of pipe counts not measured this time are kept from the file, marked with the date they were.
    if out.exists():
        try:
            old = json.loads(out.read_text())
        except ValueError:
            old = {}
        done = {r["pipes"] for r in results["runs"]}
        for r in old.get("runs", []):
            if r.get("pipes") not in done:
                r.setdefault("measured", old.get("date", "an earlier run"))
                results["runs"].append(r)
    results["date"] = time.strftime("%Y-%m-%d")
    out.write_text(json.dumps(results, indent=2) + "\n")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
