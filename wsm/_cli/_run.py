"""``wsm run``: plan an instruction with probes, execute it on a simulated robot, step by step."""

from __future__ import annotations

import argparse
import sys
from typing import Any, TextIO

from ._common import EXIT_BAD_INPUT, EXIT_INTERVENE, EXIT_PROCEED, add_reasoner_options

DEFAULT_SCENE = "scene_d_opaque_cup_full"


def register(sub: Any) -> None:
    """Add ``run`` to the subcommand parsers."""
    run = sub.add_parser(
        "run", help="plan an instruction with probes and execute it on a simulated robot"
    )
    run.add_argument("instruction", nargs="?", help="the instruction (default: the scene's own)")
    run.add_argument(
        "--scene",
        default=DEFAULT_SCENE,
        help=f"scene file, or the name of a bundled scene (default: {DEFAULT_SCENE})",
    )
    run.add_argument(
        "--no-probes", action="store_true", help="plan without probe insertion (the ablation)"
    )
    run.add_argument("--log", metavar="FILE", help="append the interaction log to FILE (JSONL)")
    add_reasoner_options(run)
    run.set_defaults(func=_run)


def _run(args: argparse.Namespace, out: TextIO) -> int:
    from .._execution import SimulatedRobot, execute
    from .._log import InteractionLog, render_records
    from .._planning import plan_with_probes
    from .._scene import load_scene
    from .._verifier import Verifier
    from ._common import reasoner_from_args

    scene = load_scene(args.scene)
    instruction = args.instruction if args.instruction is not None else scene.scene.instruction
    if instruction is None or not instruction.strip():
        print("wsm: error: instruction must be a non-empty string", file=sys.stderr)
        return EXIT_BAD_INPUT
    # The robot knows only what it sees; everything else comes from the plan's probes.
    verifier = Verifier([], reasoner=reasoner_from_args(args))
    plan = plan_with_probes(
        instruction,
        scene.world,
        verifier=verifier,
        context=scene.context,
        probes=not args.no_probes,
    )
    out.write(plan.render())
    with InteractionLog(args.log) as log:
        result = execute(
            plan, SimulatedRobot(scene.providers), scene.world, verifier=verifier, log=log
        )
    out.write("Run:\n")
    for line in render_records(result.records).splitlines():
        out.write(f"  {line}\n")
    out.write(f"Outcome: {result.status}")
    if result.repair is not None:
        out.write(f" — {result.repair.kind.value}: {result.repair.message}")
    out.write("\n")
    return EXIT_PROCEED if result.status == "completed" else EXIT_INTERVENE
