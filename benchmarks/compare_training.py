"""`make compare-training`: does PPO matter? Three ways to train the length+elbow+install router, each judged
on the hold-out families (benchmarks/holdout.py), which none of them trains on:

  warm          the warm start alone: behaviour cloning + DAgger on the exact router, no PPO (timesteps 0)
  warm+ppo      the default: that warm start (resumed from its checkpoint), then 150,000 steps of masked
                PPO; the model is the best evaluation, which may be the warm start, so `ppo-last`, PPO's
                last weights (from the checkpoint), is judged too
  scratch       PPO alone from random weights, 600,000 steps, with settings for learning from zero
                (learning rate 3e-4, entropy 0.01, clip 0.2, discount 0.99)

For each: its training wall time, and on `--rooms` rooms of each hold-out family (30 by default) the
success and mean cost over A*'s optimum of its greedy rollout and of the default beam. Models go to
benchmarks/results/training/ (their readable .yaml copies are committed), the summary to
benchmarks/results/compare_training.json. About 30 minutes on 2 cores. `--only NAME` trains one variant;
`--summary` trains nothing and judges the models on disk.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
from dataclasses import replace
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from holdout import FAMILIES  # noqa: E402  (benchmarks/holdout.py, beside this script)
from pipetool.objective import PRESETS  # noqa: E402
from pipetool.problem import SceneProblems  # noqa: E402
from pipetool.rl.config import DEFAULT_BEAM, DEFAULT_TOPK, TrainConfig  # noqa: E402
from pipetool.rl.modelfile import load_policy, read_model_metadata  # noqa: E402
from pipetool.rl.solver import WIDEN, LearnedSolver  # noqa: E402
from pipetool.solvers.exact import AStar  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "training"
SEED = 778  # hold-out rooms (seed, i): another series than bench-drl's 777
VARIANTS = {
    "warm": TrainConfig(timesteps=0),
    "warm+ppo": TrainConfig(),
    "scratch": replace(TrainConfig(), bc_rooms=0, dagger_rounds=0, timesteps=600_000, learning_rate=3e-4,
                       ent_coef=0.01, clip_range=0.2, gamma=0.99, critic_warmup_rooms=0, eval_every=50_000),
}
DECODERS = {"greedy": (1, 1, 0), "beam": (DEFAULT_BEAM, DEFAULT_TOPK, WIDEN)}


def holdout_problems(rooms: int, preset: str) -> dict:
    """family -> [(problem, A*'s optimal cost)]"""
    w = PRESETS[preset]
    out = {}
    for name, fam in FAMILIES.items():
        out[name] = []
        for i in range(1, rooms + 1):
            p = SceneProblems(fam.make(SEED, i)).problem(0)
            out[name].append((p, AStar().solve(p, w).cost))
        print(f"  {name}: {rooms} rooms and their optima", file=sys.stderr, flush=True)
    return out


def judge(model: Path, problems: dict, preset: str, policy=None) -> dict:
    w = PRESETS[preset]
    policy = policy or load_policy(model)
    res = {}
    for dec, (beam, topk, widen) in DECODERS.items():
        solver = LearnedSolver(policy, model, beam, topk, widen=widen)
        res[dec] = {}
        for name, items in problems.items():
            ratios, ok = [], 0
            for p, best in items:
                r = solver.solve(p, w)
                if r.cells is not None:
                    ok += 1
                    ratios.append(r.cost / best)
            res[dec][name] = {"success_rate": ok / len(items),
                              "cost_ratio_mean": statistics.fmean(ratios) if ratios else None}
    return res


def last_ppo_policy(ckpt: Path):
    """PPO's last weights in a training checkpoint (the policy state, not the best evaluation's)."""
    from pipetool.rl.modelfile import read_checkpoint
    from pipetool.rl.policy import NumpyPolicy
    from pipetool.rl.train import config_from_doc

    meta, arrays = read_checkpoint(ckpt)
    cfg = config_from_doc(meta["config"])
    stored = {k[len("policy/"):-len(".npy")]: v for k, v in arrays.items() if k.startswith("policy/")}
    sd = dict(stored)
    for name, src in meta["aliases"].items():
        sd[name] = stored[src]
    return NumpyPolicy.from_state_dict(sd, cfg.preset, tuple(cfg.drop), cfg.guide_block)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", choices=list(VARIANTS))
    ap.add_argument("--summary", action="store_true", help="train nothing; judge the models on disk")
    ap.add_argument("--rooms", type=int, default=30, help="rooms per hold-out family")
    ap.add_argument("--backend", choices=["local", "ray"], default="local",
                    help="ray: the variants train as parallel Ray tasks (warm+ppo once warm is done)")
    ap.add_argument("--address", default=None, help="with --backend ray: auto or HOST:PORT (default: this machine)")
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    from pipetool.rl.train import train
    from pipetool.rl.variants import Variant, train_variants

    if args.only is not None and not args.summary:
        resume = OUT / "warm.ckpt.zip" if args.only == "warm+ppo" else None  # the warm start on disk
        train(VARIANTS[args.only], OUT / f"{args.only}.zip", resume=resume,
              log=lambda line: print(f"[{args.only}] {line}", flush=True), backend=args.backend,
              address=args.address or None)
    elif not args.summary:  # warm+ppo continues from warm's checkpoint: the same warm start, once
        train_variants({n: Variant(c, "warm" if n == "warm+ppo" else None) for n, c in VARIANTS.items()}, OUT,
                       args.backend, args.address or None, log=lambda line: print(line, flush=True),
                       task_log=lambda line: print(line, flush=True))
    preset = TrainConfig().preset
    problems = holdout_problems(args.rooms, preset)
    summary = {"preset": preset, "rooms_per_family": args.rooms, "seed": SEED, "variants": {}}
    for name in VARIANTS:
        model = OUT / f"{name}.zip"
        if not model.exists():
            continue
        m = read_model_metadata(model)
        summary["variants"][name] = {"wall_time_s": m["wall_time_s"], "timesteps": m["timesteps"],
                                     "selected_at_timesteps": m["selected_at_timesteps"],
                                     "eval_rooms": m["final_eval"], "holdout": judge(model, problems, preset)}
    ckpt = OUT / "warm+ppo.ckpt.zip"
    if ckpt.exists():
        summary["variants"]["ppo-last"] = {**summary["variants"].get("warm+ppo", {}), "selected_at_timesteps": None,
                                           "holdout": judge(ckpt, problems, preset, last_ppo_policy(ckpt))}
    path = ROOT / "benchmarks" / "results" / "compare_training.json"
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(summary, indent=2) + "\n")
    os.replace(tmp, path)
    fams = list(FAMILIES)
    print(f"{preset}, {args.rooms} rooms per hold-out family (seed {SEED}): success / mean cost over A*")
    print(f"{'variant':<10} {'train s':>8} {'decoder':<7} " + " ".join(f"{f:>16}" for f in fams))
    for name, v in summary["variants"].items():
        for dec in DECODERS:
            cells = []
            for f in fams:
                h = v["holdout"][dec][f]
                c = f"{h['cost_ratio_mean']:.3f}" if h["cost_ratio_mean"] else "-"
                cells.append(f"{h['success_rate']:>7.0%} {c:>8}")
            print(f"{name:<10} {v['wall_time_s']:>8.0f} {dec:<7} " + " ".join(cells))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
