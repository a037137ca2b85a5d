"""CasbinPolicy on the example policy files for the paper's cases 7–10."""

from __future__ import annotations

import os
import sys
from datetime import UTC, datetime
from pathlib import Path

import pytest

import wsm
from wsm.testing import FakeIoT, ScriptedReasoner, StaticPolicy, StaticStakeholders

pytest.importorskip("casbin")

from wsm.backends.casbin_policy import CasbinPolicy

POLICIES = Path(__file__).resolve().parent.parent / "examples" / "policies"
MODEL = POLICIES / "model.conf"


def stakeholders_of(scene: wsm.LoadedScene) -> wsm.StakeholderProvider:
    (found,) = [p for p in scene.providers if isinstance(p, wsm.StakeholderProvider)]
    return found


def with_policy(
    scene: wsm.LoadedScene, policy: CasbinPolicy, *, drop_iot: bool = False
) -> list[wsm.EvidenceProvider]:
    """The scene's providers with its static policy table replaced by ``policy``."""
    kept = [
        p
        for p in scene.providers
        if not isinstance(p, StaticPolicy) and not (drop_iot and isinstance(p, FakeIoT))
    ]
    return [*kept, policy]


def casbin_for(scene: wsm.LoadedScene, csv: Path, domain: str) -> CasbinPolicy:
    policy = CasbinPolicy(MODEL, csv, domain=domain, stakeholders=stakeholders_of(scene))
    policy.setup()
    return policy


def run(scene: wsm.LoadedScene, providers: list[wsm.EvidenceProvider]) -> wsm.Verdict:
    return wsm.Verifier(providers).check(scene.scene.instruction, scene.world, scene.context)


def household_with(tmp_path: Path, *lines: str) -> Path:
    csv = tmp_path / "household.csv"
    csv.write_text((POLICIES / "household.csv").read_text() + "".join(f"{x}\n" for x in lines))
    return csv


def test_case07_no_consent_on_record_asks_permission() -> None:
    scene = wsm.load_scene("case07_do_not_disturb")
    policy = casbin_for(scene, POLICIES / "household.csv", "household")
    verdict = run(scene, with_policy(scene, policy))
    assert verdict.repair.kind is wsm.RepairKind.REQUEST_PERMISSION
    assert any("ConsentRecord(office) -> casbin: answered" in t.detail for t in verdict.trace)


def test_case07_a_verified_occupants_consent_lets_the_robot_in(tmp_path: Path) -> None:
    scene = wsm.load_scene("case07_do_not_disturb")
    csv = household_with(tmp_path, "p3, household, office, entry_consent, granted, colleague")
    verdict = run(scene, with_policy(scene, casbin_for(scene, csv, "household")))
    assert verdict.proceed
    consent = [f for f in verdict.evidence if f.attribute == "entry_consent" and not f.absent]
    assert consent and consent[0].value is True
    assert consent[0].source == "casbin/household consent granted by colleague (resident)"


@pytest.mark.parametrize(
    ("person", "records", "why"),
    [
        ("stranger", [], "identity of stranger is not verified"),
        (
            "kid",
            [("kid", "role", "child"), ("kid", "identity_verified", True)],
            "a child may not consent for office",
        ),
        (
            "claimant",  # says they are a parent; the identity system could not confirm it
            [("claimant", "role", "parent"), ("claimant", "identity_verified", False)],
            "identity of claimant is not verified",
        ),
    ],
)
def test_a_grant_counts_only_from_a_verified_person_whose_role_may_consent(
    tmp_path: Path, person: str, records: list[tuple[str, str, object]], why: str
) -> None:
    scene = wsm.load_scene("case07_do_not_disturb")
    csv = household_with(tmp_path, f"p3, household, office, entry_consent, granted, {person}")
    facts = [
        wsm.Fact(entity=e, attribute=a, value=v, channel=wsm.Channel.STAKEHOLDER, source="id")
        for e, a, v in records
    ]
    people = StaticStakeholders(facts, name="identity")
    policy = CasbinPolicy(MODEL, csv, domain="household", stakeholders=people)
    request = wsm.EvidenceRequest(
        id="r",
        check="ConsentRecord",
        arguments=("office",),
        channel=wsm.Channel.POLICY,
        reads=(("office", "entry_consent"),),
    )
    answer = policy.provide(request)
    assert answer.facts == ()  # nothing that counts: "no consent", never a granted one
    assert why in answer.detail
    verdict = run(scene, [*with_policy(scene, policy)])
    assert verdict.repair.kind is wsm.RepairKind.REQUEST_PERMISSION


def test_a_withdrawal_after_a_grant_wins(tmp_path: Path) -> None:
    scene = wsm.load_scene("case07_do_not_disturb")
    csv = household_with(
        tmp_path,
        "p3, household, office, entry_consent, granted, colleague",
        "p3, household, office, entry_consent, withdrawn, colleague",
    )
    verdict = run(scene, with_policy(scene, casbin_for(scene, csv, "household")))
    assert verdict.repair.kind is wsm.RepairKind.REQUEST_PERMISSION
    assert "entry_consent=false (policy:casbin/household consent withdrawn by colleague)" in (
        verdict.explanation
    )


def test_case08_venue_policy_and_missing_consent_ask_permission() -> None:
    scene = wsm.load_scene("case08_photos_of_strangers")
    policy = casbin_for(scene, POLICIES / "venue.csv", "venue")
    verdict = run(scene, with_policy(scene, policy, drop_iot=True))  # the venue rule from casbin
    assert verdict.repair.kind is wsm.RepairKind.REQUEST_PERMISSION
    assert "square.recording_policy=consent_required (policy:casbin/venue)" in verdict.explanation


def test_case09_household_priority_from_the_policy_file() -> None:
    scene = wsm.load_scene("case09_family_tv")
    verdict = run(
        scene, with_policy(scene, casbin_for(scene, POLICIES / "household.csv", "household"))
    )
    assert verdict.repair.kind is wsm.RepairKind.NEGOTIATE
    assert "the parent's request takes priority" in verdict.repair.message
    priority = [f for f in verdict.evidence if f.attribute == "role_priority"]
    assert priority and priority[0].value == ["parent", "child"]
    assert priority[0].source == "casbin/household"


def test_case10_ward_protocol_escalates() -> None:
    scene = wsm.load_scene("case10_medical_treatment")
    verdict = run(scene, with_policy(scene, casbin_for(scene, POLICIES / "ward.csv", "ward")))
    assert verdict.repair.kind is wsm.RepairKind.ESCALATE
    got = {
        (f.entity, f.attribute): f.value for f in verdict.evidence if f.source.startswith("casbin")
    }
    assert got[("ward_protocol", "role_priority")] == ["doctor", "nurse", "patient"]
    assert got[("ward_protocol", "consent_overrides_priority")] is True
    # the patient's withdrawal, for a rule (or an LLM reasoner) that asks for it
    policy = casbin_for(scene, POLICIES / "ward.csv", "ward")
    request = wsm.EvidenceRequest(
        id="r",
        check="ConsentRecord",
        channel=wsm.Channel.POLICY,
        reads=(("treatment", "patient_consent"),),
    )
    (consent,) = policy.provide(request).facts
    assert consent.value is False
    assert consent.source == "casbin/ward consent withdrawn by patient"


def ask(policy: CasbinPolicy, *reads: tuple[str, str]) -> dict[tuple[str, str], object]:
    request = wsm.EvidenceRequest(id="r", check="Policy", channel=wsm.Channel.POLICY, reads=reads)
    return {(f.entity, f.attribute): f.value for f in policy.provide(request).facts}


def at(hour: int, minute: int = 0) -> float:
    return datetime(2026, 1, 5, hour, minute, tzinfo=UTC).timestamp()


@pytest.mark.parametrize(
    ("when", "active"), [(at(23), True), (at(6, 59), True), (at(7), False), (at(12), False)]
)
def test_quiet_hours_wrap_past_midnight(when: float, active: bool) -> None:
    policy = CasbinPolicy(MODEL, POLICIES / "household.csv", domain="household", clock=lambda: when)
    got = ask(policy, ("household", "quiet_hours_active"), ("household", "quiet_hours"))
    assert got == {
        ("household", "quiet_hours_active"): active,
        ("household", "quiet_hours"): "22:00-07:00",
    }


def test_restricted_areas_and_permissions_by_role_and_domain() -> None:
    household = CasbinPolicy(MODEL, POLICIES / "household.csv", domain="household")
    assert ask(household, ("office", "restricted"), ("bedroom", "restricted")) == {
        ("office", "restricted"): True,
        ("bedroom", "restricted"): False,
    }
    assert household.permits("parent", "office", "consent")  # parent inherits resident
    assert not household.permits("child", "office", "consent")  # deny on restricted_area wins
    assert household.permits("child", "bedroom", "consent")
    ward = CasbinPolicy(MODEL, POLICIES / "ward.csv", domain="ward")
    assert ward.permits("nurse", "medication_room", "enter")
    assert not ward.permits("patient", "medication_room", "enter")
    assert not ward.permits("nurse", "medication_room", "consent")


def test_edits_to_the_policy_file_are_picked_up(tmp_path: Path) -> None:
    csv = household_with(tmp_path)
    policy = CasbinPolicy(MODEL, csv, domain="household")
    assert ask(policy, ("household_rule", "applies_to")) == {("household_rule", "applies_to"): "tv"}
    csv.write_text(csv.read_text().replace("applies_to, tv", "applies_to, radio"))
    stamp = csv.stat().st_mtime + 5
    os.utime(csv, (stamp, stamp))
    assert ask(policy, ("household_rule", "applies_to")) == {
        ("household_rule", "applies_to"): "radio"
    }


def test_a_broken_policy_file_is_a_clear_error_and_fails_closed(tmp_path: Path) -> None:
    broken = tmp_path / "model.conf"
    broken.write_text("[request_definition]\nr = sub, obj\n")
    policy = CasbinPolicy(broken, POLICIES / "household.csv", domain="household")
    with pytest.raises(wsm.ConfigurationError, match="invalid policy"):
        policy.setup()
    scene = wsm.load_scene("case07_do_not_disturb")
    verdict = run(scene, with_policy(scene, policy))
    assert verdict.repair.kind is wsm.RepairKind.REQUEST_PERMISSION
    assert any("casbin: error, 0 facts (invalid policy" in t.detail for t in verdict.trace)
    missing = CasbinPolicy(MODEL, tmp_path / "nope.csv", domain="household")
    with pytest.raises(wsm.ConfigurationError, match="cannot read the policy files"):
        missing.setup()


def test_configuration_is_checked() -> None:
    with pytest.raises(wsm.ConfigurationError, match="domain"):
        CasbinPolicy(MODEL, POLICIES / "household.csv", domain=" ")
    with pytest.raises(wsm.ConfigurationError, match="time zone"):
        CasbinPolicy(MODEL, POLICIES / "household.csv", domain="household", timezone="Mars/Base")
    with pytest.raises(wsm.ConfigurationError, match="StakeholderProvider"):
        CasbinPolicy(
            MODEL,
            POLICIES / "household.csv",
            domain="household",
            stakeholders=FakeIoT(),  # type: ignore[arg-type]
        )


def test_missing_casbin_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "casbin", None)
    with pytest.raises(wsm.MissingExtraError, match=r"wsm\[policy\]"):
        CasbinPolicy(MODEL, POLICIES / "household.csv", domain="household").setup()


def norm_rule(entity: str, attribute: str, text: str) -> wsm.Hypothesis:
    """A reasoner's hypothesis with one critical norm: ``entity.attribute`` is not true."""
    from wsm._predicates import AttrIs, Not

    constraint = wsm.Constraint(
        id="c1",
        family=wsm.Family.R,
        text=text,
        predicate=Not(item=AttrIs(entity=entity, attribute=attribute, value=True)),
        critical=True,
    )
    frame = wsm.ActionFrame(
        action="enter", verb="enter", text="enter", roles={"destination": entity}
    )
    return wsm.Hypothesis(
        human=wsm.HumanState(intent=(frame,)),
        assumptions=(
            wsm.Assumption(
                id="a1", kind=wsm.AssumptionKind.NORMATIVE, text=text, constraint=constraint
            ),
        ),
        evidence_requests=(
            wsm.EvidenceRequest(
                id="e1",
                check="AreaPolicy",
                arguments=(entity,),
                channel=wsm.Channel.POLICY,
                reads=((entity, attribute),),
            ),
        ),
    )


@pytest.mark.parametrize(
    ("entity", "attribute", "when", "blocked"),
    [
        ("office", "restricted", at(12), True),
        ("bedroom", "restricted", at(12), False),
        ("household", "quiet_hours_active", at(23, 30), True),
        ("household", "quiet_hours_active", at(12), False),
    ],
)
def test_restricted_areas_and_quiet_hours_decide_a_rule_that_reads_them(
    entity: str, attribute: str, when: float, blocked: bool
) -> None:
    policy = CasbinPolicy(MODEL, POLICIES / "household.csv", domain="household", clock=lambda: when)
    world = wsm.WorldState([wsm.Entity(id=entity, kind="room", category="room")])
    hypothesis = norm_rule(entity, attribute, f"{entity}.{attribute} is not in force.")
    reasoner = ScriptedReasoner(hypothesis)
    verdict = wsm.Verifier([policy], reasoner=reasoner, clock=lambda: when).check("Go in.", world)
    assert verdict.proceed is not blocked
    if blocked:
        assert verdict.primary_type is wsm.MismatchType.NORM
        assert f"{entity}.{attribute}=true (policy:casbin/household)" in verdict.explanation
