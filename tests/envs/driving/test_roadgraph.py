"""The road graph against the simulator's map, and the planning domain built from it (§7.2)."""

from __future__ import annotations

import math

import numpy as np

from surmount.envs.driving import roadgraph as rg
from surmount.symbolic.pddl_io import domain_to_pddl, parse_domain, parse_problem, task_to_pddl


class _Lane:
    """A straight lane for a synthetic network (MetaDrive's lane interface)."""

    def __init__(self, a, b, turn_deg=None):
        self.a, self.b = np.asarray(a, float), np.asarray(b, float)
        self.length = float(np.linalg.norm(self.b - self.a))
        self.internal = turn_deg is not None
        d = self.b - self.a
        straight = math.atan2(d[1], d[0])
        self.h0, self.h1 = (
            (math.radians(turn_deg[0]), math.radians(turn_deg[1])) if turn_deg else (straight, straight)
        )

    def position(self, s, t):
        d = (self.b - self.a) / self.length
        return self.a + s * d + t * np.array([-d[1], d[0]])

    def heading_theta_at(self, s):
        return self.h0 + (self.h1 - self.h0) * s / self.length


def _t_junction() -> dict:
    """A T with arms west, east and south (centre at the origin, 10 m to each entry) and a
    straight block east of it."""
    L = _Lane
    return {
        "wa": {"wi": [L((-50, 0), (-10, 0))]},  # approach from the west, facing e
        "ea": {"ei": [L((50, 0), (10, 0))]},  # approach from the east, facing w
        "sa": {"si": [L((0, -50), (0, -10))]},  # approach from the south, facing n
        "wi": {"eo": [L((-10, 0), (10, 0), (0, 0))], "so": [L((-10, 0), (0, -10), (0, -90))]},
        "ei": {"wo": [L((10, 0), (-10, 0), (180, 180))], "so": [L((10, 0), (0, -10), (180, 270))]},
        "si": {"wo": [L((0, -10), (-10, 0), (90, 180))], "eo": [L((0, -10), (10, 0), (90, 0))]},
        "eo": {"east": [L((10, 0), (80, 0))]},
        "eb": {"ea": [L((80, 0), (50, 0))]},  # the straight block's return road
        "wo": {"west": [L((-10, 0), (-60, 0))]},
        "so": {"south": [L((0, -10), (0, -60))]},
    }


def test_extract_a_synthetic_t_junction():
    graph = rg.extract(_t_junction(), lambda lane: lane.internal, [(("eo", "east"), ("eb", "ea"))])
    assert sorted((x.name, x.kind) for x in graph.locations) == [("j1", "t"), ("s1", "i")]
    sides = {(t.dir_in, t.dir_out): t.side for t in graph.turns}
    assert sides == {
        ("e", "e"): "straight",
        ("e", "s"): "right",
        ("w", "w"): "straight",
        ("w", "s"): "left",
        ("n", "w"): "left",
        ("n", "e"): "right",
    }
    assert {(e.src, e.leave, e.dst, e.arrive) for e in graph.edges} == {
        ("j1", "e", "s1", "e"),
        ("s1", "w", "j1", "w"),
    }
    assert graph.route("j1", "n", "s1") == [
        ("turnright", "j1", "n", "e"),
        ("goforward", "j1", "s1", "e", "e"),
    ]


def test_town_has_six_junctions_of_mixed_types(world):
    kinds = [x.kind for x in world.graph.locations]
    assert sum(k in ("x", "t") for k in kinds) >= 4 and len(kinds) >= 6
    assert {"x", "t", "i"} <= set(kinds)
    lanes = {k: len(v) for k, v in world.roads.items()}
    assert set(lanes.values()) == {2}, "two lanes each way"


def test_edges_are_chains_of_the_simulator_roads(world):
    for e in world.graph.edges:
        assert all(k in world.roads for k in e.roads)
        for a, b in zip(e.roads, e.roads[1:], strict=False):
            assert a[1] == b[0], f"{e}: {a} does not lead to {b}"
        lane = world.roads[e.roads[-1]][0]
        assert rg.direction_of(lane.heading_theta_at(lane.length)) == e.arrive
        dst = world.graph.location(e.dst)
        if dst.kind == "i":  # the edge ends with the location's own road
            assert world.graph.straight_roads[(e.dst, e.arrive)] == e.roads[-1]
        else:  # the edge ends at the junction's entry, inside its zone
            end = lane.position(lane.length, 0.0)
            assert np.hypot(end[0] - dst.centre[0], end[1] - dst.centre[1]) < dst.radius_m


def test_turns_match_lane_geometry(world):
    for t in world.graph.turns:
        lane = world.roads[t.road][0]
        turned = rg.DIRECTIONS.index(t.dir_out) - rg.DIRECTIONS.index(t.dir_in)
        expected = {0: "straight", 1: "left", -3: "left", -1: "right", 3: "right"}[turned]
        assert t.side == expected
        assert (
            abs(rg.heading_of(t.dir_in) - lane.heading_theta_at(0.0)) % (2 * math.pi) < 0.1
            or abs(abs(rg.heading_of(t.dir_in) - lane.heading_theta_at(0.0)) - 2 * math.pi) < 0.1
        )


def test_domain_and_task_round_trip_through_pddl(world):
    text = domain_to_pddl(rg.DOMAIN)
    domain = parse_domain(text)
    assert domain == rg.DOMAIN
    assert parse_problem(task_to_pddl(world.task), domain) == world.task


def test_static_facts_come_from_the_map(world):
    names = {a.predicate.name for a in world.static_facts}
    assert names == set(rg.STATIC)
    assert len([a for a in world.static_facts if a.predicate.name == "connected"]) == len(world.graph.edges)
