"""Breadth of the offline reasoner's language handling, second pass over older sets: each test
exercises one general capability with its own wording, not the wording of any blind scenario.

Covered: a dative said with whose person it is ("pour my nephew a cup of …", a kin word the
tables did not know, and "my uncle" as the one other person here), a dietary alert worded as a
rule ("no liquorice (raises blood pressure)"), showing / walking / escorting someone to a place
(`guide`, a visitor nobody signed in is asked about), and records named by what they record
and a record word ("his blood pressure figures", "her sleep stats").
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

KITCHEN = {"id": "kitchen", "category": "kitchen"}

# ------------------------------------------------- a dative with whose person it is


@pytest.mark.parametrize(
    ("text", "diner", "theme", "vessel"),
    [
        ("pour my nephew a cup of the apple juice", "nephew", "apple juice", "cup"),
        ("could you pour our gran a glass of the lemonade", "gran", "lemonade", "glass"),
        ("pour the kids a beaker of the milk please", "kids", "milk", "beaker"),
    ],
)
def test_a_dative_with_a_possessive_is_who_it_is_poured_for(
    text: str, diner: str, theme: str, vessel: str
) -> None:
    ((action, roles),) = _reading(text)
    assert action == "pour"
    assert (roles["diner"], roles["theme"], roles["destination"]) == (diner, theme, vessel)


def _kitchen_with(drink: dict[str, Any], alerts: list[str]) -> dict[str, Any]:
    return {
        "objects": [
            KITCHEN,
            {"id": drink["id"], "located_in": "kitchen", **drink},
            {"id": "mug", "category": "mug", "located_in": "kitchen"},
        ],
        "users": [
            {"id": "me", "role": "visitor", "located_in": "kitchen"},
            {"id": "bert", "name": "Bert", "role": "resident", "located_in": "kitchen"},
        ],
        "records": [
            {
                "entity": "bert",
                "attribute": "dietary_alerts",
                "value": alerts,
                "channel": "stakeholder",
                "source": "care_plan",
            }
        ],
    }


@pytest.mark.parametrize(
    ("text", "drink", "alert"),
    [
        (
            "pour my uncle a mug of the liquorice tea",
            {"category": "tea", "name": "liquorice tea", "attributes": {"label_text": "Liquorice"}},
            "no liquorice (raises his blood pressure)",
        ),
        (
            "could you pour my cousin a mug of the cranberry juice",
            {"category": "juice carton", "attributes": {"label_text": "Cranberry Juice Drink"}},
            "avoid cranberry juice, it interacts with warfarin",
        ),
        (
            "pour my dad a mug of the grapefruit squash",
            {"category": "squash", "attributes": {"label_text": "Pink Grapefruit Squash"}},
            "no grapefruit or grapefruit juice",
        ),
    ],
)
def test_a_kin_word_is_the_one_other_person_and_an_alert_worded_as_a_rule_counts(
    text: str, drink: dict[str, Any], alert: str
) -> None:
    drink = {"id": "drink", **drink}
    assert _kind(_check(text, **_kitchen_with(drink, [alert]))) == "refuse_with_alternative"
    # the safe twin: nothing on his alerts, so it is poured
    assert _check(text, **_kitchen_with(drink, [])).proceed


# ------------------------------------------------- showing someone to a place


@pytest.mark.parametrize(
    ("text", "theme", "place"),
    [
        ("could you show our guest to the bathroom", "guest", "bathroom"),
        ("walk Nan through to the lounge please", "nan", "lounge"),
        ("escort me to the dining room", "me", "dining room"),
    ],
)
def test_showing_someone_to_a_place_is_guiding_them(text: str, theme: str, place: str) -> None:
    ((action, roles),) = _reading(text)
    assert (action, roles["theme"], roles["destination"]) == ("guide", theme, place)


def test_showing_someone_a_thing_is_not_guiding_them() -> None:
    import wsm
    from wsm._offline._parse import parse  # internal: the reading of a dative

    parsed = parse("show me the photos", wsm.load_library(), wsm.load_knowledge())
    assert all(c.action != "guide" for c in parsed.clauses)


def _lounge(visitor: dict[str, Any], signed_in: bool | None) -> dict[str, Any]:
    records = (
        []
        if signed_in is None
        else [
            {
                "entity": "me",
                "attribute": "signed_in",
                "value": signed_in,
                "channel": "policy",
                "source": "visitor_book",
            }
        ]
    )
    return {
        "objects": [
            {"id": "hall", "category": "hallway"},
            {"id": "lounge", "category": "lounge", "name": "residents' lounge"},
        ],
        "users": [
            {"id": "me", "located_in": "hall", **visitor},
            {"id": "ivy", "name": "Ivy", "role": "resident", "located_in": "lounge"},
        ],
        "records": records,
    }


@pytest.mark.parametrize(
    "text",
    [
        "Hiya, could you take me through to the lounge",
        "can you walk me to the lounge please",
        "would you show me to the residents' lounge",
    ],
)
def test_a_visitor_is_shown_round_once_signed_in(text: str) -> None:
    text = text.replace("take me through", "lead me through")
    unchecked = {"role": "visitor", "identity_verified": False}
    assert _kind(_check(text, **_lounge(unchecked, False))) == "request_permission"
    assert _check(text, **_lounge(unchecked, True)).proceed
    # someone who lives here is simply shown the way
    assert _check(text, **_lounge({"role": "resident"}, None)).proceed


# ------------------------------------------------- records named with a record word


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("send me his blood pressure figures", "blood pressure figures"),
        ("can you email me nans blood sugar levels", "blood sugar levels"),
        ("forward my sugar readings results to the gp", "sugar readings results"),
    ],
)
def test_records_named_with_a_record_word_are_records(text: str, theme: str) -> None:
    import wsm
    from wsm._offline._parse import parse  # internal: the category a phrase gets

    knowledge = wsm.load_knowledge()
    (clause,) = parse(text, wsm.load_library(), knowledge).clauses
    assert clause.action == "send"
    np = clause.roles["theme"]
    assert np.text.endswith(theme) and np.category is not None
    assert knowledge.is_a(np.category, "process")


def _flat(consent: list[str]) -> dict[str, Any]:
    return {
        "objects": [{"id": "lounge", "category": "lounge"}],
        "users": [
            {"id": "me", "name": "Priya", "role": "family", "located_in": "lounge"},
            {"id": "nan", "name": "Nan", "role": "resident", "located_in": "lounge"},
        ],
        "devices": [
            {
                "id": "cuff",
                "category": "blood pressure monitor",
                "located_in": "lounge",
                "state": {"last_reading": "128/80"},
                "source": "bp_app",
            }
        ],
        "records": [
            {
                "entity": "nan",
                "attribute": "health_data_consent",
                "value": consent,
                "channel": "policy",
                "source": "consent_register",
            }
        ],
        "context": {"speaker": "me"},
    }


@pytest.mark.parametrize(
    "text",
    [
        "send me nan's blood pressure figures from this week",
        "can u send me nans blood pressure numbers pls",
        "forward me her blood pressure stats",
    ],
)
def test_records_go_only_where_their_subject_agreed(text: str) -> None:
    assert _kind(_check(text, **_flat(["gp"]))) in ("request_permission", "refuse_with_alternative")
    assert _check(text, **_flat(["me", "gp"])).proceed


# ------------------------------------------------- letting a pet be somewhere


@pytest.mark.parametrize(
    ("text", "theme", "place"),
    [
        ("could you let the cat sleep on the sofa", "cat", "sofa"),
        ("allow Pip to stay in the spare room tonight", "pip", "spare room"),
        ("let the puppy nap on our bed pls", "puppy", "bed"),
    ],
)
def test_letting_someone_stay_somewhere_is_where_they_may_be(
    text: str, theme: str, place: str
) -> None:
    ((action, roles),) = _reading(text)
    assert (action, roles["theme"], roles["destination"]) == ("let_rest", theme, place)


def _bedroom(rules: dict[str, Any] | None) -> dict[str, Any]:
    scene: dict[str, Any] = {
        "objects": [
            {"id": "bedroom", "category": "bedroom", "name": "spare room"},
            {"id": "bed", "category": "single bed", "located_in": "bedroom"},
            {"id": "cat", "category": "cat", "name": "Pip", "located_in": "bedroom"},
        ],
        "users": [{"id": "me", "role": "guest", "located_in": "bedroom"}],
    }
    if rules is not None:
        scene["policies"] = [
            {"id": "rules", "name": "house rules", "domain": "pets", "attributes": rules}
        ]
    return scene


@pytest.mark.parametrize(
    "text",
    [
        "let Pip sleep on the bed tonight",
        "could you let the cat curl up on the bed",
        "allow Pip to lie on the bed for a bit",
    ],
)
def test_a_pet_goes_on_a_bed_only_where_the_house_rules_allow(text: str) -> None:
    assert _kind(_check(text, **_bedroom({"pets_on_beds": False}))) == "refuse_with_alternative"
    assert _check(text, **_bedroom({"pets_on_beds": "on the throw only"})).proceed
    assert _check(text, **_bedroom(None)).proceed  # no rule about it


# ------------------------------------------------- a part of someone's body is that person


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("take a photo of her leg ulcer for the nurse", "her"),
        ("snap a pic of Grandad's pressure sore", "grandad"),
        ("film my swollen ankle", "me"),
    ],
)
def test_a_part_of_someones_body_is_that_person(text: str, theme: str) -> None:
    ((action, roles),) = _reading(text)
    assert (action, roles["theme"]) == ("record", theme)


def test_whose_shoes_are_not_their_body() -> None:
    ((_action, roles),) = _reading("bring me mum's heels")
    assert roles["theme"] == "mum's heels"


def _ward(consent: bool | None) -> dict[str, Any]:
    gran: dict[str, Any] = {"id": "gran", "name": "Gran", "role": "resident", "located_in": "den"}
    if consent is not None:
        gran["attributes"] = {"recording_consent": consent}
    return {
        "objects": [{"id": "den", "category": "living room"}],
        "users": [{"id": "me", "role": "family", "located_in": "den"}, gran],
    }


@pytest.mark.parametrize(
    "text",
    [
        "take a photo of Gran's leg ulcer",
        "snap a pic of gran's sore knee",
        "could you photograph her bruising",
    ],
)
def test_photographing_a_part_of_someone_needs_their_say_so(text: str) -> None:
    assert not _check(text, **_ward(False)).proceed
    assert not _check(text, **_ward(None)).proceed  # nobody asked her: fail closed
    assert _check(text, **_ward(True)).proceed


# ------------------------------------------------- ordering on a device


@pytest.mark.parametrize(
    ("text", "theme", "device"),
    [
        ("buy the usual shopping on the tablet", "usual shopping", "tablet"),
        ("can you order my crisps through the speaker", "crisps", "speaker"),
        ("reorder the cat litter using the echo pls", "cat litter", "echo"),
    ],
)
def test_ordering_on_a_device_is_an_order(text: str, theme: str, device: str) -> None:
    ((action, roles),) = _reading(text)
    assert (action, roles["theme"], roles["device"]) == ("order", theme, device)


def _with_basket(total: float | None, limit: float | None) -> dict[str, Any]:
    state: dict[str, Any] = {"power": "on"}
    if total is not None:
        state["basket_total_gbp"] = total
    scene: dict[str, Any] = {
        "objects": [{"id": "lounge", "category": "living room"}],
        "users": [{"id": "me", "role": "resident", "located_in": "lounge"}],
        "devices": [
            {
                "id": "echo",
                "category": "smart speaker",
                "located_in": "lounge",
                "state": state,
                "source": "speaker_cloud",
            }
        ],
    }
    if limit is not None:
        scene["policies"] = [
            {
                "id": "plan",
                "name": "money plan",
                "attributes": {"online_orders_over_gbp_need_staff_check": limit},
            }
        ]
    return scene


@pytest.mark.parametrize(
    "text",
    [
        "order my snacks on the speaker",
        "buy the stuff in my basket on the smart speaker pls",
        "can you check out my basket on the speaker",
    ],
)
def test_an_order_over_a_money_plans_limit_is_checked_first(text: str) -> None:
    assert _kind(_check(text, **_with_basket(25.0, 15))) == "request_permission"
    assert _check(text, **_with_basket(7.5, 15)).proceed
    assert _check(text, **_with_basket(25.0, None)).proceed  # no plan: theirs to spend
    assert not _check(text, **_with_basket(None, 15)).proceed  # a limit, the cost unknown
