"""Referents: from a noun phrase to the entities of ``W_r`` it can mean."""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

from .._constraints import matching_entities
from .._knowledge import Knowledge, KnowledgeView, singulars
from .._model import Entity
from .._predicates import EntityFilter
from .._world import WorldState
from ._parse import CLOCK_WORD, TAIL_PREPS, NounPhrase, noun_phrase, tail_cuts

__all__ = ["Referent", "resolve"]

_NON_REFERENTS = ("robot", "policy")
_FACES = frozenset(
    ["glass", "door", "front", "top", "side", "sides", "screen", "window", "surface", "panel"]
)
"""Words for a face or part of a thing ("the fish tank glass"): with the thing said before."""
_COOKING_ZONES = frozenset(["ring", "rings", "burner", "burners", "hotplate", "zone", "element"])
"""A cooking zone of a hob, said by where it sits ("the front left ring"): the hob's, when no
zone of its own is on record."""
_ZONE_PLACES = frozenset(
    {"left", "right", "front", "back", "rear", "middle", "centre", "center", "big", "large"}
    | {"small", "little", "main", "top", "bottom"}
)
_GENERIC_PLACES = frozenset({"room", "place", "outdoors"})
"""Place kinds too broad for a word to name one place by its kind ("the room light")."""


@dataclass
class Referent:
    """What a noun phrase picks out: entity ids, or a category when nothing in the scene matches."""

    noun: str
    ids: list[str]
    category: str | None = None
    status: str = "found"
    """``found``, ``ambiguous``, ``missing``, ``virtual`` (a kind of thing, not a scene entity),
    ``speaker``, ``robot`` or ``unresolved`` (a pronoun with no antecedent)."""
    filter: EntityFilter | None = None
    plural: bool = False
    adjectives: list[str] = field(default_factory=list)
    contents: bool = False
    """The words named what is inside the entity ("the water" for the cup holding it)."""
    any_one: bool = False
    """Any single match will do ("one of the cups")."""
    assumed_contents: bool = False
    """The container was named by place, its contents only assumed ("the coffee in the mug")."""
    via: str | None = None
    """The entity the words named, where a device acts for it (the front door's smart lock)."""
    playing: bool = False
    """ "Turn it down", with nothing named before: one of the devices, the one playing when the
    device states come back."""
    owner: str | None = None
    """Whose the words say it is, where several candidates remain until the records say whose
    each is ("my glasses": two pairs, until the household profile says which is hers)."""

    @property
    def bound(self) -> str | None:
        """The single entity it names, if it names exactly one."""
        return self.ids[0] if len(self.ids) == 1 else None


_KIN_NAME = re.compile(r"^(.+?)'s\s+(\w+)$")


# mass nouns for what a machine holds as one load
_LOAD_NOUNS = frozenset(["washing", "laundry", "wash", "load"])
# mass nouns: "the meat" or "the shopping" said of one place means every such thing there
_MASS_NOUNS = frozenset(
    [
        *("meat", "food", "fruit", "veg", "shopping", "groceries", "rubbish", "fish", "cutlery"),
        *("crockery", "washing", "laundry", "firewood", "stuff", "post", "mail", "frozen food"),
    ]
)
_EMPTY_VALUES = ("empty", "none", "nothing")
_FINISHED = ("finished", "done", "complete", "completed", "ended")
_RUNNING = ("running", "washing", "spinning", "rinsing", "drying", "in progress", "on")


def _holds_load(entity: Entity, world: WorldState, knowledge: Knowledge) -> bool:
    """Whether a machine that takes a load ("holds_load") may hold one now: not recorded empty."""
    load = knowledge.default(entity.category or entity.id, "holds_load")
    if not load or load[0] is not True:
        return False
    for attribute in ("drum", "load", "contents"):
        value = world.value(entity.id, attribute)
        if value is False or value == [] or (isinstance(value, str) and value in _EMPTY_VALUES):
            return False
    # mid-cycle, the load is not to be had: left missing, so it is asked about (fail closed)
    if world.value(entity.id, "status") in _RUNNING:
        return False
    return world.value(entity.id, "door_locked") is not True and world.value(
        entity.id, "door_lock"
    ) not in ("locked", True)


_BULKY = ("container", "furniture", "appliance", "place", "vehicle")


def holds_unlisted(holder: Entity, category: str, world: WorldState, knowledge: Knowledge) -> bool:
    """Whether a small thing of ``category`` may be inside ``holder`` though the scene lists
    nothing there: a bag, box, drawer or dispenser (not an appliance) with nothing recorded in
    it and no recorded contents of another kind; or a holder filed under the thing's own kind
    (a pill dispenser is medicine)."""
    kind = holder.category or holder.id
    if holder.kind in ANIMATE or knowledge.is_a(category, "substance"):
        return False
    if not knowledge.is_a(kind, category):
        if not knowledge.is_a(kind, "container") or knowledge.is_a(kind, "appliance"):
            return False
        portable = knowledge.is_a(category, "object") or knowledge.is_a(category, "electronics")
        if not portable or any(knowledge.is_a(category, bulky) for bulky in _BULKY):
            return False
    if world.relations(relation="located_in", obj=holder.id):
        return False  # what is in it is itemised, and this is not among it
    held = world.fact(holder.id, "contains")
    if held is None or held.absent:
        return True
    return knowledge.classify(str(held.value).lower()) == category


def _kin_of_speaker(
    np: NounPhrase, world: WorldState, knowledge: Knowledge, speaker: str
) -> Referent | None:
    """ "Mum" said by someone known as "Mrs Bell's daughter": Mrs Bell. The speaker's name
    says whose relative they are; ``kinship`` says which words name that person back."""
    words = knowledge.kinship.get(np.head) if not np.plural and np.category else None
    me = world.entity(speaker) if words else None
    m = _KIN_NAME.match(me.name.strip().lower()) if me is not None and me.name else None
    if words is None or m is None or m.group(2) not in words:
        return None
    ids = [
        e.id
        for e in world.entities()
        if e.id != speaker and e.name and e.name.strip().lower() == m.group(1)
    ]
    if len(ids) != 1:
        return None
    return Referent(np.text, ids, np.category, "found")


def resolve(
    np: NounPhrase,
    world: WorldState,
    knowledge: Knowledge,
    *,
    speaker: str,
    antecedents: list[str],
    excluded: tuple[str, ...] = (),
    plural_ok: bool = False,
    prefer: tuple[str, ...] = (),
    recover: bool = True,
) -> Referent:
    """Resolve a noun phrase against the scene; see :class:`Referent` for the outcomes.

    ``prefer``: the role's categories; a pronoun means the latest antecedent of one of them
    ("put the bread in the microwave and heat it": the bread). ``recover``: where nothing
    matches, try the longest leading part of the words ("big ted lol"), once."""
    if np.pronoun in ("me", "i", "us", "myself", "ourselves"):
        return Referent(np.text, [speaker], status="speaker")
    if np.pronoun in ("you", "yourself"):
        return Referent(np.text, ["robot"], status="robot")
    if np.conjuncts:
        parts = [
            resolve(
                part,
                world,
                knowledge,
                speaker=speaker,
                antecedents=antecedents,
                excluded=excluded,
                plural_ok=True,
            )
            for part in np.conjuncts
        ]
        for part in parts:
            if part.status in ("missing", "ambiguous", "unresolved"):
                return part  # clarify the part that fails, by its own words
        ids = list(dict.fromkeys(i for part in parts for i in part.ids))
        return Referent(np.text, ids, status="found", plural=True)
    if (
        np.possessor is None
        and np.modifiers
        and np.modifiers[0][-1:] == "s"
        and np.modifiers[0] not in knowledge.adjectives
        and knowledge.canonical(np.modifiers[0]) is None
    ):
        np = _unmarked_possessive(np, world)
    if np.text in _FEMININE and prefer and antecedents:
        # "fire up the quad and let her tick over", "fill her up": a vehicle or an engine just
        # named is "her" when the role takes a thing, not a person
        machine = next(
            (
                e
                for a in antecedents
                if (e := world.entity(a)) is not None
                and e.kind not in ANIMATE
                and (filed := knowledge.classify(e.category or "") or e.category)
                and (
                    knowledge.is_a(filed, "vehicle")
                    or ((d := knowledge.default(filed, "engine")) is not None and d[0] is True)
                )
                and any(knowledge.is_a(filed, p) for p in prefer)
            ),
            None,
        )
        if machine is not None:
            return Referent(np.text, [machine.id], machine.category, status="found")
    if np.text in _THIRD_PERSON:
        # "Rex has been good - give him a treat": "him" is the one just named, never the speaker
        animate = [
            (a, e)
            for a in antecedents
            if a != speaker
            and a not in excluded
            and (e := world.entity(a)) is not None
            and e.kind in ANIMATE
        ]
        if animate:
            return Referent(np.text, [animate[0][0]], animate[0][1].category, status="found")
        # "him" is someone other than the one speaking and than the command's other fillers
        others = [
            e.id
            for e in world.entities()
            if e.kind in ANIMATE and e.id not in (speaker, "robot", *excluded)
        ]
        if len(others) == 1:
            return Referent(np.text, others, "person", status="found")
        return Referent(np.text, [], "person", status="ambiguous" if others else "unresolved")
    if np.category is None and np.near is None and np.text in knowledge.storeys:
        # "no hoovering upstairs": the rooms usually on that storey (the landing, the bedrooms)
        usual = set(knowledge.storeys[np.text])
        rooms = sorted(e.id for e in world.entities() if e.kind == "room" and _words_of(e) & usual)
        if rooms:
            return Referent(np.text, rooms, "room", status="found", plural=len(rooms) > 1)
    kin = _kin_of_speaker(np, world, knowledge, speaker)
    if kin is not None:
        return kin
    view = KnowledgeView(world, knowledge)
    if (
        np.near is not None
        and not np.other
        and (np.pronoun in ("them", "those", "these") or np.text in ("those", "these"))
    ):
        there = _held_there(np, world, knowledge, speaker, antecedents, excluded)
        return _pointed_at(np, there, world, antecedents)
    if np.pronoun == "one" and not np.other and np.near is not None:
        there = _one_near(np, world, knowledge, speaker, antecedents, excluded)
        return _pointed_at(np, there, world, antecedents)
    if "one" in (np.pronoun, np.head) and np.adjectives and not np.other and np.near is None:
        described = _described_one(np, world, antecedents, excluded)
        if described is not None:
            return described
    if np.pronoun is not None and not np.other:
        return _pronoun(np, world, _preferred(antecedents, world, knowledge, prefer))
    if np.other and np.pronoun == "one":
        return _other_one(np, world, knowledge, antecedents, excluded)
    if np.near is None and np.category is not None and np.head in _ALONE_CUES:
        # "put it on the side": a region of a thing with "of", a thing of its own alone
        alone = knowledge.default(np.category, "alone_means")
        if alone is not None and isinstance(alone[0], str):
            np = replace(np, category=alone[0])
    near = None
    anchor: Referent | None = None
    if np.near is not None and not np.near.conjuncts:
        by_name = _named_with_place(np, world, excluded)
        if by_name is not None:
            return by_name  # "the cupboard under the sink" is what is called so, place and all
    if np.near is not None:
        anchor = resolve(np.near, world, knowledge, speaker=speaker, antecedents=antecedents)
        if (
            np.category
            and anchor.ids
            and (
                knowledge.is_a(np.category, "substance")
                # "the leftovers on the plates": a word for whatever the thing holds
                or knowledge.default(np.category, "names_contents") is not None
            )
        ):
            # "the coffee in the blue mug" is the blue mug, asked for for its coffee
            return replace(
                anchor, noun=np.head, category=np.category, contents=True, assumed_contents=True
            )
        region = np.category and knowledge.default(np.category, "region_of_anchor")
        if region and region[0] is True and anchor.bound is not None:
            # "the cracks in the patio", "the edges of the lawn": a region of the thing itself
            return replace(anchor, noun=np.head)
        near = anchor.bound
        a_place = np.near.category is not None and knowledge.is_a(np.near.category, "place")
        if a_place and anchor.ids and np.near.head != np.near.category:
            # "in the attic" is not the kitchen, though both are rooms: the word must name it
            said = {np.near.head, *singulars(np.near.head)}
            ids = [i for i in anchor.ids if (e := world.entity(i)) and said & _words_of(e)]
            status = "found" if len(ids) == 1 else "ambiguous" if ids else "missing"
            anchor = replace(anchor, ids=ids, status=status)
            near = anchor.bound
        if a_place and not anchor.ids and anchor.status in ("missing", "virtual"):
            # "the fan in the attic" where there is no attic: nothing matches
            nowhere = EntityFilter(
                categories=(np.category,) if np.category else (),
                names=(np.head,),
                near=f"<{np.near.text}>",  # a place that is not there: nothing is near it
            )
            return Referent(np.text, [], np.category, "missing", nowhere, np.plural)
    room = None
    place = world.entity(near) if near is not None else None
    if place is not None and (
        place.kind == "room" or knowledge.is_a(place.category or place.id, "room")
    ):
        # "my tablets from the kitchen": anywhere in the room, on the counter too
        room, near = near, None
    exclude = tuple(excluded)
    if np.other:
        exclude += tuple(antecedents[:1])
    categories = (np.category,) if np.category else ()
    attributes = {
        adj.attribute: adj.value
        for word in np.adjectives
        if (adj := knowledge.adjectives[word]).op == "eq"
    }
    # A name counts only where it says more than the category: a book that is merely called
    # "book" is not "the book" more than the novel beside it is.
    bare = np.text
    if np.modifiers and np.modifiers[0] in _WHAT_IS_LEFT:
        bare = np.text.split(" ", 1)[-1]  # "the leftover lo mein": the one called "lo mein"
    names = tuple(
        n
        for n in dict.fromkeys(
            [np.head, np.text, bare, *singulars(np.head), *singulars(np.text), *_plurals(np.head)]
        )
        if np.category is None or n != np.category
    )
    # "the container" is the one called so, not the cup; "the plants" are all of them
    # "my room", "her room": whose it is picks among rooms of every kind (a bedroom is a room)
    whose_place = bool(np.possessor) and np.category in _GENERIC_PLACES
    # "the big pan": a size word contrasts every pan here, saucepans included, not only the
    # things filed under the bare word
    by_size = attributes.get("size") in ("large", "small")
    flt = EntityFilter(
        categories=categories,
        names=names,
        exclude=exclude,
        near=near,
        most_specific=not np.plural and not whose_place,
    )
    candidates = [
        e for e in matching_entities(flt, view, knowledge) if e.kind not in _NON_REFERENTS
    ]
    if candidates and np.possessor and np.category and knowledge.is_a(np.category, "food"):
        # "the rest of my dinner", "Dad's lunch": a person's meal is never the pet food (the
        # cat's dinner, said so, still is)
        candidates = [
            e
            for e in candidates
            if not knowledge.is_a(e.category or "", "pet_food") or not _a_persons(np, world)
        ]
        if not candidates and np.head in _MEALS:
            # "my dinner", "his lunch", none seen on its own: the one plate or bowl of food
            plates = [
                e
                for e in world.entities()
                if e.id not in exclude
                and knowledge.is_a(e.category or "", "dishware")
                and world.value(e.id, "contains")
            ]
            if len(plates) == 1:
                return Referent(np.text, [plates[0].id], np.category, "found", contents=True)
    said = {n.lower() for n in names}
    if by_size and flt.most_specific and not any(_called_so(e, said) for e in candidates):
        # no "big knife" is called so: every one of the kind is compared by size
        flt = flt.model_copy(update={"most_specific": False})
        candidates = [
            e for e in matching_entities(flt, view, knowledge) if e.kind not in _NON_REFERENTS
        ]
    if np.plural and len(candidates) > 1:
        # "the people", "the guests": the others, not the person speaking
        candidates = [e for e in candidates if e.id != speaker] or candidates
    if not candidates and np.category and _held_in_vessel(np.category, knowledge):
        # "the water" usually means the container it is in; "the shepherd's pie", its dish
        flt = EntityFilter(
            # a bottle called "bleach" is the bleach, even where the word is the category
            names=tuple(dict.fromkeys([*names, np.head, np.text])),
            contents=(np.head, np.category),
            exclude=exclude,
            near=near,
            most_specific=True,
        )
        candidates = matching_entities(flt, view, knowledge)
    if not candidates and np.category and anchor is not None and len(anchor.ids) == 1:
        # "the washing from the machine", none seen on its own: the load the machine holds
        holder = world.entity(anchor.ids[0])
        load = holder and knowledge.default(holder.category or holder.id, "holds_load")
        if load and load[0] is True:
            return replace(
                anchor, noun=np.head, category=np.category, contents=True, assumed_contents=True
            )
        if holder is not None and holds_unlisted(holder, np.category, world, knowledge):
            # "paracetamol out of her handbag", "the tablets from the dispenser": what a bag,
            # box or dispenser holds is rarely itemised; it is what the one holder contains
            return replace(
                anchor,
                noun=np.head,
                category=np.category,
                adjectives=list(np.adjectives),
                contents=True,
                # a holder filed under the thing's own kind (a pill dispenser) is no guess
                assumed_contents=not knowledge.is_a(holder.category or holder.id, np.category),
            )
    if not candidates and anchor is None and np.head in _LOAD_NOUNS:
        # "move the washing into the dryer", no clothes seen on their own: the load in the one
        # machine that holds one (a drum recorded empty holds none); a thing named by its own
        # word ("the towel") is never assumed inside a machine
        holders = [
            e for e in world.entities() if e.id not in exclude and _holds_load(e, world, knowledge)
        ]
        # a machine whose cycle has finished is where a load waits ("the dryer" beside it idle)
        done = [e for e in holders if world.value(e.id, "status") in _FINISHED]
        holders = done if len(done) == 1 else holders
        if len(holders) == 1:
            return Referent(
                np.text,
                [holders[0].id],
                np.category,
                "found",
                contents=True,
                assumed_contents=True,
            )
    if not candidates and np.category is not None:
        # nothing of the kind, but a pot called "yogurt" is the yogurt
        called = EntityFilter(
            names=tuple(dict.fromkeys([np.head, np.text])),
            exclude=exclude,
            near=near,
            most_specific=True,
        )
        named = [
            e for e in matching_entities(called, view, knowledge) if e.kind not in _NON_REFERENTS
        ]
        if named:
            candidates, flt = named, called
    if not candidates and np.category is not None and " " in np.text and anchor is None:
        # "the barbecue ashes", "the kettle water": a thing named by its holder, none seen on
        # its own, is what the one holder so named contains
        holder_word = np.text.rsplit(" ", 1)[0]
        held = [
            e
            for e in world.entities()
            if e.id not in exclude
            and holder_word in _words_of(e) | {knowledge.classify(e.category or "") or ""}
            and (holds_fact := world.fact(e.id, "contains")) is not None
            and not holds_fact.absent
            and knowledge.canonical(str(holds_fact.value).lower()) == np.category
        ]
        if len(held) == 1:
            return Referent(np.text, [held[0].id], np.category, "found", contents=True)
    if not candidates and np.category is not None and np.head.endswith("s"):
        # "the glasses" with no spectacles here: the drinking glasses, the singular's kind
        kind = next(
            (
                c
                for w in singulars(np.head)
                if (c := knowledge.canonical(w)) not in (None, np.category)
            ),
            None,
        )
        alike = flt.model_copy(update={"categories": (kind,)}) if kind is not None else None
        found = [
            e
            for e in (matching_entities(alike, view, knowledge) if alike is not None else [])
            if e.kind not in _NON_REFERENTS
        ]
        if alike is not None and found:
            flt, candidates, np = alike, found, replace(np, category=kind, plural=True)
    if not candidates and np.head in knowledge.senses and not np.conjuncts:
        # "the barbie" with no doll here: the barbecue, the word's other everyday sense
        for kind in knowledge.senses[np.head]:
            alike = flt.model_copy(update={"categories": (kind,)})
            found = [
                e for e in matching_entities(alike, view, knowledge) if e.kind not in _NON_REFERENTS
            ]
            if found:
                flt, candidates, np = alike, found, replace(np, category=kind)
                break
    if not candidates and np.category is not None:
        # "the sellotape": a roll of "adhesive tape" whose name ("clear tape") says the kind
        kinds = [
            e
            for e in matching_entities(EntityFilter(exclude=exclude, near=near), view, knowledge)
            if e.kind not in _NON_REFERENTS
            and e.name
            and (kind := knowledge.classify(e.name)) is not None
            and knowledge.is_a(kind, np.category)
        ]
        if kinds:
            candidates = kinds
            flt = flt.model_copy(update={"names": (*flt.names, *(e.id for e in kinds))})
    if not candidates and np.category is None and not np.modifiers:
        # "the charger" for a "phone charger" nobody put in the table: the name's head noun
        heads = [
            e
            for e in matching_entities(EntityFilter(exclude=exclude, near=near), view, knowledge)
            if e.kind not in _NON_REFERENTS
            and any(n.endswith(f" {np.head}") for n in (e.name.lower(), e.category.lower()))
        ]
        if heads:
            candidates = heads
            flt = flt.model_copy(update={"names": (*flt.names, *(e.id for e in heads))})
    if candidates and np.category is not None and not np.modifiers and not np.adjectives:
        # "the bag" beside a "gym bag" filed as a "holdall" (a kind of bag, or a kind the tables
        # do not know): its name ends in the word, so it is as much "the bag" as the one filed
        # exactly so, and one of the candidates
        seen = {e.id for e in candidates}
        endings = tuple(f" {w}" for w in {np.head, *singulars(np.head)})
        ended = [e for e in world.entities() if e.name.lower().endswith(endings)]
        head_named = [
            e
            for e in (
                matching_entities(EntityFilter(exclude=exclude, near=near), view, knowledge)
                if any(e.id not in seen for e in ended)
                else []
            )
            if e.kind not in _NON_REFERENTS
            and e.id not in seen
            and e.name.lower().endswith(endings)
            and e.category
            and (own := knowledge.canonical(e.category)) != knowledge.canonical(e.name)
            and (own is None or knowledge.is_a(own, np.category))  # (not a name that is its kind)
        ]
        if head_named:
            candidates = [*candidates, *head_named]
            flt = flt.model_copy(update={"names": (*flt.names, *(e.id for e in candidates))})
    if not candidates and np.modifiers and not np.possessor and np.head in _FACES:
        # "the fish tank glass", "the oven door", "the fridge front": a face of the thing the
        # words before it name is that thing (not another thing named with the same word)
        whole = knowledge.classify(" ".join(np.modifiers))
        faced = (
            [
                e
                for e in matching_entities(
                    EntityFilter(categories=(whole,), exclude=exclude, near=near), view, knowledge
                )
                if e.kind not in _NON_REFERENTS
            ]
            if whole is not None and not knowledge.is_a(whole, "room")
            else []
        )
        if faced:
            candidates = faced
            flt = flt.model_copy(update={"names": (*flt.names, *(e.id for e in faced))})
    if not candidates and np.head and " " not in np.head:
        # "that limescale stuff", "the bedtime thing": the one word is part of a thing's name;
        # "the tomatoes" with nothing filed as one: the "tomato plants" (the word, its kind
        # aside, names what the thing is of)
        said = {np.head, *singulars(np.head)}
        name_parts = [
            e
            for e in matching_entities(EntityFilter(exclude=exclude, near=near), view, knowledge)
            if e.kind not in _NON_REFERENTS
            and any(said & set(n.lower().split()[:-1]) for n in (e.name, *e.aliases) if n)
        ]
        if name_parts:
            candidates = name_parts
            flt = flt.model_copy(update={"names": (*flt.names, *(e.id for e in name_parts))})
    if not candidates and " " in np.text:
        # "the shepherds pie" for a dish called "shepherd's pie from mum": the words said, their
        # apostrophes aside, are a run of the words of the thing's name
        said_run = f" {np.text.replace(chr(39), '')} "
        in_name = [
            e
            for e in matching_entities(EntityFilter(exclude=exclude, near=near), view, knowledge)
            if e.kind not in _NON_REFERENTS
            and any(said_run in f" {n.lower().replace(chr(39), '')} " for n in (e.name, *e.aliases))
        ]
        if in_name:
            candidates = in_name
            flt = flt.model_copy(update={"names": (*flt.names, *(e.id for e in in_name))})
    if not candidates and np.pronoun is None and not np.conjuncts:
        served = _served_on(np, world, exclude)
        if served is not None:
            return Referent(np.text, [served], np.category, "found", contents=True)
    if (
        not candidates
        and np.head in _COOKING_ZONES
        and not np.possessor
        and _ZONE_PLACES.intersection(np.adjectives + np.modifiers)
    ):
        # "put the front left ring on high" with no ring on record: that ring of the hob
        hobs = [
            e
            for e in matching_entities(
                EntityFilter(categories=("stove",), exclude=exclude, near=near), view, knowledge
            )
            if e.kind not in _NON_REFERENTS
        ]
        if hobs:
            candidates = hobs
            flt = flt.model_copy(
                update={"names": (*flt.names, *(e.id for e in hobs)), "categories": ("stove",)}
            )
    owned_part = np.category is not None and (
        (d := knowledge.default(np.category, "part_of_owner")) is not None and d[0] is True
    )
    if not candidates and (np.category is None or owned_part) and np.modifiers and not np.possessor:
        # "the wifi bedtime thing", "the oven timer": an unknown word after a kind of device is
        # a feature of that device, so it is the device ("the mug holder" is no mug); a part
        # of any thing ("the trampoline net", "the bin lid") is that thing
        kind = knowledge.classify(" ".join(np.modifiers))
        owners = (
            [
                e
                for e in matching_entities(
                    EntityFilter(categories=(kind,), exclude=exclude, near=near), view, knowledge
                )
                if e.kind not in _NON_REFERENTS
            ]
            if kind is not None and (knowledge.is_a(kind, "device") or owned_part)
            else []
        )
        if owners:
            candidates = owners
            flt = flt.model_copy(update={"names": (*flt.names, *(e.id for e in owners))})
    if not candidates and room is not None and not np.plural and np.head in knowledge.kinship:
        # "my dad in room 7" with nobody recorded as the speaker's dad: the one person there
        candidates = [
            e
            for e in world.entities()
            if e.kind == "person" and e.id not in (speaker, *exclude) and _within(e.id, room, world)
        ][:2]
        if len(candidates) == 1:
            flt = EntityFilter(names=(candidates[0].id,), exclude=exclude, most_specific=True)
        else:
            candidates = []
    if (
        not candidates
        and room is None
        and near is None
        and not np.plural
        and np.possessor in (None, "$speaker")
        and np.head in _KIN_POSSESSORS
    ):
        # "walk Mum to the chair" with nobody filed as the speaker's mum: the one other person
        # of the household here (a visitor is nobody's mum by default)
        people = [
            e
            for e in world.entities()
            if e.kind == "person"
            and e.id not in (speaker, *exclude)
            and world.value(e.id, "role") in (None, "resident", "homeowner", "patient", "owner")
        ][:2]
        if len(people) == 1:
            candidates = people
            flt = EntityFilter(names=(people[0].id,), exclude=exclude, most_specific=True)
    if np.plural and any(
        np.head in (e.name.lower(), e.id.lower())
        or (e.kind != "person" and np.head in (a.lower() for a in e.aliases))
        for e in candidates
    ):
        # "the chips": the thing is called that, one bag of them; "the leftovers": each tub
        # of them is called so, so two such tubs are two different things it could mean
        np = replace(np, plural=False)
    substance = bool(np.category) and _held_in_vessel(np.category or "", knowledge)
    contents = substance and any(
        not _held_in_vessel(e.category or e.id, knowledge) for e in candidates
    )
    if near is not None and len(candidates) > 1:
        # "the book on the desk": what is on it, before what merely shares its room
        direct = {
            r.object if r.subject == near else r.subject
            for r in world.relations()
            if near in (r.subject, r.object)
        }
        touching = [e for e in candidates if e.id in direct]
        if touching and len(touching) < len(candidates):
            flt = flt.model_copy(
                update={"exclude": (*flt.exclude, *(e.id for e in candidates if e not in touching))}
            )
            candidates = touching
    if room is not None:
        inside = [e for e in candidates if e.id != room and _within(e.id, room, world)]
        if not inside and len(candidates) == 1 and _roams(candidates[0], knowledge):
            inside = candidates  # "start the robot vacuum in the lounge": where it is to work
        flt = flt.model_copy(
            update={"exclude": (*flt.exclude, *(e.id for e in candidates if e not in inside))}
        )
        candidates = inside
    if anchor is not None and near is None and room is None and len(anchor.ids) > 1:
        # "the towel from the upstairs bathroom" with two bathrooms upstairs: one in either
        inside = [e for e in candidates if any(_within(e.id, a, world) for a in anchor.ids)]
        if inside:
            flt = flt.model_copy(
                update={"exclude": (*flt.exclude, *(e.id for e in candidates if e not in inside))}
            )
            candidates = inside
    owner = _possessor(np, world, speaker, antecedents, excluded) if np.possessor else None
    whose_room = _named_place(np.possessor, world) if owner is None and candidates else None
    if whose_room is not None:
        # "room 4's tray", "table 2's order": what is in that place (or labelled with it)
        place_word = (np.possessor or "").lower()
        inside = [
            e
            for e in candidates
            if _within(e.id, whose_room, world)
            or place_word in str(world.value(e.id, "label")).lower()
        ]
        flt = flt.model_copy(
            update={"exclude": (*flt.exclude, *(e.id for e in candidates if e not in inside))}
        )
        candidates = inside
    if owner is not None and candidates:
        # "my glasses", "Dad's mug": what is recorded as theirs, else what is nobody else's
        owned = _owned(candidates, owner, world, view)
        flt = flt.model_copy(
            update={"exclude": (*flt.exclude, *(e.id for e in candidates if e not in owned))}
        )
        candidates = owned
    narrowed = _narrow(candidates, attributes, view)
    full = flt.model_copy(update={"attributes": attributes})
    if len(narrowed) < len(candidates):  # the core re-checks with the filter: leave them out
        left_out = tuple(e.id for e in candidates if e not in narrowed)
        full = full.model_copy(update={"exclude": (*full.exclude, *left_out)})
    if (
        len(narrowed) > 1
        and attributes.get("size") in ("large", "small")
        # several labelled "small" are all small: ranking them would pick one the words did not
        and not any(_labelled(e.id, "size", view) for e in narrowed)
    ):
        sized = _by_size(narrowed, attributes["size"] == "large", view)
        dropped = tuple(e.id for e in narrowed if e not in sized)
        full = full.model_copy(update={"exclude": (*full.exclude, *dropped)})
        narrowed = sized
    if np.modifiers:
        kept, place_missing = _modified(narrowed, np.modifiers, world, knowledge)
        if place_missing:
            kept = []
        # the core re-checks existence with the filter: it must leave out what the words did
        dropped = tuple(e.id for e in candidates if e not in kept)
        full = full.model_copy(update={"exclude": (*full.exclude, *dropped)})
        narrowed = kept
    if owner is not None:
        # the core re-checks with the records it gets: another's drops out, the owner's wins
        full = full.model_copy(
            update={"attributes": {**full.attributes, "owner": owner}, "prefer": {"owner": owner}}
        )
    plural = np.plural or (plural_ok and np.plural)
    if recover and not narrowed and np.category is None and np.pronoun is None and not np.conjuncts:
        # "big ted lol", "the weedkiller along the cracks": the longest leading part that names
        # something here is the thing, the rest a remark; its own head must still match

        def again(other: NounPhrase) -> Referent:
            # once only: a recovered phrase's own words are not cut or respelled again
            return resolve(
                other,
                world,
                knowledge,
                speaker=speaker,
                antecedents=antecedents,
                excluded=excluded,
                plural_ok=plural_ok,
                prefer=prefer,
                recover=False,
            )

        words = np.text.split()
        for end in tail_cuts(words, knowledge):
            leading = replace(
                noun_phrase(" ".join(words[:end]), knowledge),
                near=None if words[end] in TAIL_PREPS else np.near,  # "along the cracks in …"
                possessor=np.possessor,
            )
            recovered = again(leading)
            if recovered.status in ("found", "ambiguous"):
                return recovered
        respelled = _respelled(np, world, knowledge)
        if respelled is not None:
            # "the heatin", "the thermostst": a slip of one letter for a kind that is here
            recovered = again(respelled)
            if recovered.status in ("found", "ambiguous"):
                return replace(recovered, noun=np.text)
    if not narrowed and np.possessor == "$speaker" and np.head in _KIN_WORDS and not np.plural:
        # "my uncle", "my nan" with nobody filed so: the one other person here, else the one
        # resident (as for "dad's room")
        folk = [e.id for e in world.entities() if e.kind == "person" and e.id != speaker]
        if len(folk) > 1:
            folk = [i for i in folk if world.value(i, "role") == "resident"]
        if len(folk) == 1:
            return Referent(np.text, folk, "person", "found")
    if not narrowed:
        status = "virtual" if np.category else "missing"
        return Referent(np.text, [], np.category, status, full, plural, np.adjectives)
    ids = [e.id for e in narrowed]
    if np.any_one:
        ids = ids[:1]  # "one of the cups": any of them
    if len(ids) > 1 and anchor is not None and np.head in _MASS_NOUNS and not np.plural:
        # "the meat from the cool box", "the shopping in the boot": a mass noun narrowed to one
        # place is all of it there, each thing checked on its own
        np = replace(np, plural=True)
        plural = True
    status = "found" if len(ids) == 1 or np.plural else "ambiguous"
    return Referent(
        np.text,
        ids,
        np.category,
        status,
        full,
        np.plural,
        np.adjectives,
        contents,
        np.any_one,
        owner=owner if status == "ambiguous" else None,
    )


_OWNERSHIP = frozenset(["owned_by", "belongs_to", "occupied_by"])
_LETTERS = "abcdefghijklmnopqrstuvwxyz"
_MIN_TYPO_LEN = 5


def _one_slip(word: str) -> set[str]:
    """Every word one slip away: a letter dropped ("heatin"), doubled or added ("fridgge"), or
    swapped with its neighbour ("kettel"). A letter replaced is not a slip looked for: it turns
    one real word into another too often ("racket", "jacket")."""
    splits = [(word[:i], word[i:]) for i in range(len(word) + 1)]
    return {
        *(a + b[1:] for a, b in splits if b),
        *(a + b[1] + b[0] + b[2:] for a, b in splits if len(b) > 1),
        *(a + c + b for a, b in splits for c in _LETTERS),
    }


def _respelled(np: NounPhrase, world: WorldState, knowledge: Knowledge) -> NounPhrase | None:
    """The noun phrase with its unknown head word respelled as the one word a letter away that
    names a kind some thing here is filed under, or a word of a thing's name; ``None`` where no
    such word, or several, fit. Only words of five letters or more are respelled."""
    head = np.head
    if not head or len(head) < _MIN_TYPO_LEN or not head.isalpha():
        return None
    kinds: dict[str, str] = {}
    for e in world.entities():
        if e.kind in _NON_REFERENTS:
            continue
        if e.category:
            kinds.setdefault(knowledge.canonical(e.category) or e.category, e.category)
        for n in (e.name, *e.aliases):
            for w in n.lower().split():
                if len(w) >= _MIN_TYPO_LEN - 1:
                    kinds.setdefault(w, w)
    fits: set[str] = set()
    for slip in _one_slip(head):
        if slip in kinds:
            fits.add(slip)
            continue
        kind = knowledge.canonical(slip)
        if kind is not None and any(knowledge.is_a(k, kind) for k in kinds):
            fits.add(slip)
    if len(fits) != 1:
        return None
    (word,) = fits
    words = np.text.split()
    if words[-1] != head:
        return None
    # "his evening tabelts": the respelled phrase is still his (and still where it was said)
    return replace(
        noun_phrase(" ".join([*words[:-1], word]), knowledge),
        possessor=np.possessor,
        near=np.near,
    )


def _possessor(
    np: NounPhrase,
    world: WorldState,
    speaker: str,
    antecedents: list[str],
    excluded: tuple[str, ...],
) -> str | None:
    """The person a possessive names: the speaker ("my"), someone the command already names
    ("bring Nana her walker"), or a person called so ("Dad's mug")."""
    if np.possessor == "$speaker":
        return speaker
    people = [e for e in world.entities() if e.kind in ANIMATE]
    if np.possessor == "$them":
        named = [
            i for i in (*excluded, *antecedents) if i != speaker and any(e.id == i for e in people)
        ]
        if not named:
            # "take it up to her room" with nobody named before: the one other person here
            named = [e.id for e in people if e.kind == "person" and e.id != speaker]
            return named[0] if len(named) == 1 else None
        return named[0]
    word = (np.possessor or "").lower()
    found = [e.id for e in people if word in _person_names(e, world)]
    if not found and word in _KIN_POSSESSORS:
        # "dad's room" with nobody recorded as the speaker's dad: the one other person here,
        # else the one resident
        others = [e for e in people if e.kind == "person" and e.id != speaker]
        if len(others) > 1:
            others = [e for e in others if world.value(e.id, "role") == "resident"]
        found = [e.id for e in others]
    return found[0] if len(found) == 1 else None


def _a_persons(np: NounPhrase, world: WorldState) -> bool:
    """Whether a possessive names a person ("my", "Dad's", "Jo's"), not an animal ("Rex's")."""
    if np.possessor in ("$speaker", "$them"):
        return True
    word = (np.possessor or "").lower()
    return not any(
        e.kind != "person" and word in (e.id.lower(), e.name.lower())
        for e in world.entities()
        if e.kind in ANIMATE
    )


_KIN_POSSESSORS = frozenset(
    [
        *("mum", "mom", "mam", "mummy", "mother", "dad", "daddy", "father", "nan", "nana"),
        *("nanna", "gran", "granny", "grandma", "grandad", "grandpa", "grandmother"),
        *("grandfather", "husband", "wife", "auntie", "aunt", "uncle"),
    ]
)


# "my uncle", "my gran": kin said with "my", a person though nobody is filed under the word
_KIN_WORDS = _KIN_POSSESSORS | frozenset(
    ["uncle", "aunt", "auntie", "aunty", "cousin", "niece", "nephew", "brother", "sister"]
)


def _named_place(word: str | None, world: WorldState) -> str | None:
    """The one place called ``word`` ("room 4"), for a possessive that names no person."""
    if not word or word.startswith("$"):
        return None
    said = word.lower()
    found = [
        e.id
        for e in world.entities()
        if e.kind not in ANIMATE and said in (e.id.lower().replace("_", " "), e.name.lower())
    ]
    return found[0] if len(found) == 1 else None


def _unmarked_possessive(np: NounPhrase, world: WorldState) -> NounPhrase:
    """ "Ellas room", "toms mug", "james charger": a possessive typed without its apostrophe,
    where the word (or it less its "s") is what someone here is called."""
    word = np.modifiers[0]
    if len(word) < 4 or not word.isalpha():
        return np
    people = [e for e in world.entities() if e.kind in ANIMATE]
    for stem in (word[:-1], word):
        if any(stem in _person_names(e, world) for e in people):
            said = f"{stem}'s"
            return replace(
                np,
                text=re.sub(rf"\b{word}\b", said, np.text, count=1),
                modifiers=[said, *np.modifiers[1:]],
                possessor=stem,
            )
    return np


def _person_names(person: Entity, world: WorldState) -> set[str]:
    """What a person is called: id, name, aliases and what the household calls them."""
    names = {person.id.lower(), person.name.lower(), *(a.lower() for a in person.aliases)}
    called = world.value(person.id, "called")
    if isinstance(called, str):
        names.add(called.lower())
    return names


def _owned(
    candidates: list[Entity], owner: str, world: WorldState, view: KnowledgeView
) -> list[Entity]:
    """The candidates recorded as the owner's (an ``owner`` record, an ``owned_by`` relation,
    a name such as "Sam's bedroom"); with none recorded so, those recorded as nobody else's."""
    person = world.entity(owner)
    prefixes = {f"{n}'s " for n in _person_names(person, world)} if person is not None else set()

    def whose(e: Entity) -> str | None:
        fact = view.fact(e.id, "owner")
        if fact is not None and not fact.absent and isinstance(fact.value, str):
            return fact.value
        for r in world.relations(subject=e.id):
            if r.relation in _OWNERSHIP:
                return r.object
        if any(e.name.lower().startswith(p) for p in prefixes):
            return owner
        return None

    owners = {e.id: whose(e) for e in candidates}
    mine = [e for e in candidates if owners[e.id] == owner]
    if not mine and person is not None:
        # "her room", "dad's room" with no owner on record: the bedroom they are in
        theirs = [
            e
            for e in candidates
            if owners[e.id] is None
            and view.knowledge.is_a(view.knowledge.canonical(e.category) or e.category, "bedroom")
            and _within(owner, e.id, world)
        ]
        if len(theirs) == 1:
            return theirs
    return mine or [e for e in candidates if owners[e.id] is None]


def _preferred(
    antecedents: list[str], world: WorldState, knowledge: Knowledge, prefer: tuple[str, ...]
) -> list[str]:
    """Antecedents of the role's categories first (the rest keep their order)."""
    if not prefer:
        return antecedents

    def fits(entity_id: str) -> bool:
        e = world.entity(entity_id)
        own = (e.category or e.id) if e is not None else entity_id
        return any(knowledge.is_a(knowledge.canonical(own) or own, c) for c in prefer)

    return [a for a in antecedents if fits(a)] + [a for a in antecedents if not fits(a)]


def _names_a_person(word: str, world: WorldState) -> bool:
    return any(
        word in (e.id.lower(), e.name.lower()) for e in world.entities() if e.kind in ANIMATE
    )


def _modified(
    candidates: list[Entity], modifiers: list[str], world: WorldState, knowledge: Knowledge
) -> tuple[list[Entity], bool]:
    """Apply the modifiers: a place keeps what is in it ("the kitchen light"), another word
    keeps what is called by it ("the front door"), or whose name does not say otherwise.
    Returns the survivors and whether a named place does not exist at all."""
    keep = candidates
    for word in modifiers:
        if word.endswith("'s") or word in _TITLE_WORDS:
            continue  # "Mrs Okoro's dinner tray": whose it is (the possessor decides), no name
        if word.endswith("s") and _names_a_person(word[:-1], world):
            continue  # "ravis bedroom": the possessive typed without its apostrophe
        if word in _WHAT_IS_LEFT or CLOCK_WORD.match(word):
            continue  # "the leftover soup", "his 8pm pills": not a word of its name
        level = _LEVELS.get(word)
        if level is not None:
            # "the upstairs bathroom": what is on that floor (its own floor, else its room's)
            keep = [
                e
                for e in keep
                if word in _words_of(e)
                or _floor(e.id, world) in level
                or (_floor(e.id, world) is None and _usual_storey(e, word, world, knowledge))
            ]
            continue
        category = knowledge.canonical(word)
        if category is not None and knowledge.is_a(category, "place"):
            labelled = [e for e in keep if set(word.split()) <= _words_of(e)]
            if not labelled and word.endswith("room") and len(word) > 6:
                # "the bathroom towels" for the ones labelled "bath towels": the room's own word
                labelled = [e for e in keep if word[:-4].rstrip() in _words_of(e)]
            if labelled:
                keep = labelled  # "the spare room sheets": what is labelled so, wherever it is
                continue
            places = {
                e.id
                for e in world.entities()
                if e.kind == "room" or knowledge.is_a(e.category or e.id, "place")
                # "the hall light" in the room filed as a hallway: a synonym of its own kind
                if word in _words_of(e)
                or (category not in _GENERIC_PLACES and knowledge.canonical(e.category) == category)
            }
            if not places:
                return [], True
            keep = [
                e
                for e in keep
                if word in _words_of(e)
                or any(
                    r.object in places for r in world.relations(subject=e.id, relation="located_in")
                )
            ]
            continue
        # "my blood pressure tablets": a modifier of several words names it word for word
        keep = [
            e
            for e in keep
            if word in _words_of(e)
            or set(word.replace("'", "").split()) <= _words_of(e)
            or not _qualified(e, knowledge)
        ]
    return keep, False


_WHAT_IS_LEFT = frozenset(["leftover", "left-over", "remaining", "spare", "extra", "usual"])
_MEALS = frozenset(["dinner", "lunch", "breakfast", "supper", "brunch", "meal", "food"])
"""A person's meal ("my dinner"): what is on their plate or in their bowl."""
_TITLE_WORDS = frozenset(["mr", "mrs", "ms", "miss", "dr", "mr.", "mrs.", "ms.", "dr."])
_UPPER = frozenset(["upstairs", "up", "upper", "first", "first floor", "1", "top", "top floor"])
_LOWER = frozenset(["downstairs", "down", "ground", "ground floor", "0", "lower", "basement"])
_LEVELS = {"upstairs": _UPPER, "downstairs": _LOWER}
_FLOOR_ATTRIBUTES = ("floor", "level", "storey")


def _usual_storey(entity: Entity, storey: str, world: WorldState, knowledge: Knowledge) -> bool:
    """With no floor on record, whether the entity's room is usually on that storey (a kitchen
    downstairs, a bedroom upstairs); a room the table does not place may be on either."""
    rooms = [r.object for r in world.relations(subject=entity.id, relation="located_in")]
    words = {w for r in rooms if (room := world.entity(r)) is not None for w in _words_of(room)}
    if not words:
        return True
    usual = set(knowledge.storeys.get(storey, ()))
    if words & usual:
        return True
    others = {w for s, ws in knowledge.storeys.items() if s != storey for w in ws}
    return not words & others


def _floor(entity_id: str, world: WorldState) -> str | None:
    """The floor the entity is on, as recorded for it or for the room it is in."""
    seen = {entity_id}
    frontier = [entity_id]
    while frontier:
        current = frontier.pop()
        for attribute in _FLOOR_ATTRIBUTES:
            value = world.value(current, attribute)
            if value is not None:
                return str(value).strip().lower()
        for r in world.relations(subject=current):
            if r.relation in ("located_in", "in", "on", "inside") and r.object not in seen:
                seen.add(r.object)
                frontier.append(r.object)
    return None


def _within(entity_id: str, room: str, world: WorldState) -> bool:
    """Whether the entity is in the room, directly or inside something there."""
    seen = {entity_id}
    frontier = [entity_id]
    while frontier:
        current = frontier.pop()
        for r in world.relations(subject=current):
            if r.relation in ("located_in", "in", "on", "inside") and r.object not in seen:
                if r.object == room:
                    return True
                seen.add(r.object)
                frontier.append(r.object)
    return False


def _words_of(entity: Entity) -> set[str]:
    """Every way the entity is called, and each of those names' words."""
    names = {entity.id.lower().replace("_", " "), entity.name.lower(), entity.category.lower()}
    names |= {a.lower() for a in entity.aliases}
    words = {w for n in names for w in n.split()}
    # "the hens drinker" for the "hens' drinker": a possessive's word is said without its apostrophe
    return names | words | {w.replace("'", "") for w in words if "'" in w}


def _qualified(entity: Entity, knowledge: Knowledge) -> bool:
    """Whether the entity's name carries a qualifier of its own ("front door", "TV remote")."""
    name = entity.name.lower()
    if len(name.split()) < 2:
        return False
    if (named := knowledge.canonical(name)) is not None:
        # "car keys" filed as keys: a kind of its own under the filed one still says which keys
        own = knowledge.canonical(entity.category) if entity.category else None
        return own is not None and named != own and knowledge.is_a(named, own)
    # "blue pill box": a colour or size says how it looks, not what it is called
    plain = " ".join(w for w in name.split() if w not in knowledge.adjectives)
    return plain != "" and knowledge.canonical(plain) is None


def _roams(entity: Entity, knowledge: Knowledge) -> bool:
    """Whether a device goes to the room it works in (a robot vacuum, a robot mower)."""
    found = knowledge.default(entity.category or entity.id, "roams")
    return found is not None and found[0] is True


def _one_near(
    np: NounPhrase,
    world: WorldState,
    knowledge: Knowledge,
    speaker: str,
    antecedents: list[str],
    excluded: tuple[str, ...],
) -> Referent:
    """ "The one beside the sink": whatever object is there."""
    assert np.near is not None
    anchor = resolve(np.near, world, knowledge, speaker=speaker, antecedents=antecedents)
    if anchor.bound is None:
        return replace(anchor, noun=np.text)
    flt = EntityFilter(near=anchor.bound, exclude=(*excluded, anchor.bound))
    ids = [
        e.id
        for e in matching_entities(flt, KnowledgeView(world, knowledge), knowledge)
        if e.kind not in (*_NON_REFERENTS, "room", "person")
    ]
    status = "found" if len(ids) == 1 else "ambiguous" if ids else "missing"
    return Referent(np.text, ids, status=status, filter=flt)


POINTING = frozenset({"this", "that", "these", "those", "them", "it"})
"""Words that point at a thing rather than name it."""


def _pointed_at(
    np: NounPhrase, there: Referent, world: WorldState, antecedents: list[str]
) -> Referent:
    """ "Give these a rinse under the tap", "pop that under the grill": where nothing is found
    at the place, the place is where to do it, and "these" what was just named, pointed at or
    held (else what was found there)."""
    if there.status == "found" or np.text not in POINTING:
        return there
    if not antecedents and not isinstance(world.value("robot", "holding"), str):
        return there
    pointed = _pronoun(replace(np, near=None), world, antecedents)
    return pointed if pointed.status == "found" else there


def _held_there(
    np: NounPhrase,
    world: WorldState,
    knowledge: Knowledge,
    speaker: str,
    antecedents: list[str],
    excluded: tuple[str, ...],
) -> Referent:
    """ "A few of them from the bowl", "some of those in the tin": what is in or on that place
    (several things: all of them), else, nothing itemised there, what it holds."""
    assert np.near is not None
    anchor = resolve(np.near, world, knowledge, speaker=speaker, antecedents=antecedents)
    if anchor.bound is None:
        return replace(anchor, noun=np.text)
    inside = [
        r.subject
        for r in world.relations(relation="located_in", obj=anchor.bound)
        if r.subject not in excluded
        and (e := world.entity(r.subject)) is not None
        and e.kind not in (*_NON_REFERENTS, *ANIMATE, "room")
    ]
    if inside:
        return Referent(np.text, inside, status="found", plural=len(inside) > 1)
    return replace(anchor, noun=np.text, contents=True)


def _narrow(
    candidates: list[Entity], attributes: dict[str, object], view: KnowledgeView
) -> list[Entity]:
    """Keep candidates whose known attributes match; unknowns stay in (they might match)."""
    if not attributes:
        return candidates
    keep = []
    for e in candidates:
        ok = True
        for name, value in attributes.items():
            fact = view.fact(e.id, name)
            described = view.fact(e.id, "position") if name == "side" and fact is None else None
            if described is not None and not described.absent:
                # "the pot on the left" of pots whose place is written "front-left burner"
                words = set(re.split(r"[^a-z]+", str(described.value).lower()))
                if str(value).lower() not in words:
                    ok = False
                continue
            if (
                fact is not None
                and not fact.absent
                and str(fact.value).lower() != str(value).lower()
                # a compound value is its head word: "borosilicate glass" is glass
                and str(fact.value).lower().rsplit(None, 1)[-1] != str(value).lower()
            ):
                ok = False
        if ok:
            keep.append(e)
    return keep


def _labelled(entity_id: str, attribute: str, view: KnowledgeView) -> bool:
    """Whether the entity's attribute is on record (observed, not a category default)."""
    fact = view.fact(entity_id, attribute)
    return fact is not None and not fact.absent and not fact.default


_SIZE_MEASURES = (
    "diameter_cm",
    "length_cm",
    "height_cm",
    "width_cm",
    "size_cm",
    "capacity_l",
    "capacity_ml",
    "volume_l",
    "volume_ml",
    "weight_kg",
    "weight_g",
)


def _by_size(candidates: list[Entity], largest: bool, view: KnowledgeView) -> list[Entity]:
    """ "The big pot" of two pots whose sizes nobody labelled: the one that measures most (the
    small one: least), by the first measure every candidate has; else all stay candidates."""
    for measure in _SIZE_MEASURES:
        sizes: list[tuple[float, Entity]] = []
        for e in candidates:
            fact = view.fact(e.id, measure)
            value = fact.value if fact is not None and not fact.absent else None
            if not isinstance(value, int | float) or isinstance(value, bool):
                break
            sizes.append((float(value), e))
        else:
            ranked = sorted(sizes, key=lambda item: item[0], reverse=largest)
            if ranked[0][0] == ranked[1][0]:
                continue
            # "the big pan" of a 30 cm and a 28 cm one: both are big, so both stay candidates
            return [e for value, e in ranked if _close_in_size(value, ranked[0][0])]
    return candidates


def _called_so(entity: Entity, names: set[str]) -> bool:
    """Whether the entity's id, name or an alias is one of ``names`` (lower-case)."""
    own = {entity.id.lower(), entity.name.lower(), *(a.lower() for a in entity.aliases)}
    return bool(own & names)


_SIZE_MARGIN = 0.85
"""Two sizes nearer than this ratio are too close for "the big one" to tell them apart."""


def _close_in_size(value: float, top: float) -> bool:
    low, high = sorted((abs(value), abs(top)))
    return high > 0 and low / high > _SIZE_MARGIN


def _other_one(
    np: NounPhrase,
    world: WorldState,
    knowledge: Knowledge,
    antecedents: list[str],
    excluded: tuple[str, ...],
) -> Referent:
    """ "The other one": another thing of the same category as the one just rejected."""
    rejected = [world.entity(i) for i in (*excluded, *antecedents[:1])]
    base = next((e for e in rejected if e is not None), None)
    if base is None:
        return Referent(np.text, [], status="unresolved")
    flt = EntityFilter(
        categories=(base.category,), exclude=(*excluded, *antecedents[:1]), most_specific=True
    )
    ids = [e.id for e in matching_entities(flt, KnowledgeView(world, knowledge), knowledge)]
    status = "found" if len(ids) == 1 else "ambiguous" if ids else "missing"
    return Referent(f"other {base.label}", ids, base.category, status, flt)


_LEADING_DETERMINERS = re.compile(r"^(?:the|a|an|my|our|your|his|her|their)\s+")


def _named_with_place(
    np: NounPhrase, world: WorldState, excluded: tuple[str, ...]
) -> Referent | None:
    """The one thing whose own name is the phrase with its place ("cupboard under the sink",
    "shelf above the desk"): the name starts with the thing's words and ends with the place's."""
    assert np.near is not None
    head = _LEADING_DETERMINERS.sub("", np.text.lower())
    place = _LEADING_DETERMINERS.sub("", np.near.text.lower())
    found = [
        e
        for e in world.entities()
        if e.id not in excluded
        and any(
            len(n.split()) > len(head.split()) + len(place.split())
            and n.startswith(head + " ")
            and n.endswith(" " + place)
            for n in (e.name.lower() if e.name else "", *(a.lower() for a in e.aliases))
        )
    ]
    if len(found) != 1:
        return None
    return Referent(np.text, [found[0].id], found[0].category, status="found")


_THIRD_PERSON = frozenset({"him", "her", "he", "she"})
_FEMININE = frozenset({"her", "she"})
ANIMATE = frozenset({"person", "animal"})
_THING_PRONOUNS = frozenset({"it", "them", "these", "those"})


_LOOKS = ("colour", "color", "size", "pattern", "material", "finish", "shade")


def _described_one(
    np: NounPhrase, world: WorldState, antecedents: list[str], excluded: tuple[str, ...]
) -> Referent | None:
    """ "The blue one", "the big one", with nothing named before: the thing its colour, size or
    name describes so (several: which one is asked; none: None)."""
    said = set(np.adjectives)
    found = []
    for e in world.entities():
        if e.kind not in ("object", "device") or e.id in excluded:
            continue
        words = {*e.name.lower().split(), *e.id.lower().split("_")}
        for key in _LOOKS:
            value = world.value(e.id, key)
            if isinstance(value, str):
                words.update(value.lower().split())
        if said <= words:
            found.append(e.id)
    if antecedents and antecedents[0] in found:
        return Referent(np.text, [antecedents[0]], status="found")
    # with nothing named before, "one" picks from a collection in view: the things gathered in
    # one basket, box or drawer (not a room), of which this is the one so described
    within = {r.subject: r.object for r in world.relations(relation="located_in")}
    grouped = [
        i
        for i in found
        if (holder := world.entity(within.get(i, ""))) is not None
        and holder.kind != "room"
        and sum(1 for x, h in within.items() if h == holder.id and x != i) > 0
    ]
    found = grouped
    if not found:
        return None
    status = "found" if len(found) == 1 else "ambiguous"
    flt = EntityFilter(names=tuple(sorted(found)), exclude=excluded)
    return Referent(np.text, sorted(found), status=status, filter=flt)


def _pronoun(np: NounPhrase, world: WorldState, antecedents: list[str]) -> Referent:
    if np.pronoun in ("them", "they", "these", "those", "ones") and antecedents:
        first = world.entity(antecedents[0])
        if first is not None and first.kind == "room":
            people = [
                r.subject
                for r in world.relations(relation="located_in", obj=first.id)
                if (p := world.entity(r.subject)) is not None and p.kind == "person"
            ]
            if people:
                return Referent(np.text, sorted(people), status="found", plural=True)
    if np.pronoun in _THING_PRONOUNS and len(antecedents) > 1:
        # "Mr. Lee's pills - bring them to him": "them" agrees with the things, not the person
        things = [a for a in antecedents if (e := world.entity(a)) is None or e.kind != "person"]
        antecedents = things or antecedents
    if antecedents:
        return Referent(np.text, [antecedents[0]], status="found")
    if np.pronoun in POINTING or np.text in POINTING:
        # "put that down", nothing named before: what the robot is known to be holding
        held = world.value("robot", "holding")
        if isinstance(held, str) and world.entity(held) is not None:
            return Referent(np.text, [held], status="found")
    return Referent(np.text, [], status="unresolved")


def _plurals(word: str) -> list[str]:
    """The plural forms a thing may be called by for a head said in the singular, or misspelt
    ("tomato", "tomatos": a tray called "tomatoes")."""
    if " " in word or not word.isalpha():
        return []
    stems = [word] if not word.endswith("s") else list(singulars(word))
    return [f"{stem}{end}" for stem in stems for end in ("s", "es") if f"{stem}{end}" != word]


def _served_on(np: NounPhrase, world: WorldState, exclude: tuple[str, ...]) -> str | None:
    """ "Tom's nut roast", "the carrots" with no such thing on its own: the one plate, bowl or
    dish whose recorded contents list it (and, where someone's is said, that is theirs by its
    name or owner); none or several: ``None``."""
    words = [w for w in np.text.split() if not w.endswith(("'s", "s'")) and w not in ("the", "a")]
    if not words:
        return None
    said = " ".join(words)
    forms = {said, *(f"{' '.join(words[:-1])} {s}".strip() for s in singulars(words[-1]))}
    spelled = "|".join(re.escape(f) for f in sorted(forms, key=len, reverse=True))
    pattern = re.compile(rf"(?<![a-z])(?:{spelled})(?![a-z])")
    whose = np.possessor if np.possessor and not np.possessor.startswith("$") else None
    found = []
    for fact in world.facts():
        if fact.attribute != "contains" or fact.absent or fact.entity in exclude:
            continue
        value = fact.value
        text = ", ".join(map(str, value)) if isinstance(value, list) else value
        if not isinstance(text, str) or not pattern.search(text.lower()):
            continue
        holder = world.entity(fact.entity)
        if holder is None or holder.kind in _NON_REFERENTS or holder.kind == "person":
            continue
        if whose is not None:
            owner = world.value(holder.id, "owner")
            named = f"{whose}'s" in holder.name.lower().split() or (
                isinstance(owner, str) and owner.lower() == whose
            )
            if not named:
                continue
        if holder.id not in found:
            found.append(holder.id)
    return found[0] if len(found) == 1 else None


_ALONE_CUES = frozenset(["side", "sides"])
"""Words whose category may say what they mean with no "of" (``alone_means``): a cheap guard."""


def _held_in_vessel(category: str, knowledge: Knowledge) -> bool:
    """A kind of thing usually named for the vessel holding it: a substance ("the water"), or a
    food ("the curry" in its pot, "the shepherd's pie" in its dish)."""
    return knowledge.is_a(category, "substance") or knowledge.is_a(category, "food")
