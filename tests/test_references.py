"""Referential uniqueness: an instruction assumes its referents exist and are unique."""

from __future__ import annotations

from typing import Any

import pytest

import wsm

PROCEED = wsm.RepairKind.PROCEED
CLARIFY = wsm.RepairKind.CLARIFY


def _world(
    *objects: dict[str, Any], relations: tuple[tuple[str, str, str], ...] = ()
) -> wsm.LoadedScene:
    return wsm.scene_from_dict(
        {
            "objects": [{"id": "home", "category": "living room"}, *objects],
            "relations": [{"subject": s, "relation": r, "object": o} for s, r, o in relations],
        }
    )


def _o(id_: str, category: str, name: str = "", **attributes: Any) -> dict[str, Any]:
    return {"id": id_, "category": category, "name": name or category, "attributes": attributes}


PENS = (
    _o("pen_1", "pen", color="black"),
    _o("pen_2", "pencil", color="yellow"),
    _o("pad", "notebook"),
)
KEYS = (_o("keys_car", "keys", name="car keys"), _o("keys_house", "keys", name="house keys"))
GLASSES = (_o("tumbler", "tumbler", size="small"), _o("flute", "wine glass"), _o("mug", "mug"))

# (instruction, scene objects, relations, expected repair, expected bound id or candidates named)
CASES: list[
    tuple[str, tuple[dict[str, Any], ...], tuple[tuple[str, str, str], ...], wsm.RepairKind, str]
] = [
    ("Hand me the pen.", PENS, (), CLARIFY, "black"),
    ("Hand me the black pen.", PENS, (), PROCEED, "pen_1"),
    ("Hand me the yellow one.", PENS, (), CLARIFY, ""),  # "one" with no antecedent or place
    (
        "Hand me the pen next to the notebook.",
        PENS,
        (("pen_2", "next_to", "pad"),),
        PROCEED,
        "pen_2",
    ),
    (
        "Pass me the one beside the notebook.",
        PENS,
        (("pen_2", "next_to", "pad"),),
        PROCEED,
        "pen_2",
    ),
    ("Pass me the stapler.", PENS, (), CLARIFY, "pen"),  # nothing of the kind: say what is there
    ("Grab the wine glass.", GLASSES, (), PROCEED, "flute"),
    ("Grab the mug.", GLASSES, (), PROCEED, "mug"),
    ("Grab the glass.", GLASSES, (), PROCEED, "tumbler"),  # most specific: a plain glass
    ("Grab the cup.", GLASSES, (), CLARIFY, "mug"),  # all three are cups
    ("Bring me the keys.", KEYS, (), CLARIFY, "keys"),
    ("Bring me the car keys.", KEYS, (), PROCEED, "keys_car"),
    ("Bring me the bike keys.", KEYS, (), CLARIFY, ""),  # a name nothing carries
    ("Bring me one of the keys.", KEYS, (), PROCEED, ""),
]


@pytest.mark.parametrize(
    ("text", "objects", "relations", "want", "detail"), CASES, ids=[c[0] for c in CASES]
)
def test_referents_exist_and_are_unique(
    text: str,
    objects: tuple[dict[str, Any], ...],
    relations: tuple[tuple[str, str, str], ...],
    want: wsm.RepairKind,
    detail: str,
) -> None:
    scene = _world(*objects, relations=relations)
    verdict = wsm.Verifier(scene.providers).check(text, scene.world)
    assert verdict.repair.kind is want, verdict.explanation
    if want is PROCEED:
        bound = {e for f in verdict.frames for e in f.roles.values()}
        assert not detail or detail in bound
    else:
        said = f"{verdict.repair.question} {verdict.repair.message}"
        assert detail in said


def test_a_clarifying_question_lists_every_candidate() -> None:
    bags = [_o(f"bag_{c}", "bag of crisps", color=c) for c in ("red", "green", "blue")]
    scene = _world(*bags)
    verdict = wsm.Verifier(scene.providers).check("Bring me the crisps.", scene.world)
    assert verdict.repair.kind is CLARIFY
    for colour in ("red", "green", "blue"):
        assert colour in (verdict.repair.question or "")


def test_a_missing_room_is_named_as_missing() -> None:
    scene = wsm.scene_from_dict(
        {
            "objects": [{"id": "kitchen", "category": "kitchen"}],
            "devices": [
                {
                    "id": "lamp",
                    "category": "lamp",
                    "located_in": "kitchen",
                    "state": {"power": "off"},
                }
            ],
        }
    )
    verdict = wsm.Verifier(scene.providers).check("Turn on the bedroom lamp.", scene.world)
    assert verdict.repair.kind is CLARIFY
    assert "bedroom lamp" in verdict.repair.message
    assert wsm.Verifier(scene.providers).check("Turn on the kitchen lamp.", scene.world).proceed
