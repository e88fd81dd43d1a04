"""Frame-range syntax shared by motion files (``frames:``) and every ``-f/--frames`` flag.

Grammar (whitespace around items is ignored)::

    range := item ("," item)*
    item  := N | A "-" B | A "-" B "x" S      # inclusive; S > 0 is the step

``7``, ``1-31``, ``1-31x5`` (1, 6, ..., 31) and ``1-10,20,40-100x20`` are valid. The result is the
sorted, de-duplicated list of frames.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

_ITEM = re.compile(r"^(-?\d+)(?:\s*-\s*(-?\d+)(?:\s*x\s*(-?\d+))?)?$")


def parse_frames(text: str | int) -> list[int]:
    """Parse a frame range into a sorted list of distinct frames.

    Parameters
    ----------
    text : str or int
        ``7``, ``"1-31"``, ``"1-31x5"`` or a comma list such as ``"1-10,20,40-100x20"``.

    Returns
    -------
    list of int
        Sorted, de-duplicated frame numbers (all >= 0).

    Raises
    ------
    ValueError
        With a one-line reason ("reversed range 10-5", "step must be a positive integer", ...).
    """
    if isinstance(text, bool) or not isinstance(text, (int, str)):
        raise ValueError(f"a frame range must be a string or an integer, not {type(text).__name__}")
    if isinstance(text, int):
        if text < 0:
            raise ValueError(f"negative frame {text}")
        return [text]
    if not text.strip():
        raise ValueError("empty frame range")
    frames: set[int] = set()
    for raw in text.split(","):
        item = raw.strip()
        if not item:
            raise ValueError(f"empty item in frame range {text.strip()!r}")
        match = _ITEM.match(item)
        if match is None:
            raise ValueError(f"invalid frame range item {item!r} (expected N, A-B or A-BxS, "
                             "e.g. 7, 1-31, 1-31x5)")
        start = int(match[1])
        end = start if match[2] is None else int(match[2])
        step = 1 if match[3] is None else int(match[3])
        for value in (start, end):
            if value < 0:
                raise ValueError(f"negative frame {value} in {item!r}")
        if step <= 0:
            raise ValueError(f"step must be a positive integer, not {step} in {item!r}")
        if end < start:
            raise ValueError(f"reversed range {start}-{end}")
        frames.update(range(start, end + 1, step))
    return sorted(frames)


def format_frames(frames: Iterable[int]) -> str:
    """Compact text of ``frames`` that :func:`parse_frames` reads back to the same sorted set.

    Runs of three or more equally spaced frames become ``A-B`` (step 1) or ``A-BxS``; two
    consecutive frames become ``A-B``. An empty input gives ``""``.

    Examples
    --------
    >>> format_frames([1, 2, 3, 4, 10, 20, 30, 31])
    '1-4,10-30x10,31'
    """
    values = sorted(set(int(f) for f in frames))
    parts: list[str] = []
    i, n = 0, len(values)
    while i < n:
        if i + 1 == n:
            parts.append(str(values[i]))
            break
        step = values[i + 1] - values[i]
        j = i + 1
        while j + 1 < n and values[j + 1] - values[j] == step:
            j += 1
        if j - i >= 2 or step == 1:
            parts.append(f"{values[i]}-{values[j]}" + ("" if step == 1 else f"x{step}"))
            i = j + 1
        else:
            parts.append(str(values[i]))
            i += 1
    return ",".join(parts)
