"""The ``animeme`` command line: the top floor, which may import every package.

The method's commands live here (build, synthesize, evaluate, info, report,
report-contexts, synthetic-corpus); ``animeme_cli.capture`` adds the capture commands and
``animeme_cli.service`` the service, worker and registry commands. Heavy imports happen
inside the commands, so ``animeme --help`` is quick. Every AnimemeError becomes one line on
stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from animeme.errors import AnimemeError, InvalidInput  # noqa: E402
from animeme_cli import capture, service  # noqa: E402


def _progress_bar(desc: str):
    from tqdm import tqdm

    bar = tqdm(total=100, desc=desc, unit="%", file=sys.stderr, leave=False,
               bar_format="{desc}: {percentage:3.0f}%|{bar}| {postfix}")

    def note(stage: str, frac: float) -> None:
        bar.set_postfix_str(stage)
        bar.n = int(round(100 * frac))
        bar.refresh()

    return bar, note


def _load_model(ref: str):
    """The model behind a path or a registered reference (``default``, ``name@version``)."""
    return _load_ref_model(ref)[1]


def _load_ref_model(ref: str):
    """``(name@version, Model)``: the reference a reply names, as the API's do."""
    from model_store.registry import Registry

    return Registry().load(ref, field="--model", allow_paths=True)


# ------------------------------------------------------------------------------ commands


def cmd_build(args) -> int:
    from animeme.build import build
    from model_store.corpus import load_corpus
    from model_store.format import save_model

    corpus = load_corpus(args.corpus, channel_set=args.channel_set, kind=args.kind)
    lam = None if args.lam == "auto" else _float(args.lam, "--lambda")
    leads = tuple(_float(x, "--leads") for x in args.leads.split(",")) if args.leads else (0.0,)
    name = args.name or Path(args.output).stem
    bar, note = _progress_bar(f"build {name}")
    try:
        model = build(corpus, n_basis=args.basis, lam=lam, name=name, leads=leads, progress=note)
    finally:
        bar.close()
    extra = {}
    if args.attribution:
        extra["attribution"] = args.attribution
    if args.heldout:
        from animeme.evaluate import evaluate_model
        held = load_corpus(args.heldout, kind=model.kind)
        res = evaluate_model(model, held)
        extra["evaluation"] = {"corpus": Path(args.heldout).name, "n_utterances": res["n_utterances"],
                               **({"frame": res["frame"]} if res.get("frame") else {}),
                               **{m: {k: v for k, v in f.items() if v is not None}
                                  for m, f in res["methods"].items()}}
    if extra:
        from dataclasses import replace
        from types import MappingProxyType
        model = replace(model, meta=MappingProxyType({**model.meta, **extra}))
    save_model(model, args.output)
    info = model.info()
    print(f"wrote {args.output}: {info['kind']} model, {info['channels']} channels, basis {info['basis']}, "
          f"lambda {info['lam']}, {info['triphones_ge2']} triphones with >= 2 occurrences, "
          f"{info['train_utterances']} training utterances", file=sys.stderr)
    return 0


def _float(text: str, flag: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise InvalidInput(f"`{flag}` must be a number (or 'auto'), got {text!r}") from None


def _read_json(path: str, flag: str):
    try:
        return json.loads(Path(path).read_text())
    except OSError as exc:
        raise InvalidInput(f"`{flag}`: cannot read {path} ({exc.strerror})") from None
    except json.JSONDecodeError as exc:
        raise InvalidInput(f"`{flag}`: {path} is not valid JSON (line {exc.lineno}: {exc.msg})") from None


def cmd_synthesize(args) -> int:
    import animeme_formats as formats
    from animeme.segments import parse_phonemes
    from animeme_formats import pipeline

    ref, model = _load_ref_model(args.model)
    sources = [x for x in (args.phonemes, args.text, args.timings, args.audio, args.audio_dir)
               if x is not None]
    if len(sources) != 1:
        raise InvalidInput("give exactly one of --phonemes P.json, --text \"...\", --timings FILE, "
                           "--audio FILE or --audio-dir DIR")
    if (args.transcript is not None or args.transcript_file is not None) and args.audio is None:
        raise InvalidInput("`--transcript`/`--transcript-file` go with --audio FILE")
    if args.audio_dir is not None:
        return _synthesize_batch(args, model, ref, pipeline.check(model, _options(args, args.format)))
    out = Path(args.output) if args.output else None
    opts = pipeline.check(model, _options(args, formats.format_for_path(out) if out is not None
                                          else "curves"))
    inventory, extra = "phones", {}
    if args.phonemes is not None:
        segments = parse_phonemes(_read_json(args.phonemes, "--phonemes"))
    elif args.audio is not None:
        from animeme_formats.audio import audio_to_segments

        res = audio_to_segments(_read_bytes(args.audio, "--audio"), model,
                                transcript=_transcript(args))
        segments, extra = res.segments, {"audio_input": res.summary()}
        conf = "" if res.confidence is None else f", confidence {res.confidence:.3f}"
        print(f"{args.audio}: {res.duration:.2f} s, {res.path}{conf}, "
              f"{len(res.segments)} phones", file=sys.stderr)
    elif args.text is not None:
        res = formats.text_to_segments(args.text, model)
        segments, extra = res.segments, {"text_path": res.path}
        if args.write_audio:
            if res.wav_bytes is None:
                raise InvalidInput("`--write-audio`: no speech audio on the dictionary path (espeak-ng is not installed)")
            Path(args.write_audio).write_bytes(res.wav_bytes)
    else:
        segments, inventory = formats.read_timings(Path(args.timings), args.timings_format)
    from dataclasses import replace

    rendered = pipeline.run(model, ref, segments, replace(opts, inventory=inventory), extra)
    result = rendered.synthesis
    if out is None:
        sys.stdout.write(rendered.body.decode() + "\n")
    else:
        out.write_bytes(rendered.body)
    if out is not None:
        levels = {}
        for s in result.segments:
            levels[s["context"]] = levels.get(s["context"], 0) + 1
        print(f"wrote {out}: {len(result.times)} frames at {result.fps:g} fps, method {result.method}, "
              f"contexts {levels}", file=sys.stderr)
    return 0


def _options(args, output: str):
    from animeme_formats.pipeline import Options

    return Options(method=args.method, fps=args.fps, lam=args.lam, output=output,
                   blinks=args.blinks, seed=args.seed, intensity=args.intensity,
                   channels=args.channels)


def _read_bytes(path: str, flag: str) -> bytes:
    try:
        return Path(path).read_bytes()
    except OSError as exc:
        raise InvalidInput(f"`{flag}`: cannot read {path} ({exc.strerror})") from None


def _transcript(args) -> str | None:
    if args.transcript is not None and args.transcript_file is not None:
        raise InvalidInput("give at most one of --transcript and --transcript-file")
    if args.transcript_file is not None:
        return _read_bytes(args.transcript_file, "--transcript-file").decode("utf-8", "replace")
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

    bar, note = _progress_bar(f"batch of {len(lines)} lines")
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


def cmd_evaluate(args) -> int:
    from tqdm import tqdm

    from model_store.corpus import load_corpus
    from animeme.evaluate import evaluate_model
    from animeme.synthesis import METHODS
    from animeme_formats.report import plot_figure1

    model = _load_model(args.model)
    corpus = load_corpus(args.corpus, kind=model.kind)
    methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    for m in methods:
        if m not in METHODS:
            raise InvalidInput(f"`--methods`: {m!r} is not one of {', '.join(METHODS)}")
    bar = tqdm(total=len(corpus.utterances), desc="evaluate", unit="utt", file=sys.stderr, leave=False)

    def step(n, total):
        bar.n = n
        bar.refresh()

    try:
        result = evaluate_model(model, corpus, methods, allow_train=args.allow_train, progress=step)
    finally:
        bar.close()
    if args.plot:
        from animeme.evaluate import in_model_frame
        corpus = in_model_frame(model, corpus)[0]  # the plot shows what was scored
        u = corpus.utterances[0]
        if args.utterance:
            u = next((x for x in corpus.utterances if x.id == args.utterance), None)
            if u is None:
                raise InvalidInput(f"`--utterance` {args.utterance!r} is not in the corpus")
        plot_figure1(model, u, methods, args.plot)
    if args.json:
        print(json.dumps(result))
    else:
        print(format_table(result))
    return 0


def format_table(result: dict) -> str:
    """A plain-text table of an evaluation result."""
    cols = ("gamma", "disp_error", "lip_disp_error", "lve_mm", "closure_rate", "rmse", "rmse_speech")
    rows = [("method",) + cols]
    allm = dict(result["methods"]) | dict(result.get("references", {}))
    for m, f in allm.items():
        rows.append((m,) + tuple("-" if f.get(c) is None else f"{f[c]:.3f}" for c in cols))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = [f"{result['n_utterances']} held-out utterances, model {result.get('model')}"]
    fr = result.get("frame")
    if fr:
        lines.append(f"corpus put into the model's face frame (from its {fr['source']}): rotation "
                     f"{fr['rotation_deg']:.2f} deg, scale {fr['scale']:.4f}, translation "
                     f"{fr['translation_mm']:.2f} mm; stable-point residual {fr['residual_mm']:.3f} mm "
                     f"(limit {fr['limit_mm']:g} mm)")
    elif result.get("kind") == "points":
        lines.append("the model has no face frame (an older file): the corpus is scored in its own frame")
    lines += ["  ".join(c.ljust(w) for c, w in zip(r, widths)) for r in rows]
    return "\n".join(lines)


def cmd_info(args) -> int:
    model = _load_model(args.model)
    info = model.info()
    if args.json:
        print(json.dumps(info | {"meta": {k: v for k, v in model.meta.items() if k != "mesh_faces"}},
                         default=float))
        return 0
    for k, v in info.items():
        if k != "avatar":                        # one line per channel below
            print(f"{k:>18}: {v}")
    inv = model.inventories["phones"]
    print(f"{'coverage':>18}: {len(inv.triphone.keys)} triphones "
          f"({int((inv.triphone.count >= 2).sum())} with >= 2), {len(inv.biphone.keys)} left "
          f"biphones ({int((inv.biphone.count >= 2).sum())} with >= 2), {len(inv.phone.keys)} phones")
    if model.meta.get("attribution"):
        print(f"{'attribution':>18}: {model.meta['attribution']}")
    for line in _avatar_lines(model):
        print(line)
    return 0


def _avatar_lines(model) -> list[str]:
    """A weights model's channels, one line each: its role (speech or rest, and why)."""
    from animeme.avatar import speech_mask

    if model.kind != "weights":
        return []
    av = model.avatar
    if av is None:
        speech = speech_mask(model)
        return [f"{'channels':>18}: no avatar layer (built before it existed): "
                f"{int(speech.sum())} non-eye/brow channels driven, no blinks"]
    lines = [f"{'speech channels':>18}: {int(av.speech.sum())} of {len(model.channels)} "
             f"(held-out R^2 >= {av.threshold:g}, never the eyes or brows); output is "
             "clip(score - rest, 0, 1)"]
    for c, rest, why in zip(model.channels, model.neutral, av.reasons(model.channels)):
        lines.append(f"{c:>18}: rest {rest:.3f}, {why}")
    b = av.blinks
    if b is not None:
        lines.append(f"{'blinks':>18}: {60 * b.rate_hz:.1f}/min (speaker range {60 * b.rate_lo:.1f}-"
                     f"{60 * b.rate_hi:.1f}), half-height width {1000 * b.dur_median_s:.0f} ms median "
                     f"(log sd {b.dur_log_sd:.2f}), {100 * b.pause_share:.0f} % in pauses; from "
                     f"{b.n_blinks} blinks in {b.seconds:.0f} s of capture")
    return lines


def cmd_report(args) -> int:
    from model_store.corpus import load_corpus
    from animeme_formats.report import write_report

    pairs = []
    for item in args.pair:
        ref, sep, corpus = item.partition("=")
        if not sep or not ref or not corpus:
            raise InvalidInput(f"`--pair` must be MODEL=CORPUS, got {item!r}")
        model = _load_model(ref)
        pairs.append((model, load_corpus(corpus, kind=model.kind)))
    page = write_report(pairs, args.output, command="animeme report " + " ".join(
        f"--pair {p}" for p in args.pair) + f" -o {args.output}")
    print(f"wrote {page}", file=sys.stderr)
    return 0


def cmd_report_contexts(args) -> int:
    from tqdm import tqdm

    from animeme.evaluate import evaluate_contexts
    from animeme_formats.report import (PAPER_LABEL, context_systems, contexts_section,
                                        free_text_contexts, read_sentences, replace_section)
    from model_store.corpus import load_corpus

    model = _load_model(args.model)
    split = _read_json(args.split, "--split")
    if not isinstance(split, dict) or not isinstance(split.get("words"), list):
        raise InvalidInput(f"`--split`: {args.split} is not an unseen-words split (no `words`; "
                           "write one with `animeme split-corpus --hold-out-words`)")
    split["path"] = args.split
    corpus = load_corpus(args.heldout, kind=model.kind)
    bar = tqdm(total=len(corpus.utterances), desc="unseen words", unit="utt", file=sys.stderr, leave=False)

    def step(n, total):
        bar.n = n
        bar.refresh()

    try:
        unseen = evaluate_contexts(context_systems(model), corpus, ["cstv", PAPER_LABEL], progress=step)
    finally:
        bar.close()
    free_model = _load_model(args.free_text_model)
    sentences = read_sentences(args.free_text)
    paper = free_model.with_params(free_model.params.replace(contexts="paper"))
    free = {"file": args.free_text, "chosen": free_text_contexts(free_model, sentences),
            "paper": free_text_contexts(paper, sentences)}
    standard = None
    if args.standard:
        ref, sep, held = args.standard.partition("=")
        if not sep or not ref or not held:
            raise InvalidInput(f"`--standard` must be MODEL=HELDOUT_CORPUS, got {args.standard!r}")
        std_model = _load_model(ref)
        systems = {k: v for k, v in context_systems(std_model).items() if k in ("cstv", PAPER_LABEL, "flat")}
        standard = evaluate_contexts(systems, load_corpus(held, kind=std_model.kind), ["cstv"])
        standard["model"], standard["contexts"] = std_model.name, std_model.params.contexts
    command = (f"animeme report-contexts --model {args.model} --heldout {args.heldout} --split "
               f"{args.split} --free-text {args.free_text} --free-text-model {args.free_text_model} "
               + (f"--standard {args.standard} " if args.standard else "") + f"-o {args.output}")
    page = replace_section(args.output, contexts_section(unseen, split, model, free, free_model, command,
                                                         standard))
    Path(page).with_name(Path(page).stem + "-contexts.json").write_text(
        json.dumps({"unseen_words": unseen, "free_text": free, "standard": standard}, indent=1))
    print(f"wrote {page}", file=sys.stderr)
    return 0


def cmd_synthetic_corpus(args) -> int:
    from model_store.corpus import write_corpus
    from model_store.synthetic import synthetic_corpus

    if args.utterances < 1:
        raise InvalidInput(f"`--utterances` must be >= 1, got {args.utterances}")
    c = synthetic_corpus(args.utterances, seed=args.seed, kind=args.kind)
    write_corpus(args.output, c)
    frames = sum(u.n_frames for u in c.utterances)
    print(f"wrote SYNTHETIC corpus {args.output}: {len(c.utterances)} utterances, {frames} frames "
          f"({c.kind}, virtual speaker, seed {args.seed})", file=sys.stderr)
    return 0


# ------------------------------------------------------------------------------- parser


def build_parser() -> argparse.ArgumentParser:
    from animeme.synthesis import METHODS

    p = argparse.ArgumentParser(prog="animeme", description="Data-faithful 3D lip-sync.")
    sub = p.add_subparsers(dest="command", required=True)

    b = sub.add_parser("build", help="corpus -> model (HDF5), lambda chosen on held-out data")
    b.add_argument("corpus")
    b.add_argument("-o", "--output", required=True)
    b.add_argument("--basis", type=int, default=None, help="basis size (points; default: 99%% variance)")
    b.add_argument("--lam", "--lambda", dest="lam", default="auto", help="auto (held-out) or a number")
    b.add_argument("--name", default=None)
    b.add_argument("--channel-set", default=None)
    b.add_argument("--kind", choices=("points", "weights"), default=None)
    b.add_argument("--leads", default=None, help="audio-visual lead candidates in s, e.g. 0,0.02,0.04")
    b.add_argument("--heldout", default=None, help="score this held-out corpus and store the figures in the model")
    b.add_argument("--attribution", default=None, help="data attribution stored in the model")
    b.set_defaults(func=cmd_build)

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
    s.add_argument("--method", choices=METHODS, default="cstv")
    s.add_argument("--fps", type=float, default=60.0)
    s.add_argument("--lam", "--lambda", dest="lam", type=float, default=None)
    s.add_argument("--blinks", action=argparse.BooleanOptionalAction, default=None,
                   help="the speaker's blinks on eyeBlinkLeft/Right (default: on for weights "
                   "models with blink statistics)")
    s.add_argument("--seed", type=int, default=0, help="blink seed (0..2**31-1)")
    s.add_argument("--intensity", type=float, default=1.0,
                   help="scale the speech channels' displacement from neutral (0..2)")
    s.add_argument("--channels", choices=("model", "visemes", "both"), default="model",
                   help="output channels: the model's, the 15 Oculus visemes, or both")
    s.add_argument("-o", "--output", default=None, help="OUT.json|.csv|.glb (default: JSON to stdout); with --audio-dir a folder")
    s.set_defaults(func=cmd_synthesize)

    e = sub.add_parser("evaluate", help="held-out figures per method")
    e.add_argument("--model", default="default")
    e.add_argument("--corpus", required=True)
    e.add_argument("--methods", default=",".join(METHODS))
    e.add_argument("--json", action="store_true")
    e.add_argument("--plot", default=None, help="write the Figure 1 analogue (PNG)")
    e.add_argument("--utterance", default=None, help="utterance for --plot")
    e.add_argument("--allow-train", action="store_true", help="score training utterances too")
    e.set_defaults(func=cmd_evaluate)

    i = sub.add_parser("info", help="model summary and context coverage")
    i.add_argument("model", nargs="?", default="default")
    i.add_argument("--json", action="store_true")
    i.set_defaults(func=cmd_info)

    r = sub.add_parser("report", help="held-out report: Table 1 and Figure 1 analogues (Markdown + PNG)")
    r.add_argument("--pair", action="append", required=True, help="MODEL=HELDOUT_CORPUS (repeatable)")
    r.add_argument("-o", "--output", default="docs", help="folder for evaluation.md and figures")
    r.set_defaults(func=cmd_report)

    c = sub.add_parser("report-contexts", help="unseen-words split and free-text context levels: "
                                               "the section of docs/evaluation.md (issue 11)")
    c.add_argument("--model", required=True, help="model built from the unseen-words split's training part")
    c.add_argument("--heldout", required=True, help="the split's held-out corpus")
    c.add_argument("--split", required=True, help="the unseen-words split JSON (split-corpus --hold-out-words)")
    c.add_argument("--free-text", required=True, help="sentences, one a line (e.g. docs/free-text/harvard-1-5.txt)")
    c.add_argument("--free-text-model", default="default", help="model the free text is synthesised with")
    c.add_argument("--standard", default=None, help="MODEL=HELDOUT_CORPUS: also the chosen contexts "
                                                    "against the paper's on the standard held-out split")
    c.add_argument("-o", "--output", default="docs/evaluation.md", help="page whose section is rewritten")
    c.set_defaults(func=cmd_report_contexts)

    g = sub.add_parser("synthetic-corpus", help="write a SYNTHETIC virtual-speaker corpus (tests, benchmarks)")
    g.add_argument("-o", "--output", required=True)
    g.add_argument("--utterances", type=int, default=100)
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--kind", choices=("points", "weights"), default="points")
    g.set_defaults(func=cmd_synthetic_corpus)

    capture.register(sub)
    service.register(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except AnimemeError as exc:
        print(f"animeme: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:                      # `animeme ... | head`: the reader left
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


if __name__ == "__main__":
    sys.exit(main())
