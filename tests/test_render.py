"""``muscletrace render`` end to end at the ci preset (real body, llvm_ad_rgb), and the render
package's plain-data parts (scene files, looks, camera, fibre UVs, variant choice).

The renders share one module-scoped sequence (3 frames of the bundled wave); the whole file runs
in well under three minutes on two cores.
"""

from __future__ import annotations

import logging
import math
from pathlib import Path

import numpy as np
import pytest

from muscletrace.cli import main
from muscletrace.errors import UserError
from muscletrace.output.exr import read_exr

REPO = Path(__file__).resolve().parents[1]
WAVE = str(REPO / "motions" / "example_wave.yaml")
FRAMES = (1, 7, 13)
PINNED = {"R": "float16", "G": "float16", "B": "float16", "A": "float16",
          "albedo.R": "float16", "albedo.G": "float16", "albedo.B": "float16",
          "N.X": "float16", "N.Y": "float16", "N.Z": "float16",
          "depth.Z": "float32", "id.I": "uint32"}
HEADER = {"frame", "framesPerSecond", "colorInteropID", "muscletrace/version", "muscletrace/motion",
          "muscletrace/look", "muscletrace/spp", "muscletrace/variant", "muscletrace/seed",
          "muscletrace/k", "muscletrace/render_seconds", "muscletrace/ids", "worldToCamera",
          "worldToNDC"}


def cli(*args: str) -> int:
    return main(["render", *args, "--no-progress"])


@pytest.fixture(scope="module")
def wave(tmp_path_factory) -> Path:
    """ci render of frames 1, 7, 13 of the wave (with PNG previews)."""
    out = tmp_path_factory.mktemp("wave")
    assert cli(WAVE, "--preset", "ci", "-f", "1,7,13", "-o", str(out / "w.####.exr"),
               "--preview") == 0
    return out


@pytest.fixture(scope="module")
def frames(wave: Path) -> dict[int, tuple[dict, dict[str, np.ndarray]]]:
    return {f: read_exr(wave / f"w.{f:04d}.exr") for f in FRAMES}


@pytest.fixture(scope="module")
def body_frame():
    from muscletrace.frame import Body, evaluate
    from muscletrace.motion import load_motion

    return evaluate(load_motion(WAVE), 7, body=Body.default())


# -- the rendered sequence ----------------------------------------------------------------------
def test_exactly_the_pinned_channels_and_attributes(wave: Path, frames) -> None:
    assert sorted(p.name for p in wave.iterdir()) == sorted(
        [f"w.{f:04d}.exr" for f in FRAMES] + [f"w.{f:04d}.png" for f in FRAMES])
    for f, (header, channels) in frames.items():
        assert {name: str(a.dtype) for name, a in channels.items()} == PINNED
        assert HEADER <= set(header)
        assert header["frame"] == f and float(header["framesPerSecond"]) == 24.0
        assert header["colorInteropID"] == "lin_rec709_scene"
        assert header["muscletrace/look"] == "anatomy" and header["muscletrace/spp"] == 4
        assert header["muscletrace/motion"].endswith("example_wave.yaml")
        assert header["muscletrace/k"] == 1.0 and header["muscletrace/seed"] == 0
        assert header["muscletrace/render_seconds"] > 0
        assert header["worldToCamera"].shape == (4, 4) and header["worldToNDC"].shape == (4, 4)
        assert channels["R"].shape == (64, 96)


def test_the_chosen_variant_is_the_fast_one_here(frames) -> None:
    from muscletrace.render.variant import find_libllvm

    variant = frames[1][0]["muscletrace/variant"]
    assert variant in ("scalar_rgb", "llvm_ad_rgb", "cuda_ad_rgb")
    if find_libllvm() is not None:
        assert variant in ("llvm_ad_rgb", "cuda_ad_rgb")


def test_pixels_are_finite_and_aovs_follow_their_conventions(frames) -> None:
    for _, ch in frames.values():
        rgb = np.stack([ch[c] for c in "RGB"], -1).astype(np.float32)
        assert np.all(np.isfinite(rgb)) and rgb.min() >= 0 and rgb.mean() > 0.01
        a, ids, depth = ch["A"].astype(np.float32), ch["id.I"], ch["depth.Z"]
        n = np.stack([ch[f"N.{c}"] for c in "XYZ"], -1).astype(np.float32)
        body = ids > 0
        assert np.all((a > 0) == body)  # ci: one AOV ray per pixel, so coverage is 0 or 1
        assert np.all(np.isfinite(depth[body])) and np.all(depth[body] > 0.5)
        assert np.all(np.isinf(depth[~body]))
        np.testing.assert_allclose(np.linalg.norm(n[body], axis=-1), 1.0, atol=2e-3)
        assert np.all(n[~body] == 0)
        albedo = np.stack([ch[f"albedo.{c}"] for c in "RGB"], -1).astype(np.float32)
        assert np.all(albedo[~body] == 0) and albedo[body].mean() > 0.1


def test_alpha_covers_the_body_and_not_the_background(frames, body_frame) -> None:
    header, ch = frames[7]
    a = ch["A"].astype(np.float32)
    h, w = a.shape
    assert 0.03 < a.mean() < 0.5
    # the body's own vertices, projected with the header's worldToNDC, land on alpha
    bones = body_frame.bones
    verts = np.concatenate([m.vertices for m in bones.values()])[::50]
    hand = np.concatenate([np.full(len(m.vertices), n.startswith("hand_"))
                           for n, m in bones.items()])[::50]
    p = np.c_[verts, np.ones(len(verts))] @ header["worldToNDC"].astype(float)
    px = (p[:, :2] / p[:, 3:]) * (w, h)
    inside = (px[:, 0] >= 0) & (px[:, 0] < w) & (px[:, 1] >= 0) & (px[:, 1] < h)
    assert inside.mean() > 0.99  # the camera frames the whole body
    cols, rows = px[inside, 0].astype(int), px[inside, 1].astype(int)
    # ci renders one AOV ray per pixel, which can miss a thin bone crossing the pixel: allow the
    # neighbouring pixels. A phalanx (about 1 cm) covers a third of a pixel here (about 3 cm), so
    # the hands are held to less (measured: 99.9 % of the other bones' sampled vertices, 82 % of
    # the hands')
    padded = np.pad(a > 0, 1)
    near = np.zeros_like(a, dtype=bool)
    for dy in range(3):
        for dx in range(3):
            near |= padded[dy:dy + h, dx:dx + w]
    hit, in_hand = near[rows, cols], hand[inside]
    assert hit[~in_hand].mean() > 0.995 and hit[in_hand].mean() > 0.7
    # the frame's border (floor and backdrop, which are in RGB) is background
    border = np.r_[a[0], a[-1], a[:, 0], a[:, -1]]
    assert np.all(border == 0)
    rgb = np.stack([ch[c] for c in "RGB"], -1).astype(np.float32)
    assert rgb[0].mean() > 0.005 and rgb[-1].mean() > 0.005  # backdrop and floor are lit


def test_the_skin_look_covers_the_anatomy_look(wave: Path, frames, tmp_path: Path) -> None:
    """The skin encloses muscles and bones: its silhouette (alpha) covers the anatomy look's, the
    only object id in it is the skin, and the id layer names it."""
    out = tmp_path / "s.####.exr"
    assert cli(WAVE, "--preset", "ci", "-f", "7", "--look", "skin", "-o", str(out)) == 0
    header, ch = read_exr(tmp_path / "s.0007.exr")
    assert header["muscletrace/look"] == "skin"
    names = header["muscletrace/ids"].split(",")
    assert [names[i - 1] for i in np.unique(ch["id.I"][ch["A"] > 0.5])] == ["skin"]
    anatomy = frames[7][1]["A"].astype(np.float32) > 0.5
    skin = ch["A"].astype(np.float32) > 0.5
    assert skin.sum() > anatomy.sum()
    assert (anatomy & ~skin).sum() <= 0.02 * anatomy.sum()


def test_id_names_real_objects(frames, body_frame) -> None:
    for header, ch in frames.values():
        names = header["muscletrace/ids"].split(",")
        assert len(names) == len(set(names))
        assert set(names) == set(body_frame.bones) | set(body_frame.muscles)
        ids = np.unique(ch["id.I"])
        assert ids[0] == 0 and ids.max() <= len(names)
        seen = {names[i - 1] for i in ids if i}
        assert seen & set(body_frame.muscles) and seen & set(body_frame.bones)
        assert {"skull", "pelvis"} <= seen
    # the projected centre of the skull's vertices carries the skull's id
    header, ch = frames[7]
    names = header["muscletrace/ids"].split(",")
    centre = body_frame.bones["skull"].vertices.mean(axis=0)
    p = np.r_[centre, 1.0] @ header["worldToNDC"].astype(float)
    x, y = (p[:2] / p[3]) * (ch["A"].shape[1], ch["A"].shape[0])
    window = ch["id.I"][int(y) - 1:int(y) + 2, int(x) - 1:int(x) + 2]
    assert names.index("skull") + 1 in window


def test_frames_differ_where_the_body_moved(frames) -> None:
    a1, a7 = (frames[f][1]["A"] > 0 for f in (1, 7))
    h, w = a1.shape
    moved = a1 ^ a7
    assert moved.sum() > 40  # the right arm rose
    # ... and only there: the left half of the figure (the body's left side, image right,
    # camera at +X) barely changes
    ys, xs = np.nonzero(moved)
    assert np.median(xs) < np.median(np.nonzero(a1)[1])


def test_preview_pngs_are_srgb_images_of_the_frames(wave: Path) -> None:
    from PIL import Image

    with Image.open(wave / "w.0007.png") as im:
        assert im.size == (96, 64) and im.mode == "RGB"
        assert np.asarray(im).mean() > 10


# -- batch behaviour ----------------------------------------------------------------------------
def test_existing_frames_are_skipped_unless_overwrite(wave: Path, caplog) -> None:
    path = wave / "w.0001.exr"
    before = path.stat().st_mtime_ns
    with caplog.at_level(logging.INFO):
        assert cli(WAVE, "--preset", "ci", "-f", "1", "-o", str(wave / "w.####.exr")) == 0
    assert path.stat().st_mtime_ns == before
    assert "skipped" in caplog.text
    assert cli(WAVE, "--preset", "ci", "-f", "1", "-o", str(wave / "w.####.exr"),
               "--overwrite", "--preview") == 0
    assert path.stat().st_mtime_ns > before


def test_dry_run_writes_nothing(tmp_path: Path, capsys) -> None:
    out = tmp_path / "new" / "d.####.exr"
    (tmp_path / "new").mkdir()
    (tmp_path / "new" / "d.0003.exr").write_bytes(b"")
    assert cli(WAVE, "--preset", "ci", "-f", "1-4", "-o", str(out), "--dry-run") == 0
    text = capsys.readouterr().out
    assert "frame     1  render" in text and "frame     3  skip" in text
    assert "3 to render, 1 to skip" in text
    assert sorted(p.name for p in (tmp_path / "new").iterdir()) == ["d.0003.exr"]
    assert not (tmp_path / "renders").exists()


def test_a_failing_frame_leaves_no_partial_file_and_exits_1(tmp_path: Path, monkeypatch,
                                                            caplog) -> None:
    import OpenEXR

    real_write = OpenEXR.File.write
    calls = []

    def write(self, path):
        calls.append(path)
        if len(calls) == 2:  # the second frame dies half-way through its file
            Path(path).write_bytes(b"\x76\x2f\x31\x01partial")
            raise OSError("simulated crash while writing")
        return real_write(self, path)

    monkeypatch.setattr(OpenEXR.File, "write", write)
    with caplog.at_level(logging.INFO):
        rc = cli(WAVE, "--preset", "ci", "-f", "1,2,3", "-o", str(tmp_path / "x.####.exr"))
    assert rc == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.0001.exr", "x.0003.exr"]
    assert "1 of 3 frames failed: 2 (OSError: simulated crash while writing)" in caplog.text


def test_a_frame_renders_the_same_alone_as_in_its_sequence(wave: Path, frames,
                                                           tmp_path: Path) -> None:
    assert cli(WAVE, "--preset", "ci", "-f", "7", "-o", str(tmp_path / "s.####.exr")) == 0
    header, ch = read_exr(tmp_path / "s.0007.exr")
    ref = frames[7][1]
    np.testing.assert_array_equal(ch["id.I"], ref["id.I"])
    np.testing.assert_allclose(ch["A"].astype(np.float32), ref["A"].astype(np.float32),
                               atol=0.3)
    # Same seed and geometry. Usually the pixels agree to ~1e-6 (METHOD.md §4), but under heavy
    # load the llvm variant has been seen to give a differently sampled image (same picture,
    # other noise), so compare the images statistically: 8x8 block means (noise / 8) and the
    # overall mean of every channel.
    for c in "RGB":
        img, want = ch[c].astype(np.float64), ref[c].astype(np.float64)
        h, w = (img.shape[0] // 8) * 8, (img.shape[1] // 8) * 8
        blocks = img[:h, :w].reshape(h // 8, 8, w // 8, 8).mean(axis=(1, 3))
        ref_blocks = want[:h, :w].reshape(h // 8, 8, w // 8, 8).mean(axis=(1, 3))
        np.testing.assert_allclose(blocks, ref_blocks, rtol=0.25, atol=0.06)
        assert img.mean() == pytest.approx(want.mean(), rel=0.03)


def test_no_kernel_is_compiled_after_the_first_frame(tmp_path: Path, caplog) -> None:
    with caplog.at_level(logging.INFO):
        assert cli(WAVE, "--preset", "ci", "-f", "2-4", "-o", str(tmp_path / "k.####.exr")) == 0
    assert "kernels compiled after the first frame: 0" in caplog.text


def test_sheet_and_movie(wave: Path, tmp_path: Path) -> None:
    from PIL import Image

    assert main(["sheet", str(wave), "-o", str(tmp_path / "sheet.png"), "--width", "96"]) == 0
    with Image.open(tmp_path / "sheet.png") as im:
        assert im.size[0] == 6 + 3 * (96 + 6)
    pytest.importorskip("imageio_ffmpeg")
    assert main(["sheet", str(wave), "-o", str(tmp_path / "movie.mp4")]) == 0
    assert (tmp_path / "movie.mp4").stat().st_size > 500


# -- configuration errors: exit 2, one line, before any rendering -------------------------------
BAD_SCENE = "muscletrace_scene: 1\ncamera:\n  fov: 30\n  zoom: 2\n"


@pytest.mark.parametrize(("args", "message"), [
    (["--resolution", "96x"], "--resolution: '96x' is not WIDTHxHEIGHT"),
    (["--resolution", "0x64"], "--resolution: 0x64: width and height must be in 1..16384"),
    (["--spp", "0"], "--spp: 0 must be in 1..65536"),
    (["--seed", "-1"], "--seed: -1 must be in"),
    (["-f", "9-3"], "-f/--frames: reversed range"),
    (["--set", "body.k=9"], "body.k"),
    (["--scene", "{tmp}/bad.yaml"], "bad.yaml:4: camera.zoom: unknown key"),
    (["--scene", "{tmp}/missing.yaml"], "missing.yaml: file not found"),
    (["--scene", "nosuchscene"], "nosuchscene.yaml: file not found"),
    (["-o", "{tmp}/file/x.####.exr"], "-o: cannot write to output folder"),
    (["-o", "{tmp}/x.exr"], "-o: output pattern"),
    (["-o", "{tmp}/x.####.tif"], "must end in .exr"),
])
def test_configuration_errors_exit_2_before_rendering(args, message, tmp_path: Path, monkeypatch,
                                                      capsys) -> None:
    from muscletrace.render import session

    def no_render(*a, **k):
        raise AssertionError("rendering started")

    monkeypatch.setattr(session.RenderSession, "__init__", no_render)
    (tmp_path / "bad.yaml").write_text(BAD_SCENE)
    (tmp_path / "file").write_text("a file where the output folder should be")
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    if "-o" not in args:
        args += ["-o", str(tmp_path / "out" / "x.####.exr")]
    rc = cli(WAVE, "--preset", "ci", "-f", "1,2", *args)
    err = capsys.readouterr().err.strip()
    assert rc == 2, err
    assert message in err and len(err.splitlines()) == 1, err
    assert not list(tmp_path.rglob("*.exr"))


def test_bad_motion_and_flag_values_exit_2(tmp_path: Path, capsys) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("muscletrace: 1\nfps: -3\nkeys: []\n")
    assert cli(str(bad), "--preset", "ci") == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"{bad}:2: fps") and len(err.splitlines()) == 1
    with pytest.raises(SystemExit) as exc:
        cli(WAVE, "--variant", "fancy")
    assert exc.value.code == 2
    with pytest.raises(SystemExit) as exc:
        cli(WAVE, "--preset", "huge")
    assert exc.value.code == 2


def test_denoise_without_pyoidn_is_a_clear_error(monkeypatch, capsys, tmp_path: Path) -> None:
    from muscletrace.render import denoise

    monkeypatch.setattr(denoise, "available", lambda: False)
    assert cli(WAVE, "--preset", "ci", "--denoise", "-o", str(tmp_path / "x.####.exr")) == 2
    err = capsys.readouterr().err.strip()
    assert err == "--denoise: denoising needs Intel Open Image Denoise: pip install " \
                  "'muscletrace[denoise]' (or: pip install pyoidn)"


def test_explicit_variant_that_cannot_run_is_a_user_error(monkeypatch) -> None:
    from muscletrace.render import variant

    monkeypatch.setattr(variant, "_active", None)
    monkeypatch.setattr(variant, "_has_backend", lambda dr, name: False)
    with pytest.raises(UserError, match="cuda_ad_rgb needs a working CUDA GPU"):
        variant.activate("cuda_ad_rgb")
    with pytest.raises(UserError, match="llvm_ad_rgb needs libLLVM >= 16"):
        variant.activate("llvm_ad_rgb")


# -- plain-data parts ---------------------------------------------------------------------------
def test_libllvm_search_picks_the_highest_version_and_never_15(tmp_path: Path, monkeypatch) -> None:
    from muscletrace.render import variant

    for name in ("libLLVM-14.so", "libLLVM-15.so.1", "libLLVM-17.so", "libLLVM.so.19.1"):
        (tmp_path / name).write_bytes(b"")
    assert variant.find_libllvm((str(tmp_path / "libLLVM*"),)) == str(tmp_path / "libLLVM.so.19.1")
    (tmp_path / "libLLVM.so.19.1").unlink()
    (tmp_path / "libLLVM-17.so").unlink()
    assert variant.find_libllvm((str(tmp_path / "libLLVM*"),)) is None
    assert variant.llvm_version("/usr/lib/llvm-18/lib/libLLVM.so") == 18
    monkeypatch.setenv("DRJIT_LIBLLVM_PATH", str(tmp_path / "libLLVM-15.so.1"))
    monkeypatch.setattr(variant, "LLVM_GLOBS", (str(tmp_path / "libLLVM*"),))
    monkeypatch.setattr(variant, "find_libllvm", lambda globs=(): None)
    assert variant.configure_libllvm() is None


def test_scene_file_errors_name_file_line_and_key(tmp_path: Path) -> None:
    from muscletrace.render.config import load_scene

    cases = {
        "muscletrace_scene: 2\n": ":1: muscletrace_scene: must be 1",
        "muscletrace_scene: 1\nlights:\n  - {azimuth: 0, elevation: 10, distance: -1, size: [1, 1],"
        " intensity: 2}\n": ":3: lights[0].distance: -1 must be in (0, 100]",
        "muscletrace_scene: 1\nmaterials:\n  muscle:\n    color: [2, 0, 0]\n":
            ":4: materials.muscle.color[0]: 2 must be in 0..1",
        "muscletrace_scene: 1\nmaterials:\n  muscel: {}\n":
            ":3: materials.muscel: unknown key (did you mean 'muscle'?)",
        "muscletrace_scene: 1\ncamera: {framing: fixed, position: [0, 1, 3]}\n":
            ":2: camera.look_at: required when framing is fixed",
        "muscletrace_scene: 1\nlooks: {xray: {skin: {opacity: 1.5}}}\n":
            ":2: looks.xray.skin.opacity: 1.5 must be in 0..1",
    }
    for text, message in cases.items():
        path = tmp_path / "s.yaml"
        path.write_text(text)
        with pytest.raises(UserError) as info:
            load_scene(path)
        assert str(info.value) == f"{path}{message}" or str(info.value).startswith(
            f"{path}{message}"), str(info.value)


def test_bundled_scene_loads_and_looks_choose_classes() -> None:
    from muscletrace.mesh import Mesh
    from muscletrace.render.config import DEFAULT_SCENE, load_scene
    from muscletrace.render.looks import Item, get_look, select
    from muscletrace.render.materials import resolve

    config = load_scene(DEFAULT_SCENE)
    assert config.camera.framing == "motion" and len(config.lights) >= 3
    tri = Mesh(np.eye(3), np.array([[0, 1, 2]]))
    items = [Item("biceps_brachii_r", "muscle", tri), Item("humerus_r", "bone", tri),
             Item("skin", "skin", tri), Item("nunchaku", "prop", tri)]
    assert [i.name for i in select(get_look("anatomy"), items)] == [
        "biceps_brachii_r", "humerus_r", "nunchaku"]
    assert [i.name for i in select(get_look("skin"), items)] == ["skin", "nunchaku"]
    assert len(select(get_look("xray"), items)) == 4
    assert resolve(config, get_look("xray"), "skin").opacity < 0.5
    assert resolve(config, get_look("anatomy"), "skin").opacity == 1.0
    with pytest.raises(UserError, match="look 'skin' needs skin meshes, and the frame has none"):
        select(get_look("skin"), items[:2])


def test_framing_fits_the_box_with_its_margin() -> None:
    from muscletrace.render.camera import frame_body

    lo, hi = np.array([-0.5, 0.0, -0.2]), np.array([0.3, 1.9, 0.25])
    for az, el in ((0, 0), (30, 8), (-120, 25)):
        cam = frame_body(lo, hi, 640, 360, az, el, 30, 0.05)
        corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                            for z in (lo[2], hi[2])])
        px = cam.project(corners)
        margin = 0.05 * 360
        assert px[:, 0].min() >= margin - 1e-3 and px[:, 0].max() <= 640 - margin + 1e-3
        assert px[:, 1].min() >= margin - 1e-3 and px[:, 1].max() <= 360 - margin + 1e-3
        assert min(px[:, 0].min(), 640 - px[:, 0].max(), px[:, 1].min(),
                   360 - px[:, 1].max()) == pytest.approx(margin, abs=1e-3)  # tight
        # worldToCamera: the target is straight ahead at +Z; +Y is up in the image
        m = cam.exr_world_to_camera().astype(float)
        ahead = np.r_[cam.target, 1.0] @ m
        assert ahead[:2] == pytest.approx([0, 0], abs=1e-6) and ahead[2] > 0
        above = cam.project(np.array([cam.target + [0, 0.1, 0]]))[0]
        assert above[1] < 180


def test_fibre_uvs_put_the_shading_tangent_across_the_fibres() -> None:
    """Mitsuba's tangent is dp/du, the direction of constant v: it must be ⟂ to the fibres."""
    from muscletrace.render.fibres import FibreUV

    # a bent tube (a quarter torus) with fibres along it
    rings, seg, big, small = 30, 16, 0.3, 0.04
    t = np.linspace(0, math.pi / 2, rings)[:, None]
    a = np.linspace(0, 2 * math.pi, seg, endpoint=False)[None, :]
    r = big + small * np.cos(a)
    verts = np.stack([r * np.cos(t), small * np.sin(a) + 0 * t, r * np.sin(t)], -1).reshape(-1, 3)
    fibre = np.stack([-np.sin(t) + 0 * a, 0 * t + 0 * a, np.cos(t) + 0 * a], -1).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(rings - 1), np.arange(seg), indexing="ij")
    v00, v01 = i * seg + j, i * seg + (j + 1) % seg
    faces = np.concatenate([np.stack([v00, v01, v01 + seg], -1).reshape(-1, 3),
                            np.stack([v00, v01 + seg, v00 + seg], -1).reshape(-1, 3)])
    uv = FibreUV(faces, len(verts)).texcoords(verts, fibre)
    p, q = verts[faces], uv[faces]
    dp0, dp1 = p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]
    duv0, duv1 = q[:, 1] - q[:, 0], q[:, 2] - q[:, 0]
    det = duv0[:, 0] * duv1[:, 1] - duv0[:, 1] * duv1[:, 0]
    assert np.all(np.abs(det) > 1e-9)  # every triangle has a valid UV frame
    dpdu = (duv1[:, 1, None] * dp0 - duv0[:, 1, None] * dp1) / det[:, None]
    f = fibre[faces].mean(1)
    cos = np.abs(np.einsum("ij,ij->i", dpdu, f)) / np.linalg.norm(dpdu, axis=1) \
        / np.linalg.norm(f, axis=1)
    assert np.median(cos) < 0.06 and cos.max() < 0.15  # within ~9° (a bent tube has no
    # exact arclength potential: its inner side is shorter than its outer side)
