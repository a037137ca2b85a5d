"""The data model: facts, the two world states' parts, interaction context, hypotheses, verdicts.

Everything here is a pydantic model: serialisable, validated, JSON-Schema exportable. The robot
state ``W_r`` itself (a mutable, queryable scene graph) lives in :mod:`wsm._world`.
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from ._enums import (
    AssumptionKind,
    Channel,
    DeltaComponent,
    Family,
    MismatchType,
    RepairKind,
    Severity,
    TriState,
)
from ._predicates import Predicate

__all__ = [
    "ActionFrame",
    "Assumption",
    "Belief",
    "Constraint",
    "Correction",
    "Cue",
    "DeltaScore",
    "Entity",
    "Evidence",
    "EvidenceRequest",
    "Fact",
    "HumanState",
    "Hypothesis",
    "InteractionContext",
    "Relation",
    "Repair",
    "Revision",
    "TraceStep",
    "Utterance",
    "Verdict",
    "ViolatedConstraint",
]

JsonValue = Any


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


# --------------------------------------------------------------------------- world facts


class Fact(_Frozen):
    """One time-stamped statement about an entity, with where it came from and how sure it is."""

    entity: str
    attribute: str
    value: JsonValue
    channel: Channel
    source: str = "unspecified"
    """The device, sensor, record or rule that produced it (e.g. ``"smart_plug/kitchen"``)."""
    timestamp: float = Field(default=0.0, allow_inf_nan=False)
    """Seconds since the epoch (or any monotonic clock the host uses consistently)."""
    confidence: float = Field(default=1.0, ge=0.0, le=1.0, allow_inf_nan=False)
    default: bool = False
    """True for commonsense defaults: recorded as such, overridden by any observation."""
    absent: bool = False
    """The source was asked and reported nothing: decisive only for closed-world conditions
    (a sign, a consent record, a grant); every other condition stays unknown."""
    stale: bool = False
    """With ``absent``: the fact on record is too old to use, so the attribute is unknown (even
    for closed-world conditions) until a fresh answer arrives."""

    def cite(self) -> str:
        """A short citation used in explanations."""
        origin = f"{self.channel.value}:{self.source}"
        if self.absent:
            return f"{self.entity}.{self.attribute}: nothing on record ({origin})"
        if self.default:
            origin = f"default {origin}"
        return f"{self.entity}.{self.attribute}={_show(self.value)} ({origin})"


def _show(value: JsonValue) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    if value is None:
        return "none"
    if isinstance(value, bool):
        return str(value).lower()
    return str(value)


class Entity(_Frozen):
    """A node of the scene graph: an object, a device, a room, a person, a policy, the robot."""

    id: str
    kind: str = "object"
    """Coarse kind: ``object``, ``device``, ``room``, ``person``, ``policy``, ``robot``, ..."""
    category: str = ""
    """Category from the lexicon (``cup``, ``light``, ``window``); defaults to the id."""
    name: str = ""
    """How people refer to it; defaults to the category."""
    aliases: tuple[str, ...] = ()

    @field_validator("id")
    @classmethod
    def _id_not_blank(cls, value: str) -> str:
        if not value.strip():
            raise ValueError("entity id must not be empty")
        return value

    @property
    def label(self) -> str:
        """The name used in messages."""
        return self.name or self.category or self.id


class Relation(_Frozen):
    """A directed edge of the scene graph: ``subject -relation-> object``."""

    subject: str
    relation: str
    object: str
    channel: Channel = Channel.PERCEPTION
    source: str = "unspecified"
    timestamp: float = 0.0
    confidence: float = Field(default=1.0, ge=0.0, le=1.0)


# --------------------------------------------------------------------------- interaction context


class Utterance(_Frozen):
    """Something a person said, and when."""

    kind: Literal["utterance"] = "utterance"
    speaker: str = "user"
    text: str
    timestamp: float = 0.0


class Correction(_Frozen):
    """A repair by the user ("no, the other cup"): it updates the human-assumption state."""

    kind: Literal["correction"] = "correction"
    speaker: str = "user"
    text: str
    timestamp: float = 0.0
    excludes: tuple[str, ...] = ()
    """Entity ids the user rejected as referents."""


class Cue(_Frozen):
    """A non-verbal cue from a cue provider (hesitation, gaze shift, prosody, confusion)."""

    kind: Literal["cue"] = "cue"
    cue: Literal["hesitation", "gaze_shift", "prosody", "confusion", "low_trust", "agreement"]
    speaker: str = "user"
    timestamp: float = 0.0
    confidence: float = Field(default=1.0, ge=0.0, le=1.0)
    target: str | None = None
    """Entity the cue is about (where gaze went), if any."""


class InteractionContext(_Frozen):
    """The interaction so far, ``u_1:t``: utterances, corrections and cues, oldest first."""

    speaker: str = "user"
    """Who gave the instruction being checked."""
    events: tuple[Utterance | Correction | Cue, ...] = ()
    trust: float = Field(default=1.0, ge=0.0, le=1.0)
    """Trust history with this user (1 = no reason for doubt); low trust lowers τ."""
    attended: tuple[str, ...] = ()
    """Entities the robot last offered or attended to (what "the other one" is relative to)."""

    @property
    def utterances(self) -> tuple[Utterance, ...]:
        """Earlier utterances, oldest first."""
        return tuple(e for e in self.events if isinstance(e, Utterance))

    @property
    def corrections(self) -> tuple[Correction, ...]:
        """User corrections, oldest first."""
        return tuple(e for e in self.events if isinstance(e, Correction))

    @property
    def cues(self) -> tuple[Cue, ...]:
        """Non-verbal cues, oldest first."""
        return tuple(e for e in self.events if isinstance(e, Cue))


# --------------------------------------------------------------------------- human state W_h


class ActionFrame(_Frozen):
    """One command parsed from an instruction: the action and its role fillers."""

    action: str
    verb: str
    text: str
    speaker: str = "user"
    roles: dict[str, str] = Field(default_factory=dict)
    """Role → entity id (``theme``, ``destination``, ``instrument``, ``beneficiary``, ...)."""
    nouns: dict[str, str] = Field(default_factory=dict)
    """Role → the words the instruction used for it."""
    negated: bool = False
    purpose: str | None = None
    description: str = ""
    """The command in words, with referents named ("put the toy into the cup")."""


class Belief(_Frozen):
    """Something the human appears to take for granted, and why we think so."""

    entity: str
    attribute: str
    value: JsonValue
    reason: str


class HumanState(_Frozen):
    """The human-assumption state ``W_h = <I_h, C_h, N_h>`` estimated by a reasoner."""

    intent: tuple[ActionFrame, ...] = ()
    """I_h: what the person wants done (one frame per command)."""
    physical: tuple[Belief, ...] = ()
    """C_h: assumed physical context beyond what the instruction presupposes."""
    normative: tuple[Belief, ...] = ()
    """N_h: assumed normative context (claimed roles and permissions, never trusted as facts)."""
    uncertainty: float = Field(default=0.0, ge=0.0, le=1.0)
    """How unsure the estimate is (raised by confusion and hesitation cues)."""


# --------------------------------------------------------------------------- constraints


class Constraint(_Frozen):
    """An instruction-implied condition ``φ`` in one family, checkable against ``W_r``."""

    id: str
    family: Family
    text: str
    """The assumption in words ("The toy fits through the cup's opening.")."""
    predicate: Predicate
    severity: Severity = Severity.MEDIUM
    presupposed: bool = True
    """The instruction takes φ for granted, so ``sat_h = 1`` unless ``W_h`` says otherwise."""
    critical: bool = False
    """A safety or norm condition: admissibility needs it verified, never assumed."""
    frame: int = 0
    """Index of the action frame it comes from."""
    repair: RepairKind | None = None
    """A repair preferred by the rule that produced it, overriding the type's default."""
    alternatives: tuple[str, ...] = ()
    """Goal-preserving alternatives, already worded."""
    substitutes: tuple[str, ...] = ()
    """Entity ids that could replace the failing role filler; kept only if φ then holds."""
    substitute_for: str | None = None
    substitute_text: str | None = None
    """How to offer a substitute, with ``{candidate}`` for its name."""
    prerequisites: tuple[str, ...] = ()
    """Steps that restore φ when the robot can achieve it itself (``grasp toy``)."""
    channels: tuple[Channel, ...] = ()
    """Channels that can decide φ (for Δ attribution when it stays unknown)."""
    rule: str = ""
    """The library rule that produced φ (``place_in.fits``), for audit."""
    sat_h: TriState = TriState.UNKNOWN
    sat_r: TriState = TriState.UNKNOWN


class Assumption(_Frozen):
    """An implicit assumption of the instruction, with the constraint that tests it."""

    id: str
    kind: AssumptionKind
    text: str
    constraint: Constraint | None = None


# --------------------------------------------------------------------------- evidence


class EvidenceRequest(_Frozen):
    """An executable check: what to run, on what, why, and what would confirm the assumption."""

    id: str
    check: str
    """The probe or query, e.g. ``MeasureRelativeSize`` or ``DeviceState``."""
    arguments: tuple[str, ...] = ()
    channel: Channel
    why: str = ""
    expected: str = ""
    reads: tuple[tuple[str, str], ...] = ()
    """The ``(entity, attribute)`` facts the check establishes."""
    constraints: tuple[str, ...] = ()

    def render(self) -> str:
        """``Check(arg, ...)``."""
        return f"{self.check}({', '.join(self.arguments)})"


class Evidence(_Frozen):
    """A provider's answer to one request."""

    request: str
    status: Literal["answered", "unavailable", "error", "timeout"] = "answered"
    facts: tuple[Fact, ...] = ()
    relations: tuple[Relation, ...] = ()
    detail: str = ""
    provider: str = ""


# --------------------------------------------------------------------------- reasoner contract


class Hypothesis(_Frozen):
    """Stage I output: explicit assumptions, candidate types and executable evidence requests."""

    human: HumanState
    assumptions: tuple[Assumption, ...] = ()
    candidate_types: tuple[MismatchType, ...] = ()
    evidence_requests: tuple[EvidenceRequest, ...] = Field(default=(), max_length=5)
    tentative_type: MismatchType | None = None
    task_risk: float = Field(default=0.0, ge=0.0, le=1.0)
    """How risky the requested actions are (0 benign … 1 hazardous); lowers τ."""
    unmapped: tuple[str, ...] = ()
    """Parts of the instruction that map to no known action."""
    trace: tuple[TraceStep, ...] = ()
    """What the reasoner reports for the verdict trace (model calls, tokens, latency, attempts,
    fallbacks); the verifier appends it after its own hypothesize step."""

    @property
    def constraints(self) -> tuple[Constraint, ...]:
        """The constraints behind the assumptions, in order."""
        return tuple(a.constraint for a in self.assumptions if a.constraint is not None)


class Revision(_Frozen):
    """Stage II output: the hypothesis revised against acquired evidence."""

    wsm: bool
    primary_type: MismatchType | None = None
    supported_types: tuple[MismatchType, ...] = ()
    supported_by: tuple[str, ...] = ()
    """Citations of the evidence behind the supported types (checked by the core)."""
    failed_assumptions: tuple[str, ...] = ()
    explanation: str = ""
    recommended_handling: RepairKind = RepairKind.PROCEED
    trace: tuple[TraceStep, ...] = ()
    """What the reasoner reports for the verdict trace (as for :class:`Hypothesis`)."""


# --------------------------------------------------------------------------- verdict


class ViolatedConstraint(_Frozen):
    """A constraint the human assumes and ``W_r`` falsifies, with the falsifying evidence."""

    constraint: Constraint
    type: MismatchType
    evidence: tuple[Fact, ...]


class DeltaScore(_Frozen):
    """Δ with its four components, the weights used, the threshold and the trigger."""

    physical: float = Field(ge=0.0, le=1.0)
    digital: float = Field(ge=0.0, le=1.0)
    normative: float = Field(ge=0.0, le=1.0)
    intent: float = Field(ge=0.0, le=1.0)
    weights: dict[DeltaComponent, float]
    total: float
    tau: float
    admissible: bool
    triggered: bool


class Repair(_Frozen):
    """What to do instead of executing the instruction as given."""

    kind: RepairKind
    message: str
    """What the robot says to the person."""
    question: str | None = None
    alternatives: tuple[str, ...] = ()
    inserted_steps: tuple[str, ...] = ()
    """Steps to carry out instead: the prerequisites then the instruction (insert_prerequisite),
    or the commands of the utterance that still stand when one of them is redundant
    (inform_no_action)."""


class TraceStep(_Frozen):
    """One step of the pipeline, for audit."""

    step: str
    detail: str
    elapsed_ms: float = 0.0


class Verdict(_Frozen):
    """The result of :meth:`wsm.Verifier.check`."""

    instruction: str
    wsm: bool
    """A mismatch is verified: some φ has ``sat_h = 1`` and ``sat_r = 0`` on evidence."""
    primary_type: MismatchType | None = None
    types: tuple[MismatchType, ...] = ()
    """Every type with an evidence-backed violation, in precedence order."""
    violated: tuple[ViolatedConstraint, ...] = ()
    failed_assumptions: tuple[str, ...] = ()
    unverifiable: tuple[str, ...] = ()
    """Assumptions that matter but could not be verified either way."""
    severity: Severity = Severity.NONE
    repair: Repair
    explanation: str
    delta: DeltaScore
    admissible: bool
    evidence: tuple[Fact, ...] = ()
    """Every fact acquired or consulted for this check."""
    evidence_sources: tuple[Channel, ...] = ()
    requests: tuple[EvidenceRequest, ...] = ()
    frames: tuple[ActionFrame, ...] = ()
    constraints: tuple[Constraint, ...] = ()
    """Every evaluated constraint with its ``sat_h`` and ``sat_r``."""
    trace: tuple[TraceStep, ...] = ()

    @property
    def proceed(self) -> bool:
        """True when the robot may execute the instruction as given."""
        return self.repair.kind is RepairKind.PROCEED
