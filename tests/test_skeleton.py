"""Forward kinematics of the default skeleton: known poses put joints where anatomy says."""

import numpy as np
import pytest

from muscletrace.body.skeleton import default_skeleton, euler_xyz


@pytest.fixture(scope="module")
def sk():
    return default_skeleton()


def pose(sk, **values):
    v = sk.zero_pose()
    for name, val in values.items():
        v[0, sk.channel_index[name.replace("__", ".")]] = val
    return sk.joint_positions(sk.forward(v))


def test_zero_pose_is_neutral_standing(sk):
    j = pose(sk)
    assert j["head"][1] > j["neck"][1] > j["thorax"][1] > j["lumbar"][1]
    for side, sign in (("l", 1), ("r", -1)):
        # left is +x; arms hang straight down beside the body
        assert sign * j[f"shoulder_{side}"][0] > 0.15
        assert j[f"shoulder_{side}"][1] > j[f"elbow_{side}"][1] > j[f"wrist_{side}"][1]
        assert j[f"hip_{side}"][1] > j[f"knee_{side}"][1] > j[f"ankle_{side}"][1] > 0.0
    np.testing.assert_allclose(j["shoulder_l"] * [-1, 1, 1], j["shoulder_r"], atol=1e-12)
    assert 1.70 <= sk.height <= 1.80


def test_elbow_flexion_moves_wrist_forward(sk):
    rest = pose(sk)
    bent = pose(sk, elbow_r__flexion=90)
    forearm = np.linalg.norm(rest["wrist_r"] - rest["elbow_r"])
    assert bent["wrist_r"][2] > bent["elbow_r"][2] + 0.9 * forearm
    assert abs(bent["wrist_r"][1] - bent["elbow_r"][1]) < 0.05
    np.testing.assert_allclose(bent["elbow_r"], rest["elbow_r"], atol=1e-12)
    np.testing.assert_allclose(bent["wrist_l"], rest["wrist_l"], atol=1e-12)


def test_hip_flexion_puts_knee_forward_at_hip_height(sk):
    for side in "lr":
        j = pose(sk, **{f"hip_{side}__flexion": 90})
        thigh = 0.42
        assert j[f"knee_{side}"][2] - j[f"hip_{side}"][2] == pytest.approx(thigh, abs=0.01)
        assert j[f"knee_{side}"][1] == pytest.approx(j[f"hip_{side}"][1], abs=0.01)


def test_positive_directions(sk):
    rest = pose(sk)
    # knee flexion: heel toward the buttock (ankle goes backwards)
    assert pose(sk, knee_r__flexion=90)["ankle_r"][2] < rest["knee_r"][2] - 0.3
    # shoulder abduction: arm out to the side (left arm to +x, right arm to -x)
    assert pose(sk, shoulder_l__abduction=90)["elbow_l"][0] > rest["shoulder_l"][0] + 0.25
    assert pose(sk, shoulder_r__abduction=90)["elbow_r"][0] < rest["shoulder_r"][0] - 0.25
    # shoulder flexion: arm forward and up
    assert pose(sk, shoulder_r__flexion=90)["elbow_r"][2] > 0.25
    # trunk flexion bends forward, lateral bends to the left, rotation turns to the left
    assert pose(sk, lumbar__flexion=30)["neck"][2] > rest["neck"][2] + 0.1
    assert pose(sk, lumbar__lateral=30)["neck"][0] > 0.1
    turned = pose(sk, thorax__rotation=30)
    assert turned["shoulder_r"][2] > rest["shoulder_r"][2] + 0.05  # right shoulder comes forward
    # hip abduction moves the thigh outward
    assert pose(sk, hip_l__abduction=30)["knee_l"][0] > rest["knee_l"][0] + 0.15
    # ankle dorsiflexion lifts the toes: a point in front of the ankle rises
    sk_pose = sk.forward(sk.zero_pose())
    v = sk.zero_pose()
    v[0, sk.channel_index["ankle_r.dorsiflexion"]] = 20
    up = sk.forward(v)
    ankle = sk.node_index["ankle_r"]
    toe = np.array([0.0, -0.06, 0.15])
    assert up.transform(ankle, toe)[1] > sk_pose.transform(ankle, toe)[1] + 0.03
    # clavicle elevation raises the shoulder
    assert pose(sk, clavicle_r__elevation=20)["shoulder_r"][1] > rest["shoulder_r"][1] + 0.04


def test_root_translation_and_rotation(sk):
    v = sk.zero_pose()
    v[0, [sk.channel_index[f"root.translation[{i}]"] for i in range(3)]] = [0.1, -0.2, 0.3]
    v[0, [sk.channel_index[f"root.rotation[{i}]"] for i in range(3)]] = [0, 90, 0]
    j = sk.joint_positions(sk.forward(v))
    rest = pose(sk)
    np.testing.assert_allclose(j["root"], rest["root"] + [0.1, -0.2, 0.3], atol=1e-12)
    # turned 90° about +y the body faces +x: the right hip (at -x) moves to +z
    assert j["hip_r"][2] - j["root"][2] == pytest.approx(-rest["hip_r"][0], abs=1e-9)


def test_euler_order_is_x_then_y_then_z():
    r = euler_xyz(np.array([90.0, 90.0, 0.0]))
    # x first maps +y to +z, then y maps +z to +x
    np.testing.assert_allclose(r @ [0, 1, 0], [1, 0, 0], atol=1e-12)


def test_forward_is_vectorised_and_consistent(sk):
    rng = np.random.default_rng(3)
    lo = np.array([c.min for c in sk.channels])
    hi = np.array([c.max for c in sk.channels])
    values = rng.uniform(lo, hi, size=(16, len(lo)))
    batch = sk.forward(values)
    for f in (0, 7, 15):
        single = sk.forward(values[f:f + 1])
        np.testing.assert_allclose(batch.rotations[f], single.rotations[0], atol=1e-12)
        np.testing.assert_allclose(batch.translations[f], single.translations[0], atol=1e-12)
    # rotations stay orthonormal
    r = batch.rotations.reshape(-1, 3, 3)
    np.testing.assert_allclose(r @ r.transpose(0, 2, 1), np.broadcast_to(np.eye(3), r.shape),
                               atol=1e-10)
    # bone lengths (distance between a node and its parent) never change
    par = sk.parents
    kids = np.flatnonzero(par >= 0)
    d = np.linalg.norm(batch.translations[:, kids] - batch.translations[:, par[kids]], axis=2)
    np.testing.assert_allclose(d, np.broadcast_to(np.linalg.norm(sk.offsets[kids], axis=1),
                                                  d.shape), atol=1e-12)
