"""``muscletrace inspect MOTION [-f FRAMES] [--set KEY=VALUE ...] [--json]``: per-frame joints,
muscle, skin and prop measurements, as JSON Lines or a readable table.

The ``"skin"`` object (:func:`muscletrace.skin.skin_record`) is measured exactly: penetration
against the real muscle and bone meshes and self-intersecting face pairs, a few seconds per frame
at the default resolution (``--skin-resolution coarse`` is faster, ``--no-skin`` leaves it out)."""

from __future__ import annotations

import argparse
import json
import sys

from tqdm import tqdm

from ..frame import Body, Frame, evaluate
from ..props import props_record
from ..report import metres, significant
from ..skin import skin_record
from .common import (
    add_frames_argument,
    add_motion_argument,
    add_set_argument,
    load_motion_args,
    selected_frames,
)


def register(sub) -> None:
    p = sub.add_parser("inspect", help="report joints and muscles per frame",
                       description="Compute every requested frame's skeleton and muscles and "
                                   "report joint positions, muscle lengths, radius scales "
                                   "and volumes, the skin's measurements and prop positions.")
    add_motion_argument(p)
    add_frames_argument(p)
    add_set_argument(p)
    p.add_argument("--json", action="store_true", help="JSON Lines, one object per frame")
    p.add_argument("--skin-resolution", choices=("default", "coarse"), default="default",
                   help="skin mesh to measure: default (about 40k vertices) or coarse (about 6.7k)")
    p.add_argument("--no-skin", action="store_true",
                   help="leave the skin out (no \"skin\" object; much faster)")
    p.set_defaults(func=run)


def frame_record(frame: Frame, body: Body) -> dict:
    """The pinned JSON object for one frame."""
    muscles = {}
    for name, st in frame.muscle_states.items():
        mesh = st.mesh
        watertight = bool(body.muscle_closed(name) and mesh.vertices.size
                          and bool((abs(mesh.vertices) < 1e3).all()))
        rec = {"shape": st.shape, "k": significant(st.k), "rest_length": metres(st.rest_length),
               "length": metres(st.length), "belly_rest_length": metres(st.belly_rest_length),
               "belly_length": metres(st.belly_length),
               "radius_scale": significant(st.radius_scale),
               "rest_volume": significant(st.rest_volume), "volume": significant(st.volume),
               "vertices": int(len(mesh.vertices)), "faces": int(len(mesh.faces)),
               "watertight": watertight, "volume_correction": significant(st.volume_correction)}
        if st.heads:
            rec["heads"] = {h: {"length": metres(d["length"]),
                                "belly_length": metres(d["belly_length"]),
                                "radius_scale": significant(d["radius_scale"])}
                            for h, d in st.heads.items()}
        muscles[name] = rec
    record = {"frame": frame.frame, "time": significant(frame.time),
              "joints": {j: {"position": [metres(c) for c in p]}
                         for j, p in frame.joints.items()},
              "muscles": muscles}
    if frame.skin_stats is not None:
        record["skin"] = skin_record(frame.skin_stats)
    record["props"] = props_record(frame)
    return record


def run(args: argparse.Namespace) -> int:
    motion = load_motion_args(args)
    frames = selected_frames(args, motion)
    body = Body.default()
    out = sys.stdout
    skin = None if args.no_skin else args.skin_resolution
    bar = tqdm(frames, desc="inspect", unit="frame", disable=len(frames) < 2 or skin is None
               or not sys.stderr.isatty(), file=sys.stderr, leave=False)
    for f in bar:
        frame = evaluate(motion, f, body=body, skin=skin, skin_stats=True)
        record = frame_record(frame, body)
        if args.json:
            out.write(json.dumps(record, separators=(",", ":")) + "\n")
        else:
            _table(record, out)
    return 0


def _table(rec: dict, out) -> None:
    out.write(f"frame {rec['frame']}  (t = {rec['time']:.4f} s)\n")
    out.write("  joints:\n")
    for j, d in rec["joints"].items():
        x, y, z = d["position"]
        out.write(f"    {j:<14s} {x:+.3f} {y:+.3f} {z:+.3f}\n")
    out.write(f"  {'muscle':<26s}{'shape':<11s}{'k':>5s}{'length':>9s}{'belly':>8s}"
              f"{'scale':>7s}{'vol/rest':>9s}{'verts':>7s}  closed\n")
    for name, m in rec["muscles"].items():
        out.write(f"  {name:<26s}{m['shape']:<11s}{m['k']:>5.2f}{m['length']:>9.4f}"
                  f"{m['belly_length']:>8.4f}{m['radius_scale']:>7.3f}"
                  f"{m['volume'] / m['rest_volume']:>9.4f}{m['vertices']:>7d}  "
                  f"{'yes' if m['watertight'] else 'NO'}\n")
    if "skin" in rec:
        s = rec["skin"]
        out.write(f"  skin: {s['vertices']} vertices, {s['faces']} faces, "
                  f"{'watertight' if s['watertight'] else 'NOT watertight'}, area {s['area']:.4f} "
                  f"m^2, distance to tissue mean {s['mean_distance'] * 1e3:.2f} mm, max "
                  f"{s['max_distance'] * 1e3:.2f} mm, deepest inside "
                  f"{s['max_penetration'] * 1e3:.2f} mm, {s['self_intersections']} self-intersecting face pairs, energy "
                  f"{s['energy']:.5g} after {s['iterations']} iterations\n")


__all__ = ["frame_record"]
