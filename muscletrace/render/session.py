"""A persistent render session: the scene is built once, each frame only moves vertices.

Per frame (METHOD.md §4): write ``<mesh>.vertex_positions`` and ``vertex_normals`` (and the fibre
UVs of muscles) of every mesh, bones included, and call ``params.update()`` once (Mitsuba rebuilds
the BVH, compiles nothing); render the beauty pass with ``path`` and a box pixel filter; then a
separate cheap AOV pass: primary rays only, ``aov_samples``² stratified rays per pixel, traced with
Dr.Jit directly. (Placing the rigid bones by ``instance`` transforms instead, their BVHs built
once, cut the update from ~0.55 to ~0.14 s per preview frame here but made the AOV pass ~3x slower
and the render call no faster, so the scene stays flat.)

AOV conventions (see :mod:`muscletrace.output.exr`): ``alpha`` is the fraction of a pixel's AOV rays
whose first hit is a body or prop mesh (floor, backdrop, lights and the environment are
background); ``albedo`` is the coverage-weighted mean diffuse reflectance of those hits (background
contributes 0); ``normal``, ``depth`` and ``ids`` come from the pixel's nearest body hit (world
shading normal, camera distance along the ray in metres, 1-based object index), and are 0, +inf
and 0 where no body is hit. The denoiser's guides are separate full-scene albedo and normals.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field

import numpy as np

from .camera import PinholeCamera
from .config import SceneConfig
from .fibres import FibreUV
from .looks import Item, Look
from .scene import Stage, build_scene

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RenderSettings:
    width: int
    height: int
    spp: int
    seed: int = 0
    aov_samples: int = 2  # AOV rays per pixel along each axis
    max_depth: int | None = None  # None: the scene's


@dataclass
class FrameImages:
    """One rendered frame, all (H, W[, C]) numpy arrays."""

    rgb: np.ndarray  # float32 linear Rec.709, full frame (floor and backdrop included)
    alpha: np.ndarray  # float32 body + props coverage
    albedo: np.ndarray  # float32 (H, W, 3), body only, coverage-weighted
    normal: np.ndarray  # float32 (H, W, 3), body only
    depth: np.ndarray  # float32, body only, +inf elsewhere
    ids: np.ndarray  # uint32, 0 = background
    guide_albedo: np.ndarray  # full-scene guides for the denoiser
    guide_normal: np.ndarray
    seconds: dict[str, float] = field(default_factory=dict)


def frame_seed(seed: int, frame: int) -> int:
    """The sampler seed of ``frame``: distinct per frame, reproducible per (seed, frame)."""
    return (int(seed) * 1_000_003 + int(frame)) % (2**32)


class RenderSession:
    """The scene of one sequence. ``update(items)`` then ``render(frame)`` per frame."""

    def __init__(self, config: SceneConfig, look: Look, items: list[Item],
                 camera: PinholeCamera, stage: Stage, settings: RenderSettings):
        import drjit as dr
        import mitsuba as mi

        self.mi, self.dr = mi, dr
        self.settings = settings
        self.camera = camera
        self.names = [item.name for item in items]
        self.tissues = {item.name: item.tissue for item in items}
        self.topology = {item.name: (len(item.mesh.vertices), len(item.mesh.faces))
                         for item in items}
        self.fibre_uv = {item.name: FibreUV(item.mesh.faces, len(item.mesh.vertices))
                         for item in items
                         if item.tissue in ("muscle", "tendon") and "fibre" in item.mesh.attributes}
        dr.set_flag(dr.JitFlag.KernelHistory, True)
        t0 = time.perf_counter()
        self.scene, meshes = build_scene(config, look, items, camera, stage, settings.spp,
                                         settings.max_depth, texcoords=self._texcoords(items))
        self.params = mi.traverse(self.scene)
        self.build_seconds = time.perf_counter() - t0
        # registry id of each mesh -> 1-based index into self.names (0: not a body object)
        reg = {name: int(dr.reinterpret_array(mi.UInt32, mi.ShapePtr(m))[0])
               for name, m in meshes.items()}
        others = [int(dr.reinterpret_array(mi.UInt32, mi.ShapePtr(s))[0])
                  for s in self.scene.shapes()]
        self.lut = np.zeros(max([*reg.values(), *others]) + 1, dtype=np.uint32)
        for k, name in enumerate(self.names):
            self.lut[reg[name]] = k + 1
        self.kernels: list[dict] = []
        self.kernel_history()  # clear what scene construction compiled
        self.frames_rendered = 0

    # -- per frame ------------------------------------------------------------------------------
    def _texcoords(self, items: list[Item]) -> dict[str, np.ndarray]:
        return {item.name: self.fibre_uv[item.name].texcoords(item.mesh.vertices,
                                                               item.mesh.attributes["fibre"])
                for item in items if item.name in self.fibre_uv}

    def update(self, items: list[Item]) -> None:
        """Move every mesh to ``items`` (same names and topology as the first frame)."""
        mi, params = self.mi, self.params
        by_name = {item.name: item for item in items}
        missing = [n for n in self.names if n not in by_name]
        if missing:
            raise ValueError(f"frame lacks meshes the sequence started with: {', '.join(missing)}")
        uvs = self._texcoords([by_name[n] for n in self.fibre_uv])
        for name in self.names:
            mesh = by_name[name].mesh
            if (len(mesh.vertices), len(mesh.faces)) != self.topology[name]:
                raise ValueError(f"mesh {name!r} changed topology within the sequence")
            params[f"{name}.vertex_positions"] = mi.Float(
                np.ascontiguousarray(mesh.vertices, np.float32).ravel())
            params[f"{name}.vertex_normals"] = mi.Float(
                np.ascontiguousarray(mesh.normals, np.float32).ravel())
            if name in uvs:
                params[f"{name}.vertex_texcoords"] = mi.Float(uvs[name].ravel())
        params.update()

    def render(self, frame: int) -> FrameImages:
        """Beauty and AOV passes of the current geometry."""
        mi = self.mi
        s = self.settings
        t0 = time.perf_counter()
        image = mi.render(self.scene, spp=s.spp, seed=frame_seed(s.seed, frame))
        rgb = np.array(image, dtype=np.float32)[..., :3]
        t1 = time.perf_counter()
        out = self._aov_pass()
        t2 = time.perf_counter()
        self.kernels.append(self.kernel_history())
        self.frames_rendered += 1
        return FrameImages(rgb=rgb, **out, seconds={"render": t1 - t0, "aov": t2 - t1})

    def _aov_pass(self) -> dict[str, np.ndarray]:
        mi, dr = self.mi, self.dr
        w, h, k = self.camera.width, self.camera.height, self.settings.aov_samples
        n = w * h * k * k
        idx = dr.arange(mi.UInt32, n)
        pixel, sub = idx // (k * k), idx % (k * k)
        px = mi.Float(pixel % w) + (mi.Float(sub % k) + 0.5) / k
        py = mi.Float(pixel // w) + (mi.Float(sub // k) + 0.5) / k
        sensor = self.scene.sensors()[0]
        ray, _ = sensor.sample_ray(0.0, 0.5, mi.Point2f(px / w, py / h), mi.Point2f(0.5, 0.5))
        si = self.scene.ray_intersect(ray)
        for _ in range(2):  # see through the (invisible) light shapes, as the beauty pass does
            through = si.is_valid() & si.shape.is_emitter()
            si[through] = self.scene.ray_intersect(si.spawn_ray(ray.d), through)
        valid = si.is_valid()
        shape = dr.select(valid, dr.reinterpret_array(mi.UInt32, si.shape), 0)
        albedo = dr.select(valid, si.bsdf(ray).eval_diffuse_reflectance(si), 0.0)
        normal = dr.select(valid, si.sh_frame.n, 0.0)
        t = dr.select(valid, si.t, dr.inf)
        dr.eval(shape, albedo, normal, t)
        # channel-first, samples last and contiguous: the per-pixel reductions stay cheap
        kk = k * k
        ids = self.lut[shape.numpy()].reshape(h, w, kk)
        albedo_np = np.stack([c.numpy() for c in albedo]).reshape(3, h, w, kk)
        normal_np = np.stack([c.numpy() for c in normal]).reshape(3, h, w, kk)
        depth_np = t.numpy().reshape(h, w, kk)
        body = ids > 0
        any_body = body.any(axis=2)
        alpha = body.mean(axis=2, dtype=np.float32)
        body_albedo = np.where(body, albedo_np, 0.0).mean(axis=3)
        body_depth = np.where(body, depth_np, np.inf)
        nearest = np.argmin(body_depth, axis=2)[..., None]
        depth = np.where(any_body, np.take_along_axis(body_depth, nearest, 2)[..., 0], np.inf)
        id_img = np.where(any_body, np.take_along_axis(ids, nearest, 2)[..., 0], 0)
        normal_img = np.take_along_axis(normal_np, nearest[None], 3)[..., 0]
        normal_img = np.where(any_body[None], normal_img, 0.0)
        guide_normal = normal_np.mean(axis=3)
        length = np.linalg.norm(guide_normal, axis=0, keepdims=True)
        guide_normal = np.divide(guide_normal, length, out=np.zeros_like(guide_normal),
                                 where=length > 0)

        def hwc(a: np.ndarray) -> np.ndarray:
            return np.ascontiguousarray(np.moveaxis(a, 0, -1), dtype=np.float32)

        return {"alpha": alpha, "albedo": hwc(body_albedo), "normal": hwc(normal_img),
                "depth": depth.astype(np.float32), "ids": id_img.astype(np.uint32),
                "guide_albedo": hwc(albedo_np.mean(axis=3)), "guide_normal": hwc(guide_normal)}

    def kernel_history(self) -> dict:
        """JIT kernels launched since the last call: how many, and how many were compiled (not
        found in Dr.Jit's in-memory cache; ``disk`` counts those loaded from its disk cache)."""
        history = [k for k in self.dr.kernel_history()
                   if str(k.get("type")).endswith("JIT")]
        return {"launched": len(history),
                "compiled": sum(1 for k in history
                                if not k.get("cache_hit") or k.get("cache_disk")),
                "disk": sum(1 for k in history if k.get("cache_disk"))}

    def compiled_after_first(self) -> int:
        """Kernels compiled after the first frame (0 when nothing recompiles)."""
        return sum(k["compiled"] for k in self.kernels[1:])
