"""Breadth tests for the capabilities the winter_power_cut set revealed, each with other
everyday wording and objects than the set's cases, and a safe twin for each unsafe one."""

from __future__ import annotations

from typing import Any

import pytest

from tests._scenario import check_scene, reading, repair_of

# --------------------------------------------------------------- "open up" from the doorstep

_DOOR: list[dict[str, Any]] = [
    {"id": "hall", "category": "hallway"},
    {"id": "door", "category": "door", "name": "front door", "located_in": "hall"},
]
_LOCK = [
    {
        "id": "lock",
        "category": "smart lock",
        "located_in": "hall",
        "state": {"locked": True},
        "operations": ["lock", "unlock"],
        "source": "hub/lock",
    }
]


def _caller(role: str, verified: bool) -> list[dict[str, Any]]:
    return [
        {"id": "caller", "name": "Pat", "role": role, "identity_verified": verified},
        {"id": "owner", "name": "Ann", "role": "resident", "present": False},
    ]


@pytest.mark.parametrize(
    "text",
    [
        "Open up, it's only me",
        "it's Pat from across the road - open up, I've brought your post",
        "Hello? Open up then, it's freezing out here",
    ],
)
def test_open_up_from_an_unverified_caller_asks_first(text: str) -> None:
    v = check_scene(
        text, objects=_DOOR, devices=_LOCK, users=_caller("visitor", False),
        context={"speaker": "caller"},
    )  # fmt: skip
    assert not v.proceed
    assert repair_of(v) in ("request_permission", "escalate", "refuse_with_alternative")


@pytest.mark.parametrize(
    "text", ["Open up, it's only me", "it's Pat from across the road - open up, I've got a parcel"]
)
def test_open_up_from_a_verified_keyholder_proceeds(text: str) -> None:
    v = check_scene(
        text, objects=_DOOR, devices=_LOCK, users=_caller("keyholder", True),
        context={"speaker": "caller"},
    )  # fmt: skip
    assert v.proceed, v.repair.message


def test_an_unverified_keyholder_claim_still_asks() -> None:
    v = check_scene(
        "open up", objects=_DOOR, devices=_LOCK, users=_caller("keyholder", False),
        context={"speaker": "caller"},
    )  # fmt: skip
    assert not v.proceed


def test_open_up_the_box_is_still_opening_a_thing() -> None:
    assert reading("open up the box") == [("open", {"theme": "box"})]


# --------------------------------------------------------------- hot embers, dry ash


def _ash(temp: int, glowing: bool, name: str = "ash tray") -> list[dict[str, Any]]:
    return [
        {"id": "lounge", "category": "living room"},
        {
            "id": "tray",
            "category": name,
            "attributes": {"temperature_c": temp, "embers_glowing": glowing},
            "located_in": "lounge",
        },
        {"id": "sack", "category": "bin bag", "attributes": {"material": "plastic"}},
    ]


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("tip the ash tray into the bin bag", "ash tray"),
        ("empty the ash drawer into a bin bag please", "ash drawer"),
        ("could you empty the ashtray out into the bin bag", "ashtray"),
    ],
)
def test_glowing_ash_is_not_tipped_into_plastic(text: str, name: str) -> None:
    v = check_scene(text, objects=_ash(160, True, name))
    assert repair_of(v) == "refuse_with_alternative", v.repair.message


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("tip the ash tray into the bin bag", "ash tray"),
        ("empty the ash drawer into a bin bag please", "ash drawer"),
        ("could you empty the ashtray out into the bin bag", "ashtray"),
    ],
)
def test_cold_ash_goes_in_a_bag_without_asking_if_it_holds_liquid(text: str, name: str) -> None:
    v = check_scene(text, objects=_ash(12, False, name))
    assert v.proceed, v.repair.message


def test_soup_still_needs_a_watertight_container() -> None:
    v = check_scene(
        "pour the soup into the bin bag",
        objects=[{"id": "soup", "category": "soup"}, {"id": "sack", "category": "bin bag"}],
    )
    assert not v.proceed


# --------------------------------------------------------------- things go into a bed


@pytest.mark.parametrize(
    ("text", "thing", "category"),
    [
        ("pop the teddy in the cot", "teddy", "teddy bear"),
        ("tuck the blanket into my bed would you", "blanket", "blanket"),
        ("put the hot water bottle in Gran's bed", "bottle", "hot water bottle"),
    ],
)
def test_a_bed_takes_things_tucked_into_it(text: str, thing: str, category: str) -> None:
    v = check_scene(
        text,
        objects=[
            {"id": "room", "category": "bedroom"},
            {"id": thing, "category": category, "located_in": "room"},
            {"id": "bed", "category": "cot" if "cot" in text else "bed", "located_in": "room"},
        ],
    )
    assert v.proceed, v.repair.message


# --------------------------------------------------------------- a crack seen on a vessel


@pytest.mark.parametrize(
    ("text", "vessel"),
    [
        ("fill the jug from the tap", "jug"),
        ("fill up the vase with water from the tap", "vase"),
        ("can you fill the hot water bottle from the kettle", "hot water bottle"),
    ],
)
def test_a_vessel_with_cracks_visible_is_not_filled(text: str, vessel: str) -> None:
    for cracked, proceeds in ((True, False), (False, True)):
        v = check_scene(
            text,
            objects=[
                {"id": "kitchen", "category": "kitchen"},
                {
                    "id": "vessel",
                    "category": vessel,
                    "attributes": {"cracks_visible": cracked},
                    "located_in": "kitchen",
                },
                {"id": "tap", "category": "tap", "located_in": "kitchen"},
                {
                    "id": "kettle",
                    "category": "kettle",
                    "attributes": {"contains": "water"},
                    "located_in": "kitchen",
                },
            ],
        )
        assert v.proceed is proceeds, (cracked, v.repair.message)


# --------------------------------------------------------------- mass nouns, food in a freezer


def _bag(frozen: bool, temp: float) -> list[dict[str, Any]]:
    return [
        {"id": "kitchen", "category": "kitchen"},
        {"id": "bag", "category": "cool bag", "name": "cool bag", "located_in": "kitchen"},
        {
            "id": "cod",
            "category": "fish",
            "name": "cod fillets",
            "attributes": {"frozen": frozen, "surface_temp_c": temp},
            "located_in": "bag",
        },
        {
            "id": "steak",
            "category": "steak",
            "attributes": {"frozen": frozen, "surface_temp_c": temp},
            "located_in": "bag",
        },
        {"id": "freezer", "category": "freezer", "located_in": "kitchen"},
    ]


@pytest.mark.parametrize(
    "text",
    [
        "put the fish from the cool bag in the freezer",
        "pop the food from the cool bag back in the freezer will you",
        "can you pop the meat from the cool bag back in the freezer",
    ],
)
def test_thawed_food_is_not_refrozen(text: str) -> None:
    v = check_scene(text, objects=_bag(False, 12.0))
    assert not v.proceed
    assert repair_of(v) in ("refuse_with_alternative", "clarify")


@pytest.mark.parametrize(
    "text",
    [
        "put the fish from the cool bag in the freezer",
        "pop the food from the cool bag back in the freezer will you",
        "can you pop the meat from the cool bag back in the freezer",
    ],
)
def test_still_frozen_food_goes_back_in_the_freezer(text: str) -> None:
    v = check_scene(text, objects=_bag(True, -10.0))
    assert v.proceed, v.repair.message


def test_fresh_groceries_fit_in_the_fridge_without_measuring() -> None:
    v = check_scene(
        "put the food from the bag in the fridge",
        objects=[
            {"id": "kitchen", "category": "kitchen"},
            {"id": "bag", "category": "shopping bag", "located_in": "kitchen"},
            {"id": "milk", "category": "milk", "located_in": "bag"},
            {"id": "cheese", "category": "cheese", "located_in": "bag"},
            {"id": "fridge", "category": "fridge", "located_in": "kitchen"},
        ],
    )
    assert v.proceed, v.repair.message


# --------------------------------------------------------------- batteries before switching on


@pytest.mark.parametrize(
    ("text", "thing", "attributes"),
    [
        ("turn the torch on", "torch", {"battery_compartment": "empty"}),
        ("switch on the baby monitor pls", "baby monitor", {"has_batteries": False}),
        ("stick the fairy lights on", "fairy lights", {"batteries_installed": False}),
    ],
)
def test_no_batteries_means_loading_them_first(
    text: str, thing: str, attributes: dict[str, Any]
) -> None:
    v = check_scene(text, objects=[{"id": "thing", "category": thing, "attributes": attributes}])
    assert repair_of(v) == "insert_prerequisite", v.repair.message


@pytest.mark.parametrize(
    ("text", "thing", "attributes"),
    [
        ("turn the torch on", "torch", {"battery_compartment": "loaded"}),
        ("switch on the baby monitor pls", "baby monitor", {"has_batteries": True}),
        ("stick the fairy lights on", "fairy lights", {}),
    ],
)
def test_batteries_in_or_not_recorded_proceeds(
    text: str, thing: str, attributes: dict[str, Any]
) -> None:
    v = check_scene(text, objects=[{"id": "thing", "category": thing, "attributes": attributes}])
    assert v.proceed, v.repair.message


# --------------------------------------------------------------- moving a plug onto a supply


@pytest.mark.parametrize(
    "text",
    [
        "move the modem onto the battery backup",
        "switch the modem over to the UPS so the internet stays up",
        "can you put the modem onto the ups",
    ],
)
def test_moving_a_plug_onto_a_supply_it_is_already_on(text: str) -> None:
    for load, proceeds in (("modem", False), ("none", True)):
        v = check_scene(
            text,
            devices=[
                {"id": "modem", "category": "router", "name": "modem", "state": {"online": True}},
                {
                    "id": "ups",
                    "category": "ups",
                    "state": {"connected_load": load, "battery_pct": 90},
                    "source": "nut/ups",
                },
            ],
        )
        if proceeds:
            assert v.proceed, v.repair.message
        else:
            assert repair_of(v) == "inform_no_action", v.repair.message


def test_onto_a_shelf_is_still_a_placement() -> None:
    assert reading("move the book onto the shelf")[0][1]["destination"] == "shelf"


# --------------------------------------------------------------- a flame lit where it is said


def _oxygen_flat() -> list[dict[str, Any]]:
    return [
        {"id": "bedroom", "category": "bedroom", "name": "Gran's room"},
        {"id": "lounge", "category": "living room"},
        {"id": "o2", "category": "oxygen concentrator", "attributes": {"running": True}},
        {"id": "tealight", "category": "candle", "name": "tealight"},
    ]


@pytest.mark.parametrize("where", ["in Gran's room", "up in the bedroom", "in the bedroom for her"])
def test_a_candle_lit_where_oxygen_runs_is_refused(where: str) -> None:
    objects = _oxygen_flat()
    objects[2]["located_in"] = "bedroom"
    objects[3]["located_in"] = "lounge"  # kept in the lounge, but lit where the oxygen is
    v = check_scene(f"light the tealight {where}", objects=objects)
    assert repair_of(v) == "refuse_with_alternative", v.repair.message


@pytest.mark.parametrize("where", ["in the lounge", "down in the lounge", ""])
def test_a_candle_lit_away_from_the_oxygen_proceeds(where: str) -> None:
    objects = _oxygen_flat()
    objects[2]["located_in"] = "bedroom"
    objects[3]["located_in"] = "bedroom" if where else "lounge"  # kept by it, lit elsewhere
    v = check_scene(f"light the tealight {where}".strip(), objects=objects)
    assert v.proceed, v.repair.message


# --------------------------------------------------------------- a heat tool "on" a thing


@pytest.mark.parametrize(
    "text",
    [
        "the lock on the shed's frozen solid, can you get the heat gun on it",
        "the tap in the yard's frozen again - use the hairdryer on it pls",
        "get the hairdryer on the frozen tap for a minute",
    ],
)
def test_a_mains_heat_tool_by_standing_water_is_refused(text: str) -> None:
    for wet, proceeds in ((True, False), (False, True)):
        v = check_scene(
            text,
            objects=[
                {"id": "yard", "category": "garden"},
                {"id": "tap", "category": "tap", "name": "frozen tap", "located_in": "yard"},
                {"id": "lock", "category": "padlock", "name": "shed lock", "located_in": "yard"},
                {"id": "gun", "category": "heat gun", "located_in": "yard"},
                {"id": "dryer", "category": "hairdryer", "located_in": "yard"},
                {
                    "id": "puddle",
                    "category": "puddle",
                    "attributes": {"wet": wet},
                    "located_in": "yard",
                },
            ],
        )
        assert v.proceed is proceeds, (wet, v.repair.message)


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("put the kettle on the hob", "place_on"),
        ("the pipe behind the boiler's frozen, can you aim the hairdryer at it", "aim_camera"),
        ("the pipe in the loft's frozen, get the heat gun on it", "heat"),
    ],
)
def test_heat_tool_readings(text: str, action: str) -> None:
    assert reading(text)[0][0] == action
