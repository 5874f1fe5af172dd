"""Scripted control executors for goforward, turnleft and turnright (prior-work-notes §7.3).

The original's pre-novelty control executors were SAC policies over ``[steer, throttle/brake]``;
here they are scripted, as Pick&Place's are, so that the pre-novelty agent needs no training:
pure-pursuit steering along the operator's lane (:meth:`DrivingWorld.operator_path`) and a
proportional speed controller (cruise on roads, slower into junctions and through turns). Each
stops when β holds (the executor's loop) and gives up when the car has crashed, left its path or
stalled, so that a novelty shows as an impasse instead of a long wait.

The same controller with other settings is the scripted *oracle* of each novelty
(:func:`oracle_library`): slower through turns and gentler on ice, a lane change around an
obstacle it sees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from surmount.envs.driving.novelties import FAMILY
from surmount.envs.family import SkillParameter
from surmount.executors.base import Executor, ExecutorLibrary
from surmount.novelties.spec import NoveltySpec
from surmount.symbolic.structs import GroundOperator

WHEELBASE_M = 2.47
"""MetaDrive's default vehicle: front 1.05 m + rear 1.42 m."""
MAX_STEER_RAD = math.radians(40.0)
"""MetaDrive maps steer = 1 to 40°."""


@dataclass(frozen=True)
class DriveSettings:
    """How the scripted controller drives."""

    cruise_mps: float = 12.0
    approach_mps: float = 8.0
    """Speed into a junction (over the last ``approach_m`` of a goforward)."""
    approach_m: float = 25.0
    turn_mps: float = 8.0
    speed_gain: float = 0.5
    """Throttle per m/s of speed error (negative: brake)."""
    lookahead_min_m: float = 5.0
    lookahead_s: float = 0.6
    """Look-ahead distance grows with speed (m per m/s)."""
    max_path_error_m: float = 4.0
    """Give up when the car is this far from its path (it has slid off the road)."""
    stall_steps: int = 30
    avoid_obstacles: bool = False
    """Change to the other lane around an obstacle the sensor sees (the Obstacle oracle)."""
    avoid_lateral_m: float = 3.5
    avoid_before_m: float = 25.0
    avoid_after_m: float = 10.0
    avoid_mps: float = 8.0
    """Speed while passing an obstacle."""
    lane_shift: int = 0
    """Drive this many lanes to the left (+) or right (−) of the operator's lane (the options of
    a learned skill, :func:`lane_options`)."""
    pass_offset: float = 0.0
    """Lanes (left +) to move over around an obstacle the sensor sees ahead in the car's lane,
    from ``avoid_before_m`` before it to ``avoid_after_m`` past it, gradually: each step the shift
    closes ``offset_rate`` of its gap. 0: none (the pre-novelty controller). It is the steering of
    a per-step control (:data:`CONTROL_PARAMETERS`), and has no effect where no obstacle is seen."""
    shift: str = "none"
    """``window``: drive ``shift_lanes`` lanes to the left (+) of the path from the fraction
    ``shift_from`` of the way to the destination, over ``shift_length`` of it: a lateral-offset
    profile along the road, the generic searchable steering of the controller."""
    shift_lanes: float = 1.0
    shift_from: float = 0.0
    shift_length: float = 1.0
    offset_rate: float = 0.5
    """Under Mist the sensor sees the parked car 8–12 m ahead: at the Mist oracle's speeds and
    ``pass_offset = 1`` the car passes it in 0 of 10 tasks at 0.1, 9 at 0.3, 10 at 0.5 and 1.0
    (the oracle's own shift is at once); 0.5 halves the exploration noise's jitter."""


PRE_NOVELTY = DriveSettings()


class PathPolicy:
    """Pure pursuit along the operator's path with a speed profile; see the module docstring."""

    def __init__(self, settings: DriveSettings = PRE_NOVELTY):
        self.settings = self.nominal = settings

    def retune(self, params) -> None:
        """Drive from now on with ``params`` (names of :class:`DriveSettings`) over the settings it
        was made with: a learned control that sets the controller's parameters every step
        (``ResidualConfig.correction = "parameters"``)."""
        self.settings = replace(self.nominal, **params)

    def reset(self, world, operator: GroundOperator) -> None:
        self.path = world.operator_path(operator)
        self.turning = operator.name != "goforward"
        self.arrival_s = self._arrival_s(world, operator)
        self.stalled = 0
        self.t = 0
        self.avoid_until_s = -math.inf
        self.offset_m = self.settings.lane_shift * world.config.lane_width_m
        self.lane_width_m = world.config.lane_width_m
        self.drift_m = 0.0
        world.set_reference(self.path, self._speed_target(0.0))

    def _arrival_s(self, world, operator: GroundOperator) -> float:
        """Arc length at which the path enters the destination zone (goforward)."""
        if self.turning:
            return self.path.length
        dst = world.graph.location(operator.objects[1].name)
        d = np.hypot(self.path.points[:, 0] - dst.centre[0], self.path.points[:, 1] - dst.centre[1])
        inside = np.flatnonzero(d < dst.radius_m)
        return float(self.path.s[inside[0]]) if len(inside) else self.path.length

    def progress(self, world) -> float:
        """How far along its path the car is, in [0, 1] (to the destination zone for goforward):
        a learned correction's dense reward (``ResidualAction``)."""
        i, _ = world.projection()
        return float(min(1.0, self.path.s[i] / max(self.arrival_s, 1e-6)))

    def _speed_target(self, s_now: float) -> float:
        c = self.settings
        if self.turning or self._curve_ahead(s_now):
            return c.turn_mps
        to_go = self.arrival_s - s_now
        return c.approach_mps if to_go < c.approach_m else c.cruise_mps

    def _curve_ahead(self, s_now: float, within_m: float = 15.0) -> bool:
        """The path turns by more than ~17° within ``within_m`` (the rest of a junction turn)."""
        i = int(np.searchsorted(self.path.s, s_now))
        j = min(int(np.searchsorted(self.path.s, s_now + within_m)), len(self.path.s) - 1)
        return abs(_wrap(float(self.path.headings[j] - self.path.headings[min(i, j)]))) > 0.3

    def act(self, world):
        c = self.settings
        self.t += 1
        pose = world.pose()
        world.set_reference(self.path, world.target_speed)
        i, err = world.projection()
        s_now = float(self.path.s[i])
        if world.crashed() or err > c.max_path_error_m + abs(self.offset_m + self.drift_m):
            return None
        self.stalled = self.stalled + 1 if pose.speed < 0.3 and self.t > 20 else 0
        if self.stalled > c.stall_steps:
            return None
        v_target = self._speed_target(s_now)
        passing = (c.avoid_obstacles or c.pass_offset != 0.0) and self._passing(world, s_now)
        lateral = c.avoid_lateral_m if passing and c.avoid_obstacles else 0.0
        if lateral:
            v_target = min(v_target, c.avoid_mps)
        drift_to = c.pass_offset * self.lane_width_m if passing else 0.0
        if c.shift == "window" and 0.0 <= s_now / max(self.arrival_s, 1e-6) - c.shift_from < c.shift_length:
            drift_to += c.shift_lanes * self.lane_width_m
        self.drift_m += c.offset_rate * (drift_to - self.drift_m)
        lateral += self.offset_m + self.drift_m
        world.set_reference(self.path, v_target)
        look = max(c.lookahead_min_m, c.lookahead_s * pose.speed)
        j = min(int(np.searchsorted(self.path.s, s_now + look)), len(self.path.s) - 1)
        target = self.path.points[j].copy()
        if lateral:
            h = self.path.headings[j]
            target += lateral * np.array([-math.sin(h), math.cos(h)])
        alpha = _wrap(math.atan2(target[1] - pose.y, target[0] - pose.x) - pose.heading)
        steer = math.atan2(2.0 * WHEELBASE_M * math.sin(alpha), look) / MAX_STEER_RAD
        throttle = c.speed_gain * (v_target - pose.speed)
        return np.array([np.clip(steer, -1.0, 1.0), np.clip(throttle, -1.0, 1.0)])

    def _passing(self, world, s_now: float) -> bool:
        """Whether the car is around an obstacle its sensor saw ahead in its lane: from
        ``avoid_before_m`` before it to ``avoid_after_m`` past it."""
        c = self.settings
        dist, _ = world.obstacle_ahead(lateral_band_m=1.8)
        if math.isfinite(dist) and dist < c.avoid_before_m:
            self.avoid_until_s = s_now + dist + c.avoid_after_m
        return s_now < self.avoid_until_s


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


MAX_STEPS = {"goforward": 600, "turnleft": 150, "turnright": 150}


def scripted_library(settings: DriveSettings = PRE_NOVELTY, tag: str = "scripted") -> ExecutorLibrary:
    """One scripted control executor per operator (§7.3 level 0)."""
    return ExecutorLibrary(
        [Executor(f"{op}/{tag}", op, PathPolicy(settings), max_steps=n) for op, n in MAX_STEPS.items()]
    )


LANE_OPTIONS = (("goforward", 0), ("turnleft", 1), ("turnright", -1))
"""The options of a learned skill (§7.3, Q10): the CARLA original's skill chose, every 10 control
steps, among the executors of goForward, turnLeft and turnRight, which there are lane-relative
policies (follow the lane, steer left, steer right). Here each is the pre-novelty controller on
the failed operator's path, in its lane, one lane to the left or one to the right."""


def lane_options(operator: str) -> list[Executor]:
    """The skill options of ``operator`` (see :data:`LANE_OPTIONS`), each run for the operator's
    grounding."""
    return [
        Executor(f"{operator}/{name}", operator, PathPolicy(replace(PRE_NOVELTY, lane_shift=shift)))
        for name, shift in LANE_OPTIONS
    ]


ORACLE_SETTINGS: dict[str, DriveSettings] = {
    "Ice": replace(
        PRE_NOVELTY, cruise_mps=8.0, approach_mps=4.0, approach_m=40.0, turn_mps=3.5, speed_gain=0.25
    ),
    "TireRain": replace(
        PRE_NOVELTY, cruise_mps=7.0, approach_mps=4.0, approach_m=40.0, turn_mps=4.0, speed_gain=0.3
    ),
    "Obstacle": replace(PRE_NOVELTY, avoid_obstacles=True),
    # WeakBrakes: brake earlier (over 45 m instead of 25) and enter the junction slower
    "WeakBrakes": replace(PRE_NOVELTY, approach_m=45.0, approach_mps=7.0, turn_mps=7.0),
    "Mist": replace(
        PRE_NOVELTY, cruise_mps=6.0, approach_mps=5.0, turn_mps=5.0, avoid_obstacles=True, avoid_mps=3.0
    ),
}


def oracle_settings(spec: NoveltySpec | str) -> DriveSettings:
    """The oracle's settings for a novelty spec such as ``Obstacle+Ice`` (text is parsed in this
    family's registry): the most careful of the parts (lowest speeds), avoiding obstacles if any
    part needs it."""
    names = spec.names if isinstance(spec, NoveltySpec) else NoveltySpec.parse(spec, FAMILY).names
    parts = [ORACLE_SETTINGS[n] for n in names if n in ORACLE_SETTINGS] or [PRE_NOVELTY]
    out = parts[0]
    for p in parts[1:]:
        out = replace(
            out,
            cruise_mps=min(out.cruise_mps, p.cruise_mps),
            approach_mps=min(out.approach_mps, p.approach_mps),
            approach_m=max(out.approach_m, p.approach_m),
            turn_mps=min(out.turn_mps, p.turn_mps),
            speed_gain=min(out.speed_gain, p.speed_gain),
            avoid_obstacles=out.avoid_obstacles or p.avoid_obstacles,
            avoid_mps=min(out.avoid_mps, p.avoid_mps),
        )
    return out


class CounterSteerPolicy(PathPolicy):
    """The scripted controller with its steering command negated: SteeringInverted's oracle."""

    def act(self, world):
        action = super().act(world)
        if action is not None:
            action = np.array([-action[0], action[1]])
        return action


def oracle_library(spec: NoveltySpec | str) -> ExecutorLibrary:
    """A scripted oracle for a novelty spec: shows the novelty solvable by control alone."""
    names = spec.names if isinstance(spec, NoveltySpec) else NoveltySpec.parse(spec, FAMILY).names
    if "SteeringInverted" not in names:
        return scripted_library(oracle_settings(spec), tag="oracle")
    settings = oracle_settings(spec)
    return ExecutorLibrary(
        [
            Executor(f"{op}/oracle", op, CounterSteerPolicy(settings), max_steps=n)
            for op, n in MAX_STEPS.items()
        ]
    )


DRIVE_PARAMETERS = (
    SkillParameter("cruise_mps", PRE_NOVELTY.cruise_mps, 3.0, 16.0, 0.5),
    SkillParameter("approach_mps", PRE_NOVELTY.approach_mps, 2.0, 12.0, 0.5),
    SkillParameter("approach_m", PRE_NOVELTY.approach_m, 10.0, 50.0, 5.0),
    SkillParameter("turn_mps", PRE_NOVELTY.turn_mps, 2.0, 12.0, 0.5),
    SkillParameter("speed_gain", PRE_NOVELTY.speed_gain, 0.1, 1.0, 0.05),
    SkillParameter("shift", PRE_NOVELTY.shift, choices=("none", "window")),
    *(
        SkillParameter(name, getattr(PRE_NOVELTY, name), low, high, step, active_if=("shift", "window"))
        for name, low, high, step in (
            ("shift_lanes", -1.0, 1.0, 0.25),
            ("shift_from", 0.0, 0.9, 0.05),
            ("shift_length", 0.1, 1.0, 0.05),
        )
    ),
)
"""The scripted controller's searchable settings (issue 11 stage 2 on Driving): its speeds, how
hard it throttles and brakes, and a lateral-offset profile along the road (a window of the way in
which it drives in another lane). The ranges are the controller's, the same
for every novelty; the defaults are the pre-novelty controller's. No parameter switches on a
behaviour written for a novelty: the Obstacle oracle's ``avoid_obstacles`` (a lane change around
an obstacle the sensor sees) is not searchable (issue 33)."""

CONTROL_PARAMETERS = (SkillParameter("pass_offset", PRE_NOVELTY.pass_offset, -1.0, 1.0),)
"""The settings that only a per-step control sets (``correction = "parameters"``), never the
search. A lateral offset applied everywhere (tried
first) took the parameter control's Ice and TireRain seed 0 from T_adapt 2 000 and 3 000 to
0.60 and 0.50 at 6 000–8 000 steps: its exploration noise steers the car on every road. Around
an obstacle alone, it costs nothing where there is none."""


def parametrised_drive(operator: str):
    """``make(name, params)`` of the Driving family's parametrised executor of ``operator``."""

    def make(name: str, params) -> Executor:
        return Executor(
            name, operator, PathPolicy(replace(PRE_NOVELTY, **dict(params))), max_steps=MAX_STEPS[operator]
        )

    return make
