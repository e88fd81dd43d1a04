"""The per-frame skin: a thin film over the muscles and bones (Imai & Morita §2.4; METHOD.md §1.5,
§3, §3b).

The film minimises ``E = ε1·E_curv + ε2·E_dist`` over the vertex positions x of the fixed-topology
rest skin:

``E_curv = xᵀ L x``
    the discrete membrane (area) energy with the cotangent Laplacian L of the rest skin (Pinkall &
    Polthier, "Computing discrete minimal surfaces and their conjugates", 1993); its gradient is
    the mean-curvature normal, so lowering it lowers the integrated mean curvature.
``E_dist = Σ_i (g_i·A_i / ℓ²)·(d(x_i) − h_i)²``
    with d the distance to the nearest muscle or bone surface (:mod:`.queries`), h_i the vertex's
    soft-tissue thickness, A_i its rest area and ℓ = :data:`REFERENCE_LENGTH` (which makes the
    two terms commensurable: at the defaults ε1 = 1, ε2 = 10 the film is smooth over about
    ℓ·sqrt(ε1/ε2) ≈ 3 mm and shrinks a limb by about a tenth of a millimetre); g_i is 1 but in
    the face, where it rises to :data:`RELIEF_DISTANCE_GAIN` (the face's skin is held to the
    shape its fillers gave the rest skin).

The minimisation alternates closest points and a linear solve (the "local/global" iteration
of Sorkine & Alexa's ARAP, 2007, here with the distance term linearised at the current closest
points p_i = x_i − (d_i − h_i)·∇d_i): ``(ε1·L + ε2·W) x = ε2·W·p`` with
W = diag(g_i·A_i / ℓ²). The matrix depends only on the body, the resolution and the weights, so
it is factorised once (sparse LU with a nested-dissection ordering) and reused for every frame
and iteration.

The starting guess is linear blend skinning of the rest skin (Magnenat-Thalmann et al. 1988)
with weights that start on the node of each vertex's nearest tissue and are diffused over the
skin surface; the forearm's share between the elbow and the radioulnar (pronation) node is then
spread along the forearm, so a turned forearm twists its skin gradually instead of shearing it
round the limb. The bones are measured on one distance grid per node they ride on, so the hand's
phalanges, on their finger nodes, carry the skin of the fingers round with the grip. Every
vertex is bound to *own* tissue (what it lies over in the bind pose, measured as the frames
measure it: a fan as its whole mesh) and *foreign* tissue (what only comes near in other
poses: the forearm for the skin over the biceps, the thigh for the hand). At the hinges that
fold two limbs onto each other (:data:`CREASE_JOINTS`: elbows and knees) own tissue is cut at
the joint: a vertex's own tissue is only what lies on its side (the side of its nearest tissue
at rest), and the other limb's is foreign to it, however near at rest. The distance term pulls a vertex to its
own tissue's offset surface; a contact rule keeps it on its own side of the bisector between own
and foreign tissue, so two skins pressed together share the gap instead of passing through each
other; and after the solve a hard one-sided projection keeps every vertex out of the tissue
(METHOD.md §3b).

The distance term sees the tissue from the skin's vertices only, so a muscle can come out
through the skin between them (a shortened, thickened deltoid under a raised arm). From the
second iteration on, a muscle vertex outside the skin (ray parity) more than
:data:`COVER_BEYOND` beyond the nearest skin vertices moves the targets of the
:data:`COVER_NEAREST` nearest out along their normals, to hold it their thickness inside; not
where two skins press together, where the contact rule decides.

Optionally (``continuation=True``) a pose is reached from the bind pose in steps of at most 35°
per joint, each carrying the last solution by the bones' incremental motion before re-solving.
Measured here it does not reduce the self-intersections of deep creases and costs 4-6 times as
much, so it is off by default. Either way the result depends only on the pose: frames stay
independent.

Last, a self-contact pass (:mod:`.contact`) finds the skin's own crossing triangles where two
sheets meet and pushes them apart, out of the crease, re-applying the tissue constraints after
each round (:data:`CONTACT_ROUNDS`; the round with the fewest crossings is kept, and the skin
round the faces that still cross is smoothed: :meth:`.SelfContact.relax`). A vertex of a
crossing face counts as pressed from then on, so its floor against the tissue is
:data:`CONTACT_FLOOR`, not half its thickness: the two sheets need that room, and with the
larger floor the constraints pushed them straight back through each other (at the default
resolution this alone took elbow_bend's frame 31 from 433 crossing face pairs to 315, nunchaku's
frame 1 from 952 to 550).

Then every vertex whose bound distance is below :data:`CLEAR_REACH` is checked against the
exact muscle and bone meshes (:mod:`.clearance`), and any inside one moves out of them all: the
tube primitives measure a muscle up to a few millimetres too far out, and where muscle meshes
overlap by 1-2 cm (calf against hamstrings, biceps against brachioradialis) or a fan folds
(pectoralis with the arm across the chest) the film's floors kept from one tissue could leave
the skin inside another (coarse, every third bundled frame: 241 vertices more than 1 mm inside
and up to 8.8 mm deep before this check, none and under 0.01 mm after).

What this does not do (measured, see the tests marked xfail): deep creases (150° knee, the
chambered kick, the guard's elbows at the default resolution) still leave crossing face pairs:
at the 150° knee the calf's and the hamstrings' muscle meshes themselves overlap by 1-2 cm, and
moving single vertices out of the other sheet, as tried, only folds the triangles into more
crossings.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse
from scipy.sparse import linalg as sla
from scipy.spatial import cKDTree

from ..mesh import Mesh, cross3, is_closed_oriented, vertex_adjacency, vertex_normals
from .clearance import RigidBones, Tissue, clear_tissue
from .contact import CrossingTracker, SelfContact
from .queries import (KIND_BONE, KIND_SHEET, KIND_TUBE, Binding, FrameQuery, RayParity,
                      TissueModel, candidate_pairs, merge_queries)
from .rest import RestSkin, relief_weight, resolution, rest_skin

log = logging.getLogger(__name__)

#: length (m) that makes the curvature and distance terms commensurable (see the module doc)
REFERENCE_LENGTH = 0.01

#: bump when the binding or the bone grids change, so stale disk caches are ignored
BINDING_VERSION = 17

#: in the relief regions (the face: rigid on the skull, its skin held by retaining ligaments
#: and shaped by the rest skin's fillers) the distance term weighs this many times more, so the
#: membrane keeps the nose, lips and eyelids the rest skin gave them (at 1 it moved the face's
#: vertices 0.4 mm on average and the nose tip 3.3 mm, blunting it; at 10, 0.06 and 0.6 mm)
RELIEF_DISTANCE_GAIN = 10.0

#: outer iterations (closest points -> solve) per step
ITERATIONS = 2

#: vertices nearer the tissue than this fraction of their thickness are projected out
FLOOR_FRACTION = 0.5

#: no vertex aims nearer the tissue than this (m): where the rest skin itself cuts into a bone
#: (the coarse skin's triangles across a thumb) its rest distance is no thickness to keep
MIN_THICKNESS = 0.0005

#: whether the skin over two tissues in contact is kept on its own side of their bisector
CONTACT = True

#: where two skins are pressed together, a vertex may come this near (m) to its own tissue
CONTACT_FLOOR = 0.0001

#: tissue that comes through the skin further than this (m) beyond the nearest skin vertex is
#: covered (:meth:`SkinModel._coverage`): the skin there moves out over it
COVER_BEYOND = 0.003

#: ... by this many skin vertices nearest to each such tissue point
COVER_NEAREST = 4

#: rounds of the self-contact pass (crossing sheets pushed apart, then the tissue constraints;
#: coarse, six hard frames: 859 crossing face pairs left after 4 rounds, 761 after 6, 747 after 8;
#: 21, 0 and 0 of them at the 140° elbow)
CONTACT_ROUNDS = 6

#: the vertices whose bound distance to the tissue is below this (m, by kind of mesh) are
#: checked against the exact meshes last (:mod:`.clearance`). The bones' grids are exact to
#: within a millimetre, the tubes' distance is a few millimetres too far out (:mod:`.queries`),
#: and a vertex need not be bound to every muscle it can sink into (coarse, every third bundled
#: frame: the vertices found inside a bone were at most 0.72 mm from the tissue by the bound
#: distance, inside a muscle 17.8 mm)
CLEAR_REACH = {"bone": 0.004, "muscle": 0.025}

#: a twist (the forearm's pronation): the node that holds, the node that turns about the limb's
#: axis, the node at the segment's far end; the skin's weight is spread along the segment
TWIST_SEGMENTS = ("elbow", "radioulnar", "wrist")

#: hinge joints whose flexion folds two limbs' skins onto each other (inner elbow, back of the
#: knee): a skin vertex's own tissue is only the tissue on its side of such a joint
CREASE_JOINTS = ("elbow_r", "elbow_l", "knee_r", "knee_l")

#: poses (channel -> degrees) at which the binding looks for tissue that can come near the skin
BINDING_POSES = (
    {},
    {"elbow_r.flexion": 145, "elbow_r.pronation": -75, "elbow_l.flexion": 145,
     "elbow_l.pronation": -75},
    {"elbow_r.flexion": 90, "elbow_l.flexion": 90},
    {"knee_r.flexion": 150, "knee_l.flexion": 150},
    {"knee_r.flexion": 80, "knee_l.flexion": 80},
    {"hip_r.flexion": 110, "hip_l.flexion": 110, "knee_r.flexion": 120, "knee_l.flexion": 120},
    {"shoulder_r.abduction": 100, "shoulder_r.rotation": -80, "elbow_r.flexion": 100,
     "shoulder_l.abduction": 100, "shoulder_l.rotation": -80, "elbow_l.flexion": 100},
    {"shoulder_r.flexion": 150, "shoulder_l.flexion": 150},
    # the arm across the chest, and held in against the side with the elbow bent (nunchaku's
    # guard): without them the skin of the upper arm did not see the pectoralis, nor the chest's
    # the triceps, and sank into them (coarse: nunchaku frame 40, 27 -> 5.6 mm; frame 58,
    # 12 -> 6.5 mm)
    {"shoulder_r.flexion": 45, "shoulder_r.abduction": -30, "shoulder_r.rotation": 20,
     "elbow_r.flexion": 75, "shoulder_l.flexion": 45, "shoulder_l.abduction": -30,
     "shoulder_l.rotation": 20, "elbow_l.flexion": 75},
    {"shoulder_r.flexion": 20, "shoulder_r.abduction": -25, "shoulder_r.rotation": 30,
     "elbow_r.flexion": 90, "shoulder_l.flexion": 20, "shoulder_l.abduction": -25,
     "shoulder_l.rotation": 30, "elbow_l.flexion": 90},
    # the chin tucked and turned (a fighting guard), and the hips extended (the standing leg of a
    # kick): the skin under the jaw sank into the neck's muscles, the buttock's into the
    # hamstrings (coarse, knee_kick frame 19: 11.3 -> 3.7 mm)
    {"neck.flexion": 25, "head.flexion": 15, "neck.rotation": -25, "head.rotation": -15},
    {"neck.flexion": 25, "head.flexion": 15, "neck.rotation": 25, "head.rotation": 15},
    {"hip_r.flexion": -25, "hip_l.flexion": -25},
    {"shoulder_r.abduction": 0, "shoulder_l.abduction": 0},
)

#: a primitive is bound to a vertex when it comes within this distance (m, by primitive kind) of
#: the vertex's nearest primitive in some binding pose: muscle tubes 8 mm (which decides the
#: muscles: the vertex is then measured against all of each one's segments); bone nodes 3 cm; a
#: fan's sheet points 3.5 cm, since a thick fan (gluteus, pectoralis) slides and thickens under
#: the skin (with k), so the sheet point nearest a vertex changes with the pose
BIND_MARGIN = {KIND_BONE: 0.03, KIND_TUBE: 0.008, KIND_SHEET: 0.035}

#: ... or when it comes within this distance of the vertex at all (creases: the other limb's
#: tissue must be seen by the whole crease, not only by the vertices deepest inside it; and a
#: muscle under another, as the brachialis under the biceps, must be seen where the skin in a
#: crease is pressed down to it: at 2 cm, 626 vertices of eight frames of the bundled motions
#: ended more than 1 mm inside tissue, at 3 cm 496)
BIND_REACH = 0.03


def _nested_dissection(adjacency: sparse.csr_matrix, points: np.ndarray,
                       leaf: int = 64) -> np.ndarray:
    """A fill-reducing elimination order by geometric nested dissection (George 1973): split the
    vertices at the median of the longest axis, order both halves recursively, the separator
    (vertices of one half adjacent to the other) last."""
    n = len(points)
    out: list[np.ndarray] = []
    stack = [(np.arange(n), False)]
    while stack:
        idx, emit = stack.pop()
        if emit or len(idx) <= leaf:
            out.append(idx)
            continue
        p = points[idx]
        axis = int(np.argmax(p.max(0) - p.min(0)))
        med = np.median(p[:, axis])
        left, right = idx[p[:, axis] < med], idx[p[:, axis] >= med]
        if not len(left) or not len(right):
            out.append(idx)
            continue
        mask = np.zeros(n, dtype=bool)
        mask[right] = True
        sub = adjacency[left]
        touches = np.asarray(sub.multiply(mask[None, :]).sum(1)).ravel() > 0
        sep, left = left[touches], left[~touches]
        # processed in reverse: left, right, then the separator
        stack.append((sep, True))
        stack.append((right, False))
        stack.append((left, False))
    return np.concatenate(out)


def _in_contact(d_foreign: np.ndarray) -> np.ndarray:
    """Where a vertex has foreign tissue, whose bisector with its own it is kept on its side of
    (:data:`CONTACT`). Held only where the two tissues' distance gradients faced each other
    across the vertex (more than about 100° apart), as it was, the contact left out the rims
    of a crease, where the two limbs meet at an angle and their skins crossed. (This, the
    bisector between the tissues themselves (:meth:`SkinModel._phi`), the own tissue cut at
    the elbows and knees and six contact rounds instead of four together: coarse, six hard
    frames, 1036 -> 761 crossing face pairs; every third bundled frame 6428 -> 4229; eight
    frames at 40k vertices 4962 -> 4972.)"""
    return np.isfinite(d_foreign) & CONTACT


def _contact_step(deficit: np.ndarray, gphi: np.ndarray, limit: float = 0.01) -> np.ndarray:
    """A Newton step along ∇φ = g_foreign − g_own that raises φ by ``deficit``, at most
    ``limit`` long."""
    n2 = np.maximum(np.einsum("ij,ij->i", gphi, gphi), 0.5)
    step = (deficit / n2)[:, None] * gphi
    length = np.linalg.norm(step, axis=1, keepdims=True)
    return step * np.minimum(1.0, limit / np.maximum(length, 1e-12))


def _primitive_node(tm: TissueModel, pose, kind: np.ndarray, prim: np.ndarray) -> np.ndarray:
    """The skeleton node each primitive moves with: a bone's own node; for a muscle segment or
    sheet point, the node of the bone nearest to it in ``pose``."""
    centre = np.zeros((len(kind), 3))
    tube, sheet = kind == KIND_TUBE, kind == KIND_SHEET
    seg = tm.segments[prim[tube]]
    centre[tube] = 0.5 * (pose.centre[seg[:, 0]] + pose.centre[seg[:, 1]])
    centre[sheet] = pose.sheet_point[prim[sheet]]
    out = np.asarray(prim).copy()
    muscle = tube | sheet
    best = np.full(int(muscle.sum()), np.inf)
    pts = centre[muscle]
    node = np.zeros(len(pts), dtype=np.int64)
    for n in tm.bone_nodes:
        local = (pts - pose.translations[n]) @ pose.rotations[n]
        d, _ = tm.grids[n].sample(local)
        better = d < best
        best[better] = d[better]
        node[better] = n
    out[muscle] = node
    return out


def cotangent_laplacian(vertices: np.ndarray, faces: np.ndarray) -> sparse.csr_matrix:
    """The cotangent Laplacian L (positive semi-definite, rows summing to zero) with
    ``xᵀLx = Σ_edges w_ij·|x_i − x_j|²``, ``w_ij = (cot α + cot β)/2`` clamped at zero."""
    n = len(vertices)
    p = vertices[faces]
    rows, cols, vals = [], [], []
    for k in range(3):
        i, j, o = faces[:, (k + 1) % 3], faces[:, (k + 2) % 3], k
        u = p[:, (k + 1) % 3] - p[:, o]
        v = p[:, (k + 2) % 3] - p[:, o]
        cot = np.einsum("ij,ij->i", u, v) / np.maximum(np.linalg.norm(cross3(u, v), axis=1),
                                                       1e-300)
        rows += [i, j]
        cols += [j, i]
        vals += [0.5 * cot, 0.5 * cot]
    w = sparse.coo_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                          shape=(n, n)).tocsr()
    w.data = np.maximum(w.data, 0.0)
    return (sparse.diags(np.asarray(w.sum(1)).ravel()) - w).tocsr()


def vertex_areas(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """A third of the area of each vertex's faces (barycentric areas)."""
    p = vertices[faces]
    area = 0.5 * np.linalg.norm(cross3(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    return np.bincount(faces.ravel(), weights=np.repeat(area / 3.0, 3), minlength=len(vertices))


@dataclass
class FilmResult:
    """One frame's skin and the numbers behind it."""

    vertices: np.ndarray
    faces: np.ndarray
    distance: np.ndarray  # (V,) signed distance to the nearest tissue (bound query)
    energy: float
    energy_curvature: float
    energy_distance: float
    initial_energy: float
    iterations: int
    stats: dict = field(default_factory=dict)
    #: seconds spent per stage: ``start`` (tissue pose, starting guess and its query), ``film``
    #: (closest points, solves and the tissue constraints), ``contact`` (the self-contact pass),
    #: ``clearance`` (the check against the exact tissue meshes, :mod:`.clearance`)
    timings: dict = field(default_factory=dict)

    @property
    def mesh(self) -> Mesh:
        return Mesh(self.vertices, self.faces)


class SkinModel:
    """The skin of one body at one resolution: rest mesh, tissue primitives, binding, skinning
    weights, Laplacian and (per pair of weights) the factorised system.

    Build it once (``SkinModel.get(body, "default")`` caches it per process) and call
    :meth:`solve` per frame.
    """

    _instances: dict = {}

    @classmethod
    def get(cls, body, res: str = "default") -> SkinModel:
        key = (id(body), resolution(res).name)
        if key not in cls._instances:
            cls._instances[key] = cls(body, res)
        return cls._instances[key]

    def __init__(self, body, res: str = "default", rest: RestSkin | None = None):
        from ..cache import cache_dir, load_cached, save_cached
        from .rest import body_key

        self.body = body
        self.res = resolution(res)
        self.rest = rest or rest_skin(body, self.res)
        self.faces = self.rest.faces
        v0 = self.rest.vertices
        n = len(v0)
        self.adjacency = vertex_adjacency(self.faces, n)
        key = body_key(body, self.res, "binding", BINDING_VERSION, len(v0), float(v0.sum()))
        path = cache_dir() / f"skin-binding-{self.res.name}-{key}.npz"
        data = load_cached(path)
        grids = None
        if data is not None:
            from .queries import GridSDF

            grids = {int(k[5:]): GridSDF(data[f"go{k[5:]}"], float(data[f"gs{k[5:]}"]),
                                         data[k], float(data[f"gb{k[5:]}"]))
                     for k in data if k.startswith("grid_")}
        self.tissue = TissueModel(body, bone_spacing=self.res.bone_spacing, grids=grids)
        bind = body.frame(self.rest.bind_values)
        self.bind_rotations = bind.node_rotations
        self.bind_translations = bind.node_translations
        if data is None:
            weights, nodes = self._skinning_weights(v0, bind)
            self.weight_nodes, self.weights = nodes, weights
            self.binding = self._bind(v0)
            arrays = {"weights": weights, "weight_nodes": nodes, "b_vertex": self.binding.vertex,
                      "b_kind": self.binding.kind, "b_prim": self.binding.prim,
                      "b_own": self.binding.own}
            for k, g in self.tissue.grids.items():
                arrays[f"grid_{k}"] = g.values
                arrays[f"go{k}"] = g.origin
                arrays[f"gs{k}"] = np.array(g.spacing)
                arrays[f"gb{k}"] = np.array(g.band)
            save_cached(path, arrays, stale=f"skin-binding-{self.res.name}-*.npz")
        else:
            self.weights, self.weight_nodes = data["weights"], data["weight_nodes"]
            self.binding = Binding.from_pairs(n, data["b_vertex"], data["b_kind"],
                                              data["b_prim"], data["b_own"])
        # per frame the fans are measured as whole meshes (their sheet points bound them), and
        # a vertex against every segment of each tube muscle it is bound to
        self.binding = self.tissue.whole_muscles(self.tissue.exact_fans(self.binding))
        pose = self.tissue.pose(self._muscle_vertices(bind), self.bind_rotations,
                                self.bind_translations)
        self.binding = self._split_creases(self.binding, pose)
        # rest distance of every vertex: its thickness at the reference thickness
        d0, _ = self.binding.nearest(self.tissue, pose, v0)
        from .rest import REFERENCE_THICKNESS

        self.rest_distance = d0
        self.reference_thickness = REFERENCE_THICKNESS
        self.laplacian = cotangent_laplacian(v0, self.faces)
        self.areas = vertex_areas(v0, self.faces)
        gain = 1.0 + (RELIEF_DISTANCE_GAIN - 1.0) * relief_weight(body, bind, v0)
        self.mass = gain * self.areas / REFERENCE_LENGTH**2
        self.order = _nested_dissection(self.adjacency, v0)
        self.inverse_order = np.argsort(self.order)
        self._factors: dict = {}
        edge = np.linalg.norm(v0[self.faces[:, 0]] - v0[self.faces[:, 1]], axis=1).mean()
        #: the least separation (m) kept between the skin over two different tissues in contact:
        #: half a millimetre plus the sagitta of an edge on a 3 cm radius (so that straight
        #: triangle edges of the two sheets do not cross between their vertices)
        self.gap = 0.0005 + float(edge) ** 2 / (8 * 0.03)
        self.closed = is_closed_oriented(self.faces)
        self.contact = SelfContact(v0, self.faces, self.gap, self.adjacency)
        #: the rigid bones' inside tests for the last check against the exact tissue meshes
        self.rigid_bones = RigidBones(body)

    # -- construction -----------------------------------------------------------------------
    def _muscle_vertices(self, frame) -> np.ndarray:
        return np.concatenate([frame.muscle_states[n].mesh.vertices
                               for n in self.tissue.muscle_names])

    def _skinning_weights(self, v0: np.ndarray, bind) -> tuple[np.ndarray, np.ndarray]:
        """Linear-blend-skinning weights (V, 4) and nodes (V, 4): each vertex starts on the node
        of its nearest tissue (a bone's node; for a muscle, the node of the bone nearest to that
        part of the muscle), and the weights are diffused over the skin surface about 3 cm (not
        through the air, so the thigh takes no weight from the hand hanging beside it); the 4
        largest are kept."""
        tm = self.tissue
        pose = tm.pose(self._muscle_vertices(bind), bind.node_rotations, bind.node_translations)
        pv, pk, pp = candidate_pairs(tm, pose, v0, reach=0.03)
        d, _ = tm.pairs(pose, v0[pv], pk, pp)
        node = _primitive_node(tm, pose, pk, pp)
        order = np.lexsort((d, pv))
        first = order[np.concatenate([[True], pv[order][1:] != pv[order][:-1]])]
        start = np.zeros(len(v0), dtype=np.int64)
        start[pv[first]] = node[first]
        w = np.zeros((len(v0), len(tm.nodes)))
        w[np.arange(len(v0)), start] = 1.0
        edge = np.mean(np.linalg.norm(v0[self.rest.faces[:, 0]] - v0[self.rest.faces[:, 1]],
                                      axis=1))
        steps = int(np.clip((0.03 / edge) ** 2, 2, 60))
        adj = self.adjacency
        deg = np.asarray(adj.sum(1)).ravel()
        for _ in range(steps):
            w = 0.5 * w + 0.5 * (adj @ w) / deg[:, None]
        w = self._spread_twist(v0, w)
        nodes = np.argsort(-w, axis=1)[:, :4]
        top = np.take_along_axis(w, nodes, 1)
        top /= top.sum(1, keepdims=True)
        return top, nodes

    def _spread_twist(self, v0: np.ndarray, w: np.ndarray) -> np.ndarray:
        """The weights ``w`` (V, N) with the :data:`TWIST_SEGMENTS` twist of each side spread
        along its segment: a vertex's weight on the holding and the twisting node together is
        shared by how far along the segment (start node's pivot to end node's pivot, bind pose)
        it lies, smoothly from all on the holding node to all on the twisting one. Split round
        the limb instead (the radius's side on one node, the ulna's on the other) a forearm
        turned 70° sheared its skin into folds that crossed."""
        sk = self.body.skeleton
        t_bind = self.bind_translations
        w = w.copy()
        for side in "rl":
            hold, twist, end = (sk.node_index[f"{n}_{side}"] for n in TWIST_SEGMENTS)
            a, b = t_bind[hold], t_bind[end]
            u = np.clip((v0 - a) @ (b - a) / float((b - a) @ (b - a)), 0.0, 1.0)
            share = u * u * (3.0 - 2.0 * u)
            total = w[:, hold] + w[:, twist]
            w[:, hold], w[:, twist] = total * (1.0 - share), total * share
        return w

    def _lbs(self, rotations: np.ndarray, translations: np.ndarray,
             base: np.ndarray | None = None, from_rot=None, from_trans=None) -> np.ndarray:
        """Linear blend skinning of ``base`` (default the rest skin) from the pose
        (``from_rot``, ``from_trans``; default the bind pose) to (rotations, translations)."""
        base = self.rest.vertices if base is None else base
        fr = self.bind_rotations if from_rot is None else from_rot
        ft = self.bind_translations if from_trans is None else from_trans
        rel_r = rotations @ np.transpose(fr, (0, 2, 1))  # (N, 3, 3)
        rel_t = translations - np.einsum("nij,nj->ni", rel_r, ft)
        out = np.zeros_like(base)
        for k in range(self.weights.shape[1]):
            nk = self.weight_nodes[:, k]
            moved = np.einsum("vij,vj->vi", rel_r[nk], base) + rel_t[nk]
            out += self.weights[:, k: k + 1] * moved
        return out

    def _bind(self, v0: np.ndarray) -> Binding:
        """Pairs (vertex, primitive) that can be the nearest tissue of a vertex: those within
        :data:`BIND_MARGIN` (by kind) of the nearest one in any of :data:`BINDING_POSES`, and,
        for tissue the vertex does not lie over in the bind pose, any within
        :data:`BIND_REACH`.

        A vertex's *own* tissue is the muscles and bone nodes it is bound to in the bind pose
        (the first binding pose), and its nearest bone node; the rest is *foreign*."""
        body, tm = self.body, self.tissue
        sk = body.skeleton
        vs, ks, ps = [], [], []
        own_keys = None
        for spec in BINDING_POSES:
            values = self.rest.bind_values.copy()
            for ch, val in spec.items():
                values[sk.channel_index[ch]] = val
            fr = body.frame(values)
            pose = tm.pose(self._muscle_vertices(fr), fr.node_rotations, fr.node_translations)
            x = self._lbs(fr.node_rotations, fr.node_translations)
            pv, pk, pp = candidate_pairs(tm, pose, x, reach=0.04)
            d = self._bind_distances(pose, x, pv, pk, pp)
            dmin = np.full(len(x), np.inf)
            np.minimum.at(dmin, pv, d)
            margin = np.array([BIND_MARGIN[k] for k in (KIND_BONE, KIND_TUBE, KIND_SHEET)])
            keep = d < dmin[pv] + margin[pk]
            key = pv.astype(np.int64) * 4096 + tm.entity(pk, pp)
            if own_keys is None:
                nearest_bone = np.arange(len(v0)) * 4096 + self.weight_nodes[:, 0]
                own_keys = np.union1d(key[keep], nearest_bone)
            else:
                keep |= (d < BIND_REACH) & ~np.isin(key, own_keys)
            vs.append(pv[keep])
            ks.append(pk[keep])
            ps.append(pp[keep])
        # every vertex keeps at least its nearest bone node
        for node in tm.bone_nodes:
            vs.append(np.flatnonzero(self.weight_nodes[:, 0] == node))
            ks.append(np.full(len(vs[-1]), KIND_BONE))
            ps.append(np.full(len(vs[-1]), node))
        vertex, kind, prim = np.concatenate(vs), np.concatenate(ks), np.concatenate(ps)
        own = np.isin(vertex.astype(np.int64) * 4096 + tm.entity(kind, prim), own_keys)
        return Binding.from_pairs(len(v0), vertex, kind, prim, own)

    def _subtree(self, name: str) -> np.ndarray:
        """Boolean (N,) over the skeleton's nodes: node ``name`` and all below it."""
        nodes = self.body.skeleton.nodes
        sub = np.zeros(len(nodes), bool)
        sub[self.body.skeleton.node_index[name]] = True
        for i, nd in enumerate(nodes):  # parents come before their children
            if nd.parent >= 0 and sub[nd.parent]:
                sub[i] = True
        return sub

    def _split_creases(self, binding: Binding, pose) -> Binding:
        """``binding`` with each vertex's own tissue cut at the :data:`CREASE_JOINTS`: a bone
        or muscle segment is beyond such a joint when the bone nearest it in the bind pose
        (``pose``) is in the joint's subtree (a fan never is), a vertex when its nearest own
        primitive in the bind pose is; the own primitives across a joint from their vertex
        become foreign to it, unless that would leave the vertex no own tissue.

        Bound by the binding's margins (the bones within 3 cm of the nearest tissue, a muscle
        wherever one of its segments is within 8 mm), the skin over the joint took both limbs'
        tissue as its own, so it followed whichever was nearer, and in the flexed crease the
        forearm's skin lay on the biceps as the upper arm's did (coarse, 140° elbow: nearly
        every vertex of the crossing faces had own tissue on both sides of the elbow). Sided by
        its skinning weights instead of its nearest tissue, a vertex along the joint line over
        the other limb's tissue was pushed off it by the contact (up to 1 cm in the bind pose).
        A muscle that crosses the joint is cut with it (the biceps' tendon in the crease is the
        forearm's tissue): cut whole muscles instead, each on the side of most of its segments,
        the 140° elbow kept 50 crossing face pairs (coarse), against none."""
        tm = self.tissue
        kind, prim = binding.kind, binding.prim
        # the node of each muscle segment, once per segment (not per pair: a vertex is bound
        # to every segment of its muscles, 1.6M pairs at the default resolution)
        n_seg = len(tm.segments)
        seg_node = _primitive_node(tm, pose, np.full(n_seg, KIND_TUBE), np.arange(n_seg))

        def nodes(k: np.ndarray, p: np.ndarray) -> np.ndarray:
            """The node of each primitive; -1 for a fan."""
            return np.where(k == KIND_BONE, p, np.where(k == KIND_TUBE, seg_node[
                np.where(k == KIND_TUBE, p, 0)], -1))

        node = nodes(kind, prim)
        # each vertex's nearest own primitive at rest, and the node it moves with
        _, nearest = binding.split(tm, pose, self.rest.vertices, keep=0.0)
        near = nodes(nearest.kind, nearest.prim)
        sel = nearest.own & (near >= 0)
        vertex_node = np.full(binding.n_vertices, -1, dtype=np.int64)
        vertex_node[nearest.vertex[sel]] = near[sel]
        across = np.zeros(len(kind), bool)
        for name in CREASE_JOINTS:
            sub = np.append(self._subtree(name), False)  # index -1: a fan, never beyond
            across |= (node >= 0) & (sub[node] != sub[vertex_node[binding.vertex]])
        demote = binding.own & across
        left = np.zeros(binding.n_vertices, np.int64)
        np.add.at(left, binding.vertex, binding.own & ~demote)
        demote &= left[binding.vertex] > 0
        return Binding(binding.n_vertices, binding.vertex, kind, prim, binding.own & ~demote)

    def _bind_distances(self, pose, x: np.ndarray, pv: np.ndarray, pk: np.ndarray,
                        pp: np.ndarray) -> np.ndarray:
        """Distances of the candidate pairs (pv, pk, pp) at points x as the frames measure them:
        a sheet point by its whole fan (a sheet lens can stand centimetres proud of its fan; so
        measured, the muscle under a vertex could lose its place as the vertex's own tissue)."""
        tm = self.tissue
        d = np.empty(len(pv))
        sheet = pk == KIND_SHEET
        other = np.flatnonzero(~sheet)
        d[other], _ = tm.pairs(pose, x[pv[other]], pk[other], pp[other])
        sheet = np.flatnonzero(sheet)
        if len(sheet):
            fan = tm.sheet_fan[pp[sheet]]
            key, inv = np.unique(pv[sheet].astype(np.int64) * 4096 + fan, return_inverse=True)
            fd, _ = tm.fan_pairs(pose, x[key // 4096], key % 4096)
            d[sheet] = fd[inv]
        return d

    # -- the film ---------------------------------------------------------------------------
    def factor(self, eps1: float, eps2: float):
        """The factorised system matrix ε1·L + ε2·W (cached per pair of weights)."""
        key = (float(eps1), float(eps2))
        if key not in self._factors:
            k = (eps1 * self.laplacian + eps2 * sparse.diags(self.mass)).tocsr()
            o = self.order
            k = k[o][:, o].tocsc()
            lu = sla.splu(k, permc_spec="NATURAL", options={"SymmetricMode": True})
            self._factors[key] = lu
        return self._factors[key]

    def thickness(self, thickness: float) -> np.ndarray:
        """Per-vertex soft-tissue thickness h_i for the motion's ``body.skin.thickness`` t: the
        vertex's distance to the tissue in the bind pose (which the rest skin was built with at
        t0 = :data:`~.rest.REFERENCE_THICKNESS` times the regional factor f, plus whatever the
        closings and fillers added), changed by (t − t0)·f, and at least
        :data:`MIN_THICKNESS`."""
        return np.maximum(self.rest_distance + (thickness - self.reference_thickness)
                          * self.rest.factor, MIN_THICKNESS)

    def energy(self, x: np.ndarray, d: np.ndarray, h: np.ndarray, eps1: float,
               eps2: float) -> tuple[float, float, float]:
        """(E, E_curv, E_dist) of positions x with distances d and thicknesses h."""
        e_curv = float(np.einsum("ij,ij->", x, self.laplacian @ x))
        e_dist = float(np.sum(self.mass * (d - h) ** 2))
        return eps1 * e_curv + eps2 * e_dist, e_curv, e_dist

    @staticmethod
    def _phi(d_own: np.ndarray, d_foreign: np.ndarray) -> np.ndarray:
        """Signed distance (about twice it) from the contact surface between the vertex's own
        tissue and a foreign one, the bisector between the two tissues, positive on the
        vertex's own side.

        It is the same surface for the skins on both sides: two vertices on either side of a
        crease, each with the other's tissue as foreign, are held apart by it. Taken between
        the offset surfaces (own tissue + h against foreign tissue + 4 mm, as it was), the two
        sides' surfaces differed where their thicknesses did, and both skins could stand in the
        band between them."""
        return d_foreign - d_own

    def _pressed(self, q, phi: np.ndarray | None = None) -> np.ndarray:
        """Where the skin is pressed against another part of the body: the vertex is within
        twice :attr:`gap` of the contact surface between its own and a foreign tissue (``phi``,
        from :meth:`_phi`, computed when not given)."""
        do, go, df, gf = q
        phi = self._phi(do, df) if phi is None else phi
        return _in_contact(df) & (phi < 2.0 * self.gap)

    def _targets(self, x: np.ndarray, q, h: np.ndarray,
                 cover: np.ndarray | None = None) -> np.ndarray:
        """Target points p for the solve: each vertex's closest point on its own tissue's offset
        surface (distance h), moved onto its own side of the bisector between its own and any
        foreign tissue (linearised at x), and moved out over any of the tissue points ``cover``
        that the skin at x leaves outside it (:meth:`_coverage`)."""
        do, go, df, gf = q
        p = x - (do - h)[:, None] * go
        gphi = gf - go
        phi = self._phi(do, df) + np.einsum("ij,ij->i", gphi, p - x)
        need = _in_contact(df) & (phi < self.gap)
        if need.any():
            p[need] += _contact_step(self.gap - phi[need], gphi[need])
        if cover is not None:
            v, out, normal = self._coverage(x, cover, h)
            # not where two skins press together (a crease): there the contact rule decides
            free = ~self._pressed(q)[v]
            v, out, normal = v[free], out[free], normal[free]
            short = out - np.einsum("ij,ij->i", p[v] - x[v], normal)
            p[v] += np.maximum(short, 0.0)[:, None] * normal
        return p

    def _coverage(self, x: np.ndarray, tissue: np.ndarray, h: np.ndarray):
        """Where tissue comes through the skin between its vertices: the :data:`COVER_NEAREST`
        skin vertices nearest to each tissue point outside the skin at x (ray parity) that lies
        more than :data:`COVER_BEYOND` beyond them, how far (m) each must move out along its
        normal to hold the farthest of them ``h`` inside, and those normals."""
        outside = np.flatnonzero(~RayParity(x, self.faces).inside(tissue))
        if not len(outside):
            return np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 3))
        _, v = cKDTree(x).query(tissue[outside], k=COVER_NEAREST, workers=2)
        v = v.reshape(len(outside), -1).ravel()
        points = np.repeat(tissue[outside], COVER_NEAREST, axis=0)
        normal = vertex_normals(x, self.faces)[v]
        beyond = np.einsum("ij,ij->i", points - x[v], normal)
        far = beyond > COVER_BEYOND
        v, normal = v[far], normal[far]
        if not len(v):
            return np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 3))
        out = beyond[far] + np.maximum(h[v], 0.0)
        verts, inv = np.unique(v, return_inverse=True)
        most = np.full(len(verts), -np.inf)
        np.maximum.at(most, inv, out)
        first = np.zeros(len(verts), np.int64)
        first[inv[::-1]] = np.arange(len(v))[::-1]
        return verts, most, normal[first]

    def _constrain(self, x: np.ndarray, query: FrameQuery, h: np.ndarray, q, rounds: int = 3,
                   touching: np.ndarray | None = None):
        """Hard one-sided constraints after a solve: every vertex on its own side of the
        bisector between own and foreign tissue (by :attr:`gap`), and no nearer to any tissue
        than its floor (half its thickness, 0.5-3 mm; :data:`CONTACT_FLOOR` where the skin is
        pressed against another part of the body, and for the ``touching`` vertices (boolean,
        V): those of the skin's own sheets that have crossed, which the self-contact pass
        pushes towards their tissue). A vertex held by both slides along the bisector, out of
        the crease. ``q`` is the query at x; only the vertices that move are queried again.
        Returns x and the final query."""
        free_floor = np.minimum(np.clip(FLOOR_FRACTION * h, 0.0005, 0.003), h)
        for _ in range(rounds):
            do, go, df, gf = q
            gphi = gf - go
            phi = self._phi(do, df)
            pressed = self._pressed(q, phi)
            contact = pressed & (phi < self.gap)
            floor = np.where(pressed if touching is None else pressed | touching,
                             CONTACT_FLOOR, free_floor)
            dn = np.minimum(do, df)
            low = dn < floor
            moved = contact | low
            if not moved.any():
                break
            x = x.copy()
            if contact.any():
                x[contact] += _contact_step(self.gap - phi[contact], gphi[contact])
            both = low & contact
            free = low & ~contact
            if free.any():
                gn = np.where((df < do)[:, None], gf, go)
                x[free] += (floor - dn)[free, None] * gn[free]
            if both.any():
                t = go[both] + gf[both]
                u = gphi[both] / np.maximum(np.linalg.norm(gphi[both], axis=1, keepdims=True),
                                            1e-9)
                t -= np.einsum("ij,ij->i", t, u)[:, None] * u
                t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)
                x[both] += (floor - dn)[both, None] * t
            q = self._requery(query, x, q, moved)
        return x, q

    @staticmethod
    def _requery(query: FrameQuery, x: np.ndarray, q, moved: np.ndarray):
        """The query ``q`` with the ``moved`` vertices queried again at x."""
        return merge_queries(q, query(x, mask=moved), moved)

    def _untangle(self, x: np.ndarray, query: FrameQuery, h: np.ndarray, q):
        """Self-contact rounds (:mod:`.contact`): push crossing sheets of the skin apart, then
        re-apply the tissue constraints to the moved vertices. Stops when nothing crosses;
        takes the round with the fewest crossing face pairs (the rounds need not improve
        monotonically where the tissue leaves no room) and smooths the skin round those that
        still cross (:meth:`.SelfContact.relax`); returns it, its query and the rounds run.
        After the first round only the skin round the moved vertices is searched again
        (:class:`.CrossingTracker`)."""
        best = None
        rounds = 0
        tracker = CrossingTracker(self.contact, x)
        pairs = tracker.pairs
        touching = np.zeros(len(x), bool)
        for rounds in range(CONTACT_ROUNDS + 1):
            if best is None or len(pairs) < best[0]:
                best = (len(pairs), x, q, pairs)
            if not len(pairs) or rounds == CONTACT_ROUNDS:
                break
            before = x
            x, moved = self.contact.push(x, pairs)
            # a sheet pushed off another may come as near its tissue as a pressed one: the
            # free floor (half the thickness) would push it straight back through the other
            touching[self.faces[pairs.ravel()].ravel()] = True
            x, q = self._constrain(x, query, h, self._requery(query, x, q, moved),
                                   touching=touching)
            pairs = tracker.update(x, np.any(x != before, axis=1))
        x, moved = self.contact.relax(best[1], best[3])
        return x, self._requery(query, x, best[2], moved), rounds

    def _iterate(self, x: np.ndarray, query: FrameQuery, h: np.ndarray, eps1: float,
                 eps2: float, iterations: int, q=None, cover: np.ndarray | None = None):
        """``iterations`` rounds of closest points -> solve, then the hard constraints; returns
        the positions and the final query (d_own, g_own, d_foreign, g_foreign)."""
        lu = self.factor(eps1, eps2)
        o, io = self.order, self.inverse_order
        q = q if q is not None else query(x)
        for it in range(iterations):
            # cover tissue coming through the skin once the skin is near its solution (the
            # starting guess leaves muscle outside it nearly everywhere)
            p = self._targets(x, q, h, cover if it else None)
            rhs = (eps2 * self.mass)[:, None] * p
            x = lu.solve(rhs[o])[io]
            # only the vertices that moved further than the query's reach since they were last
            # queried in full are queried in full again (after the first solve, most of them
            # far from the bind pose; few near it)
            q = query.refresh(x, partial=True)
        return self._constrain(x, query, h, q)

    def continuation_steps(self, rotations: np.ndarray) -> int:
        """How many continuation steps a pose needs: one per 35° of the largest rotation of a
        node relative to its parent away from the bind pose."""
        sk = self.body.skeleton
        rel = []
        for i, nd in enumerate(sk.nodes):
            if nd.parent < 0:
                continue
            a = rotations[nd.parent].T @ rotations[i]
            b = self.bind_rotations[nd.parent].T @ self.bind_rotations[i]
            c = np.clip((np.trace(a @ b.T) - 1) / 2, -1, 1)
            rel.append(np.degrees(np.arccos(c)))
        return max(1, int(np.ceil(max(rel) / 35.0)))

    def solve(self, frame, eps1: float = 1.0, eps2: float = 10.0, thickness: float = 0.006,
              values: np.ndarray | None = None, continuation: bool = False) -> FilmResult:
        """The skin for one frame (a :class:`muscletrace.frame.Frame` with muscles). ``values``
        are the frame's channel values (default ``frame.channel_values``), needed only when the
        pose is far enough from the bind pose to be reached by continuation."""
        if values is None:
            values = getattr(frame, "channel_values", None)
        t0 = time.perf_counter()
        h = self.thickness(thickness)
        rot, trans = frame.node_rotations, frame.node_translations
        muscles = self._muscle_vertices(frame)
        pose = self.tissue.pose(muscles, rot, trans)
        query = FrameQuery(self.binding, self.tissue, pose)
        x0 = self._lbs(rot, trans)
        q = query.refresh(x0)
        e0 = self.energy(x0, np.minimum(q[0], q[2]), h, eps1, eps2)[0]
        t1 = time.perf_counter()
        steps = self.continuation_steps(rot) if continuation and values is not None else 1
        iterations = 0
        x = x0
        if steps > 1:
            x = self._continue(frame, np.asarray(values, float), steps, h, eps1, eps2)
            iterations += (steps - 1) * ITERATIONS
            q = None
        x, q = self._iterate(x, query, h, eps1, eps2, ITERATIONS, q, cover=muscles)
        t2 = time.perf_counter()
        x, q, contact_rounds = self._untangle(x, query, h, q)
        t3 = time.perf_counter()
        d = np.minimum(q[0], q[2])
        x, cleared = clear_tissue(x, self.faces, Tissue.of_frame(frame, self.rigid_bones),
                                  np.flatnonzero(d < CLEAR_REACH["muscle"]),
                                  {kind: d < reach for kind, reach in CLEAR_REACH.items()})
        if len(cleared):
            moved = np.zeros(len(x), bool)
            moved[cleared] = True
            q = self._requery(query, x, q, moved)
        d = np.minimum(q[0], q[2])
        iterations += ITERATIONS
        e, ec, ed = self.energy(x, d, h, eps1, eps2)
        t4 = time.perf_counter()
        return FilmResult(x, self.faces, d, e, ec, ed, e0, iterations,
                          timings={"start": t1 - t0, "film": t2 - t1, "contact": t3 - t2,
                                   "clearance": t4 - t3})

    def _continue(self, frame, target: np.ndarray, steps: int, h, eps1, eps2) -> np.ndarray:
        """Reach the frame's pose from the bind pose in ``steps`` steps: interpolate the channel
        values, carry the last solution by the bones' incremental motion, re-solve."""
        body = self.body
        x = self.rest.vertices
        prev_r, prev_t = self.bind_rotations, self.bind_translations
        start = self.rest.bind_values
        for s in range(1, steps):
            values = start + (target - start) * (s / steps)
            fr = body.frame(values)
            rot, trans = fr.node_rotations, fr.node_translations
            x = self._lbs(rot, trans, base=x, from_rot=prev_r, from_trans=prev_t)
            pose = self.tissue.pose(self._muscle_vertices(fr), rot, trans)
            x, _ = self._iterate(x, FrameQuery(self.binding, self.tissue, pose), h, eps1, eps2,
                                 ITERATIONS)
            prev_r, prev_t = rot, trans
        return self._lbs(frame.node_rotations, frame.node_translations, base=x, from_rot=prev_r,
                         from_trans=prev_t)


__all__ = ["FilmResult", "ITERATIONS", "REFERENCE_LENGTH", "SkinModel", "cotangent_laplacian",
           "vertex_areas"]
