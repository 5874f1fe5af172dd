"""The ``surmount`` command line.

Bad input (a wrong name, file, key or value) gets one line on stderr saying what was wrong and
what is accepted, and exit code 2; no traceback reaches the user for it.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from surmount import __version__
from surmount.errors import SurmountError, did_you_mean
from surmount.plugins import load_plugins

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
    "learn-operators": "surmount.cli.learn_operators:add_parser",
    "report": "surmount.cli.experiments:add_report_parser",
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
    _add_plugin_option(parser)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    for spec in COMMANDS.values():
        module, fn = spec.split(":")
        getattr(importlib.import_module(module), fn)(sub)
    for command in sub.choices.values():  # listed in every command's --help; read by _split_plugins
        _add_plugin_option(command)
    return parser


def _add_plugin_option(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--plugin",
        action="append",
        default=[],
        metavar="MODULE|FILE.py",
        help="import a module (by name, or a path to a .py file) first: it may register novelties, agents, "
        "planners; before or after the command, repeatable; also $SURMOUNT_PLUGINS, comma-separated",
    )


def _version() -> str:
    return f"surmount {__version__}"


def main(argv: list[str] | None = None) -> int:
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    try:
        plugins, argv = _split_plugins(argv)
        loaded = load_plugins(plugins)
    except SurmountError as e:
        print(f"surmount: error: {e}", file=sys.stderr)
        return 2
    if argv and not argv[0].startswith("-") and argv[0] not in parser._subparsers._group_actions[0].choices:  # type: ignore[union-attr,operator]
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
    args.plugin = list(loaded)  # resolved: a sweep imports the same modules in every worker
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
    """The ``--plugin X`` / ``--plugin=X`` options, wherever they are, and the rest of the line.

    Plug-ins are imported before the command line is parsed, so that the names they register
    (novelties, agents) are known to the commands, whether ``--plugin`` comes before or after the
    command.
    """
    plugins = [p for p in os.environ.get("SURMOUNT_PLUGINS", "").split(",") if p.strip()]
    rest: list[str] = []
    it = iter(argv)
    for arg in it:
        if arg == "--":  # everything after it is positional
            rest += [arg, *it]
            break
        if arg == "--plugin":
            value = next(it, None)
            if value is None:
                raise SurmountError("--plugin needs a module name or a path to a .py file")
            plugins.append(value)
        elif arg.startswith("--plugin="):
            plugins.append(arg.partition("=")[2])
        else:
            rest.append(arg)
    return plugins, rest


if __name__ == "__main__":
    sys.exit(main())
