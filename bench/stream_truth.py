"""WS /v1/stream's sending rules against the captured face, not only against the offline result.

    OPENBLAS_NUM_THREADS=1 .venv/bin/python bench/stream_truth.py
    .venv/bin/python bench/stream_truth.py --corpus var/corpora/crema-d-1001 --rules 1/0

Streams each utterance of captured corpora (``--corpus``: CREMA-D's six clips and GRID s1's
held-out part by default, as ingested under var/corpora) phone by phone under each rule
(``CONTEXT/FINAL`` as ``bench/stream.py errors`` reads them) and scores the streamed jawOpen and
mouth channels against the captured face, as ``animeme report-free-english`` scores the offline
synthesis (speech-frame Pearson r, ``animeme.speech_r``, mean over utterances): what a rule that
waits less costs where users are. Prints a table; never asserted.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from stream import HELDOUT, REPO, rule  # noqa: E402  (bench/ is this script's folder)


def truth(args) -> None:
    import numpy as np

    from animeme import speech_r as R
    from animeme.stream import Stream
    from animeme.synthesis import synthesize
    from model_store.corpus import load_corpus
    from model_store.format import load_model
    from model_store.registry import resolve_model

    model = load_model(resolve_model(args.model))
    mc = list(model.channels)
    print(f"model {args.model}; look-ahead {args.lookahead_ms:g} ms, phone by phone; speech-frame "
          "Pearson r against the captured face, mean over utterances")
    print("| corpus | utts | rule | jaw r | mouth r |\n|---|---|---|---|---|")
    for path in args.corpus:
        corpus = load_corpus(path, kind="weights")
        ch = list(corpus.channels)
        shared = [c for c in R.MOUTH if c in ch and c in mc]
        utts = [u for u in corpus.utterances if R.speech_mask(u).sum() >= R.MIN_FRAMES]
        for r in ["offline", *args.rules]:
            jaw, mouth = [], []
            for u in utts:
                if r == "offline":
                    y = synthesize(model, u.phones, fps=u.fps, n_frames=u.n_frames).values
                else:
                    st = Stream(model, fps=u.fps, lookahead_s=args.lookahead_ms / 1000, **rule(r))
                    out = [st.push([p]) for p in u.phones] + [st.finish()]
                    y = model.decode(np.concatenate([f.weights for f in out if f is not None]))
                    y = np.vstack([y, np.repeat(y[-1:], max(u.n_frames - len(y), 0), axis=0)])[:u.n_frames]
                sm = R.speech_mask(u)
                cap, y = u.X[sm], y[sm]
                jaw.append(R.pearson(cap[:, ch.index(R.JAW)], y[:, mc.index(R.JAW)]))
                moving = [c for c in shared if cap[:, ch.index(c)].std() > 1e-6]
                mouth.append(np.mean([R.pearson(cap[:, ch.index(c)], y[:, mc.index(c)]) for c in moving]))
            print(f"| {Path(path).name} | {len(utts)} | {r} | {np.mean(jaw):.3f} | {np.mean(mouth):.3f} |",
                  flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default="grid-s1-arkit")
    ap.add_argument("--corpus", nargs="+", default=[str(REPO / "var" / "corpora" / "crema-d-1001"),
                                                    str(HELDOUT)])
    ap.add_argument("--lookahead-ms", type=float, default=150)
    ap.add_argument("--rules", nargs="+", default=["all/1", "all/0.5", "1/0.5", "1/0", "0/0"])
    truth(ap.parse_args())


if __name__ == "__main__":
    main()
