"""Props a motion brings (``props:`` in the motion file): simulated once per motion, then looked
up per frame.

:func:`frame_props` gives a frame's prop entries for :attr:`muscletrace.frame.Frame.props`: for
the ``i``-th nunchaku (named ``nunchaku``, then ``nunchaku_2``, ...) a :class:`NunchakuPose` under
its name and three meshes, ``<name>_stick_a``, ``<name>_stick_b`` (lacquered wood) and
``<name>_chain`` (metal), which the renderer shows in the ``prop`` class. :func:`props_record` is
the ``"props"`` object of ``muscletrace inspect --json``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..mesh import Mesh
from ..report import point
from .meshes import chain_mesh, stick_mesh
from .nunchaku import NunchakuTrack, simulate, track_for

__all__ = ["NunchakuPose", "PropMesh", "frame_props", "prop_names", "props_record", "simulate",
           "track_for", "NunchakuTrack"]


@dataclass
class PropMesh(Mesh):
    """A prop's mesh and the name of its material in the scene (``prop``: lacquered wood,
    ``prop_metal``: the chain)."""

    material: str = "prop"


@dataclass(frozen=True)
class NunchakuPose:
    """One frame of a nunchaku: stick end points (2, 3) (chain end first) and chain joints."""

    stick_a: np.ndarray
    stick_b: np.ndarray
    chain: np.ndarray = field(repr=False)


def prop_names(motion) -> list[str]:
    """``nunchaku``, ``nunchaku_2``, ... for the motion's props, in order."""
    return ["nunchaku" if i == 0 else f"nunchaku_{i + 1}" for i in range(len(motion.props))]


def frame_props(motion, frame: int, body=None) -> dict:
    """The prop entries of ``frame`` (simulating the motion's props on first use)."""
    out: dict = {}
    for i, name in enumerate(prop_names(motion)):
        track = track_for(motion, i, frame, body=body)
        k = track.index(int(frame))
        pose = NunchakuPose(track.stick_a[k], track.stick_b[k], track.chain[k])
        spec = track.spec
        out[name] = pose
        for part, ends in (("stick_a", pose.stick_a), ("stick_b", pose.stick_b)):
            mesh = stick_mesh(ends[0], ends[1], spec.stick_radius, spec.stick_length)
            out[f"{name}_{part}"] = PropMesh(mesh.vertices, mesh.faces, material="prop")
        chain = chain_mesh(pose.chain, spec.wire, spec.pitch)
        out[f"{name}_chain"] = PropMesh(chain.vertices, chain.faces, material="prop_metal")
    return out


def props_record(frame) -> dict:
    """``{"nunchaku": {"stick_a": [[x, y, z], [x, y, z]], "stick_b": [...]}}`` for a frame
    (metres, world; each stick's chain end first); ``{}`` when the motion has no props."""
    return {name: {"stick_a": [point(p) for p in pose.stick_a],
                   "stick_b": [point(p) for p in pose.stick_b]}
            for name, pose in (getattr(frame, "props", {}) or {}).items()
            if isinstance(pose, NunchakuPose)}
