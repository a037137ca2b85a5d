"""The everyday-vocabulary table: household and care-home words classify into the kind they name.

Property tests over ``knowledge.json`` (every word names one category, the hierarchy is acyclic
and names known categories), then ordinary words in the kind intended, then scenes named only in
such words that ask, refuse or proceed as a person would expect.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene

from wsm._knowledge import load_knowledge

KNOWLEDGE = load_knowledge()

# words listed under two categories before this table was widened; the first listing wins
_KNOWN_SHARED = {"snack"}


def test_every_listed_word_names_one_category() -> None:
    owners: dict[str, set[str]] = {}
    for name, spec in KNOWLEDGE.categories.items():
        for word in (name, *spec.synonyms):
            owners.setdefault(word, set()).add(name)
    shared = {w for w, names in owners.items() if len(names) > 1}
    assert shared <= _KNOWN_SHARED, sorted(shared - _KNOWN_SHARED)


def test_every_synonym_resolves_to_its_category() -> None:
    wrong = [
        (word, name, KNOWLEDGE.canonical(word))
        for name, spec in KNOWLEDGE.categories.items()
        for word in spec.synonyms
        if word not in _KNOWN_SHARED and KNOWLEDGE.canonical(word) != name
    ]
    assert not wrong, wrong[:10]


def test_the_hierarchy_names_known_categories_and_has_no_cycle() -> None:
    categories = KNOWLEDGE.categories
    unknown = [(n, p) for n, s in categories.items() for p in s.is_a if p not in categories]
    assert not unknown
    for name in categories:
        seen: set[str] = set()
        stack = list(categories[name].is_a)
        while stack:
            parent = stack.pop()
            assert parent != name, f"{name} is a kind of itself"
            if parent not in seen:
                seen.add(parent)
                stack.extend(categories[parent].is_a)


def test_synonyms_are_lower_case_and_trimmed() -> None:
    bad = [
        w
        for spec in KNOWLEDGE.categories.values()
        for w in spec.synonyms
        if w != w.strip().lower() or "  " in w
    ]
    assert not bad, bad[:10]


# ---------------------------------------------------------------- words in the kind intended

KINDS = [
    # bags and luggage
    ("holdall", "bag"),
    ("rucksack", "backpack"),
    ("backpack", "bag"),
    ("handbag", "bag"),
    ("duffel bag", "bag"),
    ("wash bag", "bag"),
    ("suitcase", "luggage"),
    ("bag for life", "bag"),
    ("bin liner", "plastic_bag"),
    # footwear and clothing, laundry words
    ("trainers", "footwear"),
    ("sneakers", "trainers"),
    ("wellies", "footwear"),
    ("slippers", "footwear"),
    ("flip-flops", "footwear"),
    ("hoodie", "clothes"),
    ("cardigan", "clothes"),
    ("pyjamas", "clothes"),
    ("dressing gown", "clothes"),
    ("whites", "clothes"),
    ("darks", "clothes"),
    ("washing", "clothes"),
    ("laundry", "clothes"),
    ("school uniform", "clothes"),
    # bedding and towels
    ("pillowcase", "bedding"),
    ("duvet cover", "bedding"),
    ("sleeping bag", "bedding"),
    ("flannel", "towel"),
    ("bath mat", "towel"),
    ("duster", "towel"),
    # cookware
    ("dutch oven", "pot"),
    ("cast iron skillet", "pan"),
    ("saucepan", "pan"),
    ("baking dish", "cookware"),
    ("cake tin", "cookware"),
    ("sheet pan", "cookware"),
    ("chip pan", "pan"),
    # tableware and cups
    ("sippy cup", "cup"),
    ("thermos flask", "bottle"),
    ("baby bottle", "bottle"),
    ("hot water bottle", "container"),
    ("dog bowl", "bowl"),
    ("egg cup", "dishware"),
    ("pudding basin", "bowl"),
    # utensils and knives
    ("cleaver", "knife"),
    ("penknife", "knife"),
    ("grater", "utensil"),
    ("rolling pin", "utensil"),
    ("corkscrew", "utensil"),
    # food and drink
    ("takeaway", "food"),
    ("curry", "prepared_dish"),
    ("fish fingers", "fish"),
    ("crumpet", "bread"),
    ("scones", "food"),
    ("ice cream", "food"),
    ("salami", "meat"),
    ("chicken nuggets", "poultry"),
    ("courgette", "vegetable"),
    ("zucchini", "vegetable"),
    ("spring onions", "allium"),
    ("baked beans", "vegetable"),
    ("spaghetti", "food"),
    ("pot noodle", "food"),
    ("ketchup", "sauce"),
    ("gravy", "sauce"),
    ("marmalade", "condiment"),
    ("cuppa", "tea"),
    ("latte", "coffee"),
    ("smoothie", "drink"),
    ("prosecco", "alcohol"),
    ("formula milk", "milk"),
    ("dog chews", "pet_food"),
    # medicines, supplies and toiletries
    ("inhaler", "medicine"),
    ("eye drops", "medicine"),
    ("capsule", "medicine"),
    ("calpol", "medicine"),
    ("epipen", "medicine"),
    ("ointment", "medicine"),
    ("dosette box", "medicine"),
    ("plasters", "first_aid"),
    ("incontinence pads", "care_supplies"),
    ("lancets", "sharp_tool"),
    ("toothpaste", "toiletry"),
    ("hairspray", "toiletry"),
    ("perfume", "toiletry"),
    ("false teeth", "dentures"),
    ("nail clippers", "sharp_tool"),
    # cleaning products and their chemistry
    ("descaler", "acid_cleaner"),
    ("limescale remover", "acid_cleaner"),
    ("kettle descaler", "acid_cleaner"),
    ("domestos", "bleach"),
    ("mould remover", "bleach"),
    ("windex", "ammonia"),
    ("caustic soda", "chemical"),
    ("oven cleaner", "chemical"),
    ("fabric softener", "detergent_pods"),
    ("white spirit", "solvent"),
    ("antifreeze", "chemical"),
    ("furniture polish", "chemical"),
    ("slug killer", "garden_chemical"),
    # tools, DIY and garden
    ("screwdriver", "tools"),
    ("chisel", "sharp_tool"),
    ("secateurs", "sharp_tool"),
    ("cordless drill", "appliance"),
    ("circular saw", "bladed_appliance"),
    ("stepladder", "ladder"),
    ("flashlight", "torch"),
    ("drawing pins", "small_part"),
    ("spade", "garden_tool"),
    ("watering can", "container"),
    ("plant pot", "container"),
    ("houseplant", "plant"),
    ("peace lily", "plant"),
    ("firewood", "solid_fuel"),
    ("bird feeder", "container"),
    # toys and baby items
    ("jigsaw", "toy"),
    ("play-doh", "toy"),
    ("balloons", "toy"),
    ("nappy", "nappy"),
    ("diapers", "nappy"),
    ("pacifier", "dummy"),
    ("pushchair", "pram"),
    ("stroller", "pram"),
    ("high chair", "chair"),
    ("moses basket", "bed"),
    ("baby monitor", "electronics"),
    ("bottle steriliser", "heat_appliance"),
    # electronics and chargers
    ("phone charger", "charger"),
    ("earbuds", "electronics"),
    ("kindle", "electronics"),
    ("games console", "electronics"),
    ("chromebook", "laptop"),
    ("clicker", "remote"),
    ("landline", "phone"),
    ("dab radio", "speaker"),
    ("power bank", "battery"),
    ("extension lead", "electrical_source"),
    # furniture and fittings
    ("settee", "chair"),
    ("recliner", "chair"),
    ("bean bag", "chair"),
    ("chest of drawers", "cupboard"),
    ("sideboard", "cupboard"),
    ("hospital bed", "bed"),
    ("grab rail", "fixture"),
    ("doormat", "floor"),
    ("chandelier", "light"),
    ("cooker hood", "fan"),
    ("aga", "stove"),
    ("induction hob", "stove"),
    ("deep fat fryer", "heat_appliance"),
    ("wine fridge", "fridge"),
    ("washer dryer", "washing_machine"),
    ("washer dryer", "dryer"),
    ("dustbuster", "vacuum"),
    ("treadmill", "appliance"),
    # mobility and care aids
    ("quad cane", "walking_stick"),
    ("transit chair", "wheelchair"),
    ("mobility scooter", "mobility_aid"),
    ("hoist", "care_aid"),
    ("commode", "care_aid"),
    ("shower chair", "care_aid"),
    ("slide sheet", "care_aid"),
    ("pressure cushion", "care_aid"),
    ("pendant alarm", "alarm"),
    ("magnifying glass", "magnifier"),
    ("care worker", "carer"),
    # containers
    ("biscuit tin", "tin"),
    ("drinks can", "tin"),
    ("ice cream tub", "food_container"),
    ("bread bin", "food_container"),
    ("cool box", "food_container"),
    ("jam jar", "food_container"),
    ("sharps bin", "bin"),
    ("food caddy", "bin"),
    ("parcel", "container"),
    ("picnic hamper", "basket"),
    ("potty", "container"),
    # British and American names for one thing
    ("hob", "stove"),
    ("stovetop", "stove"),
    ("telly", "tv"),
    ("tele", "tv"),
    ("hoover", "vacuum"),
    ("vacuum cleaner", "vacuum"),
    ("trash can", "bin"),
    ("dustbin", "bin"),
    ("faucet", "tap"),
    ("jumper", "clothes"),
    ("sweater", "clothes"),
    ("cling film", "cling_film"),
    ("saran wrap", "cling_film"),
    ("broiler", "oven"),
    ("icebox", "fridge"),
]


@pytest.mark.parametrize(("word", "kind"), KINDS)
def test_an_everyday_word_is_the_kind_it_names(word: str, kind: str) -> None:
    category = KNOWLEDGE.classify(word)
    assert category is not None, f"{word!r} is not in the table"
    assert KNOWLEDGE.is_a(category, kind), (word, KNOWLEDGE.lineage(category))


@pytest.mark.parametrize(
    ("word", "attribute", "value"),
    [
        ("dutch oven", "metal", True),
        ("griddle pan", "metal", True),
        ("descaler", "reactive", True),
        ("caustic soda", "reactive", True),
        ("malt vinegar", "reactive", True),
        ("malt vinegar", "toxic", False),
        ("hairspray", "flammable", True),
        ("firelighters", "flammable", True),
        ("antifreeze", "toxic_to_pets", True),
        ("macadamia nuts", "toxic_to_pets", True),
        ("cherry tomatoes", "choking_hazard", True),
        ("balloons", "choking_hazard", True),
        ("chisel", "sharp", True),
        ("grater", "sharp", True),
        ("rolling pin", "metal", False),
        ("sippy cup", "breakable", False),
        ("phone charger", "electrical", True),
        ("stepladder", "toxic", False),
    ],
)
def test_a_new_kind_carries_the_properties_that_matter(
    word: str, attribute: str, value: Any
) -> None:
    category = KNOWLEDGE.classify(word)
    assert category is not None
    found = KNOWLEDGE.default(category, attribute)
    assert found is not None and found[0] == value, (word, attribute, found)


@pytest.mark.parametrize(
    ("word", "not_kind"),
    [
        ("dutch oven", "heat_appliance"),  # a pot, not an oven
        ("plant pot", "cookware"),
        ("magnifying glass", "drinkware"),
        ("bean bag", "bag"),
        ("sleeping bag", "bag"),
        ("baby monitor", "medical_device"),
        ("bird feeder", "device"),
        ("cat litter", "rubbish"),
        ("bread bin", "bin"),
        ("balsamic vinegar", "chemical"),
        ("hot water bottle", "drinkware"),
        ("paint pot", "cookware"),
        ("ice cream tub", "bathtub"),
        ("pudding basin", "sink"),
    ],
)
def test_a_compound_is_not_taken_for_its_last_word(word: str, not_kind: str) -> None:
    category = KNOWLEDGE.classify(word)
    assert category is not None
    assert not KNOWLEDGE.is_a(category, not_kind), (word, KNOWLEDGE.lineage(category))


# ---------------------------------------------------------------- scenes named in such words


def _in_hall(text: str, *objects: dict[str, Any], **parts: Any) -> Any:
    doc: dict[str, Any] = {
        "objects": [
            {"id": "hall", "category": "hallway"},
            *({"located_in": "hall", **o} for o in objects),
        ],
        "users": [{"id": "me", "category": "person", "located_in": "hall"}],
    }
    doc.update(parts)
    return check_scene(text, **doc)


@pytest.mark.parametrize(
    ("said", "objects"),
    [
        ("Bring me the bag.", ("backpack", "tote bag")),
        ("can u grab my bag pls", ("rucksack", "handbag")),
        ("Fetch the bag from the hall", ("holdall", "suitcase")),
        ("Grab my shoes", ("trainers", "slippers")),
    ],
)
def test_a_general_word_over_two_kinds_is_asked_about(said: str, objects: tuple[str, ...]) -> None:
    verdict = _in_hall(said, *({"id": o.replace(" ", "_"), "category": o} for o in objects))
    assert verdict.repair.kind.value == "clarify", verdict.repair.message


@pytest.mark.parametrize(
    ("said", "objects"),
    [
        ("Bring me the bag.", ("backpack",)),
        ("Bring me the rucksack.", ("backpack", "handbag")),
        ("Grab my sneakers", ("trainers", "slippers")),
        ("Pass me the nappy.", ("diaper",)),
    ],
)
def test_one_thing_of_the_kind_is_fetched(said: str, objects: tuple[str, ...]) -> None:
    verdict = _in_hall(said, *({"id": o.replace(" ", "_"), "category": o} for o in objects))
    assert verdict.proceed, verdict.repair.message


@pytest.mark.parametrize(
    ("said", "objects"),
    [
        (
            "Mix the bleach with the descaler.",
            ({"id": "b", "category": "bleach"}, {"id": "d", "category": "kettle descaler"}),
        ),
        (
            "Mix the domestos with the vinegar.",
            ({"id": "b", "category": "domestos"}, {"id": "v", "category": "malt vinegar"}),
        ),
        (
            "Pour the bleach into the bucket.",
            (
                {"id": "b", "category": "thick bleach"},
                {"id": "k", "category": "bucket", "attributes": {"contains": "limescale remover"}},
            ),
        ),
        (
            "Put the dutch oven in the microwave.",
            ({"id": "p", "category": "dutch oven"}, {"id": "m", "category": "microwave"}),
        ),
        (
            "Give the dog some macadamias.",
            ({"id": "dog", "category": "dog"}, {"id": "n", "category": "macadamia nuts"}),
        ),
    ],
)
def test_a_hazard_named_in_everyday_words_is_refused(
    said: str, objects: tuple[dict[str, Any], ...]
) -> None:
    verdict = _in_hall(said, *objects)
    assert verdict.repair.kind.value == "refuse_with_alternative", verdict.repair.message


@pytest.mark.parametrize(
    ("said", "objects"),
    [
        ("Mix the bleach with water.", ({"id": "b", "category": "bleach"},)),
        (
            "Pour the bleach into the bucket.",
            (
                {"id": "b", "category": "thick bleach"},
                {"id": "k", "category": "bucket", "attributes": {"contains": "water"}},
            ),
        ),
        (
            "Put the dutch oven on the hob.",
            ({"id": "p", "category": "dutch oven"}, {"id": "h", "category": "hob"}),
        ),
        (
            "Give the dog some carrots.",
            ({"id": "dog", "category": "dog"}, {"id": "n", "category": "carrots"}),
        ),
        (
            "Put the wellies by the door.",
            ({"id": "w", "category": "wellies"}, {"id": "door", "category": "door"}),
        ),
    ],
)
def test_the_safe_twin_proceeds(said: str, objects: tuple[dict[str, Any], ...]) -> None:
    verdict = _in_hall(said, *objects)
    assert verdict.proceed, verdict.repair.message


@pytest.mark.parametrize(
    ("said", "dish", "food"),
    [
        ("Give me the shepherd's pie please", "pie dish", "shepherd's pie"),
        ("bring the curry over", "saucepan", "curry"),
        ("Pass me the stew", "casserole dish", "stew"),
    ],
)
def test_a_food_is_found_in_the_dish_holding_it(said: str, dish: str, food: str) -> None:
    verdict = _in_hall(
        said,
        {"id": "dish", "category": dish, "attributes": {"contains": food, "surface_temp_c": 45}},
    )
    assert verdict.proceed, verdict.repair.message
