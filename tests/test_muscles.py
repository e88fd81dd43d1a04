"""Muscles: anatomy table, volume preservation (the paper's r' = k·r·sqrt(|a|/|b|)), closed meshes,
and length changes that match the reference models."""

import numpy as np
import pytest

from muscletrace.frame import Body
from muscletrace.mesh import is_closed_oriented
from muscletrace.muscles.anatomy import load_anatomy, muscle_names

PINNED = ["deltoid", "pectoralis_major", "latissimus_dorsi", "trapezius", "biceps_brachii",
          "triceps_brachii", "brachialis", "brachioradialis", "forearm_flexors",
          "forearm_extensors", "rectus_abdominis", "external_oblique", "gluteus_maximus",
          "rectus_femoris", "vastus_lateralis", "vastus_medialis", "biceps_femoris",
          "semitendinosus", "gastrocnemius", "soleus", "tibialis_anterior", "sartorius",
          "sternocleidomastoid"]
SHAPES = {"fan": ["deltoid", "pectoralis_major", "latissimus_dorsi", "trapezius",
                  "gluteus_maximus"],
          "fusiform": ["brachialis", "rectus_femoris"],
          "bicipital": ["biceps_brachii", "biceps_femoris", "gastrocnemius"],
          "tricipital": ["triceps_brachii"]}


@pytest.fixture(scope="module")
def body():
    return Body.default()


def random_poses(sk, n, seed):
    rng = np.random.default_rng(seed)
    lo = np.array([c.min for c in sk.channels])
    hi = np.array([c.max for c in sk.channels])
    return rng.uniform(lo, hi, size=(n, len(lo)))


def test_anatomy_has_pinned_muscles_and_shapes():
    names = muscle_names()
    assert len(names) >= 40
    for base in PINNED:
        assert f"{base}_l" in names and f"{base}_r" in names
    specs = {s.name: s for s in load_anatomy()}
    assert set(specs) == set(names)
    for shape, bases in SHAPES.items():
        for base in bases:
            for side in "lr":
                assert specs[f"{base}_{side}"].shape == shape
    assert len(specs["biceps_brachii_r"].paths) == 2
    assert len(specs["triceps_brachii_r"].paths) == 3


def test_left_is_mirror_of_right_at_rest(body):
    """Mirrored muscles occupy the mirrored place (vertex order may differ: the mirror keeps
    rings counter-clockwise, so they start elsewhere)."""
    from scipy.spatial import cKDTree

    fr = body.frame(body.skeleton.zero_pose()[0])
    for base in PINNED:
        right = fr.muscles[f"{base}_r"].vertices
        left = fr.muscles[f"{base}_l"].vertices
        dist, _ = cKDTree(right).query(left * [-1, 1, 1])
        # central landmarks sit within a fraction of a millimetre of the mid-plane; the
        # three-headed triceps places its head rings from the heads' cyclic order, which the
        # mirror starts at another head, so its split region matches to a few millimetres
        assert dist.max() < (5e-3 if base == "triceps_brachii" else 1e-3), base
        assert fr.muscles[f"{base}_l"].volume == pytest.approx(fr.muscles[f"{base}_r"].volume,
                                                               rel=1e-2)


def test_meshes_closed_with_fixed_topology(body):
    poses = random_poses(body.skeleton, 3, seed=1)
    first = body.frame(poses[0])
    for name, mesh in first.muscles.items():
        assert is_closed_oriented(mesh.faces), name
        assert mesh.volume > 0, name
    for values in poses[1:]:
        fr = body.frame(values)
        for name, mesh in fr.muscles.items():
            assert np.array_equal(mesh.faces, first.muscles[name].faces)
            assert np.isfinite(mesh.vertices).all(), name
            assert mesh.attributes["tendon"].shape == (len(mesh.vertices),)
            np.testing.assert_allclose(np.linalg.norm(mesh.attributes["fibre"], axis=1), 1.0,
                                       atol=1e-9)


def test_trimesh_agrees_watertight(body):
    import trimesh

    fr = body.frame(random_poses(body.skeleton, 1, seed=5)[0])
    for name, mesh in fr.muscles.items():
        tm = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
        assert tm.is_watertight and tm.is_winding_consistent, name
        assert tm.volume == pytest.approx(mesh.volume, rel=1e-9)


@pytest.mark.parametrize("k", [1.0, 1.5])
def test_volume_is_k_squared_over_200_random_poses(body, k):
    poses = random_poses(body.skeleton, 200, seed=int(k * 10))
    worst = 0.0
    corrections = {"fan": [], "other": []}
    for values in poses:
        fr = body.frame(values, k=k)
        for name, st in fr.muscle_states.items():
            ratio = st.volume / st.rest_volume
            worst = max(worst, abs(ratio / k**2 - 1.0))
            corrections["fan" if st.shape == "fan" else "other"].append(st.volume_correction)
    assert worst < 0.01
    # The swept-section formula alone nearly keeps the volume of spindle-shaped and
    # multi-headed muscles: their curvature correction stays under 10 %. Fan sheets fold in
    # extreme combined poses (arm overhead with the shoulder girdle raised, neck twisted and
    # bent); there the correction can be large, but it is small in the typical pose.
    other = np.abs(np.array(corrections["other"]) - 1.0)
    fan = np.abs(np.array(corrections["fan"]) - 1.0)
    assert other.max() < 0.10
    assert np.median(other) < 0.01
    assert np.median(fan) < 0.08


def test_radius_scale_is_the_paper_formula(body):
    v = body.skeleton.zero_pose()[0]
    v[body.skeleton.channel_index["elbow_r.flexion"]] = 100
    for k in (1.0, 1.5):
        st = body.frame(v, k=k).muscle_states["brachialis_r"]
        assert st.radius_scale == pytest.approx(
            k * np.sqrt(st.belly_rest_length / st.belly_length), rel=1e-12)
        # tendons keep their length: all of the change is in the belly
        assert st.rest_length - st.length == pytest.approx(
            st.belly_rest_length - st.belly_length, abs=1e-12)


def test_biceps_shortens_and_triceps_lengthens_with_elbow_flexion(body):
    sk = body.skeleton
    out = {}
    for angle in (0, 90):
        v = sk.zero_pose()[0]
        v[sk.channel_index["elbow_r.flexion"]] = angle
        out[angle] = body.frame(v).muscle_states
    shortening = out[0]["biceps_brachii_r"].length - out[90]["biceps_brachii_r"].length
    assert 0.035 <= shortening <= 0.065
    assert out[90]["biceps_brachii_r"].radius_scale > 1.1
    assert out[90]["triceps_brachii_r"].length > out[0]["triceps_brachii_r"].length + 0.01
    assert out[90]["triceps_brachii_r"].radius_scale < 1.0
    assert out[90]["brachialis_r"].length < out[0]["brachialis_r"].length
    # the left arm did not move
    assert out[90]["biceps_brachii_l"].length == pytest.approx(out[0]["biceps_brachii_l"].length)


def test_knee_and_hip_flexion_change_thigh_muscles(body):
    sk = body.skeleton
    v = sk.zero_pose()[0]
    rest = body.frame(v).muscle_states
    v[sk.channel_index["knee_r.flexion"]] = 90
    knee = body.frame(v).muscle_states
    assert knee["vastus_lateralis_r"].length > rest["vastus_lateralis_r"].length
    assert knee["biceps_femoris_r"].length < rest["biceps_femoris_r"].length
    assert knee["semitendinosus_r"].length < rest["semitendinosus_r"].length
    v[:] = 0
    v[sk.channel_index["hip_r.flexion"]] = 90
    hip = body.frame(v).muscle_states
    assert hip["gluteus_maximus_r"].length > rest["gluteus_maximus_r"].length
    assert hip["rectus_femoris_r"].length < rest["rectus_femoris_r"].length
    v[:] = 0
    v[sk.channel_index["ankle_r.dorsiflexion"]] = -40  # plantar flexion
    ankle = body.frame(v).muscle_states
    assert ankle["gastrocnemius_r"].length < rest["gastrocnemius_r"].length
    assert ankle["tibialis_anterior_r"].length > rest["tibialis_anterior_r"].length


def test_per_muscle_k(body):
    v = body.skeleton.zero_pose()[0]
    fr = body.frame(v, k={"biceps_brachii_r": 1.8})
    st = fr.muscle_states["biceps_brachii_r"]
    assert st.k == 1.8
    assert st.volume / st.rest_volume == pytest.approx(1.8**2, rel=1e-3)
    assert fr.muscle_states["biceps_brachii_l"].volume == pytest.approx(
        fr.muscle_states["biceps_brachii_l"].rest_volume, rel=1e-3)


def test_all_muscles_together_match_each_alone(body):
    """Body.frame evaluates every muscle in one batched system; each muscle evaluated on its
    own (a system of one) gives the same state."""
    sk = body.skeleton
    k = {"biceps_brachii_r": 1.7, "deltoid_l": 0.6, "triceps_brachii_l": 2.5}
    for values in random_poses(sk, 3, seed=11):
        fr = body.frame(values, k=k)
        for name, model in body.muscles.items():
            alone = model.evaluate(fr.node_rotations, fr.node_translations, k.get(name, 1.0))
            together = fr.muscle_states[name]
            for f in ("k", "rest_length", "length", "belly_rest_length", "belly_length",
                      "radius_scale", "rest_volume", "volume_correction"):
                assert getattr(together, f) == pytest.approx(getattr(alone, f), rel=1e-12,
                                                             abs=1e-15), (name, f)
            assert together.heads.keys() == alone.heads.keys()
            np.testing.assert_allclose(together.mesh.vertices, alone.mesh.vertices, atol=1e-12)
            assert np.array_equal(together.mesh.faces, alone.mesh.faces)
            for key in ("tendon", "fibre"):
                np.testing.assert_allclose(together.mesh.attributes[key],
                                           alone.mesh.attributes[key], atol=1e-12)


def test_volume_cubics_are_the_mesh_volume(body):
    """Every muscle's faces pair up across edges, and the cubic V(λ) of vertices moving along
    straight lines is the divergence-theorem volume at every λ."""
    from muscletrace.mesh import VolumeCubics, pair_faces, signed_volume

    fr = body.frame(random_poses(body.skeleton, 1, seed=12)[0])
    rng = np.random.default_rng(13)
    meshes = list(fr.muscles.values())
    pairs = [pair_faces(m.faces) for m in meshes]
    assert all(2 * len(p) == len(m.faces) for p, m in zip(pairs, meshes, strict=True))
    start = np.cumsum([0] + [len(m.vertices) for m in meshes])
    base = np.concatenate([m.vertices for m in meshes])
    offsets = rng.normal(scale=0.002, size=base.shape)
    cubic = VolumeCubics(np.concatenate([p + s for p, s in zip(pairs, start[:-1], strict=True)]),
                         np.cumsum([0] + [len(p) for p in pairs[:-1]]), len(base))
    coeffs = cubic(base, offsets, origin=base.mean(0))
    for lam in (0.0, 0.5, 2.0):
        moved = base + lam * offsets
        for i, m in enumerate(meshes):
            own = moved[start[i]:start[i + 1]]
            expected = signed_volume(own - own[0], m.faces)  # about a point of its own
            got = coeffs[i] @ lam ** np.arange(4)
            assert got == pytest.approx(expected, rel=1e-12)


def test_body_far_from_the_origin_keeps_its_volumes(body):
    """Moving the whole body 5 m changes nothing but the position: the volume correction does
    not lose digits to the distance from the origin."""
    sk = body.skeleton
    values = random_poses(sk, 1, seed=14)[0]
    values[[sk.channel_index[f"root.translation[{i}]"] for i in range(3)]] = 0.0
    near = body.frame(values).muscle_states
    values[[sk.channel_index[f"root.translation[{i}]"] for i in range(3)]] = (5.0, -5.0, 5.0)
    far = body.frame(values).muscle_states
    shift = np.array([5.0, -5.0, 5.0])
    for name, st in near.items():
        assert far[name].volume_correction == pytest.approx(st.volume_correction, rel=1e-9)
        assert far[name].volume == pytest.approx(st.volume, rel=1e-9)
        np.testing.assert_allclose(far[name].mesh.vertices - shift, st.mesh.vertices, atol=1e-9)
