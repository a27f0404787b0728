"""Contexts of English text and of corpora: a recording script, and a corpus's coverage.

The contexts are the model's (``animeme.tables``): the diphone ``a-b`` (a phone and the one
before it: the ``biphone`` level) and the triphone ``a-b+c``, over the phones of the text read
as the text path reads it (numbers spelled out, the CMU dictionary, letter-to-sound for the
rest; ``animeme_formats.lexicon``), with a pause (SIL) at both ends of a sentence. Pauses inside
a corpus utterance (SP) count as SIL.

``choose_script`` picks sentences from a list, greedily, by the contexts each adds per second
of speech, each weighted by the fourth root of its frequency (frequent contexts first, rare
ones still worth a take), the first occurrence of a context counting 1, the next 1/2, 1/4,
until it has been recorded ``target`` times (the tables use a context from ``min_count`` = 2
occurrences; 3 leaves one for held-out checks).
A sentence may be chosen again once every new one adds less than it. ``coverage`` says of
the phones of a reference text (free English) which level a corpus would give each: its
triphone, its diphone, the phone alone (each counted ``min_count`` times), or none.
"""

from __future__ import annotations

import random
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from animeme.phones import SIL, SP
from animeme.tables import bi_key, tri_key

PHONES_PER_S = 12.0        # phones per second of read English (10-14/s is usual)
TAKE_PAUSE_S = 1.0         # silence recorded before and after each sentence (the neutral face)
TRIPHONE_WEIGHT = 0.5      # a triphone's weight beside a diphone's in the script's gain


@dataclass(frozen=True)
class Sentence:
    text: str
    phones: tuple[str, ...]           # with SIL at both ends

    @property
    def seconds(self) -> float:
        """Estimated length of the take: the phones read at ``PHONES_PER_S`` plus the pauses."""
        return (len(self.phones) - 2) / PHONES_PER_S + 2 * TAKE_PAUSE_S


def sentence_phones(text: str) -> tuple[str, ...]:
    """The phones ``text`` is read as, with SIL at both ends (pauses inside dropped)."""
    from animeme_audio.normalize import spoken_words
    from animeme_formats.lexicon import pronounce

    return (SIL, *(p for w in spoken_words(text) for p in pronounce(w)[0]), SIL)


def contexts(phones: Sequence[str]) -> tuple[Counter, Counter]:
    """(diphones, triphones) counted over one phone sequence; SP counts as SIL."""
    ph = [SIL if p == SP else p for p in phones]
    di = Counter(bi_key(a, b) for a, b in zip(ph, ph[1:]))
    tri = Counter(tri_key(a, b, c) for a, b, c in zip(ph, ph[1:], ph[2:]))
    return di, tri


def pooled(seqs: Iterable[Sequence[str]]) -> tuple[Counter, Counter, Counter]:
    """(phones, diphones, triphones) pooled over phone sequences (pauses not counted as phones)."""
    uni, di, tri = Counter(), Counter(), Counter()
    for s in seqs:
        d, t = contexts(s)
        uni.update(p for p in s if p not in (SIL, SP))
        di.update(d)
        tri.update(t)
    return uni, di, tri


def frequencies(sentences: Sequence[Sentence]) -> dict[str, float]:
    """Relative frequency of every diphone and triphone of ``sentences`` (each kind sums to 1)."""
    _, di, tri = pooled(s.phones for s in sentences)
    out = {k: v / sum(di.values()) for k, v in di.items()}
    out.update({k: TRIPHONE_WEIGHT * v / sum(tri.values()) for k, v in tri.items()})
    return out


def choose_script(pool: Sequence[Sentence], seconds: float, weights: dict[str, float],
                  target: int = 3) -> list[Sentence]:
    """Sentences of ``pool`` (repeats allowed) filling ``seconds``, chosen greedily by the
    weighted contexts each still adds (each context counts up to ``target`` times) per second."""
    ctx = [_keys(s) for s in pool]
    have: Counter = Counter()
    script, used = [], 0.0
    while True:
        fits = [i for i, s in enumerate(pool) if used + s.seconds <= seconds]
        if not fits:
            return script
        gain = [sum(weights.get(k, 0.0) ** 0.25 * _worth(have[k], n, target) for k, n in ctx[i].items())
                / pool[i].seconds for i in fits]
        best = max(range(len(fits)), key=lambda j: (gain[j], -fits[j]))
        s = pool[fits[best]]
        script.append(s)
        have.update(ctx[fits[best]])
        used += s.seconds


def _worth(have: int, n: int, target: int) -> float:
    """What ``n`` more occurrences of a context add when it has ``have``: the first counts 1, the
    next 1/2, 1/4, ... up to ``target`` (a new context before a third take of a known one)."""
    return sum(0.5 ** i for i in range(have, min(have + n, target)))


def random_script(pool: Sequence[Sentence], seconds: float, seed: int) -> list[Sentence]:
    """Sentences of ``pool`` in a random order (no repeats until all are used) filling ``seconds``."""
    rng = random.Random(seed)
    out, used = [], 0.0
    while True:
        order = list(pool)
        rng.shuffle(order)
        for s in order:
            if used + s.seconds > seconds:
                return out
            out.append(s)
            used += s.seconds


def _keys(s: Sentence) -> Counter:
    d, t = contexts(s.phones)
    return d + t


def script_figures(script: Sequence[Sentence]) -> dict:
    """Length, sentences and distinct contexts of a script (and per minute)."""
    uni, di, tri = pooled(s.phones for s in script)
    minutes = sum(s.seconds for s in script) / 60.0
    return {"minutes": round(minutes, 2), "takes": len(script),
            "distinct_sentences": len({s.text for s in script}), "phones": sum(uni.values()),
            "distinct_phones": len(uni), "distinct_diphones": len(di), "distinct_triphones": len(tri),
            "diphones_per_minute": round(len(di) / max(minutes, 1e-9), 2),
            "diphones_recorded_2x": sum(1 for v in di.values() if v >= 2),
            "triphones_recorded_2x": sum(1 for v in tri.values() if v >= 2)}


def coverage(corpus_phones: Iterable[Sequence[str]], reference: Sequence[Sentence],
             min_count: int = 2) -> dict:
    """Which contexts of the ``reference`` text a corpus (its utterances' phone sequences)
    covers, and the level each reference phone would get: ``triphone``, ``biphone`` (the
    diphone with the phone before), ``phone`` (the phone alone) with ``min_count``
    occurrences each, or ``none`` (the corpus lacks the phone)."""
    c_uni, c_di, c_tri = pooled(corpus_phones)
    r_uni, r_di, r_tri = pooled(s.phones for s in reference)
    levels: Counter = Counter()
    for s in reference:
        ph = s.phones
        for a, b, c in zip(ph, ph[1:], ph[2:]):
            levels[_level(a, b, c, c_uni, c_di, c_tri, min_count)] += 1
    n = sum(levels.values())
    return {
        "min_count": min_count,
        "corpus": {"phones": sum(c_uni.values()), "distinct_phones": len(c_uni),
                   "distinct_diphones": len(c_di), "distinct_triphones": len(c_tri)},
        "reference": {"sentences": len(reference), "phones": n, "distinct_diphones": len(r_di),
                      "distinct_triphones": len(r_tri)},
        "diphones": _covered(r_di, c_di, min_count),
        "triphones": _covered(r_tri, c_tri, min_count),
        "levels": {lv: {"phones": levels[lv], "share": round(levels[lv] / max(n, 1), 4)}
                   for lv in ("triphone", "biphone", "phone", "none")},
        "missing_phones": sorted(set(r_uni) - set(c_uni)),
        "most_frequent_uncovered_diphones": [k for k, _ in r_di.most_common()
                                             if c_di[k] < min_count][:20],
    }


def _level(a, b, c, uni, di, tri, min_count) -> str:
    if tri[tri_key(a, b, c)] >= min_count:
        return "triphone"
    if di[bi_key(a, b)] >= min_count:
        return "biphone"
    return "phone" if uni[b] >= 1 else "none"


def _covered(ref: Counter, got: Counter, min_count: int) -> dict:
    """Of the reference's context types (and occurrences), the share the corpus has at all and
    ``min_count`` times."""
    n_tok = sum(ref.values())
    seen = [k for k in ref if got[k] >= 1]
    enough = [k for k in ref if got[k] >= min_count]
    return {"types": len(ref), "seen": len(seen), "seen_share": round(len(seen) / max(len(ref), 1), 4),
            "enough": len(enough), "enough_share": round(len(enough) / max(len(ref), 1), 4),
            "occurrences_enough_share": round(sum(ref[k] for k in enough) / max(n_tok, 1), 4)}
