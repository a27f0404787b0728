"""The CLI end to end on the SYNTHETIC virtual speaker (issue 2's must-show)."""

import json

import numpy as np
import pytest

from animeme_cli.main import main


def test_build_evaluate_synthesize_info(tmp_path, capsys):
    assert main(["synthetic-corpus", "-o", str(tmp_path / "TRAIN"), "--utterances", "150", "--seed", "1"]) == 0
    assert main(["synthetic-corpus", "-o", str(tmp_path / "TEST"), "--utterances", "25", "--seed", "2"]) == 0
    assert main(["build", str(tmp_path / "TRAIN"), "-o", str(tmp_path / "M.h5")]) == 0
    capsys.readouterr()
    assert main(["evaluate", "--model", str(tmp_path / "M.h5"), "--corpus", str(tmp_path / "TEST"),
                 "--json", "--plot", str(tmp_path / "fig.png")]) == 0
    out = json.loads(capsys.readouterr().out)
    f = out["methods"]
    assert out["n_utterances"] == 25
    assert f["cstv"]["lve_mm"] < f["citv"]["lve_mm"] < f["flat"]["lve_mm"]
    assert f["cstv"]["lve_mm"] < f["dominance"]["lve_mm"]
    assert (tmp_path / "fig.png").stat().st_size > 10_000
    p = tmp_path / "p.json"
    p.write_text(json.dumps({"phonemes": [{"phoneme": "B", "start": 0.0, "end": 0.08},
                                          {"phoneme": "AA1", "start": 0.08, "end": 0.3}]}))
    assert main(["synthesize", "--model", str(tmp_path / "M.h5"), "--phonemes", str(p), "--fps", "60",
                 "-o", str(tmp_path / "out.json")]) == 0
    doc = json.loads((tmp_path / "out.json").read_text())
    assert set(doc) >= {"model", "method", "fps", "duration", "channels", "frames", "phonemes"}
    assert np.array(doc["frames"]).shape == (18, 72)
    assert [s["phoneme"] for s in doc["phonemes"]] == ["B", "AA"]
    assert main(["info", str(tmp_path / "M.h5")]) == 0
    assert "triphones" in capsys.readouterr().out


def test_errors_are_one_line_exit_2(tmp_path, capsys):
    p = tmp_path / "p.json"
    p.write_text('{"phonemes": [{"phoneme": "QQ", "start": 0, "end": 0.1}]}')
    assert main(["synthesize", "--model", str(tmp_path / "none.h5"), "--phonemes", str(p)]) == 2
    err = capsys.readouterr().err
    assert "animeme: error:" in err and "none.h5" in err


def test_frame_option_wants_a_points_model_with_a_frame(tmp_path, capsys, synthetic_model_path):
    from model_store.registry import BUILTIN_DIR

    for model, why in ((BUILTIN_DIR / "grid-s1-arkit.h5", "a weights model"),
                       (synthetic_model_path, "its corpus named none")):
        assert main(["ingest-video", str(tmp_path), "-o", str(tmp_path / "C"), "--frame", str(model)]) == 2
        err = capsys.readouterr().err
        assert "`--frame`" in err and "has no face frame" in err and why in err
    assert not (tmp_path / "C").exists()
def test_synthesize_avatar_flags(tmp_path, capsys, synthetic_face_model):
    import csv
    import json

    from animeme.visemes import OCULUS_VISEMES
    from model_store.format import save_model

    model = save_model(synthetic_face_model, tmp_path / "face.h5")
    p = tmp_path / "p.json"
    p.write_text(json.dumps({"phonemes": [{"phoneme": "SIL", "start": 0, "end": 0.3},
                                          {"phoneme": "AA", "start": 0.3, "end": 2.5},
                                          {"phoneme": "SIL", "start": 2.5, "end": 5.0}]}))
    out = tmp_path / "v.csv"
    assert main(["synthesize", "--model", str(model), "--phonemes", str(p), "--channels", "visemes",
                 "--intensity", "0.5", "-o", str(out)]) == 0
    rows = list(csv.reader(out.read_text().splitlines()))
    assert rows[0] == ["time", *OCULUS_VISEMES]
    docs = []
    for k, flags in enumerate((["--seed", "5"], ["--seed", "5"], ["--no-blinks"])):
        doc = tmp_path / f"c{k}.json"
        assert main(["synthesize", "--model", str(model), "--phonemes", str(p), "-o", str(doc), *flags]) == 0
        docs.append(json.loads(doc.read_text()))
    assert docs[0]["drive"]["blinks"] and docs[0]["frames"] == docs[1]["frames"]   # seeded
    assert docs[2]["drive"]["blinks"] == []
    assert main(["synthesize", "--model", str(model), "--phonemes", str(p), "--intensity", "3"]) == 2
    assert "`intensity`" in capsys.readouterr().err
    assert main(["info", str(model)]) == 0
    info = capsys.readouterr().out
    assert "speech channels: 8 of 12" in info
    assert "eyeLookDownLeft: rest" in info and "upper face: rest" in info
    assert "blinks:" in info and "/min" in info


def test_synthesize_from_phonemes_imports_only_its_path(tmp_path):
    """Cold start: ``animeme synthesize --phonemes`` loads the synthesis, the avatar layer,
    the render and the model format, not the text, timing-file and audio readers, the
    corpus reader, the queue or the web stack."""
    import subprocess
    import sys

    (tmp_path / "p.json").write_text(json.dumps({"phonemes": [
        {"phoneme": "SIL", "start": 0.0, "end": 0.1}, {"phoneme": "M", "start": 0.1, "end": 0.2},
        {"phoneme": "SIL", "start": 0.2, "end": 0.3}]}))
    code = (f"import sys; from animeme_cli.main import main; main(['synthesize', '--phonemes', "
            f"{str(tmp_path / 'p.json')!r}, '-o', {str(tmp_path / 'o.json')!r}]); "
            "print(' '.join(sorted(sys.modules)))")
    loaded = set(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                check=True).stdout.split())
    assert {"animeme.synthesis", "animeme.drive", "animeme_formats.pipeline",
            "animeme_formats.outputs", "model_store.format"} <= loaded
    unwanted = {"animeme_formats.text", "animeme_formats.timings", "animeme_formats.audio",
                "animeme_formats.espeak", "animeme_formats.batch", "model_store.corpus",
                "worker", "service", "fastapi", "pydantic", "huey", "tqdm", "matplotlib"}
    assert not unwanted & loaded, unwanted & loaded
    assert json.loads((tmp_path / "o.json").read_text())["model"].endswith("@builtin")
