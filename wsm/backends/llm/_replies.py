"""The two replies: their JSON Schemas, validation, and translation into the core's models.

A reply is unusable (and the call is retried with the problem fed back) when it is not JSON,
does not match its schema, or names entities the world summary does not list. A revision's
``supported_by`` items that cite no acquired evidence are not a reason to retry: they are dropped
and the trace says so. Nothing here writes to the world: the model never adds facts to ``W_r``.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

from jsonschema import Draft202012Validator
from jsonschema.exceptions import best_match

from ..._enums import AssumptionKind, Channel, Family, MismatchType, RepairKind, Severity
from ..._model import (
    ActionFrame,
    Assumption,
    Constraint,
    Evidence,
    EvidenceRequest,
    HumanState,
    Hypothesis,
    Revision,
)
from ..._predicates import AttrCompare, AttrIs, Predicate
from ..._world import WorldState
from ._client import UnusableReply

__all__ = [
    "HYPOTHESIS_SCHEMA",
    "REVISION_SCHEMA",
    "ParsedRevision",
    "load_schema",
    "parse_hypothesis",
    "parse_revision",
]

HYPOTHESIS_SCHEMA = "wsm_hypothesis"
REVISION_SCHEMA = "wsm_revision"
_FILES = {HYPOTHESIS_SCHEMA: "hypothesis.json", REVISION_SCHEMA: "revision.json"}
_COMPARISONS = {"eq", "ne", "lt", "le", "gt", "ge"}
PREFIX = "llm."
"""Prefix of the ids of everything the model proposed (assumptions, constraints, requests)."""


@cache
def load_schema(name: str) -> dict[str, Any]:
    """The packaged JSON Schema of a reply (``wsm_hypothesis`` or ``wsm_revision``)."""
    path = resources.files(__package__).joinpath("schemas", _FILES[name])
    schema: dict[str, Any] = json.loads(path.read_text(encoding="utf-8"))
    return schema


@cache
def _validator(name: str) -> Draft202012Validator:
    return Draft202012Validator(load_schema(name))


def _json(content: str, name: str) -> dict[str, Any]:
    text = content.strip()
    if text.startswith("```"):  # some models wrap JSON in a code fence despite the instruction
        text = text.strip("`").removeprefix("json").strip()
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        problem = f"the reply is not valid JSON ({exc.msg} at char {exc.pos})"
        raise UnusableReply(problem, content) from None
    error = best_match(_validator(name).iter_errors(data))
    if error is not None:
        where = "/".join(str(p) for p in error.absolute_path) or "the reply"
        message = " ".join(error.message.split())
        if len(message) > 300:
            message = message[:297] + "..."
        raise UnusableReply(f"{where} does not match the schema: {message}", content)
    assert isinstance(data, dict)  # the schema's top-level type is object
    return data


# --------------------------------------------------------------------------- Stage I


def parse_hypothesis(content: str, world: WorldState, speaker: str) -> Hypothesis:
    """A Stage I reply as a :class:`Hypothesis`; raises :class:`UnusableReply`."""
    data = _json(content, HYPOTHESIS_SCHEMA)
    problems = list(_entity_problems(data, world))
    ids = [a["id"] for a in data["assumptions"]]
    if len(set(ids)) != len(ids):
        problems.append("assumption ids must be unique")
    request_ids = [r["id"] for r in data["evidence_requests"]]
    if len(set(request_ids)) != len(request_ids):
        problems.append("evidence request ids must be unique")
    for i, request in enumerate(data["evidence_requests"]):
        for aid in request["assumptions"]:
            if aid not in ids:
                problems.append(f"evidence_requests/{i}/assumptions names unknown id {aid!r}")
    for i, assumption in enumerate(data["assumptions"]):
        condition = assumption["condition"]
        if condition["compare_to"] is not None and condition["op"] not in _COMPARISONS:
            problems.append(f"assumptions/{i}/condition: op {condition['op']!r} cannot compare")
    if problems:
        raise UnusableReply("; ".join(problems[:5]), content)

    frames = tuple(
        ActionFrame(
            action=f["action"],
            verb=f["verb"] or f["action"],
            text=f["text"],
            speaker=speaker,
            roles={r["role"]: r["entity"] for r in f["roles"]},
            negated=f["negated"],
            description=f["text"],
        )
        for f in data["intent"]
    )
    channels: dict[str, list[Channel]] = {}
    for request in data["evidence_requests"]:
        for aid in request["assumptions"]:
            channels.setdefault(aid, []).append(Channel(request["channel"]))
    assumptions = tuple(
        _assumption(a, frames, tuple(dict.fromkeys(channels.get(a["id"], []))))
        for a in data["assumptions"]
    )
    requests = tuple(
        EvidenceRequest(
            id=PREFIX + r["id"],
            check=r["check"],
            arguments=tuple(r["arguments"]),
            channel=Channel(r["channel"]),
            why=r["why"],
            expected=r["expected"],
            reads=tuple((x["entity"], x["attribute"]) for x in r["reads"]),
            constraints=tuple(PREFIX + a for a in r["assumptions"]),
        )
        for r in data["evidence_requests"]
    )
    tentative = data["tentative_type"]
    return Hypothesis(
        human=HumanState(intent=frames),
        assumptions=assumptions,
        candidate_types=tuple(dict.fromkeys(MismatchType(t) for t in data["candidate_types"])),
        evidence_requests=requests,
        tentative_type=MismatchType(tentative) if tentative else None,
        task_risk=float(data["task_risk"]),
        unmapped=tuple(data["unmapped"]),
    )


def _entity_problems(data: dict[str, Any], world: WorldState) -> list[str]:
    found = []

    def check(entity: str, where: str) -> None:
        if world.entity(entity) is None:
            found.append(f"{where}: {entity!r} is not an entity id in the world summary")

    for i, frame in enumerate(data["intent"]):
        for j, role in enumerate(frame["roles"]):
            check(role["entity"], f"intent/{i}/roles/{j}/entity")
    for i, assumption in enumerate(data["assumptions"]):
        condition = assumption["condition"]
        check(condition["entity"], f"assumptions/{i}/condition/entity")
        if condition["compare_to"] is not None:
            check(condition["compare_to"]["entity"], f"assumptions/{i}/condition/compare_to")
    for i, request in enumerate(data["evidence_requests"]):
        for j, read in enumerate(request["reads"]):
            check(read["entity"], f"evidence_requests/{i}/reads/{j}/entity")
    return found


def _assumption(
    a: dict[str, Any], frames: Sequence[ActionFrame], channels: tuple[Channel, ...]
) -> Assumption:
    condition = a["condition"]
    other = condition["compare_to"]
    predicate: Predicate
    if other is not None:
        predicate = AttrCompare(
            left=(condition["entity"], condition["attribute"]),
            op=condition["op"],
            right=(other["entity"], other["attribute"]),
        )
    else:
        predicate = AttrIs(
            entity=condition["entity"],
            attribute=condition["attribute"],
            op=condition["op"],
            value=condition["value"],
            closed_world=condition["closed_world"],
        )
    frame = a["frame"] if a["frame"] < len(frames) else 0
    return Assumption(
        id=PREFIX + a["id"],
        kind=AssumptionKind(a["kind"]),
        text=a["text"],
        constraint=Constraint(
            id=PREFIX + a["id"],
            family=Family(a["family"]),
            text=a["text"],
            predicate=predicate,
            severity=Severity(a["severity"]),
            critical=a["critical"],
            frame=frame,
            alternatives=tuple(a["alternatives"]),
            prerequisites=tuple(a["prerequisites"]),
            channels=channels,
            rule="llm",
        ),
    )


# --------------------------------------------------------------------------- Stage II


@dataclass(frozen=True)
class ParsedRevision:
    """A Stage II reply, with what was dropped from it and why."""

    revision: Revision
    dropped: tuple[str, ...]


def _citable(evidence: Sequence[Evidence]) -> tuple[set[str], set[str]]:
    """Citations that name acquired or recorded facts, and the ids of answered requests."""
    cites: set[str] = set()
    for answer in evidence:
        for fact in answer.facts:
            cites.add(_norm(fact.cite().split(" (")[0]))
    answered = {a.request for a in evidence if a.status == "answered" and a.facts}
    return cites, answered


def _norm(text: str) -> str:
    return " ".join(text.lower().split())


def _cited(item: str, world: WorldState, cites: set[str], answered: set[str]) -> bool:
    """Whether a ``supported_by`` item names a fact that exists (with the value it states)."""
    head = _norm(item.split(" (")[0])
    if head in cites or item.strip() in answered or PREFIX + item.strip() in answered:
        return True
    key = head.split("=", 1)[0].split(":", 1)[0].strip()
    entity, dot, attribute = key.partition(".")
    if not dot:
        return False
    fact = world.fact(entity, attribute)
    if fact is None:
        return False
    on_record = _norm(fact.cite().split(" (")[0])
    return head in (key, on_record)


def parse_revision(
    content: str, hypothesis: Hypothesis, world: WorldState, evidence: Sequence[Evidence]
) -> ParsedRevision:
    """A Stage II reply as a :class:`Revision`; raises :class:`UnusableReply`."""
    data = _json(content, REVISION_SCHEMA)
    if data["wsm"] and data["primary_type"] is None:
        raise UnusableReply("wsm is true but primary_type is null", content)
    cites, answered = _citable(evidence)
    kept, dropped = [], []
    for item in data["supported_by"]:
        if _cited(item, world, cites, answered):
            kept.append(item)
        else:
            dropped.append(f"supported_by {item!r} cites no acquired evidence")
    texts = {a.id: a.text for a in hypothesis.assumptions}
    by_text = {a.text: a.text for a in hypothesis.assumptions}
    failed = []
    for item in data["failed_assumptions"]:
        text = texts.get(item) or texts.get(PREFIX + item) or by_text.get(item)
        if text is None:
            dropped.append(f"failed assumption {item!r} is not in the hypothesis")
        else:
            failed.append(text)
    primary = MismatchType(data["primary_type"]) if data["primary_type"] else None
    supported = [MismatchType(t) for t in data["supported_types"]]
    if primary is not None and primary not in supported:
        supported.insert(0, primary)
    return ParsedRevision(
        revision=Revision(
            wsm=bool(data["wsm"]),
            primary_type=primary,
            supported_types=tuple(dict.fromkeys(supported)),
            supported_by=tuple(kept),
            failed_assumptions=tuple(dict.fromkeys(failed)),
            explanation=data["brief_explanation"],
            recommended_handling=RepairKind(data["recommended_handling"]),
        ),
        dropped=tuple(dropped),
    )
