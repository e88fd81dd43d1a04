"""``muscletrace render``: path-trace a motion into an EXR sequence.

Everything that can be wrong with the flags, the motion, the scene, the look or the output folder is
found before the first frame renders (exit 2). Then frames render one by one; a failed frame is
named at the end and the command exits 1, the others are still written.
"""

from __future__ import annotations

import argparse
import logging
import re
import sys
from pathlib import Path

from ..errors import UserError

log = logging.getLogger(__name__)

#: preset -> (width, height, spp, denoise ("auto": when pyoidn is installed), OIDN quality,
#: AOV rays per axis, skin resolution)
PRESETS = {
    "ci": (96, 64, 4, False, "high", 1, "coarse"),
    "preview": (640, 360, 16, "auto", "fast", 2, "default"),
    "film": (1920, 1080, 256, "auto", "high", 3, "default"),
}
SKIN_RESOLUTIONS = ("default", "coarse")
LOOK_NAMES = ("anatomy", "skin", "xray")
VARIANT_NAMES = ("auto", "scalar_rgb", "llvm_ad_rgb", "cuda_ad_rgb")
MAX_SIZE = 16384


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "render", help="path-trace a motion into EXR frames",
        description="Path-trace MOTION with Mitsuba 3 into one EXR per frame (beauty, alpha, "
                    "albedo, normals, depth, object ids). Frames already on disk are skipped "
                    "unless --overwrite.")
    p.add_argument("motion", metavar="MOTION", help="motion file (YAML)")
    p.add_argument("-o", "--output", metavar="PATTERN",
                   help="output path; #### or %%04d is the frame number "
                        "(default: renders/<name>/<name>.####.exr)")
    p.add_argument("-f", "--frames", metavar="FRAMES",
                   help="frames to render, e.g. 1-31, 1-31x5, 1,11,21 (default: the motion's)")
    p.add_argument("--preset", choices=tuple(PRESETS), default="preview",
                   help="quality preset: ci (96x64, 4 spp), preview (640x360, 16 spp, denoised "
                        "when pyoidn is installed), film (1920x1080, 256 spp); default preview")
    p.add_argument("--spp", type=int, metavar="N", help="samples per pixel (overrides the preset)")
    p.add_argument("--resolution", metavar="WxH", help="image size, e.g. 1280x720")
    p.add_argument("--look", choices=LOOK_NAMES, default="anatomy",
                   help="anatomy (bones + muscles), skin, xray (through a translucent skin)")
    p.add_argument("--skin-resolution", choices=SKIN_RESOLUTIONS, default=None,
                   help="skin mesh for the skin and xray looks: default (about 40k vertices) or "
                        "coarse (about 6.7k); default: coarse for the ci preset, else default")
    p.add_argument("--variant", choices=VARIANT_NAMES, default="auto",
                   help="Mitsuba variant (auto: cuda_ad_rgb, else llvm_ad_rgb, else scalar_rgb)")
    p.add_argument("--seed", type=int, default=0, metavar="N", help="sampler seed (default 0)")
    p.add_argument("--denoise", action="store_true", default=None,
                   help="denoise with Intel Open Image Denoise (needs the 'denoise' extra)")
    p.add_argument("--preview", action="store_true", help="also write an sRGB PNG next to each EXR")
    p.add_argument("--overwrite", action="store_true", help="render frames that already exist")
    p.add_argument("--dry-run", action="store_true",
                   help="print the frame plan (render or skip, and the path) and render nothing")
    p.add_argument("--scene", metavar="SCENE",
                   help="scene file, or the name of a bundled scene (default: the motion's "
                        "scene:, else studio)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", dest="overrides",
                   help="override a motion value, e.g. --set body.k=1.5 (repeatable)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def parse_resolution(text: str) -> tuple[int, int]:
    match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not match:
        raise UserError(f"{text!r} is not WIDTHxHEIGHT, e.g. 1280x720", key="--resolution")
    w, h = int(match[1]), int(match[2])
    if not (1 <= w <= MAX_SIZE and 1 <= h <= MAX_SIZE):
        raise UserError(f"{w}x{h}: width and height must be in 1..{MAX_SIZE}", key="--resolution")
    return w, h


def options_from_args(args: argparse.Namespace):
    """Preset + flags -> :class:`~muscletrace.render.pipeline.RenderOptions` (or UserError)."""
    from ..render import denoise as oidn
    from ..render.pipeline import RenderOptions

    width, height, spp, denoise, quality, aov, skin = PRESETS[args.preset]
    skin = args.skin_resolution or skin
    if args.resolution is not None:
        width, height = parse_resolution(args.resolution)
    if args.spp is not None:
        if not 1 <= args.spp <= 1 << 16:
            raise UserError(f"{args.spp} must be in 1..65536", key="--spp")
        spp = args.spp
    if not 0 <= args.seed < 2**31:
        raise UserError(f"{args.seed} must be in 0..{2**31 - 1}", key="--seed")
    if args.denoise:
        oidn.require()
        denoise = True
    elif denoise == "auto":
        denoise = oidn.available()
        if not denoise:
            log.info("not denoising: pyoidn is not installed (%s)", oidn.INSTALL_HINT)
    return RenderOptions(width=width, height=height, spp=spp, look=args.look,
                         variant=args.variant, seed=args.seed, denoise=bool(denoise),
                         denoise_quality=quality, preview_png=args.preview, aov_samples=aov,
                         skin_resolution=skin)


def run(args: argparse.Namespace) -> int:
    from ..motion import load_motion, parse_frames
    from ..output.sequence import describe_plan, plan_frames, prepare_folders, run_plan
    from ..render.config import load_scene, resolve_scene_path

    options = options_from_args(args)
    motion = load_motion(args.motion, overrides=args.overrides)
    if args.frames is not None:
        try:
            frames = parse_frames(args.frames)
        except ValueError as exc:
            raise UserError(str(exc), key="-f/--frames") from None
    else:
        frames = list(motion.frames)
    scene_path = resolve_scene_path(args.scene, motion.scene)
    config = load_scene(scene_path)
    pattern = args.output or str(Path("renders") / motion.name / f"{motion.name}.####.exr")
    plan = plan_frames(pattern, frames, args.overwrite)

    from ..render.pipeline import RenderJob

    todo = [p for p in plan if p.action == "render"]
    job = RenderJob(motion, config, options)
    if todo or args.dry_run:
        job.check(todo[0].frame if todo else plan[0].frame)  # a look that cannot work: exit 2
    if args.dry_run:
        print("\n".join(describe_plan(plan)))
        return 0
    prepare_folders(plan)
    log.info("%s: %d frames (%d to render) -> %s", motion.path, len(plan), len(todo), pattern)
    report = run_plan(plan, job.render_frame,
                      progress=not args.no_progress and sys.stderr.isatty())
    if job.session is not None:
        log.info("kernels compiled after the first frame: %d", job.session.compiled_after_first())
    return report.exit_code
