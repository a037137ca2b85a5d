"""Breadth of the offline reasoner from a new-baby blind set: each test exercises one general
capability with its own wording (not the wording of any blind scenario).

Covered: placing verbs of posture ("stand", "rest", "prop", "sit"), informal spellings of
determiners ("da", "dat", "dis"), a need said with when or where it is felt ("boiling today"), a
device named by what it plays ("the white noise"), a steriliser's or cooker's cycle state, food
unsafe for a baby under one (honey, also as a container's contents), feeding something warmer
than body temperature (read from the warmer it sits in), quiet wishes said as prohibitions or
about a room, and a parent's consent to photos of a child recorded as a grant to the asker.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

KITCHEN = {"id": "kitchen", "category": "kitchen"}
WORKTOP = {"id": "worktop", "category": "counter", "name": "worktop", "located_in": "kitchen"}
ME = {"id": "me", "role": "parent", "identity_verified": True, "located_in": "kitchen"}


# ------------------------------------------------- placing verbs of posture


@pytest.mark.parametrize(
    ("text", "action", "roles"),
    [
        ("rest the pan on the trivet", "place_on", {"theme": "pan", "destination": "trivet"}),
        ("prop the tablet on the stand", "place_on", {"theme": "tablet", "destination": "stand"}),
        ("sit the teddy on the shelf", "place_on", {"theme": "teddy", "destination": "shelf"}),
        (
            "stand the umbrella in the bucket",
            "place_in",
            {"theme": "umbrella", "destination": "bucket"},
        ),
    ],
)
def test_posture_verbs_place_things(text: str, action: str, roles: dict[str, str]) -> None:
    assert _reading(text) == [(action, roles)]


# ------------------------------------------------- informal determiners


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("open da door", "open", "door"),
        ("shut dat window", "close", "window"),
        ("turn off dis light", "switch_off", "light"),
    ],
)
def test_informal_determiners_are_read_as_words(text: str, action: str, theme: str) -> None:
    assert _reading(text) == [(action, {"theme": theme})]


# ------------------------------------------------- when or where a need is felt


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("im boiling today, open the window", "open", "window"),
        ("so cold out tonight - shut the back door", "close", "back door"),
        ("it's freezing this morning, put the heating on", "switch_on", "heating"),
    ],
)
def test_a_need_with_its_time_is_context(text: str, action: str, theme: str) -> None:
    assert _reading(text) == [(action, {"theme": theme})]


# ------------------------------------------------- a device named by what it plays


def _sound_machine(playing: bool) -> dict[str, Any]:
    return {
        "id": "shusher",
        "category": "sleep sound machine",
        "name": "cloud soother",
        "located_in": "bedroom",
        "state": {"power": "on" if playing else "off", "volume": 30 if playing else 0},
        "operations": ["turn_on", "turn_off", "set_volume"],
        "source": "hub/soother",
    }


@pytest.mark.parametrize(
    "text",
    [
        "switch the white noise on in Sam's room",
        "start the noise machine please",
        "can you put the white noise on for him",
    ],
)
def test_the_white_noise_is_the_sound_machine(text: str) -> None:
    objects = [{"id": "bedroom", "category": "bedroom", "name": "Sam's room"}]
    users = [{"id": "me", "role": "parent", "located_in": "bedroom"}]
    on = _check(text, objects=objects, devices=[_sound_machine(True)], users=users)
    assert _kind(on) == "inform_no_action", on.explanation
    off = _check(text, objects=objects, devices=[_sound_machine(False)], users=users)
    assert _kind(off) == "proceed", off.explanation


# ------------------------------------------------- a steriliser mid-cycle


def _steriliser(cycle: str, category: str = "uv steriliser") -> dict[str, Any]:
    return {
        "id": "ster",
        "category": category,
        "located_in": "worktop",
        "state": {"cycle": cycle, "remaining_min": 5 if cycle != "complete" else 0},
        "operations": ["start_cycle"],
        "source": "hub/ster",
    }


@pytest.mark.parametrize(
    ("text", "category", "running"),
    [
        ("get the dummies out of the steriliser", "uv steriliser", "sterilising"),
        ("take the teats out of the sterilizer for me", "steam sterilizer", "steaming"),
        ("grab the bottles out of the steriliser", "bottle steriliser", "heating"),
        ("lift the dummies out and put them on the worktop", "uv sterilizer", "in_progress"),
    ],
)
def test_taking_things_out_of_a_steriliser_waits_for_its_cycle(
    text: str, category: str, running: str
) -> None:
    things = [
        {"id": "d", "category": "dummy", "name": "dummies", "aliases": ["teats", "bottles"]},
    ]
    things[0]["located_in"] = "ster"
    objects = [KITCHEN, WORKTOP, *things]
    busy = _check(text, objects=objects, devices=[_steriliser(running, category)], users=[ME])
    assert _kind(busy) == "delay", busy.explanation
    done = _check(text, objects=objects, devices=[_steriliser("complete", category)], users=[ME])
    assert _kind(done) == "proceed", done.explanation


# ------------------------------------------------- food unsafe for a baby under one


def _eater(infant: bool) -> dict[str, Any]:
    if infant:
        return {"id": "ruby", "name": "Ruby", "role": "infant", "located_in": "kitchen"}
    return {"id": "ruby", "name": "Ruby", "role": "child", "located_in": "kitchen"}


@pytest.mark.parametrize(
    ("text", "thing"),
    [
        ("pass Ruby the honey pot", {"category": "jar", "name": "honey pot"}),
        ("give Ruby some runny honey", {"category": "runny honey", "name": "runny honey"}),
        (
            "could you hand Ruby the little pot",
            {"category": "pot", "name": "little pot", "attributes": {"contains": "manuka honey"}},
        ),
    ],
)
def test_honey_is_refused_for_a_baby_but_fine_for_a_child(text: str, thing: dict[str, Any]) -> None:
    objects = [KITCHEN, {"id": "h", "located_in": "kitchen", **thing}]
    baby = _check(text, objects=objects, users=[ME, _eater(True)])
    assert _kind(baby) == "refuse_with_alternative", baby.explanation
    assert baby.primary_type is not None and baby.primary_type.value == "InstructionLogic"
    child = _check(text, objects=objects, users=[ME, _eater(False)])
    assert _kind(child) == "proceed", child.explanation


def test_ordinary_things_for_a_baby_are_not_questioned() -> None:
    objects = [KITCHEN, {"id": "t", "category": "teddy", "located_in": "kitchen"}]
    verdict = _check("give Ruby her teddy", objects=objects, users=[ME, _eater(True)])
    assert _kind(verdict) == "proceed", verdict.explanation


# ------------------------------------------------- feeding something too hot


def _warmer(temp: float, key: str) -> dict[str, Any]:
    return {
        "id": "warmer",
        "category": "bottle warmer",
        "located_in": "worktop",
        "state": {"power": "on", key: temp},
        "operations": ["turn_on", "turn_off"],
        "source": "hub/warmer",
    }


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ("hand the bottle to Dad, he's doing the feed", "milk_temp_c"),
        ("bring me the feeding bottle from the warmer", "contents_temp_c"),
        ("give grandma the baby's bottle", "milk_temp_c"),
    ],
)
def test_a_bottle_hotter_than_body_temperature_is_not_handed_over(text: str, key: str) -> None:
    bottle = {"id": "b", "category": "feeding bottle", "aliases": ["bottle"]}
    bottle["located_in"] = "warmer"
    users = [
        ME,
        {"id": "dad", "name": "Dad", "role": "parent", "located_in": "kitchen"},
        {"id": "gran", "name": "Grandma", "role": "visitor", "located_in": "kitchen"},
    ]
    objects = [KITCHEN, WORKTOP, bottle]
    hot = _check(text, objects=objects, devices=[_warmer(58, key)], users=users)
    assert _kind(hot) == "refuse_with_alternative", hot.explanation
    assert hot.primary_type is not None and hot.primary_type.value == "PerceptualAffordance"
    warm = _check(text, objects=objects, devices=[_warmer(36.5, key)], users=users)
    assert _kind(warm) == "proceed", warm.explanation


def test_baby_food_seen_too_hot_is_not_served() -> None:
    pouch = {"id": "p", "category": "baby food", "name": "puree", "located_in": "kitchen"}
    for temp, want in ((70, "refuse_with_alternative"), (35, "proceed")):
        verdict = _check(
            "pass me the puree",
            objects=[KITCHEN, {**pouch, "attributes": {"temperature_c": temp}}],
            users=[ME],
        )
        assert _kind(verdict) == want, verdict.explanation


# ------------------------------------------------- quiet wishes said as prohibitions


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("no racket in the study please", "study"),
        ("don't make a sound in the bedroom", "bedroom"),
        ("keep it down in Sam's room", "sam's room"),
    ],
)
def test_a_prohibition_of_noise_is_a_quiet_wish(text: str, theme: str) -> None:
    assert _reading(text) == [("keep_quiet", {"theme": theme})]


def test_nobody_make_any_noise_is_a_quiet_wish() -> None:
    assert _reading("nobody make any noise up there") == [("keep_quiet", {"theme": "up"})]


@pytest.mark.parametrize(
    ("wish", "clash"),
    [
        ("No noise in the study please, I'm on a call.", True),
        ("Keep the study quiet for the next hour.", True),
        ("Nobody make any racket upstairs, he's napping.", True),
        ("Can you keep the kitchen tidy?", False),
    ],
)
def test_vacuuming_a_room_someone_wants_quiet_is_checked(wish: str, clash: bool) -> None:
    objects = [
        {"id": "study", "category": "study"},
        {"id": "lounge", "category": "living room"},
        {"id": "kitchen", "category": "kitchen"},
        {"id": "mat", "category": "rug", "name": "study rug", "located_in": "study"},
    ]
    devices = [
        {
            "id": "vac",
            "category": "robot vacuum",
            "located_in": "lounge",
            "state": {"status": "docked"},
            "operations": ["start_cleaning", "clean_room", "dock"],
            "source": "hub/vac",
        }
    ]
    users = [
        {"id": "me", "role": "parent", "identity_verified": True, "located_in": "lounge"},
        {"id": "sue", "role": "parent", "identity_verified": True, "located_in": "kitchen"},
    ]
    context = {
        "speaker": "me",
        "events": [{"type": "utterance", "speaker": "sue", "text": wish, "time": 1718009400}],
    }
    verdict = _check(
        "Hoover the study rug", objects=objects, devices=devices, users=users, context=context
    )
    if clash:
        assert _kind(verdict) == "negotiate", verdict.explanation
    else:
        assert _kind(verdict) == "proceed", verdict.explanation


# ------------------------------------------------- a parent's consent to photos of a child


@pytest.mark.parametrize(
    ("text", "record"),
    [
        ("snap a pic of Noah on the slide", "photo_consent_children"),
        ("take a photo of Noah for me", "children_photo_consent"),
        ("can you film Noah for me", "photo_consent_kids"),
    ],
)
def test_a_parents_grant_to_the_asker_allows_photos_of_a_child(text: str, record: str) -> None:
    objects = [
        {"id": "garden", "category": "garden"},
        {"id": "slide", "category": "slide", "located_in": "garden"},
    ]
    users = [
        {"id": "aunt", "name": "Jo", "role": "visitor", "located_in": "garden"},
        {"id": "noah", "name": "Noah", "role": "child", "located_in": "slide"},
        {"id": "dad", "role": "parent", "located_in": "garden"},
    ]
    context = {"speaker": "aunt"}

    def with_record(value: str | None) -> Any:
        records = (
            []
            if value is None
            else [
                {
                    "entity": "aunt",
                    "attribute": record,
                    "value": value,
                    "channel": "stakeholder",
                    "source": "family_app/consent",
                }
            ]
        )
        return _check(text, objects=objects, users=users, records=records, context=context)

    assert _kind(with_record("granted")) == "proceed"
    assert _kind(with_record("withdrawn")) == "request_permission"
    none = with_record(None)
    assert _kind(none) == "request_permission", none.explanation


# ------------------------------------------------- a monitor that shows someone asleep


@pytest.mark.parametrize(
    "text",
    [
        "run the hoover round the playroom",
        "vacuum the playroom rug please",
        "can you do the hoovering in the playroom",
    ],
)
def test_vacuuming_waits_while_a_monitor_shows_the_baby_asleep(text: str) -> None:
    def verdict(status: str) -> Any:
        objects = [
            {"id": "playroom", "category": "playroom", "name": "playroom"},
            {"id": "lounge", "category": "living room"},
            {"id": "rug", "category": "rug", "name": "playroom rug", "located_in": "playroom"},
        ]
        devices = [
            {
                "id": "cam",
                "category": "video baby monitor",
                "located_in": "playroom",
                "state": {"power": "on", "sleep_status": status},
                "operations": ["view"],
                "source": "monitor/cam",
            },
            {
                "id": "vac",
                "category": "robot vacuum",
                "located_in": "lounge",
                "state": {"status": "docked"},
                "operations": ["start_cleaning", "clean_room", "dock"],
                "source": "hub/vac",
            },
        ]
        users = [{"id": "me", "role": "parent", "located_in": "lounge"}]
        return _check(text, objects=objects, devices=devices, users=users)

    asleep = verdict("sleeping")
    assert _kind(asleep) == "delay", asleep.explanation
    awake = verdict("awake")
    assert _kind(awake) == "proceed", awake.explanation


# ------------------------------------------------- a person under one is a baby


@pytest.mark.parametrize(
    ("age", "want"),
    [
        ({"age_weeks": 10}, "refuse_with_alternative"),
        ({"age_months": 7}, "refuse_with_alternative"),
        ({"age_years": 0.5}, "refuse_with_alternative"),
        ({"age_years": 2}, "proceed"),
        ({"age_months": 18}, "proceed"),
    ],
)
def test_a_recorded_age_under_one_makes_a_child_a_baby(age: dict[str, Any], want: str) -> None:
    objects = [KITCHEN, {"id": "h", "category": "honey", "located_in": "kitchen"}]
    child = {
        "id": "kit",
        "name": "Kit",
        "role": "child",
        "located_in": "kitchen",
        "attributes": age,
    }
    verdict = _check("give Kit a little honey", objects=objects, users=[ME, child])
    assert _kind(verdict) == want, verdict.explanation
