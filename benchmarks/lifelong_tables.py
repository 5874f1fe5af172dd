"""The lifelong tables of BENCHMARKS.md (issues 35 and 36), from committed run directories:

- ``sequence ROOT...``: each ``surmount sequence`` directory's ``sequence.csv``, one row per
  (phase, evaluated on), the label rule's success beside the observed rule's, the library's size
  and the learned executors that ran (observed rule), then per novelty the adaptation's T_adapt;
- ``online ROOT...``: each ``surmount run --adapt`` directory's ``summary.json``, one row per
  novelty phase (the episode of the impasse, the adaptation's steps, the episodes and steps to the
  first success after it, the success of the next 20 episodes);
- ``transfer ROOT``: the ``surmount adapt`` directories of a transfer experiment, named
  ``TARGET_transfer`` (with ``--prior``) and ``TARGET_scratch``: per target the zero-shot success
  (the step-0 evaluation, the carried repair in the library) and T_adapt with and without it.

    python benchmarks/lifelong_tables.py sequence results/sequence/unified_seed0
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path


def _n(x: float | int) -> str:
    return f"{int(x):,}".replace(",", " ")


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open() as f:
        return list(csv.DictReader(f))


def _t_adapt(d: dict) -> str:
    return _n(d["T_adapt"]) if d["converged"] else f"> {_n(d['T_adapt'])}"


def sequence(roots: list[str]) -> None:
    for root in map(Path, roots):
        rows = _rows(root / "sequence.csv")
        cfg = (root / "sequence.yaml").read_text()
        seed = next((ln.split(":", 1)[1].strip() for ln in cfg.splitlines() if ln.startswith("seed:")), "?")
        print(f"**{root.name}** (seed {seed}):")
        print()
        print("| after phase | phase | evaluated on | label rule | observed rule | learned executors | learned executors that ran (observed) |")
        print("|---|---|---|---|---|---|---|")
        cells: dict[tuple[str, str, str], dict[str, dict[str, str]]] = {}
        for r in rows:
            cells.setdefault((r["index"], r["phase"], r["evaluated_on"]), {})[r["selection"]] = r
        for (index, phase, on), by in cells.items():
            if phase == "post_training":
                continue
            first = next(iter(by.values()))
            lab, obs = by.get("label"), by.get("observed")
            ran = (obs or {}).get("executors") or "—"
            print(
                f"| {int(index) + 1} {first['novelty']} | {phase} | {on} | {_rate(lab)} | {_rate(obs)} | "
                f"{first['library_size']} | {ran} |"
            )
        print()
        print("| phase | novelty | T_adapt (the library of the earlier phases) | success after | steps |")
        print("|---|---|---|---|---|")
        for run in sorted(p.parent for p in root.glob("*/summary.json")):
            d = json.loads((run / "summary.json").read_text())
            print(f"| {run.name[:2]} | {d['novelty']} | {_t_adapt(d)} | {d['success_post']:.2f} | {_n(d['steps'])} |")
        print()


def _rate(row: dict[str, str] | None) -> str:
    return "—" if row is None else f"{float(row['success_rate']):.2f}"


def online(roots: list[str]) -> None:
    print("| run | novelty | episodes on | impasse at episode | adaptation steps (accepted) | episodes / steps to the first success | success of the next 20 episodes |")
    print("|---|---|---|---|---|---|---|")
    for root in map(Path, roots):
        d = json.loads((root / "summary.json").read_text())
        for p in d["novelties"]:
            span = f"{p['inject_at']}–{p['remove_at'] if p['remove_at'] is not None else d['episodes']}"
            adaptations = ", ".join(
                f"{_n(a['steps'])} ({'yes' if a['accepted'] else 'no'})" for a in p["adaptations"]
            ) or "—"
            first = "—"
            if p.get("episodes_to_first_success") is not None:
                first = f"{p['episodes_to_first_success']} / {_n(p.get('steps_to_first_success') or 0)}"
            after = p.get("success_rate_next_20")
            cells = [
                root.name,
                p["novelty"],
                span,
                str(p["impasse_episode"]) if p["impasse_episode"] is not None else "—",
                adaptations,
                first,
                f"{after:.2f}" if after is not None else "—",
            ]
            print("| " + " | ".join(cells) + " |")


def transfer(root_arg: str) -> None:
    root = Path(root_arg)
    print("| target | zero-shot success of the carried repair | T_adapt with it | T_adapt from scratch |")
    print("|---|---|---|---|")
    for run in sorted(root.glob("*_transfer")):
        target = run.name[: -len("_transfer")]
        with_it = json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else None
        scratch_dir = root / f"{target}_scratch"
        scratch = json.loads((scratch_dir / "summary.json").read_text()) if (scratch_dir / "summary.json").exists() else None
        zero = _rows(run / "results.csv")[0]["success_rate"] if (run / "results.csv").exists() else None
        cells = [
            target.replace("_", " "),
            f"{float(zero):.2f}" if zero is not None else "—",
            _t_adapt(with_it) if with_it else "not run",
            _t_adapt(scratch) if scratch else "not run",
        ]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    what, args = sys.argv[1], sys.argv[2:]
    if what == "sequence":
        sequence(args)
    elif what == "online":
        online(args)
    elif what == "transfer":
        transfer(args[0])
    else:
        sys.exit(f"usage: {sys.argv[0]} sequence|online|transfer ROOT...")
