"""Display images: filmic tone mapping to sRGB PNGs, contact sheets, preview movies.

Linear Rec.709 scene values are exposed, passed through a filmic curve (Narkowicz's fit of the ACES
reference rendering transform: a soft toe, a long highlight shoulder, no clipping until very bright)
and encoded with the sRGB transfer function from colour-science. PNGs are written with Pillow,
movies with imageio-ffmpeg (H.264, yuv420p); both atomically (temporary file, then ``os.replace``).
"""

from __future__ import annotations

import math
import subprocess
import warnings
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from ..errors import UserError
from .atomic import atomic_path


def filmic(x: np.ndarray) -> np.ndarray:
    """Narkowicz 2015 ACES filmic fit, linear 0..inf -> display-linear 0..1."""
    x = np.maximum(x, 0.0)
    return np.clip((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0)


def to_srgb8(rgb: np.ndarray, exposure: float = 0.0) -> np.ndarray:
    """(H, W, 3) linear scene values -> (H, W, 3) uint8 sRGB (filmic curve, then sRGB OETF)."""
    display = filmic(np.asarray(rgb, dtype=np.float64) * (2.0 ** exposure) * 0.8)
    encoded = _colour().cctf_encoding(display, function="sRGB")
    return np.clip(np.round(encoded * 255.0), 0, 255).astype(np.uint8)


def _colour():
    """colour-science, imported without its warning about the optional matplotlib."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import colour
    return colour


def write_png(path: str | Path, image8: np.ndarray) -> None:
    """Write a uint8 (H, W, 3|4) image as PNG, atomically."""
    from PIL import Image

    mode = "RGBA" if image8.shape[-1] == 4 else "RGB"
    with atomic_path(path) as tmp:
        Image.fromarray(np.ascontiguousarray(image8), mode).save(tmp, format="PNG")


def contact_sheet(images: Sequence[np.ndarray], labels: Sequence[str], columns: int | None = None,
                  thumb_width: int = 320, title: str | None = None) -> np.ndarray:
    """A grid of uint8 thumbnails, each labelled under it; returns (H, W, 3) uint8."""
    from PIL import Image, ImageDraw

    if not images:
        raise ValueError("no images for a contact sheet")
    columns = columns or max(1, min(len(images), math.ceil(math.sqrt(len(images) * 1.5))))
    h0, w0 = images[0].shape[:2]
    tw, th = thumb_width, max(1, round(thumb_width * h0 / w0))
    font = _font(max(12, tw // 18))
    label_h, pad = int(font.size * 1.6), 6
    title_h = int(font.size * 2.0) if title else 0
    rows = math.ceil(len(images) / columns)
    size = (pad + columns * (tw + pad), title_h + pad + rows * (th + label_h + pad))
    sheet = Image.new("RGB", size, (24, 24, 26))
    draw = ImageDraw.Draw(sheet)
    if title:
        draw.text((pad, pad), title, fill=(225, 225, 225), font=font)
    for n, (img, label) in enumerate(zip(images, labels, strict=True)):
        r, c = divmod(n, columns)
        x, y = pad + c * (tw + pad), title_h + pad + r * (th + label_h + pad)
        thumb = Image.fromarray(np.ascontiguousarray(img[..., :3])).resize((tw, th), Image.LANCZOS)
        sheet.paste(thumb, (x, y))
        draw.text((x + 2, y + th + 2), label, fill=(235, 235, 235), font=font)
    return np.asarray(sheet)


def _font(size: int):
    from PIL import ImageFont

    for name in ("DejaVuSans.ttf", "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"):
        try:
            return ImageFont.truetype(name, size)
        except OSError:
            continue
    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow < 10.1
        return ImageFont.load_default()


def write_movie(path: str | Path, images: Sequence[np.ndarray], fps: float) -> None:
    """Encode uint8 frames as an H.264 MP4 (imageio-ffmpeg's bundled ffmpeg), atomically."""
    try:
        import imageio_ffmpeg
    except ImportError:
        raise UserError("writing an .mp4 needs the imageio-ffmpeg package "
                        "(pip install imageio-ffmpeg)", key="-o") from None
    h, w = images[0].shape[:2]
    h2, w2 = h + h % 2, w + w % 2  # yuv420p needs even sizes
    with atomic_path(path) as tmp:
        writer = imageio_ffmpeg.write_frames(str(tmp), (w2, h2), fps=fps, codec="libx264",
                                             pix_fmt_out="yuv420p", quality=8, macro_block_size=1,
                                             output_params=["-f", "mp4"], ffmpeg_log_level="error")
        writer.send(None)
        try:
            for img in images:
                frame = np.zeros((h2, w2, 3), np.uint8)
                frame[:h, :w] = img[..., :3]
                writer.send(np.ascontiguousarray(frame))
        finally:
            try:
                writer.close()
            except (subprocess.SubprocessError, OSError, RuntimeError) as exc:
                raise RuntimeError(f"ffmpeg failed writing {path}: {exc}") from exc
