"""A model file's contents as numpy arrays, and a cache of them that loads without HDF5.

``snapshot(h5file)`` reads every dataset and attribute of an open model file into a tree of
``Group`` / ``Dataset`` objects that answer what ``model_store.format`` asks of h5py (``g[name]``,
``name in g``, iteration, ``attrs``, ``ds[()]``, ``ds.asstr()``, ``ds.shape``), so the one reader
(``format._read``) validates either. ``save`` writes a tree as one file (a JSON header, then
the arrays' raw bytes) and ``load`` maps it back: a cold ``animeme synthesize`` then imports
neither h5py (~0.17 s) nor decompresses the tables.

The cache (per machine): ``cache_path(model_file)`` names a file in
``$ANIMEME_MODEL_CACHE_DIR`` (default ``~/.cache/animeme/models``) by the model file's absolute
path, size and modification time, so a changed or replaced model file is read afresh; at most
``KEEP`` entries are kept (the least recently used go first). A cache that cannot be written
is skipped, never an error.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path

import numpy as np

CACHE_ENV = "ANIMEME_MODEL_CACHE_DIR"
CACHE_VERSION = 1        # of this layout; part of every entry's name
KEEP = 8


class Dataset:
    def __init__(self, data: np.ndarray, attrs: dict) -> None:
        self._data, self.attrs = data, attrs
        self.shape = data.shape

    def __getitem__(self, key):
        return self._data[key]

    def asstr(self) -> "Dataset":
        return self                          # strings are stored as str arrays


class Group:
    def __init__(self, attrs: dict | None = None) -> None:
        self.children: dict[str, Group | Dataset] = {}
        self.attrs = attrs if attrs is not None else {}

    def __getitem__(self, path: str):
        node = self
        for part in path.strip("/").split("/"):
            node = node.children[part]
        return node

    def __contains__(self, path: str) -> bool:
        try:
            self[path]
        except (KeyError, AttributeError):
            return False
        return True

    def __iter__(self):
        return iter(self.children)

    def _make(self, path: str) -> "Group":
        node = self
        for part in [p for p in path.strip("/").split("/") if p]:
            node = node.children.setdefault(part, Group())
        return node


def _plain(v):
    """An attribute value as JSON can carry it."""
    if isinstance(v, np.ndarray):
        return {"array": v.tolist(), "dtype": str(v.dtype)}
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, bytes):
        return v.decode("utf-8")
    return v


def _back(v):
    return np.array(v["array"], dtype=v["dtype"]) if isinstance(v, dict) and "array" in v else v


def snapshot(f) -> Group:
    """Every dataset and attribute of the open h5py file ``f``, as a ``Group`` tree."""
    import h5py

    root = Group(dict(f.attrs.items()))

    def visit(name: str, obj) -> None:
        attrs = dict(obj.attrs.items())
        if isinstance(obj, h5py.Dataset):
            parent, _, leaf = name.rpartition("/")
            data = obj.asstr()[()] if h5py.check_string_dtype(obj.dtype) else obj[()]
            root._make(parent).children[leaf] = Dataset(np.asarray(data, dtype=str) if data.dtype == object else data, attrs)
        else:
            root._make(name).attrs = attrs

    f.visititems(visit)
    return root


def save(tree: Group, path: Path) -> None:
    """``tree`` as one file at ``path`` (atomically): an 8-byte header length, a JSON header
    (per dataset its offset, dtype and shape, or its strings; per node its attributes), then the
    numeric arrays' bytes, each 64-byte aligned, so ``load`` maps them without a copy."""
    index, chunks, offset = {}, [], 0

    def walk(node: Group, prefix: str) -> None:
        nonlocal offset
        for name, child in node.children.items():
            p = f"{prefix}/{name}" if prefix else name
            entry = {"attrs": {k: _plain(v) for k, v in child.attrs.items()}}
            if isinstance(child, Dataset):
                a = np.ascontiguousarray(child[()])
                if a.dtype.kind == "U":
                    entry["strings"], entry["shape"] = a.ravel().tolist(), list(a.shape)
                else:
                    pad = -offset % 64
                    chunks.append(b"\0" * pad)
                    offset += pad
                    entry.update(offset=offset, dtype=a.dtype.str, shape=list(a.shape))
                    chunks.append(a.tobytes())
                    offset += a.nbytes
            else:
                entry["group"] = True
                walk(child, p)
            index[p] = entry

    walk(tree, "")
    header = json.dumps({"version": CACHE_VERSION, "attrs": {k: _plain(v) for k, v in tree.attrs.items()},
                         "nodes": index}).encode()
    start = 8 + len(header)
    lead = -start % 64
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".bin", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as out:
            out.write(len(header).to_bytes(8, "little") + header + b"\0" * lead)
            for c in chunks:
                out.write(c)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def load(path: Path) -> Group:
    """A ``save``d tree; its numeric arrays are read-only views of the mapped file."""
    import mmap

    with open(path, "rb") as fh:
        n = int.from_bytes(fh.read(8), "little")
        head = json.loads(fh.read(n))
        if head.get("version") != CACHE_VERSION:
            raise ValueError("another cache layout")
        mm = mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ)
    base = 8 + n + (-(8 + n) % 64)
    root = Group({k: _back(v) for k, v in head["attrs"].items()})
    for p in sorted(head["nodes"], key=lambda s: s.count("/")):
        e = head["nodes"][p]
        attrs = {k: _back(v) for k, v in e["attrs"].items()}
        if e.get("group"):
            root._make(p).attrs = attrs
            continue
        if "strings" in e:
            data = np.array(e["strings"], dtype=str).reshape(e["shape"])
        else:
            dt = np.dtype(e["dtype"])
            count = int(np.prod(e["shape"], dtype=np.int64))
            data = np.frombuffer(mm, dtype=dt, count=count, offset=base + e["offset"]).reshape(e["shape"])
        parent, _, leaf = p.rpartition("/")
        root._make(parent).children[leaf] = Dataset(data, attrs)
    return root


def cache_path(model_file: Path) -> Path | None:
    """The cache entry for ``model_file`` (None where there is no usable cache folder)."""
    root = Path(os.environ.get(CACHE_ENV) or Path.home() / ".cache" / "animeme" / "models")
    try:
        root.mkdir(parents=True, exist_ok=True)
        st = model_file.stat()
    except OSError:
        return None
    key = hashlib.sha1(f"{model_file.resolve()}|{st.st_size}|{st.st_mtime_ns}|{CACHE_VERSION}".encode()).hexdigest()
    return root / f"{key}.bin"


def remember(tree: Group, entry: Path) -> None:
    """Write ``tree`` to the cache ``entry``, then keep the ``KEEP`` most recently used."""
    try:
        save(tree, entry)
        entries = sorted(entry.parent.glob("*.bin"), key=lambda p: p.stat().st_mtime, reverse=True)
        for old in entries[KEEP:]:
            old.unlink(missing_ok=True)
    except OSError:
        pass
