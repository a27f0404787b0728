"""The streamed fixed-lag solve (animeme.stream) against the offline synthesis."""

from __future__ import annotations

import numpy as np
import pytest

from animeme.errors import InvalidInput
from animeme.solver import smooth_solve
from animeme.stream import FixedLag, Stream
from animeme.synthesis import synthesize

PHONES = [("SIL", 0.0, 0.2), ("B", 0.2, 0.28), ("AA", 0.28, 0.45), ("M", 0.45, 0.55),
          ("IY", 0.55, 0.7), ("S", 0.7, 0.82), ("T", 0.82, 0.9), ("OW", 0.9, 1.1),
          ("N", 1.1, 1.2), ("SIL", 1.2, 1.5)]


@pytest.fixture(scope="module")
def model():
    from animeme.assemble import build_untuned
    from model_store.synthetic import synthetic_corpus

    return build_untuned(synthetic_corpus(60, seed=4, kind="weights"), name="w")


def streamed(model, phones, step=1, **kw) -> np.ndarray:
    st = Stream(model, **kw)
    out = [st.push(phones[i:i + step]) for i in range(0, len(phones), step)] + [st.finish()]
    return np.concatenate([o.weights for o in out if o is not None])


@pytest.mark.parametrize("k", [1, 2, 3])
def test_fixed_lag_state_gives_the_whole_solve(k):
    rng = np.random.default_rng(k)
    J, N = 40, 3
    a, b, lam = rng.uniform(0.1, 2, (J, N)), rng.normal(size=(J, N)), rng.uniform(0.5, 5, N)
    want = smooth_solve(a, b, lam, k)
    fl = FixedLag(lam, k)
    fl.eliminate(a[:1], b[:1])               # fewer frames than the bandwidth at a time,
    fl.eliminate(a[1:2], b[1:2])
    fl.eliminate(a[2:7], b[2:7])             # then more: the same state
    fl.eliminate(a[7:25], b[7:25])
    assert fl.P == 25
    np.testing.assert_allclose(fl.solve(a[25:], b[25:]), want[25:], rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize("fps", [60, 25, 100])
def test_long_lookahead_equals_offline(model, fps):
    want = synthesize(model, PHONES, fps=fps).weights
    got = streamed(model, PHONES, fps=fps, lookahead_s=2.0)
    assert got.shape == want.shape
    np.testing.assert_allclose(got, want, atol=1e-9)


@pytest.mark.parametrize("lookahead, bound", [(0.3, 0.01), (0.15, 0.03)])
def test_error_within_the_documented_bound(model, lookahead, bound):
    want = synthesize(model, PHONES, fps=60).values
    got = model.decode(streamed(model, PHONES, step=2, lookahead_s=lookahead))
    span = np.maximum(np.ptp(want, axis=0), 1e-3)
    err = np.max(np.abs(got - want) / span)
    assert err <= bound
    assert err > 1e-6            # a fixed lag, not the whole utterance re-solved


def test_frames_leave_under_the_lookahead(model):
    st = Stream(model, lookahead_s=0.15, final_ahead=0.5)   # this model's levels read one phone each way
    assert st.push(PHONES[:3]) is not None     # input to 0.45 s, SIL/B final: frames to 0.14 s
    fr = st.push(PHONES[3:5])                  # input to 0.7 s; IY (0.55 s) lacks its neighbour
    # sent: frames whose data are final over half the look-ahead after them (less the two grid
    # frames a phone without one of its own may touch) and whose input reaches the look-ahead
    assert fr.start > 0 and fr.times[-1] <= 0.55 - 0.075 + 1e-9
    assert fr.times[-1] > 0.55 - 0.075 - 5 / 60
    assert st.push(PHONES[5:6]).times[-1] >= 0.55     # S arrived: IY's data are final


def test_a_bilabial_holds_back_its_keypose_span(model):
    # M (0.45 s) without its right neighbour: its closure keypose may reach back closure_hold_s
    st = Stream(model, lookahead_s=0.15, final_ahead=0.0)
    st.push(PHONES[:4])
    hold = model.params.closure_hold_s
    assert st.F_send / st.rate <= 0.45 - hold
    st.push(PHONES[4:5])
    assert st.F_send / st.rate > 0.45          # IY came: only IY's own frames wait


def test_memory_is_bounded_by_the_lookahead(model):
    rng = np.random.default_rng(0)
    units = ["B", "AA", "M", "IY", "S", "T", "OW", "N"]
    st, t, sizes = Stream(model, lookahead_s=0.15), 0.0, []
    for i in range(600):                       # about a minute of speech
        d = float(rng.uniform(0.05, 0.15))
        st.push([(units[i % len(units)], t, t + d)])
        t += d
        sizes.append((len(st.phones), st.ab.shape[0]))
    late = np.array(sizes[100:])
    assert late[:, 0].max() <= 12 and late[:, 1].max() <= 60


def test_bad_stream_input(model):
    with pytest.raises(InvalidInput, match="method"):
        Stream(model, method="dominance")
    with pytest.raises(InvalidInput, match="lookahead_ms"):
        Stream(model, lookahead_s=-0.1)
    st = Stream(model)
    st.push(PHONES[:3])
    with pytest.raises(InvalidInput, match="time order"):
        st.push([("AA", 0.1, 0.2)])
    with pytest.raises(InvalidInput, match="no data"):
        st.push([("QQ", 0.5, 0.6)])
    st.finish()
    with pytest.raises(InvalidInput, match="ended"):
        st.push(PHONES[3:4])


def test_waiting_for_more_context_errs_less(model):
    want = synthesize(model, PHONES, fps=60).values
    span = np.maximum(np.ptp(want, axis=0), 1e-3)

    def err(ctx, final_ahead=0.5):
        got = model.decode(streamed(model, PHONES, lookahead_s=0.15, context_phones=ctx,
                                    final_ahead=final_ahead))
        return np.max(np.abs(got - want) / span)

    assert err(None) < err(0)                  # this model's context reads one phone ahead
    assert err(None, 1.0) < err(None, 0.5) < err(None, 0.0)


def test_shipped_weights_model_streams_as_offline():
    """grid-s1-arkit holds its upper face at rest: the stream solves only the speech dims."""
    from pathlib import Path

    from model_store.format import load_model

    path = Path(__file__).resolve().parents[2] / "model_store" / "models" / "grid-s1-arkit.h5"
    m = load_model(path)
    assert m.avatar is not None and not all(m.avatar.speech)
    assert Stream(m).dims.size < m.B.shape[0]
    phones = [(p, s + k * 1.5, e + k * 1.5) for k in range(3) for p, s, e in PHONES]
    want = synthesize(m, phones, fps=60).weights
    st = Stream(m, lookahead_s=2.0)            # frames leave (and are eliminated) mid-stream
    out = [st.push(phones[i:i + 2]) for i in range(0, len(phones), 2)]
    assert st.solver.P > 0 and sum(len(o.times) for o in out if o is not None) > 60
    got = np.concatenate([o.weights for o in out + [st.finish()] if o is not None])
    np.testing.assert_allclose(got, want, atol=1e-9)


@pytest.fixture(scope="module")
def additive_model(synthetic_train):
    """The synthetic speaker with the additive level consulted after the triphone."""
    from animeme.assemble import build_untuned
    from animeme.params import Params

    m = build_untuned(synthetic_train, name="a", params=Params(contexts="classes+right"))
    assert m.inventories["phones"].additive is not None
    return m.with_params(m.params.replace(contexts="additive"))


def test_a_phone_waits_for_the_phones_its_own_level_reads(additive_model):
    """The additive level reads next2 and next3 (its pose terms), the triphone only the next
    phone: a triphone's frames are final once one phone follows it, an additive phone's once
    three do; streamed one phone at a time, a long look-ahead equals the offline result (the
    frames eliminated as final were final)."""
    m = additive_model
    phones = [(p, s + k * 1.5, e + k * 1.5) for k in range(3) for p, s, e in PHONES]
    want = synthesize(m, phones, fps=60).weights
    np.testing.assert_allclose(streamed(m, phones, lookahead_s=2.0), want, atol=1e-9)
    st = Stream(m, lookahead_s=0.15)
    earlier = 0
    for i, p in enumerate(phones):
        st.push([p])
        n = i + 1                                         # phones so far (none skipped here)
        reads = {g: 3 if st.levels.get(g, "additive") == "additive" else 1 for g in range(n)}
        want = min([g for g in range(n) if n - 1 - g < reads[g]], default=n)
        assert st._final_phones(False, st.reach) == want, i
        earlier += want > n - 3                           # before three phones followed
    assert earlier > 0
