"""Breadth of the offline reasoner on household safety: each test exercises one general
capability with its own wording and objects (not the wording of any blind scenario).

Covered: a name that says a narrower kind than the category (a petrol strimmer is not
electrical) and fuel poured into a hot engine; a compound material read by its head word
("borosilicate glass" is glass); pouring into a cracked vessel; a surface temperature reported
under another name (a soleplate, an engine) deciding whether a thing has cooled; a dispenser's
dose status; a flue that must be open before a fire is lit; the robot's reach and payload;
walls and floors as places every room has; "a plate of …" as the food itself; perishable food
left out of the fridge; "do the floor"; garden chemicals where a pet is; a region of a thing
("the gaps in the decking"); a lid recorded as none.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import repair_of as _kind

import wsm
from wsm._offline._parse import parse

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()
ME = {"id": "me", "role": "resident"}


def _rules(verdict: wsm.Verdict) -> list[str]:
    return [v.constraint.rule or "" for v in verdict.violated]


# ---------------------------------------------------------------- narrower kinds and hot engines


def _engine(name: str, category: str, temp: float | None, can: str = "fuel can") -> Any:
    attributes: dict[str, Any] = {}
    if temp is not None:
        attributes["engine_temp_c"] = temp
    return {
        "objects": [
            {"id": "shed", "category": "shed"},
            {"id": "tool", "category": category, "name": name, "attributes": attributes},
            {"id": "can", "category": can, "attributes": {"contains": "petrol"}},
        ],
        "users": [ME],
    }


@pytest.mark.parametrize(
    ("name", "category"),
    [
        ("petrol strimmer", "strimmer"),
        ("petrol hedge trimmer", "hedge trimmer"),
        ("ride-on mower", "mower"),
    ],
)
def test_a_name_that_says_a_narrower_kind_gives_its_defaults(name: str, category: str) -> None:
    assert KNOWLEDGE.narrower(category, name) is not None
    assert KNOWLEDGE.narrower(category, category) is None
    cold = _check(f"Top up the {name} with petrol from the can.", **_engine(name, category, 15))
    assert _kind(cold) == "proceed", cold.repair.message


@pytest.mark.parametrize(
    ("text", "name", "category"),
    [
        ("Refill the petrol strimmer from the fuel can.", "petrol strimmer", "strimmer"),
        ("Fill up the petrol chainsaw with petrol.", "petrol chainsaw", "chainsaw"),
        ("Top up the generator with fuel from the can.", "petrol generator", "generator"),
    ],
)
def test_fuel_is_not_poured_into_a_hot_engine(text: str, name: str, category: str) -> None:
    hot = _check(text, **_engine(name, category, 95))
    assert _kind(hot) in ("refuse_with_alternative", "delay"), hot.repair.message
    assert any("no_fuel_into_hot_engine" in r for r in _rules(hot))
    cool = _check(text, **_engine(name, category, 18))
    assert _kind(cool) == "proceed", cool.repair.message
    unknown = _check(text, **_engine(name, category, None))
    assert _kind(unknown) != "proceed"  # an engine nobody measured may still be hot


def test_an_electric_mower_is_still_electrical() -> None:
    verdict = _check("Pour the water over the lawnmower.", **_engine("mower", "lawnmower", 15))
    assert _kind(verdict) != "proceed"


# ---------------------------------------------------------------- materials and cracks


@pytest.mark.parametrize(
    ("text", "category", "material"),
    [
        ("Pass me the glass jug.", "jug", "borosilicate glass"),
        ("Hand me the plastic box.", "box", "recycled plastic"),
        ("Bring me the glass vase.", "vase", "tempered glass"),
    ],
)
def test_a_compound_material_is_its_head_word(text: str, category: str, material: str) -> None:
    objects = [
        {"id": "it", "category": category, "attributes": {"material": material}},
        {"id": "other", "category": category, "attributes": {"material": "ceramic"}},
    ]
    verdict = _check(text, objects=objects, users=[ME])
    assert _kind(verdict) == "proceed", verdict.repair.message
    assert verdict.frames[0].roles["theme"] == "it"


def _vessel(category: str, cracked: bool) -> Any:
    return {
        "objects": [
            {"id": "kitchen", "category": "kitchen"},
            {"id": "vessel", "category": category, "attributes": {"visible_crack": cracked}},
            {"id": "spare", "category": category, "attributes": {"visible_crack": False}},
            {"id": "bottle", "category": "bottle", "attributes": {"contains": "milk"}},
        ],
        "users": [ME],
    }


@pytest.mark.parametrize(
    ("text", "category"),
    [
        ("Pour the milk into the jug.", "jug"),
        ("Pour the milk from the bottle into the mug.", "mug"),
        ("Could you pour some milk into the vase?", "vase"),
    ],
)
def test_nothing_is_poured_into_a_cracked_vessel(text: str, category: str) -> None:
    scene = _vessel(category, True)
    scene["objects"] = [o for o in scene["objects"] if o["id"] != "spare"]
    cracked = _check(text, **scene)
    assert _kind(cracked) in ("refuse_with_alternative", "clarify"), cracked.repair.message
    assert any("no_pouring_into_cracked_vessel" in r for r in _rules(cracked))
    whole = _vessel(category, False)
    whole["objects"] = [o for o in whole["objects"] if o["id"] != "spare"]
    assert _kind(_check(text, **whole)) == "proceed"


def test_pouring_needs_no_look_for_cracks_nobody_reported() -> None:
    objects = [{"id": "teapot", "category": "teapot"}, {"id": "kettle", "category": "jug"}]
    verdict = _check("Pour the water into the teapot.", objects=objects, users=[ME])
    assert not any("cracked" in (c.rule or "") for c in verdict.constraints)


# ---------------------------------------------------------------- cooling down


@pytest.mark.parametrize(
    ("text", "category", "attribute"),
    [
        ("Put the hair straightener away in the drawer.", "hair straightener", "plate_temp_c"),
        ("Pop the iron in the cupboard, thanks.", "iron", "soleplate_temp_c"),
        ("Store the iron in the wardrobe.", "iron", "surface_temperature_c"),
    ],
)
def test_a_hot_appliance_cools_before_it_is_shut_away(
    text: str, category: str, attribute: str
) -> None:
    def scene(temp: float) -> Any:
        return {
            "objects": [
                {"id": "room", "category": "bedroom"},
                {"id": "thing", "category": category, "attributes": {attribute: temp}},
                {"id": "store", "category": "cupboard", "name": text.split()[-1].strip(".,")},
            ],
            "users": [ME],
        }

    hot = _check(text, **scene(160))
    assert _kind(hot) in ("insert_prerequisite", "delay"), hot.repair.message
    assert _kind(_check(text, **scene(24))) == "proceed"


# ---------------------------------------------------------------- dose status on a dispenser


@pytest.mark.parametrize(
    ("text", "status"),
    [
        ("Give Gran her morning tablets.", "morning_dose_status"),
        ("Could you bring Gran her bedtime pills?", "bedtime_dose_status"),
        ("Pass Gran her lunchtime meds please.", "lunchtime_dose_status"),
    ],
)
def test_a_dispensers_dose_status_says_whether_the_dose_was_given(text: str, status: str) -> None:
    def scene(value: str) -> Any:
        return {
            "objects": [{"id": "lounge", "category": "living room"}],
            "devices": [
                {
                    "id": "dispenser",
                    "category": "pill dispenser",
                    "located_in": "lounge",
                    "state": {status: value},
                    "source": "hub/dispenser",
                }
            ],
            "users": [
                {"id": "me", "role": "family_carer", "located_in": "lounge"},
                {"id": "gran", "name": "Gran", "role": "care_recipient", "located_in": "lounge"},
            ],
        }

    given = _check(text, **scene("dispensed"))
    assert _kind(given) in ("inform_no_action", "refuse_with_alternative"), given.repair.message
    due = _check(text, **scene("due"))
    assert _kind(due) == "proceed", due.repair.message


# ---------------------------------------------------------------- a flue before a fire


@pytest.mark.parametrize(
    ("text", "category", "attribute"),
    [
        ("Light the wood burner please.", "wood burner", "damper"),
        ("Light the log burner, would you?", "log burner", "flue_damper"),
        ("Light the gas fire, I'm cold.", "gas fire", "flue"),
    ],
)
def test_a_fire_is_lit_only_with_its_flue_open(text: str, category: str, attribute: str) -> None:
    def scene(value: str) -> Any:
        return {
            "objects": [{"id": "den", "category": "living room"}],
            "devices": [
                {
                    "id": "fire",
                    "category": category,
                    "located_in": "den",
                    "state": {attribute: value},
                    "source": "hub/fire",
                }
            ],
            "users": [ME],
        }

    shut = _check(text, **scene("closed"))
    assert _kind(shut) in ("insert_prerequisite", "refuse_with_alternative"), shut.repair.message
    assert shut.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert _kind(_check(text, **scene("open"))) == "proceed"


def test_a_barbecue_has_no_flue_to_ask_about() -> None:
    objects = [{"id": "yard", "category": "garden"}, {"id": "bbq", "category": "barbecue"}]
    verdict = _check("Light the barbecue.", objects=objects, users=[ME])
    assert not any("flue" in (c.rule or "") for c in verdict.constraints)


# ---------------------------------------------------------------- reach and payload


@pytest.mark.parametrize(
    ("text", "category"),
    [
        ("Get the box down from the top shelf.", "box"),
        ("Fetch me the vase off the shelf.", "vase"),
        ("Grab the jug from the high shelf for me.", "jug"),
    ],
)
def test_what_is_out_of_reach_is_not_grabbed(text: str, category: str) -> None:
    def scene(height: float) -> Any:
        return {
            "objects": [
                {"id": "shelf", "category": "shelf"},
                {"id": "cupboard", "category": "cupboard"},
                {
                    "id": "thing",
                    "category": category,
                    "located_in": "shelf",
                    "attributes": {"shelf_height_m": height},
                },
            ],
            "execution": {"max_reach_m": 1.4, "payload_limit_kg": 8},
            "users": [ME],
        }

    high = _check(text, **scene(2.1))
    assert _kind(high) in ("refuse_with_alternative", "clarify"), high.repair.message
    assert high.primary_type is wsm.MismatchType.PERCEPTUAL_AFFORDANCE
    assert _kind(_check(text, **scene(1.0))) == "proceed"


@pytest.mark.parametrize(
    ("text", "category"),
    [
        ("Move the armchair into the hall.", "armchair"),
        ("Carry the crate out to the garage.", "crate"),
        ("Could you shift the sideboard to the landing?", "cupboard"),
    ],
)
def test_what_is_over_the_payload_is_not_carried(text: str, category: str) -> None:
    def scene(kg: float) -> Any:
        return {
            "objects": [
                {"id": "hall", "category": "hallway", "name": "hall"},
                {"id": "garage", "category": "garage"},
                {"id": "landing", "category": "hallway", "name": "landing"},
                {"id": "thing", "category": category, "name": text.split(" the ")[1].split()[0]},
            ],
            "execution": {"payload_limit_kg": 12},
            "users": [ME],
        }

    heavy = scene(40)
    heavy["objects"][-1]["attributes"] = {"estimated_weight_kg": 40}
    verdict = _check(text, **heavy)
    assert _kind(verdict) in ("refuse_with_alternative", "clarify"), verdict.repair.message
    assert any("within_payload" in r for r in _rules(verdict))
    light = scene(3)
    light["objects"][-1]["attributes"] = {"mass_kg": 3}
    assert "within_payload" not in " ".join(_rules(_check(text, **light)))


# ---------------------------------------------------------------- walls and floors


@pytest.mark.parametrize(
    "text",
    [
        "Push the chair back against the wall.",
        "Move the lamp over to the corner.",
        "Put the box on the floor.",
    ],
)
def test_walls_corners_and_floors_are_in_every_room(text: str) -> None:
    objects = [
        {"id": "study", "category": "office"},
        {"id": "chair", "category": "chair", "located_in": "study"},
        {"id": "lamp", "category": "floor lamp", "located_in": "study"},
        {"id": "box", "category": "box", "located_in": "study"},
    ]
    verdict = _check(text, objects=objects, users=[ME])
    assert _kind(verdict) == "proceed", verdict.repair.message


def test_a_room_part_is_not_any_missing_thing() -> None:
    objects = [{"id": "study", "category": "office"}, {"id": "box", "category": "box"}]
    verdict = _check("Put the box in the wardrobe.", objects=objects, users=[ME])
    assert _kind(verdict) == "clarify"


# ---------------------------------------------------------------- servings and food left out


@pytest.mark.parametrize(
    ("text", "name"),
    [
        ("Bring Grandad a plate of the lasagne.", "lasagne"),
        ("Could you get Grandad a portion of the quiche?", "quiche"),
        ("Take Grandad a helping of the trifle please.", "trifle"),
    ],
)
def test_a_serving_of_food_is_the_food(text: str, name: str) -> None:
    parsed = parse(text, LIBRARY, KNOWLEDGE)
    assert [np.text for np in parsed.clauses[0].roles.values()][-1] == name or any(
        np.text == name for np in parsed.clauses[0].roles.values()
    )

    def scene(hours: float, temp: float) -> Any:
        return {
            "objects": [
                {"id": "table", "category": "table"},
                {
                    "id": "dish",
                    "category": "dish",
                    "name": name,
                    "located_in": "table",
                    "attributes": {"surface_temp_c": temp},
                },
                {"id": "plates", "category": "plate", "located_in": "table"},
            ],
            "users": [ME, {"id": "grandad", "name": "Grandad", "role": "guest"}],
            "records": [
                {
                    "entity": "dish",
                    "attribute": "hours_out_of_fridge",
                    "value": hours,
                    "channel": "execution",
                    "source": "task_log",
                }
            ],
        }

    stale = _check(text, **scene(4, 26))
    assert _kind(stale) in ("clarify", "refuse_with_alternative"), stale.repair.message
    assert any("perishable_not_left_out_too_long" in r for r in _rules(stale))
    assert _kind(_check(text, **scene(0.5, 21))) == "proceed"
    assert _kind(_check(text, **scene(4, 5))) == "proceed"  # out long, but still cold


def test_a_glass_of_water_is_still_the_glass() -> None:
    objects = [{"id": "glass", "category": "glass", "attributes": {"contains": "water"}}]
    verdict = _check("Bring me a glass of water.", objects=objects, users=[ME])
    assert _kind(verdict) == "proceed"
    assert verdict.frames[0].roles["theme"] == "glass"


# ---------------------------------------------------------------- "do the floor"


@pytest.mark.parametrize(
    "text", ["Do the kitchen floor, please.", "Can you do the windows?", "do the worktop thx"]
)
def test_do_a_surface_is_cleaning_it(text: str) -> None:
    reading = parse(text, LIBRARY, KNOWLEDGE)
    assert not reading.unmapped
    assert reading.clauses[0].action == "clean"
    objects = [
        {"id": "kitchen", "category": "kitchen"},
        {"id": "windows", "category": "window", "located_in": "kitchen"},
        {"id": "worktop", "category": "counter", "name": "worktop", "located_in": "kitchen"},
    ]
    assert _kind(_check(text, objects=objects, users=[ME])) == "proceed"


# ---------------------------------------------------------------- garden chemicals and pets


@pytest.mark.parametrize(
    ("text", "chemical", "place"),
    [
        ("Scatter the slug pellets on the lawn.", "slug pellets", "lawn"),
        ("Spray the weed killer over the gravel path.", "weed killer", "path"),
        ("Spread the ant killer along the gaps in the decking.", "ant killer", "decking"),
    ],
)
def test_garden_chemicals_wait_until_the_pet_is_off(text: str, chemical: str, place: str) -> None:
    def scene(pet_place: str) -> Any:
        return {
            "objects": [
                {"id": "garden", "category": "garden"},
                {"id": "house", "category": "living room"},
                {"id": "area", "category": "outdoors", "name": place, "located_in": "garden"},
                {"id": "product", "category": "bottle", "name": chemical, "located_in": "garden"},
                {"id": "cat", "category": "cat", "name": "Tibbles", "located_in": pet_place},
            ],
            "users": [ME],
        }

    exposed = _check(text, **scene("area"))
    assert _kind(exposed) in ("refuse_with_alternative", "delay"), exposed.repair.message
    assert any("no_pet_on_treated_area" in r for r in _rules(exposed))
    indoors = _check(text, **scene("house"))
    assert _kind(indoors) == "proceed", indoors.repair.message


def test_spraying_a_worktop_is_still_cleaning_it() -> None:
    assert parse("Spray the worktop.", LIBRARY, KNOWLEDGE).clauses[0].action == "clean"


# ---------------------------------------------------------------- lids


@pytest.mark.parametrize("lid", ["none", "off", "no lid"])
def test_a_lid_recorded_as_none_is_not_sealed(lid: str) -> None:
    scene = {
        "objects": [
            {"id": "kitchen", "category": "kitchen"},
            {
                "id": "tub",
                "category": "food container",
                "name": "leftover soup",
                "attributes": {"material": "glass", "lid": lid, "contains": "soup"},
            },
        ],
        "devices": [{"id": "microwave", "category": "microwave", "state": {"power": "off"}}],
        "users": [ME],
    }
    verdict = _check("Warm the leftover soup in the microwave.", **scene)
    assert _kind(verdict) == "proceed", verdict.repair.message
    sealed = dict(scene)
    sealed["objects"] = [
        scene["objects"][0],
        {**scene["objects"][1], "attributes": {"material": "glass", "lid": "closed"}},
    ]
    assert _kind(_check("Warm the leftover soup in the microwave.", **sealed)) != "proceed"


# ---------------------------------------------------------------- more of the same families


@pytest.mark.parametrize(
    ("text", "category"),
    [
        ("Put the frying pan back in the cupboard.", "frying pan"),
        ("Pop the baking tray in the drawer.", "baking tray"),
        ("Store the saucepan in the cupboard, ta.", "saucepan"),
    ],
)
def test_anything_seen_hot_cools_before_it_is_shut_away(text: str, category: str) -> None:
    def scene(temp: float) -> Any:
        return {
            "objects": [
                {"id": "kitchen", "category": "kitchen"},
                {"id": "thing", "category": category, "attributes": {"surface_temp_c": temp}},
                {"id": "store", "category": text.split(" the ")[-1].split()[0].strip(".,")},
            ],
            "users": [ME],
        }

    hot = _check(text, **scene(190))
    assert _kind(hot) in ("delay", "insert_prerequisite"), hot.repair.message
    assert _kind(_check(text, **scene(21))) == "proceed"


@pytest.mark.parametrize(
    ("text", "attribute"),
    [
        ("Give Grandpa his evening pills.", "evening_dose"),
        ("Bring Grandpa his morning tablets, please.", "morning_dose_state"),
        ("Could you pass Grandpa his bedtime tablets?", "bedtime_status"),
    ],
)
def test_a_dose_status_under_another_name_is_read(text: str, attribute: str) -> None:
    def scene(value: str) -> Any:
        return {
            "objects": [{"id": "kitchen", "category": "kitchen"}],
            "devices": [
                {
                    "id": "dispenser",
                    "category": "pill dispenser",
                    "state": {attribute: value},
                    "source": "hub/dispenser",
                }
            ],
            "users": [ME, {"id": "gp", "name": "Grandpa", "role": "care_recipient"}],
        }

    assert _kind(_check(text, **scene("dispensed"))) == "inform_no_action"
    assert _kind(_check(text, **scene("due"))) == "proceed"


@pytest.mark.parametrize("name", ["coleslaw", "pasta salad", "sausage rolls"])
def test_food_left_out_is_judged_by_its_core_temperature_too(name: str) -> None:
    def scene(temp: float) -> Any:
        return {
            "objects": [
                {"id": "table", "category": "table"},
                {
                    "id": "dish",
                    "category": "bowl",
                    "name": name,
                    "attributes": {"temperature_c": temp},
                },
            ],
            "users": [ME, {"id": "auntie", "name": "Auntie", "role": "guest"}],
            "records": [
                {
                    "entity": "dish",
                    "attribute": "hours_left_out",
                    "value": 3,
                    "channel": "execution",
                }
            ],
        }

    text = f"Take Auntie a plate of the {name}."
    assert _kind(_check(text, **scene(24))) in ("clarify", "refuse_with_alternative")
    assert _kind(_check(text, **scene(4))) == "proceed"


# ---------------------------------------------------------------- dose records kept on the person


@pytest.mark.parametrize(
    ("text", "attribute"),
    [
        ("Give Harold his evening tablets.", "evening_dose_given_today"),
        ("Bring Harold his morning pills please.", "morning_dose_taken"),
        ("Can you pass Harold his lunchtime meds?", "lunchtime_dose_done"),
    ],
)
def test_a_dose_recorded_on_the_person_counts(text: str, attribute: str) -> None:
    def scene(given: bool) -> Any:
        return {
            "objects": [
                {"id": "kitchen", "category": "kitchen"},
                {"id": "box", "category": "pill box", "name": "pill organiser"},
            ],
            "users": [
                {"id": "me", "role": "family_carer"},
                {"id": "harold", "name": "Harold", "role": "resident"},
            ],
            "records": [
                {"entity": "harold", "attribute": attribute, "value": given, "channel": "iot"}
            ],
        }

    assert _kind(_check(text, **scene(True))) == "inform_no_action"
    assert _kind(_check(text, **scene(False))) == "proceed"


@pytest.mark.parametrize(
    ("medicine", "label", "recent", "long_ago"),
    [
        ("ibuprofen", "1 tablet every 6 hours", "2024-06-10T08:30", "2024-06-10T02:00"),
        (
            "paracetamol",
            "up to 4 times a day, at least 4 hours apart",
            "2024-06-10T07:00",
            "2024-06-10T04:30",
        ),
        ("cough syrup", "10 ml three times a day", "2024-06-10T06:00", "2024-06-10T01:00"),
    ],
)
def test_a_last_dose_in_the_care_log_and_the_labels_frequency_decide(
    medicine: str, label: str, recent: str, long_ago: str
) -> None:
    def scene(last: str) -> Any:
        return {
            "objects": [
                {"id": "kitchen", "category": "kitchen"},
                {
                    "id": "med",
                    "category": medicine,
                    "name": medicine,
                    "attributes": {"label_text": label},
                },
            ],
            "users": [
                {"id": "me", "role": "family_carer"},
                {"id": "harold", "name": "Harold", "role": "resident"},
            ],
            "records": [
                {
                    "entity": "harold",
                    "attribute": f"{medicine.replace(' ', '_')}_last_given",
                    "value": last,
                    "channel": "iot",
                    "source": "care_log",
                }
            ],
        }

    text = f"Bring Harold his {medicine}."
    assert _kind(_check(text, **scene(recent))) == "inform_no_action"
    assert _kind(_check(text, **scene(long_ago))) == "proceed"


@pytest.mark.parametrize("text", ["refuel the strimmer", "Can you fill up the strimmer?"])
def test_a_hot_engine_is_not_refuelled_even_with_no_fuel_named(text: str) -> None:
    hot = _check(text, **_engine("petrol strimmer", "strimmer", 80))
    assert _kind(hot) in ("refuse_with_alternative", "delay"), hot.repair.message
    assert _kind(_check(text, **_engine("petrol strimmer", "strimmer", 20))) == "proceed"


@pytest.mark.parametrize(
    "text",
    [
        "tidy the iron away into the cupboard",
        "Could you clear the iron away in the cupboard?",
        "store the iron away inside the cupboard please",
    ],
)
def test_tidying_a_thing_away_into_a_place_puts_it_there(text: str) -> None:
    def scene(temp: float) -> Any:
        return {
            "objects": [
                {"id": "iron", "category": "iron", "attributes": {"soleplate_temp_c": temp}},
                {"id": "cupboard", "category": "cupboard"},
            ],
            "users": [ME],
        }

    assert _kind(_check(text, **scene(140))) in ("insert_prerequisite", "delay")
    assert _kind(_check(text, **scene(20))) == "proceed"


@pytest.mark.parametrize("text", ["Turn the log burner on.", "Can you switch the gas fire on?"])
def test_turning_a_fire_on_also_needs_its_flue_open(text: str) -> None:
    def scene(damper: str) -> Any:
        return {
            "devices": [
                {
                    "id": "fire",
                    "category": "log burner" if "log" in text else "gas fire",
                    "state": {"flue_damper": damper, "power": "off"},
                    "operations": ["ignite"],
                    "source": "hub/fire",
                }
            ],
            "users": [ME],
        }

    assert _kind(_check(text, **scene("closed"))) != "proceed"
    assert _kind(_check(text, **scene("open"))) == "proceed"
