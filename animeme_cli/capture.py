"""Capture commands of the ``animeme`` CLI: ``ingest-video``, ``ingest-arkit``, ``split-corpus``.

``animeme_cli.main`` calls ``register(subparsers)``. Heavy imports (mediapipe, pocketsphinx,
PyAV) happen inside the commands, so ``animeme --help`` works without the capture extra.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from animeme.errors import InvalidInput
from model_store.registry import BUILTIN_DIR

DEFAULT_SPLIT = BUILTIN_DIR / "grid-s1-split.json"


def register(sub) -> None:
    """Add the capture subcommands to an argparse ``add_subparsers()`` object."""
    v = sub.add_parser("ingest-video", help="videos + transcripts -> landmark and ARKit corpus",
                       description="Track faces (MediaPipe), align phones (pocketsphinx), remove "
                                   "head motion, write a corpus with channel sets `landmarks` "
                                   "and `arkit`. See docs/capture.md.")
    v.add_argument("dir", help="GRID layout (manifest.csv, video/, align/) or ID.mp4 + ID.txt files")
    v.add_argument("-o", "--output", required=True, help="corpus directory to write")
    v.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    v.add_argument("--limit", type=int, default=None, help="only the first K clips")
    v.add_argument("--face-landmarker", default=None,
                   help="face_landmarker.task (default: $ANIMEME_FACE_LANDMARKER, then "
                        "../shared/models/face_landmarker.task)")
    v.add_argument("--cache-dir", default=None, help="raw tracking cache (default: $ANIMEME_CACHE_DIR "
                                                     "or ~/.cache/animeme)")
    v.add_argument("--split", default="auto",
                   help="also write OUTPUT_train / OUTPUT_heldout from this split JSON; 'auto' "
                        f"(default): {DEFAULT_SPLIT.relative_to(DEFAULT_SPLIT.parents[2])} when "
                        "every ingested clip is one of its ids (GRID s1) and both parts are "
                        "non-empty; 'none': no split")
    v.add_argument("--frame", default=None, metavar="MODEL",
                   help="write the corpus in this points model's face frame (a path or a registered "
                        "reference such as `default`), so the takes extend its corpus; refused if "
                        "the clips are another face")
    v.add_argument("--no-filter", action="store_true", help="no temporal filtering of the tracks")
    v.add_argument("--max-gap-s", type=float, default=0.2, help="longest tracking loss interpolated")
    v.add_argument("--max-bad-frame-mm", type=float, default=3.0,
                   help="a frame whose stable points sit further (RMS, head pose removed) off the "
                        "neutral face is dropped as badly tracked and reported (default 3)")
    v.add_argument("--same-speaker-mm", type=float, default=3.0,
                   help="clips whose rest faces lie further apart are another speaker (default 3)")
    v.add_argument("--max-disagreement-ms", type=float, default=100.0,
                   help="skip clips whose words disagree with the given alignment by more")
    v.add_argument("--snap-to-given-words", action="store_true",
                   help="move each word's phones onto the given word boundaries (default: keep "
                        "pocketsphinx's; on GRID they score better, see docs/capture.md)")
    v.set_defaults(func=cmd_ingest_video)

    a = sub.add_parser("ingest-arkit", help="Live Link Face CSV + TextGrid/phoneme JSON -> weight corpus")
    a.add_argument("inputs", nargs="+", help="CSV files or directories of them; the alignment is "
                                             "ID.TextGrid or ID.json beside ID.csv")
    a.add_argument("-o", "--output", required=True)
    a.add_argument("--fps", type=float, default=None, help="take frame rate (default: from timecodes)")
    a.set_defaults(func=cmd_ingest_arkit)

    s = sub.add_parser("split-corpus", help="corpus -> CORPUS_train and CORPUS_heldout by a split file")
    s.add_argument("corpus")
    s.add_argument("--split", default=str(DEFAULT_SPLIT), help='{"heldout": [...], "train": [...]}')
    s.add_argument("-o", "--output-prefix", default=None, help="default: the corpus path")
    s.add_argument("--hold-out-words", default=None,
                   help="comma-separated words: instead of --split, hold out every utterance whose "
                        "transcript has any of them (the unseen-words protocol, docs/evaluation.md)")
    s.add_argument("--write-split", default=None, help="with --hold-out-words: write that split JSON here")
    s.set_defaults(func=cmd_split_corpus)


def cmd_ingest_video(args) -> int:
    from model_store.capture.video import Options, ingest_video
    from model_store.corpus import split_corpus

    if args.jobs < 1:
        raise InvalidInput(f"`--jobs` must be >= 1, got {args.jobs}")
    opts = Options(max_gap_s=args.max_gap_s, max_disagreement_s=args.max_disagreement_ms / 1000.0,
                   filter_window=1 if args.no_filter else 5,
                   snap_to_given_words=args.snap_to_given_words, bundle=args.face_landmarker,
                   cache=args.cache_dir, max_stable_rms_mm=args.max_bad_frame_mm,
                   same_speaker_mm=args.same_speaker_mm)
    ref, frame = frame_of(args.frame) if args.frame else (None, None)
    report = ingest_video(args.dir, args.output, jobs=args.jobs, limit=args.limit, opts=opts,
                          frame=frame, frame_of=f"the face frame of model {ref}")
    _print_summary(report, args.output)
    split = _auto_split(args.output) if args.split == "auto" else None if args.split == "none" else args.split
    if split:
        for name, n in split_corpus(args.output, split).items():
            print(f"wrote {name}: {n} utterances (split {split})", file=sys.stderr)
    return 0


def frame_of(ref: str):
    """``(name@version, face frame)`` of the points model ``ref`` (``--frame``); InvalidInput
    if it has none."""
    from model_store.registry import Registry

    name, model = Registry().load(ref, field="--frame", allow_paths=True)
    if model.kind != "points" or model.frame is None:
        raise InvalidInput(f"`--frame`: model {name} has no face frame "
                           f"({'a weights model' if model.kind != 'points' else 'its corpus named none, or it predates frames'}); "
                           "give a points model built from a video corpus")
    return name, model.frame


def _auto_split(corpus: str) -> Path | None:
    """The committed GRID s1 split if the corpus is made of its clips, else None."""
    from model_store.corpus import read_manifest, read_split

    if not DEFAULT_SPLIT.is_file():
        return None
    train, held = read_split(DEFAULT_SPLIT)
    ids = {u["id"] for u in read_manifest(corpus)["utterances"]}
    if ids <= set(train) | set(held) and ids & set(train) and ids & set(held):
        return DEFAULT_SPLIT
    return None


def _print_summary(r: dict, out: str) -> None:
    w = r.get("word_boundary_disagreement_ms") or {}
    t = r["time_per_clip_s"]
    lines = [
        f"wrote {out}: {r['ingested']} of {r['clips']} clips ingested, {r['frames']} frames, "
        f"{r['phones']} phones, {r['interpolated_frames']} frames interpolated",
        f"skipped {r['skipped']}: {r['skipped_by_reason'] or '-'}",
        f"word-boundary disagreement vs given alignment: mean {w.get('mean')} ms, "
        f"median {w.get('median')} ms, p90 {w.get('p90')} ms over {w.get('n_utterances', 0)} utterances",
        f"time per clip: tracking {t['tracking_uncached']} s ({t['n_tracked']} tracked, "
        f"{t['n_from_cache']} from cache), alignment {t['alignment']} s, wall {t['wall_per_clip']} s "
        f"with {t['jobs']} jobs",
        f"stable-point jitter (mm): {r['stable_point_jitter_mm']}",
        f"face frame: {_frame_line(r.get('frame') or {})}",
        f"report: {Path(out) / 'ingest_report.json'}",
    ]
    print("\n".join(lines), file=sys.stderr)


def _frame_line(fr: dict) -> str:
    if "residual_mm" not in fr:
        return fr.get("source", "-")
    return (f"{fr['source']} (this ingest's template fits it with rotation {fr['rotation_deg']:.2f} deg, "
            f"scale {fr['scale']:.4f}, stable-point residual {fr['residual_mm']:.3f} mm, limit "
            f"{fr['limit_mm']:g} mm)")


def cmd_ingest_arkit(args) -> int:
    from model_store.capture.livelink import ingest_arkit

    r = ingest_arkit(args.inputs, args.output, fps=args.fps)
    print(f"wrote {args.output}: {r['ingested']} of {r['takes']} takes, {r['frames']} frames, "
          f"{r['phones']} phones, fps {r['fps']}; skipped {r['skipped']}: {r['skipped_takes'] or '-'}",
          file=sys.stderr)
    return 0


def cmd_split_corpus(args) -> int:
    from model_store.corpus import split_corpus

    split = args.split
    if args.hold_out_words is not None:
        from model_store.corpus import words_split

        if not args.write_split:
            raise InvalidInput("`--hold-out-words` needs `--write-split SPLIT.json` (the split to commit)")
        doc = words_split(args.corpus, args.hold_out_words.split(","))
        split = Path(args.write_split)
        split.write_text(json.dumps(doc, indent=1) + "\n")
        print(f"wrote {split}: {len(doc['train'])} training, {len(doc['heldout'])} held-out "
              f"utterances (words {', '.join(doc['words'])})", file=sys.stderr)
    elif args.write_split:
        raise InvalidInput("`--write-split` needs `--hold-out-words`")
    for name, n in split_corpus(args.corpus, split, args.output_prefix).items():
        print(f"wrote {name}: {n} utterances", file=sys.stderr)
    return 0
