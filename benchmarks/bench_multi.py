"""`make bench-multi`: many pipes per room, against plain sequential routing.

1. 100 rooms of 10 m x 10 m x 4 m with 10 pipes of mixed systems and diameters (gen --pipes 10): time per
   room, success (every pipe routed), clash-free and drainage checks through the scorer. The same rooms
   routed plainly in file order (no coordination order, no negotiation), and our success on the rooms
   where that fails at least once.
2. The same 100 rooms with their drainage at a 1 % min_slope (where the ports leave height for it).
3. On 10 of the first rooms: our total cost against the best of 20 random orders of plain sequential routing.
4. 30 pipes on a 20 m x 20 m x 4 m floor: time and peak memory (fresh process per room).
Writes benchmarks/results/bench_multi.json. One core.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from pipetool.methods import make_solver  # noqa: E402
from pipetool.objective import PRESETS  # noqa: E402
from pipetool.generate import GenConfig, generate_room  # noqa: E402
from pipetool.objective import move_headings  # noqa: E402
from pipetool.router import route_scene  # noqa: E402
from pipetool.scoring import score_routes  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
W = PRESETS["length+elbow+install"]
SEED = 555


def check(scene, layout) -> tuple[bool, bool, bool]:
    """(all routed, no invalid route: clash-free with clearances, drainage never rises)."""
    scores = score_routes(scene, layout)
    routed = all(r.routed for r in layout.routes)
    valid = all(s.status != "invalid" for s in scores)
    pipes = {p.id: p for p in scene.pipes}
    dry = all(not (move_headings(r.cells) == 4).any() for r in layout.routes
              if r.routed and pipes[r.pipe].system == "drainage")
    return routed, valid, dry


def total_cost(layout):
    return sum(r.metrics.cost for r in layout.routes) if all(r.routed for r in layout.routes) else None


_FLOOR_CHILD = r"""
import json, os, sys, time
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
from pipetool.objective import PRESETS
from pipetool.generate import GenConfig, generate_room
from pipetool.methods import make_solver
from pipetool.router import route_scene
from pipetool.solvers.exact import _warm
import numpy
_warm(); _warm(numpy.int64)
scene = generate_room(int(sys.argv[1]), int(sys.argv[2]), GenConfig(pipes=30, size=(20.0, 20.0, 4.0), drain_slope=None))
t = time.perf_counter()
lay = route_scene(scene, make_solver("astar"), PRESETS["length+elbow+install"], "x")
el = time.perf_counter() - t
hwm = [int(l.split()[1]) / 1024 for l in open("/proc/self/status") if l.startswith("VmHWM:")][0]
print(json.dumps({"time_s": el, "routed": sum(r.routed for r in lay.routes), "pipes": len(lay.routes),
                  "iterations": lay.iterations, "peak_rss_mib": hwm}))
"""


def _timed(scene, i: int):
    """Our layout of a room, and its row: time, all routed, clash-free, drainage never rising."""
    t = time.perf_counter()
    lay = route_scene(scene, make_solver("astar"), W, "x")
    el = time.perf_counter() - t
    routed, valid, dry = check(scene, lay)
    return lay, {"room": i, "time_s": el, "routed": routed, "valid": valid, "drainage_ok": dry}


def _floors(n: int) -> list[dict]:
    floors = []
    for i in range(n):
        r = subprocess.run([sys.executable, "-c", _FLOOR_CHILD, str(SEED), str(1000 + i)], capture_output=True,
                           text=True, check=True, cwd=ROOT)
        floors.append(json.loads(r.stdout))
        print(f"  floor {i + 1}/{n}: {floors[-1]['time_s']:.1f} s", file=sys.stderr, flush=True)
    return floors


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rooms", type=int, default=100)
    ap.add_argument("--order-rooms", type=int, default=10)
    ap.add_argument("--floors", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "bench_multi.json"))
    ap.add_argument("--floors-only", action="store_true", help="rerun part 4 only, updating --out in place")
    args = ap.parse_args()
    if args.floors_only:
        res = json.loads(Path(args.out).read_text())
        res["floors_30_pipes"] = _floors(args.floors)
        Path(args.out).write_text(json.dumps(res, indent=2) + "\n")
        for f in res["floors_30_pipes"]:
            print(f"30 pipes, 20 x 20 x 4 m: {f['time_s']:.1f} s, {f['routed']}/{f['pipes']} routed, "
                  f"{f['peak_rss_mib']:.0f} MiB peak")
        return
    cfg = GenConfig(pipes=10, size=(10.0, 10.0, 4.0), drain_slope=None)
    sloped = GenConfig(pipes=10, size=(10.0, 10.0, 4.0))  # the same rooms, drainage with a 1 % min_slope
    rows = []
    for i in range(args.rooms):
        scene = generate_room(SEED, i, cfg)
        ours, row = _timed(scene, i)
        plain = route_scene(scene, make_solver("astar"), W, "x", order=range(len(scene.pipes)), negotiation=False)
        rows.append({**row, "iterations": ours.iterations, "plain_routed": all(r.routed for r in plain.routes),
                     "plain_valid": check(scene, plain)[1], "drainage_pipes": sum(p.system == "drainage"
                                                                               for p in scene.pipes)})
        print(f"\r  rooms {i + 1}/{args.rooms}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    slope_rows = []
    for i in range(args.rooms):
        scene = generate_room(SEED, i, sloped)
        _, row = _timed(scene, i)
        slope_rows.append({**row, "sloped_pipes": sum(p.min_slope is not None for p in scene.pipes)})
        print(f"\r  rooms with slopes {i + 1}/{args.rooms}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    hard = [r for r in rows if not r["plain_routed"]]
    ratios = []
    rng = np.random.default_rng(SEED)
    for i in range(args.order_rooms):
        scene = generate_room(SEED, i, cfg)
        ours = total_cost(route_scene(scene, make_solver("astar"), W, "x"))
        best = None
        for _ in range(20):
            perm = [int(v) for v in rng.permutation(len(scene.pipes))]
            c = total_cost(route_scene(scene, make_solver("astar"), W, "x", order=perm, negotiation=False))
            if c is not None and (best is None or c < best):
                best = c
        ratios.append({"room": i, "ours": ours, "best_of_20": best,
                       "ratio": ours / best if ours is not None and best is not None else None})
        print(f"\r  orders {i + 1}/{args.order_rooms}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    floors = _floors(args.floors)
    valid_ratios = [r["ratio"] for r in ratios if r["ratio"] is not None]
    res = {
        "rooms": args.rooms, "pipes_per_room": 10, "room_m": [10, 10, 4],
        "time_median_s": statistics.median(r["time_s"] for r in rows),
        "time_max_s": max(r["time_s"] for r in rows),
        "success_rate": sum(r["routed"] for r in rows) / len(rows),
        "all_valid": all(r["valid"] for r in rows), "drainage_never_rises": all(r["drainage_ok"] for r in rows),
        "negotiated_rooms": sum(r["iterations"] is not None for r in rows),
        "plain_file_order_success_rate": sum(r["plain_routed"] for r in rows) / len(rows),
        "rooms_where_file_order_fails": len(hard),
        "our_success_on_those": (sum(r["routed"] for r in hard) / len(hard)) if hard else None,
        "cost_vs_best_of_20_orders": ratios,
        "cost_ratio_median": statistics.median(valid_ratios) if valid_ratios else None,
        "cost_ratio_max": max(valid_ratios) if valid_ratios else None,
        "floors_30_pipes": floors,
        "with_slopes": {"rooms": len(slope_rows), "min_slope": sloped.drain_slope,
                        "sloped_pipes": sum(r["sloped_pipes"] for r in slope_rows),
                        "time_median_s": statistics.median(r["time_s"] for r in slope_rows),
                        "time_max_s": max(r["time_s"] for r in slope_rows),
                        "success_rate": sum(r["routed"] for r in slope_rows) / len(slope_rows),
                        "all_valid": all(r["valid"] for r in slope_rows),
                        "drainage_never_rises": all(r["drainage_ok"] for r in slope_rows)},
    }
    Path(args.out).write_text(json.dumps(res, indent=2) + "\n")
    print(f"{args.rooms} rooms 10 x 10 x 4 m, 10 pipes each: median {res['time_median_s']:.2f} s per room "
          f"(max {res['time_max_s']:.2f}), all routed in {res['success_rate']:.0%}, clash-free: {res['all_valid']}, "
          f"drainage never rises: {res['drainage_never_rises']}, negotiated in {res['negotiated_rooms']} rooms")
    print(f"plain sequential in file order: all routed in {res['plain_file_order_success_rate']:.0%}; it fails in "
          f"{len(hard)} rooms, where ours routes all in "
          f"{res['our_success_on_those']:.0%}" if hard else "plain sequential in file order never failed")
    print(f"total cost against the best of 20 random orders ({len(valid_ratios)} rooms): median "
          f"{res['cost_ratio_median']:.3f}, max {res['cost_ratio_max']:.3f}" if valid_ratios else "no cost ratios")
    ws = res["with_slopes"]
    print(f"the same rooms with {ws['sloped_pipes']} drainage pipes at a {ws['min_slope']:g} min_slope: median "
          f"{ws['time_median_s']:.2f} s (max {ws['time_max_s']:.2f}), all routed in {ws['success_rate']:.0%}, valid "
          f"(clash-free, slopes kept): {ws['all_valid']}")
    for f in floors:
        print(f"30 pipes, 20 x 20 x 4 m: {f['time_s']:.1f} s, {f['routed']}/{f['pipes']} routed, "
              f"{f['peak_rss_mib']:.0f} MiB peak, negotiation iterations: {f['iterations']}")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
