"""`pipetool train`: behaviour cloning on A* demonstrations, then action-masked PPO with the paper's reward."""

from __future__ import annotations

import csv
import os
import platform
import statistics
import time
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from ..errors import InputError, OutputError, PipetoolError
from ..fileio import temp_beside, write_atomic
from ..generate import generate_room
from ..objective import PRESETS, cost_of, elbows, install_sum, integer_weights, moves
from ..scene import FREE
from ..solvers.exact import AStar, reverse_cost_field
from .config import EVAL_SEED, EVAL_WIDE, TrainConfig, train_room
from .env import PipeRoutingEnv, RoutingTask
from .features import GUIDE_BLOCK, GUIDE_BLOCK_OLD, obs_size
from .modelfile import (CKPT_META, N_ACTIONS, checkpoint_bytes, policy_arrays, read_checkpoint, read_model_metadata,
                        write_metadata_copy, write_model)
from .policy import NumpyPolicy, greedy_route, sidecar_path


@dataclass
class EvalSet:
    """Evaluation tasks with their A* optimum under the preset's weights."""

    tasks: list
    optimum: list[float]
    preset: str

    @classmethod
    def build(cls, n: int, preset: str, drop: tuple[str, ...], seed: int = EVAL_SEED, first: int = 1,
              rooms: str = "paper", guide_block: int = GUIDE_BLOCK) -> "EvalSet":
        """n rooms: paper rooms generate_room(seed, i), or with rooms "wide" or "world" that kind's training room
        EVAL_WIDE + i."""
        tasks, opt = [], []
        w = PRESETS[preset]
        for i in range(first, first + n):
            scene = generate_room(seed, i) if rooms == "paper" else train_room(rooms, EVAL_WIDE + i)
            task = RoutingTask.for_pipe(scene, 0, drop, guide_block)
            res = AStar().solve(task.problem, w)
            tasks.append(task)
            opt.append(cost_of(w, res.cells, task.start, task.end, task.d))
        return cls(tasks, opt, preset)

    def evaluate(self, policy: NumpyPolicy) -> dict:
        w = PRESETS[self.preset]
        ok, ratios, lengths, elb, inst, times, obs_times = 0, [], [], [], [], [], []
        for task, best in zip(self.tasks, self.optimum):
            r = greedy_route(policy, task)
            times.append(r.time_s)
            obs_times.append(r.observe_s)
            if r.cells is None:
                continue
            ok += 1
            m, e, s = moves(r.cells), elbows(r.cells, task.start.heading, task.end.heading), install_sum(r.cells, task.d)
            ratios.append(cost_of(w, r.cells, task.start, task.end, task.d) / best)
            lengths.append(m)
            elb.append(e)
            inst.append(s / len(r.cells))
        mean = lambda v: float(statistics.fmean(v)) if v else None  # noqa: E731
        from .solver import LearnedSolver

        beam_ok, beam_ratios = 0, []
        decoder = LearnedSolver(policy)  # the decoder `route` uses: the default beam, widened at dead ends
        for task, best in zip(self.tasks, self.optimum):  # the tasks' guides, computed once for every evaluation
            r, _ = decoder.decode(task, w)
            if r.cells is not None:
                beam_ok += 1
                beam_ratios.append(cost_of(w, r.cells, task.start, task.end, task.d) / best)
        return {"success_rate": ok / len(self.tasks), "cost_ratio": mean(ratios), "length": mean(lengths),
                "elbows": mean(elb), "install": mean(inst), "route_ms_median": 1000 * statistics.median(times),
                "observe_ms_median": 1000 * statistics.median(obs_times),
                "beam_success_rate": beam_ok / len(self.tasks), "beam_cost_ratio": mean(beam_ratios)}


def _expert_move(R: np.ndarray, task: RoutingTask, mask: np.ndarray, we: int) -> int:
    """The exact router's move from the task's current state: the allowed move with the least cost-to-go
    (pipetool.solvers.exact.reverse_cost_field); -1 where none of them reaches the end."""
    c, h = task.cell, task.heading
    best, arg = None, -1
    for m in range(6):
        if not mask[m]:
            continue
        r = R[c[0], c[1], c[2], m ^ 1]
        if r < 0:
            continue
        v = r + (we if h != FREE and m != h else 0)
        # Among moves of equal cost-to-go, keep the heading: a label the policy can see the reason for.
        if best is None or v < best or (v == best and m == h):
            best, arg = v, m
    return arg


def _collect(args) -> tuple[np.ndarray, np.ndarray, np.ndarray, int, int]:
    """Visit states of fresh training rooms and label each with the expert's move.

    With no policy the expert drives (behaviour cloning on A*-optimal routes); with one, the policy drives
    with `eps` random moves (DAgger), so that the labels cover the states the policy actually reaches.
    Returns (obs, masks, expert moves, rooms, rooms where the driver reached the end).
    """
    seeds, cfg, policy, eps, stage = args
    w = cfg.weights()  # the expert minimizes the cost the reward is derived from
    _, we, _, _ = integer_weights(w)
    obs, masks, acts = [], [], []
    reached = 0
    for seed in seeds:
        # Per room, so the data does not depend on how the rooms are split up (2 processes, or Ray tasks), and
        # apart from the stream that draws the room. (Until issue 16 it was one stream per chunk of rooms.)
        rng = np.random.default_rng(np.random.SeedSequence([int(seed), 1]))
        task = RoutingTask.for_pipe(train_room(cfg.rooms, int(seed), stage), 0, cfg.drop, cfg.guide_block)
        # The expert's field ignores a minimum slope (its max_run): where the mask forces a move down, the
        # label is the best of what is allowed.
        R = reverse_cost_field(task.problem.usable, task.d, task.end, w, no_up=task.no_up)
        task.reset()
        s, e = task.start.ijk, task.end.ijk
        limit = 4 * sum(abs(a - b) for a, b in zip(s, e)) + 64
        for _ in range(limit):
            if task.done:
                reached += 1
                break
            o = task.observe().copy()
            m = task.action_mask().copy()
            if not m.any():
                break
            a = _expert_move(R, task, m, we)
            if a >= 0:
                obs.append(o)
                masks.append(m)
                acts.append(a)
            if policy is None:
                move = a
            elif rng.random() < eps:
                move = int(rng.choice(np.flatnonzero(m)))
            else:
                move = policy.act(o, m)
            if move < 0:
                break
            task.move(move)
    return (np.array(obs, dtype=np.float32).reshape(-1, obs_size(cfg.drop)), np.array(masks, dtype=bool).reshape(-1, 6),
            np.array(acts, dtype=np.int64), len(seeds), reached)


def _collect_task(seeds, cfg, policy, eps, stage):
    """_collect as a Ray task: Ray resolves the policy's object-store reference only in top-level arguments."""
    return _collect((seeds, cfg, policy, eps, stage))


def collect(n_rooms: int, cfg: TrainConfig, rng: np.random.Generator, policy: Optional[NumpyPolicy], eps: float,
            workers: int = 2, stage: float = 1.0, ray=None):
    """_collect over n_rooms fresh rooms (at curriculum `stage`), split across worker processes, or with
    `ray` (connected) across Ray tasks, 4 per CPU of the cluster (the expert's field is the cost). The same
    rooms and labels either way."""
    seeds = rng.integers(2**31 - 1, size=n_rooms)
    if ray is not None:
        workers = 4 * max(1, int(ray.cluster_resources().get("CPU", 1)))
    chunks = [(c, cfg, policy, eps, stage) for c in np.array_split(seeds, max(1, min(workers, n_rooms))) if len(c)]
    if ray is not None:
        task = ray.remote(num_cpus=1, max_retries=3)(_collect_task)
        pol = ray.put(policy)  # once, not with every task
        parts = ray.get([task.remote(c, cfg, pol, eps, stage) for c, cfg, _, eps, stage in chunks])
    elif workers > 1 and len(chunks) > 1:
        from ..workers import worker_pool  # workers that die with this process and leave Ctrl-C to it

        with worker_pool(len(chunks)) as pool:
            parts = list(pool.map(_collect, chunks))
    else:
        parts = [_collect(c) for c in chunks]
    return (np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts]),
            np.concatenate([p[2] for p in parts]), sum(p[4] for p in parts) / max(1, sum(p[3] for p in parts)))


def behaviour_clone(model, data, cfg: TrainConfig, epochs: int, log: Callable[[str], None]) -> float:
    """Fit the actor to the expert's moves (masked cross-entropy). Returns the final training accuracy."""
    import torch

    obs, masks, acts = (torch.as_tensor(x) for x in data)
    policy = model.policy
    opt = torch.optim.Adam(policy.parameters(), lr=1e-3)
    n = len(acts)
    gen = torch.Generator().manual_seed(cfg.seed)
    acc = 0.0
    for epoch in range(epochs):
        perm = torch.randperm(n, generator=gen)
        total, correct = 0.0, 0
        for i in range(0, n, 1024):
            idx = perm[i:i + 1024]
            dist = policy.get_distribution(obs[idx], action_masks=masks[idx].numpy())
            loss = -dist.log_prob(acts[idx]).mean()
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += float(loss.detach()) * len(idx)
            correct += int((dist.distribution.probs.argmax(-1) == acts[idx]).sum())
        acc = correct / n
    log(f"  cloned {n:,} expert moves, {epochs} epochs: loss {total / n:.3f}, expert's move chosen {acc:.1%}")
    return acc


def warm_critic(model, cfg: TrainConfig, rng: np.random.Generator, log: Callable[[str], None]) -> None:
    """Fit only the value head to discounted returns of the current policy (sampled, as PPO will), so that
    PPO's first advantages come from a critic that knows the warm-started actor. The shared trunk stays as
    it is."""
    import torch

    if not cfg.critic_warmup_rooms:
        return
    env = PipeRoutingEnv(reward=cfg.scaled_reward(), drop=cfg.drop, rooms=cfg.rooms, guide_block=cfg.guide_block)
    env.reset(seed=int(rng.integers(2**31 - 1)))
    policy = model.policy
    fast = NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop, cfg.guide_block)
    obs_all, ret_all = [], []
    for _ in range(cfg.critic_warmup_rooms):
        o, _ = env.reset()
        ep_obs, ep_r = [], []
        while True:
            logits = np.where(env.action_masks(), fast.logits(o), -np.inf)
            p = np.exp(logits - logits.max())
            a = int(rng.choice(6, p=p / p.sum()))  # sampled, as PPO's rollouts will be
            ep_obs.append(o)
            o, r, term, trunc, _ = env.step(a)
            ep_r.append(r)
            if term or trunc:
                break
        g, rets = 0.0, []
        for r in reversed(ep_r):
            g = r + cfg.gamma * g
            rets.append(g)
        obs_all += ep_obs
        ret_all += rets[::-1]
    obs = torch.as_tensor(np.array(obs_all, dtype=np.float32))
    ret = torch.as_tensor(np.array(ret_all, dtype=np.float32))
    with torch.no_grad():
        feats = policy.extract_features(obs, policy.vf_features_extractor)
        latent = policy.mlp_extractor.forward_critic(feats)
    head = policy.value_net
    opt = torch.optim.Adam(head.parameters(), lr=1e-2)
    for _ in range(300):
        loss = torch.nn.functional.mse_loss(head(latent).squeeze(-1), ret)
        opt.zero_grad()
        loss.backward()
        opt.step()
    log(f"  critic warm-up: value head fitted to {len(ret):,} returns, mse {float(loss.detach()):.4f} "
        f"(return variance {float(ret.var()):.4f})")


def read_log(path: Path) -> list[dict]:
    """The rows of an evaluation log (NAME.log.csv), typed: phase a string, timesteps an int, the rest floats or
    None."""
    with open(path) as f:
        return [{k: (v if k == "phase" else None if v == "" else int(v) if k == "timesteps" else float(v))
                 for k, v in r.items()} for r in csv.DictReader(f)]


def _log_text(rows: list[dict]) -> str:
    if not rows:
        return ""
    buf = [",".join(rows[0].keys())] + [",".join("" if r[k] is None else str(round(r[k], 4) if isinstance(r[k], float)
                                                                          else r[k]) for k in rows[0]) for r in rows]
    return "\n".join(buf) + "\n"


def _key(row: dict) -> tuple[float, float]:
    """Which evaluation is better: success first, then cost (smaller is better), of the decoder `route` uses (the
    default beam, widened at dead ends; evaluations from before it was evaluated: of the greedy rollout). The
    greedy rollout's success would pick a model that reaches the end a little more often alone at a far higher
    cost (behaviour cloning's 100 % at 1.389 x against DAgger's 96-98 % at 1.12-1.16 x, under the installation
    term)."""
    succ, cost = (("beam_success_rate", "beam_cost_ratio") if row.get("beam_success_rate") is not None else
                  ("success_rate", "cost_ratio"))
    return (-row[succ], row[cost] if row[cost] is not None else float("inf"))


def _rate(success: float, cost: Optional[float]) -> str:
    """`success 96%, cost x1.120`, or `success 0%` where nothing reached the end (no cost to give)."""
    return f"success {success:.0%}" + (f", cost x{cost:.3f}" if cost is not None else "")


def check_writable(out: Path) -> None:
    """Fail now, before minutes of training, if `out` (and its checkpoint and log beside it) cannot be written:
    its folder must be a folder, or be creatable, and a file must be creatable there (a probe, deleted)."""
    out = Path(out)
    for p in (out, out.with_suffix(".log.csv"), ckpt_path(out)):
        if p.is_dir():
            raise OutputError(f"{out}: cannot write: {p} is a folder")
    fd, probe = temp_beside(out, ".probe.tmp")
    os.close(fd)
    os.unlink(probe)


def ckpt_path(out: Path) -> Path:
    """NAME.ckpt.zip beside NAME.zip."""
    return Path(out).with_name(Path(out).stem + ".ckpt.zip")


def _config_doc(cfg: TrainConfig) -> dict:
    return {**asdict(cfg), "net": list(cfg.net), "drop": list(cfg.drop)}


def _check_resume_config(cfg: TrainConfig, meta: dict, path: Path) -> None:
    """A resumed run must share its checkpoint's preset, net, drop and guide_block (the network's shape and
    observation) and
    its reward (the elbow reward, which --elbow-reward may override); the other settings may change."""
    want, have = _config_doc(cfg), {"guide_block": GUIDE_BLOCK_OLD, **meta["config"]}
    diff = [f for f in ("preset", "net", "drop", "guide_block") if have.get(f) != want[f]]
    if not diff and config_from_doc(have).reward() != cfg.reward():
        diff.append("elbow_reward")
    if diff:
        raise InputError(str(path), "checkpoint of another run: " + ", ".join(
            f"{f} is {have.get(f)!r} there, {want[f]!r} here" for f in diff) +
            "; resume with the same --weights, --net, --drop and --elbow-reward, or train without --resume")


class _Resumed:
    """What a checkpoint holds, checked: the PPO state (applied to a fresh model by `apply`), the evaluation
    rows, the best evaluation and its weights, the wall clock."""

    def __init__(self, path: Path, cfg: TrainConfig):
        self.path = Path(path)
        meta, self.arrays = read_checkpoint(path)
        _check_resume_config(cfg, meta, path)
        p = str(path)

        def need(key, kind, what):
            v = meta.get(key)
            if not isinstance(v, kind) or isinstance(v, bool):
                raise InputError(p, f"{CKPT_META}: {key}: {v!r} is not {what}")
            return v

        self.num_timesteps = need("num_timesteps", int, "a whole number")
        self.n_updates = need("n_updates", int, "a whole number")
        self.wall_s = float(need("wall_s", (int, float), "a number of seconds"))
        self.rows = need("evaluations", list, "a list of evaluations")
        need("aliases", dict, "a mapping")
        need("optimizer", dict, "a mapping")
        self.meta = meta
        try:
            for r in self.rows:
                _key(r), int(r["timesteps"]), float(r["wall_s"])
            best = meta.get("best")
            self.best: Optional[tuple[dict, NumpyPolicy]] = None
            if best is not None:
                layers = tuple((self.arrays[f"best/layer{i}.weight.npy"], self.arrays[f"best/layer{i}.bias.npy"])
                               for i in range(len(cfg.net)))
                head = (self.arrays["best/head.weight.npy"], self.arrays["best/head.bias.npy"])
                self.best = (best, NumpyPolicy(layers, head, cfg.preset, tuple(cfg.drop), cfg.guide_block))
                _key(best)
                n = obs_size(tuple(cfg.drop))
                for i, ((w, bias), width) in enumerate(zip((*layers, head), (*cfg.net, N_ACTIONS))):
                    if w.shape != (width, n) or bias.shape != (width,) or w.dtype != np.float32:
                        raise ValueError(f"best/{'head' if i == len(cfg.net) else f'layer{i}'} has shape {w.shape}")
                    n = width
        except (KeyError, TypeError, ValueError, AttributeError) as e:
            raise InputError(p, f"{CKPT_META}: damaged evaluations or best weights ({type(e).__name__}: {e})"
                                f": start the run again without --resume") from None

    def apply(self, model) -> None:
        """Load the policy and optimizer state into a fresh MaskablePPO built from the same config."""
        import torch

        p, meta, arrays = str(self.path), self.meta, self.arrays
        try:
            sd = {}
            for k in model.policy.state_dict():
                src = meta["aliases"].get(k, k)
                a = arrays.get(f"policy/{src}.npy")
                if a is None:
                    raise InputError(p, f"the policy state has no `{k}`: a checkpoint of another network")
                sd[k] = torch.from_numpy(np.array(a))
            model.policy.load_state_dict(sd, strict=True)
            opt = model.policy.optimizer
            fresh = opt.state_dict()["param_groups"]
            groups = meta["optimizer"]["param_groups"]
            if len(groups) != len(fresh):
                raise ValueError(f"{len(groups)} parameter groups, the network's optimizer has {len(fresh)}")
            groups = [{k: tuple(v) if isinstance(f.get(k), tuple) else v for k, v in g.items()}
                      for g, f in zip(groups, fresh)]
            state = {}
            for ent in meta["optimizer"]["state"]:
                i = int(ent["param"])
                state[i] = {name: torch.from_numpy(np.array(arrays[f"optimizer/{i}/{name}.npy"]))
                            for name in ent["tensors"]}
                state[i].update(ent.get("scalars") or {})
            opt.load_state_dict({"state": state, "param_groups": groups})
        except InputError:
            raise
        except (KeyError, TypeError, ValueError, RuntimeError, AttributeError) as e:
            msg = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
            raise InputError(p, f"the checkpoint's PPO state does not fit this run's network: {msg}") from None
        model.num_timesteps = self.num_timesteps
        model._n_updates = self.n_updates


def _checkpoint(model, cfg: TrainConfig, rows: list[dict], best, wall_s: float) -> bytes:
    """The run's state as a data-only checkpoint: the policy's full state dict (tensors that alias another, as
    the shared extractor's three names do, stored once), Adam's state, timesteps, the evaluations so far, the
    best evaluation and its inference weights, and the config."""
    import torch

    arrays: dict[str, np.ndarray] = {}
    aliases, seen = {}, {}
    for k, v in model.policy.state_dict().items():
        t = v.detach().cpu()
        ident = (t.data_ptr(), tuple(t.shape), str(t.dtype))
        if t.numel() and ident in seen:
            aliases[k] = seen[ident]
            continue
        seen[ident] = k
        arrays[f"policy/{k}.npy"] = t.numpy().copy()
    osd = model.policy.optimizer.state_dict()
    state = []
    for i, st in osd["state"].items():
        tensors, scalars = [], {}
        for name, val in st.items():
            if torch.is_tensor(val):
                arrays[f"optimizer/{i}/{name}.npy"] = val.detach().cpu().numpy().copy()
                tensors.append(name)
            else:
                scalars[name] = val
        state.append({"param": int(i), "tensors": tensors, **({"scalars": scalars} if scalars else {})})
    groups = [{k: list(v) if isinstance(v, tuple) else v for k, v in g.items()} for g in osd["param_groups"]]
    if best is not None:
        arrays.update(policy_arrays(best[1], "best/"))
    meta = {"config": _config_doc(cfg), "num_timesteps": int(model.num_timesteps), "n_updates": int(model._n_updates),
            "wall_s": round(wall_s, 1), "evaluations": rows, "best": dict(best[0]) if best else None,
            "aliases": aliases, "optimizer": {"param_groups": groups, "state": state}}
    return checkpoint_bytes(meta, arrays)


def _new_model(cfg: TrainConfig, venv):
    """A fresh MaskablePPO for the config: the shared MLP trunk, empty actor and critic heads' hidden layers."""
    from sb3_contrib import MaskablePPO

    from .nets import SharedMLP

    return MaskablePPO(
        "MlpPolicy", venv, learning_rate=cfg.learning_rate, n_steps=cfg.n_steps, batch_size=cfg.batch_size,
        n_epochs=cfg.n_epochs, gamma=cfg.gamma, gae_lambda=cfg.gae_lambda, clip_range=cfg.clip_range,
        ent_coef=cfg.ent_coef, seed=cfg.seed, device="cpu", verbose=0,
        policy_kwargs=dict(features_extractor_class=SharedMLP, features_extractor_kwargs=dict(net=tuple(cfg.net)),
                           net_arch=dict(pi=[], vf=[]), share_features_extractor=True))


def config_from_doc(doc: dict) -> TrainConfig:
    """A TrainConfig from the `config` mapping of a model or a checkpoint (unknown keys ignored; one without
    guide_block is from before issue 29, trained with features.GUIDE_BLOCK_OLD)."""
    names = {f.name for f in fields(TrainConfig)}
    kw = {"guide_block": GUIDE_BLOCK_OLD, **{k: v for k, v in doc.items() if k in names}}
    kw["net"], kw["drop"] = tuple(kw.get("net", TrainConfig.net)), tuple(kw.get("drop", ()))
    return TrainConfig(**kw)


def load_checkpoint_model(path, cfg: Optional[TrainConfig] = None):
    """A fresh MaskablePPO rebuilt from a checkpoint's config (or `cfg`), with the checkpoint's policy and
    optimizer state: for inspection; `train(resume=...)` continues a run."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    if cfg is None:
        cfg = config_from_doc(read_checkpoint(path)[0]["config"])
    state = _Resumed(Path(path), cfg)
    venv = DummyVecEnv([lambda: PipeRoutingEnv(reward=cfg.scaled_reward(), drop=cfg.drop, rooms=cfg.rooms,
                                               guide_block=cfg.guide_block) for _ in range(cfg.n_envs)])
    model = _new_model(cfg, venv)
    state.apply(model)
    return model


def _machine() -> dict:
    import torch

    return {"platform": platform.platform(), "python": platform.python_version(), "cpus": os.cpu_count(),
            "torch": str(torch.__version__), "torch_threads": torch.get_num_threads()}


def train(cfg: TrainConfig, out: Path, resume: Optional[Path] = None,
          log: Callable[[str], None] = print, progress: Optional[Callable[[int, int], None]] = None,
          backend: str = "local", address: Optional[str] = None) -> dict:
    """`_train` on this machine (backend local: cfg.n_envs environments stepped in this process, the warm
    start's data collected by 2 worker processes), or with backend ray on a Ray cluster (pipetool.cluster.session
    with `address`): the environments in Ray actors (rayenv.RayVecEnv) and the collection in Ray tasks. Both
    train on the same rooms with the same seeds."""
    if backend == "local":
        return _train(cfg, out, resume, log, progress, None)
    from ..cluster import session

    check_writable(Path(out))
    with session(address) as ray:
        return _train(cfg, out, resume, log, progress, ray)


def _train(cfg: TrainConfig, out: Path, resume: Optional[Path], log: Callable[[str], None],
           progress: Optional[Callable[[int, int], None]], ray) -> dict:
    """Train and write `out` (a pipetool/model-2 zip holding its metadata), a readable copy of the metadata
    (.yaml) and the evaluation log (.log.csv). Returns the metadata.

    `out` is replaced only when the run has finished: until then the best weights so far live in the
    checkpoint NAME.ckpt.zip (written after the warm start, every cfg.checkpoint_every PPO steps and at the
    end, each time atomically), so a run that is killed leaves the previous model as it was, and
    `resume=NAME.ckpt.zip` continues it: the evaluation log is the checkpoint's rows, then the new ones.
    """
    out = Path(out)
    check_writable(out)  # before any work: a read-only folder is one line now, not a traceback in minutes
    resumed = _Resumed(resume, cfg) if resume is not None else None

    import torch
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import DummyVecEnv

    torch.set_num_threads(cfg.threads)
    t_start = time.perf_counter()
    rng = np.random.default_rng(cfg.seed)
    reward = cfg.scaled_reward()
    log_path, ckpt = out.with_suffix(".log.csv"), ckpt_path(out)
    # While the run lasts its evaluations go to NAME.run.log.csv, so that NAME.log.csv keeps describing the
    # model beside it (the previous one) until the new model replaces it at the end.
    run_log = out.with_name(out.stem + ".run.log.csv")

    def make(rank: int):
        def f():
            env = PipeRoutingEnv(reward=reward, drop=cfg.drop, rooms=cfg.rooms, guide_block=cfg.guide_block)
            env.reset(seed=cfg.seed * 1000 + rank)
            return env
        return f

    if ray is None:
        venv = DummyVecEnv([make(i) for i in range(cfg.n_envs)])
    else:
        from .rayenv import RayVecEnv

        venv = RayVecEnv([make(i) for i in range(cfg.n_envs)])
    evalset = EvalSet.build(cfg.eval_rooms, cfg.preset, cfg.drop, rooms=cfg.rooms, guide_block=cfg.guide_block)
    model = _new_model(cfg, venv)
    rows: list[dict] = []
    best: Optional[tuple[dict, NumpyPolicy]] = None  # the best evaluation so far, and its weights
    if resumed is not None:
        # Continue the run: its PPO state, its evaluations up to the checkpoint (rows logged after it, by a run
        # that was then killed, are dropped), the best so far and the wall clock.
        resumed.apply(model)
        rows, best = list(resumed.rows), resumed.best
        t_start -= resumed.wall_s
        write_atomic(run_log, _log_text(rows))
        done_steps = int(model.num_timesteps)
        log(f"resumed {resume} at {done_steps:,} steps")
    else:
        done_steps = 0

    def record(phase: str, steps: int, policy_np: NumpyPolicy) -> dict:
        nonlocal best
        res = evalset.evaluate(policy_np)
        row = {"phase": phase, "timesteps": int(steps), "wall_s": round(time.perf_counter() - t_start, 1), **res}
        rows.append(row)
        if best is None or _key(row) < _key(best[0]):
            best = (row, policy_np)  # the model is the best evaluation (success, then cost): PPO may also worsen it
        write_atomic(run_log, _log_text(rows))
        log(f"eval at {steps:,} steps ({row['wall_s']:.0f} s): greedy {_rate(res['success_rate'], res['cost_ratio'])}"
            f", beam {_rate(res['beam_success_rate'], res['beam_cost_ratio'])} of A*")
        return row

    def save_checkpoint() -> None:
        write_atomic(ckpt, _checkpoint(model, cfg, rows, best, time.perf_counter() - t_start))

    if resumed is None:
        if cfg.bc_rooms:
            t = time.perf_counter()
            obs, masks, acts, _ = collect(cfg.bc_rooms, cfg, rng, None, 0.0, stage=0.0, ray=ray)
            log(f"warm start: {len(acts):,} A* moves from {cfg.bc_rooms} rooms in {time.perf_counter() - t:.0f} s")
            behaviour_clone(model, (obs, masks, acts), cfg, cfg.bc_epochs, log)
            record("bc", 0, NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop, cfg.guide_block))
            for k in range(cfg.dagger_rounds):
                t = time.perf_counter()
                pol = NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop, cfg.guide_block)
                o2, m2, a2, ok = collect(cfg.dagger_rooms, cfg, rng, pol, cfg.dagger_eps,
                                         stage=(k + 1) / cfg.dagger_rounds, ray=ray)
                obs, masks, acts = np.concatenate([obs, o2]), np.concatenate([masks, m2]), np.concatenate([acts, a2])
                log(f"dagger round {k + 1}/{cfg.dagger_rounds}: policy reached the end in {ok:.0%} of "
                    f"{cfg.dagger_rooms} rooms, +{len(a2):,} labelled states in {time.perf_counter() - t:.0f} s")
                behaviour_clone(model, (obs, masks, acts), cfg, cfg.bc_epochs, log)
                record(f"dagger{k + 1}", 0, NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop, cfg.guide_block))
            warm_critic(model, cfg, rng, log)
        else:
            record("init", 0, NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop, cfg.guide_block))
        save_checkpoint()  # the warm start is minutes of work: resumable from here on

    class Hooks(BaseCallback):
        def __init__(self):
            super().__init__()
            self.next_eval = done_steps + cfg.eval_every
            self.next_ckpt = done_steps + cfg.checkpoint_every if cfg.checkpoint_every > 0 else None

        def _on_rollout_start(self) -> None:
            # Between two rollouts, after the update on the steps so far: an evaluation at n steps is of the
            # policy trained on them, and none shares its step count with the final one.
            n = self.model.num_timesteps
            if n >= self.next_eval:
                record("ppo", n, NumpyPolicy.from_sb3(self.model, cfg.preset, cfg.drop, cfg.guide_block))
                while self.next_eval <= n:
                    self.next_eval += cfg.eval_every

        def _on_step(self) -> bool:
            n = self.model.num_timesteps
            if progress:
                progress(n - done_steps, cfg.timesteps)
            if self.next_ckpt is not None and n >= self.next_ckpt:
                save_checkpoint()
                self.next_ckpt += cfg.checkpoint_every
            return True

    died: tuple = ()
    if ray is not None:
        from .rayenv import EnvActorDied

        died = (EnvActorDied,)
    t_ppo = time.perf_counter()
    rollout = cfg.n_envs * cfg.n_steps
    if cfg.timesteps % rollout:
        log(f"PPO collects whole rollouts of {cfg.n_envs} environments x {cfg.n_steps} steps: --timesteps "
            f"{cfg.timesteps:,} runs {-(-cfg.timesteps // rollout) * rollout:,} steps")
    try:
        if cfg.timesteps > 0:
            model.learn(total_timesteps=cfg.timesteps, callback=Hooks(), reset_num_timesteps=resumed is None)
    except died as e:
        raise PipetoolError(f"{e}: the last checkpoint is {ckpt}; continue with --resume {ckpt}") from None
    finally:
        venv.close()  # the actors (Ray) go now, not when this process disconnects
    ppo_s = time.perf_counter() - t_ppo
    last = record("final", int(model.num_timesteps), NumpyPolicy.from_sb3(model, cfg.preset, cfg.drop, cfg.guide_block))
    save_checkpoint()  # the last state, to resume from
    final, chosen = best
    reached = [r for r in rows if r["success_rate"] >= 0.95]
    meta = {
        "config": _config_doc(cfg),
        "reward": asdict(cfg.reward()),
        "reward_scale": cfg.reward_scale,
        "timesteps": int(model.num_timesteps),
        "selected_at_timesteps": final["timesteps"],
        "selected_at_wall_s": final["wall_s"],
        "wall_time_s": round(time.perf_counter() - t_start, 1),
        "ppo_steps_per_s": round(cfg.timesteps / ppo_s, 1) if cfg.timesteps else None,
        "time_to_95_success_s": reached[0]["wall_s"] if reached else None,
        "machine": _machine(),
        "final_eval": dict(final),
        "last_eval": dict(last),
        "checkpoint": ckpt.name,
        "log": log_path.name,
        "evaluations": [dict(r) for r in rows],
    }
    write_model(out, chosen, meta)  # only now, and atomically, is the previous model replaced
    write_atomic(log_path, _log_text(rows))  # and its log
    run_log.unlink(missing_ok=True)
    meta = read_model_metadata(out)  # as written, and checked as `route` will read it
    write_metadata_copy(sidecar_path(out), meta)
    return meta
