"""Shared helpers for the benchmarks (figures printed, never asserted)."""

from __future__ import annotations

import os
import sys
from pathlib import Path

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402


def wait_ready(proc, url: str, log: Path, path: str = "/readyz", timeout_s: float = 90.0) -> None:
    """Poll ``url + path`` until it answers 200; RuntimeError with the end of the server's
    ``log`` if ``proc`` exits first or ``timeout_s`` passes."""
    import time

    import httpx

    deadline = time.monotonic() + timeout_s
    while True:
        try:
            if httpx.get(url + path, timeout=3).status_code == 200:
                return
        except httpx.HTTPError:
            pass
        if proc.poll() is not None or time.monotonic() > deadline:
            tail = log.read_text(errors="replace")[-3000:] if log.exists() else ""
            raise RuntimeError(f"server did not start (see {log}):\n{tail}")
        time.sleep(0.2)


def load_or_build_model(ref: str | None):
    """The named model, else the default model, else a SYNTHETIC one built here."""
    from animeme.errors import AnimemeError
    from model_store.format import load_model
    from model_store.registry import resolve_model

    for r in ([ref] if ref else ["default"]):
        try:
            return load_model(resolve_model(r))
        except AnimemeError:
            if ref:
                raise
    from model_store.synthetic import synthetic_corpus
    from animeme.build import build
    return build(synthetic_corpus(300, seed=1), name="synthetic")



def random_utterance(model, seconds: float, seed: int = 0):
    """Phones drawn from the model's inventory, timed by its duration statistics."""
    rng = np.random.default_rng(seed)
    units = [p for p in model.phones if p not in ("SIL", "SP")]
    dur = model.durations
    out, t = [("SIL", 0.0, 0.2)], 0.2
    while t < seconds - 0.2:
        p = units[rng.integers(len(units))]
        d = max(0.02, rng.normal(dur[p][0], 0.3 * dur[p][0]))
        out.append((p, t, t + d))
        t += d
    out.append(("SIL", t, max(t + 0.05, seconds)))
    return out
