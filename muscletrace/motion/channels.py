"""Animation channels: per-DOF key samples and their interpolation over frames.

Every scalar DOF of the skeleton is its own channel. A channel interpolates between the keys that
set it and holds its first / last key value outside them; a channel no key sets is 0. Three methods:

``smooth``
    C1 piecewise cubic Hermite through the keys with the shape-preserving slopes of Fritsch &
    Carlson, "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2), 1980 (the
    weighted harmonic mean of Fritsch & Butland, 1984, as in MATLAB's / SciPy's ``pchip``). On
    every interval the curve stays between the two key values, so it never leaves a joint's range.
``linear``
    Piecewise linear.
``step``
    Holds the previous key's value until the next key.

All channels are packed at build time into tables over the *global* key intervals (the union of all
channels' key frames), so evaluation is one ``searchsorted`` plus a few gathers and array
operations, vectorised over frames and channels together.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike

INTERPOLATIONS = ("smooth", "linear", "step")


class _KeyLike(Protocol):
    @property
    def frame(self) -> int: ...
    @property
    def pose(self) -> Mapping[str, Mapping[str, float | Sequence[float]]]: ...


def pchip_slopes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Shape-preserving Hermite slopes at knots (Fritsch & Carlson 1980; Fritsch & Butland 1984).

    Parameters
    ----------
    x : ndarray, shape (n,)
        Strictly increasing knot positions.
    y : ndarray, shape (n,)
        Values at the knots.

    Returns
    -------
    ndarray, shape (n,)
        dy/dx at each knot; the same slopes as :class:`scipy.interpolate.PchipInterpolator`.
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    n = x.size
    if n < 2:
        return np.zeros(n)
    h = np.diff(x)
    d = np.diff(y) / h
    if n == 2:
        return np.array([d[0], d[0]])
    m = np.zeros(n)
    # interior: weighted harmonic mean where the neighbouring secants agree in sign, else 0
    w1 = 2.0 * h[1:] + h[:-1]
    w2 = h[1:] + 2.0 * h[:-1]
    same = (np.sign(d[:-1]) * np.sign(d[1:])) > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = (w1 / d[:-1] + w2 / d[1:]) / (w1 + w2)
        m[1:-1] = np.where(same, 1.0 / inv, 0.0)
    m[0] = _edge_slope(h[0], h[1], d[0], d[1])
    m[-1] = _edge_slope(h[-1], h[-2], d[-1], d[-2])
    return m


def _edge_slope(h0: float, h1: float, d0: float, d1: float) -> float:
    """One-sided three-point end slope, limited to keep the end interval monotone."""
    m = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1)
    if np.sign(m) != np.sign(d0):
        return 0.0
    if np.sign(d0) != np.sign(d1) and abs(m) > abs(3.0 * d0):
        return 3.0 * d0
    return float(m)


@dataclass(frozen=True, eq=False)
class ChannelCurves:
    """Interpolation tables of C channels over the K global key frames.

    Row ``s`` of each ``(K + 1, C)`` table describes, for every channel, the channel's own Hermite
    segment that contains global interval ``s`` (row 0: before the first key frame; row ``i``:
    ``[breaks[i - 1], breaks[i])``). Constant stretches have ``h = 1`` and ``y1 = y0``, ``m = 0``.
    """

    method: str
    breaks: np.ndarray  # (K,) sorted distinct key frames of all channels
    t0: np.ndarray  # (K + 1, C) segment start
    h: np.ndarray  # (K + 1, C) segment length (> 0)
    y0: np.ndarray  # (K + 1, C) value at the start
    y1: np.ndarray  # (K + 1, C) value at the end
    m0: np.ndarray  # (K + 1, C) slope at the start, per frame
    m1: np.ndarray  # (K + 1, C) slope at the end, per frame

    @classmethod
    def build(cls, samples: Sequence[tuple[ArrayLike, ArrayLike]], method: str = "smooth"
              ) -> ChannelCurves:
        """Tables for channels given as ``(key_frames, key_values)`` pairs.

        Parameters
        ----------
        samples : sequence of (array_like, array_like)
            Per channel, strictly increasing key frames and the values there; empty arrays mean
            the channel is never set (constant 0).
        method : {"smooth", "linear", "step"}
        """
        if method not in INTERPOLATIONS:
            raise ValueError(f"unknown interpolation {method!r}")
        pairs = [(np.asarray(f, dtype=float).ravel(), np.asarray(v, dtype=float).ravel())
                 for f, v in samples]
        breaks = np.unique(np.concatenate([f for f, _ in pairs] + [np.zeros(0)]))
        rows, cols = breaks.size + 1, len(pairs)
        t0 = np.zeros((rows, cols))
        h = np.ones((rows, cols))
        y0 = np.zeros((rows, cols))
        y1 = np.zeros((rows, cols))
        m0 = np.zeros((rows, cols))
        m1 = np.zeros((rows, cols))
        for c, (kf, kv) in enumerate(pairs):
            if kf.size == 0:
                continue
            if kf.size != kv.size or np.any(np.diff(kf) <= 0):
                raise ValueError(f"channel {c}: key frames must be strictly increasing and match "
                                 "the values")
            # channel segment of each global row: row 0 lies before every key
            seg = np.concatenate([[-1], np.searchsorted(kf, breaks, side="right") - 1])
            inside = (seg >= 0) & (seg < kf.size - 1)
            hold = np.where(seg < 0, kv[0], kv[-1])
            y0[:, c] = hold
            y1[:, c] = hold
            j = seg[inside]
            t0[inside, c] = kf[j]
            h[inside, c] = kf[j + 1] - kf[j]
            y0[inside, c] = kv[j]
            y1[inside, c] = kv[j + 1]
            if method == "smooth":
                slopes = pchip_slopes(kf, kv)
                m0[inside, c] = slopes[j]
                m1[inside, c] = slopes[j + 1]
        return cls(method, breaks, t0, h, y0, y1, m0, m1)

    @property
    def n_channels(self) -> int:
        return self.t0.shape[1]

    def evaluate(self, frames: ArrayLike) -> np.ndarray:
        """Channel values at ``frames`` (scalar or 1-D, integer or fractional).

        Returns
        -------
        ndarray, shape (F, C)
        """
        t = np.atleast_1d(np.asarray(frames, dtype=float)).ravel()
        row = np.searchsorted(self.breaks, t, side="right")
        y0 = self.y0[row]
        if self.method == "step":
            return y0
        y1 = self.y1[row]
        h = self.h[row]
        u = np.clip((t[:, None] - self.t0[row]) / h, 0.0, 1.0)
        if self.method == "linear":
            return y0 + (y1 - y0) * u
        u2 = u * u
        u3 = u2 * u
        h00 = 2.0 * u3 - 3.0 * u2 + 1.0
        h01 = 3.0 * u2 - 2.0 * u3
        h10 = u3 - 2.0 * u2 + u
        h11 = u3 - u2
        return h00 * y0 + h01 * y1 + h * (h10 * self.m0[row] + h11 * self.m1[row])


def key_samples(keys: Sequence[_KeyLike], channel_index: Mapping[str, int]
                ) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per-channel ``(frames, values)`` from motion keys, in ``channel_index`` order.

    A key sets only the DOFs its pose names; a vector DOF (root ``translation`` / ``rotation``)
    sets its three component channels ``joint.dof[0..2]``. Keys must be in increasing frame order.
    """
    frames: list[list[float]] = [[] for _ in range(len(channel_index))]
    values: list[list[float]] = [[] for _ in range(len(channel_index))]
    for key in keys:
        for joint, dofs in key.pose.items():
            for dof, value in dofs.items():
                if isinstance(value, (int, float)):
                    items = [(f"{joint}.{dof}", float(value))]
                else:
                    items = [(f"{joint}.{dof}[{i}]", float(v)) for i, v in enumerate(value)]
                for name, v in items:
                    c = channel_index[name]
                    frames[c].append(float(key.frame))
                    values[c].append(v)
    return [(np.array(f), np.array(v)) for f, v in zip(frames, values, strict=True)]
