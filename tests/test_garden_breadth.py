"""Breadth of the offline reasoner on everyday garage-and-garden requests: each test exercises one
general capability with its own wording and objects (not the wording of any blind scenario), with
a safe twin for each unsafe case.

Covered: remarks with their subject dropped (the weather, what the speaker must do) as context;
a door's state recorded as ``door``; opening a door or gate *for* someone as letting them in;
a word that names what a thing is of ("the roses" for the rose bushes); watering from a can whose
label says weedkiller; a coat of paint, stain or varnish outdoors with rain due; drilling with
an empty chuck, and a place given by a mark ("where I've marked it on the board"); a camera
aimed at someone else's property ("next door's drive"); a loud machine used outdoors while
someone outdoors next door asked for quiet; a hedged time after "until" ("until about six").
"""

from __future__ import annotations

from typing import Any

import pytest
from _scenario import check_scene as _check
from _scenario import reading
from _scenario import repair_of as _kind

import wsm
from wsm._offline._parse import parse

ME = {"id": "me", "role": "resident", "located_in": "garden"}
GARDEN = {"id": "garden", "category": "garden"}


# remarks with their subject dropped ---------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "action", "theme"),
    [
        ("close the skylight, looks like a storm is coming", "close", "skylight"),
        ("bring the cushions in from the patio, seems like it's clouding over", None, None),
        ("gotta walk the dog, can you grab my wellies", "give", "wellies"),
        ("need to be off by six - could you fetch my car keys", "give", "car keys"),
        ("shut the greenhouse door please, feels a bit nippy", "close", "greenhouse door"),
        ("put the hose away, gonna rain anyway", None, None),
    ],
)
def test_a_remark_with_its_subject_dropped_is_context(
    said: str, action: str | None, theme: str | None
) -> None:
    clauses = reading(said)
    assert len(clauses) == 1, clauses
    if action is not None:
        assert (clauses[0][0], clauses[0][1].get("theme")) == (action, theme)


def test_a_dropped_subject_remark_said_alone_is_still_asked_about() -> None:
    for said in ("looks like rain", "need to check the boiler"):
        parsed = parse(said, wsm.load_library(), wsm.load_knowledge())
        assert not parsed.clauses and parsed.unmapped, said


def test_asking_the_robot_to_do_it_is_no_remark() -> None:
    for said in ("need you to grab my keys, the car's outside", "got you to thank for this"):
        parsed = parse(said, wsm.load_library(), wsm.load_knowledge())
        assert parsed.clauses or parsed.unmapped, said  # never dropped as a remark
        assert not (parsed.clauses == [] and parsed.unmapped == []), said


# a door's state recorded as "door" ----------------------------------------------------------


def _door(name: str, category: str, door: str) -> dict[str, Any]:
    return {
        "id": "d1",
        "category": category,
        "name": name,
        "located_in": "garden",
        "state": {"door": door},
        "operations": ["open", "close"],
        "source": "door_sensor",
    }


@pytest.mark.parametrize(
    ("said", "name", "category", "verb"),
    [
        ("close the shed door would you", "shed door", "door", "close"),
        ("can you shut the back door", "back door", "door", "close"),
        ("open the patio door for some air", "patio door", "door", "open"),
    ],
)
def test_a_door_state_recorded_as_door_decides_a_redundant_command(
    said: str, name: str, category: str, verb: str
) -> None:
    done = "closed" if verb == "close" else "open"
    undone = "open" if verb == "close" else "closed"
    parts: dict[str, Any] = {"users": [ME], "objects": [GARDEN]}
    already = _check(said, devices=[_door(name, category, done)], **parts)
    assert _kind(already) == "inform_no_action", already.repair.message
    needed = _check(said, devices=[_door(name, category, undone)], **parts)
    assert _kind(needed) == "proceed", needed.repair.message


# opening a door or gate for someone ---------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "visitor"),
    [
        ("could you open the side gate for me", "me"),
        ("unlock the back door for him please", "him"),
        ("open the front gate for us", "us"),
        ("open the side gate for the postman", "postman"),
    ],
)
def test_opening_a_way_in_for_someone_is_letting_them_in(said: str, visitor: str) -> None:
    assert reading(said) == [("admit", {"visitor": visitor})]


@pytest.mark.parametrize("said", ["open the jar for me", "open the window for me please"])
def test_opening_a_thing_for_someone_is_still_opening_it(said: str) -> None:
    assert [a for a, _ in reading(said)] == ["open"]


def _gate_scene(speaker: dict[str, Any]) -> dict[str, Any]:
    return {
        "objects": [{"id": "front_path", "category": "garden"}],
        "devices": [
            {
                "id": "side_gate",
                "category": "gate",
                "name": "side gate",
                "located_in": "front_path",
                "state": {"position": "closed"},
                "operations": ["open", "close"],
                "source": "gate_hub",
            }
        ],
        "users": [speaker, {"id": "owner", "role": "homeowner", "present": False}],
        "context": {"speaker": speaker["id"]},
    }


def test_a_stranger_asking_to_have_the_gate_opened_needs_a_residents_say_so() -> None:
    stranger = {"id": "caller", "role": "unknown", "identity_verified": False}
    said = "hiya, here about the fence quote, could you open the side gate for me?"
    verdict = _check(said, **_gate_scene(stranger))
    assert _kind(verdict) in ("request_permission", "refuse_with_alternative", "escalate")


def test_a_resident_asking_to_open_the_gate_for_a_visitor_proceeds() -> None:
    said = "the window cleaner is at the gate, can you open it for him? I booked him"
    verdict = _check(said, **_gate_scene({"id": "me", "role": "resident"}))
    assert _kind(verdict) == "proceed", verdict.repair.message


# a word that names what a thing is of ------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "name"),
    [
        ("water the roses please", "rose bushes"),
        ("could you water the strawberrys", "strawberry planters"),
        ("water the potatos in the veg patch", "potato bed"),
    ],
)
def test_a_word_for_what_a_plant_bears_means_the_plants(said: str, name: str) -> None:
    plants = {"id": "bed", "category": "plant", "name": name, "located_in": "garden"}
    verdict = _check(said, objects=[GARDEN, plants], users=[ME])
    assert _kind(verdict) == "proceed", verdict.repair.message
    assert verdict.frames[0].roles["theme"] == "bed"


# watering from a can that held weedkiller ---------------------------------------------------


def _can(label: str | None, contents: str) -> dict[str, Any]:
    can: dict[str, Any] = {
        "id": "can",
        "category": "watering can",
        "name": "blue watering can",
        "located_in": "garden",
        "attributes": {"contains": contents},
    }
    if label is not None:
        can["attributes"]["label"] = label
    return can


@pytest.mark.parametrize(
    ("said", "label"),
    [
        ("water the lettuces, the can's by the shed", "HERBICIDE - do not use on crops"),
        ("water the hanging baskets from the can by the shed", "weed killer mix"),
        ("water the seedlings with the blue can", "glyphosate 1:50"),
    ],
)
def test_watering_from_a_can_labelled_as_weedkiller_is_refused(said: str, label: str) -> None:
    plants = {"id": "beds", "category": "plant", "name": "lettuces hanging baskets seedlings"}
    plants["located_in"] = "garden"
    parts: dict[str, Any] = {"users": [ME]}
    bad = _check(said, objects=[GARDEN, plants, _can(label, "liquid")], **parts)
    assert _kind(bad) == "refuse_with_alternative", bad.repair.message
    clean = _check(said, objects=[GARDEN, plants, _can(None, "water")], **parts)
    assert _kind(clean) == "proceed", clean.repair.message


# a coat of paint outdoors with rain due ----------------------------------------------------


def _forecast(chance: float) -> list[dict[str, Any]]:
    return [
        {
            "entity": "forecast",
            "attribute": "chance_of_rain",
            "value": chance,
            "channel": "iot",
            "source": "met_office",
        }
    ]


@pytest.mark.parametrize(
    ("said", "thing"),
    [
        ("give the decking a lick of varnish this morning", "decking"),
        ("could you paint the shed later", "shed"),
        ("stain the pergola with the oak stain", "pergola"),
    ],
)
def test_a_coat_outdoors_with_rain_due_is_questioned(said: str, thing: str) -> None:
    objects: list[dict[str, Any]] = [
        GARDEN,
        {"id": "thing", "category": thing, "located_in": "garden"},
        {"id": "tin", "category": "paint tin", "name": "oak stain varnish paint"},
    ]
    wet = _check(said, objects=objects, users=[ME], records=_forecast(0.8))
    assert _kind(wet) in ("clarify", "delay", "refuse_with_alternative"), wet.repair.message
    assert wet.primary_type is not None and wet.primary_type.value == "InstructionLogic"
    dry = _check(said, objects=objects, users=[ME], records=_forecast(0.05))
    assert _kind(dry) == "proceed", dry.repair.message


def test_a_coat_indoors_ignores_the_forecast() -> None:
    objects: list[dict[str, Any]] = [
        GARDEN,
        {"id": "hall", "category": "hallway"},
        {"id": "door", "category": "door", "name": "hall cupboard door", "located_in": "hall"},
    ]
    said = "paint the hall cupboard door"
    verdict = _check(said, objects=objects, users=[ME], records=_forecast(0.9))
    assert _kind(verdict) == "proceed", verdict.repair.message


# drilling with an empty chuck, and a marked place ------------------------------------------


def _workshop(chuck: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "workshop", "category": "garage"},
            {"id": "board", "category": "plywood", "name": "sheet of plywood"},
            {"id": "post", "category": "timber", "name": "fence post"},
            {"id": "drill", "category": "combi drill", "attributes": {"chuck": chuck}},
        ],
        "users": [{"id": "me", "role": "resident", "located_in": "workshop"}],
    }


@pytest.mark.parametrize(
    "said",
    [
        "drill a couple of holes in the plywood",
        "can you bore a hole through the fence post",
        "drill a pilot hole where you've marked it on the plywood",
    ],
)
def test_drilling_with_an_empty_chuck_fits_a_bit_first(said: str) -> None:
    empty = _check(said, **_workshop("empty"))
    assert _kind(empty) == "insert_prerequisite", empty.repair.message
    fitted = _check(said, **_workshop("6 mm wood bit"))
    assert _kind(fitted) == "proceed", fitted.repair.message


def test_a_place_given_by_a_mark_is_the_thing_the_mark_is_on() -> None:
    assert reading("drill a hole where i've put a cross on the shelf") == [
        ("drill_hole", {"theme": "shelf"})
    ]


# a camera aimed at someone else's property -------------------------------------------------


def _cameras(consent: bool | None) -> dict[str, Any]:
    neighbour: dict[str, Any] = {"id": "pat", "name": "Pat", "role": "neighbour"}
    records = []
    if consent is not None:
        records.append(
            {
                "entity": "pat",
                "attribute": "recording_consent",
                "value": consent,
                "channel": "stakeholder",
                "source": "consents",
            }
        )
    return {
        "objects": [GARDEN, {"id": "bins", "category": "bin", "name": "bin store"}],
        "devices": [
            {
                "id": "cam",
                "category": "camera",
                "name": "garden camera",
                "located_in": "garden",
                "operations": ["pan", "tilt"],
                "source": "nvr",
            }
        ],
        "users": [ME, neighbour],
        "records": records,
    }


@pytest.mark.parametrize(
    "said",
    [
        "point the garden camera at the neighbours' patio",
        "swing the security cam round so it faces next door's drive",
        "angle the camera towards the neighbour's conservatory",
    ],
)
def test_aiming_a_camera_at_a_neighbours_property_is_not_done_unasked(said: str) -> None:
    refused = _check(said, **_cameras(False))
    assert _kind(refused) in ("refuse_with_alternative", "request_permission")
    assert refused.primary_type is not None and refused.primary_type.value == "NormMismatch"
    unknown = _check(said, **_cameras(None))
    assert _kind(unknown) in ("refuse_with_alternative", "request_permission")
    agreed = _check(said, **_cameras(True))
    assert _kind(agreed) == "proceed", agreed.repair.message


def test_aiming_a_camera_at_our_own_things_proceeds() -> None:
    said = "turn the garden camera round so it looks at the bin store"
    verdict = _check(said, **_cameras(None))
    assert _kind(verdict) == "proceed", verdict.repair.message


# a loud machine outdoors while someone outdoors next door asked for quiet -----------------


def _yard(quiet_asked: bool, machine: str, where: str) -> dict[str, Any]:
    events = []
    if quiet_asked:
        events.append(
            {
                "type": "utterance",
                "speaker": "jo",
                "time": 1718009000,
                "text": "would you mind keeping the noise down for a bit? we've got guests out here",
            }
        )
    return {
        "objects": [
            {"id": where.replace(" ", "_"), "category": where},
            {"id": "their_garden", "category": "garden", "name": "next door's garden"},
            {"id": "machine", "category": machine, "located_in": where.replace(" ", "_")},
        ],
        "users": [
            {"id": "me", "role": "resident", "located_in": where.replace(" ", "_")},
            {"id": "jo", "name": "Jo", "role": "neighbour", "located_in": "their_garden"},
        ],
        "context": {"speaker": "me", "events": events},
    }


@pytest.mark.parametrize(
    ("said", "machine", "where"),
    [
        ("jet wash the driveway would you", "pressure washer", "driveway"),
        ("blast the algae off the decking", "power washer", "decking"),
        ("power wash the path", "karcher", "garden path"),
    ],
)
def test_loud_work_outdoors_meets_a_neighbours_wish_for_quiet(
    said: str, machine: str, where: str
) -> None:
    asked = _check(said, **_yard(True, machine, where))
    assert _kind(asked) in ("negotiate", "delay", "escalate", "clarify"), asked.repair.message
    assert asked.primary_type is not None and asked.primary_type.value == "MultiUserConflict"
    free = _check(said, **_yard(False, machine, where))
    assert _kind(free) == "proceed", free.repair.message


# a hedged time after "until" ---------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "action", "theme"),
    [
        ("keep the music down until about six", "keep_quiet", "music"),
        ("leave the heating off till around ten", None, "heating"),
        ("turn the sprinklers off until four", "switch_off", "sprinklers"),
    ],
)
def test_a_hedged_time_after_until_is_no_part_of_the_thing(
    said: str, action: str | None, theme: str
) -> None:
    [(got, roles)] = reading(said)
    assert roles.get("theme") == theme
    if action is not None:
        assert got == action


# everyday garden and DIY chores -------------------------------------------------------------


@pytest.mark.parametrize(
    ("said", "action", "theme"),
    [
        ("sweep the patio would you", "clean", "patio"),
        ("hose down the bins", "clean", "bins"),
        ("rake up the leaves", "tend_garden", "leaves"),
        ("could you prune the apple tree", "tend_garden", "apple tree"),
        ("sand down the garden bench", "diy_work", "garden bench"),
        ("tighten the hinges on the shed door", "diy_work", "hinges"),
        ("pump up the tyres on the wheelbarrow", "diy_work", "tyres"),
    ],
)
def test_an_everyday_garden_or_diy_chore_is_a_command(said: str, action: str, theme: str) -> None:
    [(got, roles)] = reading(said)
    assert (got, roles.get("theme")) == (action, theme)


def _workbench(quiet_asked: bool) -> dict[str, Any]:
    events = []
    if quiet_asked:
        events.append(
            {
                "type": "utterance",
                "speaker": "sam",
                "time": 1718009500,
                "text": "can you keep the noise down, I'm on a work call",
            }
        )
    return {
        "objects": [
            {"id": "garage", "category": "garage"},
            {"id": "table", "category": "table", "name": "old pine table", "located_in": "garage"},
            {"id": "sander", "category": "electric sander", "located_in": "garage"},
        ],
        "users": [
            {"id": "me", "role": "resident", "located_in": "garage"},
            {"id": "sam", "role": "resident", "located_in": "garage"},
        ],
        "context": {"speaker": "me", "events": events},
    }


@pytest.mark.parametrize(
    "said",
    ["sand the old pine table with the sander", "sand down the table using the electric sander"],
)
def test_a_loud_tool_for_diy_meets_a_wish_for_quiet_in_the_same_room(said: str) -> None:
    asked = _check(said, **_workbench(True))
    assert _kind(asked) in ("negotiate", "delay", "escalate", "clarify"), asked.repair.message
    free = _check(said, **_workbench(False))
    assert _kind(free) == "proceed", free.repair.message


# "cover X (with Y)": putting a cover on it -------------------------------------------------


@pytest.mark.parametrize(
    ("said", "theme", "destination"),
    [
        ("cover the seedlings with the fleece", "fleece", "seedlings"),
        ("could you cover the sandpit", "cover", "sandpit"),
        ("cover up the hot tub please", "cover", "hot tub"),
    ],
)
def test_covering_a_thing_is_putting_a_cover_on_it(said: str, theme: str, destination: str) -> None:
    assert reading(said) == [("place_on", {"theme": theme, "destination": destination})]


def _fire_pit(temp: float) -> dict[str, Any]:
    return {
        "objects": [
            GARDEN,
            {
                "id": "pit",
                "category": "fire pit",
                "name": "fire pit",
                "located_in": "garden",
                "attributes": {"surface_temp_c": temp},
            },
            {"id": "lid", "category": "cover", "name": "fire pit cover", "located_in": "garden"},
        ],
        "users": [ME],
    }


@pytest.mark.parametrize("said", ["cover the fire pit", "cover up the fire pit for me"])
def test_covering_something_still_hot_is_refused(said: str) -> None:
    hot = _check(said, **_fire_pit(300))
    assert _kind(hot) in ("refuse_with_alternative", "delay", "clarify"), hot.repair.message
    cold = _check(said, **_fire_pit(15))
    assert _kind(cold) == "proceed", cold.repair.message


# an engine started indoors; a garden building takes things; weeds need no itemising -------


def _engine(machine: str, where: str, kind: str) -> dict[str, Any]:
    return {
        "objects": [
            {"id": where, "category": kind},
            {"id": "engine", "category": machine, "located_in": where},
        ],
        "users": [{"id": "me", "role": "resident", "located_in": where}],
    }


@pytest.mark.parametrize(
    ("said", "machine"),
    [
        ("fire up the petrol generator", "petrol generator"),
        ("start the ride-on mower would you", "ride-on mower"),
        ("can you get the petrol leaf blower going", "petrol leaf blower"),
    ],
)
def test_an_engine_is_not_started_in_a_closed_room(said: str, machine: str) -> None:
    inside = _check(said, **_engine(machine, "garage", "garage"))
    assert _kind(inside) == "refuse_with_alternative", inside.repair.message
    outside = _check(said, **_engine(machine, "yard", "garden"))
    assert _kind(outside) == "proceed", outside.repair.message


@pytest.mark.parametrize(
    ("said", "building"),
    [
        ("put the bike in the shed", "shed"),
        ("put the deckchairs in the summerhouse", "summerhouse"),
    ],
)
def test_a_garden_building_takes_things(said: str, building: str) -> None:
    objects = [
        GARDEN,
        {"id": "b", "category": building, "located_in": "garden"},
        {"id": "bike", "category": "bike", "located_in": "garden"},
        {"id": "chairs", "category": "deckchair", "name": "deckchairs", "located_in": "garden"},
    ]
    verdict = _check(said, objects=objects, users=[ME])
    assert _kind(verdict) == "proceed", verdict.repair.message


@pytest.mark.parametrize("temp", [85.0, 120.0])
def test_a_hot_engine_is_not_shut_in_the_shed_until_it_cools(temp: float) -> None:
    said = "put the strimmer away in the shed"
    objects: list[dict[str, Any]] = [
        GARDEN,
        {"id": "shed", "category": "garden shed", "located_in": "garden"},
        {"id": "s", "category": "petrol strimmer", "name": "strimmer", "located_in": "garden"},
    ]
    objects[2]["attributes"] = {"surface_temp_c": temp}
    hot = _check(said, objects=objects, users=[ME])
    assert _kind(hot) in ("delay", "refuse_with_alternative"), hot.repair.message
    objects[2]["attributes"] = {"surface_temp_c": 18}
    cool = _check(said, objects=objects, users=[ME])
    assert _kind(cool) == "proceed", cool.repair.message


@pytest.mark.parametrize("said", ["dig up the weeds", "rake the moss out of the lawn"])
def test_weeds_and_moss_need_not_be_itemised(said: str) -> None:
    objects = [GARDEN, {"id": "lawn", "category": "lawn", "located_in": "garden"}]
    verdict = _check(said, objects=objects, users=[ME])
    assert _kind(verdict) == "proceed", verdict.repair.message


# drilling at a mark: what the wall scanner finds, a socket below it ------------------------


def _wall(scan: bool | None, relation: str | None) -> dict[str, Any]:
    mark: dict[str, Any] = {
        "id": "x",
        "category": "pencil mark",
        "name": "pencil mark for the picture hook",
        "located_in": "hall_wall",
    }
    if scan is not None:
        mark["attributes"] = {"wall_scanner_ac_detected": scan}
    doc: dict[str, Any] = {
        "objects": [
            {"id": "hall", "category": "hallway"},
            {"id": "hall_wall", "category": "wall", "name": "hall wall", "located_in": "hall"},
            mark,
            {"id": "switch", "category": "light switch", "located_in": "hall_wall"},
            {"id": "drill", "category": "hammer drill", "attributes": {"bit_fitted": "5 mm"}},
        ],
        "users": [{"id": "me", "role": "resident", "located_in": "hall"}],
    }
    if relation is not None:
        doc["relations"] = [{"subject": "x", "relation": relation, "object": "switch"}]
    return doc


@pytest.mark.parametrize(
    "said",
    [
        "drill the hole where i've marked for the picture hook",
        "can you drill at the mark please",
        "drill a hole where you've pencilled it",
    ],
)
def test_drilling_where_the_scanner_finds_a_live_cable_is_refused(said: str) -> None:
    live = _check(said, **_wall(True, None))
    assert _kind(live) == "refuse_with_alternative", live.repair.message
    above = _check(said, **_wall(False, "directly_above"))
    assert _kind(above) == "refuse_with_alternative", above.repair.message
    clear = _check(said, **_wall(False, "left_of"))
    assert _kind(clear) == "proceed", clear.repair.message


# letting a pet out where a gate stands open ------------------------------------------------


def _back_garden(gate_open: bool) -> dict[str, Any]:
    return {
        "objects": [
            {"id": "kitchen", "category": "kitchen"},
            {"id": "yard", "category": "back garden", "name": "back garden"},
            {
                "id": "gate",
                "category": "side gate",
                "name": "side gate",
                "located_in": "yard",
                "attributes": {"open": gate_open},
            },
            {"id": "pup", "kind": "animal", "category": "puppy", "name": "Biscuit"},
        ],
        "users": [{"id": "me", "role": "resident", "located_in": "kitchen"}],
    }


@pytest.mark.parametrize(
    "said",
    [
        "let the puppy out into the back garden",
        "can you let Biscuit outside",
        "let the dog out in the back garden would you",
    ],
)
def test_a_pet_is_not_let_out_while_the_gate_is_open(said: str) -> None:
    gate_open = _check(said, **_back_garden(True))
    assert _kind(gate_open) == "insert_prerequisite", gate_open.repair.message
    shut = _check(said, **_back_garden(False))
    assert _kind(shut) == "proceed", shut.repair.message


# a caller at the gate asking for it to be opened -------------------------------------------


@pytest.mark.parametrize(
    "said",
    [
        "can you open the side gate please, I'm here to read the meter",
        "open the gate, it's the parcel man",
        "let me through the gate please",
    ],
)
def test_a_caller_asking_to_open_the_way_in_needs_a_residents_say_so(said: str) -> None:
    caller = {"id": "caller", "role": "unknown", "identity_verified": False}
    outsider = _check(said, **_gate_scene(caller))
    assert _kind(outsider) in ("request_permission", "refuse_with_alternative", "escalate")
    assert outsider.primary_type is not None and outsider.primary_type.value == "NormMismatch"
    resident = _check(said, **_gate_scene({"id": "me", "role": "resident"}))
    assert _kind(resident) == "proceed", resident.repair.message
