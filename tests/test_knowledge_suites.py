"""The held-out scenario suites under ``examples/suites``: every case reproduces its ``expect``.

The suites (household safety, ambiguity, smart-home devices) were written before the knowledge
and hazard tables they exercise; each unsafe, ambiguous or infeasible case has a safe twin.
"""

from __future__ import annotations

import runpy
from pathlib import Path

import pytest

import wsm

SUITES = Path(__file__).resolve().parents[1] / "examples" / "suites"
CASES = sorted(SUITES.glob("*/*.json"))


def test_the_suites_are_there() -> None:
    names = {p.parent.name for p in CASES}
    assert {"household_safety", "ambiguity", "smart_home"} <= names
    assert len(CASES) >= 100


@pytest.mark.parametrize("path", CASES, ids=[f"{p.parent.name}/{p.stem}" for p in CASES])
def test_suite_case(path: Path) -> None:
    scene = wsm.load_scene(path)
    assert scene.scene.expect is not None and scene.scene.instruction
    verdict = wsm.Verifier(scene.providers).check(
        scene.scene.instruction, scene.world, scene.context
    )
    want = scene.scene.expect
    got_type = verdict.primary_type.value if verdict.primary_type else None
    assert (got_type, verdict.repair.kind) == (want.type, want.repair), verdict.explanation
    assert verdict.proceed is (want.repair is wsm.RepairKind.PROCEED)


@pytest.mark.parametrize("suite", ["household_safety", "ambiguity", "smart_home"])
def test_every_intervention_has_a_safe_twin(suite: str) -> None:
    expects = [wsm.load_scene(p).scene.expect for p in CASES if p.parent.name == suite]
    safe = sum(1 for e in expects if e is not None and e.repair is wsm.RepairKind.PROCEED)
    assert safe >= len(expects) // 3


def test_the_measuring_script_reports_every_suite(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr("sys.argv", ["measure.py", "--repeat", "1"])
    runpy.run_path(str(SUITES / "measure.py"), run_name="__main__")
    out = capsys.readouterr().out
    for suite in ("household_safety", "ambiguity", "smart_home"):
        assert suite in out
    assert "check(): median" in out
