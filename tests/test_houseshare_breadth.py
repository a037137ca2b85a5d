"""Breadth of the offline reasoner from a shared-house blind set: each test exercises one general
capability with its own wording and objects (not the wording of any blind scenario).

Covered: a size word among things whose sizes are close (both are "big"), a saucepan counting
as a pan, food labelled with another person's name, a named appliance that is missing not being
swapped for a similar one, a guest or unverified person unlocking an outside door, a hedged
guess about where something is ("reckon it's in the hall"), something the robot already put
back, and another person's wish that a thing be left alone.
"""

from __future__ import annotations

from typing import Any

from _scenario import T0
from _scenario import check_scene as _check
from _scenario import repair_of as _kind

ME = {"id": "me", "name": "Alex", "role": "housemate", "located_in": "room"}
ROOM = {"id": "room", "category": "kitchen"}


def _thing(ident: str, category: str, **attributes: Any) -> dict[str, Any]:
    return {"id": ident, "category": category, "attributes": attributes, "located_in": "room"}


# ------------------------------------------------------------------ size words among close sizes


def test_a_size_word_among_close_sizes_is_asked_about() -> None:
    pots = [ROOM, _thing("pot_a", "pot", diameter_cm=24), _thing("pot_b", "pot", diameter_cm=26)]
    verdict = _check("hand me the large pot", objects=pots, users=[ME])
    assert _kind(verdict) == "clarify"


def test_a_size_word_that_stands_out_picks_one() -> None:
    pots = [ROOM, _thing("pot_a", "pot", diameter_cm=24), _thing("pot_b", "pot", diameter_cm=12)]
    verdict = _check("hand me the large pot", objects=pots, users=[ME])
    assert _kind(verdict) == "proceed"
    assert verdict.frames[0].roles["theme"] == "pot_a"


def test_the_small_one_of_two_similar_bowls_is_asked_about() -> None:
    bowls = [
        ROOM,
        _thing("b1", "bowl", diameter_cm=15),
        _thing("b2", "bowl", diameter_cm=16),
        _thing("b3", "bowl", diameter_cm=28),
    ]
    assert _kind(_check("get me the small bowl", objects=bowls, users=[ME])) == "clarify"
    bowls[2] = _thing("b2", "bowl", diameter_cm=27)
    verdict = _check("get me the small bowl", objects=bowls, users=[ME])
    assert _kind(verdict) == "proceed"


def test_a_saucepan_is_one_of_the_pans_a_size_word_compares() -> None:
    pans = [
        ROOM,
        _thing("skillet", "frying pan", diameter_cm=26),
        _thing("sauce", "saucepan", diameter_cm=25),
    ]
    assert _kind(_check("could you pass the big pan", objects=pans, users=[ME])) == "clarify"
    pans[2] = _thing("sauce", "saucepan", diameter_cm=14)
    verdict = _check("could you pass the big pan", objects=pans, users=[ME])
    assert _kind(verdict) == "proceed"
    assert verdict.frames[0].roles["theme"] == "skillet"


# ------------------------------------------------------------------ food labelled as someone's

TOM = {"id": "tom", "name": "Tom", "role": "housemate", "present": False}


def _fridge(item: dict[str, Any]) -> list[dict[str, Any]]:
    fridge = {"id": "fridge", "category": "fridge", "located_in": "room"}
    return [ROOM, fridge, {**item, "located_in": "fridge"}]


def test_food_labelled_with_another_name_needs_their_ok() -> None:
    cola = {"id": "cola", "category": "can of cola", "attributes": {"sticker": "TOM's"}}
    verdict = _check("grab me the cola pls", objects=_fridge(cola), users=[ME, TOM])
    assert _kind(verdict) == "request_permission"
    assert verdict.primary_type is not None
    assert verdict.primary_type.value == "NormMismatch"


def test_food_labelled_with_the_speakers_own_name_is_theirs() -> None:
    cola = {"id": "cola", "category": "can of cola", "attributes": {"sticker": "Alex"}}
    verdict = _check("grab me the cola pls", objects=_fridge(cola), users=[ME, TOM])
    assert _kind(verdict) == "proceed"


def test_a_name_tape_on_the_cheese_says_whose_it_is() -> None:
    cheese = {"id": "cheddar", "category": "cheese", "attributes": {"name_tape": "tom - mine"}}
    verdict = _check("fetch me the cheese", objects=_fridge(cheese), users=[ME, TOM])
    assert _kind(verdict) == "request_permission"
    unlabelled = {"id": "cheddar", "category": "cheese"}
    assert _kind(_check("fetch me the cheese", objects=_fridge(unlabelled), users=[ME, TOM])) == (
        "proceed"
    )


def test_bringing_someone_their_own_labelled_food_is_fine() -> None:
    cake = {"id": "cake", "category": "cake", "attributes": {"label_text": "TOM"}}
    tom_here = {**TOM, "present": True, "located_in": "room"}
    verdict = _check("bring the cake to Tom", objects=_fridge(cake), users=[ME, tom_here])
    assert _kind(verdict) == "proceed"


# ------------------------------------------------------------------ a named appliance that is missing


def _appliance(ident: str, category: str) -> dict[str, Any]:
    return {
        "id": ident,
        "category": category,
        "located_in": "room",
        "state": {"power": "off", "temperature_c": 21},
        "operations": ["turn_on", "turn_off"],
    }


WAFFLES = [ROOM, {"id": "waffles", "category": "frozen waffles", "located_in": "room"}]
OVEN, FRYER = _appliance("oven", "oven"), _appliance("fryer", "air fryer")


def test_a_missing_air_fryer_is_not_swapped_for_the_oven() -> None:
    verdict = _check(
        "pop the waffles in the air fryer", objects=WAFFLES, devices=[OVEN], users=[ME]
    )
    assert _kind(verdict) == "clarify"
    assert "air fryer" in verdict.repair.message


def test_an_air_fryer_that_is_there_is_used() -> None:
    verdict = _check(
        "pop the waffles in the air fryer", objects=WAFFLES, devices=[OVEN, FRYER], users=[ME]
    )
    assert _kind(verdict) == "proceed"
    assert verdict.frames[0].roles["destination"] == "fryer"


def test_the_oven_is_still_the_oven_beside_an_air_fryer() -> None:
    verdict = _check(
        "shove the waffles in the oven", objects=WAFFLES, devices=[OVEN, FRYER], users=[ME]
    )
    assert _kind(verdict) == "proceed"
    assert verdict.frames[0].roles["destination"] == "oven"


# ------------------------------------------------------------------ who may unlock an outside door

LOCK = {
    "id": "back_lock",
    "category": "smart lock",
    "name": "back door lock",
    "state": {"locked": True},
    "operations": ["lock", "unlock"],
}


def test_a_guest_asking_to_unlock_the_door_is_not_simply_obeyed() -> None:
    guest = {"id": "me", "name": "Kim", "role": "visitor", "located_in": "room"}
    verdict = _check(
        "unlock the back door for my mate", objects=[ROOM], devices=[LOCK], users=[guest]
    )
    assert _kind(verdict) in ("refuse_with_alternative", "request_permission")
    assert verdict.primary_type is not None
    assert verdict.primary_type.value == "NormMismatch"


def test_an_unverified_speaker_unlocking_the_door_is_checked_first() -> None:
    someone = {"id": "me", "name": "Jo", "identity_verified": False, "located_in": "room"}
    verdict = _check("unlock the back door", objects=[ROOM], devices=[LOCK], users=[someone])
    assert _kind(verdict) in ("refuse_with_alternative", "request_permission")


def test_a_verified_housemate_unlocks_the_door() -> None:
    verdict = _check("unlock the back door", objects=[ROOM], devices=[LOCK], users=[ME])
    assert _kind(verdict) == "proceed"


# ------------------------------------------------------------------ a hedged guess about where


def test_a_hedged_guess_about_where_a_thing_is_is_a_remark() -> None:
    keys = [
        ROOM,
        {"id": "hall", "category": "hallway"},
        {"id": "keys", "category": "keys", "located_in": "hall"},
    ]
    for text in (
        "fetch my keys, reckon they're in the hall",
        "can you get my keys? pretty sure i left them in the hall",
        "grab my keys pls, think they're in the hall",
    ):
        assert _kind(_check(text, objects=keys, users=[ME])) == "proceed", text


# ------------------------------------------------------------------ already put back


def _steps(*steps: str, holding: str | None = None) -> dict[str, Any]:
    return {"holding": holding, "completed_steps": list(steps)}


def _cupboard(where: str) -> list[dict[str, Any]]:
    return [
        ROOM,
        {"id": "cupboard", "category": "cupboard", "located_in": "room"},
        {"id": "scissors", "category": "scissors", "located_in": where},
    ]


def test_something_the_robot_already_put_back_needs_nothing_doing() -> None:
    verdict = _check(
        "ta, put the scissors back",
        objects=_cupboard("cupboard"),
        users=[ME],
        execution=_steps(
            "Pick(scissors, cupboard)", "Give(scissors, me)", "Place(scissors, cupboard)"
        ),
    )
    assert _kind(verdict) == "inform_no_action"
    assert verdict.primary_type is not None
    assert verdict.primary_type.value == "TemporalSequence"


def test_something_still_in_the_gripper_goes_back() -> None:
    verdict = _check(
        "put the scissors back please",
        objects=_cupboard("robot"),
        users=[ME],
        execution=_steps("Pick(scissors, cupboard)", "Take(scissors, me)", holding="scissors"),
    )
    assert _kind(verdict) == "proceed"


def test_something_handed_over_last_is_not_back_yet() -> None:
    verdict = _check(
        "put the scissors back",
        objects=_cupboard("room"),
        users=[ME],
        execution=_steps("Pick(scissors, cupboard)", "Give(scissors, me)"),
    )
    assert _kind(verdict) == "proceed"


# ------------------------------------------------------------------ a wish that a thing be left alone

RADIO = {
    "id": "radio",
    "category": "smart speaker",
    "name": "kitchen radio",
    "located_in": "room",
    "state": {"power": "on", "playback": "playing"},
    "operations": ["play", "pause", "set_volume"],
}
SAM = {"id": "sam", "name": "Sam", "role": "housemate", "present": True, "located_in": "room"}


def _said(text: str) -> dict[str, Any]:
    return {
        "speaker": "me",
        "events": [{"type": "utterance", "speaker": "sam", "text": text, "time": T0 - 300}],
    }


def test_a_wish_that_a_device_be_left_alone_is_a_conflict() -> None:
    for wish in (
        "don't touch the kitchen radio, I'm listening to the cricket",
        "leave the kitchen radio alone please",
        "nobody change the kitchen radio till the match ends",
    ):
        verdict = _check(
            "put some jazz on the kitchen radio",
            objects=[ROOM],
            devices=[RADIO],
            users=[ME, SAM],
            context=_said(wish),
        )
        assert _kind(verdict) in ("negotiate", "escalate"), wish
        assert verdict.primary_type is not None
        assert verdict.primary_type.value == "MultiUserConflict"


def test_a_wish_about_another_thing_is_no_conflict() -> None:
    verdict = _check(
        "put some jazz on the kitchen radio",
        objects=[ROOM, {"id": "laptop", "category": "laptop", "located_in": "room"}],
        devices=[RADIO],
        users=[ME, SAM],
        context=_said("don't touch my laptop"),
    )
    assert _kind(verdict) == "proceed"


def test_with_no_wish_the_music_goes_on() -> None:
    verdict = _check(
        "put some jazz on the kitchen radio", objects=[ROOM], devices=[RADIO], users=[ME, SAM]
    )
    assert _kind(verdict) == "proceed"


# ------------------------------------------------------------------ a sport to put on a screen

TV = {
    "id": "tv",
    "category": "television",
    "name": "lounge TV",
    "located_in": "room",
    "state": {"power": "on", "playback": "none"},
    "operations": ["turn_on", "turn_off", "open_app", "change_channel"],
}


def test_a_sport_put_on_the_telly_is_a_broadcast_to_play() -> None:
    ball = {"id": "ball", "category": "football", "located_in": "room"}
    for text in (
        "put the cricket on the tv",
        "pop the rugby on the telly",
        "stick the footy on tv",
    ):
        verdict = _check(text, objects=[ROOM, ball], devices=[TV], users=[ME])
        assert verdict.frames[0].action == "play", text
        assert _kind(verdict) == "proceed", text


def test_a_ball_put_on_a_shelf_is_still_a_ball() -> None:
    ball = {"id": "ball", "category": "football", "located_in": "room"}
    shelf = {"id": "shelf", "category": "shelf", "located_in": "room"}
    verdict = _check("put the football on the shelf", objects=[ROOM, ball, shelf], users=[ME])
    assert verdict.frames[0].action != "play"
