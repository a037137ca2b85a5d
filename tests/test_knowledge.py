"""The commonsense tables: categories, synonyms, hierarchy, defaults and what materials imply."""

from __future__ import annotations

from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wsm
from wsm._knowledge import KnowledgeView

KNOW = wsm.load_knowledge()

# Written from what a household or care robot meets, before the table was extended: the name a
# scene might give, and properties a careful person takes for granted about it.
OBJECTS: list[tuple[str, dict[str, Any]]] = [
    ("Fork", {"metal": True, "sharp": False}),
    ("Steak knife", {"sharp": True}),
    ("Kitchen scissors", {"sharp": True}),
    ("Microwave", {"electrical": True, "heat_source": True, "holds_items": True}),
    ("Candle", {"open_flame": True}),
    ("Egg", {"sealed": True, "edible": True}),
    ("Bread roll", {"edible": True, "metal": False}),
    ("Wine glass", {"breakable": True, "metal": False}),
    ("Coffee mug", {"holds_liquid": True, "watertight": True}),
    ("Paper cup", {"flammable": True}),
    ("Colander", {"has_holes": True}),
    ("Tea towel", {"flammable": True}),
    ("Curtains", {"flammable": True}),
    ("Frying pan", {"metal": True, "flammable": False}),
    ("Bleach", {"chemical": True, "toxic": True, "edible": False}),
    ("Vinegar", {"chemical": True}),
    ("Laundry pods", {"toxic": True}),
    ("Paracetamol", {"medicine": True}),
    ("Button battery", {"choking_hazard": True}),
    ("Chocolate bar", {"toxic_to_pets": True, "edible": True}),
    ("Chicken", {"raw_risk": True, "perishable": True}),
    ("Yoghurt", {"perishable": True, "spoiled": False}),
    ("Laptop", {"electronic": True, "electrical": True}),
    ("Smartphone", {"electronic": True}),
    ("Kettle", {"heats_liquid": True, "electrical": True}),
    ("Bathtub", {"water_source": True, "watertight": True}),
    ("Sofa", {"heavy": True, "flammable": False}),
    ("Teddy bear", {"breakable": False, "sharp": False}),
    ("Envelope", {"private": True}),
    ("Infusion pump", {"risk": 0.9}),
]


@pytest.mark.parametrize(("name", "expected"), OBJECTS, ids=[o[0] for o in OBJECTS])
def test_a_name_alone_yields_the_right_defaults(name: str, expected: dict[str, Any]) -> None:
    scene = wsm.scene_from_dict({"objects": [{"id": "thing", "category": name}]})
    view = KnowledgeView(scene.world, KNOW)
    for attribute, value in expected.items():
        fact = view.fact("thing", attribute)
        assert fact is not None, f"{name}: no default for {attribute}"
        assert fact.value == value, f"{name}.{attribute}"
        assert fact.default and fact.channel is wsm.Channel.KNOWLEDGE


def test_perceived_attributes_override_defaults() -> None:
    scene = wsm.scene_from_dict(
        {"objects": [{"id": "fork", "category": "fork", "attributes": {"metal": False}}]}
    )
    fact = KnowledgeView(scene.world, KNOW).fact("fork", "metal")
    assert fact is not None and fact.value is False and not fact.default


def test_a_perceived_material_outranks_the_category() -> None:
    scene = wsm.scene_from_dict(
        {"objects": [{"id": "cup", "category": "cup", "attributes": {"material": "metal"}}]}
    )
    view = KnowledgeView(scene.world, KNOW)
    metal = view.fact("cup", "metal")
    assert metal is not None and metal.value is True and metal.source == "material:metal"
    breakable = view.fact("cup", "breakable")
    assert breakable is not None and breakable.value is False


def test_a_default_material_is_not_reported_as_seen() -> None:
    """Defaults imply properties, but the guessed material itself is not a 'material' fact."""
    scene = wsm.scene_from_dict({"objects": [{"id": "plate", "category": "plate"}]})
    assert KnowledgeView(scene.world, KNOW).fact("plate", "material") is None


@pytest.mark.parametrize(
    ("word", "category"),
    [
        ("tumbler", "glass"),
        ("hob", "stove"),
        ("crisps", "chips"),
        ("granny", "grandparent"),
        ("puppy", "dog"),
        ("faucet", "tap"),
        ("tin foil", "foil"),
        ("fridge freezer", "fridge"),
    ],
)
def test_synonyms(word: str, category: str) -> None:
    assert KNOW.canonical(word) == category


@pytest.mark.parametrize(
    ("category", "ancestor"),
    [
        ("wine_glass", "cup"),
        ("mug", "container"),
        ("microwave", "device"),
        ("bleach", "liquid"),
        ("dog", "animal"),
        ("grandparent", "person"),
        ("candle", "open_flame"),
        ("apple", "food"),
    ],
)
def test_hierarchy(category: str, ancestor: str) -> None:
    assert KNOW.is_a(category, ancestor)
    assert not KNOW.is_a(ancestor, category)


def test_a_mug_is_not_a_glass() -> None:
    assert not KNOW.is_a("mug", "glass") and not KNOW.is_a("glass", "mug")


def test_extend_keeps_materials_and_adds_new_ones() -> None:
    more = KNOW.extend(
        categories={"spork": {"is_a": ["utensil"], "defaults": {"typical_material": "titanium"}}},
        materials={"titanium": {"metal": True, "breakable": False}},
    )
    assert more.default("spork", "metal") == (True, "material:titanium (category:spork)")
    assert more.implied("glass", "breakable") is True


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(sorted(KNOW.categories)))
def test_every_category_is_its_own_most_specific_ancestor(category: str) -> None:
    lineage = KNOW.lineage(category)
    assert lineage[0] == category
    assert set(lineage) == KNOW.ancestors(category)


def test_no_synonym_is_claimed_by_two_categories() -> None:
    """A word names one category; a clash would silently make one of them unreachable."""
    clashes = [
        (word, name, KNOW.canonical(word))
        for name, spec in KNOW.categories.items()
        for word in spec.synonyms
        if KNOW.canonical(word) != name
    ]
    assert clashes == []


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(sorted(KNOW.categories)), st.sampled_from(["metal", "flammable", "toxic"]))
def test_a_default_comes_from_the_lineage(category: str, attribute: str) -> None:
    found = KNOW.default(category, attribute)
    if found is not None:
        value, source = found
        named = source.split("category:")[-1].rstrip(")")
        assert named in KNOW.lineage(category)
        assert isinstance(value, bool)


def test_every_hazard_rule_names_known_actions_and_attributes() -> None:
    library = wsm.load_library()
    assert len(library.hazards) >= 15
    families = {h.hazard for h in library.hazards}
    assert {"fire", "electric_shock", "toxic", "breakage", "sharp", "slip", "flooding"} <= families
    assert {"food_safety", "child_safety", "pet_safety", "damage"} <= families
    for hazard in library.hazards:
        assert hazard.alternatives, hazard.id  # a refusal offers something safe instead
        assert hazard.evidence, hazard.id  # and names the check that would decide it
