"""The fast Pick&Place step against robosuite's: equivalence, speed and the agents' success (issue 9).

Parts (each one a separate command; results merge into benchmarks/results/fast_step.json):
    python benchmarks/bench_fast_step.py equivalence --kind scripted|random [--episodes 20 --steps 200]
    python benchmarks/bench_fast_step.py speed [--rounds 5 --episodes 4]
    python benchmarks/bench_fast_step.py success --novelty none|Hole|Elevated|Obstacle|Door|Lightoff [--episodes 20]

- equivalence: a robosuite world and a fast world in lockstep, the same actions: the scripted
  planning agent's (it reads the robosuite world) and uniform random ones; per step the eef and can
  deviations and whether ``detect()`` agrees.
- speed, alternating rounds in one process: robosuite's ``env.step`` and the fast step (its default
  bit-exact kernel, and the Cholesky kernel) replaying the same recorded scripted actions on the
  same scene; the planning agent (detector + monitor +
  planner + scripted executors) on each step; raw ``mj_step`` replaying the agent's recorded
  per-substep controls (the same trajectory, physics only). Ratios are medians of per-round ratios.
- success: the scripted planning agent and the oracle with ``step=fast``, per novelty.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
RESULTS = ROOT / "benchmarks/results/fast_step.json"


def _worlds(seed: int = 0):
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld

    # robosuite's step named: the default is the fast step (it was not named, and from the day
    # the fast step became the default until this fix the reference was the fast step too)
    reference = PickPlaceWorld(PickPlaceConfig(step="robosuite"), seed=seed)
    fast = PickPlaceWorld(PickPlaceConfig(step="fast"), seed=seed)
    assert reference._fast_step is None and fast._fast_step is not None
    return reference, fast


def _agent(world):
    from surmount.agent import PlanningAgent
    from surmount.envs.pickplace.executors import scripted_library
    from surmount.planning import make_planner

    return PlanningAgent(world, scripted_library(), make_planner())


# ---------------------------------------------------------------------------------- equivalence


def rate_entries(world) -> np.ndarray:
    """Mask of ``observation()``'s velocity and acceleration entries (joint_vel, joint_acc, gripper_qvel).

    They follow the positions' drift at contacts with gains of ~10^3 per metre (the Robotiq
    linkage chatters), so they are compared apart from the positions.
    """
    sizes = [
        (name, int(np.size(world._obs[name])))
        for name, o in world.env._observables.items()
        if o.is_enabled() and o.is_active() and o.modality == "robot0_proprio"
    ]
    mask = np.zeros(world.observation().shape, bool)
    i = 0
    for name, n in sizes:
        mask[i : i + n] = name.endswith(("joint_vel", "joint_acc", "gripper_qvel"))
        i += n
    return mask


class Lockstep:
    """Wraps the reference world's ``step`` so that the fast world takes every action too."""

    def __init__(self, reference, fast, max_steps: int):
        self.reference, self.fast, self.max_steps = reference, fast, max_steps
        self._step = reference.step
        self.rows: list[dict] = []

    def __call__(self, action) -> None:
        self._step(action)
        if len(self.rows) < self.max_steps:
            self.fast.step(action)
            self.rows.append(_compare(self.reference, self.fast))


def _compare(a, b) -> dict:
    ca = a.env.sim.data.body_xpos[a.detector.object_body]
    cb = b.env.sim.data.body_xpos[b.detector.object_body]
    oa, ob = a.observation(), b.observation()
    rates = rate_entries(a)
    sa, sb = a.detect(), b.detect()
    return {
        "eef_m": float(np.linalg.norm(a.env.eef_pos - b.env.eef_pos)),
        "can_m": float(np.linalg.norm(ca - cb)),
        "obs_positions": float(np.abs(oa[~rates] - ob[~rates]).max()),
        "obs_rates": float(np.abs(oa[rates] - ob[rates]).max()),
        "same_state": sa == sb,
        "diff": sorted(set(sa.literals()) ^ set(sb.literals())),
    }


def _episode_summary(kind: str, seed: int, rows: list[dict], extra: dict | None = None) -> dict:
    mismatch = [i for i, r in enumerate(rows) if not r["same_state"]]
    return {
        "kind": kind,
        "seed": seed,
        "steps": len(rows),
        "max_eef_dev_m": max(r["eef_m"] for r in rows),
        "max_can_dev_m": max(r["can_m"] for r in rows),
        "max_obs_dev_positions": max(r["obs_positions"] for r in rows),
        "max_obs_dev_rates": max(r["obs_rates"] for r in rows),
        "state_mismatch_steps": len(mismatch),
        "first_mismatch": None
        if not mismatch
        else {"step": mismatch[0] + 1, "diff": rows[mismatch[0]]["diff"]},
        **(extra or {}),
    }


def equivalence(kind: str, episodes: int, steps: int, seed: int) -> dict:
    reference, fast = _worlds(seed)
    agent = _agent(reference)
    out = []
    for ep in range(episodes if kind == "scripted" else 0):
        lock = Lockstep(reference, fast, steps)
        reference.step = lock  # type: ignore[method-assign]
        fast.reset(seed + ep)  # the agent resets the reference with the same seed
        res = agent.run_episode(ep, seed=seed + ep)
        reference.step = lock._step  # type: ignore[method-assign]
        out.append(_episode_summary("scripted", seed + ep, lock.rows, {"agent_success": res.success}))
        print(json.dumps(out[-1]), flush=True)
    rng = np.random.default_rng(seed)
    for ep in range(episodes if kind == "random" else 0):
        reference.reset(10_000 + seed + ep)
        fast.reset(10_000 + seed + ep)
        rows = []
        for _ in range(steps):
            action = rng.uniform(-1.0, 1.0, 4)
            reference.step(action)
            fast.step(action)
            rows.append(_compare(reference, fast))
        out.append(_episode_summary("random", 10_000 + seed + ep, rows))
        print(json.dumps(out[-1]), flush=True)
    eps = out
    return {
        "summary": {
            "episodes": len(eps),
            "steps_compared": sum(e["steps"] for e in eps),
            "max_eef_dev_m": max(e["max_eef_dev_m"] for e in eps),
            "max_can_dev_m": max(e["max_can_dev_m"] for e in eps),
            "max_obs_dev_positions": max(e["max_obs_dev_positions"] for e in eps),
            "max_obs_dev_rates": max(e["max_obs_dev_rates"] for e in eps),
            "episodes_within_1mm": sum(max(e["max_eef_dev_m"], e["max_can_dev_m"]) <= 1e-3 for e in eps),
            "state_mismatch_steps": sum(e["state_mismatch_steps"] for e in eps),
        },
        "episodes": out,
        "steps_per_episode": steps,
    }


# ---------------------------------------------------------------------------------- speed


def _record_ctrl(world, run):
    """Run ``run()`` with every substep's ``data.ctrl`` recorded (mj_step2 wrapped)."""
    import mujoco

    rec: list[np.ndarray] = []
    original = mujoco.mj_step2

    def step2(m, d):
        rec.append(np.array(d.ctrl))
        original(m, d)

    mujoco.mj_step2 = step2
    try:
        run()
    finally:
        mujoco.mj_step2 = original
    return rec


def _timed(fn) -> float:
    t = time.perf_counter()
    fn()
    return time.perf_counter() - t


def speed(rounds: int, episodes: int, seed: int) -> dict:
    import mujoco

    reference, fast = _worlds(seed)
    agents = {"robosuite": _agent(reference), "fast": _agent(fast)}
    seeds = [seed + 100 + i for i in range(episodes)]
    # the robosuite agent's actions, per episode, for the env-only replays
    actions: list[list[np.ndarray]] = []
    rec_step = reference.step
    reference.step = lambda a: (actions[-1].append(np.asarray(a, float)), rec_step(a))  # type: ignore[method-assign]
    for s in seeds:
        actions.append([])
        agents["robosuite"].run_episode(0, seed=s)
    reference.step = rec_step  # type: ignore[method-assign]
    # the fast agent's per-substep controls, per episode, for the physics-only replay
    ctrl = [_record_ctrl(fast, lambda s=s: agents["fast"].run_episode(0, seed=s)) for s in seeds]
    n_replay = sum(len(a) for a in actions)

    from surmount.envs.pickplace.fast_step import FastOSCStep

    cholesky_world = _worlds(seed)[0]
    cholesky = FastOSCStep(cholesky_world.env, kernel="cholesky")

    def replay(world, step=None) -> float:
        step = step or world.step
        t = 0.0
        for s, acts in zip(seeds, actions, strict=True):
            world.reset(s)
            t0 = time.perf_counter()
            for a in acts:
                step(a)
            t += time.perf_counter() - t0
        return n_replay / t

    def agent_rate(name: str) -> tuple[float, int]:
        t0 = time.perf_counter()
        steps = sum(agents[name].run_episode(0, seed=s).steps for s in seeds)
        return steps / (time.perf_counter() - t0), steps

    def physics() -> tuple[float, int]:
        t, n = 0.0, 0
        for s, rec in zip(seeds, ctrl, strict=True):
            fast.reset(s)
            m, d = fast.env.sim.model._model, fast.env.sim.data._data
            t0 = time.perf_counter()
            for c in rec:
                d.ctrl[:] = c
                mujoco.mj_step(m, d)
            t += time.perf_counter() - t0
            n += len(rec)
        substeps = int(fast.env.control_timestep / fast.env.model_timestep)
        return n / substeps / t, n // substeps

    rows = []
    for _ in range(rounds):
        row = {
            "robosuite_env": replay(reference),
            "fast_env": replay(fast),
            "fast_cholesky_env": replay(cholesky_world, cholesky.step),
        }
        row["agent_fast"], fast_steps = agent_rate("fast")
        row["physics"], physics_steps = physics()
        row["agent_robosuite"], robosuite_steps = agent_rate("robosuite")
        rows.append(row)
        print(json.dumps({k: round(v, 1) for k, v in row.items()}), flush=True)

    def med(f) -> float:
        return round(statistics.median(f(r) for r in rows), 3)

    return {
        "rounds": rows,
        "episodes_per_round": episodes,
        "env_steps_replayed": n_replay,
        "agent_steps": {"fast": fast_steps, "robosuite": robosuite_steps, "physics": physics_steps},
        "median_steps_per_s": {k: round(statistics.median(r[k] for r in rows), 1) for k in rows[0]},
        "fast_env_over_robosuite_env": med(lambda r: r["fast_env"] / r["robosuite_env"]),
        "fast_cholesky_env_over_robosuite_env": med(lambda r: r["fast_cholesky_env"] / r["robosuite_env"]),
        "agent_fast_over_physics": med(lambda r: r["agent_fast"] / r["physics"]),
        "fast_env_over_physics": med(lambda r: r["fast_env"] / r["physics"]),
        "agent_fast_over_agent_robosuite": med(lambda r: r["agent_fast"] / r["agent_robosuite"]),
        "agent_robosuite_over_physics": med(lambda r: r["agent_robosuite"] / r["physics"]),
    }


# ---------------------------------------------------------------------------------- success


def success(novelty: str, episodes: int, seed: int) -> dict:
    from benchmarks.oracles import run_oracle_episode
    from surmount.envs.pickplace.world import PickPlaceConfig, PickPlaceWorld
    from surmount.novelties import apply_novelties

    world = PickPlaceWorld(PickPlaceConfig(step="fast"), seed=seed)
    novelties = apply_novelties(world, novelty, seed=seed) if novelty != "none" else []
    agent = _agent(world)
    t = time.perf_counter()
    results = [agent.run_episode(ep, seed=seed + ep) for ep in range(episodes)]
    agent_s = time.perf_counter() - t
    t = time.perf_counter()
    oracle = [
        run_oracle_episode(world, [n.name for n in novelties], seed=seed + ep) for ep in range(episodes)
    ]
    oracle_s = time.perf_counter() - t
    steps = sum(r.steps for r in results)
    return {
        "novelty": novelty,
        "episodes": episodes,
        "seed": seed,
        "agent_success_rate": sum(r.success for r in results) / episodes,
        "agent_successes": [bool(r.success) for r in results],
        "move_impasse_rate": sum(any(i.operator.name == "move" for i in r.impasses) for r in results)
        / episodes,
        "oracle_success_rate": sum(oracle) / episodes,
        "oracle_successes": [bool(o) for o in oracle],
        "agent_steps": steps,
        "agent_steps_per_s": round(steps / agent_s, 1),
        "agent_wall_s": round(agent_s, 1),
        "oracle_wall_s": round(oracle_s, 1),
    }


# ---------------------------------------------------------------------------------- main


def _merge(key: str, value) -> None:
    data = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    if "/" in key:
        part, sub = key.split("/", 1)
        data.setdefault(part, {})[sub] = value
    else:
        data[key] = value
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(data, indent=2) + "\n")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("part", choices=["equivalence", "speed", "success"])
    ap.add_argument("--episodes", type=int, default=None)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--novelty", default="none")
    ap.add_argument("--kind", choices=["scripted", "random"], default="scripted")
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)
    t = time.perf_counter()
    if args.part == "equivalence":
        res = equivalence(args.kind, args.episodes or 20, args.steps, args.seed)
        key = f"equivalence/{args.kind}"
    elif args.part == "speed":
        res = speed(args.rounds, args.episodes or 4, args.seed)
        key = "speed"
    else:
        res = success(args.novelty, args.episodes or 20, args.seed)
        key = f"success/{args.novelty}"
    res["wall_s"] = round(time.perf_counter() - t, 1)
    res["command"] = "python benchmarks/bench_fast_step.py " + " ".join(sys.argv[1:])
    _merge(key, res)
    print(json.dumps(res.get("summary", {k: v for k, v in res.items() if k not in ("rounds", "episodes")})))


if __name__ == "__main__":
    main()
