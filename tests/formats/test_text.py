"""Text -> timed phones: the eSpeak NG path, its phoneme table, and the dictionary fallback."""

from __future__ import annotations

import io
import wave

import pytest

from animeme.errors import InvalidInput
from animeme.phones import PHONES
from animeme_formats import espeak, text_to_segments
from animeme_formats.lexicon import letter_to_sound, pronounce
from animeme_formats.normalize import PAUSE_LONG, PAUSE_SHORT, normalize_text, number_words
from animeme_formats.text import DEFAULT_DURATIONS, EDGE_SIL_S

needs_espeak = pytest.mark.skipif(not espeak.available(), reason="libespeak-ng1 not installed")
AFRAID = "D OW N T B IY AX F R EY D".split()   # afraid: AH0, the schwa


def _speech(segs):
    return [s.phoneme for s in segs if s.phoneme not in ("SIL", "SP")]


def _assert_tiles(segs):
    assert segs[0].start == 0.0
    for a, b in zip(segs, segs[1:]):
        assert a.end == pytest.approx(b.start) and b.end > b.start


@needs_espeak
def test_espeak_dont_be_afraid():
    r = text_to_segments("Don't be afraid")
    assert r.path == "espeak-ng"
    assert _speech(r.segments) == AFRAID
    assert r.segments[0].phoneme == r.segments[-1].phoneme == "SIL"
    _assert_tiles(r.segments)
    with wave.open(io.BytesIO(r.wav_bytes)) as w:
        assert (w.getnchannels(), w.getsampwidth()) == (1, 2)
        seconds = w.getnframes() / w.getframerate()
    assert seconds == pytest.approx(r.segments[-1].end, abs=1e-3)
    assert 0.8 < seconds < 2.5
    assert r.segments[0].end >= EDGE_SIL_S[0] - espeak.INITIAL_CLOSURE_S  # a real leading SIL


@needs_espeak
def test_espeak_punctuation_gives_pauses_and_numbers_are_read():
    r = text_to_segments("Wait, 21 cats. Dr. Who!")
    labels = [s.phoneme for s in r.segments]
    assert "SP" in labels or labels.count("SIL") > 2
    assert r.tokens == ["wait", PAUSE_SHORT, "twenty", "one", "cats", PAUSE_LONG, "doctor", "who",
                        PAUSE_LONG]
    assert "W" in labels and "UW" in labels


@needs_espeak
def test_stop_closures_belong_to_the_stop():
    """eSpeak puts a stop's event at its release; the silent closure before it is the stop's."""
    import numpy as np

    r = text_to_segments("Don't be a baby, Bob.")
    with wave.open(io.BytesIO(r.wav_bytes)) as w:
        sr, x = w.getframerate(), np.frombuffer(w.readframes(w.getnframes()), np.int16)
    peak = np.abs(x).max()
    inner = [s for s in r.segments[1:] if s.phoneme in ("B", "P")]
    assert len(inner) == 5  # be, baby, Bob
    for s in inner:  # the lips are shut (silence or voice bar) as the stop begins
        a = int(s.start * sr)
        assert np.abs(x[a: a + int(0.02 * sr)]).max() < 0.35 * peak, s
        assert s.end - s.start >= 0.04, s


def test_table_maps_to_the_phone_set():
    for name, phones in espeak.ESPEAK_TO_ARPABET.items():
        assert set(phones) <= set(PHONES), name
    assert espeak.to_arpabet("'oU") == ("OW",)
    assert espeak.to_arpabet("A@") == ("AA", "R")
    assert espeak.to_arpabet(";") == ()
    assert espeak.to_arpabet("t#") == ("T",)


@needs_espeak
def test_table_covers_every_mnemonic_espeak_emits_for_english():
    text = ("The quick brown fox jumps over the lazy dog. Measure the thin pleasure of a "
            "charming judge; why is your hour here near poor air? Boy, the singer ought to "
            "fly far, wolf, and curious bird, tired fire, our cure, nation, button, little.")
    out = espeak.synthesize_speech(text)
    names = {n.strip("'ˈˌ,%=") for n, _ in out.phonemes}
    assert names <= set(espeak.ESPEAK_TO_ARPABET), names - set(espeak.ESPEAK_TO_ARPABET)


def test_fallback_with_espeak_hidden(monkeypatch, points_model):
    hidden = espeak._Espeak()
    monkeypatch.setattr(espeak, "_ENGINE", hidden)
    monkeypatch.setattr(espeak, "LIBRARY_NAMES", ("libespeak-ng-hidden.so.9",))
    monkeypatch.setattr(espeak.ctypes.util, "find_library", lambda name: None)
    assert not espeak.available()
    with pytest.raises(InvalidInput, match="`engine` 'espeak-ng' is not installed"):
        text_to_segments("hi", engine="espeak-ng")
    r = text_to_segments("Don't be afraid", points_model)
    assert r.path == "cmudict" and r.wav_bytes is None
    assert _speech(r.segments) == AFRAID
    _assert_tiles(r.segments)
    durations = points_model.durations
    for s in r.segments[1:-1]:
        mean, _, count = durations.get(s.phoneme, (DEFAULT_DURATIONS[s.phoneme], 0, 1))
        assert s.end - s.start == pytest.approx(mean if count else DEFAULT_DURATIONS[s.phoneme])


def test_fallback_without_a_model_uses_generic_durations():
    r = text_to_segments("Hello, zorblat!", engine="cmudict")
    assert r.oov == ["zorblat"]
    labels = [s.phoneme for s in r.segments]
    assert labels[:5] == ["SIL", "HH", "AX", "L", "OW"] and "SP" in labels
    assert labels[-1] == "SIL"
    assert r.segments[1].end - r.segments[1].start == pytest.approx(DEFAULT_DURATIONS["HH"])


def test_letter_to_sound_gives_phones_of_the_set():
    for word in ["zorblat", "kubernetes", "qwxz", "ae", "chthonic"]:
        phones = letter_to_sound(word)
        assert phones and set(phones) <= set(PHONES)
    assert pronounce("gpt")[0] == ["JH", "IY", "P", "IY", "T", "IY"]
    assert pronounce("lee's") == (["L", "IY", "Z"], True)


@pytest.mark.parametrize("text,tokens", [
    ("I have 3 cats.", ["i", "have", "three", "cats", PAUSE_LONG]),
    ("It's $5.50", ["it's", "five", "dollars", "fifty", "cents"]),
    ("at 10:05", ["at", "ten", "oh", "five"]),
    ("the 21st", ["the", "twenty", "first"]),
    ("1,200,000", ["one", "million", "two", "hundred", "thousand"]),
    ("3.14", ["three", "point", "one", "four"]),
    ("in 1999 and 2005, 1905, 1900, 2024", ["in", "nineteen", "ninety", "nine", "and", "two",
     "thousand", "five", PAUSE_SHORT, "nineteen", "oh", "five", PAUSE_SHORT, "nineteen", "hundred",
     PAUSE_SHORT, "twenty", "twenty", "four"]),
    ("1,999 or 3000", ["one", "thousand", "nine", "hundred", "ninety", "nine", "or", "three",
     "thousand"]),
    ("Mr. Smith vs. Dr. No", ["mister", "smith", "versus", "doctor", "no"]),
    ("No. 7 in the U.S.", ["number", "seven", "in", "the", "u", "s"]),
    ("salt & pepper; 50%", ["salt", "and", "pepper", PAUSE_SHORT, "fifty", "percent"]),
    ("Wait... what?!", ["wait", PAUSE_LONG, "what", PAUSE_LONG]),
    ("Café, don’t", ["cafe", PAUSE_SHORT, "don't"]),
])
def test_normalize_text(text, tokens):
    assert normalize_text(text) == tokens


def test_number_words():
    assert number_words(0) == ["zero"]
    assert number_words(1042) == ["one", "thousand", "forty", "two"]
    assert number_words(2_000_000_017) == ["two", "billion", "seventeen"]


@pytest.mark.parametrize("text,match", [
    ("", "no words"), ("?!...", "no words"), ("a" * 6000, "at most 5000"), (42, "must be a string"),
])
def test_bad_text(text, match):
    with pytest.raises(InvalidInput, match=match):
        text_to_segments(text, engine="cmudict")


def test_unknown_engine():
    with pytest.raises(InvalidInput, match="`engine` 'festival' is unknown"):
        text_to_segments("hi", engine="festival")


@needs_espeak
def test_espeak_word_timings_follow_the_phones():
    r = text_to_segments("Don't be afraid, 21 cats.")
    assert [w for w, _, _ in r.words] == ["don't", "be", "afraid", "twenty", "one", "cats"]
    starts = [s.start for s in r.segments]
    for (_, a, b), (_, c, _) in zip(r.words, r.words[1:]):
        assert a < b <= c and a in starts
    assert r.summary()["words"][0]["word"] == "don't"


@needs_espeak
def test_espeak_rate_and_voice():
    slow = text_to_segments("Don't be afraid", rate=100).segments[-1].end
    fast = text_to_segments("Don't be afraid", rate=300).segments[-1].end
    assert slow > fast
    assert _speech(text_to_segments("Don't be afraid").segments) == AFRAID  # rate reset
    with pytest.raises(InvalidInput, match="`rate` must be 80-450"):
        text_to_segments("hi", rate=1000)
    with pytest.raises(InvalidInput, match="`voice` 'xx-nowhere' is not an espeak-ng voice"):
        text_to_segments("hi", voice="xx-nowhere")


def test_dictionary_word_timings():
    r = text_to_segments("Don't be afraid", engine="cmudict")
    assert [w for w, _, _ in r.words] == ["don't", "be", "afraid"]
    assert r.words[0][1] == r.segments[1].start and r.words[-1][2] == r.segments[-2].end


def test_warm_names_the_path_auto_takes():
    from animeme_formats import warm

    assert warm() == ("espeak-ng" if espeak.available() else "cmudict")


def test_phones_the_model_lacks_are_kept_for_synthesis_to_stand_in(points_model):
    import dataclasses as dc

    class GridLike:  # a model whose corpus never said ER HH NG OY SH UH ZH
        phones = tuple(p for p in points_model.phones if p not in {"ER", "HH", "NG", "OY", "SH", "UH", "ZH"})
        durations = points_model.durations

    r = text_to_segments("She would hear her singing", GridLike(), engine="cmudict")
    labels = {s.phoneme for s in r.segments}
    # the timings keep the phones asked (synthesis stands them in and says so per phone)
    assert {"SH", "NG", "HH", "ER"} <= labels
    assert "substitutions" not in r.summary()        # synthesis names them, once
    assert dc.is_dataclass(r)


LONG_TEXTS = {
    "pangram": "The quick brown fox jumps over the lazy dog while seven wizards quietly hex a "
               "jovial bard. ",
    "grid": "bin blue at f two now. place green by d seven soon. ",
    "long words": "internationalization telecommunications extraordinarily responsibilities. ",
    "short words": "to be or not to be, that is it. I am a man. go on, do it. ",
    "acronyms": "NASA FBI CIA USA IBM. ",
    "garbage": "a" * 400 + " ",
}


@pytest.mark.parametrize("name", sorted(LONG_TEXTS))
def test_min_duration_is_a_lower_bound(name, points_model):
    from animeme_formats.text import min_duration_s

    text = LONG_TEXTS[name] * 3
    engines = ["cmudict"] + (["espeak-ng"] if espeak.available() else [])
    for engine in engines:
        spoken = text_to_segments(text, points_model, engine=engine).segments[-1].end
        assert min_duration_s(text) <= spoken, (engine, min_duration_s(text), spoken)
    # and it is not vacuous: within a factor of 3 of the slowest path
    assert min_duration_s(text) * 3 > spoken or name in ("garbage", "acronyms")


def test_min_duration_refuses_5000_characters_cheaply():
    import time

    from animeme_formats.text import min_duration_s

    text = (LONG_TEXTS["pangram"] * 60)[:5000]
    t0 = time.perf_counter()
    least = min_duration_s(text)
    assert least > 120  # the service's default max_duration_s
    print(f"min_duration_s of 5,000 characters: {1e3 * (time.perf_counter() - t0):.2f} ms")


def test_a_long_digit_run_is_read_digit_by_digit_and_bounded():
    """A number longer than MAX_CARDINAL_DIGITS is read digit by digit (Python's int() refuses
    4,300 digits: the API fuzz test's 4,999 zeros were a 500), and the bound counts its words,
    so 5,000 digits are refused before any TTS."""
    from animeme_formats.normalize import MAX_CARDINAL_DIGITS, normalize_text
    from animeme_formats.text import min_duration_s

    digits = "31415926535897932384"
    assert len(digits) > MAX_CARDINAL_DIGITS
    assert normalize_text(f"call {digits} now") == ["call", "three", "one", "four", "one", "five",
                                                    "nine", "two", "six", "five", "three", "five",
                                                    "eight", "nine", "seven", "nine", "three",
                                                    "two", "three", "eight", "four", "now"]
    assert normalize_text("$" + "9" * 5000)[-1] == "dollars" and len(normalize_text("7" * 5000 + "th")) == 5000
    assert normalize_text("1042") == ["one", "thousand", "forty", "two"]     # cardinals as before
    assert min_duration_s("0" * 4999) > 120                                   # refused at once
    if espeak.available():
        spoken = text_to_segments(f"call {digits} now").segments[-1].end
        assert min_duration_s(f"call {digits} now") <= spoken


def test_priority_lock_hands_over_smallest_first():
    import threading
    import time

    lock = espeak._PriorityLock()
    order: list[int] = []
    lock.acquire()
    threads = [threading.Thread(target=lambda p=p: (lock.acquire(p), order.append(p), lock.release()))
               for p in (3, 1, 2)]
    for t in threads:
        t.start()
    while len(lock._waiters) < 3:
        time.sleep(0.001)
    lock.release()
    for t in threads:
        t.join(5)
    assert order == [1, 2, 3]
    with lock:  # a plain lock again once free
        assert lock._held
    assert not lock._held


@needs_espeak
def test_a_short_text_does_not_wait_for_a_long_one():
    """The lock is released between sentence chunks and handed to the earliest expected
    finish: 'hello world' sent while 3,000 characters are being spoken waits for about one
    chunk, not for the rest of the long text (which a plain lock made it do)."""
    import threading
    import time

    long_text = (LONG_TEXTS["pangram"] * 40)[:3000]
    spoken = espeak.synthesize_speech
    t_long: list[float] = []

    def speak_long() -> None:
        t0 = time.perf_counter()
        spoken(long_text)  # the library's time for the whole text, for scale
        t_long.append(time.perf_counter() - t0)
        text_to_segments(long_text, engine="espeak-ng")

    t = threading.Thread(target=speak_long)
    t.start()
    while not t_long:
        time.sleep(0.001)
    espeak._ENGINE._chunks = []
    while not espeak._ENGINE._chunks:  # the long text is being spoken (audio arrives)
        time.sleep(0.0005)
    t0 = time.perf_counter()
    r = text_to_segments("hello world", engine="espeak-ng")
    waited = time.perf_counter() - t0
    t.join(60)
    assert [w for w, _, _ in r.words] == ["hello", "world"]
    assert waited < 0.35 * t_long[0], (waited, t_long[0])


@needs_espeak
def test_chunked_speech_keeps_word_positions():
    text = (LONG_TEXTS["pangram"] + "Bin blue at F two now, please. ") * 8   # ~1,000 chars
    r = text_to_segments(text, engine="espeak-ng")
    words = [w for w, _, _ in r.words]
    assert words[:4] == ["the", "quick", "brown", "fox"] and words[-3:] == ["two", "now", "please"]
    assert words.count("wizards") == 8 and len(r.words) >= 170
    assert all(a[2] <= b[1] + 1e-6 for a, b in zip(r.words, r.words[1:]))  # in time order
    _assert_tiles(r.segments)


@needs_espeak
def test_identical_requests_give_identical_timings():
    # eSpeak NG's pitch flutter carried its phase from one synthesis to the next and moved
    # phone starts by 5-15 ms; the steady variant makes the same text give the same events
    texts = ["Don't be afraid of the boat, my friend.", "Place blue at B nine now.",
             "Don't be afraid of the boat, my friend."]
    first = [text_to_segments(t) for t in texts]
    again = [text_to_segments(t) for t in texts]
    for a, b in zip(first + first[:1], again + first[2:]):
        assert [(s.phoneme, s.start, s.end) for s in a.segments] == \
               [(s.phoneme, s.start, s.end) for s in b.segments]
        assert len(a.wav_bytes) == len(b.wav_bytes)      # (fricative noise is random)


def test_steady_data_root_adds_one_variant_to_the_system_data(tmp_path):
    from animeme_formats.espeak_voice import STEADY_VARIANT, steady_data_root, steady_voice

    system = tmp_path / "sys" / "espeak-ng-data"
    (system / "voices" / "!v").mkdir(parents=True)
    (system / "voices" / "!v" / "Andy").write_text("flutter 0\n")
    (system / "lang").mkdir()
    (system / "phontab").write_bytes(b"x")
    root = steady_data_root(str(system), where=tmp_path / "cache")
    data = tmp_path / "cache" / root.rsplit("/", 1)[-1] / "espeak-ng-data"
    assert (data / "phontab").resolve() == (system / "phontab").resolve()
    assert (data / "voices" / "!v" / "Andy").is_symlink()
    assert "flutter 0" in (data / "voices" / "!v" / STEADY_VARIANT).read_text()
    assert not list(system.rglob(STEADY_VARIANT))                # the system data is untouched
    assert steady_data_root(str(system), where=tmp_path / "cache") == root
    assert steady_voice("en-us") == f"en-us+{STEADY_VARIANT}" and steady_voice("en+Andy") == "en+Andy"
