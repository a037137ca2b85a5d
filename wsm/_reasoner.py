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
from ._textualise import TextualiseTable, textualise
from ._world import WorldState

__all__ = ["Reasoner", "WorldSummary"]


class WorldSummary:
    """A compact, read-only summary of ``W_r`` for a reasoner, with the state itself at hand.

    ``sections()`` gives the paper's five parts as short text lines (perception facts, IoT/digital
    facts, execution status, roles/policies/norms, multi-user info), plus the entities by id and
    the numeric sensor readings in words (see :func:`wsm.textualise`); structured reasoners can
    read ``world`` directly. Reasoners must not write to ``world``: the model never adds facts to
    W_r.

    Args:
        world: the check's view of ``W_r``.
        now: the current time, so readings can state their age (``None``: ages left out).
        readings: the templates for sensor readings (default: the bundled table).
    """

    def __init__(
        self,
        world: WorldState,
        *,
        now: float | None = None,
        readings: TextualiseTable | None = None,
    ) -> None:
        self.world = world
        self.now = now
        self.readings = readings

    def sections(self) -> dict[str, list[str]]:
        """The summary as labelled lists of short descriptors."""
        w = self.world
        objects = sorted(
            e.label for e in w.entities() if e.kind not in ("robot", "policy", "person")
        )
        people = sorted(e.id for e in w.people())

        def lines(channels: set[Channel]) -> list[str]:
            # each fact as it is cited ("office.do_not_disturb=true", "x.y: nothing on record"),
            # so a reasoner can quote the summary and the citation check recognises it
            return [f.cite().split(" (")[0] for f in w.current(channels)]

        everything = list(w.entities())
        labels = {e.id: e.label for e in everything}
        sensed = [f for f in w.sensing() + w.digital() if not f.absent]
        return {
            "entities": [
                f"{e.id} ({e.kind}{f', {e.category}' if e.category else ''}"
                f"{f', {e.name!r}' if e.name and e.name != e.category else ''})"
                for e in sorted(everything, key=lambda e: e.id)
            ],
            "perception": [f"objects={{{', '.join(objects)}}}", *lines({Channel.PERCEPTION})],
            "iot": lines({Channel.IOT}),
            "readings": textualise(sensed, labels=labels, now=self.now, table=self.readings),
            "execution": lines({Channel.EXECUTION}),
            "norms": [f"policy {p.id}" for p in w.policies()] + lines({Channel.POLICY}),
            "multi_user": ([f"present: {', '.join(people)}"] if people else [])
            + lines({Channel.STAKEHOLDER, Channel.USER}),
        }

    def text(self) -> str:
        """The summary as the indented text block a prompt embeds."""
        labels = {
            "entities": "Entities (id, kind, category, name)",
            "perception": "Perception facts",
            "iot": "IoT/digital facts",
            "readings": "Sensor readings in words",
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
