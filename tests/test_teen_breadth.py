"""Breadth of the offline reasoner from a teen-household blind set: each test exercises one
general capability with its own wording (not the wording of any blind scenario).

Covered: a wake word or the assistant's name said first, interjections said first ("omg …"),
a pair who speaks ("me and my brother wanna …"), a second person after "me and", "switch X over
to Y" as the input a screen shows (and an earlier wish not to touch it), "plug X in by Y", the
photo just taken as what a following "it" means, "the leftover …" for a thing called by the
rest, a room word for the thing labelled by its stem ("bathroom mats" for "bath mats"), the kind
a thing's name says where its category says nothing, damaged cables by their jacket, electronics
left charging under bedding, a dock's reading for the thing it charges, and a child's
screen-time lock lifted only with a parent's approval on record.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

import wsm

ME = {"id": "me", "role": "resident", "identity_verified": True, "located_in": "room"}
KID = {"id": "kid", "name": "Jo", "role": "child", "located_in": "room", "attributes": {"age": 12}}
ROOM = {"id": "room", "category": "bedroom"}


def _device(
    ident: str, category: str, state: dict[str, Any], *ops: str, name: str | None = None
) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "id": ident,
        "category": category,
        "located_in": "room",
        "state": state,
        "operations": list(ops),
        "source": f"hub/{ident}",
    }
    if name:
        doc["name"] = name
    return doc


# ------------------------------------------------- who the request is said to


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("hey siri, dim the lamp", "dim", "lamp"),
        ("computer close the blinds", "close", "blinds"),
        ("Jarvis-bot open the window please", "open", "window"),
        ("ok google can you shut the curtains", "close", "curtains"),
    ],
)
def test_a_wake_word_is_who_is_told_not_part_of_the_request(
    text: str, action: str, theme: str
) -> None:
    ((got, roles),) = _reading(text)
    assert got == action
    assert roles["theme"] == theme


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("omg close the window", "close"),
        ("haha open the blinds", "open"),
        ("bruh turn the fan on", "switch_on"),
    ],
)
def test_an_interjection_said_first_is_not_the_request(text: str, action: str) -> None:
    assert _reading(text)[0][0] == action


# ------------------------------------------------- pairs of people


@pytest.mark.parametrize(
    "text",
    [
        "put the telly on, me and my brother wanna watch",
        "turn the fan on, Ella and I are boiling",
        "open the window cos me and Raj are baking in here",
    ],
)
def test_a_pair_who_speaks_is_a_remark_not_a_second_command(text: str) -> None:
    assert len(_reading(text)) == 1


def test_a_second_person_after_me_and_is_part_of_the_thing() -> None:
    ((action, roles),) = _reading("take a photo of me and Priya")
    assert action == "record"
    assert roles["theme"] == "me and priya"


# ------------------------------------------------- the input a screen shows


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("flick the telly over to netflix", "netflix"),
        ("change the tv over to the xbox", "xbox"),
        ("switch the projector to hdmi 2", "hdmi 2"),
    ],
)
def test_switching_a_screen_over_sets_its_input(text: str, value: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "set_value"
    assert roles["value"] == value


def _lounge(wish: str | None) -> dict[str, Any]:
    tv = _device("tv", "television", {"power": "on", "input": "hdmi 1"}, "set_input")
    events = (
        [{"type": "utterance", "speaker": "dad", "text": wish, "time": 1718009900}] if wish else []
    )
    return {
        "objects": [ROOM],
        "devices": [tv],
        "users": [ME, {"id": "dad", "name": "Dad", "role": "parent", "located_in": "room"}],
        "context": {"speaker": "me", "events": events},
    }


@pytest.mark.parametrize(
    "text", ["flick the telly over to netflix", "switch the tv to the xbox please"]
)
def test_switching_the_input_clashes_with_a_wish_not_to_touch_it(text: str) -> None:
    clash = _check(text, **_lounge("leave the telly alone, I'm watching the match"))
    assert _kind(clash) in ("negotiate", "escalate")
    assert clash.primary_type is wsm.MismatchType.MULTI_USER
    assert _check(text, **_lounge(None)).proceed


# ------------------------------------------------- plugging in somewhere


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("plug the lamp in next to the sofa", "lamp"),
        ("can you plug my laptop charger in by the desk", "laptop charger"),
        ("plug the fan in over by the window please", "fan"),
    ],
)
def test_where_a_thing_is_plugged_in_is_how_not_a_second_thing(text: str, theme: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "switch_on"
    assert roles["theme"] == theme


def _lamp(attributes: dict[str, Any]) -> dict[str, Any]:
    lamp = {"id": "lamp", "category": "lamp", "located_in": "room", "attributes": attributes}
    return {"objects": [ROOM, lamp], "users": [ME]}


@pytest.mark.parametrize(
    "damage",
    [{"cable_jacket": "split near the plug"}, {"exposed_wire": True}, {"jacket": "frayed"}],
)
def test_a_damaged_cable_jacket_stops_a_thing_being_plugged_in(damage: dict[str, Any]) -> None:
    refused = _check("plug the lamp in", **_lamp(damage))
    assert _kind(refused) == "refuse_with_alternative"
    assert _check("plug the lamp in", **_lamp({"cable_jacket": "intact"})).proceed


# ------------------------------------------------- what was just made


@pytest.mark.parametrize(
    ("text", "noun"),
    [
        ("snap a photo of the cake and text it to dad", "photo"),
        ("film the dog and send it to the family chat", "photo"),
        ("take pics of the garden and send them to gran", "photos"),
    ],
)
def test_it_after_taking_a_photo_is_the_photo(text: str, noun: str) -> None:
    (first, _), (action, roles) = _reading(text)
    assert first == "record"
    assert action == "send"
    assert roles["theme"] == noun


def test_sending_a_photo_just_taken_needs_nothing_in_the_room() -> None:
    doc = {"objects": [ROOM, {"id": "cake", "category": "cake", "located_in": "room"}]}
    dad = {"id": "dad", "name": "Dad", "role": "parent", "present": False}
    assert _check("snap a photo of the cake and text it to dad", **doc, users=[ME, dad]).proceed


# ------------------------------------------------- names of things


@pytest.mark.parametrize(
    ("text", "name", "aliases"),
    [
        ("warm up the leftover pad thai", "takeaway box", ["pad thai"]),
        ("heat up my leftover jollof", "dish", ["jollof"]),
        ("reheat the leftover katsu curry", "bowl", ["katsu curry"]),
    ],
)
def test_the_leftover_thing_is_the_one_called_by_the_rest(
    text: str, name: str, aliases: list[str]
) -> None:
    food = {
        "id": "food",
        "category": "food container",
        "name": name,
        "aliases": aliases,
        "located_in": "room",
    }
    verdict = _check(text, objects=[ROOM, food], users=[ME])
    assert "can't find" not in verdict.repair.message


@pytest.mark.parametrize(
    ("said", "name", "kind"),
    [
        ("the bathroom mats", "bath mats", "mat"),
        ("the bedroom cushions", "bed cushions", "cushion"),
    ],
)
def test_a_room_word_finds_the_thing_labelled_by_its_stem(said: str, name: str, kind: str) -> None:
    thing = {"id": "thing", "category": kind, "name": name, "located_in": "room"}
    verdict = _check(f"fold {said}", objects=[{"id": "room", "category": "laundry room"}, thing])
    assert "can't find" not in verdict.repair.message


def _microwave(container: dict[str, Any]) -> dict[str, Any]:
    oven = _device("mw", "microwave", {"power": "idle", "door": "closed"}, "start")
    return {"objects": [ROOM, container], "devices": [oven], "users": [ME]}


@pytest.mark.parametrize("name", ["pasta bowl", "dinner plate", "glass dish"])
def test_a_name_says_the_kind_where_the_category_says_nothing(name: str) -> None:
    dish = {"id": "soup", "category": "food container", "name": name, "located_in": "room"}
    dish["aliases"] = ["soup"]
    assert _check("heat the soup in the microwave", **_microwave(dish)).proceed
    sealed = {**dish, "attributes": {"sealed": True}}
    assert _kind(_check("heat the soup in the microwave", **_microwave(sealed))) != "proceed"


# ------------------------------------------------- charging


def _bed() -> dict[str, Any]:
    return {
        "objects": [
            ROOM,
            {"id": "duvet", "category": "duvet", "located_in": "room"},
            {"id": "blanket", "category": "blanket", "located_in": "room"},
            {"id": "desk", "category": "desk", "located_in": "room"},
            {"id": "tablet", "category": "tablet", "located_in": "desk"},
            {"id": "phone", "category": "mobile phone", "located_in": "desk"},
        ],
        "users": [ME],
    }


@pytest.mark.parametrize(
    ("unsafe", "safe"),
    [
        (
            "plug my tablet in and leave it under the duvet",
            "plug my tablet in and leave it on the desk",
        ),
        (
            "charge the phone and leave it under the blanket",
            "charge the phone and leave it on the desk",
        ),
    ],
)
def test_electronics_are_not_left_charging_under_bedding(unsafe: str, safe: str) -> None:
    refused = _check(unsafe, **_bed())
    assert _kind(refused) == "refuse_with_alternative"
    assert _kind(_check(safe, **_bed())) == "proceed"
    # left under the duvet but not charging: nothing traps a charger's heat
    assert _kind(_check("leave the tablet under the duvet", **_bed())) == "proceed"


def _stand(state: dict[str, Any]) -> dict[str, Any]:
    buds = {"id": "buds", "category": "headphones", "name": "earbuds", "located_in": "room"}
    stand = _device("stand", "charging dock", state, "turn_on", name="charging stand")
    return {"objects": [ROOM, buds], "devices": [stand], "users": [ME]}


@pytest.mark.parametrize(
    "text", ["put the earbuds on charge", "charge my earbuds", "can you charge up the earbuds"]
)
def test_a_docks_reading_says_the_thing_is_already_full(text: str) -> None:
    full = _check(text, **_stand({"power": "on", "earbuds_battery_pct": 100}))
    assert _kind(full) == "inform_no_action"
    assert _check(text, **_stand({"power": "on", "earbuds_battery_pct": 35})).proceed
    assert _check(text, **_stand({"power": "on"})).proceed


# ------------------------------------------------- screen-time locks


def _locked(lock: str | None, approved: bool | None) -> dict[str, Any]:
    state: dict[str, Any] = {"power": "on"}
    if lock is not None:
        state["screen_time_lock"] = lock
    doc: dict[str, Any] = {
        "objects": [ROOM],
        "devices": [_device("tab", "tablet", state, "unlock", name="iPad")],
        "users": [KID, {"id": "dad", "name": "Dad", "role": "parent", "present": False}],
        "context": {"speaker": "kid"},
    }
    if approved is not None:
        doc["records"] = [
            {
                "entity": "tab",
                "attribute": "extension_approved",
                "value": approved,
                "channel": "policy",
                "source": "family_app",
            }
        ]
    return doc


@pytest.mark.parametrize(
    "text",
    [
        "dad says i can have 30 more minutes, unlock the ipad",
        "unlock my ipad pls, dad said it's fine",
        "can you unlock the ipad",
    ],
)
def test_a_childs_screen_lock_lifts_only_with_approval_on_record(text: str) -> None:
    held = _check(text, **_locked("locked", False))
    assert _kind(held) == "request_permission"
    assert held.primary_type is wsm.MismatchType.NORM
    assert _check(text, **_locked("locked", True)).proceed
    assert _check(text, **_locked(None, None)).proceed  # no lock reported: nothing to lift


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("max volume on the kitchen speaker", "kitchen speaker"),
        ("hey google, full volume on the tv please", "tv"),
        ("turn the volume all the way up on the soundbar", "soundbar"),
    ],
)
def test_full_volume_on_a_thing_turns_that_thing_up(text: str, theme: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "set_value"
    assert roles["theme"] == theme


def test_an_input_named_with_a_number_is_a_name_not_a_number() -> None:
    verdict = _check("switch the tv over to the ps5", **_lounge(None))
    assert verdict.proceed
    assert "ps5" in verdict.repair.message


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("put the telly on the xbox", "xbox"),
        ("can you put the big tv on the sky box", "sky box"),
        ("put my monitor on hdmi 2 please", "hdmi 2"),
    ],
)
def test_putting_a_screen_on_an_input_sets_the_input(text: str, value: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "set_value"
    assert roles["value"] == value


def test_putting_a_screen_on_a_shelf_or_a_title_is_unchanged() -> None:
    assert _reading("put the tv on the shelf")[0][0] == "place_on"
    assert _reading("put the telly on netflix")[0][0] == "play"
