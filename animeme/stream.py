"""Streaming synthesis: timed phones arrive in chunks, final frames leave under a fixed look-ahead.

The system is Eq. 2's, the one ``animeme.synthesis.synthesize`` solves whole: per basis dimension
``(diag(a) + lam_d K) y = b`` with ``K = (Delta^k)^T Delta^k`` (bandwidth k) and the data terms
of ``animeme.targets`` for the phones' statistics of ``animeme.choice``. Two facts make it
streamable:

- **Data become final.** A grid frame's ``a, b`` depend on the phone that owns it, that phone's
  frame count (known with its end) and its context: the neighbours out to ``reach`` phones (1 for
  the paper's levels, ``OUTER_DEPTH + 1`` with the additive level; a skipped missing phone does
  not count), plus closure keyposes held +-closure_hold_s. So frames are final once ``reach``
  phones follow their owner and no keypose of a not-yet-final phone reaches them; the frames
  after them (up to the newest input) get provisional data from the phones known so far, with
  the stream's end taken as silence, and are recomputed as phones arrive.
- **The banded Cholesky runs forward.** Eliminating frame j (its row of ``U`` with
  ``A = U^T U``) touches only the next k frames: the factorisation state is a (k, k) correction
  to the next k diagonal entries and a (k,) correction to their right-hand sides, per
  dimension (``FixedLag``). Frames leave the state once they were sent and their data are
  final. Each chunk solves the short banded system from the state's first frame to the newest
  input (the system truncated there: the exact least-squares estimate given the data so far)
  and sends the output frames that are ready: the input reaches the look-ahead after them and
  their data are final (under ``context_phones``) over ``final_ahead`` of it. Cost per frame is
  constant and memory is bounded by the look-ahead plus the newest phones, not by the utterance.

``synthesize``'s grid, tiling, stand-ins, clipping and resampling are used as they are, so the
streamed frames converge to the offline result as the look-ahead grows (``bench/stream.py``
prints the error per look-ahead; docs/service.md has the table).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from animeme.additive import OUTER_DEPTH
from animeme.choice import choose, context_levels, silence_unit, skipped
from animeme.errors import InvalidInput
from animeme.model import Model
from animeme.params import FPS_MAX
from animeme.phones import BILABIALS
from animeme.segments import Segment
from animeme.solver import _k_bands, pbsv
from animeme.synthesis import TAU0_S, _check_lam, _check_units, _clip
from animeme.targets import targets

STREAM_METHODS = ("cstv", "citv", "flat")   # dominance blends every phone at once: not streamed
LOOKAHEAD_MAX_S = 2.0
ELIMINATE_EVERY = 24      # grid frames: fewer, larger eliminations; the window stays short


class FixedLag:
    """The banded Cholesky of ``diag(a) + lam_d K`` (all N dimensions), kept as a running state.

    ``P`` frames are eliminated; ``S`` (N, k, k) and ``c`` (N, k) are what their elimination
    added to the rows of frames ``P .. P+k-1`` (matrix and right-hand side). Eliminated frames
    use K's interior rows, so only frames at least 2k before the newest data may leave.
    """

    def __init__(self, lam_d: np.ndarray, k: int) -> None:
        self.lam, self.k, self.P = np.asarray(lam_d, dtype=np.float64), int(k), 0
        N = self.lam.size
        self.S, self.c = np.zeros((N, k, k)), np.zeros((N, k))
        self._kb = _k_bands(4 * k + 2, k)          # column i <= k: K's bands at frame i

    def _upper(self, a: np.ndarray, Kb: np.ndarray) -> np.ndarray:
        """(k+1, N, n) upper bands of ``diag(a) + lam_d K`` on frames ``P .. P+n-1`` with the
        state's correction on the first k (``Kb[m, r] = K[P+r, P+r+m]``)."""
        k, (n, N) = self.k, a.shape
        ab = np.zeros((k + 1, N, n))
        for m in range(1, k + 1):
            ab[k - m, :, m:] = self.lam[:, None] * Kb[m, None, :n - m]
        ab[k] = self.lam[:, None] * Kb[0][None, :] + a.T
        ab[k] += 1e-12 * (a.max(axis=0)[:, None] + 1e-300)      # synthesis.bands' ridge
        for r in range(min(k, n)):
            for m in range(min(k - r, n - r)):
                ab[k - m, :, r + m] += self.S[:, r, r + m]      # A[P+r, P+r+m]
        return ab

    def eliminate(self, a: np.ndarray, b: np.ndarray) -> None:
        """Eliminate the next n = ``len(a)`` frames, whose data (a, b: (n, N)) are final.

        Their block ``A11`` couples to the next k frames through ``A12`` (n, k); those frames
        keep the Schur complement ``- A12^T A11^-1 A12`` as their correction and
        ``- A12^T A11^-1 b1`` on their right-hand sides: one banded solve with k+1 right-hand
        sides (LAPACK ``pbsv``), the same numbers as n steps of the banded Cholesky.
        """
        k, (n, N), P = self.k, a.shape, self.P
        Kb = self._kb[:, np.minimum(P + np.arange(n + k), k)]      # interior rows of K
        A12 = np.zeros((N, n, k))
        for j in range(k):
            for r in range(max(0, n + j - k), n):                  # K[P+r, P+n+j], 0 < n+j-r <= k
                A12[:, r, j] = self.lam * Kb[n + j - r, r]
                if n + j < k and r < k:
                    A12[:, r, j] += self.S[:, r, n + j]
        rhs = np.empty((N, n, k + 1))
        rhs[:, :, :k] = A12
        rhs[:, :, k] = b.T
        rhs[:, :min(k, n), k] += self.c[:, :min(k, n)]
        ab = self._upper(a, Kb[:, :n]).reshape(k + 1, N * n)
        X = pbsv(ab, rhs.reshape(N * n, k + 1)).reshape(N, n, k + 1)
        G = np.einsum("dri,drj->dij", A12, X)                     # A12^T A11^-1 [A12 | b1]
        S, c = np.zeros_like(self.S), np.zeros_like(self.c)
        if n < k:
            S[:, :k - n, :k - n] = self.S[:, n:, n:]
            c[:, :k - n] = self.c[:, n:]
        self.S, self.c, self.P = S - G[:, :, :k], c - G[:, :, k], P + n

    def solve(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """(W, N) solution on frames ``P .. P+W-1`` of the system truncated after them, given
        their data a, b (W, N): one banded Cholesky of the short system (LAPACK ``pbsv``)."""
        W, N = a.shape
        k, P = self.k, self.P
        kb = _k_bands(W + k, k)[:, k:] if P >= k else _k_bands(P + W, k)[:, P:]   # K, length P+W
        rhs = np.array(b.T)
        rhs[:, :min(k, W)] += self.c[:, :min(k, W)]
        ab = self._upper(a, kb).reshape(k + 1, N * W)
        return pbsv(ab, rhs.reshape(-1)).reshape(N, W).T


@dataclass
class Frames:
    """Output frames ``start .. start + len(weights) - 1`` (frame K at ``K / fps``)."""

    start: int
    times: np.ndarray          # (T,) seconds
    weights: np.ndarray        # (T, N) clipped basis weights
    phones: list               # (unit, start, end) covering the frames and one phone each side


class Stream:
    """One streamed synthesis: ``push`` timed phones in time order, ``finish`` at the end.

    Parameters
    ----------
    model : the built model.
    fps : output frame rate.
    method : one of ``STREAM_METHODS``.
    lookahead_s : frame K is sent once the input reaches ``K / fps + lookahead_s``.
    lam : lambda override, as for ``synthesize``.
    context_phones : how many phones must follow the phone that owns a frame (and those whose
        data the frame reads) before it is sent. None: all the phones its context reads,
        ``reach`` (the frame's data are final: only the smoothing beyond the look-ahead is
        missing); 1: its animeme has the right neighbour; 0: the look-ahead alone. Fewer
        waits less and errs more (docs/service.md has the table).
    final_ahead : the share of the look-ahead after a frame over which the data must be final
        too before it is sent (0: the frame's own; 1: all; the rest is provisional, taken from
        the phones so far; docs/service.md has the error and latency of each).
    """

    def __init__(self, model: Model, fps: float = 60.0, method: str = "cstv",
                 lookahead_s: float = 0.15, lam: float | None = None,
                 context_phones: int | None = None, final_ahead: float = 1.0) -> None:
        if method not in STREAM_METHODS:
            raise InvalidInput(f"`method` must be one of {', '.join(STREAM_METHODS)} for a stream; "
                               f"got {method!r}")
        if isinstance(fps, bool) or not isinstance(fps, (int, float)) or not 0 < fps <= FPS_MAX:
            raise InvalidInput(f"`fps` must be a number in (0, {FPS_MAX:g}], got {fps!r}")
        if (isinstance(lookahead_s, bool) or not isinstance(lookahead_s, (int, float))
                or not 0 <= lookahead_s <= LOOKAHEAD_MAX_S):
            raise InvalidInput(f"`lookahead_ms` must be a number from 0 to "
                               f"{LOOKAHEAD_MAX_S * 1000:g}, got {lookahead_s * 1000!r}")
        _check_lam(lam)
        self.model, self.fps, self.method = model, float(fps), method
        self.lookahead = float(lookahead_s)
        p = model.params
        self.rate = max(float(p.solve_rate), self.fps)
        self.lead = float(p.av_lead_s)
        k = int(p.diff_order)
        used = float(model.lam[method] if lam is None else lam)
        self.lam = used
        # a weights model's channels speech does not drive are held at rest (synthesis._clip):
        # only the others are solved (the dimensions are independent blocks of the system)
        N = model.B.shape[0]
        still = (np.zeros(N, dtype=bool) if model.avatar is None or model.kind != "weights"
                 else ~np.asarray(model.avatar.speech, dtype=bool))
        self.dims = np.flatnonzero(~still)
        lam_d = used * (TAU0_S * self.rate) ** (2 * k - 1) / model.weight_var
        self.solver = FixedLag(np.broadcast_to(lam_d, (N,))[self.dims], k)
        levels = context_levels(model, "phones") if method == "cstv" else ("phone",)
        self.reach = OUTER_DEPTH + 1 if "additive" in levels else 1
        self.gate = self.reach if context_phones is None else int(context_phones)
        self.final_ahead = float(final_ahead)
        self.margin = int(np.ceil(float(p.closure_hold_s) * self.rate)) + 2   # keypose spill
        self.base = 0                     # global index of self.phones[0]
        self.phones: list[tuple[str, float, float]] = []
        self.subs: dict[int, tuple[str, str]] = {}   # global position -> (asked, used)
        self.levels: dict[int, str] = {}
        self.end = 0.0                    # the tiling's end: how far the input reaches
        self.F = 0                        # first grid frame whose data are not final
        self.F_send = 0                   # ... under ``context_phones`` (F with all of them)
        self.ab = np.zeros((0, 2, self.dims.size))
        self.sent = 0                     # output frames sent
        self.done = False

    # ---- input -------------------------------------------------------------------------
    def push(self, segments) -> Frames | None:
        """Add timed phones (``Segment``s or (unit, start, end), sorted, starting no earlier
        than the previous chunk's last start) and return the frames that became final."""
        if self.done:
            raise InvalidInput("the stream has ended; no input may follow `end`")
        self._append(segments)
        self._update(ended=False)
        return self._emit(ended=False)

    def finish(self) -> Frames | None:
        """End the stream: the last frames (up to ``ceil(duration * fps)``, as offline)."""
        if self.done:
            raise InvalidInput("the stream has ended already")
        if not self.phones and self.base == 0:
            raise InvalidInput("`phonemes` must not be empty: the stream ended before any input")
        self.done = True
        self._update(ended=True)
        return self._emit(ended=True)

    @property
    def n_phones(self) -> int:
        return self.base + len(self.phones)

    def _append(self, segments) -> None:
        """Tile the new phones onto the timeline (gaps become silence, as ``synthesis._tile``)."""
        sil = silence_unit("phones")
        new: list[tuple[str, float, float]] = []
        t = self.end
        last_start = self.phones[-1][1] if self.phones else 0.0
        for sg in segments:
            ph, s, e = (sg.phoneme, sg.start, sg.end) if isinstance(sg, Segment) else sg
            if s < last_start - 1e-9:
                raise InvalidInput(f"`phonemes` must continue the timeline in time order: "
                                   f"{ph!r} starts at {s:g} s, before the previous start "
                                   f"{last_start:g} s")
            last_start = s
            if s > t + 1e-6:
                new.append((sil, t, s))
            s = max(s, t)
            e = max(e, s)
            new.append((ph, s, e))
            t = e
        if not new:
            return
        new, subs = _check_units(self.model, new, "phones")
        at = self.n_phones
        self.subs.update({at + i: v for i, v in subs.items()})
        self.phones += new
        self.end = t

    # ---- data terms ----------------------------------------------------------------------
    def _owner_start(self, q: int) -> int:
        """First grid frame owned by global phone q (frames owned by q: t - lead-shifted in
        [e_{q-1}, e_q))."""
        if q <= 0:
            return 0
        e = self.phones[q - 1 - self.base][2] - self.lead
        return max(0, int(np.ceil(e * self.rate - 1e-9)))

    def _final_phones(self, ended: bool, need: int) -> int:
        """How many phones (globally) have final statistics when each reads up to ``need``
        phones ahead: those followed by as many phones that are someone's context (a skipped
        missing phone is no one's) as their own level reads, and at most ``need``: the
        ``additive`` level reads ``reach`` (its pose terms on next2, next3), every other level
        the next phone only (which also decides the level); the newest phone's level is not
        known yet."""
        L = self.n_phones
        if ended:
            return L
        skip = set(skipped(self.model, self.subs, self.method))
        first, after = L, 0                  # the first phone not final; kept phones after g
        for g in range(L - 1, self.base - 1, -1):
            own = self.reach if self.levels.get(g, "additive") == "additive" else 1
            if after < min(need, own):
                first = g
            if after >= need:
                break
            after += g not in skip
        return first

    def _final_frame(self, nf: int) -> int:
        """First grid frame whose data may change while phones ``nf ..`` may: the first frame
        phone nf owns, earlier by a bilabial's closure keypose held +-closure_hold_s from its
        start (keyposes are the bilabials', ``animeme.choice.keyposes``), less 2 (a phone too
        short to own a frame adds its target to the nearest one, ``animeme.targets``)."""
        j = self._owner_start(nf)
        hold = float(self.model.params.closure_hold_s)
        for u, s, _ in self.phones[nf - self.base:]:
            if s - self.lead - hold > j / self.rate:
                break
            if u in BILABIALS:
                j = min(j, int(np.floor((s - self.lead - hold) * self.rate)))
                break
        return max(j - 2, 0)

    def _horizon(self, ended: bool) -> int:
        """Grid frames with data: those owned by the phones so far (all J frames at the end)."""
        if ended:
            n_out = max(1, int(np.ceil(self.end * self.fps - 1e-9)))
            return max(2, int(np.ceil(max(self.end, (n_out - 1) / self.fps) * self.rate - 1e-9)) + 1)
        return max(0, int(np.ceil((self.end - self.lead) * self.rate - 1e-9)))

    def _update(self, ended: bool) -> None:
        """Recompute the data of grid frames ``F .. H-1`` from the phones that shape them."""
        H = self._horizon(ended)
        P = self.solver.P
        if H <= self.F:
            return
        q_lo = self._owner(max(self.F - self.margin, 0)) - self.reach - 1
        q_lo = max(q_lo, self.base)
        j0 = self._owner_start(q_lo)
        local = self.phones[q_lo - self.base:]
        subs = {g - q_lo: v for g, v in self.subs.items() if g >= q_lo}
        choice = choose(self.model, local, subs, self.method, "phones", open_end=not ended)
        for i, lv in enumerate(choice.levels):
            self.levels[q_lo + i] = lv
        t = np.arange(j0, H) / self.rate
        a, b = targets(self.model, local, choice, t, self.lead)
        keep = self.ab[: self.F - P]
        new = np.stack([a[:, self.dims], b[:, self.dims]], axis=1)[self.F - j0:]
        self.ab = np.concatenate([keep, new])
        if ended:
            self.F = self.F_send = H
        else:
            self.F = max(self.F, min(self._final_frame(self._final_phones(False, self.reach)), H))
            self.F_send = (self.F if self.gate >= self.reach else
                           min(self._final_frame(self._final_phones(False, self.gate)), H))
        self._prune(min(q_lo, self._owner(int(self.sent / self.fps * self.rate)) - 1))

    def _owner(self, j: int) -> int:
        """Global index of the phone owning grid frame j (the last phone for later frames)."""
        ends = np.array([p[2] for p in self.phones]) - self.lead
        return self.base + min(int(np.searchsorted(ends, j / self.rate, side="right")),
                               len(self.phones) - 1)

    def _prune(self, q_lo: int) -> None:
        """Forget phones no future frame's data can depend on (memory bounded by the lag)."""
        keep_from = max(self.base, min(q_lo, self.n_phones - 1 - self.reach) - 1)
        self.phones = self.phones[keep_from - self.base:]
        self.base = keep_from
        self.subs = {g: v for g, v in self.subs.items() if g >= keep_from}
        self.levels = {g: v for g, v in self.levels.items() if g >= keep_from}

    # ---- output --------------------------------------------------------------------------
    def _emit(self, ended: bool) -> Frames | None:
        """Solve the window from the state's first frame and send the frames now final."""
        if ended:
            n_out = max(1, int(np.ceil(self.end * self.fps - 1e-9)))
        else:
            reach = self.end - self.lookahead                        # the input's look-ahead
            n_out = int(np.floor(reach * self.fps + 1e-9)) + 1 if reach >= 0 else 0
            # and the data final (under context_phones) over ``final_ahead`` of the look-ahead
            # after the frame (the resampling reads grid frames i and i + 1)
            ready = (self.F_send - 2) / self.rate - self.final_ahead * self.lookahead
            n_out = min(n_out, int(np.floor(ready * self.fps + 1e-9)) + 1 if ready >= 0 else 0)
        if n_out <= self.sent:
            return None
        P = self.solver.P
        y = self.solver.solve(self.ab[:, 0], self.ab[:, 1])
        K = np.arange(self.sent, n_out)
        t_out = K / self.fps
        y_all = np.zeros((y.shape[0], self.model.B.shape[0]))
        y_all[:, self.dims] = y
        W, _ = _clip(self.model, self._resample(y_all, P, t_out))
        out = Frames(self.sent, t_out, W, self._phones_around(t_out))
        self.sent = n_out
        self._advance(P)
        return out

    def _resample(self, y: np.ndarray, P: int, t_out: np.ndarray) -> np.ndarray:
        """Linear interpolation of grid rows ``P ..`` at ``t_out`` (``synthesis._resampler``)."""
        pos = np.clip(t_out * self.rate - P, 0, y.shape[0] - 1)
        i0 = np.minimum(np.floor(pos + 1e-9).astype(int), max(y.shape[0] - 2, 0))
        i1 = np.minimum(i0 + 1, y.shape[0] - 1)
        f = np.clip(pos - i0, 0.0, 1.0)[:, None]
        return y[i0] * (1 - f) + y[i1] * f

    def _advance(self, P: int) -> None:
        """Eliminate the frames no unsent output frame needs and whose data are final, once
        there are ``ELIMINATE_EVERY`` of them (one banded solve per batch, not per chunk)."""
        first_needed = int(np.floor(self.sent / self.fps * self.rate + 1e-9))
        H = P + self.ab.shape[0]
        stop = min(first_needed, self.F, H - 2 * self.solver.k - 1)
        if stop - P >= ELIMINATE_EVERY:
            n = stop - P
            self.solver.eliminate(self.ab[:n, 0], self.ab[:n, 1])
            self.ab = self.ab[n:]

    def _phones_around(self, t_out: np.ndarray) -> list:
        """The phones (as asked) that own ``t_out`` and one each side (the avatar layer's
        visemes read a frame's phone and its neighbours)."""
        ends = np.array([p[2] for p in self.phones])
        lo = max(int(np.searchsorted(ends, t_out[0], side="right")) - 1, 0)
        hi = min(int(np.searchsorted(ends, t_out[-1], side="right")) + 2, len(self.phones))
        out = []
        for i in range(lo, hi):
            g = self.base + i
            u, s, e = self.phones[i]
            out.append((self.subs[g][0] if g in self.subs else u, s, e,
                        self.levels.get(g, "")))
        return out
