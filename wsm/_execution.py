"""Execute with online monitoring (Alg. 2): probes update ``W_r``; before each task action the
instruction is checked again, and a trigger suspends execution and hands over to the norm-guided
handler (:func:`wsm._repair.plan_repair`, Alg. 3).

The world state accepts updates at any time: anything that calls ``world.observe(fact)`` (an MQTT
or Home Assistant provider, a test, another thread) is heard through
:meth:`WorldState.subscribe`. A change about something the plan involves makes the next step
boundary re-check every remaining command for a verified violation, so an irreversible action is
never started on a state that has just changed under it; another person's ``request`` fact
(channel ``user``) joins the interaction as their utterance.
"""

from __future__ import annotations

import threading
import time
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterable, Sequence
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from ._discrepancy import Scored, admissible, delta
from ._enums import Channel, RepairKind, Severity, TriState
from ._errors import InputError
from ._evidence import EvidenceProvider, acquire
from ._knowledge import KnowledgeView
from ._log import InteractionLog, LogRecord
from ._model import (
    DeltaScore,
    Evidence,
    EvidenceRequest,
    Fact,
    InteractionContext,
    Repair,
    Utterance,
    Verdict,
    ViolatedConstraint,
)
from ._planning import Plan, PlanStep
from ._repair import plan_repair
from ._verifier import Verifier
from ._world import WorldState
from .typing import Clock, worst_severity

__all__ = [
    "ActionOutcome",
    "Assessment",
    "ExecutionResult",
    "Executor",
    "SimulatedRobot",
    "assess",
    "execute",
]


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class ActionOutcome(_Frozen):
    """What the host's executor reports after a task action."""

    ok: bool = True
    facts: tuple[Fact, ...] = ()
    """What the robot observed afterwards; when empty, the step's declared effects are recorded."""
    detail: str = ""


class Executor(ABC):
    """The host robot: carries out a plan's task actions and probes.

    ``act`` is called for each task action that passed its check; ``probe`` for each probe step
    (and its fallbacks). Both run on the thread that called :func:`execute`.
    """

    @abstractmethod
    def act(self, step: PlanStep) -> ActionOutcome:
        """Carry out a task action; report whether it succeeded and what changed."""

    @abstractmethod
    def probe(self, request: EvidenceRequest) -> Evidence:
        """Run an information-gathering probe and return what it observed."""


class SimulatedRobot(Executor):
    """A robot simulated on top of evidence providers (a scene's, for instance).

    Probes are answered by the providers; task actions succeed and change a private table of
    actuated facts that later probes see instead of the providers' stale answer. ``after_act`` is
    called after each action, so a simulation can push events into the world mid-task.
    """

    def __init__(
        self,
        providers: Iterable[EvidenceProvider],
        *,
        clock: Clock | None = None,
        after_act: Callable[[PlanStep], None] | None = None,
        source: str = "simulated robot",
    ) -> None:
        self.providers = tuple(providers)
        self._clock = clock or time.time
        self._after_act = after_act
        self._source = source
        self._actuated: dict[tuple[str, str], Fact] = {}
        self.acted: list[PlanStep] = []
        """Every action carried out, in order."""
        self.probed: list[EvidenceRequest] = []
        """Every probe run, in order."""

    def act(self, step: PlanStep) -> ActionOutcome:
        stamp = self._clock()
        facts = tuple(
            Fact(
                entity=e.entity,
                attribute=e.attribute,
                value=e.value,
                channel=Channel.EXECUTION,
                source=self._source,
                timestamp=stamp,
            )
            for e in step.effects
        )
        for fact in facts:
            self._actuated[(fact.entity, fact.attribute)] = fact
        self.acted.append(step)
        if self._after_act is not None:
            self._after_act(step)
        return ActionOutcome(facts=facts, detail=f"done: {step.text}")

    def probe(self, request: EvidenceRequest) -> Evidence:
        self.probed.append(request)
        answers, _ = acquire([request], self.providers)
        answered = [a for a in answers if a.status == "answered"]
        if not answered:
            status = answers[0].status if answers else "unavailable"
            return Evidence(request=request.id, status=status, provider=self._source)
        now = self._clock()
        facts: dict[tuple[str, str], Fact] = {}
        for answer in answered:
            for fact in answer.facts:
                # Observed now: a scene's table is stamped with the scene's time.
                stamped = fact.model_copy(update={"timestamp": max(fact.timestamp, now)})
                facts[(fact.entity, fact.attribute)] = stamped
        for key, fact in self._actuated.items():
            if key in facts or key in request.reads:
                facts[key] = fact  # what the robot itself changed, not the provider's old table
        return Evidence(
            request=request.id,
            facts=tuple(facts.values()),
            relations=tuple(r for a in answered for r in a.relations),
            provider=", ".join(a.provider for a in answered),
        )


class Assessment(_Frozen):
    """The check before a step, narrowed to the command the step belongs to."""

    verdict: Verdict
    frame: int | None
    delta: DeltaScore
    admissible: bool
    triggered: bool
    repair: Repair
    explanation: str
    violated: tuple[ViolatedConstraint, ...] = ()
    handled: tuple[ViolatedConstraint, ...] = ()
    """Verified violations a pending plan step repairs (the grasp the person assumed done)."""


def assess(
    instruction: str,
    frame: int | None,
    world: WorldState,
    verifier: Verifier,
    context: InteractionContext,
    *,
    exclude: frozenset[str] = frozenset(),
    decided_only: bool = False,
) -> Assessment:
    """Re-estimate ``W_h``, compute Δ and A for one command of the instruction, and the repair.

    ``exclude`` names constraints a pending plan step will still decide or restore (a probe, an
    inserted grasp); ``decided_only`` triggers only on verified violations (the re-check of later
    commands after an update, whose probes have not run yet).
    """
    verdict = verifier.check(instruction, world, context)
    constraints = verdict.constraints
    whole = frame is None or not verdict.frames or frame >= len(verdict.frames)
    if whole or (not exclude and all(c.frame == frame for c in constraints)):
        # The check covers exactly this command: its verdict is the assessment.
        trig = verdict.delta.triggered and (bool(verdict.violated) or not decided_only)
        return Assessment(
            verdict=verdict,
            frame=frame,
            delta=verdict.delta,
            admissible=verdict.admissible,
            triggered=trig,
            repair=verdict.repair if trig or not verdict.delta.triggered else _proceed(verdict),
            explanation=verdict.explanation,
            violated=verdict.violated,
        )
    mine = [c for c in constraints if c.frame == frame and c.id not in exclude]
    handled = tuple(v for v in verdict.violated if v.constraint.id in exclude)
    # A = 0 with every constraint admissible means the instruction was not understood at all.
    understood = verdict.admissible or not admissible(constraints)
    is_admissible = understood and admissible(mine)
    backing = {v.constraint.id: v.evidence for v in verdict.violated}
    score = delta(
        [Scored(c, backing.get(c.id, ())) for c in mine],
        verifier.config.weights,
        rho=verifier.config.rho,
        tau=verdict.delta.tau,
        admissible=is_admissible,
    )
    ranked = [
        v
        for v in verdict.violated
        if v.constraint.frame == frame and v.constraint.id not in exclude
    ]
    trig = score.triggered and (bool(ranked) or not decided_only)
    unverified = [c for c in mine if c.sat_h is TriState.TRUE and c.sat_r is TriState.UNKNOWN]
    view = KnowledgeView(world, verifier.knowledge)
    severity = worst_severity(ranked, view) if ranked else Severity.NONE
    repair, explanation = plan_repair(
        ranked,
        unverified,
        verdict.frames,
        view,
        verifier.knowledge,
        verifier.taxonomy,
        triggered=trig,
        severity=severity,
    )
    return Assessment(
        verdict=verdict,
        frame=frame,
        delta=score,
        admissible=is_admissible,
        triggered=trig,
        repair=repair,
        explanation=explanation,
        violated=tuple(ranked),
        handled=handled,
    )


def _proceed(verdict: Verdict) -> Repair:
    return Repair(kind=RepairKind.PROCEED, message=f"Proceeding: {verdict.instruction}")


class ExecutionResult(_Frozen):
    """How an execution ended, with its interaction log."""

    status: Literal["completed", "suspended", "failed", "clarify"]
    """``completed``: every step ran; ``suspended``: a check triggered and the handler took over;
    ``failed``: the executor reported a failure; ``clarify``: the plan was a clarification."""
    plan: Plan
    stopped_at: int | None = None
    """Index of the step execution stopped before (suspended) or at (failed)."""
    done: tuple[int, ...] = ()
    """Indices of the steps carried out."""
    skipped: tuple[int, ...] = ()
    """Inserted steps not needed when their turn came (their effects already held)."""
    repair: Repair | None = None
    explanation: str = ""
    assessment: Assessment | None = None
    """The check that suspended execution."""
    handled: tuple[ViolatedConstraint, ...] = ()
    """Verified mismatches the plan's own inserted steps repaired (execute with explanation)."""
    records: tuple[LogRecord, ...] = ()

    @property
    def mismatch(self) -> bool:
        """A verified world-state mismatch was found: it stopped the execution (or the pre-check),
        or an inserted step repaired it."""
        if self.handled:
            return True
        if self.assessment is not None:
            return bool(self.assessment.violated)
        return self.status == "clarify" and self.plan.precheck.wsm


class _Monitor:
    """Hears world updates from other sources while a plan runs."""

    def __init__(self, entities: set[str], speaker: str) -> None:
        self.entities = entities
        self.speaker = speaker
        self._lock = threading.Lock()
        self._pending: list[Fact] = []
        self._writer: int | None = None

    def heard(self, facts: tuple[Fact, ...]) -> None:
        if self._writer == threading.get_ident():
            return  # our own probe answers and action effects
        relevant = [f for f in facts if f.entity in self.entities or _is_request(f, self.speaker)]
        if relevant:
            with self._lock:
                self._pending.extend(relevant)

    def drain(self) -> list[Fact]:
        with self._lock:
            out, self._pending = self._pending, []
        return out

    def write(self, world: WorldState, facts: Sequence[Fact]) -> None:
        self._writer = threading.get_ident()
        try:
            world.observe(facts)
        finally:
            self._writer = None


def _is_request(fact: Fact, speaker: str) -> bool:
    return (
        fact.attribute == "request"
        and fact.channel is Channel.USER
        and fact.entity != speaker
        and isinstance(fact.value, str)
        and bool(fact.value.strip())
    )


def execute(
    plan: Plan,
    executor: Executor,
    world: WorldState,
    *,
    verifier: Verifier | None = None,
    log: InteractionLog | None = None,
    clock: Clock | None = None,
) -> ExecutionResult:
    """Alg. 2: run ``plan`` on ``executor``, checking before every task action.

    Probe answers and action effects are written into ``world`` (pass ``world.layer()`` to keep
    yours unchanged; updates pushed into the original still reach the run). ``verifier`` does the
    checks (default: the offline reasoner with no providers, so only probes bring evidence); the
    records go to ``log`` (default: an in-memory :class:`InteractionLog`); ``clock`` stamps the
    facts the run records itself (absent answers, effects the executor did not report).
    """
    out = log if log is not None else InteractionLog()
    checker = verifier or Verifier([])
    run = _Run(plan, executor, world, checker, out, clock or time.time)
    unsubscribe = world.subscribe(run.monitor.heard)
    try:
        return run.go()
    finally:
        unsubscribe()


def _plan_entities(plan: Plan) -> set[str]:
    names: set[str] = set()
    for frame in plan.precheck.frames:
        names |= set(frame.roles.values())
    for step in plan.steps:
        names |= set(step.roles.values())
        names |= {e.entity for e in step.effects}
        if step.request is not None:
            names |= set(step.request.arguments) | {e for e, _ in step.request.reads}
    names |= {f.entity for f in plan.precheck.evidence}
    for request in plan.precheck.requests:
        names |= {e for e, _ in request.reads}
    return names


class _Run:
    def __init__(
        self,
        plan: Plan,
        executor: Executor,
        world: WorldState,
        verifier: Verifier,
        log: InteractionLog,
        clock: Clock,
    ) -> None:
        self.clock = clock
        self.plan = plan
        self.executor = executor
        self.world = world
        self.verifier = verifier
        self.log = log
        self.context = plan.context
        self.monitor = _Monitor(_plan_entities(plan), plan.context.speaker)
        self.done: list[int] = []
        self.skipped: list[int] = []
        self.handled: dict[str, ViolatedConstraint] = {}

    def result(self, status: Any, **fields: Any) -> ExecutionResult:
        return ExecutionResult(
            status=status,
            plan=self.plan,
            done=tuple(self.done),
            skipped=tuple(self.skipped),
            handled=tuple(self.handled.values()),
            records=self.log.records,
            **fields,
        )

    def go(self) -> ExecutionResult:
        plan = self.plan
        self.log.append(
            "plan",
            f"{plan.status}: {plan.instruction}",
            instruction=plan.instruction,
            status=plan.status,
            steps=[s.render() for s in plan.steps],
            unprobed=list(plan.unprobed),
        )
        if plan.status == "clarify":
            repair = plan.repair or plan.precheck.repair
            self.log.append(
                "decision", f"{repair.kind.value}: {repair.message}", repair=repair.kind.value
            )
            self.log.append("outcome", "clarify", status="clarify")
            return self.result("clarify", repair=repair, explanation=plan.precheck.explanation)
        for index, step in enumerate(plan.steps):
            stopped = self.updates(index)
            if stopped is not None:
                return stopped
            if step.kind == "probe":
                self.probe(index, step)
                continue
            stopped = self.action(index, step)
            if stopped is not None:
                return stopped
        self.log.append("outcome", "completed", status="completed")
        return self.result("completed")

    # ------------------------------------------------------------------ online updates

    def updates(self, index: int) -> ExecutionResult | None:
        """Log what changed since the last step; re-check every remaining command if anything
        the plan involves did, and suspend on a verified violation."""
        heard = self.monitor.drain()
        if not heard:
            return None
        for fact in heard:
            self.log.append("update", fact.cite(), step=index, fact=fact.model_dump(mode="json"))
            if _is_request(fact, self.context.speaker):
                said = Utterance(speaker=fact.entity, text=fact.value, timestamp=fact.timestamp)
                self.context = self.context.model_copy(
                    update={"events": (*self.context.events, said)}
                )
        remaining = sorted(
            {s.frame for s in self.plan.steps[index:] if s.frame is not None and s.kind == "action"}
        )
        for frame in remaining:
            found = self.check(index, frame, decided_only=True)
            if found.triggered:
                return self.suspend(index, found)
        return None

    # ------------------------------------------------------------------ probes

    def probe(self, index: int, step: PlanStep) -> None:
        if step.request is None:
            raise InputError(f"probe step {index + 1} ({step.text}) carries no evidence request")
        for request in (step.request, *step.fallbacks):
            self.log.append("probe", request.render(), step=index, check=request.check)
            try:
                answer = self.executor.probe(request)
            except Exception as exc:  # a failed probe leaves its facts unknown: fail closed
                answer = Evidence(request=request.id, status="error", detail=str(exc))
            self.absorb(request, answer)
            self.log.append(
                "evidence",
                f"{answer.status}: " + ("; ".join(f.cite() for f in answer.facts) or "nothing"),
                step=index,
                status=answer.status,
                facts=[f.model_dump(mode="json") for f in answer.facts],
            )
            if all(_known(self.world.fact(e, a)) for e, a in request.reads if a != "*"):
                return

    def absorb(self, request: EvidenceRequest, answer: Evidence) -> None:
        """Write a probe's answer into W_r; a read it answered without is recorded absent."""
        facts = list(answer.facts)
        if answer.status == "answered":
            returned = {(f.entity, f.attribute) for f in facts}
            stamp = self.clock()
            facts += [
                Fact(
                    entity=e,
                    attribute=a,
                    value=None,
                    channel=request.channel,
                    source=answer.provider or "probe",
                    timestamp=stamp,
                    absent=True,
                )
                for e, a in request.reads
                if a != "*" and (e, a) not in returned and not _known(self.world.fact(e, a))
            ]
        self.monitor.write(self.world, facts)
        for relation in answer.relations:
            self.world.relate(relation)

    # ------------------------------------------------------------------ task actions

    def pending(self, index: int, frame: int | None) -> frozenset[str]:
        """Constraints of ``frame`` that later steps before its command still decide or fix."""
        out: set[str] = set()
        for later in self.plan.steps[index:]:
            if later.frame != frame:
                continue
            if later.origin == "instruction":
                break
            out |= set(later.serves) | set(later.fixes)
        return frozenset(out)

    def check(self, index: int, frame: int | None, *, decided_only: bool = False) -> Assessment:
        exclude = self.pending(index, frame) if not decided_only else frozenset()
        found = assess(
            self.plan.instruction,
            frame,
            self.world,
            self.verifier,
            self.context,
            exclude=exclude,
            decided_only=decided_only,
        )
        d = found.delta
        types = [t.value for t in found.verdict.types]
        self.log.append(
            "check",
            f"Δ={d.total:.3f} τ={d.tau:.3f} A={int(found.admissible)} "
            f"{'TRIGGER' if found.triggered else 'ok'}" + (f" {types}" if found.violated else ""),
            step=index,
            instruction=self.plan.instruction,
            frame=frame,
            exclude=sorted(exclude),
            decided_only=decided_only,
            context=self.context.model_dump(mode="json"),
            world=self.world.snapshot().model_dump(mode="json"),
            acquired=[f.model_dump(mode="json") for f in found.verdict.evidence],
            delta=d.total,
            tau=d.tau,
            admissible=found.admissible,
            triggered=found.triggered,
            repair=found.repair.kind.value,
            types=[v.type.value for v in found.violated],
        )
        return found

    def action(self, index: int, step: PlanStep) -> ExecutionResult | None:
        if (
            step.origin == "prerequisite"
            and step.effects
            and all(_holds(self.world.fact(e.entity, e.attribute), e.value) for e in step.effects)
        ):
            self.skipped.append(index)
            self.log.append("step", f"skipped (already so): {step.text}", step=index)
            return None
        found = self.check(index, step.frame)
        if found.triggered:
            return self.suspend(index, found)
        for v in found.handled:
            if v.constraint.id not in self.handled:
                self.handled[v.constraint.id] = v
                self.log.append(
                    "decision",
                    f'{step.text}: repairs "{v.constraint.text}" '
                    f"({'; '.join(f.cite() for f in v.evidence)})",
                    step=index,
                    repair=RepairKind.INSERT_PREREQUISITE.value,
                    constraint=v.constraint.id,
                )
        try:
            outcome = self.executor.act(step)
        except Exception as exc:  # the robot's fault is reported, never treated as done
            outcome = ActionOutcome(ok=False, detail=f"{type(exc).__name__}: {exc}")
        if not outcome.ok:
            self.log.append("step", f"failed: {step.text} ({outcome.detail})", step=index)
            self.log.append("outcome", "failed", status="failed")
            return self.result("failed", stopped_at=index, explanation=outcome.detail)
        facts = list(outcome.facts) or [
            Fact(
                entity=e.entity,
                attribute=e.attribute,
                value=e.value,
                channel=Channel.EXECUTION,
                source="plan effect",
                timestamp=self.clock(),
            )
            for e in step.effects
        ]
        self.monitor.write(self.world, facts)
        self.done.append(index)
        self.log.append(
            "step",
            f"done: {step.text}",
            step=index,
            facts=[f.model_dump(mode="json") for f in facts],
        )
        return None

    def suspend(self, index: int, found: Assessment) -> ExecutionResult:
        repair = found.repair
        self.log.append(
            "decision",
            f"{repair.kind.value}: {repair.message}",
            step=index,
            repair=repair.kind.value,
            message=repair.message,
            inserted_steps=list(repair.inserted_steps),
            explanation=found.explanation,
        )
        self.log.append("outcome", "suspended", step=index, status="suspended")
        return self.result(
            "suspended",
            stopped_at=index,
            repair=repair,
            explanation=found.explanation,
            assessment=found,
        )


def _known(fact: Fact | None) -> bool:
    return fact is not None and not fact.absent


def _holds(fact: Fact | None, value: Any) -> bool:
    return _known(fact) and fact is not None and fact.value == value
