"""Triangle meshes as plain numpy data, and the invariants we test them by.

A :class:`Mesh` is vertices (N, 3) float64 and faces (M, 3) int64 with counter-clockwise winding seen
from outside. Optional per-vertex attributes (e.g. a muscle's tendon weight and fibre direction) ride
along in ``attributes``. Everything here is vectorised; trimesh is used only where a test or an
export needs its richer checks.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import sparse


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


def dot3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Dot product over the last axis of (..., 3) arrays, rounded as ``np.sum(a * b, -1)``;
    several times faster than a reduction over a length-3 axis."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def length3(v: np.ndarray) -> np.ndarray:
    """Euclidean length over the last axis, kept as a length-1 axis."""
    return np.sqrt(dot3(v, v))[..., None]


def unit(v: np.ndarray) -> np.ndarray:
    """``v`` scaled to unit length along the last axis (zero vectors stay near zero)."""
    return v / np.maximum(length3(v), 1e-12)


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


def pair_faces(faces: np.ndarray) -> np.ndarray:
    """Faces paired across shared edges, as rows (u, w, p, q) standing for the two faces
    (u, p, q) and (w, q, p), which share the edge p–q.

    Greedy in face order, which pairs every face of a strip or fan of triangles. A face left
    without a partner gets w = p: its partner (p, q, p) is degenerate and adds nothing.
    """
    rows = faces.tolist()
    face_of_edge = {}
    for f, (x, y, z) in enumerate(rows):
        face_of_edge[x, y] = face_of_edge[y, z] = face_of_edge[z, x] = f
    used = [False] * len(rows)
    pairs = []
    for f, (x, y, z) in enumerate(rows):
        if used[f]:
            continue
        used[f] = True
        for u, p, q in ((x, y, z), (y, z, x), (z, x, y)):
            g = face_of_edge.get((q, p))
            if g is not None and not used[g]:
                used[g] = True
                pairs.append((u, sum(rows[g]) - p - q, p, q))
                break
        else:
            pairs.append((x, y, y, z))
    return np.array(pairs, dtype=np.int64).reshape(-1, 4)


class VolumeCubics:
    """Signed volumes of several closed meshes whose vertices move along straight lines.

    With vertices ``base + λ·offsets``, each mesh's divergence-theorem volume is a cubic in λ,
    so one pass over the faces gives its volume at every λ. Two faces (u, p, q) and (w, q, p)
    sharing the edge p–q contribute ``det(u, p, q) + det(w, q, p) = (u − w)·(p × q)`` (times 6),
    so the faces are taken in pairs (:func:`pair_faces`).

    Parameters
    ----------
    quads
        (Q, 4) face pairs of all meshes from :func:`pair_faces`, indexing the concatenated
        vertices; mesh i owns the rows ``starts[i]:starts[i + 1]`` (the last to the end).
    starts
        (K,) first row of each mesh.
    n_vertices
        Number of concatenated vertices.

    Notes
    -----
    An instance keeps its scratch arrays between calls (fresh large arrays cost a page fault
    per 4 KiB), so it must not be called from two threads at once.
    """

    def __init__(self, quads: np.ndarray, starts: np.ndarray, n_vertices: int):
        self.corners = np.ascontiguousarray(np.asarray(quads, dtype=np.intp).T)  # (4, Q)
        self.starts = np.asarray(starts, dtype=np.intp)
        self.table = np.empty((6, n_vertices))  # base, then offsets, component-major
        self.gathered = np.empty((6, 4, self.corners.shape[1]))
        self.work = np.empty((17, self.corners.shape[1]))

    def __call__(self, base: np.ndarray, offsets: np.ndarray,
                 origin: np.ndarray | None = None) -> np.ndarray:
        """Coefficients (K, 4) with V_i(λ) = c0 + c1·λ + c2·λ² + c3·λ³, for vertices
        ``base + λ·offsets`` (N, 3).

        The volume of a closed mesh does not depend on the origin, but the sum cancels the more
        the farther the mesh lies from it: ``origin`` (3,), a point near the meshes, is taken as
        the origin (for meshes 5 m away from the world origin this gains about 4 digits)."""
        table, g, w = self.table, self.gathered, self.work
        if origin is None:
            table[:3] = base.T
        else:
            np.subtract(base.T, np.asarray(origin, dtype=float)[:, None], out=table[:3])
        table[3:] = offsets.T
        for c in range(6):  # 1-D take into a buffer: far faster than fancy indexing
            np.take(table[c], self.corners, out=g[c], mode="clip")
        f, d = g[:3], g[3:]  # (3, 4, Q): component, corner (u, w, p, q), pair
        xf, xd, k0, k1, km, acc, tmp = w[0:3], w[3:6], w[6:9], w[9:12], w[12:15], w[15], w[16]
        np.subtract(f[:, 0], f[:, 1], out=xf)  # u − w = xf + λ·xd
        np.subtract(d[:, 0], d[:, 1], out=xd)
        fp, fq, dp, dq = f[:, 2], f[:, 3], d[:, 2], d[:, 3]
        for i, j, k in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):  # p × q = k0 + λ·km + λ²·k1
            np.multiply(fp[j], fq[k], out=k0[i])
            np.multiply(fp[k], fq[j], out=tmp)
            k0[i] -= tmp
            np.multiply(dp[j], dq[k], out=k1[i])
            np.multiply(dp[k], dq[j], out=tmp)
            k1[i] -= tmp
            np.multiply(dp[j], fq[k], out=km[i])
            np.multiply(dp[k], fq[j], out=tmp)
            km[i] -= tmp
            np.multiply(fp[j], dq[k], out=tmp)
            km[i] += tmp
            np.multiply(fp[k], dq[j], out=tmp)
            km[i] -= tmp
        # (xf + λ·xd)·(k0 + λ·km + λ²·k1), summed over each mesh's pairs
        out = np.empty((4, len(self.starts)))
        powers = [[(xf, k0)], [(xd, k0), (xf, km)], [(xd, km), (xf, k1)], [(xd, k1)]]
        for n, products in enumerate(powers):
            terms = [(x[i], y[i]) for x, y in products for i in range(3)]
            np.multiply(*terms[0], out=acc)
            for x, y in terms[1:]:
                np.multiply(x, y, out=tmp)
                acc += tmp
            out[n] = np.add.reduceat(acc, self.starts)
        return out.T / 6.0


class GeneratedVolume:
    """Signed volume of a closed mesh whose vertices are fixed linear combinations of a few
    generator vectors, as a cubic in a factor λ that scales some of the generators.

    With vertices ``v = R @ G`` (R: (N, n) fixed coefficients, G: (n, 3) generators), the
    divergence-theorem volume is a fixed combination of the determinants det(G_a, G_b, G_c)
    of generator triples: (1/6)·Σ_t w_t·det(G_a, G_b, G_c). The weights follow once from the
    face pairs (:func:`pair_faces`); generator g scales with λ^power[g] (0 or 1), so each
    triple adds to one power of λ. For a tube of elliptic rings (generators: each ring's
    centre and semi-axes) a few hundred triples replace a thousand faces.

    Parameters
    ----------
    coefficients
        (N, n) vertex coefficients R.
    quads
        (Q, 4) face pairs of the mesh from :func:`pair_faces`.
    power
        (n,) 0 for a generator that stays, 1 for one that scales with λ.
    """

    def __init__(self, coefficients: np.ndarray, quads: np.ndarray, power: np.ndarray):
        r = np.asarray(coefficients, dtype=float)
        n = r.shape[1]
        # each pair adds det(u − w, p, q): expand the three rows over their generators
        rows = [r[quads[:, 0]] - r[quads[:, 1]], r[quads[:, 2]], r[quads[:, 3]]]
        width = [int((x != 0).sum(1).max()) for x in rows]
        # per row its nonzero columns first (then padding), and their coefficients
        index = [np.argsort(x == 0, axis=1, kind="stable")[:, :k]
                 for x, k in zip(rows, width, strict=True)]
        (xi, yi, zi), (xv, yv, zv) = index, [np.take_along_axis(x, i, 1)
                                             for x, i in zip(rows, index, strict=True)]
        shape = (len(quads), *width)
        a = np.broadcast_to(xi[:, :, None, None], shape).ravel()
        b = np.broadcast_to(yi[:, None, :, None], shape).ravel()
        c = np.broadcast_to(zi[:, None, None, :], shape).ravel()
        w = (xv[:, :, None, None] * yv[:, None, :, None] * zv[:, None, None, :]).ravel()
        keep = (w != 0) & (a != b) & (b != c) & (a != c)
        triple = np.stack([a[keep], b[keep], c[keep]], 1)
        # det is antisymmetric: sort each triple, with the sign of the permutation
        order = np.argsort(triple, axis=1)
        inversions = ((order[:, 0] > order[:, 1]).astype(int) + (order[:, 0] > order[:, 2])
                      + (order[:, 1] > order[:, 2]))
        triple = np.take_along_axis(triple, order, 1)
        key = (triple[:, 0] * n + triple[:, 1]) * n + triple[:, 2]
        keys, where = np.unique(key, return_inverse=True)
        weight = np.bincount(where, weights=(1 - 2 * (inversions % 2)) * w[keep])
        # cancelling sums (e.g. of cos θ round a ring) leave rounding noise: drop it
        keep = np.abs(weight) > 1e-12 * np.abs(weight).max()
        keys, weight = keys[keep], weight[keep]
        self.triples = np.stack([keys // (n * n), keys // n % n, keys % n])  # (3, T)
        self.weights = np.zeros((len(keys), 4))  # (T, 4): per power of λ, over 6
        self.weights[np.arange(len(keys)), np.asarray(power)[self.triples].sum(0)] = weight / 6

    def __call__(self, generators: np.ndarray) -> np.ndarray:
        """Coefficients (..., 4) with V(λ) = c0 + c1·λ + c2·λ² + c3·λ³ for generators
        (..., n, 3) (leading axes: several meshes of this topology). Give positions relative
        to a point near the mesh: far from the origin the determinants cancel."""
        a, b, c = (np.take(generators, t, axis=-2) for t in self.triples)
        return dot3(a, cross3(b, c)) @ self.weights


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


def capped_grid_faces(rings: int, around: int) -> np.ndarray:
    """Faces of a closed grid: vertex 0 a pole, then ``rings`` rings of ``around`` vertices,
    then the other pole (the last vertex). Quads split along (a, c); ring-to-ring strips first,
    then the two pole fans. Counter-clockwise seen from outside when the rings turn
    counter-clockwise about the direction from the first pole to the last."""
    m = around
    i = np.arange(rings - 1)[:, None]
    j = np.arange(m)[None, :]
    a = 1 + i * m + j
    b = 1 + i * m + (j + 1) % m
    c = 1 + (i + 1) * m + (j + 1) % m
    d = 1 + (i + 1) * m + j
    jj = np.arange(m)
    last = 1 + (rings - 1) * m
    return np.concatenate([
        np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3),
        np.stack([np.zeros(m, int), 1 + (jj + 1) % m, 1 + jj], -1),
        np.stack([last + jj, last + (jj + 1) % m, np.full(m, rings * m + 1)], -1)])


def torus_grid_faces(rings: int, around: int) -> np.ndarray:
    """Faces of a grid closed in both directions (a torus, or a closed tube): ``rings`` rings of
    ``around`` vertices, ring i's vertex j at ``i * around + j``, the last ring joined to the
    first. Quads split along (a, c); all (a, b, c) triangles first, then all (a, c, d)."""
    m = around
    i = np.arange(rings)[:, None]
    j = np.arange(m)[None, :]
    a = i * m + j
    b = i * m + (j + 1) % m
    c = ((i + 1) % rings) * m + (j + 1) % m
    d = ((i + 1) % rings) * m + j
    return np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                           np.stack([a, c, d], -1).reshape(-1, 3)])


def edges_of(faces: np.ndarray) -> np.ndarray:
    """Unique undirected edges (E, 2), smaller index first."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    return np.unique(np.sort(e, axis=1), axis=0)


def vertex_adjacency(faces: np.ndarray, n_vertices: int) -> sparse.csr_matrix:
    """The symmetric vertex adjacency (N, N) of a triangle mesh: 1.0 where two vertices share an
    edge, else 0."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    a = sparse.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])),
                          shape=(n_vertices, n_vertices)).tocsr()
    return ((a + a.T) > 0).astype(float).tocsr()
