"""The rest skin: one closed, outward-oriented triangle mesh around the whole body.

Built once per body and resolution, in a *bind pose* (the zero pose with the arms 6° away from
the thighs, so the hands' skin does not fuse with the thighs'):

1. the signed distance ``D`` to the union of all muscle and bone meshes is sampled on a grid
   (:class:`~.queries.GridSDF`);
2. hollows are filled by morphological closings (dilate by r, erode by r; Serra, *Image Analysis
   and Mathematical Morphology*, 1982), the rolling-ball picture of a membrane spanning the gaps
   between muscles: each body part (:data:`PARTS`) is closed on its own, with a radius of 3-4 cm,
   so that no two limbs fuse, and the whole body with :data:`CLOSING_RADIUS`; soft-tissue
   fillers from ``thickness.yaml`` join the tissue first (the thoracic and abdominal organs, the
   throat; the face's eyes, nose, lips, tongue, cheeks and ears). In the *relief* regions of
   ``thickness.yaml`` (the face) the whole-body closing fades out and only the head's own 6 mm
   closing applies, so the nose, brow, eye sockets and lips are not spanned over;
3. the closed tissue is offset by the regional soft-tissue thickness ``t0·f(x)``, where ``t0``
   is the default ``body.skin.thickness`` and ``f`` the regional factor of
   ``skin/data/thickness.yaml``;
4. the iso-surface is extracted by marching cubes (Lorensen & Cline 1987; Lewiner et al. 2003, as
   in scikit-image) at the resolution's grid spacing, the largest
   component is kept, and the triangles are made well shaped by tangential relaxation with
   re-projection onto the iso-surface and Delaunay edge flips (Botsch & Kobbelt, "A remeshing
   approach to multiresolution modeling", SGP 2004, without the topological operations);
5. where the resolution sets :attr:`Resolution.relief_spacing` (the default one), the triangles
   in the relief regions are split in four (red-green refinement, :mod:`.refine`) and their
   vertices put on a field of that spacing there: the face gets about half the edge length of
   the body (3.7 against 7.6 mm), the few thousand extra vertices where the eye looks first.

The result is cached in memory and on disk (``$XDG_CACHE_HOME/muscletrace``, keyed by a hash of
everything it depends on), so the command line starts quickly after the first build.
"""

from __future__ import annotations

import hashlib
import logging
from dataclasses import dataclass
from functools import cache, partial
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
VERSION = 6

#: the soft-tissue thickness the rest skin is built with (``SkinSettings().thickness``)
REFERENCE_THICKNESS = 0.006

#: the relief regions' field is smoothed over this fraction of the rest of the body's smoothing
RELIEF_SMOOTHING = 0.875

#: hollows narrower than about twice this radius are spanned by the rest skin (m)
CLOSING_RADIUS = 0.015

#: channel values (degrees) of the bind pose that differ from the zero pose
BIND_POSE = {"shoulder_r.abduction": 6.0, "shoulder_l.abduction": 6.0}


@dataclass(frozen=True)
class Resolution:
    """A skin resolution: the spacing (m) of the marching-cubes grid (which sets the vertex
    count), the field grid spacing and the bone grid spacing; ``relief_spacing``: the field
    spacing of the relief regions (the face), whose triangles are split in four, or None to
    leave them alone. The spacing is fixed, not derived from a vertex count, so that a change to
    one part of the body (a filler of the face) leaves the mesh of the others as it was."""

    name: str
    spacing: float
    field_spacing: float
    bone_spacing: float
    relief_spacing: float | None = None
    #: in the thin regions (the hands), marching cubes meshes the surface this far (m) further
    #: out, and the relaxation puts the vertices back on the surface: a grid coarser than the
    #: hand is thick would miss it
    thin_dilation: float = 0.0


RESOLUTIONS = {
    # the spacings that gave 40,000 and 7,000 vertices before the face had relief (now 40,480
    # with the face refined, and 6,671 with the hands and toes)
    "default": Resolution("default", 0.00839866, 0.004, 0.003, 0.002),
    "coarse": Resolution("coarse", 0.01982015, 0.006, 0.004, thin_dilation=0.01),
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


def _regions(key: str, factor: bool) -> tuple[Region, ...]:
    """The packaged ellipsoids under ``key`` of ``thickness.yaml`` (right-side ones mirrored to
    the left); ``factor``: whether each carries a thickness factor (else 1)."""
    path = "muscletrace/skin/data/thickness.yaml"
    allowed = _REGION_KEYS if factor else _REGION_KEYS - {"factor"}
    out = []
    for i, spec in enumerate(_thickness_data().get(key, [])):
        unknown = set(spec) - allowed
        if unknown:
            raise UserError(f"unknown key {sorted(unknown)[0]!r}", file=path,
                            key=f"{key}[{i}]")
        region = Region(spec["name"], spec["node"], np.array(spec["centre"], float),
                        np.array(spec["radii"], float), float(spec.get("factor", 1.0)),
                        float(spec.get("fade", 1.6)))
        out.append(region)
        if region.name.endswith("_r"):
            out.append(Region(mirror_name(region.name), mirror_name(region.node),
                              mirror_points(region.centre), region.radii, region.factor,
                              region.fade))
    return tuple(out)


@cache
def thickness_regions() -> tuple[Region, ...]:
    """The packaged thickness regions (right-side ones mirrored to the left)."""
    return _regions("regions", factor=True)


@cache
def relief_regions() -> tuple[Region, ...]:
    """The packaged relief regions, where the whole-body closing fades out."""
    return _regions("relief", factor=False)


@cache
def thin_regions() -> tuple[Region, ...]:
    """The packaged thin regions (the hands), meshed dilated at a coarse resolution."""
    return _regions("thin", factor=False)


def _weight(region: Region, points: np.ndarray, skeleton, rotations: np.ndarray,
            translations: np.ndarray) -> np.ndarray:
    """How much (0..1) of ``region`` applies at world points (N, 3): 1 inside its ellipsoid,
    fading smoothly to 0 at ``fade`` times its radii."""
    n = skeleton.node_index[region.node]
    local = (points - translations[n]) @ rotations[n]
    s = np.linalg.norm((local - region.centre) / region.radii, axis=1)
    w = np.clip((region.fade - s) / (region.fade - 1.0), 0.0, 1.0)
    return w * w * (3 - 2 * w)  # smoothstep


def _rotation(degrees) -> np.ndarray:
    """The rotation by ``degrees`` [x, y, z] about the x, then the y, then the z axis."""
    m = np.eye(3)
    for axis, angle in enumerate(np.radians(np.asarray(degrees, float))):
        c, s = np.cos(angle), np.sin(angle)
        i, j = [a for a in range(3) if a != axis]
        r = np.eye(3)
        r[i, i] = r[j, j] = c
        r[j, i], r[i, j] = s, -s
        if axis == 1:  # about y: z -> x is the positive sense
            r = r.T
        m = r @ m
    return m


def _ellipsoid(centre: np.ndarray, radii: np.ndarray,
               rotate=None) -> tuple[np.ndarray, np.ndarray]:
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=3)
    v = np.asarray(sphere.vertices) * radii
    if rotate is not None:
        v = v @ _rotation(rotate).T
    return v + centre, np.asarray(sphere.faces, np.int64)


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
            sides = [str] + ([mirror_name] if spec["name"].endswith("_r") else [])
            for side in sides:
                pts = []
                for part in spec["hull"]:
                    name = side(part["bone"])
                    local = body.bones[name].mesh.vertices
                    keep = np.ones(len(local), bool)
                    if "above" in part:
                        keep &= local[:, 1] >= part["above"]
                    if "below" in part:
                        keep &= local[:, 1] <= part["below"]
                    if "front" in part:
                        keep &= local[:, 2] >= part["front"]
                    n = body.bone_nodes[name]
                    pts.append(local[keep] @ frame.node_rotations[n].T
                               + frame.node_translations[n])
                out.append(_hull(np.concatenate(pts)))
        else:
            v, f = _ellipsoid(np.array(spec["centre"], float), np.array(spec["radii"], float),
                              spec.get("rotate"))
            sides = [(spec["node"], v)]
            if spec["name"].endswith("_r"):
                sides.append((mirror_name(spec["node"]), mirror_points(v)))
            for i, (node, local) in enumerate(sides):
                n = body.skeleton.node_index[node]
                faces = f[:, ::-1] if i else f  # a mirror image turns the faces inside out
                out.append((local @ frame.node_rotations[n].T + frame.node_translations[n],
                            np.ascontiguousarray(faces)))
    return out


def thickness_factor(points: np.ndarray, skeleton, rotations: np.ndarray,
                     translations: np.ndarray) -> np.ndarray:
    """The regional thickness factor f (N,) at world points (N, 3) for node transforms
    (nodes, 3, 3), (nodes, 3): 1 outside every region, the region's factor inside it."""
    up = np.zeros(len(points))
    down = np.zeros(len(points))
    for r in thickness_regions():
        dev = _weight(r, points, skeleton, rotations, translations) * (r.factor - 1.0)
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
                   iterations: int = 12,
                   moving: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Tangential relaxation towards the area-weighted centroids of each vertex's faces (of the
    ``moving`` vertices only, when given), re-projected onto the zero level of ``field`` after
    each step, with Delaunay flips.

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
        if moving is not None:
            delta[~moving] = 0.0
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
    "head": (("head",), 0.006),
    "trunk": (("pelvis", "lumbar", "thorax", "neck", "clavicle_r", "clavicle_l"), 0.04),
    "arm_r": (("shoulder_r", "elbow_r", "radioulnar_r", "wrist_r"), 0.03),
    "arm_l": (("shoulder_l", "elbow_l", "radioulnar_l", "wrist_l"), 0.03),
    "leg_r": (("hip_r", "knee_r", "ankle_r"), 0.03),
    "leg_l": (("hip_l", "knee_l", "ankle_l"), 0.03),
}


def _part_meshes(body, frame, fillers) -> dict[str, list[tuple[np.ndarray, np.ndarray]]]:
    """Tissue meshes per body part: the bones of its nodes, and the muscles (and fillers) most of
    whose vertices lie nearer to one of its bones than to any other bone (in the bind pose); no
    muscle joins the head, whose small closing is for the face's own relief."""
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
    muscles = [(m.vertices, m.faces) for m in frame.muscles.values()]
    for i, (v, f) in enumerate(muscles + fillers):
        _, idx = tree.query(v)
        parts = np.array([part_of_node[n] for n in label[idx]])
        if i < len(muscles):
            # the muscles of the neck (sternocleidomastoid) span it with the trunk
            parts = parts[parts != "head"] if np.any(parts != "head") else np.array(["trunk"])
        values, counts = np.unique(parts, return_counts=True)
        out[str(values[counts.argmax()])].append((v, f))
    return out


def _field(body, frame, h: float, smooth: float, box=None) -> GridSDF:
    """The rest skin's implicit function (negative inside the skin) on a grid of spacing ``h``
    over the body in the bind pose ``frame``, or over ``box`` (lo, hi) only; smoothed over
    ``smooth`` (m) outside the relief regions and :data:`RELIEF_SMOOTHING` of that inside them."""
    meshes = [(m.vertices, m.faces) for m in frame.bones.values()]
    meshes += [(m.vertices, m.faces) for m in frame.muscles.values()]
    fillers = filler_meshes(body, frame)
    meshes += fillers
    if box is not None:
        meshes = [(v, f) for v, f in meshes
                  if np.all(v.max(0) > box[0]) and np.all(v.min(0) < box[1])]
    sdf = GridSDF.from_meshes(meshes, h, band=0.08, margin=0.06, near_band=0.01, box=box)
    shape = sdf.values.shape
    closed = _closing(sdf, CLOSING_RADIUS)
    rot, trans = frame.node_rotations, frame.node_translations
    grid = _grid_points(sdf.origin, h, shape, 0.012)
    relief = relief_weight(body, frame, grid)
    w = _upsample(relief, sdf.origin, h, shape, 0.012)
    # the face keeps its relief: there only its part's own (small) closing applies
    closed = closed + w * (sdf.values - closed)
    for part, group in _part_meshes(body, frame, fillers).items():
        radius = PARTS[part][1]
        lo = np.min([v.min(0) for v, _ in group], axis=0) - 0.06
        hi = np.max([v.max(0) for v, _ in group], axis=0) + 0.06
        i0 = np.clip(np.floor((lo - sdf.origin) / h).astype(int), 0, None)
        i1 = np.minimum(np.ceil((hi - sdf.origin) / h).astype(int) + 1, shape)
        if np.any(i1 - i0 < 2):
            continue
        sub = GridSDF(sdf.origin + i0 * h, h, np.empty(tuple(i1 - i0), np.float32), sdf.band)
        sub_box = None if box is None else (sub.origin - h, sub.origin + h * (i1 - i0))
        grid = np.stack(np.meshgrid(*[sub.origin[a] + h * np.arange(sub.values.shape[a])
                                      for a in range(3)], indexing="ij"), -1).reshape(-1, 3)
        part_sdf = GridSDF.from_meshes(group, h, band=0.08, margin=0.06, near_band=0.0,
                                       box=sub_box)
        d, _ = part_sdf.sample(grid)
        sub.values[...] = np.minimum(d, sub.band).reshape(sub.values.shape)
        cut = tuple(slice(a, b) for a, b in zip(i0, i1))
        closed[cut] = np.minimum(closed[cut], _closing(sub, radius))
    # the factor is smooth: evaluate it on a coarser grid (finer in the box round the face,
    # whose regions are 1-2 cm across) and interpolate
    step = 0.016 if box is None else 3 * h
    grid = _grid_points(sdf.origin, h, shape, step)
    f = _upsample(thickness_factor(grid, body.skeleton, rot, trans), sdf.origin, h, shape, step)
    raw = (closed - REFERENCE_THICKNESS * f).astype(np.float64)
    phi = ndimage.gaussian_filter(raw, sigma=smooth / h)
    if relief.any():
        # the relief regions are smoothed a little less (their closing leaves no voxel steps to
        # hide); at half the smoothing the skin showed every filler and bone of the face
        sharp = ndimage.gaussian_filter(raw, sigma=RELIEF_SMOOTHING * smooth / h)
        phi = phi + w * (sharp - phi)
    return GridSDF(sdf.origin, h, phi.astype(np.float32), sdf.band)


def _coarse_axes(shape, h: float, step: float) -> list[np.ndarray]:
    stride = max(1, int(round(step / h)))
    return [np.arange(0, shape[a] + stride, stride) for a in range(3)]


def _grid_points(origin: np.ndarray, h: float, shape, step: float) -> np.ndarray:
    """The points (N, 3) of a grid about ``step`` apart over a field grid (origin, spacing h,
    ``shape``), for smooth functions evaluated coarsely and interpolated (:func:`_upsample`)."""
    axes = _coarse_axes(shape, h, step)
    return np.stack(np.meshgrid(*[origin[a] + h * axes[a] for a in range(3)], indexing="ij"),
                    -1).reshape(-1, 3)


def _upsample(values: np.ndarray, origin: np.ndarray, h: float, shape, step: float) -> np.ndarray:
    """``values`` at :func:`_grid_points` interpolated (trilinear) onto the field grid."""
    axes = _coarse_axes(shape, h, step)
    stride = max(1, int(round(step / h)))
    coarse = values.reshape([len(c) for c in axes])
    fine = np.meshgrid(*[np.arange(shape[a]) / stride for a in range(3)], indexing="ij")
    return ndimage.map_coordinates(coarse, fine, order=1, mode="nearest")


def _marching_cubes(field: GridSDF, spacing: float,
                    dilation=None) -> tuple[np.ndarray, np.ndarray]:
    """The largest component of the zero level of ``field`` sampled every ``spacing``, outward;
    ``dilation`` (a function of world points, m) meshes the level that far out instead."""
    from skimage.measure import marching_cubes

    src = field.values
    h = field.spacing
    extent = (np.array(src.shape) - 1) * h
    shape = np.floor(extent / spacing).astype(int) + 1
    coords = np.meshgrid(*[np.arange(shape[a]) * spacing / h for a in range(3)], indexing="ij")
    vol = ndimage.map_coordinates(src, coords, order=1, mode="nearest").astype(np.float64)
    if dilation is not None:
        points = np.stack([c.ravel() for c in coords], 1) * h + field.origin
        vol -= dilation(points).reshape(vol.shape)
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


class _BlendedField:
    """The rest skin's field: ``fine`` inside the relief regions (by their weight), ``coarse``
    elsewhere."""

    def __init__(self, coarse: GridSDF, fine: GridSDF, weight):
        self.coarse, self.fine, self.weight = coarse, fine, weight

    def sample(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d, g = self.coarse.sample(points)
        w = self.weight(points)
        near = np.flatnonzero(w > 0)
        if len(near):
            df, gf = self.fine.sample(points[near])
            d[near] += w[near] * (df - d[near])
            g[near] += w[near, None] * (gf - g[near])
        return d, g


def _regions_weight(body, frame, regions: tuple[Region, ...]):
    """The largest weight (0..1) of ``regions`` at world points, in the bind pose ``frame`` (a
    function)."""

    def weight(points: np.ndarray) -> np.ndarray:
        w = np.zeros(len(points))
        for r in regions:
            w = np.maximum(w, _weight(r, points, body.skeleton, frame.node_rotations,
                                      frame.node_translations))
        return w

    return weight


def relief_weight(body, frame, points: np.ndarray) -> np.ndarray:
    """How much (0..1) of the relief regions (the face) applies at world points (N, 3), in the
    bind pose ``frame``."""
    return _regions_weight(body, frame, relief_regions())(points)


def _relief_box(body, frame, margin: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    """A box (lo, hi) round the relief regions, ``margin`` beyond where they fade out."""
    corners = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)
    lo, hi = [], []
    for r in relief_regions():
        n = body.skeleton.node_index[r.node]
        local = r.centre + corners * r.radii * r.fade
        world = local @ frame.node_rotations[n].T + frame.node_translations[n]
        lo.append(world.min(0))
        hi.append(world.max(0))
    return np.min(lo, axis=0) - margin, np.max(hi, axis=0) + margin


def _refine_relief(body, frame, res: Resolution, field: GridSDF, verts: np.ndarray,
                   faces: np.ndarray):
    """Split the faces in the relief regions in four (:mod:`.refine`), put the new vertices on a
    field of :attr:`Resolution.relief_spacing` there, and relax the refined triangles."""
    from .refine import refine

    weight = partial(relief_weight, body, frame)
    fine = _field(body, frame, res.relief_spacing, res.field_spacing,
                  box=_relief_box(body, frame))
    blended = _BlendedField(field, fine, weight)
    mark = weight(verts[faces].mean(1)) >= 0.5
    r = refine(verts, faces, mark)
    x = r.vertices.copy()
    near = np.flatnonzero(weight(x) > 0)
    for _ in range(3):
        d, g = blended.sample(x[near])
        x[near] -= d[:, None] * g
    # only vertices all of whose faces are red children move tangentially (the others keep the
    # transition between the two sizes in place)
    moving = np.ones(len(x), bool)
    moving[r.faces[~r.red].ravel()] = False
    return relax_on_field(x, r.faces, blended, iterations=8, moving=moving)


def build_rest_skin(body, res: str | Resolution = "default") -> RestSkin:
    """Build the rest skin of ``body`` at resolution ``res`` (no caching; see
    :func:`rest_skin`)."""
    res = resolution(res)
    values = bind_values(body.skeleton)
    frame = body.frame(values)
    field = _field(body, frame, res.field_spacing, res.field_spacing)
    dilation = None
    if res.thin_dilation:
        thin = _regions_weight(body, frame, thin_regions())

        def dilation(points):
            return res.thin_dilation * thin(points)
    verts, faces = _marching_cubes(field, res.spacing, dilation)
    verts, faces = relax_on_field(verts, faces, field, iterations=12)
    if res.relief_spacing is not None:
        verts, faces = _refine_relief(body, frame, res, field, verts, faces)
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
           "delaunay_flips", "largest_component", "relax_on_field", "relief_weight", "rest_skin",
           "thickness_factor", "thickness_regions"]
