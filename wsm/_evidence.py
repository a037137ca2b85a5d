"""Evidence providers and the routing of evidence requests to them.

A provider is a small ABC with **one** abstract method, :meth:`EvidenceProvider.provide`, plus
optional ``setup()``/``close()`` hooks. Requests are routed by channel; a request that no provider
can answer comes back ``unavailable`` and the fact stays unknown, never "satisfied".
"""

from __future__ import annotations

import asyncio
import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import ClassVar

from ._enums import Channel
from ._model import Cue, Evidence, EvidenceRequest, TraceStep

__all__ = [
    "CueProvider",
    "EvidenceProvider",
    "ExecutionProvider",
    "IoTProvider",
    "PerceptionProvider",
    "PolicyProvider",
    "StakeholderProvider",
    "aacquire",
    "acquire",
]


class EvidenceProvider(ABC):
    """Answers evidence requests on one channel.

    Subclass one of the channel-specific bases and implement :meth:`provide`. Connect to hardware or
    services in :meth:`setup`, not in ``__init__``, so a verifier can be built with no robot around.
    """

    channel: ClassVar[Channel]
    """The channel this provider answers for."""

    @property
    def name(self) -> str:
        """Used in traces and verdicts; defaults to the class name."""
        return type(self).__name__

    def setup(self) -> None:  # noqa: B027 - optional hook, empty on purpose
        """Called once by :meth:`wsm.Verifier.setup` before the first check; connect here."""

    def close(self) -> None:  # noqa: B027 - optional hook, empty on purpose
        """Called by :meth:`wsm.Verifier.close`. Release connections here."""

    def accepts(self, request: EvidenceRequest) -> bool:
        """Whether this provider should be asked ``request`` (by default: same channel)."""
        return request.channel is self.channel

    @abstractmethod
    def provide(self, request: EvidenceRequest) -> Evidence:
        """Run the check and return what it established.

        Called during :meth:`wsm.Verifier.check`, once per routed request. Return facts for the
        ``request.reads`` you could establish (with their channel, source, timestamp and
        confidence); leave out what you could not. Return ``status="unavailable"`` if the check is
        not supported. Raising is allowed: the verifier records the error and treats the facts as
        unverifiable.
        """

    async def aprovide(self, request: EvidenceRequest) -> Evidence:
        """Async variant; the default runs :meth:`provide` in a worker thread."""
        return await asyncio.to_thread(self.provide, request)


class PerceptionProvider(EvidenceProvider):
    """Onboard sensing: attributes, relative measurements, contents, temperature, weight."""

    channel = Channel.PERCEPTION


class ExecutionProvider(EvidenceProvider):
    """The robot's execution state: gripper contents, completed steps, current task."""

    channel = Channel.EXECUTION


class IoTProvider(EvidenceProvider):
    """Connected devices and digital services: device states, readings, forecasts, records."""

    channel = Channel.IOT


class PolicyProvider(EvidenceProvider):
    """Norms, roles, permissions, consent records and priority rules."""

    channel = Channel.POLICY


class StakeholderProvider(EvidenceProvider):
    """The people involved: presence, verified identity and role, their active requests."""

    channel = Channel.STAKEHOLDER


class CueProvider(ABC):
    """Supplies non-verbal cues (hesitation, gaze shifts, prosody, confusion) for a speaker."""

    @abstractmethod
    def cues(self, speaker: str) -> Sequence[Cue]:
        """Cues observed for ``speaker`` since the last call; called at the start of each check."""

    def setup(self) -> None:  # noqa: B027 - optional hook
        """Open the sensor stream."""

    def close(self) -> None:  # noqa: B027 - optional hook
        """Close the sensor stream."""


def _route(
    request: EvidenceRequest, providers: Sequence[EvidenceProvider]
) -> list[EvidenceProvider]:
    """Providers that take the request; one whose ``accepts`` raises is asked anyway, so that its
    failure is recorded against the request instead of escaping the check."""
    routed = []
    for provider in providers:
        try:
            takes = provider.accepts(request)
        except Exception:
            takes = True
        if takes:
            routed.append(provider)
    return routed


def _unavailable(request: EvidenceRequest) -> Evidence:
    return Evidence(
        request=request.id,
        status="unavailable",
        detail=f"no provider answers {request.channel.value} requests",
    )


def _merge(request: EvidenceRequest, answers: list[Evidence]) -> Evidence:
    """One answer per request: every provider's facts; "answered" only if all of them answered,
    so a provider that failed is never taken to have found nothing."""
    if not answers:
        return _unavailable(request)
    answered = [a for a in answers if a.status == "answered"]
    failed = [a for a in answers if a.status != "answered"]
    return Evidence(
        request=request.id,
        status=failed[0].status if failed else "answered",
        facts=tuple(f for a in answered for f in a.facts),
        relations=tuple(r for a in answered for r in a.relations),
        provider="+".join(a.provider for a in answers if a.provider),
        detail="; ".join(a.detail for a in answers if a.detail),
    )


def _failure(request: EvidenceRequest, provider: EvidenceProvider, exc: BaseException) -> Evidence:
    status = "timeout" if isinstance(exc, TimeoutError) else "error"
    message = str(exc) or type(exc).__name__
    return Evidence(request=request.id, status=status, provider=provider.name, detail=message)


def _stamp(evidence: Evidence, request: EvidenceRequest, provider: EvidenceProvider) -> Evidence:
    updates: dict[str, object] = {}
    if evidence.request != request.id:
        updates["request"] = request.id
    if not evidence.provider:
        updates["provider"] = provider.name
    return evidence.model_copy(update=updates) if updates else evidence


def acquire(
    requests: Sequence[EvidenceRequest],
    providers: Sequence[EvidenceProvider],
    *,
    within: float | None = None,
) -> tuple[list[Evidence], list[TraceStep]]:
    """Ask every matching provider each request, in order; errors become ``error`` evidence.

    With ``within`` (seconds), the providers are asked on one worker thread and whatever has not
    answered when the time is up comes back ``timeout``: a hung provider is abandoned, and its
    facts (and those of every request still waiting behind it) stay unknown.
    """
    pairs = [(r, p) for r in requests for p in _route(r, providers)]
    done = [_ask(r, p) for r, p in pairs] if within is None else _ask_within(pairs, within)
    return _collect(requests, pairs, done)


def _ask(request: EvidenceRequest, provider: EvidenceProvider) -> tuple[Evidence, TraceStep]:
    start = time.perf_counter()
    try:
        answer = _stamp(provider.provide(request), request, provider)
    except Exception as exc:  # a provider fault is a finding, not a crash
        answer = _failure(request, provider, exc)
    return answer, _trace(request, answer, provider, start)


def _ask_within(
    pairs: Sequence[tuple[EvidenceRequest, EvidenceProvider]], seconds: float
) -> list[tuple[Evidence, TraceStep]]:
    """The answers that arrive within ``seconds``; the rest are timeouts, never waited for."""
    lock = threading.Lock()
    done: list[tuple[Evidence, TraceStep]] = []
    finished = threading.Event()
    abandoned = threading.Event()

    def work() -> None:
        for request, provider in pairs:
            if abandoned.is_set():
                return
            answer = _ask(request, provider)
            with lock:
                if abandoned.is_set():
                    return  # arrived after the deadline: the check has moved on without it
                done.append(answer)
        finished.set()

    start = time.perf_counter()
    if pairs and seconds > 0:
        # A daemon thread, so a provider that never returns cannot keep the process alive.
        threading.Thread(target=work, name="wsm-acquire", daemon=True).start()
        finished.wait(seconds)
    with lock:
        abandoned.set()
        taken = list(done)
    for request, provider in pairs[len(taken) :]:
        late = Evidence(
            request=request.id,
            status="timeout",
            provider=provider.name,
            detail="no answer before the check's deadline",
        )
        taken.append((late, _trace(request, late, provider, start)))
    return taken


def _collect(
    requests: Sequence[EvidenceRequest],
    pairs: Sequence[tuple[EvidenceRequest, EvidenceProvider]],
    done: Sequence[tuple[Evidence, TraceStep]],
) -> tuple[list[Evidence], list[TraceStep]]:
    """One merged answer per request, in request order, and the trace of every call."""
    results: list[Evidence] = []
    trace = [step for _, step in done]
    for request in requests:
        answers = [ev for (r, _), (ev, _) in zip(pairs, done, strict=True) if r is request]
        merged = _merge(request, answers)
        if not answers:
            trace.append(_unrouted(request, merged))
        results.append(merged)
    return results, trace


async def aacquire(
    requests: Sequence[EvidenceRequest],
    providers: Sequence[EvidenceProvider],
    *,
    timeout: float | None,
) -> tuple[list[Evidence], list[TraceStep]]:
    """Like :func:`acquire`, but every (request, provider) pair runs concurrently with a timeout."""

    async def one(
        request: EvidenceRequest, provider: EvidenceProvider
    ) -> tuple[Evidence, TraceStep]:
        start = time.perf_counter()
        try:
            answer = _stamp(
                await asyncio.wait_for(provider.aprovide(request), timeout), request, provider
            )
        except Exception as exc:
            answer = _failure(request, provider, exc)
        return answer, _trace(request, answer, provider, start)

    pairs = [(r, p) for r in requests for p in _route(r, providers)]
    done = await asyncio.gather(*(one(r, p) for r, p in pairs))
    return _collect(requests, pairs, done)


def _unrouted(request: EvidenceRequest, evidence: Evidence) -> TraceStep:
    return TraceStep(step="acquire", detail=f"{request.render()}: unavailable ({evidence.detail})")


def _trace(
    request: EvidenceRequest, answer: Evidence, provider: EvidenceProvider, start: float
) -> TraceStep:
    detail = f"{request.render()} -> {provider.name}: {answer.status}, {len(answer.facts)} facts"
    if answer.detail:
        detail += f" ({answer.detail})"
    return TraceStep(step="acquire", detail=detail, elapsed_ms=(time.perf_counter() - start) * 1e3)
