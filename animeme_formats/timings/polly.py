"""Amazon Polly speech marks (JSON lines): viseme marks, or word marks read as phones."""

from __future__ import annotations

import json

from animeme.errors import InvalidInput
from animeme.visemes import normalize_viseme
from animeme_formats.timings.events import (
    LAST_UNIT_S,
    SIL,
    Triples,
    check_time,
    events_to_triples,
    monotonic,
)


def polly_marks(text: str) -> tuple[list, list, list, list]:
    """Viseme and word marks of a speech-marks file, each as (time_s, value) with line numbers."""
    visemes, vlines, words, wlines = [], [], [], []
    for lineno, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        where = f"polly speech marks line {lineno}"
        try:
            mark = json.loads(line)
        except json.JSONDecodeError as e:
            raise InvalidInput(f"{where}: not a JSON object ({e.msg})") from None
        if not isinstance(mark, dict):
            raise InvalidInput(f"{where}: must be a JSON object, got {type(mark).__name__}")
        for key in ("time", "type", "value"):
            if key not in mark:
                raise InvalidInput(f"{where}: missing field `{key}`")
        t = check_time(mark["time"], where, "time") / 1000.0
        kind = mark["type"]
        if kind not in ("viseme", "word", "sentence", "ssml"):
            raise InvalidInput(f"{where}: `type` {kind!r} is unknown; allowed: viseme, word, sentence, ssml")
        if kind == "viseme":
            visemes.append((t, normalize_viseme(mark["value"], "polly", field="value", where=where)))
            vlines.append(lineno)
        elif kind == "word":
            if not isinstance(mark["value"], str):
                raise InvalidInput(f"{where}: `value` of a word mark must be a string")
            words.append((t, mark["value"]))
            wlines.append(lineno)
    return visemes, vlines, words, wlines


def parse_polly(text: str) -> Triples:
    """Amazon Polly speech marks (JSON lines) -> Polly viseme units."""
    events, lines, words, _ = polly_marks(text)
    if not events:
        hint = " (this file has word marks: they are read as phones)" if words else ""
        raise InvalidInput("polly speech marks: no `\"type\": \"viseme\"` marks; request "
                           "SpeechMarkTypes=[\"viseme\"]" + hint)
    monotonic(events, lambda k: f"polly speech marks line {lines[k]}")
    return events_to_triples(events, SIL["polly"], "polly speech marks")


def parse_polly_words(text: str) -> Triples:
    """Polly word marks alone -> phones: dictionary pronunciations fitted into each word's slot.

    A word's slot runs from its mark to the next word's mark (the last: its natural length).
    Its phones take their generic durations, scaled to fill the slot but never stretched
    beyond 1.5x; the rest of the slot is a pause (SP).
    """
    from animeme_formats.lexicon import pronounce
    from animeme_formats.normalize import PAUSE_LONG, PAUSE_SHORT, normalize_text
    from animeme_formats.text import DEFAULT_DURATIONS

    _, _, words, lines = polly_marks(text)
    if not words:
        raise InvalidInput("polly speech marks: no viseme or word marks")
    monotonic(words, lambda k: f"polly speech marks line {lines[k]}")
    triples: Triples = [("SIL", 0.0, words[0][0])] if words[0][0] > 0 else []
    for k, (t0, word) in enumerate(words):
        phones = [p for tok in normalize_text(word) if tok not in (PAUSE_SHORT, PAUSE_LONG)
                  for p in pronounce(tok)[0]]
        natural = sum(DEFAULT_DURATIONS[p] for p in phones)
        slot = words[k + 1][0] - t0 if k + 1 < len(words) else natural
        scale = min(slot / natural, 1.5) if natural > 0 else 0.0
        t = t0
        for p in phones:
            triples.append((p, t, t + DEFAULT_DURATIONS[p] * scale))
            t += DEFAULT_DURATIONS[p] * scale
        if t0 + slot - t > 1e-3:
            triples.append(("SP", t, t0 + slot))
    triples.append(("SIL", triples[-1][2], triples[-1][2] + LAST_UNIT_S))
    return triples
