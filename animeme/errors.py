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


class CorpusError(InvalidInput):
    """A corpus on disk (or being ingested) is malformed; the message names the utterance."""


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
