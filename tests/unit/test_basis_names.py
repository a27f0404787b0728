"""Words for a points model's basis vectors (issue 24): planted movements get their names."""

from __future__ import annotations

import numpy as np

from animeme.basis_names import basis_labels, landmark_regions

# a toy face (mm): mouth centre at the origin, 4 lip points, chin, cheeks, a brow
P = np.array([[0, 3, 0], [0, -3, 0],            # 0, 1: upper/lower inner lip (the closure pair)
              [-20, 0, 0], [20, 0, 0],          # 2, 3: the lip corners
              [0, -30, 0], [-10, -28, 0],       # 4, 5: chin (jaw)
              [-45, 10, 0], [45, 10, 0],        # 6, 7: cheeks
              [0, 60, 0]], dtype=float)         # 8: brow (upper face)
LIPS, PAIR = [0, 1, 2, 3], [0, 1]


def _basis(moves: dict[int, tuple[float, float, float]]) -> np.ndarray:
    D = np.zeros_like(P)
    for k, d in moves.items():
        D[k] = d
    return D.reshape(-1)


def test_regions_follow_the_mouth() -> None:
    r = landmark_regions(P, LIPS, PAIR)
    assert list(r["lip corners"]) == [2, 3] and list(r["upper lip"]) == [0]
    assert list(r["lower lip"]) == [1] and list(r["jaw"]) == [4, 5]
    assert list(r["cheeks"]) == [6, 7] and list(r["upper face"]) == [8]


def test_planted_movements_are_named() -> None:
    B = np.stack([
        _basis({1: (0, -6, 0), 4: (0, -5, 0), 5: (0, -5, 0)}),   # jaw drops with the lower lip
        _basis({2: (-3, 0, 0), 3: (3, 0, 0)}),                   # corners spread, both sides
        _basis({0: (0, 0, 4), 1: (0, 0, 4)}),                    # lips forward
        _basis({2: (0, 2, 0), 3: (0, 2, 0)}),                    # corners up
        _basis({2: (3, 0, 0), 3: (-3, 0, 0)}),                   # corners in: same words again
        _basis({8: (0, 4, 0)}),                                  # brow raise
    ])
    assert basis_labels(P.reshape(-1), B, LIPS, PAIR) == [
        "jaw open/close", "lip corners in/out", "lips forward/back", "lip corners up/down",
        "lip corners in/out 2", "upper face up/down"]
