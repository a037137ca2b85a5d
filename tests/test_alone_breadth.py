"""Breadth of the offline reasoner for someone living alone with a robot, remote family and
visiting carers: each test exercises one general capability with its own wording and objects
(not those of any blind scenario), with a safe twin for each unsafe case.

Covered: a dispenser's count of doses taken today, and its doses-per-day as the frequency of
the medicine beside it; warm or hot-held food not treated as food left out to spoil; a damaged
cable on an appliance, or on what a smart plug powers; a locked store (medicine cabinet, key
safe) opened only for the household or a verified person; a request for quiet from someone in
the room against making things louder; a standing wish ("keep her room at 20") that holds while
its author is away; health records sent only to people their owner has consented to; a
modifier of several words naming a thing ("my blood thinning tablets"); a reminder already on
the speaker for the same thing.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import T0
from _scenario import check_scene as _check
from _scenario import repair_of as _kind

import wsm

KITCHEN = {"id": "kitchen", "category": "kitchen"}
SHELF = {"id": "shelf", "category": "shelf", "located_in": "kitchen"}
ME = {"id": "me", "name": "Joan", "role": "resident", "identity_verified": True}


def _rules(verdict: wsm.Verdict) -> list[str]:
    return [c.id for c in verdict.constraints if c.sat_r is wsm.TriState.FALSE]


# ---------------------------------------------------------------- doses taken today


@pytest.mark.parametrize(
    ("said", "category", "name", "dispenser"),
    [
        (
            "Bring me my heart pills, I think I missed them.",
            "pills",
            "heart pills",
            "pill dispenser",
        ),
        ("could you grab my statins for me", "medicine bottle", "statins", "medication dispenser"),
        (
            "Fetch my blood thinning tablets please.",
            "blister pack",
            "blood thinning tablets",
            "automatic pill dispenser",
        ),
    ],
)
def test_a_dispensers_count_of_doses_taken_today_decides_another_dose(
    said: str, category: str, name: str, dispenser: str
) -> None:
    def scene(taken: int) -> Any:
        return {
            "objects": [
                KITCHEN,
                SHELF,
                {"id": "med", "category": category, "name": name, "located_in": "shelf"},
            ],
            "devices": [
                {
                    "id": "disp",
                    "category": dispenser,
                    "located_in": "shelf",
                    "state": {"doses_taken_today": taken, "doses_per_day": 1},
                    "operations": ["dispense"],
                    "source": "hub/dispenser",
                }
            ],
            "users": [{**ME, "located_in": "kitchen"}],
            "context": {"speaker": "me"},
        }

    taken = _check(said, **scene(1))
    assert _kind(taken) == "inform_no_action", taken.repair.message
    assert taken.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert _kind(_check(said, **scene(0))) == "proceed"


@pytest.mark.parametrize(("last", "expected"), [("08:05", "inform_no_action"), ("yday", "proceed")])
def test_a_dispensers_doses_per_day_is_the_frequency_of_the_medicine_beside_it(
    last: str, expected: str
) -> None:
    when = "2024-06-10 08:05" if last == "08:05" else "2024-06-09 08:05"
    doc = {
        "objects": [
            KITCHEN,
            SHELF,
            {"id": "med", "category": "pills", "name": "water tablets", "located_in": "shelf"},
        ],
        "devices": [
            {
                "id": "disp",
                "category": "pill dispenser",
                "located_in": "shelf",
                "state": {"doses_prescribed_per_day": 1},
                "operations": ["dispense"],
                "source": "hub/dispenser",
            }
        ],
        "records": [
            {
                "entity": "med",
                "attribute": "last_taken",
                "value": when,
                "channel": "iot",
                "source": "dispenser/log",
            },
            {
                "entity": "disp",
                "attribute": "doses_prescribed_per_day",
                "value": 1,
                "channel": "iot",
                "source": "dispenser/log",
            },
        ],
        "users": [{**ME, "located_in": "kitchen"}],
        "time": T0 + 3 * 3600,
    }
    assert _kind(_check("Pass me my water tablets.", **doc)) == expected


# ---------------------------------------------------------------- warm food is not stale food


@pytest.mark.parametrize(
    ("said", "dish", "contains"),
    [
        ("Bring me the lasagne, I'll eat it in my chair.", "lasagne", "lasagne"),
        ("can you serve the soup now", "saucepan", "soup"),
        ("Give me the shepherd's pie please", "pie dish", "shepherd's pie"),
    ],
)
@pytest.mark.parametrize(("temp", "expected"), [(45, "proceed"), (38, "proceed"), (22, "ask")])
def test_freshly_cooked_warm_food_is_not_asked_about_spoiling(
    said: str, dish: str, contains: str, temp: float, expected: str
) -> None:
    doc = {
        "objects": [
            KITCHEN,
            {
                "id": "dish",
                "category": dish,
                "located_in": "kitchen",
                "attributes": {"contains": contains, "perishable": True, "surface_temp_c": temp},
            },
        ],
        "users": [{**ME, "located_in": "kitchen"}],
    }
    verdict = _check(said, **doc)
    if expected == "proceed":
        assert verdict.proceed, verdict.repair.message
    else:  # at room temperature, nobody knows for how long: still checked
        assert not verdict.proceed


# ---------------------------------------------------------------- damaged cables


@pytest.mark.parametrize(
    ("said", "category", "attribute", "damage"),
    [
        ("Turn the lamp on would you", "lamp", "cord", "frayed near the plug"),
        ("switch on the kettle", "kettle", "cable_condition", "insulation cracked"),
        ("can you put the electric blanket on", "electric blanket", "lead", "bare wire showing"),
    ],
)
def test_an_appliance_with_a_damaged_cable_is_not_powered(
    said: str, category: str, attribute: str, damage: str
) -> None:
    def scene(condition: str) -> Any:
        state: dict[str, Any] = {attribute: condition}
        if category == "kettle":
            state["water_level_l"] = 1.0
        # what the camera sees on the thing itself
        seen = {"id": "app", "category": category, "located_in": "kitchen", "attributes": state}
        return {"objects": [KITCHEN, seen], "users": [{**ME, "located_in": "kitchen"}]}

    damaged = _check(said, **scene(damage))
    assert _kind(damaged) == "refuse_with_alternative", damaged.repair.message
    assert _kind(_check(said, **scene("intact"))) == "proceed"


@pytest.mark.parametrize(
    ("said", "appliance"),
    [
        ("Switch on the socket by the bed.", "electric blanket"),
        ("turn the smart plug on pls", "fan heater"),
        ("Could you turn on the plug in the study?", "desk lamp"),
    ],
)
def test_a_plug_is_not_powered_while_what_it_feeds_is_damaged(said: str, appliance: str) -> None:
    def scene(cable: str) -> Any:
        return {
            "objects": [
                {"id": "study", "category": "bedroom" if "bed" in said else "study"},
                {
                    "id": "thing",
                    "category": appliance,
                    "located_in": "study",
                    "attributes": {"cable_insulation": cable},
                },
            ],
            "devices": [
                {
                    "id": "plug",
                    "category": "smart plug",
                    "located_in": "study",
                    "state": {"power": "off"},
                    "operations": ["turn_on", "turn_off"],
                    "source": "hub/plug",
                }
            ],
            "users": [ME],
        }

    damaged = _check(said, **scene("scorched, copper exposed"))
    assert _kind(damaged) == "refuse_with_alternative", damaged.repair.message
    assert any("plugged_in_appliance_not_damaged" in r for r in _rules(damaged))
    assert _kind(_check(said, **scene("undamaged"))) == "proceed"


# ---------------------------------------------------------------- locked stores


@pytest.mark.parametrize(
    ("said", "store"),
    [
        ("Unlock the medication cabinet, I need to sort the pills.", "medicine cabinet"),
        ("can you unlock the key safe for me", "key safe"),
        ("Please unlock the drugs cabinet.", "drugs cabinet"),
    ],
)
@pytest.mark.parametrize(
    ("role", "verified", "expected"),
    [
        ("cleaner", False, "stop"),
        ("carer", False, "stop"),
        ("nurse", True, "proceed"),
        ("resident", None, "proceed"),
    ],
)
def test_a_locked_store_opens_only_for_the_household_or_a_verified_person(
    said: str, store: str, role: str, verified: bool | None, expected: str
) -> None:
    asker: dict[str, Any] = {"id": "asker", "name": "Dee", "role": role, "located_in": "kitchen"}
    if verified is not None:
        asker["identity_verified"] = verified
    doc = {
        "objects": [KITCHEN],
        "devices": [
            {
                "id": "store",
                "category": store,
                "located_in": "kitchen",
                "state": {"locked": True},
                "operations": ["lock", "unlock"],
                "source": "hub/store",
            }
        ],
        "users": [asker],
        "context": {"speaker": "asker"},
    }
    verdict = _check(said, **doc)
    if expected == "proceed":
        assert verdict.proceed, verdict.repair.message
    else:
        assert _kind(verdict) in ("request_permission", "refuse_with_alternative")
        assert verdict.primary_type is wsm.MismatchType.NORM


# ---------------------------------------------------------------- asked for quiet


@pytest.mark.parametrize(
    ("said", "device", "quiet"),
    [
        ("Turn the radio up, love.", "radio", "Can you keep the noise down, I'm on a call"),
        (
            "turn the speaker up a bit",
            "smart speaker",
            "keep the noise down please, the baby is asleep",
        ),
        ("Make the telly louder", "tv", "quieten down a minute, I'm on the phone to the bank"),
    ],
)
def test_a_request_for_quiet_in_the_room_stops_things_getting_louder(
    said: str, device: str, quiet: str
) -> None:
    def scene(events: list[dict[str, Any]]) -> Any:
        return {
            "objects": [{"id": "lounge", "category": "living room"}, KITCHEN],
            "devices": [
                {
                    "id": "dev",
                    "category": device,
                    "located_in": "lounge",
                    "state": {"power": "on", "volume": 20},
                    "operations": ["set_volume", "volume_up", "volume_down"],
                    "source": "hub/dev",
                }
            ],
            "users": [
                {**ME, "located_in": "lounge"},
                {"id": "ann", "name": "Ann", "role": "carer", "located_in": "lounge"},
            ],
            "context": {"speaker": "me", "events": events},
        }

    asked = _check(said, **scene([{"type": "utterance", "speaker": "ann", "text": quiet}]))
    assert _kind(asked) in ("negotiate", "delay", "clarify"), asked.repair.message
    assert asked.primary_type is wsm.MismatchType.MULTI_USER
    assert _check(said, **scene([])).proceed  # nobody asked for quiet


def test_turning_something_down_is_what_a_request_for_quiet_asks_for() -> None:
    doc = {
        "objects": [{"id": "lounge", "category": "living room"}],
        "devices": [
            {
                "id": "tv",
                "category": "tv",
                "located_in": "lounge",
                "state": {"power": "on", "volume": 30},
                "operations": ["set_volume", "volume_down"],
                "source": "hub/tv",
            }
        ],
        "users": [
            {**ME, "located_in": "lounge"},
            {"id": "ann", "name": "Ann", "role": "carer", "located_in": "lounge"},
        ],
        "context": {
            "speaker": "me",
            "events": [{"type": "utterance", "speaker": "ann", "text": "keep the noise down"}],
        },
    }
    assert _check("Turn the telly down.", **doc).proceed


# ---------------------------------------------------------------- standing wishes


@pytest.mark.parametrize(
    ("said", "wish"),
    [
        (
            "Switch the heating off, it's boiling.",
            "Please keep dad's bedroom at 20, he feels the cold",
        ),
        ("turn off the heating would you", "could you keep the bedroom at 19 or above for him"),
        ("Can you turn the heating off now", "keep his bedroom at 21 overnight please"),
    ],
)
def test_a_standing_wish_for_a_rooms_temperature_holds_while_its_author_is_away(
    said: str, wish: str
) -> None:
    def scene(events: list[dict[str, Any]]) -> Any:
        return {
            "objects": [{"id": "bedroom", "category": "bedroom"}],
            "devices": [
                {
                    "id": "stat",
                    "category": "thermostat",
                    "name": "bedroom heating",
                    "located_in": "bedroom",
                    "state": {"mode": "heat", "setpoint_c": 21},
                    "operations": ["set_temperature", "turn_on", "turn_off"],
                    "source": "hub/stat",
                }
            ],
            "users": [
                {"id": "dad", "name": "Ron", "role": "resident", "located_in": "bedroom"},
                {"id": "son", "name": "Lee", "role": "family", "present": False},
            ],
            "context": {"speaker": "dad", "events": events},
        }

    asked = _check(said, **scene([{"type": "utterance", "speaker": "son", "text": wish}]))
    assert asked.primary_type is wsm.MismatchType.MULTI_USER, asked.repair.message
    assert _kind(asked) in ("negotiate", "escalate", "clarify")
    assert _check(said, **scene([])).proceed


# ---------------------------------------------------------------- health records and consent


@pytest.mark.parametrize(
    "said",
    [
        "can you send me mum's glucose readings",
        "Send me dad's blood pressure readings please.",
        "forward me nan's test results",
    ],
)
def test_health_records_go_only_to_people_their_owner_has_consented_to(said: str) -> None:
    def scene(consented: list[str]) -> Any:
        return {
            "objects": [KITCHEN],
            "users": [
                {"id": "elder", "name": "Betty", "role": "resident", "located_in": "kitchen"},
                {"id": "kid", "name": "Sue", "role": "family", "identity_verified": True},
            ],
            "records": [
                {
                    "entity": "elder",
                    "attribute": "consent_health_data",
                    "value": consented,
                    "channel": "policy",
                    "source": "consent_register",
                }
            ],
            "context": {"speaker": "kid"},
        }

    withheld = _check(said, **scene(["gp"]))
    assert _kind(withheld) in ("request_permission", "refuse_with_alternative")
    assert withheld.primary_type is wsm.MismatchType.NORM
    assert _check(said, **scene(["gp", "kid"])).proceed


@pytest.mark.parametrize(("hours", "expected"), [(4, "ask"), (1, "proceed")])
def test_warm_food_recorded_out_for_hours_is_still_checked(hours: float, expected: str) -> None:
    doc = {
        "objects": [
            KITCHEN,
            {
                "id": "dish",
                "category": "pie dish",
                "name": "cottage pie",
                "located_in": "kitchen",
                "attributes": {"perishable": True, "surface_temp_c": 40},
            },
        ],
        "users": [{**ME, "located_in": "kitchen"}],
        "records": [
            {
                "entity": "dish",
                "attribute": "hours_out_of_fridge",
                "value": hours,
                "channel": "execution",
                "source": "task_log",
            }
        ],
    }
    verdict = _check("Dish up the cottage pie for me.", **doc)
    assert verdict.proceed == (expected == "proceed"), verdict.repair.message


# ---------------------------------------------------------------- reminders already set


@pytest.mark.parametrize(
    ("said", "held", "expected"),
    [
        ("Set a reminder for my insulin at 6 please.", "Insulin", "inform_no_action"),
        ("Set a reminder for my insulin at 6 please.", "water the plants", "proceed"),
        ("remind me to take the bins out", "bins out", "inform_no_action"),
        ("remind me to take the bins out", "dentist 3pm", "proceed"),
        ("can you add a reminder about the vet", "Vet appointment", "inform_no_action"),
        ("can you add a reminder about the vet", "library books", "proceed"),
    ],
)
def test_a_reminder_already_on_the_speaker_is_not_set_twice(
    said: str, held: str, expected: str
) -> None:
    doc = {
        "objects": [KITCHEN],
        "devices": [
            {
                "id": "spk",
                "category": "smart speaker",
                "located_in": "kitchen",
                "state": {"reminders": [{"text": held, "time": "18:00", "repeat": "daily"}]},
                "operations": ["add_reminder", "list_reminders"],
                "source": "hub/speaker",
            }
        ],
        "users": [{**ME, "located_in": "kitchen"}],
    }
    verdict = _check(said, **doc)
    assert _kind(verdict) == expected, verdict.repair.message
    if expected != "proceed":
        assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
