"""Errors never name server paths (issue 14 item 10): upload members, failed build jobs.

(Anonymous ``/readyz`` and ``/metrics`` with keys: tests/api/test_auth.py.)
"""

from __future__ import annotations

import io
import tarfile

from fastapi.testclient import TestClient

from tests.api.conftest import file_member, tar_bytes, wait_job


def _no_server_paths(text: str, settings) -> None:
    for p in (settings.data_dir, settings.models_path, settings.builtin_model_dir):
        assert str(p) not in text and str(p.resolve()) not in text, text
    assert ".uploads" not in text, text


def test_a_long_member_name_is_named_without_the_upload_path(client: TestClient, settings) -> None:
    long = "a" * 300 + "/corpus.json"
    r = client.post("/v1/models", data={"name": "spk"},
                    files={"file": ("c.tgz", tar_bytes([file_member(long, b"{}")], gz=True),
                                     "application/gzip")})
    assert r.status_code == 422, r.text
    msg = r.json()["error"]["message"]
    assert "cannot be unpacked: File name too long" in msg and "'aaaa" in msg
    _no_server_paths(r.text, settings)


def test_a_failed_build_names_paths_inside_the_archive(client: TestClient, settings) -> None:
    r = client.post("/v1/models", data={"name": "spk"},
                    files={"file": ("c.tgz",
                                    tar_bytes([file_member("speaker/corpus.json", b"{nope")], gz=True),
                                    "application/gzip")})
    assert r.status_code == 202, r.text
    job = wait_job(client, r.json()["id"])
    assert job["status"] == "failed"
    assert job["error"].startswith("CorpusError: speaker/corpus.json: not valid JSON"), job
    _no_server_paths(str(job), settings)
    r = client.get(f"/v1/jobs/{job['id']}/result")
    assert r.status_code == 409
    _no_server_paths(r.text, settings)


def test_archive_members_are_counted_before_anything_is_written(tmp_path, builtin_dir,
                                                                monkeypatch) -> None:
    """51 empty members against a limit of 50: refused from the headers (tar and zip),
    without writing a file (before: 50 files were written, then the 51st was refused)."""
    import zipfile

    from service import uploads
    from service.app import create_app
    from tests.api.conftest import make_settings

    written: list[str] = []
    real = uploads._copy
    monkeypatch.setattr(uploads, "_copy", lambda src, dest, *a: (written.append(dest.name),
                                                                 real(src, dest, *a)))
    zbuf = io.BytesIO()
    with zipfile.ZipFile(zbuf, "w") as zf:
        for i in range(51):
            zf.writestr(f"c/{i}.txt", b"")
    archives = {"c.tgz": tar_bytes([file_member(f"c/{i}.txt", b"") for i in range(51)], gz=True),
                "c.zip": zbuf.getvalue()}
    s = make_settings(tmp_path, builtin_dir, max_archive_members=50)
    with TestClient(create_app(s)) as c:
        for name, data in archives.items():
            r = c.post("/v1/models", data={"name": "spk"}, files={"file": (name, data)})
            assert r.status_code == 413, r.text
            assert r.json()["error"]["limit"] == "max_archive_members"
        assert written == []
        ok = tar_bytes([file_member(f"c/{i}.txt", b"") for i in range(50)], gz=True)  # at the limit: unpacked
        r = c.post("/v1/models", data={"name": "spk"}, files={"file": ("c.tgz", ok)})
        assert r.status_code == 422 and len(written) == 50  # (no corpus.json in it)


def test_the_header_count_agrees_with_tarfile(tmp_path) -> None:
    """GNU and pax long names, directories, data padded to blocks; each compression."""
    from service.uploads import count_tar_members

    for fmt in (tarfile.GNU_FORMAT, tarfile.PAX_FORMAT, tarfile.USTAR_FORMAT):
        for kind, mode in (("tar", "w"), ("tar.gz", "w:gz"), ("tar.bz2", "w:bz2"), ("tar.xz", "w:xz")):
            path = tmp_path / f"{fmt}.{kind}"
            with tarfile.open(path, mode, format=fmt) as tf:
                d = tarfile.TarInfo("dir")
                d.type = tarfile.DIRTYPE
                tf.addfile(d)
                long = "n" * (90 if fmt == tarfile.USTAR_FORMAT else 300)
                for name, data in ((f"dir/{long}", b"x" * 1000), ("b", b""), ("c", b"y" * 513),
                                   ("\u00fc-\u00f1", b"z")):
                    info = tarfile.TarInfo(name)
                    info.size = len(data)
                    tf.addfile(info, io.BytesIO(data))
            with tarfile.open(path) as tf:
                assert count_tar_members(path, kind, 100) == len(tf.getmembers()) == 5
            assert count_tar_members(path, kind, 2) == 3  # stops once past the limit
