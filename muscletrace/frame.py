"""One frame of geometry: motion -> skeleton -> bones and muscles -> skin, pure numpy.

:class:`Body` holds everything that is built once per body (skeleton, bone meshes, compiled
muscles); :func:`evaluate` turns one frame of a motion into world-space meshes. Frames are
independent: any frame can be computed alone, in any order.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache, cached_property

import numpy as np

from .body.skeleton import Pose, Skeleton, default_skeleton
from .mesh import Mesh, is_closed_oriented
from .muscles.deform import MuscleModel
from .muscles.system import MuscleState, MuscleSystem


class Body:
    """A body model: skeleton, rigid bone meshes (bone-local) and compiled muscles."""

    def __init__(self, skeleton: Skeleton, bones: dict, muscles: dict[str, MuscleModel]):
        self.skeleton = skeleton
        self.bones = bones  # name -> BoneShape(name, node, mesh in node-local coordinates)
        self.muscles = muscles
        self.bone_nodes = {name: skeleton.node_index[b.node] for name, b in bones.items()}

    @classmethod
    def default(cls) -> Body:
        """The default body (an adult man about 1.75 m tall); built once per process."""
        return _default_body()

    @property
    def muscle_names(self) -> list[str]:
        return list(self.muscles)

    def muscle_closed(self, name: str) -> bool:
        """Whether the muscle's (fixed) topology is closed, oriented and edge-manifold."""
        cache = self.__dict__.setdefault("_closed", {})
        if name not in cache:
            cache[name] = is_closed_oriented(self.muscles[name].faces)
        return cache[name]

    @cached_property
    def muscle_system(self) -> MuscleSystem:
        """All muscles, evaluated together each frame."""
        return MuscleSystem(list(self.muscles.values()))

    def pose(self, values: np.ndarray) -> Pose:
        """Forward kinematics for channel values (F, C)."""
        return self.skeleton.forward(values)

    def frame(self, values: np.ndarray, k: dict[str, float] | float = 1.0, frame: int = 0,
              time: float = 0.0, muscles: bool = True) -> Frame:
        """Geometry for one pose (channel values (C,)). ``k`` is one thickness factor for all
        muscles or a mapping muscle name -> k."""
        pose = self.pose(np.asarray(values, dtype=float)[None])
        rot, trans = pose.rotations[0], pose.translations[0]
        joints = {j: pos.copy() for j, pos in self.skeleton.joint_positions(pose).items()}
        bones = {name: b.posed(rot, trans, self.skeleton) for name, b in self.bones.items()}
        states = self.muscle_system.evaluate(rot, trans, k) if muscles else {}
        return Frame(frame=frame, time=time, joints=joints, bones=bones, muscle_states=states,
                     node_rotations=rot, node_translations=trans)


@dataclass
class Frame:
    """World-space geometry of one frame."""

    frame: int
    time: float
    joints: dict[str, np.ndarray]  # joint name -> world position (3,)
    bones: dict[str, Mesh]
    muscle_states: dict[str, MuscleState]
    node_rotations: np.ndarray  # (N, 3, 3)
    node_translations: np.ndarray  # (N, 3)
    skin: Mesh | None = None
    #: the skin's measurements (:func:`muscletrace.skin.skin_for_frame`) when it was computed
    skin_stats: dict | None = None
    props: dict = field(default_factory=dict)

    @property
    def muscles(self) -> dict[str, Mesh]:
        """Muscle name -> mesh (with ``tendon`` and ``fibre`` vertex attributes)."""
        return {name: st.mesh for name, st in self.muscle_states.items()}


@cache
def _default_body() -> Body:
    from .body.bones import default_bones
    from .muscles.anatomy import load_anatomy

    skeleton = default_skeleton()
    muscles = {spec.name: MuscleModel(spec, skeleton) for spec in load_anatomy()}
    return Body(skeleton, default_bones(), muscles)


def evaluate(motion, frame: int, body: Body | None = None, muscles: bool = True,
             skin: str | None = None, skin_stats: bool = False) -> Frame:
    """Geometry of ``frame`` of ``motion`` (a :class:`muscletrace.motion.Motion`).

    ``skin`` is a skin resolution (``"default"`` or ``"coarse"``) to also compute the frame's skin
    with the motion's ``body.skin`` settings (``frame.skin``, ``frame.skin_stats``); it needs the
    muscles. ``skin_stats`` adds the exact penetration and self-intersection counts (slower)."""
    body = body or Body.default()
    values = motion.channel_values(np.array([frame]))[0]
    k = {name: motion.muscle_k(name) for name in body.muscles}
    out = body.frame(values, k, frame=frame, time=motion.time(frame), muscles=muscles)
    if skin is not None:
        from .skin import skin_for_frame

        out.skin, out.skin_stats = skin_for_frame(body, out, motion.body.skin, resolution=skin,
                                                  stats=skin_stats)
    if motion.props:
        from .props import frame_props

        out.props.update(frame_props(motion, frame, body))
    return out
