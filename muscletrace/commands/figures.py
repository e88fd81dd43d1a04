"""``muscletrace figures OUTDIR``: the paper's figures as labelled PNG contact sheets of real renders.

Each figure renders a bundled motion (``motions/``) at a few frames and lays the frames out in a
labelled sheet (METHOD.md §1.7):

- ``fig8_elbow.png``: the elbow bend with k = 1.0 and k = 1.5 side by side at frames 11 and 31,
  the camera framing the right arm;
- ``fig9_knee_kick.png``: the knee kick at frames 1, 11, 21 and 31, the whole body from its
  kicking side;
- ``fig10_nunchaku.png``: the nunchaku swing at frames 40, 60, 80 and 100, the whole body.

These are the ``anatomy`` look; the same sheets in the other looks are ``<figure>_skin.png`` and
``<figure>_xray.png``. A figure's camera is the scene's, with the figure's own azimuth, elevation
and (for the arm) ``camera.focus`` (see :mod:`muscletrace.render.config`). A sheet that cannot
be made (a failed render) is reported at the end, the others are still written, and the command
exits 1; it exits 0 when every sheet was written and 2 on a usage error found before rendering. The rendered EXR frames are kept under ``OUTDIR/frames/`` with ``--keep-frames``.
"""

from __future__ import annotations

import argparse
import logging
import math
import sys
import tempfile
import time
from dataclasses import dataclass, replace
from pathlib import Path

from ..errors import UserError

log = logging.getLogger(__name__)

#: the bundled motions the figures show
MOTIONS_DIR = Path(__file__).resolve().parents[2] / "motions"
LOOK_NAMES = ("anatomy", "skin", "xray")
#: a figure focus entry standing for every bone of the body (frame the body, not its props)
BONES = "@bones"


@dataclass(frozen=True)
class Figure:
    """One sheet: a motion, its variants (label, ``--set`` overrides), frames and camera."""

    name: str
    title: str
    motion: str
    frames: tuple[int, ...]
    variants: tuple[tuple[str, tuple[str, ...]], ...] = (("", ()),)
    azimuth: float = 28.0
    elevation: float = 6.0
    fov: float = 30.0
    margin: float = 0.05
    focus: tuple[str, ...] = ()  # bones (or props) to frame; (BONES,): the whole skeleton
    aspect: float = 0.75  # width / height of each frame
    columns: int | None = None


FIGURES = (
    Figure("fig8_elbow", "Fig. 8  elbow bend, k = 1.0 vs k = 1.5", "elbow_bend.yaml", (11, 31),
           variants=(("k = 1.0", ("body.k=1.0",)), ("k = 1.5", ("body.k=1.5",))),
           azimuth=-90.0, elevation=6.0, fov=26.0, margin=0.03,
           focus=("humerus_r", "radius_r", "ulna_r", "hand_r"), aspect=1.0, columns=2),
    Figure("fig9_knee_kick", "Fig. 9  knee kick, k = 1.5", "knee_kick.yaml", (1, 11, 21, 31),
           azimuth=-62.0, elevation=5.0, margin=0.04, columns=4),
    Figure("fig10_nunchaku", "Fig. 10  nunchaku swing, k = 1.5", "nunchaku.yaml",
           (40, 60, 80, 100), azimuth=20.0, elevation=6.0, margin=0.04, focus=(BONES,),
           columns=4),
)


def register(subparsers) -> None:
    from .render import PRESETS, VARIANT_NAMES

    p = subparsers.add_parser(
        "figures", help="render the paper's figures as labelled contact sheets",
        description="Render the paper's figures (elbow bend k = 1.0 vs 1.5, knee kick, nunchaku) "
                    "from the bundled motions and write them as labelled PNG contact sheets into "
                    "OUTDIR: fig8_elbow.png, fig9_knee_kick.png, fig10_nunchaku.png (anatomy "
                    "look) and the same with _skin and _xray for the other looks. Exit 0: all "
                    "written; 1: some set could not be made (named at the end); 2: usage error.")
    p.add_argument("outdir", metavar="OUTDIR", help="folder for the sheets (created if needed)")
    p.add_argument("--preset", choices=tuple(PRESETS), default="preview",
                   help="render quality per frame: ci, preview (default), film")
    p.add_argument("--spp", type=int, metavar="N", help="samples per pixel (overrides the preset)")
    p.add_argument("--resolution", metavar="WxH",
                   help="size of every frame (default: the preset's pixel count at each "
                        "figure's aspect ratio)")
    p.add_argument("--looks", default=",".join(LOOK_NAMES), metavar="LOOKS",
                   help="comma list of looks to make (default: anatomy,skin,xray)")
    p.add_argument("--only", metavar="FIGURES",
                   help="comma list of figures to make, e.g. fig8_elbow (default: all)")
    p.add_argument("--variant", choices=VARIANT_NAMES, default="auto", help="Mitsuba variant")
    p.add_argument("--seed", type=int, default=0, metavar="N", help="sampler seed (default 0)")
    p.add_argument("--keep-frames", action="store_true",
                   help="keep the rendered EXR frames under OUTDIR/frames/")
    p.add_argument("--motions", metavar="DIR", default=str(MOTIONS_DIR),
                   help="folder of the bundled motions (default: the repository's motions/)")
    p.set_defaults(func=run)


def frame_size(preset: tuple, aspect: float) -> tuple[int, int]:
    """The preset's pixel count at ``aspect`` (width / height), even sizes."""
    width, height = preset[0], preset[1]
    h = math.sqrt(width * height / aspect)
    return max(2, 2 * round(aspect * h / 2)), max(2, 2 * round(h / 2))


def _choices(text: str, allowed: tuple[str, ...], flag: str) -> tuple[str, ...]:
    items = tuple(x.strip() for x in text.split(",") if x.strip())
    bad = [x for x in items if x not in allowed]
    if bad or not items:
        raise UserError(f"{bad[0] if bad else text!r} is not one of {', '.join(allowed)}",
                        key=flag)
    return items


def run(args: argparse.Namespace) -> int:
    from ..motion import load_motion
    from ..output.atomic import check_writable
    from ..render.config import load_scene, resolve_scene_path
    from ..render.pipeline import RenderOptions
    from .render import PRESETS, parse_resolution

    looks = _choices(args.looks, LOOK_NAMES, "--looks")
    figures = [f for f in FIGURES if args.only is None
               or f.name in _choices(args.only, tuple(x.name for x in FIGURES), "--only")]
    preset = PRESETS[args.preset]
    spp = preset[2] if args.spp is None else args.spp
    if not 1 <= spp <= 1 << 16:
        raise UserError(f"{spp} must be in 1..65536", key="--spp")
    fixed = parse_resolution(args.resolution) if args.resolution else None
    outdir = Path(args.outdir)
    try:
        check_writable(outdir)
    except OSError as exc:
        raise UserError(f"cannot write to this folder: {exc.strerror or exc}",
                        file=str(outdir)) from None
    denoise = preset[3]
    if denoise == "auto":
        from ..render import denoise as oidn

        denoise = oidn.available()
    # load every motion and scene first: a bad file is a usage error before any rendering
    jobs = []
    bones: tuple[str, ...] = ()
    if any(BONES in fig.focus for fig in figures):
        from ..body.bones import default_bones

        bones = tuple(default_bones())
    for fig in figures:
        focus = tuple(n for x in fig.focus for n in ((x,) if x != BONES else bones))
        for label, overrides in fig.variants:
            motion = load_motion(Path(args.motions) / fig.motion, overrides=overrides)
            config = load_scene(resolve_scene_path(None, motion.scene))
            camera = replace(config.camera, framing="motion", azimuth=fig.azimuth,
                             elevation=fig.elevation, fov=fig.fov, margin=fig.margin,
                             focus=focus, position=None, look_at=None)
            jobs.append((fig, label, motion, replace(config, camera=camera)))
    frames_root = outdir / "frames" if args.keep_frames else Path(
        tempfile.mkdtemp(prefix="muscletrace-figures-"))
    failures: list[str] = []
    written: list[Path] = []
    t_start = time.perf_counter()
    for look in looks:
        for fig in figures:
            name = fig.name + ("" if look == "anatomy" else f"_{look}")
            width, height = fixed or frame_size(preset, fig.aspect)
            options = RenderOptions(width=width, height=height, spp=spp, look=look,
                                    variant=args.variant, seed=args.seed, denoise=bool(denoise),
                                    denoise_quality=preset[4], aov_samples=preset[5],
                                    skin_resolution=preset[6])
            try:
                images, labels = _render_figure(fig, [j for j in jobs if j[0] is fig], options,
                                                frames_root / name)
            except UserError as err:
                failures.append(f"{name}.png: not made: {err.reason}")
                continue
            except Exception as exc:  # noqa: BLE001 - a failed render: report it, go on
                log.exception("%s.png: rendering failed", name)
                failures.append(f"{name}.png: rendering failed: {exc}")
                continue
            path = outdir / f"{name}.png"
            _write_sheet(path, images, labels, fig, look)
            written.append(path)
            log.info("%s (%d frames)", path, len(images))
    log.info("figures: %d sheets written in %.1f s", len(written), time.perf_counter() - t_start)
    if failures:
        print(f"muscletrace figures: {len(failures)} of {len(looks) * len(figures)} sheets not "
              "made:", file=sys.stderr)
        for line in failures:
            print(f"  {line}", file=sys.stderr)
        return 1
    return 0


def _render_figure(fig: Figure, jobs: list, options, folder: Path):
    """Render every (variant, frame) of a figure; returns the sRGB images and their labels."""
    from ..output.exr import read_rgb
    from ..output.preview import to_srgb8
    from ..output.sequence import PlannedFrame
    from ..render.pipeline import RenderJob

    images, labels = [], []
    cells = {}
    for _fig, label, motion, config in jobs:
        job = RenderJob(motion, config, options)
        job.check(fig.frames[0])  # a look that cannot work: UserError, before rendering
        sub = folder / (label.replace(" ", "").replace("=", "") or "frames")
        sub.mkdir(parents=True, exist_ok=True)
        for f in fig.frames:
            path = sub / f"{fig.name}.{f:04d}.exr"
            job.render_frame(PlannedFrame(f, path, "render"))
            _, rgb = read_rgb(path)
            cells[(label, f)] = to_srgb8(rgb)
    # rows: frames; columns: variants (fig. 8), or one row of frames
    for f in fig.frames:
        for label, _ in fig.variants:
            images.append(cells[(label, f)])
            labels.append(f"frame {f}" + (f", {label}" if label else ""))
    return images, labels


def _write_sheet(path: Path, images, labels, fig: Figure, look: str) -> None:
    from ..output.preview import contact_sheet, write_png

    columns = len(fig.variants) if len(fig.variants) > 1 else (fig.columns or len(images))
    title = f"{fig.title}  ({look})"
    width = images[0].shape[1]
    sheet = contact_sheet(images, labels, columns=columns, thumb_width=max(width, 160),
                          title=title)
    write_png(path, sheet)
