"""Model names and versions: the built-in folder, what a name and a version may be, one version
(``ModelVersion``), and the atomic file writes the registry's changes are made of
(``model_store.registry``)."""

from __future__ import annotations

import contextlib
import json
import os
import re
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from animeme.errors import AnimemeError, InvalidInput


BUILTIN_DIR = Path(__file__).resolve().parent / "models"
BUILTIN = "builtin"
DEFAULT = "default"
DEFAULT_BUILTIN = "grid-s1-arkit@builtin"
NAME_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$")
_VERSION_FILE = re.compile(r"^v([0-9]+)\.h5$")


class ModelInUse(AnimemeError):
    """A model version cannot be deleted: ``default`` points to it, or it is built in."""

    status_code = 409


def default_model_dir() -> Path:
    """``ANIMEME_MODEL_DIR`` or ``./var/models`` under the working directory."""
    return Path(os.environ.get("ANIMEME_MODEL_DIR") or Path.cwd() / "var" / "models")


@dataclass(frozen=True)
class ModelVersion:
    """One resolvable model file: ``name@version`` at ``path``."""

    name: str
    version: str  # "v3" or "builtin"
    path: Path
    meta: dict[str, Any] = field(default_factory=dict, compare=False)

    @property
    def ref(self) -> str:
        return f"{self.name}@{self.version}"

    @property
    def builtin(self) -> bool:
        return self.version == BUILTIN


def check_name(name: str, *, field: str = "name") -> str:
    """Return ``name`` if it is a valid model name, else raise InvalidInput naming ``field``."""
    if not isinstance(name, str) or not NAME_RE.match(name) or name == DEFAULT:
        raise InvalidInput(
            f"`{field}` {name!r} is not a valid model name: 1-64 characters of letters, digits, "
            f"'.', '_', '-', starting with a letter or digit, and not {DEFAULT!r}"
        )
    return name


def _parse_version(version: str) -> str:
    v = version.strip().lower()
    if v == BUILTIN:
        return BUILTIN
    if v.startswith("v"):
        v = v[1:]
    if not v.isdigit() or int(v) < 1:
        raise InvalidInput(f"model version {version!r} is not valid: use N, vN or {BUILTIN!r}")
    return f"v{int(v)}"


def _fsync_dir(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _atomic_write_json(path: Path, data: dict[str, Any]) -> None:
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".json", dir=path.parent)
    try:
        with os.fdopen(fd, "w") as f:
            json.dump(data, f, indent=1, sort_keys=True)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    _fsync_dir(path.parent)
