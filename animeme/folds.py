"""Validation splits inside a training corpus: random (``_split``), of words the fit part never had
(``word_folds``) and of a phone it never had (``phone_folds``); ``animeme.tuning`` ranks its
stages on them. Deterministic: words and phones are taken in sha1 order, never by their data.
"""

from __future__ import annotations

import hashlib

import numpy as np

from animeme.corpus import Corpus
from animeme.phones import SIL, SP
from animeme.visemes import looks_alike, substitute


def _split(n: int, val_share: float, seed: int) -> tuple[list[int], list[int]]:
    rng = np.random.default_rng(seed)
    order = rng.permutation(n)
    n_val = max(1, int(round(n * val_share))) if n >= 4 else 0
    return sorted(order[n_val:].tolist()), sorted(order[:n_val].tolist())


def _word_key(word: str) -> str:
    return hashlib.sha1(word.encode("utf-8")).hexdigest()


def word_split(corpus: Corpus, val_share: float) -> tuple[list[int], list[int], list[str]]:
    """(fit, validation, words): the utterances holding any of ``words`` are the validation
    part, the rest the fit part; unseen words inside a training corpus.

    The words are taken in a fixed pseudo-random order (sha1 of the word, so no word is
    preferred and the choice never looks at any data but the transcripts), each kept when the
    utterances holding the words kept so far and it stay within ``val_share`` of the corpus.
    Words are the transcript's whitespace-separated tokens, lower case. Empty lists when no
    utterance has a transcript. The first fold of ``word_folds``.
    """
    folds = word_folds(corpus, val_share, 1)
    return folds[0] if folds else ([], [], [])


def word_folds(corpus: Corpus, val_share: float, n_folds: int) -> list[tuple[list[int], list[int], list[str]]]:
    """Up to ``n_folds`` word validations ``(fit, validation, words)`` with disjoint word sets.

    Fold k takes, like ``word_split``, the words in sha1 order that no earlier fold took, each
    kept while its fold's utterances stay within ``val_share`` of the corpus (an utterance may
    be in several folds' validation parts: GRID's sentences hold six words). A fold holding no
    utterance ends the list (so it may be shorter than ``n_folds``; empty without transcripts).
    """
    holders: dict[str, set[int]] = {}
    for i, u in enumerate(corpus.utterances):
        for w in set((u.transcript or "").lower().split()):
            holders.setdefault(w, set()).add(i)
    cap = int(round(val_share * len(corpus.utterances)))
    order = sorted(holders, key=_word_key)
    taken: set[str] = set()
    folds = []
    for _ in range(n_folds):
        held: set[int] = set()
        words = []
        for w in order:
            if w not in taken and len(held | holders[w]) <= cap:
                held |= holders[w]
                words.append(w)
        if not held:
            break
        taken.update(words)
        folds.append(([i for i in range(len(corpus.utterances)) if i not in held], sorted(held), sorted(words)))
    return folds


def phone_folds(corpus: Corpus, val_share: float, n_folds: int) -> list[tuple[list[int], list[int], list[str]]]:
    """Up to ``n_folds`` validations of a phone the fit part never had ``(fit, validation, [phone])``.

    A phone qualifies when the utterances holding it stay within ``val_share`` of the corpus
    and its stand-in among the phones of the other utterances (``visemes.substitute``) does not
    look alike (``visemes.looks_alike``: those stand in as they are, nothing to choose); the
    phones are taken in sha1 order (as ``word_folds``' words). The utterances holding it are
    the validation part, the rest the fit part: there the phone is missing as Y, HH or ER are
    from GRID's corpus on free text.
    """
    holders: dict[str, set[int]] = {}
    for i, u in enumerate(corpus.utterances):
        for p, _, _ in u.phones:
            holders.setdefault(p, set()).add(i)
    cap = int(round(val_share * len(corpus.utterances)))
    folds = []
    for p in sorted(holders, key=_word_key):
        if len(folds) >= n_folds:
            break
        held = holders[p]
        if p in (SIL, SP) or len(held) > cap:
            continue
        rest = {q for q, h in holders.items() if h - held}
        used = substitute(p, rest)
        if used is None or looks_alike(p, used):
            continue
        folds.append(([i for i in range(len(corpus.utterances)) if i not in held], sorted(held), [p]))
    return folds
