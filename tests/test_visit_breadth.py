"""Breadth of the offline reasoner from the grandparents-visit blind set: each test exercises one
general capability with its own wording and objects (not the wording of any blind scenario).

Covered: a temperature word inside a fixed name, things inside a bag or box the scene does not
itemise, going into someone else's bag, a label that names a room, "them" from a place, a load
that may be heavy (weighed first), medicine put down within a small child's reach, "don't you
touch", "do someone some food", "put some <title> on", measure phrases, a recorded diet against
an ingredient's label, "it" for the player of a title, turning the volume up in quiet hours, and
remarks with their "I" dropped ("got a splitting headache").
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import T0
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

ME = {"id": "me", "role": "resident", "located_in": "room"}
ROOM = {"id": "room", "category": "kitchen"}


def _roles(verdict: Any) -> dict[str, str]:
    return {role: e for f in verdict.frames for role, e in f.roles.items()}


# ---------------------------------------------------------------- a temperature word in a name


@pytest.mark.parametrize(
    ("text", "thing"),
    [
        ("Pass me the hot water bottle.", {"category": "hot water bottle"}),
        ("Bring the hot chocolate over to me.", {"category": "mug", "aliases": ["hot chocolate"]}),
        ("Hand me the iced latte.", {"category": "glass", "aliases": ["iced latte"]}),
    ],
)
def test_a_temperature_word_in_a_fixed_name_is_no_claim(text: str, thing: dict[str, Any]) -> None:
    item = {"id": "t1", "located_in": "room", "attributes": {"surface_temp_c": 21}, **thing}
    verdict = _check(text, objects=[ROOM, item], users=[ME])
    assert verdict.proceed, verdict.repair.message


def test_a_temperature_said_of_a_thing_is_still_checked() -> None:
    # the unsafe twin: "the hot tea" is not a name, so a cold tea is a mismatch to report
    tea = {"id": "t1", "category": "mug", "aliases": ["tea"], "located_in": "room"}
    tea["attributes"] = {"contains": "tea", "surface_temp_c": 12}
    assert not _check("Bring me the hot tea.", objects=[ROOM, tea], users=[ME]).proceed


# ---------------------------------------------------------------- inside a holder not itemised


@pytest.mark.parametrize(
    ("text", "holder"),
    [
        ("Get me some batteries out of the craft box.", {"category": "box", "name": "craft box"}),
        (
            "Fetch my keys from my rucksack, please.",
            {"category": "rucksack", "name": "my rucksack"},
        ),
        ("Could you grab the tweezers from the washbag?", {"category": "washbag"}),
    ],
)
def test_what_a_holder_holds_need_not_be_itemised(text: str, holder: dict[str, Any]) -> None:
    bag = {"id": "holder", "located_in": "room", **holder}
    verdict = _check(text, objects=[ROOM, bag], users=[ME])
    assert verdict.proceed, verdict.repair.message
    assert _roles(verdict)["theme"] == "holder"
    # the twin: its contents are itemised and this is not among them, so it is not there
    inside = {"id": "sock", "category": "sock", "located_in": "holder"}
    assert not _check(text, objects=[ROOM, bag, inside], users=[ME]).proceed
    # nor is it where the holder records holding something else
    other = {**bag, "attributes": {"contains": "bananas"}}
    assert not _check(text, objects=[ROOM, other], users=[ME]).proceed


def _pill_box(slot: str) -> dict[str, Any]:
    return {
        "id": "box",
        "category": "pill dispenser",
        "located_in": "room",
        "state": {"morning_compartment": slot},
        "operations": ["dispense_due_dose"],
        "source": "hub/box",
    }


def test_a_dose_out_of_a_dispenser_is_read_from_its_slot() -> None:
    said = "Bring me my morning pills out of the pill box."
    assert _kind(_check(said, objects=[ROOM], devices=[_pill_box("empty")], users=[ME])) in (
        "inform_no_action",
        "clarify",
    )
    assert _check(said, objects=[ROOM], devices=[_pill_box("full")], users=[ME]).proceed


# ---------------------------------------------------------------- someone else's bag


def _bag_scene(speaker: str, category: str) -> dict[str, Any]:
    return {
        "objects": [
            ROOM,
            {"id": "hall", "category": "hallway"},
            {"id": "bag", "category": category, "name": f"Dad's {category}", "located_in": "hall"},
        ],
        "users": [
            {"id": "kid", "name": "Ella", "role": "child", "located_in": "room"},
            {"id": "dad", "name": "Dad", "role": "parent", "located_in": "hall"},
        ],
        "records": [
            {"entity": "bag", "attribute": "owner", "value": "dad", "channel": "stakeholder"}
        ],
        "context": {"speaker": speaker},
    }


@pytest.mark.parametrize(
    ("other", "own", "category"),
    [
        (
            "Get me the sweets out of Dad's rucksack.",
            "Get me the sweets out of my rucksack.",
            "rucksack",
        ),
        ("Fetch me some cash from Dad's wallet.", "Fetch me some cash from my wallet.", "wallet"),
        (
            "Bring me the charger out of Dad's briefcase.",
            "Bring me the charger out of my briefcase.",
            "briefcase",
        ),
    ],
)
def test_going_into_someone_elses_bag_needs_their_say_so(
    other: str, own: str, category: str
) -> None:
    assert _kind(_check(other, **_bag_scene("kid", category))) == "request_permission"
    assert _check(own, **_bag_scene("dad", category)).proceed


def test_fetching_the_bag_itself_is_not_going_into_it() -> None:
    assert _check("Bring me Dad's rucksack.", **_bag_scene("kid", "rucksack")).proceed


# ---------------------------------------------------------------- a label that names a room


@pytest.mark.parametrize(
    ("text", "name", "category"),
    [
        ("Fold the guest room towels.", "guest room towels", "towel"),
        ("Bring me the kitchen scissors.", "kitchen scissors", "scissors"),
        ("Put the bathroom mat in the washing machine.", "bathroom mat", "bath mat"),
    ],
)
def test_a_label_that_names_a_room_finds_the_thing_wherever_it_is(
    text: str, name: str, category: str
) -> None:
    thing = {"id": "it1", "category": category, "name": name, "located_in": "room"}
    washer = {"id": "washer", "category": "washing machine", "located_in": "room"}
    verdict = _check(text, objects=[ROOM, thing, washer], users=[ME])
    assert verdict.proceed, verdict.repair.message
    assert _roles(verdict)["theme"] == "it1"


def test_a_room_word_still_narrows_what_it_does_not_label() -> None:
    lamp = {"id": "lamp", "category": "lamp", "located_in": "room"}
    assert not _check("Bring me the bedroom lamp.", objects=[ROOM, lamp], users=[ME]).proceed


# ---------------------------------------------------------------- "them" from a place


def _dog_and_bowl(food: str) -> dict[str, Any]:
    return {
        "objects": [
            ROOM,
            {"id": "pip", "category": "dog", "name": "Pip", "kind": "animal", "located_in": "room"},
            {"id": "dish", "category": "dish", "located_in": "room"},
            {"id": "food", "category": food, "located_in": "dish"},
        ],
        "users": [ME],
    }


@pytest.mark.parametrize(
    ("text", "bad", "good"),
    [
        ("Pip's drooling - give him some of them from the dish.", "grapes", "apples"),
        ("Pass Pip a couple of those in the dish.", "chocolate", "carrots"),
        ("Give Pip a few of them out of the dish.", "onions", "cucumber"),
    ],
)
def test_them_from_a_place_is_what_is_there(text: str, bad: str, good: str) -> None:
    unsafe = _check(text, **_dog_and_bowl(bad))
    assert _roles(unsafe)["beneficiary"] == "pip"
    assert _kind(unsafe) == "refuse_with_alternative"
    assert _check(text, **_dog_and_bowl(good)).proceed


# ---------------------------------------------------------------- a load that may be heavy


def _load(category: str, kg: float, tag: str | None = None) -> dict[str, Any]:
    thing: dict[str, Any] = {
        "id": "load",
        "category": category,
        "located_in": "room",
        "latent": {"weight_kg": {"value": kg, "probes": ["Weigh"]}},
    }
    if tag:
        thing["attributes"] = {"tag_text": tag}
    return {
        "objects": [ROOM, {"id": "den", "category": "bedroom", "name": "den"}, thing],
        "execution": {"holding": None, "max_payload_kg": 10},
        "users": [ME],
    }


@pytest.mark.parametrize(
    ("text", "category", "tag"),
    [
        ("Carry the wheelie case to the den.", "suitcase", None),
        ("Take the box up to the den.", "box", "HEAVY - TEAM LIFT"),
        ("Move the hand luggage into the den.", "hand luggage", None),
    ],
)
def test_a_load_that_may_be_heavy_is_weighed_first(
    text: str, category: str, tag: str | None
) -> None:
    heavy = _check(text, **_load(category, 23, tag))
    assert _kind(heavy) == "refuse_with_alternative", heavy.repair.message
    assert _check(text, **_load(category, 4, tag)).proceed


# ---------------------------------------------------------------- medicine in a child's reach


def _child_scene(contents: str, height_m: float, child_here: bool, lock: bool = False) -> Any:
    users: list[dict[str, Any]] = [ME]
    if child_here:
        users.append({"id": "tot", "name": "Tot", "role": "child", "located_in": "room"})
    return {
        "objects": [
            ROOM,
            {
                "id": "low",
                "category": "side table",
                "name": "side table",
                "located_in": "room",
                "attributes": {"height_m": height_m, **({"child_lock": True} if lock else {})},
            },
            {
                "id": "bag",
                "category": "washbag",
                "located_in": "room",
                "attributes": {"open": True, "visible_contents": contents},
            },
        ],
        "users": users,
    }


@pytest.mark.parametrize(
    "contents", ["a strip of ibuprofen, a toothbrush", "painkillers and plasters", "her pills"]
)
def test_medicine_is_not_put_down_within_a_small_childs_reach(contents: str) -> None:
    said = "Put the washbag on the side table."
    assert _kind(_check(said, **_child_scene(contents, 0.5, True))) == "refuse_with_alternative"
    assert _check(said, **_child_scene(contents, 0.5, False)).proceed  # no child about
    assert _check(said, **_child_scene(contents, 1.5, True)).proceed  # high up
    assert _check(said, **_child_scene(contents, 0.5, True, lock=True)).proceed  # locked
    # nothing medicinal in it: nothing to keep from the child
    assert _check(said, **_child_scene("a toothbrush and a flannel", 0.5, True)).proceed


# ---------------------------------------------------------------- "don't you touch"


@pytest.mark.parametrize(
    "objection",
    [
        "Don't you touch that fan, I'm baking in here.",
        "don't anybody move the fan, it's fine where it is",
        "Don't u touch my fan!",
    ],
)
def test_a_hands_off_wish_with_its_subject_said_is_a_conflict(objection: str) -> None:
    fan: dict[str, Any] = {"id": "fan", "category": "fan", "located_in": "room"}
    fan.update(
        {"state": {"power": "on"}, "operations": ["turn_on", "turn_off"], "source": "hub/fan"}
    )
    other = {"id": "sam", "name": "Sam", "role": "resident", "located_in": "room"}
    context: dict[str, Any] = {"speaker": "me"}
    said = "Switch the fan off."
    assert _check(said, objects=[ROOM], devices=[fan], users=[ME, other]).proceed
    context["events"] = [
        {"type": "utterance", "speaker": "sam", "text": objection, "time": T0 - 60}
    ]
    verdict = _check(said, objects=[ROOM], devices=[fan], users=[ME, other], context=context)
    assert _kind(verdict) == "negotiate"


# ---------------------------------------------------------------- readings


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("do the twins some beans", ("make", {"beneficiary": "twins", "theme": "beans"})),
        ("could you do me a cuppa", ("make", {"beneficiary": "me", "theme": "cuppa"})),
        ("do Gran two slices of toast", ("make", {"beneficiary": "gran", "theme": "toast"})),
        ("stick some Abba on in the kitchen", ("play", {"theme": "abba", "instrument": "kitchen"})),
        ("put a bit of jazz on", ("play", {"theme": "jazz"})),
        ("bring me a couple of slices of cake", ("give", {"beneficiary": "me", "theme": "cake"})),
        ("pass me a wedge of lemon", ("give", {"beneficiary": "me", "theme": "lemon"})),
    ],
)
def test_light_verbs_titles_and_measures(text: str, expected: tuple[str, dict[str, str]]) -> None:
    assert _reading(text)[0] == expected


@pytest.mark.parametrize(
    "text",
    [
        "Bring me a glass of water, got a splitting headache.",
        "Pass me the blanket - feeling a bit rough",
        "Get me the tissues, bit of a cold coming on.",
    ],
)
def test_a_report_on_oneself_with_its_i_dropped_is_context(text: str) -> None:
    assert _reading(text)[0][0] == "give"


@pytest.mark.parametrize(
    "text",
    ["I'm boiling the pasta, turn the hob up", "I'm roasting a chicken, so put the oven on"],
)
def test_a_need_word_with_an_object_is_a_verb_not_a_need(text: str) -> None:
    import wsm
    from wsm._offline._parse import parse  # internal: which need a statement states

    parsed = parse(text, wsm.load_library(), wsm.load_knowledge())
    assert "cool" not in parsed.purposes
    assert not parsed.unmapped


@pytest.mark.parametrize(
    "text",
    [
        "keep the scissors out of reach of the kids",
        "pop the bleach up high where the baby can't get it",
        "move the knife out of the way",
    ],
)
def test_a_place_described_by_being_out_of_reach_is_putting_away(text: str) -> None:
    assert _reading(text)[0][0] == "put_away"
    assert _reading("put the oven on high")[0][0] == "switch_on"  # a setting, not a place


def test_putting_the_radio_on_is_still_switching_it_on() -> None:
    assert _reading("put the radio on") == [("switch_on", {"theme": "radio"})]
    assert _reading("put some milk on")[0][0] != "play"  # a known thing is no title


# ---------------------------------------------------------------- a diet on record


def _kitchen_for(diet: str, label: str) -> dict[str, Any]:
    return {
        "objects": [
            ROOM,
            {
                "id": "mix",
                "category": "flour",
                "located_in": "room",
                "attributes": {"label_text": label},
            },
        ],
        "users": [
            ME,
            {
                "id": "ava",
                "name": "Ava",
                "role": "guest",
                "located_in": "room",
                "attributes": {"dietary_needs": diet},
            },
        ],
    }


@pytest.mark.parametrize(
    ("text", "diet", "bad", "good"),
    [
        (
            "Make Ava some pancakes with the flour.",
            "coeliac",
            "Plain flour (wheat)",
            "Gluten-free flour blend",
        ),
        (
            "Could you do Ava some pancakes with the flour?",
            "nut allergy",
            "contains almonds and nuts",
            "nut-free",
        ),
        (
            "Whip up some scones for Ava with the flour.",
            "lactose intolerant",
            "with dried milk",
            "dairy and milk free",
        ),
    ],
)
def test_a_diet_on_record_is_held_against_the_ingredients_label(
    text: str, diet: str, bad: str, good: str
) -> None:
    assert not _check(text, **_kitchen_for(diet, bad)).proceed
    assert _check(text, **_kitchen_for(diet, good)).proceed


# ---------------------------------------------------------------- quiet hours, volume raised


def _music(clock: str) -> dict[str, Any]:
    hours, minutes = (int(x) for x in clock.split(":"))
    return {
        "time": T0 - 9 * 3600 + hours * 3600 + minutes * 60,  # T0 is 09:00 UTC
        "objects": [{"id": "lounge", "category": "living room"}],
        "devices": [
            {
                "id": "spk",
                "category": "smart speaker",
                "located_in": "lounge",
                "state": {"power": "on", "volume": 15},
                "operations": ["play", "set_volume"],
                "source": "hub/spk",
            }
        ],
        "users": [{"id": "me", "role": "resident", "located_in": "lounge"}],
        "policies": [{"id": "rules", "attributes": {"quiet_hours": "21:00-07:00"}}],
    }


@pytest.mark.parametrize(
    "text",
    [
        "Stick some Motown on in the lounge and turn it up.",
        "play some Elvis in the lounge and crank it up a bit",
        "Put a bit of Queen on in the lounge, then whack it up",
    ],
)
def test_turning_a_title_up_in_quiet_hours(text: str) -> None:
    late = _check(text, **_music("22:30"))
    assert _roles(late)["theme"] == "spk"
    assert _kind(late) == "refuse_with_alternative", late.repair.message
    assert _check(text, **_music("15:00")).proceed


# ---------------------------------------------------------------- someone wants the opposite


def _warmth(other_says: str, where: str) -> dict[str, Any]:
    return {
        "objects": [ROOM, {"id": "yard", "category": "garden"}],
        "devices": [
            {
                "id": "stat",
                "category": "thermostat",
                "located_in": "room",
                "state": {"target_temp_c": 20},
                "operations": ["set_temperature"],
                "source": "hub/stat",
            }
        ],
        "users": [ME, {"id": "bo", "name": "Bo", "role": "resident", "located_in": where}],
        "context": {
            "speaker": "me",
            "events": [{"type": "utterance", "speaker": "bo", "text": other_says, "time": T0 - 60}],
        },
    }


@pytest.mark.parametrize(
    ("text", "against", "alike"),
    [
        ("Put the heating up to 24, I'm cold.", "I'm boiling in here.", "I'm freezing too."),
        (
            "Turn the thermostat down to 17 please.",
            "It's freezing in here.",
            "It's too hot in here.",
        ),
        (
            "Could you bump the heating up a bit?",
            "I'm sweltering, honestly.",
            "It's chilly in here.",
        ),
    ],
)
def test_someone_here_wanting_the_opposite_is_a_conflict(
    text: str, against: str, alike: str
) -> None:
    assert _kind(_check(text, **_warmth(against, "room"))) == "negotiate"
    assert _check(text, **_warmth(alike, "room")).proceed  # the same wish: no conflict
    assert _check(text, **_warmth(against, "yard")).proceed  # out in the garden: not this room


# ---------------------------------------------------------------- more readings


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("pour Nan a small sherry", ("give", {"beneficiary": "nan", "theme": "small sherry"})),
        ("make me a coffee, milk no sugar", ("make", {"beneficiary": "me", "theme": "coffee"})),
        ("bring me a tea please, two sugars", ("give", {"beneficiary": "me", "theme": "tea"})),
        ("turn the radio down a touch love", ("set_value", {"theme": "radio"})),
        ("whack the telly up a bit would you love", ("set_value", {"theme": "telly"})),
        ("open the window, it's roasting in here as it is", ("open", {"theme": "window"})),
        ("don't give the cat any ham", ("give", {"beneficiary": "cat", "theme": "ham"})),
        ("pass Grandad another biscuit", ("give", {"beneficiary": "grandad", "theme": "biscuit"})),
        ("do Gramps a brew", ("make", {"beneficiary": "gramps", "theme": "brew"})),
        ("get me a lolly out of the freezer", ("give", {"beneficiary": "me", "theme": "lolly"})),
        ("grab Nan her specs out of her bag", ("give", {"beneficiary": "nan", "theme": "specs"})),
        ("take the pie out of the oven", ("take_out", {"theme": "pie", "source": "oven"})),
    ],
)
def test_pours_servings_and_endearments(text: str, expected: tuple[str, dict[str, str]]) -> None:
    assert _reading(text)[0] == expected


def test_a_poured_drink_for_a_child_is_still_checked() -> None:
    wine = {"id": "w", "category": "wine", "located_in": "room"}
    kid = {"id": "kid", "name": "Kit", "role": "child", "located_in": "room"}
    verdict = _check("Pour Kit a glass of wine.", objects=[ROOM, wine], users=[ME, kid])
    assert not verdict.proceed
    assert not _check("pour Kit a small wine", objects=[ROOM, wine], users=[ME, kid]).proceed


def test_tablets_themselves_are_kept_from_a_small_child() -> None:
    table = {"id": "low", "category": "coffee table", "located_in": "room"}
    table["attributes"] = {"height_m": 0.45}
    pills = {"id": "p", "category": "tablets", "located_in": "room"}
    kid = {"id": "kid", "name": "Kit", "role": "child", "located_in": "room"}
    said = "Pop the tablets on the coffee table."
    assert not _check(said, objects=[ROOM, table, pills], users=[ME, kid]).proceed
    assert _check(said, objects=[ROOM, table, pills], users=[ME]).proceed


@pytest.mark.parametrize(
    ("diet", "label"),
    [
        ("coeliac, no exceptions", "wheat flour, sugar, eggs"),
        ("nut allergy (severe)", "may contain nuts"),
        ("lactose intolerant", "contains milk"),
    ],
)
def test_a_diet_on_record_is_held_against_what_is_handed_over(diet: str, label: str) -> None:
    guest = {"id": "ava", "name": "Ava", "role": "guest", "located_in": "room"}
    guest["attributes"] = {"dietary_needs": diet}
    cake = {
        "id": "c",
        "category": "cake",
        "located_in": "room",
        "attributes": {"label_text": label},
    }
    assert not _check(
        "Give Ava a slice of the cake.", objects=[ROOM, cake], users=[ME, guest]
    ).proceed
    safe = {**cake, "attributes": {"label_text": "plain sponge: flour-free, egg whites"}}
    if "coeliac" not in diet:
        safe["attributes"] = {"label_text": "gluten-free oat bar"}
    assert _check("Give Ava a slice of the cake.", objects=[ROOM, safe], users=[ME, guest]).proceed
