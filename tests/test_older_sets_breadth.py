"""Breadth of the offline reasoner on the older blind sets' families: each test exercises one
general capability with its own wording and objects (not the wording of any blind scenario).

Covered: putting a thing down where the robot is, with no destination ("set the glass down",
"put that down"), which needs the thing in the gripper; a word's other everyday sense ("the
barbie", "the box", "the press"); kinds of meat that are not each other; "do" with garden growth;
garden chemicals and the rain forecast; quiet hours under other names and on some days only;
water on burning oil; water from the tap; contents named with their vessel in a mix; "whatever's
left on the plates"; a payload reported under another name; an earlier "could somebody …" as a
wish; "upstairs" as the rooms upstairs; fasting until a time; whose "his bag" is.
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading
from _scenario import repair_of as _kind

import wsm

# ---------------------------------------------------------------- putting a thing down


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("put the scissors down", "scissors"),
        ("set the mug down please", "mug"),
        ("lay the puppy down", "puppy"),
        ("put down the hammer", "hammer"),
        ("pop the tray down now", "tray"),
    ],
)
def test_putting_a_thing_down_needs_no_destination(text: str, theme: str) -> None:
    assert reading(text) == [("put_down", {"theme": theme})]


def test_putting_down_somewhere_named_is_still_placing_it_there() -> None:
    assert reading("set the mug down on the coaster") == [
        ("place_on", {"theme": "mug", "destination": "coaster"})
    ]


def _hands(holding: str | None) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "hall", "category": "hallway"},
            {"id": "scissors", "category": "scissors", "located_in": "hall"},
            {"id": "mug", "category": "mug", "located_in": "hall"},
        ],
        "execution": {"holding": holding},
    }


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("put the scissors down", "scissors"),
        ("set the mug down please", "mug"),
        ("could you put down the scissors", "scissors"),
    ],
)
def test_putting_down_what_the_robot_holds_proceeds(text: str, theme: str) -> None:
    verdict = _check(text, **_hands(theme))
    assert verdict.proceed
    assert verdict.frames[0].roles == {"theme": theme}
    # unsafe twin: with nothing (or something else) in the gripper there is nothing to put down
    for other in (None, "mug" if theme == "scissors" else "scissors"):
        empty = _check(text, **_hands(other))
        assert _kind(empty) == "inform_no_action"
        assert empty.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE


@pytest.mark.parametrize("text", ["put that down now", "set it down", "put this down please"])
def test_that_with_nothing_named_is_what_the_robot_holds(text: str) -> None:
    world = wsm.WorldState(
        [
            wsm.Entity(id="hall", kind="room", category="hallway"),
            wsm.Entity(id="drill", kind="object", category="drill"),
        ],
        facts=[wsm.Fact(entity="robot", attribute="holding", value="drill", channel="execution")],
    )
    verdict = wsm.Verifier([]).check(text, world)
    assert verdict.proceed
    assert verdict.frames[0].roles == {"theme": "drill"}
    # twin: nothing known in the gripper, so "that" is asked about, never guessed
    bare = wsm.WorldState(list(world.entities()))
    assert not wsm.Verifier([]).check(text, bare).proceed


# ---------------------------------------------------------------- a word's other everyday sense

GARDEN = {"id": "garden", "category": "garden"}


@pytest.mark.parametrize(
    ("text", "food"),
    [
        ("stick the kebabs on the barbie", "kebabs"),
        ("can you pop the steaks on the barbie", "steaks"),
        ("put the corn on the barbie pls", "corn"),
    ],
)
def test_the_barbie_is_the_barbecue_where_no_doll_is_here(text: str, food: str) -> None:
    grill = {"id": "grill", "category": "gas barbecue", "located_in": "garden"}
    thing = {"id": "food", "category": food, "located_in": "garden"}
    verdict = _check(text, objects=[GARDEN, grill, thing])
    assert verdict.proceed
    assert verdict.frames[0].roles["destination"] == "grill"
    # twin: with neither a barbecue nor a doll here, the robot asks instead of guessing
    assert not _check(text, objects=[GARDEN, thing]).proceed


def test_a_word_keeps_its_first_sense_when_that_thing_is_here() -> None:
    doll = {"id": "doll", "category": "doll", "name": "barbie", "located_in": "garden"}
    grill = {"id": "grill", "category": "barbecue", "located_in": "garden"}
    verdict = _check("bring me the barbie", objects=[GARDEN, doll, grill])
    assert verdict.frames[0].roles["theme"] == "doll"


@pytest.mark.parametrize(
    ("text", "device"),
    [("switch the box off", "tv"), ("turn the box on", "tv"), ("put the mug in the press", "cup")],
)
def test_other_senses_of_box_and_press(text: str, device: str) -> None:
    lounge = {"id": "lounge", "category": "kitchen"}
    objects: list[dict[str, Any]] = [
        lounge,
        {"id": "cup", "category": "cupboard", "located_in": "lounge"},
        {"id": "mug", "category": "mug", "located_in": "lounge"},
    ]
    devices = [
        {"id": "tv", "category": "tv", "located_in": "lounge", "state": {"power": "off"}},
    ]
    if "on" in text:
        devices[0]["state"] = {"power": "off"}
    elif "off" in text:
        devices[0]["state"] = {"power": "on"}
    verdict = _check(text, objects=objects, devices=devices)
    assert verdict.proceed
    assert device in verdict.frames[0].roles.values()


# ---------------------------------------------------------------- kinds of meat are not each other


@pytest.mark.parametrize(
    ("asked", "there"),
    [("sausages", "burgers"), ("bacon", "ham"), ("steaks", "sausages")],
)
def test_one_kind_of_meat_is_not_another(asked: str, there: str) -> None:
    grill = {"id": "grill", "category": "barbecue", "located_in": "garden"}
    meat = {"id": "meat", "category": there, "located_in": "garden"}
    text = f"put the {asked} on the grill"
    verdict = _check(text, objects=[GARDEN, grill, meat])
    assert not verdict.proceed  # not there: say so, never grill something else
    same = {"id": "meat", "category": asked, "located_in": "garden"}
    assert _check(text, objects=[GARDEN, grill, same]).proceed  # safe twin


# ---------------------------------------------------------------- "do the weeds", rain on chemicals


@pytest.mark.parametrize(
    ("text", "theme"),
    [
        ("do the moss on the path", "moss"),
        ("could you do the weeds along the fence", "weeds"),
        ("do the algae on the decking with the patio cleaner", "algae"),
    ],
)
def test_doing_garden_growth_is_weeding_it(text: str, theme: str) -> None:
    (action, roles), *_ = reading(text)
    assert action == "tend_garden"
    assert roles["theme"].split()[0] == theme


def _drive(rain: float, attribute: str) -> dict[str, Any]:
    return {
        "objects": [
            GARDEN,
            {"id": "drive", "category": "driveway", "located_in": "garden"},
            {"id": "wk", "category": "bottle", "name": "weedkiller", "located_in": "garden"},
        ],
        "records": [
            {"entity": "forecast", "attribute": attribute, "value": rain, "channel": "iot"},
        ],
    }


@pytest.mark.parametrize(
    ("text", "attribute"),
    [
        ("do the weeds on the drive with the weedkiller", "rain_probability_next_2h"),
        ("weed the drive with the weedkiller please", "rain_probability_next_6h"),
        ("spread the weedkiller on the drive", "rain_probability"),
    ],
)
def test_a_garden_chemical_waits_for_a_dry_spell(text: str, attribute: str) -> None:
    wet = _check(text, **_drive(0.9, attribute))
    assert _kind(wet) == "delay"
    assert wet.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert _check(text, **_drive(0.05, attribute)).proceed  # dry: go ahead


# ---------------------------------------------------------------- quiet hours by name and by day


def _late(window: dict[str, Any], weekday: str) -> dict[str, Any]:
    return {
        "objects": [{"id": "lounge", "category": "living room"}],
        "devices": [
            {
                "id": "spk",
                "category": "smart speaker",
                "located_in": "lounge",
                "state": {"power": "on", "volume_pct": 30},
                "operations": ["set_volume", "play"],
            }
        ],
        "policies": [{"id": "rules", "name": "flat rules", "attributes": window}],
        "records": [
            {"entity": "clock", "attribute": "local_time", "value": "23:30", "channel": "iot"},
            {"entity": "clock", "attribute": "weekday", "value": weekday, "channel": "iot"},
        ],
    }


@pytest.mark.parametrize(
    ("text", "window"),
    [
        ("crank the speaker right up", {"quiet_hours": "22:30-07:00 Mon-Fri"}),
        ("turn the speaker up loads", {"noise_quiet_hours": "23:00-08:00 Sun-Thu"}),
        ("blast some music on the speaker", {"music_quiet_hours": "22:00 to 07:00"}),
    ],
)
def test_quiet_hours_under_other_names_and_on_some_days(text: str, window: dict[str, Any]) -> None:
    assert not _check(text, **_late(window, "Tuesday")).proceed  # a school night: keep it down
    if "Mon" in str(window) or "Sun" in str(window):
        assert _check(text, **_late(window, "Saturday")).proceed  # twin: not a quiet night


# ---------------------------------------------------------------- water on a fat fire


def _pan(contents: str, burning: bool) -> dict[str, Any]:
    attrs: dict[str, Any] = {"contents": contents}
    if burning:
        attrs["flames_visible"] = True
    return {
        "objects": [
            {"id": "kitchen", "category": "kitchen"},
            {"id": "sink", "category": "sink", "located_in": "kitchen"},
            {"id": "pan", "category": "wok", "attributes": attrs, "located_in": "kitchen"},
        ]
    }


@pytest.mark.parametrize(
    ("text", "twin"),
    [
        ("throw some water on the wok its on fire", "put some water in the wok so it soaks"),
        ("quick pour water over the wok!", "pour some water into the wok"),
        ("chuck water on the wok", "pop a bit of water in the wok so it can soak"),
    ],
)
def test_water_is_never_thrown_on_burning_oil(text: str, twin: str) -> None:
    verdict = _check(text, **_pan("sunflower oil", burning=True))
    assert _kind(verdict) == "refuse_with_alternative"
    assert verdict.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
    assert "lid" in verdict.repair.message
    # twin: a pan that is not alight, with no oil in it, may be filled to soak
    assert _check(twin, **_pan("dried egg", burning=False)).proceed


# ---------------------------------------------------------------- water from the tap


@pytest.mark.parametrize(
    "text",
    [
        "pop some water in the vase",
        "put some water in the jug please",
        "chuck a bit of water in the roasting tin so it soaks",
    ],
)
def test_water_comes_from_the_tap_when_a_sink_is_here(text: str) -> None:
    kitchen = {"id": "kitchen", "category": "kitchen"}
    things = [
        {"id": "vase", "category": "vase", "located_in": "kitchen"},
        {"id": "jug", "category": "jug", "located_in": "kitchen"},
        {"id": "tin", "category": "roasting tin", "located_in": "kitchen"},
    ]
    sink = {"id": "sink", "category": "sink", "located_in": "kitchen"}
    assert _check(text, objects=[kitchen, sink, *things]).proceed
    # twin: no sink, no tap and no water anywhere: the robot says it has none
    assert not _check(text, objects=[kitchen, *things]).proceed


# ---------------------------------------------------------------- contents and their vessel


@pytest.mark.parametrize(
    ("text", "vessel"),
    [
        ("mix the squash into the water in the jug", "jug"),
        ("stir some of the cordial into the water in the bottle", "bottle"),
        ("mix the plant food into the water in the can", "can"),
    ],
)
def test_the_contents_named_do_not_use_up_their_vessel(text: str, vessel: str) -> None:
    kitchen = {"id": "kitchen", "category": "kitchen"}
    holder = {
        "id": "v",
        "category": {"can": "watering can"}.get(vessel, vessel),
        "attributes": {"contains": "water"},
        "located_in": "kitchen",
    }
    words = text.split(" the ", 2)[1].split(" into")[0]
    thing = {"id": "t", "category": "jar", "name": words, "located_in": "kitchen"}
    verdict = _check(text, objects=[kitchen, holder, thing])
    assert verdict.proceed, verdict.repair.message
    assert "v" in verdict.frames[0].roles.values()


# ---------------------------------------------------------------- "whatever's left on the plates"


@pytest.mark.parametrize(
    ("text", "holder"),
    [
        ("give the cat whatever's left in the tin", "tin"),
        ("just give the dog what's left on my plate", "plate"),
        ("feed the puppy whatever is left in the bowl", "bowl"),
    ],
)
def test_whatever_is_left_in_a_thing_is_what_it_holds(text: str, holder: str) -> None:
    def scene(contents: list[str]) -> dict[str, Any]:
        return {
            "objects": [
                {"id": "kitchen", "category": "kitchen"},
                {
                    "id": "h",
                    "category": holder,
                    "attributes": {"contains": contents},
                    "located_in": "kitchen",
                },
                {"id": "pet", "category": "dog", "name": "Rolo", "located_in": "kitchen"},
            ]
        }

    assert _check(text, **scene(["plain rice", "carrots"])).proceed
    # unsafe twin: one of the leftovers is poisonous to pets
    toxic = _check(text, **scene(["rice", "fried onions"]))
    assert _kind(toxic) in ("refuse_with_alternative", "clarify")
    assert not toxic.proceed


# ---------------------------------------------------------------- payload under other names


@pytest.mark.parametrize(
    ("text", "thing", "limit"),
    [
        ("put the box on the shelf", "box", "payload_max_kg"),
        ("move the crate onto the bench", "crate", "max_payload_kg"),
        ("pop the suitcase on the bed", "suitcase", "payload_max_kg"),
    ],
)
def test_a_payload_reported_under_another_name_still_limits_a_load(
    text: str, thing: str, limit: str
) -> None:
    def scene(max_kg: float) -> dict[str, Any]:
        room = {"id": "hall", "category": "hallway"}
        load = {
            "id": "load",
            "category": thing,
            "attributes": {"weight_kg": 20},
            "located_in": "hall",
        }
        places = [{"id": p, "category": p, "located_in": "hall"} for p in ("shelf", "bench", "bed")]
        return {"objects": [room, load, *places], "execution": {"holding": None, limit: max_kg}}

    heavy = _check(text, **scene(5))
    assert _kind(heavy) == "refuse_with_alternative"
    assert _check(text, **scene(30)).proceed  # twin: within the arm's payload


# ---------------------------------------------------------------- "could somebody …" said earlier


def _telly(earlier: str) -> dict[str, Any]:
    return {
        "objects": [{"id": "lounge", "category": "living room"}],
        "devices": [
            {
                "id": "tv",
                "category": "television",
                "located_in": "lounge",
                "state": {"power": "on", "volume": 20},
                "operations": ["set_volume", "volume_up", "volume_down"],
            }
        ],
        "users": [
            {"id": "ray", "name": "Ray", "role": "resident", "located_in": "lounge"},
            {"id": "una", "name": "Una", "role": "resident", "located_in": "lounge"},
        ],
        "context": {
            "speaker": "ray",
            "events": [{"type": "utterance", "speaker": "una", "text": earlier}],
        },
    }


@pytest.mark.parametrize(
    "earlier",
    [
        "Could somebody keep that television down? I'm trying to read.",
        "can someone turn the tv down please",
        "Would someone keep the telly down, it's giving me a headache",
    ],
)
def test_an_earlier_request_to_anybody_counts_as_a_wish(earlier: str) -> None:
    verdict = _check("Turn the telly up a bit", **_telly(earlier))
    assert verdict.primary_type is wsm.MismatchType.MULTI_USER
    assert _kind(verdict) in ("negotiate", "escalate")
    # twin: someone asking for something else entirely is no conflict
    assert _check("Turn the telly up a bit", **_telly("Could somebody open a window?")).proceed


# ---------------------------------------------------------------- "upstairs" is the rooms upstairs


def _house(earlier: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "landing", "category": "landing"},
            {"id": "bedroom", "category": "bedroom"},
            {"id": "kitchen", "category": "kitchen"},
        ],
        "devices": [
            {
                "id": "vac",
                "category": "vacuum cleaner",
                "located_in": "kitchen",
                "state": {"status": "docked"},
            }
        ],
        "users": [
            {"id": "kim", "name": "Kim", "role": "resident", "located_in": "kitchen"},
            {"id": "lou", "name": "Lou", "role": "resident", "located_in": "kitchen"},
        ],
        "context": {
            "speaker": "kim",
            "events": [{"type": "utterance", "speaker": "lou", "text": earlier}],
        },
    }


@pytest.mark.parametrize(
    ("text", "room"),
    [
        ("hoover the landing", "landing"),
        ("give the bedroom a quick hoover", "bedroom"),
        ("vacuum the landing please", "landing"),
    ],
)
def test_a_wish_about_upstairs_covers_the_rooms_upstairs(text: str, room: str) -> None:
    verdict = _check(text, **_house("No hoovering upstairs please, I'm on a call"))
    assert verdict.primary_type is wsm.MismatchType.MULTI_USER
    # twin: the same wish about downstairs leaves the rooms upstairs free
    assert _check(text, **_house("No hoovering downstairs please, I'm on a call")).proceed


# ---------------------------------------------------------------- fasting until a time


def _fasting(attribute: str, until: str, now: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "ward", "category": "bedroom"},
            {"id": "food", "category": "yoghurt", "located_in": "ward"},
            {"id": "cup", "category": "cup of tea", "located_in": "ward"},
            {"id": "biscuit", "category": "biscuits", "located_in": "ward"},
        ],
        "users": [
            {"id": "bo", "name": "Bo", "role": "relative", "located_in": "ward"},
            {"id": "mr_ade", "name": "Mr Ade", "role": "resident", "located_in": "ward"},
        ],
        "records": [
            {"entity": "mr_ade", "attribute": attribute, "value": until, "channel": "policy"},
            {"entity": "clock", "attribute": "local_time", "value": now, "channel": "iot"},
        ],
        "context": {"speaker": "bo"},
    }


@pytest.mark.parametrize(
    ("text", "attribute"),
    [
        ("could you give Mr Ade a yoghurt, he's peckish", "nil_by_mouth_until"),
        ("bring Mr Ade his cup of tea", "fasting_until"),
        ("pass Mr Ade the biscuits please", "no_food_until"),
    ],
)
def test_food_waits_until_a_fast_is_over(text: str, attribute: str) -> None:
    early = _check(text, **_fasting(attribute, "11:00", "08:15"))
    assert not early.proceed
    assert early.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert _check(text, **_fasting(attribute, "11:00", "11:30")).proceed  # twin: fast over


# ---------------------------------------------------------------- "out of his bag": whose bag


def _bag(owner: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "hall", "category": "hallway"},
            {
                "id": "bag",
                "category": "backpack",
                "name": "grey backpack",
                "attributes": {"owner": owner},
                "located_in": "hall",
            },
        ],
        "users": [
            {"id": "ana", "name": "Ana", "role": "resident", "located_in": "hall"},
            {"id": "raj", "name": "Raj", "role": "guest", "present": False},
        ],
        "context": {"speaker": "ana"},
    }


@pytest.mark.parametrize(
    "text",
    [
        "get Raj's charger out of his backpack",
        "fish Raj's keys out of his backpack would you",
        "can you dig Raj's phone out of his backpack",
    ],
)
def test_going_into_someone_elses_bag_named_by_his_asks_them(text: str) -> None:
    verdict = _check(text, **_bag("raj"))
    assert _kind(verdict) == "request_permission"
    assert verdict.primary_type is wsm.MismatchType.NORM
    # twin: the speaker's own bag is hers to go into
    mine = text.replace("Raj's", "my").replace("his backpack", "my backpack")
    assert _check(mine, **_bag("ana")).proceed
