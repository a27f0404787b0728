"""Avatar-ready speech (issue 24): what an ARKit / Oculus-viseme avatar receives from text.

Runs each given checkout's own code (its ``.venv/bin/python``, in one run: e.g. main and this
worktree) on a fixed sentence list with ``grid-s1-arkit`` from text, 60 fps, default avatar
options and ``channels="both"``, every sentence spoken twice in one process, and prints:

- sealed: share of P/B/M phones with a frame where ``mouthClose >= jawOpen - 0.02``;
- vowel jaw: median over open vowels (AA AE AW AY AO) of the phone's peak ``jawOpen``;
  jaw p95: the 95th percentile of ``jawOpen`` over all frames;
- funnel / pucker / stretch max: the largest ``mouthFunnel``, ``mouthPucker``, mean stretch;
- viseme step: the largest change of any viseme in one frame; jumps: changes of the dominant
  viseme that move more than 0.5 in one frame, of all its changes; PP reached: share of P/B/M
  whose ``viseme_PP`` reaches 0.5;
- blinks / 10 s, and the share of frames with the eyelids more than half shut;
- repeat diff: the largest difference between a sentence's curves and its second request's.

    .venv/bin/python bench/avatar_ready.py --tree /work/main --tree .
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

SENTENCES = [
    "Place blue at B nine now.", "Bin red by P two please.", "Don't be afraid of the boat.",
    "My mom made a map of Bombay.", "Bob bought a big brown bag.", "The palm of my hand.",
    "Lay white with M five again.", "Set green at A one soon.", "Far above the dark barn.",
    "Welcome back, traveller. The king has been waiting for you.",
]
BILABIAL, OPEN = ("P", "B", "M"), ("AA", "AE", "AW", "AY", "AO")


def _phone_frames(segments, times, names):
    """Per segment whose phoneme is in ``names``, the (first, last+1) frame indices."""
    out = []
    for s in segments:
        if s["phoneme"] in names:
            a, z = np.searchsorted(times, [s["start"], s["end"]])
            out.append((int(a), int(max(z, a + 1))))
    return out


def figures_of(docs: list[dict]) -> dict:
    """The figures above from (channels, frames, segments, fps) of every sentence."""
    sealed, vowel, pp, jaws, blinks, shut, secs = [], [], [], [], 0, [], 0.0
    steps, jumps, changes, shapes = [], 0, 0, {"funnel": 0.0, "pucker": 0.0, "stretch": 0.0}
    for d in docs:
        ch, F = d["channels"], np.asarray(d["frames"])
        c = {n: F[:, ch.index(n)] for n in ch}
        t = np.arange(len(F)) / d["fps"]
        jaw, close = c["jawOpen"], c["mouthClose"]
        jaws.append(jaw)
        for a, z in _phone_frames(d["segments"], t, BILABIAL):
            sealed.append(bool(np.any(close[a:z] >= jaw[a:z] - 0.02)))
            pp.append(bool(c["viseme_PP"][a:z].max() >= 0.5))
        vowel += [float(jaw[a:z].max()) for a, z in _phone_frames(d["segments"], t, OPEN)]
        V = F[:, [j for j, n in enumerate(ch) if n.startswith("viseme_")]]
        dV = np.abs(np.diff(V, axis=0))
        steps.append(float(dV.max()))
        dom = V.argmax(axis=1)
        at = np.flatnonzero(np.diff(dom) != 0)
        changes += at.size
        jumps += int(np.count_nonzero(dV[at].max(axis=1) > 0.5))
        shapes["funnel"] = max(shapes["funnel"], float(c["mouthFunnel"].max()))
        shapes["pucker"] = max(shapes["pucker"], float(c["mouthPucker"].max()))
        shapes["stretch"] = max(shapes["stretch"], float((0.5 * (c["mouthStretchLeft"]
                                                                 + c["mouthStretchRight"])).max()))
        lid = 0.5 * (c["eyeBlinkLeft"] + c["eyeBlinkRight"])
        blinks += int(np.count_nonzero(np.diff(np.r_[0, (lid > 0.5).astype(int)]) == 1))
        shut.append(lid > 0.5)
        secs += len(F) / d["fps"]
    return {"sealed": float(np.mean(sealed)), "n_pbm": len(sealed),
            "vowel_jaw": float(np.median(vowel)), "jaw_p95": float(np.percentile(np.concatenate(jaws), 95)),
            **{f"{k}_max": v for k, v in shapes.items()},
            "viseme_step": max(steps), "jumps": f"{jumps}/{changes}", "pp_reached": float(np.mean(pp)),
            "blinks_per_10s": 10.0 * blinks / secs, "eyes_shut": float(np.mean(np.concatenate(shut)))}


def inner() -> None:
    """Run in a checkout (its own code): print the figures as JSON."""
    from animeme_formats.pipeline import Options, check, run
    from animeme_formats.text import text_to_segments
    from model_store.registry import Registry

    ref, model = Registry().load("grid-s1-arkit")
    opts = check(model, Options(channels="both"))
    passes = []
    for _ in range(2):
        docs = []
        for s in SENTENCES:
            r = run(model, ref, text_to_segments(s, model).segments, opts)
            syn = r.synthesis
            docs.append({"channels": list(syn.channels), "frames": np.asarray(syn.values).tolist(),
                         "segments": syn.segments, "fps": syn.fps})
        passes.append(docs)
    out = figures_of(passes[0])
    out["repeat_diff"] = max(
        float(np.abs(np.asarray(a["frames"]) - np.asarray(b["frames"])).max())
        if len(a["frames"]) == len(b["frames"]) else float("inf")
        for a, b in zip(*passes))
    print(json.dumps(out))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tree", action="append", default=[], help="a checkout with its .venv")
    ap.add_argument("--inner", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.inner:
        return inner()
    rows = {}
    for tree in a.tree or ["."]:
        root = Path(tree).resolve()
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
        res = subprocess.run([str(root / ".venv/bin/python"), str(Path(__file__).resolve()), "--inner"],
                             cwd=root, env=env, check=True, capture_output=True, text=True)
        rows[str(root)] = json.loads(res.stdout.strip().splitlines()[-1])
    keys = list(next(iter(rows.values())))
    print(f"{'figure':16s}" + "".join(f"{Path(t).name:>16s}" for t in rows))
    for k in keys:
        cells = [r[k] for r in rows.values()]
        print(f"{k:16s}" + "".join(f"{c:>16.3f}" if isinstance(c, float) else f"{c!s:>16s}"
                                   for c in cells))


if __name__ == "__main__":
    sys.exit(main())
