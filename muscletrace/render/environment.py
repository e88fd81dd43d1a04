"""A procedural photo-studio environment (an equirectangular radiance map as a numpy array).

Dark walls with a soft gradient from a dim floor to a brighter ceiling and one broad overhead
softbox: gentle ambient fill and a soft reflection on glossy tissue, no visible features.
Rows run from the zenith (+Y, top) to the nadir; Mitsuba's ``envmap`` takes it as is.
"""

from __future__ import annotations

import numpy as np


def studio_map(width: int = 256, height: int = 128, intensity: float = 1.0,
               color: tuple[float, float, float] = (1.0, 1.0, 1.0)) -> np.ndarray:
    """(height, width, 3) float32 linear radiance."""
    theta = (np.arange(height) + 0.5) / height * np.pi  # 0 = zenith
    phi = (np.arange(width) + 0.5) / width * 2.0 * np.pi
    y = np.cos(theta)[:, None]  # +1 up .. -1 down
    walls = np.where(y >= 0, 0.10 + 0.16 * y, 0.10 + 0.07 * y)  # dim floor, brighter ceiling
    softbox = 1.6 * np.exp(-((theta[:, None] / np.radians(24.0)) ** 4))  # broad, soft-edged
    # a faint warm/cool split left-right gives the reflections some shape
    tint = 1.0 + 0.08 * np.cos(phi)[None, :]
    radiance = (walls + softbox) * tint
    out = radiance[..., None] * np.asarray(color, dtype=float)[None, None, :] * intensity
    return out.astype(np.float32)
