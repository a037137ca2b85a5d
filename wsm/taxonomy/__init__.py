"""The five mismatch types as data: definition, constraint family, evidence channels, repairs.

The table lives in ``types.json`` beside this module; the engine reads it for the family of each
type, the repair pathway (Alg. 3) and the precedence tier used by adjudication.
"""

from __future__ import annotations

import json
from functools import cache
from importlib import resources

from pydantic import BaseModel, ConfigDict

from .._enums import Channel, Family, MismatchType, RepairKind

__all__ = ["Taxonomy", "TypeSpec", "load_taxonomy"]


class TypeSpec(BaseModel):
    """One row of the taxonomy: a mismatch type and how it is checked and repaired."""

    model_config = ConfigDict(frozen=True)

    type: MismatchType
    name: str
    family: Family
    definition: str
    example: str
    evidence: tuple[Channel, ...]
    evidence_needed: str
    repair_pathway: tuple[RepairKind, ...]
    default_repair: RepairKind
    high_severity_repair: RepairKind
    unverified_repair: RepairKind
    """What to do when a critical assumption of this type can be neither confirmed nor refuted."""
    tier: int
    """Precedence tier: lower wins (safety is tier 0, assigned by severity, not by type)."""


class Taxonomy(BaseModel):
    """The full taxonomy table with lookups by type and by family."""

    model_config = ConfigDict(frozen=True)

    version: int
    types: tuple[TypeSpec, ...]

    def of(self, mismatch: MismatchType) -> TypeSpec:
        """The row for a mismatch type."""
        for spec in self.types:
            if spec.type is mismatch:
                return spec
        raise KeyError(mismatch)  # pragma: no cover - the table covers every enum member

    def for_family(self, family: Family) -> TypeSpec:
        """The row whose constraint family is ``family``."""
        for spec in self.types:
            if spec.family is family:
                return spec
        raise KeyError(family)  # pragma: no cover

    def type_of(self, family: Family) -> MismatchType:
        """The mismatch type a violated constraint of ``family`` indicates."""
        return self.for_family(family).type


@cache
def load_taxonomy() -> Taxonomy:
    """Load the bundled taxonomy table (cached; the result is immutable)."""
    text = resources.files(__package__).joinpath("types.json").read_text(encoding="utf-8")
    taxonomy = Taxonomy.model_validate(json.loads(text))
    if {s.type for s in taxonomy.types} != set(MismatchType) or len(taxonomy.types) != 5:
        raise ValueError("taxonomy table must define each of the five mismatch types once")
    return taxonomy
