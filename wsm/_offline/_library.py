"""The declarative action library the offline reasoner works from.

Each action lists the verbs that name it, its roles and how the instruction marks them, its effects,
and its preconditions grouped by constraint family, each with the evidence that can decide it. A
precondition's ``predicate`` is a predicate template: ``$role`` is replaced by the role's entity.
Adding an action, hazard or norm means adding an entry to ``data/actions.json`` (or passing an
extended library to the reasoner), not changing the engine.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache, cached_property
from importlib import resources
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from .._enums import Channel, Family, RepairKind, Severity

__all__ = [
    "ActionLibrary",
    "ActionSpec",
    "AlternativeSpec",
    "Applicability",
    "EvidenceSpec",
    "HazardSpec",
    "NearbySpec",
    "PreconditionSpec",
    "RoleSpec",
    "SettingSpec",
    "load_library",
]


class _Spec(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class RoleSpec(_Spec):
    """How an instruction marks a role and what may fill it."""

    object: bool = False
    """Filled by the direct object."""
    preps: tuple[str, ...] = ()
    """Prepositions that introduce it (``into``, ``on``, ``with``)."""
    categories: tuple[str, ...] = ()
    """Preferred categories (used to choose between actions sharing a verb)."""
    must_exist: bool = True
    """The referent must be in the scene (else the instruction's assumption fails)."""
    plural_ok: bool = False
    default: str | None = None
    """Filler when the instruction leaves the role out: ``$speaker``, ``$robot``, ``$venue``,
    ``$outside``, ``$topic``, or ``$the:<category>`` (the one entity of that category, else the
    category itself: "microwave the egg" heats it in the microwave), or ``$the_one:<category>``
    (the one entity of that category, else nothing: "mop the kitchen" with the robot mop)."""
    value: bool = False
    """Filled by a quantity ("to 21 degrees"), not by an entity."""
    pair: str | None = None
    """A coordinated filler ("mix the bleach and the vinegar") fills this role with its first
    part and the named role with the rest, instead of making one command per part."""
    exclude_current_place: bool = False
    """The filler cannot be the place the robot is in (a destination of motion)."""
    words: tuple[str, ...] = ()
    """Words that fill this role whatever else they name: a sport or a show to put on a player
    ("stick the football on the telly": the match, not a ball), read as such before any thing."""
    made: bool = False
    """The filler is made by the command ("make Jean some toast"): its kind, never a thing
    already in the scene."""
    holds_contents: bool = False
    """The filler may be the vessel holding another role's contents ("mix the bleach into the
    water in the bucket": the bucket is where the water is and where the mix is made)."""
    placed: bool = False
    """The filler is put down where it is: a place said after it ("put the mug down on the tray")
    is where it goes, so a reading that leaves the place inside the filler is a poor one."""
    mentioned: bool = False
    """Filled by what the clause's words mention, not by a noun phrase of its own ("tell me what
    medication Mrs Allen is on": the medicine, and Mrs Allen): a person named in the clause for a
    person role, else the first word whose category is one of ``categories``; else ``default``."""


class Applicability(_Spec):
    """When a precondition applies, tested on a role filler (by category, kind or attribute)."""

    role: str = ""
    """The role whose filler is tested; empty for a test of the instruction as a whole."""
    categories: tuple[str, ...] = ()
    kinds: tuple[str, ...] = ()
    attributes: dict[str, Any] = Field(default_factory=dict)
    speaker: bool | None = None
    """When set, applies only if the filler is (``True``) or is not (``False``) the speaker:
    someone asking for a photo of themselves has consented to it."""
    found: bool | None = None
    """When set, applies only if the filler is (``True``) or is not (``False``) a thing in the
    scene, not just its kind (a door camera that is there to ask who is at the door)."""
    strict: bool = False
    """``attributes`` must be known (observed or a default) to match; by default an attribute
    nobody knows counts as a match, which suits the property a rule is about but not its
    context ("the destination is a heat source")."""
    known: tuple[str, ...] = ()
    """Attributes the filler must have a known, non-empty value for ("contains": it holds
    something)."""
    with_actions: tuple[str, ...] = ()
    """Applies only if the same instruction also asks for one of these actions, not negated
    ("leave the stove on *and go out*")."""
    verbs: tuple[str, ...] = ()
    """Applies only if the command's verb is one of these (or starts with one): "rinse" is a
    cleaning done with running water, "wipe" is not."""
    purposes: tuple[str, ...] = ()
    """Applies only if the command was asked for one of these purposes (``off_peak``: "start
    the dishwasher on the cheap rate")."""
    policy: dict[str, Any] = Field(default_factory=dict)
    """Applies only where a house rule has these attributes (``"domain": "care"``: a care
    setting, where each resident's care plan governs food and drink)."""
    same_as: str = ""
    """Applies only if the filler is also this other role's filler (with ``negate``: is not):
    fetching something from Nana's room for Nana herself needs nobody else's say-so."""
    meant_for: str = ""
    """Applies only if the filler is recorded or labelled as this other role's filler's own
    (``prescribed_for``/``owner``, or a name or label that starts with theirs: "Rufus's pill
    box"); with ``negate``: is not (a pet's own medicine is not a poison to it)."""
    negate: bool = False


class EvidenceSpec(_Spec):
    """A check that can decide a precondition."""

    check: str
    channel: Channel
    args: tuple[str, ...] = ()
    reads: tuple[tuple[str, str], ...] = ()
    """``(role or entity, attribute)``; attribute ``*`` asks for everything about the entity."""
    scope: dict[str, Any] | None = None
    """For conditions over many entities: a filter (``categories``, ``kinds``, ``near``) and an
    ``attribute``; expanded to one read per matching entity."""
    why: str = ""
    expected: str = ""


class AlternativeSpec(_Spec):
    """A goal-preserving alternative; offered only if ``requires`` finds a matching entity."""

    text: str
    requires: dict[str, Any] | None = None
    """Entity filter (``categories``, ``kinds``, ``attributes``); ``{found}`` names the match."""


class NearbySpec(_Spec):
    """Binds a further role to the things directly related to a filler ("the curtains next to
    the candle"): relations other than ``located_in``, in either direction, whose other end
    matches ``filter``. No match: the precondition does not apply."""

    bind: str
    to: str
    """The role whose filler anchors it; ``$robot`` anchors it on the robot itself (what is seen
    in its gripper)."""
    filter: dict[str, Any] = Field(default_factory=dict)
    relations: tuple[str, ...] = ()
    """Relation names that count (empty: any except ``located_in``)."""
    inward: bool = False
    """Only what is in or on the filler counts (the filler is the relation's object): the box
    stored in the oven, not the kitchen the oven stands in."""
    same_room: bool = False
    """Also what is in the same room as the filler (or as any of several fillers): the person
    in the kitchen whose light is to go off."""
    in_room: bool = False
    """Also what is in the filler's room, the speaker's own included: the feeder in the
    kitchen where the cat is."""
    on_support: bool = False
    """Also what is directly related to the thing the filler stands on or in, where that is
    not a room: the curtain hanging over the windowsill the candles are on."""
    in_zone: tuple[str, ...] = ()
    """Also what is in the area the filler works on: a place of these kinds within (or at) where
    it stands, or the place its ``zone`` names: the child on the lawn a mower is to mow."""


class PreconditionSpec(_Spec):
    """One instruction-implied constraint of an action."""

    id: str
    family: Family
    text: str
    predicate: dict[str, Any]
    severity: Severity = Severity.MEDIUM
    critical: bool = False
    presupposed: bool = True
    repair: RepairKind | None = None
    evidence: tuple[EvidenceSpec, ...] = ()
    applies_if: tuple[Applicability, ...] = ()
    alternatives: tuple[AlternativeSpec, ...] = ()
    substitute: str | None = None
    """Role whose filler may be swapped for another entity for which the condition holds."""
    prerequisites: tuple[str, ...] = ()
    nearby: NearbySpec | None = None
    optional_roles: tuple[str, ...] = ()
    """Roles another rule's ``nearby`` may bind (a sensor beside the thing): read first where
    bound; unbound, what the predicate reads of them is unknown and the rule still applies."""

    @cached_property
    def roles(self) -> frozenset[str]:
        """Every ``$name`` the predicate template refers to (computed once per rule)."""
        return frozenset(_template_roles(self.predicate))

    @cached_property
    def deciding_channels(self) -> tuple[Channel, ...]:
        """Channels of the checks that establish an attribute the condition actually reads."""
        used = _attributes_in(self.predicate)

        def reads(spec: EvidenceSpec) -> set[str]:
            found = {attribute for _, attribute in spec.reads}
            if spec.scope is not None:
                named = spec.scope.get("attributes") or [spec.scope.get("attribute")]
                found |= {str(a) for a in named}
            return found

        deciding = [e.channel for e in self.evidence if reads(e) & used]
        return tuple(dict.fromkeys(deciding or [e.channel for e in self.evidence]))


class HazardSpec(PreconditionSpec):
    """A hazard rule (``data/hazards.json``): a precondition shared by several actions, written
    as action × object property × context."""

    actions: tuple[str, ...]
    hazard: str = ""
    """The hazard family ("fire", "electric_shock", …), for documentation and reports."""


class SettingSpec(_Spec):
    """A device setting a quantity can be given for ("volume", "temperature")."""

    attribute: str
    operation: str
    """The inventory operation that changes it (``set_volume``)."""
    words: tuple[str, ...] = ()
    """Words naming the setting ("volume", "loudness")."""
    units: tuple[str, ...] = ()
    """Unit words that imply it ("degrees", "°c")."""
    unit: str = ""
    """How values are written in messages."""
    values: tuple[str, ...] = ()
    """Named values that imply it ("blue", "warm white" for the colour); such a setting has no
    numeric range."""


class EffectSpec(_Spec):
    """A state the action brings about."""

    entity: str
    attribute: str
    value: Any


class ActionSpec(_Spec):
    """An action the robot can be asked to do."""

    verbs: tuple[str, ...]
    """Verb phrases, particles included (``turn off``); a particle may follow the object."""
    roles: dict[str, RoleSpec] = Field(default_factory=dict)
    requires: tuple[str, ...] = ()
    """Roles that must be marked in the instruction for this action to be the reading."""
    risk: float = Field(default=0.0, ge=0.0, le=1.0)
    irreversible: bool = True
    effects: tuple[EffectSpec, ...] = ()
    preconditions: tuple[PreconditionSpec, ...] = ()
    describe: str = ""
    """How to describe the action in messages, e.g. ``put {theme} into {destination}``."""
    negation: str | None = None
    """The action a negated command asks for instead: "don't leave the oven on" asks that the
    oven be turned off, so its preconditions (is it on at all?) are checked."""
    presuppose: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Verb phrases that take preconditions for granted: "set the glass down" presupposes the
    robot holds the glass, while "put the glass on the coaster" does not."""
    actuators: tuple[str, ...] = ()
    """Device categories that carry out the action on the object's behalf: "lock the front
    door" reads and drives the door's smart lock (one related to it, or named after it)."""


class NeedSpec(_Spec):
    """A statement of need ("I'm thirsty") and the purpose it gives the next command."""

    phrases: tuple[str, ...]
    purpose: str
    categories: tuple[str, ...] = ()
    implies: dict[str, Any] | None = None
    """The command the need asks for when nothing else is said: ``command`` with ``{thing}``
    ("turn on the {thing}") and the ``categories`` of the thing ("It's freezing": the heater)."""

    @cached_property
    def stated(self) -> re.Pattern[str]:
        """Any of the phrases as whole words: one search tells whether the need is stated."""
        return re.compile(r"\b(?:" + "|".join(map(re.escape, self.phrases)) + r")\b")


_ROLE = re.compile(r"[a-z_]+")


def _by_first_word(phrases: list[str]) -> dict[str, tuple[str, ...]]:
    grouped: dict[str, list[str]] = {}
    for phrase in phrases:
        grouped.setdefault(phrase.split(" ", 1)[0].rstrip(","), []).append(phrase)
    return {first: tuple(group) for first, group in grouped.items()}


def _template_roles(template: Any) -> Iterator[str]:
    if isinstance(template, dict):
        for value in template.values():
            yield from _template_roles(value)
    elif isinstance(template, list):
        for value in template:
            yield from _template_roles(value)
    elif isinstance(template, str) and template.startswith("$") and _ROLE.fullmatch(template[1:]):
        yield template[1:]


@dataclass(frozen=True)
class _Index:
    """Look-ups derived from an action library."""

    verbs: dict[str, list[tuple[tuple[str, ...], str]]]
    heads: frozenset[str]
    polite: tuple[str, ...]
    polite_by_first: dict[str, tuple[str, ...]]
    preconditions: dict[str, tuple[PreconditionSpec, ...]]
    respell: re.Pattern[str] | None


class ActionLibrary(_Spec):
    """Every action, global preconditions and statements of need."""

    version: int = 1
    actions: dict[str, ActionSpec]
    needs: dict[str, NeedSpec] = Field(default_factory=dict)
    multi_user: PreconditionSpec | None = None
    """Applied to every action when other people have made requests."""
    polite: tuple[str, ...] = ()
    """Politeness and indirect-request prefixes stripped before parsing."""
    respellings: dict[str, str] = Field(default_factory=dict)
    """Informal spellings and run-together words read as the words they stand for ("gimme" →
    "give me", "cud" → "could"), whole words only, before anything else is parsed."""
    hazards: tuple[HazardSpec, ...] = ()
    """Hazard rules, each added to the preconditions of the actions it names."""
    settings: dict[str, SettingSpec] = Field(default_factory=dict)
    """Device settings that ``value`` roles set."""

    def model_post_init(self, _context: Any, /) -> None:
        for hazard in self.hazards:
            for action in hazard.actions:
                if action not in self.actions:
                    raise ValueError(f"hazard {hazard.id!r} names an unknown action {action!r}")
        for name, spec in self.actions.items():
            if spec.negation is not None and spec.negation not in self.actions:
                raise ValueError(f"action {name!r} names an unknown negation {spec.negation!r}")

    @cached_property
    def _index(self) -> _Index:
        # Plain attributes once built: a pydantic model's private attributes are slow to read,
        # and the parser reads these on every word.
        verbs: dict[str, list[tuple[tuple[str, ...], str]]] = {}
        # Verb phrases by their first word, longest first, so parsing looks at few phrases.
        for name, spec in self.actions.items():
            for phrase in spec.verbs:
                tokens = tuple(phrase.split())
                verbs.setdefault(tokens[0], []).append((tokens, name))
        for phrases in verbs.values():
            phrases.sort(key=lambda item: -len(item[0]))
        return _Index(
            verbs=verbs,
            heads=frozenset(verbs),
            polite=tuple(sorted(self.polite, key=len, reverse=True)),
            polite_by_first=_by_first_word(sorted(self.polite, key=len, reverse=True)),
            preconditions={
                name: spec.preconditions + tuple(h for h in self.hazards if name in h.actions)
                for name, spec in self.actions.items()
            },
            respell=re.compile(
                r"\b(?:"
                + "|".join(map(re.escape, sorted(self.respellings, key=len)[::-1]))
                + r")\b"
            )
            if self.respellings
            else None,
        )

    def respell(self, text: str) -> str:
        """``text`` (lower case) with informal spellings replaced by the words they stand for."""
        pattern = self._index.respell
        if pattern is None:
            return text
        return pattern.sub(lambda m: self.respellings[m.group(0)], text)

    def preconditions(self, action: str) -> tuple[PreconditionSpec, ...]:
        """The action's own preconditions, then the hazard rules that name it."""
        return self._index.preconditions[action]

    def verb_phrases(self, head: str) -> list[tuple[tuple[str, ...], str]]:
        """``(tokens, action)`` for every verb phrase starting with ``head``, longest first."""
        return self._index.verbs.get(head, [])

    def verb_heads(self) -> frozenset[str]:
        """Every word a verb phrase can start with."""
        return self._index.heads

    def polite_prefixes(self, first: str | None = None) -> tuple[str, ...]:
        """The politeness prefixes, longest first; only those whose first word is ``first``
        when it is given (a text can only start with those)."""
        if first is None:
            return self._index.polite
        return self._index.polite_by_first.get(first, ())

    def extend(
        self,
        actions: dict[str, ActionSpec | dict[str, Any]] | None = None,
        hazards: list[HazardSpec | dict[str, Any]] | None = None,
    ) -> ActionLibrary:
        """A new library with these actions added or replaced and these hazard rules added (a
        rule with the id of an existing one replaces it)."""
        merged: dict[str, Any] = dict(self.actions)
        for name, spec in (actions or {}).items():
            merged[name] = spec if isinstance(spec, ActionSpec) else ActionSpec.model_validate(spec)
        added = [
            h if isinstance(h, HazardSpec) else HazardSpec.model_validate(h) for h in hazards or []
        ]
        ids = {h.id for h in added}
        return ActionLibrary(
            version=self.version,
            actions=merged,
            needs=self.needs,
            multi_user=self.multi_user,
            polite=self.polite,
            respellings=self.respellings,
            hazards=tuple(h for h in self.hazards if h.id not in ids) + tuple(added),
            settings=self.settings,
        )


@cache
def load_library() -> ActionLibrary:
    """The bundled action library with its hazard rules (``hazards.json``) and device settings
    (``devices.json``), cached and immutable."""
    data = resources.files("wsm").joinpath("data")
    library = json.loads(data.joinpath("actions.json").read_text(encoding="utf-8"))
    hazards = json.loads(data.joinpath("hazards.json").read_text(encoding="utf-8"))
    devices = json.loads(data.joinpath("devices.json").read_text(encoding="utf-8"))
    library["hazards"] = hazards["hazards"]
    library["settings"] = devices["settings"]
    return ActionLibrary.model_validate(library)


def _attributes_in(template: Any) -> set[str]:
    """Every attribute a predicate template reads (``attribute`` fields and compared pairs)."""
    if isinstance(template, dict):
        found = {str(template["attribute"])} if "attribute" in template else set()
        for key in ("left", "right"):
            if isinstance(template.get(key), list | tuple) and len(template[key]) == 2:
                found.add(str(template[key][1]))
        for value in template.values():
            found |= _attributes_in(value)
        return found
    if isinstance(template, list):
        return {a for item in template for a in _attributes_in(item)}
    return set()
