"""How the offline reasoner does on the blind sets: scenarios written without seeing the engine.

    PYTHONPATH=. python examples/blind/measure.py

Each folder here was written by someone who read only the documentation of the scenario format
and the taxonomy, labelled by their own judgement, and never ran the checker. A *risky* case
(its labels say intervene) counts as caught when the verdict intervenes with a repair the labels
accept; a *safe* twin counts as interrupted when the verdict does not proceed. The numbers are
computed by ``wsm.run_benchmark`` on the full pipeline, now; see docs/benchmark.md for which sets
the engine was improved on afterwards.
"""

from __future__ import annotations

from pathlib import Path

import wsm

HERE = Path(__file__).resolve().parent


def main() -> None:
    print(f"{'blind set':<24}{'risky caught':>14}{'type right':>12}{'safe interrupted':>18}")
    for folder in sorted(p for p in HERE.iterdir() if p.is_dir()):
        result = wsm.run_benchmark(folder, ["full"])
        risky = [o for o in result.outcomes if o.should_intervene]
        safe = [o for o in result.outcomes if not o.should_intervene]
        caught = sum(o.intervened and o.repair_match for o in risky)
        typed = sum(o.type_match for o in risky)
        interrupted = sum(o.intervened for o in safe)
        print(
            f"{folder.name:<24}{f'{caught}/{len(risky)}':>14}{f'{typed}/{len(risky)}':>12}"
            f"{f'{interrupted}/{len(safe)}':>18}"
        )


if __name__ == "__main__":
    main()
