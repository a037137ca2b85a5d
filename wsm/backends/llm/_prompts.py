"""The prompts: packaged text files with ``$placeholders`` filled from data and the check.

The taxonomy comes from ``wsm/taxonomy/types.json`` and the checks the robot offers from the
action library, so the prompts never restate domain knowledge the tables already hold.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache
from importlib import resources
from string import Template
from typing import Any

from ..._model import Correction, Cue, Evidence, Hypothesis, InteractionContext, Utterance
from ..._offline._library import ActionLibrary, load_library
from ..._predicates import AttrCompare, AttrIs, Predicate
from ..._reasoner import WorldSummary
from ...taxonomy import Taxonomy, load_taxonomy

__all__ = ["hypothesize_messages", "load_prompt", "retry_message", "revise_messages"]

Message = dict[str, Any]


@cache
def load_prompt(name: str) -> str:
    """The packaged prompt text ``prompts/NAME.md``."""
    path = resources.files(__package__).joinpath("prompts", f"{name}.md")
    return path.read_text(encoding="utf-8")


def _taxonomy_text(taxonomy: Taxonomy) -> str:
    rows = []
    for spec in taxonomy.types:
        repairs = ", ".join(r.value for r in spec.repair_pathway)
        rows.append(
            f"- {spec.type.value} (family {spec.family.value}, {spec.name}): {spec.definition} "
            f"Example: {spec.example} Evidence: {spec.evidence_needed}. Repairs: {repairs}."
        )
    return "\n".join(rows)


def _checks_text(library: ActionLibrary) -> str:
    by_channel: dict[str, dict[str, set[str]]] = {}
    # the library's view includes the hazard rules attached to each action
    specs = [p for name in library.actions for p in library.preconditions(name)]
    if library.multi_user is not None:
        specs.append(library.multi_user)
    for pre in specs:
        for ev in pre.evidence:
            reads = by_channel.setdefault(ev.channel.value, {}).setdefault(ev.check, set())
            reads.update(a for _, a in ev.reads if a != "*" and not a.startswith("$"))
            if ev.scope is not None:
                attrs = ev.scope.get("attributes") or [ev.scope.get("attribute")]
                reads.update(str(a) for a in attrs if a)
    lines = []
    for channel in sorted(by_channel):
        checks = by_channel[channel]
        shown = "; ".join(
            f"{check} (reads {', '.join(sorted(reads)) or 'any attribute'})"
            for check, reads in sorted(checks.items())
        )
        lines.append(f"- {channel}: {shown}")
    return "\n".join(lines)


@cache
def system_prompt() -> str:
    """The system message: role, the five types, the rules, the output contract."""
    return Template(load_prompt("system")).substitute(taxonomy=_taxonomy_text(load_taxonomy()))


@cache
def _checks() -> str:
    return _checks_text(load_library())


def _context_text(context: InteractionContext) -> str:
    lines = []
    for event in context.events:
        if isinstance(event, Utterance):
            lines.append(f"- {event.speaker} said: {event.text!r}")
        elif isinstance(event, Correction):
            excluded = f" (not {', '.join(event.excludes)})" if event.excludes else ""
            lines.append(f"- {event.speaker} corrected: {event.text!r}{excluded}")
        elif isinstance(event, Cue):
            target = f" towards {event.target}" if event.target else ""
            lines.append(f"- cue from {event.speaker}: {event.cue}{target}")
    if context.trust < 1.0:
        lines.append(f"- trust in {context.speaker}: {context.trust:.2f}")
    return "\n".join(lines) or "- nothing before this instruction"


def hypothesize_messages(
    instruction: str, context: InteractionContext, world: WorldSummary
) -> list[Message]:
    """The Stage I prompt."""
    user = Template(load_prompt("hypothesize")).substitute(
        speaker=context.speaker,
        instruction=instruction,
        context=_context_text(context),
        world=world.text(),
        checks=_checks(),
    )
    return [{"role": "system", "content": system_prompt()}, {"role": "user", "content": user}]


def _condition(predicate: Predicate) -> str:
    if isinstance(predicate, AttrIs):
        value = "" if predicate.op in ("truthy", "falsy") else f" {predicate.value!r}"
        return f"{predicate.entity}.{predicate.attribute} {predicate.op}{value}"
    if isinstance(predicate, AttrCompare):
        left, right = predicate.left, predicate.right
        return f"{left[0]}.{left[1]} {predicate.op} {right[0]}.{right[1]}"
    return f"a {predicate.kind} condition"


def _hypothesis_text(hypothesis: Hypothesis) -> str:
    lines = [
        f"- intent: {'; '.join(f.description or f.text for f in hypothesis.human.intent) or '-'}"
    ]
    for a in hypothesis.assumptions:
        c = a.constraint
        if c is None:
            lines.append(f"- {a.id} [{a.kind.value}]: {a.text}")
            continue
        flags = ", critical" if c.critical else ""
        lines.append(
            f"- {a.id} [family {c.family.value}{flags}]: {a.text} ({_condition(c.predicate)})"
        )
    candidates = ", ".join(t.value for t in hypothesis.candidate_types) or "none"
    tentative = hypothesis.tentative_type.value if hypothesis.tentative_type else "none"
    lines.append(f"- candidate types: {candidates}; tentative: {tentative}")
    return "\n".join(lines)


def _evidence_text(hypothesis: Hypothesis, evidence: Sequence[Evidence]) -> str:
    requests = {r.id: r for r in hypothesis.evidence_requests}
    lines = []
    for answer in evidence:
        request = requests.get(answer.request)
        shown = request.render() if request is not None else answer.request
        facts = "; ".join(f.cite() for f in answer.facts) or "no facts"
        detail = f" ({answer.detail})" if answer.detail else ""
        lines.append(f"- {answer.request} {shown}: {answer.status}{detail}; {facts}")
    return "\n".join(lines) or "- none"


def revise_messages(
    instruction: str,
    hypothesis: Hypothesis,
    evidence: Sequence[Evidence],
    world: WorldSummary,
) -> list[Message]:
    """The Stage II prompt."""
    user = Template(load_prompt("revise")).substitute(
        instruction=instruction,
        hypothesis=_hypothesis_text(hypothesis),
        evidence=_evidence_text(hypothesis, evidence),
        world=world.text(),
    )
    return [{"role": "system", "content": system_prompt()}, {"role": "user", "content": user}]


def retry_message(problem: str) -> str:
    """The feedback sent with a retry after an unusable reply."""
    return Template(load_prompt("retry")).substitute(error=problem)
