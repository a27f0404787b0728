"""Acoustic cues on the audio path, tried on validation inside the training part (issue 13).

    python bench/acoustic.py --train CORPUS_train [--video DIR] [--model grid-s1.h5]

The phone sequence cannot know how wide a take opens the jaw; its loudness can. Tried: scale
each frame's synthesised displacement from the neutral face by the take's loudness,
``y'_t = n + s_t (y_t - n)``, in two forms:

- ``frame``: ``s_t = clip(1 + b z_t, 0.5, 1.6)``, ``z_t`` the frame's level (dB, 40 ms window
  smoothed over 120 ms, at the frame's time) above the utterance's median speech level, / 10;
- ``take``: ``s = clip(1 + c z, 0.5, 1.6)``, ``z`` the take's speech level (``speech_level_db``)
  above the mean over takes, / 10;
- ``frame by class``: as ``frame``, one ``b`` each for silence, consonant and vowel frames;
- ``features``: ``s_t = 1 + f_t beta`` by weighted least squares (the per-frame best scale,
  weighted by the frame's squared lip displacement, lightly ridged), ``f_t`` per frame class:
  an intercept, the level, its change, the 200-1000 Hz centroid (F1), the low/high band
  ratio and the zero-crossing rate (``frame_features``);
- ``oracle take`` / ``oracle frame``: the best single scale per take / per frame from the
  captured face (bounds on what any such cue could give; not usable methods).

The model is assembled from the tuning's fit part (85 % of the training utterances, the
committed model's parameters); its validation part (15 %) is split in two halves: ``b`` and
``c`` (least squares on the lip points) are fitted on one half and scored on the other, and
the other way round. Inputs are each validation clip's aligned phones (the audio path with a
transcript gives the same phones). Figures: lip-point LVE (mm) and lip displacement error (%)
as ``animeme evaluate`` computes them, pooled over both held-out halves.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from _common import np  # noqa: F401  (sets the thread count and the import path)

REPO = Path(__file__).resolve().parents[1]
VIDEO = REPO.parent / "shared" / "corpora" / "grid-s1" / "video"
MODEL = REPO / "model_store" / "models" / "grid-s1.h5"
CLIP = (0.5, 1.6)


def frame_levels(x: np.ndarray, rate: int, fps: float, n: int) -> np.ndarray:
    """(n,) level (dB) of a 40 ms window at each frame time, smoothed over 3 frames."""
    half = int(0.02 * rate)
    centres = (np.arange(n) / fps * rate).astype(int)
    db = np.array([10 * np.log10(np.mean(x[max(c - half, 0):c + half].astype(np.float64) ** 2) + 1e-12)
                   for c in centres])
    return np.convolve(np.pad(db, 1, mode="edge"), np.ones(3) / 3, mode="valid")


def frame_features(x: np.ndarray, rate: int, fps: float, n: int) -> np.ndarray:
    """(n, 4) per-frame acoustic features of a 40 ms Hann window at each frame time: the
    level's change over two frames (dB / 10), the spectral centroid in 200-1000 Hz (kHz;
    F1, which rises as the jaw opens), the low (< 1 kHz) to high (> 3 kHz) band ratio
    (dB / 10; voicing against frication), and the zero-crossing rate."""
    half = int(0.02 * rate)
    win = np.hanning(2 * half)
    f = np.fft.rfftfreq(2 * half, 1 / rate)
    band, low, high = (f >= 200) & (f <= 1000), f < 1000, f > 3000
    xp = np.pad(x.astype(np.float64), half)
    out = np.zeros((n, 4))
    db = frame_levels(x, rate, fps, n)
    for k in range(n):
        c = int(k / fps * rate) + half
        seg = xp[c - half:c + half]
        if len(seg) < 2 * half:
            continue
        P = np.abs(np.fft.rfft(seg * win)) ** 2 + 1e-12
        out[k, 1] = (P[band] * f[band]).sum() / P[band].sum() / 1000
        out[k, 2] = np.log10(P[low].sum() / P[high].sum())
        out[k, 3] = np.mean(np.abs(np.diff(np.sign(seg)))) / 2
    out[:, 0] = np.gradient(db) / 10
    return out


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--train", required=True)
    p.add_argument("--video", default=str(VIDEO))
    p.add_argument("--model", default=str(MODEL))
    args = p.parse_args()

    from animeme.assemble import assemble, prepare
    from animeme.evaluate import utterance_figures
    from animeme.synthesis import synthesize
    from animeme.folds import _split
    from animeme_audio.decode import SAMPLE_RATE, decode_audio, speech_level_db
    from model_store.corpus import load_corpus
    from model_store.format import load_model
    from animeme.phones import VOWELS

    t0 = time.perf_counter()
    base = load_model(args.model)
    corpus = load_corpus(args.train, kind="points")
    prep = prepare(corpus)
    fit, val = _split(len(prep.W), 0.15, 0)
    model = assemble(prep, base.params, subset=fit, label_maps={})
    meta = {**dict(base.meta), **corpus.meta}
    lips = np.asarray(meta["lip_points"])
    n0 = model.neutral.reshape(-1, 3)[lips]
    items = []
    for i in val:
        u = corpus.utterances[i]
        x = decode_audio(Path(args.video) / f"{u.id}.mp4")
        Y = synthesize(model, u.phones, fps=u.fps, method="cstv", n_frames=u.n_frames).values
        db = frame_levels(x, SAMPLE_RATE, u.fps, u.n_frames)
        speech = db > db.max() - 30
        z = (db - np.median(db[speech])) / 10
        cls = np.zeros(u.n_frames, dtype=int)      # 0 silence, 1 consonant, 2 vowel
        t = np.arange(u.n_frames) / u.fps
        for ph, a, b in u.phones:
            cls[(t >= a) & (t < b)] = 0 if ph in ("SIL", "SP") else 2 if ph in VOWELS else 1
        F = frame_features(x, SAMPLE_RATE, u.fps, u.n_frames)
        F[:, 1:3] -= np.median(F[speech, 1:3], axis=0)
        onehot = np.eye(3)[cls]
        feats = np.concatenate([onehot, (onehot[:, :, None] * np.c_[z, F][:, None, :]).reshape(u.n_frames, -1)], axis=1)
        items.append({"u": u, "Y": Y, "z": z, "level": speech_level_db(x), "cls": cls, "F": feats,
                      "D": Y.reshape(u.n_frames, -1, 3)[:, lips] - n0,
                      "R": u.X.reshape(u.n_frames, -1, 3)[:, lips] - n0})
    mean_level = float(np.mean([it["level"] for it in items]))
    for it in items:
        it["zt"] = (it["level"] - mean_level) / 10
    halves = (items[0::2], items[1::2])

    def fit_b(train, key, cls=None):  # least squares of R - D = b z D over the lip points
        num = den = 0.0
        for it in train:
            zz = it[key] if key == "z" else np.full(len(it["D"]), it[key])
            if cls is not None:
                zz = zz * (it["cls"] == cls)
            dd = (it["D"] ** 2).sum(axis=(1, 2))
            num += float((zz * ((it["R"] - it["D"]) * it["D"]).sum(axis=(1, 2))).sum())
            den += float((zz ** 2 * dd).sum())
        return num / den if den else 0.0

    def scaled(it, s):
        n = model.neutral
        return n + np.clip(s, *CLIP)[:, None] * (it["Y"] - n)

    def fit_beta(train, ridge=1.0):  # WLS of the per-frame best scale - 1 on the features
        A = sum((it["F"] * it["w"][:, None]).T @ it["F"] for it in train)
        r = sum(it["F"].T @ (it["w"] * (it["g"] - 1)) for it in train)
        return np.linalg.solve(A + ridge * np.eye(len(r)) * np.trace(A) / len(r) * 1e-3, r)

    for it in items:
        it["w"] = (it["D"] ** 2).sum(axis=(1, 2))
        it["g"] = (it["R"] * it["D"]).sum(axis=(1, 2)) / np.maximum(it["w"], 1e-12)
    rows = {k: [] for k in ("cstv (phones)", "frame", "frame by class", "features", "take",
                            "oracle take", "oracle frame")}
    coefs = {"frame": [], "frame by class": [], "take": []}
    for k in (0, 1):
        train, test = halves[k], halves[1 - k]
        b, c = fit_b(train, "z"), fit_b(train, "zt")
        coefs["frame"].append(round(b, 4))
        coefs["take"].append(round(c, 4))
        bc = np.array([fit_b(train, "z", k) for k in range(3)])
        beta = fit_beta(train)
        coefs["frame by class"].append([round(float(v), 4) for v in bc])
        for it in test:
            T = len(it["D"])
            g = float((it["R"] * it["D"]).sum() / max((it["D"] ** 2).sum(), 1e-12))
            gt = (it["R"] * it["D"]).sum(axis=(1, 2)) / np.maximum((it["D"] ** 2).sum(axis=(1, 2)), 1e-12)
            for name, s in (("cstv (phones)", np.ones(T)), ("frame", 1 + b * it["z"]),
                            ("frame by class", 1 + bc[it["cls"]] * it["z"]),
                            ("features", 1 + it["F"] @ beta),
                            ("take", np.full(T, 1 + c * it["zt"])), ("oracle take", np.full(T, g)),
                            ("oracle frame", gt)):
                f, _ = utterance_figures(model, it["u"], scaled(it, s), meta)
                rows[name].append(f)
    out = {"val_utterances": len(items), "fit_utterances": len(fit), "coef": coefs,
           "seconds": round(time.perf_counter() - t0, 1), "rows": {}}
    for name, fs in rows.items():
        out["rows"][name] = {k: round(float(np.mean([f[k] for f in fs])), 4)
                             for k in ("lve_mm", "lip_disp_error", "gamma")}
        print(f"{name}: LVE {out['rows'][name]['lve_mm']:.3f} mm, lip disp "
              f"{out['rows'][name]['lip_disp_error']:.2f} %", file=sys.stderr)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
