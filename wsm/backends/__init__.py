"""Resolve reasoners and providers from string shorthands.

``"offline"`` is the embedded rules reasoner; ``"llm:MODEL"`` the LLM reasoner over litellm
(:mod:`wsm.backends.llm`, extra ``wsm[llm]``). Third-party packages register names through the
``wsm.providers`` and ``wsm.reasoners`` entry-point groups; a verifier may also be given its own
``registry`` mapping. Nothing here is process-global: lookups read installed metadata, and a
registry is passed per verifier. Optional backends are imported only when named.
"""

from __future__ import annotations

import difflib
from collections.abc import Callable, Mapping
from importlib.metadata import entry_points
from typing import TYPE_CHECKING, Any

from .._errors import ConfigurationError
from .._evidence import EvidenceProvider
from .._knowledge import Knowledge
from .._reasoner import Reasoner

if TYPE_CHECKING:
    from .casbin_policy import CasbinPolicy
    from .homeassistant import HomeAssistantEntity, HomeAssistantIoT
    from .mqtt import MqttDevice, MqttIoT, MqttTls

__all__ = [
    "CasbinPolicy",
    "HomeAssistantEntity",
    "HomeAssistantIoT",
    "MqttDevice",
    "MqttIoT",
    "MqttTls",
    "known_reasoners",
    "resolve_provider",
    "resolve_reasoner",
]

# Integration providers, imported on first use; their extras (paho-mqtt, casbin) load only in
# setup(), so ``import wsm`` and ``import wsm.backends`` never need them.
_PROVIDERS = {
    "CasbinPolicy": "casbin_policy",
    "HomeAssistantEntity": "homeassistant",
    "HomeAssistantIoT": "homeassistant",
    "MqttDevice": "mqtt",
    "MqttIoT": "mqtt",
    "MqttTls": "mqtt",
}


def __getattr__(name: str) -> Any:
    module = _PROVIDERS.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from importlib import import_module

    return getattr(import_module(f"{__name__}.{module}"), name)


def _offline(**kwargs: Any) -> Reasoner:
    from .._offline._reasoner import OfflineReasoner

    return OfflineReasoner(knowledge=kwargs.get("knowledge"))


def _llm(**kwargs: Any) -> Reasoner:
    # The backend module imports litellm only on the first model call.
    from .llm import LLMReasoner

    return LLMReasoner(**kwargs)


_BUILTIN_REASONERS: dict[str, Callable[..., Reasoner]] = {
    "offline": _offline,
    "rules": _offline,
    "llm": _llm,
}


def _entry_points(group: str) -> dict[str, Any]:
    return {ep.name: ep for ep in entry_points(group=group)}


def known_reasoners(registry: Mapping[str, Any] | None = None) -> list[str]:
    """Every reasoner name that :func:`resolve_reasoner` accepts."""
    names = set(_BUILTIN_REASONERS) | set(_entry_points("wsm.reasoners")) | set(registry or {})
    return sorted(names)


def _unknown(kind: str, name: str, choices: list[str]) -> ConfigurationError:
    close = difflib.get_close_matches(name, choices, n=1)
    hint = f"; did you mean {close[0]!r}?" if close else ""
    listed = ", ".join(repr(c) for c in choices) or "none"
    return ConfigurationError(f"unknown {kind} {name!r}{hint} (known: {listed})")


def resolve_reasoner(
    name: str,
    registry: Mapping[str, Any] | None = None,
    *,
    knowledge: Knowledge | None = None,
    **options: Any,
) -> Reasoner:
    """Build the reasoner a name refers to: ``"offline"``, or ``"NAME:ARG"`` for registered ones.

    ``options`` (for example ``api_base``) are passed on to built-in factories; ``None`` values
    are left out.
    """
    base, _, arg = name.partition(":")
    factory = (registry or {}).get(base) or _BUILTIN_REASONERS.get(base)
    if factory is None:
        ep = _entry_points("wsm.reasoners").get(base)
        if ep is None:
            raise _unknown("reasoner", base, known_reasoners(registry))
        factory = ep.load()
    kwargs: dict[str, Any] = {"knowledge": knowledge}
    kwargs.update({k: v for k, v in options.items() if v is not None})
    if arg:
        kwargs["model"] = arg
    reasoner = (
        factory(**kwargs) if base in _BUILTIN_REASONERS else factory(arg) if arg else factory()
    )
    if not isinstance(reasoner, Reasoner):
        raise ConfigurationError(f"reasoner {name!r} did not produce a wsm.Reasoner")
    return reasoner


def resolve_provider(name: str, registry: Mapping[str, Any] | None = None) -> EvidenceProvider:
    """Build the provider a registered name refers to."""
    factory = (registry or {}).get(name)
    if factory is None:
        ep = _entry_points("wsm.providers").get(name)
        if ep is None:
            choices = sorted(set(_entry_points("wsm.providers")) | set(registry or {}))
            raise _unknown("provider", name, choices)
        factory = ep.load()
    provider = factory() if callable(factory) else factory
    if not isinstance(provider, EvidenceProvider):
        raise ConfigurationError(f"provider {name!r} did not produce a wsm.EvidenceProvider")
    return provider
