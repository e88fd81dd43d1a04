"""Muscle anatomy as data: which bones each muscle joins, where, and how thick it is.

``muscles/data/anatomy.yaml`` lists the right-side muscles (the left side is mirrored) and the
central ones. Each entry gives the shape (``fan``, ``fusiform``, ``bicipital``, ``tricipital``),
its heads (or, for a fan, its origin line), via points, insertion, tendon split and rest section.
A *site* is either ``"bone.landmark"`` (a landmark of ``body/data/bones.yaml``) or a mapping
``{bone: humerus_r, at: [x, y, z] | landmark, offset: [dx, dy, dz]}`` in bone-local metres.

:func:`load_anatomy` resolves every site to (skeleton node, node-local point) and returns
:class:`MuscleSpec` objects ready for :mod:`muscletrace.muscles.deform`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
import yaml

from ..body.skeleton import Skeleton, default_skeleton, mirror_name
from .paths import PathSpec

SHAPES = ("fan", "fusiform", "bicipital", "tricipital")
HEAD_COUNT = {"fusiform": 1, "bicipital": 2, "tricipital": 3}


@dataclass(frozen=True)
class MuscleSpec:
    """One muscle, resolved against the skeleton.

    ``paths`` are the heads (fusiform: one; bicipital: two; tricipital: three) or, for a fan, its
    fibres from the origin line to the insertion line. ``radii`` holds each head's rest belly
    semi-axes (width, depth) in metres at k = 1 (for a fan: (0, thickness)).
    """

    name: str
    shape: str
    group: str
    head_names: tuple[str, ...]
    paths: tuple[PathSpec, ...]
    tendon: np.ndarray  # (P, 2): origin and insertion tendon length as a fraction of rest length
    radii: np.ndarray  # (P, 2)
    tendon_radius: float
    normal: np.ndarray  # (3,) rest-pose world direction of the depth axis / outward side
    normal_nodes: tuple[int, int]  # nodes whose rotation carries the normal at origin / insertion
    peak: float  # belly fraction (from the origin) where the section is largest
    merge: float  # multi-headed: belly fraction from which the heads share one belly
    aspect: float  # common belly width / depth (multi-headed)
    mirrored: bool = False  # built by mirroring a right-side entry


def _vec(value, what: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{what}: expected three finite numbers, got {value!r}")
    return arr


class _Resolver:
    """Turns site specifications into (node index, node-local point)."""

    def __init__(self, skeleton: Skeleton):
        from ..body.bones import default_bones, default_landmarks

        self.skeleton = skeleton
        self.landmarks = default_landmarks()
        self.bones = default_bones()

    def wrap(self, spec, mirror: bool, where: str) -> np.ndarray:
        """Outward direction of a one-sided via site (zero for an ordinary site)."""
        if not isinstance(spec, dict) or "wrap" not in spec:
            return np.zeros(3)
        if spec["wrap"] == "radial":  # away from the bone frame's origin (a ball joint's centre)
            return self.site(spec, mirror, where)[1]
        d = _vec(spec["wrap"], f"{where}.wrap")
        return d * [-1.0, 1.0, 1.0] if mirror else d

    def site(self, spec, mirror: bool, where: str) -> tuple[int, np.ndarray]:
        if isinstance(spec, str):
            spec = {"bone": spec.split(".", 1)[0], "at": spec.split(".", 1)[1]} if "." in spec \
                else None
        if not isinstance(spec, dict) or "bone" not in spec or "at" not in spec:
            raise ValueError(f"{where}: a site is 'bone.landmark' or {{bone, at, offset}}")
        bone = spec["bone"]
        at = spec["at"]
        offset = _vec(spec.get("offset", [0, 0, 0]), f"{where}.offset")
        if isinstance(at, str):
            key = f"{bone}.{at}"
            if mirror:
                key = f"{mirror_name(bone)}.{mirror_name(at)}"
            if key not in self.landmarks:
                raise ValueError(f"{where}: unknown landmark {key}")
            bone_name, point = self.landmarks[key]
            point = np.asarray(point, dtype=float) + (offset * [-1, 1, 1] if mirror else offset)
        else:
            point = _vec(at, f"{where}.at") + offset
            bone_name = mirror_name(bone) if mirror else bone
            if mirror:
                point = point * [-1.0, 1.0, 1.0]
        if bone_name not in self.bones:
            raise ValueError(f"{where}: unknown bone {bone_name}")
        from ..body.bones import bone_node

        node_name = bone_node(bone_name)
        node = self.skeleton.node_index[node_name]
        # landmarks and sites are bone-local; bones are modelled in their node's frame
        return node, point


def _head_paths(entry: dict, resolver: _Resolver, mirror: bool, name: str):
    """Paths of a fusiform or multi-headed muscle: one per head, each origin -> vias -> common
    vias -> insertion."""
    heads = entry.get("heads") or [{"name": "belly", "origin": entry["origin"],
                                    "via": entry.get("origin_via", [])}]
    common = entry.get("via", [])
    paths, names, radii, tendons = [], [], [], []
    for i, head in enumerate(heads):
        sites = [head["origin"], *head.get("via", []), *common, entry["insertion"]]
        where = f"{name}.heads[{i}]"
        resolved = [resolver.site(s, mirror, where) for s in sites]
        wrap = [resolver.wrap(s, mirror, where) for s in sites]
        paths.append(PathSpec.create([r[0] for r in resolved], [r[1] for r in resolved], wrap))
        names.append(head.get("name", f"head{i + 1}"))
        radii.append(head.get("radius", entry.get("radius")))
        tendons.append(head.get("tendon", entry.get("tendon")))
    return paths, names, radii, tendons


def _fan_paths(entry: dict, resolver: _Resolver, mirror: bool, name: str):
    """Fibres of a fan: points spread along the origin polyline, converging on the insertion
    line, each fibre passing the shared via points."""
    n_fibres = int(entry.get("fibres", 5))
    origin = [resolver.site(s, mirror, f"{name}.origin") for s in entry["origin"]]
    insertion = entry["insertion"]
    insertion = insertion if isinstance(insertion, list) else [insertion]
    ins = [resolver.site(s, mirror, f"{name}.insertion") for s in insertion]
    via_lists = entry.get("via_lines", [])
    where = f"{name}.via_lines"
    vias = [[resolver.site(s, mirror, where) + (resolver.wrap(s, mirror, where),) for s in line]
            for line in via_lists]
    u = np.linspace(0.0, 1.0, n_fibres)

    def along(line, t):
        """Point (and wrap direction) at fraction t along a polyline of resolved sites; the
        point is fixed to the nearer site's node."""
        if len(line) == 1:
            return line[0] if len(line[0]) == 3 else line[0] + (np.zeros(3),)
        x = t * (len(line) - 1)
        j = min(int(x), len(line) - 2)
        f = x - j
        node = line[j][0] if f < 0.5 else line[j + 1][0]
        # both ends are converted to the chosen node's frame at rest (world-aligned frames)
        sk = resolver.skeleton
        wa = sk.pivots[line[j][0]] + line[j][1]
        wb = sk.pivots[line[j + 1][0]] + line[j + 1][1]
        wrap = np.zeros(3)
        if len(line[j]) == 3:
            wrap = (1 - f) * line[j][2] + f * line[j + 1][2]
        return node, (1 - f) * wa + f * wb - sk.pivots[node], wrap

    paths = []
    for t in u:
        pts = [along(origin, t)] + [along(line, t) for line in vias] + [along(ins, t)]
        paths.append(PathSpec.create([p[0] for p in pts], [p[1] for p in pts],
                                     [p[2] for p in pts]))
    thickness = float(entry["thickness"])
    radii = [[0.0, thickness]] * n_fibres
    tendons = [entry.get("tendon")] * n_fibres
    return paths, [f"fibre{i + 1}" for i in range(n_fibres)], radii, tendons


def _compile(name: str, entry: dict, resolver: _Resolver, mirror: bool) -> MuscleSpec:
    shape = entry["shape"]
    if shape not in SHAPES:
        raise ValueError(f"{name}: unknown shape {shape!r}")
    if shape == "fan":
        paths, head_names, radii, tendons = _fan_paths(entry, resolver, mirror, name)
    else:
        paths, head_names, radii, tendons = _head_paths(entry, resolver, mirror, name)
        if len(paths) != HEAD_COUNT[shape]:
            raise ValueError(f"{name}: shape {shape} needs {HEAD_COUNT[shape]} heads")
    normal = _vec(entry.get("normal", [0, 0, 1]), f"{name}.normal")
    if mirror:
        normal = normal * [-1.0, 1.0, 1.0]
    normal /= np.linalg.norm(normal)
    return MuscleSpec(
        name=name, shape=shape, group=str(entry.get("group", "")),
        head_names=tuple(head_names), paths=tuple(paths),
        tendon=np.array(tendons, dtype=float), radii=np.array(radii, dtype=float),
        tendon_radius=float(entry.get("tendon_radius", 0.003)), normal=normal,
        normal_nodes=(int(paths[0].nodes[0]), int(paths[0].nodes[-1])),
        peak=float(entry.get("peak", 0.5)), merge=float(entry.get("merge", 0.5)),
        aspect=float(entry.get("aspect", 1.0)), mirrored=mirror)


@cache
def anatomy_data() -> dict:
    """The packaged anatomy table (right-side and central muscles)."""
    text = resources.files("muscletrace.muscles").joinpath("data/anatomy.yaml").read_text("utf-8")
    return yaml.safe_load(text)["muscles"]


@cache
def load_anatomy() -> tuple[MuscleSpec, ...]:
    """Every muscle of the default body, both sides, resolved against the default skeleton."""
    resolver = _Resolver(default_skeleton())
    out = []
    for name, entry in anatomy_data().items():
        out.append(_compile(name, entry, resolver, mirror=False))
        if name.endswith("_r"):
            out.append(_compile(mirror_name(name), entry, resolver, mirror=True))
    return tuple(out)


@cache
def muscle_names() -> frozenset[str]:
    """Names of all muscles of the default body (cheap: reads the table, resolves nothing)."""
    names = set()
    for name in anatomy_data():
        names.add(name)
        names.add(mirror_name(name))
    return frozenset(names)
