"""The driving :class:`~surmount.world.World`: a MetaDrive town seen through the road-graph detector.

The town is a MetaDrive block sequence (``S`` straight, ``X`` four-way, ``T`` three-way junction),
two lanes each way, no traffic; the car is MetaDrive's default vehicle (Bullet ray-cast vehicle,
per-wheel tyre friction), action ``[steer, throttle/brake]`` in [-1, 1]², 0.1 s per action (5
physics steps of 0.02 s), as the CARLA original's ``fixed_delta_seconds=0.1`` (§7.1). Each episode
drives from a start junction to a goal junction (seeded draws). Resets after the first teleport
the car instead of rebuilding the scene (about 1 ms instead of 100 ms).

MetaDrive downloads its assets on first start, which cannot work offline; its state-only mode
runs with a small asset stub (:mod:`surmount.envs.driving.assets`), written by the set-up.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from surmount.envs.driving import roadgraph as rg
from surmount.envs.driving.config import DrivingConfig
from surmount.envs.driving.detector import DrivingDetector, path_features
from surmount.envs.driving.effects import expected_effects
from surmount.envs.driving.render import top_down
from surmount.envs.driving.sim import (
    DRIVING_LANE,
    ObstacleSpec,
    Path,
    Perception,
    Pose,
    make_metadrive_env,
    road_graph_of,
)
from surmount.errors import ValidationError
from surmount.symbolic.atoms import Atom, Conjunction, State
from surmount.symbolic.structs import GroundOperator

_LAST_GRAPH: list[rg.RoadGraph] = []


def last_graph() -> rg.RoadGraph | None:
    """The road graph of the last world built in this process (MetaDrive runs one engine)."""
    return _LAST_GRAPH[-1] if _LAST_GRAPH else None


_LIVE: list[DrivingWorld] = []
"""The world whose MetaDrive engine runs (MetaDrive runs one engine per process)."""


class DrivingWorld:
    """A MetaDrive town with a road-graph task per episode; see the module docstring.

    Scripted executors read :meth:`pose` (the car's state through the perception, noisy under
    rain) and follow :meth:`operator_path`; the planner sees only :meth:`detect`.
    """

    family_name = "Driving"

    def __init__(self, config: DrivingConfig | None = None, seed: int | None = None):
        self.config = config or DrivingConfig()
        # MetaDrive runs one engine per process: the world built last takes it over, and an
        # earlier one says so when used (Gymnasium's check_env makes a second env of an id).
        for old in list(_LIVE):
            old._close(_SUPERSEDED)
        self._closed: str | None = None
        self.env = make_metadrive_env(self.config)
        _LIVE.append(self)
        self.env.reset()
        self._vehicle = self.env.agent
        self.graph = road_graph_of(self.env, self.config)
        _LAST_GRAPH[:] = [self.graph]
        self.roads = {
            (f, t): lanes
            for f, tos in self.env.engine.current_map.road_network.graph.items()
            for t, lanes in tos.items()
        }
        self.static_facts = rg.static_facts(self.graph)
        self._states: dict[tuple[bool, ...], State] = {}
        self.tasks = self._feasible_tasks()
        self.wheel_friction = [self.config.wheel_friction] * 4
        self.wheel_radius = [float(w.getWheelRadius()) for w in self.wheels()]
        self.brake_force = float(self.vehicle.config["max_brake_force"])
        """MetaDrive's ``max_brake_force`` of the ego vehicle: the Bullet brake of each wheel at a
        full brake command (``throttle_brake = -1``); MetaDrive reads it at every action."""
        self.max_steering = float(self.vehicle.max_steering)
        """MetaDrive's ``max_steering``: the front wheels' angle at a full steering command
        (``steer = 1``, to the left); negative, the steering is reversed."""
        self.perception = Perception(range_m=self.config.perception_range_m)
        self.obstacle_specs: list[ObstacleSpec] = []
        self._obstacles: list[Any] = []
        self._obstacle_xy = np.zeros((0, 2))
        self.obstacle_headings: list[float] = []
        self._paths: dict[tuple, Path] = {}
        self.reference: Path | None = None
        self.target_speed = 0.0
        self._steps = 0
        self._episode = 0
        self.rng = np.random.default_rng(seed)
        self._fixed: tuple[str | None, str | None, str | None] | None = None
        self.exact_reset = self.config.exact_reset
        self.fast_step = self.config.fast_step
        self._pose_key: tuple | None = None
        self._pose: Pose | None = None
        self._projection_key: tuple | None = None
        self._projection: tuple[int, float] = (0, 0.0)
        self.start, self.start_dir, self.goal = self.tasks[0]
        self.task = rg.make_task(self.graph, *self.tasks[0])
        self.detector = DrivingDetector(self)
        self.reset(seed)

    @property
    def vehicle(self):
        """MetaDrive's ego vehicle (looked up once: ``env.agent`` rebuilds a dict per call)."""
        return self._vehicle

    def wheels(self) -> list:
        """The ego vehicle's Bullet wheels, read from the vehicle now.

        Never ``vehicle.wheels``: MetaDrive keeps the ``BulletWheel`` that each ``createWheel``
        returned, a reference into Bullet's wheel array, and adding the next wheel reallocates that
        array. The first two of the four are left pointing at freed memory: what is written
        through them never reaches the car, and it corrupts the heap (the segmentation faults in
        garbage collection that CI hit).
        """
        system = self.vehicle.system
        return [system.getWheel(i) for i in range(system.getNumWheels())]

    # ------------------------------------------------------------------ World protocol

    def reset(self, seed: int | None = None) -> None:
        self._check_open()
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.start, self.start_dir, self.goal = self._draw_task()
        self.task = rg.make_task(self.graph, self.start, self.start_dir, self.goal)
        if self.exact_reset:
            self._clear_obstacles()
            self.env.reset()
            self._vehicle = self.env.agent
        self._place_car()
        self.respawn_obstacles()
        self.reference, self.target_speed = None, 0.0
        self._steps = 0
        self._episode += 1
        self._pose_key = self._projection_key = None
        self.detector.invalidate()

    def step(self, action: np.ndarray) -> None:
        self._check_open()
        if self.time_up:
            raise ValidationError(f"the episode is over ({self.config.horizon} steps); call reset()")
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(-1), -1.0, 1.0)
        if a.shape != (2,):
            raise ValidationError(f"a driving action is [steer, throttle/brake], got shape {a.shape}")
        if self.fast_step:
            env = self.env
            env._step_simulator(env._preprocess_actions(a))
        else:
            self.env.step(a)
        self._steps += 1

    def detect(self) -> State:
        """The detector's atoms joined with the map's static facts (one State per truth pattern:
        hashing ~80 static atoms at every step would cost more than the detector itself)."""
        truth = self.detector.readings().truth
        state = self._states.get(truth)
        if state is None:
            state = State(self.detector.detect().atoms | self.static_facts)
            self._states[truth] = state
        return state

    def observation(self) -> np.ndarray:
        """Lane-relative features along the current operator's path (§12 Q9), float32."""

        return path_features(self)

    def expected_effects(self, operator: GroundOperator) -> Conjunction[Atom]:
        return expected_effects(operator, self.task)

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
        v = self.vehicle
        return {
            "driving/start": self.start,
            "driving/start_dir": self.start_dir,
            "driving/goal": self.goal,
            "driving/crash": bool(v.crash_vehicle or v.crash_object),
            "driving/speed_mps": round(float(v.speed), 3),
            "driving/position": [round(float(c), 2) for c in v.position],
        }

    @property
    def action_dim(self) -> int:
        return 2

    @property
    def observation_dim(self) -> int:
        return int(self.observation().shape[0])

    def goal_vector(self) -> np.ndarray:
        return self.detector.vector()

    def goal_literals(self, conjunction: Conjunction[Atom]) -> dict[str, bool | float]:
        key_of = self.detector.key_of
        out: dict[str, bool | float] = {key_of[a]: True for a in conjunction.positive if a in key_of}
        out.update({key_of[a]: False for a in conjunction.negative if a in key_of})
        return out

    def render(self) -> np.ndarray:
        """The top-down map (:meth:`render_top_down`) at the config's ``image_size``."""
        return self.render_top_down()

    def render_top_down(self, title: str | None = None) -> np.ndarray:
        """A top-down RGB picture (matplotlib, from the road network; MetaDrive's renderers need
        its downloadable assets), ``image_size`` pixels."""

        return top_down(self, title, self.config.image_size)

    def close(self) -> None:
        """Close the MetaDrive engine (again: nothing)."""
        self._close("it was closed")

    def _close(self, why: str) -> None:
        if self._closed is None:
            self.env.close()
            self._closed = why
        if self in _LIVE:
            _LIVE.remove(self)

    def _check_open(self) -> None:
        if self._closed is not None:
            raise ValidationError(f"this Driving world cannot be used: {self._closed}")

    # ------------------------------------------------------------------ sensing

    def true_pose(self) -> Pose:
        v = self.vehicle
        x, y = v.position
        return Pose(float(x), float(y), float(v.heading_theta), float(v.speed))

    def pose(self) -> Pose:
        """The car's pose as perceived (rain adds noise, §7.5 Tire&Rain); one reading per step."""
        key = (self._episode, self._steps)
        if self._pose_key != key:
            self._pose, self._pose_key = self._perceive(self.true_pose()), key
        return self._pose  # type: ignore[return-value]

    def _perceive(self, p: Pose) -> Pose:
        q = self.perception
        if q.pose_noise_m == 0.0 and q.heading_noise_rad == 0.0:
            return p
        nx, ny = self.rng.normal(0.0, q.pose_noise_m, 2)
        return Pose(p.x + nx, p.y + ny, p.heading + self.rng.normal(0.0, q.heading_noise_rad), p.speed)

    def projection(self) -> tuple[int, float]:
        """The perceived pose projected on :attr:`reference`: (index, distance); one per step."""
        key = (self._episode, self._steps, id(self.reference))
        if self._projection_key != key:
            assert self.reference is not None
            self._projection, self._projection_key = self.reference.project(self.pose().xy), key
        return self._projection

    def crashed(self) -> bool:
        v = self.vehicle
        return bool(v.crash_vehicle or v.crash_object or v.crash_building)

    def obstacle_ahead(self, lateral_band_m: float = 2.5) -> tuple[float, float]:
        """(distance, lateral offset) of the nearest obstacle ahead as the sensor sees it; (inf, 0) if none."""
        if not len(self._obstacle_xy):
            return math.inf, 0.0
        p = self.true_pose()
        c, s = math.cos(p.heading), math.sin(p.heading)
        best = (math.inf, 0.0)
        for ox, oy in self._obstacle_xy:
            dx, dy = ox - p.x, oy - p.y
            fwd, lat = c * dx + s * dy, -s * dx + c * dy
            if fwd > 0 and abs(lat) < lateral_band_m and fwd < best[0]:
                best = (fwd, lat)
        q = self.perception
        if best[0] > q.range_m or (q.dropout > 0 and self.rng.random() < q.dropout):
            return math.inf, 0.0
        return best

    # ------------------------------------------------------------------ paths

    def path(self, roads: tuple[rg.RoadKey, ...], lane: int = DRIVING_LANE) -> Path:
        """The polyline along ``lane`` of consecutive ``roads`` (cached)."""
        key = (roads, lane)
        if key not in self._paths:
            pts, hs = [], []
            for k in roads:
                lanes = self.roads[k]
                ln = lanes[lane if lane >= 0 else len(lanes) + lane]
                n = max(2, int(math.ceil(ln.length)))
                for s in np.linspace(0.0, ln.length, n, endpoint=False):
                    pts.append(ln.position(float(s), 0.0))
                    hs.append(ln.heading_theta_at(float(s)))
            pts_a = np.asarray(pts, dtype=float)
            seg = np.hypot(*np.diff(pts_a, axis=0).T)
            self._paths[key] = Path(pts_a, np.concatenate([[0.0], np.cumsum(seg)]), np.asarray(hs))
        return self._paths[key]

    def operator_roads(self, op: GroundOperator) -> tuple[rg.RoadKey, ...]:
        """The roads an operator drives along (with the approach before and one road after)."""
        g = self.graph
        args = [o.name for o in op.objects]
        if op.name == "goforward":
            src, dst, fd, _ = args
            edge = g.edge(src, dst, fd)
            head = self._departure_roads(src, fd)
            return head + edge.roads + self._arrival_tail(dst, edge.arrive)
        if op.name in ("turnleft", "turnright"):
            loc, fd, td = args
            turn = g.turn(loc, fd, td)
            after = [e.roads[0] for e in g.edges if e.src == loc and e.leave == td]
            return (g.approaches[(loc, fd)], turn.road, *after[:1])
        raise ValidationError(f"no path for operator {op}")

    def operator_path(self, op: GroundOperator) -> Path:
        return self.path(self.operator_roads(op))

    def set_reference(self, path: Path | None, target_speed: float = 0.0) -> None:
        """The path (and speed) the current executor follows; :meth:`observation` is relative to it."""
        self.reference, self.target_speed = path, target_speed

    def _departure_roads(self, src: str, fd: str) -> tuple[rg.RoadKey, ...]:
        loc = self.graph.location(src)
        if loc.kind == "i":
            return ()
        # The internal road ending facing fd nearest the car: the straight one from the
        # approach, or the turn the car has just taken.
        xy = self.true_pose().xy
        options = [t for t in self.graph.turns if t.location == src and t.dir_out == fd]
        best = min(options, key=lambda t: (self._distance_to(t, xy), t.side != "straight"))
        return (self.graph.approaches[(src, best.dir_in)], best.road)

    def _distance_to(self, turn: rg.Turn, xy: np.ndarray) -> float:
        roads = (self.graph.approaches[(turn.location, turn.dir_in)], turn.road)
        return self.path(roads).project(xy)[1]

    def _arrival_tail(self, dst: str, arrive: str) -> tuple[rg.RoadKey, ...]:
        loc = self.graph.location(dst)
        if loc.kind == "i":
            # an edge from a straight-through location starts with its own road, already driven
            nxt = [
                e.roads[1]
                for e in self.graph.edges
                if e.src == dst and e.leave == arrive and len(e.roads) > 1
            ]
            return tuple(nxt[:1])
        # keep looking ahead into the junction: its straight road, else any road from the approach
        entering = [t for t in self.graph.turns if t.location == dst and t.dir_in == arrive]
        entering.sort(key=lambda t: t.side != "straight")
        return tuple(t.road for t in entering[:1])

    # ------------------------------------------------------------------ episodes

    def _feasible_tasks(self) -> list[tuple[str, str, str]]:
        g = self.graph
        starts = [(x.name, d) for x in g.locations for d in g.arrivals(x.name)]
        return [
            (s, d, goal.name)
            for s, d in starts
            for goal in g.locations
            if goal.name != s and g.route(s, d, goal.name) is not None
        ]

    def fix_task(
        self, start: str | None = None, start_dir: str | None = None, goal: str | None = None
    ) -> None:
        """Drive every following episode from ``start`` to ``goal`` (None: draw them again);
        the same as the config's ``start``/``start_dir``/``goal``, for a world already built."""
        if (start is None) != (goal is None):
            raise ValidationError("fix_task needs both start and goal, or neither")
        if start is not None:
            self.graph.location(start), self.graph.location(goal)  # type: ignore[arg-type]
        self._fixed = (start, start_dir, goal) if start is not None else None

    def _draw_task(self) -> tuple[str, str, str]:
        c = self.config
        fixed = self._fixed or (c.start, c.start_dir, c.goal)
        if fixed[0] is not None and fixed[2] is not None:
            start, d, goal = str(fixed[0]), fixed[1], str(fixed[2])
            d = d or self.graph.arrivals(start)[0]
            if self.graph.route(start, d, goal) is None:
                raise ValidationError(f"no route from {start} facing {d} to {goal}")
            return start, d, goal
        pool = self.tasks
        if self.obstacle_specs and c.tasks_through_obstacles:
            edges = {s.edge for s in self.obstacle_specs}
            pool = [t for t in pool if edges & self.route_edges(*t)] or pool
        return pool[int(self.rng.integers(len(pool)))]

    def route_edges(self, start: str, d: str, goal: str) -> set[tuple[str, str, str]]:
        ops = self.graph.route(start, d, goal) or []
        return {(o[1], o[2], o[3]) for o in ops if o[0] == "goforward"}

    def _place_car(self) -> None:
        g = self.graph
        loc = g.location(self.start)
        if loc.kind == "i":
            road = g.straight_roads[(self.start, self.start_dir)]
            lanes = self.roads[road]
            lane, s = lanes[-1], lanes[-1].length / 2 - 4.0
        else:
            road = g.approaches[(self.start, self.start_dir)]
            lanes = self.roads[road]
            lane, s = lanes[-1], lanes[-1].length - 6.0
        v = self.vehicle
        heading = float(lane.heading_theta_at(s))
        v.set_pitch(0.0)
        v.set_roll(0.0)
        v.set_position(lane.position(s, 0.0), height=v.HEIGHT / 2)
        v.set_heading_theta(heading)
        v.set_velocity([math.cos(heading), math.sin(heading)], 0.0)
        v.body.setAngularVelocity(_vec3(0.0, 0.0, 0.0))
        v.set_steering(0.0)
        # A teleport keeps Bullet's per-wheel state; zero it so that a seeded reset is exact.
        v.system.resetSuspension()
        for i, w in enumerate(self.wheels()):
            w.setRotation(0.0)
            w.setDeltaRotation(0.0)
            w.setSuspensionRelativeVelocity(0.0)
            w.setSkidInfo(1.0)
            v.system.applyEngineForce(0.0, i)
            v.system.setBrake(0.0, i)
        v.crash_vehicle = v.crash_object = v.crash_building = False
        self.apply_wheels()

    def apply_wheels(self) -> None:
        """Write :attr:`wheel_friction` and :attr:`wheel_radius` into the Bullet wheels, and
        :attr:`brake_force` and :attr:`max_steering` into the vehicle (at every reset: an exact
        reset builds a new one)."""
        v = self.vehicle
        v.config["max_brake_force"] = self.brake_force
        # MetaDrive asserts that its config and its attribute agree
        v.config["max_steering"] = v.max_steering = self.max_steering
        for w, mu, r in zip(self.wheels(), self.wheel_friction, self.wheel_radius, strict=True):
            w.setFrictionSlip(float(mu))
            w.setWheelRadius(float(r))

    def respawn_obstacles(self) -> None:
        """Put the obstacles of :attr:`obstacle_specs` into the scene (after a novelty changed them)."""
        self._clear_obstacles()
        xy, headings = [], []
        for spec in self.obstacle_specs:
            edge = self.graph.edge(*spec.edge)
            lanes = self.roads[edge.roads[spec.road_index]]
            lane = lanes[spec.lane if spec.lane >= 0 else len(lanes) + spec.lane]
            s = spec.s_fraction * lane.length
            self._obstacles.append(self._spawn_vehicle(lane, s))
            xy.append(lane.position(s, 0.0))
            headings.append(float(lane.heading_theta_at(s)))
        self._obstacle_xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        self.obstacle_headings = headings

    def _clear_obstacles(self) -> None:
        if self._obstacles:
            self.env.engine.clear_objects([o.id for o in self._obstacles], force_destroy=True)
            self._obstacles = []

    def _spawn_vehicle(self, lane, s: float):
        from metadrive.component.vehicle.vehicle_type import StaticDefaultVehicle  # lazy: metadrive

        obj = self.env.engine.spawn_object(
            StaticDefaultVehicle,
            vehicle_config={"spawn_lane_index": lane.index, "spawn_longitude": float(s)},
            force_spawn=True,
        )
        obj.set_static(True)
        return obj

    @property
    def obstacle_positions(self) -> np.ndarray:
        return self._obstacle_xy.copy()


_SUPERSEDED = (
    "another Driving world was built after it, and MetaDrive runs one engine per process; "
    "use one world at a time (close it and build it again, or pass the one you have)"
)


def _vec3(x: float, y: float, z: float):
    from panda3d.core import Vec3  # lazy: panda3d

    return Vec3(x, y, z)
