"""eSpeak NG's output -> timed ARPAbet phones: the mnemonic table, stop closures, the tiling.

``EspeakOutput`` is what one synthesis produced (``animeme_formats.espeak`` makes it through
libespeak-ng); :func:`timed_phones` turns it into ``(phone, start_s, end_s)`` segments. Pure
numpy: no library is loaded here.
"""

from __future__ import annotations

import io
import wave
from dataclasses import dataclass

import numpy as np

# eSpeak NG en-us phoneme mnemonics (the names phoneme events carry, stress marks removed)
# -> ARPAbet, the reduced vowels (schwa "@", r-coloured "3", reduced "I2") as AX, AXR, IX
# (``animeme.phones.REDUCED``). Multi-phone mnemonics (r-coloured vowels, syllabic consonants) map to several
# phones that share the mnemonic's duration. An empty tuple is a modifier with no sound of its
# own (";" palatalisation): its time goes to the phone before it. "SIL"/"SP" are pauses.
ESPEAK_TO_ARPABET: dict[str, tuple[str, ...]] = {
    # consonants
    "p": ("P",), "b": ("B",), "t": ("T",), "t#": ("T",), "t2": ("T",), "d": ("D",),
    "d#": ("D",), "k": ("K",), "g": ("G",), "f": ("F",), "v": ("V",), "T": ("TH",),
    "D": ("DH",), "s": ("S",), "z": ("Z",), "S": ("SH",), "Z": ("ZH",), "h": ("HH",),
    "tS": ("CH",), "dZ": ("JH",), "m": ("M",), "n": ("N",), "N": ("NG",), "l": ("L",),
    "l/": ("L",), "r": ("R",), "r-": ("R",), "w": ("W",), "j": ("Y",), "x": ("K",),
    "?": ("T",), "n-": ("AX", "N"), "m-": ("AX", "M"), "@L": ("AX", "L"), "l-": ("AX", "L"),
    "w#": ("W",), "z/": ("Z",), "s/": ("S",),
    # vowels
    "a": ("AE",), "aa": ("AE",), "A:": ("AA",), "A": ("AA",), "0": ("AA",), "V": ("AH",),
    "@": ("AX",), "@-": ("AX",), "@2": ("AX",), "@5": ("AX",), "a#": ("AX",), "a2": ("AX",),
    "3": ("AXR",), "3:": ("ER",), "E": ("EH",), "e": ("EH",), "eI": ("EY",), "I": ("IH",),
    "I2": ("IX",), "I#": ("IX",), "i": ("IY",), "i:": ("IY",), "O:": ("AO",), "O": ("AO",),
    "O2": ("AO",), "oU": ("OW",), "o": ("OW",), "OI": ("OY",), "u:": ("UW",), "u": ("UW",),
    "U": ("UH",), "aI": ("AY",), "aU": ("AW",),
    # r-coloured vowels and triphthongs
    "A@": ("AA", "R"), "e@": ("EH", "R"), "i@": ("IH", "R"), "i@3": ("IH", "R"),
    "O@": ("AO", "R"), "o@": ("AO", "R"), "U@": ("UH", "R"), "aI@": ("AY", "AXR"),
    "aI3": ("AY", "AXR"), "aU@": ("AW", "AXR"),
    # modifiers and pauses
    ";": (), "_": ("SP",), "_:": ("SIL",), "_!": ("SP",), "_^": ("SP",), "_|": ("SP",),
}

_STRESS_MARKS = "'ˈˌ,%="
_PAUSES = ("SIL", "SP")


@dataclass(frozen=True)
class EspeakOutput:
    """What one synthesis produced.

    phonemes : list of (espeak mnemonic, start sample) in order
    words : list of (1-based character position in the text, length, start sample)
    samples : (S,) int16 mono audio
    sample_rate : Hz
    """

    phonemes: list[tuple[str, int]]
    words: list[tuple[int, int, int]]
    samples: np.ndarray
    sample_rate: int

    def wav_bytes(self) -> bytes:
        """The audio as a RIFF WAV file (16-bit PCM mono)."""
        buf = io.BytesIO()
        with wave.open(buf, "wb") as w:
            w.setnchannels(1)
            w.setsampwidth(2)
            w.setframerate(self.sample_rate)
            w.writeframes(self.samples.astype("<i2").tobytes())
        return buf.getvalue()


def pad(out: EspeakOutput, lead_s: float, tail_s: float) -> EspeakOutput:
    """``out`` with silence added before and after (events shifted), for clean SIL edges."""
    lead, tail = int(round(lead_s * out.sample_rate)), int(round(tail_s * out.sample_rate))
    samples = np.concatenate([np.zeros(lead, np.int16), out.samples, np.zeros(tail, np.int16)])
    return EspeakOutput([(n, s + lead) for n, s in out.phonemes],
                        [(p, n, s + lead) for p, n, s in out.words], samples, out.sample_rate)


def to_arpabet(name: str) -> tuple[str, ...]:
    """Map one espeak phoneme mnemonic to ARPAbet phones (``"oU" -> ("OW",)``).

    Stress marks are dropped; an unknown mnemonic falls back to its longest known prefix
    (espeak writes variants as a base name plus a digit or symbol), else to ``("SP",)``.
    """
    key = name.strip(_STRESS_MARKS)
    if key in ESPEAK_TO_ARPABET:
        return ESPEAK_TO_ARPABET[key]
    for cut in range(len(key) - 1, 0, -1):
        if key[:cut] in ESPEAK_TO_ARPABET:
            return ESPEAK_TO_ARPABET[key[:cut]]
    return ("SP",)


_STOPS = frozenset("P B T D K G CH JH".split())
_FRAME_S = 0.005
SILENCE_REL = 0.02  # a frame is closure silence below this share of the utterance's peak RMS
MAX_CLOSURE_S = 0.15
INITIAL_CLOSURE_S = 0.06  # an utterance-initial stop: its closure is indistinguishable from silence
KEEP_PREV = 0.4  # the phone before a stop keeps at least this share of its interval


def closure_onsets(out: EspeakOutput, events: list[tuple[str, int]]) -> list[tuple[str, int]]:
    """Move each stop's start back to the onset of its closure silence.

    eSpeak NG emits a stop's phoneme event at its release: the silent closure (lips shut for
    P/B, tongue up for T/D/K/G) sits at the end of the previous phoneme's interval. Lip sync
    needs the closure inside the stop, so the boundary moves back over the trailing run of
    near-silent 5 ms frames (RMS < 2 % of the utterance's peak), by at most 0.15 s and leaving
    the previous phone at least 40 % of its interval (an utterance-initial stop gets at most
    0.06 s of the leading silence).
    """
    x = out.samples.astype(np.float64)
    hop = max(1, int(round(_FRAME_S * out.sample_rate)))
    n = len(x) // hop
    if n == 0:
        return events
    rms = np.sqrt(np.mean(x[: n * hop].reshape(n, hop) ** 2, axis=1))
    quiet = rms < SILENCE_REL * max(float(rms.max()), 1.0)
    moved = list(events)
    for k in range(len(events)):
        name, start = events[k]
        phones = to_arpabet(name)
        if not phones or phones[0] not in _STOPS:
            continue
        if k == 0:
            floor = max(0, start - int(INITIAL_CLOSURE_S * out.sample_rate))
        else:
            prev_start = moved[k - 1][1]
            floor = max(prev_start + int(KEEP_PREV * (start - prev_start)),
                        start - int(MAX_CLOSURE_S * out.sample_rate))
        f = start // hop  # walk back over quiet frames that end at or before the release
        while f - 1 >= 0 and (f - 1) * hop >= floor and quiet[f - 1]:
            f -= 1
        if f * hop < start - hop:  # at least one whole quiet frame
            moved[k] = (name, f * hop)
    return moved


def timed_phones(out: EspeakOutput) -> list[tuple[str, float, float]]:
    """Phone segments ``(ARPAbet, start_s, end_s)`` tiling ``[0, duration]`` from ``out``.

    Leading audio before the first phoneme is SIL; modifier mnemonics extend the previous phone;
    multi-phone mnemonics split their interval evenly; adjacent pauses merge. Stop closures
    move to their stop (:func:`closure_onsets`).
    """
    sr = float(out.sample_rate)
    total = len(out.samples)
    events = closure_onsets(out, [(n, min(max(s, 0), total)) for n, s in out.phonemes])
    segs: list[list] = []
    if not events or events[0][1] > 0:
        segs.append(["SIL", 0, events[0][1] if events else total])
    for k, (name, start) in enumerate(events):
        end = events[k + 1][1] if k + 1 < len(events) else total
        phones = to_arpabet(name)
        if not phones:
            if segs:
                segs[-1][2] = max(segs[-1][2], end)
            continue
        step = (end - start) / len(phones)
        for j, p in enumerate(phones):
            segs.append([p, start + j * step, start + (j + 1) * step])
    merged: list[list] = []
    for p, s, e in segs:
        if e <= s:
            continue
        if merged and p in _PAUSES and merged[-1][0] in _PAUSES:  # one pause, the longer kind
            merged[-1][0] = "SIL" if "SIL" in (p, merged[-1][0]) else "SP"
            merged[-1][2] = e
            continue
        merged.append([p, s, e])
    return [(p, s / sr, e / sr) for p, s, e in merged]
