"""``ingest-arkit``: Live Link Face CSV takes + phone alignments -> a weight corpus.

Live Link Face (Epic Games' iPhone capture app) writes one CSV per take:
``Timecode,BlendShapeCount,EyeBlinkLeft,...,TongueOut[,HeadYaw,...,RightEyeRoll]`` with the
timecode as ``HH:MM:SS:FF.fff`` (FF = frame number at the take's frame rate, with a sub-frame
fraction). The alignment beside each take (same stem) is either a Praat TextGrid with a
``phones`` tier as the Montreal Forced Aligner writes it (empty intervals = silence, ``spn`` =
unknown speech, stress digits), or our phoneme JSON ``{"phonemes": [{"phoneme", "start",
"end"}]}``. Frames are resampled onto a uniform grid at the take's frame rate.
"""

from __future__ import annotations

import csv
import json
import os
from collections import Counter
from pathlib import Path

import numpy as np

from animeme.errors import AnimemeError, CaptureError
from model_store.capture.align import tile_phones
from animeme.arkit import ARKIT_NAMES, arkit_name

COMMON_RATES = (24.0, 25.0, 30.0, 48.0, 50.0, 60.0)
ALIGN_SUFFIXES = (".TextGrid", ".textgrid", ".phonemes.json", ".json")


def parse_timecode(tc: str, fps: float) -> float:
    """``HH:MM:SS:FF(.fff)`` (or ``HH:MM:SS.sss``) -> seconds at ``fps``."""
    parts = tc.strip().split(":")
    try:
        if len(parts) == 4:
            h, m, s, f = parts
            return int(h) * 3600 + int(m) * 60 + int(s) + float(f) / fps
        if len(parts) == 3:
            h, m, s = parts
            return int(h) * 3600 + int(m) * 60 + float(s)
    except ValueError:
        pass
    raise CaptureError(f"timecode {tc!r} is not HH:MM:SS:FF(.fff) or HH:MM:SS.sss")


def infer_fps(timecodes: list[str]) -> float:
    """The frame rate implied by the largest frame field: the smallest common rate above it."""
    frames = [float(tc.strip().split(":")[3]) for tc in timecodes if tc.count(":") == 3]
    if not frames:
        raise CaptureError("cannot infer the frame rate from the timecodes; pass `fps`")
    top = max(frames)
    for r in COMMON_RATES:
        if top < r:
            return r
    raise CaptureError(f"timecode frame field reaches {top:g}: not a known rate; pass `fps`")


def read_livelink_csv(path: str | os.PathLike, fps: float | None = None) -> tuple[np.ndarray, float]:
    """A Live Link Face CSV -> ``(W, fps)``: W (T, 52) in ``ARKIT_NAMES`` order, on a uniform
    grid ``k / fps`` from the first row, clipped to [0, 1].

    Raises CaptureError naming the file and the missing columns or the bad row.
    """
    path = Path(path)
    with open(path, newline="", encoding="utf-8-sig") as f:
        rows = list(csv.reader(f))
    if len(rows) < 2:
        raise CaptureError(f"{path.name}: no data rows")
    header = [h.strip() for h in rows[0]]
    if not header or header[0].lower() != "timecode":
        raise CaptureError(f"{path.name}: first column must be `Timecode`, got {header[:1]}")
    cols = {arkit_name(h): i for i, h in enumerate(header) if arkit_name(h)}
    missing = [n for n in ARKIT_NAMES if n not in cols]
    if missing:
        raise CaptureError(f"{path.name}: missing ARKit columns: {' '.join(missing)}")
    data = [r for r in rows[1:] if r and r[0].strip()]
    fps = fps or infer_fps([r[0] for r in data])
    t = np.array([parse_timecode(r[0], fps) for r in data])
    try:
        V = np.array([[float(r[cols[n]]) for n in ARKIT_NAMES] for r in data])
    except (ValueError, IndexError) as exc:
        raise CaptureError(f"{path.name}: a row has a missing or non-numeric value ({exc})") from None
    return _uniform(t - t[0], V, fps, path.name), fps


def _uniform(t: np.ndarray, V: np.ndarray, fps: float, name: str) -> np.ndarray:
    order = np.argsort(t, kind="stable")
    t, V = t[order], V[order]
    keep = np.concatenate([[True], np.diff(t) > 1e-9])  # repeated timecodes: keep the first
    t, V = t[keep], V[keep]
    if len(t) < 2:
        raise CaptureError(f"{name}: fewer than 2 distinct timecodes")
    grid = np.arange(int(np.floor(t[-1] * fps + 1e-6)) + 1) / fps
    W = np.stack([np.interp(grid, t, V[:, j]) for j in range(V.shape[1])], axis=1)
    return np.clip(W, 0.0, 1.0)


def read_textgrid(path: str | os.PathLike, tier: str = "phones") -> tuple[list, list]:
    """Phones and words ``[(label, start, end)]`` of a Praat TextGrid (MFA layout)."""
    from praatio import textgrid

    try:
        tg = textgrid.openTextgrid(str(path), includeEmptyIntervals=True, reportingMode="silence")
    except Exception as exc:  # noqa: BLE001 -- praatio raises many types on bad files
        raise CaptureError(f"{Path(path).name}: not a readable TextGrid ({exc})") from None
    names = tg.tierNames
    if tier not in names:
        raise CaptureError(f"{Path(path).name}: no {tier!r} tier; tiers: {list(names)}")
    phones = [(e.label, e.start, e.end) for e in tg.getTier(tier).entries]
    words = []
    if "words" in names:
        words = [(e.label, e.start, e.end) for e in tg.getTier("words").entries if e.label.strip()]
    return phones, words


def read_phoneme_json(path: str | os.PathLike) -> list:
    """``{"phonemes": [{"phoneme", "start", "end"}, ...]}`` -> ``[(phone, start, end)]``."""
    try:
        doc = json.loads(Path(path).read_text())
        return [(p["phoneme"], float(p["start"]), float(p["end"])) for p in doc["phonemes"]]
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        raise CaptureError(f"{Path(path).name}: expected {{\"phonemes\": [{{\"phoneme\", \"start\", "
                           f"\"end\"}}]}} ({type(exc).__name__}: {exc})") from None


def find_alignment(csv_path: Path) -> Path | None:
    """The alignment file beside ``csv_path`` with the same stem, if any."""
    for suf in ALIGN_SUFFIXES:
        p = csv_path.with_name(csv_path.stem + suf)
        if p.is_file():
            return p
    return None


def load_take(csv_path: str | os.PathLike, align_path: str | os.PathLike | None = None,
              fps: float | None = None):
    """One take -> ``model_store.corpus.Utterance`` (weights in ARKIT_NAMES order)."""
    from animeme.corpus import Utterance

    csv_path = Path(csv_path)
    align_path = Path(align_path) if align_path else find_alignment(csv_path)
    if align_path is None:
        raise CaptureError(f"{csv_path.name}: no alignment beside it "
                           f"({' or '.join(csv_path.stem + s for s in ALIGN_SUFFIXES[::2])})")
    W, fps = read_livelink_csv(csv_path, fps)
    if align_path.suffix.lower() == ".textgrid":
        raw, words = read_textgrid(align_path)
    else:
        raw, words = read_phoneme_json(align_path), []
    phones = tile_phones(raw, len(W) / fps)
    return Utterance(csv_path.stem, fps, W.astype(np.float32), phones,
                     transcript=" ".join(w for w, _, _ in words) or None, audio=None,
                     words=[(w, float(s), float(e)) for w, s, e in words])


def ingest_arkit(inputs: list[str | os.PathLike], out: str | os.PathLike, fps: float | None = None) -> dict:
    """CSV files or directories of them -> a corpus with one ``arkit`` weight channel set.

    Takes that fail are skipped with their reason. Returns the report (also written to
    ``out/ingest_report.json``); raises CaptureError if no take could be read.
    """
    from animeme.corpus import Corpus
    from model_store.corpus import write_corpus

    csvs = []
    for p in map(Path, inputs):
        csvs.extend(sorted(p.glob("*.csv")) if p.is_dir() else [p])
    if not csvs:
        raise CaptureError(f"no Live Link Face .csv files in {[str(i) for i in inputs]}")
    utts, skipped = [], {}
    for c in csvs:
        try:
            utts.append(load_take(c, fps=fps))
        except AnimemeError as exc:
            skipped[c.stem] = str(exc)
    if not utts:
        raise CaptureError(f"no take could be ingested: {skipped}")
    meta = {"source": "Live Link Face CSV", "range": [0.0, 1.0]}
    write_corpus(out, {"arkit": Corpus("weights", list(ARKIT_NAMES), utts, meta, "arkit")}, default="arkit")
    report = {
        "takes": len(csvs), "ingested": len(utts), "skipped": len(skipped),
        "skipped_by_reason": dict(Counter(r.split(":")[-1].strip()[:60] for r in skipped.values())),
        "skipped_takes": skipped, "frames": int(sum(u.n_frames for u in utts)),
        "phones": int(sum(len(u.phones) for u in utts)), "fps": sorted({u.fps for u in utts}),
    }
    (Path(out) / "ingest_report.json").write_text(json.dumps(report, indent=1))
    return report
