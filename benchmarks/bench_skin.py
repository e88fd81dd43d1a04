"""Benchmark the skin: the median time of one frame's skin at the default resolution, and of all
geometry of a frame (bones + muscles + skin).

Targets on a 2-core machine: one frame's skin <= 40 ms, all geometry of a frame <= 60 ms. The
frames are those of the bundled elbow_bend motion; the exact per-frame checks (penetration
against the real meshes, self-intersections) are timed separately, since they are measurements,
not part of the skin. The first run builds and caches the rest skin, the binding and the bone
grids (about a minute at the default resolution); later runs load them.

Run: python benchmarks/bench_skin.py [--resolution default|coarse] [--frames N]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import numpy as np

from muscletrace.frame import Body, evaluate
from muscletrace.motion import load_motion
from muscletrace.skin import exposed_tissue, frame_stats, skin_model

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--resolution", choices=("default", "coarse"), default="default")
    parser.add_argument("--frames", type=int, default=12, help="frames to time (default 12)")
    parser.add_argument("--continuation", action="store_true",
                        help="also time the film reached by continuation")
    args = parser.parse_args()
    motion = load_motion(ROOT / "motions" / "elbow_bend.yaml")
    t0 = time.perf_counter()
    body = Body.default()
    t1 = time.perf_counter()
    model = skin_model(body, args.resolution)
    t2 = time.perf_counter()
    s = motion.body.skin
    model.solve(body.frame(model.rest.bind_values), s.curvature_weight, s.distance_weight,
                s.thickness)  # factorise
    t3 = time.perf_counter()
    frames = np.linspace(motion.frames[0], motion.frames[-1], args.frames).round().astype(int)
    geom, skin, check, cont, exposed, stages = [], [], [], [], [], []
    for f in frames:
        a = time.perf_counter()
        frame = evaluate(motion, int(f), body=body)
        b = time.perf_counter()
        result = model.solve(frame, s.curvature_weight, s.distance_weight, s.thickness)
        c = time.perf_counter()
        stages.append(result.timings)
        frame_stats(model, result, frame)
        d = time.perf_counter()
        exposed.append((int(f), exposed_tissue(result.mesh, frame.muscles)))
        geom.append(b - a)
        skin.append(c - b)
        check.append(d - c)
        if args.continuation:
            values = motion.channel_values(np.array([f]))[0]
            e = time.perf_counter()
            model.solve(frame, s.curvature_weight, s.distance_weight, s.thickness,
                        values=values, continuation=True)
            cont.append(time.perf_counter() - e)
    ms = 1e3
    med = statistics.median
    print(f"body build: {t1 - t0:.2f} s; skin model ({args.resolution}: "
          f"{len(model.rest.vertices)} vertices, {len(model.binding.vertex)} bound pairs): "
          f"{t2 - t1:.2f} s (cached on disk after the first run); factorisation {t3 - t2:.2f} s")
    print(f"one frame's skin:            median {med(skin) * ms:8.1f} ms  (target <= 40 ms)")
    print("  of which (median): " + ", ".join(
        f"{k} {med([t[k] for t in stages]) * ms:.1f} ms" for k in stages[0])
        + "  (start: tissue pose, starting guess and its query; film: closest points, solves "
        "and tissue constraints; contact: the self-contact pass; clearance: the check against the "
        "exact tissue meshes)")
    print(f"bones + muscles of a frame:  median {med(geom) * ms:8.1f} ms")
    print(f"all geometry of a frame:     median {med(np.add(geom, skin)) * ms:8.1f} ms  "
          f"(target <= 60 ms)")
    print(f"exact checks (penetration, self-intersections): median {med(check) * ms:8.1f} ms")
    if cont:
        print(f"one frame's skin by continuation: median {med(cont) * ms:8.1f} ms")
    print("muscle coming through the skin (vertices outside it, by ray parity):")
    for f, out in exposed:
        worst = sorted(out.items(), key=lambda item: -item[1][1])[:3]
        text = ", ".join(f"{name} {frac * 100:.0f}% up to {far * 1e3:.1f} mm"
                         for name, (frac, far) in worst) or "none"
        print(f"  frame {f:3d}: {text}")


if __name__ == "__main__":
    main()
