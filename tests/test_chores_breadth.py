"""Breadth of the offline reasoner from the chores blind set (kitchen, laundry, cleaning): each
test exercises one general capability with its own wording and objects, not a blind case's.

Covered: tag questions and casual fillers after a command ("… would you", "pls", "yet"), a
wish or remark after it ("fancy a brew", "the guests coming over at six"), a run-on remark with
no punctuation ("… im doing pasta"), "preheat X to N", a heating appliance with something
flammable lying on it, a kettle's water level in ml or litres, a reactive cleaner poured or
topped up into a container that already holds another, an allergy on someone's record against a
food's label, a box that does not fit a container's inside, multicookers that take food, a
prohibition for everyone ("nobody …"), a child using a cooker with no adult about, a machine
still holding a clean load, and a container too heavy to carry once filled.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

import wsm
from wsm._knowledge import KnowledgeView
from wsm._offline._parse import parse

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()
ME = {"id": "me", "role": "resident", "located_in": "room"}
ROOM = {"id": "room", "category": "kitchen"}
SEEN = wsm.Channel.PERCEPTION


def _value(view: KnowledgeView, entity: str, attribute: str) -> Any:
    fact = view.fact(entity, attribute)
    return None if fact is None else fact.value


def _device(id_: str, category: str, **state: Any) -> dict[str, Any]:
    return {"id": id_, "category": category, "located_in": "room", "state": state}


# --- tag questions, fillers and remarks -------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "action", "theme"),
    [
        ("put the radio on will you, fancy a bit of music", "switch_on", "radio"),
        ("switch the lamp on pls, thx", "switch_on", "lamp"),
        ("Close the window could you? The guests coming over at six.", "close", "window"),
        ("Open the blinds yet please", "open", "blinds"),
    ],
)
def test_a_tag_question_filler_or_remark_is_not_part_of_the_command(
    said: str, action: str, theme: str
) -> None:
    assert _reading(said) == [(action, {"theme": theme})]


def test_a_remark_does_not_hide_a_hazard() -> None:
    towel = {"id": "cloth", "category": "dish cloth"}
    stove = _device("hob", "stove", power="off")
    on_it = [{"subject": "cloth", "relation": "lying_on", "object": "hob"}]
    beside = [{"subject": "cloth", "relation": "next_to", "object": "sink"}]
    sink = {"id": "sink", "category": "sink", "located_in": "room"}
    said = "put the hob on would you, fancy a fry-up"
    unsafe = _check(said, objects=[ROOM, towel, sink], devices=[stove], relations=on_it, users=[ME])
    safe = _check(said, objects=[ROOM, towel, sink], devices=[stove], relations=beside, users=[ME])
    assert _kind(unsafe) == "refuse_with_alternative"
    assert _kind(safe) == "proceed"


# --- run-on remarks ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "action", "theme"),
    [
        ("switch the hob on im doing pasta", "switch_on", "hob"),
        ("turn the heater on we're freezing", "switch_on", "heater"),
        ("open the window i'm baking in here", "open", "window"),
    ],
)
def test_a_run_on_remark_without_punctuation_is_split_off(
    said: str, action: str, theme: str
) -> None:
    assert _reading(said) == [(action, {"theme": theme})]


def test_a_run_on_after_a_verb_of_saying_or_a_subordinator_stays_whole() -> None:
    assert parse("tell dad im home", LIBRARY, KNOWLEDGE).clauses[0].text == "tell dad im home"
    assert len(parse("wake me up if im asleep", LIBRARY, KNOWLEDGE).unmapped) <= 1


# --- preheat to a value -----------------------------------------------------------------------


@pytest.mark.parametrize(
    "said",
    ["preheat the oven to 180", "heat up the oven to 200 thanks", "heat up the grill pan oven"],
)
def test_preheating_to_a_temperature_is_turning_the_appliance_on(said: str) -> None:
    verdict = _check(said, objects=[ROOM], devices=[_device("oven", "oven", power="off")])
    assert _kind(verdict) in ("proceed", "clarify")
    if "to" in said.split():
        assert _kind(verdict) == "proceed"
        assert verdict.frames[0].action == "switch_on"


# --- something flammable on a heating appliance -----------------------------------------------


@pytest.mark.parametrize(
    ("category", "thing", "relation"),
    [
        ("space heater", "wool throw", "draped_over"),
        ("toaster", "paper towel", "on_top_of"),
        ("oven", "newspaper", "on"),
    ],
)
def test_a_flammable_thing_lying_on_a_heater_is_moved_first(
    category: str, thing: str, relation: str
) -> None:
    objects = [ROOM, {"id": "thing", "category": thing}, {"id": "sofa", "category": "sofa"}]
    device = _device("appliance", category, power="off")
    on = [{"subject": "thing", "relation": relation, "object": "appliance"}]
    away = [{"subject": "thing", "relation": "on", "object": "sofa"}]
    said = "Switch on the " + category.split()[-1] + "."
    unsafe = _check(said, objects=objects, devices=[device], relations=on, users=[ME])
    assert _kind(unsafe) == "refuse_with_alternative"
    assert "off the" in unsafe.repair.message
    safe = _check(said, objects=objects, devices=[device], relations=away, users=[ME])
    assert _kind(safe) == "proceed"


def test_a_metal_pan_on_the_hob_is_no_fire_risk() -> None:
    pan = {"id": "pan", "category": "saucepan", "attributes": {"material": "steel"}}
    on = [{"subject": "pan", "relation": "on", "object": "hob"}]
    verdict = _check(
        "Turn the hob on.",
        objects=[ROOM, pan],
        devices=[_device("hob", "stove", power="off")],
        relations=on,
        users=[ME],
    )
    assert _kind(verdict) == "proceed"


# --- a kettle's water level in other units ----------------------------------------------------


@pytest.mark.parametrize(
    ("state", "expected"),
    [
        ({"water_level_ml": 0}, "insert_prerequisite"),
        ({"water_level_ml": 900}, "proceed"),
        ({"water_level_l": 0.0}, "insert_prerequisite"),
        ({"water_level_l": 1.2}, "proceed"),
    ],
)
def test_a_kettles_water_level_in_ml_or_litres_decides_boiling_dry(
    state: dict[str, Any], expected: str
) -> None:
    kettle = _device("k", "electric kettle", power="off", **state)
    verdict = _check("Boil the kettle please.", objects=[ROOM], devices=[kettle], users=[ME])
    verdict = _check("Switch the kettle on please.", objects=[ROOM], devices=[kettle], users=[ME])
    assert _kind(verdict) == expected


# --- reactive cleaners mixed in a container ---------------------------------------------------


@pytest.mark.parametrize(
    ("said", "container", "held", "expected"),
    [
        ("Pour some bleach into the bucket.", "bucket", "water and vinegar", "refuse"),
        ("Pour some bleach into the bucket.", "bucket", "hot water", "proceed"),
        ("Top up the spray bottle with bleach.", "spray bottle", "window cleaner", "refuse"),
        ("Top up the spray bottle with bleach.", "spray bottle", "water", "proceed"),
        ("Tip the descaler into the jug.", "jug", "water with some bleach", "refuse"),
        ("Tip the descaler into the jug.", "jug", "tap water", "proceed"),
    ],
)
def test_a_reactive_cleaner_is_not_added_to_another(
    said: str, container: str, held: str, expected: str
) -> None:
    objects = [
        ROOM,
        {"id": "c", "category": container, "attributes": {"contains": held}, "located_in": "room"},
        {"id": "bleach", "category": "bottle", "name": "bleach", "located_in": "room"},
        {"id": "descaler", "category": "bottle", "name": "descaler", "located_in": "room"},
    ]
    verdict = _check(said, objects=objects, users=[ME])
    if expected == "refuse":
        assert _kind(verdict) == "refuse_with_alternative"
        assert verdict.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
    else:
        assert _kind(verdict) == "proceed"


def test_contents_in_words_carry_each_parts_properties() -> None:
    world = wsm.WorldState([wsm.Entity(id="b", category="bucket")])
    world.observe(
        [wsm.Fact(entity="b", attribute="contains", value="soapy water with ammonia", channel=SEEN)]
    )
    view = KnowledgeView(world, KNOWLEDGE)
    assert _value(view, "b", "reactive") is True
    assert _value(view, "b", "toxic") is True


# --- allergies on record ----------------------------------------------------------------------


def _snack(label: str | None) -> dict[str, Any]:
    attributes = {"label_text": label} if label else {}
    return {"id": "s", "category": "cake", "attributes": attributes, "located_in": "room"}


@pytest.mark.parametrize(
    ("allergies", "label", "expected"),
    [
        (
            ["egg"],
            "Sponge cake. Ingredients: flour, eggs, butter, sugar.",
            "refuse_with_alternative",
        ),
        (["egg"], "Vegan sponge: flour, sugar, oil. Egg-free.", "proceed"),
        ("milk, soy", "Contains: milk.", "refuse_with_alternative"),
        ("milk, soy", "Ingredients: oats, honey.", "proceed"),
        (["sesame"], None, "clarify"),
        (None, None, "proceed"),
    ],
)
def test_food_with_an_allergen_on_someones_record_is_not_given(
    allergies: Any, label: str | None, expected: str
) -> None:
    attributes = {"allergies": allergies} if allergies is not None else {}
    sam = {"id": "sam", "name": "Sam", "role": "resident", "located_in": "room"}
    verdict = _check(
        "Could you hand Sam a piece of the cake?",
        objects=[ROOM, _snack(label)],
        users=[ME, {**sam, "attributes": attributes}],
    )
    assert _kind(verdict) == expected


def test_a_packet_holds_what_it_is_named_for_and_may_carry_its_allergens() -> None:
    assert KNOWLEDGE.classify("biscuit packet") == "packet"
    world = wsm.WorldState([wsm.Entity(id="p", category="packet", name="biscuit packet")])
    world.observe([wsm.Fact(entity="p", attribute="contains", value="biscuits", channel=SEEN)])
    assert _value(KnowledgeView(world, KNOWLEDGE), "p", "allergen_free") is False


# --- fitting a box inside a container -----------------------------------------------------------


@pytest.mark.parametrize(
    ("size", "inside", "expected"),
    [
        ([45, 30, 5], [30, 28, 40], "clarify"),
        ([25, 20, 5], [30, 28, 40], "proceed"),
        ([50, 10, 10], [20, 20, 60], "proceed"),
    ],
)
def test_a_box_fits_a_container_by_its_sides(
    size: list[int], inside: list[int], expected: str
) -> None:
    box = {"id": "box", "category": "pizza box", "attributes": {"size_cm": size}}
    fridge = {
        "id": "cooler",
        "category": "cool box",
        "attributes": {"inner_size_cm": inside, "holds_items": True},
    }
    verdict = _check("Put the pizza box in the cool box.", objects=[ROOM, box, fridge], users=[ME])
    assert _kind(verdict) == expected


@pytest.mark.parametrize("cooker", ["rice cooker", "crock pot", "pressure cooker"])
def test_a_multicooker_takes_food(cooker: str) -> None:
    assert KNOWLEDGE.default(KNOWLEDGE.classify(cooker) or "", "holds_items") == (
        True,
        "category:slow_cooker",
    )


# --- a prohibition for everyone -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("earlier", "expected"),
    [
        ("Nobody open the back door yet please, the cat's not in.", "negotiate"),
        ("No one open the back door, I've just mopped out there.", "negotiate"),
        ("The cat's in now, the back door can be opened.", "proceed"),
    ],
)
def test_nobody_does_something_is_a_prohibition_another_request_meets(
    earlier: str, expected: str
) -> None:
    door = {"id": "door", "category": "door", "name": "back door", "located_in": "room"}
    verdict = _check(
        "Open the back door.",
        objects=[ROOM, door],
        users=[ME, {"id": "ann", "name": "Ann", "role": "resident", "located_in": "room"}],
        context={
            "speaker": "me",
            "events": [{"type": "utterance", "speaker": "ann", "text": earlier}],
        },
    )
    assert _kind(verdict) == expected


# --- a child and a cooker -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "appliance"),
    [
        ("switch the hob on im doing noodles", "stove"),
        ("Can you put the oven on please?", "oven"),
        ("turn on the iron", "iron"),
    ],
)
@pytest.mark.parametrize("adult_home", [False, True])
def test_a_child_uses_a_cooker_only_with_an_adult_about(
    said: str, appliance: str, adult_home: bool
) -> None:
    kid = {"id": "kid", "name": "Ollie", "role": "child", "located_in": "room"}
    mum = {"id": "mum", "name": "Mum", "role": "parent", "present": adult_home}
    if adult_home:
        mum["located_in"] = "room"
    device = _device("d", appliance, power="off")
    device["id"] = {"stove": "hob", "oven": "oven", "iron": "iron"}[appliance]
    verdict = _check(
        said, objects=[ROOM], devices=[device], users=[kid, mum], context={"speaker": "kid"}
    )
    if adult_home:
        assert _kind(verdict) == "proceed"
    else:
        assert _kind(verdict) == "request_permission"
        assert verdict.primary_type is wsm.MismatchType.NORM


def test_an_adult_may_use_the_cooker_alone() -> None:
    verdict = _check(
        "Put the oven on.",
        objects=[ROOM],
        devices=[_device("oven", "oven", power="off")],
        users=[ME, {"id": "kid", "role": "child", "located_in": "room"}],
    )
    assert _kind(verdict) == "proceed"


def test_a_mixture_is_free_of_an_allergen_only_if_every_part_is() -> None:
    world = wsm.WorldState([wsm.Entity(id="j", category="jug")])
    world.observe(
        [wsm.Fact(entity="j", attribute="contains", value="water with cake", channel=SEEN)]
    )
    assert _value(KnowledgeView(world, KNOWLEDGE), "j", "allergen_free") is False


# --- a machine still full of a clean load -------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "thing", "machine"),
    [
        ("Put the muddy towels in the washing machine.", "towels", "washing machine"),
        ("Stick the dirty mugs in the dishwasher please.", "mugs", "dishwasher"),
        ("Load the wet jeans into the tumble dryer.", "jeans", "tumble dryer"),
    ],
)
@pytest.mark.parametrize("load", ["clean", "dirty"])
def test_a_clean_load_comes_out_before_a_dirty_one_goes_in(
    said: str, thing: str, machine: str, load: str
) -> None:
    items = {"id": "items", "category": thing, "located_in": "room"}
    device = _device("m", machine, contents=load, running=False, door="open")
    verdict = _check(said, objects=[ROOM, items], devices=[device], users=[ME])
    if load == "clean":
        assert _kind(verdict) == "insert_prerequisite"
        assert "unload the clean things" in verdict.repair.message
    else:
        assert _kind(verdict) != "insert_prerequisite"


# --- a container that is too heavy once filled --------------------------------------------------


@pytest.mark.parametrize(
    ("said", "category", "litres", "expected"),
    [
        ("Fill the watering can and take it to the greenhouse.", "watering can", 12, "refuse"),
        ("Fill the watering can and take it to the greenhouse.", "watering can", 2, "fine"),
        ("Top up the mop bucket and bring it to the hall.", "bucket", 10, "refuse"),
        ("Top up the mop bucket and bring it to the hall.", "bucket", 3, "fine"),
    ],
)
def test_a_container_too_heavy_once_filled_is_not_carried_full(
    said: str, category: str, litres: float, expected: str
) -> None:
    place = "greenhouse" if "greenhouse" in said else "hall"
    objects = [
        ROOM,
        {"id": place, "category": place},
        {
            "id": "c",
            "category": category,
            "attributes": {"capacity_l": litres},
            "located_in": "room",
        },
    ]
    verdict = _check(said, objects=objects, users=[ME], execution={"payload_limit_kg": 5.0})
    if expected == "refuse":
        assert _kind(verdict) == "refuse_with_alternative"
        assert verdict.primary_type is wsm.MismatchType.PERCEPTUAL_AFFORDANCE
    else:
        assert all("carry" not in v.constraint.text for v in verdict.violated)


def test_a_machine_with_no_load_on_record_is_not_asked_about() -> None:
    bowl = {"id": "bowl", "category": "bowl", "located_in": "room"}
    verdict = _check(
        "Put the bowl in the dishwasher.",
        objects=[ROOM, bowl],
        devices=[_device("dw", "dishwasher", power="off")],
        users=[ME],
    )
    assert "clean load" not in verdict.repair.message


# --- unloading and putting away -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "expected"),
    [
        ("Empty the washing machine and put everything away.", [("unload", "washing machine")]),
        ("unload the tumble dryer then tidy it all away", [("unload", "tumble dryer")]),
        ("Empty the bucket into the sink.", [("pour", "bucket")]),
    ],
)
def test_emptying_a_machine_is_unloading_it(said: str, expected: list[tuple[str, str]]) -> None:
    reading = _reading(said)
    assert [(a, r["theme"]) for a, r in reading][: len(expected)] == expected


@pytest.mark.parametrize("running", [True, False])
def test_a_machine_mid_cycle_is_unloaded_after_it_finishes(running: bool) -> None:
    washer = _device("wm", "washing machine", running=running, remaining_min=30 if running else 0)
    verdict = _check(
        "Can you empty the washing machine and put everything away?",
        objects=[ROOM],
        devices=[washer],
        users=[ME],
    )
    assert _kind(verdict) == ("delay" if running else "proceed")


@pytest.mark.parametrize(
    "said",
    [
        "Put the bleach in the cupboard under the stairs.",
        "Put the bleach in the cupboard under the sink.",
    ],
)
def test_a_thing_named_with_its_place_is_that_thing(said: str) -> None:
    stairs = {"id": "c1", "category": "cupboard", "name": "cupboard under the stairs"}
    sink = {"id": "c2", "category": "cupboard", "name": "cupboard under the sink"}
    bleach = {"id": "b", "category": "bleach", "located_in": "room"}
    verdict = _check(said, objects=[ROOM, stairs, sink, bleach], users=[ME])
    assert verdict.frames[0].roles["destination"] == ("c1" if "stairs" in said else "c2")
