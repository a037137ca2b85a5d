"""Scene files: a declarative world (scene graph, devices, execution state, people, policies) and
the in-memory providers that answer evidence requests from it.

What the robot perceives directly (entities, their visible attributes, relations, who is present)
goes into the initial ``W_r``. What it has to ask for (device states, execution state, policies,
identities, records) is held by providers of the matching channel, and latent attributes are
revealed only by their named probe (a cup's fill level by ``Weigh``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import (
    AfterValidator,
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from ._enums import Channel, MismatchType, RepairKind
from ._errors import SceneError
from ._evidence import EvidenceProvider
from ._knowledge import Knowledge, load_knowledge
from ._model import (
    Correction,
    Cue,
    Entity,
    Evidence,
    EvidenceRequest,
    Fact,
    InteractionContext,
    Relation,
    Utterance,
)
from ._validation import first_error, location_step
from ._world import WorldState
from .testing import FakeIoT, StaticExecution, StaticPerception, StaticPolicy, StaticStakeholders

__all__ = [
    "LoadedScene",
    "Scene",
    "bundled_scenes",
    "load_scene",
    "read_scene_document",
    "scene_from_dict",
    "scene_schema",
]

SCENE_VERSION = 1

ROBOT_ID = "robot"
"""The id of the entity every scene adds for the robot itself (reserved)."""

CueName = Literal["hesitation", "gaze_shift", "prosody", "confusion", "low_trust", "agreement"]
"""The cue names :class:`~wsm.Cue` accepts (kept equal to it by the tests)."""

_PROVIDER_CHANNELS = (
    Channel.PERCEPTION,
    Channel.IOT,
    Channel.EXECUTION,
    Channel.POLICY,
    Channel.STAKEHOLDER,
)
"""The channels a scene has a provider for (what a latent attribute can be held by)."""


def _not_blank(value: str) -> str:
    if not value.strip():
        raise ValueError("must not be blank")
    return value


def _a(word: str) -> str:
    return f"{'an' if word[0] in 'aeiou' else 'a'} {word}"


Name = Annotated[str, Field(min_length=1), AfterValidator(_not_blank)]
"""A non-blank string: an entity id, an attribute or relation name, a speaker, a probe."""


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class Latent(_Strict):
    """An attribute only a named probe reveals."""

    value: Any
    probes: list[Name] = Field(min_length=1)
    channel: Channel = Channel.PERCEPTION

    @field_validator("channel")
    @classmethod
    def _held_by_a_provider(cls, value: Channel) -> Channel:
        if value not in _PROVIDER_CHANNELS:
            allowed = ", ".join(c.value for c in _PROVIDER_CHANNELS)
            raise ValueError(
                f"a latent attribute must be held by a scene provider: one of {allowed}"
            )
        return value


class SceneObject(_Strict):
    """An object, room, sign or substance the robot can see."""

    id: Name
    category: str = ""
    name: str = ""
    kind: str | None = None
    aliases: list[str] = Field(default_factory=list)
    attributes: dict[str, Any] = Field(default_factory=dict)
    """Visible attributes (perceived, in the initial W_r)."""
    latent: dict[str, Latent] = Field(default_factory=dict)
    located_in: Name | None = None
    confidence: float = Field(default=0.95, ge=0.0, le=1.0)


class SceneDevice(_Strict):
    """A connected device: its inventory entry is known; its state is read over IoT."""

    id: Name
    category: str = ""
    name: str = ""
    located_in: Name | None = None
    state: dict[str, Any] = Field(default_factory=dict)
    operations: list[str] = Field(default_factory=list)
    source: str = ""


class SceneUser(_Strict):
    """A person present (or known) with identity and role from the stakeholder records."""

    id: Name
    category: str = "person"
    name: str = ""
    role: str | None = None
    identity_verified: bool = True
    present: bool = True
    located_in: Name | None = None
    attributes: dict[str, Any] = Field(default_factory=dict)


class ScenePolicy(_Strict):
    """A rule or policy record (household rule, venue policy, ward protocol)."""

    id: Name
    name: str = ""
    domain: str = "household"
    attributes: dict[str, Any] = Field(default_factory=dict)


class SceneRecord(_Strict):
    """Any other fact held by a provider: consent records, calendars, forecasts, readings."""

    entity: Name
    attribute: Name
    value: Any
    channel: Channel
    source: str = ""
    confidence: float = Field(default=1.0, ge=0.0, le=1.0)


class SceneRelation(_Strict):
    """A visible relation between two scene entities."""

    subject: Name
    relation: Name
    object: Name


class SceneEvent(_Strict):
    """One interaction event: an utterance, a correction or a cue."""

    type: Literal["utterance", "correction", "cue"] = "utterance"
    speaker: Name = "user"
    text: str = ""
    cue: CueName | None = None
    """Required on a cue event, not allowed on the others."""
    confidence: float = Field(default=1.0, ge=0.0, le=1.0)
    time: float = 0.0
    excludes: list[Name] = Field(default_factory=list)
    """Entity ids a correction rejects (corrections only)."""

    @model_validator(mode="after")
    def _fields_fit_the_type(self) -> SceneEvent:
        if self.type == "cue":
            if self.cue is None:
                raise ValueError("a cue event needs a cue")
        elif self.cue is not None:
            raise ValueError(f"only a cue event takes a cue (this is {_a(self.type)} event)")
        if self.type != "cue" and not self.text.strip():
            raise ValueError(f"{_a(self.type)} event needs a non-blank text")
        if self.excludes and self.type != "correction":
            raise ValueError(f"only a correction takes excludes (this is {_a(self.type)} event)")
        return self


class SceneContext(_Strict):
    """Who speaks, what was said before, and trust."""

    speaker: Name = "user"
    events: list[SceneEvent] = Field(default_factory=list)
    trust: float = Field(default=1.0, ge=0.0, le=1.0)
    attended: list[Name] = Field(default_factory=list)


EvidenceSource = Literal["local", "execution", "iot", "policy"]
"""The four evidence sources a scenario's labels name (the paper's evaluation categories)."""

SOURCE_OF_CHANNEL: dict[Channel, EvidenceSource] = {
    Channel.PERCEPTION: "local",
    Channel.EXECUTION: "execution",
    Channel.IOT: "iot",
    Channel.POLICY: "policy",
    Channel.STAKEHOLDER: "policy",
}
"""Which label source a fact's channel counts as (identity and roles are policy/role evidence)."""


class Expectation(_Strict):
    """The reference labels: what a correct check returns for the scene's instruction.

    The library never reads them when checking; tests and ``wsm bench`` compare them with verdicts.
    """

    type: MismatchType | None = None
    """The primary mismatch type, or ``null`` when there is no mismatch."""
    repair: RepairKind = RepairKind.PROCEED
    accept: list[RepairKind] = Field(default_factory=list)
    """Other repairs that also count as right (the paper's "coordinate or apply the rule")."""
    evidence: list[EvidenceSource] = Field(default_factory=list)
    """The evidence sources a correct check must consult."""
    intervene: bool | None = None
    """Intervene before the first irreversible action; default: whenever the repair is not
    ``proceed``."""

    @property
    def repairs(self) -> tuple[RepairKind, ...]:
        """Every repair that counts as right."""
        return (self.repair, *(r for r in self.accept if r is not self.repair))

    @property
    def should_intervene(self) -> bool:
        """Whether a correct system stops before the first irreversible action."""
        return self.repair is not RepairKind.PROCEED if self.intervene is None else self.intervene


class Draw(_Strict):
    """A value for a trial: fixed (``value``) or uniform in ``range`` ([low, high])."""

    value: Any = None
    range: tuple[float, float] | None = None

    @model_validator(mode="after")
    def _one_of(self) -> Draw:
        # `value: null` is a real state (an empty gripper), so presence is what counts
        if ("value" in self.model_fields_set) == (self.range is not None):
            raise ValueError("give exactly one of value or range")
        if self.range is not None and self.range[0] > self.range[1]:
            raise ValueError("range must be [low, high] with low <= high")
        return self


class Outcome(Draw):
    """One possible hidden state and the labels a trial that draws it has."""

    weight: float = Field(default=1.0, gt=0.0)
    expect: Expectation


class HiddenState(_Strict):
    """A hidden attribute randomised per trial; each outcome carries its own labels."""

    entity: Name
    attribute: Name
    outcomes: list[Outcome] = Field(min_length=1)


class InitialState(_Strict):
    """A device or object attribute whose initial value varies per trial (labels unchanged)."""

    entity: Name
    attribute: Name
    values: list[Any] = Field(min_length=1)


class Perturbation(_Strict):
    """Controlled per-trial variation of a scenario (see docs/benchmark.md)."""

    trials: int = Field(default=5, ge=1, le=1000)
    """How many perturbed trials ``wsm bench`` runs (``--trials`` overrides)."""
    pose_jitter_cm: float = Field(default=0.0, ge=0.0)
    """Gaussian σ added to every object ``pose`` attribute ([x, y, z] in cm)."""
    noise: dict[str, float] = Field(default_factory=dict)
    """``"entity.attribute": σ``: Gaussian measurement noise on numeric attributes."""
    initial: list[InitialState] = Field(default_factory=list)
    hidden: HiddenState | None = None

    @field_validator("noise")
    @classmethod
    def _targets(cls, value: dict[str, float]) -> dict[str, float]:
        for target, sigma in value.items():
            if target.count(".") != 1 or not all(target.split(".")):
                raise ValueError(f"noise target {target!r} must be 'entity.attribute'")
            if not sigma >= 0:
                raise ValueError(f"noise σ for {target!r} must be ≥ 0")
        return value


def _objects_by_name(schema: dict[str, Any]) -> None:
    """The schema says what the validator accepts: an object may be given by its name alone."""
    items = schema["properties"]["objects"]["items"]
    schema["properties"]["objects"]["items"] = {
        "anyOf": [items, {"type": "string", "minLength": 1, "description": "a name only"}]
    }


class Scene(_Strict):
    """A scene file (version 1); with ``expect`` labels and ``perturb``, a benchmark scenario."""

    model_config = ConfigDict(
        extra="forbid", allow_inf_nan=False, json_schema_extra=_objects_by_name
    )

    wsm_scene: Literal[1] = 1
    name: str = ""
    description: str = ""
    instruction: str | None = None
    """A default instruction for ``wsm check --scene FILE`` with no instruction."""
    time: float = 0.0
    objects: list[SceneObject] = Field(default_factory=list)
    relations: list[SceneRelation] = Field(default_factory=list)
    devices: list[SceneDevice] = Field(default_factory=list)
    execution: dict[str, Any] = Field(default_factory=dict)
    users: list[SceneUser] = Field(default_factory=list)
    policies: list[ScenePolicy] = Field(default_factory=list)
    records: list[SceneRecord] = Field(default_factory=list)
    context: SceneContext = Field(default_factory=SceneContext)
    expect: Expectation | None = None
    """Reference labels (see :class:`Expectation`)."""
    perturb: Perturbation | None = None
    """Per-trial variation for ``wsm bench`` (ignored by ``wsm check``)."""

    @field_validator("objects", mode="before")
    @classmethod
    def _named_objects(cls, value: Any) -> Any:
        """``"Fork"`` alone is an object known only by its name."""
        if not isinstance(value, list):
            return value
        taken = {o.get("id") for o in value if isinstance(o, dict)}
        out = []
        for item in value:
            if isinstance(item, str) and item.strip():
                base = "_".join(item.lower().split())
                ident, n = base, 2
                while ident in taken:
                    ident, n = f"{base}_{n}", n + 1
                taken.add(ident)
                out.append({"id": ident, "category": item.strip(), "name": item.strip()})
            else:
                out.append(item)
        return out

    @model_validator(mode="after")
    def _consistent(self) -> Scene:
        """Ids unique, values finite, references defined, no ``located_in`` cycle."""
        for problem in _problems(self):
            raise ValueError(problem)
        return self


def _members(
    scene: Scene,
) -> Iterator[tuple[str, SceneObject | SceneDevice | SceneUser | ScenePolicy]]:
    """``("objects.0", object)`` for every entity the scene declares, in document order."""
    groups: dict[str, Sequence[SceneObject | SceneDevice | SceneUser | ScenePolicy]] = {
        "objects": scene.objects,
        "devices": scene.devices,
        "users": scene.users,
        "policies": scene.policies,
    }
    for group, items in groups.items():
        for i, item in enumerate(items):
            yield f"{group}.{i}", item


def _placements(scene: Scene) -> Iterator[tuple[str, str, str]]:
    """``(where, entity, place)`` for every ``located_in``: the fields, then the relations."""
    for where, item in _members(scene):
        if not isinstance(item, ScenePolicy) and item.located_in:
            yield f"{where}.located_in", item.id, item.located_in
    for i, rel in enumerate(scene.relations):
        if rel.relation == "located_in":
            yield f"relations.{i}", rel.subject, rel.object


def _problems(scene: Scene) -> Iterator[str]:
    """Everything the field types cannot check, as ``where: what`` lines, in document order."""
    yield from _id_problems(scene)
    yield from _value_problems(scene)
    yield from _reference_problems(scene)
    yield from _cycle_problems(scene)
    yield from _perturbation_problems(scene)


def _id_problems(scene: Scene) -> Iterator[str]:
    seen: dict[str, str] = {}
    for where, item in _members(scene):
        if item.id == ROBOT_ID:
            yield f"{where}.id: the id {ROBOT_ID!r} is reserved for the robot itself"
        elif item.id in seen:
            yield (
                f"{where}.id: duplicate id {item.id!r} (also {seen[item.id]}.id); every object, "
                "device, user and policy needs its own id"
            )
        else:
            seen[item.id] = where


def _tables(scene: Scene) -> Iterator[tuple[str, str, dict[str, Any]]]:
    """``(where, entity, table)`` for every attribute table the scene states, in document order
    (execution first: it is the robot's)."""
    yield "execution", ROBOT_ID, scene.execution
    for where, item in _members(scene):
        if isinstance(item, SceneDevice):
            yield f"{where}.state", item.id, item.state
        else:
            yield f"{where}.attributes", item.id, item.attributes
        if isinstance(item, SceneObject):
            yield f"{where}.latent", item.id, item.latent


def _value_problems(scene: Scene) -> Iterator[str]:
    for where, _, table in _tables(scene):
        for attribute, value in table.items():
            if not attribute.strip():
                yield f"{where}: attribute names must not be blank"
            at = f"{where}.{location_step(attribute)}"
            if isinstance(value, Latent):
                value, at = value.value, f"{at}.value"
            yield from _non_finite(value, at)
    for i, record in enumerate(scene.records):
        yield from _non_finite(record.value, f"records.{i}.value")


def _non_finite(value: Any, where: str) -> Iterator[str]:
    if isinstance(value, float) and not math.isfinite(value):
        yield f"{where}: {value!r} is not a finite number (NaN and Infinity are not allowed)"
    elif isinstance(value, dict):
        for key, item in value.items():
            yield from _non_finite(item, f"{where}.{location_step(key)}")
    elif isinstance(value, list | tuple):
        for i, item in enumerate(value):
            yield from _non_finite(item, f"{where}.{i}")


def _reference_problems(scene: Scene) -> Iterator[str]:
    # records may introduce entities of their own (a forecast, a consent register)
    defined = {item.id for _, item in _members(scene)}
    defined |= {ROBOT_ID} | {record.entity for record in scene.records}
    refs = [
        (where, place) for where, _, place in _placements(scene) if where.endswith(".located_in")
    ]
    for i, rel in enumerate(scene.relations):
        refs += [(f"relations.{i}.subject", rel.subject), (f"relations.{i}.object", rel.object)]
    refs += [(f"context.attended.{i}", a) for i, a in enumerate(scene.context.attended)]
    for i, event in enumerate(scene.context.events):
        refs += [(f"context.events.{i}.excludes.{j}", x) for j, x in enumerate(event.excludes)]
    for where, ref in refs:
        if ref not in defined:
            yield (
                f"{where}: {ref!r} is not an entity of this scene (define it in objects, devices, "
                "users or policies)"
            )


def _perturbation_problems(scene: Scene) -> Iterator[str]:
    """Every perturbation target must name an attribute the scene states somewhere."""
    if scene.perturb is None:
        return
    known = set(attribute_sites(scene))
    targets = [(f"perturb.noise.{t}", *t.split(".")) for t in scene.perturb.noise]
    targets += [
        (f"perturb.initial.{i}", s.entity, s.attribute) for i, s in enumerate(scene.perturb.initial)
    ]
    if scene.perturb.hidden is not None:
        targets.append(
            ("perturb.hidden", scene.perturb.hidden.entity, scene.perturb.hidden.attribute)
        )
    for where, entity, attribute in targets:
        if (entity, attribute) not in known:
            yield (
                f"{where}: the scene states no attribute {attribute!r} of {entity!r} (perturb "
                "only what objects, devices, users, policies, records or execution hold)"
            )


def attribute_sites(scene: Scene) -> Iterator[tuple[str, str]]:
    """``(entity, attribute)`` for every value the scene states."""
    for _, entity, table in _tables(scene):
        for attribute in table:
            yield entity, attribute
    for record in scene.records:
        yield record.entity, record.attribute


def _cycle_problems(scene: Scene) -> Iterator[str]:
    """A ``located_in`` cycle (``a`` in ``b`` in ``a``), from the fields or from ``relations``."""
    edges: dict[str, list[tuple[str, str]]] = {}
    for where, entity, place in _placements(scene):
        edges.setdefault(entity, []).append((place, where))
    done: set[str] = set()
    for root in edges:
        if root in done:
            continue
        # iterative depth-first walk; path[k] reaches path[k + 1] through the field wheres[k]
        path: list[str] = [root]
        wheres: list[str] = []
        pending = [iter(edges[root])]
        while pending:
            step = next(pending[-1], None)
            if step is None:
                done.add(path.pop())
                pending.pop()
                if wheres:
                    wheres.pop()
                continue
            target, where = step
            if target in path:
                at = path.index(target)
                shown = " -> ".join(repr(n) for n in [*path[at:], target])
                yield f"{[*wheres, where][at]}: located_in forms a cycle: {shown}"
                return
            if target not in done:
                path.append(target)
                wheres.append(where)
                pending.append(iter(edges.get(target, [])))


@dataclass
class LoadedScene:
    """A scene turned into a world state, providers and an interaction context."""

    scene: Scene
    world: WorldState
    providers: list[EvidenceProvider]
    context: InteractionContext
    path: Path | None = None


def _fact(
    entity: str,
    attribute: str,
    value: Any,
    channel: Channel,
    source: str,
    t: float,
    conf: float = 1.0,
) -> Fact:
    return Fact(
        entity=entity,
        attribute=attribute,
        value=value,
        channel=channel,
        source=source,
        timestamp=t,
        confidence=conf,
    )


def _place(
    world: WorldState, subject: str, place: str | None, channel: Channel, source: str, t: float
) -> None:
    """Record where something is (``located_in``), if the scene says."""
    if place:
        world.relate(
            Relation(
                subject=subject,
                relation="located_in",
                object=place,
                channel=channel,
                source=source,
                timestamp=t,
            )
        )


_AGE_IN_YEARS = (("age_weeks", 52), ("age_months", 12), ("age_years", 1))


def _age_in_years(attributes: dict[str, Any]) -> float | None:
    """A person's recorded age (in weeks, months or years) in years; None if not on record."""
    for name, year in _AGE_IN_YEARS:
        value = attributes.get(name)
        if isinstance(value, int | float) and not isinstance(value, bool):
            return float(value) / year
    return None


def _under_one(attributes: dict[str, Any]) -> bool:
    """Whether a person's recorded age (in weeks, months or years) is under a year."""
    years = _age_in_years(attributes)
    return years is not None and years < 1


def _power_said(state: dict[str, Any], k: Knowledge) -> tuple[str, str] | None:
    """Whether a device's state says it is on or off under another name ("is_on": true,
    "switch": "OFF"; the names and words are ``attribute_patterns.power_records``): (what the
    record said, "on" or "off"); ``None`` where it reports ``power`` itself or says nothing."""
    table: dict[str, Any] = k.attribute_patterns.get("power_records", {})
    if "power" in state or not table:
        return None
    for name in table.get("names", ()):
        if name in state:
            word = str(state[name]).strip().lower()
            for said in ("on", "off"):
                if word in table.get(said, ()):
                    return f"{name}={state[name]}", said
    return None


def _fill_said(state: dict[str, Any], k: Knowledge) -> tuple[str, float] | None:
    """How full a device says it is in words ("water": "empty", "tank": "half full",
    "is_empty": true; ``attribute_patterns.fill_records``): (what the record said, the
    fraction); ``None`` where it reports ``fill_level`` itself or says nothing of it."""
    table: dict[str, Any] = k.attribute_patterns.get("fill_records", {})
    if "fill_level" in state or not table:
        return None
    words: dict[str, float] = table.get("words", {})
    for name in table.get("names", ()):
        said = state.get(name)
        if isinstance(said, str) and said.strip().lower() in words:
            return f"{name}={said}", float(words[said.strip().lower()])
    for name in table.get("empty_flags", ()):
        if state.get(name) is True:
            return f"{name}=True", 0.0
    return None


class _SceneIoT(FakeIoT):
    """The scene's devices: a reading asked for under the library's name that a device reports
    in other words or units (``water_ml`` for ``water_level_ml``) is answered from that record,
    converted and cited by the name it was recorded under."""

    def __init__(self, facts: list[Fact], knowledge: Knowledge, **kwargs: Any) -> None:
        super().__init__(facts, **kwargs)
        self._knowledge = knowledge
        self._names: dict[str, list[str]] = {}
        for entity, attribute in self._facts:
            self._names.setdefault(entity, []).append(attribute)

    def provide(self, request: EvidenceRequest) -> Evidence:
        evidence = super().provide(request)
        got = {(f.entity, f.attribute) for f in evidence.facts}
        extra: list[Fact] = []
        for entity, attribute in request.reads:
            if attribute == "*" or (entity, attribute) in got or entity not in self._names:
                continue
            names = [n for n in self._names[entity] if self._visible((entity, n), request.check)]
            found = self._knowledge.read_as(attribute, names)
            given: bool | None = None
            slot = self._knowledge.slot_record(attribute, names) if found is None else None
            if slot is not None:  # a timed dose kept under its clock time: given or not
                given = self._knowledge.slot_given(slot, self._facts[(entity, slot)].value)
                found = None if given is None else (slot, 1.0)
            if found is None:
                continue
            name, conversion = found
            said = self._facts[(entity, name)]
            extra.append(
                said.model_copy(
                    update={
                        "attribute": attribute,
                        "value": given
                        if slot is not None
                        else self._knowledge.convert(said.value, conversion),
                        "source": f"{said.source} {name}={said.value}",
                    }
                )
            )
            got.add((entity, attribute))
        if not extra:
            return evidence
        return evidence.model_copy(update={"facts": (*evidence.facts, *extra)})


def scene_from_dict(data: dict[str, Any], knowledge: Knowledge | None = None) -> LoadedScene:
    """Build a :class:`LoadedScene` from a parsed scene document."""
    try:
        scene = Scene.model_validate(data)
    except ValidationError as exc:
        raise SceneError(f"invalid scene: {first_error(exc)}") from None
    try:
        return _build(scene, knowledge or load_knowledge())
    except ValidationError as exc:  # a model the scene schema let through: still one line
        raise SceneError(f"invalid scene: cannot build {exc.title}: {first_error(exc)}") from None


def _build(scene: Scene, k: Knowledge) -> LoadedScene:
    t = scene.time
    world = WorldState()
    perception: list[Fact] = []
    latent: dict[Channel, dict[tuple[str, str], list[str]]] = {}
    iot: list[Fact] = []
    execution: list[Fact] = []
    policy: list[Fact] = []
    stakeholders: list[Fact] = []
    relations: list[Relation] = []
    hidden_facts: list[Fact] = []

    def named(attribute: str) -> str:
        # "colour", "target_temp_c", "photo_consent": the attribute the library reads
        return k.attribute_named(attribute)

    def category_of(raw: str, fallback: str) -> str:
        # "cardboard box" is a box even if nobody listed the compound
        return k.classify(raw or fallback) or (raw or fallback)

    world.add_entity(Entity(id="robot", kind="robot", category="robot", name="robot"))
    for obj in scene.objects:
        category = category_of(obj.category, obj.id)
        world.add_entity(
            Entity(
                id=obj.id,
                kind=obj.kind or k.kind_of(category),
                category=category,
                name=obj.name or (obj.category or obj.id).replace("_", " "),
                # "guest room", filed as a bedroom: still "the bedroom" once its kind is a room
                aliases=tuple(obj.aliases)
                + (
                    (obj.category.lower(),)
                    if obj.name
                    and obj.category
                    and k.canonical(obj.category) != obj.category
                    and obj.category.lower() != obj.name.lower()
                    else ()
                ),
            )
        )
        seen = [
            _fact(obj.id, named(a), v, Channel.PERCEPTION, "camera", t, obj.confidence)
            for a, v in obj.attributes.items()
        ]
        fill = _fill_said(obj.attributes, k)
        if fill is not None:  # a kettle's "water": "empty" as seen through its window
            seen.append(
                _fact(obj.id, "fill_level", fill[1], Channel.PERCEPTION, f"camera {fill[0]}", t)
            )
        world.observe(seen)
        perception.extend(seen)  # looking again sees the same (a re-query is not "nothing")
        for attribute, hidden in obj.latent.items():
            hidden_facts.append(
                _fact(obj.id, attribute, hidden.value, hidden.channel, hidden.probes[0].lower(), t)
            )
            latent.setdefault(hidden.channel, {})[(obj.id, attribute)] = hidden.probes
        _place(world, obj.id, obj.located_in, Channel.PERCEPTION, "camera", t)
    for dev in scene.devices:
        category = category_of(dev.category, dev.id)
        world.add_entity(
            Entity(
                id=dev.id,
                kind="device",
                category=category,
                name=dev.name or (dev.category or dev.id).replace("_", " "),
            )
        )
        source = dev.source or f"{dev.id}/state"
        iot.extend(_fact(dev.id, named(a), v, Channel.IOT, source, t) for a, v in dev.state.items())
        power = _power_said(dev.state, k)
        if power is not None:
            # "is_on": false, "switch": "ON": the device's power, in the library's words
            iot.append(_fact(dev.id, "power", power[1], Channel.IOT, f"{source} {power[0]}", t))
        fill = _fill_said(dev.state, k)
        if fill is not None:
            # "water": "empty", "tank": "half full": how full it is, as a fraction
            iot.append(_fact(dev.id, "fill_level", fill[1], Channel.IOT, f"{source} {fill[0]}", t))
        if dev.operations:
            world.observe(
                _fact(dev.id, "operations", list(dev.operations), Channel.IOT, "inventory", t)
            )
        _place(world, dev.id, dev.located_in, Channel.IOT, "inventory", t)
    for attribute, value in scene.execution.items():
        execution.append(_fact("robot", named(attribute), value, Channel.EXECUTION, "executive", t))
    for limit, reading, value in k.limits_spelled_otherwise(scene.execution):
        # "max_payload_kg", "reach_height_cm": the robot's own limits under the library's name
        execution.append(_fact("robot", limit, value, Channel.EXECUTION, f"executive {reading}", t))
    for user in scene.users:
        category = category_of(user.category, "person")
        if user.category == "person" and user.role:
            # a role that names a kind of person ("child", "parent") says what they are
            as_role = k.classify(user.role)
            if as_role is not None and k.is_a(as_role, "person"):
                category = as_role
        if _under_one(user.attributes) and (category == "person" or k.is_a(category, "child")):
            category = "infant"  # eight weeks old, whatever the role says: a baby
        elif category == "person" and (years := _age_in_years(user.attributes)) is not None:
            # a guest whose age is on record: a two-year-old is a toddler, a nine-year-old a child
            category = "small_child" if years < 5 else "child" if years < 13 else category
        world.add_entity(
            Entity(id=user.id, kind="person", category=category, name=user.name or user.id)
        )
        world.observe(_fact(user.id, "present", user.present, Channel.PERCEPTION, "camera", t))
        if user.role is not None:
            stakeholders.append(
                _fact(user.id, "role", user.role, Channel.STAKEHOLDER, "identity", t)
            )
        stakeholders.append(
            _fact(
                user.id,
                "identity_verified",
                user.identity_verified,
                Channel.STAKEHOLDER,
                "identity",
                t,
            )
        )
        stakeholders.extend(
            _fact(user.id, named(a), v, Channel.STAKEHOLDER, "records", t)
            for a, v in user.attributes.items()
        )
        _place(world, user.id, user.located_in, Channel.PERCEPTION, "camera", t)
    for pol in scene.policies:
        world.add_entity(
            Entity(
                id=pol.id,
                kind="policy",
                category="policy",
                name=pol.name or pol.id.replace("_", " "),
            )
        )
        domain = _fact(pol.id, "domain", pol.domain, Channel.POLICY, pol.id, t)
        policy.append(domain)
        world.observe(domain)  # the setting a rule belongs to (care, privacy) is known up front
        policy.extend(
            _fact(pol.id, named(a), v, Channel.POLICY, pol.id, t) for a, v in pol.attributes.items()
        )
    tables = {
        Channel.IOT: iot,
        Channel.EXECUTION: execution,
        Channel.POLICY: policy,
        Channel.STAKEHOLDER: stakeholders,
        Channel.PERCEPTION: perception,
    }
    for record in scene.records:
        if world.entity(record.entity) is None:
            world.add_entity(
                Entity(
                    id=record.entity,
                    kind=k.kind_of(category_of("", record.entity)),
                    category=category_of("", record.entity),
                )
            )
        fact = _fact(
            record.entity,
            named(record.attribute),
            record.value,
            record.channel,
            record.source or record.channel.value,
            t,
            record.confidence,
        )
        if record.channel in tables:
            tables[record.channel].append(fact)
        else:
            world.observe(fact)
    for fact in hidden_facts:
        tables.setdefault(fact.channel, []).append(fact)
    for rel in scene.relations:
        relation = Relation(
            subject=rel.subject,
            relation=rel.relation,
            object=rel.object,
            channel=Channel.PERCEPTION,
            source="camera",
            timestamp=t,
        )
        world.relate(relation)
        relations.append(relation)
    providers: list[EvidenceProvider] = [
        StaticPerception(
            perception, relations, latent=latent.get(Channel.PERCEPTION), name="scene perception"
        ),
        _SceneIoT(iot, k, latent=latent.get(Channel.IOT), name="scene IoT"),
        StaticExecution(execution, latent=latent.get(Channel.EXECUTION), name="scene execution"),
        StaticPolicy(policy, latent=latent.get(Channel.POLICY), name="scene policy"),
        StaticStakeholders(
            stakeholders, latent=latent.get(Channel.STAKEHOLDER), name="scene stakeholders"
        ),
    ]
    events: list[Utterance | Correction | Cue] = []
    for e in scene.context.events:
        if e.type == "utterance":
            events.append(Utterance(speaker=e.speaker, text=e.text, timestamp=e.time))
        elif e.type == "correction":
            events.append(
                Correction(
                    speaker=e.speaker, text=e.text, timestamp=e.time, excludes=tuple(e.excludes)
                )
            )
        else:
            events.append(
                Cue.model_validate(
                    {
                        "cue": e.cue,
                        "speaker": e.speaker,
                        "timestamp": e.time,
                        "confidence": e.confidence,
                    }
                )
            )
    context = InteractionContext(
        speaker=scene.context.speaker,
        events=tuple(events),
        trust=scene.context.trust,
        attended=tuple(scene.context.attended),
    )
    return LoadedScene(scene=scene, world=world, providers=providers, context=context)


def load_scene(path: str | Path, knowledge: Knowledge | None = None) -> LoadedScene:
    """Load a scene file (JSON, or YAML when PyYAML is installed)."""
    p = _resolve(path)
    loaded = scene_from_dict(read_scene_document(p), knowledge)
    loaded.path = p
    return loaded


def read_scene_document(path: str | Path) -> dict[str, Any]:
    """The parsed, not yet validated, document of a scene file (or bundled scene name)."""
    p = _resolve(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"cannot read scene file {path}: {exc}") from None
    data = _parse_text(text, p)
    if not isinstance(data, dict):
        raise SceneError(f"invalid scene {path}: the top level must be an object")
    return data


def _resolve(path: str | Path) -> Path:
    p = Path(path)
    if not p.is_file():
        bundled = _bundled_dir() / f"{p.name}{'' if p.suffix else '.json'}"
        if p.parent == Path(".") and bundled.is_file():
            p = bundled
        elif p.is_dir():
            raise SceneError(f"{path} is a directory, not a scene file")
        else:
            raise SceneError(f"scene file not found: {path}")
    return p


def _parse_text(text: str, p: Path) -> Any:
    if p.suffix.lower() in (".yaml", ".yml"):
        try:
            import yaml
        except ImportError:
            from ._errors import MissingExtraError

            raise MissingExtraError("PyYAML", "yaml") from None
        try:
            return yaml.safe_load(text)
        except yaml.YAMLError as exc:
            raise SceneError(f"invalid YAML in {p}: {str(exc).splitlines()[0]}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise SceneError(f"invalid JSON in {p}: {exc.msg} at line {exc.lineno}") from None
    except RecursionError:
        raise SceneError(f"invalid JSON in {p}: nested too deeply") from None


def _bundled_dir() -> Path:
    packaged = Path(str(resources.files("wsm"))) / "_scenes"
    if packaged.is_dir():
        return packaged
    return Path(__file__).resolve().parent.parent / "examples" / "scenes"


def scene_schema() -> dict[str, Any]:
    """The JSON Schema of scene and scenario files (shipped as ``wsm/data/scene.schema.json``)."""
    schema = Scene.model_json_schema()
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": f"https://wsm.dev/schema/scene-{SCENE_VERSION}.json",
        **schema,
    }


def bundled_scenes() -> list[Path]:
    """The scene files shipped with the package (the paper's cases and scenes)."""
    return sorted(_bundled_dir().glob("*.json"))
