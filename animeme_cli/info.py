"""``animeme info MODEL``: kind, channels, coverage, training size, the avatar layer."""

from __future__ import annotations

import json

from animeme_cli.common import load_model


def register(sub) -> None:
    """Add ``info`` to an argparse ``add_subparsers()`` object."""
    i = sub.add_parser("info", help="model summary and context coverage")
    i.add_argument("model", nargs="?", default="default")
    i.add_argument("--json", action="store_true")
    i.set_defaults(func=run)


def run(args) -> int:
    """Print the model's summary (or JSON with ``--json``)."""
    model = load_model(args.model)[1]
    info = model.info()
    if args.json:
        print(json.dumps(info | {"meta": {k: v for k, v in model.meta.items() if k != "mesh_faces"}},
                         default=float))
        return 0
    for k, v in info.items():
        if k != "avatar":                        # one line per channel below
            print(f"{k:>18}: {v}")
    inv = model.inventories["phones"]
    print(f"{'coverage':>18}: {len(inv.triphone.keys)} triphones "
          f"({int((inv.triphone.count >= 2).sum())} with >= 2), {len(inv.biphone.keys)} left "
          f"biphones ({int((inv.biphone.count >= 2).sum())} with >= 2), {len(inv.phone.keys)} phones")
    if model.meta.get("attribution"):
        print(f"{'attribution':>18}: {model.meta['attribution']}")
    for line in _avatar_lines(model):
        print(line)
    return 0


def _avatar_lines(model) -> list[str]:
    """A weights model's channels, one line each: its role (speech or rest, and why)."""
    from animeme.avatar import speech_mask

    if model.kind != "weights":
        return []
    av = model.avatar
    if av is None:
        speech = speech_mask(model)
        return [f"{'channels':>18}: no avatar layer (built before it existed): "
                f"{int(speech.sum())} non-eye/brow channels driven, no blinks"]
    lines = [f"{'speech channels':>18}: {int(av.speech.sum())} of {len(model.channels)} "
             f"(held-out R^2 >= {av.threshold:g}, never the eyes or brows); output is "
             "clip(score - rest, 0, 1)"]
    for c, rest, why in zip(model.channels, model.neutral, av.reasons(model.channels)):
        lines.append(f"{c:>18}: rest {rest:.3f}, {why}")
    b = av.blinks
    if b is not None:
        lines.append(f"{'blinks':>18}: {60 * b.rate_hz:.1f}/min (speaker range {60 * b.rate_lo:.1f}-"
                     f"{60 * b.rate_hi:.1f}), half-height width {1000 * b.dur_median_s:.0f} ms median "
                     f"(log sd {b.dur_log_sd:.2f}), {100 * b.pause_share:.0f} % in pauses; from "
                     f"{b.n_blinks} blinks in {b.seconds:.0f} s of capture")
    return lines
