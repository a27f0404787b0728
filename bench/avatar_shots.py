"""The lips of an ARKit-named head on P/B/M and open vowels, before/after, in one run (issue 24).

For each checkout given (e.g. main and this worktree) starts its own ``animeme serve`` (its
``.venv``, a temporary data directory, a free port), asks it for the ``grid-s1-arkit`` curves of
a few sentences, and measures the lip gap of the ARKit test head (``tests/demo/arkit_head.py``:
lips meet when mouthClose equals jawOpen, jawOpen 1 = 30 mm) on every P/B/M (the phone's
smallest gap) and open vowel (its largest). Then drops the head on the checkout's demo page in
headless Chromium (``bench/avatar_shots.mjs``), poses it at the first bilabial's and the widest
open vowel's middle of SHOT_SENTENCE, screenshots it, and measures the gap again from the
influences the page set. Screenshots: ``var/avatar_shots/{tree}-{pbm,vowel}.png``.

    .venv/bin/python bench/avatar_shots.py --tree /work/main --tree .
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "demo"))
from arkit_head import MOUTH_TARGETS, VISEMES, arkit_head_glb, lip_gap  # noqa: E402

SENTENCES = ["Bob bought a map.", "Place blue at B nine now.", "My mom made a map of Bombay.",
             "Far above the dark barn.", "Don't be afraid of the boat."]
SHOT_SENTENCE = SENTENCES[0]
BILABIAL, OPEN = ("P", "B", "M"), ("AA", "AE", "AW", "AY", "AO")
TOUCH_MM = 1.0


def _serve(tree: Path, tmp: Path) -> tuple[subprocess.Popen, str]:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    env = {k: v for k, v in os.environ.items() if not k.startswith("ANIMEME_")}
    env.update(OPENBLAS_NUM_THREADS="1", ANIMEME_DATA_DIR=str(tmp / "var"))
    proc = subprocess.Popen([str(tree / ".venv/bin/animeme"), "serve", "--host", "127.0.0.1",
                             "--port", str(port), "--workers", "1"], cwd=tmp, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    for _ in range(300):
        try:
            with urllib.request.urlopen(url + "/healthz", timeout=2):
                return proc, url
        except OSError:
            time.sleep(0.3)
    proc.kill()
    raise RuntimeError(f"{tree}: animeme serve did not come up")


def _curves(url: str, text: str) -> dict:
    body = json.dumps({"text": text, "model": "grid-s1-arkit", "fps": 60}).encode()
    req = urllib.request.Request(url + "/v1/synthesize", body, {"content-type": "application/json"})
    with urllib.request.urlopen(req, timeout=60) as r:
        return json.loads(r.read())


def _phones(doc: dict, names) -> list[tuple[dict, slice]]:
    t = np.arange(len(doc["frames"])) / doc["fps"]
    out = []
    for p in doc["phonemes"]:
        if p["phoneme"] in names:
            a, z = np.searchsorted(t, [p["start"], p["end"]])
            out.append((p, slice(int(a), int(max(z, a + 1)))))
    return out


def measure(url: str) -> tuple[dict, dict]:
    """Lip-gap figures over SENTENCES, and the shot times in SHOT_SENTENCE."""
    pbm, vowels, shots = [], [], {}
    for text in SENTENCES:
        doc = _curves(url, text)
        gap = 1000 * lip_gap(doc["channels"], np.asarray(doc["frames"]))
        pbm += [float(gap[sl].min()) for _, sl in _phones(doc, BILABIAL)]
        vowels += [float(gap[sl].max()) for _, sl in _phones(doc, OPEN)]
        if text == SHOT_SENTENCE:
            p, _ = _phones(doc, BILABIAL)[0]
            v = max(_phones(doc, OPEN), key=lambda x: gap[x[1]].max())[0]
            shots = {"pbm": 0.5 * (p["start"] + p["end"]), "vowel": 0.5 * (v["start"] + v["end"])}
    return {"pbm_touch": float(np.mean(np.array(pbm) <= TOUCH_MM)), "pbm_gap_mm_median": float(np.median(pbm)),
            "pbm_gap_mm_max": float(np.max(pbm)), "vowel_gap_mm_median": float(np.median(vowels))}, shots


def shoot(url: str, head: Path, shots: dict, out: Path, tag: str) -> dict:
    """Screenshots at the shot times; the lip gap the page's influences give there (mm)."""
    times = out / f"{tag}-times.json"
    times.write_text(json.dumps(shots))
    res = subprocess.run(["node", str(ROOT / "bench" / "avatar_shots.mjs"), url, str(head), SHOT_SENTENCE,
                          str(times), str(out), tag], cwd=ROOT, capture_output=True, text=True, check=True)
    seen = json.loads(res.stdout.strip().splitlines()[-1])
    names = [*MOUTH_TARGETS, *VISEMES]
    return {f"page_gap_mm_{k}": float(1000 * lip_gap(names, np.asarray([v[1]]))[0])
            for k, v in seen["frames"].items()} | {"page_error": seen["error"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", action="append", default=[])
    a = ap.parse_args()
    out = ROOT / "var" / "avatar_shots"
    out.mkdir(parents=True, exist_ok=True)
    head = out / "arkit_head.glb"
    head.write_bytes(arkit_head_glb())
    rows = {}
    for tree in a.tree or ["."]:
        root = Path(tree).resolve()
        with tempfile.TemporaryDirectory() as tmp:
            proc, url = _serve(root, Path(tmp))
            try:
                figs, shots = measure(url)
                figs |= shoot(url, head, shots, out, root.name)
            finally:
                proc.terminate()
                proc.wait(timeout=30)
        rows[root.name] = figs
    print(f"{'figure':22s}" + "".join(f"{t:>14s}" for t in rows))
    for k in next(iter(rows.values())):
        print(f"{k:22s}" + "".join(f"{r[k]:>14.3f}" if isinstance(r[k], float) else f"{r[k]!s:>14s}"
                                   for r in rows.values()))
    print(f"screenshots: {out}/{{{','.join(rows)}}}-{{pbm,vowel}}.png")


if __name__ == "__main__":
    main()
