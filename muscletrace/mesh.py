"""Triangle meshes as plain numpy data, and the invariants we test them by.

A :class:`Mesh` is vertices (N, 3) float64 and faces (M, 3) int64 with counter-clockwise winding seen
from outside. Optional per-vertex attributes (e.g. a muscle's tendon weight and fibre direction) ride
along in ``attributes``. Everything here is vectorised; trimesh is used only where a test or an
export needs its richer checks.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Mesh:
    """A triangle mesh: ``vertices`` (N, 3) float, ``faces`` (M, 3) int, optional attributes."""

    vertices: np.ndarray
    faces: np.ndarray
    attributes: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def normals(self) -> np.ndarray:
        """Area-weighted, unit vertex normals (N, 3)."""
        return vertex_normals(self.vertices, self.faces)

    @property
    def volume(self) -> float:
        """Signed enclosed volume (m³); positive for a closed, outward-oriented mesh."""
        return signed_volume(self.vertices, self.faces)

    @property
    def area(self) -> float:
        """Total surface area (m²)."""
        v = self.vertices[self.faces]
        return float(0.5 * np.linalg.norm(cross3(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]),
                                          axis=1).sum())

    @property
    def is_watertight(self) -> bool:
        """Every edge is shared by exactly two faces, traversed once in each direction."""
        return is_closed_oriented(self.faces)

    def transformed(self, rotation: np.ndarray, translation: np.ndarray) -> Mesh:
        """A copy moved by ``x -> R x + t`` (attributes that are directions are rotated)."""
        attrs = {k: (v @ rotation.T if k in DIRECTION_ATTRIBUTES else v)
                 for k, v in self.attributes.items()}
        return Mesh(self.vertices @ rotation.T + translation, self.faces, attrs)

    def to_trimesh(self):  # pragma: no cover - thin adaptor
        import trimesh

        return trimesh.Trimesh(self.vertices, self.faces, process=False)


#: attribute names holding per-vertex directions (rotate with the mesh)
DIRECTION_ATTRIBUTES = frozenset({"fibre"})


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of (..., 3) arrays; several times faster than ``np.cross`` on small arrays."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def face_normals_unnormalised(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Cross products of each face's edges (twice the area times the unit normal)."""
    v = vertices[faces]
    return cross3(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted unit vertex normals (N, 3); isolated vertices get (0, 0, 1)."""
    fn = face_normals_unnormalised(vertices, faces)
    idx = faces.ravel()
    n = np.stack([np.bincount(idx, weights=np.repeat(fn[:, c], 3), minlength=len(vertices))
                  for c in range(3)], axis=1)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    out = np.divide(n, length, out=np.zeros_like(n), where=length > 0)
    out[length[:, 0] == 0] = (0.0, 0.0, 1.0)
    return out


def signed_volume(vertices: np.ndarray, faces: np.ndarray) -> float:
    """Signed volume by the divergence theorem (exact for a closed triangle mesh)."""
    a, b, c = vertices[faces[:, 0]], vertices[faces[:, 1]], vertices[faces[:, 2]]
    det = (a[:, 0] * (b[:, 1] * c[:, 2] - b[:, 2] * c[:, 1])
           + a[:, 1] * (b[:, 2] * c[:, 0] - b[:, 0] * c[:, 2])
           + a[:, 2] * (b[:, 0] * c[:, 1] - b[:, 1] * c[:, 0]))
    return float(det.sum() / 6.0)


def is_closed_oriented(faces: np.ndarray) -> bool:
    """True when each directed edge occurs once and its reverse occurs once (closed, oriented,
    edge-manifold)."""
    faces = np.asarray(faces)
    if faces.size == 0:
        return False
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    if np.any(e[:, 0] == e[:, 1]):
        return False
    n = int(faces.max()) + 1
    directed = e[:, 0].astype(np.int64) * n + e[:, 1]
    reverse = e[:, 1].astype(np.int64) * n + e[:, 0]
    uniq, counts = np.unique(directed, return_counts=True)
    if np.any(counts != 1):
        return False
    return bool(np.all(np.isin(reverse, uniq, assume_unique=False)))


def concatenate(meshes: list[Mesh]) -> Mesh:
    """One mesh holding all the given meshes' vertices and faces (attributes shared by all kept)."""
    offsets = np.cumsum([0] + [len(m.vertices) for m in meshes[:-1]])
    verts = np.concatenate([m.vertices for m in meshes])
    faces = np.concatenate([m.faces + o for m, o in zip(meshes, offsets)])
    keys = set.intersection(*(set(m.attributes) for m in meshes)) if meshes else set()
    attrs = {k: np.concatenate([m.attributes[k] for m in meshes]) for k in keys}
    return Mesh(verts, faces, attrs)
