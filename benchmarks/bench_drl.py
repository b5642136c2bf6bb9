"""`make bench-drl`: the learned router on the hold-out families (benchmarks/holdout.py), which training never
samples, against the exact optimum.

For each family, each of its rooms (100 by default) and each constraint preset: A*'s optimal route and its
time, then the shipped model's route as `route --method drl` lays it (the default beam) and its greedy
rollout alone (--beam 1 --topk 1), each timed from the problem to the route (the task's set-up, the guide,
every observation and policy step). Reported per family, preset and decoder: success, mean / median / max
cost over the optimum (on the routes that succeed), median time per route and of it the task's set-up (the
guide), why routes failed, and, replayed move by move, the share of the routes' moves that are the policy's
likeliest allowed move (the beam takes the others from the policy's top 3; no move comes from a search) and
the share that step down the guide's field. Then 10-pipe rooms (storey_pipes on hold-out rooms): the share of
pipes the learned router lays in order alone and as `route` runs it (in order, then repair by rip-up and
rip-up for cost), against A* in the same order and as `route` runs it, every layout checked clash-free by
`score`'s validator.

Writes benchmarks/results/bench_drl.json and renders/drl-holdout.png (success and cost ratio per family and
preset). One process, one thread for numba and numpy's BLAS; the machine is noisy: medians.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from pipetool.generate import storey_pipes  # noqa: E402
from holdout import FAMILIES  # noqa: E402  (benchmarks/holdout.py, beside this script)
from pipetool.objective import PRESETS  # noqa: E402
from pipetool.problem import SceneProblems  # noqa: E402
import numpy as np  # noqa: E402
from pipetool.grid import STEP  # noqa: E402
from pipetool.rl.config import DEFAULT_BEAM, DEFAULT_TOPK  # noqa: E402
from pipetool.rl.env import RoutingTask  # noqa: E402
from pipetool.rl.modelfile import load_policy, read_model_metadata  # noqa: E402
from pipetool.rl.solver import SHIPPED_MODELS, WIDEN, LearnedSolver  # noqa: E402
from pipetool.router import route_scene  # noqa: E402
from pipetool.scoring import score_routes  # noqa: E402
from pipetool.solvers.exact import AStar  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BENCH_SEED = 777
DECODERS = {"beam": (DEFAULT_BEAM, DEFAULT_TOPK, WIDEN), "greedy": (1, 1, 0)}
MULTI_FAMILIES = ("plantroom", "apartments")


def move_shares(policy, problem, cells) -> tuple[int, int, int]:
    """(moves, those that are the policy's likeliest allowed move, those down the guide's field) of a route,
    replayed move by move as the policy saw it."""
    task = RoutingTask(problem, policy.drop, policy.guide_block)
    task.reset()
    top = down = 0
    k = task.guide_block
    for a, b in zip(cells[:-1], cells[1:]):
        m = int(np.flatnonzero((STEP == (b - a)).all(axis=1))[0])
        top += int(policy.act(task.observe(), task.action_mask()) == m)
        if "guide" not in policy.drop:
            g0, g1 = int(task.guide[tuple(a // k)]), int(task.guide[tuple(b // k)])
            down += int(0 < g1 < g0)
        task.move(m)
    return len(cells) - 1, top, down


def _summary(ratios, times, ok, n, fails, setup=None, shares=None) -> dict:
    extra = {}
    if setup:
        extra["setup_s_median"] = statistics.median(setup)
    if shares and shares[0]:
        extra["policy_top_move_share"] = shares[1] / shares[0]
        extra["guide_descent_share"] = shares[2] / shares[0]
    return {**extra, "rooms": n, "success_rate": ok / n,
            "cost_ratio_mean": statistics.fmean(ratios) if ratios else None,
            "cost_ratio_median": statistics.median(ratios) if ratios else None,
            "cost_ratio_max": max(ratios) if ratios else None,
            "route_s_median": statistics.median(times), "failures": fails}


def bench_family(name: str, rooms: int, solvers: dict, log, presets) -> dict:
    fam = FAMILIES[name]
    acc = {(p, d): ([], [], [0], {}, [], [0, 0, 0]) for p in presets for d in DECODERS}
    astar_t = {p: [] for p in presets}
    cells = []
    for i in range(1, rooms + 1):
        scene = fam.make(BENCH_SEED, i)
        problem = SceneProblems(scene).problem(0)
        cells.append(problem.usable.size)
        for preset in presets:
            w = PRESETS[preset]
            best = AStar().solve(problem, w)
            astar_t[preset].append(best.time_s)
            if best.cells is None:
                raise SystemExit(f"{name} room {i}: A* found no route; the family must make routable rooms")
            for dec in DECODERS:
                r = solvers[preset, dec].solve(problem, w)
                ratios, times, ok, fails, setup, shares = acc[preset, dec]
                times.append(r.time_s)
                setup.append(r.observe_s)
                if r.cells is None:
                    key = r.reason.split(": ")[1].split(" after")[0].split(":")[0] if ": " in r.reason else r.reason
                    fails[key] = fails.get(key, 0) + 1
                    continue
                ok[0] += 1
                ratios.append(r.cost / best.cost)
                if dec == "beam":
                    for j, v in enumerate(move_shares(solvers[preset, dec].policy, problem, r.cells)):
                        shares[j] += v
        if i % 10 == 0:
            log(f"    {name}: {i}/{rooms}")
    out = {"family": name, "description": fam.description, "rooms": rooms,
           "cells_median": statistics.median(cells), "presets": {}}
    for preset in presets:
        out["presets"][preset] = {"astar_s_median": statistics.median(astar_t[preset]),
                                  **{dec: _summary(acc[preset, dec][0], acc[preset, dec][1], acc[preset, dec][2][0],
                                                   rooms, acc[preset, dec][3], acc[preset, dec][4], acc[preset, dec][5])
                                     for dec in DECODERS}}
    return out


def bench_multi(rooms: int, pipes: int, solver, log) -> dict:
    """10-pipe rooms: the learned router in order, against A* in the same order (no negotiation) and A* as
    `route` runs it (negotiation and rip-up): the share of pipes each lays, and invalid routes (clashes)."""
    w = PRESETS["length+elbow"]
    runs = {"drl-in-order": (solver, False), "drl": (solver, True), "astar-in-order": (AStar(), False),
            "astar": (AStar(), True)}
    out = {name: {"routed": 0, "pipes": 0, "invalid_routes": 0, "times": []} for name in runs}
    scenes = 0
    for fam in MULTI_FAMILIES:
        for i in range(1, rooms + 1):
            scene = storey_pipes(FAMILIES[fam].make(BENCH_SEED + 1, i), pipes, seed=i)
            scenes += 1
            for name, (sv, negotiation) in runs.items():
                t = time.perf_counter()
                layout = route_scene(scene, sv, w, f"{fam}_{i}.yaml", negotiation=negotiation)
                r = out[name]
                r["times"].append(time.perf_counter() - t)
                r["invalid_routes"] += sum(1 for s in score_routes(scene, layout) if s.status == "invalid")
                r["routed"] += sum(1 for x in layout.routes if x.routed)
                r["pipes"] += len(layout.routes)
        log(f"    multi: {fam} done")
    res = {"families": list(MULTI_FAMILIES), "scenes": scenes, "pipes_per_scene": pipes, "preset": "length+elbow"}
    for name, r in out.items():
        res[name] = {"pipes_routed_share": r["routed"] / r["pipes"], "pipes": r["pipes"],
                     "invalid_routes": r["invalid_routes"], "scene_s_median": statistics.median(r["times"])}
    return res


def figure(res: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fams = [f["family"] for f in res["families"]]
    presets = list(PRESETS)
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    width = 0.8 / len(presets)
    for k, preset in enumerate(presets):
        xs = [i + (k - 1) * width for i in range(len(fams))]
        succ = [100 * f["presets"][preset]["beam"]["success_rate"] for f in res["families"]]
        cost = [f["presets"][preset]["beam"]["cost_ratio_mean"] or 0 for f in res["families"]]
        axes[0].bar(xs, succ, width, label=preset)
        axes[1].bar(xs, cost, width, label=preset)
    axes[0].axhline(98, color="k", lw=0.8, ls="--")
    axes[0].set_ylabel("success (%)")
    axes[0].set_ylim(min(80, min(100 * f["presets"][p]["beam"]["success_rate"] for f in res["families"]
                                 for p in presets) - 2), 100.5)
    axes[1].axhline(1.05, color="k", lw=0.8, ls="--")
    axes[1].set_ylabel("mean cost / exact optimum")
    axes[1].set_ylim(1.0, max(1.12, max((f["presets"][p]["beam"]["cost_ratio_mean"] or 1) for f in res["families"]
                                         for p in presets) + 0.01))
    for ax in axes:
        ax.set_xticks(range(len(fams)))
        ax.set_xticklabels(fams)
    axes[1].legend(fontsize=8, loc="upper left")
    fig.suptitle(f"The learned router (drl, beam {DEFAULT_BEAM}) on hold-out families training never samples "
                 f"({res['families'][0]['rooms']} rooms each)", fontsize=10)
    fig.tight_layout()
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rooms", type=int, default=100, help="rooms per family (the families hold 100)")
    ap.add_argument("--multi-rooms", type=int, default=10, help="10-pipe rooms per multi-pipe family")
    ap.add_argument("--families", default=",".join(FAMILIES))
    ap.add_argument("--quick", action="store_true", help="5 rooms a family, 2 multi-pipe rooms")
    ap.add_argument("--presets", default=",".join(PRESETS), help="these presets only, merged into --out's results")
    ap.add_argument("--no-multi", action="store_true", help="skip the 10-pipe rooms (keep --out's)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "bench_drl.json"))
    ap.add_argument("--figure", default=str(ROOT / "renders" / "drl-holdout.png"))
    ap.add_argument("--model", action="append", default=[], metavar="PRESET=PATH",
                    help="measure this model file for PRESET instead of the shipped one (repeatable); with it, "
                         "give --out and --figure elsewhere than the shipped models' results")
    args = ap.parse_args()
    files = {p: SHIPPED_MODELS / f"drl-{p}.zip" for p in PRESETS}
    for spec in args.model:
        preset, _, path = spec.partition("=")
        if preset not in PRESETS or not path:
            ap.error(f"--model: {spec!r} is not PRESET=PATH with PRESET one of {', '.join(PRESETS)}")
        files[preset] = Path(path)
    if args.model and (Path(args.out).resolve() == (ROOT / "benchmarks" / "results" / "bench_drl.json").resolve()
                       or Path(args.figure).resolve() == (ROOT / "renders" / "drl-holdout.png").resolve()):
        ap.error("--model: give --out and --figure elsewhere (the defaults hold the shipped models' figures)")
    if args.quick:
        args.rooms, args.multi_rooms = 5, 2
    log = lambda s: print(s, file=sys.stderr, flush=True)  # noqa: E731
    policies = {p: load_policy(files[p]) for p in PRESETS}
    solvers = {(p, d): LearnedSolver(policies[p], None, *DECODERS[d][:2], widen=DECODERS[d][2])
               for p in PRESETS for d in DECODERS}
    models = {p: {"file": str(files[p]), **{k: read_model_metadata(files[p]).get(k)
                                            for k in ("wall_time_s", "time_to_95_success_s", "timesteps")}}
              for p in PRESETS}
    presets = args.presets.split(",")
    out = Path(args.out)
    old = json.loads(out.read_text()) if out.exists() and not args.quick else {}
    old_fams = {f["family"]: f for f in old.get("families", [])}
    fams = []
    for name in args.families.split(","):
        log(f"  {name} ...")
        f = bench_family(name, args.rooms, solvers, log, presets)
        if name in old_fams and old_fams[name]["rooms"] == f["rooms"]:  # the other presets from an earlier run
            f["presets"] = {**old_fams[name]["presets"], **f["presets"]}
            f["presets"] = {p: f["presets"][p] for p in PRESETS if p in f["presets"]}
        fams.append(f)
    if args.no_multi:
        multi = old.get("multi")
    else:
        log("  10-pipe rooms ...")
        multi = bench_multi(args.multi_rooms, 10, solvers["length+elbow", "beam"], log)
    res = {"date": time.strftime("%Y-%m-%d"), "machine": {"python": platform.python_version(), "cores": os.cpu_count()},
           "seed": BENCH_SEED, "beam": DEFAULT_BEAM, "topk": DEFAULT_TOPK, "models": models, "families": fams,
           "multi": multi}
    tmp = out.with_suffix(".tmp")
    tmp.write_text(json.dumps(res, indent=2) + "\n")
    os.replace(tmp, out)
    if not args.quick and all(len(f["presets"]) == len(PRESETS) for f in fams):
        figure(res, Path(args.figure))
    print(f"\nhold-out families (seed {BENCH_SEED}), {args.rooms} rooms each; cost over A*'s optimum on routed pipes")
    print(f"  {'family':<11} {'constraint':<22} {'decoder':<7} {'success':>8} {'mean':>6} {'median':>7} {'max':>6} "
          f"{'drl s':>7} {'A* s':>7}")
    for f in fams:
        for preset, v in f["presets"].items():
            for dec in DECODERS:
                m = v[dec]
                fmt = lambda x: f"{x:.3f}" if x is not None else "-"  # noqa: E731
                print(f"  {f['family']:<11} {preset:<22} {dec:<7} {m['success_rate']:>8.1%} {fmt(m['cost_ratio_mean']):>6} "
                      f"{fmt(m['cost_ratio_median']):>7} {fmt(m['cost_ratio_max']):>6} {m['route_s_median']:>7.3f} "
                      f"{v['astar_s_median']:>7.3f}" + (f"  failures {m['failures']}" if m["failures"] else "")
                      + (f"  policy's top move {m['policy_top_move_share']:.1%}, down the guide "
                         f"{m['guide_descent_share']:.1%}" if "policy_top_move_share" in m else ""))
    print(f"10-pipe rooms ({', '.join(MULTI_FAMILIES)}, {multi['scenes']} scenes, {multi['preset']}):" if multi else "")
    for name in [n for n in ("drl-in-order", "drl", "astar-in-order", "astar") if n in multi] if multi else ():
        m = multi[name]
        print(f"  {name:<15} {m['pipes_routed_share']:>6.1%} of {m['pipes']} pipes routed, {m['invalid_routes']} invalid "
              f"routes, median {m['scene_s_median']:.1f} s a scene")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
