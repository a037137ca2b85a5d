"""The simulated robot in examples/sim: paper scenes end to end, Scene D's ablation, updates."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def sim() -> ModuleType:
    spec = importlib.util.spec_from_file_location("wsm_sim", ROOT / "examples" / "sim" / "sim.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["wsm_sim"] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def test_every_paper_scene_is_handled_as_its_expectation_says(sim: ModuleType) -> None:
    rows = sim.paper_scenes()
    assert len(rows) >= 12
    assert [r.name for r in rows if not r.ok] == []
    by_name = {r.name: r for r in rows}
    assert by_name["case04_place_before_grasp"].status == "completed"  # the grasp was planned
    assert by_name["case06_opaque_cup_empty"].probes >= 1


def test_without_probe_insertion_fewer_mismatches_are_found(sim: ModuleType) -> None:
    a = sim.scene_d_ablation(trials=8, seed=3)
    assert a.depleted > 0
    assert a.found[True] == a.depleted  # weighing the cup finds every nearly empty one
    assert a.found[False] < a.found[True]
    assert a.false_alarms[True] == 0
    assert a.empty_handed_over[True] == 0
    assert a.empty_handed_over[False] == a.depleted - a.found[False]


def test_online_updates_and_prerequisites(sim: ModuleType) -> None:
    lamp = sim.lamp_switched_off()
    assert (lamp.status, lamp.repair.kind.value) == ("suspended", "inform_no_action")
    objection = sim.second_user_objects()
    assert (objection.status, objection.repair.kind.value) == ("suspended", "negotiate")
    washer = sim.washer()
    assert washer.status == "completed"
    assert [washer.plan.steps[i].name for i in washer.done] == ["close", "switch_on"]


def test_the_script_runs(child_env: dict[str, str]) -> None:
    done = subprocess.run(
        [sys.executable, "examples/sim/sim.py", "--trials", "4"],
        capture_output=True,
        text=True,
        check=False,
        cwd=ROOT,
        env=child_env,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert "scenes handled as expected" in done.stdout
    assert "without probe insertion" in done.stdout
