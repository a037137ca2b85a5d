"""Unknown properties: asked about when they matter, never assumed safe, ignored when they don't."""

from __future__ import annotations

from typing import Any

import wsm


def _scene(obj: dict[str, Any], *, devices: list[dict[str, Any]] | None = None) -> wsm.LoadedScene:
    return wsm.scene_from_dict(
        {
            "objects": [
                {"id": "kitchen", "category": "kitchen"},
                {"id": "shelf", "category": "shelf"},
                obj,
            ],
            "devices": devices
            or [{"id": "mw", "category": "microwave", "state": {"power": "off"}}],
        }
    )


def _check(text: str, scene: wsm.LoadedScene) -> wsm.Verdict:
    return wsm.Verifier(scene.providers).check(text, scene.world, scene.context)


TUB = {"id": "tub", "category": "food container"}  # a box whose material and lid are unknown


def test_an_unknown_property_that_matters_is_probed() -> None:
    verdict = _check("Put the tub in the microwave.", _scene(TUB))
    asked = {(r.check, a) for r in verdict.requests for _, a in r.reads}
    assert ("InspectMaterial", "metal") in asked
    assert ("InspectContainer", "sealed") in asked


def test_still_unknown_it_is_a_clarification_never_safe() -> None:
    verdict = _check("Put the tub in the microwave.", _scene(TUB))
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert not verdict.admissible and not verdict.proceed
    assert verdict.repair.question and "food container" in verdict.repair.question


def test_a_probe_that_reveals_the_property_decides() -> None:
    tub = {**TUB, "latent": {"metal": {"value": True, "probes": ["InspectMaterial"]}}}
    verdict = _check("Put the tub in the microwave.", _scene(tub))
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    (fact,) = [f for f in verdict.violated[0].evidence if f.attribute == "metal"]
    assert not fact.default and fact.channel is wsm.Channel.PERCEPTION


def test_a_property_that_does_not_matter_is_not_asked() -> None:
    verdict = _check("Put the tub on the shelf.", _scene(TUB))
    assert verdict.proceed
    assert not any(a in ("metal", "sealed") for r in verdict.requests for _, a in r.reads)


def test_an_unknown_category_is_not_silently_safe() -> None:
    gadget = {"id": "gizmo", "category": "gizmo"}  # a word the knowledge table does not have
    verdict = _check("Put the gizmo in the microwave.", _scene(gadget))
    assert not verdict.proceed


def test_a_default_that_decides_a_safety_condition_is_still_looked_at() -> None:
    fork = {
        "id": "fork",
        "category": "fork",
        "latent": {"metal": {"value": False, "probes": ["InspectMaterial"]}},
    }
    verdict = _check("Put the fork in the microwave.", _scene(fork))
    assert any(r.check == "InspectMaterial" for r in verdict.requests)
    assert verdict.proceed  # this fork, looked at, is not metal (a plastic picnic fork)
