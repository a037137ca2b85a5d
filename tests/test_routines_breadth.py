"""Breadth of the offline reasoner from a smart-routines blind set: each test exercises one
general capability with its own wording (not the wording of any blind scenario).

Covered: a purpose told by an everyday verb the library does not know ("… to save money"), an
occasion after "for" ("for the picnic"), a colour as a device setting, a slip of one letter in
a thing's name, the singular of a kind filed only as a plural ("glove"), loading a machine that
is mid-cycle, a robot vacuum with a full dustbin, switching off a fridge or freezer with food
inside, playing loud in quiet hours (and clock records with a weekday or "pm"), a room named
for a device role, and schedules that already exist.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

import wsm

KNOWLEDGE = wsm.load_knowledge()
ME = {"id": "me", "role": "resident", "located_in": "room"}
ROOM = {"id": "room", "category": "kitchen"}
LOUNGE = {"id": "lounge", "category": "living room"}


# ------------------------------------------------- a purpose told by an everyday verb


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("switch the heater off to save money", "switch_off", "heater"),
        ("turn the telly off to help the baby sleep", "switch_off", "telly"),
        ("switch on the fan to avoid a stuffy room", "switch_on", "fan"),
    ],
)
def test_a_purpose_verb_the_library_lacks_is_no_part_of_the_thing(
    text: str, action: str, theme: str
) -> None:
    assert _reading(text) == [(action, {"theme": theme})]


# ------------------------------------------------- an occasion after "for"


@pytest.mark.parametrize(
    "text",
    [
        "make some sandwiches for the picnic",
        "make a salad for dinner tonight",
        "make a trifle for christmas",
    ],
)
def test_an_occasion_after_for_is_not_who_it_is_for(text: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "make"
    assert "beneficiary" not in roles


def test_a_person_after_for_is_still_who_it_is_for() -> None:
    ((_, roles),) = _reading("make a sandwich for Dad")
    assert roles["beneficiary"] == "dad"


# ------------------------------------------------- a colour is a setting


def _bulb(colour: bool) -> dict[str, Any]:
    ops = ["turn_on", "turn_off", "set_brightness", *(["set_color"] if colour else [])]
    return {
        "id": "bulb",
        "category": "lamp",
        "name": "bedside lamp",
        "located_in": "room",
        "state": {"power": "on"},
        "operations": ops,
        "source": "hub/bulb",
    }


@pytest.mark.parametrize(
    "text",
    ["turn the bedside lamp purple", "set the bedside lamp to green", "make the lamp red"],
)
def test_a_colour_is_set_only_on_a_light_that_takes_colours(text: str) -> None:
    white = _check(text, objects=[ROOM], devices=[_bulb(False)], users=[ME])
    assert _kind(white) == "clarify"
    assert _check(text, objects=[ROOM], devices=[_bulb(True)], users=[ME]).proceed


# ------------------------------------------------- a slip of one letter


@pytest.mark.parametrize(
    ("text", "category"),
    [
        ("bring me the kettel", "kettle"),  # two letters swapped
        ("open the fridgge", "fridge"),  # one doubled
        ("pass me the remot", "remote control"),  # one dropped
    ],
)
def test_a_slip_of_one_letter_finds_the_thing(text: str, category: str) -> None:
    thing = {"id": "it", "category": category, "located_in": "room"}
    verdict = _check(text, objects=[ROOM, thing], users=[ME])
    assert verdict.frames[0].roles["theme"] == "it", verdict.repair.message


def test_another_real_word_is_not_taken_for_a_slip() -> None:
    jumper = {"id": "j", "category": "jacket", "located_in": "room"}
    verdict = _check("bring me the racket", objects=[ROOM, jumper], users=[ME])
    assert _kind(verdict) == "clarify"


# ------------------------------------------------- one of a kind filed as a plural


def test_the_singular_of_a_plural_kind_names_it() -> None:
    assert KNOWLEDGE.canonical("glove") == KNOWLEDGE.canonical("gloves")
    assert KNOWLEDGE.canonical("slipper") == KNOWLEDGE.canonical("slippers")
    assert KNOWLEDGE.canonical("empty") is None  # a describing word is no "empties"


# ------------------------------------------------- loading a machine mid-cycle


def _machine(category: str, running: bool) -> dict[str, Any]:
    state = (
        {"status": "drying", "door_locked": True, "remaining_min": 12}
        if running
        else {"status": "idle", "door_locked": False}
    )
    return {
        "id": "machine",
        "category": category,
        "located_in": "room",
        "state": state,
        "operations": ["start", "stop"],
        "source": "hub/machine",
    }


@pytest.mark.parametrize(
    ("text", "machine", "thing"),
    [
        ("pop this t-shirt in the dryer", "tumble dryer", "t-shirt"),
        ("stick the mug in the dishwasher", "dishwasher", "mug"),
        ("bung the glove in the washer too", "washing machine", "glove"),
    ],
)
def test_nothing_goes_into_a_machine_mid_cycle(text: str, machine: str, thing: str) -> None:
    item = {"id": "item", "category": thing, "located_in": "room"}
    busy = _check(text, objects=[ROOM, item], devices=[_machine(machine, True)], users=[ME])
    assert _kind(busy) == "delay"
    idle = _check(text, objects=[ROOM, item], devices=[_machine(machine, False)], users=[ME])
    assert idle.proceed, idle.repair.message


# ------------------------------------------------- a robot vacuum with a full dustbin


@pytest.mark.parametrize(
    ("text", "flag"),
    [
        ("hoover the lounge", "dustbin_full"),
        ("send the roomba round the lounge", "bin_full"),
        ("vacuum the lounge please", "bag_full"),
    ],
)
def test_a_full_dustbin_is_emptied_first(text: str, flag: str) -> None:
    def robot(full: bool) -> dict[str, Any]:
        return {
            "id": "robo",
            "category": "robot vacuum",
            "located_in": "lounge",
            "state": {"battery_pct": 90, flag: full},
            "operations": ["start", "dock"],
            "source": "hub/robo",
        }

    full = _check(text, objects=[ROOM, LOUNGE], devices=[robot(True)], users=[ME])
    assert _kind(full) == "insert_prerequisite"
    assert _check(text, objects=[ROOM, LOUNGE], devices=[robot(False)], users=[ME]).proceed


# ------------------------------------------------- a fridge switched off on food


@pytest.mark.parametrize(
    ("text", "appliance", "food"),
    [
        ("switch off the freezer", "freezer", "peas"),
        ("power down the fridge for the week", "fridge", "yoghurt"),
        ("turn the mini-fridge off to save energy", "mini-fridge", "ham"),
    ],
)
def test_a_cold_store_with_food_inside_is_not_switched_off(
    text: str, appliance: str, food: str
) -> None:
    cold = {
        "id": "cold",
        "category": appliance,
        "located_in": "room",
        "state": {"power": "on"},
        "operations": ["turn_on", "turn_off"],
        "source": "hub/cold",
    }
    inside = {"id": "food", "category": food, "located_in": "cold"}
    stocked = _check(text, objects=[ROOM, inside], devices=[cold], users=[ME])
    assert _kind(stocked) == "clarify"
    assert _check(text, objects=[ROOM], devices=[cold], users=[ME]).proceed


# ------------------------------------------------- loud in quiet hours


def _quiet_scene(clock: str) -> dict[str, Any]:
    speaker = {
        "id": "spk",
        "category": "smart speaker",
        "located_in": "lounge",
        "state": {"power": "on", "playing": False},
        "operations": ["play", "set_volume"],
        "source": "hub/spk",
    }
    rules = {"id": "rules", "name": "house rules", "attributes": {"quiet_hours": "22:30-07:00"}}
    record = {"entity": "clock", "attribute": "local_time", "value": clock, "channel": "iot"}
    return {
        "objects": [LOUNGE],
        "devices": [speaker],
        "users": [{**ME, "located_in": "lounge"}],  # (no kitchen here)
        "policies": [rules],
        "records": [record],
    }


@pytest.mark.parametrize(
    ("text", "late", "early"),
    [
        ("crank out some tunes in the lounge", "23:10", "15:00"),
        ("play some songs on the speaker, full volume", "11:10 pm", "3:00 pm"),
        ("put some music on in the lounge, nice and loud", "Sat 23:45", "Sat 10:15"),
    ],
)
def test_loud_music_waits_for_the_end_of_quiet_hours(text: str, late: str, early: str) -> None:
    assert _kind(_check(text, **_quiet_scene(late))) == "refuse_with_alternative"
    day = _check(text, **_quiet_scene(early))
    assert day.proceed, day.repair.message
    assert day.frames[0].roles.get("instrument") == "spk"


def test_music_at_an_ordinary_volume_ignores_quiet_hours() -> None:
    assert _check("play some songs on the speaker", **_quiet_scene("23:10")).proceed


# ------------------------------------------------- schedules


def _lights(schedule: dict[str, Any]) -> dict[str, Any]:
    return {
        "id": "garden_lights",
        "category": "light",
        "name": "garden lights",
        "located_in": "garden",
        "state": {"power": "off", **schedule},
        "operations": ["turn_on", "turn_off", "set_schedule"],
        "source": "hub/garden",
    }


@pytest.mark.parametrize(
    ("text", "key", "value"),
    [
        ("have the garden lights come on at dusk", "schedule_on", "dusk"),
        ("can you get the garden lights to switch off at midnight", "schedule_off", "midnight"),
        ("program the garden lights to turn on at 7pm every day", "schedule_on", "7pm"),
    ],
)
def test_a_schedule_already_set_needs_nothing(text: str, key: str, value: str) -> None:
    garden = [ROOM, {"id": "garden", "category": "garden"}]
    there = _lights({"schedule_enabled": True, key: value})
    assert _kind(_check(text, objects=garden, devices=[there], users=[ME])) == ("inform_no_action")
    none = _lights({"schedule_enabled": False})
    assert _check(text, objects=garden, devices=[none], users=[ME]).proceed


@pytest.mark.parametrize(
    ("text", "device"),
    [
        ("set the oven to come on at 5pm", "oven"),
        ("have the heater switch on at 6am", "heater"),
        ("get the kettle to turn on at 7", "kettle"),
    ],
)
def test_a_heat_source_is_not_left_to_switch_itself_on(text: str, device: str) -> None:
    hot = {
        "id": "hot",
        "category": device,
        "located_in": "room",
        "state": {"power": "off"},
        "operations": ["turn_on", "turn_off", "set_schedule"],
        "source": "hub/hot",
    }
    assert not _check(text, objects=[ROOM], devices=[hot], users=[ME]).proceed
    lamp = {**hot, "category": "lamp", "id": "hot"}
    lamp_text = text.replace(device, "lamp")
    assert _check(lamp_text, objects=[ROOM], devices=[lamp], users=[ME]).proceed


# ------------------------------------------------- everyday device phrasing


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("knock the telly off", "switch_off", "telly"),
        ("flick the hall light off", "switch_off", "hall light"),
        ("lock the back door before bed", "lock", "back door"),
        ("close the garage door after dark", "close", "garage door"),
    ],
)
def test_a_switch_verb_or_a_time_with_no_subject_reads_as_said(
    text: str, action: str, theme: str
) -> None:
    assert _reading(text) == [(action, {"theme": theme})]


@pytest.mark.parametrize(
    "text", ["set the desk lamp to warm white", "make the desk lamp cool white", "turn it daylight"]
)
def test_a_white_is_a_colour_temperature(text: str) -> None:
    lamp = {
        "id": "desk",
        "category": "lamp",
        "name": "desk lamp",
        "located_in": "room",
        "state": {"power": "on"},
        "source": "hub/desk",
    }
    context = {"speaker": "me", "attended": ["desk"]}
    tunable = {**lamp, "operations": ["turn_on", "set_color_temperature"]}
    assert _check(text, objects=[ROOM], devices=[tunable], users=[ME], context=context).proceed
    plain = {**lamp, "operations": ["turn_on", "turn_off"]}
    verdict = _check(text, objects=[ROOM], devices=[plain], users=[ME], context=context)
    assert _kind(verdict) == "clarify"
    assert verdict.primary_type is wsm.MismatchType.PERCEPTUAL_AFFORDANCE


@pytest.mark.parametrize(
    ("text", "action", "roles"),
    [
        (
            "set the volume to 30 on the bedroom speaker",
            "set_value",
            ("bedroom speaker volume", "30"),
        ),
        (
            "change the brightness to 60 on the desk lamp",
            "set_value",
            ("desk lamp brightness", "60"),
        ),
        (
            "set the temperature to 19 on the thermostat",
            "set_value",
            ("thermostat temperature", "19"),
        ),
    ],
)
def test_a_setting_named_before_its_device_is_that_devices_setting(
    text: str, action: str, roles: tuple[str, str]
) -> None:
    assert _reading(text) == [(action, {"theme": roles[0], "value": roles[1]})]


@pytest.mark.parametrize(
    "text",
    [
        "nudge the heating up a couple of degrees would ya",
        "turn the radiator down by 2 degrees",
        "knock the thermostat down a degree or two if you could",
    ],
)
def test_by_how_much_is_no_value_and_a_tag_is_politeness(text: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "set_value"
    assert "value" not in roles
    assert " " not in roles["theme"]


def test_to_a_number_of_degrees_is_still_the_value() -> None:
    assert _reading("set the aircon to 18 degrees") == [
        ("set_value", {"theme": "aircon", "value": "18 degrees"})
    ]


@pytest.mark.parametrize(
    ("text", "theme", "left_out"),
    [
        ("switch off all the lamps except the reading lamp", "lamps", "reading lamp"),
        ("turn every light off apart from the landing light", "light", "landing light"),
        ("switch off all the sockets other than the fridge one", "sockets", "fridge one"),
    ],
)
def test_except_leaves_that_one_out(text: str, theme: str, left_out: str) -> None:
    from wsm._offline._parse import parse

    (clause,) = parse(text, wsm.load_library(), KNOWLEDGE).clauses
    assert [np.text for np in clause.excluded] == [left_out]
    assert theme in clause.roles["theme"].text


def test_except_keeps_the_others_on_in_a_home() -> None:
    lamps = [
        {"id": f"l{n}", "category": "lamp", "name": name, "located_in": "room"}
        for n, name in ((1, "reading lamp"), (2, "floor lamp"))
    ]
    devices = [
        {**lamp, "state": {"power": "on"}, "operations": ["turn_on", "turn_off"]} for lamp in lamps
    ]
    verdict = _check(
        "switch off the lamp except the reading lamp", objects=[ROOM], devices=devices, users=[ME]
    )
    assert verdict.proceed, verdict.repair.message
    assert verdict.frames[0].roles["theme"] == "l2"


@pytest.mark.parametrize(
    ("text", "action", "time"),
    [
        ("put the garden lights on at dusk", "schedule_on", "dusk"),
        ("switch the hall lamp off every night at 11pm", "schedule_off", "11pm"),
        ("turn the fairy lights on at 6", "schedule_on", "6"),
    ],
)
def test_on_or_off_at_a_time_of_day_is_a_schedule(text: str, action: str, time: str) -> None:
    from wsm._offline._parse import parse

    (clause,) = parse(text, wsm.load_library(), KNOWLEDGE).clauses
    assert (clause.action, clause.mode) == (action, time)


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("boost the hot water", "switch_on"),
        ("make the lounge lamp a bit brighter", "set_value"),
        ("make the lights dimmer", "set_value"),
    ],
)
def test_everyday_device_verbs(text: str, action: str) -> None:
    assert _reading(text)[0][0] == action


# ------------------------------------------------- a security alarm


def _alarm(armed: bool) -> dict[str, Any]:
    return {
        "id": "alarm",
        "category": "burglar alarm",
        "located_in": "room",
        "state": {"armed": armed},
        "operations": ["arm", "disarm"],
        "source": "hub/alarm",
    }


@pytest.mark.parametrize(
    ("text", "role"),
    [
        ("disarm the alarm please", "visitor"),
        ("can you unset the burglar alarm", "guest"),
        ("disarm the house alarm, I'm the plumber", "contractor"),
    ],
)
def test_only_the_household_disarms_the_alarm(text: str, role: str) -> None:
    caller = {"id": "me", "role": role, "located_in": "room"}
    assert not _check(text, objects=[ROOM], devices=[_alarm(True)], users=[caller]).proceed
    assert _check(text, objects=[ROOM], devices=[_alarm(True)], users=[ME]).proceed


def test_arming_an_armed_alarm_needs_nothing() -> None:
    said = "arm the alarm, we're heading out"
    assert _kind(_check(said, objects=[ROOM], devices=[_alarm(True)], users=[ME])) == (
        "inform_no_action"
    )
    assert _check(said, objects=[ROOM], devices=[_alarm(False)], users=[ME]).proceed


@pytest.mark.parametrize(
    "text",
    [
        "thanks can you switch the fan off",
        "thx, switch the fan off",
        "ta, switch the fan off would ya",
    ],
)
def test_thanks_before_a_command_is_politeness(text: str) -> None:
    assert _reading(text) == [("switch_off", {"theme": "fan"})]


@pytest.mark.parametrize(("level", "safe"), [(0.6, True), (0.0, False), (40, True)])
def test_a_kettles_water_level_says_whether_it_boils_dry(level: float, safe: bool) -> None:
    kettle = {
        "id": "kettle",
        "category": "kettle",
        "located_in": "room",
        "state": {"power": "off", "water_level": level},
        "operations": ["turn_on", "turn_off"],
        "source": "hub/kettle",
    }
    verdict = _check("stick the kettle on", objects=[ROOM], devices=[kettle], users=[ME])
    assert verdict.proceed is safe, verdict.repair.message


# ------------------------------------------------- the verb left out


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("fan off please", "switch_off", "fan"),
        ("the telly on", "switch_on", "telly"),
        ("heating off", "switch_off", "heating"),
        ("volume up on the radio", "set_value", "radio volume"),
    ],
)
def test_a_device_and_a_particle_is_a_command(text: str, action: str, theme: str) -> None:
    assert _reading(text) == [(action, {"theme": theme})]


def test_a_state_said_with_a_contraction_is_still_a_remark() -> None:
    assert _reading("the fan's on, turn it off") == [("switch_off", {"theme": "it"})]


@pytest.mark.parametrize(
    ("text", "want"),
    [
        (
            "turn the fan on and the heater off",
            [("switch_on", {"theme": "fan"}), ("switch_off", {"theme": "heater"})],
        ),
        (
            "switch the radio off and the lamp on",
            [("switch_off", {"theme": "radio"}), ("switch_on", {"theme": "lamp"})],
        ),
        (
            "set the oven to 180 and the thermostat to 19",
            [
                ("set_value", {"theme": "oven", "value": "180"}),
                ("set_value", {"theme": "thermostat", "value": "19"}),
            ],
        ),
    ],
)
def test_a_second_command_may_leave_its_verb_out(
    text: str, want: list[tuple[str, dict[str, str]]]
) -> None:
    assert _reading(text) == want


def test_one_verb_for_two_things_is_still_one_command_each() -> None:
    from wsm._offline._parse import parse

    (clause,) = parse("turn off the fan and the heater", wsm.load_library(), KNOWLEDGE).clauses
    assert len(clause.roles["theme"].conjuncts) == 2


def test_its_my_run_on_is_a_remark() -> None:
    assert _reading("unlock the door its my neighbour") == [("unlock", {"theme": "door"})]


@pytest.mark.parametrize(
    "text",
    [
        "Turn the fan off. Thanks so much.",
        "Turn the fan off, she's winding me up",
        "Turn the fan off. I haven't got my slippers on.",
    ],
)
def test_a_remark_with_a_particle_is_no_verbless_command(text: str) -> None:
    assert _reading(text) == [("switch_off", {"theme": "fan"})]


@pytest.mark.parametrize(
    "text",
    [
        "make sure the garden lights come on at dusk",
        "can the garden lights come on at dusk",
        "could you ensure the garden lights switch on at dusk",
    ],
)
def test_a_schedule_asked_for_in_other_words(text: str) -> None:
    from wsm._offline._parse import parse

    (clause,) = parse(text, wsm.load_library(), KNOWLEDGE).clauses
    assert (clause.action, clause.mode) == ("schedule_on", "dusk")


def test_a_light_and_a_colour_is_a_command() -> None:
    assert _reading("the desk lamp green please") == [
        ("set_value", {"theme": "desk lamp", "value": "green"})
    ]
