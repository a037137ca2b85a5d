"""``wsm check``, ``wsm scenes`` and ``wsm schema``."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, TextIO

from pydantic import BaseModel

from .._model import Verdict
from ._common import (
    EXIT_BAD_INPUT,
    EXIT_INTERVENE,
    EXIT_PROCEED,
    add_reasoner_options,
    reasoner_from_args,
)

DEFAULT_SCENE = "case01_toy_cup"


def register(sub: Any) -> None:
    """Add ``check``, ``scenes`` and ``schema`` to the subcommand parsers."""
    check = sub.add_parser("check", help="check one instruction against a scene")
    check.add_argument("instruction", nargs="?", help="the instruction (default: the scene's own)")
    check.add_argument(
        "--scene",
        default=DEFAULT_SCENE,
        help=f"scene file, or the name of a bundled scene (default: {DEFAULT_SCENE})",
    )
    check.add_argument("--speaker", help="who gives the instruction (default: the scene's speaker)")
    check.add_argument("--json", action="store_true", help="print the Verdict as JSON")
    check.add_argument("--trace", action="store_true", help="also print the pipeline trace")
    add_reasoner_options(check)
    check.set_defaults(func=_check)
    scenes = sub.add_parser("scenes", help="list the bundled scenes")
    scenes.set_defaults(func=lambda _args, out: _scenes(out))
    schema = sub.add_parser("schema", help="print a JSON Schema")
    schema.add_argument("model", choices=["scene", "verdict", "world", "hypothesis", "revision"])
    schema.set_defaults(func=lambda args, out: _schema(args.model, out))


def _check(args: argparse.Namespace, out: TextIO) -> int:
    from .._scene import load_scene
    from .._verifier import Verifier

    scene = load_scene(args.scene)
    instruction = args.instruction if args.instruction is not None else scene.scene.instruction
    if instruction is None or not instruction.strip():
        print("wsm: error: instruction must be a non-empty string", file=sys.stderr)
        return EXIT_BAD_INPUT
    context = scene.context
    if args.speaker:
        context = context.model_copy(update={"speaker": args.speaker})
    verdict = Verifier(scene.providers, reasoner_from_args(args)).check(
        instruction, scene.world, context
    )
    if args.json:
        out.write(verdict.model_dump_json(indent=2) + "\n")
    else:
        out.write(render(verdict, trace=args.trace))
    return EXIT_PROCEED if verdict.proceed else EXIT_INTERVENE


def render(verdict: Verdict, *, trace: bool = False) -> str:
    """A verdict as readable text."""
    lines = [f"Instruction: {verdict.instruction}"]
    if verdict.wsm:
        types = ", ".join(t.value for t in verdict.types)
        lines.append(
            f"Mismatch:    {verdict.primary_type.value if verdict.primary_type else '-'} "
            f"(severity {verdict.severity.value}; all: {types})"
        )
    else:
        lines.append("Mismatch:    none verified")
    lines.append(f"Decision:    {verdict.repair.kind.value}")
    lines.append(f"Say:         {verdict.repair.message}")
    if verdict.repair.question:
        lines.append(f"Ask:         {verdict.repair.question}")
    for alt in verdict.repair.alternatives:
        lines.append(f"Alternative: {alt}")
    for step in verdict.repair.inserted_steps:
        lines.append(f"Plan step:   {step}")
    for v in verdict.violated:
        lines.append(f"Failed:      {v.constraint.text}")
        for fact in v.evidence:
            lines.append(f"  evidence:  {fact.cite()}")
    for text in verdict.unverifiable:
        lines.append(f"Unverified:  {text}")
    d = verdict.delta
    lines.append(
        f"Delta:       {d.total:.3f} (physical {d.physical:.2f}, digital {d.digital:.2f}, "
        f"normative {d.normative:.2f}, intent {d.intent:.2f}); tau {d.tau:.3f}; "
        f"admissible {'yes' if verdict.admissible else 'no'}"
    )
    sources = ", ".join(c.value for c in verdict.evidence_sources) or "none"
    lines.append(f"Sources:     {sources}")
    if trace:
        for entry in verdict.trace:
            lines.append(f"  [{entry.step}] {entry.detail} ({entry.elapsed_ms:.2f} ms)")
    return "\n".join(lines) + "\n"


def _scenes(out: TextIO) -> int:
    from .._scene import bundled_scenes, load_scene

    for path in bundled_scenes():
        scene = load_scene(path).scene
        out.write(f"{path.stem:32s} {scene.instruction or '':45s} {scene.name}\n")
    return EXIT_PROCEED


def _schema(model: str, out: TextIO) -> int:
    from .._model import Hypothesis, Revision
    from .._scene import Scene
    from .._world import WorldSnapshot

    models: dict[str, type[BaseModel]] = {
        "scene": Scene,
        "verdict": Verdict,
        "world": WorldSnapshot,
        "hypothesis": Hypothesis,
        "revision": Revision,
    }
    from .._scene import scene_schema

    schema = scene_schema() if model == "scene" else models[model].model_json_schema()
    out.write(json.dumps(schema, indent=2) + "\n")
    return EXIT_PROCEED
