"""Timing files other tools write -> the core's segments and the unit inventory they use.

=================  =====================================================  ==================
format             what it is                                             inventory
=================  =====================================================  ==================
``polly``          Amazon Polly speech marks: JSON lines                  ``visemes:polly``
                   ``{"time": ms, "type": "viseme", "value": "p"}``
                   (word/sentence/ssml marks are checked; a file with ``phones``
                   word marks only is read as dictionary phones in the
                   words' time slots)
``azure``          Azure Speech viseme events as JSON: a list (or JSON    ``visemes:azure``
                   lines, or ``{"visemes": [...]}``) of
                   ``{"AudioOffset": ticks, "VisemeId": 0-21}``; 1 tick =
                   100 ns; SDK spellings ``audio_offset``/``viseme_id``,
                   ``audioOffset``/``visemeId`` are accepted
``textgrid``       Praat TextGrid (long or short text format, UTF-8 or    ``phones``
                   UTF-16), the phones tier as Montreal Forced Aligner
                   writes it (ARPAbet with stress, or MFA's IPA phones)
``rhubarb-json``   Rhubarb Lip Sync ``-f json``: ``{"mouthCues": [{"start",  ``visemes:rhubarb``
                   "end", "value"}]}``
``rhubarb-tsv``    Rhubarb Lip Sync ``-f tsv``: ``start<TAB>shape`` lines;  ``visemes:rhubarb``
                   each cue lasts until the next
``rhubarb-xml``    Rhubarb Lip Sync ``-f xml``: ``<mouthCue start end>``     ``visemes:rhubarb``
=================  =====================================================  ==================

Event formats (Polly, Azure, Rhubarb TSV) give only start times: a unit lasts until the next
one starts, and the last one gets :data:`LAST_UNIT_S`. Silence from 0 to the first event is
prepended. Every malformed input raises InvalidInput naming the line (1-based) or item and field.
"""

from __future__ import annotations

import codecs
import re
from pathlib import Path

from animeme.errors import InvalidInput
from animeme.segments import segments_from_triples
from animeme.visemes import inventory_name
from animeme_formats.timings.azure import parse_azure
from animeme_formats.timings.events import LAST_UNIT_S, Triples
from animeme_formats.timings.polly import parse_polly, parse_polly_words, polly_marks
from animeme_formats.timings.rhubarb import parse_rhubarb_json, parse_rhubarb_tsv, parse_rhubarb_xml
from animeme_formats.timings.textgrid import IPA_TO_ARPABET, parse_textgrid, phone_label

FORMATS = ("polly", "azure", "textgrid", "rhubarb-json", "rhubarb-tsv", "rhubarb-xml")
MAX_BYTES = 20 * 1024 * 1024

__all__ = ["FORMATS", "IPA_TO_ARPABET", "LAST_UNIT_S", "MAX_BYTES", "Triples", "detect_format",
           "parse_azure", "parse_polly", "parse_polly_words", "parse_rhubarb_json",
           "parse_rhubarb_tsv", "parse_rhubarb_xml", "parse_textgrid", "phone_label",
           "read_timings"]


def read_timings(source: str | bytes | Path, fmt: str | None = None) -> tuple[list, str]:
    """Parse a timing file into ``(segments, inventory)``.

    ``source`` is a path or the file's bytes; a ``str`` is a path when it is one line without
    tabs that does not start a JSON value (a missing file is then an error), else the content.
    ``fmt`` is one of :data:`FORMATS`, ``"rhubarb"`` (either
    Rhubarb form), or None to detect it from the content. Raises InvalidInput.
    """
    data, name = _read(source)
    text = _decode(data)
    if fmt is None:
        fmt = detect_format(text, name)
    elif fmt == "rhubarb":
        head = text.lstrip()[:1]
        fmt = {"{": "rhubarb-json", "<": "rhubarb-xml"}.get(head, "rhubarb-tsv")
    if fmt not in FORMATS:
        raise InvalidInput(f"`format` {fmt!r} is unknown; allowed: {', '.join(FORMATS)}, rhubarb")
    parse, inventory = _PARSERS[fmt]
    if fmt == "polly":
        visemes, _, words, _ = polly_marks(text)
        if words and not visemes:  # word marks only: dictionary phones, not visemes
            parse, inventory = parse_polly_words, "phones"
    return segments_from_triples(parse(text), source=fmt), inventory


def _read(source: str | bytes | Path) -> tuple[bytes, str]:
    if isinstance(source, (bytes, bytearray)):
        data, name = bytes(source), ""
    elif isinstance(source, Path) or (isinstance(source, str) and _is_file(source)):
        path = Path(source)
        try:
            data = path.read_bytes()
        except OSError as e:
            raise InvalidInput(f"timings file {str(path)!r} cannot be read: {e.strerror}") from None
        name = path.name
    elif isinstance(source, str):
        data, name = source.encode("utf-8"), ""
    else:
        raise InvalidInput(f"timings must be a path or bytes, got {type(source).__name__}")
    if len(data) > MAX_BYTES:
        raise InvalidInput(f"timings file is {len(data)} bytes; at most {MAX_BYTES} are allowed")
    return data, name


def _is_file(text: str) -> bool:
    """Whether a string names a file (rather than holding the content itself).

    One line without tabs that does not open a JSON value is a path; a missing one is an error.
    """
    stripped = text.strip()
    if any(c in text for c in "\n\t\0") or len(text) > 4096 or stripped[:1] in ("{", "[", ""):
        return False
    if not Path(text).is_file():
        raise InvalidInput(f"timings file {text!r} does not exist")
    return True


def _decode(data: bytes) -> str:
    if data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return data.decode("utf-16")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        raise InvalidInput(f"timings file is not UTF-8 or UTF-16 text (line {line})") from None


def detect_format(text: str, name: str = "") -> str:
    """Guess the format of a timing file from its name and first characters."""
    head = text.lstrip()[:2000]
    if name.lower().endswith(".textgrid") or head.startswith("File type") or "TextGrid" in head[:200]:
        return "textgrid"
    if '"mouthCues"' in head or name.lower().endswith(".json") and "mouthCues" in text:
        return "rhubarb-json"
    if head.startswith("<") and "<rhubarbResult" in head:
        return "rhubarb-xml"
    if re.search(r'"(audio_?offset|AudioOffset|visemeId|VisemeId|viseme_id)"', head, re.I):
        return "azure"
    if re.search(r'"time"\s*:', head) and re.search(r'"type"\s*:', head):
        return "polly"
    if re.match(r"\s*\d+(\.\d+)?\t\S", head):
        return "rhubarb-tsv"
    raise InvalidInput(
        "cannot tell the timings format from the content; pass `format` as one of: "
        + ", ".join(FORMATS)
    )


_PARSERS = {
    "polly": (parse_polly, inventory_name("polly")),
    "azure": (parse_azure, inventory_name("azure")),
    "textgrid": (parse_textgrid, "phones"),
    "rhubarb-json": (parse_rhubarb_json, inventory_name("rhubarb")),
    "rhubarb-tsv": (parse_rhubarb_tsv, inventory_name("rhubarb")),
    "rhubarb-xml": (parse_rhubarb_xml, inventory_name("rhubarb")),
}
