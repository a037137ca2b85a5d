"""Plan with WSM probes (Alg. 1): capabilities, the set-based planner and probe insertion.

``plan_with_probes`` pre-checks the instruction, plans the task steps with a uniform-cost search
over states of ground facts (prerequisites such as *grasp before place* become inserted or
reordered steps), then puts the cheapest probe the robot's capabilities allow before each step
whose assumptions are not yet verified. Task actions take their effects and restorable
preconditions from the action library (``data/actions.json``); the capability table
(``data/capabilities.json``) only says which of them the robot can do, at what cost, with which
extra device rules, and which information-gathering probes it has.
"""

from __future__ import annotations

import heapq
import json
from collections.abc import Iterable, Mapping, Sequence
from functools import cache
from importlib import resources
from itertools import count
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ._discrepancy import admissible
from ._enums import Channel, RepairKind, TriState
from ._errors import ConfigurationError
from ._knowledge import Knowledge
from ._model import Constraint, Entity, EvidenceRequest, InteractionContext, Repair, Verdict
from ._offline._library import ActionLibrary, ActionSpec, load_library
from ._predicates import Effect
from ._validation import first_error
from ._verifier import Verifier
from ._world import WorldState

__all__ = [
    "Capabilities",
    "Capability",
    "Plan",
    "PlanStep",
    "Requirement",
    "load_capabilities",
    "plan_with_probes",
]

MAX_EXPANSIONS = 20_000
"""Search states expanded before the planner gives up (small domains need a few dozen)."""

_ORDER_PENALTY = 1e-3
"""Added per earlier command still undone: among equally cheap plans, keep the user's order."""


class _Spec(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class Requirement(_Spec):
    """A device rule the action library does not state: ``action`` needs ``entity.attribute =
    value`` when its ``role`` filler is of one of ``categories`` (any filler when empty)."""

    action: str
    role: str = "theme"
    categories: tuple[str, ...] = ()
    entity: str
    """An entity id or a ``$role`` template."""
    attribute: str
    value: Any
    text: str = ""
    """The rule in words; ``{role}`` names the filler."""


class Capability(_Spec):
    """One skill of the robot: a task action from the library, or an information-gathering probe.

    A probe's ``name`` is the evidence check it runs (``Weigh``, ``DeviceState``); its effect is
    that the facts the check reads become known.
    """

    name: str
    kind: Literal["action", "probe"]
    cost: float = Field(default=1.0, gt=0.0)
    channel: Channel | None = None
    """Where a probe's answer comes from (perception, IoT, execution, policy, stakeholder)."""
    describe: str = ""
    """How a probe reads in a plan; ``{0}``, ``{1}`` are its arguments."""
    skill: str = ""
    """The kind of skill (``weigh``, ``query a device``, ``ask a user``), for readers of plans."""
    insertable: bool = True
    """An action the planner may insert as a prerequisite (``keep closed`` only maintains a state,
    so it is never inserted to bring one about)."""


class Capabilities(_Spec):
    """What the host robot can do: task actions, device rules and probes, each with a cost."""

    actions: dict[str, Capability] = Field(default_factory=dict)
    probes: dict[str, Capability] = Field(default_factory=dict)
    requirements: tuple[Requirement, ...] = ()
    every_action: float | None = Field(default=None, gt=0.0)
    """When set, every library action not listed is available at this cost (the bundled robot
    can do whatever the library describes); when ``None``, only the listed actions."""

    def action(self, name: str, library: ActionLibrary) -> Capability | None:
        """The capability for library action ``name``, if the robot has it."""
        found = self.actions.get(name)
        if found is None and self.every_action is not None and name in library.actions:
            found = Capability(name=name, kind="action", cost=self.every_action)
        return found

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Capabilities:
        """Build from the JSON form of ``data/capabilities.json``; raises ConfigurationError."""
        try:
            raw = dict(data)
            raw.pop("version", None)
            actions = {
                n: {"name": n, "kind": "action", **spec}
                for n, spec in dict(raw.pop("actions", {})).items()
            }
            probes = {
                n: {"name": n, "kind": "probe", **spec}
                for n, spec in dict(raw.pop("probes", {})).items()
            }
            return cls.model_validate({"actions": actions, "probes": probes, **raw})
        except (ValidationError, TypeError, ValueError) as exc:
            detail = first_error(exc) if isinstance(exc, ValidationError) else str(exc)
            raise ConfigurationError(f"invalid capabilities: {detail}") from None

    def without_probes(self) -> Capabilities:
        """The same robot with no probes (the refinement ablation)."""
        return self.model_copy(update={"probes": {}})

    def only(self, actions: Iterable[str] = (), probes: Iterable[str] = ()) -> Capabilities:
        """A robot with a subset of the listed skills (and no others)."""
        keep_a, keep_p = set(actions), set(probes)
        return self.model_copy(
            update={
                "actions": {n: c for n, c in self.actions.items() if n in keep_a},
                "probes": {n: c for n, c in self.probes.items() if n in keep_p},
                "every_action": None,
            }
        )

    def check_against(self, library: ActionLibrary) -> None:
        """Raise ConfigurationError if an action capability names no library action."""
        unknown = sorted(set(self.actions) - set(library.actions))
        if unknown:
            raise ConfigurationError(
                f"capabilities name actions the library does not have: {', '.join(unknown)}"
            )


@cache
def load_capabilities() -> Capabilities:
    """The bundled capability table (a household robot with every library action; cached)."""
    text = resources.files("wsm").joinpath("data/capabilities.json").read_text(encoding="utf-8")
    return Capabilities.from_dict(json.loads(text))


class PlanStep(BaseModel):
    """One step of a plan: a task action or a probe."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    kind: Literal["action", "probe"]
    name: str
    """The library action (``grasp``) or the probe's check (``Weigh``)."""
    text: str
    """The step in words (``grasp the toy``, ``Weigh(cup)``)."""
    origin: Literal["instruction", "prerequisite", "probe"]
    frame: int | None = None
    """The command of the instruction it carries out or serves."""
    roles: dict[str, str] = Field(default_factory=dict)
    effects: tuple[Effect, ...] = ()
    cost: float = 0.0
    irreversible: bool = False
    reordered: bool = False
    """An instruction step moved before an earlier command because that one needs it."""
    reason: str = ""
    fixes: tuple[str, ...] = ()
    """Constraint ids an inserted prerequisite restores."""
    request: EvidenceRequest | None = None
    """For a probe: the evidence request it runs."""
    serves: tuple[str, ...] = ()
    """For a probe: the constraint ids it helps decide."""
    fallbacks: tuple[EvidenceRequest, ...] = ()
    """For a probe: dearer requests for the same assumptions, run in order while its reads stay
    unknown (the coaster did not answer, so weigh the cup)."""

    def render(self) -> str:
        """The step as one line."""
        tag = {"instruction": "do", "prerequisite": "insert", "probe": "probe"}[self.origin]
        extra = " (reordered)" if self.reordered else ""
        why = f" — {self.reason}" if self.reason else ""
        return f"[{tag}] {self.text}{extra}{why}"


class Plan(BaseModel):
    """A WSM-aware plan ``Π*``, or the clarification the pre-check asks for instead."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    instruction: str
    status: Literal["ready", "clarify"]
    steps: tuple[PlanStep, ...] = ()
    repair: Repair | None = None
    """With ``clarify``: what to say instead of planning."""
    precheck: Verdict
    """The check on ``W_r^0`` the plan was built from."""
    context: InteractionContext = Field(default_factory=InteractionContext)
    unprobed: tuple[str, ...] = ()
    """Uncertain assumptions no capability can probe (left to the check before the step)."""
    expanded: int = 0
    """Search states the planner expanded."""

    @property
    def cost(self) -> float:
        """Total cost of the steps."""
        return sum(s.cost for s in self.steps)

    @property
    def probes(self) -> tuple[PlanStep, ...]:
        """The probe steps."""
        return tuple(s for s in self.steps if s.kind == "probe")

    @property
    def actions(self) -> tuple[PlanStep, ...]:
        """The task-action steps."""
        return tuple(s for s in self.steps if s.kind == "action")

    def render(self) -> str:
        """The plan as readable lines."""
        if self.status == "clarify":
            message = self.repair.message if self.repair else "clarification needed"
            return f"Plan: clarify first — {message}\n"
        lines = [f"Plan for: {self.instruction}"]
        lines += [f"  {i}. {s.render()}" for i, s in enumerate(self.steps, 1)]
        lines += [f"  (not probeable: {text})" for text in self.unprobed]
        return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------- Alg. 1


def plan_with_probes(
    instruction: str,
    world: WorldState,
    capabilities: Capabilities | None = None,
    *,
    verifier: Verifier | None = None,
    context: InteractionContext | None = None,
    library: ActionLibrary | None = None,
    probes: bool = True,
) -> Plan:
    """Alg. 1: pre-check, plan the task, insert probes before steps with unverified assumptions.

    Args:
        instruction: what the person asked.
        world: the robot state ``W_r^0`` (not modified).
        capabilities: the robot's skills (default: :func:`load_capabilities`).
        verifier: checks the instruction (default: the offline reasoner with no providers, so
            only what ``world`` already holds counts; evidence comes from the plan's probes).
        context: the interaction so far.
        library: the action library task actions come from (default: the bundled one).
        probes: ``False`` plans without probe insertion (the refinement ablation).

    The pre-check returns a clarification when the instruction is inadmissible for a reason no
    probe can remove (a verified norm or high-severity violation, an unmapped part, no action),
    or when the robot lacks a capability the instruction needs or no plan reaches the goal.
    """
    caps = capabilities or load_capabilities()
    lib = library or load_library()
    caps.check_against(lib)
    checker = verifier or Verifier([])
    ctx = context or InteractionContext()
    verdict = checker.check(instruction, world, ctx)
    base = {"instruction": instruction, "precheck": verdict, "context": ctx}

    blocked = _precheck_blocks(verdict)
    if blocked is not None:
        return Plan(status="clarify", repair=blocked, **base)
    frames = [f for f in verdict.frames if not f.negated]
    missing = sorted({f.action for f in frames if caps.action(f.action, lib) is None})
    if missing:
        what = ", ".join(missing)
        message = f"I can't do that myself: I have no skill for {what}."
        return Plan(
            status="clarify",
            repair=Repair(
                kind=RepairKind.CLARIFY, message=message, question="Can I help otherwise?"
            ),
            **base,
        )
    search = _Search(verdict, world, caps, lib, checker.knowledge)
    found = search.run()
    if found is None:
        message = "I can't find a sequence of my skills that does that."
        return Plan(
            status="clarify",
            repair=Repair(kind=RepairKind.CLARIFY, message=message, question="Could you rephrase?"),
            expanded=search.expanded,
            **base,
        )
    steps = list(found)
    unprobed: list[str] = []
    if probes:
        steps, unprobed = _insert_probes(steps, verdict, caps, world)
    return Plan(
        status="ready",
        steps=tuple(steps),
        unprobed=tuple(unprobed),
        expanded=search.expanded,
        **base,
    )


def _precheck_blocks(verdict: Verdict) -> Repair | None:
    """The clarification, if ``A = 0`` on ``W_r^0`` for a reason probes cannot remove."""
    if verdict.admissible:
        return None
    if not verdict.frames or admissible(verdict.constraints):
        # Every constraint is fine, yet A = 0: nothing mapped, or part of it did not.
        return verdict.repair
    # Optimistic completion: could verifying the unknowns make it admissible?
    completed = [
        c.model_copy(update={"sat_r": TriState.TRUE}) if c.sat_r is TriState.UNKNOWN else c
        for c in verdict.constraints
    ]
    return None if admissible(completed) else verdict.repair


# --------------------------------------------------------------------------- the planner

_Key = tuple[str, str]
_State = tuple[frozenset[tuple[str, str, str]], int]
"""(ground facts ``(entity, attribute, json value)``, bit set of commands done)."""


def _j(value: Any) -> str:
    return json.dumps(value, sort_keys=True)


class _Operator:
    """A ground action: preconditions and effects over ground facts."""

    def __init__(
        self,
        step: PlanStep,
        needs: Sequence[tuple[str, str, Any, str, str]],
        frame: int | None,
    ) -> None:
        self.step = step
        # (entity, attribute, json value, library rule or "", the condition in words)
        self.needs = [(e, a, _j(v), rule, text) for e, a, v, rule, text in needs]
        self.frame = frame
        self.sets = [(eff.entity, eff.attribute, _j(eff.value)) for eff in step.effects]

    def unmet(self, facts: frozenset[tuple[str, str, str]]) -> list[tuple[str, str, str, str, str]]:
        return [n for n in self.needs if (n[0], n[1], n[2]) not in facts]

    def apply(self, facts: frozenset[tuple[str, str, str]]) -> frozenset[tuple[str, str, str]]:
        keys = {(e, a) for e, a, _ in self.sets}
        kept = {f for f in facts if (f[0], f[1]) not in keys}
        return frozenset(kept | set(self.sets))


class _Search:
    """Uniform-cost search over sets of ground facts (see docs/planning.md).

    Operators are the instruction's commands (each done once) and the actions that achieve a
    precondition some operator needs, found by matching the library effects against it.
    A fact not known in ``W_r^0`` is not assumed to hold, so the prerequisite is planned; the
    executor skips an inserted step whose effects already hold when it comes to it.
    """

    def __init__(
        self,
        verdict: Verdict,
        world: WorldState,
        caps: Capabilities,
        lib: ActionLibrary,
        knowledge: Knowledge,
    ) -> None:
        self.knowledge = knowledge
        self.verdict = verdict
        self.world = world
        self.caps = caps
        self.lib = lib
        self.expanded = 0
        self.commands: list[_Operator] = []
        self.achievers: list[_Operator] = []
        for index, frame in enumerate(verdict.frames):
            if frame.negated:
                continue
            roles = dict(frame.roles)
            text = frame.description or frame.text
            self.commands.append(self._operator(frame.action, roles, index, text, "instruction"))
        self._ground_achievers()

    # ---------------------------------------------------------------- grounding

    def _operator(
        self,
        action: str,
        roles: dict[str, str],
        frame: int | None,
        text: str,
        origin: Literal["instruction", "prerequisite"],
        reason: str = "",
    ) -> _Operator:
        spec = self.lib.actions[action]
        cap = self.caps.action(action, self.lib)
        assert cap is not None  # only actions the robot has are grounded
        bind = {**roles, "robot": "robot"}
        effects = tuple(
            Effect(entity=entity, attribute=e.attribute, value=_ground_value(e.value, bind))
            for e in spec.effects
            if (entity := _ground(e.entity, bind)) is not None
        )
        step = PlanStep(
            kind="action",
            name=action,
            text=text,
            origin=origin,
            frame=frame,
            roles=roles,
            effects=effects,
            cost=cap.cost,
            irreversible=spec.irreversible,
            reason=reason,
        )
        return _Operator(step, self._needs(action, spec, bind), frame)

    def _needs(
        self, action: str, spec: ActionSpec, bind: dict[str, str]
    ) -> list[tuple[str, str, Any, str, str]]:
        """Restorable preconditions: library ones that name prerequisites, plus device rules."""
        needs: list[tuple[str, str, Any, str, str]] = []
        labels = {}
        for role, filler in bind.items():
            known = self.world.entity(filler)
            labels[role] = known.label if known is not None else filler
        for pre in spec.preconditions:
            p = pre.predicate
            if not pre.prerequisites or pre.applies_if or p.get("kind") != "attr":
                continue
            if p.get("op") != "eq":
                continue
            entity = _ground(str(p.get("entity", "")), bind)
            value = _ground_value(p.get("value"), bind)
            if entity is not None and not _unbound(value):
                try:
                    text = pre.text.format(**labels)
                except (KeyError, IndexError):
                    text = pre.text
                needs.append((entity, str(p["attribute"]), value, f"{action}.{pre.id}", text))
        for rule in self.caps.requirements:
            if rule.action != action or rule.role not in bind:
                continue
            target = self.world.entity(bind[rule.role])
            if rule.categories and (target is None or not self._is_one_of(target, rule.categories)):
                continue
            entity = _ground(rule.entity, bind)
            if entity is not None:
                label = target.label if target is not None else bind[rule.role]
                try:
                    why = rule.text.format(**{rule.role: label})
                except (KeyError, IndexError):
                    why = rule.text
                needs.append((entity, rule.attribute, rule.value, "", why))
        return needs

    def _is_one_of(self, entity: Entity, categories: Sequence[str]) -> bool:
        for name in categories:
            wanted = self.knowledge.canonical(name) or name
            if entity.category == wanted or self.knowledge.is_a(entity.category, wanted):
                return True
        return False

    def _ground_achievers(self) -> None:
        """Actions whose library effect matches a needed fact, to a fixed point."""
        pending = [n for op in self.commands for n in op.needs]
        seen: set[tuple[str, str, str]] = set()
        while pending:
            entity, attribute, value, _, why = pending.pop()
            if (entity, attribute, value) in seen:
                continue
            seen.add((entity, attribute, value))
            for action in sorted(self.lib.actions):
                cap = self.caps.action(action, self.lib)
                if cap is None or not cap.insertable:
                    continue
                spec = self.lib.actions[action]
                for eff in spec.effects:
                    roles = _unify(eff.entity, entity, {}) if eff.attribute == attribute else None
                    if roles is None:
                        continue
                    roles = _unify_value(eff.value, json.loads(value), roles)
                    if roles is None or not set(roles) <= set(spec.roles) | {"robot"}:
                        continue
                    roles.pop("robot", None)
                    if any(r not in roles for r in spec.requires):
                        continue
                    text = _describe(spec, roles, self.world)
                    op = self._operator(action, roles, None, text, "prerequisite", why)
                    self.achievers.append(op)
                    pending.extend(op.needs)

    # ---------------------------------------------------------------- search

    def _initial(self) -> frozenset[tuple[str, str, str]]:
        keys: set[_Key] = set()
        for op in [*self.commands, *self.achievers]:
            keys |= {(e, a) for e, a, *_ in op.needs}
            keys |= {(e, a) for e, a, _ in op.sets}
        facts = set()
        for entity, attribute in keys:
            known = self.world.fact(entity, attribute)
            if known is not None and not known.absent:
                facts.add((entity, attribute, _j(known.value)))
        return frozenset(facts)

    def run(self) -> list[PlanStep] | None:
        goal = (1 << len(self.commands)) - 1
        start: _State = (self._initial(), 0)
        tie = count()
        queue: list[tuple[float, int, _State, tuple[tuple[int, bool], ...]]] = [
            (0.0, next(tie), start, ())
        ]
        best: dict[_State, float] = {start: 0.0}
        ops = [*self.commands, *self.achievers]
        while queue:
            cost, _, state, path = heapq.heappop(queue)
            if cost > best.get(state, float("inf")):
                continue
            facts, done = state
            if done == goal:
                return self._steps(path, ops)
            self.expanded += 1
            if self.expanded > MAX_EXPANSIONS:
                return None
            for index, op in enumerate(ops):
                is_command = index < len(self.commands)
                if is_command and done & (1 << index):
                    continue
                if op.unmet(facts):
                    continue
                after = op.apply(facts)
                if not is_command and after == facts:
                    continue  # changes nothing: never worth a step
                step_cost = op.step.cost
                earlier_undone = 0
                if is_command:
                    earlier_undone = sum(1 for j in range(index) if not done & (1 << j))
                    step_cost += _ORDER_PENALTY * earlier_undone
                nxt: _State = (after, done | (1 << index) if is_command else done)
                total = cost + step_cost
                if total < best.get(nxt, float("inf")):
                    best[nxt] = total
                    heapq.heappush(
                        queue, (total, next(tie), nxt, (*path, (index, earlier_undone > 0)))
                    )
        return None

    def _steps(self, path: Sequence[tuple[int, bool]], ops: Sequence[_Operator]) -> list[PlanStep]:
        out: list[PlanStep] = []
        for position, (index, reordered) in enumerate(path):
            step = ops[index].step
            if step.origin == "prerequisite":
                served = self._served_frame(path[position + 1 :], ops, step)
                step = step.model_copy(
                    update={"frame": served, "fixes": self._fixes(step, served, ops)}
                )
            elif reordered:
                step = step.model_copy(update={"reordered": True})
            out.append(step)
        return out

    def _served_frame(
        self, rest: Sequence[tuple[int, bool]], ops: Sequence[_Operator], step: PlanStep
    ) -> int | None:
        """The first later command this step's effects help to meet, directly or through a later
        prerequisite that needs them."""
        sets = {(e.entity, e.attribute, _j(e.value)) for e in step.effects}
        for index, _ in rest:
            op = ops[index]
            if any((n[0], n[1], n[2]) in sets for n in op.needs):
                if op.frame is not None:
                    return op.frame
                sets |= set(op.sets)
        return None

    def _fixes(
        self, step: PlanStep, frame: int | None, ops: Sequence[_Operator]
    ) -> tuple[str, ...]:
        """The verifier's constraints of ``frame`` that this step makes hold (by library rule)."""
        if frame is None:
            return ()
        sets = {(e.entity, e.attribute, _j(e.value)) for e in step.effects}
        rules = {
            n[3] for op in ops if op.frame == frame for n in op.needs if (n[0], n[1], n[2]) in sets
        }
        return tuple(c.id for c in self.verdict.constraints if c.frame == frame and c.rule in rules)


def _ground(template: str, bind: Mapping[str, str]) -> str | None:
    if template.startswith("$"):
        return bind.get(template[1:])
    return template


def _ground_value(value: Any, bind: Mapping[str, str]) -> Any:
    if isinstance(value, str) and value.startswith("$"):
        return bind.get(value[1:], value)
    return value


def _unbound(value: Any) -> bool:
    return isinstance(value, str) and value.startswith("$")


def _unify(template: str, ground: str, roles: dict[str, str]) -> dict[str, str] | None:
    if not template.startswith("$"):
        return roles if template == ground else None
    name = template[1:]
    if name == "robot":
        return roles if ground == "robot" else None
    if roles.get(name, ground) != ground:
        return None
    return {**roles, name: ground}


def _unify_value(template: Any, ground: Any, roles: dict[str, str]) -> dict[str, str] | None:
    if isinstance(template, str) and template.startswith("$"):
        return _unify(template, ground, roles) if isinstance(ground, str) else None
    return roles if template == ground else None


def _describe(spec: ActionSpec, roles: Mapping[str, str], world: WorldState) -> str:
    labels = {}
    for role in spec.roles:
        entity = world.entity(roles[role]) if role in roles else None
        labels[role] = entity.label if entity is not None else roles.get(role, role)
    if spec.describe:
        try:
            return spec.describe.format(**labels)
        except (KeyError, IndexError):
            pass
    verb = spec.verbs[0] if spec.verbs else "do"
    return " ".join([verb, *(f"the {labels[r]}" for r in spec.roles if r in roles)])


# --------------------------------------------------------------------------- probe insertion


def _uncertain(verdict: Verdict) -> list[Constraint]:
    return [
        c for c in verdict.constraints if c.sat_h is TriState.TRUE and c.sat_r is TriState.UNKNOWN
    ]


def _insert_probes(
    steps: list[PlanStep], verdict: Verdict, caps: Capabilities, world: WorldState
) -> tuple[list[PlanStep], list[str]]:
    """Before each command's steps, the cheapest probe for each of its uncertain assumptions.

    A probe goes as early as possible among its command's steps: at their start, or right after
    the last of them that changes what the probe reads (the gripper is read after the grasp).
    """
    unprobed: list[str] = []
    chosen: dict[int, list[tuple[EvidenceRequest, Capability, list[str], list[EvidenceRequest]]]]
    chosen = {}
    for c in _uncertain(verdict):
        fixed = any(c.id in s.fixes for s in steps)
        if fixed:
            continue
        options = [
            (caps.probes[r.check], r)
            for r in verdict.requests
            if c.id in r.constraints and r.check in caps.probes
        ]
        if not options:
            unprobed.append(c.text)
            continue
        options.sort(key=lambda o: (o[0].cost, o[1].check, o[1].id))
        cap, request = options[0]
        picks = chosen.setdefault(c.frame, [])
        for r, _, serves, _ in picks:
            if r.id == request.id:
                serves.append(c.id)
                break
        else:
            picks.append((request, cap, [c.id], [o[1] for o in options[1:]]))
    out = _guard_prerequisites(steps, verdict, caps, world)
    for frame, picks in sorted(chosen.items(), reverse=True):
        for request, cap, serves, fallbacks in reversed(picks):
            # The command's own step and the prerequisites before it, in plan order.
            group = [i for i, s in enumerate(out) if s.frame == frame and s.kind == "action"]
            command = [i for i in group if out[i].origin == "instruction"]
            if not group or not command:
                continue
            reads = set(request.reads)
            position = group[0]
            for i in group:
                if i < command[0] and any((e.entity, e.attribute) in reads for e in out[i].effects):
                    position = i + 1
            step = _probe_step(request, cap, frame, serves, verdict, world)
            out.insert(position, step.model_copy(update={"fallbacks": tuple(fallbacks)}))
    return out, list(dict.fromkeys(unprobed))


def _guard_prerequisites(
    steps: Sequence[PlanStep], verdict: Verdict, caps: Capabilities, world: WorldState
) -> list[PlanStep]:
    """Before an inserted step whose effects are not known in W_r, the cheapest probe that reads
    them: if they already hold, the executor skips the step (the toy may already be in hand)."""
    out: list[PlanStep] = []
    for step in steps:
        keys = {(e.entity, e.attribute) for e in step.effects}
        unknown = any(_unknown(world, e, a) for e, a in keys)
        options = [
            (caps.probes[r.check], r)
            for r in verdict.requests
            if r.check in caps.probes and keys & set(r.reads)
        ]
        if step.origin == "prerequisite" and unknown and options:
            cap, request = min(options, key=lambda o: (o[0].cost, o[1].check, o[1].id))
            probe = _probe_step(request, cap, step.frame, step.fixes, verdict, world)
            out.append(probe.model_copy(update={"reason": f"is it needed: {step.text}?"}))
        out.append(step)
    return out


def _unknown(world: WorldState, entity: str, attribute: str) -> bool:
    fact = world.fact(entity, attribute)
    return fact is None or fact.absent


def _probe_step(
    request: EvidenceRequest,
    cap: Capability,
    frame: int | None,
    serves: Sequence[str],
    verdict: Verdict,
    world: WorldState,
) -> PlanStep:
    labels = []
    for arg in request.arguments:
        entity = world.entity(arg)
        labels.append(entity.label if entity is not None else arg)
    try:
        text = cap.describe.format(*labels) if cap.describe else request.render()
    except IndexError:
        text = request.render()
    texts = [c.text for c in verdict.constraints if c.id in serves]
    return PlanStep(
        kind="probe",
        name=request.check,
        text=text,
        origin="probe",
        frame=frame,
        cost=cap.cost,
        reason=f"verify: {' '.join(dict.fromkeys(texts))}",
        request=request,
        serves=tuple(serves),
    )
