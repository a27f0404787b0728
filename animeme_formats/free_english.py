"""The free-English section of docs/evaluation.md (issue 22) and its plot.

``animeme report-free-english`` writes it: per corpus (other faces speaking free English,
GRID's unseen-words split, GRID s1 held out) the speech-frame Pearson r of jawOpen and of the
mouth channels for cstv and flat against captured truth, beside the model-free vowel rule
(``animeme.speech_r``), and a plot of jawOpen captured against cstv on one clip.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from animeme.corpus import Corpus
from animeme.model import Model

BEGIN = "<!-- free-english:begin (animeme report-free-english rewrites this section) -->"
END = "<!-- free-english:end -->"


def section(rows: Sequence[tuple[str, str, dict]], command: str, plot: str | None) -> list[str]:
    """Markdown lines: one row per (corpus label, model ref, ``speech_correlations`` result)."""
    lines = [BEGIN, "", "## Free English on other faces (issue 22)", "",
             "Speech-frame Pearson r against captured ARKit curves (MediaPipe capture of each clip; "
             "the model synthesises the clip's own aligned phones), averaged over utterances. "
             "*rule*: each vowel's openness times min(1, duration / 120 ms), consonants 0, smoothed "
             "(no model). *mouth*: the mean r over the mouth channels both share.", "",
             f"    {command}", "",
             "| corpus | model | utterances | jaw cstv | jaw flat | jaw rule | mouth cstv | mouth flat |",
             "|---|---|---|---|---|---|---|---|"]
    for label, ref, res in rows:
        j, m = res["jaw"], res["mouth"]
        lines.append(f"| {label} | {ref} | {res['n_utterances']} | {j['cstv']:.3f} | {j['flat']:.3f} | "
                     f"{j['rule']:.3f} | {m['cstv']:.3f} | {m['flat']:.3f} |")
    if plot:
        lines += ["", f"![jawOpen captured against cstv]({plot})"]
    return lines + ["", END]


def plot_jaw(models: Sequence[tuple[str, Model]], corpus: Corpus, path: str | Path, n: int = 3) -> None:
    """jawOpen captured against each model's cstv (and the rule) on the first ``n`` utterances."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from animeme.speech_r import JAW, vowel_rule
    from animeme.synthesis import synthesize

    utts = corpus.utterances[:n]
    fig, axes = plt.subplots(len(utts), 1, figsize=(10, 2.6 * len(utts)), squeeze=False)
    j = list(corpus.channels).index(JAW)
    for ax, u in zip(axes[:, 0], utts):
        t = np.arange(u.n_frames) / u.fps
        ax.plot(t, u.X[:, j], "k", lw=2, label="captured")
        for (label, model), style in zip(models, ("r", "c", "m")):
            y = synthesize(model, u.phones, fps=u.fps, n_frames=u.n_frames).values[:, list(model.channels).index(JAW)]
            ax.plot(t, y, style, label=f"cstv, {label}")
        rule = vowel_rule(u)
        ax.plot(t, rule * u.X[:, j].max() / max(rule.max(), 1e-9), "b--", lw=1, label="rule (scaled)")
        for p, s, e in u.phones:
            ax.axvline(s, color="0.9", lw=0.5)
            ax.text(0.5 * (s + e), 0.0, p, ha="center", va="bottom", fontsize=7)
        ax.set_title(u.id, fontsize=9)
        ax.set_ylabel(JAW)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("s")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
