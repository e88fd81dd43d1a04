"""The EXR frame format (pinned), written with the OpenEXR package, atomically.

Channels, one scanline image, ZIP compression:

=============================  =======  ============================================================
``R, G, B``                    half     beauty, linear Rec.709 scene-referred; the full frame, floor
                                        and backdrop included (*not* premultiplied by ``A``)
``A``                          half     coverage of the body and props (floor, backdrop, lights and
                                        environment count as background, 0)
``albedo.R/G/B``               half     diffuse reflectance of body/prop surfaces, coverage-weighted
``N.X, N.Y, N.Z``              half     world-space unit shading normal of the pixel's nearest body
                                        hit; 0 on background
``depth.Z``                    float32  camera distance (metres, along the ray from the centre of
                                        projection) of the nearest body hit; **+inf** on background
``id.I``                       uint32   0 = background, k >= 1 = the k-th name (1-based) in the
                                        header attribute ``muscletrace/ids``
=============================  =======  ============================================================

Header: ``frame`` (int), ``framesPerSecond`` (rational), ``colorInteropID`` =
``lin_rec709_scene``, ``worldToCamera`` and ``worldToNDC`` (4x4, OpenEXR's conventions, see
:mod:`muscletrace.render.camera`) and ``muscletrace/version``, ``/motion``, ``/look``, ``/spp``,
``/variant``, ``/seed``, ``/k``, ``/render_seconds``, ``/ids``.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np

from .atomic import atomic_path

CHANNELS = ("R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "N.X", "N.Y", "N.Z",
            "depth.Z", "id.I")
COLOR_INTEROP_ID = "lin_rec709_scene"
BACKGROUND_DEPTH = float("inf")


@dataclass(frozen=True)
class FrameHeader:
    frame: int
    fps: float
    version: str
    motion: str
    look: str
    spp: int
    variant: str
    seed: int
    k: float
    render_seconds: float
    ids: tuple[str, ...]
    world_to_camera: np.ndarray  # 4x4, Imath row-vector convention
    world_to_ndc: np.ndarray

    def attributes(self) -> dict:
        for name in self.ids:
            if "," in name or not name:
                raise ValueError(f"object name {name!r} cannot go into muscletrace/ids")
        return {
            "frame": int(self.frame),
            "framesPerSecond": fps_fraction(self.fps),
            "colorInteropID": COLOR_INTEROP_ID,
            # contiguous copies: the OpenEXR binding reads the raw buffer and ignores strides
            "worldToCamera": np.ascontiguousarray(self.world_to_camera, np.float32).reshape(4, 4),
            "worldToNDC": np.ascontiguousarray(self.world_to_ndc, np.float32).reshape(4, 4),
            "muscletrace/version": self.version,
            "muscletrace/motion": self.motion,
            "muscletrace/look": self.look,
            "muscletrace/spp": int(self.spp),
            "muscletrace/variant": self.variant,
            "muscletrace/seed": int(self.seed),
            "muscletrace/k": float(self.k),
            "muscletrace/render_seconds": float(self.render_seconds),
            "muscletrace/ids": ",".join(self.ids),
        }


def fps_fraction(fps: float) -> Fraction:
    """24 -> 24/1, 23.976 -> 24000/1001, 29.97 -> 30000/1001 (NTSC rates), 12.5 -> 25/2."""
    ntsc = round(fps * 1.001)
    if abs(fps - round(fps)) > 1e-6 and abs(fps - ntsc * 1000 / 1001) < 5e-4:
        return Fraction(ntsc * 1000, 1001)
    return Fraction(fps).limit_denominator(1000)


def write_exr(path: str | Path, header: FrameHeader, rgb: np.ndarray, alpha: np.ndarray,
              albedo: np.ndarray, normal: np.ndarray, depth: np.ndarray, ids: np.ndarray) -> None:
    """Write one frame (arrays (H, W[, 3])) to ``path`` atomically."""
    import OpenEXR

    h, w = alpha.shape
    rgba = np.empty((h, w, 4), np.float16)
    rgba[..., :3] = _half(rgb)
    rgba[..., 3] = _half(alpha)
    channels = {"RGBA": rgba, "albedo": _half(albedo)}
    for axis, comp in enumerate("XYZ"):
        channels[f"N.{comp}"] = _half(normal[..., axis])
    channels["depth.Z"] = np.ascontiguousarray(depth, np.float32)
    channels["id.I"] = np.ascontiguousarray(ids, np.uint32)
    attrs = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage,
             **header.attributes()}
    with atomic_path(path) as tmp:
        OpenEXR.File(attrs, channels).write(str(tmp))


def _half(a: np.ndarray) -> np.ndarray:
    """float -> float16, clamping finite values to the half range (65504) instead of inf."""
    a = np.asarray(a, np.float32)
    return np.ascontiguousarray(np.clip(a, -65504.0, 65504.0).astype(np.float16))


def read_exr(path: str | Path) -> tuple[dict, dict[str, np.ndarray]]:
    """(header, channels) of an EXR, each channel its own 2-D array."""
    import OpenEXR

    with OpenEXR.File(str(path), separate_channels=True) as f:
        return dict(f.header()), {name: np.array(ch.pixels) for name, ch in f.channels().items()}


def read_rgb(path: str | Path) -> tuple[dict, np.ndarray]:
    """(header, (H, W, 3) float32 beauty) of an EXR."""
    header, channels = read_exr(path)
    return header, np.stack([channels[c].astype(np.float32) for c in "RGB"], axis=-1)
