"""Issue 22: what GRID's grammar hides. The duration term and the phonetic prior recover effects
planted in hand-made occurrences (and find none where none was planted); the free-English
protocol's figures come from captured truth and a model-free rule, never from the model scored.
Expected values are worked out here, never by the code under test."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.duration import fit_duration
from animeme.prior import SPEECH, features, regress, with_prior_phones
from animeme.tables import Occurrences


def _occurrences(effect: float, seed: int = 0) -> Occurrences:
    """AA and IY in four contexts each, 30 occurrences per context, of random durations; every
    coefficient of AA's dimension 0 is ``effect * log(d)`` plus its context's offset plus noise
    (IY: no duration effect at all)."""
    rng = np.random.default_rng(seed)
    phone, prev, nxt, coef, dur = [], [], [], [], []
    for ph in ("AA", "IY"):
        for c, (a, b) in enumerate((("B", "T"), ("M", "S"), ("K", "D"), ("SIL", "N"))):
            for _ in range(30):
                d = float(rng.uniform(0.04, 0.3))
                x = np.zeros((6, 2))
                x[0, 0] = 0.3 * c + (effect * np.log(d) if ph == "AA" else 0.0) + 0.01 * rng.normal()
                x[1, 1] = 0.01 * rng.normal()
                phone.append(ph), prev.append(a), nxt.append(b), coef.append(x), dur.append(d)
    n = len(phone)
    return Occurrences(phone, prev, nxt, np.array(coef), np.zeros((n, 2)), np.array(dur), np.zeros(n, int))


def test_a_planted_duration_effect_is_recovered_and_none_is_found_where_none_was() -> None:
    t = fit_duration(_occurrences(effect=0.2), ridge=0.0)
    aa, iy = t.index()["AA"], t.index()["IY"]
    assert t.slope[aa, 0, 0] == pytest.approx(0.2, abs=0.01)       # the planted slope
    assert abs(t.slope[iy, 0, 0]) < 0.01                            # IY has none
    assert np.abs(t.slope[aa, 1:]).max() < 0.01                     # nor do the other coefficients
    # the context offsets (0.3 per context) never enter: the slope is fitted within triphones
    none = fit_duration(_occurrences(effect=0.0), ridge=0.0)
    assert np.abs(none.slope).max() < 0.01
    assert t.mean[aa] == pytest.approx(np.mean(np.log(_occurrences(0.2).duration[:120])))


def test_the_phonetic_prior_recovers_a_linear_feature_map_for_a_phone_it_never_saw() -> None:
    """Statistics planted as a linear function of the features are predicted for a phone left
    out of the fit (ER from the others)."""
    B0 = np.random.default_rng(1).normal(size=(features("AA").size, 3))
    keys = [p for p in SPEECH if p != "ER"]
    values = np.array([features(p) @ B0 for p in keys])
    predict = regress(keys, values, np.full(len(keys), 50), ridge=0.0)
    np.testing.assert_allclose(predict(["ER"])[0], features("ER") @ B0, atol=1e-8)


def test_prior_rows_give_a_missing_phone_its_own_target(synthetic_train) -> None:
    from animeme.assemble import build_untuned

    ids = [u.id for u in synthetic_train.utterances if all(p[0] != "Y" for p in u.phones)][:80]
    inv = build_untuned(synthetic_train.subset(ids), name="no-y").inventories["phones"]
    missing = [p for p in SPEECH if p not in inv.phone.index()]
    assert "Y" in missing
    out = with_prior_phones(inv)
    assert set(missing) <= set(out.phone.keys) and set(missing) <= set(out.flat.keys)
    assert list(out.phone.keys) == sorted(out.phone.keys)
    for p in inv.phone.keys:                       # the phones it has keep their rows
        np.testing.assert_array_equal(out.phone.coef[out.phone.index()[p]], inv.phone.coef[inv.phone.index()[p]])
    assert all(out.phone.count[out.phone.index()[p]] == 0 for p in missing)


def _utterance(phones, fps=100.0, X=None, channels=("jawOpen", "mouthFunnel")):
    from animeme.corpus import Utterance
    n = int(round(phones[-1][2] * fps))
    return Utterance("u", fps, X if X is not None else np.zeros((n, len(channels))), phones)


def test_the_vowel_rule_opens_on_vowels_by_their_openness_and_length() -> None:
    from animeme.speech_r import speech_mask, vowel_rule

    u = _utterance([("SIL", 0.0, 0.2), ("AA", 0.2, 0.44), ("T", 0.44, 0.6), ("IY", 0.6, 0.84),
                    ("S", 0.84, 1.0), ("AA", 1.0, 1.06), ("SIL", 1.06, 1.3)])
    y = vowel_rule(u)
    t = np.arange(u.n_frames) / u.fps
    peak = lambda a, b: y[(t >= a) & (t < b)].max()                  # noqa: E731
    assert peak(0.2, 0.44) == pytest.approx(1.0, abs=0.01)            # AA, long: full openness
    assert peak(0.6, 0.84) == pytest.approx(0.3, abs=0.01)            # IY: 0.3
    assert peak(1.0, 1.06) == pytest.approx(0.5, abs=0.08)            # AA of 60 ms: half, smoothed
    assert y[(t > 0.5) & (t < 0.55)].max() < 0.01                     # consonants 0
    m = speech_mask(u)
    assert not m[t < 0.2].any() and m[(t >= 0.2) & (t < 1.06)].all() and not m[t >= 1.06].any()


def test_speech_correlations_are_read_off_captured_truth(synthetic_weights_model) -> None:
    """A corpus whose captured jawOpen is the rule's curve scores the rule r = 1; one whose
    channels are the model's own cstv curves scores cstv r = 1 on jaw and mouth, flat below 1;
    shifting the truth off the phones lowers them."""
    from animeme.corpus import Corpus
    from animeme.speech_r import speech_correlations, vowel_rule
    from animeme.synthesis import synthesize

    m = synthetic_weights_model
    phones = [("SIL", 0.0, 0.2), ("B", 0.2, 0.28), ("AA", 0.28, 0.5), ("M", 0.5, 0.58),
              ("IY", 0.58, 0.75), ("SIL", 0.75, 1.0)]
    u = _utterance(phones, fps=50.0, channels=m.channels)
    jaw = list(m.channels).index("jawOpen")
    X = synthesize(m, phones, fps=50.0, n_frames=u.n_frames).values.astype(np.float64)
    own = Corpus("weights", list(m.channels), [type(u)("a", 50.0, X, phones)])
    res = speech_correlations(m, own)
    assert res["jaw"]["cstv"] == pytest.approx(1.0) and res["mouth"]["cstv"] == pytest.approx(1.0)
    assert res["jaw"]["flat"] < 0.999
    X2 = X.copy()
    X2[:, jaw] = vowel_rule(u)
    ruled = speech_correlations(m, Corpus("weights", list(m.channels), [type(u)("b", 50.0, X2, phones)]))
    assert ruled["jaw"]["rule"] == pytest.approx(1.0)
    X3 = np.roll(X, 6, axis=0)                                          # 120 ms late
    late = speech_correlations(m, Corpus("weights", list(m.channels), [type(u)("c", 50.0, X3, phones)]))
    assert late["jaw"]["cstv"] < 0.9


def test_report_free_english_rewrites_only_its_section(synthetic_weights_model, tmp_path) -> None:
    import json

    from animeme_cli.main import main
    from model_store.corpus import write_corpus
    from model_store.format import save_model
    from model_store.synthetic import synthetic_corpus

    model = save_model(synthetic_weights_model, tmp_path / "w.h5")
    corpus = tmp_path / "held"
    write_corpus(corpus, synthetic_corpus(6, seed=99, kind="weights"))
    page = tmp_path / "evaluation.md"
    page.write_text("# Evaluation\n\nkept above\n")
    argv = ["report-free-english", "--pair", f"synthetic={model}={corpus}", "--plot", "synthetic",
            "-o", str(page)]
    assert main(argv) == 0 and main(argv) == 0                 # twice: one section, replaced
    text = page.read_text()
    assert text.startswith("# Evaluation\n\nkept above\n") and text.count("free-english:begin") == 1
    assert "| synthetic |" in text and (tmp_path / "figures" / "free-english-jaw.png").stat().st_size > 1000
    data = json.loads((tmp_path / "evaluation-free-english.json").read_text())
    assert data["synthetic"]["n_utterances"] == 6 and -1 <= data["synthetic"]["jaw"]["cstv"] <= 1
    # `animeme report` rewrites the page above KEEP and keeps the section once, wherever it was
    from animeme_formats.report import KEEP, write_report
    from model_store.corpus import load_corpus
    section = text[text.index("<!-- free-english:begin"):]
    page.write_text(f"# Evaluation\n\n{KEEP}\n\nby hand\n\n{section}")
    write_report([(synthetic_weights_model, load_corpus(corpus))], tmp_path)
    again = page.read_text()
    assert again.count("free-english:begin") == 1 and "by hand" in again and "# Held-out evaluation" in again


def _jaw_on(corpus_or_curves, utts, phone: str) -> float:
    """Mean jawOpen over the frames of ``phone`` in ``utts`` (curves: one (T,) array per utterance)."""
    vals = []
    for u, y in zip(utts, corpus_or_curves):
        t = np.arange(u.n_frames) / u.fps
        for p, s, e in u.phones:
            if p == phone:
                vals.append(y[(t >= s) & (t < e)])
    return float(np.concatenate(vals).mean())


def test_a_planted_stress_effect_is_recovered_by_the_build_and_none_is_found_where_none_was() -> None:
    """Lexical stress as the reduced vowels (``animeme.phones.REDUCED``): a virtual speaker whose
    schwas (AX of "seven", "apple") open the jaw 30 % of their full AH, and one whose schwas are
    named AX but move as AH. The built model's AX follows the captured truth of unseen
    utterances in both: reduced where it was planted, as open as AH where it was not."""
    from animeme.assemble import build_untuned
    from animeme.synthesis import synthesize
    from model_store.synthetic import synthetic_corpus

    got = {}
    for reduced in (0.3, 1.0):
        model = build_untuned(synthetic_corpus(150, seed=21, kind="weights", reduced=reduced), name="stress")
        test = synthetic_corpus(60, seed=22, kind="weights", reduced=reduced)
        utts = [u for u in test.utterances if any(p[0] == "AX" for p in u.phones)]
        j = list(model.channels).index("jawOpen")
        truth = _jaw_on([u.X[:, 0] for u in utts], utts, "AX")
        synth = _jaw_on([synthesize(model, u.phones, fps=u.fps, n_frames=u.n_frames).values[:, j]
                         for u in utts], utts, "AX")
        assert "AX" in model.phones
        assert synth == pytest.approx(truth, rel=0.2)               # the model's AX follows the face
        got[reduced] = (truth, synth)
    (t_planted, s_planted), (t_absent, s_absent) = got[0.3], got[1.0]
    assert t_planted < 0.6 * t_absent                               # the plant shows in the truth
    assert s_planted < 0.6 * s_absent                               # and the build learned it
