"""A stand-in for `animeme serve` for working on the demo page without models.

Serves service/static at / and answers /v1/models and /v1/synthesize in the documented shapes
(issues 4 and 5) with made-up curves, a GLB from glb_fixtures and a tone as the "speech"
(in the curves reply, and as GET /v1/speech).
Run: `python tests/demo/stub_server.py [PORT]`. The demo test uses the real service instead.
"""

from __future__ import annotations

import base64
import io
import json
import sys
import wave
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))
from glb_fixtures import ARKIT_TARGETS, VISEMES, face_glb  # noqa: E402  (the ARKit names)

STATIC = Path(__file__).resolve().parents[2] / "service" / "static"
MODELS = [
    {"name": "grid-s1", "version": 1, "kind": "points", "default": True},
    {"name": "grid-s1-arkit", "version": 1, "kind": "weights", "channels": list(ARKIT_TARGETS)},
]


def _curves(text: str, fps: float, method: str, n: int) -> tuple[np.ndarray, np.ndarray, list]:
    dur = 0.3 + 0.07 * len(text)
    t = np.arange(int(dur * fps) + 1) / fps
    k = 1.0 if method == "cstv" else 0.5
    W = np.stack([0.5 * (1 - np.cos(2 * np.pi * t * (1.3 + 0.4 * i) * k)) * np.sin(np.pi * t / dur) ** 2
                  for i in range(n)], axis=1)
    segs = [{"phoneme": "SIL", "start": 0.0, "end": 0.15}]
    step = (dur - 0.3) / max(len(text.split()), 1)
    for j, w in enumerate(text.split()):
        segs.append({"phoneme": w[:2].upper(), "start": 0.15 + j * step, "end": 0.15 + (j + 1) * step})
    segs.append({"phoneme": "SIL", "start": dur - 0.15, "end": dur})
    return t, W, segs


def _wav(dur: float) -> str:
    sr = 16000
    t = np.arange(int(dur * sr)) / sr
    x = (0.2 * np.sin(2 * np.pi * 220 * t) * 32767).astype("<i2")
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(sr)
        w.writeframes(x.tobytes())
    return base64.b64encode(buf.getvalue()).decode()


JOBS: dict[str, tuple[int, bytes, str]] = {}  # `wait_s: 0` requests: id -> finished answer


class Handler(SimpleHTTPRequestHandler):
    def __init__(self, *a, **kw):
        super().__init__(*a, directory=str(STATIC), **kw)

    def log_message(self, *a):
        pass

    def _send(self, code: int, body: bytes, ctype: str) -> None:
        self.send_response(code)
        self.send_header("content-type", ctype)
        self.send_header("content-length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def do_GET(self):
        if self.path == "/v1/models":
            return self._send(200, json.dumps({"models": MODELS}).encode(), "application/json")
        if self.path.startswith("/v1/jobs/"):
            job_id = self.path.split("/")[3]
            if job_id not in JOBS:
                return self._send(404, b'{"error":{"type":"JobNotFound","message":"no such job"}}',
                                  "application/json")
            if self.path.endswith("/result"):
                return self._send(*JOBS[job_id])
            status = {"id": job_id, "status": "succeeded", "progress": 1.0, "stage": "done",
                      "result_url": f"/v1/jobs/{job_id}/result"}
            return self._send(200, json.dumps(status).encode(), "application/json")
        if self.path.startswith("/v1/speech?"):     # the tone, as long as the made-up curves
            from urllib.parse import parse_qs, urlsplit

            text = parse_qs(urlsplit(self.path).query).get("text", [""])[0]
            return self._send(200, base64.b64decode(_wav(0.3 + 0.07 * len(text))), "audio/wav")
        return super().do_GET()

    def _answer(self, req: dict, code: int, body: bytes, ctype: str) -> None:
        if req.get("wait_s") == 0 and code == 200:
            job_id = f"job{len(JOBS) + 1}"
            JOBS[job_id] = (code, body, ctype)
            self.send_response(202)
            self.send_header("location", f"/v1/jobs/{job_id}")
            self.send_header("content-type", "application/json")
            self.send_header("content-length", "2")
            self.end_headers()
            self.wfile.write(b"{}")
            return None
        return self._send(code, body, ctype)

    def do_POST(self):
        if self.path != "/v1/synthesize":
            return self._send(404, b'{"detail":"Not Found"}', "application/json")
        req = json.loads(self.rfile.read(int(self.headers["content-length"])))
        model = req.get("model", "default")
        if model not in ("default", "grid-s1", "grid-s1-arkit"):
            msg = f"`model` {model!r} not found; available: grid-s1, grid-s1-arkit"
            return self._send(404, json.dumps({"detail": msg}).encode(), "application/json")
        arkit = model == "grid-s1-arkit"
        n = len(ARKIT_TARGETS) if arkit else 6
        t, W, segs = _curves(req.get("text", ""), req.get("fps", 60), req.get("method", "cstv"), n)
        channels = list(ARKIT_TARGETS) if arkit else [f"b{i}" for i in range(n)]
        if arkit:  # the avatar fields of a weights model, roughly: intensity, one blink, visemes
            W = np.clip(W * float(req.get("intensity", 1.0)), 0, 1)
            blink = np.exp(-(((t - 0.5 * t[-1]) / 0.06) ** 2)) if req.get("blinks") is not False \
                else 0 * t
            for c in ("eyeBlinkLeft", "eyeBlinkRight"):
                W[:, channels.index(c)] = blink
            if req.get("channels") in ("visemes", "both"):
                V = 0.8 * W[:, np.arange(len(VISEMES)) % 8]  # made up: the mouth channels, reused
                W = V if req["channels"] == "visemes" else np.concatenate([W, V], axis=1)
                channels = list(VISEMES) if req["channels"] == "visemes" else channels + list(VISEMES)
        out = req.get("output", "curves")
        if out == "glb":
            return self._answer(req, 200, face_glb(t, W), "model/gltf-binary")
        if out == "csv":
            rows = ["time," + ",".join(channels)] + [
                f"{ti:.4f}," + ",".join(f"{v:.4f}" for v in row) for ti, row in zip(t, W)]
            return self._answer(req, 200, "\n".join(rows).encode(), "text/csv")
        body = {"model": model, "method": req.get("method"), "fps": req.get("fps", 60),
                "channels": channels, "times": t.tolist(), "values": W.tolist(),
                "segments": segs, "audio": {"media_type": "audio/wav", "base64": _wav(t[-1])}}
        return self._answer(req, 200, json.dumps(body).encode(), "application/json")


if __name__ == "__main__":
    port = int(sys.argv[1]) if len(sys.argv) > 1 else 8765
    print(f"stub on http://127.0.0.1:{port}/", flush=True)
    ThreadingHTTPServer(("127.0.0.1", port), Handler).serve_forever()
