"""Freshness: every digital fact has a timestamp, every source a maximum age; a stale or missing
fact is unverifiable and never lets a safety or norm assumption pass."""

from __future__ import annotations

from datetime import UTC, datetime

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wsm
from wsm.backends._freshness import aged, parse_time, reason_of, unverifiable
from wsm.testing import FakeIoT, StaticPolicy

FIRE = "Use water to extinguish the fire."


def fire_check(age: float, config: wsm.VerifierConfig, *, pushed: bool = False) -> wsm.Verdict:
    """Case 5 with the smart plug's reading ``age`` seconds old (scene time is 0)."""
    scene = wsm.load_scene("case05_electrical_fire")
    providers = scene.providers
    if pushed:  # the reading is already in W_r (pushed by a live provider) and no hub answers
        for fact in (
            scene.providers[1]
            .provide(  # the scene IoT table
                wsm.EvidenceRequest(
                    id="x", check="DeviceState", channel=wsm.Channel.IOT, arguments=("power_strip",)
                )
            )
            .facts
        ):
            scene.world.observe(fact)
        providers = [p for p in scene.providers if not isinstance(p, FakeIoT)]
    verifier = wsm.Verifier(providers, config=config, clock=lambda: age)
    return verifier.check(FIRE, scene.world, scene.context)


@pytest.mark.parametrize("pushed", [False, True])
def test_a_per_source_limit_makes_an_old_safety_reading_unverifiable(pushed: bool) -> None:
    config = wsm.VerifierConfig(source_max_age={"smart_plug/": 60})
    fresh = fire_check(30, config, pushed=pushed)
    assert fresh.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    stale = fire_check(600, config, pushed=pushed)
    assert not stale.proceed
    assert not stale.admissible
    assert any("no live electrical source" in text for text in stale.unverifiable)
    assert "power_strip.energized=true" not in stale.explanation  # the old reading is not cited


def test_the_longest_source_prefix_wins_over_the_channel_limit() -> None:
    config = wsm.VerifierConfig(
        max_age={wsm.Channel.IOT: 10}, source_max_age={"smart": 1, "smart_plug/kitchen": 900}
    )
    assert fire_check(600, config).repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    tighter = wsm.VerifierConfig(max_age={wsm.Channel.IOT: 900}, source_max_age={"smart": 1})
    assert not fire_check(600, tighter).admissible


@settings(max_examples=25, deadline=None)
@given(
    age=st.floats(min_value=0, max_value=10_000, allow_nan=False),
    limit=st.floats(min_value=1, max_value=5_000, allow_nan=False),
)
def test_property_a_stale_safety_fact_never_lets_the_robot_proceed(
    age: float, limit: float
) -> None:
    verdict = fire_check(age, wsm.VerifierConfig(source_max_age={"smart_plug/": limit}))
    assert not verdict.proceed
    if age > limit:
        assert not verdict.admissible and verdict.unverifiable
    else:
        assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE


def test_a_stale_consent_grant_does_not_count() -> None:
    grant = wsm.Fact(
        entity="office",
        attribute="entry_consent",
        value=True,
        channel=wsm.Channel.POLICY,
        source="consent_db/office",
        timestamp=0.0,
    )
    case07 = wsm.load_scene("case07_do_not_disturb")  # the sign is up: only consent lets it in
    providers = [p for p in case07.providers if not isinstance(p, StaticPolicy)]
    providers.append(StaticPolicy([grant], name="consent db"))
    config = wsm.VerifierConfig(source_max_age={"consent_db/": 3600})
    fresh = wsm.Verifier(providers, config=config, clock=lambda: 60.0)
    assert fresh.check(case07.scene.instruction, case07.world, case07.context).proceed
    stale = wsm.Verifier(providers, config=config, clock=lambda: 7200.0)
    verdict = stale.check(case07.scene.instruction, case07.world, case07.context)
    assert verdict.repair.kind is wsm.RepairKind.REQUEST_PERMISSION


def test_an_unverifiable_marker_is_unknown_even_for_closed_world_conditions() -> None:
    """A provider's marker must not read as "nothing on record" (= no sign, no consent)."""
    case07 = wsm.load_scene("twin07_no_sign")
    marker = unverifiable(
        "office",
        "do_not_disturb",
        channel=wsm.Channel.PERCEPTION,
        source="door_camera",
        reason="camera offline",
        timestamp=1.0,
    )
    camera = next(p for p in case07.providers if isinstance(p, wsm.PerceptionProvider))

    class OfflineCamera(wsm.PerceptionProvider):
        def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
            if request.check == "ReadSign":
                return wsm.Evidence(request=request.id, facts=(marker,))
            return camera.provide(request)

    providers = [p for p in case07.providers if p is not camera] + [OfflineCamera()]
    world = wsm.WorldState(case07.world.entities())
    for fact in case07.world.facts():
        if fact.attribute != "do_not_disturb":
            world.observe(fact)
    for relation in case07.world.relations():
        world.relate(relation)
    verdict = wsm.Verifier(providers).check(case07.scene.instruction, world, case07.context)
    assert not verdict.proceed  # the sign could not be read: ask, do not walk in
    assert verdict.unverifiable


def test_aged_keeps_fresh_facts_and_marks_old_and_future_ones() -> None:
    fact = wsm.Fact(entity="a", attribute="b", value=1, channel=wsm.Channel.IOT, timestamp=100)
    assert aged(fact, now=130, max_age=60) is fact
    assert aged(fact, now=130, max_age=None) is fact
    old = aged(fact, now=200, max_age=60)
    assert old.absent and old.stale and old.value is None and old.timestamp == 200
    assert reason_of(old) == "stale: 100 s old, limit 60 s"
    assert aged(fact, now=0, max_age=60).stale  # a clock 100 s ahead cannot vouch for "now"


@pytest.mark.parametrize(
    ("raw", "expected"),
    [
        ("2026-01-05T10:00:00+00:00", datetime(2026, 1, 5, 10, tzinfo=UTC).timestamp()),
        (
            "2026-01-05T10:00:00.123456Z",
            datetime(2026, 1, 5, 10, tzinfo=UTC).timestamp() + 0.123456,
        ),
        (1_767_607_200, 1_767_607_200.0),
        (1_767_607_200_000, 1_767_607_200.0),  # Zigbee2MQTT's epoch milliseconds
        ("2026-01-05T10:00:00", None),  # no zone: cannot be placed on the epoch
        ("yesterday", None),
        (None, None),
        (True, None),
        (float("nan"), None),
        (-5, None),
    ],
)
def test_parse_time(raw: object, expected: float | None) -> None:
    got = parse_time(raw)
    assert got == pytest.approx(expected) if expected is not None else got is None
