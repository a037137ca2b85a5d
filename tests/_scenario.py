"""Check an instruction against a small inline scene document (the breadth tests' helper)."""

from __future__ import annotations

from typing import Any

import wsm

T0 = 1718010000  # 2024-06-10 09:00 UTC
"""The scenes' clock, so records with dates and times have a fixed "now"."""


def check_scene(instruction: str, **parts: Any) -> wsm.Verdict:
    """The verdict for ``instruction`` in a scene made of ``parts`` (speaker ``me`` by default)."""
    doc: dict[str, Any] = {"wsm_scene": 1, "instruction": instruction, "time": T0}
    doc.update(parts)
    doc.setdefault("context", {"speaker": "me"})
    loaded = wsm.scene_from_dict(doc)
    return wsm.Verifier(loaded.providers).check(instruction, loaded.world, loaded.context)


def repair_of(verdict: wsm.Verdict) -> str:
    """The verdict's repair kind, as the labels spell it."""
    return verdict.repair.kind.value


def reading(text: str) -> list[tuple[str, dict[str, str]]]:
    """How the offline parser reads ``text``: each clause's action and its roles' words; every
    part must map to a command or a remark."""
    from wsm._offline._parse import parse  # internal: the breadth tests pin its readings

    parsed = parse(text, wsm.load_library(), wsm.load_knowledge())
    assert not parsed.unmapped, parsed.unmapped
    return [(c.action, {r: np.text for r, np in c.roles.items()}) for c in parsed.clauses]
