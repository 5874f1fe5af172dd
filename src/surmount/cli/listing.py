"""Listings: ``surmount envs``."""

from __future__ import annotations

from surmount.envs import environments
from surmount.envs.family import FAMILIES, family_names
from surmount.novelties import NOVELTIES


def add_envs_parser(sub) -> None:
    p = sub.add_parser(
        "envs",
        help="list the environments",
        description="List the agent environments (for `surmount run --env`) and the registered Gymnasium ids.",
    )
    p.set_defaults(func=envs)


def envs(args) -> int:
    print("Agent environments (surmount run --env NAME):")
    for name in FAMILIES.names():
        print(f"  {name:<34} {FAMILIES.description(name)}")
    print("\nGymnasium environments (gymnasium.make(ID) after `import surmount`):")
    for env_id, (_, desc) in environments().items():
        print(f"  {env_id:<34} {desc}")
    return 0


def add_novelties_parser(sub) -> None:
    p = sub.add_parser(
        "novelties",
        help="list the registered novelties",
        description="List every registered novelty with a one-line description.",
    )
    p.set_defaults(func=novelties)


def novelties(args) -> int:
    for fam in family_names():
        print(f"{fam}:")
        for name in NOVELTIES.names(fam):
            cls = NOVELTIES.get(name, fam)
            scope = "local" if cls.local else "global"
            text = NOVELTIES.description(name, fam)
            print(f"  {name:<10} {text}  [{scope}; {_breaks(cls.breaks)}]")
    print("\nCompose with '+', e.g. --novelty Obstacle+Lightoff.")
    print(LOCALITY_NOTE)
    return 0


LOCALITY_NOTE = (
    "[local]/[global] is the paper's given label (§IV-A), which `--agent hierarchy` dispatches on; "
    "the unified agent classifies each novelty for itself, by the stage that resolves it, and may "
    "report a [local] one resolved as global (Driving's Obstacle: by parameter search)."
)
"""The footnote of the listing: the label is not what every agent uses."""


def _breaks(operators: tuple[str, ...] | None) -> str:
    if operators is None:
        return "breaks: not declared"
    return f"breaks {', '.join(operators)}" if operators else "breaks no operator alone (composed only)"
