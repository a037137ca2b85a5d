"""Freshness for digital facts: every fact carries its timestamp, every source a maximum age.

A fact a provider cannot vouch for now (too old, device unavailable, source unreachable, entity
unknown) is answered with an *unverifiable* marker: ``absent`` and ``stale``, so the core treats
the attribute as unknown even for closed-world conditions ("nothing on record" would otherwise
count as "no consent", "no sign"). An unknown safety or norm condition blocks the action; the
verdict asks for a probe or a clarification instead.
"""

from __future__ import annotations

import math
from datetime import datetime

from .._enums import Channel
from .._model import Evidence, Fact

__all__ = ["aged", "answer", "parse_time", "reason_of", "unverifiable"]


def unverifiable(
    entity: str,
    attribute: str,
    *,
    channel: Channel,
    source: str,
    reason: str,
    timestamp: float,
) -> Fact:
    """A marker saying ``entity.attribute`` cannot be verified now, and why."""
    return Fact(
        entity=entity,
        attribute=attribute,
        value=None,
        channel=channel,
        source=f"{source} ({reason})",
        timestamp=timestamp,
        absent=True,
        stale=True,
    )


def reason_of(fact: Fact) -> str:
    """Why an unverifiable marker is unverifiable (the reason :func:`unverifiable` recorded)."""
    _, _, reason = fact.source.partition(" (")
    return reason[:-1] if reason.endswith(")") else reason


def aged(fact: Fact, *, now: float, max_age: float | None) -> Fact:
    """``fact`` itself while it is at most ``max_age`` seconds old, else an unverifiable marker.

    A fact stamped in the future by more than the limit is treated the same way: a clock that
    disagrees that much cannot vouch for "now" either.
    """
    if max_age is None or abs(now - fact.timestamp) <= max_age:
        return fact
    return unverifiable(
        fact.entity,
        fact.attribute,
        channel=fact.channel,
        source=fact.source,
        reason=f"stale: {now - fact.timestamp:.0f} s old, limit {max_age:g} s",
        timestamp=now,
    )


def answer(request: str, facts: list[Fact], problems: list[str], provider: str) -> Evidence:
    """A provider's answer: its facts, and what it could not verify said once each."""
    return Evidence(
        request=request,
        facts=tuple(facts),
        provider=provider,
        detail="unverifiable: " + "; ".join(dict.fromkeys(problems)) if problems else "",
    )


def parse_time(value: object) -> float | None:
    """Seconds since the epoch from an ISO 8601 string or an epoch number (seconds or
    milliseconds); ``None`` when it is neither."""
    if isinstance(value, bool):
        return None
    if isinstance(value, int | float):
        number = float(value)
        if not math.isfinite(number) or number < 0:
            return None
        return number / 1000.0 if number > 1e11 else number  # Zigbee2MQTT's "epoch" is in ms
    if isinstance(value, str) and value.strip():
        text = value.strip().replace("Z", "+00:00")
        try:
            parsed = datetime.fromisoformat(text)
        except ValueError:
            return None
        if parsed.tzinfo is None:
            return None  # a local time without a zone cannot be placed on the epoch
        return parsed.timestamp()
    return None
