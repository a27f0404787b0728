"""Queue jobs: synthesis, voice-line batches and model builds, the same code on the embedded
and Redis backends.

The names other code imports, from the modules that hold them:
``worker.job_functions`` (what a job does), ``worker.runner`` (claiming, heartbeats,
recording the outcome: ``QueueConfig``, ``WorkerContext``, ``run_job``) and
``worker.reaper`` (the reaper, retention and the ``animeme worker`` loop).
"""

from __future__ import annotations

from worker.job_functions import (JobContext, JobLost, batch_job, build_job, existing_frame,
                                  find_corpus_root, synthesize_job)
from worker.reaper import (BEAT_STALE_S, OutageLogFilter, beat_path, install_outage_log_filter,
                           maintain, reap, resend_stranded, run_consumer, start_reaper)
from worker.runner import Heartbeat, QueueConfig, WorkerContext, public_error, run_job

__all__ = ["BEAT_STALE_S", "Heartbeat", "JobContext", "JobLost", "OutageLogFilter", "QueueConfig", "WorkerContext",
           "batch_job", "beat_path", "build_job", "existing_frame", "find_corpus_root",
           "install_outage_log_filter", "maintain", "public_error", "reap", "resend_stranded",
           "run_consumer", "run_job", "start_reaper", "synthesize_job"]
