"""The ``surmount`` command line.

Bad input (a wrong name, file, key or value) gets one line on stderr saying what was wrong and
what is accepted, and exit code 2; no traceback reaches the user for it.
"""

from __future__ import annotations

import argparse
import os
import sys

from surmount.errors import SurmountError

COMMANDS = {
    "run": "surmount.cli.run:add_parser",
    "plan": "surmount.cli.plan:add_parser",
    "envs": "surmount.cli.listing:add_envs_parser",
    "novelties": "surmount.cli.listing:add_novelties_parser",
    "render": "surmount.cli.render:add_parser",
    "adapt": "surmount.cli.experiments:add_adapt_parser",
    "sweep": "surmount.cli.experiments:add_sweep_parser",
    "table": "surmount.cli.experiments:add_table_parser",
    "plot": "surmount.cli.experiments:add_plot_parser",
    "agents": "surmount.cli.experiments:add_agents_parser",
    "sequence": "surmount.cli.experiments:add_sequence_parser",
}


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse's own errors: one line, exit 2
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="surmount",
        description="Break task impasses quickly: neuro-symbolic planning and learning for open-world robotics.",
    )
    parser.add_argument("--version", action="version", version=_version())
    parser.add_argument(
        "--plugin",
        action="append",
        default=[],
        metavar="MODULE",
        help="import MODULE first (it may register novelties, agents, planners); also $SURMOUNT_PLUGINS, comma-separated",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    import importlib

    for spec in COMMANDS.values():
        module, fn = spec.split(":")
        getattr(importlib.import_module(module), fn)(sub)
    return parser


def _version() -> str:
    from surmount import __version__

    return f"surmount {__version__}"


def main(argv: list[str] | None = None) -> int:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    plugins, argv = _split_plugins(argv)
    try:
        _load_plugins(plugins)
    except SurmountError as e:
        print(f"surmount: error: {e}", file=sys.stderr)
        return 2
    if argv and not argv[0].startswith("-") and argv[0] not in parser._subparsers._group_actions[0].choices:  # type: ignore[union-attr]
        from surmount.errors import did_you_mean

        known = list(COMMANDS)
        print(
            f"surmount: error: unknown command {argv[0]!r}{did_you_mean(argv[0], known)} Commands: {', '.join(known)}",
            file=sys.stderr,
        )
        return 2
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # argparse's own errors and --help/--version
        return int(e.code or 0)
    if args.command is None:
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except SurmountError as e:
        print(f"surmount {args.command}: error: {e}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # e.g. `surmount agents -v | head`
        return 0
    except KeyboardInterrupt:
        print("interrupted; rerun the same command to resume", file=sys.stderr)
        return 130


def _split_plugins(argv: list[str]) -> tuple[list[str], list[str]]:
    """Leading ``--plugin MODULE`` options, and the rest of the command line."""
    plugins = [p for p in os.environ.get("SURMOUNT_PLUGINS", "").split(",") if p.strip()]
    rest = list(argv)
    while len(rest) >= 2 and rest[0] == "--plugin":
        plugins.append(rest[1])
        rest = rest[2:]
    return plugins, rest


def _load_plugins(modules: list[str]) -> None:
    import importlib

    from surmount.errors import ValidationError

    for name in modules:
        try:
            importlib.import_module(name.strip())
        except ImportError as e:
            raise ValidationError(f"cannot import plugin module {name.strip()!r}: {e}") from None


if __name__ == "__main__":
    sys.exit(main())
