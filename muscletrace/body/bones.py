"""Procedural bone meshes of the default body, and the named landmarks muscles attach to.

The data lives in ``body/data/bones.yaml``: every right-side or central bone is a list of *parts*
(primitive shapes) in its node's bone-local frame (metres, origin at the node's pivot, axes parallel
to the world at zero pose), plus named landmarks in the same frame. This module turns each part into
a closed triangle mesh in numpy and unites (or subtracts) the parts of one bone with manifold3d, so
each bone is one closed, 2-manifold, outward-oriented mesh (possibly of several components: the
hand's separate bones, the ribs). Left-side bones are the mirror images of the right-side ones.

Part kinds (see the comments at the top of ``bones.yaml`` for every key):

``tube``
    A generalised cylinder (Binford's "generalized cylinder", 1971): a smooth (centripetal
    Catmull-Rom) path through control points with per-point elliptical or super-elliptical
    sections, oriented by a width direction, optionally bent into a trough (curved plates: the
    ilium, the scapula), with rounded caps, or closed into a ring (vertebral arches, the obturator
    ring).
``ellipsoid``
    A superquadric (Barr, "Superquadrics and angle-preserving transformations", IEEE CG&A 1981):
    an ellipsoid with exponent 2, a rounded box with larger exponents.
``vertebra``
    A vertebra from a few measures (body, vertebral foramen, spinous and transverse processes).
``digit``
    A ray of a hand or foot (metacarpal/metatarsal and phalanges) from segment lengths and joint
    flexion angles. Its bones may ride on their own skeleton nodes (``nodes``): the fingers, which
    the ``grip`` DOF of the wrist curls.

Meshes are built once and cached. Most bones are rigid on their node; an *articulated* bone (the
hand) is the union of rigid segments, each on its own node (carpals and metacarpals on the wrist,
every phalanx on its finger node), placed per frame by :meth:`BoneShape.posed`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from importlib import resources
from typing import Any

import numpy as np
import yaml

from ..errors import UserError
from ..mesh import Mesh, capped_grid_faces, torus_grid_faces
from ..yamlsource import Document, KeyPath, is_finite_number, parse_yaml
from .skeleton import default_skeleton, euler_xyz, mirror_name, mirror_points

__all__ = [
    "BoneShape",
    "BoneSpec",
    "bone_node",
    "build_bones",
    "read_bone_specs",
    "default_bones",
    "default_landmarks",
    "ellipsoid_mesh",
    "tube_mesh",
]

#: default target edge length (m) when the data file gives none
DEFAULT_EDGE = 0.003


@dataclass
class BoneShape:
    """One bone: its ``name``, the skeleton ``node`` it rides on and its bone-local ``mesh``.

    An articulated bone also has ``segments``: the names of further nodes that parts of it ride on
    (the phalanges of the hand), ``vertex_segment`` (N,) telling each vertex's segment (0: the
    bone's own node, ``s`` >= 1: ``segments[s - 1]``) and ``segment_offsets`` (S, 3), each
    segment node's pivot relative to the bone's node pivot at zero pose.
    """

    name: str
    node: str
    mesh: Mesh
    segments: tuple[str, ...] = ()
    vertex_segment: np.ndarray | None = None
    segment_offsets: np.ndarray | None = None

    def posed(self, rotations: np.ndarray, translations: np.ndarray, skeleton) -> Mesh:
        """The world-space mesh for one frame's node transforms (N_nodes, 3, 3) and (N_nodes, 3)
        of ``skeleton``."""
        node = skeleton.node_index[self.node]
        if not self.segments:
            return self.mesh.transformed(rotations[node], translations[node])
        index = np.array([node] + [skeleton.node_index[s] for s in self.segments])
        local = self.mesh.vertices - self.segment_offsets[self.vertex_segment]
        rot = rotations[index][self.vertex_segment]
        world = np.einsum("nij,nj->ni", rot, local) + translations[index][self.vertex_segment]
        return Mesh(world, self.mesh.faces, dict(self.mesh.attributes))

    def node_meshes(self) -> list[tuple[str, Mesh]]:
        """The rigid pieces of the bone, each a closed mesh local to the node it rides on
        (origin at that node's pivot): one piece for a rigid bone; for an articulated one, its
        node's solid and each segment's (they are concatenated solids, no face spans two)."""
        if not self.segments:
            return [(self.node, self.mesh)]
        out = []
        faces = self.mesh.faces
        face_segment = self.vertex_segment[faces[:, 0]]
        for s, node in enumerate((self.node, *self.segments)):
            keep = np.flatnonzero(self.vertex_segment == s)
            if not len(keep):
                continue
            remap = np.full(len(self.mesh.vertices), -1, np.int64)
            remap[keep] = np.arange(len(keep))
            out.append((node, Mesh(self.mesh.vertices[keep] - self.segment_offsets[s],
                                   remap[faces[face_segment == s]])))
        return out


# ------------------------------------------------------------------------------------------------
# primitive meshes (pure numpy)
# ------------------------------------------------------------------------------------------------

Triangles = tuple[np.ndarray, np.ndarray]  # (vertices (N, 3) float, faces (M, 3) int)


def _signed_pow(x: np.ndarray, e: float) -> np.ndarray:
    return np.sign(x) * np.abs(x) ** e


def _normalise(v: np.ndarray) -> np.ndarray:
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return v / np.maximum(n, 1e-15)


def _catmull_rom(points: np.ndarray, closed: bool, samples: int = 24) -> tuple[np.ndarray,
                                                                                np.ndarray]:
    """Dense samples of the centripetal Catmull-Rom spline through ``points``.

    Yuksel, Schaefer and Keyser, "Parameterization and applications of Catmull-Rom curves",
    Computer-Aided Design 43(7), 2011: the centripetal knots (alpha = 1/2) avoid cusps and
    self-intersections within a segment.

    Returns
    -------
    dense : (S, 3) points along the curve.
    u : (S,) the control-point parameter of each sample (segment index + local fraction).
    """
    p = np.asarray(points, dtype=float)
    if closed:
        ext = np.concatenate([p[-1:], p, p[:2]])
    else:
        ext = np.concatenate([2 * p[:1] - p[1:2], p, 2 * p[-1:] - p[-2:-1]])
    nseg = len(ext) - 3
    p0, p1, p2, p3 = ext[:-3], ext[1:-2], ext[2:-1], ext[3:]
    d01 = np.maximum(np.linalg.norm(p1 - p0, axis=1), 1e-9) ** 0.5
    d12 = np.maximum(np.linalg.norm(p2 - p1, axis=1), 1e-9) ** 0.5
    d23 = np.maximum(np.linalg.norm(p3 - p2, axis=1), 1e-9) ** 0.5
    t0 = np.zeros(nseg)
    t1 = t0 + d01
    t2 = t1 + d12
    t3 = t2 + d23
    f = np.linspace(0.0, 1.0, samples, endpoint=False)
    t = t1[:, None] + f[None, :] * (t2 - t1)[:, None]  # (nseg, samples)

    def lerp(pa, pb, ta, tb):
        w = ((t - ta[:, None]) / (tb - ta)[:, None])[..., None]
        if pa.ndim == 2:
            pa, pb = pa[:, None], pb[:, None]
        return (1 - w) * pa + w * pb

    a1 = lerp(p0, p1, t0, t1)
    a2 = lerp(p1, p2, t1, t2)
    a3 = lerp(p2, p3, t2, t3)
    b1 = lerp(a1, a2, t0, t2)
    b2 = lerp(a2, a3, t1, t3)
    c = lerp(b1, b2, t1, t2)
    dense = c.reshape(-1, 3)
    u = (np.arange(nseg)[:, None] + f[None, :]).reshape(-1)
    if not closed:
        dense = np.concatenate([dense, p[-1:]])
        u = np.concatenate([u, [float(len(p) - 1)]])
    return dense, u


def _pchip(values: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Monotone piecewise-cubic Hermite interpolation of ``values`` (K, D) given at 0..K-1.

    Fritsch and Carlson, "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2),
    1980 (uniform knots: harmonic-mean slopes, shape-preserving one-sided end slopes), so radius
    profiles never overshoot between control points.
    """
    y = np.asarray(values, dtype=float)
    k = len(y)
    if k == 1:
        return np.repeat(y, len(x), axis=0)
    d = np.diff(y, axis=0)
    m = np.empty_like(y)
    if k == 2:
        m[:] = d[0]
    else:
        d0, d1 = d[:-1], d[1:]
        same = d0 * d1 > 0
        m[1:-1] = np.where(same, 2 * d0 * d1 / np.where(same, d0 + d1, 1.0), 0.0)
        for end, a, b in ((0, d[0], d[1]), (-1, d[-1], d[-2])):
            e = 0.5 * (3 * a - b)
            e = np.where(np.sign(e) != np.sign(a), 0.0, e)
            e = np.where((np.sign(a) != np.sign(b)) & (np.abs(e) > 3 * np.abs(a)), 3 * a, e)
            m[end] = e
    i = np.clip(np.floor(x).astype(int), 0, k - 2)
    t = (x - i)[:, None]
    t2, t3 = t * t, t * t * t
    return ((2 * t3 - 3 * t2 + 1) * y[i] + (t3 - 2 * t2 + t) * m[i] + (3 * t2 - 2 * t3) * y[i + 1]
            + (t3 - t2) * m[i + 1])


def _interp_profile(values: np.ndarray, u: np.ndarray, closed: bool) -> np.ndarray:
    """Monotone interpolation of per-control-point values (K, D) at parameters ``u``."""
    values = np.asarray(values, dtype=float)
    if np.all(values == values[:1]):
        return np.repeat(values[:1], len(u), axis=0)
    if closed:
        ext = np.concatenate([values[-2:], values, values[:2]])
        return _pchip(ext, u + 2.0)
    return _pchip(values, u)


def tube_mesh(path: np.ndarray, radius: np.ndarray, width: np.ndarray | None = None,
              bend: np.ndarray | float = 0.0, power: float = 2.0,
              cap: tuple[float | None, float | None] = (None, None), closed: bool = False,
              edge: float = DEFAULT_EDGE) -> Triangles:
    """A closed generalised cylinder along a smooth path.

    Parameters
    ----------
    path : (K, 3)
        Control points; the centre line is the centripetal Catmull-Rom spline through them.
    radius : (K, 2)
        Section semi-axes per control point: ``a`` along the width direction, ``b`` across it.
    width : (3,) or (K, 3), optional
        Direction of the ``a`` semi-axis (projected perpendicular to the path). Default: for a
        closed path the normal of its best-fit plane, else the world axis most perpendicular to the
        path's chord.
    bend : float or (K,)
        Trough depth (m): section points move by ``bend * u**2`` along ``tangent x width``, where
        ``u`` in [-1, 1] runs across the width, so a flat section becomes a curved plate.
    power : float
        Super-ellipse exponent of the section (2: ellipse; larger: boxier).
    cap : (start, end)
        Length (m) of the rounded end caps; ``None`` means the smaller semi-axis at that end, 0 a
        flat end.
    closed : bool
        Join the path into a ring (a torus-like tube, no caps).
    edge : float
        Target edge length (m) that sets the resolution.

    Returns
    -------
    vertices, faces
        A closed, outward-oriented triangle mesh.
    """
    path = np.asarray(path, dtype=float)
    radius = np.asarray(radius, dtype=float).reshape(len(path), 2)
    dense, u_dense = _catmull_rom(path, closed)
    if closed:
        dense = np.concatenate([dense, dense[:1]])
        u_dense = np.concatenate([u_dense, [float(len(path))]])
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(dense, axis=0), axis=1))])
    length = arc[-1]
    around = int(np.clip(np.ceil(np.pi * float(radius.sum(axis=1).max()) / edge), 8, 40))
    around += around % 2
    rings = int(max(np.ceil(length / (1.4 * edge)), 2 * (len(path) - 1), 2))
    if closed:
        s = np.linspace(0.0, length, rings, endpoint=False)
    else:
        s = np.linspace(0.0, length, rings + 1)
    centre = np.stack([np.interp(s, arc, dense[:, i]) for i in range(3)], axis=1)
    u = np.interp(s, arc, u_dense)
    tangent_dense = np.gradient(dense, arc, axis=0) if length > 0 else np.zeros_like(dense)
    tangent = _normalise(np.stack([np.interp(s, arc, tangent_dense[:, i]) for i in range(3)],
                                  axis=1))
    ab = np.maximum(_interp_profile(radius, u, closed), 1e-5)
    bend_u = _interp_profile(np.broadcast_to(np.asarray(bend, float), (len(path),))[:, None],
                             u, closed)[:, 0]
    if width is None:
        if closed:
            centred = path - path.mean(axis=0)
            ref = np.linalg.svd(centred, full_matrices=False)[2][-1]
        else:
            chord = path[-1] - path[0]
            ref = np.eye(3)[int(np.argmin(np.abs(chord)))]
        wdir = np.broadcast_to(ref, centre.shape)
    else:
        w = np.asarray(width, dtype=float)
        if w.ndim == 1:
            wdir = np.broadcast_to(w, centre.shape)
        else:
            if closed:
                w = np.concatenate([w, w[:1]])
            knots = np.arange(len(w), dtype=float)
            wdir = _normalise(np.stack([np.interp(u, knots, w[:, i]) for i in range(3)], axis=1))
    uax = wdir - np.einsum("ij,ij->i", wdir, tangent)[:, None] * tangent
    bad = np.linalg.norm(uax, axis=1) < 1e-6
    if np.any(bad):  # width parallel to the path: any perpendicular will do
        alt = np.cross(tangent[bad], np.eye(3)[np.argmin(np.abs(tangent[bad]), axis=1)])
        uax[bad] = alt
    uax = _normalise(uax)
    vax = np.cross(tangent, uax)

    theta = np.linspace(0.0, 2 * np.pi, around, endpoint=False)
    cx = _signed_pow(np.cos(theta), 2.0 / power)
    sy = _signed_pow(np.sin(theta), 2.0 / power)

    def section(c, a, b, bd, ua, va, scale):
        # (R, 3) centres -> (R, around, 3) ring points
        x = (a * scale)[:, None, None] * cx[None, :, None] * ua[:, None, :]
        y = (b * scale)[:, None, None] * sy[None, :, None] * va[:, None, :]
        t = (bd * scale)[:, None, None] * (cx ** 2)[None, :, None] * va[:, None, :]
        return c[:, None, :] + x + y + t

    body = section(centre, ab[:, 0], ab[:, 1], bend_u, uax, vax, np.ones(len(centre)))
    m = around
    if closed:
        return body.reshape(-1, 3), torus_grid_faces(len(centre), m)

    def dome(end: int, sign: float, length_spec: float | None) -> tuple[np.ndarray, np.ndarray]:
        a0, b0 = ab[end]
        lc = float(min(a0, b0)) if length_spec is None else float(length_spec)
        nc = int(np.clip(np.ceil(0.5 * np.pi * max(lc, min(a0, b0)) / edge), 2, 8))
        phi = 0.5 * np.pi * np.arange(1, nc) / nc
        cs = centre[end] + sign * tangent[end] * (lc * np.sin(phi))[:, None]
        ring = section(cs, np.full(nc - 1, a0), np.full(nc - 1, b0), np.full(nc - 1, bend_u[end]),
                       np.broadcast_to(uax[end], cs.shape), np.broadcast_to(vax[end], cs.shape),
                       np.cos(phi))
        pole = centre[end] + sign * tangent[end] * lc
        return ring, pole

    start_rings, start_pole = dome(0, -1.0, cap[0])
    end_rings, end_pole = dome(-1, 1.0, cap[1])
    all_rings = np.concatenate([start_rings[::-1], body, end_rings])  # (NR, m, 3)
    nr = len(all_rings)
    verts = np.concatenate([[start_pole], all_rings.reshape(-1, 3), [end_pole]])
    i = np.arange(nr - 1)[:, None]
    j = np.arange(m)[None, :]
    off = 1
    a = off + i * m + j
    b = off + i * m + (j + 1) % m
    c = off + (i + 1) * m + (j + 1) % m
    d = off + (i + 1) * m + j
    jj = np.arange(m)
    last = off + (nr - 1) * m
    faces = np.concatenate([
        np.stack([a, b, c], -1).reshape(-1, 3),
        np.stack([a, c, d], -1).reshape(-1, 3),
        np.stack([np.zeros(m, int), off + (jj + 1) % m, off + jj], -1),
        np.stack([last + jj, last + (jj + 1) % m, np.full(m, len(verts) - 1)], -1),
    ])
    return verts, faces


def ellipsoid_mesh(centre: np.ndarray, radii: np.ndarray, rotate: np.ndarray | None = None,
                   power: tuple[float, float] = (2.0, 2.0),
                   edge: float = DEFAULT_EDGE) -> Triangles:
    """A closed superquadric (ellipsoid for exponents 2).

    Parameters
    ----------
    centre : (3,)
    radii : (3,) semi-axes along the local x, y, z axes.
    rotate : (3,), optional
        Degrees about x, then y, then z (:func:`~muscletrace.body.skeleton.euler_xyz`).
    power : (around, vertical)
        Exponents of the horizontal sections and of the vertical profile (2: round, larger:
        flatter sides / flatter top and bottom).
    edge : float
        Target edge length (m).
    """
    radii = np.asarray(radii, dtype=float)
    around = int(np.clip(np.ceil(np.pi * (radii[0] + radii[2]) / edge), 8, 40))
    around += around % 2
    nlat = int(np.clip(np.ceil(np.pi * radii[1] / edge), 4, 24))
    phi = -0.5 * np.pi + np.pi * np.arange(1, nlat) / nlat
    theta = np.linspace(0.0, 2 * np.pi, around, endpoint=False)
    cp = _signed_pow(np.cos(phi), 2.0 / power[1])[:, None]
    sp = _signed_pow(np.sin(phi), 2.0 / power[1])[:, None]
    ct = _signed_pow(np.cos(theta), 2.0 / power[0])[None, :]
    st = _signed_pow(np.sin(theta), 2.0 / power[0])[None, :]
    ring = np.stack([radii[0] * cp * ct, np.broadcast_to(radii[1] * sp, (nlat - 1, around)),
                     radii[2] * cp * st], axis=-1).reshape(-1, 3)
    verts = np.concatenate([[[0.0, -radii[1], 0.0]], ring, [[0.0, radii[1], 0.0]]])
    faces = capped_grid_faces(nlat - 1, around)
    if rotate is not None:
        verts = verts @ euler_xyz(np.asarray(rotate, dtype=float)).T
    # rings run from the -y pole to the +y pole with theta turning from +x to +z: that winding
    # faces inward, so reverse it
    return verts + np.asarray(centre, dtype=float), np.ascontiguousarray(faces[:, ::-1])


def _rodrigues(axis: np.ndarray, angle: float) -> np.ndarray:
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)


# ------------------------------------------------------------------------------------------------
# data model
# ------------------------------------------------------------------------------------------------

@dataclass
class _Primitive:
    """One closed shape, ready to mesh: ``kind`` is ``tube`` or ``ellipsoid``."""

    kind: str
    args: dict[str, Any]
    subtract: bool = False
    mirror: bool = False  # reflect through x = 0
    node: str | None = None  # the skeleton node it rides on; None: the bone's node
    pivot: np.ndarray | None = None  # where ``node``'s pivot must lie (bone-local)

    def mesh(self) -> Triangles:
        v, f = tube_mesh(**self.args) if self.kind == "tube" else ellipsoid_mesh(**self.args)
        if self.mirror:
            return mirror_points(v), f[:, ::-1].copy()
        return v, f

    def mirrored(self) -> _Primitive:
        if self.node is not None:
            raise ValueError("a part on its own node cannot be mirrored within its bone")
        return _Primitive(self.kind, self.args, self.subtract, not self.mirror)


@dataclass
class BoneSpec:
    """A bone as read from the data file: its node, primitives (bone-local) and landmarks."""

    name: str
    node: str
    primitives: list[_Primitive]
    landmarks: dict[str, np.ndarray] = field(default_factory=dict)


class _Reader:
    """Validating access to the parsed data file (unknown keys and bad values are errors)."""

    def __init__(self, doc: Document):
        self.doc = doc

    def fail(self, path: KeyPath, reason: str) -> UserError:
        return self.doc.error(path, reason)

    def mapping(self, value: Any, path: KeyPath, allowed: set[str],
                required: set[str] = frozenset()) -> dict:
        if not isinstance(value, dict):
            raise self.fail(path, "expected a mapping")
        unknown = sorted(set(value) - allowed)
        if unknown:
            raise self.fail(path + (unknown[0],), f"unknown key {unknown[0]!r}")
        missing = sorted(required - set(value))
        if missing:
            raise self.fail(path, f"missing key {missing[0]!r}")
        return value

    def number(self, value: Any, path: KeyPath, positive: bool = False) -> float:
        if not is_finite_number(value) or (positive and value <= 0):
            raise self.fail(path, "expected a positive number" if positive else "expected a number")
        return float(value)

    def array(self, value: Any, path: KeyPath, shape: tuple[int | None, ...],
              positive: bool = False) -> np.ndarray:
        """A nested list of numbers of the given shape (``None``: any length >= 1)."""
        def walk(v, p, dims):
            if not dims:
                return self.number(v, p, positive)
            if not isinstance(v, list) or (dims[0] is not None and len(v) != dims[0]) or not v:
                want = "a list" if dims[0] is None else f"a list of {dims[0]}"
                raise self.fail(p, f"expected {want}")
            return [walk(x, p + (i,), dims[1:]) for i, x in enumerate(v)]
        return np.array(walk(value, path, shape), dtype=float)

    def per_point(self, value: Any, path: KeyPath, k: int, width: int,
                  positive: bool = False) -> np.ndarray:
        """A scalar/``width``-vector for all ``k`` points, or one per point -> (k, width)."""
        if is_finite_number(value):
            return np.full((k, width), self.number(value, path, positive))
        if isinstance(value, list) and len(value) == width and width > 1 and all(
                is_finite_number(x) for x in value):
            return np.tile(self.array(value, path, (width,), positive), (k, 1))
        if not isinstance(value, list) or len(value) != k:
            raise self.fail(path, f"expected a number or a list of {k} values")
        out = np.empty((k, width))
        for i, item in enumerate(value):
            if is_finite_number(item):
                out[i] = self.number(item, path + (i,), positive)
            else:
                out[i] = self.array(item, path + (i,), (width,), positive)
        return out


_PART_KINDS = ("tube", "ellipsoid", "vertebra", "digit")
_TUBE_KEYS = {"path", "radius", "width", "bend", "power", "cap", "closed", "edge"}
_ELLIPSOID_KEYS = {"centre", "centres", "radii", "rotate", "power", "edge"}
_VERTEBRA_KEYS = {"name", "centre", "body", "tilt", "canal", "arch", "spinous", "spinous_radius",
                  "transverse", "transverse_radius", "articular", "edge"}
_DIGIT_KEYS = {"base", "direction", "palmar", "lengths", "flexion", "radius", "flatness", "gap",
               "edge", "nodes"}


def _tube(r: _Reader, spec: dict, path: KeyPath, edge: float) -> _Primitive:
    spec = r.mapping(spec, path, _TUBE_KEYS, {"path", "radius"})
    pts = r.array(spec["path"], path + ("path",), (None, 3))
    k = len(pts)
    closed = bool(spec.get("closed", False))
    if k < (3 if closed else 2):
        raise r.fail(path + ("path",), "a tube needs at least 2 points (3 when closed)")
    radius = r.per_point(spec["radius"], path + ("radius",), k, 2, positive=True)
    width = None
    if "width" in spec:
        w = spec["width"]
        width = (r.array(w, path + ("width",), (3,)) if w and is_finite_number(w[0])
                 else r.array(w, path + ("width",), (k, 3)))
    bend = r.per_point(spec.get("bend", 0.0), path + ("bend",), k, 1)[:, 0]
    cap = spec.get("cap", None)
    if cap is None:
        caps: tuple[float | None, float | None] = (None, None)
    elif is_finite_number(cap):
        caps = (r.number(cap, path + ("cap",)),) * 2
    else:
        if not isinstance(cap, list) or len(cap) != 2:
            raise r.fail(path + ("cap",), "expected a number or [start, end]")
        caps = tuple(None if c is None else r.number(c, path + ("cap", i))
                     for i, c in enumerate(cap))  # type: ignore[assignment]
    return _Primitive("tube", dict(
        path=pts, radius=radius, width=width, bend=bend,
        power=r.number(spec.get("power", 2.0), path + ("power",), positive=True), cap=caps,
        closed=closed, edge=r.number(spec.get("edge", edge), path + ("edge",), positive=True)))


def _ellipsoids(r: _Reader, spec: dict, path: KeyPath, edge: float) -> list[_Primitive]:
    spec = r.mapping(spec, path, _ELLIPSOID_KEYS, {"radii"})
    if ("centre" in spec) == ("centres" in spec):
        raise r.fail(path, "give exactly one of 'centre' or 'centres'")
    centres = (r.array(spec["centre"], path + ("centre",), (3,))[None] if "centre" in spec
               else r.array(spec["centres"], path + ("centres",), (None, 3)))
    power = spec.get("power", 2.0)
    pw = ((r.number(power, path + ("power",), True),) * 2 if is_finite_number(power)
          else tuple(r.array(power, path + ("power",), (2,), positive=True)))
    rotate = (r.array(spec["rotate"], path + ("rotate",), (3,)) if "rotate" in spec else None)
    radii = r.array(spec["radii"], path + ("radii",), (3,), positive=True)
    e = r.number(spec.get("edge", edge), path + ("edge",), positive=True)
    return [_Primitive("ellipsoid", dict(centre=c, radii=radii, rotate=rotate, power=pw, edge=e))
            for c in centres]


def _vertebra(r: _Reader, spec: dict, path: KeyPath, edge: float
              ) -> tuple[list[_Primitive], dict[str, np.ndarray]]:
    """Expand a ``vertebra`` part into body, neural arch, processes; its spinous-tip landmark."""
    spec = r.mapping(spec, path, _VERTEBRA_KEYS, {"centre", "body", "canal", "spinous",
                                                   "transverse"})
    c = r.array(spec["centre"], path + ("centre",), (3,))
    rx, ry, rz = r.array(spec["body"], path + ("body",), (3,), positive=True)
    cx, cz = r.array(spec["canal"], path + ("canal",), (2,), positive=True)
    arch = r.array(spec.get("arch", [0.6 * ry, 0.0028]), path + ("arch",), (2,), positive=True)
    tilt = r.number(spec.get("tilt", 0.0), path + ("tilt",))
    tip = r.array(spec["spinous"], path + ("spinous",), (3,))
    tp = r.array(spec["transverse"], path + ("transverse",), (3,))
    sp_r = r.array(spec.get("spinous_radius", [[arch[0], 0.003], [0.0045, 0.003]]),
                   path + ("spinous_radius",), (2, 2), positive=True)
    tp_r = r.array(spec.get("transverse_radius", [0.004, 0.0032]), path + ("transverse_radius",),
                   (2,), positive=True)
    art = r.array(spec.get("articular", [0.0035, 0.5 * ry, 0.004]), path + ("articular",), (3,),
                  positive=True)
    e = r.number(spec.get("edge", edge), path + ("edge",), positive=True)
    rot = euler_xyz(np.array([tilt, 0.0, 0.0]))
    up = rot[:, 1]
    prims = [_Primitive("ellipsoid", dict(centre=c, radii=np.array([rx, ry, rz]),
                                          rotate=np.array([tilt, 0.0, 0.0]), power=(2.2, 5.0),
                                          edge=e))]
    canal_c = c + rot @ np.array([0.0, 0.0, -(rz + cz - 0.3 * arch[1])])
    ox, oz = cx + arch[1], cz + arch[1]
    ang = np.linspace(0.0, 2 * np.pi, 8, endpoint=False)
    loop = canal_c + (np.stack([ox * np.cos(ang), np.zeros(8), oz * np.sin(ang)], 1) @ rot.T)
    prims.append(_Primitive("tube", dict(path=loop, radius=np.tile(arch, (8, 1)), width=up,
                                         bend=np.zeros(8), power=2.0, cap=(None, None),
                                         closed=True, edge=e)))
    back = canal_c + rot @ np.array([0.0, 0.0, -oz])
    mid = 0.5 * (back + tip) + up * 0.1 * np.linalg.norm(tip - back)
    sp_rad = np.array([sp_r[0], 0.5 * (sp_r[0] + sp_r[1]), sp_r[1]])
    prims.append(_Primitive("tube", dict(path=np.array([back, mid, tip]), radius=sp_rad,
                                         width=up, bend=np.zeros(3), power=2.0,
                                         cap=(None, None), closed=False, edge=e)))
    root = canal_c + rot @ np.array([-ox, 0.0, -0.35 * oz])
    tmid = 0.5 * (root + tp)
    t_path = np.array([root, tmid, tp])
    t_rad = np.array([tp_r, tp_r * 0.85, tp_r])
    tube_t = _Primitive("tube", dict(path=t_path, radius=t_rad, width=up, bend=np.zeros(3),
                                     power=2.0, cap=(None, None), closed=False, edge=e))
    prims += [tube_t, tube_t.mirrored()]
    for sx in (-1.0, 1.0):  # superior + inferior articular processes, one column per side
        pc = canal_c + rot @ np.array([sx * (cx + 0.6 * arch[1]), 0.0, -0.35 * oz])
        prims.append(_Primitive("ellipsoid", dict(centre=pc, radii=art * [1.0, 1.0 + 0.8 * ry / art[1], 1.0],
                                                  rotate=np.array([tilt, 0.0, 0.0]),
                                                  power=(2.0, 2.0), edge=e)))
    marks = {}
    if "name" in spec:
        name = spec["name"]
        if not isinstance(name, str):
            raise r.fail(path + ("name",), "expected a name")
        direction = _normalise(tip - mid)
        marks[f"{name}_spinous"] = tip + direction * float(sp_r[1].min())
    return prims, marks


def _digit(r: _Reader, spec: dict, path: KeyPath, edge: float) -> list[_Primitive]:
    """Expand a ``digit`` part (metacarpal/metatarsal + phalanges) into one tube per bone.

    ``nodes`` (optional, one entry per bone, ``null`` for the bone's own node) puts bones on
    skeleton nodes of their own. A node's pivot must sit at the centre of the rounded head of the
    bone before (for the first bone: the centre of its own rounded base), so the bone turns about
    its joint like a condyle in its socket and never cuts into its neighbour.
    """
    spec = r.mapping(spec, path, _DIGIT_KEYS, {"base", "direction", "palmar", "lengths",
                                                "flexion", "radius"})
    base = r.array(spec["base"], path + ("base",), (3,))
    d = _normalise(r.array(spec["direction"], path + ("direction",), (3,)))
    palmar = r.array(spec["palmar"], path + ("palmar",), (3,))
    lengths = r.array(spec["lengths"], path + ("lengths",), (None,), positive=True)
    n = len(lengths)
    flex = r.array(spec["flexion"], path + ("flexion",), (n,))
    rad = r.array(spec["radius"], path + ("radius",), (n, 3), positive=True)
    flat = r.number(spec.get("flatness", 0.85), path + ("flatness",), positive=True)
    gap = r.number(spec.get("gap", 0.0015), path + ("gap",))
    e = r.number(spec.get("edge", edge), path + ("edge",), positive=True)
    nodes = spec.get("nodes", [None] * n)
    if not isinstance(nodes, list) or len(nodes) != n or not all(
            x is None or isinstance(x, str) for x in nodes):
        raise r.fail(path + ("nodes",), f"expected a list of {n} node names (or null)")
    axis = np.cross(d, palmar)
    if np.linalg.norm(axis) < 1e-9:
        raise r.fail(path + ("palmar",), "must not be parallel to the direction")
    axis = axis / np.linalg.norm(axis)
    prims = []
    joint = base.copy()
    angle = 0.0
    frac = np.array([0.0, 0.2, 0.5, 0.8, 1.0])
    head = None  # centre of the previous bone's rounded head
    for i in range(n):
        angle += np.radians(flex[i])
        di = _rodrigues(axis, angle) @ d
        rb, rs, rh = rad[i]
        p0 = joint + di * (0.5 * gap + rb * flat)
        p1 = joint + di * (lengths[i] - 0.5 * gap - rh * flat)
        pts = p0[None] + frac[:, None] * (p1 - p0)[None]
        rr = np.array([rb, 1.05 * rs, rs, 1.1 * rs, rh])
        prims.append(_Primitive("tube", dict(
            path=pts, radius=np.stack([rr, rr * flat], 1), width=axis, bend=np.zeros(5),
            power=2.0, cap=(rb * flat, rh * flat), closed=False, edge=e), node=nodes[i],
            pivot=None if nodes[i] is None else (p0 if head is None else head)))
        joint = joint + di * lengths[i]
        head = p1
    return prims


def _read_bone(r: _Reader, name: str, spec: Any, path: KeyPath, edge: float) -> BoneSpec:
    spec = r.mapping(spec, path, {"node", "edge", "parts", "landmarks"}, {"node", "parts"})
    edge = r.number(spec.get("edge", edge), path + ("edge",), positive=True)
    if not isinstance(spec["node"], str):
        raise r.fail(path + ("node",), "expected a node name")
    parts = spec["parts"]
    if not isinstance(parts, list) or not parts:
        raise r.fail(path + ("parts",), "expected a list of parts")
    prims: list[_Primitive] = []
    marks: dict[str, np.ndarray] = {}
    for i, part in enumerate(parts):
        pp = path + ("parts", i)
        part = r.mapping(part, pp, {"name", "op", "mirror", *_PART_KINDS})
        kinds = [k for k in _PART_KINDS if k in part]
        if len(kinds) != 1:
            raise r.fail(pp, f"a part needs exactly one of {', '.join(_PART_KINDS)}")
        kind = kinds[0]
        op = part.get("op", "add")
        if op not in ("add", "subtract"):
            raise r.fail(pp + ("op",), "expected 'add' or 'subtract'")
        kp = pp + (kind,)
        if kind == "tube":
            new = [_tube(r, part[kind], kp, edge)]
        elif kind == "ellipsoid":
            new = _ellipsoids(r, part[kind], kp, edge)
        elif kind == "vertebra":
            new, vm = _vertebra(r, part[kind], kp, edge)
            for k, v in vm.items():
                if k in marks:
                    raise r.fail(kp + ("name",), f"duplicate landmark {k!r}")
                marks[k] = v
        else:
            new = _digit(r, part[kind], kp, edge)
        for p in new:
            p.subtract = op == "subtract"
            if p.node is not None and p.subtract:
                raise r.fail(pp + ("op",), "a part on its own node cannot subtract")
        if part.get("mirror", False):
            new = new + [p.mirrored() for p in new]
        prims += new
    if not any(not p.subtract for p in prims):
        raise r.fail(path + ("parts",), "a bone needs at least one part that adds")
    raw = spec.get("landmarks", {}) or {}
    if not isinstance(raw, dict):
        raise r.fail(path + ("landmarks",), "expected a mapping of name: [x, y, z]")
    for k, v in raw.items():
        if k in marks:
            raise r.fail(path + ("landmarks", k), f"duplicate landmark {k!r}")
        marks[k] = r.array(v, path + ("landmarks", k), (3,))
    return BoneSpec(name, spec["node"], prims, marks)


def _read_specs(doc: Document) -> dict[str, BoneSpec]:
    r = _Reader(doc)
    top = r.mapping(doc.data, (), {"resolution", "bones"}, {"bones"})
    res = r.mapping(top.get("resolution", {}) or {}, ("resolution",), {"edge"})
    edge = r.number(res.get("edge", DEFAULT_EDGE), ("resolution", "edge"), positive=True)
    bones = top["bones"]
    if not isinstance(bones, dict) or not bones:
        raise r.fail(("bones",), "expected a mapping of bone name: spec")
    specs = {}
    for name, spec in bones.items():
        if name.endswith("_l"):
            raise r.fail(("bones", name), "give right-side bones only; the left is mirrored")
        specs[name] = _read_bone(r, name, spec, ("bones", name), edge)
    return specs


# ------------------------------------------------------------------------------------------------
# meshing and boolean union
# ------------------------------------------------------------------------------------------------

def _to_manifold(tris: Triangles):
    import manifold3d

    v, f = tris
    return manifold3d.Manifold(manifold3d.Mesh64(vert_properties=np.ascontiguousarray(v, float),
                                                 tri_verts=np.ascontiguousarray(f, np.uint32)))


def _union(parts: list[Triangles]):
    """Boolean union of closed meshes with manifold3d (one batched operation)."""
    import manifold3d

    return manifold3d.Manifold.batch_boolean([_to_manifold(p) for p in parts],
                                             manifold3d.OpType.Add)


def _solid(meshes: list[Triangles], prims: list[_Primitive]) -> Triangles:
    """Union of the adding primitives minus the union of the subtracting ones."""
    solid = _union([m for m, p in zip(meshes, prims) if not p.subtract])
    cuts = [m for m, p in zip(meshes, prims) if p.subtract]
    if cuts:
        solid = solid - _union(cuts)
    out = solid.to_mesh64()
    return (np.asarray(out.vert_properties, dtype=float)[:, :3],
            np.asarray(out.tri_verts, dtype=np.int64))


#: how far (m) a segment node's pivot may lie from the joint centre its bone data implies
PIVOT_TOLERANCE = 5e-4


def _build_shape(spec: BoneSpec, skeleton) -> BoneShape:
    """Mesh a bone: one solid per node it rides on (the segments), concatenated."""
    meshes = [p.mesh() for p in spec.primitives]
    groups: dict[str | None, list[int]] = {}
    for i, p in enumerate(spec.primitives):
        groups.setdefault(p.node, []).append(i)
    if list(groups) == [None]:
        return BoneShape(spec.name, spec.node, Mesh(*_solid(meshes, spec.primitives)))
    base = skeleton.nodes[skeleton.node_index[spec.node]].pivot
    segments = tuple(n for n in groups if n is not None)
    offsets = [np.zeros(3)]
    for name in segments:
        if name not in skeleton.node_index:
            raise ValueError(f"bone {spec.name}: unknown skeleton node {name!r}")
        offset = skeleton.nodes[skeleton.node_index[name]].pivot - base
        for i in groups[name]:
            want = spec.primitives[i].pivot
            if want is not None and np.linalg.norm(offset - want) > PIVOT_TOLERANCE:
                raise ValueError(f"bone {spec.name}: node {name}'s pivot lies "
                                 f"{np.linalg.norm(offset - want) * 1e3:.1f} mm from its joint "
                                 f"centre {np.round(want + base, 4).tolist()}")
        offsets.append(offset)
    verts, faces, label, count = [], [], [], 0
    for s, key in enumerate((None, *segments)):
        idx = groups.get(key, [])
        if not idx:
            continue
        v, f = _solid([meshes[i] for i in idx], [spec.primitives[i] for i in idx])
        verts.append(v)
        faces.append(f + count)
        label.append(np.full(len(v), s))
        count += len(v)
    return BoneShape(spec.name, spec.node, Mesh(np.concatenate(verts), np.concatenate(faces)),
                     segments, np.concatenate(label), np.array(offsets))


def build_bones(specs: dict[str, BoneSpec], skeleton=None) -> dict[str, BoneShape]:
    """Mesh every bone spec and add the mirrored left-side bones (meshes are read-only).

    ``skeleton`` (default: the default skeleton) places the nodes of articulated bones."""
    skeleton = skeleton or default_skeleton()
    out: dict[str, BoneShape] = {}
    for name, spec in specs.items():
        shape = _build_shape(spec, skeleton)
        out[name] = shape
        if name.endswith("_r"):
            left = mirror_name(name)
            out[left] = BoneShape(
                left, mirror_name(spec.node),
                Mesh(mirror_points(shape.mesh.vertices), shape.mesh.faces[:, ::-1].copy()),
                tuple(mirror_name(n) for n in shape.segments), shape.vertex_segment,
                None if shape.segment_offsets is None else mirror_points(shape.segment_offsets))
    for shape in out.values():
        for array in (shape.mesh.vertices, shape.mesh.faces, shape.vertex_segment,
                      shape.segment_offsets):
            if array is not None:
                array.setflags(write=False)
    return out


_DATA_FILE = "muscletrace/body/data/bones.yaml"


def read_bone_specs(text: str, display: str = _DATA_FILE) -> dict[str, BoneSpec]:
    """Parse and validate bone data (YAML text); errors are :class:`UserError` with file:line."""
    try:  # fast path: libyaml, no line bookkeeping
        data = yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except yaml.YAMLError:
        data = None
    if data is not None:
        try:
            return _read_specs(Document(data, display))
        except UserError:
            pass  # re-read with line numbers for the message
    return _read_specs(parse_yaml(text, display))


@cache
def _default_specs() -> dict[str, BoneSpec]:
    text = resources.files("muscletrace.body").joinpath("data/bones.yaml").read_text("utf-8")
    return read_bone_specs(text)


@cache
def default_bones() -> dict[str, BoneShape]:
    """All bones of the default body (left side mirrored), meshes in bone-local coordinates."""
    return build_bones(_default_specs())


@cache
def default_landmarks() -> dict[str, tuple[str, np.ndarray]]:
    """Named attachment landmarks: ``"humerus_l.greater_tubercle" -> ("humerus_l", (3,) local)``.

    Landmarks of right-side bones get a mirrored ``_l`` bone twin; sided landmarks of central bones
    (names ending ``_r``) get a mirrored ``_l`` twin on the same bone.
    """
    out: dict[str, tuple[str, np.ndarray]] = {}
    for name, spec in _default_specs().items():
        for mark, point in spec.landmarks.items():
            p = np.array(point, dtype=float)
            p.setflags(write=False)
            out[f"{name}.{mark}"] = (name, p)
            q = mirror_points(point)
            q.setflags(write=False)
            if name.endswith("_r"):
                left = mirror_name(name)
                out[f"{left}.{mirror_name(mark)}"] = (left, q)
            elif mark.endswith("_r"):
                out[f"{name}.{mirror_name(mark)}"] = (name, q)
    return out


def bone_node(bone: str) -> str:
    """Name of the skeleton node that ``bone`` rides on (e.g. ``humerus_l`` -> ``shoulder_l``)."""
    specs = _default_specs()
    if bone in specs:
        return specs[bone].node
    twin = mirror_name(bone)
    if bone.endswith("_l") and twin in specs:
        return mirror_name(specs[twin].node)
    raise KeyError(f"unknown bone {bone!r}")
