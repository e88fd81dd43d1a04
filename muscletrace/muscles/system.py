"""Many compiled muscles evaluated together, one frame at a time: the per-frame half of
:mod:`muscletrace.muscles.deform`, which compiles each muscle once.

A :class:`MuscleSystem` evaluates many :class:`~muscletrace.muscles.deform.MuscleModel` s per
frame in a handful of vectorised steps: all paths of all muscles at once, then the rings of every
group of muscles with equal topology (each ring is a fixed basis times its station's centre and
semi-axes, so a group's rings are one matrix product), then one volume correction for all meshes,
whose volumes are cubics in the correction factor. Each muscle's result is a
:class:`MuscleState`.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from ..mesh import GeneratedVolume, Mesh, VolumeCubics, cross3, dot3, length3, unit
from .paths import PathBundle, arclength, points_at
from .shapes import BranchLayout

if TYPE_CHECKING:
    from .deform import MuscleModel

MIN_BELLY = 0.2  # the belly never shortens below this fraction of its rest length
TOLERANCE = 1e-5  # relative volume error left by the curvature correction
LAMBDA2_RANGE = (1.0 / 256.0, 256.0)  # the correction never scales a section by more than 16x


@dataclass
class MuscleState:
    """One muscle in one frame: its mesh and the numbers behind it."""

    name: str
    shape: str
    k: float
    rest_length: float
    length: float
    belly_rest_length: float
    belly_length: float
    radius_scale: float
    rest_volume: float
    volume_correction: float
    mesh: Mesh
    heads: dict[str, dict[str, float]] = field(default_factory=dict)

    @property
    def volume(self) -> float:
        return self.mesh.volume

def polyline_tangents(points: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Unit tangents (..., J, 3) of polylines of station points (..., J, 3) by central
    differences; where a polyline is degenerate (coincident points) the ``fallback`` tangent is
    used."""
    d = np.empty_like(points)
    d[..., 1:-1, :] = points[..., 2:, :] - points[..., :-2, :]
    d[..., 0, :] = points[..., 1, :] - points[..., 0, :]
    d[..., -1, :] = points[..., -1, :] - points[..., -2, :]
    n = length3(d)
    return np.where(n > 1e-9, d / np.maximum(n, 1e-12), fallback)


def frame_vectors(n_o: np.ndarray, n_i: np.ndarray, tangent: np.ndarray,
                  u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Section axes (e1, e2), each (..., J, 3), at stations with unit ``tangent`` (..., J, 3).

    The depth axis e2 follows the muscle's normal, blended from its origin bone's direction
    ``n_o`` to its insertion bone's ``n_i`` (both broadcast against ``tangent``) by the
    arclength fraction ``u`` (..., J), and made perpendicular to the tangent."""
    n = unit((1.0 - u)[..., None] * n_o + u[..., None] * n_i)
    e2 = unit(n - dot3(n, tangent)[..., None] * tangent)
    return cross3(e2, tangent), e2


@dataclass
class Stations:
    """Every path of a :class:`MuscleSystem` in one frame: dense samples and the stations.

    Arrays have one row per path (P); station arrays are padded to the longest muscle (J)."""

    samples: np.ndarray  # (P, S, 3) dense samples of the path
    length: np.ndarray  # (P,) path length
    belly: np.ndarray  # (P,) belly length
    scale: np.ndarray  # (P,) belly radius scale k·sqrt(Lb0 / Lb)
    section: np.ndarray  # (P, J) section scale: ``scale`` in the belly, k in the tendons
    points: np.ndarray  # (P, J, 3) station positions
    tangent: np.ndarray  # (P, J, 3) unit path tangents at the stations
    u: np.ndarray  # (P, J) arclength fraction of the stations
    axis_a: np.ndarray  # (P, J, 3) the path's own elliptic section: semi-axis a·e1 ...
    axis_b: np.ndarray  # (P, J, 3) ... and b·e2 (used by tubes and heads, not by fans)


@dataclass
class GroupMeshes:
    """Where one group of muscles (G muscles of V vertices each) writes its meshes: views
    (G, V, 3) of the system's arrays. A vertex is ``fixed + λ·offset``: on the belly ``fixed``
    is the centre its section scales about and ``offset`` the way out to the surface; off the
    belly ``fixed`` is the vertex and ``offset`` zero. ``fibre`` is the fibre direction."""

    fixed: np.ndarray
    offsets: np.ndarray
    fibre: np.ndarray


def _ring_terms(centre: np.ndarray, axis_a: np.ndarray, axis_b: np.ndarray,
                belly: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Elliptic rings as ``basis @ terms`` with the basis [1, cos θ, sin θ] (M, 3): the fixed
    terms (..., J, 3, 3) and the offset terms (..., J, 2, 3) of stations with centre and
    semi-axis vectors (..., J, 3); ``belly`` (J, 1) is 1 on belly stations, 0 on tendons."""
    tendon = 1.0 - belly
    return (np.stack([centre, axis_a * tendon, axis_b * tendon], axis=-2),
            np.stack([axis_a * belly, axis_b * belly], axis=-2))


def _ring_basis(theta: np.ndarray) -> np.ndarray:
    """[1, cos θ, sin θ] (..., M, 3) for ring angles θ (..., M)."""
    return np.stack([np.ones_like(theta), np.cos(theta), np.sin(theta)], axis=-1)


class _Group:
    """Muscles of one topology, evaluated together. ``paths`` (G, H) are the rows of each
    muscle's paths in the system's :class:`Stations`."""

    def __init__(self, models: list[MuscleModel], paths: np.ndarray):
        self.models = models
        self.paths = paths
        first = models[0]
        self.layout = first.layout
        self.n_stations = len(first.kind)
        self.belly = first.kind == 1  # (J,) belly stations
        self.belly_weight = self.belly[:, None].astype(float)  # (J, 1): 1 on the belly, else 0
        self.vertex_station = first.vertex_station
        self.radii = np.stack([m.radii for m in models])  # (G, H, 2)
        self.profile = np.stack([m.profile for m in models])  # (G, H, J)

    #: whether :meth:`volume_cubics` gives the volumes (else the system takes them from the
    #: meshes' faces)
    own_volumes = False

    def build(self, st: Stations, rot: np.ndarray, k: np.ndarray,
              out: GroupMeshes) -> np.ndarray | None:
        """Write the group's meshes for one frame into ``out``; ``k`` (G,) per muscle. Returns
        the muscles' radius scales (G,) where the group reports its own, else None."""
        raise NotImplementedError

    def volume_cubics(self, st: Stations, origin: np.ndarray) -> np.ndarray:
        """Coefficients (G, 4) of the volumes V(λ) of the meshes :meth:`build` writes, taken
        about ``origin`` (3,); only for groups with ``own_volumes``."""
        raise NotImplementedError


class _TubeGroup(_Group):
    """Fusiform muscles: one elliptic tube along the single path.

    Every vertex is linear in the stations' centres and semi-axis vectors (and the poles), so
    the volumes come from a few hundred determinants of those (:class:`GeneratedVolume`)."""

    own_volumes = True

    def __init__(self, models: list[MuscleModel], paths: np.ndarray):
        super().__init__(models, paths)
        self.basis = _ring_basis(models[0].theta)
        # generators: per station its centre, a·e1 and b·e2 (the last two scale with λ on the
        # belly), then the two poles
        n_st, m = self.n_stations, self.layout.m
        coefficients = np.zeros((self.layout.n_vertices, 3 * n_st + 2))
        coefficients[0, 3 * n_st] = coefficients[-1, 3 * n_st + 1] = 1.0
        rings = coefficients[1:-1].reshape(n_st, m, -1)
        for j in range(n_st):
            rings[j, :, 3 * j: 3 * j + 3] = self.basis
        power = np.zeros(3 * n_st + 2, dtype=int)
        power[:3 * n_st] = np.outer(self.belly, [0, 1, 1]).ravel()
        # a mirrored muscle splits its quads along the other diagonal: other face pairs
        self.volume_forms = []
        for mirrored in (False, True):
            members = [i for i, mod in enumerate(models) if mod.spec.mirrored == mirrored]
            if members:
                self.volume_forms.append((GeneratedVolume(
                    coefficients, models[members[0]].quads, power), np.array(members)))

    def build(self, st: Stations, rot: np.ndarray, k: np.ndarray,
              out: GroupMeshes) -> np.ndarray | None:
        p, j = self.paths[:, 0], self.n_stations
        fixed, offsets = _ring_terms(st.points[p, :j], st.axis_a[p, :j], st.axis_b[p, :j],
                                     self.belly_weight)
        start, rings, end = self.layout.parts(out.fixed)
        o_start, o_rings, o_end = self.layout.parts(out.offsets)
        np.matmul(self.basis, fixed, out=rings)
        np.matmul(self.basis[:, 1:], offsets, out=o_rings)
        start[...], end[...] = st.samples[p, 0], st.samples[p, -1]
        o_start[...] = o_end[...] = 0.0
        # (mode "clip": with "raise" np.take buffers its output)
        np.take(st.tangent[p, :j], self.vertex_station, axis=1, out=out.fibre, mode="clip")
        return None

    def volume_cubics(self, st: Stations, origin: np.ndarray) -> np.ndarray:
        p, j = self.paths[:, 0], self.n_stations
        sections = np.stack([st.points[p, :j] - origin, st.axis_a[p, :j], st.axis_b[p, :j]],
                            axis=2).reshape(len(p), 3 * j, 3)
        poles = st.samples[p][:, [0, -1]] - origin
        generators = np.concatenate([sections, poles], axis=1)
        out = np.empty((len(p), 4))
        for volume, members in self.volume_forms:
            out[members] = volume(generators[members])
        return out


class _FanGroup(_Group):
    """Fans with the same number of fibres: a sheet spanned by the fibres, thickened along its
    normal; each ring crosses the sheet from the first fibre to the last and back."""

    def __init__(self, models: list[MuscleModel], paths: np.ndarray):
        super().__init__(models, paths)
        theta = models[0].theta
        n_f = paths.shape[1]
        x = (np.cos(theta) + 1.0) * 0.5 * (n_f - 1)
        i0 = np.minimum(x.astype(int), n_f - 2)  # fibre before each ring vertex
        f = x - i0
        # ring vertex m lies between fibres i0 and i0 + 1 of the sheet ...
        across = np.zeros((len(theta), n_f))
        across[np.arange(len(theta)), i0] = 1 - f
        across[np.arange(len(theta)), i0 + 1] = f
        # ... and sin θ of the local thickness off it along the sheet's normal
        thick = across * np.sin(theta)[:, None]
        self.fixed_basis = np.concatenate([across, thick], axis=1)  # (M, 2K)
        self.offset_basis = thick  # (M, K)
        self.sheet_rest_area = np.array([m.sheet_rest_area for m in models])

    def sheet_area(self, st: Stations) -> np.ndarray:
        """Area (G,) of each fan's belly: the quads between neighbouring fibres and belly
        stations."""
        belly = st.points[self.paths][:, :, :self.n_stations][:, :, self.belly]
        a, b = belly[:, :-1, :-1], belly[:, 1:, :-1]
        c, d = belly[:, 1:, 1:], belly[:, :-1, 1:]
        return 0.5 * length3(cross3(c - a, d - b))[..., 0].sum(axis=(1, 2))

    def build(self, st: Stations, rot: np.ndarray, k: np.ndarray,
              out: GroupMeshes) -> np.ndarray | None:
        j = self.n_stations
        pts, tangent = st.points[self.paths, :j], st.tangent[self.paths, :j]  # (G, K, J, 3)
        mid = pts.shape[1] // 2
        width = pts[:, -1] - pts[:, 0]
        centre_t = polyline_tangents(pts[:, mid], tangent[:, mid])
        normal = unit(cross3(centre_t, width))
        # the sheet's thickness takes the area change of its fibre grid (volume = area x
        # thickness); for a fan whose width is held by its attachments this is k²·Lb0/Lb
        area = self.sheet_area(st)
        area_scale = np.where(self.belly, (k * k * self.sheet_rest_area / area)[:, None],
                              (k * k)[:, None])
        h = self.radii[:, :, 1:2] * self.profile * area_scale[:, None]  # (G, K, J)
        thick = h.transpose(0, 2, 1)[..., None] * normal[:, :, None]  # (G, J, K, 3)
        sheet = pts.transpose(0, 2, 1, 3)
        start, rings, end = self.layout.parts(out.fixed)
        o_start, o_rings, o_end = self.layout.parts(out.offsets)
        belly = self.belly_weight[:, :, None]
        np.matmul(self.fixed_basis, np.concatenate([sheet, thick * (1.0 - belly)], axis=2),
                  out=rings)
        np.matmul(self.offset_basis, thick * belly, out=o_rings)
        ends = st.samples[self.paths[:, mid]]
        start[...], end[...] = ends[:, 0], ends[:, -1]
        o_start[...] = o_end[...] = 0.0
        np.take(centre_t, self.vertex_station, axis=1, out=out.fibre, mode="clip")
        return k * np.sqrt(self.sheet_rest_area / area)


class _BranchGroup(_Group):
    """Multi-headed muscles with the same heads and split station: one tube per head up to
    the split, then the common belly of the heads' combined section, about their weighted
    centreline."""

    def __init__(self, models: list[MuscleModel], paths: np.ndarray):
        super().__init__(models, paths)
        self.split = models[0].split
        self.normal = np.stack([m.spec.normal for m in models])
        self.normal_nodes = np.array([m.spec.normal_nodes for m in models])
        self.weight = (self.radii[:, :, 0] * self.radii[:, :, 1])[:, :, None, None]
        self.tendon_radius = np.array([m.spec.tendon_radius for m in models])
        self.aspect = np.array([m.spec.aspect for m in models])[:, None]
        self.common_tendon = ~self.belly[self.split:]
        self.head_basis = _ring_basis(np.stack([np.stack(m.head_theta) for m in models]))[
            :, :, None]  # (G, H, 1, head_m, 3)
        self.common_basis = _ring_basis(np.stack([m.common_theta for m in models]))[:, None]
        lay: BranchLayout = self.layout
        # seam spoke i of head h runs from the split ring's centre a fraction (i + 1)/(s + 1)
        # towards the ring's vertex h·m: [cos, sin] weights (G, n, s, 2) of its section axes
        frac = (np.arange(lay.s) + 1) / (lay.s + 1)
        tips = self.common_basis[:, 0, lay.m * np.arange(lay.n), 1:]  # (G, n, 2)
        self.spoke_basis = frac[:, None] * tips[:, :, None]
        # fibre directions: row of each vertex in [head tangents (H·J); common tangents]
        n_st, st = self.n_stations, self.vertex_station
        index = lay.n * n_st + st - self.split
        for h in range(lay.n):
            block = slice(lay.head_pole(h), lay.head_pole(h) + 1 + lay.head_rings * lay.head_m)
            index[block] = h * n_st + st[block]
        self.fibre_index = index

    def common_frame(self, st: Stations, rot: np.ndarray):
        """Centreline (G, Jc, 3) of the common belly (the heads' stations weighted by their
        section), its unit tangents and section axes e1, e2."""
        c = slice(self.split, self.n_stations)
        first = self.paths[:, 0]
        centre = (st.points[self.paths, c] * self.weight).sum(1) / self.weight.sum(1)
        tangent = polyline_tangents(centre, st.tangent[first, c])
        n_o = np.einsum("gij,gj->gi", rot[self.normal_nodes[:, 0]], self.normal)
        n_i = np.einsum("gij,gj->gi", rot[self.normal_nodes[:, 1]], self.normal)
        e1, e2 = frame_vectors(n_o[:, None], n_i[:, None], tangent, st.u[first, c])
        return centre, tangent, e1, e2

    def build(self, st: Stations, rot: np.ndarray, k: np.ndarray,
              out: GroupMeshes) -> np.ndarray | None:
        sp, j, paths = self.split, self.n_stations, self.paths
        poles, head_rings, common, seam, end = self.layout.parts(out.fixed)
        o_poles, o_head_rings, o_common, o_seam, o_end = self.layout.parts(out.offsets)
        fixed, offsets = _ring_terms(st.points[paths, :sp], st.axis_a[paths, :sp],
                                     st.axis_b[paths, :sp], self.belly_weight[:sp])
        np.matmul(self.head_basis, fixed, out=head_rings)
        np.matmul(self.head_basis[..., 1:], offsets, out=o_head_rings)
        # the common belly: the heads' sections added up, as an ellipse of the given aspect
        centre, common_t, e1, e2 = self.common_frame(st, rot)
        g = self.profile[:, :, sp:] * st.section[paths, sp:j]
        area = np.sum(np.pi * self.radii[:, :, :1] * self.radii[:, :, 1:] * g ** 2, axis=1)
        area = np.where(self.common_tendon, (np.pi * (k * self.tendon_radius) ** 2)[:, None],
                        area)
        a = np.sqrt(area / np.pi * self.aspect)
        b = np.sqrt(area / np.pi / self.aspect)
        fixed, offsets = _ring_terms(centre, a[..., None] * e1, b[..., None] * e2,
                                     self.belly_weight[sp:])
        np.matmul(self.common_basis, fixed, out=common)
        np.matmul(self.common_basis[..., 1:], offsets, out=o_common)
        # the seam lies on the split ring (a belly station): its centre, then the spokes
        seam[...] = centre[:, :1]
        o_seam[:, 0] = 0.0
        o_seam[:, 1:] = (self.spoke_basis @ offsets[:, :1]).reshape(len(paths), -1, 3)
        poles[...], end[...] = st.samples[paths, 0], st.samples[paths[:, 0], -1]
        o_poles[...] = o_end[...] = 0.0
        table = np.concatenate([st.tangent[paths, :j].reshape(len(paths), -1, 3), common_t],
                               axis=1)
        np.take(table, self.fibre_index, axis=1, out=out.fibre, mode="clip")
        return None


def _group_key(model: MuscleModel) -> tuple:
    """Muscles with equal keys share a topology and are evaluated together."""
    return (model.shape, len(model.paths), getattr(model, "split", None))


def _solve_lambda2(coeffs: Sequence[float], target: float) -> float:
    """The section scale² λ² at which the volume c0 + c1·λ + c2·λ² + c3·λ³ reaches ``target``.

    Brackets the root in λ² (the volume grows monotonically with the section size), then
    regula falsi with the Illinois modification; usually 1-2 evaluations. Returns 1 when the
    volume at λ = 1 is already within :data:`TOLERANCE`."""
    c0, c1, c2, c3 = coeffs

    def volume(lam2: float) -> float:
        lam = math.sqrt(lam2)
        return c0 + lam * (c1 + lam * (c2 + lam * c3))

    lo, v_lo = 1.0, c0 + c1 + c2 + c3
    if abs(v_lo / target - 1.0) < TOLERANCE:
        return 1.0
    step = target / v_lo if v_lo > 0 else 4.0
    hi = min(max(step, 1.0 / 64.0), 64.0)
    v_hi = volume(hi)
    while (v_hi - target) * (v_lo - target) > 0 and LAMBDA2_RANGE[0] < hi < LAMBDA2_RANGE[1]:
        lo, v_lo = hi, v_hi
        hi = min(max(hi * (4.0 if v_hi < target else 0.25), LAMBDA2_RANGE[0]), LAMBDA2_RANGE[1])
        v_hi = volume(hi)
    lam2, side = hi, 0
    for _ in range(40):
        if abs(v_hi / target - 1.0) < TOLERANCE or (v_hi - target) * (v_lo - target) > 0:
            lam2 = hi
            break
        lam2 = hi - (v_hi - target) * (hi - lo) / (v_hi - v_lo)
        v = volume(lam2)
        if abs(v / target - 1.0) < TOLERANCE:
            break
        if (v - target) * (v_hi - target) < 0:
            lo, v_lo = hi, v_hi
            side = 0
        elif side == 1:
            v_lo = target + (v_lo - target) / 2.0
        else:
            side = 1
        hi, v_hi = lam2, v
    return lam2


@dataclass(frozen=True)
class _Block:
    """One group's share of the system: its muscles and vertices, in system order."""

    group: _Group
    muscles: slice
    vertices: slice

    def view(self, array: np.ndarray) -> np.ndarray:
        """The group's vertices of ``array`` (N, 3) as (G, V, 3)."""
        return array[self.vertices].reshape(len(self.group.models), -1, 3)


class MuscleSystem:
    """Several compiled muscles evaluated together, one frame at a time.

    Per frame: the paths and stations of every muscle at once, then the rings of each group of
    muscles with equal topology (written straight into one vertex array), then one volume
    correction for all meshes. The system keeps scratch arrays between frames (fresh large
    arrays cost a page fault per 4 KiB), so calls to :meth:`evaluate` are serialised.

    Parameters
    ----------
    models
        The muscles (distinct names); :meth:`evaluate` returns their states in this order.
    """

    def __init__(self, models: Sequence[MuscleModel]):
        self.models = list(models)
        if len({m.name for m in self.models}) != len(self.models):
            raise ValueError("muscle names in a system must be distinct")
        members: dict[tuple, list[MuscleModel]] = {}
        for m in self.models:
            members.setdefault(_group_key(m), []).append(m)
        # system order: the muscles group by group; every per-muscle array below follows it
        ordered = self._ordered = [m for group in members.values() for m in group]
        n_paths = np.array([len(m.paths) for m in ordered])
        first_path = np.concatenate([[0], np.cumsum(n_paths)[:-1]])
        self.vertex_start = np.concatenate([[0], np.cumsum([m.layout.n_vertices
                                                            for m in ordered])])
        self.blocks: list[_Block] = []
        start = 0
        for key, group in members.items():
            stop = start + len(group)
            rows = first_path[start:stop, None] + np.arange(key[1])
            kind = {"fusiform": _TubeGroup, "fan": _FanGroup}.get(key[0], _BranchGroup)
            self.blocks.append(_Block(kind(group, rows), slice(start, stop),
                                      slice(self.vertex_start[start], self.vertex_start[stop])))
            start = stop
        self.groups = [b.group for b in self.blocks]
        # all paths of all muscles, stations padded to the longest muscle
        self.muscle_of_path = np.repeat(np.arange(len(ordered)), n_paths)
        self.bundle = PathBundle.stack([p for m in ordered for p in m.paths])
        j_max = max(len(m.kind) for m in ordered)

        def per_path(rows: list[np.ndarray], **pad) -> np.ndarray:
            return np.stack([np.pad(r, (0, j_max - len(r)), **pad) for r in rows])

        kind = per_path([m.kind for m in ordered for _ in m.paths], constant_values=2)
        self.origin_station, self.belly_station = kind == 0, kind == 1
        self.param = per_path([m.param for m in ordered for _ in m.paths], mode="edge")
        self.profile = per_path([p for m in ordered for p in m.profile], mode="edge")
        self.radii = np.concatenate([m.radii for m in ordered])
        self.normal = np.stack([m.spec.normal for m in ordered for _ in m.paths])
        self.normal_nodes = np.array([m.spec.normal_nodes for m in ordered for _ in m.paths])
        self.tendon_o = np.concatenate([m.tendon_o for m in ordered])
        self.tendon_i = np.concatenate([m.tendon_i for m in ordered])
        self.belly_rest = np.concatenate([m.belly_rest for m in ordered])
        self.min_belly = MIN_BELLY * self.belly_rest
        self.main_path = first_path + [m.main for m in ordered]  # the path each reports
        self.heads = [[(n, int(first_path[i]) + h) for h, n in enumerate(m.head_names)]
                      if m.multi_headed else [] for i, m in enumerate(ordered)]
        # all meshes, concatenated in system order
        n = int(self.vertex_start[-1])
        self.tendon_attribute = np.concatenate([m.tendon_attribute for m in ordered])
        self.rest_volume = np.array([m.rest_volume for m in ordered])
        # the volumes of muscles whose group does not give them, from the meshes' faces
        self.by_faces = np.array([i for b in self.blocks if not b.group.own_volumes
                                  for i in range(b.muscles.start, b.muscles.stop)], dtype=int)
        quads = [ordered[i].quads + self.vertex_start[i] for i in self.by_faces]
        self.volumes = VolumeCubics(np.concatenate(quads) if quads else np.zeros((0, 4), int),
                                    np.cumsum([0] + [len(q) for q in quads[:-1]]), n)
        self._fixed, self._offsets = np.empty((n, 3)), np.empty((n, 3))
        self._lock = threading.Lock()

    def stations(self, rotations: np.ndarray, translations: np.ndarray,
                 k: np.ndarray) -> Stations:
        """Paths and stations of every path for one frame; ``k`` (P,) per path."""
        samples = self.bundle.sample(rotations, translations)
        cum = arclength(samples)
        length = cum[:, -1]
        belly = np.maximum(length - self.tendon_o - self.tendon_i, self.min_belly)
        param = self.param
        s = np.where(self.origin_station, param * self.tendon_o[:, None],
                     np.where(self.belly_station, self.tendon_o[:, None] + param * belly[:, None],
                              (length - self.tendon_i)[:, None] + param * self.tendon_i[:, None]))
        points, tangent = points_at(samples, cum, s)
        u = s / length[:, None]
        scale = k * np.sqrt(self.belly_rest / belly)  # the paper's r' = k r sqrt(|a|/|b|)
        section = np.where(self.belly_station, scale[:, None], k[:, None])
        n_o = np.einsum("pij,pj->pi", rotations[self.normal_nodes[:, 0]], self.normal)
        n_i = np.einsum("pij,pj->pi", rotations[self.normal_nodes[:, 1]], self.normal)
        e1, e2 = frame_vectors(n_o[:, None], n_i[:, None], tangent, u)
        g = self.profile * section
        return Stations(samples, length, belly, scale, section, points, tangent, u,
                        (self.radii[:, :1] * g)[..., None] * e1,
                        (self.radii[:, 1:] * g)[..., None] * e2)

    def evaluate(self, rotations: np.ndarray, translations: np.ndarray,
                 k: Mapping[str, float] | float = 1.0) -> dict[str, MuscleState]:
        """Every muscle for one frame's node transforms (N, 3, 3), (N, 3).

        ``k`` is one thickness factor for all muscles or a mapping muscle name -> k (1 for
        muscles it does not name). Returns muscle name -> state, in the order of ``models``."""
        ordered = self._ordered
        if isinstance(k, Mapping):
            k_muscle = np.array([float(k.get(m.name, 1.0)) for m in ordered])
        else:
            k_muscle = np.full(len(ordered), float(k))
        with self._lock:
            st = self.stations(rotations, translations, k_muscle[self.muscle_of_path])
            radius_scale = st.scale[self.main_path]
            fibre = np.empty_like(self._fixed)
            for b in self.blocks:
                out = GroupMeshes(b.view(self._fixed), b.view(self._offsets), b.view(fibre))
                own = b.group.build(st, rotations, k_muscle[b.muscles], out)
                if own is not None:
                    radius_scale[b.muscles] = own
            vertices, correction = self._restore_volume(st, k_muscle, st.samples[:, 0].mean(0))
        tendon = self.tendon_attribute.copy()
        lengths, bellies, scales = st.length.tolist(), st.belly.tolist(), st.scale.tolist()
        states = {}
        for i, (model, main, k_i, r_i) in enumerate(zip(ordered, self.main_path.tolist(),
                                                        k_muscle.tolist(),
                                                        radius_scale.tolist(), strict=True)):
            v = slice(self.vertex_start[i], self.vertex_start[i + 1])
            states[model.name] = MuscleState(
                name=model.name, shape=model.shape, k=k_i, rest_length=model.main_rest_length,
                length=lengths[main], belly_rest_length=model.main_belly_rest,
                belly_length=bellies[main], radius_scale=r_i, rest_volume=model.rest_volume,
                volume_correction=correction[i],
                mesh=Mesh(vertices[v], model.faces, {"tendon": tendon[v], "fibre": fibre[v]}),
                heads={n: {"length": lengths[p], "belly_length": bellies[p],
                           "radius_scale": scales[p]} for n, p in self.heads[i]})
        return {m.name: states[m.name] for m in self.models}

    def _restore_volume(self, st: Stations, k: np.ndarray,
                        origin: np.ndarray) -> tuple[np.ndarray, list[float]]:
        """The vertices ``fixed + λ·offsets`` (N, 3) of the meshes just built, with each
        mesh's λ making its volume exactly k² times its rest volume; returns the vertices and
        the factors λ.

        The formula keeps volume for sections perpendicular to a gently curving path; where the
        path bends sharply round a joint the sections crowd on the inside of the bend and the
        swept mesh loses a little volume (at 140° elbow flexion about 5 %). λ scales the belly
        sections about their centres (reported as ``volume_correction``, 1 for a straight
        path) and gives it back. The volume is a cubic in λ, from the meshes' faces
        (:class:`muscletrace.mesh.VolumeCubics`) or from the generators of a group's meshes
        (:meth:`_Group.volume_cubics`), so one pass serves every iteration of the root finding.
        Muscles without a rest volume yet (while a model is compiled) keep λ = 1. The volumes
        are taken about ``origin``, a point amid the muscles: far from the origin the
        divergence-theorem sum cancels badly."""
        coeffs = np.empty((len(k), 4))
        if len(self.by_faces):
            coeffs[self.by_faces] = self.volumes(self._fixed, self._offsets, origin)
        for b in self.blocks:
            if b.group.own_volumes:
                coeffs[b.muscles] = b.group.volume_cubics(st, origin)
        coeffs = coeffs.tolist()
        target = (k * k * self.rest_volume).tolist()
        lam = [math.sqrt(_solve_lambda2(c, t)) if r > 0 else 1.0
               for c, t, r in zip(coeffs, target, self.rest_volume.tolist(), strict=True)]
        factors = np.array(lam)
        for b in self.blocks:  # scale the offsets in place: one broadcast per group
            b.view(self._offsets)[...] *= factors[b.muscles, None, None]
        return np.add(self._fixed, self._offsets), lam
