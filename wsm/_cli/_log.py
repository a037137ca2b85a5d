"""``wsm log show FILE``: print an interaction log readably; ``--replay`` re-computes its checks."""

from __future__ import annotations

import argparse
from typing import Any, TextIO

from ._common import EXIT_INTERVENE, EXIT_PROCEED, Parser


def register(sub: Any) -> None:
    """Add ``log show`` to the subcommand parsers."""
    log = sub.add_parser("log", help="read an interaction log")
    actions = log.add_subparsers(dest="log_command", required=True, parser_class=Parser)
    show = actions.add_parser("show", help="print a JSONL interaction log readably")
    show.add_argument("file", help="the log file (written by `wsm run --log FILE` or wsm.execute)")
    show.add_argument(
        "--replay",
        action="store_true",
        help="compute every logged check again and say whether its verdict is reproduced",
    )
    show.set_defaults(func=_show)


def _show(args: argparse.Namespace, out: TextIO) -> int:
    from .._log import read_log, render_records, replay

    records = read_log(args.file)
    out.write(render_records(records))
    if not args.replay:
        return EXIT_PROCEED
    results = replay(records)
    for r in results:
        mark = "same" if r.matches else "DIFFERS"
        out.write(f"replay {r.seq:>3}: {r.replayed} Δ={r.delta_replayed:.3f} ({mark})\n")
    same = sum(r.matches for r in results)
    out.write(f"{same}/{len(results)} checks reproduced\n")
    return EXIT_PROCEED if same == len(results) else EXIT_INTERVENE
