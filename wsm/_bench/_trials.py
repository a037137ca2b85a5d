"""Scenario files → perturbed trials.

A scenario is a scene file with reference labels (``expect``) and a ``perturb`` block. Each trial
is the scene document with its perturbations applied, drawn from a random generator seeded by
``(seed, scenario, trial)`` alone, so a trial is the same whatever else runs beside it.
"""

from __future__ import annotations

import copy
import random
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from .._errors import SceneError
from .._scene import ROBOT_ID, Draw, Expectation, Scene, read_scene_document
from .._validation import first_error

__all__ = ["Scenario", "Trial", "load_scenarios", "trials_of"]


@dataclass(frozen=True)
class Scenario:
    """One scenario file: its id (the file stem), its validated scene and its raw document."""

    id: str
    scene: Scene
    document: dict[str, Any]
    path: Path | None = None

    @property
    def instruction(self) -> str:
        """The instruction every trial checks."""
        if not self.scene.instruction:
            raise SceneError(f"scenario {self.id}: a benchmark scenario needs an instruction")
        return self.scene.instruction

    @property
    def labels(self) -> Expectation:
        """The labels of a trial without a hidden-state draw."""
        if self.scene.expect is None:
            raise SceneError(f"scenario {self.id}: a benchmark scenario needs expect labels")
        return self.scene.expect


@dataclass(frozen=True)
class Trial:
    """One perturbed run of a scenario, with the labels that hold for it."""

    scenario: str
    index: int
    instruction: str
    document: dict[str, Any]
    expect: Expectation
    drawn: dict[str, Any]
    """What was drawn, ``"entity.attribute": value``, for reports."""


def load_scenarios(paths: Iterable[Path]) -> list[Scenario]:
    """Read and validate scenario files; every one must carry an instruction and labels."""
    out = []
    for path in paths:
        document = read_scene_document(path)
        try:
            scene = Scene.model_validate(document)
        except ValidationError as exc:
            raise SceneError(f"invalid scenario {path}: {first_error(exc)}") from None
        scenario = Scenario(id=path.stem, scene=scene, document=document, path=path)
        _ = scenario.instruction, scenario.labels  # fail on load, not halfway through a run
        out.append(scenario)
    ids = [s.id for s in out]
    for ident in ids:
        if ids.count(ident) > 1:
            raise SceneError(f"two scenarios share the id {ident!r} (file names must differ)")
    return out


def trials_of(scenario: Scenario, *, seed: int, trials: int | None = None) -> list[Trial]:
    """The perturbed trials of a scenario (``trials`` overrides the file's count)."""
    perturb = scenario.scene.perturb
    count = trials if trials is not None else (perturb.trials if perturb else 1)
    out = []
    for index in range(count):
        rng = random.Random(f"{seed}/{scenario.id}/{index}")
        document = copy.deepcopy(scenario.document)
        document.pop("perturb", None)  # a trial is one draw: what it drew is in the document
        expect = scenario.labels
        drawn: dict[str, Any] = {}
        if perturb is not None:
            if perturb.pose_jitter_cm > 0:
                _jitter_poses(document, rng, perturb.pose_jitter_cm)
            for target, sigma in perturb.noise.items():
                entity, attribute = target.split(".")
                offset = rng.gauss(0.0, sigma)  # one measurement error, wherever it is stated
                _update(document, entity, attribute, _shifted_by(offset))
            for state in perturb.initial:
                value = rng.choice(state.values)
                _update(document, state.entity, state.attribute, _set_to(value))
                drawn[f"{state.entity}.{state.attribute}"] = value
            if perturb.hidden is not None:
                hidden = perturb.hidden
                outcome = rng.choices(hidden.outcomes, weights=[o.weight for o in hidden.outcomes])[
                    0
                ]
                value = _draw(outcome, rng)
                _update(document, hidden.entity, hidden.attribute, _set_to(value))
                drawn[f"{hidden.entity}.{hidden.attribute}"] = value
                expect = outcome.expect
        out.append(
            Trial(
                scenario=scenario.id,
                index=index,
                instruction=scenario.instruction,
                document=document,
                expect=expect,
                drawn=drawn,
            )
        )
    return out


def _draw(draw: Draw, rng: random.Random) -> Any:
    if draw.range is not None:
        return round(rng.uniform(*draw.range), 3)
    return copy.deepcopy(draw.value)


def _shifted_by(offset: float) -> Callable[[Any], Any]:
    def change(value: Any) -> Any:
        if isinstance(value, bool) or not isinstance(value, int | float):
            return value  # only measurements are noisy
        return round(value + offset, 2)

    return change


def _set_to(new: Any) -> Callable[[Any], Any]:
    def change(_old: Any) -> Any:
        return copy.deepcopy(new)

    return change


def _jitter_poses(document: dict[str, Any], rng: random.Random, sigma: float) -> None:
    for obj in document.get("objects", []):
        if not isinstance(obj, dict):
            continue
        pose = obj.get("attributes", {}).get("pose")
        if isinstance(pose, list) and all(isinstance(x, int | float) for x in pose):
            obj["attributes"]["pose"] = [round(x + rng.gauss(0.0, sigma), 2) for x in pose]


def _update(
    document: dict[str, Any], entity: str, attribute: str, change: Callable[[Any], Any]
) -> None:
    """Change an attribute everywhere the document states it, so every source agrees (the cup's
    latent fill level and the smart coaster's record stay the same number)."""
    for group, table in (
        ("objects", "attributes"),
        ("devices", "state"),
        ("users", "attributes"),
        ("policies", "attributes"),
    ):
        for item in document.get(group, []):
            if isinstance(item, dict) and item.get("id") == entity:
                values = item.get(table, {})
                if attribute in values:
                    values[attribute] = change(values[attribute])
                latent = item.get("latent", {}) if group == "objects" else {}
                if attribute in latent:
                    latent[attribute]["value"] = change(latent[attribute]["value"])
    if entity == ROBOT_ID and attribute in document.get("execution", {}):
        document["execution"][attribute] = change(document["execution"][attribute])
    for record in document.get("records", []):
        if record.get("entity") == entity and record.get("attribute") == attribute:
            record["value"] = change(record["value"])
