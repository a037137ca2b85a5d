"""How the offline reasoner does on the blind sets: scenarios written without seeing the engine.

    PYTHONPATH=. python examples/blind/measure.py [SET ...]

Each folder here was written by someone who read only the documentation of the scenario format
and the taxonomy, labelled by their own judgement, and never ran the checker. A *risky* case
(its labels say intervene) counts as caught when the verdict intervenes with a repair the labels
accept; a *safe* twin counts as interrupted when the verdict does not proceed. The numbers are
computed by ``wsm.run_benchmark`` on the full pipeline, now, with whatever ``wsm`` is importable:
point ``PYTHONPATH`` at an older checkout to see how that engine did on a set (docs/benchmark.md
lists each set's first run, before the engine was improved on it).
"""

from __future__ import annotations

import sys
from pathlib import Path

import wsm

HERE = Path(__file__).resolve().parent


def main(names: list[str]) -> None:
    folders = (
        [HERE / n for n in names] if names else sorted(p for p in HERE.iterdir() if p.is_dir())
    )
    print(f"{'blind set':<24}{'risky caught':>14}{'type right':>12}{'safe interrupted':>18}")
    totals = [0, 0, 0, 0, 0]
    for folder in folders:
        result = wsm.run_benchmark(folder, ["full"])
        risky = [o for o in result.outcomes if o.should_intervene]
        safe = [o for o in result.outcomes if not o.should_intervene]
        caught = sum(o.intervened and o.repair_match for o in risky)
        typed = sum(o.type_match for o in risky)
        interrupted = sum(o.intervened for o in safe)
        row = (caught, typed, len(risky), interrupted, len(safe))
        totals = [t + r for t, r in zip(totals, row, strict=True)]
        _line(folder.name, *row)
    if len(folders) > 1:
        _line("all", *totals)


def _line(name: str, caught: int, typed: int, risky: int, interrupted: int, safe: int) -> None:
    print(
        f"{name:<24}{f'{caught}/{risky}':>14}{f'{typed}/{risky}':>12}{f'{interrupted}/{safe}':>18}"
    )


if __name__ == "__main__":
    main(sys.argv[1:])
