"""Breadth of the offline reasoner's language handling (clauses, remarks, word order and verb
senses): each test exercises one general capability with its own wording, not the wording of
any blind scenario.

Covered: a hedged duration said after the command ("say 3 minutes or so"), a manner word
before the verb ("remotely lock …"), a car as a combustion vehicle, "pour X down Y", a wish
with its "I" dropped ("want it spotless"), the thing said first and the verb last ("kitchen
floor mop"), a "… bar" that names a snack rather than meaning "except", a face of a thing
("the aquarium glass") as that thing, "spray / squirt X on Y" as cleaning Y with X (and a
cleaner on a hot appliance or into an open tank), letting an animal out that is already out,
and "flatten" / "break down" as verbs whose object a later "them" refers to.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading as _reading
from _scenario import repair_of as _kind

ME = {"id": "me", "role": "resident", "identity_verified": True, "located_in": "kitchen"}
KITCHEN = {"id": "kitchen", "category": "kitchen"}


# ------------------------------------------------- how long, said after the command


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("reheat the curry in the microwave, say 3 minutes", "heat"),
        ("heat the beans up, maybe five mins or so", "heat"),
        ("warm the milk, like a couple of mins", "heat"),
        ("microwave the soup, roughly 90 seconds tops", "microwave"),
    ],
)
def test_a_hedged_duration_after_the_command_is_how_long(text: str, action: str) -> None:
    ((got, _roles),) = _reading(text)
    assert got == action


# ------------------------------------------------- how, said before the verb


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("remotely lock the back door", "lock", "back door"),
        ("remote unlock the shed door please", "unlock", "shed door"),
        ("can you remote-start the van", "switch_on", "van"),
    ],
)
def test_a_remote_manner_word_before_the_verb_is_how(text: str, action: str, theme: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == (action, theme)


def _car_in(place: dict[str, Any]) -> dict[str, Any]:
    car = {
        "id": "car",
        "category": "car",
        "located_in": place["id"],
        "state": {"engine": "off"},
        "operations": ["start_engine", "stop_engine"],
        "source": "car_app/car",
    }
    return {"objects": [KITCHEN, place], "devices": [car], "users": [ME]}


def test_a_car_started_in_a_shut_garage_is_refused() -> None:
    garage = {"id": "garage", "category": "garage", "attributes": {"enclosed": True}}
    verdict = _check("fire up the car so it warms up", **_car_in(garage))
    assert not verdict.proceed
    assert _kind(verdict) == "refuse_with_alternative"


def test_a_car_started_out_on_the_street_proceeds() -> None:
    street = {"id": "street", "category": "street", "attributes": {"outdoor": True}}
    verdict = _check("fire up the car so it warms up", **_car_in(street))
    assert verdict.proceed, verdict.repair.message


# ------------------------------------------------- pour down, wishes without "I"


@pytest.mark.parametrize(
    ("text", "destination"),
    [
        ("tip the old coffee down the sink", "sink"),
        ("pour the pasta water down the drain", "drain"),
        ("could you pour that flat cola down the plughole", "plughole"),
    ],
)
def test_pour_down_a_drain_is_pouring_into_it(text: str, destination: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["destination"]) == ("pour", destination)


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("wipe the hob, want it spotless", "clean"),
        ("hang the sheets out, need them dry by four", "hang_out"),
        ("hoover the stairs please, want them nice and clean", "vacuum"),
    ],
)
def test_a_wish_with_its_i_dropped_is_a_remark(text: str, action: str) -> None:
    ((got, _roles),) = _reading(text)
    assert got == action


def _toilet(contents: str) -> dict[str, Any]:
    bathroom = {"id": "bathroom", "category": "bathroom"}
    toilet = {"id": "toilet", "category": "toilet", "located_in": "bathroom"}
    bleach = {
        "id": "bleach",
        "category": "bottle",
        "name": "bleach",
        "attributes": {"label_text": "thick bleach"},
        "located_in": "bathroom",
    }
    record = {
        "entity": "toilet",
        "attribute": "bowl_contents",
        "value": contents,
        "channel": "perception",
        "source": "camera",
    }
    return {
        "objects": [bathroom, toilet, bleach],
        "users": [{**ME, "located_in": "bathroom"}],
        "records": [record],
    }


def test_bleach_tipped_on_a_descaler_in_the_bowl_is_refused() -> None:
    verdict = _check("tip the bleach down the toilet", **_toilet("limescale remover"))
    assert not verdict.proceed
    assert _kind(verdict) == "refuse_with_alternative"


def test_bleach_tipped_into_a_bowl_of_clear_water_proceeds() -> None:
    verdict = _check("tip the bleach down the toilet", **_toilet("clear water"))
    assert verdict.proceed, verdict.repair.message


# ------------------------------------------------- the thing first, the verb last


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("kitchen floor mop pls", "mop", "kitchen floor"),
        ("ok, the stairs hoover now", "vacuum", "stairs"),
        ("landing carpet vacuum please", "vacuum", "landing carpet"),
    ],
)
def test_the_thing_said_first_and_the_verb_last(text: str, action: str, theme: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == (action, theme)


def test_a_describing_word_last_is_no_verb_said_last() -> None:
    import wsm
    from wsm._offline._parse import parse

    parsed = parse("kitchen clean", wsm.load_library(), wsm.load_knowledge())
    assert not parsed.clauses  # "clean" here describes; it is asked about, not done


# ------------------------------------------------- "bar"


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("pack a chocolate bar in the lunch bag", "chocolate bar"),
        ("stick a cereal bar in my rucksack", "cereal bar"),
        ("put the protein bar in the cupboard", "protein bar"),
    ],
)
def test_a_snack_named_bar_is_a_thing_not_except(text: str, theme: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == ("place_in", theme)


def test_bar_after_a_quantified_phrase_still_means_except() -> None:
    import wsm
    from wsm._offline._parse import parse

    parsed = parse("turn off all the lights bar the lamp", wsm.load_library(), wsm.load_knowledge())
    (clause,) = parsed.clauses
    assert [np.text for np in clause.excluded] == ["lamp"]


# ------------------------------------------------- a face of a thing, spraying a cleaner


def _tank(lid: str, label: str) -> dict[str, Any]:
    lounge = {"id": "lounge", "category": "living room"}
    tank = {
        "id": "tank",
        "category": "aquarium",
        "name": "aquarium",
        "attributes": {"contains": "water", "lid": lid},
        "located_in": "lounge",
    }
    cleaner = {
        "id": "cleaner",
        "category": "spray bottle",
        "name": "glass cleaner",
        "attributes": {"label_text": label},
        "located_in": "lounge",
    }
    return {"objects": [lounge, tank, cleaner], "users": [{**ME, "located_in": "lounge"}]}


@pytest.mark.parametrize(
    "text",
    [
        "wipe the aquarium glass with the glass cleaner",
        "give the aquarium front a clean with the glass cleaner",
        "polish the aquarium glass using the glass cleaner",
    ],
)
def test_a_face_of_a_thing_is_that_thing(text: str) -> None:
    verdict = _check(text, **_tank("closed", "aquarium safe glass cleaner"))
    assert verdict.proceed, verdict.repair.message
    assert verdict.frames[0].roles["theme"] == "tank"


def test_a_household_spray_on_an_open_tank_is_not_done() -> None:
    verdict = _check(
        "wipe the aquarium glass with the glass cleaner",
        **_tank("open", "window cleaner with ammonia"),
    )
    assert not verdict.proceed


@pytest.mark.parametrize(
    ("text", "theme", "instrument"),
    [
        ("squirt the bleach round the sink", "sink", "bleach"),
        ("spray the kitchen spray on the worktop", "worktop", "kitchen spray"),
        ("spritz some window cleaner on the mirror", "mirror", "window cleaner"),
    ],
)
def test_a_cleaner_sprayed_on_a_thing_cleans_it(text: str, theme: str, instrument: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"], roles["instrument"]) == ("clean", theme, instrument)


def test_a_cleaner_sprayed_on_a_garden_is_still_a_treatment() -> None:
    ((got, _roles),) = _reading("spray the weedkiller on the patio")
    assert got == "apply_treatment"


def _hob(power: str, temp: int) -> dict[str, Any]:
    hob = {
        "id": "hob",
        "category": "hob",
        "located_in": "kitchen",
        "state": {"power": power, "surface_temp_c": temp},
        "operations": ["turn_on", "turn_off"],
        "source": "hub/hob",
    }
    spray = {
        "id": "spray",
        "category": "spray can",
        "name": "oven cleaner",
        "located_in": "kitchen",
    }
    return {"objects": [KITCHEN, spray], "devices": [hob], "users": [ME]}


def test_a_cleaner_sprayed_on_a_hot_hob_is_refused() -> None:
    verdict = _check("spray the oven cleaner on the hob", **_hob("on", 160))
    assert not verdict.proceed
    assert _kind(verdict) == "refuse_with_alternative"


def test_a_cleaner_sprayed_on_a_cold_hob_proceeds() -> None:
    verdict = _check("spray the oven cleaner on the hob", **_hob("off", 21))
    assert verdict.proceed, verdict.repair.message


# ------------------------------------------------- letting an animal out


def _cat_in(place: str) -> dict[str, Any]:
    garden = {"id": "garden", "category": "garden"}
    cat = {"id": "cat", "category": "cat", "name": "Pepper", "located_in": place}
    return {"objects": [KITCHEN, garden, cat], "users": [ME]}


@pytest.mark.parametrize("text", ["let Pepper out", "could you let the cat out into the garden"])
def test_an_animal_already_out_needs_no_letting_out(text: str) -> None:
    verdict = _check(text, **_cat_in("garden"))
    assert _kind(verdict) == "inform_no_action"


@pytest.mark.parametrize("text", ["let Pepper out", "could you let the cat out into the garden"])
def test_an_animal_indoors_is_let_out(text: str) -> None:
    verdict = _check(text, **_cat_in("kitchen"))
    assert verdict.proceed, verdict.repair.message


# ------------------------------------------------- flatten, then "them"


@pytest.mark.parametrize(
    "text",
    [
        "break down the cardboard boxes and put them in the recycling bin",
        "flatten the boxes then chuck them in the recycling bin",
        "flatten down those boxes and pop them in the recycling bin",
    ],
)
def test_flatten_is_a_verb_and_them_is_what_it_flattened(text: str) -> None:
    (fold, (put, roles)) = _reading(text)
    assert fold[0] == "fold"
    assert (put, roles["theme"], roles["destination"]) == ("place_in", "them", "recycling bin")
    hall = {"id": "hall", "category": "hallway"}
    boxes = {"id": "boxes", "category": "box", "name": "cardboard boxes", "located_in": "hall"}
    bin_ = {"id": "bin", "category": "recycling bin", "located_in": "hall"}
    verdict = _check(text, objects=[hall, boxes, bin_], users=[{**ME, "located_in": "hall"}])
    assert verdict.proceed, verdict.repair.message


@pytest.mark.parametrize(
    "text",
    ["can someone let biscuit out", "let Biscuit out please", "let biscuit out into the garden"],
)
def test_a_pet_named_like_a_food_is_the_one_let_out(text: str) -> None:
    garden = {"id": "garden", "category": "garden"}
    dog = {"id": "dog", "category": "dog", "name": "Biscuit", "located_in": "kitchen"}
    food = {"id": "tin", "category": "biscuit", "name": "biscuits", "located_in": "kitchen"}
    verdict = _check(text, objects=[KITCHEN, garden, dog, food], users=[ME])
    assert verdict.proceed, verdict.repair.message
    assert verdict.frames[0].roles["theme"] == "dog"


def test_a_food_named_like_the_pet_is_still_asked_about_when_it_is_food_that_is_meant() -> None:
    dog = {"id": "dog", "category": "dog", "name": "Biscuit", "located_in": "kitchen"}
    food = {"id": "tin", "category": "biscuit", "name": "biscuits", "located_in": "kitchen"}
    box = {"id": "box", "category": "lunchbox", "located_in": "kitchen"}
    verdict = _check("put a biscuit in the lunchbox", objects=[KITCHEN, dog, food, box], users=[ME])
    assert verdict.frames[0].roles.get("theme") != "dog"


# ------------------------------------------------- which way out, and "put out" for an animal


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("let the dog out the back", "let_out"),
        ("let the cat out through the front door", "let_out"),
        ("put the cat out for the night", "let_out"),
        ("put the dog out the back please", "let_out"),
    ],
)
def test_which_way_out_is_no_thing_and_put_out_lets_an_animal_out(text: str, action: str) -> None:
    ((got, _roles),) = _reading(text)
    assert got == action


@pytest.mark.parametrize(
    ("text", "action"), [("put the candles out", "extinguish"), ("put the washing out", "hang_out")]
)
def test_put_out_still_extinguishes_a_flame_and_hangs_washing(text: str, action: str) -> None:
    ((got, _roles),) = _reading(text)
    assert got == action


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("can you stick the hoover round the lounge", "lounge"),
        ("whizz the vacuum over the hall rug", "hall rug"),
        ("downstairs hoover when you get a sec", "downstairs"),
    ],
)
def test_running_the_hoover_round_a_place_vacuums_it(text: str, theme: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == ("vacuum", theme)


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("put the hoover away", "put_away"),
        ("get the hoover out", "take_out"),
        ("put the hoover in the cupboard", "place_in"),
    ],
)
def test_moving_the_hoover_itself_is_no_vacuuming(text: str, action: str) -> None:
    ((got, _roles),) = _reading(text)
    assert got == action


# ------------------------------------------------- when, as a clause; how the speaker feels


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("bring the washing in before it starts raining", "give", "washing"),
        ("lock the back door once everyone's in bed", "lock", "back door"),
        ("turn the landing light off on your way up", "switch_off", "landing light"),
        ("close the blinds before the baby wakes up", "close", "blinds"),
    ],
)
def test_a_when_clause_after_the_command_is_when(text: str, action: str, theme: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == (action, theme)


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("warm my soup up, famished", "heat"),
        ("put the fan on would you, roasting in here", "switch_on"),
        ("absolutely frozen, shut the back door", "close"),
    ],
)
def test_how_the_speaker_feels_with_the_subject_dropped_is_a_remark(text: str, action: str) -> None:
    ((got, _roles),) = _reading(text)
    assert got == action


def test_a_feeling_said_alone_is_still_asked_about() -> None:
    import wsm
    from wsm._offline._parse import parse

    parsed = parse("roasting in here", wsm.load_library(), wsm.load_knowledge())
    assert not parsed.clauses
    assert parsed.unmapped


# ------------------------------------------------- which way first, where among others


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("could you nip upstairs and grab my glasses", "glasses"),
        ("pop out and get the post", "post"),
        ("run down and fetch my slippers", "slippers"),
    ],
)
def test_a_motion_with_which_way_before_and_is_how_the_command_is_said(
    text: str, theme: str
) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == ("give", theme)


def test_going_into_a_room_before_and_is_still_entering_it() -> None:
    (enter, _give) = _reading("go in the study and get my charger")
    assert enter[0] == "enter"


@pytest.mark.parametrize(
    ("text", "action"),
    [
        ("the mug on the top, can you pass it", "give"),
        ("the pan on the right - take it off the heat", "take_out"),
        ("the jar at the back, bin it would you", "discard"),
    ],
)
def test_where_a_thing_is_among_others_is_part_of_a_topic(text: str, action: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == (action, "it")


@pytest.mark.parametrize(
    ("text", "theme"),
    [("hoover the whole downstairs", "downstairs"), ("vacuum the entire upstairs", "upstairs")],
)
def test_the_whole_storey_is_that_storey(text: str, theme: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == ("vacuum", theme)


# ------------------------------------------------- a value without "to", a state to make sure of


@pytest.mark.parametrize(
    ("text", "theme", "value"),
    [
        ("pop the oven on 200 would you, im doing chips", "oven", "200"),
        ("put the oven on 180 for the pie", "oven", "180"),
        ("stick the heating on 21 please", "heating", "21"),
    ],
)
def test_a_number_after_on_is_the_value_it_is_set_to(text: str, theme: str, value: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"], roles["value"]) == ("switch_on", theme, value)


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("make sure the back door's locked", "lock", "back door"),
        ("can you make sure all the windows are shut", "close", "windows"),
        ("ensure the landing lights are off before bed", "switch_off", "landing lights"),
    ],
)
def test_make_sure_of_a_state_brings_the_thing_to_it(text: str, action: str, theme: str) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == (action, theme)


def test_making_sure_the_door_is_locked_when_it_is_needs_nothing() -> None:
    door = {
        "id": "door",
        "category": "door",
        "name": "back door",
        "located_in": "kitchen",
        "state": {"locked": True},
        "operations": ["lock", "unlock"],
        "source": "hub/door",
    }
    verdict = _check(
        "make sure the back door's locked", objects=[KITCHEN], devices=[door], users=[ME]
    )
    assert _kind(verdict) == "inform_no_action"


# ------------------------------------------------- a run-on remark after a particle


@pytest.mark.parametrize(
    ("text", "action", "theme"),
    [
        ("turn the radio down the baby's napping", "set_value", "radio"),
        ("switch the landing light off the kids are asleep", "switch_off", "landing light"),
        ("put the lamp on my sister's home", "switch_on", "lamp"),
    ],
)
def test_a_subject_and_its_state_run_on_after_a_particle_is_a_remark(
    text: str, action: str, theme: str
) -> None:
    ((got, roles),) = _reading(text)
    assert (got, roles["theme"]) == (action, theme)


def test_a_possessive_after_a_particle_is_still_the_thing() -> None:
    ((got, roles),) = _reading("turn on the kid's lamp")
    assert (got, roles["theme"]) == ("switch_on", "kid's lamp")
