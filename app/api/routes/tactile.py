"""Slip detection on an uploaded tactile recording (issue 15): the JSON of ``sketchbot tactile detect``."""

from __future__ import annotations

import base64
from enum import StrEnum
from typing import Annotated, Any

from fastapi import APIRouter, Depends, File, Query, UploadFile
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field

from app.api.deps import get_settings
from app.api.schemas import Problem
from app.errors import TooLargeError
from app.settings import Settings

router = APIRouter(prefix="/api/tactile", tags=["tactile"])
_PROBLEM = {"model": Problem, "content": {"application/problem+json": {}}}
#: Bytes of a multipart body beyond the file itself (boundaries, part headers) allowed by the body limit.
MULTIPART_SLACK = 64 * 1024


class TactileMethod(StrEnum):
    correlation = "correlation"
    integer = "integer"
    force = "force"
    flow = "flow"


class TactileTrackOut(BaseModel):
    """Per-frame columns (one list per quantity) plus the onset, as ``sketchbot tactile detect --json``."""

    schema_: str = Field(alias="schema", examples=["sketchbot.tactile/1"])
    method: str
    frames: int
    rate_hz: float
    shape: list[int] = Field(description="[M, N] of the pad; M is the long side (vertical)")
    threshold: float = Field(description="What f1 is compared with (eps for the correlation methods)")
    onset_s: float | None = Field(description="Time of the first frame flagged as slipping, or null")
    time_s: list[float]
    coefficient: list[float] = Field(description="Correlation coefficient r of eq. 5.1 per frame")
    f1: list[float] = Field(description="|F[1]| of eq. 5.2 per frame")
    slip: list[bool]
    displacement_mm: list[list[float]] = Field(description="Cumulative [vertical, horizontal] per frame (mm)")
    velocity_mm_s: list[list[float]] = Field(description="[vertical, horizontal] per frame (mm/s)")
    decorrelated: list[bool] | None = Field(
        None, description="Eq. 5.2's flag alone per frame (correlation methods): slip also needs the patch to move"
    )
    reference_frames: list[int] | None = Field(
        None, description="Frames eq. 5.1 took as its reference (correlation methods): it moves after each slip"
    )
    plot_png: str | None = Field(None, description="The plots as a data: URL (PNG) when plot=true")


@router.post(
    "/detect",
    response_class=JSONResponse,
    responses={200: {"model": TactileTrackOut, "description": "The per-frame record"}, 413: _PROBLEM, 422: _PROBLEM},
)
def detect(
    settings: Annotated[Settings, Depends(get_settings)],
    file: Annotated[UploadFile, File(description=".npy (T, M, N) or .csv (a time column and M·N values per row)")],
    rate: Annotated[
        float | None, Query(gt=0, le=1e7, description="Sampling rate in Hz (a CSV's time column gives it)")
    ] = None,
    k: Annotated[int, Query(ge=2, le=1024, description="Coefficients per FFT, K (eq. 5.2)")] = 4,
    eps: Annotated[float, Query(gt=0, le=1e6, description="Threshold on |F[1]| (eq. 5.2)")] = 5e-3,
    taxel_mm: Annotated[float, Query(gt=0, le=1e3, description="Taxel pitch in mm (eq. 5.4)")] = 3.4,
    shape: Annotated[str, Query(pattern=r"^\d{1,4}[xX]\d{1,4}$", description="A CSV's pad shape MxN")] = "14x6",
    method: Annotated[TactileMethod, Query(description="Ours, the seed's integer peak, or a baseline")] = (
        TactileMethod.correlation
    ),
    noise: Annotated[
        float | None,
        Query(ge=0, le=1e100, description="The sensor's noise per taxel in the signal's unit (default: estimated)"),
    ] = None,
    plot: Annotated[bool, Query(description="Add the plots (PNG data: URL) to the answer")] = False,
) -> JSONResponse:
    """Slip flag (eq. 5.1-5.2), cumulative displacement (eq. 5.3-5.4) and velocity (eq. 5.5-5.6) per frame.

    A plain ``def``: FastAPI runs it on its thread pool, so the detection does not block the event loop.
    """
    from app.tactile import recording
    from app.tactile.slip import SlipParams, detect_with

    limit = settings.tactile_max_upload_bytes
    data = file.file.read(limit + 1)
    if len(data) > limit:
        raise TooLargeError(f"{file.filename or 'the recording'} is over the limit of {limit} bytes")
    rec = recording.read_recording(
        data, file.filename or "recording.npy", rate, recording.parse_shape(shape), max_bytes=limit
    )
    track = detect_with(method.value, rec.frames, rec.rate_hz, SlipParams(k=k, eps=eps, taxel_mm=taxel_mm, noise=noise),
                        time_s=rec.time_s)
    doc: dict[str, Any] = track.to_json()
    doc["rate_hz"] = rec.rate_hz
    doc["shape"] = list(rec.frames.shape[1:])
    if plot:
        from app.tactile.plots import plot_track

        png = plot_track(track, title=f"{file.filename or 'recording'} ({track.method})")
        doc["plot_png"] = "data:image/png;base64," + base64.b64encode(png).decode("ascii")
    return JSONResponse(doc)
