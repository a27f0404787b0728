"""``animeme synthesize --audio FILE [--transcript ...]`` and ``--audio-dir DIR -o OUTDIR``."""

from __future__ import annotations

import json

import pytest

from animeme_cli.main import main
from tests.audio.conftest import encode, wav

pytestmark = pytest.mark.capture


def test_audio_with_transcript_file(clip, synthetic_model_path, tmp_path, capsys):
    line = tmp_path / "line.ogg"
    line.write_bytes(encode(clip[2], 16000, "ogg"))
    (tmp_path / "line.txt").write_text(clip[3] + "\n")
    out = tmp_path / "out.json"
    rc = main(["synthesize", "--model", str(synthetic_model_path), "--audio", str(line),
               "--transcript-file", str(tmp_path / "line.txt"), "-o", str(out)])
    assert rc == 0
    doc = json.loads(out.read_text())
    assert [w["word"] for w in doc["audio_input"]["words"]] == clip[3].split()
    assert "aligned, confidence" in capsys.readouterr().err


def test_transcript_without_audio_is_refused(synthetic_model_path, capsys):
    rc = main(["synthesize", "--model", str(synthetic_model_path), "--text", "hi",
               "--transcript", "hi"])
    assert rc == 2 and "go with --audio" in capsys.readouterr().err


def test_audio_dir_gives_one_result_per_line_and_reports_the_broken_one(
        clip, synthetic_model_path, tmp_path, capsys):
    lines = tmp_path / "lines"
    (lines / "scene2").mkdir(parents=True)
    (lines / "a.wav").write_bytes(wav(clip[2]))
    (lines / "a.txt").write_text(clip[3])
    (lines / "scene2" / "b.flac").write_bytes(encode(clip[2], 16000, "flac"))
    (lines / "broken.wav").write_bytes(b"RIFF\x00\x00WAVE-truncated")
    out = tmp_path / "out"
    rc = main(["synthesize", "--model", str(synthetic_model_path), "--audio-dir", str(lines),
               "-o", str(out), "--format", "csv"])
    assert rc == 1                                   # one line failed; the others are written
    assert (out / "a.csv").is_file() and (out / "scene2" / "b.csv").is_file()
    assert not (out / "broken.csv").exists()
    report = json.loads((out / "report.json").read_text())
    assert (report["lines"], report["succeeded"], report["failed"]) == (3, 2, 1)
    bad = next(i for i in report["items"] if i["line"] == "broken")
    assert bad["error"]["type"] == "UndecodableAudio"
    assert "broken: UndecodableAudio" in capsys.readouterr().err
