"""`make bench-networks`: branched networks (issue 14), one core.

1. Exact against fast: the networks of generated paper rooms (gen --networks 3: water to wall fixtures,
   sprinklers under the ceiling, drainage from floor inlets), 2 to 4 terminals, each routed alone with
   --tree exact and --tree fast under the three presets: whether both route it, the fast cost over the exact
   optimum (mean and max), and the times.
2. A 10-terminal network in a 10 m x 10 m x 4 m room (water fixtures, then sprinkler heads): fast, time.
3. A 30-terminal sprinkler line on a 20 m x 20 m floor, 3.5 m high: fast, time.
4. On all of them: the network's cost against routing each terminal as a separate pipe from the source
   (each pipe alone, its optimal route: a lower bound of what separate pipes cost together).
Peak memory: each case runs in a fresh process and reports its ru_maxrss. Writes
benchmarks/results/bench_networks.json.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
SEED = 1414

_CHILD = r"""
import json, os, resource, sys, time
os.environ.setdefault("NUMBA_NUM_THREADS", "1")
from dataclasses import replace
from pipetool.generate import GenConfig, generate_room
from pipetool.objective import PRESETS
from pipetool.problem import SceneProblems
from pipetool.solvers.exact import AStar
from pipetool.solvers.tree import solve_network
from pipetool.network import tree_problems, DOWN

args = json.loads(sys.argv[1])
cfg = GenConfig(pipes=0, networks=args["networks"], terminals=args["terminals"],
                size=tuple(args["size"]) if args["size"] else None, network_systems=tuple(args["systems"]))
scene = generate_room(args["seed"], args["index"], cfg)
prep = SceneProblems(scene)
out = []
for n, pipe in enumerate(scene.pipes):
    problem = prep.problem(n)
    for preset in args["presets"]:
        w = PRESETS[preset]
        row = {"room": args["index"], "pipe": pipe.id, "system": pipe.system, "terminals": len(pipe.terminals),
               "cells": int(problem.usable.size), "preset": preset}
        for mode in args["modes"]:
            t = time.perf_counter()
            r = solve_network(problem, w, mode=mode)
            dt = time.perf_counter() - t
            ok = r.cells is not None and not tree_problems(r.cells.branches, problem.start, problem.terminals,
                                                           problem.usable, DOWN if problem.no_up else -1)
            row[mode] = {"routed": ok, "cost": r.cost, "bound": r.lower_bound, "time_s": dt}
        alone = []
        for t in problem.terminals:
            one = replace(problem, terminals=(), end=t)
            res = AStar().solve(one, w)
            alone.append(res.cost)
        row["separate"] = sum(alone) if all(a is not None for a in alone) else None
        out.append(row)
print(json.dumps({"rows": out, "maxrss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))
"""


def child(**args) -> dict:
    env = dict(os.environ, NUMBA_NUM_THREADS="1")
    r = subprocess.run([sys.executable, "-c", _CHILD, json.dumps(args)], capture_output=True, text=True, env=env,
                       cwd=ROOT)
    if r.returncode != 0:
        raise SystemExit(f"bench child failed:\n{r.stderr[-3000:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def warm() -> None:
    """Compile or load every kernel once, outside the timed runs."""
    child(seed=SEED, index=999, networks=1, terminals=2, size=[3.0, 3.0, 2.8], systems=["water"],
          presets=["length"], modes=["fast", "exact"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rooms", type=int, default=4, help="paper rooms for exact against fast (3 networks each)")
    ap.add_argument("--large", type=int, default=2, help="rooms for the 10- and 30-terminal cases")
    a = ap.parse_args()
    warm()
    presets = ["length", "length+elbow", "length+elbow+install"]
    exact_rows, peaks = [], []
    for i in range(a.rooms):
        got = child(seed=SEED, index=i, networks=3, terminals=2 + i % 3, size=None,
                    systems=["water", "sprinkler", "drainage"], presets=presets, modes=["fast", "exact"])
        exact_rows += got["rows"]
        peaks.append(got["maxrss_mib"])
        print(f"room {i}: {len(got['rows'])} network x preset cases, peak {got['maxrss_mib']:.0f} MiB", flush=True)
    ten, thirty = [], []
    for i in range(a.large):
        got = child(seed=SEED + 1, index=i, networks=2, terminals=10, size=[10.0, 10.0, 4.0],
                    systems=["water", "sprinkler"], presets=presets, modes=["fast"])
        ten += got["rows"]
        peaks.append(got["maxrss_mib"])
        print(f"10-terminal room {i}: peak {got['maxrss_mib']:.0f} MiB", flush=True)
        got = child(seed=SEED + 2, index=i, networks=1, terminals=30, size=[20.0, 20.0, 3.5],
                    systems=["sprinkler"], presets=presets, modes=["fast"])
        thirty += got["rows"]
        peaks.append(got["maxrss_mib"])
        print(f"30-terminal floor {i}: peak {got['maxrss_mib']:.0f} MiB", flush=True)

    def summary(rows, mode):
        out = {}
        for preset in presets:
            rs = [r for r in rows if r["preset"] == preset]
            ok = [r for r in rs if r[mode]["routed"]]
            ratio = [r[mode]["cost"] / r["separate"] for r in ok if r["separate"]]
            out[preset] = {"cases": len(rs), "routed": len(ok),
                           "time_median_s": statistics.median(r[mode]["time_s"] for r in ok) if ok else None,
                           "time_max_s": max(r[mode]["time_s"] for r in ok) if ok else None,
                           "cost_over_separate_mean": statistics.fmean(ratio) if ratio else None,
                           "bound_over_cost_mean": statistics.fmean(r[mode]["bound"] / r[mode]["cost"] for r in ok
                                                                    if r[mode]["bound"] is not None) if ok else None}
        return out

    agree = {}
    for preset in presets:
        rs = [r for r in exact_rows if r["preset"] == preset]
        both = [r for r in rs if r["fast"]["routed"] and r["exact"]["routed"]]
        ratios = [r["fast"]["cost"] / r["exact"]["cost"] for r in both]
        proven = sum(r["exact"]["bound"] == r["exact"]["cost"] for r in both)
        agree[preset] = {"cases": len(rs), "both_routed": len(both),
                         "same_success": sum(r["fast"]["routed"] == r["exact"]["routed"] for r in rs),
                         "exact_proven": proven,
                         "fast_over_exact_mean": statistics.fmean(ratios) if ratios else None,
                         "fast_over_exact_max": max(ratios) if ratios else None,
                         "fast_equal_exact": sum(abs(x - 1) < 1e-12 for x in ratios),
                         "exact_time_median_s": statistics.median(r["exact"]["time_s"] for r in both) if both else None,
                         "fast_time_median_s": statistics.median(r["fast"]["time_s"] for r in both) if both else None}
    result = {"exact_vs_fast": agree, "small_fast": summary(exact_rows, "fast"), "ten": summary(ten, "fast"),
              "thirty": summary(thirty, "fast"), "peak_mib": max(peaks),
              "rows": {"small": exact_rows, "ten": ten, "thirty": thirty}}
    out = ROOT / "benchmarks/results/bench_networks.json"
    out.write_text(json.dumps(result, indent=1))
    print("\nexact against fast, networks of 2-4 terminals in paper rooms:")
    for p, v in agree.items():
        print(f"  {p:22s} {v['both_routed']}/{v['cases']} both routed, exact proven {v['exact_proven']}; fast/exact "
              f"mean {v['fast_over_exact_mean']:.4f}, max {v['fast_over_exact_max']:.4f}, equal in "
              f"{v['fast_equal_exact']}; median exact {v['exact_time_median_s']:.2f} s, fast "
              f"{v['fast_time_median_s']:.2f} s")
    for name, key in (("10 terminals, 10 x 10 x 4 m", "ten"), ("30 sprinklers, 20 x 20 x 3.5 m", "thirty"),
                      ("2-4 terminals, paper rooms", "small_fast")):
        print(f"{name}:")
        for p, v in result[key].items():
            print(f"  {p:22s} routed {v['routed']}/{v['cases']}, median {v['time_median_s']:.2f} s (max "
                  f"{v['time_max_s']:.2f} s), cost / separate pipes {v['cost_over_separate_mean']:.3f}, bound / cost "
                  f"{v['bound_over_cost_mean']:.3f}")
    print(f"peak memory {max(peaks):.0f} MiB")


if __name__ == "__main__":
    main()
