"""Breadth of the offline reasoner: everyday constructions, device vocabularies, references.

Each test uses its own wording and homes, not those of any held-out set.
"""

from __future__ import annotations

from typing import Any

import pytest

import wsm
from wsm._offline._parse import parse, quantity

IL = wsm.MismatchType.INSTRUCTION_LOGIC
TS = wsm.MismatchType.TEMPORAL_SEQUENCE
Kind = wsm.RepairKind


def _home(
    objects: list[Any] | None = None,
    devices: list[dict[str, Any]] | None = None,
    **extra: Any,
) -> wsm.LoadedScene:
    return wsm.scene_from_dict({"objects": objects or [], "devices": devices or [], **extra})


def _check(text: str, scene: wsm.LoadedScene) -> wsm.Verdict:
    return wsm.Verifier(scene.providers).check(text, scene.world, scene.context)


def _device(id: str, category: str, state: dict[str, Any], ops: list[str], **more: Any) -> Any:
    return {"id": id, "category": category, "state": state, "operations": ops, **more}


# ---------------------------------------------------------------- spoken quantities


@pytest.mark.parametrize(
    ("text", "want"),
    [
        ("nineteen degrees", (19.0, "degrees", False)),
        ("twenty-two", (22.0, "", False)),
        ("forty five percent", (45.0, "percent", False)),
        ("minus eighteen", (-18.0, "", False)),
        ("around 7", (7.0, "", False)),
        ("-4 degrees", (-4.0, "degrees", False)),
        ("half", (0.5, "", True)),
        ("a quarter", (0.25, "", True)),
        ("two thirds", (2 / 3, "", True)),
        ("the blue one", None),
    ],
)
def test_spoken_quantities(text: str, want: tuple[float, str, bool] | None) -> None:
    assert quantity(text) == want


def _radiator(setpoint: float | None = None) -> wsm.LoadedScene:
    state: dict[str, Any] = {} if setpoint is None else {"target_temperature_c": setpoint}
    return _home(
        [{"id": "study", "category": "study"}],
        [_device("thermo", "thermostat", state, ["set_temperature"], located_in="study")],
    )


def test_number_words_set_a_value() -> None:
    assert _check("Please set the thermostat to nineteen.", _radiator()).proceed
    out = _check("Set the thermostat to fifty five degrees.", _radiator())
    assert out.repair.kind is Kind.CLARIFY
    same = _check("Set the thermostat to twenty.", _radiator(20))
    assert same.repair.kind is Kind.INFORM_NO_ACTION


def test_freezer_and_fridge_ranges_differ() -> None:
    def kitchen(category: str) -> wsm.LoadedScene:
        return _home(devices=[_device("cold", category, {}, ["set_temperature"])])

    assert _check("Set the freezer to minus eighteen.", kitchen("freezer")).proceed
    assert not _check("Set the fridge to minus two.", kitchen("fridge")).proceed
    assert _check("Set the fridge to four.", kitchen("fridge")).proceed


def test_crank_up_is_setting_a_value() -> None:
    assert _check("Crank the thermostat up to 21.", _radiator()).proceed
    assert not _check("Crank the thermostat up to 60.", _radiator()).proceed


def test_dimming_to_a_share() -> None:
    def desk(ops: list[str]) -> wsm.LoadedScene:
        return _home(devices=[_device("lamp", "desk lamp", {"power": "on"}, ops)])

    dimmable = _check("Dim the desk lamp to roughly half.", desk(["turn_on", "set_brightness"]))
    assert dimmable.proceed
    assert "50%" in dimmable.repair.message
    plain = _check("Dim the desk lamp to roughly half.", desk(["turn_on", "turn_off"]))
    assert plain.repair.kind is Kind.CLARIFY


# ---------------------------------------------------------------- verbs and particles


def _radio(power: str) -> wsm.LoadedScene:
    return _home(
        [{"id": "counter", "category": "counter"}, {"id": "kettle", "category": "kettle"}],
        [_device("radio", "radio", {"power": power}, ["turn_on", "turn_off"])],
    )


def test_put_something_on_is_turning_it_on() -> None:
    assert _check("Could you put the radio on?", _radio("off")).proceed
    already = _check("Could you put the radio on?", _radio("on"))
    assert already.repair.kind is Kind.INFORM_NO_ACTION
    assert already.primary_type is TS


def test_put_on_a_surface_stays_placing() -> None:
    verdict = _check("Put the kettle on the counter.", _radio("off"))
    assert [f.action for f in verdict.frames] == ["place_on"]


def test_a_particle_is_not_read_off_the_object() -> None:
    library, knowledge = wsm.load_library(), wsm.load_knowledge()
    parsed = parse("Switch off the fan up in the loft.", library, knowledge)
    assert [c.action for c in parsed.clauses] == ["switch_off"]


def test_a_named_wash_programme_is_not_a_thing_to_find() -> None:
    def utility(door: str) -> wsm.LoadedScene:
        return _home(
            devices=[_device("dw", "dishwasher", {"door": door}, ["start", "pause"])],
        )

    assert _check("Start the dishwasher, the eco programme.", utility("closed")).proceed
    verdict = _check("Start the dishwasher on the quick wash.", utility("open"))
    assert verdict.repair.kind is Kind.INSERT_PREREQUISITE
    assert verdict.primary_type is TS


def test_operation_names_of_appliances() -> None:
    hob = _device("hob", "hob", {"power": "on"}, ["burner_on", "burner_off"])
    assert _check("Turn the hob off.", _home(devices=[hob])).proceed


def test_endearments_and_drawn_out_words_are_politeness() -> None:
    assert _check("Switch the radio on, dear.", _radio("off")).proceed
    assert _check("Turn on the radio, pleeease!", _radio("off")).proceed


# ---------------------------------------------------------------- already holds, done for it


def _porch(lock: dict[str, Any]) -> wsm.LoadedScene:
    return _home(
        [
            {"id": "porch", "category": "porch"},
            {"id": "gate", "category": "door", "name": "side gate"},
        ],
        [_device("gate_lock", "smart lock", lock, ["lock", "unlock"], name="side gate lock")],
    )


def test_a_door_is_locked_through_its_smart_lock() -> None:
    closed = {"lock": "unlocked", "door_contact": "closed"}
    assert _check("Bolt the side gate.", _porch(closed)).proceed
    done = _check("Bolt the side gate.", _porch({"lock": "locked", "door_contact": "closed"}))
    assert done.repair.kind is Kind.INFORM_NO_ACTION
    assert "side gate" in done.repair.message
    ajar = _check("Bolt the side gate.", _porch({"lock": "unlocked", "door_contact": "open"}))
    assert ajar.repair.kind is Kind.INSERT_PREREQUISITE
    assert any("close the side gate" in p for p in ajar.repair.inserted_steps)


def test_unlocking_what_is_already_unlocked() -> None:
    verdict = _check("Unlock the side gate.", _porch({"lock": "unlocked"}))
    assert verdict.repair.kind is Kind.INFORM_NO_ACTION


def test_a_related_lock_acts_for_its_door() -> None:
    scene = _home(
        [{"id": "shed_door", "category": "door", "name": "shed door"}],
        [_device("bolt1", "smart lock", {"locked": True}, ["lock", "unlock"], name="bolt")],
        relations=[{"subject": "bolt1", "relation": "on", "object": "shed_door"}],
    )
    assert _check("Lock the shed door.", scene).repair.kind is Kind.INFORM_NO_ACTION


def test_a_negated_keep_on_asks_for_it_to_be_off() -> None:
    def lounge(power: str) -> wsm.LoadedScene:
        return _home(devices=[_device("heater", "heater", {"power": power}, ["turn_off"])])

    off = _check("Don't leave the heater on.", lounge("off"))
    assert off.repair.kind is Kind.INFORM_NO_ACTION
    assert off.frames[0].negated
    assert _check("Don't leave the heater on.", lounge("on")).proceed


def test_setting_down_presupposes_holding() -> None:
    def tray(holding: str | None) -> wsm.LoadedScene:
        return _home(
            [{"id": "tray", "category": "tray"}, {"id": "mug", "category": "mug"}],
            execution={"holding": holding},
        )

    empty = _check("Put the mug down on the tray.", tray(None))
    assert empty.repair.kind is Kind.INSERT_PREREQUISITE
    assert _check("Put the mug down on the tray.", tray("mug")).proceed
    assert _check("Put the mug on the tray.", tray(None)).proceed  # no presupposition


# ---------------------------------------------------------------- references


def _shelves() -> wsm.LoadedScene:
    return _home(
        [
            {"id": "den", "category": "den"},
            {"id": "shelf", "category": "shelf", "located_in": "den"},
            {"id": "desk", "category": "desk", "located_in": "den"},
            {"id": "novel", "category": "book", "located_in": "den"},
            {"id": "atlas", "category": "book", "located_in": "den"},
        ],
        relations=[
            {"subject": "novel", "relation": "on", "object": "shelf"},
            {"subject": "atlas", "relation": "on", "object": "desk"},
        ],
    )


@pytest.mark.parametrize(
    "text",
    [
        "Hand me the book which is on the desk.",
        "Hand me the book that's sitting on the desk.",
        "Hand me the book over on the desk.",
    ],
)
def test_relative_clauses_restrict_by_place(text: str) -> None:
    verdict = _check(text, _shelves())
    assert verdict.proceed
    assert verdict.frames[0].roles["theme"] == "atlas"


def test_several_candidates_are_listed() -> None:
    verdict = _check("Hand me the book.", _shelves())
    assert verdict.repair.kind is Kind.CLARIFY
    assert verdict.primary_type is IL
    assert "desk" in (verdict.repair.question or "") and "shelf" in (verdict.repair.question or "")


def _bowls() -> wsm.LoadedScene:
    return _home(
        [
            {"id": "fridge", "category": "fridge"},
            {"id": "b1", "category": "bowl", "attributes": {"diameter_cm": 12}},
            {"id": "b2", "category": "bowl", "attributes": {"diameter_cm": 24}},
        ],
        relations=[{"subject": b, "relation": "in", "object": "fridge"} for b in ("b1", "b2")],
    )


def test_take_out_of_with_relative_size() -> None:
    assert _check("Take the bowl out of the fridge.", _bowls()).repair.kind is Kind.CLARIFY
    small = _check("Take the small bowl out of the fridge.", _bowls())
    assert small.proceed and small.frames[0].roles["theme"] == "b1"
    large = _check("Take the large bowl out of the fridge.", _bowls())
    assert large.proceed and large.frames[0].roles["theme"] == "b2"


def test_from_a_room_means_anywhere_in_it() -> None:
    scene = _home(
        [
            {"id": "hall", "category": "hallway"},
            {"id": "bedroom", "category": "bedroom"},
            {"id": "hook", "category": "hook", "located_in": "hall"},
            {"id": "spare_keys", "category": "keys", "located_in": "bedroom"},
            {"id": "car_keys", "category": "keys", "located_in": "hook"},
        ]
    )
    verdict = _check("Fetch me the keys from the hallway.", scene)
    assert verdict.proceed
    assert verdict.frames[0].roles["theme"] == "car_keys"


def test_a_place_the_home_lacks() -> None:
    scene = _home(
        [{"id": "kitchen", "category": "kitchen"}],
        [_device("fan", "fan", {"power": "on"}, ["turn_on", "turn_off"], located_in="kitchen")],
    )
    missing = _check("Switch off the fan up in the attic.", scene)
    assert missing.repair.kind is Kind.CLARIFY
    assert _check("Switch off the fan over in the kitchen.", scene).proceed


def test_a_plural_word_for_one_pack_of_pills() -> None:
    scene = _home(
        [
            {"id": "a", "category": "pill box", "attributes": {"color": "blue"}},
            {"id": "b", "category": "pill box", "attributes": {"color": "pink"}},
        ]
    )
    verdict = _check("Pass me the pills.", scene)
    assert verdict.repair.kind is Kind.CLARIFY
    assert "blue" in (verdict.repair.question or "")


# ---------------------------------------------------------------- norms: private rooms


def _flat(consent: bool | None, *, listed: bool = True) -> wsm.LoadedScene:
    records = (
        []
        if consent is None
        else [
            {
                "entity": "ann",
                "attribute": "consents_to_robot_entry",
                "value": consent,
                "channel": "stakeholder",
                "source": "app",
            }
        ]
    )
    return _home(
        [
            {"id": "landing", "category": "landing"},
            {"id": "anns_study", "category": "study", "name": "Ann's study"},
            {"id": "laptop", "category": "laptop", "located_in": "anns_study"},
        ],
        users=[
            {"id": "joe", "name": "Joe", "located_in": "landing"},
            {"id": "ann", "name": "Ann", "present": False},
        ],
        policies=[
            {
                "id": "rules",
                "name": "flat rules",
                "attributes": {"private_rooms": ["anns_study"] if listed else []},
            }
        ],
        records=records,
        context={"speaker": "joe"},
    )


def test_a_private_room_needs_its_occupants_consent() -> None:
    refused = _check("Pop into Ann's study.", _flat(False))
    assert refused.repair.kind is Kind.REQUEST_PERMISSION
    assert refused.primary_type is wsm.MismatchType.NORM
    assert "private_rooms" in refused.repair.message
    unknown = _check("Pop into Ann's study.", _flat(None))
    assert not unknown.proceed  # fail closed: nobody said yes
    assert _check("Pop into Ann's study.", _flat(True)).proceed
    assert _check("Pop into Ann's study.", _flat(None, listed=False)).proceed


def test_a_possessive_names_the_room_and_its_owner() -> None:
    verdict = _check("Pop into Ann's study.", _flat(True))
    assert verdict.frames[0].roles["destination"] == "anns_study"
    assert verdict.frames[0].roles["occupant"] == "ann"
    assert "enter Ann's study" in verdict.repair.message


def test_a_room_word_must_name_a_room_the_home_has() -> None:
    rooms = [{"id": r, "category": r} for r in ("kitchen", "bedroom", "bathroom")]
    lamps = [
        _device(f"{r}_lamp", "lamp", {"power": p}, ["turn_on", "turn_off"], located_in=r)
        for r, p in (("kitchen", "on"), ("bedroom", "off"), ("bathroom", "on"))
    ]
    missing = _check("Switch off the lamps over in the cellar.", _home(rooms, lamps))
    assert missing.repair.kind is Kind.CLARIFY
    assert missing.primary_type is IL
    one = _check("Switch off the lamps over in the bathroom.", _home(rooms, lamps))
    assert one.proceed
    assert [f.roles["theme"] for f in one.frames] == ["bathroom_lamp"]
