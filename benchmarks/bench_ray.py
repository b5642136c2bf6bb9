"""`make bench-ray`: what Ray costs on this machine, and what a cluster would give.

1. Routing 200 paper rooms (gen --seed 2024, the rooms of make reproduce), as fresh `pipetool route` processes:
   --jobs 1, --jobs 2, --backend ray connected to a running cluster (a head node of 2 CPUs on this machine,
   started as `ray start --head` starts one, the way a cluster is used), and --backend ray alone (it starts and stops a Ray instance for the run). Each
   --repeats times, in turn, the median kept. Ray's overhead is its median over --jobs 2's. The layouts of every
   run are checked equal, apart from their time fields.
2. Training throughput: MaskablePPO's steps per second (the training config, 2 environments) with the
   environments in this process (DummyVecEnv, the default) and in 2 Ray actors (RayVecEnv); and the warm
   start's data collection (rooms per second) with 2 worker processes and with Ray tasks.
3. An estimate, from these figures and bench_storey.json, of a 50-storey building on 100 nodes.

Writes benchmarks/results/bench_ray.json. Every Ray process here listens on the loopback address only.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"  # loopback only, for this process and what it starts
os.environ.setdefault("NUMBA_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
PIPETOOL = str(BIN / "pipetool")
RESULTS = ROOT / "benchmarks" / "results"


def run(cmd: list[str], env=None) -> float:
    t = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if p.returncode != 0:
        sys.exit(f"failed ({p.returncode}): {' '.join(cmd)}\n{p.stderr[-2000:]}")
    return time.perf_counter() - t


def untimed(folder: Path) -> dict:
    import yaml

    out = {}
    for f in sorted(folder.glob("*.layout.yaml")):
        doc = yaml.safe_load(f.read_text())
        for r in doc["routes"]:
            (r.get("metrics") or {}).pop("time_s", None)
        out[f.name] = doc
    return out


def start_head():
    """A running one-node cluster of 2 CPUs, as `ray start --head` makes one, of this process's own (stopping
    it stops only its processes, not other Ray instances on the machine)."""
    from ray.cluster_utils import Cluster

    return Cluster(initialize_head=True, head_node_args={"num_cpus": 2, "node_ip_address": "127.0.0.1",
                                                         "include_dashboard": False})


def bench_route(n: int, repeats: int, methods: list[str]) -> dict:
    out: dict = {"rooms": n, "repeats": repeats, "methods": {}}
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        scenes = tmp / "scenes"
        run([PIPETOOL, "gen", "--n", str(n), "--seed", "2024", "--out", str(scenes)])
        files = sorted(str(p) for p in scenes.glob("*.yaml"))
        head = start_head()
        address = head.address
        try:
            for method in methods:
                variants = {
                    "jobs 1": ["--jobs", "1"],
                    "jobs 2": ["--jobs", "2"],
                    "ray, running cluster": ["--backend", "ray", "--address", address],
                    "ray, own instance": ["--backend", "ray"],
                }
                times: dict[str, list[float]] = {k: [] for k in variants}
                layouts = {}
                for rep in range(repeats):
                    for name, opts in variants.items():
                        dest = tmp / f"out-{method}-{name.replace(' ', '_').replace(',', '')}"
                        t = run([PIPETOOL, "route", *files, "--method", method, "--out", str(dest), *opts])
                        times[name].append(t)
                        print(f"  {method:<6} {name:<22} run {rep + 1}: {t:6.2f} s", file=sys.stderr, flush=True)
                        if rep == 0:
                            layouts[name] = untimed(dest)
                same = all(v == layouts["jobs 1"] for v in layouts.values())
                med = {k: statistics.median(v) for k, v in times.items()}
                out["methods"][method] = {
                    "median_s": {k: round(v, 2) for k, v in med.items()},
                    "runs_s": {k: [round(x, 2) for x in v] for k, v in times.items()},
                    "ray_overhead_vs_jobs2": round(med["ray, running cluster"] / med["jobs 2"] - 1, 3),
                    "ray_own_instance_overhead_vs_jobs2": round(med["ray, own instance"] / med["jobs 2"] - 1, 3),
                    "layouts_identical": same,
                }
                if not same:
                    sys.exit(f"{method}: the layouts differ between backends")
        finally:
            head.shutdown()
    return out


def bench_training(steps: int) -> dict:
    """PPO steps/s with 2 and 8 envs, local against Ray actors, and the warm start's collection, on the
    training config (seeded as training seeds them)."""
    from dataclasses import replace

    import numpy as np
    import ray
    from stable_baselines3.common.vec_env import DummyVecEnv

    from pipetool.cluster import session
    from pipetool.rl.config import TrainConfig
    from pipetool.rl.env import PipeRoutingEnv
    from pipetool.rl.rayenv import RayVecEnv
    from pipetool.rl.train import _new_model, collect

    def make(cfg, rank: int):
        def f():
            env = PipeRoutingEnv(reward=cfg.scaled_reward(), drop=cfg.drop, rooms=cfg.rooms,
                                 guide_block=cfg.guide_block)
            env.reset(seed=cfg.seed * 1000 + rank)
            return env
        return f

    res: dict = {"ppo_steps": steps, "n_steps": TrainConfig.n_steps, "batch_size": TrainConfig.batch_size}
    import torch

    torch.set_num_threads(1)
    with session(None) as r:
        for n_envs in (2, 8):
            cfg = replace(TrainConfig(), n_envs=n_envs)
            for kind in ("local", "ray"):
                fns = [make(cfg, i) for i in range(n_envs)]
                venv = DummyVecEnv(fns) if kind == "local" else RayVecEnv(fns)
                model = _new_model(cfg, venv)
                model.learn(total_timesteps=cfg.n_steps * n_envs)  # warm: numba kernels, actors started
                t = time.perf_counter()
                model.learn(total_timesteps=steps, reset_num_timesteps=False)
                dt = time.perf_counter() - t
                name = f"{n_envs} envs, " + ("DummyVecEnv" if kind == "local" else
                                             f"RayVecEnv ({len(venv.actors)} actors)")
                res[name] = {"steps_per_s": round(steps / dt, 1), "seconds": round(dt, 1)}
                print(f"  PPO, {name}: {steps / dt:.0f} steps/s", file=sys.stderr, flush=True)
                venv.close()
        cfg = TrainConfig()
        rooms = 60
        for name, kw in (("2 worker processes", {"workers": 2}), ("Ray tasks", {"ray": r})):
            t = time.perf_counter()
            obs, _, _, _ = collect(rooms, cfg, np.random.default_rng(1), None, 0.0, stage=1.0, **kw)
            dt = time.perf_counter() - t
            res[f"collect, {name}"] = {"rooms": rooms, "rooms_per_s": round(rooms / dt, 2), "states": len(obs)}
            print(f"  warm-start collection, {name}: {rooms / dt:.2f} rooms/s", file=sys.stderr, flush=True)
        assert ray.is_initialized()
    return res


def estimate(route: dict) -> dict:
    """A 50-storey building, 100 pipes a storey, on 100 nodes: a storey is one task (its pipes are routed
    together, negotiating), so the run lasts about as long as its slowest storey plus Ray's overhead."""
    storey = json.loads((RESULTS / "bench_storey.json").read_text())
    run100 = next(r for r in storey["runs"] if r["pipes"] == 100)
    a = route["methods"]["astar"]
    per_task_overhead = max(0.0, (a["median_s"]["ray, running cluster"] - a["median_s"]["jobs 2"]) / route["rooms"] * 2)
    storeys, nodes = 50, 100
    one_machine_s = storeys * run100["route_s"] / 2  # this machine: 2 cores, two storeys at a time
    cluster_s = run100["route_s"] + per_task_overhead
    return {"storeys": storeys, "nodes": nodes, "pipes_per_storey": 100, "storey_route_s": round(run100["route_s"]),
            "storey_peak_rss_mib": round(run100["peak_rss_mib"]),
            "ray_overhead_per_task_s": round(per_task_overhead, 3),
            "cluster_wall_s": round(cluster_s), "this_machine_wall_s": round(one_machine_s),
            "note": "one task per storey: 50 of the 100 nodes work, each needs the storey's peak memory; "
                    "this machine routes 2 storeys at a time (2 cores)"}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rooms", type=int, default=200)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--methods", default="astar,drl")
    ap.add_argument("--ppo-steps", type=int, default=4096)
    ap.add_argument("--skip-training", action="store_true", help="keep the JSON's training figures")
    ap.add_argument("--skip-route", action="store_true", help="keep the JSON's routing figures")
    args = ap.parse_args()
    t0 = time.perf_counter()
    path = RESULTS / "bench_ray.json"
    out = json.loads(path.read_text()) if path.exists() else {}
    out["cores"] = os.cpu_count()
    if not args.skip_route:
        out["route"] = bench_route(args.rooms, args.repeats, args.methods.split(","))
    if not args.skip_training:
        out["training"] = bench_training(args.ppo_steps)
    if "astar" in out.get("route", {}).get("methods", {}):
        out["estimate_50_storeys_100_nodes"] = estimate(out["route"])
    out["wall_s"] = round(time.perf_counter() - t0, 1)
    RESULTS.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(out, indent=2) + "\n")
    os.replace(tmp, path)
    for m, v in out.get("route", {}).get("methods", {}).items():
        print(f"{m}: " + ", ".join(f"{k} {s:.2f} s" for k, s in v["median_s"].items()) +
              f"; Ray over --jobs 2: {v['ray_overhead_vs_jobs2']:+.1%} (own instance {v['ray_own_instance_overhead_vs_jobs2']:+.1%})")
    for k, v in out.get("training", {}).items():
        if isinstance(v, dict):
            print(f"{k}: " + ", ".join(f"{a} {b}" for a, b in v.items()))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
