"""Constraint evaluation: every predicate kind, Kleene connectives, closed-world and absent facts,
NoneMatch scope, Exists, NoConflict, sat_h, score_constraints and commonsense defaults."""

from __future__ import annotations

from typing import Any

import pytest

from wsm import (
    Belief,
    Channel,
    Constraint,
    Entity,
    Fact,
    Family,
    HumanState,
    Relation,
    TriState,
    WorldState,
    load_knowledge,
)
from wsm._adjudication import backed_violations, score_constraints
from wsm._constraints import evaluate, matching_entities, sat_h, sat_r
from wsm._knowledge import DEFAULT_CONFIDENCE, KnowledgeView
from wsm._predicates import (
    AllOf,
    AnyOf,
    AttrCompare,
    AttrIs,
    Effect,
    EntityFilter,
    Exists,
    FirstKnown,
    NoConflict,
    NoneMatch,
    Not,
    OtherRequest,
    RelationHolds,
)
from wsm.taxonomy import load_taxonomy

T, F, U = TriState.TRUE, TriState.FALSE, TriState.UNKNOWN
KNOWLEDGE = load_knowledge()


def f(entity: str, attribute: str, value: Any, **kw: Any) -> Fact:
    kw.setdefault("channel", Channel.PERCEPTION)
    return Fact(entity=entity, attribute=attribute, value=value, **kw)


def absent(entity: str, attribute: str, channel: Channel = Channel.POLICY) -> Fact:
    return Fact(entity=entity, attribute=attribute, value=None, channel=channel, absent=True)


def world(
    *facts: Fact, entities: tuple[Entity, ...] = (), rels: tuple[Relation, ...] = ()
) -> WorldState:
    return WorldState(entities, facts, rels)


def ev(p: Any, w: WorldState, k: Any = None) -> TriState:
    return evaluate(p, w, k).value


# --------------------------------------------------------------------------- AttrIs operators


@pytest.mark.parametrize(
    ("op", "actual", "expected", "result"),
    [
        ("eq", "on", "on", T),
        ("eq", " On ", "on", T),  # strings compare stripped and case-folded
        ("eq", "on", "off", F),
        ("ne", "on", "off", T),
        ("ne", "ON", "on", F),
        ("lt", 1, 2, T),
        ("lt", 2, 2, F),
        ("le", 2, 2, T),
        ("gt", 3.5, 2, T),
        ("ge", 1, 2, F),
        ("lt", "3", 4, T),  # numeric strings are numbers
        ("lt", "big", 4, U),  # a type mismatch is unknown, not false
        ("gt", True, 0, U),
        ("gt", 1, True, U),
        ("in", "on", ["off", "ON"], T),
        ("in", "on", ["off"], F),
        ("in", "on", 5, U),
        ("not_in", "on", ["off"], T),
        ("not_in", "on", ["on"], F),
        ("contains", ["a", "B"], "b", T),
        ("contains", ["a"], "b", F),
        ("contains", 5, "b", U),
        ("truthy", 1, None, T),
        ("truthy", "", None, F),
        ("falsy", 0, None, T),
        ("falsy", [1], None, F),
    ],
)
def test_attr_operators(op: str, actual: Any, expected: Any, result: TriState) -> None:
    w = world(f("x", "v", actual))
    assert ev(AttrIs(entity="x", attribute="v", op=op, value=expected), w) is result


def test_attr_unknown_without_a_fact_and_reports_what_is_missing() -> None:
    out = evaluate(AttrIs(entity="x", attribute="v", value=1), world())
    assert out.value is U
    assert out.missing == (("x", "v"),)
    assert out.facts == ()


def test_attr_cites_the_deciding_fact() -> None:
    fact = f("x", "v", 2)
    out = evaluate(AttrIs(entity="x", attribute="v", value=1), world(fact))
    assert out.value is F
    assert out.facts == (fact,)


def test_attr_uses_the_latest_fact() -> None:
    w = world(f("x", "v", "on", timestamp=1.0), f("x", "v", "off", timestamp=2.0))
    assert ev(AttrIs(entity="x", attribute="v", value="off"), w) is T


# --------------------------------------------------------------------------- closed world / absent


def test_absent_fact_is_unknown_for_open_world_conditions() -> None:
    w = world(absent("room", "sign"))
    out = evaluate(AttrIs(entity="room", attribute="sign", value=True), w)
    assert out.value is U
    assert out.missing == (("room", "sign"),)


def test_absent_fact_decides_closed_world_conditions() -> None:
    record = absent("door", "consent")
    w = world(record)
    out = evaluate(AttrIs(entity="door", attribute="consent", value=True, closed_world=True), w)
    assert out.value is F
    assert out.facts == (record,)
    neg = AttrIs(entity="door", attribute="consent", op="falsy", closed_world=True)
    assert ev(neg, w) is T


def test_closed_world_without_a_lookup_stays_unknown() -> None:
    """Never asked is not "asked, nothing on record"."""
    p = AttrIs(entity="door", attribute="consent", value=True, closed_world=True)
    assert ev(p, world()) is U


def test_closed_world_uses_a_positive_record() -> None:
    p = AttrIs(entity="door", attribute="consent", value=True, closed_world=True)
    assert ev(p, world(f("door", "consent", True, channel=Channel.POLICY))) is T


def test_later_absent_lookup_supersedes_older_record() -> None:
    w = world(f("door", "consent", True, timestamp=1.0), absent("door", "consent"))
    w.observe(
        Fact(
            entity="door",
            attribute="consent",
            value=None,
            channel=Channel.POLICY,
            absent=True,
            timestamp=5.0,
        )
    )
    assert ev(AttrIs(entity="door", attribute="consent", value=True, closed_world=True), w) is F
    assert ev(AttrIs(entity="door", attribute="consent", value=True), w) is U


# --------------------------------------------------------------------------- AttrCompare


def test_compare_relative_sizes() -> None:
    w = world(f("toy", "width", 10.0), f("cup", "opening", 8.0))
    fits = AttrCompare(left=("toy", "width"), op="lt", right=("cup", "opening"))
    out = evaluate(fits, w)
    assert out.value is F
    assert {x.entity for x in out.facts} == {"toy", "cup"}
    assert ev(fits.model_copy(update={"margin": 3.0}), w) is T
    assert ev(AttrCompare(left=("toy", "width"), op="ge", right=("cup", "opening")), w) is T
    assert (
        ev(AttrCompare(left=("toy", "width"), op="eq", right=("cup", "opening"), margin=2), w) is T
    )


def test_compare_unknown_when_a_side_is_missing() -> None:
    w = world(f("toy", "width", 10.0))
    out = evaluate(AttrCompare(left=("toy", "width"), op="lt", right=("cup", "opening")), w)
    assert out.value is U
    assert out.missing == (("cup", "opening"),)


def test_compare_unknown_for_absent_or_non_numeric_sides() -> None:
    p = AttrCompare(left=("toy", "width"), op="lt", right=("cup", "opening"))
    assert ev(p, world(f("toy", "width", 1.0), absent("cup", "opening"))) is U
    assert ev(p, world(f("toy", "width", 1.0), f("cup", "opening", "wide"))) is U
    assert ev(p, world(f("toy", "width", "tiny"), f("cup", "opening", 5.0))) is U


def test_compare_boolean_operands_are_a_type_mismatch_on_either_side() -> None:
    """A boolean is not a size: unknown whichever side it is on (not coerced to 1.0)."""
    left_bool = AttrCompare(left=("a", "v"), op="gt", right=("b", "v"))
    assert ev(left_bool, world(f("a", "v", True), f("b", "v", 0.5))) is U
    assert ev(left_bool, world(f("a", "v", 5.0), f("b", "v", True))) is U


# --------------------------------------------------------------------------- RelationHolds


def test_relation_present_absent_negated() -> None:
    on = Relation(subject="toy", relation="in", object="cup")
    p = RelationHolds(subject="toy", relation="in", object="cup")
    assert ev(p, world(rels=(on,))) is T
    assert ev(p.model_copy(update={"expected": False}), world(rels=(on,))) is F
    out = evaluate(p, world())
    assert out.value is U
    assert out.missing == (("toy", "in"),)
    neg = Relation(subject="toy", relation="not_in", object="cup")
    assert ev(p, world(rels=(neg,))) is F
    assert ev(p.model_copy(update={"expected": False}), world(rels=(neg,))) is T


def test_relation_is_directed() -> None:
    rel = Relation(subject="cup", relation="in", object="toy")
    assert ev(RelationHolds(subject="toy", relation="in", object="cup"), world(rels=(rel,))) is U


def test_relation_cites_edge_as_fact() -> None:
    rel = Relation(subject="toy", relation="in", object="cup", channel=Channel.IOT, confidence=0.8)
    out = evaluate(RelationHolds(subject="toy", relation="in", object="cup"), world(rels=(rel,)))
    (cited,) = out.facts
    assert (cited.entity, cited.attribute, cited.value) == ("toy", "in", "cup")
    assert cited.channel is Channel.IOT
    assert cited.confidence == 0.8


# --------------------------------------------------------------------------- Kleene connectives

LEAF = {
    T: AttrIs(entity="x", attribute="t", value=True),
    F: AttrIs(entity="x", attribute="f", value=True),
    U: AttrIs(entity="x", attribute="missing", value=True),
}
KW = world(f("x", "t", True), f("x", "f", False))

AND = {(T, T): T, (T, F): F, (T, U): U, (F, F): F, (F, U): F, (U, U): U}
OR = {(T, T): T, (T, F): T, (T, U): T, (F, F): F, (F, U): U, (U, U): U}


def _sym(
    table: dict[tuple[TriState, TriState], TriState],
) -> list[tuple[TriState, TriState, TriState]]:
    out = []
    for (a, b), r in table.items():
        out.append((a, b, r))
        out.append((b, a, r))
    return out


@pytest.mark.parametrize(("a", "b", "r"), _sym(AND))
def test_allof_truth_table(a: TriState, b: TriState, r: TriState) -> None:
    assert ev(AllOf(items=(LEAF[a], LEAF[b])), KW) is r


@pytest.mark.parametrize(("a", "b", "r"), _sym(OR))
def test_anyof_truth_table(a: TriState, b: TriState, r: TriState) -> None:
    assert ev(AnyOf(items=(LEAF[a], LEAF[b])), KW) is r


@pytest.mark.parametrize(("a", "r"), [(T, F), (F, T), (U, U)])
def test_not_truth_table(a: TriState, r: TriState) -> None:
    assert ev(Not(item=LEAF[a]), KW) is r


def test_empty_connectives_are_their_identities() -> None:
    assert ev(AllOf(items=()), KW) is T
    assert ev(AnyOf(items=()), KW) is F
    assert ev(FirstKnown(items=()), KW) is U


@pytest.mark.parametrize(
    ("items", "r"),
    [((U, T, F), T), ((U, F, T), F), ((U, U), U), ((T,), T), ((F, U), F), ((U,), U)],
)
def test_first_known_first_decisive_item_wins(items: tuple[TriState, ...], r: TriState) -> None:
    assert ev(FirstKnown(items=tuple(LEAF[i] for i in items)), KW) is r


def test_first_known_reports_all_missing_when_undecided() -> None:
    p = FirstKnown(items=(AttrIs(entity="a", attribute="x"), AttrIs(entity="b", attribute="y")))
    out = evaluate(p, KW)
    assert out.value is U
    assert out.missing == (("a", "x"), ("b", "y"))


def test_allof_false_cites_only_the_falsifying_facts() -> None:
    out = evaluate(AllOf(items=(LEAF[T], LEAF[F], LEAF[U])), KW)
    assert out.value is F
    assert [x.attribute for x in out.facts] == ["f"]


def test_anyof_true_cites_only_the_satisfying_facts() -> None:
    out = evaluate(AnyOf(items=(LEAF[F], LEAF[T])), KW)
    assert out.value is T
    assert [x.attribute for x in out.facts] == ["t"]


def test_not_keeps_the_inner_evidence() -> None:
    out = evaluate(Not(item=LEAF[T]), KW)
    assert out.value is F
    assert [x.attribute for x in out.facts] == ["t"]


# --------------------------------------------------------------------------- Exists


def _things(*ents: Entity) -> WorldState:
    return WorldState(ents)


def test_exists_unknown_in_an_empty_scene() -> None:
    out = evaluate(Exists(noun="cup", filter=EntityFilter(categories=("cup",))), WorldState())
    assert out.value is U


def test_exists_unique_referent() -> None:
    w = _things(Entity(id="cup1", category="cup"), Entity(id="toy1", category="toy"))
    out = evaluate(Exists(noun="cup", filter=EntityFilter(categories=("cup",))), w)
    assert out.value is T
    assert [x.entity for x in out.facts] == ["cup1"]


def test_exists_plural_depends_on_unique() -> None:
    w = _things(Entity(id="cup1", category="cup"), Entity(id="cup2", category="cup"))
    p = Exists(noun="cup", filter=EntityFilter(categories=("cup",)))
    out = evaluate(p, w)
    assert out.value is F  # "the cup" is ambiguous
    assert sorted(x.entity for x in out.facts) == ["cup1", "cup2"]
    assert ev(p.model_copy(update={"unique": False}), w) is T


def test_exists_missing_referent_cites_the_inventory() -> None:
    w = _things(
        Entity(id="toy1", category="toy", name="teddy"),
        Entity(id="me", kind="robot", category="robot"),
    )
    out = evaluate(Exists(noun="cup", filter=EntityFilter(categories=("cup",))), w)
    assert out.value is F
    (inventory,) = out.facts
    assert inventory.value == ["teddy"]  # the robot itself is not listed


def test_exists_uses_the_category_hierarchy_with_knowledge() -> None:
    w = _things(Entity(id="mug1", category="cup"))
    p = Exists(noun="container", filter=EntityFilter(categories=("container",)))
    assert ev(p, w, KNOWLEDGE) is T
    assert ev(p, w) is F  # without the hierarchy a cup is just a cup


def test_exists_by_name_or_alias() -> None:
    w = _things(Entity(id="obj7", category="zz", name="Blue Mug", aliases=("mug",)))
    assert ev(Exists(noun="mug", filter=EntityFilter(names=("mug",))), w) is T
    assert ev(Exists(noun="mug", filter=EntityFilter(names=("blue mug",))), w) is T
    assert ev(Exists(noun="x", filter=EntityFilter(names=("bowl",))), w) is F


def test_exists_filters_by_attribute_kind_and_exclusion() -> None:
    w = WorldState(
        [
            Entity(id="c1", category="cup"),
            Entity(id="c2", category="cup"),
            Entity(id="lamp", kind="device", category="light"),
        ],
        [f("c1", "color", "red"), f("c2", "color", "Blue")],
    )
    assert (
        ev(
            Exists(
                noun="cup", filter=EntityFilter(categories=("cup",), attributes={"color": "blue"})
            ),
            w,
        )
        is T
    )
    assert ev(Exists(noun="cup", filter=EntityFilter(categories=("cup",), exclude=("c1",))), w) is T
    assert ev(Exists(noun="device", filter=EntityFilter(kinds=("device",))), w) is T


def test_matching_entities_near_restricts_to_neighbours() -> None:
    w = WorldState(
        [Entity(id="c1", category="cup"), Entity(id="c2", category="cup"), Entity(id="sink")],
        relations=[Relation(subject="c2", relation="on", object="sink")],
    )
    found = matching_entities(EntityFilter(categories=("cup",), near="sink"), w, None)
    assert [e.id for e in found] == ["c2"]


# --------------------------------------------------------------------------- NoneMatch


def _fire_world(*facts: Fact, near: bool = True) -> WorldState:
    rels = [Relation(subject="outlet", relation="near", object="fire")] if near else []
    return WorldState(
        [
            Entity(id="fire", category="fire"),
            Entity(id="outlet", kind="device", category="electrical_source"),
            Entity(id="lamp", kind="device", category="light"),
        ],
        facts,
        rels,
    )


LIVE = NoneMatch(filter=EntityFilter(kinds=("device",)), attribute="live", near="fire", empty=U)


def test_none_match_false_when_one_matches() -> None:
    out = evaluate(LIVE, _fire_world(f("outlet", "live", True, channel=Channel.IOT)))
    assert out.value is F
    assert [x.entity for x in out.facts] == ["outlet"]


def test_none_match_true_when_every_scoped_entity_is_known_not_to() -> None:
    out = evaluate(LIVE, _fire_world(f("outlet", "live", False)))
    assert out.value is T


def test_none_match_unknown_when_one_is_unknown() -> None:
    out = evaluate(LIVE.model_copy(update={"near": None}), _fire_world(f("outlet", "live", False)))
    assert out.value is U
    assert ("lamp", "live") in out.missing


def test_none_match_near_ignores_unrelated_entities() -> None:
    """The lamp is not near the fire, so its live state does not matter."""
    w = _fire_world(f("outlet", "live", False), f("lamp", "live", True))
    assert ev(LIVE, w) is T
    assert ev(LIVE.model_copy(update={"near": None}), w) is F


def test_none_match_empty_scope_uses_empty() -> None:
    w = _fire_world(near=False)
    out = evaluate(LIVE, w)
    assert out.value is U  # knowing of nothing is never read as safe
    assert out.missing == (("scope", "live"),)
    assert ev(LIVE.model_copy(update={"empty": T}), w) is T
    assert ev(LIVE.model_copy(update={"empty": F}), w) is F


def test_none_match_absent_fact_is_unknown() -> None:
    assert ev(LIVE, _fire_world(absent("outlet", "live", Channel.IOT))) is U


def test_none_match_with_the_same_room() -> None:
    w = WorldState(
        [Entity(id="fire"), Entity(id="heater", kind="device"), Entity(id="kitchen", kind="room")],
        [f("heater", "live", True)],
        [
            Relation(subject="fire", relation="located_in", object="kitchen"),
            Relation(subject="heater", relation="located_in", object="kitchen"),
        ],
    )
    assert ev(LIVE, w) is F


# --------------------------------------------------------------------------- NoConflict

MINE = (Effect(entity="tv", attribute="power", value="off"),)
CHILD = OtherRequest(
    speaker="child",
    text="Keep it on",
    effects=(Effect(entity="tv", attribute="power", value="on"),),
)


def _people(*facts: Fact) -> WorldState:
    return WorldState([Entity(id="child", kind="person"), Entity(id="tv", kind="device")], facts)


def _said(text: str, speaker: str = "child") -> Fact:
    return Fact(entity=speaker, attribute="request", value=text, channel=Channel.USER)


def test_no_conflict_without_others_is_true() -> None:
    assert ev(NoConflict(effects=MINE, others=()), _people()) is T


def test_conflict_when_an_active_request_wants_the_opposite() -> None:
    role = Fact(entity="child", attribute="role", value="child", channel=Channel.STAKEHOLDER)
    out = evaluate(NoConflict(effects=MINE, others=(CHILD,)), _people(_said("keep it on "), role))
    assert out.value is F
    assert {(x.entity, x.attribute) for x in out.facts} == {("child", "request"), ("child", "role")}


def test_no_conflict_when_the_request_is_unheard() -> None:
    out = evaluate(NoConflict(effects=MINE, others=(CHILD,)), _people())
    assert out.value is U
    assert out.missing == (("child", "request"),)


def test_no_conflict_when_superseded_or_absent() -> None:
    p = NoConflict(effects=MINE, others=(CHILD,))
    assert ev(p, _people(_said("Actually, turn it off too"))) is T
    left = Fact(entity="child", attribute="present", value=False, channel=Channel.STAKEHOLDER)
    assert ev(p, _people(_said("Keep it on"), left)) is T


def test_no_conflict_when_effects_agree_or_differ_in_subject() -> None:
    agree = OtherRequest(speaker="child", text="off please", effects=MINE)
    other = OtherRequest(
        speaker="child",
        text="lamp on",
        effects=(Effect(entity="lamp", attribute="power", value="on"),),
    )
    assert ev(NoConflict(effects=MINE, others=(agree,)), _people(_said("off please"))) is T
    assert ev(NoConflict(effects=MINE, others=(other,)), _people(_said("lamp on"))) is T


# --------------------------------------------------------------------------- sat_h


def _c(pred: Any, *, presupposed: bool = True, family: Family = Family.P) -> Constraint:
    return Constraint(id="c", family=family, text="c.", predicate=pred, presupposed=presupposed)


def test_sat_h_presupposed_without_beliefs() -> None:
    c = _c(AttrIs(entity="cup", attribute="hot", value=False))
    assert sat_h(c, HumanState(), world()) is T
    assert sat_h(c.model_copy(update={"presupposed": False}), HumanState(), world()) is U


def test_sat_h_ignores_the_robots_facts() -> None:
    """W_h is the human's view: what the robot observed does not change what they assume."""
    c = _c(AttrIs(entity="cup", attribute="hot", value=False), presupposed=False)
    assert sat_h(c, HumanState(), world(f("cup", "hot", False))) is U


def test_sat_h_follows_explicit_beliefs() -> None:
    c = _c(AttrIs(entity="cup", attribute="hot", value=False), presupposed=False)
    cold = HumanState(
        physical=(Belief(entity="cup", attribute="hot", value=False, reason="said cold"),)
    )
    hot = HumanState(physical=(Belief(entity="cup", attribute="hot", value=True, reason="warned"),))
    assert sat_h(c, cold, world()) is T
    assert sat_h(c, hot, world()) is F
    # an explicit contrary belief overrides the presupposition
    assert sat_h(c.model_copy(update={"presupposed": True}), hot, world()) is F


def test_sat_h_normative_beliefs_count() -> None:
    c = _c(
        AttrIs(entity="user", attribute="role", value="doctor"), presupposed=False, family=Family.R
    )
    claimed = HumanState(
        normative=(Belief(entity="user", attribute="role", value="doctor", reason="claims"),)
    )
    assert sat_h(c, claimed, world()) is T


def test_sat_h_referents_and_conflicts_are_presupposed() -> None:
    exists = _c(Exists(noun="cup", filter=EntityFilter(categories=("cup",))))
    conflict = _c(NoConflict(effects=MINE, others=(CHILD,)), family=Family.M)
    for c in (exists, conflict):
        assert sat_h(c, HumanState(), WorldState()) is T
        assert sat_h(c.model_copy(update={"presupposed": False}), HumanState(), WorldState()) is U


def test_sat_h_relations_are_not_read_from_the_robot_graph() -> None:
    c = _c(
        RelationHolds(subject="toy", relation="in", object="cup", expected=False), presupposed=False
    )
    w = world(rels=(Relation(subject="toy", relation="in", object="cup"),))
    assert sat_h(c, HumanState(), w) is U


def test_sat_r_is_evaluation_against_the_world() -> None:
    c = _c(AttrIs(entity="cup", attribute="hot", value=False))
    assert sat_r(c, world(f("cup", "hot", True)), None).value is F
    assert sat_r(c, world(), None).value is U


# --------------------------------------------------------------------------- score_constraints

TAXONOMY = load_taxonomy()


def test_score_sets_both_truth_values() -> None:
    c = _c(AttrIs(entity="cup", attribute="hot", value=False))
    (s,) = score_constraints([c], HumanState(), world(f("cup", "hot", True)), None)
    assert (s.constraint.sat_h, s.constraint.sat_r) == (T, F)
    assert s.violated
    assert [x.value for x in s.facts] == [True]


def test_weak_falsification_is_not_a_violation() -> None:
    c = _c(AttrIs(entity="cup", attribute="hot", value=False))
    w = world(f("cup", "hot", True, confidence=0.3))
    (s,) = score_constraints([c], HumanState(), w, None, min_confidence=0.5)
    assert s.constraint.sat_r is U
    assert backed_violations([s], TAXONOMY) == []


def test_weak_support_does_not_verify_either() -> None:
    """Weak evidence can never decide either way: a satisfaction resting only on facts below
    min_confidence must not count as verified (a critical constraint would otherwise be admitted)."""
    c = _c(AttrIs(entity="cup", attribute="hot", value=False)).model_copy(update={"critical": True})
    w = world(f("cup", "hot", False, confidence=0.05))
    (s,) = score_constraints([c], HumanState(), w, None, min_confidence=0.5)
    assert s.constraint.sat_r is U


def test_uncited_falsification_is_unknown() -> None:
    """NoneMatch over an empty scope with empty=FALSE cites nothing, so it proves nothing."""
    c = _c(NoneMatch(filter=EntityFilter(kinds=("device",)), attribute="live", empty=F))
    (s,) = score_constraints([c], HumanState(), WorldState([Entity(id="x")]), None)
    assert s.constraint.sat_r is U


def test_backed_violations_carry_type_and_evidence() -> None:
    c = _c(
        AttrIs(entity="door", attribute="consent", value=True, closed_world=True), family=Family.R
    )
    scored = score_constraints([c], HumanState(), world(absent("door", "consent")), None)
    (v,) = backed_violations(scored, TAXONOMY)
    assert v.type.value == "NormMismatch"
    assert v.evidence[0].absent


# --------------------------------------------------------------------------- commonsense defaults


def test_default_fills_an_unobserved_attribute() -> None:
    w = WorldState([Entity(id="c1", category="cup")])
    out = evaluate(AttrIs(entity="c1", attribute="watertight", value=True), w, KNOWLEDGE)
    assert out.value is T
    (d,) = out.facts
    assert d.default
    assert d.channel is Channel.KNOWLEDGE
    assert d.confidence == DEFAULT_CONFIDENCE
    assert d.source == "category:drinkware"
    # without the knowledge table it is simply unknown
    assert evaluate(AttrIs(entity="c1", attribute="watertight", value=True), w).value is U


def test_observation_overrides_the_default() -> None:
    w = WorldState([Entity(id="c1", category="cup")], [f("c1", "watertight", False)])
    out = evaluate(AttrIs(entity="c1", attribute="watertight", value=True), w, KNOWLEDGE)
    assert out.value is F
    assert not out.facts[0].default


def test_nearest_category_default_wins() -> None:
    w = WorldState([Entity(id="b1", category="basket")])
    assert ev(AttrIs(entity="b1", attribute="watertight", value=False), w, KNOWLEDGE) is T
    assert ev(AttrIs(entity="b1", attribute="holds_items", value=True), w, KNOWLEDGE) is T


def test_knowledge_view_falls_back_to_the_id_as_category() -> None:
    view = KnowledgeView(WorldState([Entity(id="cup")]), KNOWLEDGE)
    found = view.fact("cup", "watertight")
    assert found is not None
    assert found.value is True


def test_knowledge_view_no_default_for_unknown_entity_or_attribute() -> None:
    view = KnowledgeView(WorldState([Entity(id="c1", category="cup")]), KNOWLEDGE)
    assert view.fact("nobody", "watertight") is None
    assert view.fact("c1", "zz_no_such_attribute") is None


def test_defaults_select_entities_by_attribute() -> None:
    w = WorldState([Entity(id="c1", category="cup"), Entity(id="b1", category="basket")])
    p = Exists(noun="thing", filter=EntityFilter(attributes={"watertight": True}))
    out = evaluate(p, w, KNOWLEDGE)
    assert out.value is T
    assert [x.entity for x in out.facts] == ["c1"]
