"""Fixed-topology triangle meshes for muscle shapes.

Every muscle is a closed surface swept through cross-section rings placed along its path (see
:mod:`muscletrace.muscles.deform`). Single-bellied muscles (fusiform, fan) are one tube capped by a
pole vertex at each attachment. Multi-headed muscles (bicipital, tricipital) are a branching tube:
the common belly's first ring is split by a star-shaped seam (a centre vertex and one spoke per
head) into one "D"-shaped loop per head, and each head's own tube joins its loop. The seam edges
are shared by exactly two head tubes, so the result is a single closed 2-manifold with fixed
topology for all frames.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def strip_faces(lower: np.ndarray, upper: np.ndarray, mirrored: bool = False) -> np.ndarray:
    """Triangles joining two rings of equal length (indices, counter-clockwise about the
    direction from ``lower`` to ``upper``); outward-facing for CCW rings.

    Each quad is split along one diagonal; a mirrored muscle (the left twin of a right one, whose
    rings run the other way round) uses the other diagonal so that it is the exact mirror image.
    """
    a, b = lower, np.roll(lower, -1)
    c, d = np.roll(upper, -1), upper
    if mirrored:
        return np.concatenate([np.stack([a, b, d], 1), np.stack([b, c, d], 1)])
    return np.concatenate([np.stack([a, b, c], 1), np.stack([a, c, d], 1)])


def cap_faces(pole: int, ring: np.ndarray, start: bool) -> np.ndarray:
    """Triangle fan closing ``ring`` with a pole vertex (``start``: the cap faces backwards)."""
    nxt = np.roll(ring, -1)
    p = np.full_like(ring, pole)
    return np.stack([p, nxt, ring], 1) if start else np.stack([p, ring, nxt], 1)


@dataclass(frozen=True)
class TubeLayout:
    """Vertex layout of a capped tube: pole 0, ``rings`` rings of ``m`` vertices, pole 1."""

    rings: int
    m: int
    mirrored: bool = False

    @property
    def n_vertices(self) -> int:
        return self.rings * self.m + 2

    def ring(self, j: int) -> np.ndarray:
        return 1 + j * self.m + np.arange(self.m)

    def stations(self) -> np.ndarray:
        """Ring (station) index of every vertex (n_vertices,); the poles belong to the end rings."""
        return np.concatenate([[0], np.repeat(np.arange(self.rings), self.m), [self.rings - 1]])

    def parts(self, vertices: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Views of a vertex array (..., n_vertices, 3), contiguous in its last two axes, in this
        layout (leading axes, e.g. one per muscle, are kept): the start pole (..., 3), the rings
        (..., rings, m, 3) and the end pole; writing to them fills the array."""
        rings = vertices[..., 1:-1, :].reshape(*vertices.shape[:-2], self.rings, self.m, 3)
        return vertices[..., 0, :], rings, vertices[..., -1, :]

    def faces(self) -> np.ndarray:
        parts = [cap_faces(0, self.ring(0), start=True)]
        parts += [strip_faces(self.ring(j), self.ring(j + 1), self.mirrored)
                  for j in range(self.rings - 1)]
        parts.append(cap_faces(self.n_vertices - 1, self.ring(self.rings - 1), start=False))
        return np.concatenate(parts)


@dataclass(frozen=True)
class BranchLayout:
    """Vertex layout of an ``n``-headed branching tube.

    Per head h: pole, then ``head_rings`` rings of ``m + 2s + 2`` vertices. Then the common
    belly: ``common_rings`` rings of ``n·m`` vertices (the first is the split ring), the seam
    (centre, then n spokes of s vertices from the centre outwards) and the insertion pole.
    """

    n: int
    m: int
    s: int
    head_rings: int
    common_rings: int
    mirrored: bool = False

    @property
    def head_m(self) -> int:
        return self.m + 2 * self.s + 2

    @property
    def common_m(self) -> int:
        return self.n * self.m

    def head_pole(self, h: int) -> int:
        return h * (1 + self.head_rings * self.head_m)

    def head_ring(self, h: int, j: int) -> np.ndarray:
        return self.head_pole(h) + 1 + j * self.head_m + np.arange(self.head_m)

    @property
    def common_start(self) -> int:
        return self.n * (1 + self.head_rings * self.head_m)

    def common_ring(self, j: int) -> np.ndarray:
        return self.common_start + j * self.common_m + np.arange(self.common_m)

    @property
    def seam_centre(self) -> int:
        return self.common_start + self.common_rings * self.common_m

    def spoke(self, h: int) -> np.ndarray:
        """Seam vertices of spoke h, from the centre outwards."""
        return self.seam_centre + 1 + (h % self.n) * self.s + np.arange(self.s)

    @property
    def end_pole(self) -> int:
        return self.seam_centre + 1 + self.n * self.s

    @property
    def n_vertices(self) -> int:
        return self.end_pole + 1

    def stations(self) -> np.ndarray:
        """Station index of every vertex (n_vertices,): head ring j is station j, common ring j
        station ``head_rings + j``; the seam lies on the split ring, the poles on the end rings."""
        st = np.full(self.n_vertices, self.head_rings)
        for h in range(self.n):
            pole = self.head_pole(h)
            st[pole] = 0
            st[pole + 1: pole + 1 + self.head_rings * self.head_m] = np.repeat(
                np.arange(self.head_rings), self.head_m)
        st[self.common_start: self.seam_centre] = self.head_rings + np.repeat(
            np.arange(self.common_rings), self.common_m)
        st[self.end_pole] = self.head_rings + self.common_rings - 1
        return st

    def parts(self, vertices: np.ndarray) -> tuple[np.ndarray, ...]:
        """Views of a vertex array (..., n_vertices, 3), contiguous in its last two axes, in this
        layout (leading axes kept): the heads' poles (..., n, 3) and rings (..., n, head_rings,
        head_m, 3), the common rings (..., common_rings, common_m, 3), the seam (..., 1 + n·s, 3:
        the centre, then the spokes) and the insertion pole (..., 3)."""
        lead = vertices.shape[:-2]
        heads = vertices[..., :self.common_start, :].reshape(*lead, self.n, -1, 3)
        head_rings = heads[..., 1:, :].reshape(*lead, self.n, self.head_rings, self.head_m, 3)
        common = vertices[..., self.common_start: self.seam_centre, :].reshape(
            *lead, self.common_rings, self.common_m, 3)
        seam = vertices[..., self.seam_centre: self.end_pole, :]
        return heads[..., 0, :], head_rings, common, seam, vertices[..., self.end_pole, :]

    def d_loop(self, h: int) -> np.ndarray:
        """Head h's loop on the split ring: its arc of the ring, then back across the seam."""
        split = self.common_ring(0)
        arc = split[(h * self.m + np.arange(self.m + 1)) % self.common_m]
        return np.concatenate([arc, self.spoke(h + 1)[::-1], [self.seam_centre], self.spoke(h)])

    def faces(self) -> np.ndarray:
        parts = []
        for h in range(self.n):
            rings = [self.head_ring(h, j) for j in range(self.head_rings)] + [self.d_loop(h)]
            parts.append(cap_faces(self.head_pole(h), rings[0], start=True))
            parts += [strip_faces(rings[j], rings[j + 1], self.mirrored)
                      for j in range(len(rings) - 1)]
        rings = [self.common_ring(j) for j in range(self.common_rings)]
        parts += [strip_faces(rings[j], rings[j + 1], self.mirrored)
                  for j in range(len(rings) - 1)]
        parts.append(cap_faces(self.end_pole, rings[-1], start=False))
        return np.concatenate(parts)

    def head_angles(self, h: int, start: float) -> np.ndarray:
        """Parameter angles for head h's ellipse rings, matching the shape of its D loop.

        ``start`` is the angle of the split ring's vertex 0. The D loop is drawn on the unit
        circle; each loop vertex's angle about the loop's centroid gives the matching ellipse
        angle, unwrapped to increase (counter-clockwise)."""
        theta = start + 2 * np.pi * np.arange(self.common_m) / self.common_m
        ring = np.stack([np.cos(theta), np.sin(theta)], 1)
        frac = (np.arange(self.s) + 1) / (self.s + 1)

        def spoke(k):
            return frac[:, None] * ring[(k % self.n) * self.m]

        arc = ring[(h * self.m + np.arange(self.m + 1)) % self.common_m]
        loop = np.concatenate([arc, spoke(h + 1)[::-1], [[0.0, 0.0]], spoke(h)])
        centre = loop.mean(0)
        ang = np.unwrap(np.arctan2(loop[:, 1] - centre[1], loop[:, 0] - centre[0]))
        return ang
