"""Recorded voice lines through the model: the held-out table, speed, and the validated choices.

    python bench/audio.py table [--heldout /work/data/grid-s1_heldout] [--video DIR]
                                [--rhubarb DIR] [--model model_store/models/grid-s1.h5 ...]
                                [--rows all|rhubarb] [--limit N]
    python bench/audio.py speed [--clips 20]
    python bench/audio.py validate [--train /work/data/grid-s1_train] [--clips 40]
                                   [--part all|confidence|rhubarb]
    python bench/audio.py batch [--url http://127.0.0.1:8000] [--lines 100]

``table``: for every utterance of a held-out corpus (captured truth), the animation from
(1) the corpus's own aligned phones (the ingest's reading: the reference), (2) its audio and
transcript (``animeme_formats.audio``: decode, forced alignment), (3) its audio alone (phone
recognition), (4-5) Rhubarb Lip Sync 1.14's cues for the clip with and without its dialog
file, read as Rhubarb shapes (``visemes:rhubarb``); each scored as ``animeme evaluate``
scores (gamma, lip displacement error, LVE, closure on captured P/B/M; a points corpus first
put into the model's face frame, as ``animeme evaluate`` puts it: :func:`heldout_in_frame`;
the fit is printed and in the JSON's ``frame``) plus the real-time
factor: seconds of our processing (decode, alignment or recognition, synthesis) per second
of audio. Rhubarb's own run time is not measured here (the cues are files). Prints a
Markdown table (docs/evaluation.md) and a JSON line.

``speed``: seconds per second of audio for both modes, median and p90 over clips (a
benchmark; figures printed, never asserted).

``batch``: ``--lines`` GRID clips as WAV + transcript in one zip, posted to a running server's
``POST /v1/synthesize/batch``; the wall time from upload to result.

``validate``: on training clips (never the held-out ones) choices of the audio path: the
phone loop's language weight and word decoding (distance of the audio-only animation from
the audio+transcript one), the confidence threshold (the clip's own transcript vs another
clip's), the Rhubarb closure shift (Rhubarb's own rules simulated on the training clips'
phones).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
SHARED = REPO.parent / "shared"
VIDEO = SHARED / "corpora" / "grid-s1" / "video"
RHUBARB = SHARED / "peers" / "rhubarb-1.14" / "grid-s1"
MODEL = REPO / "model_store" / "models" / "grid-s1.h5"
ROWS = ("corpus phones", "audio + transcript", "audio only", "Rhubarb (dialog)",
        "Rhubarb (no dialog)")


def _score(model, u, segments, meta, inventory="phones"):
    from animeme.evaluate import utterance_figures
    from animeme.synthesis import synthesize

    Y = synthesize(model, segments, fps=u.fps, method="cstv", n_frames=u.n_frames,
                   inventory=inventory).values
    return utterance_figures(model, u, Y, meta)


def heldout_in_frame(model, path: str):
    """The held-out corpus at ``path`` as ``animeme evaluate`` scores it for ``model``: a
    points corpus put into the model's face frame (``animeme.evaluate.in_model_frame``; a
    corpus of another face is refused, FrameMismatch). Returns (corpus, the fit's summary or
    None, the meta the figures read)."""
    from animeme.evaluate import in_model_frame
    from model_store.corpus import load_corpus

    corpus = load_corpus(path, kind=model.kind)
    seen = set(corpus.ids) & set(model.train_ids)
    if seen:
        raise SystemExit(f"{len(seen)} utterances of {path} trained the model")
    corpus, fit = in_model_frame(model, corpus)
    return corpus, fit.summary() if fit is not None else None, {**dict(model.meta), **corpus.meta}


def table(args, model_path: str) -> dict:
    from animeme.errors import AnimemeError
    from animeme.evaluate import _summarise
    from animeme_formats.audio import audio_to_segments
    from animeme_formats.timings import read_timings
    from model_store.format import load_model

    model = load_model(model_path)
    corpus, frame, meta = heldout_in_frame(model, args.heldout)
    rows = ROWS if args.rows == "all" else tuple(r for r in ROWS if r.startswith("Rhubarb"))
    utts = corpus.utterances[: args.limit] if args.limit else corpus.utterances
    per = {r: [] for r in rows}
    clos = {r: [] for r in rows}
    secs = {r: 0.0 for r in rows}
    refused = {r: [] for r in rows}
    audio_s = 0.0
    if args.rows == "all":  # warm the aligner
        audio_to_segments(Path(args.video) / f"{utts[0].id}.mp4", model, transcript=utts[0].transcript)
    for k, u in enumerate(utts):
        data = (Path(args.video) / f"{u.id}.mp4").read_bytes()
        dur = u.n_frames / u.fps
        audio_s += dur
        for row in rows:
            t0 = time.perf_counter()
            inventory = "phones"
            if row == "corpus phones":
                segs = u.phones
            elif row.startswith("audio"):
                tr = u.transcript if row == "audio + transcript" else None
                try:
                    segs = audio_to_segments(data, model, transcript=tr).segments
                except AnimemeError as exc:   # refused (e.g. TranscriptMismatch): counted
                    refused[row].append(f"{u.id}: {type(exc).__name__}")
                    secs[row] += time.perf_counter() - t0
                    continue
            else:
                sub = "dialog" if row == "Rhubarb (dialog)" else "nodialog"
                segs, inventory = read_timings(Path(args.rhubarb) / sub / f"{u.id}.json", "rhubarb")
            f, c = _score(model, u, segs, meta, inventory)
            secs[row] += time.perf_counter() - t0
            per[row].append(f)
            clos[row] += c
        print(f"{k + 1}/{len(utts)} {u.id}", file=sys.stderr, end="\r")
    out = {"n_utterances": len(utts), "model": model.name, "audio_s": round(audio_s, 2),
           "frame": frame, "rows": {}}
    for row in rows:
        s = _summarise(per[row], clos[row], model.kind)
        out["rows"][row] = {"gamma": s["gamma"], "lip_disp_error": s["lip_disp_error"],
                            "lve_mm": s["lve_mm"], "closure_rate": s["closure_rate"],
                            "closure_n": s["closure_n"], "rtf": secs[row] / audio_s,
                            "n": len(per[row]), "refused": refused[row]}
    return out


def markdown(res: dict) -> str:
    fr = res["frame"]
    where = ("" if fr is None else f", put into the model's face frame (rotation "
             f"{fr['rotation_deg']:.2f} deg, scale {fr['scale']:.4f}, residual {fr['residual_mm']:.2f} mm)")
    lines = [f"{res['n_utterances']} held-out utterances ({res['audio_s']:.0f} s of audio), "
             f"model `{res['model']}`, cstv{where}:", "",
             "| input | utterances | gamma % | lip disp % | LVE mm | closure | real-time factor |",
             "|---|---|---|---|---|---|---|"]
    for row, f in res["rows"].items():
        n = f"{f['n']}" + (f" ({len(f['refused'])} refused)" if f["refused"] else "")
        lines.append(f"| {row} | {n} | {f['gamma']:.2f} | {f['lip_disp_error']:.1f} | "
                     f"{f['lve_mm']:.2f} | {100 * f['closure_rate']:.0f} % of {f['closure_n']} | "
                     f"{f['rtf']:.3f} |")
    return "\n".join(lines)


def speed(args) -> dict:
    from animeme.synthesis import synthesize
    from animeme_audio.decode import decode_audio
    from animeme_formats.audio import audio_to_segments
    from model_store.format import load_model
    import csv

    model = load_model(args.model)
    rows = {r["id"]: r for r in csv.DictReader(open(Path(args.video).parent / "manifest.csv"))}
    split = json.loads((REPO / "model_store/models/grid-s1-split.json").read_text())
    ids = split["heldout"][: args.clips]
    audio_to_segments(Path(args.video) / f"{ids[0]}.mp4", model, transcript=rows[ids[0]]["transcript"])
    out = {}
    for mode in ("audio + transcript", "audio only"):
        rtf = []
        for cid in ids:
            data = (Path(args.video) / f"{cid}.mp4").read_bytes()
            dur = len(decode_audio(data)) / 16000
            t0 = time.perf_counter()
            res = audio_to_segments(data, model, transcript=rows[cid]["transcript"]
                                    if mode == "audio + transcript" else None)
            synthesize(model, res.segments, fps=60)
            rtf.append((time.perf_counter() - t0) / dur)
        rtf.sort()
        out[mode] = {"median": statistics.median(rtf), "p90": rtf[int(0.9 * (len(rtf) - 1))],
                     "clips": len(rtf)}
    return out


def batch(args) -> dict:
    """Post ``--lines`` GRID clips (WAV + transcript; held-out clips first) as one batch job to
    the server at ``--url`` and wait for it: wall time from upload to result."""
    import csv
    import io
    import wave
    import zipfile

    import httpx

    from animeme_audio.decode import decode_audio

    rows = list(csv.DictReader(open(Path(args.video).parent / "manifest.csv")))
    split = json.loads((REPO / "model_store/models/grid-s1-split.json").read_text())
    order = split["heldout"] + [r["id"] for r in rows if r["id"] not in set(split["heldout"])]
    text = {r["id"]: r["transcript"] for r in rows}
    buf, audio_s = io.BytesIO(), 0.0
    with zipfile.ZipFile(buf, "w") as zf:
        for cid in order[: args.lines]:
            x = decode_audio(Path(args.video) / f"{cid}.mp4")
            audio_s += len(x) / 16000
            w = io.BytesIO()
            with wave.open(w, "wb") as f:
                f.setnchannels(1), f.setsampwidth(2), f.setframerate(16000)
                f.writeframes(x.tobytes())
            zf.writestr(f"{cid}.wav", w.getvalue())
            zf.writestr(f"{cid}.txt", text[cid])
    body = buf.getvalue()
    with httpx.Client(base_url=args.url, timeout=120) as c:
        t0 = time.perf_counter()
        r = c.post("/v1/synthesize/batch", files={"file": ("lines.zip", body)},
                   data={"output": args.output, "model": args.model_ref})
        r.raise_for_status()
        job = r.json()
        while job["status"] not in ("succeeded", "failed"):
            time.sleep(0.5)
            job = c.get(f"/v1/jobs/{job['id']}").json()
        res = c.get(f"/v1/jobs/{job['id']}/result") if job["status"] == "succeeded" else None
        wall = time.perf_counter() - t0
    return {"lines": args.lines, "audio_s": round(audio_s, 1), "upload_mb": round(len(body) / 2**20, 1),
            "status": job["status"], "wall_s": round(wall, 1),
            "job_s": round((job["finished_at"] or 0) - (job["started_at"] or 0), 1),
            "succeeded": job["summary"].get("succeeded"), "failed": job["summary"].get("failed"),
            "result_mb": round(len(res.content) / 2**20, 2) if res is not None else None,
            "rtf": round(wall / audio_s, 3)}


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("table")
    t.add_argument("--heldout", default="/work/data/grid-s1_heldout")
    t.add_argument("--video", default=str(VIDEO))
    t.add_argument("--rhubarb", default=str(RHUBARB))
    t.add_argument("--model", action="append", default=None,
                   help="a model to score (repeat to compare models in one run; default the "
                   "committed grid-s1.h5)")
    t.add_argument("--rows", choices=("all", "rhubarb"), default="all",
                   help="rhubarb: only the two Rhubarb rows (no audio decoding)")
    t.add_argument("--limit", type=int, default=None)
    s = sub.add_parser("speed")
    s.add_argument("--video", default=str(VIDEO))
    s.add_argument("--model", default=str(MODEL))
    s.add_argument("--clips", type=int, default=20)
    v = sub.add_parser("validate")
    v.add_argument("--train", default="/work/data/grid-s1_train")
    v.add_argument("--video", default=str(VIDEO))
    v.add_argument("--model", default=str(MODEL))
    v.add_argument("--clips", type=int, default=40)
    v.add_argument("--heldout", default="/work/data/grid-s1_heldout",
                   help="for --part rhubarb-sim only (a diagnostic, no choice is made on it)")
    v.add_argument("--rhubarb", default=str(RHUBARB))
    v.add_argument("--part", choices=("all", "confidence", "rhubarb", "rhubarb-sim"), default="all",
                   help="confidence: only the threshold (fast); rhubarb: the Rhubarb "
                   "inventory and cue shift on the tuning's validation utterances")
    b = sub.add_parser("batch")
    b.add_argument("--url", default="http://127.0.0.1:8000")
    b.add_argument("--video", default=str(VIDEO))
    b.add_argument("--lines", type=int, default=100)
    b.add_argument("--output", default="curves")
    b.add_argument("--model-ref", default="default")
    args = p.parse_args()
    if args.cmd == "table":
        for path in args.model or [str(MODEL)]:
            res = table(args, path)
            print(f"model file {path}")
            print(markdown(res))
            print(json.dumps(res))
    elif args.cmd == "speed":
        res = speed(args)
        for mode, f in res.items():
            print(f"{mode}: {f['median']:.3f} s per s of audio (median), p90 {f['p90']:.3f}, "
                  f"{f['clips']} clips")
        print(json.dumps(res))
    elif args.cmd == "batch":
        print(json.dumps(batch(args)))
    else:
        from _audio_validate import simulated_vs_peer, validate, validate_rhubarb
        if args.part == "rhubarb-sim":
            print(json.dumps(simulated_vs_peer(args)))
        elif args.part == "rhubarb":
            res = validate_rhubarb(args)
            for row, f in res["rows"].items():
                print(f"{row}: gamma {f['gamma']:.3f} % lip disp {f['lip_disp_error']:.2f} % "
                      f"LVE {f['lve_mm']:.3f} mm closure {100 * f['closure_rate']:.0f} %")
            print(json.dumps(res))
        else:
            print(json.dumps(validate(args)))


if __name__ == "__main__":
    main()
