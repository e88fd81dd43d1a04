"""The rest skin: one closed, outward-oriented triangle mesh around the whole body.

Built once per body and resolution, in a *bind pose* (the zero pose with the arms 6° away from
the thighs, so the hands' skin does not fuse with the thighs'):

1. the signed distance ``D`` to the union of all muscle and bone meshes is sampled on a grid
   (:class:`~.queries.GridSDF`);
2. hollows are filled by morphological closings (dilate by r, erode by r; Serra, *Image Analysis
   and Mathematical Morphology*, 1982), the rolling-ball picture of a membrane spanning the gaps
   between muscles: each body part (:data:`PARTS`) is closed on its own, with a radius of 3-4 cm,
   so that no two limbs fuse, and the whole body with :data:`CLOSING_RADIUS`; soft-tissue
   fillers (the thoracic and abdominal organs, the throat) from ``thickness.yaml`` join the
   tissue first;
3. the closed tissue is offset by the regional soft-tissue thickness ``t0·f(x)``, where ``t0``
   is the default ``body.skin.thickness`` and ``f`` the regional factor of
   ``skin/data/thickness.yaml``;
4. the iso-surface is extracted by marching cubes (Lorensen & Cline 1987; Lewiner et al. 2003, as
   in scikit-image) at the grid spacing that gives the resolution's vertex count, the largest
   component is kept, and the triangles are made well shaped by tangential relaxation with
   re-projection onto the iso-surface and Delaunay edge flips (Botsch & Kobbelt, "A remeshing
   approach to multiresolution modeling", SGP 2004, without the topological operations).

The result is cached in memory and on disk (``$XDG_CACHE_HOME/muscletrace``, keyed by a hash of
everything it depends on), so the command line starts quickly after the first build.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
import yaml
from scipy import ndimage, sparse

from ..body.skeleton import mirror_name, mirror_points
from ..cache import cache_dir, load_cached, save_cached
from ..errors import UserError
from ..mesh import edges_of, is_closed_oriented, signed_volume, vertex_normals
from .queries import GridSDF

log = logging.getLogger(__name__)

#: bump when the construction changes, so stale disk caches are ignored
VERSION = 4

#: the soft-tissue thickness the rest skin is built with (``SkinSettings().thickness``)
REFERENCE_THICKNESS = 0.006

#: hollows narrower than about twice this radius are spanned by the rest skin (m)
CLOSING_RADIUS = 0.015

#: channel values (degrees) of the bind pose that differ from the zero pose
BIND_POSE = {"shoulder_r.abduction": 6.0, "shoulder_l.abduction": 6.0}


@dataclass(frozen=True)
class Resolution:
    """A skin resolution: target vertex count, field grid spacing and bone grid spacing (m)."""

    name: str
    vertices: int
    field_spacing: float
    bone_spacing: float


RESOLUTIONS = {
    "default": Resolution("default", 40000, 0.004, 0.003),
    "coarse": Resolution("coarse", 7000, 0.006, 0.004),
}


def resolution(name: str | Resolution) -> Resolution:
    """The :class:`Resolution` called ``name`` (``default`` or ``coarse``)."""
    if isinstance(name, Resolution):
        return name
    if name not in RESOLUTIONS:
        raise UserError(f"unknown skin resolution {name!r} (choose from "
                        f"{', '.join(RESOLUTIONS)})")
    return RESOLUTIONS[name]


@dataclass
class RestSkin:
    """The rest skin in the bind pose: mesh, regional thickness factor per vertex, bind pose."""

    vertices: np.ndarray  # (V, 3) bind-pose positions
    faces: np.ndarray  # (F, 3)
    factor: np.ndarray  # (V,) regional thickness factor
    bind_values: np.ndarray  # (C,) channel values of the bind pose
    resolution: str


# ------------------------------------------------------------------------------------------------
# regional thickness
# ------------------------------------------------------------------------------------------------

_REGION_KEYS = {"name", "node", "centre", "radii", "factor", "fade"}


@dataclass(frozen=True)
class Region:
    name: str
    node: str
    centre: np.ndarray
    radii: np.ndarray
    factor: float
    fade: float = 1.6


@cache
def _thickness_data() -> dict:
    return yaml.safe_load(resources.files("muscletrace.skin").joinpath(
        "data/thickness.yaml").read_text("utf-8"))


@cache
def thickness_regions() -> tuple[Region, ...]:
    """The packaged thickness regions (right-side ones mirrored to the left)."""
    path = "muscletrace/skin/data/thickness.yaml"
    data = _thickness_data()
    out = []
    for i, spec in enumerate(data.get("regions", [])):
        unknown = set(spec) - _REGION_KEYS
        if unknown:
            raise UserError(f"unknown key {sorted(unknown)[0]!r}", file=path,
                            key=f"regions[{i}]")
        region = Region(spec["name"], spec["node"], np.array(spec["centre"], float),
                        np.array(spec["radii"], float), float(spec["factor"]),
                        float(spec.get("fade", 1.6)))
        out.append(region)
        if region.name.endswith("_r"):
            out.append(Region(mirror_name(region.name), mirror_name(region.node),
                              mirror_points(region.centre), region.radii, region.factor,
                              region.fade))
    return tuple(out)


def _ellipsoid(centre: np.ndarray, radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=3)
    return np.asarray(sphere.vertices) * radii + centre, np.asarray(sphere.faces, np.int64)


def _hull(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    from scipy.spatial import ConvexHull

    hull = ConvexHull(points)
    used = np.unique(hull.simplices)
    remap = np.full(len(points), -1)
    remap[used] = np.arange(len(used))
    v, f = points[used], remap[hull.simplices]
    if signed_volume(v, f) < 0:
        f = f[:, ::-1]
    # ConvexHull does not orient its facets consistently: orient each outward from the centre
    c = v.mean(0)
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    flip = np.einsum("ij,ij->i", n, v[f[:, 0]] - c) < 0
    f[flip] = f[flip][:, ::-1]
    return v, np.ascontiguousarray(f, np.int64)


def filler_meshes(body, frame) -> list[tuple[np.ndarray, np.ndarray]]:
    """World meshes (in ``frame``'s pose) of the soft-tissue fillers of ``thickness.yaml``."""
    data = _thickness_data()
    out = []
    for spec in data.get("fillers", []):
        if "hull" in spec:
            pts = []
            for part in spec["hull"]:
                bone = body.bones[part["bone"]]
                local = bone.mesh.vertices
                keep = np.ones(len(local), bool)
                if "above" in part:
                    keep &= local[:, 1] >= part["above"]
                if "below" in part:
                    keep &= local[:, 1] <= part["below"]
                n = body.bone_nodes[part["bone"]]
                pts.append(local[keep] @ frame.node_rotations[n].T + frame.node_translations[n])
            out.append(_hull(np.concatenate(pts)))
        else:
            n = body.skeleton.node_index[spec["node"]]
            v, f = _ellipsoid(np.array(spec["centre"], float), np.array(spec["radii"], float))
            out.append((v @ frame.node_rotations[n].T + frame.node_translations[n], f))
    return out


def thickness_factor(points: np.ndarray, skeleton, rotations: np.ndarray,
                     translations: np.ndarray) -> np.ndarray:
    """The regional thickness factor f (N,) at world points (N, 3) for node transforms
    (nodes, 3, 3), (nodes, 3): 1 outside every region, the region's factor inside it."""
    up = np.zeros(len(points))
    down = np.zeros(len(points))
    for r in thickness_regions():
        n = skeleton.node_index[r.node]
        local = (points - translations[n]) @ rotations[n]
        s = np.linalg.norm((local - r.centre) / r.radii, axis=1)
        w = np.clip((r.fade - s) / (r.fade - 1.0), 0.0, 1.0)
        w = w * w * (3 - 2 * w)  # smoothstep
        dev = w * (r.factor - 1.0)
        up = np.maximum(up, dev)
        down = np.minimum(down, dev)
    return 1.0 + up + down


# ------------------------------------------------------------------------------------------------
# mesh utilities
# ------------------------------------------------------------------------------------------------


def largest_component(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The connected component with the most faces, with unused vertices dropped."""
    e = edges_of(faces)
    n = len(vertices)
    graph = sparse.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(n, n))
    _, label = sparse.csgraph.connected_components(graph, directed=False)
    face_label = label[faces[:, 0]]
    keep = np.bincount(face_label).argmax()
    faces = faces[face_label == keep]
    used = np.unique(faces)
    remap = np.full(n, -1)
    remap[used] = np.arange(len(used))
    return vertices[used], remap[faces]


def _angles(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Interior angles (F, 3) at each face corner (radians)."""
    p = vertices[faces]
    out = np.empty(faces.shape)
    for k in range(3):
        a = p[:, (k + 1) % 3] - p[:, k]
        b = p[:, (k + 2) % 3] - p[:, k]
        cosv = np.einsum("ij,ij->i", a, b) / np.maximum(
            np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1), 1e-300)
        out[:, k] = np.arccos(np.clip(cosv, -1.0, 1.0))
    return out


def delaunay_flips(vertices: np.ndarray, faces: np.ndarray, rounds: int = 8) -> np.ndarray:
    """Flip interior edges whose opposite angles sum to more than π (intrinsic Delaunay
    criterion), in rounds of independent flips that keep the mesh closed and manifold."""
    faces = faces.copy()
    for _ in range(rounds):
        nf = len(faces)
        he = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
        opp = np.concatenate([faces[:, 2], faces[:, 0], faces[:, 1]])
        hf = np.tile(np.arange(nf), 3)
        n = len(vertices)
        key = he[:, 0] * n + he[:, 1]
        rkey = he[:, 1] * n + he[:, 0]
        order = np.argsort(key)
        twin = order[np.searchsorted(key[order], rkey)]
        first = np.flatnonzero(he[:, 0] < he[:, 1])  # one half-edge per edge
        t = twin[first]
        a, b = he[first, 0], he[first, 1]
        c, d = opp[first], opp[t]
        pa, pb, pc, pd = (vertices[x] for x in (a, b, c, d))

        def angle(p, q, r):  # angle at p in triangle p q r
            u, v = q - p, r - p
            cosv = np.einsum("ij,ij->i", u, v) / np.maximum(
                np.linalg.norm(u, axis=1) * np.linalg.norm(v, axis=1), 1e-300)
            return np.arccos(np.clip(cosv, -1.0, 1.0))

        bad = angle(pc, pa, pb) + angle(pd, pa, pb) > np.pi + 1e-6
        bad &= c != d
        # the new edge (c, d) must not exist already
        ekey = np.sort(he, axis=1)
        existing = np.unique(ekey[:, 0] * n + ekey[:, 1])
        cd = np.minimum(c, d) * n + np.maximum(c, d)
        bad &= ~np.isin(cd, existing)
        # the flip must keep both new triangles oriented like the old ones
        nrm = np.cross(pb - pa, pc - pa) + np.cross(pa - pb, pd - pb)
        n1 = np.cross(pd - pc, pb - pc)
        n2 = np.cross(pa - pc, pd - pc)
        bad &= (np.einsum("ij,ij->i", n1, nrm) > 0) & (np.einsum("ij,ij->i", n2, nrm) > 0)
        cand = np.flatnonzero(bad)
        if not len(cand):
            break
        # independent set: each face takes part in at most one flip per round
        f1, f2 = hf[first[cand]], hf[t[cand]]
        rng = np.random.default_rng(len(cand))
        prio = rng.random(len(cand))
        best = np.full(nf, -1.0)
        np.maximum.at(best, f1, prio)
        np.maximum.at(best, f2, prio)
        ok = (best[f1] == prio) & (best[f2] == prio)
        # and no two flips create the same new edge
        cdk = cd[cand]
        _, first_cd = np.unique(cdk, return_index=True)
        uniq = np.zeros(len(cand), bool)
        uniq[first_cd] = True
        ok &= uniq
        sel = cand[ok]
        if not len(sel):
            break
        # face f1 = (a, b, c) in some rotation, face f2 = (b, a, d): become (c, a, d), (d, b, c)
        a, b, c, d = a[sel], b[sel], c[sel], d[sel]
        faces[hf[first[sel]]] = np.stack([c, a, d], 1)
        faces[hf[t[sel]]] = np.stack([d, b, c], 1)
    return faces


def _neighbour_mean(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Area-weighted mean of the centroids of each vertex's faces (N, 3)."""
    p = vertices[faces]
    centroid = p.mean(1)
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    w = np.repeat(area, 3)
    idx = faces.ravel()
    acc = np.stack([np.bincount(idx, weights=w * np.repeat(centroid[:, k], 3),
                                minlength=len(vertices)) for k in range(3)], 1)
    tot = np.bincount(idx, weights=w, minlength=len(vertices))
    return acc / np.maximum(tot, 1e-300)[:, None]


def relax_on_field(vertices: np.ndarray, faces: np.ndarray, field: GridSDF,
                   iterations: int = 12) -> tuple[np.ndarray, np.ndarray]:
    """Tangential relaxation towards the area-weighted centroids of each vertex's faces,
    re-projected onto the zero level of ``field`` after each step, with Delaunay flips.

    The input (a marching-cubes mesh) is free of self-intersections, and so is the result: after
    every step the mesh is checked; vertices of faces that cross (and their neighbours) go back
    to where they were, then the step's flips are undone, and if the faces still cross the step
    is dropped and the step length halved."""
    from .intersections import intersecting_pairs

    x = vertices.copy()
    n_v = len(x)
    rate = 0.6
    for it in range(iterations):
        target = _neighbour_mean(x, faces)
        n = vertex_normals(x, faces)
        delta = target - x
        delta -= np.einsum("ij,ij->i", delta, n)[:, None] * n
        x_new = x + rate * delta
        for _ in range(2):
            d, g = field.sample(x_new)
            x_new = x_new - d[:, None] * g
        f_new = delaunay_flips(x_new, faces, rounds=4) if it % 2 else faces
        for attempt in range(3):
            pairs = intersecting_pairs(x_new, f_new)
            if not len(pairs):
                break
            if attempt == 0:
                bad = np.zeros(n_v, bool)
                bad[f_new[pairs.ravel()].ravel()] = True
                bad[f_new[bad[f_new].any(1)].ravel()] = True
                x_new[bad] = x[bad]
            elif attempt == 1:
                f_new = faces
        else:
            rate *= 0.5
            continue
        x, faces = x_new, f_new
    return x, faces


# ------------------------------------------------------------------------------------------------
# the build
# ------------------------------------------------------------------------------------------------


def bind_values(skeleton) -> np.ndarray:
    """Channel values (C,) of the bind pose."""
    values = skeleton.zero_pose()[0]
    for name, v in BIND_POSE.items():
        values[skeleton.channel_index[name]] = v
    return values


def _closing(sdf: GridSDF, radius: float) -> np.ndarray:
    """The signed distance to the morphological closing of the solid ``sdf <= 0`` by a ball of
    ``radius`` (voxel-accurate where the closing adds material, ``sdf`` elsewhere)."""
    h = sdf.spacing
    dilated = sdf.values <= radius
    erode = ndimage.distance_transform_edt(dilated) * h
    return np.where(dilated, np.minimum(radius - erode + 0.5 * h, sdf.values), sdf.values)


#: body parts closed separately (so that no two limbs fuse): nodes and closing radius (m); the
#: trunk's hollows (between the ribs, the abdominal muscles, the neck) are spanned widest
PARTS = {
    "trunk": (("pelvis", "lumbar", "thorax", "neck", "head", "clavicle_r", "clavicle_l"), 0.04),
    "arm_r": (("shoulder_r", "elbow_r", "radioulnar_r", "wrist_r"), 0.03),
    "arm_l": (("shoulder_l", "elbow_l", "radioulnar_l", "wrist_l"), 0.03),
    "leg_r": (("hip_r", "knee_r", "ankle_r"), 0.03),
    "leg_l": (("hip_l", "knee_l", "ankle_l"), 0.03),
}


def _part_meshes(body, frame, fillers) -> dict[str, list[tuple[np.ndarray, np.ndarray]]]:
    """Tissue meshes per body part: the bones of its nodes, and the muscles (and fillers) most of
    whose vertices lie nearer to one of its bones than to any other bone (in the bind pose)."""
    from scipy.spatial import cKDTree

    part_of_node = {body.skeleton.node_index[n]: p for p, (nodes, _) in PARTS.items()
                    for n in nodes}
    names = list(frame.bones)
    pts = np.concatenate([frame.bones[n].vertices for n in names])
    label = np.concatenate([np.full(len(frame.bones[n].vertices), body.bone_nodes[n])
                            for n in names])
    tree = cKDTree(pts)
    out: dict[str, list] = {p: [] for p in PARTS}
    for n in names:
        out[part_of_node[body.bone_nodes[n]]].append((frame.bones[n].vertices,
                                                      frame.bones[n].faces))
    for v, f in [(m.vertices, m.faces) for m in frame.muscles.values()] + fillers:
        _, idx = tree.query(v)
        parts = [part_of_node[n] for n in label[idx]]
        values, counts = np.unique(parts, return_counts=True)
        out[str(values[counts.argmax()])].append((v, f))
    return out


def _field(body, res: Resolution) -> tuple[GridSDF, np.ndarray, object]:
    """The rest skin's implicit function on a grid (negative inside the skin), and the bind
    pose's frame."""
    values = bind_values(body.skeleton)
    frame = body.frame(values)
    meshes = [(m.vertices, m.faces) for m in frame.bones.values()]
    meshes += [(m.vertices, m.faces) for m in frame.muscles.values()]
    fillers = filler_meshes(body, frame)
    meshes += fillers
    h = res.field_spacing
    sdf = GridSDF.from_meshes(meshes, h, band=0.08, margin=0.06, near_band=0.01)
    shape = sdf.values.shape
    closed = _closing(sdf, CLOSING_RADIUS)
    for part, group in _part_meshes(body, frame, fillers).items():
        radius = PARTS[part][1]
        lo = np.min([v.min(0) for v, _ in group], axis=0) - 0.06
        hi = np.max([v.max(0) for v, _ in group], axis=0) + 0.06
        i0 = np.clip(np.floor((lo - sdf.origin) / h).astype(int), 0, None)
        i1 = np.minimum(np.ceil((hi - sdf.origin) / h).astype(int) + 1, shape)
        sub = GridSDF(sdf.origin + i0 * h, h, np.empty(tuple(i1 - i0), np.float32), sdf.band)
        grid = np.stack(np.meshgrid(*[sub.origin[a] + h * np.arange(sub.values.shape[a])
                                      for a in range(3)], indexing="ij"), -1).reshape(-1, 3)
        part_sdf = GridSDF.from_meshes(group, h, band=0.08, margin=0.06, near_band=0.0)
        d, _ = part_sdf.sample(grid)
        sub.values[...] = np.minimum(d, sub.band).reshape(sub.values.shape)
        box = tuple(slice(a, b) for a, b in zip(i0, i1))
        closed[box] = np.minimum(closed[box], _closing(sub, radius))
    # the factor is smooth: evaluate it on a coarser grid and interpolate
    stride = max(1, int(round(0.016 / h)))
    coarse = [np.arange(0, shape[a] + stride, stride) for a in range(3)]
    grid = np.stack(np.meshgrid(*[sdf.origin[a] + h * coarse[a] for a in range(3)],
                                indexing="ij"), -1).reshape(-1, 3)
    fc = thickness_factor(grid, body.skeleton, frame.node_rotations,
                          frame.node_translations).reshape([len(c) for c in coarse])
    fine = np.meshgrid(*[np.arange(shape[a]) / stride for a in range(3)], indexing="ij")
    f = ndimage.map_coordinates(fc, fine, order=1, mode="nearest")
    phi = closed - REFERENCE_THICKNESS * f
    phi = ndimage.gaussian_filter(phi.astype(np.float64), sigma=1.0)
    return GridSDF(sdf.origin, h, phi.astype(np.float32), sdf.band), values, frame


def _marching_cubes(field: GridSDF, spacing: float) -> tuple[np.ndarray, np.ndarray]:
    from skimage.measure import marching_cubes

    src = field.values
    h = field.spacing
    extent = (np.array(src.shape) - 1) * h
    shape = np.floor(extent / spacing).astype(int) + 1
    coords = np.meshgrid(*[np.arange(shape[a]) * spacing / h for a in range(3)], indexing="ij")
    vol = ndimage.map_coordinates(src, coords, order=1, mode="nearest").astype(np.float64)
    eps = 1e-3 * spacing
    vol = np.where(np.abs(vol) < eps, np.where(vol < 0, -eps, eps), vol)
    vol[[0, -1]] = vol[:, [0, -1]] = vol[:, :, [0, -1]] = field.band  # close the surface
    verts, faces, _, _ = marching_cubes(vol, level=0.0, spacing=(spacing,) * 3,
                                        allow_degenerate=False)
    verts = verts + field.origin
    verts, faces = largest_component(verts, faces.astype(np.int64))
    if signed_volume(verts, faces) < 0:
        faces = faces[:, ::-1].copy()
    return verts, faces


def build_rest_skin(body, res: str | Resolution = "default") -> RestSkin:
    """Build the rest skin of ``body`` at resolution ``res`` (no caching; see
    :func:`rest_skin`)."""
    res = resolution(res)
    field, values, frame = _field(body, res)
    # marching cubes at the field spacing tells the area; then the spacing for the target count
    v0, f0 = _marching_cubes(field, field.spacing * 1.5)
    spacing = field.spacing * 1.5 * np.sqrt(len(v0) / res.vertices)
    verts, faces = _marching_cubes(field, spacing)
    verts, faces = relax_on_field(verts, faces, field, iterations=12)
    if not is_closed_oriented(faces):
        raise RuntimeError("rest skin: marching cubes gave a mesh that is not closed")
    from .intersections import count_self_intersections

    crossing = count_self_intersections(verts, faces)
    if crossing:
        log.warning("rest skin (%s): %d self-intersecting face pairs", res.name, crossing)
    factor = thickness_factor(verts, body.skeleton, frame.node_rotations, frame.node_translations)
    log.info("rest skin (%s): %d vertices, %d faces", res.name, len(verts), len(faces))
    return RestSkin(verts, faces, factor, values, res.name)


# ------------------------------------------------------------------------------------------------
# caching
# ------------------------------------------------------------------------------------------------


def body_key(body, *extra) -> str:
    """A hash of everything the skin depends on: bone and rest muscle meshes, the skeleton's
    pivots, the thickness regions, the construction version and ``extra``."""
    h = hashlib.sha256()
    h.update(repr((VERSION, REFERENCE_THICKNESS, CLOSING_RADIUS, sorted(BIND_POSE.items()),
                   extra)).encode())
    h.update(body.skeleton.pivots.astype(np.float64).tobytes())
    for name in sorted(body.bones):
        m = body.bones[name].mesh
        h.update(name.encode())
        h.update(np.ascontiguousarray(m.vertices, np.float64).tobytes())
        h.update(np.ascontiguousarray(m.faces, np.int64).tobytes())
    for name in body.muscles:
        model = body.muscles[name]
        h.update(name.encode())
        h.update(np.ascontiguousarray(model.faces, np.int64).tobytes())
        h.update(repr(model.spec).encode())
    h.update(resources.files("muscletrace.skin").joinpath("data/thickness.yaml").read_bytes())
    return h.hexdigest()[:20]


def rest_skin(body, res: str | Resolution = "default") -> RestSkin:
    """The rest skin of ``body`` at ``res``, from the disk cache when it is there."""
    res = resolution(res)
    key = body_key(body, res)
    path = cache_dir() / f"rest-skin-{res.name}-{key}.npz"
    data = load_cached(path)
    if data is not None:
        return RestSkin(data["vertices"], data["faces"], data["factor"], data["bind_values"],
                        res.name)
    skin = build_rest_skin(body, res)
    save_cached(path, {"vertices": skin.vertices, "faces": skin.faces, "factor": skin.factor,
                       "bind_values": skin.bind_values}, stale=f"rest-skin-{res.name}-*.npz")
    return skin


__all__ = ["BIND_POSE", "CLOSING_RADIUS", "REFERENCE_THICKNESS", "RESOLUTIONS", "Resolution",
           "RestSkin", "bind_values", "body_key", "build_rest_skin",
           "delaunay_flips", "largest_component", "relax_on_field", "rest_skin",
           "thickness_factor", "thickness_regions"]
