"""What a finished (or stopped) HyGOAL run trained on, per goal: measurements from its checkpoint.

Issue 14 asks why HyGOAL does not learn Door. This loads ``RUN/checkpoints/latest`` (model, replay
buffer, goal set) the way a resume does, and reports:

- the goal set, each goal as the literals it names;
- from the replay buffer, in windows of ``--window`` steps: the share of episodes whose desired
  goal is each goal of the set, and how often such an episode reached its own goal, reached β, or
  passed through each other goal of the set;
- per window, the distinct symbolic states an episode passes through, and the share of episodes
  in which each predicate changes from its value at the episode's start;
- the policy's own success (deterministic, ``--episodes`` operator-MDP episodes from the run's
  start) with each goal of the set as the desired goal, and the critic's Q at the start state for
  each goal.

    python benchmarks/diag_hygoal_run.py results/hygoal_door/hygoal__Door__seed0 \
        --out benchmarks/results/diag_hygoal_run_door_s0.json
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", type=Path, help="a HyGOAL run directory with checkpoints/latest")
    p.add_argument("--window", type=int, default=10_000, help="buffer window, in steps")
    p.add_argument("--episodes", type=int, default=10, help="policy episodes per goal")
    p.add_argument("--out", type=Path, default=None, help="write the report as JSON here")
    args = p.parse_args(argv)

    import torch
    from diag_hygoal import adaptation_agent, write_report

    from surmount.config import from_dict, load_yaml
    from surmount.experiments.harness import AdaptConfig

    torch.set_num_threads(1)
    ckpt = args.run / "checkpoints" / "latest"
    if not (ckpt / "goal_set.json").is_file():
        print(
            f"diag_hygoal_run: error: {ckpt} has no goal_set.json (not a HyGOAL checkpoint)", file=sys.stderr
        )
        return 2
    cfg = from_dict(AdaptConfig, load_yaml(args.run / "config.yaml"))
    agent = adaptation_agent(cfg, "diag_hygoal_run")
    if agent is None:
        return 1
    agent.load(ckpt)
    report = {"run": str(args.run), "steps_in_buffer": int(agent.model.replay_buffer.size())}
    report.update(measure_buffer(agent, args.window))
    report.update(measure_policy(agent, args.episodes))
    write_report(report, args.out)
    agent.close()
    return 0


def _goals(agent) -> tuple[list[np.ndarray], list[list[str]]]:
    core = agent.core
    goals = list(agent.goal_set.goals)
    return goals, [core.encoding.describe(g) for g in goals]


def _episodes(buf) -> list[tuple[int, int]]:
    """(start, length) of every complete episode in the buffer, in the order they were stored."""
    n = buf.buffer_size if buf.full else buf.pos
    starts = buf.ep_start[:n, 0]
    lengths = buf.ep_length[:n, 0]
    order = np.unique(starts)
    if buf.full:  # the oldest episode starts after the write position
        order = np.concatenate([order[order >= buf.pos], order[order < buf.pos]])
    return [(int(s), int(lengths[s])) for s in order if lengths[s] > 0]


def measure_buffer(agent, window: int) -> dict:
    core, buf = agent.core, agent.model.replay_buffer
    goals, described = _goals(agent)
    beta = goals[0]
    obs = buf.observations
    rows: list[dict] = []
    steps = 0
    per: dict[int, dict[str, list]] = {}
    for start, length in _episodes(buf):
        idx = (start + np.arange(length)) % buf.buffer_size
        desired = obs["desired_goal"][idx[0], 0]
        achieved = buf.next_observations["achieved_goal"][idx, 0]
        k = next((i for i, g in enumerate(goals) if np.array_equal(g, desired)), -1)
        reached = [bool(core.goal_success(achieved, np.broadcast_to(g, achieved.shape)).any()) for g in goals]
        w = steps // window
        per.setdefault(w, {"desired": [], "own": [], "beta": [], "visits": [], "states": [], "changed": []})
        d = per[w]
        d["desired"].append(k)
        d["own"].append(reached[k] if k >= 0 else False)
        d["beta"].append(reached[0])
        d["visits"].append(reached)
        truth = core.encoding.truth(achieved[:, : core.encoding.n])
        d["states"].append(len({t.tobytes() for t in truth}))
        d["changed"].append((truth != truth[0]).any(axis=0))
        steps += length
    for w in sorted(per):
        d = per[w]
        desired = np.array(d["desired"])
        visits = np.array(d["visits"])
        row: dict = {"steps_from": w * window, "episodes": len(desired)}
        for i in range(len(goals)):
            m = desired == i
            row[f"goal{i}"] = {
                "episodes_share": round(float(m.mean()), 3),
                "reached_own_goal": round(float(np.array(d["own"])[m].mean()), 3) if m.any() else None,
                "reached_beta": round(float(np.array(d["beta"])[m].mean()), 3) if m.any() else None,
            }
        row["visited_each_goal"] = [round(float(v), 3) for v in visits.mean(axis=0)]
        row["distinct_symbolic_states_per_episode"] = round(float(np.mean(d["states"])), 2)
        changed = np.array(d["changed"]).mean(axis=0)
        row["predicate_changed_share"] = {
            k: round(float(c), 3) for k, c in zip(core.encoding.keys, changed, strict=True) if c > 0
        }
        rows.append(row)
    return {
        "goals": described,
        "beta_is_goal0": bool(np.array_equal(beta, core.default_goal())),
        "windows": rows,
    }


def measure_policy(agent, episodes: int) -> dict:
    import torch

    core, model = agent.core, agent.model
    goals, _ = _goals(agent)
    saved = list(goals)
    out = []
    for i, g in enumerate(goals):
        core.set_goals([g])
        own = beta = 0
        lengths = []
        q0 = None
        for e in range(episodes):
            o, _ = core.reset(seed=10_000 + e)
            if e == 0:
                with torch.no_grad():
                    ot = {k: torch.as_tensor(np.asarray(v, dtype=np.float32))[None] for k, v in o.items()}
                    q0 = float(torch.min(*model.critic(ot, model.actor(ot, deterministic=True))).item())
            got_own = got_beta = False
            length = 0
            for _ in range(core.max_episode_steps):
                length += 1
                a, _ = model.predict(o, deterministic=True)
                o, _, term, trunc, _ = core.step(a)
                ach = o["achieved_goal"]
                got_own |= bool(core.goal_success(ach, g))
                got_beta |= bool(core.goal_success(ach, goals[0]))
                if term or trunc:
                    break
            own += got_own
            beta += got_beta
            lengths.append(length)
        out.append(
            {
                "goal": i,
                "success_on_own_goal": own / episodes,
                "reached_beta": beta / episodes,
                "mean_length": float(np.mean(lengths)),
                "q_start": round(q0, 1) if q0 is not None else None,
            }
        )
    core.set_goals(saved)
    return {"policy": out, "episodes_per_goal": episodes}


if __name__ == "__main__":
    sys.exit(main())
