"""wsm: check, before a robot acts, whether an instruction rests on assumptions the world does not
support, and what to do instead.

    >>> import wsm
    >>> scene = wsm.load_scene("case01_toy_cup")
    >>> verdict = wsm.Verifier(scene.providers).check("Put the toy into the cup.", scene.world)
    >>> verdict.primary_type, verdict.repair.kind
    (<MismatchType.PERCEPTUAL_AFFORDANCE: 'PerceptualAffordance'>, <RepairKind.CLARIFY: 'clarify'>)
"""

from __future__ import annotations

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
from ._knowledge import Knowledge, load_knowledge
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
from ._reasoner import Reasoner, WorldSummary
from ._scene import LoadedScene, Scene, bundled_scenes, load_scene, scene_from_dict
from ._verifier import Verifier, VerifierConfig
from ._world import WorldSnapshot, WorldState
from .taxonomy import load_taxonomy

__version__ = "0.1.0"

__all__ = [
    "ActionFrame",
    "ActionLibrary",
    "Assumption",
    "AssumptionKind",
    "Belief",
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
    "Fact",
    "Family",
    "HumanState",
    "Hypothesis",
    "InputError",
    "InteractionContext",
    "IoTProvider",
    "Knowledge",
    "LoadedScene",
    "MismatchType",
    "MissingExtraError",
    "OfflineReasoner",
    "PerceptionProvider",
    "PolicyProvider",
    "ProviderError",
    "Reasoner",
    "ReasonerError",
    "Relation",
    "Repair",
    "RepairKind",
    "Revision",
    "Scene",
    "SceneError",
    "Severity",
    "StakeholderProvider",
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
    "load_knowledge",
    "load_library",
    "load_scene",
    "load_taxonomy",
    "scene_from_dict",
]
