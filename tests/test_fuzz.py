"""Property-based fuzzing of whole checks: arbitrary world states (ill-typed device values,
cycles, dangling references) and arbitrary instructions (templates, overrides, raw unicode).

No exception other than the documented :class:`wsm.InputError` escapes ``check()``, and the core
invariants of a verdict hold whatever the input.
"""

from __future__ import annotations

import asyncio
from typing import Any

from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import household_worlds, instructions, observed_channels, wild_values

import wsm
from wsm._text import canonical_text
from wsm.testing import FailingProvider, FakeIoT, StaticPerception, StaticPolicy

FUZZ = settings(max_examples=40, deadline=None)
VERIFIER = wsm.Verifier()


def providers_for(facts: list[wsm.Fact], failing: wsm.Channel | None) -> list[Any]:
    """Table providers answering with ``facts``; one channel's provider raises instead."""
    out: list[Any] = []
    for cls in (FakeIoT, StaticPerception, StaticPolicy):
        if cls.channel is failing:
            out.append(FailingProvider(failing))
        else:
            out.append(cls([f for f in facts if f.channel is cls.channel]))
    return out


def check_or_input_error(
    verifier: wsm.Verifier, instruction: str, world: wsm.WorldState
) -> wsm.Verdict | None:
    try:
        return verifier.check(instruction, world)
    except wsm.InputError:
        limit = verifier.config.max_instruction_chars
        assert not canonical_text(instruction).strip() or len(instruction) > limit
        return None


def assert_invariants(verdict: wsm.Verdict) -> None:
    d = verdict.delta
    assert 0.0 <= d.total <= 1.0
    assert d.triggered == (d.total > d.tau or not d.admissible)
    assert verdict.wsm == bool(verdict.violated)
    assert verdict.primary_type == (verdict.types[0] if verdict.types else None)
    assert all(v.evidence for v in verdict.violated)  # every finding cites what falsified it
    if verdict.proceed:
        assert verdict.admissible and not verdict.wsm and verdict.frames
        assert all(c.sat_r is wsm.TriState.TRUE for c in verdict.constraints if c.critical)
    for c in verdict.constraints:
        if c.critical and c.sat_h is wsm.TriState.TRUE and c.sat_r is wsm.TriState.UNKNOWN:
            assert not verdict.proceed
            assert c.text in verdict.unverifiable
    if not verdict.admissible:
        assert verdict.repair.kind is not wsm.RepairKind.PROCEED


@FUZZ
@given(instructions, household_worlds())
def test_check_returns_a_verdict_or_an_input_error(instruction: str, world: wsm.WorldState) -> None:
    before = world.snapshot()
    verdict = check_or_input_error(VERIFIER, instruction, world)
    if verdict is not None:
        assert_invariants(verdict)
    assert world.snapshot() == before  # a check never writes to the caller's world


@FUZZ
@given(
    instructions,
    household_worlds(),
    st.lists(
        st.builds(
            wsm.Fact,
            entity=st.sampled_from(("cup", "strip", "lamp", "fire", "office", "alice", "tv")),
            attribute=st.sampled_from(("energized", "power", "do_not_disturb", "consent", "full")),
            value=wild_values,
            channel=observed_channels,
            confidence=st.floats(0.0, 1.0),
        ),
        max_size=8,
    ),
    st.none() | st.sampled_from((wsm.Channel.IOT, wsm.Channel.PERCEPTION, wsm.Channel.POLICY)),
)
def test_invariants_hold_whatever_the_providers_say(
    instruction: str, world: wsm.WorldState, said: list[wsm.Fact], failing: wsm.Channel | None
) -> None:
    verifier = wsm.Verifier(providers_for(said, failing))
    verdict = check_or_input_error(verifier, instruction, world)
    if verdict is not None:
        assert_invariants(verdict)


@settings(max_examples=15, deadline=None)
@given(st.sampled_from([p.stem for p in wsm.bundled_scenes()]), instructions)
def test_bundled_scenes_survive_any_instruction(name: str, instruction: str) -> None:
    scene = wsm.load_scene(name)
    verdict = check_or_input_error(wsm.Verifier(scene.providers), instruction, scene.world)
    if verdict is not None:
        assert_invariants(verdict)


@settings(max_examples=15, deadline=None)
@given(instructions, household_worlds())
def test_acheck_agrees_with_check(instruction: str, world: wsm.WorldState) -> None:
    sync = check_or_input_error(VERIFIER, instruction, world)
    if sync is None:
        return
    verdict = asyncio.run(VERIFIER.acheck(instruction, world))
    assert (verdict.repair.kind, verdict.types, verdict.admissible) == (
        sync.repair.kind,
        sync.types,
        sync.admissible,
    )


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=60))
def test_canonical_text_is_idempotent_and_keeps_plain_ascii(text: str) -> None:
    once = canonical_text(text)
    assert canonical_text(once) == once
    if text.isascii():
        assert once == text
