"""Request and response schemas, one family per resource.

Strict where a coercion would hide a client bug: ``"end": false`` or ``"start": "0.1"`` is a
422, not 0 and 0.1. Unknown fields are rejected (a typo such as ``phonems`` is named).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from animeme.params import FPS_MAX, LAM_MAX, METHODS

MODEL_REF = r"^[A-Za-z0-9][A-Za-z0-9._-]{0,63}(@[A-Za-z0-9]+)?$"
Method = Literal[METHODS]  # type: ignore[valid-type]
# animeme_formats.outputs.OUTPUT_FORMATS, spelled here so that the app starts without numpy
# (tests/api/test_openapi.py holds the two equal)
Output = Literal["curves", "csv", "glb"]
Status = Literal["queued", "running", "succeeded", "failed"]


class PhonemeItem(BaseModel):
    """One timed phone: ARPAbet (stress digits optional), SIL or SP; seconds."""

    model_config = ConfigDict(strict=True, extra="forbid")

    phoneme: str = Field(min_length=1, max_length=16, examples=["AH0"])
    start: float = Field(examples=[0.0])
    end: float = Field(examples=[0.12])


class SynthesisRequest(BaseModel):
    """Phone timings (or text) in, curves (or CSV/GLB) out; the CLI's phonemes.json works.

    Give exactly one of `phonemes` or `text` (both, or neither, is a 422)."""

    model_config = ConfigDict(strict=True, extra="forbid", json_schema_extra={
        "oneOf": [{"required": ["phonemes"]}, {"required": ["text"]}]})

    phonemes: list[PhonemeItem] | None = Field(None, min_length=1,
                                               description="Timed phones (give this or `text`).")
    text: str | None = Field(None, min_length=1, max_length=5000,
                             description="Plain text (give this or `phonemes`): timings from "
                             "eSpeak NG (the curves reply then carries the speech as WAV in "
                             "`audio`), else from the dictionary and the model's durations.")
    engine: Literal["auto", "espeak-ng", "cmudict"] = "auto"
    voice: str = Field("en-us", pattern=r"^[A-Za-z0-9_+-]{1,32}$",
                       description="eSpeak NG voice (text input only).")
    model: str = Field("default", pattern=MODEL_REF,
                       description="`default`, `name` (newest version) or `name@version`.")
    method: Method = "cstv"
    fps: float = Field(60.0, gt=0, le=FPS_MAX, description="Output frame rate; the server's "
                       "`max_fps` may be lower.")
    output: Output = "curves"
    lam: float | None = Field(None, ge=0, le=LAM_MAX, description="Override the model's "
                              f"smoothness weight (0 to {LAM_MAX:g}; tuned values lie in "
                              "1e-4..10).")
    inventory: str = Field("phones", pattern=r"^(phones|visemes:[A-Za-z0-9_-]{1,32})$",
                           description="`phones`, or `visemes:SCHEME` for viseme-labelled input.")
    wait_s: float | None = Field(None, ge=0, description="How long to wait for the result "
                                 "before answering 202 with the job; 0: always a job. "
                                 "Default: the server's `default_wait_s`.")

    @model_validator(mode="after")
    def _one_source(self) -> "SynthesisRequest":
        if (self.phonemes is None) == (self.text is None):
            raise ValueError("give exactly one of `phonemes` or `text`")
        return self


class ErrorDetail(BaseModel):
    type: str
    message: str
    limit: str | None = None


class ErrorResponse(BaseModel):
    error: ErrorDetail


class JobStatusResponse(BaseModel):
    id: str
    kind: Literal["synthesize", "build"]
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
