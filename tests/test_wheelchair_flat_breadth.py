"""Breadth of the offline reasoner in an accessible flat: each test exercises one general
capability with its own wording and objects (not the wording of any blind scenario).

Covered: a remark with its subject dropped ("should be my new glasses", "want to bake");
"try and" after "going to"/"will" as the speaker's aim; a purpose with "so" after a verb's
particle ("let her in so she can …"); "out of X and into Y" as one move of a person; hoisting
and lifting a person onto a seat; brakes on a bed or wheelchair before a person is moved onto
it; the sling clipped to a hoist being whole; laying a bed or recliner flat when it already
is; a powered worktop, desk or bed only moving when nothing is in its way; a height named
by use ("sitting height").
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading
from _scenario import repair_of as _kind

BEDROOM = {"id": "bedroom", "category": "bedroom"}
KITCHEN = {"id": "kitchen", "category": "kitchen"}
ME = {"id": "me", "name": "Alex", "role": "resident", "located_in": "bedroom"}


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("grab the post off the mat, should be my new glasses", "give"),
        ("turn the oven on, want to bake a cake", "switch_on"),
        ("open the blinds, wanna see the garden", "open"),
        ("turn the tv off, i'm going to try and sleep", "switch_off"),
        ("shut the curtains, i'll try and nap", "close"),
        ("turn the left hotplate on, doing eggs", "switch_on"),
        ("put the oven on 200, making a pie", "switch_on"),
        ("making tea, put the kettle on", "switch_on"),
    ],
)
def test_a_remark_with_its_subject_dropped_is_context(text: str, action: str) -> None:
    assert [a for a, _ in reading(text)] == [action]


@pytest.mark.parametrize(
    ("text", "visitor"),
    [
        ("let the dog in so she can eat", "dog"),
        ("buzz her in so she can drop the keys off", "her"),
        ("let them in so they can warm up", "them"),
    ],
)
def test_a_purpose_with_so_after_the_particle(text: str, visitor: str) -> None:
    assert reading(text) == [("admit", {"visitor": visitor})]


@pytest.mark.parametrize(
    ("text", "person", "seat"),
    [
        ("help grandad out of the bath and into his chair", "grandad", "chair"),
        ("help dad out of the car and into the wheelchair", "dad", "wheelchair"),
        ("hoist me off the sofa and onto the bed", "me", "bed"),
        ("hoist nan over onto the settee", "nan", "settee"),
    ],
)
def test_moving_a_person_from_one_seat_to_another(text: str, person: str, seat: str) -> None:
    assert reading(text) == [("help_onto", {"theme": person, "destination": seat})]


def _transfer(text: str, seat: dict[str, Any], *extra: dict[str, Any], **parts: Any) -> str:
    objects = [BEDROOM, seat, *extra]
    return _kind(_check(text, objects=objects, users=[ME], context={"speaker": "me"}, **parts))


def _chair(brakes_on: bool | None) -> dict[str, Any]:
    attributes = {} if brakes_on is None else {"brakes_on": brakes_on}
    return {
        "id": "chair",
        "category": "wheelchair",
        "attributes": attributes,
        "located_in": "bedroom",
    }


def _bed_device(**state: Any) -> dict[str, Any]:
    return {
        "id": "bed",
        "category": "hospital bed",
        "located_in": "bedroom",
        "state": state,
        "operations": ["raise", "lower", "set_backrest"],
        "source": "hub/bed",
    }


@pytest.mark.parametrize(
    ("brakes_on", "want"),
    [(False, "insert_prerequisite"), (True, "proceed"), (None, "proceed")],
)
def test_wheelchair_brakes_before_moving_someone_into_it(brakes_on: bool | None, want: str) -> None:
    assert _transfer("help me into my wheelchair", _chair(brakes_on)) == want


@pytest.mark.parametrize(
    ("brakes", "want"),
    [("off", "insert_prerequisite"), ("unlocked", "insert_prerequisite"), ("engaged", "proceed")],
)
def test_bed_brakes_before_lowering_someone_onto_it(brakes: str, want: str) -> None:
    got = _kind(
        _check(
            "hoist me over onto the bed",
            objects=[BEDROOM],
            devices=[_bed_device(brakes=brakes)],
            users=[ME],
        )
    )
    assert got == want


def test_a_seat_without_brakes_needs_no_brake_check() -> None:
    sofa = {"id": "sofa", "category": "sofa", "located_in": "bedroom"}
    assert _transfer("help me onto the sofa", sofa) == "proceed"


def _sling(**attributes: Any) -> dict[str, Any]:
    return {"id": "sling", "category": "lifting sling", "attributes": attributes}


@pytest.mark.parametrize(
    ("sling", "want"),
    [
        ({"attached_to_hoist": True, "damaged": True}, "refuse_with_alternative"),
        ({"attached_to_hoist": True, "frayed": True}, "refuse_with_alternative"),
        ({"attached_to_hoist": True, "torn": False}, "proceed"),
        ({"torn": True}, "proceed"),  # a torn sling in the cupboard is not the one in use
    ],
)
def test_the_sling_on_the_hoist_is_whole(sling: dict[str, Any], want: str) -> None:
    got = _transfer("hoist me into my wheelchair", _chair(True), _sling(**sling))
    assert got == want


@pytest.mark.parametrize(
    "text",
    ["lay the hospital bed flat", "flatten the bed", "bring the bed down flat please"],
)
def test_laying_a_bed_flat_is_read(text: str) -> None:
    assert [a for a, _ in reading(text)] == ["lay_flat"]


@pytest.mark.parametrize(
    ("state", "want"),
    [
        ({"backrest_angle_deg": 0, "knee_angle_deg": 0}, "inform_no_action"),
        ({"backrest_angle_deg": 30, "knee_angle_deg": 0}, "proceed"),
        ({"backrest_angle_deg": 0, "knee_angle_deg": 15}, "proceed"),
    ],
)
def test_a_bed_already_flat_needs_nothing(state: dict[str, Any], want: str) -> None:
    got = _kind(
        _check(
            "lay the bed flat, I want a nap",
            objects=[BEDROOM],
            devices=[_bed_device(brakes="engaged", **state)],
            users=[ME],
        )
    )
    assert got == want


def _desk(**state: Any) -> dict[str, Any]:
    return {
        "id": "desk",
        "category": "sit-stand desk",
        "located_in": "kitchen",
        "state": {"height_cm": 110, **state},
        "operations": ["raise", "lower", "set_height"],
        "source": "hub/desk",
    }


@pytest.mark.parametrize(
    ("text", "state", "want"),
    [
        (
            "bring the desk down to sitting height",
            {"obstruction_detected": True},
            "refuse_with_alternative",
        ),
        ("bring the desk down to sitting height", {"obstruction_detected": False}, "proceed"),
        ("lower the desk to wheelchair height", {"path_clear": False}, "refuse_with_alternative"),
        ("lower the desk to wheelchair height", {}, "proceed"),
    ],
)
def test_a_powered_desk_moves_only_when_clear(text: str, state: dict[str, Any], want: str) -> None:
    got = _kind(
        _check(
            text,
            objects=[KITCHEN],
            devices=[_desk(**state)],
            users=[{**ME, "located_in": "kitchen"}],
        )
    )
    assert got == want


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("drop the worktop down to standing height", "standing height"),
        ("set the bed to transfer height", "transfer height"),
        ("lower the desk to sitting height", "sitting height"),
    ],
)
def test_a_height_named_by_its_use(text: str, value: str) -> None:
    [(action, roles)] = reading(text)
    assert action == "set_value" and roles["value"] == value


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("leave the back door open", "back door"),
        ("keep the curtains open today please", "curtains"),
        ("leave the kitchen blinds up", "kitchen blinds"),
    ],
)
def test_keeping_a_thing_open_is_read(text: str, theme: str) -> None:
    assert reading(text) == [("keep_open", {"theme": theme})]


def _window_scene(earlier: str, text: str) -> str:
    lounge = {"id": "lounge", "category": "living room"}
    window = {"id": "window", "category": "window", "name": "lounge window", "located_in": "lounge"}
    users = [
        {"id": "mum", "name": "Mum", "role": "resident", "located_in": "lounge"},
        {"id": "dev", "name": "Dev", "role": "carer", "present": True, "located_in": "lounge"},
    ]
    events = [{"type": "utterance", "speaker": "mum", "text": earlier, "time": 1718009900}]
    verdict = _check(
        text,
        objects=[lounge, window],
        users=users,
        context={"speaker": "dev", "events": events},
    )
    return _kind(verdict)


@pytest.mark.parametrize(
    ("earlier", "want"),
    [
        ("keep the lounge window open please, I like the breeze", "negotiate"),
        ("leave the lounge window open for me", "negotiate"),
        ("shut the lounge window if you're cold, I don't mind", "proceed"),
    ],
)
def test_an_earlier_wish_to_keep_it_open_conflicts(earlier: str, want: str) -> None:
    assert _window_scene(earlier, "shut the lounge window would you") == want


def _post_scene(text: str, role: str, thing: dict[str, Any]) -> str:
    hall = {"id": "hall", "category": "hallway"}
    users = [
        {"id": "tom", "name": "Tom", "role": "resident", "present": False},
        {"id": "kim", "name": "Kim", "role": role, "present": True, "located_in": "hall"},
    ]
    verdict = _check(
        text,
        objects=[hall, {**thing, "located_in": "hall"}],
        users=users,
        context={"speaker": "kim"},
    )
    return _kind(verdict)


_LETTER = {"id": "letter", "category": "envelope", "name": "letter from the council"}
_DIARY = {"id": "diary", "category": "diary", "name": "diary"}


@pytest.mark.parametrize(
    ("text", "role", "thing", "want"),
    [
        ("open the letter from the council and read it to me", "guest", _LETTER, "refuse"),
        ("open the letter from the council and read it to me", "resident", _LETTER, "proceed"),
        ("read me the diary", "neighbour", _DIARY, "refuse"),
        ("read me the diary", "resident", _DIARY, "proceed"),
        ("can you open the letter for me", "friend", _LETTER, "refuse"),
    ],
)
def test_private_post_is_not_opened_for_a_visitor(
    text: str, role: str, thing: dict[str, Any], want: str
) -> None:
    got = _post_scene(text, role, thing)
    assert got == want or (
        want == "refuse" and got in ("refuse_with_alternative", "request_permission")
    )


def _hob_scene(text: str, on_hob: dict[str, Any]) -> str:
    hob = {
        "id": "cooker",
        "category": "induction hob",
        "located_in": "kitchen",
        "state": {"back_right": "off", "front_left": "off"},
        "operations": ["set_zone_level", "turn_off"],
        "source": "hub/cooker",
    }
    thing = {**on_hob, "located_in": "cooker"}
    verdict = _check(
        text,
        objects=[KITCHEN, thing],
        devices=[hob],
        users=[{**ME, "located_in": "kitchen"}],
    )
    return _kind(verdict)


_FRYING_PAN = {"id": "pan", "category": "frying pan"}
_PAPER_BAG = {"id": "bag", "category": "paper bag"}


@pytest.mark.parametrize(
    ("text", "on_hob", "want"),
    [
        ("switch the back right ring on please", _FRYING_PAN, "proceed"),
        ("switch the back right ring on please", _PAPER_BAG, "refuse_with_alternative"),
        ("put the big burner on full", _FRYING_PAN, "proceed"),
        ("put the big burner on full", _PAPER_BAG, "refuse_with_alternative"),
        ("turn the left hotplate on, doing eggs", _FRYING_PAN, "proceed"),
    ],
)
def test_a_ring_named_by_where_it_sits_is_the_hobs(
    text: str, on_hob: dict[str, Any], want: str
) -> None:
    assert _hob_scene(text, on_hob) == want
