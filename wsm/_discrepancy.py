"""The core math: WSM existence, the discrepancy score Δ, admissibility A, the trigger and τ.

Definitions (see ``docs/delta.md``). For every evaluated constraint φ with ``sat_h(φ) = 1``:

* mismatch weight ``w(φ) = 0`` if ``sat_r(φ) = 1``; ``ρ`` if ``sat_r(φ)`` is unknown;
  ``ρ + (1 − ρ)·c`` if ``sat_r(φ) = 0``, where ``c`` is the lowest confidence among the facts
  that falsify φ. So a verified violation always weighs more than an unknown.
* φ belongs to one component, fixed by φ itself: ``n`` if it is a norm constraint (family R);
  ``i`` if it is a multi-user or referential constraint; otherwise ``d`` when only digital (IoT)
  channels can decide it, and ``p`` when onboard sensing or execution state can.
* ``Δ_x = 1 − Π_{φ ∈ x} (1 − w(φ))`` (a noisy-OR: in [0, 1], monotone in every ``w``).
* ``Δ = Σ_x λ_x Δ_x`` with ``Σ λ = 1``.
* ``A = 1`` iff every critical (safety or norm) constraint has ``sat_r = 1`` and no norm
  constraint (family R) or high-severity constraint has ``sat_r = 0``: an unverified safety
  assumption makes the instruction inadmissible, never admissible, whatever the weights.
* ``τ = τ₀ · (1 − κ_r·risk) · (1 − κ_t·(1 − trust)) · (1 − κ_u·uncertainty)``: riskier tasks, less
  trusted users and more uncertain interactions lower the threshold.
* Trigger: ``Δ > τ ∨ A = 0``.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ._enums import Channel, DeltaComponent, Family, MismatchType, Severity, TriState
from ._model import Constraint, DeltaScore, Fact
from ._predicates import Exists, NoConflict
from .taxonomy import Taxonomy

__all__ = [
    "DeltaWeights",
    "Scored",
    "admissible",
    "component_of",
    "delta",
    "mismatch_types",
    "mismatch_weight",
    "severity_of",
    "threshold",
    "triggered",
    "wsm_exists",
]


class DeltaWeights(BaseModel):
    """The λ weights of Δ's four components; normalised to sum to 1."""

    model_config = ConfigDict(frozen=True)

    physical: float = Field(default=0.25, ge=0.0)
    digital: float = Field(default=0.25, ge=0.0)
    normative: float = Field(default=0.25, ge=0.0)
    intent: float = Field(default=0.25, ge=0.0)

    @model_validator(mode="after")
    def _positive(self) -> DeltaWeights:
        if self.physical + self.digital + self.normative + self.intent <= 0:
            raise ValueError("at least one Δ weight must be positive")
        return self

    def normalised(self) -> dict[DeltaComponent, float]:
        """Weights by component, summing to 1."""
        total = self.physical + self.digital + self.normative + self.intent
        return {
            DeltaComponent.PHYSICAL: self.physical / total,
            DeltaComponent.DIGITAL: self.digital / total,
            DeltaComponent.NORMATIVE: self.normative / total,
            DeltaComponent.INTENT: self.intent / total,
        }


@dataclass(frozen=True, slots=True)
class Scored:
    """A constraint with its truth values and the facts that decided ``sat_r``."""

    constraint: Constraint
    facts: tuple[Fact, ...] = ()

    @property
    def violated(self) -> bool:
        """``sat_h = 1 ∧ sat_r = 0``."""
        c = self.constraint
        return c.sat_h is TriState.TRUE and c.sat_r is TriState.FALSE


def wsm_exists(constraints: Iterable[Constraint]) -> bool:
    """``∃φ: sat_h(φ) = 1 ∧ sat_r(φ) = 0``."""
    return any(c.sat_h is TriState.TRUE and c.sat_r is TriState.FALSE for c in constraints)


def mismatch_types(constraints: Iterable[Constraint], taxonomy: Taxonomy) -> set[MismatchType]:
    """Each type exists iff a constraint of its family is violated."""
    return {
        taxonomy.type_of(c.family)
        for c in constraints
        if c.sat_h is TriState.TRUE and c.sat_r is TriState.FALSE
    }


_DIGITAL = frozenset({Channel.IOT})


def component_of(constraint: Constraint) -> DeltaComponent:
    """Which Δ component a constraint's mismatch counts towards (see the module docstring).

    It depends on the constraint alone, never on which facts happened to decide it, so that a
    constraint moving from unknown to violated can only raise Δ.
    """
    if constraint.family is Family.R:
        return DeltaComponent.NORMATIVE
    if constraint.family is Family.M or isinstance(constraint.predicate, Exists | NoConflict):
        return DeltaComponent.INTENT
    channels = set(constraint.channels)
    if channels and channels <= _DIGITAL | {Channel.KNOWLEDGE} and channels & _DIGITAL:
        return DeltaComponent.DIGITAL
    return DeltaComponent.PHYSICAL


def mismatch_weight(scored: Scored, rho: float) -> float:
    """``w(φ)``: 0 satisfied (or not assumed), ρ unknown, ρ + (1 − ρ)·c violated."""
    c = scored.constraint
    if c.sat_h is not TriState.TRUE or c.sat_r is TriState.TRUE:
        return 0.0
    if c.sat_r is TriState.UNKNOWN:
        return rho
    confidence = min((f.confidence for f in scored.facts), default=1.0)
    return rho + (1.0 - rho) * confidence


def delta(
    scored: Iterable[Scored],
    weights: DeltaWeights,
    *,
    rho: float,
    tau: float,
    admissible: bool,
) -> DeltaScore:
    """Δ with its components, the threshold used and whether it triggers."""
    keep: dict[DeltaComponent, float] = dict.fromkeys(DeltaComponent, 1.0)
    for item in scored:
        w = mismatch_weight(item, rho)
        if w > 0.0:
            keep[component_of(item.constraint)] *= 1.0 - w
    parts = {k: 1.0 - v for k, v in keep.items()}
    lam = weights.normalised()
    total = min(1.0, sum(lam[k] * parts[k] for k in DeltaComponent))  # no float drift above 1
    return DeltaScore(
        physical=parts[DeltaComponent.PHYSICAL],
        digital=parts[DeltaComponent.DIGITAL],
        normative=parts[DeltaComponent.NORMATIVE],
        intent=parts[DeltaComponent.INTENT],
        weights=lam,
        total=total,
        tau=tau,
        admissible=admissible,
        triggered=triggered(total, tau, admissible),
    )


def admissible(constraints: Iterable[Constraint]) -> bool:
    """``A = 1`` iff every critical constraint is verified to hold and no norm or high-severity
    constraint is verified to fail."""
    for c in constraints:
        if c.critical and c.sat_r is not TriState.TRUE:
            return False
        if c.sat_r is TriState.FALSE and (c.family is Family.R or c.severity is Severity.HIGH):
            return False
    return True


def threshold(
    base: float,
    *,
    risk: float = 0.0,
    trust: float = 1.0,
    uncertainty: float = 0.0,
    gains: Mapping[str, float] | None = None,
) -> float:
    """The adaptive threshold τ; never above ``base``."""
    g = {"risk": 0.5, "trust": 0.5, "uncertainty": 0.5, **(gains or {})}
    return (
        base
        * (1.0 - _clamp(g["risk"]) * _clamp(risk))
        * (1.0 - _clamp(g["trust"]) * (1.0 - _clamp(trust)))
        * (1.0 - _clamp(g["uncertainty"]) * _clamp(uncertainty))
    )


def _clamp(x: float) -> float:
    return min(1.0, max(0.0, x))


def triggered(total: float, tau: float, is_admissible: bool) -> bool:
    """``Δ > τ ∨ A = 0``."""
    return total > tau or not is_admissible


def severity_of(violations: Iterable[Constraint]) -> Severity:
    """The worst severity among violated constraints (NONE when there are none)."""
    return max((c.severity for c in violations), default=Severity.NONE)
