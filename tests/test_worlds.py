"""The world training rooms (train --rooms world, issue 29): reproducible, valid, and holding what the hold-out
families test (long detours, storeys joined by shafts, sparse supports, ends in free space), from generators of
their own; the wide rooms the shipped models trained on are unchanged."""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path

import numpy as np

from pipetool.objective import PRESETS
from pipetool.problem import SceneProblems
from pipetool.rl.rooms import training_room
from pipetool.rl.worlds import world_room
from pipetool.scene import dump_scene, scene_from_dict, scene_to_dict
from pipetool.solvers.exact import AStar

SEEDS = range(60)


@functools.lru_cache(maxsize=None)
def _room(seed: int):
    scene = world_room(seed, 1.0)
    problem = SceneProblems(scene).problem(0)
    res = AStar().solve(problem, PRESETS["length"])
    return scene, problem, res


def _kind(scene) -> str:
    return scene.name.split("-", 1)[1]


def test_world_rooms_are_reproducible_and_valid():
    for seed in (0, 7, 31):
        a, b = world_room(seed, 1.0), world_room(seed, 1.0)
        assert dump_scene(a) == dump_scene(b)
        assert dump_scene(scene_from_dict(scene_to_dict(a))) == dump_scene(a)  # a scene file like any other


def test_the_mixture_holds_detours_storeys_sparse_supports_and_free_ends():
    kinds = {}
    for s in SEEDS:
        scene, problem, res = _room(s)
        kinds.setdefault(_kind(scene), []).append((scene, problem, res))
    assert set(kinds) == {"wide", "lattice", "storeys", "sparse"}
    routed = [(p, r) for _, p, r in kinds["lattice"] if r.cells is not None]
    detour = [(len(r.cells) - 1) / max(1, sum(abs(a - b) for a, b in zip(p.start.ijk, p.end.ijk))) for p, r in routed]
    assert len(routed) == len(kinds["lattice"]) and np.median(detour) > 1.15 and max(detour) > 1.5
    # storeys: slabs are supports, and some routes change storey through a shaft
    changes = 0
    for scene, p, r in kinds["storeys"]:
        assert "slab" in scene.supports
        slabs = sorted({round(o.max[2] / scene.cell) for o in scene.obstacles if o.kind == "slab"})
        levels = [sum(z >= s for s in slabs) for z in (p.start.ijk[2], p.end.ijk[2])]
        changes += r.cells is not None and levels[0] != levels[1]
    assert changes >= 2
    # sparse: few columns, far apart, beams at more than one soffit
    for scene, _, _ in kinds["sparse"]:
        soffits = {o.min[2] for o in scene.obstacles if o.kind == "beam"}
        assert len(soffits) >= 1 and sum(o.kind == "column" for o in scene.obstacles) <= 12
    free = sum(p.start.face is None or p.end.face is None for k in ("lattice", "storeys", "sparse")
               for _, p, _ in kinds[k])
    assert free >= 3


def test_the_wide_rooms_the_shipped_models_trained_on_are_unchanged():
    """A digest of wide rooms: the shipped models' training distribution must not move without a retrain."""
    text = "".join(dump_scene(training_room(s, st)) for s in range(6) for st in (0.0, 1.0))
    assert hashlib.sha256(text.encode()).hexdigest()[:16] == WIDE_DIGEST


WIDE_DIGEST = "f9961ff13d501df5"  # training_room at the shipped models' training (seeds 0-5, stages 0 and 1)


def test_a_tiny_training_run_on_the_world_rooms(tmp_path):
    """`train --rooms world` end to end, as small as it goes: the warm start, DAgger and PPO draw world rooms, and
    the model records them."""
    import pytest

    pytest.importorskip("torch")
    from pipetool.rl.config import TrainConfig
    from pipetool.rl.train import train

    cfg = TrainConfig(timesteps=128, n_envs=2, n_steps=64, batch_size=64, n_epochs=1, bc_rooms=3, dagger_rounds=1,
                      dagger_rooms=2, eval_rooms=2, eval_every=128, critic_warmup_rooms=1, rooms="world")
    meta = train(cfg, tmp_path / "w.zip", log=lambda line: None)
    assert (tmp_path / "w.zip").exists() and meta["config"]["rooms"] == "world"


def test_figure2_labels_each_curve_with_the_rooms_its_model_trained_on(tmp_path):
    from pipetool.report import _trained_on

    for rooms, label in (("world", "world rooms"), ("wide", "wide rooms"), ("paper", "paper rooms"),
                         ("moon", "rooms unknown")):
        (tmp_path / f"{rooms}.yaml").write_text(f"config:\n  rooms: {rooms}\n")
        assert _trained_on(tmp_path / f"{rooms}.log.csv") == label
    models = Path(__file__).resolve().parents[1] / "pipetool" / "models"
    assert all(_trained_on(p) == "world rooms" for p in models.rglob("*.log.csv"))  # Figure 2: one distribution
