"""The one request pipeline: every way in gives the same bytes.

Real parts only: the shipped models (``model_store/models/grid-s1.h5``, points, and
``grid-s1-arkit.h5``, ARKit weights with the avatar layer), voice lines spoken by eSpeak NG
and aligned by pocketsphinx, the CLI's ``main``, the API through ``TestClient`` and its
queued job on the embedded queue.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from animeme_cli.main import main
from animeme_formats import espeak

REPO = Path(__file__).resolve().parents[2]
MODELS = REPO / "model_store" / "models"
POINTS, ARKIT = MODELS / "grid-s1.h5", MODELS / "grid-s1-arkit.h5"
LINES = {"a": "Place blue at F two now", "b": "Bin green by D seven soon"}
EXT = {"curves": "json", "csv": "csv", "glb": "glb"}

needs_audio = pytest.mark.skipif(not espeak.available(), reason="libespeak-ng1 not installed")

# (model, output, extra flags): every output of every channel set, and each avatar and
# synthesis option, on the model kinds that take them
CASES = ([(ARKIT, fmt, ["--channels", ch]) for fmt in EXT for ch in ("model", "visemes", "both")]
         + [(ARKIT, "curves", flags) for flags in (
             ["--intensity", "0.5"], ["--no-blinks"], ["--blinks", "--seed", "7"],
             ["--fps", "30", "--method", "citv"], ["--lam", "0.1", "--method", "flat"])]
         + [(POINTS, fmt, []) for fmt in EXT]
         + [(POINTS, "curves", flags) for flags in (
             ["--intensity", "1.5"], ["--no-blinks", "--fps", "24"], ["--method", "dominance"],
             ["--frames", "basis"])])


@pytest.fixture(scope="module")
def lines(tmp_path_factory) -> Path:
    """A folder of two voice lines spoken by eSpeak NG: ``a`` with its transcript (forced
    alignment), ``b`` without (phone recognition)."""
    pytest.importorskip("av")
    pytest.importorskip("pocketsphinx")
    from animeme_formats.text import text_to_segments

    d = tmp_path_factory.mktemp("lines")
    for name, text in LINES.items():
        (d / f"{name}.wav").write_bytes(text_to_segments(text, engine="espeak-ng").wav_bytes)
    (d / "a.txt").write_text(LINES["a"] + "\n")
    return d


@pytest.fixture(autouse=True)
def _no_registered_models(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv("ANIMEME_MODEL_DIR", str(tmp_path / "models"))


def _single(lines: Path, name: str, model: Path, fmt: str, flags: list[str], out: Path) -> bytes:
    target = out / f"{name}.{EXT[fmt]}"
    transcript = ["--transcript-file", str(lines / "a.txt")] if name == "a" else []
    assert main(["synthesize", "--model", str(model), "--audio", str(lines / f"{name}.wav"),
                 *transcript, "-o", str(target), *flags]) == 0
    return target.read_bytes()


@needs_audio
@pytest.mark.parametrize("model, fmt, flags", CASES,
                         ids=[f"{m.stem}-{f}-{' '.join(x) or 'defaults'}" for m, f, x in CASES])
def test_batch_output_equals_the_single_line_output(lines, model, fmt, flags, tmp_path) -> None:
    out = tmp_path / "batch"
    assert main(["synthesize", "--model", str(model), "--audio-dir", str(lines), "-o", str(out),
                 "--format", fmt, *flags]) == 0
    report = json.loads((out / "report.json").read_text())
    assert report["succeeded"] == 2
    for name in LINES:
        alone = _single(lines, name, model, fmt, flags, tmp_path)
        assert (out / f"{name}.{EXT[fmt]}").read_bytes() == alone, name
    if "basis" in flags:                     # the compact form reached both paths
        doc = json.loads(alone)
        assert "basis" in doc and "frames" not in doc


@needs_audio
def test_a_batch_on_a_weights_model_is_neutral_relative(lines, tmp_path) -> None:
    """The avatar layer runs in the batch: the line's leading silence is the avatar's rest
    (the raw scores there are the speaker's rest pose, up to 0.49 on grid-s1-arkit)."""
    out = tmp_path / "batch"
    assert main(["synthesize", "--model", str(ARKIT), "--audio-dir", str(lines), "-o", str(out),
                 "--no-blinks"]) == 0
    doc = json.loads((out / "a.json").read_text())
    assert doc["phonemes"][0]["phoneme"] == "SIL"
    assert max(doc["frames"][0]) < 0.02
    assert doc["drive"]["channel_set"] == "model"


def test_the_cli_the_api_and_the_queued_job_give_the_same_reply(tmp_path, capsys) -> None:
    """The same request on the three paths: byte-identical curves, naming ``name@version``."""
    req = {"phonemes": [{"phoneme": p, "start": s, "end": e} for p, s, e in (
        ("SIL", 0.0, 0.2), ("B", 0.2, 0.28), ("AA1", 0.28, 0.5), ("M", 0.5, 0.58),
        ("SIL", 0.58, 0.8))], "model": "grid-s1-arkit", "channels": "both", "seed": 3}
    (tmp_path / "p.json").write_text(json.dumps({"phonemes": req["phonemes"]}))
    assert main(["synthesize", "--model", "grid-s1-arkit", "--phonemes", str(tmp_path / "p.json"),
                 "--channels", "both", "--seed", "3"]) == 0
    cli = capsys.readouterr().out.rstrip("\n").encode()
    with _client(tmp_path) as client:
        inline = client.post("/v1/synthesize", json=req)
        job = client.post("/v1/synthesize", json=req | {"wait_s": 0}).json()
        assert _finished(client, job["id"])["status"] == "succeeded"
        result = client.get(f"/v1/jobs/{job['id']}/result")
    assert json.loads(cli)["model"] == "grid-s1-arkit@builtin"
    assert inline.headers["X-Animeme-Model"] == "grid-s1-arkit@builtin"
    assert inline.content == cli
    assert result.status_code == 200 and result.content == cli


def test_options_that_the_model_cannot_honour_are_refused_before_any_line(lines, tmp_path,
                                                                          capsys) -> None:
    out = tmp_path / "batch"
    assert main(["synthesize", "--model", str(POINTS), "--audio-dir", str(lines), "-o", str(out),
                 "--channels", "visemes"]) == 2
    assert "`channels` 'visemes' needs a weights" in capsys.readouterr().err
    assert not out.exists()
    assert main(["synthesize", "--model", str(ARKIT), "--audio-dir", str(lines), "-o", str(out),
                 "--frames", "basis"]) == 2
    assert "`frames`" in capsys.readouterr().err
    assert not out.exists()


def _client(tmp_path: Path):
    from fastapi.testclient import TestClient

    from service.app import create_app
    from service.settings import Settings

    settings = Settings(data_dir=tmp_path / "var", builtin_model_dir=MODELS,
                        allowed_hosts=["testserver"])
    return TestClient(create_app(settings, inprocess_workers=1))


def _finished(client, job_id: str) -> dict:
    for _ in range(1200):
        job = client.get(f"/v1/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed"):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} did not finish")


@needs_audio
def test_the_api_batch_equals_the_api_single_line(lines, tmp_path) -> None:
    """``POST /v1/synthesize/batch`` takes the avatar options and gives each line the bytes
    ``POST /v1/synthesize`` gives it alone."""
    import base64
    import io
    import zipfile

    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as zf:
        for p in sorted(lines.iterdir()):
            zf.write(p, p.name)
    form = {"model": "grid-s1-arkit", "channels": "both", "seed": "5", "intensity": "0.8"}
    with _client(tmp_path) as client:
        r = client.post("/v1/synthesize/batch", data=form,
                        files={"file": ("lines.zip", buf.getvalue(), "application/zip")})
        assert r.status_code == 202, r.text
        assert _finished(client, r.json()["id"])["status"] == "succeeded"
        result = zipfile.ZipFile(io.BytesIO(client.get(f"/v1/jobs/{r.json()['id']}/result").content))
        alone = client.post("/v1/synthesize", json={
            "audio": base64.b64encode((lines / "a.wav").read_bytes()).decode(),
            "transcript": LINES["a"], "model": "grid-s1-arkit", "channels": "both", "seed": 5,
            "intensity": 0.8})
        refused = client.post("/v1/synthesize/batch", data={"model": "grid-s1", "blinks": "true"},
                              files={"file": ("lines.zip", buf.getvalue(), "application/zip")})
    assert alone.status_code == 200, alone.text
    assert result.read("a.json") == alone.content
    assert refused.status_code == 422 and "`blinks`" in refused.text
