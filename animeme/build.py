"""The one build: corpus -> tuned model (METHOD.md Build, steps 1-7).

``build`` prepares the corpus (basis, per-frame weights), chooses every synthesis parameter
on held-out *training* utterances (``animeme.tuning.tune``) and assembles the final model
from all training utterances with them. A weights corpus first gets its avatar layer
(``learn_avatar``: the channels speech drives, which tuning then scores, and the speaker's
blinks; ``animeme.avatar``). The ``animeme build`` command and a corpus uploaded
through ``POST /v1/models`` both call it, so a model is the same whichever way it was made.
"""

from __future__ import annotations

from collections.abc import Sequence

from animeme.assemble import Prepared, Progress, assemble, prepare
from animeme.avatar import BLINK_CHANNELS, AvatarLayer, choose_speech, measure_blinks
from animeme.choice import REDUCTION
from animeme.corpus import Corpus
from animeme.errors import InvalidInput
from animeme.model import Model
from animeme.params import SOLVED_METHODS, Params
from animeme.tuning import LEADS, explained_variance, tune


def build(corpus: Corpus, n_basis: int | None = None, lam: float | None = None,
          name: str = "model", leads: Sequence[float] = LEADS,
          progress: Progress | None = None, prior_blend: float | None = None) -> Model:
    """Prepare, tune on held-out training utterances, assemble.

    Parameters
    ----------
    corpus : the training corpus (points or weights).
    n_basis : basis size for a point corpus (default: 99 % of the variance).
    lam : a fixed lambda for every solved method instead of tuning (every other parameter
        then keeps its ``Params`` default).
    leads : audio-visual lead candidates (s) for tuning.
    progress : ``progress(stage, fraction)`` callback.
    prior_blend : the additive intercepts' share of the phonetic prior, instead of the one
        tuning chose on the corpus's own unseen words (tuning still runs and records what they
        said). The shipped ARKit model takes 1: the free-English protocol's choice, other
        speakers than the corpus's (docs/method.md, "Free English").
    """
    if prior_blend is not None and (isinstance(prior_blend, bool) or not 0 <= prior_blend <= 1):
        raise InvalidInput(f"`prior_blend` must be a number from 0 to 1, got {prior_blend!r}")
    if lam is not None and (isinstance(lam, bool) or not lam >= 0):
        raise InvalidInput(f"`lam` (lambda) must be a number >= 0 or 'auto', got {lam!r}")
    note = progress or (lambda stage, frac: None)
    prep = prepare(corpus, n_basis=n_basis, progress=note)
    if corpus.kind == "weights":
        note("speech channels", 0.08)
        prep.avatar = learn_avatar(prep)
    if lam is None:
        params, table = tune(prep, leads=leads, progress=note)
    else:
        params, table = Params(lam={m: lam for m in SOLVED_METHODS}), {"note": f"lambda fixed at {lam}"}
    # lexical stress as the protocol of other speakers chose it (``choice.CONTRIBUTIONS``)
    params = (params or Params()).replace(reduction=REDUCTION)
    if prior_blend is not None:
        params = params.replace(prior_blend=float(prior_blend))
        table = {**table, "fixed": {"prior_blend": float(prior_blend)}}
    note("assemble", 0.95)
    model = assemble(prep, params, name=name, meta={"tuning": table})
    note("done", 1.0)
    return model


def learn_avatar(prep: Prepared) -> AvatarLayer:
    """A weights corpus' avatar layer: speech channels by held-out explained variance
    (``tuning.explained_variance``, ``avatar.choose_speech``) and the speaker's blinks
    (``avatar.measure_blinks`` on the mean of its eyeBlink channels, if it has both)."""
    corpus = prep.corpus
    r2 = explained_variance(prep)
    speech = choose_speech(corpus.channels, r2)
    blinks = None
    if all(c in corpus.channels for c in BLINK_CHANNELS):
        cols = [list(corpus.channels).index(c) for c in BLINK_CHANNELS]
        utts = corpus.utterances
        blinks = measure_blinks([u.X[:, cols].mean(axis=1) for u in utts], [u.fps for u in utts],
                                [u.phones for u in utts])
    return AvatarLayer(speech, r2, blinks=blinks)
