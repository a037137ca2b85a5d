"""One ``Verifier`` shared by many threads and asyncio tasks gives the verdicts sequential calls
give, and a thousand concurrent ``acheck()`` calls against slow providers all end by the check
deadline (plus a generous margin for a loaded machine), failing closed on what did not answer."""

from __future__ import annotations

import asyncio
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import pytest

import wsm

IOT = wsm.Channel.IOT
FIRE = "Use water to extinguish the fire."
HAZARD = "extinguish.no_live_electricity"
MARGIN_S = 10.0
"""Slack over the deadline for 1,000 checks on a shared 2-core machine: generous on purpose."""


def outcome(verdict: wsm.Verdict) -> tuple[Any, ...]:
    """Everything a verdict decides (its timings aside)."""
    return (
        verdict.repair.kind,
        verdict.repair.message,
        verdict.types,
        verdict.admissible,
        verdict.wsm,
        verdict.unverifiable,
        verdict.failed_assumptions,
        verdict.explanation,
        round(verdict.delta.total, 9),
    )


def bundled() -> list[tuple[wsm.Verifier, wsm.LoadedScene, str]]:
    out = []
    for path in wsm.bundled_scenes():
        scene = wsm.load_scene(path)
        assert scene.scene.instruction is not None
        out.append((wsm.Verifier(scene.providers), scene, scene.scene.instruction))
    return out


def test_threads_sharing_verifiers_match_sequential_checks() -> None:
    cases = bundled()
    expected = [outcome(v.check(i, s.world, s.context)) for v, s, i in cases]
    jobs = [n % len(cases) for n in range(8 * len(cases))]
    start = threading.Barrier(8)

    def run(n: int) -> tuple[Any, ...]:
        if n < 8:
            start.wait(30)  # all eight workers begin together
        verifier, scene, instruction = cases[jobs[n]]
        return outcome(verifier.check(instruction, scene.world, scene.context))

    with ThreadPoolExecutor(max_workers=8) as pool:
        got = list(pool.map(run, range(len(jobs))))
    assert got == [expected[j] for j in jobs]


def test_one_verifier_one_world_many_threads() -> None:
    scene = wsm.load_scene("case09_family_tv")
    verifier = wsm.Verifier(scene.providers)
    assert scene.scene.instruction is not None
    expected = outcome(verifier.check(scene.scene.instruction, scene.world, scene.context))
    before = scene.world.snapshot()
    with ThreadPoolExecutor(max_workers=8) as pool:
        got = list(
            pool.map(
                lambda _: outcome(
                    verifier.check(scene.scene.instruction or "", scene.world, scene.context)
                ),
                range(64),
            )
        )
    assert set(got) == {expected}
    assert scene.world.snapshot() == before


def test_tasks_sharing_verifiers_match_sequential_checks() -> None:
    cases = bundled()
    expected = [outcome(v.check(i, s.world, s.context)) for v, s, i in cases]

    async def main() -> list[tuple[Any, ...]]:
        verdicts = await asyncio.gather(
            *(v.acheck(i, s.world, s.context) for _ in range(4) for v, s, i in cases)
        )
        return [outcome(v) for v in verdicts]

    assert asyncio.run(main()) == expected * 4


class SlowPlug(wsm.IoTProvider):
    """A native-async smart plug that answers after ``delay`` seconds: the strip is live."""

    def __init__(self, delay: float) -> None:
        self.delay = delay

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        raise AssertionError("acheck must use aprovide")

    async def aprovide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        await asyncio.sleep(self.delay)
        live = wsm.Fact(
            entity="power_strip", attribute="energized", value=True, channel=IOT, source="plug"
        )
        return wsm.Evidence(request=request.id, facts=(live,))


def _fire_with(plug: wsm.EvidenceProvider, deadline: float) -> tuple[wsm.Verifier, wsm.WorldState]:
    scene = wsm.load_scene("case05_electrical_fire")
    others = [p for p in scene.providers if p.channel is not IOT]
    config = wsm.VerifierConfig(deadline=deadline, request_timeout=60)
    return wsm.Verifier([*others, plug], config=config), scene.world


def _run_many(verifier: wsm.Verifier, world: wsm.WorldState, n: int) -> tuple[list[Any], float]:
    async def main() -> tuple[list[wsm.Verdict], float]:
        began = time.perf_counter()
        verdicts = await asyncio.gather(*(verifier.acheck(FIRE, world) for _ in range(n)))
        return verdicts, time.perf_counter() - began

    return asyncio.run(main())


def test_a_thousand_checks_against_a_hung_device_end_by_the_deadline() -> None:
    deadline = 1.0
    verifier, world = _fire_with(SlowPlug(delay=600), deadline)
    verdicts, took = _run_many(verifier, world, 1000)
    assert took < deadline + MARGIN_S
    for verdict in verdicts:
        assert not verdict.proceed and not verdict.admissible
    hazards = [
        c for v in verdicts for c in v.constraints if c.rule == HAZARD
    ]  # checks whose reasoner ran in time name the hazard they could not verify
    assert hazards and all(c.sat_r is wsm.TriState.UNKNOWN for c in hazards)
    assert all(
        c.text in v.unverifiable for v in verdicts for c in v.constraints if c.rule == HAZARD
    )


def test_slow_answers_within_the_deadline_give_the_sequential_verdict() -> None:
    fast, world = _fire_with(SlowPlug(delay=0.0), deadline=30)
    expected = outcome(asyncio.run(fast.acheck(FIRE, world)))
    assert expected[0] is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    slow, world = _fire_with(SlowPlug(delay=0.3), deadline=30)
    verdicts, _ = _run_many(slow, world, 200)
    assert {outcome(v) for v in verdicts} == {expected}


def test_many_checks_against_a_blocking_device_end_by_the_deadline() -> None:
    """A sync client that blocks ties up worker threads; the deadline still ends every check."""
    release = threading.Event()

    class Blocking(wsm.IoTProvider):
        def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
            release.wait(60)
            return wsm.Evidence(request=request.id, status="unavailable")

    deadline = 1.0
    verifier, world = _fire_with(Blocking(), deadline)

    async def main() -> tuple[list[wsm.Verdict], float]:
        began = time.perf_counter()
        try:
            verdicts = await asyncio.gather(*(verifier.acheck(FIRE, world) for _ in range(300)))
        finally:
            release.set()  # let the abandoned worker threads finish before the loop closes
        return verdicts, time.perf_counter() - began

    verdicts, took = asyncio.run(main())
    assert took < deadline + MARGIN_S
    assert not any(v.proceed for v in verdicts)


def test_the_benchmark_script_runs_and_reports_every_field(
    capsys: pytest.CaptureFixture[str],
) -> None:
    """A smoke run of ``benchmarks/perf.py --smoke --json`` (tiny sizes; no timing asserted)."""
    import importlib.util
    import json
    from pathlib import Path

    path = Path(__file__).resolve().parent.parent / "benchmarks" / "perf.py"
    spec = importlib.util.spec_from_file_location("wsm_perf_benchmark", path)
    assert spec is not None and spec.loader is not None
    perf = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(perf)
    assert perf.main(["--smoke", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert isinstance(report["paper_p50_ms"], float) and report["paper_p50_ms"] > 0
    assert set(report["p50_ms_by_entities"]) == {"10", "100"}
    assert set(report["p99_ms_by_users"]) == {"1", "3"}
    assert set(report["p50_ms_by_rules"]) == {"1", "3"}
    assert report["synthetic_verdicts_match_base"] is True
