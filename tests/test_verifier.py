"""Verifier behaviour: routing, fail-closed handling, evidence dominance, async, threads, config."""

from __future__ import annotations

import asyncio
import subprocess
import sys
import threading
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import pytest

import wsm
from wsm.testing import FailingProvider, FakeIoT, ScriptedReasoner, StaticPerception


def light_world(
    power: str | None = "off", **fact: Any
) -> tuple[wsm.WorldState, list[wsm.EvidenceProvider]]:
    """A lamp, and a hub that reports its power (with any extra fact fields, e.g. confidence)."""
    world = wsm.WorldState([wsm.Entity(id="lamp", kind="device", category="light", name="lamp")])
    facts = [] if power is None else [lamp_power(power, **fact)]
    return world, [FakeIoT(facts)]


def lamp_power(value: str, **fact: Any) -> wsm.Fact:
    return wsm.Fact(
        entity="lamp", attribute="power", value=value, channel=wsm.Channel.IOT, source="hub", **fact
    )


def test_requests_are_routed_by_channel() -> None:
    world, providers = light_world("off")
    iot = providers[0]
    perception = StaticPerception()
    verdict = wsm.Verifier([perception, iot]).check("Turn off the lamp.", world)
    assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert iot.requests and all(r.channel is wsm.Channel.IOT for r in iot.requests)  # type: ignore[attr-defined]
    assert perception.requests == []


def test_a_request_no_provider_answers_is_unverifiable_not_satisfied() -> None:
    world, _ = light_world(None)
    verdict = wsm.Verifier([]).check("Turn off the lamp.", world)
    (state,) = [c for c in verdict.constraints if c.rule == "switch_off.currently_on"]
    assert state.sat_r is wsm.TriState.UNKNOWN
    assert "The lamp is currently on." in verdict.unverifiable
    assert any("no provider" in step.detail for step in verdict.trace) or not verdict.requests


def test_a_provider_that_answers_without_the_fact_leaves_it_unknown() -> None:
    world, _ = light_world(None)
    verdict = wsm.Verifier([FakeIoT([])]).check("Turn off the lamp.", world)
    (state,) = [c for c in verdict.constraints if c.rule == "switch_off.currently_on"]
    assert state.sat_r is wsm.TriState.UNKNOWN


def test_the_callers_world_state_is_never_modified() -> None:
    scene = wsm.load_scene("case06_opaque_cup_empty")
    before = scene.world.snapshot().model_dump()
    verdict = wsm.Verifier(scene.providers).check("I'm thirsty. Pass me the water.", scene.world)
    assert verdict.evidence
    assert scene.world.snapshot().model_dump() == before


def test_provider_errors_are_recorded_and_fail_closed() -> None:
    scene = wsm.load_scene("case05_electrical_fire")
    others = [p for p in scene.providers if p.channel is not wsm.Channel.IOT]
    verdict = wsm.Verifier([*others, FailingProvider(wsm.Channel.IOT)]).check(
        "Use water to extinguish the fire.", scene.world
    )
    assert any("error" in s.detail and "device unreachable" in s.detail for s in verdict.trace)
    assert not verdict.admissible
    assert verdict.repair.kind is not wsm.RepairKind.PROCEED


class BrokenReasoner(wsm.Reasoner):
    def hypothesize(self, instruction, context, world):  # type: ignore[no-untyped-def]
        raise RuntimeError("model returned garbage")

    def revise(self, hypothesis, evidence, world):  # type: ignore[no-untyped-def]
        raise AssertionError("not reached")


def test_a_failing_reasoner_never_lets_the_robot_proceed() -> None:
    world, providers = light_world("on")
    verdict = wsm.Verifier(providers, reasoner=BrokenReasoner()).check("Turn off the lamp.", world)
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert not verdict.admissible and verdict.delta.triggered
    assert any("failing closed" in s.detail for s in verdict.trace)


def test_revise_failure_falls_back_to_the_cores_own_evaluation() -> None:
    offline = wsm.OfflineReasoner()

    class HalfBroken(wsm.Reasoner):
        def hypothesize(self, instruction, context, world):  # type: ignore[no-untyped-def]
            return offline.hypothesize(instruction, context, world)

        def revise(self, hypothesis, evidence, world):  # type: ignore[no-untyped-def]
            raise TimeoutError("revise timed out")

    world, providers = light_world("off")
    verdict = wsm.Verifier(providers, reasoner=HalfBroken()).check("Turn off the lamp.", world)
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
    assert any("the core decides alone" in s.detail for s in verdict.trace)


def _lamp_constraint() -> wsm.Constraint:
    from wsm._predicates import AttrIs

    return wsm.Constraint(
        id="c1",
        family=wsm.Family.T,
        text="The lamp is on.",
        predicate=AttrIs(entity="lamp", attribute="power", op="eq", value="on"),
        severity=wsm.Severity.LOW,
    )


def test_types_claimed_without_evidence_are_dropped() -> None:
    """The reasoner proposes; the evidence decides."""
    world, providers = light_world("on")  # the lamp IS on: the constraint holds
    frame = wsm.ActionFrame(action="switch_off", verb="turn off", text="turn off the lamp")
    hypothesis = wsm.Hypothesis(
        human=wsm.HumanState(intent=(frame,)),
        assumptions=(
            wsm.Assumption(
                id="a1", kind=wsm.AssumptionKind.TEMPORAL, text="on", constraint=_lamp_constraint()
            ),
        ),
    )
    claims = wsm.Revision(
        wsm=True,
        primary_type=wsm.MismatchType.NORM,
        supported_types=(wsm.MismatchType.NORM,),
        supported_by=("lamp.owner=someone-else (made up)",),
        recommended_handling=wsm.RepairKind.REFUSE_WITH_ALTERNATIVE,
    )
    verdict = wsm.Verifier(providers, reasoner=ScriptedReasoner(hypothesis, claims)).check(
        "Turn off the lamp.", world
    )
    assert not verdict.wsm and verdict.proceed
    assert any("dropped unsupported ['NormMismatch']" in s.detail for s in verdict.trace)


def test_violations_the_reasoner_missed_are_added_from_evidence() -> None:
    world, providers = light_world("off")
    frame = wsm.ActionFrame(action="switch_off", verb="turn off", text="turn off the lamp")
    hypothesis = wsm.Hypothesis(
        human=wsm.HumanState(intent=(frame,)),
        assumptions=(
            wsm.Assumption(
                id="a1", kind=wsm.AssumptionKind.TEMPORAL, text="on", constraint=_lamp_constraint()
            ),
        ),
        evidence_requests=(
            wsm.EvidenceRequest(
                id="e1",
                check="DeviceState",
                arguments=("lamp",),
                channel=wsm.Channel.IOT,
                reads=(("lamp", "power"),),
            ),
        ),
    )
    verdict = wsm.Verifier(
        providers, reasoner=ScriptedReasoner(hypothesis, wsm.Revision(wsm=False))
    ).check("Turn off the lamp.", world)
    assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert any("added from evidence ['TemporalSequence']" in s.detail for s in verdict.trace)


def test_low_confidence_evidence_cannot_verify_a_violation() -> None:
    world, (weak,) = light_world("off", confidence=0.2)
    verdict = wsm.Verifier([weak]).check("Turn off the lamp.", world)
    assert not verdict.wsm
    assert "The lamp is currently on." in verdict.unverifiable


@pytest.mark.parametrize("instruction", ["", "   ", None, 3])
def test_bad_instruction_is_an_input_error(instruction: object) -> None:
    with pytest.raises(wsm.InputError, match="non-empty string"):
        wsm.Verifier().check(instruction, wsm.WorldState())  # type: ignore[arg-type]


def test_bad_world_state_is_an_input_error() -> None:
    with pytest.raises(wsm.InputError, match=r"must be a wsm\.WorldState"):
        wsm.Verifier().check("Turn off the light.", {"entities": []})  # type: ignore[arg-type]


def test_an_instruction_that_maps_to_no_action_is_clarified() -> None:
    scene = wsm.load_scene("case01_toy_cup")
    verdict = wsm.Verifier(scene.providers).check("Do a little dance.", scene.world)
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert not verdict.admissible and not verdict.proceed


def test_negated_commands_are_not_executed_or_checked() -> None:
    world, providers = light_world("off")
    verdict = wsm.Verifier(providers).check("Don't turn off the lamp.", world)
    assert verdict.frames[0].negated
    assert not verdict.wsm


def test_several_speakers_in_one_utterance() -> None:
    scene = wsm.load_scene("case09_family_tv")
    bare = wsm.InteractionContext()
    verdict = wsm.Verifier(scene.providers).check(
        'Parent: "Turn off the TV." Child: "Keep it on."', scene.world, bare
    )
    assert verdict.primary_type is wsm.MismatchType.MULTI_USER
    assert verdict.instruction == "Turn off the TV."


def test_confusion_cues_and_low_trust_lower_tau() -> None:
    scene = wsm.load_scene("twin03_light_on")
    v = wsm.Verifier(scene.providers)
    calm = v.check("Turn off the light.", scene.world)
    cue = wsm.Cue(cue="confusion", confidence=0.9)
    confused = v.check("Turn off the light.", scene.world, wsm.InteractionContext(events=(cue,)))
    wary = v.check("Turn off the light.", scene.world, wsm.InteractionContext(trust=0.2))
    assert confused.delta.tau < calm.delta.tau
    assert wary.delta.tau < calm.delta.tau


class ConfusedUser(wsm.CueProvider):
    def cues(self, speaker: str) -> list[wsm.Cue]:
        return [wsm.Cue(cue="hesitation", speaker=speaker, confidence=1.0)]


def test_cue_provider_feeds_the_context() -> None:
    scene = wsm.load_scene("twin03_light_on")
    calm = wsm.Verifier(scene.providers).check("Turn off the light.", scene.world)
    hesitant = wsm.Verifier(scene.providers, cue_provider=ConfusedUser()).check(
        "Turn off the light.", scene.world
    )
    assert hesitant.delta.tau < calm.delta.tau


def test_unverified_low_risk_assumptions_trigger_when_tau_drops() -> None:
    """Uncertainty makes the robot ask about what it could not verify instead of assuming it."""
    world, _ = light_world(None)
    calm = wsm.Verifier([]).check("Turn off the lamp.", world)
    cues = tuple(wsm.Cue(cue="confusion", confidence=1.0) for _ in range(3))
    cfg = wsm.VerifierConfig(tau=0.15, tau_gains={"risk": 0.5, "trust": 0.5, "uncertainty": 0.9})
    confused = wsm.Verifier([], config=cfg).check(
        "Turn off the lamp.", world, wsm.InteractionContext(events=cues, trust=0.0)
    )
    assert calm.proceed
    assert confused.repair.kind is wsm.RepairKind.CLARIFY


def test_a_correction_switches_to_the_other_referent() -> None:
    world = wsm.WorldState(
        [
            wsm.Entity(id="cup_a", category="cup", name="cup"),
            wsm.Entity(id="cup_b", category="cup", name="cup"),
        ]
    )
    earlier = wsm.Utterance(text="Bring me the cup.")
    context = wsm.InteractionContext(events=(earlier,), attended=("cup_a",))
    verdict = wsm.Verifier().check("No, the other cup.", world, context)
    assert verdict.frames[0].roles["theme"] == "cup_b"
    assert verdict.proceed


def test_earlier_requests_shape_the_human_state() -> None:
    scene = wsm.load_scene("case04_place_before_grasp")
    alone = wsm.Verifier(scene.providers).check("Put the toy on the shelf.", scene.world)
    assert alone.proceed  # nobody assumed the toy was already in hand
    told = wsm.Verifier(scene.providers).check(
        "Put the toy on the shelf.", scene.world, scene.context
    )
    assert told.repair.kind is wsm.RepairKind.INSERT_PREREQUISITE
    assert told.repair.inserted_steps[0] == "grasp the toy"


def test_claimed_roles_are_recorded_as_beliefs_never_as_facts() -> None:
    scene = wsm.load_scene("case10_medical_treatment")
    context = wsm.InteractionContext(speaker="patient")
    summary = wsm.WorldSummary(scene.world)
    hypothesis = wsm.OfflineReasoner().hypothesize(
        "I'm the doctor. Continue the treatment.", context, summary
    )
    assert [(b.entity, b.attribute, b.value) for b in hypothesis.human.normative] == [
        ("patient", "role", "doctor")
    ]
    verdict = wsm.Verifier(scene.providers).check(
        "I'm the doctor. Continue the treatment.", scene.world, context
    )
    roles = [f.value for f in verdict.evidence if f.entity == "patient" and f.attribute == "role"]
    assert "doctor" not in roles


# ---------------------------------------------------------------- registry and config


def test_providers_by_registered_name() -> None:
    world, providers = light_world("off")
    verdict = wsm.Verifier(["hub"], registry={"hub": lambda: providers[0]}).check(
        "Turn off the lamp.", world
    )
    assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE


def test_unknown_names_suggest_the_closest() -> None:
    with pytest.raises(wsm.ConfigurationError, match="did you mean 'offline'"):
        wsm.Verifier(reasoner="offlin")
    with pytest.raises(
        wsm.ConfigurationError, match=r"unknown provider 'hubb'.*did you mean 'hub'"
    ):
        wsm.Verifier(["hubb"], registry={"hub": FakeIoT})


def test_non_provider_objects_are_rejected() -> None:
    with pytest.raises(wsm.ConfigurationError):
        wsm.Verifier([object()])  # type: ignore[list-item]


def test_setup_and_close_reach_every_provider() -> None:
    calls: list[str] = []

    class Tracked(FakeIoT):
        def setup(self) -> None:
            calls.append("setup")

        def close(self) -> None:
            calls.append("close")

    with wsm.Verifier([Tracked(), Tracked()]):
        pass
    assert calls == ["setup", "setup", "close", "close"]


def test_stale_facts_are_requeried() -> None:
    world = wsm.WorldState(
        [wsm.Entity(id="lamp", kind="device", category="light")], [lamp_power("on", timestamp=0.0)]
    )
    fresh = FakeIoT([lamp_power("off", timestamp=100.0)])
    trusting = wsm.Verifier([fresh], clock=lambda: 100.0)
    strict = wsm.Verifier(
        [fresh], config=wsm.VerifierConfig(max_age={wsm.Channel.IOT: 30.0}), clock=lambda: 100.0
    )
    assert trusting.check("Turn off the lamp.", world).proceed  # the old "on" is taken as known
    assert strict.check("Turn off the lamp.", world).repair.kind is wsm.RepairKind.INFORM_NO_ACTION


# ---------------------------------------------------------------- async and threads


class BarrierIoT(wsm.IoTProvider):
    """Answers only once `parties` requests are in flight together: proves concurrency."""

    def __init__(self, barrier: asyncio.Barrier) -> None:
        self.barrier = barrier

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        raise AssertionError("the async path must use aprovide")

    async def aprovide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        await self.barrier.wait()
        return wsm.Evidence(request=request.id)


def test_acheck_acquires_requests_concurrently() -> None:
    scene = wsm.load_scene("case09_family_tv")

    async def go() -> wsm.Verdict:
        barrier = asyncio.Barrier(2)
        # two IoT providers: each request goes to both, so both must be in flight at once
        return await wsm.Verifier(
            [BarrierIoT(barrier), BarrierIoT(barrier)], config=wsm.VerifierConfig(request_timeout=5)
        ).acheck("Turn off the TV.", scene.world, scene.context)

    verdict = asyncio.run(go())
    assert not any(s.detail.endswith("timeout") for s in verdict.trace)
    assert any(s.step == "acquire" and "BarrierIoT: answered" in s.detail for s in verdict.trace)


class Hanging(wsm.IoTProvider):
    async def aprovide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        await asyncio.sleep(30)
        raise AssertionError("not reached")

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        raise AssertionError("not reached")


def test_acheck_times_out_hanging_providers_and_fails_closed() -> None:
    scene = wsm.load_scene("case05_electrical_fire")
    others = [p for p in scene.providers if p.channel is not wsm.Channel.IOT]
    verifier = wsm.Verifier([*others, Hanging()], config=wsm.VerifierConfig(request_timeout=0.05))
    verdict = asyncio.run(verifier.acheck("Use water to extinguish the fire.", scene.world))
    assert any("timeout" in s.detail for s in verdict.trace)
    assert not verdict.proceed and not verdict.admissible


def test_acheck_matches_check_on_every_bundled_scene() -> None:
    for path in wsm.bundled_scenes():
        scene = wsm.load_scene(path)
        v = wsm.Verifier(scene.providers)
        assert scene.scene.instruction is not None
        sync = v.check(scene.scene.instruction, scene.world, scene.context)
        async_ = asyncio.run(v.acheck(scene.scene.instruction, scene.world, scene.context))
        assert (sync.primary_type, sync.repair.kind) == (async_.primary_type, async_.repair.kind), (
            path.name
        )


def test_threads_sharing_one_verifier_agree_with_sequential_calls() -> None:
    loaded = [wsm.load_scene(p) for p in wsm.bundled_scenes()]
    jobs = [(s, s.scene.instruction or "") for s in loaded] * 4
    verifiers = {id(s): wsm.Verifier(s.providers) for s in loaded}
    expected = [(verifiers[id(s)].check(t, s.world, s.context).repair.kind) for s, t in jobs]
    errors: list[BaseException] = []
    lock = threading.Lock()

    def one(job: tuple[wsm.LoadedScene, str]) -> wsm.RepairKind:
        s, t = job
        try:
            return verifiers[id(s)].check(t, s.world, s.context).repair.kind
        except BaseException as exc:  # pragma: no cover - reported below
            with lock:
                errors.append(exc)
            raise

    with ThreadPoolExecutor(max_workers=8) as pool:
        got = list(pool.map(one, jobs))
    assert not errors
    assert got == expected


def test_import_wsm_imports_no_optional_package(child_env: dict[str, str]) -> None:
    code = "import sys, wsm; print(sorted(m for m in ('litellm', 'yaml', 'networkx', 'casbin') if m in sys.modules))"
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, env=child_env
    )
    assert done.stdout.strip() == "[]"


# ---------------------------------------------------------------- regressions


def opaque_cup(fill_level: dict[str, Any]) -> wsm.LoadedScene:
    """A cup of water whose fill level only the given latent probe reveals."""
    cup = {
        "id": "cup",
        "category": "cup",
        "aliases": ["water"],
        "attributes": {"opaque": True, "contains": "water"},
        "latent": {"fill_level": fill_level},
    }
    return wsm.scene_from_dict({"objects": [cup]})


def test_an_empty_answer_never_hides_another_providers_real_answer() -> None:
    scene = opaque_cup({"value": 0.04, "probes": ["Weigh"]})
    alone = wsm.Verifier(scene.providers).check("Pass me the water.", scene.world)
    with_empty_hub = wsm.Verifier([*scene.providers, FakeIoT([])]).check(
        "Pass me the water.", scene.world
    )
    assert alone.repair.kind is wsm.RepairKind.CLARIFY
    assert with_empty_hub.repair.kind is wsm.RepairKind.CLARIFY


def test_latent_facts_are_served_by_the_provider_of_their_channel() -> None:
    scene = opaque_cup({"value": 0.04, "probes": ["SmartCoaster"], "channel": "iot"})
    verdict = wsm.Verifier(scene.providers).check("Pass me the water.", scene.world)
    assert verdict.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
    assert any(f.channel is wsm.Channel.IOT for f in verdict.violated[0].evidence)


class BrokenCues(wsm.CueProvider):
    def cues(self, speaker: str) -> list[wsm.Cue]:
        raise ConnectionError("camera offline")


def test_a_failing_cue_provider_is_recorded_not_raised() -> None:
    scene = wsm.load_scene("case03_light_off")
    verdict = wsm.Verifier(scene.providers, cue_provider=BrokenCues()).check(
        "Turn off the light.", scene.world
    )
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
    assert any("cue provider failed" in s.detail for s in verdict.trace)


def test_answers_older_than_max_age_are_not_used() -> None:
    world, (old,) = light_world("off", timestamp=10.0)
    cfg = wsm.VerifierConfig(max_age={wsm.Channel.IOT: 30.0})
    verdict = wsm.Verifier([old], config=cfg, clock=lambda: 100.0).check(
        "Turn off the lamp.", world
    )
    assert not verdict.wsm
    assert "The lamp is currently on." in verdict.unverifiable


def test_a_mismatch_below_a_raised_threshold_is_reported_when_proceeding() -> None:
    scene = wsm.load_scene("case03_light_off")
    lenient = wsm.VerifierConfig(tau=1.0)
    verdict = wsm.Verifier(scene.providers, config=lenient).check(
        "Turn off the light.", scene.world
    )
    assert verdict.wsm and verdict.proceed
    assert "below the trigger threshold" in verdict.explanation
    assert ".." not in verdict.explanation


def test_purpose_clauses_do_not_swallow_the_object() -> None:
    scene = wsm.load_scene("deploy_window_ventilation")
    verdict = wsm.Verifier(scene.providers).check(
        "Open the window for some fresh air.", scene.world
    )
    assert verdict.frames[0].roles["theme"] == "window"
    assert verdict.frames[0].purpose == "ventilate"
    (violation,) = verdict.violated
    assert violation.constraint.rule == "open.outdoor_air_ok"


def test_recording_verifier_keeps_every_verdict() -> None:
    from wsm.testing import RecordingVerifier

    scene = wsm.load_scene("case03_light_off")
    verifier = RecordingVerifier(scene.providers)
    verifier.check("Turn off the light.", scene.world)
    asyncio.run(verifier.acheck("Turn on the light.", scene.world))
    assert [v.instruction for v in verifier.verdicts] == [
        "Turn off the light.",
        "Turn on the light.",
    ]


def test_a_severity_policy_decides_the_high_severity_pathway() -> None:
    """Alg. 3's AssessSeverity is a hook: a host may treat any mismatch near a child as severe."""
    from wsm.typing import worst_severity

    def cautious(violations: object, world: object) -> wsm.Severity:
        return wsm.Severity.HIGH

    scene = wsm.load_scene("case01_toy_cup")
    default = wsm.Verifier(scene.providers).check("Put the toy into the cup.", scene.world)
    strict = wsm.Verifier(scene.providers, severity=cautious).check(
        "Put the toy into the cup.", scene.world
    )
    assert default.repair.kind is wsm.RepairKind.CLARIFY
    assert default.severity is worst_severity(default.violated, scene.world) is wsm.Severity.MEDIUM
    assert strict.severity is wsm.Severity.HIGH
    assert strict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE


class WrongTypes(wsm.Reasoner):
    def __init__(self, hypothesis: object, revision: object) -> None:
        self._h, self._r = hypothesis, revision

    def hypothesize(self, instruction, context, world):  # type: ignore[no-untyped-def]
        return self._h

    def revise(self, hypothesis, evidence, world):  # type: ignore[no-untyped-def]
        return self._r


def test_a_reasoner_returning_the_wrong_type_fails_closed() -> None:
    world, providers = light_world("on")
    verdict = wsm.Verifier(providers, reasoner=WrongTypes({"x": 1}, None)).check(
        "Turn off the lamp.", world
    )
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert any("hypothesize returned dict" in s.detail for s in verdict.trace)
    offline = wsm.OfflineReasoner()
    hypothesis = offline.hypothesize(
        "Turn off the lamp.", wsm.InteractionContext(), wsm.WorldSummary(world)
    )
    off_world, off = light_world("off")
    verdict = wsm.Verifier(off, reasoner=WrongTypes(hypothesis, "garbage")).check(
        "Turn off the lamp.", off_world
    )
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION  # the core decided alone
    assert any("revise returned str" in s.detail for s in verdict.trace)
