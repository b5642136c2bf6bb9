"""A VecEnv whose environments live in Ray actors, spread over a cluster's nodes.

It behaves like stable-baselines3's DummyVecEnv (same reset, seeding and auto-reset rules, same dtypes), but the
environments step in Ray actors, all actors in parallel. An actor steps a contiguous group of the environments,
so that a vector step costs one round trip per actor, not per environment (a round trip costs milliseconds, an
environment step a tenth of one). Every step and reset also brings back the environments' action_masks(), so
MaskablePPO's get_action_masks() costs no extra round trip.

The caller connects to Ray first (ray.init); this module never does.
"""
from __future__ import annotations

import math
import warnings
from collections import OrderedDict
from collections.abc import Callable, Sequence
from copy import deepcopy
from typing import Any, Optional

import gymnasium as gym
import numpy as np
import ray
from ray.exceptions import RayActorError
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices, VecEnvObs, VecEnvStepReturn
from stable_baselines3.common.vec_env.patch_gym import _patch_env
from stable_baselines3.common.vec_env.util import dict_to_obs, obs_space_info

MASKS = "action_masks"


class EnvActorDied(RuntimeError):
    """An actor of a RayVecEnv died: its envs' rollouts are gone."""


def _worker_class() -> type:
    """The actor class: a list of environments, each stepped the way DummyVecEnv steps it, their action masks
    sent along with the observations. It is made inside this function, and refers to nothing of this module, so
    that Ray ships it by value: an actor then imports only what its envs need, not stable-baselines3 and torch
    (seconds, and hundreds of MB, per actor). Methods that address single envs take their local indices (the
    env's position within this actor) and answer a list, one entry per index."""

    class EnvWorker:
        def __init__(self, env_fns):
            self.envs = []
            for fn in env_fns:
                env = fn()
                if not isinstance(env, gym.Env):  # an old gym env: let SB3 convert it, as DummyVecEnv does
                    from stable_baselines3.common.vec_env.patch_gym import _patch_env

                    env = _patch_env(env)
                self.envs.append(env)

        @staticmethod
        def _masks(env):
            try:
                fn = env.get_wrapper_attr("action_masks")
            except AttributeError:
                return None
            return np.asarray(fn())

        def reset(self, seeds, options):
            """Reset every env: lists of observations, infos and masks."""
            obs, infos, masks = [], [], []
            for env, seed, opts in zip(self.envs, seeds, options):
                maybe_options = {"options": opts} if opts else {}
                o, info = env.reset(seed=seed, **maybe_options)
                obs.append(o)
                infos.append(info)
                masks.append(self._masks(env))
            return obs, infos, masks

        def step(self, actions):
            """Step env j with actions[j], resetting it when done: lists of observations, rewards, dones, infos,
            reset infos (None where not done) and masks."""
            obs, rewards, dones, infos, reset_infos, masks = [], [], [], [], [], []
            for env, action in zip(self.envs, actions):
                o, reward, terminated, truncated, info = env.step(action)
                done = terminated or truncated
                info["TimeLimit.truncated"] = truncated and not terminated
                reset_info = None
                if done:
                    info["terminal_observation"] = o
                    o, reset_info = env.reset()
                obs.append(o)
                rewards.append(reward)
                dones.append(done)
                infos.append(info)
                reset_infos.append(reset_info)
                masks.append(self._masks(env))
            return obs, rewards, dones, infos, reset_infos, masks

        def get_attr(self, local, name):
            return [self.envs[j].get_wrapper_attr(name) for j in local]

        def set_attr(self, local, name, value):
            for j in local:
                setattr(self.envs[j], name, value)
            return [None] * len(local)

        def env_method(self, local, name, args, kwargs):
            return [self.envs[j].get_wrapper_attr(name)(*args, **kwargs) for j in local]

        def is_wrapped(self, local, wrapper_class):
            def wrapped(env):  # as stable_baselines3.common.env_util.is_wrapped
                while isinstance(env, gym.Wrapper):
                    if isinstance(env, wrapper_class):
                        return True
                    env = env.env
                return False

            return [wrapped(self.envs[j]) for j in local]

        def render(self, local):
            return [self.envs[j].render() for j in local]

        def close(self):
            for env in self.envs:
                env.close()

    return EnvWorker


_WORKER: Optional[type] = None


def actor_cpus(n_actors: int) -> float:
    """CPUs per actor so that all n_actors fit on the cluster's live nodes at once: 1.0 when they fit whole,
    else the largest share that packs n_actors onto the nodes as they are (a 2-node, 1-CPU-each cluster takes 3
    actors at 0.5 each, not 2/3, which would fit only one per node). Rounded down to Ray's 4 decimals."""
    cpus = [float(node["Resources"].get("CPU", 0.0)) for node in ray.nodes() if node.get("Alive")]
    cpus = [c for c in cpus if c > 0]
    if not cpus:
        return 0.0

    def fits(share: float) -> bool:
        return sum(math.floor(c / share + 1e-9) for c in cpus) >= n_actors

    candidates = sorted({1.0} | {c / k for c in cpus for k in range(1, n_actors + 1) if c / k <= 1.0}, reverse=True)
    share = next((s for s in candidates if fits(s)), min(cpus) / n_actors)
    return max(math.floor(share * 10_000) / 10_000, 0.0001)


def default_actors(n_envs: int) -> int:
    """Actors for n_envs when the caller names none: one per CPU of the cluster (ray.cluster_resources()), at
    most one per env, at least one."""
    cpus = float(ray.cluster_resources().get("CPU", 0.0))
    return max(1, min(n_envs, int(math.floor(cpus + 1e-9))))


class RayVecEnv(VecEnv):
    """DummyVecEnv's behaviour with the environments stepped in Ray actors, several envs per actor.

    env_fns: zero-argument callables returning a gymnasium env, as DummyVecEnv takes them (they are pickled to
    the actors). actors: how many Ray actors step them; the envs are split into that many contiguous groups, in
    order (np.array_split: 3 envs on 2 actors are envs 0, 1 and env 2), and env i stays env i of this VecEnv.
    None: one actor per CPU of the cluster, at most one per env (see default_actors). num_cpus: CPUs each actor
    reserves; None picks a share so that every actor schedules even on a small cluster (see actor_cpus).
    The spaces come from a throw-away env built here from env_fns[0]; the actors start on the first reset() (or
    the first call that needs them), so a model can be built before they take CPUs. Actors are placed with the
    SPREAD strategy. An actor that dies raises RuntimeError naming its envs: a rollout cannot go on without them
    (resume from a training checkpoint instead).
    """

    def __init__(self, env_fns: list[Callable[[], gym.Env]], num_cpus: Optional[float] = None,
                 actors: Optional[int] = None):
        if not ray.is_initialized():
            raise RuntimeError("RayVecEnv needs a Ray connection: call ray.init(...) before building it")
        if not env_fns:
            raise ValueError("RayVecEnv needs at least one env factory")
        self.env_fns = list(env_fns)
        n = len(self.env_fns)
        if actors is None:
            actors = default_actors(n)
        elif not 1 <= int(actors) <= n:
            raise ValueError(f"RayVecEnv: actors must be between 1 and the number of envs ({n}), not {actors}")
        self.n_actors = int(actors)
        self.groups: list[list[int]] = [g.tolist() for g in np.array_split(np.arange(n), self.n_actors)]
        """groups[a]: the envs actor a steps, in order."""
        self._where = [(a, j) for a, g in enumerate(self.groups) for j in range(len(g))]  # env -> (actor, local)
        self.num_cpus = num_cpus
        self.actors: Optional[list] = None
        self._cpus: Optional[float] = None  # CPUs each running actor reserved
        self._pending: Optional[list] = None
        self._local: Optional[gym.Env] = _patch_env(self.env_fns[0]())  # answers get_attr while VecEnv.__init__ runs
        try:
            local = self._local
            super().__init__(n, local.observation_space, local.action_space)
            self.metadata = local.metadata
        finally:
            self._local.close()
            self._local = None
        self.keys, shapes, dtypes = obs_space_info(self.observation_space)
        self.buf_obs = OrderedDict([(k, np.zeros((self.num_envs, *tuple(shapes[k])), dtype=dtypes[k]))
                                    for k in self.keys])
        self.buf_dones = np.zeros((self.num_envs,), dtype=bool)
        self.buf_rews = np.zeros((self.num_envs,), dtype=np.float32)
        self.buf_infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        self._masks: list[Optional[np.ndarray]] = [None] * self.num_envs  # None: not known, ask the actor

    # -- actors --------------------------------------------------------------------------------------------

    def _ensure_actors(self) -> list:
        """Start the actors if they are not running yet."""
        if self.actors is None:
            if not ray.is_initialized():
                raise RuntimeError("RayVecEnv lost its Ray connection: call ray.init(...) before using it")
            cpus = actor_cpus(self.n_actors) if self.num_cpus is None else float(self.num_cpus)
            self._cpus = cpus
            global _WORKER
            if _WORKER is None:
                _WORKER = ray.remote(_worker_class())
            worker = _WORKER.options(num_cpus=cpus, scheduling_strategy="SPREAD")
            self.actors = [worker.remote([self.env_fns[i] for i in g]) for g in self.groups]
            self._masks = [None] * self.num_envs
        return self.actors

    def _get(self, refs: list, actor_ids: Sequence[int]) -> list:
        """ray.get(refs) (refs[k] from actor actor_ids[k]), turning a dead actor into a RuntimeError that names
        its envs."""
        try:
            return ray.get(refs)
        except RayActorError as err:
            dead = []
            for a, ref in zip(actor_ids, refs):
                try:
                    ray.get(ref)
                except RayActorError:
                    dead.append(a)
            which = "; ".join(f"env{'s' if len(self.groups[a]) > 1 else ''} "
                              f"{', '.join(str(i) for i in self.groups[a])} (actor {a})" for a in dead) or "?"
            raise EnvActorDied(f"RayVecEnv: the Ray actor of {which} died ({type(err).__name__}); the rollout "
                               "cannot go on, restart training from its last checkpoint") from err

    def _warn_if_stuck(self, refs: list, after_s: float = 60.0) -> None:
        """Warn once when some actors have not answered after after_s: they are most likely waiting for CPUs the
        cluster does not have free (Ray queues them silently), e.g. another RayVecEnv still holds them."""
        _, waiting = ray.wait(refs, num_returns=len(refs), timeout=after_s)
        if waiting:
            warnings.warn(f"RayVecEnv: {len(waiting)} of {len(refs)} env actors have not answered after "
                          f"{after_s:.0f} s; they may be waiting for free CPUs (each asks for {self._cpus} CPU)",
                          stacklevel=3)

    def _call(self, indices: VecEnvIndices, method: str, *args) -> list:
        """actor.method(local indices, *args) on each actor that holds some of the envs, one call per actor;
        the answers in the order of indices."""
        idx = list(self._get_indices(indices))
        actors = self._ensure_actors()
        local: dict[int, list[int]] = {}
        for i in idx:
            a, j = self._where[i]
            local.setdefault(a, []).append(j)
        ids = list(local)
        answers = self._get([getattr(actors[a], method).remote(local[a], *args) for a in ids], ids)
        by_env = {}
        for a, out in zip(ids, answers):
            for j, value in zip(local[a], out):
                by_env[self.groups[a][j]] = value
        return [by_env[i] for i in idx]

    # -- VecEnv --------------------------------------------------------------------------------------------

    def reset(self) -> VecEnvObs:
        actors = self._ensure_actors()
        self._pending = None
        refs = [a.reset.remote([self._seeds[i] for i in g], [self._options[i] for i in g])
                for a, g in zip(actors, self.groups)]
        self._warn_if_stuck(refs)
        for g, (obs, infos, masks) in zip(self.groups, self._get(refs, range(self.n_actors))):
            for i, o, info, m in zip(g, obs, infos, masks):
                self.reset_infos[i] = info
                self._masks[i] = m
                self._save_obs(i, o)
        # Seeds and options are only used once
        self._reset_seeds()
        self._reset_options()
        return self._obs_from_buf()

    def step_async(self, actions: np.ndarray) -> None:
        actors = self._ensure_actors()
        self._pending = [a.step.remote(actions[g[0]:g[-1] + 1]) for a, g in zip(actors, self.groups)]

    def step_wait(self) -> VecEnvStepReturn:
        if self._pending is None:
            raise RuntimeError("RayVecEnv.step_wait() without a step_async() before it")
        refs, self._pending = self._pending, None
        for g, out in zip(self.groups, self._get(refs, range(self.n_actors))):
            for i, obs, reward, done, info, reset_info, masks in zip(g, *out):
                self.buf_rews[i] = reward
                self.buf_dones[i] = done
                self.buf_infos[i] = info
                if done:
                    self.reset_infos[i] = reset_info
                self._masks[i] = masks
                self._save_obs(i, obs)
        return self._obs_from_buf(), np.copy(self.buf_rews), np.copy(self.buf_dones), deepcopy(self.buf_infos)

    def close(self) -> None:
        """Close the envs and kill their actors (a dead actor is skipped)."""
        if self.actors is None:
            return
        actors, self.actors, self._pending = self.actors, None, None
        for ref in [a.close.remote() for a in actors]:
            try:
                ray.get(ref, timeout=30)
            except Exception:  # noqa: BLE001 - a dead or stuck actor is killed below all the same
                pass
        for a in actors:
            ray.kill(a)

    def get_images(self) -> Sequence[Optional[np.ndarray]]:
        if self.render_mode != "rgb_array":
            warnings.warn(
                f"The render mode is {self.render_mode}, but this method assumes it is `rgb_array` to obtain images."
            )
            return [None for _ in range(self.num_envs)]
        return self._call(None, "render")

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        """Return attribute from vectorized environment (see base class)."""
        if self._local is not None:  # VecEnv.__init__ asks for render_mode before any actor exists
            return [self._local.get_wrapper_attr(attr_name) for _ in self._get_indices(indices)]
        return self._call(indices, "get_attr", attr_name)

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        """Set attribute inside vectorized environments (see base class)."""
        idx = list(self._get_indices(indices))
        self._call(idx, "set_attr", attr_name, value)
        for i in idx:
            self._masks[i] = None  # the env may have changed under its cached masks

    def env_method(self, method_name: str, *method_args, indices: VecEnvIndices = None, **method_kwargs) -> list[Any]:
        """Call instance methods of vectorized environments. action_masks() with no arguments is answered from the
        masks that came back with the last step or reset."""
        idx = list(self._get_indices(indices))
        if method_name == MASKS and not method_args and not method_kwargs:
            missing = [i for i in idx if self._masks[i] is None]
            if missing:
                for i, m in zip(missing, self._call(missing, "env_method", MASKS, (), {})):
                    self._masks[i] = np.asarray(m)
            return [self._masks[i].copy() for i in idx]
        out = self._call(idx, "env_method", method_name, method_args, method_kwargs)
        for i in idx:
            self._masks[i] = None  # the method may have moved the env
        return out

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper], indices: VecEnvIndices = None) -> list[bool]:
        """Check if worker environments are wrapped with a given wrapper"""
        return self._call(indices, "is_wrapped", wrapper_class)

    # -- buffers (as DummyVecEnv) --------------------------------------------------------------------------

    def _save_obs(self, env_idx: int, obs: VecEnvObs) -> None:
        for key in self.keys:
            if key is None:
                self.buf_obs[key][env_idx] = obs
            else:
                self.buf_obs[key][env_idx] = obs[key]  # type: ignore[call-overload]

    def _obs_from_buf(self) -> VecEnvObs:
        return dict_to_obs(self.observation_space, deepcopy(self.buf_obs))
