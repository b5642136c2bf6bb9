"""The learned router: environment, masks, rewards, a training smoke run, and drl routing."""

from __future__ import annotations

import io
import os
import pickle
import random
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

gym = pytest.importorskip("gymnasium")

from pipetool.grid import STEP  # noqa: E402
from pipetool.objective import PRESETS, Reward, Weights  # noqa: E402
from pipetool.rl.config import TrainConfig  # noqa: E402
from pipetool.rl.env import ENV_ID, PipeRoutingEnv, RoutingTask  # noqa: E402
from pipetool.rl.features import GROUP_SIZES, obs_size  # noqa: E402
from pipetool.scene import scene_from_dict  # noqa: E402

from conftest import tiny_scene  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHIPPED_DIR = ROOT / "pipetool" / "models"
SHIPPED = SHIPPED_DIR / "drl-length+elbow+install.zip"
TINY = dict(n_envs=2, n_steps=64, batch_size=64, n_epochs=1, eval_rooms=2)
"""A PPO run small enough for a test."""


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
    usable = task.usable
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
    env = corridor_env("length")  # weights (1, 0, 0): elbow and installation terms off
    assert env.step(2)[1] == pytest.approx(-1.0 - 1)
    env = PipeRoutingEnv(reward=TrainConfig(preset="length+elbow", elbow_reward=-20.0).reward())
    env.reset(seed=0, options={"task": RoutingTask.for_pipe(corridor(), 0)})
    assert env.step(2)[1] == pytest.approx(-0.5 - 1 - 20)
    env = corridor_env("length+elbow+install")
    _, r, term, _, info = env.step(1)  # -x leaves the room: masked, so a collision
    assert term and info["reason"] == "collision" and r == Reward(PRESETS["length+elbow+install"]).fail


@pytest.mark.parametrize("weights", [*PRESETS.values(), Weights(1.25, 3.0, 0.4), Weights(0.1, 0.0, 2.5)],
                         ids=[*PRESETS, "custom-a", "custom-b"])
def test_episode_rewards_sum_to_minus_the_route_cost(weights):
    """The reward is derived from the weights: over random masked episodes in generated rooms (with supports
    other than the default, so that d varies), the per-step rewards sum to -REWARD_SCALE x the objective's
    cost of the route laid, plus the success bonus (or the failure penalty), plus the closer/further terms,
    which telescope to the change in Manhattan distance to the end."""
    from dataclasses import replace

    from pipetool.generate import generate_room
    from pipetool.objective import REWARD_SCALE, elbows, install_sum, moves

    reward = Reward(weights)
    rng = random.Random(7)
    successes = 0
    for seed in range(12):
        scene = generate_room(seed, 5)
        if seed % 2:
            scene = replace(scene, supports=("column", "floor"))
        env = PipeRoutingEnv(reward=reward, max_steps=400)
        env.reset(seed=seed, options={"task": RoutingTask.for_pipe(scene, 0)})
        task = env.task
        total, info = 0.0, {}
        for _ in range(400):
            mask = env.action_masks()
            # Mostly towards the end, so that many episodes succeed; random otherwise.
            ok = np.flatnonzero(mask)
            good = [m for m in ok if abs(np.array(task.end.ijk) - (np.array(task.cell) + STEP[m])).sum()
                    < abs(np.array(task.end.ijk) - np.array(task.cell)).sum()]
            m = rng.choice(good) if good and rng.random() < 0.8 else rng.choice(list(ok))
            _, r, term, trunc, info = env.step(int(m))
            total += r
            if term or trunc:
                break
        cells = np.array(task.cells)
        start, here = np.array(task.start.ijk), np.array(task.cell)
        end = np.array(task.end.ijk)
        closer = abs(end - start).sum() - abs(end - here).sum()
        w = weights
        # The objective's cost of the cells laid so far (the end heading's elbow only once the end is reached).
        end_heading = task.end.heading if info.get("is_success") else 6
        cost = (w.length * moves(cells) + w.elbow * elbows(cells, task.start.heading, end_heading)
                + w.install * install_sum(cells, task.d))
        bonus = reward.success if info.get("is_success") else reward.fail if term else 0.0
        successes += bool(info.get("is_success"))
        assert total == pytest.approx(-REWARD_SCALE * cost + bonus + closer * reward.closer, rel=1e-9, abs=1e-9)
    assert successes >= 4


@pytest.fixture(scope="module")
def tiny_model(tmp_path_factory):
    from pipetool.rl.train import train

    out = tmp_path_factory.mktemp("model") / "tiny.zip"
    cfg = TrainConfig(timesteps=256, n_envs=2, n_steps=64, batch_size=64, n_epochs=1, bc_rooms=4,
                      dagger_rounds=1, dagger_rooms=2, eval_rooms=2, eval_every=128, critic_warmup_rooms=2)
    meta = train(cfg, out, log=lambda line: None)
    return out, meta


def test_training_smoke_saves_and_reloads(tiny_model, tmp_path):
    from pipetool.rl.modelfile import MODEL_META, read_model_metadata
    from pipetool.rl.modelfile import load_policy

    out, meta = tiny_model
    assert out.exists() and out.with_suffix(".yaml").exists() and out.with_suffix(".log.csv").exists()
    side = yaml.safe_load(out.with_suffix(".yaml").read_text())
    assert side == read_model_metadata(out) == meta and side["format"] == "pipetool/model-2"  # the copy is the inside
    with zipfile.ZipFile(out) as z:
        assert z.namelist() == [MODEL_META, "layer0.weight.npy", "layer0.bias.npy", "layer1.weight.npy",
                                "layer1.bias.npy", "head.weight.npy", "head.bias.npy"]
    assert [r["timesteps"] for r in side["evaluations"]] == [int(line.split(",")[1]) for line in
                                                             out.with_suffix(".log.csv").read_text().splitlines()[1:]]
    assert side["timesteps"] >= 256 and side["config"]["preset"] == "length+elbow+install"
    assert set(side["final_eval"]) >= {"success_rate", "cost_ratio", "route_ms_median", "observe_ms_median"}
    log = out.with_suffix(".log.csv").read_text().splitlines()
    assert log[0].startswith("phase,timesteps,wall_s,success_rate,cost_ratio") and len(log) >= 4
    policy = load_policy(out)
    assert policy.layers[0][0].shape == (256, obs_size())


def test_numpy_policy_matches_torch(tiny_model):
    import torch

    from pipetool.rl.policy import NumpyPolicy
    from pipetool.rl.train import ckpt_path, load_checkpoint_model

    model = load_checkpoint_model(ckpt_path(tiny_model[0]))  # a fresh MaskablePPO with the checkpoint's state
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
    assert r.stderr.startswith(f"Error: {bad}: not a pipetool model (pipetool/model-2 zip): ")
    assert "Traceback" not in r.output
    r = cli("route", p, "--method", "drl", "--model", tmp_path / "none.zip")
    assert r.exit_code == 1 and r.stderr == (f"Error: {tmp_path / 'none.zip'}: no such model file (train one with "
                                             "`pipetool train`, or leave out --model to use the shipped one)\n")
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
    from pipetool.objective import elbows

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


# --- model files are data only (issue: a shared model must never run code) -----------------------------


class _Payload:
    """Unpickling this creates `path`: what a hostile model's pickled entry would do (or worse)."""

    def __init__(self, path: Path):
        self.path = str(path)

    def __reduce__(self):
        return open, (self.path, "w")


def sb3_style_zip(path: Path, marker: Path) -> Path:
    """A stable-baselines3-style model whose `data` (JSON with a ":serialized:" pickle, as SB3 writes it) and
    `policy.pth` run the payload when unpickled."""
    import base64
    import json

    blob = pickle.dumps(_Payload(marker))
    data = {"policy_class": {":type:": "<class 'abc.ABCMeta'>", ":serialized:": base64.b64encode(blob).decode()}}
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("data", json.dumps(data))
        z.writestr("pytorch_variables.pth", blob)
        z.writestr("policy.pth", blob)
        z.writestr("_stable_baselines3_version", "2.9.2")
    return path


EVIL_MESSAGE = ("`data` is a pickled entry (a stable-baselines3 model?); pipetool loads only data-only models "
                "(pipetool/model-2: pipetool-model.yaml and .npy arrays): retrain it with `pipetool train`")


def test_a_pickled_model_is_refused_without_running_it(cli, write_yaml, tmp_path):
    import base64
    import json

    from pipetool.errors import InputError
    from pipetool.rl.modelfile import load_policy

    canary, marker = tmp_path / "canary", tmp_path / "pwned"
    evil = sb3_style_zip(tmp_path / "evil.zip", marker)
    # The payload is live: unpickling the entry SB3 would unpickle creates the file it names.
    live = sb3_style_zip(tmp_path / "live.zip", canary)
    blob = json.loads(zipfile.ZipFile(live).read("data"))["policy_class"][":serialized:"]
    pickle.loads(base64.b64decode(blob))
    assert canary.exists()

    with pytest.raises(InputError) as e:
        load_policy(evil)
    assert str(e.value) == f"{evil}: {EVIL_MESSAGE}"
    r = cli("route", write_yaml(tiny_scene()), "--method", "drl", "--model", evil)
    assert r.exit_code == 1 and r.stderr == f"Error: {evil}: {EVIL_MESSAGE}\n"
    assert not marker.exists()


def _tiny_model_bytes(src: Path, change) -> bytes:
    """The entries of a real model, passed through change(entries: dict name -> bytes), zipped again."""
    with zipfile.ZipFile(src) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    change(entries)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for n, data in entries.items():
            z.writestr(n, data)
    return buf.getvalue()


def _npy(a, allow_pickle=False) -> bytes:
    b = io.BytesIO()
    np.save(b, a, allow_pickle=allow_pickle)
    return b.getvalue()


def _meta_edit(**over):
    def change(entries):
        meta = yaml.safe_load(entries["pipetool-model.yaml"])
        for k, v in over.items():
            meta[k] = v
        entries["pipetool-model.yaml"] = yaml.safe_dump(meta).encode()
    return change


def _config_edit(**over):
    def change(entries):
        meta = yaml.safe_load(entries["pipetool-model.yaml"])
        meta["config"].update(over)
        for k in [k for k, v in over.items() if v is None]:
            del meta["config"][k]
        entries["pipetool-model.yaml"] = yaml.safe_dump(meta).encode()
    return change


def test_a_model_records_its_guide_block_and_one_without_is_from_before_issue_29(tiny_model, tmp_path):
    from pipetool.rl.features import GUIDE_BLOCK, GUIDE_BLOCK_OLD
    from pipetool.rl.modelfile import load_policy, read_model_metadata

    assert read_model_metadata(tiny_model[0])["config"]["guide_block"] == GUIDE_BLOCK == 1
    assert load_policy(tiny_model[0]).guide_block == GUIDE_BLOCK
    old = tmp_path / "old.zip"
    old.write_bytes(_tiny_model_bytes(tiny_model[0], _config_edit(guide_block=None)))
    assert load_policy(old).guide_block == GUIDE_BLOCK_OLD == 2


MALFORMED = {
    "object array": (lambda e, m: e.__setitem__("head.bias.npy", _npy(np.array([_Payload(m)] * 6, dtype=object), True)),
                     "entry `head.bias.npy` holds Python objects or records (object); pipetool reads only plain "
                     "numeric arrays"),
    "wrong shape": (lambda e, m: e.__setitem__("head.weight.npy", _npy(np.zeros((5, 256), np.float32))),
                    "entry `head.weight.npy`: shape (5, 256), expected (6, 256): retrain it with `pipetool train`"),
    "float64 weights": (lambda e, m: e.__setitem__("head.bias.npy", _npy(np.zeros(6))),
                        "entry `head.bias.npy`: dtype <f8, expected <f4"),
    "no metadata": (lambda e, m: e.pop("pipetool-model.yaml"),
                    "no `pipetool-model.yaml` entry: not a pipetool model (pipetool/model-2): retrain it with "
                    "`pipetool train`"),
    "unknown format": (lambda e, m: _meta_edit(format="pipetool/model-9")(e),
                       "pipetool-model.yaml: format: 'pipetool/model-9' is not 'pipetool/model-2' (the only model "
                       "format this pipetool reads): retrain it with `pipetool train`"),
    "net against shapes": (lambda e, m: _meta_edit(config={"preset": "length", "net": [128, 256], "drop": []})(e),
                           "entry `layer0.weight.npy`: shape (256, 112), expected (128, 112): retrain it with "
                           "`pipetool train`"),
    "observation size": (lambda e, m: _meta_edit(observation_size=78)(e),
                         "model expects 78 observation features, this pipetool computes 112 (drop=[]): retrain it "
                         "with `pipetool train`"),
    "guide block": (lambda e, m: _config_edit(guide_block=0)(e),
                    "pipetool-model.yaml: config.guide_block: 0 is not a whole number from 1 to 4"),
    "extra entry": (lambda e, m: e.__setitem__("notes.txt", b"hi"),
                    "unexpected entry `notes.txt`; expected a model (pipetool/model-2 zip: pipetool-model.yaml and "
                    ".npy arrays)"),
    "missing layer": (lambda e, m: e.pop("layer1.bias.npy"),
                      "missing entry `layer1.bias.npy`; expected a model (pipetool/model-2 zip: pipetool-model.yaml "
                      "and .npy arrays)"),
    "pickle beside the weights": (lambda e, m: e.__setitem__("extra.pkl", pickle.dumps(_Payload(m))),
                                  "`extra.pkl` is a pickled entry; pipetool loads only data-only models "
                                  "(pipetool/model-2: pipetool-model.yaml and .npy arrays): retrain it with "
                                  "`pipetool train`"),
}


@pytest.mark.parametrize("case", list(MALFORMED))
def test_malformed_models_are_one_line_errors(tiny_model, tmp_path, case):
    from pipetool.errors import InputError
    from pipetool.rl.modelfile import load_policy

    change, message = MALFORMED[case]
    marker = tmp_path / "pwned"
    bad = tmp_path / "bad.zip"
    bad.write_bytes(_tiny_model_bytes(tiny_model[0], lambda e: change(e, marker)))
    with pytest.raises(InputError) as e:
        load_policy(bad)
    assert str(e.value) == f"{bad}: {message}"
    assert not marker.exists()


def test_metadata_is_read_with_the_safe_yaml_loader(tiny_model, tmp_path):
    from pipetool.errors import InputError
    from pipetool.rl.modelfile import load_policy

    marker = tmp_path / "pwned"
    bad = tmp_path / "bad.zip"
    tag = f"format: !!python/object/apply:builtins.open [{str(marker)!r}, 'w']\n".encode()
    bad.write_bytes(_tiny_model_bytes(tiny_model[0], lambda e: e.__setitem__("pipetool-model.yaml", tag)))
    with pytest.raises(InputError) as e:
        load_policy(bad)
    assert str(e.value).startswith(f"{bad}: pipetool-model.yaml: ") and "\n" not in str(e.value)
    assert not marker.exists()


def test_a_zip_bomb_is_refused_unread(tmp_path):
    """300 MB of zeros compress to 300 kB; the declared size is checked before anything is inflated."""
    from pipetool.errors import InputError
    from pipetool.rl.modelfile import MAX_MODEL_BYTES
    from pipetool.rl.modelfile import load_policy

    bomb = tmp_path / "bomb.zip"
    with zipfile.ZipFile(bomb, "w", zipfile.ZIP_DEFLATED, compresslevel=1) as z:
        z.writestr("pipetool-model.yaml", "format: pipetool/model-2\n")
        with z.open("layer0.weight.npy", "w", force_zip64=True) as f:
            chunk = bytes(2**20)
            for _ in range(300):
                f.write(chunk)
    assert bomb.stat().st_size < 2_000_000 and MAX_MODEL_BYTES == 256 * 2**20
    with pytest.raises(InputError) as e:
        load_policy(bomb)
    assert str(e.value) == (f"{bomb}: its entries declare 300 MiB uncompressed, more than the 256 MiB a pipetool model "
                            "may hold (a zip bomb?)")


def test_loading_and_routing_import_neither_torch_nor_sb3():
    code = ("import sys\n"
            "from pipetool.generate import generate_room\n"
            "from pipetool.objective import PRESETS\n"
            "from pipetool.problem import SceneProblems\n"
            "from pipetool.rl.solver import LearnedSolver\n"
            "solver = LearnedSolver.load(weights=PRESETS['length+elbow+install'])\n"
            "s = generate_room(1, 1)\n"
            "assert solver.solve(SceneProblems(s).problem(0), PRESETS['length+elbow+install']).cells is not None\n"
            "print(','.join(m for m in ('torch', 'stable_baselines3', 'sb3_contrib') if m in sys.modules))\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT / "tests")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == ""


def test_shipped_models_are_data_only_and_packaged(tmp_path, monkeypatch):
    from pipetool.rl.modelfile import MODEL_META, read_model_metadata
    from pipetool.rl.modelfile import load_policy
    from pipetool.rl.solver import SHIPPED_MODELS, default_model

    assert SHIPPED_MODELS == SHIPPED_DIR
    monkeypatch.chdir(tmp_path)
    assert default_model("length") == SHIPPED_DIR / "drl-length.zip"  # no ./models here
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "drl-length.zip").write_bytes((SHIPPED_DIR / "drl-length.zip").read_bytes())
    assert default_model("length") == Path("models") / "drl-length.zip"  # what `pipetool train` wrote comes first
    zips = sorted(SHIPPED_DIR.glob("drl-*.zip")) + sorted((SHIPPED_DIR / "ablations").glob("*.zip"))
    assert [z.name for z in zips] == ["drl-length+elbow+install.zip", "drl-length+elbow.zip", "drl-length.zip",
                                      "elbow-20.zip", "no-angle.zip"]
    for z in zips:
        with zipfile.ZipFile(z) as f:
            names = f.namelist()
        assert names[0] == MODEL_META and all(n.endswith(".npy") for n in names[1:]), names
        meta = read_model_metadata(z)
        assert yaml.safe_load(z.with_suffix(".yaml").read_text()) == meta  # the readable copy is the inside
        assert z.with_suffix(".log.csv").exists() and len(meta["evaluations"]) >= 10
        policy = load_policy(z)
        assert policy.preset == meta["config"]["preset"]
        drop = meta["config"]["drop"]
        if z.parent == SHIPPED_DIR:  # the shipped routers observe the guide
            assert list(policy.drop) == drop and "guide" not in drop
        elif list(policy.drop) != drop:  # an ablation trained before the guide existed
            assert list(policy.drop) == drop + ["guide"] and meta["observation_size"] == obs_size((*drop, "guide"))


# --- training: output checked first, nothing replaced until the end, data-only checkpoints ------------


def _no_training(monkeypatch):
    import pipetool.rl.train as tr

    def boom(*a, **k):
        raise AssertionError("training work started")

    for name in ("collect", "PipeRoutingEnv", "_new_model"):
        monkeypatch.setattr(tr, name, boom)
    monkeypatch.setattr(tr.EvalSet, "build", boom)


def test_an_unwritable_output_fails_before_any_training(cli, tmp_path, monkeypatch):
    from pipetool.errors import OutputError
    from pipetool.rl.train import train

    _no_training(monkeypatch)
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    out = blocker / "m.zip"  # its folder is a regular file: as root, the only way to be refused writing
    r = cli("train", "--out", out, "--timesteps", "0", "--bc-rooms", "0")
    assert r.exit_code == 1 and r.stderr == f"Error: {out}: cannot write: {blocker} is not a folder\n"

    def refuse(*a, **k):  # a read-only folder, as a user who is not root sees one
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr("pipetool.fileio.tempfile.mkstemp", refuse)  # the probe is fileio.temp_beside
    with pytest.raises(OutputError) as e:
        train(TrainConfig(), tmp_path / "ro" / "m.zip")
    assert str(e.value) == f"{tmp_path / 'ro' / 'm.zip'}: cannot write: Permission denied"


def test_train_checkpoint_every_option(cli, tmp_path, monkeypatch):
    """`pipetool train --checkpoint-every N` sets TrainConfig.checkpoint_every (the CLI's part)."""
    import inspect

    import pipetool.cli

    if "checkpoint_every" not in inspect.signature(pipetool.cli.train).parameters:
        pytest.skip("pipetool train has no --checkpoint-every yet")
    seen = {}

    def fake(cfg, out, **kw):
        seen["cfg"] = cfg
        return {"final_eval": {"success_rate": 1.0, "cost_ratio": 1.0}, "selected_at_timesteps": 0, "wall_time_s": 0}

    monkeypatch.setattr("pipetool.rl.train.train", fake)
    r = cli("train", "--out", tmp_path / "m.zip", "--checkpoint-every", "5000")
    assert r.exit_code == 0, r.output
    assert seen["cfg"].checkpoint_every == 5000


def test_resuming_needs_a_matching_data_only_checkpoint(tiny_model, tmp_path, monkeypatch):
    from pipetool.errors import InputError
    from pipetool.rl.train import ckpt_path, train

    _no_training(monkeypatch)  # both are refused before any work
    ckpt = ckpt_path(tiny_model[0])
    with pytest.raises(InputError) as e:
        train(TrainConfig(net=(64,), drop=("angle",), **TINY), tmp_path / "m.zip", resume=ckpt)
    assert str(e.value) == (f"{ckpt}: checkpoint of another run: net is [256, 256] there, [64] here, drop is [] there, "
                            "['angle'] here; resume with the same --weights, --net, --drop and --elbow-reward, or "
                            "train without --resume")
    marker = tmp_path / "pwned"
    old = sb3_style_zip(tmp_path / "m.ckpt.zip", marker)  # what the previous pipetool wrote: an SB3 zip
    with pytest.raises(InputError) as e:
        train(TrainConfig(**TINY), tmp_path / "m.zip", resume=old)
    assert str(e.value) == (f"{old}: `data` is a pickled entry (a stable-baselines3 model?); pipetool loads only "
                            "data-only checkpoints (pipetool/checkpoint-1: pipetool-checkpoint.yaml and .npy arrays): "
                            "start the run again without --resume")
    assert not marker.exists()


def test_checkpoint_restores_the_whole_ppo_state(tiny_model, tmp_path):
    """A fresh MaskablePPO given the checkpoint's state writes the same checkpoint again: policy (value head
    included), Adam's moments and steps, timesteps, evaluations and the best weights."""
    from pipetool.rl.modelfile import read_checkpoint
    from pipetool.rl.train import _Resumed, _checkpoint, ckpt_path, config_from_doc, load_checkpoint_model

    ckpt = ckpt_path(tiny_model[0])
    meta, arrays = read_checkpoint(ckpt)
    cfg = config_from_doc(meta["config"])
    model = load_checkpoint_model(ckpt)
    state = _Resumed(ckpt, cfg)
    again = _checkpoint(model, cfg, state.rows, state.best, meta["wall_s"])
    path = tmp_path / "again.ckpt.zip"
    path.write_bytes(again)
    meta2, arrays2 = read_checkpoint(path)
    assert meta2 == meta and arrays2.keys() == arrays.keys()
    assert all(np.array_equal(arrays[k], arrays2[k]) for k in arrays)
    assert any(k.startswith("optimizer/") for k in arrays) and "policy/value_net.weight.npy" in arrays


def test_an_interrupted_run_leaves_the_previous_model_and_a_checkpoint(tiny_model, tmp_path):
    """The model is replaced only at the end; checkpoints come every checkpoint_every PPO steps."""
    import shutil

    from pipetool.rl.modelfile import read_checkpoint
    from pipetool.rl.train import ckpt_path, train

    out = tmp_path / "m.zip"
    shutil.copy(tiny_model[0], out)
    before = out.read_bytes()

    def stop(done, total):
        if done >= 200:
            raise KeyboardInterrupt

    cfg = TrainConfig(timesteps=10**6, bc_rooms=0, critic_warmup_rooms=0, eval_every=10**6, checkpoint_every=64,
                      **TINY)
    with pytest.raises(KeyboardInterrupt):
        train(cfg, out, log=lambda line: None, progress=stop)
    assert out.read_bytes() == before
    meta, _ = read_checkpoint(ckpt_path(out))
    assert 64 <= meta["num_timesteps"] < 200 and meta["config"]["checkpoint_every"] == 64


def test_kill_9_during_training_then_resume(cli, write_yaml, tiny_model, tmp_path):
    """A real `pipetool train` killed with SIGKILL after its checkpoint and some later evaluations: the previous
    model is untouched and still routes; resuming drops the log rows past the checkpoint, so the log's
    timesteps never go backwards, and writes a model that loads."""
    import shutil

    from pipetool.rl.modelfile import read_checkpoint
    from pipetool.rl.modelfile import load_policy
    from pipetool.rl.train import ckpt_path, read_log, train

    out = tmp_path / "m.zip"
    shutil.copy(tiny_model[0], out)
    before = out.read_bytes()
    ckpt, log = ckpt_path(out), out.with_suffix(".log.csv")
    log.write_text("the previous model's log\n")
    run_log = out.with_name("m.run.log.csv")  # where a run logs until it replaces the model and its log
    args = [sys.executable, "-m", "pipetool", "train", "--out", str(out), "--timesteps", "10000000", "--bc-rooms", "2",
            "--dagger-rounds", "0", "--eval-rooms", "2", "--eval-every", "512"]
    with open(tmp_path / "train.out", "w") as sink:
        proc = subprocess.Popen(args, stdout=sink, stderr=subprocess.STDOUT, cwd=tmp_path)
        try:
            deadline = time.monotonic() + 120
            while not (ckpt.exists() and run_log.exists() and "\nppo," in run_log.read_text()):
                assert proc.poll() is None, (tmp_path / "train.out").read_text()
                assert time.monotonic() < deadline, "no checkpoint and PPO evaluation within 120 s"
                time.sleep(0.05)
        finally:
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == -signal.SIGKILL
    assert out.read_bytes() == before  # the previous model, whole and unchanged
    assert log.read_text() == "the previous model's log\n"  # and its log
    load_policy(out)
    r = cli("route", write_yaml(tiny_scene()), "--method", "drl", "--model", out, "--out", tmp_path / "l.layout.yaml")
    assert r.exit_code in (0, 3), r.output
    saved = read_checkpoint(ckpt)[0]
    assert max(row["timesteps"] for row in read_log(run_log)) > saved["num_timesteps"]  # rows past the checkpoint

    meta = train(TrainConfig(timesteps=128, eval_every=64, **TINY), out, resume=ckpt, log=lambda line: None)
    assert not run_log.exists()
    steps = [row["timesteps"] for row in read_log(log)]
    assert steps == sorted(steps) and steps == [row["timesteps"] for row in meta["evaluations"]]
    key = lambda rows: [(row["phase"], row["timesteps"], row["wall_s"]) for row in rows]  # noqa: E731
    assert key(read_log(log))[: len(saved["evaluations"])] == key(saved["evaluations"])
    assert meta["timesteps"] >= saved["num_timesteps"] + 128
    assert load_policy(out).layers[0][0].shape == (256, obs_size())


def test_each_ppo_evaluation_has_its_own_step_count(tiny_model):
    """PPO evaluates between rollouts, after the update: no evaluation shares the final one's step count (the
    one during a rollout did, with other weights), and every one is of a later policy than the one before."""
    rows = [r for r in tiny_model[1]["evaluations"] if r["phase"] in ("ppo", "final")]
    steps = [r["timesteps"] for r in rows]
    assert [r["phase"] for r in rows] == ["ppo", "final"] and steps == [128, 256]
    assert all(r["beam_success_rate"] is not None for r in tiny_model[1]["evaluations"])
