"""`make bench-drl`: the shipped models on 200 generated rooms none of them trained on, against A*.

Reports, per constraint setting: success rate, mean cost relative to the exact optimum, median inference per
route (and its observation part), the training wall time to 95% success (from the model's metadata); then the
environment's throughput with random masked actions and PPO's training throughput with the default network.
Writes benchmarks/results/bench_drl.json. One process; torch on one thread.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import random
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from pipetool.objective import PRESETS, cost_of  # noqa: E402
from pipetool.generate import generate_room  # noqa: E402
from pipetool.rl.env import PipeRoutingEnv  # noqa: E402
from pipetool.rl.modelfile import read_model_metadata  # noqa: E402
from pipetool.rl.modelfile import load_policy  # noqa: E402
from pipetool.problem import SceneProblems  # noqa: E402
from pipetool.rl.solver import SHIPPED_MODELS, LearnedSolver  # noqa: E402
from pipetool.solvers.exact import AStar  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
BENCH_SEED = 777  # rooms generate_room(777, i), i >= 1; training draws index 0 only


def bench_model(preset: str, n_rooms: int) -> dict:
    path = SHIPPED_MODELS / f"drl-{preset}.zip"
    solver = LearnedSolver(load_policy(path))
    side = read_model_metadata(path)
    w = PRESETS[preset]
    ok, ratios, times, obs_times, fails = 0, [], [], [], {}
    for i in range(1, n_rooms + 1):
        scene = generate_room(BENCH_SEED, i)
        problem = SceneProblems(scene).problem(0)
        start, end, d = problem.start, problem.end, problem.d
        best = AStar().solve(problem, w)
        opt = cost_of(w, best.cells, start, end, d)
        # As `route --method drl` does for a one-pipe scene: the fields, then the rollout, both timed; the
        # fields count as observation.
        r = solver.solve(problem, w)
        times.append(r.time_s)
        obs_times.append(r.observe_s)
        if r.cells is None:
            key = r.reason.split(":")[0].split(" at ")[0]
            fails[key] = fails.get(key, 0) + 1
            continue
        ok += 1
        c = cost_of(w, r.cells, start, end, d)
        ratios.append(c / opt)
    return {"preset": preset, "rooms": n_rooms, "success_rate": ok / n_rooms,
            "cost_ratio_mean": statistics.fmean(ratios) if ratios else None,
            "cost_ratio_median": statistics.median(ratios) if ratios else None,
            "route_ms_median": 1000 * statistics.median(times),
            "observe_ms_median": 1000 * statistics.median(obs_times),
            "failures": fails,
            "train_wall_s": side.get("wall_time_s"), "time_to_95_success_s": side.get("time_to_95_success_s"),
            "train_timesteps": side.get("timesteps")}


def env_throughput(steps: int = 50_000, repeats: int = 3) -> dict:
    rates, no_reset = [], []
    for rep in range(repeats):
        env = PipeRoutingEnv()
        env.reset(seed=rep)
        rnd = random.Random(rep)
        t_reset, t0 = 0.0, time.perf_counter()
        for _ in range(steps):
            mask = env.action_masks()
            valid = [m for m in range(6) if mask[m]]
            _, _, term, trunc, _ = env.step(valid[int(rnd.random() * len(valid))])
            if term or trunc:
                t = time.perf_counter()
                env.reset()
                t_reset += time.perf_counter() - t
        total = time.perf_counter() - t0
        rates.append(steps / total)
        no_reset.append(steps / (total - t_reset))
    return {"steps_per_s_median": statistics.median(rates), "steps_per_s_without_resets": statistics.median(no_reset)}


def train_throughput(steps: int = 16_384, repeats: int = 2) -> dict:
    """MaskablePPO with the default config (network, envs, rollout) from scratch, no warm start."""
    import torch
    from sb3_contrib import MaskablePPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    from pipetool.rl.config import TrainConfig
    from pipetool.rl.nets import SharedMLP

    cfg = TrainConfig()
    torch.set_num_threads(cfg.threads)
    rates = []
    for rep in range(repeats):
        venv = DummyVecEnv([lambda r=r: PipeRoutingEnv(reward=cfg.scaled_reward()) for r in range(cfg.n_envs)])
        venv.seed(rep)
        model = MaskablePPO("MlpPolicy", venv, n_steps=cfg.n_steps, batch_size=cfg.batch_size, n_epochs=cfg.n_epochs,
                            learning_rate=cfg.learning_rate, seed=rep, device="cpu",
                            policy_kwargs=dict(features_extractor_class=SharedMLP,
                                               features_extractor_kwargs=dict(net=cfg.net),
                                               net_arch=dict(pi=[], vf=[]), share_features_extractor=True))
        t0 = time.perf_counter()
        model.learn(total_timesteps=steps)
        rates.append(model.num_timesteps / (time.perf_counter() - t0))
    return {"timesteps_per_s_median": statistics.median(rates), "net": list(cfg.net), "n_envs": cfg.n_envs,
            "torch_threads": cfg.threads}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rooms", type=int, default=200)
    ap.add_argument("--quick", action="store_true", help="20 rooms, short throughput runs")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "bench_drl.json"))
    args = ap.parse_args()
    if args.quick:
        args.rooms = 20
    models = []
    for preset in PRESETS:
        print(f"  {preset} ...", file=sys.stderr, flush=True)
        models.append(bench_model(preset, args.rooms))
    env = env_throughput(10_000 if args.quick else 50_000)
    tr = train_throughput(4096 if args.quick else 16_384)
    res = {"date": time.strftime("%Y-%m-%d"), "machine": {"python": platform.python_version(), "cores": os.cpu_count()},
           "models": models, "env": env, "train": tr}
    Path(args.out).write_text(json.dumps(res, indent=2) + "\n")
    print(f"\n{args.rooms} generated rooms (seed {BENCH_SEED}) none of the models trained on; greedy masked rollout")
    print(f"  {'constraint':<22} {'success':>8} {'cost/A*':>8} {'route ms':>9} {'of which obs':>13} {'to 95% (s)':>11}")
    for m in models:
        ratio = f"{m['cost_ratio_mean']:.3f}" if m["cost_ratio_mean"] else "-"
        t95 = f"{m['time_to_95_success_s']:.0f}" if m["time_to_95_success_s"] is not None else "never"
        print(f"  {m['preset']:<22} {m['success_rate']:>8.1%} {ratio:>8} {m['route_ms_median']:>9.2f} "
              f"{m['observe_ms_median']:>13.2f} {t95:>11}")
        if m["failures"]:
            print(f"    failures: {m['failures']}")
    print(f"env, one instance, random masked actions: {env['steps_per_s_median']:,.0f} steps/s "
          f"({env['steps_per_s_without_resets']:,.0f} without resets)")
    print(f"training, MaskablePPO {tr['net']} x {tr['n_envs']} envs: {tr['timesteps_per_s_median']:,.0f} timesteps/s")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
