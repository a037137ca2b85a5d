"""`LLMReasoner`: the paper's two-call Hypothesize/Revise loop over any model litellm reaches.

At most two model calls per check: Stage I always (unless cached), Stage II only when evidence was
acquired (with nothing new, the state the hypothesis saw is the state, and the core's own
evaluation stands). The offline reasoner's constraints run beside the model's by default, so a
hazard the model misses is still checked. When a stage's attempts run out the reasoner falls
back to the offline reasoner or fails closed, as configured, and the trace says which.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

from ..._errors import ConfigurationError, ReasonerError
from ..._knowledge import Knowledge
from ..._model import (
    Evidence,
    EvidenceRequest,
    Hypothesis,
    InteractionContext,
    Revision,
    TraceStep,
)
from ..._offline._reasoner import OfflineReasoner
from ..._reasoner import Reasoner, WorldSummary
from ._cache import MemoryCache, ReplyCache
from ._client import Exchange, ModelCall, ModelCallError, acomplete, complete
from ._config import LLMConfig
from ._prompts import hypothesize_messages, retry_message, revise_messages
from ._replies import (
    HYPOTHESIS_SCHEMA,
    REVISION_SCHEMA,
    ParsedRevision,
    load_schema,
    parse_hypothesis,
    parse_revision,
)

__all__ = ["LLMReasoner"]

_MAX_REQUESTS = 5
_FELL_BACK = "fell back to the offline reasoner"


class LLMReasoner(Reasoner):
    """Hypothesize and Revise with a language model; the evidence still decides.

    Args:
        model: the litellm model string (``openai/gpt-4o``, ``ollama_chat/llama3.1``); default
            ``WSM_LLM_MODEL``.
        config: everything else (endpoint, timeout, attempts, fallback); fields left out come
            from the environment (see :class:`LLMConfig`).
        cache: where validated replies are kept (default: an in-memory LRU; ``False``: none).
        knowledge: the commonsense table the offline reasoner beside the model uses.
        **options: :class:`LLMConfig` fields (``api_base=``, ``timeout=``, ...), used when
            ``config`` is not given.
    """

    def __init__(
        self,
        model: str | None = None,
        *,
        config: LLMConfig | None = None,
        cache: ReplyCache | bool = True,
        knowledge: Knowledge | None = None,
        **options: Any,
    ) -> None:
        if config is not None and not isinstance(config, LLMConfig):
            raise ConfigurationError(f"config must be an LLMConfig, not {type(config).__name__}")
        if config is not None and (model is not None or options):
            raise ConfigurationError("pass either config or the model and its options, not both")
        if not isinstance(cache, bool | ReplyCache):
            raise ConfigurationError(
                f"cache must be True, False or a ReplyCache (get/put), not {type(cache).__name__}"
            )
        self.config = config or LLMConfig.from_env(model=model, **options)
        self.cache: ReplyCache | None = (
            MemoryCache() if cache is True else None if cache is False else cache
        )
        self.offline = OfflineReasoner(knowledge=knowledge)

    @property
    def name(self) -> str:
        return f"llm:{self.config.model}"

    # ------------------------------------------------------------------ Stage I

    def hypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        started = time.perf_counter()
        try:
            proposed, call = complete(
                self.config, self._hypothesis_exchange(instruction, context, world), self.cache
            )
        except ModelCallError as exc:
            return self._hypothesis_failed(exc, instruction, context, world, started)
        return self._hypothesis(proposed, call, instruction, context, world)

    async def ahypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        started = time.perf_counter()
        try:
            proposed, call = await acomplete(
                self.config, self._hypothesis_exchange(instruction, context, world), self.cache
            )
        except ModelCallError as exc:
            return self._hypothesis_failed(exc, instruction, context, world, started)
        return self._hypothesis(proposed, call, instruction, context, world)

    def _hypothesis_exchange(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Exchange[Hypothesis]:
        return Exchange(
            stage="hypothesize",
            messages=hypothesize_messages(instruction, context, world),
            schema_name=HYPOTHESIS_SCHEMA,
            schema=load_schema(HYPOTHESIS_SCHEMA),
            parse=lambda text: parse_hypothesis(text, world.world, context.speaker),
            retry_prompt=retry_message,
        )

    def _hypothesis(
        self,
        proposed: Hypothesis,
        call: ModelCall,
        instruction: str,
        context: InteractionContext,
        world: WorldSummary,
    ) -> Hypothesis:
        steps = [_step(call)]
        if self.config.offline_constraints:
            own = self.offline.hypothesize(instruction, context, world)
            proposed, note = _beside(proposed, own)
            steps.append(TraceStep(step="llm", detail=note))
        return proposed.model_copy(update={"trace": (*proposed.trace, *steps)})

    def _hypothesis_failed(
        self,
        exc: ModelCallError,
        instruction: str,
        context: InteractionContext,
        world: WorldSummary,
        started: float,
    ) -> Hypothesis:
        steps = self._fallback_steps(exc, started)
        own = self.offline.hypothesize(instruction, context, world)
        return own.model_copy(update={"trace": (*own.trace, *steps)})

    # ------------------------------------------------------------------ Stage II

    def revise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        if not evidence or _fell_back(hypothesis):
            return self._without_call(hypothesis, evidence, world)
        started = time.perf_counter()
        try:
            parsed, call = complete(
                self.config, self._revision_exchange(hypothesis, evidence, world), self.cache
            )
        except ModelCallError as exc:
            return self._revision_failed(exc, hypothesis, evidence, world, started)
        return _revision(parsed, call)

    async def arevise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        if not evidence or _fell_back(hypothesis):
            return self._without_call(hypothesis, evidence, world)
        started = time.perf_counter()
        try:
            parsed, call = await acomplete(
                self.config, self._revision_exchange(hypothesis, evidence, world), self.cache
            )
        except ModelCallError as exc:
            return self._revision_failed(exc, hypothesis, evidence, world, started)
        return _revision(parsed, call)

    def _revision_exchange(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Exchange[ParsedRevision]:
        return Exchange(
            stage="revise",
            messages=revise_messages(_instruction(hypothesis), hypothesis, evidence, world),
            schema_name=REVISION_SCHEMA,
            schema=load_schema(REVISION_SCHEMA),
            parse=lambda text: parse_revision(text, hypothesis, world.world, evidence),
            retry_prompt=retry_message,
        )

    def _without_call(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        # Nothing was acquired, so there is nothing to revise against: the core's own
        # evaluation of the hypothesis stands, and the second model call is saved. After Stage I
        # gave up on the model, Stage II does not try it again within the same check.
        own = self.offline.revise(hypothesis, evidence, world)
        why = (
            "the model failed in Stage I, so the offline reasoner revises"
            if _fell_back(hypothesis)
            else "no evidence acquired"
        )
        step = TraceStep(step="llm", detail=f"revise: {why}; no model call")
        return own.model_copy(update={"trace": (*own.trace, step)})

    def _revision_failed(
        self,
        exc: ModelCallError,
        hypothesis: Hypothesis,
        evidence: Sequence[Evidence],
        world: WorldSummary,
        started: float,
    ) -> Revision:
        steps = self._fallback_steps(exc, started)
        own = self.offline.revise(hypothesis, evidence, world)
        return own.model_copy(update={"trace": (*own.trace, *steps)})

    def _fallback_steps(self, exc: ModelCallError, started: float) -> tuple[TraceStep, ...]:
        """The trace of a model call that ran out of attempts, when the offline reasoner takes
        over; raises instead when the configuration says to fail closed."""
        if self.config.on_failure == "fail_closed":
            raise ReasonerError(f"{exc}; failing closed ({exc.call.describe()})") from exc
        return (
            _step(exc.call),
            TraceStep(
                step="llm",
                detail=f"{exc}; {_FELL_BACK}",
                elapsed_ms=(time.perf_counter() - started) * 1e3,
            ),
        )


def _fell_back(hypothesis: Hypothesis) -> bool:
    return any(s.step == "llm" and s.detail.endswith(_FELL_BACK) for s in hypothesis.trace)


def _step(call: ModelCall) -> TraceStep:
    return TraceStep(step="llm", detail=call.describe(), elapsed_ms=call.latency_ms)


def _instruction(hypothesis: Hypothesis) -> str:
    return "; ".join(f.text for f in hypothesis.human.intent) or "(no action understood)"


def _revision(parsed: ParsedRevision, call: ModelCall) -> Revision:
    steps = [_step(call)]
    if parsed.dropped:
        steps.append(TraceStep(step="llm", detail="revise: dropped " + "; ".join(parsed.dropped)))
    revision = parsed.revision
    return revision.model_copy(update={"trace": (*revision.trace, *steps)})


def _covered(request: EvidenceRequest, reads: set[tuple[str, str]]) -> bool:
    return bool(request.reads) and all(r in reads for r in request.reads)


def _beside(model: Hypothesis, own: Hypothesis) -> tuple[Hypothesis, str]:
    """The model's hypothesis with the offline reasoner's constraints and requests beside it.

    The offline reasoner's frames are used when it understood the whole instruction (its
    constraints refer to them); otherwise the model's. Offline requests come first, then the
    model's that read something new, up to five.
    """
    use_own = bool(own.human.intent) and not own.unmapped
    base = own if use_own else model
    frames = base.human.intent
    known = {c.predicate.model_dump_json() for c in own.constraints}
    added = []
    for a in model.assumptions:
        c = a.constraint
        if c is None or c.predicate.model_dump_json() in known:
            continue
        if c.frame >= max(len(frames), 1):
            c = c.model_copy(update={"frame": 0})
        added.append(a.model_copy(update={"constraint": c}))
    reads = {r for q in own.evidence_requests for r in q.reads}
    requests = list(own.evidence_requests)
    skipped = 0
    for q in model.evidence_requests:
        if _covered(q, reads):
            continue
        if len(requests) >= _MAX_REQUESTS:
            skipped += 1
            continue
        requests.append(q)
        reads.update(q.reads)
    merged = Hypothesis(
        human=base.human.model_copy(
            update={"uncertainty": max(own.human.uncertainty, model.human.uncertainty)}
        ),
        assumptions=(*own.assumptions, *added),
        candidate_types=tuple(dict.fromkeys((*model.candidate_types, *own.candidate_types))),
        evidence_requests=tuple(requests),
        tentative_type=model.tentative_type or own.tentative_type,
        task_risk=max(model.task_risk, own.task_risk),
        unmapped=base.unmapped,
        trace=model.trace,
    )
    note = (
        f"beside the model: {len(own.constraints)} offline constraints, "
        f"{len(added)} of the model's {len(model.assumptions)} assumptions kept, "
        f"{len(requests)} requests; frames from the "
        f"{'offline reasoner' if use_own else 'model'}"
    )
    if skipped:
        note += f"; {skipped} model requests over the limit of {_MAX_REQUESTS} left out"
    return merged, note
