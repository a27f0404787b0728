"""Timing-file parsers: samples written from each vendor's documented format, and bad files."""

from __future__ import annotations

import json

import pytest

from animeme.errors import InvalidInput
from animeme.visemes import labels
from animeme_formats import read_timings
from animeme_formats.timings import LAST_UNIT_S, detect_format

# Amazon Polly speech marks for "Mary had" (SpeechMarkTypes=["viseme", "word"]): JSON lines,
# time in ms, start/end are byte offsets into the input text.
POLLY = "\n".join(json.dumps(m) for m in [
    {"time": 0, "type": "sentence", "start": 0, "end": 8, "value": "Mary had"},
    {"time": 6, "type": "word", "start": 0, "end": 4, "value": "Mary"},
    {"time": 6, "type": "viseme", "value": "p"},
    {"time": 73, "type": "viseme", "value": "E"},
    {"time": 180, "type": "viseme", "value": "r"},
    {"time": 292, "type": "viseme", "value": "i"},
    {"time": 373, "type": "word", "start": 5, "end": 8, "value": "had"},
    {"time": 373, "type": "viseme", "value": "k"},
    {"time": 460, "type": "viseme", "value": "a"},
    {"time": 521, "type": "viseme", "value": "t"},
    {"time": 600, "type": "viseme", "value": "sil"},
]) + "\n"

# Azure Speech viseme events as the SDK reports them (AudioOffset in 100-ns ticks).
AZURE = json.dumps([
    {"AudioOffset": 500000, "VisemeId": 0},
    {"AudioOffset": 1000000, "VisemeId": 21},
    {"AudioOffset": 1875000, "VisemeId": 4},
    {"AudioOffset": 2625000, "VisemeId": 13},
    {"AudioOffset": 3500000, "VisemeId": 6},
    {"AudioOffset": 4500000, "VisemeId": 0},
])

# Praat long text format as Montreal Forced Aligner writes it (words and phones tiers).
TEXTGRID = '''File type = "ooTextFile"
Object class = "TextGrid"

xmin = 0
xmax = 1.2
tiers? <exists>
size = 2
item []:
    item [1]:
        class = "IntervalTier"
        name = "words"
        xmin = 0
        xmax = 1.2
        intervals: size = 3
        intervals [1]:
            xmin = 0
            xmax = 0.2
            text = ""
        intervals [2]:
            xmin = 0.2
            xmax = 0.9
            text = "mary"
        intervals [3]:
            xmin = 0.9
            xmax = 1.2
            text = ""
    item [2]:
        class = "IntervalTier"
        name = "phones"
        xmin = 0
        xmax = 1.2
        intervals: size = 6
        intervals [1]:
            xmin = 0
            xmax = 0.2
            text = ""
        intervals [2]:
            xmin = 0.2
            xmax = 0.35
            text = "M"
        intervals [3]:
            xmin = 0.35
            xmax = 0.55
            text = "EH1"
        intervals [4]:
            xmin = 0.55
            xmax = 0.7
            text = "R"
        intervals [5]:
            xmin = 0.7
            xmax = 0.9
            text = "IY0"
        intervals [6]:
            xmin = 0.9
            xmax = 1.2
            text = "sil"
'''

# The same phones in Praat's short text format, with MFA's IPA phone labels.
TEXTGRID_SHORT_IPA = '''File type = "ooTextFile"
Object class = "TextGrid"

0
1.2
<exists>
1
"IntervalTier"
"phones"
0
1.2
5
0
0.2
""
0.2
0.35
"m"
0.35
0.55
"ɛ"
0.55
0.9
"ɹ"
0.9
1.2
"spn"
'''

RHUBARB_JSON = json.dumps({
    "metadata": {"soundFile": "mary.wav", "duration": 1.2},
    "mouthCues": [
        {"start": 0.00, "end": 0.21, "value": "X"},
        {"start": 0.21, "end": 0.35, "value": "A"},
        {"start": 0.35, "end": 0.56, "value": "C"},
        {"start": 0.56, "end": 0.70, "value": "E"},
        {"start": 0.70, "end": 0.91, "value": "B"},
        {"start": 0.91, "end": 1.20, "value": "X"},
    ],
}, indent=2)

RHUBARB_XML = """<?xml version="1.0" encoding="utf-8"?>
<rhubarbResult>
  <metadata>
    <soundFile>mary.wav</soundFile>
    <duration>1.20</duration>
  </metadata>
  <mouthCues>
    <mouthCue start="0.00" end="0.21">X</mouthCue>
    <mouthCue start="0.21" end="0.35">A</mouthCue>
    <mouthCue start="0.35" end="0.56">C</mouthCue>
    <mouthCue start="0.56" end="0.70">E</mouthCue>
    <mouthCue start="0.70" end="0.91">B</mouthCue>
    <mouthCue start="0.91" end="1.20">X</mouthCue>
  </mouthCues>
</rhubarbResult>
"""

RHUBARB_TSV = "0.00\tX\n0.21\tA\n0.35\tC\n0.56\tE\n0.70\tB\n0.91\tX\n"


def _labels(segs):
    return [s.phoneme for s in segs]


def test_polly_visemes_become_polly_units():
    segs, inv = read_timings(POLLY.encode())
    assert inv == "visemes:polly"
    assert _labels(segs) == ["sil", "p", "E", "r", "i", "k", "a", "t", "sil"]
    assert segs[0].start == 0 and segs[1].start == pytest.approx(0.006)
    assert segs[2].start == pytest.approx(0.073) and segs[1].end == segs[2].start
    assert segs[-1].end == pytest.approx(0.600 + LAST_UNIT_S)
    assert set(_labels(segs)) <= set(labels("polly"))


def test_polly_word_marks_alone_become_phones():
    words = "\n".join(l for l in POLLY.splitlines() if '"viseme"' not in l)
    segs, inv = read_timings(words.encode(), "polly")
    assert inv == "phones"
    labels = _labels(segs)
    assert labels[0] == "SIL" and labels[-1] == "SIL"
    assert [p for p in labels if p not in ("SIL", "SP")] == ["M", "EH", "R", "IY", "HH", "AE", "D"]
    had = next(s for s in segs if s.phoneme == "HH")
    assert had.start == pytest.approx(0.373)  # the word starts at its mark


def test_azure_ticks_are_100ns():
    segs, inv = read_timings(AZURE.encode())
    assert inv == "visemes:azure"
    assert _labels(segs) == ["0", "21", "4", "13", "6", "0"]  # leading silence starts at 0
    assert segs[0].start == 0 and segs[1].start == pytest.approx(0.1)
    assert segs[2].start == pytest.approx(0.1875)


def test_azure_sdk_spellings_and_json_lines():
    text = "\n".join(json.dumps({"audio_offset": t, "viseme_id": v})
                     for t, v in [(0, 0), (1000000, 21), (2000000, 2)])
    segs, inv = read_timings(text.encode(), "azure")
    assert _labels(segs) == ["0", "21", "2"] and inv == "visemes:azure"


def test_textgrid_phones_tier_long_format():
    segs, inv = read_timings(TEXTGRID.encode())
    assert inv == "phones"
    assert _labels(segs) == ["SIL", "M", "EH", "R", "IY", "SIL"]
    assert segs[2].start == pytest.approx(0.35) and segs[-1].end == pytest.approx(1.2)


def test_textgrid_short_format_ipa_and_utf16(tmp_path):
    path = tmp_path / "mary.TextGrid"
    path.write_bytes(TEXTGRID_SHORT_IPA.encode("utf-16"))  # Praat's own default encoding
    segs, inv = read_timings(path)
    assert _labels(segs) == ["SIL", "M", "EH", "R", "SP"] and inv == "phones"


@pytest.mark.parametrize("label,phone", [
    ("AH0", "AX"), ("AH1", "AH"), ("ey1", "EY"), ("tʃ", "CH"), ("dʒ", "JH"), ("ɾ", "D"), ("ɑː", "AA"),
    ("tʰ", "T"), ("n̩", "N"), ("ɚ", "AXR"), ("ə", "AX"), ("ɜː", "ER"), ("aj", "AY"), ("əʊ", "OW"), ("", "SIL"),
    ("spn", "SP"), ("<eps>", "SIL"),
])
def test_textgrid_phone_labels(label, phone):
    from animeme_formats.timings import phone_label

    assert phone_label(label, "line 1") == phone


def test_rhubarb_json_and_tsv_agree():
    j, inv_j = read_timings(RHUBARB_JSON.encode())
    t, inv_t = read_timings(RHUBARB_TSV.encode())
    x, inv_x = read_timings(RHUBARB_XML.encode())
    assert inv_j == inv_t == inv_x == "visemes:rhubarb"
    assert _labels(j) == _labels(t) == _labels(x) == ["X", "A", "C", "E", "B", "X"]
    assert [s.start for s in j] == pytest.approx([s.start for s in t])
    assert [(s.start, s.end) for s in j] == [(s.start, s.end) for s in x]
    assert read_timings(RHUBARB_XML.encode(), "rhubarb")[0] == x


@pytest.mark.parametrize("text,fmt", [
    (POLLY, "polly"), (AZURE, "azure"), (TEXTGRID, "textgrid"),
    (RHUBARB_JSON, "rhubarb-json"), (RHUBARB_TSV, "rhubarb-tsv"), (RHUBARB_XML, "rhubarb-xml"),
])
def test_detect_format(text, fmt):
    assert detect_format(text) == fmt


@pytest.mark.parametrize("fmt,text,match", [
    ("polly", POLLY.replace('"time": 180', '"time": "soon"'), r"line 5: `time` must be a number"),
    ("polly", POLLY.replace('"value": "r"', '"value": "zz"'), r"line 5: `value` 'zz' is not a polly viseme"),
    ("polly", POLLY.replace('{"time": 292', '{"time: 292'), r"line 6: not a JSON object"),
    ("polly", POLLY.replace('"time": 292', '"time": 100'), r"line 6: time 0.100 s is before"),
    ("polly", '{"time": 0, "type": "ssml", "value": "m1"}\n', r"no `\"type\": \"viseme\"` marks; request SpeechMarkTypes"),
    ("azure", AZURE.replace('"VisemeId": 13', '"VisemeId": 22'), r"item 3: `VisemeId` must be an integer 0-21"),
    ("azure", AZURE.replace('"AudioOffset": 2625000, ', ''), r"item 3: missing field `AudioOffset`"),
    ("textgrid", TEXTGRID.replace('text = "R"', 'text = "QX"'), r"line 48: `phone` 'QX' is not a known phone"),
    ("textgrid", TEXTGRID.replace("xmin = 0.55\n", "xmin = 0.50\n"), r"line 46: interval starting at 0.5 overlaps"),
    ("textgrid", TEXTGRID.replace('name = "phones"', 'name = "segments"'), r"no tier named `phones`; interval tiers: words, segments"),
    ("textgrid", TEXTGRID[:900], r"file ends where"),
    ("rhubarb-json", RHUBARB_JSON.replace('"value": "E"', '"value": "Q"'), r"mouthCues\[3\]: `value` 'Q' is not a rhubarb viseme"),
    ("rhubarb-json", RHUBARB_JSON.replace('"end": 0.56', '"end": 0.30'), r"mouthCues\[2\]: `end` 0.3 is before `start`"),
    ("rhubarb-json", '{"mouthCues": [', r"rhubarb json line 1: not JSON"),
    ("rhubarb-xml", RHUBARB_XML.replace('start="0.56"', 'start="soon"'), r"mouthCue 4: `start` 'soon' is not a number"),
    ("rhubarb-xml", RHUBARB_XML.replace(">E<", ">Q<"), r"mouthCue 4: `value` 'Q' is not a rhubarb viseme"),
    ("rhubarb-xml", RHUBARB_XML.replace("</mouthCues>", ""), r"rhubarb xml line 1[56]: not well-formed"),
    ("rhubarb-tsv", RHUBARB_TSV.replace("0.56\tE", "0.5x\tE"), r"line 4: start time '0.5x' is not a number"),
    ("rhubarb-tsv", RHUBARB_TSV.replace("0.56\tE", "0.56 E"), r"line 4: expected `start<TAB>shape`"),
])
def test_malformed_files_name_the_line_or_field(fmt, text, match):
    with pytest.raises(InvalidInput, match=match):
        read_timings(text.encode(), fmt)


def test_path_string_bytes_and_content(tmp_path):
    path = tmp_path / "speech.marks"
    path.write_text(POLLY)
    by_path, _ = read_timings(str(path))
    by_bytes, _ = read_timings(POLLY.encode())
    by_text, _ = read_timings(POLLY)
    assert by_path == by_bytes == by_text
    with pytest.raises(InvalidInput, match="missing.marks' does not exist"):
        read_timings(str(tmp_path / "missing.marks"))


def test_unknown_format_lists_the_formats():
    with pytest.raises(InvalidInput, match="polly, azure, textgrid"):
        read_timings(b"hello world")
    with pytest.raises(InvalidInput, match="`format` 'srt' is unknown"):
        read_timings(POLLY.encode(), "srt")
