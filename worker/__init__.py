"""The queue: job records, the huey adapter, and the job functions that run on it.

``worker.jobs`` keeps job records (status, progress, heartbeats, results) on SQLite or Redis;
``worker.queue`` is huey on either backend; ``worker.tasks`` holds the job functions, the
heartbeats, the reaper and the consumer loop. The solve a job runs is the method's
(``animeme.synthesis``), not this package's.
"""
