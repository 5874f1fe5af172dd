"""``surmount render``: an offscreen image of a scene (CPU rendering through OSMesa)."""

from __future__ import annotations

import argparse
import os

from surmount.agent import PlanningAgent
from surmount.cli.family_options import add_family_options, world_overrides
from surmount.envs import DEFAULT_FAMILY
from surmount.envs.family import family
from surmount.errors import ValidationError
from surmount.io import atomic_output, check_output_file
from surmount.novelties import NoveltySpec, apply_novelties
from surmount.planning import make_planner
from surmount.world import StepBudget


def add_parser(sub) -> None:
    p = sub.add_parser(
        "render",
        help="render a scene to a PNG",
        description="Render the scene offscreen on the CPU (MUJOCO_GL=osmesa; Debian's libosmesa6).",
    )
    p.add_argument("--env", default=DEFAULT_FAMILY, help=f"environment (default {DEFAULT_FAMILY})")
    p.add_argument("--novelty", default=None, help="novelty name(s) joined with +")
    p.add_argument("--seed", type=int, default=0, help="scene seed (default 0)")
    add_family_options(p)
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


def run(args: argparse.Namespace) -> int:
    os.environ.setdefault("MUJOCO_GL", "osmesa")  # before the family's simulator is imported
    width, height = args.size
    if width < 1 or height < 1:
        raise ValidationError(f"--size takes a width and a height of at least 1 pixel, got {width} {height}")
    out = check_output_file(args.out, suffix=".png")  # before the scene is built and rendered
    fam = family(args.env)
    # '' is refused, not read as no novelty
    novelty = NoveltySpec.parse(args.novelty, fam.name) if args.novelty is not None else NoveltySpec()
    settings = {**fam.image_settings(args.size), **world_overrides(args, fam.name)}
    world = fam.world(settings)
    apply_novelties(world, novelty, seed=args.seed)
    _act(world, fam, args.seed, args.steps)
    image = world.render()
    import matplotlib  # lazy: matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: matplotlib

    with atomic_output(out) as tmp:
        plt.imsave(tmp, image)
    shown = ", ".join(f"{k} {v}" for k, v in world_overrides(args, fam.name).items())
    print(
        f"wrote {out} ({image.shape[1]}x{image.shape[0]}{', ' + shown if shown else ''}, novelty {novelty or 'none'})"
    )
    return 0


def _act(world, fam, seed: int, steps: int) -> None:
    """Reset (seeded) and let the scripted agent act for up to ``steps`` steps, to show where the
    novelty stops it: the agent's own loop, on a world whose episode ends after ``steps``."""
    if steps <= 0:
        world.reset(seed)
        return
    PlanningAgent(StepBudget(world, steps), fam.make_library(), make_planner()).run_episode(0, seed=seed)
