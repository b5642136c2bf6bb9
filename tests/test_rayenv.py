"""RayVecEnv against DummyVecEnv on the real 2-node test cluster (the session fixture ray_cluster)."""
from __future__ import annotations

import numpy as np
import pytest
from gymnasium.wrappers import TimeLimit

pytestmark = pytest.mark.xdist_group("ray")
ray = pytest.importorskip("ray", reason="Ray is not installed (make installs pipetool[ray])")

from stable_baselines3.common.vec_env import DummyVecEnv  # noqa: E402

from pipetool.rl.config import TrainConfig  # noqa: E402
from pipetool.rl.env import PipeRoutingEnv  # noqa: E402
from pipetool.rl.rayenv import RayVecEnv, actor_cpus  # noqa: E402

N_ENVS = 3
STEPS = 240  # with seed(7) and this rng, an env hits its step limit (224 moves) and auto-resets


def factories(n: int = N_ENVS) -> list:
    """Env factories as pipetool.rl.train builds them (make(rank))."""
    cfg = TrainConfig(rooms="wide")  # small rooms first: episodes end, some at the step limit, within STEPS

    def make(rank: int):
        def f():
            env = PipeRoutingEnv(reward=cfg.scaled_reward(), drop=cfg.drop, rooms=cfg.rooms,
                                 guide_block=cfg.guide_block)
            env.reset(seed=cfg.seed * 1000 + rank)
            return env
        return f

    return [make(i) for i in range(n)]


@pytest.fixture(scope="module")
def shared_venv(ray_cluster):
    """One 3-env RayVecEnv on the default 2 actors (one per CPU: envs 0, 1 and env 2), for the tests that leave
    its envs as they found them (actors take seconds to start). Half a CPU each, so other tests' actors fit."""
    venv = RayVecEnv(factories(), num_cpus=0.5)
    try:
        yield venv
    finally:
        venv.close()


def masks_of(venv) -> np.ndarray:
    return np.stack(venv.env_method("action_masks"))


def test_defaults(shared_venv):
    assert shared_venv.n_actors == 2 and shared_venv.groups == [[0, 1], [2]]  # one actor per CPU of the cluster
    assert RayVecEnv(factories(1)).n_actors == 1  # never more actors than envs
    assert (actor_cpus(2), actor_cpus(3), actor_cpus(4)) == (1.0, 0.5, 0.5)  # packed onto two 1-CPU nodes
    with pytest.raises(ValueError, match="actors must be between 1 and"):
        RayVecEnv(factories(2), actors=3)


@pytest.mark.parametrize("n_envs, actors", [(3, None), (4, 1)], ids=["3envs-2actors", "4envs-1actor"])
def test_same_as_dummy_vec_env(request, n_envs, actors):
    """Bit for bit DummyVecEnv's: 3 envs on 2 actors (the shared venv: uneven groups), 4 envs on 1 actor (the
    test's own venv, whose actor is then killed: the next step names the envs it held)."""
    if actors is None:
        ray_venv = request.getfixturevalue("shared_venv")
    else:
        ray_venv = RayVecEnv(factories(n_envs), num_cpus=0.05, actors=actors)
        request.addfinalizer(ray_venv.close)
    assert ray_venv.n_actors == (actors or 2)
    dummy = DummyVecEnv(factories(n_envs))
    assert ray_venv.observation_space == dummy.observation_space and ray_venv.action_space == dummy.action_space
    dummy.seed(7)
    ray_venv.seed(7)
    np.testing.assert_array_equal(ray_venv.reset(), dummy.reset())
    assert ray_venv.reset_infos == dummy.reset_infos
    rng = np.random.default_rng(0)
    dones = truncated = 0
    for _ in range(STEPS):
        m = masks_of(dummy)
        np.testing.assert_array_equal(masks_of(ray_venv), m)
        actions = np.array([rng.choice(np.flatnonzero(row)) for row in m])
        o1, r1, d1, i1 = dummy.step(actions)
        o2, r2, d2, i2 = ray_venv.step(actions)
        np.testing.assert_array_equal(o2, o1)
        assert o2.dtype == o1.dtype and r2.dtype == r1.dtype == np.float32 and d2.dtype == d1.dtype == bool
        np.testing.assert_array_equal(r2, r1)
        np.testing.assert_array_equal(d2, d1)
        for a, b in zip(i2, i1):
            assert a.keys() == b.keys()
            for k in a:
                if k == "terminal_observation":
                    np.testing.assert_array_equal(a[k], b[k])
                else:
                    assert a[k] == b[k], k
        assert ray_venv.reset_infos == dummy.reset_infos
        dones += int(d1.sum())
        truncated += sum(info["TimeLimit.truncated"] for info in i1)
    np.testing.assert_array_equal(masks_of(ray_venv), masks_of(dummy))
    assert dones >= 1 and truncated >= 1  # episodes ended, one at its step limit, and auto-reset within the run
    # A second seeded reset reseeds env i with s + i, as DummyVecEnv does.
    dummy.seed(11)
    ray_venv.seed(11)
    np.testing.assert_array_equal(ray_venv.reset(), dummy.reset())
    np.testing.assert_array_equal(masks_of(ray_venv), masks_of(dummy))
    dummy.close()
    if actors is not None:
        ray.kill(ray_venv.actors[0])
        with pytest.raises(RuntimeError, match=r"the Ray actor of envs 0, 1, 2, 3 \(actor 0\) died"):
            ray_venv.step(actions)
        # close() (the finalizer) skips the dead actor


def test_maskable_ppo_learns(shared_venv):
    from sb3_contrib import MaskablePPO

    fresh = RayVecEnv(factories())
    model = MaskablePPO("MlpPolicy", fresh, n_steps=32, batch_size=32, n_epochs=1, seed=0, device="cpu")
    assert fresh.actors is None  # a model can be built before the actors take CPUs
    model.set_env(shared_venv)  # whose actors run already
    model.learn(64)
    assert model.num_timesteps >= 64


def test_attr_and_method_round_trip(shared_venv):
    ray_venv = shared_venv
    ray_venv.reset()
    assert ray_venv.get_attr("max_steps", indices=1) == [None]
    ray_venv.set_attr("max_steps", 5, indices=[2, 1])  # env 2 on actor 1, env 1 on actor 0
    assert ray_venv.get_attr("max_steps") == [None, 5, 5]
    assert ray_venv.get_attr("max_steps", indices=[2, 0]) == [5, None]
    ray_venv.set_attr("max_steps", None, indices=[1, 2])
    masks = ray_venv.env_method("action_masks", indices=[1])
    assert len(masks) == 1 and masks[0].dtype == bool and masks[0].shape == (6,)
    obs, info = ray_venv.env_method("reset", seed=3, indices=1)[0]  # goes to the actor, not the mask cache
    assert obs.shape == ray_venv.observation_space.shape and info == {}
    cfg = TrainConfig(rooms="wide")  # small rooms first: episodes end, some at the step limit, within STEPS
    local = PipeRoutingEnv(reward=cfg.scaled_reward(), drop=cfg.drop, rooms=cfg.rooms, guide_block=cfg.guide_block)
    local.reset(seed=3)
    np.testing.assert_array_equal(ray_venv.env_method("action_masks", indices=1)[0], local.action_masks())
    assert ray_venv.env_is_wrapped(TimeLimit) == [False, False, False]


def test_needs_ray_connection(monkeypatch):
    monkeypatch.setattr(ray, "is_initialized", lambda: False)
    with pytest.raises(RuntimeError, match="ray.init"):
        RayVecEnv(factories(1))
