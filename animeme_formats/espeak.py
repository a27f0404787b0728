"""Text -> speech + phoneme events through libespeak-ng (ctypes); the events -> timed ARPAbet
phones are ``animeme_formats.espeak_phones`` (its names are importable from here too).

The ``espeak-ng`` command prints phonemes but no timings; the library, initialised with
``espeakINITIALIZE_PHONEME_EVENTS`` in synchronous mode, hands every audio buffer to a callback
together with ``espeakEVENT_PHONEME`` events that carry the phoneme's start as a sample index.
A phoneme lasts until the next phoneme event; the last one until the end of the audio.

The library keeps global state, so one process-wide lock serialises synthesis; the library is
initialised once, on first use. The lock is handed over in order of each request's
``priority`` (its arrival time plus its expected cost: shortest expected finish first), and
long texts are spoken in sentence chunks of about ``CHUNK_CHARS`` (:func:`speak_chunked`),
so a short request waits for at most one chunk of a long one, never for the whole text.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import heapq
import itertools
import threading
import time

import numpy as np

from animeme.errors import AnimemeError, InvalidInput
from animeme_formats.espeak_voice import steady_data_root, steady_voice
from animeme_formats.espeak_phones import (
    ESPEAK_TO_ARPABET,
    INITIAL_CLOSURE_S,
    KEEP_PREV,
    MAX_CLOSURE_S,
    SILENCE_REL,
    EspeakOutput,
    closure_onsets,
    pad,
    timed_phones,
    to_arpabet,
)

__all__ = ["CHUNK_CHARS", "COST_S_PER_CHAR", "ESPEAK_TO_ARPABET", "INITIAL_CLOSURE_S", "KEEP_PREV",
           "LIBRARY_NAMES", "MAX_CLOSURE_S", "RATE_NORMAL", "SILENCE_REL", "EspeakOutput",
           "EspeakUnavailable", "available", "closure_onsets", "pad", "speak_chunked",
           "synthesize_speech", "timed_phones", "to_arpabet"]

# speak_lib.h constants (API revision 12).
_AUDIO_OUTPUT_SYNCHRONOUS = 2
_INITIALIZE_PHONEME_EVENTS = 0x0001
_INITIALIZE_DONT_EXIT = 0x8000
_POS_CHARACTER = 1
_CHARS_UTF8 = 1
_EVENT_LIST_TERMINATED = 0
_EVENT_WORD = 1
_EVENT_PHONEME = 7
_PARAM_RATE = 1
RATE_NORMAL = 175  # espeakRATE_NORMAL, words per minute

LIBRARY_NAMES = ("libespeak-ng.so.1", "libespeak-ng.so")


class EspeakUnavailable(AnimemeError):
    """libespeak-ng cannot be loaded or initialised (the fallback path is used instead)."""


class _EventId(ctypes.Union):
    _fields_ = [("number", ctypes.c_int), ("name", ctypes.c_char_p), ("string", ctypes.c_char * 8)]


class _Event(ctypes.Structure):
    _fields_ = [
        ("type", ctypes.c_int),
        ("unique_identifier", ctypes.c_uint),
        ("text_position", ctypes.c_int),
        ("length", ctypes.c_int),
        ("audio_position", ctypes.c_int),
        ("sample", ctypes.c_int),
        ("user_data", ctypes.c_void_p),
        ("id", _EventId),
    ]


_CALLBACK = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.POINTER(ctypes.c_short), ctypes.c_int,
                             ctypes.POINTER(_Event))



CHUNK_CHARS = 250       # sentences are grouped into chunks of about this many characters
COST_S_PER_CHAR = 1e-4  # eSpeak NG's time per character on the 2-core VM (450 ms for 5,000)


class _PriorityLock:
    """A lock handed to the waiter with the smallest priority (ties: first come).

    ``with lock:`` (priority: now) works as a plain lock; ``lock.hold(priority)`` queues.
    """

    def __init__(self) -> None:
        self._mutex = threading.Lock()
        self._held = False
        self._waiters: list[tuple[float, int, threading.Event]] = []
        self._seq = itertools.count()

    def acquire(self, priority: float | None = None) -> None:
        with self._mutex:
            if not self._held and not self._waiters:
                self._held = True
                return
            me = threading.Event()
            heapq.heappush(self._waiters, (time.monotonic() if priority is None else priority,
                                           next(self._seq), me))
        me.wait()  # release() hands the lock over by setting this event

    def release(self) -> None:
        with self._mutex:
            if self._waiters:
                heapq.heappop(self._waiters)[2].set()  # stays held, by the next owner
            else:
                self._held = False

    def hold(self, priority: float | None = None) -> "_Held":
        return _Held(self, priority)

    def __enter__(self) -> None:
        self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


class _Held:
    def __init__(self, lock: _PriorityLock, priority: float | None) -> None:
        self.lock, self.priority = lock, priority

    def __enter__(self) -> None:
        self.lock.acquire(self.priority)

    def __exit__(self, *exc: object) -> None:
        self.lock.release()


class _Espeak:
    """The process-wide library handle (initialised once, used under a lock)."""

    def __init__(self) -> None:
        self.lock = _PriorityLock()
        self.lib: ctypes.CDLL | None = None
        self.sample_rate = 0
        self._chunks: list[bytes] = []
        self._phonemes: list[tuple[str, int]] = []
        self._words: list[tuple[int, int, int]] = []
        self._callback = _CALLBACK(self._on_synth)  # kept alive as long as the library is

    def load(self) -> ctypes.CDLL:
        if self.lib is not None:
            return self.lib
        lib = None
        for name in (*LIBRARY_NAMES, ctypes.util.find_library("espeak-ng")):
            if not name:
                continue
            try:
                lib = ctypes.CDLL(name)
                break
            except OSError:
                continue
        if lib is None:
            raise EspeakUnavailable("libespeak-ng is not installed (Debian: apt-get install libespeak-ng1 espeak-ng)")
        lib.espeak_Initialize.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_char_p, ctypes.c_int]
        lib.espeak_SetSynthCallback.argtypes = [_CALLBACK]
        lib.espeak_SetVoiceByName.argtypes = [ctypes.c_char_p]
        lib.espeak_SetParameter.argtypes = [ctypes.c_int, ctypes.c_int, ctypes.c_int]
        lib.espeak_Synth.argtypes = [ctypes.c_char_p, ctypes.c_size_t, ctypes.c_uint, ctypes.c_int,
                                     ctypes.c_uint, ctypes.c_uint, ctypes.c_void_p, ctypes.c_void_p]
        rate = lib.espeak_Initialize(_AUDIO_OUTPUT_SYNCHRONOUS, 0, self._data_root(lib),
                                     _INITIALIZE_PHONEME_EVENTS | _INITIALIZE_DONT_EXIT)
        if rate <= 0:
            raise EspeakUnavailable("espeak_Initialize failed (is espeak-ng-data installed?)")
        lib.espeak_SetSynthCallback(self._callback)
        self.lib, self.sample_rate = lib, rate
        return lib

    @staticmethod
    def _data_root(lib: ctypes.CDLL) -> bytes | None:
        """The data directory with the steady voice variant (``espeak_voice``), built next
        to the library's default one; None (the default, flutter and all) if it cannot be."""
        lib.espeak_ng_InitializePath.argtypes = [ctypes.c_char_p]
        lib.espeak_Info.argtypes = [ctypes.POINTER(ctypes.c_char_p)]
        lib.espeak_Info.restype = ctypes.c_char_p
        lib.espeak_ng_InitializePath(None)
        path = ctypes.c_char_p()
        lib.espeak_Info(ctypes.byref(path))
        try:
            return steady_data_root(path.value.decode()).encode() if path.value else None
        except OSError:
            return None

    def _on_synth(self, wav, n: int, events) -> int:
        if wav and n > 0:
            self._chunks.append(ctypes.string_at(wav, 2 * n))
        i = 0
        while events[i].type != _EVENT_LIST_TERMINATED:
            ev = events[i]
            if ev.type == _EVENT_PHONEME:
                name = bytes(ev.id.string).split(b"\0", 1)[0].decode("utf-8", "replace")
                self._phonemes.append((name, ev.sample))
            elif ev.type == _EVENT_WORD:
                self._words.append((ev.text_position, ev.length, ev.sample))
            i += 1
        return 0

    def synth(self, text: str, voice: str, rate_wpm: int,
              priority: float | None = None) -> EspeakOutput:
        with self.lock.hold(priority):
            lib = self.load()
            if lib.espeak_SetVoiceByName(steady_voice(voice).encode()) != 0:
                raise InvalidInput(f"`voice` {voice!r} is not an espeak-ng voice (e.g. en-us, en-gb)")
            # the library keeps parameters between calls: set the rate every time
            lib.espeak_SetParameter(_PARAM_RATE, int(rate_wpm), 0)
            self._chunks, self._phonemes, self._words = [], [], []
            data = text.encode("utf-8")
            err = lib.espeak_Synth(data, len(data) + 1, 0, _POS_CHARACTER, 0, _CHARS_UTF8, None, None)
            if err != 0:
                raise EspeakUnavailable(f"espeak_Synth failed with code {err}")
            lib.espeak_Synchronize()
            samples = np.frombuffer(b"".join(self._chunks), dtype=np.int16).copy()
            return EspeakOutput(list(self._phonemes), list(self._words), samples, self.sample_rate)


_ENGINE = _Espeak()


def available() -> bool:
    """Whether libespeak-ng can be loaded and initialised here."""
    try:
        with _ENGINE.lock:
            _ENGINE.load()
        return True
    except EspeakUnavailable:
        return False


def synthesize_speech(text: str, *, voice: str = "en-us", rate_wpm: int = RATE_NORMAL,
                      priority: float | None = None) -> EspeakOutput:
    """Speak ``text`` with eSpeak NG; return the audio and the phoneme events.

    ``rate_wpm`` is the speaking rate in words per minute (80-450); ``priority`` orders the
    wait for the library (smaller first; default: now). Raises EspeakUnavailable when the
    library is missing, InvalidInput for an unknown voice or a rate out of range.
    """
    if isinstance(rate_wpm, bool) or not isinstance(rate_wpm, (int, float)) or not 80 <= rate_wpm <= 450:
        raise InvalidInput(f"`rate` must be 80-450 words per minute, got {rate_wpm!r}")
    if not isinstance(voice, str) or not voice.replace("-", "").replace("+", "").isalnum():
        raise InvalidInput(f"`voice` must be an espeak-ng voice name such as 'en-us', got {voice!r}")
    return _ENGINE.synth(text, voice, int(rate_wpm), priority)


def speak_chunked(sentences: list[str], *, voice: str = "en-us",
                  rate_wpm: int = RATE_NORMAL) -> EspeakOutput:
    """Speak ``" ".join(sentences)`` as chunks of whole sentences (about ``CHUNK_CHARS``
    each), the library released between chunks; one output, as if spoken at once (word
    positions refer to the joined text, samples and events run on).

    All chunks wait with the same priority: the request's arrival plus its expected cost.
    """
    text = " ".join(sentences)
    priority = time.monotonic() + COST_S_PER_CHAR * len(text)
    chunks: list[str] = []
    for sent in sentences:
        if chunks and len(chunks[-1]) + 1 + len(sent) <= CHUNK_CHARS:
            chunks[-1] += " " + sent
        else:
            chunks.append(sent)
    outs, offset = [], 0
    for chunk in chunks:
        outs.append((offset, synthesize_speech(chunk, voice=voice, rate_wpm=rate_wpm,
                                               priority=priority)))
        offset += len(chunk) + 1
    return _concat(outs)


def _concat(outs: list[tuple[int, EspeakOutput]]) -> EspeakOutput:
    """One output from (character offset, output) pieces spoken one after the other."""
    if len(outs) == 1:
        return outs[0][1]
    phonemes, words, start = [], [], 0
    for offset, o in outs:
        phonemes += [(n, s + start) for n, s in o.phonemes]
        words += [(p + offset, n, s + start) for p, n, s in o.words]
        start += len(o.samples)
    samples = np.concatenate([o.samples for _, o in outs])
    return EspeakOutput(phonemes, words, samples, outs[0][1].sample_rate)

