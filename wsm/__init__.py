"""wsm: check, before a robot acts, whether an instruction rests on assumptions the world does not
support, and what to do instead.

    >>> import wsm
    >>> scene = wsm.load_scene("case01_toy_cup")
    >>> verdict = wsm.Verifier(scene.providers).check("Put the toy into the cup.", scene.world)
    >>> verdict.primary_type, verdict.repair.kind
    (<MismatchType.PERCEPTUAL_AFFORDANCE: 'PerceptualAffordance'>, <RepairKind.CLARIFY: 'clarify'>)
"""

from __future__ import annotations

from ._bench import BenchmarkResult, run_benchmark
from ._discrepancy import DeltaWeights
from ._enums import (
    AssumptionKind,
    Channel,
    DeltaComponent,
    Family,
    MismatchType,
    RepairKind,
    Severity,
    TriState,
)
from ._errors import (
    ConfigurationError,
    InputError,
    MissingExtraError,
    ProviderError,
    ReasonerError,
    SceneError,
    WsmError,
)
from ._evidence import (
    CueProvider,
    EvidenceProvider,
    ExecutionProvider,
    IoTProvider,
    PerceptionProvider,
    PolicyProvider,
    StakeholderProvider,
)
from ._execution import (
    ActionOutcome,
    Assessment,
    ExecutionResult,
    Executor,
    SimulatedRobot,
    execute,
)
from ._knowledge import Knowledge, load_knowledge
from ._log import InteractionLog, LogRecord, ReplayResult, read_log, replay
from ._model import (
    ActionFrame,
    Assumption,
    Belief,
    Constraint,
    Correction,
    Cue,
    DeltaScore,
    Entity,
    Evidence,
    EvidenceRequest,
    Fact,
    HumanState,
    Hypothesis,
    InteractionContext,
    Relation,
    Repair,
    Revision,
    TraceStep,
    Utterance,
    Verdict,
    ViolatedConstraint,
)
from ._offline._library import ActionLibrary, load_library
from ._offline._reasoner import OfflineReasoner
from ._planning import (
    Capabilities,
    Capability,
    Plan,
    PlanStep,
    Requirement,
    load_capabilities,
    plan_with_probes,
)
from ._reasoner import Reasoner, WorldSummary
from ._scene import LoadedScene, Scene, bundled_scenes, load_scene, scene_from_dict
from ._textualise import TextualiseTable, load_textualise_table, textualise
from ._verifier import Verifier, VerifierConfig
from ._world import WorldSnapshot, WorldState
from .taxonomy import load_taxonomy

__version__ = "0.1.0"

__all__ = [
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
]
