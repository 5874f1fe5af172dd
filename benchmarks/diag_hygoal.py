"""What HyGOAL's replay buffer trains on (issue 14): measurements, not guesses.

Trains a goal-conditioned agent (``hygoal`` or ``her``) for ``--steps`` on a novelty's operator MDP,
the way ``surmount adapt`` does, then reports from its replay buffer and critic:

- the goal set (size, and how often β was the episode's desired goal);
- relabelled (HER) transitions: the share rewarded as successes, and the share of those that SB3
  stores as *not* terminal (the critic bootstraps past a reached goal);
- real transitions: the same two shares;
- the critic's Q at the operator's start state for β, and at states where a relabelled goal is
  reached, against the largest return a success can bring (r_success, once).

    python benchmarks/diag_hygoal.py --novelty Door --agent hygoal --steps 5000 \
        --set net_arch=[256,256] --set learning_starts=1000 --set buffer_size=200000
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--env", default="PickPlaceCan")
    p.add_argument("--novelty", default="Door")
    p.add_argument("--agent", default="hygoal")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--steps", type=int, default=5000)
    p.add_argument("--samples", type=int, default=4096)
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    p.add_argument("--plugin", action="append", default=[])
    p.add_argument("--out", type=Path, default=None, help="write the report as JSON here")
    args = p.parse_args(argv)

    import torch

    from surmount.cli.settings import set_overrides as _overrides
    from surmount.errors import SurmountError
    from surmount.plugins import load_plugins

    torch.set_num_threads(1)
    try:
        load_plugins(args.plugin)
        cfg = _config(args, _overrides(args.set))
    except SurmountError as e:
        print(f"diag_hygoal: error: {e}", file=sys.stderr)
        return 2
    agent = adaptation_agent(cfg, "diag_hygoal")
    if agent is None:
        return 1

    desired_is_beta: list[bool] = []
    core = agent.core
    original_reset = core.reset

    def counting_reset(**kw):
        obs = original_reset(**kw)
        beta = core.default_goal() if core._op is not None else None
        if beta is not None and core._desired is not None:
            desired_is_beta.append(bool(np.array_equal(core._desired, beta)))
        return obs

    core.reset = counting_reset  # type: ignore[method-assign]
    t = time.perf_counter()
    agent.learn(args.steps)
    wall = time.perf_counter() - t
    report = measure(agent, args.samples, desired_is_beta)
    report.update(
        her_dones=getattr(agent.config, "her_dones", None),
        agent=args.agent,
        novelty=args.novelty,
        seed=args.seed,
        steps=agent.steps,
        wall_s=round(wall, 1),
    )
    write_report(report, args.out)
    agent.close()
    return 0


def write_report(report: dict, out: Path | None) -> None:
    """Print ``report`` as JSON, and write it to ``out`` when given."""
    text = json.dumps(report, indent=2)
    print(text)
    if out is not None:
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(text + "\n")


def adaptation_agent(cfg, prog: str):
    """The adaptation agent ``surmount adapt`` would train for ``cfg`` (set up, in a scratch run
    directory), or None when the novelty gives no impasse."""
    from surmount.experiments.evaluator import Evaluator
    from surmount.experiments.harness import _Adaptation, meet_novelty
    from surmount.experiments.rundir import RunDir

    run = RunDir(Path(tempfile.mkdtemp(prefix=f"{prog}_")))
    run.open(cfg)
    ad = _Adaptation(cfg, run, progress=False)
    ad.evaluator = Evaluator(cfg.evaluation_spec())
    impasse = meet_novelty(ad.evaluator, ad.events, cfg.novelty, cfg.seed)
    if impasse is None:
        print(f"{prog}: no impasse", file=sys.stderr)
        return None
    return ad._make_agent(impasse)


def _config(args, params: dict):
    from surmount.experiments.harness import AdaptConfig

    cfg = AdaptConfig(
        env=args.env,
        novelty=args.novelty,
        agent=args.agent,
        seed=args.seed,
        max_steps=args.steps,
        eval_every=args.steps,
        eval_episodes=1,
        agent_params=params,
    )
    cfg.validate()
    return cfg


def measure(agent, n: int, desired_is_beta: list[bool]) -> dict:
    import torch

    model, core = agent.model, agent.core
    buf = model.replay_buffer
    configured = agent.config.reward_success
    r_success = float(core.family.rewards.success if configured is None else configured)
    rng = np.random.default_rng(0)
    valid = np.flatnonzero(buf.ep_length[: buf.size() if not buf.full else buf.buffer_size, 0] > 0)
    idx = rng.choice(valid, size=min(n, len(valid)), replace=True)
    env_idx = np.zeros_like(idx)
    real = buf._get_real_samples(idx, env_idx)
    virtual = buf._get_virtual_samples(idx, env_idx)

    def shares(s) -> dict:
        r = s.rewards.numpy().ravel()
        d = s.dones.numpy().ravel()
        ok = r >= r_success - 1.0
        return {
            "rewarded_share": round(float(ok.mean()), 4),
            "rewarded_not_terminal_share": round(float((ok & (d == 0)).sum() / max(1, ok.sum())), 4),
        }

    with torch.no_grad():
        obs = {k: v for k, v in virtual.observations.items()}
        q_virtual = torch.min(*model.critic(obs, model.actor(obs, deterministic=True))).numpy().ravel()
        r = virtual.rewards.numpy().ravel()
        reached = r >= r_success - 1.0
        core.reset(seed=123)
        o = core.observation()
        o["desired_goal"] = core.default_goal()
        ot = {k: torch.as_tensor(np.asarray(v, dtype=np.float32))[None] for k, v in o.items()}
        q_beta = float(torch.min(*model.critic(ot, model.actor(ot, deterministic=True))).item())
    goal_set = getattr(agent, "goal_set", None)
    return {
        "r_success": r_success,
        "gamma": model.gamma,
        "goal_set_size": len(goal_set.goals) if goal_set is not None else None,
        "episodes": len(desired_is_beta),
        "episodes_desired_beta_share": round(float(np.mean(desired_is_beta)), 4) if desired_is_beta else None,
        "real": shares(real),
        "relabelled": shares(virtual),
        "q_start_beta": round(q_beta, 1),
        "q_relabelled_reached_mean": round(float(q_virtual[reached].mean()), 1) if reached.any() else None,
        "q_relabelled_other_mean": round(float(q_virtual[~reached].mean()), 1) if (~reached).any() else None,
        "q_relabelled_max": round(float(q_virtual.max()), 1),
    }


if __name__ == "__main__":
    sys.exit(main())
