"""Azure Speech viseme events (JSON list or lines): AudioOffset ticks and VisemeId 0-21."""

from __future__ import annotations

import json
import re

from animeme.errors import InvalidInput
from animeme_formats.timings.events import SIL, Triples, check_time, events_to_triples, monotonic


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
        t = check_time(offset, where, "AudioOffset") / 1e7
        if isinstance(vid, bool) or not isinstance(vid, int) or not 0 <= vid <= 21:
            raise InvalidInput(f"{where}: `VisemeId` must be an integer 0-21, got {json.dumps(vid)}")
        events.append((t, str(vid)))
        wheres.append(where)
    monotonic(events, lambda k: wheres[k])
    return events_to_triples(events, SIL["azure"], "azure visemes")
