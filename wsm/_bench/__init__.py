"""The benchmark: scenario files → perturbed trials → variants of one pipeline → scores.

Module order follows the data: ``_trials`` (scenarios and their perturbations), ``_variants``
(the configurations under test), ``_run`` (checks and metrics), ``_report`` (tables and plots).
"""

from ._report import render_markdown, render_text, save_plot
from ._run import (
    BenchmarkResult,
    CaseScore,
    TrialOutcome,
    VariantScore,
    run_benchmark,
    scenario_paths,
)
from ._trials import Scenario, Trial, load_scenarios, trials_of
from ._variants import ABLATIONS, VARIANTS, Variant

__all__ = [
    "ABLATIONS",
    "VARIANTS",
    "BenchmarkResult",
    "CaseScore",
    "Scenario",
    "Trial",
    "TrialOutcome",
    "Variant",
    "VariantScore",
    "load_scenarios",
    "render_markdown",
    "render_text",
    "run_benchmark",
    "save_plot",
    "scenario_paths",
    "trials_of",
]
