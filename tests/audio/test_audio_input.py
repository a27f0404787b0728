"""Recorded voice lines -> timed phones (``animeme_formats.audio``) on real held-out speech."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.errors import SilentAudio, TranscriptMismatch, UndecodableAudio
from tests.audio.conftest import encode, wav

pytestmark = pytest.mark.capture


@pytest.fixture(scope="module")
def reference(clip):
    """The clip's alignment from its own video (the capture's reading of it)."""
    from animeme_formats.audio import audio_to_segments

    _, video, _, text = clip
    return audio_to_segments(video, transcript=text)


FORMATS = {  # name -> (container, rate of the file, channels)
    "wav-16k": ("wav", 16000, 1), "wav-stereo-44k1": ("wav", 44100, 2), "flac": ("flac", 16000, 1),
    "mp3-44k1": ("mp3", 44100, 1), "ogg-opus": ("ogg", 48000, 1)}


@pytest.mark.parametrize("name", sorted(FORMATS))
def test_each_format_aligns_like_the_video(name, clip, reference):
    """WAV, stereo 44.1 kHz WAV, FLAC, MP3 and OGG/Opus of the same line give the same words,
    within 30 ms of the video's own alignment inside the line. At its two edges the codec
    changes the room noise the aligner weighs against an initial plosive's silent closure
    (B of "bin" starts 0.17 s earlier after resampling), so there 0.2 s."""
    from animeme_formats.audio import audio_to_segments

    fmt, rate, channels = FORMATS[name]
    data = encode(clip[2], 16000, fmt, to_rate=rate, channels=channels)
    got = audio_to_segments(data, transcript=clip[3])
    assert [w for w, _, _ in got.words] == [w for w, _, _ in reference.words] == clip[3].split()
    d = np.abs(np.array([(s, e) for _, s, e in got.words])
               - np.array([(s, e) for _, s, e in reference.words])).ravel()
    assert d[1:-1].max() <= 0.03 and d[[0, -1]].max() <= 0.2, (name, d)
    assert got.path == "aligned" and got.confidence > 0.92
    assert abs(got.duration - reference.duration) < 0.08


def test_reply_carries_words_phones_times_and_confidence(reference, clip):
    s = reference.summary()
    assert [w["word"] for w in s["words"]] == clip[3].split()
    assert s["phones"][0]["phoneme"] == "SIL" and s["phones"][-1]["end"] == pytest.approx(s["duration"])
    assert all(a["end"] == b["start"] for a, b in zip(s["phones"], s["phones"][1:]))  # they tile
    assert 0.92 < s["confidence"] <= 1.0 and s["transcript"] == clip[3]


def test_unknown_words_are_read_by_letter_to_sound(clip, reference):
    """A spelling pocketsphinx's dictionary lacks ("blooh" for "blue"... here the clip's second
    word respelled) is pronounced by the text path's rules and still aligns."""
    from animeme_formats.audio import aligner, audio_to_segments

    words = clip[3].split()
    respelt = {"blue": "bloo", "green": "grean", "red": "redd", "white": "whyte",
               "place": "plaice", "set": "sett", "lay": "laye", "bin": "binne"}
    k = next(i for i, w in enumerate(words) if w in respelt)
    odd = respelt[words[k]]
    assert aligner().decoder.lookup_word(odd) is None or odd in aligner()._added
    got = audio_to_segments(wav(clip[2]), transcript=" ".join(words[:k] + [odd] + words[k + 1:]))
    assert odd in got.oov and got.words[k][0] == odd
    assert abs(got.words[k][1] - reference.words[k][1]) < 0.05


def test_numbers_in_the_script_are_spoken_words(clip):
    """The transcript is read as the text path reads text: "7" is "seven"."""
    from animeme_formats.audio import transcript_words

    assert transcript_words("Place red at C 7, now!") == ["place", "red", "at", "c", "seven", "now"]


def test_without_transcript_phones_are_recognised(clip):
    from animeme_formats.audio import audio_to_segments

    got = audio_to_segments(wav(clip[2]))
    assert got.path == "recognized" and got.confidence is None and got.words == []
    spoken = [g for g in got.segments if g.phoneme not in ("SIL", "SP")]
    assert len(spoken) >= 5 and got.segments[-1].end == pytest.approx(got.duration)


def test_undecodable_audio_is_named(clip):
    from animeme_formats.audio import audio_to_segments

    with pytest.raises(UndecodableAudio, match="cannot be decoded as audio"):
        audio_to_segments(b"RIFF not really a wave file" * 40)


def test_silence_only_is_named():
    pytest.importorskip("pocketsphinx")
    from animeme_formats.audio import audio_to_segments

    rng = np.random.default_rng(0)
    hiss = (rng.standard_normal(32000) * 30).astype(np.int16)   # -60 dBFS room tone
    with pytest.raises(SilentAudio, match="silence only"):
        audio_to_segments(wav(np.zeros(32000, np.int16)))
    with pytest.raises(SilentAudio, match="silence only"):
        audio_to_segments(wav(hiss), transcript="hello there")


def test_mismatching_transcript_is_named(clip, transcripts):
    """Another clip's command, or extra words, do not fit this recording."""
    from animeme_formats.audio import audio_to_segments

    other = next(t for t in transcripts.values() if not set(t.split()) & set(clip[3].split()))
    for wrong in (other, clip[3] + " " + other):
        with pytest.raises(TranscriptMismatch, match="does not match"):
            audio_to_segments(wav(clip[2]), transcript=wrong)


def test_longest_audio_is_enforced_while_decoding(clip):
    from animeme_audio.decode import AudioTooLong, decode_audio

    with pytest.raises(AudioTooLong, match="at most 1 s"):
        decode_audio(wav(clip[2]), max_s=1.0)
    assert len(decode_audio(wav(clip[2]), max_s=10.0)) == len(clip[2])


SHORT_LINES = ["She made it.", "Come back soon.", "I like green tea.", "He is here.",
               "Put the box down.", "We can go now."]


def test_short_voice_lines_align_with_their_script(tmp_path):
    """Issue 26 item 9: ``espeak-ng -w a.wav LINE`` of six short sentences aligns with its
    text (5 of 6 were refused: the default beams prune the word pass); the reply says which
    beams held, and the wrong script on the same lines is still refused."""
    import shutil
    import subprocess

    pytest.importorskip("pocketsphinx")
    from animeme_formats.audio import audio_to_segments

    if shutil.which("espeak-ng") is None:
        pytest.skip("the espeak-ng command is not installed")
    held = []
    for line in SHORT_LINES:
        subprocess.run(["espeak-ng", "-w", str(tmp_path / "a.wav"), line], check=True)
        speech = (tmp_path / "a.wav").read_bytes()
        got = audio_to_segments(speech, transcript=line)
        assert got.path == "aligned" and [w for w, _, _ in got.words] == \
            line.lower().rstrip(".").split(), line
        held.append(got.summary()["settings"])
        with pytest.raises(TranscriptMismatch, match="does not match"):
            audio_to_segments(speech, transcript="bin blue at f four please")
    assert set(held) == {"default", "wide"}, held


def test_recognition_does_not_depend_on_earlier_calls(grid, heldout_ids):
    """Issue 26 item 10: one aligner recognising clips A B C D, then D C B A, gives each clip
    the same phones both times (the decoder's live feature state carried over: 63 of 100
    held-out clips differed between a first call and a repeat)."""
    from animeme_audio.align import PhoneAligner
    from animeme_audio.decode import decode_audio

    clips = [decode_audio(grid / "video" / f"{cid}.mp4") for cid in heldout_ids[:4]]
    al = PhoneAligner()
    first = [al.recognize(x, len(x) / 16000).phones for x in clips]
    again = [al.recognize(x, len(x) / 16000).phones for x in reversed(clips)][::-1]
    assert first == again
