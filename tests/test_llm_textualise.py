"""Sensor textualisation: readings become short descriptors in the reasoner's world summary."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import wsm
from wsm import TextualiseTable, load_textualise_table, textualise


def _fact(attribute: str, value: object, **kw: object) -> wsm.Fact:
    values: dict[str, object] = {
        "entity": "cup",
        "attribute": attribute,
        "value": value,
        "channel": wsm.Channel.IOT,
        "source": "smart_coaster/table",
    }
    values.update(kw)
    return wsm.Fact.model_validate(values)


@pytest.mark.parametrize(
    ("attribute", "value", "expected"),
    [
        ("fill_level", 0.04, "cup fill level 4 % (nearly empty)"),
        ("fill_level", 0.8, "cup fill level 80 % (enough for a drink)"),
        ("temperature_c", 68, "cup temperature 68 °C (hot, unsafe to touch)"),
        ("temperature_c", 4.5, "cup temperature 4.5 °C (cold)"),
        ("weight_g", 2, "cup weighs 2 g (empty or almost weightless)"),
        ("grip_force", 31.5, "cup grip force 31.5 N (strong force)"),
        ("wrist_torque_nm", 1.25, "cup wrist torque 1.25 N·m"),
        ("power_w", 1450, "cup drawing 1450 W (live load)"),
        ("rain_probability", 0.7, "cup rain probability 70 % (likely)"),
        ("aqi", 162, "cup air quality 162 AQI (unhealthy)"),
        ("opening_cm", 4.5, "cup opening 4.5 cm"),
    ],
)
def test_templates_word_readings_with_units_and_bands(
    attribute: str, value: float, expected: str
) -> None:
    line = load_textualise_table().describe(_fact(attribute, value))
    assert line.startswith(expected + " [")
    assert f"cup.{attribute}" in line  # the raw key stays, so a model can cite it


def test_age_and_confidence_are_stated() -> None:
    table = load_textualise_table()
    old = _fact("fill_level", 0.5, timestamp=1000.0, confidence=0.6)
    assert "[cup.fill_level; iot:smart_coaster/table; 5 min old; confidence 0.60]" in (
        table.describe(old, now=1300.0)
    )
    fresh = _fact("fill_level", 0.5, timestamp=1000.0)
    assert "; fresh]" in table.describe(fresh, now=1001.0)
    assert "old" not in table.describe(fresh)  # no clock given: no age


def test_non_numbers_and_unknown_attributes_are_left_out() -> None:
    facts = [
        _fact("power", "on"),
        _fact("opaque", True),
        _fact("colour_code", 7),
        _fact("fill_level", None, absent=True),
    ]
    assert textualise(facts) == []


def test_the_table_is_extensible_as_data() -> None:
    table = load_textualise_table().extend(
        [
            {
                "name": "radiation",
                "suffixes": ["_usv"],
                "unit": "µSv/h",
                "text": "{label} dose {value} {unit}",
            }
        ]
    )
    line = table.describe(_fact("dose_usv", 0.12), label="the vial")
    assert line.startswith("the vial dose 0.12 µSv/h [")
    with pytest.raises(wsm.ConfigurationError, match="invalid textualise table"):
        TextualiseTable.from_dict({"templates": [{"name": "x"}]})


def test_the_world_summary_carries_the_readings() -> None:
    world = wsm.WorldState([wsm.Entity(id="cup", category="cup", name="blue cup")])
    world.observe(_fact("fill_level", 0.04, timestamp=10.0))
    sections = wsm.WorldSummary(world, now=12.0).sections()
    assert sections["readings"] == [
        "blue cup fill level 4 % (nearly empty) [cup.fill_level; iot:smart_coaster/table; fresh]"
    ]
    assert sections["entities"] == ["cup (object, cup, 'blue cup')"]
    assert "Sensor readings in words: blue cup fill level 4 %" in wsm.WorldSummary(world).text()


@settings(max_examples=60, deadline=None)
@given(
    attribute=st.sampled_from(
        ["fill_level", "temperature_c", "weight_g", "force", "power_w", "aqi", "x_cm", "other"]
    ),
    value=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(), st.booleans()),
)
def test_describing_any_value_never_fails_and_never_invents_a_number(
    attribute: str, value: float
) -> None:
    fact = wsm.Fact.model_construct(
        entity="e",
        attribute=attribute,
        value=value,
        channel=wsm.Channel.PERCEPTION,
        source="s",
        timestamp=0.0,
        confidence=1.0,
        default=False,
        absent=False,
        stale=False,
    )
    table = load_textualise_table()
    line = table.describe(fact)
    found = table.template_for(attribute)
    scale = found[0].scale if found else 1.0
    if isinstance(value, bool) or not math.isfinite(value * scale) or found is None:
        assert line == ""
    else:
        assert line.startswith("e ")
        assert line.endswith("[e." + attribute + "; perception:s]")
