"""``muscletrace validate MOTION``: check a motion file and print a one-line summary."""

from __future__ import annotations

import argparse
import sys

from .common import add_motion_argument, add_set_argument, format_frames, load_motion_args


def register(sub) -> None:
    p = sub.add_parser("validate", help="check a motion file",
                       description="Check a motion file against schema version 1 and the "
                                   "body's joint ranges; print a one-line summary (exit 0) or "
                                   "one error line (exit 2).")
    add_motion_argument(p)
    add_set_argument(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    motion = load_motion_args(args)
    channels = sorted({f"{j}.{d}" for key in motion.keys for j, dofs in key.pose.items()
                       for d in dofs})
    print(f"{args.motion}: ok: {motion.name}, {len(motion.frames)} frames "
          f"({format_frames(list(motion.frames))}) at {motion.fps:g} fps, {len(motion.keys)} "
          f"keys, {len(channels)} animated DOFs, k={motion.body.k:g}, "
          f"{motion.interpolation} interpolation", file=sys.stdout)
    return 0
