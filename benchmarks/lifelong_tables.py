"""The lifelong tables of BENCHMARKS.md (issues 35 and 36), from committed run directories:

- ``sequence ROOT...``: each ``surmount sequence`` directory's ``sequence.csv``, one row per
  (phase, evaluated on), the label rule's success beside the observed rule's, the library's size
  and the learned executors that ran (observed rule), then per novelty the adaptation's T_adapt;
- ``online ROOT...``: each ``surmount run --adapt`` directory's ``summary.json``, one row per
  novelty phase (the episode of the impasse, the adaptation's steps, the episodes and steps to the
  first success after it, the success of the next 20 episodes);
- ``transfer ROOT...``: per novelty and seed, the ``surmount adapt`` directories of a transfer experiment, named
  ``can_kinova3`` (the source), ``TARGET_transfer`` (with ``--prior`` its executor) and
  ``TARGET_scratch``: per target the zero-shot success
  (the step-0 evaluation, the carried repair in the library) and T_adapt with and without it.

    python benchmarks/lifelong_tables.py sequence results/sequence/unified_seed0
"""

from __future__ import annotations

import csv
import json
import sys
from pathlib import Path

import yaml


def _n(x: float | int) -> str:
    return f"{int(x):,}".replace(",", " ")


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open() as f:
        return list(csv.DictReader(f))


def _t_adapt(d: dict) -> str:
    if d["steps"] == 0 and not d["converged"]:  # the agent met no impasse, and scored below the threshold
        return f"no impasse met, nothing learned ({d['success_post']:.2f})"
    return _n(d["T_adapt"]) if d["converged"] else f"> {_n(d['T_adapt'])}"


def _expand(roots: list[str], marker: str) -> list[Path]:
    """Each root that holds ``marker``, or else its sub-directories that do (in name order)."""
    out: list[Path] = []
    for root in map(Path, roots):
        depth = len(Path(marker).parts)
        out += [root] if (root / marker).exists() else sorted(p.parents[depth - 1] for p in root.glob(f"*/{marker}"))
    return out


def sequence(roots: list[str]) -> None:
    for root in _expand(roots, "sequence.csv"):
        rows = _rows(root / "sequence.csv")
        cfg = (root / "sequence.yaml").read_text()
        seed = next((ln.split(":", 1)[1].strip() for ln in cfg.splitlines() if ln.startswith("seed:")), "?")
        order = yaml.safe_load(cfg).get("novelties") or []
        done = len(list(root.glob("*/summary.json")))
        partial = f"; {done} of {len(order)} phases finished when committed" if done < len(order) else ""
        print(f"**{root.name}** (seed {seed}{partial}):")
        print()
        print(
            "| sequence step | phase | evaluated on | label rule | observed rule | learned executors | learned executors that ran (observed) |"
        )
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
            print(
                f"| {run.name[:2]} | {d['novelty']} | {_t_adapt(d)} | {d['success_post']:.2f} | {_n(d['steps'])} |"
            )
        print()


def _rate(row: dict[str, str] | None) -> str:
    return "—" if row is None else f"{float(row['success_rate']):.2f}"


def online(roots: list[str]) -> None:
    print(
        "| run | novelty | episodes on | impasse at episode | adaptation: training + checking steps | episodes / robot steps to the first success | success of the next 20 episodes | success while on |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for root in map(Path, roots):
        d = json.loads((root / "summary.json").read_text())
        episodes = [json.loads(line) for line in (root / "episodes.jsonl").read_text().splitlines()]
        for p in d["novelties"]:
            on = [
                e
                for e in episodes
                if e.get("novelty") is not None
                and p["inject_at"]
                <= e["episode"]
                < (p["remove_at"] if p["remove_at"] is not None else d["episodes"])
            ]
            span = f"{p['inject_at']}–{p['remove_at'] if p['remove_at'] is not None else d['episodes']}"
            adaptations = (
                ", ".join(
                    f"{_n(a['train_steps'])} + {_n(a['check_steps'])} checking, by {a.get('stage') or '—'}"
                    f" ({'accepted' if a['accepted'] else 'not accepted'})"
                    for a in p["adaptations"]
                )
                or "none"
            )
            first = "—"
            if p.get("episodes_to_first_success") is not None:
                first = f"{p['episodes_to_first_success']} / {_n(p.get('steps_to_first_success') or 0)}"
            after = p.get("success_rate_next_20")
            if after is None and p["impasse_episode"] is not None:  # summaries from before the field
                end = p["remove_at"] if p["remove_at"] is not None else d["episodes"]
                nxt = [e for e in episodes if p["impasse_episode"] < e["episode"] < end][:20]
                after = sum(bool(e["success"]) for e in nxt) / len(nxt) if nxt else None
            cells = [
                root.name,
                p["novelty"],
                span,
                str(p["impasse_episode"]) if p["impasse_episode"] is not None else "—",
                adaptations,
                first,
                f"{after:.2f}" if after is not None else "—",
                f"{sum(bool(e['success']) for e in on) / len(on):.2f} ({len(on)})" if on else "—",
            ]
            print("| " + " | ".join(cells) + " |")


def transfer(roots: list[str]) -> None:
    print(
        "| novelty | seed | target | zero-shot success of the carried repair | T_adapt with it | resolved by "
        "| T_adapt from scratch |"
    )
    print("|---|---|---|---|---|---|---|")
    for root in _expand(roots, "can_kinova3/summary.json"):
        source = json.loads((root / "can_kinova3" / "summary.json").read_text())
        print(
            f"| {source['novelty']} | {source['seed']} | can, Kinova3 (the source) | — | — | "
            f"{source.get('stage_resolved') or '—'} | {_t_adapt(source)} |"
        )
        for run in sorted(root.glob("*_transfer")):
            target = run.name[: -len("_transfer")]
            with_it = _summary(run)
            scratch = _summary(root / f"{target}_scratch")
            zero = _rows(run / "results.csv")[0]["success_rate"] if (run / "results.csv").exists() else None
            cells = [
                source["novelty"],
                str(source["seed"]),
                target.replace("_", ", ")
                .replace("kinova3", "Kinova3")
                .replace("panda", "Panda")
                .replace("sawyer", "Sawyer"),
                f"{float(zero):.2f}" if zero is not None else "—",
                _t_adapt(with_it) if with_it else "not finished",
                (with_it.get("stage_resolved") or "—") if with_it else "—",
                _t_adapt(scratch) if scratch else "not finished",
            ]
            print("| " + " | ".join(cells) + " |")


def _summary(run: Path) -> dict | None:
    return json.loads((run / "summary.json").read_text()) if (run / "summary.json").exists() else None


if __name__ == "__main__":
    commands = {"sequence": sequence, "online": online, "transfer": transfer}
    if len(sys.argv) < 3 or sys.argv[1] not in commands:
        print(f"usage: {sys.argv[0]} sequence|online|transfer ROOT...", file=sys.stderr)
        sys.exit(2)
    commands[sys.argv[1]](sys.argv[2:])
