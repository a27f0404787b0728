"""Phone timings -> Rhubarb Lip Sync mouth cues, by Rhubarb 1.14's own animation rules.

A Rhubarb cue is not a relabelled phone: Rhubarb splits diphthongs, starts the closed-lips
shape A of a P or B *before* the phone (the occlusion), resolves the many consonants that
allow several shapes by closeness to the shape before, anticipates vowels, and fills short
pauses. The model's ``visemes:rhubarb`` inventory is learned from the training corpus
labelled this way (``animeme.assemble``), so that its shape trajectories are what a Rhubarb
cue means in time, not what the phone under it looks like.

This is a re-implementation from Rhubarb's documented behaviour and its rule tables
(``rhubarb/src/animation``: ``animationRules.cpp`` shape sets per phone and the effort order,
``ShapeRule.cpp``, ``roughAnimation.cpp``, ``pauseAnimation.cpp``), in integer centiseconds
as Rhubarb works. Simulated: the per-phone shape sets with the diphthong split at 60 % and the
plosive occlusion before the phone, later rules overwriting earlier ones where they overlap,
the forward pass choosing each set's shape closest to the previous (relaxed) shape, the
backward vowel anticipation (at most 20 cs, while the basic shape stays), joining equal
neighbours, and the pause shapes (< 12 cs: hold; <= 35 cs: relax; longer: X). Not simulated:
Rhubarb's timing optimisation (its 7-8 cs minimum shape length), tween insertion (e.g. C
between D and A) and the static-segment avoidance; they move cue edges by a few centiseconds.
A shift of the cues (all, or the A cues only, -60..+60 ms) was tried on validation inside the
training part (``bench/audio.py validate --part rhubarb``) and none beat the cues as given.

Silence (``SIL``, ``SP``) is what Rhubarb sees as no phone: a gap with shape X.

A model built so says ``meta["rhubarb_labels"] == RHUBARB_LABELS``; models built before it
(no such key) hold ``visemes:rhubarb`` tables of phones relabelled by ``animeme.visemes.RHUBARB``
and work as before.
"""

from __future__ import annotations

from collections.abc import Sequence

from animeme.phones import BILABIALS, REDUCED, VOWELS

SHAPES = "ABCDEFGHX"
ANY = SHAPES
ANY_OPEN = "BCDEFGH"
# For each shape, every shape in ascending order of the effort to move to it (Rhubarb's
# effort matrix): a set is resolved to its first member in the row of the shape before.
EFFORT: dict[str, str] = {
    "A": "AXGBCHEDF", "B": "BGAXCHEDF", "C": "CHBGDAXEF", "D": "DCHBGAXEF",
    "E": "ECHBGAXDF", "F": "FBGAXCHED", "G": "GABCHXEDF", "H": "HCBGDAXEF",
    "X": "XAGBCHEDF",
}
BASIC: dict[str, str] = dict(zip(SHAPES, "ABCDEFACA"))     # G, X look like A; H like C
RELAX: dict[str, str] = dict(zip(SHAPES, "ABBCCBXBX"))     # the shape a mouth relaxes to
MAX_ANTICIPATION_CS = 20
SILENT = frozenset({"SIL", "SP"})
RHUBARB_LABELS = "rhubarb-1.14-rules"

Rule = tuple[int, int, str]                 # (start, end) in cs relative to the phone, shape set


def shape_sets(phone: str, d: int, prev_d: int) -> list[Rule]:
    """Rhubarb's shape sets for one phone of ``d`` centiseconds after an item of ``prev_d``.

    Times are relative to the phone's start; a plosive's occlusion starts before it (< 0).
    """
    def single(s: str) -> list[Rule]:
        return [(0, d, s)]

    def diphthong(a: str, b: str) -> list[Rule]:
        split = int(d * 0.6)
        return [(0, split, a), (split, d, b)]

    def plosive(a: str, b: str) -> list[Rule]:
        occlusion = min(max(prev_d // 2, 4), 12)
        return [(-occlusion, 0, a), (0, d, b)]

    table = {
        "AO": lambda: single("E"), "AA": lambda: single("D"), "IY": lambda: single("B"),
        "UW": lambda: single("F"), "EH": lambda: single("C"), "IH": lambda: single("B"),
        "UH": lambda: single("F"), "AE": lambda: single("C"),
        "AH": lambda: single("C" if d < 20 else "D"),
        "EY": lambda: diphthong("C", "B"),
        "AY": lambda: diphthong("C", "B") if d < 20 else diphthong("D", "B"),
        "OW": lambda: diphthong("E", "F"),
        "AW": lambda: diphthong("C", "E") if d < 30 else diphthong("D", "E"),
        "OY": lambda: diphthong("E", "B"),
        "ER": lambda: single("BC" if d < 7 else "E"),
        "P": lambda: plosive("A", ANY), "B": lambda: plosive("A", ANY),
        "T": lambda: plosive("BF", ANY_OPEN), "D": lambda: plosive("BF", ANY_OPEN),
        "K": lambda: plosive("BCEFH", ANY_OPEN), "G": lambda: plosive("BCEFH", ANY_OPEN),
        "F": lambda: single("G"), "V": lambda: single("G"),
        "HH": lambda: single(ANY), "M": lambda: single("A"),
        "N": lambda: single("BCFH"), "NG": lambda: single("BCEF"),
        "L": lambda: single("BEFH" if d < 20 else "H"),
        "R": lambda: single("BEF"), "Y": lambda: single("BCF"), "W": lambda: single("F"),
    }
    for p in ("CH", "JH", "TH", "DH", "S", "Z", "SH", "ZH"):
        table[p] = lambda: single("BF")
    return table[REDUCED.get(phone, phone)]()       # Rhubarb knows no stress


def closest(reference: str, shapes: str) -> str:
    """The shape of ``shapes`` that takes the least effort from ``reference``."""
    return next(s for s in EFFORT[reference] if s in shapes)


def _overwrite(timeline: list, start: int, end: int, item: tuple) -> list:
    """``timeline`` (contiguous ``(start, end, *value)`` items) with [start, end) set to ``item``."""
    start, end = max(start, timeline[0][0]), min(end, timeline[-1][1])
    if end <= start:
        return timeline
    left = [(a, min(b, start), *v) for a, b, *v in timeline if a < start]
    right = [(max(a, end), b, *v) for a, b, *v in timeline if b > end]
    return left + [(start, end, *item)] + right


def _rules(phones: Sequence[tuple[str, int, int]]) -> list[tuple[int, int, str, str | None]]:
    """Rhubarb's shape-rule timeline: ``(start, end, shape set, phone or None)``."""
    timeline = [(phones[0][1], phones[-1][2], "X", None)]
    prev_d = 0
    for p, s, e in phones:
        if p not in SILENT:
            for a, b, shapes in shape_sets(p, e - s, prev_d):
                timeline = _overwrite(timeline, s + a, s + b, (shapes, p))
        prev_d = e - s
    return timeline


def _animate_rough(rules: list) -> list[str]:
    """One shape per rule: forward by least effort from the relaxed previous shape, then back
    from each single-shape vowel over at most 20 cs while the basic shape stays the same."""
    shapes = [""] * len(rules)
    reference, last_anticipated = "X", None
    for i, (start, _, options, phone) in enumerate(rules):
        shape = shapes[i] = closest(reference, options)
        anticipate = phone in VOWELS and len(options) == 1
        if anticipate:
            reference = shape
            for j in range(i - 1, -1, -1):
                if rules[j][0] == last_anticipated or start - rules[j][0] > MAX_ANTICIPATION_CS:
                    break
                shapes[j] = closest(reference, rules[j][2])
                if BASIC[shapes[j]] != BASIC[shape]:
                    break
                reference = shapes[j]
            last_anticipated = start
        reference = shape if anticipate else RELAX[shape]
    return shapes


def _join(cues: list[tuple[int, int, str, tuple]]) -> list[tuple[int, int, str, tuple]]:
    """Equal neighbouring shapes made one cue (their source phones kept, in order)."""
    out: list[tuple[int, int, str, tuple]] = []
    for s, e, shape, src in cues:
        if e <= s:
            continue
        if out and out[-1][2] == shape:
            out[-1] = (out[-1][0], e, shape, out[-1][3] + src)
        else:
            out.append((s, e, shape, src))
    return out


def pause_shape(previous: str, following: str, d: int) -> str:
    """The shape Rhubarb shows in a pause of ``d`` cs between two shapes."""
    if d < 12:
        return previous
    if d <= 35:
        current = previous
        while True:
            relaxed = RELAX[current]
            if relaxed != following:
                return relaxed
            if relaxed == current:
                break
            current = relaxed
    return "X"


def rhubarb_cues(phones: Sequence[tuple[str, float, float]]) -> list[tuple[str, float, float, tuple[str, ...]]]:
    """Rhubarb 1.14's mouth cues for timed phones, as Rhubarb's rules would make them.

    Parameters
    ----------
    phones : ``(phone, start_s, end_s)`` tiling an utterance (canonical phones, SIL/SP silence).

    Returns
    -------
    ``(shape, start_s, end_s, source phones)`` cues tiling the same span, times on Rhubarb's
    centisecond grid; ``source phones`` are the phones whose rules made the cue (empty for a
    pause).
    """
    cs = [(p, round(s * 100), round(e * 100)) for p, s, e in phones]
    rules = _rules(cs)
    rough = [(s, e, shape, () if ph is None else (ph,))
             for (s, e, _, ph), shape in zip(rules, _animate_rough(rules))]
    cues = _join(rough)
    paused = [(s, e, pause_shape(cues[k - 1][2], cues[k + 1][2], e - s), ())
              if shape == "X" and 0 < k < len(cues) - 1 else (s, e, shape, src)
              for k, (s, e, shape, src) in enumerate(cues)]
    return [(shape, s / 100, e / 100, src) for s, e, shape, src in _join(paused)]


def occurrence_label(shape: str, sources: tuple[str, ...]) -> str:
    """The label a cue's occurrence is collected under (``animeme.animemes``).

    A closed-lips cue A is labelled by the bilabial that made it (``M`` for an A without one,
    e.g. a pause held after a closure), so that its closure keypose is searched as a
    bilabial phone's is; every other shape is ``rh:SHAPE`` (Rhubarb's B, D, F, G would
    otherwise collide with phone names). :func:`unit` maps the label to the shape.
    """
    if shape == "A":
        return next((p for p in sources if p in BILABIALS), "M")
    return f"rh:{shape}"


def unit(label: str) -> str:
    """The Rhubarb shape an :func:`occurrence_label` stands for."""
    return "A" if label in BILABIALS else label.removeprefix("rh:")
