"""The reasoner interface: the paper's two operations, Hypothesize and Revise.

A reasoner proposes; the core decides. Whatever a reasoner returns, :class:`wsm.Verifier` evaluates
every constraint itself against the evidence in ``W_r`` and drops types no evidence backs.
"""

from __future__ import annotations

import asyncio
from abc import ABC, abstractmethod
from collections.abc import Sequence

from ._enums import Channel
from ._model import Evidence, Hypothesis, InteractionContext, Revision
from ._world import WorldState

__all__ = ["Reasoner", "WorldSummary"]


class WorldSummary:
    """A compact, read-only summary of ``W_r`` for a reasoner, with the state itself at hand.

    ``sections()`` gives the paper's five parts as short text lines (perception facts, IoT/digital
    facts, execution status, roles/policies/norms, multi-user info); structured reasoners can read
    ``world`` directly. Reasoners must not write to ``world``: the model never adds facts to W_r.
    """

    def __init__(self, world: WorldState) -> None:
        self.world = world

    def sections(self) -> dict[str, list[str]]:
        """The summary as labelled lists of short descriptors."""
        w = self.world
        objects = sorted(
            e.label for e in w.entities() if e.kind not in ("robot", "policy", "person")
        )
        people = sorted(e.id for e in w.people())

        def lines(channels: set[Channel]) -> list[str]:
            return [
                f"{f.entity}.{f.attribute}={f.value}"
                for f in w.sensing() + w.digital() + w.normative()
                if f.channel in channels
            ]

        return {
            "perception": [f"objects={{{', '.join(objects)}}}", *lines({Channel.PERCEPTION})],
            "iot": lines({Channel.IOT}),
            "execution": lines({Channel.EXECUTION}),
            "norms": [f"policy {p.id}" for p in w.policies()] + lines({Channel.POLICY}),
            "multi_user": [f"present: {', '.join(people)}"] if people else [],
        }

    def text(self) -> str:
        """The summary as the indented text block a prompt embeds."""
        labels = {
            "perception": "Perception facts",
            "iot": "IoT/digital facts",
            "execution": "Execution status / preconditions",
            "norms": "Roles/policies/norms",
            "multi_user": "Multi-user info",
        }
        out = []
        for key, items in self.sections().items():
            out.append(f"- {labels[key]}: {'; '.join(items) if items else 'none'}.")
        return "\n".join(out)


class Reasoner(ABC):
    """Estimates the human-assumption state and revises it against evidence.

    Implement :meth:`hypothesize` and :meth:`revise`. Both may raise; the verifier then fails
    closed (it never proceeds because a reasoner failed).
    """

    @property
    def name(self) -> str:
        """Used in traces; defaults to the class name."""
        return type(self).__name__

    @abstractmethod
    def hypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        """Stage I: assumptions by kind, candidate types, at most five evidence requests."""

    @abstractmethod
    def revise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        """Stage II: which candidate types the evidence supports, and the recommended handling."""

    async def ahypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        """Async variant; the default runs :meth:`hypothesize` in a worker thread."""
        return await asyncio.to_thread(self.hypothesize, instruction, context, world)

    async def arevise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        """Async variant; the default runs :meth:`revise` in a worker thread."""
        return await asyncio.to_thread(self.revise, hypothesis, evidence, world)
