"""Triangle meshes of the nunchaku: two turned sticks and a chain of oval links.

Meshes are built in a canonical frame once (fixed topology, so a render session only moves their
vertices) and placed per frame by the simulated end points. A stick is a closed solid of
revolution: a straight shaft with slightly domed, chamfered ends and a small ferrule (the metal cap
that anchors the chain) at its chain end. A link is a closed oval ring (a torus swept along a
stadium curve); successive links turn 90 degrees about the chain so they interlock.
"""

from __future__ import annotations

from functools import cache

import numpy as np

from ..mesh import Mesh, capped_grid_faces, torus_grid_faces

#: samples around a stick's circumference, along a link's ring and round a link's wire
STICK_AROUND = 24
LINK_ALONG = 20
LINK_AROUND = 8


def _revolve(profile: np.ndarray, around: int) -> tuple[np.ndarray, np.ndarray]:
    """A closed solid of revolution about +z from a profile of (radius, z) rows whose first and
    last radius are 0 (the poles). Faces wind counter-clockwise seen from outside."""
    inner = profile[1:-1]
    theta = np.linspace(0.0, 2 * np.pi, around, endpoint=False)
    ring = np.stack([inner[:, :1] * np.cos(theta), inner[:, :1] * np.sin(theta),
                     np.broadcast_to(inner[:, 1:], (len(inner), around))], axis=-1)
    verts = np.concatenate([[[0.0, 0.0, profile[0, 1]]], ring.reshape(-1, 3),
                            [[0.0, 0.0, profile[-1, 1]]]])
    faces = capped_grid_faces(len(inner), around)
    return verts, faces


@cache
def stick_template(length: float, radius: float) -> Mesh:
    """A stick from z = 0 (its chain end) to z = ``length`` along +z, radius ``radius``."""
    r, L = radius, length
    cham = min(0.18 * r, 0.1 * L)
    ferrule = min(0.012, 0.08 * L)
    dome = 0.25 * r
    rows = [(0.0, -0.3 * dome)]
    for t in np.linspace(0.2, 1.0, 4):  # domed chain end (under the ferrule's eye)
        rows.append((r * 1.04 * np.sin(0.5 * np.pi * t), -0.3 * dome * np.cos(0.5 * np.pi * t)))
    rows += [(r * 1.04, ferrule), (r, ferrule + 0.0015), (r, L - cham)]
    for t in np.linspace(0.0, 1.0, 5)[1:]:  # chamfered, domed far end
        rows.append((r - cham * (1 - np.cos(0.5 * np.pi * t)), L - cham + cham * np.sin(0.5 * np.pi * t)))
    for t in np.linspace(0.0, 1.0, 5)[1:-1]:
        rows.append(((r - cham) * np.cos(0.5 * np.pi * t), L + dome * np.sin(0.5 * np.pi * t)))
    rows.append((0.0, L + dome))
    v, f = _revolve(np.array(rows), STICK_AROUND)
    return Mesh(v, f)


@cache
def link_template(pitch: float, wire: float) -> Mesh:
    """One oval chain link centred at the origin, its long axis along +z (inner length ``pitch``,
    the distance between the centres of its neighbours' wires), lying in the x-z plane."""
    rc = 2.25 * wire  # centre-line radius of the rounded ends (inner half width 1.25 wires)
    # neighbouring links interlock: each end wire reaches one wire radius past the joint point
    straight = max(pitch / 2 + wire - rc, 0.0)
    # centre line: a stadium in the x-z plane
    n_end = LINK_ALONG // 2
    s = np.linspace(0.0, np.pi, n_end, endpoint=False)
    top = np.stack([rc * np.cos(s), np.zeros_like(s), straight + rc * np.sin(s)], 1)
    bottom = np.stack([-rc * np.cos(s), np.zeros_like(s), -straight - rc * np.sin(s)], 1)
    centre = np.concatenate([top, bottom])
    tangent = np.roll(centre, -1, axis=0) - np.roll(centre, 1, axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    normal = np.cross(tangent, [0.0, 1.0, 0.0])
    binormal = np.cross(tangent, normal)
    phi = np.linspace(0.0, 2 * np.pi, LINK_AROUND, endpoint=False)
    ring = (centre[:, None] + wire * (np.cos(phi)[None, :, None] * normal[:, None]
                                      + np.sin(phi)[None, :, None] * binormal[:, None]))
    verts = ring.reshape(-1, 3)
    faces = torus_grid_faces(len(centre), LINK_AROUND)
    mesh = Mesh(verts, faces)
    if mesh.volume < 0:
        mesh = Mesh(verts, np.ascontiguousarray(faces[:, ::-1]))
    return mesh


def _frame_from_axis(axis: np.ndarray, side: np.ndarray) -> np.ndarray:
    """Rotation (3, 3) whose z column is ``axis`` and x column lies along ``side`` (made
    perpendicular)."""
    z = axis / np.linalg.norm(axis)
    x = side - np.dot(side, z) * z
    if np.linalg.norm(x) < 1e-9:
        x = np.cross(z, np.eye(3)[int(np.argmin(np.abs(z)))])
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def stick_mesh(chain_end: np.ndarray, far_end: np.ndarray, radius: float,
               length: float | None = None, side: np.ndarray | None = None) -> Mesh:
    """The stick from ``chain_end`` toward ``far_end`` (world points); ``length`` (default: their
    distance) fixes the template, so every frame shares one topology."""
    axis = np.asarray(far_end, float) - np.asarray(chain_end, float)
    length = float(np.linalg.norm(axis)) if length is None else float(length)
    rot = _frame_from_axis(axis, np.array([1.0, 0.0, 0.0]) if side is None else side)
    template = stick_template(round(length, 6), round(radius, 6))
    return template.transformed(rot, np.asarray(chain_end, float))


def chain_mesh(points: np.ndarray, wire: float, pitch: float | None = None,
               twist: np.ndarray | None = None) -> Mesh:
    """One mesh of closed oval links, link ``i`` spanning ``points[i]`` .. ``points[i + 1]``.

    Odd links turn 90 degrees about the chain relative to even ones; each link's plane follows the
    one before (``twist``: a reference direction per link instead). ``pitch`` (default: the mean
    link length) fixes the template."""
    points = np.asarray(points, float)
    seg = np.diff(points, axis=0)
    lengths = np.linalg.norm(seg, axis=1)
    pitch = float(np.mean(lengths)) if pitch is None else float(pitch)
    template = link_template(round(pitch, 6), round(wire, 6))
    verts, faces = [], []
    ref = np.array([1.0, 0.0, 0.0])
    for i, (a, b) in enumerate(zip(points[:-1], points[1:])):
        side = ref if twist is None else twist[i]
        rot = _frame_from_axis(b - a, side)
        if i % 2:
            rot = rot @ np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
        scale = np.array([1.0, 1.0, lengths[i] / pitch]) if pitch > 0 else np.ones(3)
        verts.append((template.vertices * scale) @ rot.T + 0.5 * (a + b))
        faces.append(template.faces + i * len(template.vertices))
        ref = rot[:, 0]
    return Mesh(np.concatenate(verts), np.concatenate(faces))
