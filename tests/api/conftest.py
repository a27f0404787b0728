"""API tests: ``TestClient(create_app(settings))`` on the embedded (SQLite) backend.

The built-in models are SYNTHETIC virtual-speaker models built once per session (points
as ``grid-s1``, ARKit-named weights as ``grid-s1-arkit``), so these tests do not depend on
the real default models.
"""

from __future__ import annotations

import io
import tarfile
import zipfile
from pathlib import Path
from typing import Any, Iterator

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from service.settings import Settings
from tests.e2e.conftest import wait_job_done


# TestClient sends `Host: testserver`; the defaults (loopback names in open mode) are
# tested in tests/api/test_guard.py with a loopback base URL
TEST_HOSTS = ["testserver", "localhost", "127.0.0.1"]


def make_settings(tmp_path: Path, builtin_dir: Path, **kw: Any) -> Settings:
    base = dict(data_dir=tmp_path / "var", builtin_model_dir=builtin_dir, job_stale_s=1.0,
                job_heartbeat_s=0.2, allowed_hosts=TEST_HOSTS)
    return Settings(**(base | kw))


@pytest.fixture
def settings(tmp_path: Path, builtin_dir: Path) -> Settings:
    return make_settings(tmp_path, builtin_dir)


@pytest.fixture
def client(settings: Settings) -> Iterator[TestClient]:
    with TestClient(create_app(settings, inprocess_workers=1)) as c:
        yield c


def phonemes(duration: float = 0.9) -> list[dict]:
    """SIL HH AH L OW SIL stretched to ``duration`` seconds."""
    base = [("SIL", 0.0, 0.2), ("HH", 0.2, 0.3), ("AH0", 0.3, 0.45), ("L", 0.45, 0.55),
            ("OW1", 0.55, 0.8), ("SIL", 0.8, 0.9)]
    k = duration / 0.9
    return [{"phoneme": p, "start": round(s * k, 6), "end": round(e * k, 6)} for p, s, e in base]


def tar_gz(folder: Path, arcroot: str = "speaker") -> bytes:
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tf:
        tf.add(folder, arcname=arcroot)
    return buf.getvalue()


def tar_bytes(members: list[tuple[tarfile.TarInfo, bytes | None]], gz: bool = False) -> bytes:
    """A tar (``gz``: gzipped) of hand-made members, e.g. ``file_member`` or a link's TarInfo."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz" if gz else "w") as tf:
        for info, data in members:
            tf.addfile(info, io.BytesIO(data) if data is not None else None)
    return buf.getvalue()


def file_member(name: str, data: bytes = b"x") -> tuple[tarfile.TarInfo, bytes]:
    info = tarfile.TarInfo(name)
    info.size = len(data)
    return info, data


def zip_bytes(folder: Path) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for p in sorted(folder.rglob("*")):
            zf.write(p, p.relative_to(folder).as_posix())
    return buf.getvalue()


def wait_job(client: TestClient, job_id: str, **kw: Any) -> dict:
    """Wait until the job succeeded or failed, however long it takes while it moves
    (``tests.e2e.conftest.wait_job_done``: a hang fails, a slow machine does not)."""
    return wait_job_done(lambda: client.get(f"/v1/jobs/{job_id}", **kw).json())
