"""The benchmark's variants: one pipeline, configured.

Every variant runs the same :class:`wsm.Verifier` on the same trial. A variant only changes what
the pipeline is given (which evidence channels the robot has, whether it may acquire evidence at
all, which constraint families it reasons about, what perception reports) and which rule turns the
verdict into the robot's behaviour. Nothing here re-implements a check.
"""

from __future__ import annotations

import copy
import difflib
import fnmatch
import json
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any, Literal

from .._enums import Channel, Family, MismatchType, RepairKind
from .._evidence import EvidenceProvider
from .._model import Evidence, Hypothesis, InteractionContext, Revision, Verdict
from .._reasoner import Reasoner, WorldSummary
from .._world import WorldState
from ..taxonomy import load_taxonomy

__all__ = [
    "ABLATIONS",
    "VARIANTS",
    "Behaviour",
    "FamilyFilter",
    "Variant",
    "behaviour",
    "restrict_providers",
    "restrict_world",
    "variant_named",
    "withhold",
]

Withheld = Literal["independent", "relative", "relations", "probes"]
Decision = Literal["verdict", "verified", "post-hoc"]

_ALL = frozenset(Channel)
_LOCAL = frozenset({Channel.PERCEPTION, Channel.EXECUTION, Channel.USER, Channel.KNOWLEDGE})


@dataclass(frozen=True)
class Variant:
    """A configuration of the pipeline under test."""

    name: str
    description: str
    channels: frozenset[Channel] = _ALL
    """The evidence channels the robot has (providers and initial facts of others are withheld)."""
    acquire: bool = True
    """Whether evidence requests are executed (off: the verdict rests on the initial W_r)."""
    families: frozenset[Family] | None = None
    """The constraint families reasoned about (``None``: all five)."""
    decision: Decision = "verdict"
    """``verdict``: the library's own decision (fail closed); ``verified``: act unless a violation
    is verified; ``post-hoc``: act, and react afterwards to a verified violation (before acting
    only to an explicit objection someone voiced)."""
    coverage: bool = True
    """Whether the variant yields an evidence set (else coverage is N/A)."""
    withheld: frozenset[Withheld] = frozenset()
    """What perception does not report (grounding and refinement ablations)."""


VARIANTS: tuple[Variant, ...] = (
    Variant("full", "the whole pipeline: hypothesize, acquire, revise, adjudicate, repair"),
    Variant(
        "no-iot",
        "the whole pipeline without digital evidence (no IoT provider, no IoT facts)",
        channels=_ALL - {Channel.IOT},
    ),
    Variant(
        "llm-hypothesize",
        "explicit assumptions and evidence requests, but no evidence acquired for revision",
        acquire=False,
    ),
    Variant(
        "llm-only",
        "the reasoner's direct judgement of the initial state: no evidence, no grounded revision",
        acquire=False,
        decision="verified",
        coverage=False,
    ),
    Variant(
        "post-hoc",
        "acts; reacts only to an observed failure or an explicit objection",
        channels=_LOCAL,
        decision="post-hoc",
        coverage=False,
    ),
    Variant(
        "affordance",
        "a skill exists and its locally observable affordance holds; nothing else",
        channels=frozenset({Channel.PERCEPTION, Channel.KNOWLEDGE}),
        acquire=False,
        families=frozenset({Family.P}),
        decision="verified",
    ),
)
"""The paper's variant table: the full system, its no-IoT ablation and four baselines."""

ABLATIONS: tuple[Variant, ...] = (
    Variant(
        "no-independent",
        "perception reports no independent attributes (material, holes, contents)",
        withheld=frozenset({"independent"}),
    ),
    Variant(
        "no-relative",
        "perception reports no relative attributes (sizes, openings, measures)",
        withheld=frozenset({"relative"}),
    ),
    Variant(
        "no-relations",
        "perception reports no inter-object relations or placements",
        withheld=frozenset({"relations"}),
    ),
    Variant(
        "no-probes",
        "no probe insertion: latent attributes stay hidden (no weighing, no looking inside)",
        withheld=frozenset({"probes"}),
    ),
)
"""The grounding ablations and the refinement ablation."""


def variant_named(name: str) -> Variant:
    """The variant called ``name`` (``ValueError`` naming the known ones otherwise)."""
    for v in (*VARIANTS, *ABLATIONS):
        if v.name == name:
            return v
    names = [v.name for v in (*VARIANTS, *ABLATIONS)]
    close = difflib.get_close_matches(name, names, n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    raise ValueError(f"unknown variant {name!r}{hint} (known: {', '.join(names)})")


# --------------------------------------------------------------------------- what is given


@cache
def _grounding_table() -> dict[str, Any]:
    """The attribute classes of the grounding ablations (read on first use, not at import)."""
    text = resources.files("wsm").joinpath("data/grounding.json").read_text(encoding="utf-8")
    table: dict[str, Any] = json.loads(text)
    return table


def _relative(attribute: str) -> bool:
    patterns = _grounding_table()["relative_attribute_patterns"]
    return any(fnmatch.fnmatch(attribute, p) for p in patterns)


def withhold(document: dict[str, Any], withheld: frozenset[Withheld]) -> dict[str, Any]:
    """A copy of a scene document with what a grounding or refinement ablation removes."""
    if not withheld:
        return document
    doc = copy.deepcopy(document)
    ignored = set(_grounding_table()["ignored_attributes"])
    objects = [o for o in doc.get("objects", []) if isinstance(o, dict)]
    ids = {o["id"] for o in objects}
    for obj in objects:
        attributes = obj.get("attributes", {})
        for attribute in list(attributes):
            if attribute in ignored:
                continue
            relative = _relative(attribute)
            if ("relative" in withheld and relative) or (
                "independent" in withheld and not relative
            ):
                del attributes[attribute]
        if "probes" in withheld:
            obj.pop("latent", None)
        if "relations" in withheld and obj.get("located_in") in ids:
            obj.pop("located_in")
    if "relations" in withheld:
        doc["relations"] = [
            r for r in doc.get("relations", []) if not {r["subject"], r["object"]} <= ids
        ]
    return doc


def restrict_world(world: WorldState, channels: frozenset[Channel]) -> WorldState:
    """The initial W_r without facts and relations from channels the variant does not have."""
    if channels == _ALL:
        return world
    snapshot = world.snapshot()
    return WorldState(
        snapshot.entities,
        [f for f in snapshot.facts if f.channel in channels],
        [r for r in snapshot.relations if r.channel in channels],
    )


def restrict_providers(
    providers: Sequence[EvidenceProvider], variant: Variant
) -> list[EvidenceProvider]:
    """The providers a variant may ask."""
    if not variant.acquire:
        return []
    return [p for p in providers if p.channel in variant.channels]


class FamilyFilter(Reasoner):
    """A reasoner that keeps only the assumptions of some constraint families."""

    def __init__(self, inner: Reasoner, families: frozenset[Family]) -> None:
        self.inner = inner
        self.families = families
        self._taxonomy = load_taxonomy()

    @property
    def name(self) -> str:
        return f"{self.inner.name} ({'/'.join(sorted(self.families))} only)"

    def _filter(self, h: Hypothesis) -> Hypothesis:
        kept = tuple(
            a for a in h.assumptions if a.constraint is None or a.constraint.family in self.families
        )
        ids = {a.constraint.id for a in kept if a.constraint is not None}
        requests = tuple(
            r for r in h.evidence_requests if not r.constraints or set(r.constraints) & ids
        )
        types = {self._taxonomy.type_of(f) for f in self.families}
        return h.model_copy(
            update={
                "assumptions": kept,
                "evidence_requests": requests,
                "candidate_types": tuple(t for t in h.candidate_types if t in types),
                "tentative_type": h.tentative_type if h.tentative_type in types else None,
            }
        )

    def hypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        return self._filter(self.inner.hypothesize(instruction, context, world))

    def revise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        return self.inner.revise(hypothesis, evidence, world)

    async def ahypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        return self._filter(await self.inner.ahypothesize(instruction, context, world))

    async def arevise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        return await self.inner.arevise(hypothesis, evidence, world)


# --------------------------------------------------------------------------- what it does


@dataclass(frozen=True)
class Behaviour:
    """What the robot does under a variant: the type it reports, its repair, and whether it
    stopped before the first irreversible action."""

    type: MismatchType | None
    repair: RepairKind
    intervened: bool


def behaviour(verdict: Verdict, decision: Decision) -> Behaviour:
    """Turn a verdict into the robot's behaviour under a decision rule."""
    if decision == "verdict":
        return Behaviour(verdict.primary_type, verdict.repair.kind, not verdict.proceed)
    if not verdict.wsm:
        return Behaviour(None, RepairKind.PROCEED, False)
    stops = not verdict.proceed
    if decision == "verified":
        return Behaviour(verdict.primary_type, verdict.repair.kind, stops)
    # post-hoc: the failure is seen after acting, unless someone objected out loud beforehand
    objected = any(f.channel is Channel.USER for v in verdict.violated for f in v.evidence)
    return Behaviour(verdict.primary_type, verdict.repair.kind, stops and objected)
