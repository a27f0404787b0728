"""A recorded voice line (any audio format, any rate) -> timed phones, with or without its script.

``audio_to_segments(audio, model, transcript=...)`` decodes the audio (``animeme_audio``,
PyAV), then

- with a transcript: normalises it as the text path does (numbers, abbreviations:
  :mod:`animeme_formats.normalize`), forced-aligns it with the capture aligner (pocketsphinx);
  words pocketsphinx's dictionary lacks are read by the text path's pronunciations
  (CMU dictionary, then letter-to-sound rules), and the alignment's confidence is scored
  against the free phone loop. Where pocketsphinx's default beams prune the true path (5 of
  6 short espeak-ng sentences), it aligns again with wide beams (``settings`` in the reply
  says which held); a transcript that aligns with neither does not match (extra words, 15 of
  15 held-out clips; espeak-ng lines with a GRID command, 6 of 6);
- without one: recognises phones from the audio alone (``RECOGNIZER``: the phone loop, which
  validated better than word decoding on training clips, see docs/evaluation.md).

Each failure is its own 422: ``UndecodableAudio``, ``SilentAudio`` (no frame louder than
``SILENCE_DB``), ``TranscriptMismatch`` (no alignment with either beam setting, or its
confidence is below ``MIN_CONFIDENCE``, ``MIN_CONFIDENCE_RETRY`` after the retry); ``AudioTooLong`` when the caller's ``max_s`` is passed. Nothing is
written to disk: the bytes are decoded in memory.
"""

from __future__ import annotations

import os
import threading
from dataclasses import dataclass, field
from typing import Any

from animeme.errors import InvalidInput, SilentAudio, TranscriptMismatch, UndecodableAudio
from animeme.segments import segments_from_triples
from animeme_formats.lexicon import pronounce
from animeme_formats.normalize import spoken_words
from animeme_formats.text import DEFAULT_DURATIONS, MAX_TEXT_CHARS

SILENCE_DB = -45.0      # loudest 10 % of 20 ms frames below this (dBFS): silence only
MIN_CONFIDENCE = 0.85   # below: the transcript does not explain the audio (bench/audio.py validate)
# An alignment that needed the wide beams (animeme_audio.align.WIDE_BEAMS) scores wrong
# transcripts higher: 15 held-out GRID clips with another clip's command, 0.785-0.931 wide
# (the clip's own: 0.91-1.0); espeak-ng lines the default beams failed: 0.895-0.922.
MIN_CONFIDENCE_RETRY = 0.88
MAX_EDGE_S = 0.4       # longest first/last phone of an utterance (see trim_edges)
RECOGNIZER = "phones"   # animeme_audio.align.RECOGNIZERS; chosen on training clips
_lock = threading.Lock()
_aligner = None


@dataclass(frozen=True)
class AudioResult:
    """Timed phones for a voice line.

    segments : the core's ``Segment`` list (ARPAbet phones, SIL/SP pauses), tiling [0, duration]
    path : ``"aligned"`` (with a transcript) or ``"recognized"`` (audio only)
    duration : seconds of audio
    words : (word, start_s, end_s) per spoken word (aligned path; recognition has none)
    confidence : alignment confidence in (0, 1] (aligned path; see ``animeme_audio.align``)
    transcript : the normalised words that were aligned
    oov : words pocketsphinx's dictionary lacked (read by the text path's pronunciations)
    settings : the aligner's beams that held (``"default"``, or ``"wide"`` on the retry)

    The segments keep every phone asked; synthesis reports a stand-in per phone as
    ``substituted`` (as on the text path).
    """

    segments: list
    path: str
    duration: float
    words: list[tuple[str, float, float]] = field(default_factory=list)
    confidence: float | None = None
    transcript: str | None = None
    oov: list[str] = field(default_factory=list)
    settings: str | None = None

    def summary(self) -> dict[str, Any]:
        """JSON-ready description (for a response's ``audio_input`` block)."""
        return {"path": self.path, "settings": self.settings,
                "duration": round(self.duration, 4),
                "transcript": self.transcript,
                "confidence": None if self.confidence is None else round(self.confidence, 4),
                "oov": list(self.oov),
                "words": [{"word": w, "start": round(s, 4), "end": round(e, 4)}
                          for w, s, e in self.words],
                "phones": [{"phoneme": g.phoneme, "start": round(g.start, 4), "end": round(g.end, 4)}
                           for g in self.segments]}


def available() -> bool:
    """Whether audio input can run here (PyAV and pocketsphinx: the ``audio`` extra)."""
    try:
        import av  # noqa: F401
        import pocketsphinx  # noqa: F401
    except ImportError:
        return False
    return True


def aligner():
    """The process's one aligner (a pocketsphinx Decoder takes ~0.3 s to make)."""
    global _aligner
    with _lock:
        if _aligner is None:
            if not available():
                raise InvalidInput("audio input is not installed on this server "
                                   "(pip install 'animeme[capture]': PyAV and pocketsphinx)")
            from animeme_audio.align import PhoneAligner

            _aligner = PhoneAligner()
        return _aligner


def transcript_words(transcript: str) -> list[str]:
    """The words of ``transcript`` as the text path reads them (numbers spelled out)."""
    if not isinstance(transcript, str):
        raise InvalidInput(f"`transcript` must be a string, got {type(transcript).__name__}")
    if len(transcript) > MAX_TEXT_CHARS:
        raise InvalidInput(f"`transcript` is {len(transcript)} characters; at most "
                           f"{MAX_TEXT_CHARS} are allowed")
    words = spoken_words(transcript)
    if not words:
        raise InvalidInput("`transcript` contains no words")
    return words


def audio_to_segments(audio: bytes | str | os.PathLike, model: Any = None, *,
                      transcript: str | None = None, max_s: float | None = None,
                      recognizer: str = RECOGNIZER) -> AudioResult:
    """Timed phones for a voice line: forced alignment with ``transcript``, else recognition.

    ``audio`` is the file's bytes or its path; ``model`` supplies the phones it has data for
    (others are substituted, as on the text path). Raises UndecodableAudio, SilentAudio,
    TranscriptMismatch, ``animeme_audio.decode.AudioTooLong`` (beyond ``max_s``), InvalidInput.
    """
    from animeme_audio.align import AlignmentFailed
    from animeme_audio.decode import SAMPLE_RATE, decode_audio, speech_level_db

    words = None if transcript is None else transcript_words(transcript)
    al = aligner()
    x = decode_audio(audio, SAMPLE_RATE, max_s=max_s)
    duration = len(x) / SAMPLE_RATE
    if duration < 0.05:
        raise UndecodableAudio(f"`audio` lasts {duration * 1000:.0f} ms; at least 50 ms are needed")
    level = speech_level_db(x)
    if level < SILENCE_DB:
        raise SilentAudio(f"`audio` is silence only (loudest frames at {level:.0f} dBFS; speech "
                          f"is expected above {SILENCE_DB:g} dBFS)")
    if words is None:
        try:
            a = al.recognize(x, duration, recognizer)
        except AlignmentFailed as exc:
            raise SilentAudio(f"`audio`: {exc} (no speech found)") from None
        return _finish(AudioResult([], "recognized", duration), a.phones, model)
    text = " ".join(words)
    try:
        a = al.align(x, text, duration, pronounce=lambda w: pronounce(w)[0], confidence=True)
    except AlignmentFailed as exc:
        raise TranscriptMismatch(f"`transcript` does not match `audio`: no alignment with the "
                                 f"default or the wide beams ({exc})") from None
    least = MIN_CONFIDENCE if a.settings == "default" else MIN_CONFIDENCE_RETRY
    if a.confidence is not None and a.confidence < least:
        raise TranscriptMismatch(
            f"`transcript` does not match `audio`: the alignment is implausible (confidence "
            f"{a.confidence:.3f}, below {least} with the {a.settings} beams); check that the "
            "transcript is what was said, or leave it out to recognise the speech")
    res = AudioResult([], "aligned", duration, list(a.words), a.confidence, text, list(a.oov),
                      a.settings)
    return _finish(res, a.phones, model)


def _finish(res: AudioResult, phones: list[tuple[str, float, float]], model: Any) -> AudioResult:
    import dataclasses

    phones = trim_edges(phones, dict(getattr(model, "durations", None) or {}))
    words = list(res.words)
    if words and len(phones) > 2:  # the first and last word follow their trimmed phones
        first = next(p for p in phones if p[0] not in ("SIL", "SP"))
        last = next(p for p in reversed(phones) if p[0] not in ("SIL", "SP"))
        words[0] = (words[0][0], max(words[0][1], first[1]), words[0][2])
        words[-1] = (words[-1][0], words[-1][1], min(words[-1][2], last[2]))
    segs = segments_from_triples(phones, source="audio")
    return dataclasses.replace(res, segments=segs, words=words)


def trim_edges(phones: list[tuple[str, float, float]], durations: dict,
               max_edge_s: float = MAX_EDGE_S) -> list[tuple[str, float, float]]:
    """Give the silence back that the aligner lent to the utterance's first and last phone.

    pocketsphinx sometimes stretches an initial plosive or a final consonant over the leading
    or trailing room noise (a 0.7 s B after re-encoding a clip as MP3). An edge phone is cut
    to its plausible length (mean + 3 std of the model's durations for it, else three times
    the text path's generic duration; at most ``max_edge_s``) and the silence beside it grows
    by the rest.
    """
    out = [list(p) for p in phones]
    speech = [k for k, p in enumerate(out) if p[0] not in ("SIL", "SP")]
    if not speech:
        return phones
    for k, side in ((speech[0], 0), (speech[-1], 1)):
        stats = durations.get(out[k][0])
        typical = (stats[0] + 3 * stats[1] if stats and stats[2] >= 5
                   else 3 * DEFAULT_DURATIONS.get(out[k][0], max_edge_s))
        cap = min(max_edge_s, typical)
        if out[k][2] - out[k][1] <= cap:
            continue
        j = k - 1 if side == 0 else k + 1
        if 0 <= j < len(out) and out[j][0] == "SIL":
            if side == 0:
                out[k][1] = out[j][2] = out[k][2] - cap
            else:
                out[k][2] = out[j][1] = out[k][1] + cap
    return [(p, float(s), float(e)) for p, s, e in out]
