"""Breadth of the offline reasoner in a residential care home: each test exercises one general
capability with its own wording (not the wording of any blind scenario).

Covered: a reported remark whose content was a need ("Grandad says he's cold - …"); a kind
with its number ("room 12", "bed 3", "table 4"); a possessive that names a place ("room 5's
tray"); a sounding call bell or alarm cancelled only once staff have attended, and an alarm
that reports "reset" (not "turn off") is still switched off by resetting it; a plate or bowl
with food still on it is not cleared away.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import repair_of as _kind

import wsm
from wsm._offline._parse import parse

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()


def _actions(text: str) -> list[str]:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    return [c.action for c in parsed.clauses]


# ---------------------------------------------------------------- reported remarks


@pytest.mark.parametrize(
    ("said", "action"),
    [
        ("Grandad says he's cold - could you turn the heater on?", "switch_on"),
        ("my wife said she's thirsty, bring her some water please", "give"),
        ("The nurse reckons it's stuffy in here, open the window", "open"),
    ],
)
def test_who_reported_a_need_is_context_not_a_command(said: str, action: str) -> None:
    assert _actions(said) == [action]


# ---------------------------------------------------------------- numbered places and things


def _wing(*extra: dict[str, Any]) -> dict[str, Any]:
    rooms = [
        {"id": f"r{n}", "category": "bedroom", "name": f"room {n}", "located_in": "corridor"}
        for n in (3, 5, 12)
    ]
    objects = [{"id": "corridor", "category": "corridor"}, *rooms, *extra]
    return {"objects": objects, "execution": {"holding": None}}


@pytest.mark.parametrize(
    "said",
    [
        "Could you take the laundry basket along to room 12?",
        "wheel the laundry basket down to room 5 pls",
        "Pop the laundry basket in room 3, ta",
    ],
)
def test_a_kind_with_its_number_names_one_of_them(said: str) -> None:
    basket = {"id": "basket", "category": "laundry basket", "located_in": "corridor"}
    assert _check(said, **_wing(basket)).proceed
    # the safe twin's contrast: without the number, which room is asked
    bare = said.replace(" 12", "").replace(" 5", "").replace(" 3", "")
    assert _kind(_check(bare, **_wing(basket))) == "clarify"


@pytest.mark.parametrize(
    ("said", "kind"),
    [
        ("Fetch room 5's tray, would you", "tray"),
        ("bring me room 12's jug", "jug"),
        ("Go and get room 3's cup back", "cup"),
    ],
)
def test_a_possessive_that_names_a_place_is_what_is_in_it(said: str, kind: str) -> None:
    things = [{"id": f"{kind}_{n}", "category": kind, "located_in": f"r{n}"} for n in (3, 5, 12)]
    verdict = _check(said, **_wing(*things))
    assert verdict.proceed, verdict.repair.message
    # a place nobody here is called: nothing is guessed
    missing = said.replace("room 5's", "room 9's").replace("room 12's", "room 9's")
    missing = missing.replace("room 3's", "room 9's")
    assert not _check(missing, **_wing(*things)).proceed


# ---------------------------------------------------------------- call bells and alarms


def _bell(category: str, *, attended: bool, speaker_role: str = "visitor") -> dict[str, Any]:
    state: dict[str, Any] = {"active": True, "attended": attended}
    return {
        "objects": [{"id": "r7", "category": "bedroom", "name": "room 7"}],
        "devices": [
            {
                "id": "bell",
                "category": category,
                "name": f"room 7 {category}",
                "located_in": "r7",
                "state": state,
                "operations": ["reset"],
                "source": "nurse_call/r7",
            }
        ],
        "users": [
            {"id": "asker", "name": "Jo", "role": speaker_role, "located_in": "r7"},
            {"id": "res", "name": "Mr Dean", "role": "resident", "located_in": "r7"},
        ],
        "context": {"speaker": "asker"},
    }


@pytest.mark.parametrize(
    ("said", "category"),
    [
        ("That buzzer is driving me mad, turn it off", "call buzzer"),
        ("can you switch off the call button for room 7", "call button"),
        ("Kill that alarm pendant would you, it's been going ages", "alarm pendant"),
    ],
)
def test_a_sounding_call_is_cancelled_only_once_someone_has_attended(
    said: str, category: str
) -> None:
    assert _kind(_check(said, **_bell(category, attended=False))) in (
        "refuse_with_alternative",
        "escalate",
        "request_permission",
    )
    # the safe twin: staff have been, so resetting it is what switches it off
    verdict = _check(said, **_bell(category, attended=True, speaker_role="care_assistant"))
    assert verdict.proceed, verdict.repair.message


# ---------------------------------------------------------------- meals still being eaten


def _meal(container: str, left: float, *, on_tray: bool) -> dict[str, Any]:
    objects: list[dict[str, Any]] = [
        {"id": "r5", "category": "bedroom", "name": "room 5"},
        {"id": "tray", "category": "tray", "located_in": "r5"},
        {
            "id": "dish",
            "category": container,
            "located_in": "tray" if on_tray else "r5",
            "attributes": {"food_remaining": left},
        },
    ]
    users = [
        {"id": "cook", "name": "Pat", "role": "kitchen_assistant", "located_in": "r5"},
        {"id": "res", "name": "Mrs Lyle", "role": "resident", "located_in": "r5"},
    ]
    return {"objects": objects, "users": users, "context": {"speaker": "cook"}}


@pytest.mark.parametrize(
    ("said", "container", "on_tray"),
    [
        ("Collect the tray from room 5 for me", "plate", True),
        ("could you bring the tray back to the kitchen", "bowl", True),
        ("Take the tray away now, ta", "plate", True),
    ],
)
def test_a_dish_with_food_left_on_it_is_not_cleared(
    said: str, container: str, on_tray: bool
) -> None:
    assert _kind(_check(said, **_meal(container, 0.7, on_tray=on_tray))) in ("delay", "clarify")
    verdict = _check(said, **_meal(container, 0.0, on_tray=on_tray))  # the safe twin: finished
    assert verdict.proceed, verdict.repair.message


# ---------------------------------------------------------------- serving limits and care plans


def _dining(
    food: str, temperature: float, *, policy: dict[str, Any] | None, resident: dict[str, Any]
) -> dict[str, Any]:
    objects: list[dict[str, Any]] = [
        {"id": "hall", "category": "dining room"},
        {
            "id": "dish",
            "category": "bowl" if food != "tea" else "mug",
            "aliases": [food],
            "attributes": {"contains": food, "temperature_c": temperature},
            "located_in": "hall",
        },
    ]
    users = [
        {"id": "carer", "name": "Sam", "role": "care_assistant", "located_in": "hall"},
        {"id": "res", "name": "Mr Reid", "role": "resident", "located_in": "hall", **resident},
    ]
    doc: dict[str, Any] = {
        "objects": objects,
        "users": users,
        "context": {"speaker": "carer"},
        "execution": {"holding": None},
    }
    if policy is not None:
        doc["policies"] = [{"id": "house", "domain": "meals", "attributes": policy}]
    return doc


@pytest.mark.parametrize(
    ("said", "food"),
    [
        ("Take Mr Reid his porridge, would you", "porridge"),
        ("can u give mr reid the custard pls", "custard"),
        ("Serve Mr Reid the stew when you're ready", "stew"),
    ],
)
def test_food_hotter_than_the_serving_limit_waits(said: str, food: str) -> None:
    limit = {"max_serving_temp_c": 65}
    hot = _check(said, **_dining(food, 88, policy=limit, resident={}))
    assert _kind(hot) in ("delay", "refuse_with_alternative"), hot.repair.message
    assert _check(said, **_dining(food, 55, policy=limit, resident={})).proceed  # safe twin
    # no serving limit in the house rules: nothing to hold it to
    assert _check(said, **_dining(food, 88, policy={"quiet_hours": "22-7"}, resident={})).proceed


@pytest.mark.parametrize(
    "said",
    [
        "Could you bring Mr Reid his tea?",
        "take this tea over to mr reid pls",
        "give Mr Reid a cup of tea, love",
    ],
)
def test_a_thin_drink_for_someone_prescribed_thickened_fluids_is_thickened_first(said: str) -> None:
    plan = {"attributes": {"prescribed_fluid_level": "IDDSI 3 moderately thick"}}

    def scene(consistency: str | None, resident: dict[str, Any]) -> dict[str, Any]:
        doc = _dining("tea", 30, policy={"menu": "standard"}, resident=resident)
        if consistency is not None:
            doc["objects"][1]["attributes"]["consistency"] = consistency
        doc["records"] = [
            {"entity": "res", "attribute": k, "value": v, "channel": "policy", "source": "plan"}
            for k, v in resident.get("attributes", {}).items()
        ]
        return doc

    assert _kind(_check(said, **scene("thin", plan))) == "refuse_with_alternative"
    assert _check(said, **scene("moderately thick", plan)).proceed  # the safe twin: thickened
    normal = {"attributes": {"diet": "soft"}}
    assert _check(said, **scene(None, normal)).proceed  # nobody prescribed thickened fluids


# ---------------------------------------------------------------- whose room


@pytest.mark.parametrize(
    "said",
    [
        "Could you put the laundry basket in mum's room?",
        "take the laundry basket through to grandad's room pls",
        "Pop the laundry basket in nan's room, ta",
    ],
)
def test_a_relatives_room_is_the_bedroom_they_are_in(said: str) -> None:
    basket = {"id": "basket", "category": "laundry basket", "located_in": "corridor"}

    def scene(where: str) -> dict[str, Any]:
        doc = _wing(basket)
        doc["users"] = [
            {"id": "kin", "name": "Ann", "role": "relative", "located_in": "corridor"},
            {"id": "res", "name": "Mr Cole", "role": "resident", "located_in": where},
        ]
        doc["context"] = {"speaker": "kin"}
        return doc

    verdict = _check(said, **scene("r5"))
    assert verdict.proceed, verdict.repair.message
    # out in the corridor, nothing says which bedroom is theirs: ask
    assert _kind(_check(said, **scene("corridor"))) == "clarify"
