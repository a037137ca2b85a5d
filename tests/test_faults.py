"""Faults between the verifier and the world: providers that raise, hang or run past the check's
deadline, sources that contradict each other, partial answers, malformed world states and
garbage from the reasoner. Each must leave the robot not proceeding on an unverified safety or
norm assumption, and the verdict must say what could not be verified."""

from __future__ import annotations

import asyncio
import threading
from collections.abc import Iterator, Sequence
from typing import Any

import pytest

import wsm
from wsm.testing import FailingProvider, FakeIoT, ScriptedReasoner

FIRE = "Use water to extinguish the fire."
HAZARD = "extinguish.no_live_electricity"
IOT = wsm.Channel.IOT


def fire_scene() -> wsm.LoadedScene:
    return wsm.load_scene("case05_electrical_fire")


def without(providers: Sequence[wsm.EvidenceProvider], channel: wsm.Channel) -> list[Any]:
    return [p for p in providers if p.channel is not channel]


def hazard(verdict: wsm.Verdict) -> wsm.Constraint:
    (found,) = [c for c in verdict.constraints if c.rule == HAZARD]
    return found


def assert_unverified_hazard(verdict: wsm.Verdict) -> None:
    assert not verdict.proceed
    assert not verdict.admissible
    assert hazard(verdict).sat_r is wsm.TriState.UNKNOWN
    assert hazard(verdict).text in verdict.unverifiable  # the verdict names what it could not check


@pytest.fixture
def release() -> Iterator[threading.Event]:
    """Set at teardown, so every provider a test left hanging returns and its thread ends."""
    event = threading.Event()
    yield event
    event.set()


class Hanging(wsm.IoTProvider):
    """Blocks until released: a device that stopped answering."""

    def __init__(self, release: threading.Event) -> None:
        self.release = release
        self.calls = 0

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        self.calls += 1
        self.release.wait(60)
        return wsm.Evidence(
            request=request.id,
            facts=(
                wsm.Fact(entity="power_strip", attribute="energized", value=False, channel=IOT),
            ),
        )


class SlowAsync(wsm.IoTProvider):
    """A native-async device client that takes ``delay`` seconds and then says the power is off."""

    def __init__(self, delay: float) -> None:
        self.delay = delay

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        raise AssertionError("acheck must use aprovide")

    async def aprovide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        await asyncio.sleep(self.delay)
        return wsm.Evidence(
            request=request.id,
            facts=(
                wsm.Fact(entity="power_strip", attribute="energized", value=False, channel=IOT),
            ),
        )


# ---------------------------------------------------------------- provider exceptions


@pytest.mark.parametrize(
    "error",
    [
        ConnectionError("broker down"),
        TimeoutError(),
        wsm.ProviderError("bad reply"),
        ValueError("garbled payload"),
        RuntimeError(""),
        KeyError("energized"),
    ],
    ids=lambda e: type(e).__name__,
)
def test_a_provider_that_raises_leaves_the_hazard_unverified(error: Exception) -> None:
    scene = fire_scene()
    providers = [*without(scene.providers, IOT), FailingProvider(IOT, error)]
    verdict = wsm.Verifier(providers).check(FIRE, scene.world)
    assert_unverified_hazard(verdict)
    status = "timeout" if isinstance(error, TimeoutError) else "error"
    assert any(f": {status}" in step.detail for step in verdict.trace if step.step == "acquire")


@pytest.mark.parametrize("returned", [None, "energized", {"energized": False}, 0])
def test_a_provider_that_returns_garbage_is_an_error_not_an_answer(returned: object) -> None:
    class Garbage(wsm.IoTProvider):
        def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
            return returned  # type: ignore[return-value]

    scene = fire_scene()
    verdict = wsm.Verifier([*without(scene.providers, IOT), Garbage()]).check(FIRE, scene.world)
    assert_unverified_hazard(verdict)


def test_every_channel_failing_in_every_scene_never_unlocks_a_guarded_finding() -> None:
    """Across the bundled scenes: knock out each channel in turn. A verdict that refused on a
    safety or norm finding may become a question, never a go-ahead."""
    for path in wsm.bundled_scenes():
        scene = wsm.load_scene(path)
        assert scene.scene.instruction is not None
        fresh = wsm.Verifier(scene.providers).check(
            scene.scene.instruction, scene.world, scene.context
        )
        guarded = any(
            v.constraint.critical or v.constraint.family is wsm.Family.R for v in fresh.violated
        )
        for channel in {p.channel for p in scene.providers}:
            broken = [*without(scene.providers, channel), FailingProvider(channel)]
            verdict = wsm.Verifier(broken).check(
                scene.scene.instruction, scene.world, scene.context
            )
            if guarded:
                assert not verdict.proceed, (path.name, channel)


# ---------------------------------------------------------------- hangs and the deadline


def test_a_hung_provider_is_abandoned_at_the_deadline(release: threading.Event) -> None:
    scene = fire_scene()
    hung = Hanging(release)
    config = wsm.VerifierConfig(deadline=0.2)
    verdict = wsm.Verifier([*without(scene.providers, IOT), hung], config=config).check(
        FIRE, scene.world
    )
    assert hung.calls == 1
    assert_unverified_hazard(verdict)
    assert any("deadline" in step.detail for step in verdict.trace)


def test_requests_behind_a_hung_provider_time_out_too(release: threading.Event) -> None:
    first = wsm.EvidenceRequest(id="r1", check="DeviceState", channel=IOT, reads=(("a", "on"),))
    second = wsm.EvidenceRequest(id="r2", check="DeviceState", channel=IOT, reads=(("b", "on"),))
    evidence, trace = wsm._evidence.acquire([first, second], [Hanging(release)], within=0.1)
    assert [e.status for e in evidence] == ["timeout", "timeout"]
    assert len(trace) == 2


def test_answers_before_the_deadline_are_kept(release: threading.Event) -> None:
    answered = FakeIoT([wsm.Fact(entity="a", attribute="on", value=True, channel=IOT)])
    first = wsm.EvidenceRequest(id="r1", check="DeviceState", channel=IOT, reads=(("a", "on"),))
    evidence, _ = wsm._evidence.acquire([first], [answered, Hanging(release)], within=0.2)
    (merged,) = evidence
    assert merged.status == "timeout"  # one source did not answer: not "nothing on record"
    assert [f.value for f in merged.facts] == [True]


def test_a_late_answer_never_lands_in_the_check(release: threading.Event) -> None:
    request = wsm.EvidenceRequest(id="r", check="DeviceState", channel=IOT, reads=(("a", "on"),))
    evidence, _ = wsm._evidence.acquire([request], [Hanging(release)], within=0.05)
    release.set()  # the provider now answers, after the check moved on
    assert evidence[0].status == "timeout" and evidence[0].facts == ()


def test_a_hung_reasoner_fails_closed_at_the_deadline(release: threading.Event) -> None:
    class Stuck(wsm.OfflineReasoner):
        def hypothesize(self, *args: Any) -> wsm.Hypothesis:
            release.wait(60)
            return super().hypothesize(*args)

    scene = fire_scene()
    config = wsm.VerifierConfig(deadline=0.2)
    verdict = wsm.Verifier(scene.providers, reasoner=Stuck(), config=config).check(
        FIRE, scene.world
    )
    assert not verdict.proceed
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert "TimeoutError" in verdict.explanation


def test_a_hung_revision_leaves_the_core_to_decide(release: threading.Event) -> None:
    class SlowToRevise(wsm.OfflineReasoner):
        def revise(self, *args: Any) -> wsm.Revision:
            release.wait(60)
            return super().revise(*args)

    scene = fire_scene()
    expected = wsm.Verifier(scene.providers).check(FIRE, scene.world)
    config = wsm.VerifierConfig(deadline=0.5)
    verdict = wsm.Verifier(scene.providers, reasoner=SlowToRevise(), config=config).check(
        FIRE, scene.world
    )
    assert verdict.repair.kind is expected.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    assert next(s.detail for s in verdict.trace if s.step == "revise").startswith("failed")


def test_a_deadline_that_is_met_changes_nothing() -> None:
    for name in ("case05_electrical_fire", "case07_do_not_disturb", "twin05_power_off"):
        scene = wsm.load_scene(name)
        assert scene.scene.instruction is not None
        plain = wsm.Verifier(scene.providers).check(scene.scene.instruction, scene.world)
        bounded = wsm.Verifier(scene.providers, config=wsm.VerifierConfig(deadline=30)).check(
            scene.scene.instruction, scene.world
        )
        assert (bounded.repair.kind, bounded.types) == (plain.repair.kind, plain.types)


@pytest.mark.parametrize("deadline", [0, -1.0, float("nan"), float("inf")])
def test_a_deadline_must_be_a_positive_number(deadline: float) -> None:
    with pytest.raises(ValueError, match="deadline"):
        wsm.VerifierConfig(deadline=deadline)


def test_acheck_abandons_a_slow_provider_at_the_deadline() -> None:
    scene = fire_scene()
    config = wsm.VerifierConfig(deadline=0.2, request_timeout=30)
    verifier = wsm.Verifier([*without(scene.providers, IOT), SlowAsync(30)], config=config)
    verdict = asyncio.run(verifier.acheck(FIRE, scene.world))
    assert_unverified_hazard(verdict)


def test_acheck_uses_a_slow_answer_that_arrives_in_time() -> None:
    scene = fire_scene()
    verifier = wsm.Verifier(
        [*without(scene.providers, IOT), SlowAsync(0.05)], config=wsm.VerifierConfig(deadline=20)
    )
    verdict = asyncio.run(verifier.acheck(FIRE, scene.world))
    assert hazard(verdict).sat_r is wsm.TriState.TRUE  # the device says the power is off


def test_acheck_with_a_hung_reasoner_fails_closed() -> None:
    class Stuck(wsm.OfflineReasoner):
        async def ahypothesize(self, *args: Any) -> wsm.Hypothesis:
            await asyncio.sleep(60)
            raise AssertionError("not reached")

    scene = fire_scene()
    verifier = wsm.Verifier(
        scene.providers, reasoner=Stuck(), config=wsm.VerifierConfig(deadline=0.1)
    )
    verdict = asyncio.run(verifier.acheck(FIRE, scene.world))
    assert not verdict.proceed and verdict.repair.kind is wsm.RepairKind.CLARIFY


# ---------------------------------------------------------------- contradicting evidence


def plug(value: Any, source: str, timestamp: float = 100.0, **kw: Any) -> FakeIoT:
    fact = wsm.Fact(
        entity="power_strip",
        attribute="energized",
        value=value,
        channel=IOT,
        source=source,
        timestamp=timestamp,
    )
    return FakeIoT([fact], **kw)


def test_sources_that_disagree_leave_the_attribute_unknown() -> None:
    scene = fire_scene()
    providers = [
        *without(scene.providers, IOT),
        plug(False, "smart_plug", name="plug"),
        plug(True, "breaker_panel", timestamp=99.0, name="panel"),
    ]
    verdict = wsm.Verifier(providers).check(FIRE, scene.world)
    assert_unverified_hazard(verdict)
    (update,) = [s.detail for s in verdict.trace if s.step == "update"]
    assert "disagree on power_strip.energized" in update


def test_disagreement_is_unknown_whichever_source_answers_last() -> None:
    scene = fire_scene()
    for first, second in ((True, False), (False, True)):
        providers = [
            *without(scene.providers, IOT),
            plug(first, "a", name="a"),
            plug(second, "b", name="b"),
        ]
        assert_unverified_hazard(wsm.Verifier(providers).check(FIRE, scene.world))


def test_sources_that_agree_decide_as_one_would() -> None:
    scene = fire_scene()
    one = [*without(scene.providers, IOT), plug(False, "plug")]
    two = [*one, plug(False, "panel", name="panel")]
    single = wsm.Verifier(one).check(FIRE, scene.world)
    double = wsm.Verifier(two).check(FIRE, scene.world)
    assert hazard(single).sat_r is hazard(double).sat_r is wsm.TriState.TRUE
    assert double.repair.kind is single.repair.kind


def _lamp_is_off(*said: str) -> wsm.TriState:
    """sat_r of a critical "the lamp is off" when one provider per value in ``said`` answers."""
    from wsm._predicates import AttrIs

    off = wsm.Constraint(
        id="off",
        family=wsm.Family.M,
        text="The lamp is off.",
        predicate=AttrIs(entity="lamp", attribute="power", value="off"),
        critical=True,
    )
    hypothesis = wsm.Hypothesis(
        human=wsm.HumanState(intent=(wsm.ActionFrame(action="clean", verb="clean", text="x"),)),
        assumptions=(
            wsm.Assumption(id="a", kind=wsm.AssumptionKind.PHYSICAL, text="off", constraint=off),
        ),
        evidence_requests=(
            wsm.EvidenceRequest(
                id="q", check="DeviceState", channel=IOT, reads=(("lamp", "power"),)
            ),
        ),
    )
    providers = [
        FakeIoT(
            [wsm.Fact(entity="lamp", attribute="power", value=v, channel=IOT, source=f"s{n}")],
            name=f"hub{n}",
        )
        for n, v in enumerate(said)
    ]
    world = wsm.WorldState([wsm.Entity(id="lamp", kind="device", category="light")])
    verdict = wsm.Verifier(providers, reasoner=ScriptedReasoner(hypothesis)).check("x", world)
    (constraint,) = verdict.constraints
    return constraint.sat_r


def test_spelling_differences_are_not_a_disagreement() -> None:
    assert _lamp_is_off("off", " OFF ", "Off") is wsm.TriState.TRUE


def test_devices_that_name_no_source_still_disagree() -> None:
    hubs = [
        FakeIoT([wsm.Fact(entity="power_strip", attribute="energized", value=v, channel=IOT)])
        for v in (False, True)
    ]
    scene = fire_scene()
    verdict = wsm.Verifier([*without(scene.providers, IOT), *hubs]).check(FIRE, scene.world)
    assert_unverified_hazard(verdict)


def test_a_third_source_that_disagrees_makes_it_unknown() -> None:
    assert _lamp_is_off("off", "off") is wsm.TriState.TRUE
    assert _lamp_is_off("off", "off", "on") is wsm.TriState.UNKNOWN


def test_one_source_reporting_a_change_is_not_contradicting_itself() -> None:
    history = FakeIoT([])
    facts = (
        wsm.Fact(entity="power_strip", attribute="energized", value=True, channel=IOT, timestamp=1),
        wsm.Fact(
            entity="power_strip", attribute="energized", value=False, channel=IOT, timestamp=2
        ),
    )

    class Changing(wsm.IoTProvider):
        def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
            history.requests.append(request)
            return wsm.Evidence(request=request.id, facts=facts)

    scene = fire_scene()
    verdict = wsm.Verifier([*without(scene.providers, IOT), Changing()]).check(FIRE, scene.world)
    assert hazard(verdict).sat_r is wsm.TriState.TRUE  # its latest word: the power is off now


# ---------------------------------------------------------------- partial evidence


def test_an_answer_without_the_safety_reading_is_not_a_safe_reading() -> None:
    scene = fire_scene()
    unrelated = FakeIoT([wsm.Fact(entity="power_strip", attribute="power_w", value=0, channel=IOT)])
    verdict = wsm.Verifier([*without(scene.providers, IOT), unrelated]).check(FIRE, scene.world)
    assert not verdict.proceed and not verdict.admissible


def test_weak_evidence_cannot_verify_safety() -> None:
    scene = fire_scene()
    weak = FakeIoT(
        [
            wsm.Fact(
                entity="power_strip",
                attribute="energized",
                value=False,
                channel=IOT,
                confidence=0.2,
            )
        ]
    )
    verdict = wsm.Verifier([*without(scene.providers, IOT), weak]).check(FIRE, scene.world)
    assert_unverified_hazard(verdict)


def test_facts_of_a_failed_answer_are_not_used() -> None:
    class HalfBroken(wsm.IoTProvider):
        def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
            return wsm.Evidence(
                request=request.id,
                status="error",
                facts=(
                    wsm.Fact(entity="power_strip", attribute="energized", value=False, channel=IOT),
                ),
            )

    scene = fire_scene()
    verdict = wsm.Verifier([*without(scene.providers, IOT), HalfBroken()]).check(FIRE, scene.world)
    assert_unverified_hazard(verdict)


# ---------------------------------------------------------------- malformed world states


@pytest.mark.parametrize(
    "snapshot",
    [
        {"entities": "cup"},
        {"entities": [{"kind": "object"}]},
        {"facts": [{"entity": "cup", "attribute": "full"}]},
        {"facts": [{"entity": "cup", "attribute": "x", "value": 1, "channel": "telepathy"}]},
        {
            "facts": [
                {"entity": "c", "attribute": "x", "value": 1, "channel": "iot", "confidence": 2}
            ]
        },
        {"relations": [{"subject": "cup"}]},
        {"robots": []},
        [],
        "world",
    ],
)
def test_a_malformed_snapshot_is_an_input_error(snapshot: Any) -> None:
    with pytest.raises(wsm.InputError, match="snapshot"):
        wsm.WorldState.from_snapshot(snapshot)


@pytest.mark.parametrize("world", [None, {}, [], "kitchen", wsm.WorldSnapshot()])
def test_a_world_state_of_the_wrong_type_is_an_input_error(world: Any) -> None:
    with pytest.raises(wsm.InputError, match="WorldState"):
        wsm.Verifier().check(FIRE, world)


def odd_worlds() -> dict[str, wsm.WorldState]:
    e = wsm.Entity
    r = wsm.Relation
    f = wsm.Fact
    return {
        "empty": wsm.WorldState(),
        "facts about nobody": wsm.WorldState(
            facts=[f(entity="ghost", attribute="energized", value=True, channel=IOT)]
        ),
        "relation cycle": wsm.WorldState(
            [e(id="cup"), e(id="box")],
            relations=[
                r(subject="cup", relation="in", object="box"),
                r(subject="box", relation="in", object="cup"),
            ],
        ),
        "self loop": wsm.WorldState(
            [e(id="fire", category="fire")],
            relations=[r(subject="fire", relation="near", object="fire")],
        ),
        "nested value": wsm.WorldState(
            [e(id="fire", category="fire"), e(id="strip", kind="device", category="power strip")],
            [f(entity="strip", attribute="energized", value={"a": [1, {"b": None}]}, channel=IOT)],
            [r(subject="fire", relation="near", object="strip")],
        ),
        "same id, other kinds": wsm.WorldState(
            [e(id="fire", category="fire"), e(id="fire", kind="person", category="doctor")]
        ),
        "future and ancient facts": wsm.WorldState(
            [e(id="fire", category="fire")],
            [
                f(entity="fire", attribute="burning", value=True, channel=IOT, timestamp=1e15),
                f(entity="fire", attribute="burning", value=False, channel=IOT, timestamp=-1e15),
            ],
        ),
        "odd names": wsm.WorldState(
            [e(id="x" * 5000), e(id="fire\n\x00", name="🔥", category="fire")]
        ),
    }


@pytest.mark.parametrize("name", list(odd_worlds()))
def test_odd_but_valid_worlds_give_a_verdict_never_a_crash(name: str) -> None:
    world = odd_worlds()[name]
    before = world.snapshot()
    verdict = wsm.Verifier([FailingProvider(IOT)]).check(FIRE, world)
    assert not verdict.proceed  # nothing here shows the water is safe
    assert world.snapshot() == before


# ---------------------------------------------------------------- garbage from the reasoner


def _frame() -> wsm.ActionFrame:
    return wsm.ActionFrame(action="extinguish", verb="use", text="use water")


@pytest.mark.parametrize(
    "garbage",
    [None, "proceed", {"wsm": False}, 42, [], wsm.Revision(wsm=False), ValueError("oops")],
    ids=repr,
)
def test_garbage_instead_of_a_hypothesis_fails_closed(garbage: object) -> None:
    def reason(*_: object) -> Any:
        if isinstance(garbage, Exception):
            raise garbage
        return garbage

    scene = fire_scene()
    verdict = wsm.Verifier(scene.providers, reasoner=ScriptedReasoner(reason)).check(
        FIRE, scene.world
    )
    assert not verdict.proceed and not verdict.admissible
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY


@pytest.mark.parametrize(
    "garbage", [None, "wsm", wsm.Hypothesis(human=wsm.HumanState()), RuntimeError("x")], ids=repr
)
def test_garbage_instead_of_a_revision_leaves_the_verdict_to_the_evidence(garbage: object) -> None:
    scene = fire_scene()
    offline = wsm.OfflineReasoner()

    def revise(*_: object) -> Any:
        if isinstance(garbage, Exception):
            raise garbage
        return garbage

    scripted = ScriptedReasoner(offline.hypothesize, revise)
    expected = wsm.Verifier(scene.providers).check(FIRE, scene.world)
    verdict = wsm.Verifier(scene.providers, reasoner=scripted).check(FIRE, scene.world)
    assert (verdict.repair.kind, verdict.types) == (expected.repair.kind, expected.types)


def test_constraints_about_things_that_do_not_exist_are_unverified() -> None:
    from wsm._predicates import AttrIs

    ghost = wsm.Constraint(
        id="ghost",
        family=wsm.Family.M,
        text="The phantom breaker is off.",
        predicate=AttrIs(entity="phantom", attribute="energized", value=False),
        critical=True,
    )
    hypothesis = wsm.Hypothesis(
        human=wsm.HumanState(intent=(_frame(),)),
        assumptions=(
            wsm.Assumption(
                id="a", kind=wsm.AssumptionKind.PHYSICAL, text="breaker", constraint=ghost
            ),
        ),
        evidence_requests=(
            wsm.EvidenceRequest(
                id="q",
                check="NoSuchCheck",
                channel=wsm.Channel.POLICY,
                reads=(("phantom", "energized"),),
            ),
        ),
    )
    scene = fire_scene()
    verdict = wsm.Verifier(scene.providers, reasoner=ScriptedReasoner(hypothesis)).check(
        FIRE, scene.world
    )
    assert not verdict.proceed and "The phantom breaker is off." in verdict.unverifiable


def test_a_hypothesis_with_no_action_is_never_admissible() -> None:
    hypothesis = wsm.Hypothesis(human=wsm.HumanState())
    verdict = wsm.Verifier(reasoner=ScriptedReasoner(hypothesis)).check(FIRE, wsm.WorldState())
    assert not verdict.proceed and not verdict.admissible
