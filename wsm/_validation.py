"""One-line messages for validation errors (shared by scene files and world snapshots)."""

from __future__ import annotations

from pydantic import ValidationError

__all__ = ["first_error", "location_step"]


def location_step(part: object) -> str:
    """One step of a location (``objects.0.attributes.size_cm``), quoted when it is not plain."""
    text = str(part)
    if isinstance(part, int) or (text and text.isprintable() and "." not in text):
        return text
    return repr(text)


def first_error(exc: ValidationError) -> str:
    """``where: what`` for the first error, on one line (``what`` alone when it names where)."""
    first = exc.errors()[0]
    msg = str(first["msg"])
    for prefix in ("Value error, ", "Assertion failed, "):
        msg = msg.removeprefix(prefix)
    where = ".".join(location_step(part) for part in first["loc"])
    text = f"{where}: {msg}" if where else msg
    return " ".join(text.split())
