"""Quickstart: check one instruction against a world state built in code.

The person says "Turn off the light." believing it is on; the smart-home hub reports it is already
off. The robot should not act redundantly, and should say so.

Run with::

    PYTHONPATH=. python examples/quickstart.py
"""

from __future__ import annotations

import wsm
from wsm.testing import FakeIoT


def build_world() -> wsm.WorldState:
    """What the robot knows before asking anyone: a room and a light it knows exists."""
    return wsm.WorldState(
        entities=[
            wsm.Entity(id="living_room", kind="room", category="room", name="living room"),
            wsm.Entity(id="ceiling_light", kind="device", category="light", name="ceiling light"),
        ],
        relations=[
            wsm.Relation(
                subject="ceiling_light",
                relation="located_in",
                object="living_room",
                channel=wsm.Channel.IOT,
                source="inventory",
            )
        ],
    )


def main() -> None:
    world = build_world()
    # The light's state is not in W_r yet: it is held by an IoT provider, which the verifier asks
    # when the instruction's assumptions need it.
    hub = FakeIoT(
        [
            wsm.Fact(
                entity="ceiling_light",
                attribute="power",
                value="off",
                channel=wsm.Channel.IOT,
                source="hub/ceiling_light",
            )
        ],
        name="home hub",
    )
    verifier = wsm.Verifier([hub])
    verdict = verifier.check("Turn off the light.", world)

    primary = verdict.primary_type.value if verdict.primary_type else "none"
    print(f"primary type: {primary}")
    print(f"repair:       {verdict.repair.kind.value}")
    print(f"explanation:  {verdict.explanation}")
    print(f"proceed:      {verdict.proceed}")
    # The check wrote what it learned into its own layer; the caller's state is unchanged.
    print(f"facts added to the caller's world state: {len(world.facts())}")


if __name__ == "__main__":
    main()
