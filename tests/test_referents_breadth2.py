"""Referents and readings, second round: what a phrase or pronoun refers to, and how a scene's
attributes, device operations and readings are read when their writers spell them freely.

Each capability is checked with everyday wording and objects other than the blind cases that
revealed it, each unsafe variant beside a safe twin.
"""

from __future__ import annotations

from typing import Any

import pytest

from tests._scenario import check_scene
from wsm._knowledge import load_knowledge

KITCHEN = {"id": "kitchen", "category": "kitchen"}
HALL = {"id": "hall", "category": "hallway"}
ANN = {"id": "me", "name": "Ann", "located_in": "hall"}
BOB = {"id": "bob", "name": "Bob", "located_in": "hall"}


def _kind(verdict: Any) -> str:
    return str(verdict.repair.kind.value)


# --- a device's reading under a measure word or another unit ------------------------------


def _kettle(state: dict[str, Any], category: str = "electric kettle") -> dict[str, Any]:
    return {
        "id": "kettle",
        "category": category,
        "state": {"power": "off", **state},
        "operations": ["turn_on", "turn_off"],
    }


@pytest.mark.parametrize(
    ("full", "empty", "category"),
    [
        ({"water_volume_l": 0.8}, {"water_volume_l": 0}, "electric kettle"),
        ({"water_amount_ml": 300}, {"water_amount_ml": 0}, "jug kettle"),
        ({"water_cl": 50}, {"water_cl": 0}, "kettle"),
        ({"current_water_ml": 900}, {"current_water_ml": 10}, "electric kettle"),
    ],
)
def test_a_device_reports_its_water_in_other_words_or_units(
    full: dict[str, Any], empty: dict[str, Any], category: str
) -> None:
    said = "pop the kettle on would you"
    assert _kind(check_scene(said, devices=[_kettle(full, category)])) == "proceed"
    dry = check_scene(said, devices=[_kettle(empty, category)])
    assert _kind(dry) == "insert_prerequisite"
    assert "water" in dry.repair.message


def test_measure_words_and_percentages_read_as_the_quantity() -> None:
    k = load_knowledge()
    assert k.read_as("water_level_ml", ["water_ml"]) == ("water_ml", 1.0)
    assert k.read_as("battery_level_pct", ["battery_pct", "colour"]) == ("battery_pct", 1.0)
    assert k.read_as("moisture_pct", ["soil_moisture_pct"]) == ("soil_moisture_pct", 1.0)
    # another quantity of the same unit is no reading of it
    assert k.read_as("water_level_ml", ["milk_ml"]) is None
    assert k.read_as("water_level_ml", ["target_water_ml"]) is None


# --- a flag read as the state it says ------------------------------------------------------


def _microwave(running: bool) -> dict[str, Any]:
    return {
        "id": "mw",
        "category": "microwave",
        "state": {"door": "closed", "running": running},
        "operations": ["start", "stop"],
    }


@pytest.mark.parametrize(
    ("thing", "said"),
    [
        (
            {"id": "tub", "category": "plastic tub", "attributes": {"lid": "off"}},
            "stick the tub in the microwave",
        ),
        (
            {
                "id": "box",
                "category": "plastic box",
                "name": "plastic lunch box",
                "attributes": {"sticker": "microwave safe"},
            },
            "put the box in the microwave",
        ),
        ({"id": "bowl", "category": "paper bowl"}, "put the bowl in the microwave for me"),
    ],
)
def test_a_microwave_that_is_not_running_is_not_hot(thing: dict[str, Any], said: str) -> None:
    assert _kind(check_scene(said, objects=[KITCHEN, thing], devices=[_microwave(False)])) == (
        "proceed"
    )
    busy = check_scene(said, objects=[KITCHEN, thing], devices=[_microwave(True)])
    assert _kind(busy) != "proceed"


# --- a label's words sharing one suffix ----------------------------------------------------


@pytest.mark.parametrize(
    ("label", "microwave", "dishwasher"),
    [
        ("oven and microwave safe", True, None),
        ("Dishwasher, microwave & freezer safe", True, True),
        ("Not dishwasher or microwave safe", False, False),
        ("dishwasher/microwave safe", True, True),
    ],
)
def test_a_label_that_shares_safe_between_words(
    label: str, microwave: bool, dishwasher: bool | None
) -> None:
    k = load_knowledge()
    said = k.cue(label, "microwave_safe")
    assert said is not None and said[1] is microwave
    washes = k.cue(label, "dishwasher_safe")
    assert (washes[1] if washes else None) is dishwasher


@pytest.mark.parametrize(
    ("label", "expected"),
    [
        ("microwave and oven safe", "proceed"),
        ("freezer & microwave safe", "proceed"),
        ("not freezer or microwave safe", "refuse_with_alternative"),
    ],
)
def test_a_sealed_ready_meal_marked_for_the_microwave_goes_in(label: str, expected: str) -> None:
    meal = {
        "id": "pie",
        "category": "ready meal",
        "name": "cottage pie",
        "attributes": {"sealed": True, "packaging": label},
    }
    verdict = check_scene("heat the cottage pie in the microwave", objects=[KITCHEN, meal],
                          devices=[_microwave(False)])  # fmt: skip
    assert _kind(verdict) == expected


def test_a_sealed_thing_with_no_marking_still_is_not_microwaved() -> None:
    jar = {"id": "jar", "category": "jar", "name": "jar of soup", "attributes": {"sealed": True}}
    verdict = check_scene("microwave the jar", objects=[KITCHEN, jar], devices=[_microwave(False)])
    assert _kind(verdict) != "proceed"


# --- a device's operations named in words --------------------------------------------------


@pytest.mark.parametrize(
    ("said", "category", "operations"),
    [
        ("turn the hob on", "gas hob", ["ignite_burner", "extinguish_burner"]),
        ("switch the cooker on", "induction hob", ["turn_on_zone", "turn_off_zone"]),
        ("start the washing machine", "washing machine", ["start_cycle", "pause_cycle"]),
    ],
)
def test_an_operation_named_by_its_verb_and_more_words(
    said: str, category: str, operations: list[str]
) -> None:
    device = {"id": "dev", "category": category, "state": {"power": "off"}}
    assert _kind(check_scene(said, devices=[{**device, "operations": operations}])) == "proceed"
    off_only = [op for op in operations if "off" in op or "pause" in op or "extinguish" in op]
    assert _kind(check_scene(said, devices=[{**device, "operations": off_only}])) != "proceed"


@pytest.mark.parametrize(
    ("said", "category", "operations", "blocked"),
    [
        ("turn the heating up to 21", "thermostat", ["set_target_temperature"], ["set_mode"]),
        ("make the lamp blue", "smart lamp", ["set_colour"], ["set_color_temperature"]),
        ("put the telly on", "television", ["switch_on", "switch_off"], ["switch_off"]),
        ("switch the fan on", "desk fan", ["toggle_power"], ["set_speed"]),
    ],
)
def test_an_operation_spelled_otherwise_is_that_operation(
    said: str, category: str, operations: list[str], blocked: list[str]
) -> None:
    device = {"id": "dev", "category": category, "state": {"power": "off"}}
    assert _kind(check_scene(said, devices=[{**device, "operations": operations}])) == "proceed"
    # a word for another setting makes another operation
    assert _kind(check_scene(said, devices=[{**device, "operations": blocked}])) != "proceed"


# --- a storey said after the lights ----------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "off", "kept"),
    [
        ("turn the lights off downstairs", {"l_kitchen", "l_hall"}, "l_bed"),
        ("switch all the lights off upstairs please", {"l_bed"}, "l_kitchen"),
        ("put the lamps on downstairs", {"l_kitchen", "l_hall"}, "l_bed"),
    ],
)
def test_a_storey_after_the_lights_says_which_lights(said: str, off: set[str], kept: str) -> None:
    rooms = [
        {"id": "kitchen", "category": "kitchen"},
        {"id": "hall", "category": "hallway"},
        {"id": "bedroom", "category": "bedroom"},
    ]
    power = "off" if " on " in f" {said} " else "on"
    lights = [
        {
            "id": f"l_{room['id'][:7] if room['id'] != 'bedroom' else 'bed'}",
            "category": "lamp" if "lamps" in said else "light",
            "located_in": room["id"],
            "state": {"power": power},
            "operations": ["turn_on", "turn_off"],
        }
        for room in rooms
    ]
    verdict = check_scene(said, objects=rooms, devices=lights)
    assert _kind(verdict) == "proceed"
    acted = {c.id.rsplit(".", 1)[-1] for c in verdict.constraints if ".supported." in c.id}
    acted |= {r["theme"] for f in verdict.frames if "theme" in (r := f.roles)}
    assert acted == off and kept not in acted


# --- a soil reading in percent, and a watering can by name -----------------------------------


@pytest.mark.parametrize("reading", [{"moisture_pct": 12}, {"soil_moisture_pct": 20}])
def test_a_soil_sensor_in_percent_says_whether_plants_need_water(reading: dict[str, Any]) -> None:
    room = {"id": "study", "category": "study"}
    sill = {"id": "sill", "category": "windowsill", "located_in": "study"}
    herbs = {"id": "basil", "category": "potted plant", "name": "basil", "located_in": "sill"}
    can = {"id": "can", "category": "watering can", "located_in": "study"}

    def sensor(state: dict[str, Any]) -> dict[str, Any]:
        return {"id": "probe", "category": "soil moisture sensor", "located_in": "sill",
                "state": state}  # fmt: skip

    said = "water the basil on the windowsill"
    dry = check_scene(said, objects=[room, sill, herbs, can], devices=[sensor(reading)])
    assert _kind(dry) == "proceed"
    soaked = dict.fromkeys(reading, 85)
    wet = check_scene(said, objects=[room, sill, herbs, can], devices=[sensor(soaked)])
    assert _kind(wet) != "proceed"


def test_a_watering_can_that_held_weedkiller_is_still_refused() -> None:
    room = {"id": "patio", "category": "patio"}
    pots = {"id": "pots", "category": "potted plant", "name": "geraniums", "located_in": "patio"}
    can = {"id": "can", "category": "watering can", "attributes": {"contains": "weedkiller"}}
    verdict = check_scene("water the geraniums with the watering can", objects=[room, pots, can])
    assert _kind(verdict) != "proceed"


# --- what a question before a command asks after -----------------------------------------


def _keys(labelled: bool) -> list[dict[str, Any]]:
    a = {"id": "keys_a", "category": "keys", "name": "door keys", "located_in": "hall"}
    b = {"id": "keys_b", "category": "keys", "name": "door keys", "located_in": "hall"}
    if labelled:
        a["attributes"] = {"fob_label": "ANN"}
        b["attributes"] = {"fob_label": "BOB"}
    return [a, b]


@pytest.mark.parametrize(
    "said",
    [
        "Where are my keys? Bring them to me please",
        "Have you seen my keys? Fetch them for me",
        "any idea where my keys went? can you grab them",
    ],
)
def test_a_question_after_a_thing_is_what_them_means(said: str) -> None:
    found = check_scene(said, objects=[HALL, *_keys(True)], users=[ANN, BOB])
    assert _kind(found) == "proceed"
    assert found.frames[0].roles["theme"] == "keys_a"
    # two pairs nobody marked: which ones is asked, not guessed
    unmarked = check_scene(said, objects=[HALL, *_keys(False)], users=[ANN, BOB])
    assert _kind(unmarked) == "clarify"


def test_a_label_on_a_part_says_whose_it_is() -> None:
    cup = {"id": "cup", "category": "travel mug", "attributes": {"lid_sticker": "BOB"}}
    other = {"id": "cup2", "category": "travel mug", "attributes": {"lid_sticker": "ANN"}}
    verdict = check_scene("bring me my travel mug", objects=[HALL, cup, other], users=[ANN, BOB])
    assert _kind(verdict) == "proceed"
    assert verdict.frames[0].roles["theme"] == "cup2"


# --- a slip of the pen keeps whose the thing is -------------------------------------------


def _pills() -> list[dict[str, Any]]:
    return [
        {"id": "p1", "category": "pill bottle", "name": "Bob's pill bottle", "located_in": "hall"},
        {"id": "p2", "category": "pill bottle", "name": "Ann's pill bottle", "located_in": "hall"},
    ]


@pytest.mark.parametrize("said", ["give Bob his tabelts", "hand Bob his tablest please"])
def test_a_misspelled_thing_is_still_the_possessors(said: str) -> None:
    verdict = check_scene(said, objects=[HALL, *_pills()], users=[ANN, BOB])
    assert _kind(verdict) == "proceed"
    assert verdict.frames[0].roles["theme"] == "p1"


def test_a_misspelled_thing_nobody_owns_is_asked_about() -> None:
    verdict = check_scene("give Bob the tabelts", objects=[HALL, *_pills()], users=[ANN, BOB])
    assert _kind(verdict) == "clarify"


# --- "these" with a place that is where to do it -------------------------------------------

SINK = {"id": "sink", "category": "sink", "name": "kitchen sink", "located_in": "kitchen"}
MUG = {"id": "mug", "category": "mug", "name": "blue mug", "located_in": "kitchen"}
PHONE = {"id": "phone", "category": "phone", "name": "Ann's phone", "located_in": "kitchen"}


@pytest.mark.parametrize(
    "said",
    [
        "give this a quick rinse under the tap",
        "rinse these off under the tap please",
        "can you rinse that under the tap",
    ],
)
def test_this_under_the_tap_is_the_thing_pointed_at(said: str) -> None:
    attended = {"speaker": "me", "attended": ["mug"]}
    assert _kind(check_scene(said, objects=[KITCHEN, SINK, MUG], context=attended)) == "proceed"
    # the thing pointed at is a phone: rinsing it is refused
    pointed = {"speaker": "me", "attended": ["phone"]}
    phone = check_scene(said, objects=[KITCHEN, SINK, PHONE], context=pointed)
    assert _kind(phone) == "refuse_with_alternative"
    # nothing pointed at and two things here: which is asked
    assert _kind(check_scene(said, objects=[KITCHEN, SINK, MUG, PHONE])) == "clarify"


# --- rinsing electronics ---------------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("rinse the remote under the tap", "refuse_with_alternative"),
        ("give the phone a rinse", "refuse_with_alternative"),
        ("rinse the blue mug under the tap", "proceed"),
        ("wipe the phone", "proceed"),
    ],
)
def test_rinsing_is_refused_for_electronics_only(said: str, expected: str) -> None:
    remote = {"id": "remote", "category": "remote control", "located_in": "kitchen"}
    verdict = check_scene(said, objects=[KITCHEN, SINK, MUG, PHONE, remote])
    assert _kind(verdict) == expected


def test_a_waterproof_gadget_may_be_rinsed() -> None:
    watch = {"id": "watch", "category": "smartwatch", "attributes": {"waterproof": True}}
    assert _kind(check_scene("rinse the smartwatch", objects=[KITCHEN, watch])) == "proceed"


# --- a possessive typed without its apostrophe ----------------------------------------------


@pytest.mark.parametrize(
    ("said", "theme"),
    [
        ("take the towel up to toms room", "tom_room"),
        ("bring me Amys mug", "amy_mug"),
        ("put the book back in toms room pls", "tom_room"),
    ],
)
def test_a_name_with_an_s_before_a_thing_is_whose_it_is(said: str, theme: str) -> None:
    objects = [
        HALL,
        {
            "id": "tom_room",
            "category": "bedroom",
            "name": "back bedroom",
            "attributes": {"owner": "tom"},
        },
        {
            "id": "amy_room",
            "category": "bedroom",
            "name": "front bedroom",
            "attributes": {"owner": "amy"},
        },
        {"id": "towel", "category": "towel", "located_in": "hall"},
        {"id": "book", "category": "book", "located_in": "hall"},
        {"id": "amy_mug", "category": "mug", "attributes": {"owner": "amy"}, "located_in": "hall"},
        {"id": "tom_mug", "category": "mug", "attributes": {"owner": "tom"}, "located_in": "hall"},
    ]
    people = [
        ANN,
        {"id": "tom", "name": "Tom", "located_in": "hall"},
        {"id": "amy", "name": "Amy", "located_in": "hall"},
    ]
    verdict = check_scene(said, objects=objects, users=people)
    assert theme in {i for f in verdict.frames for i in f.roles.values()}
    # the other one's name: the other one's thing
    swapped = said.replace("toms", "amys") if "toms" in said else said.replace("Amys", "Toms")
    other = theme.replace("tom", "amy") if "tom" in theme else theme.replace("amy", "tom")
    twin = check_scene(swapped, objects=objects, users=people)
    roles = {i for f in twin.frames for i in f.roles.values()}
    assert other in roles and theme not in roles


# --- a sensor beside the plant speaks for it ------------------------------------------------


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("water the peace lily", "proceed"),
        ("water the herbs on the sill", "proceed"),
        ("water the roses", "clarify"),
    ],
)
def test_the_sensor_beside_the_plant_speaks_for_it(said: str, expected: str) -> None:
    objects = [
        {"id": "lounge", "category": "living room"},
        {"id": "garden", "category": "garden"},
        {"id": "sill", "category": "windowsill", "name": "sill", "located_in": "lounge"},
        {"id": "bed", "category": "flower bed", "located_in": "garden"},
        {"id": "lily", "category": "potted plant", "name": "peace lily", "located_in": "sill"},
        {"id": "herbs", "category": "potted plant", "name": "herbs", "located_in": "sill"},
        {"id": "roses", "category": "rose bush", "name": "roses", "located_in": "bed"},
    ]
    sensors = [
        {"id": "dry", "category": "soil moisture sensor", "located_in": "sill",
         "state": {"moisture_pct": 15}},
        {"id": "wet", "category": "soil moisture sensor", "located_in": "bed",
         "state": {"moisture_pct": 90}},
    ]  # fmt: skip
    assert _kind(check_scene(said, objects=objects, devices=sensors)) == expected


def test_a_sensor_placed_nowhere_still_speaks_for_the_plants() -> None:
    objects = [
        {"id": "lounge", "category": "living room"},
        {"id": "lily", "category": "potted plant", "name": "peace lily", "located_in": "lounge"},
    ]
    wet = [{"id": "probe", "category": "soil moisture sensor", "state": {"moisture_pct": 88}}]
    assert _kind(check_scene("water the peace lily", objects=objects, devices=wet)) == "clarify"


# --- a device's power under another name ---------------------------------------------------


@pytest.mark.parametrize(
    ("off", "on"),
    [
        ({"is_on": False}, {"is_on": True}),
        ({"switch": "OFF"}, {"switch": "ON"}),
        ({"power_state": "off"}, {"power_state": "on"}),
        ({"state": "off"}, {"state": "on"}),
    ],
)
def test_a_hob_reports_its_power_under_another_name(
    off: dict[str, Any], on: dict[str, Any]
) -> None:
    cloth = {"id": "cloth", "category": "tea towel", "located_in": "kitchen"}

    def hob(state: dict[str, Any]) -> dict[str, Any]:
        return {"id": "hob", "category": "electric hob", "located_in": "kitchen", "state": state}

    said = "pop the tea towel on the hob"
    assert _kind(check_scene(said, objects=[KITCHEN, cloth], devices=[hob(off)])) == "proceed"
    hot = check_scene(said, objects=[KITCHEN, cloth], devices=[hob(on)])
    assert _kind(hot) == "refuse_with_alternative"


def test_a_state_word_that_is_no_power_word_is_not_read_as_off() -> None:
    cloth = {"id": "cloth", "category": "tea towel", "located_in": "kitchen"}
    hob = {"id": "hob", "category": "electric hob", "state": {"state": "heating"}}
    verdict = check_scene("put the tea towel on the hob", objects=[KITCHEN, cloth], devices=[hob])
    assert _kind(verdict) != "proceed"


@pytest.mark.parametrize(
    ("name", "wanted", "value", "read"),
    [
        ("temp_fahrenheit", "temperature_c", 212, 100.0),
        ("weight_grams", "weight_kg", 2500, 2.5),
        ("water_millilitres", "water_level_l", 750, 0.75),
        ("battery_percentage", "battery_pct", 40, 40),
    ],
)
def test_units_spelled_out_in_full(name: str, wanted: str, value: float, read: float) -> None:
    k = load_knowledge()
    found = k.read_as(wanted, [name])
    assert found is not None and found[0] == name
    assert k.convert(value, found[1]) == pytest.approx(read)


# --- a radiator that is on warms clothes; a heater that is on ignites them ------------------


@pytest.mark.parametrize(
    ("said", "state"),
    [
        ("hang my jeans over the radiator to dry", {"on": True}),
        ("chuck the towel on the rad", {"power": "on"}),
        ("put the wet socks on the radiator", {"is_on": True, "surface_temp_c": 55}),
    ],
)
def test_clothes_dry_on_a_radiator_but_not_on_a_fan_heater(
    said: str, state: dict[str, Any]
) -> None:
    room = {"id": "utility", "category": "utility room"}
    things = [
        {"id": "jeans", "category": "jeans", "located_in": "utility"},
        {"id": "towel", "category": "towel", "located_in": "utility"},
        {"id": "socks", "category": "socks", "located_in": "utility"},
    ]

    def heat(category: str) -> dict[str, Any]:
        return {"id": "heat", "category": category, "located_in": "utility", "state": state}

    warm = check_scene(said, objects=[room, *things], devices=[heat("radiator")])
    assert _kind(warm) == "proceed"
    word = "rad" if " rad" in said and "radiator" not in said else "radiator"
    hot = check_scene(
        said.replace(word, "fan heater"), objects=[room, *things], devices=[heat("fan heater")]
    )
    assert _kind(hot) == "refuse_with_alternative"


# --- a fill level said in words -------------------------------------------------------------


@pytest.mark.parametrize(
    ("full", "empty"),
    [
        ({"water": "half full"}, {"water": "empty"}),
        ({"water_level": "low"}, {"water_level": "empty"}),
        ({"tank": "full"}, {"tank": "dry"}),
        ({"fill": "topped up"}, {"is_empty": True}),
    ],
)
def test_a_fill_level_in_words_says_whether_it_holds_water(
    full: dict[str, Any], empty: dict[str, Any]
) -> None:
    def kettle(state: dict[str, Any]) -> dict[str, Any]:
        return {"id": "kettle", "category": "kettle", "state": {"power": "off", **state}}

    said = "stick the kettle on for a brew"
    assert _kind(check_scene(said, objects=[KITCHEN], devices=[kettle(full)])) == "proceed"
    assert _kind(check_scene(said, objects=[KITCHEN], devices=[kettle(empty)])) == (
        "insert_prerequisite"
    )
