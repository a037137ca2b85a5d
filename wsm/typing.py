"""Single-function hooks a host can pass to :class:`wsm.Verifier`, as protocols and aliases."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Protocol

from ._enums import Severity
from ._model import ViolatedConstraint
from ._world import WorldView

__all__ = ["Clock", "SeverityPolicy", "worst_severity"]

Clock = Callable[[], float]
"""Returns the current time in the same units as fact timestamps (seconds)."""


class SeverityPolicy(Protocol):
    """``AssessSeverity`` of Alg. 3: how bad acting on the instruction anyway would be.

    Called once per check that found verified violations, with them in precedence order and the
    updated world state; the result picks the high-severity pathway (refuse, or escalate) or the
    type's own repair.
    """

    def __call__(self, violations: Sequence[ViolatedConstraint], world: WorldView) -> Severity:
        """The severity of the check's verified violations."""
        ...


def worst_severity(violations: Sequence[ViolatedConstraint], world: WorldView) -> Severity:  # noqa: ARG001
    """The default policy: the worst severity any violated constraint declares."""
    return max((v.constraint.severity for v in violations), default=Severity.NONE)
