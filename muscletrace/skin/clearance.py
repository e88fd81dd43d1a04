"""Clearance of the skin against the exact tissue meshes: the last projection of a frame's skin,
which moves every vertex found inside a muscle or bone mesh out of it (METHOD.md §3b, "the skin
must not sink into the tissue").

The film measures the tissue through its primitives (:mod:`.queries`): bones on distance grids
(to within about a millimetre), fans as their meshes, the fusiform and multi-headed muscles as
tubes of elliptic sections, whose distance is up to a few millimetres too far out where a
muscle's mesh bulges between its sections or its section is flat. And where two muscles overlap
(calf on hamstrings in a deep knee bend) the floor kept from one can leave the skin inside the
other. The film's result is therefore checked against the meshes themselves, as
:func:`muscletrace.skin.frame_stats` measures it (ray parity for inside), and each vertex found
inside is moved out:

1. for each mesh the vertex is in, the nearest point of its surface, :data:`MARGIN` beyond it,
   is a way out; the vertex takes the nearest of them that lies outside every mesh;
2. where none does (the lens where two muscles overlap, or muscles meeting round a vertex, where
   the nearest way out of one leads into another) the vertex marches: along the skin's normal,
   against it, towards each mesh's nearest surface point and along :data:`MARCH_DIRECTIONS`
   directions over the sphere, sampled every :data:`MARCH_COARSE` up to :data:`MARCH_REACH`,
   and takes the nearest sample outside every mesh, refined back along its direction to
   :data:`MARCH_STEP`, and :data:`MARGIN` beyond it where that is outside every mesh too.

No vertex moves further than :data:`MARCH_REACH`; one with no way out within it keeps its place.

Only vertices inside tissue move, and by little (the film leaves some dozens of vertices of a
frame inside, most by under a millimetre, the deepest by about a centimetre), so the skin's shape
elsewhere is the film's; but a vertex moved out can leave its faces crossing another sheet of the
skin (coarse, every third bundled frame: 2% more crossing face pairs; default resolution, eight
frames: 5% more).

The rigid bones' inside tests and face trees are built once per body in node-local coordinates
(:class:`RigidBones`); the muscles' and the hands' articulated bones' are built per frame.
"""

from __future__ import annotations

import numpy as np

from ..mesh import vertex_normals
from .queries import RayParity, face_tree, nearest_on_faces

#: how far (m) beyond the surface a vertex moved out of a mesh is put
MARGIN = 0.0003

#: the march: its reach (m), the spacing of the samples it tries in every direction (m), in
#: chunks of this many, and the spacing (m) of those it then tries back along the best one
MARCH_REACH = 0.04
MARCH_COARSE = 0.002
MARCH_CHUNK = 2
MARCH_STEP = 0.0005

#: directions (a Fibonacci sphere) also tried by the march, for a vertex where muscles meet
MARCH_DIRECTIONS = 64

#: the nearest face centroids whose triangles are searched for a point's nearest surface point
NEAREST_K = 8


def _fibonacci_sphere(n: int) -> np.ndarray:
    """n unit vectors spread evenly over the sphere."""
    i = np.arange(n) + 0.5
    z = 1.0 - 2.0 * i / n
    r = np.sqrt(1.0 - z * z)
    a = np.pi * (3.0 - np.sqrt(5.0)) * i
    return np.stack([r * np.cos(a), r * np.sin(a), z], 1)


_SPHERE = _fibonacci_sphere(MARCH_DIRECTIONS)


class _Part:
    """One closed tissue mesh in its own frame (a rigid bone's node-local coordinates, or the
    world), with its inside test and face tree built when first needed."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray):
        self.vertices, self.faces = vertices, faces
        self.lo, self.hi = vertices.min(0), vertices.max(0)
        self._parity: RayParity | None = None
        self._tree: tuple | None = None

    @property
    def parity(self) -> RayParity:
        if self._parity is None:
            self._parity = RayParity(self.vertices, self.faces)
        return self._parity

    @property
    def tree(self) -> tuple:
        if self._tree is None:
            self._tree = face_tree([(self.vertices, self.faces)])
        return self._tree


class RigidBones:
    """The bones of a body that ride on one node each, in their node-local coordinates: their
    inside tests and face trees are built once per body and serve every frame (the hands'
    articulated bones are posed per frame)."""

    def __init__(self, body):
        self.names, self.nodes, self.parts = [], [], []
        for name, bone in body.bones.items():
            if bone.segments:
                continue
            self.names.append(name)
            self.nodes.append(body.bone_nodes[name])
            self.parts.append(_Part(np.asarray(bone.mesh.vertices, float),
                                    np.asarray(bone.mesh.faces, np.int64)))


class Tissue:
    """The closed tissue meshes of one frame: the rigid bones (:class:`RigidBones`) moved by
    their nodes' transforms, and the other meshes in world space."""

    def __init__(self, meshes: list[tuple[np.ndarray, np.ndarray]],
                 rigid: RigidBones | None = None, rotations: np.ndarray | None = None,
                 translations: np.ndarray | None = None, kinds: list[str] | None = None):
        self.parts: list[_Part] = []
        #: (R, t) per part: world = R·local + t (None: the part is in world space)
        self.frames: list[tuple[np.ndarray, np.ndarray] | None] = []
        #: "bone" or "muscle", per part
        self.kinds: list[str] = []
        if rigid is not None:
            for node, part in zip(rigid.nodes, rigid.parts):
                self.parts.append(part)
                self.frames.append((rotations[node], translations[node]))
                self.kinds.append("bone")
        for (v, f), kind in zip(meshes, kinds or ["muscle"] * len(meshes)):
            self.parts.append(_Part(np.asarray(v, float), np.asarray(f, np.int64)))
            self.frames.append(None)
            self.kinds.append(kind)

    @classmethod
    def of_frame(cls, frame, rigid: RigidBones | None = None) -> Tissue:
        """The bones and muscles of a :class:`muscletrace.frame.Frame` (the bones in ``rigid``
        from their node-local meshes)."""
        skip = set(rigid.names) if rigid is not None else set()
        meshes = [(m.vertices, m.faces) for n, m in frame.bones.items() if n not in skip]
        kinds = ["bone"] * len(meshes) + ["muscle"] * len(frame.muscle_states)
        meshes += [(st.mesh.vertices, st.mesh.faces) for st in frame.muscle_states.values()]
        return cls(meshes, rigid, frame.node_rotations, frame.node_translations, kinds)

    def __len__(self) -> int:
        return len(self.parts)

    def _local(self, points: np.ndarray, j: int) -> np.ndarray:
        fr = self.frames[j]
        return points if fr is None else (points - fr[1]) @ fr[0]

    def _hits(self, j: int, points: np.ndarray) -> np.ndarray:
        """Indices of the points (N, 3) inside mesh j."""
        part = self.parts[j]
        local = self._local(points, j)
        box = np.flatnonzero(np.all((local >= part.lo) & (local <= part.hi), axis=1))
        return box[part.parity.inside(local[box])] if len(box) else box

    def inside(self, points: np.ndarray, among: dict[str, np.ndarray] | None = None
               ) -> np.ndarray:
        """Boolean (N, M): which of the points lie inside which mesh; with ``among`` (kind ->
        boolean (N,)), a point is tested against the meshes of a kind only where it holds."""
        out = np.zeros((len(points), len(self.parts)), bool)
        if not len(points):
            return out
        which = {k: np.flatnonzero(v) for k, v in (among or {}).items()}
        for j in range(len(self.parts)):
            sub = which.get(self.kinds[j])
            hit = self._hits(j, points if sub is None else points[sub])
            out[hit if sub is None else sub[hit], j] = True
        return out

    def inside_any(self, points: np.ndarray) -> np.ndarray:
        """Boolean (N,): which of the points lie inside any mesh (a point found inside one is
        not tested against the rest)."""
        out = np.zeros(len(points), bool)
        rest = np.arange(len(points))
        for j in range(len(self.parts)):
            if not len(rest):
                break
            hit = self._hits(j, points[rest])
            out[rest[hit]] = True
            rest = np.delete(rest, hit)
        return out

    def nearest(self, points: np.ndarray, j: int) -> np.ndarray:
        """The nearest points (N, 3) on the surface of mesh j."""
        tree, corners, _ = self.parts[j].tree
        _, out = nearest_on_faces(self._local(points, j), tree, corners,
                                  min(NEAREST_K, len(corners)))
        fr = self.frames[j]
        return out if fr is None else out @ fr[0].T + fr[1]


def clear_tissue(x: np.ndarray, faces: np.ndarray, tissue: Tissue,
                 candidates: np.ndarray | None = None,
                 among: dict[str, np.ndarray] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """The skin x (V, 3) with every vertex inside a tissue mesh moved out (see the module's
    docstring); only the ``candidates`` (indices; default all) are tested, and with ``among``
    (kind -> boolean (V,)) only those of them where it holds against the meshes of a kind.
    Returns the new positions and the indices of the vertices found inside (all moved but any
    with no way out within :data:`MARCH_REACH`)."""
    x = np.array(x, float)
    idx = np.arange(len(x)) if candidates is None else np.asarray(candidates, np.int64)
    ins = tissue.inside(x[idx], None if among is None else
                        {k: np.asarray(v, bool)[idx] for k, v in among.items()})
    keep = ins.any(1)
    idx, ins = idx[keep], ins[keep]
    if not len(idx):
        return x, idx
    # a way out of each mesh the vertex is in: its nearest surface point, a margin beyond
    rows, cols = np.nonzero(ins)
    exits = np.empty((len(rows), 3))
    for j in np.unique(cols):
        sel = cols == j
        p = x[idx[rows[sel]]]
        cp = tissue.nearest(p, j)
        out = cp - p
        out /= np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-12)
        exits[sel] = cp + MARGIN * out
    length = np.linalg.norm(exits - x[idx[rows]], axis=1)
    ok = (length <= MARCH_REACH) & ~tissue.inside_any(exits)
    # each vertex takes the nearest of its ways out that is outside every mesh ...
    order = np.lexsort((length + np.where(ok, 0.0, np.inf), rows))
    first = order[np.r_[True, rows[order][1:] != rows[order][:-1]]]
    take = first[ok[first]]
    x[idx[rows[take]]] = exits[take]
    # ... and where none is, marches
    rest = np.setdiff1d(idx, idx[rows[take]])
    if len(rest):
        x[rest] = _march(x, faces, rest, tissue)
    return x, idx


def _march(x: np.ndarray, faces: np.ndarray, verts: np.ndarray, tissue: Tissue) -> np.ndarray:
    """New positions of the vertices ``verts`` (all inside some tissue): the nearest sample
    outside every mesh along the skin's normal, against it (a sheet pressed into the tissue of
    the part it faces backs out), towards the nearest surface point of each mesh the vertex
    is in, or along any of :data:`MARCH_DIRECTIONS` directions spread over the sphere (where
    several muscles meet, the way out of one leads into another), :data:`MARGIN` further (or
    the sample itself where that margin reaches into a mesh: a thin gap between two meshes); a
    vertex with no such sample within :data:`MARCH_REACH` keeps its place."""
    p0 = x[verts]
    normal = vertex_normals(x, faces)[verts]
    dirs = [normal, -normal] + [np.broadcast_to(d, p0.shape) for d in _SPHERE]
    ins = tissue.inside(p0)
    for j in np.flatnonzero(ins.any(0)):
        d = np.zeros_like(p0)
        sel = ins[:, j]
        cp = tissue.nearest(p0[sel], j)
        d[sel] = cp - p0[sel]
        dirs.append(d)
    dirs = np.stack(dirs, 1)  # (N, D, 3)
    norm = np.linalg.norm(dirs, axis=2)
    dirs /= np.maximum(norm, 1e-12)[:, :, None]
    # a zero direction (towards a mesh the vertex is not in) never counts
    valid = norm > 0.5
    coarse = np.arange(1, int(round(MARCH_REACH / MARCH_COARSE)) + 1) * MARCH_COARSE
    fine = np.arange(-int(round(MARCH_COARSE / MARCH_STEP)) + 1, 1) * MARCH_STEP  # (.., 0]
    out = p0.copy()
    todo = np.arange(len(verts))
    # out from the vertex a few coarse samples at a time, so that most stop after the first few
    for chunk in np.array_split(coarse, max(1, len(coarse) // MARCH_CHUNK)):
        if not len(todo):
            break
        n, nd, ns = len(todo), dirs.shape[1], len(chunk)
        p = (p0[todo][:, None, None, :]
             + chunk[None, None, :, None] * dirs[todo][:, :, None, :])  # (n, D, S, 3)
        free = ~tissue.inside_any(p.reshape(-1, 3)).reshape(n, nd, ns)
        free &= valid[todo][:, :, None]
        first = np.where(free.any(2), np.argmax(free, axis=2), ns)  # (n, D)
        k = first.min(axis=1)
        found = k < ns
        rows, k, first = todo[found], k[found], first[found]
        # back along every direction that reached the least coarse step, to the first free
        # fine sample before it; the nearest of those (of equals, the first direction: the
        # normal first)
        tied = first == k[:, None]  # (m, D)
        r, c = np.nonzero(tied)
        s = chunk[k[r]][:, None] + fine[None, :]  # (T, F), the last one the free coarse sample
        q = p0[rows[r]][:, None, :] + s[:, :, None] * dirs[rows[r], c][:, None, :]
        ok = ~tissue.inside_any(q.reshape(-1, 3)).reshape(len(r), len(fine))
        ok[:, -1] = True
        reach = np.full(tied.shape, np.inf)
        reach[r, c] = s[np.arange(len(r)), np.argmax(ok, axis=1)]
        best = np.argmin(reach, axis=1)
        length = reach[np.arange(len(rows)), best]
        step = dirs[rows, best]
        out[rows] += (length + MARGIN)[:, None] * step
        # the margin beyond the free sample can reach into a mesh where two meshes leave only a
        # thin gap between them: there the free sample itself is taken
        into = tissue.inside_any(out[rows])
        out[rows[into]] = p0[rows[into]] + length[into, None] * step[into]
        todo = todo[~found]
    return out


__all__ = ["MARCH_REACH", "MARGIN", "RigidBones", "Tissue", "clear_tissue"]
