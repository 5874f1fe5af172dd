"""The pre-novelty success of the Pick&Place agent per object and arm (BENCHMARKS.md, issue 36):
one ``surmount run`` directory per cell under each ROOT (its ``config.yaml`` names the robot and the
object, or the objects of a several-object task), the success rate and the episodes in each cell.

    python benchmarks/objects_table.py results/objects
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import yaml


def _cells(roots: list[str]) -> dict[tuple[str, str], dict]:
    cells: dict[tuple[str, str], dict] = {}
    for root in roots:
        for f in sorted(Path(root).glob("*/summary.json")):
            world = (yaml.safe_load((f.parent / "config.yaml").read_text()) or {}).get("world") or {}
            objects = world.get("objects") or [world.get("object", "can")]
            cells[(" + ".join(objects), world.get("robot", "Kinova3"))] = json.loads(f.read_text())
    return cells


def main(roots: list[str]) -> None:
    cells = _cells(roots)
    objects = sorted({o for o, _ in cells}, key=lambda o: (" + " in o, o))
    robots = sorted({r for _, r in cells})
    print("| object | " + " | ".join(robots) + " |")
    print("|---|" + "---|" * len(robots))
    for o in objects:
        row = []
        for r in robots:
            d = cells.get((o, r))
            row.append("—" if d is None else f"{d['success_rate']:.2f} ({d['episodes']})")
        print(f"| {o} | " + " | ".join(row) + " |")


if __name__ == "__main__":
    main(sys.argv[1:])
