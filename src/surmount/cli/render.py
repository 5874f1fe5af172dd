"""``surmount render``: an offscreen image of a scene (CPU rendering through OSMesa)."""

from __future__ import annotations

import argparse
import os
from pathlib import Path


def add_parser(sub) -> None:
    p = sub.add_parser(
        "render",
        help="render a scene to a PNG",
        description="Render the scene offscreen on the CPU (MUJOCO_GL=osmesa; Debian's libosmesa6).",
    )
    p.add_argument("--env", default="PickPlaceCan", help="environment (default PickPlaceCan)")
    p.add_argument("--novelty", default=None, help="novelty name(s) joined with +")
    p.add_argument("--seed", type=int, default=0, help="scene seed (default 0)")
    p.add_argument(
        "--camera",
        default="agentview",
        help="robosuite camera: agentview (default), frontview, birdview, sideview",
    )
    p.add_argument(
        "--size",
        type=int,
        nargs=2,
        default=(640, 480),
        metavar=("W", "H"),
        help="image size (default 640 480)",
    )
    p.add_argument(
        "--steps",
        type=int,
        default=0,
        help="scripted agent steps to run before the picture (0: the reset scene)",
    )
    p.add_argument("--out", required=True, help="output PNG file")
    p.set_defaults(func=run)


CAMERAS = ("frontview", "agentview", "birdview", "sideview")


def run(args: argparse.Namespace) -> int:
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    from surmount.envs.families import family
    from surmount.errors import UnknownNameError, ValidationError

    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise ValidationError(f"--out must be a .png file, got {args.out!r}")
    if args.camera not in CAMERAS:
        raise UnknownNameError("camera", args.camera, CAMERAS)
    fam = family(args.env)
    if args.novelty:
        from surmount.novelties import parse_novelty_spec

        parse_novelty_spec(args.novelty)
    from surmount.config import from_dict

    cfg = from_dict(fam.config_cls, {"render": True, "camera": args.camera, "image_size": list(args.size)})
    world = fam.make_world(cfg)
    if args.novelty:
        from surmount.novelties import apply_novelties

        apply_novelties(world, args.novelty, seed=args.seed)
    world.reset(args.seed)
    if args.steps:
        _run_scripted(world, fam, args.steps)
    image = world.render()
    out.parent.mkdir(parents=True, exist_ok=True)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.imsave(out, image)
    print(
        f"wrote {out} ({image.shape[1]}x{image.shape[0]}, camera {args.camera}, novelty {args.novelty or 'none'})"
    )
    return 0


def _run_scripted(world, fam, steps: int) -> None:
    """Let the scripted agent act for up to ``steps`` steps (to show where the novelty stops it)."""
    from surmount.planning import make_planner

    library = fam.make_library()
    plan = make_planner().solve(world.task.with_init(world.detect().union(world.task.init.atoms)))
    for op in plan.plan:
        for x in library.candidates(op.name, world.detect()):
            x.max_steps = max(1, min(x.max_steps, steps - world.steps))
            if world.steps >= steps:
                return
            if x.execute(world, op, world.expected_effects(op)).succeeded:
                break
        else:
            return
