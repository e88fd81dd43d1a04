"""The paper's scenes: the bundled motions (elbow bend, knee kick, nunchaku) validate, stay inside
the body's limits, render at the ci preset, and ``muscletrace figures`` writes every sheet."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from muscletrace.body.bones import default_landmarks
from muscletrace.body.capsules import default_capsules, penetration
from muscletrace.cli import main
from muscletrace.motion import load_motion
from muscletrace.output.exr import read_exr

REPO = Path(__file__).resolve().parents[1]
MOTIONS = sorted((REPO / "motions").glob("*.yaml"))
SCENES = {"elbow_bend": 31, "knee_kick": 11, "nunchaku": 60}
#: soft tissue gives a little: capsules of different body parts may press this far into each
#: other (a fist against the thigh, the chambered thigh against the belly), no farther
SOFT_TISSUE = 0.025


def test_the_pinned_scene_motions_exist():
    assert {p.stem for p in MOTIONS} >= set(SCENES)


@pytest.mark.parametrize("path", MOTIONS, ids=lambda p: p.stem)
def test_every_bundled_motion_validates(path: Path, capsys):
    assert main(["validate", str(path)]) == 0
    assert "ok" in capsys.readouterr().out


@pytest.mark.parametrize("path", MOTIONS, ids=lambda p: p.stem)
def test_no_limb_passes_through_the_body(path: Path):
    """Capsules of different body parts (checked pairs: not the ones meeting at a joint) never
    overlap by more than the soft tissue's give, sampled at quarter frames; the feet stay on or
    above the floor."""
    motion = load_motion(path)
    t = np.linspace(motion.frames[0], motion.frames[-1], 4 * (len(motion.frames) - 1) + 1)
    pose = motion.skeleton.forward(motion.channel_values(t))
    caps = default_capsules()
    depth = penetration(caps, pose)
    f, k = np.unravel_index(np.argmax(depth), depth.shape)
    i, j = caps.checked_pairs()[k]
    assert depth[f, k] < SOFT_TISSUE, (
        f"{caps.names[i]} is {depth[f, k] * 100:.1f} cm into {caps.names[j]} at frame {t[f]:.2f}")
    for y in _foot_points(motion, pose)[..., 1].min(axis=(1, 2)):
        assert y > -0.01


def _foot_points(motion, pose) -> np.ndarray:
    """Heel and toe tip of both feet: (F, 2 feet, 2 points, 3)."""
    marks = default_landmarks()
    out = []
    for side in "rl":
        node = motion.skeleton.node_index[f"ankle_{side}"]
        pts = np.stack([marks[f"foot_{side}.heel_bottom"][1], marks[f"foot_{side}.toe_tip"][1]])
        out.append(np.einsum("fij,kj->fki", pose.rotations[:, node], pts)
                   + pose.translations[:, node, None])
    return np.stack(out, axis=1)


def test_the_knee_kick_chambers_high_and_extends_from_a_planted_support_leg():
    motion = load_motion(REPO / "motions" / "knee_kick.yaml")
    assert motion.body.k == 1.5 and motion.frames == tuple(range(1, 32))
    values = motion.channel_values(np.arange(1, 32))
    c = motion.skeleton.channel_index
    hip, knee = values[:, c["hip_r.flexion"]], values[:, c["knee_r.flexion"]]
    assert hip.max() >= 110 and knee[10] > 120  # frame 11: chambered toward the chest
    assert knee[17:21].min() < 20 and hip[17:21].min() > 95  # frames 18-21: extended, up high
    assert knee[0] < 45 and knee[30] < 45  # a stance before and after
    assert values[:, c["lumbar.flexion"]].min() < -5  # the trunk leans back over the kick
    pose = motion.skeleton.forward(values)
    support = _foot_points(motion, pose)[:, 1]  # left foot: planted throughout
    assert np.ptp(support[..., [0, 2]], axis=0).max() < 0.015
    kick = _foot_points(motion, pose)[:, 0]
    assert kick[..., 1].max() > 1.2  # the kicking foot reaches head height


def test_the_elbow_bend_clenches_the_fist():
    motion = load_motion(REPO / "motions" / "elbow_bend.yaml")
    values = motion.channel_values(np.array([1, 31]))
    assert np.all(values[:, motion.skeleton.channel_index["wrist_r.grip"]] == 1.0)


def test_the_nunchaku_motion_swings_and_brings_its_prop():
    motion = load_motion(REPO / "motions" / "nunchaku.yaml")
    assert motion.frames[0] == 1 and motion.frames[-1] >= 120 and motion.body.k == 1.5
    (prop,) = motion.props
    assert prop.hand == "right"
    values = motion.channel_values(np.arange(1, motion.frames[-1] + 1))
    c = motion.skeleton.channel_index
    assert np.ptp(values[:, c["lumbar.rotation"]]) > 8  # the trunk turns with the swings
    assert np.ptp(values[:, c["root.translation[0]"]]) > 0.03  # and the weight shifts
    assert np.all(values[:, c["wrist_r.grip"]] == 1.0)  # the fist holds stick A throughout


@pytest.fixture(scope="module")
def renders(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("scenes")
    paths = {}
    for name, frame in SCENES.items():
        pattern = out / f"{name}.####.exr"
        assert main(["render", str(REPO / "motions" / f"{name}.yaml"), "--preset", "ci", "-f",
                     str(frame), "-o", str(pattern), "--no-progress"]) == 0
        paths[name] = out / f"{name}.{frame:04d}.exr"
    return paths


@pytest.mark.parametrize("name", list(SCENES))
def test_every_scene_renders_at_the_ci_preset(renders, name):
    header, channels = read_exr(renders[name])
    rgb = np.stack([channels[c].astype(np.float32) for c in "RGB"], axis=-1)
    assert np.all(np.isfinite(rgb)) and rgb.max() > 0
    assert channels["A"].astype(np.float32).mean() > 0.01  # the body is in the frame
    ids = header["muscletrace/ids"].split(",")
    assert "hand_r" in ids
    if name == "nunchaku":
        assert {"nunchaku_stick_a", "nunchaku_stick_b", "nunchaku_chain"} <= set(ids)
        seen = {ids[i - 1] for i in np.unique(channels["id.I"]) if i > 0}
        assert seen & {"nunchaku_stick_a", "nunchaku_stick_b", "nunchaku_chain"}


def test_the_figures_command_writes_every_sheet(tmp_path, capsys):
    """At a tiny size: the anatomy and xray sheets are written; the skin set cannot be made yet
    (no skin mesh), which is named, and the command exits 1."""
    code = main(["figures", str(tmp_path), "--preset", "ci", "--resolution", "40x40",
                 "--spp", "1"])
    err = capsys.readouterr().err
    names = ("fig8_elbow", "fig9_knee_kick", "fig10_nunchaku")
    for look in ("", "_xray"):
        for name in names:
            path = tmp_path / f"{name}{look}.png"
            assert path.is_file() and path.stat().st_size > 1000, path
    from PIL import Image

    assert Image.open(tmp_path / "fig8_elbow.png").size[0] > 2 * 40  # two columns
    if not any((tmp_path / f"{name}_skin.png").exists() for name in names):
        assert code == 1
        assert "fig8_elbow_skin.png" in err and "skin" in err
    else:  # the skin exists: every sheet is made
        assert code == 0
