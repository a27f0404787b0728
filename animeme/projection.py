"""The basis projection test: is a points corpus the model's speaker?

A model's basis spans the shapes its speaker's face takes. Project each captured frame of a
corpus (in the model's face frame) onto it and measure what is left: the largest lip-point
error per frame, averaged over the frames of an utterance and over the utterances (mm, the
``lve_mm`` of ``evaluate``'s ``basis`` reference, its floor). The model's own speaker, held
out, sits at the model's *held-out floor* (GRID s1: 0.33 mm); another face does not fit the
basis (ten other GRID speakers: 1.70 mm), even when its stable points fit the face frame
(their frame residual was 0.86 mm, under the 1.5 mm limit): the frame residual does not tell
people apart, the projection error does.

``check_projection`` refuses (``OtherFace``, 422) a corpus whose projection error is more than
``FACTOR`` times the model's held-out floor, naming both figures; ``allow=True`` scores it and
returns the warning instead. The floor is ``meta["evaluation"]["basis"]["lve_mm"]`` (written by
``animeme build --heldout``) or ``meta["evaluation"]["projection_floor_mm"]``; a model without
one cannot be judged and the result says so.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from animeme.basis import fit_weights
from animeme.corpus import Corpus
from animeme.errors import InvalidInput, OtherFace
from animeme.model import Model

# Measured (docs/capture.md): GRID s1's own held-out clips captured a second time 0.29-0.38 mm
# per clip and 0.75 mm for clips with a 27-degree head turn, against a floor of 0.33 mm; other
# faces 1.70 mm (ten GRID speakers) and 4.10 mm (CREMA-D actor 1001, 3.0-6.9 per clip).
FACTOR = 3.0


@dataclass(frozen=True)
class Projection:
    """A corpus's basis projection error against a model's held-out floor (mm)."""

    error_mm: float
    per_utterance_mm: tuple[float, ...]
    floor_mm: float | None
    factor: float = FACTOR

    @property
    def limit_mm(self) -> float | None:
        return None if self.floor_mm is None else self.factor * self.floor_mm

    @property
    def other_face(self) -> bool:
        return self.limit_mm is not None and self.error_mm > self.limit_mm

    def summary(self) -> dict:
        r = lambda v: None if v is None else round(float(v), 4)  # noqa: E731
        return {"projection_error_mm": r(self.error_mm), "floor_mm": r(self.floor_mm),
                "limit_mm": r(self.limit_mm), "factor": self.factor, "other_face": self.other_face,
                "worst_utterance_mm": r(max(self.per_utterance_mm, default=None))}

    def message(self) -> str:
        if self.floor_mm is None:
            return (f"basis projection error {self.error_mm:.2f} mm; the model stores no held-out "
                    "floor (build it with --heldout), so it cannot tell whether this is its speaker")
        verdict = "another face than the model's speaker" if self.other_face else "the model's speaker"
        return (f"basis projection error {self.error_mm:.2f} mm against the model's held-out floor "
                f"{self.floor_mm:.2f} mm (limit {self.factor:g}x = {self.limit_mm:.2f} mm): {verdict}")


def model_floor(meta: Mapping) -> float | None:
    """The model's held-out projection floor (mm) from its meta, or None."""
    ev = meta.get("evaluation") or {}
    floor = ev.get("projection_floor_mm", (ev.get("basis") or {}).get("lve_mm"))
    return None if floor is None else float(floor)


def lip_residual(X: np.ndarray, Y: np.ndarray, lips) -> float:
    """Mean over frames of the largest lip-point distance between (T, C) ``X`` and ``Y`` (mm)."""
    d = np.linalg.norm((X - Y).reshape(len(X), -1, 3), axis=2)
    return float(d[:, list(lips)].max(axis=1).mean())


def projection(model: Model, corpus: Corpus, factor: float = FACTOR) -> Projection:
    """The basis projection error of ``corpus`` (points, already in ``model``'s face frame)."""
    from animeme.evaluate import model_basis

    if model.kind != "points" or corpus.kind != "points":
        raise InvalidInput("the projection test is for points models and corpora")
    basis = model_basis(model)
    lips = corpus.meta.get("lip_points") or model.meta.get("lip_points") or range(len(model.channels) // 3)
    per = tuple(lip_residual(u.X, model.decode(fit_weights(u.X, basis)[0]), lips)
                for u in corpus.utterances)
    return Projection(float(np.mean(per)) if per else 0.0, per, model_floor(model.meta), factor)


def check_projection(model: Model, corpus: Corpus, allow: bool = False,
                     factor: float = FACTOR) -> Projection:
    """``projection``; raises OtherFace when the corpus is another face, unless ``allow``."""
    p = projection(model, corpus, factor)
    if p.other_face and not allow:
        raise OtherFace(f"corpus refused: {p.message()}; its figures would not measure the model "
                        "(pass --allow-other-face to score it anyway)", p.error_mm, p.floor_mm,
                        p.limit_mm)
    return p
