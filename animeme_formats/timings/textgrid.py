"""Praat TextGrid (long or short text format) -> the phones tier's units, read with praatio.

praatio reads the file; this module picks the tier, maps each label to a phone (ARPAbet with
stress, Montreal Forced Aligner's IPA phones, silence marks) and checks the intervals.
``_Layout`` only finds the line of each interval, so that an error names it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from animeme.errors import InvalidInput
from animeme.phones import normalize_phone
from animeme_formats.timings.events import Triples

# Montreal Forced Aligner's IPA phones (english_us_mfa and friends) -> ARPAbet, the schwas as
# the reduced vowels (``animeme.phones.REDUCED``: ə, ɐ -> AX, ɚ -> AXR). Diacritics
# (length, aspiration, palatalisation, syllabicity) are stripped before the lookup.
IPA_TO_ARPABET: dict[str, tuple[str, ...]] = {
    "p": ("P",), "b": ("B",), "t": ("T",), "d": ("D",), "k": ("K",), "g": ("G",), "ɡ": ("G",),
    "c": ("K",), "ɟ": ("G",), "f": ("F",), "v": ("V",), "θ": ("TH",), "ð": ("DH",),
    "s": ("S",), "z": ("Z",), "ʃ": ("SH",), "ʒ": ("ZH",), "h": ("HH",), "ç": ("HH",),
    "tʃ": ("CH",), "dʒ": ("JH",), "m": ("M",), "n": ("N",), "ŋ": ("NG",), "ɲ": ("N",),
    "l": ("L",), "ɫ": ("L",), "ʎ": ("L",), "ɹ": ("R",), "r": ("R",), "ɾ": ("D",), "w": ("W",),
    "j": ("Y",), "ʔ": ("T",), "ʍ": ("W",),
    "i": ("IY",), "ɪ": ("IH",), "e": ("EY",), "ej": ("EY",), "eɪ": ("EY",), "ɛ": ("EH",),
    "æ": ("AE",), "a": ("AA",), "ɑ": ("AA",), "ɒ": ("AA",), "ɔ": ("AO",), "o": ("OW",),
    "ow": ("OW",), "oʊ": ("OW",), "əw": ("OW",), "ʊ": ("UH",), "u": ("UW",), "ʉ": ("UW",),
    "ʌ": ("AH",), "ə": ("AX",), "ɐ": ("AX",), "ɚ": ("AXR",), "ɝ": ("ER",), "aj": ("AY",),
    "aɪ": ("AY",), "aw": ("AW",), "aʊ": ("AW",), "ɔj": ("OY",), "ɔɪ": ("OY",),
    # British (english_uk_mfa): nurse vowel, centring diphthongs (their first part), GOAT
    "ɜ": ("ER",), "ɪə": ("IH",), "eə": ("EH",), "ɛə": ("EH",), "ʊə": ("UH",), "əʊ": ("OW",),
    "x": ("K",), "ɬ": ("L",),
}
_IPA_MARKS = re.compile("[ːˑʰʲʷ̩̥̃ˈˌ̚]")
_MFA_SILENCE = {"", "sil", "sp", "spn", "<eps>", "<sil>", "silence"}


def phone_label(label: str, where: str) -> str:
    """One TextGrid phone label (ARPAbet with stress, MFA IPA, or a silence mark) -> phone."""
    raw = label.strip()
    if raw.lower() in _MFA_SILENCE:
        return "SP" if raw.lower() in ("sp", "spn") else "SIL"
    ipa = _IPA_MARKS.sub("", raw)
    if ipa in IPA_TO_ARPABET and len(IPA_TO_ARPABET[ipa]) == 1:
        return IPA_TO_ARPABET[ipa][0]
    try:
        return normalize_phone(raw, field="phone")
    except InvalidInput as e:
        raise InvalidInput(f"{where}: {e}") from None


def parse_textgrid(text: str, tier: str | None = None) -> Triples:
    """The phones tier of a Praat TextGrid -> phone units.

    The tier is ``tier`` if given, else the one named ``phones`` (MFA; also ``<speaker> -
    phones``), ``phone`` or ``phonemes``, else the only interval tier. Errors name the line
    of the interval (``textgrid line N``).
    """
    _check_header(text)
    layout = _Layout.of(text)
    layout.check_complete()
    tiers = {t["name"]: (t["entries"], lines) for t, lines in zip(_read(text), layout.tiers)
             if t["class"] == "IntervalTier"}
    entries, lines = _pick_tier(tiers, tier)
    triples: Triples = []
    for (start, end, label), (line, text_line) in zip(entries, lines):
        where = f"textgrid line {line}"
        xmin, xmax = _time(start, where), _time(end, where)
        if xmax < xmin:
            raise InvalidInput(f"{where}: interval ends ({xmax}) before it starts ({xmin})")
        if triples and xmin < triples[-1][2] - 1e-6:
            raise InvalidInput(f"{where}: interval starting at {xmin} overlaps the previous one")
        triples.append((phone_label(label, f"textgrid line {text_line}"), xmin, xmax))
    return triples


def _check_header(text: str) -> None:
    head = text.lstrip().splitlines()[:2] + ["", ""]
    if "ooTextFile" not in head[0]:
        raise InvalidInput(f"textgrid line 1: File type is {head[0].strip()!r}, expected \"ooTextFile\"")
    if "TextGrid" not in head[1]:
        raise InvalidInput(f"textgrid line 2: Object class is {head[1].strip()!r}, expected \"TextGrid\"")
    if "<exists>" not in text:
        raise InvalidInput("textgrid: the TextGrid has no tiers")


def _read(text: str) -> list[dict]:
    """praatio's tiers: ``{"class", "name", "entries": [(start, end, label)]}``, in file order."""
    from praatio.utilities import errors, textgrid_io

    try:
        return textgrid_io.parseTextgridStr(text, includeEmptyIntervals=True)["tiers"]
    except (errors.PraatioException, ValueError, IndexError) as e:
        raise InvalidInput(f"textgrid: not a readable TextGrid ({type(e).__name__}: {e})") from None


def _time(value: str, where: str) -> float:
    try:
        t = float(value)
    except ValueError:
        raise InvalidInput(f"{where}: time {value!r} is not a number") from None
    if not 0 <= t < 1e12:
        raise InvalidInput(f"{where}: time {t} must be a finite number >= 0")
    return t


@dataclass
class _Layout:
    """Where a TextGrid's intervals are: per tier, (xmin line, text line) of each (1-based).

    Both Praat text formats write one value per line: the long one under an
    ``intervals [k]:`` header, the short one as three lines (two for a point) after a tier's
    five header lines.
    """

    n_lines: int
    n_tiers: int = 0
    declared: list[tuple[str, int]] = field(default_factory=list)   # (tier class, size)
    tiers: list[list[tuple[int, int]]] = field(default_factory=list)

    @classmethod
    def of(cls, text: str) -> "_Layout":
        lines = text.replace("\r\n", "\n").split("\n")
        short = "ooTextFile short" in text or "item [" not in text
        layout = cls(len(lines))
        lines = [ln.strip() for ln in lines]
        at = next((i for i, ln in enumerate(lines) if "<exists>" in ln), len(lines) - 1)
        if m := re.search(r"\d+", lines[at + 1] if at + 1 < len(lines) else ""):
            layout.n_tiers = int(m[0])
        (layout._short if short else layout._long)(lines)
        return layout

    def _long(self, lines: list[str]) -> None:
        for i, ln in enumerate(lines):
            if m := re.match(r"(intervals|points): size = (\d+)", ln):
                self.declared.append(("IntervalTier" if m[1] == "intervals" else "TextTier", int(m[2])))
                self.tiers.append([])
            elif re.match(r"(intervals|points) ?\[\d+\]:", ln) and self.tiers:
                self.tiers[-1].append((i + 2, i + 4))

    def _short(self, lines: list[str]) -> None:
        for i, ln in enumerate(lines):
            if ln not in ('"IntervalTier"', '"TextTier"') or i + 4 >= len(lines):
                continue
            stride = 3 if ln == '"IntervalTier"' else 2
            size = int(lines[i + 4]) if lines[i + 4].isdigit() else 0
            self.declared.append((ln.strip('"'), size))
            first = i + 5
            self.tiers.append([(first + stride * k + 1, first + stride * k + stride)
                               for k in range(size) if first + stride * (k + 1) <= len(lines)])

    def check_complete(self) -> None:
        """InvalidInput if the file ends before a tier or an interval it declares."""
        if len(self.tiers) < self.n_tiers:
            raise InvalidInput(f"textgrid line {self.n_lines}: file ends where {self.n_tiers} "
                               f"tiers were declared; {len(self.tiers)} begin")
        for (cls, size), found in zip(self.declared, self.tiers):
            if len(found) < size:
                what = "intervals" if cls == "IntervalTier" else "points"
                raise InvalidInput(f"textgrid line {self.n_lines}: file ends where {size} {what} "
                                   f"were declared; {len(found)} begin")


def _pick_tier(tiers: dict[str, tuple[list, list]], tier: str | None) -> tuple[list, list]:
    names = list(tiers)
    if tier is not None:
        if tier not in tiers:
            raise InvalidInput(f"textgrid: no interval tier named {tier!r}; tiers: {', '.join(names)}")
        return tiers[tier]
    for name in names:
        low = name.lower().strip()
        if low in ("phones", "phone", "phonemes") or low.endswith("- phones"):
            return tiers[name]
    if len(names) == 1:
        return tiers[names[0]]
    raise InvalidInput(f"textgrid: no tier named `phones`; interval tiers: {', '.join(names) or 'none'}")
