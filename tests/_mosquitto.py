"""A real Mosquitto broker on 127.0.0.1 for tests: started, stopped and restarted by the test.

Looks for ``mosquitto`` on PATH and in /usr/sbin (where the Debian package puts it); tests that
need it skip cleanly when it is not installed.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

__all__ = ["Broker", "eventually", "find_mosquitto", "free_port", "publish"]


def find_mosquitto() -> str | None:
    """The mosquitto binary, or None."""
    found = shutil.which("mosquitto")
    if found:
        return found
    for candidate in ("/usr/sbin/mosquitto", "/usr/local/sbin/mosquitto"):
        if os.access(candidate, os.X_OK):
            return candidate
    return None


def free_port() -> int:
    """A TCP port on 127.0.0.1 nobody listens on right now."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


class Broker:
    """One mosquitto process on a free 127.0.0.1 port (anonymous, no persistence)."""

    def __init__(self, binary: str, *, extra_config: str = "") -> None:
        self.binary = binary
        self.host = "127.0.0.1"
        self.port = free_port()
        self._dir = tempfile.TemporaryDirectory(prefix="wsm-mosquitto-")
        self.folder = Path(self._dir.name)
        """Readable by the broker: mosquitto started as root drops to its own user before it
        reads certificates and keys."""
        self.folder.chmod(0o755)
        self.config = self.folder / "mosquitto.conf"
        self.config.write_text(
            f"listener {self.port} 127.0.0.1\n"
            "allow_anonymous true\n"
            "persistence false\n"
            "set_tcp_nodelay true\n"
            "log_dest none\n" + extra_config,
            encoding="utf-8",
        )
        self._process: subprocess.Popen[bytes] | None = None

    def start(self) -> Broker:
        """Start the broker and wait until it accepts connections."""
        self._process = subprocess.Popen(
            [self.binary, "-c", str(self.config)],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            if self._process.poll() is not None:
                raise RuntimeError(f"mosquitto exited with {self._process.returncode}")
            try:
                with socket.create_connection((self.host, self.port), timeout=0.2) as s:
                    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                    return self
            except OSError:
                time.sleep(0.01)
        self.stop()
        raise RuntimeError("mosquitto did not start listening")

    def stop(self) -> None:
        """Stop the broker (its retained messages go with it: persistence is off)."""
        if self._process is not None and self._process.poll() is None:
            self._process.terminate()
            try:
                self._process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait(timeout=5)
        self._process = None

    def cleanup(self) -> None:
        self.stop()
        self._dir.cleanup()


def publish(broker: Broker, topic: str, payload: str, *, retain: bool = True) -> None:
    """Publish one message (QoS 1) and wait until the broker has it."""
    import paho.mqtt.client as mqtt
    from paho.mqtt.enums import CallbackAPIVersion

    client = mqtt.Client(CallbackAPIVersion.VERSION2)
    client.connect(broker.host, broker.port)
    client.loop_start()
    try:
        client.publish(topic, payload, qos=1, retain=retain).wait_for_publish(timeout=5)
    finally:
        client.disconnect()
        client.loop_stop()


def eventually(condition: Callable[[], Any], *, within: float = 5.0) -> Any:
    """Poll ``condition`` until it returns something truthy (a wait, not a timing assertion)."""
    deadline = time.monotonic() + within
    while True:
        value = condition()
        if value or time.monotonic() > deadline:
            return value
        time.sleep(0.005)
