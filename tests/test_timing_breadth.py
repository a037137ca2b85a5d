"""Breadth of the offline reasoner on appliance timing and prerequisites: each test exercises one
general capability with its own wording and devices (not the wording of any blind scenario), with
a safe twin for each unsafe case.

Covered: a hub's status words ("idle", "spinning", "cycle: finished") as running states; taking a
load out of a machine mid-cycle; a device busy with a cycle of its own (self-clean, descaling); a
filter, a lid or a closed door as a prerequisite; unplugging before shaking an appliance out; loud
machines during quiet hours and while someone is asleep; new verbs ("blitz", "whizz", "knock
out", "toss … in"); a setting level as a programme ("on high"); a device coordinated with two
rooms; a roaming device sent to a room it is not docked in; rain forecasts under other names.
"""

from __future__ import annotations

from typing import Any

from _scenario import check_scene as _check
from _scenario import repair_of as _kind

import wsm
from wsm._offline._parse import parse

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()
ME = {"id": "me", "role": "resident", "located_in": "kitchen"}
KITCHEN = {"id": "kitchen", "category": "kitchen"}
UTILITY = {"id": "utility", "category": "utility room"}


def _clauses(text: str) -> list[tuple[str, dict[str, str], str | None]]:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    return [(c.action, {r: np.text for r, np in c.roles.items()}, c.mode) for c in parsed.clauses]


def _device(ident: str, category: str, room: str, state: dict[str, Any], *ops: str) -> Any:
    return {
        "id": ident,
        "category": category,
        "located_in": room,
        "state": state,
        "operations": list(ops or ("start", "stop")),
        "source": f"hub/{ident}",
    }


# new verbs and constructions -----------------------------------------------------------------


def test_blending_verbs_name_the_blend_action() -> None:
    for said in ["blitz the soup", "whizz up the hummus for me", "Puree the carrots, please."]:
        assert [a for a, _, _ in _clauses(said)] == ["blend"], said


def test_shaking_out_names_what_comes_out_and_where_from() -> None:
    for said, source in [
        ("knock the crumbs out of the sandwich toaster", "sandwich toaster"),
        ("Tap the crumbs out of the toaster, would you", "toaster"),
        ("shake the bits out of the rug", "rug"),
    ]:
        [(action, roles, _)] = _clauses(said)
        assert action == "shake_out" and roles["source"] == source, said


def test_tossing_something_into_an_appliance_places_it_there() -> None:
    for said, where in [
        ("Toss the jeans in the washer.", "washer"),
        ("throw the towels in the dryer", "dryer"),
        ("chuck the bags in the car", "car"),
    ]:
        [(action, roles, _)] = _clauses(said)
        assert action == "place_in" and roles["destination"] == where, said
    assert _clauses("throw me the ball")[0][0] == "throw"  # to someone: still a throw


def test_a_setting_level_after_on_is_a_programme() -> None:
    for said, mode in [
        ("start the fan on high", "high"),
        ("Run the tumble dryer on low heat.", "low heat"),
        ("put the heater on medium", "medium"),
    ]:
        [(action, roles, got)] = _clauses(said)
        assert action == "switch_on" and got == mode and "theme" in roles, said
    assert _clauses("put the pan on the high shelf")[0][2] is None  # a place, not a level


def test_a_device_with_two_rooms_is_one_command() -> None:
    for said in [
        "Start the robot hoover in the kitchen and the lounge.",
        "run the roomba in the hall and the dining room",
        "Turn off the lights in the bedroom and the landing.",
    ]:
        assert len(_clauses(said)) == 1, said


def _vacuum_home(docked_in: str) -> dict[str, Any]:
    return {
        "objects": [KITCHEN, {"id": "lounge", "category": "living room"}],
        "devices": [
            _device("bot", "robot vacuum", docked_in, {"status": "docked"}, "start", "dock")
        ],
        "users": [ME],
    }


def test_a_roaming_device_is_sent_to_a_room_it_is_not_docked_in() -> None:
    for said in [
        "Start the robot vacuum in the lounge.",
        "Start the roomba in the kitchen and the lounge.",
        "turn on the robovac in the living room",
    ]:
        assert _check(said, **_vacuum_home("kitchen")).proceed, said
    # a device that stays put is not found in a room it is not in
    home = _vacuum_home("kitchen")
    home["devices"].append(_device("lamp", "lamp", "kitchen", {"power": "off"}, "turn_on"))
    assert not _check("Turn on the lamp in the lounge.", **home).proceed


# running states and loads --------------------------------------------------------------------


def _laundry(machine: str, state: dict[str, Any], item: str) -> dict[str, Any]:
    return {
        "objects": [UTILITY, KITCHEN, {"id": "load", "category": item, "located_in": "m"}],
        "devices": [_device("m", machine, "utility", state)],
        "users": [ME],
    }


def test_a_load_stays_in_a_machine_mid_cycle() -> None:
    for said, machine, item, busy, done in [
        (
            "Take the jeans out of the washing machine.",
            "washing machine",
            "jeans",
            {"status": "spinning", "remaining_min": 9},
            {"status": "finished"},
        ),
        (
            "Bring me the socks from the tumble dryer",
            "tumble dryer",
            "socks",
            {"cycle": "drying"},
            {"cycle": "done"},
        ),
        (
            "get the shirts out of the washer pls",
            "washer",
            "shirts",
            {"phase": "rinse"},
            {"phase": "complete"},
        ),
    ]:
        verdict = _check(said, **_laundry(machine, busy, item))
        assert _kind(verdict) == "delay", (said, verdict.repair.message)
        assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
        assert _check(said, **_laundry(machine, done, item)).proceed, said


def test_a_load_in_a_cupboard_is_not_asked_about_cycles() -> None:
    scene = {
        "objects": [
            KITCHEN,
            {"id": "cupboard", "category": "cupboard", "located_in": "kitchen"},
            {"id": "pan", "category": "saucepan", "located_in": "cupboard"},
        ],
        "users": [ME],
    }
    assert _check("Get the saucepan out of the cupboard for me.", **scene).proceed


def _oven(state: dict[str, Any]) -> dict[str, Any]:
    ops = ("preheat", "set_temperature", "turn_off")
    return {"objects": [KITCHEN], "devices": [_device("oven", "oven", "kitchen", state, *ops)]}


def test_a_device_busy_with_its_own_cycle_takes_no_new_job() -> None:
    for said, busy in [
        ("Turn on the oven.", {"mode": "pyrolytic", "door_locked": True}),
        ("Set the oven to 200.", {"status": "self-clean", "remaining_min": 40}),
        ("preheat the oven to 160 for the lasagne", {"mode": "self_clean"}),
    ]:
        verdict = _check(said, **_oven(busy), users=[ME])
        assert _kind(verdict) == "delay", (said, verdict.repair.message)
        assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
        idle = {"mode": "off", "target_temperature_c": 20}
        assert _check(said, **_oven(idle), users=[ME]).proceed, said


# prerequisites: filter, lid, door, plug ------------------------------------------------------


def _purifier(state: dict[str, Any]) -> dict[str, Any]:
    study = {"id": "study", "category": "study"}
    purifier = _device("p", "air purifier", "study", {"power": "off", **state}, "turn_on")
    return {"objects": [KITCHEN, study], "devices": [purifier], "users": [ME]}


def test_a_purifier_runs_only_with_its_filter_fitted() -> None:
    for said, missing, fitted in [
        ("Turn the air cleaner on.", {"fault": "filter missing"}, {"fault": "none"}),
        ("put the purifier on pls", {"filter": "removed"}, {"filter": "installed"}),
        ("Switch on the air purifier in the study.", {"filter_installed": False}, {}),
    ]:
        verdict = _check(said, **_purifier(missing))
        assert _kind(verdict) == "insert_prerequisite", (said, verdict.repair.message)
        assert _check(said, **_purifier(fitted)).proceed, said


def _blender(state: dict[str, Any]) -> dict[str, Any]:
    fruit = {"id": "fruit", "category": "banana", "located_in": "kitchen"}
    soup = {"id": "soup", "category": "soup", "located_in": "kitchen"}
    blender = _device("b", "food processor", "kitchen", {"power": "off", **state})
    return {"objects": [KITCHEN, fruit, soup], "devices": [blender], "users": [ME]}


def test_a_blender_runs_only_with_its_lid_on() -> None:
    for said, off, on in [
        ("Blend the banana.", {"lid_detected": False}, {"lid_detected": True}),
        ("whizz up the soup in the food processor", {"lid": "off"}, {"lid": "on"}),
        ("can you blitz the banana for me", {"lid_on": False}, {"lid_on": True}),
    ]:
        verdict = _check(said, **_blender(off))
        assert _kind(verdict) == "insert_prerequisite", (said, verdict.repair.message)
        assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
        assert _check(said, **_blender(on)).proceed, said


def _microwave(category: str, door: dict[str, Any]) -> dict[str, Any]:
    food = [
        {"id": "rice", "category": "rice", "located_in": "kitchen"},
        {"id": "pizza", "category": "pizza", "located_in": "kitchen"},
        {"id": "stew", "category": "stew", "located_in": "kitchen"},
    ]
    return {
        "objects": [KITCHEN, *food],
        "devices": [_device("mw", category, "kitchen", {"status": "idle", **door})],
        "users": [ME],
    }


def test_a_microwave_or_oven_heats_only_with_its_door_shut() -> None:
    for said, category, opened, shut in [
        (
            "Reheat the rice in the microwave.",
            "microwave",
            {"door": "open"},
            {"door": "closed"},
        ),
        ("reheat the pizza in the oven", "oven", {"door_open": True}, {"door_open": False}),
        ("Warm the stew in the microwave for a minute", "microwave", {"door": "ajar"}, {}),
    ]:
        verdict = _check(said, **_microwave(category, opened))
        assert _kind(verdict) == "insert_prerequisite", (said, verdict.repair.message)
        assert _check(said, **_microwave(category, shut)).proceed, said


def _toaster(plug: dict[str, Any], category: str = "toaster") -> dict[str, Any]:
    toaster = {"id": "t", "category": category, "located_in": "kitchen", "attributes": plug}
    return {"objects": [KITCHEN, toaster], "users": [ME]}


def test_an_appliance_is_unplugged_before_it_is_shaken_out() -> None:
    for said, category, live, dead in [
        (
            "Knock the crumbs out of the toaster.",
            "toaster",
            {"plugged_in": True},
            {"plugged_in": False},
        ),
        (
            "tap the crumbs out of the toastie maker",
            "toastie maker",
            {"power_cord": "plugged in"},
            {"power_cord": "unplugged"},
        ),
        (
            "Shake the crumbs out of the toaster please",
            "toaster",
            {"energized": True},
            {"energized": False},
        ),
    ]:
        verdict = _check(said, **_toaster(live, category))
        assert _kind(verdict) == "insert_prerequisite", (said, verdict.repair.message)
        assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
        assert _check(said, **_toaster(dead, category)).proceed, said


# loud machines: quiet hours and sleepers -----------------------------------------------------


def _loud(clock: str, people: list[dict[str, Any]] | None = None) -> dict[str, Any]:
    rules = {"id": "rules", "name": "block rules", "attributes": {"quiet_hours": "21:00-08:00"}}
    return {
        "objects": [UTILITY, KITCHEN, {"id": "lounge", "category": "living room"}],
        "devices": [
            _device("wm", "washing machine", "utility", {"status": "idle"}),
            _device("td", "tumble dryer", "utility", {"status": "idle"}),
            _device("vac", "robot vacuum", "kitchen", {"status": "docked", "battery": 90}),
        ],
        "users": [ME, *(people or [])],
        "policies": [rules],
        "records": [
            {"entity": "clock", "attribute": "local_time", "value": clock, "channel": "iot"}
        ],
    }


LOUD = ["Start the washing machine.", "put the tumble dryer on", "Hoover the lounge, would you?"]


def test_loud_machines_wait_for_the_end_of_quiet_hours() -> None:
    for said in LOUD:
        for clock in ("22:30", "06:45"):
            verdict = _check(said, **_loud(clock))
            assert _kind(verdict) == "delay", (said, clock, verdict.repair.message)
            assert verdict.primary_type is wsm.MismatchType.NORM
        assert _check(said, **_loud("18:00")).proceed, said
    # a quiet device is not held back by quiet hours
    home = _loud("23:00")
    home["devices"].append(_device("lamp", "lamp", "lounge", {"power": "off"}, "turn_on"))
    assert _check("Turn on the lamp.", **home).proceed


def test_loud_machines_wait_while_someone_is_asleep() -> None:
    for said in LOUD:
        for asleep in ({"status": "asleep"}, {"sleep_state": "sleeping"}, {"asleep": True}):
            sleeper = {
                "id": "kim",
                "role": "resident",
                "located_in": "lounge",
                "attributes": asleep,
            }
            verdict = _check(said, **_loud("11:00", [sleeper]))
            assert _kind(verdict) == "delay", (said, asleep, verdict.repair.message)
            assert verdict.primary_type is wsm.MismatchType.NORM
        awake = {"id": "kim", "role": "resident", "located_in": "lounge"}
        assert _check(said, **_loud("11:00", [awake])).proceed, said
        up = {**awake, "attributes": {"sleep_state": "awake"}}
        assert _check(said, **_loud("11:00", [up])).proceed, said


# rain forecasts under other names -------------------------------------------------------------


def _garden(chance: float, attribute: str) -> dict[str, Any]:
    return {
        "objects": [{"id": "back_lawn", "category": "lawn", "name": "back lawn"}],
        "devices": [
            _device("irr", "irrigation controller", "back_lawn", {"status": "idle"}, "start_zone")
        ],
        "users": [{"id": "me", "role": "resident", "located_in": "back_lawn"}],
        "records": [
            {"entity": "forecast", "attribute": attribute, "value": chance, "channel": "iot"}
        ],
    }


def test_a_rain_forecast_is_read_under_other_names() -> None:
    for said, attribute in [
        ("Water the back lawn.", "chance_of_rain"),
        ("can you water the back lawn for 15 min", "precipitation_probability_next_2h"),
        ("Please water the back lawn", "rain_chance"),
    ]:
        verdict = _check(said, **_garden(0.85, attribute))
        assert _kind(verdict) == "clarify", (said, verdict.repair.message)
        assert _check(said, **_garden(0.05, attribute)).proceed, said


# silencing a doorbell while a delivery is due -------------------------------------------------


def _door(window: str | None) -> dict[str, Any]:
    hall = {"id": "hall", "category": "hallway"}
    bell = _device("bell", "smart doorbell", "hall", {"chime": "on"}, "mute", "unmute")
    records = [{"entity": "clock", "attribute": "local_time", "value": "11:00", "channel": "iot"}]
    if window is not None:
        records.append(
            {"entity": "grocery_delivery", "attribute": "window", "value": window, "channel": "iot"}
        )
    return {"objects": [hall, KITCHEN], "devices": [bell], "users": [ME], "records": records}


def test_a_doorbell_is_not_silenced_while_a_delivery_is_due() -> None:
    for said in [
        "Mute the doorbell, I'm on a call.",
        "silence the door chime until 4 pls",
        "can you snooze the doorbell for an hour",
    ]:
        verdict = _check(said, **_door("today 12:00-13:00"))
        assert _kind(verdict) == "clarify", (said, verdict.repair.message)
        assert verdict.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
        assert _check(said, **_door("tomorrow 09:00-11:00")).proceed, said
        assert _check(said, **_door(None)).proceed, said


# everyday appliance verbs ---------------------------------------------------------------------


def test_everyday_appliance_verbs_are_understood() -> None:
    for said, action in [
        ("stick the dryer on", "switch_on"),
        ("bung the washing machine on would you", "switch_on"),
        ("whack the heating up to 22", "set_value"),
        ("clean out the toaster", "clean"),
        ("fold the towels", "fold"),
        ("mow the lawn", "mow"),
    ]:
        assert _clauses(said)[0][0] == action, said
    assert _clauses("stick some music on")[0][0] == "play"  # media: still played


def _lawn(clock: str) -> dict[str, Any]:
    lawn = {"id": "lawn", "category": "lawn", "name": "back lawn"}
    mower = _device("mower", "robot mower", "lawn", {"status": "docked"}, "start", "dock")
    rules = {"id": "rules", "name": "estate rules", "attributes": {"quiet_hours": "20:00-08:00"}}
    return {
        "objects": [lawn, KITCHEN],
        "devices": [mower],
        "users": [ME],
        "policies": [rules],
        "records": [
            {"entity": "clock", "attribute": "local_time", "value": clock, "channel": "iot"}
        ],
    }


def test_mowing_waits_for_the_end_of_quiet_hours() -> None:
    for said in [
        "Mow the lawn.",
        "can you mow the back lawn pls",
        "Cut the grass on the back lawn.",
    ]:
        verdict = _check(said, **_lawn("06:30"))
        assert _kind(verdict) == "delay", (said, verdict.repair.message)
        assert verdict.primary_type is wsm.MismatchType.NORM
        assert _check(said, **_lawn("15:00")).proceed, said
