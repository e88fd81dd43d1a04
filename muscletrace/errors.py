"""The one exception type for user mistakes.

Every error a user can cause (a bad motion or scene file, a bad flag value, an output folder that
cannot be written) is raised as :class:`UserError`. It carries the file, the line, the key path and
the reason, and renders as one line::

    motions/x.yaml:12: keys[1].pose.knee_r.flexion: 170 is outside the range 0..155

The command-line front end turns it into that line on stderr and exit code 2. Anything else that
escapes is a bug and keeps its traceback.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class UserError(Exception):
    """A mistake in user input, reported as ``file:line: key: reason``."""

    reason: str
    file: str | None = None
    line: int | None = None
    key: str | None = None

    def __post_init__(self) -> None:
        super().__init__(str(self))

    def __str__(self) -> str:
        parts = []
        if self.file is not None:
            parts.append(self.file if self.line is None else f"{self.file}:{self.line}")
        if self.key:
            parts.append(self.key)
        parts.append(self.reason)
        return ": ".join(parts)
