"""Simulator options that families offer on the command line (``--robot``, ``--camera``, ...).

Each registered family declares :class:`~surmount.envs.family.CliOption` s: fields of its config
dataclass. The CLI adds one ``--FIELD`` flag for every field any family declares; the value goes to
the run's ``world`` settings, where the family's config validates it (an unknown robot: one line,
exit 2). Nothing here names a family.
"""

from __future__ import annotations

import argparse
from typing import Any

from surmount.envs.family import family_cli_options, family_names
from surmount.errors import ValidationError


def _options() -> dict[str, str]:
    out: dict[str, str] = {}
    for name in family_names():
        for opt in family_cli_options(name):
            choices = f" ({', '.join(opt.choices)})" if opt.choices else ""
            listed = "; a comma-separated list" if opt.many else ""
            out.setdefault(opt.field, f"{name}: {opt.help}{choices}{listed}")
    return out


def add_family_options(parser: argparse.ArgumentParser) -> None:
    """One ``--FIELD`` flag per option a registered family offers."""
    for field, text in _options().items():
        flag = field.replace("_", "-")
        parser.add_argument(
            f"--{flag}", dest=f"world_{field}", metavar=field.upper(), default=None, help=text
        )


def world_overrides(args: argparse.Namespace, env: str) -> dict[str, Any]:
    """The family options given on the command line, as ``world`` settings of family ``env``.

    An option that another family declares but ``env`` does not (``--camera`` on Driving) is
    refused in one line that says so, rather than as an unknown key of the family's config."""

    given = {k[len("world_") :]: v for k, v in vars(args).items() if k.startswith("world_") and v is not None}
    options = {opt.field: opt for opt in family_cli_options(env)}  # an unknown family: "did you mean"
    offered = list(options)
    env = next(n for n in family_names() if n.lower() == env.lower())
    for name in given:
        if name not in offered:
            flags = ", ".join(f"--{f.replace('_', '-')}" for f in offered)
            accepted = (
                f"its options: {flags}" if flags else "it takes no simulator options on the command line"
            )
            raise ValidationError(f"--{name.replace('_', '-')} does not apply to family {env}; {accepted}")
        if options[name].many:
            given[name] = [item.strip() for item in str(given[name]).split(",")]
    return given
