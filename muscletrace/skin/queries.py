"""Distances from skin points to the body's tissue (muscles and bones), bound once and vectorised.

The film needs, many times per frame, the distance from every skin vertex to the nearest muscle or
bone surface and the direction away from it. Testing every vertex against every tissue triangle
is far too slow, so the tissue is described by a few kinds of *primitives* and each skin vertex is
*bound* once (per body and resolution) to the few primitives that can come near it in any pose
(METHOD.md §3b, "cheap distance queries"):

``bone``
    All bones of one skeleton node, as a signed distance grid in the node's frame, built once from
    the bone meshes (exact point-triangle distances, sign by ray parity). Bones are rigid, so a
    query is a rigid transform and a trilinear look-up.
``tube``
    A segment between two consecutive cross-section rings of a fusiform muscle or of one head or
    the common belly of a multi-headed muscle. Each ring is fitted per frame by an ellipse (centre
    and axes from the ring's covariance, exact for the elliptic rings the muscles are built from);
    the distance is the distance to the segment minus the section radius towards the point.
    A vertex is measured against every segment of each tube muscle it is bound to
    (:meth:`TissueModel.whole_muscles`). Against the muscle meshes, for skin within 1 cm of
    them, the distance is then at most 2.6 mm too far out (coarse; 150° knee, 140° elbow, the
    arm raised 150°), but 7.3 mm on the flat rectus abdominis, whose sections (about 4.5:1) make
    the radial distance overstate the normal one; exact point-ellipse distances did not help
    the other muscles (tried, not kept).
``sheet``
    A point of a fan muscle's mid-sheet (the midpoint of two opposite ring vertices), with the
    sheet's normal there, its half thickness and the radius of the patch of sheet it stands for:
    the distance is that to a disc of that radius in the sheet's tangent plane, less the half
    thickness. The discs of neighbouring points overlap, so together they cover the sheet.

Muscle primitives are rebuilt per frame from the muscle meshes (fixed topology), so they follow
the bulging muscles exactly. :func:`inside_depth` gives an exact check against the real triangle
meshes (ray parity and point-triangle distance), used for the penetration figure reported per
frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from ..mesh import vertex_normals
from .fans import FanMeshes, FanPose

# ------------------------------------------------------------------------------------------------
# small vectorised geometry
# ------------------------------------------------------------------------------------------------


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i->...", a, b)


def first_min(values: np.ndarray, start: np.ndarray,
              run: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per run of ``values`` (runs begin at the indices ``start``; ``run`` is each value's run):
    the least value and the index of its first occurrence."""
    least = np.minimum.reduceat(values, start)
    pos = np.flatnonzero(values == least[run])
    first = np.empty(len(start), dtype=np.int64)
    first[run[pos][::-1]] = pos[::-1]
    return least, first


def closest_on_triangles(p: np.ndarray, a: np.ndarray, b: np.ndarray,
                         c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closest points on triangles (a, b, c) to points p, all (N, 3), and their barycentric
    coordinates (N, 3). Ericson, *Real-Time Collision Detection* (2005), §5.1.5, vectorised:
    the Voronoi region of each query is found by masks instead of branches."""
    ab, ac, ap = b - a, c - a, p - a
    d1, d2 = _dot(ab, ap), _dot(ac, ap)
    bp = p - b
    d3, d4 = _dot(ab, bp), _dot(ac, bp)
    cp = p - c
    d5, d6 = _dot(ab, cp), _dot(ac, cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    denom = va + vb + vc
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = np.where(np.abs(denom) > 1e-30, 1.0 / denom, 0.0)
        v = vb * inv
        w = vc * inv
        bary = np.stack([1.0 - v - w, v, w], axis=1)
        # edge regions
        t_ab = np.clip(d1 / np.where(d1 - d3 != 0, d1 - d3, 1.0), 0, 1)
        t_ac = np.clip(d2 / np.where(d2 - d6 != 0, d2 - d6, 1.0), 0, 1)
        t_bc = np.clip((d4 - d3) / np.where((d4 - d3) + (d5 - d6) != 0,
                                            (d4 - d3) + (d5 - d6), 1.0), 0, 1)
    regions = [
        (d1 <= 0) & (d2 <= 0), (d3 >= 0) & (d4 <= d3), (d6 >= 0) & (d5 <= d6),
        (vc <= 0) & (d1 >= 0) & (d3 <= 0), (vb <= 0) & (d2 >= 0) & (d6 <= 0),
        (va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0),
    ]
    one, zero = np.ones_like(d1), np.zeros_like(d1)
    values = [
        np.stack([one, zero, zero], 1), np.stack([zero, one, zero], 1),
        np.stack([zero, zero, one], 1), np.stack([1 - t_ab, t_ab, zero], 1),
        np.stack([1 - t_ac, zero, t_ac], 1), np.stack([zero, 1 - t_bc, t_bc], 1),
    ]
    done = np.zeros(len(p), dtype=bool)
    for mask, val in zip(regions, values):
        m = mask & ~done
        bary[m] = val[m]
        done |= m
    point = bary[:, :1] * a + bary[:, 1:2] * b + bary[:, 2:] * c
    return point, bary


def _raster_columns(v2: np.ndarray, faces: np.ndarray, origin: np.ndarray, spacing: float,
                    shape: tuple[int, int]):
    """(face, i, j, barycentric) for every grid column (x0 + i·h, y0 + j·h) whose centre lies in a
    face's projection onto the xy plane."""
    tri = v2[faces]  # (F, 3, 2)
    lo = np.ceil((tri.min(1) - origin) / spacing).astype(np.int64)
    hi = np.floor((tri.max(1) - origin) / spacing).astype(np.int64)
    lo = np.maximum(lo, 0)
    hi = np.minimum(hi, np.array(shape) - 1)
    ni, nj = hi[:, 0] - lo[:, 0] + 1, hi[:, 1] - lo[:, 1] + 1
    ok = (ni > 0) & (nj > 0)
    counts = np.where(ok, ni * nj, 0)
    f = np.repeat(np.arange(len(faces)), counts)
    if not len(f):
        return f, f, f, np.zeros((0, 3))
    start = np.repeat(np.cumsum(counts) - counts, counts)
    k = np.arange(len(f)) - start
    i = lo[f, 0] + k // nj[f]
    j = lo[f, 1] + k % nj[f]
    q = origin + np.stack([i, j], 1) * spacing
    a, b, c = tri[f, 0], tri[f, 1], tri[f, 2]

    def edge(p0, p1, x):
        return (p1[:, 0] - p0[:, 0]) * (x[:, 1] - p0[:, 1]) - (p1[:, 1] - p0[:, 1]) * (
            x[:, 0] - p0[:, 0])

    w0, w1, w2 = edge(b, c, q), edge(c, a, q), edge(a, b, q)
    area = w0 + w1 + w2
    inside = (((w0 >= 0) & (w1 >= 0) & (w2 >= 0)) | ((w0 <= 0) & (w1 <= 0) & (w2 <= 0))) & (
        np.abs(area) > 1e-300)
    bary = np.stack([w0, w1, w2], 1)[inside] / area[inside, None]
    return f[inside], i[inside], j[inside], bary


def inside_grid(vertices: np.ndarray, faces: np.ndarray, origin: np.ndarray, spacing: float,
                shape: tuple[int, int, int]) -> np.ndarray:
    """Boolean grid (nx, ny, nz): which grid points ``origin + (i, j, k)·spacing`` lie inside the
    closed mesh, by the parity of the mesh's crossings along each +z column (scan conversion)."""
    f, i, j, bary = _raster_columns(vertices[:, :2], faces, origin[:2], spacing, shape[:2])
    z = np.einsum("nk,nk->n", bary, vertices[faces[f], 2])
    k = np.clip(np.ceil((z - origin[2]) / spacing).astype(np.int64), 0, shape[2])
    toggles = np.zeros((shape[0], shape[1], shape[2] + 1), dtype=np.int32)
    np.add.at(toggles, (i, j, k), 1)
    return (np.cumsum(toggles, axis=2)[:, :, : shape[2]] & 1).astype(bool)


def face_tree(meshes: list[tuple[np.ndarray, np.ndarray]]):
    """A k-d tree over the face centroids of several meshes, with their corner positions."""
    corners = np.concatenate([v[f] for v, f in meshes])  # (F, 3, 3)
    centre = corners.mean(1)
    radius = np.linalg.norm(corners - centre[:, None], axis=2).max()
    return cKDTree(centre), corners, float(radius)


def nearest_on_faces(points: np.ndarray, tree, corners: np.ndarray, k: int,
                     bound: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """The nearest points on the faces (``corners`` (F, 3, 3), ``tree`` over their centroids,
    :func:`face_tree`) to points (N, 3), among the ``k`` faces whose centroids are nearest and
    within ``bound``: their distances (``inf`` where no centroid is within ``bound``) and the
    points (the query point itself there)."""
    best = np.full(len(points), np.inf)
    out = np.array(points, float)
    if not len(points):
        return best, out
    dist, idx = tree.query(points, k=k, distance_upper_bound=bound, workers=2)
    dist, idx = dist.reshape(len(points), -1), idx.reshape(len(points), -1)
    for col in range(idx.shape[1]):
        ok = np.flatnonzero(np.isfinite(dist[:, col]))
        if not len(ok):
            continue
        c = corners[idx[ok, col]]
        cp, _ = closest_on_triangles(points[ok], c[:, 0], c[:, 1], c[:, 2])
        d = np.linalg.norm(points[ok] - cp, axis=1)
        better = d < best[ok]
        best[ok[better]], out[ok[better]] = d[better], cp[better]
    return best, out


def unsigned_distance(points: np.ndarray, meshes: list[tuple[np.ndarray, np.ndarray]],
                      limit: float, k: int = 6, tree=None) -> np.ndarray:
    """Distance from points (N, 3) to the nearest triangle of ``meshes`` ((vertices, faces) pairs),
    exact up to the choice of the ``k`` nearest face centroids as candidates; ``limit`` where no
    face is within ``limit``."""
    tree, corners, radius = tree or face_tree(meshes)
    best, _ = nearest_on_faces(points, tree, corners, k, limit + radius)
    return np.minimum(best, float(limit))


# ------------------------------------------------------------------------------------------------
# signed distance grids
# ------------------------------------------------------------------------------------------------


@dataclass
class GridSDF:
    """A sampled signed distance (negative inside): ``values[i, j, k]`` at ``origin + (i, j, k)·h``,
    clamped to ``±band`` far from the surface."""

    origin: np.ndarray
    spacing: float
    values: np.ndarray  # (nx, ny, nz) float32
    band: float

    @classmethod
    def from_meshes(cls, meshes: list[tuple[np.ndarray, np.ndarray]], spacing: float,
                    band: float, margin: float | None = None,
                    near_band: float = 0.012, box=None) -> GridSDF:
        """The signed distance to the union of closed meshes on a grid covering them plus
        ``margin`` (default ``band``), or covering ``box`` (lo, hi) when given. The origin is
        offset by an irrational fraction of the spacing so that no grid column passes exactly
        through a mesh vertex or edge."""
        margin = band if margin is None else margin
        if box is None:
            lo = np.min([v.min(0) for v, _ in meshes], axis=0) - margin
            hi = np.max([v.max(0) for v, _ in meshes], axis=0) + margin
        else:
            lo, hi = (np.asarray(b, float) for b in box)
        origin = lo + spacing * np.array([0.1234567, 0.2718281, 0.3141592])
        shape = tuple(int(n) for n in np.ceil((hi - origin) / spacing).astype(int) + 1)
        inside = np.zeros(shape, dtype=bool)
        for v, f in meshes:
            inside |= inside_grid(v, f, origin, spacing, shape)
        # exact distances near the surface, distance to the nearest surface voxel further out
        seed = np.zeros(shape, dtype=bool)
        pts = np.concatenate([np.concatenate([v, v[f].mean(1)]) for v, f in meshes])
        if box is not None:
            pts = pts[np.all((pts > lo - near_band) & (pts < hi + near_band), axis=1)]
        idx = np.clip(np.rint((pts - origin) / spacing).astype(np.int64), 0, np.array(shape) - 1)
        seed[idx[:, 0], idx[:, 1], idx[:, 2]] = True
        far = ndimage.distance_transform_edt(~seed) * spacing
        near = np.flatnonzero(far.ravel() < near_band)
        ii = np.stack(np.unravel_index(near, shape), 1)
        d = far.ravel().copy()
        d[near] = unsigned_distance(origin + ii * spacing, meshes, band, k=4)
        d = np.minimum(d, band).reshape(shape)
        values = np.where(inside, -d, d).astype(np.float32)
        return cls(origin, float(spacing), values, float(band))

    def sample(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Trilinear signed distance (N,) and its gradient (N, 3) at points (N, 3); outside the
        grid the distance grows with the distance to the grid's box."""
        shape = np.array(self.values.shape)
        g = (points - self.origin) / self.spacing
        gc = np.clip(g, 0.0, shape - 1.000001)
        excess = np.linalg.norm(g - gc, axis=1) * self.spacing
        i0 = gc.astype(np.int64)
        t = gc - i0
        flat = self.values.reshape(-1)
        sx, sy = shape[1] * shape[2], shape[2]
        base = i0[:, 0] * sx + i0[:, 1] * sy + i0[:, 2]
        c = [flat[base + dx * sx + dy * sy + dz] for dx in (0, 1) for dy in (0, 1) for dz in (0, 1)]
        tx, ty, tz = t[:, 0], t[:, 1], t[:, 2]
        ux, uy, uz = 1 - tx, 1 - ty, 1 - tz
        c00 = c[0] * uz + c[1] * tz
        c01 = c[2] * uz + c[3] * tz
        c10 = c[4] * uz + c[5] * tz
        c11 = c[6] * uz + c[7] * tz
        c0 = c00 * uy + c01 * ty
        c1 = c10 * uy + c11 * ty
        d = c0 * ux + c1 * tx
        gx = c1 - c0
        gy = (c01 - c00) * ux + (c11 - c10) * tx
        gz = ((c[1] - c[0]) * uy + (c[3] - c[2]) * ty) * ux + ((c[5] - c[4]) * uy
                                                               + (c[7] - c[6]) * ty) * tx
        grad = np.stack([gx, gy, gz], 1) / self.spacing
        n = np.linalg.norm(grad, axis=1, keepdims=True)
        grad = np.divide(grad, n, out=np.zeros_like(grad), where=n > 1e-12)
        return d + excess, grad


# ------------------------------------------------------------------------------------------------
# the tissue: bone grids per node, muscle sections
# ------------------------------------------------------------------------------------------------

KIND_BONE, KIND_TUBE, KIND_SHEET, KIND_FAN = 0, 1, 2, 3

#: entity ids of muscles start here (bones' entity is their node index)
ENTITY_MUSCLE = 1000


def _muscle_sections(model) -> tuple[list[list[np.ndarray]], list[np.ndarray] | None]:
    """Tube chains (lists of ring index arrays; a pole is a ring of one vertex) and, for a fan,
    its sheet rings (pole, rings..., pole), from a compiled muscle's fixed layout."""
    lay = model.layout
    if model.shape == "fan":
        rings = [np.array([0])] + [lay.ring(j) for j in range(lay.rings)] + [
            np.array([lay.n_vertices - 1])]
        return [], rings
    if hasattr(lay, "common_ring"):
        chains = []
        for h in range(lay.n):
            chains.append([np.array([lay.head_pole(h)])]
                          + [lay.head_ring(h, j) for j in range(lay.head_rings)]
                          + [lay.d_loop(h)])
        chains.append([lay.common_ring(j) for j in range(lay.common_rings)]
                      + [np.array([lay.end_pole])])
        return chains, None
    return [[np.array([0])] + [lay.ring(j) for j in range(lay.rings)]
            + [np.array([lay.n_vertices - 1])]], None


class TissueModel:
    """The body's tissue as distance primitives, built once per body.

    Parameters
    ----------
    body
        A :class:`muscletrace.frame.Body`.
    bone_spacing
        Spacing (m) of the per-node bone distance grids.
    """

    BAND = 0.05  # bone grids reach 5 cm from the bone surface ...
    NEAR = 0.02  # ... and are exact (to the trilinear interpolation) within 2 cm of it

    def __init__(self, body, bone_spacing: float = 0.0025, grids: dict | None = None):
        self.nodes = [n.name for n in body.skeleton.nodes]
        # one grid per node that bone rides on: the hand's phalanges on their finger nodes, so
        # the skin follows the grip
        pieces: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {}
        for b in body.bones.values():
            for node, mesh in b.node_meshes():
                pieces.setdefault(body.skeleton.node_index[node], []).append(
                    (mesh.vertices, mesh.faces))
        self.bone_nodes = sorted(pieces)
        self.grids: dict[int, GridSDF] = grids or {}
        for n in self.bone_nodes:
            if n not in self.grids:
                self.grids[n] = GridSDF.from_meshes(pieces[n], bone_spacing, self.BAND,
                                                    margin=0.03, near_band=self.NEAR)
        # muscles: rings (index arrays into the concatenated muscle vertices)
        self.muscle_names = list(body.muscles)
        offset = 0
        rings: list[np.ndarray] = []
        ring_muscle: list[int] = []
        segments: list[tuple[int, int]] = []
        seg_muscle: list[int] = []
        sheet_rings: list[tuple[int, list[np.ndarray]]] = []
        self.vertex_start = []
        for mi, name in enumerate(self.muscle_names):
            model = body.muscles[name]
            self.vertex_start.append(offset)
            chains, sheet = _muscle_sections(model)
            for chain in chains:
                first = len(rings)
                for r in chain:
                    rings.append(np.asarray(r) + offset)
                    ring_muscle.append(mi)
                for k in range(len(chain) - 1):
                    segments.append((first + k, first + k + 1))
                    seg_muscle.append(mi)
            if sheet is not None:
                sheet_rings.append((mi, [np.asarray(r) + offset for r in sheet]))
            offset += model.layout.n_vertices
        self.n_muscle_vertices = offset
        self.rings = rings
        self.segments = np.array(segments, dtype=np.int64).reshape(-1, 2)
        self.segment_muscle = np.array(seg_muscle, dtype=np.int64)
        # group rings by size for the per-frame ellipse fit
        self._ring_groups = {}
        for idx, r in enumerate(rings):
            self._ring_groups.setdefault(len(r), []).append(idx)
        self._ring_groups = {m: (np.array(ids), np.stack([rings[i] for i in ids]))
                             for m, ids in self._ring_groups.items()}
        # fan sheets: mid-sheet points (pairs of opposite ring vertices) and their triangles
        pa, pb, tris = [], [], []
        count = 0
        for mi, sheet in sheet_rings:
            pole0, body_rings, pole1 = sheet[0], sheet[1:-1], sheet[-1]
            m = len(body_rings[0])
            half = m // 2
            k = np.arange(half + 1)
            start = count
            pa.append(pole0)
            pb.append(pole0)
            count += 1
            grid = []
            for r in body_rings:
                pa.append(r[k])
                pb.append(r[(m - k) % m])
                grid.append(count + k)
                count += half + 1
            pa.append(pole1)
            pb.append(pole1)
            end = count
            count += 1
            grid = np.array(grid)  # (J, half + 1)
            for j in range(len(grid) - 1):
                a, b = grid[j, :-1], grid[j, 1:]
                c, d = grid[j + 1, 1:], grid[j + 1, :-1]
                tris += [np.stack([a, b, c], 1), np.stack([a, c, d], 1)]
            tris.append(np.stack([np.full(half, start), grid[0, 1:], grid[0, :-1]], 1))
            tris.append(np.stack([np.full(half, end), grid[-1, :-1], grid[-1, 1:]], 1))
        self.sheet_muscle = np.concatenate(
            [np.full(len(a_) , mi) for (mi, sheet), a_ in zip(
                sheet_rings, np.split(np.arange(count), np.cumsum(
                    [2 + (len(sh) - 2) * (len(sh[1]) // 2 + 1) for _, sh in sheet_rings])[:-1]))]
        ) if sheet_rings else np.zeros(0, np.int64)
        self.sheet_a = np.concatenate(pa) if pa else np.zeros(0, np.int64)
        self.sheet_b = np.concatenate(pb) if pb else np.zeros(0, np.int64)
        self.sheet_tris = np.concatenate(tris) if tris else np.zeros((0, 3), np.int64)
        # fans as whole meshes (the per-frame distance to a fan, :mod:`.fans`)
        self.fan_muscle = np.array([mi for mi, _ in sheet_rings], dtype=np.int64)
        self.fans = FanMeshes([body.muscles[self.muscle_names[mi]].faces
                               + self.vertex_start[mi] for mi in self.fan_muscle])
        fan_of = np.full(len(self.muscle_names), -1, np.int64)
        fan_of[self.fan_muscle] = np.arange(len(self.fan_muscle))
        #: the fan (index into :attr:`fan_muscle`) of each sheet point
        self.sheet_fan = fan_of[self.sheet_muscle] if len(self.sheet_muscle) else \
            np.zeros(0, np.int64)

    def entity(self, kind: np.ndarray, prim: np.ndarray) -> np.ndarray:
        """The tissue each primitive belongs to: its node for bones, ``ENTITY_MUSCLE`` plus the
        muscle's index for muscle primitives."""
        out = np.asarray(prim).copy()
        tube, sheet, fan = kind == KIND_TUBE, kind == KIND_SHEET, kind == KIND_FAN
        out[tube] = ENTITY_MUSCLE + self.segment_muscle[prim[tube]]
        out[sheet] = ENTITY_MUSCLE + self.sheet_muscle[prim[sheet]]
        out[fan] = ENTITY_MUSCLE + self.fan_muscle[prim[fan]]
        return out

    def exact_fans(self, binding: Binding) -> Binding:
        """``binding`` with each vertex's sheet points replaced by their fans as whole meshes
        (:data:`KIND_FAN`, measured exactly per frame; :mod:`.fans`)."""
        sheet = binding.kind == KIND_SHEET
        kind = np.where(sheet, KIND_FAN, binding.kind)
        prim = np.where(sheet, self.sheet_fan[np.where(sheet, binding.prim, 0)], binding.prim)
        return Binding(binding.n_vertices, binding.vertex, kind, prim, binding.own)

    def whole_muscles(self, binding: Binding) -> Binding:
        """``binding`` with each vertex bound to every tube segment of each muscle it has a tube
        pair with (own where any of those pairs was own). Which segment of a muscle is nearest
        a vertex changes with the pose more than the binding poses show: the rings slide along
        the bone as the belly shortens, and of a multi-headed muscle another head, or the common
        belly, comes nearest. Bound to the segments near it in the binding poses only, a vertex
        was measured against a farther one: at the default resolution the gastrocnemius at
        knee_kick frame 11 was up to 18.8 mm nearer the skin than its bound segments said (3.5
        mm against all of its segments), and the triceps at nunchaku frame 80 up to 34 mm (2.7
        mm)."""
        tube = binding.kind == KIND_TUBE
        if not tube.any():
            return binding
        n_muscles = len(self.muscle_names)
        key = binding.vertex[tube] * n_muscles + self.segment_muscle[binding.prim[tube]]
        pairs, inverse = np.unique(key, return_inverse=True)
        own = np.zeros(len(pairs), bool)
        np.logical_or.at(own, inverse, binding.own[tube])
        vertex, muscle = pairs // n_muscles, pairs % n_muscles
        by_muscle = np.argsort(self.segment_muscle, kind="stable")
        start = np.searchsorted(self.segment_muscle[by_muscle], np.arange(n_muscles + 1))
        count = np.diff(start)[muscle]
        first = np.repeat(start[muscle] - np.cumsum(count) + count, count)
        segments = by_muscle[first + np.arange(count.sum())]
        rest = ~tube
        return Binding(binding.n_vertices,
                       np.concatenate([binding.vertex[rest], np.repeat(vertex, count)]),
                       np.concatenate([binding.kind[rest],
                                       np.full(count.sum(), KIND_TUBE, binding.kind.dtype)]),
                       np.concatenate([binding.prim[rest], segments]),
                       np.concatenate([binding.own[rest], np.repeat(own, count)]))

    # -- per frame --------------------------------------------------------------------------
    def pose(self, muscle_vertices: np.ndarray, rotations: np.ndarray,
             translations: np.ndarray) -> TissuePose:
        """Primitive parameters for one frame: ``muscle_vertices`` are all muscle meshes'
        vertices concatenated in :attr:`muscle_names` order; node transforms (N, 3, 3), (N, 3)."""
        n = len(self.rings)
        centre = np.empty((n, 3))
        e1 = np.zeros((n, 3))
        e2 = np.zeros((n, 3))
        a = np.zeros(n)
        b = np.zeros(n)
        for m, (ids, idx) in self._ring_groups.items():
            x = muscle_vertices[idx]  # (R, m, 3)
            c = x.mean(1)
            centre[ids] = c
            if m < 3:
                continue
            d = x - c[:, None]
            cov = np.einsum("rmi,rmj->rij", d, d) / m
            w, v = np.linalg.eigh(cov)
            e1[ids] = v[:, :, 2]
            e2[ids] = v[:, :, 1]
            a[ids] = np.sqrt(2.0 * np.maximum(w[:, 2], 0.0))
            b[ids] = np.sqrt(2.0 * np.maximum(w[:, 1], 0.0))
        pa, pb = muscle_vertices[self.sheet_a], muscle_vertices[self.sheet_b]
        sp = 0.5 * (pa + pb)
        normal = vertex_normals(sp, self.sheet_tris) if len(sp) else sp
        t = self.sheet_tris
        edge = np.linalg.norm(sp[t] - sp[np.roll(t, 1, axis=1)], axis=2)  # (T, 3)
        total = np.bincount(t.ravel(), weights=edge.ravel(), minlength=len(sp))
        count = np.bincount(t.ravel(), minlength=len(sp))
        radius = 1.2 * total / np.maximum(count, 1)
        half = 0.5 * np.abs(np.einsum("ij,ij->i", pa - pb, normal))  # thickness along normal
        return TissuePose(centre, e1, e2, a, b, sp, half, normal, radius, rotations,
                          translations, self.fans.pose(muscle_vertices))

    # -- pair distances -------------------------------------------------------------------------
    def bone_pairs(self, pose: TissuePose, points: np.ndarray, nodes: np.ndarray):
        """Signed distance and gradient from points (P, 3) to the bones of ``nodes`` (P,)."""
        d = np.empty(len(points))
        g = np.empty((len(points), 3))
        order = np.argsort(nodes, kind="stable")
        bounds = np.searchsorted(nodes[order], np.arange(len(self.nodes) + 1))
        for n in range(len(self.nodes)):
            sel = order[bounds[n]: bounds[n + 1]]
            if not len(sel):
                continue
            r, t = pose.rotations[n], pose.translations[n]
            local = (points[sel] - t) @ r
            dd, gl = self.grids[n].sample(local)
            d[sel] = dd
            g[sel] = gl @ r.T
        return d, g

    @staticmethod
    def _ring_radius(w: np.ndarray, e1: np.ndarray, e2: np.ndarray, a: np.ndarray,
                     b: np.ndarray) -> np.ndarray:
        """Radius of the ellipse (axes e1, e2, semi-axes a, b) in the direction of w."""
        u, v = _dot(w, e1), _dot(w, e2)
        num = a * b * np.sqrt(u * u + v * v)
        den = np.sqrt((b * u) ** 2 + (a * v) ** 2)
        return np.where(den > 1e-15, num / np.maximum(den, 1e-15), 0.5 * (a + b))

    def tube_pairs(self, pose: TissuePose, points: np.ndarray, segments: np.ndarray):
        """Signed distance and gradient from points (P, 3) to tube segments (P,)."""
        r0, r1 = self.segments[segments, 0], self.segments[segments, 1]
        c0, c1 = pose.centre[r0], pose.centre[r1]
        u = c1 - c0
        uu = np.maximum(_dot(u, u), 1e-18)
        t = np.clip(_dot(points - c0, u) / uu, 0.0, 1.0)
        c = c0 + t[:, None] * u
        w = points - c
        rho = np.sqrt(_dot(w, w))
        rad = ((1.0 - t) * self._ring_radius(w, pose.e1[r0], pose.e2[r0], pose.a[r0], pose.b[r0])
               + t * self._ring_radius(w, pose.e1[r1], pose.e2[r1], pose.a[r1], pose.b[r1]))
        g = w / np.maximum(rho, 1e-12)[:, None]
        return rho - rad, g

    def tube_bounds(self, pose: TissuePose, points: np.ndarray,
                    segments: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bounds (lower, upper) on :meth:`tube_pairs`' distances, from the distance r to the
        segment's midpoint alone: the axis is within half the segment's length of it and the
        section's radius between the least and the greatest semi-axis of its two rings, so
        ``r − half − greatest <= d <= r − least``."""
        r0, r1 = self.segments[:, 0], self.segments[:, 1]
        mid = 0.5 * (pose.centre[r0] + pose.centre[r1])
        half = 0.5 * np.linalg.norm(pose.centre[r1] - pose.centre[r0], axis=1)
        ab = np.stack([pose.a[r0], pose.b[r0], pose.a[r1], pose.b[r1]], 1)
        w = points - mid[segments]
        r = np.sqrt(_dot(w, w))
        return r - (half + ab.max(1))[segments], r - ab.min(1)[segments]

    def sheet_pairs(self, pose: TissuePose, points: np.ndarray, sheet: np.ndarray):
        """Signed distance and gradient from points (P, 3) to fan sheet lenses (P,): a disc of
        radius r in the sheet's tangent plane whose half thickness falls from T at its centre as
        ``T·(1 − (τ/r)⁴)`` with the tangential offset τ."""
        w = points - pose.sheet_point[sheet]
        n = pose.sheet_normal[sheet]
        wn = _dot(w, n)
        tang = w - wn[:, None] * n
        tlen = np.sqrt(_dot(tang, tang))
        r = pose.sheet_radius[sheet]
        s = np.minimum(tlen / r, 1.0)
        half = pose.sheet_half[sheet] * (1.0 - s**4)
        out = np.maximum(tlen - r, 0.0)
        rho = np.sqrt(wn * wn + out * out)
        g = (wn[:, None] * n + (out / np.maximum(tlen, 1e-12))[:, None] * tang)
        return rho - half, g / np.maximum(rho, 1e-12)[:, None]

    @staticmethod
    def fan_pairs(pose: TissuePose, points: np.ndarray, fans: np.ndarray):
        """Signed distance and gradient from points (P, 3) to whole fan meshes (P,), exact."""
        return pose.fans.pairs(points, fans)

    def pairs(self, pose: TissuePose, points: np.ndarray, kind: np.ndarray,
              prim: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distances and gradients for mixed pairs (point, kind, primitive)."""
        d = np.empty(len(points))
        g = np.empty((len(points), 3))
        for k, fn in ((KIND_BONE, self.bone_pairs), (KIND_TUBE, self.tube_pairs),
                      (KIND_SHEET, self.sheet_pairs), (KIND_FAN, self.fan_pairs)):
            sel = np.flatnonzero(kind == k)
            if len(sel):
                d[sel], g[sel] = fn(pose, points[sel], prim[sel])
        return d, g

    def primitive_spheres(self, pose: TissuePose) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                           np.ndarray]:
        """Bounding spheres (kind, primitive, centre, radius) of all muscle primitives."""
        c0, c1 = pose.centre[self.segments[:, 0]], pose.centre[self.segments[:, 1]]
        rad = np.maximum(pose.a[self.segments[:, 0]], pose.a[self.segments[:, 1]])
        tc = 0.5 * (c0 + c1)
        tr = 0.5 * np.linalg.norm(c1 - c0, axis=1) + rad
        sc = pose.sheet_point
        sr = pose.sheet_radius + pose.sheet_half
        kind = np.concatenate([np.full(len(tc), KIND_TUBE), np.full(len(sc), KIND_SHEET)])
        prim = np.concatenate([np.arange(len(tc)), np.arange(len(sc))])
        return kind, prim, np.concatenate([tc, sc]), np.concatenate([tr, sr])


@dataclass
class TissuePose:
    """Per-frame parameters of the muscle primitives and the node transforms."""

    centre: np.ndarray  # (R, 3) ring centres
    e1: np.ndarray  # (R, 3) ring major axes
    e2: np.ndarray  # (R, 3) ring minor axes
    a: np.ndarray  # (R,) semi-axes
    b: np.ndarray
    sheet_point: np.ndarray  # (S, 3) fan mid-sheet points
    sheet_half: np.ndarray  # (S,) fan half thickness
    sheet_normal: np.ndarray  # (S, 3) unit normals of the mid-sheet
    sheet_radius: np.ndarray  # (S,) radius of the patch each sheet point stands for
    rotations: np.ndarray  # (N, 3, 3)
    translations: np.ndarray  # (N, 3)
    fans: FanPose  # the fan meshes (exact distances)


# ------------------------------------------------------------------------------------------------
# bindings: the pairs evaluated per frame
# ------------------------------------------------------------------------------------------------


class Binding:
    """Pairs (skin vertex, primitive) evaluated per frame, grouped by primitive kind and by
    whether the primitive is *own* tissue of the vertex (tissue it lies over in the bind pose) or
    *foreign* (tissue that only comes near in other poses, e.g. the forearm for the skin over the
    biceps), and sorted by vertex within each group."""

    def __init__(self, n_vertices: int, vertex: np.ndarray, kind: np.ndarray, prim: np.ndarray,
                 own: np.ndarray | None = None):
        own = np.ones(len(vertex), bool) if own is None else np.asarray(own, bool)
        key = np.unique(np.stack([kind, 1 - own.astype(np.int64), vertex, prim], 1).astype(
            np.int64), axis=0)
        self.n_vertices = n_vertices
        kind = key[:, 0].astype(np.int8)
        own = key[:, 1] == 0
        vertex, prim = key[:, 2], key[:, 3]
        groups = []
        for k in np.unique(kind):
            for is_own in (True, False):
                sel = (kind == k) & (own == is_own)
                if sel.any():
                    groups.append((int(k), is_own, vertex[sel], prim[sel]))
        self._set_groups(groups)

    def _set_groups(self, groups: list) -> None:
        """The groups (kind, own, vertex, prim), each sorted by vertex, with the offsets of each
        vertex's run."""
        self.groups = []
        for k, is_own, v, p in groups:
            start = np.flatnonzero(np.concatenate([[True], v[1:] != v[:-1]]))
            gid = np.repeat(np.arange(len(start)), np.diff(np.concatenate([start, [len(v)]])))
            self.groups.append((k, is_own, v, p, start, gid, v[start]))
        self.kind = np.concatenate([np.full(len(g[2]), g[0], np.int8) for g in groups])
        self.own = np.concatenate([np.full(len(g[2]), g[1]) for g in groups])
        self.vertex = np.concatenate([g[2] for g in groups])
        self.prim = np.concatenate([g[3] for g in groups])

    @classmethod
    def _from_groups(cls, n_vertices: int, groups: list) -> Binding:
        """A binding of ready groups (kind, own, vertex, prim), each sorted by vertex."""
        out = cls.__new__(cls)
        out.n_vertices = n_vertices
        out._set_groups(groups)
        return out

    @classmethod
    def from_pairs(cls, n_vertices: int, vertex, kind, prim, own=None) -> Binding:
        return cls(n_vertices, np.asarray(vertex), np.asarray(kind), np.asarray(prim), own)

    def split(self, model: TissueModel, pose: TissuePose, points: np.ndarray,
              mask: np.ndarray | None = None, keep: float | None = None):
        """Distance and unit gradient to the nearest own and the nearest foreign primitive of
        each point: ``(d_own, g_own, d_foreign, g_foreign)``; distance ``inf`` where a point has
        no primitive of that sort. With a boolean ``mask`` (V,) only those points are queried
        (the others get ``inf``). With ``keep`` (m) it also returns the binding of the pairs
        (of the points queried) whose distance is within ``keep`` of the nearest of their sort
        (own or foreign) at these points."""
        out = {True: (np.full(self.n_vertices, np.inf), np.zeros((self.n_vertices, 3))),
               False: (np.full(self.n_vertices, np.inf), np.zeros((self.n_vertices, 3)))}
        fns = {KIND_BONE: model.bone_pairs, KIND_TUBE: model.tube_pairs,
               KIND_SHEET: model.sheet_pairs, KIND_FAN: model.fan_pairs}
        queried = []
        for kind, is_own, v, p, start, gid, gv in self.groups:
            dmin, grad = out[is_own]
            if mask is not None:
                sel = np.flatnonzero(mask[gv])
                if not len(sel):
                    continue
                counts = np.diff(np.append(start, len(v)))[sel]
                idx = np.repeat(start[sel] - np.cumsum(counts) + counts, counts) + np.arange(
                    counts.sum())
                v, p, gv = v[idx], p[idx], gv[sel]
                start = np.cumsum(counts) - counts
                gid = np.repeat(np.arange(len(sel)), counts)
            if kind == KIND_TUBE:
                v, p, start, gid = self._prune_tubes(model, pose, points, v, p, start, gid,
                                                     keep or 0.0)
            d, g = fns[kind](pose, points[v], p)
            if keep is not None:
                queried.append((kind, is_own, v, p, d))
            dk, first = first_min(d, start, gid)
            better = dk < dmin[gv]
            dmin[gv[better]] = dk[better]
            grad[gv[better]] = g[first[better]]
        q = out[True][0], out[True][1], out[False][0], out[False][1]
        if keep is None:
            return q
        groups = []
        for kind, is_own, v, p, d in queried:
            near = d <= out[is_own][0][v] + keep
            if near.any():
                groups.append((kind, is_own, v[near], p[near]))
        return q, Binding._from_groups(self.n_vertices, groups)

    @staticmethod
    def _prune_tubes(model: TissueModel, pose: TissuePose, points: np.ndarray, v: np.ndarray,
                     p: np.ndarray, start: np.ndarray, gid: np.ndarray, keep: float):
        """The tube pairs (v, p; runs by vertex at ``start``, ``gid``) that can be their
        vertex's nearest or come within ``keep`` of it: a pair whose lower bound
        (:meth:`TissueModel.tube_bounds`) is beyond the least upper bound of its run by more
        than ``keep`` is neither, so the distances, the nearest and the pairs kept are those of
        all pairs. (A vertex bound to a muscle is bound to all its segments, most of them far
        along the muscle from the vertex.) Every run keeps the pair of its least upper bound."""
        lo, hi = model.tube_bounds(pose, points[v], p)
        live = lo <= np.minimum.reduceat(hi, start)[gid] + keep
        if live.all():
            return v, p, start, gid
        gid = gid[live]
        start = np.flatnonzero(np.concatenate([[True], gid[1:] != gid[:-1]]))
        return v[live], p[live], start, gid

    def replaced(self, other: Binding, vertices: np.ndarray) -> Binding:
        """This binding with the pairs of the ``vertices`` (boolean, V) replaced by those of
        ``other`` (which should hold pairs of those vertices only)."""
        merged = {}
        for src, keep in ((self, ~vertices), (other, vertices)):
            for kind, is_own, v, p, *_ in src.groups:
                sel = keep[v]
                merged.setdefault((kind, not is_own), []).append((v[sel], p[sel]))
        groups = []
        for (kind, foreign), parts in sorted(merged.items()):
            v = np.concatenate([a for a, _ in parts])
            p = np.concatenate([b for _, b in parts])
            if len(v):
                order = np.argsort(v, kind="stable")
                groups.append((kind, not foreign, v[order], p[order]))
        return Binding._from_groups(self.n_vertices, groups)

    def nearest(self, model: TissueModel, pose: TissuePose,
                points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Signed distance (V,) from each point to its nearest bound primitive, and the unit
        direction (V, 3) away from it."""
        do, go, df, gf = self.split(model, pose, points)
        foreign = df < do
        return np.where(foreign, df, do), np.where(foreign[:, None], gf, go)


class FrameQuery:
    """The distance queries of one frame (:meth:`Binding.split` at changing points), cheaper
    after a :meth:`refresh`: then a point that stays within :attr:`reach` of where it was at the
    refresh is queried against only those of its pairs that were within :attr:`margin` of its
    nearest one there, since no other pair can have become its nearest. (A primitive's distance
    changes at most about as fast as the point moves, up to a factor :data:`LIPSCHITZ` kept
    for the tubes, whose radius changes along and around a segment; ``reach`` is ``margin``
    divided by twice that.) A point further from where it was is queried against all its pairs.

    Parameters
    ----------
    binding, model, pose
        The skin's binding, the tissue and the frame's tissue pose.
    """

    #: the pairs kept at a refresh: within this distance (m) of the nearest of their sort
    MARGIN = 0.01
    #: how much faster than the point a bound distance may change
    LIPSCHITZ = 2.5

    def __init__(self, binding: Binding, model: TissueModel, pose: TissuePose):
        self.binding, self.model, self.pose = binding, model, pose
        self.active: Binding | None = None
        self.anchor: np.ndarray | None = None
        self.reach = self.MARGIN / (2.0 * self.LIPSCHITZ)

    def refresh(self, points: np.ndarray, partial: bool = False):
        """The full query at ``points``, which become the anchor of the cheaper ones. With
        ``partial`` (after an earlier refresh) only the points further than :attr:`reach` from
        the anchor are queried in full and re-anchored; the others keep their anchor and its
        pairs, and give the same distances."""
        if not partial or self.active is None:
            q, self.active = self.binding.split(self.model, self.pose, points, keep=self.MARGIN)
            self.anchor = points.copy()
            return q
        far = self._far(points)
        if not far.any():
            return self.active.split(self.model, self.pose, points)
        full, fresh = self.binding.split(self.model, self.pose, points, mask=far,
                                         keep=self.MARGIN)
        near = self.active.split(self.model, self.pose, points, mask=~far)
        self.active = self.active.replaced(fresh, far)
        self.anchor = np.where(far[:, None], points, self.anchor)
        return merge_queries(near, full, far)

    def __call__(self, points: np.ndarray, mask: np.ndarray | None = None):
        """``(d_own, g_own, d_foreign, g_foreign)`` at ``points`` (only where ``mask``)."""
        if self.active is None:
            return self.binding.split(self.model, self.pose, points, mask=mask)
        far = self._far(points)
        near = ~far if mask is None else mask & ~far
        far = far if mask is None else mask & far
        q = self.active.split(self.model, self.pose, points, mask=near)
        if not far.any():
            return q
        return merge_queries(q, self.binding.split(self.model, self.pose, points, mask=far), far)

    def _far(self, points: np.ndarray) -> np.ndarray:
        """Which points lie further than :attr:`reach` from their anchor (boolean, V)."""
        moved = points - self.anchor
        return np.einsum("ij,ij->i", moved, moved) > self.reach**2


def merge_queries(base, other, where: np.ndarray):
    """The query tuple ``base`` (arrays (V,) and (V, 3)) with the values of ``other`` where
    ``where`` (boolean, V)."""
    return tuple(np.where(where[:, None], b, a) if a.ndim == 2 else np.where(where, b, a)
                 for a, b in zip(base, other))


def candidate_pairs(model: TissueModel, pose: TissuePose, points: np.ndarray,
                    reach: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """All (point, kind, primitive) pairs whose primitive's bounding sphere comes within
    ``reach`` of the point, plus every bone node whose grid box holds the point."""
    tree = cKDTree(points)
    kind, prim, centre, radius = model.primitive_spheres(pose)
    lists = tree.query_ball_point(centre, radius + reach, workers=2)
    counts = np.array([len(x) for x in lists])
    pv = np.concatenate([np.asarray(x, dtype=np.int64) for x in lists if len(x)] or
                        [np.zeros(0, np.int64)])
    pk = np.repeat(kind, counts)
    pp = np.repeat(prim, counts)
    bv, bn = [], []
    for n in model.bone_nodes:
        grid = model.grids[n]
        local = (points - pose.translations[n]) @ pose.rotations[n]
        hi = grid.origin + grid.spacing * (np.array(grid.values.shape) - 1)
        inside = np.all((local > grid.origin - reach) & (local < hi + reach), axis=1)
        sel = np.flatnonzero(inside)
        bv.append(sel)
        bn.append(np.full(len(sel), n))
    pv = np.concatenate([pv] + bv)
    pk = np.concatenate([pk, np.full(sum(len(x) for x in bv), KIND_BONE)])
    pp = np.concatenate([pp] + bn)
    return pv, pk, pp


# ------------------------------------------------------------------------------------------------
# exact checks against the real meshes
# ------------------------------------------------------------------------------------------------


class RayParity:
    """Which points lie inside one closed mesh: the parity of the mesh's crossings of the ray from
    each point towards +z. The faces are binned once by the cells of a grid in the xy plane that
    their xy extent overlaps, so a query tests each point against the faces of its cell only."""

    def __init__(self, vertices: np.ndarray, faces: np.ndarray):
        self.lo, self.hi = vertices.min(0), vertices.max(0)
        self.tri = tri = vertices[faces]
        self.zmax = tri[:, :, 2].max(1) if len(faces) else np.zeros(0)
        self.n_faces = len(faces)
        if not len(faces):
            return
        ext = (tri[:, :, :2].max(1) - tri[:, :, :2].min(1)).max(1)
        self.cell = cell = max(float(np.median(ext)) * 1.5, 1e-4)
        key_lo = np.floor((tri[:, :, :2].min(1) - self.lo[:2]) / cell).astype(np.int64)
        key_hi = np.floor((tri[:, :, :2].max(1) - self.lo[:2]) / cell).astype(np.int64)
        self.ncell = np.floor((self.hi[:2] - self.lo[:2]) / cell).astype(np.int64) + 1
        ni = key_hi[:, 0] - key_lo[:, 0] + 1
        nj = key_hi[:, 1] - key_lo[:, 1] + 1
        counts = ni * nj
        f = np.repeat(np.arange(len(faces)), counts)
        k = np.arange(len(f)) - np.repeat(np.cumsum(counts) - counts, counts)
        ckey = (key_lo[f, 0] + k // nj[f]) * self.ncell[1] + key_lo[f, 1] + k % nj[f]
        order = np.argsort(ckey, kind="stable")
        #: faces by cell (CSR): the faces of cell c are cell_faces[start[c]:start[c + 1]]
        self.cell_faces = f[order]
        self.start = np.searchsorted(ckey[order], np.arange(int(self.ncell.prod()) + 1))

    def inside(self, points: np.ndarray) -> np.ndarray:
        """Boolean (N,): which of the points (N, 3) lie inside."""
        out = np.zeros(len(points), dtype=bool)
        if not self.n_faces:
            return out
        cand = np.flatnonzero(np.all((points >= self.lo) & (points <= self.hi), axis=1))
        if not len(cand):
            return out
        x = points[cand]
        qk = np.floor((x[:, :2] - self.lo[:2]) / self.cell).astype(np.int64)
        qkey = qk[:, 0] * self.ncell[1] + qk[:, 1]
        s0, s1 = self.start[qkey], self.start[qkey + 1]
        n = s1 - s0
        pi = np.repeat(np.arange(len(x)), n)
        ff = self.cell_faces[np.repeat(s0, n) + np.arange(n.sum()) - np.repeat(np.cumsum(n) - n,
                                                                              n)]
        # a face wholly below a point cannot cross the ray from it up
        up = self.zmax[ff] > x[pi, 2]
        ff, pi = ff[up], pi[up]
        tri = self.tri[ff]
        a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
        x = x[pi]

        def edge(p0, p1):
            return (p1[:, 0] - p0[:, 0]) * (x[:, 1] - p0[:, 1]) - (p1[:, 1] - p0[:, 1]) * (
                x[:, 0] - p0[:, 0])

        w0, w1, w2 = edge(b, c), edge(c, a), edge(a, b)
        area = w0 + w1 + w2
        hit = (((w0 > 0) & (w1 > 0) & (w2 > 0)) | ((w0 < 0) & (w1 < 0) & (w2 < 0)))
        with np.errstate(divide="ignore", invalid="ignore"):
            z = (w0 * a[:, 2] + w1 * b[:, 2] + w2 * c[:, 2]) / area
        hit &= z > x[:, 2]
        crossings = np.bincount(pi[hit], minlength=len(cand))
        out[cand] = (crossings & 1).astype(bool)
        return out


def inside_points(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Which points (N, 3) lie inside the closed mesh (:class:`RayParity`)."""
    return RayParity(vertices, faces).inside(points)


def inside_depth(points: np.ndarray, meshes: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """How deep (m, >= 0) each point lies inside the deepest of the closed ``meshes``; 0 outside
    all of them. Exact: ray parity for inside, point-triangle distance for the depth."""
    depth = np.zeros(len(points))
    for v, f in meshes:
        ins = np.flatnonzero(inside_points(points, v, f))
        if len(ins):
            d = unsigned_distance(points[ins], [(v, f)], limit=1.0, k=8)
            depth[ins] = np.maximum(depth[ins], d)
    return depth


__all__ = ["Binding", "FrameQuery", "GridSDF", "RayParity", "TissueModel", "TissuePose",
           "candidate_pairs", "closest_on_triangles", "first_min", "inside_depth", "inside_grid",
           "inside_points", "merge_queries", "nearest_on_faces", "unsigned_distance"]
