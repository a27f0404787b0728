"""WS /v1/stream: the error against the offline synthesis per look-ahead, and latency with many
concurrent real-time streams.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/stream.py errors            # the table
    .venv/bin/python bench/stream.py load --streams 100 --lookahead-ms 150     # starts a server
    .venv/bin/python bench/stream.py load --url http://127.0.0.1:8000          # a running one

``errors`` streams held-out GRID utterances (var/corpora/grid-s1_heldout, else random ones)
in process, chunked by phone and by word, and prints max / p99 / mean of
``|streamed - offline| / range`` over frames and channels, the range being each channel's
spread over all offline results (channels that never move are left out).

``load`` opens N sockets at once (starts spread over the first second), each streaming
utterances chained into ``--seconds`` of speech, word by word, each word sent when the wall
clock reaches its end (a TTS stream in real time). Per frame K (time t = K / fps):

- latency = arrival of frame K - sending of the chunk that covers t (the first chunk whose
  input reaches t), the issue's figure (target: median <= look-ahead + 20 ms);
- server lag = arrival of frame K - sending of the first chunk after which frame K could be
  final (input reaches t + look-ahead and the phone after it is known): what the server adds;
- dropped = frames never received (every stream must end with all ``ceil(duration * fps)``).

Latency is printed apart for frames in speech and in pauses: a pause's frames wait for the
phone after it (``context_phones``), which in a chained dialogue comes with the next sentence.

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


def utterances(limit: int, model) -> list[dict]:
    """Held-out utterances as {"phones": [(p, s, e)], "words": [(w, s, e)]}; random ones
    (phones only) when the corpus is not there."""
    files = sorted(glob.glob(str(HELDOUT / "*.align.json")))[:limit]
    if files:
        return [{"phones": [tuple(p) for p in d["phones"]], "words": [tuple(w) for w in d["words"]]}
                for d in (json.loads(Path(f).read_text()) for f in files)]
    from _common import random_utterance

    return [{"phones": random_utterance(model, 3.0, seed=i), "words": []} for i in range(limit)]


def word_chunks(u: dict) -> list[list[tuple]]:
    """Each word's phones (the pauses between them are the tiling's silence), then the rest."""
    ph, out = u["phones"], []
    for _, s, e in u["words"]:
        out.append([p for p in ph if p[1] >= s - 1e-6 and p[2] <= e + 1e-6 and p[0] != "SIL"])
    rest = [p for p in ph if u["words"] and p[1] >= u["words"][-1][2] - 1e-6]
    return [c for c in out + [rest] if c] if u["words"] else [[p] for p in ph]


# ---- errors --------------------------------------------------------------------------------
def errors(args) -> None:
    import numpy as np

    from animeme.stream import Stream
    from animeme.synthesis import synthesize
    from model_store.format import load_model
    from model_store.registry import resolve_model

    model = load_model(resolve_model(args.model))
    utts = utterances(args.utterances, model)
    refs = [synthesize(model, u["phones"], fps=60).values for u in utts]
    span = np.ptp(np.concatenate(refs), axis=0)
    live = span > 1e-6
    print(f"model {args.model}, {len(utts)} utterances, {int(live.sum())} moving channels; "
          "error in % of each channel's range")
    print("| look-ahead | chunks | context phones | max | p99 (per frame) | mean |\n"
          "|---|---|---|---|---|---|")
    for la, mode, ctx in ((la, mode, ctx) for la in args.lookaheads for mode in ("phone", "word")
                          for ctx in args.context_phones):
        if True:
            e = []
            for u, ref in zip(utts, refs):
                st = Stream(model, fps=60, lookahead_s=la / 1000,
                            context_phones=None if ctx == "all" else int(ctx))
                seq = [[p] for p in u["phones"]] if mode == "phone" else word_chunks(u)
                out = [st.push(c) for c in seq] + [st.finish()]
                V = model.decode(np.concatenate([o.weights for o in out if o is not None]))
                e.append(np.abs(V - ref)[:, live] / span[live])
            e = np.concatenate(e)
            print(f"| {la:g} ms | {mode} | {ctx} | {100 * e.max():.2f} | "
                  f"{100 * np.percentile(e.max(axis=1), 99):.2f} | {100 * e.mean():.3f} |")


# ---- load ----------------------------------------------------------------------------------
async def one_stream(url: str, chunks: list[list[tuple]], la_s: float, delay: float,
                     out: dict) -> None:
    import websockets

    await asyncio.sleep(delay)
    sent: list[tuple[float, float, float]] = []     # (wall, input end, known end) per chunk
    got: dict[int, float] = {}
    async with websockets.connect(url, max_size=2**24) as ws:
        await ws.send(json.dumps({"type": "start", "model": out["model"], "fps": 60,
                                  "lookahead_ms": la_s * 1000}))

        async def reader() -> None:
            async for raw in ws:
                now = time.perf_counter()
                m = json.loads(raw)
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
            sent.append((time.perf_counter(), c[-1][2], c[0][1]))
        await ws.send(json.dumps({"type": "end"}))
        await task
    ends = [e for _, e, _ in sent]
    speech = [(s, e) for c in chunks for p, s, e in c if p not in ("SIL", "SP")]
    for k, t_recv in got.items():
        t = k / 60
        i = next((j for j, e in enumerate(ends) if e >= t - 1e-9), len(sent) - 1)
        talking = any(s <= t < e for s, e in speech)
        out["latency" if talking else "pause"].append(t_recv - sent[i][0])
        # final once the input reaches t + look-ahead and the next phone is there: the first
        # chunk reaching that far, or the one after it when that chunk ends there
        j = next((j for j, e in enumerate(ends) if e >= t + la_s - 1e-9), len(sent) - 1)
        out["lag"].append(t_recv - sent[min(j + 1, len(sent) - 1)][0])
    out["expected"] += int(round(chunks[-1][-1][2] * 60 + 0.4999))
    out["received"] += len(got)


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


def load(args) -> None:
    proc = None
    url = args.url
    if url is None:
        import socket

        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        url = f"http://127.0.0.1:{port}"
        tmp = Path(tempfile.mkdtemp(prefix="animeme-stream-bench-"))
        log = tmp / "serve.log"
        env = os.environ | {"OPENBLAS_NUM_THREADS": "1", "ANIMEME_DATA_DIR": str(tmp),
                            "ANIMEME_STREAM_CONTEXT_PHONES":
                                args.context_phones}
        proc = subprocess.Popen([sys.executable, "-m", "animeme_cli.main", "serve", "--port",
                                 str(port), "--workers", "0", "--api-workers",
                                 str(args.api_workers)], env=env, cwd=tmp,
                                stdout=open(log, "wb"), stderr=subprocess.STDOUT)
        wait_ready(proc, url, log)
    try:
        out = {"model": args.model, "latency": [], "pause": [], "lag": [], "expected": 0,
               "received": 0, "n": [], "errors": []}
        utts = utterances(40, None)
        ws_url = url.replace("http", "ws", 1) + "/v1/stream"
        la = args.lookahead_ms / 1000

        async def main() -> None:
            await asyncio.gather(*(one_stream(ws_url, chained(utts, args.seconds, i, args.chunks), la,
                                              i / args.streams, out)
                                   for i in range(args.streams)))

        cpu0 = cpu_seconds(proc.pid) if proc is not None else None
        t0 = time.perf_counter()
        asyncio.run(main())
        wall = time.perf_counter() - t0
        cpu = cpu_seconds(proc.pid) - cpu0 if proc is not None else None
        q = lambda xs, p: 1000 * statistics.quantiles(xs, n=100)[p - 1]   # noqa: E731
        print(f"{args.streams} streams x {args.seconds:g} s by {args.chunks}, look-ahead "
              f"{args.lookahead_ms:g} ms, context_phones {args.context_phones}, "
              f"{args.api_workers} API process(es), {wall:.1f} s wall")
        print(f"latency (chunk covering t -> frame t), frames in speech: median {1000 * statistics.median(out['latency']):.1f} ms, "
              f"p90 {q(out['latency'], 90):.1f}, p99 {q(out['latency'], 99):.1f}")
        print(f"  in pauses (they wait for the next phone): median "
              f"{1000 * statistics.median(out['pause']):.1f} ms, p90 {q(out['pause'], 90):.1f}")
        print(f"server lag (frame final -> frame received): median {1000 * statistics.median(out['lag']):.1f} ms, "
              f"p90 {q(out['lag'], 90):.1f}, p99 {q(out['lag'], 99):.1f}")
        print(f"frames: {out['received']} received of {out['expected']} expected "
              f"(dropped {out['expected'] - out['received']}), "
              f"errors {len(out['errors'])} {out['errors'][:2]}")
        if cpu is not None:
            speech = out["expected"] / 60
            print(f"server CPU: {cpu:.1f} s for {speech:.0f} s of streamed speech = "
                  f"{1000 * cpu / speech:.1f} ms per stream-second, i.e. about "
                  f"{speech / cpu:.0f} real-time streams per core")
    finally:
        if proc is not None:
            proc.terminate()
            proc.wait(20)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    e = sub.add_parser("errors")
    e.add_argument("--model", default="grid-s1-arkit")
    e.add_argument("--utterances", type=int, default=40)
    e.add_argument("--lookaheads", type=float, nargs="+", default=[50, 100, 150, 250])
    e.add_argument("--context-phones", nargs="+", default=["1", "all"],
                   help="Stream(context_phones=...): a number, or `all` (the model's reach)")
    ld = sub.add_parser("load")
    ld.add_argument("--url")
    ld.add_argument("--model", default="grid-s1-arkit")
    ld.add_argument("--streams", type=int, default=100)
    ld.add_argument("--seconds", type=float, default=9.0)
    ld.add_argument("--lookahead-ms", type=float, default=150)
    ld.add_argument("--api-workers", type=int, default=1)
    ld.add_argument("--chunks", choices=("word", "phone"), default="word")
    ld.add_argument("--context-phones", default="1", help="the server's "
                    "ANIMEME_STREAM_CONTEXT_PHONES (`all`: the model's reach)")
    args = ap.parse_args()
    errors(args) if args.cmd == "errors" else load(args)


if __name__ == "__main__":
    main()
