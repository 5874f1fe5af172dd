"""PointRooms: a second environment family, defined entirely under ``tests/`` through the public API.

A point robot in the unit square carries a token from the ``home`` area to the ``goal`` area.
Pure numpy, thousands of steps a second, so that a whole plan → impasse → adapt → evaluate → table
run takes seconds. Novelties:

- ``Gate`` (local): a wall at ``x = 0.5`` whose doorway is locked until the robot enters the
  ``button`` area; the plan ``move(home, button) → move(button, goal)`` gets around it with the
  executors the robot has;
- ``Mirror`` (global): with the token held, the robot's x motor runs backwards; no plan helps, a
  new control executor for *move* does;
- ``Pillar`` (global): a pillar on the straight path from home to the goal; the same plan works
  with the scripted *move* through a via-point around it (skill-parameter search);
- ``Slip`` (test of the monitor): with the token held, the robot loses it where it crosses
  ``x = 0.5``; *move* still reaches the goal (its β holds), *drop* is then run without the token.

Nothing in ``src/`` knows this family: it registers itself with :func:`register`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from surmount.detection import PredicateRow, PredicateTable, TableDetector
from surmount.envs.family import (
    EnvFamily,
    ParametrisedExecutor,
    RewardConstants,
    SkillParameter,
    family_names,
    register_family,
)
from surmount.errors import ValidationError
from surmount.executors import Executor, ExecutorLibrary
from surmount.novelties import NOVELTIES, Novelty, register_novelty
from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.pddl_io import parse_domain, parse_problem
from surmount.symbolic.structs import GroundOperator

NAME = "PointRooms"
AREAS = {"home": (0.35, 0.5), "goal": (0.65, 0.5), "button": (0.35, 0.85)}
RADIUS = 0.1
SPEED = 0.1
"""Metres per step at full action."""
DOORWAY = (0.4, 0.6)
"""The y range of the opening in the wall x = 0.5."""
GRAB = 0.05
PILLAR = ((0.5, 0.5), 0.06)
"""Centre and radius of the Pillar novelty's obstacle (the robot cannot enter it)."""

DOMAIN = """
(define (domain pointrooms)
  (:requirements :strips :typing :negative-preconditions)
  (:types location token robot)
  (:predicates (at ?r - robot ?l - location) (token_at ?t - token ?l - location)
               (holding ?t - token) (locked))
  (:action pick :parameters (?t - token ?l - location ?r - robot)
    :precondition (and (at ?r ?l) (token_at ?t ?l) (not (holding ?t)))
    :effect (holding ?t))
  (:action move :parameters (?from - location ?to - location ?r - robot)
    :precondition (and (at ?r ?from))
    :effect (and (at ?r ?to) (not (at ?r ?from))))
  (:action drop :parameters (?t - token ?l - location ?r - robot)
    :precondition (and (at ?r ?l) (holding ?t))
    :effect (and (token_at ?t ?l) (not (holding ?t)))))
"""
PROBLEM = """
(define (problem carry) (:domain pointrooms)
  (:objects r - robot t - token home goal button - location)
  (:init (at r home) (token_at t home))
  (:goal (token_at t goal)))
"""

TABLE = PredicateTable(
    (
        *(PredicateRow("at", ("r", a), RADIUS, below=True, has_distance=True) for a in AREAS),
        PredicateRow("holding", ("t",)),
        PredicateRow("locked"),
        *(
            PredicateRow("token_at", ("t", a), RADIUS, below=True, has_distance=True)
            for a in ("home", "goal")
        ),
    )
)


@dataclass(frozen=True)
class PointRoomsConfig:
    horizon: int = 200
    """Primitive steps per episode."""

    def __post_init__(self) -> None:
        if self.horizon <= 0:
            raise ValidationError(f"horizon must be > 0, got {self.horizon}")


class PointDetector(TableDetector):
    table = TABLE

    def __init__(self, world: PointRoomsWorld):
        self.world = world
        super().__init__(world.task)

    def cache_key(self) -> object:
        w = self.world
        return (w.steps, w.episode, tuple(w.pos), tuple(w.token), w.holding, w.locked)

    def compute(self):
        w = self.world
        out: dict[str, tuple[bool, float]] = {}
        for a, c in AREAS.items():
            d = float(np.linalg.norm(w.pos - c))
            out[f"at(r,{a})"] = (d < RADIUS, d)
        for a in ("home", "goal"):
            d = float(np.linalg.norm(w.token - AREAS[a]))
            out[f"token_at(t,{a})"] = (d < RADIUS, d)
        out["holding(t)"] = (w.holding, float(w.holding))
        out["locked"] = (w.locked, float(w.locked))
        return out


class PointRoomsWorld:
    """The PointRooms simulator with its detector and task (a :class:`surmount.world.World`)."""

    family_name = NAME

    def __init__(self, config: PointRoomsConfig | None = None, seed: int | None = None):
        self.config = config or PointRoomsConfig()
        self.task = parse_problem(PROBLEM, parse_domain(DOMAIN))
        self.gate = False
        """A wall with a gated doorway that the button unlocks (the Gate novelty)."""
        self.mirror = False
        self.pillar = False
        self.slip: str | None = None
        """Lose the held token at x = 0.5 (the Slip novelty): ``"here"`` it stays where it fell,
        ``"home"`` it rolls back home (so that a re-plan can pick it again)."""
        self.episode = -1
        self.detector = PointDetector(self)
        self.reset(seed)

    # ------------------------------------------------------------------ World protocol

    def reset(self, seed: int | None = None) -> None:
        rng = np.random.default_rng(seed)
        self.pos = np.array(AREAS["home"]) + rng.uniform(-0.03, 0.03, 2)
        self.token = np.array(AREAS["home"]) + rng.uniform(-0.02, 0.02, 2)
        self.holding, self.closed, self.locked = False, False, self.gate
        self._steps = 0
        self.episode += 1

    def step(self, action: np.ndarray) -> None:
        if self.time_up:
            raise ValidationError(f"the episode is over ({self.horizon} steps); call reset()")
        a = np.clip(np.asarray(action, dtype=float), -1.0, 1.0)
        v = a[:2] * SPEED
        if self.mirror and self.holding:
            v[0] = -v[0]
        new = np.clip(self.pos + v, 0.0, 1.0)
        crosses = self.gate and (self.pos[0] - 0.5) * (new[0] - 0.5) < 0
        through = DOORWAY[0] < (self.pos[1] + new[1]) / 2 < DOORWAY[1] and not self.locked
        if crosses and not through:
            new[0] = 0.49 if self.pos[0] < 0.5 else 0.51
        if self.pillar and np.linalg.norm(new - PILLAR[0]) < PILLAR[1]:
            new = self.pos.copy()  # blocked: the robot stays where it was
        self.pos = new
        if a[2] > 0.5 and not self.closed:
            self.closed = True
            self.holding = float(np.linalg.norm(self.pos - self.token)) < GRAB
        elif a[2] < -0.5:
            self.closed, self.holding = False, False
        if self.holding:
            self.token = self.pos.copy()
        if self.slip and self.holding and self.pos[0] > 0.5:
            self.holding, self.closed = False, False
            if self.slip == "home":
                self.token = np.array(AREAS["home"])
        if self.locked and np.linalg.norm(self.pos - AREAS["button"]) < RADIUS:
            self.locked = False
        self._steps += 1

    def detect(self) -> State:
        return self.detector.detect()

    def observation(self) -> np.ndarray:
        d = [np.linalg.norm(self.pos - c) for c in AREAS.values()]
        return np.array([*self.pos, float(self.closed), *self.token, *d], dtype=np.float32)

    def expected_effects(self, operator: GroundOperator) -> Conjunction[Atom]:
        return operator.effects

    @property
    def steps(self) -> int:
        return self._steps

    @property
    def horizon(self) -> int:
        return self.config.horizon

    @property
    def time_up(self) -> bool:
        return self._steps >= self.config.horizon

    def info(self) -> dict[str, Any]:
        return {"locked": self.locked}

    @property
    def action_dim(self) -> int:
        return 3

    @property
    def observation_dim(self) -> int:
        return 8

    def goal_vector(self) -> np.ndarray:
        return self.detector.vector()

    def goal_literals(self, conjunction: Conjunction[Atom]) -> dict[str, bool | float]:
        key = self.detector.key_of
        out: dict[str, bool | float] = {key[a]: True for a in conjunction.positive}
        out.update({key[a]: False for a in conjunction.negative})
        return out

    def render(self) -> np.ndarray:
        img = np.full((64, 64, 3), 255, dtype=np.uint8)
        x, y = (self.pos * 63).astype(int)
        img[63 - y, x] = (255, 0, 0)
        return img

    def close(self) -> None:
        pass

    # ------------------------------------------------------------------ for controllers

    def area(self, name: str) -> np.ndarray:
        return np.array(AREAS[name])


def _goto(world: PointRoomsWorld, target: np.ndarray, grip: float) -> np.ndarray:
    delta = (target - world.pos) / SPEED
    peak = float(np.max(np.abs(delta)))
    if peak > 1.0:
        delta /= peak
    return np.array([*delta, grip])


class PickPolicy:
    def reset(self, world, operator) -> None:
        self.t = 0

    def act(self, world):
        self.t += 1
        if np.linalg.norm(world.pos - world.token) > 0.01:
            return _goto(world, world.token, -1.0)
        return np.array([0.0, 0.0, 1.0])


class MovePolicy:
    """Straight to the destination's centre, through the doorway when it crosses the wall;
    ``via``: first to this point (None: the pre-novelty motion)."""

    def __init__(self, via: tuple[float, float] | None = None):
        self.via = via

    def reset(self, world, operator) -> None:
        self.target = world.area(operator.objects[1].name)
        self._via = None if self.via is None else np.array(self.via, dtype=float)

    def act(self, world):
        if self._via is not None:
            if np.linalg.norm(world.pos - self._via) > 0.01:
                return _goto(world, self._via, 0.0)
            self._via = None
        if (world.pos[0] - 0.5) * (self.target[0] - 0.5) < 0 and abs(world.pos[0] - 0.5) > 0.02:
            door = np.array([0.5, 0.5])  # aim for the doorway first
            if abs(world.pos[1] - 0.5) > 0.03:
                return _goto(world, np.array([world.pos[0], 0.5]), 0.0)
            return _goto(world, door + np.sign(self.target[0] - 0.5) * np.array([0.05, 0.0]), 0.0)
        return _goto(world, self.target, 0.0)


class DropPolicy:
    def reset(self, world, operator) -> None:
        pass

    def act(self, world):
        return np.array([0.0, 0.0, -1.0])


def scripted_library() -> ExecutorLibrary:
    return ExecutorLibrary(
        [
            Executor("pick/scripted", "pick", PickPolicy(), max_steps=30),
            Executor("move/scripted", "move", MovePolicy(), max_steps=60),
            Executor("drop/scripted", "drop", DropPolicy(), max_steps=5),
        ]
    )


MOVE_PARAMETERS = (
    SkillParameter("via", "none", choices=("none", "grid", *AREAS)),
    SkillParameter("via_x", 0.5, 0.0, 1.0, 0.05, active_if=("via", "grid")),
    SkillParameter("via_y", 0.5, 0.0, 1.0, 0.05, active_if=("via", "grid")),
)
"""The scripted move's searchable parameters: an optional via-point on a 0.05 grid or at an area."""


def _make_move(name: str, params) -> Executor:
    p = {**{q.name: q.default for q in MOVE_PARAMETERS}, **params}
    via = None if p["via"] == "none" else (p["via_x"], p["via_y"]) if p["via"] == "grid" else AREAS[p["via"]]
    return Executor(name, "move", MovePolicy(via), max_steps=60)


def _initiation(state: State) -> Conjunction[Atom]:
    return Conjunction(frozenset(a for a in state.atoms if a.predicate.name in ("at", "holding", "locked")))


def _raw_goal(world, op: GroundOperator) -> tuple[np.ndarray, np.ndarray]:
    return world.pos.astype(np.float32), world.area(op.objects[1].name).astype(np.float32)


def make_family() -> EnvFamily:
    return EnvFamily(
        name=NAME,
        description="a point robot carries a token between two rooms (test family)",
        config_cls=PointRoomsConfig,
        make_world=lambda config, seed=None: PointRoomsWorld(config, seed),
        make_library=scripted_library,
        initiation=_initiation,
        goal_encoding=TABLE.goal_encoding,
        goal_predicates=("at", "holding", "locked", "token_at"),
        held_actions=lambda op: {2: 0.0} if op == "move" else {},
        rewards=RewardConstants(1000.0, -1.0),
        novelty_order=("Gate", "Mirror", "Pillar"),
        gym_ids={
            "surmount/PointRooms-v0": ({"env": NAME}, "carry the token home -> goal"),
            "surmount/PointRooms-Move-v0": ({"env": NAME, "operator": "move"}, "the move MDP"),
        },
        raw_goal=_raw_goal,
        raw_goal_radius=RADIUS,
        raw_goal_dim=2,
        default_operator="move",
        parametrised={"move": ParametrisedExecutor("move", MOVE_PARAMETERS, _make_move)},
    )


class Gate(Novelty):
    """The doorway is locked until the robot enters the button area."""

    family = NAME
    local = True
    breaks = ("move",)

    def _apply(self, world) -> None:
        world.gate = True

    def _revert(self, world) -> None:
        world.gate = False


class Pillar(Novelty):
    """A pillar on the straight path from home to the goal."""

    family = NAME
    local = False
    breaks = ("move",)

    def _apply(self, world) -> None:
        world.pillar = True

    def _revert(self, world) -> None:
        world.pillar = False


class Mirror(Novelty):
    """With the token held, the x motor runs backwards."""

    family = NAME
    local = False
    breaks = ("move",)

    def _apply(self, world) -> None:
        world.mirror = True

    def _revert(self, world) -> None:
        world.mirror = False


class Slip(Novelty):
    """With the token held, the robot loses it where it crosses x = 0.5."""

    family = NAME
    local = False
    breaks = ("move",)

    def _apply(self, world) -> None:
        world.slip = "here"

    def _revert(self, world) -> None:
        world.slip = None


def register() -> None:
    """Register the family, its novelties and its Gymnasium ids (idempotent)."""
    from surmount.envs import register_envs

    if NAME not in family_names():
        register_family(NAME, make_family, "a point robot carries a token between two rooms (test family)")
    for cls in (Gate, Mirror, Pillar, Slip):
        if cls.__name__ not in NOVELTIES:
            register_novelty(cls.__name__, (cls.__doc__ or "").strip())(cls)
    register_envs()


HERE = Path(__file__)


def adapt_context(novelty: str, out: Path, seed: int = 0):
    """An :class:`~surmount.learning.agents.AdaptContext` for *move* under ``novelty``, as the
    harness makes one: its failure state is where move starts (the token picked), and every
    training world has the novelty."""
    from surmount.agent import PlanningAgent
    from surmount.envs import family
    from surmount.learning.agents import AdaptContext
    from surmount.novelties import apply_novelties
    from surmount.planning import make_planner

    fam = family(NAME)

    def make_world():
        w = fam.world()
        apply_novelties(w, novelty, seed=0)
        return w

    world = make_world()
    world.reset(seed)
    op, _ = PlanningAgent(world, fam.make_library(), make_planner()).reach("move")
    return AdaptContext(fam, op, world.detect(), None, seed, out, make_world, world.task, novelty)


def mirror_run(max_steps: int, agent: str = "sac", params: dict | None = None, **protocol: Any):
    """The :class:`~surmount.experiments.harness.AdaptConfig` of a seconds-long run on Mirror
    that does not stop at convergence (evaluations every 60 steps, 2 episodes, seed 0, unless
    ``protocol`` says otherwise)."""
    from surmount.experiments.harness import AdaptConfig

    kw: dict[str, Any] = {"seed": 0, "eval_every": 60, "eval_episodes": 2, **protocol}
    return AdaptConfig(
        env=NAME,
        novelty="Mirror",
        agent=agent,
        max_steps=max_steps,
        stop_at_convergence=False,
        agent_params=params or {},
        **kw,
    )
