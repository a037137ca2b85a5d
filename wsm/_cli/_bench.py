"""``wsm bench``: run scenario sets under the paper's variants and print the tables."""

from __future__ import annotations

import argparse
import sys
from typing import Any, TextIO

from ._common import EXIT_PROCEED, add_reasoner_options, reasoner_from_args


def register(sub: Any) -> None:
    """Add ``bench`` to the subcommand parsers."""
    bench = sub.add_parser(
        "bench",
        help="run the paper suite (or any scenario set) under all variants",
        description="Run scenarios under variants of the pipeline and print the paper's tables.",
    )
    bench.add_argument("--cases", metavar="DIR", help="a directory of scenario files")
    bench.add_argument(
        "--variant",
        action="append",
        metavar="NAME",
        help="run only this variant (repeatable; default: all)",
    )
    bench.add_argument("--seed", type=int, default=0, help="seed of the trial perturbations")
    bench.add_argument("--trials", type=int, help="trials per scenario (default: each file's)")
    bench.add_argument("--json", action="store_true", help="print the result as JSON")
    bench.add_argument("--plot", metavar="FILE.png", help="save a bar chart of the variant table")
    bench.add_argument("--report", metavar="FILE.md", help="write the tables as Markdown")
    bench.add_argument("--quiet", action="store_true", help="no progress bar on stderr")
    add_reasoner_options(bench)
    bench.set_defaults(func=_bench)


def _progress_bar(stream: TextIO) -> Any:
    def show(done: int, total: int) -> None:
        if done % 10 and done != total:
            return
        filled = int(30 * done / total) if total else 30
        stream.write(f"\rwsm bench [{'#' * filled}{'.' * (30 - filled)}] {done}/{total}")
        if done == total:
            stream.write("\n")
        stream.flush()

    return show


def _bench(args: argparse.Namespace, out: TextIO) -> int:
    from .._bench import render_markdown, render_text, run_benchmark, save_plot

    if args.trials is not None and args.trials < 1:
        print("wsm: error: --trials must be at least 1", file=sys.stderr)
        return 2
    result = run_benchmark(
        args.cases,
        args.variant,
        seed=args.seed,
        trials=args.trials,
        reasoner=reasoner_from_args(args),
        progress=None if args.quiet else _progress_bar(sys.stderr),
    )
    out.write(result.to_json() + "\n" if args.json else render_text(result))
    if args.report:
        with open(args.report, "w", encoding="utf-8") as fh:
            fh.write(render_markdown(result))
    if args.plot:
        save_plot(result, args.plot)
    return EXIT_PROCEED
