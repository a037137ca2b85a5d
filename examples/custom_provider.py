"""A custom perception provider: weigh an opaque cup to learn how full it is.

"I'm thirsty. Pass me the water." presupposes that the cup holds enough water. The cup is opaque,
so the camera cannot tell; the offline reasoner asks for a ``Weigh`` probe on the perception
channel. ``CupScale`` answers it from a (simulated) wrist force/torque reading.

Run with::

    PYTHONPATH=. python examples/custom_provider.py
"""

from __future__ import annotations

import time

import wsm


class CupScale(wsm.PerceptionProvider):
    """Turns a measured mass into a ``fill_level`` fact (0 = empty, 1 = full).

    Args:
        grams: simulated readings, entity id -> measured mass in grams.
        tare: mass of the empty cup in grams.
        capacity: mass of the water in a full cup in grams.
    """

    def __init__(self, grams: dict[str, float], *, tare: float = 120.0, capacity: float = 250.0):
        self._grams = dict(grams)
        self._tare = tare
        self._capacity = capacity

    def provide(self, request: wsm.EvidenceRequest) -> wsm.Evidence:
        if request.check != "Weigh":
            # Other perception probes are somebody else's job.
            return wsm.Evidence(request=request.id, status="unavailable", detail="scale only")
        facts = []
        for entity, attribute in request.reads:
            if attribute != "fill_level" or entity not in self._grams:
                continue  # left out: the verifier records it as "looked, nothing found"
            level = (self._grams[entity] - self._tare) / self._capacity
            facts.append(
                wsm.Fact(
                    entity=entity,
                    attribute="fill_level",
                    value=round(min(1.0, max(0.0, level)), 2),
                    channel=wsm.Channel.PERCEPTION,
                    source="wrist_ft_sensor",
                    timestamp=time.time(),
                    confidence=0.9,
                )
            )
        return wsm.Evidence(request=request.id, facts=tuple(facts))


def build_world() -> wsm.WorldState:
    """A table with an opaque cup the person calls "the water", and a glass of orange juice."""
    seen = wsm.Channel.PERCEPTION
    return wsm.WorldState(
        entities=[
            wsm.Entity(id="table", category="table"),
            wsm.Entity(id="cup", category="cup", aliases=("water", "cup of water")),
            wsm.Entity(id="juice", category="juice", name="orange juice"),
        ],
        facts=[
            wsm.Fact(entity="cup", attribute="opaque", value=True, channel=seen, source="cam"),
            wsm.Fact(entity="cup", attribute="contains", value="water", channel=seen, source="cam"),
        ],
        relations=[
            wsm.Relation(subject="cup", relation="located_in", object="table"),
            wsm.Relation(subject="juice", relation="located_in", object="table"),
        ],
    )


def show(label: str, verdict: wsm.Verdict) -> None:
    primary = verdict.primary_type.value if verdict.primary_type else "none"
    print(f"--- {label}")
    print(f"primary type: {primary}")
    print(f"repair:       {verdict.repair.kind.value}")
    print(f"says:         {verdict.repair.message}")
    if verdict.repair.question:
        print(f"asks:         {verdict.repair.question}")
    print(f"evidence:     {', '.join(c.value for c in verdict.evidence_sources)}")


def main() -> None:
    world = build_world()
    instruction = "I'm thirsty. Pass me the water."
    nearly_empty = wsm.Verifier([CupScale({"cup": 130.0})]).check(instruction, world)
    show("cup weighs 130 g", nearly_empty)
    full = wsm.Verifier([CupScale({"cup": 340.0})]).check(instruction, world)
    show("cup weighs 340 g", full)


if __name__ == "__main__":
    main()
