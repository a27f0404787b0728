"""Backpressure: a request that needs the queue is refused while the backlog is too deep.

Beyond ``max_queue_depth`` messages waiting, a synthesis that would be queued gets 429 and
an upload (a build) 503, both with ``Retry-After`` and the JSON error body naming the
limit. Inline synthesis never touches the queue and is never refused for it.
"""

from __future__ import annotations

from service.errors import LimitExceeded
from service.runtime import Runtime
from worker.jobs import unavailable_as
from worker.queue import queue_depth

RETRY_AFTER_S = {"synthesize": 2, "build": 60}
STATUS = {"synthesize": 429, "build": 503}


class QueueFull(LimitExceeded):
    """The queue holds ``max_queue_depth`` jobs or more; try again after ``retry_after``."""

    def __init__(self, message: str, status_code: int, retry_after: int) -> None:
        super().__init__("max_queue_depth", message, status_code)
        self.retry_after = retry_after


def check_backlog(rt: Runtime, kind: str) -> None:
    """Raise QueueFull when the queue is at or past ``max_queue_depth`` (0: no limit)."""
    limit = rt.settings.max_queue_depth
    if limit <= 0:
        return
    with unavailable_as("queue"):  # Redis down: 503 StoreUnavailable, not a 500
        depth = queue_depth(rt.ctx.huey)
    if depth >= limit:
        raise QueueFull(f"the queue holds {depth} waiting jobs (limit `max_queue_depth` is "
                        f"{limit}); retry after {RETRY_AFTER_S[kind]} s", STATUS[kind],
                        RETRY_AFTER_S[kind])
