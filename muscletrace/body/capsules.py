"""Collision capsules of the body: segments with a radius that ride on skeleton nodes.

A coarse, fast stand-in for the body's volume (torso, head, upper arms, forearms, hands, thighs,
shanks, feet), read from ``body/data/capsules.yaml`` (right side mirrored to the left). Props
collide against it (:mod:`muscletrace.props.nunchaku`) and tests use it to check that a motion
never passes one limb through another part of the body. Everything is vectorised over frames.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
import yaml

from .skeleton import Pose, Skeleton, default_skeleton, mirror_name, mirror_points


@dataclass(frozen=True)
class Capsules:
    """C capsules: names, node index, end points in node-local coordinates, radii, groups."""

    names: tuple[str, ...]
    nodes: np.ndarray  # (C,) int
    a: np.ndarray  # (C, 3) node-local
    b: np.ndarray  # (C, 3) node-local
    radius: np.ndarray  # (C,)
    groups: tuple[str, ...]
    neighbours: frozenset[frozenset[str]]  # capsule name pairs that meet at a joint

    def index(self, name: str) -> int:
        return self.names.index(name)

    def on_node(self, node: int) -> np.ndarray:
        """Indices of the capsules riding on skeleton node ``node``."""
        return np.flatnonzero(self.nodes == node)

    def world(self, pose: Pose) -> tuple[np.ndarray, np.ndarray]:
        """World end points ``(a, b)``, each (F, C, 3), for the F frames of ``pose``."""
        rot = pose.rotations[:, self.nodes]  # (F, C, 3, 3)
        trans = pose.translations[:, self.nodes]
        a = np.einsum("fcij,cj->fci", rot, self.a) + trans
        b = np.einsum("fcij,cj->fci", rot, self.b) + trans
        return a, b

    def checked_pairs(self) -> np.ndarray:
        """(P, 2) capsule index pairs that must never overlap: capsules of different groups that
        do not meet at a joint (a hand against the torso, one leg against the other, ...)."""
        out = []
        for i in range(len(self.names)):
            for j in range(i + 1, len(self.names)):
                pair = frozenset((self.names[i], self.names[j]))
                if self.groups[i] != self.groups[j] and pair not in self.neighbours:
                    out.append((i, j))
        return np.array(out, dtype=int).reshape(-1, 2)


def segment_closest(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Closest-point parameters (s on p0-p1, t on q0-q1) and distances of segment pairs
    (broadcast over leading axes).

    The clamped closest-point parameters of Ericson, *Real-Time Collision Detection* (2005),
    §5.1.9, vectorised.
    """
    d1, d2, r = p1 - p0, q1 - q0, p0 - q0
    a = np.einsum("...i,...i->...", d1, d1)
    e = np.einsum("...i,...i->...", d2, d2)
    f = np.einsum("...i,...i->...", d2, r)
    c = np.einsum("...i,...i->...", d1, r)
    b = np.einsum("...i,...i->...", d1, d2)
    denom = a * e - b * b
    s = np.where(denom > 1e-12, np.clip((b * f - c * e) / np.maximum(denom, 1e-12), 0, 1), 0.0)
    t = (b * s + f) / np.maximum(e, 1e-12)
    s = np.where(t < 0, np.clip(-c / np.maximum(a, 1e-12), 0, 1), s)
    s = np.where(t > 1, np.clip((b - c) / np.maximum(a, 1e-12), 0, 1), s)
    t = np.clip(t, 0, 1)
    diff = (p0 + s[..., None] * d1) - (q0 + t[..., None] * d2)
    return s, t, np.linalg.norm(diff, axis=-1)


def segment_distance(p0: np.ndarray, p1: np.ndarray, q0: np.ndarray, q1: np.ndarray
                     ) -> np.ndarray:
    """Shortest distance between segments p0-p1 and q0-q1 (broadcast over leading axes)."""
    return segment_closest(p0, p1, q0, q1)[2]


def point_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closest points on segments a-b to points p (broadcast), and their distances."""
    ab = b - a
    t = np.clip(np.einsum("...i,...i->...", p - a, ab)
                / np.maximum(np.einsum("...i,...i->...", ab, ab), 1e-12), 0.0, 1.0)
    q = a + t[..., None] * ab
    return q, np.linalg.norm(p - q, axis=-1)


def load_capsules(data: dict, skeleton: Skeleton) -> Capsules:
    """Capsules from parsed data (see ``capsules.yaml``), right side mirrored."""
    rows = []
    for name, spec in data["capsules"].items():
        rows.append((name, spec))
        if name.endswith("_r"):
            rows.append((mirror_name(name), {
                "node": mirror_name(spec["node"]), "a": mirror_points(spec["a"]).tolist(),
                "b": mirror_points(spec["b"]).tolist(), "radius": spec["radius"],
                "group": mirror_name(spec["group"])}))
    pivots = {n.name: n.pivot for n in skeleton.nodes}
    neighbours = set()
    for ga, gb in data.get("neighbours", []):
        neighbours.add(frozenset((ga, gb)))
        neighbours.add(frozenset((mirror_name(ga), mirror_name(gb))))
    return Capsules(
        names=tuple(n for n, _ in rows),
        nodes=np.array([skeleton.node_index[s["node"]] for _, s in rows]),
        a=np.array([np.subtract(s["a"], pivots[s["node"]]) for _, s in rows]),
        b=np.array([np.subtract(s["b"], pivots[s["node"]]) for _, s in rows]),
        radius=np.array([float(s["radius"]) for _, s in rows]),
        groups=tuple(s["group"] for _, s in rows),
        neighbours=frozenset(neighbours))


@cache
def default_capsules() -> Capsules:
    """The default body's collision capsules."""
    text = resources.files("muscletrace.body").joinpath("data/capsules.yaml").read_text("utf-8")
    return load_capsules(yaml.safe_load(text), default_skeleton())


@cache
def catching_joints() -> tuple[str, ...]:
    """Joints of the default body whose body part (the node the joint moves) carries a collision
    capsule, so it can hold a prop against the body: ``shoulder_r`` (the upper arm), ``knee_l``
    (the shank), ..."""
    skeleton = default_skeleton()
    nodes = set(default_capsules().nodes.tolist())
    return tuple(j for j in skeleton.joint_dofs
                 if j in skeleton.node_index and skeleton.node_index[j] in nodes)


def penetration(capsules: Capsules, pose: Pose, pairs: np.ndarray | None = None) -> np.ndarray:
    """Overlap depth (m, > 0 where two capsules overlap) of each checked pair in every frame:
    (F, P)."""
    pairs = capsules.checked_pairs() if pairs is None else pairs
    a, b = capsules.world(pose)
    i, j = pairs[:, 0], pairs[:, 1]
    dist = segment_distance(a[:, i], b[:, i], a[:, j], b[:, j])
    return capsules.radius[i] + capsules.radius[j] - dist
