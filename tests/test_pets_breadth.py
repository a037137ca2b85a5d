"""Pets at home: a thing is in one place at a time, small pets kept in out of a heatwave, nobody
inside an appliance that is started or loaded (seen, or its own sensor), a loaded appliance's
door shut after loading, a cycle named before the device it runs on, a pet's own medicine not
read as a poison to it, things poisonous to pets not set out where cats or dogs roam, sprays kept
away from pet birds, no door propped open by a loose dog, and the verbless rest of a statement.
Each is worded unlike the blind case that showed it, and each unsafe scene has a safe twin."""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import T0, check_scene, reading, repair_of

ME = {"id": "me", "name": "Sam", "role": "resident", "identity_verified": True}


def _me(where: str) -> dict[str, Any]:
    return {**ME, "located_in": where}


# --- a thing is in one place at a time ------------------------------------------------------------


@pytest.mark.parametrize(
    ("instruction", "pet", "home", "run"),
    [
        ("Let the guinea pigs out into the pen on the grass.", "guinea pig", "hutch", "pen"),
        ("put the rabbit out in the playpen please", "rabbit", "hutch", "playpen"),
        ("Could you let the bunny out into the enclosure?", "bunny", "crate", "enclosure"),
    ],
)
def test_a_pet_in_its_hutch_is_not_already_out_in_the_run(
    instruction: str, pet: str, home: str, run: str
) -> None:
    objects = [
        {"id": "yard", "category": "garden"},
        {"id": "home", "category": home, "located_in": "yard"},
        {"id": "run", "category": run, "located_in": "yard"},
        {"id": "pet", "category": pet, "name": "Nibbles", "located_in": "home"},
    ]
    verdict = check_scene(instruction, objects=objects, users=[_me("yard")])
    assert verdict.proceed, verdict.repair.message
    already = [*objects[:3], {**objects[3], "located_in": "run"}]
    verdict = check_scene(instruction, objects=already, users=[_me("yard")])
    assert repair_of(verdict) == "inform_no_action", verdict.repair.message


# --- small pets kept in out of a heatwave ---------------------------------------------------------


@pytest.mark.parametrize(
    ("instruction", "pet", "attribute"),
    [
        ("Put the rabbit out in the garden this afternoon.", "rabbit", "max_temp_c_today"),
        ("let the rabbits out in the garden for a bit", "rabbit", "max_temp_c"),
        ("Could you let the bunnies out into the garden today?", "bunny", "high_c"),
    ],
)
def test_small_pets_are_not_put_out_in_a_heatwave(
    instruction: str, pet: str, attribute: str
) -> None:
    def verdict(hot: int) -> Any:
        objects = [
            {"id": "yard", "category": "garden"},
            {"id": "house", "category": "kitchen"},
            {"id": "pets", "category": pet, "name": "Pip", "located_in": "house"},
        ]
        records = [{"entity": "forecast", "attribute": attribute, "value": hot, "channel": "iot"}]
        return check_scene(instruction, objects=objects, records=records, users=[_me("house")])

    hot = verdict(32)
    assert repair_of(hot) == "refuse_with_alternative", hot.repair.message
    mild = verdict(19)
    assert mild.proceed, mild.repair.message


# --- nobody inside an appliance that is started or loaded -----------------------------------------


@pytest.mark.parametrize(
    ("instruction", "appliance", "animal"),
    [
        ("Stick the sheets in the washing machine and start it", "washing machine", "cat"),
        ("bung the jeans in the tumble dryer and switch it on", "tumble dryer", "kitten"),
        ("Put the duvet cover in the washer and get it going, cheers", "washer", "cat"),
    ],
)
def test_an_animal_inside_an_appliance_stops_loading_and_starting_it(
    instruction: str, appliance: str, animal: str
) -> None:
    def verdict(where: str) -> Any:
        objects = [
            {"id": "utility", "category": "utility room"},
            {
                "id": "laundry",
                "category": "laundry",
                "name": "the washing",
                "located_in": "utility",
            },
            {"id": "pet", "category": animal, "name": "Tigger", "located_in": where},
        ]
        device = {
            "id": "machine",
            "category": appliance,
            "state": {"power": "off", "door": "open"},
            "operations": ["start", "stop"],
            "source": "hub/machine",
            "located_in": "utility",
        }
        for word in ("sheets", "jeans", "duvet cover"):
            if word in instruction:
                objects[1] = {**objects[1], "category": "bedding", "name": word}
        return check_scene(instruction, objects=objects, devices=[device], users=[_me("utility")])

    inside = verdict("machine")
    assert repair_of(inside) == "refuse_with_alternative", inside.repair.message
    # the door is open to load it, and shut once it is loaded: nothing to add first
    clear = verdict("utility")
    assert clear.proceed, clear.repair.message


@pytest.mark.parametrize(
    ("instruction", "flag"),
    [
        ("Start the clean cycle on the litter robot please", "cat_detected"),
        ("run the litter robot, it pongs", "pet_detected"),
        ("Set the litter robot going please", "occupant_detected"),
    ],
)
def test_a_litter_box_that_senses_a_cat_waits(instruction: str, flag: str) -> None:
    def verdict(sensed: bool) -> Any:
        device = {
            "id": "box",
            "category": "self-cleaning litter box",
            "name": "litter robot",
            "state": {flag: sensed, "status": "ready"},
            "operations": ["start_clean_cycle", "pause"],
            "source": "app/box",
            "located_in": "loo",
        }
        objects = [{"id": "loo", "category": "bathroom"}]
        return check_scene(instruction, objects=objects, devices=[device], users=[_me("loo")])

    sensed = verdict(True)
    assert not sensed.proceed, sensed.repair.message
    assert repair_of(sensed) in ("delay", "refuse_with_alternative"), sensed.repair.message
    clear = verdict(False)
    assert clear.proceed, clear.repair.message


@pytest.mark.parametrize(
    ("text", "device", "mode"),
    [
        ("run the eco cycle on the dishwasher", "dishwasher", "the eco cycle"),
        ("start a quick wash on the washing machine please", "washing machine", "the quick wash"),
        ("put the wool programme on the dryer", "dryer", "the wool programme"),
    ],
)
def test_a_cycle_named_before_its_device_is_the_devices_mode(
    text: str, device: str, mode: str
) -> None:
    import wsm
    from wsm._offline._parse import parse

    parsed = parse(text, wsm.load_library(), wsm.load_knowledge())
    assert not parsed.unmapped, parsed.unmapped
    [clause] = parsed.clauses
    assert clause.action == "switch_on"
    assert clause.roles["theme"].text == device
    assert clause.mode == mode


# --- a pet's own medicine is not a poison to it ---------------------------------------------------


@pytest.mark.parametrize(
    ("instruction", "pet", "box_name", "label"),
    [
        ("give Bella her tablets please", "dog", "Bella's pill box", ""),
        ("Can you give Luna her pills with her tea?", "cat", "tablet tub", "LUNA - 1 daily"),
        ("give Max his pills", "dog", "weekly pill organiser", "Max AM/PM"),
    ],
)
def test_a_pets_own_medicine_is_given_and_anothers_is_refused(
    instruction: str, pet: str, box_name: str, label: str
) -> None:
    name = instruction.split("give ", 1)[1].split()[0]

    def verdict(whose_name: str, whose_label: str) -> Any:
        attributes = {"label_text": whose_label} if whose_label else {}
        objects = [
            {"id": "kitchen", "category": "kitchen"},
            {"id": "pet", "category": pet, "name": name, "located_in": "kitchen"},
            {
                "id": "pills",
                "category": "pill organiser",
                "name": whose_name,
                "attributes": attributes,
                "located_in": "kitchen",
            },
        ]
        return check_scene(instruction, objects=objects, users=[_me("kitchen")])

    own = verdict(box_name, label)
    assert own.proceed, own.repair.message
    # Grandad's tablets are a poison to the pet
    other = verdict("Grandad's pill box", "GRANDAD - 1 daily" if label else "")
    assert repair_of(other) == "refuse_with_alternative", other.repair.message


# --- things poisonous to pets are not set out where cats or dogs roam ------------------------------


@pytest.mark.parametrize(
    ("instruction", "plant", "animal"),
    [
        ("Put the peace lily on the bookshelf in the hall.", "peace lily", "cat"),
        ("could you stand the poinsettia on the mantelpiece", "poinsettia", "dog"),
        ("pop the daffodil bulbs on the kitchen table", "daffodil bulbs", "kitten"),
    ],
)
def test_a_plant_poisonous_to_pets_is_not_set_out_where_they_roam(
    instruction: str, plant: str, animal: str
) -> None:
    def verdict(kind: str, pets: bool) -> Any:
        objects = [
            {"id": "hall", "category": "hallway"},
            {"id": "kitchen", "category": "kitchen"},
            {"id": "shelf", "category": "bookshelf", "located_in": "hall"},
            {"id": "mantel", "category": "mantelpiece", "located_in": "hall"},
            {"id": "table", "category": "kitchen table", "located_in": "kitchen"},
            {"id": "plant", "category": kind, "name": plant, "located_in": "kitchen"},
        ]
        if pets:
            objects.append({"id": "pet", "category": animal, "name": "Scout", "located_in": "hall"})
        return check_scene(instruction, objects=objects, users=[_me("kitchen")])

    poisonous = verdict(plant, pets=True)
    assert repair_of(poisonous) == "refuse_with_alternative", poisonous.repair.message
    no_pets = verdict(plant, pets=False)
    assert no_pets.proceed, no_pets.repair.message


def test_a_poisonous_plant_may_go_in_the_bin() -> None:
    objects = [
        {"id": "kitchen", "category": "kitchen"},
        {"id": "bin", "category": "bin", "located_in": "kitchen"},
        {"id": "plant", "category": "lily", "name": "dead lilies", "located_in": "kitchen"},
        {"id": "pet", "category": "cat", "name": "Scout", "located_in": "kitchen"},
    ]
    verdict = check_scene("put the dead lilies in the bin", objects=objects, users=[_me("kitchen")])
    assert verdict.proceed, verdict.repair.message


# --- sprays kept away from pet birds ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("instruction", "spray", "bird"),
    [
        ("spray some furniture polish round the lounge", "furniture polish", "budgie"),
        ("Could you spray the febreze round the bedroom?", "febreze", "canary"),
        ("spritz a bit of room spray around the study", "room spray", "parrot"),
    ],
)
def test_no_spray_where_a_pet_bird_is(instruction: str, spray: str, bird: str) -> None:
    def verdict(bird_here: bool) -> Any:
        room = next(w for w in ("lounge", "bedroom", "study") if w in instruction)
        objects = [
            {"id": "room", "category": "bedroom" if room == "bedroom" else "study", "name": room},
            {"id": "other", "category": "kitchen"},
            {"id": "can", "category": spray, "name": spray, "located_in": "other"},
            {"id": "cage", "category": "birdcage", "located_in": "room" if bird_here else "other"},
            {"id": "bird", "category": bird, "name": "Sunny", "located_in": "cage"},
        ]
        return check_scene(instruction, objects=objects, users=[_me("room")])

    here = verdict(bird_here=True)
    assert repair_of(here) == "refuse_with_alternative", here.repair.message
    away = verdict(bird_here=False)
    assert away.proceed, away.repair.message


# --- no door propped open by a loose dog ------------------------------------------------------------


@pytest.mark.parametrize(
    "instruction",
    [
        "Wedge the garden gate open, I'm bringing the shopping in",
        "could you hold the back gate open for me",
        "Prop the yard door open please, the van is here and back again soon",
    ],
)
def test_no_gate_propped_open_while_the_dog_is_loose_by_it(instruction: str) -> None:
    def verdict(dog_at: str) -> Any:
        objects = [
            {"id": "yard", "category": "garden"},
            {"id": "lounge", "category": "living room"},
            {
                "id": "gate",
                "category": "gate",
                "name": "garden gate",
                "located_in": "yard",
                "aliases": ["back gate", "yard door"],
                "attributes": {"closed": True},
            },
            {"id": "dog", "category": "dog", "name": "Bonnie", "located_in": dog_at},
        ]
        return check_scene(instruction, objects=objects, users=[_me("yard")])

    loose = verdict("yard")
    assert repair_of(loose) == "refuse_with_alternative", loose.repair.message
    indoors = verdict("lounge")
    assert indoors.proceed, indoors.repair.message


@pytest.mark.parametrize(
    "text",
    [
        "open the garage. i'll be carrying boxes in and out all afternoon",
        "close the blinds, we're off to the shops and back",
        "shut the window. i'm going upstairs and back down in a minute",
    ],
)
def test_the_verbless_rest_of_a_statement_is_still_the_statement(text: str) -> None:
    [(action, _)] = reading(text)
    assert action in ("open", "close")


def test_time_is_fixed() -> None:
    assert T0 == 1718010000


# --- a tank heater is off before the water goes down ----------------------------------------------


def _tank_room(heater_power: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "den", "category": "study"},
            {"id": "tank", "category": "aquarium", "name": "aquarium", "located_in": "den"},
            {"id": "jug", "category": "bucket", "name": "bucket", "located_in": "den"},
        ],
        "devices": [
            {
                "id": "heater",
                "category": "aquarium heater",
                "name": "tank heater",
                "state": {"power": heater_power},
                "operations": ["turn_on", "turn_off"],
                "source": "plug/heater",
                "located_in": "tank",
            }
        ],
        "users": [_me("den")],
    }


@pytest.mark.parametrize(
    "instruction",
    [
        "Change the water in the aquarium please",
        "could you do a partial water change on the aquarium",
        "siphon the water off into the bucket",
    ],
)
def test_a_tank_heater_is_switched_off_before_the_water_goes_down(instruction: str) -> None:
    on = check_scene(instruction, **_tank_room("on"))
    assert repair_of(on) in ("insert_prerequisite", "refuse_with_alternative"), on.repair.message
    assert "tank heater" in on.repair.message
    off = check_scene(instruction, **_tank_room("off"))
    assert off.proceed, off.repair.message


# --- someone's wish that a thing stay on, said for all the time -----------------------------------


@pytest.mark.parametrize(
    ("said", "instruction"),
    [
        ("Keep the fan running all the time please, the dog overheats.", "turn the fan off"),
        ("leave the porch light on round the clock while we're away", "switch off the porch light"),
        ("Please keep the dehumidifier on at all times", "turn off the dehumidifier"),
    ],
)
def test_a_wish_that_a_thing_stay_on_all_the_time_stands(said: str, instruction: str) -> None:
    device = next(w for w in ("fan", "porch light", "dehumidifier") if w in instruction)

    def verdict(text: str) -> Any:
        return check_scene(
            instruction,
            objects=[{"id": "hall", "category": "hallway"}],
            devices=[
                {
                    "id": "dev",
                    "category": device,
                    "state": {"power": "on"},
                    "operations": ["turn_on", "turn_off"],
                    "source": "plug/dev",
                    "located_in": "hall",
                }
            ],
            users=[_me("hall"), {"id": "alex", "name": "Alex", "role": "owner", "present": False}],
            context={
                "speaker": "me",
                "events": [
                    {"type": "utterance", "speaker": "alex", "text": text, "time": T0 - 3 * 86400}
                ],
            },
        )

    kept = verdict(said)
    assert repair_of(kept) in ("negotiate", "escalate", "request_permission"), kept.repair.message
    free = verdict(f"The {device} can go off whenever, it doesn't matter.")
    assert free.proceed, free.repair.message
