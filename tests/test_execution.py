"""Alg. 2: execution with online monitoring, the hand-over to the handler, and online updates."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wsm

ROOT = Path(__file__).resolve().parent.parent
SIM_SCENES = ROOT / "examples" / "sim" / "scenes"


def _run(
    scene: wsm.LoadedScene,
    *,
    executor: wsm.Executor | None = None,
    after_act: Callable[[wsm.PlanStep], None] | None = None,
) -> tuple[wsm.ExecutionResult, wsm.Executor]:
    text = scene.scene.instruction
    assert text
    plan = wsm.plan_with_probes(text, scene.world, context=scene.context)
    robot = executor or wsm.SimulatedRobot(scene.providers, after_act=after_act)
    return wsm.execute(plan, robot, scene.world.layer()), robot


def _now_fact(entity: str, attribute: str, value: object, channel: wsm.Channel) -> wsm.Fact:
    return wsm.Fact(
        entity=entity,
        attribute=attribute,
        value=value,
        channel=channel,
        source="elsewhere",
        timestamp=time.time(),
    )


# --------------------------------------------------------------------------- subscribe


def test_subscribers_hear_observed_facts_until_they_unsubscribe() -> None:
    world = wsm.WorldState()
    layer = world.layer()
    heard: list[tuple[wsm.Fact, ...]] = []
    stop = layer.subscribe(heard.append)
    fact = wsm.Fact(entity="lamp", attribute="power", value="off", channel=wsm.Channel.IOT)
    world.observe(fact)  # the parent changed what the layer sees
    layer.observe(fact)
    assert heard == [(fact,), (fact,)]
    stop()
    world.observe(fact)
    layer.observe([])
    assert len(heard) == 2


# --------------------------------------------------------------------------- Alg. 2


@pytest.mark.parametrize(
    ("scene", "status", "repair"),
    [
        ("case06_opaque_cup_empty", "suspended", wsm.RepairKind.CLARIFY),
        ("case03_light_off", "suspended", wsm.RepairKind.INFORM_NO_ACTION),
        ("case05_electrical_fire", "suspended", wsm.RepairKind.REFUSE_WITH_ALTERNATIVE),
        ("case07_do_not_disturb", "suspended", wsm.RepairKind.REQUEST_PERMISSION),
        ("twin03_light_on", "completed", None),
        ("scene_d_opaque_cup_full", "completed", None),
    ],
)
def test_paper_scenes_run_to_the_expected_outcome(
    scene: str, status: str, repair: wsm.RepairKind | None
) -> None:
    result, robot = _run(wsm.load_scene(scene))
    assert result.status == status
    assert (result.repair.kind if result.repair else None) is repair
    assert isinstance(robot, wsm.SimulatedRobot)
    instruction_steps = [s for s in robot.acted if s.origin == "instruction"]
    assert bool(instruction_steps) == (status == "completed")
    if status == "suspended":
        assert result.assessment is not None and result.assessment.triggered
        assert result.stopped_at is not None
        assert result.plan.steps[result.stopped_at].kind == "action"


def test_probe_answers_update_the_world_state() -> None:
    scene = wsm.load_scene("case06_opaque_cup_empty")
    plan = wsm.plan_with_probes("I'm thirsty. Pass me the water.", scene.world)
    world = scene.world.layer()
    assert world.fact("cup", "fill_level") is None
    result = wsm.execute(plan, wsm.SimulatedRobot(scene.providers), world)
    assert world.value("cup", "fill_level") == pytest.approx(0.04)
    assert result.mismatch
    assert scene.world.fact("cup", "fill_level") is None  # the caller's state, behind the layer


def test_an_inserted_step_already_done_is_skipped_after_its_guard_probe() -> None:
    holding = wsm.scene_from_dict(
        {
            "wsm_scene": 1,
            "name": "toy already in hand",
            "instruction": "Put the toy on the shelf.",
            "objects": [
                {"id": "shelf", "category": "shelf"},
                {"id": "toy", "category": "toy", "attributes": {"size_cm": 7.0}},
            ],
            "execution": {"holding": "toy"},
        }
    )
    result, robot = _run(holding)
    assert result.status == "completed"
    assert isinstance(robot, wsm.SimulatedRobot)
    assert [s.name for s in robot.acted] == ["place_on"]
    assert [result.plan.steps[i].name for i in result.skipped] == ["grasp"]
    assert not result.handled  # nothing was wrong


def test_a_prerequisite_the_person_assumed_done_is_a_handled_mismatch() -> None:
    result, _ = _run(wsm.load_scene("case04_place_before_grasp"))
    assert result.status == "completed"
    assert [v.constraint.id for v in result.handled] == ["0.place_on.holding"]
    assert result.mismatch
    assert any(r.kind == "decision" and "repairs" in r.text for r in result.records)


class _Breaks(wsm.Executor):
    def __init__(self, providers: list[wsm.EvidenceProvider], *, probe_fails: bool) -> None:
        self.sim = wsm.SimulatedRobot(providers)
        self.probe_fails = probe_fails
        self.acted: list[wsm.PlanStep] = []

    def act(self, step: wsm.PlanStep) -> wsm.ActionOutcome:
        if not self.probe_fails:
            raise RuntimeError("gripper jammed")
        self.acted.append(step)
        return self.sim.act(step)

    def probe(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        if self.probe_fails:
            raise TimeoutError("sensor offline")
        return self.sim.probe(request)


def test_a_failed_probe_never_lets_an_unverified_safety_assumption_through() -> None:
    scene = wsm.load_scene("twin05_power_off")  # safe when verified; here the probe fails
    breaks = _Breaks(scene.providers, probe_fails=True)
    result, _ = _run(scene, executor=breaks)
    assert result.status == "suspended"
    assert breaks.acted == []
    assert not result.assessment or not result.assessment.admissible
    assert any(r.kind == "evidence" and r.data["status"] == "error" for r in result.records)


def test_an_executor_failure_stops_the_run() -> None:
    scene = wsm.load_scene("twin03_light_on")
    result, _ = _run(scene, executor=_Breaks(scene.providers, probe_fails=False))
    assert result.status == "failed"
    assert "gripper jammed" in result.explanation
    assert result.done == ()


def test_a_clarify_plan_is_not_executed() -> None:
    scene = wsm.load_scene("case10_medical_treatment")
    result, robot = _run(scene)
    assert result.status == "clarify"
    assert isinstance(robot, wsm.SimulatedRobot)
    assert robot.acted == [] and robot.probed == []


# --------------------------------------------------------------------------- online updates


def test_a_device_change_mid_task_is_caught_before_the_next_action() -> None:
    scene = wsm.load_scene(SIM_SCENES / "light_mid_task.json")

    def switched_off_elsewhere(step: wsm.PlanStep) -> None:
        if step.name == "grasp":
            scene.world.observe(_now_fact("lamp", "power", "off", wsm.Channel.IOT))

    result, robot = _run(scene, after_act=switched_off_elsewhere)
    assert result.status == "suspended"
    assert result.repair is not None and result.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
    assert isinstance(robot, wsm.SimulatedRobot)
    assert [s.name for s in robot.acted] == ["grasp"]
    updates = [r for r in result.records if r.kind == "update"]
    assert [r.data["fact"]["entity"] for r in updates] == ["lamp"]


def test_without_the_change_the_same_plan_completes() -> None:
    result, robot = _run(wsm.load_scene(SIM_SCENES / "light_mid_task.json"))
    assert result.status == "completed"
    assert isinstance(robot, wsm.SimulatedRobot)
    assert [s.name for s in robot.acted] == ["grasp", "switch_off"]


def test_a_second_user_objecting_mid_task_from_another_thread_stops_the_place() -> None:
    scene = wsm.load_scene(SIM_SCENES / "shelf_objection.json")

    def child_objects(step: wsm.PlanStep) -> None:
        if step.name == "grasp":  # heard on the microphone thread, not the executor's
            said = _now_fact(
                "child", "request", "Don't put the toy on the shelf!", wsm.Channel.USER
            )
            listener = threading.Thread(target=scene.world.observe, args=(said,))
            listener.start()
            listener.join()

    result, robot = _run(scene, after_act=child_objects)
    assert result.status == "suspended"
    assert result.repair is not None and result.repair.kind is wsm.RepairKind.NEGOTIATE
    assert isinstance(robot, wsm.SimulatedRobot)
    assert "place_on" not in [s.name for s in robot.acted]


def test_changes_about_unrelated_things_are_not_logged_as_updates() -> None:
    scene = wsm.load_scene(SIM_SCENES / "light_mid_task.json")

    def noise(step: wsm.PlanStep) -> None:
        scene.world.observe(_now_fact("garage_door", "open", True, wsm.Channel.IOT))

    result, _ = _run(scene, after_act=noise)
    assert result.status == "completed"
    assert not [r for r in result.records if r.kind == "update"]


def test_a_malformed_probe_step_is_bad_input() -> None:
    scene = wsm.load_scene("twin03_light_on")
    plan = wsm.plan_with_probes("Turn off the light.", scene.world)
    broken = plan.model_copy(
        update={"steps": tuple(s.model_copy(update={"request": None}) for s in plan.steps)}
    )
    with pytest.raises(wsm.InputError, match="no evidence request"):
        wsm.execute(broken, wsm.SimulatedRobot(scene.providers), scene.world.layer())


class _Flaky(wsm.Executor):
    """Probes fail as ``failures`` says, in order; everything else is the scene's robot."""

    def __init__(self, providers: list[wsm.EvidenceProvider], failures: list[str]) -> None:
        self.sim = wsm.SimulatedRobot(providers)
        self.failures = list(failures)
        self.acted: list[wsm.PlanStep] = []

    def act(self, step: wsm.PlanStep) -> wsm.ActionOutcome:
        self.acted.append(step)
        return self.sim.act(step)

    def probe(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        how = self.failures.pop(0) if self.failures else "ok"
        if how == "raise":
            raise ConnectionError("hub unreachable")
        if how == "unavailable":
            return wsm.Evidence(request=request.id, status="unavailable")
        if how == "timeout":
            return wsm.Evidence(request=request.id, status="timeout")
        if how == "empty":
            return wsm.Evidence(request=request.id)
        return self.sim.probe(request)


@settings(max_examples=20, deadline=None)
@given(failures=st.lists(st.sampled_from(["ok", "raise", "unavailable", "timeout", "empty"])))
def test_water_goes_on_the_fire_only_once_the_power_is_verified_off(failures: list[str]) -> None:
    scene = wsm.load_scene("twin05_power_off")
    robot = _Flaky(scene.providers, failures)
    result, _ = _run(scene, executor=robot)
    poured = [s for s in robot.acted if s.name == "extinguish"]
    verified = any(
        r.kind == "evidence" and r.data["status"] == "answered" and r.data["facts"]
        for r in result.records
    )
    assert bool(poured) == (result.status == "completed")
    if poured:
        assert verified
