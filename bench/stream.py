"""WS /v1/stream: the error against the offline synthesis per look-ahead, and latency with many
concurrent real-time streams.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/stream.py errors            # the table
    .venv/bin/python bench/stream.py load --streams 100 --lookahead-ms 150     # starts a server
    .venv/bin/python bench/stream.py load --url http://127.0.0.1:8000          # a running one

``errors`` streams held-out GRID utterances (var/corpora/grid-s1_heldout; else GRID's own word
timings, ``utterances``) in process, chunked by phone and by word, per sending rule
(``--rules``), and prints max / p99 / mean of ``|streamed - offline| / range`` over frames and
channels, the range being each channel's spread over all offline results (channels that never
move are left out), and the latency the rule itself costs (no compute: ``streamed``).

``bench/stream_truth.py`` scores the rules against the captured face instead.

``load`` opens N sockets at once (starts spread over the first second), each streaming
utterances chained into ``--seconds`` of speech, word by word, each word sent when the wall
clock reaches its end (a TTS stream in real time). Per frame K (time t = K / fps):

- latency = arrival of frame K - sending of the chunk that covers t (the first chunk whose
  input reaches t), the issue's figure (target: median <= look-ahead + 20 ms);
- server lag = arrival of frame K - sending of the chunk after which it is out in an
  in-process replay of the same chunks (``releases``): what the server adds;
- dropped = frames never received (every stream must end with all ``ceil(duration * fps)``).

Latency is printed apart for frames in speech and in pauses: a pause's frames wait for the
phones after it (``context_phones``), which in a chained dialogue come with the next sentence.
``--repo DIR`` starts the server from another checkout (old against new, in one session).

The client shares the cores with the server; figures are conservative. Never asserted.
"""

from __future__ import annotations

import argparse
import asyncio
import glob
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import wait_ready  # noqa: E402  (bench/ is this script's folder)

REPO = Path(__file__).resolve().parents[1]
HELDOUT = REPO / "var" / "corpora" / "grid-s1_heldout"
GRID_ALIGN = Path(os.environ.get("ANIMEME_GRID_ALIGN", REPO.parent / "shared" / "corpora"
                                 / "grid-s1" / "align"))


def utterances(limit: int, model, source: str = "auto") -> list[dict]:
    """Held-out utterances as {"phones": [(p, s, e)], "words": [(w, s, e)]}: the ingested
    held-out split if there is one (``source`` "auto" or "heldout"); else (or with "align")
    GRID's own word timings (the last ``limit`` .align files of ``GRID_ALIGN``, each word's
    lexicon phones spread over it, as the ``words`` input does); else random phones."""
    files = sorted(glob.glob(str(HELDOUT / "*.align.json")))[:limit] if source != "align" else []
    if source == "heldout" and not files:
        raise SystemExit(f"no held-out alignments in {HELDOUT}")
    if files:
        return [{"phones": [tuple(p) for p in d["phones"]], "words": [tuple(w) for w in d["words"]]}
                for d in (json.loads(Path(f).read_text()) for f in files)]
    files = sorted(glob.glob(str(GRID_ALIGN / "*.align")))[-limit:]
    if files:
        return [grid_utterance(f) for f in files]
    from _common import random_utterance

    return [{"phones": random_utterance(model, 3.0, seed=i), "words": []} for i in range(limit)]


def grid_utterance(path: str) -> dict:
    """A GRID .align file's words (silences between them) and their lexicon phones."""
    from model_store.capture.align import read_grid_align
    from service.routers.stream import words_to_segments

    words = [w for w in read_grid_align(path) if w[0] not in ("sil", "sp")]
    phones = [(g.phoneme, g.start, g.end) for w, s, e in words
              for g in words_to_segments([{"word": w, "start": s, "end": e}])]
    end = read_grid_align(path)[-1][2]
    return {"phones": phones + [("SIL", phones[-1][2], end)], "words": words}


def word_chunks(u: dict) -> list[list[tuple]]:
    """Each word's phones (the pauses between them are the tiling's silence), then the rest."""
    ph, out = u["phones"], []
    for _, s, e in u["words"]:
        out.append([p for p in ph if p[1] >= s - 1e-6 and p[2] <= e + 1e-6 and p[0] != "SIL"])
    rest = [p for p in ph if u["words"] and p[1] >= u["words"][-1][2] - 1e-6]
    return [c for c in out + [rest] if c] if u["words"] else [[p] for p in ph]


# ---- errors ----------------------------------------------------------------------------
def rule(text: str) -> dict:
    """``CONTEXT/FINAL`` (e.g. ``all/0.5``) -> Stream's context_phones and final_ahead."""
    ctx, _, fa = text.partition("/")
    return {"context_phones": None if ctx == "all" else int(ctx), "final_ahead": float(fa or 0.5)}


def streamed(model, u: dict, mode: str, la_ms: float, kw: dict):
    """Stream ``u`` by phone or word, each chunk handed over at the time its input ends.
    Returns the weights and, per frame, the latency at zero compute: when the chunk that let
    it out ended minus when the chunk covering its time ended (the issue's figure, less what
    the server adds), for the frames in speech."""
    import numpy as np

    from animeme.stream import Stream

    st = Stream(model, fps=60, lookahead_s=la_ms / 1000, **kw)
    seq = [[p] for p in u["phones"]] if mode == "phone" else word_chunks(u)
    ends = np.array([c[-1][2] for c in seq])
    out = [(i, st.push(c)) for i, c in enumerate(seq)] + [(len(seq) - 1, st.finish())]
    out = [(i, f) for i, f in out if f is not None]
    speech = [(s, e) for p, s, e in u["phones"] if p not in ("SIL", "SP")]
    lat = [ends[i] - ends[min(np.searchsorted(ends, t - 1e-9), len(ends) - 1)]
           for i, f in out for t in f.times if any(s <= t < e for s, e in speech)]
    return np.concatenate([f.weights for _, f in out]), lat


def errors(args) -> None:
    import numpy as np

    from animeme.synthesis import synthesize
    from model_store.format import load_model
    from model_store.registry import resolve_model

    model = load_model(resolve_model(args.model))
    utts = utterances(args.utterances, model, args.source)
    refs = [synthesize(model, u["phones"], fps=60).values for u in utts]
    span = np.ptp(np.concatenate(refs), axis=0)
    live = span > 1e-6
    print(f"model {args.model}, {len(utts)} utterances, {int(live.sum())} moving channels; "
          "error in % of each channel's range; latency at zero compute (chunk covering t ->"
          " chunk that lets frame t out, each chunk handed over when its input ends)")
    print("| look-ahead | chunks | context phones / final ahead | max | p99 (per frame) | mean "
          "| latency median / p90 |\n|---|---|---|---|---|---|---|")
    for la in args.lookaheads:
        for mode in ("word", "phone"):
            for r in args.rules:
                e, lat = [], []
                for u, ref in zip(utts, refs):
                    W, lt = streamed(model, u, mode, la, rule(r))
                    e.append(np.abs(model.decode(W) - ref)[:, live] / span[live])
                    lat += lt
                e = np.concatenate(e)
                print(f"| {la:g} ms | {mode} | {r} | {100 * e.max():.2f} | "
                      f"{100 * np.percentile(e.max(axis=1), 99):.2f} | {100 * e.mean():.3f} | "
                      f"{1000 * np.median(lat):.0f} / {1000 * np.percentile(lat, 90):.0f} ms |",
                      flush=True)


# ---- load ----------------------------------------------------------------------------------
async def one_stream(url: str, chunks: list[list[tuple]], release: dict[int, int] | None,
                     la_s: float, delay: float, out: dict) -> None:
    """One real-time stream; ``release[K]`` is the chunk after which frame K is out with no
    compute (an in-process replay, ``releases``), None when the server's rule is not this one."""
    import orjson
    import websockets

    await asyncio.sleep(delay)
    sent: list[float] = []                          # wall time per chunk
    got: dict[int, float] = {}
    async with websockets.connect(url, max_size=2**24, additional_headers=out["headers"]) as ws:
        await ws.send(json.dumps({"type": "start", "model": out["model"], "fps": 60,
                                  "lookahead_ms": la_s * 1000}))

        async def reader() -> None:
            async for raw in ws:
                now = time.perf_counter()
                m = orjson.loads(raw)           # the client's CPU is the server's competition
                if m["type"] == "frames":
                    for i in range(len(m["frames"])):
                        got[m["start"] + i] = now
                elif m["type"] == "done":
                    out["n"].append(m["n_frames"])
                else:
                    out["errors"].append(m)

        task = asyncio.create_task(reader())
        t0 = time.perf_counter()
        for c in chunks:
            await asyncio.sleep(max(0.0, t0 + c[-1][2] - time.perf_counter()))
            await ws.send(json.dumps({"type": "phonemes", "phonemes": [
                {"phoneme": p, "start": s, "end": e} for p, s, e in c]}))
            sent.append(time.perf_counter())
        await ws.send(json.dumps({"type": "end"}))
        await task
    ends = [c[-1][2] for c in chunks]
    speech = [(s, e) for c in chunks for p, s, e in c if p not in ("SIL", "SP")]
    for k, t_recv in got.items():
        t = k / 60
        i = next((j for j, e in enumerate(ends) if e >= t - 1e-9), len(sent) - 1)
        talking = any(s <= t < e for s, e in speech)
        out["latency" if talking else "pause"].append(t_recv - sent[i])
        if release is not None and k in release:
            out["lag"].append(t_recv - sent[release[k]])
    out["expected"] += int(round(chunks[-1][-1][2] * 60 + 0.4999))
    out["received"] += len(got)


def releases(model, chunks: list[list[tuple]], la_s: float, kw: dict) -> dict[int, int]:
    """Frame -> the chunk after which an in-process ``Stream`` lets it out (the last chunk's
    index for the frames ``end`` lets out)."""
    from animeme.stream import Stream

    st, out = Stream(model, fps=60, lookahead_s=la_s, **kw), {}
    for i, c in enumerate(chunks):
        f = st.push(c)
        out.update({} if f is None else {f.start + j: i for j in range(len(f.times))})
    f = st.finish()
    out.update({} if f is None else {f.start + j: len(chunks) - 1 for j in range(len(f.times))})
    return out


def chained(utts: list[dict], seconds: float, start: int, by: str) -> list[list[tuple]]:
    """Utterances one after another (times shifted) until ``seconds`` of speech, in chunks of
    a word (``by="word"``) or a phone."""
    out, t, i = [], 0.0, start
    while t < seconds:
        u = utts[i % len(utts)]
        chunks = word_chunks(u) if by == "word" else [[p] for p in u["phones"]]
        out += [[(p, s + t, e + t) for p, s, e in c] for c in chunks]
        t += u["phones"][-1][2]
        i += 1
    return out


def cpu_seconds(pid: int) -> float:
    """User + system CPU seconds of process ``pid`` and its live descendants (Linux /proc)."""
    tick = os.sysconf("SC_CLK_TCK")
    stats = {}
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                f = (d / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            stats[int(d.name)] = (int(f[1]), (int(f[11]) + int(f[12])) / tick)   # ppid, cpu
    todo, total = [pid], 0.0
    while todo:
        p = todo.pop()
        total += stats.get(p, (0, 0.0))[1]
        todo += [c for c, (pp, _) in stats.items() if pp == p]
    return total


def start_server(args) -> tuple[subprocess.Popen, str]:
    """``animeme serve`` from ``args.repo`` (this checkout by default) on a free port."""
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    repo = Path(args.repo or REPO).resolve()
    tmp = Path(tempfile.mkdtemp(prefix="animeme-stream-bench-"))
    log = tmp / "serve.log"
    env = os.environ | {"OPENBLAS_NUM_THREADS": "1", "ANIMEME_DATA_DIR": str(tmp),
                        "PYTHONPATH": str(repo),
                        "ANIMEME_STREAM_CONTEXT_PHONES": args.context_phones,
                        "ANIMEME_STREAM_FINAL_AHEAD": str(args.final_ahead)}
    proc = subprocess.Popen([sys.executable, "-m", "animeme_cli.main", "serve", "--port",
                             str(port), "--workers", "0", "--api-workers",
                             str(args.api_workers)], env=env, cwd=tmp,
                            stdout=open(log, "wb"), stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    wait_ready(proc, url, log)
    return proc, url


def load(args) -> None:
    from model_store.format import load_model
    from model_store.registry import resolve_model

    proc, url = start_server(args) if args.url is None else (None, args.url)
    try:
        out = {"model": args.model, "latency": [], "pause": [], "lag": [], "expected": 0,
               "received": 0, "n": [], "errors": [],
               "headers": {"X-API-Key": args.key} if args.key else {}}
        model = load_model(resolve_model(args.model))
        utts = utterances(40, model)
        ws_url = url.replace("http", "ws", 1) + "/v1/stream"
        la = args.lookahead_ms / 1000
        plans = [chained(utts, args.seconds, i, args.chunks) for i in range(args.streams)]
        kw = rule(f"{args.context_phones}/{args.final_ahead}")
        rel = [None if args.repo else releases(model, c, la, kw) for c in plans]

        async def main() -> None:
            await asyncio.gather(*(one_stream(ws_url, plans[i], rel[i], la, i / args.streams, out)
                                   for i in range(args.streams)))

        cpu0 = cpu_seconds(proc.pid) if proc is not None else None
        t0, c0 = time.perf_counter(), time.process_time()
        asyncio.run(main())
        wall = time.perf_counter() - t0
        out["client_cpu"] = time.process_time() - c0
        cpu = cpu_seconds(proc.pid) - cpu0 if proc is not None else None
        report(args, out, wall, cpu)
    finally:
        if proc is not None:
            proc.terminate()
            proc.wait(20)


def report(args, out: dict, wall: float, cpu: float | None) -> None:
    def q(xs, p):
        return 1000 * statistics.quantiles(xs, n=100)[p - 1] if len(xs) > 1 else float("nan")

    def med(xs):
        return 1000 * statistics.median(xs) if xs else float("nan")

    print(f"{args.streams} streams x {args.seconds:g} s by {args.chunks}, look-ahead "
          f"{args.lookahead_ms:g} ms, context_phones {args.context_phones}, final_ahead "
          f"{args.final_ahead:g}, {args.api_workers} API process(es), server "
          f"{args.repo or 'this checkout'}, {wall:.1f} s wall, load {os.getloadavg()[0]:.1f}")
    print(f"latency (chunk covering t -> frame t), frames in speech: median "
          f"{med(out['latency']):.1f} ms, p90 {q(out['latency'], 90):.1f}, "
          f"p99 {q(out['latency'], 99):.1f}")
    print(f"  in pauses (they wait for the next phone): median {med(out['pause']):.1f} ms, "
          f"p90 {q(out['pause'], 90):.1f}")
    print(f"server lag (the chunk that lets frame t out -> frame t received): median "
          f"{med(out['lag']):.1f} ms, p90 {q(out['lag'], 90):.1f}, p99 {q(out['lag'], 99):.1f}")
    print(f"frames: {out['received']} received of {out['expected']} expected "
          f"(dropped {out['expected'] - out['received']}), "
          f"errors {len(out['errors'])} {out['errors'][:2]}")
    if cpu is not None:
        speech = out["expected"] / 60
        print(f"server CPU: {cpu:.1f} s for {speech:.0f} s of streamed speech = "
              f"{1000 * cpu / speech:.1f} ms per stream-second, i.e. about "
              f"{speech / cpu:.0f} real-time streams per core; the load generator used "
              f"{out['client_cpu']:.1f} s")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("errors")
    e.add_argument("--model", default="grid-s1-arkit")
    e.add_argument("--utterances", type=int, default=40)
    e.add_argument("--lookaheads", type=float, nargs="+", default=[50, 100, 150, 250])
    e.add_argument("--rules", nargs="+", default=["all/0.5", "all/0", "all/1", "1/0.5", "0/0"],
                   help="CONTEXT/FINAL: Stream(context_phones=CONTEXT (a number, or `all`: the "
                        "model's reach), final_ahead=FINAL)")
    e.add_argument("--source", choices=("auto", "heldout", "align"), default="auto",
                   help="the ingested held-out split's phones (auto: when there is one) or GRID's "
                        ".align word timings with lexicon phones")
    ld = sub.add_parser("load")
    ld.add_argument("--url")
    ld.add_argument("--model", default="grid-s1-arkit")
    ld.add_argument("--streams", type=int, default=100)
    ld.add_argument("--seconds", type=float, default=9.0)
    ld.add_argument("--lookahead-ms", type=float, default=150)
    ld.add_argument("--api-workers", type=int, default=1)
    ld.add_argument("--chunks", choices=("word", "phone"), default="word")
    ld.add_argument("--context-phones", default="all", help="the server's "
                    "ANIMEME_STREAM_CONTEXT_PHONES (`all`: the model's reach)")
    ld.add_argument("--final-ahead", type=float, default=0.5,
                    help="the server's ANIMEME_STREAM_FINAL_AHEAD")
    ld.add_argument("--repo", help="start the server from this checkout (e.g. an older one "
                    "to compare); no server lag then (its rule may differ)")
    ld.add_argument("--key", help="an API key for a running server (--url)")
    args = ap.parse_args()
    errors(args) if args.cmd == "errors" else load(args)


if __name__ == "__main__":
    main()
