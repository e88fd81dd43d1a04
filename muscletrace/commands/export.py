"""``muscletrace export MOTION [-f FRAMES] -o DIR [--format ply|obj|glb]``: write each frame's
skin, muscles and bones as meshes, to look at elsewhere (Blender, MeshLab, a glTF viewer).

Files, per frame (4-digit frame numbers):

``ply`` / ``obj``
    one file per object: ``DIR/skin.0011.ply``, ``DIR/<muscle>.0011.ply`` for every muscle
    (e.g. ``biceps_brachii_r.0011.ply``), ``DIR/<bone>.0011.ply`` for every bone, in world
    coordinates (metres, +Y up). Topology is the same in every frame, so a sequence of one
    object is a geometry cache.
``glb``
    one scene per frame, ``DIR/<motion name>.0011.glb``, holding the same objects as named
    meshes.

``--parts`` picks the groups (default ``skin,muscles,bones``).
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

import numpy as np

from ..errors import UserError
from .common import (
    add_frames_argument,
    add_motion_argument,
    add_set_argument,
    load_motion_args,
    selected_frames,
)

log = logging.getLogger(__name__)

FORMATS = ("ply", "obj", "glb")
PARTS = ("skin", "muscles", "bones")


def register(sub) -> None:
    p = sub.add_parser("export", help="write per-frame meshes of skin, muscles and bones",
                       description="Compute every requested frame and write its skin, muscle "
                                   "and bone meshes (one file per object and frame for ply/obj, "
                                   "one scene per frame for glb).")
    add_motion_argument(p)
    add_frames_argument(p)
    add_set_argument(p)
    p.add_argument("-o", "--output", metavar="DIR", required=True, help="output folder")
    p.add_argument("--format", choices=FORMATS, default="ply", help="file format (default ply)")
    p.add_argument("--parts", default=",".join(PARTS), metavar="LIST",
                   help="comma-separated groups to write: skin, muscles, bones (default all)")
    p.add_argument("--skin-resolution", choices=("default", "coarse"), default="default",
                   help="skin mesh resolution (default: about 40k vertices; coarse: about 6.7k)")
    p.set_defaults(func=run)


def _parts(text: str) -> tuple[str, ...]:
    parts = tuple(p.strip() for p in text.split(",") if p.strip())
    bad = [p for p in parts if p not in PARTS]
    if bad or not parts:
        raise UserError(f"unknown part {bad[0]!r} (choose from {', '.join(PARTS)})"
                        if bad else "no parts given", key="--parts")
    return parts


def _output_dir(text: str) -> Path:
    out = Path(text)
    if out.exists() and not out.is_dir():
        raise UserError("exists and is not a folder", file=str(out))
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UserError(f"cannot create the folder ({exc.strerror})", file=str(out)) from None
    probe = out / ".muscletrace-write-test"
    try:
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise UserError(f"cannot write here ({exc.strerror})", file=str(out)) from None
    return out


def frame_objects(motion, frame_number: int, body, parts: tuple[str, ...],
                  resolution: str = "default") -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Object name -> (vertices, faces) of one frame, for the chosen groups."""
    from ..frame import evaluate
    from ..skin import skin_for_frame

    frame = evaluate(motion, frame_number, body=body, muscles=True)
    out = {}
    if "skin" in parts:
        values = motion.channel_values(np.array([frame_number]))[0]
        mesh, _ = skin_for_frame(body, frame, motion.body.skin, resolution=resolution,
                                 values=values, stats=False)
        out["skin"] = (mesh.vertices, mesh.faces)
    if "muscles" in parts:
        out.update({n: (m.vertices, m.faces) for n, m in frame.muscles.items()})
    if "bones" in parts:
        out.update({n: (m.vertices, m.faces) for n, m in frame.bones.items()})
    return out


def _write(objects: dict, out: Path, stem: str, frame: int, fmt: str) -> list[Path]:
    import trimesh

    written = []
    if fmt == "glb":
        scene = trimesh.Scene()
        for name, (v, f) in objects.items():
            scene.add_geometry(trimesh.Trimesh(v, f, process=False), geom_name=name,
                               node_name=name)
        path = out / f"{stem}.{frame:04d}.glb"
        path.write_bytes(scene.export(file_type="glb"))
        return [path]
    for name, (v, f) in objects.items():
        path = out / f"{name}.{frame:04d}.{fmt}"
        data = trimesh.Trimesh(v, f, process=False).export(file_type=fmt)
        path.write_bytes(data if isinstance(data, bytes) else data.encode())
        written.append(path)
    return written


def run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from ..frame import Body

    motion = load_motion_args(args)
    frames = selected_frames(args, motion)
    parts = _parts(args.parts)
    out = _output_dir(args.output)
    body = Body.default()
    count = 0
    for f in tqdm(frames, desc="export", unit="frame", disable=None):
        objects = frame_objects(motion, f, body, parts, args.skin_resolution)
        count += len(_write(objects, out, motion.name, f, args.format))
    log.info("wrote %d files for %d frames to %s", count, len(frames), out)
    return 0


__all__ = ["FORMATS", "PARTS", "frame_objects"]
