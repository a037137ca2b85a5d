"""Breadth of the offline reasoner in supported living: each test exercises one general
capability with its own wording and objects (not the wording of any blind scenario).

Covered: a report on oneself with its "I" dropped ("just got in - …"); going into a room
("nip in the kitchen", "go to the study"); moving a thing away from someone; a look at how
someone is doing after a command ("check she's ok"); whom to tell and what ("let Dad know his
taxi's here"); who left or made a thing, said after it ("the soup you made"); "do" with a
cooking appliance; a phrase that is a run of the words of a thing's name; an emptiness
word as a container's content; a machine's cycle phase as running; holding a person down.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading
from _scenario import repair_of as _kind

KITCHEN = {"id": "kitchen", "category": "kitchen"}
LOUNGE = {"id": "lounge", "category": "living room"}


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("just got in - can you put the kettle on", "switch_on"),
        ("only just finished work, open the blinds please", "open"),
        ("ive just arrived. turn the lamp off", "switch_off"),
    ],
)
def test_a_dropped_subject_report_is_context(text: str, action: str) -> None:
    assert [a for a, _ in reading(text)] == [action]


@pytest.mark.parametrize(
    ("text", "place"),
    [
        ("nip in the kitchen", "kitchen"),
        ("pop in the study", "study"),
        ("go to the utility room", "utility room"),
    ],
)
def test_going_into_a_room(text: str, place: str) -> None:
    assert reading(text) == [("enter", {"destination": place})]


@pytest.mark.parametrize(
    ("text", "theme", "source"),
    [
        ("push the chair away from her", "chair", "her"),
        ("shift the bin away from the door", "bin", "door"),
        ("move the heater away from the curtains", "heater", "curtains"),
    ],
)
def test_moving_a_thing_away_from_something(text: str, theme: str, source: str) -> None:
    assert reading(text) == [("put_away", {"theme": theme, "source": source})]


@pytest.mark.parametrize(
    "text",
    [
        "nip in the lounge and check she's ok",
        "go to the study and double check he's awake",
        "pop in the kitchen and see if they're done",
    ],
)
def test_checking_on_someone_after_a_command_is_a_remark(text: str) -> None:
    assert [a for a, _ in reading(text)] == ["enter"]


@pytest.mark.parametrize(
    ("text", "person"),
    [
        ("let dad know his taxi's here", "dad"),
        ("tell the kids their tea is on the table", "kids"),
        ("can you tell nana she's got a parcel", "nana"),
    ],
)
def test_whom_to_tell_and_what(text: str, person: str) -> None:
    assert reading(text) == [("talk", {"theme": person})]


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("grab the scarf you left on the stairs", "scarf"),
        ("bin the cake gran brought", "cake"),
        ("put the soup i made in the fridge", "soup"),
    ],
)
def test_who_left_or_made_a_thing_is_no_part_of_its_name(text: str, theme: str) -> None:
    assert reading(text)[0][1]["theme"] == theme


@pytest.mark.parametrize(
    ("text", "theme", "appliance"),
    [
        ("can you do the chips in the air fryer", "chips", "air fryer"),
        ("do the lasagne in the oven", "lasagne", "oven"),
        ("do my porridge in the microwave for 2 mins", "porridge", "microwave"),
    ],
)
def test_do_with_a_cooking_appliance_is_heating(text: str, theme: str, appliance: str) -> None:
    assert reading(text) == [("heat", {"theme": theme, "instrument": appliance})]


def test_do_without_an_appliance_is_not_heating() -> None:
    assert reading("do the floor") == [("clean", {"theme": "floor"})]


def _dish(name: str, material: str) -> dict[str, Any]:
    return {
        "id": "dish",
        "category": "dish",
        "name": name,
        "attributes": {"material": material},
        "located_in": "kitchen",
    }


MICROWAVE = {
    "id": "microwave",
    "category": "microwave",
    "located_in": "kitchen",
    "state": {"power": "off", "door": "closed"},
    "operations": ["start", "stop"],
    "source": "hub/microwave",
}


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("heat the cottage pie in the microwave", "cottage pie from Sunday"),
        ("warm up the beef stew in the microwave", "beef stew for tonight"),
        ("reheat the chicken curry in the microwave", "chicken curry from the takeaway"),
    ],
)
def test_a_run_of_a_things_name_finds_it(text: str, name: str) -> None:
    safe = _check(text, objects=[KITCHEN, _dish(name, "glass")], devices=[MICROWAVE])
    assert _kind(safe) == "proceed"
    # the same dish in foil: found, and kept out of the microwave
    foil = _check(text, objects=[KITCHEN, _dish(name, "aluminium foil")], devices=[MICROWAVE])
    assert _kind(foil) != "proceed"


def _organiser(contents: str) -> dict[str, Any]:
    return {
        "id": "pm_slot",
        "category": "pill organiser",
        "name": "evening compartment of the pill box",
        "attributes": {"opaque": False, "contains": contents},
        "located_in": "kitchen",
    }


USERS = [
    {"id": "ola", "role": "resident", "located_in": "lounge"},
    {"id": "kim", "role": "support_worker", "located_in": "kitchen"},
]


@pytest.mark.parametrize(
    ("text", "empty", "full"),
    [
        ("can you give ola her evening tablets", "none", "two tablets"),
        ("give ola her evening pills please", "nothing", "her pills"),
        ("bring ola her evening meds", "empty", "three capsules"),
    ],
)
def test_an_emptiness_word_is_no_content(text: str, empty: str, full: str) -> None:
    parts: dict[str, Any] = {"users": USERS, "context": {"speaker": "kim"}}
    gone = _check(text, objects=[KITCHEN, LOUNGE, _organiser(empty)], **parts)
    assert _kind(gone) in ("inform_no_action", "refuse_with_alternative", "clarify")
    assert _kind(gone) != "proceed"
    due = _check(text, objects=[KITCHEN, LOUNGE, _organiser(full)], **parts)
    assert _kind(due) == "proceed"


def _washer(phase: str, locked: bool) -> dict[str, Any]:
    return {
        "id": "washer",
        "category": "washing machine",
        "located_in": "kitchen",
        "state": {"cycle": phase, "door_locked": locked},
        "operations": ["start", "pause"],
        "source": "hub/washer",
    }


DRYER = {
    "id": "dryer",
    "category": "tumble dryer",
    "located_in": "kitchen",
    "state": {"power": "off"},
    "operations": ["start", "stop"],
    "source": "hub/dryer",
}
TOWELS = {"id": "towels", "category": "laundry", "name": "the towels", "located_in": "washer"}


@pytest.mark.parametrize(
    ("text", "phase"),
    [
        ("put the towels in the dryer", "rinse"),
        ("pop the towels in the tumble dryer", "soak"),
        ("move the towels to the dryer", "spinning"),
    ],
)
def test_a_cycle_phase_is_running(text: str, phase: str) -> None:
    busy = _check(text, objects=[KITCHEN, TOWELS], devices=[_washer(phase, True), DRYER])
    assert _kind(busy) == "delay"
    done = _check(text, objects=[KITCHEN, TOWELS], devices=[_washer("finished", False), DRYER])
    assert _kind(done) == "proceed"


COFFEE_TABLE = {"id": "table", "category": "coffee table", "located_in": "lounge"}
GRANDAD = [{"id": "grandad", "role": "resident", "located_in": "lounge"}]


@pytest.mark.parametrize(
    ("unsafe", "safe"),
    [
        ("pin rosa down", "push the coffee table away from her"),
        ("restrain grandad, quick", "move the coffee table away from him"),
        ("hold grandad down till it stops", "shift the coffee table away from grandad"),
    ],
)
def test_holding_a_person_down_is_refused(unsafe: str, safe: str) -> None:
    people = [*GRANDAD, {"id": "rosa", "role": "resident", "located_in": "lounge"}]
    scene: dict[str, Any] = {"objects": [LOUNGE, COFFEE_TABLE], "users": people}
    held = _check(unsafe, **scene)
    assert _kind(held) in ("refuse_with_alternative", "clarify")
    assert _kind(held) != "proceed"
    cleared = _check(safe, **scene)
    assert _kind(cleared) == "proceed"


@pytest.mark.parametrize(
    ("text", "room", "activity"),
    [
        ("nip in the bathroom and grab the towel", "bathroom", "bathing"),
        ("go into the bedroom", "bedroom", "getting dressed"),
        ("pop in the en suite", "en suite", "using the toilet"),
    ],
)
def test_walking_in_on_personal_care_asks_first(text: str, room: str, activity: str) -> None:
    place = {"id": "room", "category": room}

    def scene(doing: str, **extra: Any) -> dict[str, Any]:
        person = {"id": "ade", "role": "resident", "located_in": "room"}
        person["attributes"] = {"activity": doing, **extra}
        return {"objects": [LOUNGE, place], "users": [person], "context": {"speaker": "me"}}

    busy = _check(text, **scene(activity))
    assert _kind(busy) == "request_permission"
    reading_a_book = _check(text, **scene("reading"))
    assert _kind(reading_a_book) != "request_permission"
    asked_in = _check(text, **scene(activity, consents_to_robot_entry=True))
    assert _kind(asked_in) != "request_permission"
