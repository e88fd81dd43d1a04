"""Intel Open Image Denoise on the CPU through ``pyoidn`` (the optional ``denoise`` extra).

The beauty pass must use a box pixel filter (METHOD.md §4: with a gaussian filter OIDN does
almost nothing); albedo and normal guides come from the AOV pass and cover the whole frame.
"""

from __future__ import annotations

import importlib.util

import numpy as np

from ..errors import UserError

INSTALL_HINT = "pip install 'muscletrace[denoise]' (or: pip install pyoidn)"


def available() -> bool:
    """True when pyoidn can be imported."""
    return importlib.util.find_spec("pyoidn") is not None


def require() -> None:
    """:class:`UserError` naming ``--denoise`` unless pyoidn is installed."""
    if not available():
        raise UserError(f"denoising needs Intel Open Image Denoise: {INSTALL_HINT}",
                        key="--denoise")


def denoise(rgb: np.ndarray, albedo: np.ndarray, normal: np.ndarray,
            quality: str = "high") -> np.ndarray:
    """Denoised (H, W, 3) float32 HDR beauty, guided by albedo and normals; ``quality`` is OIDN's
    ``high``, ``balanced`` or ``fast`` (about half the time of ``high`` on the CPU)."""
    import pyoidn

    return np.asarray(pyoidn.denoise(np.ascontiguousarray(rgb, np.float32),
                                     np.ascontiguousarray(np.clip(albedo, 0, 1), np.float32),
                                     np.ascontiguousarray(np.clip(normal, -1, 1), np.float32),
                                     hdr=True, quality=quality), np.float32)
