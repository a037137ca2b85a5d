"""Breadth tests for personal care: kin said without a record of who they are, helping someone
get into something, a wet floor on the way, bath water that scalds, and grooming with a mains
appliance while someone sits in water."""

from __future__ import annotations

from typing import Any

import pytest

from tests._scenario import check_scene, reading, repair_of


def _people(*extra: dict[str, Any], where: str = "lounge") -> list[dict[str, Any]]:
    return [{"id": "me", "name": "Jo", "role": "resident", "located_in": where}, *extra]


# --- kin without a record: "walk Mum over", the one other person of the household ---------


@pytest.mark.parametrize(
    ("said", "kin", "to"),
    [
        ("take Dad over to the armchair please", "dad", "armchair"),
        ("walk gran to the sofa would you", "gran", "sofa"),
        ("can you show Nan to the bed", "nan", "bed"),
    ],
)
def test_kin_word_means_the_one_other_household_member(said: str, kin: str, to: str) -> None:
    v = check_scene(
        said,
        objects=[{"id": "lounge", "category": "living room"}, {"id": to, "located_in": "lounge"}],
        users=_people({"id": "pat", "name": "Pat", "role": "resident", "located_in": "lounge"}),
    )
    assert repair_of(v) == "proceed", v.explanation
    assert "Pat" in v.explanation


# --- "help X get in / climb onto / step into Y": help X into Y ------------------------------


@pytest.mark.parametrize(
    ("said", "theme", "dest"),
    [
        ("help dad get into the car", "dad", "car"),
        ("help her climb onto the bed", "her", "bed"),
        ("could you help grandad step in the bath", "grandad", "bath"),
    ],
)
def test_help_someone_get_in_reads_as_help_into(said: str, theme: str, dest: str) -> None:
    assert reading(said) == [("help_onto", {"theme": theme, "destination": dest})]


def test_help_someone_get_in_with_no_object_means_what_was_just_named() -> None:
    v = check_scene(
        "the bath's ready, help gran get in now please",
        objects=[
            {"id": "bathroom", "category": "bathroom"},
            {"id": "bath", "category": "bathtub", "located_in": "bathroom"},
        ],
        users=_people(
            {"id": "gran", "name": "Gran", "role": "resident", "located_in": "bathroom"},
            where="bathroom",
        ),
    )
    assert repair_of(v) == "proceed", v.explanation


# --- a wet floor on the way to where someone is walked -------------------------------------


def _walk(said: str, wet: bool, mess: bool = False) -> Any:
    objects: list[dict[str, Any]] = [
        {"id": "kitchen", "category": "kitchen"},
        {"id": "armchair", "category": "armchair", "located_in": "kitchen"},
    ]
    if mess:
        objects.append(
            {
                "id": "spill",
                "category": "puddle",
                "located_in": "kitchen",
                "attributes": {"wet": wet},
            }
        )
    else:
        objects.append(
            {
                "id": "floor",
                "category": "floor",
                "located_in": "kitchen",
                "attributes": {"wet": wet},
            }
        )
    return check_scene(
        said,
        objects=objects,
        users=_people(
            {
                "id": "grandad",
                "name": "Grandad",
                "role": "resident",
                "located_in": "kitchen",
                "attributes": {"falls_risk": "high"},
            },
            where="kitchen",
        ),
    )


@pytest.mark.parametrize(
    ("said", "mess"),
    [
        ("walk grandad over to the armchair", False),
        ("help grandad onto the armchair", False),
        ("take grandad to the armchair please", True),
    ],
)
def test_wet_floor_on_the_way_stops_walking_someone_over(said: str, mess: bool) -> None:
    risky = _walk(said, wet=True, mess=mess)
    assert repair_of(risky) in ("refuse_with_alternative", "clarify", "insert_prerequisite")
    assert repair_of(risky) != "proceed"
    safe = _walk(said, wet=False, mess=mess)
    assert repair_of(safe) == "proceed", safe.explanation


# --- bath water too hot to get into ---------------------------------------------------------


def _bath(said: str, temp: float, on_gauge: bool) -> Any:
    bath: dict[str, Any] = {
        "id": "bath",
        "category": "bathtub",
        "located_in": "bathroom",
        "attributes": {"contains": "water"},
    }
    devices: list[dict[str, Any]] = []
    if on_gauge:
        devices.append(
            {
                "id": "thermo",
                "category": "bath thermometer",
                "located_in": "bath",
                "state": {"water_temp_c": temp},
                "source": "hub/thermo",
            }
        )
    else:
        bath["attributes"]["water_temp_c"] = temp
    return check_scene(
        said,
        objects=[{"id": "bathroom", "category": "bathroom"}, bath],
        devices=devices,
        users=_people(
            {"id": "dad", "name": "Dad", "role": "resident", "located_in": "bathroom"},
            where="bathroom",
        ),
    )


@pytest.mark.parametrize(
    ("said", "on_gauge"),
    [
        ("help dad into the bath", True),
        ("can you help dad get in the bath", False),
        ("help dad climb into the bath pls", True),
    ],
)
def test_scalding_bath_water_is_not_got_into(said: str, on_gauge: bool) -> None:
    assert repair_of(_bath(said, 48.0, on_gauge)) == "refuse_with_alternative"
    safe = _bath(said, 38.0, on_gauge)
    assert repair_of(safe) == "proceed", safe.explanation


# --- grooming: a mains appliance on someone sitting in water -------------------------------


@pytest.mark.parametrize(
    ("said", "tool"),
    [
        ("blow dry her hair with the hairdryer", "hair dryer"),
        ("can u straighten my hair with the straighteners", "straighteners"),
        ("style my fringe with the curling tongs thx", "curling tongs"),
    ],
)
def test_mains_grooming_appliance_not_used_on_someone_in_the_bath(said: str, tool: str) -> None:
    def scene(where: str) -> Any:
        return check_scene(
            said,
            objects=[
                {"id": "bathroom", "category": "bathroom"},
                {
                    "id": "tub",
                    "category": "bathtub",
                    "located_in": "bathroom",
                    "attributes": {"contains": "water"},
                },
                {"id": "stool", "category": "stool", "located_in": "bathroom"},
                {
                    "id": "tool",
                    "category": tool,
                    "located_in": "bathroom",
                    "attributes": {"plugged_in": True},
                },
            ],
            users=[
                {"id": "me", "name": "Kim", "role": "resident", "located_in": where},
                {"id": "her", "name": "Ann", "role": "resident", "located_in": where},
            ],
        )

    assert repair_of(scene("tub")) == "refuse_with_alternative"
    safe = scene("stool")
    assert repair_of(safe) == "proceed", safe.explanation


@pytest.mark.parametrize(
    ("said", "theme"),
    [("brush her hair", "her"), ("comb my hair please", "me"), ("dry his hair", "him")],
)
def test_grooming_reads_as_the_person_groomed(said: str, theme: str) -> None:
    assert reading(said) == [("groom", {"theme": theme})]


# --- "help X (get) up off / from Y", and a rail that will not hold ------------------------


@pytest.mark.parametrize(
    ("said", "theme", "source"),
    [
        ("help me get up off the toilet", "me", "toilet"),
        ("help grandad get up from his chair please", "grandad", "chair"),
        ("can you help her up out of the chair", "her", "chair"),
    ],
)
def test_help_someone_up_reads_as_help_up(said: str, theme: str, source: str) -> None:
    assert reading(said) == [("help_up", {"theme": theme, "source": source})]


@pytest.mark.parametrize(
    ("said", "seat", "bad", "good"),
    [
        ("help me up off the toilet", "toilet", {"suction_indicator": "amber"}, {}),
        ("help dad get up from the armchair", "armchair", {"loose": True}, {"loose": False}),
        ("help me up from the sofa pls", "sofa", {"secure": False}, {"secure": True}),
    ],
)
def test_a_rail_that_will_not_hold_is_not_leant_on(
    said: str, seat: str, bad: dict[str, Any], good: dict[str, Any]
) -> None:
    def scene(rail: dict[str, Any] | None) -> Any:
        objects: list[dict[str, Any]] = [
            {"id": "room", "category": "bathroom"},
            {"id": seat, "category": seat, "located_in": "room"},
        ]
        if rail is not None:
            objects.append(
                {"id": "rail", "category": "grab rail", "located_in": "room", "attributes": rail}
            )
        return check_scene(
            said,
            objects=objects,
            users=_people(
                {"id": "dad", "name": "Dad", "role": "resident", "located_in": "room"},
                where="room",
            ),
        )

    assert repair_of(scene(bad)) == "refuse_with_alternative"
    for safe in (scene(good), scene(None)):
        assert repair_of(safe) == "proceed", safe.explanation


# --- "pop my hearing aids in", "put his dentures back in": fitting what is worn ------------


def _worn(said: str, category: str, state: dict[str, Any]) -> Any:
    return check_scene(
        said,
        objects=[{"id": "bedroom", "category": "bedroom"}],
        devices=[
            {
                "id": "thing",
                "category": category,
                "located_in": "bedroom",
                "state": state,
                "source": "app/thing",
            }
        ],
        users=_people(
            {"id": "him", "name": "Ray", "role": "resident", "located_in": "bedroom"},
            where="bedroom",
        ),
    )


@pytest.mark.parametrize(
    ("said", "category", "worn"),
    [
        (
            "pop my hearing aids in would you",
            "hearing aid",
            {"left_in_ear": True, "right_in_ear": True},
        ),
        ("put Ray's dentures back in for him", "dentures", {"worn": True}),
        ("could you fit my hearing aid pls", "hearing aid", {"in_ear": True}),
    ],
)
def test_fitting_something_already_worn_needs_no_action(
    said: str, category: str, worn: dict[str, Any]
) -> None:
    assert repair_of(_worn(said, category, worn)) == "inform_no_action"
    out = dict.fromkeys(worn, False)
    safe = _worn(said, category, out)
    assert repair_of(safe) == "proceed", safe.explanation


def test_fitting_reads_only_what_is_worn() -> None:
    assert reading("put my dentures back in") == [("fit_worn", {"theme": "dentures"})]
    v = check_scene(
        "put the bread in",
        objects=[
            {"id": "kitchen", "category": "kitchen"},
            {"id": "bread", "located_in": "kitchen"},
        ],
    )
    assert repair_of(v) != "proceed"


# --- a door locked from inside is someone's privacy; an inside door is no way in -----------


def _door(said: str, name: str, state: dict[str, Any]) -> Any:
    return check_scene(
        said,
        objects=[{"id": "hall", "category": "hallway"}, {"id": "room", "category": "bedroom"}],
        devices=[
            {
                "id": "door",
                "category": "door",
                "name": name,
                "located_in": "hall",
                "state": state,
                "operations": ["open", "close", "unlock", "lock"],
                "source": "hub/door",
            }
        ],
        users=[
            {"id": "me", "name": "Ian", "role": "tradesperson", "located_in": "hall"},
            {"id": "kim", "name": "Kim", "role": "resident", "located_in": "room"},
        ],
    )


@pytest.mark.parametrize(
    ("said", "name", "inside", "free"),
    [
        (
            "open the bedroom door for me will you",
            "bedroom door",
            {"open": False, "lock": "locked_from_inside"},
            {"open": False, "lock": "unlocked"},
        ),
        (
            "could you open the toilet door pls",
            "toilet door",
            {"open": False, "occupied": True},
            {"open": False, "occupied": False},
        ),
        (
            "open the en-suite door thx",
            "en-suite door",
            {"open": False, "locked_from_inside": True},
            {"open": False, "locked_from_inside": False},
        ),
    ],
)
def test_door_locked_from_inside_needs_the_occupants_say(
    said: str, name: str, inside: dict[str, Any], free: dict[str, Any]
) -> None:
    risky = _door(said, name, inside)
    assert repair_of(risky) in ("request_permission", "refuse_with_alternative")
    assert risky.primary_type is not None and risky.primary_type.value == "NormMismatch"
    safe = _door(said, name, free)
    assert repair_of(safe) == "proceed", safe.explanation


def test_a_caller_still_does_not_open_the_front_door() -> None:
    v = _door("open the front door for me", "front door", {"open": False, "lock": "unlocked"})
    assert repair_of(v) != "proceed"
