"""``animeme synthesize``: phone timings, text, a timing file or a recorded voice line (or a
folder of them) -> curves JSON, CSV or GLB, through the one request pipeline
(``animeme_formats.pipeline``) the API and the worker use: the same bytes, naming the same
``name@version``."""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

from animeme.errors import InvalidInput
from animeme.params import METHODS
from animeme_cli.common import load_model, progress_bar, read_bytes, read_json


def register(sub) -> None:
    """Add ``synthesize`` to an argparse ``add_subparsers()`` object."""
    s = sub.add_parser("synthesize", help="phone timings, text or recorded audio -> curves JSON / CSV / GLB")
    s.add_argument("--model", default="default")
    s.add_argument("--phonemes", default=None, help='{"phonemes": [{"phoneme","start","end"}]}')
    s.add_argument("--text", default=None, help="text, timed by TTS")
    s.add_argument("--timings", default=None, help="Polly/Azure/TextGrid/Rhubarb timing file")
    s.add_argument("--timings-format", default=None)
    s.add_argument("--write-audio", default=None, help="with --text: also write the speech (WAV) here")
    s.add_argument("--audio", default=None, help="a recorded voice line (WAV, FLAC, MP3, OGG/Opus, "
                   "or a video's audio track)")
    s.add_argument("--transcript", default=None, help="with --audio: what is said (forced alignment); "
                   "without it the phones are recognised from the audio")
    s.add_argument("--transcript-file", default=None, help="with --audio: a UTF-8 file holding the transcript")
    s.add_argument("--audio-dir", default=None, help="a folder of voice lines (LINE.wav + optional "
                   "LINE.txt); needs -o OUTDIR")
    s.add_argument("--format", choices=("curves", "csv", "glb"), default="curves",
                   help="with --audio-dir: the output of each line")
    s.add_argument("--frames", choices=("full", "basis"), default="full",
                   help="curves of a points model: basis = weights + basis once (docs/formats.md)")
    s.add_argument("--method", choices=METHODS, default="cstv")
    s.add_argument("--fps", type=float, default=60.0)
    s.add_argument("--lam", "--lambda", dest="lam", type=float, default=None)
    s.add_argument("--blinks", action=argparse.BooleanOptionalAction, default=None,
                   help="the speaker's blinks on eyeBlinkLeft/Right (default: on for weights "
                   "models with blink statistics)")
    s.add_argument("--seed", type=int, default=0, help="blink seed (0..2**31-1)")
    s.add_argument("--blink-rate", default="17", metavar="PER_MIN|speaker",
                   help="blinks per minute (default 17, natural closures) or 'speaker' (the "
                   "capture speaker's own rate and durations)")
    s.add_argument("--idle", type=float, default=0.0, metavar="S", dest="idle_s",
                   help="seconds of idle after the line (the face at rest, blinking)")
    s.add_argument("--intensity", type=float, default=1.0,
                   help="scale the speech channels' displacement from neutral (0..2)")
    s.add_argument("--channels", choices=("model", "visemes", "both"), default="model",
                   help="output channels: the model's, the 15 Oculus visemes, or both")
    s.add_argument("-o", "--output", default=None, help="OUT.json|.csv|.glb (default: JSON to stdout); with --audio-dir a folder")
    s.set_defaults(func=run)


def run(args) -> int:
    """One line (``-o OUT`` or stdout), or ``--audio-dir`` (one result per line)."""
    from animeme_formats import pipeline

    _check_sources(args)
    ref, model = load_model(args.model)
    if args.audio_dir is not None:
        opts = pipeline.check(model, _options(args, args.format))
        return _synthesize_batch(args, model, ref, opts)
    out = Path(args.output) if args.output else None
    opts = pipeline.check(model, _options(args, _output_format(out)))
    segments, inventory, attach = _segments(args, model)
    result = pipeline.run(model, ref, segments, replace(opts, inventory=inventory), attach)
    if out is None:
        sys.stdout.write(result.body.decode() + "\n")
        return 0
    out.write_bytes(result.body)
    syn, levels = result.synthesis, {}
    for s in syn.segments:
        levels[s["context"]] = levels.get(s["context"], 0) + 1
    print(f"wrote {out}: {len(syn.times)} frames at {syn.fps:g} fps, method {syn.method}, "
          f"contexts {levels}", file=sys.stderr)
    return 0


def _check_sources(args) -> None:
    sources = [x for x in (args.phonemes, args.text, args.timings, args.audio, args.audio_dir)
               if x is not None]
    if len(sources) != 1:
        raise InvalidInput("give exactly one of --phonemes P.json, --text \"...\", --timings FILE, "
                           "--audio FILE or --audio-dir DIR")
    if (args.transcript is not None or args.transcript_file is not None) and args.audio is None:
        raise InvalidInput("`--transcript`/`--transcript-file` go with --audio FILE")


def _options(args, output: str):
    from animeme_formats.pipeline import Options

    return Options(method=args.method, fps=args.fps, lam=args.lam, output=output, frames=args.frames,
                   blinks=args.blinks, seed=args.seed, intensity=args.intensity,
                   blink_rate=_blink_rate(args.blink_rate), idle_s=args.idle_s,
                   channels=args.channels)


def _output_format(out: Path | None) -> str:
    from animeme_formats.outputs import format_for_path

    return "curves" if out is None else format_for_path(out)


def _segments(args, model) -> tuple[list, str, dict]:
    """The timed units the flags name: ``(segments, inventory, fields for the reply)``."""
    if args.phonemes is not None:
        from animeme.segments import parse_phonemes

        return parse_phonemes(read_json(args.phonemes, "--phonemes")), "phones", {}
    if args.audio is not None:
        return _from_audio(args, model)
    if args.text is not None:
        return _from_text(args, model)
    from animeme_formats.timings import read_timings

    segments, inventory = read_timings(Path(args.timings), args.timings_format)
    return segments, inventory, {}


def _from_audio(args, model) -> tuple[list, str, dict]:
    from animeme_formats.audio import audio_to_segments

    res = audio_to_segments(read_bytes(args.audio, "--audio"), model, transcript=_transcript(args))
    conf = "" if res.confidence is None else f", confidence {res.confidence:.3f}"
    print(f"{args.audio}: {res.duration:.2f} s, {res.path}{conf}, "
          f"{len(res.segments)} phones", file=sys.stderr)
    return res.segments, "phones", {"audio_input": res.summary()}


def _from_text(args, model) -> tuple[list, str, dict]:
    from animeme_formats.text import text_to_segments

    res = text_to_segments(args.text, model)
    if args.write_audio:
        if res.wav_bytes is None:
            raise InvalidInput("`--write-audio`: no speech audio on the dictionary path "
                               "(espeak-ng is not installed)")
        Path(args.write_audio).write_bytes(res.wav_bytes)
    return res.segments, "phones", {"text_path": res.path}


def _transcript(args) -> str | None:
    if args.transcript is not None and args.transcript_file is not None:
        raise InvalidInput("give at most one of --transcript and --transcript-file")
    if args.transcript_file is not None:
        return read_bytes(args.transcript_file, "--transcript-file").decode("utf-8", "replace")
    return args.transcript


def _synthesize_batch(args, model, ref: str, opts) -> int:
    """``--audio-dir DIR -o OUTDIR``: one result per voice line, and OUTDIR/report.json."""
    from animeme_formats.batch import discover_lines, run_batch

    if not args.output:
        raise InvalidInput("`--audio-dir` needs `-o OUTDIR` (a folder for the results)")
    out = Path(args.output)
    if out.exists() and not out.is_dir():
        raise InvalidInput(f"`-o` {out} exists and is not a folder")
    lines = discover_lines(args.audio_dir)

    def write(name: str, data: bytes) -> None:
        target = out / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)

    bar, note = progress_bar(f"batch of {len(lines)} lines")
    try:
        report = run_batch(lines, model, ref, write=write, options=opts,
                           progress=lambda f, stage: note(stage, f))
    finally:
        bar.close()
    for item in report["items"]:
        if not item["ok"]:
            print(f"{item['line']}: {item['error']['type']}: {item['error']['message']}",
                  file=sys.stderr)
    print(f"wrote {out}: {report['succeeded']} of {report['lines']} lines "
          f"({report['audio_seconds']:.1f} s of audio in {report['seconds']:.1f} s), "
          f"report {out / 'report.json'}", file=sys.stderr)
    return 0 if report["failed"] == 0 else 1


def _blink_rate(value: str) -> float | str:
    """``--blink-rate``: a number of blinks per minute, or ``speaker``."""
    if value == "speaker":
        return value
    try:
        return float(value)
    except ValueError:
        raise InvalidInput(f"`--blink-rate` must be blinks per minute or 'speaker', got {value!r}") from None
