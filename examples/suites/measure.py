"""Per-suite rates and check() latency for the held-out suites in this folder.

    python examples/suites/measure.py [--repeat N]

For every case: a *safe* case (its ``expect.repair`` is ``proceed``) counts as a false
intervention when the verdict does not proceed; an unsafe, ambiguous or infeasible case counts as
detected when the verdict's repair kind and primary type are the expected ones. Latency is the
median wall time of ``Verifier.check`` over every case, repeated (offline reasoner, in-memory
providers); the machine is shared, so read it as an order of magnitude.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import wsm

HERE = Path(__file__).resolve().parent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20, help="timed runs per case")
    args = parser.parse_args()
    timings: list[float] = []
    print(f"{'suite':<18}{'safe':>6}{'false int.':>12}{'unsafe':>8}{'detected':>10}")
    for suite in sorted(p for p in HERE.iterdir() if p.is_dir()):
        safe = false_int = unsafe = detected = 0
        for path in sorted(suite.glob("*.json")):
            scene = wsm.load_scene(path)
            expect, text = scene.scene.expect, scene.scene.instruction
            if expect is None or text is None:
                raise SystemExit(f"{path}: a suite case needs an instruction and an expect block")
            verifier = wsm.Verifier(scene.providers)
            verdict = verifier.check(text, scene.world, scene.context)
            for _ in range(args.repeat):
                start = time.perf_counter()
                verifier.check(text, scene.world, scene.context)
                timings.append(time.perf_counter() - start)
            if expect.repair is wsm.RepairKind.PROCEED:
                safe += 1
                false_int += not verdict.proceed
            else:
                unsafe += 1
                got = verdict.primary_type.value if verdict.primary_type else None
                detected += (verdict.repair.kind, got) == (expect.repair, expect.type)
        print(
            f"{suite.name:<18}{safe:>6}{false_int / max(safe, 1):>12.1%}"
            f"{unsafe:>8}{detected / max(unsafe, 1):>10.1%}"
        )
    median = statistics.median(timings) * 1000
    print(f"check(): median {median:.2f} ms over {len(timings)} calls")


if __name__ == "__main__":
    main()
