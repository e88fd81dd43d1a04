"""Channel interpolation: per-DOF semantics, PCHIP smoothness and monotonicity, speed."""

from __future__ import annotations

import time

import numpy as np
import pytest
from scipy.interpolate import PchipInterpolator

from muscletrace.body.skeleton import default_skeleton
from muscletrace.motion import ChannelCurves, Motion
from muscletrace.motion.channels import pchip_slopes

SK = default_skeleton()
CI = SK.channel_index


def motion(keys: list[dict], interpolation: str = "smooth") -> Motion:
    return Motion.from_data({"muscletrace": 1, "interpolation": interpolation, "keys": keys},
                            "m.yaml")


def col(m: Motion, name: str, frames) -> np.ndarray:
    return m.channel_values(frames)[:, CI[name]]


KNEE = "knee_r.flexion"
HIP = "hip_r.flexion"


def test_shape_and_channel_order() -> None:
    m = motion([{"frame": 0, "pose": {"knee_r": {"flexion": 40}, "elbow_l": {"pronation": -20}}}])
    values = m.channel_values(np.arange(5))
    assert values.shape == (5, len(SK.channels))
    expected = np.zeros(len(SK.channels))
    expected[CI[KNEE]] = 40.0
    expected[CI["elbow_l.pronation"]] = -20.0
    assert np.array_equal(values, np.tile(expected, (5, 1)))
    assert m.channel_values(3).shape == (1, len(SK.channels))


@pytest.mark.parametrize("interpolation", ["smooth", "linear", "step"])
def test_dof_set_only_in_second_key_holds_before_and_after(interpolation: str) -> None:
    m = motion([{"frame": 0, "pose": {"knee_r": {"flexion": 10}}},
                {"frame": 10, "pose": {"hip_r": {"flexion": 30}}},
                {"frame": 20, "pose": {"knee_r": {"flexion": 50}}}], interpolation)
    frames = np.arange(-5, 30)
    assert np.array_equal(col(m, HIP, frames), np.full(frames.size, 30.0))
    # unset DOF is 0 everywhere
    assert np.array_equal(col(m, "knee_l.flexion", frames), np.zeros(frames.size))
    knee = col(m, KNEE, frames)
    assert np.all(knee[frames <= 0] == 10.0) and np.all(knee[frames >= 20] == 50.0)


def test_step_holds_previous_key() -> None:
    m = motion([{"frame": 2, "pose": {"knee_r": {"flexion": 10}}},
                {"frame": 6, "pose": {"knee_r": {"flexion": 70}}},
                {"frame": 9, "pose": {"knee_r": {"flexion": 30}}}], "step")
    assert col(m, KNEE, range(0, 12)).tolist() == [10, 10, 10, 10, 10, 10, 70, 70, 70, 30, 30, 30]
    assert col(m, KNEE, [5.999])[0] == 10.0


def test_linear_exact() -> None:
    m = motion([{"frame": 0, "pose": {"knee_r": {"flexion": 0}}},
                {"frame": 10, "pose": {"knee_r": {"flexion": 40}}},
                {"frame": 14, "pose": {"knee_r": {"flexion": 20}}}], "linear")
    assert col(m, KNEE, [5])[0] == 20.0
    assert col(m, KNEE, [12])[0] == 30.0
    assert np.allclose(col(m, KNEE, np.arange(11)), np.arange(11) * 4.0, rtol=0, atol=1e-12)


def test_single_key_is_constant() -> None:
    for interpolation in ("smooth", "linear", "step"):
        m = motion([{"frame": 5, "pose": {"knee_r": {"flexion": 33}}}], interpolation)
        assert np.array_equal(col(m, KNEE, [-1, 0, 5, 7.5, 100]), np.full(5, 33.0))


def test_root_vector_sets_all_three_components() -> None:
    m = motion([{"frame": 0, "pose": {"root": {"translation": [0.1, 0.2, 0.3]}}},
                {"frame": 4, "pose": {"root": {"translation": [0.5, 0.2, -0.1],
                                               "rotation": [0, 90, 0]}}}], "linear")
    t = m.channel_values([0, 2, 4])[:, SK.root_translation]
    assert np.allclose(t, [[0.1, 0.2, 0.3], [0.3, 0.2, 0.1], [0.5, 0.2, -0.1]], rtol=0,
                       atol=1e-12)
    r = m.channel_values([0, 4])[:, SK.root_rotation]
    assert np.array_equal(r, [[0, 90, 0], [0, 90, 0]])  # set only at frame 4: held before


KEY_FRAMES = [0, 3, 7, 8, 15, 24]
KEY_VALUES = [0.0, 60.0, 55.0, 140.0, 140.0, 20.0]


def smooth_knee() -> Motion:
    return motion([{"frame": f, "pose": {"knee_r": {"flexion": v}}}
                   for f, v in zip(KEY_FRAMES, KEY_VALUES, strict=True)])


def test_smooth_passes_through_keys_and_matches_scipy_pchip() -> None:
    m = smooth_knee()
    assert np.allclose(col(m, KNEE, KEY_FRAMES), KEY_VALUES, rtol=0, atol=1e-12)
    t = np.linspace(0, 24, 481)
    ref = PchipInterpolator(KEY_FRAMES, KEY_VALUES)(t)
    assert np.allclose(col(m, KNEE, t), ref, rtol=0, atol=1e-10)


def one_sided_slopes(m: Motion, f: float, eps: float = 1e-6) -> tuple[float, float]:
    below, at, above = col(m, KNEE, [f - eps, f, f + eps])
    return (at - below) / eps, (above - at) / eps


def test_smooth_is_c1_at_interior_keys() -> None:
    m = smooth_knee()
    for f in KEY_FRAMES[1:-1]:
        left, right = one_sided_slopes(m, f)
        assert abs(left - right) < 1e-3, f
    # the same keys interpolated linearly do have kinks there (the check can fail)
    lin = motion([{"frame": f, "pose": {"knee_r": {"flexion": v}}}
                  for f, v in zip(KEY_FRAMES, KEY_VALUES, strict=True)], "linear")
    left, right = one_sided_slopes(lin, 7)
    assert abs(left - right) > 80
    eps = 1e-6
    # at key 3 the neighbouring secants (+20, -5 per frame) disagree in sign: a flat extremum
    d = (col(m, KNEE, [3 + eps])[0] - col(m, KNEE, [3 - eps])[0]) / (2 * eps)
    assert abs(d) < 1e-3


def test_smooth_never_overshoots_between_keys() -> None:
    m = smooth_knee()
    t = np.linspace(-2, 26, 2801)
    v = col(m, KNEE, t)
    seg = np.clip(np.searchsorted(KEY_FRAMES, t, side="right") - 1, 0, len(KEY_FRAMES) - 2)
    lo = np.minimum(np.take(KEY_VALUES, seg), np.take(KEY_VALUES, seg + 1))
    hi = np.maximum(np.take(KEY_VALUES, seg), np.take(KEY_VALUES, seg + 1))
    assert np.all(v >= lo - 1e-9) and np.all(v <= hi + 1e-9)
    # flat keys stay exactly flat, so a value at a joint limit cannot be exceeded
    assert np.allclose(col(m, KNEE, np.linspace(8, 15, 50)), 140.0, rtol=0, atol=1e-12)


@pytest.mark.parametrize("seed", range(5))
def test_pchip_slopes_match_scipy(seed: int) -> None:
    rng = np.random.default_rng(seed)
    x = np.cumsum(rng.uniform(0.5, 5.0, 12))
    y = rng.normal(size=12) * 30
    y[4:6] = y[3]  # a flat stretch
    assert np.allclose(pchip_slopes(x, y), PchipInterpolator(x, y).derivative()(x), rtol=1e-12,
                       atol=1e-12)


def test_curves_reject_unsorted_keys() -> None:
    with pytest.raises(ValueError):
        ChannelCurves.build([([0, 2, 1], [0, 1, 2])])
    with pytest.raises(ValueError):
        ChannelCurves.build([([0, 1], [0, 1])], method="cubic")


def test_one_frame_under_a_millisecond() -> None:
    m = smooth_knee()
    m.channel_values(5)
    best = min(_timed(lambda: m.channel_values(5)) for _ in range(200))
    assert best < 1e-3


def _timed(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0
