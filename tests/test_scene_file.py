"""Scene loading rejects a broken scene with one clear line (a ``SceneError``), never a traceback,
and never accepts it silently."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any, get_args

import pytest

import wsm
from wsm._scene import CueName
from wsm.cli import EXIT_BAD_INPUT, main

ROOT = Path(__file__).resolve().parent.parent


def _rejected(data: dict[str, Any]) -> str:
    with pytest.raises(wsm.SceneError) as exc:
        wsm.scene_from_dict(data)
    message = str(exc.value)
    assert "\n" not in message
    return message


def _events(*events: dict[str, Any]) -> dict[str, Any]:
    return {"context": {"events": list(events)}}


def _cli_error(path: Path | str, capsys: pytest.CaptureFixture[str]) -> str:
    code = main(["check", "--scene", str(path), "x"])
    assert code == EXIT_BAD_INPUT
    err = capsys.readouterr().err.strip()
    assert "Traceback" not in err
    assert len(err.splitlines()) == 1, err
    return err


def _write(tmp_path: Path, data: dict[str, Any]) -> Path:
    path = tmp_path / "scene.json"
    path.write_text(json.dumps(data))
    return path


# --------------------------------------------------------------------------- fields the models build


@pytest.mark.parametrize(
    ("data", "expected"),
    [
        (
            _events({"type": "cue", "cue": "hesitation", "confidence": 7}),
            "context.events.0.confidence: Input should be less than or equal to 1",
        ),
        (
            _events({"type": "cue", "cue": "hesitation", "confidence": -0.5}),
            "context.events.0.confidence: Input should be greater than or equal to 0",
        ),
        (_events({"type": "cue", "cue": "yawn"}), "context.events.0.cue: Input should be"),
        (_events({"type": "cue"}), "context.events.0: a cue event needs a cue"),
        (
            _events({"type": "utterance", "text": "Hi.", "cue": "hesitation"}),
            "context.events.0: only a cue event takes a cue",
        ),
        (_events({"type": "utterance"}), "context.events.0: an utterance event needs a non-blank"),
        (
            _events({"type": "utterance", "text": "No.", "excludes": ["cup"]}),
            "context.events.0: only a correction takes excludes",
        ),
        (_events({"speaker": "", "text": "Hi."}), "context.events.0.speaker: String should have"),
        (_events({"speaker": "  ", "text": "Hi."}), "context.events.0.speaker: must not be blank"),
        ({"context": {"speaker": ""}}, "context.speaker: String should have at least 1"),
        (
            {"records": [{"entity": "", "attribute": "a", "value": 1, "channel": "iot"}]},
            "records.0.entity: String should have at least 1 character",
        ),
        (
            {"records": [{"entity": "hub", "attribute": " ", "value": 1, "channel": "iot"}]},
            "records.0.attribute: must not be blank",
        ),
        ({"objects": [{"id": "   "}]}, "objects.0.id: must not be blank"),
        ({"objects": [{"id": "cup", "located_in": ""}]}, "objects.0.located_in: String should"),
        (
            {"objects": [{"id": "cup", "latent": {"fill": {"value": 1, "probes": [""]}}}]},
            "objects.0.latent.fill.probes.0: String should have at least 1 character",
        ),
        (
            {
                "objects": [
                    {
                        "id": "cup",
                        "latent": {"fill": {"value": 1, "probes": ["W"], "channel": "user"}},
                    }
                ]
            },
            "objects.0.latent.fill.channel: a latent attribute must be held by a scene provider",
        ),
        (
            {"objects": [{"id": "cup", "attributes": {"": 1}}]},
            "objects.0.attributes: attribute names must not be blank",
        ),
    ],
    ids=[
        "cue-confidence-7",
        "cue-confidence-negative",
        "unknown-cue",
        "cue-without-name",
        "cue-on-utterance",
        "utterance-without-text",
        "excludes-on-utterance",
        "empty-event-speaker",
        "blank-event-speaker",
        "empty-context-speaker",
        "empty-record-entity",
        "blank-record-attribute",
        "blank-object-id",
        "empty-located-in",
        "empty-probe",
        "latent-on-a-channel-without-provider",
        "blank-attribute-name",
    ],
)
def test_bad_fields_are_one_line_scene_errors(data: dict[str, Any], expected: str) -> None:
    assert _rejected(data).startswith(f"invalid scene: {expected}")


def test_an_unknown_cue_lists_the_allowed_names() -> None:
    message = _rejected(_events({"type": "cue", "cue": "yawn"}))
    assert all(name in message for name in get_args(CueName))


def test_scene_cue_names_are_the_models_cue_names() -> None:
    assert set(get_args(CueName)) == set(get_args(wsm.Cue.model_fields["cue"].annotation))


def test_a_model_error_left_to_the_build_step_is_still_one_line(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    import wsm._scene as scene_module

    def broken(*args: Any, **kwargs: Any) -> wsm.Fact:
        return wsm.Fact.model_validate({"entity": "cup", "channel": "smell"})

    monkeypatch.setattr(scene_module, "_fact", broken)
    message = _rejected({"objects": [{"id": "cup", "attributes": {"red": True}}]})
    assert message.startswith("invalid scene: cannot build Fact: ")


# --------------------------------------------------------------------------- ids


@pytest.mark.parametrize(
    ("data", "where"),
    [
        ({"objects": [{"id": "cup"}, {"id": "cup"}]}, "objects.1.id"),
        ({"objects": [{"id": "light"}], "devices": [{"id": "light"}]}, "devices.0.id"),
        ({"objects": [{"id": "ann"}], "users": [{"id": "ann"}]}, "users.0.id"),
        ({"devices": [{"id": "rules"}], "policies": [{"id": "rules"}]}, "policies.0.id"),
    ],
    ids=["object-object", "object-device", "object-user", "device-policy"],
)
def test_duplicate_ids_are_rejected(data: dict[str, Any], where: str) -> None:
    message = _rejected(data)
    assert message.startswith(f"invalid scene: {where}: duplicate id ")
    dup = next(iter(data.values()))[0]["id"]
    assert repr(dup) in message


@pytest.mark.parametrize("group", ["objects", "devices", "users", "policies"])
def test_the_robot_id_is_reserved(group: str) -> None:
    message = _rejected({group: [{"id": "robot"}]})
    assert (
        message == f"invalid scene: {group}.0.id: the id 'robot' is reserved for the robot itself"
    )


def test_duplicate_id_on_the_command_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, {"objects": [{"id": "cup"}], "devices": [{"id": "cup"}]})
    assert "duplicate id 'cup'" in _cli_error(path, capsys)


# --------------------------------------------------------------------------- non-finite numbers


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize(
    ("make", "where"),
    [
        (
            lambda v: {"objects": [{"id": "cup", "attributes": {"size_cm": v}}]},
            "objects.0.attributes.size_cm",
        ),
        (
            lambda v: {
                "objects": [{"id": "cup", "latent": {"fill": {"value": v, "probes": ["Weigh"]}}}]
            },
            "objects.0.latent.fill.value",
        ),
        (
            lambda v: {"devices": [{"id": "tv", "state": {"volume": [1, {"db": v}]}}]},
            "devices.0.state.volume.1.db",
        ),
        (lambda v: {"execution": {"progress": v}}, "execution.progress"),
        (lambda v: {"users": [{"id": "ann", "attributes": {"age": v}}]}, "users.0.attributes.age"),
        (
            lambda v: {"policies": [{"id": "rules", "attributes": {"limit": v}}]},
            "policies.0.attributes.limit",
        ),
        (
            lambda v: {
                "records": [{"entity": "hub", "attribute": "t", "value": v, "channel": "iot"}]
            },
            "records.0.value",
        ),
        (lambda v: {"time": v}, "time"),
        (lambda v: _events({"text": "Hi.", "time": v}), "context.events.0.time"),
    ],
    ids=[
        "attribute",
        "latent",
        "nested-state",
        "execution",
        "user",
        "policy",
        "record",
        "time",
        "event-time",
    ],
)
def test_non_finite_numbers_are_rejected(make: Any, where: str, bad: float) -> None:
    message = _rejected(make(bad))
    assert message.startswith(f"invalid scene: {where}: ")
    assert "finite" in message


def test_nan_in_a_json_file_on_the_command_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "nan.json"
    path.write_text('{"objects": [{"id": "cup", "attributes": {"size_cm": NaN}}]}')
    err = _cli_error(path, capsys)
    assert "objects.0.attributes.size_cm: nan is not a finite number" in err


def test_a_yaml_nan_is_rejected_too(tmp_path: Path) -> None:
    pytest.importorskip("yaml")
    path = tmp_path / "scene.yaml"
    path.write_text("devices:\n  - id: oven\n    state: {temp_c: .inf}\n")
    with pytest.raises(wsm.SceneError, match=r"devices\.0\.state\.temp_c: inf is not a finite"):
        wsm.load_scene(path)


# --------------------------------------------------------------------------- references


@pytest.mark.parametrize(
    ("data", "where", "name"),
    [
        ({"objects": [{"id": "cup", "located_in": "kitchn"}]}, "objects.0.located_in", "kitchn"),
        ({"devices": [{"id": "tv", "located_in": "den"}]}, "devices.0.located_in", "den"),
        ({"users": [{"id": "ann", "located_in": "hall"}]}, "users.0.located_in", "hall"),
        (
            {
                "objects": [{"id": "fire"}],
                "relations": [{"subject": "fire", "relation": "near", "object": "strip"}],
            },
            "relations.0.object",
            "strip",
        ),
        (
            {
                "objects": [{"id": "cup"}],
                "relations": [{"subject": "mug", "relation": "near", "object": "cup"}],
            },
            "relations.0.subject",
            "mug",
        ),
        (
            {"objects": [{"id": "cup"}], "context": {"attended": ["cup", "mug"]}},
            "context.attended.1",
            "mug",
        ),
        (
            _events({"type": "correction", "text": "No, the other one.", "excludes": ["mug"]}),
            "context.events.0.excludes.0",
            "mug",
        ),
    ],
    ids=[
        "object-place",
        "device-place",
        "user-place",
        "relation-object",
        "relation-subject",
        "attended",
        "excludes",
    ],
)
def test_references_to_undefined_entities_are_rejected(
    data: dict[str, Any], where: str, name: str
) -> None:
    message = _rejected(data)
    assert message.startswith(f"invalid scene: {where}: {name!r} is not an entity of this scene")


def test_undefined_place_on_the_command_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, {"objects": [{"id": "cup", "located_in": "kitchn"}]})
    assert "objects.0.located_in: 'kitchn' is not an entity" in _cli_error(path, capsys)


def test_records_may_introduce_entities_that_others_then_name() -> None:
    scene = wsm.scene_from_dict(
        {
            "objects": [{"id": "umbrella", "located_in": "robot"}],
            "records": [
                {"entity": "forecast", "attribute": "rain", "value": True, "channel": "iot"}
            ],
            "relations": [{"subject": "umbrella", "relation": "for", "object": "forecast"}],
            "context": {"attended": ["forecast"]},
        }
    )
    forecast = scene.world.entity("forecast")
    assert forecast is not None
    assert any(r.object == "forecast" for r in scene.world.relations())


@pytest.mark.parametrize(
    ("data", "cycle"),
    [
        ({"objects": [{"id": "box", "located_in": "box"}]}, "'box' -> 'box'"),
        (
            {"objects": [{"id": "a", "located_in": "b"}, {"id": "b", "located_in": "a"}]},
            "'a' -> 'b' -> 'a'",
        ),
        (
            {
                "objects": [
                    {"id": "room"},
                    {"id": "a", "located_in": "b"},
                    {"id": "b", "located_in": "c"},
                    {"id": "c", "located_in": "a"},
                ],
                "devices": [{"id": "lamp", "located_in": "a"}],
            },
            "'a' -> 'b' -> 'c' -> 'a'",
        ),
        (
            {
                "objects": [{"id": "a", "located_in": "b"}, {"id": "b"}],
                "relations": [{"subject": "b", "relation": "located_in", "object": "a"}],
            },
            "'a' -> 'b' -> 'a'",
        ),
    ],
    ids=["self", "two", "three", "through-a-relation"],
)
def test_located_in_cycles_are_rejected(data: dict[str, Any], cycle: str) -> None:
    message = _rejected(data)
    assert message.endswith(f"located_in forms a cycle: {cycle}")


def test_a_located_in_chain_is_not_a_cycle() -> None:
    objects = [{"id": f"o{i}", "located_in": f"o{i + 1}"} for i in range(3000)] + [{"id": "o3000"}]
    scene = wsm.scene_from_dict({"objects": objects})
    assert scene.world.entity("o0") is not None


def test_located_in_cycle_on_the_command_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(
        tmp_path, {"objects": [{"id": "a", "located_in": "b"}, {"id": "b", "located_in": "a"}]}
    )
    assert "located_in forms a cycle" in _cli_error(path, capsys)


# --------------------------------------------------------------------------- files


def test_a_directory_is_not_a_scene_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    with pytest.raises(wsm.SceneError, match="is a directory, not a scene file"):
        wsm.load_scene(tmp_path)
    assert "is a directory, not a scene file" in _cli_error(tmp_path, capsys)


@pytest.mark.parametrize(
    "data",
    [
        _events({"type": "cue", "cue": "hesitation", "confidence": 7}),
        _events({"type": "cue", "cue": "yawn"}),
        _events({"speaker": "", "text": "Hi."}),
        {"records": [{"entity": "", "attribute": "a", "value": 1, "channel": "iot"}]},
        {"objects": [{"id": "robot"}]},
    ],
    ids=["confidence", "unknown-cue", "empty-speaker", "empty-record-entity", "robot-id"],
)
def test_bad_scenes_on_the_command_line(
    data: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert _cli_error(_write(tmp_path, data), capsys).startswith("wsm: error: invalid scene: ")


def test_odd_keys_are_quoted_in_the_location() -> None:
    message = _rejected({"objects": [{"id": "cup", "attributes": {"a.b\nc": math.nan}}]})
    assert "objects.0.attributes.'a.b\\nc': nan" in message


def test_a_non_object_document_is_a_scene_error() -> None:
    with pytest.raises(wsm.SceneError, match="invalid scene: Input should be a valid dictionary"):
        wsm.scene_from_dict([])  # type: ignore[arg-type]


# --------------------------------------------------------------------------- what still loads


SHIPPED = [*wsm.bundled_scenes(), ROOT / "docs" / "kitchen_bottle.json"]


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_every_shipped_scene_still_loads(path: Path) -> None:
    assert wsm.load_scene(path).scene.name


def test_a_valid_scene_with_every_kind_of_event_loads() -> None:
    scene = wsm.scene_from_dict(
        {
            "objects": [{"id": "cup"}, {"id": "mug"}],
            "context": {
                "attended": ["cup"],
                "events": [
                    {"type": "utterance", "text": "Bring me the cup."},
                    {"type": "correction", "text": "No, the other one.", "excludes": ["cup"]},
                    {"type": "cue", "cue": "hesitation", "confidence": 0.5},
                ],
            },
        }
    )
    assert [type(e).__name__ for e in scene.context.events] == ["Utterance", "Correction", "Cue"]
