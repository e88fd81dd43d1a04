"""Benchmark the numpy geometry of one frame: forward kinematics, all muscles, and all bones.

Prints the median wall time over many random in-range poses (target for all muscles of one
frame: <= 10 ms on a 2-core machine). Run: python benchmarks/bench_geometry.py [--frames N]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from muscletrace.frame import Body


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--frames", type=int, default=60, help="poses to time (default 60)")
    args = parser.parse_args()
    t0 = time.perf_counter()
    body = Body.default()
    system = body.muscle_system  # all muscles evaluated together, as Body.frame does
    build = time.perf_counter() - t0
    sk = body.skeleton
    rng = np.random.default_rng(0)
    lo = np.array([c.min for c in sk.channels])
    hi = np.array([c.max for c in sk.channels])
    poses = rng.uniform(lo, hi, size=(args.frames, len(lo)))
    fk, muscles, bones = [], [], []
    for values in poses:
        t = time.perf_counter()
        pose = sk.forward(values[None])
        rot, trans = pose.rotations[0], pose.translations[0]
        t1 = time.perf_counter()
        states = system.evaluate(rot, trans, 1.0)
        t2 = time.perf_counter()
        body.frame(values, muscles=False)
        t3 = time.perf_counter()
        fk.append(t1 - t)
        muscles.append(t2 - t1)
        bones.append(t3 - t2)
    n_v = sum(len(st.mesh.vertices) for st in states.values())
    ms = 1e3
    print(f"body build (bones + {len(body.muscles)} muscles, once per process): {build:.2f} s")
    print(f"forward kinematics, one frame:       median {statistics.median(fk) * ms:7.3f} ms")
    print(f"all {len(body.muscles)} muscles ({n_v} vertices), one frame: "
          f"median {statistics.median(muscles) * ms:7.2f} ms  (target <= 10 ms)")
    print(f"bones placed (rigid), one frame:     median {statistics.median(bones) * ms:7.2f} ms")


if __name__ == "__main__":
    main()
