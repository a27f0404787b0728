"""The one request pipeline: options -> segments -> synthesis -> avatar layer -> render.

Every way in ends here: ``animeme synthesize`` (one line, or ``--audio-dir``), the batch
(``animeme_formats.batch``, also behind ``POST /v1/synthesize/batch``), the API's inline
path and the queued synthesis job. They differ only in where the segments come from and
where the bytes go, so a line gives the same bytes on every path.

    opts = check(model, Options(fps=30, channels="visemes"))   # once, where the request enters
    out = run(model, ref, segments, opts, attach)              # -> Rendered(body, media_type, ...)

``check`` validates what depends on the model (the output format and the avatar options:
``animeme.drive.check_options``) before any work is done or a job is queued; the method,
``fps`` and ``lam`` are validated by ``animeme.synthesis.synthesize`` itself, at the core's
boundary. Nothing here re-checks a field that was checked on the way in.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import TYPE_CHECKING, Any, Mapping

from animeme.errors import InvalidInput

if TYPE_CHECKING:  # numpy and scipy load with the first synthesis, not at import
    from animeme.model import Model
    from animeme.segments import Segment
    from animeme.synthesis import Synthesis


IDLE_MAX_S = 30.0


@dataclass(frozen=True)
class Options:
    """What a request asks of the synthesis and its output (the defaults are the API's).

    method, fps, lam, inventory : ``animeme.synthesis.synthesize``'s arguments
    output : ``"curves"``, ``"csv"`` or ``"glb"``
    frames : how a curves reply carries the frames (``outputs.FRAME_FORMS``: ``"full"``, or
        ``"basis"``, the compact form of a points model)
    blinks, seed, intensity, channels, blink_rate : the avatar layer's (``animeme.drive.drive``)
    idle_s : seconds of idle after the line (the face at rest, blinking): 0..IDLE_MAX_S
    """

    method: str = "cstv"
    fps: float = 60.0
    lam: float | None = None
    inventory: str = "phones"
    output: str = "curves"
    frames: str = "full"
    blinks: bool | None = None
    seed: int = 0
    intensity: float = 1.0
    channels: str = "model"
    blink_rate: float | str = 17.0
    idle_s: float = 0.0

    @classmethod
    def from_params(cls, params: Mapping[str, Any]) -> "Options":
        """The options among a request's or a job's ``params`` (other keys are ignored; an
        absent one takes its default, as for a job queued before the field existed)."""
        return cls(**{f.name: params[f.name] for f in fields(cls) if f.name in params})

    def to_params(self) -> dict[str, Any]:
        """JSON-ready fields (what a queued job stores)."""
        return asdict(self)


@dataclass(frozen=True)
class Rendered:
    """A rendered result: the reply's bytes, its media type, a summary for the job record
    and the (driven) synthesis it came from."""

    body: bytes
    media_type: str
    summary: dict[str, Any]
    synthesis: "Synthesis"


def check(model: "Model", opts: Options) -> Options:
    """Validate ``opts`` against ``model`` where the request enters; returns ``opts``.

    Raises InvalidInput naming the field: an unknown ``output``, ``frames`` the model or the
    output cannot carry (``basis`` is for the curves of a points model), or avatar options the
    model cannot honour (blinks or visemes on a points model, blinks without blink statistics,
    ``seed``/``intensity`` out of range)."""
    from animeme.drive import check_options
    from animeme_formats.outputs import OUTPUT_FORMATS, check_frames

    if opts.output not in OUTPUT_FORMATS:
        raise InvalidInput(f"`output` {opts.output!r} is unknown; allowed: "
                           f"{', '.join(OUTPUT_FORMATS)}")
    check_frames(model, opts.frames, opts.output)
    if (isinstance(opts.idle_s, bool) or not isinstance(opts.idle_s, (int, float))
            or not 0 <= opts.idle_s <= IDLE_MAX_S):
        raise InvalidInput(f"`idle_s` must be seconds in [0, {IDLE_MAX_S:g}], got {opts.idle_s!r}")
    check_options(model, opts.blinks, opts.seed, opts.intensity, opts.channels, opts.blink_rate)
    return opts


def drive_frames(model: "Model", frames, method: str, fps: float,
                 opts: Options) -> "Synthesis":
    """The avatar layer on a chunk of streamed frames (``animeme.stream.Frames``): what ``run``
    does per frame (intensity, ``channels``; visemes read each frame's phone and neighbours).
    Blinks are placed over a whole utterance and are not streamed (``opts.blinks`` not true)."""
    from animeme.drive import drive
    from animeme.synthesis import Synthesis

    phones = [p[:3] for p in frames.phones]
    syn = Synthesis(frames.times, frames.weights, model, phones, [p[3] for p in frames.phones],
                    method, float(fps), float(phones[-1][2]))
    return drive(syn, blinks=False, seed=opts.seed, intensity=opts.intensity,
                 channels=opts.channels)


def run(model: "Model", ref: str, segments: "list[Segment]", opts: Options,
        attach: dict[str, Any] | None = None) -> Rendered:
    """Synthesise ``segments`` with ``model``, put them through the avatar layer and render
    them once, the reply naming the model ``ref`` (``name@version``).

    Parameters
    ----------
    model : the loaded model.
    ref : its resolved reference, named in the curves document.
    segments : validated timed phones (``animeme.segments.Segment``).
    opts : options validated by :func:`check`.
    attach : fields added to the curves document (``text``, ``audio_input``, ...).
    """
    from animeme.drive import drive
    from animeme.synthesis import synthesize
    from animeme_formats.outputs import render

    end = None
    if opts.idle_s > 0 and segments:                   # a clip of idle after the line
        from animeme.segments import Segment

        end = max(s.end for s in segments)
        segments = [*segments, Segment("SIL", end, end + float(opts.idle_s))]
    syn = synthesize(model, segments, fps=opts.fps, method=opts.method, lam=opts.lam,
                     inventory=opts.inventory)
    syn = drive(syn, blinks=opts.blinks, seed=opts.seed, intensity=opts.intensity,
                channels=opts.channels, blink_rate=opts.blink_rate, rest_from=end)
    body, media = render(syn, ref, opts.output, attach, frames=opts.frames)
    summary = {"model": ref, "method": syn.method, "fps": syn.fps,
               "duration": float(syn.duration), "frames": int(len(syn.times)),
               "output": opts.output}
    return Rendered(body, media, summary, syn)
