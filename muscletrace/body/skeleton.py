"""The kinematic skeleton: joints, degrees of freedom, ranges of motion and forward kinematics.

The data lives in ``body/data/skeleton.yaml`` (right side only; the left is mirrored here). A pose is
a flat vector of *channel* values in :attr:`Skeleton.channels` order, in the units of the motion file
(degrees, metres for the root translation, a 0..1 fraction for the wrists' ``grip``). A DOF of a
node turns by ``scale`` degrees per unit of its channel (1 for angles), so one channel can drive
several nodes: ``grip`` curls every phalanx of a hand. :meth:`Skeleton.forward` turns poses into
world transforms of every node, vectorised over frames and over all nodes of one tree depth at a
time.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
import yaml

MIRROR = np.diag([-1.0, 1.0, 1.0])


def mirror_name(name: str) -> str:
    """``x_r`` <-> ``x_l``; other names unchanged."""
    if name.endswith("_r"):
        return name[:-2] + "_l"
    if name.endswith("_l"):
        return name[:-2] + "_r"
    return name


def mirror_points(points: np.ndarray) -> np.ndarray:
    """Reflect points (..., 3) through the sagittal plane x = 0."""
    out = np.array(points, dtype=float, copy=True)
    out[..., 0] *= -1.0
    return out


@dataclass(frozen=True)
class Channel:
    """One scalar animation channel, e.g. ``elbow_r.flexion`` or ``root.translation`` component 1."""

    joint: str
    dof: str
    component: int | None  # index into a vector DOF (root translation/rotation), else None
    min: float
    max: float
    unit: str  # "deg", "m" or "fraction" (0..1, e.g. the grip)

    @property
    def name(self) -> str:
        if self.component is None:
            return f"{self.joint}.{self.dof}"
        return f"{self.joint}.{self.dof}[{self.component}]"


@dataclass(frozen=True)
class Node:
    """A rigid segment of the kinematic tree, rotating about ``pivot`` (world, zero pose)."""

    name: str
    parent: int  # index, -1 for the root
    pivot: np.ndarray  # (3,)
    dof_channels: tuple[int, ...]  # channel indices, outermost rotation first
    dof_axes: np.ndarray  # (n_dofs, 3) unit axes in the node frame
    depth: int
    dof_scales: tuple[float, ...] = ()  # degrees per channel unit (1 for angle channels)


def _rotation_matrices(axes: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """Rodrigues' formula, batched: axes (..., 3) unit, angles (...) radians -> (..., 3, 3)."""
    c = np.cos(angles)[..., None, None]
    s = np.sin(angles)[..., None, None]
    x, y, z = axes[..., 0], axes[..., 1], axes[..., 2]
    zero = np.zeros_like(x)
    k = np.stack([np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1),
                  np.stack([-y, x, zero], -1)], -2)
    outer = axes[..., :, None] * axes[..., None, :]
    eye = np.broadcast_to(np.eye(3), k.shape)
    return c * eye + s * k + (1.0 - c) * outer


def euler_xyz(angles_deg: np.ndarray) -> np.ndarray:
    """Rotation about world X, then Y, then Z (``Rz @ Ry @ Rx``); angles (..., 3) degrees."""
    a = np.radians(angles_deg)
    eye = np.eye(3)
    rx = _rotation_matrices(np.broadcast_to(eye[0], a.shape), a[..., 0])
    ry = _rotation_matrices(np.broadcast_to(eye[1], a.shape), a[..., 1])
    rz = _rotation_matrices(np.broadcast_to(eye[2], a.shape), a[..., 2])
    return rz @ ry @ rx


@dataclass
class Pose:
    """World transforms of every node for F frames: ``x_world = t[f, n] + R[f, n] @ x_local``."""

    rotations: np.ndarray  # (F, N, 3, 3)
    translations: np.ndarray  # (F, N, 3)

    def transform(self, node: int, points: np.ndarray, frame: int = 0) -> np.ndarray:
        """Bone-local points (..., 3) of ``node`` to world coordinates at ``frame``."""
        return points @ self.rotations[frame, node].T + self.translations[frame, node]


class Skeleton:
    """Nodes, channels and forward kinematics of a body model."""

    def __init__(self, data: dict):
        self.height = float(data["height"])
        self.channels: list[Channel] = []
        for joint, dofs in data["joints"].items():
            for side_joint in _sides(joint):
                for dof, spec in dofs.items():
                    unit = spec.get("unit", "deg")
                    comps = range(3) if joint == "root" else [None]
                    for comp in comps:
                        self.channels.append(Channel(side_joint, dof, comp, float(spec["min"]),
                                                     float(spec["max"]), unit))
        self.channel_index = {c.name: i for i, c in enumerate(self.channels)}
        self.joint_dofs: dict[str, dict[str, Channel]] = {}
        for c in self.channels:
            self.joint_dofs.setdefault(c.joint, {})[c.dof] = c

        raw_nodes: list[dict] = []
        for spec in data["nodes"]:
            raw_nodes.append(spec)
            if spec["name"].endswith("_r"):
                raw_nodes.append(_mirror_node(spec))
        order = {spec["name"]: i for i, spec in enumerate(raw_nodes)}
        self.nodes: list[Node] = []
        for spec in raw_nodes:
            parent = -1 if spec["parent"] is None else order[spec["parent"]]
            if parent >= len(self.nodes):
                raise ValueError(f"node {spec['name']} listed before its parent")
            dofs = spec.get("dofs", [])
            axes = np.array([d["axis"] for d in dofs], dtype=float).reshape(-1, 3)
            axes /= np.maximum(np.linalg.norm(axes, axis=1, keepdims=True), 1e-12)
            self.nodes.append(Node(
                name=spec["name"], parent=parent, pivot=np.array(spec["pivot"], dtype=float),
                dof_channels=tuple(self.channel_index[d["channel"]] for d in dofs),
                dof_axes=axes, depth=0 if parent < 0 else self.nodes[parent].depth + 1,
                dof_scales=tuple(float(d.get("scale", 1.0)) for d in dofs)))
        self.node_index = {n.name: i for i, n in enumerate(self.nodes)}
        # joint name -> node whose origin is the joint centre
        self.joint_node = {j: self.node_index["pelvis" if j == "root" else j]
                           for j in self.joint_dofs}
        self._prepare_levels()

    # -- construction helpers -------------------------------------------------------------
    def _prepare_levels(self) -> None:
        n = len(self.nodes)
        self.pivots = np.stack([nd.pivot for nd in self.nodes])
        self.parents = np.array([nd.parent for nd in self.nodes])
        offsets = self.pivots.copy()
        has_parent = self.parents >= 0
        offsets[has_parent] -= self.pivots[self.parents[has_parent]]
        self.offsets = offsets  # pivot relative to parent pivot
        # up to three DOFs per node, padded with zero-angle slots
        self.max_dofs = max(1, max(len(nd.dof_channels) for nd in self.nodes))
        self.dof_channel = np.full((n, self.max_dofs), -1, dtype=int)
        self.dof_axis = np.tile(np.array([1.0, 0.0, 0.0]), (n, self.max_dofs, 1))
        self.dof_scale = np.ones((n, self.max_dofs))
        for i, nd in enumerate(self.nodes):
            k = len(nd.dof_channels)
            self.dof_channel[i, :k] = nd.dof_channels
            self.dof_axis[i, :k] = nd.dof_axes
            self.dof_scale[i, :k] = nd.dof_scales or 1.0
        depths = np.array([nd.depth for nd in self.nodes])
        self.levels = [np.flatnonzero(depths == d) for d in range(depths.max() + 1)]
        root = self.channel_index
        self.root_translation = [root[f"root.translation[{i}]"] for i in range(3)]
        self.root_rotation = [root[f"root.rotation[{i}]"] for i in range(3)]

    # -- public ---------------------------------------------------------------------------
    @property
    def channel_names(self) -> list[str]:
        return [c.name for c in self.channels]

    def zero_pose(self, frames: int = 1) -> np.ndarray:
        """Channel values of the neutral standing pose, shape (frames, C)."""
        return np.zeros((frames, len(self.channels)))

    def forward(self, values: np.ndarray) -> Pose:
        """World transforms for channel values (F, C) (degrees / metres)."""
        values = np.atleast_2d(np.asarray(values, dtype=float))
        f = values.shape[0]
        n = len(self.nodes)
        angles = np.where(self.dof_channel >= 0,
                          np.radians(values[:, np.clip(self.dof_channel, 0, None)]
                                     * self.dof_scale), 0.0)
        per_dof = _rotation_matrices(np.broadcast_to(self.dof_axis, (f,) + self.dof_axis.shape),
                                     angles)  # (F, N, D, 3, 3)
        local = per_dof[:, :, 0]
        for d in range(1, self.max_dofs):
            local = local @ per_dof[:, :, d]
        rot = np.empty((f, n, 3, 3))
        trans = np.empty((f, n, 3))
        root_nodes = self.levels[0]
        r_root = euler_xyz(values[:, self.root_rotation])  # (F, 3, 3)
        rot[:, root_nodes] = r_root[:, None] @ local[:, root_nodes]
        trans[:, root_nodes] = self.pivots[root_nodes] + values[:, None, self.root_translation]
        for level in self.levels[1:]:
            par = self.parents[level]
            rot[:, level] = rot[:, par] @ local[:, level]
            trans[:, level] = trans[:, par] + np.einsum("fnij,nj->fni", rot[:, par],
                                                        self.offsets[level])
        return Pose(rot, trans)

    def joint_positions(self, pose: Pose, frame: int = 0) -> dict[str, np.ndarray]:
        """World position of every user-facing joint centre."""
        return {j: pose.translations[frame, i] for j, i in self.joint_node.items()}


def _sides(joint: str) -> list[str]:
    return [joint, mirror_name(joint)] if joint.endswith("_r") else [joint]


def _mirror_node(spec: dict) -> dict:
    """Left-side copy of a right-side node: x -> -x, rotation axes (a_x, -a_y, -a_z)."""
    out = {"name": mirror_name(spec["name"]), "parent": mirror_name(spec["parent"]),
           "pivot": mirror_points(np.array(spec["pivot"], dtype=float)).tolist()}
    out["dofs"] = [{"channel": ".".join([mirror_name(d["channel"].split(".")[0])]
                                        + d["channel"].split(".")[1:]),
                    "axis": [d["axis"][0], -d["axis"][1], -d["axis"][2]],
                    "scale": d.get("scale", 1.0)}
                   for d in spec.get("dofs", [])]
    return out


@cache
def default_skeleton_data() -> dict:
    """The packaged skeleton data (parsed once)."""
    text = resources.files("muscletrace.body").joinpath("data/skeleton.yaml").read_text("utf-8")
    return yaml.safe_load(text)


@cache
def default_skeleton() -> Skeleton:
    """The default 1.75 m adult male skeleton."""
    return Skeleton(default_skeleton_data())
