"""A skeleton evidence provider: a smart-home hub on the IoT channel.

Copy this file and replace the in-memory ``HUB`` dict with your hub's client (Home Assistant,
zigbee2mqtt, a vendor cloud API). The shape stays the same:

* build cheaply in ``__init__`` (no network), connect in ``setup()``, disconnect in ``close()``;
* implement the one abstract method, ``provide(request) -> Evidence``;
* answer the ``(entity, attribute)`` pairs in ``request.reads``; ``"*"`` means "everything you
  know about that entity";
* leave out what you do not know (the verifier records it as "looked, nothing on record");
* stamp every fact with its channel, source, timestamp and confidence.

Run the demo with::

    PYTHONPATH=. python docs/skeleton_provider.py
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from typing import Any

import wsm

HUB: dict[str, dict[str, Any]] = {
    "ceiling_light": {"power": "off", "brightness": 0},
    "tv": {"power": "on", "app": "news"},
}
"""Stands in for the hub: device id -> current state attributes."""


class HubProvider(wsm.IoTProvider):
    """Reads device states from a smart-home hub.

    Args:
        devices: the hub's device table (here a dict; in real code, a client and its settings).
        confidence: how far the hub's reports are trusted (a stale or flaky hub gets less).
    """

    def __init__(self, devices: Mapping[str, Mapping[str, Any]], *, confidence: float = 0.98):
        self._source = devices
        self._confidence = confidence
        self._states: Mapping[str, Mapping[str, Any]] | None = None

    @property
    def name(self) -> str:
        return "home hub"

    def setup(self) -> None:
        """Called by ``Verifier.setup()`` (or ``with Verifier(...)``): connect here."""
        self._states = self._source

    def close(self) -> None:
        """Called by ``Verifier.close()``: release the connection here."""
        self._states = None

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        """Answer one evidence request routed to the IoT channel.

        Called by ``Verifier.check`` once per IoT request the reasoner made, unless every fact it
        reads is already known (and fresh) in the world state. Raising is allowed: the verifier
        records the request as ``error`` and the facts it would have read stay unknown.
        """
        if self._states is None:
            raise wsm.ProviderError("hub not connected; call Verifier.setup() first")
        now = time.time()
        facts: list[wsm.Fact] = []
        for entity, attribute in request.reads:
            state = self._states.get(entity)
            if state is None:
                continue  # not one of our devices
            wanted = state.keys() if attribute == "*" else [attribute]
            for name in wanted:
                if name in state:
                    facts.append(
                        wsm.Fact(
                            entity=entity,
                            attribute=name,
                            value=state[name],
                            channel=wsm.Channel.IOT,
                            source=f"hub/{entity}",
                            timestamp=now,
                            confidence=self._confidence,
                        )
                    )
        if not facts and not any(entity in self._states for entity, _ in request.reads):
            # Nothing asked about is ours: say so, rather than claim "nothing on record".
            return wsm.Evidence(request=request.id, status="unavailable", detail="unknown devices")
        return wsm.Evidence(request=request.id, facts=tuple(facts))


def demo_world() -> wsm.WorldState:
    """The robot's own view: it knows the light exists and where, not whether it is on."""
    return wsm.WorldState(
        entities=[
            wsm.Entity(id="living_room", kind="room", category="room", name="living room"),
            wsm.Entity(id="ceiling_light", kind="device", category="light", name="ceiling light"),
        ],
        relations=[
            wsm.Relation(subject="ceiling_light", relation="located_in", object="living_room")
        ],
    )


if __name__ == "__main__":
    world = demo_world()
    with wsm.Verifier([HubProvider(HUB)]) as verifier:
        verdict = verifier.check("Turn off the light.", world)
        print(f"light off -> repair: {verdict.repair.kind.value}")
        print(f"             {verdict.explanation}")
    HUB["ceiling_light"]["power"] = "on"
    with wsm.Verifier([HubProvider(HUB)]) as verifier:
        verdict = verifier.check("Turn off the light.", world)
        print(f"light on  -> repair: {verdict.repair.kind.value}")
