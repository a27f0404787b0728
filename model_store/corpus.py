"""Corpora on disk (the in-memory ``Corpus`` and its validation are ``animeme.corpus``).

A corpus is a directory (documented in docs/ARCHITECTURE.md):

- ``corpus.json``: format tag, version, the channel sets (kind, channel names, meta), the
  default channel set and the utterance list (id, fps, frames, transcript, audio);
- ``ID.SET.npy``: the (T, C) float32 frames of utterance ID in channel set SET;
- ``ID.align.json``: ``{"phones": [[phone, start_s, end_s], ...], "words": [...]}``.

Loading validates everything once and names the utterance and the problem.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from animeme.corpus import KINDS, Corpus, Utterance, validate_utterance
from animeme.errors import CorpusError

FORMAT = "animeme-corpus"
VERSION = 1


def write_corpus(
    path: str | os.PathLike,
    corpora: Corpus | Mapping[str, Corpus],
    default: str | None = None,
) -> Path:
    """Write one corpus, or several channel sets over the same utterances, to ``path``."""
    path = Path(path)
    sets = {corpora.channel_set: corpora} if isinstance(corpora, Corpus) else dict(corpora)
    if not sets:
        raise CorpusError("nothing to write: no channel sets")
    first = next(iter(sets.values()))
    for name, c in sets.items():
        if c.ids != first.ids:
            raise CorpusError(f"channel set {name!r} has other utterances than {first.channel_set!r}")
    path.mkdir(parents=True, exist_ok=True)
    for name, c in sets.items():
        for u in c.utterances:
            np.save(path / f"{u.id}.{name}.npy", np.asarray(u.X, dtype=np.float32))
    for u in first.utterances:
        align = {"phones": [list(p) for p in u.phones], "words": [list(w) for w in u.words]}
        (path / f"{u.id}.align.json").write_text(json.dumps(align))
    manifest = {
        "format": FORMAT,
        "version": VERSION,
        "synthetic": any(c.synthetic for c in sets.values()),
        "default_channel_set": default or first.channel_set,
        "channel_sets": {
            n: {"kind": c.kind, "channels": list(c.channels), "meta": c.meta} for n, c in sets.items()
        },
        "utterances": [
            {"id": u.id, "fps": u.fps, "frames": u.n_frames, "transcript": u.transcript, "audio": u.audio}
            for u in first.utterances
        ],
    }
    tmp = path / "corpus.json.tmp"
    tmp.write_text(json.dumps(manifest, indent=1))
    tmp.replace(path / "corpus.json")
    return path


def read_manifest(path: str | os.PathLike) -> dict:
    """The validated ``corpus.json`` of the corpus directory ``path``."""
    mpath = Path(path) / "corpus.json"
    if not mpath.is_file():
        raise CorpusError(f"{path}: not a corpus directory (no corpus.json)")
    try:
        m = json.loads(mpath.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise CorpusError(f"{mpath}: not valid JSON ({exc})") from None
    if not isinstance(m, dict) or m.get("format") != FORMAT:
        raise CorpusError(f"{mpath}: `format` must be {FORMAT!r}")
    if m.get("version") != VERSION:
        raise CorpusError(f"{mpath}: unsupported corpus `version` {m.get('version')!r}; supported: {VERSION}")
    if not isinstance(m.get("channel_sets"), dict) or not m["channel_sets"]:
        raise CorpusError(f"{mpath}: `channel_sets` must be a non-empty object")
    if not isinstance(m.get("utterances"), list):
        raise CorpusError(f"{mpath}: `utterances` must be a list")
    return m


def load_corpus(path: str | os.PathLike, channel_set: str | None = None, kind: str | None = None) -> Corpus:
    """Load and validate the corpus at ``path``.

    ``channel_set`` picks a set by name; ``kind`` ("points" or "weights") picks the first set
    of that kind; otherwise the default set.
    """
    path = Path(path)
    m = read_manifest(path)
    name = _pick_set(m, channel_set, kind, path)
    cs = m["channel_sets"][name]
    if cs.get("kind") not in KINDS:
        raise CorpusError(f"{path}: channel set {name!r} `kind` must be one of {KINDS}, got {cs.get('kind')!r}")
    channels = list(cs.get("channels") or [])
    if not channels:
        raise CorpusError(f"{path}: channel set {name!r} has no `channels`")
    utts = [_load_utterance(path, entry, name, len(channels)) for entry in m["utterances"]]
    if not utts:
        raise CorpusError(f"{path}: the corpus has no utterances")
    seen: set[str] = set()
    for u in utts:
        if u.id in seen:
            raise CorpusError(f"{path}: utterance id {u.id!r} appears twice")
        seen.add(u.id)
    return Corpus(cs["kind"], channels, utts, dict(cs.get("meta") or {}), name, bool(m.get("synthetic")))


def _pick_set(m: dict, channel_set: str | None, kind: str | None, path: Path) -> str:
    sets = m["channel_sets"]
    if channel_set is not None:
        if channel_set not in sets:
            raise CorpusError(f"{path}: no channel set {channel_set!r}; available: {sorted(sets)}")
        return channel_set
    if kind is not None:
        for n, cs in sets.items():
            if cs.get("kind") == kind:
                return n
        raise CorpusError(f"{path}: no channel set of kind {kind!r}; available: "
                          f"{ {n: cs.get('kind') for n, cs in sets.items()} }")
    name = m.get("default_channel_set") or next(iter(sets))
    if name not in sets:
        raise CorpusError(f"{path}: `default_channel_set` {name!r} is not among {sorted(sets)}")
    return name


def _load_utterance(path: Path, entry: dict, set_name: str, n_channels: int) -> Utterance:
    if not isinstance(entry, dict) or not isinstance(entry.get("id"), str) or not entry["id"]:
        raise CorpusError(f"{path}: every utterance needs a string `id`, got {entry!r}")
    uid = entry["id"]
    if "/" in uid or "\\" in uid or uid.startswith("."):
        raise CorpusError(f"{path}: utterance id {uid!r} must be a plain file name")
    fpath = path / f"{uid}.{set_name}.npy"
    apath = path / f"{uid}.align.json"
    for p in (fpath, apath):
        if not p.is_file():
            raise CorpusError(f"utterance {uid!r}: missing file {p.name}")
    try:
        X = np.load(fpath, allow_pickle=False)
    except (ValueError, OSError) as exc:
        raise CorpusError(f"utterance {uid!r}: {fpath.name} is not a readable .npy array ({exc})") from None
    try:
        align = json.loads(apath.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise CorpusError(f"utterance {uid!r}: {apath.name} is not valid JSON ({exc})") from None
    if not isinstance(align, dict) or not isinstance(align.get("phones"), list):
        raise CorpusError(f"utterance {uid!r}: {apath.name} needs a `phones` list")
    words = [tuple(w) for w in align.get("words") or []]
    u = Utterance(uid, entry.get("fps"), X, align["phones"], entry.get("transcript"), entry.get("audio"), words)
    return validate_utterance(u, n_channels)


def read_split(path: str | Path) -> tuple[list[str], list[str]]:
    """``(train, heldout)`` ids of a split JSON; raises InvalidInput naming the problem."""
    try:
        doc = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise CorpusError(f"`split`: cannot read {path} ({exc})") from None
    if not isinstance(doc, dict) or not all(isinstance(doc.get(k), list) for k in ("train", "heldout")):
        raise CorpusError(f"`split`: {path} must be {{\"heldout\": [...], \"train\": [...]}}")
    overlap = set(doc["train"]) & set(doc["heldout"])
    if overlap:
        raise CorpusError(f"`split`: ids in both train and heldout: {sorted(overlap)[:10]}")
    return list(doc["train"]), list(doc["heldout"])


def split_corpus(corpus: str | Path, split: str | Path, prefix: str | Path | None = None) -> dict[str, int]:
    """Write ``PREFIX_train`` and ``PREFIX_heldout`` (every channel set) from ``corpus``.

    Split ids the corpus lacks (skipped at ingest) are left out; corpus ids the split does not
    list go to neither part. Returns ``{path: n_utterances}``.
    """
    train, held = read_split(split)
    m = read_manifest(corpus)
    sets = {name: load_corpus(corpus, channel_set=name) for name in m["channel_sets"]}
    have = set(next(iter(sets.values())).ids)
    prefix = str(prefix or str(corpus).rstrip("/"))
    out = {}
    for part, ids in (("train", train), ("heldout", held)):
        keep = [i for i in ids if i in have]
        if not keep:
            raise CorpusError(f"`split`: none of the {part} ids are in {corpus}")
        path = f"{prefix}_{part}"
        write_corpus(path, {n: c.subset(keep) for n, c in sets.items()},
                     default=m.get("default_channel_set"))
        out[path] = len(keep)
    return out


def words_split(corpus: str | Path, words: Sequence[str]) -> dict:
    """The unseen-words split of ``corpus``: every utterance whose transcript contains any of
    ``words`` (case-insensitive, whole words) is held out, the rest is training.

    The proxy for free text that can be scored against captured truth: a model built from the
    training part has never seen these words, so many of their triphones are new to it.
    Returns the split document (``{"corpus", "method", "words", "heldout", "train"}``, the
    ``read_split`` form); an utterance without a transcript is an error naming it.
    """
    held_words = sorted({w.strip().lower() for w in words if w.strip()})
    if not held_words:
        raise CorpusError("`words`: give at least one word to hold out")
    train, held = [], []
    for u in read_manifest(corpus)["utterances"]:
        if not isinstance(u.get("transcript"), str):
            raise CorpusError(f"`words`: utterance {u.get('id')!r} of {corpus} has no transcript")
        (held if set(u["transcript"].lower().split()) & set(held_words) else train).append(u["id"])
    if not held or not train:
        raise CorpusError(f"`words`: holding out {held_words} leaves {len(train)} training and "
                          f"{len(held)} held-out utterances; both parts must be non-empty")
    return {"corpus": Path(corpus).name, "method": "hold out every utterance whose transcript "
            "contains any of `words` (animeme split-corpus --hold-out-words)",
            "words": held_words, "heldout": sorted(held), "train": sorted(train)}
