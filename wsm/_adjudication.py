"""Evidence-dominant filtering and precedence adjudication.

The reasoner proposes; the evidence decides. A violation counts only when the facts that falsify it
are present in ``W_r`` with enough confidence. Surviving types are ranked by layered priorities:
``safety ≻ norms/ethics ≻ multi-user coordination ≻ efficiency``: a physically unsafe violation
(high severity in a physical, logical or temporal family) outranks everything; otherwise a norm
mismatch overrides the others, then multi-user conflicts, then infeasibility, then sequencing.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from ._constraints import sat_h, sat_r
from ._discrepancy import Scored
from ._enums import Family, MismatchType, Severity, TriState
from ._knowledge import Knowledge, KnowledgeView
from ._model import Constraint, HumanState, ViolatedConstraint
from ._world import WorldState, WorldView
from .taxonomy import Taxonomy

__all__ = ["adjudicate", "backed_violations", "precedence", "score_constraints"]

_PHYSICAL = frozenset({Family.P, Family.L, Family.T})
_FAMILY_ORDER = {Family.R: 0, Family.M: 1, Family.L: 2, Family.P: 3, Family.T: 4}


def score_constraints(
    constraints: Iterable[Constraint],
    human: HumanState,
    world: WorldView,
    knowledge: Knowledge | None,
    *,
    min_confidence: float = 0.5,
) -> list[Scored]:
    """Evaluate ``sat_h`` and ``sat_r`` for each constraint.

    An outcome resting on any fact below ``min_confidence`` is recorded as unknown, so weak
    evidence can decide neither way; a falsification with nothing to cite is unknown too.
    """
    # Within one check the reasoner's revision and the core score the same constraints against
    # the same state: evaluation is pure, so the second pass reuses the first while nothing has
    # changed (entries hold the objects they were computed for, so ids cannot be recycled).
    memo = world._evaluations if isinstance(world, WorldState) else None
    version = world._version() if isinstance(world, WorldState) else ()
    # the state does not change during the call: each fact is worked out once for all of them
    view = KnowledgeView(world, knowledge, memo=True) if knowledge is not None else world
    out = []
    for c in constraints:
        if memo is not None:
            hit = memo.get(id(c))
            if (
                hit is not None
                and hit[0] is c
                and hit[1] is human
                and hit[2] is knowledge
                and hit[3] == min_confidence
                and hit[4] == version
            ):
                out.append(hit[5])
                continue
        outcome = sat_r(c, view, knowledge)
        value = outcome.value
        if value is not TriState.UNKNOWN and outcome.facts:
            if min(f.confidence for f in outcome.facts) < min_confidence:
                value = TriState.UNKNOWN
        elif value is TriState.FALSE:
            value = TriState.UNKNOWN
        scored = c.model_copy(update={"sat_h": sat_h(c, human, world), "sat_r": value})
        result = Scored(scored, outcome.facts)
        if memo is not None and len(memo) < 10_000:
            memo[id(c)] = (c, human, knowledge, min_confidence, version, result)
        out.append(result)
    return out


def backed_violations(scored: Iterable[Scored], taxonomy: Taxonomy) -> list[ViolatedConstraint]:
    """Violated constraints (``sat_h = 1 ∧ sat_r = 0``) with the evidence that falsifies them."""
    return [
        ViolatedConstraint(
            constraint=s.constraint, type=taxonomy.type_of(s.constraint.family), evidence=s.facts
        )
        for s in scored
        if s.violated and s.facts
    ]


def precedence(violation: ViolatedConstraint, taxonomy: Taxonomy) -> tuple[int, int, int, str, str]:
    """Sort key: safety tier first, then the type's tier, severity, family, id and text. Ties
    (a reasoner may repeat an id) are broken by the whole constraint in :func:`adjudicate`, so
    the order never depends on the input order."""
    c = violation.constraint
    unsafe = c.severity is Severity.HIGH and c.family in _PHYSICAL
    tier = 0 if unsafe else taxonomy.of(violation.type).tier
    return (tier, -c.severity.rank, _FAMILY_ORDER[c.family], c.id, c.text)


def adjudicate(
    violations: Sequence[ViolatedConstraint], taxonomy: Taxonomy
) -> tuple[list[ViolatedConstraint], list[MismatchType]]:
    """Violations in precedence order and the distinct types they support (primary first)."""
    keys = [precedence(v, taxonomy) for v in violations]
    if len(set(keys)) < len(keys):
        # only ties need the (costly) full content; sorting by it first keeps the order stable
        by_content = sorted(
            range(len(violations)), key=lambda i: violations[i].constraint.model_dump_json()
        )
        violations = [violations[i] for i in by_content]
        keys = [keys[i] for i in by_content]
    order = sorted(range(len(violations)), key=keys.__getitem__)
    ranked = [violations[i] for i in order]
    types = list(dict.fromkeys(v.type for v in ranked))
    return ranked, types
