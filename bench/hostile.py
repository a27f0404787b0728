"""Hostile requests against real ``animeme serve`` processes (issue 14, items 6, 8-11 and
the minor ones): prints, per checkout, what each probe got. Figures printed, never asserted.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/hostile.py \\
        --checkout before=/work/main --checkout after=/work/i14s

Each checkout runs its own ``.venv/bin/python -m animeme_cli.main serve`` on a free port
with its own ``ANIMEME_DATA_DIR`` under a temporary folder (the shipped built-in models).
"""

from __future__ import annotations

import argparse
import io
import json
import os
import socket
import statistics
import subprocess
import sys
import tarfile
import tempfile
import threading
import time
import zipfile
from pathlib import Path

import httpx
from _common import wait_ready  # noqa: E402  (bench/ is this script's folder)

LONG_TEXT = ("The quick brown fox jumps over the lazy dog while seven wizards quietly hex a "
             "jovial bard. " * 60)[:5000]
MID_TEXT = LONG_TEXT[:1500]  # ~90 s of speech: accepted (under max_duration_s)
HELLO = {"text": "hello world"}
PHONES = [{"phoneme": p, "start": s, "end": e} for p, s, e in
          [("SIL", 0, 0.2), ("HH", 0.2, 0.3), ("AH0", 0.3, 0.45), ("L", 0.45, 0.55),
           ("OW1", 0.55, 0.8), ("SIL", 0.8, 0.9)]]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    def __init__(self, checkout: Path, data: Path, **env: str) -> None:
        data.mkdir(parents=True, exist_ok=True)
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        e = {k: v for k, v in os.environ.items() if not k.startswith("ANIMEME_")}
        e |= {"OPENBLAS_NUM_THREADS": "1", "ANIMEME_DATA_DIR": str(data)} | env
        self.log = open(data / "serve.log", "wb")
        self.proc = subprocess.Popen(
            [str(checkout / ".venv/bin/python"), "-m", "animeme_cli.main", "serve", "--port",
             str(self.port)], env=e, cwd=checkout, stdout=self.log, stderr=subprocess.STDOUT)
        wait_ready(self.proc, self.url, data / "serve.log", "/healthz")
        time.sleep(1.0)  # let the warm-up (models, eSpeak) finish

    def stop(self) -> None:
        self.proc.terminate()
        try:
            self.proc.wait(20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.log.close()


def _tar(members: list[tuple[str, bytes]]) -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tf:
        for name, data in members:
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tf.addfile(info, io.BytesIO(data))
    return buf.getvalue()


def _corpus_tgz() -> bytes:
    from model_store.corpus import write_corpus
    from model_store.synthetic import synthetic_corpus

    d = Path(tempfile.mkdtemp()) / "speaker"
    write_corpus(d, synthetic_corpus(30, seed=5))
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tf:
        tf.add(d, arcname="speaker")
    return buf.getvalue()


def _wait_job(c: httpx.Client, url: str, job: str, headers: dict | None = None) -> dict:
    for _ in range(1200):
        j = c.get(f"{url}/v1/jobs/{job}", headers=headers).json()
        if j.get("status") in ("succeeded", "failed"):
            return j
        time.sleep(0.1)
    return j


def _step(out: dict, name: str, fn) -> None:
    """One probe: its figure, or what broke it (a probe that breaks is a figure too)."""
    try:
        fn()
    except Exception as e:
        out[f"{name} crashed"] = f"{type(e).__name__}: {e}"


def open_mode(checkout: Path, root: Path, out: dict) -> None:
    s = Server(checkout, root / "open")
    c = httpx.Client(timeout=900)
    u = s.url

    def origin() -> None:  # item 6: a foreign page's form POST; a rebound Host on DELETE
        r = c.post(u + "/v1/models", data={"name": "evil", "make_default": "true"},
                   files={"file": ("c.tgz", _corpus_tgz())},
                   headers={"Origin": "http://attacker.example", "Host": "attacker.example"})
        out["6 foreign-origin multipart POST /v1/models"] = r.status_code
        if r.status_code == 202:
            j = _wait_job(c, u, r.json()["id"])
            out["6 ... then default is"] = c.get(u + "/v1/models").json()["default"] + \
                f" (job {j['status']})"

    def delete() -> None:
        r = c.post(u + "/v1/models", data={"name": "victim"}, files={"file": ("c.tgz", _corpus_tgz())})
        ver = _wait_job(c, u, r.json()["id"]).get("summary", {}).get("version")
        r = c.delete(f"{u}/v1/models/victim/{ver}", headers={"Host": "attacker.example"})
        out["6 DELETE victim (not default) with Host: attacker.example"] = r.status_code

    def lam() -> None:  # item 8
        for lam in (1e15, 1e305):
            r = c.post(u + "/v1/synthesize", json={"phonemes": PHONES, "lam": lam})
            out[f"8 lam={lam:g}"] = f"{r.status_code}" + (" (nulls)" if "null" in r.text[:100000]
                                                           and r.status_code == 200 else "")

    def paths() -> None:  # item 10: a long member name; a failed build job's error
        r = c.post(u + "/v1/models", data={"name": "x"},
                   files={"file": ("a.tgz", _tar([("a" * 300 + "/b", b"x")]))})
        out["10 long tar member: server path in the reply"] = str(root) in r.text or \
            "/.uploads/" in r.text
        r = c.post(u + "/v1/models", data={"name": "x"},
                   files={"file": ("a.tgz", _tar([("speaker/corpus.json", b"{nope")]))})
        out["10 failed build job error"] = _wait_job(c, u, r.json()["id"]).get("error")

    def members() -> None:  # minor: 100,001 empty archive members
        data = _tar([(f"m/{i}", b"") for i in range(100_001)])
        t0 = time.perf_counter()
        r = c.post(u + "/v1/models", data={"name": "x"}, files={"file": ("m.tgz", data)})
        out["minor 100,001 empty members"] = f"{r.status_code} in {time.perf_counter() - t0:.1f} s"

    def openapi() -> None:
        doc = c.get(u + "/openapi.json").json()
        req = doc["components"]["schemas"]["SynthesisRequest"]
        out["minor openapi: oneOf phonemes|text, 400 on upload"] = (
            "oneOf" in req, "400" in doc["paths"]["/v1/models"]["post"]["responses"])

    def text() -> None:  # item 9: hello world under 10 clients sending long texts
        out["9 hello world p50/p90, idle"] = _text_load(u, None)
        for label, t in (("5,000-char", LONG_TEXT), ("1,500-char", MID_TEXT)):
            out[f"9 hello world p50/p90, 10 clients x {label} texts"] = _text_load(u, t)

    try:
        for name, fn in (("6 origin", origin), ("6 delete", delete), ("8", lam), ("10", paths),
                         ("9", text), ("minor members", members), ("minor openapi", openapi)):
            _step(out, name, fn)
    finally:
        c.close()
        s.stop()


def _text_load(url: str, text: str | None, seconds: float = 20.0) -> str:
    stop = threading.Event()
    codes: dict[int, int] = {}

    def hammer() -> None:
        with httpx.Client(timeout=300) as c:
            while not stop.is_set():
                try:
                    code: int | str = c.post(url + "/v1/synthesize", json={"text": text}).status_code
                except httpx.HTTPError as e:
                    code = type(e).__name__
                codes[code] = codes.get(code, 0) + 1

    threads = [threading.Thread(target=hammer) for _ in range(10 if text else 0)]
    for t in threads:
        t.start()
    time.sleep(1.0 if text else 0)
    lat = []
    with httpx.Client(timeout=120) as c:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            t0 = time.perf_counter()
            r = c.post(url + "/v1/synthesize", json=HELLO)
            lat.append(time.perf_counter() - t0)
            assert r.status_code == 200, r.text
    stop.set()
    for t in threads:
        t.join()
    p90 = statistics.quantiles(lat, n=10)[8] if len(lat) > 1 else lat[0]
    return (f"{1e3 * statistics.median(lat):.0f} / {1e3 * p90:.0f} ms (n={len(lat)}; long "
            f"texts answered {dict(sorted(codes.items(), key=str))})")


def keyed(checkout: Path, root: Path, out: dict) -> None:
    keys = "alice:synthesize,bob:synthesize,root:admin"
    s = Server(checkout, root / "keyed", ANIMEME_API_KEYS=keys)
    c = httpx.Client(timeout=120)
    A, B, R = ({"X-API-Key": k} for k in ("alice", "bob", "root"))
    try:
        u = s.url
        r = c.post(u + "/v1/synthesize", json={"phonemes": PHONES, "wait_s": 0}, headers=A)
        job = r.json()["id"]
        _wait_job(c, u, job, A)
        out["11 bob reads alice's job / result"] = (
            c.get(f"{u}/v1/jobs/{job}", headers=B).status_code,
            c.get(f"{u}/v1/jobs/{job}/result", headers=B).status_code)
        r = c.post(u + "/v1/models", data={"name": "spk"}, headers=R,
                   files={"file": ("acme-voices.tgz", _corpus_tgz())})
        build = r.json()["id"]
        _wait_job(c, u, build, R)
        listing = c.get(u + "/v1/models", headers=A).text
        out["11 a synthesize key sees build job id / upload name in /v1/models"] = (
            build in listing, "acme-voices" in listing)
        out["10 /metrics without a key"] = c.get(u + "/metrics").status_code
    finally:
        c.close()
        s.stop()
    s = Server(checkout, root / "keyed-redis", ANIMEME_API_KEYS=keys,
               ANIMEME_REDIS_URL="redis://127.0.0.1:6398/15", ANIMEME_EMBEDDED_WORKERS="0")
    try:
        r = httpx.get(s.url + "/readyz", timeout=30)
        out["10 anonymous /readyz names the Redis address"] = "6398" in r.text
    finally:
        s.stop()


def backlog(checkout: Path, root: Path, out: dict) -> None:
    s = Server(checkout, root / "backlog", ANIMEME_EMBEDDED_WORKERS="0",
               ANIMEME_MAX_QUEUE_DEPTH="20")
    try:
        with httpx.Client(timeout=60) as c:
            codes = [c.post(s.url + "/v1/synthesize", json={"phonemes": PHONES, "wait_s": 0})
                     for _ in range(25)]
            last = codes[-1]
            out["minor 25 queued jobs, nobody consuming (depth limit 20)"] = (
                f"{[r.status_code for r in codes].count(202)} x 202, then {last.status_code}"
                f" Retry-After={last.headers.get('retry-after')}")
    finally:
        s.stop()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkout", action="append", required=True, help="LABEL=PATH")
    args = ap.parse_args(argv)
    results: dict[str, dict] = {}
    for spec in args.checkout:
        label, _, path = spec.partition("=")
        root = Path(tempfile.mkdtemp(prefix=f"animeme-hostile-{label}-"))
        out: dict = {}
        for probe in (open_mode, keyed, backlog):
            try:
                probe(Path(path), root, out)
            except Exception as e:  # a probe that breaks is a figure too
                out[f"{probe.__name__} crashed"] = f"{type(e).__name__}: {e}"
        results[label] = out
        print(f"== {label} ({path})", flush=True)
        for k, v in out.items():
            print(f"  {k}: {v}", flush=True)
    print(json.dumps(results, indent=1, default=str))
    return 0


if __name__ == "__main__":
    sys.exit(main())
