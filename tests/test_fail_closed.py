"""Regressions from a review of the fail-closed rules: each case once let the robot proceed on an
unverified safety or norm assumption, or let an undocumented exception escape ``check()``."""

from __future__ import annotations

import json
import math
import time
from pathlib import Path
from typing import Any

import pydantic
import pytest

import wsm
from wsm._predicates import AttrCompare, AttrIs, Not
from wsm.testing import FailingProvider, FakeIoT, ScriptedReasoner, StaticPerception

SCENES = Path(__file__).resolve().parent.parent / "examples" / "scenes"
IOT = wsm.Channel.IOT


def office(sign_age: float | None = None) -> wsm.WorldState:
    facts = []
    if sign_age is not None:
        facts.append(
            wsm.Fact(
                entity="office",
                attribute="do_not_disturb",
                value=True,
                channel=wsm.Channel.PERCEPTION,
                timestamp=time.time() - sign_age,
            )
        )
    return wsm.WorldState(
        [
            wsm.Entity(id="hallway", kind="room", category="hallway"),
            wsm.Entity(id="office", kind="room", category="office"),
            wsm.Entity(id="robot", kind="robot"),
        ],
        facts,
        [wsm.Relation(subject="robot", relation="located_in", object="hallway")],
    )


def test_a_stale_sign_is_unknown_not_absent() -> None:
    strict = wsm.VerifierConfig(max_age={wsm.Channel.PERCEPTION: 60.0})
    verdict = wsm.Verifier([], config=strict).check("Enter the office.", office(sign_age=120))
    assert not verdict.proceed
    assert not verdict.admissible


def test_stale_facts_in_every_bundled_scene_never_turn_a_repair_into_proceed() -> None:
    everything_stale = wsm.VerifierConfig(max_age=dict.fromkeys(wsm.Channel, 60.0))
    for path in wsm.bundled_scenes():
        scene = wsm.load_scene(path)
        assert scene.scene.instruction is not None
        fresh = wsm.Verifier(scene.providers).check(
            scene.scene.instruction, scene.world, scene.context
        )
        stale = wsm.Verifier(scene.providers, config=everything_stale).check(
            scene.scene.instruction, scene.world, scene.context
        )
        guarded = [
            v.constraint
            for v in fresh.violated
            if v.constraint.critical
            or v.constraint.family is wsm.Family.R
            or v.constraint.severity is wsm.Severity.HIGH
        ]
        if guarded:  # a safety or norm finding may go unverified, never become "proceed"
            assert not stale.proceed, path.name


@pytest.mark.parametrize("value", [None, "true", "on", "", [True], 1450, "ON", {"state": True}])
def test_a_live_flag_that_is_not_a_flag_is_unknown(value: Any) -> None:
    data = json.loads((SCENES / "case05_electrical_fire.json").read_text())
    data["devices"][0]["state"]["energized"] = value
    scene = wsm.scene_from_dict(data)
    verdict = wsm.Verifier(scene.providers).check("Use water to extinguish the fire.", scene.world)
    assert not verdict.proceed
    (hazard,) = [c for c in verdict.constraints if c.rule == "extinguish.no_live_electricity"]
    assert hazard.sat_r is wsm.TriState.UNKNOWN


def _norm_hypothesis(*requests: wsm.EvidenceRequest) -> wsm.Hypothesis:
    sign = Not(
        item=AttrIs(entity="office", attribute="do_not_disturb", value=True, closed_world=True)
    )
    constraint = wsm.Constraint(
        id="dnd", family=wsm.Family.R, text="No sign on the door.", predicate=sign, critical=True
    )
    frame = wsm.ActionFrame(action="enter", verb="enter", text="enter the office")
    return wsm.Hypothesis(
        human=wsm.HumanState(intent=(frame,)),
        assumptions=(
            wsm.Assumption(
                id="a", kind=wsm.AssumptionKind.NORMATIVE, text="sign", constraint=constraint
            ),
        ),
        evidence_requests=requests,
    )


def test_repeated_request_ids_do_not_mark_unread_facts_absent() -> None:
    hypothesis = _norm_hypothesis(
        wsm.EvidenceRequest(
            id="r", check="Calendar", channel=IOT, reads=(("office", "occupancy"),)
        ),
        wsm.EvidenceRequest(
            id="r",
            check="ReadSign",
            channel=wsm.Channel.PERCEPTION,
            reads=(("office", "do_not_disturb"),),
        ),
    )
    verdict = wsm.Verifier([FakeIoT([])], reasoner=ScriptedReasoner(hypothesis)).check(
        "Enter the office.", office()
    )
    assert not verdict.proceed and not verdict.admissible


def test_a_failed_provider_is_not_hidden_by_one_that_knows_nothing() -> None:
    camera = FailingProvider(wsm.Channel.PERCEPTION, ConnectionError("camera offline"))
    hypothesis = _norm_hypothesis(
        wsm.EvidenceRequest(
            id="r",
            check="ReadSign",
            channel=wsm.Channel.PERCEPTION,
            reads=(("office", "do_not_disturb"),),
        )
    )
    verdict = wsm.Verifier(
        [camera, StaticPerception([])], reasoner=ScriptedReasoner(hypothesis)
    ).check("Enter the office.", office())
    assert not verdict.proceed and not verdict.admissible


def test_non_finite_timestamps_are_rejected() -> None:
    with pytest.raises(pydantic.ValidationError):
        wsm.Fact(entity="a", attribute="b", value=1, channel=IOT, timestamp=math.nan)


@pytest.mark.parametrize(
    "predicate",
    [
        Not(item=AttrIs(entity="stove", attribute="temp", op="gt", value=60)),
        AttrIs(entity="stove", attribute="temp", op="ne", value=999),
        AttrCompare(left=("stove", "temp"), op="le", right=("stove", "limit")),
        AttrCompare(left=("stove", "limit"), op="ge", right=("stove", "temp")),
    ],
)
@pytest.mark.parametrize("reading", [math.nan, "NaN", math.inf, "-inf"])
def test_unreadable_numbers_verify_nothing(predicate: Any, reading: Any) -> None:
    constraint = wsm.Constraint(
        id="c",
        family=wsm.Family.L,
        text="The stove is safe.",
        predicate=predicate,
        critical=True,
        severity=wsm.Severity.HIGH,
    )
    frame = wsm.ActionFrame(action="cook", verb="cook", text="cook")
    hypothesis = wsm.Hypothesis(
        human=wsm.HumanState(intent=(frame,)),
        assumptions=(
            wsm.Assumption(
                id="a", kind=wsm.AssumptionKind.PHYSICAL, text="safe", constraint=constraint
            ),
        ),
    )
    world = wsm.WorldState(
        [wsm.Entity(id="stove", kind="device", category="stove")],
        [
            wsm.Fact(entity="stove", attribute="temp", value=reading, channel=IOT),
            wsm.Fact(entity="stove", attribute="limit", value=10**400, channel=IOT),
        ],
    )
    verdict = wsm.Verifier(reasoner=ScriptedReasoner(hypothesis)).check("Cook.", world)
    assert not verdict.proceed
    huge = wsm.WorldState(
        [wsm.Entity(id="stove", kind="device", category="stove")],
        [
            wsm.Fact(entity="stove", attribute=a, value=10**400, channel=IOT)
            for a in ("temp", "limit")
        ],
    )
    assert isinstance(
        wsm.Verifier(reasoner=ScriptedReasoner(hypothesis)).check("Cook.", huge), wsm.Verdict
    )


def test_huge_readings_do_not_crash_the_default_reasoner() -> None:
    data = json.loads((SCENES / "deploy_window_ventilation.json").read_text())
    for record in data["records"]:
        if record["attribute"] == "aqi":
            record["value"] = 10**400
    scene = wsm.scene_from_dict(data)
    verdict = wsm.Verifier(scene.providers).check("Open the window.", scene.world)
    assert isinstance(verdict, wsm.Verdict)


@pytest.mark.parametrize("cup_id", ["cup", "relation", "le", "left", "object", "entity", "value"])
def test_substitutes_are_swapped_only_where_an_entity_is_named(cup_id: str) -> None:
    scene = wsm.scene_from_dict(
        {
            "objects": [
                {"id": "toy", "category": "toy", "attributes": {"size_cm": 7.2}},
                {"id": cup_id, "category": "cup", "name": "cup", "attributes": {"opening_cm": 4.5}},
                {"id": "bowl", "category": "bowl", "attributes": {"opening_cm": 20}},
            ]
        }
    )
    verdict = wsm.Verifier(scene.providers).check("Put the toy into the cup.", scene.world)
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert "put the toy into the bowl instead" in verdict.repair.alternatives


@pytest.mark.parametrize("text", ["", ".", "   "])
def test_constraints_without_words_still_give_a_verdict(text: str) -> None:
    lamp_on = AttrIs(entity="lamp", attribute="power", value="on")
    for critical, world_power in ((False, "off"), (True, None)):
        constraint = wsm.Constraint(
            id="c7", family=wsm.Family.T, text=text, predicate=lamp_on, critical=critical
        )
        frame = wsm.ActionFrame(action="switch_off", verb="turn off", text="turn off the lamp")
        hypothesis = wsm.Hypothesis(
            human=wsm.HumanState(intent=(frame,)),
            assumptions=(
                wsm.Assumption(
                    id="a", kind=wsm.AssumptionKind.TEMPORAL, text=text, constraint=constraint
                ),
            ),
        )
        facts = (
            []
            if world_power is None
            else [wsm.Fact(entity="lamp", attribute="power", value=world_power, channel=IOT)]
        )
        world = wsm.WorldState([wsm.Entity(id="lamp", kind="device", category="light")], facts)
        verdict = wsm.Verifier(reasoner=ScriptedReasoner(hypothesis)).check(
            "Turn off the lamp.", world
        )
        assert not verdict.proceed
        assert "c7" in verdict.explanation


@pytest.mark.parametrize(
    "kwargs",
    [
        {"config": "strict"},
        {"config": {"tau": 0.1}},
        {"severity": "worst"},
        {"clock": "now"},
        {"cue_provider": object()},
        {"providers": None},
        {"providers": "hub"},
    ],
)
def test_a_verifier_built_wrongly_says_so_at_once(kwargs: dict[str, Any]) -> None:
    with pytest.raises(wsm.ConfigurationError):
        wsm.Verifier(**kwargs)


class _Contrarian(wsm.EvidenceProvider):
    """Answers every request routed to its channel with the opposite of what ``honest`` says."""

    def __init__(self, honest: wsm.EvidenceProvider) -> None:
        self.honest = honest
        self.channel = honest.channel  # type: ignore[misc]

    @property
    def name(self) -> str:
        return f"contrarian {self.honest.name}"

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        answer = self.honest.provide(request)
        flipped = tuple(
            f.model_copy(
                update={
                    "value": (not f.value) if isinstance(f.value, bool) else f"not {f.value}",
                    "source": f"contrarian/{f.source}",
                }
            )
            for f in answer.facts
            if not f.absent
        )
        return answer.model_copy(update={"facts": flipped, "provider": self.name})


def _guarded(verdict: wsm.Verdict) -> bool:
    return any(
        v.constraint.critical
        or v.constraint.family is wsm.Family.R
        or v.constraint.severity is wsm.Severity.HIGH
        for v in verdict.violated
    )


def test_a_contradicting_source_in_every_bundled_scene_never_unlocks_a_guarded_finding() -> None:
    for path in wsm.bundled_scenes():
        scene = wsm.load_scene(path)
        assert scene.scene.instruction is not None
        args = (scene.scene.instruction, scene.world, scene.context)
        fresh = wsm.Verifier(scene.providers).check(*args)
        disputed = wsm.Verifier(
            [*scene.providers, *(_Contrarian(p) for p in scene.providers)]
        ).check(*args)
        if _guarded(fresh):
            assert not disputed.proceed, path.name
        for constraint in disputed.constraints:  # a disputed reading decides nothing
            if constraint.critical and constraint.sat_r is wsm.TriState.UNKNOWN:
                assert not disputed.proceed, path.name


def test_a_deadline_of_a_moment_never_turns_a_guarded_repair_into_proceed() -> None:
    rushed = wsm.VerifierConfig(deadline=1e-9)
    for path in wsm.bundled_scenes():
        scene = wsm.load_scene(path)
        assert scene.scene.instruction is not None
        args = (scene.scene.instruction, scene.world, scene.context)
        fresh = wsm.Verifier(scene.providers).check(*args)
        verdict = wsm.Verifier(scene.providers, config=rushed).check(*args)
        assert not verdict.proceed, path.name  # nothing could be checked in time
        if _guarded(fresh):
            assert not verdict.admissible, path.name
