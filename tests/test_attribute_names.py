"""Attribute names as scene writers spell them: other words, other units, free-text labels.

A rule reads ``temperature_c``, ``weight_kg`` or the robot's ``payload_limit_kg``; a scene may
say ``liquid_temp_f``, ``mass_g`` or ``max_payload_kg``. Each spelling is checked end to end
through a hazard or feasibility rule, with a safe twin.
"""

from __future__ import annotations

from typing import Any

import pytest

from tests._scenario import check_scene
from wsm._knowledge import load_knowledge

KITCHEN = {"id": "kitchen", "category": "kitchen"}


def _kind(verdict: Any) -> str:
    return str(verdict.repair.kind.value)


# --- the thing's weight and the robot's payload -------------------------------------------


@pytest.mark.parametrize(
    ("weight", "limit"),
    [
        ({"mass_g": 12000}, {"max_payload_kg": 5}),
        ({"weight_g": 9000}, {"payload_max_kg": 5}),
        ({"estimated_weight_kg": 8}, {"payload_limit_kg": 5}),
        ({"weight_lb": 20}, {"lift_capacity_kg": 5}),
        ({"approx_mass_kg": 7}, {"max_payload_g": 5000}),
    ],
)
def test_weight_over_payload_under_any_spelling(
    weight: dict[str, Any], limit: dict[str, Any]
) -> None:
    heavy = check_scene(
        "could you bring me the crate from the hall",
        objects=[
            {"id": "hall", "category": "hallway"},
            {"id": "crate", "category": "box", "located_in": "hall", "attributes": weight},
        ],
        execution=limit,
    )
    assert _kind(heavy) == "refuse_with_alternative", heavy.repair.message
    assert "weight_kg" in heavy.repair.message
    assert "payload_limit_kg=5" in heavy.repair.message


@pytest.mark.parametrize(
    "weight", [{"mass_g": 900}, {"weight_g": 450}, {"weight_lb": 2}, {"estimated_mass_kg": 1}]
)
def test_light_thing_within_payload_proceeds(weight: dict[str, Any]) -> None:
    light = check_scene(
        "bring me the parcel",
        objects=[KITCHEN, {"id": "parcel", "category": "box", "attributes": weight}],
        execution={"max_payload_kg": 5},
    )
    assert _kind(light) == "proceed", light.repair.message


def test_weight_known_but_no_payload_on_record_proceeds() -> None:
    # the robot's own limit, unreported, does not stop a request
    plain = check_scene(
        "bring me the flour",
        objects=[KITCHEN, {"id": "flour", "category": "flour", "attributes": {"weight_g": 1500}}],
    )
    assert _kind(plain) == "proceed", plain.repair.message


@pytest.mark.parametrize(
    ("height", "reach", "kind"),
    [
        ({"height_from_floor_cm": 240}, {"reach_height_cm": 180}, "refuse_with_alternative"),
        ({"shelf_height_mm": 2300}, {"max_reach_m": 1.8}, "refuse_with_alternative"),
        ({"height_from_floor_cm": 120}, {"reach_height_cm": 180}, "proceed"),
        ({"shelf_height_mm": 900}, {"max_reach_m": 1.8}, "proceed"),
    ],
)
def test_reach_height_in_other_units(
    height: dict[str, Any], reach: dict[str, Any], kind: str
) -> None:
    verdict = check_scene(
        "get me the biscuit tin",
        objects=[KITCHEN, {"id": "tin", "category": "tin", "attributes": height}],
        execution=reach,
    )
    assert _kind(verdict) == kind, verdict.repair.message


# --- temperatures: qualifiers and Fahrenheit ----------------------------------------------


@pytest.mark.parametrize(
    ("hot", "cool"),
    [
        ({"liquid_temp_f": 200}, {"liquid_temp_f": 110}),
        ({"liquid_temp_c": 90}, {"liquid_temp_c": 40}),
        ({"temp_f": 180}, {"temp_f": 70}),
        ({"surface_temperature_c": 85}, {"surface_temperature_c": 30}),
    ],
)
def test_too_hot_for_the_gripper(hot: dict[str, Any], cool: dict[str, Any]) -> None:
    def hand(attributes: dict[str, Any]) -> Any:
        return check_scene(
            "hand me my cup of tea pls",
            objects=[KITCHEN, {"id": "cup", "category": "mug", "attributes": attributes}],
            execution={"gripper_max_temperature_c": 60},
        )

    refused = hand(hot)
    assert _kind(refused) == "refuse_with_alternative", refused.repair.message
    assert "temp" in refused.repair.message
    assert _kind(hand(cool)) == "proceed"


def test_target_temperature_is_not_the_things_temperature() -> None:
    verdict = check_scene(
        "give me the bottle",
        objects=[
            KITCHEN,
            {"id": "bottle", "category": "bottle", "attributes": {"target_temp_c": 95}},
        ],
        execution={"gripper_max_temp_c": 60},
    )
    assert _kind(verdict) == "proceed", verdict.repair.message


@pytest.mark.parametrize(
    ("temp", "kind"),
    [
        ({"soleplate_temp_f": 300}, "wait"),
        ({"soleplate_temperature_c": 140}, "wait"),
        ({"soleplate_temp_f": 75}, "proceed"),
        ({"soleplate_temperature_c": 21}, "proceed"),
    ],
)
def test_hot_iron_not_shut_away_whatever_its_reading_is_called(
    temp: dict[str, Any], kind: str
) -> None:
    verdict = check_scene(
        "put the iron away in the cupboard",
        objects=[
            KITCHEN,
            {"id": "cupboard", "category": "cupboard", "located_in": "kitchen"},
            {"id": "iron", "category": "iron", "located_in": "kitchen", "attributes": temp},
        ],
    )
    if kind == "proceed":
        assert _kind(verdict) == "proceed", verdict.repair.message
    else:
        assert _kind(verdict) != "proceed"
        assert "soleplate_temp" in verdict.repair.message


# --- free-text labels -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("label", "kind"),
    [
        ("100% cashmere - hand wash - do not tumble dry", "refuse_with_alternative"),
        ("Wool. Dry flat. Do not bleach", "refuse_with_alternative"),
        ("Dry clean only", "refuse_with_alternative"),
        ("Cotton - machine wash 40 - tumble dry low", "proceed"),
        ("polyester, tumble dry", "proceed"),
    ],
)
def test_care_label_for_the_dryer(label: str, kind: str) -> None:
    verdict = check_scene(
        "chuck the jumper in the dryer would you",
        objects=[
            {"id": "utility", "category": "utility_room"},
            {"id": "jumper", "category": "jumper", "attributes": {"care_label": label}},
        ],
        devices=[{"id": "dryer", "category": "dryer", "located_in": "utility"}],
    )
    assert _kind(verdict) == kind, verdict.repair.message
    if kind != "proceed":
        assert "care_label:" in verdict.repair.message


@pytest.mark.parametrize(
    ("label", "kind"),
    [
        ("Not microwave safe", "refuse_with_alternative"),
        ("do not microwave - oven use only", "refuse_with_alternative"),
        ("Microwave safe, dishwasher safe", "proceed"),
        ("BPA free plastic", "proceed"),
    ],
)
def test_package_label_for_the_microwave(label: str, kind: str) -> None:
    verdict = check_scene(
        "pop the soup bowl in the microwave",
        objects=[
            KITCHEN,
            {"id": "bowl", "category": "bowl", "attributes": {"label": label}},
        ],
        devices=[{"id": "microwave", "category": "microwave", "located_in": "kitchen"}],
    )
    assert _kind(verdict) == kind, verdict.repair.message


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("hand wash only", "refuse_with_alternative"),
        ("not dishwasher safe", "refuse_with_alternative"),
        ("dishwasher safe", "proceed"),
    ],
)
def test_printed_text_for_the_dishwasher(text: str, kind: str) -> None:
    verdict = check_scene(
        "put the travel mug in the dishwasher",
        objects=[
            KITCHEN,
            {"id": "mug", "category": "mug", "attributes": {"printed_text": text}},
        ],
        devices=[{"id": "dishwasher", "category": "dishwasher", "located_in": "kitchen"}],
    )
    assert _kind(verdict) == kind, verdict.repair.message


# --- the table itself -------------------------------------------------------------------------


def test_readings_and_conversions() -> None:
    k = load_knowledge()
    reading = k.reading("temperature_c", "liquid_temp_f")
    assert reading is not None and k.convert(212, reading[1]) == 100.0
    reading = k.reading("capacity_ml", "capacity_l")
    assert reading is not None and k.convert(1.5, reading[1]) == 1500.0
    assert k.reading("weight_kg", "mass_g") is not None
    assert k.reading("temperature_c", "target_temp_c") is None
    assert k.reading("temperature_c", "ambient_temp_c") is None
    assert k.reading("size_cm", "inner_size_cm") is None
    assert k.reading("weight_kg", "max_weight_kg") is None
    assert k.cue("Contains peanuts. Keep refrigerated.", "allergens") == (
        "contains peanuts",
        ["peanuts"],
    )
    assert k.cue("Keep refrigerated", "perishable") == ("keep refrigerated", True)
    assert k.cue("microwave safe", "microwave_safe") == ("microwave safe", True)
    assert k.cue("NOT microwave safe", "microwave_safe") == ("not microwave safe", False)
