"""Self-contact of the skin: finding the sheets of the skin that cross each other and pushing them
apart (METHOD.md §3b, "a collision pass on the skin's own triangles").

Where two parts of the body press together (inside of the elbow, back of the knee, armpit, groin)
the two skins over them can cross, because each follows its own tissue. The skin is one closed,
outward-oriented surface, so two of its sheets in contact face each other, and each must stay on
the outer side of the other. Per round:

1. *Broad phase*: pairs of vertices nearer than a little more than the longest edge (a k-d
   tree) that were much further apart on the rest skin, or whose rest normals face each other
   (two sheets already close in the rest pose: the hand beside the thigh): those are distinct
   sheets come together. Two crossing triangles always have such a pair of corners, since the
   crossing point is within an edge of a corner of each.
2. *Narrow phase*: the faces round those vertices are tested exactly for crossing
   (:func:`.intersections.intersecting_pairs`).
3. *Response*: for a crossing pair of faces A, B that face each other, every corner of A behind
   B's plane (or nearer to it than the gap) moves by half the shortfall out of the crease: along
   the sum of the two faces' normals, which points out of the V the two sheets make and away
   from both tissues (along B's normal where the sheets are nearly parallel: their normals more
   than about 145° apart, :data:`OPENING`); the same for B. The moves
   of a vertex are averaged over its pairs (the Jacobi form of position-based contact, Müller et
   al., "Position based dynamics", 2007). Crossing faces that
   do not face each other are a fold of one sheet: their corners move to the mean of their
   neighbours (a Laplacian step), which unfolds it.

After the rounds, the skin round the faces still crossing is smoothed (:meth:`SelfContact.relax`).

The caller re-applies its constraints against the tissue after each round (:mod:`.film`).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse
from scipy.spatial import cKDTree

from ..mesh import cross3, edges_of, vertex_normals
from .intersections import intersecting_pairs

#: the broad phase looks this many times the longest edge (at the 99th percentile) around a vertex
REACH = 1.25

#: vertices nearer than this many mean edges on the rest skin are on the same sheet
SAME_SHEET = 1.2

#: a crossing corner slides out of the crease along the sum of the two faces' normals when that
#: sum is at least this long (the sheets meet in a V, their normals less than about 145° apart),
#: else along the other face's normal (coarse, every third bundled frame: at 0.3, about 171°,
#: 11,082 crossing face pairs were left; at 0.6, 9,551, and the deepest vertex 10.4 -> 7.1 mm)
OPENING = 0.6

#: the longest move (m) of a vertex in one round
MAX_STEP = 0.01

#: two vertices are on different sheets when they are this many times nearer than on the rest skin
CLOSING = 2.0

#: crossing faces whose normals make a cosine below this face each other (two sheets in contact)
FACING = -0.2

#: two near vertices whose rest normals make a cosine below this are on different sheets, however
#: near they were on the rest skin
REST_FACING = -0.5

#: the relaxation of a crease after the pushes (:meth:`SelfContact.relax`): the corners of the
#: crossing faces and this many rings round them ...
RELAX_RINGS = 2
#: ... take this many Laplacian steps ...
RELAX_STEPS = 3
#: ... each this fraction of the way to the mean of their neighbours
RELAX_RATE = 0.5


class SelfContact:
    """Self-contact of one fixed-topology skin (built once per skin model).

    Parameters
    ----------
    rest_vertices, faces
        The rest skin.
    gap
        The separation (m) kept between two sheets in contact.
    adjacency
        The skin's vertex adjacency (:func:`muscletrace.mesh.vertex_adjacency`).
    """

    def __init__(self, rest_vertices: np.ndarray, faces: np.ndarray, gap: float,
                 adjacency: sparse.csr_matrix):
        self.rest = np.asarray(rest_vertices, float)
        self.faces = np.asarray(faces, np.int64)
        self.gap = float(gap)
        n = len(self.rest)
        self.edges = edges_of(self.faces)
        self.same_sheet = SAME_SHEET * float(np.mean(np.linalg.norm(
            self.rest[self.edges[:, 0]] - self.rest[self.edges[:, 1]], axis=1)))
        rows = self.faces.ravel()
        cols = np.repeat(np.arange(len(self.faces)), 3)
        #: vertex -> incident faces (CSR)
        self.vertex_faces = sparse.csr_matrix((np.ones(len(rows), bool), (rows, cols)),
                                              shape=(n, len(self.faces)))
        self.adjacency = adjacency
        self.degree = np.asarray(self.adjacency.sum(1)).ravel()
        self.rest_normals = vertex_normals(self.rest, self.faces)

    def near_vertices(self, x: np.ndarray, among: np.ndarray | None = None) -> np.ndarray:
        """Vertices (indices) near a vertex of another sheet (the broad phase); with ``among``
        (indices), only the pairs with one of those vertices."""
        edge = np.linalg.norm(x[self.edges[:, 0]] - x[self.edges[:, 1]], axis=1)
        reach = REACH * float(np.percentile(edge, 99))
        tree = cKDTree(x)
        if among is None:
            pairs = tree.query_pairs(reach, output_type="ndarray")
        else:
            near = cKDTree(x[among]).sparse_distance_matrix(tree, reach, output_type="ndarray")
            pairs = np.stack([among[near["i"]], near["j"]], 1).astype(np.int64)
            pairs = pairs[pairs[:, 0] != pairs[:, 1]]
        if not len(pairs):
            return np.zeros(0, np.int64)
        far = np.linalg.norm(self.rest[pairs[:, 0]] - self.rest[pairs[:, 1]], axis=1)
        now = np.linalg.norm(x[pairs[:, 0]] - x[pairs[:, 1]], axis=1)
        # neighbours on one sheet are about as far apart as on the rest skin; two sheets come
        # together from much further apart, or were already face to face on the rest skin
        facing = np.einsum("ij,ij->i", self.rest_normals[pairs[:, 0]],
                           self.rest_normals[pairs[:, 1]]) < REST_FACING
        pairs = pairs[(far > np.maximum(CLOSING * now, self.same_sheet)) | facing]
        return np.unique(pairs.ravel())

    def crossing(self, x: np.ndarray) -> np.ndarray:
        """Pairs (P, 2) of faces of the skin at positions x that cross each other, found in the
        regions where distinct sheets come near each other."""
        verts = self.near_vertices(x)
        if not len(verts):
            return np.zeros((0, 2), np.int64)
        sub = np.unique(self.vertex_faces[verts].indices)
        pairs = intersecting_pairs(x, self.faces[sub])
        return sub[pairs]

    def push(self, x: np.ndarray, pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """One response to the crossing face ``pairs``: new positions and the moved vertices."""
        n = len(x)
        if not len(pairs):
            return x, np.zeros(n, bool)
        # unit normals and centres of the faces in the pairs only (indexed like ``pairs``)
        used, local = np.unique(pairs, return_inverse=True)
        local = local.reshape(pairs.shape)
        tri = x[self.faces[used]]
        normal = cross3(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-15)
        centre = tri.mean(1)
        a, b = local[:, 0], local[:, 1]
        facing = np.einsum("ij,ij->i", normal[a], normal[b]) < FACING
        total = np.zeros((n, 3))
        count = np.zeros(n)
        for this, other in ((a[facing], b[facing]), (b[facing], a[facing])):
            corners = self.faces[used[this]]  # (P, 3)
            nb, cb = normal[other], centre[other]
            s = np.einsum("pkj,pj->pk", x[corners] - cb[:, None], nb)  # (P, 3)
            short = np.maximum(self.gap - s, 0.0)
            # out of the crease: along the sum of the two normals (the valley's opening), which
            # leaves both tissues; along the other's normal where the sheets are parallel
            d = normal[this] + nb
            dn = np.linalg.norm(d, axis=1, keepdims=True)
            d = np.where(dn > OPENING, d / np.maximum(dn, 1e-12), nb)
            along = np.maximum(np.einsum("ij,ij->i", d, nb), 0.1)
            step = np.minimum(0.5 * short / along[:, None], MAX_STEP)
            np.add.at(total, corners.ravel(), (step[..., None] * d[:, None]).reshape(-1, 3))
            np.add.at(count, corners.ravel(), (short > 0).ravel().astype(float))
        out = x.copy()
        moved = count > 0
        out[moved] += total[moved] / count[moved, None]
        fold = np.unique(self.faces[used[np.r_[a[~facing], b[~facing]]]].ravel())
        if len(fold):
            mean = (self.adjacency[fold] @ x) / self.degree[fold, None]
            out[fold] = mean
            moved[fold] = True
        return out, moved


    def relax(self, x: np.ndarray, pairs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Smooth the skin round the crossing face ``pairs``: the corners of those faces and
        :data:`RELAX_RINGS` rings round them take :data:`RELAX_STEPS` Laplacian steps of rate
        :data:`RELAX_RATE` (the rest stay fixed). Where two limbs' skins interpenetrate the
        pushes leave both crumpled, and crumpled sheets cross each other along a jagged line;
        smoothed they cross less (default resolution, eight bundled frames: 7660 -> 5343
        crossing face pairs). It also draws them a little nearer the tissue, which the caller's
        last check against the tissue meshes undoes where they reach it. Returns the new
        positions and the moved vertices (boolean, V)."""
        moved = np.zeros(len(x), bool)
        if not len(pairs):
            return x, moved
        moved[self.faces[np.unique(pairs.ravel())].ravel()] = True
        for _ in range(RELAX_RINGS):
            moved |= (self.adjacency @ moved.astype(float)) > 0
        idx = np.flatnonzero(moved)
        rows = self.adjacency[idx]
        degree = self.degree[idx, None]
        x = x.copy()
        for _ in range(RELAX_STEPS):
            x[idx] += RELAX_RATE * ((rows @ x) / degree - x[idx])
        return x, moved


class CrossingTracker:
    """The crossing face pairs of one skin while some of its vertices move (the rounds of the
    self-contact pass of one frame): after the first broad phase over the whole skin
    (:meth:`SelfContact.crossing`), a round looks again only round the vertices that moved.

    A pair of vertices neither of which moved is as near or far as before, so the broad phase
    over the pairs with a moved vertex finds the near vertices that a broad phase over the whole
    skin would find anew; of the faces round them and those that crossed before, the pairs
    with a moved corner are tested exactly, and a pair none of whose corners moved keeps its
    state. (So it finds every pair the whole-skin search finds, and a few more: faces that
    still cross after their corners stopped being near another sheet's by the broad phase's
    measure.)
    """

    def __init__(self, contact: SelfContact, x: np.ndarray):
        self.contact = contact
        self.pairs = contact.crossing(x)

    def update(self, x: np.ndarray, moved: np.ndarray) -> np.ndarray:
        """The crossing pairs (P, 2) at x after the ``moved`` vertices (boolean, V) moved."""
        idx = np.flatnonzero(moved)
        if not len(idx):
            return self.pairs
        c = self.contact
        near = c.near_vertices(x, among=idx)
        corners = c.faces[self.pairs.ravel()].ravel() if len(self.pairs) else near[:0]
        verts = np.union1d(near, corners)
        if not len(verts):
            self.pairs = np.zeros((0, 2), np.int64)
            return self.pairs
        sub = np.unique(c.vertex_faces[verts].indices)
        # a pair of faces none of whose corners moved crosses as before: test only the others
        stirred = moved[c.faces].any(1)
        kept = self.pairs[~stirred[self.pairs].any(1)]
        # (both sorted within a pair: sub is increasing and the pairs found have i < j)
        new = sub[intersecting_pairs(x, c.faces[sub], among=stirred[sub])]
        self.pairs = np.unique(np.concatenate([kept, new]), axis=0)
        return self.pairs


__all__ = ["CrossingTracker", "SelfContact"]
