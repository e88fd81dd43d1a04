"""Volume-preserving muscle deformation (Imai & Morita §2.3; METHOD.md §1.4, §3): one muscle.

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

A :class:`MuscleModel` is one muscle compiled once per body (topology, stations, rest
measurements). Its per-frame evaluation, together with any other models, is
:class:`muscletrace.muscles.system.MuscleSystem`, which returns a
:class:`~muscletrace.muscles.system.MuscleState` per muscle; evaluating a single model is a
system of one.
"""

from __future__ import annotations

import numpy as np

from ..body.skeleton import Skeleton
from ..mesh import cross3, pair_faces, unit
from .anatomy import MuscleSpec
from .paths import PathBundle, arclength
from .shapes import BranchLayout, TubeLayout
from .system import MuscleState, MuscleSystem

ORIGIN_TAU = np.array([0.4, 0.9])  # stations across the origin tendon (fraction of its length)
INSERTION_TAU = np.array([0.15, 0.5, 0.85])  # ... across the insertion tendon, from the belly
BELLY_RINGS = {"fusiform": 15, "fan": 17, "bicipital": 17, "tricipital": 17}
RING_VERTICES = {"fusiform": 20, "fan": 28}
HEAD_ARC = 10  # common-ring vertices per head of a multi-headed muscle
SEAM = 2  # seam vertices per spoke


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
        self.main = len(self.paths) // 2 if self.shape == "fan" else 0  # the path it reports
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
        self.multi_headed = self.shape in ("bicipital", "tricipital")
        self.sheet_rest_area = 1.0
        self.rest_volume = 0.0  # no volume correction until the rest volume is known
        if self.multi_headed:
            self.split = int(np.flatnonzero((self.kind == 1) & (self.param >= spec.merge))[0])
            self.layout = BranchLayout(len(self.paths), HEAD_ARC, SEAM, self.split,
                                       n_st - self.split, spec.mirrored)
            self._set_start_angle(0.0)
        else:
            self.layout = TubeLayout(n_st, RING_VERTICES[self.shape], spec.mirrored)
            self.theta = 2 * np.pi * np.arange(self.layout.m) / self.layout.m
        self.faces = self.layout.faces()
        self.quads = pair_faces(self.faces)
        self.vertex_station = self.layout.stations()  # station index of every vertex
        self.tendon_attribute = self.tendon_weight[self.vertex_station]
        # rest measurements by the per-frame evaluator itself (a system of this muscle alone):
        # a multi-headed muscle places its split ring, a fan measures its sheet (the stations
        # need neither), then the uncorrected rest mesh gives the rest volume
        if self.multi_headed or self.shape == "fan":
            alone = MuscleSystem([self])
            stations = alone.stations(rot0, trans0, np.ones(len(self.paths)))
            group = alone.groups[0]
            if self.multi_headed:
                centre, _, e1, e2 = group.common_frame(stations, rot0)
                self._set_start_angle(self._start_angle(centre[0, 0], e1[0, 0], e2[0, 0],
                                                        stations.points))
            else:
                self.sheet_rest_area = float(group.sheet_area(stations)[0])
        self.main_rest_length = float(self.rest_length[self.main])
        self.main_belly_rest = float(self.belly_rest[self.main])
        rest_state = MuscleSystem([self]).evaluate(rot0, trans0, 1.0)[self.name]
        self.rest_volume = float(rest_state.volume)
        if self.rest_volume <= 0:
            raise ValueError(f"{self.name}: rest mesh is inside out")
        self._alone: MuscleSystem | None = None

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
        tangent = unit(samples[:, -1] - samples[:, 0]).mean(0)
        if spec.shape == "fan":
            sheet = cross3(tangent, mid[-1] - mid[0])
            return idx if sheet @ spec.normal >= 0 else idx[::-1]
        centre = mid.mean(0)
        e2 = unit(spec.normal - (spec.normal @ tangent) * tangent)
        e1 = cross3(e2, tangent)
        ang = [np.arctan2((m - centre) @ e2, (m - centre) @ e1) for m in mid]
        return list(np.argsort(ang))

    def _start_angle(self, centre: np.ndarray, e1: np.ndarray, e2: np.ndarray,
                     points: np.ndarray) -> float:
        """Split-ring angle of vertex 0, so each head's arc is centred on that head: head h
        (counter-clockwise order) gets the arc centred at ψ0 + 2πh/n, with ψ0 the circular mean
        of the heads' angles less their slots (symmetric, so a mirrored muscle mirrors).

        ``centre``, ``e1``, ``e2`` (3,) are the common belly's first station and section axes at
        rest, ``points`` (n, J, 3) the heads' station points."""
        d = points[:, self.split - 1] - centre
        n = len(self.paths)
        psi = np.arctan2(d @ e2, d @ e1) - 2 * np.pi * np.arange(n) / n
        mean = np.arctan2(np.sin(psi).mean(), np.cos(psi).mean())
        return float(mean - np.pi / n)

    def _set_start_angle(self, angle: float) -> None:
        """Place the split ring's vertex 0 at ``angle`` and the heads' ring angles to match."""
        self.start_angle = angle
        self.head_theta = [self.layout.head_angles(h, angle) for h in range(len(self.paths))]
        self.common_theta = angle + 2 * np.pi * np.arange(
            self.layout.common_m) / self.layout.common_m

    # -- per frame -------------------------------------------------------------------------
    def evaluate(self, rotations: np.ndarray, translations: np.ndarray, k: float) -> MuscleState:
        """The muscle for one frame's node transforms (N, 3, 3), (N, 3) and thickness k."""
        if self._alone is None:
            self._alone = MuscleSystem([self])
        return self._alone.evaluate(rotations, translations, k)[self.name]
