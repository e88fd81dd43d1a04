"""Self-intersections of a triangle mesh: which pairs of its faces cross each other.

A uniform grid (cell about twice the mean edge length) culls the candidate pairs: every face is
entered in the cells its bounding box overlaps, and only faces sharing a cell whose boxes overlap
are tested. The exact test is the classic one built from orientation predicates: two triangles
in general position intersect iff an edge of one crosses the other (Möller, "A fast
triangle-triangle intersection test", 1997, states it with intervals; the predicate form is in
Shewchuk's robust-predicates notes). Neighbouring faces are handled exactly: faces sharing an
edge cannot cross without being coplanar, and faces sharing one vertex cross iff the edge
opposite that vertex in one face crosses the other face. Everything is vectorised over pairs.
"""

from __future__ import annotations

import numpy as np

from ..mesh import cross3


def _orient(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Signed volume of the tetrahedron (a, b, c, d), times 6."""
    return np.einsum("ij,ij->i", cross3(b - a, c - a), d - a)


def segments_cross_triangles(p: np.ndarray, q: np.ndarray, a: np.ndarray, b: np.ndarray,
                             c: np.ndarray) -> np.ndarray:
    """Whether segments p-q (N, 3) cross triangles (a, b, c) (N, 3 each), in general position."""
    sp, sq = _orient(a, b, c, p), _orient(a, b, c, q)
    straddle = sp * sq < 0
    o1, o2, o3 = _orient(p, q, a, b), _orient(p, q, b, c), _orient(p, q, c, a)
    same = ((o1 > 0) & (o2 > 0) & (o3 > 0)) | ((o1 < 0) & (o2 < 0) & (o3 < 0))
    return straddle & same


def _unique(x: np.ndarray) -> np.ndarray:
    """Sorted unique values (a sort beats the hash-based ``np.unique`` here)."""
    x = np.sort(x)
    return x[np.concatenate([[True], x[1:] != x[:-1]])] if len(x) else x


def candidate_face_pairs(vertices: np.ndarray, faces: np.ndarray,
                         cell: float | None = None, among: np.ndarray | None = None) -> np.ndarray:
    """Pairs (P, 2) of distinct faces (i < j) whose bounding boxes overlap, found with a uniform
    grid; with ``among`` (boolean, F) only the pairs with at least one of those faces."""
    tri = vertices[faces]
    lo, hi = tri.min(1), tri.max(1)
    if cell is None:
        edge = np.linalg.norm(tri[:, 1] - tri[:, 0], axis=1)
        cell = 2.0 * float(np.mean(edge))
    origin = lo.min(0)
    c0 = np.floor((lo - origin) / cell).astype(np.int64)
    c1 = np.floor((hi - origin) / cell).astype(np.int64)
    n = c1 - c0 + 1
    counts = n.prod(1)
    face = np.repeat(np.arange(len(faces)), counts)
    k = np.arange(len(face)) - np.repeat(np.cumsum(counts) - counts, counts)
    nf = n[face]
    ci = c0[face, 0] + k // (nf[:, 1] * nf[:, 2])
    cj = c0[face, 1] + (k // nf[:, 2]) % nf[:, 1]
    ck = c0[face, 2] + k % nf[:, 2]
    dims = c1.max(0) + 1
    key = (ci * dims[1] + cj) * dims[2] + ck
    order = np.argsort(key, kind="stable")
    key, face = key[order], face[order]
    bounds = np.flatnonzero(np.diff(key)) + 1
    start = np.concatenate([[0], bounds])
    size = np.diff(np.concatenate([start, [len(key)]]))
    # all pairs within each cell
    pairs = []
    for s in _unique(size[size > 1]):
        cells = start[size == s]
        members = face[cells[:, None] + np.arange(s)]  # (C, s)
        if among is not None:
            members = members[among[members].any(1)]
        iu, ju = np.triu_indices(s, 1)
        pair = np.stack([members[:, iu].ravel(), members[:, ju].ravel()], 1)
        if among is not None:
            pair = pair[among[pair].any(1)]
        pairs.append(pair)
    if not pairs:
        return np.zeros((0, 2), np.int64)
    pairs = np.concatenate(pairs)
    pairs = np.sort(pairs, axis=1)
    pairs = _unique(pairs[:, 0] * len(faces) + pairs[:, 1])
    pairs = np.stack([pairs // len(faces), pairs % len(faces)], 1)
    i, j = pairs[:, 0], pairs[:, 1]
    overlap = np.all((lo[i] <= hi[j]) & (lo[j] <= hi[i]), axis=1)
    return pairs[overlap]


def intersecting_pairs(vertices: np.ndarray, faces: np.ndarray,
                       among: np.ndarray | None = None) -> np.ndarray:
    """The pairs (P, 2) of faces of the mesh that cross each other (faces sharing an edge are
    never counted; faces sharing a vertex only when they cross away from it); with ``among``
    (boolean, F) only the pairs with at least one of those faces."""
    return crossing_pairs(vertices, faces, candidate_face_pairs(vertices, faces, among=among))


def crossing_pairs(vertices: np.ndarray, faces: np.ndarray, pairs: np.ndarray) -> np.ndarray:
    """Those of the face ``pairs`` (P, 2) of the mesh that cross each other (the exact test of
    :func:`intersecting_pairs`)."""
    if not len(pairs):
        return pairs
    fa, fb = faces[pairs[:, 0]], faces[pairs[:, 1]]
    shared = (fa[:, :, None] == fb[:, None, :])  # (P, 3, 3)
    n_shared = shared.any(2).sum(1)
    out = np.zeros(len(pairs), dtype=bool)
    v = vertices
    # disjoint faces: any edge of one crossing the other
    sel = np.flatnonzero(n_shared == 0)
    if len(sel):
        a, b = fa[sel], fb[sel]
        hit = np.zeros(len(sel), dtype=bool)
        for e in range(3):
            p, q = a[:, e], a[:, (e + 1) % 3]
            hit |= segments_cross_triangles(v[p], v[q], v[b[:, 0]], v[b[:, 1]], v[b[:, 2]])
            p, q = b[:, e], b[:, (e + 1) % 3]
            hit |= segments_cross_triangles(v[p], v[q], v[a[:, 0]], v[a[:, 1]], v[a[:, 2]])
        out[sel] = hit
    # one shared vertex: the edge opposite it in either face crossing the other face
    sel = np.flatnonzero(n_shared == 1)
    if len(sel):
        a, b = fa[sel], fb[sel]
        sa = np.argmax(shared[sel].any(2), axis=1)  # corner of a that is shared
        sb = np.argmax(shared[sel].any(1), axis=1)
        r = np.arange(len(sel))
        pa, qa = a[r, (sa + 1) % 3], a[r, (sa + 2) % 3]
        pb, qb = b[r, (sb + 1) % 3], b[r, (sb + 2) % 3]
        hit = segments_cross_triangles(v[pa], v[qa], v[b[:, 0]], v[b[:, 1]], v[b[:, 2]])
        hit |= segments_cross_triangles(v[pb], v[qb], v[a[:, 0]], v[a[:, 1]], v[a[:, 2]])
        out[sel] = hit
    return pairs[out]


def count_self_intersections(vertices: np.ndarray, faces: np.ndarray) -> int:
    """Number of pairs of faces of the mesh that cross each other."""
    return int(len(intersecting_pairs(vertices, faces)))


__all__ = ["candidate_face_pairs", "count_self_intersections", "crossing_pairs",
           "intersecting_pairs", "segments_cross_triangles"]
