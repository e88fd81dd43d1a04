"""Volume-preserving muscle deformation (Imai & Morita §2.3; METHOD.md §1.4, §3).

Each head (or fan fibre) runs from its origin through bone-fixed via points to the insertion. Its
tendons keep their rest length; the belly takes the whole length change, so with belly length
``Lb`` (rest ``Lb0``) the section radii become ``r' = k·r·sqrt(Lb0 / Lb)`` and the belly volume is
k² times its rest volume. A fan (triangular muscle) is a sheet whose width is held by its broad
attachments, so its thickness takes the change of the sheet's belly area A: thickness scales by
``k²·A0/A`` and the reported radius scale is ``k·sqrt(A0/A)``, the geometric mean of its two
section scales; where the width is fixed, A is proportional to the fibre length and this is the
paper's formula again.

Cross-sections are placed at *stations*: two rings across the origin tendon and three across the
insertion tendon at fixed arclength, and the belly rings uniformly in belly fraction v, so the
swept volume scales exactly with the formula above (Pappus' theorem for the swept solid).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..body.skeleton import Skeleton
from ..mesh import Mesh, cross3, signed_volume
from .anatomy import MuscleSpec
from .paths import PathBundle, arclength, points_at
from .shapes import BranchLayout, TubeLayout

ORIGIN_TAU = np.array([0.4, 0.9])  # stations across the origin tendon (fraction of its length)
INSERTION_TAU = np.array([0.15, 0.5, 0.85])  # ... across the insertion tendon, from the belly
BELLY_RINGS = {"fusiform": 15, "fan": 17, "bicipital": 17, "tricipital": 17}
RING_VERTICES = {"fusiform": 20, "fan": 28}
HEAD_ARC = 10  # common-ring vertices per head of a multi-headed muscle
SEAM = 2  # seam vertices per spoke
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


def _normalise(v: np.ndarray) -> np.ndarray:
    return v / np.maximum(np.linalg.norm(v, axis=-1, keepdims=True), 1e-12)


def polyline_tangents(points: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Unit tangents (J, 3) of a polyline of station points by central differences; where the
    polyline is degenerate (coincident points) the ``fallback`` tangent is used."""
    d = np.empty_like(points)
    d[1:-1] = points[2:] - points[:-2]
    d[0] = points[1] - points[0]
    d[-1] = points[-1] - points[-2]
    n = np.linalg.norm(d, axis=-1, keepdims=True)
    return np.where(n > 1e-9, d / np.maximum(n, 1e-12), fallback)


def belly_profile(v: np.ndarray, peak: float, tendon_ratio: float) -> np.ndarray:
    """Relative section radius along the belly: ``tendon_ratio`` at both ends (v = 0, 1), 1 at
    ``peak``, smooth in between."""
    alpha = np.log(0.5) / np.log(np.clip(peak, 0.05, 0.95))
    phi = np.sin(np.pi * np.clip(v, 0.0, 1.0) ** alpha) ** 0.8
    return np.sqrt(tendon_ratio**2 + (1.0 - tendon_ratio**2) * phi)


class MuscleModel:
    """A compiled muscle: topology, stations and rest measurements; evaluates meshes per pose."""

    def __init__(self, spec: MuscleSpec, skeleton: Skeleton):
        self.spec = spec
        self.name = spec.name
        self.shape = spec.shape
        rest = skeleton.forward(skeleton.zero_pose())
        rot0, trans0 = rest.rotations[0], rest.translations[0]
        order = self._head_order(spec, rot0, trans0)
        self.paths = [spec.paths[i] for i in order]
        self.radii = spec.radii[order]
        self.head_names = [spec.head_names[i] for i in order]
        self.bundle = PathBundle.stack(self.paths)
        samples = self.bundle.sample(rot0, trans0)
        self.rest_length = arclength(samples)[:, -1]
        tendon = spec.tendon[order]
        self.tendon_o = tendon[:, 0] * self.rest_length
        self.tendon_i = tendon[:, 1] * self.rest_length
        self.belly_rest = self.rest_length - self.tendon_o - self.tendon_i
        if np.any(self.belly_rest <= 0):
            raise ValueError(f"{self.name}: tendons longer than the muscle")
        n_b = BELLY_RINGS[self.shape]
        self.kind = np.concatenate([np.zeros(len(ORIGIN_TAU)), np.ones(n_b),
                                    np.full(len(INSERTION_TAU), 2)]).astype(int)
        self.param = np.concatenate([ORIGIN_TAU, np.linspace(0.0, 1.0, n_b), INSERTION_TAU])
        n_st = len(self.kind)
        if self.shape == "fan":
            self.thick_ratio = spec.tendon_radius / self.radii[:, 1]
        else:
            self.thick_ratio = spec.tendon_radius / np.sqrt(self.radii[:, 0] * self.radii[:, 1])
        self.profile = np.stack([belly_profile(self.param, spec.peak, r)
                                 for r in self.thick_ratio])  # (P, J)
        self.profile[:, self.kind != 1] = self.thick_ratio[:, None]
        self.tendon_weight = np.clip((self.thick_ratio[:, None] + 0.3 - self.profile) / 0.3,
                                     0.0, 1.0)[0]
        self.tendon_weight[self.kind != 1] = 1.0
        if self.shape in ("fusiform", "fan"):
            self.layout = TubeLayout(n_st, RING_VERTICES[self.shape], spec.mirrored)
            self.theta = 2 * np.pi * np.arange(self.layout.m) / self.layout.m
        else:
            self.split = int(np.flatnonzero((self.kind == 1) & (self.param >= spec.merge))[0])
            self.layout = BranchLayout(len(self.paths), HEAD_ARC, SEAM, self.split,
                                       n_st - self.split, spec.mirrored)
            self.start_angle = self._start_angle(rot0, trans0)
            self.head_theta = [self.layout.head_angles(h, self.start_angle)
                               for h in range(len(self.paths))]
            self.common_theta = self.start_angle + 2 * np.pi * np.arange(
                self.layout.common_m) / self.layout.common_m
        if self.shape == "fan":
            self.sheet_rest_area = 1.0
            self.sheet_rest_area = self._sheet_area(self._stations(rot0, trans0, 1.0)["points"])
        self.faces = self.layout.faces()
        self._belly_vertex = self.kind[self._station_of_vertex()] == 1
        self.rest_volume = 0.0
        mesh, _ = self._build(rot0, trans0, 1.0)
        self.rest_volume = signed_volume(mesh.vertices, self.faces)
        if self.rest_volume <= 0:
            raise ValueError(f"{self.name}: rest mesh is inside out")

    # -- compile-time helpers --------------------------------------------------------------
    def _head_order(self, spec: MuscleSpec, rot0, trans0) -> list[int]:
        """Fans: fibres ordered so the sheet's normal faces ``spec.normal``. Multi-headed:
        heads sorted counter-clockwise about the common belly. Fusiform: as given."""
        idx = list(range(len(spec.paths)))
        if spec.shape == "fusiform":
            return idx
        bundle = PathBundle.stack(list(spec.paths))
        samples = bundle.sample(rot0, trans0)
        mid = samples[:, samples.shape[1] // 2]
        tangent = _normalise(samples[:, -1] - samples[:, 0]).mean(0)
        if spec.shape == "fan":
            sheet = cross3(tangent, mid[-1] - mid[0])
            return idx if sheet @ spec.normal >= 0 else idx[::-1]
        centre = mid.mean(0)
        e2 = _normalise(spec.normal - (spec.normal @ tangent) * tangent)
        e1 = cross3(e2, tangent)
        ang = [np.arctan2((m - centre) @ e2, (m - centre) @ e1) for m in mid]
        return list(np.argsort(ang))

    def _start_angle(self, rot0, trans0) -> float:
        """Split-ring angle of vertex 0, so each head's arc is centred on that head: head h
        (counter-clockwise order) gets the arc centred at ψ0 + 2πh/n, with ψ0 the circular mean
        of the heads' angles less their slots (symmetric, so a mirrored muscle mirrors)."""
        geo = self._stations(rot0, trans0, 1.0)
        j = self.split
        centre = geo["common_centre"][0]
        e1, e2 = geo["common_e1"][0], geo["common_e2"][0]
        d = geo["points"][:, j - 1] - centre
        n = len(self.paths)
        psi = np.arctan2(d @ e2, d @ e1) - 2 * np.pi * np.arange(n) / n
        mean = np.arctan2(np.sin(psi).mean(), np.cos(psi).mean())
        return float(mean - np.pi / n)

    # -- per frame -------------------------------------------------------------------------
    def _frame_vectors(self, rot, tangent, u):
        n_o = rot[self.spec.normal_nodes[0]] @ self.spec.normal
        n_i = rot[self.spec.normal_nodes[1]] @ self.spec.normal
        n = _normalise((1.0 - u)[..., None] * n_o + u[..., None] * n_i)
        e2 = _normalise(n - np.sum(n * tangent, -1, keepdims=True) * tangent)
        return cross3(e2, tangent), e2

    def _stations(self, rot, trans, k):
        samples = self.bundle.sample(rot, trans)
        cum = arclength(samples)
        length = cum[:, -1]
        belly = np.maximum(length - self.tendon_o - self.tendon_i, MIN_BELLY * self.belly_rest)
        kind, param = self.kind[None], self.param[None]
        s = np.where(kind == 0, param * self.tendon_o[:, None],
                     np.where(kind == 1, self.tendon_o[:, None] + param * belly[:, None],
                              (length - self.tendon_i)[:, None] + param * self.tendon_i[:, None]))
        points, tangent = points_at(samples, cum, s)
        scale = k * np.sqrt(self.belly_rest / belly)  # the paper's r' = k r sqrt(|a|/|b|)
        geo = {"samples": samples, "length": length, "belly": belly, "s": s, "points": points,
               "tangent": tangent, "scale": scale, "u": s / length[:, None]}
        if self.shape in ("bicipital", "tricipital"):
            w = (self.radii[:, 0] * self.radii[:, 1])[:, None, None]
            c = slice(self.split, None)
            geo["common_centre"] = (points[:, c] * w).sum(0) / w.sum()
            geo["common_tangent"] = polyline_tangents(geo["common_centre"], tangent[0, c])
            e1, e2 = self._frame_vectors(rot, geo["common_tangent"], geo["u"][0, c])
            geo["common_e1"], geo["common_e2"] = e1, e2
        return geo

    def _build(self, rot, trans, k):
        geo = self._stations(rot, trans, k)
        if self.shape == "fusiform":
            verts, centres = self._tube(geo, k, rot)
        elif self.shape == "fan":
            verts, centres = self._fan(geo, k)
        else:
            verts, centres = self._branch(geo, k, rot)
        geo["correction"] = 1.0
        if self.rest_volume > 0:
            verts, geo["correction"] = self._restore_volume(verts, centres, k * k
                                                            * self.rest_volume)
        attrs = {"tendon": self._tendon_attribute(len(verts)),
                 "fibre": self._fibre_attribute(geo, len(verts))}
        return Mesh(verts, self.faces, attrs), geo

    def _restore_volume(self, verts, centres, target):
        """Scale the belly sections about their centres by the factor λ that makes the mesh
        volume exactly ``target``.

        The formula keeps volume for sections perpendicular to a gently curving path; where the
        path bends sharply round a joint the sections crowd on the inside of the bend and the
        swept mesh loses a little volume (at 140° elbow flexion about 5 %). λ (reported as
        ``volume_correction``, 1 for a straight path) gives it back. Secant iterations on
        V(λ), which is close to a + b·λ² because section area grows with λ²."""
        belly = self._belly_vertex
        offsets = np.where(belly[:, None], verts - centres, 0.0)
        fixed = np.where(belly[:, None], centres, verts)
        def volume(lam2: float) -> float:
            return signed_volume(fixed + np.sqrt(lam2) * offsets, self.faces)

        # bracket the root in λ² (the volume grows monotonically with the section size), then
        # regula falsi with the Illinois modification; usually 1-2 evaluations
        lo, v_lo = 1.0, signed_volume(verts, self.faces)
        if abs(v_lo / target - 1.0) < TOLERANCE:
            return verts, 1.0
        step = target / v_lo if v_lo > 0 else 4.0
        hi = float(np.clip(step, 1.0 / 64.0, 64.0))
        v_hi = volume(hi)
        while (v_hi - target) * (v_lo - target) > 0 and LAMBDA2_RANGE[0] < hi < LAMBDA2_RANGE[1]:
            lo, v_lo = hi, v_hi
            hi = float(np.clip(hi * (4.0 if v_hi < target else 0.25), *LAMBDA2_RANGE))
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
        lam1 = float(np.sqrt(lam2))
        return fixed + lam1 * offsets, lam1

    def _section_scale(self, geo, k):
        """(P, J) multiplier of the rest section radii: k·sqrt(Lb0/Lb) in the belly, k in the
        tendons."""
        return np.where(self.kind[None] == 1, geo["scale"][:, None], k)

    def _ellipse(self, centre, tangent, e1, e2, a, b, theta):
        """Rings (J, M, 3) of semi-axes a, b (J,) at angles theta (M,)."""
        return (centre[:, None] + a[:, None, None] * np.cos(theta)[None, :, None] * e1[:, None]
                + b[:, None, None] * np.sin(theta)[None, :, None] * e2[:, None])

    def _tube(self, geo, k, rot):
        e1, e2 = self._frame_vectors(rot, geo["tangent"][0], geo["u"][0])
        g = self.profile[0] * self._section_scale(geo, k)[0]
        centre = geo["points"][0]
        rings = self._ellipse(centre, geo["tangent"][0], e1, e2,
                              self.radii[0, 0] * g, self.radii[0, 1] * g, self.theta)
        centres = np.broadcast_to(centre[:, None], rings.shape)
        ends = geo["samples"][0, [0, -1]]
        verts = np.concatenate([ends[:1], rings.reshape(-1, 3), ends[1:]])
        return verts, np.concatenate([ends[:1], centres.reshape(-1, 3), ends[1:]])

    def _fan(self, geo, k):
        pts = geo["points"]  # (K, J, 3)
        n_f = pts.shape[0]
        width = pts[-1] - pts[0]
        centre_t = polyline_tangents(pts[n_f // 2], geo["tangent"][n_f // 2])
        geo["fan_tangent"] = centre_t
        normal = _normalise(cross3(centre_t, width))
        w = np.cos(self.theta)
        x = (w + 1.0) * 0.5 * (n_f - 1)
        i0 = np.minimum(x.astype(int), n_f - 2)
        f = (x - i0)[None, :, None]
        sheet = (1 - f) * pts[i0].transpose(1, 0, 2) + f * pts[i0 + 1].transpose(1, 0, 2)
        # the sheet's thickness takes the area change of its fibre grid (volume = area x
        # thickness); for a fan whose width is held by its attachments this is k²·Lb0/Lb
        area = self._sheet_area(pts)
        area_scale = np.where(self.kind[None] == 1, k * k * self.sheet_rest_area / area, k * k)
        geo["sheet_scale"] = float(k * np.sqrt(self.sheet_rest_area / area))
        h = self.radii[:, 1:2] * self.profile * area_scale  # (K, J)
        h_ring = (1 - f[..., 0]) * h[i0].T + f[..., 0] * h[i0 + 1].T  # (J, M)
        rings = sheet + normal[:, None] * (h_ring * np.sin(self.theta)[None])[..., None]
        mid = n_f // 2
        ends = geo["samples"][mid, [0, -1]]
        verts = np.concatenate([ends[:1], rings.reshape(-1, 3), ends[1:]])
        return verts, np.concatenate([ends[:1], sheet.reshape(-1, 3), ends[1:]])

    def _sheet_area(self, pts: np.ndarray) -> float:
        """Area of a fan's belly: the quads between neighbouring fibres and belly stations."""
        belly = pts[:, self.kind == 1]
        a, b = belly[:-1, :-1], belly[1:, :-1]
        c, d = belly[1:, 1:], belly[:-1, 1:]
        return float(0.5 * np.linalg.norm(cross3(c - a, d - b), axis=-1).sum())

    def _branch(self, geo, k, rot):
        lay: BranchLayout = self.layout
        verts = np.empty((lay.n_vertices, 3))
        centres = np.empty((lay.n_vertices, 3))
        scale = self._section_scale(geo, k)
        g = self.profile * scale  # (H, J)
        for h in range(lay.n):
            sl = slice(0, self.split)
            e1, e2 = self._frame_vectors(rot, geo["tangent"][h, sl], geo["u"][h, sl])
            rings = self._ellipse(geo["points"][h, sl], geo["tangent"][h, sl], e1, e2,
                                  self.radii[h, 0] * g[h, sl], self.radii[h, 1] * g[h, sl],
                                  self.head_theta[h])
            pole = lay.head_pole(h)
            verts[pole] = centres[pole] = geo["samples"][h, 0]
            block = slice(pole + 1, pole + 1 + rings.size // 3)
            verts[block] = rings.reshape(-1, 3)
            centres[block] = np.repeat(geo["points"][h, sl], rings.shape[1], axis=0)
        c = slice(self.split, None)
        area = np.sum(np.pi * self.radii[:, :1] * self.radii[:, 1:] * g[:, c] ** 2, axis=0)
        tendon = self.kind[c] != 1
        area[tendon] = np.pi * (k * self.spec.tendon_radius) ** 2
        a = np.sqrt(area / np.pi * self.spec.aspect)
        b = np.sqrt(area / np.pi / self.spec.aspect)
        rings = self._ellipse(geo["common_centre"], geo["common_tangent"], geo["common_e1"],
                              geo["common_e2"], a, b, self.common_theta)
        block = slice(lay.common_start, lay.common_start + rings.size // 3)
        verts[block] = rings.reshape(-1, 3)
        centres[block] = np.repeat(geo["common_centre"], rings.shape[1], axis=0)
        centre = geo["common_centre"][0]
        verts[lay.seam_centre] = centres[lay.seam_centre] = centre
        frac = (np.arange(lay.s) + 1) / (lay.s + 1)
        for h in range(lay.n):
            tip = rings[0, h * lay.m]
            verts[lay.spoke(h)] = centre + frac[:, None] * (tip - centre)
            centres[lay.spoke(h)] = centre
        verts[lay.end_pole] = centres[lay.end_pole] = geo["samples"][0, -1]
        return verts, centres

    def _station_of_vertex(self) -> np.ndarray:
        """Station index of every vertex (poles: first/last station), computed once."""
        if getattr(self, "_vertex_station", None) is None:
            lay = self.layout
            st = np.zeros(lay.n_vertices, dtype=int)
            if isinstance(lay, TubeLayout):
                st[1:-1] = np.repeat(np.arange(lay.rings), lay.m)
                st[-1] = lay.rings - 1
            else:
                for h in range(lay.n):
                    st[lay.head_pole(h) + 1: lay.head_pole(h) + 1 + lay.head_rings * lay.head_m] = \
                        np.repeat(np.arange(lay.head_rings), lay.head_m)
                cs = lay.common_start
                st[cs: cs + lay.common_rings * lay.common_m] = self.split + np.repeat(
                    np.arange(lay.common_rings), lay.common_m)
                st[lay.seam_centre: lay.end_pole] = self.split
                st[lay.end_pole] = len(self.kind) - 1
            self._vertex_station = st
        return self._vertex_station

    def _tendon_attribute(self, n: int) -> np.ndarray:
        return self.tendon_weight[self._station_of_vertex()]

    def _fibre_attribute(self, geo, n: int) -> np.ndarray:
        """Fibre direction per vertex: the tangent of the centreline its ring belongs to."""
        st = self._station_of_vertex()
        if self.shape == "fusiform":
            return geo["tangent"][0][st]
        if self.shape == "fan":
            return geo["fan_tangent"][st]
        out = np.empty((n, 3))
        lay: BranchLayout = self.layout
        for h in range(lay.n):
            block = slice(lay.head_pole(h), lay.head_pole(h) + 1 + lay.head_rings * lay.head_m)
            out[block] = geo["tangent"][h][st[block]]
        block = slice(lay.common_start, n)
        out[block] = geo["common_tangent"][st[block] - self.split]
        return out

    def evaluate(self, rotations: np.ndarray, translations: np.ndarray, k: float) -> MuscleState:
        """The muscle for one frame's node transforms (N, 3, 3), (N, 3) and thickness k."""
        mesh, geo = self._build(rotations, translations, k)
        main = len(self.paths) // 2 if self.shape == "fan" else 0
        scale = geo.get("sheet_scale", float(geo["scale"][main]))
        heads = {}
        if self.shape in ("bicipital", "tricipital"):
            heads = {n: {"length": float(geo["length"][i]), "belly_length": float(geo["belly"][i]),
                         "radius_scale": float(geo["scale"][i])}
                     for i, n in enumerate(self.head_names)}
        return MuscleState(
            name=self.name, shape=self.shape, k=float(k),
            rest_length=float(self.rest_length[main]), length=float(geo["length"][main]),
            belly_rest_length=float(self.belly_rest[main]),
            belly_length=float(geo["belly"][main]), radius_scale=scale,
            rest_volume=float(self.rest_volume), volume_correction=float(geo["correction"]),
            mesh=mesh, heads=heads)
