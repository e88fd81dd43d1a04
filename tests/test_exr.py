"""EXR frames (pinned channels and header), atomic writes, frame patterns, previews and sheets.

No renderer here: the writers get synthetic images.
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from muscletrace.errors import UserError
from muscletrace.output import exr
from muscletrace.output.atomic import check_writable
from muscletrace.output.preview import contact_sheet, filmic, to_srgb8, write_movie, write_png
from muscletrace.output.sequence import frame_path, plan_frames, run_plan

PINNED = {"R": "float16", "G": "float16", "B": "float16", "A": "float16",
          "albedo.R": "float16", "albedo.G": "float16", "albedo.B": "float16",
          "N.X": "float16", "N.Y": "float16", "N.Z": "float16",
          "depth.Z": "float32", "id.I": "uint32"}
ATTRIBUTES = {"frame": int, "framesPerSecond": Fraction, "colorInteropID": str,
              "muscletrace/version": str, "muscletrace/motion": str, "muscletrace/look": str,
              "muscletrace/spp": int, "muscletrace/variant": str, "muscletrace/seed": int,
              "muscletrace/k": float, "muscletrace/render_seconds": float,
              "muscletrace/ids": str, "worldToCamera": np.ndarray, "worldToNDC": np.ndarray}


def header(frame: int = 7, fps: float = 24.0) -> exr.FrameHeader:
    return exr.FrameHeader(frame=frame, fps=fps, version="0.1.0", motion="motions/x.yaml",
                           look="anatomy", spp=4, variant="llvm_ad_rgb", seed=3, k=1.5,
                           render_seconds=0.25, ids=("biceps_brachii_r", "humerus_r"),
                           world_to_camera=np.eye(4),
                           world_to_ndc=np.arange(16.0).reshape(4, 4).T)  # a strided view


def images(h: int = 6, w: int = 8) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(1)
    alpha = np.zeros((h, w), np.float32)
    alpha[2:4, 3:6] = 1.0
    ids = np.zeros((h, w), np.uint32)
    ids[2:4, 3:6] = 2
    depth = np.full((h, w), np.inf, np.float32)
    depth[2:4, 3:6] = 3.25
    normal = np.zeros((h, w, 3), np.float32)
    normal[2:4, 3:6] = (0.0, 0.0, 1.0)
    return {"rgb": rng.random((h, w, 3), dtype=np.float32) * 4, "alpha": alpha,
            "albedo": rng.random((h, w, 3), dtype=np.float32), "normal": normal, "depth": depth,
            "ids": ids}


def test_channels_and_header_are_exactly_the_pinned_ones(tmp_path: Path) -> None:
    path = tmp_path / "f.0007.exr"
    img = images()
    exr.write_exr(path, header(), **img)
    head, channels = exr.read_exr(path)
    assert {name: str(a.dtype) for name, a in channels.items()} == PINNED
    for name, kind in ATTRIBUTES.items():
        assert isinstance(head[name], kind), name
    assert head["frame"] == 7
    assert head["framesPerSecond"] == Fraction(24, 1)
    assert head["colorInteropID"] == "lin_rec709_scene"
    assert head["muscletrace/ids"] == "biceps_brachii_r,humerus_r"
    assert head["muscletrace/k"] == 1.5 and head["muscletrace/seed"] == 3
    assert head["worldToNDC"].shape == (4, 4) and head["worldToNDC"][1, 2] == 9.0
    np.testing.assert_array_equal(channels["id.I"], img["ids"])
    np.testing.assert_array_equal(channels["depth.Z"], img["depth"])  # +inf survives
    assert np.isinf(channels["depth.Z"][0, 0]) and exr.BACKGROUND_DEPTH == np.inf
    np.testing.assert_allclose(channels["R"], img["rgb"][..., 0], rtol=1e-3)
    np.testing.assert_array_equal(channels["A"], img["alpha"])
    np.testing.assert_array_equal(channels["N.Z"], img["normal"][..., 2])


def test_half_channels_clamp_instead_of_overflowing(tmp_path: Path) -> None:
    img = images()
    img["rgb"][0, 0] = 1e6
    exr.write_exr(tmp_path / "f.exr", header(), **img)
    _, channels = exr.read_exr(tmp_path / "f.exr")
    assert np.all(np.isfinite(channels["R"])) and channels["R"][0, 0] == 65504.0


@pytest.mark.parametrize(("fps", "expected"), [
    (24, Fraction(24)), (23.976, Fraction(24000, 1001)), (29.97, Fraction(30000, 1001)),
    (25.0, Fraction(25))])
def test_frame_rate_is_a_rational(fps: float, expected: Fraction) -> None:
    assert exr.fps_fraction(fps) == expected


def test_a_failed_write_leaves_no_file_behind(tmp_path: Path, monkeypatch) -> None:
    import OpenEXR

    def broken_write(self, path):
        Path(path).write_bytes(b"partial")  # the writer got part of the way
        raise OSError("disk full")

    monkeypatch.setattr(OpenEXR.File, "write", broken_write)
    with pytest.raises(OSError, match="disk full"):
        exr.write_exr(tmp_path / "f.0001.exr", header(), **images())
    assert list(tmp_path.iterdir()) == []


def test_ids_with_commas_are_refused() -> None:
    bad = exr.FrameHeader(**{**header().__dict__, "ids": ("a,b",)})
    with pytest.raises(ValueError, match="muscletrace/ids"):
        bad.attributes()


@pytest.mark.parametrize(("pattern", "frame", "expected"), [
    ("r/x.####.exr", 7, "r/x.0007.exr"), ("r/x.%04d.exr", 7, "r/x.0007.exr"),
    ("r/x.##.exr", 123, "r/x.123.exr"), ("r/x_%d.exr", 12, "r/x_12.exr"),
    ("r/#/x.#.exr", 3, "r/3/x.3.exr")])
def test_frame_tokens(pattern: str, frame: int, expected: str) -> None:
    assert frame_path(pattern, frame) == Path(expected)


def test_plan_skips_existing_frames_unless_overwrite(tmp_path: Path) -> None:
    (tmp_path / "x.0002.exr").write_bytes(b"")
    pattern = str(tmp_path / "x.####.exr")
    actions = [p.action for p in plan_frames(pattern, [1, 2, 3], False)]
    assert actions == ["render", "skip", "render"]
    assert [p.action for p in plan_frames(pattern, [1, 2, 3], True)] == ["render"] * 3


@pytest.mark.parametrize(("pattern", "reason"), [("out/x.####.png", "must end in .exr"),
                                                 ("out/x.exr", "no frame number token")])
def test_bad_patterns_are_user_errors(pattern: str, reason: str) -> None:
    with pytest.raises(UserError, match=reason) as info:
        plan_frames(pattern, [1, 2], False)
    assert info.value.key == "-o"


def test_unwritable_folder_is_detected(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(OSError):
        check_writable(blocker / "frames")
    check_writable(tmp_path / "a" / "b")
    assert (tmp_path / "a" / "b").is_dir() and list((tmp_path / "a" / "b").iterdir()) == []


def test_run_plan_goes_on_after_a_failure_and_reports_it(tmp_path: Path) -> None:
    plan = plan_frames(str(tmp_path / "x.####.exr"), [1, 2, 3], False)

    def render(p):
        if p.frame == 2:
            raise RuntimeError("boom")
        p.path.write_bytes(b"ok")
        return {"render": 0.0}

    report = run_plan(plan, render, progress=False)
    assert [r.status for r in report.results] == ["written", "failed", "written"]
    assert report.exit_code == 1 and "boom" in report.failed[0].error


def test_filmic_curve_is_monotonic_and_bounded() -> None:
    x = np.linspace(0, 100, 2001)
    y = filmic(x)
    assert y[0] == 0.0 and np.all(np.diff(y) >= 0) and y[-1] <= 1.0 and y[-1] > 0.98
    srgb = to_srgb8(np.array([[[0.0, 0.18, 1e4]]]))
    assert srgb[0, 0, 0] == 0 and 90 < srgb[0, 0, 1] < 160 and srgb[0, 0, 2] == 255


def test_contact_sheet_and_png(tmp_path: Path) -> None:
    from PIL import Image

    tiles = [np.full((36, 64, 3), 40 * i, np.uint8) for i in range(5)]
    sheet = contact_sheet(tiles, [f"frame {i}" for i in range(5)], columns=3, thumb_width=64)
    assert sheet.shape[1] == 6 + 3 * (64 + 6) and sheet.dtype == np.uint8
    write_png(tmp_path / "s.png", sheet)
    with Image.open(tmp_path / "s.png") as im:
        assert im.size == (sheet.shape[1], sheet.shape[0])
    # the label is drawn under each thumbnail: brighter text pixels in the label band
    assert sheet[6 + 36 + 2:6 + 36 + 14, 6:70].max() > 200


def test_movie(tmp_path: Path) -> None:
    pytest.importorskip("imageio_ffmpeg")
    frames = [np.full((35, 63, 3), 20 * i, np.uint8) for i in range(6)]  # odd sizes get padded
    write_movie(tmp_path / "m.mp4", frames, fps=24)
    data = (tmp_path / "m.mp4").read_bytes()
    assert len(data) > 500 and b"ftyp" in data[:64]
    assert [p.name for p in tmp_path.iterdir()] == ["m.mp4"]
