"""Arguments and helpers shared by several sub-commands (one definition each)."""

from __future__ import annotations

import argparse

from ..errors import UserError
from ..motion import Motion, format_frames, load_motion, parse_frames


def add_motion_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("motion", metavar="MOTION", help="motion file (YAML, schema version 1)")


def add_frames_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("-f", "--frames", metavar="FRAMES",
                        help="frames to use: 7, 1-31, 1-31x5 or lists like 1-10,20,40-100x20 "
                             "(default: the motion's frame range)")


def add_set_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--set", dest="overrides", metavar="KEY=VALUE", action="append",
                        default=[], help="override a motion key by its dotted path, e.g. "
                                         "--set body.k=1.5 (repeatable)")


def load_motion_args(args: argparse.Namespace) -> Motion:
    """The motion named on the command line, with its ``--set`` overrides applied."""
    return load_motion(args.motion, overrides=getattr(args, "overrides", ()))


def selected_frames(args: argparse.Namespace, motion: Motion) -> list[int]:
    """Frames chosen by ``-f/--frames``, else the motion's own range."""
    if getattr(args, "frames", None) is None:
        return list(motion.frames)
    try:
        return parse_frames(args.frames)
    except ValueError as exc:
        raise UserError(f"{exc}", file="-f/--frames", key=str(args.frames)) from None


__all__ = ["add_frames_argument", "add_motion_argument", "add_set_argument", "format_frames",
           "load_motion_args", "selected_frames"]
