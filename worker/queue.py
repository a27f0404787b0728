"""The queue adapter: a huey instance on SQLite (embedded) or Redis, and key constants.

huey was chosen because one small, well-kept library gives both backends behind the same
task code (``SqliteHuey`` needs no server; ``RedisHuey`` scales out to any number of
``animeme worker`` processes), runs workers as threads or processes, and has no broker
daemon of its own. huey's messages only carry a job id; status, progress and results live
in ``worker.jobs`` so they can be read, retried and reaped the same way on both backends.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

# Every Redis key animeme writes starts with this (huey's own keys are named after the
# queue name, which defaults to the same word).
KEY_PREFIX = "animeme"
TASK_NAME = "animeme.run_job"
# Builds have a queue of their own (``{queue name}-builds``) and consumer threads of their
# own in every worker process: a build (minutes) never holds up a queued synthesis.
BUILD_QUEUE_SUFFIX = "-builds"


def make_huey(redis_url: str | None, data_dir: Path | str, name: str = KEY_PREFIX) -> Any:
    """A huey instance for the backend: RedisHuey at ``redis_url``, else SqliteHuey in
    ``data_dir/queue.db``. Results are not stored by huey (the job store holds them)."""
    if redis_url:
        from huey import RedisHuey

        return RedisHuey(name=name, url=redis_url, results=False, utc=True)
    from huey import SqliteHuey

    path = Path(data_dir)
    path.mkdir(parents=True, exist_ok=True)
    return SqliteHuey(name=name, filename=str(path / "queue.db"), results=False, utc=True,
                      timeout=30)


def register_task(huey: Any, fn: Callable[[str], None]) -> Any:
    """Register ``fn(job_id)`` on ``huey`` under a fixed name; returns the task wrapper."""
    return huey.task(name=TASK_NAME)(fn)


def queue_depth(huey: Any) -> int:
    """Messages waiting in the queue."""
    return int(huey.pending_count())
