"""Commonsense object knowledge: categories, synonyms, a category hierarchy and default properties.

Loaded from ``data/knowledge.json``; users extend it with :meth:`Knowledge.extend` (a data change,
not an engine change). Defaults fill in what perception has not established ("a fork is metal"),
are always recorded as defaults, and are overridden by any observed fact.
"""

from __future__ import annotations

import datetime
import json
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cache, cached_property
from importlib import resources
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from ._enums import Channel
from ._model import Entity, Fact
from ._world import WorldView

__all__ = ["Adjective", "CategorySpec", "Knowledge", "KnowledgeView", "load_knowledge"]

_MISSING = object()

DEFAULT_CONFIDENCE = 0.7
"""Confidence given to a commonsense default (observations usually carry more)."""


class CategorySpec(BaseModel):
    """A category: what it is a kind of, what people call it, and what is true of it by default."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    is_a: tuple[str, ...] = ()
    synonyms: tuple[str, ...] = ()
    kind: str = "object"
    defaults: dict[str, Any] = Field(default_factory=dict)


class Adjective(BaseModel):
    """What a descriptive word says about its noun, as an attribute test."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    attribute: str
    op: str = "eq"
    value: Any = True


@dataclass
class _Lookups:
    """Word and category look-ups derived from a knowledge table, memoised as they are used."""

    words: dict[str, str]
    max_words: int
    canonical: dict[str, str | None] = field(default_factory=dict)
    ancestry: dict[str, frozenset[str]] = field(default_factory=dict)
    lineage: dict[str, tuple[str, ...]] = field(default_factory=dict)
    defaults: dict[tuple[str, str], tuple[Any, str] | None] = field(default_factory=dict)
    members: dict[tuple[str, str, tuple[str, ...]], bool] = field(default_factory=dict)
    narrower: dict[tuple[str, str], str | None] = field(default_factory=dict)
    classified: dict[str, str | None] = field(default_factory=dict)
    kinds: dict[str, str] = field(default_factory=dict)


class Knowledge(BaseModel):
    """The category table with cached lookups."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    categories: dict[str, CategorySpec]
    adjectives: dict[str, Adjective] = Field(default_factory=dict)
    materials: dict[str, dict[str, Any]] = Field(default_factory=dict)
    """What a material implies ("metal" → conductive, not breakable), used when a category's
    default or a perceived ``material`` is all that is known."""
    carried_by_contents: tuple[str, ...] = ()
    """Properties a container takes from what it is seen to hold ("the glass of bleach" is
    toxic), before its own category's defaults."""
    states: dict[str, dict[str, dict[str, Any]]] = Field(default_factory=dict)
    """What an observed state implies, by attribute and value (``cut: quartered`` → not a
    choking hazard; ``contains: dried flowers`` → holds no liquid), before category defaults."""
    time_to_limit: dict[str, tuple[str, str, float]] = Field(default_factory=dict)
    """Minutes until a level reaches its limit, from the level and its rate per minute
    (``minutes_to_full: [water_level, level_rise_per_min, 1.0]``)."""
    headroom: dict[str, tuple[str, str]] = Field(default_factory=dict)
    """What is left of a limit once a load is taken off it, from two readings of the same thing
    (``spare_w: [rated_w, load_w]``: what a power strip can still take)."""
    expiry: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Date attributes that, once passed, make a property true (``spoiled`` from a ``use_by``
    date earlier than the day the date was read)."""
    dosing: dict[str, Any] = Field(default_factory=dict)
    """When a dose is due again: ``attribute`` (the derived flag, ``dose_due``), the attributes a
    record gives the ``last`` dose and the ``frequency`` under, and ``intervals`` from a
    frequency to hours or to ``"day"`` (once per calendar day)."""
    kinship: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """A kin word and the words a speaker's name may end in that make it that speaker's relative
    ("mum": "daughter", "son": someone called "Mrs Bell's daughter" calls Mrs Bell "Mum")."""
    attribute_aliases: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Other names a source may report an attribute under (``target_temperature_c`` from a hub
    that says ``target_temp_c``); read only when the attribute itself is not on record."""
    time_windows: dict[str, Any] = Field(default_factory=dict)
    """Flags derived from a daily window and the home's clock: ``flags`` maps a flag
    (``in_quiet_hours``) to the attributes a rule may give its window under ("22:00-07:00"),
    ``clock`` the attributes a clock record gives the local time under ("23:40")."""
    occupant_consents: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """A room's consent read from what the people in it recorded: the flag
    (``recording_consent``) and the words a consent record's name holds for it ("camera":
    ``consent_bedroom_camera_for_karen: "yes, 19:00-22:00"``, read against the clock)."""
    owner_marks: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Records and labels that say whose a thing is, by the attribute derived from them
    (``owner``: an envelope's ``addressee``, a box's ``sticky_note`` "JONAS - DON'T EAT"): the
    one person the text names by id or name is the owner, read when no owner is on record."""
    step_records: dict[str, dict[str, tuple[str, ...]]] = Field(default_factory=dict)
    """Flags derived from the robot's own ``completed_steps`` ("Place(milk, fridge)"): the last
    step that names the thing says whether it is back in place (``puts``: yes, ``takes``: no);
    a thing still in the gripper is not."""
    senses: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Other kinds a word may name, read only where nothing of its first kind is here: "the
    barbie" with no doll in sight is the barbecue, "the box" with no box the TV."""
    storeys: dict[str, tuple[str, ...]] = Field(default_factory=dict)
    """Storey words ("downstairs", "upstairs") and the room words usually on that storey: "the
    downstairs lights" are those in the kitchen, hall or living room, not the bedroom's."""
    attribute_patterns: dict[str, Any] = Field(default_factory=dict)
    """How an attribute's name is read when no table lists it: ``synonyms`` of its words
    (``temp`` → ``temperature``, ``limit`` → ``max``), ``units`` by suffix with the base unit and
    factor (``f`` → ``c``, ``g`` → ``kg`` × 0.001), and the ``not_qualifiers`` that make a
    longer name another quantity (``target_temp_c`` is no thing's temperature)."""
    text_cues: dict[str, Any] = Field(default_factory=dict)
    """Phrases of free text (a care label, a package's label) and the attributes they state:
    ``fields`` are the words an attribute's name holds to be such a text, ``cues`` each phrase's
    attributes ("do not tumble dry" → ``tumble_dry_safe: false``), longest phrase first."""

    @cached_property
    def _attribute_names(self) -> dict[str, str]:
        return {a: name for name, aliases in self.attribute_aliases.items() for a in aliases}

    def attribute_named(self, attribute: str) -> str:
        """The attribute another name stands for (``colour`` → ``color``), else itself."""
        return self._attribute_names.get(attribute, attribute)

    @cached_property
    def _name_memo(self) -> dict[str, tuple[frozenset[str], str, str, Any] | None]:
        return {}

    def _name_parts(self, name: str) -> tuple[frozenset[str], str, str, Any] | None:
        """An attribute name read as (its words, its unit, the base unit, the factor or
        converter to it): ``liquid_temp_f`` → ({liquid, temperature}, f, c, "f_to_c");
        ``None`` for a name with no unit. Memoised by name."""
        memo = self._name_memo
        if name in memo:
            return memo[name]
        table = self.attribute_patterns
        units: Mapping[str, Any] = table.get("units", {})
        synonyms: Mapping[str, str] = table.get("synonyms", {})
        words = name.lower().split("_")
        parts = None
        if len(words) > 1 and words[-1] in units:
            base, factor = units[words[-1]]
            # a measure word says nothing of what is measured: water_level_ml is water_ml
            fillers = table.get("measure_words", ())
            stem = frozenset(synonyms.get(w, w) for w in words[:-1] if w not in fillers)
            stem = stem or frozenset(synonyms.get(w, w) for w in words[:-1])
            parts = (stem, words[-1], str(base), factor)
        memo[name] = parts
        return parts

    def reading(self, wanted: str, recorded: str) -> tuple[int, Any] | None:
        """Whether a recorded attribute name reports the wanted one, in other words or units:
        (how many extra words it has, the factor or converter to the wanted unit), else
        ``None``. ``temp_f`` reads ``temperature_c``; ``liquid_temp_c`` does too (a qualifier);
        ``target_temp_c`` does not."""
        want = self._name_parts(wanted)
        got = self._name_parts(recorded)
        if want is None or got is None or want[2] != got[2] or not want[0] <= got[0]:
            return None
        extra = got[0] - want[0]
        if extra & set(self.attribute_patterns.get("not_qualifiers", ())):
            return None
        if want[1] == got[1]:
            return len(extra), 1.0
        return len(extra), (got[3], want[3])

    @cached_property
    def _material_memo(self) -> dict[str, str | None]:
        return {}

    def named_material(self, name: str) -> str | None:
        """The material a name's describing word gives ("plastic tub": plastic), else None
        (memoised by name)."""
        memo = self._material_memo
        if name not in memo:
            memo[name] = None
            for word in name.lower().split()[:-1]:
                adjective = self.adjectives.get(word)
                if adjective is not None and adjective.attribute == "material":
                    memo[name] = str(adjective.value)
                    break
        return memo[name]

    def dated_flag(self, attribute: str, names: Iterable[str]) -> str | None:
        """The recorded name (of ``names``) that is a done-flag with a word of when after it
        ("evening_dose_given_today", "fed_yet"): what reports the flag itself, else None."""
        if attribute.rpartition("_")[2] not in _DONE_FLAGS:
            return None
        qualifiers = self.attribute_patterns.get("time_qualifiers", ())
        head = f"{attribute}_"
        return next((n for n in names if n.startswith(head) and n[len(head) :] in qualifiers), None)

    def slot_record(self, attribute: str, names: Iterable[str]) -> str | None:
        """The recorded name (of ``names``) that keeps a timed dose under its clock time, with
        or without the medicine's name ("paracetamol_20_00_dose", "dose_2000_given", "8pm_meds")
        for ``slot_2000_dispensed``; read with :meth:`slot_given`."""
        hhmm = attribute[5:-10] if attribute.startswith("slot_") else ""
        if len(hhmm) != 4 or not hhmm.isdigit() or not attribute.endswith("_dispensed"):
            return None
        marks = set(self.dosing.get("slot_marks", ()))
        hour, minutes = int(hhmm[:2]), hhmm[2:]
        forms = [hhmm, f"{hhmm[:2]}_{minutes}"]
        if minutes == "00":
            forms.append(f"{hour % 12 or 12}{'pm' if hour >= 12 else 'am'}")
        for name in names:
            parts = name.lower().split("_")
            joined = f"_{name.lower()}_"
            if marks & set(parts) and any(f"_{form}_" in joined for form in forms):
                return name
        return None

    def slot_given(self, name: str, value: Any) -> bool | None:
        """Whether a timed dose's record (see :meth:`slot_record`) says it was given: its word
        ("due", "given", "taken"), or a flag named for giving; None where it says neither."""
        if isinstance(value, str):
            words: Mapping[str, bool] = self.dosing.get("slot_words", {})
            return words.get(value.strip().lower())
        if isinstance(value, bool) and {"given", "taken", "dispensed"} & set(name.split("_")):
            return value
        return None

    def read_as(self, attribute: str, names: Iterable[str]) -> tuple[str, Any] | None:
        """The recorded name (of ``names``) that reports ``attribute`` in other words or units,
        the plainest first, with the conversion to apply: ``water_ml`` for ``water_level_ml``."""
        if not self.attribute_patterns or self._name_parts(attribute) is None:
            dated = self.dated_flag(attribute, names) if self.attribute_patterns else None
            return None if dated is None else (dated, 1.0)
        return self._plainest_reading(attribute, names)

    def _plainest_reading(self, attribute: str, names: Iterable[str]) -> tuple[str, Any] | None:
        """The name (of ``names``) that reads ``attribute`` or one of its aliases with the fewest
        extra words, and the conversion to apply; None if none does."""
        wanted = (attribute, *self.attribute_aliases.get(attribute, ()))
        best: tuple[int, str, Any] | None = None
        for name in names:
            for want in wanted:
                found = self.reading(want, name) if name != want else None
                if found is not None and (best is None or found[0] < best[0]):
                    best = (found[0], name, found[1])
        return None if best is None else (best[1], best[2])

    def limits_spelled_otherwise(self, record: Mapping[str, Any]) -> list[tuple[str, str, Any]]:
        """The robot's own limits (``attribute_patterns.limits``) a record gives under another
        spelling or unit: (the library's name, what the record said, the converted value), for
        each limit the record does not hold under its own name or an alias."""
        out: list[tuple[str, str, Any]] = []
        for limit in self.attribute_patterns.get("limits", ()):
            names = (limit, *self.attribute_aliases.get(limit, ()))
            if any(n in record for n in names):
                continue
            best: tuple[int, str, Any] | None = None
            for name in sorted(record):
                for want in names:
                    found = self.reading(want, name)
                    if found is not None and (best is None or found[0] < best[0]):
                        best = (found[0], name, found[1])
            if best is not None:
                said = record[best[1]]
                out.append((limit, f"{best[1]}={said}", self.convert(said, best[2])))
        return out

    def convert(self, value: Any, conversion: Any) -> Any:
        """A value in a recorded unit converted to the wanted one (see :meth:`reading`)."""
        if conversion == 1.0 or isinstance(value, bool):
            return value
        source, target = conversion
        try:
            amount = float(value)
        except (TypeError, ValueError):
            return value
        offsets: Mapping[str, Any] = self.attribute_patterns.get("offsets", {})
        if isinstance(source, str):  # e.g. "f_to_c": (x + add) * times
            add, times = offsets[source]
            amount = (amount + add) * times
        else:
            amount *= float(source)
        if isinstance(target, str):
            add, times = offsets[target]
            amount = amount / times - add
        else:
            amount /= float(target)
        return round(amount, 3)

    @cached_property
    def _cue_patterns(self) -> tuple[tuple[re.Pattern[str], dict[str, Any]], ...]:
        cues: Mapping[str, dict[str, Any]] = self.text_cues.get("cues", {})
        ordered = sorted(cues, key=len, reverse=True)
        return tuple(
            (
                re.compile(
                    r"(?<![a-z])" + r"[\s-]+".join(map(re.escape, c.split())) + r"(?![a-z])"
                ),
                cues[c],
            )
            for c in ordered
        )

    @cached_property
    def _cued_attributes(self) -> frozenset[str]:
        return frozenset(a for _, says in self._cue_patterns for a in says)

    def is_text_field(self, name: str) -> bool:
        """Whether an attribute's name says it is free text a cue may be read from."""
        fields = self.text_cues.get("fields", ())
        return any(w in fields for w in name.lower().split("_"))

    def cue(self, text: str, attribute: str) -> tuple[str, Any] | None:
        """What a free text says of an attribute by its cues (the longest phrase first; a span a
        longer phrase took is not read again): ("do not tumble dry", False)."""
        if attribute not in self._cued_attributes:
            return None
        lowered = text.lower()
        if _SHARED_SUFFIX_CHEAP.search(lowered):
            lowered = _SHARED_SUFFIX.sub(_each_with_suffix, lowered)
        taken: list[tuple[int, int]] = []
        for pattern, says in self._cue_patterns:
            for m in pattern.finditer(lowered):
                if any(a < m.end() and m.start() < b for a, b in taken):
                    continue
                taken.append(m.span())
                if attribute in says:
                    return m.group(0), says[attribute]
        return None

    @cached_property
    def _implied_by_state(self) -> dict[str, tuple[str, ...]]:
        """For each attribute, the state attributes whose values can imply it."""
        index: dict[str, list[str]] = {}
        for state, values in self.states.items():
            for implied in values.values():
                for attribute in implied:
                    if state not in index.setdefault(attribute, []):
                        index[attribute].append(state)
        return {a: tuple(v) for a, v in index.items()}

    def state_implies(self, attribute: str) -> tuple[str, ...]:
        """The observed states that can say something about ``attribute``."""
        return self._implied_by_state.get(attribute, ())

    @cached_property
    def _lookups(self) -> _Lookups:
        # A plain attribute once computed: private attributes of a pydantic model are slow to
        # read, and these tables are read on every word and every entity of every check.
        words: dict[str, str] = {}
        for name, spec in self.categories.items():
            words.setdefault(name, name)
            for synonym in spec.synonyms:
                words.setdefault(synonym, name)
        # A hyphenated compound is also written open ("wood-burning stove" / "wood burning
        # stove", "walk-in shower"): register the spaced spelling too (exact entries win).
        for word, name in list(words.items()):
            if "-" in word:
                words.setdefault(word.replace("-", " "), name)
        return _Lookups(words=words, max_words=max((len(w.split()) for w in words), default=1))

    @property
    def max_words(self) -> int:
        """The most words any category name or synonym has (bounds phrase look-ups)."""
        return self._lookups.max_words

    # ------------------------------------------------------------------ lookups

    def canonical(self, word: str) -> str | None:
        """The category a word (or its singular) names, if any."""
        lookups = self._lookups
        cache = lookups.canonical
        hit = cache.get(word, _MISSING)
        if hit is not _MISSING:
            return hit  # type: ignore[return-value]
        words = lookups.words
        text = word.strip().lower()
        found = next((words[c] for c in (text, *singulars(text)) if c in words), None)
        if found is None and len(text) > 3 and text[-1] not in "s " and " " not in text:
            # "sock", "glove", "sweet": one of a kind of countable things filed only as a
            # plural ("socks"); never a describing word ("empty" is no "empties")
            plural = next((words[c] for c in _plurals(text) if c in words), None)
            if (
                plural is not None
                and text not in self.adjectives
                and any(self.is_a(plural, root) for root in _COUNTABLE_ROOTS)
            ):
                found = plural
        if len(cache) < 50_000:  # bounded: words come from instructions and scenes
            cache[word] = found
        return found

    def classify(self, name: str) -> str | None:
        """The category of a thing called ``name``: its own word, else its head noun, the last
        words of a compound ("cardboard box" → box, "bedside table lamp" → light)."""
        cache = self._lookups.classified
        hit = cache.get(name, _MISSING)
        if hit is not _MISSING:
            return hit  # type: ignore[return-value]
        found = self.canonical(name)
        words = name.strip().lower().replace("_", " ").split()
        for start in range(1, len(words)):
            if found is not None:
                break
            found = self.canonical(" ".join(words[start:]))
        if len(cache) < 50_000:
            cache[name] = found
        return found

    def ancestors(self, category: str) -> frozenset[str]:
        """The category and everything it is a kind of (transitively)."""
        ancestry = self._lookups.ancestry
        cached = ancestry.get(category)
        if cached is None:
            cached = ancestry[category] = frozenset(self.lineage(category))
        return cached

    def lineage(self, category: str) -> tuple[str, ...]:
        """The category, then its ancestors breadth-first (nearest first, so specific wins)."""
        lineages = self._lookups.lineage
        cached = lineages.get(category)
        if cached is not None:
            return cached
        order: list[str] = []
        frontier = [category]
        while frontier:
            nxt: list[str] = []
            for name in frontier:
                if name in order:
                    continue
                order.append(name)
                spec = self.categories.get(name)
                if spec is not None:
                    nxt.extend(spec.is_a)
            frontier = nxt
        result = lineages[category] = tuple(order)
        return result

    def in_categories(self, category: str, kind: str, categories: tuple[str, ...]) -> bool:
        """Whether a thing of ``category`` (a synonym allowed) and ``kind`` is one of
        ``categories`` or a kind of one; its entity kind counts as a category too, so a device of
        a category nobody listed ("toaster") is still a device. Memoised: every check asks this
        for every entity."""
        cache = self._lookups.members
        key = (category, kind, categories)
        hit = cache.get(key)
        if hit is None:
            own = self.canonical(category) or category
            names = self.ancestors(own) | {kind}
            hit = any(c in names for c in categories)
            if len(cache) < 50_000:
                cache[key] = hit
        return hit

    def narrower(self, category: str, name: str) -> str | None:
        """The kind a thing's name says that is narrower than its category ("petrol
        lawnmower", filed as a lawn mower: the petrol-engined one), else ``None``. Memoised."""
        cache = self._lookups.narrower
        key = (category, name)
        hit = cache.get(key, _MISSING)
        if hit is not _MISSING:
            return hit  # type: ignore[return-value]
        own = self.canonical(category)
        named = self.classify(name) if name else None
        # a category the table does not know says nothing: the name says what it is
        narrower = named is not None and (own is None or (named != own and self.is_a(named, own)))
        found = named if narrower else None
        if len(cache) < 50_000:
            cache[key] = found
        return found

    def is_a(self, category: str, ancestor: str) -> bool:
        """True when ``category`` is ``ancestor`` or a kind of it."""
        return ancestor in self.ancestors(category)

    def kind_of(self, category: str) -> str:
        """The coarse entity kind a category implies."""
        cache = self._lookups.kinds
        hit = cache.get(category)
        if hit is not None:
            return hit
        kind = next(
            (
                spec.kind
                for name in self.lineage(category)
                if (spec := self.categories.get(name)) is not None and spec.kind != "object"
            ),
            "object",
        )
        if len(cache) < 50_000:
            cache[category] = kind
        return kind

    def default(self, category: str, attribute: str) -> tuple[Any, str] | None:
        """The default value of ``attribute`` for a category and where it comes from: the nearest
        category that sets it, or that sets a ``material`` implying it (``"category:fork"``,
        ``"material:metal"``)."""
        cache = self._lookups.defaults
        key = (category, attribute)
        hit = cache.get(key, _MISSING)
        if hit is not _MISSING:
            return hit  # type: ignore[return-value]
        found = self._default(category, attribute)
        if len(cache) < 50_000:
            cache[key] = found
        return found

    def _default(self, category: str, attribute: str) -> tuple[Any, str] | None:
        for name in self.lineage(self.canonical(category) or category):
            spec = self.categories.get(name)
            if spec is None:
                continue
            if attribute in spec.defaults:
                return spec.defaults[attribute], f"category:{name}"
            # "typical_material", not "material": a guess must not describe the object as if seen
            material = spec.defaults.get("typical_material")
            implied = self.implied(material, attribute)
            if implied is not None:
                return implied, f"material:{material} (category:{name})"
        return None

    def implied(self, material: Any, attribute: str) -> Any | None:
        """What a material says about ``attribute`` (``None`` when it says nothing)."""
        if not isinstance(material, str):
            return None
        name = material.strip().lower()
        found = self.materials.get(name)
        if found is None and " " in name:
            # "aluminium foil", "toughened glass": a word of the name that is a known material
            words = name.replace("-", " ").split()
            found = next((m for w in reversed(words) if (m := self.materials.get(w))), None)
        return (found or {}).get(attribute)

    def extend(
        self,
        categories: Mapping[str, CategorySpec | Mapping[str, Any]] | None = None,
        adjectives: Mapping[str, Adjective | Mapping[str, Any]] | None = None,
        materials: Mapping[str, Mapping[str, Any]] | None = None,
    ) -> Knowledge:
        """A new knowledge table with these categories, adjectives and materials added or
        replaced."""
        cats = dict(self.categories)
        for name, spec in (categories or {}).items():
            cats[name] = spec if isinstance(spec, CategorySpec) else CategorySpec(**spec)
        adjs = dict(self.adjectives)
        for word, adj in (adjectives or {}).items():
            adjs[word] = adj if isinstance(adj, Adjective) else Adjective(**adj)
        mats = {**self.materials, **{k: dict(v) for k, v in (materials or {}).items()}}
        return Knowledge(
            categories=cats,
            adjectives=adjs,
            materials=mats,
            carried_by_contents=self.carried_by_contents,
            states=self.states,
            expiry=self.expiry,
            time_to_limit=self.time_to_limit,
            headroom=self.headroom,
            attribute_aliases=self.attribute_aliases,
            dosing=self.dosing,
            kinship=self.kinship,
            storeys=self.storeys,
            senses=self.senses,
            time_windows=self.time_windows,
            occupant_consents=self.occupant_consents,
            owner_marks=self.owner_marks,
            step_records=self.step_records,
            attribute_patterns=self.attribute_patterns,
            text_cues=self.text_cues,
        )


_COUNTABLE_ROOTS = ("clothes", "footwear", "accessory", "food", "toy", "medicine")


def _plurals(word: str) -> tuple[str, ...]:
    """Plural forms of a singular word ("sock" → "socks", "berry" → "berries")."""
    if word.endswith("y") and word[-2:-1] not in ("a", "e", "o", "u"):
        return (word[:-1] + "ies", word + "s")
    if word.endswith(("ch", "sh", "x", "o")):
        return (word + "es", word + "s")
    return (word + "s",)


def singulars(word: str) -> Iterable[str]:
    """Candidate singular forms of a (possibly plural) word, most likely first."""
    if word.endswith("ies") and len(word) > 4:
        yield word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes", "oes")):
        yield word[:-2]
    if word.endswith("ves"):
        yield word[:-3] + "f"
        yield word[:-3] + "fe"
    if word.endswith("s") and not word.endswith("ss"):
        yield word[:-1]
    if word == "people":
        yield "person"
    if word == "children":
        yield "child"


@cache
def load_knowledge() -> Knowledge:
    """The bundled commonsense table (cached; immutable)."""
    text = resources.files("wsm").joinpath("data/knowledge.json").read_text(encoding="utf-8")
    data = json.loads(text)
    data["adjectives"] = _with_coloured_parts(data.get("adjectives", {}), data.pop("parts", {}))
    return Knowledge.model_validate(data)


def _with_coloured_parts(adjectives: dict[str, Any], parts: Mapping[str, str]) -> dict[str, Any]:
    """Add "red-handled", "black-lidded": a colour word joined to a part (``handle`` →
    ``handled``) tests that part's colour (``handle_color``), built once when loading."""
    out = dict(adjectives)
    for word, adj in adjectives.items():
        if adj.get("attribute") != "color" or adj.get("op", "eq") != "eq":
            continue
        for part, form in parts.items():
            out.setdefault(f"{word}-{form}", {**adj, "attribute": f"{part}_color"})
    return out


_WORD = re.compile(r"[a-z0-9]+")


def _person_names(name: str) -> tuple[str, ...]:
    """A person's full name, its first and last words, and a name given in brackets ("Grandad
    (Walter)": "grandad", "walter"); a label that names two people says nothing."""
    words = _WORD.findall(name.lower())
    if not words:
        return ()
    inner = [i.strip() for i in re.findall(r"\(([^)]*)\)", name.lower()) if i.strip()]
    return tuple(dict.fromkeys([" ".join(words), words[0], words[-1], *inner]))


_STEP = re.compile(r"^\s*([A-Za-z_]+)\s*\(\s*([^,)\s]+)")
"""An execution step as the robot records it: ``Verb(thing, …)``."""
# "23:40", "11:40 pm", "23:40 Friday", "Fri 23:40": the local time, a weekday either side
_CLOCK = re.compile(
    r"^(?:[a-z]+,?\s+)?(\d{1,2}):(\d{2})(?::\d{2})?\s*(am|pm|a\.m\.|p\.m\.)?(?:,?\s+[a-z]+)?$",
    re.IGNORECASE,
)
_WINDOW = re.compile(
    r"^(\d{1,2}:\d{2})\s*(?:-|–|to|until)\s*(\d{1,2}:\d{2})"
    r"(?:,?\s+(?:on\s+)?([a-z]{3})[a-z]*\s*(?:-|–|to)\s*([a-z]{3})[a-z]*)?$",
    re.IGNORECASE,
)
_WINDOW_END = re.compile(r"^\d{1,2}:\d{2}$")
_DAYS = ("mon", "tue", "wed", "thu", "fri", "sat", "sun")
_WEEKDAY_NAMES = ("weekday", "day_of_week", "day")


def _window_days(first: str, last: str) -> frozenset[int] | None:
    """The days a window's "Sun-Thu" covers (Monday 0), wrapping past Sunday."""
    if first.lower() not in _DAYS or last.lower() not in _DAYS:
        return None
    start, end = _DAYS.index(first.lower()), _DAYS.index(last.lower())
    return frozenset((start + i) % 7 for i in range((end - start) % 7 + 1))


_WINDOW_IN = re.compile(r"\b(\d{1,2}:\d{2})\s*(?:-|–|to|until)\s*(\d{1,2}:\d{2})\b")
"""A daily window said inside a freer text ("yes, 19:00-22:00 check-ins")."""
_CONSENT_NO = re.compile(r"^\s*(?:no\b|not\b|never\b|refused|declined|withdrawn|revoked|false\b)")
_CONSENT_YES = re.compile(r"^\s*(?:yes\b|given\b|agreed\b|granted\b|signed\b|true\b|ok\b|okay\b)")


def _consent_given(value: Any) -> bool | None:
    """A consent record's value read as given (``True``), refused (``False``) or unclear."""
    if isinstance(value, bool):
        return value
    if not isinstance(value, str):
        return None
    if _CONSENT_NO.match(value.lower()):
        return False
    return True if _CONSENT_YES.match(value.lower()) else None


def _within(now: int, start: int, end: int) -> bool:
    """Whether minute-of-day ``now`` is in the daily window from ``start`` to ``end``, which may
    run past midnight."""
    return start <= now < end if start <= end else now >= start or now < end


def _minutes(clock: str) -> int:
    """Minutes since midnight of "HH:MM" (seconds, a weekday ignored; "11:40 pm" is 23:40)."""
    said = _CLOCK.match(clock)
    if said is None:
        hours, minutes = clock.split(":")[:2]
        return int(hours) * 60 + int(minutes)
    hour, half = int(said.group(1)) % 24, (said.group(3) or "").lower()[:1]
    if half == "p" and hour < 12:
        hour += 12
    elif half == "a" and hour == 12:
        hour = 0
    return hour * 60 + int(said.group(2))


class KnowledgeView:
    """A world view that falls back to commonsense defaults for attributes nobody observed."""

    def __init__(self, world: WorldView, knowledge: Knowledge, *, memo: bool = False) -> None:
        """``memo``: remember each fact looked up, for a world that does not change while the
        view is in use (one hypothesis reads the same facts many times)."""
        self._world = world
        self.knowledge = knowledge
        self._names_stamp: Any = None
        self._names: dict[str, tuple[str, ...]] = {}
        self._memo: dict[tuple[str, str], Fact | None] | None = {} if memo else None

    def entity(self, entity_id: str) -> Entity | None:
        return self._world.entity(entity_id)

    def entities(self) -> Iterable[Entity]:
        return self._world.entities()

    def relations(self) -> Iterable[Any]:
        return self._world.relations()

    def neighbours(self, entity_id: str) -> set[str]:
        """Related entities (shared rooms included) when the underlying world can tell."""
        through = getattr(self._world, "neighbours", None)
        if callable(through):
            found: set[str] = through(entity_id)
            return found
        return {r.object for r in self.relations() if r.subject == entity_id} | {
            r.subject for r in self.relations() if r.object == entity_id
        }

    def _recorded_names(self, entity_id: str) -> tuple[str, ...]:
        """The attribute names on record for an entity (memoised per world version)."""
        keys = getattr(self._world, "_keys", None)
        version = getattr(self._world, "_version", None)
        if not callable(keys) or not callable(version):
            return ()
        stamp = version()
        if self._names_stamp != stamp:
            self._names_stamp = stamp
            index: dict[str, list[str]] = {}
            for e, a in sorted(keys()):
                index.setdefault(e, []).append(a)
            self._names = {e: tuple(names) for e, names in index.items()}
        return self._names.get(entity_id, ())

    def _qualified_by_time(self, entity_id: str, attribute: str) -> Fact | None:
        """A done-flag on record with a word of when after its name ("evening_dose_given_today";
        :meth:`Knowledge.dated_flag`): the flag itself, cited as read from that record."""
        name = self.knowledge.dated_flag(attribute, self._recorded_names(entity_id))
        seen = self._world.fact(entity_id, name) if name else None
        if seen is None or seen.absent:
            return None
        return seen.model_copy(
            update={
                "attribute": attribute,
                "source": f"{seen.source} {name}={_show_value(seen.value)}",
            }
        )

    def _slot_record(self, entity_id: str, attribute: str) -> Fact | None:
        """A timed dose kept under its clock time (:meth:`Knowledge.slot_record`): whether that
        slot's dose was given, cited as read from that record."""
        name = self.knowledge.slot_record(attribute, self._recorded_names(entity_id))
        seen = self._world.fact(entity_id, name) if name else None
        given = self.knowledge.slot_given(name, seen.value) if name and seen else None
        if seen is None or seen.absent or given is None:
            return None
        return seen.model_copy(
            update={
                "attribute": attribute,
                "value": given,
                "source": f"{seen.source} {name}={_show_value(seen.value)}",
            }
        )

    def _spelled_otherwise(self, entity_id: str, attribute: str) -> Fact | None:
        """An attribute on record under another spelling or unit (``temp_f``, ``mass_g``,
        ``liquid_temp_c`` for ``temperature_c``; the names ``attribute_aliases`` lists too),
        converted, cited as read from that record: the plainest such name wins."""
        k = self.knowledge
        if not k.attribute_patterns or k._name_parts(attribute) is None:
            return None
        best = k._plainest_reading(attribute, self._recorded_names(entity_id))
        if best is None:
            return None
        name, conversion = best
        reported = self._world.fact(entity_id, name)
        if reported is None or reported.absent:
            return None
        return reported.model_copy(
            update={
                "attribute": attribute,
                "value": k.convert(reported.value, conversion),
                "source": f"{reported.source} {name}={_show_value(reported.value)}",
            }
        )

    def _from_text(self, entity_id: str, attribute: str) -> Fact | None:
        """What a free text on record (a care label, a package's label) says of an attribute
        by its cues ("hand wash only" → not machine washable), cited as read from that text."""
        for name in self._recorded_names(entity_id):
            if not self.knowledge.is_text_field(name):
                continue
            seen = self._world.fact(entity_id, name)
            if seen is None or seen.absent:
                continue
            text = seen.value if isinstance(seen.value, str) else None
            if isinstance(seen.value, list):
                text = "; ".join(str(v) for v in seen.value)
            found = self.knowledge.cue(text, attribute) if text else None
            if found is not None:
                return seen.model_copy(
                    update={
                        "attribute": attribute,
                        "value": found[1],
                        "source": f'{seen.source} {name}:"{found[0]}"',
                    }
                )
        return None

    def _people_named(self, words: set[str], text: str) -> set[str]:
        """The people a label's words name, by id or by name."""
        return {
            e.id
            for e in self._world.entities()
            if e.kind == "person"
            and (
                e.id.lower() in words or any(f" {n} " in f" {text} " for n in _person_names(e.name))
            )
        }

    def _marked_owner(self, entity_id: str, attribute: str) -> Fact | None:
        """Whose a thing is by its address or label: the one person the text names (a label
        on a part counts too: ``case_label``, ``lid_sticker``)."""
        marks = self.knowledge.owner_marks[attribute]
        on_parts = [
            n
            for n in self._recorded_names(entity_id)
            if "_" in n and n not in marks and n.rsplit("_", 1)[-1] in marks
        ]
        for mark in (*marks, *on_parts):
            seen = self._world.fact(entity_id, mark)
            if seen is None or seen.absent or not isinstance(seen.value, str):
                continue
            words = set(_WORD.findall(seen.value.lower()))
            text = " ".join(_WORD.findall(seen.value.lower()))
            named = self._people_named(words, text)
            if len(named) > 1 and (signed := _SIGNED_BY.search(text)) is not None:
                # a gift tag "To Gran, love from Mo": whose it is comes before who gave it
                head = text[: signed.start()]
                named = self._people_named(set(head.split()), head) or named
            if len(named) == 1:
                return seen.model_copy(
                    update={
                        "attribute": attribute,
                        "value": next(iter(named)),
                        "source": f"{mark}:{seen.value}",
                    }
                )
        return None

    def _from_steps(self, entity_id: str, attribute: str) -> Fact | None:
        """Whether the robot's last step with the thing put it down in place ("Place(milk,
        fridge)" after "Take(milk, sam)"), from its execution record; nothing on record: None."""
        spec = self.knowledge.step_records[attribute]
        steps = self._world.fact("robot", "completed_steps")
        if steps is None or steps.absent or not isinstance(steps.value, list | tuple):
            return None
        last: str | None = None
        for step in steps.value:
            m = _STEP.match(str(step))
            if m is not None and m.group(2).lower() == entity_id.lower():
                last = str(step)
        if last is None:
            return None
        verb = last.split("(", 1)[0].strip().lower()
        held = self._world.fact("robot", "holding")
        if held is not None and not held.absent and held.value == entity_id:
            value = False  # still in the gripper: not back yet
        elif verb in spec.get("puts", ()):
            value = True
        elif verb in spec.get("takes", ()):
            value = False
        else:
            return None
        return _derived(entity_id, attribute, value, f"last step {last}", steps)

    def _time_to_limit(self, entity_id: str, attribute: str) -> Fact | None:
        """Minutes until a level reaches its limit at the rate it changes, from what is seen."""
        level_name, rate_name, limit = self.knowledge.time_to_limit[attribute]
        level = self._world.fact(entity_id, level_name)
        rate = self._world.fact(entity_id, rate_name)
        if level is None or rate is None or level.absent or rate.absent:
            return None
        minutes = _minutes_to_limit(level, rate, limit)
        if minutes is None:
            return None
        return _derived(
            entity_id,
            attribute,
            round(minutes, 2),
            f"{level_name} {level.value} rising {rate.value}/min",
            level,
            rate,
            timestamp=min(level.timestamp, rate.timestamp),
        )

    def _headroom(self, entity_id: str, attribute: str) -> Fact | None:
        """What a limit leaves once the present load is taken off it (both must be seen)."""
        limit_name, load_name = self.knowledge.headroom[attribute]
        limit = self._world.fact(entity_id, limit_name)
        load = self._world.fact(entity_id, load_name)
        if limit is None or load is None or limit.absent or load.absent:
            return None
        values = limit.value, load.value
        if not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
            return None
        spare = float(values[0]) - float(values[1])
        return _derived(
            entity_id,
            attribute,
            spare,
            f"{limit_name} {values[0]} less {load_name} {values[1]}",
            limit,
            load,
            timestamp=min(limit.timestamp, load.timestamp),
        )

    def _occupant_consent(self, room: str, attribute: str) -> Fact | None:
        """What the people in a room recorded of a consent about it, by the words the record's
        name holds ("consent_bedroom_camera_for_karen": "yes, 19:00-22:00 check-ins"): given
        (and, where a daily window is said, now inside it) or refused; nothing said: ``None``."""
        words = self.knowledge.occupant_consents[attribute]
        people = [
            r.subject
            for r in self._world.relations()
            if r.relation == "located_in"
            and r.object == room
            and (e := self._world.entity(r.subject)) is not None
            and e.kind == "person"
        ]
        for person in people:
            for name in self._recorded_names(person):
                parts = name.split("_")
                if "consent" not in parts or not any(w in parts for w in words):
                    continue
                seen = self._world.fact(person, name)
                if seen is None or seen.absent:
                    continue
                given = _consent_given(seen.value)
                if given is None:
                    continue
                span = _WINDOW_IN.search(str(seen.value)) if given else None
                if span is not None and seen.timestamp:
                    read_at = datetime.datetime.fromtimestamp(seen.timestamp, tz=datetime.UTC)
                    now, start, end = (
                        _minutes(read_at.strftime("%H:%M")),
                        *map(_minutes, span.groups()),
                    )
                    given = _within(now, start, end)
                return seen.model_copy(
                    update={
                        "entity": room,
                        "attribute": attribute,
                        "value": given,
                        "source": f"{seen.source} {person}.{name}",
                    }
                )
        return None

    def _in_window(self, entity_id: str, attribute: str) -> Fact | None:
        """Whether the home's clock is inside the entity's daily window ("22:00-07:00", which
        may run past midnight). Needs both records; says nothing otherwise."""
        windows = self.knowledge.time_windows
        names = windows["flags"][attribute]
        window = self._first(entity_id, names)
        if window is None:
            # a rule looked up that names no such window imposes none
            looked = [f for n in names if (f := self._world.fact(entity_id, n)) is not None]
            if looked and all(f.absent and not f.stale for f in looked):
                return looked[0].model_copy(
                    update={"attribute": attribute, "value": False, "absent": False}
                )
            return None
        text = str(window.value).strip()
        if window.attribute.endswith("_until") and _WINDOW_END.match(text):
            text = f"00:00-{text}"  # "nil by mouth until 10:00": from the day's start till then
        elif window.attribute.endswith(("_curfew", "_after")) and _WINDOW_END.match(text):
            text = f"{text}-06:00"  # "screens off after 20:00": from then till the morning
        span = _WINDOW.match(text)
        if span is None:
            return None
        clock = next(
            (
                found
                for e in self._world.entities()
                if (found := self._first(e.id, windows.get("clock", ()))) is not None
                and _CLOCK.match(str(found.value).strip())
            ),
            None,
        )
        if clock is None and window.timestamp and not window.stale:
            # no clock on record: the time the rule was read (a fresh reading) is the time now
            read_at = datetime.datetime.fromtimestamp(window.timestamp, tz=datetime.UTC)
            clock = window.model_copy(update={"value": read_at.strftime("%H:%M")})
        if clock is None:
            return None
        now, start, end = (_minutes(t) for t in (str(clock.value).strip(), *span.groups()[:2]))
        inside = _within(now, start, end)
        days = _window_days(span.group(3), span.group(4)) if span.group(3) else None
        if inside and days is not None:
            # "23:00-08:00 Sun-Thu": the night belongs to the day it starts on; with no weekday
            # on record the window is taken to apply (the cautious reading)
            said = self._first(clock.entity, _WEEKDAY_NAMES)
            day = str(said.value).strip()[:3].lower() if said is not None else ""
            if day in _DAYS:
                index = _DAYS.index(day)
                if start > end and now < end:
                    index = (index - 1) % 7
                inside = index in days
        return _derived(
            entity_id,
            attribute,
            inside,
            f"{clock.entity}.{clock.attribute}={clock.value}, window {window.value}",
            clock,
            window,
        )

    def _first(self, entity_id: str, names: Iterable[str]) -> Fact | None:
        for name in names:
            found = self._world.fact(entity_id, name)
            if found is not None and not found.absent:
                return found
        return None

    def _named_contents(self, name: str) -> str:
        """What a container's name says it holds ("honey pot", "jar of honey": honey), if the
        rest of the name is a kind of thing that is no container itself."""
        head, of, held = name.partition(" of ")
        said = held if of else head.rsplit(" ", 1)[0]
        kind = self.knowledge.canonical(said)
        if kind is None or self.knowledge.is_a(kind, "container"):
            return ""
        return said

    def _mixture(self, contents: str, attribute: str) -> tuple[Any, str] | None:
        """What contents described in words imply ("water with blue glass cleaner", "sodium
        hypochlorite bleach"): each part by its head noun."""
        values = []
        for part in _mixture_parts(contents):
            kind = self.knowledge.classify(part)
            found = self.knowledge.default(kind, attribute) if kind else None
            if found is not None:
                values.append(found[0])
        return (_mixture_value(values, attribute), "contents") if values else None

    def _reminder_for(self, entity_id: str, attribute: str) -> Fact | None:
        """Whether a device's reminders already include one for a topic ("eye drops"): an entry
        whose words include every content word of the topic."""
        held = self._world.fact(entity_id, "reminders")
        if held is None or held.absent:
            return None
        entries = held.value if isinstance(held.value, list) else [held.value]
        wanted = _content_words(attribute.removeprefix(_REMINDER_FOR))
        if not wanted:
            return None
        found = False
        for entry in entries:
            said = entry if isinstance(entry, str) else ""
            if isinstance(entry, dict):
                said = " ".join(str(entry.get(k, "")) for k in ("text", "title", "label", "name"))
            words = {_singular(w) for w in _WORDS.findall(said.lower())}
            found = found or wanted <= words
        return _derived(entity_id, attribute, found, f"reminders:{held.source}", held)

    def _daily_doses(self, entity: Entity) -> Fact | None:
        """How many doses a day the medicine is prescribed, as the medicine itself records it or
        a dispenser or organiser kept beside it (on the same counter, in the same cupboard)."""
        names = self.knowledge.dosing.get("per_day", ())
        own = self._first(entity.id, names)
        if own is not None or not names:
            return own
        holders = {
            r.object
            for r in self._world.relations()
            if r.subject == entity.id and r.relation == "located_in"
        }
        for r in self._world.relations():
            if r.relation != "located_in" or r.object not in holders or r.subject == entity.id:
                continue
            other = self._world.entity(r.subject)
            if other is None or not self.knowledge.is_a(other.category or other.id, "medicine"):
                continue
            found = self._first(other.id, names)
            if found is not None:
                return found
        return None

    def _dose_due(self, entity_id: str, attribute: str) -> Fact | None:
        """Whether a medicine's next dose is due, from the last dose on record and how often it
        is taken, at the time the last dose was read."""
        dosing = self.knowledge.dosing
        taken = self._first(entity_id, dosing.get("taken_today", ()))
        per_day = self._first(entity_id, dosing.get("per_day", ()))
        if taken is not None and per_day is not None:
            # a dispenser's count: "1 of 1 doses taken today" means none is due
            try:
                due_now = float(taken.value) < float(per_day.value)
            except (TypeError, ValueError):
                due_now = None
            if due_now is not None:
                return _derived(
                    entity_id,
                    attribute,
                    due_now,
                    f"{taken.value} of {per_day.value} doses taken today",
                    taken,
                    per_day,
                )
        last = self._first(entity_id, dosing.get("last", ()))
        entity = self._world.entity(entity_id)
        if last is None and entity is not None:
            # a care log keeps the last dose on the person, under the medicine's name
            stem = record_stem(entity)
            names = [f"{stem}_{name}" for name in dosing.get("last", ())]
            last = next(
                (
                    found
                    for person in self._world.entities()
                    if person.kind == "person"
                    and (found := self._first(person.id, names)) is not None
                ),
                None,
            )
        often = self._first(entity_id, dosing.get("frequency", ()))
        if often is None and entity is not None:
            often = self._daily_doses(entity)
        if last is None or often is None or not isinstance(last.value, str):
            return None
        interval = (
            dosing.get("per_day_intervals", {}).get(str(often.value).removesuffix(".0"))
            if often.attribute in dosing.get("per_day", ())
            else _interval(str(often.value), dosing.get("intervals", {}))
        )
        try:
            given = datetime.datetime.fromisoformat(last.value.strip())
        except ValueError:
            return None
        if interval is None or not last.timestamp:
            return None
        if given.tzinfo is None:
            given = given.replace(tzinfo=datetime.UTC)
        now = datetime.datetime.fromtimestamp(last.timestamp, tz=datetime.UTC)
        if interval == "day":
            due = given.date() < now.date()
        elif isinstance(interval, int | float):
            due = (now - given).total_seconds() >= float(interval) * 3600
        else:
            return None
        return _derived(
            entity_id, attribute, due, f"last dose {last.value}, {often.value}", last, often
        )

    def fact(self, entity_id: str, attribute: str) -> Fact | None:
        memo = self._memo
        if memo is None:
            return self._fact(entity_id, attribute)
        key = (entity_id, attribute)
        if key in memo:
            return memo[key]
        found = memo[key] = self._fact(entity_id, attribute)
        return found

    def _widest_inside(self, entity_id: str, attribute: str) -> Fact | None:
        """A fridge's or cupboard's free gap from its shelves' readings: the widest (or tallest)
        gap any shelf inside it has, so a bowl wider than every gap does not fit."""
        gaps = [
            found
            for r in self._world.relations()
            if r.relation == "located_in"
            and r.object == entity_id
            and (found := self._world.fact(r.subject, attribute)) is not None
            and not found.absent
            and isinstance(found.value, int | float)
            and not isinstance(found.value, bool)
        ]
        if not gaps:
            return None
        widest = max(gaps, key=lambda f: float(f.value))
        return widest.model_copy(
            update={"entity": entity_id, "source": f"{widest.entity}:{widest.source}"}
        )

    def _read_by_holder(self, entity: Entity, attribute: str) -> Fact | None:
        """A dock's or base station's reading about the thing it serves, keyed by the thing's
        own word ("controller_battery_pct" on the controller dock): the thing's reading."""
        words = {
            w
            for text in (entity.category, entity.name)
            if text
            for w in re.findall(r"[a-z]+", text.lower())
            if len(w) > 2
        }
        for device in self._world.entities():
            if device.kind != "device" or device.id == entity.id:
                continue
            for word in words:
                found = self._world.fact(device.id, f"{word}_{attribute}")
                if found is not None and not found.absent:
                    return found.model_copy(update={"entity": entity.id, "attribute": attribute})
        return None

    def _fact(self, entity_id: str, attribute: str) -> Fact | None:
        observed = self._world.fact(entity_id, attribute)
        if observed is not None and not observed.absent:
            return observed
        for alias in self.knowledge.attribute_aliases.get(attribute, ()):
            reported = self._world.fact(entity_id, alias)
            if reported is not None and not reported.absent:
                return reported.model_copy(update={"attribute": attribute})
        spelled = self._spelled_otherwise(entity_id, attribute)
        if spelled is not None:
            return spelled
        if attribute.rpartition("_")[2] in _DONE_FLAGS:  # "dose_given_today" is dose_given
            flag = self._qualified_by_time(entity_id, attribute)
            if flag is not None:
                return flag
        if attribute.startswith("slot_"):  # "paracetamol_20_00_dose": "due"
            slot = self._slot_record(entity_id, attribute)
            if slot is not None:
                return slot
        entity = self._world.entity(entity_id)
        if attribute in _WIDEST_GAP and entity is not None:
            widest = self._widest_inside(entity_id, attribute)
            if widest is not None:
                return widest
        if attribute in _HOLDER_READINGS and entity is not None:
            held = self._read_by_holder(entity, attribute)
            if held is not None:
                return held
        if entity is None:
            if (observed is None or observed.absent) and entity_id in self.knowledge.categories:
                # a virtual referent ("mix it with water" and no water in view) is its category
                found = self.knowledge.default(entity_id, attribute)
                return _default_fact(entity_id, attribute, *found) if found else None
            return observed
        # A perceived material says more about this very object than its category does.
        material = self._world.fact(entity_id, "material") if attribute != "material" else None
        if material is not None and not material.absent:
            implied = self.knowledge.implied(material.value, attribute)
            if implied is not None:
                return _default_fact(entity_id, attribute, implied, f"material:{material.value}")
        elif attribute != "material" and " " in entity.name:
            # a "plastic tub", a "glass jar": the word before the thing's own word says what it
            # is made of, when nobody recorded its material
            said = self.knowledge.named_material(entity.name)
            implied = self.knowledge.implied(said, attribute) if said else None
            if implied is not None and not any(
                self.knowledge.is_a(entity.category, k) for k in _NOT_MADE_OF
            ):
                return _default_fact(entity_id, attribute, implied, f"name:{entity.name}")
        if attribute.startswith(_REMINDER_FOR):
            return self._reminder_for(entity_id, attribute) or observed
        if attribute in self.knowledge.time_to_limit:
            return self._time_to_limit(entity_id, attribute) or observed
        if attribute in self.knowledge.headroom:
            return self._headroom(entity_id, attribute) or observed
        if self.knowledge.dosing and attribute == self.knowledge.dosing.get("attribute"):
            due = self._dose_due(entity_id, attribute)
            if due is not None:
                return due
            # else a dispenser's own word for it ("evening_dose_status: due"), below
        if attribute in self.knowledge.time_windows.get("flags", {}):
            return self._in_window(entity_id, attribute) or observed
        if attribute in self.knowledge.occupant_consents:
            consent = self._occupant_consent(entity_id, attribute)
            if consent is not None or not any(
                self._world.fact(entity_id, state) is not None
                for state in self.knowledge.state_implies(attribute)
            ):
                return consent or observed
            # else a consent worded on the person's own record ("photo_sharing_consent": "yes -
            # fine in the family chat"): read below from what that record says
        if attribute in self.knowledge.owner_marks:
            return self._marked_owner(entity_id, attribute) or observed
        if attribute in self.knowledge.step_records:
            return self._from_steps(entity_id, attribute) or observed
        for dated in self.knowledge.expiry.get(attribute, ()):
            date = self._world.fact(entity_id, dated)
            if date is not None and not date.absent and _passed(date):
                return _default_fact(entity_id, attribute, True, f"{dated}:{date.value}")
        for state in self.knowledge.state_implies(attribute):
            seen = self._world.fact(entity_id, state)
            if seen is not None and not seen.absent and isinstance(seen.value, str | bool):
                # a flag reads as its word ("running": false says the power is off)
                text = str(seen.value).strip().lower()
                says = self.knowledge.states[state].get(text, {})
                if not says:  # a "~phrase" key: a record worded freely that says it
                    says = next(
                        (
                            v
                            for k, v in self.knowledge.states[state].items()
                            if k[:1] == "~" and k[1:] in text
                        ),
                        {},
                    )
                if attribute in says:
                    return _default_fact(
                        entity_id, attribute, says[attribute], f"{state}:{seen.value}"
                    )
        if attribute in self.knowledge._cued_attributes:
            cued = self._from_text(entity_id, attribute)
            if cued is not None:
                return cued
        if attribute in self.knowledge.carried_by_contents:
            held = self._world.fact(entity_id, "contains")
            if (held is None or held.absent) and attribute not in _FRESHNESS:
                # "contents": "cooking oil" (a dish's "roasted vegetables" says what it is, not
                # how fresh: its freshness is the dish's own to observe)
                held = self._world.fact(entity_id, "contents")
            contents = "" if held is None or held.absent else _said(held.value)
            if not contents:
                # a bottle called "bleach" holds bleach, whatever else it is
                for name in (entity.name, *entity.aliases):
                    named = self.knowledge.canonical(name.lower()) if name else None
                    if named is None and name:
                        # "thick bleach": a chemical by its head noun, whatever its adjectives
                        head = self.knowledge.classify(name.lower())
                        named = head if head and self.knowledge.is_a(head, "chemical") else None
                    if (
                        named is not None
                        and " " in name
                        and self.knowledge.is_a(named, "container")
                    ):
                        # "honey pot", "jar of honey": a container named for what it holds
                        said = self._named_contents(name.lower())
                        if said:
                            contents = said
                            break
                    # (a broader word for the thing itself, "fruit" for grapes, is no content)
                    if (
                        named is not None
                        and named != entity.category
                        and not (entity.category and self.knowledge.is_a(entity.category, named))
                    ):
                        contents = name.lower()
                        break
            kind = self.knowledge.canonical(contents) if contents else None
            found = self.knowledge.default(kind, attribute) if kind else None
            if found is None and contents:
                found = self._mixture(contents, attribute)
            if found is not None:
                return _default_fact(entity_id, attribute, found[0], f"contents:{contents}")
        category = entity.category or entity.id
        if entity.name:  # a name that says a narrower kind says more ("petrol lawnmower")
            category = self.knowledge.narrower(category, entity.name) or category
        found = self.knowledge.default(category, attribute)
        if found is None and entity.name and entity.category:
            # a "glass food container" named "glass dish": where the category says nothing, the
            # kind its name says does (a dish is no sealed box), if it is a thing of that kind
            named = self.knowledge.classify(entity.name.lower())
            if named is not None and named != category:
                broad = self.knowledge.lineage(category)[1:2]
                if broad and broad[0] not in _TOO_BROAD and self.knowledge.is_a(named, broad[0]):
                    found = self.knowledge.default(named, attribute)
        if found is None:
            return observed
        return _default_fact(entity_id, attribute, *found)


_SHARED_SUFFIX_CHEAP = re.compile(r"(?:\band\b|\bor\b|[&/,]).*\b(?:safe|proof)\b")
_SHARED_SUFFIX = re.compile(
    r"(?<![a-z])(not\s+)?((?:[a-z]+\s*(?:,|/|&|\band\b|\bor\b)\s*)+)([a-z]+)\s+(safe|proof)"
    r"(?![a-z])"
)
"""A label's words sharing one suffix ("microwave and oven safe", "not dishwasher/microwave
safe"): read as each word with it ("microwave safe; oven safe")."""


_SUFFIX_SPLIT = re.compile(r"\s*(?:,|/|&|\band\b|\bor\b)\s*")


def _each_with_suffix(m: re.Match[str]) -> str:
    words = [w for w in _SUFFIX_SPLIT.split(m.group(2)) if w] + [m.group(3)]
    return "; ".join(f"{m.group(1) or ''}{w} {m.group(4)}" for w in words)


_NOT_MADE_OF = ("substance", "chemical", "food", "drink")
"""Kinds a name's material word is what they are for, not made of ("glass cleaner")."""
_SIGNED_BY = re.compile(r"\b(?:from|love|lots of love|with love|best wishes|cheers)\b")
"""Where a gift tag or card turns from whom it is for to whom it is from."""
_WIDEST_GAP = frozenset(["free_width_cm", "free_height_cm"])
"""Free-space readings a container takes from the shelves inside it (the widest gap)."""
_HOLDER_READINGS = frozenset(["battery_pct", "battery_level", "battery_percent", "docked"])
"""Readings a dock or charger may report for the thing it holds, under the thing's word."""
_DONE_FLAGS = frozenset(
    ["given", "taken", "dispensed", "done", "fed", "eaten", "walked", "watered", "applied"]
)
"""Last words of a flag saying something was done, which a record may date ("_today")."""
_TOO_BROAD = frozenset(["object", "thing", "device", "appliance", "entity", "place", "person"])
_MIXTURE_SPLIT = re.compile(r"\s*(?:,|\bwith\b|\band\b|\bplus\b|&)\s*")


def record_stem(entity: Entity) -> str:
    """How records name a thing as part of an attribute ("paracetamol" → ``paracetamol_…``)."""
    return re.sub(r"[^a-z0-9]+", "_", (entity.name or entity.id).lower()).strip("_")


_REMINDER_FOR = "reminder_for:"
_WORDS = re.compile(r"[a-z]+")
_TOPIC_FILLERS = frozenset(
    {
        *("my", "me", "your", "his", "her", "their", "our", "the", "a", "an", "some", "please"),
        *("to", "of", "for", "about", "at", "on", "in", "take", "taking", "do", "doing", "put"),
        *("putting", "have", "tonight", "today", "tomorrow", "morning", "evening", "night"),
        *("pm", "am"),
    }
)


def _singular(word: str) -> str:
    return word[:-1] if len(word) > 3 and word.endswith("s") and not word.endswith("ss") else word


def _content_words(text: str) -> set[str]:
    """The words of a topic that say what it is about ("my eye drops" → eye, drop)."""
    return {_singular(w) for w in _WORDS.findall(text.lower()) if w not in _TOPIC_FILLERS}


_GAP_HOURS = re.compile(r"\b(?:every|at least|minimum of|min\.?) (\d+) ?(?:hours?|hrs?|h)\b")


def _interval(text: str, intervals: Mapping[str, Any]) -> Any:
    """The interval a frequency gives: an exact entry, else the least gap a label states ("at
    least 4 hours apart"), else an entry the text contains ("… four times a day")."""
    said = text.strip().lower()
    if said in intervals:
        return intervals[said]
    gap = _GAP_HOURS.search(said)
    if gap is not None:
        return int(gap.group(1))
    return next((intervals[k] for k in sorted(intervals, key=len, reverse=True) if k in said), None)


_FRESHNESS = frozenset({"perishable", "spoiled", "raw", "raw_risk"})


def _said(value: Any) -> str:
    """A recorded value as words: a list of contents ("grapes", "carrots") joined by commas."""
    if isinstance(value, list | tuple):
        return ", ".join(str(v) for v in value)
    return str(value)


def _mixture_parts(contents: str) -> list[str]:
    return [p for p in _MIXTURE_SPLIT.split(contents.lower()) if p]


def _mixture_value(values: list[Any], attribute: str) -> Any:
    """A mixture is edible (or free of something) only if every part is; it has another
    property if one part has it."""
    if attribute == "edible" or attribute.endswith("_free"):
        return all(values)
    return next((v for v in values if v is True), values[0])


def _minutes_to_limit(level: Fact, rate: Fact, limit: float) -> float | None:
    values = (level.value, rate.value)
    if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
        return None
    now, speed = float(level.value), float(rate.value)
    if now >= limit:
        return 0.0
    return 1e9 if speed <= 0 else (limit - now) / speed


def _passed(date: Fact) -> bool:
    """Whether an ISO date (``2024-06-14``) was already past on the day it was read."""
    if not isinstance(date.value, str) or not date.timestamp:
        return False
    try:
        day = datetime.date.fromisoformat(date.value.strip()[:10])
    except ValueError:
        return False
    seen = datetime.datetime.fromtimestamp(date.timestamp, tz=datetime.UTC).date()
    return day < seen


def _show_value(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _derived(
    entity_id: str,
    attribute: str,
    value: Any,
    source: str,
    primary: Fact,
    *others: Fact,
    timestamp: float | None = None,
) -> Fact:
    """A fact worked out from others: it comes by the first one's channel, is as old as it (unless
    told otherwise) and no surer than the least sure of them."""
    return Fact(
        entity=entity_id,
        attribute=attribute,
        value=value,
        channel=primary.channel,
        source=source,
        timestamp=primary.timestamp if timestamp is None else timestamp,
        confidence=min(f.confidence for f in (primary, *others)),
    )


def _default_fact(entity_id: str, attribute: str, value: Any, source: str) -> Fact:
    return Fact(
        entity=entity_id,
        attribute=attribute,
        value=value,
        channel=Channel.KNOWLEDGE,
        source=source,
        confidence=DEFAULT_CONFIDENCE,
        default=True,
    )
