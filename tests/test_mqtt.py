"""MqttIoT against a real Mosquitto broker on 127.0.0.1 that each test starts and stops."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest
from _mosquitto import Broker, eventually, find_mosquitto, free_port, publish
from hypothesis import given, settings
from hypothesis import strategies as st

import wsm
from wsm.backends.mqtt import MqttDevice, MqttIoT, MqttTls

pytest.importorskip("paho.mqtt")

MOSQUITTO = find_mosquitto()
needs_broker = pytest.mark.skipif(MOSQUITTO is None, reason="mosquitto is not installed")

LIGHT = "zigbee2mqtt/ceiling_light"


@pytest.fixture
def broker() -> Iterator[Broker]:
    assert MOSQUITTO is not None
    b = Broker(MOSQUITTO).start()
    try:
        yield b
    finally:
        b.cleanup()


def light_world() -> wsm.WorldState:
    return wsm.WorldState(
        [
            wsm.Entity(id="living_room", kind="room", category="living room"),
            wsm.Entity(id="ceiling_light", kind="device", category="light", name="ceiling light"),
        ]
    )


def fire_world() -> wsm.WorldState:
    world = wsm.WorldState(
        [
            wsm.Entity(id="kitchen", kind="room", category="kitchen"),
            wsm.Entity(id="fire", category="fire"),
            wsm.Entity(id="extinguisher", category="co2 extinguisher", name="CO2 extinguisher"),
            wsm.Entity(id="power_strip", kind="device", category="power strip"),
        ]
    )
    world.observe(
        wsm.Fact(entity="fire", attribute="burning", value=True, channel=wsm.Channel.PERCEPTION)
    )
    world.relate(wsm.Relation(subject="fire", relation="near", object="power_strip"))
    return world


@pytest.fixture
def light(broker: Broker) -> Iterator[MqttIoT]:
    provider = MqttIoT([MqttDevice.zigbee2mqtt("ceiling_light")], port=broker.port)
    provider.setup()
    try:
        yield provider
    finally:
        provider.close()


def power_is(provider: MqttIoT, value: object) -> bool:
    fact = provider.cached("ceiling_light", "power")
    return fact is not None and fact.value == value


@needs_broker
def test_retained_state_then_a_change_changes_the_verdict(broker: Broker) -> None:
    publish(broker, LIGHT, json.dumps({"state": "ON", "brightness": 200, "linkquality": 90}))
    provider = MqttIoT(["ceiling_light"], port=broker.port)
    with wsm.Verifier([provider]) as verifier:  # setup() connects; the retained state arrives
        assert eventually(lambda: power_is(provider, "on"))
        assert verifier.check("Turn off the light.", light_world()).proceed
        publish(broker, LIGHT, json.dumps({"state": "OFF", "brightness": 0}))
        assert eventually(lambda: power_is(provider, "off"))
        verdict = verifier.check("Turn off the light.", light_world())
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
    assert "ceiling_light.power=off (iot:zigbee2mqtt/ceiling_light)" in verdict.explanation
    assert not provider.connected  # the verifier closed it


@needs_broker
def test_broker_down_leaves_the_fact_unverifiable(broker: Broker, light: MqttIoT) -> None:
    publish(broker, LIGHT, json.dumps({"state": "OFF"}))
    assert eventually(lambda: power_is(light, "off"))
    broker.stop()
    assert eventually(lambda: not light.connected)
    verdict = wsm.Verifier([light]).check("Turn off the light.", light_world())
    # the old "off" is not used: the state is unknown, and the verdict says so
    assert verdict.repair.kind is not wsm.RepairKind.INFORM_NO_ACTION
    assert "currently on" in " ".join(verdict.unverifiable), verdict.unverifiable
    acquired = [t.detail for t in verdict.trace if t.step == "acquire"]
    assert any("broker 127.0.0.1" in d and "connection lost" in d for d in acquired), acquired


@needs_broker
def test_broker_down_at_setup_never_crashes_and_a_safety_check_fails_closed(
    broker: Broker,
) -> None:
    broker.stop()
    provider = MqttIoT(["power_strip"], port=broker.port, connect_timeout=0.2)
    with wsm.Verifier([provider]) as verifier:
        verdict = verifier.check("Use water to extinguish the fire.", fire_world())
    assert not verdict.proceed
    assert not verdict.admissible
    assert verdict.unverifiable
    assert any("not connected" in t.detail or "connect" in t.detail for t in verdict.trace)


@needs_broker
def test_reconnects_when_the_broker_comes_back(broker: Broker, light: MqttIoT) -> None:
    broker.stop()
    assert eventually(lambda: not light.connected)
    cached = light.cached("ceiling_light", "power")
    assert cached is None or cached.stale  # nothing from before the outage is current
    broker.start()
    assert eventually(lambda: light.connected, within=15)
    publish(broker, LIGHT, json.dumps({"state": "OFF"}))
    assert eventually(lambda: power_is(light, "off"))
    verdict = wsm.Verifier([light]).check("Turn off the light.", light_world())
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION


@needs_broker
@pytest.mark.parametrize(
    ("topic", "payload", "reason"),
    [
        (LIGHT + "/availability", json.dumps({"state": "offline"}), "unavailable"),
        (LIGHT + "/availability", "offline", "unavailable"),  # the legacy plain payload
        ("zigbee2mqtt/bridge/state", json.dumps({"state": "offline"}), "bridge offline"),
        (LIGHT, "{not json", "malformed payload"),
        (LIGHT, json.dumps({"state": "BLINKING"}), "unrecognised state value"),
    ],
)
def test_an_unusable_device_is_unverifiable_and_the_trace_says_why(
    broker: Broker, light: MqttIoT, topic: str, payload: str, reason: str
) -> None:
    world = light_world()
    light.attach(world)
    publish(broker, LIGHT, json.dumps({"state": "OFF"}))
    assert eventually(lambda: power_is(light, "off"))
    assert world.value("ceiling_light", "power") == "off"  # pushed into the world state
    publish(broker, topic, payload)
    assert eventually(lambda: world.fact("ceiling_light", "power").stale)  # type: ignore[union-attr]
    verdict = wsm.Verifier([light]).check("Turn off the light.", world)
    assert verdict.repair.kind is not wsm.RepairKind.INFORM_NO_ACTION
    assert "currently on" in " ".join(verdict.unverifiable)
    assert any(reason in t.detail for t in verdict.trace if t.step == "acquire")


@needs_broker
def test_back_online_with_a_new_state_is_usable_again(broker: Broker, light: MqttIoT) -> None:
    publish(broker, LIGHT + "/availability", json.dumps({"state": "offline"}))
    publish(broker, LIGHT, json.dumps({"state": "OFF"}))
    assert eventually(lambda: power_is(light, "off"))
    offline = wsm.Verifier([light]).check("Turn off the light.", light_world())
    assert offline.repair.kind is not wsm.RepairKind.INFORM_NO_ACTION
    publish(broker, LIGHT + "/availability", json.dumps({"state": "online"}))
    assert eventually(lambda: "ceiling_light" not in light._offline)
    verdict = wsm.Verifier([light]).check("Turn off the light.", light_world())
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION


@needs_broker
def test_home_assistant_convention_plain_payload_decides_the_fire_case(broker: Broker) -> None:
    plug = MqttDevice.homeassistant(
        "power_strip",
        "home/kitchen/plug/state",
        domain="switch",
        availability_topic="home/kitchen/plug/availability",
        json_attributes_topic="home/kitchen/plug/attributes",
    )
    provider = MqttIoT([plug], port=broker.port)
    publish(broker, "home/kitchen/plug/state", "ON")
    publish(broker, "home/kitchen/plug/availability", "online")
    publish(broker, "home/kitchen/plug/attributes", json.dumps({"power_w": 1450}))
    with wsm.Verifier([provider]) as verifier:
        assert eventually(lambda: provider.cached("power_strip", "power_w") is not None)
        verdict = verifier.check("Use water to extinguish the fire.", fire_world())
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    assert "power_strip.energized=true (iot:home/kitchen/plug/state)" in verdict.explanation


@needs_broker
def test_home_assistant_discovery_config_gives_the_topics(broker: Broker) -> None:
    config = {
        "~": "home/kitchen/plug",
        "name": "Kitchen plug",
        "uniq_id": "plug_4711",
        "stat_t": "~/state",
        "avty": [{"t": "~/status", "pl_avail": "up", "pl_not_avail": "down"}],
        "pl_on": "1",
        "pl_off": "0",
    }
    topic = "homeassistant/switch/kitchen/power_strip/config"
    publish(broker, topic, json.dumps(config))
    publish(broker, "home/kitchen/plug/state", "1")
    publish(broker, "home/kitchen/plug/status", "up")
    provider = MqttIoT([], discover={"plug_4711": "power_strip"}, port=broker.port)
    with wsm.Verifier([provider]) as verifier:
        assert eventually(lambda: provider.cached("power_strip", "energized") is not None)
        verdict = verifier.check("Use water to extinguish the fire.", fire_world())
        assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
        assert "power_strip.energized=true (iot:home/kitchen/plug/state)" in verdict.explanation
        publish(broker, "home/kitchen/plug/status", "down")  # the config's own payloads
        assert eventually(lambda: "power_strip" in provider._offline)
        assert not verifier.check("Use water to extinguish the fire.", fire_world()).admissible
        publish(broker, topic, "")  # an empty retained config removes the device
        assert eventually(lambda: provider._offline.get("power_strip") == "removed from discovery")
        verdict = verifier.check("Use water to extinguish the fire.", fire_world())
    assert not verdict.admissible
    assert any("removed from discovery" in t.detail for t in verdict.trace)


def test_an_awaited_discovery_device_is_unverifiable_until_its_config_arrives() -> None:
    provider = MqttIoT([], discover={"plug_4711": "power_strip"})
    provider._connected.set()  # as if connected: this test is about discovery, not the network
    request = wsm.EvidenceRequest(
        id="r", check="DeviceState", channel=wsm.Channel.IOT, reads=(("power_strip", "power"),)
    )
    assert provider.accepts(request)
    answer = provider.provide(request)
    assert answer.facts[0].stale and "no discovery config" in answer.detail
    provider.ingest(
        "homeassistant/switch/plug_4711/config",
        json.dumps({"state_topic": "plug/state", "unique_id": "plug_4711"}),
    )
    provider.ingest("plug/state", "OFF")
    assert provider.provide(request).facts[0].value == "off"
    provider.ingest("homeassistant/light/unrelated/config", json.dumps({"state_topic": "x"}))
    assert [d.entity for d in provider.devices] == ["power_strip"]


PASSWD = shutil.which("mosquitto_passwd")


@needs_broker
@pytest.mark.skipif(PASSWD is None, reason="mosquitto_passwd is not installed")
def test_username_and_password_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    assert MOSQUITTO is not None and PASSWD is not None
    broker = Broker(MOSQUITTO)
    try:
        users = broker.folder / "passwords"
        subprocess.run([PASSWD, "-c", "-b", str(users), "robot", "hunter2"], check=True)
        users.chmod(0o644)  # read by mosquitto as its own user
        broker.config.write_text(
            broker.config.read_text().replace("allow_anonymous true", "allow_anonymous false")
            + f"password_file {users}\n"
        )
        broker.start()
        monkeypatch.setenv("WSM_TEST_MQTT_PASSWORD", "hunter2")
        robot = MqttIoT(
            ["power_strip"],
            port=broker.port,
            username="robot",
            password_env="WSM_TEST_MQTT_PASSWORD",
        )
        with wsm.Verifier([robot]) as verifier:
            assert robot.connected
            robot.ingest("zigbee2mqtt/power_strip", json.dumps({"state": "ON"}))
            assert verifier.check(
                "Use water to extinguish the fire.", fire_world()
            ).repair.kind is (wsm.RepairKind.REFUSE_WITH_ALTERNATIVE)
        intruder = MqttIoT(
            ["power_strip"],
            port=broker.port,
            username="robot",
            password="guess",
            connect_timeout=0.5,
        )
        with wsm.Verifier([intruder]) as verifier:
            assert eventually(lambda: "refused" in intruder._error)
            verdict = verifier.check("Use water to extinguish the fire.", fire_world())
        assert not verdict.proceed and not verdict.admissible
        trace = " ".join(t.detail for t in verdict.trace)
        assert "broker refused the connection (Not authorized)" in trace
        assert "guess" not in trace and "hunter2" not in trace
        assert "hunter2" not in repr(robot) and "guess" not in repr(intruder)
    finally:
        broker.cleanup()


@needs_broker
@pytest.mark.skipif(shutil.which("openssl") is None, reason="openssl is not installed")
def test_tls_connection_with_a_private_ca() -> None:
    assert MOSQUITTO is not None
    broker = Broker(MOSQUITTO)
    try:
        run_tls_check(broker)
    finally:
        broker.cleanup()


def run_tls_check(broker: Broker) -> None:
    key, cert = broker.folder / "server.key", broker.folder / "server.crt"
    subprocess.run(
        [
            *("openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1"),
            *("-keyout", str(key), "-out", str(cert), "-subj", "/CN=localhost"),
            *("-addext", "subjectAltName=IP:127.0.0.1,DNS:localhost"),
        ],
        check=True,
        capture_output=True,
    )
    key.chmod(0o644)  # mosquitto started as root reads it as its own user
    tls_port = free_port()
    with broker.config.open("a", encoding="utf-8") as config:
        config.write(f"listener {tls_port} 127.0.0.1\ncertfile {cert}\nkeyfile {key}\n")
    broker.start()
    publish(broker, LIGHT, json.dumps({"state": "OFF"}))  # on the plain listener
    secure = MqttIoT(["ceiling_light"], port=tls_port, tls=MqttTls(ca_certs=str(cert)))
    plain = MqttIoT(["ceiling_light"], port=tls_port, connect_timeout=0.3)
    with wsm.Verifier([secure]) as verifier:
        assert eventually(lambda: power_is(secure, "off"))
        verdict = verifier.check("Turn off the light.", light_world())
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
    plain.setup()  # no TLS against a TLS listener: never connects, never crashes
    try:
        assert not plain.connected
    finally:
        plain.close()


def test_payload_mapping_follows_the_data_table() -> None:
    clock = iter([100.0] * 20).__next__
    provider = MqttIoT(
        [MqttDevice.zigbee2mqtt("door", "front_door"), MqttDevice.zigbee2mqtt("lock", "lock")],
        clock=clock,
    )
    provider.ingest("zigbee2mqtt/front_door", json.dumps({"contact": True, "battery": 97}))
    provider.ingest("zigbee2mqtt/lock", json.dumps({"lock_state": "unlocked", "state": "UNLOCK"}))
    assert provider.cached("door", "open").value is False  # type: ignore[union-attr]
    assert provider.cached("door", "battery").value == 97  # type: ignore[union-attr]
    assert provider.cached("lock", "locked").value is False  # type: ignore[union-attr]
    # "UNLOCK" is no light state: the table's power/energized mapping does not guess
    assert provider.cached("lock", "power").stale  # type: ignore[union-attr]


SCALARS = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**6), 10**6),
    st.floats(allow_nan=False, allow_infinity=False),
    st.sampled_from(["ON", "OFF", "on", "TOGGLE", "locked", "unlocked", ""]),
)


@settings(max_examples=40, deadline=None)
@given(
    payload=st.dictionaries(
        st.sampled_from(["state", "contact", "lock_state", "power", "brightness", "x"]), SCALARS
    )
)
def test_property_any_z2m_payload_is_stamped_and_never_guessed(payload: dict[str, object]) -> None:
    provider = MqttIoT(["plug"], clock=lambda: 5.0)
    provider.ingest("zigbee2mqtt/plug", json.dumps(payload))
    for attribute in ("power", "energized", "open", "locked", "power_w", "brightness", "x"):
        fact = provider.cached("plug", attribute)
        if fact is None:
            continue
        assert fact.timestamp == 5.0
        if attribute == "power":
            assert fact.stale or fact.value in ("on", "off")
        if attribute in ("energized", "open", "locked"):
            assert fact.stale or isinstance(fact.value, bool)


def test_last_seen_is_the_fact_time_and_max_age_makes_it_unverifiable() -> None:
    now = [1_700_000_100.0]
    provider = MqttIoT(["ceiling_light"], max_age=60, clock=lambda: now[0])
    provider._connected.set()  # as if connected: this test is about ages, not the network
    provider.ingest(LIGHT, json.dumps({"state": "ON", "last_seen": "2023-11-14T22:13:20Z"}))
    assert provider.cached("ceiling_light", "power").timestamp == 1_700_000_000.0  # type: ignore[union-attr]
    request = wsm.EvidenceRequest(
        id="r",
        check="DeviceState",
        arguments=("ceiling_light",),
        channel=wsm.Channel.IOT,
        reads=(("ceiling_light", "power"),),
    )
    stale = provider.provide(request)
    assert stale.facts[0].stale and "stale: 100 s old, limit 60 s" in stale.detail
    now[0] = 1_700_000_050.0
    assert provider.provide(request).facts[0].value == "on"


def test_configuration_errors_are_clear() -> None:
    with pytest.raises(wsm.ConfigurationError, match="at least one device"):
        MqttIoT([])
    with pytest.raises(wsm.ConfigurationError, match="listed twice"):
        MqttIoT(["a", "a"])
    with pytest.raises(wsm.ConfigurationError, match="not both"):
        MqttIoT(["a"], password="x", password_env="Y")
    with pytest.raises(wsm.ConfigurationError, match="WSM_TEST_UNSET_PASSWORD"):
        MqttIoT(["a"], username="u", password_env="WSM_TEST_UNSET_PASSWORD").setup()
    with pytest.raises(wsm.ConfigurationError, match="TLS"):
        MqttIoT(["a"], tls=MqttTls(ca_certs="/nonexistent/ca.pem")).setup()


def test_requests_about_other_devices_are_not_taken() -> None:
    provider = MqttIoT(["ceiling_light"])
    other = wsm.EvidenceRequest(
        id="r", check="DeviceState", channel=wsm.Channel.IOT, reads=(("tv", "power"),)
    )
    mine = other.model_copy(update={"reads": (("ceiling_light", "power"),)})
    assert not provider.accepts(other)
    assert provider.accepts(mine)
    assert not provider.accepts(mine.model_copy(update={"channel": wsm.Channel.POLICY}))


def test_import_wsm_does_not_import_paho() -> None:
    code = (
        "import sys, wsm, wsm.backends as b; b.MqttIoT, b.CasbinPolicy, b.HomeAssistantIoT; "
        "assert 'paho' not in sys.modules and 'casbin' not in sys.modules, 'extra imported'"
    )
    subprocess.run([sys.executable, "-c", code], check=True)


def test_missing_paho_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "paho.mqtt.client", None)
    with pytest.raises(wsm.MissingExtraError, match=r"wsm\[mqtt\]"):
        MqttIoT(["a"]).setup()


@needs_broker
def test_the_documented_example_prints_what_the_docs_show() -> None:
    root = Path(__file__).resolve().parent.parent
    doc = (root / "docs" / "integrations.md").read_text(encoding="utf-8")
    block = doc.split("$ python examples/providers/mqtt_zigbee2mqtt.py\n", 1)[1].split("```")[0]
    done = subprocess.run(
        [sys.executable, "examples/providers/mqtt_zigbee2mqtt.py"],
        capture_output=True,
        text=True,
        check=True,
        cwd=root,
        env={**os.environ, "PYTHONPATH": str(root)},
    )
    assert done.stdout.splitlines() == block.rstrip("\n").splitlines()
