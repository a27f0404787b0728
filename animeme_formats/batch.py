"""A batch of voice lines (a folder: ``LINE.wav`` + optional ``LINE.txt``) -> one result per line.

The same code runs the CLI's ``animeme synthesize --audio-dir DIR -o OUTDIR`` and the API's
batch job: each line is decoded, aligned to its script (or recognised without one),
synthesised and rendered by the one pipeline (``animeme_formats.pipeline``, the avatar
layer included: a line's result is the bytes the same line gives alone); a line that fails
gets its error (type and message) in the report and never stops the rest.
``write(name, data)`` stores each result (a file in OUTDIR, or a zip member).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from animeme.errors import AnimemeError, InvalidInput
from animeme_formats.pipeline import Options, run

AUDIO_SUFFIXES = (".wav", ".flac", ".mp3", ".ogg", ".opus", ".oga", ".m4a", ".aac", ".aiff",
                  ".aif", ".mp4", ".m4v", ".mov", ".webm", ".mkv")
EXTENSIONS = {"curves": ".json", "csv": ".csv", "glb": ".glb"}
REPORT = "report.json"


@dataclass(frozen=True)
class Line:
    """One voice line: ``name`` (its path below the batch folder, without suffix), its audio
    file and the transcript file next to it (``LINE.txt``), if any."""

    name: str
    audio: Path
    transcript: Path | None


def discover_lines(folder: str | Path) -> list[Line]:
    """The voice lines below ``folder`` (any depth), sorted by name; hidden files and macOS
    ``__MACOSX`` folders are ignored. Raises InvalidInput when there is none, or two audio
    files share a name."""
    root = Path(folder)
    if not root.is_dir():
        raise InvalidInput(f"`audio-dir` {root} is not a folder")
    lines: dict[str, Line] = {}
    for p in sorted(root.rglob("*")):
        rel = p.relative_to(root)
        if not p.is_file() or p.suffix.lower() not in AUDIO_SUFFIXES or any(
                part.startswith(".") or part == "__MACOSX" for part in rel.parts):
            continue
        name = rel.with_suffix("").as_posix()
        if name in lines:
            raise InvalidInput(f"two audio files for the line {name!r}: "
                               f"{lines[name].audio.name} and {p.name}")
        txt = p.with_suffix(".txt")
        lines[name] = Line(name, p, txt if txt.is_file() else None)
    if not lines:
        raise InvalidInput(f"no voice lines in the batch: expected audio files "
                           f"({', '.join(AUDIO_SUFFIXES)}), each with an optional LINE.txt")
    return list(lines.values())


def run_batch(lines: list[Line], model: Any, model_ref: str, *, write: Callable[[str, bytes], None],
              options: Options = Options(), max_s: float | None = None,
              progress: Callable[[float, str], None] | None = None) -> dict[str, Any]:
    """Animate every line through the one pipeline (``animeme_formats.pipeline.run``, with
    ``options`` as the caller validated them by ``pipeline.check``); returns the report (also
    written as ``report.json``).

    Report: ``lines``, ``succeeded``, ``failed``, ``output``, ``model``, ``seconds`` (wall),
    ``audio_seconds`` and ``items`` (per line: ``line``, ``ok``, ``output`` or ``error``
    {``type``, ``message``}, ``path``, ``duration``, ``confidence``).
    """
    import json

    t0 = time.perf_counter()
    items = []
    for k, line in enumerate(lines):
        if progress is not None:
            progress(k / len(lines), f"line {k + 1} of {len(lines)}: {line.name}")
        items.append(_one(line, model, model_ref, write, options, max_s))
    ok = sum(1 for i in items if i["ok"])
    report = {"lines": len(items), "succeeded": ok, "failed": len(items) - ok,
              "output": options.output, "model": model_ref,
              "seconds": round(time.perf_counter() - t0, 3),
              "audio_seconds": round(sum(i.get("duration") or 0.0 for i in items), 3),
              "items": items}
    write(REPORT, json.dumps(report, indent=1).encode())
    if progress is not None:
        progress(1.0, f"{ok} of {len(items)} lines done")
    return report


def read_transcript(path: Path | None) -> str | None:
    """The transcript in ``path`` (UTF-8, stripped; None for no file or an empty one)."""
    if path is None:
        return None
    try:
        return path.read_text(encoding="utf-8").strip() or None
    except UnicodeDecodeError:
        raise InvalidInput(f"{path.name} is not UTF-8 text") from None


def _one(line: Line, model: Any, model_ref: str, write, options: Options,
         max_s: float | None) -> dict[str, Any]:
    from animeme_formats.audio import audio_to_segments

    item: dict[str, Any] = {"line": line.name, "ok": False}
    try:
        res = audio_to_segments(line.audio.read_bytes(), model,
                                transcript=read_transcript(line.transcript), max_s=max_s)
        item |= {"path": res.path, "duration": round(res.duration, 4),
                 "confidence": None if res.confidence is None else round(res.confidence, 4)}
        out = run(model, model_ref, res.segments, options, {"audio_input": res.summary()})
        name = line.name + EXTENSIONS[options.output]
        write(name, out.body)
        item |= {"ok": True, "output": name}
    except AnimemeError as exc:
        item["error"] = {"type": type(exc).__name__, "message": str(exc)}
    except Exception as exc:  # one broken line never stops the rest
        item["error"] = {"type": "InternalError", "message": f"{type(exc).__name__}: {exc}"}
    return item
