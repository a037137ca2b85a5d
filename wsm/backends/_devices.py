"""Device payloads → (attribute, value) readings, as declared in ``data/iot_payloads.json``.

Shared by the MQTT and Home Assistant providers. Pure after the table is loaded once.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import cache
from importlib import resources
from typing import Any

__all__ = ["Reading", "expand_discovery", "ha_readings", "z2m_readings"]


@dataclass(frozen=True)
class Reading:
    """One attribute read from a payload; ``problem`` says why its value cannot be trusted."""

    attribute: str
    value: Any = None
    problem: str | None = None


@cache
def _table() -> dict[str, Any]:
    text = resources.files("wsm").joinpath("data/iot_payloads.json").read_text(encoding="utf-8")
    data: dict[str, Any] = json.loads(text)
    return data


def _key(value: object) -> str:
    return value.lower() if isinstance(value, str) else json.dumps(value)


def _mapped(rule: dict[str, Any], key: str, value: object) -> Reading:
    attribute = str(rule["attribute"])
    values: dict[str, Any] | None = rule.get("values")
    if values is None:
        return Reading(attribute, value)
    lookup = {_key(k): v for k, v in values.items()}
    if _key(value) in lookup:
        return Reading(attribute, lookup[_key(value)])
    return Reading(attribute, problem=f"unrecognised {key} value {value!r}")


def _scalar(value: object) -> bool:
    if isinstance(value, float):
        return math.isfinite(value)
    return value is None or isinstance(value, str | int | bool)


def z2m_readings(payload: dict[str, Any], rename: dict[str, str] | None = None) -> list[Reading]:
    """Readings from a Zigbee2MQTT JSON state payload (``{"state": "ON", "brightness": 254}``).

    ``rename`` maps payload keys to attribute names for one device, overriding the table.
    """
    table = _table()["zigbee2mqtt"]
    keys: dict[str, list[dict[str, Any]]] = table["keys"]
    ignore = set(table["ignore"])
    out: list[Reading] = []
    for key, value in payload.items():
        if rename and key in rename:
            out.append(Reading(rename[key], value))
        elif key in ignore or not _scalar(value):
            continue  # nested objects (color, update info) are not facts the rules read
        elif key in keys:
            out.extend(_mapped(rule, key, value) for rule in keys[key])
        else:
            out.append(Reading(key, value))
    return out


def ha_readings(
    domain: str,
    state: object,
    attributes: dict[str, Any] | None = None,
    *,
    device_class: str | None = None,
    attribute: str | None = None,
) -> list[Reading]:
    """Readings from a Home Assistant entity: its ``state`` (by domain and device class) and its
    scalar ``attributes``. ``attribute`` names the state's attribute explicitly."""
    table = _table()["homeassistant"]
    attrs = dict(attributes or {})
    device_class = device_class or attrs.get("device_class") or ""
    out: list[Reading] = []
    name = attribute
    if isinstance(state, str) and state.lower() in table["unavailable"]:
        reason = f"{domain} reports {state!r}"
        rules = table["domains"].get(domain)
        names = [attribute] if attribute else [r["attribute"] for r in rules or []]
        if not names:
            names = [_class_attribute(table, domain, str(device_class))]
        out.extend(Reading(n, problem=reason) for n in names)
    elif domain in table["domains"] and attribute is None:
        out.extend(_mapped(rule, "state", state) for rule in table["domains"][domain])
    elif domain == "binary_sensor":
        name = name or _class_attribute(table, domain, str(device_class))
        out.append(_mapped({"attribute": name, "values": table["binary_values"]}, "state", state))
    else:
        name = name or _class_attribute(table, domain, str(device_class))
        out.append(Reading(name, _number(state)))
    ignore = set(table["ignore_attributes"])
    taken = {r.attribute for r in out}
    for key, value in attrs.items():
        if key not in ignore and key not in taken and _scalar(value):
            out.append(Reading(key, value))
    return out


def _class_attribute(table: dict[str, Any], domain: str, device_class: str) -> str:
    classes: dict[str, str] = table["device_classes"].get(domain, {})
    return classes.get(device_class) or classes.get("") or "state"


def _number(value: object) -> object:
    """A numeric state as a number ("21.5" → 21.5); any other value unchanged."""
    if isinstance(value, str):
        try:
            number = float(value)
        except ValueError:
            return value
        if math.isfinite(number):
            return int(number) if number.is_integer() and "." not in value else number
    return value


def expand_discovery(config: dict[str, Any]) -> dict[str, Any]:
    """A Home Assistant MQTT discovery config with abbreviated keys (``stat_t``) spelled out and
    the ``~`` base topic substituted into every topic."""
    short: dict[str, str] = _table()["homeassistant"]["discovery_abbreviations"]

    def spell(item: dict[str, Any]) -> dict[str, Any]:
        return {short.get(k, k): v for k, v in item.items()}

    out = spell(config)
    base = out.get("~")
    if isinstance(out.get("availability"), list):
        out["availability"] = [spell(a) for a in out["availability"] if isinstance(a, dict)]

    def topic(value: object) -> object:
        if not isinstance(base, str) or not isinstance(value, str):
            return value
        if value.startswith("~"):
            return base + value[1:]
        if value.endswith("~"):
            return value[:-1] + base
        return value

    for key in list(out):
        if key.endswith("_topic"):
            out[key] = topic(out[key])
    for item in out.get("availability") or []:
        item["topic"] = topic(item.get("topic"))
    return out
