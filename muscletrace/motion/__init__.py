"""Motion files: schema (load + validate YAML), channels (interpolation), frames (range syntax)."""

from .channels import INTERPOLATIONS, ChannelCurves
from .frames import format_frames, parse_frames
from .schema import (
    BodySettings,
    Key,
    Motion,
    NunchakuProp,
    SkinSettings,
    apply_override,
    load_motion,
)

__all__ = [
    "INTERPOLATIONS",
    "BodySettings",
    "ChannelCurves",
    "Key",
    "Motion",
    "NunchakuProp",
    "SkinSettings",
    "apply_override",
    "format_frames",
    "load_motion",
    "parse_frames",
]
