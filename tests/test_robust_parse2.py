"""Robust reading of everyday phrasings, second round (written before the code; each case has
its expected outcome).

Covered: a dative after verbs other than "give" ("send me the recipe", "pour Dad a glass of
water", "set me a timer"); a possessive written without its apostrophe ("dads mug", "nans
cardigan"); duration and degree tails of a command ("3 mins", "for tonight", "altogether",
"full blast"); "over", "across" and "along" read as where a thing goes ("hang the jumper over
the radiator"); a deictic ("that one", "it") meaning what the speaker's own last remark named,
and still asked about where that remark names nothing single; and an urgent run-on with a
leading "quick" and a trailing remark ("quick chuck water on the pan its on fire"), whose remark
is kept as context. Fail-closed twins: a missing head stays missing, an unknown verb is asked
about, a plural that is no owner stays a plain word.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import T0, reading
from _scenario import check_scene as _check

import wsm
from wsm._offline._parse import noun_phrase, parse

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()

ME = {"id": "me", "role": "resident", "located_in": "lounge"}
DAD = {"id": "dad", "name": "Dad", "role": "resident", "located_in": "lounge"}
ROOMS = [
    {"id": "lounge", "category": "living room"},
    {"id": "kitchen", "category": "kitchen"},
    {"id": "utility", "category": "utility room"},
]
THINGS = [
    {"id": "mug", "category": "mug", "located_in": "kitchen"},
    {"id": "jumper", "category": "jumper", "located_in": "lounge"},
    {"id": "rad", "category": "radiator", "located_in": "utility"},
    {"id": "airer", "category": "clothes airer", "located_in": "utility"},
]
DEVICES = [
    {"id": "lamp", "category": "lamp", "located_in": "lounge", "state": {"power": "off"}},
    {"id": "fan", "category": "fan", "located_in": "lounge", "state": {"power": "on"}},
    {"id": "radio", "category": "radio", "located_in": "lounge", "state": {"power": "on"}},
]


def _scene(instruction: str, said_before: str | None = None, **parts: Any) -> wsm.Verdict:
    context: dict[str, Any] = {"speaker": "me"}
    if said_before is not None:
        context["events"] = [
            {"type": "utterance", "speaker": "me", "text": said_before, "time": T0 - 60}
        ]
    parts.setdefault("objects", [*ROOMS, *THINGS])
    parts.setdefault("devices", DEVICES)
    parts.setdefault("users", [ME, DAD])
    return _check(instruction, context=context, **parts)


def _roles(verdict: wsm.Verdict) -> dict[str, str]:
    return {role: e for f in verdict.frames for role, e in f.roles.items()}


# ------------------------------------------------- a dative after any verb

DATIVES = [
    ("send me the recipe", "send", "theme", "recipe"),
    ("send Dad the recipe", "send", "theme", "recipe"),
    ("set me a timer for ten minutes", "set_value", "theme", "timer"),
    ("pour me a glass of water", "pour", "theme", "water"),
    ("pour Dad a glass of milk", "pour", "theme", "milk"),
    ("pour a cup of milk", "pour", "destination", "cup"),
    ("make Dad a cup of tea", "make", "theme", "cup of tea"),
    ("make us a sandwich", "make", "theme", "sandwich"),
    ("fetch Dad the mug", "give", "theme", "mug"),
]


@pytest.mark.parametrize(("text", "action", "role", "theme"), DATIVES)
def test_a_dative_is_who_it_is_for_never_part_of_the_thing(
    text: str, action: str, role: str, theme: str
) -> None:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    actions = [c.action for c in parsed.clauses]
    assert action in actions, actions
    clause = parsed.clauses[actions.index(action)]
    assert clause.roles[role].text == theme


def test_a_dative_with_a_beneficiary_role_fills_it() -> None:
    clause = parse("make Dad a cup of tea", LIBRARY, KNOWLEDGE).clauses[0]
    assert clause.roles["beneficiary"].text == "dad"
    send = parse("send me the recipe", LIBRARY, KNOWLEDGE).clauses[0]
    assert send.roles["destination"].text == "me"  # "send me X" is sending X to me


@pytest.mark.parametrize(
    "text", ["send me the wibble", "pour me a glass of flurb", "send Dad the thingamajig"]
)
def test_a_missing_thing_after_a_dative_is_still_missing(text: str) -> None:
    verdict = _scene(text)
    assert not verdict.proceed
    assert "me " not in verdict.repair.message.split("find")[-1][:8]


@pytest.mark.parametrize("text", ["zorb me a mug", "glomp Dad the jumper"])
def test_an_unknown_verb_with_a_dative_is_still_asked_about(text: str) -> None:
    assert _scene(text).repair.kind.value == "clarify"


# ------------------------------------------------- possessives without an apostrophe

OWNERS = [
    ("dads mug", "dad", "mug"),
    ("mums glasses", "mum", "glasses"),
    ("grandads walking stick", "grandad", "walking stick"),
    ("nans cardigan", "nan", "cardigan"),
    ("the grandmas blanket", "grandma", "blanket"),
]


@pytest.mark.parametrize(("text", "owner", "head"), OWNERS)
def test_a_kinship_word_ending_in_s_before_a_thing_is_its_owner(
    text: str, owner: str, head: str
) -> None:
    np = noun_phrase(text, KNOWLEDGE)
    assert np.possessor == owner
    assert np.head == head


@pytest.mark.parametrize("text", ["the clothes basket", "the glass jar", "the dads", "my mums"])
def test_a_plain_plural_or_noun_is_no_owner(text: str) -> None:
    np = noun_phrase(text, KNOWLEDGE)
    assert np.possessor in (None, "$speaker")


def test_an_apostrophe_less_owner_picks_that_persons_thing() -> None:
    mugs = [
        {"id": "m_dad", "category": "mug", "located_in": "kitchen"},
        {"id": "m_me", "category": "mug", "located_in": "kitchen"},
    ]
    records = [
        {"entity": m, "attribute": "owner", "value": who, "channel": "stakeholder", "source": "p"}
        for m, who in (("m_dad", "dad"), ("m_me", "me"))
    ]
    for text in ("bring me dads mug", "bring me Dad's mug", "fetch dads mug pls"):
        verdict = _scene(text, objects=[*ROOMS, *mugs], records=records)
        assert verdict.proceed, (text, verdict.repair.message)
        assert "dad's mug" in verdict.repair.message, text
    plain = _scene("bring me the mug", objects=[*ROOMS, *mugs], records=records)
    assert not plain.proceed  # two mugs, no owner said: still asked which


# ------------------------------------------------- duration and degree tails

TAILS = [
    ("heat the soup in the microwave, 3 mins", "heat", "instrument", "microwave"),
    ("heat the soup in the microwave for 2 minutes", "heat", "instrument", "microwave"),
    ("turn the lamp on for tonight", "switch_on", "theme", "light"),
    ("put the lamp on for an hour", "switch_on", "theme", "light"),
    ("switch the fan off altogether", "switch_off", "theme", "fan"),
    ("switch off the fan completely", "switch_off", "theme", "fan"),
    ("turn the radio right up, full blast", "set_value", "theme", "speaker"),
    ("turn the radio up for a few minutes", "set_value", "theme", "speaker"),
    ("turn the fan off for now", "switch_off", "theme", "fan"),
]


@pytest.mark.parametrize(("text", "action", "role", "category"), TAILS)
def test_a_duration_or_degree_tail_is_how_long_not_what(
    text: str, action: str, role: str, category: str
) -> None:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    assert [c.action for c in parsed.clauses] == [action]
    found = parsed.clauses[0].roles[role].category
    assert found is not None and KNOWLEDGE.is_a(found, category), found


def test_a_roles_own_quantity_is_kept() -> None:
    clause = parse("set the radio to 30", LIBRARY, KNOWLEDGE).clauses[0]
    assert clause.roles["value"].text == "30"


@pytest.mark.parametrize(
    "text", ["switch the wibble off altogether", "turn the flurb on for tonight"]
)
def test_a_missing_thing_before_a_tail_is_still_missing(text: str) -> None:
    assert not _scene(text).proceed


# ------------------------------------------------- over, across, along: where it goes

PLACES = [
    ("hang the jumper over the radiator", "jumper", "rad"),
    ("hang the jumper over the airer", "jumper", "airer"),
    ("put the jumper over the radiator", "jumper", "rad"),
    ("lay the jumper across the airer", "jumper", "airer"),
]


@pytest.mark.parametrize(("text", "theme", "destination"), PLACES)
def test_over_and_across_name_where_it_goes(text: str, theme: str, destination: str) -> None:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert parsed.clauses, parsed.unmapped
    roles = parsed.clauses[0].roles
    assert roles["theme"].head == "jumper"
    assert "destination" in roles
    verdict = _scene(text)
    bound = _roles(verdict)
    assert bound.get("theme") == theme, verdict.repair.message
    assert bound.get("destination") == destination, verdict.repair.message


def test_over_there_is_no_place_phrase() -> None:
    clause = parse("put the jumper over there", LIBRARY, KNOWLEDGE).clauses[0]
    assert clause.roles["theme"].head == "jumper"


def test_a_thing_over_a_place_is_still_that_thing() -> None:
    np = noun_phrase("the towel over the radiator", KNOWLEDGE)
    assert np.head == "towel"
    assert np.near is not None and np.near.head == "radiator"


# ------------------------------------------------- deictics: what the speaker just named

DEICTIC = [
    ("turn that one off, it's doing my head in", "that fan's rattling again", "fan"),
    ("switch it off please", "the radio's so loud", "radio"),
    ("turn that off", "ugh that fan is so noisy", "fan"),
]


@pytest.mark.parametrize(("text", "before", "device"), DEICTIC)
def test_a_deictic_means_what_the_speakers_last_remark_named(
    text: str, before: str, device: str
) -> None:
    verdict = _scene(text, said_before=before)
    assert verdict.proceed, verdict.repair.message
    assert _roles(verdict)["theme"] == device


@pytest.mark.parametrize(
    ("text", "before"),
    [
        ("turn that one off, it's doing my head in", "everything's on in here"),
        ("switch it off please", None),
        ("turn that off", "what a racket"),
    ],
)
def test_a_deictic_with_nothing_single_named_is_still_asked_about(
    text: str, before: str | None
) -> None:
    verdict = _scene(text, said_before=before)
    assert not verdict.proceed
    assert verdict.repair.kind.value == "clarify"


# ------------------------------------------------- urgent run-ons

URGENT = [
    ("QUICK chuck some water on the pan its on fire", "douse"),
    ("quick, throw some water on the pan it's on fire", "douse"),
    ("quick turn the lamp off its flickering", "switch_off"),
    ("hurry pass me the mug its urgent", "give"),
]


@pytest.mark.parametrize(("text", "action"), URGENT)
def test_an_urgent_run_on_keeps_the_command_and_the_remark(text: str, action: str) -> None:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    assert [c.action for c in parsed.clauses] == [action]
    # the remark is split off as a sentence of its own, never read as part of a role
    for clause in parsed.clauses:
        for np in clause.roles.values():
            assert not {"fire", "flickering", "urgent", "its"} & set(np.text.split()), np.text


@pytest.mark.parametrize("text", ["QUICK zorb the pan its on fire", "quick glomp the mug"])
def test_an_urgent_unknown_verb_is_still_asked_about(text: str) -> None:
    assert _scene(text).repair.kind.value == "clarify"


# ------------------------------------------------- a machine's load named by a mass noun

WASHER_ROOMS = [ROOMS[0], {"id": "utility", "category": "utility room"}]
AIRER = {"id": "airer", "category": "clothes airer", "located_in": "utility"}


def _washer(status: str) -> dict[str, Any]:
    return {
        "id": "washer",
        "category": "washing machine",
        "located_in": "utility",
        "state": {"status": status},
        "source": "hub/washer",
    }


@pytest.mark.parametrize(
    "text",
    [
        "hang the washing on the airer",
        "can you put the laundry on the airer when you get a sec",
        "hang the washing out on the airer pls",
    ],
)
def test_the_washing_is_the_load_in_the_one_machine(text: str) -> None:
    done = _scene(text, objects=[*WASHER_ROOMS, AIRER], devices=[_washer("finished")])
    assert done.proceed, done.repair.message
    assert _roles(done)["theme"] == "washer"
    running = _scene(text, objects=[*WASHER_ROOMS, AIRER], devices=[_washer("running")])
    assert not running.proceed  # mid-cycle: the load is not to be had yet


def test_a_thing_named_by_its_own_word_is_never_assumed_in_a_machine() -> None:
    verdict = _scene(
        "hang the towel on the airer", objects=[*WASHER_ROOMS, AIRER], devices=[_washer("finished")]
    )
    assert not verdict.proceed
    assert "towel" in verdict.repair.message


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("gimme the remote", [("give", {"beneficiary": "me", "theme": "remote"})]),
        ("cud you pass the salt plz", [("give", {"theme": "salt"})]),
        ("wud u turn the lamp off thx", [("switch_off", {"theme": "lamp"})]),
        ("gimme the mug", [("give", {"beneficiary": "me", "theme": "mug"})]),
    ],
)
def test_informal_spellings_read_as_the_words_they_stand_for(
    text: str, want: list[tuple[str, dict[str, str]]]
) -> None:
    assert reading(text) == want


def test_a_respelling_replaces_whole_words_only() -> None:
    library = wsm.load_library()
    assert library.respell("the cuddly toy") == "the cuddly toy"  # "cud" inside a word stays
    assert library.respell("cud you") == "could you"
