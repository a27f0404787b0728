"""Context classes (issue 11): the class levels' keys and tables, the level order a model's
``contexts`` names, their storage, the unseen-words split and the per-context scoring.

Expected keys and counts are written out by hand or counted here from the occurrences; the
synthesised curves are checked against the stored coefficients evaluated with numpy's own
polynomial evaluation, never against the synthesis code.
"""

from __future__ import annotations

import dataclasses
import json
from types import MappingProxyType

import h5py
import numpy as np
import pytest

from animeme.animemes import CLASS_LEVELS, context_keys, CONTEXTS, fallback, LEVELS
from animeme.errors import InvalidInput
from animeme.params import Params
from animeme.phones import PHONE_CLASS, PHONES
from animeme.segments import Segment
from animeme.synthesis import synthesize


def test_every_phone_has_one_class_and_the_keys_name_the_neighbours_classes() -> None:
    assert set(PHONE_CLASS) == set(PHONES)
    keys = context_keys("M", "AA", "SH")
    assert keys == {"triphone": "M-AA+SH", "class-triphone": "bilabial-AA+postalveolar",
                    "biphone": "M-AA", "right-biphone": "AA+SH", "class-biphone": "bilabial-AA",
                    "class-right": "AA+postalveolar", "additive": "AA", "phone": "AA"}
    assert context_keys("B", "UW", "SIL")["class-triphone"] == "bilabial-UW+sil"


def test_every_context_order_runs_from_specific_to_phone_in_levels_order() -> None:
    for name, order in CONTEXTS.items():
        assert order[0] == "triphone" and order[-1] == "phone", name
        assert list(order) == sorted(order, key=LEVELS.index), name
    assert CONTEXTS["paper"] == ("triphone", "biphone", "phone")
    with pytest.raises(InvalidInput, match="contexts"):
        Params(contexts="trees")
    assert Params.from_dict({}).contexts == "paper"          # a file without the field


def test_class_tables_pool_the_occurrences_of_alike_neighbours(classes_model, synthetic_train) -> None:
    inv = classes_model.inventories["phones"]
    assert set(inv.classes) == set(CLASS_LEVELS)
    # count the class triphones of the training phones by hand
    counts: dict[str, int] = {}
    for u in synthetic_train.utterances:
        names = ["SIL"] + [p[0] for p in u.phones] + ["SIL"]
        for a, b, c in zip(names, names[1:], names[2:]):
            k = f"{PHONE_CLASS[a]}-{b}+{PHONE_CLASS[c]}"
            counts[k] = counts.get(k, 0) + 1
    table = inv.classes["class-triphone"]
    assert dict(zip(table.keys, table.count.tolist())) == counts
    # a viseme inventory has no classes (its labels have none)
    assert classes_model.inventories["visemes:polly"].classes is None


def _exact(model, contexts):
    p = model.params.replace(lam={"cstv": 0.0}, closure_weight=0.0, av_lead_s=0.0, contexts=contexts)
    return model.with_params(p)


def _unseen_triphone_with_class_row(inv):
    """(prev, ph, next) whose triphone and left biphone the model never saw but whose class
    triphone it saw at least twice."""
    tri, bi, ctri = inv.triphone.index(), inv.biphone.index(), inv.classes["class-triphone"]
    members: dict[str, list[str]] = {}
    for p, c in PHONE_CLASS.items():
        if p in inv.phone.index() and p not in ("SIL", "SP"):
            members.setdefault(c, []).append(p)
    for key, count in zip(ctri.keys, ctri.count):
        if count < 2:
            continue
        cp, rest = key.split("-")
        ph, cn = rest.split("+")
        for a in members.get(cp, []):
            for c in members.get(cn, []):
                if f"{a}-{ph}+{c}" not in tri and f"{a}-{ph}" not in bi:
                    return a, ph, c, key
    raise AssertionError("no unseen context with a class triphone in the virtual speaker")


def test_synthesis_uses_the_class_triphone_where_the_triphone_is_unseen(classes_model) -> None:
    inv = classes_model.inventories["phones"]
    a, b, c, key = _unseen_triphone_with_class_row(inv)
    segs = [Segment(p, 0.5 * i, 0.5 * (i + 1)) for i, p in enumerate([a, b, c])]
    paper = synthesize(_exact(classes_model, "paper"), segs, fps=60)
    assert paper.segments[1]["context"] == "phone"          # the paper falls to the bare phone
    m = _exact(classes_model, "classes")
    r = synthesize(m, segs, fps=60)
    assert r.segments[1]["context"] == "class-triphone"
    sel = np.flatnonzero((r.times > 0.55) & (r.times < 0.95))
    tau = (r.times[sel] - 0.5) / 0.5
    coef = inv.classes["class-triphone"].coef[inv.classes["class-triphone"].index()[key]]
    mu = np.stack([np.polynomial.polynomial.polyval(tau, coef[:, d]) for d in range(coef.shape[1])], axis=1)
    np.testing.assert_allclose(r.weights[sel], np.clip(mu, m.lower, m.upper), atol=1e-6)


def test_fallback_reaches_the_class_levels_only_when_asked() -> None:
    from animeme.tables import GRID, Level, N_COEF

    def level(keys, counts):
        return Level(tuple(keys), np.array(counts), np.zeros((len(keys), N_COEF, 1)), np.zeros((len(keys), GRID, 1)))

    tables = {"triphone": level(["X-B+Y"], [5]), "class-triphone": level(["front-B+open"], [3]),
              "class-right": level(["B+open"], [2]), "phone": level(["B"], [1])}
    keys = context_keys("IY", "B", "AA")
    assert fallback(tables, keys, 2, CONTEXTS["paper"]) == ("phone", 0)
    assert fallback(tables, keys, 2, CONTEXTS["classes"]) == ("class-triphone", 0)
    assert fallback(tables, keys, 4, CONTEXTS["classes"]) == ("phone", 0)
    assert fallback(tables, context_keys("SIL", "B", "AA"), 2, CONTEXTS["classes"]) == ("class-right", 0)


def test_class_levels_are_saved_and_a_file_without_them_still_loads(classes_model, tmp_path) -> None:
    from model_store.format import load_model, save_model

    m = classes_model.with_params(classes_model.params.replace(contexts="classes+right"))
    path = save_model(m, tmp_path / "m.h5")
    back = load_model(path)
    assert back.params.contexts == "classes+right"
    for lv in CLASS_LEVELS:
        a, b = m.inventories["phones"].classes[lv], back.inventories["phones"].classes[lv]
        assert a.keys == b.keys and np.array_equal(a.count, b.count)
        np.testing.assert_allclose(a.coef, b.coef, rtol=1e-6, atol=1e-6)
    # an older file: no class groups, no `contexts` parameter
    with h5py.File(path, "a") as f:
        for grp in ("ctri", "rbi", "cbi", "crt"):
            del f[f"inventories/phones/{grp}"]
        params = json.loads(f.attrs["params"])
        params.pop("contexts")
        f.attrs["params"] = json.dumps(params)
    old = load_model(path)
    assert old.inventories["phones"].classes is None and old.params.contexts == "paper"
    segs = [Segment("B", 0.0, 0.2), Segment("AA", 0.2, 0.5)]
    assert synthesize(old, segs).segments[1]["context"] in ("triphone", "biphone", "phone")


def test_shrinkage_pulls_class_rows_toward_their_parents(classes_model) -> None:
    from animeme.animemes import shrink_inventory

    inv = classes_model.inventories["phones"]
    big = shrink_inventory(inv, 1e9)                   # kappa >> n: every row becomes its parent's
    cbi, phone = big.classes["class-biphone"], inv.phone
    k = cbi.keys[0]
    np.testing.assert_allclose(cbi.coef[0], phone.coef[phone.index()[k.split("-", 1)[1]]], atol=1e-6)
    ctri = big.classes["class-triphone"]
    k = ctri.keys[0]
    np.testing.assert_allclose(ctri.coef[0], cbi.coef[cbi.index()[k.split("+", 1)[0]]], atol=1e-6)
    assert np.array_equal(ctri.count, inv.classes["class-triphone"].count)   # raw counts kept


def test_words_split_holds_out_every_utterance_with_a_word(corpus_dir, tmp_path) -> None:
    from model_store.corpus import read_manifest, read_split, words_split

    utts = read_manifest(corpus_dir)["utterances"]
    word = utts[0]["transcript"].split()[0]
    doc = words_split(corpus_dir, [word.upper()])
    assert doc["words"] == [word.lower()]
    by_id = {u["id"]: u["transcript"].split() for u in utts}
    assert doc["heldout"] and all(word in by_id[i] for i in doc["heldout"])
    assert doc["train"] and not any(word in by_id[i] for i in doc["train"])
    assert sorted(doc["train"] + doc["heldout"]) == sorted(by_id)
    (tmp_path / "s.json").write_text(json.dumps(doc))
    assert read_split(tmp_path / "s.json") == (doc["train"], doc["heldout"])
    with pytest.raises(InvalidInput, match="words"):
        words_split(corpus_dir, ["no-such-word"])


def test_context_scoring_groups_every_phone_frame_once(classes_model, synthetic_train,
                                                       synthetic_test) -> None:
    """Per level the frames add up to the utterance's phone frames; an utterance of the
    training corpus has no unseen triphone; the per-level errors, weighted by their frames,
    are the utterance's LVE (one utterance: its mean per-frame largest lip error)."""
    from animeme.evaluate import UNSEEN, evaluate_contexts

    m = classes_model.with_params(classes_model.params.replace(contexts="classes+right"))
    one = synthetic_test.subset(synthetic_test.ids[:1])
    u = one.utterances[0]
    res = evaluate_contexts({"cstv": (m, "cstv"), "flat": (m, "flat")}, one, ["cstv"])
    level_groups = {g: d for g, d in res["groups"].items() if g.startswith("cstv: ")}
    t = np.arange(u.n_frames) / u.fps
    covered = sum(int(((t >= s) & (t < e)).sum()) for _, s, e in u.phones)
    assert sum(d["frames"] for d in level_groups.values()) == covered == u.n_frames
    for k in ("cstv", "flat"):
        pooled = sum(d["error"][k] * d["frames"] for d in level_groups.values()) / covered
        assert pooled == pytest.approx(res["systems"][k]["lve_mm"], rel=1e-9)
    assert sum(v["phones"] for v in res["levels"]["cstv"].values()) == len(u.phones)
    trained = synthetic_train.subset(synthetic_train.ids[:3])      # utterances the model saw
    seen = evaluate_contexts({"cstv": (m, "cstv")}, trained, ["cstv"], allow_train=True)
    assert UNSEEN not in seen["groups"] and seen["groups"]


def test_report_contexts_rewrites_only_its_section(synthetic_model, synthetic_model_path,
                                                   synthetic_test, tmp_path, capsys) -> None:
    """``animeme report-contexts`` (the command that regenerates docs/evaluation.md's section):
    the rest of the page stays, a second run replaces the section instead of adding one, and
    the free-text shares cover every spoken phone."""
    from animeme_cli.main import main
    from animeme_formats.report import SECTION_BEGIN, SECTION_END
    from model_store.corpus import write_corpus, words_split

    held = tmp_path / "held"
    write_corpus(held, synthetic_test.subset(synthetic_test.ids[:4]))
    split = tmp_path / "split.json"
    split.write_text(json.dumps(words_split(held, [synthetic_test.utterances[0].transcript.split()[0]])))
    text = tmp_path / "free.txt"
    text.write_text("# a comment\nThe birch canoe slid on the smooth planks.\n\nGlue the sheet to the dark blue background.\n")
    page = tmp_path / "evaluation.md"
    page.write_text("# Held-out evaluation\n\nthe standard report\n")
    argv = ["report-contexts", "--model", str(synthetic_model_path), "--heldout", str(held), "--split",
            str(split), "--free-text", str(text), "--free-text-model", str(synthetic_model_path),
            "--standard", f"{synthetic_model_path}={held}", "-o", str(page)]
    assert main(argv) == 0
    assert main(argv) == 0
    out = page.read_text()
    assert out.startswith("# Held-out evaluation\n\nthe standard report\n")
    assert out.count(SECTION_BEGIN) == 1 and out.count(SECTION_END) == 1
    assert "| unseen-triphone |" in out and "Targets of issue 11" in out and "Standard held-out split" in out
    data = json.loads((tmp_path / "evaluation-contexts.json").read_text())
    free = data["free_text"]["paper"]
    assert free["sentences"] == 2
    assert sum(v["phones"] for v in free["levels"].values()) == free["phones"] > 20
    assert set(data["unseen_words"]["systems"]) == {"cstv", "cstv, paper contexts", "citv", "flat", "dominance"}
    assert set(data["standard"]["systems"]) == {"cstv", "cstv, paper contexts", "flat"}
    assert main(argv[:-4] + ["--standard", "no-equals-sign", "-o", str(page)]) == 2


def test_the_committed_unseen_words_split_follows_its_rule(repo, shared) -> None:
    """model_store/models/grid-s1-unseen-split.json holds out exactly the GRID s1 utterances
    with one of its words (from the shared manifest's transcripts), 100+ of them."""
    import csv

    doc = json.loads((repo / "model_store/models/grid-s1-unseen-split.json").read_text())
    rows = list(csv.DictReader((shared / "corpora/grid-s1/manifest.csv").read_text().splitlines()))
    held = sorted(r["id"] for r in rows if set(r["transcript"].split()) & set(doc["words"]))
    assert doc["heldout"] == held and len(held) >= 100
    assert sorted(doc["train"]) == sorted(set(r["id"] for r in rows) - set(held))
