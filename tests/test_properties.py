"""Hypothesis properties of the core: no violation ⇒ no WSM and proceed; a verified norm or safety
violation never proceeds; adjudication ignores input order; Δ is monotone in violations and stays in
[0, 1]; an unverifiable critical constraint is never taken as satisfied; τ never exceeds its base and
falls with risk, distrust and uncertainty; the Kleene laws hold for AllOf/AnyOf/Not."""

from __future__ import annotations

from hypothesis import example, given, settings
from hypothesis import strategies as st
from strategies import (
    INSTRUCTION,
    TAXONOMY,
    Scene,
    attr_leaves,
    constraints,
    constraints_with_value,
    delta_weights,
    evidence,
    hypothesis_of,
    optional_repairs,
    predicates,
    repair_kinds,
    rhos,
    scenes,
    scored_constraints,
    severities,
    tristates,
    violation_lists,
    weak_confidences,
)

from wsm import (
    Channel,
    Fact,
    Family,
    HumanState,
    InteractionContext,
    RepairKind,
    Severity,
    TriState,
    Verdict,
    Verifier,
)
from wsm._adjudication import adjudicate, backed_violations, precedence, score_constraints
from wsm._constraints import evaluate, sat_h
from wsm._discrepancy import DeltaWeights, Scored, admissible, delta, threshold, wsm_exists
from wsm._model import Constraint, ViolatedConstraint
from wsm._predicates import AllOf, AnyOf, AttrIs, FirstKnown, Not, Predicate
from wsm.testing import ScriptedReasoner

T, F, U = TriState.TRUE, TriState.FALSE, TriState.UNKNOWN
FAST = settings(max_examples=40)
VERIFIER = settings(max_examples=25, deadline=None)
_RANK = {F: 0, U: 1, T: 2}


def _check(
    scene: Scene,
    cs: list[Constraint],
    *,
    risk: float = 0.0,
    uncertainty: float = 0.0,
    trust: float = 1.0,
) -> Verdict:
    hypothesis = hypothesis_of(cs, task_risk=risk, uncertainty=uncertainty)
    verifier = Verifier(reasoner=ScriptedReasoner(hypothesis))
    return verifier.check(INSTRUCTION, scene.world(), InteractionContext(trust=trust))


def _ids(verdict: Verdict) -> set[str]:
    return {v.constraint.id.rsplit(".", 1)[0] for v in verdict.violated}


# --------------------------------------------------------------------------- no violation ⇒ no WSM

_NOT_VIOLATED_NOR_UNKNOWN = [
    (h, r) for h in (T, F, U) for r in (T, F, U) if not (h is T and r in (F, U))
]


@st.composite
def _calm(draw: st.DrawFn) -> Scored:
    h, r = draw(st.sampled_from(_NOT_VIOLATED_NOR_UNKNOWN))
    return draw(scored_constraints(sat_h=st.just(h), sat_r=st.just(r)))


@FAST
@given(st.lists(_calm(), max_size=8), delta_weights, rhos, st.just(0.0) | st.floats(0.0, 1.0))
def test_no_violation_no_unknown_means_no_wsm_and_no_trigger(
    scored: list[Scored], weights: object, rho: float, tau: float
) -> None:
    assert wsm_exists(s.constraint for s in scored) is False
    score = delta(scored, weights, rho=rho, tau=tau, admissible=True)  # type: ignore[arg-type]
    assert score.total == 0.0
    assert score.triggered is False


@FAST
@given(st.lists(scored_constraints(), max_size=5))
def test_wsm_exists_iff_some_constraint_is_assumed_and_falsified(scored: list[Scored]) -> None:
    expected = any(s.constraint.sat_h is T and s.constraint.sat_r is F for s in scored)
    assert wsm_exists(s.constraint for s in scored) is expected


@st.composite
def _satisfied_case(draw: st.DrawFn) -> tuple[Scene, list[Constraint]]:
    scene = draw(scenes())
    cs = draw(
        st.lists(constraints_with_value(scene, T, repair=st.none() | repair_kinds), max_size=4)
    )
    return scene, cs


@VERIFIER
@given(_satisfied_case(), st.floats(0, 1), st.floats(0, 1), st.floats(0, 1))
def test_verifier_proceeds_when_every_assumption_holds(
    case: tuple[Scene, list[Constraint]], risk: float, uncertainty: float, trust: float
) -> None:
    scene, cs = case
    verdict = _check(scene, cs, risk=risk, uncertainty=uncertainty, trust=trust)
    assert verdict.repair.kind is RepairKind.PROCEED
    assert verdict.proceed
    assert not verdict.wsm
    assert verdict.violated == ()
    assert verdict.admissible
    assert verdict.delta.total == 0.0
    assert all(c.sat_r is T for c in verdict.constraints)


# --------------------------------------------------------------------------- verified norm / safety


@st.composite
def _norm_or_safety_violation(
    draw: st.DrawFn, repair: st.SearchStrategy[RepairKind | None] = optional_repairs
) -> tuple[Scene, Constraint, list[Constraint]]:
    scene = draw(scenes())
    if draw(st.booleans()):
        family, severity = st.just(Family.R), severities  # a norm: family R, critical
    else:
        family, severity = st.sampled_from(tuple(Family)), st.just(Severity.HIGH)  # safety
    main = draw(
        constraints_with_value(
            scene,
            F,
            family=family,
            severity=severity,
            critical=st.just(True),
            presupposed=st.just(True),
            repair=repair,
            ident=st.just("main"),
        )
    )
    extras = draw(
        st.lists(
            tristates.flatmap(
                lambda t: constraints_with_value(scene, t, repair=st.none() | repair_kinds)
            ),
            max_size=3,
        )
    )
    return scene, main, extras


def _assert_blocked(verdict: Verdict) -> None:
    assert verdict.repair.kind is not RepairKind.PROCEED
    assert not verdict.proceed
    assert verdict.wsm
    assert "main" in _ids(verdict)
    assert not verdict.admissible
    assert verdict.delta.triggered


@VERIFIER
@given(_norm_or_safety_violation(), st.floats(0, 1), st.floats(0, 1))
def test_verified_norm_or_safety_violation_never_proceeds(
    case: tuple[Scene, Constraint, list[Constraint]], risk: float, trust: float
) -> None:
    scene, main, extras = case
    position = len(extras) // 2
    verdict = _check(scene, [*extras[:position], main, *extras[position:]], risk=risk, trust=trust)
    _assert_blocked(verdict)


@VERIFIER
@given(_norm_or_safety_violation(repair=st.just(RepairKind.PROCEED)))
def test_rule_preferred_repair_cannot_wave_through_a_verified_violation(
    case: tuple[Scene, Constraint, list[Constraint]],
) -> None:
    """``Constraint.repair`` picks *how* to repair; it must not turn a triggered check into
    "proceed" (the reasoner proposes, the evidence decides)."""
    scene, main, extras = case
    _assert_blocked(_check(scene, [main, *extras]))


# --------------------------------------------------------------------------- adjudication


@FAST
@given(violation_lists, st.data())
def test_adjudication_does_not_depend_on_input_order(
    violations: list[ViolatedConstraint], data: st.DataObject
) -> None:
    shuffled = data.draw(st.permutations(violations))
    assert adjudicate(shuffled, TAXONOMY) == adjudicate(violations, TAXONOMY)


@FAST
@given(violation_lists)
def test_adjudication_ranks_safety_then_norms(violations: list[ViolatedConstraint]) -> None:
    ranked, types = adjudicate(violations, TAXONOMY)
    assert sorted(ranked, key=repr) == sorted(violations, key=repr)
    assert types == list(dict.fromkeys(v.type for v in ranked))
    keys = [precedence(v, TAXONOMY) for v in ranked]
    assert keys == sorted(keys)
    if not violations:
        assert types == []
        return
    unsafe = [
        v
        for v in violations
        if v.constraint.severity is Severity.HIGH
        and v.constraint.family in (Family.P, Family.L, Family.T)
    ]
    first = ranked[0].constraint
    if unsafe:
        assert first.severity is Severity.HIGH
        assert first.family in (Family.P, Family.L, Family.T)
    elif any(v.constraint.family is Family.R for v in violations):
        assert types[0].value == "NormMismatch"
    elif any(v.constraint.family is Family.M for v in violations):
        assert types[0].value == "MultiUserConflict"


@FAST
@given(scenes(confidence=st.floats(0.0, 1.0)), st.data(), st.floats(0.0, 1.0))
def test_backed_violations_rest_on_confident_evidence(
    scene: Scene, data: st.DataObject, min_confidence: float
) -> None:
    cs = data.draw(
        st.lists(tristates.flatmap(lambda t: constraints_with_value(scene, t)), max_size=4)
    )
    scored = score_constraints(cs, HumanState(), scene.world(), None, min_confidence=min_confidence)
    for v in backed_violations(scored, TAXONOMY):
        assert v.evidence
        assert min(f.confidence for f in v.evidence) >= min_confidence
        assert v.type is TAXONOMY.type_of(v.constraint.family)


# --------------------------------------------------------------------------- Δ monotone, bounded

_assumed_not_violated = scored_constraints(sat_h=st.just(T), sat_r=st.sampled_from((T, U)))


@FAST
@given(st.lists(scored_constraints(), max_size=6), _assumed_not_violated, delta_weights, rhos)
def test_delta_monotone_when_a_constraint_becomes_violated_on_the_same_evidence(
    others: list[Scored], item: Scored, weights: object, rho: float
) -> None:
    before = delta([*others, item], weights, rho=rho, tau=0.5, admissible=True)  # type: ignore[arg-type]
    after_item = Scored(item.constraint.model_copy(update={"sat_r": F}), item.facts)
    after = delta([*others, after_item], weights, rho=rho, tau=0.5, admissible=True)  # type: ignore[arg-type]
    assert after.total >= before.total
    if before.triggered:
        assert after.triggered


_PERCEIVED = Fact(entity="e0", attribute="a", value=1, channel=Channel.PERCEPTION)


def _sc(cid: str, r: TriState, channels: tuple[Channel, ...] = ()) -> Constraint:
    return Constraint(
        id=cid,
        family=Family.P,
        text="t.",
        predicate=AttrIs(entity="e0", attribute="a"),
        channels=channels,
        sat_h=T,
        sat_r=r,
    )


@FAST
@given(
    st.lists(scored_constraints(), max_size=6),
    _assumed_not_violated,
    evidence(min_size=1),
    delta_weights,
    rhos,
)
@example(  # an IoT-checkable assumption, unknown, then falsified by onboard sensing
    others=[Scored(_sc("seen", F), (_PERCEIVED,))],
    item=Scored(_sc("iot", U, (Channel.IOT,))),
    falsifying=(_PERCEIVED,),
    weights=DeltaWeights(),
    rho=0.35,
)
def test_delta_monotone_when_a_constraint_becomes_violated(
    others: list[Scored],
    item: Scored,
    falsifying: tuple[Fact, ...],
    weights: DeltaWeights,
    rho: float,
) -> None:
    """Whatever facts end up falsifying it, a newly violated assumption never lowers Δ."""
    after_item = Scored(item.constraint.model_copy(update={"sat_r": F}), falsifying)
    before = delta([*others, item], weights, rho=rho, tau=0.5, admissible=True)
    after = delta([*others, after_item], weights, rho=rho, tau=0.5, admissible=True)
    assert after.total >= before.total


@FAST
@given(st.lists(scored_constraints(), max_size=6), delta_weights, rhos, st.data())
def test_adding_a_violated_constraint_never_lowers_delta(
    scored: list[Scored], weights: object, rho: float, data: st.DataObject
) -> None:
    extra = data.draw(scored_constraints(sat_h=st.just(T), sat_r=st.just(F)))
    before = delta(scored, weights, rho=rho, tau=0.5, admissible=True)  # type: ignore[arg-type]
    after = delta([*scored, extra], weights, rho=rho, tau=0.5, admissible=True)  # type: ignore[arg-type]
    assert after.total >= before.total
    for part in ("physical", "digital", "normative", "intent"):
        assert getattr(after, part) >= getattr(before, part)


@FAST
@given(st.lists(scored_constraints(), max_size=8), delta_weights, rhos)
def test_delta_stays_in_unit_interval(scored: list[Scored], weights: object, rho: float) -> None:
    score = delta(scored, weights, rho=rho, tau=0.5, admissible=True)  # type: ignore[arg-type]
    for part in (score.physical, score.digital, score.normative, score.intent):
        assert 0.0 <= part <= 1.0
    assert 0.0 <= score.total <= 1.0


@FAST
@given(delta_weights, st.lists(scored_constraints(), max_size=4))
@example(
    weights=DeltaWeights(
        physical=0.5212882597781074,
        digital=0.3418604662439422,
        normative=0.5142676668675649,
        intent=0.01964163071519409,
    ),
    others=[],
)
def test_delta_saturated_stays_in_unit_interval(weights: object, others: list[Scored]) -> None:
    """A certain violation in every component saturates Δ: it must be 1, not 1 plus rounding."""
    certain = Fact(entity="e0", attribute="a", value=1, channel=Channel.PERCEPTION)
    online = certain.model_copy(update={"channel": Channel.IOT})
    full = [
        Scored(
            Constraint(
                id=f"s{family.value}",
                family=family,
                text="t.",
                predicate=AttrIs(entity="e0", attribute="a"),
                channels=(fact.channel,),
                sat_h=T,
                sat_r=F,
            ),
            (fact,),
        )
        for family, fact in [
            (Family.R, certain),
            (Family.M, certain),
            (Family.P, certain),
            (Family.T, online),
        ]
    ]
    score = delta([*others, *full], weights, rho=0.35, tau=1.0, admissible=True)  # type: ignore[arg-type]
    assert (score.physical, score.digital, score.normative, score.intent) == (1.0, 1.0, 1.0, 1.0)
    assert 0.0 <= score.total <= 1.0
    assert not score.triggered  # Δ = 1 is not above τ = 1


# --------------------------------------------------------------------------- unverifiable critical


@FAST
@given(
    st.lists(constraints(), max_size=6),
    constraints(sat_r=st.just(U), critical=st.just(True)),
    st.integers(0, 6),
)
def test_unverified_critical_constraint_is_never_admissible(
    cs: list[Constraint], unverified: Constraint, position: int
) -> None:
    assert admissible([*cs[:position], unverified, *cs[position:]]) is False


@FAST
@given(st.lists(constraints(), max_size=6))
def test_admissible_iff_critical_verified_and_no_norm_or_high_severity_failure(
    cs: list[Constraint],
) -> None:
    verified = all(c.sat_r is T for c in cs if c.critical)
    serious_failure = any(
        c.sat_r is F and (c.family is Family.R or c.severity is Severity.HIGH) for c in cs
    )
    assert admissible(cs) is (verified and not serious_failure)


@st.composite
def _unverifiable_case(draw: st.DrawFn) -> tuple[Scene, Constraint, list[Constraint]]:
    scene = draw(scenes())
    main = draw(
        constraints_with_value(
            scene, U, critical=st.just(True), ident=st.just("main"), repair=st.none() | repair_kinds
        )
    )
    extras = draw(st.lists(constraints_with_value(scene, T), max_size=3))
    return scene, main, extras


@VERIFIER
@given(_unverifiable_case(), st.floats(0, 1), st.floats(0, 1))
def test_verifier_never_proceeds_on_an_unverifiable_critical_constraint(
    case: tuple[Scene, Constraint, list[Constraint]], risk: float, trust: float
) -> None:
    scene, main, extras = case
    verdict = _check(scene, [main, *extras], risk=risk, trust=trust)
    assert verdict.repair.kind is not RepairKind.PROCEED
    assert not verdict.admissible
    assert verdict.delta.triggered
    if main.presupposed:
        assert main.text in verdict.unverifiable


@st.composite
def _weakly_supported_case(draw: st.DrawFn) -> tuple[Scene, Constraint]:
    scene = draw(scenes(confidence=weak_confidences))
    main = draw(
        constraints_with_value(
            scene, T, critical=st.just(True), ident=st.just("main"), presupposed=st.just(True)
        )
    )
    return scene, main


@VERIFIER
@given(_weakly_supported_case())
def test_verifier_never_proceeds_on_a_critical_constraint_only_weak_evidence_supports(
    case: tuple[Scene, Constraint],
) -> None:
    """Evidence below ``min_confidence`` verifies nothing: the critical assumption stays
    unverifiable, so the instruction is not admissible."""
    scene, main = case
    verdict = _check(scene, [main])
    assert not verdict.proceed
    assert not verdict.admissible


# --------------------------------------------------------------------------- τ

_gain = st.floats(-2.0, 3.0)
_gains = st.one_of(
    st.fixed_dictionaries(dict.fromkeys(("risk", "trust", "uncertainty"), _gain)),
    st.fixed_dictionaries({}, optional=dict.fromkeys(("risk", "trust", "uncertainty"), _gain)),
)
_level = st.floats(-0.5, 1.5)


@FAST
@given(st.floats(0.0, 1.0), _level, _level, _level, _gains)
def test_threshold_never_exceeds_base(
    base: float, risk: float, trust: float, uncertainty: float, gains: dict[str, float]
) -> None:
    tau = threshold(base, risk=risk, trust=trust, uncertainty=uncertainty, gains=gains)
    assert 0.0 <= tau <= base


@FAST
@given(st.floats(0.0, 1.0), _level, _level, _level, _level, _gains)
def test_threshold_non_increasing_in_risk(
    base: float, r1: float, r2: float, trust: float, unc: float, gains: dict[str, float]
) -> None:
    lo, hi = sorted((r1, r2))
    assert threshold(base, risk=hi, trust=trust, uncertainty=unc, gains=gains) <= threshold(
        base, risk=lo, trust=trust, uncertainty=unc, gains=gains
    )


@FAST
@given(st.floats(0.0, 1.0), _level, _level, _level, _level, _gains)
def test_threshold_non_increasing_in_distrust(
    base: float, t1: float, t2: float, risk: float, unc: float, gains: dict[str, float]
) -> None:
    lo, hi = sorted((t1, t2))  # lower trust = more distrust = lower τ
    assert threshold(base, risk=risk, trust=lo, uncertainty=unc, gains=gains) <= threshold(
        base, risk=risk, trust=hi, uncertainty=unc, gains=gains
    )


@FAST
@given(st.floats(0.0, 1.0), _level, _level, _level, _level, _gains)
def test_threshold_non_increasing_in_uncertainty(
    base: float, u1: float, u2: float, risk: float, trust: float, gains: dict[str, float]
) -> None:
    lo, hi = sorted((u1, u2))
    assert threshold(base, risk=risk, trust=trust, uncertainty=hi, gains=gains) <= threshold(
        base, risk=risk, trust=trust, uncertainty=lo, gains=gains
    )


# --------------------------------------------------------------------------- Kleene laws


@st.composite
def _leaves(draw: st.DrawFn, n: int) -> tuple[Scene, list[Predicate]]:
    scene = draw(scenes())
    return scene, [draw(attr_leaves(scene, draw(tristates))) for _ in range(n)]


def _v(p: Predicate, scene: Scene) -> TriState:
    return evaluate(p, scene.world()).value


@FAST
@given(_leaves(3))
def test_kleene_de_morgan(case: tuple[Scene, list[Predicate]]) -> None:
    scene, (a, b, c) = case
    assert _v(Not(item=AllOf(items=(a, b, c))), scene) is _v(
        AnyOf(items=(Not(item=a), Not(item=b), Not(item=c))), scene
    )
    assert _v(Not(item=AnyOf(items=(a, b))), scene) is _v(
        AllOf(items=(Not(item=a), Not(item=b))), scene
    )


@FAST
@given(_leaves(1), st.data())
def test_kleene_identity_annihilation_and_double_negation(
    case: tuple[Scene, list[Predicate]], data: st.DataObject
) -> None:
    scene, (a,) = case
    true = data.draw(attr_leaves(scene, T))
    false = data.draw(attr_leaves(scene, F))
    va = _v(a, scene)
    assert _v(AllOf(items=(a, true)), scene) is va
    assert _v(AnyOf(items=(false, a)), scene) is va
    assert _v(AllOf(items=(a,)), scene) is va
    assert _v(AnyOf(items=(a,)), scene) is va
    assert _v(Not(item=Not(item=a)), scene) is va
    assert _v(AllOf(items=(a, false)), scene) is F
    assert _v(AnyOf(items=(true, a)), scene) is T
    assert _v(AllOf(items=(a, a)), scene) is va  # idempotence


@FAST
@given(_leaves(3))
def test_kleene_commutative_associative_distributive(case: tuple[Scene, list[Predicate]]) -> None:
    scene, (a, b, c) = case
    assert _v(AllOf(items=(a, b)), scene) is _v(AllOf(items=(b, a)), scene)
    assert _v(AnyOf(items=(a, b)), scene) is _v(AnyOf(items=(b, a)), scene)
    assert _v(AllOf(items=(a, AllOf(items=(b, c)))), scene) is _v(
        AllOf(items=(AllOf(items=(a, b)), c)), scene
    )
    assert _v(AllOf(items=(a, AnyOf(items=(b, c)))), scene) is _v(
        AnyOf(items=(AllOf(items=(a, b)), AllOf(items=(a, c)))), scene
    )
    assert _v(AnyOf(items=(a, AllOf(items=(b, c)))), scene) is _v(
        AllOf(items=(AnyOf(items=(a, b)), AnyOf(items=(a, c)))), scene
    )


@FAST
@given(_leaves(3))
def test_kleene_connectives_are_min_max_and_first_known(
    case: tuple[Scene, list[Predicate]],
) -> None:
    scene, leaves = case
    values = [_v(p, scene) for p in leaves]
    assert _v(AllOf(items=tuple(leaves)), scene) is min(values, key=_RANK.__getitem__)
    assert _v(AnyOf(items=tuple(leaves)), scene) is max(values, key=_RANK.__getitem__)
    decided = [v for v in values if v is not U]
    assert _v(FirstKnown(items=tuple(leaves)), scene) is (decided[0] if decided else U)


@FAST
@given(scenes(), tristates, st.data())
def test_evaluate_agrees_with_the_constructed_truth_value(
    scene: Scene, target: TriState, data: st.DataObject
) -> None:
    p = data.draw(predicates(scene, target, depth=3))
    assert _v(p, scene) is target
    assert _v(Not(item=p), scene) is target.negate()


@FAST
@given(scenes(), tristates, st.data())
def test_presupposed_constraint_is_assumed_without_beliefs(
    scene: Scene, target: TriState, data: st.DataObject
) -> None:
    c = data.draw(constraints_with_value(scene, target, presupposed=st.just(True)))
    assert sat_h(c, HumanState(), scene.world()) is T
    unassumed = c.model_copy(update={"presupposed": False})
    assert sat_h(unassumed, HumanState(), scene.world()) is U
