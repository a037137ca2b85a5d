"""IoT evidence from Home Assistant's REST API (``/api/states``, ``/api/states/<entity_id>``).

:class:`HomeAssistantIoT` maps Home Assistant entities to world-state entities: an entity's state
and its scalar attributes become facts (by ``data/iot_payloads.json``), stamped with its
``last_updated`` time. The long-lived access token is read from an environment variable at each
request; it is never logged, shown in a repr, or put in an error message.

Failures are findings: a rejected token (401/403), an unreachable server, a timeout or a
malformed answer fails the request (the verdict trace says which); an entity that is not found
(404), ``unavailable`` or ``unknown``, has no ``last_updated``, or is older than ``max_age`` is
answered as unverifiable. Either way the facts stay unknown and a safety or norm assumption that
needs them blocks the action. Uses only the standard library.
"""

from __future__ import annotations

import json
import os
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from .._enums import Channel
from .._errors import ConfigurationError, ProviderError
from .._evidence import IoTProvider
from .._model import Evidence, EvidenceRequest, Fact
from ..typing import Clock
from ._devices import ha_readings
from ._freshness import aged, answer, parse_time, reason_of, unverifiable

__all__ = ["HomeAssistantEntity", "HomeAssistantIoT"]


@dataclass(frozen=True)
class HomeAssistantEntity:
    """A Home Assistant entity (``light.ceiling``) and, optionally, the attribute its state sets."""

    entity_id: str
    attribute: str | None = None

    @property
    def domain(self) -> str:
        """``light`` for ``light.ceiling``."""
        return self.entity_id.partition(".")[0]


class _NoRedirect(urllib.request.HTTPRedirectHandler):
    """The token must not follow a redirect to another host: a redirect is an error."""

    def redirect_request(self, *args: Any, **kwargs: Any) -> None:
        return None


class HomeAssistantIoT(IoTProvider):
    """Answers IoT requests about mapped entities from Home Assistant's REST API.

    Args:
        base_url: e.g. ``http://homeassistant.local:8123``.
        entities: world-state entity id → Home Assistant entity id (or
            :class:`HomeAssistantEntity`), e.g. ``{"ceiling_light": "light.ceiling"}``.
        token_env: the environment variable holding the long-lived access token.
        timeout: seconds one HTTP request may take.
        max_age: seconds since ``last_updated`` after which a state is unverifiable.
        clock: the time source (default :func:`time.time`).
    """

    def __init__(
        self,
        base_url: str,
        entities: Mapping[str, str | HomeAssistantEntity],
        *,
        token_env: str = "HA_TOKEN",
        timeout: float = 2.0,
        max_age: float | None = None,
        clock: Clock | None = None,
        name: str = "home assistant",
    ) -> None:
        parsed = urllib.parse.urlsplit(base_url)
        if parsed.scheme not in ("http", "https") or not parsed.netloc:
            raise ConfigurationError(f"base_url must be an http(s) URL, not {base_url!r}")
        if not entities:
            raise ConfigurationError("HomeAssistantIoT needs at least one entity")
        self._entities: dict[str, HomeAssistantEntity] = {}
        for entity, target in entities.items():
            spec = HomeAssistantEntity(target) if isinstance(target, str) else target
            if "." not in spec.entity_id:
                raise ConfigurationError(
                    f"{spec.entity_id!r} is not a Home Assistant entity id (domain.object_id)"
                )
            self._entities[entity] = spec
        if not timeout > 0:
            raise ConfigurationError(f"timeout must be positive seconds, not {timeout!r}")
        if max_age is not None and not max_age > 0:
            raise ConfigurationError(f"max_age must be positive seconds, not {max_age!r}")
        self.base_url = base_url.rstrip("/")
        self.token_env = token_env
        self.timeout = timeout
        self.max_age = max_age
        self._clock: Clock = clock or time.time
        self._name = name
        self._opener = urllib.request.build_opener(_NoRedirect)

    @property
    def name(self) -> str:
        return self._name

    def __repr__(self) -> str:
        return f"HomeAssistantIoT({self.base_url!r}, token from ${self.token_env})"

    def setup(self) -> None:
        """Check that the token variable is set (the token itself is read at each request)."""
        if not os.environ.get(self.token_env):
            raise ConfigurationError(
                f"environment variable {self.token_env} (the Home Assistant token) is not set"
            )

    def accepts(self, request: EvidenceRequest) -> bool:
        """IoT requests that are about one of the mapped entities."""
        if request.channel is not Channel.IOT:
            return False
        named = {e for e, _ in request.reads} | set(request.arguments)
        return any(e in self._entities for e in named)

    # ------------------------------------------------------------------ HTTP

    def _get(self, path: str) -> Any:
        token = os.environ.get(self.token_env)
        if not token:
            raise ProviderError(f"no Home Assistant token: {self.token_env} is not set")
        url = f"{self.base_url}{path}"
        request = urllib.request.Request(
            url, headers={"Authorization": f"Bearer {token}", "Accept": "application/json"}
        )
        try:
            with self._opener.open(request, timeout=self.timeout) as response:
                body = response.read()
        except urllib.error.HTTPError as exc:
            raise self._http_error(exc.code, path) from None
        except TimeoutError:
            raise TimeoutError(
                f"Home Assistant at {self.base_url} did not answer {path} within {self.timeout:g} s"
            ) from None
        except urllib.error.URLError as exc:
            if isinstance(exc.reason, TimeoutError):
                raise TimeoutError(
                    f"Home Assistant at {self.base_url} did not answer {path} "
                    f"within {self.timeout:g} s"
                ) from None
            raise ProviderError(
                f"cannot reach Home Assistant at {self.base_url}: {exc.reason}"
            ) from None
        except OSError as exc:
            raise ProviderError(f"cannot reach Home Assistant at {self.base_url}: {exc}") from None
        try:
            return json.loads(body)
        except ValueError:
            raise ProviderError(
                f"malformed answer from Home Assistant {path}: not JSON ({body[:40]!r})"
            ) from None

    def _http_error(self, code: int, path: str) -> Exception:
        """A clear provider error; ``LookupError`` for a 404, which callers turn into a finding."""
        if code in (401, 403):
            return ProviderError(
                f"Home Assistant at {self.base_url} rejected the access token (HTTP {code}); "
                f"check {self.token_env}"
            )
        if code == 404:
            return LookupError(path)
        return ProviderError(f"Home Assistant answered {path} with HTTP {code}")

    def _states(self, ids: list[str]) -> dict[str, Any]:
        """entity_id → state object for ``ids`` (absent when Home Assistant does not know it)."""
        if len(ids) == 1:
            path = f"/api/states/{urllib.parse.quote(ids[0])}"
            try:
                found = self._get(path)
            except LookupError:
                return {}
            return {ids[0]: _checked(found, path)}
        try:
            listed = self._get("/api/states")
        except LookupError:
            raise ProviderError(
                f"Home Assistant at {self.base_url} has no /api/states (HTTP 404); check base_url"
            ) from None
        if not isinstance(listed, list):
            raise ProviderError("malformed answer from Home Assistant /api/states: not a list")
        by_id: dict[str, dict[str, Any]] = {}
        for item in listed:
            state = _checked(item, "/api/states")
            by_id[str(state["entity_id"])] = state
        return {i: by_id[i] for i in ids if i in by_id}

    # ------------------------------------------------------------------ answering

    def provide(self, request: EvidenceRequest) -> Evidence:
        """Facts for the request's reads on mapped entities, fetched now."""
        wanted = [(e, a) for e, a in request.reads if e in self._entities]
        if not request.reads:
            wanted = [(e, "*") for e in request.arguments if e in self._entities]
        wanted = list(dict.fromkeys(wanted))
        ids = list(dict.fromkeys(self._entities[e].entity_id for e, _ in wanted))
        if not ids:
            return Evidence(request=request.id, status="unavailable", provider=self.name)
        states = self._states(ids)
        now = self._clock()
        facts: list[Fact] = []
        problems: list[str] = []
        for entity, attribute in wanted:
            spec = self._entities[entity]
            source = f"homeassistant/{spec.entity_id}"
            found = self._facts(entity, spec, states.get(spec.entity_id), now)
            if isinstance(found, str):
                names = [attribute] if attribute != "*" else ["state"]
                facts.extend(self._marker(entity, n, source, found, now) for n in names)
                problems.append(f"{spec.entity_id}: {found}")
                continue
            chosen = found if attribute == "*" else [f for f in found if f.attribute == attribute]
            if not chosen:
                why = f"no attribute {attribute!r} in its state"
                facts.append(self._marker(entity, attribute, source, why, now))
                problems.append(f"{spec.entity_id}: {why}")
            for fact in chosen:
                fact = aged(fact, now=now, max_age=self.max_age)
                if fact.stale:
                    problems.append(f"{spec.entity_id}.{fact.attribute}: {reason_of(fact)}")
                facts.append(fact)
        return answer(request.id, facts, problems, self.name)

    def _facts(
        self, entity: str, spec: HomeAssistantEntity, state: dict[str, Any] | None, now: float
    ) -> list[Fact] | str:
        if state is None:
            return "not found in Home Assistant (404)"
        stamp = parse_time(state.get("last_updated")) or parse_time(state.get("last_changed"))
        if stamp is None:
            return "no usable last_updated time"
        attributes = state.get("attributes") or {}
        source = f"homeassistant/{spec.entity_id}"
        out = []
        for reading in ha_readings(
            spec.domain, state.get("state"), attributes, attribute=spec.attribute
        ):
            if reading.problem is not None:
                out.append(self._marker(entity, reading.attribute, source, reading.problem, now))
            else:
                out.append(
                    Fact(
                        entity=entity,
                        attribute=reading.attribute,
                        value=reading.value,
                        channel=Channel.IOT,
                        source=source,
                        timestamp=stamp,
                    )
                )
        return out

    @staticmethod
    def _marker(entity: str, attribute: str, source: str, why: str, now: float) -> Fact:
        return unverifiable(
            entity, attribute, channel=Channel.IOT, source=source, reason=why, timestamp=now
        )


def _checked(item: object, path: str) -> dict[str, Any]:
    """A state object as Home Assistant sends it, or a malformed-answer error."""
    if (
        not isinstance(item, dict)
        or not isinstance(item.get("entity_id"), str)
        or "state" not in item
        or not isinstance(item.get("attributes", {}), dict)
    ):
        raise ProviderError(
            f"malformed answer from Home Assistant {path}: not a state object "
            "(entity_id, state, attributes)"
        )
    return item
