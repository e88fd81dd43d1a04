"""Frame sequences on disk: output patterns, the frame plan (render or skip), and the batch loop.

A pattern names one file per frame; ``####`` (any run of ``#``, padded to its length) and
``%04d``-style tokens stand for the frame number. Frames whose file exists are skipped unless
``overwrite``. :func:`run_plan` renders the planned frames one by one: a failure in one frame is
logged and the loop goes on; each finished frame gets one log line (frame, seconds, path) and
a tick of a tqdm progress bar (frames done, time per frame, ETA). Writers are atomic
(:mod:`.atomic`), so a failed or killed frame leaves no partial file.
"""

from __future__ import annotations

import logging
import re
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import UserError
from .atomic import check_writable

log = logging.getLogger(__name__)

_HASHES = re.compile(r"#+")
_PRINTF = re.compile(r"%(0?)(\d*)d")


def has_frame_token(pattern: str) -> bool:
    return bool(_HASHES.search(pattern) or _PRINTF.search(pattern))


def frame_path(pattern: str, frame: int) -> Path:
    """``renders/x.####.exr``, 7 -> ``renders/x.0007.exr``; ``%04d`` likewise."""
    out = _HASHES.sub(lambda m: f"{frame:0{len(m[0])}d}", pattern)
    out = _PRINTF.sub(lambda m: f"{frame:{m[1]}{m[2]}d}" if m[2] else str(frame), out)
    return Path(out)


@dataclass(frozen=True)
class PlannedFrame:
    frame: int
    path: Path
    action: str  # "render" | "skip"


def plan_frames(pattern: str, frames: Sequence[int], overwrite: bool,
                suffix: str = ".exr") -> list[PlannedFrame]:
    """One :class:`PlannedFrame` per frame; :class:`UserError` (``-o``) for a bad pattern."""
    if not pattern.endswith(suffix):
        raise UserError(f"output pattern {pattern!r} must end in {suffix}", key="-o")
    if len(frames) > 1 and not has_frame_token(pattern):
        raise UserError(f"output pattern {pattern!r} has no frame number token (#### or %04d) "
                        f"but {len(frames)} frames are planned", key="-o")
    plan = []
    for f in frames:
        path = frame_path(pattern, f)
        plan.append(PlannedFrame(f, path, "skip" if path.exists() and not overwrite else "render"))
    return plan


def describe_plan(plan: Sequence[PlannedFrame]) -> list[str]:
    """Lines of a dry run: each frame, its path, and whether it would be rendered or skipped."""
    lines = [f"frame {p.frame:>5}  {'render' if p.action == 'render' else 'skip  '}  {p.path}"
             + ("  (exists; --overwrite to render)" if p.action == "skip" else "") for p in plan]
    todo = sum(p.action == "render" for p in plan)
    lines.append(f"{todo} to render, {len(plan) - todo} to skip")
    return lines


def prepare_folders(plan: Sequence[PlannedFrame]) -> None:
    """Create every output folder and prove it writable; :class:`UserError` (``-o``) if not."""
    for folder in sorted({p.path.parent for p in plan if p.action == "render"}):
        try:
            check_writable(folder)
        except OSError as exc:
            reason = exc.strerror or str(exc)
            raise UserError(f"cannot write to output folder {str(folder)!r}: {reason}",
                            key="-o") from None


@dataclass
class FrameResult:
    frame: int
    path: Path
    status: str  # "written" | "skipped" | "failed"
    seconds: float = 0.0
    timings: dict[str, float] = field(default_factory=dict)
    error: str = ""


@dataclass
class SequenceReport:
    results: list[FrameResult]

    @property
    def failed(self) -> list[FrameResult]:
        return [r for r in self.results if r.status == "failed"]

    @property
    def written(self) -> list[FrameResult]:
        return [r for r in self.results if r.status == "written"]

    @property
    def exit_code(self) -> int:
        return 1 if self.failed else 0


def run_plan(plan: Sequence[PlannedFrame],
             render_frame: Callable[[PlannedFrame], dict[str, float]],
             progress: bool = True) -> SequenceReport:
    """Render each planned frame with ``render_frame`` (which writes the file and returns its
    timings in seconds); skip the others. Failures are caught, logged and reported."""
    from tqdm import tqdm
    from tqdm.contrib.logging import logging_redirect_tqdm

    results = [FrameResult(p.frame, p.path, "skipped") for p in plan if p.action == "skip"]
    for r in results:
        log.info("frame %d skipped (exists): %s", r.frame, r.path)
    todo = [p for p in plan if p.action == "render"]
    with logging_redirect_tqdm(), tqdm(total=len(todo), unit="frame", disable=not progress or None,
                                       dynamic_ncols=True, desc="render") as bar:
        for p in todo:
            t0 = time.perf_counter()
            try:
                timings = render_frame(p)
            except Exception as exc:  # noqa: BLE001 - one bad frame must not stop the batch
                seconds = time.perf_counter() - t0
                log.error("frame %d failed after %.2f s: %s: %s", p.frame, seconds,
                          type(exc).__name__, exc)
                log.debug("%s", traceback.format_exc())
                results.append(FrameResult(p.frame, p.path, "failed", seconds,
                                           error=f"{type(exc).__name__}: {exc}"))
            else:
                seconds = time.perf_counter() - t0
                log.info("frame %d  %.2f s  %s", p.frame, seconds, p.path)
                results.append(FrameResult(p.frame, p.path, "written", seconds, timings))
                bar.set_postfix_str(f"{seconds:.2f} s/frame")
            bar.update(1)
    results.sort(key=lambda r: r.frame)
    report = SequenceReport(results)
    if report.failed:
        log.error("%d of %d frames failed: %s", len(report.failed), len(plan),
                  "; ".join(f"{r.frame} ({r.error})" for r in report.failed))
    return report
