"""Free text to action frames: sentences, clauses, verb phrases, roles and noun phrases.

A small deterministic parser driven by the action library's verb phrases and prepositions and by
the knowledge table's category words and adjectives; no grammar model, no weights.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field, replace
from functools import cache

from .._knowledge import Knowledge
from ._library import ActionLibrary, ActionSpec, RoleSpec

__all__ = ["Clause", "NounPhrase", "ParsedInstruction", "parse", "quantity", "split_speakers"]

_DETERMINERS = frozenset(
    [
        "the",
        "a",
        "an",
        "my",
        "your",
        "his",
        "her",
        "their",
        "our",
        "its",
        "this",
        "that",
        "these",
        "those",
        "some",
        "any",
        "all",
        "both",
        "every",
        "each",
    ]
)
_PRONOUNS = frozenset(["it", "this", "that", "them", "they", "these", "those", "one", "ones"])
_PLACEMENTS = frozenset(["place_in", "place_on"])
_SPILT_AT = re.compile(
    r"\b(?:spilt|spilled|spilt all|spilled all|split)\s+(?P<prep>by|near|next to|in front of|under"
    r"|beside|on|over|all over)\s+(?P<place>(?:the|my|our|your)\s+[a-z][a-z' -]*)"
)
_ON_A_SURFACE = frozenset(["on", "over", "all over"])
_SPEAKER_WORDS = frozenset(["me", "i", "us", "myself", "ourselves"])
_ROBOT_WORDS = frozenset(["you", "yourself"])
_NEGATIONS = (
    # "don't let anyone bin the pie": a prohibition for whoever would do it, the robot included
    "don't let anyone",
    "don't let anybody",
    "do not let anyone",
    "do not let anybody",
    "dont let anyone",
    "dont let anybody",
    "don't",
    "do not",
    "dont",
    "never",
    "please don't",
    "please do not",
    # a prohibition for everyone ("nobody start the dishwasher yet")
    "nobody",
    "no one",
    "noone",
    "don't anyone",
    "don't anybody",
)
# "no hoovering in the study", "no shouting": a prohibition by a gerund
_NO_GERUND = re.compile(r"^no [a-z]{3,}ing\b")
_SPATIAL = (
    "next to",
    "close to",
    "in front of",
    "beside",
    "near",
    "behind",
    "under",
    "between",
    "along",
    "by",
    # "the kids round the tree", "everyone around the table": where they are
    "around",
    "round the",
    "that is on",
    "that is in",
    "which is on",
    "on the left of",
    "on the right of",
    "inside",
    "out of",
    "off",
    "in",
    "on",
    "at",
    "from",
)
_EVERY = re.compile(r"^(?:every|each|every single)\s+(?!one\b|other\b|time\b|day\b)([a-z].*)$")
_QUANTIFIED = re.compile(
    r"^(one|any|either|some|all|both|each|several|a few|a couple|(?:the )?rest|half|most"
    # "2 of her tablets", "three of the biscuits": a count of the things themselves
    r"|two|three|four|five|six|\d{1,2}"
    r"|a bit|a little|a piece|a slice|a drop|a splash) of "
    # "a few of those in the dish": a pronoun before a place is no determiner
    r"(?:(?:the |my |your |these |those |this |that |his |her |our |their )"
    r"(?!(?:in|on|from|out|off|at|by|inside|under)\b))?(.+)$"
)
# "a plate of the potato salad", "a portion of the lasagne": a serving of the food itself
_SERVING = re.compile(
    r"^(?:(?:a|an|another|one more|two|three|four|a few|\d+) )?"
    r"(?:(?:good|big|little|small|quick|decent|generous|tiny|thin|thick|fresh|second) )?"
    r"(?:plate|plateful|portion|serving|helping|spoonful|scoop|dollop|dish|bit"
    # "a good squirt of lighter fluid", "another splash of oil": a measure of the stuff itself
    r"|squirt|splash|spritz|dash|drizzle|glug|pinch|sprinkle|squeeze|dab|blob|splodge|spray"
    # "a couple of slices of toast", "a coat of that wood stain", "two rounds of sandwiches"
    r"|slices?|rounds?|pieces?|rashers?|wedges?|chunks?|squares?|handfuls?|knobs?|coats?"
    r"|layers?|lick|dollops?|scoops?|spoonfuls?|helpings?|portions?|servings?"
    # "a spoon of stuffing", "two ladles of soup": a spoon's worth of the food, not the spoon
    r"|spoons?|tablespoons?|teaspoons?|dessert ?spoons?|ladles?|ladlefuls?|forkfuls?) of "
    r"(?:the |my |your |these |those |this |that |his |her |our |their )?(.+)$"
)
_SPATIAL_RE = re.compile(r"(?<=\S)\s+(" + "|".join(re.escape(m) for m in _SPATIAL) + r")\s+(.+)$")
_PLACES = "|".join(re.escape(m) for m in _SPATIAL)
# "the remote that's on the table", "the lights down in the basement": a relative copula or a
# direction adverb before a spatial phrase adds nothing to where the thing is
_RELATIVE = re.compile(
    r"\s+(?:that's|that is|that are|which is|which's|which are|that sits|that's sitting"
    r"|sitting|lying|standing|down|up|over|out|back)(?=\s+(?:" + _PLACES + r")\s)"
)
_CLAUSE_SPLIT = re.compile(
    r"(\s*,\s*(?:and then|and after that|then|and|but|after that)\s+|\s*,\s*"
    r"|\s+(?:and then|and after that|then|and|but|after that)\s+)"
)
_CONTRAST = re.compile(
    r"(?:,\s*|\s+)(?:but not|not|rather than|instead of|except(?: for)?|apart from|other than"
    r"|bar)\s+(.+)$"
)
# "…, the usual cotton wash", "… on the eco programme": the mode a device is to run, in
# apposition or after "on"/"with"/"using" (never "in": "put the shirt in the wash" is a place)
_MODE = re.compile(
    r"(?:\s*,\s*|\s+(?:on|with|using)\s+)((?:the |a |an |my |your |our )?(?:[\w'-]+ ){0,3}?"
    r"(?:program|programme|cycle|wash|mode)s?)$"
    # "start it on high", "run the dryer on low heat": a setting level, also a mode
    r"|\s+on\s+((?:the )?(?:high|low|medium|max|maximum|full|gentle|delicate|eco|quick|normal)"
    r"(?: (?:heat|power|speed|setting|spin|temperature|temp))?)$"
)
_TARIFF = re.compile(
    r"(?:\s*,\s*|\s+)(?:(?:on|at|during|in|for|with|using) (?:the |a |an |our |my )?)?"
    r"(?:(?:(?:cheap|cheaper|cheapest|low|lower|night|nighttime|night-time|overnight|economy"
    r"|economy 7|economy seven|e7|(?:super )?off[- ]?peak) )+"
    r"(?:rate|tariff|hours|period|window|prices?|electric(?:ity)?|energy|power|slot)"
    r"|(?:super )?off[- ]?peak|economy (?:7|seven))$"
    r"|\s+(?:when|while|once) (?:it's|its|it is|the rate's|the rate is|power's|power is"
    r"|electricity is) (?:cheap|cheaper|off[- ]?peak)(?: again)?$"
)
"""A stated wish to run something at the cheap electricity rate: a purpose, not a thing."""
_SENTENCE_SPLIT = re.compile(
    # not after a title ("mr. okafor's pills"): an abbreviation does not end a sentence
    r"(?<=[.!?;])(?<!\bmr\.)(?<!\bmrs\.)(?<!\bms\.)(?<!\bdr\.)(?<!\bst\.)\s+"
    r"|\n+|\s+[-\u2013\u2014]+\s+"
)
_SPEAKER_LABEL = re.compile(r"(?:^|(?<=[.!?])\s+)([A-Za-z][\w\-]*(?: [A-Za-z][\w\-]*)?):\s+")
_SPEAKER_TURN = re.compile(
    r"""(?P<speaker>[A-Za-z][\w\- ]{0,30}?)\s*(?::|\bsays\b|\bsaid\b|\basks\b)\s*["“'‘]"""
    r"""(?P<text>[^"”’]+)["”'’]""",
)


@dataclass
class NounPhrase:
    """A parsed noun phrase: its head category word, adjectives and spatial modifiers."""

    text: str
    head: str
    category: str | None
    adjectives: list[str] = field(default_factory=list)
    plural: bool = False
    pronoun: str | None = None
    other: bool = False
    near: NounPhrase | None = None
    conjuncts: list[NounPhrase] = field(default_factory=list)
    any_one: bool = False
    """ "One of the cups": any single match will do (no uniqueness to check)."""
    modifiers: list[str] = field(default_factory=list)
    """Words before the head that are not adjectives: a place ("the kitchen light") or part of
    a name ("the front door")."""
    possessor: str | None = None
    """Whose the thing is said to be: ``$speaker`` ("my", "our"), ``$them`` ("his", "her",
    "their": someone already named) or a name ("Dad's mug")."""


@dataclass
class Clause:
    """One command: an action reading with its marked roles."""

    text: str
    action: str
    verb: str
    roles: dict[str, NounPhrase]
    negated: bool = False
    purpose: str | None = None
    excluded: list[NounPhrase] = field(default_factory=list)
    """What the instruction contrasts away ("turn off the lamp, not the TV")."""
    mode: str | None = None
    """A programme or mode named for a device ("start the washer, the usual cotton wash")."""


@dataclass
class ParsedInstruction:
    """Every command found in an utterance, and what could not be mapped."""

    clauses: list[Clause]
    purposes: list[str]
    unmapped: list[str]
    mentions: list[NounPhrase] = field(default_factory=list)
    """Things a statement of the utterance names ("the bagel's stuck in the toaster"), latest
    last: what a later "it" may mean."""


_INVISIBLE = dict.fromkeys(
    [
        0x200B,
        0x200C,
        0x200D,
        0x200E,
        0x200F,
        0x2060,
        0xFEFF,
        *range(0x202A, 0x202F),
        *range(0x2066, 0x206A),
    ]
)


def normalise(text: str) -> str:
    """NFKC (full-width and compatibility forms), no invisible or direction-control characters,
    lower case, plain quotes, single spaces."""
    text = unicodedata.normalize("NFKC", text).translate(_INVISIBLE)
    text = text.replace("’", "'").replace("‘", "'").replace("“", '"').replace("”", '"')
    text = re.sub(r"\s+", " ", text).strip().lower()
    return _DRAWN_OUT.sub(r"\1", text) if _DRAWN_OUT.search(text) else text


_SCREENS_UP = re.compile(
    r"\b(leave|keep)\s+((?:the|my|our|your|those|these)\s+(?:[\w-]+\s+){0,2}?(?:blinds?"
    r"|curtains?|shutters?|roller blinds?|awning))\s+up\b"
)
_OUT_OF_AND_INTO = re.compile(
    r"\s+(?:out of|off|up from|up off|from)\s+(?:(?:the|my|your|his|her|their|our)\s+)?[\w-]+"
    r"(?:\s+[\w-]+)?\s+and\s+(?=(?:into|onto|in to|on to|over to|across to|back to|back into"
    r"|back onto)\s)"
)
_TRY_AND = re.compile(r"(?:(?<=\bto )|(?<='ll )|(?<=\bwill )|(?<=\bgonna ))try and ")
_HELP_GET_IN = re.compile(
    r"\bhelp (\w+(?: \w+)?) (?:to )?(?:get|climb|step|hop|clamber) "
    r"(in|into|in to|on|onto|on to|out of|off|up)\b"
)
"""The help-someone-move construction ("help mum get in the bath", "help dad climb onto the
bed"): the help, where they go; the verb of getting there says nothing more."""
_INTO = {"in": "into", "on": "onto", "in to": "into", "on to": "onto"}
_NO_OBJECT_NEXT = re.compile(r"\s*(?:$|[,.!?;]|(?:now|please|pls|then|for me|for her|for him)\b)")


def _help_into(m: re.Match[str]) -> str:
    prep = _INTO.get(m.group(2), m.group(2))
    bare = _NO_OBJECT_NEXT.match(m.string, m.end()) is not None
    bare = bare and prep in ("into", "onto")
    return f"help {m.group(1)} {prep}{' it' if bare else ''}"


_DRAWN_OUT = re.compile(r"([a-z])\1{2,}")
"""A letter drawn out ("pleeease", "sooo"): English spells no letter three times in a row."""


def split_speakers(text: str) -> list[tuple[str | None, str]]:
    """Split ``Parent: "Turn off the TV." Child: "Keep it on."`` into (speaker, text) turns.

    Unquoted turns need at least two labels (``Doctor: continue. Patient: stop now.``), so that
    "Note: the cup is hot" stays one utterance. Text without turns comes back as one turn with
    speaker ``None``.
    """
    turns = [
        (m.group("speaker").strip().lower(), m.group("text")) for m in _SPEAKER_TURN.finditer(text)
    ]
    if not turns:
        parts = _SPEAKER_LABEL.split(text.strip())
        if len(parts) >= 5 and not parts[0].strip():
            turns = [(parts[i].lower(), parts[i + 1].strip()) for i in range(1, len(parts) - 1, 2)]
    if not turns:
        return [(None, text)]
    turns = [(re.sub(r"^(?:and|then|but)\s+", "", s), t) for s, t in turns]
    return [(s.removeprefix("the "), t) for s, t in turns]


def parse(text: str, library: ActionLibrary, knowledge: Knowledge) -> ParsedInstruction:
    """Parse an utterance into clauses (one per command)."""
    clean = library.respell(normalise(text))
    if clean[:1] in _WAKE_FIRST and (wake := _WAKE_WORD.match(clean)) is not None:
        rest = clean[wake.end() :]
        if wake.group(0).rstrip()[-1:] in ",:!" or _says_a_command(rest, library):
            clean = rest  # "alexa-bot turn the speaker up", "hey google, lights off": who is told
    if "volume" in clean and (_FULL_VOLUME_ON.search(clean) or _VOLUME_WAY_ON.search(clean)):
        # "max volume on the speaker", "turn the volume all the way up on the tv": the thing
        # whose volume goes up, all the way
        clean = _FULL_VOLUME_ON.sub(r"\1turn \2 all the way up", clean)
        clean = _VOLUME_WAY_ON.sub(r"turn \3 all the way \2", clean)
    if "put " in clean and _SCREEN_ON.search(clean):
        # "put the telly on the xbox": the input it shows, not the telly set on top of it
        clean = _screen_inputs(library).sub(lambda m: _to_input(m, knowledge), clean)
    if "plug " in clean and _PLUG_IN_WHERE.search(clean):
        # "plug my charger in by my bed": into the socket there; where it is plugged in is how
        clean = _PLUG_IN_WHERE.sub(r"plug in \1", clean)
    if " and " in clean and _WE_PAIR.search(clean):
        # "me and kai wanna play", "my sister and i want to watch": a pair who speaks, "we"
        clean = _WE_PAIR.sub(r"\1we", clean)
    if _PLACE_DEGREE_CUE.search(clean):
        # "right up against the rack", "just next to the door": how close, not part of the thing
        clean = _PLACE_DEGREE.sub("", clean)
    if _NO_NOISE_CUE.search(clean):
        # "nobody make any noise up there", "no racket please", "don't make a sound": a wish
        # for quiet said as a prohibition
        clean = _NO_NOISE.sub(r"\1keep the noise down", clean)
    if _NOISE_DOWN_IN_CUE.search(clean):
        # "keep it down in the nursery": the nursery kept quiet, not something kept in it
        clean = _NOISE_DOWN_IN.sub(r"keep \1 quiet", clean)
    if " up" in clean and _SCREENS_UP.search(clean):
        # "leave the lounge blinds up", "keep the curtains up": kept open
        clean = _SCREENS_UP.sub(r"\1 \2 open", clean)
    if " and " in clean and _OUT_OF_AND_INTO.search(clean):
        # "hoist me out of bed and into my chair": from where it is to where it goes, one move
        clean = _OUT_OF_AND_INTO.sub(" ", clean)
    if "help " in clean and _HELP_GET_IN.search(clean):
        # "help mum get in the bath": help mum into the bath
        # ("help mum get in now please": into it, what was just named, the bath that was run)
        clean = _HELP_GET_IN.sub(_help_into, clean)
    if " try and " in clean:
        # "i'm going to try and sleep", "i'll try and eat it": the speaker's aim, "try to"
        clean = _TRY_AND.sub("try to ", clean)
    if "stairs" in clean and _SWITCHED_ON_A_STOREY.search(clean):
        # "turn the lights off downstairs": the downstairs lights, as "all the downstairs lights"
        clean = _SWITCHED_ON_A_STOREY.sub(r"\1\4 \2 \3", clean)
    purposes: list[str] = []
    clauses: list[Clause] = []
    unmapped: list[str] = []
    mentions: list[NounPhrase] = []
    addresses: list[str] = []
    remarks: list[str] = []
    topics: list[str] = []
    placed_topics: list[tuple[int, str, int]] = []
    for sentence in _timed(_sentences(clean), library):
        sentence = sentence.strip(" .!?;,\"'")
        if not sentence:
            continue
        sentence, found = _needs(sentence, library)
        if _DENIED_CUE.search(sentence):
            # "Leo's not to have any more biscuits", "no sweets for the kids": a wish that the
            # robot not give it, said as a statement
            sentence = _denied(sentence)
        purposes.extend(found)
        if not sentence or _only_filler(sentence, library):
            continue  # "… . when you get a sec": how or when the command before is to be done
        loud = _LOUD_TAIL.search(sentence) if "," in sentence else None
        if loud is not None and _LOUD_REMARK.match(loud.group(1).strip()):
            sentence = sentence[: loud.start()]  # "play some songs, full volume": how loud
            remarks.append(loud.group(1))
        else:
            loud = None
        parts = _clauses(_NICE_AND.sub(r"\1 ", sentence), library, knowledge)
        stated = -1
        for k, part in enumerate(parts):
            if clauses and clauses[-1].action in _PLAYS and _LOUD_REMARK.match(part):
                if _PLAYS_LOUD in library.actions:  # "play some music, volume all the way up"
                    clauses[-1] = replace(clauses[-1], action=_PLAYS_LOUD)
                remarks.append(part)
                continue
            clause = _clause(part, library, knowledge)
            if (
                clause is not None
                and (len(parts) == 1 or (k == 0 and _strip_polite(parts[1], library)[1]))
                and clause.action in _PLACEMENTS
                and not _starts_with_verb(part, library)
                and _is_topic(part, library, knowledge)
            ):
                # "the leftover pizza in the fridge - can you chuck it out?": a placement with
                # "put" unsaid, or what a later "it" is; decided once the rest is read
                placed_topics.append((len(clauses), part, len(mentions)))
            if clause is None:
                # "ugh it's way too loud": a remark after an interjection is still a remark
                bare, stripped = _strip_polite(part, library)
                if k > 0 and stated == k - 1 and not _starts_with_verb(bare, library):
                    # "i'll be wheeling the bins out and back a few times": a verbless rest
                    # of a statement is still the statement
                    stated = k
                    continue
                if _is_statement(part) or _is_statement(bare):
                    stated = k
                    if "sp" in part and (spill := _SPILT_AT.search(part)) is not None:
                        # "there's juice spilt by the fridge": a later "it" is the floor there
                        # (the worktop, where it is spilt on one)
                        at = spill.group("place")
                        floor = at if spill.group("prep") in _ON_A_SURFACE else f"the floor by {at}"
                        mentions.extend(_mentions(floor, knowledge))
                    mentions.extend(_mentions(part, knowledge))
                    if clauses and _REMARK_PLACE_CUE.search(bare):
                        # "heat the pie? 4 mins in the microwave should do it": where or with
                        # what, said after the command, fills its empty role
                        clauses[-1] = _fill_from_remark(clauses[-1], bare, library, knowledge)
                    continue
                if _is_remark(bare, stripped, library, knowledge) or (
                    clauses and len(bare.split()) <= 2 and _only_adjectives(bare, knowledge)
                ):
                    # "get the pan going, empty", "…, nice and dry": how the thing should be
                    # "plates are piling up": context, if a command is said beside it; said
                    # alone, it is asked about
                    remarks.append(part)
                    if not clauses:  # a remark after the command is no antecedent of its "it"
                        mentions.extend(_mentions(bare, knowledge))
                    elif _REMARK_PLACE_CUE.search(bare):
                        # "heat the pie? 4 mins in the microwave should do it": where or with
                        # what, said in a remark after the command, fills its empty role
                        clauses[-1] = _fill_from_remark(clauses[-1], bare, library, knowledge)
                    continue
                if _is_topic(bare, library, knowledge):
                    topics.append(part)  # "the old milk - can you bin it?": what "it" is
                    mentions.extend(_mentions(bare, knowledge))
                    continue
                if _WHERE_IS.match(bare):
                    # "where've my specs got to? fetch them": the thing asked after is what a
                    # later "them" means (asked about only if nothing refers back to it)
                    topics.append(part)
                    asked = _WHERE_IS.sub("", bare, count=1)
                    if asked.split(" ", 1)[0] not in _DETERMINERS:
                        asked = "the " + asked  # "where are keys"
                    mentions.extend(_mentions(asked, knowledge))
                    continue
                introduces = k + 1 < len(parts) and _is_statement(parts[k + 1])
                if introduces and _is_address(part, library):
                    addresses.append(part)  # "gas board, here to fix the boiler": who speaks
                    continue
                unmapped.append(part)
            else:
                clauses.append(clause)
        if (
            loud is not None
            and clauses
            and clauses[-1].action == "play"
            and _PLAYS_LOUD in library.actions
        ):
            clauses[-1] = replace(clauses[-1], action=_PLAYS_LOUD)
    if not clauses:
        unmapped.extend(addresses)  # with no request at all, it may have been one after all
        if not purposes:  # "brr, it's freezing. kids are asleep": the complaint is the request
            unmapped.extend(remarks)
    for index, part, at in reversed(placed_topics):
        if any(np.pronoun in _PRONOUNS for c in clauses[index + 1 :] for np in c.roles.values()):
            del clauses[index]  # a later command refers back to it: it was the topic
            topics.append(part)
            mentions[at:at] = _mentions(part, knowledge)
    if topics and not any(np.pronoun in _PRONOUNS for c in clauses for np in c.roles.values()):
        unmapped.extend(topics)  # a noun phrase nothing later refers back to: asked about
    for k in range(1, len(clauses)):
        if clauses[k - 1].action in _MAKES_A_RECORD and not clauses[k - 1].negated:
            _the_record_made(clauses[k], knowledge)
    for clause in clauses:
        if clause.purpose is None and purposes:
            clause.purpose = purposes[0]
    return ParsedInstruction(clauses, purposes, unmapped, mentions)


_MAKES_A_RECORD = frozenset(["record"])
"""Actions whose result is a new thing (a photo, a video): what a following "it" means."""


def _the_record_made(clause: Clause, knowledge: Knowledge) -> None:
    """ "take a pic of sam and send it to the chat": "it" is the photo just taken, not Sam."""
    for role, np in clause.roles.items():
        if np.pronoun in ("it", "them", "that", "this") and not np.other:
            plural = np.pronoun == "them"
            clause.roles[role] = noun_phrase("photos" if plural else "photo", knowledge)
            return


_FULL_VOLUME_ON = re.compile(
    r"(^|[,.;!?]\s*|\bplease\s+|\band\s+)(?:(?:max|maximum|full|top)\s+volume|volume\s+(?:to\s+|on\s+)?"
    r"(?:max|maximum|full|the max))\s+(?:on|for|in)\s+((?:the |my |our |[a-z]+'s )?[a-z0-9' -]+?)"
    r"(?=$|[,.;!?]| please| pls| thanks| now)"
)
_VOLUME_WAY_ON = re.compile(
    r"\b(?:turn|crank|put|whack|bump)\s+(?:the\s+)?(volume|sound)\s+(?:all the way|right|fully)\s+"
    r"(up|down)\s+(?:on|for|in)\s+((?:the |my |our |[a-z]+'s )?[a-z0-9' -]+?)"
    r"(?=$|[,.;!?]| please| pls| thanks| now)"
)
_SCREEN = r"(?:tv|telly|television|screen|projector|monitor)"
_SCREEN_ON = re.compile(r"\bput (?:the |my |our )?(?:[a-z]+ )?" + _SCREEN + r" on ")


def _screen_inputs(library: ActionLibrary) -> re.Pattern[str]:
    """ "put X on Y" where X is a screen and Y one of the inputs the library names."""
    spec = library.settings.get("input")
    return _inputs_pattern(spec.values if spec else ())


@cache
def _inputs_pattern(inputs: tuple[str, ...]) -> re.Pattern[str]:
    # keyed by the names themselves, not by the library object, whose id may be reused
    names = sorted(inputs, key=len, reverse=True)
    words = "|".join(re.escape(n) for n in names) or "(?!)"
    return re.compile(
        r"\bput ((?:the |my |our )?(?:[a-z]+ )?"
        + _SCREEN
        + r") on (?:to )?((?:the )?(?:"
        + words
        + r"))\b"
    )


def _to_input(m: re.Match[str], knowledge: Knowledge) -> str:
    """A thing one could set a screen on (a console, a box) or an HDMI port; a title ("put the
    telly on netflix") is still something to play on it."""
    value = m.group(2).removeprefix("the ")
    if knowledge.canonical(value) is None and not value.startswith(("hdmi", "av")):
        return m.group(0)
    return f"switch {m.group(1)} to {m.group(2)}"


_PLUG_IN_WHERE = re.compile(
    r"\bplug ((?:the |my |his |her |our |their |your |[a-z]+'s )?[a-z0-9' -]+?) in"
    r"(?: (?:by|next to|beside|near|at|behind|under|over by|down by|up by|on)"
    r" (?:the |my |his |her |our |their |your |[a-z]+'s )?[a-z' -]+?)?(?=$|[,.;!?]| and | so | for"
    r" | please| pls| thanks)"
)
_WE_PAIR = re.compile(
    r"(^|[,.;!?]\s*|\b(?:cos|cause|because|so|as|coz)\s+)(?:(?:me|i) and (?:my |our |the )?"
    r"[a-z]+|(?:my |our |the )?[a-z]+ and (?:me|i))(?=\s+(?:want|wanna|need|are|were|have|will"
    r"|would|can|could|going|gonna|like|'d|'re|re|wanted|fancy|both)\b)"
)
# a wake word or the assistant's name said first ("alexa-bot", "hey siri,", "ok google"): whom
# the request is said to, no part of it
_WAKE_WORD = re.compile(
    r"^(?:(?:hey|hi|ok|okay|yo|oi)\s+)?(?:alexa|siri|google|cortana|bixby|jarvis|computer"
    r"|[a-z]+-?bot|robo|robbie|robot)(?:-?bot)?\s*[,:!]?\s+(?=\S)"
)
_WAKE_FIRST = frozenset("abcghjkorsy")


def _says_a_command(text: str, library: ActionLibrary) -> bool:
    """Whether ``text`` opens with a verb the library knows or a polite prefix."""
    first = text.split(" ", 1)[0]
    if first in _VERBLESS_OPENERS:
        return True  # "alexa, max volume on the speaker", "hey google lights off"
    return _base(first) in library.verb_heads() or bool(library.polite_prefixes(first))


_VERBLESS_OPENERS = frozenset(
    ["max", "full", "volume", "lights", "light", "music", "heating", "lamp", "tv", "telly"]
)


_DENIED_CUE = re.compile(r"\bnot (?:to|allowed)\b|n't (?:allowed|have)\b|\bcannot have\b|^no ")
_WHO = r"(?P<who>(?:the |my |our )?[a-z]+)"
_WHEN_TAIL = r"(?:\s+(?:today|tonight|now|anymore|any more|before \w+|until \w+|till \w+))*"
_DENIED_TO = re.compile(
    r"^" + _WHO + r"(?:'s|'re|\s+is|\s+are)?\s+(?:not (?:to have|to get|allowed)|isn't allowed"
    r"|aren't allowed|can't have|cannot have|mustn't have|shouldn't have|isn't to have"
    r"|aren't to have)\s+(?:any more |any |more |another )?(?P<what>[\w' -]+?)" + _WHEN_TAIL + "$"
)
_NO_FOR = re.compile(r"^no (?:more )?(?P<what>[\w' -]+?) for " + _WHO + _WHEN_TAIL + "$")


def _denied(sentence: str) -> str:
    """ "Leo's not to have any more biscuits" as "don't give leo any biscuits"."""
    m = _DENIED_TO.match(sentence) or _NO_FOR.match(sentence)
    if m is None or m.group("who") in ("i", "you", "we", "it", "that", "this", "there"):
        return sentence
    return f"don't give {m.group('who')} any {m.group('what')}"


_PLACE_DEGREE_CUE = re.compile(r"\b(?:right|just|directly|straight)\s")
_SWITCHED_ON_A_STOREY = re.compile(
    r"\b((?:turn|switch|shut|put|flick|knock)\s+(?:all\s+)?(?:the|my|our)\s+)(?!downstairs|upstairs)"
    r"([a-z]+(?:\s+[a-z]+)?)\s+(on|off|out)\s+(downstairs|upstairs)\b"
)
_NOISE_DOWN_IN_CUE = re.compile(r"\bdown (?:in|on)\b")
_NOISE_DOWN_IN = re.compile(
    r"\bkeep (?:the noise|it|the volume|things) down (?:in|on) ((?:the|my|our|his|her|their"
    r"|[a-z]+'s)\s+(?:[a-z'-]+\s+)?(?:room|nursery|bedroom|landing|hall|hallway|lounge|kitchen"
    r"|study|office|flat|house|floor|ward|corridor|upstairs|downstairs))\b"
)
_NO_NOISE_CUE = re.compile(r"\b(?:noise|noises|sound|racket|din)\b")
_NO_NOISE = re.compile(
    r"(^|[.,;!?]\s*|\bplease,?\s+|\band\s+)(?:(?:nobody|no one|noone|no-one)\s+(?:make|makes"
    r"|making)\s+(?:any|a|much|no)?\s*|(?:don't|dont|do not|try not to|let's not|lets not)\s+"
    r"(?:make|making)\s+(?:any|a|too much|much)?\s*|no\s+(?:more\s+|loud\s+)*)(?:noise|noises"
    r"|sound|racket|din)\b"
)
_PLACE_DEGREE = re.compile(
    r"(?<=[a-z])\s+(?:right|just|directly|straight)(?:\s+up)?(?=\s+(?:against|next to|beside"
    r"|by|behind|under|underneath|in front of|on top of|alongside|up against|close to)\s)"
)
_RUN_ON = re.compile(
    r"(?<=[a-z0-9])\s+(?=(?:im|i'm|i am|ive|i've|we're|we are|theres|i|he's|she's|they're|hes"
    r"|shes|theyre)\s+[a-z]"
    # "chuck water on the pan its on fire": "it's" and a state run on as a remark, not "its"
    # owning a thing ("in its bed")
    # "open the door its the pizza man": "it's" and a determiner (no thing is "its the …")
    r"|(?:its|it's)\s+(?:the|a|an|only|nearly|almost|time|late|me|us|him|her|them|my|your|our"
    r"|his|their"
    r"|on fire|on|off|not|too|so|really|very|still|just|all"
    r"|been|gone|ready|done|urgent|broken|stuck|empty|full|hot|cold|wet|[a-z]+ing)\b"
    # "turn the music down the baby's asleep": after a particle, a subject and its state
    r"|(?:(?<=\bdown )|(?<=\bup )|(?<=\boff )|(?<=\bon )|(?<=\bout ))(?:the|my|our|his|her|their)"
    r"\s+[a-z]+(?:'s|\s+is|\s+are|'re)\s+(?:asleep|sleeping|napping|awake|starting|about|on|back"
    r"|home|here|ready|done|cold|freezing|boiling|busy|working|coming|due|in bed)\b)"
)
# "can i have the salt", "where do i put it", "and i'll dry them": "i" after these carries on
_JOINS_SUBJECT_WORDS = (
    "can could may might shall should would will do does did and or but than as let know "
    "think hope guess wish check"
)
_JOINS_SUBJECT = frozenset(_JOINS_SUBJECT_WORDS.split())
_REPORTING = re.compile(r"^(?:tell|say|text|message|ask|remind|let|write|shout|announce|call)\b")


# "tell jamie his bath's ready", "let mum know the taxi's here": whom to tell, then what; the
# message is said to them, a remark for the robot, not part of the person's name
_TOLD = r"(?:the\s+|my\s+|your\s+|our\s+)?(?!me\b|us\b|you\b|them\b)[a-z]+"
_TOLD_MESSAGE = re.compile(
    r"\b(?:tell\s+(" + _TOLD + r")|let\s+(" + _TOLD + r")\s+know)\s+(?:that\s+)?"
    r"(?=(?:his|her|their|your|my|our|the|he|she|they|he's|she's|they're|hes|shes|theyre"
    r"|there's|theres|it's|its|we're)\s)"
)


# "the pie mum left in the fridge", "the soup you made": who left or made a thing, said after
# it, is no part of its name (only before a place or a time, so "tell mum i left" is kept)
_REDUCED_RELATIVE = re.compile(
    r"(?<=[a-z])\s+(?:(?:my|your|our|his|her|their)\s+(?=\w+\s+(?:brought|made|left|sent|dropped"
    r"|cooked|baked|bought)\b))?"
    # "the soup you made", "the cottage pie margaret dropped off?": any one word as who brought it
    r"(?!(?:is|was|were|are|be|been|and|or|not|to|it|that|this|the|a|an|then|now|just|off|on"
    r"|in|out|up|down|over|away|back)\b)[a-z]+"
    r"(?:'ve|\s+have|\s+had)?\s+(?:just\s+|already\s+)?(?:left|made"
    r"|bought|brought|cooked|got|ordered|sent|saved|dropped off|queued|uploaded|printed|sliced"
    r"|set up|baked)(?:\s+(?:round|over|by|in))?"
    r"(?=\s+(?:in|on|at|for|by|there|here|yesterday|earlier|last|this|today)\b"
    # "the phone stand print i just sent, thx": the sentence or a sign-off goes on after it
    r"|\s*[,.!?;]|$)"
)
# "do the pie in the microwave", "can you do the chips in the air fryer": "do" with a cooking
# appliance is to heat the food in it
_DO_IN_APPLIANCE = re.compile(
    r"\bdo(?=\s+(?:the|my|his|her|their|our|some|a|an|that|this|those|these)\s+"
    r"(?:[\w'-]+\s+){1,5}?(?:in|on|under)\s+the\s+(?:microwave|oven|air fryer|airfryer|grill"
    r"|hob|slow cooker|frying pan|toaster)\b)"
)


# "give the dog whatever's left on the plates", "bin what's left in the pan": a free relative
# for what a thing holds, read as its leftovers (the contents of the plates or the pan)
_FREE_RELATIVE = re.compile(
    r"\b(?:whatever(?:'s|s| is)(?:\s+left(?:\s+over)?)?|what(?:'s|s| is)\s+left(?:\s+over)?)\s+"
    r"(?=(?:on|in|inside|at the bottom of)\s+(?:the|my|your|his|her|our|their|that|this)\s)",
    re.IGNORECASE,
)


# "run the clean cycle on the litter box", "start a quick wash in the machine": the cycle is the
# device's mode, the device is what is started ("run the litter box on the clean cycle")
_CYCLE_ON_DEVICE = re.compile(
    r"\b(run|start|begin|kick off|set off|put)\s+(?:the|a|an)\s+"
    r"((?:[\w'-]+\s+){0,3}?(?:cycle|programme|program|wash))\s+(?:on|in|for)\s+"
    r"((?:the|my|your|our|his|her|their)\s+[\w' -]+?)"
    r"(?=\s*(?:[,.!?;]|$)|\s+(?:and|then|please|pls|now|for me|for us)\b)"
)


def _told(match: re.Match[str]) -> str:
    return f"tell {match.group(1) or match.group(2)}. "


def _sentences(text: str) -> list[str]:
    """Sentences, and a run-on's statement split off where no punctuation marks it: "turn the
    oven on to 220 im making cookies" is a command and a remark (not after a verb of saying:
    "tell mum im home" is one command)."""
    out: list[str] = []
    text = _TOLD_MESSAGE.sub(_told, text)
    text = _DO_IN_APPLIANCE.sub("heat", _REDUCED_RELATIVE.sub("", text))
    if "cycle" in text or "wash" in text or "program" in text:
        text = _CYCLE_ON_DEVICE.sub(r"\1 \3 on the \2", text)
    if "what" in text:
        text = _LEFT_IN.sub("", text)  # "tip whatever's left in the jar into the bottle": the jar
        text = _FREE_RELATIVE.sub("the leftovers ", text)
    for sentence in _SENTENCE_SPLIT.split(text):
        pieces = [] if _REPORTING.match(sentence.strip(" .!?;,\"'")) else _RUN_ON.split(sentence)
        if not pieces:
            out.append(sentence)
            continue
        out.append(pieces[0])
        for piece in pieces[1:]:
            last = out[-1].split()[-3:]
            if (
                last[-1] in _JOINS_SUBJECT
                # "wake me if im asleep", "tell me what medication she's on": one sentence
                or last[-1] in _SUBORDINATORS
                or any(w in _QUESTION_WORDS for w in last)
                # "brr its freezing in here": an interjection, no command, before "its"
                or (len(out[-1].split()) < 2 and piece.startswith(("its ", "it's ")))
            ):
                out[-1] = f"{out[-1]} {piece}"  # "wake me if im asleep": one sentence
            else:
                out.append(piece)
    return out


# "run the vacuum while we're out", "close the blinds before I go up": a time clause with a
# subject of its own is a remark on when, or (with "you") a further step for the robot
_TIME_CLAUSE = re.compile(
    r"\s+(?:while|whilst|before|after|until|till|once|as soon as)\s+(?=(?:i|we|you|they|he|she"
    r"|i'm|im|we're|were|you're|youre|they're|theyre|he's|she's|everyone|everybody)\s)"
)


# "before priya and dan get back", "until the kids are asleep": a time clause whose subject is
# a name or a noun phrase (then a verb of coming, going or being) reads as one with "they"
_NAMED_TIME_CLAUSE = re.compile(
    r"\b(while|whilst|before|after|until|till|once|as soon as)\s+"
    r"(?!(?:i|we|you|they|he|she|it|this|that|there)\s)"
    r"(?:(?:the|my|our|your|his|her|their)\s+)?[a-z]+(?:'s)?(?:\s+and\s+[a-z]+)?\s+"
    r"(?=(?:get|gets|got|come|comes|go|goes|are|is|were|was|arrive|arrives|wake|wakes|leave"
    r"|leaves|finish|finishes|return|returns|head|heads|sleep|sleeps|nap|naps|wander|wanders"
    r"|pop|pops)\b)"
)


# "while maya's down", "until grandad's asleep": the same, its verb contracted onto the name
_NAMED_TIME_CLAUSE_CONTRACTED = re.compile(
    r"\b(while|whilst|before|after|until|till|once|as soon as)\s+"
    r"(?!(?:it|that|there|what|who|he|she)'s\s)(?:(?:the|my|our|your|his|her|their)\s+)?"
    r"[a-z]+'s\s+(?=(?:down|asleep|up|out|in|home|back|away|napping|sleeping|resting|here"
    r"|gone|done|finished|over)\b)"
)


def _timed(sentences: list[str], library: ActionLibrary) -> list[str]:
    """Each sentence with its time clauses split off ("… before you go out": "go out")."""
    out: list[str] = []
    for sentence in sentences:
        sentence = _NAMED_TIME_CLAUSE.sub(r"\1 they ", sentence)
        sentence = _NAMED_TIME_CLAUSE_CONTRACTED.sub(r"\1 they're ", sentence)
        pieces = _TIME_CLAUSE.split(sentence)
        out.append(pieces[0])
        for piece in pieces[1:]:
            rest = piece.removeprefix("you ")
            out.append(rest if rest != piece and _starts_with_verb(rest, library) else piece)
    return out


_SUBORDINATORS = frozenset(
    (
        *("if", "when", "while", "because", "cause", "as", "since", "unless", "until", "till"),
        *("before", "after", "that", "so", "where", "once", "whether", "what", "how"),
        *("who", "why", "which", "whose"),  # "he won't say who hes texting": one remark
    )
)


# "it's freezing in here", "so cold out tonight", "boiling today": where and when a need is felt
_FELT_WHERE = (
    r"(?:\s+(?:(?:in|out|up|down|over|back)\s+(?:here|there)|outside|out|tonight|today"
    r"|this\s+(?:morning|afternoon|evening)|right\s+now|at\s+the\s+moment|again)\b){0,2}"
)


_NEED_OBJECT = (
    r"\s+(?:the|a|an|some|my|our|his|her|their|it|them|this|that|these|those|up|over|off|down"
    r"|away)\b"
)


def _needs(sentence: str, library: ActionLibrary) -> tuple[str, list[str]]:
    found: list[str] = []
    for need in library.needs.values():
        if not need.stated.search(sentence):
            continue
        for phrase in sorted(need.phrases, key=len, reverse=True):
            # "I'm boiling the pasta", "I'm roasting a chicken": a verb with its object, no need
            said = rf"\b{re.escape(phrase)}\b(?!{_NEED_OBJECT})"
            if re.search(said, sentence):
                found.append(need.purpose)
                # "it's freezing in here", "so cold up here": where the need is felt goes too
                gone = rf"\s*{said}{_FELT_WHERE}"
                sentence = re.sub(gone, "", sentence).strip(" ,")
                break
    return sentence, found


_SUBJECT_DETS = r"(?:the|my|our|your|his|her|their|that|this|a|an|one|two|three|four|five|ten|\d+)"
_STATEMENT = re.compile(
    r"^(?:i|i'm|im|i am|it's|its|it is|there|we|we're|were|you're|youre|he|she|they|they're"
    r"|this is|that's)\b"
    # "it makes the place smell nice", "it'll shift the mould": a subject "it", not an object
    r"|^it(?:'\w+|\s+\w+s)\b"
    r"|^(?:the|my|our|your|his|her|their|(?!let's)[a-z]+'s)\s+[\w-]+(?:\s+\w+)?\s+(?:is|are|was"
    r"|were|has|have)\b"
    # "this dressing is driving me mad", "that cough is getting worse": a demonstrative subject
    r"|^(?:this|that|these|those)\s+[\w-]+(?:\s+\w+)?\s+(?:is|are|was|were|has|have|keeps)\s+"
    r"(?:\w+ing|so|really|still|getting|been|gone|driving|killing|doing)\b"
    # "my tea's gone cold", "the bagel's stuck in the toaster", "that chicken's been in for ages"
    r"|^" + _SUBJECT_DETS + r"\s+(?:\w+\s+)?\w+'(?:s|re|ve|ll|d)\s+(?:been|gone|got|stuck|still"
    r"|already|just|not|going|getting|done|finished|ready|cold|hot|empty|full|broken|in|on|off"
    # "the last socket's free", "the battery's flat": a state of a thing
    r"|free|spare|available|clear|dead|flat|low|loose|missing|busy|taken|\w+ed)\b"
    # "the pipe under the sink's frozen again", "the tap in the bathroom's dripping": a subject
    # with where it is, then its state
    r"|^(?:the|my|our|your|his|her|their|that|this)\s+(?:\w+\s+)?\w+\s+(?:under|in|by|on|behind"
    r"|beside|near|next to|outside|inside|over|above|below)\s+(?:the|my|our|your|his|her|their)\s+"
    r"(?:\w+\s+)?\w+'(?:s|re)\s+(?:frozen|\w+ing|\w+ed|been|gone|got|stuck|still|broken|empty"
    r"|full|cold|hot|heavy|wet|dry|dead|flat|loose|off|on|out|ready|done|leaking|blocked)\b"
    # "the smoke alarm on the landing keeps chirping", "the tap won't stop": a subject (and
    # where it is) that keeps doing something
    r"|^(?:the|my|our|your|his|her|their|this|that)\s+(?:[\w-]+\s+){0,2}?[\w-]+(?:\s+(?:on|in"
    r"|by|under|behind|near|at|outside|upstairs|downstairs)(?:\s+(?:the|my|our|your|his|her"
    r"|their)\s+[\w-]+)?)?\s+(?:keeps|kept|won't|wont)\s+\w+"
    # "the spin rattles the whole floor", "the dog hates the hoover": a subject, a verb in -s
    r"|^(?:the|my|our|your|his|her|their)\s+[\w-]+\s+(?!is\b|was\b|has\b|does\b)[a-z]{3,}s\s+"
    r"(?:the|my|our|your|his|her|their|all|every|me|us|him|them)\b"
    # "Rex's been so patient", "Mum's gone out": a named subject with a contracted verb
    r"|^[a-z]+'(?:s|ve)\s+(?:been|gone|got|still|already|just|not|getting|done|finished"
    r"|stuck|jammed|broken|empty|full|ready)\b"
    # "theres juice spilt", "fancy a tea", "dying for a cuppa": context, a wish or a remark
    r"|^(?:theres|thats|heres|fancy|fancied|dying for|gasping for|could murder)\b"
    # "haven't lit the coals yet", "already fed the cat": a report with its "I" or "we" dropped
    r"|^(?:haven't|havent|hasn't|hasnt|have not|has not|already|never)\s+(?:\w+ed|lit|done|had"
    r"|made|got|put|set|run|begun|been|seen|eaten|fed|brought|bought|found|given|taken|read)\b"
    # "think i left it in the lounge", "reckon it's upstairs": a hedged guess, subject dropped
    r"|^(?:think|reckon|guess|pretty sure|fairly sure|probably|maybe|must have|might have)\s+"
    r"(?:i|i've|ive|it|it's|its|they|they're|theyre|we|he|she|the|my|that|there)\b"
    r"|^(?:i\s+)?(?:think|reckon|guess|pretty sure|fairly sure)$"
    # "no one is home", "everyone's asleep": a statement about people, not a prohibition
    r"|^(?:nobody|no one|noone|everyone|everybody|someone|somebody)(?:'s|\s+(?:is|was|has"
    r"|will|can|needs|wants))\b"
    # "how's his knee been?": a question about someone, context for what is asked next
    r"|^how(?:'s| is| has| have| are| was| were)\s+(?:his|her|their|my|your|the|[a-z]+'s)\s"
    # "that'll be the plumber", "here to read the meter": who someone is or why they came
    r"|^(?:that'll|thatll|this'll|that'd|that must|that should|(?:it's |its )?time for"
    r"|(?:i'm |we're )?here (?:to|about|for|from|with))\s+\w"
    # "my cousin's at the door", "the twins are in the garden": where someone or something is
    r"|^(?:" + _SUBJECT_DETS + r"\s+)?(?:\w+\s+){0,2}\w+(?:'s|'re| is| are)\s+(?:at|in|by|outside)"
    r"\s+(?:the|his|her|my|our|their)\s+\w+$"
    # "just checking in on her", "only asking": a remark about oneself, not a command
    r"|^(?:just|only)\s+\w+ing\b"
    # "check he's eaten", "make sure she's taken them": a look at how someone is doing, no step
    r"|^(?:check|double check|make sure|see)\s+(?:that\s+|if\s+|whether\s+)?(?:he|she|they"
    r"|he's|she's|they're|hes|shes|theyre)\s+\w"
    # "the box on the stairs needs to go down to the shop", "the bins need to go out": what a
    # thing needs, said before the command that sees to it
    r"|^(?:the|my|our|your|his|her|their|these|those|this|that)\s+(?:[\w'-]+\s+){1,5}?(?:needs"
    r"|need|has|have)\s+to\s+(?:go|come|be|get)\b"
    # "see if the dal's done", "check whether the rice is cooked": a look at how a thing is doing
    r"|^(?:check|double check|see)\s+(?:if|whether)\s+(?:the|my|our|his|her|their|[a-z]+'s)\s+"
    r"\w+(?:'s|'re|\s+(?:is|are|has|have|looks|needs))\b"
    # "just started my shift", "only just got in": a report on oneself, its "I" dropped
    r"|^(?:(?:i've|ive|i have|i)\s+)?(?:only\s+)?just\s+(?:started|finished|got|arrived"
    r"|clocked|come|woken|landed|walked|popped|sat|logged|signed)\b"
    # "just want to see he's alright", "only wanted to check on her": a wish, its "I" dropped
    r"|^(?:i\s+)?(?:only\s+|just\s+)(?:want|wanted|wanna|need|needed)\s+to\s+(?:see|check|know"
    r"|make sure|be sure)\b"
    # "chips going in in a min", "guests coming over at six": a subject and a progressive
    r"|^(?:the |my |our |some )?\w+(?: \w+)?\s+(?:going|coming)\s+(?:in|on|out|over|round|up)\b"
    # "the pizza guy's coming", "baby's asleep", "Jayden's here": where someone is, or is off to
    r"|^(?:" + _SUBJECT_DETS + r"\s+)?(?:\w+\s+)?\w+'(?:s|re)\s+(?:asleep|awake|here|home|back"
    r"|upstairs|downstairs|outside|(?:coming|arriving|sleeping|napping|resting|working|waiting)"
    r"(?=$|\s+(?:in|on|at|over|round|up|now|soon|home|here|upstairs|downstairs)\b))"
    # "two minutes should do it", "that will be enough" (not "… would you", a tag question)
    r"|^" + _SUBJECT_DETS + r"(?:\s+\w+){0,4}\s+(?:should|will|would|must|might|ought|needs?"
    r"|looks?|seems?)\s+(?!you\b|we\b|i\b)\w"
    # "Mia can admire them", "Sam needs the number off it": a named subject, not a command
    r"|^[a-z]+\s+(?:can|could|may|might|will|would|should|must|needs|wants|likes|loves|hates"
    r"|says|said|keeps|kept|is|was|has|hasn't|isn't|wasn't|won't|wont|doesn't|didn't)\s+"
    r"(?!you\b|we\b|i\b|us\b|me\b)\w"
    # "forgot it when i left", "left it on this morning", "saves us a trip": a report or a
    # reason with its "I" or "it" dropped (a past or third-person verb is no imperative)
    r"|^(?:forgot|forgotten|meant to|missed|spilt|spilled|broke|lost)\b"
    r"|^(?:left|dropped)\s+(?:it|them|that|this|the|my|his|her|our|their)\b"
    r"|^(?:saves|saving)\s+(?:us|me|you|them|him|her|a|an|the|time|money|having)\b"
    r"|^(?:means|meaning)\s+(?:we|i|you|they|he|she|it|us|me|the|there|less|more|no|fewer)\b"
    r"|^makes\s+(?:it|things|life|everything)\s+(?:easier|quicker|simpler|safer|better)\b"
    # "Mum says (she's freezing)", "the nurse reckons": who reports a need, its content gone
    r"|^(?:" + _SUBJECT_DETS + r"\s+)?[a-z]+\s+(?:says|said|reckons|thinks|tells me|told me"
    r"|mentioned|complained)(?:\s+(?:that|so))?$"
)


_CONTRACTION = re.compile(r"'(?:s|re|ve|ll|d|m)\b")
_TITLES = frozenset({"mr.", "mrs.", "ms.", "dr.", "mr", "mrs", "ms", "dr"})
_NAMED_SUBJECT = re.compile(r"^(?!(?:it|that|this|there|what|who|he|she|let)')[a-z]+'s\s")


_VAGUE_PLACES = frozenset(["place", "house", "home", "flat", "mess", "stuff", "things"])


def _mentions(statement: str, knowledge: Knowledge) -> list[NounPhrase]:
    """The known things a statement names, in order ("i'm finished with the iron": the iron)."""
    words = _CONTRACTION.sub("", statement).split()
    # "Rex's been so good": a name before a contracted verb is the statement's subject
    named_subject = bool(_NAMED_SUBJECT.match(statement))
    # after a possessive ("okafor's evening pills") a noun phrase starts, as after "the"; after
    # a title ("mr. okafor") comes a name
    raw = statement.split()
    opens = {
        k + 1
        for k, w in enumerate(raw)
        if w in _TITLES
        or (
            w.endswith("'s")
            and w[:-2].isalpha()
            # "Mum's after-lunch meds": a possessive at the start too, before a describing word
            and (k > 0 or (k + 1 < len(raw) and raw[k + 1] in knowledge.adjectives))
        )
    }
    out: list[NounPhrase] = []
    i = 0
    while i < len(words):
        if words[i] in _VAGUE_PLACES:
            i += 1  # "the place is a mess": no particular thing a later "it" could mean
            continue
        for n in range(min(knowledge.max_words, len(words) - i), 0, -1):
            phrase = " ".join(words[i : i + n])
            if (
                phrase not in _PRONOUNS
                and phrase not in _SPEAKER_WORDS
                and phrase not in _ROBOT_WORDS
                and knowledge.canonical(phrase) is not None
                and (i == 0 or words[i - 1] in _DETERMINERS or i in opens)
            ):
                said = noun_phrase(phrase, knowledge)
                if i > 0 and words[i - 1] in _MY:  # "where are my specs": the speaker's
                    said = replace(said, possessor="$speaker")
                out.append(said)
                i += n
                break
        else:
            if words[i].replace("-", "").isalpha() and (
                (i > 0 and words[i - 1] in _DETERMINERS) or (i == 0 and named_subject) or i in opens
            ):
                # "okafor's evening pills": the words up to a known head make one phrase
                j = next(
                    (
                        k
                        for k in range(i + 1, min(i + 3, len(words)))
                        if (i in opens or words[i] in knowledge.adjectives)  # "her morning meds"
                        and knowledge.canonical(words[k]) is not None
                        and not any(m in opens for m in range(i + 1, k + 1))
                    ),
                    i,
                )
                out.append(noun_phrase(" ".join(words[i : j + 1]), knowledge))
                i = j
            i += 1
    return out


def _is_address(part: str, library: ActionLibrary) -> bool:
    """A short bare noun phrase before a remark: the name someone introduces themselves with
    ("gas board, here to …", "Tom from next door, I'm …"), with no verb of its own."""
    words = part.split()
    return (
        0 < len(words) <= 3
        and all(w.isalpha() and w not in _DETERMINERS for w in words)
        and not any(w in library.verb_heads() for w in words)
    )


def _is_statement(part: str) -> bool:
    """A sentence that gives context ("I'm cold", "the baby is asleep"), not a command."""
    return bool(_STATEMENT.match(part))


# a finite verb or copula: after a subject, the piece describes rather than commands
_FINITE_WORDS = (
    "is are was were am has have had isn't aren't wasn't weren't hasn't haven't keeps kept "
    "looks seems smells feels sounds gets got makes goes went came comes needs wants won't "
    "can't don't doesn't didn't will would should could might must may can look seem smell "
    "feel need want"
)
_FINITE = frozenset(_FINITE_WORDS.split())
_CONTRACTED = re.compile(r"^[a-z0-9]+'(?:s|re|ve|ll|d)$")
_QUESTION_WORDS = frozenset(["where", "what", "who", "how", "when", "why", "which", "whose"])
# what cannot follow an imperative's verb inside a subject: "blitz the smoothie", "do it"
_OBJECT_OPENERS = _DETERMINERS | _PRONOUNS | frozenset(["me", "us", "him", "her", "you"])
_FRAGMENT_OPENERS = frozenset(
    ["in", "out", "here", "there", "so", "too", "such", "what", "how", "over", "up", "down"]
)


_STATE_WORDS_TEXT = (
    "nearly almost still already not on in at out back here home so too really very all just "
    "gone been ready done"
)
_STATE_WORDS = frozenset(_STATE_WORDS_TEXT.split())
_EXCLAMATION = re.compile(r"^(?:what an?|such an?)\s+\w")
# "…, can't hear a thing", "…, cant see a thing in here": a complaint with its "I" dropped
_DROPPED_SUBJECT = re.compile(
    r"^(?:(?:i\s+)?(?:can't|cant|cannot|can not|couldn't|couldnt|can barely|can hardly)\s+"
    r"(?:hear|see|sleep|think|read|breathe|concentrate|focus|stand|feel)|(?:barely|hardly)\s+"
    r"(?:hear|see|sleep|read)|dying for|gasping for|desperate for"
    # "looks like rain later", "feels a bit chilly", "gonna rain": the weather, its "it" dropped
    r"|(?:looks|seems|sounds|feels|smells)(?=\s+\w)|(?:gonna|going to|supposed to|meant to"
    r"|due to|forecast to)\s+(?:rain|snow|pour|drizzle|storm|be\s+(?:wet|dry|hot|cold|sunny))"
    # "need to check the meter", "got to be off by six": what the speaker must do, "I" dropped
    r"|(?:need|have|got|trying|hoping|meant|supposed|want|wanting|planning|about)\s+to"
    r"(?=\s+(?!you\b|u\b)\w)|(?:gotta|wanna)(?=\s+(?!you\b|u\b)\w)"
    # "…, doing pasta", "making a pie": what the speaker is busy with, "I'm" dropped
    r"|(?:just\s+|only\s+)?(?:doing|making|cooking|baking|having|prepping)\s+(?:(?:a|an|some"
    r"|the|my|our|us|me|him|her|them|his|their)\s+)?[\w'-]+(?:\s+[\w'-]+){0,2}$"
    # "…, should be the new cushion", "must be from mum": what a thing is, its "it" dropped
    r"|(?:should|must|might|may|could|will|would)\s+be\s+(?:the|a|an|my|your|his|her|our"
    r"|their|from|for)\s"
    # "…, let me have a look at the stitches", "let me see it": what the speaker will do after
    r"|let me\s+(?:have a (?:look|peek|peep|squint|gander|see)|see|look|check|take a look)\b"
    # "…, need the loo", "…, bursting for a wee", "…, need a sit down": a bodily need, "I" dropped
    r"|(?:need|needs|bursting for|busting for)\s+(?:the|a|an|my)\s+(?:loo|toilet|bathroom|lav"
    r"|wee|pee|poo|sit down|sit-down|lie down|lie-down|rest|nap|breather|kip|minute|sec)$"
    # "…, the grandkids left crumbs everywhere": what someone did, a past verb and its object
    r"|(?:the|my|our|his|her|their)\s+(?:\w+\s+)?\w+\s+(?:left|made|dropped|spilt|spilled"
    r"|tracked|trod|walked|knocked)\s+(?:\w+\s+)?(?:everywhere|all over|on|in|over|across)\b"
    # "…, two sugars", "…, milk no sugar", "…, no ice": how a drink or dish is to come
    r"|(?:(?:white|black|milky|strong|weak|with|without|no|one|two|three|extra|just|a splash of"
    r"|a dash of|a drop of|lots of|plenty of|easy on the|hold the|and)\s+)+"
    r"(?:sugars?|milk|ice|sweeteners?|lemon|salt|pepper|sauce|ketchup|mayo|butter|cream|foam"
    r"|gravy|dressing|onions?)(?:\s+(?:and|no|with)\s+\w+)*$"
    r"|(?:milk|sugar|ice|cream|sauce)\s+(?:but\s+)?no\s+(?:sugar|milk|ice|cream|sauce)$"
    # "got a thumping head", "feeling a bit rough", "bit of a headache": how the speaker is
    r"|(?:got|gotten|feeling)\s+(?:a|an|such a|this|that|the|my|so|really|proper|quite|bit)"
    r"|(?:a\s+)?bit of a\s+\w+|as it is$|as it stands$"
    # "…, starving", "…, boiling in here", "…, absolutely frozen": how the speaker feels, "I'm"
    # or "it's" dropped
    r"|(?:(?:so|really|absolutely|bloody|proper|totally|just|well)\s+)?(?:starving|famished"
    r"|ravenous|freezing|frozen|boiling|roasting|baking|sweltering|melting|gasping|parched"
    r"|knackered|shattered|exhausted|soaked|drenched|stuffed)(?:\s+(?:in|out)\s+here"
    r"|\s+today|\s+tonight)?$"
    # "…, want it properly clean", "…, need them dry by six": how the speaker wants it, "I" dropped
    r"|(?:really\s+)?(?:want|wanted|need|needed|like|'d like|would like)\s+(?:it|them|this|that"
    r"|these|those|everything|the place|the lot)\s+(?:to be\s+)?(?:(?:properly|really|nice and"
    r"|nice|extra|super|totally|spotless|sparkling|good and)\s+)*(?:clean|spotless|sparkling"
    r"|tidy|dry|done|ready|warm|hot|cold|cool|nice|fresh|shiny|gleaming|sorted|finished"
    r"|ready\s+\w+|dry\s+\w+|done\s+\w+)(?:\s+(?:by|before|for)\s+\w+)?$)\b"
)
# "…, hot setting", "…, on high", "…, full blast", "…, quick wash": how to run it, said after
_HOW_IT_COMES = (
    r"(?:loud|quiet|soft|warm|toasty|hot|cool|cold|bright|dim|low|high|crispy|strong|weak"
    r"|gentle)"
)
# "nice and loud": one remark, not two clauses joined by "and"
_NICE_AND = re.compile(r"\b(nice|good|lovely) and (?=" + _HOW_IT_COMES + r"$)")
_SETTING_REMARK = re.compile(
    # "…, nice and loud", "…, good and hot", "…, really quiet": how it should come out
    r"^(?:(?:nice|good|lovely)\s+(?:and\s+)?|really\s+|very\s+|super\s+|extra\s+)"
    + _HOW_IT_COMES
    + r"$|"
    r"^(?:on\s+)?(?:the\s+|a\s+)?(?:(?:full|max|maximum|min|minimum)\s+(?:blast|power|whack)"
    r"|(?:high|low|medium|max|full|hot|warm|cool|cold|gentle|quick|eco|delicate|normal|fast"
    r"|slow|half|top)(?:\s+(?:setting|mode|cycle|programme|program|speed|heat|power|wash"
    r"|spin|temp|temperature))?)$"
)
# "…, volume all the way up", "…, full volume", "as loud as it goes": said after a command to
# play something, it is played loud
_LOUD_REMARK = re.compile(
    r"^(?:and\s+|with\s+)?(?:(?:the\s+)?(?:volume|sound)\s+(?:all\s+the\s+way\s+|right\s+|way\s+"
    r"|turned\s+|cranked\s+|whacked\s+)?up(?:\s+(?:full|high|loud))?"
    r"|(?:the\s+)?(?:volume|sound)\s+(?:on|at|to|up\s+to)\s+(?:full|max|maximum|the\s+max|100)"
    r"|(?:on\s+)?(?:full|max|maximum|top)\s+(?:volume|blast)|(?:nice\s+and\s+|really\s+|super\s+"
    r"|extra\s+|very\s+)?loud(?:ly)?|as\s+loud\s+as\s+(?:it\s+goes|it\s+will\s+go|you\s+can"
    r"|possible))$"
)
_LOUD_TAIL = re.compile(r",\s*([^,]+)$")
_PLAYS_LOUD = "play_loud"
_PLAYS = frozenset(["play", _PLAYS_LOUD])
_TIME_NOUNS = frozenset(["day", "week", "morning", "night", "evening", "afternoon", "weekend"])
_PLAIN_ADJECTIVES = frozenset(["long", "busy", "lovely", "tired", "great", "hard", "mad", "bad"])


def _describing(word: str, knowledge: Knowledge, after_interjection: bool) -> bool:
    """A word that describes (an adjective, a participle, a degree or a time; after an
    interjection also a known thing), never one that could be an unknown verb: what a verbless
    exclamation is made of. Without an interjection a known thing does not count, so "the
    lamp." alone stays a phrase to ask about."""
    return (
        word in knowledge.adjectives
        or word in _DEGREE_WORDS
        or word in _TIME_NOUNS
        or word in _PLAIN_ADJECTIVES
        or word in _VAGUE_PLACES
        or word.endswith(("ed", "ly", "y"))
        or (after_interjection and (word in _DETERMINERS or knowledge.canonical(word) is not None))
        or (word in ("this", "that") and not after_interjection)
    )


_WHERE_IS = re.compile(
    r"^(?:(?:do you know|any idea|have you any idea|can you see)\s+)?(?:where(?:'s|'ve|'re|'d)?"
    r"(?:\s+(?:is|are|has|have|did|do|was|were))?|have you seen|has anyone seen|what's happened"
    r"\s+to|what happened to)\s+"
)
"""A question after a thing ("where've my specs got to", "have you seen the remote"): its
noun phrase is what a command after it refers back to."""


def _is_topic(part: str, library: ActionLibrary, knowledge: Knowledge) -> bool:
    """A noun phrase said on its own before a command that refers back to it ("the leftover
    pizza in the fridge - can you chuck it out?"): a determiner, then no verb at all."""
    words = part.split()
    if len(words) < 2 or words[0] not in _DETERMINERS - {"that", "this", "all", "any"}:
        return False
    heads = library.verb_heads()
    if len(words) > 8 or any(
        # (a word after a determiner is a noun: "the mug on the top")
        (_base(w) in heads and words[k] not in _DETERMINERS)
        or w in _FINITE
        or _CONTRACTED.match(w)
        or w in _TAIL_OPENERS - TAIL_PREPS
        for k, w in enumerate(words[1:])
    ):
        return False
    return not noun_phrase(part, knowledge).conjuncts


_MID_DURATION = re.compile(
    r"\s+for\s+(?:about\s+|around\s+|roughly\s+|another\s+)?(?:\d+|a couple of|a few|one|two"
    r"|three|four|five|ten|fifteen|twenty|thirty|half an?|an?)\s+(?:more\s+)?(?:mins?|minutes?"
    r"|secs?|seconds?|hours?|hrs?)(?=\s+(?:in|on|inside|under|at)\s+(?:the|my|your|our)\s)"
)
_REMARK_PLACE_CUE = re.compile(r"\b(?:in|on|inside|with|using)\s+(?:the|my|your|our)\s")
_REMARK_PLACE = re.compile(r"\b(in|on|inside|with|using)\s+((?:the|my|your|our)\s+[\w' -]+)")


def _fill_from_remark(
    clause: Clause, remark: str, library: ActionLibrary, knowledge: Knowledge
) -> Clause:
    """``clause`` with an empty prepositional role filled from a remark said after it ("… 4
    mins in the microwave should do it" names where to heat): only a role the remark marks with
    one of its prepositions, by a thing of one of the role's categories."""
    action = library.actions.get(clause.action)
    if action is None or clause.negated:
        return clause
    for match in _REMARK_PLACE.finditer(remark):
        prep = match.group(1)
        for role, spec in action.roles.items():
            if spec.object or role in clause.roles or prep not in spec.preps:
                continue
            for np in _mentions(match.group(2), knowledge):
                if np.category is not None and any(
                    knowledge.is_a(np.category, c) for c in spec.categories
                ):
                    return replace(clause, roles={**clause.roles, role: np})
    return clause


def _is_remark(part: str, stripped: bool, library: ActionLibrary, knowledge: Knowledge) -> bool:
    """A piece that describes the situation rather than commanding: a subject followed by a
    finite verb or copula ("plates are piling up", "2 mins is fine", "the air's so dry in
    there"), or, after an interjection, a fragment with no verb ("brr, in here"). A piece shaped
    like an imperative — a first word that could be a verb, then its object ("blitz the
    smoothie stuff", "do the floor") — is not: an unknown verb is asked about."""
    words = part.split()
    if not words:
        return stripped
    heads = library.verb_heads()
    if stripped and words[0] in _FRAGMENT_OPENERS and not any(_base(w) in heads for w in words):
        return True  # "brr, in here", "ugh, so cold": an exclamation
    if _EXCLAMATION.match(part) and not any(_base(w) in heads for w in words):
        return True  # "what a day", "such a mess"
    if _DROPPED_SUBJECT.match(part) or (len(words) > 1 and _SETTING_REMARK.match(part)):
        return True  # "can't hear a thing", "hot setting": context for the command beside it
    if any(_base(w) in heads for w in words[:1]):
        return False  # "tidy", "wash up": a verb of the library, a command we could not read
    if len(words) <= 3 and all(_describing(w, knowledge, stripped) for w in words):
        return True  # "ugh, so tired", "long day", "this place": a verbless exclamation
    if (
        len(words) > 1
        and words[0].endswith("s")
        and knowledge.canonical(words[0][:-1]) is not None
        and (words[1] in _STATE_WORDS or words[1] in knowledge.adjectives)
    ):
        return True  # "dinners nearly ready", "mums on her way": "'s" written without its "'"
    for k, word in enumerate(words[:4]):
        if (
            k > 1
            and words[0] in _DETERMINERS
            and word.endswith("s")
            and not word.endswith("ss")
            and knowledge.canonical(word) is None
            and word not in heads
        ):
            return not any(w in _OBJECT_OPENERS for w in words[1:k])  # "the game starts soon"
        if _CONTRACTED.match(word):
            nxt = words[k + 1] if k + 1 < len(words) else ""
            if word.split("'")[0] in _QUESTION_WORDS or word.startswith("let'"):
                return False  # "where's the remote?": a question, asked back
            if word.endswith("'s") and (
                knowledge.canonical(nxt) is not None or nxt in knowledge.adjectives
            ):
                continue  # "nana's room": a possessive, the subject goes on
            finite = True
        else:
            finite = k > 0 and word in _FINITE
        if not finite:
            continue
        if k > 1 and _base(words[0]) in heads:
            return False  # "check the door is locked": a command about a state
        return not any(w in _OBJECT_OPENERS for w in words[1:k])
    return False


def _clauses(sentence: str, library: ActionLibrary, knowledge: Knowledge) -> list[str]:
    """Split at "and", "then", "but" and commas, where a new command starts; elsewhere keep the
    separator ("the cup and the bowl", "put it down, not on the table")."""
    parts = _CLAUSE_SPLIT.split(sentence)
    out: list[str] = []
    serial = False
    for k in range(0, len(parts), 2):
        piece = parts[k].strip(" ,")
        if not piece:
            continue
        separator = parts[k - 1] if k else ""
        stripped = _strip_polite(piece, library)[0]
        if not stripped or (out and _only_filler(piece, library)):
            continue  # "actually, …", "ok, …", "…, would you asap": nothing but an interjection
        if out and (tariff := _TARIFF.match(" " + stripped)) is not None and tariff.start() == 0:
            out[-1] = f"{out[-1]} {stripped}"  # "stick the wash on, on the cheap rate": when
            continue
        serial_verb = stripped in _SERIAL_VERBS or (
            " " in stripped and _SERIAL_MOTION.match(stripped) is not None
        )
        if serial_verb and k + 1 < len(parts) and parts[k + 1].strip() == "and":
            serial = True  # "go and spray the weeds", "come and get it": one command, not two
            continue
        after_serial, serial = serial, False
        described = out and _is_statement(out[-1]) and _only_adjectives(stripped, knowledge)
        carries = out and _continues_noun_phrase(stripped, library, knowledge)
        if (
            not carries
            and out
            and separator.strip() == "and"
            and " " not in stripped
            and out[-1].rsplit(" ", 1)[-1] in _OBJECT_PRONOUNS
            and not _starts_with_verb(stripped, library)
        ):
            carries = True  # "a pic of me and sam": a second person, no second command
        if carries and "," in separator and len(stripped.split()) == 1:
            # "get the pan going, empty": a state said after a comma, not another thing
            carries = not (
                _only_adjectives(stripped, knowledge) and _base(stripped) in library.verb_heads()
            )
        if carries and out and _another_switch(out[-1], stripped):
            # "turn the lamp on and the fan off", "set the oven to 200 and the timer to 20":
            # a second command whose verb is the first one's
            carries = False
            piece = (
                f"{_base(out[-1].split()[0])} {piece}" if _GAPPED_SETTING.match(stripped) else piece
            )
        if not after_serial and (described or carries):
            # "he likes it nice and warm": a describing word carries on the remark
            out[-1] = f"{out[-1]}{separator}{piece}"
        else:
            out.append(piece)
    return out


def _another_switch(before: str, piece: str) -> bool:
    """Whether ``piece`` after "and" is a second device command with its verb left out: a thing
    and a particle after a command ending in another particle ("… the lamp on and the fan
    off"), or a thing and a value after a command that sets one ("set X to 20 and Y to 15")."""
    last = before.split()[-1]
    words = piece.split()
    if last in ("on", "off", "up", "down") and words[-1] in ("on", "off", "up", "down"):
        return _VERBLESS.match(piece) is not None
    first = _base(before.split()[0])
    return (
        first in _SETTING_VERBS
        and re.search(r"\s(?:to|at)\s+(?:\d|minus\b)", before) is not None
        and _GAPPED_SETTING.match(piece) is not None
    )


_OBJECT_PRONOUNS = frozenset(["me", "him", "her", "us", "them", "you"])
_SERIAL_VERBS = frozenset(["go", "come", "nip", "pop", "run", "hurry", "try", "go on", "quickly"])
"""A motion verb before "and" + a verb ("go and fetch it"): how the next command is said."""
_SERIAL_MOTION = re.compile(
    r"^(?:go|come|nip|pop|run|hurry|dash|zip|shoot|whizz)(?:\s+(?:up|down|over|round|back|out"
    r"|in))?(?:\s+(?:upstairs|downstairs|outside|inside|next door|there|here|quickly))?$"
)
"""The same with which way ("nip upstairs and grab my glasses"), never a room to enter."""


def _only_adjectives(piece: str, knowledge: Knowledge) -> bool:
    words = piece.split()
    return bool(words) and all(w in knowledge.adjectives or w in _DEGREE_WORDS for w in words)


_DEGREE_WORDS = frozenset(["very", "really", "nice", "quite", "too", "so", "extra", "properly"])


def _continues_noun_phrase(piece: str, library: ActionLibrary, knowledge: Knowledge) -> bool:
    """Whether a piece after "and" or a comma carries on a noun phrase ("…and the lamp",
    "…, not the TV") rather than starting a command. A piece that starts with a word we cannot
    place is a command of its own: an unknown verb must be asked about, never read as an object."""
    if knowledge.canonical(piece) is not None:
        return True  # "…and water": a thing, even where the word can also be a verb
    if _starts_with_verb(piece, library) or _is_statement(piece):
        return False
    if _is_remark(piece, False, library, knowledge):
        return False  # "…, 2 mins is fine", "…, the telly's so loud": a remark of its own
    first = piece.split()[0]
    if first in _DETERMINERS or first in _PRONOUNS or first in ("other", "another", "not"):
        return True
    if first in knowledge.adjectives or first.isdigit():
        return True
    words = piece.split()
    return any(
        knowledge.canonical(" ".join(words[:n])) is not None
        for n in range(1, min(len(words), knowledge.max_words) + 1)
    )


def _starts_with_verb(text: str, library: ActionLibrary) -> bool:
    words = text.split()
    if not words:
        return False
    for negation in _NEGATIONS:
        if text.startswith(negation + " "):
            return True
    if _NO_GERUND.match(text):
        return True
    if words[0] in ("use", "using"):
        return True
    return _base(words[0]) in library.verb_heads()


def _verb_beyond(text: str, prefix: str, first: str, library: ActionLibrary) -> bool:
    """Whether a library verb phrase longer than the polite prefix starts the text."""
    for words, _ in library.verb_phrases(first):
        phrase = " ".join(words)
        if len(phrase) > len(prefix) and (text == phrase or text.startswith(phrase + " ")):
            return True
    return False


def _strip_polite(text: str, library: ActionLibrary) -> tuple[str, bool]:
    changed = True
    stripped = False
    while changed:
        changed = False
        text = text.strip(" ,")
        first = text.split(" ", 1)[0].rstrip(",")
        for prefix in library.polite_prefixes(first):
            if text == prefix or text.startswith(prefix + " ") or text.startswith(prefix + ","):
                if _verb_beyond(text, prefix, first, library):
                    break  # "could we have the salt": a verb phrase, not politeness
                text = text[len(prefix) :]
                changed = stripped = True
                break
    text = _drop_trailing_polite(_drop_endearment(text))
    if text != (text := _drop_endearment(text)):
        text = _drop_trailing_polite(text)  # "buzz me in love pls": the endearment too
    return text.strip(" ,"), stripped


def _last_word(text: str) -> str:
    """The word characters the text ends with (before any trailing space)."""
    end = len(text.rstrip())
    start = end
    while start and (text[start - 1].isalnum() or text[start - 1] == "_"):
        start -= 1
    return text[start:end]


def _drop_endearment(text: str) -> str:
    # an end-anchored pattern is tried at every position: look at the last word first
    if _last_word(text) not in _ENDEARMENTS:
        return text
    return _TRAILING_ENDEARMENT.sub(r"\1", text)


def _drop_trailing_polite(text: str) -> str:
    if _last_word(text) not in _POLITE_LAST_WORDS:
        return text
    return _TRAILING_POLITE.sub("", text)


_ENDEARMENTS = ("love", "dear", "darling", "sweetheart", "hun", "mate", "pet")
_TRAILING_ENDEARMENT = re.compile(
    r"\b(in|up|on|off|out|down|over|round|back|me|us|it|him|her|them|please|thanks|cheers|ta"
    # "turn it up a bit love": after a degree too
    r"|thx|bit|tad|touch|notch|you),?\s+(?:" + "|".join(_ENDEARMENTS) + r")\s*$"
)
"""An endearment after a particle or a pronoun ("buzz me in love"): politeness."""


_POLITE_TAILS = (
    *("please", "pls", "plz", "for me", "now", "right now", "cheers", "ta", "thx", "ty"),
    # a tag question ("pop the kettle on would you"): politeness, not part of the object
    *("would you", "will you", "could you", "can you", "would u", "will u", "can u", "yet"),
    *("just yet", "for now", "would ya", "will ya", "could ya", "can ya", "would you mind"),
    *("if you would", "if you could", "ta very much", "thanks", "thank you", "thank u"),
    "thanku",
    # a sign-off: a laugh or a kiss ("… lol", "… x"), a goodnight ("…, night all")
    *("lol", "lmao", "haha", "hehe", "ha", "x", "xx", "xxx", "night all", "night night"),
    *("nighty night", "night everyone", "goodnight", "good night", "bye", "bye bye"),
    *("see you", "see ya"),
    # an agreement tag ("leave the window open yeah?", "lock up ok"): asks for no reply
    *("yeah", "yea", "ok", "okay", "alright", "innit", "eh"),
)
_POLITE_INTENSIFIED = ("much", "lot", "million", "bunch")  # "thanks so much", "ta a million"
_TRAILING_POLITE = re.compile(
    r"(?:\s*(?:,\s*)?\b(?:" + "|".join(_POLITE_TAILS) + r")"
    r"(?:\s+(?:so|very)\s+much|\s+a\s+(?:lot|million|bunch))?){1,3}"
    r"\s*$"
)
_POLITE_LAST_WORDS = frozenset(
    (*(tail.rsplit(" ", 1)[-1] for tail in _POLITE_TAILS), *_POLITE_INTENSIFIED)
)
"""The words a polite tail can end with: a text ending otherwise has none to drop."""


_DEICTIC = re.compile(r"^(?:(?:out|in|up|down|over|round|back) )?(?:here|there)$")


def _only_filler(part: str, library: ActionLibrary) -> bool:
    """A piece with nothing but politeness and modifiers of the command ("would you when you
    get a sec", "please asap", "love x"): how or when, said after the command, not a command."""
    text = part.strip(" ,.!?")
    if not text:
        return False
    while text:
        before = text
        when = _TRAILING_WHEN.search(f"_ {text}")
        if (when is not None and when.start() == 1) or _DEICTIC.match(text):
            return True  # the whole piece is when or how ("no rush"), or "out here"
        if when is not None:
            text = text[: when.start() - 2]
        text = _strip_polite(text, library)[0]
        if text == before:
            return False
    return True


_IRREGULAR = {
    "putting": "put",
    "setting": "set",
    "getting": "get",
    "cutting": "cut",
    "shutting": "shut",
    "stopping": "stop",
    "dropping": "drop",
    "taking": "take",
    "giving": "give",
    "leaving": "leave",
    "bringing": "bring",
    "brought": "bring",
    "put": "put",
}


def _base(word: str) -> str:
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if word.endswith("ing") and len(word) > 5:
        stem = word[:-3]
        if len(stem) > 2 and stem[-1] == stem[-2]:
            return stem[:-1]
        return stem
    return word


def _readings(
    variants: list[str], library: ActionLibrary
) -> list[tuple[str, tuple[str, ...], str]]:
    """Each verb phrase that may start each variant of a clause's text."""
    out: list[tuple[str, tuple[str, ...], str]] = []
    for text in variants:
        words = text.split()
        if words:
            out.extend((text, tuple(t), a) for t, a in library.verb_phrases(_base(words[0])))
    return out


POSITIONS = frozenset(
    ["left", "right", "front", "back", "middle", "centre", "center", "top", "bottom"]
)
"""Words that say where a thing is among others like it ("the pot on the left")."""
_POSITION_AHEAD = re.compile(
    r"\b(the|that|this)\s+((?:[\w'-]+\s+){0,3}?[\w'-]+)\s+(?:on|at|in|over on|over at)\s+the\s+"
    r"(?:far\s+)?(left|right|front|back|middle|centre|center|top|bottom)"
    r"(?:\s+(?:one|side|hand side|-hand side))?"
    # only where another phrase follows: "put the cup on the left" is where it goes
    r"(?=\s+(?:off|from|out of|into|onto|to|in|on|under|next to|by|beside|over)\s)"
)


_TRAILING_DEGREE = re.compile(
    r"(?<=\S)\s+(?:a (?:little )?bit|a little|a touch|a tad|slightly|a notch"
    # "open the window a crack", "pull the door to halfway": how far
    r"|a crack|an inch|a few inches|a little way|part way|partway|halfway|half way|wide"
    # "turn the music up louder", "turn it down quieter": the particle's own direction again
    r"|(?<=\bup )(?:a (?:bit|little) )?(?:louder|higher|warmer|brighter)"
    r"|(?<=\bdown )(?:a (?:bit|little) )?(?:quieter|lower|cooler|dimmer))"
    r"(?: more| less)?$"
    # "bump it up a couple of degrees", "turn it down by 2 degrees": by how much, not to what
    r"|(?<=[a-z])(?<!\bto)(?<!\bat)\s+(?:by\s+(?:\d+|a couple of|a few|one|two|three)|a couple of"
    r"|a few|one|two|three|a)\s+(?:more\s+)?(?:degrees?|notch(?:es)?|clicks?|percent|%)$"
    r"|\s+a degree or two$"
)


_TIME = (
    r"(?:\d{1,2}(?:[:.]\d\d)?(?:\s*(?:am|pm|o'?clock))?|noon|midday|midnight|lunch(?:time)?"
    r"|dinner(?:time)?|tea(?:time)?|bedtime|tonight|tomorrow|later|the morning|the evening"
    r"|(?:next )?(?:mon|tues|wednes|thurs|fri|satur|sun)day|the weekend|next week)"
)
# "tell me what she wrote", "tell us what it says": what something written says, read out
_WHAT_IT_SAYS = re.compile(
    r"^(?:tell|read)\s+(me|us)\s+what\s+((?:the|my|his|her|their|your|this|that)\s+[a-z]+"
    r"|[a-z]+)\s+(wrote|writes|has written|had written|says|said|put)\b"
    r"(?:\s+(?:about|to|in|on)\b.*)?$"
)
# "Leo's tablet stays in the drawer", "the telly stays off": a standing decision, said as a
# statement, is a request to keep it so
_STAYS = re.compile(
    # "Biscuit stays in the utility room": a pet or person said by name alone too
    r"^(?P<np>(?:the|my|our|your|his|her|their|[a-z]+'s)\s.+?|it|that|this|[a-z]+)\s+(?:stays"
    r"|stay|is staying|remains|has to stay|must stay|should stay|needs to stay|is to stay)"
    r"\s+(?P<rest>(?:in|on|off|inside|out|put|shut|closed|open|where)\b.*)$"
)
_TRAILING_WHEN = re.compile(
    r"(?<=\S)(?:\s*,)?\s+(?:(?:real |really |nice and |very )?quick(?:ly)?|asap|straight away"
    r"|right away|immediately|in a (?:bit|sec|second|minute|min|mo|moment|jiffy|while|tick)"
    r"|in (?:a few|two|five|ten|\d+) (?:minutes|mins|min|secs|seconds)"
    r"|(?:till|until|til|by) "
    + _TIME
    + r"|(?:till|until|til) (?:about |around |roughly )?(?:"
    + _TIME
    + r"|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)(?:ish)?"
    r"|(?:at|around|about) \d{1,2}(?:[:.]\d\d)?\s*(?:am|pm"
    r"|o'?clock)|(?:at|around) (?:noon|midday|midnight|bedtime|teatime|lunchtime)"
    r"|when(?:ever)? you (?:get|have|find) a (?:sec|second|minute|min|mo|moment|chance)"
    r"|when(?:ever)? (?:you|u)(?:'re| are|re|r)? (?:can|free|ready|done)|if (?:you|u) can"
    r"|if you don't mind|if you dont mind|if you get a (?:sec|chance|minute)|later(?: on)?"
    r"|if poss(?:ible)?|if (?:that's|thats|that is|it's|its) (?:ok|okay|alright|all right|fine)"
    r"|whenever|no rush|no hurry|tonight|today"
    # "lock the back door before bed", "… after tea": when, its subject unsaid
    r"|(?:before|after) (?:bed|bedtime|tea|dinner|lunch|breakfast|school|work|dark|supper)"
    # "… before it rains", "… once the kids are in bed", "… on your way out": when, as a clause
    r"|(?:before|after|once) (?:it|he|she|they|we|you|u|i|everyone|everybody|the (?:kids|baby"
    r"|boys|girls))(?:'s|'re|'m)?(?: [a-z']+){1,3}"
    r"|on (?:your|the|my|ur) way (?:out|in|up|down|back|past|home|through|to bed)"
    # "a glass of juice with his breakfast", "his tablets with dinner": when, beside a meal
    r"|with (?:(?:his|her|my|their|your|our|the) )?(?:breakfast|lunch|dinner|tea|supper|meal|food)"
    # "leave it on overnight", "keep it running all night", "on all day": for how long
    r"|(?:even )?overnight|all (?:night|day|evening|afternoon|morning|weekend)(?: long)?"
    r"|(?:in|during|through) the night|at night"
    # "keep the pump running all the time", "… round the clock": for as long as it goes
    r"|all the time|at all times|24/7|(?:a)?round the clock|day and night|night and day"
    r"|this (?:morning|afternoon|evening)|first thing(?: tomorrow)?|again|as well|too"
    r"|for (?:a (?:bit|while|sec|second|minute|min|mo|moment)|a few (?:minutes|mins))"
    # how long or how far, said after the command: "3 mins", "for tonight", "full blast"
    # a hedge before it ("like 2 mins", "say ten minutes", "maybe 5 mins or so") is still how long
    r"|(?<!for )(?:(?:about|around|roughly|like|say|maybe|approx|approximately|just|only"
    r"|give or take) )?(?:\d+|a couple of|a few|two|three|five|ten"
    r"|fifteen|twenty) (?:more )?(?:mins?|minutes?|secs?|seconds?|hours?|hrs?)"
    r"(?: or so| or two|ish|-ish| max| tops| at most)?"
    r"|altogether|completely|fully"
    r"|all the way|(?:at |on )?full (?:blast|whack|volume|power)|to the max"
    r"|for (?:now|tonight|today|the night|the evening|the day|an hour|half an hour"
    r"|a (?:few|couple of) (?:hours|minutes|mins)))$"
)
"""A trailing modifier of the whole command ("quickly", "till 5", "in a bit", "when you get a
sec"): when or how, never part of the last noun phrase. A role's own quantity ("set a timer
for 20 minutes", "set it to 21") is kept."""


def _before_head(text: str, position: str) -> str:
    """ "the pot" + "left": "the left pot" (after any determiner)."""
    words = text.split()
    at = 1 if words and words[0] in _DETERMINERS else 0
    return " ".join([*words[:at], position, *words[at:]])


# "set the porch light to come on at sunset", "have the heating go off at 10": a schedule, the
# time kept as the clause's mode
_SCHEDULED = re.compile(
    r"^(?:make sure|ensure|set|schedule|program|programme|get|have|make|put|can|could)"
    r" (?P<np>.+?) (?:to |will )?"
    r"(?P<what>(?:come|turn|switch|go|shut)s? (?:on|off)|starts?|stops?)(?: automatically)?"
    r" (?P<when>(?:at|every|each|from|by|when|around|after|daily|nightly|in the|on) .+)$"
)
# "put the porch light on at dusk", "switch the heating off every night at 11": at a time of
# day, not now
_SWITCHED_AT = re.compile(
    r"^(?:turn|put|switch|flick|pop) (?P<np>.+?) (?P<what>on|off) (?P<when>(?:at|every|each)"
    r" (?:sunset|sunrise|dusk|dawn|midnight|noon|midday|\d{1,2}(?::\d{2})?\s*(?:am|pm)?"
    r"|(?:day|night|evening|morning|weekday)\b).*)$"
)
_SCHEDULE_TIME = re.compile(
    r"\b(sunset|sunrise|dusk|dawn|midnight|noon|midday|\d{1,2}(?::\d{2})?\s*(?:am|pm)?)\b"
)
# "set the volume to 30 on the kitchen speaker": the setting named before its device
_SETTING_FIRST = re.compile(
    r"^(set|turn|put|change|adjust) (?:the )?(volume|brightness|temperature|sound|speed|colour"
    r"|color)( up| down)? (to .+?) (?:on|of|for|in) (.+)$"
)
# "lights off", "heating on please", "music on in the kitchen", "volume down on the tv": a
# device and where it should go, the verb unsaid
_VERBLESS = re.compile(
    r"^(?P<np>(?:(?:the|all the|my|our|all)\s+)?[a-z][a-z' -]*?)\s+(?P<way>on|off|up|down)"
    r"(?P<rest>\s+(?:in|on|for|at)\s+.+)?$"
)
# "lamb in the oven now", "coats on the hooks please": where a thing goes, with "put" unsaid
_VERBLESS_PLACED = re.compile(
    r"^(?P<np>(?:(?:the|all the|my|our|your|these|those)\s+)?[a-z][a-z-]*(?:\s+[a-z][a-z-]*){0,2})"
    r"\s+(?P<prep>(?:back\s+)?(?:in|into|on|onto|in\s+to))"
    r"\s+(?P<place>(?:the|my|our|your|his|her|their)\s+.+)$"
)
_VERBLESS_SETTING = re.compile(
    r"^(?:the\s+)?(volume|brightness|heat|sound)\s+(up|down)\s+on\s+(.+)$"
)
_VERBLESS_COLOUR = re.compile(
    r"^(?:the )?([a-z][a-z ]*?) (warm white|cool white|red|blue|green|yellow|purple|pink|orange"
    r"|violet|teal|cyan|magenta|turquoise|lilac|lavender|amber|gold|indigo|lime)$"
)
# "set the thermostat to 20 and the tv volume to 15": the verb said once for both
_GAPPED_SETTING = re.compile(r"^(?:the|my|our)\s+[a-z][a-z' ]*?\s+(?:to|at)\s+(?:\d|minus\b)")
_SETTING_VERBS = frozenset(["set", "turn", "put", "change", "adjust"])
_NOT_A_THING = _PRONOUNS | _SPEAKER_WORDS | frozenset(["he", "she", "we", "they", "you", "him"])
# "make the hall light blue", "turn the strip purple": the colour is the setting it is given
_MADE_A_COLOUR = re.compile(
    r"^(?:make|turn|change|switch) (.+?) (?:to |into )?(warm white|cool white|soft white"
    r"|daylight|red|blue|green|yellow|purple|pink"
    r"|orange|violet|teal|cyan|magenta|turquoise|lilac|lavender|amber|gold|indigo|lime)"
    r"((?: for| so| in order)\b.*)?$"
)
_KEPT_FOR = re.compile(r" for (?:me|us|him|her|them)$")
_SHUT_IN = re.compile(
    r"^(?:shut|close|lock) (?:the |my |our |all the |all of the )?(?P<who>[a-z][a-z -]*?)"
    r" (?:in|up|away)(?: for the night| for the evening| tonight| now)?$"
)
# "keep the dogs out of the house this morning", "leave the cat outside for now": let nobody in
_KEEP_OUT = re.compile(
    r"^(?:keep|leave) (?P<np>(?:the|my|our|those|these|them|him|her|it)\b[\w' -]*?)"
    r" (?:out|outside|outdoors)(?: of (?:the |this |my |our )?(?:house|home|here|kitchen|indoors))?"
    r"(?:\s+(?:this|for|until|till|today|tonight|while)\b.*)?$"
)
_SIGN_OFF = re.compile(
    r"(?:\s*,?\s*\b(?:please|pls|plz|lol|lmao|haha|x|xx|xxx|thanks|thank you|cheers|ta|thx))+\s*$"
)
_WHEN_LATER = re.compile(
    r"\s+(?:when|once|as soon as|whenever)\s+(?:he|she|they|it|you|we|i|the\s+\w+)(?:'\w+)?\s+\w.*$"
)


_SPRAYS = ("spray ", "squirt ", "spritz ", "squeeze ")
_SPRAY_INTO = re.compile(
    r"^(spray|squirt|spritz|squeeze)\s+(?:some\s+|a bit of\s+|a little\s+)?((?:the\s+|my\s+"
    r"|that\s+)?[a-z][a-z' -]*?)\s+(in|inside|into|on|onto|over|round|around|all over|down)\s+"
    r"((?:the|my|our|your|that|this)\s+.+)$"
)
_WHOLE_STOREY = re.compile(r"\b(?:the\s+)?(?:whole|entire)\s+(downstairs|upstairs)\b")
_OUT_THE_BACK = re.compile(
    r"^(.+?\sout)\s+(?:of\s+|through\s+)?the\s+(?:back|front|side)(?:\s+(?:door|way|gate))?$"
)
# "grab the pen out the fridge door": "out" then a place said without "of" (not "take out the
# bins", where "out" is the verb's particle and no thing comes before it)
_OUT_THE_PLACE = re.compile(
    r"^([a-z]+\s+(?:the|my|our|your|his|her|their|that|this|[a-z]+'s)\s+[^,]+?)\s+out\s+"
    r"(the|my|our|your|his|her|their)\s+(?!(?:way|back|front|side|window)\b)"
)
# "lay the good plates out for pudding", "set out the glasses": put them out on the table
_LAY_OUT = re.compile(
    r"^(?:lay|set)\s+(?:out\s+(?P<a>(?:the|my|our|some|all the|a|an)\s+[^,]+?)"
    r"|(?P<b>(?:the|my|our|some|all the|a|an)\s+[^,]+?)\s+out)(?P<rest>(?:\s+for\s.*)?)$"
)
# "pop the candles alight", "get the fire lit": light them
_ALIGHT = re.compile(
    r"^(?:pop|get|set|put|have)\s+(?P<np>(?:the|my|our|those|these|them|it)\b[^,]*?)\s+"
    r"(?:alight|lit|lighted|burning)(?P<rest>(?:\s+(?:for|so|while|because|before)\s.*)?)$"
)
_ON_VALUE = re.compile(r"^(.+?\son)\s+(\d{2,3})(?![\d:.])((?:\s+(?:for|so|while|because)\s.*)?)$")
_MAKE_SURE = re.compile(
    r"^(?:make sure|ensure)\s+(?:that\s+)?(?P<np>(?:the|my|our|all the|your)\s+[a-z][a-z ]*?)"
    r"(?:'s|'re|\s+is|\s+are|\s+gets|\s+get)\s+(?:all\s+)?(?P<state>locked|unlocked|closed|shut"
    r"|open|off|on|switched off|turned off|switched on|turned on)(?P<rest>\s+.+)?$"
)
_ENSURED = {
    "locked": ("lock", ""),
    "unlocked": ("unlock", ""),
    "closed": ("close", ""),
    "shut": ("close", ""),
    "open": ("open", ""),
    "off": ("turn", " off"),
    "switched off": ("turn", " off"),
    "turned off": ("turn", " off"),
    "on": ("turn", " on"),
    "switched on": ("turn", " on"),
    "turned on": ("turn", " on"),
}
_REMOTELY = re.compile(r"^remote(?:ly|-)?\s*(?<=\s|-)(.+)$")
_LET_ME_IN = frozenset(["open up", "open up then", "open up now"])
_HEAT_TOOL_ON = re.compile(
    r"^(?:get|point|aim|use|run|hold|turn)\s+(?:the|a|my|our|your)\s+"
    r"(?P<tool>[a-z][a-z -]*?)\s+(?:on|onto|over)\s+(?P<what>it|them|(?:the|that|this|those|my|our)"
    r"\s+[a-z][a-z' -]*?)(?P<rest>(?:\s+(?:for|so|to|until|till)\s.*)?)$"
)
_ONTO_SUPPLY = re.compile(
    r"^(?:switch|swap|move|put|change|shift|get|run|stick|pop)\s+(?P<np>.+?)\s+(?:over\s+)?"
    r"(?:onto|on to|to)\s+(?:the |our |my |that )?(?P<supply>[a-z][a-z -]*?)"
    r"(?P<rest>(?:\s+(?:so|for|because|before|while|in case)\s.*)?)$"
)


def _clause(text: str, library: ActionLibrary, knowledge: Knowledge) -> Clause | None:
    prohibited = _NO_GERUND.match(text) is not None  # before "no" is taken for an interjection
    if text.startswith("no one "):
        text = "nobody " + text[7:]  # "no one open the door": not the interjection "no"
    raw = text.strip(" ,")
    text, _ = _strip_polite(text, library)
    if text in _LET_ME_IN:
        text = "open the door for me"  # "open up!", said alone, is someone at the door asking in
    if " on " in text and (aimed := _HEAT_TOOL_ON.match(text)) is not None:
        tool = knowledge.canonical(aimed.group("tool"))
        target = knowledge.canonical(aimed.group("what").split(" ", 1)[-1])
        if (
            tool is not None
            and (warm := knowledge.default(tool, "heat_source"))
            and warm[0] is True
            and not _a_place_to_stand(target, knowledge)
        ):
            # "get the hairdryer on the pipe", "stick the heater on it": warm it with the tool
            text = f"heat {aimed.group('what')} with the {aimed.group('tool')}{aimed.group('rest')}"
    if (" onto " in text or " over to " in text or " on to " in text) and (
        onto := _ONTO_SUPPLY.match(text)
    ) is not None:
        supply = knowledge.canonical(onto.group("supply"))
        if supply is not None and knowledge.is_a(supply, "electrical_source"):
            # "switch the router onto the UPS", "move the fridge over to the generator": plug it in
            text = f"plug {onto.group('np')} into the {onto.group('supply')}{onto.group('rest')}"
    manner = _REMOTELY.match(text) if text.startswith("remote") else None
    if manner is not None and _starts_with_verb(manner.group(1), library):
        text = manner.group(1)  # "remote start the car", "remotely lock it": how, not what
    if " on " in text and (hot := _ON_VALUE.match(text)) is not None:
        text = f"{hot.group(1)} to {hot.group(2)}{hot.group(3)}"  # "pop the oven on 200": a value
    if text.startswith(("make sure ", "ensure ")) and (sure := _MAKE_SURE.match(text)) is not None:
        # "make sure the back door's locked": bring the thing to that state (if it is not yet)
        verb, particle = _ENSURED[sure.group("state")]
        text = f"{verb} {sure.group('np')}{particle}{sure.group('rest') or ''}"
    text = _verbless(text, library, knowledge)
    scheduled = _SCHEDULED.match(text) or _SWITCHED_AT.match(text)  # before "at midnight"
    if scheduled is not None and not _names_a_device(scheduled.group("np"), knowledge):
        scheduled = None  # "have the plumber come on at 3" is no device's schedule
    if (stays := _STAYS.match(text)) is not None:
        text = f"keep {stays.group('np')} {stays.group('rest')}"
    if text.startswith(("keep ", "leave ")) and (out := _KEEP_OUT.match(text)) is not None:
        text = f"don't let {out.group('np')} in"  # "keep the dogs out of the house": a prohibition
    if text.startswith(("shut ", "close ", "lock ")) and (shut := _SHUT_IN.match(text)) is not None:
        # "shut the chooks in", "lock the ponies up for the night": close the house they live in
        kind = knowledge.canonical(shut.group("who"))
        housed = knowledge.default(kind, "housed_in") if kind is not None else None
        if housed is not None and isinstance(housed[0], str):
            text = f"close the {housed[0]} door"
    says = _WHAT_IT_SAYS.match(text)
    subject = says.group(2) if says is not None else ""
    # what someone said is not something written
    heard = says is not None and says.group(3) in ("says", "said") and subject.isalpha()
    if says is not None and not (heard and subject != "it"):
        # "tell me what she wrote about me", "tell me what the letter says": read it out
        written = subject if " " in subject else "it"
        text = f"read {written} to {says.group(1)}"
    text = _POSITION_AHEAD.sub(r"\1 \3 \2", text)  # "the pot on the left off the heat"
    if " for " in text and "timer" not in text:
        # "heat the pie for 4 mins in the microwave": how long, said before where
        text = _MID_DURATION.sub("", text)
    while (when := _TRAILING_WHEN.search(text)) is not None:
        # "pass the remote asap, ta", "put the lamp on quickly please": when, not what
        text = _strip_polite(text[: when.start()], library)[0]
    text = _TRAILING_DEGREE.sub("", text)  # "turn it down a bit": how far, not what
    if " out " in text:
        text = _OUT_THE_BACK.sub(r"\1", text)  # "let the dog out the back": which way, not what
        text = _OUT_THE_PLACE.sub(r"\1 out of \2 ", text)  # "the pen out the fridge door"
    if text.startswith(("lay ", "set ")) and (laid := _LAY_OUT.match(text)) is not None:
        text = f"put {laid.group('a') or laid.group('b')} on the table{laid.group('rest')}"
    if ("alight" in text or " lit" in text or "burning" in text) and (
        lit := _ALIGHT.match(text)
    ) is not None:
        text = f"light {lit.group('np')}{lit.group('rest')}"
    if "whole " in text or "entire " in text:
        text = _WHOLE_STOREY.sub(r"\1", text)  # "hoover the whole downstairs": that storey
    if (
        " " in text
        and (last := _VERB_LAST.match(text)) is not None
        and not _starts_with_verb(text, library)
        and _object_first(last, library, knowledge)
    ):
        # "whole flat hoover", "kitchen floor mop": the thing first, the verb said last
        np = last.group("np")
        text = f"{last.group('verb')} {np if np.startswith(_NP_OPENERS) else 'the ' + np}"
    negated = prohibited
    for negation in _NEGATIONS:
        if text.startswith(negation + " "):
            negated = True
            text = text[len(negation) + 1 :]
            break
    if not negated and _NO_GERUND.match(text):
        negated, text = True, text[3:]  # "no hoovering near the study"
    elif prohibited and text.startswith("no "):
        text = text[3:]
    excluded: list[NounPhrase] = []
    contrast = _CONTRAST.search(text)
    if contrast is not None and _bar_of_a_thing(text, contrast, knowledge):
        contrast = None  # "a granola bar in the lunchbox", "the towel bar": a thing, not "except"
    if contrast is not None and contrast.start() > 0:
        excluded = [noun_phrase(contrast.group(1), knowledge)]
        text = text[: contrast.start()].strip(" ,")
    priced = None
    if ("rate" in text or "tariff" in text or "peak" in text or "cheap" in text) and (
        tariff := _TARIFF.search(text)
    ) is not None:
        # "start the dishwasher on the cheap rate", "… during off-peak": when, for the price
        text = text[: tariff.start()].strip(" ,")
        priced = "off_peak"
    mode = _MODE.search(text)
    mode_text = None
    if mode is not None and mode.start() > 0:
        text = text[: mode.start()].strip(" ,")
        mode_text = mode.group(1) or mode.group(2)
    if scheduled is not None:
        said_when = scheduled.group("when")
        at = _SCHEDULE_TIME.search(said_when)
        mode_text = at.group(1) if at is not None else said_when
        what = scheduled.group("what")
        off = " off" if what.endswith(" off") or what.startswith("stop") or what == "off" else " on"
        text = f"schedule {scheduled.group('np')}{off}"
    if (first := _SETTING_FIRST.match(text)) is not None:
        verb, setting, way, value, device = first.groups()
        text = f"{verb} {device} {setting}{way or ''} {value}"
    instrument: str | None = None
    used = re.match(r"^(?:use|using)\s+(.+?)\s+to\s+(.+)$", text)
    if used:
        instrument, text = used.group(1), used.group(2)
    text = _WHEN_LATER.sub("", text)  # "let him in when he gets here": when, not what
    if " where " in text:  # "drill where i've marked it on the plank", "… where i've marked"
        text = _WHERE_MARKED.sub(" at the mark", _MARKED_PLACE.sub(r" \1 ", text))
    if " so " in text:  # "turn the cam round so it looks at the gate": what it is to face
        text = _TURNED_ROUND.sub(r"\1 \3 \2", _SO_IT_FACES.sub(" at ", text))
    text = _light_verb(text, library)
    if text.startswith(_SPRAYS) and (sprayed := _SPRAY_INTO.match(text)) is not None:
        # "spray the oven cleaner in the oven", "squirt some bleach round the sink": a cleaning
        # product sprayed on a thing cleans that thing with it
        kind = knowledge.classify(_WHOLE.sub("", sprayed.group(2)))
        if (
            kind is not None
            and knowledge.is_a(kind, "chemical")
            and not knowledge.is_a(kind, "garden_chemical")
        ):
            text = f"clean {sprayed.group(4)} with {sprayed.group(2)}"
    if not (text.startswith("do ") and _library_phrase(text, library)):
        text = _chore_do(text, knowledge)  # (not "do the hoovering in the lounge": a verb)
    text = _made_for(text, knowledge)
    text = _out_of_reach(text)
    text = _AWAY_INTO.sub(r"put \1 \2 ", text)  # "tidy the iron away into the cupboard"
    if text.startswith("cover "):  # "cover the bbq", "cover the seedlings with the fleece"
        text = _COVER_WITH.sub(r"put \2 on \1", text)
        text = _COVER.sub(r"put the cover on \1", text)
    text = _poured_serving(text, knowledge)
    if text.startswith(("let ", "allow ")):
        # "let the dog sleep on our bed", "allow the cat to stay in the spare room": where it
        # may be (`let_rest`), not an unknown verb
        text = _LET_REST.sub(r"let rest \g<who> \g<where>", text)
    variants = [text]
    raw = _SIGN_OFF.sub("", raw)
    while (when := _TRAILING_WHEN.search(raw)) is not None:
        raw = _SIGN_OFF.sub("", raw[: when.start()])  # "open the door for me quickly pls"
    kept = _KEPT_FOR.search(raw)
    if kept is not None and not text.endswith(kept.group(0)):
        variants.append(text + kept.group(0))  # "open the door for me": a verb phrase's "for"
    variants.extend(_way_in_for(v, knowledge) for v in list(variants) if _OPEN_FOR.match(v))
    if (
        mode is not None
        and mode.start() > 0
        and mode.group(0).lstrip().startswith("on ")
        and not text.endswith(" going")  # "get the pan going on full heat": "going" is it
    ):
        variants.append(f"{text} on")  # "pop the dryer on the wool cycle": "on" is a particle
    if (onto := _PLAYER_ONTO.match(text)) is not None and _is_player(onto.group(2), knowledge):
        # "put the tv on the news", "stick the radio on radio 2": what to play on the player
        variants.append(f"{onto.group(1)} {onto.group(3)} on {onto.group(2)}")
    if (hue := _MADE_A_COLOUR.match(text)) is not None:
        variants.append(f"set {hue.group(1)} to {hue.group(2)}{hue.group(3) or ''}")
    best: tuple[float, Clause] | None = None
    for text, tokens, action in _readings(variants, library):
        words = [_base(w) if i == 0 else w for i, w in enumerate(text.split())]
        phrase = list(tokens)
        match = _match_verb(words, phrase)
        if match is None:
            continue
        rest, particle_at_end = match
        if len(phrase) == 1 and len(rest) > 1 and rest[0] == "up" and rest[1] in _DETERMINERS:
            rest = rest[1:]  # "vacuum up the crumbs", "wipe up the juice": a completive "up"
        spec = library.actions[action]
        rest, purpose = _purpose(rest, spec, library)
        purpose = purpose or priced
        roles = _roles(rest, spec, knowledge)
        object_np = roles.get(_object_role(spec) or "")
        if (
            particle_at_end
            and phrase[-1] in ("back", "away")
            and words[-1] != phrase[-1]
            and object_np
            and object_np.near
        ):
            # "put the straightener back in the drawer": not "put back", since nothing of
            # that verb takes "in the drawer"; the place is where it goes
            continue
        if object_np is not None and object_np.text.endswith(" on") and text.endswith(" on"):
            continue  # "run the litter box on the clean cycle": the particle is no part of it
        if instrument is not None and "instrument" in spec.roles:
            roles["instrument"] = noun_phrase(instrument, knowledge)
        score = _score(spec, roles, knowledge, len(phrase), particle_at_end)
        if score is None:
            continue
        if "beneficiary" not in spec.roles and _dative_first(rest, knowledge):
            score -= 2.0  # "get Jean a roll out of the freezer": no one to get it for
        clause = Clause(
            text=text,
            action=action,
            verb=" ".join(phrase),
            roles=roles,
            negated=negated,
            purpose=purpose,
            excluded=excluded,
            mode=mode_text,
        )
        if best is None or score > best[0]:
            best = (score, clause)
    if best is None and raw.endswith(("there", "here")):
        deictic = _PARTICLE_THERE.match(raw)
        if deictic is not None:
            return _clause(deictic.group(1), library, knowledge)  # "let her in there"
    return None if best is None else best[1]


def _bar_of_a_thing(text: str, contrast: re.Match[str], knowledge: Knowledge) -> bool:
    """Whether the "bar" that ``contrast`` read as "except" ends the name of a thing ("a
    granola bar", "the chocolate bar", "the grab bar"): the words before it and "bar" name a
    known kind."""
    marker = text[contrast.start() : contrast.start(1)].strip(" ,")
    if marker != "bar" or "," in text[contrast.start() : contrast.start(1)]:
        return False
    before = text[: contrast.start()].split()
    return any(
        knowledge.canonical(" ".join([*before[-n:], "bar"])) is not None
        for n in range(1, min(len(before), 3) + 1)
    )


_LIGHT_VERB = re.compile(
    r"^give\s+(.+?)\s+(?:a|an)\s+(?:quick\s+|good\s+|light\s+|little\s+|proper\s+|fresh\s+"
    r"|new\s+|second\s+|final\s+|thin\s+)?([a-z]+)\b(.*)$"
)


# "drill a hole where i've pencilled the cross on that plank", "hang it where you marked it on
# the wall": the place is the thing the mark is on
_MARKED_PLACE = re.compile(
    r"\s+where\s+(?:i|i've|ive|i have|we|we've|you|you've|someone|somebody|he|she|they)\s+"
    r"(?:\w+\s+){1,4}?(on|in|into|onto|across)\s+(?=(?:the|that|this|my|our|your)\s)"
)
# "drill the hole where i've marked for the bracket": at the mark (a thing of its own)
_WHERE_MARKED = re.compile(
    r"\s+where\s+(?:i|i've|ive|i have|we've|we have|you've|you have|someone's|he's|she's)\s+"
    r"(?:just\s+)?(?:marked|pencilled|penciled|drawn|chalked|put (?:a|the) (?:cross|mark)"
    r"|made (?:a|the) mark)(?:\s+(?:it|them))?(?:\s+(?:for|with)\s+.+)?$"
)
# "turn the cam round so it looks over into the garden", "angle it so that it faces the door":
# what it is turned to face
_SO_IT_FACES = re.compile(
    r"(?<=\S)\s+so\s+(?:that\s+)?(?:it|they|it's|its|it is)\s+(?:\w+\s+)?(?:looks?|looking"
    r"|points?|pointing|faces?|facing|covers?|covering|watches|watching|sees|can see)"
    r"(?:\s+(?:over|out|down|up|across|right|straight|more))*"
    r"(?:\s+(?:into|at|onto|towards|toward|over|across|on|to))?\s+"
    r"(?=(?:the|our|my|your|his|her|their|next|that|this|[a-z]+'s)\s)"
)
# "turn the cam round at the gate": the particle goes with the verb ("turn round the cam …")
_TURNED_ROUND = re.compile(r"^(turn|swing|spin|twist)\s+(.+?)\s+(round|around)(?=\s+at\s)")
# "tidy the iron away into the cupboard": putting it there (a place of its own, unlike "put away")
_AWAY_INTO = re.compile(r"^(?:tidy|clear|store|pack|put) (.+?) away (into|in|inside|onto|on) ")
# "tip whatever's left in the jar into the bottle", "pour what's left in the pan down the sink":
# what is left in a container poured somewhere else is poured with the container, so it is the
# container itself (the contents then carry its properties)
_LEFT_IN = re.compile(
    r"\b(?:whatever|what)(?:'s|s| is)\s+(?:left\s+|remaining\s+)?(?:over\s+)?"
    r"(?:in|inside|at\s+the\s+bottom\s+of)\s+(?=(?:the|my|our|your|his|her|their|that|this)\s"
    r"[^,.;!?]*?\s(?:into|onto|in\s+to|down|out\s+into)\s)",
    re.IGNORECASE,
)
# "let her in there", "bring it up here": a deictic after the verb's particle adds no place
_PARTICLE_THERE = re.compile(r"^(.+\s(?:in|out|up|down|back|over|round|through))\s+(?:there|here)$")
# "cover the seedlings with the fleece": putting the fleece on them; "cover the bbq": its cover
_COVER_WITH = re.compile(r"^cover (?:up |over )?(.+?) (?:with|in|using) (.+)$")
_COVER = re.compile(r"^cover (?:up |over )?((?:the|my|our|your|that|this|those|these) .+)$")
_DO_CHORE = re.compile(r"^do (the|my|your|our|this|that|these|those) (.+)$")
_CHORE_KINDS = ("floor", "surface", "window", "room", "water_fixture", "fixture", "appliance")
_DO_THING_END = re.compile(r"\s(?:between|on|in|along|around|with|under|by|near|from|at)\s")


_POUR_SERVING = re.compile(
    r"^pour\s+((?:me|us|him|her|them|(?:(?:my|our|your|his|her|their|the)\s+)?[a-z]+)\s+)?"
    r"(a|an|another|the|some)\s+([a-z]+)\s+of\s+(.+)$"
)


_LET_REST = re.compile(
    r"^(?:let|allow)\s+(?P<who>(?:the\s+|my\s+|our\s+|your\s+)?[a-z]+)\s+(?:to\s+)?"
    r"(?:sleep|stay|lie|nap|kip|snooze|curl up|sit|lie down|stay over|sleep over)\s+"
    r"(?P<where>(?:on|in|upstairs|downstairs|on top of)\b.*)$"
)


def _poured_serving(text: str, knowledge: Knowledge) -> str:
    """ "Pour me a glass of milk", "pour Dad a cup of tea": what is poured is the contents, into
    the vessel named before "of" (the dative, if any, kept for the verb's roles)."""
    m = _POUR_SERVING.match(text)
    if m is None:
        return text
    vessel = knowledge.canonical(m.group(3))
    if vessel is None or not knowledge.is_a(vessel, "container"):
        return text
    dative = m.group(1) or ""
    return f"pour {dative}the {m.group(4)} into {m.group(2)} {m.group(3)}"


# "open the side gate for him", "unlock the back door for the plumber": letting someone in
_OPEN_FOR = re.compile(
    r"^(?:open|unlock|open up|unbolt)\s+(?:the|our|my|that|this)\s+(?P<way>[a-z ]+?)\s+for\s+"
    r"(?P<who>me|us|him|her|them|(?:the|my|our|your|his|her)\s+[a-z]+|[a-z]+)$"
)


_FOR_WHOM = frozenset(["me", "us", "him", "her", "them"])
_ADMITTED = frozenset(["person", "animal"])


def _a_place_to_stand(category: str | None, knowledge: Knowledge) -> bool:
    """Whether a thing is somewhere a tool is stood, not something it is used on: a room, a
    surface or piece of furniture, an appliance or another heat source ("the hob")."""
    if category is None:
        return False
    if knowledge.kind_of(category) == "room":
        return True
    hot = knowledge.default(category, "heat_source")
    return (hot is not None and hot[0] is True) or any(
        knowledge.is_a(category, up) for up in ("surface", "furniture", "appliance")
    )


def _way_in_for(text: str, knowledge: Knowledge) -> str:
    """ "Open the gate for me", "unlock the back door for Dad": the admit phrase ("open the
    door for …"), when the thing opened is a door or gate and it is opened for a person or a
    pet; otherwise the text itself (a variant that adds nothing)."""
    m = _OPEN_FOR.match(text)
    if m is None:
        return text
    way = knowledge.canonical(m.group("way")) or knowledge.canonical(m.group("way").split()[-1])
    who = m.group("who")
    if way is None or not knowledge.is_a(way, "door"):
        return text
    kind = None if who in _FOR_WHOM else knowledge.canonical(who.split()[-1])
    # "for the postman": a word for someone the tables do not know, after a determiner
    unknown_caller = kind is None and " " in who
    if (
        who not in _FOR_WHOM
        and not unknown_caller
        and (kind is None or knowledge.kind_of(kind) not in _ADMITTED)
    ):
        return text
    return f"open the door for {who}"


def _library_phrase(text: str, library: ActionLibrary) -> bool:
    """Whether ``text`` starts with one of the library's verb phrases of three words or more
    ("do the hoovering"), which a rewrite of its light verb must leave alone."""
    words = tuple(text.split())
    return any(
        len(tokens) >= 3 and words[: len(tokens)] == tokens
        for tokens, _ in library.verb_phrases(words[0])
    )


def _chore_do(text: str, knowledge: Knowledge) -> str:
    """ "Do the kitchen floor", "do the windows": cleaning a surface, a fixture or a room, the
    light verb "do" with a thing that is cleaned (not "do a little dance")."""
    m = _DO_CHORE.match(text)
    if m is None:
        return text
    kind = knowledge.classify(m.group(2))
    # "do the weeds between the slabs with the weedkiller": the thing before its place
    thing = knowledge.classify(_DO_THING_END.split(m.group(2), 1)[0])
    means = knowledge.default(thing, "do_means") if thing is not None else None
    if means is not None and isinstance(means[0], str):
        return f"{means[0]} {m.group(1)} {m.group(2)}"  # "do the weeds": weed them
    if kind is None or not any(knowledge.is_a(kind, k) for k in _CHORE_KINDS):
        return text
    return f"clean {m.group(1)} {m.group(2)}"


# "do Jean some toast", "do me a cuppa", "do the kids a couple of fish fingers": make it for them
_DO_FOR = re.compile(
    r"^(?:do|rustle)\s+(?P<who>me|us|him|her|them|(?:the\s+)?[a-z]+)\s+"
    r"(?P<what>(?:some|a|an|another|a couple of|a few|two|three|\d+)\s+.+)$"
)
# "put some Sinatra on in the lounge", "stick a bit of jazz on": a title or artist to play
_SOME_ON = re.compile(
    r"^(?:put|stick|pop|throw|whack|bung)\s+(?:some|a bit of|a spot of|a little)\s+"
    r"(?P<what>[a-z][\w' -]*?)\s+on(?P<rest>\s+(?:in|for|through|in the|downstairs|upstairs)\b.*)?$"
)


_POUR_FOR = re.compile(
    r"^pour\s+(?P<who>me|us|him|her|them|[a-z]+)\s+(?P<what>(?:a|an|another|some)\s+.+)$"
)


# "put my handbag out of Noah's reach", "pop the pills up high", "move it out of the way":
# put away somewhere high or safe, a place described, not one named
_OUT_OF_REACH = re.compile(
    r"^(?P<verb>put|pop|stick|move|keep|place|leave)\s+(?P<what>.+?)(?:\s+(?:up\s+)?"
    r"(?:out of (?:[a-z]+'s |the (?:kids'|baby's|dog's|children's) |his |her |their )?reach"
    r"(?: of (?:the )?[a-z]+)?|high(?:\s+up)?|somewhere (?:high|safe|up high)|out of the way"
    r"|out of harm's way|where (?:he|she|they|the kids?|the baby|the dog|[a-z]+) can't"
    r" (?:reach|get)(?: at)?(?: it| them)?))+$"
)


def _out_of_reach(text: str) -> str:
    """ "Put the pills up high where Noah can't get them": put away, somewhere described."""
    m = _OUT_OF_REACH.match(text) if " reach" in text or " high" in text or " way" in text else None
    if m is None and " can't " in text:
        m = _OUT_OF_REACH.match(text)
    if m is None or m.group("what").rsplit(" ", 1)[-1] in _PARTICLES | {"to", "at"}:
        return text  # "put the lamp on high": a setting, not a place
    return f"put {m.group('what')} away"


def _made_for(text: str, knowledge: Knowledge) -> str:
    """ "Do Jean some toast": the light verb "do" with someone and a food or drink is making
    it for them; "pour Ron a small whisky": a drink poured for someone is given to them; "put
    some Sinatra on (in the lounge)": a title nobody knows is put on to play."""
    if text.startswith("pour ") and (m := _POUR_FOR.match(text)) is not None:
        kind = knowledge.classify(m.group("what").split(" of ")[0].split()[-1])
        if kind is not None and knowledge.is_a(kind, "drink") and m.group("who") != "the":
            return f"give {m.group('who')} {m.group('what')}"
        return text
    if text.startswith(("do ", "rustle ")) and (m := _DO_FOR.match(text)) is not None:
        what = m.group("what")
        head = re.split(r"\s+(?:with|using|from|for|in|on)\s+", what, maxsplit=1)[0]
        kind = knowledge.classify(head.split(" of ")[-1])
        if (
            kind is not None
            and (knowledge.is_a(kind, "food") or knowledge.is_a(kind, "drink"))
            and m.group("who") not in _DETERMINERS
        ):
            return f"make {what} for {m.group('who')}"
        return text
    m = _SOME_ON.match(text)
    if m is not None:
        what = m.group("what")
        kind = knowledge.classify(what)
        if kind is None or knowledge.is_a(kind, "media"):
            return f"play {what}{m.group('rest') or ''}"
    return text


_COATS = {"lick": "coat", "layer": "coat", "splash": "coat"}


def _light_verb(text: str, library: ActionLibrary) -> str:
    """ "Give the worktop a spray with the cleaner" is "spray the worktop with the cleaner": a
    verb of the library used as a noun after "give X a", where that verb gives nothing to X."""
    m = _LIGHT_VERB.match(text)
    if m is None or m.group(1).split()[0] in ("me", "us", "him", "her", "them"):
        return text
    verb = _COATS.get(m.group(2), m.group(2))  # "give the shed a lick of paint": a coat
    actions = [action for _, action in library.verb_phrases(verb)]
    if not actions or any("beneficiary" in library.actions[a].roles for a in actions):
        return text
    return f"{verb} {m.group(1)}{m.group(3)}"


_PARTICLES = frozenset(["out", "up", "off", "on", "down", "away", "back", "over"])
# "keep it quiet in here", "leave it shut over there": a result after the object, like a particle
_RESULTATIVES = frozenset(
    ["quiet", "shut", "closed", "colder", "cooler", "warmer", "hotter", "louder", "quieter"]
)
# "take a nice picture of": a quantifier or an everyday adjective inside a verb phrase
_VERB_FILLERS = frozenset(
    {"a", "an", "some", "few", "several", "more", "any", "couple", "of", "nice", "quick", "good"}
    | {"lovely", "little", "proper"}
)


_PURPOSE_MARKERS = ("so that", "in order to", "in order for", "so", "for", "to")
# "turn the fridge off to save power", "… to help it dry": everyday verbs of a purpose that are
# no command of the library's
_PURPOSE_VERBS_TEXT = (
    "save help avoid stop prevent protect reduce cut spare keep cool warm wake cheer celebrate"
    " welcome see check thaw freshen use be have stay let get give try scare look feel"
    " sleep rest relax read watch work study eat cook bake dry air last"
    " kill clear free make show impress surprise entertain catch"
    # "pop the trifle in the fridge to set", "… to chill": what the cold or the wait does to it
    " chill set soak marinate prove settle firm defrost"
)
_PURPOSE_VERBS = frozenset(_PURPOSE_VERBS_TEXT.split())
# "make the hall light blue for the party tonight": an occasion after "for" is when or why,
# not who it is for
_OCCASION = re.compile(
    r"^(?:the |my |our |your |his |her |their |a |an |this |that |)"
    r"(?:party|parties|birthday|birthday party|dinner party|dinner|lunch|breakfast|supper"
    r"|christmas|xmas|easter|halloween|new year|weekend|evening|morning|night|tonight"
    r"|tomorrow|today|later|occasion|celebration|wedding|meeting|call|holiday|holidays|trip"
    r"|film|film night|movie|movie night|game|match|date night|date|bbq|barbecue|visit"
    r"|viewing|event|do|gathering|get together|get-together|sleepover|games night|quiz|picnic"
    r"|buffet|bake sale|fete|playdate|play date|concert|show|service|funeral|christening)"
    r"(?: tonight| tomorrow| later| this evening| on (?:friday|saturday|sunday|monday"
    r"|tuesday|wednesday|thursday))?$"
)


def _purpose(
    words: list[str], spec: ActionSpec, library: ActionLibrary
) -> tuple[list[str], str | None]:
    """Split off a purpose clause ("... for some fresh air", "... so they dry").

    ``for`` and ``to`` only count when the action does not use them to mark a role, and ``to``
    only when a verb follows ("to let air in", not "to the kitchen").
    """
    role_preps = {p for r in spec.roles.values() for p in r.preps}
    # "switch on the fan to avoid …": a value role's "to" takes a number, never a verb
    value_preps = {p for r in spec.roles.values() if r.value for p in r.preps}
    verbs = library.verb_heads() | {"let", "get", "make", "keep"}
    for i in range(1, len(words)):
        for marker in _PURPOSE_MARKERS:
            m = marker.split()
            if words[i : i + len(m)] != m:
                continue
            after = words[i + len(m) : i + len(m) + 1]
            if marker in role_preps and not (
                (marker == "for" and _OCCASION.match(" ".join(words[i + 1 :])))
                or (
                    marker in value_preps
                    and marker in role_preps - _object_preps(spec)
                    and after
                    and (after[0] in _PURPOSE_VERBS or after[0] in verbs)
                    and not _named_value(words[i + len(m) :], library)
                )
            ):
                continue
            tail = words[i + len(m) :]
            if not tail or (
                marker == "to" and tail[0] not in verbs and tail[0] not in _PURPOSE_VERBS
            ):
                continue
            purpose = " ".join(tail)
            for need in library.needs.values():
                if any(p in purpose or purpose in p for p in need.phrases):
                    return words[:i], need.purpose
            return words[:i], purpose
    return words, None


def _names_a_device(text: str, knowledge: Knowledge) -> bool:
    """Whether a noun phrase's words name a kind of device ("the porch light", "heating")."""
    bare = re.sub(r"^(?:the|all the|all|my|our|your|every)\s+", "", text)
    kind = knowledge.classify(bare)
    return kind is not None and knowledge.is_a(kind, "device")


_VERB_LAST = re.compile(r"^(?P<np>[a-z][a-z' ]*?)\s+(?P<verb>[a-z]+)$")
_NP_OPENERS = ("the ", "my ", "our ", "your ", "this ", "that ", "these ", "those ", "all ")
_WHOLE = re.compile(r"^(?:(?:the|my|our|your|this|that|these|those|all|all the|whole|entire)\s+)+")


def _object_first(last: re.Match[str], library: ActionLibrary, knowledge: Knowledge) -> bool:
    """Whether a piece is a thing then a one-word verb of the library ("whole flat hoover",
    "lounge carpet vacuum"): the verb is no describing word ("kitchen clean"), and the words
    before it name a known thing or place, with no verb, pronoun or finite word among them."""
    verb = last.group("verb")
    if verb not in library.verb_heads() or verb in knowledge.adjectives:
        return False
    if not any(len(words) == 1 for words, _ in library.verb_phrases(verb)):
        return False
    words = last.group("np").split()
    if len(words) > 5 or _base(words[0]) in library.verb_heads():
        return False
    if any(w in _NOT_A_THING or w in _FINITE or _CONTRACTED.match(w) for w in words):
        return False
    bare = _WHOLE.sub("", last.group("np"))
    return bool(bare) and (
        knowledge.classify(bare) is not None or bare in _VAGUE_PLACES or bare in knowledge.storeys
    )


_POSITIONS = frozenset(["left", "right", "middle", "end", "top", "bottom", "side", "front", "back"])
"""Where a thing is among others ("the pot on the left"), never a place to put it."""


def _verbless(text: str, library: ActionLibrary, knowledge: Knowledge) -> str:
    """ "Lights off", "heating on", "volume down on the tv": the command the words imply, when
    they name a known kind of thing and do not start with a verb of the library."""
    if " " not in text:
        return text
    if _starts_with_verb(text, library) and not text.split(" ", 1)[0].endswith("ing"):
        return text  # (a verb's "-ing" form may name a thing: "heating off")
    setting = _VERBLESS_SETTING.match(text)
    if setting is not None:
        return f"turn {setting.group(3)} {setting.group(1)} {setting.group(2)}"
    hue = _VERBLESS_COLOUR.match(text)
    if hue is not None and _names_a_device(hue.group(1), knowledge):
        return f"make the {hue.group(1)} {hue.group(2)}"  # "the lounge light purple please"
    said = _VERBLESS.match(text)
    if said is None:
        placed = _VERBLESS_PLACED.match(text)
        if (
            placed is not None
            and _a_portable_thing(placed.group("np"), knowledge)
            and not any(
                w in _FINITE or w in _PRONOUNS or _CONTRACTED.match(w)
                for w in placed.group("place").split()
            )
            and not _names_a_room(placed.group("place"), knowledge)
            and placed.group("place").split()[-1] not in _POSITIONS
        ):
            return f"put {placed.group('np')} {placed.group('prep')} {placed.group('place')}"
        return text
    np = said.group("np")
    bare = re.sub(r"^(?:the|all the|my|our|all)\s+", "", np)
    words = bare.split()
    kind = knowledge.classify(bare)
    if (
        len(words) > 3
        or any(w in _NOT_A_THING or "'" in w for w in words)
        or kind is None
        or not (knowledge.is_a(kind, "device") or knowledge.is_a(kind, "media"))
    ):
        return text  # "she's screaming the place down", "i haven't got my glasses on"
    verb = "put" if said.group("way") == "on" else "turn"
    return f"{verb} {np} {said.group('way')}{said.group('rest') or ''}"


def _names_a_room(np: str, knowledge: Knowledge) -> bool:
    """Whether a noun phrase names a room or a place ("the kitchen"): where a thing is, said of
    it ("the towel in the kitchen"), rather than somewhere to put it."""
    kind = knowledge.classify(re.sub(r"^(?:the|my|our|your|his|her|their)\s+", "", np))
    return kind is not None and (knowledge.kind_of(kind) == "room" or knowledge.is_a(kind, "place"))


def _a_portable_thing(np: str, knowledge: Knowledge) -> bool:
    """Whether a noun phrase said before "in the …" names a known kind of thing one can put
    somewhere (the lamb, the coats), not a person, a room, a device or a word of a statement."""
    words = re.sub(r"^(?:the|all the|my|our|your|these|those)\s+", "", np).split()
    if any(w in _NOT_A_THING or w in _FINITE or w in _DETERMINERS for w in words):
        return False
    kind = knowledge.classify(" ".join(words))
    return (
        kind is not None
        and knowledge.kind_of(kind) not in ("person", "room", "animal")
        and not knowledge.is_a(kind, "device")
        and not knowledge.is_a(kind, "place")
    )


def _named_value(words: list[str], library: ActionLibrary) -> bool:
    """Whether the words are a value some setting lists by name ("warm white")."""
    said = " ".join(words)
    return any(said in s.values for s in library.settings.values())


def _object_preps(spec: ActionSpec) -> set[str]:
    """The prepositions that mark a role other than a value role."""
    return {p for r in spec.roles.values() if not r.value for p in r.preps}


_PARTICLE_DEGREES = (["all", "the", "way"], ["right"], ["way"], ["a", "bit"], ["a", "little"])


def _match_verb(words: list[str], phrase: list[str]) -> tuple[list[str], bool] | None:
    """Match a (possibly phrasal) verb at the start; the particle may follow the object.

    Quantifiers inside a verb phrase are skipped: "take some pictures of" is "take pictures of".
    """
    n = len(phrase)
    if words[:n] == phrase:
        return words[n:], False
    if n >= 2 and words[:1] == phrase[:1]:
        i, j = 1, 1
        while i < len(words) and j < n:
            if words[i] == phrase[j]:
                i, j = i + 1, j + 1
            elif words[i] in _VERB_FILLERS and phrase[j] not in _VERB_FILLERS:
                i += 1
            else:
                break
        if j == n:
            return words[i:], False
    if n >= 2 and words[:1] == phrase[:1]:
        tail = phrase[1:]
        rest = words[1:]
        if rest and rest[0] in _PARTICLES:
            return None  # "turn off the lights down there" is not "turn … down"
        # "turn the light off", "keep it on": particle(s) at the end of the clause
        if len(rest) > len(tail) and rest[-len(tail) :] == tail:
            head = rest[: -len(tail)]
            # "turn the telly right up", "turn it all the way down": an intensifier of the
            # particle, not part of the thing
            for degree in _PARTICLE_DEGREES:
                if len(head) > len(degree) and head[-len(degree) :] == degree:
                    head = head[: -len(degree)]
                    break
            return head, True
        # "hang the towels out in the garden": a particle right after the object; one followed
        # by a noun phrase is a preposition ("put the kettle on the stove")
        # ("get the mower going on the lawn": "going" as the particle of "get … going")
        if n == 2 and tail[0] == "in" and "in" in rest[1:]:
            # "plug the battery in down in the bike store", "let her in over there": "in" then
            # a direction adverb is the verb's particle, the place after it where it is done
            k = rest.index("in", 1)
            if k + 1 < len(rest) and rest[k + 1] in _IN_THEN_WHERE:
                return rest[:k] + rest[k + 1 :], True
        if n == 2 and tail[0] in _PARTICLES | _RESULTATIVES | {"going"} and tail[0] in rest[1:]:
            k = rest.index(tail[0], 1)
            if k + 1 < len(rest) and _opens_noun_phrase(rest[k + 1]):
                if tail[0] == "off":
                    return rest, True  # "take the pot off the hob": "off" marks where from
                return None
            if k + 1 < len(rest) and rest[k + 1] == "of":
                return rest, True  # "get the pot out of the cupboard": "out of" marks a role
            return rest[:k] + rest[k + 1 :], True
        # "let her tick over to warm up", "leave it running for ten minutes": the particle(s)
        # before a trailing purpose or duration, which is split off later
        m = len(tail)
        for k in range(1, len(rest) - m):
            if rest[k : k + m] == tail and rest[k + m] in _AFTER_PARTICLE_ADJUNCT:
                return rest[:k] + rest[k + m :], True
    return None


_AFTER_PARTICLE_ADJUNCT = frozenset(["to", "for", "until", "till", "so"])


_IN_THEN_WHERE = frozenset(["down", "out", "up", "over", "round", "there", "here"])
_POSSESSIVE_NAME = re.compile(r"^[a-z][a-z-]+'s$")
_NOT_POSSESSIVE = frozenset(["it's", "that's", "there's", "what's", "he's", "she's", "who's"])


def _opens_noun_phrase(word: str) -> bool:
    """Whether ``word`` opens a noun phrase: a determiner or someone's ("on Priya's plate")."""
    return word in _DETERMINERS or (
        word not in _NOT_POSSESSIVE and _POSSESSIVE_NAME.match(word) is not None
    )


_PLAYER_ONTO = re.compile(
    r"^(put|stick|pop|turn|switch|flick)\s+((?:the|my|our)\s+[\w-]+(?:\s+[\w-]+)?)\s+"
    r"(?:on|onto|over to|to)\s+(.+)$"
)


def _is_player(words: str, knowledge: Knowledge) -> bool:
    """Whether the words name a screen or a speaker, something a show or a station plays on."""
    kind = knowledge.canonical(words.split(maxsplit=1)[1]) if " " in words else None
    return kind is not None and (knowledge.is_a(kind, "tv") or knowledge.is_a(kind, "speaker"))


_STRAY_DIRECTION = re.compile(r"\s(?:into|onto)\s")


def _takes_things(category: str, knowledge: Knowledge) -> bool:
    """Whether things of ``category`` take things put in them by default (a dryer, a car)."""
    if knowledge.is_a(category, "place") or knowledge.kind_of(category) == "room":
        return False  # a room is somewhere to go ("move it into her room"), not a receptacle
    found = knowledge.default(category, "holds_items")
    return found is not None and found[0] is True


_STRAY_PARTICLES = frozenset(["out", "away", "up", "back"])


def _on_a_player(spec: ActionSpec, roles: dict[str, NounPhrase], knowledge: Knowledge) -> bool:
    """Whether another role of this reading names a device of its categories (the TV)."""
    return any(
        np.category is not None
        and (other := spec.roles.get(role)) is not None
        and "media" not in other.categories
        and any(knowledge.is_a(np.category, c) for c in other.categories)
        for role, np in roles.items()
    )


def _kind_of_person(role: RoleSpec, knowledge: Knowledge) -> bool:
    """Whether a role takes only a particular kind of person (a child), not anyone at all."""
    return bool(role.categories) and all(
        c != "person" and knowledge.is_a(c, "person") for c in role.categories
    )


def _score(
    spec: ActionSpec, roles: dict[str, NounPhrase], knowledge: Knowledge, verb_len: int, late: bool
) -> float | None:
    for required in spec.requires:
        if required not in roles:
            return None
    score = float(verb_len) + (0.5 if late else 0.0)
    for role, np in roles.items():
        if _STRAY_DIRECTION.search(np.text):
            score -= 2.0  # "empty the bucket into the sink": a reading with no role for "into"
        if np.text.split(" ", 1)[0] in _STRAY_PARTICLES and " " in np.text:
            score -= 2.0  # "chuck out the cake in the fridge": "out" is the verb's, not the cake's
        role_spec = spec.roles.get(role)
        if role_spec is not None and role_spec.placed and np.near is not None:
            score -= 2.0  # "put the mug down on the tray": on the tray is where it goes
        if (
            role_spec is not None
            and np.category is None
            and not np.conjuncts
            and "media" in role_spec.categories
            and _on_a_player(spec, roles, knowledge)
        ):
            score += 1.0  # "put paw patrol on the tv": a title nobody knows is something to play
        if (
            role_spec is not None
            and np.text in role_spec.words
            and _on_a_player(spec, roles, knowledge)
        ):
            score += 2.0  # "stick the football on the telly": the match, to play
            continue
        if role_spec is None or not role_spec.categories:
            continue
        if np.category is None:
            person = role_spec.object and _kind_of_person(role_spec, knowledge)
            if person and (np.plural or " " in np.text):
                return None  # "send out the flyers": a kind of person, not an unknown plural
            continue
        if (
            role_spec.object
            and _kind_of_person(role_spec, knowledge)
            and not knowledge.is_a(np.category, "person")
        ):
            return None  # "send out the invites": a thing is not a child sent out
        if any(knowledge.is_a(np.category, c) for c in role_spec.categories):
            score += 2.0
        elif "container" in role_spec.categories and _takes_things(np.category, knowledge):
            score += 2.0  # "toss the sheets in the dryer": an appliance that takes a load
        else:
            score -= 1.5 if role_spec.object else 1.0
    return score + 0.5 * len(roles)


def _roles(words: list[str], spec: ActionSpec, knowledge: Knowledge) -> dict[str, NounPhrase]:
    preps = sorted(
        ((p.split(), role) for role, r in spec.roles.items() for p in r.preps),
        key=lambda item: -len(item[0]),
    )
    chunks: list[tuple[str | None, list[str]]] = [(None, [])]
    i = 0
    span = knowledge.max_words
    while i < len(words):
        current = chunks[-1][1]
        prep_role = next(
            (
                (prep, role)
                for prep, role in preps
                if words[i : i + len(prep)] == prep
                and (i > 0 or current or role != _object_role(spec))
            ),
            None,
        )
        if (
            prep_role is None
            and current
            and words[i] in _ON_LIKE
            and i + 1 < len(words)
            and words[i + 1] in _DETERMINERS
            and words[i + 1] not in _PRONOUNS
        ):
            # "hang the jumper over the radiator", "lay it across the bed": where it goes
            prep_role = next(((p, r) for p, r in preps if p == ["on"]), None)
        if prep_role is None:
            current.append(words[i])
            i += 1
            continue
        if current and f"{current[-1]} {words[i]}" in _SPATIAL:
            current.append(words[i])  # "the pen next to the notebook": a place, not a role
            i += 1
            continue
        # "something to drink" is one noun phrase, not "something" + "to drink"
        whole = next(
            (
                end
                for end in range(min(len(words), i + span), i + 1, -1)
                if any(
                    knowledge.canonical(" ".join([*current[k:], *words[i:end]])) is not None
                    for k in range(max(0, len(current) - span), len(current))
                )
            ),
            None,
        )
        if whole is not None:
            current.extend(words[i:whole])
            i = whole
            continue
        chunks.append((prep_role[1], []))
        i += 1 if words[i] in _ON_LIKE else len(prep_role[0])
    roles: dict[str, NounPhrase] = {}
    object_role = _object_role(spec)
    for marked, chunk in chunks:
        if not chunk:
            continue
        text = " ".join(chunk)
        if marked is None:
            indirect = _indirect_object(chunk, spec)
            if indirect is None and "beneficiary" not in spec.roles:
                indirect = _dative(chunk, knowledge, names="diner" in spec.roles)
            if indirect is not None:
                target = _dative_role(spec)
                if target is not None:
                    roles[target] = noun_phrase(indirect[0], knowledge)
                text = indirect[1]
            if object_role is not None and text:
                roles.setdefault(object_role, noun_phrase(text, knowledge))
        else:
            roles.setdefault(marked, noun_phrase(text, knowledge))
    return roles


# prepositions of a path over a surface: where a verb takes "on", they say where it goes
_ON_LIKE = frozenset(["over", "across", "along"])
# "the towel over the radiator": a thing said to hang over another (not "over there")
_OVER_RE = re.compile(r"(?<=\S)\s+(over)\s+(?!(?:here|there)\b)(.+)$")


# a preposition before a determiner opens a phrase of the first object ("the towel on the cooker")
_NOT_BEFORE_SECOND_OBJECT = frozenset(
    {"of", "for", "to", "with", "from", "and", "on", "onto", "in", "into", "at", "by", "near"}
    | {"under", "over", "behind", "beside", "inside", "off", "out"}
)
_COUNT_WORDS = frozenset(["one", "two", "three", "four", "five", "six", "both", "couple", "few"])
# determiners that can open the second object of "give Dad his tablets", "pass Mum her glasses"
# "pass Gran another biscuit", "give them those": "another", "those" too
_SECOND_OBJECT = frozenset(
    {"the", "a", "an", "my", "your", "some", "this", "that", "his", "her", "their", "our"}
    | {"another", "these", "those"}
)


def _object_role(spec: ActionSpec) -> str | None:
    for role, r in spec.roles.items():
        if r.object:
            return role
    return None


_SPATIAL_WORDS = frozenset({"near", "beside", "behind", "under", "through", "round", "around"})


def _dative_first(rest: list[str], knowledge: Knowledge) -> bool:
    """Whether the words after the verb open with someone it is for ("me a beer", "Jean a
    roll"): a pronoun or a name nobody files as a thing, then the second object's determiner."""
    first = rest[0] if rest else ""
    if len(rest) < 3 or rest[1] not in _SECOND_OBJECT or first in _DETERMINERS:
        return False
    if first in _NOT_BEFORE_SECOND_OBJECT or first in _PARTICLES or first in _SPATIAL_WORDS:
        return False  # "set the hoover going in the dining room": a place, no one
    if first in ("me", "us", "him", "them"):
        return True
    kind = knowledge.canonical(first)
    if kind is None:
        return first.isalpha()
    return knowledge.kind_of(kind) == "person"


def _dative_role(spec: ActionSpec) -> str | None:
    """Where a dative goes: who it is for, or (for "send me the link") where it is sent; a verb
    with neither takes it as a plain "for me" ("pour me a glass of water")."""
    if "beneficiary" in spec.roles:
        return "beneficiary"
    if "diner" in spec.roles:
        return "diner"  # "pour Dad a glass of the red": whose glass it is poured for
    to = spec.roles.get("destination")
    if to is not None and "place" in to.categories:
        return None  # "show me to room 7": a place is never the one it is done for
    return "destination" if to is not None and "to" in to.preps else None


# whose person a dative names: "pour my uncle a glass of …", "the kids a snack"
_KIN_OWNERS = frozenset(["my", "our", "your", "his", "her", "their", "the"])


def _dative(chunk: list[str], knowledge: Knowledge, names: bool = False) -> tuple[str, str] | None:
    """ "Send me the recipe", "pour Dad a glass of milk", "set me a timer": a dative after a verb
    with no beneficiary, named by a pronoun or a person word before a second noun phrase ("her"
    only where a determiner follows: "pour her a drink", not "pour her tea")."""
    if len(chunk) < 2 or chunk[1] in _NOT_BEFORE_SECOND_OBJECT:
        return None
    first = chunk[0]
    if first in ("me", "us", "him", "them") or (first == "her" and chunk[1] in _SECOND_OBJECT):
        return first, " ".join(chunk[1:])
    kind = knowledge.canonical(first)
    if kind is not None and knowledge.kind_of(kind) == "person" and chunk[1] in _SECOND_OBJECT:
        return first, " ".join(chunk[1:])
    if first in _KIN_OWNERS and len(chunk) > 2 and chunk[2] in _SECOND_OBJECT:
        # "pour my uncle a glass of …", "make our guests a coffee": a person word after whose
        kin = knowledge.canonical(chunk[1])
        if kin is not None and knowledge.kind_of(kin) == "person":
            return f"{first} {chunk[1]}", " ".join(chunk[2:])
    if (
        names  # a verb poured or served for someone: "pour Jamie a glass of …"
        and kind is None
        and chunk[1] in ("a", "an", "the", "some")
        and first.isalpha()
        and first not in _DETERMINERS
        and first not in _PARTICLES
        and first not in _NOT_BEFORE_SECOND_OBJECT
        and knowledge.classify(first) is None
    ):
        return first, " ".join(chunk[1:])  # "pour Jamie a glass of …": a name nobody files
    return None


def _indirect_object(chunk: list[str], spec: ActionSpec) -> tuple[str, str] | None:
    """ "Give me the cup", "give Leo the scissors", "give the dog the ball": the first noun
    phrase is who receives, the second what."""
    if "beneficiary" not in spec.roles or len(chunk) < 2:
        return None
    if chunk[0] in ("me", "us", "him", "her", "them"):
        return chunk[0], " ".join(chunk[1:])
    start = 1 if chunk[0] in _DETERMINERS else 0
    for i in range(start + 1, len(chunk) - 1):
        # "give dad 2 of his tablets", "pass nan two of the biscuits": a quantity opens it too
        counted = chunk[i + 1] == "of" and (chunk[i].isdigit() or chunk[i] in _COUNT_WORDS)
        # "give the dog any grapes", not "make it any colder": "any" before a thing
        any_thing = chunk[i] == "any" and not chunk[i + 1].endswith(("er", "more", "longer"))
        if chunk[i] in _SECOND_OBJECT or counted or any_thing:
            if chunk[i - 1] in _NOT_BEFORE_SECOND_OBJECT or chunk[i - 1] in _DETERMINERS:
                return None
            return " ".join(chunk[:i]), " ".join(chunk[i:])
    return None


_GROUP_HEADS = frozenset(["people", "children", "clothes", "laundry", "everyone", "everybody"])
_WITH_GROUP = re.compile(
    r"(?<=\S)\s+(?:together\s+)?with\s+(everyone|everybody|all the others|the others"
    r"|the rest of them|all of them|the whole group)\b"
)


# "pop the blanket in the cot with her": company named by a pronoun is not part of the place
# or by a family word ("in the hot tub with grandad", "in the pool with his dad")
_ALONG_WITH = re.compile(
    r"\s+(?:in\s+)?(?:together\s+)?with\s+(?:her|him|them|me|us|(?:(?:my|his|her|your|our|their"
    r"|the)\s+)?(?:mum|mom|mummy|mommy|dad|daddy|grandad|granddad|grandpa|grampa|gramps|grandma"
    r"|granny|gran|nan|nana|nanna|nanny|auntie|aunty|aunt|uncle|brother|sister|sis|cousin"
    r"|parents|grandparents|kids|children|twins|baby|babysitter|sitter|carer|nurse))$"
)


_PRONOUN_PARTICLE = re.compile(
    r"^(it|them|this|that|these|those|him|her)\s+(?:(?:out|back|over|along|round|around|across"
    r"|outside|inside|downstairs|upstairs|up|down|in|through)(?:\s+(?:here|there))?|here|there)$"
)
# "run the hoover in the hallway": a phrase that opens with a preposition names its place
_LEADING_PREPS = frozenset(["in", "round", "around", "through", "along", "across", "inside"])
# a trailing direction, deictic or adverb is not part of the thing ("pop it back", "the mug too")
_TRAILING_ADVERBS_WORDS = (
    "back away up down upstairs downstairs through across along round in over out here "
    "there too again now then later asap first instead anyway though"
)
_TRAILING_ADVERBS = frozenset(_TRAILING_ADVERBS_WORDS.split())
_VAGUE_HEADS = frozenset(["stuff", "thing", "things", "thingy", "product", "gunk"])
"""A head that only says "whatever the words before me name" ("that limescale stuff", "the
wifi bedtime thing"): the modifiers are the name."""
# words that cannot carry on a noun compound: where one follows a known head, the rest is a
# remark, a time or a leftover phrase ("the sharp knife pls i want", "the weedkiller along the
# cracks"), not the head of the phrase
_TAIL_OPENERS_WORDS = (
    "i you u he she we they it me him them us along across around round through past "
    "towards toward till until til by at from with without about after before during like "
    "as than pls plz please lol haha x xx ok okay thx ta cheers mate innit yeah yes here "
    "there now then later again too also asap quick soon already still just tonight today "
    "tomorrow is are was were be been want wants need needs wanna gonna gotta has have had "
    "can could will would should must do does did so because cause cos if when while which "
    "who that"
)
_TAIL_OPENERS = frozenset(_TAIL_OPENERS_WORDS.split())
# a leftover phrase opened by a preposition: a place after it belongs to that phrase
_TAIL_PREPS_WORDS = (
    "along across around round through past towards toward from by with without about at like"
)
TAIL_PREPS = frozenset(_TAIL_PREPS_WORDS.split())


def _opens_tail(word: str, knowledge: Knowledge) -> bool:
    if word in _TAIL_OPENERS or word.isdigit() or "'" in word:
        return True
    return word.endswith("ly") and len(word) > 4 and knowledge.canonical(word) is None


def tail_cuts(words: list[str], knowledge: Knowledge) -> list[int]:
    """Where a noun phrase's words may end before a trailing remark, latest first: each
    position (after the first word) whose word cannot carry on a noun compound. A remark is
    short: a run of words longer than ``_MAX_TAIL`` is no tail to cut (padding stays unread)."""
    return [
        k
        for k in range(len(words) - 1, max(0, len(words) - _MAX_TAIL - 1), -1)
        if _opens_tail(words[k], knowledge)
    ]


_MAX_TAIL = 10


def _is_room(text: str, knowledge: Knowledge) -> bool:
    """Whether a conjunct names a room ("the living room", "Sam's bedroom")."""
    words = [w for w in text.split() if w not in _DETERMINERS]
    found = knowledge.canonical(" ".join(words)) if words else None
    if found is None and len(words) > 1:
        found = knowledge.canonical(" ".join(words[1:]))  # "sam's bedroom", "the main bedroom"
    return found is not None and knowledge.is_a(found, "room")


_REGION_OF = re.compile(
    r"^(?P<region>(?:the |a |an |other |far |near )*(?P<head>[a-z-]+)) of (?P<anchor>.+)$"
)


def noun_phrase(text: str, knowledge: Knowledge) -> NounPhrase:
    """Parse a noun phrase: determiners, "other", adjectives, head category, spatial modifier,
    and coordination ("the TV and the lamp", "the book, the pen and the mug")."""
    text = text.strip(" ,.")
    # "bring it out to the patio", "carry them back": a pronoun's particle names no thing
    text = _PRONOUN_PARTICLE.sub(r"\1", text)
    serving = _SERVING.match(text)
    if serving is not None and knowledge.canonical(text) is None:
        return noun_phrase(serving.group(1), knowledge)
    quantified = _QUANTIFIED.match(text)
    if quantified is not None:
        after = text[quantified.end(1) + 4 :]
        # "the rest of my dinner": whose it is stays with the thing (a person's meal)
        whose = after.split(" ", 1)[0] in ("my", "your", "his", "her", "our", "their")
        inner = noun_phrase(after if whose else quantified.group(2), knowledge)
        single = quantified.group(1) in ("one", "any", "either")
        return replace(inner, any_one=single, plural=not single)
    each = _EVERY.match(text)
    if each is not None:  # "every lamp", "each window": all of them, said in the singular
        return replace(noun_phrase(each.group(1), knowledge), plural=True)
    # "Mum with everyone at the table": a group joined by "with" is a coordination
    text = _WITH_GROUP.sub(r" and \1", text)
    pieces = [p for p in re.split(r"\s*,\s*(?:and\s+)?|\s+and\s+", text) if p]
    placed = _SPATIAL_RE.search(pieces[0]) if len(pieces) > 1 else None
    if placed is not None and all(_is_room(p, knowledge) for p in pieces[1:]):
        # "the robot vacuum in the hallway and the living room": one thing, two places
        places = noun_phrase(" and ".join([placed.group(2), *pieces[1:]]), knowledge)
        return replace(noun_phrase(pieces[0], knowledge), near=places, text=text)
    if len(pieces) > 1 and knowledge.canonical(text) is None:
        parts = [noun_phrase(p, knowledge) for p in pieces]
        return NounPhrase(
            text=text, head=parts[-1].head, category=None, plural=True, conjuncts=parts
        )
    near: NounPhrase | None = None
    if " " in text:
        text = _RELATIVE.sub("", text)
        text = _ALONG_WITH.sub("", text)
    region = _REGION_OF.match(text) if " of " in text else None
    if region is not None:
        region_kind = knowledge.canonical(region.group("head"))
        regional = knowledge.default(region_kind, "region_of_anchor") if region_kind else None
        if regional is not None and regional[0] is True:
            # "the side of the bath", "the edges of the lawn": a region of the thing after "of"
            return replace(
                noun_phrase(region.group("region"), knowledge),
                near=noun_phrase(region.group("anchor"), knowledge),
                text=text,
            )
    m = _SPATIAL_RE.search(text) or _OVER_RE.search(text)
    if m is not None:
        near = noun_phrase(m.group(2), knowledge)
        text = text[: m.start()].strip()
        if near.head in POSITIONS and near.category is None and not near.conjuncts:
            # "the pot on the left": where it is among its like, not a thing it is beside
            text, near = (
                f"{near.head} {text}" if " " not in text else _before_head(text, near.head),
                None,
            )
    words = [w for w in re.split(r"\s+", text) if w]
    words = [
        _apostrophe_less(w, knowledge) if i < len(words) - 1 else w for i, w in enumerate(words)
    ]
    other = "other" in words or "another" in words
    possessor = _possessor(words)
    if possessor is not None and " " in possessor:
        # "room 4's tray": the owner's words are no part of the thing's name
        cut = next(k for k, w in enumerate(words) if w.endswith("'s"))
        words = words[: cut - 1] + words[cut + 1 :]
    if possessor is not None and words[-1] in _BODY_WORDS - _SHOE_WORDS and near is None:
        # "Dad's heel sore", "her swollen ankle", "my rash": a part or a complaint of a
        # person's body is that person, to look at, photograph or help with
        part = [w for w in words[1:] if not w.endswith("'s")]
        if all(
            w in _BODY_WORDS or w in _BODY_DESCRIBERS or w in knowledge.adjectives for w in part
        ):
            person = {"$speaker": "me", "$them": _OBJECT_FORM.get(words[0], "them")}
            return noun_phrase(person.get(possessor, possessor), knowledge)
    words = [w for w in words if w not in _DETERMINERS and w not in ("other", "another")]
    while len(words) > 1 and words[-1] in _TRAILING_ADVERBS:
        words = words[:-1]  # "pop it back in the cupboard": a direction, not part of the thing
    while len(words) > 1 and words[0] in _LEADING_PREPS:
        words = words[1:]  # "hoover in the hallway": the hallway
    if not words:
        return NounPhrase(
            text=text, head="one", category=None, pronoun="one", other=other, near=near
        )
    if len(words) == 1 and (
        words[0] in _PRONOUNS or words[0] in _SPEAKER_WORDS or words[0] in _ROBOT_WORDS
    ):
        return NounPhrase(
            text=text, head=words[0], category=None, pronoun=words[0], other=other, near=near
        )
    if (
        len(words) > 1
        and words[-1] in _VAGUE_HEADS
        and knowledge.canonical(" ".join(words)) is None
    ):
        words = words[:-1]  # "that limescale stuff": the limescale remover, not "everything"
    head_start = len(words) - 1
    category = None
    for start in range(max(0, len(words) - knowledge.max_words), len(words)):
        candidate = " ".join(words[start:])
        found = knowledge.canonical(candidate)
        if found is not None:
            head_start, category = start, found
            break
    if category is None and len(words) > 1 and _DESIGNATOR.match(words[-1]):
        # "room 9", "bed 3b", "table 4": a kind and the number that tells one of them apart
        for start in range(max(0, len(words) - 1 - knowledge.max_words), len(words) - 1):
            found = knowledge.canonical(" ".join(words[start:-1]))
            if found is not None:
                head_start, category = start, found
                break
    if category is None and len(words) > 1 and words[-1] in _RECORD_HEADS:
        # "mum's blood sugar numbers", "his blood pressure figures": the records of what the
        # words before name, where those are records themselves (a `process`)
        for start in range(max(0, len(words) - 1 - knowledge.max_words), len(words) - 1):
            found = knowledge.canonical(" ".join(words[start:-1]))
            if found is not None and knowledge.is_a(found, "process"):
                head_start, category = start, found
                break
    if category is None and len(words) > 1:
        # "the sharp knife pls i want", "the weedkiller along the cracks": the longest leading
        # part that names a known kind is the thing; the rest is a remark or a leftover phrase
        for end in tail_cuts(words, knowledge):
            lead = next(
                (
                    k
                    for k in range(max(0, end - knowledge.max_words), end)
                    if knowledge.canonical(" ".join(words[k:end])) is not None
                ),
                None,
            )
            if lead is not None:
                if words[end] in TAIL_PREPS:
                    near = None  # "along the cracks in the patio": the place is the cracks'
                category = knowledge.canonical(" ".join(words[lead:end]))
                # "room 9 for me": the kind keeps the number that tells it apart
                numbered = _DESIGNATOR.match(words[end]) and end + 1 < len(words)
                words, head_start = words[: end + 1 if numbered else end], lead
                break
    # "cup of water": the head is the container, the rest names its contents
    if " of " in f" {' '.join(words)} ":
        left = " ".join(words).split(" of ")[0].split()
        found = knowledge.canonical(" ".join(left)) if left else None
        if found is not None:
            category = found
            head_start = 0
    head = " ".join(words[head_start:])
    adjectives = [w for w in words[:head_start] if w in knowledge.adjectives]
    if adjectives and head in _COOKING_ZONE_HEADS:
        # "the front left ring": where the ring sits on the hob, not what it is like
        adjectives = [w for w in adjectives if w not in POSITIONS and w not in _ZONE_SIZES]
    modifiers = _modifiers(
        [w for w in words[:head_start] if w not in adjectives and w not in _NUMBERS],
        knowledge,
    )
    plural = head.endswith("s") and knowledge.canonical(head) != head and not head.endswith("ss")
    if plural and category is not None:
        # "the scissors", "the crisps": a plural word for one thing (a pair, a bag)
        one = knowledge.default(category, "plural_word_for_one")
        plural = not (one is not None and one[0] is True)
    return NounPhrase(
        text=" ".join(words),
        head=head,
        category=category,
        adjectives=adjectives,
        plural=plural or head in _GROUP_HEADS,
        other=other,
        near=near,
        modifiers=modifiers,
        possessor=possessor,
    )


_COOKING_ZONE_HEADS = frozenset(["ring", "rings", "burner", "burners", "hotplate", "zone"])
_ZONE_SIZES = frozenset(["big", "large", "small", "little", "main", "rear", "biggest", "smallest"])
# what records are called after what they record: "blood sugar numbers", "sleep stats"
_RECORD_HEADS = frozenset(
    {"numbers", "figures", "levels", "readings", "results", "stats", "data", "logs", "log"}
    | {"history", "scores", "records", "chart", "charts", "graph", "graphs", "trends"}
)
# a part of someone's body or a complaint of it, said after whose it is ("Dad's heel sore")
_BODY_WORDS = frozenset(
    {"heel", "heels", "ankle", "ankles", "feet", "toe", "toes", "knee", "knees", "leg", "legs"}
    | {"hip", "elbow", "wrist", "shoulder", "shin", "calf", "sore", "sores", "wound", "wounds"}
    | {"rash", "ulcer", "blister", "bruise", "bruising", "swelling", "stitches", "bedsore"}
    | {"incision", "eczema", "pressure", "graze"}
    # what gets groomed: "dry my hair", "brush her fringe", "shave Dad's beard"
    | {"hair", "fringe", "beard", "moustache"}
)
_SHOE_WORDS = frozenset(["heel", "heels"])  # "Mum's heels" are her shoes
_BODY_DESCRIBERS = frozenset(["swollen", "sore", "infected", "bad", "left", "right", "injured"])
_OBJECT_FORM = {"his": "him", "her": "her", "their": "them"}
_DESIGNATOR = re.compile(r"^(?:\d{1,4}[a-z]?|[a-z]\d{1,3})$")
"""A room, bed or table number after its kind ("room 9", "bed 3b", "table c2")."""

# family titles used as names: "dads mug", "nans cardigan" are Dad's and Nan's
_TITLE_KINDS = frozenset(["parent", "grandparent"])


def _apostrophe_less(word: str, knowledge: Knowledge) -> str:
    """ "dads" before a thing: "dad's" (a family title written without its apostrophe)."""
    if len(word) < 4 or not word.endswith("s") or "'" in word:
        return word
    kind = knowledge.canonical(word[:-1])
    return f"{word[:-1]}'s" if kind in _TITLE_KINDS else word


_MY = frozenset(["my", "our"])
_THEIR = frozenset(["his", "her", "their"])


def _possessor(words: list[str]) -> str | None:
    """Whose the noun phrase says the thing is ("my glasses", "her walker", "Dad's mug")."""
    if not words:
        return None
    if words[0] in _MY:
        return "$speaker"
    if words[0] in _THEIR and len(words) > 1:
        return "$them"
    k = next((k for k, w in enumerate(words[:-1]) if w.endswith("'s") and len(w) > 2), None)
    if k is None:
        return None
    owner = words[k].removesuffix("'s")
    if k > 0 and _DESIGNATOR.match(owner):
        return f"{words[k - 1]} {owner}"  # "room 4's tray": the place it belongs to
    return owner


_NUMBERS = frozenset(
    ["one", "two", "three", "four", "five", "six", "few", "couple", "same", "of", "'s"]
)


CLOCK_WORD = re.compile(
    r"^(\d{1,2}|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)"
    r"(?:[:.](\d\d))?\s*(o'?clock|am|pm)$"
)
"""A clock time said before a noun ("his seven o'clock tablets", "her 8pm pills"): which dose,
never a word of the thing's name."""


def _modifiers(words: list[str], knowledge: Knowledge) -> list[str]:
    """Group modifier words, keeping multi-word place names together ("living room") and a
    clock time ("seven o'clock") as one."""
    out: list[str] = []
    i = 0
    while i < len(words):
        if i + 1 < len(words) and CLOCK_WORD.match(f"{words[i]} {words[i + 1]}"):
            out.append(f"{words[i]} {words[i + 1]}")
            i += 2
            continue
        for n in range(min(len(words) - i, knowledge.max_words), 0, -1):
            phrase = " ".join(words[i : i + n])
            if n == 1 or knowledge.canonical(phrase) is not None:
                out.append(phrase)
                i += n
                break
    return out


_UNIT_WORDS = (
    "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen "
    "fifteen sixteen seventeen eighteen nineteen"
)
_UNITS = {w: i for i, w in enumerate(_UNIT_WORDS.split(" "))}
_TEN_WORDS = "twenty thirty forty fifty sixty seventy eighty ninety"
_TENS = {w: 10 * (i + 2) for i, w in enumerate(_TEN_WORDS.split(" "))}
_FRACTIONS = {"half": 0.5, "third": 1 / 3, "quarter": 0.25, "fifth": 0.2, "tenth": 0.1}
_NUMBER = re.compile(r"^(-?\d+(?:\.\d+)?)\s*(.*)$")
_WORD_SPLIT = re.compile(r"\s+|(?<=[a-z])-(?=[a-z])")
_HEDGES = frozenset(
    ["about", "around", "roughly", "approximately", "approx", "like", "maybe", "just"]
)
_NEGATIVE = frozenset(["minus", "negative"])


def quantity(text: str) -> tuple[float, str, bool] | None:
    """A spoken quantity: ``(number, unit words, fraction)``. Digits or number words ("twenty
    one", "minus five"), hedged ("about 20"), or a fraction of a whole ("a third", "half",
    "two thirds"), which ``fraction`` marks. ``None`` where the text is no quantity."""
    words = [w for w in _WORD_SPLIT.split(text.strip()) if w]
    while words and (words[0] in _HEDGES or words[0] in ("a", "an")):
        words = words[1:]
    sign = 1.0
    if words and words[0] in _NEGATIVE:
        sign, words = -1.0, words[1:]
    if not words:
        return None
    m = _NUMBER.match(" ".join(words))
    if m is not None:
        return sign * float(m.group(1)), m.group(2).strip(), False
    value: float | None = None
    i = 0
    if words[0] in _TENS:
        value, i = float(_TENS[words[0]]), 1
        if i < len(words) and words[i] in _UNITS and 0 < _UNITS[words[i]] < 10:
            value, i = value + _UNITS[words[i]], i + 1
    elif words[0] in _UNITS:
        value, i = float(_UNITS[words[0]]), 1
    share = words[i].removesuffix("s") if i < len(words) else ""
    if share in _FRACTIONS and (value is None or value >= 1):
        return sign * (value or 1.0) * _FRACTIONS[share], " ".join(words[i + 1 :]), True
    if value is None:
        return None
    return sign * value, " ".join(words[i:]), False
