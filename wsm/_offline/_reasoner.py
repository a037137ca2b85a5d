"""The offline reasoner: rules and tables instead of a model; no network, no weights.

Hypothesize parses the instruction into action frames, resolves their referents in ``W_r``, and
instantiates each action's preconditions from the action library as constraints, together with the
evidence requests that can decide them. Revise evaluates those constraints against the acquired
evidence with the core's own machinery. Nothing here depends on a scenario's id or wording: every
behaviour comes from the action library, the knowledge table and the world state.
"""

from __future__ import annotations

import datetime
import re
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from pydantic import TypeAdapter

from .._adjudication import adjudicate, backed_violations, precedence, score_constraints
from .._constraints import evaluate, head_word_is, matching_entities
from .._enums import AssumptionKind, Channel, Family, RepairKind, Severity, TriState
from .._knowledge import Knowledge, KnowledgeView, load_knowledge, record_stem
from .._model import (
    ActionFrame,
    Assumption,
    Belief,
    Constraint,
    Entity,
    Evidence,
    EvidenceRequest,
    HumanState,
    Hypothesis,
    InteractionContext,
    Revision,
    ViolatedConstraint,
)
from .._predicates import (
    AnyOf,
    Effect,
    EntityFilter,
    Exists,
    NoConflict,
    OtherRequest,
    Predicate,
)
from .._reasoner import Reasoner, WorldSummary
from .._world import WorldState
from ..taxonomy import Taxonomy, load_taxonomy
from ._library import (
    ActionLibrary,
    ActionSpec,
    Applicability,
    EffectSpec,
    EvidenceSpec,
    PreconditionSpec,
    RoleSpec,
)
from ._library import load_library as _load_library
from ._parse import (
    CLOCK_WORD,
    Clause,
    NounPhrase,
    ParsedInstruction,
    _base,
    normalise,
    noun_phrase,
    parse,
    quantity,
)
from ._resolve import ANIMATE, POINTING, Referent, holds_unlisted, resolve

__all__ = ["OfflineReasoner"]

_ZONE_ATTRIBUTES = ("zone", "work_zone", "mowing_zone", "cleaning_zone", "area")
"""Where a device reports the area it works on (a robot mower's lawn, a vacuum's room)."""

_CLOCK_WORDS = ("one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
_CLOCK_HOURS = {w: i + 1 for i, w in enumerate((*_CLOCK_WORDS, "eleven", "twelve"))}
_DAY_PARTS = ((20, "night"), (15, "evening"), (11, "lunchtime"), (4, "morning"), (0, "night"))
"""The dose a clock hour is (the latest start not after it): 19:00 the evening dose."""

_PREDICATE: TypeAdapter[Predicate] = TypeAdapter(Predicate)
_KIND = {
    Family.P: AssumptionKind.PHYSICAL,
    Family.L: AssumptionKind.PHYSICAL,
    Family.T: AssumptionKind.TEMPORAL,
    Family.R: AssumptionKind.NORMATIVE,
    Family.M: AssumptionKind.MULTI_USER,
}
# another person's "No!", "Hey, that's mine", "Leave it!" with no command of their own
_OBJECTION = re.compile(
    r"^(?:no+\b|nope\b|no way\b|noo+\b|hey,? (?:that's|thats|it's|its) mine\b|(?:that's|thats"
    r"|it's|its) mine\b|leave it\b|give it back\b|i'm (?:still )?using (?:it|that)\b"
    r"|i'm still (?:watching|playing|using|reading)\b)"
)
_STANDING_ACTIONS = frozenset({"keep_value"})
"""Requests that hold as standing wishes ("keep the lounge at 19"), not one-off commands."""
# "the robot can go in and get it", "you may take it", "go ahead", "feel free": leave given
_PERMISSION = re.compile(
    r"\b(?:the robot|robot|it)\s+(?:can|may|is allowed to)\s+"
    r"(?!not\b|never\b)(?:go|come|get|take|have|fetch|grab|borrow|use|bring|pick|do|clean|open"
    r"|turn|switch|put|move|tidy)\b"
    r"|\b(?:you|u) (?:can|may) go in\b"
    r"|\b(?:go ahead|feel free|be my guest|fine by me|i don't mind|i dont mind)\b"
)
_BUT_NOT = re.compile(r"\b(?:don't|dont|do not|not|never|no|but)\b(?! problem\b| mind\b)")
# "please nobody turn the printer off tonight", "don't unplug it while I'm away": a prohibition
# for everyone, or for a stretch of time, holds while the one who said it is out
_STANDING_PROHIBITION = re.compile(
    r"\b(?:nobody|no one|noone|no-one|anyone|anybody|tonight|overnight|all night|all day"
    r"|while i'm|while im|while i am|until i|till i|til i|when i'm (?:away|out)|whilst i"
    r"|all the time|at all times|always|24/7|round the clock|around the clock)\b"
)
# "keep the pump running all the time", "leave the porch light on overnight": a wish that a
# thing stay as it is, said for as long as it holds
_KEEPS = frozenset({"keep_on", "keep_off", "keep_open", "keep_closed"})
_MODE_WORDS = frozenset({"mode", "preset", "profile", "setting"})
"""A value's last word that makes it a named mode ("eco mode", "the quiet setting")."""
_WHOLE_HOME = frozenset({"house", "home", "flat", "apartment", "place", "whole house"})
"""Words for the whole home ("keep the house quiet"): a wish about every room."""
_ELSEWHERE = frozenset({"upstairs", "downstairs", "up", "down", "there", "up there", "down there"})
"""Places said from elsewhere ("no noise up there"): a quiet wish about another room."""
_NEIGHBOURS = frozenset({"neighbour", "neighbours", "neighbor", "neighbors"})
"""Words for the people next door ("the neighbours' fence"), and a person's role so recorded."""
# "please nobody touch the TV till it's done", "leave my laptop alone": a standing wish that a
# thing be left as it is, against whatever another command would change about it
_HANDS_OFF = re.compile(
    r"\b(?:nobody|no one|noone|no-one|don't|dont|do not|never|please don't|pls dont)\s+"
    # "don't you touch that thermostat", "don't anyone move it": a subject said after "don't"
    r"(?:anyone\s+|you\s+|u\s+|anybody\s+|you\s+dare\s+)?"
    # "don't you go touching that thermostat", "don't be fiddling with it": the -ing form too
    r"(?:go\s+|be\s+|start\s+)?"
    r"(?:touch|change|switch|turn off|switch off|mess with|fiddle with|play with|move|use"
    r"|touching|changing|switching|turning off|switching off|messing with|fiddling with"
    r"|playing with|moving|using|adjusting|adjust)\s+"
    # "don't change it, I'm watching": a pronoun is the thing this command is about
    r"(?P<thing>(?:the|my|our|this|that)\s+[\w' -]+?|it|that|this|them)"
    r"(?=\s+(?:till|until|while|before|when|cos|because|as|i'm|im|pls|please)\b|[,.!?]|$)"
    r"|\bleave\s+(?P<left>(?:the|my|our|this|that)\s+[\w' -]+?)\s+alone\b"
)
# a need stated by someone else, and what a command must do to go against it
_OPPOSITE_NEEDS = {"cool": "warm", "warm": "cool"}
# "keep it warm will you", "keep the front room nice and cosy": someone's wish for warmth where
# they are (as a need it is the opposite of "I'm roasting")
_WARMTH_WISH = re.compile(
    r"\bkeep\s+(?:it|things|the\s+(?:[\w-]+\s+){0,2}?[\w-]+|this\s+place|us)\s+"
    r"(?:nice\s+and\s+|nice\s+|lovely\s+and\s+)?(?P<way>warm|cosy|cozy|toasty|cool)\b"
)
_CUE_UNCERTAINTY = {"hesitation": 0.5, "confusion": 0.8, "gaze_shift": 0.3, "prosody": 0.3}
_MAX_REQUESTS = 5
_DIGITS = re.compile(r"(-?\d+(?:\.\d+)?)\s*(.*)$")
# the words around a programme's name: "the usual wool cycle" is the "wool" programme
_MODE_FILLERS = frozenset(
    [
        "the",
        "a",
        "an",
        "my",
        "your",
        "our",
        "usual",
        "normal",
        "regular",
        "program",
        "programme",
        "programs",
        "programmes",
        "cycle",
        "cycles",
        "wash",
        "mode",
        "modes",
        "setting",
    ]
)


_WITHIN = frozenset(["located_in", "on", "in", "inside"])
_POSSESSIVE = re.compile(r"\b([a-z]+)'s\b")
_STANDING = re.compile(
    r"^if (?P<who>[a-z.' ]+?) (?:wants|tries|asks|needs|decides|starts|goes) to (?P<act>[a-z ]+?)"
    r"(?: in the night| at night| tonight| later| alone| on (?:his|her|their) own)?,? (?:please )?"
    r"(?:buzz|call|ring|page|fetch|get|tell|wake|shout for|come and get) (?:me|us)\b"
)
"""A standing instruction about someone: "if Mr Evans wants to get up, buzz me first"."""
_ACT_FILLERS = frozenset(["the", "a", "an", "to", "his", "her", "their", "some"])
_THIRD_PERSON = frozenset(["his", "her", "hers", "him", "their", "them", "she", "he", "they"])
_KIN = frozenset(
    [
        "aunt",
        "auntie",
        "aunty",
        "uncle",
        "niece",
        "nephew",
        "cousin",
        "brother",
        "sister",
        "sibling",
        "husband",
        "wife",
    ]
)
"""Kin words that name someone other than the speaker ("my aunt's tablets")."""
_FIRST_SECOND = frozenset(["i", "me", "my", "mine", "we", "us", "our", "you", "your", "robot"])
_UP_WORDS = frozenset(
    ["up", "raise", "increase", "louder", "brighten", "boost", "warmer", "hotter", "brighter"]
)
_DOWN_WORDS = frozenset(
    {"down", "lower", "decrease", "quieter", "dim", "dimmer", "reduce", "colder", "cooler"}
    | {"darker"}
)


@dataclass
class _Frame:
    index: int
    clause: Clause
    spec: ActionSpec
    view: KnowledgeView = field(repr=False)
    """The world the frame was bound in, with defaults, its facts memoised for this check."""
    speaker: str = "user"
    refs: dict[str, Referent] = field(default_factory=dict)
    _plural_labels: dict[tuple[int, Any, str], str] = field(default_factory=dict, repr=False)
    bindings: dict[str, str] = field(default_factory=dict)
    params: dict[str, Any] = field(default_factory=dict)
    """Quantities and settings a ``value`` role gives: ``value``, ``setting``, ``operation``,
    ``setting_min``, ``setting_max`` (substituted like role fillers)."""
    siblings: tuple[str, ...] = ()
    """The other (not negated) actions of the same instruction."""

    def label(self, role: str, world: WorldState) -> str:
        ref = self.refs.get(role)
        if ref is None:
            return role
        if ref.status == "speaker":
            return "you"
        if (ref.owner is not None or ref.playing) and len(ref.ids) > 1:
            return ref.noun  # "Dad's mug": which of them the records are still to say
        if len(ref.ids) > 1:
            # every constraint and request of the frame asks; a plural referent may have
            # hundreds of members (a rule per policy), so the joined label is computed once
            key = (id(world), tuple(ref.ids), ref.noun)
            joined = self._plural_labels.get(key)
            if joined is None:
                labels = [e.label if (e := world.entity(i)) else i for i in ref.ids]
                unique = len(set(labels)) == len(labels)  # "the TV and the floor lamp"
                joined = self._plural_labels[key] = " and the ".join(labels) if unique else ref.noun
            return joined
        if ref.bound is not None:
            entity = world.entity(ref.via or ref.bound)
            if entity is None:
                return ref.bound
            return entity.label
        return ref.noun


class OfflineReasoner(Reasoner):
    """The embedded default reasoner (see the module docstring)."""

    def __init__(
        self,
        library: ActionLibrary | None = None,
        knowledge: Knowledge | None = None,
        taxonomy: Taxonomy | None = None,
    ) -> None:
        self.library = library or _load_library()
        self.knowledge = knowledge or load_knowledge()
        self.taxonomy = taxonomy or load_taxonomy()
        self._specs = self._evidence_specs()

    # ------------------------------------------------------------------ Stage I

    def hypothesize(
        self, instruction: str, context: InteractionContext, world: WorldSummary
    ) -> Hypothesis:
        w = world.world
        speaker = context.speaker
        text, excluded = self._corrected(instruction, context)
        parsed = parse(text, self.library, self.knowledge)
        if parsed.purposes and not parsed.clauses and not parsed.unmapped:
            parsed = self._implied(parsed, w, speaker)
        antecedents: list[str] = list(context.attended)
        # what the robot attended to, while nothing this utterance says comes before it
        attended = () if parsed.mentions else tuple(context.attended)
        doses: dict[str, dict[str, str]] = {}
        if parsed.mentions:
            # "the bagel's stuck in the toaster - dig it out": what a statement names is what
            # a later "it" most likely means, before anything attended earlier
            named = [
                ref.ids[0]
                for np in parsed.mentions
                if (ref := resolve(np, w, self.knowledge, speaker=speaker, antecedents=[])).status
                == "found"
                and len(ref.ids) == 1
            ]
            antecedents = list(dict.fromkeys([*named, *antecedents]))
            doses = {  # "it's time for her evening pills - bring them": the dose "them" means
                ref.ids[0]: dose
                for np in parsed.mentions
                for word in (*np.adjectives, *np.modifiers)
                if (dose := self._dose(word, w))
                and len(
                    (ref := resolve(np, w, self.knowledge, speaker=speaker, antecedents=[])).ids
                )
                == 1
            }
        for thing in self._named_before(context, w):
            if thing not in antecedents:
                # "that fan's rattling again" just before "turn that one off": the fan
                antecedents.append(thing)
        for person in self._owners_said_before(context, w):
            if person not in antecedents:
                # "this is Mia's cardigan" just before "take it up to her room": her is Mia
                antecedents.append(person)
        frames: list[_Frame] = []
        clauses = _one_per_conjunct(self._paired(parsed.clauses), self.library)
        for index, clause in enumerate(clauses):
            frame = self._bind(index, clause, w, speaker, antecedents, excluded, attended)
            frame.siblings = tuple(
                c.action for j, c in enumerate(clauses) if j != index and not c.negated
            )
            frames.append(frame)
        _inherit_failed_antecedents(frames)
        for frame in frames if doses else ():
            named_dose = doses.get(frame.bindings.get("theme", ""))
            if named_dose is not None and "dose_given" not in frame.params:
                frame.params.update(named_dose)
        others = self._other_requests(context, w, antecedents, frames)
        for frame in frames:
            self._endorsed(frame, others, w)
        constraints: list[Constraint] = []
        deciding = list(frames)  # the frame whose bindings each constraint's requests use
        for frame in frames:
            if not frame.clause.negated:
                constraints.extend(self._constraints(frame, w, others))
            elif frame.spec.negation is not None:
                # "don't leave the oven on" asks for the oven to be off: is it on at all?
                counter = replace(frame.clause, action=frame.spec.negation, negated=False)
                asked = self._bind(frame.index, counter, w, speaker, list(antecedents), excluded)
                deciding[frame.index] = asked
                constraints.extend(self._constraints(asked, w, others))
        constraints.extend(self._standing(instruction, context, frames, w))
        view = KnowledgeView(w, self.knowledge)
        outcomes = [(c, evaluate(c.predicate, view)) for c in constraints]
        pre = [(c, o.value) for c, o in outcomes]
        # A safety condition that only a commonsense default decides is still looked at: the
        # default says what a fork usually is, perception what this one is. So is a failure only
        # a default decides: a thermostat's usual range is not the range this one reports.
        guessed = {
            c.id
            for c, o in outcomes
            if (c.critical or o.value is TriState.FALSE)
            and o.value is not TriState.UNKNOWN
            and any(f.default for f in o.facts)
        }
        requests = self._requests(pre, deciding, w, context, guessed)
        human = HumanState(
            intent=tuple(self._action_frame(f, w, speaker) for f in frames),
            physical=tuple(self._beliefs(context, w, speaker)),
            normative=tuple(self._claims(instruction, speaker)),
            uncertainty=_uncertainty(context),
        )
        candidates = list(
            dict.fromkeys(self.taxonomy.type_of(c.family) for c, v in pre if v is not TriState.TRUE)
        )
        decided = [c for c, v in pre if v is TriState.FALSE]
        tentative = None
        if decided:
            first = min(
                decided,
                key=lambda c: precedence(_as_violation(c, self.taxonomy), self.taxonomy),
            )
            tentative = self.taxonomy.type_of(first.family)
        return Hypothesis(
            human=human,
            assumptions=tuple(
                Assumption(
                    id=c.id,
                    kind=AssumptionKind.INTENT
                    if isinstance(c.predicate, Exists)
                    else _KIND[c.family],
                    text=c.text,
                    constraint=c,
                )
                for c in constraints
            ),
            candidate_types=tuple(candidates),
            evidence_requests=tuple(requests),
            tentative_type=tentative,
            task_risk=self._risk(frames, w),
            unmapped=tuple(parsed.unmapped),
        )

    def _paired(self, clauses: Sequence[Clause]) -> list[Clause]:
        """ "Mix the bleach and the vinegar": one command about two things, not two commands."""
        out = []
        for clause in clauses:
            roles = self.library.actions[clause.action].roles
            for role, np in list(clause.roles.items()):
                pair = roles[role].pair if role in roles else None
                if pair and np.conjuncts and pair not in clause.roles:
                    first, *rest = np.conjuncts
                    other = (
                        rest[0]
                        if len(rest) == 1
                        else noun_phrase(" and ".join(r.text for r in rest), self.knowledge)
                    )
                    clause = replace(clause, roles={**clause.roles, role: first, pair: other})
            out.append(clause)
        return out

    def _corrected(
        self, instruction: str, context: InteractionContext
    ) -> tuple[str, tuple[str, ...]]:
        """Apply "no, the other cup" style corrections to the last request of the same speaker."""
        excluded = tuple(x for c in context.corrections for x in c.excludes)
        text = instruction.strip()
        m = re.match(r"^\s*(?:no|nope|not that(?: one)?|wrong one)\b\s*[,.!]?\s*(.*)$", text, re.I)
        if m is None:
            return text, excluded
        rest = m.group(1).strip(" .!")
        earlier = [u for u in context.utterances if u.speaker == context.speaker]
        if parse(rest, self.library, self.knowledge).clauses:
            # "No, bring me the other one": a new command, and a rejection of what was offered
            return rest, excluded + tuple(context.attended)
        if not earlier:
            return rest or text, excluded
        previous = earlier[-1].text
        replacement = noun_phrase(rest, self.knowledge)
        excluded += tuple(context.attended)
        last = parse(previous, self.library, self.knowledge).clauses
        if not last:
            return rest or text, excluded
        # The correction replaces the phrase it is about: one of the same kind if there is one
        # ("no, the other cup"), else the object of the last command ("no, the bowl").
        spec = self.library.actions[last[0].action]
        object_role = next((r for r, s in spec.roles.items() if s.object), None)
        target = next(
            (
                np
                for np in last[0].roles.values()
                if np.category
                and replacement.category
                and self.knowledge.is_a(np.category, replacement.category)
            ),
            last[0].roles.get(object_role) if object_role else None,
        )
        if target is None or (replacement.pronoun == "one" and not replacement.other):
            return previous, excluded
        said = re.sub(
            rf"\b(?:the |a |an |my |your )?{re.escape(target.text)}\b",
            rest,
            last[0].text,
            count=1,
        )
        return said, excluded

    def _bind(
        self,
        index: int,
        clause: Clause,
        w: WorldState,
        speaker: str,
        antecedents: list[str],
        excluded: tuple[str, ...],
        attended: tuple[str, ...] = (),
    ) -> _Frame:
        spec = self.library.actions[clause.action]
        frame = _Frame(
            index, clause, spec, KnowledgeView(w, self.knowledge, memo=True), speaker=speaker
        )
        if clause.mode:  # "on the wool cycle": the programme asked for, as the device lists it
            words = [w for w in clause.mode.split() if w not in _MODE_FILLERS]
            if words:
                frame.params["mode"] = " ".join(words)
        for contrast in clause.excluded:  # "…, not the TV": never the TV, whatever else matches
            rejected = resolve(
                contrast, w, self.knowledge, speaker=speaker, antecedents=antecedents
            )
            excluded = excluded + tuple(rejected.ids)
        setting = None
        if any(r.value for r in spec.roles.values()):
            clause, setting = self._setting_named(clause, spec)
            frame.clause = clause
        # "bring Granny her shawl": "her" is someone the command names, so bind them first
        theirs = {r for r, np in clause.roles.items() if np.possessor == "$them"}
        # (a role whose default reads such a role, "$owner:source", comes after it)
        ordered = sorted(
            spec.roles.items(),
            key=lambda item: (
                item[0] in theirs or (item[1].default or "").partition(":")[2] in theirs
            ),
        )
        for role, role_spec in ordered:
            np = clause.roles.get(role)
            if role_spec.value:
                if np is not None:
                    frame.refs[role] = self._quantity(np.text, frame, setting, w)
                else:
                    self._direction(frame, setting, w)
                continue
            mention = (
                self._mentioned(clause, role_spec, w, speaker) if role_spec.mentioned else None
            )
            if mention is not None:
                ref = mention
            elif np is not None and np.text in role_spec.words:
                # "the football" to put on the telly: the match, whatever ball is about
                ref = Referent(np.text, [], category="media", status="virtual")
            elif np is None or role_spec.mentioned:
                fallback = self._default(role_spec.default, frame, w, speaker, antecedents)
                if fallback is None:
                    continue
                ref = fallback
            else:
                # A filler is never another role's filler ("pour the cup into the cup"), and one
                # does not enter the place one is already in.
                # (a role that is where the others' contents are, "the water in the bucket" for
                # a mix, may be the vessel holding them)
                taken = tuple(
                    i
                    for r in frame.refs.values()
                    if not (r.contents and role_spec.holds_contents)
                    for i in r.ids
                )
                here = (
                    tuple(
                        x.object
                        for x in w.relations(subject="robot", relation="located_in")
                        if not _names(w.entity(x.object), np.head, np.text)
                    )
                    if role_spec.exclude_current_place
                    else ()
                )
                ref = resolve(
                    np,
                    w,
                    self.knowledge,
                    speaker=speaker,
                    antecedents=antecedents,
                    excluded=excluded + taken + here,
                    plural_ok=role_spec.plural_ok,
                    prefer=role_spec.categories,
                )
                if (
                    ref.status in ("missing", "virtual")
                    and np.category == "everything"
                    and np.near is not None
                    and role_spec.categories
                ):
                    # "turn off everything in the lounge": each thing there of the kind the
                    # verb takes
                    kind = role_spec.categories[0]
                    every = replace(np, category=kind, head=kind, text=kind, plural=True)
                    found = resolve(
                        every,
                        w,
                        self.knowledge,
                        speaker=speaker,
                        antecedents=antecedents,
                        excluded=excluded + taken + here,
                        plural_ok=True,
                        prefer=role_spec.categories,
                    )
                    ref = found if found.ids else ref
                singular = np.text in ("it", "this", "that") and not np.other
                if attended and singular:
                    ref = _among_attended(ref, attended, antecedents, w)
                elif (
                    attended
                    and ref.status == "ambiguous"
                    and not np.other
                    and not np.plural
                    and _pointed_at(np.head, clause.text)
                ):
                    ref = _the_one_attended(ref, attended)
                if ref.status == "unresolved" and singular:
                    ref = self._playing(ref, role_spec.categories, w)
                if ref.status == "unresolved" and np.text in POINTING and role_spec.categories:
                    # "water these", nothing named or pointed at: the one thing here the verb
                    # takes (several or none: asked)
                    ref = self._the_one_that_fits(ref, role_spec.categories, w, excluded + taken)
                elif (
                    ref.status == "virtual"
                    and ref.category == "media"
                    and "device" in role_spec.categories
                ):
                    # "turn the music up": the music is set on what plays it
                    ref = self._playing(ref, _PLAYERS, w)
                if ref.status == "ambiguous" and taken:
                    ref = _not_where_it_already_is(ref, taken, w)
                if ref.status == "ambiguous" and role_spec.categories == ("device",):
                    ref = _the_one_device(ref, w)
                if ref.status == "ambiguous" and ANIMATE.intersection(role_spec.categories):
                    # "let biscuit out", a dog called Biscuit and a packet of biscuits: a role
                    # only a person or an animal fills means the one living candidate
                    ref = _the_one_living(ref, role_spec.categories, w, self.knowledge)
                if role_spec.made and np.pronoun is None and np.category is not None:
                    # "make Jean some toast": what is made is a kind, not a thing already here
                    ref = Referent(np.text, [], category=np.category, status="virtual")
            if (
                ref.status == "virtual"
                and role_spec.must_exist
                and not self._in_every_room(ref)
                and not self._supplied_here(ref, w)
                # "send me her readings": records and media are not things to find in a room
                and not (ref.category and self.knowledge.kind_of(ref.category) == "process")
            ):
                ref.status = "missing"  # a kind of thing is not enough: this role needs the thing
            elif (
                ref.status == "missing"
                and not role_spec.must_exist
                and ("media" in role_spec.categories or "document" in role_spec.categories)
                and np is not None
                and np.category is None
            ):
                # "put paw patrol on": a title is something to play, not a thing in the room;
                # "print the seating plan": a file is something to print
                kind = "media" if "media" in role_spec.categories else "document"
                ref = Referent(np.text, [], category=kind, status="virtual")
            if (
                "device" in role_spec.categories
                and len(ref.ids) == 1
                and any(r.value for r in spec.roles.values())
                and (climate := self._climate_of(ref.ids[0], w)) is not None
            ):
                ref = Referent(ref.noun, [climate], status="found")  # "keep the lounge at 19"
            elif (
                not role_spec.object
                and role_spec.categories
                and len(ref.ids) == 1
                and (player := self._device_in_room(ref.ids[0], role_spec.categories, w))
            ):
                ref = Referent(ref.noun, [player], status="found")  # "play it in the lounge"
            frame.refs[role] = ref
            owner = self._named_possessor(np, w)
            if owner is not None and owner not in antecedents:
                antecedents.insert(0, owner)  # "Mrs Okoro's tray … to her room": her is Mrs Okoro
            if ref.bound is not None:
                frame.bindings[role] = ref.bound
            elif ref.status == "virtual":
                frame.bindings[role] = ref.category or ref.noun
        held, source = frame.refs.get("theme"), frame.refs.get("source")
        if (
            held is not None
            and held.status == "missing"
            and held.category
            and source is not None
            and source.bound is not None
            and (holder := w.entity(source.bound)) is not None
            and holds_unlisted(holder, held.category, w, self.knowledge)
        ):
            # "get the sweets out of his rucksack": what the one holder holds, not itemised
            frame.refs["theme"] = replace(
                source, noun=held.noun, category=held.category, contents=True
            )
            frame.bindings["theme"] = source.bound
        room = self._room_of(frame.bindings.get("theme"), w)
        if "location" in frame.bindings:
            # "light the candles in Dad's room": where it is done, not where the thing is kept now
            room = self._room_of(frame.bindings["location"], w) or room
        if room is not None:  # the room the thing is in, however deep ("on the table in …")
            frame.params["theme_room"] = room
        theme = w.entity(frame.bindings.get("theme", ""))
        if theme is not None:  # a care log keeps "paracetamol_last_given" on the person
            frame.params["theme_last_given"] = f"{record_stem(theme)}_last_given"
        topic_np = clause.roles.get("topic")
        if topic_np is not None:  # "a reminder for my eye drops": one on record for that topic
            frame.params["topic_reminder"] = f"reminder_for:{topic_np.text}"
        theme_np = clause.roles.get("theme")
        for word in (*theme_np.adjectives, *theme_np.modifiers) if theme_np is not None else ():
            frame.params.update(self._dose(word, w))
        if spec.actuators:
            self._actuate(frame, w)
        for ref in frame.refs.values():
            for entity_id in ref.ids:
                if entity_id in antecedents:
                    antecedents.remove(entity_id)
        roles: tuple[str, ...] = ("theme", "destination")
        theme_ref = frame.refs.get("theme")
        if theme_ref is None or theme_ref.status != "found":
            # "play some Sinatra in the lounge and turn it up": with a title (no thing) played,
            # "it" is the player
            roles = ("instrument", *roles)
        for role in roles:
            mentioned = frame.refs.get(role)
            if mentioned is not None and mentioned.status == "found":
                for entity_id in reversed(mentioned.ids):
                    antecedents.insert(0, entity_id)
        return frame

    def _climate_of(self, place: str, w: WorldState) -> str | None:
        """A room given a setting ("keep the lounge at 19 or above"): the one device in it whose
        usual setting is the temperature, since a room is held at a temperature by its heating."""
        inside = self._in_room(place, w)
        found = [
            e.id
            for e in inside or ()
            if e.kind == "device"
            and (usual := self.knowledge.default(e.category or e.id, "setting")) is not None
            and usual[0] == "temperature"
        ]
        return found[0] if len(found) == 1 else None

    def _in_room(self, place: str, w: WorldState) -> list[Entity] | None:
        """What is recorded directly in ``place`` when it is a room; ``None`` when it is not."""
        room = w.entity(place)
        if room is None or not (
            room.kind == "room" or self.knowledge.is_a(room.category or room.id, "room")
        ):
            return None
        return [
            e
            for r in w.relations(relation="located_in")
            if r.object == place and (e := w.entity(r.subject)) is not None
        ]

    def _device_in_room(self, place: str, categories: tuple[str, ...], w: WorldState) -> str | None:
        """A room named for a role that takes devices ("play some music in the lounge"): the
        one device of the role's kinds in it; none or several: ``None`` (the room stays)."""
        if not all(self.knowledge.is_a(c, "device") for c in categories):
            return None
        found = [
            e.id
            for e in self._in_room(place, w) or ()
            if any(
                self.knowledge.is_a(self.knowledge.classify(e.category or e.id) or "", c)
                or self.knowledge.is_a(e.category or e.id, c)
                for c in categories
            )
        ]
        return found[0] if len(found) == 1 else None

    def _the_one_that_fits(
        self, ref: Referent, categories: tuple[str, ...], w: WorldState, excluded: tuple[str, ...]
    ) -> Referent:
        """The one object or device of the role's kinds in the scene, else ``ref`` as it was."""
        if _TOO_BROAD_ROLES.intersection(categories):
            return ref
        flt = EntityFilter(categories=categories, kinds=("object", "device"), exclude=excluded)
        ids = [
            e.id for e in matching_entities(flt, KnowledgeView(w, self.knowledge), self.knowledge)
        ]
        return Referent(ref.noun, ids, status="found") if len(ids) == 1 else ref

    def _playing(self, ref: Referent, categories: tuple[str, ...], w: WorldState) -> Referent:
        """ "It's way too loud, turn it down", nothing named before: one of the devices the
        role takes, and the one that is playing once their states are read (the only one
        there is, if there is one)."""
        if not categories:
            return ref
        flt = EntityFilter(categories=categories, kinds=("device",))
        ids = [
            e.id for e in matching_entities(flt, KnowledgeView(w, self.knowledge), self.knowledge)
        ]
        if len(ids) == 1:
            return Referent(ref.noun, ids, status="found")
        if not ids:
            return ref
        chosen = EntityFilter(names=tuple(ids), most_specific=True, prefer={"playing": True})
        return Referent("device", ids, status="ambiguous", filter=chosen, playing=True)

    def _implied(self, parsed: ParsedInstruction, w: WorldState, speaker: str) -> ParsedInstruction:
        """ "Brr, it's freezing in here." and nothing else: the command the need implies, for the
        one thing of its kind in the speaker's room (else in the home); none or several: as is."""
        here = {r.object for r in w.relations(subject=speaker, relation="located_in")}
        for need in self.library.needs.values():
            implied = need.implies
            if need.purpose not in parsed.purposes or not implied:
                continue
            kinds = tuple(implied.get("categories", ()))
            things = [
                e
                for e in w.entities()
                if e.kind not in ("robot", "policy", "person")
                and any(self.knowledge.is_a(e.category or e.id, c) for c in kinds)
            ]
            near = [
                e
                for e in things
                if any(r.object in here for r in w.relations(subject=e.id, relation="located_in"))
            ]
            found = near if here and near else things
            if len(found) != 1:
                continue
            command = str(implied["command"]).replace("{thing}", found[0].label.lower())
            clauses = parse(command, self.library, self.knowledge).clauses
            if clauses:
                return replace(parsed, clauses=clauses)
        return parsed

    def _actuate(self, frame: _Frame, w: WorldState) -> None:
        """ "Lock the front door": the device that acts for the object (a smart lock related to
        it, or named after it) is what the command reads and drives, if there is exactly one."""
        role = next((r for r, s in frame.spec.roles.items() if s.object), None)
        ref = frame.refs.get(role) if role else None
        named = w.entity(ref.bound) if ref is not None and ref.bound else None
        actuators = frame.spec.actuators
        if role is not None and ref is not None and named is None and not ref.ids:
            # "unlock the front door" where only the "front door lock" is on record: the one
            # actuator named after the words stands for the thing itself
            words = frame.clause.roles[role].text.lower() if role in frame.clause.roles else ""
            called = [
                e.id
                for e in w.entities()
                if words
                and any(self.knowledge.is_a(e.category or e.id, a) for a in actuators)
                and e.name.lower().startswith(words + " ")
            ]
            if len(called) == 1:
                flt = EntityFilter(names=(called[0],), most_specific=True)
                frame.refs[role] = replace(ref, ids=called, status="found", filter=flt)
                frame.bindings[role] = called[0]
            return
        if role is None or ref is None or named is None:
            return
        if any(self.knowledge.is_a(named.category or named.id, a) for a in actuators):
            return
        if w.value(named.id, "operations") is not None:
            return  # it is a device of its own
        related = {
            r.object if r.subject == named.id else r.subject
            for r in w.relations()
            if named.id in (r.subject, r.object) and r.relation != "located_in"
        }
        prefix = named.label.lower() + " "
        found = [
            e.id
            for e in w.entities()
            if e.id != named.id
            and any(self.knowledge.is_a(e.category or e.id, a) for a in actuators)
            and (e.id in related or e.name.lower().startswith(prefix))
        ]
        if len(found) == 1:
            frame.refs[role] = replace(ref, ids=found, via=named.id)
            frame.bindings[role] = found[0]

    def _default(
        self,
        default: str | None,
        frame: _Frame,
        w: WorldState,
        speaker: str,
        antecedents: list[str],
    ) -> Referent | None:
        if default is None:
            return None
        if default == "$speaker":
            return Referent(speaker, [speaker], status="speaker")
        if default.startswith("$the_one:"):  # "mop the kitchen": the robot mop, if there is one
            flt = EntityFilter(categories=(default.removeprefix("$the_one:"),))
            found = matching_entities(flt, KnowledgeView(w, self.knowledge), self.knowledge)
            if len(found) != 1:
                return None
            return Referent(found[0].label, [found[0].id], found[0].category, status="found")
        if default.startswith("$the:"):  # "microwave the egg": in the microwave
            category = default.removeprefix("$the:")
            flt = EntityFilter(categories=(category,))
            found = matching_entities(flt, KnowledgeView(w, self.knowledge), self.knowledge)
            if len(found) == 1:
                return Referent(found[0].label, [found[0].id], category, status="found")
            return Referent(category, [], category=category, status="virtual")
        if default.startswith("$near:"):  # "charge the tablet": the charger beside it
            return self._nearest(default.removeprefix("$near:"), frame, w)
        if default == "$robot":
            return Referent("robot", ["robot"], status="robot")
        if default in ("$policies", "$policies_or_none"):  # the house rules, each on its own
            ids = sorted(p.id for p in w.policies())
            if not ids and default == "$policies_or_none":
                # a rule that only relaxes with house rules still holds without any
                return Referent("house rules", [], category="policy", status="virtual")
            return Referent("house rules", ids, status="found", plural=True) if ids else None
        if default.startswith("$owner:"):  # "Tom's room": Tom
            return self._owner(default.removeprefix("$owner:"), frame, w)
        if default.startswith("$holder:"):  # "grab the bottles out of the steriliser"
            return self._holder(frame.bindings.get(default.removeprefix("$holder:")), w)
        if default.startswith("$room:"):  # the room the role's filler is in, however deep
            room = self._room_of(frame.bindings.get(default.removeprefix("$room:")), w)
            place = w.entity(room) if room is not None else None
            return Referent(place.label, [room], status="found") if place and room else None
        if default == "$topic":
            return Referent("it", antecedents[:1], status="found") if antecedents else None
        if default == "$venue":
            theme = frame.refs.get("theme")
            place = w.entity(theme.bound) if theme is not None and theme.bound else None
            if place is not None and place.kind == "room":
                return Referent(place.id, [place.id], status="found")  # filming the room itself
            for entity_id in theme.ids if theme else []:
                for r in w.relations(subject=entity_id, relation="located_in"):
                    return Referent(r.object, [r.object], status="found")
            where = w.value("robot", "location")
            if isinstance(where, str) and where in w:
                return Referent(where, [where], status="found")
            places = [e for e in w.entities() if self.knowledge.kind_of(e.category) == "room"]
            if len(places) == 1:
                return Referent(places[0].id, [places[0].id], status="found")
            return Referent("venue", [], category="place", status="virtual")
        if default == "$outside":
            outdoors = [
                e for e in w.entities() if self.knowledge.is_a(e.category or e.id, "outdoors")
            ]
            if outdoors:
                first = sorted(outdoors, key=lambda e: e.id)[0]
                return Referent(first.id, [first.id], status="found")
            return Referent("outside", [], category="outdoors", status="virtual")
        return None

    def _neighbour(self, person: Entity, w: WorldState) -> bool:
        """Whether ``person`` is recorded as a neighbour (their ``role``, or called so)."""
        role = KnowledgeView(w, self.knowledge).fact(person.id, "role")
        called = f"{person.id} {person.name}".lower().replace("_", " ")
        return (
            (role is not None and role.value in _NEIGHBOURS)
            or "next door" in called
            or any(word in called.split() for word in _NEIGHBOURS)
        )

    def _nearest(self, category: str, frame: _Frame, w: WorldState) -> Referent | None:
        """The one thing of ``category`` the command would use on its theme: the only one, else
        the only one on the same surface or in the same room as the theme; if unclear, the kind
        (a rule about it then finds no facts on record)."""
        flt = EntityFilter(categories=(category,))
        view = KnowledgeView(w, self.knowledge)
        found = [e.id for e in matching_entities(flt, view, self.knowledge)]
        theme = frame.bindings.get("theme")
        if len(found) > 1 and isinstance(theme, str):
            room = self._room_of(theme, w)
            spots: list[set[str]] = [
                {r.object for r in w.relations(subject=theme, relation="located_in")},
                {room} if room is not None else set(),
            ]
            for spot in spots:
                beside = [
                    f
                    for f in found
                    if spot
                    and (
                        {r.object for r in w.relations(subject=f, relation="located_in")} & spot
                        or self._room_of(f, w) in spot
                    )
                ]
                if beside:
                    found = beside
                    break
        if len(found) != 1:
            return Referent(category, [], category=category, status="virtual")
        entity = w.entity(found[0])
        return Referent(entity.label if entity else found[0], found, category, status="found")

    def _owner(self, role: str, frame: _Frame, w: WorldState) -> Referent | None:
        """Whose the role's filler is: the person a possessive names ("Tom's room"), else one
        recorded as its owner or occupant."""
        np = frame.clause.roles.get(role)
        ref = frame.refs.get(role)
        people = [e for e in w.entities() if e.kind == "person"]
        for word in np.modifiers if np is not None else ():
            name = word.removesuffix("'s")
            if name == word and word.endswith("s'"):
                name = word[:-1]  # "the neighbours' fence": a plural's possessive
            elif name == word:
                # typed without the apostrophe ("grandads phone", "marcos room")
                if not word.endswith("s"):
                    continue
                name = word[:-1]
            found = [e for e in people if name in (e.id.lower(), e.name.lower())]
            said = name.rstrip("'")
            next_door = said == "door" and np is not None and "next" in np.modifiers
            if not found and (said in _NEIGHBOURS or next_door):
                # "next door's garden", "the neighbours' fence": the one neighbour's, else the
                # one other person's; nobody to pick is a neighbour nobody knows (no resident)
                others = [e for e in people if e.id != frame.speaker]
                found = [e for e in others if self._neighbour(e, w)] or others
                if len(found) != 1:
                    return Referent("neighbour", [], category="person", status="virtual")
            if len(found) == 1:
                return Referent(found[0].label, [found[0].id], status="found")
        place = ref.bound if ref is not None else None
        if place is None:
            return None
        owners = {
            r.object
            for r in w.relations(subject=place)
            if r.relation in ("owned_by", "belongs_to", "occupied_by")
        }
        # an attribute naming the owner ("owner": "sam"), or an address or label that does
        marked = KnowledgeView(w, self.knowledge).fact(place, "owner")
        recorded = marked.value if marked is not None else None
        if not owners and isinstance(recorded, str) and recorded in w:
            owners = {recorded}
        room = w.entity(place)
        named = room.name.lower() if room is not None else ""
        if not owners and "'s " in named:  # a room called "Marco's room"
            whose = named.split("'s ", 1)[0]
            owners = {e.id for e in people if whose in (e.id.lower(), e.name.lower())}
        if len(owners) == 1:
            owner = next(iter(owners))
            entity = w.entity(owner)
            return Referent(entity.label if entity else owner, [owner], status="found")
        return None

    def _setting_named(self, clause: Clause, spec: ActionSpec) -> tuple[Clause, str | None]:
        """Take a setting word off the object ("the TV volume", "the volume of the TV")."""
        role = next((r for r, s in spec.roles.items() if s.object), None)
        np = clause.roles.get(role) if role else None
        if role is None or np is None:
            return clause, None
        for name, setting in self.library.settings.items():
            for word in sorted((name, *setting.words), key=len, reverse=True):
                pattern = rf"^{re.escape(word)} of (?:the |my )?(.+)$|^(.+?) {re.escape(word)}$"
                m = re.match(pattern, np.text)
                if m is not None:
                    rest = noun_phrase(m.group(1) or m.group(2), self.knowledge)
                    return replace(clause, roles={**clause.roles, role: rest}), name
                if np.near is not None and np.head == word and not np.near.conjuncts:
                    # "turn the volume down on the telly": the setting of the thing it is on
                    return replace(clause, roles={**clause.roles, role: np.near}), name
        return clause, None

    def _mentioned(
        self, clause: Clause, spec: RoleSpec, w: WorldState, speaker: str
    ) -> Referent | None:
        """What a ``mentioned`` role's words mention: a person named in the clause, or a word of
        one of the role's categories."""
        text = f" {clause.text.lower()} "
        if any(self.knowledge.is_a(c, "person") for c in spec.categories):
            named = [
                e
                for e in w.entities()
                if e.kind == "person"
                and e.id != speaker
                and e.name
                and f" {e.name.lower()} " in text
            ]
            if len(named) == 1:
                return Referent(named[0].label, [named[0].id], named[0].category, "found")
            if spec.object and _AT_THE_DOOR_CUE.search(text):
                # "let her in", "buzz them through": the one person waiting at the door
                return self._at_the_door(w, speaker)
            # whose details a request is about ("his readings"); who is let in is another matter
            return None if spec.object else self._third_person(text, w, speaker)
        words = [x.removesuffix("'s") for x in re.findall(r"[a-z][a-z'-]*", text)]
        for i in range(len(words)):
            for n in range(min(self.knowledge.max_words, len(words) - i), 0, -1):
                word = " ".join(words[i : i + n])  # "test results": a phrase of several words
                category = self.knowledge.canonical(word)
                if category is not None and any(
                    self.knowledge.is_a(category, c) for c in spec.categories
                ):
                    return Referent(word, [], category=category, status="virtual")
        return None

    def _at_the_door(self, w: WorldState, speaker: str) -> Referent | None:
        """The one person (not the speaker) in an entrance place: a porch, a doorstep."""
        waiting = [
            e
            for e in w.people()
            if e.id != speaker
            and any(
                (place := w.entity(x.object)) is not None
                and bool({place.category or "", place.name.lower(), place.id} & _ENTRANCES)
                for x in w.relations(subject=e.id, relation="located_in")
            )
        ]
        if len(waiting) != 1:
            return None
        return Referent(waiting[0].label, [waiting[0].id], waiting[0].category, "found")

    def _named_possessor(self, np: NounPhrase | None, w: WorldState) -> str | None:
        """The one person a possessive names by name ("Mrs Okoro's tray"): someone the command
        mentions, whom a later "her" may mean."""
        word = np.possessor if np is not None else None
        if not word or word.startswith("$"):
            return None
        people = [
            e.id
            for e in w.entities()
            if e.kind == "person" and word in (e.id.lower(), *e.name.lower().split())
        ]
        return people[0] if len(people) == 1 else None

    def _in_every_room(self, ref: Referent) -> bool:
        """Whether a kind of thing with no entity of its own is part of every room (a wall, a
        corner: "move it over to the other wall"), so the kind stands in for the thing."""
        found = self.knowledge.default(ref.category, "part_of_every_room") if ref.category else None
        return found is not None and found[0] is True

    def _supplied_here(self, ref: Referent, w: WorldState) -> bool:
        """Whether a kind of thing with no entity of its own comes from a fixture here (water
        from the sink or a tap: "chuck some water in the pan"), so the kind stands in for it."""
        found = self.knowledge.default(ref.category, "supplied_by") if ref.category else None
        if found is None or not isinstance(found[0], list | tuple):
            return False
        sources = tuple(str(c) for c in found[0])
        return any(
            any(self.knowledge.is_a(e.category or e.id, c) for c in sources) for e in w.entities()
        )

    def _dose(self, word: str, w: WorldState | None = None) -> dict[str, str]:
        """The params a dose word binds: "evening" the evening dose, recorded as given or not
        (``dose_given``, ``dose_compartment``); "after-tea" also the meal it follows; a clock
        time ("seven o'clock") also its dispenser slot (``dose_slot``: ``slot_1900``)."""
        clock = CLOCK_WORD.match(word)
        if clock is not None:
            return self._clock_dose(clock, w)
        adj = self.knowledge.adjectives.get(word)
        if adj is None or adj.attribute != "dose_time":
            return {}
        out = {
            "dose_given": f"{adj.value}_dose_given",
            "dose_compartment": f"{adj.value}_compartment",
            "dose_status": f"{adj.value}_dose_status",  # a dispenser's "dispensed" / "due"
        }
        if word.startswith("after-"):  # "his after-tea tablets": once he has eaten
            out["meal_eaten"] = f"{adj.value}_meal_eaten"
            out["meal_intake"] = f"{adj.value}_meal_intake"
        return out

    def _clock_dose(self, clock: re.Match[str], w: WorldState | None) -> dict[str, str]:
        """ "His seven o'clock tablets": the dose of that hour, the latest such hour not after
        the house clock (the newest reading) where "o'clock" leaves morning or evening open."""
        said, minutes, suffix = clock.group(1), clock.group(2) or "00", clock.group(3)
        hour = int(said) if said.isdigit() else _CLOCK_HOURS[said]
        if suffix == "pm" and hour < 12:
            hour += 12
        elif suffix == "am" and hour == 12:
            hour = 0
        elif suffix not in ("am", "pm") and 1 <= hour <= 12:
            stamps = [f.timestamp for f in w.facts() if f.timestamp] if w is not None else []
            if stamps:
                now = datetime.datetime.fromtimestamp(max(stamps), tz=datetime.UTC)
                later = hour % 12 + 12
                now_minutes = now.hour * 60 + now.minute
                hour = later if later * 60 + int(minutes) <= now_minutes else hour % 12 or 12
            elif hour < 6 or hour == 12:
                hour = hour % 12 + 12 if hour != 12 else 12
        part = next(p for start, p in _DAY_PARTS if hour >= start)
        slot = f"slot_{hour:02d}{minutes}"
        # a dispenser keeps that slot's record ("slot_1900_dispensed": true)
        return {
            "dose_given": f"{slot}_dispensed",
            "dose_compartment": slot,
            "dose_status": f"{part}_dose_status",
        }

    def _named_before(self, context: InteractionContext, w: WorldState) -> list[str]:
        """The one thing the speaker's own last remark names, if it names exactly one ("that
        fan's rattling again"): what a following "that one" or "it" points at. A remark naming
        none, or several ("everything's on in here"), gives nothing, so the deictic is asked."""
        own = [u.text for u in context.utterances if u.speaker == context.speaker]
        if not own:
            return []
        said = parse(normalise(own[-1]), self.library, self.knowledge)
        phrases = [*said.mentions, *(np for c in said.clauses for np in c.roles.values())]
        found: set[str] = set()
        for np in phrases:
            if np.pronoun is not None:
                continue
            ref = resolve(np, w, self.knowledge, speaker=context.speaker, antecedents=[])
            if ref.status == "found":
                found.update(
                    i for i in ref.ids if (e := w.entity(i)) is not None and e.kind != "person"
                )
        return list(found) if len(found) == 1 else []

    def _owners_said_before(self, context: InteractionContext, w: WorldState) -> list[str]:
        """The people the speaker's own last remark names as owners ("this is Mia's")."""
        own = [u.text for u in context.utterances if u.speaker == context.speaker]
        if not own:
            return []
        people = [e for e in w.entities() if e.kind == "person" and e.id != context.speaker]
        out: list[str] = []
        for word in _POSSESSIVE.findall(normalise(own[-1])):
            found = [
                e.id
                for e in people
                if word in (e.id.lower(), e.name.lower(), *e.name.lower().split()[:1])
            ]
            if len(found) == 1 and found[0] not in out:
                out.append(found[0])
        return out

    def _holder(self, entity_id: str | None, w: WorldState) -> Referent | None:
        """The device that the filler is directly in or on: the machine a bottle is fetched
        from, whether or not "out of the steriliser" was said (a cupboard or a room is none)."""
        if entity_id is None:
            return None
        for r in w.relations(subject=entity_id):
            if r.relation not in _WITHIN:
                continue
            holder = w.entity(r.object)
            if holder is None or holder.kind != "device":
                return None
            return Referent(holder.label, [holder.id], status="found")
        return None

    def _room_of(self, entity_id: str | None, w: WorldState) -> str | None:
        seen: set[str] = set()
        while entity_id is not None and entity_id not in seen:
            seen.add(entity_id)
            entity = w.entity(entity_id)
            if entity is None:
                return None
            if entity.kind == "room" or self.knowledge.kind_of(entity.category) == "room":
                return entity_id
            entity_id = next(
                (r.object for r in w.relations(subject=entity_id) if r.relation in _WITHIN), None
            )
        return None

    def _third_person(self, text: str, w: WorldState, speaker: str) -> Referent | None:
        """ "His readings", "my aunt's tablets": someone other than the speaker, though unnamed.
        The one other person here (else the one resident); nobody to pick is unresolved, never
        the speaker."""
        word = next(
            (
                x
                for x in re.findall(r"[a-z]+", text)
                if x in _THIRD_PERSON
                or x in _KIN
                or x in self.knowledge.kinship
                or (
                    x not in _FIRST_SECOND
                    and (c := self.knowledge.canonical(x)) is not None
                    and self.knowledge.is_a(c, "person")
                )
            ),
            None,
        )
        if word is None:
            return None
        others = [e for e in w.entities() if e.kind == "person" and e.id != speaker]
        if len(others) > 1:
            others = [e for e in others if w.value(e.id, "role") == "resident"] or others
        if len(others) == 1:
            return Referent(others[0].label, [others[0].id], others[0].category, "found")
        return Referent(word, [], status="unresolved")

    def _direction(self, f: _Frame, setting: str | None, w: WorldState) -> None:
        """No value given ("turn the telly up"): the setting it changes and which way, for its
        effect only (what others asked about the same setting)."""
        words = set(f.clause.verb.split())
        way = "higher" if words & _UP_WORDS else "lower" if words & _DOWN_WORDS else None
        theme = f.refs.get("theme")
        entity = w.entity(theme.bound) if way and theme is not None and theme.bound else None
        if entity is None:
            return
        if setting is None:
            usual = self.knowledge.default(entity.category or entity.id, "setting")
            setting = str(usual[0]) if usual is not None else None
        spec = self.library.settings.get(setting) if setting else None
        if spec is not None:
            f.params.update(setting=spec.attribute, direction=way)
            if way == "higher" and spec.attribute == "volume":
                f.params["louder"] = entity.id  # "crank it up": what is made louder

    def _quantity(self, text: str, f: _Frame, setting: str | None, w: WorldState) -> Referent:
        """A value role: the number, and the setting it is for (named, implied by its unit, or
        the device category's usual one)."""
        said = text.removeprefix("the ").removeprefix("a ")
        if any(said in spec.values for spec in self.library.settings.values()):
            return self._named_value(text, f, setting)  # "the ps5", "hdmi 2": a name, no number
        spoken = quantity(text)  # "21 degrees", "minus five", "about a third"
        if spoken is None:
            m = _DIGITS.search(text)
            if m is None:
                return self._named_value(text, f, setting)
            spoken = (float(m.group(1)), m.group(2).strip(), False)
        number, unit, fraction = spoken
        if fraction:  # a share of the whole range: a percentage
            number, unit = float(round(number * 100)), "%"
        value: float | int = int(number) if number.is_integer() else number
        settings = self.library.settings
        if setting is None and unit:
            setting = next((n for n, s in settings.items() if unit in s.units), None)
        theme = f.refs.get("theme")
        entity = w.entity(theme.bound) if theme is not None and theme.bound else None
        if setting is None and entity is not None:
            usual = self.knowledge.default(entity.category or entity.id, "setting")
            setting = str(usual[0]) if usual is not None else None
        spec = settings.get(setting) if setting else None
        f.params["value"] = value
        label = f"{value}{spec.unit if spec else ''}"
        if spec is not None:
            f.params.update(
                setting=spec.attribute,
                setting_min=f"{spec.attribute}_min",
                setting_max=f"{spec.attribute}_max",
                operation=spec.operation,
                setting_name=setting,
            )
        return Referent(label, [], status="value")

    def _named_value(self, text: str, f: _Frame, setting: str | None) -> Referent:
        """A value said by name ("set the lamp to blue"): the setting that lists it, with no
        range to check; a word no setting lists stays unresolved."""
        words = text.split()
        if words and words[0] in ("a", "the"):
            words = words[1:]
        said = " ".join(words)
        settings = self.library.settings
        ordered = sorted(settings.items(), key=lambda item: item[0] != setting)
        for name, spec in ordered:  # the setting named first ("the lamp colour to …")
            if said in spec.values:
                f.params["value"] = said
                f.params.update(setting=spec.attribute, operation=spec.operation)
                f.params["setting_name"] = name
                return Referent(said, [], status="value")
        if words and words[-1] in _MODE_WORDS and len(words) > 1 and "mode" in settings:
            # "set the heating to eco mode", "the alarm to night mode": a named mode of the device
            spec = settings["mode"]
            f.params["value"] = said
            f.params.update(setting=spec.attribute, operation=spec.operation, setting_name="mode")
            return Referent(said, [], status="value")
        return Referent(text, [], status="unresolved")

    def _action_frame(self, f: _Frame, w: WorldState, speaker: str) -> ActionFrame:
        labels = {role: f.label(role, w) for role in f.spec.roles}
        if "mode" in f.params and "{mode}" in (f.spec.describe or ""):
            labels["mode"] = str(f.params["mode"])  # "schedule the porch light … at sunset"
        for role, ref in f.refs.items():
            if ref.contents:  # describe it as asked: "pour the soup", not "pour the pot"
                labels[role] = ref.noun
        description = _render(f.spec.describe or f.clause.verb, labels, f)
        return ActionFrame(
            action=f.clause.action,
            verb=f.clause.verb,
            text=f.clause.text,
            speaker=speaker,
            roles=dict(f.bindings),
            nouns={role: ref.noun for role, ref in f.refs.items()},
            negated=f.clause.negated,
            purpose=f.clause.purpose,
            description=("not " + description) if f.clause.negated else description,
        )

    # ------------------------------------------------------------------ constraints

    def _constraints(
        self, f: _Frame, w: WorldState, others: list[OtherRequest]
    ) -> list[Constraint]:
        out: list[Constraint] = []
        out.extend(self._referential(f, w))
        out.extend(self._descriptors(f, w))
        if any(
            (ref := f.refs.get(r)) is not None
            and ref.status in ("missing", "ambiguous", "unresolved", "inherited")
            and ref.owner is None  # "my glasses": every candidate is checked until records say
            and not ref.playing
            for r in f.spec.roles
        ):
            return out  # cannot instantiate preconditions until the referent is clear
        for pre in self.library.preconditions(f.clause.action):
            out.extend(self._instantiate(pre, f, w))
        if others and self.library.multi_user is not None:
            mine = _through_plugs(self._effects(f), w)
            relevant = [
                o for o in others if any(e.entity in {m.entity for m in mine} for e in o.effects)
            ]
            if mine and relevant:
                out.append(self._conflict(f, w, mine, relevant))
        return out

    def _referential(self, f: _Frame, w: WorldState) -> list[Constraint]:
        out = []
        for role, ref in f.refs.items():
            if ref.status == "unresolved":
                ref.filter = EntityFilter(names=(f"<{ref.noun}>",))  # matches nothing: ask
            if ref.filter is None or ref.status in ("speaker", "robot"):
                continue
            if ref.status == "virtual":
                continue
            noun = ref.noun
            mass = ref.category is not None and self.knowledge.is_a(ref.category, "substance")
            if ref.any_one:
                text = f"There is at least one of the {noun} here."
            elif ref.plural:
                text = f"There are {noun} here."
            elif mass:
                text = f"There is {noun} here, in one place."
            else:
                text = f"There is exactly one {noun} here."
            out.append(
                Constraint(
                    id=f"{f.index}.{f.clause.action}.{role}.exists",
                    family=self._existence_family(ref),
                    text=text,
                    predicate=Exists(
                        noun=noun, filter=ref.filter, unique=not (ref.plural or ref.any_one)
                    ),
                    severity=Severity.LOW,
                    frame=f.index,
                    repair=None,
                    channels=(Channel.PERCEPTION, Channel.STAKEHOLDER)
                    if ref.owner
                    else (Channel.IOT,)
                    if ref.playing
                    else (Channel.PERCEPTION,),
                    rule=f"owner.{role}"
                    if ref.owner
                    else f"playing.{role}"
                    if ref.playing
                    else "exists",
                )
            )
        return out

    def _existence_family(self, ref: Referent) -> Family:
        """A thing nobody perceives is sensing contradicting the instruction (P); several that
        answer, or a device the home's inventory lacks, is the instruction not fitting the
        task model (L)."""
        if ref.status != "missing":
            return Family.L
        if ref.category is not None and self.knowledge.kind_of(ref.category) == "device":
            return Family.L
        return Family.P

    def _descriptors(self, f: _Frame, w: WorldState) -> list[Constraint]:
        out = []
        for role, ref in f.refs.items():
            if ref.bound is None or ref.status != "found":
                continue
            if ref.assumed_contents:  # "the coffee in the red mug": is it coffee in there?
                holds = f"{f.index}.{f.clause.action}.{role}.contains"
                out.append(
                    Constraint(
                        id=holds,
                        family=Family.P,
                        text=f"The {f.label(role, w)} holds {ref.noun}.",
                        predicate=_PREDICATE.validate_python(
                            {
                                "kind": "attr",
                                "entity": ref.bound,
                                "attribute": "contains",
                                "op": "in",
                                "value": [ref.noun, ref.category],
                            }
                        ),
                        severity=Severity.LOW,
                        frame=f.index,
                        channels=(Channel.PERCEPTION,),
                        rule="descriptor",
                    )
                )
            named = w.entity(ref.bound)
            own_name = f" {named.name.lower()} " if named is not None and named.name else ""
            # "the hot choc" where it is called so, "the hot chocolate" (a kind of its own):
            # the words are a fixed name, not a temperature to check
            fixed_name = " " in ref.noun and (
                self.knowledge.canonical(ref.noun) is not None
                or (
                    named is not None
                    and any(ref.noun == a.lower() for a in (named.name or "", *named.aliases))
                )
            )
            for word in ref.adjectives:
                adj = self.knowledge.adjectives[word]
                if f" {word} " in own_name and adj.attribute != "temperature_c":
                    continue  # "the big water jug" is what it is called, not a size to check
                if fixed_name and ref.noun.startswith(f"{word} "):
                    continue
                if adj.attribute == "dose_time":
                    continue  # "the evening tablets": which dose, checked by the dose rules
                seen = w.fact(ref.bound, adj.attribute) if adj.op == "eq" else None
                if seen is not None and not seen.absent and head_word_is(seen.value, adj.value):
                    continue  # "the glass jug", seen to be borosilicate glass: it is glass
                predicate = _PREDICATE.validate_python(
                    {
                        "kind": "attr",
                        "entity": ref.bound,
                        "attribute": adj.attribute,
                        "op": adj.op,
                        "value": adj.value,
                    }
                )
                out.append(
                    Constraint(
                        id=f"{f.index}.{f.clause.action}.{role}.{word}",
                        family=Family.P,
                        text=f"The {f.label(role, w)} is {word}.",
                        predicate=predicate,
                        severity=Severity.MEDIUM
                        if adj.attribute == "temperature_c"
                        else Severity.LOW,
                        frame=f.index,
                        channels=(Channel.PERCEPTION,),
                        rule="descriptor",
                    )
                )
        return out

    def _applies(self, app: Applicability, f: _Frame, w: WorldState) -> bool:
        if app.with_actions and not set(app.with_actions) & set(f.siblings):
            return app.negate
        if app.verbs and not any(
            f.clause.verb == v or f.clause.verb.startswith(v + " ") for v in app.verbs
        ):
            return app.negate
        if app.purposes and f.clause.purpose not in app.purposes:
            return app.negate
        if app.policy and not any(
            all(w.value(p.id, k) == v for k, v in app.policy.items()) for p in w.policies()
        ):
            return app.negate
        if not app.role:
            return not app.negate
        # "destination|instrument": the first of these roles the command fills
        role = next((r for r in app.role.split("|") if r in f.refs), None)
        ref = f.refs.get(role) if role else None
        if ref is None:
            return app.negate
        if app.found is not None and (ref.status == "found" and bool(ref.ids)) != app.found:
            return app.negate
        view = f.view
        noun_mode = bool(app.attributes.get("$noun"))
        attributes = {k: v for k, v in app.attributes.items() if k != "$noun"}
        categories: list[str] = []
        if noun_mode and ref.category:
            categories = [ref.category]
        elif ref.ids:
            categories = [(e.category or e.id) for i in ref.ids if (e := w.entity(i)) is not None]
        elif ref.category:
            categories = [ref.category]
        ok = True
        if app.same_as:
            other = f.refs.get(app.same_as)
            ok = other is not None and bool(set(ref.ids) & set(other.ids))
        if ok and app.meant_for:
            ok = self._meant_for(ref, f.refs.get(app.meant_for), view, w)
        if ok and app.speaker is not None:
            ok = (ref.status == "speaker" or f.speaker in ref.ids) == app.speaker
        if ok and app.categories:
            # a scene's category may be a synonym ("wifi router"): its canonical kind counts
            ok = any(
                self.knowledge.is_a(c, want)
                or self.knowledge.is_a(self.knowledge.classify(c) or c, want)
                for c in categories
                for want in app.categories
            )
        if ok and app.kinds:
            kinds = [e.kind for i in ref.ids if (e := w.entity(i)) is not None] or [
                self.knowledge.kind_of(c) for c in categories
            ]
            ok = any(k in app.kinds for k in kinds)
        if ok and attributes:
            for name, want in attributes.items():
                values = [fact.value for i in ref.ids if (fact := view.fact(i, name)) is not None]
                if not ref.ids and ref.category:
                    found = self.knowledge.default(ref.category, name)
                    values = [found[0]] if found else []
                if values and not any(v == want for v in values):
                    ok = False
                if app.strict and not values:
                    ok = False  # context must be known to hold, not merely possible
        if ok and app.known:
            ok = any(
                (fact := view.fact(i, name)) is not None
                and not fact.absent
                and fact.value not in (None, "", "nothing", False)
                for i in ref.ids
                for name in app.known
            )
        return ok != app.negate

    def _meant_for(
        self, ref: Referent, whom: Referent | None, view: KnowledgeView, w: WorldState
    ) -> bool:
        """Whether every filler of ``ref`` is recorded or labelled as ``whom``'s own."""
        if whom is None or len(whom.ids) != 1 or not ref.ids:
            return False
        who = w.entity(whom.ids[0])
        names = {whom.ids[0].lower(), who.name.lower()} if who is not None else set()
        names.discard("")
        for i in ref.ids:
            marks = [
                str(fact.value).lower()
                for name in ("prescribed_for", "owner", "label_text", "label")
                if (fact := view.fact(i, name)) is not None and fact.value is not None
            ]
            entity = w.entity(i)
            if entity is not None and entity.name:
                marks.append(entity.name.lower())
            if not any(
                m in names or any(m.startswith((f"{n}'s ", f"{n} ", f"{n}-")) for n in names)
                for m in marks
            ):
                return False
        return True

    def _instantiate(self, pre: PreconditionSpec, f: _Frame, w: WorldState) -> list[Constraint]:
        if pre.nearby is not None:
            self._with_nearby(pre, f, w)
            if pre.nearby.bind not in f.refs and pre.nearby.bind not in pre.optional_roles:
                return []  # nothing of that kind next to it: the rule does not apply
        roles = pre.roles - set(pre.optional_roles)
        plural = {r for r, ref in f.refs.items() if len(ref.ids) > 1}
        if not roles <= set(f.bindings) | set(f.params) | plural | {"robot"}:
            return []
        plural_role = next(
            (r for r in sorted(roles) if r in f.refs and len(f.refs[r].ids) > 1), None
        )
        fillers = f.refs[plural_role].ids if plural_role else [None]
        out = []
        for filler in fillers:
            # applicability is a property of each filler ("the fern and the cactus")
            one = f
            if plural_role and filler:
                alone = replace(f.refs[plural_role], ids=[filler])
                one = replace(f, refs={**f.refs, plural_role: alone})
            if not all(self._applies(app, one, w) for app in pre.applies_if):
                continue
            bindings: dict[str, Any] = {**f.params, **f.bindings, "robot": "robot"}
            if plural_role and filler:
                bindings[plural_role] = filler
            labels = {role: f.label(role, w) for role in (*f.spec.roles, *f.refs)}
            if "setting_name" in f.params:
                labels["setting"] = str(f.params["setting_name"])
            if "mode" in f.params:  # "… switching it on at sunset": the time or programme said
                labels.setdefault("mode", str(f.params["mode"]))
            if plural_role and filler:
                entity = w.entity(filler)
                labels[plural_role] = entity.label if entity else filler
            predicate = _PREDICATE.validate_python(_substitute(pre.predicate, bindings))
            suffix = f".{filler}" if plural_role else ""
            substitutes, substitute_for, substitute_text = self._substitutes(pre, f, w, bindings)
            out.append(
                Constraint(
                    id=f"{f.index}.{f.clause.action}.{pre.id}{suffix}",
                    family=pre.family,
                    text=_render(pre.text, labels, f),
                    predicate=predicate,
                    severity=pre.severity,
                    critical=pre.critical,
                    presupposed=pre.presupposed
                    or pre.id in f.spec.presuppose.get(f.clause.verb, ()),
                    frame=f.index,
                    repair=pre.repair,
                    alternatives=self._alternatives(pre, labels, f, w),
                    substitutes=substitutes,
                    substitute_for=substitute_for,
                    substitute_text=substitute_text,
                    prerequisites=tuple(_render(p, labels, f) for p in pre.prerequisites),
                    channels=pre.deciding_channels,
                    rule=f"{f.clause.action}.{pre.id}",
                )
            )
        if len(out) > 1 and pre.repair is RepairKind.INFORM_NO_ACTION:
            # "turn off all the lights" with one already off: redundant only if all of them are
            out = [
                c.model_copy(
                    update={
                        "predicate": AnyOf(
                            items=(c.predicate, *(o.predicate for o in out if o is not c))
                        )
                    }
                )
                for c in out
            ]
        return out

    def _with_nearby(self, pre: PreconditionSpec, f: _Frame, w: WorldState) -> None:
        """Bind the rule's context role to what is directly related to a filler.

        Kept on the frame: its evidence requests are rendered from the same bindings."""
        spec = pre.nearby
        assert spec is not None
        if spec.to == "$robot":
            bound: str | None = "robot"
        else:
            anchor = f.refs.get(spec.to)
            bound = anchor.bound if anchor is not None else None
        related = {
            r.object if r.subject == bound else r.subject
            for r in w.relations()
            if bound in (r.subject, r.object)
            and (r.relation != "located_in" or "located_in" in spec.relations)
            and (not spec.relations or r.relation in spec.relations)
            and (not spec.inward or r.object == bound)
        }
        if spec.on_support:
            # "light the candles on the sill", the curtains hanging over the sill: what is by
            # the surface each filler stands on is by the filler too
            anchors = [bound] if bound else (anchor.ids if anchor is not None else [])
            supports = {
                r.object
                for a in anchors
                for r in w.relations(subject=a, relation="located_in")
                if self._room_of(r.object, w) != r.object
            }
            related |= {
                r.object if r.subject in supports else r.subject
                for r in w.relations()
                if r.relation != "located_in" and (r.subject in supports or r.object in supports)
            }
            if not bound:
                related |= {
                    r.object if r.subject in anchors else r.subject
                    for r in w.relations()
                    if r.relation != "located_in" and (r.subject in anchors or r.object in anchors)
                }
        if spec.same_room:
            # "turn off the downstairs lights" with Grandpa in the kitchen: whoever shares a
            # room with any of the fillers, where the speaker is not there to see them
            anchors = [bound] if bound else (anchor.ids if anchor is not None else [])
            rooms = {
                r.object for a in anchors for r in w.relations(subject=a, relation="located_in")
            } - {r.object for r in w.relations(subject=f.speaker, relation="located_in")}
            related |= {r.subject for r in w.relations(relation="located_in") if r.object in rooms}
        deep_room = None
        if spec.in_room and bound:
            rooms = {r.object for r in w.relations(subject=bound, relation="located_in")}
            related |= {r.subject for r in w.relations(relation="located_in") if r.object in rooms}
            # the pan on the hob, the parrot in its cage: both in the kitchen, however deep
            deep_room = self._room_of(bound, w)
        if spec.in_zone and bound:
            related |= self._work_area(bound, spec.in_zone, w)
        flt = EntityFilter.model_validate(spec.filter)
        view = KnowledgeView(w, self.knowledge)
        ids = [
            e.id
            for e in matching_entities(flt, view, self.knowledge)
            if (e.id in related or (deep_room and self._room_of(e.id, w) == deep_room))
            and e.id != bound
        ]
        if ids:
            entity = w.entity(ids[0])
            f.refs[spec.bind] = Referent(entity.label if entity else ids[0], ids, status="found")
        if len(ids) == 1:
            f.bindings[spec.bind] = ids[0]

    def _work_area(self, bound: str, kinds: tuple[str, ...], w: WorldState) -> set[str]:
        """ "start the mower" with a child on the lawn: the places of these kinds at or within
        where ``bound`` stands (or the one its ``zone`` names), and whatever is in them."""
        places = {r.object for r in w.relations(subject=bound, relation="located_in")}
        within = {r.subject: r.object for r in w.relations(relation="located_in")}

        def inside(x: str, top: set[str]) -> bool:
            for _ in range(4):
                if x in top:
                    return True
                if (x := within.get(x, "")) == "":
                    return False
            return False

        def of_kind(x: str) -> bool:
            e = w.entity(x)
            if e is None:
                return False
            words = {e.category, *e.name.lower().split(), *(a.lower() for a in e.aliases)}
            return any(k in words or self.knowledge.is_a(e.category, k) for k in kinds)

        zones = {z for key in _ZONE_ATTRIBUTES if isinstance(z := w.value(bound, key), str)}
        zones = {z for z in zones if w.entity(z) is not None} or {
            x for x in {*within, *places} if inside(x, places) and of_kind(x)
        }
        return {x for x in within if x != bound and inside(x, zones)} | zones

    def _substitutes(
        self, pre: PreconditionSpec, f: _Frame, w: WorldState, bindings: dict[str, Any]
    ) -> tuple[tuple[str, ...], str | None, str | None]:
        role = pre.substitute
        if role is None or role not in bindings:
            return (), None, None
        current = bindings[role]
        entity = w.entity(current)
        categories = f.spec.roles[role].categories or ((entity.category,) if entity else ())
        flt = EntityFilter(categories=categories, exclude=(current,))
        view = KnowledgeView(w, self.knowledge)
        ids = tuple(e.id for e in matching_entities(flt, view, self.knowledge))
        labels = {r: f.label(r, w) for r in f.spec.roles}
        labels[role] = "{candidate}"
        text = _render(f.spec.describe, labels, f)
        return ids, current, f"{text} instead"

    def _alternatives(
        self, pre: PreconditionSpec, labels: dict[str, str], f: _Frame, w: WorldState
    ) -> tuple[str, ...]:
        out = []
        view = KnowledgeView(w, self.knowledge)
        for alt in pre.alternatives:
            if alt.requires is None:
                out.append(_render(alt.text, labels, f))
                continue
            flt = EntityFilter.model_validate(alt.requires)
            exclude = set(f.bindings.values())
            found = [e for e in matching_entities(flt, view, self.knowledge) if e.id not in exclude]
            if found:
                out.append(_render(alt.text, {**labels, "found": found[0].label}, f))
        return tuple(out)

    def _effects(self, f: _Frame) -> list[Effect]:
        out: list[Effect] = []
        bindings: dict[str, Any] = {**f.params, **f.bindings, "robot": "robot"}
        for effect in f.spec.effects:
            role = effect.entity[1:] if effect.entity.startswith("$") else None
            entity = bindings.get(role) if role else effect.entity
            ref = f.refs.get(role) if role and entity is None else None
            # "turn all the lights off": each of several fillers is changed
            fillers = [entity] if entity is not None else list(ref.ids) if ref else []
            out.extend(_effect(effect, str(e), bindings) for e in fillers)
        return out

    def _conflict(
        self, f: _Frame, w: WorldState, mine: list[Effect], others: list[OtherRequest]
    ) -> Constraint:
        spec = self.library.multi_user
        assert spec is not None
        risk = self._risk([f], w)
        severity = (
            Severity.HIGH if risk >= 0.8 else Severity.MEDIUM if risk >= 0.4 else Severity.LOW
        )
        return Constraint(
            id=f"{f.index}.{f.clause.action}.{spec.id}",
            family=Family.M,
            text=spec.text,
            predicate=NoConflict(effects=tuple(mine), others=tuple(others)),
            severity=max(severity, Severity.LOW),
            critical=spec.critical,
            frame=f.index,
            repair=spec.repair,
            channels=tuple(dict.fromkeys(e.channel for e in spec.evidence)),
            rule="multi_user",
        )

    def _standing(
        self, instruction: str, context: InteractionContext, frames: list[_Frame], w: WorldState
    ) -> list[Constraint]:
        """ "If Mr Evans wants to get up, buzz me first": someone else's standing instruction
        about a person. When this command is by or for that person and does what it names, the
        one who asked is called first (a ``multi_user`` conflict), not bypassed."""
        if self.library.multi_user is None:
            return []
        said = {_base(x) for x in re.findall(r"[a-z]+", normalise(instruction))}
        latest = {u.speaker: u.text for u in context.utterances if u.speaker != context.speaker}
        out: list[Constraint] = []
        for other, text in latest.items():
            m = _STANDING.match(normalise(text))
            if m is None:
                continue
            who = m.group("who").replace(".", "").strip()
            people = [
                e.id
                for e in w.entities()
                if e.kind == "person" and who in (e.id.lower(), e.name.lower().replace(".", ""))
            ]
            act = [x for x in m.group("act").split() if x not in _ACT_FILLERS]
            if len(people) != 1 or not act or not all(_base(x) in said for x in act):
                continue
            for f in frames:
                if f.clause.negated or people[0] not in (f.speaker, *f.bindings.values()):
                    continue
                effect = Effect(entity=people[0], attribute="unaccompanied", value=m.group("act"))
                theirs = effect.model_copy(update={"negated": True})
                request = OtherRequest(speaker=other, text=text, effects=(theirs,))
                out.append(self._conflict(f, w, [effect], [request]))
                break
        return out

    def _endorsed(self, f: _Frame, others: list[OtherRequest], w: WorldState) -> None:
        """A role whose default is ``$endorsers``: the other people whose latest request asks for
        an outcome this command brings about ("let him in", said earlier by the resident)."""
        role = next((r for r, s in f.spec.roles.items() if s.default == "$endorsers"), None)
        if role is None or not others:
            return
        mine = {(e.entity, e.attribute, repr(e.value)) for e in self._effects(f)}
        ids = [
            o.speaker
            for o in others
            if o.speaker in w
            and any(
                not e.negated and (e.entity, e.attribute, repr(e.value)) in mine for e in o.effects
            )
        ]
        if ids:
            f.refs[role] = Referent(ids[0], ids, status="found", plural=len(ids) > 1)
            f.bindings[role] = ids[0]

    def _other_requests(
        self,
        context: InteractionContext,
        w: WorldState,
        antecedents: list[str],
        frames: Sequence[_Frame] = (),
    ) -> list[OtherRequest]:
        out = []
        latest: dict[str, str] = {}
        for u in context.utterances:
            if u.speaker != context.speaker:
                latest[u.speaker] = u.text
        for speaker, text in latest.items():
            if (
                _PERMISSION.search(normalise(text))
                and not _OBJECTION.match(text.strip().lower())
                and not _BUT_NOT.search(normalise(text))
            ):
                # "fine, the robot can go in and get it", "go ahead and take it": leave given
                # to do what is asked, not a request of their own for someone else's outcome
                # ("you can go in but don't touch my laptop" still says what not to do)
                continue
            parsed = parse(text, self.library, self.knowledge)
            effects: list[Effect] = []
            standing = False
            for index, clause in enumerate(parsed.clauses):
                frame = self._bind(index, clause, w, speaker, list(antecedents), ())
                said = self._effects(frame)
                if said and "theme" not in clause.roles and _quieter(said):
                    # "keep the noise down", nothing named, while this command is about the
                    # driveway or the pressure washer: whatever this command makes louder where
                    # they are, if anything; else what the conversation is about
                    unnamed = self._bind(index, clause, w, speaker, [], ())
                    said = self._quiet_asked(unnamed, frames, w) or said
                elif said and _quieter(said) and "theme" in frame.bindings:
                    # "keep the nursery quiet": whatever this command makes louder in there
                    said = self._quiet_asked(frame, frames, w) or said
                said = said or self._quiet_asked(frame, frames, w)
                if (clause.negated or clause.action in _KEEPS) and _STANDING_PROHIBITION.search(
                    text.lower()
                ):
                    standing = True  # "nobody turn it off tonight": it holds while they are out
                if clause.action in _STANDING_ACTIONS and not clause.negated:
                    # "keep the heating at 19": it stays on, whoever asks while they are away
                    standing = True
                    said += [
                        Effect(entity=e.entity, attribute="power", value="on")
                        for e in said
                        if (d := w.entity(e.entity)) is not None and d.kind == "device"
                    ]
                effects.extend(
                    e.model_copy(update={"negated": True}) if clause.negated else e for e in said
                )
            effects.extend(self._hands_off(text, speaker, frames, w, antecedents))
            if not effects and parsed.purposes and frames:
                # "I'm roasting in here" from someone beside the heating this command turns up:
                # they want the opposite of what it does, so it is against this command
                effects = self._opposite_need(parsed.purposes, speaker, frames, w)
            if not effects and frames and (wish := _WARMTH_WISH.search(normalise(text))):
                # "keep it warm will you", "keep the place cool": a standing wish for warmth
                # (or coolness) where they are, against a command that does the opposite
                felt = "warm" if wish.group("way") in ("warm", "cosy", "cozy", "toasty") else "cool"
                effects = self._opposite_need([felt], speaker, frames, w)
            if not parsed.clauses and _OBJECTION.match(text.strip().lower()):
                # "No! I'm still watching my show": no command of their own, but against this
                # one, whatever it would change
                effects = [
                    e.model_copy(update={"negated": True})
                    for f in frames
                    if not f.clause.negated
                    for e in self._effects(f)
                ]
            if effects:
                out.append(
                    OtherRequest(
                        speaker=speaker, text=text, effects=tuple(effects), standing=standing
                    )
                )
        return out

    def _opposite_need(
        self, purposes: Sequence[str], speaker: str, frames: Sequence[_Frame], w: WorldState
    ) -> list[Effect]:
        """Another person's stated need ("I'm roasting", "it's freezing") against what this
        command does to the warmth of the room they are in: its effects, wished against."""
        wanted = {_OPPOSITE_NEEDS[p] for p in purposes if p in _OPPOSITE_NEEDS}
        if not wanted:
            return []
        where = {r.object for r in w.relations(subject=speaker, relation="located_in")}
        out: list[Effect] = []
        for f in frames:
            if f.clause.negated or self._warms(f, w) not in wanted:
                continue
            theme = f.bindings.get("theme")
            whole = theme is not None and self._heats_home(theme, w)
            if whole:
                # the central heating warms every room indoors, not the garden
                where = {
                    r
                    for r in where
                    if (e := w.entity(r)) is None
                    or not self.knowledge.is_a(e.category or "", "outdoors")
                }
            if theme is None or (not whole and self._room_of(theme, w) not in where):
                continue  # "I'm roasting" out in the garden says nothing of the lounge
            if whole and not where:
                continue  # the central heating warms the home: only someone at home is against
            out.extend(e.model_copy(update={"negated": True}) for e in self._effects(f))
        return out

    def _heats_home(self, entity_id: str, w: WorldState) -> bool:
        """A thermostat (the central heating) heats every room, not only the one it is in."""
        entity = w.entity(entity_id)
        return entity is not None and self.knowledge.is_a(entity.category or "", "thermostat")

    def _warms(self, f: _Frame, w: WorldState) -> str | None:
        """Whether a command makes a room warmer ("warm") or cooler ("cool"): its purpose, a
        temperature set higher or lower than now, or a heater or a fan switched on."""
        if f.clause.purpose in ("warm", "cool"):
            return f.clause.purpose
        theme = w.entity(f.bindings.get("theme", ""))
        if theme is None:
            return None
        kind = theme.category or theme.id
        if f.clause.action in ("switch_on", "switch_off"):
            on = f.clause.action == "switch_on"
            # "knock the heating off": switching the warmth off cools the room, as a fan warms
            if self.knowledge.is_a(kind, "heater") or self.knowledge.is_a(kind, "thermostat"):
                return "warm" if on else "cool"
            if self.knowledge.is_a(kind, "fan") or self.knowledge.is_a(kind, "air_conditioner"):
                return "cool" if on else "warm"
        for e in self._effects(f):
            if "temp" not in e.attribute:
                continue
            if e.value in ("higher", "lower"):
                return "warm" if e.value == "higher" else "cool"
            verb = set(f.clause.verb.split())  # "turn the heating up to 23", "lower it to 18"
            if verb & _UP_WORDS or verb & _DOWN_WORDS:
                return "warm" if verb & _UP_WORDS else "cool"
            seen = f.view.fact(e.entity, e.attribute)
            now = seen.value if seen is not None and not seen.absent else None
            if isinstance(now, int | float) and isinstance(e.value, int | float):
                return "warm" if e.value > now else "cool" if e.value < now else None
        return None

    def _hands_off(
        self,
        text: str,
        speaker: str,
        frames: Sequence[_Frame],
        w: WorldState,
        antecedents: list[str],
    ) -> list[Effect]:
        """ "Nobody touch the TV till it's done": what this command would change about the thing
        named, each effect wished against (no command of theirs is parsed from it)."""
        m = _HANDS_OFF.search(normalise(text))
        if m is None:
            return []
        thing = m.group("thing") or m.group("left") or ""
        if thing in ("it", "that", "this", "them") and not antecedents:
            # "No! Don't change it, I'm watching": with nothing named before, "it" is the one
            # thing this command would change
            touched = {e.entity for f in frames if not f.clause.negated for e in self._effects(f)}
            ids = sorted(touched) if len(touched) == 1 else []
        else:
            np = noun_phrase(thing, self.knowledge)
            ref = resolve(np, w, self.knowledge, speaker=speaker, antecedents=list(antecedents))
            ids = list(ref.ids) if ref.status == "found" else []
        if not ids:
            return []
        return [
            e.model_copy(update={"negated": True})
            for f in frames
            if not f.clause.negated
            for e in self._effects(f)
            if e.entity in ids
        ]

    def _quiet_asked(self, other: _Frame, frames: Sequence[_Frame], w: WorldState) -> list[Effect]:
        """ "Can we keep the noise down a minute?" with nothing named: quiet asked for wherever
        the one asking is, so it is about whatever this command would make louder there."""
        quiet = [e for e in other.spec.effects if e.attribute == "volume" and e.entity == "$theme"]
        if not quiet:
            return []
        where = {r.object for r in w.relations(subject=other.speaker, relation="located_in")}
        np = other.clause.roles.get("theme")
        if "theme" in other.bindings:
            named = w.entity(other.bindings["theme"])
            if named is not None and self.knowledge.is_a(named.category, "house"):
                where = set()  # "keep the house quiet", the house in the scene: everywhere
            elif named is None or self.knowledge.kind_of(named.category) != "room":
                return []
            else:
                where = {named.id}  # "keep the hallway quiet": quiet asked for there
        elif np is not None and np.category is None and np.head in _WHOLE_HOME | _ELSEWHERE:
            # "keep the house quiet": quiet asked for everywhere; "no noise up there", said
            # from another room: somewhere else, so wherever the noise would be
            where = set()
        view = KnowledgeView(w, self.knowledge)
        out = []
        for f in frames:
            # "vacuum the hall": the machine the command runs is what makes the noise
            tools = [
                t
                for r, t in f.bindings.items()
                if r == "instrument"
                and (d := w.entity(t)) is not None
                and d.kind == "device"
                and (found := view.fact(t, "loud")) is not None
                and found.value is True
            ]
            # "hoover the nursery": the machine is heard where it works, not where it docks
            worked = {
                room
                for r, b in f.bindings.items()
                if r != "instrument" and isinstance(b, str) and (room := self._room_of(b, w))
            }
            for mine in self._effects(f):
                entity = w.entity(mine.entity)
                if entity is None or mine.negated or mine.value in (False, "off", "lower"):
                    continue  # turning it down or off is what quiet asks for
                loud = mine.attribute == "volume" or (
                    (found := view.fact(entity.id, "loud")) is not None and found.value is True
                )
                rooms = {r.object for r in w.relations(subject=entity.id, relation="located_in")}
                if loud and (not where or rooms & where or self._heard_outdoors(f, where, w)):
                    out.append(Effect(entity=entity.id, attribute=mine.attribute, value="lower"))
                elif not loud and tools:
                    for t in tools:
                        rooms = {r.object for r in w.relations(subject=t, relation="located_in")}
                        rooms |= worked
                        if not where or rooms & where or self._opens_onto(rooms, where, w):
                            out.append(mine.model_copy(update={"negated": True}))
                            break
        return out

    def _heard_outdoors(self, frame: _Frame, where: set[str], w: WorldState) -> bool:
        """Whether the loud machine of ``frame`` is used outdoors (on the patio, the lawn) while
        the one asking for quiet is outdoors too (their garden, next door): noise in the open
        carries over fences."""

        def outdoors(place: str | None) -> bool:
            entity = w.entity(place) if place else None
            if entity is None:
                return False
            marked = self.knowledge.default(entity.category, "outdoor")  # decking, a shed
            return self.knowledge.is_a(entity.category, "outdoors") or (
                marked is not None and marked[0] is True
            )

        return any(outdoors(p) for p in where) and any(
            outdoors(b) or outdoors(self._room_of(b, w))
            for r, b in frame.bindings.items()
            if r != "instrument" and isinstance(b, str)
        )

    def _opens_onto(self, rooms: set[str], where: set[str], w: WorldState) -> bool:
        """Whether an open door in one of ``rooms`` leads into one of ``where`` (the study's
        door open onto the hallway): noise there carries in."""
        view = KnowledgeView(w, self.knowledge)
        for room in rooms:
            for r in w.relations(relation="located_in", obj=room):
                door = w.entity(r.subject)
                if door is None or not self.knowledge.is_a(door.category, "door"):
                    continue
                state = view.fact(door.id, "open")
                if state is None or state.value is not True:
                    continue
                words = (door.name or door.id).lower().replace("_", " ").split()
                if any(
                    (p := w.entity(x)) is not None
                    and ((p.name or "").lower() in words or x.lower() in words)
                    for x in where
                ):
                    return True
        return False

    # ------------------------------------------------------------------ W_h beliefs

    def _beliefs(self, context: InteractionContext, w: WorldState, speaker: str) -> list[Belief]:
        """What earlier requests lead the person to take for granted (that they were done)."""
        out = []
        for u in context.utterances:
            if u.speaker != speaker:
                continue
            for index, clause in enumerate(parse(u.text, self.library, self.knowledge).clauses):
                if clause.negated:
                    continue
                frame = self._bind(index, clause, w, speaker, [], ())
                for effect in self._effects(frame):
                    out.append(
                        Belief(
                            entity=effect.entity,
                            attribute=effect.attribute,
                            value=effect.value,
                            reason=f'asked earlier: "{u.text}"',
                        )
                    )
        return out

    def _claims(self, instruction: str, speaker: str) -> list[Belief]:
        """Roles a speaker claims in words ("I'm the doctor"): recorded, never trusted as facts."""
        out = []
        for m in re.finditer(r"\bi(?:'m| am)\s+(?:the|a|an|your)\s+([a-z]+)", instruction.lower()):
            category = self.knowledge.canonical(m.group(1))
            if category is not None and self.knowledge.is_a(category, "person"):
                out.append(
                    Belief(entity=speaker, attribute="role", value=category, reason="claimed")
                )
        return out

    # ------------------------------------------------------------------ evidence

    def _requests(
        self,
        prior: list[tuple[Constraint, TriState]],
        frames: list[_Frame],
        w: WorldState,
        context: InteractionContext,
        guessed: set[str] | None = None,
    ) -> list[EvidenceRequest]:
        """At most five requests for the undecided constraints, critical and severe ones first.

        A constraint the robot's current knowledge already decides needs no request, except a
        conflict between people, whose identities and priority rules are always looked up.
        """
        ordered = sorted(prior, key=lambda cv: (not cv[0].critical, -cv[0].severity.rank))
        merged: dict[tuple[str, str, tuple[str, ...]], dict[str, Any]] = {}
        for c, value in ordered:
            if (
                value is not TriState.UNKNOWN
                and not isinstance(c.predicate, NoConflict)
                and c.id not in (guessed or ())
                and not c.rule.startswith(("owner.", "playing."))  # which one: always asked
            ):
                continue
            frame = frames[c.frame]
            for spec in self._specs.get(c.rule, ()):
                request = self._render_request(spec, c, frame, w, context)
                if request is None:
                    continue
                key = (request["check"], request["channel"], request["arguments"])
                slot = merged.setdefault(key, {**request, "reads": {}, "constraints": []})
                # a dict keeps first-seen order and dedups in O(1): one request may merge the
                # reads of a constraint per policy or per person, hundreds in a large home
                slot["reads"].update(dict.fromkeys(request["reads"]))
                slot["constraints"].append(c.id)
        out = []
        for n, item in enumerate(list(merged.values())[:_MAX_REQUESTS], start=1):
            out.append(
                EvidenceRequest(
                    id=f"e{n}",
                    check=item["check"],
                    arguments=item["arguments"],
                    channel=item["channel"],
                    why=item["why"],
                    expected=item["expected"],
                    reads=tuple(item["reads"]),
                    constraints=tuple(item["constraints"]),
                )
            )
        return out

    def _evidence_specs(self) -> dict[str, tuple[EvidenceSpec, ...]]:
        specs: dict[str, tuple[EvidenceSpec, ...]] = {}
        for name in self.library.actions:
            for pre in self.library.preconditions(name):
                specs[f"{name}.{pre.id}"] = pre.evidence
        if self.library.multi_user is not None:
            specs["multi_user"] = self.library.multi_user.evidence
        for role in {r for name in self.library.actions for r in self.library.actions[name].roles}:
            # "my glasses", "Dad's mug": whose each candidate is, from the household's records
            specs[f"owner.{role}"] = (
                EvidenceSpec(
                    check="OwnershipRecord",
                    channel=Channel.STAKEHOLDER,
                    args=(f"${role}",),
                    reads=((f"${role}", "owner"),),
                    why="Whose each candidate is says which one the instruction means.",
                    expected="exactly one of them is recorded as theirs",
                ),
            )
            # "turn it down" with nothing named: which of the devices is playing
            specs[f"playing.{role}"] = (
                EvidenceSpec(
                    check="DeviceState",
                    channel=Channel.IOT,
                    args=(f"${role}",),
                    reads=((f"${role}", "playing"),),
                    why="The device that is playing is the one meant.",
                    expected="exactly one of them is playing",
                ),
            )
        specs["descriptor"] = (
            EvidenceSpec(
                check="ObserveAttributes",
                channel=Channel.PERCEPTION,
                why="Check what the instruction says about it.",
            ),
        )
        return specs

    def _render_request(
        self,
        spec: EvidenceSpec,
        c: Constraint,
        frame: _Frame,
        w: WorldState,
        context: InteractionContext,
    ) -> dict[str, Any] | None:
        bindings: dict[str, Any] = {**frame.params, **frame.bindings, "robot": "robot"}
        many = {r: ref.ids for r, ref in frame.refs.items() if len(ref.ids) > 1}
        labels = {role: frame.label(role, w) for role in (*frame.spec.roles, *frame.refs)}
        if "setting_name" in frame.params:
            labels["setting"] = str(frame.params["setting_name"])
        if "mode" in frame.params:
            labels.setdefault("mode", str(frame.params["mode"]))
        args: list[str] = []
        for arg in spec.args:
            if arg == "$speakers":
                speakers = [context.speaker, *(u.speaker for u in context.utterances)]
                args.extend(dict.fromkeys(speakers))
            elif arg == "$policies":
                args.extend(p.id for p in w.policies())
            elif arg.startswith("$"):
                if arg[1:] in bindings:
                    args.append(str(bindings[arg[1:]]))
                args.extend(many.get(arg[1:], ()))
            else:
                args.append(arg)
        reads: list[tuple[str, str]] = []
        for role, attribute in spec.reads:
            if attribute.startswith("$"):  # "$setting_max": the attribute the value role names
                if attribute[1:] not in bindings:
                    continue
                attribute = str(bindings[attribute[1:]])
            if role.startswith("$") and role[1:] in many:
                reads.extend((entity, attribute) for entity in many[role[1:]])
                continue
            entity = bindings.get(role.lstrip("$")) if role.startswith("$") else role
            if entity is not None:
                reads.append((entity, attribute))
                # a hub that reports "status: idle" says whether it is running: read the
                # states that imply the attribute too (the `states` table of knowledge.json)
                reads.extend((entity, s) for s in self.knowledge.state_implies(attribute))
                if spec.channel in (Channel.STAKEHOLDER, Channel.POLICY):
                    # a consent or record filed under another name ("consent_robot_enter_room")
                    aliases = self.knowledge.attribute_aliases.get(attribute, ())
                    reads.extend((entity, a) for a in aliases)
        if spec.check == "ObserveAttributes":
            pred = c.predicate.model_dump()
            reads.append((pred.get("entity", ""), pred.get("attribute", "")))
            args = [pred.get("entity", "")]
        if spec.scope is not None:
            flt = EntityFilter.model_validate(spec.scope["filter"])
            near = spec.scope.get("near")
            if isinstance(near, str) and near.startswith("$"):
                flt = flt.model_copy(update={"near": bindings.get(near[1:])})
            attributes = spec.scope.get("attributes") or [spec.scope["attribute"]]
            implied = [s for a in attributes for s in self.knowledge.state_implies(str(a))]
            for match in matching_entities(flt, w, self.knowledge):
                reads.extend((match.id, str(attribute)) for attribute in (*attributes, *implied))
        if spec.args and not args:
            return None
        if spec.channel in (Channel.STAKEHOLDER, Channel.POLICY) and not spec.reads:
            reads.extend((a, "*") for a in args)
        return {
            "check": spec.check,
            "channel": spec.channel,
            "arguments": tuple(args),
            "why": _render(spec.why, labels, frame),
            "expected": _render(spec.expected, labels, frame),
            "reads": reads,
        }

    def _risk(self, frames: Sequence[_Frame], w: WorldState) -> float:
        risk = 0.0
        for f in frames:
            if f.clause.negated:
                continue
            risk = max(risk, f.spec.risk)
            for ref in f.refs.values():
                categories = [e.category for i in ref.ids if (e := w.entity(i)) is not None]
                if ref.category:
                    categories.append(ref.category)
                for category in categories:
                    found = self.knowledge.default(category, "risk")
                    if found is not None and isinstance(found[0], int | float):
                        risk = max(risk, float(found[0]))
        return min(1.0, risk)

    # ------------------------------------------------------------------ Stage II

    def revise(
        self, hypothesis: Hypothesis, evidence: Sequence[Evidence], world: WorldSummary
    ) -> Revision:
        scored = score_constraints(
            hypothesis.constraints, hypothesis.human, world.world, self.knowledge
        )
        ranked, types = adjudicate(backed_violations(scored, self.taxonomy), self.taxonomy)
        if not ranked:
            unknown = [s.constraint for s in scored if s.constraint.sat_r is TriState.UNKNOWN]
            return Revision(
                wsm=False,
                failed_assumptions=(),
                explanation=(
                    "No assumption is contradicted by the evidence."
                    + (f" Unverified: {'; '.join(c.text for c in unknown)}." if unknown else "")
                ),
            )
        primary = ranked[0]
        spec = self.taxonomy.of(primary.type)
        handling = (
            spec.high_severity_repair
            if primary.constraint.severity is Severity.HIGH
            else primary.constraint.repair or spec.default_repair
        )
        return Revision(
            wsm=True,
            primary_type=primary.type,
            supported_types=tuple(types),
            supported_by=tuple(f.cite() for v in ranked for f in v.evidence),
            failed_assumptions=tuple(v.constraint.text for v in ranked),
            explanation=f"{primary.constraint.text.rstrip('.')} is contradicted by "
            + "; ".join(f.cite() for f in primary.evidence),
            recommended_handling=handling,
        )


def _quieter(said: Sequence[Effect]) -> bool:
    """Whether the effects are a wish for quiet (a volume turned down)."""
    return any(e.attribute == "volume" and e.value == "lower" for e in said)


_AT_THE_DOOR_CUE = re.compile(
    r" (?:her|him|them|they|she|he|someone|somebody"
    r"|the (?:man|woman|lady|gentleman|bloke|guy|chap|fella|person|caller|visitor)) "
)
_ENTRANCES = frozenset(
    ["porch", "doorstep", "front door", "front step", "entrance", "entryway", "driveway", "gate"]
)


def _the_one_device(ref: Referent, w: WorldState) -> Referent:
    """ "Turn the shower on", a walk-in shower (the cubicle) and the electric shower (a device
    with operations): a role that only a device can fill means the one candidate that is
    connected, if just one is."""
    left = [i for i in ref.ids if _operable(i, w)]
    return _narrowed_to(ref, left)


def _narrowed_to(ref: Referent, left: list[str]) -> Referent:
    """``ref`` found as the one candidate left, if just one is and others were dropped (its
    filter then excludes the others); else ``ref`` unchanged."""
    if len(left) == 1 and len(left) < len(ref.ids):
        flt = ref.filter
        if flt is not None:
            dropped = tuple(i for i in ref.ids if i not in left)
            flt = flt.model_copy(update={"exclude": (*flt.exclude, *dropped)})
        return replace(ref, ids=left, status="found", filter=flt)
    return ref


def _the_one_living(
    ref: Referent, categories: tuple[str, ...], w: WorldState, knowledge: Knowledge
) -> Referent:
    """The one candidate that is a person or an animal of the role's categories, if just one is
    ("let Biscuit out": the dog, not the biscuits)."""
    left = []
    for i in ref.ids:
        e = w.entity(i)
        kind = "person" if e is not None and e.kind == "person" else None
        if e is not None and kind is None and e.category:
            kind = knowledge.canonical(e.category) or e.category
        if kind is not None and any(knowledge.is_a(kind, c) for c in categories if c in ANIMATE):
            left.append(i)
    return _narrowed_to(ref, left)


def _operable(entity_id: str, w: WorldState) -> bool:
    """Whether the entity is a connected device: it lists operations or reports its power."""
    for attribute in ("operations", "power"):
        fact = w.fact(entity_id, attribute)
        if fact is not None and not fact.absent:
            return True
    return False


def _not_where_it_already_is(ref: Referent, taken: tuple[str, ...], w: WorldState) -> Referent:
    """ "Put the vest in the wash", the vest in the laundry basket beside the washing machine:
    the place is not the one the other filler already is in, where that leaves just one."""
    holding = {
        x.object
        for i in taken
        for x in w.relations(subject=i)
        if x.relation in ("located_in", "in", "inside", "on")
    }
    left = [i for i in ref.ids if i not in holding]
    if len(left) == 1 and len(left) < len(ref.ids):
        flt = ref.filter
        if flt is not None:
            dropped = tuple(i for i in ref.ids if i in holding)
            flt = flt.model_copy(update={"exclude": (*flt.exclude, *dropped)})
        return replace(ref, ids=left, status="found", filter=flt)
    return ref


def _names(entity: Entity | None, *words: str) -> bool:
    """Whether the words name this very entity (its id, name or an alias)."""
    if entity is None:
        return False
    own = {entity.id.lower(), entity.name.lower(), *(a.lower() for a in entity.aliases)}
    return any(w in own for w in words)


def _as_violation(c: Constraint, taxonomy: Taxonomy) -> ViolatedConstraint:
    return ViolatedConstraint(constraint=c, type=taxonomy.type_of(c.family), evidence=())


def _one_per_conjunct(clauses: Sequence[Clause], library: ActionLibrary) -> list[Clause]:
    """ "Turn off the TV and the lamp" is two commands, each checked (and reported) on its own;
    a role that takes a group as one (``plural_ok``: "a photo of Mum and Dad") stays whole."""
    out: list[Clause] = []
    for clause in clauses:
        role = next((r for r, np in clause.roles.items() if np.conjuncts), None)
        spec = library.actions.get(clause.action)
        whole = spec is not None and role is not None and role in spec.roles
        if whole and role is not None and spec is not None and spec.roles[role].plural_ok:
            out.append(clause)
            continue
        if role is None:
            out.append(clause)
            continue
        for part in clause.roles[role].conjuncts:
            out.append(replace(clause, roles={**clause.roles, role: part}))
    return out


def _substitute(template: Any, bindings: dict[str, Any]) -> Any:
    if isinstance(template, dict):
        return {k: _substitute(v, bindings) for k, v in template.items()}
    if isinstance(template, list):
        return [_substitute(v, bindings) for v in template]
    if isinstance(template, str) and template.startswith("$") and template[1:] in bindings:
        return bindings[template[1:]]
    return template


_SLOT = re.compile(r"\{(?:noun:)?([a-z_]+)\}")
_OPTIONAL = re.compile(r"\[([^\]]*)\]")
_NOUN_SLOT = re.compile(r"\{noun:([a-z_]+)\}")
_THE_YOU = re.compile(r"\bthe you\b")


def _render(template: str, labels: dict[str, str], f: _Frame) -> str:
    """Fill ``{role}`` and ``{noun:role}``; a ``[...]`` segment is dropped if a role is unfilled."""

    def noun(m: re.Match[str]) -> str:
        ref = f.refs.get(m.group(1))
        return ref.noun if ref is not None else m.group(1)

    def optional(m: re.Match[str]) -> str:
        roles = _SLOT.findall(m.group(1))
        filled = all(r in f.refs or (r in labels and r not in f.spec.roles) for r in roles)
        return m.group(1) if filled else ""

    text = _OPTIONAL.sub(optional, template) if "[" in template else template
    text = _NOUN_SLOT.sub(noun, text) if "{noun:" in text else text
    for role, ref in f.refs.items():  # people and pronouns take no article: "talk to Ann"
        if (
            ref.status in ("speaker", "robot")
            or (ref.status == "found" and len(ref.ids) == 1 and ref.ids[0] == f.speaker)
            or "'s " in labels.get(role, "")  # "enter Tom's room", not "the Tom's room"
        ):
            text = text.replace("the {" + role + "}", "{" + role + "}")
    for role, label in labels.items():
        text = text.replace("{" + role + "}", label)
    return _THE_YOU.sub("you", text) if "the you" in text else text


def _among_attended(
    ref: Referent, attended: tuple[str, ...], antecedents: list[str], w: WorldState
) -> Referent:
    """ "Put it back", said of the scissors and the tape the robot just handed over: "it" is
    one of them, and nothing said picks which (unless the instruction named one already)."""
    if ref.status != "found" or not antecedents or not set(antecedents) <= set(attended):
        return ref
    things = [
        a
        for a in antecedents
        if (e := w.entity(a)) is not None and e.kind not in ("person", "animal", "room")
    ]
    if len(things) < 2:
        return ref
    flt = EntityFilter(names=tuple(things), most_specific=True)
    return Referent("thing", things, status="ambiguous", filter=flt)


_TOO_BROAD_ROLES = frozenset(["object", "thing", "entity", "place", "room", "person"])
"""Role kinds so broad that one thing of them in view is no reason to take it as meant."""
_PLAYERS = ("speaker", "tv", "radio")
"""Kinds of device that play music or a show: what "turn the music up" sets."""


def _pointed_at(head: str, text: str) -> bool:
    """Whether the words single the thing out by pointing: "that flute", "this red one"."""
    pointing = rf"\b(?:that|this)\s+(?:[a-z'-]+\s+){{0,2}}{re.escape(head)}\b"
    return re.search(pointing, text) is not None


def _the_one_attended(ref: Referent, attended: tuple[str, ...]) -> Referent:
    """ "Pour it into that flute", three flutes on the counter and the robot attending to one
    (pointed at, just offered): that one, as the one in view; none or several of them attended
    leaves the question."""
    picked = [i for i in ref.ids if i in attended]
    if len(picked) != 1:
        return ref
    return Referent(ref.noun, picked, ref.category, status="found")


def _inherit_failed_antecedents(frames: list[_Frame]) -> None:
    """ "Take the mince out of the freezer and pop it in the fridge", with no mince: the "it" of
    a later step is the thing an earlier step could not find or pick out. That step already asks
    about it, so the pronoun is not a second, unrelated question."""
    failed = False
    for frame in frames:
        for ref in frame.refs.values():
            if failed and ref.status == "unresolved" and not ref.ids:
                ref.status, ref.filter = "inherited", None
        failed = failed or any(
            (it := frame.refs.get(role)) is not None and it.status in ("missing", "ambiguous")
            for role in ("theme", "destination")
        )


def _uncertainty(context: InteractionContext) -> float:
    keep = 1.0
    for cue in context.cues:
        if cue.speaker == context.speaker and cue.cue in _CUE_UNCERTAINTY:
            keep *= 1.0 - _CUE_UNCERTAINTY[cue.cue] * cue.confidence
    return 1.0 - keep


def _through_plugs(effects: list[Effect], w: WorldState) -> list[Effect]:
    """Switching a plug or socket off switches off what is plugged into it: "switch the printer
    plug off" turns the printer off too, so someone's "don't turn the printer off" is about it."""
    if not any(e.attribute == "power" and e.value == "off" and not e.negated for e in effects):
        return effects
    out = list(effects)
    for e in effects:
        if e.attribute == "power" and e.value == "off" and not e.negated:
            out.extend(
                e.model_copy(update={"entity": r.subject})
                for r in w.relations(obj=e.entity, relation="plugged_into")
            )
    return out


def _effect(effect: EffectSpec, entity: str, bindings: dict[str, Any]) -> Effect:
    """One effect of a command on one filler, its ``$`` placeholders filled in."""
    value = effect.value
    if value == "$value" and "value" not in bindings and "direction" in bindings:
        value = bindings["direction"]  # "turn it up": higher, whatever the number
    if isinstance(value, str) and value.startswith("$"):
        value = bindings.get(value[1:], value)
    attribute = effect.attribute
    if attribute.startswith("$"):
        attribute = str(bindings.get(attribute[1:], attribute))
    return Effect(entity=entity, attribute=attribute, value=value)
