"""The pinhole camera as plain numpy: framing a body, and the matrices written into EXR headers.

World space is right-handed, +Y up, the body faces +Z (METHOD.md §2). A camera is an origin, a
target and a vertical field of view. :func:`frame_body` places it so that a bounding box (the body
over the whole motion) fills the frame with a margin, seen from an azimuth about +Y (0 = from the
front, positive toward the body's left, +X) and an elevation.

EXR matrices follow OpenEXR's standard attributes: Imath row-vector convention (``p' = p · M``),
camera space with +X right, +Y up and +Z the viewing direction; NDC with (0, 0) the top-left and
(1, 1) the bottom-right corner of the display window.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class PinholeCamera:
    origin: np.ndarray  # (3,)
    target: np.ndarray  # (3,)
    fov_y: float  # vertical field of view, degrees
    width: int
    height: int

    @property
    def aspect(self) -> float:
        return self.width / self.height

    def basis(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unit (right, up, forward) of the camera in world space."""
        forward = _unit(self.target - self.origin)
        right = np.cross(forward, (0.0, 1.0, 0.0))
        if np.linalg.norm(right) < 1e-9:  # looking straight up or down
            right = np.cross(forward, (0.0, 0.0, -1.0))
        right = _unit(right)
        return right, np.cross(right, forward), forward

    def world_to_camera(self) -> np.ndarray:
        """4x4 world -> camera (+X right, +Y up, +Z forward), column-vector convention."""
        right, up, forward = self.basis()
        m = np.eye(4)
        m[0, :3], m[1, :3], m[2, :3] = right, up, forward
        m[:3, 3] = -m[:3, :3] @ self.origin
        return m

    def camera_to_ndc(self) -> np.ndarray:
        """4x4 projective camera -> NDC: x, y in 0..1 after dividing by w (the depth);
        z/w = 1/depth."""
        ty = math.tan(math.radians(self.fov_y) / 2.0)
        tx = ty * self.aspect
        return np.array([[0.5 / tx, 0.0, 0.5, 0.0],
                         [0.0, -0.5 / ty, 0.5, 0.0],
                         [0.0, 0.0, 0.0, 1.0],
                         [0.0, 0.0, 1.0, 0.0]])

    def exr_world_to_camera(self) -> np.ndarray:
        """``worldToCamera`` for an EXR header (Imath row vectors: the transpose)."""
        return self.world_to_camera().T.astype(np.float32)

    def exr_world_to_ndc(self) -> np.ndarray:
        """``worldToNDC`` for an EXR header (Imath row vectors: the transpose)."""
        return (self.camera_to_ndc() @ self.world_to_camera()).T.astype(np.float32)

    def project(self, points: np.ndarray) -> np.ndarray:
        """World points (N, 3) -> pixel coordinates (N, 2), x right, y down, (0, 0) the top-left
        corner of the image."""
        p = np.c_[points, np.ones(len(points))] @ self.exr_world_to_ndc().astype(float)
        ndc = p[:, :2] / p[:, 3:4]
        return ndc * (self.width, self.height)


def frame_body(lo: np.ndarray, hi: np.ndarray, width: int, height: int, azimuth: float,
               elevation: float, fov_y: float, margin: float) -> PinholeCamera:
    """A camera seeing the box ``lo``..``hi`` whole, centred, with ``margin`` (fraction of the
    frame height) left free on every side."""
    centre = (np.asarray(lo, float) + np.asarray(hi, float)) / 2.0
    a, e = math.radians(azimuth), math.radians(elevation)
    back = np.array([math.sin(a) * math.cos(e), math.sin(e), math.cos(a) * math.cos(e)])
    probe = PinholeCamera(centre + back, centre, fov_y, width, height)
    right, up, forward = probe.basis()
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])]) - centre
    ty = math.tan(math.radians(fov_y) / 2.0)
    tx = ty * width / height
    ty_free, tx_free = ty * (1 - 2 * margin), tx - 2 * margin * ty
    cx, cy, cz = corners @ right, corners @ up, corners @ forward
    distance = float(np.max(np.maximum(np.abs(cx) / tx_free, np.abs(cy) / ty_free) - cz))
    distance = max(distance, 1e-3 + float(np.max(-cz)))
    return PinholeCamera(centre + back * distance, centre, fov_y, width, height)


def _unit(v: np.ndarray) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)
