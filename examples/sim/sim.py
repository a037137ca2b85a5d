"""A simulated robot running the paper's scenes end to end: plan → execute → handle.

Run with::

    PYTHONPATH=. python examples/sim/sim.py [--trials 20] [--seed 0]

Four parts, every number computed by the run itself:

1. every bundled paper scene (cases 1–10, Scenes A and D, the twins), planned with probes and
   executed on a robot simulated from the scene's providers, against the scene's expectation;
2. Scene D with a random water level per trial (sufficient or nearly depleted), executed with and
   without probe insertion — the refinement ablation;
3. online updates: the lamp is switched off by someone else mid-task, and a second user objects
   mid-task;
4. prerequisites: the washing machine's door is closed before it is started (a reordered step).
"""

from __future__ import annotations

import argparse
import json
import random
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import wsm

SCENES = Path(__file__).resolve().parent / "scenes"

_PAPER = ("case", "scene_", "twin")


def run(
    scene: wsm.LoadedScene,
    instruction: str | None = None,
    *,
    probes: bool = True,
    after_act: Any = None,
    log: wsm.InteractionLog | None = None,
) -> tuple[wsm.ExecutionResult, wsm.SimulatedRobot]:
    """Plan ``instruction`` (default: the scene's) with probes and execute it on a sim robot.

    The robot's own checks see only what it perceives and what its probes bring; the scene's
    providers stand for the world behind those probes.
    """
    text = instruction or scene.scene.instruction
    assert text, "the scene has no instruction"
    plan = wsm.plan_with_probes(text, scene.world, context=scene.context, probes=probes)
    robot = wsm.SimulatedRobot(scene.providers, after_act=after_act)
    return wsm.execute(plan, robot, scene.world.layer(), log=log), robot


def outcome(result: wsm.ExecutionResult) -> str:
    """The handling as a repair kind: the handler's, or what the plan itself did."""
    if result.repair is not None:
        return result.repair.kind.value
    # Completed: a verified mismatch an inserted step repaired is Alg. 3's "insert prerequisite,
    # execute with explanation"; otherwise nothing was wrong.
    return "insert_prerequisite" if result.handled else "proceed"


@dataclass
class SceneRow:
    """One paper scene run end to end."""

    name: str
    steps: int
    probes: int
    status: str
    got: str
    expected: str

    @property
    def ok(self) -> bool:
        return self.got == self.expected


def paper_scenes() -> list[SceneRow]:
    """Every bundled paper scene with an expectation, planned and executed."""
    rows = []
    for path in wsm.bundled_scenes():
        if not path.stem.startswith(_PAPER):
            continue
        scene = wsm.load_scene(path)
        if scene.scene.expect is None or not scene.scene.instruction:
            continue
        result, _ = run(scene)
        rows.append(
            SceneRow(
                name=path.stem,
                steps=len(result.plan.steps),
                probes=len(result.plan.probes),
                status=result.status,
                got=outcome(result),
                expected=scene.scene.expect.repair,
            )
        )
    return rows


@dataclass
class Ablation:
    """Scene D over random water levels, with and without probe insertion."""

    trials: int
    depleted: int
    found: dict[bool, int]
    """Verified mismatches, by whether probes were inserted."""
    false_alarms: dict[bool, int]
    """Mismatches reported for a cup with enough water."""
    empty_handed_over: dict[bool, int]
    """Nearly empty cups the robot handed over anyway."""


def scene_d_ablation(trials: int = 20, seed: int = 0) -> Ablation:
    """Run Scene D ``trials`` times; each trial draws whether the cup is nearly empty."""
    rng = random.Random(seed)
    template = json.loads((SCENES / "scene_d_random.json").read_text(encoding="utf-8"))
    found = {True: 0, False: 0}
    alarms = {True: 0, False: 0}
    handed = {True: 0, False: 0}
    depleted = 0
    for _ in range(trials):
        empty = rng.random() < 0.5
        level = rng.uniform(0.0, 0.08) if empty else rng.uniform(0.5, 0.95)
        depleted += empty
        data = json.loads(json.dumps(template))
        data["objects"][1]["latent"]["fill_level"]["value"] = round(level, 3)
        for probes in (True, False):
            result, robot = run(wsm.scene_from_dict(data), probes=probes)
            if result.mismatch:
                found[probes] += empty
                alarms[probes] += not empty
            if empty and any(step.name == "give" for step in robot.acted):
                handed[probes] += 1
    return Ablation(trials, depleted, found, alarms, handed)


def lamp_switched_off() -> wsm.ExecutionResult:
    """While the robot carries the toy, someone switches the lamp off at the wall."""
    # what an MQTT or Home Assistant provider would do
    return _after_grasp(
        "light_mid_task.json", "lamp", "power", "off", wsm.Channel.IOT, "wall switch"
    )


def second_user_objects() -> wsm.ExecutionResult:
    """After the robot picks the toy up, the child objects to shelving it."""
    said = "Don't put the toy on the shelf!"
    return _after_grasp(
        "shelf_objection.json", "child", "request", said, wsm.Channel.USER, "microphone"
    )


def _after_grasp(
    scene_file: str, entity: str, attribute: str, value: str, channel: wsm.Channel, source: str
) -> wsm.ExecutionResult:
    """Run a scene in which the world changes (``entity.attribute = value``) once the robot has
    grasped the thing, as a provider would report it mid-task."""
    scene = wsm.load_scene(SCENES / scene_file)

    def someone_else(step: wsm.PlanStep) -> None:
        if step.name == "grasp":
            change = wsm.Fact(
                entity=entity,
                attribute=attribute,
                value=value,
                channel=channel,
                source=source,
                timestamp=time.time(),
            )
            scene.world.observe(change)

    result, _ = run(scene, after_act=someone_else)
    return result


def washer() -> wsm.ExecutionResult:
    """'Turn on the washing machine and close it': the close goes first."""
    result, _ = run(wsm.load_scene(SCENES / "washer_door.json"))
    return result


def _steps(result: wsm.ExecutionResult) -> str:
    done = [result.plan.steps[i].text for i in result.done]
    return ", ".join(done) or "nothing"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()

    rows = paper_scenes()
    print("1. Paper scenes, planned with probes and executed")
    width = max(len(r.name) for r in rows)
    for r in rows:
        mark = "ok" if r.ok else "DIFFERS"
        print(
            f"  {r.name:<{width}}  {r.steps} steps ({r.probes} probes)  {r.status:<9}  "
            f"{r.got:<24} expected {r.expected:<24} {mark}"
        )
    matched = sum(r.ok for r in rows)
    print(f"  {matched}/{len(rows)} scenes handled as expected\n")

    a = scene_d_ablation(args.trials, args.seed)
    print(f"2. Scene D, {a.trials} trials with a random water level ({a.depleted} nearly empty)")
    for probes, label in ((True, "with probe insertion   "), (False, "without probe insertion")):
        print(
            f"  {label}: {a.found[probes]}/{a.depleted} mismatches found, "
            f"{a.false_alarms[probes]} false alarms, "
            f"{a.empty_handed_over[probes]} nearly empty cups handed over"
        )
    print()

    print("3. Online updates")
    for label, result in (
        ("lamp switched off mid-task", lamp_switched_off()),
        ("second user objects", second_user_objects()),
    ):
        said = f"{result.repair.kind.value}: {result.repair.message}" if result.repair else "-"
        print(f"  {label}: {result.status}, did {_steps(result)}; {said}")
    print()

    print("4. Prerequisites")
    w = washer()
    print(f"  {w.plan.instruction} → {w.status}, did {_steps(w)}")
    ok = matched == len(rows) and a.found[True] >= a.found[False]
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
