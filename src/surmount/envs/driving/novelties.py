"""The five driving novelties of the paper's Table I (prior-work-notes §7.5, Q9 of §12).

Single novelties Ice, TireRain, Obstacle and Mist, composed as ``Obstacle+Ice`` and
``Obstacle+Mist``, and two beyond the paper's (issue 33), WeakBrakes and SteeringInverted. The
friction, brake and steering novelties act through the simulator's dynamics (Bullet's per-wheel
``frictionSlip`` and wheel radius, MetaDrive's brake force and steering angle), never by scaling
the agent's actions. Each saves what it changes
and restores it on revert; each draws its parameters once from its own seeded generator.

Locality is the paper's given label (§7.4): Obstacle is local (one operator breaks: a skill over
the existing executors can drive around it), the weather and tyre novelties are global (every
operator's dynamics change: a new control executor).
"""

from __future__ import annotations

from surmount.envs.driving.sim import ObstacleSpec
from surmount.novelties.base import Novelty, register_novelty
from surmount.novelties.spec import NoveltySpec, make_novelties

FAMILY = "Driving"
DRIVING_NOVELTIES: dict[str, type[Novelty]] = {}
"""The family's novelties by name. Specs are resolved in the registry under :data:`FAMILY`, so a
name another family also uses (Pick&Place's Obstacle) cannot be confused with this one."""


def _register(name: str, description: str):
    def wrap(cls: type[Novelty]) -> type[Novelty]:
        register_novelty(name, description, family=FAMILY)(cls)  # keyed by (family, name)
        DRIVING_NOVELTIES[name] = cls
        return cls

    return wrap


@_register("Ice", "black ice: tyre friction x0.2-0.3 on every wheel")
class Ice(Novelty):
    """Every wheel's friction scaled by a factor drawn in [0.2, 0.3] (Q9)."""

    family = FAMILY
    local = False
    breaks = ("turnleft", "turnright")

    def _apply(self, world) -> None:
        self.factor = float(self.rng.uniform(0.2, 0.3))
        self._saved = list(world.wheel_friction)
        world.wheel_friction = [mu * self.factor for mu in self._saved]
        world.apply_wheels()

    def _revert(self, world) -> None:
        world.wheel_friction = self._saved
        world.apply_wheels()


@_register(
    "TireRain", "a deflated tyre in the rain: one wheel's grip and radius cut, wet road, noisy perception"
)
class TireRain(Novelty):
    """A flooded road (friction x0.28 on every wheel); one wheel, drawn at random, keeps 20 % of that
    grip and loses 20 % of its radius; the perceived pose gets Gaussian noise (0.3 m, 0.04 rad)."""

    family = FAMILY
    local = False
    breaks = ("turnleft", "turnright")
    WET = 0.28
    TIRE_GRIP = 0.2
    TIRE_RADIUS = 0.8
    NOISE_M = 0.3
    NOISE_RAD = 0.04

    def _apply(self, world) -> None:
        self.wheel = int(self.rng.integers(4))
        self._saved = (
            list(world.wheel_friction),
            list(world.wheel_radius),
            world.perception.pose_noise_m,
            world.perception.heading_noise_rad,
        )
        friction = [mu * self.WET for mu in world.wheel_friction]
        friction[self.wheel] *= self.TIRE_GRIP
        radius = list(world.wheel_radius)
        radius[self.wheel] *= self.TIRE_RADIUS
        world.wheel_friction, world.wheel_radius = friction, radius
        world.perception.pose_noise_m, world.perception.heading_noise_rad = self.NOISE_M, self.NOISE_RAD
        world.apply_wheels()

    def _revert(self, world) -> None:
        friction, radius, noise, heading_noise = self._saved
        world.wheel_friction, world.wheel_radius = friction, radius
        world.perception.pose_noise_m, world.perception.heading_noise_rad = noise, heading_noise
        world.apply_wheels()


@_register("Obstacle", "a parked car in the driving lane of one road of the graph")
class Obstacle(Novelty):
    """A static vehicle in the outer lane, halfway along the longest road of an edge drawn among
    the eastbound edges (Q9: the l2→l3 eastbound lane); tasks then pass it (§7.4 reset at l2, e)."""

    family = FAMILY
    local = True
    breaks = ("goforward",)

    def _apply(self, world) -> None:
        candidates = [(e, i) for e in world.graph.edges for i in _open_roads(world, e)]
        east = [c for c in candidates if c[0].leave == "e"] or candidates
        edge, index = east[int(self.rng.integers(len(east)))]
        self.spec = ObstacleSpec((edge.src, edge.dst, edge.leave), index, 0.5)
        world.obstacle_specs.append(self.spec)
        world.respawn_obstacles()

    def _revert(self, world) -> None:
        world.obstacle_specs.remove(self.spec)
        world.respawn_obstacles()


def _open_roads(world, edge) -> list[int]:
    """The longest road of an edge that is no location's own road (a car may start there), if
    it is at least 30 m long."""
    own = set(world.graph.straight_roads.values())
    options = [(world.path((k,)).length, i) for i, k in enumerate(edge.roads) if k not in own]
    best = max(options, default=(0.0, -1))
    return [best[1]] if best[0] >= 30.0 else []


@_register("Mist", "mist: the obstacle sensor sees 8-12 m instead of 50 m and drops 30 % of its detections")
class Mist(Novelty):
    family = FAMILY
    local = False
    breaks = ()  # it blinds the obstacle sensor only: alone, with no obstacle, nothing breaks
    DROPOUT = 0.3

    def _apply(self, world) -> None:
        self.range_m = float(self.rng.uniform(8.0, 12.0))
        self._saved = (world.perception.range_m, world.perception.dropout)
        world.perception.range_m, world.perception.dropout = self.range_m, self.DROPOUT

    def _revert(self, world) -> None:
        world.perception.range_m, world.perception.dropout = self._saved


@_register("WeakBrakes", "worn brakes: a full brake command gives 30 % of the brake force")
class WeakBrakes(Novelty):
    """MetaDrive's ``max_brake_force`` scaled by a factor drawn in [0.28, 0.32]: the brake command
    (``throttle_brake < 0``) still reaches the brakes, which give less. The throttle, the steering
    and MetaDrive's rolling drag (its fixed brake of 2 while throttling or coasting) are untouched.

    Not an impasse: the full brake is capped by the tyres' grip, so 30 % of the force still gives
    about 45 % of the deceleration, more than the pre-novelty controller needs (docs/novelties.md,
    "Beyond the paper's five")."""

    family = FAMILY
    local = False
    breaks = ()  # measured: the pre-novelty agent needs less braking than 30 % gives (docs/novelties.md)
    FACTOR = 0.3
    JITTER = 0.02

    def _apply(self, world) -> None:
        self.factor = float(self.rng.uniform(self.FACTOR - self.JITTER, self.FACTOR + self.JITTER))
        self._saved = world.brake_force
        world.brake_force = self._saved * self.factor
        world.apply_wheels()

    def _revert(self, world) -> None:
        world.brake_force = self._saved
        world.apply_wheels()


@_register("SteeringInverted", "a miswired steering rack: a left steering command turns the wheels right")
class SteeringInverted(Novelty):
    """MetaDrive's ``max_steering`` negated: the steering command's sign is reversed at the wheels.

    The pure-pursuit controller then steers away from its path at once; its parameters (speeds,
    the speed gain, a lateral-offset window) and the skill's lane options all steer with the same
    sign, and every plan drives. It draws nothing (seeded for the API's sake)."""

    family = FAMILY
    local = False
    breaks = ("goforward", "turnleft", "turnright")

    def _apply(self, world) -> None:
        self._saved = world.max_steering
        world.max_steering = -self._saved
        world.apply_wheels()

    def _revert(self, world) -> None:
        world.max_steering = self._saved
        world.apply_wheels()


def make_driving_novelties(spec: NoveltySpec | str, seed: int | None = None) -> list[Novelty]:
    """The novelties of a spec such as ``Obstacle+Ice`` (text is parsed in this family's registry),
    each with its own seeded generator."""
    return make_novelties(spec, seed, family=FAMILY)


NOVELTY_ORDER = ("Ice", "TireRain", "Obstacle", "Obstacle+Ice", "Obstacle+Mist")
"""Table I's columns, in the order of the original's `rapid` sequence of novelties."""
