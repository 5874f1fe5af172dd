"""Driving (issue 12): pre-novelty success, each novelty's impasses and its oracle, the agent's
env steps/s against bare MetaDrive, and the six gallery scenes.

Parts (each a separate command; results merge into benchmarks/results/driving.json, and
docs/results/driving.md is rewritten from it after each):
    python benchmarks/bench_driving.py success [--episodes 50]
    python benchmarks/bench_driving.py novelties [--episodes 20] [--only Ice]
    python benchmarks/bench_driving.py rate [--rounds 2 --episodes 5]
    python benchmarks/bench_driving.py gallery

- success: the scripted planning agent over random start/goal pairs (seeds 1000, 1001, ...).
- novelties: per novelty (seed 0 of its draws), the pre-novelty agent's success, impasse rate and
  the operators of its first impasses, then the scripted oracle's success, on the same tasks
  (seeds 2000, ...; with an obstacle, tasks whose route passes it).
- rate, alternating rounds in one process: the agent (detector + monitor + planner + scripted
  executors) runs episodes and its actions are recorded; bare MetaDrive replays the same actions
  from the same starts with ``env.step`` and nothing on top, and then with its simulator step
  alone (``_step_simulator``, what the world's ``fast_step`` calls: ``env.step`` without its
  reward, termination and observation). The ratios are the medians of the per-round ratios.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks/results/driving.json"
GALLERY = ROOT / "docs/gallery/driving"
DOC = ROOT / "docs/results/driving.md"


def _merge(part: str, data: dict) -> dict:
    results = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    results[part] = data
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(results, indent=2) + "\n")
    return results


def part_success(world, args) -> dict:
    from surmount.envs.driving.executors import scripted_library
    from surmount.envs.driving.runs import run_episodes

    s = run_episodes(world, scripted_library(), args.episodes, seed=1000, label="pre-novelty")
    return s.to_json()


def part_novelties(world, args) -> dict:
    from surmount.envs.driving.executors import oracle_library, scripted_library
    from surmount.envs.driving.novelties import NOVELTY_ORDER, make_driving_novelties
    from surmount.envs.driving.runs import run_episodes

    previous = json.loads(RESULTS.read_text()).get("novelties", {}) if RESULTS.exists() else {}
    out = dict(previous)
    for spec in args.only or NOVELTY_ORDER:
        novelties = make_driving_novelties(spec, seed=0)
        for n in novelties:
            n.apply(world)
        pre = run_episodes(world, scripted_library(), args.episodes, seed=2000, label="pre-novelty agent")
        oracle = run_episodes(world, oracle_library(spec), args.episodes, seed=2000, label="oracle")
        out[spec] = {
            "pre_novelty": pre.to_json(),
            "oracle": oracle.to_json(),
            "local": novelties[0].local if len(novelties) == 1 else False,
        }
        print(
            spec, pre.success_rate, pre.impasse_rate, pre.impasse_operators(), oracle.success_rate, flush=True
        )
        for n in reversed(novelties):
            n.revert(world)
    return out


def part_rate(world, args) -> dict:
    from surmount.envs.driving.executors import scripted_library
    from surmount.envs.driving.runs import run_episodes
    from surmount.planning import make_planner

    rates: dict[str, list[float]] = {
        "agent_cold": [],
        "agent_warm": [],
        "agent_warm_env_step": [],
        "bare": [],
        "bare_simulator": [],
    }
    step = world.step
    planner = make_planner()
    for r in range(args.rounds):
        seeds = [3000 + r * args.episodes + i for i in range(args.episodes)]
        recorded: dict[int, list[np.ndarray]] = {}
        for kind in ("agent_cold", "agent_warm", "agent_warm_env_step"):
            t, n = 0.0, 0
            world.fast_step = kind != "agent_warm_env_step"  # the world stepping with env.step
            for seed in seeds:
                actions: list[np.ndarray] = []
                world.step = lambda a, _acts=actions: (_acts.append(np.asarray(a)), step(a))[1]  # noqa: B023
                s = run_episodes(world, scripted_library(), 1, seed=seed, planner=planner)
                world.step = step
                recorded[seed] = actions
                t, n = t + s.wall_s, n + s.steps
            rates[kind].append(n / t)
        world.fast_step = True
        t, n = 0.0, 0
        for seed in seeds:
            world.reset(seed)
            start = time.perf_counter()
            for a in recorded[seed]:
                world.env.step(a)
            t += time.perf_counter() - start
            n += len(recorded[seed])
        rates["bare"].append(n / t)
        t, n = 0.0, 0
        for seed in seeds:
            world.reset(seed)
            env = world.env
            start = time.perf_counter()
            for a in recorded[seed]:
                env._step_simulator(env._preprocess_actions(a))
            t += time.perf_counter() - start
            n += len(recorded[seed])
        rates["bare_simulator"].append(n / t)
        print(f"round {r}: " + ", ".join(f"{k} {v[-1]:.1f}/s" for k, v in rates.items()), flush=True)
    out: dict = {f"{k}_steps_per_s": [round(x, 1) for x in v] for k, v in rates.items()}
    for kind in ("agent_cold", "agent_warm", "agent_warm_env_step"):
        ratios = [a / b for a, b in zip(rates[kind], rates["bare"], strict=True)]
        out[f"ratio_{kind.removeprefix('agent_')}_median"] = round(statistics.median(ratios), 3)
        ratios = [a / b for a, b in zip(rates[kind], rates["bare_simulator"], strict=True)]
        out[f"ratio_{kind.removeprefix('agent_')}_simulator_median"] = round(statistics.median(ratios), 3)
    return {**out, "rounds": args.rounds, "episodes_per_round": args.episodes}


SCENES = ("pre-novelty", "Ice", "TireRain", "Obstacle", "Obstacle+Ice", "Obstacle+Mist")


def part_gallery(world, args) -> dict:
    from matplotlib import pyplot as plt

    from surmount.envs.driving.executors import scripted_library
    from surmount.envs.driving.novelties import make_driving_novelties
    from surmount.planning import make_planner

    GALLERY.mkdir(parents=True, exist_ok=True)
    files = {}
    for scene in SCENES:
        novelties = [] if scene == "pre-novelty" else make_driving_novelties(scene, seed=0)
        for n in novelties:
            n.apply(world)
        world.reset(2000)
        plan = make_planner().solve(world.task).plan
        library = scripted_library()
        # drive into the first operator a little, so the picture shows the car on its path
        executor = library.executors(plan[0].name)[0]
        executor.policy.reset(world, plan[0])
        for _ in range(15):
            action = executor.policy.act(world)
            if action is None:
                break
            world.step(action)
        title = f"{scene}: {world.start} ({world.start_dir}) -> {world.goal}, plan of {len(plan)} operators"
        name = scene.replace("+", "_").lower() + ".png"
        plt.imsave(GALLERY / name, world.render_top_down(title))
        files[scene] = f"docs/gallery/driving/{name}"
        for n in reversed(novelties):
            n.revert(world)
    return files


CHOICE = """## Simulator: MetaDrive 0.4.3 (measured against highway-env 1.12.1)

Measured on this project's 2-core machine while other jobs ran (load average about 5), CPython
3.11, state observations, no traffic, no rendering:

| | MetaDrive 0.4.3 | highway-env 1.12.1 |
|---|---|---|
| env steps/s, one car | 225/s (no lidar, the town below); 191/s with the 240-ray lidar (`MetaDriveEnv`, 0.1 s per step) | 15/s `intersection-v0` (no traffic, continuous action, 10 Hz); 1,086/s for a bare `BicycleVehicle` + `Road.step` loop with no env around it |
| friction through the dynamics | yes: Bullet ray-cast vehicle, per-wheel `frictionSlip` and radius (saturating tyre forces: the car slides and spins on ice) | partly: `BicycleVehicle.FRICTION_FRONT/REAR` are linear cornering stiffnesses (no grip limit, throttle and brakes unaffected) |
| a town to read a junction graph from | procedural block sequences (`S`, `X`, `T`, ...), `lane_num=2`; the road network is a node graph whose junction-internal lanes are typed | none: one intersection scene; a town would have to be typed by hand |
| offline start | needs an asset stub (2 files) written into the package by the set-up | pure Python |

Chosen: **MetaDrive**, on friction and on the road network; its rate (3-5 ms a step here) is
the simulator's own, and the agent costs about 20 % on top of it (below). The town is the block sequence
`SXSTSXSTSX` (map seed 0): 3 X junctions, 2 T junctions and 5 straight-through locations, two
lanes each way; the road graph is read from MetaDrive's road network
(`surmount.envs.driving.roadgraph.extract`). MetaDrive and highway-env cannot share a venv safely
(pygame vs pygame-ce both install the `pygame` module), so highway-env is not installed.
"""


def _pct(x: float) -> str:
    return f"{x:.2f}"


def render(results: dict) -> str:
    lines = ["# Driving (issue 12): the road-graph domain on MetaDrive", "", CHOICE]
    lines += ["## Pre-novelty and novelties", ""]
    lines += [
        "Scripted planning agent (pyperplan on the road-graph STRIPS domain, scripted pure-pursuit",
        "control executors), 1,000 steps an episode. Commands: `python benchmarks/bench_driving.py",
        "success` (50 random start/goal pairs) and `python benchmarks/bench_driving.py novelties`",
        "(20 tasks per novelty; with an obstacle, tasks whose route passes it). The oracle is the same",
        "controller with novelty-specific settings (slower and gentler on ice and in rain, a lane change",
        "around an obstacle its sensor sees); it shows each novelty solvable by control alone.",
        "",
        "| setting | pre-novelty agent success | impasse rate | operator of the first impasse | oracle success |",
        "|---|---|---|---|---|",
    ]
    if "success" in results:
        s = results["success"]
        lines.append(
            f"| none ({s['episodes']} random pairs) | {_pct(s['success_rate'])} | {_pct(s['impasse_rate'])} | {s['impasse_operators'] or '-'} | - |"
        )
    for spec, r in results.get("novelties", {}).items():
        pre, oracle = r["pre_novelty"], r["oracle"]
        ops = ", ".join(f"{k} ×{v}" for k, v in pre["impasse_operators"].items()) or "-"
        lines.append(
            f"| {spec} ({pre['episodes']} tasks) | {_pct(pre['success_rate'])} | {_pct(pre['impasse_rate'])} | {ops} | {_pct(oracle['success_rate'])} |"
        )
    if "rate" in results:
        r = results["rate"]
        lines += [
            "",
            "## Env steps/s: the agent ÷ bare MetaDrive",
            "",
            "`python benchmarks/bench_driving.py rate`: rounds in one process. Per round the agent drives",
            "new tasks (cold: each plan is new), then the same tasks again with its plan cache warm (a",
            "long run meets the town's 72 start/goal tasks again and again), then again with the world",
            "stepping through `MetaDriveEnv.step` (`fast_step=False`, the world before this change);",
            "bare MetaDrive replays the agent's recorded actions from the same starts through",
            "`MetaDriveEnv.step`, then through its simulator step alone (`_step_simulator`, what the world",
            "calls: `env.step` without the reward, termination, cost and observation it computes after",
            "the physics, none of which this domain reads).",
            "",
            "| | steps/s per round | ÷ bare `env.step` (median) | ÷ bare simulator step (median) |",
            "|---|---|---|---|",
            f"| agent, plans cold | {r['agent_cold_steps_per_s']} | {r['ratio_cold_median']} | {r.get('ratio_cold_simulator_median', '–')} |",
            f"| agent, plan cache warm | {r['agent_warm_steps_per_s']} | **{r['ratio_warm_median']}** | {r.get('ratio_warm_simulator_median', '–')} |",
            f"| agent, plan cache warm, world on `env.step` | {r.get('agent_warm_env_step_steps_per_s', '–')} | {r.get('ratio_warm_env_step_median', '–')} | – |",
            f"| bare MetaDrive, `env.step` | {r['bare_steps_per_s']} | 1 | – |",
            f"| bare MetaDrive, simulator step | {r.get('bare_simulator_steps_per_s', '–')} | – | 1 |",
            "",
            "Grounding is cached per map (`surmount.symbolic.grounding`: the static-consistent ground",
            "operators of a domain, its objects and static facts; it was 50 of the 60 ms of a plan on this",
            "10-location town), so a cold plan is a few ms of search. What the agent adds per step is the",
            "detector (its table's readings, the lane projection), the executor loop and the controller.",
            "Seeded resets teleport the car (1 ms); the Gymnasium ids use MetaDrive's own reset",
            "(`exact_reset`, 0.1 s) so that a seeded episode repeats exactly.",
        ]
    if "gallery" in results:
        lines += ["", "## Gallery", ""]
        for scene, path in results["gallery"].items():
            if not scene.startswith("_"):
                lines.append(f"![{scene}](../gallery/driving/{Path(path).name})")
    lines += [
        "",
        "## Novelty parameters (Q9 of §12 gave the starting values)",
        "",
        "- Ice: every wheel's friction × U(0.2, 0.3) (Bullet `frictionSlip`, nominal 0.9).",
        "- TireRain: a flooded road, friction × 0.28 on every wheel; one wheel (drawn) keeps 20 % of",
        "  that and loses 20 % of its radius; perceived pose noise σ 0.3 m, 0.04 rad.",
        "- Obstacle: a parked car (MetaDrive's static vehicle) in the outer lane, halfway along the",
        "  longest road of an eastbound edge drawn from the graph; tasks then pass it.",
        "- Mist (composed as Obstacle+Mist): the obstacle sensor sees U(8, 12) m instead of 50 m and",
        "  drops 30 % of its detections.",
        "",
        "Locality (the paper's given labels, §7.4): Obstacle local; Ice, TireRain, Mist global.",
        "",
        "Where Ice and TireRain break the agent: on the turn itself (every first impasse of the 15 broken",
        "tasks). Until a fix of this round the Ice of the two front wheels never reached Bullet (MetaDrive's",
        "held `BulletWheel`s of those wheels pointed at freed memory; `DrivingWorld.wheels()` reads them",
        "afresh): with the front wheels at full grip the turns held and the goforward after the turn",
        "failed instead. The oracle",
        "drives 8 m/s on straights and 3.5 m/s through turns with half the throttle gain; its failures",
        "are long routes that run out of the 1,000 steps at that pace.",
        "",
    ]
    return "\n".join(lines)


def write_doc(results: dict) -> None:
    DOC.parent.mkdir(parents=True, exist_ok=True)
    DOC.write_text(render(results))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("part", choices=("success", "novelties", "rate", "gallery", "doc"))
    ap.add_argument("--episodes", type=int, default=None)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=None)
    args = ap.parse_args()
    args.episodes = args.episodes or {"success": 50, "novelties": 20, "rate": 5}.get(args.part, 0)
    if args.part == "doc":
        write_doc(json.loads(RESULTS.read_text()))
        return
    from surmount.envs.driving.world import DrivingWorld

    world = DrivingWorld(seed=0)
    try:
        start = time.perf_counter()
        data = {
            "success": part_success,
            "novelties": part_novelties,
            "rate": part_rate,
            "gallery": part_gallery,
        }[args.part](world, args)
        if isinstance(data, dict) and args.part != "novelties":
            data = {**data, "_wall_s": round(time.perf_counter() - start, 1)}
        results = _merge(args.part, data)
        write_doc(results)
    finally:
        world.close()


if __name__ == "__main__":
    main()
