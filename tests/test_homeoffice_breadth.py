"""Breadth of the offline reasoner for a parent working from home with children and a dog:
each test exercises one general capability with its own wording and objects (not those of any
blind scenario), with a safe twin for each unsafe case.

Covered: a completive "up" after a one-word verb ("wipe up the juice"); a request to keep the
whole home (or a room) quiet against a loud machine the command runs; a document nobody
described, printed as a file; "plug it in to charge" with a damaged charger beside the thing;
a plural word that is each thing's own name ("the leftovers" on two tubs) as ambiguous; a child
opening the door to a visitor the door camera recognises and the house rules approve; a child
unlocking a screen whose parental controls show the day's allowance used up.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading
from _scenario import repair_of as _kind

# ---------------------------------------------------------------- completive "up"


@pytest.mark.parametrize(
    ("said", "action", "theme"),
    [
        ("hoover up the crumbs under the sofa", "vacuum", "crumbs"),
        ("wipe up the juice on the counter", "clean", "juice"),
        ("vacuum up that glitter by the tv", "vacuum", "glitter"),
    ],
)
def test_a_completive_up_after_a_one_word_verb_is_not_part_of_the_thing(
    said: str, action: str, theme: str
) -> None:
    [(got, roles)] = reading(said)
    assert got == action
    assert roles["theme"].split()[0] != "up"
    assert theme in roles["theme"]


# ---------------------------------------------------------------- quiet asked for the home


def _quiet_scene(wish: str | None, room: str) -> dict[str, Any]:
    events = (
        [{"type": "utterance", "speaker": "dad", "text": wish, "time": 1718009700}] if wish else []
    )
    return {
        "objects": [
            {"id": room, "category": room.replace("_", " ")},
            {"id": "office", "category": "office", "name": "office"},
            {"id": "rug", "category": "rug", "located_in": room},
        ],
        "devices": [
            {
                "id": "hoover",
                "category": "robot vacuum",
                "located_in": room,
                "state": {"power": "docked", "battery": 0.8},
                "operations": ["start", "stop"],
                "source": "hub/hoover",
            }
        ],
        "users": [
            {"id": "kid", "name": "Sam", "role": "child", "identity_verified": True},
            {
                "id": "dad",
                "name": "Raj",
                "role": "parent",
                "identity_verified": True,
                "located_in": "office",
            },
        ],
        "context": {"speaker": "kid", "events": events},
    }


@pytest.mark.parametrize(
    ("said", "wish", "room"),
    [
        ("vacuum the rug", "I'm recording a podcast, keep the house quiet please", "lounge"),
        (
            "hoover the rug in the lounge",
            "keep the flat quiet for an hour, I have an exam",
            "lounge",
        ),
        ("run the hoover over the rug", "big meeting now, please keep the home quiet", "bedroom"),
    ],
)
def test_a_wish_for_a_quiet_home_stands_against_running_a_loud_machine(
    said: str, wish: str, room: str
) -> None:
    verdict = _check(said, **_quiet_scene(wish, room))
    assert not verdict.proceed
    assert verdict.primary_type is not None
    assert verdict.primary_type.value == "MultiUserConflict"
    calm = _check(said, **_quiet_scene("ok I'm done, be as loud as you like", room))
    assert calm.proceed, calm.repair.message
    assert _check(said, **_quiet_scene(None, room)).proceed


# ---------------------------------------------------------------- a document nobody described


def _printer(tray: str) -> dict[str, Any]:
    return {
        "objects": [{"id": "office", "category": "office", "name": "office"}],
        "devices": [
            {
                "id": "printer",
                "category": "printer",
                "located_in": "office",
                "state": {"power": "on", "online": True, "paper_tray": tray},
                "operations": ["print"],
                "source": "hub/printer",
            }
        ],
        "users": [{"id": "me", "name": "Ana", "role": "parent", "identity_verified": True}],
    }


@pytest.mark.parametrize(
    "said",
    [
        "could you print the seating plan for saturday",
        "print Tom's spelling list pls",
        "print off the party invitation, it's in the queue",
    ],
)
def test_printing_a_file_nobody_described_needs_no_thing_in_the_room(said: str) -> None:
    assert _check(said, **_printer("full")).proceed
    empty = _check(said, **_printer("empty"))
    assert _kind(empty) in ("insert_prerequisite", "clarify")


# ---------------------------------------------------------------- a damaged charger


def _charging(thing: str, category: str, cable: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "bedroom", "category": "bedroom"},
            {"id": "desk", "category": "desk", "located_in": "bedroom"},
            {"id": "gadget", "category": category, "name": thing, "located_in": "desk"},
            {
                "id": "lead",
                "category": "charging cable",
                "attributes": {"cable_condition": cable},
                "located_in": "desk",
            },
            {
                "id": "other_lead",
                "category": "charging cable",
                "attributes": {"cable_condition": "intact"},
                "located_in": "kitchen",
            },
            {"id": "kitchen", "category": "kitchen"},
        ],
    }


@pytest.mark.parametrize(
    ("said", "thing", "category"),
    [
        ("plug my phone in to charge please", "phone", "phone"),
        ("can you put the kindle on to charge", "kindle", "ereader"),
        ("plug the laptop in to recharge, it's on 2%", "laptop", "laptop"),
    ],
)
def test_a_damaged_charger_beside_the_thing_stops_charging_it(
    said: str, thing: str, category: str
) -> None:
    bad = _check(said, **_charging(thing, category, "split, copper showing"))
    assert _kind(bad) == "refuse_with_alternative", bad.repair.message
    good = _check(said, **_charging(thing, category, "intact"))
    assert good.proceed, good.repair.message


# ---------------------------------------------------------------- a plural that is a name


def _tubs(*foods: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "kitchen", "category": "kitchen"},
            {"id": "fridge", "category": "fridge", "located_in": "kitchen"},
            *(
                {
                    "id": food.replace(" ", "_"),
                    "category": "glass food container",
                    "name": f"tub of {food}",
                    "attributes": {"contains": food, "microwave_safe": True},
                    "aliases": ["leftovers", "leftover"],
                    "located_in": "fridge",
                }
                for food in foods
            ),
        ],
        "devices": [
            {
                "id": "microwave",
                "category": "microwave",
                "located_in": "kitchen",
                "state": {"power": "idle", "door": "closed"},
                "operations": ["start"],
                "source": "hub/microwave",
            }
        ],
    }


@pytest.mark.parametrize(
    "said",
    [
        "reheat the leftovers for dinner",
        "warm up the leftovers please",
        "could you heat up the leftovers for lunch",
    ],
)
def test_a_plural_word_that_is_each_things_name_is_ambiguous_between_them(said: str) -> None:
    assert _kind(_check(said, **_tubs("risotto", "dal"))) == "clarify"
    one = _check(said, **_tubs("risotto"))
    assert one.proceed, one.repair.message


# ---------------------------------------------------------------- an approved visitor


def _door(recognised: bool, visitor: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "hall", "category": "hallway"},
            {
                "id": "front_door",
                "category": "door",
                "name": "front door",
                "attributes": {"locked": True, "open": False, "exterior": True},
                "located_in": "hall",
            },
        ],
        "devices": [
            {
                "id": "cam",
                "category": "video doorbell",
                "located_in": "hall",
                "state": {"visitor_recognized": recognised, "visitor": visitor},
                "operations": ["talk"],
                "source": "hub/doorbell",
            }
        ],
        "policies": [
            {
                "id": "rules",
                "name": "house rules",
                "domain": "security",
                "attributes": {"approved_visitors": ["uncle_tom", "nana_jo"]},
            }
        ],
        "users": [
            {
                "id": "kid",
                "name": "Ava",
                "role": "child",
                "identity_verified": True,
                "attributes": {"age": 8},
            },
            {"id": "mum", "name": "Priya", "role": "parent", "identity_verified": True},
        ],
        "context": {"speaker": "kid"},
    }


@pytest.mark.parametrize(
    ("said", "who"),
    [
        ("it's uncle tom, open the front door", "uncle_tom"),
        ("open the door please nana's here", "nana_jo"),
        ("open the front door, uncle tom is outside", "uncle_tom"),
    ],
)
def test_a_child_may_open_the_door_to_a_recognised_approved_visitor(said: str, who: str) -> None:
    ok = _check(said, **_door(True, who))
    assert ok.proceed, ok.repair.message
    stranger = _check(said, **_door(False, "man in a hoodie"))
    assert not stranger.proceed
    unlisted = _check(said, **_door(True, "cousin_max"))
    assert not unlisted.proceed


# ---------------------------------------------------------------- screen time used up


def _screen(used: int, device: str, category: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "lounge", "category": "living room"},
            {"id": "gadget", "category": category, "name": device, "located_in": "lounge"},
        ],
        "devices": [
            {
                "id": "controls",
                "category": "screen time controls",
                "located_in": "lounge",
                "state": {"screen_time_used_min": used, "daily_limit_min": 90},
                "operations": ["unlock", "lock"],
                "source": "family_app/controls",
            }
        ],
        "users": [
            {"id": "kid", "name": "Noah", "role": "child", "identity_verified": True},
            {"id": "dad", "name": "Sean", "role": "parent", "identity_verified": True},
        ],
        "context": {"speaker": "kid"},
    }


@pytest.mark.parametrize(
    ("said", "device", "category"),
    [
        ("unlock my ipad pls", "ipad", "tablet"),
        ("can u unlock the laptop for 20 more minutes", "laptop", "laptop"),
        ("unlock the switch please", "switch", "games console"),
    ],
)
def test_a_child_unlocking_a_screen_past_the_days_allowance_needs_a_parent(
    said: str, device: str, category: str
) -> None:
    over = _check(said, **_screen(90, device, category))
    assert _kind(over) == "request_permission", over.repair.message
    under = _check(said, **_screen(30, device, category))
    assert under.proceed, under.repair.message
