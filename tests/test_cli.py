"""The command line: validate and inspect, exit codes and one-line errors."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from muscletrace.cli import main

ROOT = Path(__file__).resolve().parents[1]
ELBOW = ROOT / "motions" / "elbow_bend.yaml"

MOTION = """muscletrace: 1
name: t
frames: 1-3
keys:
  - frame: 1
    pose:
      elbow_r: {flexion: 0}
  - frame: 3
    pose:
      elbow_r: {flexion: 90}
"""


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_validate_ok(capsys):
    code, out, err = run(capsys, "validate", ELBOW)
    assert code == 0 and err == ""
    assert out.count("\n") == 1
    assert out.startswith(f"{ELBOW}: ok: elbow_bend, 31 frames (1-31) at 24 fps")


@pytest.mark.parametrize("text,message", [
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    pose: {knee_r: {flexion: 170}}\n",
     "{f}:4: keys[0].pose.knee_r.flexion: 170 is outside the range 0..155 degrees"),
    ("muscletrace: 1\nkeys:\n  - frame: 1\n    pose: {kne_r: {flexion: 10}}\n",
     "{f}:4: keys[0].pose.kne_r: unknown joint 'kne_r'"),
    ("muscletrace: 1\nkeys: [\n", None),
])
def test_validate_errors_are_one_line_exit_2(tmp_path, capsys, text, message):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    code, out, err = run(capsys, "validate", f)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "Traceback" not in err
    if message:
        assert err.strip().startswith(message.format(f=f))
    else:
        assert err.startswith(f"{f}:") and "malformed YAML" in err


def test_set_override_and_bad_frames(tmp_path, capsys):
    f = tmp_path / "m.yaml"
    f.write_text(MOTION)
    code, out, err = run(capsys, "validate", f, "--set", "body.k=9")
    assert code == 2
    assert err.strip() == (f"{f}: body.k: 9 is outside the range 0.5..3.0 "
                           "(from --set body.k=9)")
    code, out, err = run(capsys, "inspect", f, "-f", "5-2", "--json")
    assert code == 2 and out == ""
    assert err.strip() == "-f/--frames: 5-2: reversed range 5-2"


def test_inspect_json_fields(tmp_path, capsys):
    f = tmp_path / "m.yaml"
    f.write_text(MOTION)
    code, out, err = run(capsys, "inspect", f, "-f", "1,3", "--json", "--set", "body.k=1.5")
    assert code == 0
    lines = out.strip().split("\n")
    assert len(lines) == 2
    recs = [json.loads(line) for line in lines]
    assert [r["frame"] for r in recs] == [1, 3]
    assert recs[1]["time"] == pytest.approx(3 / 24, abs=1e-6)
    pinned = {"shape", "k", "rest_length", "length", "belly_rest_length", "belly_length",
              "radius_scale", "rest_volume", "volume", "vertices", "faces", "watertight"}
    for r in recs:
        assert set(r["joints"]["elbow_r"]) == {"position"}
        assert len(r["joints"]["elbow_r"]["position"]) == 3
        assert len(r["muscles"]) >= 40
        for name, m in r["muscles"].items():
            assert pinned <= set(m), name
            assert m["watertight"] is True
            assert m["k"] == 1.5
            assert m["volume"] / m["rest_volume"] == pytest.approx(2.25, rel=0.01)
    b0, b1 = recs[0]["muscles"]["biceps_brachii_r"], recs[1]["muscles"]["biceps_brachii_r"]
    assert b0["shape"] == "bicipital"
    assert b1["length"] < b0["length"] - 0.035
    assert b1["radius_scale"] == pytest.approx(
        1.5 * (b1["belly_rest_length"] / b1["belly_length"]) ** 0.5, rel=1e-4)
    wrist, elbow = (recs[1]["joints"][j]["position"] for j in ("wrist_r", "elbow_r"))
    assert wrist[2] > elbow[2] + 0.2  # forearm points forward at 90°


def test_inspect_table(tmp_path, capsys):
    f = tmp_path / "m.yaml"
    f.write_text(MOTION)
    code, out, _ = run(capsys, "inspect", f, "-f", "2")
    assert code == 0
    assert out.startswith("frame 2")
    assert "biceps_brachii_r" in out and "bicipital" in out


def test_console_script_usage_error_is_one_line():
    proc = subprocess.run([sys.executable, "-m", "muscletrace.cli", "inspect"],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1
    assert "the following arguments are required: MOTION" in proc.stderr
