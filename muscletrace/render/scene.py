"""Building the Mitsuba scene once per sequence from plain data.

Inputs are a :class:`~.config.SceneConfig`, a :class:`~.looks.Look`, the first frame's
:class:`~.looks.Item` meshes, a :class:`~.camera.PinholeCamera` and the floor height. Each item
becomes a Mitsuba mesh named after it (the names ``id.I`` refers to), sharing one BSDF per tissue
class; the studio adds a cyclorama (floor curving up into a back wall, turned to stand behind the
body as the camera sees it), rectangular area lights placed like a photographer's (relative to the
camera and the subject's centre) and a procedural environment. The lights are softboxes the camera
never sees: their shapes have a ``null`` BSDF and the integrator hides directly seen emitters, so a
light in the frame shows what is behind it (it still lights the body and shows in reflections).
Only vertex data changes later (:mod:`.session`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..mesh import Mesh
from .camera import PinholeCamera
from .config import SceneConfig
from .environment import studio_map
from .looks import Item, Look
from .materials import TENDON_ATTRIBUTE, floor_bsdf, tissue_bsdf

#: ids of the scene's own objects (never body names: those are validated against these)
FLOOR_ID = "studio_floor"
LIGHT_PREFIX = "studio_light_"


@dataclass(frozen=True)
class Stage:
    """Where the body stands: the subject's box (over the motion) and the floor height."""

    lo: np.ndarray
    hi: np.ndarray
    floor_y: float

    @property
    def centre(self) -> np.ndarray:
        return (self.lo + self.hi) / 2.0

    @property
    def size(self) -> float:
        return float(np.max(self.hi - self.lo))


def cyclorama(stage: Stage, camera: PinholeCamera, floor_type: str = "cyclorama") -> Mesh:
    """A floor curving up into a back wall behind the body (seen from the camera), big enough to
    fill the frame; ``floor_type="plane"`` gives the floor alone. Vertex normals face the body."""
    c = stage.centre
    to_cam = camera.origin - c
    azimuth = math.atan2(to_cam[0], to_cam[2])
    cam_dist = float(np.linalg.norm(to_cam))
    h = max(stage.size, 0.5)
    back, radius, wall = 0.45 * h + 0.5, 0.6 * h, 4.0 * h + cam_dist
    front = cam_dist + 2.0
    # profile in (d, y): d toward the camera, y up from the floor
    profile = [(front, 0.0), (0.0, 0.0), (-back, 0.0)]
    normals = [(0.0, 1.0)] * 3
    if floor_type == "cyclorama":
        for t in np.linspace(0.0, math.pi / 2, 12)[1:]:
            profile.append((-back - radius * math.sin(t), radius * (1 - math.cos(t))))
            normals.append((math.sin(t), math.cos(t)))
        profile.append((-back - radius, wall))
        normals.append((1.0, 0.0))
    half_width = (cam_dist + back + radius) * math.tan(math.radians(camera.fov_y) / 2) \
        * camera.aspect * 1.5 + h
    prof = np.array(profile)
    nrm = np.array(normals)
    n = len(prof)
    xs = np.array([-half_width, half_width])
    side = np.array([math.cos(azimuth), 0.0, -math.sin(azimuth)])  # lateral
    toward = np.array([math.sin(azimuth), 0.0, math.cos(azimuth)])  # toward the camera
    base = np.array([c[0], stage.floor_y, c[2]])
    verts = (base + xs[:, None, None] * side + prof[None, :, :1] * toward
             + prof[None, :, 1:] * np.array([0.0, 1.0, 0.0])).reshape(-1, 3)
    vnormals = np.tile(nrm[:, :1] * toward + nrm[:, 1:] * np.array([0.0, 1.0, 0.0]), (2, 1))
    i = np.arange(n - 1)
    a, b, cc, d = i, i + 1, n + i, n + i + 1
    faces = np.concatenate([np.stack([a, b, cc], 1), np.stack([b, d, cc], 1)])
    # orient faces to agree with the normals
    fn = np.cross(verts[faces[:, 1]] - verts[faces[:, 0]], verts[faces[:, 2]] - verts[faces[:, 0]])
    flip = np.einsum("ij,ij->i", fn, vnormals[faces[:, 0]]) < 0
    faces[flip] = faces[flip][:, ::-1]
    return Mesh(verts, faces, {"normals": vnormals})


def light_frames(config: SceneConfig, stage: Stage, camera: PinholeCamera) -> list[tuple]:
    """(name, origin, target, size, radiance) of each light; azimuths relative to the camera's."""
    c = stage.centre
    to_cam = camera.origin - c
    cam_az = math.degrees(math.atan2(to_cam[0], to_cam[2]))
    out = []
    for light in config.lights:
        a, e = math.radians(cam_az + light.azimuth), math.radians(light.elevation)
        d = np.array([math.sin(a) * math.cos(e), math.sin(e), math.cos(a) * math.cos(e)])
        out.append((light.name, c + light.distance * d, c, light.size,
                    [light.intensity * x for x in light.color]))
    return out


def make_mesh(mi, name: str, mesh: Mesh, bsdf, normals: np.ndarray | None = None,
              texcoords: np.ndarray | None = None, attributes: dict | None = None):
    """A Mitsuba mesh filled from numpy arrays."""
    props = mi.Properties()
    props["bsdf"] = bsdf
    m = mi.Mesh(name, len(mesh.vertices), len(mesh.faces), props=props,
                has_vertex_normals=normals is not None,
                has_vertex_texcoords=texcoords is not None)
    p = mi.traverse(m)
    p["vertex_positions"] = mi.Float(np.ascontiguousarray(mesh.vertices, np.float32).ravel())
    p["faces"] = mi.UInt(np.ascontiguousarray(mesh.faces, np.uint32).ravel())
    if normals is not None:
        p["vertex_normals"] = mi.Float(np.ascontiguousarray(normals, np.float32).ravel())
    if texcoords is not None:
        p["vertex_texcoords"] = mi.Float(np.ascontiguousarray(texcoords, np.float32).ravel())
    for key, values in (attributes or {}).items():
        m.add_attribute(key, 1, mi.Float(np.ascontiguousarray(values, np.float32).ravel()))
    p.update()
    return m


def tendon_weights(item: Item) -> np.ndarray:
    w = item.mesh.attributes.get("tendon")
    if w is None:
        return np.zeros(len(item.mesh.vertices), np.float32)
    return np.clip(np.asarray(w, np.float32), 0.0, 1.0)


def build_scene(config: SceneConfig, look: Look, items: list[Item], camera: PinholeCamera,
                stage: Stage, spp: int, max_depth: int | None = None,
                texcoords: dict[str, np.ndarray] | None = None):
    """The Mitsuba scene for ``items`` as they are in the first frame, and its meshes by name.

    ``texcoords`` (item name -> (N, 2)) gives the meshes whose BSDF follows fibres their UVs.
    Call after :func:`.variant.activate`.
    """
    import mitsuba as mi

    texcoords = texcoords or {}
    bsdfs = {name: mi.load_dict(tissue_bsdf(config, look, name))
             for name in sorted({item.material_name for item in items})}
    scene: dict = {"type": "scene",
                   "integrator": {"type": "path", "max_depth": max_depth or config.max_depth,
                                  "hide_emitters": True},
                   "sensor": sensor_dict(mi, camera, spp)}
    meshes = {}
    for item in items:
        attrs = {TENDON_ATTRIBUTE: tendon_weights(item)} if item.tissue == "muscle" else None
        meshes[item.name] = make_mesh(mi, item.name, item.mesh, bsdfs[item.material_name],
                                      normals=item.mesh.normals,
                                      texcoords=texcoords.get(item.name), attributes=attrs)
        scene[item.name] = meshes[item.name]
    if config.floor.type != "none":
        floor = cyclorama(stage, camera, config.floor.type)
        scene[FLOOR_ID] = make_mesh(mi, FLOOR_ID, floor,
                                    mi.load_dict(floor_bsdf(config.floor.color,
                                                            config.floor.roughness)),
                                    normals=floor.attributes["normals"])
    for name, origin, target, size, radiance in light_frames(config, stage, camera):
        to_world = mi.ScalarTransform4f().look_at(origin=origin.tolist(), target=target.tolist(),
                                                  up=[0.0, 1.0, 0.0]) \
            @ mi.ScalarTransform4f().scale([size[0] / 2, size[1] / 2, 1.0])
        scene[LIGHT_PREFIX + name] = {"type": "rectangle", "to_world": to_world,
                                      "emitter": {"type": "area",
                                                  "radiance": {"type": "rgb", "value": radiance}},
                                      "bsdf": {"type": "null"}}
    env = config.environment
    if env.intensity > 0:
        if env.type == "studio":
            scene["studio_environment"] = {
                "type": "envmap",
                "bitmap": mi.Bitmap(studio_map(intensity=env.intensity, color=env.color)),
            }
        else:
            scene["studio_environment"] = {"type": "constant", "radiance": {
                "type": "rgb", "value": [env.intensity * x for x in env.color]}}
    return mi.load_dict(scene), meshes


def sensor_dict(mi, camera: PinholeCamera, spp: int) -> dict:
    """A perspective sensor matching ``camera``; a box pixel filter (needed for denoising)."""
    return {"type": "perspective", "fov": camera.fov_y, "fov_axis": "y",
            "to_world": mi.ScalarTransform4f().look_at(origin=camera.origin.tolist(),
                                                       target=camera.target.tolist(),
                                                       up=camera.basis()[1].tolist()),
            "near_clip": 0.01, "far_clip": 1000.0,
            "sampler": {"type": "multijitter", "sample_count": spp},
            "film": {"type": "hdrfilm", "width": camera.width, "height": camera.height,
                     "rfilter": {"type": "box"}, "pixel_format": "rgb",
                     "component_format": "float32"}}
