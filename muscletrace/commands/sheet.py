"""``muscletrace sheet``: a contact sheet (PNG) or a preview movie (MP4) of a folder of EXR frames.

Frames are ordered by their ``frame`` header attribute (else the number in the file name) and
tone-mapped like ``render --preview``; each sheet thumbnail is labelled with its frame number.
"""

from __future__ import annotations

import argparse
import logging
import re
from fractions import Fraction
from pathlib import Path

from ..errors import UserError

log = logging.getLogger(__name__)


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "sheet", help="contact sheet or preview movie of rendered frames",
        description="Make a contact sheet (-o sheet.png, frames labelled with their numbers) or a "
                    "preview movie (-o movie.mp4) from the EXR frames in DIR.")
    p.add_argument("dir", metavar="DIR", help="folder of EXR frames")
    p.add_argument("-o", "--output", metavar="FILE",
                   help="sheet.png or movie.mp4 (default: DIR/sheet.png)")
    p.add_argument("--columns", type=int, metavar="N", help="thumbnails per row (sheet)")
    p.add_argument("--width", type=int, default=320, metavar="PX",
                   help="thumbnail width in pixels (sheet; default 320)")
    p.add_argument("--fps", type=float, metavar="FPS",
                   help="movie frame rate (default: the frames' framesPerSecond)")
    p.add_argument("--exposure", type=float, default=0.0, metavar="STOPS",
                   help="exposure adjustment in stops (default 0)")
    p.set_defaults(func=run)


def _frame_number(header: dict, path: Path) -> int:
    if isinstance(header.get("frame"), int):
        return int(header["frame"])
    numbers = re.findall(r"\d+", path.stem)
    return int(numbers[-1]) if numbers else 0


def run(args: argparse.Namespace) -> int:
    from ..output.exr import read_rgb
    from ..output.preview import contact_sheet, to_srgb8, write_movie, write_png

    folder = Path(args.dir)
    if not folder.is_dir():
        raise UserError("not a folder", file=str(folder))
    output = Path(args.output) if args.output else folder / "sheet.png"
    kind = output.suffix.lower()
    if kind not in (".png", ".mp4"):
        raise UserError(f"{str(output)!r}: the output must end in .png (sheet) or .mp4 (movie)",
                        key="-o")
    if args.columns is not None and args.columns < 1:
        raise UserError("must be >= 1", key="--columns")
    if not 16 <= args.width <= 4096:
        raise UserError("must be in 16..4096", key="--width")
    if args.fps is not None and not args.fps > 0:
        raise UserError("must be > 0", key="--fps")
    paths = sorted(p for p in folder.glob("*.exr") if not p.name.startswith("."))
    if not paths:
        raise UserError("no .exr frames in this folder", file=str(folder))
    if not output.parent.is_dir():
        raise UserError(f"output folder {str(output.parent)!r} does not exist", key="-o")
    frames = []
    for path in paths:
        try:
            header, rgb = read_rgb(path)
        except Exception as exc:  # noqa: BLE001 - name the unreadable file
            raise UserError(f"cannot read EXR: {exc}", file=str(path)) from None
        frames.append((_frame_number(header, path), header, to_srgb8(rgb, args.exposure)))
    frames.sort(key=lambda item: item[0])
    sizes = {img.shape[:2] for _, _, img in frames}
    if len(sizes) > 1:
        listed = ", ".join(f"{w}x{h}" for h, w in sorted(sizes))
        raise UserError(f"frames differ in size ({listed})",
                        file=str(folder))
    if kind == ".png":
        look = frames[0][1].get("muscletrace/look")
        title = f"{folder.name}" + (f"  ({look})" if look else "")
        sheet = contact_sheet([img for _, _, img in frames], [f"frame {n}" for n, _, _ in frames],
                              columns=args.columns, thumb_width=args.width, title=title)
        write_png(output, sheet)
    else:
        fps = args.fps
        if fps is None:
            rate = frames[0][1].get("framesPerSecond")
            fps = float(Fraction(rate)) if rate is not None else 24.0
        write_movie(output, [img for _, _, img in frames], fps)
    log.info("%s: %d frames -> %s", folder, len(frames), output)
    return 0
