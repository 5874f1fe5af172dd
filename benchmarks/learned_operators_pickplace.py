"""The §6.3 lifted operator learner on Pick&Place under Door and Light-off (issue 10).

PRM&ICM's own exploration did not reach the activate area in 3 000 steps. This feeds the learner
what the unified agent's stage 1 explores instead: each episode runs the scripted pick, then the
scripted move to one of the known areas (the activate area, the light switch, the drop bin, in
turn), then to the drop bin, and every environment step's grid state goes to the imagination of
*move*, as it does inside ``prm_icm``. Writes the learned domain as PDDL and prints the operators
whose effects change ``locked(door)`` or ``light_off``:

    python benchmarks/learned_operators_pickplace.py --novelty Door --out docs/results/learned_door.pddl
    python benchmarks/learned_operators_pickplace.py --novelty Lightoff --out docs/results/learned_lightoff.pddl
    python benchmarks/learned_operators_pickplace.py --novelty Lightoff --landmarks --out docs/results/learned_lightoff_landmarks.pddl

``--landmarks``: the imagination's landmark memory (``Imagination.landmarks``, the agents'
``imagination_landmarks``): the areas seen with the light on are remembered, and with it off the
gripper's distances to them come from its own pose.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

WATCHED = ("locked", "light_off")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--novelty", default="Door")
    p.add_argument("--episodes", type=int, default=6)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, required=True)
    p.add_argument(
        "--landmarks",
        action="store_true",
        help="the imagination remembers the areas it saw and, blinded, recalls the gripper's distances to them",
    )
    args = p.parse_args(argv)

    from surmount.agent import PlanningAgent
    from surmount.envs import family
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.envs.pickplace.world import PickPlaceWorld
    from surmount.errors import SurmountError
    from surmount.learning.imagination import imagination_for
    from surmount.novelties import apply_novelties
    from surmount.planning import make_planner

    fam = family("PickPlaceCan")
    world = PickPlaceWorld(seed=args.seed)
    try:
        apply_novelties(world, args.novelty, seed=args.seed)
    except SurmountError as e:
        print(f"learned_operators_pickplace: error: {e}", file=sys.stderr)
        return 2
    library = scripted_library()
    move = world.task.ground_operator("move", "pick", "drop", "gripper")
    im = imagination_for(fam, world, move, landmarks=args.landmarks)
    real_step = world.step

    def step(action):
        real_step(action)
        im.observe(im.sense(world.detector))

    world.step = step  # type: ignore[method-assign]
    detours = ("activate", "lightswitch", "drop")
    for e in range(args.episodes):
        world.reset(args.seed * 1000 + e)
        agent = PlanningAgent(world, library, make_planner())
        op, _ = agent.reach("move")
        if op is None:
            continue
        im.start(im.sense(world.detector))
        here = op.objects[0].name
        for to in (detours[e % len(detours)], "drop"):
            if to == here:
                continue
            leg = world.task.ground_operator("move", here, to, "gripper")
            executor = library.candidates("move", world.detect())[0]
            executor.execute(world, leg, world.expected_effects(leg))
            here = to
    text = im.domain_pddl()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    actions = [a for a in text.split("(:action ")[1:]]
    watched = [
        "(:action " + a.strip().rstrip(")").rstrip()
        for a in actions
        if any(f"(not ({w}" in a.split(":effect")[1] or f"({w}" in a.split(":effect")[1] for w in WATCHED)
    ]
    print(
        json.dumps(
            {
                "novelty": args.novelty,
                "transitions": len(im.history),
                "operators": len(im.learner.operators),
                "changing_" + "_or_".join(WATCHED): len(watched),
            }
        )
    )
    for a in watched:
        print(a + ")")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
