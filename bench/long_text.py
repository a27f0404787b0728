"""Issue 26 item 5: do long texts slow every other request? Against real ``animeme serve``
processes of each checkout, alternately in one run: a probe client sends a short text and a
3 s phoneme request in turn (idle, then while 2 clients loop 1,500-character texts) and the
p50/p99 of each are printed, with how long a long text's request takes.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/long_text.py --repos /work/main .
    .venv/bin/python bench/long_text.py --repos . --seconds 20 --rounds 1

Each checkout runs with its own private data folder, the embedded backend and the default
settings (one API process, one embedded worker). The probe waits 0.05 s between requests
(an open, light load: the figure is what a short request waits behind the long ones). Prints
figures; never asserted (the test of the behaviour is tests/api/test_long_text.py).
"""

from __future__ import annotations

import argparse
import asyncio
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from bench.ops import Env, serve, stop  # noqa: E402
from bench.service import utterance  # noqa: E402
from bench.soak import pct  # noqa: E402

SHORT_TEXT = "Place the red ball at the end of the table, please."
SENTENCES = ("The birch canoe slid on the smooth planks. Glue the sheet to the dark blue "
             "background. It is easy to tell the depth of a well. These days a chicken leg is "
             "a rare dish. Rice is often served in round bowls. The juice of lemons makes fine "
             "punch. The box was thrown beside the parked truck. ")


def long_text(n: int = 1500) -> str:
    """``n`` characters of Harvard sentences, cut at a word."""
    text = (SENTENCES * (n // len(SENTENCES) + 1))[:n]
    return text[: text.rfind(" ")] + "."


async def probe(c: httpx.AsyncClient, seconds: float, stats: dict) -> None:
    short = {"text": SHORT_TEXT}
    phon = {"phonemes": utterance(3.0)}
    t_end = time.perf_counter() + seconds
    while time.perf_counter() < t_end:
        for kind, body in (("short_text", short), ("phonemes_3s", phon)):
            t0 = time.perf_counter()
            r = await c.post("/v1/synthesize", json=body)
            dt = time.perf_counter() - t0
            if r.status_code != 200:
                stats["errors"].append(f"{kind} {r.status_code}")
            else:
                stats[kind].append(dt)
            await asyncio.sleep(0.05)


async def long_client(c: httpx.AsyncClient, seconds: float, stats: dict, text: str) -> None:
    t_end = time.perf_counter() + seconds
    while time.perf_counter() < t_end:
        t0 = time.perf_counter()
        r = await c.post("/v1/synthesize", json={"text": text, "wait_s": 0})
        stats["long_accept"].append(time.perf_counter() - t0)
        if r.status_code not in (200, 202):
            stats["errors"].append(f"long {r.status_code} {r.text[:100]}")
            await asyncio.sleep(0.5)
            continue
        if r.status_code == 202:
            job_id = r.json()["id"]
            while (job := (await c.get(f"/v1/jobs/{job_id}")).json())["status"] not in (
                    "succeeded", "failed"):
                await asyncio.sleep(0.2)
            if job["status"] != "succeeded":
                stats["errors"].append(f"long job {job.get('error')}")
                continue
            res = await c.get(f"/v1/jobs/{job_id}/result")
            if res.status_code != 200:
                stats["errors"].append(f"long result {res.status_code}")
        stats["long_done"].append(time.perf_counter() - t0)


async def phase(url: str, seconds: float, n_long: int, text: str) -> dict:
    stats: dict = {"short_text": [], "phonemes_3s": [], "long_accept": [], "long_done": [],
                   "errors": []}
    async with httpx.AsyncClient(base_url=url, timeout=300) as c:
        await c.post("/v1/synthesize", json={"text": SHORT_TEXT})  # warm
        await asyncio.gather(probe(c, seconds, stats),
                             *(long_client(c, seconds, stats, text) for _ in range(n_long)))
    return stats


def line(name: str, s: dict) -> str:
    return (f"{name}: short text p50 {pct(s['short_text'], .5):6.1f} p99 "
            f"{pct(s['short_text'], .99):6.1f} ms ({len(s['short_text'])}); 3 s phonemes p50 "
            f"{pct(s['phonemes_3s'], .5):6.1f} p99 {pct(s['phonemes_3s'], .99):6.1f} ms "
            f"({len(s['phonemes_3s'])}); long text accepted p50 {pct(s['long_accept'], .5):6.0f} "
            f"ms, done p50 {pct(s['long_done'], .5):6.0f} ms ({len(s['long_done'])}); "
            f"errors {len(s['errors'])} {s['errors'][:3] or ''}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repos", nargs="+", type=Path, default=[Path(__file__).parents[1]])
    ap.add_argument("--python", default=None, help="default: each repo's .venv/bin/python")
    ap.add_argument("--seconds", type=float, default=30.0, help="per phase")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--chars", type=int, default=1500)
    args = ap.parse_args(argv)
    text = long_text(args.chars)
    print(f"bench/long_text.py: {time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())}, "
          f"load {os.getloadavg()[0]:.1f}; {len(text)}-character texts", flush=True)
    with tempfile.TemporaryDirectory(prefix="animeme-longtext-") as tmp:
        for rnd in range(args.rounds):
            for repo in args.repos:
                repo = repo.resolve()
                rev = subprocess.run(["git", "-C", str(repo), "rev-parse", "--short", "HEAD"],
                                     capture_output=True, text=True).stdout.strip()
                py = args.python or str(repo / ".venv" / "bin" / "python")
                data = Path(tmp) / f"r{rnd}-{repo.name}"
                data.mkdir()
                srv, url = serve(Env(repo, py, data), data, ANIMEME_JOB_STALE_S="30",
                                 ANIMEME_JOB_HEARTBEAT_S="2")
                try:
                    idle = asyncio.run(phase(url, args.seconds / 2, 0, text))
                    busy = asyncio.run(phase(url, args.seconds, 2, text))
                finally:
                    stop(srv)
                print(f"round {rnd + 1}, {repo} ({rev}), load {os.getloadavg()[0]:.1f}", flush=True)
                print("  " + line("idle         ", idle), flush=True)
                print("  " + line("2 long texts ", busy), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
