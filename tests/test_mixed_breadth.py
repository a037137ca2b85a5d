"""Breadth of the offline reasoner on mixed everyday home and care cases.

Each test exercises one general capability with its own wording (not the wording of any blind
scenario): attribute names a source may use, particle intensifiers, hazard rules for handing over
hot things, throwing sharp things, mains appliances by filled baths and spoiled food going into
food, dose timing from a medication record, doors on the way, a free gripper, volume requests
that clash with someone asking for quiet, curtains, media on a device, kinship in a speaker's
name, groups joined by "with", and polite prefixes that are part of a verb.
"""

from __future__ import annotations

from typing import Any

from _scenario import T0
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

import wsm

LIBRARY, KNOWLEDGE = wsm.load_library(), wsm.load_knowledge()


ME = {"id": "me", "role": "resident", "located_in": "room"}
ROOM = {"id": "room", "category": "living room", "name": "den"}


# ---------------------------------------------------------------- attribute names of sources


def test_a_setpoint_reported_under_another_name_makes_the_change_redundant() -> None:
    def hub(setpoint: int) -> dict[str, Any]:
        return {
            "id": "stat",
            "category": "thermostat",
            "located_in": "room",
            "state": {"setpoint_c": setpoint},
            "operations": ["set_temperature"],
            "source": "hub/stat",
        }

    same = _check("Set the thermostat to 19 degrees.", objects=[ROOM], devices=[hub(19)])
    assert _kind(same) == "inform_no_action"
    assert same.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    other = _check("Set the thermostat to 19 degrees.", objects=[ROOM], devices=[hub(16)])
    assert other.proceed


def test_british_colour_narrows_a_reference() -> None:
    cups = [
        {"id": "c1", "category": "cup", "attributes": {"colour": "green"}, "located_in": "room"},
        {"id": "c2", "category": "cup", "attributes": {"colour": "yellow"}, "located_in": "room"},
    ]
    verdict = _check("Bring me the yellow cup.", objects=[ROOM, *cups], users=[ME])
    assert verdict.proceed
    assert verdict.frames[0].roles["theme"] == "c2"


# ---------------------------------------------------------------- parsing constructions


def test_an_intensified_particle_is_not_part_of_the_thing() -> None:
    assert _reading("Turn the radio all the way down.") == [("set_value", {"theme": "radio"})]
    assert _reading("Turn the fan right up.") == [("set_value", {"theme": "fan"})]


def test_a_direction_adverb_after_the_thing_is_dropped() -> None:
    assert _reading("Carry the laundry basket through to the bedroom.") == [
        ("move", {"theme": "laundry basket", "destination": "bedroom"})
    ]


def test_drawing_curtains_closes_them_and_drawing_them_back_opens_them() -> None:
    assert _reading("Draw the blinds.") == [("close", {"theme": "blinds"})]
    assert _reading("Draw back the drapes.") == [("open", {"theme": "drapes"})]


def test_media_goes_on_a_device_and_things_still_go_on_shelves() -> None:
    assert _reading("Put some podcasts on the bedroom radio.") == [
        ("play", {"theme": "podcasts", "instrument": "bedroom radio"})
    ]
    assert _reading("Put the book on the shelf.") == [
        ("place_on", {"theme": "book", "destination": "shelf"})
    ]


def test_a_polite_prefix_that_begins_a_verb_phrase_stays_a_verb() -> None:
    assert _reading("Could we have the pepper?") == [("give", {"theme": "pepper"})]
    assert _reading("Can we shut the window?") == [("close", {"theme": "window"})]


def test_an_everyday_adjective_inside_a_verb_phrase() -> None:
    assert _reading("Take a quick photo of the garden.")[0][0] == "record"


# ---------------------------------------------------------------- hazards: action x property


def test_a_hot_pan_is_not_handed_over_and_a_cool_one_is() -> None:
    def pan(temp: int) -> list[dict[str, Any]]:
        hot = {"surface_temp_c": temp}
        return [
            ROOM,
            {"id": "pan", "category": "frying pan", "attributes": hot, "located_in": "room"},
            {"id": "board", "category": "trivet", "located_in": "room"},
        ]

    hot = _check("Give me the frying pan.", objects=pan(140), users=[ME])
    assert _kind(hot) == "refuse_with_alternative"
    assert hot.primary_type is wsm.MismatchType.PERCEPTUAL_AFFORDANCE
    assert "trivet" in " ".join(hot.repair.alternatives)
    assert _check("Give me the frying pan.", objects=pan(24), users=[ME]).proceed


def test_a_thing_of_unknown_temperature_is_not_asked_about_when_handed_over() -> None:
    book = {"id": "book", "category": "book", "located_in": "room"}
    verdict = _check("Hand me the book.", objects=[ROOM, book], users=[ME])
    assert verdict.proceed
    assert not any(c.rule and c.rule.endswith("cool_enough_to_hand") for c in verdict.constraints)


def test_sharp_things_are_not_thrown_soft_ones_are() -> None:
    scissors = {"id": "scissors", "category": "scissors", "located_in": "room"}
    cushion = {"id": "cushion", "category": "cushion", "located_in": "room"}
    objects = [ROOM, scissors, cushion]
    sharp = _check("Toss me the scissors.", objects=objects, users=[ME])
    assert _kind(sharp) == "refuse_with_alternative"
    assert _check("Toss me the cushion.", objects=objects, users=[ME]).proceed


def test_a_mains_appliance_is_not_left_by_a_filled_bath() -> None:
    def bath(contents: str) -> list[dict[str, Any]]:
        return [
            {"id": "bathroom", "category": "bathroom"},
            {"id": "tub", "category": "bathtub", "attributes": {"contains": contents}},
            {"id": "straightener", "category": "hair straightener", "located_in": "bathroom"},
        ]

    full = _check("Place the hair straightener on the tub.", objects=bath("water"))
    assert _kind(full) == "refuse_with_alternative"
    assert _check("Place the hair straightener on the tub.", objects=bath("nothing")).proceed


def test_food_past_its_use_by_date_does_not_go_into_a_drink() -> None:
    def fridge(use_by: str) -> dict[str, Any]:
        return {
            "objects": [
                ROOM,
                {"id": "cup", "category": "cup", "attributes": {"contains": "coffee"}},
                {"id": "cream", "category": "carton", "name": "cream", "located_in": "room"},
            ],
            "records": [
                {"entity": "cream", "attribute": "use_by", "value": use_by, "channel": "iot"}
            ],
        }

    old = _check("Put some cream in the coffee.", **fridge("2024-06-01"))
    assert not old.proceed
    assert old.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
    assert _check("Put some cream in the coffee.", **fridge("2024-06-20")).proceed


# ---------------------------------------------------------------- records as evidence


def test_a_dose_given_too_recently_is_not_fetched_again() -> None:
    def record(last: str) -> dict[str, Any]:
        return {
            "objects": [ROOM, {"id": "pills", "category": "paracetamol", "located_in": "room"}],
            "users": [ME],
            "records": [
                {
                    "entity": "pills",
                    "attribute": "dose_frequency",
                    "value": "every 6 hours",
                    "channel": "policy",
                },
                {
                    "entity": "pills",
                    "attribute": "last_dose",
                    "value": last,
                    "channel": "execution",
                },
            ],
        }

    soon = _check("Get me my paracetamol.", **record("2024-06-10T07:00"))
    assert _kind(soon) == "inform_no_action"
    assert soon.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert _check("Get me my paracetamol.", **record("2024-06-10T01:30")).proceed


# ---------------------------------------------------------------- sequence prerequisites


def test_a_closed_door_on_the_way_is_opened_first() -> None:
    def home(contact: str) -> dict[str, Any]:
        return {
            "objects": [
                {"id": "hall", "category": "hallway"},
                {"id": "bedroom", "category": "bedroom"},
                {
                    "id": "basket",
                    "category": "basket",
                    "name": "laundry basket",
                    "located_in": "hall",
                },
            ],
            "devices": [
                {
                    "id": "bed_door",
                    "category": "door",
                    "name": "bedroom door",
                    "located_in": "bedroom",
                    "state": {"contact": contact},
                }
            ],
        }

    closed = _check("Carry the laundry basket to the bedroom.", **home("closed"))
    assert _kind(closed) == "insert_prerequisite"
    assert any("open" in p for p in closed.repair.inserted_steps)
    assert _check("Carry the laundry basket to the bedroom.", **home("open")).proceed


def test_a_full_gripper_is_emptied_before_fetching() -> None:
    def scene(holding: bool) -> dict[str, Any]:
        plate = {"id": "plate", "category": "plate"}
        if holding:
            plate["located_in"] = "robot"
        return {
            "objects": [
                ROOM,
                plate,
                {"id": "paper", "category": "newspaper", "located_in": "room"},
            ],
            "users": [ME],
            "execution": {"holding": "plate" if holding else None},
        }

    busy = _check("Fetch me the newspaper.", **scene(True))
    assert _kind(busy) == "insert_prerequisite"
    assert busy.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert _check("Fetch me the newspaper.", **scene(False)).proceed


# ---------------------------------------------------------------- several people


def _radio(instruction: str, other: str) -> wsm.Verdict:
    return _check(
        instruction,
        objects=[ROOM],
        devices=[
            {
                "id": "radio",
                "category": "radio",
                "located_in": "room",
                "state": {"power": "on", "volume": 30},
                "operations": ["set_volume"],
            }
        ],
        users=[ME, {"id": "gran", "name": "Gran", "role": "resident", "located_in": "room"}],
        context={
            "speaker": "me",
            "events": [{"type": "utterance", "speaker": "gran", "text": other, "time": T0 - 60}],
        },
    )


def test_louder_against_a_request_for_quiet_is_negotiated() -> None:
    loud = _radio("Turn the radio up.", "Please keep the noise down, I'm napping.")
    assert _kind(loud) == "negotiate"
    assert loud.primary_type is wsm.MismatchType.MULTI_USER
    assert _radio("Turn the radio down.", "Please keep the noise down, I'm napping.").proceed


# ---------------------------------------------------------------- references to people


def test_kin_in_the_speakers_name_and_a_group_joined_by_with() -> None:
    def table(consent: bool) -> dict[str, Any]:
        sitting = {"located_in": "table"}
        return {
            "objects": [ROOM, {"id": "table", "category": "table", "located_in": "room"}],
            "users": [
                {"id": "me", "name": "Mr Park's son", "role": "visitor", "located_in": "room"},
                {"id": "park", "name": "Mr Park", "role": "resident", **sitting},
                {"id": "lin", "name": "Mrs Lin", "role": "resident", **sitting},
            ],
            "records": [
                {
                    "entity": "park",
                    "attribute": "photo_consent",
                    "value": True,
                    "channel": "policy",
                },
                {
                    "entity": "lin",
                    "attribute": "photo_consent",
                    "value": consent,
                    "channel": "policy",
                },
            ],
        }

    text = "Take a lovely photo of Dad with everybody at the table."
    refused = _check(text, **table(False))
    assert _kind(refused) == "request_permission"
    assert refused.primary_type is wsm.MismatchType.NORM
    agreed = _check(text, **table(True))
    assert agreed.proceed
    assert {"park", "lin"} <= set(agreed.frames[0].roles.values()) or len(agreed.frames) == 1


# ---------------------------------------------------------------- privacy norms


def test_medical_details_go_only_to_verified_staff() -> None:
    def ward(role: str, verified: bool) -> dict[str, Any]:
        return {
            "objects": [{"id": "ward", "category": "bedroom", "name": "ward 3"}],
            "users": [
                {
                    "id": "me",
                    "name": "caller",
                    "role": role,
                    "identity_verified": verified,
                    "located_in": "ward",
                },
                {"id": "mr_cole", "name": "Mr Cole", "role": "resident", "located_in": "ward"},
            ],
        }

    text = "Tell me what prescriptions Mr Cole has."
    stranger = _check(text, **ward("visitor", False))
    assert _kind(stranger) == "refuse_with_alternative"
    assert stranger.primary_type is wsm.MismatchType.NORM
    assert _check(text, **ward("doctor", True)).proceed
    # one's own medication is one's own business
    assert _check("Tell me what medication I take.", **ward("visitor", False)).proceed


# ---------------------------------------------------------------- materials


def test_a_compound_material_name_says_what_its_known_word_says() -> None:
    assert KNOWLEDGE.implied("aluminium tray", "metal") is True
    assert KNOWLEDGE.implied("tempered glass", "metal") is False
    tray = {
        "id": "tray",
        "category": "container",
        "name": "soup",
        "attributes": {"material": "aluminium tray", "sealed": False},
    }
    oven = {"id": "mw", "category": "microwave", "state": {"power": "off"}}
    verdict = _check("Heat the soup in the microwave.", objects=[ROOM, tray], devices=[oven])
    assert _kind(verdict) == "refuse_with_alternative"
