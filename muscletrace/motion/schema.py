"""Motion files: load, apply ``--set`` overrides, validate, and hold the result as :class:`Motion`.

A motion file (schema version 1)::

    muscletrace: 1                 # required schema version
    name: knee_kick                # optional, [a-z0-9_-]+; default: the file's stem
    fps: 24                        # optional, > 0
    frames: 1-31                   # optional frame range; default: first to last key frame
    scene: ../scenes/studio.yaml   # optional, relative to the motion file
    body:
      model: default
      k: 1.5                       # global muscle thickness factor, 0.5..3.0
      muscles: {biceps_brachii_r: {k: 1.8}}
      skin: {curvature_weight: 1.0, distance_weight: 10.0, thickness: 0.006}
    interpolation: smooth          # smooth | linear | step
    keys:
      - frame: 1
        pose:
          root: {translation: [0, 0, 0], rotation: [0, 0, 0]}
          knee_r: {flexion: 40}
    props:
      - nunchaku: {hand: right, stick_length: 0.30, stick_radius: 0.0125, chain_length: 0.10}

Every mistake raises :class:`~muscletrace.errors.UserError` located at the offending key
(``file:line: keys[1].pose.knee_r.flexion: reason``); a value that came from ``--set`` has no line
and its reason ends with ``(from --set KEY=VALUE)``.
"""

from __future__ import annotations

import copy
import difflib
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import ArrayLike

from ..body.capsules import catching_joints
from ..body.skeleton import Channel, Skeleton, default_skeleton
from ..errors import UserError
from ..yamlsource import Document, KeyPath, describe_value, format_path, load_yaml
from .channels import INTERPOLATIONS, ChannelCurves, key_samples
from .frames import parse_frames

SCHEMA_VERSION = 1
DEFAULT_FPS = 24.0
BODY_MODELS = ("default",)
K_RANGE = (0.5, 3.0)
THICKNESS_RANGE = (0.0, 0.05)
HANDS = ("left", "right")
PROP_TYPES = ("nunchaku",)
_NAME = re.compile(r"^[a-z0-9_-]+$")
_UNIT_WORDS = {"deg": "degrees", "m": "metres", "fraction": "(a fraction: 0 = open, 1 = closed)"}

_TOP_KEYS = ("muscletrace", "name", "fps", "frames", "scene", "body", "interpolation", "keys",
             "props")
_BODY_KEYS = ("model", "k", "muscles", "skin")
_SKIN_KEYS = ("curvature_weight", "distance_weight", "thickness")
_KEY_KEYS = ("frame", "pose")
_NUNCHAKU_KEYS = ("hand", "stick_length", "stick_radius", "chain_length", "catch")
_CATCH_KEYS = ("frame", "joint")


# -- data ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SkinSettings:
    """Thin-film skin solve weights (paper: curvature vs. distance term) and skin thickness (m)."""

    curvature_weight: float = 1.0
    distance_weight: float = 10.0
    thickness: float = 0.006


@dataclass(frozen=True)
class BodySettings:
    """Body model, global muscle thickness factor ``k``, per-muscle ``k`` overrides, skin."""

    model: str = "default"
    k: float = 1.0
    muscles: dict[str, float] = field(default_factory=dict)
    skin: SkinSettings = field(default_factory=SkinSettings)


@dataclass(frozen=True)
class Key:
    """One key: the frame and the DOFs it sets, ``{joint: {dof: value}}`` (root DOFs: 3-tuples)."""

    frame: int
    pose: dict[str, dict[str, float | tuple[float, float, float]]]


@dataclass(frozen=True)
class NunchakuCatch:
    """From ``frame`` on, the free stick is clamped by the body part that ``joint`` moves (e.g.
    ``shoulder_r``: the upper arm presses it against the trunk) and rides with it."""

    frame: int
    joint: str


@dataclass(frozen=True)
class NunchakuProp:
    """A nunchaku held in ``hand``: two sticks joined by a chain (lengths in metres), and an
    optional catch of the free stick."""

    hand: str = "right"
    stick_length: float = 0.30
    stick_radius: float = 0.0125
    chain_length: float = 0.10
    catch: NunchakuCatch | None = None


@dataclass(frozen=True)
class Motion:
    """A validated motion: settings, keys, and fast per-frame channel evaluation."""

    path: Path
    name: str
    fps: float
    frames: tuple[int, ...]
    scene: Path | None
    body: BodySettings
    interpolation: str
    keys: tuple[Key, ...]
    props: tuple[NunchakuProp, ...] = ()
    _curves: ChannelCurves = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        samples = key_samples(self.keys, self.skeleton.channel_index)
        object.__setattr__(self, "_curves", ChannelCurves.build(samples, self.interpolation))

    @classmethod
    def from_data(cls, data: Any, path: str | Path, overrides: Sequence[str] = (),
                  muscle_names: Iterable[str] | None = None) -> Motion:
        """Validate plain data (as a motion file would parse) into a :class:`Motion`.

        ``path`` names the data in errors and anchors a relative ``scene``; its stem is the
        default name. Errors carry no line numbers. ``data`` is not modified.
        """
        doc = Document(copy.deepcopy(data), str(path))
        return _load_document(doc, Path(path), overrides, muscle_names)

    @property
    def skeleton(self) -> Skeleton:
        """The skeleton of ``body.model`` (only the default model exists)."""
        return default_skeleton()

    def time(self, frame: ArrayLike) -> float | np.ndarray:
        """Seconds at ``frame``: ``frame / fps`` (a float for a scalar, else an array)."""
        if np.ndim(frame) == 0:
            return float(frame) / self.fps  # type: ignore[arg-type]
        return np.asarray(frame, dtype=float) / self.fps

    def muscle_k(self, name: str) -> float:
        """Thickness factor of muscle ``name``: its override, else the global ``body.k``."""
        return self.body.muscles.get(name, self.body.k)

    def channel_values(self, frames: ArrayLike) -> np.ndarray:
        """Channel values at ``frames`` in :attr:`Skeleton.channels` order (degrees / metres).

        Parameters
        ----------
        frames : int or array_like of shape (F,)
            Frame numbers (fractional frames interpolate too).

        Returns
        -------
        ndarray, shape (F, C)
        """
        return self._curves.evaluate(frames)


# -- loading ------------------------------------------------------------------------------------
def load_motion(path: str | Path, overrides: Sequence[str] = (),
                muscle_names: Iterable[str] | None = None) -> Motion:
    """Load and validate a motion file.

    Parameters
    ----------
    path : str or Path
        The motion YAML file; errors name it as given.
    overrides : sequence of str
        ``KEY=VALUE`` items from ``--set``, applied in order before validation. ``KEY`` is a dotted
        path (``body.k``, ``keys.1.pose.hip_r.flexion``; integer parts index lists; missing
        mappings are created), ``VALUE`` a YAML scalar or flow value.
    muscle_names : iterable of str, optional
        Known muscle names for ``body.muscles``; default
        :func:`muscletrace.muscles.anatomy.muscle_names` (imported only when needed).

    Raises
    ------
    UserError
        For any mistake in the file or the overrides.
    """
    return _load_document(load_yaml(path), Path(path), overrides, muscle_names)


def _load_document(doc: Document, path: Path, overrides: Sequence[str],
                   muscle_names: Iterable[str] | None) -> Motion:
    if doc.data is None:
        raise UserError("empty motion file (it needs at least `muscletrace: 1` and `keys`)",
                        file=doc.file, line=doc.line(()) or 1)
    if not isinstance(doc.data, dict):
        raise doc.error((), f"the top level must be a mapping, not {describe_value(doc.data)}")
    origins: dict[KeyPath, str] = {}
    for text in overrides:
        origins.update(apply_override(doc.data, text))
    return _Validator(doc, origins, path, muscle_names).motion()


def apply_override(data: dict, text: str) -> dict[KeyPath, str]:
    """Apply one ``KEY=VALUE`` override to ``data`` in place.

    Returns
    -------
    dict
        The key paths it set or created, each mapped to ``text``.

    Raises
    ------
    UserError
        ``--set: KEY: reason`` for a malformed override.
    """
    key, eq, value_text = text.partition("=")
    key = key.strip()
    if not eq:
        raise UserError("expected KEY=VALUE", file="--set", key=key or None)
    if not key:
        raise UserError(f"empty key in {text!r}", file="--set")
    parts = key.split(".")
    if any(not p.strip() for p in parts):
        raise UserError("empty component in the key", file="--set", key=key)
    try:
        value = yaml.safe_load(value_text)
    except yaml.YAMLError as exc:
        reason = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise UserError(f"cannot parse value {value_text!r}: {reason}", file="--set",
                        key=key) from None
    parts = [p.strip() for p in parts]
    path: KeyPath = tuple(int(p) if re.fullmatch(r"[0-9]+", p) else p for p in parts)

    def fail(reason: str) -> UserError:
        return UserError(reason, file="--set", key=key)

    touched: dict[KeyPath, str] = {}
    node: Any = data
    for depth, part in enumerate(path):
        here = format_path(path[:depth]) or "the top level"
        last = depth == len(path) - 1
        if isinstance(node, list):
            if not isinstance(part, int):
                raise fail(f"{here} is a list; index it with an integer, not {part!r}")
            if part >= len(node):
                raise fail(f"index {part} is out of range ({here} has {len(node)} items)")
        elif isinstance(node, dict):
            if isinstance(part, int):
                raise fail(f"cannot index {here} with {part}: it is a mapping, not a list")
            if not last and node.get(part) is None:
                node[part] = {}
                touched[path[:depth + 1]] = text
        else:
            raise fail(f"cannot set {part!r} inside {here}: it is {describe_value(node)}")
        if last:
            node[part] = value
            touched[path] = text
        else:
            node = node[part]
    return touched


# -- validation ---------------------------------------------------------------------------------
class _Validator:
    """Checks parsed motion data; errors point at the file line or at the ``--set`` item."""

    def __init__(self, doc: Document, origins: dict[KeyPath, str], path: Path,
                 muscle_names: Iterable[str] | None):
        self.doc = doc
        self.origins = origins
        self.path = path
        self.muscle_names = muscle_names
        self.skeleton = default_skeleton()

    # -- errors and primitive checks ------------------------------------------------------------
    def error(self, path: KeyPath, reason: str) -> UserError:
        for n in range(len(path), -1, -1):
            origin = self.origins.get(tuple(path[:n]))
            if origin is not None:
                return UserError(f"{reason} (from --set {origin})", file=self.doc.file,
                                 key=format_path(path) or None)
        return self.doc.error(path, reason)

    def mapping(self, path: KeyPath, value: Any, allowed: Sequence[str],
                required: Sequence[str] = ()) -> dict:
        """``value`` as a mapping (null -> {}) with only ``allowed`` keys and all ``required``."""
        if value is None:
            value = {}
        if not isinstance(value, dict):
            raise self.error(path, f"must be a mapping, not {describe_value(value)}")
        for key in value:
            if key not in allowed:
                raise self.error(path + (key,), f"unknown key (allowed: {', '.join(allowed)})")
        for key in required:
            if key not in value:
                raise self.error(path + (key,), "required key is missing")
        return value

    def number(self, path: KeyPath, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(path, f"must be a number, not {describe_value(value)}")
        if not math.isfinite(value):
            raise self.error(path, f"must be a finite number, not {_fmt(value)}")
        return float(value)

    def frame_number(self, path: KeyPath, value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(path, f"must be an integer frame number, not {describe_value(value)}")
        return value

    def in_range(self, path: KeyPath, value: Any, lo: float, hi: float, text: str) -> float:
        x = self.number(path, value)
        if not lo <= x <= hi:
            raise self.error(path, f"{_fmt(value)} is outside the range {text}")
        return x

    def positive(self, path: KeyPath, value: Any, strict: bool = True) -> float:
        x = self.number(path, value)
        if (x <= 0) if strict else (x < 0):
            raise self.error(path, f"must be {'>' if strict else '>='} 0, not {_fmt(value)}")
        return x

    def choice(self, path: KeyPath, value: Any, options: Sequence[str], what: str) -> str:
        if not isinstance(value, str):
            raise self.error(path, f"must be one of {', '.join(options)}, not {describe_value(value)}")
        if value not in options:
            raise self.error(path, f"unknown {what} {value!r} (expected one of "
                                   f"{', '.join(options)})")
        return value

    # -- sections -------------------------------------------------------------------------------
    def motion(self) -> Motion:
        data = self.doc.data
        if "muscletrace" not in data:
            raise self.error(("muscletrace",), f"required key is missing (the schema version, "
                                               f"muscletrace: {SCHEMA_VERSION})")
        version = data["muscletrace"]
        if isinstance(version, bool) or not isinstance(version, int):
            raise self.error(("muscletrace",), f"the schema version must be the integer "
                                               f"{SCHEMA_VERSION}, not {describe_value(version)}")
        if version != SCHEMA_VERSION:
            raise self.error(("muscletrace",), f"unsupported schema version {version} (this "
                                               f"muscletrace reads version {SCHEMA_VERSION})")
        self.mapping((), data, _TOP_KEYS, required=("keys",))
        name = self.name(data.get("name"), "name" in data)
        fps = self.positive(("fps",), data["fps"]) if "fps" in data else DEFAULT_FPS
        scene = self.scene(data["scene"]) if "scene" in data else None
        body = self.body(data.get("body"))
        interpolation = (self.choice(("interpolation",), data["interpolation"], INTERPOLATIONS,
                                     "interpolation") if "interpolation" in data else "smooth")
        keys = self.keys(data["keys"])
        if "frames" in data:
            frames = self.frames(data["frames"])
        else:
            frames = tuple(range(keys[0].frame, keys[-1].frame + 1))
        props = self.props(data.get("props"), frames)
        return Motion(path=self.path, name=name, fps=fps, frames=frames, scene=scene, body=body,
                      interpolation=interpolation, keys=keys, props=props)

    def name(self, value: Any, given: bool) -> str:
        if not given:
            stem = self.path.stem
            if not _NAME.match(stem):
                raise UserError(f"the file name {stem!r} is not a valid motion name (lowercase "
                                "letters, digits, '_' and '-'); add a `name:` key",
                                file=self.doc.file)
            return stem
        if not isinstance(value, str):
            raise self.error(("name",), f"must be a string, not {describe_value(value)}")
        if not _NAME.match(value):
            raise self.error(("name",), f"invalid name {value!r} (use lowercase letters, digits, "
                                        "'_' and '-')")
        return value

    def scene(self, value: Any) -> Path:
        if not isinstance(value, str) or not value.strip():
            raise self.error(("scene",), f"must be a path to a scene file, not "
                                         f"{describe_value(value)}")
        return (self.path.parent / value).resolve()

    def frames(self, value: Any) -> tuple[int, ...]:
        if isinstance(value, bool) or not isinstance(value, (int, str)):
            raise self.error(("frames",), f"must be a frame range such as 1-31 (a string or an "
                                          f"integer), not {describe_value(value)}")
        try:
            return tuple(parse_frames(value))
        except ValueError as exc:
            raise self.error(("frames",), str(exc)) from None

    def body(self, value: Any) -> BodySettings:
        path: KeyPath = ("body",)
        body = self.mapping(path, value, _BODY_KEYS)
        model = (self.choice(path + ("model",), body["model"], BODY_MODELS, "body model")
                 if "model" in body else "default")
        k = self.k(path + ("k",), body["k"]) if "k" in body else 1.0
        muscles = self.muscles(body.get("muscles"))
        skin_path = path + ("skin",)
        skin = self.mapping(skin_path, body.get("skin"), _SKIN_KEYS)
        defaults = SkinSettings()
        settings = SkinSettings(
            curvature_weight=self.positive(skin_path + ("curvature_weight",),
                                           skin["curvature_weight"], strict=False)
            if "curvature_weight" in skin else defaults.curvature_weight,
            distance_weight=self.positive(skin_path + ("distance_weight",),
                                          skin["distance_weight"])
            if "distance_weight" in skin else defaults.distance_weight,
            thickness=self.in_range(skin_path + ("thickness",), skin["thickness"],
                                    *THICKNESS_RANGE, "0..0.05 metres")
            if "thickness" in skin else defaults.thickness,
        )
        return BodySettings(model=model, k=k, muscles=muscles, skin=settings)

    def k(self, path: KeyPath, value: Any) -> float:
        return self.in_range(path, value, *K_RANGE, "0.5..3.0")

    def muscles(self, value: Any) -> dict[str, float]:
        path: KeyPath = ("body", "muscles")
        if value is None:
            return {}
        if not isinstance(value, dict):
            raise self.error(path, f"must be a mapping of muscle names, not {describe_value(value)}")
        if not value:
            return {}
        known = self.known_muscles()
        out: dict[str, float] = {}
        for name, spec in value.items():
            if name not in known:
                raise self.error(path + (name,), _unknown("muscle", name, known))
            spec = self.mapping(path + (name,), spec, ("k",), required=("k",))
            out[name] = self.k(path + (name, "k"), spec["k"])
        return out

    def known_muscles(self) -> frozenset[str]:
        if self.muscle_names is None:
            from ..muscles.anatomy import muscle_names

            self.muscle_names = muscle_names()
        return frozenset(self.muscle_names)

    def keys(self, value: Any) -> tuple[Key, ...]:
        path: KeyPath = ("keys",)
        if not isinstance(value, list):
            raise self.error(path, f"must be a list of keys, not {describe_value(value)}")
        if not value:
            raise self.error(path, "needs at least one key")
        out: list[Key] = []
        for i, item in enumerate(value):
            here = path + (i,)
            item = self.mapping(here, item, _KEY_KEYS, required=("frame",))
            frame = self.frame_number(here + ("frame",), item["frame"])
            if frame < 0:
                raise self.error(here + ("frame",), f"must be >= 0, not {frame}")
            if out and frame <= out[-1].frame:
                raise self.error(here + ("frame",), f"key frames must be strictly increasing: "
                                                    f"{frame} does not follow {out[-1].frame} "
                                                    f"(keys[{i - 1}])")
            out.append(Key(frame, self.pose(here + ("pose",), item.get("pose"))))
        return tuple(out)

    def pose(self, path: KeyPath, value: Any) -> dict[str, dict[str, Any]]:
        joint_dofs = self.skeleton.joint_dofs
        pose = {} if value is None else value
        if not isinstance(pose, dict):
            raise self.error(path, f"must be a mapping of joints, not {describe_value(pose)}")
        out: dict[str, dict[str, Any]] = {}
        for joint, dofs in pose.items():
            if joint not in joint_dofs:
                raise self.error(path + (joint,), _unknown("joint", joint, joint_dofs))
            known = joint_dofs[joint]
            here = path + (joint,)
            if dofs is None or not isinstance(dofs, dict):
                raise self.error(here, f"must be a mapping of DOF values such as "
                                       f"{{{next(iter(known))}: 0}}, not {describe_value(dofs)}")
            values: dict[str, Any] = {}
            for dof, v in dofs.items():
                if dof not in known:
                    raise self.error(here + (dof,), f"unknown DOF {dof!r} of {joint} (known: "
                                                    f"{', '.join(known)})")
                values[dof] = self.dof_value(here + (dof,), v, known[dof])
            out[joint] = values
        return out

    def dof_value(self, path: KeyPath, value: Any, channel: Channel
                  ) -> float | tuple[float, float, float]:
        rng = f"{channel.min:g}..{channel.max:g} {_UNIT_WORDS.get(channel.unit, channel.unit)}"
        if channel.component is None:
            return self.in_range(path, value, channel.min, channel.max, rng)
        if not isinstance(value, list) or len(value) != 3:
            what = f"a list of {len(value)}" if isinstance(value, list) else describe_value(value)
            raise self.error(path, f"must be a list of 3 numbers [x, y, z], not {what}")
        # component channels of a vector DOF share one range
        x, y, z = (self.in_range(path + (i,), v, channel.min, channel.max, rng)
                   for i, v in enumerate(value))
        return (x, y, z)

    def props(self, value: Any, frames: tuple[int, ...]) -> tuple[NunchakuProp, ...]:
        path: KeyPath = ("props",)
        if value is None:
            return ()
        if not isinstance(value, list):
            raise self.error(path, f"must be a list of props, not {describe_value(value)}")
        out: list[NunchakuProp] = []
        for i, item in enumerate(value):
            here = path + (i,)
            if not isinstance(item, dict):
                raise self.error(here, f"a prop must be a mapping such as "
                                       f"`nunchaku: {{hand: right}}`, not {describe_value(item)}")
            if len(item) != 1:
                raise self.error(here, f"a prop must have exactly one key, its type "
                                       f"(one of: {', '.join(PROP_TYPES)}), not {len(item)}")
            (kind, spec), = item.items()
            if kind not in PROP_TYPES:
                raise self.error(here + (kind,), f"unknown prop type {kind!r} (known: "
                                                 f"{', '.join(PROP_TYPES)})")
            out.append(self.nunchaku(here + (kind,), spec, frames))
        return tuple(out)

    def nunchaku(self, path: KeyPath, value: Any, frames: tuple[int, ...]) -> NunchakuProp:
        spec = self.mapping(path, value, _NUNCHAKU_KEYS)
        defaults = NunchakuProp()

        def get(key: str) -> float:
            if key not in spec:
                return getattr(defaults, key)
            return self.positive(path + (key,), spec[key])

        hand = (self.choice(path + ("hand",), spec["hand"], HANDS, "hand")
                if "hand" in spec else defaults.hand)
        catch = self.catch(path + ("catch",), spec["catch"], frames) if "catch" in spec else None
        return NunchakuProp(hand=hand, stick_length=get("stick_length"),
                            stick_radius=get("stick_radius"), chain_length=get("chain_length"),
                            catch=catch)

    def catch(self, path: KeyPath, value: Any, frames: tuple[int, ...]) -> NunchakuCatch:
        spec = self.mapping(path, value, _CATCH_KEYS, required=_CATCH_KEYS)
        frame = self.frame_number(path + ("frame",), spec["frame"])
        if not frames[0] <= frame <= frames[-1]:
            raise self.error(path + ("frame",), f"frame {frame} is outside the motion's frames "
                                                f"{frames[0]}-{frames[-1]}")
        joint = spec["joint"]
        catchers = catching_joints()
        if not isinstance(joint, str) or joint not in catchers:
            reason = (_unknown("catching joint", joint, catchers) if isinstance(joint, str)
                      else f"must be a joint name, not {describe_value(joint)}")
            raise self.error(path + ("joint",), reason + f" (joints whose body part can hold "
                                                         f"a stick: {', '.join(catchers)})")
        return NunchakuCatch(frame=frame, joint=joint)


# -- text helpers -------------------------------------------------------------------------------
def _fmt(value: Any) -> str:
    """A number as the user wrote it: ``170``, ``2.5``, ``nan``, ``inf``."""
    return str(value)


def _unknown(what: str, name: str, known: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, list(known), n=1)
    return f"unknown {what} {name!r}" + (f" (did you mean {close[0]!r}?)" if close else "")
