"""The public surface is exactly what ``wsm.__all__`` lists (pinned here on purpose)."""

from __future__ import annotations

import wsm

EXPECTED = {
    "ActionFrame",
    "ActionLibrary",
    "ActionOutcome",
    "Assessment",
    "Assumption",
    "AssumptionKind",
    "Belief",
    "BenchmarkResult",
    "Capabilities",
    "Capability",
    "Channel",
    "ConfigurationError",
    "Constraint",
    "Correction",
    "Cue",
    "CueProvider",
    "DeltaComponent",
    "DeltaScore",
    "DeltaWeights",
    "Entity",
    "Evidence",
    "EvidenceProvider",
    "EvidenceRequest",
    "ExecutionProvider",
    "ExecutionResult",
    "Executor",
    "Fact",
    "Family",
    "HumanState",
    "Hypothesis",
    "InputError",
    "InteractionContext",
    "InteractionLog",
    "IoTProvider",
    "Knowledge",
    "LoadedScene",
    "LogRecord",
    "MismatchType",
    "MissingExtraError",
    "OfflineReasoner",
    "PerceptionProvider",
    "Plan",
    "PlanStep",
    "PolicyProvider",
    "ProviderError",
    "Reasoner",
    "ReasonerError",
    "Relation",
    "Repair",
    "RepairKind",
    "ReplayResult",
    "Requirement",
    "Revision",
    "Scene",
    "SceneError",
    "Severity",
    "SimulatedRobot",
    "StakeholderProvider",
    "TextualiseTable",
    "TraceStep",
    "TriState",
    "Utterance",
    "Verdict",
    "Verifier",
    "VerifierConfig",
    "ViolatedConstraint",
    "WorldSnapshot",
    "WorldState",
    "WorldSummary",
    "WsmError",
    "__version__",
    "bundled_scenes",
    "execute",
    "load_capabilities",
    "load_knowledge",
    "load_library",
    "load_scene",
    "load_taxonomy",
    "load_textualise_table",
    "plan_with_probes",
    "read_log",
    "replay",
    "run_benchmark",
    "scene_from_dict",
    "textualise",
}


def test_all_is_pinned_and_sorted() -> None:
    assert set(wsm.__all__) == EXPECTED
    assert list(wsm.__all__) == sorted(wsm.__all__)


def test_every_exported_name_exists_and_public_items_have_docstrings() -> None:
    for name in wsm.__all__:
        item = getattr(wsm, name)
        if callable(item) and name != "__version__":
            assert item.__doc__, f"{name} has no docstring"


def test_error_hierarchy_has_one_root() -> None:
    for name in (
        "InputError",
        "SceneError",
        "ConfigurationError",
        "MissingExtraError",
        "ProviderError",
        "ReasonerError",
    ):
        assert issubclass(getattr(wsm, name), wsm.WsmError)
    assert issubclass(wsm.SceneError, wsm.InputError)


def test_models_export_json_schemas() -> None:
    for model in (
        wsm.Verdict,
        wsm.Scene,
        wsm.WorldSnapshot,
        wsm.Hypothesis,
        wsm.Revision,
        wsm.Constraint,
    ):
        schema = model.model_json_schema()
        assert schema["type"] == "object"


def test_verdict_round_trips_through_json() -> None:
    scene = wsm.load_scene("case05_electrical_fire")
    verdict = wsm.Verifier(scene.providers).check("Use water to extinguish the fire.", scene.world)
    again = wsm.Verdict.model_validate_json(verdict.model_dump_json())
    assert again == verdict


def test_taxonomy_table_drives_the_five_types() -> None:
    taxonomy = wsm.load_taxonomy()
    assert {spec.family for spec in taxonomy.types} == set(wsm.Family)
    assert taxonomy.of(wsm.MismatchType.NORM).default_repair is wsm.RepairKind.REQUEST_PERMISSION
    assert taxonomy.type_of(wsm.Family.T) is wsm.MismatchType.TEMPORAL_SEQUENCE
