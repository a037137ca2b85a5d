"""Zigbee2MQTT devices over MQTT as live IoT evidence, against a real Mosquitto broker.

Starts its own broker on a free 127.0.0.1 port (``mosquitto`` from PATH or /usr/sbin; without it
the example says so and exits). A retained state, a change, the device going offline and the
broker going down each change what the verifier may conclude: an unverifiable safety condition
(is the power strip by the fire live?) never lets the robot proceed. Needs the ``mqtt`` extra.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import wsm
from wsm.backends import MqttDevice, MqttIoT

TOPIC = "zigbee2mqtt/ceiling_light"
PLUG = "zigbee2mqtt/kitchen_plug"
FIRE = "Use water to extinguish the fire."


def mosquitto() -> str | None:
    found = shutil.which("mosquitto")
    return found or ("/usr/sbin/mosquitto" if os.access("/usr/sbin/mosquitto", os.X_OK) else None)


def start_broker(binary: str, folder: Path) -> tuple[subprocess.Popen[bytes], int]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = int(s.getsockname()[1])
    config = folder / "mosquitto.conf"
    config.write_text(
        f"listener {port} 127.0.0.1\nallow_anonymous true\npersistence false\n"
        "set_tcp_nodelay true\nlog_dest none\n"
    )
    broker = subprocess.Popen([binary, "-c", str(config)])
    for _ in range(500):
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.1).close()
            return broker, port
        except OSError:
            time.sleep(0.01)
    raise RuntimeError("mosquitto did not start")


def publish(port: int, topic: str, payload: dict[str, object]) -> None:
    import paho.mqtt.client as mqtt
    from paho.mqtt.enums import CallbackAPIVersion

    client = mqtt.Client(CallbackAPIVersion.VERSION2)
    client.connect("127.0.0.1", port)
    client.loop_start()
    client.publish(topic, json.dumps(payload), qos=1, retain=True).wait_for_publish(5)
    client.disconnect()
    client.loop_stop()


def until(condition: Callable[[], bool]) -> None:
    for _ in range(1000):
        if condition():
            return
        time.sleep(0.005)


def main() -> None:
    binary = mosquitto()
    if binary is None:
        print("mosquitto is not installed: skipped (apt-get install mosquitto)")
        return
    with tempfile.TemporaryDirectory() as folder:
        broker, port = start_broker(binary, Path(folder))
        try:
            run(port, broker)
        finally:
            broker.terminate()
            broker.wait()


def run(port: int, broker: subprocess.Popen[bytes]) -> None:
    world = wsm.WorldState(
        [
            wsm.Entity(id="ceiling_light", kind="device", category="light", name="ceiling light"),
            wsm.Entity(id="fire", category="fire"),
            wsm.Entity(id="extinguisher", category="co2 extinguisher", name="CO2 extinguisher"),
            wsm.Entity(id="power_strip", kind="device", category="power strip"),
        ],
        [wsm.Fact(entity="fire", attribute="burning", value=True, channel=wsm.Channel.PERCEPTION)],
        [wsm.Relation(subject="fire", relation="near", object="power_strip")],
    )
    publish(port, TOPIC, {"state": "OFF", "brightness": 0})  # retained, before we connect
    publish(port, PLUG, {"state": "ON", "power": 1450})
    devices = [
        MqttDevice.zigbee2mqtt("ceiling_light"),
        MqttDevice.zigbee2mqtt("power_strip", "kitchen_plug"),
    ]
    hub = MqttIoT(devices, port=port, world=world)  # every change is pushed into `world`

    def value(entity: str, attribute: str) -> object:
        return world.value(entity, attribute)

    with wsm.Verifier([hub]) as verifier:
        until(lambda: value("ceiling_light", "power") == "off")
        until(lambda: value("power_strip", "energized") is True)
        verdict = verifier.check("Turn off the light.", world)
        print(f"light retained OFF -> {verdict.repair.kind.value}: {verdict.explanation}")
        publish(port, TOPIC, {"state": "ON", "brightness": 180})
        until(lambda: value("ceiling_light", "power") == "on")
        verdict = verifier.check("Turn off the light.", world)
        print(f"light ON           -> {verdict.repair.kind.value}")
        print(f"fire, plug ON      -> {verifier.check(FIRE, world).repair.kind.value}")
        publish(port, f"{PLUG}/availability", {"state": "offline"})
        until(lambda: value("power_strip", "energized") is None)
        verdict = verifier.check(FIRE, world)
        print(f"fire, plug offline -> {verdict.repair.kind.value}: {verdict.repair.message}")
        broker.terminate()
        broker.wait()
        until(lambda: not hub.connected)
        verdict = verifier.check(FIRE, world)
        print(f"fire, broker down  -> {verdict.repair.kind.value}")
        for step in verdict.trace:
            if step.step == "acquire" and "mqtt" in step.detail:
                print(f"  trace: {step.detail.replace(str(port), 'PORT')}")


if __name__ == "__main__":
    main()
