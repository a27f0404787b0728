"""TextGrids as praatio itself writes them (long and short text formats) read back."""

from __future__ import annotations

import pytest

from animeme.errors import InvalidInput
from animeme_formats import read_timings

WORDS = [(0.25, 1.0, "hello")]
# MFA-style phones: IPA and ARPAbet labels, a gap before the first (praatio fills it with "")
PHONES = [(0.25, 0.375, "h"), (0.375, 0.5, "AH0"), (0.5, 0.625, "l"), (0.625, 1.0, "oʊ"),
          (1.0, 1.25, "spn")]


def _write(path, fmt: str, phones=PHONES) -> None:
    from praatio import textgrid
    from praatio.data_classes.interval_tier import IntervalTier

    tg = textgrid.Textgrid()
    tg.addTier(IntervalTier("words", WORDS, 0.0, 1.25))
    tg.addTier(IntervalTier("phones", phones, 0.0, 1.25))
    tg.save(str(path), format=fmt, includeBlankSpaces=True)


@pytest.mark.parametrize("fmt", ["long_textgrid", "short_textgrid"])
def test_a_textgrid_praatio_writes_reads_back(tmp_path, fmt):
    path = tmp_path / "hello.TextGrid"
    _write(path, fmt)
    segs, inventory = read_timings(path)
    assert inventory == "phones"
    assert [s.phoneme for s in segs] == ["SIL", "HH", "AX", "L", "OW", "SP"]   # AH0: the schwa
    assert [(s.start, s.end) for s in segs] == [(0.0, 0.25)] + [(a, b) for a, b, _ in PHONES]


@pytest.mark.parametrize("fmt", ["long_textgrid", "short_textgrid"])
def test_an_unknown_label_names_its_line_in_the_file_praatio_wrote(tmp_path, fmt):
    path = tmp_path / "bad.TextGrid"
    _write(path, fmt, PHONES[:2] + [(0.5, 0.625, "QX")] + PHONES[3:])
    lines = path.read_text().splitlines()
    line = next(i for i, text in enumerate(lines, 1) if '"QX"' in text)
    with pytest.raises(InvalidInput, match=rf"textgrid line {line}: `phone` 'QX' is not a known phone"):
        read_timings(path)
