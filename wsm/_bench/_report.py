"""A benchmark result as text tables, a Markdown report and a bar chart."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from .._errors import MissingExtraError
from ._run import BenchmarkResult

__all__ = ["render_markdown", "render_text", "save_plot"]

# The paper's order: baselines first, the full system last.
_ORDER = ("post-hoc", "affordance", "llm-only", "llm-hypothesize", "no-iot", "full")
_METRICS = (
    ("type_match", "type"),
    ("evidence_coverage", "evidence"),
    ("pre_execution_intervention", "pre-exec"),
    ("repair_match", "repair"),
    ("false_intervention_rate", "false int."),
)


def _ordered(result: BenchmarkResult, names: Sequence[str] | None = None) -> list[str]:
    present = list(result.variants)
    paper = [n for n in _ORDER if n in present]
    rest = [n for n in present if n not in paper]
    chosen = paper + rest
    return [n for n in chosen if names is None or n in names]


def _cell(value: float | None) -> str:
    return "N/A" if value is None else f"{value:.2f}"


def _grid(header: Sequence[str], rows: Sequence[Sequence[str]], markdown: bool) -> list[str]:
    if markdown:
        lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        return lines
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows, strict=True)]
    fmt = "  ".join(f"{{:<{w}}}" if i == 0 else f"{{:>{w}}}" for i, w in enumerate(widths))
    return [fmt.format(*header), *(fmt.format(*r) for r in rows)]


def _tables(result: BenchmarkResult, markdown: bool) -> list[tuple[str, list[str]]]:
    out: list[tuple[str, list[str]]] = []
    main = [n for n in _ordered(result) if n in _ORDER]
    if main:
        rows = [
            [n, *(_cell(getattr(result.variants[n], key)) for key, _ in _METRICS)] for n in main
        ]
        out.append(
            (
                f"Variants ({result.trials} trials each; share matching the labels; "
                "false int. = share of no-WSM trials interrupted)",
                _grid(["variant", *(label for _, label in _METRICS)], rows, markdown),
            )
        )
    names = _ordered(result)
    rows = [
        [s, *(f"{result.case(s, n).correct}/{result.case(s, n).trials}" for n in names)]
        for s in result.scenarios
    ]
    out.append(
        (
            "Per case (trials right on type, repair and intervention)",
            _grid(["case", *names], rows, markdown),
        )
    )
    for title, cases, columns in (
        ("IoT ablation (IoT-dependent cases)", result.iot_dependent, ("full", "no-iot")),
        (
            "Grounding ablation (perceptual/affordance cases)",
            result.grounding_cases,
            ("full", "no-independent", "no-relative", "no-relations"),
        ),
        (
            "Refinement ablation (cases with latent state)",
            result.latent_cases,
            ("full", "no-probes"),
        ),
    ):
        cols = [c for c in columns if c in result.variants]
        if len(cols) < 2 or not cases:
            continue
        rows = [
            [s, *(f"{result.case(s, c).correct}/{result.case(s, c).trials}" for c in cols)]
            for s in cases
        ]
        totals = [sum(result.case(s, c).correct for s in cases) for c in cols]
        counts = [sum(result.case(s, c).trials for s in cases) for c in cols]
        rows.append(["total", *(f"{t}/{n}" for t, n in zip(totals, counts, strict=True))])
        out.append((title, _grid(["case", *cols], rows, markdown)))
    if "full" in result.confusion:
        table = result.confusion["full"]
        labels = sorted({k for row in table.values() for k in row} | set(table))
        rows = [[e, *(str(table.get(e, {}).get(p, 0)) for p in labels)] for e in labels]
        out.append(
            (
                "Confusion matrix of types, full (rows: labelled, columns: predicted)",
                _grid(["labelled \\ predicted", *labels], rows, markdown),
            )
        )
    return out


def render_text(result: BenchmarkResult) -> str:
    """The tables ``wsm bench`` prints."""
    lines = [
        f"wsm bench: {len(result.scenarios)} scenarios, {result.trials} trials per variant, "
        f"seed {result.seed}, reasoner {result.reasoner}"
    ]
    for title, grid in _tables(result, markdown=False):
        lines += ["", title, *grid]
    return "\n".join(lines) + "\n"


def render_markdown(result: BenchmarkResult) -> str:
    """The same tables as a Markdown report."""
    lines = [
        "# wsm bench report",
        "",
        f"{len(result.scenarios)} scenarios, {result.trials} trials per variant, seed "
        f"{result.seed}, reasoner `{result.reasoner}`. Metrics: docs/benchmark.md.",
    ]
    for title, grid in _tables(result, markdown=True):
        lines += ["", f"## {title}", "", *grid]
    return "\n".join(lines) + "\n"


def save_plot(result: BenchmarkResult, path: str | Path) -> None:
    """A grouped bar chart of the variant table (needs the ``plot`` extra: matplotlib)."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise MissingExtraError("matplotlib", "plot") from None
    names = [n for n in _ordered(result) if n in _ORDER] or _ordered(result)
    metrics = _METRICS[:4]
    fig, ax = plt.subplots(figsize=(9, 4))
    width = 0.8 / len(metrics)
    for i, (key, label) in enumerate(metrics):
        values = [getattr(result.variants[n], key) or 0.0 for n in names]
        ax.bar([x + i * width for x in range(len(names))], values, width, label=label)
    ax.set_xticks([x + width * (len(metrics) - 1) / 2 for x in range(len(names))], names)
    ax.set_ylim(0, 1)
    ax.set_ylabel("share of trials")
    ax.set_title(f"wsm bench ({result.trials} trials per variant, reasoner {result.reasoner})")
    ax.legend(loc="upper left", fontsize="small")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
