"""Pieces shared by the subcommands: exit codes and the argument parser class."""

from __future__ import annotations

import argparse

from .._reasoner import Reasoner

EXIT_PROCEED = 0
EXIT_INTERVENE = 1
EXIT_BAD_INPUT = 2


class Parser(argparse.ArgumentParser):
    """An argument parser whose usage errors exit with the bad-input code."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_BAD_INPUT, f"wsm: error: {message}\n")


def add_reasoner_options(parser: argparse.ArgumentParser) -> None:
    """Add ``--llm MODEL`` and ``--api-base URL`` to a subcommand that runs the reasoner."""
    parser.add_argument(
        "--llm",
        metavar="MODEL",
        help="reason with an LLM through litellm (e.g. openai/gpt-4o); default: offline",
    )
    parser.add_argument(
        "--api-base", metavar="URL", help="endpoint of the LLM (e.g. a local server)"
    )


def reasoner_from_args(args: argparse.Namespace) -> Reasoner | str:
    """The reasoner the ``--llm``/``--api-base`` options name (``"offline"`` without them)."""
    model = getattr(args, "llm", None)
    if not model:
        return "offline"
    from ..backends import resolve_reasoner

    return resolve_reasoner(f"llm:{model}", api_base=getattr(args, "api_base", None))
