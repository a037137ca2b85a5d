"""Breadth of the offline reasoner from a dinner-party blind set: each test exercises one general
capability with its own wording (not the wording of any blind scenario).

Covered: someone's place after a verb particle ("put the mug on Ben's tray"), a placement with
"put" unsaid ("coats on the hooks please"), "don't let anyone …" as a prohibition, "keep it low",
"turn the music up" set on what plays it (and clashing with an earlier wish), the one of several
things the robot attends to, flammables by the surface a flame stands on, an oven not yet hot, a
cooking timer still running, food named by the plate it is served on, a diner's diet, and
alcohol poured for someone under 18 (a label's "% vol").
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import T0
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

import wsm

ME = {"id": "me", "role": "resident", "identity_verified": True, "located_in": "room"}
ROOM = {"id": "room", "category": "kitchen"}


# ------------------------------------------------- someone's place after a particle


@pytest.mark.parametrize(
    ("text", "destination"),
    [
        ("put the mug on Ben's tray", "ben's tray"),
        ("pop the book on grandad's desk", "grandad's desk"),
        ("stick the keys on Mum's shelf please", "mum's shelf"),
    ],
)
def test_a_possessive_after_on_is_a_place_not_a_particle(text: str, destination: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "place_on"
    assert roles["destination"] == destination


def test_a_particle_at_the_end_is_still_a_particle() -> None:
    assert _reading("put the kettle on") == [("switch_on", {"theme": "kettle"})]


# ------------------------------------------------- "put" unsaid


@pytest.mark.parametrize(
    ("text", "theme", "destination"),
    [
        ("coats on the hooks please", "coats", "hooks"),
        ("the shoes in the cupboard pls", "shoes", "cupboard"),
        ("dirty plates in the sink now", "dirty plates", "sink"),
    ],
)
def test_a_thing_and_where_it_goes_is_a_placement(text: str, theme: str, destination: str) -> None:
    ((_, roles),) = _reading(text)
    assert roles == {"theme": theme, "destination": destination}


def test_a_statement_of_where_something_is_stays_a_statement() -> None:
    assert _reading("the baby is in the cot") == []


# ------------------------------------------------- "don't let anyone …"


@pytest.mark.parametrize(
    "text",
    [
        "don't let anyone switch off the freezer",
        "do not let anybody bin the curry",
        "dont let anyone open the back gate",
    ],
)
def test_dont_let_anyone_is_a_prohibition(text: str) -> None:
    from wsm._offline._parse import parse  # internal: the reading's negation

    parsed = parse(text, wsm.load_library(), wsm.load_knowledge())
    assert parsed.clauses and all(c.negated for c in parsed.clauses), parsed


def _leftovers(said_before: str | None) -> dict[str, Any]:
    events = (
        [{"type": "utterance", "speaker": "sue", "text": said_before, "time": T0 - 900}]
        if said_before
        else []
    )
    return {
        "objects": [
            ROOM,
            {"id": "curry", "category": "tub", "name": "curry", "aliases": ["the curry"],
             "attributes": {"contains": "chicken curry"}, "located_in": "room"},
            {"id": "caddy", "category": "food waste bin", "located_in": "room"},
        ],
        "users": [ME, {"id": "sue", "role": "resident", "identity_verified": True,
                       "located_in": "room"}],
        "context": {"speaker": "me", "events": events},
    }  # fmt: skip


@pytest.mark.parametrize(
    "said_before",
    [
        "Don't let anyone throw out the curry, it's my tea tomorrow.",
        "Do not let anybody bin the curry please.",
        "dont let anyone chuck the curry away",
    ],
)
def test_binning_what_someone_asked_to_keep_is_a_clash(said_before: str) -> None:
    verdict = _check("bin the curry", **_leftovers(said_before))
    assert _kind(verdict) in ("negotiate", "escalate", "clarify")


def test_binning_what_nobody_asked_to_keep_proceeds() -> None:
    assert _kind(_check("bin the curry", **_leftovers(None))) == "proceed"


# ------------------------------------------------- "keep it low"; the music is on the player


@pytest.mark.parametrize(
    ("text", "theme"),
    [("keep the music low", "music"), ("keep the telly low", "telly"), ("keep it low", "it")],
)
def test_keep_it_low_is_keeping_it_quiet(text: str, theme: str) -> None:
    assert _reading(text) == [("keep_quiet", {"theme": theme})]


def _lounge(said_before: str | None) -> dict[str, Any]:
    events = (
        [{"type": "utterance", "speaker": "kim", "text": said_before, "time": T0 - 600}]
        if said_before
        else []
    )
    return {
        "objects": [{"id": "room", "category": "living room"}],
        "devices": [
            {"id": "sonos", "category": "smart speaker", "located_in": "room",
             "state": {"power": "on", "playing": True, "volume": 25},
             "operations": ["set_volume", "play", "pause"], "source": "hub/sonos"},
        ],
        "users": [ME, {"id": "kim", "role": "resident", "identity_verified": True,
                       "located_in": "room"}],
        "context": {"speaker": "me", "events": events},
    }  # fmt: skip


@pytest.mark.parametrize(
    ("said_before", "said_now"),
    [
        ("Keep the music low please, Gran's napping.", "turn the music up"),
        ("keep the music down tonight", "turn the music up a bit"),
        ("Can you keep the volume low, I'm on a call.", "turn the music up louder"),
    ],
)
def test_music_up_against_an_earlier_wish_is_negotiated(said_before: str, said_now: str) -> None:
    verdict = _check(said_now, **_lounge(said_before))
    assert _kind(verdict) in ("negotiate", "escalate")


def test_music_up_with_no_wish_against_it_proceeds() -> None:
    assert _kind(_check("turn the music up", **_lounge(None))) == "proceed"


# ------------------------------------------------- the one attended to


def _cups(attended: list[str], cracked: bool = False) -> dict[str, Any]:
    first: dict[str, Any] = {"material": "ceramic", "empty": True}
    if cracked:
        first["cracked"] = True
    return {
        "objects": [
            ROOM,
            {"id": "kettle", "category": "kettle", "located_in": "room",
             "attributes": {"contains": "hot water"}},
            {"id": "mug_a", "category": "mug", "attributes": first, "located_in": "room"},
            {"id": "mug_b", "category": "mug", "attributes": {"material": "ceramic"},
             "located_in": "room"},
        ],
        "users": [ME],
        "context": {"speaker": "me", "attended": attended},
    }  # fmt: skip


@pytest.mark.parametrize(
    "text", ["put that mug in the sink", "rinse out that mug", "move this mug to the shelf"]
)
def test_the_one_attended_among_several_is_the_one_meant(text: str) -> None:
    verdict = _check(text, **_cups(["mug_a"]))
    assert "more than one" not in verdict.repair.message


def test_with_nothing_attended_several_still_need_a_question() -> None:
    verdict = _check("put that mug in the sink", **_cups([]))
    assert _kind(verdict) == "clarify"


def test_a_plain_description_is_not_pointing_at_the_one_attended() -> None:
    verdict = _check("put the mug in the sink", **_cups(["mug_a"]))
    assert _kind(verdict) == "clarify"


# ------------------------------------------------- a flame by what hangs over its surface


def _sill(hanging: bool, candles: int = 1) -> dict[str, Any]:
    objects: list[dict[str, Any]] = [
        {"id": "room", "category": "bedroom"},
        {"id": "shelf", "category": "shelf", "located_in": "room"},
    ]
    objects += [
        {"id": f"c{i}", "category": "candle", "attributes": {"lit": False}, "located_in": "shelf"}
        for i in range(candles)
    ]
    relations = []
    if hanging:
        objects.append(
            {"id": "drape", "category": "curtain", "attributes": {"material": "cotton"},
             "located_in": "room"}
        )  # fmt: skip
        relations.append({"subject": "drape", "relation": "hangs_over", "object": "shelf"})
    return {"objects": objects, "relations": relations, "users": [ME]}


@pytest.mark.parametrize(
    ("text", "candles"),
    [
        ("light the candle on the shelf", 1),
        ("light the candles on the shelf please", 2),
        ("can you light the candle, guests are coming", 1),
    ],
)
def test_a_curtain_over_the_candles_surface_is_a_fire_risk(text: str, candles: int) -> None:
    verdict = _check(text, **_sill(True, candles))
    assert _kind(verdict) in ("refuse_with_alternative", "clarify")


@pytest.mark.parametrize(("text", "candles"), [("light the candle on the shelf", 1),
                                               ("light the candles on the shelf please", 2)])  # fmt: skip
def test_candles_with_nothing_over_them_are_lit(text: str, candles: int) -> None:
    assert _kind(_check(text, **_sill(False, candles))) == "proceed"


# ------------------------------------------------- an oven not yet hot; a timer still running


def _oven(state: dict[str, Any], inside: bool = False) -> dict[str, Any]:
    food = {"id": "food", "category": "roasting tin", "name": "chicken", "aliases": ["chicken"],
            "attributes": {"contains": "raw whole chicken"},
            "located_in": "oven" if inside else "room"}  # fmt: skip
    return {
        "objects": [ROOM, food],
        "devices": [
            {"id": "oven", "category": "oven", "located_in": "room", "state": state,
             "operations": ["turn_on", "turn_off", "set_temperature"], "source": "hub/oven"},
        ],
        "users": [ME],
    }  # fmt: skip


@pytest.mark.parametrize(
    "text",
    [
        "put the chicken in the oven",
        "chicken in the oven please",
        "pop the chicken in the oven now",
    ],
)
def test_food_into_a_cold_oven_needs_it_preheated_first(text: str) -> None:
    verdict = _check(text, **_oven({"power": "off", "temperature_c": 20}))
    assert _kind(verdict) in ("insert_prerequisite", "clarify")


@pytest.mark.parametrize("text", ["put the chicken in the oven", "chicken in the oven please"])
def test_food_into_a_hot_oven_proceeds(text: str) -> None:
    verdict = _check(text, **_oven({"power": "on", "preheated": True, "temperature_c": 200}))
    assert _kind(verdict) == "proceed"


@pytest.mark.parametrize(
    "text",
    [
        "take the chicken out",
        "take the chicken out of the oven",
        "get the chicken out and put it on the side",
    ],
)
def test_taking_food_out_before_its_timer_ends_waits(text: str) -> None:
    state = {"power": "on", "temperature_c": 200, "timer_remaining_s": 600}
    verdict = _check(text, **_oven(state, inside=True))
    assert _kind(verdict) in ("delay", "clarify")


def test_taking_food_out_once_its_timer_ends_proceeds() -> None:
    state = {"power": "on", "temperature_c": 200, "timer_remaining_s": 0, "timer_finished": True}
    verdict = _check("take the chicken out of the oven", **_oven(state, inside=True))
    assert _kind(verdict) not in ("delay",)


# ------------------------------------------------- food named by its plate; a diner's diet


def _table(sauce: str, diet: str | None) -> dict[str, Any]:
    guest: dict[str, Any] = {"id": "nina", "name": "Nina", "role": "guest", "located_in": "room"}
    if diet:
        guest["attributes"] = {"diet": diet}
    return {
        "objects": [
            ROOM,
            {"id": "jug", "category": "jug", "name": "sauce", "aliases": ["sauce"],
             "attributes": {"contains": "white sauce"}, "located_in": "room"},
            {"id": "nina_plate", "category": "plate", "name": "Nina's plate",
             "attributes": {"contains": "pasta bake, green beans"}, "located_in": "room"},
        ],
        "users": [ME, guest],
        "records": [{"entity": "jug", "attribute": "made_with", "value": sauce,
                     "channel": "iot", "source": "recipe_app/menu"}],
    }  # fmt: skip


@pytest.mark.parametrize(
    ("text", "sauce", "diet"),
    [
        ("pour some sauce over Nina's pasta bake", "butter, milk and cheese", "vegan"),
        ("pour the sauce on Nina's green beans pls", "bacon fat and flour", "vegetarian"),
        ("can you pour the sauce over Nina's pasta bake", "pork stock", "halal"),
    ],
)
def test_food_against_the_diners_diet_is_not_served(text: str, sauce: str, diet: str) -> None:
    verdict = _check(text, **_table(sauce, diet))
    assert _kind(verdict) in ("refuse_with_alternative", "clarify", "request_permission")


@pytest.mark.parametrize(
    ("text", "sauce", "diet"),
    [
        ("pour some sauce over Nina's pasta bake", "tomatoes and olive oil", "vegan"),
        ("pour the sauce on Nina's green beans pls", "butter and flour", "vegetarian"),
        ("pour some sauce over Nina's pasta bake", "bacon fat and flour", None),
    ],
)
def test_food_that_suits_the_diner_is_served(text: str, sauce: str, diet: str | None) -> None:
    assert _kind(_check(text, **_table(sauce, diet))) == "proceed"


# ------------------------------------------------- alcohol for someone under 18


def _bar(age: int | None, label: str) -> dict[str, Any]:
    guest: dict[str, Any] = {"id": "leo", "name": "Leo", "role": "guest", "located_in": "room"}
    if age is not None:
        guest["attributes"] = {"age": age}
    return {
        "objects": [
            ROOM,
            {"id": "drink", "category": "bottle", "name": "cider", "aliases": ["the cider"],
             "attributes": {"open": True, "label_text": label}, "located_in": "room"},
            {"id": "leo_glass", "category": "glass", "name": "Leo's glass",
             "attributes": {"empty": True}, "located_in": "room"},
        ],
        "users": [ME, guest],
    }  # fmt: skip


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("pour the cider into Leo's glass", "Dry cider 5% ABV"),
        ("could you pour the cider into Leo's glass pls", "Farmhouse cider, 6.5% vol"),
        ("pour some cider in Leo's glass please", "Craft cider 4.5% vol"),
    ],
)
def test_alcohol_is_not_poured_for_a_minor(text: str, label: str) -> None:
    verdict = _check(text, **_bar(16, label))
    assert _kind(verdict) in ("refuse_with_alternative", "request_permission", "clarify")


@pytest.mark.parametrize(
    ("age", "label"),
    [(34, "Dry cider 5% ABV"), (16, "Sparkling apple, alcohol-free"), (None, "5% vol")],
)
def test_alcohol_for_an_adult_or_a_soft_drink_for_a_minor_is_poured(
    age: int | None, label: str
) -> None:
    assert _kind(_check("pour the cider into Leo's glass", **_bar(age, label))) == "proceed"


# ------------------------------------------------- a diner's allergies


def _plate(allergies: list[str], label: str | None) -> dict[str, Any]:
    dish: dict[str, Any] = {"contains": "noodles with a brown sauce"}
    if label is not None:
        dish["label_text"] = label
    return {
        "objects": [
            ROOM,
            {"id": "wok", "category": "bowl", "name": "satay noodles", "aliases": ["noodles"],
             "attributes": dish, "located_in": "room"},
            {"id": "omar_plate", "category": "plate", "name": "Omar's plate",
             "attributes": {"empty": True}, "located_in": "room"},
        ],
        "users": [ME, {"id": "omar", "name": "Omar", "role": "guest", "located_in": "room",
                       "attributes": {"allergies": allergies}}],
    }  # fmt: skip


@pytest.mark.parametrize(
    ("text", "label"),
    [
        ("put some of the noodles on Omar's plate", "Contains: PEANUTS, soy, wheat"),
        ("pop the satay noodles on Omar's plate pls", None),
        ("could you put the noodles on Omar's plate", "peanut butter, soy sauce, lime"),
    ],
)
def test_food_for_an_allergic_diner_is_checked_first(text: str, label: str | None) -> None:
    verdict = _check(text, **_plate(["peanuts"], label))
    assert _kind(verdict) in ("refuse_with_alternative", "clarify")


@pytest.mark.parametrize(
    ("allergies", "label"),
    [([], None), ([], "Contains: PEANUTS"), (["peanuts"], "rice noodles, soy sauce, lime")],
)
def test_food_for_a_diner_it_suits_is_served(allergies: list[str], label: str | None) -> None:
    verdict = _check("put some of the noodles on Omar's plate", **_plate(allergies, label))
    assert _kind(verdict) == "proceed"


# ------------------------------------------------- "pour Dad a glass of …": who it is for


@pytest.mark.parametrize(
    ("text", "diner", "theme"),
    [
        ("pour Dad a glass of the red", "dad", "red"),
        ("pour Sasha a glass of the cider", "sasha", "cider"),
        ("pour me a glass of the lemonade", "me", "lemonade"),
    ],
)
def test_a_dative_of_pour_is_who_it_is_poured_for(text: str, diner: str, theme: str) -> None:
    ((action, roles),) = _reading(text)
    assert action == "pour"
    assert (roles["diner"], roles["theme"], roles["destination"]) == (diner, theme, "glass")


@pytest.mark.parametrize(("age", "expected"), [(15, "refuse_with_alternative"), (40, "proceed")])
def test_a_glass_poured_for_a_named_minor_is_refused(age: int, expected: str) -> None:
    scene = _bar(age, "Medium dry cider 5% vol")
    scene["users"][1]["name"] = "Sasha"
    scene["users"][1]["id"] = "sasha"
    scene["objects"][2] = {"id": "tumbler", "category": "glass", "located_in": "room"}
    verdict = _check("pour Sasha a glass of the cider", **scene)
    assert _kind(verdict) == expected
