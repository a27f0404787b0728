"""Several speakers in one ``ingest-video`` folder: told apart by the shape of their rest face.

Each clip's rest face (the mean of its leading silence, ``assembly.rest_frames``, scaled to the
90 mm eye-corner reference) is compared with the running mean rest face of every group found
so far, by the RMS distance of the 468 face points (irises left out) after a similarity fit.
A clip joins the nearest group within ``SAME_SPEAKER_MM``, or starts a group of its own. The
largest group is the folder's speaker; the clips of the others are skipped with the reason,
because one corpus is one face (a template, a basis, a model).

Measured on real clips (GRID s1 and CREMA-D actor 1001, 20 clips): the same speaker's rest
faces lie 0.4-1.7 mm apart (GRID s1), 0.7-3.1 mm for CREMA-D's actor, whose six clips are
acted in six emotions; the two speakers lie 3.2-6.7 mm apart.
"""

from __future__ import annotations

import numpy as np

from animeme.frame import similarity_fit
from model_store.capture import headalign
from model_store.capture.tracking import ClipResult

SAME_SPEAKER_MM = 3.0   # Options.same_speaker_mm
FACE_POINTS = np.arange(468)   # MediaPipe's face mesh; 468-477 are the irises


def rest_shape(res: ClipResult) -> np.ndarray:
    """(478, 3) the clip's rest face in mm (eye corners 90 mm apart), centred."""
    from model_store.capture.assembly import rest_frames

    return headalign.metric_template(rest_frames(res).mean(0))[0]


def shape_distance(a: np.ndarray, b: np.ndarray) -> float:
    """RMS distance (mm) of the face points of ``a`` fitted onto ``b`` (similarity)."""
    s, R, t = similarity_fit(a[FACE_POINTS], b[FACE_POINTS])
    return float(np.sqrt(((s * a[FACE_POINTS] @ R.T + t - b[FACE_POINTS]) ** 2).sum(-1).mean()))


def group_speakers(shapes: list[np.ndarray], limit_mm: float = SAME_SPEAKER_MM) -> tuple[list[int], list[float]]:
    """Group label of each shape (0 = the largest group) and its distance to its group's
    mean rest face (the distance to the largest group's, for the clips of the others)."""
    means: list[np.ndarray] = []
    members: list[list[int]] = []
    for i, x in enumerate(shapes):
        d = [shape_distance(x, m) for m in means]
        g = int(np.argmin(d)) if d and min(d) <= limit_mm else len(means)
        if g == len(means):
            means.append(x.copy())
            members.append([])
        members[g].append(i)
        means[g] += (_fitted(x, means[g]) - means[g]) / len(members[g])
    order = sorted(range(len(members)), key=lambda g: -len(members[g]))
    label = np.empty(len(shapes), int)
    for rank, g in enumerate(order):
        label[members[g]] = rank
    main = means[order[0]] if means else None
    dist = [shape_distance(x, main) for x in shapes]
    return label.tolist(), dist


def _fitted(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    s, R, t = similarity_fit(a[FACE_POINTS], b[FACE_POINTS])
    return s * a @ R.T + t


def keep_main_speaker(good: list[ClipResult], limit_mm: float = SAME_SPEAKER_MM) -> list[dict]:
    """Mark the clips of every speaker but the folder's main one (the largest group) as
    skipped, with the reason; return the groups found ``[{"clips", "ids", "kept"}]``."""
    label, dist = group_speakers([rest_shape(r) for r in good], limit_mm)
    n_main = label.count(0)
    for r, g, d in zip(good, label, dist):
        if g:
            r.ok, r.reason = False, (
                f"another speaker: its rest face is {d:.1f} mm (RMS over the 468 face points after "
                f"a similarity fit) from that of the folder's main speaker ({n_main} clips; one "
                f"speaker's clips lie within {limit_mm:g} mm); ingest each speaker from a folder "
                "of its own")
    groups = sorted(set(label))
    return [{"clips": label.count(g), "ids": [r.id for r, x in zip(good, label) if x == g][:10],
             "kept": g == 0} for g in groups]
