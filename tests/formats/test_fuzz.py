"""Whatever bytes a client sends as timings or text, the answer is segments or InvalidInput."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from animeme.errors import InvalidInput
from animeme_formats import read_timings, text_to_segments
from animeme_formats.timings import FORMATS

from .test_timings import AZURE, POLLY, RHUBARB_JSON, RHUBARB_TSV, RHUBARB_XML, TEXTGRID

SAMPLES = [POLLY, AZURE, TEXTGRID, RHUBARB_JSON, RHUBARB_TSV, RHUBARB_XML]


@st.composite
def mutated(draw):
    """A sample with a slice deleted, duplicated or replaced by random text."""
    text = draw(st.sampled_from(SAMPLES))
    i = draw(st.integers(0, len(text)))
    j = draw(st.integers(i, min(len(text), i + 40)))
    how = draw(st.sampled_from(["delete", "duplicate", "replace"]))
    if how == "delete":
        return text[:i] + text[j:]
    if how == "duplicate":
        return text[:j] + text[i:j] + text[j:]
    return text[:i] + draw(st.text(max_size=12)) + text[j:]


def _ok_or_invalid(call):
    try:
        segs, inventory = call()
    except InvalidInput:
        return
    assert segs and all(s.end > s.start >= 0 for s in segs)
    assert all(a.end <= b.start + 1e-6 for a, b in zip(segs, segs[1:]))
    assert inventory == "phones" or inventory.startswith("visemes:")


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mutated(), st.sampled_from([None, *FORMATS]))
def test_mutated_timing_files(text, fmt):
    _ok_or_invalid(lambda: read_timings(text.encode("utf-8", "surrogatepass"), fmt))


@settings(max_examples=100, deadline=None)
@given(st.binary(max_size=200), st.sampled_from([None, *FORMATS]))
def test_random_bytes(data, fmt):
    _ok_or_invalid(lambda: read_timings(data, fmt))


@settings(max_examples=100, deadline=None)
@given(st.text(max_size=80))
def test_any_text_reads_or_is_refused(text):
    for engine in ("auto", "cmudict"):
        try:
            r = text_to_segments(text, engine=engine)
        except InvalidInput:
            continue
        assert r.segments[0].start == 0 and all(s.end > s.start for s in r.segments)
