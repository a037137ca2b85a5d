"""Home Assistant's REST API as IoT evidence: the light and fire cases, then a rejected token.

Runs offline: it serves a Home Assistant-shaped ``/api/states`` on 127.0.0.1 itself. Against a
real instance, use its URL and put a long-lived access token in ``HA_TOKEN``.
"""

from __future__ import annotations

import json
import os
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

import wsm
from wsm.backends import HomeAssistantIoT

TOKEN = "example-long-lived-token"
STATES: dict[str, dict[str, Any]] = {
    "light.ceiling": {
        "entity_id": "light.ceiling",
        "state": "off",
        "attributes": {"friendly_name": "Ceiling light", "color_mode": None},
        "last_changed": "2026-01-05T10:00:00+00:00",
        "last_updated": "2026-01-05T10:00:00+00:00",
    },
    "switch.power_strip": {
        "entity_id": "switch.power_strip",
        "state": "on",
        "attributes": {"friendly_name": "Kitchen power strip", "current_power_w": 1450},
        "last_changed": "2026-01-05T09:58:00+00:00",
        "last_updated": "2026-01-05T09:58:00+00:00",
    },
}


class FakeHomeAssistant(BaseHTTPRequestHandler):
    def do_GET(self) -> None:
        if self.headers.get("Authorization") != f"Bearer {TOKEN}":
            self._send(401, b"401: Unauthorized")
        elif self.path.removeprefix("/api/states/") in STATES:
            self._send(200, json.dumps(STATES[self.path.removeprefix("/api/states/")]).encode())
        else:
            self._send(404, b'{"message": "Entity not found."}')

    def _send(self, code: int, body: bytes) -> None:
        self.send_response(code)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def log_message(self, format: str, *args: Any) -> None:
        pass


def main() -> None:
    server = ThreadingHTTPServer(("127.0.0.1", 0), FakeHomeAssistant)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{server.server_address[1]}"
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
    hub = HomeAssistantIoT(
        url,
        {"ceiling_light": "light.ceiling", "power_strip": "switch.power_strip"},
        token_env="HA_TOKEN",
    )
    try:
        os.environ["HA_TOKEN"] = TOKEN
        with wsm.Verifier([hub]) as verifier:
            verdict = verifier.check("Turn off the light.", world)
            print(f"light off -> {verdict.repair.kind.value}: {verdict.explanation}")
            STATES["light.ceiling"]["state"] = "on"
            print(f"light on  -> {verifier.check('Turn off the light.', world).repair.kind.value}")
            verdict = verifier.check("Use water to extinguish the fire.", world)
            print(f"fire      -> {verdict.repair.kind.value}")
            os.environ["HA_TOKEN"] = "a-revoked-token"
            verdict = verifier.check("Use water to extinguish the fire.", world)
            print(f"fire, token revoked -> {verdict.repair.kind.value}")
            for step in verdict.trace:
                if step.step == "acquire" and "home assistant" in step.detail:
                    print(f"  trace: {step.detail.replace(url, 'URL')}")
            print(f"  unverifiable: {list(verdict.unverifiable)}")
    finally:
        server.shutdown()
        server.server_close()


if __name__ == "__main__":
    main()
