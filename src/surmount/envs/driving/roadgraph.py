"""The road graph of a driving map and its planning domain (prior-work-notes §7.2).

Locations are the map's junctions: X and T junctions (the connected groups of junction-internal
roads of the simulator's road network) and straight-through locations (the map's straight
blocks). Directions are the compass points ``n e s w`` (``e`` = +x, ``n`` = +y). The static facts
``connected(from, to, dir_leaving)``, ``connecting(from, to, dir_arriving)`` and
``validturn(junction, dir_from, dir_to)`` are read from the network, not typed by hand; ``cw`` and
``ccw`` are the compass. Nothing here imports the simulator: :func:`extract` reads any object with
MetaDrive's ``graph[from][to] -> [lanes]`` layout, whose lanes have ``length``, ``position(s, t)``
and ``heading_theta_at(s)``.

The domain (STRIPS, planned with pyperplan):

- ``goforward(?from ?to ?fd ?td)``: ``at(?from) ∧ dir(?fd) ∧ connected(?from,?to,?fd) ∧
  connecting(?from,?to,?td)`` → ``at(?to) ∧ dir(?td) ∧ canturn``, ``¬at(?from)``;
- ``turnleft(?l ?fd ?td)`` / ``turnright``: ``at(?l) ∧ canturn ∧ dir(?fd) ∧ ccw/cw(?fd,?td) ∧
  validturn(?l,?fd,?td)`` → ``dir(?td)``, ``¬dir(?fd) ∧ ¬canturn``. (DIARC's version omits
  ``at(?l)``, which lets a plan turn at any junction; it is required here.)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from surmount.errors import UnknownNameError, ValidationError
from surmount.symbolic.atoms import OBJECT, Atom, Conjunction, Object, Predicate, State, Type, Variable
from surmount.symbolic.structs import Domain, LiftedOperator, Task

DIRECTIONS = ("e", "n", "w", "s")
"""Counter-clockwise from +x: index k is the heading k·90°."""
RoadKey = tuple[str, str]


def direction_of(heading_rad: float) -> str:
    """The compass point nearest to a heading (radians, 0 = +x = east)."""
    return DIRECTIONS[round(heading_rad / (math.pi / 2)) % 4]


def heading_of(direction: str) -> float:
    """The heading (radians) of a compass point."""
    return DIRECTIONS.index(direction) * math.pi / 2


def ccw(d: str) -> str:
    """The direction a left turn from ``d`` faces."""
    return DIRECTIONS[(DIRECTIONS.index(d) + 1) % 4]


def cw(d: str) -> str:
    """The direction a right turn from ``d`` faces."""
    return DIRECTIONS[(DIRECTIONS.index(d) - 1) % 4]


@dataclass(frozen=True)
class Location:
    """A junction of the road graph: ``kind`` is ``x``, ``t`` or ``i`` (straight-through)."""

    name: str
    kind: str
    centre: tuple[float, float]
    radius_m: float
    """The zone in which the car is ``at`` the location."""


@dataclass(frozen=True)
class Edge:
    """Driving from ``src`` leaving in ``leave`` reaches ``dst`` arriving in ``arrive``."""

    src: str
    dst: str
    leave: str
    arrive: str
    roads: tuple[RoadKey, ...]
    """The street roads from ``src``'s departure to ``dst`` (its approach or its straight road)."""


@dataclass(frozen=True)
class Turn:
    """One junction-internal road: from the approach facing ``dir_in`` to the exit facing ``dir_out``."""

    location: str
    dir_in: str
    dir_out: str
    road: RoadKey

    @property
    def side(self) -> str:
        if self.dir_out == self.dir_in:
            return "straight"
        return "left" if self.dir_out == ccw(self.dir_in) else "right"


@dataclass(frozen=True)
class RoadGraph:
    """Locations, edges and turns of a map, with the roads each is made of."""

    locations: tuple[Location, ...]
    edges: tuple[Edge, ...]
    turns: tuple[Turn, ...]
    approaches: Mapping[tuple[str, str], RoadKey]
    """(junction, dir_in) -> the street road that enters it facing ``dir_in``."""
    straight_roads: Mapping[tuple[str, str], RoadKey]
    """(straight-through location, dir) -> its road in that direction."""

    def location(self, name: str) -> Location:
        for loc in self.locations:
            if loc.name == name:
                return loc

        raise UnknownNameError("location", name, [x.name for x in self.locations])

    def edge(self, src: str, dst: str, leave: str) -> Edge:
        for e in self.edges:
            if (e.src, e.dst, e.leave) == (src, dst, leave):
                return e
        raise ValidationError(f"no road leaves {src} facing {leave} toward {dst}")

    def turn(self, location: str, dir_in: str, dir_out: str) -> Turn:
        for t in self.turns:
            if (t.location, t.dir_in, t.dir_out) == (location, dir_in, dir_out):
                return t
        raise ValidationError(f"{location} has no road from facing {dir_in} to facing {dir_out}")

    def arrivals(self, location: str) -> list[str]:
        """Directions in which the car can arrive at ``location``."""
        return sorted({e.arrive for e in self.edges if e.dst == location})

    def route(self, src: str, dir_: str, dst: str) -> list[tuple[str, ...]] | None:
        """A shortest operator sequence by breadth-first search (for task sampling and tests)."""
        start = (src, dir_, True)
        parent: dict[tuple, tuple | None] = {start: None}
        frontier = [start]
        while frontier:
            nxt = []
            for node in frontier:
                loc, d, can = node
                if loc == dst:
                    return _unwind(parent, node)
                for op, succ in self._successors(loc, d, can):
                    if succ not in parent:
                        parent[succ] = (node, op)
                        nxt.append(succ)
            frontier = nxt
        return None

    def _successors(self, loc: str, d: str, can: bool):
        for e in self.edges:
            if e.src == loc and e.leave == d:
                yield ("goforward", loc, e.dst, d, e.arrive), (e.dst, e.arrive, True)
        if can:
            for t in self.turns:
                if t.location == loc and t.dir_in == d and t.side != "straight":
                    yield (f"turn{t.side}", loc, d, t.dir_out), (loc, t.dir_out, False)


def _unwind(parent: dict, node: tuple) -> list[tuple[str, ...]]:
    ops = []
    while parent[node] is not None:
        node, op = parent[node]
        ops.append(op)
    return ops[::-1]


# ---------------------------------------------------------------------------------- extraction


def extract(
    graph: Mapping[str, Mapping[str, Sequence]],
    is_internal: Callable[[object], bool],
    straight_blocks: Sequence[tuple[RoadKey, RoadKey]],
    junction_radius_m: float = 25.0,
    straight_radius_m: float = 8.0,
) -> RoadGraph:
    """The road graph of a network.

    ``is_internal(lane)`` says whether a lane lies inside a junction; ``straight_blocks`` lists
    each straight-through location's two roads (one per direction).
    """
    roads = {(f, t): lanes for f, tos in graph.items() for t, lanes in tos.items() if lanes}
    internal = {k for k, lanes in roads.items() if is_internal(lanes[0])}
    groups = _components(internal)
    locations: list[Location] = []
    entry_of: dict[str, str] = {}
    turns: list[Turn] = []
    for i, group in enumerate(sorted(groups, key=lambda g: _centre(g, roads))):
        name = f"j{i + 1}"
        entries = {f for f, _ in group}
        kind = {4: "x", 3: "t"}.get(len(entries))
        if kind is None:
            raise ValidationError(f"a junction with {len(entries)} entries is neither an X nor a T")
        locations.append(Location(name, kind, _centre(group, roads), junction_radius_m))
        entry_of.update({f: name for f in entries})
        for k in sorted(group):
            lane = roads[k][0]
            turns.append(
                Turn(
                    name,
                    direction_of(lane.heading_theta_at(0.0)),
                    direction_of(lane.heading_theta_at(lane.length)),
                    k,
                )
            )
    straight_of: dict[RoadKey, str] = {}
    straight_roads: dict[tuple[str, str], RoadKey] = {}
    for i, (fwd, back) in enumerate(straight_blocks):
        name = f"s{i + 1}"
        pts = [roads[k][0].position(roads[k][0].length / 2, 0.0) for k in (fwd, back)]
        centre = (float(sum(p[0] for p in pts) / 2), float(sum(p[1] for p in pts) / 2))
        locations.append(Location(name, "i", centre, straight_radius_m))
        for k in (fwd, back):
            straight_of[k] = name
            straight_roads[(name, _dir_at_end(roads[k]))] = k
    approaches = {
        (entry_of[t], _dir_at_end(lanes)): (f, t)
        for (f, t), lanes in roads.items()
        if t in entry_of and (f, t) not in internal
    }
    streets = {k for k in roads if k not in internal}
    edges = []
    for turn in turns:
        e = _walk(turn.location, turn.dir_out, turn.road[1], roads, streets, entry_of, straight_of)
        if e is not None:
            edges.append(e)
    for (name, d), k in straight_roads.items():
        e = _walk(name, d, k[1], roads, streets, entry_of, straight_of, (k,))
        if e is not None:
            edges.append(e)
    return RoadGraph(
        tuple(locations), tuple(sorted(set(edges), key=_edge_key)), tuple(turns), approaches, straight_roads
    )


def _edge_key(e: Edge) -> tuple:
    return (e.src, e.leave, e.dst)


def _walk(src, leave, node, roads, streets, entry_of, straight_of, path=()) -> Edge | None:
    """Follow the street roads from ``node`` until a location; None at a dead end."""
    path = list(path)
    seen = set()
    while node not in seen:
        seen.add(node)
        if node in entry_of:
            if not path:
                return None
            return Edge(src, entry_of[node], leave, _dir_at_end(roads[path[-1]]), tuple(path))
        outs = [k for k in streets if k[0] == node]
        if not outs:
            return None
        k = sorted(outs)[0]
        path.append(k)
        if k in straight_of and straight_of[k] != src:
            return Edge(src, straight_of[k], leave, _dir_at_end(roads[k]), tuple(path))
        node = k[1]
    return None


def _dir_at_end(lanes: Sequence) -> str:
    lane = lanes[0]
    return direction_of(lane.heading_theta_at(lane.length))


def _components(keys: set[RoadKey]) -> list[set[RoadKey]]:
    parent: dict[str, str] = {}

    def find(n: str) -> str:
        while parent.setdefault(n, n) != n:
            n = parent[n]
        return n

    for f, t in keys:
        parent[find(f)] = find(t)
    groups: dict[str, set[RoadKey]] = {}
    for k in keys:
        groups.setdefault(find(k[0]), set()).add(k)
    return list(groups.values())


def _centre(group: Iterable[RoadKey], roads) -> tuple[float, float]:
    pts = []
    for k in group:
        lane = roads[k][0]
        pts += [lane.position(0.0, 0.0), lane.position(lane.length, 0.0)]
    return (
        round(float(sum(p[0] for p in pts) / len(pts)), 3),
        round(float(sum(p[1] for p in pts) / len(pts)), 3),
    )


# ---------------------------------------------------------------------------------- PDDL


LOCATION, DIRECTION = Type("location", OBJECT), Type("direction", OBJECT)
PREDICATES = {
    "at": Predicate("at", (LOCATION,)),
    "dir": Predicate("dir", (DIRECTION,)),
    "canturn": Predicate("canturn"),
    "connected": Predicate("connected", (LOCATION, LOCATION, DIRECTION)),
    "connecting": Predicate("connecting", (LOCATION, LOCATION, DIRECTION)),
    "cw": Predicate("cw", (DIRECTION, DIRECTION)),
    "ccw": Predicate("ccw", (DIRECTION, DIRECTION)),
    "validturn": Predicate("validturn", (LOCATION, DIRECTION, DIRECTION)),
    # detector-only predicates (lane keeping and obstacles); no operator names them
    "in_lane": Predicate("in_lane"),
    "aligned": Predicate("aligned"),
    "moving": Predicate("moving"),
    "blocked": Predicate("blocked"),
}
STATIC = ("connected", "connecting", "cw", "ccw", "validturn")


def _domain() -> Domain:
    p = PREDICATES
    fr, to = Variable("?from", LOCATION), Variable("?to", LOCATION)
    loc = Variable("?l", LOCATION)
    fd, td = Variable("?fd", DIRECTION), Variable("?td", DIRECTION)
    forward = LiftedOperator(
        "goforward",
        (fr, to, fd, td),
        Conjunction(
            frozenset(
                {
                    p["at"].lifted(fr),
                    p["dir"].lifted(fd),
                    p["connected"].lifted(fr, to, fd),
                    p["connecting"].lifted(fr, to, td),
                }
            )
        ),
        frozenset({p["at"].lifted(to), p["dir"].lifted(td), p["canturn"].lifted()}),
        frozenset({p["at"].lifted(fr), p["dir"].lifted(fd)}),
    )

    def turn(name: str, rel: str) -> LiftedOperator:
        pre = {
            p["at"].lifted(loc),
            p["canturn"].lifted(),
            p["dir"].lifted(fd),
            p[rel].lifted(fd, td),
            p["validturn"].lifted(loc, fd, td),
        }
        return LiftedOperator(
            name,
            (loc, fd, td),
            Conjunction(frozenset(pre)),
            frozenset({p["dir"].lifted(td)}),
            frozenset({p["dir"].lifted(fd), p["canturn"].lifted()}),
        )

    return Domain(
        "driving",
        (LOCATION, DIRECTION),
        tuple(PREDICATES.values()),
        (forward, turn("turnleft", "ccw"), turn("turnright", "cw")),
    )


DOMAIN = _domain()
OPERATORS = ("goforward", "turnleft", "turnright")


def objects(graph: RoadGraph) -> tuple[Object, ...]:
    return tuple(Object(x.name, LOCATION) for x in graph.locations) + tuple(
        Object(d, DIRECTION) for d in DIRECTIONS
    )


def static_facts(graph: RoadGraph) -> frozenset[Atom]:
    """connected / connecting / validturn from the map, cw / ccw from the compass."""
    p = PREDICATES
    L = {x.name: Object(x.name, LOCATION) for x in graph.locations}
    D = {d: Object(d, DIRECTION) for d in DIRECTIONS}
    facts = set()
    for e in graph.edges:
        facts.add(p["connected"](L[e.src], L[e.dst], D[e.leave]))
        facts.add(p["connecting"](L[e.src], L[e.dst], D[e.arrive]))
    for t in graph.turns:
        if t.side != "straight":
            facts.add(p["validturn"](L[t.location], D[t.dir_in], D[t.dir_out]))
    for d in DIRECTIONS:
        facts.add(p["cw"](D[d], D[cw(d)]))
        facts.add(p["ccw"](D[d], D[ccw(d)]))
    return frozenset(facts)


def make_task(graph: RoadGraph, start: str, start_dir: str, goal: str, name: str = "drive") -> Task:
    """Drive from ``start`` (arriving facing ``start_dir``) to ``goal``."""
    objs = objects(graph)
    by_name = {o.name: o for o in objs}
    p = PREDICATES
    init = static_facts(graph) | {p["at"](by_name[start]), p["dir"](by_name[start_dir]), p["canturn"]()}
    goal_conj = Conjunction(frozenset({p["at"](by_name[goal])}))
    return Task(DOMAIN, objs, State(frozenset(init)), goal_conj, name)
