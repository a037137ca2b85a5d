"""Robust reading of everyday phrasings: noun phrases that run on into trailing words, and
remarks said beside a command (written before the code; each case has its expected outcome).

Covered: trailing manner and time modifiers of a command ("quickly", "till 5", "in a bit",
"when you get a sec"), run-on remarks after a noun phrase ("the mug pls i need a drink"),
deictic tails ("bring it out here"), a name followed by a filler; restrictions that must keep
working (colour, size, place, owner); heads that are genuinely absent (still reported missing,
never bound to something else); remarks with a subject and a verb ("plates are piling up",
"2 mins is fine"), interjections ("brr in here"), a topic before a dash ("the old milk - bin
it"), exclamations and interjections ("what a day", "sorry"); pieces of nothing but fillers
("…, would you asap"), serial verbs ("go and get it"), a verb phrase's own "for me" kept under
a trailing modifier, remarks after a command that are no antecedents, long padding that stays
unread; and imperatives with unknown verbs, which are still asked about.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check

import wsm
from wsm._offline._parse import parse

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()

ME = {"id": "me", "role": "resident", "located_in": "lounge"}
ANN = {"id": "ann", "name": "Ann", "role": "resident", "located_in": "kitchen"}
ROOMS = [
    {"id": "lounge", "category": "living room"},
    {"id": "kitchen", "category": "kitchen"},
]
THINGS = [
    {"id": "mug", "category": "mug", "located_in": "kitchen"},
    {"id": "remote", "category": "remote", "located_in": "lounge"},
    {"id": "book", "category": "book", "located_in": "lounge"},
    {"id": "towel", "category": "towel", "located_in": "kitchen"},
    {"id": "ted", "category": "toy", "name": "Big Ted", "located_in": "lounge"},
]
DEVICES = [
    {
        "id": "lamp",
        "category": "lamp",
        "located_in": "lounge",
        "state": {"power": "off"},
        "source": "hub/lamp",
    },
]


def _scene(instruction: str, objects: list[dict[str, Any]] | None = None) -> wsm.Verdict:
    return _check(
        instruction,
        objects=[*ROOMS, *(THINGS if objects is None else objects)],
        devices=DEVICES,
        users=[ME, ANN],
    )


def _roles(verdict: wsm.Verdict) -> dict[str, str]:
    return {role: e for f in verdict.frames for role, e in f.roles.items()}


# ------------------------------------------------- trailing words after the noun phrase

TRAILING = [
    ("Bring me the mug pls i need a drink", "mug"),
    ("pass me the remote quickly", "remote"),
    ("grab the towel real quick", "towel"),
    ("hand me the book when you get a sec", "book"),
    ("could you fetch the mug in a bit", "mug"),
    ("bring the towel out here", "towel"),
    ("bring the book over here please", "book"),
    ("pass me the remote asap, ta", "remote"),
    ("get me the mug straight away", "mug"),
    ("fetch me big ted lol", "ted"),
    ("bring me big ted quickly x", "ted"),
    ("bring me the book i wanna read it", "book"),
    ("pass the remote when you can", "remote"),
    ("grab me the towel if you don't mind", "towel"),
]


@pytest.mark.parametrize(("text", "theme"), TRAILING)
def test_trailing_words_do_not_hide_the_thing(text: str, theme: str) -> None:
    verdict = _scene(text)
    assert verdict.proceed, verdict.repair.message
    assert _roles(verdict)["theme"] == theme


SWITCHED = [
    "turn on the lamp till 10",
    "switch the lamp on until 11pm",
    "put the lamp on quickly",
    "turn the lamp on in a minute",
    "switch on the lamp when you get a chance",
    "turn the lamp on for a bit",
    "could you turn on the lamp later",
]


@pytest.mark.parametrize("text", SWITCHED)
def test_time_and_manner_modifiers_of_a_command_are_split_off(text: str) -> None:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    assert [c.action for c in parsed.clauses] == ["switch_on"]
    assert parsed.clauses[0].roles["theme"].category == "light"
    verdict = _scene(text)
    assert verdict.proceed, verdict.repair.message
    assert _roles(verdict)["theme"] == "lamp"


def test_a_pronoun_with_a_deictic_tail_is_the_thing_before() -> None:
    verdict = _scene("grab the towel from the kitchen and bring it out here")
    assert verdict.proceed, verdict.repair.message
    assert {f.roles.get("theme") for f in verdict.frames} == {"towel"}


# ------------------------------------------------- restrictions still restrict

MUGS = [
    {
        "id": "red_mug",
        "category": "mug",
        "located_in": "kitchen",
        "attributes": {"color": "red", "capacity_l": 0.5},
    },
    {
        "id": "blue_mug",
        "category": "mug",
        "located_in": "lounge",
        "attributes": {"color": "blue", "capacity_l": 0.2},
    },
]
RESTRICTED = [
    ("bring me the red mug quickly", "red_mug"),
    ("pass me the blue mug pls i want a tea", "blue_mug"),
    ("get the mug from the kitchen asap", "red_mug"),
    ("grab the mug in the lounge when you get a sec", "blue_mug"),
    ("fetch the big mug real quick", "red_mug"),
    ("bring me the small mug in a bit", "blue_mug"),
]


@pytest.mark.parametrize(("text", "theme"), RESTRICTED)
def test_restrictions_keep_working_with_a_trailing_tail(text: str, theme: str) -> None:
    verdict = _scene(text, MUGS)
    assert verdict.proceed, verdict.repair.message
    assert _roles(verdict)["theme"] == theme


@pytest.mark.parametrize(
    "text", ["bring me the mug quickly", "pass me the mug pls i need a drink", "fetch the mug asap"]
)
def test_an_ambiguous_thing_with_a_tail_is_still_asked_about(text: str) -> None:
    verdict = _scene(text, MUGS)
    assert verdict.repair.kind.value == "clarify"
    assert "which" in (verdict.repair.question or "").lower()


def test_an_owner_restricts_with_a_tail() -> None:
    mugs = [
        {"id": "m_ann", "category": "mug", "located_in": "kitchen"},
        {"id": "m_me", "category": "mug", "located_in": "kitchen"},
    ]
    records = [
        {"entity": m, "attribute": "owner", "value": who, "channel": "stakeholder", "source": "p"}
        for m, who in (("m_ann", "ann"), ("m_me", "me"))
    ]
    plain, tailed = (
        _check(text, objects=[*ROOMS, *mugs], users=[ME, ANN], records=records)
        for text in ("bring me Ann's mug", "bring me Ann's mug quickly")
    )
    assert tailed.proceed, tailed.repair.message
    assert tailed.repair.message == plain.repair.message
    assert "ann's mug" in tailed.repair.message


# ------------------------------------------------- the head must still be there

ABSENT = [
    ("bring me the scissors pls i need them", "scissors"),
    ("pass me the torch quickly", "torch"),
    ("fetch the charger when you get a sec", "charger"),
    ("bring me the wibble asap", "wibble"),
    ("grab the mug thingamajig pls", "thingamajig"),
    ("hand me the mug holder quickly", "holder"),
]


@pytest.mark.parametrize(("text", "word"), ABSENT)
def test_a_missing_head_is_still_reported_missing(text: str, word: str) -> None:
    verdict = _scene(text)
    assert not verdict.proceed
    assert word in verdict.repair.message.lower()


def test_a_known_head_missing_is_named_without_its_tail() -> None:
    verdict = _scene("bring me the scissors quickly i need to cut something")
    assert not verdict.proceed
    assert "scissors" in verdict.repair.message
    assert "quickly" not in verdict.repair.message


# ------------------------------------------------- remarks beside a command

REMARKS = [
    "Could you turn on the lamp? Books are everywhere.",
    "Turn the lamp on, papers are all over the floor",
    "Pass me the remote, the telly's so loud",
    "brr in here, bring me the towel",
    "hmm, pass me the book",
    "Grab the towel, towels are getting low",
    "Bring me the mug, 5 mins is plenty",
    "turn on the lamp, shelves are dusty",
    "Fetch the book. Bedtime stories are her favourite.",
    "Pass me the remote. The match has started!",
    "pass me the book, sorry",
    "Grab the towel. Oops.",
    "bring me the mug, what a day",
    "turn the lamp on, long week",
    "Pass me the remote, the film starts soon",
    "Bring me the book, mums on her way",
    "fetch the towel, ugh so tired",
]


@pytest.mark.parametrize("text", REMARKS)
def test_a_remark_beside_a_clear_command_is_context(text: str) -> None:
    verdict = _scene(text)
    assert verdict.proceed, verdict.repair.message


def test_a_topic_before_a_dash_is_what_it_means() -> None:
    verdict = _scene("The towel in the kitchen - can you bring it to me?")
    assert verdict.proceed, verdict.repair.message
    assert _roles(verdict)["theme"] == "towel"
    alone = _scene("The towel in the kitchen.")
    assert not alone.proceed  # a bare noun phrase asks nothing: never a silent proceed


UNKNOWN_IMPERATIVES = [
    "zorb the mug for me",
    "Pass me the remote and frobnicate the lamp",
    "glomp the book",
    "turn on the lamp, then zhuzh the towel",
    "brr, yeet the book",
    "hmm wibble the remote",
    "pass me the remote, zorb",
    "Grab the towel. Sorry, frobnicate it.",
    "turn on the lamp, what a day, glomp the mug",
]


@pytest.mark.parametrize("text", UNKNOWN_IMPERATIVES)
def test_an_imperative_with_an_unknown_verb_is_still_asked_about(text: str) -> None:
    verdict = _scene(text)
    assert not verdict.proceed
    assert verdict.repair.kind.value == "clarify"


@pytest.mark.parametrize(
    "piece",
    [
        "plates are piling up",
        "the air's so dry in there",
        "2 mins is fine",
        "kids have gone to bed",
        "brr in here",
        "dinner was lovely",
    ],
)
def test_remarks_are_not_unmapped(piece: str) -> None:
    parsed = parse(f"pass me the book. {piece}", LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    assert [c.action for c in parsed.clauses] == ["give"]


# ------------------------------------------------- fillers after the command, serial verbs

FILLER_PIECES = [
    "Pass me the remote, would you when you get a sec",
    "Turn on the lamp, please asap",
    "Bring me the book, love x",
    "Grab the towel. When you get a chance.",
    "pass me the remote, cheers lol",
    "go and get the book",
    "come and grab the towel for me",
    "nip and fetch the mug, would you",
]


@pytest.mark.parametrize("text", FILLER_PIECES)
def test_a_piece_of_nothing_but_fillers_or_a_serial_verb_is_no_command(text: str) -> None:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert not parsed.unmapped, parsed.unmapped
    assert len(parsed.clauses) == 1
    assert _scene(text).proceed


@pytest.mark.parametrize(
    "text", ["go and zorb the book", "come and frobnicate the mug", "go and, er, wibble the lamp"]
)
def test_a_serial_verb_before_an_unknown_verb_is_still_asked_about(text: str) -> None:
    assert _scene(text).repair.kind.value == "clarify"


def test_a_verb_phrases_own_for_survives_a_trailing_modifier() -> None:
    plain = parse("open the door for me", LIBRARY, KNOWLEDGE).clauses[0]
    for tail in ("quickly", "pls", "x", "when you get a sec"):
        reading = parse(f"open the door for me {tail}", LIBRARY, KNOWLEDGE).clauses
        assert [c.action for c in reading] == [plain.action], tail
        assert {r: np.text for r, np in reading[0].roles.items()} == {
            r: np.text for r, np in plain.roles.items()
        }


def test_a_remark_after_the_command_is_no_antecedent() -> None:
    # "the place" is no thing a pronoun could mean, and a remark said after the command is not
    # what its "that" points back to: with nothing attended, "that" is still asked about
    for text in ("chuck that in the bin, the place is a mess", "bin that. Plates are piling up."):
        parsed = parse(text, LIBRARY, KNOWLEDGE)
        assert all(m.head not in ("place", "plate", "plates") for m in parsed.mentions), text


def test_long_padding_is_no_trailing_remark() -> None:
    # a remark is short: a flood of fillers after the thing is not cut away, so it fails closed
    assert not _scene("fetch the mug " + "lol " * 40).proceed
    assert _scene("fetch the mug lol lol").proceed
