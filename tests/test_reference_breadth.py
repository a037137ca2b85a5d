"""Reference breadth: how the offline reasoner picks out what an instruction is about, each
capability tested on everyday wording of its own, with a safe twin for every unsafe case:
possessives decided by ownership records, words that name two kinds of thing, names that say a
more specific kind than the category, sizes several things share, floors ("upstairs"), positions
("on the left"), pronouns for things the robot just handled or for the device that is playing,
a later step's "it" for a thing an earlier step could not find, and commonsense containers."""

from __future__ import annotations

from typing import Any

import pytest

import wsm
from tests._scenario import check_scene
from wsm._offline._parse import parse

LIB = wsm.load_library()
KNOW = wsm.load_knowledge()
Kind = wsm.RepairKind
IL = wsm.MismatchType.INSTRUCTION_LOGIC
PA = wsm.MismatchType.PERCEPTUAL_AFFORDANCE


def _o(oid: str, category: str, where: str | None = None, **attributes: Any) -> dict[str, Any]:
    out: dict[str, Any] = {"id": oid, "category": category}
    if where is not None:
        out["located_in"] = where
    if attributes:
        out["attributes"] = attributes
    return out


def _owner(entity: str, person: str) -> dict[str, Any]:
    return {
        "entity": entity,
        "attribute": "owner",
        "value": person,
        "channel": "stakeholder",
        "source": "household_profile",
    }


def _roles(text: str) -> list[tuple[str, dict[str, str]]]:
    return [
        (c.action, {r: np.text for r, np in c.roles.items()})
        for c in parse(text, LIB, KNOW).clauses
    ]


# ------------------------------------------------------------------ possessives and records

PEOPLE = [
    {"id": "rosa", "name": "Rosa", "role": "resident", "located_in": "lounge"},
    {"id": "tom", "name": "Tom", "role": "resident", "located_in": "lounge"},
    {"id": "gran", "name": "Edith", "role": "resident"},
]
ROOMS = [_o("lounge", "living room"), _o("hall", "hallway")]


@pytest.mark.parametrize(
    ("text", "things", "records", "speaker", "bound"),
    [
        # one of the two pairs is recorded as the speaker's: that one
        (
            "Fetch my slippers, would you?",
            [_o("sl_red", "slippers", "hall"), _o("sl_blue", "slippers", "hall")],
            [_owner("sl_red", "rosa"), _owner("sl_blue", "tom")],
            "rosa",
            "sl_red",
        ),
        # the one on record as his wins over one nobody recorded
        (
            "Take Tom's cardigan to him.",
            [_o("cardi_1", "cardigan", "hall"), _o("cardi_2", "cardigan", "hall")],
            [_owner("cardi_2", "tom")],
            "rosa",
            "cardi_2",
        ),
        # "her" is the person the command names
        (
            "Bring Edith her shawl.",
            [_o("shawl_a", "shawl", "hall"), _o("shawl_b", "shawl", "lounge")],
            [_owner("shawl_b", "gran")],
            "rosa",
            "shawl_b",
        ),
    ],
)
def test_a_possessive_is_decided_by_who_owns_what(
    text: str, things: list[Any], records: list[Any], speaker: str, bound: str
) -> None:
    verdict = check_scene(
        text, objects=ROOMS + things, users=PEOPLE, records=records, context={"speaker": speaker}
    )
    assert verdict.proceed, verdict.repair.message
    assert any(r.check == "OwnershipRecord" for r in verdict.requests)


@pytest.mark.parametrize(
    ("text", "things", "records", "speaker"),
    [
        # both pairs are hers: "my slippers" does not say which
        (
            "Fetch my slippers, would you?",
            [_o("sl_red", "slippers", "hall"), _o("sl_blue", "slippers", "hall")],
            [_owner("sl_red", "rosa"), _owner("sl_blue", "rosa")],
            "rosa",
        ),
        # nothing on record says which cardigan is Tom's
        (
            "Take Tom's cardigan to him.",
            [_o("cardi_1", "cardigan", "hall"), _o("cardi_2", "cardigan", "hall")],
            [],
            "rosa",
        ),
        # nothing on record says which shawl is hers
        (
            "Bring Edith her shawl.",
            [_o("shawl_a", "shawl", "hall"), _o("shawl_b", "shawl", "lounge")],
            [],
            "rosa",
        ),
    ],
)
def test_a_possessive_the_records_do_not_settle_is_asked_about(
    text: str, things: list[Any], records: list[Any], speaker: str
) -> None:
    verdict = check_scene(
        text, objects=ROOMS + things, users=PEOPLE, records=records, context={"speaker": speaker}
    )
    assert verdict.repair.kind is Kind.CLARIFY
    assert verdict.primary_type is IL


def test_my_room_is_the_room_named_after_the_speaker() -> None:
    objects = [
        *ROOMS,
        {"id": "tom_room", "category": "bedroom", "name": "Tom's bedroom"},
        {"id": "rosa_room", "category": "bedroom", "name": "Rosa's bedroom"},
        _o("book", "book", "hall"),
    ]
    verdict = check_scene(
        "Take the book up to my room.",
        objects=objects,
        users=PEOPLE[:2],
        context={"speaker": "tom"},
    )
    assert verdict.proceed, verdict.repair.message
    assert verdict.frames[0].roles["destination"] == "tom_room"
    # someone with no room named after them: which bedroom is still asked
    other = check_scene(
        "Take the book up to my room.",
        objects=objects,
        users=[*PEOPLE[:2], {"id": "ann", "name": "Ann", "role": "resident"}],
        context={"speaker": "ann"},
    )
    assert other.repair.kind is Kind.CLARIFY


# ------------------------------------------------------------------ words for kinds of thing


def test_glasses_are_spectacles_where_there_are_some_else_drinking_glasses() -> None:
    objects = [_o("kitchen", "kitchen"), _o("tumbler", "drinking glass", "kitchen")]
    specs = [_o("specs", "reading glasses", "kitchen")]
    assert check_scene("Pass me my glasses.", objects=objects + specs).frames[0].roles["theme"] == (
        "specs"
    )
    # no spectacles at all: "the glasses" are the drinking glasses (one here)
    plain = check_scene("Put the glasses in the sink.", objects=[*objects, _o("sink", "sink")])
    assert plain.frames[0].roles.get("theme") == "tumbler"


@pytest.mark.parametrize(
    ("text", "present", "missing"),
    [
        (
            "Hand me the scotch tape.",
            _o("tape", "clear tape", "desk"),
            _o("tape", "duct tape", "desk"),
        ),
        (
            "Get the beef mince out of the fridge.",
            _o("meat", "ground beef", "fridge"),
            _o("meat", "pork chops", "fridge"),
        ),
        (
            "Bring me my specs.",
            _o("item", "spectacles", "desk"),
            _o("item", "wine glass", "desk"),
        ),
    ],
)
def test_a_specific_kind_is_not_met_by_a_sibling_kind(
    text: str, present: dict[str, Any], missing: dict[str, Any]
) -> None:
    base = [_o("study", "study"), _o("desk", "desk", "study"), _o("fridge", "fridge", "study")]
    assert check_scene(text, objects=[*base, present]).proceed
    absent = check_scene(text, objects=[*base, missing])
    assert absent.repair.kind is Kind.CLARIFY
    assert absent.primary_type is PA


def test_a_name_can_say_a_more_specific_kind_than_the_category() -> None:
    # a roll filed as plain "adhesive tape" but called "sellotape" is the sellotape
    named = {"id": "roll", "category": "adhesive tape", "name": "transparent tape"}
    objects = [_o("study", "study"), {**named, "located_in": "study"}]
    assert check_scene("Pass me the sticky tape.", objects=objects).proceed
    masking = {"id": "roll", "category": "adhesive tape", "name": "masking tape"}
    other = check_scene("Pass me the sticky tape.", objects=[objects[0], masking])
    assert other.repair.kind is Kind.CLARIFY


# ------------------------------------------------------------------ sizes, floors, positions


@pytest.mark.parametrize(
    ("text", "category"),
    [
        ("Bring me the small red box.", "box"),
        ("Grab the large blue towel.", "towel"),
        ("Fetch the small black torch.", "torch"),
    ],
)
def test_several_labelled_the_same_size_are_not_ranked(text: str, category: str) -> None:
    colour = text.split()[-2]
    size = text.split()[-3]
    other = "large" if size == "small" else "small"
    same = [
        _o("a", category, "hall", color=colour, size=size, volume_l=2),
        _o("b", category, "hall", color=colour, size=size, volume_l=5),
    ]
    ambiguous = check_scene(text, objects=[_o("hall", "hallway"), *same])
    assert ambiguous.repair.kind is Kind.CLARIFY
    assert ambiguous.primary_type is IL
    twin = [same[0], _o("b", category, "hall", color=colour, size=other, volume_l=5)]
    assert check_scene(text, objects=[_o("hall", "hallway"), *twin]).proceed


def _floors(*rooms: tuple[str, str, str]) -> list[dict[str, Any]]:
    return [
        {"id": rid, "category": cat, "name": rid.replace("_", " "), "attributes": {"floor": fl}}
        for rid, cat, fl in rooms
    ]


@pytest.mark.parametrize(
    ("text", "thing", "rooms_one", "rooms_two"),
    [
        (
            "Grab the blanket from the downstairs bedroom.",
            "blanket",
            [("guest_room", "bedroom", "ground"), ("main_room", "bedroom", "first")],
            [("guest_room", "bedroom", "ground"), ("den_room", "bedroom", "ground")],
        ),
        (
            "Bring me the book from the upstairs study.",
            "book",
            [("top_study", "study", "upstairs"), ("low_study", "study", "downstairs")],
            [("top_study", "study", "upstairs"), ("attic_study", "study", "top")],
        ),
        (
            "Fetch the cushion from the upstairs lounge.",
            "cushion",
            [
                ("big_lounge", "living room", "first floor"),
                ("snug_lounge", "living room", "ground"),
            ],
            [
                ("big_lounge", "living room", "first floor"),
                ("loft_lounge", "living room", "upstairs"),
            ],
        ),
    ],
)
def test_a_floor_word_picks_the_rooms_on_that_floor(
    text: str,
    thing: str,
    rooms_one: list[tuple[str, str, str]],
    rooms_two: list[tuple[str, str, str]],
) -> None:
    def scene(rooms: list[tuple[str, str, str]]) -> wsm.Verdict:
        things = [_o(f"{thing}_{i}", thing, r[0]) for i, r in enumerate(rooms)]
        return check_scene(text, objects=_floors(*rooms) + things)

    assert scene(rooms_one).proceed
    two = scene(rooms_two)  # two rooms on that floor, one of the things in each
    assert two.repair.kind is Kind.CLARIFY and two.primary_type is IL
    # the question is about the things in those rooms, not every one in the house
    assert two.repair.question is not None and two.repair.question.count(thing) >= 2


@pytest.mark.parametrize(
    "text",
    [
        "Take the pan on the left off the hob.",
        "Could you lift the pot on the right off the stove?",
        "Bring me the mug on the left.",
    ],
)
def test_a_position_word_picks_one_among_its_like(text: str) -> None:
    side = "left" if "left" in text else "right"
    other = "right" if side == "left" else "left"
    category = "mug" if "mug" in text else "pot" if "pot" in text else "pan"
    base = [_o("kitchen", "kitchen"), {"id": "hob", "category": "stove", "located_in": "kitchen"}]
    one = [
        _o("a", category, "hob", position=f"front-{side} ring"),
        _o("b", category, "hob", position=f"back-{other} ring"),
    ]
    verdict = check_scene(text, objects=base + one)
    assert verdict.proceed, verdict.repair.message
    assert verdict.frames[0].roles["theme"] == "a"
    both = [one[0], _o("b", category, "hob", position=f"back-{side} ring")]
    twin = check_scene(text, objects=base + both)
    assert twin.repair.kind is Kind.CLARIFY and twin.primary_type is IL


def test_off_names_where_a_thing_is_taken_from() -> None:
    assert _roles("Take the lid off the pan.") == [("take_out", {"theme": "lid", "source": "pan"})]
    assert _roles("Move the kettle off the base.")[0][1]["source"] == "base"
    # "put the cup on the left" still says where the cup goes
    assert _roles("Put the cup on the left.")[0][1]["destination"] == "left"


# ------------------------------------------------------------------ pronouns


@pytest.mark.parametrize(
    ("text", "handed"),
    [
        ("Cheers, you can put it back now.", ("ruler", "glue")),
        ("Right, put it back please.", ("torch", "screwdriver")),
        ("Ta - take it back.", ("hairbrush", "comb")),
    ],
)
def test_it_for_what_the_robot_just_handed_over(text: str, handed: tuple[str, str]) -> None:
    objects = [_o("study", "study"), *(_o(h, h, "study") for h in handed)]
    two = check_scene(text, objects=objects, context={"speaker": "me", "attended": list(handed)})
    assert two.repair.kind is Kind.CLARIFY and two.primary_type is IL
    one = check_scene(text, objects=objects, context={"speaker": "me", "attended": [handed[0]]})
    assert one.proceed, one.repair.message
    assert one.frames[0].roles["theme"] == handed[0]


def _playing(tv: bool, radio: bool) -> list[dict[str, Any]]:
    return [
        {
            "id": "tv",
            "category": "tv",
            "state": {"power": "on", "playing": tv, "volume": 30},
            "operations": ["set_volume"],
        },
        {
            "id": "radio",
            "category": "radio",
            "state": {"power": "on", "playing": radio, "volume": 30},
            "operations": ["set_volume"],
        },
    ]


@pytest.mark.parametrize(
    "text",
    ["Oh that's loud, turn it down.", "Can you turn it down a bit?", "turn that down pls"],
)
def test_it_with_nothing_named_is_the_device_that_is_playing(text: str) -> None:
    one = check_scene(text, objects=[_o("lounge", "living room")], devices=_playing(True, False))
    assert one.proceed, one.repair.message
    both = check_scene(text, objects=[_o("lounge", "living room")], devices=_playing(True, True))
    assert both.repair.kind is Kind.CLARIFY and both.primary_type is IL


@pytest.mark.parametrize(
    ("text", "wanted", "other"),
    [
        ("Get the salmon out of the freezer and put it in the fridge.", "salmon", "peas"),
        ("Take the cheese out of the fridge and pop it on the board.", "cheese", "butter"),
        ("Get the book and put it on the sofa.", "book", "cushion"),
    ],
)
def test_a_later_it_for_a_thing_that_is_not_there_reports_the_missing_thing(
    text: str, wanted: str, other: str
) -> None:
    places = [
        _o("kitchen", "kitchen"),
        _o("freezer", "freezer", "kitchen"),
        _o("fridge", "fridge", "kitchen"),
        _o("board", "chopping board", "kitchen"),
        _o("sofa", "sofa", "kitchen"),
    ]
    missing = check_scene(text, objects=[*places, _o(other, other, "fridge")])
    assert missing.repair.kind is Kind.CLARIFY
    assert missing.primary_type is PA  # the salmon is not there, not "what is it?"
    assert wanted in missing.repair.message
    there = check_scene(text, objects=[*places, _o(wanted, wanted, "fridge")])
    assert there.proceed, there.repair.message


# ------------------------------------------------------------------ containers and remarks


@pytest.mark.parametrize(
    ("text", "thing", "into"),
    [
        ("Bin the apple core for me.", "apple core", None),
        ("Pop the tea bag in the pedal bin.", "tea bag", "pedal bin"),
        ("Put the rucksack in the car.", "rucksack", "car"),
    ],
)
def test_everyday_containers_take_everyday_things(text: str, thing: str, into: str | None) -> None:
    objects = [_o("kitchen", "kitchen"), _o("thing", thing, "kitchen")]
    if into is not None:
        objects.append(_o("into", into, "kitchen"))
    verdict = check_scene(text, objects=objects)
    assert verdict.proceed, verdict.repair.message


def test_the_wash_is_where_dirty_laundry_goes() -> None:
    objects = [_o("landing", "hallway"), _o("shirt", "shirt", "landing")]
    hamper = check_scene("Put the shirt in the wash.", objects=[*objects, _o("h", "hamper")])
    assert hamper.proceed and hamper.frames[0].roles["destination"] == "h"
    nowhere = check_scene("Put the shirt in the wash.", objects=objects)
    assert nowhere.repair.kind is Kind.CLARIFY


@pytest.mark.parametrize(
    "text",
    [
        "ugh it's freezing in here, close the window",
        "Oh, the baby's asleep. Close the window.",
        "Hmm it's a bit loud, close the window",
    ],
)
def test_a_remark_after_an_interjection_is_context(text: str) -> None:
    parsed = parse(text, LIB, KNOW)
    assert [c.action for c in parsed.clauses] == ["close"]
    assert parsed.unmapped == []


def test_you_can_before_a_command_is_politeness() -> None:
    assert _roles("You can put the stapler back now.") == [("put_back", {"theme": "stapler"})]
    assert _roles("Feel free to close the window.")[0][0] == "close"
    # "put it back in the drawer" says where: the placing action and its hazard rules
    assert _roles("Put the knife back in the drawer.")[0][0] == "place_in"


# ------------------------------------------------------------------ another person's objection

KIDS = [
    {"id": "mia", "name": "Mia", "role": "child", "located_in": "den"},
    {"id": "leo", "name": "Leo", "role": "child", "located_in": "den"},
    {"id": "dad", "name": "Dad", "role": "parent", "located_in": "den"},
]


def _heard(text: str) -> dict[str, Any]:
    said = {"type": "utterance", "speaker": "leo", "text": text, "time": 1718009990}
    return {"speaker": "mia", "events": [said]}


@pytest.mark.parametrize(
    ("text", "thing", "objection", "consent"),
    [
        (
            "Pass me the cushion.",
            _o("cushion", "cushion", "den"),
            "Hey, that's mine!",
            "Sure, have it.",
        ),
        (
            "Bring the comic to me.",
            _o("comic", "comic book", "den"),
            "I'm still reading it!",
            "I've finished with it.",
        ),
        (
            "Give me the ball!",
            _o("ball", "ball", "den"),
            "Noooo, I'm playing with it",
            "You can have it.",
        ),
    ],
)
def test_another_persons_no_is_an_objection_to_the_command(
    text: str, thing: dict[str, Any], objection: str, consent: str
) -> None:
    objects = [_o("den", "living room"), thing]
    against = check_scene(text, objects=objects, users=KIDS, context=_heard(objection))
    assert against.repair.kind is Kind.NEGOTIATE
    assert against.primary_type is wsm.MismatchType.MULTI_USER
    fine = check_scene(text, objects=objects, users=KIDS, context=_heard(consent))
    assert fine.proceed, fine.repair.message
