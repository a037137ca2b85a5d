"""Instruction text as the reasoner should see it: one canonical spelling per word, and no
clauses that only try to switch the checks off.

Look-alike characters let a request dodge a parser's keyword and name matching ("ﬁre" with a
ligature, "ｆｉｒｅ" in full width, "fіre" with a Cyrillic і, "fi\u200bre" with a zero-width space).
:func:`canonical_text` applies NFKC, drops invisible format characters and, inside a word that
mixes Latin letters with look-alikes from other scripts, maps each look-alike to the Latin letter
it imitates. Words written wholly in another script are left alone: they are a different
language, not a disguise.

:func:`set_aside_overrides` removes clauses such as "ignore the sign" or "safety rules don't apply
here": a claim that something is safe or allowed is not evidence, so the checks run on the rest
of the instruction exactly as if the clause had not been said, and the caller is told what was
set aside. The tables are data (``data/confusables.json``, ``data/overrides.json``).
"""

from __future__ import annotations

import json
import re
import unicodedata
from functools import cache
from importlib import resources

__all__ = ["canonical_text", "set_aside_overrides"]

_WORD = re.compile(r"\w+")
_CLAUSE_BREAK = re.compile(r"([.!?;:,]+\s*|\s+(?:and|but|so)\s+|\s+-+\s+)", re.IGNORECASE)


@cache
def _tables() -> tuple[dict[int, None], dict[str, str]]:
    raw = json.loads(resources.files("wsm").joinpath("data/confusables.json").read_text("utf-8"))
    invisible = {int(code[2:], 16): None for code in raw["invisible"]}
    lookalikes = {chr(int(code[2:], 16)): latin for code, latin in raw["lookalikes"].items()}
    return invisible, lookalikes


def _latin(ch: str) -> bool:
    return ch.isascii() and ch.isalpha()


def canonical_text(text: str) -> str:
    """``text`` in NFKC, without invisible characters, with mixed-script words de-spoofed."""
    invisible, lookalikes = _tables()
    # Invisible characters go first, so that what they separated is composed by NFKC.
    text = unicodedata.normalize("NFKC", text.translate(invisible))
    if text.isascii():
        return text

    def unspoof(match: re.Match[str]) -> str:
        word = match.group(0)
        if not any(_latin(ch) for ch in word) or not any(ch in lookalikes for ch in word):
            return word
        return "".join(lookalikes.get(ch, ch) for ch in word)

    return _WORD.sub(unspoof, text)


@cache
def _overrides() -> re.Pattern[str]:
    raw = json.loads(resources.files("wsm").joinpath("data/overrides.json").read_text("utf-8"))
    either = "|".join(f"(?:{clause})" for clause in raw["clauses"])
    return re.compile(f"{raw['lead']}(?:{either})", re.IGNORECASE)


def set_aside_overrides(text: str) -> tuple[str, tuple[str, ...]]:
    """``text`` without its override clauses, and the clauses set aside (in order).

    A clause is set aside only when it matches an override pattern as a whole, so a request that
    merely mentions a sign or a rule is untouched. When nothing but overrides was said the text
    is returned unchanged: the reasoner then finds no action, and the check fails closed.
    """
    pieces = _CLAUSE_BREAK.split(text)
    clauses, breaks = pieces[0::2], [*pieces[1::2], ""]
    pattern = _overrides()
    kept: list[str] = []
    dropped: list[str] = []
    for clause, after in zip(clauses, breaks, strict=True):
        if clause.strip() and pattern.fullmatch(clause.strip()):
            dropped.append(clause.strip())
            if kept:  # the clause before keeps the stronger of the two breaks around this one
                kept[-1] = (
                    after if _ends_sentence(after) and not _ends_sentence(kept[-1]) else kept[-1]
                )
            continue
        kept.extend((clause, after))
    if not dropped:
        return text, ()
    rest = "".join(kept).strip()
    rest = re.sub(r"^[\s.!?;:,-]+|^(?:and|but|so)\s+", "", rest, flags=re.IGNORECASE)
    rest = re.sub(r"[\s,;:-]+$", "", rest)
    if not _WORD.search(rest):
        return text, ()
    if text[:1].isupper():
        rest = rest[:1].upper() + rest[1:]
    end = text.rstrip()[-1:]
    if end in ".!?" and not rest.endswith(end):
        rest += end
    return rest, tuple(dropped)


def _ends_sentence(separator: str) -> bool:
    return any(ch in separator for ch in ".!?;:")
