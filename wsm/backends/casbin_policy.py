"""Policy evidence from casbin: role-based permissions with domains, consent records, restricted
areas, quiet hours and role priorities, from a model and a policy file a deployer edits.

The model (see ``examples/policies/model.conf``) defines four kinds of policy lines:

* ``p, role, domain, object-or-group, action, allow|deny`` — permissions (deny wins);
* ``p2, domain, entity, attribute, value`` — settings, answered as facts ``entity.attribute``
  (``role_priority`` ``[parent, child]``, ``recording_policy``, ``quiet_hours`` ``22:00-07:00``);
* ``p3, domain, entity, attribute, granted|refused|withdrawn, person`` — consent records, oldest
  first, answered as ``entity.attribute`` = true/false;
* ``g, role, parent-role, domain`` and ``g2, entity, group, domain`` — role inheritance and object
  groups (``restricted_area``).

Identity and role come only from the stakeholder provider's verified records, never from what
an instruction claims: a consent *grant* counts only when the stakeholder provider verifies the
person's identity and their verified role may ``consent`` on the entity. A refusal or withdrawal
always counts (heeding it can only make the robot more careful). Facts are stamped with the time
the policy file was consulted; the files are re-read when they change.

Needs the ``policy`` extra: ``pip install 'wsm[policy]'``.
"""

from __future__ import annotations

import itertools
import threading
import time
from collections.abc import Sequence
from datetime import UTC, datetime, tzinfo
from pathlib import Path
from typing import Any
from zoneinfo import ZoneInfo

from .._enums import Channel
from .._errors import ConfigurationError, MissingExtraError, ProviderError
from .._evidence import PolicyProvider, StakeholderProvider
from .._model import Evidence, EvidenceRequest, Fact
from ..typing import Clock

__all__ = ["CasbinPolicy"]

_GRANT = frozenset({"granted", "given", "yes", "allow"})
_REFUSE = frozenset({"refused", "withdrawn", "denied", "revoked", "no", "deny"})


class CasbinPolicy(PolicyProvider):
    """Answers policy requests (consent records, role priorities, settings, restricted areas,
    quiet hours) for one domain from casbin model and policy files.

    Args:
        model: path of the casbin model (``.conf``).
        policy: path of the policy (``.csv``).
        domain: the deployment's domain (``household``, ``ward``, ``venue``, ...).
        stakeholders: the provider whose verified records give people's identity and role.
        timezone: the zone quiet hours are written in (an IANA name; default UTC).
        clock: the time source (default :func:`time.time`).
    """

    def __init__(
        self,
        model: str | Path,
        policy: str | Path,
        *,
        domain: str,
        stakeholders: StakeholderProvider | None = None,
        timezone: str = "UTC",
        clock: Clock | None = None,
        name: str = "casbin",
    ) -> None:
        if not domain.strip():
            raise ConfigurationError("domain must not be empty")
        if stakeholders is not None and not isinstance(stakeholders, StakeholderProvider):
            raise ConfigurationError(f"{stakeholders!r} is not a wsm.StakeholderProvider")
        try:
            self._zone: tzinfo = UTC if timezone == "UTC" else ZoneInfo(timezone)
        except (KeyError, ValueError):
            raise ConfigurationError(f"unknown time zone {timezone!r}") from None
        self.model_path, self.policy_path = Path(model), Path(policy)
        self.domain = domain
        self.stakeholders = stakeholders
        self._clock: Clock = clock or time.time
        self._name = name
        self._lock = threading.Lock()
        self._enforcer: Any = None
        self._loaded: tuple[float, float] | None = None
        self._ids = itertools.count()

    @property
    def name(self) -> str:
        return self._name

    def __repr__(self) -> str:
        return f"CasbinPolicy({str(self.policy_path)!r}, domain={self.domain!r})"

    # ------------------------------------------------------------------ loading

    def setup(self) -> None:
        """Load the model and policy files (a bad file is a :class:`ConfigurationError`)."""
        try:
            self._load()
        except ProviderError as exc:
            raise ConfigurationError(str(exc)) from None

    def _load(self) -> Any:
        """The enforcer, (re)loaded when either file changed since it was last read."""
        try:
            import casbin
        except ImportError:
            raise MissingExtraError("casbin", "policy") from None
        try:
            stamps = (self.model_path.stat().st_mtime, self.policy_path.stat().st_mtime)
        except OSError as exc:
            raise ProviderError(f"cannot read the policy files: {exc}") from None
        with self._lock:
            if self._enforcer is None or stamps != self._loaded:
                try:
                    enforcer = casbin.Enforcer(str(self.model_path), str(self.policy_path))
                    for ptype in ("p2", "p3"):
                        enforcer.get_named_policy(ptype)  # the model must define them
                    for gtype in ("g", "g2"):
                        enforcer.get_named_grouping_policy(gtype)
                except Exception as exc:  # casbin raises plain exceptions of many kinds
                    raise ProviderError(
                        f"invalid policy {self.policy_path.name} / {self.model_path.name}: "
                        f"{type(exc).__name__}: {exc}"
                    ) from None
                self._enforcer, self._loaded = enforcer, stamps
            return self._enforcer

    # ------------------------------------------------------------------ queries

    def settings(self) -> dict[tuple[str, str], Any]:
        """``(entity, attribute) → value`` for the domain's p2 settings (later lines win)."""
        enforcer = self._load()
        out: dict[tuple[str, str], Any] = {}
        for rule in enforcer.get_named_policy("p2"):
            dom, entity, attribute, value = [*rule, "", "", "", ""][:4]
            if dom == self.domain:
                out[(entity, attribute)] = _value(value)
        return out

    def consents(self) -> list[tuple[str, str, str, str]]:
        """The domain's consent records ``(entity, attribute, decision, person)``, oldest first."""
        enforcer = self._load()
        out = []
        for rule in enforcer.get_named_policy("p3"):
            dom, entity, attribute, decision, person = [*rule, "", "", "", "", ""][:5]
            if dom == self.domain:
                out.append((entity, attribute, decision.strip().lower(), person))
        return out

    def restricted(self, entity: str) -> bool:
        """Whether ``entity`` is in the domain's ``restricted_area`` group."""
        enforcer = self._load()
        return any(
            rule[:3] == [entity, "restricted_area", self.domain]
            for rule in enforcer.get_named_grouping_policy("g2")
        )

    def permits(self, role: str, entity: str, action: str) -> bool:
        """Whether ``role`` may ``action`` on ``entity`` in the domain (deny wins)."""
        enforcer = self._load()
        with self._lock:
            return bool(enforcer.enforce(role, self.domain, entity, action))

    def verified_role(self, person: str) -> tuple[str | None, str]:
        """The person's role as the stakeholder provider verifies it, or ``None`` and why not."""
        if self.stakeholders is None:
            return None, "no stakeholder provider to verify identities"
        request = EvidenceRequest(
            id=f"casbin-identity-{next(self._ids)}",
            check="VerifyIdentity",
            arguments=(person,),
            channel=Channel.STAKEHOLDER,
            why="A consent record counts only for a verified person with the right role.",
            reads=((person, "role"), (person, "identity_verified")),
        )
        try:
            answer = self.stakeholders.provide(request)
        except Exception as exc:  # cannot verify: the grant does not count
            return None, f"identity of {person} unverifiable ({type(exc).__name__}: {exc})"
        if answer.status != "answered":
            return None, f"identity of {person} unverifiable ({answer.status})"
        facts = {
            f.attribute: f
            for f in answer.facts
            if f.entity == person and f.channel is Channel.STAKEHOLDER and not f.absent
        }
        verified = facts.get("identity_verified")
        role = facts.get("role")
        if verified is None or verified.value is not True:
            return None, f"identity of {person} is not verified"
        if role is None or not isinstance(role.value, str) or not role.value:
            return None, f"no verified role for {person}"
        return role.value, ""

    # ------------------------------------------------------------------ answering

    def accepts(self, request: EvidenceRequest) -> bool:
        """Policy requests, and any request reading a setting or consent this policy records
        (a venue's recording policy asked on the IoT channel, say)."""
        if request.channel is Channel.POLICY:
            return True
        try:
            known = set(self.settings()) | {(e, a) for e, a, _, _ in self.consents()}
        except (ProviderError, MissingExtraError):
            return False
        return any(read in known for read in request.reads)

    def provide(self, request: EvidenceRequest) -> Evidence:
        """Facts for the request's reads that this policy decides."""
        now = self._clock()
        settings = self.settings()
        consents = self.consents()
        source = f"{self.name}/{self.domain}"
        wanted = list(request.reads) or [(a, "*") for a in request.arguments]
        facts: dict[tuple[str, str], Fact] = {}
        notes: list[str] = []

        def fact(entity: str, attribute: str, value: Any, origin: str = source) -> None:
            facts[(entity, attribute)] = Fact(
                entity=entity,
                attribute=attribute,
                value=value,
                channel=Channel.POLICY,
                source=origin,
                timestamp=now,
            )

        for entity, attribute in dict.fromkeys(wanted):
            names = (
                sorted({a for e, a in settings if e == entity} | _derived(entity, settings))
                if attribute == "*"
                else [attribute]
            )
            for name in names:
                if (entity, name) in settings:
                    fact(entity, name, settings[(entity, name)])
                elif name == "restricted":
                    fact(entity, name, self.restricted(entity))
                elif name == "quiet_hours_active" and (entity, "quiet_hours") in settings:
                    active = _quiet(settings[(entity, "quiet_hours")], now, self._zone)
                    if active is None:
                        notes.append(f"{entity}.quiet_hours is not HH:MM-HH:MM")
                    else:
                        fact(entity, name, active)
                else:
                    decided = self._consent(entity, name, consents, notes)
                    if decided is not None:
                        fact(entity, name, decided[0], f"{source} consent {decided[1]}")
        return Evidence(
            request=request.id,
            facts=tuple(facts.values()),
            provider=self.name,
            detail="; ".join(dict.fromkeys(notes)),
        )

    def _consent(
        self,
        entity: str,
        attribute: str,
        records: Sequence[tuple[str, str, str, str]],
        notes: list[str],
    ) -> tuple[bool, str] | None:
        """The latest consent record that counts, as (value, how), or None."""
        decided: tuple[bool, str] | None = None
        for e, a, decision, person in records:
            if (e, a) != (entity, attribute):
                continue
            if decision in _REFUSE:
                decided = (False, f"{decision} by {person}")
                continue
            if decision not in _GRANT:
                notes.append(
                    f"ignored {attribute} record for {entity}: unknown decision {decision!r}"
                )
                continue
            role, why = self.verified_role(person)
            if role is None:
                notes.append(f"ignored {attribute} grant for {entity} by {person}: {why}")
            elif not self.permits(role, entity, "consent"):
                notes.append(
                    f"ignored {attribute} grant for {entity} by {person}: "
                    f"a {role} may not consent for {entity} in the {self.domain}"
                )
            else:
                decided = (True, f"{decision} by {person} ({role})")
        return decided


def _derived(entity: str, settings: dict[tuple[str, str], Any]) -> set[str]:
    return {"quiet_hours_active"} if (entity, "quiet_hours") in settings else set()


def _value(text: str) -> Any:
    """A policy cell as a value: ``[a, b]`` → list, ``true``/``false`` → bool, numbers → numbers."""
    text = text.strip()
    if text.startswith("[") and text.endswith("]"):
        return [part.strip() for part in text[1:-1].split(",") if part.strip()]
    lowered = text.lower()
    if lowered in ("true", "false"):
        return lowered == "true"
    try:
        number = float(text)
    except ValueError:
        return text
    return int(number) if number.is_integer() and "." not in text else number


def _quiet(window: object, now: float, zone: tzinfo) -> bool | None:
    """Whether ``now`` falls in a ``HH:MM-HH:MM`` window (which may wrap past midnight)."""
    if not isinstance(window, str) or window.count("-") != 1:
        return None
    try:
        start, end = (_minutes(part) for part in window.split("-"))
    except ValueError:
        return None
    local = datetime.fromtimestamp(now, zone)
    minute = local.hour * 60 + local.minute
    if start <= end:
        return start <= minute < end
    return minute >= start or minute < end


def _minutes(text: str) -> int:
    hours, _, minutes = text.strip().partition(":")
    h, m = int(hours), int(minutes or 0)
    if not (0 <= h < 24 and 0 <= m < 60):
        raise ValueError(text)
    return h * 60 + m
