"""Issue 26 item 8: a tar.gz bomb is refused from its headers while it streams, not after
it was inflated (its members' sizes are counted before the data after each header is read)."""

from __future__ import annotations

import gzip
import io
import tarfile
import time

import pytest
from fastapi.testclient import TestClient

from service.app import create_app
from tests.api.conftest import make_settings


def _gz_bomb(members: int, each: int, chunk: int = 16 << 20) -> bytes:
    """A small tar.gz of ``members`` files of ``each`` zero bytes: gzip members of zeros,
    concatenated (one stream to a reader), after each file's header; ends with the tar's
    two zero blocks. A gigabyte packs to about 1 MB."""
    zeros = gzip.compress(b"\0" * chunk, compresslevel=9)
    out = []
    for i in range(members):
        info = tarfile.TarInfo(f"speaker/big{i}.npy")
        info.size = each
        out.append(gzip.compress(info.tobuf(format=tarfile.USTAR_FORMAT)))
        out += [zeros] * (each // chunk)
        out.append(gzip.compress(b"\0" * (each % chunk + (-each) % 512)))
    out.append(gzip.compress(b"\0" * 1024))
    return b"".join(out)


@pytest.mark.parametrize("members, each", [(1, 2**30), (64, 16 << 20)])
def test_a_tar_gz_bomb_is_refused_before_it_is_inflated(tmp_path, builtin_dir, members,
                                                        each) -> None:
    """1 MB that inflates to 1 GiB: refused (413, naming the limit) from the members'
    headers as they come, having inflated no more than the limit allows (the ratio's 200 MB
    of 1 GiB here), not after inflating all of it (seconds of CPU)."""
    data = _gz_bomb(members, each)
    assert len(data) < 1.2 * 2**20
    with tarfile.open(fileobj=io.BytesIO(data[:4096])) as tf:  # a real tar.gz to a reader
        assert tf.next().size == each
    with TestClient(create_app(make_settings(tmp_path, builtin_dir))) as c:
        assert c.app.state.runtime.warmed.wait(120)
        cpu = time.process_time()
        r = c.post("/v1/models", data={"name": "spk"}, files={"file": ("c.tgz", data)})
        cpu = time.process_time() - cpu
    assert r.status_code == 413, r.text
    assert r.json()["error"]["limit"] == "max_compression_ratio", r.text
    # inflating 1 GiB takes 2-4 s of CPU here; 200 MB (the limit) about a fifth of that
    assert cpu < (0.3 if members == 1 else 1.2), cpu
