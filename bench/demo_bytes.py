"""Bytes the demo page fetches per Speak, before/after issue 24's "fetch only what it needs".

Before (the page at main): a curves reply of the face's model (for its audio, base64 in the
JSON, and its phones) and the face's GLB. After: the face's GLB (it carries the phones) and
the speech as its own resource, ``GET /v1/speech`` as Ogg Opus. Each checkout given runs in a
child process of its own (its code on ``PYTHONPATH``, the app in-process through TestClient,
gzip asked for as a browser does); the checkouts alternate, ``--rounds`` times, and the wire
bytes (what the browser downloads) and the server time per Speak are printed.

    .venv/bin/python bench/demo_bytes.py --tree /work/main --tree .
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

LINES = {"4 s": "Don't be afraid, the bear is friendly. It only wants the honey.",
         "11 s": "Welcome back, traveller. The king has been waiting for you, and the road to the "
                 "castle is long. Rest here tonight, and at dawn we ride to the mountains beyond "
                 "the river, where the old bridge stands."}
MODELS = ("grid-s1", "grid-s1-arkit")


def _wire(client, method: str, url: str, **kw) -> tuple[int, int]:
    """(bytes on the wire with gzip asked for, bytes of the body once decoded)."""
    import gzip

    with client.stream(method, url, headers={"accept-encoding": "gzip"}, **kw) as r:
        assert r.status_code == 200, r.read()[:300]
        raw = b"".join(r.iter_raw())
        gz = r.headers.get("content-encoding") == "gzip"
        return len(raw), len(gzip.decompress(raw)) if gz else len(raw)


def child(after: bool) -> dict:
    """Wire bytes and seconds of one Speak per (model, line), as this checkout's page asks."""
    here = Path(__file__).resolve().parent          # bench/service.py is not the service
    sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != here]
    from fastapi.testclient import TestClient

    from service.app import create_app
    from service.settings import Settings

    out = {}
    with tempfile.TemporaryDirectory() as tmp, TestClient(create_app(Settings(
            data_dir=Path(tmp), allowed_hosts=["testserver"]), inprocess_workers=1)) as c:
        for model in MODELS:
            for label, text in LINES.items():
                req = {"text": text, "model": model, "fps": 60, "method": "cstv"}
                t0 = time.perf_counter()
                parts = {"glb": _wire(c, "POST", "/v1/synthesize", json=req | {"output": "glb"})}
                if after:
                    parts["speech"] = _wire(c, "GET", "/v1/speech", params={"text": text, "format": "opus"})
                else:
                    parts["curves"] = _wire(c, "POST", "/v1/synthesize", json=req | {"output": "curves"})
                out[f"{model} {label}"] = {"bytes": parts, "s": time.perf_counter() - t0}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", action="append", default=[])
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--child", choices=["before", "after"])
    a = ap.parse_args()
    if a.child:
        print(json.dumps(child(a.child == "after")))
        return
    trees = [Path(t).resolve() for t in a.tree or ["."]]
    runs: dict[str, list[dict]] = {t.name: [] for t in trees}
    for _ in range(a.rounds):
        for tree in trees:
            kind = "after" if (tree / "service" / "routers" / "speech.py").exists() else "before"
            env = os.environ | {"PYTHONPATH": str(tree), "OPENBLAS_NUM_THREADS": "1"}
            res = subprocess.run([sys.executable, __file__, "--child", kind], cwd=tree, env=env,
                                 capture_output=True, text=True, check=True)
            runs[tree.name].append(json.loads(res.stdout.strip().splitlines()[-1]))
    print(f"load: {os.getloadavg()[0]:.2f}")
    print(f"{'Speak':22s}" + "".join(f"{t + ' kB':>30s}{'s':>7s}" for t in runs))
    for key in next(iter(runs.values()))[0]:
        row = f"{key:22s}"
        for rs in runs.values():
            b = {k: v[0] for k, v in rs[0][key]["bytes"].items()}
            what = " + ".join(f"{k} {v / 1024:.0f}" for k, v in b.items())
            best = min(r[key]["s"] for r in rs)
            row += f"{f'{sum(b.values()) / 1024:.0f} ({what})':>30s}{best:7.2f}"
        print(row)
    print("the same, the bodies' own sizes (no gzip):")
    for key in next(iter(runs.values()))[0]:
        print(f"{key:22s}" + "".join(
            f"{sum(v[1] for v in rs[0][key]['bytes'].values()) / 1024:>30.0f}{'':7s}" for rs in runs.values()))


if __name__ == "__main__":
    main()
