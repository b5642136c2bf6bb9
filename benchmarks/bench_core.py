"""`make bench`: the exact routers on paper-like rooms, against a scipy baseline, plus scaling and start-up.

Prints medians, writes benchmarks/results/bench_core.json. One process, one core (NUMBA_NUM_THREADS=1).
Usage: python benchmarks/bench_core.py [--rooms 100] [--baseline-rooms 20] [--quick]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from pipetool.objective import PRESETS, integer_weights  # noqa: E402
from pipetool.generate import generate_room  # noqa: E402
from pipetool.problem import SceneProblems  # noqa: E402
from pipetool.scene import FREE  # noqa: E402
from pipetool.solvers.exact import AStar, Dijkstra  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
WEIGHTS = PRESETS["length+elbow+install"]
SEED = 2024


def state_graph(usable, d, start, end, w):
    """The same (cell, heading) graph as the search, as a scipy CSR matrix with a source and a goal node."""
    from scipy.sparse import csr_matrix

    wl, we, wi, _ = integer_weights(w)
    shape = usable.shape
    n = usable.size
    idx = np.arange(n).reshape(shape)
    steps = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    src_all, dst_all, cost_all = [], [], []
    s_flat = int(idx[start.ijk])
    e_flat = int(idx[end.ijk])
    for m, st in enumerate(steps):
        # Cells c with c + st inside the grid, both usable, the target not the start cell.
        sl_from = tuple(slice(max(0, -v), shape[a] - max(0, v)) for a, v in enumerate(st))
        sl_to = tuple(slice(max(0, v), shape[a] - max(0, -v) if v < 0 else shape[a]) for a, v in enumerate(st))
        ok = usable[sl_from] & usable[sl_to]
        c_from = idx[sl_from][ok]
        c_to = idx[sl_to][ok]
        keep = (c_to != s_flat) & (c_from != e_flat)
        c_from, c_to = c_from[keep], c_to[keep]
        enter = wl + wi * d.ravel()[c_to]
        for h in range(6):
            if h == (m ^ 1):
                continue
            src_all.append(c_from * 6 + h)
            dst_all.append(c_to * 6 + m)
            cost_all.append(enter + (we if m != h else 0))
    source, goal = 6 * n, 6 * n + 1
    # Source: the start cell's heading; goal: the end cell with its terminal elbow.
    for m, st in enumerate(steps):
        nb = tuple(np.add(start.ijk, st))
        if start.heading != FREE and m == (start.heading ^ 1):
            continue
        if all(0 <= nb[a] < shape[a] for a in range(3)) and usable[nb]:
            src_all.append(np.array([source]))
            dst_all.append(np.array([int(idx[nb]) * 6 + m]))
            turn = start.heading != FREE and m != start.heading
            cost_all.append(np.array([wl + wi * int(d[nb]) + (we if turn else 0)]))
    for h in range(6):
        if end.heading != FREE and h == (end.heading ^ 1):
            continue
        src_all.append(np.array([e_flat * 6 + h]))
        dst_all.append(np.array([goal]))
        cost_all.append(np.array([we if end.heading != FREE and h != end.heading else 0]))
    src = np.concatenate(src_all)
    dst = np.concatenate(dst_all)
    # csgraph treats explicit zeros as missing edges; shift every cost by a tiny epsilon-free trick: +1 on the
    # goal edges and subtract it after (every path uses exactly one goal edge).
    cost = np.concatenate(cost_all).astype(np.float64)
    cost[dst == goal] += 1.0
    g = csr_matrix((cost, (src, dst)), shape=(6 * n + 2, 6 * n + 2))
    return g, source, goal


def baseline(usable, d, start, end, w):
    from scipy.sparse.csgraph import dijkstra

    t0 = time.perf_counter()
    g, source, goal = state_graph(usable, d, start, end, w)
    t1 = time.perf_counter()
    dist = dijkstra(g, indices=source)
    t2 = time.perf_counter()
    _, _, wi, _ = integer_weights(w)
    best = dist[goal] - 1.0 + wi * int(d[start.ijk])  # the objective counts the start cell's d too
    return (None if not np.isfinite(best) else int(round(best))), t1 - t0, t2 - t1


def bench_rooms(n_rooms: int, n_baseline: int) -> dict:
    rows = []
    for i in range(n_rooms):
        scene = generate_room(SEED, i)
        problem = SceneProblems(scene).problem(0)
        usable, d, start, end = problem.usable, problem.d, problem.start, problem.end
        a = AStar().solve(problem, WEIGHTS)
        b = Dijkstra().solve(problem, WEIGHTS)
        assert a.cost == b.cost, (i, a.cost, b.cost)
        row = {"room": i, "cells": int(usable.size), "cost": a.cost, "astar_s": a.time_s, "dijkstra_s": b.time_s,
               "astar_expanded": a.expanded, "dijkstra_expanded": b.expanded}
        if i < n_baseline:
            cost, build, solve = baseline(usable, d, start, end, WEIGHTS)
            assert cost == a.cost, (i, cost, a.cost)
            row.update(baseline_build_s=build, baseline_solve_s=solve)
        rows.append(row)
        print(f"\r  rooms {i + 1}/{n_rooms}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    med = lambda key, rs=rows: statistics.median(r[key] for r in rs if key in r)  # noqa: E731
    sub = rows[:n_baseline]
    return {
        "rooms": n_rooms,
        "astar_median_s": med("astar_s"),
        "dijkstra_median_s": med("dijkstra_s"),
        "astar_max_s": max(r["astar_s"] for r in rows),
        "dijkstra_max_s": max(r["dijkstra_s"] for r in rows),
        "median_cells": med("cells"),
        "astar_expanded_median": med("astar_expanded"),
        "dijkstra_expanded_median": med("dijkstra_expanded"),
        "baseline_rooms": n_baseline,
        "baseline_solve_median_s": med("baseline_solve_s", sub),
        "baseline_total_median_s": statistics.median(r["baseline_build_s"] + r["baseline_solve_s"] for r in sub),
        "speedup_dijkstra_vs_baseline_solve": med("baseline_solve_s", sub) / med("dijkstra_s", sub),
        "speedup_astar_vs_baseline_solve": med("baseline_solve_s", sub) / med("astar_s", sub),
        "costs_equal": True,
    }


_SCALE_CHILD = r"""
import json, os, sys, time
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
from pipetool.objective import PRESETS
from pipetool.problem import SceneProblems
from pipetool.scene import Obstacle, Pipe, Scene
from pipetool.solvers.exact import AStar, _warm
_warm(); import numpy; _warm(numpy.int64)
side = float(sys.argv[1]); h = 4.0
obs = []
# A column every 8 m and a main beam along each column line, under the ceiling.
x = 0.0
while x + 0.6 <= side:
    obs.append(Obstacle("beam", (x, 0.0, 3.3), (x + 0.4, side, 4.0), {"role": "main"}))
    obs.append(Obstacle("beam", (0.0, x, 3.3), (side, x + 0.4, 4.0), {"role": "main"}))
    y = 0.0
    while y + 0.6 <= side:
        obs.append(Obstacle("column", (x, y, 0.0), (x + 0.6, y + 0.6, 4.0)))
        y += 8.0
    x += 8.0
pipe = Pipe("p1", (0.0, 1.05, 1.55), (side, side - 1.05, 2.55))
scene = Scene("floor", (side, side, h), tuple(obs), (pipe,), 0.1)
def hwm_mib():
    # VmHWM is this process's peak resident memory (ru_maxrss would include the parent's, kept across exec).
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
rss0 = hwm_mib()
t0 = time.perf_counter()
problem = SceneProblems(scene).problem(0)
t1 = time.perf_counter()
r = AStar().solve(problem, PRESETS["length+elbow+install"])
t2 = time.perf_counter()
print(json.dumps({"side_m": side, "cells": int(problem.usable.size), "grid_s": t1 - t0, "astar_s": r.time_s,
                  "total_s": t2 - t0, "expanded": r.expanded, "routed": r.cells is not None,
                  "peak_rss_mib": hwm_mib(), "rss_before_mib": rss0}))
"""


def bench_scaling(sides) -> list[dict]:
    out = []
    for side in sides:
        r = subprocess.run([sys.executable, "-c", _SCALE_CHILD, str(side)], capture_output=True, text=True,
                           check=True, cwd=ROOT)
        out.append(json.loads(r.stdout))
        print(f"  floor {side:g} m: {out[-1]['total_s']:.2f} s, {out[-1]['peak_rss_mib']:.0f} MiB", file=sys.stderr)
    return out


def bench_startup(scene_path: Path) -> dict:
    exe = [str(Path(sys.executable).parent / "pipetool"), "route", str(scene_path), "--method", "astar",
           "--out", str(scene_path.with_suffix(".layout.yaml"))]

    def run(env) -> float:
        t0 = time.perf_counter()
        subprocess.run(exe, env=env, check=True, capture_output=True)
        return time.perf_counter() - t0

    def median_of_5(cmd, env=None) -> float:
        out = []
        for _ in range(5):
            t0 = time.perf_counter()
            subprocess.run(cmd, env=env, check=True, capture_output=True)
            out.append(time.perf_counter() - t0)
        return statistics.median(out)

    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        cold = run(env)  # empty numba cache: compiles every kernel
        warm = median_of_5(exe, env)
    # Baselines in the same run, fresh processes too: the interpreter alone, and importing numba alone (the
    # floor for any command that runs a kernel).
    python_s = median_of_5([sys.executable, "-c", "pass"])
    numba_s = median_of_5([sys.executable, "-c", "import numba"])
    help_s = median_of_5([exe[0], "--help"])
    return {"cold_s": cold, "warm_median_s": warm, "help_median_s": help_s, "python_median_s": python_s,
            "import_numba_median_s": numba_s, "target_warm_s": 0.7}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rooms", type=int, default=100)
    ap.add_argument("--baseline-rooms", type=int, default=20)
    ap.add_argument("--quick", action="store_true", help="10 rooms, 3 baseline rooms, floors up to 20 m")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "bench_core.json"))
    args = ap.parse_args()
    if args.quick:
        args.rooms, args.baseline_rooms = 10, 3
    sides = [10, 20] if args.quick else [10, 20, 35, 50]
    print("paper-like rooms, length+elbow+install:", file=sys.stderr)
    rooms = bench_rooms(args.rooms, args.baseline_rooms)
    print("scaling (A*, one pipe corner to corner, fresh process per size):", file=sys.stderr)
    scaling = bench_scaling(sides)
    with tempfile.TemporaryDirectory() as tmp:
        from pipetool.scene import save_scene

        p = Path(tmp) / "room.yaml"
        save_scene(generate_room(SEED, 0), p)
        startup = bench_startup(p)
    result = {"machine": {"python": platform.python_version(), "cpu": platform.processor() or platform.machine(),
                          "cores": os.cpu_count(), "threads_used": 1},
              "date": time.strftime("%Y-%m-%d"), "rooms": rooms, "scaling": scaling, "startup": startup}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")

    print()
    print(f"{rooms['rooms']} paper-like rooms (median {rooms['median_cells']:,.0f} cells), length+elbow+install, one core")
    print(f"  A*        median {rooms['astar_median_s'] * 1e3:8.2f} ms   max {rooms['astar_max_s'] * 1e3:8.2f} ms   "
          f"expanded {rooms['astar_expanded_median']:,.0f}")
    print(f"  Dijkstra  median {rooms['dijkstra_median_s'] * 1e3:8.2f} ms   max {rooms['dijkstra_max_s'] * 1e3:8.2f} ms   "
          f"expanded {rooms['dijkstra_expanded_median']:,.0f}")
    print(f"  baseline scipy.sparse.csgraph.dijkstra on the same state graph ({rooms['baseline_rooms']} rooms): "
          f"solve {rooms['baseline_solve_median_s'] * 1e3:.1f} ms, with graph build "
          f"{rooms['baseline_total_median_s'] * 1e3:.1f} ms")
    print(f"  speed-up over the baseline's solve: Dijkstra x{rooms['speedup_dijkstra_vs_baseline_solve']:.1f}, "
          f"A* x{rooms['speedup_astar_vs_baseline_solve']:.1f}; all costs equal: {rooms['costs_equal']}")
    print("scaling, A* corner to corner on a 4 m high floor with columns and beams:")
    print(f"  {'floor':>8} {'cells':>12} {'grid s':>8} {'A* s':>8} {'total s':>8} {'peak MiB':>9}")
    for s in scaling:
        print(f"  {s['side_m']:>6g} m {s['cells']:>12,} {s['grid_s']:>8.2f} {s['astar_s']:>8.2f} {s['total_s']:>8.2f} "
              f"{s['peak_rss_mib']:>9.0f}")
    print(f"start-up of `pipetool route` on one room (median of 5 fresh processes): warm {startup['warm_median_s']:.2f} s "
          f"(target <= {startup['target_warm_s']} s), cold (empty numba cache) {startup['cold_s']:.2f} s; "
          f"`pipetool --help` {startup['help_median_s']:.2f} s; baselines: `python -c pass` "
          f"{startup['python_median_s']:.2f} s, `python -c 'import numba'` {startup['import_numba_median_s']:.2f} s")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
