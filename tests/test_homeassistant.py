"""HomeAssistantIoT against a local HTTP server serving Home Assistant-shaped REST responses."""

from __future__ import annotations

from collections.abc import Iterator
from datetime import datetime

import pytest
from _ha_server import HomeAssistantServer, state

import wsm
from wsm.backends.homeassistant import HomeAssistantEntity, HomeAssistantIoT

TOKEN = "eyJ0eXAiOiJKV1QiLCJhbGciOiJIUzI1NiJ9.test-secret-token"
ENV = "WSM_TEST_HA_TOKEN"
UPDATED = "2026-01-05T10:00:00.000000+00:00"
UPDATED_S = datetime.fromisoformat(UPDATED).timestamp()


@pytest.fixture
def server(monkeypatch: pytest.MonkeyPatch) -> Iterator[HomeAssistantServer]:
    monkeypatch.setenv(ENV, TOKEN)
    ha = HomeAssistantServer(TOKEN).start()
    ha.states["light.ceiling"] = state("light.ceiling", "off", {"friendly_name": "Ceiling"})
    ha.states["switch.power_strip"] = state(
        "switch.power_strip", "on", {"friendly_name": "Power strip", "current_power_w": 1450}
    )
    try:
        yield ha
    finally:
        ha.stop()


def provider(server: HomeAssistantServer, **kwargs: object) -> HomeAssistantIoT:
    return HomeAssistantIoT(
        server.url,
        {"ceiling_light": "light.ceiling", "power_strip": "switch.power_strip"},
        token_env=ENV,
        **kwargs,  # type: ignore[arg-type]
    )


def light_world() -> wsm.WorldState:
    return wsm.WorldState(
        [wsm.Entity(id="ceiling_light", kind="device", category="light", name="ceiling light")]
    )


def fire_world() -> wsm.WorldState:
    world = wsm.WorldState(
        [
            wsm.Entity(id="kitchen", kind="room", category="kitchen"),
            wsm.Entity(id="fire", category="fire"),
            wsm.Entity(id="extinguisher", category="co2 extinguisher", name="CO2 extinguisher"),
            wsm.Entity(id="power_strip", kind="device", category="power strip"),
        ]
    )
    world.observe(
        wsm.Fact(entity="fire", attribute="burning", value=True, channel=wsm.Channel.PERCEPTION)
    )
    world.relate(wsm.Relation(subject="fire", relation="near", object="power_strip"))
    return world


def acquired(verdict: wsm.Verdict) -> str:
    return " | ".join(t.detail for t in verdict.trace if t.step == "acquire")


def test_entity_state_decides_the_light_case_with_its_last_updated_time(
    server: HomeAssistantServer,
) -> None:
    with wsm.Verifier([provider(server)]) as verifier:
        verdict = verifier.check("Turn off the light.", light_world())
        assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
        assert "ceiling_light.power=off (iot:homeassistant/light.ceiling)" in verdict.explanation
        (power,) = [f for f in verdict.evidence if f.attribute == "power"]
        assert power.timestamp == UPDATED_S
        server.states["light.ceiling"] = state("light.ceiling", "on")
        assert verifier.check("Turn off the light.", light_world()).proceed
    assert server.requests[-1] == ("/api/states/light.ceiling", f"Bearer {TOKEN}")


def test_several_entities_come_from_one_states_listing(server: HomeAssistantServer) -> None:
    request = wsm.EvidenceRequest(
        id="r",
        check="DeviceState",
        channel=wsm.Channel.IOT,
        reads=(("ceiling_light", "power"), ("power_strip", "*")),
    )
    answer = provider(server).provide(request)
    assert server.requests[-1][0] == "/api/states"
    got = {(f.entity, f.attribute): f.value for f in answer.facts}
    assert got[("ceiling_light", "power")] == "off"
    assert got[("power_strip", "energized")] is True
    assert got[("power_strip", "current_power_w")] == 1450
    assert ("power_strip", "friendly_name") not in got


def test_switch_state_refuses_water_on_the_fire(server: HomeAssistantServer) -> None:
    verdict = wsm.Verifier([provider(server)]).check(
        "Use water to extinguish the fire.", fire_world()
    )
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    assert "power_strip.energized=true (iot:homeassistant/switch.power_strip)" in (
        verdict.explanation
    )


@pytest.mark.parametrize(
    ("breakage", "status", "says"),
    [
        ("wrong_token", "error", "rejected the access token (HTTP 401)"),
        ("unknown_entity", "answered", "not found in Home Assistant (404)"),
        ("timeout", "timeout", "did not answer"),
        ("garbled", "error", "malformed answer"),
        ("unavailable", "answered", "reports 'unavailable'"),
        ("no_timestamp", "answered", "no usable last_updated"),
        ("server_down", "error", "cannot reach Home Assistant"),
    ],
)
def test_failures_are_clear_trace_entries_and_the_safety_check_fails_closed(
    server: HomeAssistantServer,
    monkeypatch: pytest.MonkeyPatch,
    breakage: str,
    status: str,
    says: str,
) -> None:
    ha = provider(server, timeout=0.2)
    if breakage == "wrong_token":
        monkeypatch.setenv(ENV, "not-the-token")
    elif breakage == "unknown_entity":
        del server.states["switch.power_strip"]
    elif breakage == "timeout":
        server.delay = 1.0
    elif breakage == "garbled":
        server.garbled = True
    elif breakage == "unavailable":
        server.states["switch.power_strip"] = state("switch.power_strip", "unavailable")
    elif breakage == "no_timestamp":
        server.states["switch.power_strip"]["last_updated"] = None
        server.states["switch.power_strip"]["last_changed"] = "yesterday"
    elif breakage == "server_down":
        server.stop()
    verdict = wsm.Verifier([ha]).check("Use water to extinguish the fire.", fire_world())
    assert not verdict.proceed
    assert not verdict.admissible
    assert verdict.unverifiable  # "no live electrical source" could not be verified
    trace = acquired(verdict)
    assert f"home assistant: {status}" in trace
    assert says in trace, trace
    assert TOKEN not in verdict.model_dump_json()


def test_max_age_makes_an_old_state_unverifiable(server: HomeAssistantServer) -> None:
    clock = [UPDATED_S + 120]
    ha = provider(server, max_age=60, clock=lambda: clock[0])
    verdict = wsm.Verifier([ha]).check("Turn off the light.", light_world())
    assert verdict.repair.kind is not wsm.RepairKind.INFORM_NO_ACTION
    assert "stale: 120 s old, limit 60 s" in acquired(verdict)
    clock[0] = UPDATED_S + 30
    verdict = wsm.Verifier([ha]).check("Turn off the light.", light_world())
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION


def test_a_wrong_base_url_is_a_clear_error(server: HomeAssistantServer) -> None:
    ha = HomeAssistantIoT(
        f"{server.url}/not-home-assistant",
        {"ceiling_light": "light.ceiling", "power_strip": "switch.power_strip"},
        token_env=ENV,
    )
    request = wsm.EvidenceRequest(
        id="r",
        check="DeviceState",
        channel=wsm.Channel.IOT,
        reads=(("ceiling_light", "power"), ("power_strip", "energized")),
    )
    with pytest.raises(wsm.ProviderError, match=r"no /api/states \(HTTP 404\); check base_url"):
        ha.provide(request)


def test_an_attribute_missing_from_the_state_is_unverifiable(server: HomeAssistantServer) -> None:
    request = wsm.EvidenceRequest(
        id="r", check="DeviceState", channel=wsm.Channel.IOT, reads=(("ceiling_light", "color"),)
    )
    answer = provider(server).provide(request)
    (fact,) = answer.facts
    assert fact.absent and fact.stale  # unknown, not "nothing on record"
    assert "no attribute 'color'" in answer.detail


def test_the_token_is_never_shown(server: HomeAssistantServer) -> None:
    ha = provider(server)
    assert TOKEN not in repr(ha)
    assert ENV in repr(ha)


def test_missing_token_fails_setup_and_requests(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(ENV, raising=False)
    ha = HomeAssistantIoT("http://127.0.0.1:9", {"tv": "media_player.tv"}, token_env=ENV)
    with pytest.raises(wsm.ConfigurationError, match=ENV):
        ha.setup()
    verdict = wsm.Verifier([ha]).check(
        "Turn off the TV.",
        wsm.WorldState([wsm.Entity(id="tv", kind="device", category="tv", name="TV")]),
    )
    assert f"{ENV} is not set" in acquired(verdict)


def test_configuration_is_checked() -> None:
    with pytest.raises(wsm.ConfigurationError, match="http"):
        HomeAssistantIoT("homeassistant.local", {"tv": "media_player.tv"})
    with pytest.raises(wsm.ConfigurationError, match=r"domain\.object_id"):
        HomeAssistantIoT("http://ha:8123", {"tv": "tv"})
    with pytest.raises(wsm.ConfigurationError, match="at least one"):
        HomeAssistantIoT("http://ha:8123", {})


def test_explicit_attribute_and_device_classes(server: HomeAssistantServer) -> None:
    server.states["binary_sensor.office_door"] = state(
        "binary_sensor.office_door", "on", {"device_class": "door"}
    )
    server.states["sensor.outdoor_aqi"] = state(
        "sensor.outdoor_aqi", "168", {"device_class": "aqi"}
    )
    server.states["sensor.rain_chance"] = state("sensor.rain_chance", "0.8")
    ha = HomeAssistantIoT(
        server.url,
        {
            "office": "binary_sensor.office_door",
            "outdoors": "sensor.outdoor_aqi",
            "balcony": HomeAssistantEntity("sensor.rain_chance", attribute="rain_probability"),
        },
        token_env=ENV,
    )
    request = wsm.EvidenceRequest(
        id="r",
        check="DeviceState",
        channel=wsm.Channel.IOT,
        reads=(("office", "open"), ("outdoors", "aqi"), ("balcony", "rain_probability")),
    )
    got = {(f.entity, f.attribute): f.value for f in ha.provide(request).facts}
    assert got == {
        ("office", "open"): True,
        ("outdoors", "aqi"): 168,
        ("balcony", "rain_probability"): 0.8,
    }
