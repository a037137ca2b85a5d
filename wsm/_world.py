"""The robot's augmented world state ``W_r = <S_r, A_r, N_r>``.

A scene graph (entities and relations) plus time-indexed facts, each tagged with the channel it
came from: onboard perception and execution state (``S_r``), IoT and digital services (``A_r``),
policies, roles and stakeholders (``N_r``). Facts are never overwritten: every update is appended,
so the full history stays available for audit, and an attribute's *current* value is its latest
fact.

:meth:`WorldState.layer` gives a cheap read-through child state; the verifier writes acquired
evidence into such a layer so the caller's world state is never modified by a check.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, Any, Protocol

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ._enums import Channel
from ._errors import InputError
from ._model import Entity, Evidence, Fact, Relation
from ._validation import first_error

if TYPE_CHECKING:
    import networkx as nx

__all__ = ["WorldSnapshot", "WorldState", "WorldView"]

_S_R = frozenset({Channel.PERCEPTION, Channel.EXECUTION})
_A_R = frozenset({Channel.IOT})
_N_R = frozenset({Channel.POLICY, Channel.STAKEHOLDER})


class WorldView(Protocol):
    """The read-only interface constraint evaluation needs."""

    def entity(self, entity_id: str) -> Entity | None:
        """The entity with this id, if known."""
        ...

    def entities(self) -> Iterable[Entity]:
        """Every known entity."""
        ...

    def fact(self, entity_id: str, attribute: str) -> Fact | None:
        """The current fact for ``entity.attribute``, if any."""
        ...

    def relations(self) -> Iterable[Relation]:
        """Every known relation."""
        ...


class WorldSnapshot(BaseModel):
    """A serialisable copy of a world state (its full fact history included)."""

    model_config = ConfigDict(extra="forbid")

    entities: list[Entity] = Field(default_factory=list)
    facts: list[Fact] = Field(default_factory=list)
    relations: list[Relation] = Field(default_factory=list)


class WorldState:
    """Queryable, updatable, time-indexed robot world state.

    Safe to share between threads: updates take a lock, and a running check reads through its own
    layer. Build one directly, from a :class:`WorldSnapshot`, or from a scene file
    (:func:`wsm.load_scene`).
    """

    def __init__(
        self,
        entities: Iterable[Entity] = (),
        facts: Iterable[Fact] = (),
        relations: Iterable[Relation] = (),
        *,
        _parent: WorldState | None = None,
    ) -> None:
        self._parent = _parent
        self._lock = threading.RLock()
        self._entities: dict[str, Entity] = {}
        # (the parent's entities it was built from, every entity): rebuilt when either changes.
        self._entity_cache: tuple[tuple[Entity, ...], tuple[Entity, ...]] | None = None
        self._history: dict[tuple[str, str], list[Fact]] = {}
        self._latest_facts: dict[tuple[str, str], Fact] = {}
        """Each attribute's latest fact, kept on every observation: most reads want only that."""
        self._relations: list[Relation] = []
        self._graph: nx.MultiDiGraph[str] | None = None
        self._subscribers: list[Callable[[tuple[Fact, ...]], None]] = []
        self._generation = 0
        """Bumped by every change, so memoised evaluations of this state can tell they are stale."""
        self._evaluations: dict[int, tuple[Any, ...]] = {}
        for entity in entities:
            self.add_entity(entity)
        self.observe(facts)
        for relation in relations:
            self.relate(relation)

    # ------------------------------------------------------------------ updates

    def add_entity(self, entity: Entity) -> None:
        """Add or replace an entity node."""
        with self._lock:
            self._entities[entity.id] = entity
            self._entity_cache = None
            self._graph = None
            self._generation += 1

    def observe(self, facts: Fact | Iterable[Fact]) -> None:
        """Append facts; an attribute's current value becomes its latest fact.

        Facts about entities not yet known create a bare entity, so a device reporting before it is
        registered is not lost.
        """
        items = (facts,) if isinstance(facts, Fact) else tuple(facts)
        with self._lock:
            for fact in items:
                if self.entity(fact.entity) is None and not fact.absent:
                    self._entities[fact.entity] = Entity(id=fact.entity)
                    self._entity_cache = None
                    self._graph = None
                key = (fact.entity, fact.attribute)
                self._history.setdefault(key, []).append(fact)
                current = self._latest_facts.get(key)
                if current is None or fact.timestamp >= current.timestamp:
                    self._latest_facts[key] = fact
            if items:
                self._graph = None
                self._generation += 1
            subscribers = tuple(self._subscribers)
        # Outside the lock: a subscriber may read the state (or observe more) without deadlock.
        if items:
            for callback in subscribers:
                callback(items)

    def subscribe(self, callback: Callable[[tuple[Fact, ...]], None]) -> Callable[[], None]:
        """Call ``callback(facts)`` after every :meth:`observe` that adds facts; returns a function
        that unsubscribes.

        A layer's subscriber also hears facts observed in the states it reads through to, since
        those change what the layer sees. Callbacks run on the observing thread and must not raise.
        """
        with self._lock:
            self._subscribers.append(callback)
        upstream = self._parent.subscribe(callback) if self._parent is not None else None

        def unsubscribe() -> None:
            with self._lock:
                if callback in self._subscribers:
                    self._subscribers.remove(callback)
            if upstream is not None:
                upstream()

        return unsubscribe

    def relate(self, relation: Relation) -> None:
        """Add a scene-graph edge."""
        with self._lock:
            for end in (relation.subject, relation.object):
                if self.entity(end) is None:
                    self._entities[end] = Entity(id=end)
                    self._entity_cache = None
            self._relations.append(relation)
            self._graph = None
            self._generation += 1

    def apply(self, evidence: Evidence) -> None:
        """Write a provider's answer into the state."""
        with self._lock:
            self.observe(evidence.facts)
            for relation in evidence.relations:
                self.relate(relation)

    def _version(self) -> tuple[int, ...]:
        """This state's generation and those of the states it reads through to."""
        own = (self._generation,)
        return own if self._parent is None else own + self._parent._version()

    def layer(self) -> WorldState:
        """A child state that reads through to this one and keeps its own updates."""
        return WorldState(_parent=self)

    # ------------------------------------------------------------------ queries

    def entity(self, entity_id: str) -> Entity | None:
        """The entity with this id, if known."""
        found = self._entities.get(entity_id)
        if found is None and self._parent is not None:
            return self._parent.entity(entity_id)
        return found

    def entities(self, *, kind: str | None = None, category: str | None = None) -> list[Entity]:
        """Known entities, optionally filtered by kind and exact category."""
        everything = self._all_entities()
        if kind is None and category is None:
            return list(everything)
        return [
            e
            for e in everything
            if (kind is None or e.kind == kind) and (category is None or e.category == category)
        ]

    def _all_entities(self) -> tuple[Entity, ...]:
        """The parent's entities, then this state's own (replacing any with the same id); cached,
        because constraint evaluation lists the entities many times per check."""
        parent = self._parent._all_entities() if self._parent is not None else ()
        with self._lock:
            cached = self._entity_cache
            if cached is not None and cached[0] is parent:
                return cached[1]
            if self._entities:
                merged = {e.id: e for e in parent}
                merged.update(self._entities)
                everything = tuple(merged.values())
            else:
                everything = parent
            self._entity_cache = (parent, everything)
            return everything

    def __contains__(self, entity_id: object) -> bool:
        return isinstance(entity_id, str) and self.entity(entity_id) is not None

    def __len__(self) -> int:
        return len(self.entities())

    def fact(self, entity_id: str, attribute: str, *, at: float | None = None) -> Fact | None:
        """The current fact for ``entity.attribute`` (or the latest one at time ``at``)."""
        if at is None:
            best = self._latest_facts.get((entity_id, attribute))
        else:
            with self._lock:
                local = self._history.get((entity_id, attribute))
                best = _latest(local, at) if local else None
        if self._parent is not None:
            inherited = self._parent.fact(entity_id, attribute, at=at)
            if inherited is not None and (best is None or inherited.timestamp > best.timestamp):
                return inherited
        return best

    def value(self, entity_id: str, attribute: str, default: Any = None) -> Any:
        """The current value of ``entity.attribute``, or ``default`` when nothing is known."""
        found = self.fact(entity_id, attribute)
        return default if found is None else found.value

    def attributes(self, entity_id: str) -> dict[str, Fact]:
        """Every attribute of an entity with its current fact."""
        names = {a for (e, a) in self._keys() if e == entity_id}
        out: dict[str, Fact] = {}
        for name in sorted(names):
            current = self.fact(entity_id, name)
            if current is not None:
                out[name] = current
        return out

    def _keys(self) -> set[tuple[str, str]]:
        with self._lock:
            keys = set(self._history)
        if self._parent is not None:
            keys |= self._parent._keys()
        return keys

    def history(self, entity_id: str, attribute: str) -> list[Fact]:
        """Every fact ever recorded for ``entity.attribute``, oldest first."""
        older = self._parent.history(entity_id, attribute) if self._parent is not None else []
        with self._lock:
            mine = list(self._history.get((entity_id, attribute), ()))
        return sorted(older + mine, key=lambda f: f.timestamp)

    def facts(self, *, channel: Channel | None = None) -> list[Fact]:
        """Every recorded fact (full history), optionally from one channel only."""
        older = self._parent.facts(channel=channel) if self._parent is not None else []
        with self._lock:
            mine = [f for fs in self._history.values() for f in fs]
        return [f for f in older + mine if channel is None or f.channel is channel]

    def local_facts(self) -> list[Fact]:
        """Facts recorded in this layer only (what a check acquired)."""
        with self._lock:
            return [f for fs in self._history.values() for f in fs]

    def relations(
        self, *, subject: str | None = None, relation: str | None = None, obj: str | None = None
    ) -> list[Relation]:
        """Scene-graph edges, optionally filtered."""
        older = self._parent.relations() if self._parent is not None else []
        with self._lock:
            mine = list(self._relations)
        return [
            r
            for r in older + mine
            if (subject is None or r.subject == subject)
            and (relation is None or r.relation == relation)
            and (obj is None or r.object == obj)
        ]

    def neighbours(self, entity_id: str) -> set[str]:
        """Entities related to ``entity_id`` in either direction, or sharing a room with it."""
        related: set[str] = set()
        rooms: set[str] = set()
        edges = self.relations()
        for r in edges:
            if r.subject == entity_id:
                related.add(r.object)
                if r.relation == "located_in":
                    rooms.add(r.object)
            elif r.object == entity_id:
                related.add(r.subject)
        if rooms:
            # the glue gun on the craft table: whoever is in the room the table stands in too
            held = {x for x in rooms if (c := self.entity(x)) is not None and c.kind != "room"}
            if held:
                rooms |= {
                    r.object for r in edges if r.relation == "located_in" and r.subject in held
                }
            related |= {
                r.subject for r in edges if r.relation == "located_in" and r.object in rooms
            }
        # a room's contents include what lies in or on its furniture (the mess on the rug)
        inside = {r.subject for r in edges if r.relation == "located_in" and r.object == entity_id}
        if inside:
            related |= {
                r.subject for r in edges if r.relation == "located_in" and r.object in inside
            }
        related.discard(entity_id)
        return related

    @property
    def graph(self) -> nx.MultiDiGraph[str]:
        """The scene graph as a networkx ``MultiDiGraph``.

        Each node carries its entity's current attribute values, plus the :class:`Entity` itself
        under the key ``"entity"``; each edge is keyed by its relation name.
        """
        import networkx as nx

        with self._lock:
            if self._graph is not None and self._parent is None:
                return self._graph
            graph: nx.MultiDiGraph[str] = nx.MultiDiGraph()
            for e in self.entities():
                attrs: dict[str, Any] = {n: f.value for n, f in self.attributes(e.id).items()}
                attrs["entity"] = e
                graph.add_node(e.id, **attrs)
            for r in self.relations():
                graph.add_edge(r.subject, r.object, key=r.relation, channel=r.channel.value)
            if self._parent is None:
                self._graph = graph
            return graph

    # ------------------------------------------------------------------ parts of W_r

    def sensing(self) -> list[Fact]:
        """``S_r``: current facts from onboard perception and execution state."""
        return self._current(_S_R)

    def digital(self) -> list[Fact]:
        """``A_r``: current facts from IoT devices and external services."""
        return self._current(_A_R)

    def normative(self) -> list[Fact]:
        """``N_r``: current facts from policies, roles and stakeholder records."""
        return self._current(_N_R)

    def current(self, channels: Iterable[Channel] | None = None) -> list[Fact]:
        """The current fact of every attribute, optionally only those from some channels."""
        return self._current(frozenset(channels) if channels is not None else frozenset(Channel))

    def _current(self, channels: frozenset[Channel]) -> list[Fact]:
        out = []
        for entity_id, attribute in sorted(self._keys()):
            current = self.fact(entity_id, attribute)
            if current is not None and current.channel in channels:
                out.append(current)
        return out

    def execution(self) -> dict[str, Fact]:
        """The robot's execution state (gripper, completed steps, location) as current facts."""
        return self.attributes("robot")

    def requests(self) -> dict[str, Fact]:
        """Each person's current request (what they last asked for), by person id."""
        out = {}
        for entity_id, attribute in sorted(self._keys()):
            if attribute == "request":
                current = self.fact(entity_id, attribute)
                if current is not None and not current.absent:
                    out[entity_id] = current
        return out

    def devices(self) -> list[Entity]:
        """Entities of kind ``device``."""
        return self.entities(kind="device")

    def people(self) -> list[Entity]:
        """Entities of kind ``person`` (users and bystanders)."""
        return self.entities(kind="person")

    def policies(self) -> list[Entity]:
        """Entities of kind ``policy``."""
        return self.entities(kind="policy")

    # ------------------------------------------------------------------ serialisation

    def snapshot(self) -> WorldSnapshot:
        """A serialisable copy, history included."""
        return WorldSnapshot(
            entities=sorted(self.entities(), key=lambda e: e.id),
            facts=self.facts(),
            relations=self.relations(),
        )

    @classmethod
    def from_snapshot(cls, snapshot: WorldSnapshot | dict[str, Any]) -> WorldState:
        """Rebuild a world state from :meth:`snapshot` output (or its JSON form)."""
        try:
            snap = (
                snapshot
                if isinstance(snapshot, WorldSnapshot)
                else WorldSnapshot.model_validate(snapshot)
            )
        except ValidationError as exc:
            raise InputError(f"invalid world snapshot: {first_error(exc)}") from None
        return cls(snap.entities, snap.facts, snap.relations)

    def __iter__(self) -> Iterator[Entity]:
        return iter(self.entities())

    def __repr__(self) -> str:
        return f"WorldState({len(self.entities())} entities, {len(self._keys())} attributes)"


def _latest(facts: list[Fact], at: float | None) -> Fact | None:
    best: Fact | None = None
    for fact in facts:
        if at is not None and fact.timestamp > at:
            continue
        if best is None or fact.timestamp >= best.timestamp:
            best = fact
    return best
