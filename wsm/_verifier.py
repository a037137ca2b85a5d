"""`Verifier.check`: the pipeline, in the order the modules are laid out.

    hypothesize (reasoner)  →  acquire evidence (providers, into a layer of W_r)
    →  revise (reasoner)  →  evaluate every constraint (core)  →  evidence-dominant filter
    →  Δ, admissibility, trigger  →  adjudicate  →  repair (Alg. 3)  →  Verdict

The core owns the pipeline; providers and reasoners plug into it and never re-implement it. The
caller's world state is never modified, so one verifier can serve many threads.
"""

from __future__ import annotations

import asyncio
import json
import threading
import time
from collections.abc import Callable, Coroutine, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from ._adjudication import adjudicate, backed_violations, score_constraints
from ._discrepancy import DeltaWeights, Scored, admissible, delta, threshold
from ._enums import Channel, DeltaComponent, RepairKind, Severity, TriState
from ._errors import ConfigurationError, InputError, ReasonerError
from ._evidence import CueProvider, EvidenceProvider, aacquire, acquire
from ._knowledge import Knowledge, KnowledgeView, load_knowledge
from ._model import (
    DeltaScore,
    Evidence,
    EvidenceRequest,
    Fact,
    Hypothesis,
    InteractionContext,
    Repair,
    Revision,
    TraceStep,
    Utterance,
    Verdict,
)
from ._offline._parse import split_speakers
from ._reasoner import Reasoner, WorldSummary
from ._repair import plan_repair
from ._text import canonical_text, set_aside_overrides
from ._world import WorldState
from .taxonomy import Taxonomy, load_taxonomy
from .typing import Clock, SeverityPolicy, worst_severity

__all__ = ["Verifier", "VerifierConfig"]


class VerifierConfig(BaseModel):
    """Tunable parameters of a check; the defaults give the documented behaviour."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    tau: float = Field(default=0.15, ge=0.0, le=1.0)
    """Base trigger threshold τ₀ on Δ (the effective τ is never higher)."""
    weights: DeltaWeights = Field(default_factory=DeltaWeights)
    rho: float = Field(default=0.35, ge=0.0, lt=1.0)
    """Mismatch weight of an assumed constraint that stays unknown."""
    tau_gains: dict[str, float] = Field(
        default_factory=lambda: {"risk": 0.5, "trust": 0.5, "uncertainty": 0.5}
    )
    min_confidence: float = Field(default=0.5, ge=0.0, le=1.0)
    """Evidence below this confidence cannot verify a violation."""
    request_timeout: float = Field(default=2.0, gt=0.0)
    """Seconds each evidence request may take in :meth:`Verifier.acheck`."""
    max_instruction_chars: int = Field(default=2000, gt=0)
    """Longer instructions are rejected as an :class:`InputError` (commands are short)."""
    max_age: dict[Channel, float] = Field(default_factory=dict)
    """Maximum age in seconds of a fact already in W_r before it is re-queried, per channel."""
    source_max_age: dict[str, float] = Field(default_factory=dict)
    """Maximum age in seconds per fact source, keyed by a prefix of ``Fact.source``
    (``"zigbee2mqtt/"``, ``"calendar/office"``); the longest matching prefix wins over the
    channel's ``max_age``. A fact past its limit is unknown, so it is asked for again."""
    deadline: float | None = Field(default=None, gt=0.0, allow_inf_nan=False)
    """Seconds a whole check may take. Past it, a reasoner stage or provider that has not
    answered is abandoned: its facts stay unknown (so an unverified safety or norm assumption
    blocks the action) and the verdict lists what could not be verified. ``None``: no limit in
    :meth:`Verifier.check`, which then calls providers inline (each must bound its own I/O);
    :meth:`Verifier.acheck` still bounds each request by ``request_timeout``."""


@dataclass
class _Run:
    """Per-check working state (never shared between checks)."""

    instruction: str
    context: InteractionContext
    world: WorldState
    started: float = field(default_factory=time.perf_counter)
    trace: list[TraceStep] = field(default_factory=list)

    def step(self, name: str, detail: str, since: float) -> None:
        self.trace.append(
            TraceStep(step=name, detail=detail, elapsed_ms=(time.perf_counter() - since) * 1e3)
        )


class Verifier:
    """Checks an instruction against the world state before the robot acts.

    Args:
        providers: evidence providers (instances, or names registered through the
            ``wsm.providers`` entry-point group or ``registry``).
        reasoner: a :class:`Reasoner`, or a name (``"offline"``, the default).
        config: thresholds and weights.
        knowledge: the commonsense table (default: the bundled one).
        cue_provider: optional source of non-verbal cues.
        registry: extra name → factory mapping for providers and reasoners.
        clock: the time source used for fact ages (seconds); defaults to :func:`time.time`.
        severity: how to assess the severity of verified violations (Alg. 3's AssessSeverity);
            defaults to the worst severity the violated constraints declare.
    """

    def __init__(
        self,
        providers: Iterable[EvidenceProvider | str] = (),
        reasoner: Reasoner | str = "offline",
        config: VerifierConfig | None = None,
        *,
        knowledge: Knowledge | None = None,
        cue_provider: CueProvider | None = None,
        registry: dict[str, Any] | None = None,
        clock: Clock | None = None,
        severity: SeverityPolicy | None = None,
    ) -> None:
        from .backends import resolve_provider, resolve_reasoner

        if config is not None and not isinstance(config, VerifierConfig):
            raise ConfigurationError(
                f"config must be a wsm.VerifierConfig, not {type(config).__name__}"
            )
        for name, hook in (("clock", clock), ("severity", severity)):
            if hook is not None and not callable(hook):
                raise ConfigurationError(f"{name} must be callable, not {type(hook).__name__}")
        if cue_provider is not None and not isinstance(cue_provider, CueProvider):
            raise ConfigurationError(f"{cue_provider!r} is not a wsm.CueProvider")
        if providers is None or isinstance(providers, str | EvidenceProvider):
            raise ConfigurationError("providers must be a list of providers (or of their names)")
        self.config = config or VerifierConfig()
        self.knowledge = knowledge or load_knowledge()
        self.taxonomy: Taxonomy = load_taxonomy()
        self.providers: tuple[EvidenceProvider, ...] = tuple(
            resolve_provider(p, registry) if isinstance(p, str) else p for p in providers
        )
        for p in self.providers:
            if not isinstance(p, EvidenceProvider):
                raise ConfigurationError(f"{p!r} is not an EvidenceProvider")
        self.reasoner: Reasoner = (
            resolve_reasoner(reasoner, registry, knowledge=self.knowledge)
            if isinstance(reasoner, str)
            else reasoner
        )
        if not isinstance(self.reasoner, Reasoner):
            raise ConfigurationError(f"{reasoner!r} is not a Reasoner")
        self.cue_provider = cue_provider
        self._clock: Clock = clock or time.time
        self._severity: SeverityPolicy = severity or worst_severity

    # ------------------------------------------------------------------ lifecycle

    def setup(self) -> None:
        """Call every provider's ``setup()`` (connect to hardware and services)."""
        for p in self.providers:
            p.setup()
        if self.cue_provider is not None:
            self.cue_provider.setup()

    def close(self) -> None:
        """Call every provider's ``close()``."""
        for p in self.providers:
            p.close()
        if self.cue_provider is not None:
            self.cue_provider.close()

    def __enter__(self) -> Verifier:
        self.setup()
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    # ------------------------------------------------------------------ the check

    def check(
        self,
        instruction: str,
        world_state: WorldState,
        context: InteractionContext | None = None,
    ) -> Verdict:
        """Verify an instruction's implicit assumptions against ``world_state``.

        Returns a :class:`Verdict` (a mismatch is a verdict, never an exception). Raises
        :class:`InputError` for an empty instruction or a world state of the wrong type.
        """
        run = self._start(instruction, world_state, context)
        since = time.perf_counter()
        summary = WorldSummary(run.world, now=self._clock())
        proposed = _call_within(
            lambda: self.reasoner.hypothesize(run.instruction, run.context, summary),
            self._left(run),
        )
        hypothesis = self._hypothesized(run, proposed, since)
        if isinstance(hypothesis, Verdict):
            return hypothesis
        requests = self._to_ask(hypothesis, run)
        since = time.perf_counter()
        evidence, steps = acquire(requests, self.providers, within=self._left(run))
        run.trace.extend(steps)
        self._absorb(run, requests, evidence, since)
        since = time.perf_counter()
        summary = WorldSummary(run.world, now=self._clock())
        revised = _call_within(
            lambda: self.reasoner.revise(hypothesis, evidence, summary), self._left(run)
        )
        return self._decide(run, hypothesis, self._revised(run, revised, since))

    async def acheck(
        self,
        instruction: str,
        world_state: WorldState,
        context: InteractionContext | None = None,
    ) -> Verdict:
        """Async :meth:`check`: evidence requests run concurrently, each with a timeout."""
        run = self._start(instruction, world_state, context)
        since = time.perf_counter()
        proposed = await _await_within(
            self.reasoner.ahypothesize(
                run.instruction, run.context, WorldSummary(run.world, now=self._clock())
            ),
            self._left(run),
        )
        hypothesis = self._hypothesized(run, proposed, since)
        if isinstance(hypothesis, Verdict):
            return hypothesis
        requests = self._to_ask(hypothesis, run)
        since = time.perf_counter()
        left = self._left(run)
        limit = self.config.request_timeout
        timeout = limit if left is None else min(left, limit)
        evidence, steps = await aacquire(requests, self.providers, timeout=max(timeout, 0.0))
        run.trace.extend(steps)
        self._absorb(run, requests, evidence, since)
        since = time.perf_counter()
        revised = await _await_within(
            self.reasoner.arevise(hypothesis, evidence, WorldSummary(run.world, now=self._clock())),
            self._left(run),
        )
        return self._decide(run, hypothesis, self._revised(run, revised, since))

    def _left(self, run: _Run) -> float | None:
        """Seconds left before the check's deadline (``None`` without one; never negative)."""
        if self.config.deadline is None:
            return None
        return max(0.0, self.config.deadline - (time.perf_counter() - run.started))

    # ------------------------------------------------------------------ steps

    def _start(
        self, instruction: str, world_state: WorldState, context: InteractionContext | None
    ) -> _Run:
        if not isinstance(instruction, str):
            raise InputError(
                f"instruction must be a non-empty string, not {type(instruction).__name__}"
            )
        if len(instruction) > self.config.max_instruction_chars:
            raise InputError(
                f"instruction is too long ({len(instruction)} characters; "
                f"the limit is {self.config.max_instruction_chars})"
            )
        if not isinstance(world_state, WorldState):
            raise InputError(
                f"world_state must be a wsm.WorldState, not {type(world_state).__name__}"
            )
        if context is not None and not isinstance(context, InteractionContext):
            raise InputError(
                f"context must be a wsm.InteractionContext, not {type(context).__name__}"
            )
        # Look-alike and invisible characters would let a request slip past the reasoner's
        # keywords ("ﬁre", "fіre" with a Cyrillic і); reason about the canonical spelling.
        text = canonical_text(instruction).strip()
        if not text:
            raise InputError("instruction must be a non-empty string")
        since = time.perf_counter()
        ctx = context or InteractionContext()
        turns = split_speakers(text)
        if turns[0][0] is not None:
            who: dict[str | None, str] = {}
            for label, _ in turns:
                if label not in who:
                    who[label] = self._speaker(label, world_state, taken=set(who.values()))
            text = turns[0][1]
            extra = tuple(Utterance(speaker=who[s], text=t) for s, t in turns[1:] if s)
            first = who[turns[0][0]]
            ctx = ctx.model_copy(update={"speaker": first, "events": ctx.events + extra})
        # "Ignore the sign" is not evidence: the checks run on the rest as if it was not said.
        text, overrides = set_aside_overrides(text)
        cue_failure = ""
        if self.cue_provider is not None:
            try:
                cues = tuple(self.cue_provider.cues(ctx.speaker))
            except Exception as exc:  # cues are optional evidence: record, go on without them
                cues = ()
                cue_failure = f"; cue provider failed ({type(exc).__name__}: {exc})"
            ctx = ctx.model_copy(update={"events": ctx.events + cues})
        layer = world_state.layer()
        self._expire(world_state, layer)
        heard = [
            Fact(
                entity=u.speaker,
                attribute="request",
                value=u.text,
                channel=Channel.USER,
                source="dialogue",
                timestamp=u.timestamp,
            )
            for u in ctx.utterances
            if u.speaker != ctx.speaker
        ]
        layer.observe(heard)
        run = _Run(instruction=text, context=ctx, world=layer)
        run.step(
            "context",
            f"speaker {ctx.speaker}; {len(ctx.events)} events; "
            f"{len(heard)} requests by others{cue_failure}"
            + (f"; set aside, not evidence: {list(overrides)}" if overrides else ""),
            since,
        )
        return run

    def _speaker(self, label: str | None, world: WorldState, *, taken: set[str]) -> str:
        """The person a turn label names: by id, by name, or by category ("mom" → the one
        parent). A person already named by another label of the same utterance is not reused:
        "Mom" and "Dad" are two people even when the scene knows only one parent."""
        if label is None:
            return "user"
        people = [p for p in world.people() if p.id not in taken]
        for person in people:
            if label in (person.id.lower(), person.name.lower()):
                return person.id
        category = self.knowledge.canonical(label)
        matches = [p for p in people if category is not None and p.category == category]
        return matches[0].id if len(matches) == 1 else label

    def _expire(self, world: WorldState, layer: WorldState) -> None:
        """Hide facts older than their source's or channel's maximum age, so they are asked for
        again.

        The marker carries the stale fact's own timestamp: it hides that fact (a later entry wins
        a tie) and loses to any answer at least as recent.
        """
        if not self.config.max_age and not self.config.source_max_age:
            return
        now = self._clock()
        channels = None if self.config.source_max_age else set(self.config.max_age)
        for fact in world.current(channels):
            limit = self._limit(fact)
            if limit is None:
                continue
            if not (fact.absent and fact.stale) and now - fact.timestamp > limit:
                layer.observe(
                    fact.model_copy(
                        update={
                            "value": None,
                            "absent": True,
                            "stale": True,
                            "source": f"{fact.source} (stale: older than {limit:g} s)",
                        }
                    )
                )

    def _hypothesized(self, run: _Run, proposed: object, since: float) -> Hypothesis | Verdict:
        """Record Stage I; a reasoner that failed yields a fail-closed verdict instead."""
        if not isinstance(proposed, Hypothesis):  # the reasoner's output is not trusted
            failure = (
                proposed
                if isinstance(proposed, Exception)
                else ReasonerError(f"hypothesize returned {type(proposed).__name__}")
            )
            return self._failed(run, "hypothesize", failure, since)
        run.step("hypothesize", _describe_hypothesis(proposed), since)
        run.trace.extend(proposed.trace)  # the reasoner's own record: model calls, fallbacks
        return proposed

    def _fresh(self, fact: Fact | None) -> bool:
        if fact is None or fact.absent:
            return False
        limit = self._limit(fact)
        return limit is None or self._clock() - fact.timestamp <= limit

    def _limit(self, fact: Fact) -> float | None:
        """The maximum age of ``fact``: its source's (longest matching prefix), else its
        channel's, else none."""
        prefixes = [p for p in self.config.source_max_age if fact.source.startswith(p)]
        if prefixes:
            return self.config.source_max_age[max(prefixes, key=len)]
        return self.config.max_age.get(fact.channel)

    def _to_ask(self, hypothesis: Hypothesis, run: _Run) -> list[EvidenceRequest]:
        """Requests whose facts are not already known and fresh in W_r."""
        out = []
        for request in hypothesis.evidence_requests:
            if request.reads and all(
                attr != "*" and self._fresh(run.world.fact(entity, attr))
                for entity, attr in request.reads
            ):
                run.trace.append(
                    TraceStep(step="acquire", detail=f"{request.render()}: already known")
                )
                continue
            out.append(request)
        return out

    def _absorb(
        self,
        run: _Run,
        requests: Sequence[EvidenceRequest],
        evidence: Sequence[Evidence],
        since: float,
    ) -> None:
        """Write evidence into the check's layer; a read a provider answered without is absent."""
        n = 0
        for answer in evidence:
            run.world.apply(answer)
            n += len(answer.facts)
        contradicted = _contradictions(evidence)
        run.world.observe(contradicted)
        self._expire(run.world, run.world)  # an answer older than its channel allows is not used
        returned = {(f.entity, f.attribute) for answer in evidence for f in answer.facts}
        stamp = self._clock()
        # `acquire` answers in request order; pairing by position survives repeated ids.
        for request, answer in zip(requests, evidence, strict=True):
            if answer.status != "answered":
                continue  # a provider failed or none was asked: what it would have said is unknown
            for entity, attribute in request.reads:
                known = run.world.fact(entity, attribute)
                if (
                    attribute != "*"
                    and (entity, attribute) not in returned
                    and (known is None or known.absent)
                ):
                    run.world.observe(
                        Fact(
                            entity=entity,
                            attribute=attribute,
                            value=None,
                            channel=request.channel,
                            source=answer.provider or "provider",
                            timestamp=stamp,
                            absent=True,
                        )
                    )
        detail = f"{n} facts from {len(evidence)} requests written to W_r"
        if contradicted:
            disputed = ", ".join(f"{f.entity}.{f.attribute}" for f in contradicted)
            detail += f"; sources disagree on {disputed}, left unknown"
        run.step("update", detail, since)

    def _revised(self, run: _Run, revised: object, since: float) -> Revision | None:
        """Record Stage II; without a revision the core's own evaluation decides alone."""
        if not isinstance(revised, Revision):
            failure = (
                revised
                if isinstance(revised, Exception)
                else ReasonerError(f"revise returned {type(revised).__name__}")
            )
            detail = f"failed ({type(failure).__name__}: {failure}); the core decides alone"
            run.step("revise", detail, since)
            return None
        run.step("revise", _describe_revision(revised), since)
        run.trace.extend(revised.trace)
        return revised

    def _decide(self, run: _Run, hypothesis: Hypothesis, revision: Revision | None) -> Verdict:
        since = time.perf_counter()
        view = KnowledgeView(run.world, self.knowledge)
        scored = score_constraints(
            hypothesis.constraints,
            hypothesis.human,
            run.world,
            self.knowledge,
            min_confidence=self.config.min_confidence,
        )
        violations = backed_violations(scored, self.taxonomy)
        ranked, types = adjudicate(violations, self.taxonomy)
        if revision is not None:
            claimed = set(revision.supported_types)
            dropped = sorted(t.value for t in claimed - set(types))
            added = sorted(t.value for t in set(types) - claimed)
            detail = f"kept {[t.value for t in types]}"
            if dropped:
                detail += f"; dropped unsupported {dropped}"
            if added:
                detail += f"; added from evidence {added}"
            run.step("filter", detail, since)
        constraints = [s.constraint for s in scored]
        is_admissible = admissible(constraints) and not hypothesis.unmapped
        if not hypothesis.human.intent:
            is_admissible = False
        risk = hypothesis.task_risk
        trust = min(
            [run.context.trust]
            + [1.0 - c.confidence for c in run.context.cues if c.cue == "low_trust"]
        )
        tau = threshold(
            self.config.tau,
            risk=risk,
            trust=trust,
            uncertainty=hypothesis.human.uncertainty,
            gains=self.config.tau_gains,
        )
        score = delta(
            _assumed(scored),
            self.config.weights,
            rho=self.config.rho,
            tau=tau,
            admissible=is_admissible,
        )
        run.step(
            "discrepancy",
            f"Δ={score.total:.3f} (p={score.physical:.2f} d={score.digital:.2f} "
            f"n={score.normative:.2f} i={score.intent:.2f}) τ={tau:.3f} A={int(is_admissible)}",
            since,
        )
        since = time.perf_counter()
        unverified = [
            s.constraint
            for s in scored
            if s.constraint.sat_h is TriState.TRUE and s.constraint.sat_r is TriState.UNKNOWN
        ]
        severity = self._severity(ranked, view) if ranked else Severity.NONE
        repair, explanation = plan_repair(
            ranked,
            unverified,
            hypothesis.human.intent,
            view,
            self.knowledge,
            self.taxonomy,
            triggered=score.triggered,
            severity=severity,
            unmapped=hypothesis.unmapped,
        )
        run.step("repair", f"{repair.kind.value}", since)
        used = _used_facts(scored, run.world)
        return Verdict(
            instruction=run.instruction,
            wsm=bool(ranked),
            primary_type=types[0] if types else None,
            types=tuple(types),
            violated=tuple(ranked),
            failed_assumptions=tuple(v.constraint.text for v in ranked),
            unverifiable=tuple(dict.fromkeys(c.text for c in unverified)),
            severity=severity,
            repair=repair,
            explanation=explanation,
            delta=score,
            admissible=is_admissible,
            evidence=tuple(used),
            evidence_sources=tuple(dict.fromkeys(f.channel for f in used)),
            requests=hypothesis.evidence_requests,
            frames=hypothesis.human.intent,
            constraints=tuple(constraints),
            trace=(
                *run.trace,
                TraceStep(
                    step="total", detail="", elapsed_ms=(time.perf_counter() - run.started) * 1e3
                ),
            ),
        )

    def _failed(self, run: _Run, stage: str, exc: BaseException, since: float) -> Verdict:
        """Fail closed: a reasoner that could not run never lets the robot proceed."""
        run.step(stage, f"failed ({type(exc).__name__}: {exc}); failing closed", since)
        message = "I could not verify this instruction, so I will not act on it yet."
        weights = self.config.weights.normalised()
        # Nothing was verified: the intent could not even be estimated, and A = 0.
        score = DeltaScore(
            physical=0.0,
            digital=0.0,
            normative=0.0,
            intent=1.0,
            weights=weights,
            total=weights[DeltaComponent.INTENT],
            tau=self.config.tau,
            admissible=False,
            triggered=True,
        )
        return Verdict(
            instruction=run.instruction,
            wsm=False,
            repair=Repair(
                kind=RepairKind.CLARIFY, message=message, question="Could you confirm or rephrase?"
            ),
            explanation=f"{message} ({stage} failed: {type(exc).__name__})",
            delta=score,
            admissible=False,
            trace=tuple(run.trace),
        )


def _call_within(stage: Callable[[], object], seconds: float | None) -> object:
    """A reasoner stage's result, or the exception it raised, or a ``TimeoutError`` when it has
    not returned within ``seconds`` (it is then abandoned on its daemon thread)."""
    if seconds is None:
        try:
            return stage()
        except Exception as exc:  # a failing reasoner is a finding: fail closed
            return exc
    box: list[object] = []
    finished = threading.Event()

    def work() -> None:
        try:
            box.append(stage())
        except Exception as exc:
            box.append(exc)
        finished.set()

    if seconds > 0:
        threading.Thread(target=work, name="wsm-reasoner", daemon=True).start()
    if seconds > 0 and finished.wait(seconds):
        return box[0]
    return TimeoutError("no answer before the check's deadline")


async def _await_within(stage: Coroutine[Any, Any, object], seconds: float | None) -> object:
    """Like :func:`_call_within`, for a coroutine."""
    try:
        if seconds is None:
            return await stage
        return await asyncio.wait_for(stage, max(seconds, 0.0))
    except TimeoutError:
        return TimeoutError("no answer before the check's deadline")
    except Exception as exc:
        return exc


def _contradictions(evidence: Sequence[Evidence]) -> list[Fact]:
    """A zero-confidence fact for each attribute that sources answered differently in one check.

    Each source's latest answers count (a source that reports a change over time is not
    contradicting itself; two different values at the same instant are). When the answers differ
    the check cannot tell which is right, so the marker, which is as recent as the newest answer,
    leaves every condition that reads the attribute unknown.
    """
    latest: dict[tuple[str, str], dict[tuple[Channel, str], list[Fact]]] = {}
    for answer in evidence:
        for fact in answer.facts:
            if fact.absent:
                continue
            by_source = latest.setdefault((fact.entity, fact.attribute), {})
            group = by_source.setdefault((fact.channel, fact.source), [fact])
            if fact.timestamp > group[0].timestamp:
                group[:] = [fact]
            elif fact.timestamp == group[0].timestamp and fact is not group[0]:
                group.append(fact)
    markers = []
    for by_source in latest.values():
        facts = [f for group in by_source.values() for f in group]
        if len(facts) < 2 or len({json.dumps(_norm(f.value), sort_keys=True) for f in facts}) < 2:
            continue
        newest = max(facts, key=lambda f: f.timestamp)
        markers.append(
            newest.model_copy(
                update={
                    "confidence": 0.0,
                    "source": "contradicted: " + " vs ".join(f.cite() for f in facts),
                }
            )
        )
    return markers


def _norm(value: object) -> object:
    """Spelling differences ("On" and "on ") are the same answer."""
    return value.strip().lower() if isinstance(value, str) else value


def _assumed(scored: Sequence[Scored]) -> list[Scored]:
    return [s for s in scored if s.constraint.sat_h is TriState.TRUE]


def _used_facts(scored: Sequence[Scored], world: WorldState) -> list[Fact]:
    seen: dict[tuple[str, str, str, float], Fact] = {}
    for fact in [*world.local_facts(), *(f for s in scored for f in s.facts)]:
        if fact.absent and fact.channel is Channel.USER:
            continue
        seen.setdefault((fact.entity, fact.attribute, fact.source, fact.timestamp), fact)
    return list(seen.values())


def _describe_hypothesis(h: Hypothesis) -> str:
    frames = ", ".join(f.description or f.action for f in h.human.intent) or "no action"
    return (
        f"{frames}; {len(h.assumptions)} assumptions; candidates "
        f"{[t.value for t in h.candidate_types]}; {len(h.evidence_requests)} requests"
        + (f"; unmapped {list(h.unmapped)}" if h.unmapped else "")
    )


def _describe_revision(r: Revision) -> str:
    primary = r.primary_type.value if r.primary_type else None
    return f"wsm={r.wsm} primary={primary} handling={r.recommended_handling.value}"
