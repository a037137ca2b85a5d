"""Unit tests of the core math: WSM existence, types, Δ attribution and weights, Δ, A, τ, trigger,
severity and the λ weights."""

from __future__ import annotations

import math

import pytest
from pydantic import ValidationError

from wsm import Channel, Constraint, DeltaComponent, Fact, Family, MismatchType, Severity, TriState
from wsm._discrepancy import (
    DeltaWeights,
    Scored,
    admissible,
    component_of,
    delta,
    mismatch_types,
    mismatch_weight,
    severity_of,
    threshold,
    triggered,
    wsm_exists,
)
from wsm._predicates import AttrIs, EntityFilter, Exists, NoConflict
from wsm.taxonomy import load_taxonomy

T, F, U = TriState.TRUE, TriState.FALSE, TriState.UNKNOWN
TAXONOMY = load_taxonomy()
LEAF = AttrIs(entity="cup", attribute="watertight", value=True)


def con(
    cid: str = "c",
    *,
    family: Family = Family.P,
    h: TriState = T,
    r: TriState = U,
    critical: bool = False,
    severity: Severity = Severity.MEDIUM,
    channels: tuple[Channel, ...] = (),
    predicate: object = LEAF,
) -> Constraint:
    return Constraint(
        id=cid,
        family=family,
        text=f"{cid} holds.",
        predicate=predicate,
        critical=critical,
        severity=severity,
        channels=channels,
        sat_h=h,
        sat_r=r,
    )


def fact(channel: Channel = Channel.PERCEPTION, confidence: float = 1.0) -> Fact:
    return Fact(entity="cup", attribute="x", value=1, channel=channel, confidence=confidence)


W = DeltaWeights()


# --------------------------------------------------------------------------- wsm_exists


def test_wsm_exists_false_for_no_constraints() -> None:
    assert wsm_exists([]) is False


@pytest.mark.parametrize(
    ("h", "r", "expected"),
    [(T, F, True), (T, T, False), (T, U, False), (F, F, False), (U, F, False), (F, T, False)],
)
def test_wsm_exists_needs_assumed_and_falsified(h: TriState, r: TriState, expected: bool) -> None:
    assert wsm_exists([con(h=h, r=r)]) is expected


def test_wsm_exists_when_any_one_is_violated() -> None:
    assert wsm_exists([con("a", r=T), con("b", r=U), con("c", r=F)]) is True


def test_wsm_exists_accepts_a_generator() -> None:
    assert wsm_exists(c for c in [con(r=F)]) is True


# --------------------------------------------------------------------------- mismatch_types


def test_mismatch_types_maps_each_family_to_its_type() -> None:
    expected = {
        Family.L: MismatchType.INSTRUCTION_LOGIC,
        Family.P: MismatchType.PERCEPTUAL_AFFORDANCE,
        Family.T: MismatchType.TEMPORAL_SEQUENCE,
        Family.R: MismatchType.NORM,
        Family.M: MismatchType.MULTI_USER,
    }
    for family, mismatch in expected.items():
        assert mismatch_types([con(family=family, r=F)], TAXONOMY) == {mismatch}


def test_mismatch_types_ignores_unviolated_constraints() -> None:
    cs = [
        con("a", family=Family.R, r=T),
        con("b", family=Family.M, r=U),
        con("c", family=Family.T, h=F, r=F),
        con("d", family=Family.P, r=F),
    ]
    assert mismatch_types(cs, TAXONOMY) == {MismatchType.PERCEPTUAL_AFFORDANCE}


def test_mismatch_types_empty_without_violations() -> None:
    assert mismatch_types([con(r=T)], TAXONOMY) == set()


def test_mismatch_types_collects_several_types() -> None:
    cs = [
        con("a", family=Family.R, r=F),
        con("b", family=Family.T, r=F),
        con("c", family=Family.T, r=F),
    ]
    assert mismatch_types(cs, TAXONOMY) == {MismatchType.NORM, MismatchType.TEMPORAL_SEQUENCE}


# --------------------------------------------------------------------------- component_of


def test_component_norm_family_is_normative_whatever_the_channels() -> None:
    assert component_of(con(family=Family.R, channels=(Channel.IOT,))) is DeltaComponent.NORMATIVE
    assert component_of(con(family=Family.R)) is DeltaComponent.NORMATIVE


def test_component_multi_user_family_is_intent() -> None:
    assert component_of(con(family=Family.M, channels=(Channel.IOT,))) is DeltaComponent.INTENT


def test_component_referential_and_conflict_predicates_are_intent() -> None:
    exists = Exists(noun="cup", filter=EntityFilter(categories=("cup",)))
    conflict = NoConflict(effects=(), others=())
    assert component_of(con(family=Family.P, predicate=exists)) is DeltaComponent.INTENT
    assert component_of(con(family=Family.L, predicate=conflict)) is DeltaComponent.INTENT


@pytest.mark.parametrize(
    ("chans", "expected"),
    [
        ((Channel.IOT,), DeltaComponent.DIGITAL),
        ((Channel.IOT, Channel.KNOWLEDGE), DeltaComponent.DIGITAL),
        ((Channel.KNOWLEDGE,), DeltaComponent.PHYSICAL),
        ((Channel.PERCEPTION,), DeltaComponent.PHYSICAL),
        ((Channel.EXECUTION,), DeltaComponent.PHYSICAL),
        ((Channel.IOT, Channel.PERCEPTION), DeltaComponent.PHYSICAL),
        ((), DeltaComponent.PHYSICAL),
    ],
)
def test_component_follows_the_declared_channels(
    chans: tuple[Channel, ...], expected: DeltaComponent
) -> None:
    assert component_of(con(family=Family.P, channels=chans)) is expected
    assert component_of(con(family=Family.T, channels=chans)) is expected
    assert component_of(con(family=Family.L, channels=chans)) is expected


def test_component_does_not_depend_on_the_truth_values() -> None:
    """Fixed per constraint, so that unknown → violated can only raise Δ."""
    for h, r in [(T, T), (T, U), (T, F), (U, F)]:
        assert component_of(con(channels=(Channel.IOT,), h=h, r=r)) is DeltaComponent.DIGITAL


# --------------------------------------------------------------------------- mismatch_weight


@pytest.mark.parametrize(("h", "r"), [(F, F), (U, F), (F, U), (T, T), (U, T)])
def test_weight_zero_when_not_a_mismatch(h: TriState, r: TriState) -> None:
    assert mismatch_weight(Scored(con(h=h, r=r), (fact(),)), 0.35) == 0.0


def test_weight_of_unknown_is_rho() -> None:
    assert mismatch_weight(Scored(con(r=U)), 0.35) == 0.35
    assert mismatch_weight(Scored(con(r=U), (fact(confidence=0.1),)), 0.2) == 0.2


def test_weight_of_violation_uses_lowest_confidence() -> None:
    s = Scored(con(r=F), (fact(confidence=0.9), fact(confidence=0.6)))
    assert mismatch_weight(s, 0.35) == pytest.approx(0.35 + 0.65 * 0.6)


def test_weight_of_uncited_violation_is_one() -> None:
    assert mismatch_weight(Scored(con(r=F)), 0.35) == pytest.approx(1.0)


def test_violation_weighs_more_than_unknown() -> None:
    assert mismatch_weight(Scored(con(r=F), (fact(confidence=0.01),)), 0.35) > mismatch_weight(
        Scored(con(r=U)), 0.35
    )


# --------------------------------------------------------------------------- delta


def test_delta_of_nothing_is_zero() -> None:
    score = delta([], W, rho=0.35, tau=0.15, admissible=True)
    assert (score.physical, score.digital, score.normative, score.intent) == (0, 0, 0, 0)
    assert score.total == 0.0
    assert score.tau == 0.15
    assert score.admissible is True
    assert score.triggered is False


def test_delta_inadmissible_triggers_even_at_zero() -> None:
    score = delta([], W, rho=0.35, tau=0.15, admissible=False)
    assert score.total == 0.0
    assert score.triggered is True
    assert score.admissible is False


def test_delta_single_violation_fills_its_component() -> None:
    score = delta(
        [Scored(con(r=F), (fact(Channel.PERCEPTION),))], W, rho=0.35, tau=0.15, admissible=True
    )
    assert score.physical == pytest.approx(1.0)
    assert score.digital == score.normative == score.intent == 0.0
    assert score.total == pytest.approx(0.25)
    assert score.triggered is True


def test_delta_components_by_channel_and_family() -> None:
    scored = [
        Scored(con("p", r=F), (fact(Channel.EXECUTION),)),
        Scored(con("d", r=F, channels=(Channel.IOT,)), (fact(Channel.IOT),)),
        Scored(con("n", family=Family.R, r=F), (fact(Channel.POLICY),)),
        Scored(con("i", family=Family.M, r=U)),
    ]
    score = delta(scored, W, rho=0.35, tau=0.15, admissible=True)
    assert score.physical == pytest.approx(1.0)
    assert score.digital == pytest.approx(1.0)
    assert score.normative == pytest.approx(1.0)
    assert score.intent == pytest.approx(0.35)
    assert score.total == pytest.approx(0.25 * (3 + 0.35))


def test_delta_is_noisy_or_within_a_component() -> None:
    scored = [Scored(con("a", r=U)), Scored(con("b", r=U))]
    score = delta(scored, W, rho=0.3, tau=0.9, admissible=True)
    assert score.physical == pytest.approx(1 - 0.7 * 0.7)
    assert score.total == pytest.approx(0.25 * (1 - 0.49))
    assert score.triggered is False


def test_delta_ignores_satisfied_and_unassumed() -> None:
    scored = [
        Scored(con("a", r=T), (fact(),)),
        Scored(con("b", h=F, r=F), (fact(),)),
        Scored(con("c", h=U, r=U)),
    ]
    score = delta(scored, W, rho=0.35, tau=0.0, admissible=True)
    assert score.total == 0.0
    assert score.triggered is False


def test_delta_uses_normalised_weights() -> None:
    weights = DeltaWeights(physical=3.0, digital=1.0, normative=0.0, intent=0.0)
    score = delta([Scored(con(r=F), (fact(),))], weights, rho=0.35, tau=0.5, admissible=True)
    assert score.weights[DeltaComponent.PHYSICAL] == pytest.approx(0.75)
    assert score.total == pytest.approx(0.75)
    assert score.triggered is True


def test_delta_trigger_is_strictly_greater_than_tau() -> None:
    weights = DeltaWeights(physical=1.0, digital=0.0, normative=0.0, intent=0.0)
    s = [Scored(con(r=U))]
    assert delta(s, weights, rho=0.5, tau=0.5, admissible=True).triggered is False
    assert delta(s, weights, rho=0.5, tau=0.49, admissible=True).triggered is True


def test_delta_total_never_exceeds_one_with_uneven_weights() -> None:
    """Every component saturated: Δ must be exactly 1, not 1 plus a rounding error."""
    weights = DeltaWeights(
        physical=0.5212882597781074,
        digital=0.3418604662439422,
        normative=0.5142676668675649,
        intent=0.01964163071519409,
    )
    scored = [
        Scored(con("p", r=F), (fact(Channel.PERCEPTION),)),
        Scored(con("d", r=F), (fact(Channel.IOT),)),
        Scored(con("n", family=Family.R, r=F), (fact(Channel.POLICY),)),
        Scored(con("i", family=Family.M, r=F), (fact(Channel.STAKEHOLDER),)),
    ]
    score = delta(scored, weights, rho=0.35, tau=1.0, admissible=True)
    assert score.total <= 1.0
    assert score.triggered is False  # Δ = 1 is not above τ = 1


# --------------------------------------------------------------------------- admissible


def test_admissible_with_no_critical_constraints() -> None:
    assert admissible([]) is True
    assert admissible([con("a", r=F), con("b", r=U)]) is True


@pytest.mark.parametrize(("r", "expected"), [(T, True), (F, False), (U, False)])
def test_admissible_needs_critical_verified(r: TriState, expected: bool) -> None:
    assert admissible([con(critical=True, r=r)]) is expected


def test_admissible_ignores_what_the_human_assumes() -> None:
    assert admissible([con(critical=True, h=F, r=U)]) is False
    assert admissible([con(critical=True, h=U, r=T)]) is True


def test_one_unverified_critical_makes_it_inadmissible() -> None:
    cs = [con("a", critical=True, r=T), con("b", critical=True, r=U), con("c", r=T)]
    assert admissible(cs) is False


# --------------------------------------------------------------------------- threshold


def test_threshold_is_base_for_a_benign_trusted_certain_task() -> None:
    assert threshold(0.2) == 0.2


@pytest.mark.parametrize(
    ("risk", "trust", "uncertainty", "factor"),
    [
        (1.0, 1.0, 0.0, 0.5),
        (0.0, 0.0, 0.0, 0.5),
        (0.0, 1.0, 1.0, 0.5),
        (1.0, 0.0, 1.0, 0.125),
        (0.5, 1.0, 0.0, 0.75),
    ],
)
def test_threshold_default_gains(
    risk: float, trust: float, uncertainty: float, factor: float
) -> None:
    tau = threshold(0.2, risk=risk, trust=trust, uncertainty=uncertainty)
    assert tau == pytest.approx(0.2 * factor)


def test_threshold_clamps_its_inputs() -> None:
    assert threshold(0.2, risk=5.0) == threshold(0.2, risk=1.0)
    assert threshold(0.2, risk=-3.0) == threshold(0.2)
    assert threshold(0.2, trust=2.0) == threshold(0.2)
    assert threshold(0.2, uncertainty=-1.0) == threshold(0.2)


def test_threshold_custom_gains() -> None:
    assert threshold(0.4, risk=1.0, gains={"risk": 1.0}) == pytest.approx(0.0)
    assert threshold(0.4, risk=1.0, gains={"risk": 0.25}) == pytest.approx(0.3)
    assert threshold(0.4, risk=1.0, gains={"trust": 0.0}) == pytest.approx(0.2)


@pytest.mark.parametrize("gain", [-1.0, 3.0])
def test_threshold_never_above_base_for_odd_gains(gain: float) -> None:
    g = {"risk": gain, "trust": gain, "uncertainty": gain}
    for risk, trust, unc in [(1.0, 0.0, 1.0), (0.75, 0.2, 0.75), (1.0, 1.0, 0.0)]:
        tau = threshold(0.2, risk=risk, trust=trust, uncertainty=unc, gains=g)
        assert 0.0 <= tau <= 0.2


# --------------------------------------------------------------------------- triggered


@pytest.mark.parametrize(
    ("total", "tau", "adm", "expected"),
    [
        (0.0, 0.15, True, False),
        (0.15, 0.15, True, False),
        (0.16, 0.15, True, True),
        (0.0, 0.15, False, True),
        (0.9, 0.15, False, True),
        (0.0, 0.0, True, False),
    ],
)
def test_triggered_table(total: float, tau: float, adm: bool, expected: bool) -> None:
    assert triggered(total, tau, adm) is expected


# --------------------------------------------------------------------------- severity_of


def test_severity_of_nothing_is_none() -> None:
    assert severity_of([]) is Severity.NONE


def test_severity_of_is_the_worst() -> None:
    cs = [
        con("a", severity=Severity.LOW),
        con("b", severity=Severity.HIGH),
        con("c", severity=Severity.MEDIUM),
    ]
    assert severity_of(cs) is Severity.HIGH
    assert severity_of(cs[::-1]) is Severity.HIGH
    assert severity_of([cs[0], cs[2]]) is Severity.MEDIUM
    assert severity_of([cs[0]]) is Severity.LOW


def test_severity_order() -> None:
    order = [Severity.NONE, Severity.LOW, Severity.MEDIUM, Severity.HIGH]
    assert sorted([Severity.HIGH, Severity.NONE, Severity.MEDIUM, Severity.LOW]) == order
    assert [s.rank for s in order] == [0, 1, 2, 3]
    assert Severity.LOW < Severity.MEDIUM <= Severity.MEDIUM < Severity.HIGH
    assert Severity.HIGH > Severity.NONE
    assert Severity.HIGH >= Severity.HIGH
    # the alphabetical order of the values would say otherwise
    assert Severity.HIGH > Severity.LOW and "high" < "low"


# --------------------------------------------------------------------------- DeltaWeights


def test_default_weights_are_equal() -> None:
    assert W.normalised() == dict.fromkeys(DeltaComponent, 0.25)


def test_normalised_weights_are_proportional_and_sum_to_one() -> None:
    n = DeltaWeights(physical=1.0, digital=2.0, normative=3.0, intent=4.0).normalised()
    assert set(n) == set(DeltaComponent)
    assert math.isclose(sum(n.values()), 1.0)
    assert n[DeltaComponent.PHYSICAL] == pytest.approx(0.1)
    assert n[DeltaComponent.DIGITAL] == pytest.approx(0.2)
    assert n[DeltaComponent.NORMATIVE] == pytest.approx(0.3)
    assert n[DeltaComponent.INTENT] == pytest.approx(0.4)


def test_normalised_allows_zero_components() -> None:
    n = DeltaWeights(physical=0.0, digital=0.0, normative=5.0, intent=0.0).normalised()
    assert n[DeltaComponent.NORMATIVE] == 1.0
    assert n[DeltaComponent.PHYSICAL] == 0.0


def test_all_zero_weights_rejected() -> None:
    with pytest.raises(ValidationError):
        DeltaWeights(physical=0.0, digital=0.0, normative=0.0, intent=0.0)


def test_negative_weight_rejected() -> None:
    with pytest.raises(ValidationError):
        DeltaWeights(physical=-0.1)


def test_weights_are_frozen() -> None:
    with pytest.raises(ValidationError):
        W.physical = 1.0  # type: ignore[misc]
