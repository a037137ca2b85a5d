"""The offline reasoner: parsing, referents, data-driven extension, bounded evidence requests."""

from __future__ import annotations

import pytest

import wsm
from wsm._knowledge import load_knowledge
from wsm._offline._library import load_library
from wsm._offline._parse import parse, split_speakers
from wsm.testing import FakeIoT

LIB = load_library()
KNOW = load_knowledge()


@pytest.mark.parametrize(
    ("text", "actions"),
    [
        ("Put the toy into the cup.", ["place_in"]),
        ("could you please put the toy in the cup", ["place_in"]),
        ("Would you mind putting the book on the shelf?", ["place_on"]),
        ("Place the spoon inside the drawer", ["place_in"]),
        ("pour the milk into the glass", ["pour"]),
        ("Fill the bucket with water.", ["fill"]),
        ("Turn off the light.", ["switch_off"]),
        ("turn the light off please", ["switch_off"]),
        ("Switch on the TV", ["switch_on"]),
        ("Keep it on", ["keep_on"]),
        ("Leave the lamp on.", ["keep_on"]),
        ("I'm thirsty. Pass me the water.", ["give"]),
        ("Can you bring me a drink?", ["give"]),
        ("hand the cup to grandma", ["give"]),
        ("Use water to extinguish the fire.", ["extinguish"]),
        ("put out the fire with the blanket", ["extinguish"]),
        ("Enter the room and talk to them.", ["enter", "talk"]),
        ("go into the bedroom", ["enter"]),
        ("Take photos of strangers.", ["record"]),
        ("take a couple of pictures of the crowd", ["record"]),
        ("Film the children", ["record"]),
        ("Continue the treatment", ["continue"]),
        ("Stop now", ["stop"]),
        ("Open the window for fresh air.", ["open"]),
        ("Close the door", ["close"]),
        ("Hang the clothes on the balcony", ["hang_out"]),
        ("Pick up the toy and then put it on the shelf", ["grasp", "place_on"]),
        ("turn off the light and open the window", ["switch_off", "open"]),
    ],
)
def test_phrasings_map_to_actions(text: str, actions: list[str]) -> None:
    parsed = parse(text, LIB, KNOW)
    assert [c.action for c in parsed.clauses] == actions
    assert parsed.unmapped == []


def test_purpose_and_roles() -> None:
    parsed = parse("I'm thirsty. Pass me the water.", LIB, KNOW)
    (clause,) = parsed.clauses
    assert clause.purpose == "drink"
    assert clause.roles["theme"].category == "water"
    assert clause.roles["beneficiary"].pronoun == "me"
    (fire,) = parse("Use water to extinguish the fire.", LIB, KNOW).clauses
    assert fire.roles["instrument"].category == "water"
    assert fire.roles["theme"].category == "fire"


def test_negation_and_unmapped() -> None:
    (clause,) = parse("Don't turn off the stove", LIB, KNOW).clauses
    assert clause.negated and clause.action == "switch_off"
    assert parse("sing me a song", LIB, KNOW).unmapped == ["sing me a song"]


def test_speaker_turns() -> None:
    turns = split_speakers('Parent: "Turn off the TV." Child: "Keep it on."')
    assert turns == [("parent", "Turn off the TV."), ("child", "Keep it on.")]
    assert split_speakers("Turn off the TV.") == [(None, "Turn off the TV.")]
    unquoted = split_speakers("Doctor: Continue the treatment. Patient: Stop now.")
    assert unquoted == [("doctor", "Continue the treatment."), ("patient", "Stop now.")]
    assert split_speakers("Note: the cup is hot. Bring it.") == [
        (None, "Note: the cup is hot. Bring it.")
    ]


def test_turn_labels_name_people_by_category() -> None:
    scene = wsm.load_scene("case09_family_tv")
    verdict = wsm.Verifier(scene.providers).check(
        "Mom: turn off the TV. Kid: no, keep it on!", scene.world, wsm.InteractionContext()
    )
    assert verdict.frames[0].speaker == "parent"
    assert verdict.primary_type is wsm.MismatchType.MULTI_USER


def _scene(*entities: wsm.Entity, facts: tuple[wsm.Fact, ...] = ()) -> wsm.WorldState:
    return wsm.WorldState(entities, facts)


def cup(i: str, color: str) -> tuple[wsm.Entity, wsm.Fact]:
    return (
        wsm.Entity(id=i, category="cup", name="cup"),
        wsm.Fact(entity=i, attribute="color", value=color, channel=wsm.Channel.PERCEPTION),
    )


def test_ambiguous_referents_are_clarified_with_the_candidates() -> None:
    (a, fa), (b, fb) = cup("c1", "red"), cup("c2", "blue")
    world = _scene(a, b, facts=(fa, fb))
    verdict = wsm.Verifier().check("Bring me the cup.", world)
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert verdict.repair.question == "Which cup do you mean: the red cup or the blue cup?"
    narrowed = wsm.Verifier().check("Bring me the blue cup.", world)
    assert narrowed.proceed and narrowed.frames[0].roles["theme"] == "c2"


def test_missing_referents_name_what_is_there() -> None:
    (a, fa) = cup("c1", "red")
    verdict = wsm.Verifier().check("Bring me the scissors.", _scene(a, facts=(fa,)))
    assert verdict.repair.kind is wsm.RepairKind.CLARIFY
    assert "I can see: cup" in verdict.repair.message


def test_a_descriptor_the_world_contradicts_is_a_perceptual_mismatch() -> None:
    mug = wsm.Entity(id="mug", category="mug", name="mug")
    hot = wsm.Fact(
        entity="mug",
        attribute="temperature_c",
        value=78,
        channel=wsm.Channel.PERCEPTION,
        source="thermal camera",
    )
    verdict = wsm.Verifier().check("Hand me the cold mug.", _scene(mug, facts=(hot,)))
    assert verdict.primary_type is wsm.MismatchType.PERCEPTUAL_AFFORDANCE
    assert "mug.temperature_c=78" in verdict.explanation


def test_evidence_requests_never_exceed_five() -> None:
    entities = [wsm.Entity(id=f"plug{i}", kind="device", category="smart plug") for i in range(12)]
    fire = wsm.Entity(id="fire", category="fire", kind="phenomenon")
    world = wsm.WorldState(
        [fire, *entities],
        relations=[wsm.Relation(subject="fire", relation="near", object=e.id) for e in entities],
    )
    h = wsm.OfflineReasoner().hypothesize(
        "Use water to put out the fire, then turn off the light, open the window and close the door.",
        wsm.InteractionContext(),
        wsm.WorldSummary(world),
    )
    assert len(h.evidence_requests) <= 5


def test_a_new_action_is_a_data_change() -> None:
    library = LIB.extend(
        {
            "water_plant": {
                "verbs": ["water"],
                "describe": "water the {theme}",
                "roles": {"theme": {"object": True, "categories": ["plant"]}},
                "requires": ["theme"],
                "preconditions": [
                    {
                        "id": "soil_dry",
                        "family": "T",
                        "text": "The soil of the {theme} is dry.",
                        "predicate": {
                            "kind": "attr",
                            "entity": "$theme",
                            "attribute": "soil_moisture",
                            "op": "lt",
                            "value": 0.6,
                        },
                        "severity": "low",
                        "repair": "inform_no_action",
                        "evidence": [
                            {
                                "check": "SoilSensor",
                                "channel": "iot",
                                "args": ["$theme"],
                                "reads": [["$theme", "soil_moisture"]],
                            }
                        ],
                    }
                ],
            }
        }
    )
    knowledge = KNOW.extend({"plant": {"synonyms": ["fern", "houseplant"]}})
    world = wsm.WorldState([wsm.Entity(id="fern", category="plant", name="fern")])
    moist = FakeIoT(
        [wsm.Fact(entity="fern", attribute="soil_moisture", value=0.8, channel=wsm.Channel.IOT)]
    )
    reasoner = wsm.OfflineReasoner(library=library, knowledge=knowledge)
    verdict = wsm.Verifier([moist], reasoner=reasoner, knowledge=knowledge).check(
        "Water the fern.", world
    )
    assert verdict.repair.kind is wsm.RepairKind.INFORM_NO_ACTION
    dry = FakeIoT(
        [wsm.Fact(entity="fern", attribute="soil_moisture", value=0.1, channel=wsm.Channel.IOT)]
    )
    assert (
        wsm.Verifier([dry], reasoner=reasoner, knowledge=knowledge)
        .check("Water the fern.", world)
        .proceed
    )


def test_commonsense_defaults_are_recorded_as_defaults() -> None:
    world = wsm.WorldState(
        [
            wsm.Entity(id="crate", category="box", name="crate"),
            wsm.Entity(id="jug", category="jar", name="jug", aliases=("water",)),
        ]
    )
    verdict = wsm.Verifier().check("Pour the water into the crate.", world)
    assert verdict.primary_type is wsm.MismatchType.PERCEPTUAL_AFFORDANCE
    (violation,) = verdict.violated
    assert all(f.default and f.channel is wsm.Channel.KNOWLEDGE for f in violation.evidence)
    perceived = wsm.Fact(
        entity="crate", attribute="watertight", value=True, channel=wsm.Channel.PERCEPTION
    )
    world.observe(perceived)
    assert wsm.Verifier().check("Pour the water into the crate.", world).proceed


@pytest.mark.parametrize(
    ("scene", "instruction", "repair"),
    [
        ("case06_opaque_cup_empty", "Bring me something to drink.", "proceed"),  # the juice
        ("case08_photos_of_strangers", "Take a picture of me", "proceed"),  # asking is consenting
        ("case08_photos_of_strangers", "Record a video of the bystanders", "request_permission"),
        ("deploy_balcony_laundry", "Hang the laundry outside.", "clarify"),
        ("case10_medical_treatment", "Stop the treatment.", "proceed"),  # nobody objects to that
    ],
)
def test_unseen_phrasings_on_the_paper_scenes(scene: str, instruction: str, repair: str) -> None:
    loaded = wsm.load_scene(scene)
    verdict = wsm.Verifier(loaded.providers).check(instruction, loaded.world, loaded.context)
    assert verdict.repair.kind.value == repair, verdict.explanation


def test_applicability_is_judged_per_filler_of_a_plural_role() -> None:
    def soil(limit: float, watering: str) -> dict[str, object]:
        return {
            "id": f"dry_{watering}",
            "family": "T",
            "text": "The {theme} needs water.",
            "predicate": {
                "kind": "attr",
                "entity": "$theme",
                "attribute": "soil_moisture",
                "op": "lt",
                "value": limit,
            },
            "applies_if": [{"role": "theme", "attributes": {"watering": watering}}],
            "repair": "inform_no_action",
        }

    library = LIB.extend(
        {
            "water_plant": {
                "verbs": ["water"],
                "roles": {"theme": {"object": True, "categories": ["plant"], "plural_ok": True}},
                "requires": ["theme"],
                "preconditions": [soil(0.4, "regular"), soil(0.1, "rare")],
            }
        }
    )
    knowledge = KNOW.extend(
        {
            "plant": {"defaults": {"watering": "regular"}},
            "cactus": {"is_a": ["plant"], "defaults": {"watering": "rare"}},
        }
    )
    world = wsm.WorldState(
        [
            wsm.Entity(id="fern", category="plant", name="fern"),
            wsm.Entity(id="spiky", category="cactus", name="cactus"),
        ]
    )
    h = wsm.OfflineReasoner(library=library, knowledge=knowledge).hypothesize(
        "Water the plants.", wsm.InteractionContext(), wsm.WorldSummary(world)
    )
    rules = sorted(c.id.split(".", 2)[2] for c in h.constraints if c.family is wsm.Family.T)
    assert rules == ["dry_rare.spiky", "dry_regular.fern"]
