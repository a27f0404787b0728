"""``animeme ingest-arkit``: Live Link Face CSV + MFA TextGrid / phoneme JSON, files built here."""

from __future__ import annotations

import json

import numpy as np
import pytest

from animeme_cli.main import main
from animeme.errors import CaptureError
from animeme.arkit import ARKIT_NAMES
from model_store.capture.livelink import infer_fps, load_take, parse_timecode, read_livelink_csv

pytest.importorskip("praatio")

EXTRA = "HeadYaw HeadPitch HeadRoll LeftEyeYaw LeftEyePitch LeftEyeRoll RightEyeYaw RightEyePitch RightEyeRoll"


def jaw(t):
    return 0.5 + 0.4 * np.sin(2 * np.pi * 1.5 * t)


def write_csv(path, n=90, fps=60, start="16:04:21:13", drop=(), dup=(), names=ARKIT_NAMES):
    h, m, s, f = (int(x) for x in start.split(":"))
    header = ["Timecode", "BlendShapeCount", *[x[0].upper() + x[1:] for x in names], *EXTRA.split()]
    lines = [",".join(header)]
    for k in range(n):
        if k in drop:
            continue
        frame = f + k
        sec = s + frame // fps
        tc = f"{h:02d}:{m:02d}:{sec:02d}:{frame % fps:02d}.{(k * 37) % 1000:03d}"
        t = (k + (k * 37) % 1000 / 1000) / fps      # the sample's true time, sub-frame included
        vals = [jaw(t) if nm == "jawOpen" else (0.02 * j) % 1.0 for j, nm in enumerate(names)]
        row = [tc, str(len(names)), *[f"{v:.6f}" for v in vals], *["0.01"] * 9]
        lines.append(",".join(row))
        if k in dup:
            lines.append(",".join(row))
    path.write_text("\n".join(lines) + "\n")


def write_mfa_textgrid(path, xmax, words, phones):
    """A TextGrid as Montreal Forced Aligner writes it (long format, empty intervals = silence)."""
    def tier(name, items):
        out = [f'        class = "IntervalTier"', f'        name = "{name}"', "        xmin = 0",
               f"        xmax = {xmax}", f"        intervals: size = {len(items)}"]
        for i, (s, e, lab) in enumerate(items, 1):
            out += [f"        intervals [{i}]:", f"            xmin = {s}", f"            xmax = {e}",
                    f'            text = "{lab}"']
        return out
    lines = ['File type = "ooTextFile"', 'Object class = "TextGrid"', "", "xmin = 0",
             f"xmax = {xmax}", "tiers? <exists>", "size = 2", "item []:", "    item [1]:",
             *tier("words", words), "    item [2]:", *tier("phones", phones)]
    path.write_text("\n".join(lines) + "\n")


WORDS = [(0, 0.2, ""), (0.2, 0.7, "hello"), (0.7, 1.0, "")]
PHONES = [(0, 0.2, ""), (0.2, 0.3, "HH"), (0.3, 0.4, "AH0"), (0.4, 0.5, "L"), (0.5, 0.7, "OW1"),
          (0.7, 1.0, "")]


def test_timecodes_and_frame_rate():
    assert parse_timecode("01:00:00:30.5", 60.0) == pytest.approx(3600 + 30.5 / 60)
    assert parse_timecode("00:00:02.250", 60.0) == pytest.approx(2.25)
    assert infer_fps(["00:00:00:58.1", "00:00:01:00.0"]) == 60.0
    assert infer_fps(["00:00:00:23.9"]) == 24.0
    with pytest.raises(CaptureError, match="timecode"):
        parse_timecode("yesterday", 60.0)


def test_csv_resampled_to_a_uniform_grid_despite_drops_and_repeats(tmp_path):
    p = tmp_path / "take.csv"
    write_csv(p, n=90, drop={10, 11}, dup={40})
    W, fps = read_livelink_csv(p)
    assert fps == 60.0 and W.shape == (90, 52)
    k = np.arange(90)
    # samples sit at their sub-frame times; the grid is k / 60 s; dropped frames interpolated
    np.testing.assert_allclose(W[:, ARKIT_NAMES.index("jawOpen")], jaw(k / 60), atol=0.02)
    assert W.min() >= 0 and W.max() <= 1


def test_missing_arkit_columns_are_named(tmp_path):
    p = tmp_path / "take.csv"
    write_csv(p, names=[n for n in ARKIT_NAMES if n not in ("jawOpen", "tongueOut")])
    with pytest.raises(CaptureError, match="missing ARKit columns: jawOpen tongueOut"):
        read_livelink_csv(p)


def test_take_with_mfa_textgrid(tmp_path):
    write_csv(tmp_path / "hello.csv", n=60)
    write_mfa_textgrid(tmp_path / "hello.TextGrid", 1.0, WORDS, PHONES)
    u = load_take(tmp_path / "hello.csv")
    assert u.fps == 60.0 and u.X.shape == (60, 52)
    assert [p for p, _, _ in u.phones] == ["SIL", "HH", "AX", "L", "OW", "SIL"]   # AH0: the schwa
    assert u.phones[-1][2] == pytest.approx(1.0) and u.words == [("hello", 0.2, 0.7)]
    assert u.transcript == "hello"


def test_ingest_arkit_cli_with_json_and_textgrid_and_a_bad_take(tmp_path):
    from model_store.corpus import load_corpus

    d = tmp_path / "takes"
    d.mkdir()
    write_csv(d / "a.csv", n=60)
    write_mfa_textgrid(d / "a.TextGrid", 1.0, WORDS, PHONES)
    write_csv(d / "b.csv", n=120, fps=60)
    (d / "b.json").write_text(json.dumps({"phonemes": [
        {"phoneme": "M", "start": 0.3, "end": 0.45}, {"phoneme": "AA1", "start": 0.45, "end": 0.9},
        {"phoneme": "sil", "start": 0.9, "end": 2.0}]}))
    write_csv(d / "c.csv", n=30)                       # no alignment beside it
    out = tmp_path / "corpus"
    assert main(["ingest-arkit", str(d), "-o", str(out)]) == 0
    c = load_corpus(out)
    assert c.kind == "weights" and c.channels == list(ARKIT_NAMES) and c.ids == ["a", "b"]
    b = c.utterances[1]
    assert [p for p, _, _ in b.phones] == ["SIL", "M", "AA", "SIL"] and b.phones[0][2] == 0.3
    assert b.phones[-1][2] == pytest.approx(b.n_frames / 60.0)
    r = json.loads((out / "ingest_report.json").read_text())
    assert r["ingested"] == 2 and "no alignment" in r["skipped_takes"]["c"]


def test_live_link_takes_build_an_arkit_model(tmp_path):
    """CSV + alignment -> corpus -> model: the weight model keeps the 52 ARKit channels."""
    from animeme.assemble import build_untuned
    from model_store.corpus import load_corpus

    rng = np.random.default_rng(0)
    d = tmp_path / "takes"
    d.mkdir()
    for i in range(8):
        write_csv(d / f"t{i}.csv", n=120)
        t, phones = 0.2, []
        while t < 1.8:
            dur = float(rng.uniform(0.06, 0.2))
            phones.append({"phoneme": str(rng.choice(["AA", "B", "M", "IY", "S"])), "start": t,
                           "end": min(t + dur, 1.8)})
            t += dur
        (d / f"t{i}.json").write_text(json.dumps({"phonemes": phones}))
    assert main(["ingest-arkit", str(d), "-o", str(tmp_path / "c")]) == 0
    model = build_untuned(load_corpus(tmp_path / "c"), name="takes")
    assert model.kind == "weights" and tuple(model.channels) == ARKIT_NAMES
