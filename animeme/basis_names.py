"""Words for a points model's basis vectors: which part of the face each moves most, and how.

A landmark model's curves are basis weights (``basis0 ... basis22``); a person reading a plot
of them wants "jaw up/down" or "lip corners in/out". Each landmark of the neutral face is put
in a region by where it sits relative to the mouth (the lip points and the closure pair of the
capture): the lip corners, the upper and lower lip, the jaw below them, the cheeks beside
them, the upper face above; a basis vector is named by the region whose points it moves
furthest on average and by the axis of that movement (the corners' sideways movement taken
relative to their own side, so spreading both corners reads as one direction).
"""

from __future__ import annotations

import numpy as np

AXES = ("in/out", "up/down", "forward/back")    # x (sideways), y, z (towards the camera)


def landmark_regions(neutral: np.ndarray, lip_points: list[int],
                     closure_pair: list[int]) -> dict[str, np.ndarray]:
    """Region name -> landmark indices, from the neutral face ``neutral`` (K, 3)."""
    lips = np.zeros(len(neutral), dtype=bool)
    lips[list(lip_points)] = True
    c = neutral[list(closure_pair)].mean(axis=0)
    dx, dy = neutral[:, 0] - c[0], neutral[:, 1] - c[1]
    w = float(np.abs(dx[lips]).max()) or 1.0        # half the mouth's width
    corner = lips & (np.abs(dx) > 0.6 * w)
    regions = {
        "lip corners": corner,
        "upper lip": lips & ~corner & (dy >= 0),
        "lower lip": lips & ~corner & (dy < 0),
        "jaw": ~lips & (dy < -0.4 * w) & (np.abs(dx) < 1.6 * w),
        "cheeks": ~lips & (np.abs(dx) >= 1.6 * w) & (dy < 1.5 * w),
        "upper face": ~lips & (dy >= 1.5 * w),
    }
    return {k: np.flatnonzero(v) for k, v in regions.items() if v.any()}


def basis_labels(neutral: np.ndarray, B: np.ndarray, lip_points: list[int],
                 closure_pair: list[int]) -> list[str]:
    """One label per basis row of ``B`` (N, 3K) for the neutral face ``neutral`` (3K,).

    Returns e.g. ``["jaw up/down", "lip corners in/out", "lips forward/back 2", ...]``:
    region and axis, numbered from the second basis vector that gets the same words."""
    P = np.asarray(neutral, dtype=np.float64).reshape(-1, 3)
    regions = landmark_regions(P, lip_points, closure_pair)
    cx = P[list(closure_pair), 0].mean()
    side = np.where(P[:, 0] >= cx, 1.0, -1.0)      # +1 on the face's left (+x)
    labels, seen = [], {}
    for b in np.asarray(B, dtype=np.float64):
        D = b.reshape(-1, 3)
        name = max(regions, key=lambda r: np.linalg.norm(D[regions[r]], axis=1).mean())
        idx = regions[name]
        mean = np.abs(np.stack([(D[idx, 0] * side[idx]).mean(), D[idx, 1].mean(),
                                D[idx, 2].mean()]))
        if mean.max() < 0.25 * np.linalg.norm(D[idx], axis=1).mean():   # no common direction
            axis = "shape"
        else:
            axis = AXES[int(np.argmax(mean))]
        if name in ("upper lip", "lower lip") and axis == "forward/back":
            name = "lips"
        if (name == "lower lip" and axis == "up/down" and "jaw" in regions
                and D[regions["jaw"], 1].mean() * D[idx, 1].mean() > 0.25 * D[idx, 1].mean() ** 2):
            name, axis = "jaw", "open/close"            # the chin goes with the lower lip
        label = f"{name} {axis}"
        seen[label] = seen.get(label, 0) + 1
        labels.append(label if seen[label] == 1 else f"{label} {seen[label]}")
    return labels
