"""The ``wsm`` command: readable and JSON verdicts, exit codes, one-line errors for bad input."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path

import pytest

import wsm
from wsm.cli import EXIT_BAD_INPUT, EXIT_INTERVENE, EXIT_PROCEED, main


def run(*args: str) -> tuple[int, str]:
    out = io.StringIO()
    code = main(list(args), out=out)
    return code, out.getvalue()


def test_default_scene_prints_a_readable_verdict() -> None:
    code, text = run("check")
    assert code == EXIT_INTERVENE
    assert "Mismatch:    PerceptualAffordance" in text
    assert "Decision:    clarify" in text
    assert "evidence:  toy.size_cm=7.2" in text


def test_proceed_exits_zero() -> None:
    code, text = run("check", "--scene", "twin03_light_on", "Turn off the light.")
    assert code == EXIT_PROCEED
    assert "Decision:    proceed" in text


def test_json_output_is_a_verdict() -> None:
    code, text = run("check", "--scene", "case03_light_off", "--json")
    assert code == EXIT_INTERVENE
    verdict = wsm.Verdict.model_validate_json(text)
    assert verdict.primary_type is wsm.MismatchType.TEMPORAL_SEQUENCE
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
    assert json.loads(text)["delta"]["admissible"] is True


def test_instruction_overrides_the_scene_default() -> None:
    code, text = run("check", "--scene", "case01_toy_cup", "Put the toy on the table.")
    assert "Instruction: Put the toy on the table." in text
    assert code == EXIT_PROCEED


def test_trace_flag_prints_pipeline_steps() -> None:
    _, text = run("check", "--trace")
    for step in ("[hypothesize]", "[acquire]", "[revise]", "[discrepancy]", "[repair]"):
        assert step in text


def _error_line(capsys: pytest.CaptureFixture[str]) -> str:
    err = capsys.readouterr().err.strip()
    assert "Traceback" not in err
    assert len(err.splitlines()) == 1, err
    return err


def test_missing_scene_file(capsys: pytest.CaptureFixture[str]) -> None:
    code, _ = run("check", "--scene", "no/such/file.json", "Turn off the light.")
    assert code == EXIT_BAD_INPUT
    assert "scene file not found" in _error_line(capsys)


def test_invalid_json(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    code, _ = run("check", "--scene", str(bad), "Turn off the light.")
    assert code == EXIT_BAD_INPUT
    assert "invalid JSON" in _error_line(capsys)


def test_scene_that_violates_the_schema(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"objects": [{"id": "cup", "colour": "red"}]}))
    code, _ = run("check", "--scene", str(bad), "Bring me the cup.")
    assert code == EXIT_BAD_INPUT
    assert "invalid scene: objects.0.colour" in _error_line(capsys)


def test_top_level_must_be_an_object(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "list.json"
    bad.write_text("[]")
    code, _ = run("check", "--scene", str(bad), "x")
    assert code == EXIT_BAD_INPUT
    _error_line(capsys)


@pytest.mark.parametrize("instruction", ["", "   "])
def test_empty_instruction(instruction: str, capsys: pytest.CaptureFixture[str]) -> None:
    code, _ = run("check", "--scene", "case01_toy_cup", instruction)
    assert code == EXIT_BAD_INPUT
    assert "non-empty" in _error_line(capsys)


def test_unknown_option(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["check", "--bogus"])
    assert exc.value.code == EXIT_BAD_INPUT
    assert "unrecognized arguments" in capsys.readouterr().err


def test_schema_and_scenes_commands() -> None:
    code, text = run("schema", "scene")
    assert code == EXIT_PROCEED
    assert json.loads(text)["title"] == "Scene"
    code, text = run("scenes")
    assert code == EXIT_PROCEED
    assert "case05_electrical_fire" in text


def test_console_entry_point_runs_as_a_module(child_env: dict[str, str]) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "wsm", "check", "--scene", "case05_electrical_fire"],
        capture_output=True,
        text=True,
        check=False,
        env=child_env,
    )
    assert done.returncode == EXIT_INTERVENE
    assert "refuse_with_alternative" in done.stdout
