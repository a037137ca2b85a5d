"""WorldState: queries, fact history and the time index, read-through layers, snapshots, the scene
graph, neighbours and concurrent updates."""

from __future__ import annotations

import threading

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import ATTRIBUTES, ENTITY_IDS, world_states

from wsm import Channel, Entity, Evidence, Fact, InputError, Relation, WorldSnapshot, WorldState
from wsm._constraints import evaluate
from wsm._predicates import AttrIs


def f(
    entity: str,
    attribute: str,
    value: object,
    t: float = 0.0,
    *,
    channel: Channel = Channel.PERCEPTION,
) -> Fact:
    return Fact(entity=entity, attribute=attribute, value=value, timestamp=t, channel=channel)


@pytest.fixture
def kitchen() -> WorldState:
    return WorldState(
        [
            Entity(id="cup", category="cup", name="blue cup"),
            Entity(id="light", kind="device", category="light"),
            Entity(id="alice", kind="person", category="parent"),
            Entity(id="rules", kind="policy", category="policy"),
            Entity(id="kitchen", kind="room", category="room"),
        ],
        [
            f("cup", "hot", False, 1.0),
            f("cup", "hot", True, 3.0, channel=Channel.PERCEPTION),
            f("light", "power", "on", 2.0, channel=Channel.IOT),
            f("alice", "role", "parent", 0.0, channel=Channel.STAKEHOLDER),
            f("robot", "holding", None, 0.0, channel=Channel.EXECUTION),
        ],
        [
            Relation(subject="cup", relation="on", object="table"),
            Relation(subject="cup", relation="located_in", object="kitchen"),
            Relation(subject="light", relation="located_in", object="kitchen"),
        ],
    )


# --------------------------------------------------------------------------- queries


def test_entity_lookup_and_membership(kitchen: WorldState) -> None:
    cup = kitchen.entity("cup")
    assert cup is not None
    assert cup.label == "blue cup"
    assert kitchen.entity("nothing") is None
    assert "cup" in kitchen
    assert "nothing" not in kitchen
    assert 3 not in kitchen


def test_facts_and_relations_create_bare_entities(kitchen: WorldState) -> None:
    robot = kitchen.entity("robot")
    table = kitchen.entity("table")
    assert robot is not None
    assert table is not None
    assert (robot.kind, table.kind) == ("object", "object")
    assert len(kitchen) == 7
    assert {e.id for e in kitchen} == {
        "cup",
        "light",
        "alice",
        "rules",
        "kitchen",
        "robot",
        "table",
    }


def test_observe_does_not_replace_a_known_entity(kitchen: WorldState) -> None:
    kitchen.observe(f("cup", "full", True))
    cup = kitchen.entity("cup")
    assert cup is not None
    assert cup.category == "cup"


def test_entities_filtered_by_kind_and_category(kitchen: WorldState) -> None:
    assert [e.id for e in kitchen.entities(kind="device")] == ["light"]
    assert [e.id for e in kitchen.entities(category="cup")] == ["cup"]
    assert kitchen.entities(kind="device", category="cup") == []
    assert [e.id for e in kitchen.devices()] == ["light"]
    assert [e.id for e in kitchen.people()] == ["alice"]
    assert [e.id for e in kitchen.policies()] == ["rules"]


def test_add_entity_replaces(kitchen: WorldState) -> None:
    kitchen.add_entity(Entity(id="cup", category="mug"))
    cup = kitchen.entity("cup")
    assert cup is not None
    assert cup.category == "mug"


def test_current_value_is_the_latest(kitchen: WorldState) -> None:
    assert kitchen.value("cup", "hot") is True
    current = kitchen.fact("cup", "hot")
    assert current is not None
    assert current.timestamp == 3.0
    assert kitchen.value("cup", "missing", "dflt") == "dflt"
    assert kitchen.fact("cup", "missing") is None


def test_out_of_order_arrival_keeps_the_newest(kitchen: WorldState) -> None:
    kitchen.observe(f("cup", "hot", "lukewarm", 2.0))  # arrives late, is older
    assert kitchen.value("cup", "hot") is True


def test_equal_timestamps_latest_arrival_wins() -> None:
    w = WorldState(facts=[f("x", "v", 1, 5.0), f("x", "v", 2, 5.0)])
    assert w.value("x", "v") == 2


def test_attributes_gives_current_facts(kitchen: WorldState) -> None:
    attrs = kitchen.attributes("cup")
    assert list(attrs) == ["hot"]
    assert attrs["hot"].value is True
    assert kitchen.attributes("nobody") == {}


def test_facts_by_channel(kitchen: WorldState) -> None:
    assert len(kitchen.facts()) == 5
    assert [x.entity for x in kitchen.facts(channel=Channel.IOT)] == ["light"]
    assert kitchen.facts(channel=Channel.POLICY) == []


def test_parts_of_w_r(kitchen: WorldState) -> None:
    assert {(x.entity, x.attribute) for x in kitchen.sensing()} == {
        ("cup", "hot"),
        ("robot", "holding"),
    }
    assert [(x.entity, x.value) for x in kitchen.digital()] == [("light", "on")]
    assert [(x.entity, x.value) for x in kitchen.normative()] == [("alice", "parent")]


def test_parts_use_the_current_fact_only() -> None:
    """An attribute last reported by IoT is digital, even if perception reported it earlier."""
    w = WorldState(
        facts=[f("light", "power", "on", 1.0), f("light", "power", "off", 2.0, channel=Channel.IOT)]
    )
    assert w.sensing() == []
    assert [x.value for x in w.digital()] == ["off"]


def test_relations_filtered(kitchen: WorldState) -> None:
    assert len(kitchen.relations()) == 3
    assert [r.object for r in kitchen.relations(subject="cup", relation="on")] == ["table"]
    assert {r.subject for r in kitchen.relations(obj="kitchen")} == {"cup", "light"}
    assert kitchen.relations(subject="light", relation="on") == []


def test_apply_evidence(kitchen: WorldState) -> None:
    ev = Evidence(
        request="r1",
        facts=(f("cup", "full", True, 4.0),),
        relations=(Relation(subject="cup", relation="near", object="sink"),),
    )
    kitchen.apply(ev)
    assert kitchen.value("cup", "full") is True
    assert "sink" in kitchen
    assert kitchen.relations(relation="near")[0].object == "sink"


def test_repr_mentions_sizes(kitchen: WorldState) -> None:
    assert repr(kitchen) == "WorldState(7 entities, 4 attributes)"


# --------------------------------------------------------------------------- history and time index


def test_history_is_complete_and_ordered(kitchen: WorldState) -> None:
    kitchen.observe(f("cup", "hot", "warm", 2.0))
    assert [x.value for x in kitchen.history("cup", "hot")] == [False, "warm", True]
    assert kitchen.history("cup", "nothing") == []


def test_fact_at_time(kitchen: WorldState) -> None:
    assert kitchen.fact("cup", "hot", at=0.5) is None
    at1 = kitchen.fact("cup", "hot", at=1.0)
    at2 = kitchen.fact("cup", "hot", at=2.9)
    at3 = kitchen.fact("cup", "hot", at=3.0)
    now = kitchen.fact("cup", "hot", at=100.0)
    assert at1 is not None
    assert at2 is not None
    assert at3 is not None
    assert now is not None
    assert (at1.value, at2.value, at3.value, now.value) == (False, False, True, True)


def test_fact_at_time_through_a_layer(kitchen: WorldState) -> None:
    top = kitchen.layer()
    top.observe(f("cup", "hot", "cooled", 10.0))
    at = top.fact("cup", "hot", at=5.0)
    assert at is not None
    assert at.value is True
    assert top.value("cup", "hot") == "cooled"
    assert [x.value for x in top.history("cup", "hot")] == [False, True, "cooled"]


def test_absent_is_recorded_in_history() -> None:
    w = WorldState(facts=[f("door", "consent", True, 1.0)])
    w.observe(
        Fact(
            entity="door",
            attribute="consent",
            value=None,
            channel=Channel.POLICY,
            timestamp=2.0,
            absent=True,
        )
    )
    current = w.fact("door", "consent")
    assert current is not None
    assert current.absent
    assert len(w.history("door", "consent")) == 2


# --------------------------------------------------------------------------- layers


def test_layer_reads_through(kitchen: WorldState) -> None:
    top = kitchen.layer()
    assert top.value("cup", "hot") is True
    assert {e.id for e in top.entities()} == {e.id for e in kitchen.entities()}
    assert len(top.relations()) == 3
    assert top.local_facts() == []


def test_layer_updates_do_not_touch_the_parent(kitchen: WorldState) -> None:
    before = kitchen.snapshot()
    top = kitchen.layer()
    top.observe(f("cup", "hot", False, 9.0))
    top.observe(f("newdev", "power", "on", 9.0, channel=Channel.IOT))
    top.add_entity(Entity(id="cup", category="teacup"))
    top.add_entity(Entity(id="sofa"))
    top.relate(Relation(subject="cup", relation="near", object="sofa"))
    assert top.value("cup", "hot") is False
    cup = top.entity("cup")
    assert cup is not None
    assert cup.category == "teacup"
    assert "newdev" in top
    assert "sofa" in top
    assert len(top.relations()) == 4
    assert [x.entity for x in top.local_facts()] == ["cup", "newdev"]
    # parent unchanged
    assert kitchen.snapshot() == before
    assert kitchen.value("cup", "hot") is True
    assert "newdev" not in kitchen
    assert "sofa" not in kitchen
    parent_cup = kitchen.entity("cup")
    assert parent_cup is not None
    assert parent_cup.category == "cup"


def test_layer_sees_later_parent_updates(kitchen: WorldState) -> None:
    top = kitchen.layer()
    kitchen.observe(f("cup", "hot", "boiling", 20.0))
    assert top.value("cup", "hot") == "boiling"


def test_layer_local_fact_wins_ties_with_parent(kitchen: WorldState) -> None:
    top = kitchen.layer()
    top.observe(f("cup", "hot", "layer", 3.0))
    assert top.value("cup", "hot") == "layer"


def test_newer_parent_fact_beats_older_layer_fact(kitchen: WorldState) -> None:
    top = kitchen.layer()
    top.observe(f("light", "power", "off", 1.0, channel=Channel.IOT))
    assert top.value("light", "power") == "on"


def test_layer_of_layer(kitchen: WorldState) -> None:
    mid = kitchen.layer()
    mid.observe(f("cup", "full", True, 1.0))
    top = mid.layer()
    top.observe(f("cup", "full", False, 2.0))
    assert top.value("cup", "full") is False
    assert mid.value("cup", "full") is True
    assert kitchen.value("cup", "full") is None
    assert len(top.facts()) == 7


def test_evaluation_sees_the_layer(kitchen: WorldState) -> None:
    top = kitchen.layer()
    top.observe(f("light", "power", "off", 5.0, channel=Channel.IOT))
    p = AttrIs(entity="light", attribute="power", value="off")
    assert evaluate(p, top).value.value == "true"
    assert evaluate(p, kitchen).value.value == "false"


# --------------------------------------------------------------------------- snapshots


def test_snapshot_round_trip(kitchen: WorldState) -> None:
    snap = kitchen.snapshot()
    again = WorldState.from_snapshot(snap)
    assert again.snapshot() == snap
    assert again.value("cup", "hot") is True
    assert len(again.history("cup", "hot")) == 2


def test_snapshot_json_round_trip(kitchen: WorldState) -> None:
    data = kitchen.snapshot().model_dump(mode="json")
    again = WorldState.from_snapshot(data)
    assert again.snapshot() == kitchen.snapshot()


def test_snapshot_entities_sorted(kitchen: WorldState) -> None:
    ids = [e.id for e in kitchen.snapshot().entities]
    assert ids == sorted(ids)


def test_invalid_snapshot_is_an_input_error() -> None:
    with pytest.raises(InputError, match="facts"):
        WorldState.from_snapshot({"facts": [{"entity": "x"}]})
    with pytest.raises(InputError):
        WorldState.from_snapshot({"bogus": []})


def test_empty_snapshot() -> None:
    assert WorldState.from_snapshot(WorldSnapshot()).snapshot() == WorldSnapshot()


def _keys() -> list[tuple[str, str]]:
    return [(e, a) for e in ENTITY_IDS for a in ATTRIBUTES]


@settings(max_examples=60)
@given(world_states(), st.sampled_from((None, 0.0, 1.0, 2.0, 5.0, 10.0)))
def test_snapshot_round_trip_answers_every_query_alike(w: WorldState, at: float | None) -> None:
    snap = w.snapshot()
    again = WorldState.from_snapshot(snap.model_dump(mode="json"))
    rebuilt = again.snapshot()
    assert rebuilt.entities == snap.entities
    assert rebuilt.relations == snap.relations
    # a layer lists its parent's facts first; the rebuilt state groups them by attribute
    assert sorted(rebuilt.facts, key=repr) == sorted(snap.facts, key=repr)
    assert WorldState.from_snapshot(rebuilt).snapshot() == rebuilt
    for entity, attribute in _keys():
        assert again.fact(entity, attribute, at=at) == w.fact(entity, attribute, at=at)
        assert again.history(entity, attribute) == w.history(entity, attribute)
    assert sorted(again.relations(), key=repr) == sorted(w.relations(), key=repr)
    assert {e.id: e for e in again.entities()} == {e.id: e for e in w.entities()}


@settings(max_examples=60)
@given(world_states(layered=False), st.data())
def test_layer_never_changes_its_parent(w: WorldState, data: st.DataObject) -> None:
    from strategies import entities, facts, relations

    before = w.snapshot()
    top = w.layer()
    top.observe(data.draw(st.lists(facts(), max_size=5)))
    for e in data.draw(st.lists(entities, max_size=2)):
        top.add_entity(e)
    for r in data.draw(st.lists(relations, max_size=2)):
        top.relate(r)
    assert w.snapshot() == before
    assert len(top.facts()) == len(before.facts) + len(top.local_facts())


@settings(max_examples=60)
@given(
    world_states(),
    st.sampled_from(ENTITY_IDS),
    st.sampled_from(ATTRIBUTES),
    st.sampled_from((0.0, 1.0, 2.0, 5.0, 10.0)),
)
def test_time_index_matches_history(w: WorldState, entity: str, attribute: str, at: float) -> None:
    """``fact(at=t)`` is the last-recorded of the newest facts no later than t."""
    hist = [x for x in w.history(entity, attribute) if x.timestamp <= at]
    found = w.fact(entity, attribute, at=at)
    if not hist:
        assert found is None
    else:
        assert found is not None
        assert found.timestamp == max(x.timestamp for x in hist)
        assert found in hist


# --------------------------------------------------------------------------- the graph


def test_graph_nodes_and_edges(kitchen: WorldState) -> None:
    g = kitchen.graph
    assert set(g.nodes) == {e.id for e in kitchen.entities()}
    assert g.nodes["cup"]["hot"] is True
    assert g.nodes["cup"]["entity"].category == "cup"
    assert g.nodes["cup"]["entity"].label == "blue cup"
    assert g.nodes["light"]["entity"].kind == "device"
    assert g.has_edge("cup", "table", key="on")
    assert g.edges["cup", "kitchen", "located_in"]["channel"] == "perception"
    assert g.number_of_edges() == 3


def test_graph_follows_new_relations_and_entities(kitchen: WorldState) -> None:
    _ = kitchen.graph
    kitchen.relate(Relation(subject="cup", relation="near", object="sink"))
    kitchen.add_entity(Entity(id="chair"))
    g = kitchen.graph
    assert g.has_edge("cup", "sink", key="near")
    assert "chair" in g.nodes


def test_graph_follows_new_facts_about_known_entities(kitchen: WorldState) -> None:
    """Nodes carry *current* attributes: an observation after the graph was built must show."""
    assert kitchen.graph.nodes["cup"]["hot"] is True
    kitchen.observe(f("cup", "hot", "cold", 50.0))
    kitchen.observe(f("cup", "full", True, 50.0))
    g = kitchen.graph
    assert g.nodes["cup"]["hot"] == "cold"
    assert g.nodes["cup"]["full"] is True


def test_graph_of_a_layer_includes_its_updates(kitchen: WorldState) -> None:
    _ = kitchen.graph
    top = kitchen.layer()
    top.observe(f("cup", "hot", "cold", 50.0))
    top.relate(Relation(subject="cup", relation="near", object="sink"))
    g = top.graph
    assert g.nodes["cup"]["hot"] == "cold"
    assert g.has_edge("cup", "sink", key="near")
    assert not kitchen.graph.has_edge("cup", "sink")


@pytest.mark.parametrize("attribute", ["name", "kind", "category"])
def test_graph_with_attributes_named_like_node_fields(attribute: str) -> None:
    """A fact may be called ``name`` (a person's name) without breaking the graph."""
    w = WorldState(
        [Entity(id="p", kind="person")], [f("p", attribute, "Ann", channel=Channel.STAKEHOLDER)]
    )
    g = w.graph
    assert "p" in g.nodes


# --------------------------------------------------------------------------- neighbours


def test_neighbours_both_directions_and_same_room(kitchen: WorldState) -> None:
    kitchen.relate(Relation(subject="sink", relation="near", object="cup"))
    assert kitchen.neighbours("cup") == {"table", "kitchen", "light", "sink"}
    assert kitchen.neighbours("light") == {"kitchen", "cup"}
    assert kitchen.neighbours("table") == {"cup"}
    assert kitchen.neighbours("nobody") == set()


def test_neighbours_exclude_self() -> None:
    w = WorldState(
        relations=[
            Relation(subject="a", relation="near", object="a"),
            Relation(subject="a", relation="located_in", object="r"),
        ]
    )
    assert w.neighbours("a") == {"r"}


def test_room_itself_sees_its_contents_but_not_through_them(kitchen: WorldState) -> None:
    assert kitchen.neighbours("kitchen") == {"cup", "light"}


# --------------------------------------------------------------------------- threads


def test_concurrent_observe_loses_nothing() -> None:
    w = WorldState()
    n_threads, per_thread = 8, 250
    barrier = threading.Barrier(n_threads)
    errors: list[BaseException] = []

    def writer(k: int) -> None:
        try:
            barrier.wait()
            for i in range(per_thread):
                w.observe(f(f"dev{k}", "reading", i, float(i), channel=Channel.IOT))
                w.observe(f("shared", "count", (k, i), float(i)))
                w.relate(Relation(subject=f"dev{k}", relation="in", object="room"))
        except BaseException as exc:  # pragma: no cover - reported below
            errors.append(exc)

    def reader() -> None:
        try:
            barrier.wait()
            for _ in range(per_thread):
                w.facts()
                w.entities()
                w.history("shared", "count")
                w.snapshot()
        except BaseException as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=writer, args=(k,)) for k in range(n_threads - 1)]
    threads.append(threading.Thread(target=reader))
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=60)
    assert not errors
    writers = n_threads - 1
    assert len(w.facts()) == 2 * writers * per_thread
    assert len(w.history("shared", "count")) == writers * per_thread
    assert len(w.relations()) == writers * per_thread
    for k in range(writers):
        assert len(w.history(f"dev{k}", "reading")) == per_thread
        assert w.value(f"dev{k}", "reading") == per_thread - 1
    assert {e.id for e in w.entities()} == {f"dev{k}" for k in range(writers)} | {"shared", "room"}


def test_concurrent_layers_are_isolated(kitchen: WorldState) -> None:
    results: dict[int, object] = {}

    def check(k: int) -> None:
        top = kitchen.layer()
        top.observe(f("cup", "hot", k, 100.0 + k))
        results[k] = top.value("cup", "hot")

    threads = [threading.Thread(target=check, args=(k,)) for k in range(16)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=30)
    assert results == {k: k for k in range(16)}
    assert kitchen.value("cup", "hot") is True
