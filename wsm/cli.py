"""The ``wsm`` command line.

``wsm check --scene FILE "instruction"`` prints a readable verdict (``--json`` for the Verdict as
JSON). Exit codes: 0 the instruction may proceed; 1 the robot must not proceed as instructed (a
repair is needed); 2 bad input (missing or invalid file, empty instruction).

Each subcommand lives in its own module under ``wsm._cli``; this module only wires them together.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import TextIO

from ._cli import _bench, _check, _log, _run
from ._cli._check import render
from ._cli._common import EXIT_BAD_INPUT, EXIT_INTERVENE, EXIT_PROCEED, Parser
from ._errors import WsmError

__all__ = ["EXIT_BAD_INPUT", "EXIT_INTERVENE", "EXIT_PROCEED", "main", "render"]

# Subcommand modules, in the order `wsm --help` lists them.
_SUBCOMMANDS = (_check, _bench, _run, _log)


def _build_parser() -> Parser:
    parser = Parser(prog="wsm", description="Check robot instructions for world-state mismatches.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for module in _SUBCOMMANDS:
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None, out: TextIO | None = None) -> int:
    """Run the CLI; returns the exit code."""
    out = out or sys.stdout
    args = _build_parser().parse_args(argv)
    try:
        code: int = args.func(args, out)
        return code
    except WsmError as exc:
        print(f"wsm: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:  # output piped into `head` and closed early
        sys.stderr.close()
        return EXIT_PROCEED


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main())
