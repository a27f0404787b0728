"""Loaded models, per process: the cache the registry loads through, and model metadata.

``ModelCache.get(path)`` loads a model file once per (path, size, mtime);
``describe_model`` / ``describe_model_file`` give the metadata listings show.
"""

from __future__ import annotations

import json
import threading
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

# Models kept loaded per process (the built-in ones are 2; each holds its arrays in memory).
MAX_MODELS = 8

if TYPE_CHECKING:  # the model (numpy) loads with the first model, not at import
    from animeme.model import Model


class ModelCache:
    """Loaded models by file (path, size, mtime), per process; counts hits and misses.

    Bounded: a file that changed (a rewritten version) replaces its old entry, and at most
    ``max_models`` are kept, the least recently used dropped first (a process that served
    many uploaded versions kept every one, and every rewrite of one, for its lifetime).
    A request that holds a model keeps it alive until it ends, whatever the cache drops.

    ``on_lookup(hit)`` is called on every lookup (the service counts them as metrics)."""

    def __init__(self, on_lookup: Callable[[bool], None] | None = None,
                 max_models: int = MAX_MODELS) -> None:
        self._models: OrderedDict[tuple[str, int, float], Model] = OrderedDict()
        self._lock = threading.Lock()
        self.max_models = max_models
        self.hits = 0
        self.misses = 0
        self.on_lookup = on_lookup

    def get(self, path: Path) -> Model:
        from model_store.format import load_model  # lazy: listing names needs no HDF5

        st = path.stat()
        key = (str(path), st.st_size, st.st_mtime)
        with self._lock:
            model = self._models.get(key)
            if model is not None:
                self._models.move_to_end(key)
        hit = model is not None
        if not hit:
            with self._lock:
                model = self._models.get(key)
                if model is None:
                    model = load_model(path)
                    for old in [k for k in self._models if k[0] == key[0]]:
                        del self._models[old]   # the same file before it changed
                    self._models[key] = model
                    while len(self._models) > self.max_models:
                        self._models.popitem(last=False)
        self.hits += hit
        self.misses += not hit
        if self.on_lookup is not None:
            self.on_lookup(hit)
        return model

    def __len__(self) -> int:
        return len(self._models)


def describe_model_file(path: Path) -> dict[str, Any]:
    """Metadata of a model file for listings: kind, channels, basis size, coverage, figures."""
    from model_store.format import load_model  # lazy: listing names needs no HDF5

    model = load_model(path)
    return describe_model(model)


def describe_model(model: Model) -> dict[str, Any]:
    """Listing metadata of a loaded ``Model``: kind, channels, basis size, lambda,
    coverage (context-table sizes), training size and evaluation figures (if stored)."""
    info = dict(model.info())
    meta = dict(getattr(model, "meta", {}) or {})
    coverage = {k: info.pop(k) for k in ("triphones", "triphones_ge2", "biphones",
                                         "biphones_ge2", "phones") if k in info}
    coverage["phone_set"] = list(getattr(model, "phones", ()))
    info.pop("channels", None)
    return _jsonable(info | {
        "model_name": info.pop("name", None),
        "channels": list(model.channels),
        "n_basis": int(model.n_basis),
        "coverage": coverage,
        "evaluation": meta.get("evaluation") or meta.get("heldout") or {},
    })


def _jsonable(x: Any) -> Any:
    try:
        return json.loads(json.dumps(x, default=float))
    except (TypeError, ValueError):
        return {}
