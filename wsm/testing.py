"""Test doubles for integrating `wsm`: in-memory providers, a scripted reasoner, a failing provider.

Use them to test your own robot integration without hardware, services or a model::

    from wsm.testing import FakeIoT
    off = wsm.Fact(entity="light", attribute="power", value="off", channel=wsm.Channel.IOT)
    iot = FakeIoT([off])
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

from ._enums import Channel
from ._evidence import (
    ExecutionProvider,
    IoTProvider,
    PerceptionProvider,
    PolicyProvider,
    StakeholderProvider,
)
from ._model import (
    Evidence,
    EvidenceRequest,
    Fact,
    Hypothesis,
    InteractionContext,
    Relation,
    Revision,
    Verdict,
)
from ._reasoner import Reasoner, WorldSummary
from ._verifier import Verifier
from ._world import WorldState

__all__ = [
    "FailingProvider",
    "FakeIoT",
    "RecordingVerifier",
    "ScriptedReasoner",
    "StaticExecution",
    "StaticPerception",
    "StaticPolicy",
    "StaticStakeholders",
]


class _FactTable:
    """Answers ``request.reads`` from a fixed table; latent facts only for their named probes."""

    channel: Channel

    def __init__(
        self,
        facts: Iterable[Fact] = (),
        relations: Iterable[Relation] = (),
        *,
        latent: Mapping[tuple[str, str], Iterable[str]] | None = None,
        name: str | None = None,
    ) -> None:
        self._facts: dict[tuple[str, str], Fact] = {}
        for fact in facts:
            self._facts[(fact.entity, fact.attribute)] = fact
        self._relations = tuple(relations)
        self._latent = {key: frozenset(probes) for key, probes in (latent or {}).items()}
        self._name = name
        self.requests: list[EvidenceRequest] = []
        """Every request received, in order (for assertions in tests)."""

    @property
    def name(self) -> str:
        return self._name or type(self).__name__

    def _visible(self, key: tuple[str, str], check: str) -> bool:
        probes = self._latent.get(key)
        return probes is None or check in probes

    def provide(self, request: EvidenceRequest) -> Evidence:
        self.requests.append(request)
        wanted = list(request.reads) or [(a, "*") for a in request.arguments]
        found: dict[tuple[str, str], Fact] = {}
        for entity, attribute in wanted:
            if attribute == "*":
                for key, fact in self._facts.items():
                    if key[0] == entity and self._visible(key, request.check):
                        found[key] = fact
            elif (entity, attribute) in self._facts and self._visible(
                (entity, attribute), request.check
            ):
                found[(entity, attribute)] = self._facts[(entity, attribute)]
        args = set(request.arguments)
        relations = tuple(r for r in self._relations if r.subject in args and r.object in args)
        return Evidence(
            request=request.id, facts=tuple(found.values()), relations=relations, provider=self.name
        )


class StaticPerception(_FactTable, PerceptionProvider):
    """Perception from a fixed table (scene files use it for latent, probe-only facts)."""


class FakeIoT(_FactTable, IoTProvider):
    """IoT devices and digital services from a fixed table."""


class StaticExecution(_FactTable, ExecutionProvider):
    """Execution state from a fixed table."""


class StaticPolicy(_FactTable, PolicyProvider):
    """Policies, roles and consent records from a fixed table."""


class StaticStakeholders(_FactTable, StakeholderProvider):
    """Presence, identity and roles from a fixed table."""


class FailingProvider(IoTProvider):
    """Raises on every request (to test that failures fail closed)."""

    def __init__(self, channel: Channel = Channel.IOT, error: Exception | None = None) -> None:
        self._channel = channel
        self._error = error or ConnectionError("device unreachable")

    def accepts(self, request: EvidenceRequest) -> bool:
        return request.channel is self._channel

    def provide(self, request: EvidenceRequest) -> Evidence:
        raise self._error


class RecordingVerifier(Verifier):
    """A :class:`wsm.Verifier` that keeps every verdict it returns (with its trace), in order."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.verdicts: list[Verdict] = []
        self._lock = threading.Lock()

    def check(
        self, instruction: str, world_state: WorldState, context: InteractionContext | None = None
    ) -> Verdict:
        verdict = super().check(instruction, world_state, context)
        with self._lock:
            self.verdicts.append(verdict)
        return verdict

    async def acheck(
        self, instruction: str, world_state: WorldState, context: InteractionContext | None = None
    ) -> Verdict:
        verdict = await super().acheck(instruction, world_state, context)
        with self._lock:
            self.verdicts.append(verdict)
        return verdict


class ScriptedReasoner(Reasoner):
    """Returns what you script: fixed objects or functions of the inputs."""

    def __init__(
        self,
        hypothesis: Hypothesis | Callable[[str, InteractionContext, WorldSummary], Hypothesis],
        revision: Revision
        | Callable[[Hypothesis, Sequence[Evidence], WorldSummary], Revision]
        | None = None,
    ) -> None:
        self._hypothesis = hypothesis
        self._revision = revision

    def hypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        if callable(self._hypothesis):
            return self._hypothesis(instruction, context, world)
        return self._hypothesis

    def revise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        if self._revision is None:
            return Revision(wsm=False)
        if callable(self._revision):
            return self._revision(hypothesis, evidence, world)
        return self._revision
