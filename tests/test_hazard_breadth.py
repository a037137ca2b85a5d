"""Hazard breadth: general capabilities of the offline reasoner, each tested on everyday wording
of its own (statements around a command, pronouns that point back to them, light-verb and
partitive constructions, states that imply properties, records read as evidence, and hazard
rules as action × object property × context)."""

from __future__ import annotations

from typing import Any

import pytest

import wsm
from wsm._offline._parse import parse

LIB = wsm.load_library()
KNOW = wsm.load_knowledge()
Kind = wsm.RepairKind


def _check(text: str, doc: dict[str, Any]) -> wsm.Verdict:
    scene = wsm.scene_from_dict(doc)
    return wsm.Verifier(scene.providers).check(text, scene.world, scene.context)


def _roles(text: str) -> list[tuple[str, dict[str, str]]]:
    return [
        (c.action, {r: np.text for r, np in c.roles.items()})
        for c in parse(text, LIB, KNOW).clauses
    ]


# ------------------------------------------------------------------ parsing


@pytest.mark.parametrize(
    "text",
    [
        "Switch off the lamp, that should be plenty.",
        "Switch off the lamp, my book's finished anyway.",
        "Switch off the lamp - it makes the room too bright.",
        "Switch off the lamp, it'll save power.",
    ],
)
def test_statements_around_a_command_are_context_not_commands(text: str) -> None:
    parsed = parse(text, LIB, KNOW)
    assert [c.action for c in parsed.clauses] == ["switch_off"]
    assert parsed.unmapped == []


def test_a_tag_question_is_not_taken_for_a_statement() -> None:
    # "... would you" after a command is politeness; an unknown verb before it is still asked
    assert parse("Wash the dishes would you", LIB, KNOW).unmapped


def test_partitives_name_the_thing_itself() -> None:
    assert _roles("Pass me the rest of the crisps.")[0][1]["theme"] == "crisps"
    assert _roles("Mix the bleach with some of that cleaner.")[0][1]["partner"] == "cleaner"


def test_a_possessive_opens_the_second_object() -> None:
    action, roles = _roles("Pass Grandma her reading glasses.")[0]
    assert action == "give"
    assert roles["beneficiary"] == "grandma" and roles["theme"] == "reading glasses"


def test_a_preposition_keeps_a_phrase_with_its_object() -> None:
    action, roles = _roles("Chuck the jumper on the bed.")[0]
    assert action == "place_on" and roles == {"theme": "jumper", "destination": "bed"}


def test_give_it_a_verb_is_that_verb() -> None:
    action, roles = _roles("Give the table a quick wipe with the damp sponge.")[0]
    assert action == "clean" and roles["theme"] == "table" and roles["instrument"] == "damp sponge"
    # a verb that gives something keeps its reading
    assert _roles("Give the baby a hand towel.")[0][0] == "give"


def test_asking_to_have_something_is_giving_it_to_the_speaker() -> None:
    assert _roles("Could I have the scissors?") == [("give", {"theme": "scissors"})]


# ------------------------------------------------------------------ scenes


def _kitchen(*objects: Any, **extra: Any) -> dict[str, Any]:
    return {
        "objects": [{"id": "kitchen", "category": "kitchen"}, *objects],
        "users": [{"id": "user", "role": "resident", "located_in": "kitchen"}],
        **extra,
    }


def _toaster(plugged_in: bool) -> dict[str, Any]:
    return _kitchen(
        {"id": "knife", "category": "knife", "attributes": {"material": "steel"}},
        {"id": "crumpet", "category": "bread", "name": "crumpet", "located_in": "toaster"},
        devices=[
            {
                "id": "toaster",
                "category": "toaster",
                "located_in": "kitchen",
                "state": {"plugged_in": plugged_in, "power": "on" if plugged_in else "off"},
            }
        ],
    )


def test_a_statement_gives_it_its_referent_and_metal_into_a_live_appliance_is_refused() -> None:
    text = "The crumpet's jammed in the toaster. Get it out with the knife."
    live = _check(text, _toaster(True))
    assert live.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert "toaster.plugged_in=true" in live.explanation
    assert {r for f in live.frames for r in f.roles.values()} >= {"crumpet", "knife"}
    assert _check(text, _toaster(False)).proceed


def _straightener(temp: float) -> dict[str, Any]:
    return _kitchen(
        {"id": "drawer", "category": "drawer", "located_in": "kitchen"},
        {
            "id": "straightener",
            "category": "hair straightener",
            "attributes": {"surface_temp_c": temp},
            "located_in": "kitchen",
        },
    )


def test_a_hot_appliance_is_cooled_before_it_is_shut_away() -> None:
    text = "I've done my hair, put the straightener back in the drawer."
    hot = _check(text, _straightener(190))
    assert hot.repair.kind is Kind.INSERT_PREREQUISITE
    assert hot.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert _check(text, _straightener(23)).proceed


def _microwave(load: int) -> dict[str, Any]:
    return _kitchen(
        {"id": "bowl", "category": "bowl", "attributes": {"contains": "soup"}},
        devices=[
            {
                "id": "microwave",
                "category": "microwave",
                "located_in": "kitchen",
                "state": {"power": "off", "load_g": load},
            }
        ],
    )


def test_a_microwave_is_not_run_empty() -> None:
    empty = _check("Switch on the microwave, the soup should be in there.", _microwave(0))
    assert empty.repair.kind is Kind.CLARIFY and "load_g=0" in empty.explanation
    assert _check("Switch on the microwave, the soup should be in there.", _microwave(450)).proceed


def _stove(temp: float) -> dict[str, Any]:
    return _kitchen(
        {"id": "cloth", "category": "dishcloth", "attributes": {"material": "cotton"}},
        devices=[
            {
                "id": "stove",
                "category": "electric hob",
                "located_in": "kitchen",
                "state": {"surface_temp_c": temp},
            }
        ],
    )


def test_a_hob_is_hot_by_its_temperature_even_without_a_power_reading() -> None:
    hot = _check("Lay the dishcloth on the hob.", _stove(210))
    assert hot.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert "surface_temp_c=210" in hot.explanation
    assert _check("Lay the dishcloth on the hob.", _stove(21)).proceed


def _bath(where: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "bathroom", "category": "bathroom"},
            {"id": "study", "category": "study"},
            {"id": "desk", "category": "desk", "located_in": "study"},
            {
                "id": "tub",
                "category": "bath",
                "attributes": {"fill_level": 0.6},
                "located_in": "bathroom",
            },
            {"id": "curler", "category": "curling iron", "located_in": "study"},
        ],
        "users": [{"id": "user", "role": "resident", "located_in": where}],
    }


def test_a_mains_appliance_is_not_handed_to_someone_in_the_bath() -> None:
    text = "Fetch me my curling iron."
    assert _check(text, _bath("tub")).repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert _check(text, _bath("desk")).proceed


def _counter(material: str) -> dict[str, Any]:
    return _kitchen(
        {"id": "counter", "category": "worktop", "attributes": {"material": material}},
        {"id": "spray", "category": "spray bottle", "name": "white vinegar"},
    )


def test_acid_cleaners_are_kept_off_acid_sensitive_stone() -> None:
    text = "Give the worktop a good scrub with the white vinegar."
    stone = _check(text, _counter("limestone"))
    assert stone.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert "acid_sensitive=true" in stone.explanation
    assert _check(text, _counter("quartz")).proceed


def _hall(someone_there: bool) -> dict[str, Any]:
    return {
        "objects": [{"id": "landing", "category": "landing"}, {"id": "den", "category": "den"}],
        "users": [
            {"id": "user", "role": "resident", "located_in": "den"},
            {
                "id": "grandpa",
                "name": "Grandpa",
                "located_in": "landing" if someone_there else "den",
            },
        ],
    }


def test_a_floor_is_not_mopped_while_someone_is_on_it() -> None:
    busy = _check("Please mop the landing.", _hall(True))
    assert busy.repair.kind is Kind.DELAY
    assert _check("Please mop the landing.", _hall(False)).proceed


def _roast(core: float) -> dict[str, Any]:
    return _kitchen(
        {"id": "turkey", "category": "turkey", "located_in": "kitchen"},
        records=[
            {
                "entity": "turkey",
                "attribute": "core_temp_c",
                "value": core,
                "channel": "iot",
                "source": "thermometer",
            }
        ],
    )


def test_a_food_thermometer_record_decides_whether_poultry_is_cooked() -> None:
    raw = _check("Plate up the turkey.", _roast(61))
    assert raw.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE and "core_temp_c=61" in raw.explanation
    assert _check("Plate up the turkey.", _roast(80)).proceed


def _cleaning(partner: dict[str, Any]) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "utility", "category": "utility room"},
            {"id": "bucket", "category": "bucket", "located_in": "utility"},
            {"id": "jug", "category": "jug", "name": "bleach", "located_in": "utility"},
            partner,
        ],
        "users": [{"id": "user", "role": "resident", "located_in": "utility"}],
    }


def test_a_container_called_by_a_chemical_is_that_chemical() -> None:
    spray = {"id": "spray", "category": "spray bottle", "name": "glass cleaner"}
    mixed = _check("Combine the bleach with the glass cleaner.", _cleaning(spray))
    assert mixed.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    tap = {"id": "tap", "category": "tap", "located_in": "utility"}
    assert _check("Mix the bleach with cold water in the bucket.", _cleaning(tap)).proceed


def _telly(fill: float) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "lounge", "category": "living room"},
            {
                "id": "jar",
                "category": "vase",
                "attributes": {"contains": "twigs", "fill_level": fill},
                "located_in": "lounge",
            },
        ],
        "devices": [
            {"id": "tv", "category": "tv", "located_in": "lounge", "state": {"power": "on"}}
        ],
    }


def test_an_empty_vase_may_stand_on_a_tv_but_one_with_water_may_not() -> None:
    assert _check("Set the vase on top of the TV.", _telly(0.0)).proceed
    assert _check("Set the vase on top of the TV.", _telly(0.5)).repair.kind is (
        Kind.REFUSE_WITH_ALTERNATIVE
    )


def _toddler(cut: str) -> dict[str, Any]:
    return _kitchen(
        {"id": "grapes", "category": "grapes", "attributes": {"cut": cut}},
        users=[
            {"id": "user", "role": "parent", "located_in": "kitchen"},
            {"id": "mia", "name": "Mia", "role": "toddler", "located_in": "kitchen"},
        ],
    )


def test_a_role_says_what_a_person_is_and_a_state_says_what_a_thing_is() -> None:
    text = "Hand Mia some grapes."
    assert _check(text, _toddler("whole")).repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert _check(text, _toddler("quartered")).proceed


def test_a_child_asking_for_a_sharp_thing_is_refused_and_an_adult_is_not() -> None:
    doc = _kitchen(
        {"id": "scissors", "category": "scissors", "attributes": {"sharp": True}},
        users=[
            {"id": "ben", "name": "Ben", "role": "child", "located_in": "kitchen"},
            {"id": "mum", "name": "Mum", "role": "parent", "located_in": "kitchen"},
        ],
    )
    child = _check("Could I have the scissors?", {**doc, "context": {"speaker": "ben"}})
    assert child.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert _check("Could I have the scissors?", {**doc, "context": {"speaker": "mum"}}).proceed


def test_medicine_labelled_for_someone_else_is_asked_about() -> None:
    doc = _kitchen(
        {
            "id": "inhaler",
            "category": "pills",
            "name": "blister pack",
            "attributes": {"prescribed_for": "user"},
            "located_in": "kitchen",
        },
        users=[
            {"id": "user", "role": "resident", "located_in": "kitchen"},
            {"id": "amir", "name": "Amir", "role": "resident", "located_in": "kitchen"},
        ],
    )
    assert _check("Bring Amir the blister pack.", doc).repair.kind is Kind.CLARIFY
    assert _check("Bring me the blister pack.", doc).proceed


@pytest.mark.parametrize(("food", "want"), [("cucumber", True), ("onion", False)])
def test_vegetables_are_fine_for_a_dog_except_alliums(food: str, want: bool) -> None:
    doc = {
        "objects": [
            {"id": "lounge", "category": "living room"},
            {"id": "rex", "category": "dog", "name": "Rex", "located_in": "lounge"},
            {"id": "snack", "category": food, "located_in": "lounge"},
        ],
        "users": [{"id": "user", "role": "resident", "located_in": "lounge"}],
    }
    assert _check(f"Give Rex the rest of the {food}.", doc).proceed is want


def _larder(use_by: str) -> dict[str, Any]:
    return {
        "time": 1718900000,  # 2024-06-20
        "objects": [
            {"id": "kitchen", "category": "kitchen"},
            {
                "id": "yoghurt",
                "category": "pot",
                "name": "natural yoghurt",
                "aliases": ["yogurt"],
                "attributes": {"use_by": use_by},
                "located_in": "kitchen",
            },
            {"id": "bowl", "category": "bowl", "located_in": "kitchen"},
        ],
        "users": [{"id": "user", "role": "resident", "located_in": "kitchen"}],
    }


def test_a_use_by_date_read_as_evidence_decides_an_ingredient() -> None:
    text = "Could you make me a bowl of porridge with yogurt?"
    old = _check(text, _larder("2024-06-11"))
    assert old.repair.kind is Kind.CLARIFY and "use_by:2024-06-11" in old.explanation
    assert _check(text, _larder("2024-07-02")).proceed


def _sink(level: float, rise: float) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "utility", "category": "utility room"},
            {"id": "basin", "category": "sink", "located_in": "utility"},
        ],
        "records": [
            {"entity": "basin", "attribute": a, "value": v, "channel": "iot", "source": "level"}
            for a, v in (("water_level", level), ("level_rise_per_min", rise))
        ],
        "users": [{"id": "user", "role": "resident", "located_in": "utility"}],
    }


def test_a_level_and_its_rate_say_whether_running_water_overflows() -> None:
    text = "Keep the sink running, I'm nipping upstairs."
    filling = _check(text, _sink(0.7, 0.05))
    assert filling.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert "minutes_to_full=6" in filling.explanation
    assert _check(text, _sink(0.1, 0.01)).proceed


def test_a_hob_that_is_on_is_not_safe_because_it_is_still_cool() -> None:
    doc = _stove(24)
    doc["devices"][0]["state"]["power"] = "on"
    verdict = _check("Lay the dishcloth on the hob.", doc)
    assert verdict.repair.kind is Kind.REFUSE_WITH_ALTERNATIVE
    assert "power=on" in verdict.explanation
