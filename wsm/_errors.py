"""The exceptions `wsm` raises.

A mismatch is never an exception: it is a returned :class:`~wsm.Verdict`. Exceptions are for
callers' mistakes and for parts that could not do their job, split by whose fault it is::

    WsmError
    ├── InputError            bad instruction, world state or scene file (the caller's input)
    │   └── SceneError        a scene file that is missing, unreadable or invalid
    ├── ConfigurationError    a Verifier, provider or reasoner set up wrongly (the integrator)
    │   └── MissingExtraError an optional package is needed but not installed
    ├── ProviderError         an evidence provider failed (hardware, network, device)
    └── ReasonerError         a reasoner returned something unusable or gave up
"""

from __future__ import annotations

__all__ = [
    "ConfigurationError",
    "InputError",
    "MissingExtraError",
    "ProviderError",
    "ReasonerError",
    "SceneError",
    "WsmError",
]


class WsmError(Exception):
    """Root of every exception raised by `wsm`."""


class InputError(WsmError, ValueError):
    """The instruction, world state or context handed to `wsm` is not usable."""


class SceneError(InputError):
    """A scene file is missing, unreadable or does not match the scene schema."""


class ConfigurationError(WsmError):
    """The verifier, a provider or a reasoner is configured wrongly."""


class MissingExtraError(ConfigurationError, ImportError):
    """An optional dependency is required; the message names the extra to install."""

    def __init__(self, package: str, extra: str) -> None:
        super().__init__(f"{package} is not installed; install it with: pip install 'wsm[{extra}]'")
        self.package = package
        self.extra = extra


class ProviderError(WsmError):
    """An evidence provider could not answer (timeouts, device faults, auth failures)."""


class ReasonerError(WsmError):
    """A reasoner produced unusable output or ran out of attempts."""
