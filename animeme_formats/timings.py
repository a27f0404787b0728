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
import json
import re
from pathlib import Path

from animeme.errors import InvalidInput
from animeme.phones import normalize_phone
from animeme.visemes import inventory_name, normalize_viseme
from animeme_formats._segments import make_segments

FORMATS = ("polly", "azure", "textgrid", "rhubarb-json", "rhubarb-tsv", "rhubarb-xml")
LAST_UNIT_S = 0.12
MAX_BYTES = 20 * 1024 * 1024
_SIL = {"polly": "sil", "azure": "0", "rhubarb": "X"}

Triples = list[tuple[str, float, float]]


# --------------------------------------------------------------------------- entry point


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
        visemes, _, words, _ = _polly_marks(text)
        if words and not visemes:  # word marks only: dictionary phones, not visemes
            parse, inventory = parse_polly_words, "phones"
    return make_segments(parse(text), source=fmt), inventory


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


# --------------------------------------------------------------------------- events -> units


def _events_to_triples(events: list[tuple[float, str]], sil: str, where: str) -> Triples:
    """Start-time events -> units lasting until the next event; leading silence added."""
    triples: Triples = []
    if events and events[0][0] > 0 and events[0][1] != sil:
        triples.append((sil, 0.0, events[0][0]))
    elif events:
        events = [(0.0, events[0][1])] + events[1:]  # a leading silence event starts at 0
    for k, (t, label) in enumerate(events):
        end = events[k + 1][0] if k + 1 < len(events) else t + LAST_UNIT_S
        triples.append((label, t, end))
    if not triples:
        raise InvalidInput(f"{where}: no viseme events found")
    return triples


def _check_time(t, where: str, field: str) -> float:
    if isinstance(t, bool) or not isinstance(t, (int, float)):
        raise InvalidInput(f"{where}: `{field}` must be a number, got {json.dumps(t)}")
    if not (t >= 0 and t < 1e12):
        raise InvalidInput(f"{where}: `{field}` must be a finite time >= 0, got {t}")
    return float(t)


def _monotonic(events: list[tuple[float, str]], where_of) -> None:
    for k in range(1, len(events)):
        if events[k][0] < events[k - 1][0]:
            raise InvalidInput(f"{where_of(k)}: time {events[k][0]:.3f} s is before the previous "
                               f"event's {events[k - 1][0]:.3f} s; events must be in time order")


# --------------------------------------------------------------------------- Polly


def _polly_marks(text: str) -> tuple[list, list, list, list]:
    """Viseme and word marks of a speech-marks file, each as (time_s, value) with line numbers."""
    visemes, vlines, words, wlines = [], [], [], []
    for lineno, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        where = f"polly speech marks line {lineno}"
        try:
            mark = json.loads(line)
        except json.JSONDecodeError as e:
            raise InvalidInput(f"{where}: not a JSON object ({e.msg})") from None
        if not isinstance(mark, dict):
            raise InvalidInput(f"{where}: must be a JSON object, got {type(mark).__name__}")
        for key in ("time", "type", "value"):
            if key not in mark:
                raise InvalidInput(f"{where}: missing field `{key}`")
        t = _check_time(mark["time"], where, "time") / 1000.0
        kind = mark["type"]
        if kind not in ("viseme", "word", "sentence", "ssml"):
            raise InvalidInput(f"{where}: `type` {kind!r} is unknown; allowed: viseme, word, sentence, ssml")
        if kind == "viseme":
            visemes.append((t, normalize_viseme(mark["value"], "polly", field="value", where=where)))
            vlines.append(lineno)
        elif kind == "word":
            if not isinstance(mark["value"], str):
                raise InvalidInput(f"{where}: `value` of a word mark must be a string")
            words.append((t, mark["value"]))
            wlines.append(lineno)
    return visemes, vlines, words, wlines


def parse_polly(text: str) -> Triples:
    """Amazon Polly speech marks (JSON lines) -> Polly viseme units."""
    events, lines, words, _ = _polly_marks(text)
    if not events:
        hint = " (this file has word marks: they are read as phones)" if words else ""
        raise InvalidInput("polly speech marks: no `\"type\": \"viseme\"` marks; request "
                           "SpeechMarkTypes=[\"viseme\"]" + hint)
    _monotonic(events, lambda k: f"polly speech marks line {lines[k]}")
    return _events_to_triples(events, _SIL["polly"], "polly speech marks")


def parse_polly_words(text: str) -> Triples:
    """Polly word marks alone -> phones: dictionary pronunciations fitted into each word's slot.

    A word's slot runs from its mark to the next word's mark (the last: its natural length).
    Its phones take their generic durations, scaled to fill the slot but never stretched
    beyond 1.5x; the rest of the slot is a pause (SP).
    """
    from animeme_formats.lexicon import pronounce
    from animeme_formats.normalize import PAUSE_LONG, PAUSE_SHORT, normalize_text
    from animeme_formats.text import DEFAULT_DURATIONS

    _, _, words, lines = _polly_marks(text)
    if not words:
        raise InvalidInput("polly speech marks: no viseme or word marks")
    _monotonic(words, lambda k: f"polly speech marks line {lines[k]}")
    triples: Triples = [("SIL", 0.0, words[0][0])] if words[0][0] > 0 else []
    for k, (t0, word) in enumerate(words):
        phones = [p for tok in normalize_text(word) if tok not in (PAUSE_SHORT, PAUSE_LONG)
                  for p in pronounce(tok)[0]]
        natural = sum(DEFAULT_DURATIONS[p] for p in phones)
        slot = words[k + 1][0] - t0 if k + 1 < len(words) else natural
        scale = min(slot / natural, 1.5) if natural > 0 else 0.0
        t = t0
        for p in phones:
            triples.append((p, t, t + DEFAULT_DURATIONS[p] * scale))
            t += DEFAULT_DURATIONS[p] * scale
        if t0 + slot - t > 1e-3:
            triples.append(("SP", t, t0 + slot))
    triples.append(("SIL", triples[-1][2], triples[-1][2] + LAST_UNIT_S))
    return triples


# --------------------------------------------------------------------------- Azure


def _azure_items(text: str) -> list[tuple[object, str]]:
    """The viseme event objects with a location string each (JSON document or JSON lines)."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError:
        doc = None
        items = []
        for lineno, line in enumerate(text.splitlines(), 1):
            if line.strip():
                try:
                    items.append((json.loads(line), f"azure visemes line {lineno}"))
                except json.JSONDecodeError as e:
                    raise InvalidInput(f"azure visemes line {lineno}: not JSON ({e.msg})") from None
        return items
    if isinstance(doc, dict):
        for key in ("visemes", "Visemes", "events", "viseme_events"):
            if key in doc:
                doc = doc[key]
                break
        else:
            doc = [doc]
    if not isinstance(doc, list):
        raise InvalidInput("azure visemes: expected a list of viseme events or {\"visemes\": [...]}")
    return [(item, f"azure visemes item {k}") for k, item in enumerate(doc)]


def _field(obj: dict, names: tuple[str, ...]):
    norm = {re.sub(r"[_\s]", "", k).lower(): k for k in obj}
    for n in names:
        if n in norm:
            return obj[norm[n]]
    return None


def parse_azure(text: str) -> Triples:
    """Azure Speech viseme events (AudioOffset ticks, VisemeId 0-21) -> Azure viseme units."""
    events, wheres = [], []
    for item, where in _azure_items(text):
        if not isinstance(item, dict):
            raise InvalidInput(f"{where}: must be an object with AudioOffset and VisemeId")
        offset = _field(item, ("audiooffset", "offset"))
        vid = _field(item, ("visemeid", "viseme", "id"))
        if offset is None:
            raise InvalidInput(f"{where}: missing field `AudioOffset` (100-ns ticks)")
        if vid is None:
            raise InvalidInput(f"{where}: missing field `VisemeId` (0-21)")
        t = _check_time(offset, where, "AudioOffset") / 1e7
        if isinstance(vid, bool) or not isinstance(vid, int) or not 0 <= vid <= 21:
            raise InvalidInput(f"{where}: `VisemeId` must be an integer 0-21, got {json.dumps(vid)}")
        events.append((t, str(vid)))
        wheres.append(where)
    _monotonic(events, lambda k: wheres[k])
    return _events_to_triples(events, _SIL["azure"], "azure visemes")


# --------------------------------------------------------------------------- Rhubarb


def parse_rhubarb_json(text: str) -> Triples:
    """Rhubarb Lip Sync JSON (``mouthCues`` with start, end, value) -> Rhubarb shapes."""
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise InvalidInput(f"rhubarb json line {e.lineno}: not JSON ({e.msg})") from None
    if not isinstance(doc, dict) or not isinstance(doc.get("mouthCues"), list):
        raise InvalidInput("rhubarb json: expected an object with a `mouthCues` list")
    return _rhubarb_cues(doc["mouthCues"], lambda k: f"rhubarb json mouthCues[{k}]", "rhubarb json")


def _rhubarb_cues(cues: list, where_of, source: str) -> Triples:
    """Rhubarb cues ``{"start", "end", "value"}`` -> shapes, checked; silence before the first."""
    triples: Triples = []
    for k, cue in enumerate(cues):
        where = where_of(k)
        if not isinstance(cue, dict):
            raise InvalidInput(f"{where}: must be an object with start, end, value")
        for key in ("start", "end", "value"):
            if key not in cue:
                raise InvalidInput(f"{where}: missing field `{key}`")
        start, end = _check_time(cue["start"], where, "start"), _check_time(cue["end"], where, "end")
        if end < start:
            raise InvalidInput(f"{where}: `end` {end} is before `start` {start}")
        if triples and start < triples[-1][2] - 1e-6:
            raise InvalidInput(f"{where}: `start` {start} overlaps the previous cue (ends {triples[-1][2]})")
        triples.append((normalize_viseme(cue["value"], "rhubarb", field="value", where=where), start, end))
    if not triples:
        raise InvalidInput(f"{source}: `mouthCues` is empty")
    if triples[0][1] > 0:
        triples.insert(0, (_SIL["rhubarb"], 0.0, triples[0][1]))
    return triples


def parse_rhubarb_xml(text: str) -> Triples:
    """Rhubarb Lip Sync XML (``<mouthCue start= end=>shape</mouthCue>``) -> Rhubarb shapes."""
    import xml.etree.ElementTree as ET

    try:
        root = ET.fromstring(text)
    except ET.ParseError as e:
        raise InvalidInput(f"rhubarb xml line {e.position[0]}: not well-formed XML") from None
    cues = root.findall("./mouthCues/mouthCue")
    if root.tag != "rhubarbResult" or not cues:
        raise InvalidInput("rhubarb xml: expected <rhubarbResult><mouthCues><mouthCue start=... end=...>")
    as_json = []
    for k, cue in enumerate(cues):
        where = f"rhubarb xml mouthCue {k + 1}"
        item = {"value": (cue.text or "").strip()}
        for key in ("start", "end"):
            raw = cue.get(key)
            if raw is None:
                raise InvalidInput(f"{where}: missing attribute `{key}`")
            try:
                item[key] = float(raw)
            except ValueError:
                raise InvalidInput(f"{where}: `{key}` {raw!r} is not a number") from None
        as_json.append(item)
    return _rhubarb_cues(as_json, lambda k: f"rhubarb xml mouthCue {k + 1}", "rhubarb xml")


def parse_rhubarb_tsv(text: str) -> Triples:
    """Rhubarb Lip Sync TSV (``start<TAB>shape`` per line) -> Rhubarb shapes."""
    events, lines = [], []
    for lineno, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        where = f"rhubarb tsv line {lineno}"
        parts = line.strip().split("\t")
        if len(parts) != 2:
            raise InvalidInput(f"{where}: expected `start<TAB>shape`, got {line.strip()!r}")
        try:
            t = float(parts[0])
        except ValueError:
            raise InvalidInput(f"{where}: start time {parts[0]!r} is not a number") from None
        events.append((_check_time(t, where, "start"),
                       normalize_viseme(parts[1].strip(), "rhubarb", field="shape", where=where)))
        lines.append(lineno)
    _monotonic(events, lambda k: f"rhubarb tsv line {lines[k]}")
    # Rhubarb ends a recording with an X cue at the end time: it closes the last real cue.
    return _events_to_triples(events, _SIL["rhubarb"], "rhubarb tsv")


# --------------------------------------------------------------------------- TextGrid

# Montreal Forced Aligner's IPA phones (english_us_mfa and friends) -> ARPAbet. Diacritics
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
    "ʌ": ("AH",), "ə": ("AH",), "ɐ": ("AH",), "ɚ": ("ER",), "ɝ": ("ER",), "aj": ("AY",),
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


def _praat_tokens(text: str) -> list[tuple[str, object, int]]:
    """Praat text-format tokens: ("num", float, line) and ("str", str, line).

    The long and the short text formats hold the same tokens in the same order; the long one
    adds ``name =`` labels and ``[n]:`` headers, which carry no values and are skipped. Strings
    are double-quoted with ``""`` for a quote and may span lines.
    """
    tokens, i, line, n = [], 0, 1, len(text)
    num = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
    while i < n:
        ch = text[i]
        if ch == "\n":
            line += 1
            i += 1
        elif ch == '"':
            j, buf, start_line = i + 1, [], line
            while True:
                if j >= n:
                    raise InvalidInput(f"textgrid line {start_line}: unterminated string")
                if text[j] == '"':
                    if text[j + 1: j + 2] == '"':
                        buf.append('"')
                        j += 2
                        continue
                    break
                if text[j] == "\n":
                    line += 1
                buf.append(text[j])
                j += 1
            tokens.append(("str", "".join(buf), start_line))
            i = j + 1
        elif ch == "!":  # comment to end of line
            while i < n and text[i] != "\n":
                i += 1
        elif ch == "[":  # item [1]: / intervals [3]:
            while i < n and text[i] not in "]\n":
                i += 1
            i += 1
        else:
            m = num.match(text, i)
            if m and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
                tokens.append(("num", float(m.group()), line))
                i = m.end()
            elif ch == "<":  # <exists> / <absent>
                j = text.find(">", i)
                tokens.append(("flag", text[i + 1: j if j > 0 else n], line))
                i = j + 1 if j > 0 else n
            else:
                i += 1
    return tokens


class _Cursor:
    def __init__(self, tokens: list[tuple[str, object, int]]) -> None:
        self.tokens, self.k = tokens, 0

    def take(self, kind: str, what: str):
        if self.k >= len(self.tokens):
            last = self.tokens[-1][2] if self.tokens else 1
            raise InvalidInput(f"textgrid line {last}: file ends where {what} was expected")
        tk, val, line = self.tokens[self.k]
        if tk != kind:
            raise InvalidInput(f"textgrid line {line}: expected {what}, found {val!r}")
        self.k += 1
        return val, line


def parse_textgrid(text: str, tier: str | None = None) -> Triples:
    """The phones tier of a Praat TextGrid -> phone units.

    The tier is ``tier`` if given, else the one named ``phones`` (MFA; also ``<speaker> -
    phones``), ``phone`` or ``phonemes``, else the only interval tier. Written by hand rather
    than through praatio so every error can name its line.
    """
    cur = _Cursor(_praat_tokens(text))
    ftype, line = cur.take("str", '"ooTextFile"')
    if ftype not in ("ooTextFile", "ooTextFile short"):
        raise InvalidInput(f"textgrid line {line}: File type is {ftype!r}, expected \"ooTextFile\"")
    objclass, line = cur.take("str", '"TextGrid"')
    if objclass != "TextGrid":
        raise InvalidInput(f"textgrid line {line}: Object class is {objclass!r}, expected \"TextGrid\"")
    cur.take("num", "xmin")
    cur.take("num", "xmax")
    flag, line = cur.take("flag", "<exists>")
    if flag != "exists":
        raise InvalidInput(f"textgrid line {line}: the TextGrid has no tiers")
    n_tiers, _ = cur.take("num", "the number of tiers")
    tiers: dict[str, tuple[list, int]] = {}
    for _ in range(int(n_tiers)):
        cls, tline = cur.take("str", "a tier class")
        name, _ = cur.take("str", "a tier name")
        cur.take("num", "tier xmin")
        cur.take("num", "tier xmax")
        size, _ = cur.take("num", "the number of intervals")
        items: list[tuple[str, float, float, int, int]] = []
        for _ in range(int(size)):
            if cls == "IntervalTier":
                xmin, line = cur.take("num", "interval xmin")
                xmax, _ = cur.take("num", "interval xmax")
                label, text_line = cur.take("str", "interval text")
                items.append((label, xmin, xmax, line, text_line))
            elif cls == "TextTier":
                cur.take("num", "point time")
                cur.take("str", "point mark")
            else:
                raise InvalidInput(f"textgrid line {tline}: tier class {cls!r} is unknown")
        if cls == "IntervalTier":
            tiers[name] = (items, tline)
    items, tline = _pick_tier(tiers, tier)
    triples: Triples = []
    for label, xmin, xmax, line, text_line in items:
        where = f"textgrid line {line}"
        if xmax < xmin:
            raise InvalidInput(f"{where}: interval ends ({xmax}) before it starts ({xmin})")
        if triples and xmin < triples[-1][2] - 1e-6:
            raise InvalidInput(f"{where}: interval starting at {xmin} overlaps the previous one")
        triples.append((phone_label(label, f"textgrid line {text_line}"), float(xmin), float(xmax)))
    return triples


def _pick_tier(tiers: dict[str, tuple[list, int]], tier: str | None) -> tuple[list, int]:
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


_PARSERS = {
    "polly": (parse_polly, inventory_name("polly")),
    "azure": (parse_azure, inventory_name("azure")),
    "textgrid": (parse_textgrid, "phones"),
    "rhubarb-json": (parse_rhubarb_json, inventory_name("rhubarb")),
    "rhubarb-tsv": (parse_rhubarb_tsv, inventory_name("rhubarb")),
    "rhubarb-xml": (parse_rhubarb_xml, inventory_name("rhubarb")),
}
