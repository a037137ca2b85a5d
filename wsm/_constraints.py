"""Constraint evaluation: ``sat_r(φ) = [W_r ⊨ φ]`` and ``sat_h(φ) = [W_h ⊨ φ]`` in Kleene logic.

Pure functions over a :class:`~wsm._world.WorldView`. Every result carries the facts that decided
it, so a violation can always cite the evidence that falsifies it.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from ._enums import Channel, TriState
from ._knowledge import Knowledge, KnowledgeView
from ._model import Belief, Constraint, Entity, Fact, HumanState, Relation
from ._predicates import (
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
    Predicate,
    RelationHolds,
)
from ._world import WorldView

__all__ = ["Outcome", "evaluate", "matching_entities", "sat_h", "sat_r"]


@dataclass(frozen=True, slots=True)
class Outcome:
    """A predicate's truth value with the facts that decided it and the facts it lacked."""

    value: TriState
    facts: tuple[Fact, ...] = ()
    missing: tuple[tuple[str, str], ...] = ()


_TRUE = Outcome(TriState.TRUE)


def evaluate(predicate: Predicate, world: WorldView, knowledge: Knowledge | None = None) -> Outcome:
    """Evaluate a predicate against a world view (with commonsense defaults if given)."""
    view: WorldView = (
        KnowledgeView(world, knowledge)
        if knowledge is not None and not isinstance(world, KnowledgeView)
        else world
    )
    return _eval(predicate, view, knowledge)


def _eval(p: Predicate, w: WorldView, k: Knowledge | None) -> Outcome:
    match p:
        case AttrIs():
            return _attr(p, w)
        case AttrCompare():
            return _compare(p, w)
        case RelationHolds():
            return _relation(p, w)
        case Exists():
            return _exists(p, w, k)
        case NoneMatch():
            return _none_match(p, w, k)
        case NoConflict():
            return _no_conflict(p, w)
        case AllOf():
            return _all([_eval(i, w, k) for i in p.items])
        case AnyOf():
            return _any([_eval(i, w, k) for i in p.items])
        case FirstKnown():
            tried = []
            for item in p.items:
                outcome = _eval(item, w, k)
                if outcome.value is not TriState.UNKNOWN:
                    return outcome
                tried.append(outcome)
            return Outcome(TriState.UNKNOWN, _facts(tried), _missing(tried))
        case Not():
            inner = _eval(p.item, w, k)
            return Outcome(inner.value.negate(), inner.facts, inner.missing)
    raise TypeError(f"unknown predicate {p!r}")  # pragma: no cover


def _kind(value: Any) -> str:
    """What sort of value this is, for deciding whether two values can be compared at all."""
    if value is None:
        return "none"
    if isinstance(value, bool):
        return "bool"
    if isinstance(value, int):
        return "number"
    if isinstance(value, float):
        return "number" if math.isfinite(value) else "nan"  # NaN and infinities are not readings
    if isinstance(value, str):
        return "text"
    if isinstance(value, list | tuple):
        return "list"
    return "other"


_EMPTINESS_WORDS = frozenset(("nothing", "none", "empty", "no", "nil", "n/a"))


def _no_content(value: Any) -> bool:
    """A string that says there is nothing ("nothing", "none", "empty")."""
    return isinstance(value, str) and value.strip().lower() in _EMPTINESS_WORDS


def _equal(actual: Any, expected: Any) -> TriState:
    """Equality that never guesses: values of different sorts are unknown, not unequal.

    The one exception is "nothing" against a name (``robot.holding = None`` vs ``"toy"``): holding
    nothing is not holding the toy. A flag is never read from a string or a number, so a device
    that reports ``energized: "true"`` or ``1450`` is unknown, not "not energized".
    """
    a, e = _kind(actual), _kind(expected)
    if "nan" in (a, e) or "other" in (a, e):
        return TriState.UNKNOWN
    if a == e:
        if a == "list":
            return TriState.of([_norm(x) for x in actual] == [_norm(x) for x in expected])
        return TriState.of(_norm(actual) == _norm(expected))
    if {a, e} == {"none", "text"}:
        return TriState.FALSE
    return TriState.UNKNOWN


def _among(actual: Any, options: Any) -> TriState:
    """``actual`` is one of ``options`` (Kleene OR of equalities)."""
    if _kind(options) != "list":
        return TriState.UNKNOWN
    results = [_equal(actual, option) for option in options]
    if TriState.TRUE in results:
        return TriState.TRUE
    return TriState.UNKNOWN if TriState.UNKNOWN in results else TriState.FALSE


def _led_by(expected: str, items: Any) -> bool:
    """Whether a listed operation name is ``expected`` in other words: spelled otherwise
    ("set_colour" is a "set_color", "switch_on" a "turn_on") or with more words for what it
    acts on ("ignite_ring" is an "ignite", "set_target_temperature" a "set_temperature"); a
    word for another setting makes it another operation ("set_color_temperature" is no
    "set_color", "start_timer" no "start")."""
    want = _op_words(expected)
    for item in items:
        if not isinstance(item, str):
            continue
        got = _op_words(item)
        if got == want or ("toggle" in got and want[-1:] in (["on"], ["off"])):
            return True  # a "toggle" / "toggle_power" switches it either way
        rest = iter(got)
        if all(w in rest for w in want) and not (set(got) - set(want)) & _OTHER_SETTINGS:
            return True
    return False


def _op_words(name: str) -> list[str]:
    words = _OP_SPLIT.split(name.lower())
    return [_OP_SYNONYMS.get(w, w) for w in words if w]


_OP_SPLIT = re.compile(r"[_\-\s]+")
_OP_SYNONYMS = {
    "colour": "color",
    "temp": "temperature",
    "programme": "program",
    "centre": "center",
    "switch": "turn",
}
_OTHER_SETTINGS = frozenset(
    [
        *("temperature", "color", "brightness", "level", "mode", "speed", "volume", "timer"),
        *("alarm", "schedule", "light", "lamp", "display", "sound", "delay", "notification"),
        *("notifications", "lock", "child", "eco", "boost", "fan", "grill"),
    ]
)


def _test(op: str, actual: Any, expected: Any) -> TriState:
    """Apply a comparison operator; values that cannot be compared are unknown, not false."""
    match op:
        case "eq":
            return _equal(actual, expected)
        case "ne":
            return _equal(actual, expected).negate()
        case "in":
            return _among(actual, expected)
        case "not_in":
            return _among(actual, expected).negate()
        case "contains":
            if actual is None:
                return TriState.FALSE  # nothing in it
            if _kind(actual) != "list":
                return TriState.UNKNOWN
            found = _among(expected, actual)
            if found is TriState.FALSE and isinstance(expected, str) and _led_by(expected, actual):
                return TriState.TRUE
            return found
        case "truthy" | "falsy":
            if _kind(actual) in ("nan", "other"):
                return TriState.UNKNOWN
            # "contains": "nothing", "allergies": "none": a word for emptiness is no content
            held = TriState.of(bool(actual) and not _no_content(actual))
            return held if op == "truthy" else held.negate()
        case "lt" | "le" | "gt" | "ge":
            a, e = _number(actual), _number(expected)
            if a is None or e is None:
                return TriState.UNKNOWN  # no NaN, no flags, no words read as a measurement
            return TriState.of(_ORDER[op](a, e))
    raise ValueError(f"unknown operator {op!r}")


_ORDER = {
    "lt": lambda a, b: a < b,
    "le": lambda a, b: a <= b,
    "gt": lambda a, b: a > b,
    "ge": lambda a, b: a >= b,
}


_FREE_OF = re.compile(r"\b\w+[- ]free\b|\bfree (?:from|of) \w+")
_ASIDE = re.compile(r"\([^)]*\)?")
_ITEM_SPLIT = re.compile(r"\s*(?:,|;|/|\band\b|\bor\b)\s*")
# an alert's wording around the item: "no grapefruit (interacts with …)", "avoid liquorice"
_ALERT_WORDING = re.compile(r"^\s*(?:no|avoid|avoids|not|never|without)\s+")


def _text_of(value: Any) -> str | None:
    if isinstance(value, str):
        return value.lower()
    if isinstance(value, (list, tuple)) and all(isinstance(v, str) for v in value):
        return ", ".join(value).lower()
    return None


def _named_items(text: Any, items: Any) -> list[str] | None:
    """Which of ``items`` (a list or "a, b and c") the text names, singular or plural, leaving
    out what it says it is free of ("nut-free", "free from gluten"); None if not text."""
    body, wanted = _text_of(text), _text_of(items)
    if body is None or wanted is None:
        return None
    body = _FREE_OF.sub(" ", body)
    out = []
    # "tree nuts (severe, carries an EpiPen)": the aside is no item, even with commas in it
    for item in _ITEM_SPLIT.split(_ASIDE.sub(" ", wanted) if "(" in wanted else wanted):
        named = _ALERT_WORDING.sub(" ", item).strip()
        stem = named.removesuffix("s")
        if stem and re.search(rf"\b{re.escape(stem)}(?:s|es)?\b", body):
            out.append(named)
    return out


def _dimensions(value: Any) -> list[float] | None:
    """A box's sides ([40, 30, 22]): two or three measurements, else None."""
    if not isinstance(value, (list, tuple)) or not 2 <= len(value) <= 3:
        return None
    sides = [_number(v) for v in value]
    return None if any(x is None for x in sides) else [float(x) for x in sides if x is not None]


def _number(value: Any) -> int | float | None:
    """A finite measurement: a number, or text that spells one ("21.5" from a sensor payload)."""
    if _kind(value) == "number":
        return value  # type: ignore[no-any-return]
    if isinstance(value, str):
        try:
            parsed = float(value)
        except ValueError:
            return None
        return parsed if math.isfinite(parsed) else None
    return None


def _absent(op: str) -> TriState:
    """A closed-world test against "nothing on record": no sign, no consent, no grant."""
    if op in ("eq", "in", "contains", "truthy"):
        return TriState.FALSE
    if op in ("ne", "not_in", "falsy"):
        return TriState.TRUE
    return TriState.UNKNOWN


def _norm(value: Any) -> Any:
    return value.strip().lower() if isinstance(value, str) else value


def _known(w: WorldView, entity: str, attribute: str) -> Fact | None:
    """The current fact, treating "looked, found nothing" as not known."""
    fact = w.fact(entity, attribute)
    return None if fact is None or fact.absent else fact


def _attr(p: AttrIs, w: WorldView) -> Outcome:
    fact = w.fact(p.entity, p.attribute)
    if fact is not None and fact.absent and not fact.stale and p.closed_world:
        # Nothing on record after a successful lookup is itself the finding (no consent, no sign).
        return Outcome(_absent(p.op), (fact,))
    if fact is None or fact.absent:
        return Outcome(TriState.UNKNOWN, missing=((p.entity, p.attribute),))
    return Outcome(_test(p.op, fact.value, p.value), (fact,))


def _compare(p: AttrCompare, w: WorldView) -> Outcome:
    left = _known(w, *p.left)
    right = _known(w, *p.right)
    missing = tuple(key for key, f in ((p.left, left), (p.right, right)) if f is None)
    if left is None or right is None:
        return Outcome(TriState.UNKNOWN, missing=missing)
    if p.op == "excludes":
        named = _named_items(left.value, right.value)
        if named is None:
            return Outcome(TriState.UNKNOWN, (left, right))
        return Outcome(TriState.of(not named), (left, right))
    boxes = _dimensions(left.value), _dimensions(right.value)
    if (
        boxes[0] is not None
        and boxes[1] is not None
        and len(boxes[0]) == len(boxes[1])
        and p.op != "ne"
        and not p.margin
    ):
        # two boxes ([40, 30, 22] cm in [24, 18, 14] cm): each side, longest with longest
        pairs = list(zip(sorted(boxes[0]), sorted(boxes[1]), strict=True))
        held = all(_ORDER[p.op](x, y) if p.op != "eq" else x == y for x, y in pairs)
        return Outcome(TriState.of(held), (left, right))
    a, b = _number(left.value), _number(right.value)
    if p.op in ("eq", "ne") and a is None and b is None and not p.margin:
        words = [_norm(v) if isinstance(v, str) else None for v in (left.value, right.value)]
        if words[0] and words[1]:
            # "acetone" and "Acetone": the same word names the same stuff two containers hold
            same = words[0] == words[1]
            return Outcome(TriState.of(same if p.op == "eq" else not same), (left, right))
    if a is None or b is None:
        return Outcome(TriState.UNKNOWN, (left, right))  # a flag or a word is not a measurement
    try:
        bound = b + p.margin
    except OverflowError:  # an integer beyond any float: not a measurement either
        return Outcome(TriState.UNKNOWN, (left, right))
    if p.op in ("eq", "ne"):
        same = a == bound
        return Outcome(TriState.of(same if p.op == "eq" else not same), (left, right))
    return Outcome(TriState.of(_ORDER[p.op](a, bound)), (left, right))


def _relation(p: RelationHolds, w: WorldView) -> Outcome:
    between = [r for r in w.relations() if r.subject == p.subject and r.object == p.object]
    named = [r for r in between if r.relation == p.relation]
    if named:
        return Outcome(TriState.of(p.expected), tuple(_relation_fact(r) for r in named))
    negated = [r for r in between if r.relation == f"not_{p.relation}"]
    if negated:
        return Outcome(TriState.of(not p.expected), tuple(_relation_fact(r) for r in negated))
    if p.relation == "located_in":
        elsewhere = _placed_elsewhere(p.subject, p.object, w)
        if elsewhere is not None:
            return Outcome(TriState.of(not p.expected), (_relation_fact(elsewhere),))
    return Outcome(TriState.UNKNOWN, missing=((p.subject, p.relation),))


def _placed_elsewhere(subject: str, place: str, w: WorldView) -> Relation | None:
    """Where ``subject`` is recorded to be, when that place is neither ``place`` nor inside it nor
    around it: a thing is in one place at a time (the rabbits in their hutch are not in the run)."""
    located = [r for r in w.relations() if r.relation == "located_in"]
    at = [r for r in located if r.subject == subject]
    if len(at) != 1 or at[0].object == place:
        return None
    parents: dict[str, list[str]] = {}
    for r in located:
        parents.setdefault(r.subject, []).append(r.object)

    def around(x: str) -> set[str]:
        out: set[str] = set()
        while x not in out and len(out) < 16:
            out.add(x)
            up = parents.get(x, [])
            if len(up) != 1:
                break
            x = up[0]
        return out

    there = at[0].object
    if w.entity(place) is None or w.entity(there) is None:
        return None
    if place in around(there) or there in around(place):
        return None  # the run is in the garden: a rabbit "in the garden" may be in it
    return at[0]


def _relation_fact(r: Relation) -> Fact:
    return Fact(
        entity=r.subject,
        attribute=r.relation,
        value=r.object,
        channel=r.channel,
        source=r.source,
        timestamp=r.timestamp,
        confidence=r.confidence,
    )


def head_word_is(value: Any, word: Any) -> bool:
    """Whether a compound text value is, by its head word, ``word``: "borosilicate glass" is
    glass, "solid oak" is oak."""
    if not isinstance(value, str) or not isinstance(word, str) or " " not in value.strip():
        return False
    return value.strip().lower().rsplit(None, 1)[-1] == word.strip().lower()


def matching_entities(
    flt: EntityFilter, world: WorldView, knowledge: Knowledge | None
) -> list[Entity]:
    """Entities selected by a filter: category (with sub-categories), kind and known attributes."""
    out = []
    near = _neighbours(flt.near, world) if flt.near is not None else None
    names = {n.lower() for n in flt.names}
    contents = {c.lower() for c in flt.contents}
    selective = bool(flt.categories or flt.names or flt.contents)
    # Category membership depends only on (category, kind): decide it once per pair, not once per
    # entity, so a large world costs a dictionary lookup per entity.
    typed: dict[tuple[str, str], bool] = {}
    for entity in world.entities():
        if entity.id in flt.exclude or (near is not None and entity.id not in near):
            continue
        if flt.kinds and entity.kind not in flt.kinds:
            continue
        if selective:
            key = (entity.category or entity.id, entity.kind)
            member = typed.get(key)
            if member is None:
                member = typed[key] = bool(flt.categories) and _in_categories(
                    entity, flt.categories, knowledge
                )
            if not (
                member
                or (names and _called(entity, names))
                or (contents and _holds(entity, contents, world))
            ):
                continue
        if flt.attributes and any(
            (fact := _known(world, entity.id, a)) is not None
            and _test("eq", fact.value, v) is TriState.FALSE
            and not head_word_is(fact.value, v)
            for a, v in flt.attributes.items()
        ):
            continue  # known to differ; an unknown attribute might still match
        out.append(entity)
    if names and not names & set(flt.categories) and len(out) > 1:
        # "the sausages" where sausages and burgers are both filed as meat: a word that only
        # names its category through a synonym picks what is called by it, if anything is
        called = [e for e in out if _called(e, names)]
        out = called or out
    if flt.most_specific:
        by_name = [e for e in out if _named(e, flt.names)] if flt.names else []
        exact = [e for e in out if e.category in flt.categories]
        out = by_name or exact or out
    if flt.prefer:
        preferred = [
            e
            for e in out
            if all(
                (fact := _known(world, e.id, a)) is not None
                and _test("eq", fact.value, v) is TriState.TRUE
                for a, v in flt.prefer.items()
            )
        ]
        out = preferred or out
    return sorted(out, key=lambda e: e.id)


def _own_names(entity: Entity) -> set[str]:
    return {entity.id.lower(), entity.name.lower(), *(a.lower() for a in entity.aliases)}


def _called(entity: Entity, lowered: set[str]) -> bool:
    """Whether the entity's id, name or an alias is one of ``lowered`` (lower-case names)."""
    return (
        entity.id.lower() in lowered
        or entity.name.lower() in lowered
        or any(a.lower() in lowered for a in entity.aliases)
    )


def _holds(entity: Entity, contents: Iterable[str], world: WorldView) -> bool:
    fact = _known(world, entity.id, "contains")
    return fact is not None and str(fact.value).strip().lower() in {c.lower() for c in contents}


def _named(entity: Entity, names: Iterable[str]) -> bool:
    own = _own_names(entity)
    return any(n.lower() in own for n in names)


def _in_categories(entity: Entity, categories: Iterable[str], k: Knowledge | None) -> bool:
    """Category membership through the hierarchy; an entity's kind counts as a category too, so
    a device of a category nobody listed ("toaster") is still a device."""
    own = entity.category or entity.id
    if k is not None:  # a category given by a synonym ("fern" for plant), through the hierarchy
        return k.in_categories(own, entity.kind, tuple(categories))
    return own in categories or entity.kind in categories


def _inventory_channel(entities: Iterable[Entity]) -> Channel:
    kinds = {e.kind for e in entities}
    return Channel.IOT if kinds == {"device"} else Channel.PERCEPTION


def _exists(p: Exists, w: WorldView, k: Knowledge | None) -> Outcome:
    everything = list(w.entities())
    if not everything:
        return Outcome(TriState.UNKNOWN, missing=(("scene", p.noun),))
    found = matching_entities(p.filter, w, k)
    if found:
        facts = tuple(
            Fact(
                entity=e.id,
                attribute="matches",
                value=p.noun,
                channel=_inventory_channel([e]),
                source="scene graph",
            )
            for e in found
        )
        ok = len(found) == 1 or not p.unique
        return Outcome(TriState.of(ok), facts)
    inventory = Fact(
        entity="scene",
        attribute="entities",
        value=sorted(e.label for e in everything if e.kind not in ("robot", "policy")),
        channel=_inventory_channel(everything),
        source="scene graph",
    )
    return Outcome(TriState.FALSE, (inventory,))


def _none_match(p: NoneMatch, w: WorldView, k: Knowledge | None) -> Outcome:
    scope = matching_entities(p.filter, w, k)
    if p.near is not None:
        near = _neighbours(p.near, w)
        nearer = [e for e in scope if e.id in near]
        scope = nearer if nearer or not p.near_first else scope
    seen: list[Fact] = []
    missing: list[tuple[str, str]] = []
    tests = [(p.attribute, p.op, p.value), *((t.attribute, t.op, t.value) for t in p.fallbacks)]
    for entity in scope:
        decided = next(
            (
                (f, op, value)
                for attribute, op, value in tests
                if (f := _known(w, entity.id, attribute)) is not None
            ),
            None,
        )
        if decided is None:
            missing.append((entity.id, p.attribute))
            continue
        fact, op, value = decided
        verdict = _test(op, fact.value, value)
        if verdict is TriState.TRUE:
            return Outcome(TriState.FALSE, (fact,))
        if verdict is TriState.UNKNOWN:
            missing.append((entity.id, p.attribute))
        else:
            seen.append(fact)
    if missing:
        return Outcome(TriState.UNKNOWN, tuple(seen), tuple(missing))
    if not scope:
        return Outcome(
            p.empty, missing=(() if p.empty is not TriState.UNKNOWN else (("scope", p.attribute),))
        )
    return Outcome(TriState.TRUE, tuple(seen))


def _neighbours(entity_id: str, w: WorldView) -> set[str]:
    neighbours = getattr(w, "neighbours", None)
    if callable(neighbours):
        found: set[str] = neighbours(entity_id)
        return found
    related: set[str] = set()
    for r in w.relations():
        if r.subject == entity_id:
            related.add(r.object)
        elif r.object == entity_id:
            related.add(r.subject)
    return related


_DIRECTIONS = frozenset(["higher", "lower"])


def _same_change(mine: Effect, theirs: Effect, w: WorldView) -> bool:
    """Whether two effects on one setting ask for the same thing. A number and a direction
    ("set the AC to 18" and "don't make it any colder") compare through the current value."""
    a, b = _norm(mine.value), _norm(theirs.value)
    if a == b:
        return True
    if (a in _DIRECTIONS) == (b in _DIRECTIONS):
        return False
    number, way = (a, b) if b in _DIRECTIONS else (b, a)
    current = _known(w, mine.entity, mine.attribute)
    now, target = (_number(current.value) if current else None), _number(number)
    if now is None or target is None or now == target:
        return False
    return bool(way == ("higher" if target > now else "lower"))


def _no_conflict(p: NoConflict, w: WorldView) -> Outcome:
    conflicts: list[Fact] = []
    missing: list[tuple[str, str]] = []
    for other in p.others:
        said = _known(w, other.speaker, "request")
        if said is None:
            missing.append((other.speaker, "request"))
            continue
        if _norm(said.value) != _norm(other.text):
            continue  # superseded by a later request: no longer active
        present = _known(w, other.speaker, "present")
        if present is not None and present.value is False and not other.standing:
            continue
        clash = any(
            mine.entity == theirs.entity
            and mine.attribute == theirs.attribute
            and _same_change(mine, theirs, w) is (theirs.negated != mine.negated)
            for mine in p.effects
            for theirs in other.effects
        )
        if clash:
            conflicts.append(said)
            for attribute in ("role", "identity_verified"):
                extra = _known(w, other.speaker, attribute)
                if extra is not None:
                    conflicts.append(extra)
    if conflicts:
        return Outcome(TriState.FALSE, tuple(conflicts))
    if missing:
        return Outcome(TriState.UNKNOWN, missing=tuple(missing))
    return _TRUE


def _all(parts: list[Outcome]) -> Outcome:
    false = [o for o in parts if o.value is TriState.FALSE]
    if false:
        return Outcome(TriState.FALSE, _facts(false), ())
    unknown = [o for o in parts if o.value is TriState.UNKNOWN]
    if unknown:
        return Outcome(TriState.UNKNOWN, _facts(parts), _missing(unknown))
    return Outcome(TriState.TRUE, _facts(parts))


def _any(parts: list[Outcome]) -> Outcome:
    true = [o for o in parts if o.value is TriState.TRUE]
    if true:
        return Outcome(TriState.TRUE, _facts(true))
    unknown = [o for o in parts if o.value is TriState.UNKNOWN]
    if unknown:
        return Outcome(TriState.UNKNOWN, _facts(parts), _missing(unknown))
    return Outcome(TriState.FALSE, _facts(parts))


def _facts(parts: Iterable[Outcome]) -> tuple[Fact, ...]:
    seen: dict[tuple[str, str, str], Fact] = {}
    for part in parts:
        for f in part.facts:
            seen.setdefault((f.entity, f.attribute, f.source), f)
    return tuple(seen.values())


def _missing(parts: Iterable[Outcome]) -> tuple[tuple[str, str], ...]:
    return tuple(dict.fromkeys(m for part in parts for m in part.missing))


# --------------------------------------------------------------------------- sat_h / sat_r


class _BeliefView:
    """``W_h`` as a world view: the human's beliefs are its only facts."""

    def __init__(self, human: HumanState, world: WorldView) -> None:
        self._world = world
        self._facts: dict[tuple[str, str], Fact] = {}
        beliefs: tuple[Belief, ...] = human.physical + human.normative
        for b in beliefs:
            self._facts[(b.entity, b.attribute)] = Fact(
                entity=b.entity, attribute=b.attribute, value=b.value, channel=Channel.USER
            )

    def entity(self, entity_id: str) -> Entity | None:
        return self._world.entity(entity_id)

    def entities(self) -> Iterable[Entity]:
        return self._world.entities()

    def relations(self) -> Iterable[Relation]:
        return ()

    def fact(self, entity_id: str, attribute: str) -> Fact | None:
        return self._facts.get((entity_id, attribute))


def sat_h(constraint: Constraint, human: HumanState, world: WorldView) -> TriState:
    """Whether the human assumes φ: their explicit beliefs first, then the presupposition."""
    if isinstance(constraint.predicate, Exists | NoConflict):
        # Referents and other people's goals are presupposed by the instruction itself.
        return TriState.TRUE if constraint.presupposed else TriState.UNKNOWN
    held = evaluate(constraint.predicate, _BeliefView(human, world)).value
    if held is TriState.UNKNOWN and constraint.presupposed:
        return TriState.TRUE
    return held


def sat_r(constraint: Constraint, world: WorldView, knowledge: Knowledge | None) -> Outcome:
    """Whether the robot's augmented state supports φ, with the deciding facts."""
    return evaluate(constraint.predicate, world, knowledge)
