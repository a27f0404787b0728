"""The exception hierarchy shared by every part of animeme.

Only ``service/`` knows HTTP: it maps each class to a status code. Messages name the bad
field or value and, where there is a closed set, list what is allowed.
"""


class AnimemeError(Exception):
    """Base class of every error animeme raises on purpose."""


class InvalidInput(AnimemeError, ValueError):
    """A caller sent something malformed: the message names the field and what is allowed."""


class CorpusError(InvalidInput):
    """A corpus on disk (or being ingested) is malformed; the message names the utterance."""


class ModelNotFound(AnimemeError, LookupError):
    """No model of that name, version or path; the message lists the available ones."""


class ModelFormatError(AnimemeError):
    """A file is not an animeme model, is of an unsupported version, or is corrupt."""


class JobNotFound(AnimemeError, LookupError):
    """No job with that id."""


class SolverError(AnimemeError):
    """The numeric solve failed (it should not for validated input)."""


class CaptureError(AnimemeError):
    """Video capture cannot run (missing model bundle, unreadable video...)."""
