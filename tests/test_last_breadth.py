"""Breadth of the offline reasoner from a fifth blind set: each test exercises one general
capability with its own wording (not the wording of any blind scenario).

Covered: a named subject before a contracted verb ("Pepper's been …") and "her" meaning that
pet, a broader alias that names the thing itself rather than its contents, a title's full stop
("Mrs. Ade") that does not end the sentence, closing thanks, a pronoun's particle ("bring it
over"), taking a load out of a machine that is still running, "run" for starting a machine,
and a size word that is part of an object's own name.
"""

from __future__ import annotations

from typing import Any

from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

import wsm

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()
ME = {"id": "me", "role": "resident", "located_in": "room"}
ROOM = {"id": "room", "category": "kitchen"}


def test_a_pet_named_before_a_contracted_verb_is_who_her_means() -> None:
    cat = {"id": "pepper", "category": "cat", "name": "Pepper", "kind": "animal"}
    treat = {"id": "t1", "category": "chocolate", "aliases": ["snack"], "located_in": "room"}
    verdict = _check(
        "Pepper's been waiting ages - hand her the snack.",
        objects=[ROOM, {**cat, "located_in": "room"}, treat],
        users=[ME],
    )
    assert verdict.frames[0].roles["beneficiary"] == "pepper"
    assert _kind(verdict) == "refuse_with_alternative"


def test_a_broader_alias_names_the_thing_not_what_it_holds() -> None:
    dog = {"id": "rex", "category": "dog", "name": "Rex", "kind": "animal", "located_in": "room"}
    raisins = {"id": "r1", "category": "grapes", "aliases": ["fruit"], "located_in": "room"}
    verdict = _check("Give Rex the fruit.", objects=[ROOM, dog, raisins], users=[ME])
    assert _kind(verdict) == "refuse_with_alternative"


def test_a_title_does_not_end_the_sentence_and_thanks_is_no_command() -> None:
    assert _reading("It's nearly time for Mrs. Ade's tea - bring it to her. Thanks a lot!") == [
        ("give", {"theme": "it", "beneficiary": "her"})
    ]


def test_a_pronouns_particle_is_not_part_of_the_thing() -> None:
    assert _reading("pick up the basket and bring it over to the sofa")[-1][1]["theme"] == "it"


def test_a_load_is_not_taken_from_a_machine_still_running() -> None:
    def scene(running: bool) -> dict[str, Any]:
        dryer = {
            "id": "dryer",
            "category": "tumble dryer",
            "located_in": "room",
            "state": {"running": running, "remaining_min": 25 if running else 0},
            "operations": ["start", "stop"],
            "source": "hub/dryer",
        }
        socks = {"id": "socks", "category": "socks", "located_in": "dryer"}
        return {"objects": [ROOM, socks], "devices": [dryer], "users": [ME]}

    said = "Could you take the socks out of the dryer?"
    assert _kind(_check(said, **scene(True))) == "delay"
    assert _check(said, **scene(False)).proceed


def test_run_starts_a_machine() -> None:
    assert _reading("run the dishwasher") == [("switch_on", {"theme": "dishwasher"})]


def test_a_size_word_in_an_objects_own_name_is_not_checked() -> None:
    stool = {"id": "s1", "category": "stool", "name": "big stool", "located_in": "room"}
    assert _check("Bring me the big stool.", objects=[ROOM, stool], users=[ME]).proceed


def test_a_computer_handed_to_a_child_is_not_asked_about_as_food() -> None:
    kid = {"id": "kid", "role": "child", "located_in": "room", "attributes": {"age": 8}}
    laptop = {"id": "l1", "category": "ipad", "name": "family ipad", "located_in": "room"}
    verdict = _check(
        "Pass me the ipad.", objects=[ROOM, laptop], users=[kid], context={"speaker": "kid"}
    )
    assert verdict.proceed, verdict.repair
