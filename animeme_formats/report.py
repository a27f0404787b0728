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

from animeme.corpus import Corpus
from animeme.model import Model
from animeme.basis import fit_weights
from animeme.evaluate import evaluate_model, model_basis
from animeme.synthesis import METHODS, synthesize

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
    (out_dir / page).write_text("\n".join(lines) + "\n")
    (out_dir / (Path(page).stem + ".json")).write_text(json.dumps(results, indent=1))
    return out_dir / page
