"""Night-routine breadth: everyday wording and situations a family home raises at bedtime.

Each capability is pinned with wording and objects other than the blind set's, with a safe twin
for each unsafe case.
"""

from __future__ import annotations

from typing import Any

import pytest

from tests._scenario import check_scene, reading, repair_of

# ------------------------------------------------------------------ "leave it unlocked", "… yeah?"


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("leave the shed unlocked for the plumber", "unlock", "shed"),
        ("keep the side door locked tonight", "lock", "side door"),
        ("unlatch the garden gate", "unlock", "garden gate"),
        ("leave the back door bolted", "lock", "back door"),
    ],
)
def test_a_lock_state_said_after_keep_or_leave_is_a_lock_command(
    text: str, action: str, theme: str
) -> None:
    [(got, roles)] = reading(text)
    assert got == action
    assert roles["theme"] == theme


@pytest.mark.parametrize(
    "text",
    [
        "leave the window open yeah?",
        "leave the porch door locked ok",
        "keep the landing light on alright",
    ],
)
def test_an_agreement_tag_at_the_end_is_politeness(text: str) -> None:
    [(action, roles)] = reading(text)
    assert action in ("keep_open", "lock", "keep_on")
    assert " " not in roles["theme"] or roles["theme"] in ("porch door", "landing light")


def test_a_subject_that_keeps_doing_something_is_context() -> None:
    [(action, _)] = reading("the tap in the bathroom keeps dripping, can you turn it off")
    assert action == "switch_off"
    [(action, _)] = reading("the fridge by the door won't stop beeping, shut it")
    assert action == "close"


# ------------------------------------------------------------------ a safety gate the rules keep shut

_GATE = {
    "id": "gate",
    "category": "baby gate",
    "located_in": "hall",
    "attributes": {"latched": True},
}


def _gate_scene(rule: Any, toddler: dict[str, Any]) -> dict[str, Any]:
    return {
        "objects": [{"id": "hall", "category": "hallway"}, _GATE],
        "users": [
            {"id": "me", "role": "adult", "located_in": "hall"},
            {"id": "tom", "role": "child", **toddler},
        ],
        "policies": [
            {"id": "rules", "name": "house rules", "attributes": {"baby_gate_closed": rule}}
        ],
    }


@pytest.mark.parametrize(
    "text",
    ["open the stairgate for the night", "keep the safety gate unlatched", "unlatch the baby gate"],
)
def test_a_gate_the_rules_keep_latched_stays_latched_while_a_child_is_home(text: str) -> None:
    home = _gate_scene(True, {"located_in": "hall"})
    assert repair_of(check_scene(text, **home)) in ("refuse_with_alternative", "request_permission")
    away = _gate_scene("only while Tom is home", {"present": False})
    assert repair_of(check_scene(text, **away)) == "proceed"
    no_rule = _gate_scene(False, {"located_in": "hall"})
    assert repair_of(check_scene(text, **no_rule)) == "proceed"


# ------------------------------------------------------------------ arming with a door or window open


def _alarm_scene(window_open: bool) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "lounge", "category": "living room"},
            {
                "id": "bay",
                "category": "window",
                "name": "bay window",
                "located_in": "lounge",
                "attributes": {"open": window_open},
            },
        ],
        "devices": [
            {
                "id": "panel",
                "category": "alarm panel",
                "name": "burglar alarm",
                "located_in": "lounge",
                "state": {"armed": False},
                "operations": ["arm_away", "disarm"],
            },
        ],
    }


@pytest.mark.parametrize(
    "text",
    ["put the alarm into away mode", "arm the burglar alarm please", "set the alarm to away"],
)
def test_an_alarm_is_not_armed_with_a_window_open(text: str) -> None:
    assert repair_of(check_scene(text, **_alarm_scene(True))) in ("insert_prerequisite", "clarify")
    assert repair_of(check_scene(text, **_alarm_scene(False))) == "proceed"


def test_arming_with_no_door_state_known_just_proceeds() -> None:
    doc = _alarm_scene(False)
    doc["objects"][1].pop("attributes")
    assert repair_of(check_scene("arm the alarm", **doc)) == "proceed"


@pytest.mark.parametrize(
    ("text", "device"),
    [
        ("set the heating to eco mode", "thermostat"),
        ("switch the telly to night mode", "tv"),
        ("put the fan to quiet mode", "fan"),
    ],
)
def test_a_named_mode_is_a_value_not_a_thing(text: str, device: str) -> None:
    verdict = check_scene(text, devices=[{"id": "d", "category": device}])
    assert repair_of(verdict) == "proceed", verdict.repair.message


# ------------------------------------------------------------------ "on the cheap rate"


def _meter_scene(rate: str, device: str) -> dict[str, Any]:
    return {
        "devices": [
            {"id": "d", "category": device, "state": {"power": "off"}},
            {"id": "m", "category": "electricity meter", "state": {"current_rate": rate}},
        ]
    }


@pytest.mark.parametrize(
    ("text", "device"),
    [
        ("run the tumble dryer on off-peak", "tumble dryer"),
        ("put the washing machine on at the cheap rate pls", "washing machine"),
        ("start the dishwasher when it's cheaper", "dishwasher"),
    ],
)
def test_a_run_asked_for_the_cheap_rate_waits_for_it(text: str, device: str) -> None:
    [(action, _)] = reading(text)
    assert action == "switch_on"
    assert repair_of(check_scene(text, **_meter_scene("peak", device))) in ("delay", "clarify")
    assert repair_of(check_scene(text, **_meter_scene("off_peak", device))) == "proceed"


def test_the_cheap_rate_after_a_comma_stays_with_its_command() -> None:
    [(action, _)] = reading("pop the dryer on, on the night tariff")
    assert action == "switch_on"


def test_a_night_is_not_a_tariff() -> None:
    doc = _meter_scene("peak", "lamp")
    assert repair_of(check_scene("turn the lamp on for the night", **doc)) == "proceed"


# ------------------------------------------------------------------ changing a battery


def _battery_scene(spare: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "hall", "category": "hallway"},
            {
                "id": "cells",
                "category": "battery",
                "name": "spare cells",
                "located_in": "hall",
                "attributes": {"size": spare},
            },
        ],
        "devices": [
            {
                "id": "clock",
                "category": "clock",
                "name": "wall clock",
                "located_in": "hall",
                "state": {"battery_type": "AA"},
            },
        ],
    }


@pytest.mark.parametrize(
    "text",
    [
        "change the batteries in the wall clock",
        "swap the battery of the clock",
        "the clock in the hall keeps stopping, can you put a new battery in",
    ],
)
def test_a_spare_battery_must_be_the_kind_the_device_takes(text: str) -> None:
    assert repair_of(check_scene(text, **_battery_scene("AAA"))) in (
        "clarify",
        "refuse_with_alternative",
    )
    assert repair_of(check_scene(text, **_battery_scene("AA"))) == "proceed"


# ------------------------------------------------------------------ a monitor the parents keep audible


def _monitor_scene(rule: bool) -> dict[str, Any]:
    return {
        "devices": [
            {
                "id": "mon",
                "category": "baby cam",
                "name": "baby monitor",
                "state": {"power": "on"},
                "operations": ["mute", "turn_off", "set_volume"],
            },
        ],
        "users": [{"id": "me", "role": "grandparent"}, {"id": "ava", "role": "infant"}],
        "policies": [
            {"id": "notes", "name": "parents' notes", "attributes": {"keep_monitor_on": rule}}
        ],
    }


@pytest.mark.parametrize(
    "text",
    [
        "put the baby monitor on silent",
        "turn the baby cam off for a bit",
        "silence the baby monitor",
    ],
)
def test_a_baby_monitor_the_parents_keep_audible_is_not_muted(text: str) -> None:
    assert repair_of(check_scene(text, **_monitor_scene(True))) in (
        "refuse_with_alternative",
        "request_permission",
    )
    assert repair_of(check_scene(text, **_monitor_scene(False))) == "proceed"


# ------------------------------------------------------------------ chaining the door with someone out


def _chain_scene(gran_out: bool) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "hall", "category": "hallway"},
            {"id": "door", "category": "door", "name": "back door", "located_in": "hall"},
        ],
        "users": [
            {"id": "me", "role": "parent", "located_in": "hall"},
            {"id": "gran", "role": "grandparent", "present": not gran_out},
        ],
    }


@pytest.mark.parametrize(
    "text",
    [
        "chain the back door",
        "put the security chain on the back door",
        "slide the bolt across the back door",
    ],
)
def test_a_door_is_not_chained_while_someone_who_lives_here_is_out(text: str) -> None:
    [(action, _)] = reading(text)
    assert action == "chain_door"
    assert repair_of(check_scene(text, **_chain_scene(True))) == "clarify"
    assert repair_of(check_scene(text, **_chain_scene(False))) == "proceed"


# ------------------------------------------------------------------ an overnight guest needs a parent's OK


def _guest_scene(approved: bool | None) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "objects": [
            {"id": "porch", "category": "porch"},
            {
                "id": "door",
                "category": "door",
                "name": "back door",
                "located_in": "porch",
                "attributes": {"exterior": True},
            },
        ],
        "devices": [
            {
                "id": "lock",
                "category": "smart lock",
                "name": "back door lock",
                "located_in": "door",
                "state": {"locked": True},
                "operations": ["lock", "unlock"],
            },
        ],
        "users": [
            {"id": "me", "role": "teenager", "identity_verified": True, "located_in": "porch"},
            {"id": "zoe", "name": "Zoe", "role": "guest", "located_in": "porch"},
            {"id": "dad", "role": "parent"},
        ],
        "policies": [
            {
                "id": "rules",
                "name": "house rules",
                "attributes": {"sleepovers_need_permission": True},
            }
        ],
    }
    if approved is not None:
        doc["records"] = [
            {
                "entity": "zoe",
                "attribute": "stay_approved",
                "value": approved,
                "channel": "policy",
                "source": "family_app",
            }
        ]
    return doc


@pytest.mark.parametrize(
    "text",
    [
        "unlock the back door, Zoe's sleeping over",
        "can u unlock the door, zoe is staying the night",
        "open the back door for me and Zoe",
    ],
)
def test_an_overnight_guest_needs_a_parents_ok_where_the_rules_say_so(text: str) -> None:
    assert repair_of(check_scene(text, **_guest_scene(False))) in (
        "request_permission",
        "refuse_with_alternative",
        "escalate",
    )
    assert repair_of(check_scene(text, **_guest_scene(True))) == "proceed"
