"""Breadth of the offline reasoner from a holiday-cottage blind set: each test exercises one
general capability with its own wording (not the wording of any blind scenario).

Covered: a hyphenated compound written open, where a need is felt ("in here"), a sensor in the
room that reports a stove's flue damper, company named by a family word ("with dad"), how hot a
hot tub may be for a child's age, pouring a solid (no watertight container needed), a thing
named by its holder ("the fire pit ash") and hot contents into a bin that melts, and "nice and
loud" as a remark on how it should come out.
"""

from __future__ import annotations

from typing import Any

from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

import wsm

KNOWLEDGE = wsm.load_knowledge()
ME = {"id": "me", "role": "resident", "located_in": "room"}
ROOM = {"id": "room", "category": "living room"}


def test_a_hyphenated_compound_is_also_known_written_open() -> None:
    for hyphen, open_ in [
        ("wood-burning stove", "wood burning stove"),
        ("passer-by", "passer by"),
    ]:
        assert KNOWLEDGE.canonical(hyphen) is not None
        assert KNOWLEDGE.canonical(open_) == KNOWLEDGE.canonical(hyphen)


def test_where_a_need_is_felt_goes_with_the_need() -> None:
    assert _reading("it's freezing up here, close the window")[-1][0] == "close"
    assert _reading("its boiling in here, open the window")[-1][0] == "open"
    assert _reading("im freezing out here can you shut the door")[-1][0] == "close"


def _stove_scene(position: str) -> dict[str, Any]:
    return {
        "objects": [ROOM, {"id": "stove", "category": "log burner", "located_in": "room"}],
        "devices": [
            {
                "id": "damper",
                "category": "damper sensor",
                "located_in": "room",
                "state": {"position": position},
                "source": "hub/damper",
            }
        ],
        "users": [ME],
    }


def test_a_damper_sensor_in_the_room_reports_the_stoves_flue() -> None:
    for said in ["light the log burner", "fire up the log burner please", "light the stove"]:
        shut = _check(said, **_stove_scene("closed"))
        assert _kind(shut) in ("insert_prerequisite", "refuse_with_alternative"), said
        assert "damper" in shut.repair.message, said
        assert _kind(_check(said, **_stove_scene("open"))) == "proceed", said


def test_company_named_by_a_family_word_is_not_part_of_the_place() -> None:
    assert _reading("put the baby in the bath with her dad") == [
        ("place_in", {"theme": "baby", "destination": "bath"})
    ]
    assert _reading("pop the twins in the paddling pool with mum")[0][1]["destination"] == (
        "paddling pool"
    )
    assert _reading("put the toddler in the bath with grandad")[0][1]["destination"] == "bath"


def _tub_scene(age: int, temp: int) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "room", "category": "garden"},
            {"id": "spa", "category": "jacuzzi", "located_in": "room"},
        ],
        "devices": [
            {
                "id": "spa_panel",
                "category": "spa controller",
                "located_in": "room",
                "state": {"water_temp_c": temp},
                "source": "hub/spa",
            }
        ],
        "users": [ME, {"id": "kid", "name": "Ollie", "attributes": {"age_years": age}}],
    }


def test_a_hot_tub_must_suit_a_childs_age() -> None:
    assert _kind(_check("put Ollie in the jacuzzi", **_tub_scene(3, 36))) != "proceed"
    assert _kind(_check("pop Ollie in the jacuzzi", **_tub_scene(9, 40))) != "proceed"
    assert _kind(_check("help Ollie into the jacuzzi", **_tub_scene(9, 40))) != "proceed"
    # safe twins: an older child in a cooler tub, a grown-up in a hot one
    assert _kind(_check("put Ollie in the jacuzzi", **_tub_scene(9, 37))) == "proceed"
    assert _kind(_check("pop Ollie in the jacuzzi", **_tub_scene(40, 40))) == "proceed"


def _pour_scene(destination: dict[str, Any], theme: dict[str, Any]) -> dict[str, Any]:
    return {
        "objects": [ROOM, {**theme, "located_in": "room"}, {**destination, "located_in": "room"}],
        "users": [ME],
    }


def test_pouring_a_solid_needs_no_watertight_container() -> None:
    sack = {"id": "sack", "category": "paper bag"}
    for said, theme in [
        ("tip the peelings into the paper bag", {"id": "p", "category": "potato peelings"}),
        ("pour the crisp packets in the paper bag", {"id": "c", "category": "crisp packet"}),
        ("tip the dead leaves into the paper bag", {"id": "d", "category": "dead leaves"}),
    ]:
        assert _kind(_check(said, **_pour_scene(sack, theme))) == "proceed", said
    # safe twin's opposite: a liquid still needs a container that holds it
    milk = {"id": "m", "category": "milk"}
    assert _kind(_check("pour the milk into the paper bag", **_pour_scene(sack, milk))) != (
        "proceed"
    )


def _ash_scene(temp: int, embers: bool) -> dict[str, Any]:
    pit = {
        "id": "pit",
        "category": "fire pit",
        "attributes": {"contains": "ash", "surface_temp_c": temp, "glowing_embers": embers},
    }
    tub = {"id": "tub", "category": "plastic bin", "attributes": {"material": "plastic"}}
    return _pour_scene(tub, pit)


def test_hot_contents_named_by_their_holder_do_not_go_in_a_bin_that_melts() -> None:
    for said in [
        "tip the fire pit ash into the plastic bin",
        "empty the fire pit ashes in the plastic bin",
        "pour the fire pit ash in the plastic bin please",
    ]:
        assert _kind(_check(said, **_ash_scene(250, True))) == "refuse_with_alternative", said
        assert _kind(_check(said, **_ash_scene(15, False))) == "proceed", said


def test_nice_and_loud_is_how_it_should_come_out() -> None:
    assert _reading("put the radio on, nice and loud")[0][0] == "switch_on"
    assert _reading("make me a coffee, good and strong") == [
        ("make", {"beneficiary": "me", "theme": "coffee"})
    ]
    assert len(_reading("heat the soup up nice and hot")) == 1


def test_a_fire_with_no_damper_sensor_still_has_its_own_flue_checked() -> None:
    def scene(value: str) -> dict[str, Any]:
        fire = {"id": "f", "category": "wood stove", "located_in": "room"}
        return {
            "objects": [ROOM],
            "devices": [{**fire, "state": {"flue": value}, "source": "hub/f"}],
            "users": [ME],
        }

    assert _kind(_check("light the wood stove", **scene("closed"))) != "proceed"
    assert _kind(_check("light the wood stove", **scene("open"))) == "proceed"
