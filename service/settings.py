"""The one settings object (pydantic-settings, environment prefix ``ANIMEME_``).

Every limit the service enforces is a field here, and its error names the field, e.g.
``max_duration_s``. Tests build ``Settings(...)`` directly and pass it to ``create_app``.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

from animeme.params import FPS_MAX

Scope = Literal["synthesize", "admin"]
SCOPES: tuple[str, ...] = ("synthesize", "admin")
LOOPBACK_HOSTS = ("localhost", "127.0.0.1", "::1")


# the most phones a streamed frame may wait for (``stream_context_phones``, ``start``'s own)
STREAM_CONTEXT_PHONES_MAX = 8


class Settings(BaseSettings):
    """animeme service settings; each field is read from ``ANIMEME_<FIELD>``."""

    model_config = SettingsConfigDict(env_prefix="ANIMEME_", extra="ignore")

    # storage
    data_dir: Path = Field(default_factory=lambda: Path.cwd() / "var",
                           description="Queue and job databases (embedded backend), uploads.")
    model_dir: Path | None = Field(None, description="Model registry; default DATA_DIR/models.")
    builtin_model_dir: Path | None = Field(None, description="Built-in models; default the package's.")

    # queue
    redis_url: str | None = Field(None, description="Use Redis (huey RedisHuey) for queue and jobs.")
    queue_name: str = "animeme"
    api_workers: int = Field(1, ge=1, le=64, description="uvicorn processes `animeme serve` "
                             "runs (2 on a 2-core box reaches the latency targets).")
    embedded_workers: int = Field(1, ge=0, le=32,
                                  description="`animeme serve` starts this many worker processes "
                                  "on the embedded (SQLite) queue.")
    worker_threads: int = Field(1, ge=1, le=64, description="Job threads per worker process.")
    worker_status_file: Path | None = Field(None, description="Set by `animeme serve`: where "
                                            "its embedded-worker supervisor reports (/readyz).")
    job_stale_s: float = Field(30.0, gt=0, description="A running job whose worker sent no "
                               "heartbeat for this long is retried or failed.")
    job_heartbeat_s: float = Field(2.0, gt=0)
    job_max_attempts: int = Field(2, ge=1, le=10)
    job_ttl_s: float = Field(7 * 86400.0, gt=0, description="Finished jobs are kept this long.")
    result_ttl_s: float = Field(86400.0, gt=0, description="Results of finished jobs are kept "
                                "this long (at most `job_ttl_s`); then 410.")
    max_results_bytes: int = Field(1 << 30, ge=0, description="Stored results (compressed) are "
                                   "kept within this many bytes, the oldest read ones dropped "
                                   "first; unread ones filling it: new jobs answer 503.")
    max_job_records: int = Field(100_000, ge=1, description="Finished job records are kept "
                                 "within this count (besides `job_ttl_s`), the oldest dropped "
                                 "first, never one whose result nobody has read.")
    job_maintain_s: float = Field(60.0, gt=0, description="How often retention and the result "
                                  "cap are applied (off the event loop, in small batches).")

    # synthesis in the API process (see docs/service.md: latency)
    inline_max_duration_s: float = Field(
        10.0, ge=0, description="Synthesis requests up to this long run in the API process "
        "(no queue round trip); 0 sends every request through the queue.")

    # auth
    api_keys: Annotated[dict[str, list[Scope]], NoDecode] = Field(
        default_factory=dict,
        description="`KEY:scope+scope,KEY2:scope` or a JSON object {key: [scopes]}; "
        "empty: open mode, localhost only.")
    allowed_hosts: Annotated[list[str], NoDecode] = Field(
        default_factory=list,
        description="Host header names (no port) the service answers, comma-separated; `*`: "
        "any. Empty: the loopback names (localhost, 127.0.0.1, ::1) in open mode, any with "
        "keys. Another Host is a 400 (DNS rebinding).")
    allowed_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list,
        description="Origins (`https://app.example:8443`) besides the service's own whose "
        "pages may POST or DELETE, comma-separated. A browser request from any other "
        "origin is a 403; requests without `Origin` (curl, backends) are not affected.")
    max_queue_depth: int = Field(
        1000, ge=0, description="Queued (not yet running) jobs beyond which a request that "
        "needs the queue gets 429 with `Retry-After` (builds: 503); 0: no limit.")

    # limits
    max_duration_s: float = Field(120.0, gt=0, description="Longest utterance accepted.")
    max_phonemes: int = Field(4000, ge=1, description="Most phonemes in one request.")
    max_fps: float = Field(240.0, gt=0, le=FPS_MAX,
                           description="Highest `fps` accepted (at most the method's own bound).")
    max_output_values: int = Field(2_000_000, ge=1, description="Most values (frames x "
                                   "channels) one result may hold; checked before any work.")
    max_text_chars: int = Field(5000, ge=1, description="Longest `text` accepted.")
    max_request_bytes: int = Field(4 * 2**20, ge=1, description="Largest synthesis request body.")
    max_upload_bytes: int = Field(512 * 2**20, ge=1, description="Largest corpus archive.")
    max_unpacked_bytes: int = Field(4 * 2**30, ge=1,
                                    description="Largest total size an archive may unpack to.")
    max_archive_members: int = Field(100_000, ge=1)
    max_compression_ratio: float = Field(200.0, gt=1,
                                         description="Unpacked/packed ratio above which an "
                                         "archive is taken for a zip bomb.")
    max_audio_s: float = Field(120.0, gt=0, description="Longest voice line (`audio`) accepted, "
                               "in seconds of audio.")
    max_audio_bytes: int = Field(32 * 2**20, ge=1, description="Largest `audio` file part of a "
                                 "multipart synthesis request (JSON requests, base64 audio "
                                 "included, stay within `max_request_bytes`).")
    max_batch_bytes: int = Field(256 * 2**20, ge=1, description="Largest voice-line batch "
                                 "archive (`POST /v1/synthesize/batch`).")
    max_batch_lines: int = Field(1000, ge=1, description="Most voice lines in one batch.")
    default_wait_s: float = Field(10.0, ge=0)
    max_wait_s: float = Field(60.0, ge=0, description="Longest `wait_s` a request may ask for.")
    max_streams: int = Field(200, ge=1, description="Most open `/v1/stream` sockets per process.")
    max_stream_message_bytes: int = Field(256 * 1024, ge=1, description="Largest message a "
                                          "stream client may send.")
    stream_context_phones: Annotated[int, Field(ge=0, le=STREAM_CONTEXT_PHONES_MAX)] | Literal["all"] = Field(
        "all", description="Phones that must follow the phone owning a streamed frame before it "
        "is sent (`all`: every phone its context reads; docs/service.md, Streaming).")
    stream_final_ahead: float = Field(1.0, ge=0, le=1, description="Share of the look-ahead "
                                      "after a streamed frame whose data must be final too.")
    stream_idle_timeout_s: float = Field(30.0, gt=0, description="A stream that sends nothing "
                                         "this long is closed (1008).")
    stream_send_timeout_s: float = Field(10.0, gt=0, description="A stream whose client reads "
                                         "none of its frames this long is dropped (1008).")

    @field_validator("api_keys", mode="before")
    @classmethod
    def _parse_keys(cls, v: object) -> object:
        if isinstance(v, str):
            v = v.strip()
            if not v:
                return {}
            if v.startswith("{"):
                return json.loads(v)
            out: dict[str, list[str]] = {}
            for item in v.split(","):
                key, _, scopes = item.strip().partition(":")
                if key:
                    out[key] = [s for s in scopes.split("+") if s] or ["synthesize"]
            return out
        return v

    @field_validator("allowed_hosts", "allowed_origins", mode="before")
    @classmethod
    def _parse_list(cls, v: object) -> object:
        if isinstance(v, str):
            v = v.strip()
            return json.loads(v) if v.startswith("[") else [x.strip() for x in v.split(",")
                                                            if x.strip()]
        return v

    @property
    def hosts(self) -> frozenset[str]:
        """The Host names answered (lower case; ``*`` for any)."""
        if self.allowed_hosts:
            return frozenset(h.lower().strip("[]") for h in self.allowed_hosts)
        return frozenset(LOOPBACK_HOSTS) if self.open_mode else frozenset({"*"})

    @property
    def models_path(self) -> Path:
        return self.model_dir or self.data_dir / "models"

    @property
    def open_mode(self) -> bool:
        return not self.api_keys

    @property
    def backend(self) -> str:
        return "redis" if self.redis_url else "sqlite"


@lru_cache
def get_settings() -> Settings:
    """The process's settings from the environment (tests pass their own to create_app)."""
    return Settings()
