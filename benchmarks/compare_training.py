"""`make compare-training`: is the warm start worth it, and which network trains best on this machine?

Trains three variants of the length+elbow+install router from the same seed and reports, for each, the
best evaluation (success, cost / A*), the wall time to 95% success and the total wall time:

  warm-256x2     the default: behaviour cloning + DAgger, then PPO, shared MLP (256, 256)
  warm-paper     the same with the paper's network, 4 x 512
  scratch-256x2  PPO alone from random weights, 600,000 steps, with settings for learning from zero
                 (learning rate 3e-4, entropy 0.01, clip 0.2, discount 0.99)

Models (their metadata inside; a readable .yaml copy beside each, the part that is committed) and logs go to
benchmarks/results/training/, the summary to benchmarks/results/compare_training.json.
About 20 minutes on 2 cores. `--only NAME` runs one variant (the others are read back from earlier runs).
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace
from pathlib import Path

import yaml

from pipetool.rl.config import TrainConfig
from pipetool.rl.modelfile import read_model_metadata
from pipetool.rl.train import read_log, train

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "training"
VARIANTS = {
    "warm-256x2": TrainConfig(),
    "warm-paper": TrainConfig(net=(512, 512, 512, 512)),
    "scratch-256x2": replace(TrainConfig(), bc_rooms=0, dagger_rounds=0, timesteps=600_000, learning_rate=3e-4,
                             ent_coef=0.01, clip_range=0.2, gamma=0.99, critic_warmup_rooms=0, eval_every=50_000),
}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--only", choices=list(VARIANTS))
    ap.add_argument("--summary", action="store_true", help="train nothing; summarise the runs on disk")
    args = ap.parse_args()
    for name, cfg in VARIANTS.items():
        if not args.summary and args.only in (None, name):
            train(cfg, OUT / f"{name}.zip", log=lambda line, n=name: print(f"[{name}] {line}", flush=True))
    summary = {}
    for name in VARIANTS:
        model, side, log = OUT / f"{name}.zip", OUT / f"{name}.yaml", OUT / f"{name}.log.csv"
        if model.exists() or side.exists():
            # The metadata inside the model; the models are not committed, their readable .yaml copies are.
            m = read_model_metadata(model) if model.exists() else yaml.safe_load(side.read_text())
            summary[name] = {"best": m["final_eval"], "time_to_95_success_s": m["time_to_95_success_s"],
                             "wall_time_s": m["wall_time_s"], "ppo_steps_per_s": m["ppo_steps_per_s"],
                             "complete": True}
        elif log.exists():  # a run stopped early: what its evaluation log shows so far
            rows = read_log(log)
            best = min(rows, key=lambda r: (-r["success_rate"], r["cost_ratio"] or float("inf")))
            reached = [r for r in rows if r["success_rate"] >= 0.95]
            ppo = [r for r in rows if r["phase"] == "ppo"]
            rate = ((ppo[-1]["timesteps"] - ppo[0]["timesteps"]) / (ppo[-1]["wall_s"] - ppo[0]["wall_s"])
                    if len(ppo) > 1 else None)
            summary[name] = {"best": best, "time_to_95_success_s": reached[0]["wall_s"] if reached else None,
                             "wall_time_s": rows[-1]["wall_s"], "ppo_steps_per_s": rate, "complete": False,
                             "stopped_at_timesteps": rows[-1]["timesteps"]}
    (ROOT / "benchmarks" / "results" / "compare_training.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(f"{'variant':<15} {'success':>8} {'cost/A*':>8} {'to 95% (s)':>11} {'total (s)':>10}")
    for name, v in summary.items():
        b = v["best"]
        ratio = f"{b['cost_ratio']:.3f}" if b.get("cost_ratio") else "-"
        t95 = f"{v['time_to_95_success_s']:.0f}" if v["time_to_95_success_s"] is not None else "never"
        note = "" if v["complete"] else f"  (stopped at {v['stopped_at_timesteps']:,} PPO steps)"
        print(f"{name:<15} {b['success_rate']:>8.0%} {ratio:>8} {t95:>11} {v['wall_time_s']:>10.0f}{note}")


if __name__ == "__main__":
    main()
