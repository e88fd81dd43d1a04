"""Benchmark and check the nunchaku simulation.

Prints, for the bundled ``motions/nunchaku.yaml``: the simulation's wall time (once per motion, over
the whole frame range) and its cost per substep, the largest chain stretch over every substep, how
close the sticks come to (or how deep they press into) the body's collision capsules, the cost of
one frame's prop meshes, and, for a hand held still with the free stick released from horizontal,
the largest frame-to-frame rise of its energy (the check: <= 5 %).

    .venv/bin/python benchmarks/bench_props.py
"""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import numpy as np

from muscletrace.body.capsules import default_capsules, segment_distance
from muscletrace.motion import Motion, load_motion
from muscletrace.props import frame_props
from muscletrace.props import nunchaku as nun

REPO = Path(__file__).resolve().parents[1]


def main() -> None:
    motion = load_motion(REPO / "motions" / "nunchaku.yaml")
    t0 = time.perf_counter()
    track = nun.simulate(motion)
    seconds = time.perf_counter() - t0
    first, last = nun.frame_span(motion)
    steps = (last - first + round(nun.PREROLL_SECONDS * motion.fps)) * nun.SUBSTEPS
    print(f"nunchaku.yaml: frames {first}-{last}, {nun.SUBSTEPS} substeps per frame "
          f"({steps} with the {nun.PREROLL_SECONDS:g} s settling)")
    print(f"  simulation: {seconds:.2f} s ({1e6 * seconds / steps:.0f} us per substep)")
    print(f"  chain stretch: max {100 * track.max_stretch:.3f} % over every substep")

    caps = default_capsules()
    pose = motion.skeleton.forward(motion.channel_values(track.frames))
    a, b = caps.world(pose)
    for name, ends, skip in (("stick A", track.stick_a, {caps.index("hand_r")}),
                             ("stick B", track.stick_b, set())):
        gap = segment_distance(ends[:, None, 0], ends[:, None, 1], a, b) - caps.radius \
            - track.spec.stick_radius
        for c in skip:
            gap[:, c] = np.inf
        print(f"  {name}: closest to the body {1e3 * gap.min():+.1f} mm "
              f"({caps.names[int(np.argmin(gap.min(axis=0)))]}); lowest point "
              f"{ends[..., 1].min():.3f} m")
    tip_speed = np.linalg.norm(np.diff(track.stick_b[:, 1], axis=0), axis=1) * motion.fps
    print(f"  stick B far end: up to {tip_speed.max():.1f} m/s (frame to frame)")

    times = []
    for f in range(40, 60):
        t0 = time.perf_counter()
        frame_props(motion, f)
        times.append(time.perf_counter() - t0)
    print(f"  prop meshes per frame (cached track): {1e3 * statistics.median(times):.2f} ms")

    still = Motion.from_data({"muscletrace": 1, "name": "still", "frames": "1-48",
                              "keys": [{"frame": 1, "pose": {
                                  "shoulder_r": {"flexion": 45}, "elbow_r": {"flexion": 45},
                                  "wrist_r": {"grip": 1, "deviation": -30}}}],
                              "props": [{"nunchaku": {"hand": "right"}}]}, "still.yaml")
    spec = nun.NunchakuSpec()
    anchor = nun.simulate(still, frames=(1, 2)).stick_a[0, 0]
    swing = nun.simulate(still, initial=nun.straight_state(spec, anchor, [0.0, 0.0, 1.0]))
    e = swing.energy
    print(f"hand still, free stick released from horizontal (48 frames): energy "
          f"{e[0]:.4f} -> {e[-1]:.4f} J, largest rise over a frame {100 * (e[1:] / e[:-1]).max() - 100:+.3f} %, "
          f"chain stretch max {100 * swing.max_stretch:.3f} %")


if __name__ == "__main__":
    main()
