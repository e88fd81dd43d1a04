"""The nunchaku (muscletrace.props) and the grip that holds it (the ``grip`` DOF, finger nodes).

The bundled nunchaku motion is simulated once per test session (the module cache); the other
checks use short motions built in memory.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from muscletrace.body.bones import default_bones
from muscletrace.body.capsules import default_capsules, segment_distance
from muscletrace.body.skeleton import default_skeleton
from muscletrace.cli import main
from muscletrace.errors import UserError
from muscletrace.mesh import is_closed_oriented
from muscletrace.motion import Motion, load_motion
from muscletrace.props import frame_props, props_record
from muscletrace.props import nunchaku as nun

REPO = Path(__file__).resolve().parents[1]
NUNCHAKU = REPO / "motions" / "nunchaku.yaml"
#: how far (m) a stick may sink into a collision capsule at a frame: contacts are resolved at
#: every substep, a frame samples the state between them
CONTACT_TOLERANCE = 0.003


@pytest.fixture(scope="module")
def motion() -> Motion:
    return load_motion(NUNCHAKU)


@pytest.fixture(scope="module")
def track(motion):
    return nun.track_for(motion)


def still_motion(frames: str = "1-48", **pose) -> Motion:
    """The arm reaching forward, hand still, holding a nunchaku whose free stick hangs clear of
    the body."""
    pose = pose or {"shoulder_r": {"flexion": 45}, "elbow_r": {"flexion": 45},
                    "wrist_r": {"grip": 1, "deviation": -30}}
    return Motion.from_data({"muscletrace": 1, "name": "still", "frames": frames,
                             "keys": [{"frame": 1, "pose": pose}],
                             "props": [{"nunchaku": {"hand": "right"}}]}, "still.yaml")


# -- the simulation ------------------------------------------------------------------------------
def test_the_chain_never_stretches_by_more_than_one_percent(track):
    assert track.max_stretch < 0.01  # every link, at every substep
    links = np.linalg.norm(np.diff(track.chain, axis=1), axis=2)
    length = links.sum(axis=1)
    np.testing.assert_allclose(length, track.spec.chain_length, rtol=0.01)
    assert np.all(links <= track.spec.pitch * 1.01)


def test_the_sticks_stay_rigid(track):
    for ends in (track.stick_a, track.stick_b):
        np.testing.assert_allclose(np.linalg.norm(ends[:, 1] - ends[:, 0], axis=1),
                                   track.spec.stick_length, rtol=1e-3)


def test_the_sticks_never_enter_the_body_or_the_floor(motion, track):
    caps = default_capsules()
    pose = motion.skeleton.forward(motion.channel_values(track.frames))
    a, b = caps.world(pose)  # (F, C, 3)
    r = track.spec.stick_radius
    holding = caps.index("hand_r")
    for name, ends, skip in (("stick_a", track.stick_a, {holding}), ("stick_b", track.stick_b, ())):
        dist = segment_distance(ends[:, None, 0], ends[:, None, 1], a, b)  # (F, C)
        depth = caps.radius[None] + r - dist
        for c in skip:
            depth[:, c] = -1.0
        worst = np.unravel_index(np.argmax(depth), depth.shape)
        assert depth[worst] < CONTACT_TOLERANCE, (
            f"{name} is {depth[worst] * 1e3:.1f} mm inside {caps.names[worst[1]]} at frame "
            f"{track.frames[worst[0]]}")
        assert ends[..., 1].min() > r - CONTACT_TOLERANCE, f"{name} below the floor"


def test_the_simulation_is_deterministic(motion):
    one = nun.simulate(motion, frames=(1, 30))
    two = nun.simulate(motion, frames=(1, 30))
    for field in ("stick_a", "stick_b", "chain", "energy"):
        assert np.array_equal(getattr(one, field), getattr(two, field)), field


def test_with_the_hand_still_the_free_stick_never_gains_energy():
    """Released from horizontal it swings down, hits the arm and settles; its energy (kinetic +
    potential) never rises by more than 5 % from one frame to the next."""
    motion = still_motion()
    spec = nun.NunchakuSpec()
    anchor = nun.simulate(motion, frames=(1, 2)).stick_a[0, 0]
    track = nun.simulate(motion, initial=nun.straight_state(spec, anchor, [0.0, 0.0, 1.0]))
    e = track.energy
    assert np.all(e[1:] <= 1.05 * e[:-1]), np.max(e[1:] / e[:-1])
    assert e[-1] < e[0]  # damping and contacts take energy out
    assert track.max_stretch < 0.01


def test_hanging_still_stays_at_rest():
    track = nun.simulate(still_motion("1-24"))
    tip = track.stick_b[:, 1]
    assert np.ptp(tip, axis=0).max() < 1e-3
    # hanging straight down below the chain end of stick A
    assert tip[-1, 1] < track.stick_a[-1, 0, 1] - 0.35


def test_the_track_is_cached_per_motion(motion, track):
    assert nun.track_for(motion) is track
    heavier = load_motion(NUNCHAKU, overrides=["props.0.nunchaku.chain_length=0.12"])
    assert nun.motion_digest(heavier, 0, nun.frame_span(heavier)) != nun.motion_digest(
        motion, 0, nun.frame_span(motion))


def test_the_track_is_cached_on_disk(tmp_path, monkeypatch):
    """A later process loads the simulation instead of running it again; a damaged cache file
    is simulated again."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    m = still_motion("1-6")
    nun.clear_cache()
    first = nun.track_for(m)
    files = list((tmp_path / "muscletrace").glob("nunchaku-*.npz"))
    assert len(files) == 1
    nun.clear_cache()
    again = nun.track_for(m)
    assert again is not first
    for name in ("frames", "stick_a", "stick_b", "chain", "energy", "stretch"):
        assert np.array_equal(getattr(again, name), getattr(first, name)), name
    assert again.max_stretch == first.max_stretch and again.seconds == first.seconds
    assert np.array_equal(again.final.x, first.final.x)
    files[0].write_bytes(b"not an archive")
    nun.clear_cache()
    redone = nun.track_for(m)
    assert np.array_equal(redone.stick_b, first.stick_b) and redone.seconds != first.seconds
    nun.clear_cache()


# -- the catch ------------------------------------------------------------------------------------
def _in_node_frame(motion, track, joint: str, points: np.ndarray) -> np.ndarray:
    """World points (F, k, 3) at the track's frames in the frame of ``joint``'s node."""
    node = motion.skeleton.node_index[joint]
    pose = motion.skeleton.forward(motion.channel_values(track.frames.astype(float)))
    rot, trans = pose.rotations[:, node], pose.translations[:, node]
    return np.einsum("fji,fkj->fki", rot, points - trans[:, None])


def test_the_caught_stick_rides_with_the_upper_arm(motion, track):
    """The bundled swing ends with stick B caught under the right arm at frame 108: at the catch
    it is pressed between the upper arm and the chest (within 1 cm of both) below the shoulder;
    from then on it is fixed in the upper arm's frame; before, it swung free."""
    catch = motion.props[0].catch
    assert (catch.frame, catch.joint) == (108, "shoulder_r")
    local = _in_node_frame(motion, track, "shoulder_r", track.stick_b)
    k = track.index(catch.frame)
    np.testing.assert_allclose(local[k:], np.broadcast_to(local[k], local[k:].shape), atol=1e-9)
    assert np.abs(local[k - 10] - local[k]).max() > 0.05
    caps = default_capsules()
    pose = motion.skeleton.forward(motion.channel_values(np.array([float(catch.frame)])))
    a, b = caps.world(pose)
    ends = track.stick_b[k]

    def gap(name: str) -> float:
        i = caps.index(name)
        return float(segment_distance(ends[None, 0], ends[None, 1], a[:, i], b[:, i])[0]
                     - caps.radius[i] - track.spec.stick_radius)

    assert gap("upper_arm_r") < 0.01
    assert min(gap("chest_high"), gap("chest_low")) < 0.01
    shoulder = pose.translations[0, motion.skeleton.node_index["shoulder_r"]]
    assert ends.mean(axis=0)[1] < shoulder[1] - 0.05  # hanging below the shoulder joint


def test_the_free_stick_flies_over_the_shoulder_and_down_the_back(motion, track):
    """Frames 80-97 of the bundled swing: stick B flies up over the right shoulder (above the
    head) and falls down the back, the chain over the shoulder (thorax frame: +y up, +z
    forward, the thorax pivot 1.2 m high)."""
    local = _in_node_frame(motion, track, "thorax", track.stick_b)
    flight = local[track.index(86):track.index(92) + 1, 1, 1]
    assert flight.max() > 0.6  # the far end over the head
    chain_end, far_end = local[track.index(96)]
    assert far_end[2] < -0.08 and far_end[1] < 0.3  # down the back
    assert chain_end[1] > 0.3  # the chain over the shoulder


def test_a_catch_the_stick_does_not_reach_is_an_error(tmp_path, capsys):
    """A catch by a body part far from the free stick is refused: a one-line error naming the
    file and the key, exit code 2."""
    data = {"muscletrace": 1, "name": "miss", "frames": "1-12",
            "keys": [{"frame": 1, "pose": {"shoulder_r": {"flexion": 45},
                                           "wrist_r": {"grip": 1}}}],
            "props": [{"nunchaku": {"hand": "right", "catch": {"frame": 6, "joint": "knee_l"}}}]}
    with pytest.raises(UserError) as err:
        nun.simulate(Motion.from_data(data, "miss.yaml"))
    assert re.fullmatch(r"miss\.yaml: props\[0\]\.nunchaku\.catch: at frame 6 stick B is "
                        r"\d+\.\d cm from the body part of knee_l \(capsule shank_l\); a catch "
                        r"must be within 3 cm", str(err.value)), str(err.value)
    path = tmp_path / "miss.yaml"
    path.write_text(yaml.safe_dump(data))
    nun.clear_cache()
    assert main(["inspect", str(path), "-f", "6", "--json", "--no-skin"]) == 2
    out, errtext = capsys.readouterr()
    assert out == "" and len(errtext.strip().splitlines()) == 1
    assert errtext.startswith(f"{path}: props[0].nunchaku.catch: at frame 6 stick B is ")


# -- per-frame props: meshes and the inspect record ------------------------------------------------
def test_frame_props_meshes_and_record(motion, track):
    props = frame_props(motion, 40)
    assert {"nunchaku", "nunchaku_stick_a", "nunchaku_stick_b", "nunchaku_chain"} <= set(props)
    for name in ("nunchaku_stick_a", "nunchaku_stick_b"):
        assert props[name].material == "prop" and is_closed_oriented(props[name].faces)
        assert props[name].volume > 0
    assert props["nunchaku_chain"].material == "prop_metal"
    later = frame_props(motion, 60)
    for name in ("nunchaku_stick_a", "nunchaku_stick_b", "nunchaku_chain"):  # fixed topology
        assert np.array_equal(props[name].faces, later[name].faces)

    class FrameLike:
        pass

    frame = FrameLike()
    frame.props = props
    record = props_record(frame)
    assert set(record) == {"nunchaku"} and set(record["nunchaku"]) == {"stick_a", "stick_b"}
    np.testing.assert_allclose(record["nunchaku"]["stick_b"], track.stick_b[track.index(40)],
                               atol=1e-6)
    json.dumps(record)  # plain JSON


# -- the grip ------------------------------------------------------------------------------------
def _hand(grip: float):
    sk = default_skeleton()
    values = sk.zero_pose()
    values[0, sk.channel_index["wrist_r.grip"]] = grip
    pose = sk.forward(values)
    return default_bones()["hand_r"].posed(pose.rotations[0], pose.translations[0], sk), pose, sk


def test_grip_is_a_fraction_dof_of_both_wrists():
    sk = default_skeleton()
    for side in "rl":
        c = sk.joint_dofs[f"wrist_{side}"]["grip"]
        assert (c.min, c.max, c.unit) == (0.0, 1.0, "fraction")


def test_grip_closes_the_fingers_round_the_held_stick():
    open_hand, _, _ = _hand(0.0)
    fist, pose, sk = _hand(1.0)
    seg = default_bones()["hand_r"].vertex_segment
    palm = open_hand.vertices[seg == 0]
    fingers = seg > 0
    moved = np.linalg.norm(fist.vertices - open_hand.vertices, axis=1)
    assert np.all(moved[~fingers] < 1e-12)  # carpals and metacarpals stay
    assert moved[fingers].max() > 0.03  # fingertips travel centimetres
    # the fingertips come back toward the palm
    tip = np.argmin(open_hand.vertices[:, 1])
    assert np.linalg.norm(fist.vertices[tip] - palm.mean(0)) < 0.7 * np.linalg.norm(
        open_hand.vertices[tip] - palm.mean(0))
    assert is_closed_oriented(fist.faces)
    # stick A, where the simulation holds it, runs through the fist without touching a bone
    spec = nun.NunchakuSpec()
    node = sk.node_index["wrist_r"]
    ends = np.stack(spec.stick_a_local()) @ pose.rotations[0, node].T + pose.translations[0, node]
    axis = (ends[0] - ends[1]) / np.linalg.norm(ends[0] - ends[1])
    rel = fist.vertices - ends[1]
    t = rel @ axis
    along = (t > 0) & (t < spec.stick_length)
    radial = np.linalg.norm(rel - np.outer(t, axis), axis=1)[along]
    assert radial.min() > spec.stick_radius
    # ... and the fingers do wrap it: bones within 3 mm of its surface on several sides
    close = rel[along][radial < spec.stick_radius + 0.003]
    assert len(close) > 10


def test_left_grip_mirrors_the_right():
    sk = default_skeleton()
    values = sk.zero_pose()
    values[0, sk.channel_index["wrist_r.grip"]] = 1.0
    values[0, sk.channel_index["wrist_l.grip"]] = 1.0
    pose = sk.forward(values)
    bones = default_bones()
    right = bones["hand_r"].posed(pose.rotations[0], pose.translations[0], sk)
    left = bones["hand_l"].posed(pose.rotations[0], pose.translations[0], sk)
    np.testing.assert_allclose(left.vertices, right.vertices * [-1, 1, 1], atol=1e-9)


def test_a_finger_node_off_its_joint_is_rejected():
    import copy

    from muscletrace.body import bones as bones_module
    from muscletrace.body.skeleton import Skeleton, default_skeleton_data

    data = copy.deepcopy(default_skeleton_data())
    for node in data["nodes"]:
        if node["name"] == "index_middle_r":
            node["pivot"] = [node["pivot"][0] + 0.004, node["pivot"][1], node["pivot"][2]]
    with pytest.raises(ValueError, match="index_middle_r"):
        bones_module.build_bones(bones_module._default_specs(), Skeleton(data))
