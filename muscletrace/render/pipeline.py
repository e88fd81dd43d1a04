"""One render job: a motion filmed in a scene with a look, frame after frame.

:class:`RenderJob` evaluates geometry (:func:`muscletrace.frame.evaluate`), keeps one
:class:`~.session.RenderSession` for the whole sequence, denoises if asked and writes each frame's
EXR (and optional PNG preview). The stage (the body's box and the floor height) and the camera come
from the bones over the *whole motion*, so a frame looks the same whichever range it is rendered in.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from .. import __version__
from ..errors import UserError
from ..output.exr import FrameHeader, write_exr
from ..output.preview import to_srgb8, write_png
from ..output.sequence import PlannedFrame
from . import denoise as oidn
from .camera import PinholeCamera, frame_body
from .config import SceneConfig
from .looks import Item, bounds, frame_items, get_look, select
from .scene import FLOOR_ID, LIGHT_PREFIX, Stage
from .session import RenderSession, RenderSettings
from .variant import activate

log = logging.getLogger(__name__)

#: room left around the bones' box for muscles and skin (metres)
TISSUE_PAD = 0.05
#: frames of the motion sampled to find its extent
STAGE_SAMPLES = 24


@dataclass(frozen=True)
class RenderOptions:
    width: int
    height: int
    spp: int
    look: str = "anatomy"
    variant: str = "auto"
    seed: int = 0
    denoise: bool = False
    denoise_quality: str = "high"  # OIDN: high | balanced | fast
    preview_png: bool = False
    aov_samples: int = 2
    max_depth: int | None = None
    skin_resolution: str = "default"  # default (about 40k vertices) | coarse (about 6.7k)


def stage_of(motion: Any, body: Any, evaluate) -> Stage:
    """The box the body's bones (and props) sweep over the motion, padded for soft tissue, and
    the floor height (the lowest bone point)."""
    frames = np.asarray(motion.frames)
    if len(frames) > STAGE_SAMPLES:
        frames = frames[np.linspace(0, len(frames) - 1, STAGE_SAMPLES).round().astype(int)]
    los, his, floor = [], [], np.inf
    for f in frames:
        frame = evaluate(motion, int(f), body=body, muscles=False)
        items = [i for i in frame_items(frame) if i.tissue in ("bone", "prop")]
        lo, hi = bounds(items)
        bone_lo = bounds([i for i in items if i.tissue == "bone"] or items)[0]
        los.append(lo)
        his.append(hi)
        floor = min(floor, float(bone_lo[1]))
    return Stage(np.min(los, axis=0) - TISSUE_PAD, np.max(his, axis=0) + TISSUE_PAD, floor)


def focus_box(motion: Any, body: Any, evaluate, names: tuple[str, ...]
              ) -> tuple[np.ndarray, np.ndarray]:
    """The box the named meshes (bones or props) sweep over the motion, padded like the stage."""
    frames = np.asarray(motion.frames)
    if len(frames) > STAGE_SAMPLES:
        frames = frames[np.linspace(0, len(frames) - 1, STAGE_SAMPLES).round().astype(int)]
    los, his = [], []
    for f in frames:
        items = [i for i in frame_items(evaluate(motion, int(f), body=body, muscles=False))
                 if i.name in names]
        lo, hi = bounds(items)
        los.append(lo)
        his.append(hi)
    return np.min(los, axis=0) - TISSUE_PAD, np.max(his, axis=0) + TISSUE_PAD


class RenderJob:
    """Renders frames of ``motion`` into files; build with :meth:`prepare`, then call
    :meth:`render_frame` per planned frame (the session starts on the first)."""

    def __init__(self, motion: Any, config: SceneConfig, options: RenderOptions, body: Any = None,
                 evaluate=None):
        from .. import frame as frame_module

        self.motion = motion
        self.config = config
        self.options = options
        self.look = get_look(options.look)
        self.evaluate = evaluate or frame_module.evaluate
        self.body = body if body is not None else frame_module.Body.default()
        self.session: RenderSession | None = None
        self.variant: str | None = None
        self.camera: PinholeCamera | None = None
        self._first: tuple[int, list[Item]] | None = None

    def frame_geometry(self, frame: int):
        """The :class:`muscletrace.frame.Frame` of ``frame``, with the skin when the look shows
        it (at :attr:`RenderOptions.skin_resolution`)."""
        if "skin" in self.look.visible:
            return self.evaluate(self.motion, frame, body=self.body,
                                 skin=self.options.skin_resolution)
        return self.evaluate(self.motion, frame, body=self.body)

    def check(self, frame: int) -> None:
        """Evaluate ``frame`` and check the look can show it (:class:`UserError` otherwise), before
        any rendering. The geometry is kept for the first rendered frame."""
        every = frame_items(self.frame_geometry(frame))
        unknown = sorted(set(self.config.camera.focus) - {i.name for i in every
                                                           if i.tissue in ("bone", "prop")})
        if unknown:
            raise UserError(f"unknown bone or prop {unknown[0]!r} to frame",
                            file=str(self.config.path) if self.config.path else None,
                            key="camera.focus")
        items = select(self.look, every)
        for item in items:
            if item.name == FLOOR_ID or item.name.startswith(LIGHT_PREFIX) or "," in item.name:
                raise ValueError(f"mesh name {item.name!r} is reserved or invalid")
        self._first = (frame, items)

    def start(self) -> None:
        """Choose the variant, frame the camera and build the scene (once)."""
        o = self.options
        self.variant = activate(o.variant)
        stage = stage_of(self.motion, self.body, self.evaluate)
        cam = self.config.camera
        if cam.framing == "fixed":
            self.camera = PinholeCamera(np.array(cam.position), np.array(cam.look_at), cam.fov,
                                        o.width, o.height)
        else:
            lo, hi = (focus_box(self.motion, self.body, self.evaluate, cam.focus) if cam.focus
                      else (stage.lo, stage.hi))
            self.camera = frame_body(lo, hi, o.width, o.height, cam.azimuth, cam.elevation,
                                     cam.fov, cam.margin)
        if self._first is None:
            self.check(int(self.motion.frames[0]))
        _, items = self._first
        t0 = time.perf_counter()
        self.session = RenderSession(self.config, self.look, items, self.camera, stage,
                                     RenderSettings(o.width, o.height, o.spp, o.seed,
                                                    o.aov_samples, o.max_depth))
        log.info("scene built in %.2f s: %d meshes (%s look), %dx%d, %d spp%s",
                 time.perf_counter() - t0, len(items), self.look.name, o.width, o.height, o.spp,
                 ", denoised" if o.denoise else "")

    def render_frame(self, planned: PlannedFrame) -> dict[str, float]:
        """Render one frame to ``planned.path``; returns its timings (seconds)."""
        if self.session is None:
            self.start()
        assert self.session is not None and self.camera is not None
        t: dict[str, float] = {}
        t0 = time.perf_counter()
        if self._first is not None and self._first[0] == planned.frame:
            items = self._first[1]
        else:
            items = select(self.look, frame_items(self.frame_geometry(planned.frame)))
        self._first = None
        t["geometry"] = time.perf_counter() - t0
        t0 = time.perf_counter()
        self.session.update(items)
        t["update"] = time.perf_counter() - t0
        images = self.session.render(planned.frame)
        t.update(images.seconds)
        rgb = images.rgb
        if self.options.denoise:
            t0 = time.perf_counter()
            rgb = oidn.denoise(rgb, images.guide_albedo, images.guide_normal,
                               self.options.denoise_quality)
            t["denoise"] = time.perf_counter() - t0
        if not np.all(np.isfinite(rgb)):
            raise FloatingPointError("the render produced non-finite pixels")
        header = FrameHeader(
            frame=planned.frame, fps=self.motion.fps, version=__version__,
            motion=str(self.motion.path), look=self.look.name, spp=self.options.spp,
            variant=self.variant or "", seed=self.options.seed, k=float(self.motion.body.k),
            render_seconds=sum(t[k] for k in ("update", "render", "aov", "denoise") if k in t),
            ids=tuple(self.session.names), world_to_camera=self.camera.exr_world_to_camera(),
            world_to_ndc=self.camera.exr_world_to_ndc())
        t0 = time.perf_counter()
        write_exr(planned.path, header, rgb, images.alpha, images.albedo, images.normal,
                  images.depth, images.ids)
        if self.options.preview_png:
            write_png(planned.path.with_suffix(".png"), to_srgb8(rgb))
        t["write"] = time.perf_counter() - t0
        return t
