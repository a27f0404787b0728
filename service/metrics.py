"""Prometheus metrics of one app (its own CollectorRegistry, so tests can build many apps).

Requests and latency by route template and status; job durations by kind and where they
ran (``inline`` in the API process, ``queue`` on a worker); queue depth and job counts read
at scrape time; model cache lookups.

``animeme serve`` sets ``PROMETHEUS_MULTIPROC_DIR`` for itself, its uvicorn workers and the
embedded job workers it starts (prometheus-client's multiprocess mode), so ``/metrics``
adds up every process on the host. Remote workers (Redis backend) export their own with
``animeme worker --metrics-port``.
"""

from __future__ import annotations

import os
import time
from typing import Any, Callable, Iterator

from prometheus_client import CollectorRegistry, Counter, Gauge, Histogram, generate_latest
from prometheus_client.core import GaugeMetricFamily
from prometheus_client.registry import Collector
from starlette.types import ASGIApp, Message, Receive, Scope, Send

LATENCY_BUCKETS = (0.001, 0.0025, 0.005, 0.0075, 0.01, 0.015, 0.02, 0.03, 0.05, 0.075, 0.1,
                   0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0)
JOB_BUCKETS = (0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60, 120, 300, 900)


class Metrics:
    def __init__(self, registry: CollectorRegistry | None = None) -> None:
        self.registry = registry or CollectorRegistry()
        r = self.registry
        self.requests = Counter("animeme_http_requests", "HTTP requests",
                                ["route", "method", "status"], registry=r)
        self.latency = Histogram("animeme_http_request_duration_seconds",
                                 "HTTP request latency", ["route", "method"],
                                 buckets=LATENCY_BUCKETS, registry=r)
        self.jobs = Histogram("animeme_job_duration_seconds", "Job run time",
                              ["kind", "where", "outcome"], buckets=JOB_BUCKETS, registry=r)
        self.cache = Counter("animeme_model_cache_lookups", "Model cache lookups",
                             ["result"], registry=r)
        self.streams = Counter("animeme_streams", "WebSocket streams (/v1/stream) by outcome",
                               ["outcome"], registry=r)
        self.streams_open = Gauge("animeme_streams_open", "Open WebSocket streams",
                                  registry=r, multiprocess_mode="livesum")
        self.stream_frames = Counter("animeme_stream_frames", "Frames sent on streams",
                                     registry=r)
        self.live = _LiveCollector()
        r.register(self.live)

    def cache_lookup(self, hit: bool) -> None:
        self.cache.labels("hit" if hit else "miss").inc()

    def observe_job(self, where: str) -> Callable[[str, str, float], None]:
        def observe(kind: str, outcome: str, seconds: float) -> None:
            self.jobs.labels(kind, where, outcome).observe(seconds)

        return observe

    def track_queue(self, depth: Callable[[], int], counts: Callable[[], dict[str, int]]) -> None:
        """Read the queue depth and the job counts at every scrape."""
        self.live.depth, self.live.counts = depth, counts

    def render(self) -> bytes:
        """The Prometheus text: every process's figures in multiprocess mode, else ours."""
        if not os.environ.get("PROMETHEUS_MULTIPROC_DIR"):
            return generate_latest(self.registry)
        from prometheus_client import multiprocess

        merged = CollectorRegistry()
        multiprocess.MultiProcessCollector(merged)
        merged.register(self.live)
        return generate_latest(merged)


class _LiveCollector(Collector):
    """Gauges computed when scraped (they are not per-process values)."""

    def __init__(self) -> None:
        self.depth: Callable[[], int] | None = None
        self.counts: Callable[[], dict[str, int]] | None = None

    def collect(self) -> Iterator[GaugeMetricFamily]:
        if self.depth is not None:
            yield GaugeMetricFamily("animeme_queue_depth", "Messages waiting in the queue",
                                    value=float(_safe(self.depth, float("nan"))))
        if self.counts is not None:
            g = GaugeMetricFamily("animeme_jobs", "Jobs by status (embedded store: all; "
                                  "Redis store: running)", labels=["status"])
            for status, n in sorted((_safe(self.counts, {}) or {}).items()):
                g.add_metric([status], float(n))
            yield g


def _safe(fn: Callable[[], Any], default: Any) -> Any:
    try:
        return fn()
    except Exception:
        return default


class MetricsMiddleware:
    """Counts requests and times them by route template (``/v1/jobs/{job_id}``)."""

    def __init__(self, app: ASGIApp, metrics: Metrics) -> None:
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        t0 = time.perf_counter()
        status = [500]

        async def send_wrapper(message: Message) -> None:
            if message["type"] == "http.response.start":
                status[0] = message["status"]
            await send(message)

        try:
            await self.app(scope, receive, send_wrapper)
        finally:
            route = scope.get("route")
            path = getattr(route, "path", None) or ("static" if route is not None else "unmatched")
            method = scope.get("method", "")
            self.metrics.latency.labels(path, method).observe(time.perf_counter() - t0)
            self.metrics.requests.labels(path, method, str(status[0])).inc()
