"""Render benchmark: the persistent scene against a fresh process per frame, and the share of a
preview frame spent outside Mitsuba's render call.

(a) one ``muscletrace render --preset ci -f 1-20`` process (scene built once, vertices updated per
    frame); (b) twenty ``muscletrace render --preset ci -f N`` processes, one per frame. Both are
    timed end to end (wall clock, start-up included) and reported as seconds per frame; target:
    (a) at least 2x faster. Then, in this process, ``--preset preview`` frames are rendered and
    each frame's time is split into Mitsuba's render call and the rest (geometry, vertex update,
    AOV pass, denoise, EXR write); target: the rest <= 25 % of the frame (the first frame, which
    compiles the kernels, is reported separately).

Usage: ``python benchmarks/bench_render.py [--frames 20] [--preview-frames 6] [--motion M]``.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def cli(*args: str) -> float:
    """Wall seconds of one ``muscletrace`` process."""
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "muscletrace.cli", "-q", *args], check=True,
                   cwd=REPO)
    return time.perf_counter() - t0


def persistent_vs_fresh(motion: str, n: int, out: Path) -> None:
    frames = f"1-{n}"
    a = cli("render", motion, "--preset", "ci", "-f", frames, "-o", str(out / "a" / "a.####.exr"),
            "--no-progress")
    b = sum(cli("render", motion, "--preset", "ci", "-f", str(f), "-o",
                str(out / "b" / "b.####.exr"), "--no-progress") for f in range(1, n + 1))
    print(f"ci preset, {n} frames of {Path(motion).name} (96x64, 4 spp), wall clock incl. start-up")
    print(f"  (a) persistent scene, one process : {a / n:6.3f} s/frame  ({a:.1f} s total)")
    print(f"  (b) fresh process per frame       : {b / n:6.3f} s/frame  ({b:.1f} s total)")
    print(f"  ratio (b)/(a)                     : {b / a:6.2f}x   (target >= 2x)")


def preview_share(motion: str, n: int, out: Path) -> None:
    import logging

    from muscletrace.motion import load_motion
    from muscletrace.output.sequence import plan_frames, prepare_folders, run_plan
    from muscletrace.render import denoise
    from muscletrace.render.config import DEFAULT_SCENE, load_scene
    from muscletrace.render.pipeline import RenderJob, RenderOptions

    logging.basicConfig(level=logging.WARNING)
    m = load_motion(motion)
    from muscletrace.commands.render import PRESETS

    width, height, spp, _, quality, aov = PRESETS["preview"]
    options = RenderOptions(width, height, spp, denoise=denoise.available(),
                            denoise_quality=quality, aov_samples=aov)
    job = RenderJob(m, load_scene(DEFAULT_SCENE), options)
    plan = plan_frames(str(out / "p" / "p.####.exr"), list(m.frames)[:n], True)
    prepare_folders(plan)
    report = run_plan(plan, job.render_frame, progress=False)
    rows = [r.timings for r in report.written]
    keys = ("geometry", "update", "render", "aov", "denoise", "write")
    print(f"preview preset ({width}x{height}, {spp} spp, denoise="
          f"{quality if options.denoise else 'off'}), "
          f"{len(rows)} frames; seconds per frame:")
    print("  frame  " + "  ".join(f"{k:>8}" for k in keys) + "     total  outside")
    for r, t in zip(report.written, rows, strict=True):
        total = sum(t.values())
        print(f"  {r.frame:5d}  " + "  ".join(f"{t.get(k, 0):8.3f}" for k in keys)
              + f"  {total:8.3f}  {100 * (1 - t['render'] / total):6.1f}%")
    steady = rows[1:] or rows
    share = statistics.mean(1 - t["render"] / sum(t.values()) for t in steady)
    share_no_dn = statistics.mean(
        (sum(t.values()) - t["render"] - t.get("denoise", 0)) / sum(t.values()) for t in steady)
    print(f"  outside Mitsuba's render call (frames after the first): {100 * share:.1f}% "
          f"(target <= 25%); without the denoiser: {100 * share_no_dn:.1f}%")
    print(f"  kernels compiled after the first frame: {job.session.compiled_after_first()}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--motion", default=str(REPO / "motions" / "example_wave.yaml"))
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--preview-frames", type=int, default=6)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench_render_") as tmp:
        persistent_vs_fresh(args.motion, args.frames, Path(tmp))
        preview_share(args.motion, args.preview_frames, Path(tmp))


if __name__ == "__main__":
    main()
