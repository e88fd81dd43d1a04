"""Bone meshes and landmarks of the default body (muscletrace.body.bones)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from muscletrace.body.bones import (BoneShape, bone_node, default_bones, default_landmarks,
                                    ellipsoid_mesh, read_bone_specs, tube_mesh)
from muscletrace.body.skeleton import default_skeleton, mirror_name
from muscletrace.errors import UserError
from muscletrace.mesh import is_closed_oriented, signed_volume

CENTRAL = {"skull": "head", "mandible": "head", "cervical_spine": "neck",
           "thoracic_spine": "thorax", "rib_cage": "thorax", "lumbar_spine": "lumbar",
           "pelvis": "pelvis"}
SIDED = {"clavicle": "clavicle", "scapula": "clavicle", "humerus": "shoulder", "ulna": "elbow",
         "radius": "radioulnar", "hand": "wrist", "femur": "hip", "patella": "knee",
         "tibia": "knee", "fibula": "knee", "foot": "ankle"}

PINNED_LANDMARKS = {
    "skull": "mastoid occipital_protuberance superior_nuchal_line_lat",
    "cervical_spine": "c7_spinous",
    "thoracic_spine": " ".join(f"t{i}_spinous" for i in range(1, 13)),
    "lumbar_spine": " ".join(f"l{i}_spinous" for i in range(1, 6)) + " thoracolumbar_fascia",
    "rib_cage": "manubrium_top sternum_mid xiphoid costal_5_r costal_6_r costal_7_r rib5_lat_r "
                "rib8_lat_r rib10_lat_r rib12_post_r",
    "pelvis": "iliac_crest_ant_r iliac_crest_mid_r iliac_crest_post_r asis_r aiis_r "
              "pubic_tubercle_r pubic_symphysis ischial_tuberosity_r sacrum_post coccyx "
              "gluteal_surface_r",
    "clavicle_r": "medial mid lateral",
    "scapula_r": "acromion spine_mid spine_root coracoid supraglenoid infraglenoid "
                 "inferior_angle medial_border_mid supraspinous_fossa infraspinous_fossa",
    "humerus_r": "greater_tubercle lesser_tubercle bicipital_groove_top bicipital_groove_bottom "
                 "deltoid_tuberosity shaft_ant_mid shaft_ant_distal shaft_post_prox "
                 "shaft_post_mid shaft_post_distal lateral_supracondylar_ridge "
                 "lateral_epicondyle medial_epicondyle trochlea_ant olecranon_fossa",
    "ulna_r": "olecranon coronoid tuberosity shaft_post_mid head styloid",
    "radius_r": "head tuberosity shaft_lat_mid styloid distal_dorsal",
    "hand_r": "palm_base dorsum_base metacarpal2_base metacarpal3_base knuckle3",
    "femur_r": "head greater_trochanter lesser_trochanter gluteal_tuberosity linea_aspera_prox "
               "linea_aspera_mid linea_aspera_distal shaft_ant_prox shaft_ant_mid shaft_lat_mid "
               "shaft_med_mid intertrochanteric_ant medial_condyle_post lateral_condyle_post "
               "medial_epicondyle lateral_epicondyle patellar_groove adductor_tubercle",
    "patella_r": "superior inferior centre",
    "tibia_r": "tuberosity medial_condyle lateral_condyle pes_anserinus shaft_ant_lat_prox "
               "shaft_lat_mid shaft_post_prox soleal_line shaft_post_mid medial_malleolus",
    "fibula_r": "head shaft_prox shaft_mid lateral_malleolus",
    "foot_r": "calcaneus_post medial_cuneiform first_metatarsal_base navicular "
              "fifth_metatarsal_base heel_bottom toe_tip",
}


def pinned_bones() -> dict[str, str]:
    out = dict(CENTRAL)
    for bone, node in SIDED.items():
        for side in ("_r", "_l"):
            out[bone + side] = node + side
    return out


@pytest.fixture(scope="module")
def bones() -> dict[str, BoneShape]:
    return default_bones()


@pytest.fixture(scope="module")
def skeleton():
    return default_skeleton()


def pivot(skeleton, node: str) -> np.ndarray:
    return skeleton.nodes[skeleton.node_index[node]].pivot


def components(faces: np.ndarray) -> list[np.ndarray]:
    """Face index sets of the edge-connected components."""
    n = int(faces.max()) + 1
    rows = np.concatenate([faces[:, 0], faces[:, 1], faces[:, 2]])
    cols = np.concatenate([faces[:, 1], faces[:, 2], faces[:, 0]])
    graph = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n))
    _, label = connected_components(graph, directed=False)
    face_label = label[faces[:, 0]]
    return [np.flatnonzero(face_label == c) for c in np.unique(face_label)]


# -- primitives ------------------------------------------------------------------------------

def test_ellipsoid_primitive_is_closed_outward_and_has_the_right_volume():
    v, f = ellipsoid_mesh(np.zeros(3), np.array([0.01, 0.02, 0.03]), np.array([10.0, 20, 30]),
                          edge=0.001)
    assert is_closed_oriented(f)
    assert signed_volume(v, f) == pytest.approx(4 / 3 * np.pi * 0.01 * 0.02 * 0.03, rel=0.02)


@pytest.mark.parametrize("closed", [False, True])
def test_tube_primitive_is_closed_and_outward(closed):
    path = np.array([[0.03, 0, 0], [0, 0.01, 0.03], [-0.03, 0, 0], [0, -0.01, -0.03]])
    v, f = tube_mesh(path, np.array([[0.006, 0.003]] * 4), bend=0.002, power=3.0,
                     closed=closed)
    assert is_closed_oriented(f)
    assert signed_volume(v, f) > 0
    assert trimesh.Trimesh(v, f, process=False).is_volume


def test_straight_tube_volume_matches_a_capsule():
    r, length = 0.01, 0.1
    v, f = tube_mesh(np.array([[0, 0, 0], [0, length, 0]]), np.array([[r, r], [r, r]]),
                     edge=0.0005)
    expected = np.pi * r * r * length + 4 / 3 * np.pi * r ** 3
    assert signed_volume(v, f) == pytest.approx(expected, rel=0.01)


# -- the default body --------------------------------------------------------------------------

def test_all_pinned_bones_exist_on_their_nodes(bones):
    for name, node in pinned_bones().items():
        assert name in bones, name
        assert bones[name].node == node
        assert bone_node(name) == node
    assert set(bones) == set(pinned_bones())
    with pytest.raises(KeyError):
        bone_node("tailbone")


def test_every_mesh_is_closed_oriented_and_each_component_has_positive_volume(bones):
    for name, b in bones.items():
        v, f = b.mesh.vertices, b.mesh.faces
        assert np.all(np.isfinite(v)), name
        assert is_closed_oriented(f), name
        tm = trimesh.Trimesh(v, f, process=False)
        assert tm.is_watertight and tm.is_winding_consistent, name
        for comp in components(f):
            assert signed_volume(v, f[comp]) > 1e-9, name
        assert b.mesh.volume > 0


@pytest.mark.parametrize("name", ["hand_r", "hand_l", "femur_r"])
def test_node_meshes_are_the_rigid_pieces_of_the_posed_bone(bones, skeleton, name):
    """Each piece is closed and outward on its own node; placed by that node's transform in a
    closed fist, the pieces are exactly the posed bone's vertices (the skin's tissue model
    measures the hand piece by piece, so it must curl as the bone does)."""
    b = bones[name]
    pieces = b.node_meshes()
    assert [n for n, _ in pieces] == [b.node, *b.segments]
    side = name[-1]
    values = skeleton.zero_pose()[0].copy()
    values[skeleton.channel_index[f"wrist_{side}.grip"]] = 1.0
    pose = skeleton.forward(values)
    rot, trans = pose.rotations[0], pose.translations[0]
    posed = b.posed(rot, trans, skeleton).vertices
    placed = []
    for node, m in pieces:
        assert is_closed_oriented(m.faces) and m.volume > 0, node
        n = skeleton.node_index[node]
        placed.append(m.vertices @ rot[n].T + trans[n])
    np.testing.assert_allclose(np.concatenate(placed), posed, atol=1e-12)
    assert sum(len(m.faces) for _, m in pieces) == len(b.mesh.faces)


def test_left_bones_mirror_the_right_ones(bones):
    for name in bones:
        if not name.endswith("_r"):
            continue
        right, left = bones[name].mesh, bones[mirror_name(name)].mesh
        np.testing.assert_allclose(left.vertices, right.vertices * [-1, 1, 1], atol=1e-9)
        np.testing.assert_array_equal(left.faces, right.faces[:, ::-1])
        assert left.volume == pytest.approx(right.volume, rel=1e-9)


def test_central_bones_are_nearly_symmetric(bones):
    for name in CENTRAL:
        tm = trimesh.Trimesh(bones[name].mesh.vertices, bones[name].mesh.faces, process=False)
        lo, hi = tm.bounds
        assert abs(lo[0] + hi[0]) < 2e-3, name


def test_triangle_budget(bones):
    total = sum(len(b.mesh.faces) for b in bones.values())
    assert 60_000 <= total <= 200_000


def test_meshes_are_cached_and_read_only():
    assert default_bones() is default_bones()
    mesh = default_bones()["humerus_r"].mesh
    with pytest.raises(ValueError):
        mesh.vertices[0, 0] = 1.0


# -- landmarks -----------------------------------------------------------------------------------

def test_pinned_landmarks_exist_for_both_sides():
    marks = default_landmarks()
    for bone, names in PINNED_LANDMARKS.items():
        for mark in names.split():
            assert f"{bone}.{mark}" in marks, f"{bone}.{mark}"
            twin_bone, twin_mark = mirror_name(bone), mirror_name(mark)
            if (twin_bone, twin_mark) != (bone, mark):
                key = f"{twin_bone}.{twin_mark}"
                assert key in marks, key
                np.testing.assert_allclose(marks[key][1], marks[f"{bone}.{mark}"][1] * [-1, 1, 1])
                assert marks[key][0] == twin_bone


def test_landmark_api_shape():
    bone, point = default_landmarks()["humerus_l.greater_tubercle"]
    assert bone == "humerus_l"
    assert point.shape == (3,)
    assert point[0] > 0  # the left side is +x


def test_every_landmark_lies_within_6_mm_of_its_bone(bones):
    by_bone: dict[str, list[tuple[str, np.ndarray]]] = {}
    for name, (bone, p) in default_landmarks().items():
        by_bone.setdefault(bone, []).append((name, p))
    for bone, items in by_bone.items():
        tm = trimesh.Trimesh(bones[bone].mesh.vertices, bones[bone].mesh.faces, process=False)
        pts = np.array([p for _, p in items])
        _, dist, _ = trimesh.proximity.closest_point(tm, pts)
        far = [(n, round(d * 1000, 1)) for (n, _), d in zip(items, dist) if d > 0.006]
        assert not far, far


# -- fit to the skeleton -------------------------------------------------------------------------

def fit_sphere(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Least-squares sphere through points: |x|^2 = 2 c.x + (r^2 - |c|^2)."""
    a = np.column_stack([2 * points, np.ones(len(points))])
    sol, *_ = np.linalg.lstsq(a, (points ** 2).sum(axis=1), rcond=None)
    c = sol[:3]
    return c, float(np.sqrt(sol[3] + c @ c))


@pytest.mark.parametrize("bone,articular", [("humerus_r", (0.8, 0.55, -0.25)),
                                            ("humerus_l", (-0.8, 0.55, -0.25)),
                                            ("femur_r", (0.6, 0.7, 0.3)),
                                            ("femur_l", (-0.6, 0.7, 0.3))])
def test_joint_heads_are_centred_on_their_pivots(bones, bone, articular):
    v = bones[bone].mesh.vertices  # bone-local: the pivot is the origin
    d = np.asarray(articular) / np.linalg.norm(articular)
    r = np.linalg.norm(v, axis=1)
    sel = (r < 0.035) & ((v @ d) > np.cos(np.radians(45)) * r)
    assert sel.sum() > 20
    c, radius = fit_sphere(v[sel])
    assert np.linalg.norm(c) < 0.005
    assert 0.019 < radius < 0.027


def test_long_bones_reach_the_next_joint(bones, skeleton):
    def distance(bone: str, world_point: np.ndarray) -> float:
        b = bones[bone]
        tm = trimesh.Trimesh(b.mesh.vertices, b.mesh.faces, process=False)
        local = world_point - pivot(skeleton, b.node)
        if tm.contains(local[None])[0]:
            return 0.0
        return float(trimesh.proximity.closest_point(tm, local[None])[1][0])

    assert distance("humerus_r", pivot(skeleton, "elbow_r")) < 0.002
    assert distance("ulna_r", pivot(skeleton, "elbow_r")) < 0.016  # wraps round the trochlea
    assert distance("radius_r", pivot(skeleton, "radioulnar_r")) < 0.004
    assert distance("radius_r", pivot(skeleton, "wrist_r")) < 0.012
    assert distance("femur_r", pivot(skeleton, "knee_r")) < 0.002
    assert distance("tibia_r", pivot(skeleton, "ankle_r")) < 0.03
    humerus = bones["humerus_r"].mesh.vertices
    assert 0.32 < humerus[:, 1].max() - humerus[:, 1].min() < 0.36
    femur = bones["femur_r"].mesh.vertices
    assert 0.44 < femur[:, 1].max() - femur[:, 1].min() < 0.48
    for bone, y, lo, hi in (("humerus_r", -0.16, 0.010, 0.013), ("femur_r", -0.22, 0.012, 0.015)):
        m = bones[bone].mesh
        section = trimesh.Trimesh(m.vertices, m.faces, process=False).section(
            plane_origin=[0, y, 0], plane_normal=[0, 1, 0])
        half_widths = np.ptp(section.vertices, axis=0)[[0, 2]] / 2  # shaft radius, x and z
        assert np.all((lo < half_widths) & (half_widths < hi)), (bone, half_widths)


def test_feet_stand_on_the_floor(bones, skeleton):
    for side in ("_r", "_l"):
        b = bones["foot" + side]
        lowest = b.mesh.vertices[:, 1].min() + pivot(skeleton, b.node)[1]
        assert abs(lowest) < 0.002
        v = b.mesh.vertices
        assert v[:, 2].max() > 0.15 and v[:, 2].min() < -0.04  # toes forward, heel behind


def test_ankle_pivot_sits_between_the_malleoli_on_the_talus(bones, skeleton):
    marks = default_landmarks()
    knee, ankle = pivot(skeleton, "knee_r"), pivot(skeleton, "ankle_r")
    medial = marks["tibia_r.medial_malleolus"][1] + knee
    lateral = marks["fibula_r.lateral_malleolus"][1] + knee
    assert lateral[0] < ankle[0] < medial[0]  # the right side's lateral is -x
    assert abs(ankle[0] - 0.5 * (medial[0] + lateral[0])) < 0.01
    foot = bones["foot_r"].mesh.vertices
    column = foot[(np.abs(foot[:, 0]) < 0.006) & (np.abs(foot[:, 2] + 0.002) < 0.006)]
    dome = column[:, 1].max()  # top of the talus above the pivot (local y)
    assert 0.0 < dome < 0.02
    tibia = bones["tibia_r"].mesh.vertices + knee - ankle
    above = tibia[(np.abs(tibia[:, 0]) < 0.006) & (np.abs(tibia[:, 2] + 0.002) < 0.006)]
    assert 0.0 < above[:, 1].min() - dome < 0.01  # joint space under the tibial plafond


def test_bones_of_adjacent_nodes_do_not_interpenetrate(bones, skeleton):
    import manifold3d

    def solid(b: BoneShape):
        v = b.mesh.vertices + pivot(skeleton, b.node)
        return manifold3d.Manifold(manifold3d.Mesh64(
            vert_properties=np.ascontiguousarray(v), tri_verts=b.mesh.faces.astype(np.uint32)))

    parent = {n.name: skeleton.nodes[n.parent].name for n in skeleton.nodes if n.parent >= 0}
    solids = {name: solid(b) for name, b in bones.items()}
    names = sorted(bones)
    checked = 0
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            na, nb = bones[a].node, bones[b].node
            if parent.get(na) != nb and parent.get(nb) != na:
                continue
            checked += 1
            overlap = (solids[a] ^ solids[b]).volume()
            assert overlap < 0.05e-6, (a, b, overlap * 1e6)
    assert checked > 20


# -- data file errors ----------------------------------------------------------------------------

def test_unknown_keys_are_errors_with_file_and_line():
    text = ("bones:\n  humerus_r:\n    node: shoulder_r\n    parts:\n"
            "      - ellipsoid: {centre: [0, 0, 0], radii: [0.02, 0.02, 0.02], colour: red}\n")
    with pytest.raises(UserError) as err:
        read_bone_specs(text, "bones.yaml")
    assert err.value.file == "bones.yaml" and err.value.line == 5
    assert "colour" in str(err.value)


def test_left_bones_are_not_allowed_in_the_data():
    text = ("bones:\n  humerus_l:\n    node: shoulder_l\n    parts:\n"
            "      - ellipsoid: {centre: [0, 0, 0], radii: [0.02, 0.02, 0.02]}\n")
    with pytest.raises(UserError, match="right-side"):
        read_bone_specs(text, "bones.yaml")
