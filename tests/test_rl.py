"""The learned router: environment, masks, rewards, a training smoke run, and drl routing."""

from __future__ import annotations

import random
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

gym = pytest.importorskip("gymnasium")

from pipetool.grid import STEP  # noqa: E402
from pipetool.rl.config import RewardConfig, TrainConfig  # noqa: E402
from pipetool.rl.env import ENV_ID, PipeRoutingEnv, RoutingTask  # noqa: E402
from pipetool.rl.features import GROUP_SIZES, obs_size  # noqa: E402
from pipetool.scene import scene_from_dict  # noqa: E402

from conftest import tiny_scene  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "models" / "drl-length+elbow+install.zip"


def corridor(**over):
    """A 0.5 x 0.3 x 0.3 m room, no obstacles: start cell (0,1,1) heading +x, end cell (4,1,1) entered along +x."""
    return scene_from_dict(tiny_scene(room=[0.5, 0.3, 0.3], obstacles=[],
                                      pipes=[{"id": "p1", "start": [0.0, 0.15, 0.15], "end": [0.5, 0.15, 0.15]}],
                                      **over))


def corridor_env(preset: str) -> PipeRoutingEnv:
    env = PipeRoutingEnv(preset=preset)
    env.reset(seed=0, options={"task": RoutingTask.for_pipe(corridor(), 0)})
    return env


def test_env_checker_and_registration():
    from gymnasium.utils.env_checker import check_env

    check_env(PipeRoutingEnv(), skip_render_check=True)
    env = gym.make(ENV_ID)
    obs, _ = env.reset(seed=1)
    assert obs.shape == (obs_size(),) == (sum(GROUP_SIZES.values()),)
    assert env.observation_space.contains(obs)


def test_dropping_a_group_shrinks_the_observation():
    env = PipeRoutingEnv(drop=("angle",))
    obs, _ = env.reset(seed=2)
    assert obs.shape == (obs_size() - GROUP_SIZES["angle"],)


def rollout(seed: int, n: int = 300):
    env = PipeRoutingEnv()
    obs, _ = env.reset(seed=seed)
    rnd = random.Random(seed)
    out = [obs]
    for _ in range(n):
        valid = np.flatnonzero(env.action_masks())
        obs, r, term, trunc, info = env.step(int(valid[rnd.randrange(len(valid))]))
        out += [obs, r]
        if term or trunc:
            break
    return out, env.task.cells


def test_seeded_rollout_is_reproducible():
    a, cells_a = rollout(11)
    b, cells_b = rollout(11)
    c, _ = rollout(12)
    assert cells_a == cells_b and all(np.array_equal(x, y) for x, y in zip(a, b))
    assert not np.array_equal(a[0], c[0])


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_mask_never_allows_a_blocked_move(seed):
    env = PipeRoutingEnv()
    env.reset(seed=seed)
    task = env.task
    usable = task.base_occ == 0
    rnd = random.Random(seed)
    for _ in range(400):
        mask = env.action_masks()
        c = np.array(task.cell)
        for m in range(6):
            nb = c + STEP[m]
            inside = bool(((nb >= 0) & (nb < usable.shape)).all())
            free = inside and usable[tuple(nb)] and tuple(nb) not in task.cells
            u_turn = task.heading != 6 and m == (task.heading ^ 1)
            if mask[m]:
                assert free and not u_turn
            elif free and not u_turn:  # the only other reason: entering the end against its heading
                assert tuple(nb) == task.end.ijk
        valid = np.flatnonzero(mask)
        _, _, term, trunc, info = env.step(int(valid[rnd.randrange(len(valid))]))
        if term or trunc:
            break


def test_reward_terms_on_a_hand_made_room():
    # Along the corridor's axis cells 1-3 have d = 1, so each move there is -0.5 (step) + 1 (closer) - 0.15
    # (install); the end cell touches the far wall (d = 0), and reaching it adds +100.
    env = corridor_env("length+elbow+install")
    rewards = []
    for _ in range(4):
        _, r, term, _, info = env.step(0)
        rewards.append(r)
    assert term and info["is_success"]
    assert rewards == pytest.approx([0.35, 0.35, 0.35, -0.5 + 1 + 100])
    # A first move sideways: an elbow (-5), further (-1), into a cell touching two faces (d = 0).
    env = corridor_env("length+elbow+install")
    assert env.step(2)[1] == pytest.approx(-0.5 - 1 - 5)
    env = corridor_env("length")  # elbow and installation terms off
    assert env.step(2)[1] == pytest.approx(-0.5 - 1)
    env = PipeRoutingEnv(reward=RewardConfig.for_preset("length+elbow", elbow=-20.0))
    env.reset(seed=0, options={"task": RoutingTask.for_pipe(corridor(), 0)})
    assert env.step(2)[1] == pytest.approx(-0.5 - 1 - 20)
    env = corridor_env("length+elbow+install")
    _, r, term, _, info = env.step(1)  # -x leaves the room: masked, so a collision
    assert term and info["reason"] == "collision" and r == RewardConfig().fail


@pytest.fixture(scope="module")
def tiny_model(tmp_path_factory):
    from pipetool.rl.train import train

    out = tmp_path_factory.mktemp("model") / "tiny.zip"
    cfg = TrainConfig(timesteps=256, n_envs=2, n_steps=64, batch_size=64, n_epochs=1, bc_rooms=4,
                      dagger_rounds=1, dagger_rooms=2, eval_rooms=2, eval_every=128, critic_warmup_rooms=2)
    meta = train(cfg, out, log=lambda line: None)
    return out, meta


def test_training_smoke_saves_and_reloads(tiny_model, tmp_path):
    from pipetool.rl.policy import load_policy

    out, meta = tiny_model
    assert out.exists() and out.with_suffix(".yaml").exists() and out.with_suffix(".log.csv").exists()
    side = yaml.safe_load(out.with_suffix(".yaml").read_text())
    assert side["timesteps"] >= 256 and side["config"]["preset"] == "length+elbow+install"
    assert set(side["final_eval"]) >= {"success_rate", "cost_ratio", "route_ms_median", "observe_ms_median"}
    log = out.with_suffix(".log.csv").read_text().splitlines()
    assert log[0].startswith("phase,timesteps,wall_s,success_rate,cost_ratio") and len(log) >= 4
    policy = load_policy(out)
    assert policy.layers[0][0].shape == (256, obs_size())


def test_numpy_policy_matches_torch(tiny_model):
    import torch
    from sb3_contrib import MaskablePPO

    from pipetool.rl.policy import NumpyPolicy

    model = MaskablePPO.load(str(tiny_model[0]), device="cpu")
    fast = NumpyPolicy.from_sb3(model, "length+elbow+install", ())
    env = PipeRoutingEnv()
    for seed in range(5):
        obs, _ = env.reset(seed=seed)
        mask = env.action_masks()
        with torch.no_grad():
            dist = model.policy.get_distribution(torch.as_tensor(obs[None]), action_masks=mask[None])
            want = dist.distribution.logits[0].numpy()
        got = np.where(mask, fast.logits(obs), -np.inf)
        got = got - np.log(np.exp(got - got.max()).sum()) - got.max()  # log-softmax, as torch's logits are
        assert np.allclose(got[mask], want[mask], atol=1e-4)
        assert fast.act(obs, mask) == int(np.argmax(np.where(mask, want, -np.inf)))


@pytest.mark.skipif(not SHIPPED.exists(), reason="no shipped model yet")
def test_shipped_model_routes_the_tiny_scene(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    out = tmp_path / "d.layout.yaml"
    r = cli("route", p, "--method", "drl", "--out", out)
    assert r.exit_code == 0, r.output
    assert cli("score", out).exit_code == 0


def test_bad_model_file_is_a_clear_error(cli, write_yaml, tmp_path):
    p = write_yaml(tiny_scene())
    bad = tmp_path / "bad.zip"
    bad.write_text("not a zip")
    r = cli("route", p, "--method", "drl", "--model", bad)
    assert r.exit_code == 1
    assert r.stderr.startswith(f"Error: {bad}: not a pipetool model (MaskablePPO zip): ")
    assert "Traceback" not in r.output
    r = cli("route", p, "--method", "drl", "--model", tmp_path / "none.zip")
    assert r.exit_code == 1 and r.stderr == (f"Error: {tmp_path / 'none.zip'}: no such model file (train one with "
                                             "`pipetool train`, or use the shipped models in models/)\n")
    r = cli("route", p, "--model", bad)
    assert r.exit_code == 2 and r.stderr == "Error: --model: only with --method drl\n"


def test_resume_continues_from_the_checkpoint(tiny_model, tmp_path):
    import shutil

    from pipetool.rl.train import train

    src, meta = tiny_model
    for f in src.parent.iterdir():  # a copy, so that the module's fixture stays as it was
        shutil.copy(f, tmp_path / f.name)
    out = tmp_path / src.name
    ckpt = out.with_name(out.stem + ".ckpt.zip")
    before = out.with_suffix(".log.csv").read_text().splitlines()
    cfg = TrainConfig(timesteps=128, n_envs=2, n_steps=64, batch_size=64, n_epochs=1, eval_rooms=2, eval_every=10**6)
    again = train(cfg, out, resume=ckpt, log=lambda line: None)
    assert again["timesteps"] >= meta["timesteps"] + 128
    after = out.with_suffix(".log.csv").read_text().splitlines()
    assert after[: len(before)] == before and len(after) == len(before) + 1  # history kept, one new evaluation
    assert again["wall_time_s"] >= meta["wall_time_s"]


def test_final_elbow_into_the_end():
    # 5 x 5 x 1 cells: start on x=0 heading +x, end on y=Y, to be entered along +y.
    doc = tiny_scene(room=[0.5, 0.5, 0.1], obstacles=[],
                     pipes=[{"id": "p1", "start": [0.0, 0.05, 0.05], "end": [0.45, 0.5, 0.05]}])
    from pipetool.metrics import elbows

    for moves, want_elbows, last in (([0] * 4 + [2] * 4, 1, 100.5), ([2] * 4 + [0] * 4, 3, 95.5)):
        env = PipeRoutingEnv()
        env.reset(seed=0, options={"task": RoutingTask.for_pipe(scene_from_dict(doc), 0)})
        rewards = [env.step(m)[1] for m in moves]
        assert env.task.done and rewards[-1] == pytest.approx(last)  # the second enters against +y: -5
        assert env.task.elbows == want_elbows == elbows(np.array(env.task.cells), 0, 2)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 10**6), data=st.data())
def test_mask_with_interior_ports(seed, data):
    """Interior ports with a required heading (or none): the mask never allows entering the end against it."""
    from pipetool.generate import generate_room
    from pipetool.grid import blocked_grid
    from pipetool.scene import HEADINGS, Pipe, Scene

    room = generate_room(seed, 0)
    free = np.argwhere(~blocked_grid(room))
    a, b = (free[data.draw(st.integers(0, len(free) - 1))] for _ in range(2))
    if (a == b).all():
        return
    centre = lambda c: tuple(round((v + 0.5) * room.cell, 4) for v in c)  # noqa: E731
    sd = data.draw(st.sampled_from([None, *HEADINGS]))
    ed = data.draw(st.sampled_from([None, *HEADINGS]))
    scene = Scene(room.name, room.room, room.obstacles, (Pipe("p", centre(a), centre(b), start_dir=sd, end_dir=ed),),
                  room.cell)
    env = PipeRoutingEnv()
    env.reset(seed=seed, options={"task": RoutingTask.for_pipe(scene, 0)})
    task = env.task
    rnd = random.Random(seed)
    for _ in range(300):
        mask = env.action_masks()
        for m in range(6):
            nb = tuple(int(v) for v in np.add(task.cell, STEP[m]))
            if mask[m] and nb == task.end.ijk and task.end.heading != 6:
                assert m != (task.end.heading ^ 1)
        valid = np.flatnonzero(mask)
        if not len(valid):
            break
        _, _, term, trunc, _ = env.step(int(valid[rnd.randrange(len(valid))]))
        if term or trunc:
            break


def test_drl_failure_is_recorded_with_exit_3(cli, write_yaml, tmp_path, tiny_model):
    model = SHIPPED if SHIPPED.exists() else tiny_model[0]
    doc = tiny_scene(obstacles=[{"kind": "wall", "min": [0.4, 0.0, 0.0], "max": [0.5, 0.6, 0.5]}])
    out = tmp_path / "d.layout.yaml"
    r = cli("route", write_yaml(doc), "--method", "drl", "--model", model, "--out", out)
    assert r.exit_code == 3
    route = yaml.safe_load(out.read_text())["routes"][0]
    assert route["status"] == "failed" and route["reason"].startswith("the policy did not reach the end: ")
