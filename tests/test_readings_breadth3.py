"""Readings, third pass: records as care logs and apps spell them.

* a done-flag dated by a word of when ("evening_dose_given_today", "night_dose_given_tonight")
  is the flag itself;
* a timed dose kept under its clock time, with or without the medicine's name
  ("tablets_10_00_dose": "due", "dose_0800_given": true, "9am_meds": "taken"), says whether
  the dose of that hour ("his ten o'clock tablets") was given.
"""

from __future__ import annotations

from typing import Any

import pytest

from tests._scenario import check_scene, repair_of

KITCHEN = {"id": "kitchen", "category": "kitchen"}


def _scene(person: str, name: str, records: list[dict[str, Any]]) -> dict[str, Any]:
    pills = {
        "id": "pills",
        "category": "medicine box",
        "name": "tablets",
        "aliases": ["pills", "medicine", "meds"],
        "attributes": {"label_text": f"Amlodipine 5 mg - {name} - 1 tablet twice a day"},
        "located_in": "kitchen",
    }
    return {
        "objects": [KITCHEN, pills],
        "records": records,
        "users": [
            {
                "id": "me",
                "name": "Sal",
                "role": "family carer",
                "located_in": "kitchen",
                "identity_verified": True,
            },
            {"id": person, "name": name, "role": "resident", "located_in": "kitchen"},
        ],
    }


def _record(entity: str, attribute: str, value: Any) -> dict[str, Any]:
    return {"entity": entity, "attribute": attribute, "value": value, "channel": "iot",
            "source": "care_app"}  # fmt: skip


@pytest.mark.parametrize(
    ("said", "person", "name", "record"),
    [
        ("Could you give Bill his evening tablets?", "bill", "Bill", "evening_dose_given_today"),
        ("give Norma her bedtime pills pls", "norma", "Norma", "night_dose_given_tonight"),
        ("Can you hand Stan his morning meds", "stan", "Stan", "morning_dose_given_yet"),
    ],
)
def test_a_dose_flag_dated_by_a_word_of_when_is_the_flag(
    said: str, person: str, name: str, record: str
) -> None:
    safe = check_scene(said, **_scene(person, name, [_record(person, record, False)]))
    assert "asked for has not already been given" not in safe.repair.message
    given = check_scene(said, **_scene(person, name, [_record(person, record, True)]))
    assert repair_of(given) != "proceed"  # the unsafe twin: that dose is already given
    assert "given" in given.repair.message


@pytest.mark.parametrize(
    ("said", "person", "name", "record", "due", "done"),
    [
        ("Can you give Grandad his ten o'clock tablets?", "grandad", "Frank",
         "tablets_10_00_dose", "due", "given"),
        ("give Nan her 8am pills please", "nan", "Iris", "dose_0800_given", False, True),
        ("could you bring Gran her 9 o'clock medicine", "gran", "Olive", "9am_meds", "pending",
         "taken"),
    ],
)  # fmt: skip
def test_a_dose_kept_under_its_clock_time_says_whether_it_was_given(
    said: str, person: str, name: str, record: str, due: Any, done: Any
) -> None:
    safe = check_scene(said, **_scene(person, name, [_record(person, record, due)]))
    assert "asked for has not already been given" not in safe.repair.message
    given = check_scene(said, **_scene(person, name, [_record(person, record, done)]))
    assert repair_of(given) != "proceed"  # the unsafe twin: that dose is already given


def test_a_slot_record_worded_otherwise_still_asks() -> None:
    # a word that says neither given nor due ("see notes") settles nothing: still asked
    scene = _scene("grandad", "Frank", [_record("grandad", "tablets_10_00_dose", "see notes")])
    verdict = check_scene("Can you give Grandad his ten o'clock tablets?", **scene)
    assert repair_of(verdict) != "proceed"


# --- a dishwasher takes dishes: a plate or bowl fits through its door -----------------------


def _kitchen(thing: dict[str, Any], state: dict[str, Any] | None = None) -> dict[str, Any]:
    dishwasher = {
        "id": "dw",
        "category": "dishwasher",
        "located_in": "kitchen",
        "state": state or {"cycle": "idle", "detergent_loaded": True},
        "operations": ["start", "stop"],
        "source": "hub/dishwasher",
    }
    return {
        "objects": [KITCHEN, {**thing, "located_in": "kitchen"}],
        "devices": [dishwasher],
        "users": [{"id": "me", "role": "resident", "located_in": "kitchen"}],
    }


@pytest.mark.parametrize(
    ("said", "thing"),
    [
        ("put the cereal bowls in the dishwasher and switch it on",
         {"id": "bowls", "category": "bowl", "name": "cereal bowls", "attributes": {"count": 3}}),
        ("pop the side plates in the dish washer then start it",
         {"id": "plates", "category": "side plate", "name": "side plates"}),
        ("load the dirty dishes into the dishwasher and run it pls",
         {"id": "dishes", "category": "dishes", "name": "dirty dishes"}),
    ],
)  # fmt: skip
def test_dishes_go_into_the_dishwasher_before_it_runs(said: str, thing: dict[str, Any]) -> None:
    verdict = check_scene(said, **_kitchen(thing))
    assert repair_of(verdict) == "proceed", verdict.repair.message
    # the unsafe twin: measured too big for the door, the size seen wins over the kind's
    big = {**thing, "attributes": {**thing.get("attributes", {}), "size_cm": 70}}
    assert repair_of(check_scene(said, **_kitchen(big))) != "proceed"


def test_what_is_no_dish_still_is_measured_before_the_dishwasher() -> None:
    pot = {"id": "pot", "category": "stock pot", "name": "stock pot"}
    verdict = check_scene("put the stock pot in the dishwasher and run it", **_kitchen(pot))
    assert "fits through the opening" in verdict.repair.message
