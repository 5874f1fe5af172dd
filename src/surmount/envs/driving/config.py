"""The settings of the driving domain: the MetaDrive town, the episode and its task, the car's
tyres and sensor, the top-down picture (:class:`DrivingConfig`, the family's ``config_cls``)."""

from __future__ import annotations

from dataclasses import dataclass

from surmount.envs.driving import roadgraph as rg
from surmount.errors import ValidationError


@dataclass(frozen=True)
class DrivingConfig:
    """The simulator settings of the driving domain."""

    map: str = "SXSTSXSTSX"
    """MetaDrive block sequence: S straight (a straight-through location), X and T junctions."""
    map_seed: int = 0
    """MetaDrive's scenario seed: block lengths, T orientations."""
    lane_num: int = 2
    """Lanes each way."""
    lane_width_m: float = 3.5
    horizon: int = 1000
    """Actions per episode (§V: 1,000 interactions)."""
    decision_repeat: int = 5
    """Physics steps of 0.02 s per action."""
    junction_radius_m: float = 25.0
    """The zone around an X/T junction's centre in which the car is ``at`` it."""
    straight_radius_m: float = 8.0
    start: str | None = None
    """A fixed start location (None: drawn per episode)."""
    start_dir: str | None = None
    goal: str | None = None
    wheel_friction: float = 0.9
    """MetaDrive's nominal tyre friction (Bullet ``frictionSlip``)."""
    perception_range_m: float = 50.0
    """How far the obstacle sensor sees."""
    exact_reset: bool = False
    """Reset MetaDrive itself at every episode (about 0.1 s) instead of teleporting the car (about
    1 ms): a teleport leaves Bullet's sub-step time accumulator behind, so a seeded episode
    repeats only to about 0.1 mm; the Gymnasium ids reset exactly."""
    fast_step: bool = True
    """Step MetaDrive's simulator alone (its ``_step_simulator``: the vehicle's action, the
    physics, the scene's after-step updates) and skip what ``env.step`` computes after it, its
    reward, termination, cost and observation, which this domain never reads (about a fifth of
    a step). The physics is the same (``tests/envs/driving/test_world_step.py``); False: ``env.step``."""
    tasks_through_obstacles: bool = True
    """With an obstacle in the scene, draw only tasks whose route passes it (as the original
    reset at the obstacle's road, §7.4)."""
    image_size: tuple[int, int] = (640, 480)
    """Width and height (pixels) of :meth:`DrivingWorld.render`'s top-down map."""

    def __post_init__(self) -> None:
        if not self.map or set(self.map) - set("SXT"):
            raise ValidationError(f"map must be a sequence of S, X and T blocks, got {self.map!r}")
        if self.lane_num < 1 or self.horizon <= 0 or self.decision_repeat <= 0:
            raise ValidationError(
                f"lane_num, horizon and decision_repeat must be > 0, got {self.lane_num}, "
                f"{self.horizon}, {self.decision_repeat}"
            )
        if len(self.image_size) != 2 or min(self.image_size) < 1:
            raise ValidationError(
                f"image_size takes a width and a height of at least 1 pixel, got {self.image_size}"
            )
        for name in ("start_dir",):
            value = getattr(self, name)
            if value is not None and value not in rg.DIRECTIONS:
                raise ValidationError(f"{name} must be one of {rg.DIRECTIONS}, got {value!r}")
