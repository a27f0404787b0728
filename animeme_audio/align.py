"""Phones of speech audio with pocketsphinx: forced alignment to a transcript, or recognition.

Forced alignment: two passes on one reused ``pocketsphinx.Decoder`` (16 kHz, the en-us model
and CMU dictionary shipped in the wheel):

1. a JSGF grammar of exactly the transcript's words picks each word's pronunciation variant
   (``a`` is ``a(2)`` EY when spoken as a letter name; the FSG search tries every variant and
   optional silences between words);
2. ``set_align_text`` with those variants, then ``set_alignment`` and a second decode, gives
   phone segments on pocketsphinx's 10 ms frames.

Words the dictionary lacks are added for the decoder's lifetime when the caller passes a
``pronounce`` function (the text path's letter-to-sound rules); without one they fail the
alignment. Recognition (no transcript) is pocketsphinx's phone-loop search (``allphone``
with the en-us phone language model) or word decoding with the general en-us language model
followed by forced alignment of the words it heard.

The result is ARPAbet (``animeme.phones.normalize_phone``), an aligned word's unstressed vowels
as the reduced vowels of its CMUdict pronunciation (``animeme_audio.stress``: the schwa of "a"
is AX; recognition has no words and says AH), ``SIL`` at both ends,
interior pauses as ``SP``, segments tiling ``[0, duration]`` exactly.

Confidence of an alignment is the acoustic log-likelihood per frame of the forced path
relative to the free phone loop on the same audio (the loop can take any phone sequence, so
it scores at least as well as any transcript's path): ``exp(llr_per_frame / 100)``, 1 when
the transcript explains the audio as well as the best phone sequence does.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from animeme.errors import CaptureError
from animeme.phones import SIL, SP, normalize_phone
from animeme_audio.stress import full_vowels, reduce_vowels

SAMPLE_RATE = 16000
FRAME_S = 0.01  # pocketsphinx frame shift
FILLERS = {"<s>", "</s>", "<sil>", "(NULL)", "[NOISE]", "++NOISE++"}  # (NULL): FSG null arcs
_VARIANT = re.compile(r"\(\d+\)$")


def _is_filler(word: str) -> bool:
    return word in FILLERS or word[:1] in "<[+("


class AlignmentFailed(CaptureError):
    """pocketsphinx could not align this utterance; the message is the skip reason."""


@dataclass
class Alignment:
    """Phones and words of one utterance, in seconds; ``phones`` tile ``[0, duration]``."""

    phones: list[tuple[str, float, float]]
    words: list[tuple[str, float, float]]
    pronunciations: list[str] = field(default_factory=list)
    score: int = 0          # acoustic log score of the forced path (pocketsphinx log units)
    frames: int = 0         # 10 ms frames decoded
    oov: list[str] = field(default_factory=list)      # words read by ``pronounce``
    confidence: float | None = None                   # see the module docstring
    settings: str = "default"                         # decoder settings that aligned it


def normalize_words(transcript: str) -> list[str]:
    """Lower-case dictionary words of ``transcript``: punctuation other than apostrophes dropped."""
    return re.sub(r"[^a-z0-9' ]+", " ", transcript.lower()).split()


RECOGNIZERS = ("phones", "words")
# Beams of the retry decoder (pocketsphinx's defaults: 1e-48, 7e-29, 1e-48): wide enough
# that espeak-ng's clean "She made it." / "Come back soon." align; ~3x slower, so a retry only.
WIDE_BEAMS = {"beam": 1e-80, "wbeam": 1e-60, "pbeam": 1e-80}


def _make_decoder(**options):
    """An aligning pocketsphinx Decoder (16 kHz, en-us, bestpath off: see PhoneAligner)."""
    from pocketsphinx import Decoder

    return Decoder(samprate=SAMPLE_RATE, loglevel="FATAL", bestpath=False, **options)
PHONE_LM_WEIGHT = 6.0  # language weight of the phone loop (chosen on training clips: bench/audio.py validate)


class PhoneAligner:
    """Aligner and recogniser holding one pocketsphinx Decoder (creating one takes ~0.3 s).

    A Decoder is not thread-safe: callers sharing one aligner across threads hold ``lock``.
    """

    def __init__(self) -> None:
        import threading

        import pocketsphinx

        # bestpath off: with it, the word pass can end in a fake one-frame </s> that the
        # phone pass cannot fit ("Failed to reach final state", cmusphinx/pocketsphinx#339);
        # with it on, 4 of 100 GRID clips failed here, with it off none did.
        self.decoder = _make_decoder()
        self.lock = threading.RLock()
        self._model_dir = Path(pocketsphinx.get_model_path()) / "en-us"
        self._searches: set[str] = set()
        self._added: dict[str, str] = {}
        self._rec = None
        self._wide = None

    def _wide_decoder(self):
        """The retry decoder (made on first use): ``WIDE_BEAMS``, with the words added so far."""
        if self._wide is None:
            self._wide = _make_decoder(**WIDE_BEAMS)
            for w, phones in self._added.items():
                self._wide.add_word(w, phones, True)
        return self._wide

    def _decode(self, raw: bytes, d=None) -> None:
        """One utterance on ``d`` (default the aligner's decoder) from fresh feature state:
        live cepstral mean and the front end otherwise carry over from the previous call,
        so the same audio would give other phones depending on what came before."""
        d = self.decoder if d is None else d
        d.reinit_feat()
        d.start_utt()
        d.process_raw(raw, full_utt=True)
        d.end_utt()

    def _missing(self, words: list[str]) -> list[str]:
        return [w for w in words if self.decoder.lookup_word(w) is None]

    def _add_words(self, words: list[str], pronounce) -> None:
        """Add ``words`` (not in the dictionary) with ``pronounce(word)``'s phones."""
        for w in words:
            phones = " ".join(full_vowels(p for p in pronounce(w) if p not in (SIL, SP)))
            if not phones:
                raise AlignmentFailed(f"no pronunciation for the word {w!r}")
            self.decoder.add_word(w, phones, True)
            if self._wide is not None:
                self._wide.add_word(w, phones, True)
            self._added[w] = phones

    def _variants(self, words: list[str], raw: bytes, d) -> list[str]:
        """Pronunciation variant per word from a grammar decode; base forms if it fails."""
        grammar = "#JSGF V1.0; grammar utt; public <utt> = " + " ".join(words) + ";"
        try:
            d.add_jsgf_string("utt", grammar)
            d.activate_search("utt")
            self._decode(raw, d)
            segs = d.seg()  # None when the grammar cannot reach its end
            got = [s.word for s in segs or () if not _is_filler(s.word)]
        except RuntimeError:
            return words
        if [_VARIANT.sub("", w) for w in got] != words:
            return words
        return got

    def align(self, audio: np.ndarray, transcript: str, duration: float,
              pronounce=None, confidence: bool = False) -> Alignment:
        """Align int16 ``audio`` (16 kHz) to ``transcript``; phones tile ``[0, duration]``.

        ``pronounce(word) -> list[str]`` (ARPAbet) reads words the dictionary lacks; without
        it they fail the alignment. ``confidence``: also score the alignment against the free
        phone loop (one more decode). Raises AlignmentFailed with the reason (unknown word,
        no alignment, empty result).
        """
        words = normalize_words(transcript)
        if not words:
            raise AlignmentFailed("empty transcript")
        with self.lock:
            missing = self._missing(words)
            if missing and pronounce is None:
                raise AlignmentFailed(f"word not in the pronouncing dictionary: {' '.join(missing)}")
            if missing:
                self._add_words(missing, pronounce)
            raw = np.ascontiguousarray(audio, dtype=np.int16).tobytes()
            out = self._align_retrying(raw, words, duration)
            out.oov = list(dict.fromkeys(w for w in words if w in self._added))
            if confidence:
                out.confidence = self._confidence(raw, out.score)
            return out

    def _align_retrying(self, raw: bytes, words: list[str], duration: float) -> Alignment:
        """Align with the default beams, then, if that fails, once more with ``WIDE_BEAMS``
        (the narrow beams prune the true path of some clean clips, e.g. espeak-ng's "She made
        it.", and the word pass never reaches its end). ``settings`` names the one that held."""
        try:
            return self._align_raw(raw, words, duration)
        except AlignmentFailed as first:
            try:
                out = self._align_raw(raw, words, duration, self._wide_decoder())
            except AlignmentFailed:
                raise first from None
            out.settings = "wide"
            return out

    def _align_raw(self, raw: bytes, words: list[str], duration: float, d=None) -> Alignment:
        d = self.decoder if d is None else d
        prons = self._variants(words, raw, d)
        try:
            d.set_align_text(" ".join(prons))
            self._decode(raw, d)
            d.set_alignment()
            self._decode(raw, d)
            alignment = d.get_alignment()
        except RuntimeError as exc:
            raise AlignmentFailed(f"pocketsphinx alignment failed: {exc}") from exc
        if alignment is None:
            raise AlignmentFailed("pocketsphinx gave no alignment")
        phones, out_words, score = [], [], 0
        # Iterate while `alignment` is alive: its entries point into it (a copied list of
        # entries outliving the Alignment segfaults).
        for w in alignment:
            name = _VARIANT.sub("", w.name)
            score += int(w.score)
            segs = [(p.name, p.start * FRAME_S, (p.start + p.duration) * FRAME_S) for p in w]
            if not _is_filler(name) and segs:
                out_words.append((name, segs[0][1], segs[-1][2]))
            phones.extend(segs)
        if len(out_words) != len(words):
            raise AlignmentFailed(
                f"pocketsphinx aligned {len(out_words)} of {len(words)} words")
        return Alignment(reduce_vowels(tile_phones(phones, duration), out_words), out_words, prons, score=score,
                         frames=len(raw) // (2 * int(SAMPLE_RATE * FRAME_S)))

    def _recognizer(self):
        """The phone-loop decoder (made on first use): ``allphone`` search with the en-us
        phone language model, weighted by ``PHONE_LM_WEIGHT``."""
        if self._rec is None:
            from pocketsphinx import Decoder

            self._rec = Decoder(samprate=SAMPLE_RATE, loglevel="FATAL", lw=PHONE_LM_WEIGHT,
                                allphone=str(self._model_dir / "en-us-phone.lm.bin"))
        return self._rec

    def _phone_loop(self, raw: bytes) -> tuple[list[tuple[str, float, float]], int]:
        """Free phone recognition: (phone segments in seconds, total acoustic log score)."""
        d = self._recognizer()
        self._decode(raw, d)
        logmath = d.get_logmath()
        segs, score = [], 0
        for s in d.seg() or ():
            score += logmath.log(s.ascore) if s.ascore > 0 else 0
            segs.append((s.word, s.start_frame * FRAME_S, (s.end_frame + 1) * FRAME_S))
        return segs, int(score)

    def _confidence(self, raw: bytes, forced_score: int) -> float:
        _, loop_score = self._phone_loop(raw)
        frames = max(1, len(raw) // (2 * int(SAMPLE_RATE * FRAME_S)))
        llr = min(0.0, (forced_score - loop_score) / frames)
        return float(np.exp(llr / 100.0))

    def recognize(self, audio: np.ndarray, duration: float, how: str = "phones") -> Alignment:
        """Phones (and, with ``how="words"``, words) of int16 ``audio`` without a transcript.

        ``"phones"``: the phone loop's segments; ``"words"``: the general language model's
        words, then forced alignment of them. Raises AlignmentFailed when nothing was heard.
        """
        if how not in RECOGNIZERS:
            raise ValueError(f"how must be one of {RECOGNIZERS}, got {how!r}")
        raw = np.ascontiguousarray(audio, dtype=np.int16).tobytes()
        with self.lock:
            if how == "phones":
                segs, _ = self._phone_loop(raw)
                if not [p for p, _, _ in segs if p not in ("SIL", "+NSN+", "+SPN+")]:
                    raise AlignmentFailed("no speech was recognised")
                segs = [(SIL if p.startswith("+") else p, s, e) for p, s, e in segs]
                return Alignment(tile_phones(segs, duration), [])
            if "lm" not in self._searches:
                self.decoder.add_lm_file("lm", str(self._model_dir / "en-us.lm.bin"))
                self._searches.add("lm")
            self.decoder.activate_search("lm")
            self._decode(raw)
            hyp = self.decoder.hyp()
            words = [_VARIANT.sub("", w) for w in (hyp.hypstr.split() if hyp else [])]
            if not words:
                raise AlignmentFailed("no words were recognised")
            return self._align_retrying(raw, words, duration)


def tile_phones(segs: list[tuple[str, float, float]], duration: float,
                max_close_s: float = 0.03) -> list[tuple[str, float, float]]:
    """Normalise phone names and make ``segs`` tile ``[0, duration]`` with SIL at both ends.

    Consecutive silences merge; interior silences become ``SP``; a gap up to ``max_close_s``
    is closed by moving the boundary to its middle, a longer one is a silence; an overlap is
    cut at its middle; the last segment is stretched or cut to ``duration``.
    """
    out: list[list] = []
    for name, s, e in sorted(segs, key=lambda x: (float(x[1]), float(x[2]))):
        p = normalize_phone(name)
        p = SIL if p in (SIL, SP) else p
        s, e = float(s), float(e)
        if out and s - out[-1][2] > max_close_s:
            _append(out, [SIL, out[-1][2], s])
        elif out and s != out[-1][2]:
            mid = 0.5 * (s + out[-1][2])
            out[-1][2], s = mid, mid
        if e > s or not out:
            _append(out, [p, s, max(e, s)])
    if out and out[0][1] > max_close_s:
        out.insert(0, [SIL, 0.0, out[0][1]])
    if out and out[-1][2] < duration - max_close_s:
        _append(out, [SIL, out[-1][2], duration])   # speech ended early: silence, not stretching
    out = [seg for seg in out if seg[1] < duration]
    if not out:
        raise AlignmentFailed("alignment is empty")
    out[0][1] = 0.0
    out[-1][2] = duration
    if out[0][0] != SIL:
        out.insert(0, [SIL, 0.0, 0.0])
        _steal_edge(out, 0)
    if out[-1][0] != SIL:
        out.append([SIL, duration, duration])
        _steal_edge(out, len(out) - 1)
    for seg in out[1:-1]:
        if seg[0] == SIL:
            seg[0] = SP
    return [(p, round(float(s), 6), round(float(e), 6)) for p, s, e in out]


def _append(out: list[list], seg: list) -> None:
    """Append ``seg``, merging it into the previous segment if both are silence."""
    if out and seg[0] == SIL and out[-1][0] == SIL:
        out[-1][2] = seg[2]
    else:
        out.append(seg)


def _steal_edge(out: list[list], i: int, share: float = 0.3) -> None:
    """Give the edge silence at ``i`` a ``share`` of its neighbouring phone (never zero length)."""
    j = 1 if i == 0 else i - 1
    take = share * (out[j][2] - out[j][1])
    if i == 0:
        out[0][2] = out[1][1] = out[1][1] + take
    else:
        out[i][1] = out[j][2] = out[j][2] - take


