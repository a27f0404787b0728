"""The built model: an immutable in-memory object (``model_store.format`` reads and writes it).

``Model`` holds the basis (``x0``, ``B``, bounds), the rest face, the per-dimension weight
variance, the context tables of every unit inventory (``phones`` and ``visemes:SCHEME``), the
synthesis parameters (a frozen ``Params``), the training utterance ids, free metadata; for a
points model, its face frame (``animeme.frame.Frame``: the neutral template and the stable
points of its training corpus's head alignment; None for weights and for older files); and,
for a weights model, what driving an avatar needs (``AvatarLayer``: speech channels, blinks).
Its arrays are read-only once ``freeze``d (``assemble`` and ``load_model`` both freeze).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from animeme.animemes import Inventory
from animeme.frame import Frame
from animeme.avatar import AvatarLayer
from animeme.errors import InvalidInput
from animeme.params import TABLE_FIELDS, Params, SynthesisParams


@dataclass(frozen=True)
class Model:
    """A built model. Construct through ``animeme.build`` or ``load_model``; never mutated."""

    name: str
    kind: str                         # "points" | "weights"
    channels: tuple[str, ...]
    x0: np.ndarray                    # (C,)
    B: np.ndarray                     # (N, C)
    lower: np.ndarray                 # (N,)
    upper: np.ndarray                 # (N,)
    explained: np.ndarray             # (N,)
    neutral: np.ndarray               # (C,)
    weight_var: np.ndarray            # (N,)
    inventories: Mapping[str, Inventory]
    params: Params
    train_ids: tuple[str, ...]
    meta: Mapping = field(default_factory=dict)
    created: str = ""
    frame: Frame | None = None
    avatar: AvatarLayer | None = None   # weights models: speech channels, blinks (animeme.avatar)

    @property
    def n_basis(self) -> int:
        return int(self.B.shape[0])

    @property
    def lam(self) -> Mapping[str, float]:
        return self.params.lam

    @property
    def phones(self) -> tuple[str, ...]:
        return self.inventories["phones"].units

    @cached_property
    def durations(self) -> dict[str, tuple[float, float, int]]:
        """Per-phone duration statistics: phone -> (mean_s, std_s, count)."""
        inv = self.inventories["phones"]
        return {k: (float(m), float(s), int(c))
                for k, m, s, c in zip(inv.dur_keys, inv.dur_mean, inv.dur_std, inv.dur_count)}

    @cached_property
    def neutral_weights(self) -> np.ndarray:
        """(N,) the neutral face in basis weights: the least-squares weights of ``neutral``."""
        return np.linalg.lstsq(self.B.T, np.asarray(self.neutral, dtype=np.float64) - self.x0, rcond=None)[0]

    @cached_property
    def _B32(self) -> tuple[np.ndarray, np.ndarray]:
        return self.x0.astype(np.float32), self.B.astype(np.float32)

    def decode(self, W: np.ndarray) -> np.ndarray:
        """(T, N) basis weights -> (T, C) channel values (weights clipped to [0, 1]).

        In float32 (half the memory traffic of float64; outputs carry 5 decimals at most).
        """
        x0, B = self._B32
        X = x0 + np.asarray(W, dtype=np.float32) @ B
        if self.kind == "weights":
            np.clip(X, 0.0, 1.0, out=X)
        return X

    def with_params(self, params: Params | SynthesisParams) -> "Model":
        """The same tables with other synthesis parameters (tuning, overrides, reports).

        ``params``: a ``SynthesisParams``, or a ``Params`` whose table parameters are this
        model's (the tables were fitted with those: another value needs ``animeme.assemble``).
        """
        if isinstance(params, SynthesisParams):
            params = Params(self.params.tables, params)
        elif params.tables != self.params.tables:
            changed = [f for f in TABLE_FIELDS if getattr(params, f) != getattr(self.params, f)]
            raise InvalidInput(f"`params`: {', '.join(changed)} shape the tables of model {self.name!r}; "
                               f"assemble the model again to change them")
        return replace(self, params=params)

    def info(self) -> dict:
        """A summary: kind, channels, basis size, lambda, coverage, training size."""
        inv = self.inventories["phones"]
        return {
            "name": self.name, "kind": self.kind, "channels": len(self.channels),
            "basis": self.n_basis, "lam": dict(self.lam), "var_floor": self.params.var_floor,
            "av_lead_s": self.params.av_lead_s,
            "triphones": int(inv.triphone.count.size),
            "triphones_ge2": int((inv.triphone.count >= 2).sum()),
            "biphones": int(inv.biphone.count.size),
            "biphones_ge2": int((inv.biphone.count >= 2).sum()),
            "phones": len(inv.phone.keys), "train_utterances": len(self.train_ids),
            "inventories": sorted(self.inventories), "synthetic": bool(self.meta.get("synthetic")),
            "created": self.created,
            **({"avatar": self._avatar_info()} if self.avatar is not None else {}),
        }

    def _avatar_info(self) -> dict:
        av = self.avatar
        return {"speech_channels": [c for c, s in zip(self.channels, av.speech) if s],
                "threshold": av.threshold,
                "channels": {c: {"rest": float(r), "explained": float(e), "role": why}
                             for c, r, e, why in zip(self.channels, self.neutral, av.explained,
                                                     av.reasons(self.channels))},
                "blinks": av.blinks.to_dict() if av.blinks is not None else None}


def freeze(model: Model) -> Model:
    """Make a model's arrays read-only (used by assemble and load)."""
    for f in ("x0", "B", "lower", "upper", "explained", "neutral", "weight_var"):
        getattr(model, f).setflags(write=False)
    if model.frame is not None:
        model.frame.template.setflags(write=False)
    if model.avatar is not None:
        model.avatar.speech.setflags(write=False)
        model.avatar.explained.setflags(write=False)
    return model
