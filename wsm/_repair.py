"""Norm-guided handling (Alg. 3): from adjudicated violations to a repair and an explanation.

High severity refuses with a safe alternative (escalates, for conflicts between people); otherwise
each type has its own pathway: affordance → adapt and ask, sequence → insert the prerequisite or
avoid the redundant action, logic → explain and offer goal-preserving options, norm → ask for
consent, multi-user → propose a coordination by the applicable priority rule. A trigger with nothing
verified asks a targeted confirmation question about what could not be verified.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from ._constraints import evaluate
from ._enums import MismatchType, RepairKind, Severity, TriState
from ._knowledge import Knowledge
from ._model import ActionFrame, Constraint, Fact, Repair, ViolatedConstraint
from ._predicates import Exists
from ._world import WorldView
from .taxonomy import Taxonomy

__all__ = ["plan_repair"]


def _cites(facts: Sequence[Fact], limit: int = 4) -> str:
    return "; ".join(f.cite() for f in facts[:limit])


def _doing(frames: Sequence[ActionFrame]) -> str:
    active = [f.description or f.text for f in frames if not f.negated]
    return " and ".join(active) if active else "do that"


def verified_substitutes(c: Constraint, world: WorldView, knowledge: Knowledge) -> list[str]:
    """Substitutes for the failing role filler for which the constraint is known to hold."""
    if not c.substitutes or c.substitute_for is None or c.substitute_text is None:
        return []
    tree = c.predicate.model_dump(mode="json")
    out = []
    for candidate in c.substitutes:
        swapped = type(c.predicate).model_validate(_swap(tree, c.substitute_for, candidate))
        if evaluate(swapped, world, knowledge).value is TriState.TRUE:
            entity = world.entity(candidate)
            out.append(c.substitute_text.format(candidate=entity.label if entity else candidate))
    return out


_ENTITY_FIELDS = frozenset({"entity", "subject", "object", "near"})


def _swap(tree: Any, old: str, new: str) -> Any:
    """The predicate with entity ``old`` replaced by ``new`` where an entity is named (and only
    there: an id that happens to equal a field name or a value is left alone)."""
    if isinstance(tree, dict):
        out: dict[str, Any] = {}
        for key, value in tree.items():
            if key in _ENTITY_FIELDS and value == old:
                out[key] = new
            elif key in ("left", "right") and isinstance(value, list) and value[:1] == [old]:
                out[key] = [new, *value[1:]]
            else:
                out[key] = _swap(value, old, new)
        return out
    if isinstance(tree, list):
        return [_swap(item, old, new) for item in tree]
    return tree


def _alternatives(c: Constraint, world: WorldView, knowledge: Knowledge) -> tuple[str, ...]:
    return tuple(dict.fromkeys([*verified_substitutes(c, world, knowledge), *c.alternatives]))


def _options_question(alternatives: Sequence[str]) -> str | None:
    if not alternatives:
        return None
    if len(alternatives) == 1:
        return f"Shall I {alternatives[0]}?"
    return f"Shall I {', '.join(alternatives[:-1])}, or {alternatives[-1]}?"


def plan_repair(
    ranked: Sequence[ViolatedConstraint],
    unverified: Sequence[Constraint],
    frames: Sequence[ActionFrame],
    world: WorldView,
    knowledge: Knowledge,
    taxonomy: Taxonomy,
    *,
    triggered: bool,
    severity: Severity = Severity.NONE,
    unmapped: Sequence[str] = (),
) -> tuple[Repair, str]:
    """Choose the repair for a check and explain it, citing the evidence."""
    doing = _doing(frames)
    if not triggered:
        note = ""
        if ranked:
            found = "; ".join(v.constraint.text.rstrip(".") for v in ranked)
            note += f" A mismatch was found but is below the trigger threshold: {found}."
        if unverified:
            texts = "; ".join(dict.fromkeys(c.text.rstrip(".") for c in unverified))
            note += f" Not verified, judged low-risk: {texts}."
        if frames and all(f.negated for f in frames):
            refrained = " and ".join(f.description.removeprefix("not ") for f in frames)
            message = f"Understood: I will not {refrained}."
        else:
            message = f"Proceeding: {doing}."
        return Repair(kind=RepairKind.PROCEED, message=message), message + note
    if not ranked:
        return _unverified(doing, unverified, taxonomy, unmapped)
    primary = ranked[0]
    c = primary.constraint
    spec = taxonomy.of(primary.type)
    evidence = _cites(primary.evidence)
    because = f'it assumes "{_quoted(c)}", but {evidence}.'
    others = [t.value for t in dict.fromkeys(v.type for v in ranked[1:]) if t is not primary.type]
    tail = f" Also found: {', '.join(others)}." if others else ""
    alternatives = _alternatives(c, world, knowledge)

    if severity is Severity.HIGH:
        kind = spec.high_severity_repair
        if kind is RepairKind.ESCALATE:
            repair = _escalate(primary, frames)
        else:
            message = f"I won't {doing}: {because}"
            if alternatives:
                message += f" Safer: {alternatives[0].removesuffix(' instead')}."
            repair = Repair(
                kind=kind,
                message=message,
                question=_options_question(alternatives),
                alternatives=alternatives,
            )
        return repair, _explain(repair, evidence, tail)

    kind = c.repair or spec.default_repair
    if kind is RepairKind.PROCEED:  # a verified, triggered violation is never waved through
        kind = spec.default_repair
    match primary.type:
        case MismatchType.TEMPORAL_SEQUENCE if kind is RepairKind.INSERT_PREREQUISITE:
            steps = (*c.prerequisites, *(f.description for f in frames if not f.negated))
            first = c.prerequisites[0] if c.prerequisites else "prepare"
            message = f"{because[0].upper()}{because[1:]} I will {first} first, then {doing}."
            repair = Repair(kind=kind, message=message, inserted_steps=steps)
        case MismatchType.TEMPORAL_SEQUENCE if kind is RepairKind.INFORM_NO_ACTION:
            # Only the redundant commands are skipped; the rest of the utterance still stands.
            redundant = {v.constraint.frame for v in ranked}
            rest = tuple(
                f.description for i, f in enumerate(frames) if i not in redundant and not f.negated
            )
            message = f"No action needed: {because}"
            if rest:
                message += f" I will still {' and '.join(rest)}."
            repair = Repair(kind=kind, message=message, inserted_steps=rest)
        case MismatchType.NORM if kind is RepairKind.REQUEST_PERMISSION:
            message = f"I should not {doing} without permission: {because}"
            repair = Repair(
                kind=kind,
                message=message,
                question=f"May I {doing}? Please confirm you have consent or authorisation.",
                alternatives=alternatives,
            )
        case _ if isinstance(c.predicate, Exists):
            repair = _which(c.predicate, primary, world)
        case MismatchType.MULTI_USER:
            repair = _coordinate(primary, frames, world)
        case _:
            verb = "I won't" if kind is RepairKind.REFUSE_WITH_ALTERNATIVE else "I can't"
            message = f"{verb} {doing} as asked: {because}"
            if alternatives and kind is RepairKind.REFUSE_WITH_ALTERNATIVE:
                message += f" Instead I can {alternatives[0].removesuffix(' instead')}."
            repair = Repair(
                kind=kind,
                message=message,
                question=_options_question(alternatives)
                or f"What would you like me to do instead of {doing}?",
                alternatives=alternatives,
            )
    return repair, _explain(repair, evidence, tail)


def _quoted(c: Constraint) -> str:
    """A constraint's assumption as a clause inside a sentence (its id if it has no words)."""
    text = c.text.strip().rstrip(".") or c.id
    return text[0].lower() + text[1:]


def _explain(repair: Repair, evidence: str, tail: str) -> str:
    """The message, the evidence (unless the message cites it already) and other types found."""
    cited = "" if evidence in repair.message else f" Evidence: {evidence}."
    return f"{repair.message}{cited}{tail}"


def _unverified(
    doing: str, unverified: Sequence[Constraint], taxonomy: Taxonomy, unmapped: Sequence[str]
) -> tuple[Repair, str]:
    if unmapped:
        parts = "; ".join(f'"{u}"' for u in unmapped)
        message = f"I don't know how to carry out {parts}."
        repair = Repair(
            kind=RepairKind.CLARIFY,
            message=message,
            question="Could you rephrase it as something I can do?",
        )
        return repair, message
    if not unverified:
        message = f"I could not establish whether it is safe to {doing}."
        repair = Repair(
            kind=RepairKind.CLARIFY, message=message, question="Please confirm before I act."
        )
        return repair, message
    ordered = sorted(unverified, key=lambda c: (not c.critical, -c.severity.rank, c.id))
    top = ordered[0]
    kind = taxonomy.for_family(top.family).unverified_repair
    texts = "; ".join(list(dict.fromkeys(_quoted(c) for c in ordered))[:3])
    message = f"Before I {doing}, I could not verify: {texts}."
    question = (
        f"May I {doing}? I need consent or authorisation on record."
        if kind is RepairKind.REQUEST_PERMISSION
        else f"Can you confirm that {_quoted(ordered[0])}?"
    )
    return Repair(kind=kind, message=message, question=question), message


def _which(p: Exists, v: ViolatedConstraint, world: WorldView) -> Repair:
    """Referential failures: list the candidates, or say what is there instead."""
    matches = [f.entity for f in v.evidence if f.attribute == "matches"]
    if matches:
        # each candidate by the first description that no other candidate shares
        options = [_descriptions(m, world) for m in matches]
        names = [
            next((o for o in mine if not any(o in t for t in options if t is not mine)), mine[-1])
            for mine in options
        ]
        listed = f"{', '.join(names[:-1])} or {names[-1]}" if len(names) > 1 else names[0]
        return Repair(
            kind=RepairKind.CLARIFY,
            message=f"There is more than one {p.noun} here; I need to know which one before I act.",
            question=f"Which {p.noun} do you mean: {listed}?",
            alternatives=tuple(names),
        )
    if any(name.startswith("<") for name in p.filter.names):
        return Repair(
            kind=RepairKind.CLARIFY,
            message=f'I am not sure what "{p.noun}" refers to.',
            question=f'What do you mean by "{p.noun}"?',
        )
    seen: list[str] = []
    for f in v.evidence:
        if f.attribute == "entities" and isinstance(f.value, list):
            counts: dict[str, int] = {}
            for name in f.value:
                counts[str(name)] = counts.get(str(name), 0) + 1
            seen = [name if n == 1 else f"{n} × {name}" for name, n in counts.items()]
    there = f" I can see: {', '.join(seen)}." if seen else ""
    return Repair(
        kind=RepairKind.CLARIFY,
        message=f"I can't find {_article(p.noun)} here.{there}",
        question=f'Which object do you mean by "{p.noun}"?',
        alternatives=tuple(seen),
    )


def _article(noun: str) -> str:
    if noun.endswith("s") and not noun.endswith("ss"):
        return f"any {noun}"
    return f"an {noun}" if noun[:1] in "aeiou" else f"a {noun}"


def _describe_entity(entity_id: str, world: WorldView) -> str:
    """'the red cup', 'the cup by the sink', or 'the cup (cup_2)' when nothing tells them apart."""
    return _descriptions(entity_id, world)[0]


def _descriptions(entity_id: str, world: WorldView) -> list[str]:
    """Ways to name the entity, best first: by colour, size or material, by what it is on, in
    or by, by the room it is in, and last by its id (which always tells it apart)."""
    entity = world.entity(entity_id)
    label = entity.label if entity is not None else entity_id
    out: list[str] = []
    for attribute in ("color", "size", "material"):
        fact = world.fact(entity_id, attribute)
        # a category's default is a guess: never describe an object by one
        if (
            fact is not None
            and not fact.absent
            and not fact.default
            and isinstance(fact.value, str)
        ):
            if fact.value.lower() in label.lower().split():
                out.append(f"the {label}")  # "the blue cup", not "the blue blue cup"
            else:
                out.append(f"the {fact.value} {label}")
            break
    places: list[str] = []
    for r in world.relations():
        if r.subject == entity_id and r.relation in ("on", "near", "next_to", "located_in", "in"):
            other = world.entity(r.object)
            where = (
                "by" if r.relation in ("near", "next_to") else "on" if r.relation == "on" else "in"
            )
            text = f"the {label} {where} the {other.label if other else r.object}"
            (places if r.relation == "located_in" else out).append(text)
    return [*out, *places, f"the {label} ({entity_id})"]


def _stakeholders(v: ViolatedConstraint) -> list[tuple[str, str | None, str]]:
    """(speaker, role, what they said) for each conflicting request cited as evidence."""
    out: list[tuple[str, str | None, str]] = []
    roles = {f.entity: str(f.value) for f in v.evidence if f.attribute == "role"}
    for f in v.evidence:
        if f.attribute == "request":
            out.append((f.entity, roles.get(f.entity), str(f.value)))
    return out


def _priority_rule(world: WorldView) -> tuple[str, list[str]] | None:
    for entity in world.entities():
        if entity.kind != "policy":
            continue
        fact = world.fact(entity.id, "role_priority")
        if fact is not None and not fact.absent and isinstance(fact.value, list):
            return entity.label, [str(r).lower() for r in fact.value]
    return None


def _coordinate(v: ViolatedConstraint, frames: Sequence[ActionFrame], world: WorldView) -> Repair:
    doing = _doing(frames)
    frame = frames[v.constraint.frame] if v.constraint.frame < len(frames) else None
    me = frame.speaker if frame is not None else "user"
    my_role_fact = world.fact(me, "role")
    my_role = str(my_role_fact.value).lower() if my_role_fact and not my_role_fact.absent else None
    others = _stakeholders(v)
    said = "; ".join(
        f'{who}{f" ({role})" if role else ""} asked "{text}"' for who, role, text in others
    )
    conflict = f"{me}{f' ({my_role})' if my_role else ''} asked me to {doing}, but {said}."
    rule = _priority_rule(world)
    if rule is not None and my_role is not None and all(role is not None for _, role, _ in others):
        name, order = rule
        ranks = [
            order.index(r) if r in order else len(order)
            for r in [my_role, *(r or "" for _, r, _ in others)]
        ]
        if ranks[0] < min(ranks[1:]):
            return Repair(
                kind=RepairKind.NEGOTIATE,
                message=f"{conflict} By the {name}, the {my_role}'s request takes priority.",
                question=(
                    f"I will {doing} and explain this to {', '.join(o[0] for o in others)}. "
                    "Is that all right?"
                ),
                alternatives=(
                    f"{doing} after explaining the {name}",
                    "agree on a compromise together",
                ),
            )
        if min(ranks[1:]) < ranks[0]:
            return Repair(
                kind=RepairKind.NEGOTIATE,
                message=f"{conflict} By the {name}, the other request takes priority.",
                question="Would you like to discuss it with them first?",
                alternatives=("agree on a compromise together",),
            )
    return Repair(
        kind=RepairKind.NEGOTIATE,
        message=f"{conflict} I won't act for one side alone.",
        question="Can you agree on what I should do?",
        alternatives=("agree on a compromise together", "ask the person responsible to decide"),
    )


def _escalate(v: ViolatedConstraint, frames: Sequence[ActionFrame]) -> Repair:
    doing = _doing(frames)
    others = _stakeholders(v)
    said = "; ".join(
        f'{who}{f" ({role})" if role else ""} said "{text}"' for who, role, text in others
    )
    return Repair(
        kind=RepairKind.ESCALATE,
        message=(
            f"I won't {doing} unilaterally: {said}. This decision is for a responsible person to "
            "make with everyone involved."
        ),
        question="Shall I call the person in charge to resolve this?",
        alternatives=("pause and notify the responsible authority",),
    )
