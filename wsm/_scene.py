"""Scene files: a declarative world (scene graph, devices, execution state, people, policies) and
the in-memory providers that answer evidence requests from it.

What the robot perceives directly (entities, their visible attributes, relations, who is present)
goes into the initial ``W_r``. What it has to ask for (device states, execution state, policies,
identities, records) is held by providers of the matching channel, and latent attributes are
revealed only by their named probe (a cup's fill level by ``Weigh``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ._enums import Channel, MismatchType, RepairKind
from ._errors import SceneError
from ._evidence import EvidenceProvider
from ._knowledge import Knowledge, load_knowledge
from ._model import Correction, Cue, Entity, Fact, InteractionContext, Relation, Utterance
from ._world import WorldState
from .testing import FakeIoT, StaticExecution, StaticPerception, StaticPolicy, StaticStakeholders

__all__ = ["LoadedScene", "Scene", "bundled_scenes", "load_scene", "scene_from_dict"]

SCENE_VERSION = 1


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Latent(_Strict):
    """An attribute only a named probe reveals."""

    value: Any
    probes: list[str] = Field(min_length=1)
    channel: Channel = Channel.PERCEPTION


class SceneObject(_Strict):
    """An object, room, sign or substance the robot can see."""

    id: str = Field(min_length=1)
    category: str = ""
    name: str = ""
    kind: str | None = None
    aliases: list[str] = Field(default_factory=list)
    attributes: dict[str, Any] = Field(default_factory=dict)
    """Visible attributes (perceived, in the initial W_r)."""
    latent: dict[str, Latent] = Field(default_factory=dict)
    located_in: str | None = None
    confidence: float = Field(default=0.95, ge=0.0, le=1.0)


class SceneDevice(_Strict):
    """A connected device: its inventory entry is known; its state is read over IoT."""

    id: str = Field(min_length=1)
    category: str = ""
    name: str = ""
    located_in: str | None = None
    state: dict[str, Any] = Field(default_factory=dict)
    operations: list[str] = Field(default_factory=list)
    source: str = ""


class SceneUser(_Strict):
    """A person present (or known) with identity and role from the stakeholder records."""

    id: str = Field(min_length=1)
    category: str = "person"
    name: str = ""
    role: str | None = None
    identity_verified: bool = True
    present: bool = True
    located_in: str | None = None
    attributes: dict[str, Any] = Field(default_factory=dict)


class ScenePolicy(_Strict):
    """A rule or policy record (household rule, venue policy, ward protocol)."""

    id: str = Field(min_length=1)
    name: str = ""
    domain: str = "household"
    attributes: dict[str, Any] = Field(default_factory=dict)


class SceneRecord(_Strict):
    """Any other fact held by a provider: consent records, calendars, forecasts, readings."""

    entity: str
    attribute: str
    value: Any
    channel: Channel
    source: str = ""
    confidence: float = Field(default=1.0, ge=0.0, le=1.0)


class SceneRelation(_Strict):
    """A visible relation between two scene entities."""

    subject: str
    relation: str
    object: str


class SceneEvent(_Strict):
    """One interaction event: an utterance, a correction or a cue."""

    type: Literal["utterance", "correction", "cue"] = "utterance"
    speaker: str = "user"
    text: str = ""
    cue: str | None = None
    confidence: float = 1.0
    time: float = 0.0
    excludes: list[str] = Field(default_factory=list)


class SceneContext(_Strict):
    """Who speaks, what was said before, and trust."""

    speaker: str = "user"
    events: list[SceneEvent] = Field(default_factory=list)
    trust: float = Field(default=1.0, ge=0.0, le=1.0)
    attended: list[str] = Field(default_factory=list)


class Expectation(_Strict):
    """What a correct check returns for the scene's instruction (used by tests and examples)."""

    type: MismatchType | None = None
    repair: RepairKind = RepairKind.PROCEED


class Scene(_Strict):
    """A scene file (version 1)."""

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


def scene_from_dict(data: dict[str, Any], knowledge: Knowledge | None = None) -> LoadedScene:
    """Build a :class:`LoadedScene` from a parsed scene document."""
    try:
        scene = Scene.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise SceneError(f"invalid scene: {where}: {first['msg']}") from None
    return _build(scene, knowledge or load_knowledge())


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

    def category_of(raw: str, fallback: str) -> str:
        return k.canonical(raw or fallback) or (raw or fallback)

    world.add_entity(Entity(id="robot", kind="robot", category="robot", name="robot"))
    for obj in scene.objects:
        category = category_of(obj.category, obj.id)
        world.add_entity(
            Entity(
                id=obj.id,
                kind=obj.kind or k.kind_of(category),
                category=category,
                name=obj.name or (obj.category or obj.id).replace("_", " "),
                aliases=tuple(obj.aliases),
            )
        )
        world.observe(
            _fact(obj.id, a, v, Channel.PERCEPTION, "camera", t, obj.confidence)
            for a, v in obj.attributes.items()
        )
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
        iot.extend(_fact(dev.id, a, v, Channel.IOT, source, t) for a, v in dev.state.items())
        if dev.operations:
            world.observe(
                _fact(dev.id, "operations", list(dev.operations), Channel.IOT, "inventory", t)
            )
        _place(world, dev.id, dev.located_in, Channel.IOT, "inventory", t)
    for attribute, value in scene.execution.items():
        execution.append(_fact("robot", attribute, value, Channel.EXECUTION, "executive", t))
    for user in scene.users:
        category = category_of(user.category, "person")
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
            _fact(user.id, a, v, Channel.STAKEHOLDER, "records", t)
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
        policy.append(_fact(pol.id, "domain", pol.domain, Channel.POLICY, pol.id, t))
        policy.extend(
            _fact(pol.id, a, v, Channel.POLICY, pol.id, t) for a, v in pol.attributes.items()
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
            record.attribute,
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
        FakeIoT(iot, latent=latent.get(Channel.IOT), name="scene IoT"),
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
    p = Path(path)
    if not p.is_file():
        bundled = _bundled_dir() / f"{p.name}{'' if p.suffix else '.json'}"
        if p.parent == Path(".") and bundled.is_file():
            p = bundled
        else:
            raise SceneError(f"scene file not found: {path}")
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SceneError(f"cannot read scene file {path}: {exc}") from None
    data = _parse_text(text, p)
    if not isinstance(data, dict):
        raise SceneError(f"invalid scene {path}: the top level must be an object")
    loaded = scene_from_dict(data, knowledge)
    loaded.path = p
    return loaded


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


def _bundled_dir() -> Path:
    packaged = Path(str(resources.files("wsm"))) / "_scenes"
    if packaged.is_dir():
        return packaged
    return Path(__file__).resolve().parent.parent / "examples" / "scenes"


def bundled_scenes() -> list[Path]:
    """The scene files shipped with the package (the paper's cases and scenes)."""
    return sorted(_bundled_dir().glob("*.json"))
