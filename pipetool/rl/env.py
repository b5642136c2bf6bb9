"""The paper's environment: one pipe laid cell by cell, with action masking (gymnasium, sb3-contrib)."""

from __future__ import annotations

from typing import Optional, Sequence

import gymnasium as gym
import numpy as np

from ..generate import GenConfig, generate_room
from ..objective import PRESETS, Reward
from ..problem import PipeProblem, SceneProblems
from ..scene import FREE, Scene, load_scene
from ..solvers.exact import elbow_table
from .config import TRAIN_INDEX, train_room
from .features import (GUIDE_BLOCK, GUIDE_SLACK, STEPS, action_mask, cell_guide_field, group_mask, guide_block,
                       guide_field,
                       guide_shape, obs_size, observe)

ENV_ID = "pipetool/PipeRouting-v0"


_BIT = np.uint64(1)


def guide_for(problem: PipeProblem, small: int = GUIDE_BLOCK) -> tuple[np.ndarray, int]:
    """features.guide_field for the problem's usable cells and ports: (block grid int32, block side); small:
    the block side on grids that are not large (features.guide_block)."""
    k = guide_block(problem.usable.shape, small)
    shape = guide_shape(problem.usable.shape, k)
    D = np.zeros(shape, dtype=np.int32)
    (si, sj, sk), (ei, ej, ek) = problem.start.ijk, problem.end.ijk
    if k == 1:
        queue = np.empty(D.size, dtype=np.int32 if D.size < 2**31 else np.int64)
        cell_guide_field(problem.usable, si, sj, sk, ei, ej, ek, GUIDE_SLACK, D, queue)
        return D, k
    state = np.zeros(shape, dtype=np.int8)
    queue = np.empty(D.size, dtype=np.int64)
    guide_field(problem.usable, si, sj, sk, ei, ej, ek, k, GUIDE_SLACK, D, state, queue)
    return D, k


class RoutingTask:
    """One PipeProblem as the learned router sees it: the problem's grids, read around the pipe's head as it
    moves (rl.features), and the pipe's progress, one move at a time. Per task it computes only the guide
    (guide_for; skipped, as a single empty block, where the observation drops it) and `closed` (zeros, which
    cost nothing until touched): the pipe's own cells. The installation distances are the problem's (the objective's d, to the structure); the distance features see
    the problem's `blocked` grid, placed pipes included."""

    def __init__(self, problem: PipeProblem, drop: Sequence[str] = (), guide_block: int = GUIDE_BLOCK):
        self.problem = problem
        self.no_up = problem.no_up  # drainage: never along +z
        self.max_run = problem.max_run  # drainage with a minimum slope: horizontal moves between two moves down
        self.usable = problem.usable
        self.blocked = problem.blocked
        self.structure, self.support = problem.structure, problem.support
        self.faces = np.array(problem.faces, dtype=np.bool_)
        self.d = problem.d
        self.closed = np.zeros(problem.usable.shape, dtype=np.uint64)  # a bit per route (rl.policy.beam_route)
        self.start, self.end = problem.start, problem.end
        self.groups = group_mask(tuple(drop))
        self.guide, self.guide_block = (guide_for(problem, guide_block) if "guide" not in drop else
                                        (np.zeros((1, 1, 1), dtype=np.int32), GUIDE_BLOCK))
        self.table = elbow_table()
        self.obs = np.zeros(obs_size(tuple(drop)), dtype=np.float32)
        self.mask = np.zeros(6, dtype=np.bool_)
        self.cells: list = []
        self.reset()

    def reset(self) -> None:
        for c in self.cells:
            self.closed[c] = 0
        self.closed[self.start.ijk] = 1
        self.cell = self.start.ijk
        self.heading = self.start.heading
        self.cells = [self.cell]
        self.run = 0
        self.elbows = 0
        self.done = self.cell == self.end.ijk

    def observe(self) -> np.ndarray:
        (ci, cj, ck), (ei, ej, ek) = self.cell, self.end.ijk
        observe(self.usable, self.closed, _BIT, self.blocked, self.structure, self.support, self.faces, self.d, self.guide,
                self.guide_block, ci, cj, ck, self.heading, ei, ej, ek, self.end.heading, self.table, self.groups, self.obs)
        return self.obs

    def action_mask(self) -> np.ndarray:
        (ci, cj, ck), (ei, ej, ek) = self.cell, self.end.ijk
        action_mask(self.usable, self.closed, _BIT, ci, cj, ck, self.heading, ei, ej, ek, self.end.heading, self.mask,
                    self.no_up, self.run, -1 if self.max_run is None else self.max_run)
        return self.mask

    def move(self, m: int) -> tuple[int, int, bool]:
        """Apply an allowed move; returns (elbows it adds, change in Manhattan distance, reached the end)."""
        c = self.cell
        nb = (c[0] + int(STEPS[m, 0]), c[1] + int(STEPS[m, 1]), c[2] + int(STEPS[m, 2]))
        e = self.end.ijk
        dist0 = abs(e[0] - c[0]) + abs(e[1] - c[1]) + abs(e[2] - c[2])
        dist1 = abs(e[0] - nb[0]) + abs(e[1] - nb[1]) + abs(e[2] - nb[2])
        turn = int(self.heading != FREE and m != self.heading)
        self.heading = m
        self.run = 0 if m == 5 else self.run + 1
        self.cell = nb
        self.closed[nb] = 1
        self.cells.append(nb)
        reached = nb == e
        if reached and self.end.heading != FREE and m != self.end.heading:
            turn += 1
        self.elbows += turn
        self.done = reached
        return turn, dist1 - dist0, reached

    @classmethod
    def for_pipe(cls, scene: Scene, index: int, drop: Sequence[str] = (),
                 guide_block: int = GUIDE_BLOCK) -> "RoutingTask":
        """The task of pipe `index` of a scene, alone (the other pipes' ports reserved)."""
        return cls(SceneProblems(scene).problem(index), drop, guide_block)


class PipeRoutingEnv(gym.Env):
    """Lay one pipe from its start port to its end port, one cell per step.

    ## Description
    A room from the generator (paper-like: 5-10 m by 5-10 m, 2.8-4 m high, beams and columns; with
    rooms="wide" the training rooms of rl.rooms) is drawn anew at each reset from `reset(seed=...)`, or one of the given scene files (a random pipe of it, the others' ports
    reserved). The pipe starts at its start cell heading along the start port's heading.

    ## Action Space
    `Discrete(6)`: move one cell along +x, -x, +y, -y, +z, -z. `action_masks()` forbids moves into obstacles,
    out of the room, into the pipe's own cells or other pipes' ports, U-turns, and entering the end against
    its required heading, so a masked agent never collides.

    ## Observation
    `Box(-1, 1, (n,), float32)`: the groups of pipetool.rl.features (Table 1 of the paper plus three of ours),
    n = 104 with all groups; `drop=` removes groups.

    ## Rewards
    objective.Reward, from the weights of the preset: each move is charged -(its share of the route cost):
    w_length, w_elbow per elbow, w_install x d of the cell entered (and of the start cell on the first move);
    +1 closer / -1 further (Manhattan distance to the end), +100 on reaching the end, -100 when trapped or on
    an unmasked collision. An episode that reaches the end sums to -cost + 100 + the Manhattan distance.

    ## Termination
    Terminated on reaching the end, when trapped, or on a collision; truncated after `max_steps` moves
    (default 4 x the Manhattan distance + 64).
    """

    metadata = {"render_modes": []}

    def __init__(self, preset: str = "length+elbow+install", reward: Optional[Reward] = None,
                 scenes: Optional[Sequence[str]] = None, gen: GenConfig = GenConfig(), drop: Sequence[str] = (),
                 max_steps: Optional[int] = None, rooms: str = "paper", guide_block: int = GUIDE_BLOCK):
        super().__init__()
        self.guide_block = guide_block
        self.rooms = rooms
        self.reward_cfg = reward or Reward(PRESETS[preset])
        self.scenes = list(scenes) if scenes else None
        self.gen = gen
        self.drop = tuple(drop)
        self.max_steps = max_steps
        self.observation_space = gym.spaces.Box(-1.0, 1.0, (obs_size(self.drop),), np.float32)
        self.action_space = gym.spaces.Discrete(6)
        self.task: Optional[RoutingTask] = None
        self.scene: Optional[Scene] = None

    def _draw(self) -> tuple[Scene, int]:
        if self.scenes:
            scene = load_scene(self.scenes[int(self.np_random.integers(len(self.scenes)))])
        elif self.rooms in ("wide", "world"):
            scene = train_room(self.rooms, int(self.np_random.integers(2**31 - 1)))
        else:
            scene = generate_room(int(self.np_random.integers(2**31 - 1)), TRAIN_INDEX, self.gen)
        return scene, int(self.np_random.integers(len(scene.pipes)))

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        if options and "task" in options:
            self.task = options["task"]
            self.task.reset()
        else:
            self.scene, index = self._draw()
            self.task = RoutingTask.for_pipe(self.scene, index, self.drop, self.guide_block)
        s, e = self.task.start.ijk, self.task.end.ijk
        manhattan = sum(abs(a - b) for a, b in zip(s, e))
        self.limit = self.max_steps or 4 * manhattan + 64
        self.steps = 0
        self._mask = self.task.action_mask().copy()
        return self.task.observe().copy(), {}

    def action_masks(self) -> np.ndarray:
        """Allowed moves in the current state (bool, 6)."""
        return self._mask.copy()

    def step(self, action):
        task, cfg = self.task, self.reward_cfg
        m = int(action)
        if not self._mask[m]:
            return task.observe().copy(), cfg.fail, True, False, {"is_success": False, "reason": "collision"}
        first = float(task.d[task.start.ijk]) if len(task.cells) == 1 else 0.0  # the objective counts the start cell
        turns, closer, reached = task.move(m)
        self.steps += 1
        r = cfg.move(turns, float(task.d[task.cell]) + first, closer < 0)
        obs = task.observe().copy()
        self._mask = task.action_mask().copy()
        if reached:
            return obs, r + cfg.success, True, False, {"is_success": True}
        if not self._mask.any():
            return obs, r + cfg.fail, True, False, {"is_success": False, "reason": "trapped"}
        if self.steps >= self.limit:
            return obs, r, False, True, {"is_success": False, "reason": "step limit"}
        return obs, r, False, False, {}


if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="pipetool.rl.env:PipeRoutingEnv")
