"""The interaction log: JSONL flushed per record, readable with `wsm log show`, replayable."""

from __future__ import annotations

import io
import json
import time
from collections.abc import Callable
from pathlib import Path

import pytest

import wsm
from wsm.cli import main

ROOT = Path(__file__).resolve().parent.parent
SIM_SCENES = ROOT / "examples" / "sim" / "scenes"


def _run_logged(
    scene: wsm.LoadedScene,
    path: Path,
    after_act: Callable[[wsm.PlanStep], None] | None = None,
) -> wsm.ExecutionResult:
    text = scene.scene.instruction
    assert text
    plan = wsm.plan_with_probes(text, scene.world, context=scene.context)
    robot = wsm.SimulatedRobot(scene.providers, after_act=after_act)
    with wsm.InteractionLog(path) as log:
        return wsm.execute(plan, robot, scene.world.layer(), log=log)


def test_each_record_is_on_disk_before_append_returns(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    log = wsm.InteractionLog(path)
    log.append("plan", "first", steps=[])
    # Read with a separate handle while the log is still open: nothing is held in a buffer.
    assert [r.text for r in wsm.read_log(path)] == ["first"]
    log.append("outcome", "second")
    assert [r.seq for r in wsm.read_log(path)] == [0, 1]
    log.close()


def test_a_crash_mid_write_loses_only_the_unfinished_line(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    with wsm.InteractionLog(path) as log:
        log.append("plan", "kept")
    with path.open("a", encoding="utf-8") as f:
        f.write('{"seq": 1, "time": 0, "kind": "st')  # the process died here
    assert [r.text for r in wsm.read_log(path)] == ["kept"]
    path.write_text('not json\n{"seq": 0, "time": 0, "kind": "plan"}\n', encoding="utf-8")
    with pytest.raises(wsm.InputError, match="line 1"):
        wsm.read_log(path)
    with pytest.raises(wsm.InputError, match="cannot read"):
        wsm.read_log(tmp_path / "missing.jsonl")


def test_a_run_logs_steps_probes_evidence_checks_and_the_decision(tmp_path: Path) -> None:
    path = tmp_path / "cup.jsonl"
    result = _run_logged(wsm.load_scene("case06_opaque_cup_empty"), path)
    kinds = [r.kind for r in wsm.read_log(path)]
    assert kinds == [r.kind for r in result.records]
    assert {"plan", "probe", "evidence", "check", "decision", "outcome"} <= set(kinds)
    check = next(r for r in result.records if r.kind == "check")
    assert check.data["triggered"] is True
    assert check.data["repair"] == "clarify"
    assert check.data["delta"] > check.data["tau"]


def test_replaying_a_log_reproduces_its_verdicts(tmp_path: Path) -> None:
    path = tmp_path / "lamp.jsonl"
    scene = wsm.load_scene(SIM_SCENES / "light_mid_task.json")

    def off(step: wsm.PlanStep) -> None:
        if step.name == "grasp":
            scene.world.observe(
                wsm.Fact(
                    entity="lamp",
                    attribute="power",
                    value="off",
                    channel=wsm.Channel.IOT,
                    timestamp=time.time(),
                )
            )

    _run_logged(scene, path, after_act=off)
    results = wsm.replay(wsm.read_log(path))
    assert len(results) >= 2
    assert all(r.matches for r in results)
    assert results[-1].replayed.startswith("inform_no_action triggered=True")


def test_replay_notices_a_log_that_does_not_match(tmp_path: Path) -> None:
    path = tmp_path / "cup.jsonl"
    _run_logged(wsm.load_scene("case06_opaque_cup_empty"), path)
    lines = path.read_text(encoding="utf-8").splitlines()
    edited = []
    for line in lines:
        record = json.loads(line)
        if record["kind"] == "check":
            record["data"]["repair"] = "proceed"  # a log that claims the robot could go ahead
        edited.append(json.dumps(record))
    path.write_text("\n".join(edited) + "\n", encoding="utf-8")
    assert not any(r.matches for r in wsm.replay(wsm.read_log(path)))


def test_cli_run_then_log_show_with_replay(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    out = io.StringIO()
    code = main(["run", "--scene", "case06_opaque_cup_empty", "--log", str(path)], out=out)
    text = out.getvalue()
    assert code == 1  # suspended: the robot must not hand over the cup
    assert "Plan for: I'm thirsty. Pass me the water." in text
    assert "[probe]" in text and "evidence" in text
    assert "Outcome: suspended — clarify:" in text
    shown = io.StringIO()
    assert main(["log", "show", str(path), "--replay"], out=shown) == 0
    lines = shown.getvalue().splitlines()
    assert lines[0].split()[:2] == ["0", "plan"]
    assert lines[-1] == "1/1 checks reproduced"


def test_cli_run_completes_and_reports_bad_input(tmp_path: Path) -> None:
    out = io.StringIO()
    assert main(["run", "--scene", "twin03_light_on"], out=out) == 0
    assert out.getvalue().rstrip().endswith("Outcome: completed")
    assert main(["run", "--scene", str(tmp_path / "nope.json")], out=io.StringIO()) == 2
    assert main(["log", "show", str(tmp_path / "nope.jsonl")], out=io.StringIO()) == 2


def test_cli_run_takes_the_reasoner_options(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_:
        main(["run", "--help"])
    assert exit_.value.code == 0
    usage = capsys.readouterr().out
    assert "--llm MODEL" in usage and "--api-base URL" in usage and "--no-probes" in usage
