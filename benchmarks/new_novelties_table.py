"""The table of the novelties beyond the paper's five (BENCHMARKS.md, issue 33): per novelty the
pre-novelty agent's and the oracle's success (``results/new_novelties``, written by
``bench_new_novelties.py``), then per stage-3 run (``ROOT=LABEL`` arguments, run directories of
``surmount sweep``) its search (trials, steps, best fitness: the summary's ``search``, or a ``search_trials.json``
beside it for runs made before the summary held it),
the steps per stage, T_adapt and the last evaluation's success.

    python benchmarks/new_novelties_table.py results/new_novelties results/stage3_new_novelties/sparse=sparse ...
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path


def _novelties(root: Path) -> None:
    print("| novelty | family | pre-novelty agent | its first impasses | oracle | episodes |")
    print("|---|---|---|---|---|---|")
    for f in sorted(root.glob("*/summary.json")):
        d = json.loads(f.read_text())
        pre, oracle = d["pre_novelty"], d["oracle"]
        first = ", ".join(f"{k} {v}" for k, v in pre["first_impasses"].items()) or "—"
        cells = [d["novelty"], d["env"], f"{pre['success_rate']:.2f}", first, f"{oracle['success_rate']:.2f}"]
        print("| " + " | ".join(cells) + f" | {pre['episodes']} |")


def _last_success(run: Path) -> str:
    with (run / "results.csv").open() as f:
        rows = list(csv.DictReader(f))
    return f"{float(rows[-1]['success_rate']):.2f} at {int(rows[-1]['steps']):,}".replace(",", " ")


def _stage3(specs: list[str]) -> None:
    print()
    print(
        "| run | stage 3 learner | search: trials / steps / best fitness | steps: discovery / search / residual | T_adapt | last evaluation |"
    )
    print("|---|---|---|---|---|---|")
    for spec in specs:
        root, _, label = spec.partition("=")
        for f in sorted(Path(root).glob("*/summary.json")):
            d = json.loads(f.read_text())
            record = d.get("search")
            trials = f.parent / "search_trials.json"  # runs from before the summary's search record
            if record is None and trials.is_file():
                h = json.loads(trials.read_text())
                record = {"trials": len(h), "best_fitness": max(v for _, v in h)} if h else None
            search = "—"
            if record is not None:
                n, steps, best = record["trials"], d["steps_per_stage"]["search"], record["best_fitness"]
                search = f"{n} / {steps:,} / {best:.2f}".replace(",", " ")
            steps = " / ".join(
                _n(d["steps_per_stage"].get(k, 0)) for k in ("discovery", "search", "residual")
            )
            t = _n(d["T_adapt"]) if d["converged"] else f"> {_n(d['T_adapt'])}"
            cells = [
                f"{d['novelty']} seed {d['seed']}",
                label or "default",
                search,
                steps,
                t,
                _last_success(f.parent),
            ]
            print("| " + " | ".join(cells) + " |")


def _n(x: int) -> str:
    return f"{x:,}".replace(",", " ")


def main(args: list[str]) -> None:
    _novelties(Path(args[0]))
    if args[1:]:
        _stage3(args[1:])


if __name__ == "__main__":
    main(sys.argv[1:] or ["results/new_novelties"])
