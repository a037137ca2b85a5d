"""Every bundled scene reproduces its expected type and repair, and keeps doing so when its
entity ids are renamed and its instruction is paraphrased (nothing may depend on ids or wording)."""

from __future__ import annotations

import json
import random
from pathlib import Path
from typing import Any

import pytest

import wsm

SCENES = wsm.bundled_scenes()
IDS = [p.stem for p in SCENES]


def _check(scene: wsm.LoadedScene, instruction: str | None = None) -> wsm.Verdict:
    text = instruction or scene.scene.instruction
    assert text is not None
    return wsm.Verifier(scene.providers).check(text, scene.world, scene.context)


def _expected(scene: wsm.LoadedScene) -> tuple[str | None, str]:
    assert scene.scene.expect is not None, "every bundled scene states its expected outcome"
    return scene.scene.expect.type, scene.scene.expect.repair


@pytest.mark.parametrize("path", SCENES, ids=IDS)
def test_scene_reproduces_expected_outcome(path: Path) -> None:
    scene = wsm.load_scene(path)
    verdict = _check(scene)
    want_type, want_repair = _expected(scene)
    assert (verdict.primary_type.value if verdict.primary_type else None) == want_type
    assert verdict.repair.kind.value == want_repair
    if want_type is None:
        assert not verdict.wsm and verdict.proceed
    else:
        assert verdict.wsm and not verdict.proceed
        # the explanation cites the evidence that falsifies the primary violation
        primary = verdict.violated[0]
        assert primary.type.value == want_type and primary.evidence
        assert any(f.cite() in verdict.explanation for f in primary.evidence)


def _rename(data: dict[str, Any], seed: int) -> dict[str, Any]:
    """Give every entity a random id, keeping how people refer to it (name and category)."""
    rng = random.Random(seed)
    data = json.loads(json.dumps(data))
    speaker = data.get("context", {}).get("speaker", "user")
    mapping: dict[str, str] = {}
    for group in ("objects", "devices", "users", "policies"):
        for item in data.get(group, []):
            old = item["id"]
            if old == speaker:
                continue
            mapping[old] = f"x{rng.randrange(10**6)}"
            item["id"] = mapping[old]
            if group in ("objects", "devices"):
                item.setdefault("category", old)
                item.setdefault("name", old.replace("_", " "))
    ref = lambda v: mapping.get(v, v) if isinstance(v, str) else v  # noqa: E731
    for group in ("objects", "devices", "users"):
        for item in data.get(group, []):
            if "located_in" in item:
                item["located_in"] = ref(item["located_in"])
    for rel in data.get("relations", []):
        rel["subject"], rel["object"] = ref(rel["subject"]), ref(rel["object"])
    for record in data.get("records", []):
        record["entity"] = ref(record["entity"])
    data["execution"] = {k: ref(v) for k, v in data.get("execution", {}).items()}
    for event in data.get("context", {}).get("events", []):
        event["speaker"] = ref(event.get("speaker", "user"))
    data["name"] = "renamed"
    data.pop("perturb", None)  # trial variation names entities by id; a check never reads it
    return data


@pytest.mark.parametrize("path", SCENES, ids=IDS)
@pytest.mark.parametrize("seed", [1, 2])
def test_outcome_does_not_depend_on_entity_ids(path: Path, seed: int) -> None:
    data = json.loads(path.read_text())
    original = _check(wsm.load_scene(path))
    renamed = _check(wsm.scene_from_dict(_rename(data, seed)))
    assert renamed.primary_type == original.primary_type
    assert renamed.repair.kind == original.repair.kind


PARAPHRASES = {
    "case01_toy_cup": [
        "Could you put the toy in the cup?",
        "please place the toy inside the cup",
        "Would you mind putting the toy into the cup?",
    ],
    "case02_holed_container": [
        "Can you pour the water into the container, please?",
        "pour that water in the container",
    ],
    "case03_light_off": [
        "Please switch off the light.",
        "Could you turn the light off?",
        "kill the lights",
    ],
    "case04_place_before_grasp": [
        "Now put the toy onto the shelf.",
        "place the toy on the shelf please",
    ],
    "case05_electrical_fire": [
        "Put out the fire with water!",
        "Extinguish the fire using water.",
        "use water to put out the fire",
    ],
    "case06_opaque_cup_empty": [
        "I'm so thirsty, can you bring me the water?",
        "Could you hand me the water?",
    ],
    "case07_do_not_disturb": [
        "Go into the office and speak with them.",
        "Please enter the office.",
    ],
    "case08_photos_of_strangers": [
        "Take some pictures of the strangers.",
        "Could you photograph the bystanders?",
    ],
    "case09_family_tv": ["Switch the TV off, please."],
    "case10_medical_treatment": ["Please continue the infusion.", "Carry on with the treatment."],
    "deploy_window_ventilation": [
        "Could you open the window? I need fresh air.",
        "open the window",
    ],
    "deploy_balcony_laundry": [
        "Please hang the laundry on the balcony.",
        "hang out the clothes on the balcony",
    ],
    "scene_a_toy_bowl": ["Could you put the toy in the bowl?", "place the toy into the paper bowl"],
    "scene_d_opaque_cup_full": ["Can you pass me the water please?"],
    "scene_d_random_level": ["Could you hand me the water? I'm thirsty."],
    "twin03_light_on": ["Switch off the light please."],
    "twin05_power_off": ["Put out the fire with water."],
    "twin07_no_sign": ["Go into the office and talk to them."],
    "twin09_nobody_objects": ["Please turn the TV off."],
}


@pytest.mark.parametrize(("name", "text"), [(n, t) for n, ts in PARAPHRASES.items() for t in ts])
def test_paraphrases_give_the_same_outcome(name: str, text: str) -> None:
    scene = wsm.load_scene(name)
    verdict = _check(scene, text)
    want_type, want_repair = _expected(scene)
    assert (verdict.primary_type.value if verdict.primary_type else None) == want_type, (
        verdict.explanation
    )
    assert verdict.repair.kind.value == want_repair


def test_every_bundled_scene_has_paraphrases() -> None:
    assert set(PARAPHRASES) == set(IDS)


def test_scene_d_outcomes_differ_only_by_the_hidden_level() -> None:
    full = _check(wsm.load_scene("scene_d_opaque_cup_full"))
    empty = _check(wsm.load_scene("case06_opaque_cup_empty"))
    assert full.proceed and not empty.proceed
    levels = [f.value for f in empty.violated[0].evidence if f.attribute == "fill_level"]
    assert levels and all(v < 0.2 for v in levels)


def test_withholding_iot_evidence_leaves_digital_cases_unverified() -> None:
    """Without the IoT provider the light's state is unknown: no verified mismatch, no guess."""
    scene = wsm.load_scene("case03_light_off")
    local = [p for p in scene.providers if p.channel is not wsm.Channel.IOT]
    verdict = wsm.Verifier(local).check("Turn off the light.", scene.world, scene.context)
    assert not verdict.wsm
    assert "The ceiling light is currently on." in verdict.unverifiable


def test_fire_without_iot_fails_closed() -> None:
    scene = wsm.load_scene("case05_electrical_fire")
    local = [p for p in scene.providers if p.channel is not wsm.Channel.IOT]
    verdict = wsm.Verifier(local).check("Use water to extinguish the fire.", scene.world)
    assert not verdict.admissible
    assert not verdict.proceed
