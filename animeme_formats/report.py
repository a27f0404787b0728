"""The held-out evaluation report (the Table 1 and Figure 1 analogues, the choices) and plots.

``write_report`` scores each (model, held-out corpus) pair with ``evaluate_model`` and
writes one Markdown page plus its figures; ``animeme report`` is the command.
"""

from __future__ import annotations

import datetime as _dt
import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from animeme_formats.free_english import BEGIN as FREE_BEGIN, END as FREE_END
from animeme.corpus import Corpus
from animeme.model import Model
from animeme.basis import fit_weights
from animeme.evaluate import evaluate_model, in_model_frame, model_basis
from animeme.synthesis import METHODS, synthesize
from animeme.visemes import looks_alike

PAPER = {"cstv": "1.15-1.53", "citv": "2.53-2.91", "flat": "6.24-6.96"}
PROTOTYPE = {  # METHOD.md's calibration table (a throwaway prototype on these clips)
    "cstv": (1.73, 65.9, 55.5, 2.02, 72), "citv": (1.98, 74.9, 67.9, 2.62, 19),
    "flat": (2.02, 76.5, 70.2, 2.73, 0), "dominance": (2.12, 80.8, 76.0, 2.96, 0),
}
TARGETS = {"gamma": 1.5, "lip_disp_error": 45.0, "lve_mm": 1.5, "closure_rate": 0.90}


def _fmt(v, pct=False, digits=2) -> str:
    if v is None:
        return "-"
    return f"{100 * v:.0f} %" if pct else f"{v:.{digits}f}"


def _points_table(res: dict) -> list[str]:
    lines = ["| method | gamma % | disp % | lip disp % | LVE mm | closure (< 1.5 mm) | paper Table 1 (in-corpus) | prototype (METHOD.md) |",
             "|---|---|---|---|---|---|---|---|"]
    rows = list(res["methods"].items()) + list(res.get("references", {}).items())
    for m, f in rows:
        proto = PROTOTYPE.get(m)
        ptxt = f"{proto[0]} / {proto[1]} / {proto[2]} / {proto[3]} / {proto[4]} %" if proto else "-"
        name = {"basis": "basis alone (floor)", "neutral": "neutral face"}.get(m, m)
        lines.append(f"| {name} | {_fmt(f['gamma'])} | {_fmt(f['disp_error'], digits=1)} | "
                     f"{_fmt(f['lip_disp_error'], digits=1)} | {_fmt(f['lve_mm'])} | "
                     f"{_fmt(f['closure_rate'], pct=True)} (n={f['closure_n']}) | {PAPER.get(m, '-')} | {ptxt} |")
    return lines


def _weights_table(res: dict) -> list[str]:
    lines = ["| method | RMSE, speech channels (weights 0-1) | RMSE, all channels |", "|---|---|---|"]
    rows = list(res["methods"].items()) + list(res.get("references", {}).items())
    for m, f in rows:
        name = {"basis": "channels themselves (floor)", "neutral": "rest pose"}.get(m, m)
        lines.append(f"| {name} | {_fmt(f.get('rmse_speech'), digits=4)} | {_fmt(f['rmse'], digits=4)} |")
    return lines


def _speech_channels(model: Model) -> list[str]:
    """The avatar layer of a weights model: which channels speech drives, and blinks."""
    av = model.avatar
    if model.kind != "weights" or av is None:
        return []
    names = [c for c, s in zip(model.channels, av.speech) if s]
    out = [f"- speech channels ({len(names)} of {len(model.channels)}; held-out R^2 >= "
           f"{av.threshold:g}, no eye or brow channel): {', '.join(names)}; every other channel "
           "is held at the speaker's rest (`animeme info` gives each channel's R^2)"]
    if av.blinks is not None:
        b = av.blinks
        out.append(f"- blinks measured on the capture: {b.n_blinks} in {b.seconds:.0f} s, "
                   f"{60 * b.rate_hz:.1f} per minute (range {60 * b.rate_lo:.1f}-{60 * b.rate_hi:.1f} over "
                   f"30 s windows), half-height width {1000 * b.dur_median_s:.0f} ms median, "
                   f"{100 * b.pause_share:.0f} % peak in pauses")
    return out


def _ordering(res: dict) -> list[str]:
    f = res["methods"]
    keys = ["gamma", "disp_error", "lip_disp_error", "lve_mm"] if res["kind"] == "points" else ["rmse_speech", "rmse"]
    out = []
    for k in keys:
        if all(m in f and f[m].get(k) is not None for m in ("cstv", "citv", "flat", "dominance")):
            ok = f["cstv"][k] < f["citv"][k] < f["flat"][k] and f["cstv"][k] < f["dominance"][k]
            out.append(f"- {k}: cstv < citv < flat and cstv < dominance: **{'yes' if ok else 'NO'}**")
            if k == "rmse_speech":
                ok = ok and f["flat"][k] < f["dominance"][k]
                out.append(f"- {k}: cstv < citv < flat < dominance: **{'yes' if ok else 'NO'}**")
    if res["kind"] == "points" and f.get("cstv", {}).get("closure_rate") is not None:
        c = f["cstv"]["closure_rate"]
        others = max(f[m]["closure_rate"] or 0 for m in f if m != "cstv")
        out.append(f"- closure: cstv {100 * c:.0f} % vs best other method {100 * others:.0f} %")
    return out


def _targets(res: dict) -> list[str]:
    f = res["methods"].get("cstv")
    if not f or res["kind"] != "points":
        return []
    out = ["| figure | cstv | target | met |", "|---|---|---|---|"]
    for k, t in TARGETS.items():
        v = f[k]
        met = v is not None and (v >= t if k == "closure_rate" else v <= t)
        shown = _fmt(v, pct=True) if k == "closure_rate" else _fmt(v)
        tt = f"{100 * t:.0f} %" if k == "closure_rate" else f"{t}"
        out.append(f"| {k} | {shown} | {'>=' if k == 'closure_rate' else '<='} {tt} | {'yes' if met else 'no'} |")
    return out


def _choices(model: Model) -> list[str]:
    p = model.params
    lam = ", ".join(f"{m} {v:.3g}" for m, v in p.lam.items())
    return [
        f"- basis: {model.n_basis} expressions"
        + (f" ({100 * float(np.sum(model.explained)):.1f} % of the variance)" if model.kind == "points" else ""),
        f"- lambda (per method): {lam}",
        f"- variance floor {p.var_floor} x each weight's variance; audio-visual lead {p.av_lead_s} s; "
        f"context shrinkage {p.shrink}; phone-length weight exponent {p.d_power}; "
        f"min context count {p.min_count}",
        f"- closure keypose weight {p.closure_weight} held +-{p.closure_hold_s} s (cstv only)",
        f"- context levels `contexts = {p.contexts}`"
        + (f" (additive ridge {p.additive_ridge}, blend {p.additive_blend} with the paper rule's"
           f" target, its variance x {p.additive_var})" if "additive" in p.contexts else ""),
        f"- a phone the corpus lacks: " + ("its row from the phonetic prior (`animeme.prior`)" if p.prior_phones
                                           else f"a stand-in; one that does not look alike gets variance x "
                                                f"{p.missing_var:g} (cstv), its neighbours' context `{p.missing_context}`")
        + f"; additive intercepts blended {p.prior_blend:g} toward the prior; duration term x {p.duration_gain:g}; "
        f"reduced vowels (AX, IX, AXR) {p.reduction:g} of the way to the neutral face",
        f"- dominance baseline: theta {p.dominance_theta}, c {p.dominance_c}",
        f"- training utterances {len(model.train_ids)}, frames {model.meta.get('train_frames')}, "
        f"basis fit residual RMS {model.meta.get('fit_residual_rms', float('nan')):.3f}",
    ]


def plot_figure1(model: Model, u: Utterance, methods: Sequence[str], path, dim: int = 0) -> None:
    """The paper's Figure 1 analogue: one basis weight over time, captured vs each method."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    W_true = fit_weights(u.X, model_basis(model))[0]
    t = np.arange(u.n_frames) / u.fps
    fig, ax = plt.subplots(figsize=(10, 4.2), dpi=110)
    ax.plot(t, W_true[:, dim], color="black", lw=2.2, label="captured")
    for m in methods:
        r = synthesize(model, u.phones, fps=u.fps, method=m, n_frames=u.n_frames)
        ax.plot(t, r.weights[:, dim], lw=1.4, label=m)
    for ph, s, e in u.phones:
        ax.axvline(s, color="0.85", lw=0.6, zorder=0)
        ax.text(0.5 * (s + e), 1.01, ph, transform=ax.get_xaxis_transform(), ha="center",
                fontsize=7, color="0.35")
    label = model.channels[dim] if model.kind == "weights" else f"basis weight {dim}"
    ax.set(xlabel="time (s)", ylabel=label,
           title=f"{model.name}: {label} over utterance {u.id} ({u.transcript or ''})")
    ax.title.set_position((0.5, 1.06))
    ax.legend(loc="upper right", fontsize=8, ncol=len(methods) + 1)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


KEEP = "<!-- sections below are not written by animeme report -->"


def write_report(pairs: Sequence[tuple[Model, Corpus]], out_dir: str | Path,
                 page: str = "evaluation.md", command: str = "") -> Path:
    """Evaluate every (model, held-out corpus) pair; write ``out_dir/page`` and its figures."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    lines = ["# Held-out evaluation", "",
             f"Written by `{command or 'animeme report'}` on "
             f"{_dt.date.today().isoformat()}. Every utterance scored here was left out of the model that "
             "scores it (the split is `model_store/models/grid-s1-split.json`). Figures follow METHOD.md: "
             "pooled per utterance, then averaged over utterances; closure pools the P/B/M occurrences "
             "whose captured inner-lip gap closes below 1.5 mm.", ""]
    results = {}
    for model, corpus in pairs:
        res = evaluate_model(model, corpus, METHODS)
        results[model.name] = res
        corpus = in_model_frame(model, corpus)[0]  # the plot shows what was scored
        fig = out_dir / f"figure1-{model.name}.png"
        u = max(corpus.utterances, key=lambda x: sum(p[0] in ("P", "B", "M") for p in x.phones))
        dim = 0 if model.kind == "points" else (list(model.channels).index("jawOpen")
                                                if "jawOpen" in model.channels else 0)
        plot_figure1(model, u, METHODS, fig, dim=dim)
        lines += [f"## `{model.name}` ({model.kind}, {res['n_utterances']} held-out utterances)", ""]
        lines += _points_table(res) if model.kind == "points" else _weights_table(res)
        lines += [""] + _ordering(res) + [""]
        tg = _targets(res)
        if tg:
            lines += ["Targets of issue 3 for cstv on the held-out split:", ""] + tg + [""]
        lines += ["Parameters chosen at build time on held-out *training* utterances (never on these):", ""]
        lines += _choices(model) + _speech_channels(model) + [""]
        lines += [f"![Figure 1 analogue for {model.name}]({fig.name})", "",
                  f"*Figure 1 analogue: {'basis weight 0' if model.kind == 'points' else model.channels[dim]} "
                  f"over held-out utterance {u.id} (\"{u.transcript}\"), captured against each method.*", ""]
    old = (out_dir / page).read_text() if (out_dir / page).is_file() else ""
    tail = old[old.index(KEEP):] if KEEP in old else ""   # bench/audio.py's sections, after KEEP, stay
    kept = _kept_section(out_dir / page, tail)        # and the other commands' sections, once
    parts = "".join(f"\n{x.rstrip()}\n" for x in (kept, tail) if x)
    (out_dir / page).write_text("\n".join(lines) + "\n" + parts)
    (out_dir / (Path(page).stem + ".json")).write_text(json.dumps(results, indent=1))
    return out_dir / page


def read_sentences(path: str | Path) -> list[str]:
    """The sentences of a free-text list: one a line; blank lines and ``#`` comments skipped."""
    lines = [x.strip() for x in Path(path).read_text(encoding="utf-8").splitlines()]
    return [x for x in lines if x and not x.startswith("#")]


def free_text_contexts(model: Model, sentences: Sequence[str], method: str = "cstv") -> dict:
    """The context level synthesis used for each phone of free text (``text -> timings ->
    synthesis``, the API's text path), pooled over ``sentences``.

    Pauses (SIL, SP) are not counted: they are not phones of the text. Returns ``{"phones",
    "sentences", "path", "levels": {level: {"phones", "share"}}, "substituted": {asked: used}}``.
    """
    from animeme_formats.text import text_to_segments

    levels: dict[str, int] = {}
    subs: dict[str, str] = {}
    paths = set()
    for text in sentences:
        res = text_to_segments(text, model)
        paths.add(res.path)
        for sg in synthesize(model, res.segments, method=method).segments:
            if "substituted" in sg:                 # synthesis names each stand-in it used
                subs[sg["phoneme"]] = sg["substituted"]
            if sg["phoneme"] not in ("SIL", "SP"):
                levels[sg["context"]] = levels.get(sg["context"], 0) + 1
    n = sum(levels.values())
    return {"phones": n, "sentences": len(sentences), "path": ", ".join(sorted(paths)),
            "levels": {lv: {"phones": c, "share": c / max(n, 1)} for lv, c in levels.items()},
            "substituted": dict(sorted(subs.items()))}


# ------------------------------------------------------- free text and unseen words (issue 11)

SECTION_BEGIN = "<!-- contexts:begin (animeme report-contexts rewrites this section) -->"
SECTION_END = "<!-- contexts:end -->"
PAPER_LABEL = "cstv, paper contexts"
UNSEEN_TARGETS = {"bare_phone_share": 0.20, "unseen_vs_flat": 0.15}


def _shaped(model: Model, substituted: dict) -> str:
    """What cstv does further with the stand-ins that do not look alike (``Params.missing_var``)."""
    near = [a for a, b in substituted.items() if not looks_alike(a, b)]
    if not near or model.params.missing_var == 1.0:
        return ""
    return (f"; {', '.join(near)} (a stand-in that does not look alike) are shaped by their "
            f"neighbours under cstv (the stand-in's variance x {model.params.missing_var:g}, "
            f"neighbours' context `{model.params.missing_context}`)")


def context_systems(model: Model) -> dict[str, tuple[Model, str]]:
    """The systems the unseen-words report compares: the model's cstv (its chosen
    ``contexts`` and missing-phone rule), the same tables read by the paper's rule (triphone ->
    biphone -> phone, a missing phone animated by its stand-in as it is: the rule before issue
    11), and the baselines."""
    paper = model.with_params(model.params.replace(contexts="paper", missing_var=1.0, missing_context="stand-in"))
    return {"cstv": (model, "cstv"), PAPER_LABEL: (paper, "cstv"), "citv": (model, "citv"),
            "flat": (model, "flat"), "dominance": (model, "dominance")}


def _pct_below(x: float, ref: float) -> str:
    return f"{100 * (1 - x / ref):+.0f} %" if ref else "-"


def _level_rows(shares: dict[str, dict], labels: Sequence[str]) -> list[str]:
    from animeme.animemes import LEVELS

    lines = ["| level | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for lv in LEVELS:
        if any(lv in shares[k] for k in labels):
            cells = [f"{100 * shares[k][lv]['share']:.0f} % ({shares[k][lv]['phones']})"
                     if lv in shares[k] else "-" for k in labels]
            lines.append(f"| {lv} | " + " | ".join(cells) + " |")
    return lines


def contexts_section(unseen: dict, split: dict, model: Model, free: dict, free_model: Model,
                     command: str, standard: dict | None = None) -> list[str]:
    """The Markdown section: the unseen-words table, the frame errors where the context was
    lost, the context-level shares (unseen words and free text) and the targets of issue 11."""
    sys_ = unseen["systems"]
    chosen = model.params.contexts
    lines = [SECTION_BEGIN, "", "## Words the model never saw, and free text", "",
             f"Written by `{command}` on {_dt.date.today().isoformat()}.", "",
             f"**Unseen-words split** (`{split['path']}`): every utterance whose transcript has any "
             f"of {', '.join(repr(w) for w in split['words'])} is held out ({len(split['heldout'])} "
             f"utterances; {unseen['n_utterances']} scored"
             + ("" if unseen["n_utterances"] == len(split["heldout"]) else
                ": the corpus scored holds only these of them")
             + f"), the model `{model.name}` is built from "
             f"the other {len(model.train_ids)} (tuned on its own validation part, never on these). "
             "The proxy for free text that can be scored against captured truth. "
             f"`cstv` reads the context levels the build chose (`contexts = {chosen}`) and its rule "
             f"for phones the corpus lacks (`missing_var = {model.params.missing_var:g}`, "
             f"`missing_context = {model.params.missing_context}`), "
             f"`{PAPER_LABEL}` the same tables by the paper's rule (triphone -> biphone -> phone, a "
             "missing phone as its stand-in: the rule before issue 11).", ""]
    lines += ["| system | gamma % | disp % | lip disp % | LVE mm | closure (< 1.5 mm) |", "|---|---|---|---|---|---|"]
    for k, f in sys_.items():
        lines.append(f"| {k} | {_fmt(f['gamma'])} | {_fmt(f['disp_error'], digits=1)} | "
                     f"{_fmt(f['lip_disp_error'], digits=1)} | {_fmt(f['lve_mm'])} | "
                     f"{_fmt(f['closure_rate'], pct=True)} (n={f['closure_n']}) |")
    lines += ["", "Mean per-frame largest lip error (mm) over the frames of the phones whose triphone "
              "never occurred in training, and over the frames of the phones at each context level "
              "(the level each cstv variant used); the last column is cstv against flat.", ""]
    names = list(sys_)
    lines += ["| frames of | phones | frames | " + " | ".join(names) + " | cstv below flat |",
              "|---|---|---|" + "---|" * (len(names) + 1)]
    from animeme.animemes import LEVELS
    from animeme.evaluate import UNSEEN

    order = [UNSEEN] + [f"{label}: {lv}" for label in unseen["levels"] for lv in LEVELS]
    for g in [g for g in order if g in unseen["groups"]]:
        d = unseen["groups"][g]
        e = d["error"]
        lines.append(f"| {g} | {d['phones']} | {d['frames']} | " + " | ".join(f"{e[k]:.2f}" for k in names)
                     + f" | {_pct_below(e['cstv'], e['flat'])} |")
    lines += ["", "Share of the held-out phones at each context level:", ""]
    lines += _level_rows(unseen["levels"], ["cstv", PAPER_LABEL])
    lines += ["", f"**Free text** (`{free['file']}`, {free['chosen']['sentences']} sentences, "
              f"{free['chosen']['phones']} phones without pauses; `text -> timings -> synthesis` on the "
              f"{free['chosen']['path']} path) with model `{free_model.name}` (`contexts = "
              f"{free_model.params.contexts}`) and the same tables by the paper's rule. Phones the "
              f"corpus lacks stand in as: {', '.join(f'{a} -> {b}' for a, b in free['chosen']['substituted'].items()) or 'none'}"
              + _shaped(free_model, free["chosen"]["substituted"]) + ".", ""]
    lines += _level_rows({"cstv": free["chosen"]["levels"], PAPER_LABEL: free["paper"]["levels"]},
                         ["cstv", PAPER_LABEL])
    if standard:
        st = standard["systems"]
        lines += ["", f"**Standard held-out split** ({standard['n_utterances']} utterances) with model "
                  f"`{standard['model']}` (`contexts = {standard['contexts']}`) and the same tables by the "
                  "paper's rule:", "",
                  "| system | gamma % | disp % | lip disp % | LVE mm | closure (< 1.5 mm) |", "|---|---|---|---|---|---|"]
        for k, f in st.items():
            lines.append(f"| {k} | {_fmt(f['gamma'])} | {_fmt(f['disp_error'], digits=1)} | "
                         f"{_fmt(f['lip_disp_error'], digits=1)} | {_fmt(f['lve_mm'])} | "
                         f"{_fmt(f['closure_rate'], pct=True)} (n={f['closure_n']}) |")
    lines += ["", "Targets of issue 11:", "", "| target | measured | met |", "|---|---|---|"]
    bare = free["chosen"]["levels"].get("phone", {"share": 0.0})["share"]
    lines.append(f"| free text: at most 20 % of phones at the bare-phone level | {100 * bare:.0f} % | "
                 f"{'yes' if bare <= UNSEEN_TARGETS['bare_phone_share'] else 'no'} |")
    figs = ["gamma", "disp_error", "lip_disp_error", "lve_mm"]
    beats = all(sys_["cstv"][f] < min(sys_["flat"][f], sys_["dominance"][f]) for f in figs)
    lines.append(f"| unseen words: cstv below flat and dominance on gamma, disp, lip disp, LVE | "
                 + ", ".join(f"{sys_['cstv'][f]:.2f} vs {min(sys_['flat'][f], sys_['dominance'][f]):.2f}" for f in figs)
                 + f" | {'yes' if beats else 'no'} |")
    better = all(sys_["cstv"][f] < sys_[PAPER_LABEL][f] for f in figs)
    lines.append(f"| unseen words: the chosen contexts beat plain cstv on the same figures | "
                 + ", ".join(f"{sys_['cstv'][f]:.2f} vs {sys_[PAPER_LABEL][f]:.2f}" for f in figs)
                 + f" | {'yes' if better else 'no'} |")
    g = unseen["groups"].get(UNSEEN)
    if g:
        below = 1 - g["error"]["cstv"] / g["error"]["flat"]
        lines.append(f"| unseen triphones: largest lip error >= 15 % below flat | {g['error']['cstv']:.3f} vs "
                     f"{g['error']['flat']:.3f} mm ({100 * below:.1f} % below) | "
                     f"{'yes' if below >= UNSEEN_TARGETS['unseen_vs_flat'] else 'no'} |")
    if standard:
        st = standard["systems"]
        ok = all(st["cstv"][f] <= st[PAPER_LABEL][f] for f in ("gamma", "lve_mm"))
        lines.append(f"| standard split: no worse than the paper's contexts (gamma, LVE) | "
                     f"{st['cstv']['gamma']:.2f} vs {st[PAPER_LABEL]['gamma']:.2f}, "
                     f"{st['cstv']['lve_mm']:.2f} vs {st[PAPER_LABEL]['lve_mm']:.2f} | {'yes' if ok else 'no'} |")
    lines += ["", SECTION_END]
    return lines


def replace_section(page: str | Path, lines: Sequence[str], begin: str = SECTION_BEGIN,
                    end: str = SECTION_END) -> Path:
    """Write ``lines`` (a section starting ``begin``, ending ``end``: by default the contexts
    section) into ``page``, in place of the one there or at its end."""
    page = Path(page)
    text = page.read_text() if page.is_file() else ""
    block = "\n".join(lines)
    if begin in text and end in text:
        a, b = text.index(begin), text.index(end) + len(end)
        text = text[:a] + block + text[b:]
    else:
        text = text.rstrip("\n") + ("\n\n" if text else "") + block + "\n"
    page.write_text(text)
    return page


# the sections other commands write into the page, which ``write_report`` keeps
KEPT_SECTIONS = ((SECTION_BEGIN, SECTION_END), (FREE_BEGIN, FREE_END))


def _kept_section(page: Path, tail: str = "") -> str:
    """The sections of an existing page other commands wrote (``KEPT_SECTIONS``; ``write_report``
    keeps them) that ``tail`` (the part of the page kept as it is) does not hold, or ''."""
    text = page.read_text() if page.is_file() else ""
    kept = [text[text.index(b):text.index(e) + len(e)] for b, e in KEPT_SECTIONS
            if b in text and e in text and b not in tail]
    return "\n\n".join(kept)
