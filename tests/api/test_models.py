"""/v1/models: listing, upload -> build job -> new version, default alias, delete, and
rejected uploads that leave every existing model untouched."""

from __future__ import annotations

import hashlib
import io
import tarfile
import zipfile
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from tests.api.conftest import (file_member, make_settings, phonemes, tar_bytes, tar_gz, wait_job,
                                zip_bytes)


def upload(c: TestClient, data: bytes, name: str = "spk", filename: str = "corpus.tar.gz",
           **form) -> object:
    return c.post("/v1/models", data={"name": name, **{k: str(v).lower() if isinstance(v, bool)
                                                       else str(v) for k, v in form.items()}},
                  files={"file": (filename, data, "application/octet-stream")})


def snapshot(*dirs: Path) -> dict[str, str]:
    """Every file (but the lock and staging) under ``dirs`` with its hash."""
    out = {}
    for d in dirs:
        for p in sorted(d.rglob("*")) if d.exists() else []:
            if p.is_file() and p.name != ".lock" and ".uploads" not in p.parts:
                out[str(p)] = hashlib.sha256(p.read_bytes()).hexdigest()
    return out


def test_list_and_get(client: TestClient) -> None:
    r = client.get("/v1/models")
    assert r.status_code == 200
    body = r.json()
    assert body["default"] == "grid-s1-arkit@builtin"
    by_ref = {m["ref"]: m for m in body["models"]}
    assert set(by_ref) == {"grid-s1@builtin", "grid-s1-arkit@builtin"}
    g = by_ref["grid-s1@builtin"]
    assert not g["default"] and g["builtin"] and g["kind"] == "points" and len(g["channels"]) == 72
    assert g["n_basis"] >= 1 and g["coverage"]["phones"] >= 40 and "AH" in g["coverage"]["phone_set"]
    assert g["created"]
    assert by_ref["grid-s1-arkit@builtin"]["kind"] == "weights" and by_ref["grid-s1-arkit@builtin"]["default"]
    one = client.get("/v1/models/grid-s1-arkit").json()
    assert one["name"] == "grid-s1-arkit" and [v["ref"] for v in one["versions"]] == [
        "grid-s1-arkit@builtin"]
    assert client.get("/v1/models/default").json()["versions"][0]["ref"] == "grid-s1-arkit@builtin"
    r = client.get("/v1/models/nope")
    assert r.status_code == 404 and "available: default (grid-s1-arkit@builtin)" in r.json()["error"]["message"]


def test_upload_builds_a_new_version_and_moves_default(client: TestClient, corpus_dir,
                                                       settings) -> None:
    r = upload(client, tar_gz(corpus_dir), make_default=False)
    assert r.status_code == 202, r.text
    job = wait_job(client, r.json()["id"])
    assert job["status"] == "succeeded", job
    assert job["summary"]["model"] == "spk@v1" and job["kind"] == "build"
    assert client.get("/v1/models").json()["default"] == "grid-s1-arkit@builtin"  # not asked to move
    res = client.get(f"/v1/jobs/{job['id']}/result").json()
    assert res["model"] == "spk@v1" and res["meta"]["n_utterances"] == 30

    r = upload(client, zip_bytes(corpus_dir), filename="c.zip", make_default=True, n_basis=4)
    job = wait_job(client, r.json()["id"])
    assert job["status"] == "succeeded", job
    models = client.get("/v1/models").json()
    assert models["default"] == "spk@v2"
    v2 = [m for m in models["models"] if m["ref"] == "spk@v2"][0]
    assert v2["default"] and v2["n_basis"] == 4 and v2["meta"]["job"] == job["id"]
    out = client.post("/v1/synthesize", json={"phonemes": phonemes()}).json()
    assert out["model"] == "spk@v2"
    assert client.post("/v1/synthesize", json={"phonemes": phonemes(), "model": "spk@1"}
                       ).json()["model"] == "spk@v1"
    assert not list((settings.models_path / ".uploads").iterdir())  # staging cleaned

    # delete: the default version is refused, the other one goes
    r = client.delete("/v1/models/spk/v2")
    assert r.status_code == 409 and "default" in r.json()["error"]["message"]
    r = client.delete("/v1/models/spk/1")
    assert r.status_code == 200 and r.json() == {"deleted": "spk@v1"}
    assert client.delete("/v1/models/spk/v1").status_code == 404
    assert client.delete("/v1/models/grid-s1/builtin").status_code == 409
    assert [v["ref"] for v in client.get("/v1/models/spk").json()["versions"]] == ["spk@v2"]


def test_failed_build_leaves_models_and_default_untouched(client: TestClient, tmp_path,
                                                          settings) -> None:
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "corpus.json").write_text('{"format": "animeme-corpus", "version": 1, "utterances": 3}')
    before = snapshot(settings.models_path)
    r = upload(client, tar_gz(bad), make_default=True)
    assert r.status_code == 202
    job = wait_job(client, r.json()["id"])
    assert job["status"] == "failed" and job["error"].startswith("CorpusError")
    assert client.get("/v1/models").json()["default"] == "grid-s1-arkit@builtin"
    assert client.get("/v1/models/spk").status_code == 404
    assert snapshot(settings.models_path) == before


def _link(name: str, target: str, kind: bytes = tarfile.SYMTYPE) -> tuple[tarfile.TarInfo, None]:
    info = tarfile.TarInfo(name)
    info.type, info.linkname = kind, target
    return info, None


def _zip(entries: dict[str, bytes]) -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in entries.items():
            zf.writestr(name, data)
    return buf.getvalue()


def _zip_symlink() -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        info = zipfile.ZipInfo("corpus.json")
        info.external_attr = (0o120777 << 16)
        zf.writestr(info, "/etc/passwd")
    return buf.getvalue()


MALICIOUS = {
    "traversal-tar": (tar_bytes([file_member("speaker/corpus.json"), file_member("../../evil.txt")]),
                      422, "outside the archive"),
    "absolute-tar": (tar_bytes([file_member("/tmp/animeme-evil.txt")]), 422, "outside the archive"),
    "symlink-tar": (tar_bytes([_link("speaker/corpus.json", "/etc/passwd")]), 422, "link"),
    "hardlink-tar": (tar_bytes([_link("speaker/x", "/etc/passwd", tarfile.LNKTYPE)]), 422, "link"),
    "traversal-zip": (_zip({"corpus.json": b"{}", "../evil.txt": b"x"}), 422, "outside"),
    "symlink-zip": (_zip_symlink(), 422, "link"),
    "zip-bomb": (_zip({"corpus.json": b"{}", "big.npy": b"\0" * (20 * 2**20)}), 413,
                 "max_compression_ratio"),
    "not-an-archive": (b"hello, I am a text file" * 30, 415, "zip, tar"),
    "truncated-zip": (_zip({"corpus.json": b"{" * 5000})[:-30], 422, "damaged or truncated"),
    "no-corpus": (_zip({"readme.txt": b"hi"}), 422, "corpus.json"),
    "empty": (tar_bytes([]), 415, "accepted"),
}


@pytest.mark.parametrize("case", sorted(MALICIOUS))
def test_bad_uploads_are_rejected_and_touch_nothing(client: TestClient, settings, case) -> None:
    data, status, fragment = MALICIOUS[case]
    # an existing registered version (and the default alias) must survive every bad upload
    reg = client.app.state.runtime.registry
    reg.register("keep", settings.builtin_model_dir / "grid-s1.h5", make_default=True)
    before = snapshot(settings.models_path, settings.builtin_model_dir)
    r = upload(client, data, filename="corpus.zip")
    assert r.status_code == status, r.text
    assert fragment in r.json()["error"]["message"]
    assert snapshot(settings.models_path, settings.builtin_model_dir) == before
    assert not Path("/tmp/animeme-evil.txt").exists()
    assert not (settings.models_path / ".uploads" / ".." / ".." / "evil.txt").resolve().exists()
    staging = settings.models_path / ".uploads"
    assert not staging.exists() or not list(staging.iterdir())
    assert client.get("/v1/models").json()["default"] == "keep@v1"


@pytest.mark.parametrize("kw, limit", [
    ({"max_upload_bytes": 1000}, "max_upload_bytes"),
    ({"max_unpacked_bytes": 10_000}, "max_unpacked_bytes"),
    ({"max_archive_members": 3}, "max_archive_members"),
])
def test_upload_limits_are_413_naming_the_limit(tmp_path, builtin_dir, corpus_dir, kw,
                                                limit) -> None:
    s = make_settings(tmp_path, builtin_dir, **kw)
    with TestClient(create_app(s)) as c:
        r = upload(c, tar_gz(corpus_dir))
        assert r.status_code == 413, r.text
        assert r.json()["error"]["limit"] == limit and limit in r.json()["error"]["message"]
    staging = s.models_path / ".uploads"
    assert not staging.exists() or not list(staging.iterdir())


def test_upload_limit_without_content_length(tmp_path, builtin_dir) -> None:
    s = make_settings(tmp_path, builtin_dir, max_upload_bytes=10_000)
    with TestClient(create_app(s)) as c:
        def chunks():
            yield b"--b\r\nContent-Disposition: form-data; name=\"name\"\r\n\r\nspk\r\n"
            yield b"--b\r\nContent-Disposition: form-data; name=\"file\"; filename=\"c.zip\"\r\n\r\n"
            for _ in range(10):
                yield b"\0" * 4096
            yield b"\r\n--b--\r\n"

        r = c.post("/v1/models", content=chunks(),
                   headers={"content-type": "multipart/form-data; boundary=b"})
        assert r.status_code == 413 and r.json()["error"]["limit"] == "max_upload_bytes"


@pytest.mark.parametrize("form, pattern", [
    ({"name": "../x"}, "`name`"),
    ({"name": "default"}, "`name`"),
    ({"name": "ok", "n_basis": "0"}, "`n_basis`"),
    ({"name": "ok", "make_default": "perhaps"}, "`make_default`"),
])
def test_bad_upload_fields(client: TestClient, corpus_dir, form, pattern) -> None:
    r = client.post("/v1/models", data=form, files={"file": ("c.tgz", tar_gz(corpus_dir))})
    assert r.status_code == 422, r.text
    assert pattern in r.json()["error"]["message"]


def test_upload_without_file_is_422(client: TestClient) -> None:
    r = client.post("/v1/models", data={"name": "x"})
    assert r.status_code == 422 and "`file`" in r.json()["error"]["message"]


def test_model_lookup_never_reads_a_path(client: TestClient, settings, monkeypatch) -> None:
    r = client.get("/v1/models/x@@1")
    assert r.status_code == 422 and "not a model reference" in r.json()["error"]["message"]
    # "grid-s1.h5" exists relative to the working directory, but is taken as a name only
    monkeypatch.chdir(settings.builtin_model_dir)
    r = client.get("/v1/models/grid-s1.h5")
    assert r.status_code == 404 and "available" in r.json()["error"]["message"]
    r = client.post("/v1/synthesize", json={"phonemes": phonemes(), "model": "grid-s1.h5"})
    assert r.status_code == 422 and "no such model" in r.json()["error"]["message"]


def _grid_archive(shared: Path, n: int) -> bytes:
    import csv

    root = shared / "corpora" / "grid-s1"
    with open(root / "manifest.csv", newline="") as f:
        rows = list(csv.DictReader(f))[:n]
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tf:
        man = ("id,transcript,frames,duration_s,sha256\n" + "".join(
            f"{r['id']},{r['transcript']},{r['frames']},{r['duration_s']},{r['sha256']}\n"
            for r in rows)).encode()
        info = tarfile.TarInfo("s1/manifest.csv")
        info.size = len(man)
        tf.addfile(info, io.BytesIO(man))
        for r in rows:
            tf.add(root / "video" / f"{r['id']}.mp4", f"s1/video/{r['id']}.mp4")
            tf.add(root / "align" / f"{r['id']}.align", f"s1/align/{r['id']}.align")
    return buf.getvalue()


@pytest.mark.capture
def test_upload_of_raw_videos_is_captured_and_built(client: TestClient, shared: Path) -> None:
    """Videos + transcripts (GRID layout, in a sub-folder) -> capture -> a new version."""
    pytest.importorskip("mediapipe")
    from animeme.errors import CaptureError
    from model_store.capture.extract import find_bundle
    try:
        find_bundle()
    except CaptureError as e:
        pytest.skip(str(e))
    r = upload(client, _grid_archive(shared, 6), name="vid", channel_set="arkit")
    assert r.status_code == 202, r.text
    job = wait_job(client, r.json()["id"])
    assert job["status"] == "succeeded", job
    v = client.get("/v1/models/vid@1").json()["versions"][0]
    assert v["kind"] == "weights" and "jawOpen" in v["channels"]
    assert v["meta"]["n_utterances"] == 6
    out = client.post("/v1/synthesize", json={"phonemes": phonemes(), "model": "vid"})
    assert out.status_code == 200 and out.json()["model"] == "vid@v1"
