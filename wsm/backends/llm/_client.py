"""One model call through litellm: lazily imported, retried with tenacity, validated, cached.

litellm is imported on the first call, never when this module is imported, and before that
import its offline switches are set (unless the user set them), so it does not fetch a cost map
from the network. Every attempt is recorded in a :class:`ModelCall` for the verdict trace.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from types import ModuleType
from typing import Any, Generic, TypeVar

from tenacity import (
    AsyncRetrying,
    Retrying,
    retry_if_exception,
    stop_after_attempt,
    wait_exponential,
    wait_random,
)

from ..._errors import ConfigurationError, MissingExtraError, ReasonerError
from ._cache import ReplyCache, cache_key
from ._config import LLMConfig

__all__ = ["ModelCall", "ModelCallError", "UnusableReply", "acomplete", "complete"]

T = TypeVar("T")
T_co = TypeVar("T_co", covariant=True)
Message = dict[str, Any]

_RETRY_STATUS = {408, 409, 429}


class UnusableReply(Exception):  # noqa: N818 - a finding about the reply, raised and caught here
    """The model answered, but the reply is not valid JSON or does not fit the schema."""

    def __init__(self, problem: str, content: str) -> None:
        super().__init__(problem)
        self.problem = problem
        self.content = content


class ModelCallError(ReasonerError):
    """A model call failed for good: attempts ran out, or the error is not worth retrying."""

    def __init__(self, message: str, call: ModelCall) -> None:
        super().__init__(message)
        self.call = call


@dataclass
class ModelCall:
    """What one stage's model call cost: attempts, tokens, latency, cache use, failures."""

    stage: str
    model: str
    attempts: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    latency_ms: float = 0.0
    cached: bool = False
    failures: list[str] = field(default_factory=list)
    """One line per failed attempt, in order."""

    def describe(self) -> str:
        """The call in one line, for the trace."""
        if self.cached:
            return f"{self.stage}: {self.model}: cache hit, no model call"
        if not self.attempts:
            why = self.failures[0] if self.failures else "no attempt made"
            return f"{self.stage}: {self.model}: not attempted ({why})"
        text = (
            f"{self.stage}: {self.model}: {self.attempts} attempt"
            f"{'s' if self.attempts != 1 else ''}, {self.prompt_tokens} prompt + "
            f"{self.completion_tokens} completion tokens, {self.latency_ms:.0f} ms"
        )
        if self.failures:
            text += "; " + "; ".join(
                f"attempt {i} failed: {f}" for i, f in enumerate(self.failures, 1)
            )
        return text


def _litellm() -> ModuleType:
    os.environ.setdefault("LITELLM_OFFLINE_MODE", "true")
    os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
    try:
        import litellm
    except ImportError as exc:
        raise MissingExtraError("litellm", "llm") from exc
    # litellm prints a help banner on every error; the trace records failures instead.
    litellm.suppress_debug_info = True
    return litellm


def _transient(exc: BaseException) -> bool:
    """Worth another attempt: unusable replies, timeouts, lost connections, 429, 5xx."""
    if isinstance(exc, UnusableReply | TimeoutError | ConnectionError):
        return True
    status = getattr(exc, "status_code", None)
    return isinstance(status, int) and (status in _RETRY_STATUS or status >= 500)


def _request_options(config: LLMConfig, schema_name: str, schema: dict[str, Any]) -> dict[str, Any]:
    options: dict[str, Any] = {
        "model": config.model,
        "timeout": config.timeout,
        "temperature": config.temperature,
        "max_retries": 0,  # the openai client's own retries would hide attempts from the trace
        "num_retries": 0,
        "drop_params": True,
    }
    if config.api_base:
        options["api_base"] = config.api_base
    if config.api_key:
        options["api_key"] = config.api_key
    if config.max_tokens is not None:
        options["max_tokens"] = config.max_tokens
    if config.response_format == "json_schema":
        body = {k: v for k, v in schema.items() if k not in ("$schema", "title")}
        options["response_format"] = {
            "type": "json_schema",
            "json_schema": {"name": schema_name, "schema": body, "strict": True},
        }
    elif config.response_format == "json_object":
        options["response_format"] = {"type": "json_object"}
    return options


def _short(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    if len(text) > 200:
        text = text[:197] + "..."
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _content(response: Any, call: ModelCall) -> str:
    usage = getattr(response, "usage", None)
    if usage is not None:
        call.prompt_tokens += int(getattr(usage, "prompt_tokens", 0) or 0)
        call.completion_tokens += int(getattr(usage, "completion_tokens", 0) or 0)
    try:
        content = response.choices[0].message.content
    except (AttributeError, IndexError, TypeError):
        raise UnusableReply("the reply has no message", "") from None
    if not isinstance(content, str) or not content.strip():
        raise UnusableReply("the reply is empty", "")
    return content


class _Attempts:
    """State shared by the sync and async loops: messages (with feedback), the record."""

    def __init__(
        self,
        config: LLMConfig,
        stage: str,
        messages: Sequence[Message],
        retry_prompt: Callable[[str], str],
    ) -> None:
        self.config = config
        self.messages = list(messages)
        self.original = list(messages)
        self.retry_prompt = retry_prompt
        self.call = ModelCall(stage=stage, model=config.model)
        self.started = time.perf_counter()

    def retrying_kwargs(self) -> dict[str, Any]:
        c = self.config
        return {
            "stop": stop_after_attempt(c.attempts),
            # exponential backoff plus random jitter, spelled the same in every tenacity >= 8.2
            "wait": wait_exponential(multiplier=c.backoff, max=c.backoff_max)
            + wait_random(0, c.jitter),
            "retry": retry_if_exception(_transient),
            "reraise": True,
        }

    def failed(self, exc: BaseException) -> None:
        self.call.failures.append(_short(exc))
        if isinstance(exc, UnusableReply):
            # Show the model what it sent and why it was refused; only the latest round is
            # kept, so the prompt does not grow with every attempt.
            self.messages = [
                *self.original,
                {"role": "assistant", "content": exc.content or "(empty)"},
                {"role": "user", "content": self.retry_prompt(exc.problem)},
            ]

    def gave_up(self, exc: BaseException) -> ModelCallError:
        self.call.latency_ms = (time.perf_counter() - self.started) * 1e3
        why = "attempts ran out" if _transient(exc) else "not retried"
        return ModelCallError(
            f"{self.call.stage} failed after {self.call.attempts} attempt"
            f"{'s' if self.call.attempts != 1 else ''} ({why}): {_short(exc)}",
            self.call,
        )

    def done(self) -> None:
        self.call.latency_ms = (time.perf_counter() - self.started) * 1e3


@dataclass(frozen=True, slots=True)
class Exchange(Generic[T_co]):
    """One stage's request to the model: what to send, the JSON Schema the reply must follow, how
    to read it, and what to say back when a reply is refused."""

    stage: str
    messages: Sequence[Message]
    schema_name: str
    schema: dict[str, Any]
    parse: Callable[[str], T_co]
    retry_prompt: Callable[[str], str]


def complete(
    config: LLMConfig,
    exchange: Exchange[T],
    cache: ReplyCache | None = None,
) -> tuple[T, ModelCall]:
    """Call the model until ``parse`` accepts a reply; raises :class:`ModelCallError`."""
    state, key, hit = _begin(config, exchange, cache)
    if hit is not None:
        return hit, state.call
    litellm, options = _connect(config, exchange, state)
    try:
        for attempt in Retrying(**state.retrying_kwargs()):
            with attempt:
                state.call.attempts += 1
                try:
                    response = litellm.completion(messages=state.messages, **options)
                    content = _content(response, state.call)
                    value = exchange.parse(content)
                except Exception as exc:
                    state.failed(exc)
                    raise
    except Exception as exc:
        raise state.gave_up(exc) from exc
    _finish(state, cache, key, content)
    return value, state.call


async def acomplete(
    config: LLMConfig,
    exchange: Exchange[T],
    cache: ReplyCache | None = None,
) -> tuple[T, ModelCall]:
    """:func:`complete` over ``litellm.acompletion`` (waits with ``asyncio.sleep``)."""
    state, key, hit = _begin(config, exchange, cache)
    if hit is not None:
        return hit, state.call
    litellm, options = _connect(config, exchange, state)
    try:
        async for attempt in AsyncRetrying(**state.retrying_kwargs()):
            with attempt:
                state.call.attempts += 1
                try:
                    response = await litellm.acompletion(messages=state.messages, **options)
                    content = _content(response, state.call)
                    value = exchange.parse(content)
                except Exception as exc:
                    state.failed(exc)
                    raise
    except Exception as exc:
        raise state.gave_up(exc) from exc
    _finish(state, cache, key, content)
    return value, state.call


def _begin(
    config: LLMConfig, exchange: Exchange[T], cache: ReplyCache | None
) -> tuple[_Attempts, str, T | None]:
    """The record of this call, its cache key, and a cached reply ``parse`` accepts, if any."""
    state = _Attempts(config, exchange.stage, exchange.messages, exchange.retry_prompt)
    key = cache_key(config.model, exchange.messages, exchange.schema_name)
    return state, key, _from_cache(cache, key, exchange.parse, state)


def _connect(
    config: LLMConfig, exchange: Exchange[T], state: _Attempts
) -> tuple[ModuleType, dict[str, Any]]:
    """litellm and the request options, once the config allows a call at all."""
    _allowed(config, state)
    litellm = _litellm()
    options = _request_options(config, exchange.schema_name, exchange.schema)
    state.started = time.perf_counter()  # latency is the model's, not the first import's
    return litellm, options


def _finish(state: _Attempts, cache: ReplyCache | None, key: str, content: str) -> None:
    state.done()
    if cache is not None:
        cache.put(key, content)


def _from_cache(
    cache: ReplyCache | None, key: str, parse: Callable[[str], T], state: _Attempts
) -> T | None:
    if cache is None:
        return None
    stored = cache.get(key)
    if stored is None:
        return None
    try:
        value = parse(stored)
    except UnusableReply:  # the world changed under an old reply: ask the model again
        return None
    state.call.cached = True
    return value


def _allowed(config: LLMConfig, state: _Attempts) -> None:
    try:
        config.check_allowed()
    except ConfigurationError as exc:
        state.call.failures.append(str(exc))
        raise ModelCallError(f"{state.call.stage} not attempted: {exc}", state.call) from None
