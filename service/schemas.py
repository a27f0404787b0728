"""Request and response schemas, one family per resource.

Strict where a coercion would hide a client bug: ``"end": false`` or ``"start": "0.1"`` is a
422, not 0 and 0.1. Unknown fields are rejected (a typo such as ``phonems`` is named).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from animeme.params import FPS_MAX, LAM_MAX, METHODS

FPS_MIN = 1.0  # slowest output frame rate the API takes (fps 1e-300 made a 1-frame reply)

MODEL_REF = r"^[A-Za-z0-9][A-Za-z0-9._-]{0,63}(@[A-Za-z0-9]+)?$"
Method = Literal[METHODS]  # type: ignore[valid-type]
# animeme_formats.outputs.OUTPUT_FORMATS, spelled here so that the app starts without numpy
# (tests/api/test_openapi.py holds the two equal)
Output = Literal["curves", "csv", "glb"]
Frames = Literal["full", "basis"]  # animeme_formats.outputs.FRAME_FORMS, likewise
Status = Literal["queued", "running", "succeeded", "failed"]
ChannelSet = Literal["model", "visemes", "both"]  # animeme.drive.CHANNEL_SETS, without numpy


class PhonemeItem(BaseModel):
    """One timed phone: ARPAbet (stress digits optional; the unstressed AH0, IH0, ER0 are the
    reduced vowels AX, IX, AXR, which may also be named so), SIL or SP; seconds."""

    model_config = ConfigDict(strict=True, extra="forbid")

    phoneme: str = Field(min_length=1, max_length=16, examples=["AH0"])
    start: float = Field(examples=[0.0])
    end: float = Field(examples=[0.12])


class SynthesisRequest(BaseModel):
    """Phone timings (or text, or a voice line) in, curves (or CSV/GLB) out; the CLI's
    phonemes.json works.

    Give exactly one of `phonemes`, `text` or `audio` (two, or none, is a 422)."""

    model_config = ConfigDict(strict=True, extra="forbid", json_schema_extra={
        "oneOf": [{"required": ["phonemes"]}, {"required": ["text"]}, {"required": ["audio"]}]})

    phonemes: list[PhonemeItem] | None = Field(None, min_length=1,
                                               description="Timed phones (give this or `text`).")
    text: str | None = Field(None, min_length=1, max_length=5000,
                             description="Plain text (give this or `phonemes`): timings from "
                             "eSpeak NG (the curves reply then carries the speech as WAV in "
                             "`audio`), else from the dictionary and the model's durations.")
    audio: str | None = Field(None, min_length=1, description="A recorded voice line, base64 "
                              "(WAV, FLAC, MP3, OGG/Opus, or a video's audio track; any rate and "
                              "channel count): give this, `phonemes` or `text`. A multipart "
                              "request sends it as the file part `audio` instead.")
    transcript: str | None = Field(None, min_length=1, max_length=5000, description="With "
                                   "`audio`: what is said (forced alignment; the reply's "
                                   "`audio_input` carries words, phones, times and the "
                                   "alignment's confidence). Without it the phones are "
                                   "recognised from the audio.")
    engine: Literal["auto", "espeak-ng", "cmudict"] = "auto"
    voice: str = Field("en-us", pattern=r"^[A-Za-z0-9_+-]{1,32}$",
                       description="eSpeak NG voice (text input only).")
    model: str = Field("default", pattern=MODEL_REF,
                       description="`default`, `name` (newest version) or `name@version`.")
    method: Method = "cstv"
    fps: float = Field(60.0, ge=FPS_MIN, le=FPS_MAX, description="Output frame rate; the "
                       "server's `max_fps` may be lower.")
    output: Output = "curves"
    frames: Frames = Field(
        "full", description="How the curves reply carries the frames: `full` the (T, C) channel "
        "values; `basis` (points models) the basis weights (T, N) and the basis once, `basis: "
        "{x0, B, weights}` with frames = x0 + weights @ B (docs/formats.md): 28 s of a "
        "1434-channel model 0.9 MB instead of 22 MB (the basis itself is ~0.35 MB).")
    lam: float | None = Field(None, ge=0, le=LAM_MAX, description="Override the model's "
                              f"smoothness weight (0 to {LAM_MAX:g}; tuned values lie in "
                              "1e-4..10).")
    inventory: str = Field("phones", pattern=r"^(phones|visemes:[A-Za-z0-9_-]{1,32})$",
                           description="`phones`, or `visemes:SCHEME` for viseme-labelled input.")
    blinks: bool | None = Field(None, description="Add the speaker's blinks (seeded, learned "
                                "from the capture) on eyeBlinkLeft/Right. Default (null): on "
                                "for weights models with blink statistics, off for points models.")
    seed: int = Field(0, ge=0, le=2**31 - 1, description="Seed of the blink layer: the same "
                      "request and seed give the same blinks.")
    blink_rate: float | Literal["speaker"] = Field(
        17.0, description="Blinks per minute (0..60; default 17, closures of ~130 ms, as in "
        "conversation), or `speaker`: the capture speaker's own rate and durations.")
    idle_s: float = Field(0.0, ge=0, le=30, description="Seconds of idle after the line: the "
                          "face at rest, blinking (a clip to loop between lines).")
    intensity: float = Field(1.0, ge=0, le=2, description="Scales the speech channels' "
                             "displacement from neutral (0..2; 1: the capture speaker's).")
    channels: ChannelSet = Field(
        "model", description="Output channels: the model's, the 15 Oculus/Meta visemes "
        "(viseme_sil ... viseme_U), or the model's followed by the visemes (weights models).")
    wait_s: float | None = Field(None, ge=0, description="How long to wait for the result "
                                 "before answering 202 with the job; 0: always a job. "
                                 "Default: the server's `default_wait_s`.")

    @model_validator(mode="after")
    def _one_source(self) -> "SynthesisRequest":
        if sum(x is not None for x in (self.phonemes, self.text, self.audio)) != 1:
            raise ValueError("give exactly one of `phonemes`, `text` or `audio`")
        if self.transcript is not None and self.audio is None:
            raise ValueError("`transcript` goes with `audio`")
        return self


class ErrorDetail(BaseModel):
    type: str
    message: str
    limit: str | None = None


class ErrorResponse(BaseModel):
    error: ErrorDetail


class JobStatusResponse(BaseModel):
    id: str
    kind: Literal["synthesize", "build", "batch"]
    status: Status
    progress: float = Field(ge=0, le=1)
    stage: str
    error: str | None = None
    error_type: str | None = Field(None, description="Class of the error that failed the job.")
    attempts: int
    created_at: float
    started_at: float | None = None
    finished_at: float | None = None
    result_url: str | None = None
    summary: dict[str, Any] = Field(default_factory=dict)


class ModelVersionResponse(BaseModel):
    name: str
    version: str
    ref: str
    default: bool
    builtin: bool
    created: str | None = None
    kind: str | None = None
    channels: list[str] = Field(default_factory=list)
    n_basis: int | None = None
    coverage: dict[str, Any] = Field(default_factory=dict)
    evaluation: dict[str, Any] = Field(default_factory=dict)
    meta: dict[str, Any] = Field(default_factory=dict)


class ModelListResponse(BaseModel):
    default: str
    models: list[ModelVersionResponse]


class ModelResponse(BaseModel):
    name: str
    default: str
    versions: list[ModelVersionResponse]


class DeletedResponse(BaseModel):
    deleted: str


class HealthResponse(BaseModel):
    status: str


class ReadyResponse(BaseModel):
    status: Literal["ready", "not ready"]
    checks: dict[str, str]
