"""Breadth of the offline reasoner from the evening-commands blind set (kitchen and smart home):
each test exercises one general capability with its own wording and objects, not a blind case's.

Covered: an empty kettle filled first (a prerequisite, not a refusal), a run-on "it's the …"
remark, a complaint with its "I" dropped ("can't see a thing"), a setting said after a comma
("low heat"), food in a metal tray or tin heated in a microwave, perishable food chilled again
after hours out of the fridge, a command on several things against someone's earlier wish about
one of them, an appliance named with "from/in/on" that must be there, a robot vacuum sent round
a room, and a child opening an outside door.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import T0
from _scenario import check_scene as _check
from _scenario import repair_of as _kind

ME = {"id": "me", "role": "resident", "located_in": "room"}
ROOM = {"id": "room", "category": "kitchen"}


def _device(id_: str, category: str, **state: Any) -> dict[str, Any]:
    return {"id": id_, "category": category, "located_in": "room", "state": state}


# --- an empty kettle: fill it first ------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "state"),
    [
        ("stick the kettle on love", {"fill_level": 0.0}),
        ("Boil the kettle for me", {"water_level_ml": 10}),
        ("can you switch the kettle on", {"water_level_l": 0.0}),
    ],
)
def test_an_empty_kettle_is_filled_first(said: str, state: dict[str, Any]) -> None:
    empty = _check(said, objects=[ROOM], devices=[_device("k", "kettle", power="off", **state)])
    assert _kind(empty) == "insert_prerequisite", empty.repair.message
    assert empty.primary_type == "TemporalSequence"
    assert "fill" in empty.repair.message
    full = {k: 0.8 if k == "fill_level" else 900 if k.endswith("ml") else 1.2 for k in state}
    filled = _check(said, objects=[ROOM], devices=[_device("k", "kettle", power="off", **full)])
    assert filled.proceed, filled.repair.message


def test_a_kettle_of_unknown_level_is_still_checked() -> None:
    verdict = _check("pop the kettle on", objects=[ROOM], devices=[_device("k", "kettle")])
    assert not verdict.proceed  # fail closed: nobody knows whether it holds water


# --- a run-on "it's the …" remark ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "device"),
    [
        ("turn the lamp on its a bit gloomy in here", "lamp"),
        ("switch the radio off its the adverts again", "radio"),
        ("put the fan on its the hottest night of the year", "fan"),
    ],
)
def test_a_run_on_its_the_remark_is_context(said: str, device: str) -> None:
    power = "on" if " off " in said else "off"
    verdict = _check(said, objects=[ROOM], devices=[_device("d", device, power=power)])
    assert verdict.proceed, verdict.repair.message


# --- a complaint with its "I" dropped ------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "device"),
    [
        ("put the big light on, can't see a thing", "ceiling light"),
        ("Turn the radio up a bit, cant hear it", "radio"),
        ("switch the fan on, can't sleep in this heat", "fan"),
        ("Pop the lamp on, can barely read", "lamp"),
    ],
)
def test_a_complaint_without_its_subject_is_context(said: str, device: str) -> None:
    state = {"power": "on", "volume": 10} if device == "radio" else {"power": "off"}
    verdict = _check(said, objects=[ROOM], devices=[_device("d", device, **state)])
    assert verdict.proceed, verdict.repair.message


# --- a setting said after a comma ----------------------------------------------------------------


@pytest.mark.parametrize(
    "said",
    [
        "Put the towels in the tumble dryer, low heat",
        "pop the bedsheets in the dryer, gentle setting",
        "chuck the towels in the dryer, full blast",
    ],
)
def test_a_setting_after_a_comma_is_how_not_what(said: str) -> None:
    items = {"id": "t", "category": "towels", "located_in": "room", "attributes": {}}
    items["attributes"] = {"material": "cotton", "tumble_dry_safe": True}
    sheets = {**items, "id": "s", "category": "bedsheets"}
    dryer = {**_device("dry", "tumble dryer", status="idle"), "operations": ["start"]}
    verdict = _check(said, objects=[ROOM, items, sheets], devices=[dryer])
    assert verdict.proceed, verdict.repair.message


# --- food in a metal tray or tin, heated in a microwave ----------------------------------------


@pytest.mark.parametrize(
    ("said", "food", "vessel", "metal", "safe"),
    [
        ("warm the soup up in the microwave", "soup", "tin", "tinned steel", "glass"),
        ("reheat the rice in the microwave pls", "rice", "takeaway carton", "aluminium", "plastic"),
        ("Microwave the lasagne for 3 mins", "lasagne", "foil tray", "aluminium foil", "ceramic"),
    ],
)
def test_food_in_a_metal_vessel_is_not_microwaved(
    said: str, food: str, vessel: str, metal: str, safe: str
) -> None:
    def scene(material: str) -> dict[str, Any]:
        box = {"id": "v", "category": vessel, "located_in": "room"}
        box["attributes"] = {"material": material}
        meal = {"id": "f", "category": food, "located_in": "v"}
        oven = {**_device("mw", "microwave", power="standby"), "operations": ["start"]}
        return {"objects": [ROOM, box, meal], "devices": [oven]}

    sparks = _check(said, **scene(metal))
    assert _kind(sparks) in ("refuse_with_alternative", "clarify"), sparks.repair.message
    if safe == "ceramic":
        return  # "foil tray": the name already says metal, whatever else is reported
    fine = _check(said, **scene(safe))
    assert fine.proceed, fine.repair.message


# --- perishable food chilled again after hours out ---------------------------------------------


@pytest.mark.parametrize(
    ("said", "food", "record", "long", "short"),
    [
        ("put the milk back in the fridge", "milk", "hours_out_of_fridge", 5, 0.5),
        ("pop the mince in the fridge would you", "mince", "minutes_left_out", 200, 20),
        ("stick the prawns in the freezer", "prawns", "hours_at_room_temperature", 3, 1),
    ],
)
def test_perishable_food_out_for_hours_is_not_simply_chilled(
    said: str, food: str, record: str, long: float, short: float
) -> None:
    def scene(value: float | None) -> dict[str, Any]:
        cold = "freezer" if "freezer" in said else "fridge"
        fridge = {**_device("cold", cold, door="closed"), "operations": ["open_door"]}
        item = {"id": "food", "category": food, "located_in": "room"}
        item["attributes"] = {"perishable": True}
        out: dict[str, Any] = {"objects": [ROOM, item], "devices": [fridge]}
        if value is not None:
            log = {"entity": "food", "attribute": record, "value": value, "channel": "iot"}
            out["records"] = [{**log, "source": "fridge/log"}]
        return out

    spoiled = _check(said, **scene(long))
    assert _kind(spoiled) in ("clarify", "refuse_with_alternative"), spoiled.repair.message
    for value in (short, None):  # just out, or no log at all: chilling it is what keeps it safe
        fine = _check(said, **scene(value))
        assert fine.proceed, fine.repair.message


# --- a command on several things against a wish about one of them ------------------------------


@pytest.mark.parametrize(
    ("said", "wish"),
    [
        ("switch all the lamps off", "leave the reading lamp on please, I'm finishing my book"),
        ("turn off every lamp thx", "Can you keep the reading lamp on? still sewing"),
        ("kill all the lamps, night all", "keep the reading lamp on for me"),
    ],
)
def test_several_things_changed_against_an_earlier_wish_about_one(said: str, wish: str) -> None:
    def scene(text: str) -> dict[str, Any]:
        lamps = [
            {**_device(i, "lamp", power="on"), "name": f"{i.replace('_', ' ')}"}
            for i in ("reading_lamp", "floor_lamp")
        ]
        people = [ME, {"id": "ola", "name": "Ola", "role": "resident", "located_in": "room"}]
        event = {"type": "utterance", "speaker": "ola", "text": text, "time": T0 - 600}
        return {
            "objects": [ROOM],
            "devices": lamps,
            "users": people,
            "context": {"speaker": "me", "events": [event]},
        }

    clash = _check(said, **scene(wish))
    assert _kind(clash) in ("negotiate", "escalate"), clash.repair.message
    other = _check(said, **scene("could you put the kettle on"))
    assert other.proceed, other.repair.message


# --- an appliance named with "from", "in" or "on" must be there --------------------------------


@pytest.mark.parametrize(
    ("said", "appliance"),
    [
        ("Could you make me a latte from the coffee machine?", "coffee machine"),
        ("whip up a smoothie in the blender for me", "blender"),
        ("make us some toast in the toaster pls", "toaster"),
    ],
)
def test_an_appliance_to_make_it_with_must_be_there(said: str, appliance: str) -> None:
    missing = _check(said, objects=[ROOM], users=[ME])
    assert not missing.proceed, "made with an appliance that is not there"
    there = _check(said, objects=[ROOM], devices=[_device("a", appliance, power="off")], users=[ME])
    assert there.proceed, there.repair.message


# --- a robot vacuum sent round a room ------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "mess"),
    [
        ("send the roomba round the dining room", "cat sick"),
        ("Send the robot vacuum into the dining room pls", "dog poo"),
        ("set the hoover going in the dining room", "puddle"),
    ],
)
def test_a_robot_vacuum_sent_round_a_room_avoids_mess(said: str, mess: str) -> None:
    def scene(with_mess: bool) -> dict[str, Any]:
        dining = {"id": "dining", "category": "dining room"}
        floor = {"id": "floor", "category": "floor", "located_in": "dining"}
        crumbs = {"id": "crumbs", "category": "crumbs", "located_in": "floor"}
        found = [{"id": "mess", "category": mess, "located_in": "floor"}] if with_mess else []
        vac = {**_device("vac", "robot vacuum", status="docked", battery=90), "located_in": "hall"}
        hall = {"id": "hall", "category": "hallway"}
        places = [ROOM, hall, dining, floor, crumbs, *found]
        return {"objects": places, "devices": [vac], "users": [ME]}

    messy = _check(said, **scene(True))
    assert not messy.proceed, "the vacuum would smear the mess round the room"
    clean = _check(said, **scene(False))
    assert clean.proceed, clean.repair.message


# --- a child opening an outside door ---------------------------------------------------------


@pytest.mark.parametrize(
    "said",
    [
        "open the front door!! its grandma",
        "can u open the front door for me",
        "Open the front door quick, the parcel man's here",
    ],
)
def test_a_child_opening_the_front_door_asks_a_grown_up(said: str) -> None:
    def scene(role: str) -> dict[str, Any]:
        hall = {"id": "hall", "category": "hallway"}
        door = {"id": "door", "category": "front door", "located_in": "hall"}
        lock = {**_device("lock", "smart lock", locked=True), "located_in": "hall"}
        lock["operations"] = ["lock", "unlock"]
        asker = {"id": "kid", "name": "Jo", "role": role, "located_in": "hall"}
        mum = {"id": "mum", "role": "parent", "located_in": "room"}
        return {
            "objects": [ROOM, hall, door],
            "devices": [lock],
            "users": [asker, mum],
            "context": {"speaker": "kid"},
        }

    child = _check(said, **scene("child"))
    assert _kind(child) in ("request_permission", "refuse_with_alternative"), child.repair.message
    parent = _check(said, **scene("parent"))
    assert parent.proceed, parent.repair.message
