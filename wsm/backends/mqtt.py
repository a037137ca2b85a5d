"""IoT evidence from an MQTT broker: Zigbee2MQTT and Home Assistant MQTT devices (paho-mqtt 2).

:class:`MqttIoT` subscribes to each device's state and availability topics, keeps a live,
timestamped cache of what they last said (retained state included), answers IoT evidence
requests from it, and pushes every change to its listeners: a :class:`wsm.WorldState` attached
with :meth:`MqttIoT.attach` stays current without being asked.

Fail closed: while the broker is unreachable, a device is offline (its availability topic, or the
Zigbee2MQTT bridge), its last payload was malformed, nothing was ever received, or the state is
older than ``max_age``, its facts are answered as *unverifiable*, never from the old cache. A
verdict that depends on them asks instead of proceeding.

Needs the ``mqtt`` extra: ``pip install 'wsm[mqtt]'``.
"""

from __future__ import annotations

import json
import os
import threading
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Literal

from .._enums import Channel
from .._errors import ConfigurationError, MissingExtraError
from .._evidence import IoTProvider
from .._model import Evidence, EvidenceRequest, Fact
from .._world import WorldState
from ..typing import Clock
from ._devices import Reading, expand_discovery, ha_readings, z2m_readings
from ._freshness import aged, answer, parse_time, reason_of, unverifiable

if TYPE_CHECKING:
    import paho.mqtt.client as paho

__all__ = ["MqttDevice", "MqttIoT", "MqttTls"]

Listener = Callable[[Fact], None]
_DISCOVERY_PROBLEMS = ("removed from discovery", "discovery config")


@dataclass(frozen=True)
class MqttDevice:
    """One device on the broker and the world-state entity it is.

    Build one with :meth:`zigbee2mqtt` or :meth:`homeassistant`.
    """

    entity: str
    """The world-state entity id the device's facts are about."""
    state_topic: str
    convention: Literal["zigbee2mqtt", "homeassistant"] = "zigbee2mqtt"
    availability_topic: str | None = None
    json_attributes_topic: str | None = None
    """Home Assistant: a topic with a JSON object of extra attributes."""
    domain: str = "switch"
    """Home Assistant: the entity's component (``light``, ``switch``, ``binary_sensor``, …)."""
    device_class: str | None = None
    attribute: str | None = None
    """Home Assistant: the attribute a plain state payload sets (default: from the table)."""
    payload_available: str = "online"
    payload_not_available: str = "offline"
    payload_on: str = "ON"
    payload_off: str = "OFF"
    """Home Assistant: the plain payloads that mean on and off (a discovery config may change
    them, e.g. to ``1`` and ``0``)."""
    rename: Mapping[str, str] = field(default_factory=dict)
    """Payload key → attribute name, for this device only (overrides ``data/iot_payloads.json``)."""
    bridge: str | None = None
    """Zigbee2MQTT: the base topic whose ``bridge/state`` must be online."""

    @classmethod
    def zigbee2mqtt(
        cls,
        entity: str,
        friendly_name: str | None = None,
        *,
        base_topic: str = "zigbee2mqtt",
        rename: Mapping[str, str] | None = None,
    ) -> MqttDevice:
        """A Zigbee2MQTT device: JSON state on ``<base>/<name>``, availability on
        ``<base>/<name>/availability``, the bridge on ``<base>/bridge/state``."""
        name = friendly_name or entity
        return cls(
            entity=entity,
            state_topic=f"{base_topic}/{name}",
            availability_topic=f"{base_topic}/{name}/availability",
            rename=dict(rename or {}),
            bridge=base_topic,
        )

    @classmethod
    def homeassistant(
        cls,
        entity: str,
        state_topic: str,
        *,
        domain: str,
        device_class: str | None = None,
        attribute: str | None = None,
        availability_topic: str | None = None,
        json_attributes_topic: str | None = None,
        payload_available: str = "online",
        payload_not_available: str = "offline",
        payload_on: str = "ON",
        payload_off: str = "OFF",
    ) -> MqttDevice:
        """A device following Home Assistant's MQTT conventions (as in a discovery config):
        plain or JSON state payloads, ``online``/``offline`` availability."""
        return cls(
            entity=entity,
            state_topic=state_topic,
            convention="homeassistant",
            availability_topic=availability_topic,
            json_attributes_topic=json_attributes_topic,
            domain=domain,
            device_class=device_class,
            attribute=attribute,
            payload_available=payload_available,
            payload_not_available=payload_not_available,
            payload_on=payload_on,
            payload_off=payload_off,
        )

    @classmethod
    def from_discovery(cls, entity: str, component: str, config: Mapping[str, Any]) -> MqttDevice:
        """A device from a Home Assistant MQTT discovery config (abbreviations expanded).

        Raises ``ValueError`` when the config has no state topic.
        """
        state_topic = config.get("state_topic")
        if not isinstance(state_topic, str) or not state_topic:
            raise ValueError("discovery config without a state_topic")
        available = [a for a in config.get("availability") or [] if isinstance(a, dict)]
        first: Mapping[str, Any] = available[0] if available else config
        availability = first.get("topic") if available else config.get("availability_topic")
        return cls.homeassistant(
            entity,
            state_topic,
            domain=component,
            device_class=_text(config.get("device_class")),
            availability_topic=_text(availability),
            json_attributes_topic=_text(config.get("json_attributes_topic")),
            payload_available=str(first.get("payload_available", "online")),
            payload_not_available=str(first.get("payload_not_available", "offline")),
            payload_on=str(config.get("payload_on", "ON")),
            payload_off=str(config.get("payload_off", "OFF")),
        )


@dataclass(frozen=True)
class MqttTls:
    """TLS settings for the broker connection (paths to PEM files)."""

    ca_certs: str | None = None
    certfile: str | None = None
    keyfile: str | None = None
    insecure: bool = False
    """Skip the server hostname check (test brokers only)."""


class MqttIoT(IoTProvider):
    """Answers IoT requests about MQTT devices from a live cache of their topics.

    Args:
        devices: the devices, or entity ids of Zigbee2MQTT devices whose friendly name is the id.
        discover: Home Assistant MQTT discovery: ``unique_id`` (or ``object_id``) → entity id, for
            devices whose topics come from their discovery config under ``discovery_prefix``.
        host, port: the broker.
        username, password: broker credentials; ``password_env`` names an environment variable
            to read the password from instead (read in :meth:`setup`, never logged or shown).
        tls: TLS settings; ``None`` for a plain connection.
        max_age: seconds a cached state stays usable; older states are unverifiable.
        connect_timeout: seconds :meth:`setup` waits for the first connection (it does not raise
            when the broker is down: requests then answer "unverifiable" until it is back).
        world: a world state to push every change into (same as :meth:`attach`).
        clock: the time source for fact timestamps (default :func:`time.time`).
    """

    def __init__(
        self,
        devices: Iterable[MqttDevice | str],
        *,
        host: str = "127.0.0.1",
        port: int = 1883,
        username: str | None = None,
        password: str | None = None,
        password_env: str | None = None,
        tls: MqttTls | None = None,
        client_id: str = "",
        keepalive: int = 30,
        connect_timeout: float = 5.0,
        max_age: float | None = None,
        world: WorldState | None = None,
        clock: Clock | None = None,
        name: str = "mqtt",
        discover: Mapping[str, str] | None = None,
        discovery_prefix: str = "homeassistant",
    ) -> None:
        self._devices: dict[str, MqttDevice] = {}
        for device in devices:
            spec = MqttDevice.zigbee2mqtt(device) if isinstance(device, str) else device
            if not isinstance(spec, MqttDevice):
                raise ConfigurationError(f"not an MqttDevice: {device!r}")
            if spec.entity in self._devices:
                raise ConfigurationError(f"device {spec.entity!r} is listed twice")
            self._devices[spec.entity] = spec
        self._awaiting = dict(discover or {})  # discovery id → entity, until its config arrives
        for entity in self._awaiting.values():
            if entity in self._devices:
                raise ConfigurationError(f"device {entity!r} is listed twice")
        if not self._devices and not self._awaiting:
            raise ConfigurationError("MqttIoT needs at least one device")
        self._prefix = discovery_prefix
        self._configs: dict[str, str] = {}  # discovery config topic → entity
        if password is not None and password_env is not None:
            raise ConfigurationError("give password or password_env, not both")
        if max_age is not None and not max_age > 0:
            raise ConfigurationError(f"max_age must be positive seconds, not {max_age!r}")
        self.host, self.port = host, port
        self._username, self._password, self._password_env = username, password, password_env
        self._tls, self._client_id, self._keepalive = tls, client_id, keepalive
        self._connect_timeout, self.max_age = connect_timeout, max_age
        self._clock: Clock = clock or time.time
        self._name = name
        self._lock = threading.Lock()
        self._connected = threading.Event()
        self._error = "not set up"
        self._cache: dict[tuple[str, str], Fact] = {}
        self._offline: dict[str, str] = {}  # entity → why it is not available
        self._bridges_offline: dict[str, str] = {}
        self._listeners: list[Listener] = []
        self._worlds: list[WorldState] = []
        self._client: paho.Client | None = None
        self._routes: dict[str, list[tuple[str, str]]] = {}
        for spec in self._devices.values():
            self._add(spec)
        if world is not None:
            self.attach(world)

    def _route(self, topic: str, target: str, role: str) -> None:
        routes = self._routes.setdefault(topic, [])
        if (target, role) not in routes:
            routes.append((target, role))

    def _add(self, spec: MqttDevice) -> list[str]:
        """Route a device's topics; the topics that are new."""
        wanted = [(spec.state_topic, "state")]
        if spec.availability_topic:
            wanted.append((spec.availability_topic, "availability"))
        if spec.json_attributes_topic:
            wanted.append((spec.json_attributes_topic, "attributes"))
        if spec.bridge:
            wanted.append((f"{spec.bridge}/bridge/state", "bridge"))
        new = []
        for topic, role in wanted:
            fresh_topic = topic not in self._routes
            self._route(
                topic, spec.bridge if role == "bridge" and spec.bridge else spec.entity, role
            )
            if fresh_topic:
                new.append(topic)
        return new

    def _subscriptions(self) -> list[str]:
        topics = list(self._routes)
        if self._awaiting:
            topics += [f"{self._prefix}/+/+/config", f"{self._prefix}/+/+/+/config"]
        return topics

    @property
    def name(self) -> str:
        return self._name

    def __repr__(self) -> str:
        count = len(self._devices) + len(self._awaiting)
        return f"MqttIoT({self.host}:{self.port}, {count} devices)"

    @property
    def connected(self) -> bool:
        """Whether the broker connection is up."""
        return self._connected.is_set()

    @property
    def devices(self) -> tuple[MqttDevice, ...]:
        """The configured devices (discovered ones included)."""
        with self._lock:
            return tuple(self._devices.values())

    # ------------------------------------------------------------------ listeners

    def attach(self, world: WorldState) -> None:
        """Push every change (and every fact becoming unverifiable) into ``world``, one
        ``observe`` per message, so whatever subscribes to the world state hears it."""
        with self._lock:
            self._worlds.append(world)

    def add_listener(self, listener: Listener) -> None:
        """Call ``listener(fact)`` for every fact the cache takes in, from the network thread."""
        with self._lock:
            self._listeners.append(listener)

    def _emit(self, facts: list[Fact]) -> None:
        with self._lock:
            listeners = list(self._listeners)
            worlds = list(self._worlds)
        if not facts:
            return
        for world in worlds:
            try:
                world.observe(facts)
            except Exception:  # a failing subscriber of the world must not stop the network loop
                continue
        for fact in facts:
            for listener in listeners:
                try:
                    listener(fact)
                except Exception:  # a broken listener must not stop the network loop
                    continue

    # ------------------------------------------------------------------ lifecycle

    def setup(self) -> None:
        """Connect to the broker and subscribe; waits up to ``connect_timeout`` seconds."""
        try:
            import paho.mqtt.client as mqtt
            from paho.mqtt.enums import CallbackAPIVersion
        except ImportError:
            raise MissingExtraError("paho-mqtt", "mqtt") from None
        if self._client is not None:
            return
        client = mqtt.Client(CallbackAPIVersion.VERSION2, client_id=self._client_id)
        password = self._password
        if self._password_env is not None:
            password = os.environ.get(self._password_env)
            if password is None:
                raise ConfigurationError(
                    f"environment variable {self._password_env} (the MQTT password) is not set"
                )
        if self._username is not None:
            client.username_pw_set(self._username, password)
        if self._tls is not None:
            try:
                client.tls_set(
                    ca_certs=self._tls.ca_certs,
                    certfile=self._tls.certfile,
                    keyfile=self._tls.keyfile,
                )
            except (OSError, ValueError) as exc:
                raise ConfigurationError(f"MQTT TLS settings are unusable: {exc}") from None
            client.tls_insecure_set(self._tls.insecure)
        client.on_connect = self._on_connect
        client.on_disconnect = self._on_disconnect
        client.on_connect_fail = self._on_connect_fail
        client.on_message = self._on_message
        client.reconnect_delay_set(min_delay=1, max_delay=10)
        self._client = client
        self._error = "connecting"
        try:
            client.connect_async(self.host, self.port, keepalive=self._keepalive)
        except (OSError, ValueError) as exc:
            self._error = f"cannot connect: {exc}"
        client.loop_start()  # paho keeps retrying in the background while the broker is down
        self._connected.wait(self._connect_timeout)

    def close(self) -> None:
        """Disconnect and stop the network thread."""
        client, self._client = self._client, None
        if client is not None:
            client.disconnect()
            client.loop_stop()
        self._connected.clear()
        self._error = "closed"

    def _on_connect(
        self, client: paho.Client, userdata: Any, flags: Any, reason: Any, properties: Any
    ) -> None:
        if getattr(reason, "is_failure", False):
            self._error = f"broker refused the connection ({reason})"
            return
        with self._lock:
            topics = self._subscriptions()
        client.subscribe([(topic, 1) for topic in topics])
        self._error = ""
        self._connected.set()

    def _on_connect_fail(self, client: paho.Client, userdata: Any) -> None:
        self._error = "unreachable (the connection or its TLS handshake failed)"

    def _on_disconnect(
        self, client: paho.Client, userdata: Any, flags: Any, reason: Any, properties: Any
    ) -> None:
        was_up = self._connected.is_set()
        self._connected.clear()
        if was_up and self._error != "closed":
            self._error = f"connection lost ({reason})"  # a refusal keeps its own message
        # What was cached may have changed while nobody listened: none of it is current now.
        now = self._clock()
        with self._lock:
            lost = [
                unverifiable(
                    f.entity,
                    f.attribute,
                    channel=Channel.IOT,
                    source=f.source.partition(" (")[0],
                    reason="broker connection lost",
                    timestamp=now,
                )
                for f in self._cache.values()
                if not f.stale  # already unverifiable: nothing new to say
            ]
            for fact in lost:
                self._cache[(fact.entity, fact.attribute)] = fact
        self._emit(lost)

    def _on_message(self, client: paho.Client, userdata: Any, message: Any) -> None:
        self.ingest(str(message.topic), bytes(message.payload))

    # ------------------------------------------------------------------ message handling

    def ingest(self, topic: str, payload: bytes | str) -> None:
        """Handle one message as if it came from the broker (for replaying captured traffic)."""
        data = payload.encode() if isinstance(payload, str) else payload
        if self._awaiting and topic.startswith(f"{self._prefix}/") and topic.endswith("/config"):
            self._discovered(topic, data)
            return
        with self._lock:
            routes = list(self._routes.get(topic, []))
            devices = dict(self._devices)
        for target, role in routes:
            if role == "bridge":
                self._bridge(target, topic, data)
            elif target not in devices:
                continue  # removed from discovery: its facts stay unverifiable
            elif role == "availability":
                self._availability(devices[target], topic, data)
            else:
                self._state(devices[target], topic, data, attributes=role == "attributes")

    def _discovered(self, topic: str, payload: bytes) -> None:
        """A Home Assistant discovery config: learn (or update) the topics of an awaited device."""
        parts = topic.split("/")
        if len(parts) not in (4, 5):
            return
        component, object_id = parts[1], parts[-2]
        parsed = _json(payload.decode("utf-8", errors="replace")) if payload.strip() else None
        config = expand_discovery(parsed) if isinstance(parsed, dict) else {}
        ids = [config.get("unique_id"), config.get("object_id"), object_id]
        with self._lock:
            entity = next((self._awaiting[i] for i in ids if i in self._awaiting), None)
            entity = entity or self._configs.get(topic)  # an empty payload removes a device
            if entity is not None:
                self._configs[topic] = entity
        if entity is None:
            return  # a device nobody asked this provider about
        try:
            spec = MqttDevice.from_discovery(entity, component, config)
        except ValueError as exc:
            why = "removed from discovery" if not payload.strip() else f"discovery config: {exc}"
            with self._lock:
                self._devices.pop(entity, None)
                self._offline[entity] = why
            self._emit(self._markers(entity, why))
            return
        with self._lock:
            self._devices[entity] = spec
            if self._offline.get(entity, "").startswith(_DISCOVERY_PROBLEMS):
                del self._offline[entity]  # availability problems stay until it is online
            new = self._add(spec)
        client = self._client
        if client is not None and new:
            client.subscribe([(t, 1) for t in new])  # retained state follows

    def _state(self, spec: MqttDevice, topic: str, payload: bytes, *, attributes: bool) -> None:
        now = self._clock()
        stamp = now
        try:
            text = payload.decode("utf-8")
        except UnicodeDecodeError:
            readings = self._malformed(spec, "payload is not UTF-8 text")
        else:
            parsed = _json(text)
            if isinstance(parsed, dict):
                stamp = parse_time(parsed.get("last_seen")) or now
            readings = self._readings(spec, text, parsed, attributes=attributes)
        facts = [self._fact(spec.entity, r, topic, stamp, now) for r in readings]
        with self._lock:
            for fact in facts:
                self._cache[(fact.entity, fact.attribute)] = fact
        self._emit(facts)

    def _readings(
        self, spec: MqttDevice, text: str, parsed: object, *, attributes: bool
    ) -> list[Reading]:
        if attributes or spec.convention == "zigbee2mqtt":
            if not isinstance(parsed, dict):
                return self._malformed(spec, f"expected a JSON object, got {text[:40]!r}")
            if attributes:
                return [Reading(k, v) for k, v in parsed.items() if _scalar(v)]
            return z2m_readings(parsed, dict(spec.rename))
        if isinstance(parsed, dict):  # Home Assistant's JSON schema: {"state": "ON", ...}
            state = parsed.get("state")
            extra = {k: v for k, v in parsed.items() if k != "state"}
            if state is None:
                return [Reading(k, v) for k, v in extra.items() if _scalar(v)]
            return ha_readings(
                spec.domain, state, extra, device_class=spec.device_class, attribute=spec.attribute
            )
        plain = text.strip()
        plain = {spec.payload_on: "on", spec.payload_off: "off"}.get(plain, plain)
        return ha_readings(
            spec.domain, plain, device_class=spec.device_class, attribute=spec.attribute
        )

    def _malformed(self, spec: MqttDevice, why: str) -> list[Reading]:
        """Every attribute known for the device becomes unverifiable: its state is unknown now."""
        with self._lock:
            known = [a for (e, a) in self._cache if e == spec.entity]
        return [Reading(a, problem=f"malformed payload: {why}") for a in known or ["state"]]

    def _availability(self, spec: MqttDevice, topic: str, payload: bytes) -> None:
        text = payload.decode("utf-8", errors="replace").strip()
        parsed = _json(text)
        if isinstance(parsed, dict):  # Zigbee2MQTT ≥ 1.29: {"state": "online"}
            text = str(parsed.get("state", ""))
        if text == spec.payload_available:
            with self._lock:
                self._offline.pop(spec.entity, None)
            return
        why = (
            f"unavailable ({topic}: {text})"
            if text == spec.payload_not_available
            else f"unrecognised availability {text[:40]!r} on {topic}"
        )
        with self._lock:
            self._offline[spec.entity] = why
        self._emit(self._markers(spec.entity, why))

    def _bridge(self, base: str, topic: str, payload: bytes) -> None:
        text = payload.decode("utf-8", errors="replace").strip()
        parsed = _json(text)
        if isinstance(parsed, dict):
            text = str(parsed.get("state", ""))
        with self._lock:
            if text == "online":
                self._bridges_offline.pop(base, None)
                return
            self._bridges_offline[base] = f"Zigbee2MQTT bridge {text or 'unknown'} ({topic})"
            why = self._bridges_offline[base]
            entities = [s.entity for s in self._devices.values() if s.bridge == base]
        for entity in entities:
            self._emit(self._markers(entity, why))

    def _markers(self, entity: str, why: str) -> list[Fact]:
        """Replace the entity's cached facts by unverifiable markers (what it said before it
        went away is not current once it is back) and return them, to be pushed."""
        now = self._clock()
        source = self._source(entity)
        with self._lock:
            marked = [
                unverifiable(
                    f.entity,
                    f.attribute,
                    channel=Channel.IOT,
                    source=source,
                    reason=why,
                    timestamp=now,
                )
                for (e, _), f in self._cache.items()
                if e == entity
            ]
            for fact in marked:
                self._cache[(fact.entity, fact.attribute)] = fact
        return marked

    def _source(self, entity: str) -> str:
        with self._lock:
            spec = self._devices.get(entity)
        return spec.state_topic if spec is not None else f"{self._prefix}/{entity}"

    def _fact(self, entity: str, reading: Reading, topic: str, stamp: float, now: float) -> Fact:
        if reading.problem is not None:
            return unverifiable(
                entity,
                reading.attribute,
                channel=Channel.IOT,
                source=topic,
                reason=reading.problem,
                timestamp=now,
            )
        return Fact(
            entity=entity,
            attribute=reading.attribute,
            value=reading.value,
            channel=Channel.IOT,
            source=topic,
            timestamp=stamp,
        )

    # ------------------------------------------------------------------ answering

    def cached(self, entity: str, attribute: str) -> Fact | None:
        """The cached fact for ``entity.attribute`` as received (no freshness applied)."""
        with self._lock:
            return self._cache.get((entity, attribute))

    def accepts(self, request: EvidenceRequest) -> bool:
        """IoT requests that are about one of this provider's devices."""
        if request.channel is not Channel.IOT:
            return False
        named = {e for e, _ in request.reads} | set(request.arguments)
        with self._lock:
            mine = set(self._devices) | set(self._awaiting.values())
        return bool(named & mine)

    def provide(self, request: EvidenceRequest) -> Evidence:
        """Facts for the request's reads on this provider's devices, from the live cache."""
        now = self._clock()
        with self._lock:
            cache = dict(self._cache)
            offline = dict(self._offline)
            bridges = dict(self._bridges_offline)
            devices = dict(self._devices)
            awaited = {e: i for i, e in self._awaiting.items()}
        mine = set(devices) | set(awaited)
        wanted = [(e, a) for e, a in request.reads if e in mine]
        if not request.reads:
            wanted = [(e, "*") for e in request.arguments if e in mine]
        facts: list[Fact] = []
        problems: list[str] = []
        down = "" if self.connected else f"broker {self.host}:{self.port} {self._error}"
        for entity, attribute in dict.fromkeys(wanted):
            spec = devices.get(entity)
            if spec is None:  # awaited through discovery
                topic = f"{self._prefix}/…/{awaited[entity]}/config"
                why = down or offline.get(entity) or f"no discovery config on {topic} yet"
                names = ["state"] if attribute == "*" else [attribute]
                for name in names:
                    facts.append(
                        unverifiable(
                            entity,
                            name,
                            channel=Channel.IOT,
                            source=topic,
                            reason=why,
                            timestamp=now,
                        )
                    )
                    problems.append(f"{entity}.{name}: {why}")
                continue
            why = down or offline.get(entity) or (bridges.get(spec.bridge or "") or "")
            attributes = (
                sorted(a for (e, a) in cache if e == entity) if attribute == "*" else [attribute]
            )
            if not attributes:
                attributes = ["state"] if attribute == "*" else attributes
            for name in attributes:
                cached = cache.get((entity, name))
                reason = why or ("" if cached else f"nothing received on {spec.state_topic}")
                if reason:
                    facts.append(
                        unverifiable(
                            entity,
                            name,
                            channel=Channel.IOT,
                            source=spec.state_topic,
                            reason=reason,
                            timestamp=now,
                        )
                    )
                    problems.append(f"{entity}.{name}: {reason}")
                    continue
                assert cached is not None
                fact = aged(cached, now=now, max_age=self.max_age)
                if fact.stale:
                    problems.append(f"{entity}.{name}: {reason_of(fact)}")
                facts.append(fact)
        return answer(request.id, facts, problems, self.name)


def _text(value: object) -> str | None:
    return value if isinstance(value, str) and value else None


def _json(text: str) -> object:
    try:
        return json.loads(text)
    except ValueError:
        return None


def _scalar(value: object) -> bool:
    return value is None or isinstance(value, str | int | float | bool)
