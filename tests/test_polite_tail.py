"""The last-word guard in front of the end-anchored politeness patterns changes nothing: it
only skips a regex search that could not have matched."""

from hypothesis import given
from hypothesis import strategies as st

from wsm._offline import _parse

_WORDS = st.sampled_from(
    [
        *_parse._POLITE_TAILS,
        *_parse._ENDEARMENTS,
        *_parse._POLITE_INTENSIFIED,
        *("so", "very", "a", "in", "me", "it", "up", "bit", "you"),
        *("turn", "the", "light", "off", "kettle", "on", "x-ray", "openai/x", "ok?", "pls!"),
    ]
)
_SEPARATORS = st.sampled_from([" ", ", ", ",", "  ", " - ", "/", "\t"])


@st.composite
def _utterances(draw: st.DrawFn) -> str:
    words = draw(st.lists(_WORDS, min_size=1, max_size=8))
    text = words[0]
    for word in words[1:]:
        text += draw(_SEPARATORS) + word
    return text + draw(st.sampled_from(["", " ", ",", "\n", "!"]))


@given(_utterances())
def test_guarded_trailing_polite_drop_equals_the_pattern(text: str) -> None:
    assert _parse._drop_trailing_polite(text) == _parse._TRAILING_POLITE.sub("", text)


@given(_utterances())
def test_guarded_endearment_drop_equals_the_pattern(text: str) -> None:
    assert _parse._drop_endearment(text) == _parse._TRAILING_ENDEARMENT.sub(r"\1", text)


def test_polite_tails_still_drop() -> None:
    assert _parse._drop_trailing_polite("pop the kettle on would you") == "pop the kettle on"
    assert _parse._drop_trailing_polite("lights off thanks so much") == "lights off"
    assert _parse._drop_endearment("buzz me in love") == "buzz me in"
    assert _parse._drop_trailing_polite("put it on the stove") == "put it on the stove"
