"""Muscle lines of action: smooth curves through bone-fixed attachment and via points.

A path is a sequence of control points, each fixed to a skeleton node. Per frame the points are moved
to world space and a uniform Catmull-Rom spline through them is sampled densely. Uniform
Catmull-Rom is linear in its control points, so the dense samples of every path are one precomputed
weight matrix times the control points (Catmull & Rom 1974). Arclength queries then place the
muscle's cross-sections.

A via point may be *one-sided* (a wrapping point, in the spirit of OpenSim's wrap objects): it
carries an outward direction fixed to its bone, and only pushes the path outwards. Where the
straight line between its neighbours already passes outside it, the point slides onto that line,
so a muscle wraps round a joint when it flexes and runs straight when the joint extends, and the
path stays continuous in the pose.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..mesh import dot3

#: dense samples per path (uniform in the spline parameter)
SAMPLES = 49


def catmull_rom_weights(n_points: int, samples: int = SAMPLES) -> np.ndarray:
    """Weights W (S, n_points) such that ``W @ P`` samples the uniform Catmull-Rom spline through
    the rows of P at S parameters spread uniformly over its spans, with end tangents from reflected
    phantom points."""
    if n_points < 2:
        raise ValueError("a path needs at least two points")
    # phantom points: P[-1] = 2P0 - P1, P[n] = 2P[n-1] - P[n-2], expressed in the real points
    ext = np.zeros((n_points + 2, n_points))
    ext[1:-1] = np.eye(n_points)
    ext[0, 0], ext[0, 1] = 2.0, -1.0
    ext[-1, -1], ext[-1, -2] = 2.0, -1.0
    u = np.linspace(0.0, n_points - 1.0, samples)
    span = np.minimum(u.astype(int), n_points - 2)
    t = (u - span)[:, None]
    basis = 0.5 * np.concatenate([-t**3 + 2 * t**2 - t, 3 * t**3 - 5 * t**2 + 2,
                                  -3 * t**3 + 4 * t**2 + t, t**3 - t**2], axis=1)  # (S, 4)
    idx = span[:, None] + np.arange(4)  # rows of ext used by each sample
    return np.einsum("sk,skn->sn", basis, ext[idx])


@dataclass(frozen=True)
class PathSpec:
    """Control points of one head or fibre: node index and bone-local position per point."""

    nodes: np.ndarray  # (n,) int
    local: np.ndarray  # (n, 3)
    weights: np.ndarray  # (S, n), S = SAMPLES for every path
    wrap: np.ndarray  # (n, 3) bone-local outward direction of one-sided points, else zero

    @classmethod
    def create(cls, nodes, local, wrap=None) -> PathSpec:
        nodes = np.asarray(nodes, dtype=int)
        local = np.asarray(local, dtype=float)
        wrap = np.zeros_like(local) if wrap is None else np.asarray(wrap, dtype=float)
        norm = np.linalg.norm(wrap, axis=1, keepdims=True)
        wrap = np.divide(wrap, norm, out=np.zeros_like(wrap), where=norm > 0)
        if np.any(norm[[0, -1]] > 0):
            raise ValueError("the end points of a path cannot be one-sided")
        return cls(nodes, local, catmull_rom_weights(len(nodes)), wrap)


@dataclass(frozen=True)
class PathBundle:
    """Several paths stacked for one vectorised evaluation (control points padded with zeros)."""

    nodes: np.ndarray  # (P, n_max) int
    local: np.ndarray  # (P, n_max, 3)
    weights: np.ndarray  # (P, S, n_max)
    wrap: np.ndarray  # (P, n_max, 3)
    wrap_index: tuple[np.ndarray, np.ndarray]  # (path, point) of every one-sided point

    @classmethod
    def stack(cls, paths: list[PathSpec]) -> PathBundle:
        n_max = max(len(p.nodes) for p in paths)
        nodes = np.zeros((len(paths), n_max), dtype=int)
        local = np.zeros((len(paths), n_max, 3))
        wrap = np.zeros((len(paths), n_max, 3))
        weights = np.zeros((len(paths), SAMPLES, n_max))
        for i, p in enumerate(paths):
            k = len(p.nodes)
            nodes[i, :k], local[i, :k], weights[i, :, :k] = p.nodes, p.local, p.weights
            wrap[i, :k] = p.wrap
        return cls(nodes, local, weights, wrap, np.nonzero(np.any(wrap != 0, axis=2)))

    def control_points(self, rotations: np.ndarray, translations: np.ndarray) -> np.ndarray:
        """World control points (P, n_max, 3), one-sided points resolved."""
        rot = rotations[self.nodes]
        world = np.einsum("pnij,pnj->pni", rot, self.local) + translations[self.nodes]
        pi, ni = self.wrap_index
        if len(pi):
            a, v, b = world[pi, ni - 1], world[pi, ni], world[pi, ni + 1]
            d = np.einsum("kij,kj->ki", rot[pi, ni], self.wrap[pi, ni])
            ab = b - a
            t = np.clip(dot3(v - a, ab) / np.maximum(dot3(ab, ab), 1e-12), 0, 1)
            line = a + t[:, None] * ab
            depth = dot3(v - line, d)
            world[pi, ni] = line + np.maximum(depth, 0.0)[:, None] * d
        return world

    def sample(self, rotations: np.ndarray, translations: np.ndarray) -> np.ndarray:
        """Dense world samples (P, S, 3) for one frame's node transforms (N, 3, 3), (N, 3)."""
        return self.weights @ self.control_points(rotations, translations)


def arclength(samples: np.ndarray) -> np.ndarray:
    """Cumulative arclength (P, S) of dense samples (P, S, 3), starting at 0."""
    d = samples[:, 1:] - samples[:, :-1]
    out = np.zeros(samples.shape[:2])
    np.cumsum(np.sqrt(dot3(d, d)), axis=1, out=out[:, 1:])
    return out


def points_at(samples: np.ndarray, cumlen: np.ndarray, s: np.ndarray):
    """Positions and unit tangents at arclengths ``s`` (P, J) along each path.

    Returns (points (P, J, 3), tangents (P, J, 3)).
    """
    p, n = cumlen.shape
    # one monotone key per path so a single searchsorted serves all paths
    offset = (np.arange(p) * (cumlen[:, -1].max() * 2.0 + 1.0))[:, None]
    keys = (cumlen + offset).ravel()
    q = np.minimum(np.maximum(s, 0.0), cumlen[:, -1:]) + offset
    idx = np.searchsorted(keys, q.ravel(), side="right").reshape(q.shape) - 1
    base = (np.arange(p) * n)[:, None]
    idx = np.minimum(np.maximum(idx - base, 0), n - 2) + base  # sample before each query
    flat = samples.reshape(-1, 3)
    a = np.take(flat, idx, axis=0)
    b = np.take(flat, idx + 1, axis=0)
    cum = cumlen.ravel()
    la, lb = cum.take(idx), cum.take(idx + 1)
    frac = np.minimum(np.maximum((q - offset - la) / np.maximum(lb - la, 1e-12), 0.0), 1.0)
    tangent = b - a
    tangent /= np.maximum(np.sqrt(dot3(tangent, tangent)), 1e-12)[..., None]
    return a + frac[..., None] * (b - a), tangent
