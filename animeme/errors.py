"""The exception hierarchy shared by every part of animeme.

Messages name the bad field or value and, where there is a closed set, list what is allowed.
Each class carries the HTTP status the service answers it with (``status_code``); the
method never reads it, and ``service/`` has one handler that does (a subclass inherits its
parent's status). A job that fails stores its exception's class name (``error_type``), and
``error_class`` finds the class again: the status of a failed job is never parsed from its
message.
"""


class AnimemeError(Exception):
    """Base class of every error animeme raises on purpose."""

    status_code = 500

    def details(self) -> dict:
        """Extra fields of the error body (e.g. the ``limit`` a request went past)."""
        return {}


class InvalidInput(AnimemeError, ValueError):
    """A caller sent something malformed: the message names the field and what is allowed."""

    status_code = 422


class LimitExceeded(InvalidInput):
    """A request goes past a configured limit (a service setting); ``limit`` names the setting."""

    def __init__(self, limit: str, message: str, status_code: int | None = None) -> None:
        super().__init__(message)
        self.limit = limit
        if status_code is not None:
            self.status_code = status_code

    def details(self) -> dict:
        return {"limit": self.limit}


class CorpusError(InvalidInput):
    """A corpus on disk (or being ingested) is malformed; the message names the utterance."""


class FrameMismatch(InvalidInput):
    """A points corpus does not fit a model's face frame: another face or landmark layout.

    The message and ``details()`` give the stable-point residual (mm) and the limit."""

    def __init__(self, message: str, residual_mm: float, limit_mm: float) -> None:
        super().__init__(message)
        self.residual_mm, self.limit_mm = residual_mm, limit_mm

    def details(self) -> dict:
        residual = self.residual_mm if self.residual_mm != float("inf") else None
        return {"residual_mm": residual, "limit_mm": self.limit_mm}


class OtherFace(InvalidInput):
    """A points corpus does not fit a model's basis (``animeme.projection``): another speaker.

    The message and ``details()`` give the projection error, the model's floor and the limit."""

    def __init__(self, message: str, error_mm: float, floor_mm: float, limit_mm: float) -> None:
        super().__init__(message)
        self.error_mm, self.floor_mm, self.limit_mm = error_mm, floor_mm, limit_mm

    def details(self) -> dict:
        return {"projection_error_mm": self.error_mm, "floor_mm": self.floor_mm,
                "limit_mm": self.limit_mm}


class ModelNotFound(AnimemeError, LookupError):
    """No model of that name, version or path; the message lists the available ones."""

    status_code = 404


class ModelFormatError(AnimemeError):
    """A file is not an animeme model, is of an unsupported version, or is corrupt."""


class JobNotFound(AnimemeError, LookupError):
    """No job with that id."""

    status_code = 404


class SolverError(AnimemeError):
    """The numeric solve failed (it should not for validated input)."""


class CaptureError(AnimemeError):
    """Video capture cannot run (missing model bundle, unreadable video...)."""


class AudioError(InvalidInput):
    """Audio input that cannot be animated; each subclass says why (all 422)."""


class UndecodableAudio(AudioError):
    """The bytes are not audio any decoder here reads (or hold no audio stream)."""


class SilentAudio(AudioError):
    """The audio holds no speech: silence (or near-silence) only."""


class TranscriptMismatch(AudioError):
    """The transcript does not match the audio: the alignment failed or is implausible."""


def error_class(name: str | None) -> type[AnimemeError] | None:
    """The AnimemeError subclass called ``name`` among those imported, or None."""
    todo = [AnimemeError]
    while todo:
        cls = todo.pop()
        if cls.__name__ == name:
            return cls
        todo += cls.__subclasses__()
    return None


def redact_paths(message: str, roots: dict[str, str]) -> str:
    """``message`` with each directory of ``roots`` (as given and resolved) replaced by its
    label: what a server shows a remote caller, who must not learn its file layout
    (``{"/srv/models/.uploads/ab12": "", "/srv/models": "<models>"}``; longest first)."""
    import os

    pairs = []
    for root, label in roots.items():
        for form in {str(root), os.path.realpath(root), os.path.abspath(root)}:
            if form and form not in (".", "/"):
                pairs.append((form.rstrip("/"), label))
    for form, label in sorted(pairs, key=lambda p: -len(p[0])):
        message = message.replace(form + "/", f"{label}/" if label else "").replace(form, label or ".")
    return message
