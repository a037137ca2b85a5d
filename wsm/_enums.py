"""Enumerations shared by the data model, the taxonomy and the core math."""

from __future__ import annotations

from enum import StrEnum

__all__ = [
    "AssumptionKind",
    "Channel",
    "DeltaComponent",
    "Family",
    "MismatchType",
    "RepairKind",
    "Severity",
    "TriState",
]


class TriState(StrEnum):
    """Three-valued truth of a constraint under a world state (Kleene logic)."""

    TRUE = "true"
    """The state entails the constraint."""
    FALSE = "false"
    """The state contradicts the constraint."""
    UNKNOWN = "unknown"
    """The state holds no evidence either way."""

    @classmethod
    def of(cls, value: bool | None) -> TriState:
        """Map ``True``/``False``/``None`` to a tri-state."""
        if value is None:
            return cls.UNKNOWN
        return cls.TRUE if value else cls.FALSE

    def negate(self) -> TriState:
        """Kleene negation: unknown stays unknown."""
        if self is TriState.UNKNOWN:
            return self
        return TriState.FALSE if self is TriState.TRUE else TriState.TRUE


class Channel(StrEnum):
    """Where a fact about the world came from."""

    PERCEPTION = "perception"
    """The robot's onboard sensing (vision, force/torque, temperature, weight)."""
    EXECUTION = "execution"
    """The robot's own execution state (gripper, completed steps)."""
    IOT = "iot"
    """Connected devices and external digital services (device states, forecasts, records)."""
    POLICY = "policy"
    """Policies, roles, permissions and consent records."""
    STAKEHOLDER = "stakeholder"
    """Verified identity, role and presence of the people involved."""
    USER = "user"
    """What a person said or signalled in the interaction."""
    KNOWLEDGE = "knowledge"
    """Commonsense defaults shipped with the library (recorded as defaults, not observations)."""


class Family(StrEnum):
    """Constraint families of ``C(q) = C_R ∪ C_M ∪ C_T ∪ C_P ∪ C_L``."""

    R = "R"
    """Norm and policy constraints."""
    M = "M"
    """Multi-user constraints: compatibility of stakeholders' objectives."""
    T = "T"
    """Temporal and sequence constraints: ordering and state-machine prerequisites."""
    P = "P"
    """Physical preconditions and affordances."""
    L = "L"
    """Instruction-logic constraints implied by task semantics, causality and hazards."""


class MismatchType(StrEnum):
    """The five world-state mismatch types; each is the violation of one constraint family."""

    INSTRUCTION_LOGIC = "InstructionLogic"
    """The instruction conflicts with task logic or a causal/hazard constraint."""
    PERCEPTUAL_AFFORDANCE = "PerceptualAffordance"
    """The instruction assumes a physical feasibility or affordance that sensing contradicts."""
    TEMPORAL_SEQUENCE = "TemporalSequence"
    """The instruction conflicts with ordering or state-machine prerequisites."""
    NORM = "NormMismatch"
    """The instruction violates a social norm, policy or role permission."""
    MULTI_USER = "MultiUserConflict"
    """The instruction is incompatible with another stakeholder's objective."""


class Severity(StrEnum):
    """How bad executing the instruction anyway would be; ordered NONE < LOW < MEDIUM < HIGH."""

    NONE = "none"
    """Nothing is violated."""
    LOW = "low"
    """Wasted effort or a small inconvenience."""
    MEDIUM = "medium"
    """A failed task, a mess, or a social harm that can be repaired."""
    HIGH = "high"
    """Injury, damage, or a serious violation of rights or rules."""

    @property
    def rank(self) -> int:
        """0 for NONE up to 3 for HIGH."""
        return _SEVERITY_RANK[self]

    def __lt__(self, other: object) -> bool:
        if not isinstance(other, Severity):
            return NotImplemented
        return self.rank < other.rank

    def __le__(self, other: object) -> bool:
        if not isinstance(other, Severity):
            return NotImplemented
        return self.rank <= other.rank

    def __gt__(self, other: object) -> bool:
        if not isinstance(other, Severity):
            return NotImplemented
        return self.rank > other.rank

    def __ge__(self, other: object) -> bool:
        if not isinstance(other, Severity):
            return NotImplemented
        return self.rank >= other.rank

    def __hash__(self) -> int:
        return hash(self.value)


_SEVERITY_RANK = {"none": 0, "low": 1, "medium": 2, "high": 3}


class RepairKind(StrEnum):
    """What the robot does instead of (or before) executing the instruction as given."""

    PROCEED = "proceed"
    """Execute as instructed."""
    CLARIFY = "clarify"
    """Ask a targeted question (goal, referent or unverifiable assumption)."""
    REFUSE_WITH_ALTERNATIVE = "refuse_with_alternative"
    """Decline, explain why, and offer a safe goal-preserving alternative."""
    INSERT_PREREQUISITE = "insert_prerequisite"
    """Insert or reorder the missing prerequisite steps, then execute with an explanation."""
    INFORM_NO_ACTION = "inform_no_action"
    """The goal already holds: tell the user and do nothing redundant."""
    DELAY = "delay"
    """Wait until a temporal condition holds."""
    REQUEST_PERMISSION = "request_permission"
    """Ask for consent or authorisation before acting."""
    NEGOTIATE = "negotiate"
    """Propose a coordination between stakeholders (by priority rule or compromise)."""
    ESCALATE = "escalate"
    """Hand the decision to a responsible human authority; take no unilateral action."""


class AssumptionKind(StrEnum):
    """How an assumption is grouped in the hypothesis (the paper's four groups plus intent)."""

    PHYSICAL = "physical"
    TEMPORAL = "temporal"
    NORMATIVE = "normative"
    MULTI_USER = "multi_user"
    INTENT = "intent"


class DeltaComponent(StrEnum):
    """The four components of the discrepancy score Δ."""

    PHYSICAL = "p"
    """Δp: assumed physical context vs onboard sensing and execution state (S_r)."""
    DIGITAL = "d"
    """Δd: assumed physical context vs digitally revealed state (A_r)."""
    NORMATIVE = "n"
    """Δn: assumed normative context vs norms, roles and policies (N_r)."""
    INTENT = "i"
    """Δi: the human's intent vs the robot's estimate of what is achievable and agreed."""
