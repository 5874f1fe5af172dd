"""Which learner makes the residual (stage 3 of ``unified``) fastest: SAC, LayerNorm networks at
two updates per step (issue 11, stage 3). CrossQ and the plan reward machine were measured too and
are deleted (commit 90df918 reruns them), and so is RLPD's prior sampling (7ea49c1;
``docs/notes/2026-12-24-deleted-switches.md``).

Runs the ``residual`` agent (base: the nominal move) on PointRooms' Mirror, where no plan and no
via-point helps and only a new control does, once per variant and seed, as ``surmount adapt`` does,
into ``OUT/VARIANT/residual__Mirror__seedS`` (re-running resumes or skips), then prints T_adapt per
variant (mean ± 95% CI over seeds; a run that does not converge counts as the cap):

    PYTHONPATH=. python benchmarks/bench_residual_learners.py --out results/residual_learners
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

BASE = {
    "net_arch": [64, 64],
    "buffer_size": 20000,
    "batch_size": 64,
    "max_episode_steps": 15,
    "reward_success": 0.0,
}
"""The settings of the residual in tests/learning/test_residual.py (the unified agent's Mirror run)."""

FIRST = {"layer_norm": False, "gradient_steps": 1}
"""The residual's first version: SAC, one update per step."""
VARIANTS: dict[str, dict] = {
    "sac": FIRST,
    "sac_layernorm_utd2": {"layer_norm": True, "gradient_steps": 2},
}
"""Each variant names every setting it measures, so that a rerun does not depend on the
defaults (the residual's default became ``sac_layernorm_utd2`` after this measurement). RLPD's
prior data (``sac_prior``, ``rlpd``) were measured without a gain and deleted; they run at 7ea49c1."""


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", type=Path, default=Path("results/residual_learners"))
    p.add_argument("--seeds", default="0,1,2")
    p.add_argument("--variants", default=",".join(VARIANTS))
    p.add_argument("--max-steps", type=int, default=6000)
    args = p.parse_args(argv)

    from tests.families.pointrooms import register

    register()
    from surmount.experiments.harness import AdaptConfig, run_adaptation
    from surmount.experiments.results import load_runs, mean_ci
    from surmount.experiments.rundir import status

    names = args.variants.split(",")
    unknown = set(names) - set(VARIANTS)
    if unknown:
        p.error(f"unknown variant(s) {sorted(unknown)}; known: {', '.join(VARIANTS)}")
    for name in names:
        for seed in (int(s) for s in args.seeds.split(",")):
            out = args.out / name / f"residual__Mirror__seed{seed}"
            if status(out) == "finished":
                continue
            cfg = AdaptConfig(
                env="PointRooms",
                novelty="Mirror",
                agent="residual",
                seed=seed,
                max_steps=args.max_steps,
                eval_every=250,
                eval_episodes=10,
                threshold=0.9,
                agent_params={**BASE, **VARIANTS[name]},
            )
            s = run_adaptation(cfg, out, progress=False)
            print(
                f"{name} seed {seed}: T_adapt {s['T_adapt']} converged {s['converged']} wall {s['wall_s']} s"
            )
    rows = {}
    for name in names:
        runs = [r for r in load_runs([args.out / name]) if r.summary is not None]
        t = [float(r.summary["T_adapt"] if r.summary["converged"] else r.max_steps) for r in runs]
        m, ci = mean_ci(t) if t else (float("nan"), 0.0)
        rows[name] = {
            "T_adapt_per_seed": [r.summary["T_adapt"] if r.summary["converged"] else None for r in runs],
            "mean": round(m),
            "ci95": round(ci),
            "converged": sum(bool(r.summary["converged"]) for r in runs),
            "runs": len(runs),
            "train_steps_per_s": [r.summary.get("train_steps_per_s") for r in runs],
        }
    print(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
