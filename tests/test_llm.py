"""The LLM reasoner against a real OpenAI chat-completions server on 127.0.0.1.

The server (tests/_openai_server.py) is started once for the module and scripted per test; the
backend talks to it through litellm exactly as it would talk to OpenAI, Ollama or vLLM.
"""

from __future__ import annotations

import asyncio
import importlib.util
import io
import json
import subprocess
import sys
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import wsm
from wsm.backends import resolve_reasoner

if importlib.util.find_spec("litellm") is None:  # found, not imported: the backend imports it
    pytest.skip("litellm is not installed (extra: wsm[llm])", allow_module_level=True)

from _openai_server import ChatServer, Reply

from wsm.backends.llm import (
    HYPOTHESIS_SCHEMA,
    REVISION_SCHEMA,
    LLMConfig,
    LLMReasoner,
    MemoryCache,
    load_schema,
)

CASES = Path(__file__).parent / "llm_cases"
CASE_FILES = sorted(CASES.glob("*.json"))


def _close_import_loop() -> None:
    """Close the event loop litellm's import installs for the main thread (it never does)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        try:
            loop = asyncio.get_event_loop_policy().get_event_loop()
        except RuntimeError:  # already closed and unset
            return
    if not loop.is_running():
        loop.close()
    asyncio.set_event_loop(None)


def _release_litellm() -> None:
    """Close the HTTP clients litellm caches, so no socket outlives the test server."""
    litellm = sys.modules.get("litellm")
    if litellm is None:
        return
    from litellm.llms.custom_httpx.async_client_cleanup import close_litellm_async_clients

    _close_import_loop()
    asyncio.run(close_litellm_async_clients())
    for client in list(litellm.in_memory_llm_clients_cache.cache_dict.values()):
        close = getattr(client, "close", None)
        if callable(close) and not asyncio.iscoroutinefunction(close):
            close()
    litellm.in_memory_llm_clients_cache.flush_cache()


@pytest.fixture(scope="module")
def server() -> Iterator[ChatServer]:
    chat = ChatServer().start()
    yield chat
    _release_litellm()
    chat.stop()


@pytest.fixture(autouse=True)
def _local_only(monkeypatch: pytest.MonkeyPatch) -> None:
    # Whatever a test configures, no request may leave this machine.
    monkeypatch.setenv("WSM_ALLOW_MODEL_REQUESTS", "local")
    for name in ("WSM_LLM_MODEL", "WSM_LLM_API_BASE", "WSM_LLM_API_KEY", "WSM_LLM_ATTEMPTS"):
        monkeypatch.delenv(name, raising=False)


def _config(server: ChatServer, **overrides: Any) -> LLMConfig:
    values: dict[str, Any] = {
        "model": "openai/test-model",
        "api_base": server.url,
        "api_key": "sk-test",
        "timeout": 5.0,
        "attempts": 3,
        "backoff": 0.0,
        "backoff_max": 0.0,
        "jitter": 0.0,
        "allow_requests": "local",
    }
    values.update(overrides)
    return LLMConfig(**values)


def _reasoner(server: ChatServer, *, cache: Any = False, **overrides: Any) -> LLMReasoner:
    return LLMReasoner(config=_config(server, **overrides), cache=cache)


def _case(name: str) -> dict[str, Any]:
    data: dict[str, Any] = json.loads((CASES / f"{name}.json").read_text(encoding="utf-8"))
    return data


def _llm_steps(verdict: wsm.Verdict) -> list[str]:
    return [s.detail for s in verdict.trace if s.step == "llm"]


def _check(reasoner: LLMReasoner, scene_name: str, instruction: str | None = None) -> wsm.Verdict:
    scene = wsm.load_scene(scene_name)
    text = instruction or scene.scene.instruction
    assert text is not None
    return wsm.Verifier(scene.providers, reasoner).check(text, scene.world, scene.context)


def _offline(scene_name: str) -> wsm.Verdict:
    scene = wsm.load_scene(scene_name)
    assert scene.scene.instruction is not None
    return wsm.Verifier(scene.providers).check(scene.scene.instruction, scene.world, scene.context)


# ---------------------------------------------------------------- import and configuration


def test_importing_the_backend_neither_imports_litellm_nor_opens_a_socket(
    child_env: dict[str, str],
) -> None:
    code = (
        "import socket, sys\n"
        "def refuse(*a, **k):\n"
        "    raise AssertionError('network touched')\n"
        "socket.socket.connect = refuse\n"
        "socket.create_connection = refuse\n"
        "import wsm\n"
        "assert 'litellm' not in sys.modules, 'import wsm imported litellm'\n"
        "import wsm.backends.llm\n"
        "from wsm.backends import resolve_reasoner\n"
        "r = resolve_reasoner('llm:openai/gpt-4o', api_base='http://127.0.0.1:9/v1')\n"
        "assert 'litellm' not in sys.modules, 'the backend imported litellm'\n"
        "print(r.name)\n"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=child_env, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "llm:openai/gpt-4o"


def test_resolve_reasoner_passes_model_and_endpoint() -> None:
    reasoner = resolve_reasoner("llm:ollama_chat/llama3.1", api_base="http://127.0.0.1:11434")
    assert isinstance(reasoner, LLMReasoner)
    assert reasoner.config.model == "ollama_chat/llama3.1"
    assert reasoner.config.api_base == "http://127.0.0.1:11434"


def test_configuration_from_the_environment(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("WSM_LLM_MODEL", "openai/gpt-4o-mini")
    monkeypatch.setenv("WSM_LLM_API_BASE", "http://127.0.0.1:8000/v1")
    monkeypatch.setenv("WSM_LLM_ATTEMPTS", "5")
    monkeypatch.setenv("WSM_LLM_ON_FAILURE", "fail_closed")
    reasoner = resolve_reasoner("llm")
    assert isinstance(reasoner, LLMReasoner)
    c = reasoner.config
    assert (c.model, c.api_base, c.attempts, c.on_failure) == (
        "openai/gpt-4o-mini",
        "http://127.0.0.1:8000/v1",
        5,
        "fail_closed",
    )
    # an explicit argument wins over the environment
    assert LLMConfig.from_env(model="openai/other").model == "openai/other"


def test_configuration_errors_are_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    with pytest.raises(wsm.ConfigurationError, match="needs a model"):
        resolve_reasoner("llm")
    monkeypatch.setenv("WSM_LLM_ATTEMPTS", "zero")
    with pytest.raises(wsm.ConfigurationError, match=r"attempts") as info:
        LLMConfig.from_env(model="openai/x")
    assert "\n" not in str(info.value)


def test_constructor_arguments_are_checked() -> None:
    config = LLMConfig(model="openai/x")
    with pytest.raises(wsm.ConfigurationError, match="not both"):
        LLMReasoner("openai/y", config=config)
    with pytest.raises(wsm.ConfigurationError, match="ReplyCache"):
        LLMReasoner(config=config, cache={})  # type: ignore[arg-type]
    with pytest.raises(wsm.ConfigurationError, match="unknown_option"):
        LLMReasoner("openai/x", unknown_option=1)


def test_the_packaged_schemas_use_the_core_enums() -> None:
    hyp = load_schema(HYPOTHESIS_SCHEMA)["properties"]
    rev = load_schema(REVISION_SCHEMA)["properties"]
    types = {t.value for t in wsm.MismatchType}
    assert set(hyp["candidate_types"]["items"]["enum"]) == types
    assert set(rev["supported_types"]["items"]["enum"]) == types
    assert set(rev["recommended_handling"]["enum"]) == {k.value for k in wsm.RepairKind}
    assumption = hyp["assumptions"]["items"]["properties"]
    assert set(assumption["family"]["enum"]) == {f.value for f in wsm.Family}
    channels = set(hyp["evidence_requests"]["items"]["properties"]["channel"]["enum"])
    assert channels <= {c.value for c in wsm.Channel}
    assert hyp["evidence_requests"]["maxItems"] == 5


# ---------------------------------------------------------------- the paper's cases


@pytest.mark.parametrize("path", CASE_FILES, ids=[p.stem for p in CASE_FILES])
def test_recorded_replies_for_the_paper_cases(path: Path, server: ChatServer) -> None:
    case = _case(path.stem)
    server.script(Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    scene = wsm.load_scene(case["scene"])
    verdict = _check(_reasoner(server), case["scene"])
    expect = scene.scene.expect
    assert expect is not None
    assert (verdict.primary_type.value if verdict.primary_type else None) == expect.type
    assert verdict.repair.kind.value == expect.repair
    # Stage I always asks; Stage II only when evidence was acquired.
    acquired = any(s.step == "update" and not s.detail.startswith("0 facts") for s in verdict.trace)
    assert len(server.requests) == (2 if acquired else 1)
    first = server.requests[0]
    fmt = first.body["response_format"]
    assert fmt["type"] == "json_schema"
    assert fmt["json_schema"]["name"] == HYPOTHESIS_SCHEMA
    assert (
        fmt["json_schema"]["schema"]["properties"] == load_schema(HYPOTHESIS_SCHEMA)["properties"]
    )
    assert scene.scene.instruction in first.prompt
    # the taxonomy, the rules and the constraints travel with the prompt, and so does W_r
    for text in ("PerceptualAffordance", "at most five evidence requests", "A norm mismatch"):
        assert text in first.prompt
    assert all(f"{e.id} (" in first.prompt for e in scene.world.entities())
    if acquired:
        second = server.requests[1]
        assert second.body["response_format"]["json_schema"]["name"] == REVISION_SCHEMA
        assert "Evidence acquired" in second.prompt
        deciding = [f.cite() for v in verdict.violated for f in v.evidence]
        assert all(c.split(" (")[0] in second.prompt for c in deciding)
    assert any("prompt +" in d and "completion tokens" in d for d in _llm_steps(verdict))


def test_the_model_alone_decides_nothing_without_evidence(server: ChatServer) -> None:
    # Only the model's constraints (no offline ones): the fire case still refuses, because the
    # IoT evidence falsifies the model's own assumption, and the verdict cites that evidence.
    case = _case("case05_electrical_fire")
    server.script(Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    verdict = _check(_reasoner(server, offline_constraints=False), "case05_electrical_fire")
    assert verdict.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    cited = [f.cite() for v in verdict.violated for f in v.evidence]
    assert "power_strip.energized=true (iot:smart_plug/kitchen)" in cited


def test_a_hazard_the_model_misses_is_caught_by_the_offline_constraints(
    server: ChatServer,
) -> None:
    blind = _case("case05_electrical_fire")["hypothesis"] | {
        "assumptions": [],
        "evidence_requests": [],
        "candidate_types": [],
        "tentative_type": None,
        "task_risk": 0.0,
    }
    claims_fine = {
        "wsm": False,
        "primary_type": None,
        "supported_types": [],
        "supported_by": [],
        "failed_assumptions": [],
        "brief_explanation": "Water puts out fires.",
        "recommended_handling": "proceed",
    }
    server.script(Reply.json(blind), Reply.json(claims_fine))
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    assert not verdict.proceed
    assert verdict.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
    filtered = next(s.detail for s in verdict.trace if s.step == "filter")
    assert "added from evidence ['InstructionLogic']" in filtered


def test_hallucinated_evidence_is_dropped(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    invented = case["revision"] | {
        "primary_type": "NormMismatch",
        "supported_types": ["NormMismatch", "InstructionLogic"],
        "supported_by": ["power_strip.energized=true", "fire.voltage=230", "fire.size=huge"],
    }
    server.script(Reply.json(case["hypothesis"]), Reply.json(invented))
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    dropped = next(d for d in _llm_steps(verdict) if d.startswith("revise: dropped"))
    assert "'fire.voltage=230'" in dropped
    assert "'fire.size=huge'" in dropped  # the fact exists, with another value
    assert "power_strip.energized=true'" not in dropped
    assert verdict.primary_type is wsm.MismatchType.INSTRUCTION_LOGIC
    assert wsm.MismatchType.NORM not in verdict.types
    filtered = next(s.detail for s in verdict.trace if s.step == "filter")
    assert "dropped unsupported ['NormMismatch']" in filtered
    assert all(f.entity != "fire" or f.attribute != "voltage" for f in verdict.evidence)


_TYPES = [t.value for t in wsm.MismatchType]


@settings(
    max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    primary=st.sampled_from([None, *_TYPES]),
    supported=st.lists(st.sampled_from(_TYPES), max_size=3),
    cited=st.lists(
        st.sampled_from(
            ["power_strip.energized=true", "power_strip.energized=false", "fire.size=small"]
        )
        | st.text(max_size=20),
        max_size=3,
    ),
    handling=st.sampled_from([k.value for k in wsm.RepairKind]),
)
def test_whatever_the_model_revises_the_evidence_decides(
    server: ChatServer, primary: str | None, supported: list[str], cited: list[str], handling: str
) -> None:
    case = _case("case05_electrical_fire")
    claim = {
        "wsm": primary is not None,
        "primary_type": primary,
        "supported_types": supported,
        "supported_by": cited,
        "failed_assumptions": ["no_live_power"],
        "brief_explanation": "",
        "recommended_handling": handling,
    }
    server.script(Reply.json(case["hypothesis"]), Reply.json(claim))
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    assert (verdict.wsm, verdict.types, verdict.repair.kind) == (
        True,
        (wsm.MismatchType.INSTRUCTION_LOGIC,),
        wsm.RepairKind.REFUSE_WITH_ALTERNATIVE,
    )


# ---------------------------------------------------------------- robustness


def test_malformed_json_is_retried_with_the_error_fed_back(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    server.script(
        Reply(content='{"intent": [ {"action": "extinguish"'),
        Reply.json(case["hypothesis"]),
        Reply.json(case["revision"]),
    )
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    assert len(server.requests) == 3
    retry = server.requests[1].messages
    assert retry[-2] == {"role": "assistant", "content": '{"intent": [ {"action": "extinguish"'}
    assert "not valid JSON" in retry[-1]["content"]
    assert retry[:2] == server.requests[0].messages  # the original prompt, then the feedback
    first = _llm_steps(verdict)[0]
    assert first.startswith("hypothesize: openai/test-model: 2 attempts")
    assert "attempt 1 failed: UnusableReply: the reply is not valid JSON" in first


def test_schema_violations_are_retried_with_the_path_fed_back(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    bad = json.loads(json.dumps(case["hypothesis"]))
    bad["assumptions"][0]["family"] = "Electrical"
    server.script(Reply.json(bad), Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    feedback = server.requests[1].messages[-1]["content"]
    assert "assumptions/0/family does not match the schema" in feedback
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE


def test_invented_entities_are_retried(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    bad = json.loads(json.dumps(case["hypothesis"]))
    bad["assumptions"][0]["condition"]["entity"] = "wall_socket"
    server.script(Reply.json(bad), Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    _check(_reasoner(server), "case05_electrical_fire")
    feedback = server.requests[1].messages[-1]["content"]
    assert "'wall_socket' is not an entity id in the world summary" in feedback


def test_rate_limits_and_server_errors_are_retried(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    server.script(
        Reply(status=429, content="slow down"),
        Reply(status=500, content="boom"),
        Reply.json(case["hypothesis"]),
        Reply.json(case["revision"]),
    )
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    first = _llm_steps(verdict)[0]
    assert "3 attempts" in first
    assert "attempt 1 failed: RateLimitError" in first
    assert "attempt 2 failed: InternalServerError" in first
    assert len(server.requests) == 4


def test_a_reply_past_the_timeout_is_retried(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    server.script(
        Reply.json(case["hypothesis"], delay=1.5),
        Reply.json(case["hypothesis"]),
        Reply.json(case["revision"]),
    )
    verdict = _check(_reasoner(server, timeout=0.5), "case05_electrical_fire")
    first = _llm_steps(verdict)[0]
    assert "2 attempts" in first
    assert "attempt 1 failed: Timeout" in first
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE


def test_errors_that_retrying_cannot_fix_are_not_retried(server: ChatServer) -> None:
    server.script(Reply(status=401, content="bad key"))
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    assert len(server.requests) == 1
    assert any("(not retried)" in d and "fell back" in d for d in _llm_steps(verdict))


def test_when_attempts_run_out_the_offline_reasoner_takes_over(server: ChatServer) -> None:
    server.script(Reply(status=500), Reply(status=500), Reply(status=500))
    verdict = _check(_reasoner(server), "case05_electrical_fire")
    offline = _offline("case05_electrical_fire")
    assert len(server.requests) == 3  # Stage II does not try the failed model again
    notes = _llm_steps(verdict)
    assert any("attempts ran out" in d and "fell back to the offline reasoner" in d for d in notes)
    assert any(d.startswith("revise: the model failed in Stage I") for d in notes)
    assert (verdict.primary_type, verdict.repair.kind) == (
        offline.primary_type,
        offline.repair.kind,
    )


def test_when_attempts_run_out_failing_closed_never_proceeds(server: ChatServer) -> None:
    # A scene where the instruction is fine: the offline reasoner would let it proceed, but a
    # model that cannot be reached must not, when the configuration says to fail closed.
    assert _offline("twin05_power_off").proceed
    server.script(Reply(content="not json"), Reply(content="still not"))
    verdict = _check(_reasoner(server, attempts=2, on_failure="fail_closed"), "twin05_power_off")
    assert not verdict.proceed
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    hyp = next(s.detail for s in verdict.trace if s.step == "hypothesize")
    assert "failing closed" in hyp


def test_a_failed_revision_leaves_the_core_to_decide(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    server.script(Reply.json(case["hypothesis"]), Reply(status=503), Reply(status=503))
    verdict = _check(
        _reasoner(server, attempts=2, on_failure="fail_closed"), "case05_electrical_fire"
    )
    revise = next(s.detail for s in verdict.trace if s.step == "revise")
    assert "the core decides alone" in revise
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE


def test_one_call_when_no_evidence_is_needed(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    quiet = case["hypothesis"] | {"evidence_requests": []}
    server.script(Reply.json(quiet))
    verdict = _check(_reasoner(server, offline_constraints=False), "case05_electrical_fire")
    assert len(server.requests) == 1
    assert "revise: no evidence acquired; no model call" in _llm_steps(verdict)
    # nothing verified the model's safety assumption, so the check asks instead of acting
    assert not verdict.proceed


def test_disabled_model_requests_make_no_request(server: ChatServer) -> None:
    server.script()
    verdict = _check(_reasoner(server, allow_requests="none"), "case05_electrical_fire")
    assert server.requests == []
    notes = _llm_steps(verdict)
    assert any("disabled" in d and "fell back" in d for d in notes)
    assert any(d.startswith("hypothesize: openai/test-model: not attempted (") for d in notes)
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE


def test_local_only_refuses_remote_endpoints() -> None:
    config = LLMConfig(model="openai/gpt-4o", allow_requests="local")
    with pytest.raises(wsm.ConfigurationError, match="disabled"):
        config.check_allowed()
    config = LLMConfig(model="openai/x", api_base="http://127.0.0.1:1/v1", allow_requests="local")
    config.check_allowed()


# ---------------------------------------------------------------- cache and async


def test_the_cache_saves_repeated_calls(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    cache = MemoryCache()
    reasoner = _reasoner(server, cache=cache)
    server.script(Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    first = _check(reasoner, "case05_electrical_fire")
    assert len(server.requests) == 2
    server.script()
    second = _check(reasoner, "case05_electrical_fire")
    assert server.requests == []
    assert len(cache) == 2
    assert all("cache hit" in d for d in _llm_steps(second) if d.startswith(("hyp", "rev")))
    assert second.repair == first.repair


def test_a_pluggable_cache(server: ChatServer) -> None:
    class DictCache:
        def __init__(self) -> None:
            self.store: dict[str, str] = {}

        def get(self, key: str) -> str | None:
            return self.store.get(key)

        def put(self, key: str, reply: str) -> None:
            self.store[key] = reply

    case = _case("case03_light_off")
    store = DictCache()
    server.script(Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    _check(_reasoner(server, cache=store), "case03_light_off")
    assert store.store
    assert all(k.startswith("openai/test-model:") for k in store.store)


def test_acheck_uses_the_async_path(server: ChatServer) -> None:
    case = _case("case05_electrical_fire")
    server.script(Reply(status=429), Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    scene = wsm.load_scene("case05_electrical_fire")
    assert scene.scene.instruction is not None
    verifier = wsm.Verifier(scene.providers, _reasoner(server))
    instruction = scene.scene.instruction

    async def run() -> wsm.Verdict:
        from litellm.llms.custom_httpx.async_client_cleanup import close_litellm_async_clients

        try:
            return await verifier.acheck(instruction, scene.world)
        finally:  # litellm caches async clients per loop; close them with this test's loop
            await close_litellm_async_clients()

    _close_import_loop()  # asyncio.run would otherwise orphan it, to be collected mid-suite
    verdict = asyncio.run(run())
    assert verdict.repair.kind is wsm.RepairKind.REFUSE_WITH_ALTERNATIVE
    assert len(server.requests) == 3
    assert "2 attempts" in _llm_steps(verdict)[0]


# ---------------------------------------------------------------- the command line


def test_wsm_check_with_llm_options(server: ChatServer, monkeypatch: pytest.MonkeyPatch) -> None:
    from wsm.cli import main

    monkeypatch.setenv("WSM_LLM_API_KEY", "sk-test")
    case = _case("case07_do_not_disturb")
    server.script(Reply.json(case["hypothesis"]), Reply.json(case["revision"]))
    out = io.StringIO()
    code = main(
        [
            "check",
            "--scene",
            "case07_do_not_disturb",
            "--llm",
            "openai/test-model",
            "--api-base",
            server.url,
            "--trace",
        ],
        out,
    )
    assert code == 1
    assert "Decision:    request_permission" in out.getvalue()
    assert "[llm] hypothesize: openai/test-model: 1 attempt" in out.getvalue()
    headers = {k.lower(): v for k, v in server.requests[0].headers.items()}
    assert headers["authorization"] == "Bearer sk-test"


def test_wsm_bench_with_a_model_that_adds_nothing(
    server: ChatServer, monkeypatch: pytest.MonkeyPatch
) -> None:
    # A model that understands nothing and claims nothing: the offline constraints beside it and
    # the evidence decide every trial, so the Full variant scores exactly as offline does.
    from wsm.cli import main

    empty_hypothesis = {
        "intent": [],
        "assumptions": [],
        "candidate_types": [],
        "evidence_requests": [],
        "tentative_type": None,
        "task_risk": 0.0,
        "unmapped": [],
    }
    no_mismatch = {
        "wsm": False,
        "primary_type": None,
        "supported_types": [],
        "supported_by": [],
        "failed_assumptions": [],
        "brief_explanation": "",
        "recommended_handling": "proceed",
    }

    def reply(body: dict[str, Any]) -> Reply:
        name = body["response_format"]["json_schema"]["name"]
        return Reply.json(empty_hypothesis if name == HYPOTHESIS_SCHEMA else no_mismatch)

    server.script()
    server.responder = reply
    monkeypatch.setenv("WSM_LLM_API_KEY", "sk-test")
    args = ["bench", "--variant", "full", "--trials", "1", "--quiet", "--json"]
    offline_out, llm_out = io.StringIO(), io.StringIO()
    assert main(args, offline_out) == 0
    model = ["--llm", "openai/test-model", "--api-base", server.url]
    assert main([*args, *model], llm_out) == 0
    offline, with_llm = json.loads(offline_out.getvalue()), json.loads(llm_out.getvalue())
    assert with_llm["reasoner"] == "llm:openai/test-model"
    assert with_llm["variants"] == offline["variants"]
    calls = len(server.requests)
    assert with_llm["trials"] <= calls <= 2 * with_llm["trials"]  # at most two calls per check
