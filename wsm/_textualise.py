"""Sensor textualisation: non-visual readings as short descriptors a reasoner can read.

Force/torque, weight, temperature, fill level and IoT readings arrive as numbers with implicit
units. A language model reasons better over "cup fill level 4 % (nearly empty)" than over
``cup.fill_level=0.04``, so the world summary carries one descriptor per numeric reading, built
from the templates in ``data/textualise.json``: which attributes a template covers (by name or by
unit suffix), the unit, an optional scale, and qualitative bands. Add a template to cover a new
sensor; the engine does not change.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping
from functools import cache
from importlib import resources
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ._errors import ConfigurationError
from ._model import Fact
from ._validation import first_error

__all__ = ["Band", "ReadingTemplate", "TextualiseTable", "load_textualise_table", "textualise"]


class Band(BaseModel):
    """A qualitative word for values below ``below`` (bands are tried in order)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    below: float
    word: str


class ReadingTemplate(BaseModel):
    """How one kind of reading is put into words."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    name: str
    attributes: tuple[str, ...] = ()
    """Attribute names this template covers exactly."""
    suffixes: tuple[str, ...] = ()
    """Unit suffixes it covers (``_c`` for ``temperature_c``); stripped from the shown name."""
    unit: str = ""
    scale: float = 1.0
    """Multiplier from the stored value to the shown one (a 0–1 fraction shown in %)."""
    text: str
    """Format with ``{label}``, ``{attribute}``, ``{value}`` and ``{unit}``."""
    bands: tuple[Band, ...] = ()

    def suffix_of(self, attribute: str) -> str | None:
        """The longest of this template's suffixes the attribute ends with, if any."""
        found = [s for s in self.suffixes if attribute.endswith(s) and attribute != s]
        return max(found, key=len) if found else None


class TextualiseTable(BaseModel):
    """The templates, tried by exact attribute name first, then by the longest unit suffix."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    version: int = 1
    fresh_s: float = Field(default=5.0, ge=0.0)
    """Readings younger than this are called fresh instead of giving their age."""
    templates: tuple[ReadingTemplate, ...] = ()

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> TextualiseTable:
        """Validate a table; a bad one is a :class:`ConfigurationError` with a one-line reason."""
        try:
            return cls.model_validate(data)
        except ValidationError as exc:
            raise ConfigurationError(f"invalid textualise table: {first_error(exc)}") from None

    def extend(self, templates: Iterable[ReadingTemplate | Mapping[str, Any]]) -> TextualiseTable:
        """A table with more templates; the new ones are tried first."""
        extra = tuple(
            t if isinstance(t, ReadingTemplate) else ReadingTemplate.model_validate(t)
            for t in templates
        )
        return self.model_copy(update={"templates": extra + self.templates})

    def template_for(self, attribute: str) -> tuple[ReadingTemplate, str] | None:
        """The template covering ``attribute`` and the attribute's name as shown."""
        for template in self.templates:
            if attribute in template.attributes:
                return template, attribute
        best: tuple[ReadingTemplate, str] | None = None
        best_len = 0
        for template in self.templates:
            suffix = template.suffix_of(attribute)
            if suffix is not None and len(suffix) > best_len:
                best, best_len = (template, attribute.removesuffix(suffix)), len(suffix)
        return best

    def describe(self, fact: Fact, *, label: str | None = None, now: float | None = None) -> str:
        """One reading in words, or ``""`` when no template covers it or it is not a number."""
        value = fact.value
        if fact.absent or isinstance(value, bool) or not isinstance(value, int | float):
            return ""
        if not math.isfinite(value):
            return ""
        found = self.template_for(fact.attribute)
        if found is None:
            return ""
        template, shown = found
        scaled = float(value) * template.scale
        if not math.isfinite(scaled):  # a finite reading scaled past the float range
            return ""
        text = template.text.format(
            label=label or fact.entity,
            attribute=shown.replace("_", " "),
            value=_number(scaled),
            unit=template.unit,
        ).strip()
        word = next((b.word for b in template.bands if scaled < b.below), None)
        notes = [f"{fact.entity}.{fact.attribute}", f"{fact.channel.value}:{fact.source}"]
        if now is not None and fact.timestamp > 0:
            age = max(0.0, now - fact.timestamp)
            notes.append("fresh" if age < self.fresh_s else f"{_age(age)} old")
        if fact.confidence < 1.0:
            notes.append(f"confidence {fact.confidence:.2f}")
        return f"{text}{f' ({word})' if word else ''} [{'; '.join(notes)}]"


def _number(value: float) -> str:
    if value == int(value) and abs(value) < 1e15:
        return str(int(value))
    return f"{value:.3g}"


def _age(seconds: float) -> str:
    if seconds < 120:
        return f"{seconds:.0f} s"
    if seconds < 7200:
        return f"{seconds / 60:.0f} min"
    if seconds < 172800:
        return f"{seconds / 3600:.0f} h"
    return f"{seconds / 86400:.0f} d"


@cache
def load_textualise_table() -> TextualiseTable:
    """The bundled templates (``wsm/data/textualise.json``), read once."""
    text = resources.files("wsm").joinpath("data/textualise.json").read_text(encoding="utf-8")
    return TextualiseTable.from_dict(json.loads(text))


def textualise(
    facts: Iterable[Fact],
    *,
    labels: Mapping[str, str] | None = None,
    now: float | None = None,
    table: TextualiseTable | None = None,
) -> list[str]:
    """Descriptors for every numeric reading a template covers, in the order given.

    Args:
        facts: the readings (facts of any channel; those no template covers are skipped).
        labels: entity id → name used in the descriptor (default: the id).
        now: the current time, to state each reading's age; ``None`` leaves ages out.
        table: the templates (default: the bundled table).
    """
    use = table or load_textualise_table()
    names = labels or {}
    out = []
    for fact in facts:
        line = use.describe(fact, label=names.get(fact.entity), now=now)
        if line:
            out.append(line)
    return out
