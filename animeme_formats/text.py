"""Text -> timed phone segments (and speech), by eSpeak NG or, without it, the dictionary.

Two paths, both reading the same normalised tokens (:mod:`animeme_formats.normalize`):

``"espeak-ng"``
    libespeak-ng speaks the text; its phoneme events give the timings and the audio is returned
    as a WAV so a client can play it in sync with the curves.
``"cmudict"``
    no TTS: CMU-dictionary pronunciations (letter-to-sound rules for unknown words), each phone
    given the model's mean duration for it (``model.durations``), else a generic English
    duration. No audio.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any

from animeme.errors import InvalidInput
from animeme_formats import espeak
from animeme_formats._segments import make_segments
from animeme_formats.lexicon import pronounce
from animeme_formats.normalize import (MAX_CARDINAL_DIGITS, PAUSE_LONG, PAUSE_SHORT,
                                       normalize_text, spoken_text)

MAX_TEXT_CHARS = 5000
ENGINES = ("auto", "espeak-ng", "cmudict")

# Generic American English phone durations in seconds (read speech, about 12 phones/s), used
# when the model has no statistics for a phone.
DEFAULT_DURATIONS: dict[str, float] = {
    **dict.fromkeys("AA AE AO AW AY EY OW OY".split(), 0.120),
    **dict.fromkeys("AH EH IH UH ER".split(), 0.075),
    **dict.fromkeys("AX IX AXR".split(), 0.050),       # reduced vowels are shorter
    **dict.fromkeys("IY UW".split(), 0.100),
    **dict.fromkeys("P B T D K G".split(), 0.065),
    **dict.fromkeys("CH JH".split(), 0.090),
    **dict.fromkeys("F V TH DH S Z SH ZH HH".split(), 0.085),
    **dict.fromkeys("M N NG L R W Y".split(), 0.060),
    "SP": 0.150, "SIL": 0.350,
}
# At most this many letters are spoken per second. Measured on varied English (pangrams,
# GRID sentences, short words, long words, spelled letters, acronyms, numbers): eSpeak NG at
# 175 wpm spoke 5-17 letters/s, the dictionary path with grid-s1's durations 7-19; a word
# counts at most MAX_WORD_LETTERS letters (eSpeak reads "aaaa..." faster than letter by letter).
MAX_LETTERS_PER_S = 25.0
MAX_WORD_LETTERS = 24
_WORD = re.compile(r"[A-Za-z]+")
_LONG_DIGITS = re.compile(r"\d{%d,}" % (MAX_CARDINAL_DIGITS + 1))
EDGE_SIL_S = (0.15, 0.25)  # silence added before and after the utterance (both paths)
MAX_PAUSE_S = {"SP": 0.30, "SIL": 0.60}  # model SIL statistics include long utterance edges


@dataclass(frozen=True)
class TextResult:
    """Timed phones for a text.

    segments : the core's ``Segment`` list (ARPAbet phones, SIL/SP pauses), tiling [0, end]
    wav_bytes : the synthesised speech as a WAV file, or None on the dictionary path
    path : "espeak-ng" or "cmudict" (which engine produced the timings)
    tokens : the normalised words and pause marks that were spoken
    oov : words the dictionary did not know (read by letter-to-sound rules; cmudict path only)
    words : (word, start_s, end_s) for each spoken word (captions, karaoke)
    sample_rate : Hz of ``wav_bytes`` (None without audio)

    The segments keep every phone asked, also one the model has no data for: synthesis
    stands it in (``animeme.visemes.substitute``), reports it per phone as ``substituted``
    and, where the stand-in does not look alike, lets the neighbours shape it
    (``Params.missing_var``, ``missing_context``), which it could not see if the text path had
    replaced it already.
    """

    segments: list
    wav_bytes: bytes | None
    path: str
    tokens: list[str] = field(default_factory=list)
    oov: list[str] = field(default_factory=list)
    words: list[tuple[str, float, float]] = field(default_factory=list)
    sample_rate: int | None = None

    def summary(self) -> dict[str, Any]:
        """JSON-ready description (for a response's ``text`` block); the audio is not included."""
        return {"path": self.path, "duration": self.segments[-1].end if self.segments else 0.0,
                "audio": self.wav_bytes is not None, "sample_rate": self.sample_rate,
                "oov": list(self.oov),
                "words": [{"word": w, "start": round(s, 4), "end": round(e, 4)} for w, s, e in self.words]}

    def attach(self) -> dict[str, Any]:
        """What a curves reply carries about its text (``outputs.curves_document``'s attach):
        ``text`` (the summary), ``text_path`` and, from eSpeak NG, ``audio`` (the WAV, base64)."""
        import base64

        out: dict[str, Any] = {"text": self.summary(), "text_path": self.path}
        if self.wav_bytes:
            out["audio"] = {"media_type": "audio/wav",
                            "base64": base64.b64encode(self.wav_bytes).decode()}
        return out


def min_duration_s(text: str) -> float:
    """A lower bound of the seconds ``text`` takes to speak, in about a millisecond for 5,000
    characters (no TTS, no dictionary): its ASCII letters, at most ``MAX_WORD_LETTERS`` per
    word, at ``MAX_LETTERS_PER_S``. Symbols and digits count nothing (they only add words),
    so the bound holds for them too, except a run of more than ``MAX_CARDINAL_DIGITS``
    digits: it is read digit by digit, each a word of at least 3 letters ("one", "six"), and
    counts so (5,000 zeros would otherwise pass as 0 s and keep eSpeak NG busy for minutes).
    It lets a service refuse an over-long text before eSpeak NG spends seconds on it."""
    letters = sum(min(len(w), MAX_WORD_LETTERS) for w in _WORD.findall(text))
    digits = sum(len(r) for r in _LONG_DIGITS.findall(text))
    return (letters + 3 * digits) / MAX_LETTERS_PER_S


def warm() -> str:
    """Load what the text path will use (eSpeak NG, else the ~1 s dictionary load) ahead of the
    first request; returns the path ``"auto"`` will take."""
    if espeak.available():
        return "espeak-ng"
    pronounce("warm")
    return "cmudict"


def text_to_segments(text: str, model: Any = None, *, engine: str = "auto",
                     voice: str = "en-us", rate: int = espeak.RATE_NORMAL) -> TextResult:
    """Timed phones for ``text``: eSpeak NG when available (``engine="auto"``), else the dictionary.

    ``model`` supplies ``durations`` (phone -> (mean_s, std_s, count)) for the dictionary path.
    ``voice`` and ``rate`` (words per minute, 80-450) apply to eSpeak NG only.
    Raises InvalidInput for empty or over-long text, an unknown ``engine``, voice or rate.
    """
    if not isinstance(text, str):
        raise InvalidInput(f"`text` must be a string, got {type(text).__name__}")
    if len(text) > MAX_TEXT_CHARS:
        raise InvalidInput(f"`text` is {len(text)} characters; at most {MAX_TEXT_CHARS} are allowed")
    if engine not in ENGINES:
        raise InvalidInput(f"`engine` {engine!r} is unknown; allowed: {', '.join(ENGINES)}")
    tokens = normalize_text(text)
    if not any(t not in (PAUSE_SHORT, PAUSE_LONG) for t in tokens):
        raise InvalidInput("`text` contains no words to speak")
    if engine == "espeak-ng" and not espeak.available():
        raise InvalidInput("`engine` 'espeak-ng' is not installed on this server; use 'auto' or 'cmudict'")
    if engine == "espeak-ng" or (engine == "auto" and espeak.available()):
        return _espeak_path(tokens, voice, rate)
    return _dictionary_path(tokens, model)


def _espeak_path(tokens: list[str], voice: str, rate: int) -> TextResult:
    spoken = spoken_text(tokens)
    out = espeak.speak_chunked(_sentences(spoken), voice=voice, rate_wpm=rate)
    out = espeak.pad(out, *EDGE_SIL_S)
    segs = make_segments(espeak.timed_phones(out), source="espeak-ng")
    words = _espeak_words(out, spoken, segs)
    return TextResult(segs, out.wav_bytes(), "espeak-ng", tokens, [], words, out.sample_rate)


def _sentences(spoken: str) -> list[str]:
    """``spoken`` (from ``spoken_text``) cut after each sentence's ``.``: joined with single
    spaces the pieces give ``spoken`` back (plus a final ``.``, as eSpeak NG is given it)."""
    parts = spoken.split(". ")
    return [p + "." for p in parts[:-1]] + [parts[-1] + "."]


def _espeak_words(out: espeak.EspeakOutput, spoken: str, segs: list) -> list[tuple[str, float, float]]:
    """Word timings from espeak's word events (which carry a 1-based character position).

    An event names the token whose characters contain its position; the word starts at the
    first sounding phone from the event on, and ends where the last sounding phone before the
    next word's event ends.
    """
    spans, pos = [], 0
    for tok in spoken.replace(",", " ").replace(".", " ").split():
        at = spoken.index(tok, pos)
        spans.append((tok, at, at + len(tok)))
        pos = at + len(tok)
    events = []
    for p, _, sample in out.words:
        hit = next((w for w, a, b in spans if a <= p - 1 < b), None)
        if hit is not None and not (events and events[-1][0] == hit and events[-1][2] == p):
            events.append((hit, sample / out.sample_rate, p))
    sounding = [s for s in segs if s.phoneme not in ("SIL", "SP")]
    words = []
    for k, (word, t_ev, _) in enumerate(events):
        t_next = events[k + 1][1] if k + 1 < len(events) else float("inf")
        mine = [s for s in sounding if t_ev - 1e-6 <= s.start < t_next]
        if mine:
            words.append((word, mine[0].start, mine[-1].end))
    return words


def _duration(phone: str, durations: dict) -> float:
    stats = durations.get(phone)
    if stats and stats[2] >= 1 and stats[0] > 0:
        d = float(stats[0])
    else:
        d = DEFAULT_DURATIONS[phone]
    return min(d, MAX_PAUSE_S.get(phone, d))


def _dictionary_path(tokens: list[str], model: Any) -> TextResult:
    durations = dict(getattr(model, "durations", None) or {})
    phones: list[str] = ["SIL"]
    oov: list[str] = []
    spans: list[tuple[str, int, int]] = []  # word, first phone index, one past its last
    for tok in tokens:
        if tok == PAUSE_SHORT:
            phones.append("SP")
        elif tok == PAUSE_LONG:
            phones.append("SIL")
        else:
            pron, known = pronounce(tok)
            spans.append((tok, len(phones), len(phones) + len(pron)))
            phones += pron
            if not known:
                oov.append(tok)
    if phones[-1] != "SIL":
        phones.append("SIL")
    triples, t = [], 0.0
    for k, p in enumerate(phones):
        d = _duration(p, durations)
        if k == 0:
            d = EDGE_SIL_S[0]
        elif k == len(phones) - 1:
            d = max(d, EDGE_SIL_S[1]) if p == "SIL" else d
        triples.append((p, t, t + d))
        t += d
    words = [(w, triples[a][1], triples[b - 1][2]) for w, a, b in spans]
    return TextResult(make_segments(triples, source="text"), None, "cmudict", tokens, oov, words)
