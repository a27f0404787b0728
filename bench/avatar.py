"""What an avatar sees of a sentence: rest, upper face, eyelids, blinks, jaw (issue 12).

Runs ``animeme synthesize --model MODEL --text SENTENCE`` with each given ``animeme``
executable (e.g. today's main and this checkout, in one run) and prints, per run:

- rest max: the largest value of any channel but the eyelids in the first 80 ms (silence);
- upper-face std: the largest per-channel std over the eye-look, squint, wide and brow
  channels (the eyelids are the blink layer's);
- half-closed: share of frames whose eyelid (mean of eyeBlinkLeft/Right) is in (0.15, 0.6);
- blinks: runs of frames with the eyelid >= 0.8 (full blinks);
- jawOpen range.

    .venv/bin/python bench/avatar.py --animeme /work/main/.venv/bin/animeme --animeme .venv/bin/animeme
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np

SENTENCE = "Welcome back, traveller. The king has been waiting for you..."
LIDS = ("eyeBlinkLeft", "eyeBlinkRight")


def figures(doc: dict) -> dict:
    """The figures above from a curves document."""
    ch, F = doc["channels"], np.asarray(doc["frames"], dtype=np.float64)
    t = np.arange(len(F)) / doc["fps"]
    lid_cols = [ch.index(c) for c in LIDS]
    others = [j for j, c in enumerate(ch) if c not in LIDS]
    upper = [j for j, c in enumerate(ch) if c.lower().startswith(("eye", "brow")) and c not in LIDS]
    lid = F[:, lid_cols].mean(axis=1)
    full = np.r_[False, lid >= 0.8, False].astype(np.int8)
    rest = F[t < 0.08][:, others]
    j_rest = others[int(rest.max(axis=0).argmax())]
    j_up = upper[int(F[:, upper].std(axis=0).argmax())]
    jaw = F[:, ch.index("jawOpen")]
    return {"frames": len(F), "rest_max": float(rest.max()), "rest_max_channel": ch[j_rest],
            "upper_std": float(F[:, upper].std(axis=0).max()), "upper_std_channel": ch[j_up],
            "half_closed": float(np.mean((lid > 0.15) & (lid < 0.6))),
            "blinks": int(np.count_nonzero(np.diff(full) == 1)),
            "jaw_min": float(jaw.min()), "jaw_max": float(jaw.max())}


def run(animeme: str, model: str, sentence: str, extra: list[str]) -> dict:
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "out.json"
        env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
        exe = Path(animeme).resolve()
        cwd = exe.parents[2]                       # the checkout the venv belongs to
        subprocess.run([str(exe), "synthesize", "--model", model, "--text", sentence,
                        "-o", str(out), *extra], check=True, cwd=cwd, env=env,
                       stderr=subprocess.DEVNULL)
        return figures(json.loads(out.read_text()))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--animeme", action="append", required=True, help="an animeme executable (repeat)")
    p.add_argument("--model", default="grid-s1-arkit")
    p.add_argument("--text", default=SENTENCE)
    p.add_argument("--extra", default="", help="more synthesize flags for every run except the first")
    args = p.parse_args()
    print(f"sentence: {args.text!r}, model {args.model}")
    print(f"{'run':<40} {'rest max':>16} {'upper-face std':>24} {'half-closed':>11} {'blinks':>6} {'jawOpen':>13}")
    for k, exe in enumerate(args.animeme):
        f = run(exe, args.model, args.text, args.extra.split() if k else [])
        print(f"{exe:<40} {f['rest_max']:6.3f} {f['rest_max_channel']:>9} "
              f"{f['upper_std']:7.3f} {f['upper_std_channel']:>16} {100 * f['half_closed']:10.1f}% "
              f"{f['blinks']:6d} {f['jaw_min']:.3f}-{f['jaw_max']:.3f}")


if __name__ == "__main__":
    main()
