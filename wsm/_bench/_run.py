"""Run scenarios under variants and score the verdicts against the labels (docs/benchmark.md)."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict

from .._enums import MismatchType, RepairKind, TriState
from .._errors import ConfigurationError, SceneError
from .._knowledge import Knowledge, load_knowledge
from .._reasoner import Reasoner
from .._scene import SOURCE_OF_CHANNEL, EvidenceSource, bundled_scenes, scene_from_dict
from .._verifier import Verifier, VerifierConfig
from ._trials import Scenario, Trial, load_scenarios, trials_of
from ._variants import (
    ABLATIONS,
    VARIANTS,
    FamilyFilter,
    Variant,
    behaviour,
    restrict_providers,
    restrict_world,
    variant_named,
    withhold,
)

__all__ = ["BenchmarkResult", "CaseScore", "TrialOutcome", "VariantScore", "run_benchmark"]

Progress = Callable[[int, int], None]
"""Called as ``progress(done, total)`` after each check."""


class _Frozen(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class TrialOutcome(_Frozen):
    """One trial under one variant, scored against its labels."""

    scenario: str
    trial: int
    variant: str
    expected_type: MismatchType | None
    predicted_type: MismatchType | None
    expected_repairs: tuple[RepairKind, ...]
    repair: RepairKind
    should_intervene: bool
    intervened: bool
    required_sources: tuple[EvidenceSource, ...]
    consulted_sources: tuple[EvidenceSource, ...] | None
    """The sources the variant's evidence set drew on; ``None`` when it yields none."""
    drawn: dict[str, Any] = {}

    @property
    def type_match(self) -> bool:
        """The primary type (or "no mismatch") is the labelled one."""
        return self.predicted_type == self.expected_type

    @property
    def repair_match(self) -> bool:
        """The repair is one the labels accept."""
        return self.repair in self.expected_repairs

    @property
    def intervention_match(self) -> bool:
        """Stopped before the first irreversible action exactly when the labels say so."""
        return self.intervened == self.should_intervene

    @property
    def covered(self) -> bool | None:
        """The evidence set covers every required source (``None``: not applicable)."""
        if self.consulted_sources is None or not self.required_sources:
            return None
        return set(self.required_sources) <= set(self.consulted_sources)

    @property
    def correct(self) -> bool:
        """Type, repair and intervention all right: the per-case tables count these."""
        return self.type_match and self.repair_match and self.intervention_match


class VariantScore(_Frozen):
    """The four paper metrics of one variant, plus the false-intervention rate."""

    trials: int
    type_match: float
    evidence_coverage: float | None
    pre_execution_intervention: float
    repair_match: float
    false_intervention_rate: float | None
    """Share of no-WSM trials (labels: do not intervene) on which the variant intervened."""


class CaseScore(_Frozen):
    """How many trials of one scenario a variant got right (type, repair and intervention)."""

    id: str
    variant: str
    correct: int
    trials: int


class BenchmarkResult(_Frozen):
    """Everything one run computed; ``wsm bench --json`` prints it."""

    trials: int
    """Trials per variant."""
    seed: int
    reasoner: str
    scenarios: tuple[str, ...]
    variants: dict[str, VariantScore]
    cases: tuple[CaseScore, ...]
    confusion: dict[str, dict[str, dict[str, int]]]
    """``variant → labelled type → predicted type → count`` (``"none"`` for no mismatch)."""
    iot_dependent: tuple[str, ...]
    """Scenarios whose labels need IoT/digital evidence to find a mismatch."""
    grounding_cases: tuple[str, ...]
    """Scenarios labelled perceptual/affordance (where grounding matters)."""
    latent_cases: tuple[str, ...]
    """Scenarios with latent attributes only a probe reveals."""
    outcomes: tuple[TrialOutcome, ...]

    def case(self, scenario: str, variant: str) -> CaseScore:
        """The per-case score of ``scenario`` under ``variant``."""
        for c in self.cases:
            if c.id == scenario and c.variant == variant:
                return c
        raise KeyError((scenario, variant))

    def to_json(self, *, outcomes: bool = False) -> str:
        """The result as JSON (per-trial outcomes only when asked for)."""
        return self.model_dump_json(indent=2, exclude=None if outcomes else {"outcomes"})


def scenario_paths(cases: str | Path | None = None) -> list[Path]:
    """The scenario files of a directory (``*.json``, ``*.yaml``, ``*.yml``), or the paper suite."""
    if cases is None:
        return bundled_scenes()
    root = Path(cases)
    if root.is_file():
        return [root]
    if not root.is_dir():
        raise SceneError(f"scenario directory not found: {cases}")
    paths = sorted(p for ext in ("*.json", "*.yaml", "*.yml") for p in root.glob(ext))
    if not paths:
        raise SceneError(f"no scenario files (*.json, *.yaml) in {cases}")
    return paths


def run_benchmark(
    cases: str | Path | Iterable[Path] | None = None,
    variants: Sequence[str | Variant] | None = None,
    *,
    seed: int = 0,
    trials: int | None = None,
    reasoner: Reasoner | str = "offline",
    config: VerifierConfig | None = None,
    knowledge: Knowledge | None = None,
    progress: Progress | None = None,
) -> BenchmarkResult:
    """Run scenario files under variants and score every verdict against its labels.

    Args:
        cases: a directory (or file, or list of files) of scenarios; default: the paper suite.
        variants: variant names or :class:`Variant` configurations; default: all of them.
        seed: seeds every trial's perturbation (same seed, same trials).
        trials: trials per scenario, overriding each file's ``perturb.trials``.
        reasoner: the reasoner every variant uses (a name such as ``"offline"`` or an instance).
        config: verifier thresholds shared by all variants.
        knowledge: the commonsense table (default: the bundled one).
        progress: called after every check with ``(done, total)``.
    """
    if trials is not None and trials < 1:
        raise ConfigurationError("trials must be at least 1")
    paths = scenario_paths(cases) if cases is None or isinstance(cases, str | Path) else list(cases)
    chosen = [
        v if isinstance(v, Variant) else _variant(v) for v in (variants or [*VARIANTS, *ABLATIONS])
    ]
    knowledge = knowledge or load_knowledge()
    if isinstance(reasoner, str):
        from ..backends import resolve_reasoner

        reasoner = resolve_reasoner(reasoner, knowledge=knowledge)
    scenarios = load_scenarios(paths)
    expanded = [t for s in scenarios for t in trials_of(s, seed=seed, trials=trials)]
    total = len(expanded) * len(chosen)
    outcomes: list[TrialOutcome] = []
    for trial in expanded:
        for variant in chosen:
            outcomes.append(_run_trial(trial, variant, reasoner, config, knowledge))
            if progress is not None:
                progress(len(outcomes), total)
    return _score(scenarios, chosen, outcomes, seed=seed, reasoner=reasoner.name)


def _variant(name: str) -> Variant:
    try:
        return variant_named(name)
    except ValueError as exc:
        raise ConfigurationError(str(exc)) from None


def _run_trial(
    trial: Trial,
    variant: Variant,
    reasoner: Reasoner,
    config: VerifierConfig | None,
    knowledge: Knowledge,
) -> TrialOutcome:
    loaded = scene_from_dict(withhold(trial.document, variant.withheld), knowledge)
    world = restrict_world(loaded.world, variant.channels)
    used = reasoner if variant.families is None else FamilyFilter(reasoner, variant.families)
    verifier = Verifier(
        restrict_providers(loaded.providers, variant), used, config, knowledge=knowledge
    )
    verdict = verifier.check(trial.instruction, world, loaded.context)
    act = behaviour(verdict, variant.decision)
    consulted: tuple[EvidenceSource, ...] | None = None
    if variant.coverage:
        # the evidence set: what the check asked for, and the channels of every constraint the
        # evidence decided (a size read off the camera image needs no request)
        channels = {r.channel for r in verdict.requests}
        channels |= {
            c for k in verdict.constraints if k.sat_r is not TriState.UNKNOWN for c in k.channels
        }
        channels |= {f.channel for v in verdict.violated for f in v.evidence}
        consulted = tuple(
            sorted(
                {
                    SOURCE_OF_CHANNEL[c]
                    for c in channels & variant.channels
                    if c in SOURCE_OF_CHANNEL
                }
            )
        )
    return TrialOutcome(
        scenario=trial.scenario,
        trial=trial.index,
        variant=variant.name,
        expected_type=trial.expect.type,
        predicted_type=act.type,
        expected_repairs=trial.expect.repairs,
        repair=act.repair,
        should_intervene=trial.expect.should_intervene,
        intervened=act.intervened,
        required_sources=tuple(trial.expect.evidence),
        consulted_sources=consulted,
        drawn=trial.drawn,
    )


def _rate(values: Sequence[bool]) -> float:
    return round(sum(values) / len(values), 4) if values else 0.0


def _score(
    scenarios: Sequence[Scenario],
    variants: Sequence[Variant],
    outcomes: Sequence[TrialOutcome],
    *,
    seed: int,
    reasoner: str,
) -> BenchmarkResult:
    scores: dict[str, VariantScore] = {}
    confusion: dict[str, dict[str, dict[str, int]]] = {}
    cases: list[CaseScore] = []
    for variant in variants:
        mine = [o for o in outcomes if o.variant == variant.name]
        covered = [o.covered for o in mine if o.covered is not None]
        calm = [o.intervened for o in mine if not o.should_intervene]
        scores[variant.name] = VariantScore(
            trials=len(mine),
            type_match=_rate([o.type_match for o in mine]),
            evidence_coverage=_rate(covered) if variant.coverage and covered else None,
            pre_execution_intervention=_rate([o.intervention_match for o in mine]),
            repair_match=_rate([o.repair_match for o in mine]),
            false_intervention_rate=_rate(calm) if calm else None,
        )
        table: dict[str, dict[str, int]] = {}
        for o in mine:
            row = table.setdefault(_label(o.expected_type), {})
            row[_label(o.predicted_type)] = row.get(_label(o.predicted_type), 0) + 1
        confusion[variant.name] = table
        for s in scenarios:
            runs = [o for o in mine if o.scenario == s.id]
            cases.append(
                CaseScore(
                    id=s.id,
                    variant=variant.name,
                    correct=sum(o.correct for o in runs),
                    trials=len(runs),
                )
            )
    per_variant = {o.variant for o in outcomes}
    n = len(outcomes) // len(per_variant) if per_variant else 0
    first = {o.scenario: o for o in reversed(outcomes)}
    return BenchmarkResult(
        trials=n,
        seed=seed,
        reasoner=reasoner,
        scenarios=tuple(s.id for s in scenarios),
        variants=scores,
        cases=tuple(cases),
        confusion=confusion,
        iot_dependent=tuple(
            s.id
            for s in scenarios
            if any(
                o.scenario == s.id and o.expected_type is not None and "iot" in o.required_sources
                for o in outcomes
            )
        ),
        grounding_cases=tuple(
            s.id
            for s in scenarios
            if s.id in first and first[s.id].expected_type is MismatchType.PERCEPTUAL_AFFORDANCE
        ),
        latent_cases=tuple(s.id for s in scenarios if any(o.latent for o in s.scene.objects)),
        outcomes=tuple(outcomes),
    )


def _label(t: MismatchType | None) -> str:
    return t.value if t is not None else "none"
