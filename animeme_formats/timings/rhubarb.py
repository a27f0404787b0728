"""Rhubarb Lip Sync's three outputs: ``-f json``, ``-f xml`` and ``-f tsv``."""

from __future__ import annotations

import json

from animeme.errors import InvalidInput
from animeme.visemes import normalize_viseme
from animeme_formats.timings.events import SIL, Triples, check_time, events_to_triples, monotonic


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
        start, end = check_time(cue["start"], where, "start"), check_time(cue["end"], where, "end")
        if end < start:
            raise InvalidInput(f"{where}: `end` {end} is before `start` {start}")
        if triples and start < triples[-1][2] - 1e-6:
            raise InvalidInput(f"{where}: `start` {start} overlaps the previous cue (ends {triples[-1][2]})")
        triples.append((normalize_viseme(cue["value"], "rhubarb", field="value", where=where), start, end))
    if not triples:
        raise InvalidInput(f"{source}: `mouthCues` is empty")
    if triples[0][1] > 0:
        triples.insert(0, (SIL["rhubarb"], 0.0, triples[0][1]))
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
        events.append((check_time(t, where, "start"),
                       normalize_viseme(parts[1].strip(), "rhubarb", field="shape", where=where)))
        lines.append(lineno)
    monotonic(events, lambda k: f"rhubarb tsv line {lines[k]}")
    # Rhubarb ends a recording with an X cue at the end time: it closes the last real cue.
    return events_to_triples(events, SIL["rhubarb"], "rhubarb tsv")
