"""Exact signed distances from skin points to the fan muscles' own meshes (METHOD.md §3b).

The fans (deltoid, pectoralis major, latissimus dorsi, trapezius, external oblique, gluteus
maximus) are broad, thick and curved, and they slide and thicken under the skin with the pose
and with k. Described by points of their mid-sheet, each a lens (a disc with a tapering half
thickness), they were measured to be 2-4 mm too thick on average, and up to several centimetres
too thin where a fan is thick and curved (the gluteus in a fighting stance, the pectoralis with
the arm across the chest): the skin sank into them there. So the skin is bound to each fan as a
whole (the fans its vertex comes near in any binding pose), and per frame the distance is taken
to the fan's triangle mesh itself:

- per fan and frame, a k-d tree over :data:`SAMPLES` points on each face; a point's candidates
  are the faces of its :data:`CANDIDATES` nearest samples (a long thin face is found from
  anywhere along it, which the nearest centroids miss); the tree is searched only within
  :data:`FAR` of a point (a nearest-neighbour search from far away visits most of the tree:
  unbounded it took about seven times as long), and a point with no sample that near is
  measured on a second tree over the faces' centroids;
- the exact point-triangle distance to each (Ericson's closest point, vectorised), the least
  one kept; points further than :data:`FAR` from every sample keep the nearest sample's;
- inside or outside by the parity of the fan mesh's crossings along a ray
  (:class:`.queries.RayParity`), as the exact checks against the tissue decide it; the fan
  meshes fold over themselves near their insertions, where the pseudonormal of the closest
  feature (Bærentzen & Aanæs 2005) was measured to give the wrong side for 7% of the pairs.
  Points further than :data:`SIGN_BAND` from a fan are outside it (no fan is that thick).

The gradient is the unit vector from the closest point to the point (negated inside), or the
closest face's normal where the point is on the surface.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from ..mesh import cross3, dot3, unit

#: samples (nearest first) whose faces' exact distances are taken per point ...
CANDIDATES = 16

#: ... of these points on each face (barycentric): its centroid, the midpoints of its edges and
#: points near its corners, so that a long thin face (the caps at a fan's ends) is found from
#: anywhere along it
SAMPLES = np.array([[1 / 3, 1 / 3, 1 / 3], [0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5],
                    [0.8, 0.1, 0.1], [0.1, 0.8, 0.1], [0.1, 0.1, 0.8]])

#: points further than this (m) from every sample of a fan get the nearest face centroid's
#: distance (at most a face's size too far), not the exact one: only the side they are on
#: matters there
FAR = 0.04

#: points further than this (m) from a fan's surface are taken to be outside it
SIGN_BAND = 0.08


@dataclass
class FanPose:
    """One frame's fan meshes: per fan its face corners, sample tree and inside test."""

    corners: list  # per fan (F, 3, 3)
    trees: list  # per fan a k-d tree over points sampled on its faces ...
    sample_face: list  # ... and the face of each sample
    parity: list  # per fan a :class:`.queries.RayParity`
    centroids: list  # per fan a k-d tree over its face centroids (for points far from it)

    def pairs(self, points: np.ndarray, fans: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distance (P,), negative inside, and unit gradient (P, 3) from points (P, 3) to
        the fans ``fans`` (P,) (indices into this pose's fans)."""
        from .queries import closest_on_triangles, first_min

        d = np.empty(len(points))
        g = np.empty((len(points), 3))
        order = np.argsort(fans, kind="stable")
        bounds = np.searchsorted(fans[order], np.arange(len(self.trees) + 1))
        for j, tree in enumerate(self.trees):
            sel = order[bounds[j]: bounds[j + 1]]
            if not len(sel):
                continue
            p = points[sel]
            workers = 2 if len(p) > 4096 else 1
            # the candidate samples, searched only within FAR (unbounded, a search from far
            # away visits most of the tree); missing neighbours come back as index n
            k = min(CANDIDATES, len(self.sample_face[j]))
            sd, idx = tree.query(p, k=k, workers=workers, distance_upper_bound=FAR)
            sd, idx = sd.reshape(len(p), k), idx.reshape(len(p), k)
            dist = sd[:, 0].copy()
            near = np.flatnonzero(dist < FAR)
            far = np.flatnonzero(dist >= FAR)
            w = np.empty_like(p)
            normal = np.empty_like(p)
            if len(far):
                # far from the fan its nearest centroid's distance will do: only its sign counts
                dist[far], first = self.centroids[j].query(p[far], k=1, workers=workers)
                w[far] = p[far] - self.centroids[j].data[first]
                normal[far] = w[far]
            if len(near):
                idx = idx[near]
                idx = np.where(idx < tree.n, idx, idx[:, :1])
                # the distinct faces of each point's samples, sorted by point
                nf = len(self.corners[j])
                key = np.unique((np.arange(len(near))[:, None] * nf
                                 + self.sample_face[j][idx]).ravel())
                row, face = key // nf, key % nf
                tri = self.corners[j][face]
                q = p[near][row]
                cp, _ = closest_on_triangles(q, tri[:, 0], tri[:, 1], tri[:, 2])
                wq = q - cp
                dq = np.sqrt(dot3(wq, wq))
                _, best = first_min(dq, np.flatnonzero(np.r_[True, row[1:] != row[:-1]]), row)
                w[near] = wq[best]
                dist[near] = dq[best]
                tri = tri[best]
                normal[near] = cross3(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
            inside = np.zeros(len(p), bool)
            band = np.flatnonzero(dist < SIGN_BAND)
            inside[band] = self.parity[j].inside(p[band])
            d[sel] = np.where(inside, -dist, dist)
            g[sel] = np.where((dist > 1e-9)[:, None], unit(np.where(inside[:, None], -w, w)),
                              unit(normal))
        return d, g


class FanMeshes:
    """The fan muscles' meshes within the concatenated muscle vertices (built once per body).

    Parameters
    ----------
    faces
        Per fan, its faces as indices into the concatenated muscle vertices.
    """

    def __init__(self, faces: list[np.ndarray]):
        self.vertices, self.faces, self.sample_face = [], [], []
        for f in faces:
            verts, local = np.unique(np.asarray(f, np.int64), return_inverse=True)
            self.vertices.append(verts)
            self.faces.append(local.reshape(-1, 3))
            #: the face of each sample (samples are laid out face by face)
            self.sample_face.append(np.repeat(np.arange(len(self.faces[-1])), len(SAMPLES)))

    def pose(self, muscle_vertices: np.ndarray) -> FanPose:
        """The fans at one frame, from all muscle meshes' vertices concatenated."""
        from .queries import RayParity

        corners, trees, parity, centroids = [], [], [], []
        for verts, faces in zip(self.vertices, self.faces):
            v = muscle_vertices[verts]
            tri = v[faces]
            corners.append(tri)
            trees.append(cKDTree(np.einsum("sk,fkj->fsj", SAMPLES, tri).reshape(-1, 3)))
            centroids.append(cKDTree(tri.mean(1)))
            parity.append(RayParity(v, faces))
        return FanPose(corners, trees, self.sample_face, parity, centroids)


__all__ = ["CANDIDATES", "FAR", "SIGN_BAND", "FanMeshes", "FanPose"]
