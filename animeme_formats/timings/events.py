"""What the event formats share: start-time events -> units, and the checks of a time."""

from __future__ import annotations

import json

from animeme.errors import InvalidInput

LAST_UNIT_S = 0.12
SIL = {"polly": "sil", "azure": "0", "rhubarb": "X"}

Triples = list[tuple[str, float, float]]


def events_to_triples(events: list[tuple[float, str]], sil: str, where: str) -> Triples:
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


def check_time(t, where: str, field: str) -> float:
    if isinstance(t, bool) or not isinstance(t, (int, float)):
        raise InvalidInput(f"{where}: `{field}` must be a number, got {json.dumps(t)}")
    if not (t >= 0 and t < 1e12):
        raise InvalidInput(f"{where}: `{field}` must be a finite time >= 0, got {t}")
    return float(t)


def monotonic(events: list[tuple[float, str]], where_of) -> None:
    for k in range(1, len(events)):
        if events[k][0] < events[k - 1][0]:
            raise InvalidInput(f"{where_of(k)}: time {events[k][0]:.3f} s is before the previous "
                               f"event's {events[k - 1][0]:.3f} s; events must be in time order")


