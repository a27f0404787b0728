"""The face frame: figures of a corpus scored in its own frame and in the model's (one run),
and the stable-point residuals the frame limit is chosen from.

    python bench/frame_fit.py --model MODEL --corpus CORPUS          # before / after
    python bench/frame_fit.py --model MODEL --residuals CORPUS       # same speaker vs other faces

``--residuals`` fits neutral templates made (as ingest makes them: generalised Procrustes of
each clip's leading-silence face, 90 mm between the outer eye corners) from disjoint subsets
of CORPUS's clips onto the model's frame, and, for comparison, the model's own template under
changes of face shape of the size that separates two people, and MediaPipe's canonical face
(from the Face Landmarker bundle, if it is there). Figures are printed, never asserted.
"""

from __future__ import annotations

import argparse
import json
import sys
import zipfile

import numpy as np
from _common import random_utterance  # noqa: F401  (sets sys.path and BLAS threads)


def before_after(model, corpus) -> dict:
    from animeme.evaluate import evaluate_model

    out = {}
    for label, fit in (("own frame (before)", False), ("model's frame (after)", True)):
        r = evaluate_model(model, corpus, frame_fit=fit)
        out[label] = {"frame": r["frame"], **{m: _pick(f) for m, f in r["methods"].items()},
                      **{m: _pick(f) for m, f in r["references"].items()}}
    return out


def _pick(f: dict) -> dict:
    return {k: round(f[k], 3) for k in ("gamma", "lip_disp_error", "lve_mm", "closure_rate")
            if f.get(k) is not None}


def _residual(shape, frame) -> float:
    from animeme.frame import fit_frame
    return fit_frame(shape, frame, limit_mm=np.inf).residual_mm


def _rest_shape(u, guard_s: float = 0.08) -> np.ndarray:
    p, s, e = u.phones[0]
    n = int(np.floor((e - guard_s) * u.fps)) if p == "SIL" else 0
    return u.X[: max(1, min(n, u.n_frames))].reshape(-1, u.X.shape[1] // 3, 3).mean(0)


def residuals(model, corpus, seed: int = 0) -> dict:
    from model_store.capture.headalign import generalized_procrustes, metric_template

    frame = model.frame
    rest = np.stack([_rest_shape(u) for u in corpus.utterances])
    order = np.random.default_rng(seed).permutation(len(rest))
    same = {}
    for k in (1, 5, 20, len(rest) // 2):
        vals = []
        for a in range(0, len(rest) - k + 1, k):
            idx = order[a:a + k]
            vals.append(_residual(metric_template(generalized_procrustes(rest[idx]))[0], frame))
            if len(vals) == 40:
                break
        same[f"{k} clips"] = {"n": len(vals), "median": round(float(np.median(vals)), 3),
                              "max": round(float(np.max(vals)), 3)}
    c = frame.template - frame.template.mean(0)
    other = {name: round(_residual(c * np.array(f), frame), 3) for name, f in (
        ("3 % wider, 3 % shorter", [1.03, 0.97, 1.0]), ("5 % wider, 5 % shorter", [1.05, 0.95, 1.0]),
        ("5 % longer", [1.0, 1.05, 1.0]), ("10 % deeper", [1.0, 1.0, 1.10]))}
    canon = canonical_face()
    if canon is not None:
        shape = frame.template.copy()
        shape[: len(canon)] = canon
        other["MediaPipe canonical face"] = round(_residual(shape, frame), 3)
    return {"same speaker (templates of disjoint clip subsets)": same, "other faces": other}


def canonical_face():
    """MediaPipe's canonical face mesh (468, 3) from the Face Landmarker bundle, or None."""
    from model_store.capture.extract import find_bundle

    try:
        blob = zipfile.ZipFile(find_bundle(None)).read("geometry_pipeline_metadata_landmarks.binarypb")
    except Exception:  # noqa: BLE001 -- optional comparison
        return None
    mesh = next(v for f, v in _fields(blob) if f == 1)          # canonical_mesh (Mesh3d)
    vb = b"".join(v for f, v in _fields(mesh) if f == 3)         # vertex_buffer: x y z u v
    return np.frombuffer(vb, "<f4").reshape(-1, 5)[:, :3].astype(np.float64)


def _fields(b: bytes):
    """(field number, value) of a protobuf message (varint, fixed32/64, length-delimited)."""
    i = 0
    while i < len(b):
        key, i = _varint(b, i)
        f, w = key >> 3, key & 7
        if w == 0:
            v, i = _varint(b, i)
        elif w == 2:
            n, i = _varint(b, i)
            v, i = b[i:i + n], i + n
        else:
            n = 4 if w == 5 else 8
            v, i = b[i:i + n], i + n
        yield f, v


def _varint(b: bytes, i: int) -> tuple[int, int]:
    r = s = 0
    while True:
        c = b[i]
        i += 1
        r |= (c & 0x7F) << s
        s += 7
        if c < 0x80:
            return r, i


def main() -> int:
    from model_store.corpus import load_corpus
    from model_store.registry import Registry

    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--model", default="default")
    p.add_argument("--corpus", help="score this corpus in its own frame and in the model's")
    p.add_argument("--residuals", help="same-speaker template residuals from this corpus")
    args = p.parse_args()
    ref, model = Registry().load(args.model, allow_paths=True)
    if model.frame is None:
        print(f"model {ref} has no face frame", file=sys.stderr)
        return 1
    out = {"model": ref}
    if args.corpus:
        out["before_after"] = before_after(model, load_corpus(args.corpus, kind="points"))
    if args.residuals:
        out["residuals_mm"] = residuals(model, load_corpus(args.residuals, kind="points"))
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
