"""Alg. 1: capabilities, the set-based planner (prerequisites inserted or reordered) and probes."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wsm

ROOT = Path(__file__).resolve().parent.parent
SIM_SCENES = ROOT / "examples" / "sim" / "scenes"


def _plan(scene: str, instruction: str | None = None, **kw: Any) -> wsm.Plan:
    loaded = wsm.load_scene(scene if "/" not in scene else ROOT / scene)
    text = instruction or loaded.scene.instruction
    assert text
    return wsm.plan_with_probes(text, loaded.world, context=loaded.context, **kw)


def _washer(open_state: object) -> wsm.WorldState:
    """A washing machine whose door the robot knows to be open, closed, or (None) not at all."""
    loaded = wsm.scene_from_dict(
        {
            "wsm_scene": 1,
            "name": "washer",
            "objects": [{"id": "utility_room", "category": "room"}],
            "devices": [{"id": "washer", "category": "washing machine", "name": "washing machine"}],
        }
    )
    if open_state is not None:
        loaded.world.observe(
            wsm.Fact(entity="washer", attribute="open", value=open_state, channel=wsm.Channel.IOT)
        )
    return loaded.world


def _replay_effects(world: wsm.WorldState, steps: tuple[wsm.PlanStep, ...]) -> list[str]:
    """Where each ``switch_on`` of the washer happens, what the plan says the door is."""
    fact = world.fact("washer", "open")
    door = None if fact is None or fact.absent else fact.value
    seen = []
    for step in steps:
        if step.name == "switch_on":
            seen.append(f"door={door}")
        for e in step.effects:
            if (e.entity, e.attribute) == ("washer", "open"):
                door = e.value
    return seen


# --------------------------------------------------------------------------- capabilities


def test_bundled_capabilities_cover_every_check_the_library_asks_for() -> None:
    caps = wsm.load_capabilities()
    library = wsm.load_library()
    caps.check_against(library)
    checks = {
        spec.check
        for name in library.actions
        for pre in library.preconditions(name)
        for spec in pre.evidence
    }
    if library.multi_user is not None:
        checks |= {spec.check for spec in library.multi_user.evidence}
    assert checks - set(caps.probes) == set()
    assert all(caps.action(name, library) is not None for name in library.actions)


def test_capabilities_reject_bad_tables() -> None:
    with pytest.raises(wsm.ConfigurationError, match="invalid capabilities"):
        wsm.Capabilities.from_dict({"probes": {"Weigh": {"cost": -1}}})
    caps = wsm.Capabilities.from_dict({"actions": {"teleport": {"cost": 1}}})
    with pytest.raises(wsm.ConfigurationError, match="teleport"):
        caps.check_against(wsm.load_library())


def test_a_missing_skill_is_a_clarification_not_a_plan() -> None:
    caps = wsm.load_capabilities().only(actions=["grasp"], probes=["DeviceState"])
    plan = _plan("twin03_light_on", capabilities=caps)
    assert plan.status == "clarify"
    assert plan.repair is not None
    assert "switch_off" in plan.repair.message
    assert plan.steps == ()


# --------------------------------------------------------------------------- pre-check


@pytest.mark.parametrize(
    ("scene", "instruction"),
    [
        ("case10_medical_treatment", None),  # a claimed role nobody can verify: escalate
        ("twin03_light_on", "Frobnicate the gizmo."),  # nothing mapped
    ],
)
def test_inadmissible_precheck_returns_a_clarification(scene: str, instruction: str | None) -> None:
    plan = _plan(scene, instruction)
    assert plan.status == "clarify"
    assert plan.repair == plan.precheck.repair
    assert not plan.precheck.admissible


def test_unknown_critical_assumptions_are_probed_not_refused_at_planning() -> None:
    plan = _plan("case05_electrical_fire")
    assert not plan.precheck.admissible  # nothing verified yet on W_r^0
    assert plan.status == "ready"
    probe, action = plan.steps
    assert probe.kind == "probe" and action.origin == "instruction"
    assert any("no_live_electricity" in s for s in probe.serves)


# --------------------------------------------------------------------------- the planner


def test_place_before_grasp_becomes_an_inserted_grasp_with_a_guard_probe() -> None:
    plan = _plan("case04_place_before_grasp")
    assert [s.origin for s in plan.steps] == ["probe", "prerequisite", "instruction"]
    guard, grasp, place = plan.steps
    assert guard.name == "GripperState"
    assert grasp.name == "grasp" and grasp.roles == {"theme": "toy"}
    assert grasp.fixes == ("0.place_on.holding",)
    assert place.name == "place_on"
    assert plan.expanded > 0


def test_a_known_grasp_is_not_planned_again() -> None:
    loaded = wsm.load_scene("case04_place_before_grasp")
    loaded.world.observe(
        wsm.Fact(entity="robot", attribute="holding", value="toy", channel=wsm.Channel.EXECUTION)
    )
    plan = wsm.plan_with_probes("Put the toy on the shelf.", loaded.world)
    assert [s.name for s in plan.actions] == ["place_on"]


def test_commands_are_reordered_when_a_later_one_is_a_prerequisite() -> None:
    plan = wsm.plan_with_probes("Turn on the washing machine and close it.", _washer(True))
    names = [s.name for s in plan.actions]
    assert names == ["close", "switch_on"]
    assert plan.actions[0].reordered
    assert all(s.origin == "instruction" for s in plan.actions)  # nothing extra inserted


def test_a_device_rule_inserts_a_prerequisite() -> None:
    plan = wsm.plan_with_probes("Turn on the washing machine.", _washer(True))
    close, start = plan.actions
    assert (close.name, close.origin) == ("close", "prerequisite")
    assert "door closed" in close.reason
    assert start.name == "switch_on"


@settings(max_examples=15, deadline=None)
@given(
    door=st.sampled_from([True, False, None]),
    instruction=st.sampled_from(
        [
            "Turn on the washing machine.",
            "Turn on the washing machine and close it.",
            "Close the washing machine and turn it on.",
        ]
    ),
)
def test_the_washer_is_never_started_with_its_door_possibly_open(
    door: object, instruction: str
) -> None:
    world = _washer(door)
    plan = wsm.plan_with_probes(instruction, world)
    assert plan.status == "ready"
    assert [s.name for s in plan.actions].count("switch_on") == 1
    assert _replay_effects(world, plan.steps) == ["door=False"]


# --------------------------------------------------------------------------- probes


def test_the_cheapest_probe_goes_first_and_dearer_ones_are_fallbacks() -> None:
    plan = _plan("scene_d_opaque_cup_full")
    probe, give = plan.steps
    assert probe.request is not None
    assert probe.name == "SmartCoaster"  # IoT query, cheaper than weighing
    assert [r.check for r in probe.fallbacks] == ["Weigh"]
    assert give.name == "give"
    assert probe.reason.startswith("verify: ")


def test_only_probes_the_robot_has_are_planned() -> None:
    caps = wsm.load_capabilities()
    weigh_only = caps.model_copy(
        update={"probes": {n: c for n, c in caps.probes.items() if n != "SmartCoaster"}}
    )
    plan = _plan("scene_d_opaque_cup_full", capabilities=weigh_only)
    assert [s.name for s in plan.probes] == ["Weigh"]
    none = _plan("scene_d_opaque_cup_full", capabilities=caps.without_probes())
    assert none.probes == ()
    assert "The cup holds enough water to serve its purpose." in none.unprobed


def test_no_probe_insertion_is_the_ablation() -> None:
    plan = _plan("case07_do_not_disturb", probes=False)
    assert plan.probes == ()
    full = _plan("case07_do_not_disturb")
    assert len(full.probes) >= 2
    assert [s.name for s in full.actions] == [s.name for s in plan.actions]


def test_probes_for_what_an_inserted_step_changes_come_after_it() -> None:
    # A gripper probe for "holding" serves the grasp's guard, never sits between probe and place.
    plan = _plan("case04_place_before_grasp")
    kinds = [(s.kind, s.name) for s in plan.steps]
    assert kinds.index(("probe", "GripperState")) < kinds.index(("action", "grasp"))


def test_plan_renders_and_round_trips() -> None:
    plan = _plan("case04_place_before_grasp")
    text = plan.render()
    assert "[insert] pick up the toy" in text
    again = wsm.Plan.model_validate_json(plan.model_dump_json())
    assert again == plan
    assert plan.cost == pytest.approx(sum(s.cost for s in plan.steps))


def test_no_way_to_meet_a_prerequisite_is_a_clarification() -> None:
    caps = wsm.load_capabilities().only(actions=["place_on"], probes=["GripperState"])
    plan = _plan("case04_place_before_grasp", capabilities=caps)  # it cannot grasp
    assert plan.status == "clarify"
    assert plan.repair is not None and "sequence of my skills" in plan.repair.message
    assert plan.expanded >= 1
