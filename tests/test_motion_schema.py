"""Motion files: loading, defaults, every validation error (exact text, line), --set overrides."""

from __future__ import annotations

import sys
import types
from pathlib import Path
from textwrap import dedent

import pytest

from muscletrace.errors import UserError
from muscletrace.motion import (
    BodySettings,
    Key,
    Motion,
    NunchakuProp,
    SkinSettings,
    load_motion,
)

REPO = Path(__file__).resolve().parents[1]
MUSCLES = frozenset({"biceps_brachii_r", "biceps_brachii_l", "triceps_brachii_r", "deltoid_l"})

MINIMAL = """\
muscletrace: 1
keys:
  - frame: 1
    pose:
      knee_r: {flexion: 40}
"""


def write(tmp_path: Path, text: str, name: str = "kick.yaml") -> str:
    path = tmp_path / name
    path.write_text(dedent(text), encoding="utf-8")
    return str(path)


def error_of(path: str, overrides: tuple[str, ...] = ()) -> str:
    with pytest.raises(UserError) as info:
        load_motion(path, overrides, muscle_names=MUSCLES)
    text = str(info.value)
    assert "\n" not in text
    return text


# -- valid files --------------------------------------------------------------------------------
def test_example_wave_loads() -> None:
    m = load_motion(REPO / "motions" / "example_wave.yaml", muscle_names=MUSCLES)
    assert m.name == "example_wave"
    assert m.frames == tuple(range(1, 25))
    assert m.fps == 24.0 and m.interpolation == "smooth" and m.props == ()
    assert m.channel_values(m.frames).shape == (24, len(m.skeleton.channels))


def test_defaults(tmp_path: Path) -> None:
    path = write(tmp_path, MINIMAL + "  - frame: 12\n    pose: {hip_r: {flexion: 20}}\n")
    m = load_motion(path, muscle_names=MUSCLES)
    assert m == Motion(path=Path(path), name="kick", fps=24.0, frames=tuple(range(1, 13)),
                       scene=None, body=BodySettings(), interpolation="smooth",
                       keys=(Key(1, {"knee_r": {"flexion": 40.0}}),
                             Key(12, {"hip_r": {"flexion": 20.0}})), props=())
    assert m.body == BodySettings("default", 1.0, {}, SkinSettings(1.0, 10.0, 0.006))
    assert m.time(12) == 0.5
    assert m.muscle_k("biceps_brachii_r") == 1.0


def test_full_file(tmp_path: Path) -> None:
    (tmp_path / "motions").mkdir()
    path = write(tmp_path, """\
        muscletrace: 1
        name: knee_kick
        fps: 30
        frames: 1-31x5
        scene: ../scenes/studio.yaml
        body:
          model: default
          k: 1.5
          muscles: {biceps_brachii_r: {k: 1.8}}
          skin: {curvature_weight: 0, distance_weight: 5, thickness: 0.05}
        interpolation: linear
        keys:
          - frame: 0
            pose:
              root: {translation: [0, 0.1, 0], rotation: [0, 90, 0]}
          - frame: 31
            pose: {}
        props:
          - nunchaku: {hand: left, stick_length: 0.28}
          - nunchaku:
        """, "motions/kick.yaml")
    m = load_motion(path, muscle_names=MUSCLES)
    assert m.name == "knee_kick" and m.fps == 30.0 and m.interpolation == "linear"
    assert m.frames == (1, 6, 11, 16, 21, 26, 31)
    assert m.scene == (tmp_path / "scenes" / "studio.yaml").resolve() and m.scene.is_absolute()
    assert m.body == BodySettings("default", 1.5, {"biceps_brachii_r": 1.8},
                                  SkinSettings(0.0, 5.0, 0.05))
    assert m.muscle_k("biceps_brachii_r") == 1.8 and m.muscle_k("deltoid_l") == 1.5
    assert m.keys == (Key(0, {"root": {"translation": (0.0, 0.1, 0.0),
                                       "rotation": (0.0, 90.0, 0.0)}}), Key(31, {}))
    assert m.props == (NunchakuProp("left", 0.28, 0.0125, 0.10), NunchakuProp())
    assert m.time(15) == 0.5


def test_from_data_does_not_modify_input() -> None:
    data = {"muscletrace": 1, "keys": [{"frame": 2, "pose": {"knee_r": {"flexion": 5}}}]}
    m = Motion.from_data(data, "mem.yaml", overrides=["body.k=2"])
    assert m.body.k == 2.0 and m.name == "mem" and "body" not in data


def test_muscle_names_imported_lazily(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    fake = types.ModuleType("muscletrace.muscles.anatomy")
    fake.muscle_names = lambda: frozenset({"biceps_brachii_r"})  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "muscletrace.muscles.anatomy", fake)
    path = write(tmp_path, MINIMAL + "body: {muscles: {biceps_brachii_r: {k: 2}}}\n")
    assert load_motion(path).body.muscles == {"biceps_brachii_r": 2.0}

    def boom() -> frozenset[str]:
        raise AssertionError("not needed without body.muscles")
    fake.muscle_names = boom  # type: ignore[attr-defined]
    assert load_motion(write(tmp_path, MINIMAL, "plain.yaml")).body.muscles == {}


# -- errors: exact text, located at the offending key -------------------------------------------
ERRORS = [
    # (file text, expected message after "FILE:")
    ("", "1: empty motion file (it needs at least `muscletrace: 1` and `keys`)"),
    ("# only a comment\n", "1: empty motion file (it needs at least `muscletrace: 1` and `keys`)"),
    ("- 1\n- 2\n", "1: the top level must be a mapping, not a list"),
    ("keys: []\n", "1: muscletrace: required key is missing (the schema version, muscletrace: 1)"),
    ("fps: 24\nmuscletrace: 2\n",
     "2: muscletrace: unsupported schema version 2 (this muscletrace reads version 1)"),
    ("muscletrace: '1'\n",
     "1: muscletrace: the schema version must be the integer 1, not the string '1'"),
    ("muscletrace: true\n",
     "1: muscletrace: the schema version must be the integer 1, not the boolean true"),
    ("muscletrace: 1\n", "1: keys: required key is missing"),
    (MINIMAL + "colour: red\n", "6: colour: unknown key (allowed: muscletrace, name, fps, frames, "
                                "scene, body, interpolation, keys, props)"),
    (MINIMAL + "body:\n  k: 1\n  colour: red\n",
     "8: body.colour: unknown key (allowed: model, k, muscles, skin)"),
    (MINIMAL + "body: {skin: {thick: 1}}\n",
     "6: body.skin.thick: unknown key (allowed: curvature_weight, distance_weight, thickness)"),
    (MINIMAL + "body: {model: fancy}\n",
     "6: body.model: unknown body model 'fancy' (expected one of default)"),
    (MINIMAL + "body: {k: 9}\n", "6: body.k: 9 is outside the range 0.5..3.0"),
    (MINIMAL + "body: {k: 0.25}\n", "6: body.k: 0.25 is outside the range 0.5..3.0"),
    (MINIMAL + "body: {k: '1.5'}\n", "6: body.k: must be a number, not the string '1.5'"),
    (MINIMAL + "body:\n  muscles:\n    biceps_brachi_r: {k: 2}\n",
     "8: body.muscles.biceps_brachi_r: unknown muscle 'biceps_brachi_r' "
     "(did you mean 'biceps_brachii_r'?)"),
    (MINIMAL + "body: {muscles: {foo: {k: 2}}}\n", "6: body.muscles.foo: unknown muscle 'foo'"),
    (MINIMAL + "body: {muscles: {deltoid_l: {k: 4}}}\n",
     "6: body.muscles.deltoid_l.k: 4 is outside the range 0.5..3.0"),
    (MINIMAL + "body: {muscles: {deltoid_l: {kk: 1}}}\n",
     "6: body.muscles.deltoid_l.kk: unknown key (allowed: k)"),
    (MINIMAL + "body: {muscles: {deltoid_l: {}}}\n",
     "6: body.muscles.deltoid_l.k: required key is missing"),
    (MINIMAL + "body: {skin: {curvature_weight: -1}}\n",
     "6: body.skin.curvature_weight: must be >= 0, not -1"),
    (MINIMAL + "body: {skin: {distance_weight: 0}}\n",
     "6: body.skin.distance_weight: must be > 0, not 0"),
    (MINIMAL + "body: {skin: {thickness: 0.1}}\n",
     "6: body.skin.thickness: 0.1 is outside the range 0..0.05 metres"),
    (MINIMAL + "body: [1]\n", "6: body: must be a mapping, not a list"),
    (MINIMAL + "fps: fast\n", "6: fps: must be a number, not the string 'fast'"),
    (MINIMAL + "fps: 0\n", "6: fps: must be > 0, not 0"),
    (MINIMAL + "fps: .inf\n", "6: fps: must be a finite number, not inf"),
    (MINIMAL + "name: Knee Kick\n",
     "6: name: invalid name 'Knee Kick' (use lowercase letters, digits, '_' and '-')"),
    (MINIMAL + "name: 7\n", "6: name: must be a string, not the number 7"),
    (MINIMAL + "scene: 3\n", "6: scene: must be a path to a scene file, not the number 3"),
    (MINIMAL + "interpolation: cubic\n",
     "6: interpolation: unknown interpolation 'cubic' (expected one of smooth, linear, step)"),
    (MINIMAL + "frames: 10-5\n", "6: frames: reversed range 10-5"),
    (MINIMAL + "frames: ''\n", "6: frames: empty frame range"),
    (MINIMAL + "frames: 1-31x0\n", "6: frames: step must be a positive integer, not 0 in '1-31x0'"),
    (MINIMAL + "frames: -4\n", "6: frames: negative frame -4"),
    (MINIMAL + "frames: 1.5\n",
     "6: frames: must be a frame range such as 1-31 (a string or an integer), not the number 1.5"),
    (MINIMAL + "frames: 1-3,zz\n", "6: frames: invalid frame range item 'zz' (expected N, A-B or "
                                   "A-BxS, e.g. 7, 1-31, 1-31x5)"),
    ("muscletrace: 1\nkeys: []\n", "2: keys: needs at least one key"),
    ("muscletrace: 1\nkeys: {frame: 1}\n", "2: keys: must be a list of keys, not a mapping"),
    ("muscletrace: 1\nkeys:\n  - pose: {}\n", "3: keys[0].frame: required key is missing"),
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    psoe: {}\n",
     "4: keys[0].psoe: unknown key (allowed: frame, pose)"),
    ("muscletrace: 1\nkeys:\n  - frame: 1.5\n",
     "3: keys[0].frame: must be an integer frame number, not the number 1.5"),
    ("muscletrace: 1\nkeys:\n  - frame: -1\n", "3: keys[0].frame: must be >= 0, not -1"),
    (MINIMAL + "  - frame: 1\n",
     "6: keys[1].frame: key frames must be strictly increasing: 1 does not follow 1 (keys[0])"),
    (MINIMAL + "  - frame: 9\n  - frame: 4\n",
     "7: keys[2].frame: key frames must be strictly increasing: 4 does not follow 9 (keys[1])"),
    (MINIMAL.replace("knee_r", "kne_r"),
     "5: keys[0].pose.kne_r: unknown joint 'kne_r' (did you mean 'knee_r'?)"),
    (MINIMAL.replace("flexion", "abduction"),
     "5: keys[0].pose.knee_r.abduction: unknown DOF 'abduction' of knee_r (known: flexion)"),
    (MINIMAL.replace("40", "170"),
     "5: keys[0].pose.knee_r.flexion: 170 is outside the range 0..155 degrees"),
    (MINIMAL.replace("40", "-0.5"),
     "5: keys[0].pose.knee_r.flexion: -0.5 is outside the range 0..155 degrees"),
    (MINIMAL.replace("40", "true"),
     "5: keys[0].pose.knee_r.flexion: must be a number, not the boolean true"),
    (MINIMAL.replace("40", "'40'"),
     "5: keys[0].pose.knee_r.flexion: must be a number, not the string '40'"),
    (MINIMAL.replace("40", ".nan"),
     "5: keys[0].pose.knee_r.flexion: must be a finite number, not nan"),
    (MINIMAL.replace("40", "-.inf"),
     "5: keys[0].pose.knee_r.flexion: must be a finite number, not -inf"),
    (MINIMAL.replace("{flexion: 40}", "40"),
     "5: keys[0].pose.knee_r: must be a mapping of DOF values such as {flexion: 0}, "
     "not the number 40"),
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    pose: [1]\n",
     "4: keys[0].pose: must be a mapping of joints, not a list"),
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    pose:\n      root:\n        translation:\n"
     "          - 0\n          - 9\n          - 0\n",
     "8: keys[0].pose.root.translation[1]: 9 is outside the range -5..5 metres"),
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    pose:\n      root: {rotation: [0, 400, 0]}\n",
     "5: keys[0].pose.root.rotation[1]: 400 is outside the range -360..360 degrees"),
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    pose:\n      root: {translation: [0, 1]}\n",
     "5: keys[0].pose.root.translation: must be a list of 3 numbers [x, y, z], not a list of 2"),
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    pose:\n      root: {translation: 1}\n",
     "5: keys[0].pose.root.translation: must be a list of 3 numbers [x, y, z], "
     "not the number 1"),
    (MINIMAL + "props: {nunchaku: {}}\n", "6: props: must be a list of props, not a mapping"),
    (MINIMAL + "props:\n  - sword: {}\n", "7: props[0].sword: unknown prop type 'sword' "
                                          "(known: nunchaku)"),
    (MINIMAL + "props:\n  - nunchaku\n", "7: props[0]: a prop must be a mapping such as "
                                         "`nunchaku: {hand: right}`, not the string 'nunchaku'"),
    (MINIMAL + "props:\n  - {nunchaku: {}, sword: {}}\n",
     "7: props[0]: a prop must have exactly one key, its type (one of: nunchaku), not 2"),
    (MINIMAL + "props:\n  - nunchaku: {hand: middle}\n",
     "7: props[0].nunchaku.hand: unknown hand 'middle' (expected one of left, right)"),
    (MINIMAL + "props:\n  - nunchaku:\n      stick_length: 0\n",
     "8: props[0].nunchaku.stick_length: must be > 0, not 0"),
    (MINIMAL + "props:\n  - nunchaku: {chain_length: .nan}\n",
     "7: props[0].nunchaku.chain_length: must be a finite number, not nan"),
    (MINIMAL + "props:\n  - nunchaku: {grip: 1}\n",
     "7: props[0].nunchaku.grip: unknown key (allowed: hand, stick_length, stick_radius, "
     "chain_length, catch)"),
    (MINIMAL + "props:\n  - nunchaku: {catch: {frame: 1}}\n",
     "7: props[0].nunchaku.catch.joint: required key is missing"),
    (MINIMAL + "props:\n  - nunchaku: {catch: {frame: 2, joint: shoulder_r}}\n",
     "7: props[0].nunchaku.catch.frame: frame 2 is outside the motion's frames 1-1"),
    (MINIMAL + "props:\n  - nunchaku: {catch: {frame: 1.5, joint: shoulder_r}}\n",
     "7: props[0].nunchaku.catch.frame: must be an integer frame number, not the number 1.5"),
    (MINIMAL + "props:\n  - nunchaku: {catch: {frame: 1, joint: shoulder}}\n",
     "7: props[0].nunchaku.catch.joint: unknown catching joint 'shoulder' (did you mean "
     "'shoulder_r'?) (joints whose body part can hold a stick: lumbar, thorax, neck, head, "
     "shoulder_r, shoulder_l, elbow_r, elbow_l, wrist_r, wrist_l, hip_r, hip_l, knee_r, knee_l, "
     "ankle_r, ankle_l)"),
    (MINIMAL + "props:\n  - nunchaku: {catch: {frame: 1, joint: shoulder_r, at: 2}}\n",
     "7: props[0].nunchaku.catch.at: unknown key (allowed: frame, joint)"),
]


@pytest.mark.parametrize(("text", "expected"), ERRORS)
def test_error_message(tmp_path: Path, text: str, expected: str) -> None:
    path = write(tmp_path, text)
    assert error_of(path) == f"{path}:{expected}"


def test_error_names_file_as_given(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    write(tmp_path, MINIMAL.replace("40", "170"))
    monkeypatch.chdir(tmp_path)
    assert error_of("kick.yaml") == ("kick.yaml:5: keys[0].pose.knee_r.flexion: 170 is outside "
                                     "the range 0..155 degrees")


def test_missing_file(tmp_path: Path) -> None:
    path = str(tmp_path / "nope.yaml")
    assert error_of(path) == f"{path}: file not found"


def test_bad_default_name(tmp_path: Path) -> None:
    path = write(tmp_path, MINIMAL, "Knee Kick.yaml")
    assert error_of(path) == (f"{path}: the file name 'Knee Kick' is not a valid motion name "
                              "(lowercase letters, digits, '_' and '-'); add a `name:` key")
    assert load_motion(path, ["name=kick"]).name == "kick"


# -- --set overrides ----------------------------------------------------------------------------
TWO_KEYS = (MINIMAL + "  - frame: 9\n"
            "    pose: {hip_r: {flexion: 10}, root: {translation: [0, 0, 0]}}\n")


def test_overrides_apply(tmp_path: Path) -> None:
    path = write(tmp_path, TWO_KEYS)
    m = load_motion(path, ["body.k=1.5", "body.skin.thickness=0.01", "fps=30",
                           "keys.1.pose.hip_r.flexion=25", "body.muscles.biceps_brachii_r.k=1.8",
                           "keys.1.pose.root.translation.1=0.2", "frames=1-5x2",
                           "interpolation=step", "keys.0.pose.root={rotation: [0, 45, 0]}"],
                    muscle_names=MUSCLES)
    assert m.body == BodySettings("default", 1.5, {"biceps_brachii_r": 1.8},
                                  SkinSettings(1.0, 10.0, 0.01))
    assert m.fps == 30.0 and m.frames == (1, 3, 5) and m.interpolation == "step"
    assert m.keys[1].pose == {"hip_r": {"flexion": 25.0},
                              "root": {"translation": (0.0, 0.2, 0.0)}}
    assert m.keys[0].pose == {"knee_r": {"flexion": 40.0}, "root": {"rotation": (0.0, 45.0, 0.0)}}
    # later overrides win
    assert load_motion(path, ["fps=12", "fps=25"]).fps == 25.0


@pytest.mark.parametrize(("override", "expected"), [
    ("body.k=9", "{path}: body.k: 9 is outside the range 0.5..3.0 (from --set body.k=9)"),
    ("body.k=", "{path}: body.k: must be a number, not null (from --set body.k=)"),
    ("keys.1.frame=1", "{path}: keys[1].frame: key frames must be strictly increasing: 1 does not "
                       "follow 1 (keys[0]) (from --set keys.1.frame=1)"),
    ("keys.0.pose.knee_r.flexion=170", "{path}: keys[0].pose.knee_r.flexion: 170 is outside the "
     "range 0..155 degrees (from --set keys.0.pose.knee_r.flexion=170)"),
    ("keys.0.pose.foo.flexion=3",
     "{path}: keys[0].pose.foo: unknown joint 'foo' (from --set keys.0.pose.foo.flexion=3)"),
    ("body={k: 1, skin: {thickness: 1}}", "{path}: body.skin.thickness: 1 is outside the range "
     "0..0.05 metres (from --set body={k: 1, skin: {thickness: 1}})"),
    ("colour=red", "{path}: colour: unknown key (allowed: muscletrace, name, fps, frames, scene, "
                   "body, interpolation, keys, props) (from --set colour=red)"),
    ("frames=10-5", "{path}: frames: reversed range 10-5 (from --set frames=10-5)"),
    ("bodyk", "--set: bodyk: expected KEY=VALUE"),
    ("=5", "--set: empty key in '=5'"),
    ("body..k=1", "--set: body..k: empty component in the key"),
    ("fps=[1,", "--set: fps: cannot parse value '[1,': expected the node content, but found "
                "'<stream end>'"),
    ("keys.x.frame=1", "--set: keys.x.frame: keys is a list; index it with an integer, not 'x'"),
    ("keys.5.frame=1", "--set: keys.5.frame: index 5 is out of range (keys has 2 items)"),
    ("body.0=1", "--set: body.0: cannot index body with 0: it is a mapping, not a list"),
    ("fps.x=1", "--set: fps.x: cannot set 'x' inside fps: it is the number 24"),
    ("keys.0.frame.0=1",
     "--set: keys.0.frame.0: cannot set 0 inside keys[0].frame: it is the number 1"),
])
def test_override_errors(tmp_path: Path, override: str, expected: str) -> None:
    path = write(tmp_path, TWO_KEYS + "fps: 24\nbody: {k: 1}\n")
    assert error_of(path, (override,)) == expected.replace("{path}", path)
