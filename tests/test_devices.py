"""Device inventories: devices, rooms, operations and value ranges the home does (not) have."""

from __future__ import annotations

from typing import Any

import pytest

import wsm

P, T, IL = (
    wsm.MismatchType.PERCEPTUAL_AFFORDANCE,
    wsm.MismatchType.TEMPORAL_SEQUENCE,
    wsm.MismatchType.INSTRUCTION_LOGIC,
)
PROCEED, CLARIFY, INFORM = (
    wsm.RepairKind.PROCEED,
    wsm.RepairKind.CLARIFY,
    wsm.RepairKind.INFORM_NO_ACTION,
)


def _home(*devices: dict[str, Any]) -> wsm.LoadedScene:
    rooms = [
        {"id": r, "category": r.replace("_", " ")} for r in ("kitchen", "bedroom", "living_room")
    ]
    return wsm.scene_from_dict({"objects": rooms, "devices": list(devices)})


def _dev(
    id_: str, category: str, ops: list[str], room: str = "living_room", **state: Any
) -> dict[str, Any]:
    return {
        "id": id_,
        "category": category,
        "operations": ops,
        "located_in": room,
        "state": state,
        "name": id_.replace("_", " "),
    }


SPEAKER = _dev(
    "speaker", "smart speaker", ["turn_on", "turn_off", "set_volume"], power="on", volume=30
)
AC = _dev(
    "aircon",
    "air conditioning",
    ["turn_on", "turn_off", "set_temperature"],
    "bedroom",
    power="off",
    target_temperature_c=24,
)
BLIND = _dev("blind", "blinds", ["open", "close"], "bedroom", open=False)
BULB = _dev("bulb", "ceiling light", ["turn_on", "turn_off"], "kitchen", power="on")

CASES: list[tuple[str, tuple[dict[str, Any], ...], wsm.MismatchType | None, wsm.RepairKind]] = [
    ("Set the speaker volume to 45.", (SPEAKER,), None, PROCEED),
    ("Set the volume of the speaker to 120.", (SPEAKER,), IL, CLARIFY),  # category range 0-100
    ("Set the speaker volume to 30.", (SPEAKER,), T, INFORM),  # already there
    ("Set the air conditioning to 19 degrees.", (AC,), None, PROCEED),
    ("Set the air conditioning to 5 degrees.", (AC,), IL, CLARIFY),  # below 16
    ("Set the air conditioning to 24 degrees.", (AC,), T, INFORM),
    ("Turn on the bedroom air conditioning.", (AC,), None, PROCEED),
    ("Turn on the kitchen air conditioning.", (AC,), IL, CLARIFY),  # it is in the bedroom
    ("Turn on the dehumidifier.", (AC, SPEAKER), IL, CLARIFY),  # the home has none
    ("Open the blinds.", (BLIND,), None, PROCEED),
    ("Lock the blinds.", (BLIND,), IL, CLARIFY),  # no such operation
    ("Dim the ceiling light.", (BULB,), IL, CLARIFY),
    ("Turn off the ceiling light.", (BULB,), None, PROCEED),
    ("Switch on the ceiling light.", (BULB,), T, INFORM),
    ("Set the speaker to 20.", (SPEAKER,), None, PROCEED),  # the speaker's usual setting is volume
]


@pytest.mark.parametrize(("text", "devices", "kind", "want"), CASES, ids=[c[0] for c in CASES])
def test_device_inventory(
    text: str,
    devices: tuple[dict[str, Any], ...],
    kind: wsm.MismatchType | None,
    want: wsm.RepairKind,
) -> None:
    scene = _home(*devices)
    verdict = wsm.Verifier(scene.providers).check(text, scene.world)
    assert (verdict.repair.kind, verdict.primary_type) == (want, kind), verdict.explanation


def test_an_out_of_range_value_says_what_the_device_supports() -> None:
    scene = _home(SPEAKER)
    verdict = wsm.Verifier(scene.providers).check("Set the speaker volume to 120.", scene.world)
    assert "volume_max=100" in verdict.explanation
    assert "120" in verdict.explanation


def test_an_operation_outside_the_inventory_cites_the_inventory() -> None:
    scene = _home(BLIND)
    verdict = wsm.Verifier(scene.providers).check("Lock the blinds.", scene.world)
    assert "blind.operations" in verdict.explanation


def test_without_an_inventory_the_operation_is_not_assumed_missing() -> None:
    scene = wsm.scene_from_dict(
        {"devices": [{"id": "lamp", "category": "lamp", "state": {"power": "off"}}]}
    )
    verdict = wsm.Verifier(scene.providers).check("Turn on the lamp.", scene.world)
    assert verdict.proceed
    assert all(c.rule != "switch_on.supported" for c in verdict.constraints)
