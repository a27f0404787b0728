"""Model names, immutable versions and the ``default`` alias.

Layout of the model directory (``ANIMEME_MODEL_DIR``, default ``./var/models``)::

    ROOT/aliases.json        {"default": "name@vN"}   (absent: default -> grid-s1-arkit@builtin)
    ROOT/NAME/vN.h5          one immutable version (never rewritten, never renamed over)
    ROOT/NAME/vN.json        its metadata (created, kind, channels, coverage, evaluation...)
    ROOT/.lock               flock taken while versions or aliases change

Built-in models ship in the package: ``model_store/models/NAME.h5`` (version ``builtin``),
read-only. A reference is one of ``default``, ``NAME`` (its newest registered version, else
its built-in), ``NAME@N`` / ``NAME@vN`` / ``NAME@builtin``, or a path to an ``.h5`` file.

Registration is atomic: the file is written under a temporary name in the name's folder,
fsynced, then hard-linked to ``vN.h5`` (``link`` fails rather than overwrite, so a version
can never be replaced), and the alias moves only after that succeeded. This module imports
no web, queue or settings code; the model directory comes from the caller or the
environment. The cache of loaded models and their listing metadata: ``model_store.cache``.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterator

from animeme.errors import InvalidInput, ModelNotFound
from model_store.cache import ModelCache, describe_model, describe_model_file
from model_store.versions import (BUILTIN, BUILTIN_DIR, DEFAULT, DEFAULT_BUILTIN, NAME_RE, _VERSION_FILE, ModelInUse,
                                   ModelVersion, _atomic_write_json, _fsync_dir, _parse_version,
                                   check_name, default_model_dir)

__all__ = ["BUILTIN", "BUILTIN_DIR", "DEFAULT", "DEFAULT_BUILTIN", "NAME_RE", "ModelCache",
           "ModelInUse", "ModelVersion", "Registry", "check_name", "default_model_dir",
           "describe_model", "describe_model_file", "resolve_model"]

if TYPE_CHECKING:  # the model (numpy) loads with the first model, not at import
    from animeme.model import Model

class Registry:
    """The model directory plus the built-in models.

    Parameters
    ----------
    root : model directory (created on first write); default ``default_model_dir()``.
    builtin_dir : folder of built-in ``NAME.h5`` files.
    describe : callable ``path -> dict`` giving a model's metadata (kind, channels...);
        default reads the file with ``model_store.format.load_model``.
    """

    def __init__(
        self,
        root: Path | str | None = None,
        builtin_dir: Path | str | None = None,
        describe: Any = None,
    ) -> None:
        self.root = Path(root) if root is not None else default_model_dir()
        self.builtin_dir = Path(builtin_dir) if builtin_dir is not None else BUILTIN_DIR
        self._describe = describe or describe_model_file
        self._builtin_meta: dict[tuple[Path, float], dict[str, Any]] = {}
        self.cache = ModelCache()

    def load(self, ref: str, *, field: str = "model", allow_paths: bool = False) -> tuple[str, Model]:
        """Resolve ``ref`` and load it (cached per file): ``(name@version, Model)``.

        The one lookup the API and the workers share; the returned ref pins the version, so
        a job queued now runs on the model resolved now. ModelNotFound lists what exists."""
        v = self.get(ref, field=field, allow_paths=allow_paths)
        return v.ref, self.cache.get(v.path)

    # ---- reading -------------------------------------------------------------------------
    def _registered(self, name: str) -> list[ModelVersion]:
        folder = self.root / name
        if not folder.is_dir():
            return []
        found = []
        for p in folder.iterdir():
            m = _VERSION_FILE.match(p.name)
            if m:
                found.append((int(m.group(1)), p))
        return [ModelVersion(name, f"v{n}", p) for n, p in sorted(found)]

    def _builtin(self, name: str) -> ModelVersion | None:
        p = self.builtin_dir / f"{name}.h5"
        return ModelVersion(name, BUILTIN, p) if p.is_file() else None

    def names(self) -> list[str]:
        """Every model name, registered or built in, sorted."""
        names = set()
        if self.root.is_dir():
            names |= {p.name for p in self.root.iterdir() if p.is_dir() and NAME_RE.match(p.name)
                      and self._registered(p.name)}
        if self.builtin_dir.is_dir():
            names |= {p.stem for p in self.builtin_dir.glob("*.h5")}
        return sorted(names)

    def versions(self, name: str) -> list[ModelVersion]:
        """The versions of ``name``: built-in first, then v1, v2... (metadata attached)."""
        out = []
        b = self._builtin(name)
        if b is not None:
            out.append(b)
        out += self._registered(name)
        return [self._with_meta(v) for v in out]

    def list(self) -> list[ModelVersion]:
        """Every version of every model."""
        return [v for n in self.names() for v in self.versions(n)]

    def available(self) -> str:
        """A one-line list of what can be resolved, for error messages."""
        refs = [v.ref for n in self.names() for v in self._all_versions(n)]
        default = self.default_ref()
        return f"default ({default}), " + (", ".join(refs) if refs else "no models installed")

    def _all_versions(self, name: str) -> list[ModelVersion]:
        b = self._builtin(name)
        return ([b] if b else []) + self._registered(name)

    def default_ref(self) -> str:
        """What ``default`` points to (``name@version``)."""
        aliases = self.root / "aliases.json"
        if aliases.is_file():
            with contextlib.suppress(ValueError, OSError):
                ref = json.loads(aliases.read_text()).get(DEFAULT)
                if isinstance(ref, str) and ref:
                    return ref
        return DEFAULT_BUILTIN

    def get(self, ref: str, *, field: str = "model", allow_paths: bool = True) -> ModelVersion:
        """Resolve ``ref`` to a ModelVersion; ModelNotFound lists the available ones.

        ``allow_paths=False`` (the service) never reads a file path from ``ref``."""
        if not isinstance(ref, str) or not ref.strip():
            raise InvalidInput(f"`{field}` must be a non-empty model reference")
        ref = ref.strip()
        if ref == DEFAULT:
            v = self._get_named(self.default_ref(), field=field, alias=True)
            return v
        if allow_paths and ("/" in ref or os.sep in ref or ref.endswith(".h5")):
            p = Path(ref).expanduser()
            if not p.is_file():
                raise ModelNotFound(f"`{field}`: no model file at {ref!r}; available: "
                                    f"{self.available()}")
            return ModelVersion(p.stem, "file", p.resolve())
        return self._get_named(ref, field=field)

    def _get_named(self, ref: str, *, field: str, alias: bool = False) -> ModelVersion:
        name, _, version = ref.partition("@")
        what = f"`{field}` {ref!r}" + (" (the default alias)" if alias else "")
        if not NAME_RE.match(name):
            raise ModelNotFound(f"{what}: no such model; available: {self.available()}")
        if version:
            try:
                version = _parse_version(version)
            except InvalidInput as e:
                raise ModelNotFound(f"{what}: {e}; available: {self.available()}") from None
            for v in self._all_versions(name):
                if v.version == version:
                    return v
        else:
            versions = self._all_versions(name)
            if versions:
                return versions[-1]
        raise ModelNotFound(f"{what}: no such model or version; available: {self.available()}")

    def resolve(self, ref: str) -> Path:
        """The file behind ``ref``."""
        return self.get(ref).path

    def _with_meta(self, v: ModelVersion) -> ModelVersion:
        if v.builtin:
            key = (v.path, v.path.stat().st_mtime)
            if key not in self._builtin_meta:
                self._builtin_meta[key] = self._safe_describe(v.path)
            meta = dict(self._builtin_meta[key])
        else:
            side = v.path.with_suffix(".json")
            try:
                meta = json.loads(side.read_text())
            except (OSError, ValueError):
                meta = self._safe_describe(v.path)
        return ModelVersion(v.name, v.version, v.path, meta)

    def _safe_describe(self, path: Path) -> dict[str, Any]:
        try:
            meta = dict(self._describe(path))
        except Exception as e:  # a corrupt file is listed, with the reason, not hidden
            meta = {"error": f"{type(e).__name__}: {e}"}
        meta.setdefault("created", _iso(path.stat().st_mtime))
        return meta

    # ---- writing -------------------------------------------------------------------------
    @contextlib.contextmanager
    def _locked(self) -> Iterator[None]:
        self.root.mkdir(parents=True, exist_ok=True)
        with open(self.root / ".lock", "a+") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(lock, fcntl.LOCK_UN)

    def register(
        self,
        name: str,
        source: Path | str,
        *,
        meta: dict[str, Any] | None = None,
        make_default: bool = False,
        job: str | None = None,
    ) -> ModelVersion:
        """Copy the model file ``source`` in as the next version of ``name``.

        The new version appears complete or not at all; ``default`` moves to it only after
        the file is in place (``make_default``). Returns the new ModelVersion.
        ``job`` makes the registration idempotent: a version of ``name`` already
        registered by that job is returned (and made default if asked), no second one.
        """
        check_name(name)
        source = Path(source)
        info = dict(meta) if meta is not None else self._safe_describe(source)
        info.pop("error", None)
        if job is not None:
            info["job"] = job
        folder = self.root / name
        with self._locked():
            done = self.version_of_job(name, job) if job is not None else None
            if done is not None:
                if make_default:
                    self._write_default(done.ref)
                return done
            folder.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".h5", dir=folder)
            try:
                with os.fdopen(fd, "wb") as out, open(source, "rb") as src:
                    shutil.copyfileobj(src, out, 1 << 20)
                    out.flush()
                    os.fsync(out.fileno())
                existing = self._registered(name)
                n = int(existing[-1].version[1:]) + 1 if existing else 1
                final = folder / f"v{n}.h5"
                info.update(name=name, version=f"v{n}", created=_iso())
                _atomic_write_json(final.with_suffix(".json"), info)
                os.link(tmp, final)  # fails if it exists: versions are never overwritten
                _fsync_dir(folder)
            finally:
                with contextlib.suppress(FileNotFoundError):
                    os.unlink(tmp)
            version = ModelVersion(name, f"v{n}", final, info)
            if make_default:
                self._write_default(version.ref)
        return version

    def remove_temp_files(self) -> int:
        """Remove ``.tmp-*`` files a process killed while registering left; under the lock
        every registration holds while its temporary file exists, so none is in use."""
        with self._locked():
            found = [*self.root.glob(".tmp-*"), *self.root.glob("*/.tmp-*")]
            for p in found:
                p.unlink(missing_ok=True)
        return len(found)

    def version_of_job(self, name: str, job: str) -> ModelVersion | None:
        """The version of ``name`` that build job ``job`` registered, if any."""
        for v in reversed(self._registered(name)):
            v = self._with_meta(v)
            if v.meta.get("job") == job:
                return v
        return None

    def set_default(self, ref: str) -> ModelVersion:
        """Point ``default`` at ``ref`` (resolved now to a fixed ``name@version``)."""
        with self._locked():
            v = self.get(ref)
            if v.version == "file":
                raise InvalidInput("`default` must name a registered or built-in model, not a path")
            self._write_default(v.ref)
        return v

    def _write_default(self, ref: str) -> None:
        path = self.root / "aliases.json"
        aliases: dict[str, Any] = {}
        with contextlib.suppress(OSError, ValueError):
            aliases = json.loads(path.read_text())
        aliases[DEFAULT] = ref
        _atomic_write_json(path, aliases)

    def delete(self, name: str, version: str) -> ModelVersion:
        """Delete ``name@version``; refused for a built-in and for what ``default`` points to."""
        with self._locked():
            v = self._get_named(f"{name}@{version}", field="model")
            if v.builtin:
                raise ModelInUse(f"{v.ref} is built in and cannot be deleted")
            default = self._get_named(self.default_ref(), field="model", alias=True) \
                if self._default_resolves() else None
            if default is not None and default.path == v.path:
                raise ModelInUse(
                    f"{v.ref} is the default model; point `default` elsewhere before deleting it"
                )
            v.path.unlink()
            with contextlib.suppress(FileNotFoundError):
                v.path.with_suffix(".json").unlink()
            _fsync_dir(v.path.parent)
        return v

    def _default_resolves(self) -> bool:
        try:
            self._get_named(self.default_ref(), field="model", alias=True)
            return True
        except ModelNotFound:
            return False


def _iso(ts: float | None = None) -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(time.time() if ts is None else ts))


def resolve_model(ref: str, root: Path | str | None = None) -> Path:
    """Resolve ``default`` | ``name`` | ``name@version`` | a path to a model file.

    Raises ModelNotFound listing the available models.
    """
    return Registry(root).resolve(ref)
