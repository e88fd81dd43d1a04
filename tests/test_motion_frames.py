"""Frame-range syntax: parse_frames / format_frames."""

from __future__ import annotations

import numpy as np
import pytest

from muscletrace.motion import format_frames, parse_frames


@pytest.mark.parametrize(("text", "expected"), [
    (7, [7]),
    (0, [0]),
    ("7", [7]),
    ("1-31", list(range(1, 32))),
    ("1-31x5", [1, 6, 11, 16, 21, 26, 31]),
    ("1-30x5", [1, 6, 11, 16, 21, 26]),
    ("1-10,20,40-100x20", [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 20, 40, 60, 80, 100]),
    (" 3 , 1 - 2 ", [1, 2, 3]),
    ("5,1-5,3", [1, 2, 3, 4, 5]),
    ("4-4", [4]),
    ("0-0x3", [0]),
])
def test_parse_valid(text: str | int, expected: list[int]) -> None:
    assert parse_frames(text) == expected


@pytest.mark.parametrize(("text", "reason"), [
    ("", "empty frame range"),
    ("   ", "empty frame range"),
    ("abc", "invalid frame range item 'abc' (expected N, A-B or A-BxS, e.g. 7, 1-31, 1-31x5)"),
    ("1-5x", "invalid frame range item '1-5x' (expected N, A-B or A-BxS, e.g. 7, 1-31, 1-31x5)"),
    ("7x2", "invalid frame range item '7x2' (expected N, A-B or A-BxS, e.g. 7, 1-31, 1-31x5)"),
    ("1 2", "invalid frame range item '1 2' (expected N, A-B or A-BxS, e.g. 7, 1-31, 1-31x5)"),
    ("10-5", "reversed range 10-5"),
    ("1-3,10-5", "reversed range 10-5"),
    ("1-31x0", "step must be a positive integer, not 0 in '1-31x0'"),
    ("1-31x-5", "step must be a positive integer, not -5 in '1-31x-5'"),
    ("-3", "negative frame -3 in '-3'"),
    ("2--3", "negative frame -3 in '2--3'"),
    (-3, "negative frame -3"),
    ("1,,2", "empty item in frame range '1,,2'"),
    ("1-4,", "empty item in frame range '1-4,'"),
    (True, "a frame range must be a string or an integer, not bool"),
    (1.5, "a frame range must be a string or an integer, not float"),
])
def test_parse_invalid(text: object, reason: str) -> None:
    with pytest.raises(ValueError) as info:
        parse_frames(text)  # type: ignore[arg-type]
    assert str(info.value) == reason


@pytest.mark.parametrize(("frames", "text"), [
    ([], ""),
    ([7], "7"),
    ([1, 2], "1-2"),
    ([1, 3], "1,3"),
    (list(range(1, 32)), "1-31"),
    ([1, 6, 11, 16, 21, 26, 31], "1-31x5"),
    ([31, 1, 2, 3, 4, 10, 20, 30, 1], "1-4,10-30x10,31"),
    ([1, 5, 6, 7], "1,5-7"),
])
def test_format(frames: list[int], text: str) -> None:
    assert format_frames(frames) == text


def test_format_round_trips() -> None:
    rng = np.random.default_rng(7)
    for _ in range(200):
        frames = rng.choice(120, size=int(rng.integers(1, 40)), replace=False).tolist()
        assert parse_frames(format_frames(frames)) == sorted(frames)
