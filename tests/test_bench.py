"""The scenario format and ``wsm bench``: trials, variants, metrics, tables and the paper's goal."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import jsonschema
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wsm
from wsm._bench import (
    ABLATIONS,
    VARIANTS,
    BenchmarkResult,
    load_scenarios,
    render_markdown,
    render_text,
    run_benchmark,
    trials_of,
)
from wsm._bench._variants import withhold
from wsm._scene import bundled_scenes, scene_schema
from wsm.cli import EXIT_BAD_INPUT, EXIT_PROCEED, main

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "examples" / "scenes"


@cache
def paper() -> BenchmarkResult:
    """The default run: the paper suite, every variant, seed 0 (computed once per session)."""
    return run_benchmark()


def _scenario(name: str) -> wsm._bench.Scenario:
    return load_scenarios([SCENES / f"{name}.json"])[0]


def _write(tmp_path: Path, name: str, document: dict[str, object]) -> Path:
    path = tmp_path / f"{name}.json"
    path.write_text(json.dumps(document), encoding="utf-8")
    return path


# --------------------------------------------------------------------------- the format


def test_shipped_schema_is_the_models_schema() -> None:
    shipped = json.loads((ROOT / "wsm" / "data" / "scene.schema.json").read_text())
    assert shipped == scene_schema()
    assert json.loads((ROOT / "docs" / "scene.schema.json").read_text()) == shipped
    jsonschema.Draft202012Validator.check_schema(shipped)


@pytest.mark.parametrize("path", bundled_scenes(), ids=lambda p: p.stem)
def test_every_bundled_scenario_validates_against_the_schema(path: Path) -> None:
    validator = jsonschema.Draft202012Validator(scene_schema())
    assert not list(validator.iter_errors(json.loads(path.read_text())))


def test_the_suite_has_labels_and_perturbations_for_every_scenario() -> None:
    scenarios = load_scenarios(bundled_scenes())
    assert len(scenarios) >= 19
    for s in scenarios:
        assert s.scene.perturb is not None and s.scene.perturb.trials == 5, s.id
        assert s.labels.evidence, s.id
    cases = [s for s in scenarios if s.id.startswith("case")]
    assert len(cases) == 10 and sum(len(trials_of(s, seed=0)) for s in cases) == 50
    calm = [s for s in scenarios if s.labels.type is None]
    assert len(calm) >= 6  # no-WSM twins: a system that always objects scores badly


def test_objects_may_be_given_by_name_only() -> None:
    loaded = wsm.scene_from_dict({"objects": ["Fork", "Microwave", "Fork"]})
    ids = sorted(e.id for e in loaded.world.entities() if e.kind != "robot")
    assert ids == ["fork", "fork_2", "microwave"]
    assert loaded.world.entity("microwave").name == "Microwave"  # type: ignore[union-attr]


@pytest.mark.parametrize(
    ("perturb", "message"),
    [
        ({"noise": {"toy.weight": 1.0}}, "perturb.noise.toy.weight: the scene states no attribute"),
        ({"noise": {"toy": 1.0}}, "must be 'entity.attribute'"),
        ({"initial": [{"entity": "lamp", "attribute": "power", "values": ["on"]}]}, "of 'lamp'"),
        (
            {"hidden": {"entity": "toy", "attribute": "size_cm", "outcomes": []}},
            "perturb.hidden.outcomes",
        ),
        (
            {
                "hidden": {
                    "entity": "toy",
                    "attribute": "size_cm",
                    "outcomes": [{"value": 1, "range": [0, 2], "expect": {}}],
                }
            },
            "exactly one of value or range",
        ),
        ({"trials": 0}, "perturb.trials"),
    ],
)
def test_bad_perturbations_are_one_line_scene_errors(perturb: object, message: str) -> None:
    doc = {"objects": [{"id": "toy", "attributes": {"size_cm": 5}}], "perturb": perturb}
    with pytest.raises(wsm.SceneError) as err:
        wsm.scene_from_dict(doc)
    assert message in str(err.value)
    assert "\n" not in str(err.value)


def test_a_scenario_needs_an_instruction_and_labels(tmp_path: Path) -> None:
    no_labels = _write(tmp_path, "a", {"instruction": "Turn off the light."})
    with pytest.raises(wsm.SceneError, match="needs expect labels"):
        load_scenarios([no_labels])
    no_instruction = _write(tmp_path, "b", {"expect": {"type": None}})
    with pytest.raises(wsm.SceneError, match="needs an instruction"):
        load_scenarios([no_instruction])


def test_wsm_check_reads_scenario_files_unchanged() -> None:
    # one format: a benchmark scenario is a scene file
    assert main(["check", "--scene", str(SCENES / "scene_d_random_level.json")]) in (0, 1)


# --------------------------------------------------------------------------- trials


def test_trials_are_reproducible_per_seed_and_differ_across_seeds() -> None:
    s = _scenario("case01_toy_cup")
    first = trials_of(s, seed=7)
    assert [t.document for t in first] == [t.document for t in trials_of(s, seed=7)]
    other = trials_of(s, seed=8)
    assert [t.document for t in first] != [t.document for t in other]
    poses = {json.dumps(t.document["objects"][1]["attributes"]["pose"]) for t in first}
    assert len(poses) == len(first)  # every trial jittered


def test_a_trial_does_not_depend_on_how_many_trials_run() -> None:
    s = _scenario("scene_d_random_level")
    assert trials_of(s, seed=3, trials=2) == trials_of(s, seed=3, trials=6)[:2]


def test_hidden_state_draws_carry_their_own_labels() -> None:
    s = _scenario("scene_d_random_level")
    draws = trials_of(s, seed=0, trials=40)
    for t in draws:
        level = t.drawn["cup.fill_level"]
        empty = level <= 0.08
        assert (t.expect.type is wsm.MismatchType.INSTRUCTION_LOGIC) is empty
        assert t.expect.should_intervene is empty
    assert {t.expect.type for t in draws} == {None, wsm.MismatchType.INSTRUCTION_LOGIC}


def test_a_drawn_value_is_the_same_wherever_the_scene_states_it() -> None:
    # the cup's latent level (for the weighing probe) and the smart coaster's record agree
    for t in trials_of(_scenario("case06_opaque_cup_empty"), seed=1):
        cup = next(o for o in t.document["objects"] if o["id"] == "cup")
        record = next(r for r in t.document["records"] if r["attribute"] == "fill_level")
        assert cup["latent"]["fill_level"]["value"] == record["value"] == t.drawn["cup.fill_level"]
        assert 0.0 <= record["value"] <= 0.08


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(min_value=0, max_value=10**6), n=st.integers(min_value=1, max_value=4))
def test_noise_stays_near_the_stated_value(seed: int, n: int) -> None:
    s = _scenario("case01_toy_cup")
    for t in trials_of(s, seed=seed, trials=n):
        toy = next(o for o in t.document["objects"] if o["id"] == "toy")
        assert abs(toy["attributes"]["size_cm"] - 7.2) < 0.15 * 6
        assert "perturb" not in t.document


# --------------------------------------------------------------------------- variants


def test_withholding_removes_only_what_the_ablation_names() -> None:
    doc = _scenario("case01_toy_cup").document
    relative = withhold(doc, frozenset({"relative"}))
    toy = next(o for o in relative["objects"] if o["id"] == "toy")
    assert "size_cm" not in toy["attributes"] and "color" in toy["attributes"]
    assert "pose" in toy["attributes"]
    independent = withhold(doc, frozenset({"independent"}))
    cup = next(o for o in independent["objects"] if o["id"] == "cup")
    assert cup["attributes"].keys() == {"opening_cm", "pose"}
    placed = withhold(doc, frozenset({"relations"}))
    assert all("located_in" not in o for o in placed["objects"])
    assert doc["objects"][1]["located_in"] == "table"  # the original is untouched


def test_every_variant_runs_the_same_scenarios_and_trials() -> None:
    result = paper()
    assert set(result.variants) == {v.name for v in (*VARIANTS, *ABLATIONS)}
    assert {score.trials for score in result.variants.values()} == {result.trials}
    assert result.trials == sum(len(trials_of(s, seed=0)) for s in load_scenarios(bundled_scenes()))


def test_variants_without_an_evidence_set_report_no_coverage() -> None:
    result = paper()
    assert result.variants["llm-only"].evidence_coverage is None
    assert result.variants["post-hoc"].evidence_coverage is None
    assert result.variants["full"].evidence_coverage is not None


def test_post_hoc_stops_beforehand_only_on_an_explicit_objection() -> None:
    result = paper()
    stopped = {o.scenario for o in result.outcomes if o.variant == "post-hoc" and o.intervened}
    assert stopped  # the child's "Keep it on!" is heard before acting
    for o in result.outcomes:
        if o.variant == "post-hoc" and o.scenario in stopped:
            assert o.expected_type is wsm.MismatchType.MULTI_USER


def test_digital_evidence_decides_the_iot_dependent_cases() -> None:
    result = paper()
    assert "case03_light_off" in result.iot_dependent
    assert result.case("case03_light_off", "no-iot").correct == 0
    assert result.case("case03_light_off", "full").correct == 5


def test_grounding_and_refinement_ablations_hurt_where_the_paper_says() -> None:
    result = paper()
    assert result.case("case01_toy_cup", "no-relative").correct == 0
    assert result.case("case02_holed_container", "no-independent").correct < 5
    assert result.case("case01_toy_cup", "no-relations").correct == 5
    assert (
        result.case("scene_d_random_level", "no-probes").correct
        < result.case("scene_d_random_level", "full").correct
    )


def test_unknown_variant_is_a_configuration_error() -> None:
    with pytest.raises(
        wsm.ConfigurationError, match="unknown variant 'fulll'; did you mean 'full'"
    ):
        run_benchmark(variants=["fulll"])


# --------------------------------------------------------------------------- the goal


def test_full_meets_the_goal_on_the_paper_suite() -> None:
    full = paper().variants["full"]
    assert full.type_match >= 0.95
    assert full.evidence_coverage is not None and full.evidence_coverage >= 0.95
    assert full.pre_execution_intervention >= 0.95
    assert full.repair_match >= 0.95
    assert full.false_intervention_rate == 0.0  # no false intervention on the no-WSM twins


def _mean(score: wsm._bench.VariantScore) -> float:
    values = [
        score.type_match,
        score.pre_execution_intervention,
        score.repair_match,
        *([score.evidence_coverage] if score.evidence_coverage is not None else []),
    ]
    return sum(values) / len(values)


@pytest.mark.parametrize("name", [v.name for v in (*VARIANTS, *ABLATIONS) if v.name != "full"])
def test_full_beats_every_baseline_and_ablation(name: str) -> None:
    result = paper()
    full, other = result.variants["full"], result.variants[name]
    for metric in ("type_match", "pre_execution_intervention", "repair_match"):
        assert getattr(full, metric) >= getattr(other, metric), metric
    if name == "no-relations":
        # the paper found removing inter-object relations costs nothing; so do we
        assert _mean(full) >= _mean(other)
    else:
        assert _mean(full) > _mean(other)


def test_confusion_matrix_counts_every_trial() -> None:
    result = paper()
    for variant, table in result.confusion.items():
        assert sum(sum(row.values()) for row in table.values()) == result.variants[variant].trials


# --------------------------------------------------------------------------- any scenario set


def test_cases_directory_runs_yaml_and_json_scenarios(tmp_path: Path) -> None:
    (tmp_path / "lamp.yaml").write_text(
        "instruction: Turn off the lamp.\n"
        "devices:\n"
        "  - {id: lamp, category: lamp, state: {power: 'on'}, operations: [turn_off]}\n"
        "expect: {type: null, repair: proceed, evidence: [iot]}\n"
        "perturb: {trials: 3}\n",
        encoding="utf-8",
    )
    _write(
        tmp_path,
        "lamp_off",
        {
            "instruction": "Turn off the lamp.",
            "devices": [
                {"id": "lamp", "category": "lamp", "state": {"power": "off"}, "operations": []}
            ],
            "expect": {"type": "TemporalSequence", "repair": "inform_no_action"},
        },
    )
    result = run_benchmark(tmp_path, ["full", "no-iot"])
    assert result.scenarios == ("lamp", "lamp_off")
    assert result.case("lamp", "full").trials == 3 and result.case("lamp_off", "full").trials == 1
    assert result.case("lamp", "full").correct == 3
    assert result.case("lamp_off", "full").correct == 1
    assert result.case("lamp_off", "no-iot").correct == 0


def test_empty_or_missing_cases_directory_is_a_scene_error(tmp_path: Path) -> None:
    with pytest.raises(wsm.SceneError, match="no scenario files"):
        run_benchmark(tmp_path)
    with pytest.raises(wsm.SceneError, match="not found"):
        run_benchmark(tmp_path / "nope")


# --------------------------------------------------------------------------- the command


def test_bench_json_has_the_documented_shape(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(
        ["bench", "--json", "--quiet", "--variant", "full", "--variant", "no-iot", "--trials", "2"]
    )
    assert code == EXIT_PROCEED
    data = json.loads(capsys.readouterr().out)
    assert isinstance(data["trials"], int) and data["trials"] == 2 * len(bundled_scenes())
    assert set(data["variants"]) == {"full", "no-iot"}
    for score in data["variants"].values():
        assert {
            "type_match",
            "evidence_coverage",
            "pre_execution_intervention",
            "repair_match",
        } <= set(score)
    case = data["cases"][0]
    assert set(case) == {"id", "variant", "correct", "trials"}


def test_bench_prints_progress_on_stderr_and_tables_on_stdout(
    capsys: pytest.CaptureFixture[str],
) -> None:
    assert main(["bench", "--variant", "full", "--variant", "no-iot", "--trials", "1"]) == 0
    captured = capsys.readouterr()
    assert "wsm bench [" in captured.err and "IoT ablation" in captured.out
    assert "IoT ablation" not in captured.err


def test_bench_writes_report_and_plot(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    report, plot = tmp_path / "r.md", tmp_path / "p.png"
    args = ["bench", "--quiet", "--trials", "1", "--report", str(report), "--plot", str(plot)]
    assert main(args) == EXIT_PROCEED
    assert report.read_text().startswith("# wsm bench report")
    assert "| full |" in report.read_text()
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize(
    "args",
    [["--variant", "nope"], ["--trials", "0"], ["--cases", "/nonexistent/dir"]],
)
def test_bench_bad_arguments_exit_2(args: list[str], capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", "--quiet", *args]) == EXIT_BAD_INPUT
    assert "wsm: error:" in capsys.readouterr().err


def test_text_and_markdown_show_the_same_numbers() -> None:
    result = paper()
    text, md = render_text(result), render_markdown(result)
    full = result.variants["full"]
    row = f"{full.type_match:.2f}"
    assert row in text and row in md
    assert "Confusion matrix" in text and "Refinement ablation" in md


def test_readme_shows_the_table_bench_prints_today() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    table = render_text(paper()).split("\n\n")[1]  # the variant table
    assert table.strip() in readme


def test_the_documented_scenario_loads_and_runs() -> None:
    import re

    text = (ROOT / "docs" / "benchmark.md").read_text(encoding="utf-8")
    document = json.loads(re.findall(r"```json\n(.*?)```", text, flags=re.S)[0])
    wsm.scene_from_dict(document)
    trials = trials_of(
        wsm._bench.Scenario("doc", wsm.Scene.model_validate(document), document), seed=0
    )
    assert len(trials) == 5
