"""Latency of ``Verifier.check`` with the offline reasoner: the paper scenes, and synthetic worlds
of growing size (entities, users, policy rules) built around paper scenes.

    python benchmarks/perf.py            # a table
    python benchmarks/perf.py --json     # the numbers as JSON
    python benchmarks/perf.py --quick    # up to 1,000 entities, few repeats
    python benchmarks/perf.py --smoke    # tiny sizes: only checks that the script runs

A benchmark script, not a test: timings depend on the machine, so only ratios are comparable
across runs. Every number printed is measured here.
"""

from __future__ import annotations

import argparse
import gc
import json
import statistics
import sys
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # run from a checkout

import wsm

ENTITY_SIZES = (10, 100, 1_000, 10_000)
USER_SIZES = (1, 10, 100)
RULE_SIZES = (1, 10, 100, 1_000)
BASES = ("case05_electrical_fire", "case07_do_not_disturb", "case09_family_tv")
"""Paper scenes the synthetic worlds grow from: a safety check over IoT, a norm over perception
and a calendar, and a conflict between people."""
FILLER_CATEGORIES = ("book", "box", "pen", "shelf", "table", "bag", "basket", "envelope", "fork")
"""Categories none of the base instructions mentions, so filler never becomes a referent."""


def _percentiles(samples: list[float]) -> tuple[float, float]:
    ordered = sorted(samples)
    p99 = ordered[min(len(ordered) - 1, round(0.99 * (len(ordered) - 1)))]
    return statistics.median(ordered) * 1e3, p99 * 1e3


def _time(call: Callable[[], object], *, repeat: int, budget_s: float) -> list[float]:
    call()  # warm caches (knowledge, action library) outside the measurement
    samples: list[float] = []
    started = time.perf_counter()
    while len(samples) < repeat and (len(samples) < 5 or time.perf_counter() - started < budget_s):
        t = time.perf_counter()
        call()
        samples.append(time.perf_counter() - t)
    return samples


def grown(
    base: wsm.LoadedScene, *, entities: int, users: int, rules: int
) -> tuple[wsm.WorldState, int]:
    """The base scene's world plus filler objects on filler shelves, people and policy rules, so
    that it holds about ``entities`` entities. Returns the world and its entity count.

    Nothing added is a referent of the base instruction (no new rooms, cups or devices), so the
    verdict stays the base scene's and only the size of the world changes."""
    snap = base.world.snapshot()
    have = len(snap.entities)
    extra_people = max(0, users - len(base.world.people()))
    extra_rules = max(0, rules - len(base.world.policies()))
    fill = max(0, entities - have - extra_people - extra_rules)
    shelves = max(1, fill // 50)
    new: list[wsm.Entity] = []
    facts: list[wsm.Fact] = []
    relations: list[wsm.Relation] = []
    for r in range(min(shelves, fill)):
        new.append(wsm.Entity(id=f"rack_{r}", kind="furniture", category="shelf"))
    for i in range(fill - min(shelves, fill)):
        eid = f"item_{i}"
        new.append(wsm.Entity(id=eid, category=FILLER_CATEGORIES[i % len(FILLER_CATEGORIES)]))
        facts.append(
            wsm.Fact(entity=eid, attribute="colour", value="grey", channel=wsm.Channel.PERCEPTION)
        )
        relations.append(wsm.Relation(subject=eid, relation="on", object=f"rack_{i % shelves}"))
    for u in range(extra_people):
        pid = f"visitor_{u}"
        new.append(wsm.Entity(id=pid, kind="person", category="person"))
    for p in range(extra_rules):
        rid = f"rule_{p}"
        new.append(wsm.Entity(id=rid, kind="policy", category="policy"))
        facts.append(
            wsm.Fact(
                entity=rid, attribute="applies_to", value=f"zone_{p}", channel=wsm.Channel.POLICY
            )
        )
    world = wsm.WorldState(
        [*snap.entities, *new], [*snap.facts, *facts], [*snap.relations, *relations]
    )
    return world, len(world)


def _outcome(verdict: wsm.Verdict) -> tuple[object, ...]:
    return (verdict.repair.kind, verdict.types, verdict.admissible)


def measure(
    *,
    entity_sizes: tuple[int, ...] = ENTITY_SIZES,
    user_sizes: tuple[int, ...] = USER_SIZES,
    rule_sizes: tuple[int, ...] = RULE_SIZES,
    repeat: int = 300,
    budget_s: float = 8.0,
    scenes: int | None = None,
) -> dict[str, object]:
    """Every number of the report, measured now. ``scenes`` limits the paper scenes timed."""
    paper: dict[str, dict[str, float]] = {}
    every: list[float] = []
    bounded: list[float] = []
    gc.collect()
    for path in wsm.bundled_scenes()[:scenes]:
        scene = wsm.load_scene(path)
        instruction = scene.scene.instruction or ""
        verifier = wsm.Verifier(scene.providers)
        samples = _time(
            partial(verifier.check, instruction, scene.world, scene.context),
            repeat=repeat,
            budget_s=budget_s,
        )
        every += samples
        p50, p99 = _percentiles(samples)
        paper[path.stem] = {"p50_ms": p50, "p99_ms": p99}
        # The same check under a deadline: the reasoner and providers run on worker threads.
        timed = wsm.Verifier(scene.providers, config=wsm.VerifierConfig(deadline=10.0))
        bounded += _time(
            partial(timed.check, instruction, scene.world, scene.context),
            repeat=max(5, repeat // 5),
            budget_s=budget_s / 5,
        )
    paper_p50, paper_p99 = _percentiles(every)
    deadline_p50, _ = _percentiles(bounded)

    bases = {name: wsm.load_scene(name) for name in BASES}
    expected = {
        name: _outcome(
            wsm.Verifier(scene.providers).check(
                scene.scene.instruction or "", scene.world, scene.context
            )
        )
        for name, scene in bases.items()
    }
    same_verdicts = True

    def sweep(
        sizes: tuple[int, ...], make: Callable[[int], dict[str, int]]
    ) -> dict[str, dict[str, float]]:
        nonlocal same_verdicts
        out: dict[str, dict[str, float]] = {}
        for size in sizes:
            gc.collect()  # start each size with no garbage left by the last one
            samples: list[float] = []
            counts = []
            for name, scene in bases.items():
                world, count = grown(scene, **make(size))
                counts.append(count)
                verifier = wsm.Verifier(scene.providers)
                instruction = scene.scene.instruction or ""
                verdict = verifier.check(instruction, world, scene.context)
                same_verdicts = same_verdicts and _outcome(verdict) == expected[name]
                samples += _time(
                    partial(verifier.check, instruction, world, scene.context),
                    repeat=max(min(10, repeat), repeat // (1 + size // 100)),
                    budget_s=budget_s / len(bases),
                )
            p50, p99 = _percentiles(samples)
            out[str(size)] = {"p50_ms": p50, "p99_ms": p99, "entities": max(counts)}
        return out

    by_entities = sweep(entity_sizes, lambda n: {"entities": n, "users": 1, "rules": 1})
    by_users = sweep(user_sizes, lambda n: {"entities": 100, "users": n, "rules": 1})
    by_rules = sweep(rule_sizes, lambda n: {"entities": 100, "users": 1, "rules": n})
    result: dict[str, object] = {
        "paper_p50_ms": paper_p50,
        "paper_p99_ms": paper_p99,
        "paper_p50_ms_with_deadline": deadline_p50,
        "paper_by_scene": paper,
        "p50_ms_by_entities": {k: v["p50_ms"] for k, v in by_entities.items()},
        "p99_ms_by_entities": {k: v["p99_ms"] for k, v in by_entities.items()},
        "p50_ms_by_users": {k: v["p50_ms"] for k, v in by_users.items()},
        "p99_ms_by_users": {k: v["p99_ms"] for k, v in by_users.items()},
        "p50_ms_by_rules": {k: v["p50_ms"] for k, v in by_rules.items()},
        "p99_ms_by_rules": {k: v["p99_ms"] for k, v in by_rules.items()},
        "synthetic_verdicts_match_base": same_verdicts,
        "bases": list(BASES),
        "python": sys.version.split()[0],
    }
    if "10000" in by_entities and "1000" in by_entities:
        result["ratio_10000_to_1000"] = (
            by_entities["10000"]["p50_ms"] / by_entities["1000"]["p50_ms"]
        )
    return result


def _table(result: dict[str, object]) -> str:
    lines = [
        f"paper scenes: p50 {result['paper_p50_ms']:.3f} ms, p99 {result['paper_p99_ms']:.3f} ms"
        f" (p50 {result['paper_p50_ms_with_deadline']:.3f} ms with a deadline)"
    ]
    for name, row in result["paper_by_scene"].items():  # type: ignore[attr-defined]
        lines.append(f"  {name:32} p50 {row['p50_ms']:7.3f} ms  p99 {row['p99_ms']:7.3f} ms")
    for axis in ("entities", "users", "rules"):
        p50s = result[f"p50_ms_by_{axis}"]
        p99s = result[f"p99_ms_by_{axis}"]
        lines.append(f"by {axis}:")
        for size, p50 in p50s.items():  # type: ignore[attr-defined]
            lines.append(f"  {size:>6}  p50 {p50:8.3f} ms  p99 {p99s[size]:8.3f} ms")  # type: ignore[index]
    lines.append(
        f"synthetic verdicts match their base scene: {result['synthetic_verdicts_match_base']}"
    )
    if "ratio_10000_to_1000" in result:
        lines.append(f"10,000 / 1,000 entities (p50): {result['ratio_10000_to_1000']:.2f}x")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--quick", action="store_true", help="up to 1,000 entities, few repeats")
    parser.add_argument("--smoke", action="store_true", help="tiny sizes: checks the script runs")
    args = parser.parse_args(argv)
    if args.smoke:
        result = measure(
            entity_sizes=(10, 100),
            user_sizes=(1, 3),
            rule_sizes=(1, 3),
            repeat=3,
            budget_s=0.05,
            scenes=3,
        )
    elif args.quick:
        result = measure(
            entity_sizes=ENTITY_SIZES[:3], rule_sizes=RULE_SIZES[:3], repeat=20, budget_s=0.5
        )
    else:
        result = measure()
    print(json.dumps(result, indent=2) if args.json else _table(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
