"""Phone alignment of an utterance's audio against its transcript with pocketsphinx.

Two passes on one reused ``pocketsphinx.Decoder`` (16 kHz, the en-us model and CMU dictionary
shipped in the wheel):

1. a JSGF grammar of exactly the transcript's words picks each word's pronunciation variant
   (``a`` is ``a(2)`` EY when spoken as a letter name; the FSG search tries every variant and
   optional silences between words);
2. ``set_align_text`` with those variants, then ``set_alignment`` and a second decode, gives
   phone segments on pocketsphinx's 10 ms frames.

The result is ARPAbet without stress (``animeme.phones.normalize_phone``), ``SIL`` at both ends,
interior pauses as ``SP``, segments tiling ``[0, duration]`` exactly. Given word alignments (GRID's
``.align``) are the cross-check: ``word_boundary_disagreement`` is the mean absolute difference
of word starts and ends, and an utterance whose disagreement exceeds a bound is rejected by the
caller (``ingest``) rather than trusted.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from animeme.errors import CaptureError
from animeme.phones import SIL, SP, normalize_phone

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


def read_audio(path: str | os.PathLike, rate: int = SAMPLE_RATE, start_at: float | None = None) -> np.ndarray:
    """Decode the first audio stream of ``path`` (mp4, wav, ...) to mono int16 at ``rate`` Hz.

    With ``start_at`` (seconds on the container's timeline, e.g. the first video frame's
    time) the samples are trimmed or zero-padded so that sample 0 is at ``start_at``: then
    alignment times are video times even when the two streams start apart.
    """
    import av

    try:
        container = av.open(str(path))
    except (av.error.FFmpegError, OSError) as exc:
        raise CaptureError(f"cannot open {path}: {exc}") from exc
    with container:
        if not container.streams.audio:
            raise CaptureError(f"{path} has no audio stream")
        resampler = av.AudioResampler(format="s16", layout="mono", rate=rate)
        chunks, first_time = [], None
        for frame in container.decode(container.streams.audio[0]):
            if first_time is None and frame.time is not None:
                first_time = float(frame.time)
            chunks.extend(g.to_ndarray().reshape(-1) for g in resampler.resample(frame))
        chunks.extend(g.to_ndarray().reshape(-1) for g in resampler.resample(None))
    if not chunks:
        raise CaptureError(f"{path}: audio stream decoded to no samples")
    x = np.concatenate(chunks).astype(np.int16)
    if start_at is not None and first_time is not None:
        shift = int(round((first_time - start_at) * rate))
        x = np.concatenate([np.zeros(shift, np.int16), x]) if shift > 0 else x[-shift:]
    return x


def normalize_words(transcript: str) -> list[str]:
    """Lower-case dictionary words of ``transcript``: punctuation other than apostrophes dropped."""
    return re.sub(r"[^a-z0-9' ]+", " ", transcript.lower()).split()


def read_grid_align(path: str | os.PathLike) -> list[tuple[str, float, float]]:
    """GRID ``.align`` lines ``start end word`` (1/25000 s) -> ``[(word, start_s, end_s)]``."""
    out = []
    for line in Path(path).read_text().splitlines():
        parts = line.split()
        if len(parts) == 3:
            out.append((parts[2], int(parts[0]) / 25000.0, int(parts[1]) / 25000.0))
    return out


class PhoneAligner:
    """Forced aligner holding one pocketsphinx Decoder (creating one takes ~0.3 s)."""

    def __init__(self) -> None:
        from pocketsphinx import Decoder

        # bestpath off: with it, the word pass can end in a fake one-frame </s> that the
        # phone pass cannot fit ("Failed to reach final state", cmusphinx/pocketsphinx#339);
        # with it on, 4 of 100 GRID clips failed here, with it off none did.
        self.decoder = Decoder(samprate=SAMPLE_RATE, loglevel="FATAL", bestpath=False)

    def _decode(self, raw: bytes) -> None:
        d = self.decoder
        d.start_utt()
        d.process_raw(raw, full_utt=True)
        d.end_utt()

    def _missing(self, words: list[str]) -> list[str]:
        return [w for w in words if self.decoder.lookup_word(w) is None]

    def _variants(self, words: list[str], raw: bytes) -> list[str]:
        """Pronunciation variant per word from a grammar decode; base forms if it fails."""
        grammar = "#JSGF V1.0; grammar utt; public <utt> = " + " ".join(words) + ";"
        try:
            self.decoder.add_jsgf_string("utt", grammar)
            self.decoder.activate_search("utt")
            self._decode(raw)
            got = [s.word for s in self.decoder.seg() if not _is_filler(s.word)]
        except RuntimeError:
            return words
        if [_VARIANT.sub("", w) for w in got] != words:
            return words
        return got

    def align(self, audio: np.ndarray, transcript: str, duration: float) -> Alignment:
        """Align int16 ``audio`` (16 kHz) to ``transcript``; phones tile ``[0, duration]``.

        Raises AlignmentFailed with the reason (unknown word, no alignment, empty result).
        """
        words = normalize_words(transcript)
        if not words:
            raise AlignmentFailed("empty transcript")
        missing = self._missing(words)
        if missing:
            raise AlignmentFailed(f"word not in the pronouncing dictionary: {' '.join(missing)}")
        raw = np.ascontiguousarray(audio, dtype=np.int16).tobytes()
        prons = self._variants(words, raw)
        try:
            self.decoder.set_align_text(" ".join(prons))
            self._decode(raw)
            self.decoder.set_alignment()
            self._decode(raw)
            alignment = self.decoder.get_alignment()
        except RuntimeError as exc:
            raise AlignmentFailed(f"pocketsphinx alignment failed: {exc}") from exc
        if alignment is None:
            raise AlignmentFailed("pocketsphinx gave no alignment")
        phones, out_words = [], []
        # Iterate while `alignment` is alive: its entries point into it (a copied list of
        # entries outliving the Alignment segfaults).
        for w in alignment:
            name = _VARIANT.sub("", w.name)
            segs = [(p.name, p.start * FRAME_S, (p.start + p.duration) * FRAME_S) for p in w]
            if not _is_filler(name) and segs:
                out_words.append((name, segs[0][1], segs[-1][2]))
            phones.extend(segs)
        if len(out_words) != len(words):
            raise AlignmentFailed(
                f"pocketsphinx aligned {len(out_words)} of {len(words)} words")
        return Alignment(tile_phones(phones, duration), out_words, prons)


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


def word_boundary_disagreement(ours: list[tuple[str, float, float]],
                               given: list[tuple[str, float, float]]) -> float | None:
    """Mean |difference| in seconds of word starts and ends between ``ours`` and ``given``.

    Silence entries (``sil``, ``sp``) of ``given`` are ignored; returns None when the word
    sequences differ (then they cannot be compared boundary by boundary).
    """
    g = [(w.lower(), s, e) for w, s, e in given if w.lower() not in ("sil", "sp", "<sil>")]
    if [w for w, _, _ in ours] != [w for w, _, _ in g]:
        return None
    if not g:
        return None
    d = [abs(a[1] - b[1]) for a, b in zip(ours, g)] + [abs(a[2] - b[2]) for a, b in zip(ours, g)]
    return float(np.mean(d))


def snap_to_words(phones: list[tuple[str, float, float]], ours: list[tuple[str, float, float]],
                  given: list[tuple[str, float, float]], duration: float) -> list[tuple[str, float, float]] | None:
    """Move each word's phones onto the given word boundaries (linear map per word).

    The phone sequence inside a word stays pocketsphinx's; the word's start and end become
    the given alignment's, and what lies between given words becomes a pause. Returns None
    when the word sequences differ.
    """
    g = [(w.lower(), s, e) for w, s, e in given if w.lower() not in ("sil", "sp", "<sil>")]
    if [w for w, _, _ in ours] != [w for w, _, _ in g]:
        return None
    out: list[tuple[str, float, float]] = []
    for (_, a, b), (_, s, e) in zip(ours, g):
        scale = (e - s) / (b - a) if b > a else 0.0
        inside = [(p, ps, pe) for p, ps, pe in phones if ps >= a - 1e-6 and pe <= b + 1e-6
                  and p not in (SIL, SP)]
        out.extend((p, s + (ps - a) * scale, s + (pe - a) * scale) for p, ps, pe in inside)
    return tile_phones(out, duration, max_close_s=0.0)
