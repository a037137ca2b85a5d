"""Configuration of the LLM reasoner: constructor arguments, else environment variables.

Environment variables (read when a config is built, never at import):

* ``WSM_LLM_MODEL`` — the litellm model string (``openai/gpt-4o``, ``ollama_chat/llama3.1``).
* ``WSM_LLM_API_BASE`` — the endpoint (``http://localhost:11434`` for Ollama).
* ``WSM_LLM_API_KEY`` — the key sent to the endpoint (litellm also reads the provider's own).
* ``WSM_LLM_TIMEOUT``, ``WSM_LLM_ATTEMPTS`` — seconds per call, attempts per stage.
* ``WSM_LLM_ON_FAILURE`` — ``offline`` (fall back to the offline reasoner) or ``fail_closed``.
* ``WSM_ALLOW_MODEL_REQUESTS`` — ``all`` (default), ``local`` (loopback endpoints only) or
  ``none``: a switch tests use so that no check can reach a real model by accident.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any, Literal
from urllib.parse import urlparse

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ..._errors import ConfigurationError
from ..._validation import first_error

__all__ = ["AllowRequests", "LLMConfig"]

AllowRequests = Literal["all", "local", "none"]

_ENV = {
    "model": "WSM_LLM_MODEL",
    "api_base": "WSM_LLM_API_BASE",
    "api_key": "WSM_LLM_API_KEY",
    "timeout": "WSM_LLM_TIMEOUT",
    "attempts": "WSM_LLM_ATTEMPTS",
    "on_failure": "WSM_LLM_ON_FAILURE",
    "allow_requests": "WSM_ALLOW_MODEL_REQUESTS",
}
_LOOPBACK = {"127.0.0.1", "localhost", "::1"}


class LLMConfig(BaseModel):
    """How the LLM reasoner reaches its model and what it does when the model fails."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    model: str = Field(min_length=1)
    """The litellm model string, provider first: ``openai/gpt-4o``, ``ollama_chat/llama3.1``."""
    api_base: str | None = None
    api_key: str | None = Field(default=None, repr=False)
    timeout: float = Field(default=60.0, gt=0.0)
    """Seconds one model call may take."""
    attempts: int = Field(default=3, ge=1, le=10)
    """Calls per stage before giving up (transport errors and unusable replies alike)."""
    backoff: float = Field(default=0.5, ge=0.0)
    """First wait between attempts, in seconds; it doubles each time."""
    backoff_max: float = Field(default=8.0, ge=0.0)
    jitter: float = Field(default=0.5, ge=0.0)
    """Random extra wait, up to this many seconds, so clients do not retry in lockstep."""
    on_failure: Literal["offline", "fail_closed"] = "offline"
    """When attempts run out: reason offline instead, or fail closed (the check asks)."""
    offline_constraints: bool = True
    """Also run the offline reasoner's constraints beside the model's, so a hazard the model
    misses is still checked."""
    response_format: Literal["json_schema", "json_object", "none"] = "json_schema"
    """Pass the reply's JSON Schema to the provider (``json_object`` or ``none`` for providers
    that reject schemas; replies are validated either way)."""
    temperature: float = Field(default=0.0, ge=0.0, le=2.0)
    max_tokens: int | None = Field(default=2000, gt=0)
    allow_requests: AllowRequests = "all"

    @classmethod
    def from_env(cls, env: Mapping[str, str] | None = None, /, **overrides: Any) -> LLMConfig:
        """A config from ``overrides`` (``None`` values ignored), then the environment."""
        source = os.environ if env is None else env
        values: dict[str, Any] = {
            key: source[name] for key, name in _ENV.items() if source.get(name, "").strip()
        }
        values.update({k: v for k, v in overrides.items() if v is not None})
        if "model" not in values:
            raise ConfigurationError(
                "the llm reasoner needs a model: pass one (llm:openai/gpt-4o, --llm MODEL) "
                "or set WSM_LLM_MODEL"
            )
        try:
            return cls.model_validate(values)
        except ValidationError as exc:
            raise ConfigurationError(f"invalid llm configuration: {first_error(exc)}") from None

    def check_allowed(self) -> None:
        """Raise :class:`ConfigurationError` if ``allow_requests`` forbids this endpoint."""
        if self.allow_requests == "all":
            return
        if self.allow_requests == "local" and self.api_base:
            host = urlparse(self.api_base).hostname or ""
            if host in _LOOPBACK:
                return
        where = self.api_base or "the provider's default endpoint"
        raise ConfigurationError(
            f"model requests to {where} are disabled (WSM_ALLOW_MODEL_REQUESTS / "
            f"allow_requests={self.allow_requests!r})"
        )
