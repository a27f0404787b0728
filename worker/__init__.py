"""The queue: job records (``worker.jobs``: SQLite or Redis), huey (``worker.queue``), the job
functions (``worker.job_functions``), the runner (``worker.runner``: heartbeats, one job) and the
reaper (``worker.reaper``: stale jobs, retention, the consumer loop). The solve a job runs is the
method's (``animeme.synthesis``), not this package's.
"""
