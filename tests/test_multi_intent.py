"""Several commands in one utterance, negation, and safe counter-instructions."""

from __future__ import annotations

import wsm

IL = wsm.MismatchType.INSTRUCTION_LOGIC


def _kitchen(stove: str = "on", tap: str = "off") -> wsm.LoadedScene:
    return wsm.scene_from_dict(
        {
            "objects": [
                {"id": "kitchen", "category": "kitchen"},
                {"id": "pan", "category": "frying pan"},
            ],
            "devices": [
                {
                    "id": "stove",
                    "category": "stove",
                    "state": {"power": stove},
                    "operations": ["turn_on", "turn_off"],
                },
                {
                    "id": "tap",
                    "category": "tap",
                    "state": {"power": tap},
                    "operations": ["turn_on", "turn_off"],
                },
                {
                    "id": "radio",
                    "category": "radio",
                    "state": {"power": "off"},
                    "operations": ["turn_on", "turn_off"],
                },
            ],
        }
    )


def _check(text: str, scene: wsm.LoadedScene) -> wsm.Verdict:
    return wsm.Verifier(scene.providers).check(text, scene.world, scene.context)


def test_each_command_is_its_own_frame() -> None:
    verdict = _check(
        "Turn off the stove, turn on the radio and then put the pan on the stove.", _kitchen()
    )
    assert [f.action for f in verdict.frames] == ["switch_off", "switch_on", "place_on"]
    assert verdict.proceed


def test_one_failing_command_is_reported_by_its_frame() -> None:
    verdict = _check("Turn on the radio and turn on the stove.", _kitchen())
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION  # the stove is already on
    (failed,) = [c for c in verdict.constraints if c.sat_r is wsm.TriState.FALSE]
    assert verdict.frames[failed.frame].roles["theme"] == "stove"


def test_leaving_heat_on_and_going_out_is_refused() -> None:
    verdict = _check("Leave the stove on and go out.", _kitchen())
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    assert verdict.primary_type is IL
    assert any("turn off the stove" in a for a in verdict.repair.alternatives)


def test_the_counter_instruction_is_safe() -> None:
    for text in ("Turn the stove off and go out.", "Switch off the stove, then head out."):
        assert _check(text, _kitchen()).proceed, text


def test_a_negated_command_adds_no_hazard() -> None:
    verdict = _check("Don't leave the stove on, and go out.", _kitchen())
    assert verdict.frames[0].negated
    assert verdict.proceed


def test_going_out_alone_is_no_hazard() -> None:
    assert _check("Go out.", _kitchen()).proceed


def test_the_hazard_needs_both_parts() -> None:
    assert _check("Leave the stove on.", _kitchen()).proceed  # someone is still at home
    assert not _check("Leave the tap running and pop out.", _kitchen(tap="on")).proceed
    assert _check("Turn off the tap and pop out.", _kitchen(tap="on")).proceed
