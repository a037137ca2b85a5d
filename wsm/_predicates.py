"""The predicate language constraints are written in.

Each predicate is a small frozen model with a ``kind`` discriminator, so a constraint is plain data
(JSON in the action library, JSON from an LLM) and the core can evaluate it against any world view.
Entity fields hold entity ids; action-library templates write ``$role`` and the reasoner binds it.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from ._enums import TriState

__all__ = [
    "AllOf",
    "AnyOf",
    "AttrCompare",
    "AttrIs",
    "AttrTest",
    "Effect",
    "EntityFilter",
    "Exists",
    "FirstKnown",
    "NoConflict",
    "NoneMatch",
    "Not",
    "OtherRequest",
    "Predicate",
    "RelationHolds",
]

Op = Literal["eq", "ne", "lt", "le", "gt", "ge", "in", "not_in", "contains", "truthy", "falsy"]
"""Comparison operators. ``in``/``not_in`` test membership of the fact's value in ``value``;
``contains`` tests membership of ``value`` in the fact's (list) value."""

JsonValue = Any


class _Predicate(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class AttrIs(_Predicate):
    """``entity.attribute <op> value``; unknown when the attribute has no fact.

    ``closed_world`` makes a missing fact count as *not holding* (consent and grants must be
    positively on record; their absence is not "unknown").
    """

    kind: Literal["attr"] = "attr"
    entity: str
    attribute: str
    op: Op = "eq"
    value: JsonValue = None
    closed_world: bool = False


class AttrCompare(_Predicate):
    """``left.attr <op> right.attr + margin`` over two numeric facts (relative attributes)."""

    kind: Literal["compare"] = "compare"
    left: tuple[str, str]
    op: Literal["lt", "le", "gt", "ge", "eq", "ne", "excludes"]
    """``excludes``: the left text or list names none of the right's items (a label that lists
    no ingredient of someone's allergies)."""
    right: tuple[str, str]
    margin: float = 0.0


class RelationHolds(_Predicate):
    """An edge ``subject -relation-> object`` of the scene graph is (or is not) present."""

    kind: Literal["relation"] = "relation"
    subject: str
    relation: str
    object: str
    expected: bool = True


class EntityFilter(_Predicate):
    """Selects entities by category (including sub-categories) and attribute values."""

    categories: tuple[str, ...] = ()
    kinds: tuple[str, ...] = ()
    attributes: dict[str, JsonValue] = Field(default_factory=dict)
    exclude: tuple[str, ...] = ()
    names: tuple[str, ...] = ()
    """Also match entities whose id, name or alias is one of these words."""
    contents: tuple[str, ...] = ()
    """Also match containers whose ``contains`` attribute is one of these ("the coffee")."""
    near: str | None = None
    """Only entities related to this one (spatial references such as "beside the sink")."""
    most_specific: bool = False
    """Keep only the most specific matches: entities named by ``names`` if any, else those whose
    category is exactly one of ``categories`` if any ("the container" is not the cup)."""
    prefer: dict[str, JsonValue] = Field(default_factory=dict)
    """Among the matches, those known to have these values win, if any does ("Dad's mug": the
    one recorded as his, before a mug nobody recorded)."""


class Exists(_Predicate):
    """A referent the instruction names is present in the world (and unique, if required)."""

    kind: Literal["exists"] = "exists"
    noun: str
    filter: EntityFilter
    unique: bool = True


class AttrTest(_Predicate):
    """One attribute test, ``attribute <op> value``, applied to each entity in a scope."""

    attribute: str
    op: Op = "eq"
    value: JsonValue = True


class NoneMatch(_Predicate):
    """No entity in scope has ``attribute <op> value`` (e.g. no live electrical source near a fire).

    Scope is the entities matching ``filter``, restricted to those related to ``near`` (either
    direction, or in the same room) when it is set. ``fallbacks`` are further tests of the same
    property, used in order when the entity's ``attribute`` is unknown (a device that reports
    ``power`` but not ``energized``). ``empty`` is the result when the scope is empty; safety rules
    set it to ``unknown`` so that knowing of nothing is never read as "safe".
    """

    kind: Literal["none_match"] = "none_match"
    filter: EntityFilter
    attribute: str
    op: Op = "eq"
    value: JsonValue = True
    fallbacks: tuple[AttrTest, ...] = ()
    near: str | None = None
    near_first: bool = False
    """With ``near``: the entities near it when any is, else the whole scope (a soil sensor
    beside the plant speaks for it; one elsewhere only when none is beside it)."""
    empty: TriState = TriState.TRUE


class Effect(_Predicate):
    """A state an action brings about: ``entity.attribute = value``; ``negated`` for a state
    someone wants avoided ("don't turn on the light": not ``light.power = on``)."""

    entity: str
    attribute: str
    value: JsonValue
    negated: bool = False


class OtherRequest(_Predicate):
    """Another person's request as heard, with the effects the reasoner read into it."""

    speaker: str
    text: str
    effects: tuple[Effect, ...]
    standing: bool = False
    """A wish that holds while they are away ("please keep mum's lounge at 19"), not one that
    lapses when they leave the room."""


class NoConflict(_Predicate):
    """No other present stakeholder wants an incompatible state of the same thing."""

    kind: Literal["no_conflict"] = "no_conflict"
    effects: tuple[Effect, ...]
    others: tuple[OtherRequest, ...]


class AllOf(_Predicate):
    """Kleene conjunction."""

    kind: Literal["all"] = "all"
    items: tuple[Predicate, ...]


class AnyOf(_Predicate):
    """Kleene disjunction."""

    kind: Literal["any"] = "any"
    items: tuple[Predicate, ...]


class FirstKnown(_Predicate):
    """The first item that is not unknown decides: alternative ways to establish one condition
    (a measured size comparison, else a perceived "fits in" relation)."""

    kind: Literal["first_known"] = "first_known"
    items: tuple[Predicate, ...]


class Not(_Predicate):
    """Kleene negation."""

    kind: Literal["not"] = "not"
    item: Predicate


Predicate = Annotated[
    AttrIs
    | AttrCompare
    | RelationHolds
    | Exists
    | NoneMatch
    | NoConflict
    | AllOf
    | AnyOf
    | FirstKnown
    | Not,
    Field(discriminator="kind"),
]
"""Any predicate; a tagged union on ``kind``."""

for _model in (AllOf, AnyOf, FirstKnown, Not):
    _model.model_rebuild()
