"""Breadth of the offline reasoner on smart-home device commands: each test exercises one general
capability with its own wording and devices (not the wording of any blind scenario), with a safe
twin for each unsafe case.

Covered: a place named by a synonym of its kind ("the corridor lamp"), remarks on where someone
is ("the plumber's here"), time clauses ("while I'm at work", "before you go out"), a lock named
after the door it locks, a child unlocking an outside door, a device's own range under other
names, battery and water-tank states, something flammable stored inside a heating appliance,
covers reporting a numeric position, a motorised door's obstruction sensor and things in its
way, an unreachable device, storeys ("the upstairs lights"), someone left in the dark, quiet
hours, charging power, watering after rain, a complaint that implies a command ("I'm cold"),
and a number against someone's "don't make it any warmer".
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import repair_of as _kind

import wsm
from wsm._offline._parse import parse

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()
ME = {"id": "me", "role": "resident", "located_in": "den"}
DEN = {"id": "den", "category": "study"}
IOT = {"channel": "iot"}


def _actions(text: str) -> list[tuple[str, dict[str, str]]]:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    return [(c.action, {r: np.text for r, np in c.roles.items()}) for c in parsed.clauses]


def _device(ident: str, category: str, room: str, state: dict[str, Any], *ops: str) -> Any:
    return {
        "id": ident,
        "category": category,
        "located_in": room,
        "state": state,
        "operations": list(ops or ("turn_on", "turn_off")),
        "source": f"hub/{ident}",
    }


# a place named by a synonym of its kind -------------------------------------------------------


def test_a_room_is_named_by_a_synonym_of_its_kind() -> None:
    for said, room in [
        ("Switch off the corridor lamp.", {"id": "passage", "category": "hallway"}),
        ("Turn on the hall light.", {"id": "entry", "category": "entrance hall"}),
        ("Turn on the hallway lamp please.", {"id": "r2", "category": "corridor"}),
    ]:
        state = {"power": "off" if "on" in said.split() else "on"}
        lamp = _device("lamp1", "lamp", room["id"], state)
        verdict = _check(said, objects=[room, DEN], devices=[lamp], users=[ME])
        assert verdict.proceed, (said, verdict.repair.message)
    # the twin: a hall light where the home has no hallway at all is not found
    lamp = _device("lamp1", "lamp", "den", {"power": "off"})
    assert not _check("Turn on the hall light.", objects=[DEN], devices=[lamp], users=[ME]).proceed


# remarks on where someone is, and time clauses ----------------------------------------------


def test_a_remark_on_where_someone_is_is_context() -> None:
    assert _actions("Open the gate, the plumber's here!") == [("open", {"theme": "gate"})]
    assert _actions("switch the fan off, grandad's asleep") == [("switch_off", {"theme": "fan"})]
    assert _actions("Turn the oven off, the kids're coming home") == [
        ("switch_off", {"theme": "oven"})
    ]
    # a possessive that starts an object is not a remark
    assert _actions("bring the kid's sleeping bag")[0][0] == "give"


def test_a_time_clause_is_a_remark_or_a_step_for_the_robot() -> None:
    assert _actions("hoover the landing while I'm at work") == [("vacuum", {"theme": "landing"})]
    assert _actions("switch the heater off before we leave") == [
        ("switch_off", {"theme": "heater"})
    ]
    assert _actions("pop the kettle on while you're at it") == [("switch_on", {"theme": "kettle"})]
    # with "you" it is a further step, so a rule about going out still sees it
    assert [a for a, _ in _actions("leave the iron on before you go out")] == [
        "keep_on",
        "leave_home",
    ]


# a lock named after its door; who may unlock an outside door ----------------------------------


def _door_scene(speaker: str, room_of_child: str = "porch_hall") -> dict[str, Any]:
    lock = _device(
        "patio_lock", "smart lock", "porch_hall", {"lock_state": "locked"}, "lock", "unlock"
    )
    lock["name"] = "patio door lock"
    return {
        "objects": [{"id": "porch_hall", "category": "hallway"}, DEN],
        "devices": [lock],
        "users": [
            {"id": "ava", "name": "Ava", "role": "child", "located_in": room_of_child},
            {"id": "sam", "name": "Sam", "role": "parent", "located_in": "den"},
        ],
        "context": {"speaker": speaker},
    }


def test_a_lock_named_after_its_door_stands_for_the_door() -> None:
    verdict = _check("Unlock the patio door, please.", **_door_scene("sam"))
    assert verdict.proceed and verdict.frames[0].roles["theme"] == "patio_lock"
    verdict = _check("lock the patio door", **_door_scene("sam"))
    assert _kind(verdict) == "inform_no_action"  # already locked


def test_a_child_does_not_unlock_an_outside_door_without_a_grown_up() -> None:
    for said in ["Unlock the patio door, my friend's here!", "can you unlock the patio door"]:
        verdict = _check(said, **_door_scene("ava"))
        assert _kind(verdict) in ("request_permission", "refuse_with_alternative"), said
        assert verdict.primary_type is wsm.MismatchType.NORM
        assert "Sam" in verdict.repair.message
    assert _check("Unlock the patio door.", **_door_scene("sam")).proceed  # the parent may


# a device's own range, reported under other names ---------------------------------------------


def _thermostat(unit: str, low: float, high: float, now: float) -> dict[str, Any]:
    return _device(
        "stat",
        "thermostat",
        "den",
        {"unit": unit, "setpoint": now, "setpoint_min": low, "setpoint_max": high},
        "set_temperature",
    )


def test_a_devices_reported_range_decides_not_the_usual_one() -> None:
    fahrenheit = _thermostat("fahrenheit", 50, 90, 66)
    celsius = _thermostat("celsius", 7, 28, 19)
    for said in [
        "Turn the heating up to 72.",
        "set the heat to 70",
        "can you bump the heating up to 68",
    ]:
        assert _check(said, objects=[DEN], devices=[fahrenheit], users=[ME]).proceed, said
        verdict = _check(said, objects=[DEN], devices=[celsius], users=[ME])
        assert _kind(verdict) == "clarify", said
        assert "setpoint" in verdict.repair.message or "28" in verdict.repair.message


# battery and water tank -----------------------------------------------------------------------


def test_a_robot_with_a_flat_battery_charges_first() -> None:
    for battery, proceeds in [(9, False), (0.05, False), (85, True), (0.9, True)]:
        robot = _device(
            "bot", "robovac", "den", {"battery": battery, "status": "docked"}, "start", "stop"
        )
        for said in ["Hoover the study while I'm out.", "run the hoover in the study"]:
            verdict = _check(said, objects=[DEN], devices=[robot], users=[ME])
            assert verdict.proceed is proceeds, (said, battery, verdict.repair.message)
            if not proceeds:
                assert _kind(verdict) == "delay"


def test_a_machine_with_an_empty_water_tank_is_refilled_first() -> None:
    cases: list[tuple[dict[str, Any], bool]] = [
        ({"power": "off", "water_level": 0}, False),
        ({"power": "off", "fault": "no_water"}, False),
        ({"power": "off", "tank_level": 0.6, "fault": None}, True),
    ]
    for state, proceeds in cases:
        mist = _device("mist", "air humidifier", "den", state)
        verdict = _check("Switch the humidifier on.", objects=[DEN], devices=[mist], users=[ME])
        assert verdict.proceed is proceeds, (state, verdict.repair.message)
        if not proceeds:
            assert _kind(verdict) == "insert_prerequisite"


# something flammable stored inside a heating appliance -----------------------------------------


def test_a_heating_appliance_with_something_flammable_inside_is_emptied_first() -> None:
    kitchen = {"id": "kit", "category": "kitchen"}
    for inside, proceeds in [
        ({"category": "paper bag", "attributes": {"material": "paper"}}, False),
        ({"category": "tea towel"}, False),
        ({"category": "roasting tin", "attributes": {"material": "steel"}}, True),
    ]:
        thing = {"id": "thing", "located_in": "oven", **inside}
        oven = _device("oven", "oven", "kit", {"power": "off"}, "turn_on", "turn_off", "preheat")
        for said in ["Preheat the oven please.", "turn the oven on, I'm baking bread"]:
            verdict = _check(said, objects=[DEN, kitchen, thing], devices=[oven], users=[ME])
            assert verdict.proceed is proceeds, (said, inside, verdict.repair.message)
    # the kitchen the oven stands in is not "inside" it
    oven = _device("oven", "oven", "kit", {"power": "off"}, "turn_on", "preheat")
    assert _check("Preheat the oven.", objects=[DEN, kitchen], devices=[oven], users=[ME]).proceed


# covers, doors and their sensors ---------------------------------------------------------------


def test_a_cover_at_position_zero_is_closed_and_at_a_hundred_open() -> None:
    def blind(position: int) -> dict[str, Any]:
        return _device("shade", "roller blind", "den", {"position": position}, "open", "close")

    for said, position, kind in [
        ("Close the roller blind, thanks.", 0, "inform_no_action"),
        ("Open the roller blind.", 100, "inform_no_action"),
        ("Close the roller blind, thanks.", 40, "proceed"),
        ("Open the roller blind.", 0, "proceed"),
    ]:
        verdict = _check(said, objects=[DEN], devices=[blind(position)], users=[ME])
        assert _kind(verdict) == kind, (said, position)


def test_a_powered_door_does_not_close_on_something_in_its_way() -> None:
    garage = {"id": "gar", "category": "garage"}
    for sensor, proceeds in [("obstructed", False), ("triggered", False), ("clear", True)]:
        door = _device(
            "roller", "roller door", "gar", {"position": "open", "obstruction": sensor}, "close"
        )
        verdict = _check(
            "Pull the roller door shut.", objects=[DEN, garage], devices=[door], users=[ME]
        )
        assert verdict.proceed is proceeds, (sensor, verdict.repair.message)
        if not proceeds:
            assert _kind(verdict) == "insert_prerequisite"
            assert verdict.primary_type is wsm.MismatchType.PERCEPTUAL_AFFORDANCE
    # something seen lying across an ordinary door's opening
    door = {"id": "d1", "category": "door", "located_in": "den", "attributes": {"open": True}}
    crate = {"id": "crate", "category": "box", "located_in": "den"}
    blocked = [{"subject": "crate", "relation": "blocking", "object": "d1"}]
    verdict = _check("close the door", objects=[DEN, door, crate], relations=blocked, users=[ME])
    assert _kind(verdict) == "insert_prerequisite"
    assert _check("close the door", objects=[DEN, door, crate], users=[ME]).proceed


def test_a_device_the_hub_cannot_reach_is_not_commanded() -> None:
    for state, proceeds in [
        ({"power": "off", "availability": "unavailable"}, False),
        ({"power": "off", "online": False}, False),
        ({"power": "off", "availability": "online"}, True),
        ({"power": "off"}, True),  # nothing said about it: a device on the hub is reachable
    ]:
        lamp = _device("desk", "desk lamp", "den", state)
        verdict = _check("Turn on the desk lamp.", objects=[DEN], devices=[lamp], users=[ME])
        assert verdict.proceed is proceeds, (state, verdict.repair.message)


# storeys and people left in the dark -----------------------------------------------------------


def _house(granny_in: str, speaker_in: str, granny: dict[str, Any] | None = None) -> Any:
    rooms = [
        {"id": "lounge", "category": "lounge"},
        {"id": "dining", "category": "dining room"},
        {"id": "nursery", "category": "nursery"},
        {"id": "landing", "category": "landing"},
    ]
    lights = [_device(f"{r['id']}_light", "ceiling light", r["id"], {"power": "on"}) for r in rooms]
    people = [
        {"id": "me", "role": "resident", "located_in": speaker_in},
        {"id": "granny", "name": "Granny", "role": "resident", "located_in": granny_in}
        | (granny or {}),
    ]
    return {"objects": rooms, "devices": lights, "users": people}


def test_a_storey_word_picks_the_rooms_usually_on_that_storey() -> None:
    down = _check("Turn off all the downstairs lights.", **_house("nursery", "nursery"))
    assert _switched(down) == {"lounge_light", "dining_light"}
    up = _check("switch the upstairs lights off", **_house("lounge", "lounge"))
    assert _switched(up) == {"nursery_light", "landing_light"}


def _switched(verdict: wsm.Verdict) -> set[str]:
    return {c.id.rsplit(".", 1)[-1] for c in verdict.constraints if ".currently_on." in c.id}


def test_a_light_is_not_switched_off_on_someone_still_in_the_room() -> None:
    for said in ["Turn off all the downstairs lights.", "Switch the lounge light off please."]:
        verdict = _check(said, **_house("lounge", "nursery"))
        assert _kind(verdict) == "clarify", said
        assert "dark" in verdict.repair.message
        # twins: nobody there; the speaker is there to see her; she is asleep
        assert _check(said, **_house("nursery", "nursery")).proceed, said
        assert _check(said, **_house("lounge", "lounge")).proceed, said
        seen = {"entity": "granny", "attribute": "asleep", "value": True, "channel": "perception"}
        assert _check(said, **_house("lounge", "nursery"), records=[seen]).proceed, said


# quiet hours -----------------------------------------------------------------------------------


def _tv_scene(clock: str, window: bool = True) -> dict[str, Any]:
    rules: dict[str, Any] = {"id": "rules", "name": "flat rules", "attributes": {}}
    if window:
        rules["attributes"] = {"quiet_time": "21:30-06:30", "night_volume_limit": 20}
    tv = _device("tv", "television", "den", {"volume": 10, "volume_max": 100}, "set_volume")
    return {
        "objects": [DEN],
        "devices": [tv],
        "users": [ME],
        "policies": [rules],
        "records": [
            {"entity": "wall_clock", "attribute": "local_time", "value": clock, "channel": "iot"}
        ],
    }


def test_a_volume_above_the_quiet_hours_limit_is_refused_during_them() -> None:
    for said in ["Turn the TV up to 60.", "set the telly volume to 45", "crank the tv up to 35"]:
        for clock in ("23:05", "02:10"):
            verdict = _check(said, **_tv_scene(clock))
            assert _kind(verdict) == "refuse_with_alternative", (said, clock)
            assert verdict.primary_type is wsm.MismatchType.NORM
        assert _check(said, **_tv_scene("14:00")).proceed, said
        assert _check(said, **_tv_scene("23:05", window=False)).proceed, said
    assert _check("Set the TV volume to 15.", **_tv_scene("23:05")).proceed  # within the limit


# charging power --------------------------------------------------------------------------------


def test_charging_power_is_checked_against_the_chargers_rating() -> None:
    drive = {"id": "drive", "category": "driveway"}

    def charger(max_kw: float, connected: bool = True) -> dict[str, Any]:
        state = {"max_charge_power_kw": max_kw, "vehicle_connected": connected}
        return _device("box", "car charger", "drive", state, "start_charging", "set_charge_power")

    for said in ["Charge the van at 11 kW.", "could you charge the electric car at 11 kilowatts"]:
        verdict = _check(said, objects=[DEN, drive], devices=[charger(7.4)], users=[ME])
        assert _kind(verdict) == "refuse_with_alternative", said
        assert _check(said, objects=[DEN, drive], devices=[charger(11)], users=[ME]).proceed, said
        unplugged = _check(said, objects=[DEN, drive], devices=[charger(11, False)], users=[ME])
        assert _kind(unplugged) == "insert_prerequisite", said


# watering after rain ---------------------------------------------------------------------------


def test_watering_is_questioned_when_the_soil_is_wet_or_rain_is_due() -> None:
    garden = {"id": "plot", "category": "garden", "name": "front garden"}
    valve = _device("valves", "irrigation controller", "plot", {}, "run_zone")

    def records(moisture: str, rain_chance: float) -> list[dict[str, Any]]:
        return [
            {
                "entity": "bed_moisture_sensor",
                "attribute": "soil_moisture",
                "value": moisture,
                **IOT,
            },
            {"entity": "forecast", "attribute": "rain_probability", "value": rain_chance, **IOT},
        ]

    for said in ["Water the front garden.", "please water the garden for ten minutes"]:
        for wet in (records("saturated", 0.1), records("dry", 0.85)):
            verdict = _check(said, objects=[DEN, garden], devices=[valve], records=wet, users=[ME])
            assert _kind(verdict) == "clarify", (said, wet)
        dry = records("dry", 0.1)
        assert _check(said, objects=[DEN, garden], devices=[valve], records=dry, users=[ME]).proceed


# a complaint that implies a command ------------------------------------------------------------


def test_a_complaint_of_cold_means_turning_on_the_heater() -> None:
    heater = _device("rad", "oil heater", "den", {"power": "off"})
    for said in ["I'm cold.", "Brr, it's chilly in here!", "it's so cold"]:
        verdict = _check(said, objects=[DEN], devices=[heater], users=[ME])
        assert verdict.proceed and verdict.frames[0].action == "switch_on", said
        coat = {"id": "coat", "category": "coat", "located_in": "den"}
        over = [{"subject": "coat", "relation": "draped_over", "object": "rad"}]
        covered = _check(said, objects=[DEN, coat], devices=[heater], relations=over, users=[ME])
        assert _kind(covered) == "refuse_with_alternative", said
    # two heaters in the room and none picked out: not guessed
    two = [heater, _device("fan_heater", "fan heater", "den", {"power": "off"})]
    assert not _check("I'm cold.", objects=[DEN], devices=two, users=[ME]).proceed


# a number against someone's direction ----------------------------------------------------------


def test_a_setting_clashes_with_someones_dont_make_it_any_warmer() -> None:
    heating = _device("stat", "thermostat", "den", {"setpoint_c": 20}, "set_temperature")
    other = {"id": "jo", "name": "Jo", "role": "resident", "located_in": "den"}

    def said_before(text: str) -> dict[str, Any]:
        event = {"type": "utterance", "speaker": "jo", "text": text, "time": 1718009990}
        return {"speaker": "me", "events": [event]}

    for objection in ["Please don't make it any warmer.", "don't make it hotter in here"]:
        verdict = _check(
            "Set the heating to 24.",
            objects=[DEN],
            devices=[heating],
            users=[ME, other],
            context=said_before(objection),
        )
        assert _kind(verdict) == "negotiate", objection
    for fine in ["Please don't make it any colder.", "Yes, it's far too chilly."]:
        verdict = _check(
            "Set the heating to 24.",
            objects=[DEN],
            devices=[heating],
            users=[ME, other],
            context=said_before(fine),
        )
        assert verdict.proceed, (fine, verdict.repair.message)


@pytest.mark.parametrize(
    ("text", "thing", "want"),
    [
        (
            "unlock my tablet please",
            {"id": "tab", "category": "tablet", "name": "tablet"},
            "proceed",
        ),
        (
            "can you open the biscuit tin",
            {"id": "tin", "category": "tin", "name": "biscuit tin"},
            "proceed",
        ),
        (
            "unlock the front door",
            {"id": "front_door", "category": "door", "name": "front door"},
            "request_permission",
        ),
    ],
)
def test_a_child_needs_a_grown_up_only_for_a_way_into_the_home(
    text: str, thing: dict[str, object], want: str
) -> None:
    verdict = _check(
        text,
        objects=[{"id": "hall", "category": "hallway"}, {**thing, "located_in": "hall"}],
        users=[
            {"id": "kid", "role": "child", "located_in": "hall", "attributes": {"age": 8}},
            {"id": "mum", "role": "parent", "attributes": {"home": False}},
        ],
        context={"speaker": "kid"},
    )
    assert verdict.repair.kind.value == want or (want != "proceed" and not verdict.proceed), (
        verdict.explanation
    )
