"""muscletrace: skeletal muscles that bulge with human motion, covered by a thin-film skin, path
traced with Mitsuba 3 (after Imai & Morita, "Visualization of Skeleton Muscle Deformation Based on
Human Motion").

Public API::

    motion = muscletrace.load_motion("motions/elbow_bend.yaml")
    body = muscletrace.Body.default()
    frame = muscletrace.evaluate(motion, 11)
    frame.joints["elbow_r"], frame.bones["humerus_r"].vertices, frame.muscles["biceps_brachii_r"]

The names are imported lazily, so ``import muscletrace`` stays cheap for the command line.
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

_EXPORTS = {
    "Body": "muscletrace.frame",
    "Frame": "muscletrace.frame",
    "evaluate": "muscletrace.frame",
    "Motion": "muscletrace.motion",
    "load_motion": "muscletrace.motion",
    "UserError": "muscletrace.errors",
}

__all__ = sorted(_EXPORTS) + ["__version__"]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'muscletrace' has no attribute {name!r}")
