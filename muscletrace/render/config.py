"""Scene files: load and validate a scene YAML into plain data (:class:`SceneConfig`).

A scene (schema version 1) says how a motion is filmed; every key is optional except the version::

    muscletrace_scene: 1
    camera:                    # framing: motion (fit the body over the whole motion) | fixed
      framing: motion
      azimuth: 30              # degrees about +Y from the front (+Z) toward the body's left (+X)
      elevation: 8             # degrees above the horizontal
      fov: 30                  # vertical field of view, degrees
      margin: 0.06             # empty border as a fraction of the frame height
      position: [0, 1, 5]      # framing: fixed only (metres)
      look_at: [0, 1, 0]       # framing: fixed only
      focus: [humerus_r, radius_r, ulna_r, hand_r]   # framing: motion only; frame these bones
                               # (over the whole motion) instead of the whole body and props
    environment: {type: studio, intensity: 1.0, color: [1, 1, 1]}   # studio | constant
    lights:                    # rectangular area lights aimed at the subject's centre
      - {name: key, azimuth: -45, elevation: 35, distance: 2.6, size: [1.4, 1.0],
         intensity: 9.0, color: [1.0, 0.95, 0.88]}   # azimuth relative to the camera's
    floor: {type: cyclorama, color: [0.3, 0.3, 0.3], roughness: 0.7}    # cyclorama | plane | none
    materials:                 # per tissue class: skin, muscle, tendon, bone, prop; and prop_metal
      muscle: {color: [0.42, 0.05, 0.04], roughness: 0.4, anisotropic: 0.6, sheen: 0.3}
      prop_metal: {color: [0.62, 0.62, 0.64], metallic: 1.0, roughness: 0.28}   # a chain
    looks:                     # per-look material overrides, e.g. a translucent skin for xray
      xray: {skin: {opacity: 0.15}}
    integrator: {max_depth: 8}

Colours are linear Rec.709 values in 0..1. Unknown keys are errors; every error is a
:class:`~muscletrace.errors.UserError` ``file:line: key.path: reason``.
"""

from __future__ import annotations

import difflib
import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from ..errors import UserError
from ..yamlsource import Document, KeyPath, describe_value, is_finite_number, load_yaml

SCHEMA_VERSION = 1
TISSUES = ("skin", "muscle", "tendon", "bone", "prop")
#: the scene's materials: one per tissue class, and the metal of props (a nunchaku's chain)
MATERIALS = (*TISSUES, "prop_metal")
FRAMINGS = ("motion", "fixed")
ENVIRONMENTS = ("studio", "constant")
FLOORS = ("cyclorama", "plane", "none")
#: the scene shipped with muscletrace, used when neither --scene nor the motion names one
SCENES_DIR = Path(__file__).resolve().parents[2] / "scenes"
DEFAULT_SCENE = SCENES_DIR / "studio.yaml"


@dataclass(frozen=True)
class Material:
    """A tissue's surface: a principled BSDF's parameters plus an opacity (1 = opaque)."""

    color: tuple[float, float, float] = (0.5, 0.5, 0.5)
    roughness: float = 0.5
    specular: float = 0.5
    anisotropic: float = 0.0
    sheen: float = 0.0
    sheen_tint: float = 0.0
    clearcoat: float = 0.0
    clearcoat_gloss: float = 0.5
    spec_tint: float = 0.0
    metallic: float = 0.0
    opacity: float = 1.0


#: material keys -> (lo, hi) of their range
MATERIAL_RANGES = {"roughness": (0.0, 1.0), "specular": (0.0, 1.0), "anisotropic": (0.0, 1.0),
                   "sheen": (0.0, 1.0), "sheen_tint": (0.0, 1.0), "clearcoat": (0.0, 1.0),
                   "clearcoat_gloss": (0.0, 1.0), "spec_tint": (0.0, 1.0), "metallic": (0.0, 1.0),
                   "opacity": (0.0, 1.0)}
MATERIAL_KEYS = ("color", *MATERIAL_RANGES)

DEFAULT_MATERIALS = {
    "muscle": Material((0.40, 0.045, 0.035), roughness=0.45, specular=0.5, anisotropic=0.7,
                       sheen=0.25, sheen_tint=0.5),
    "tendon": Material((0.80, 0.77, 0.70), roughness=0.3, specular=0.6, anisotropic=0.6,
                       clearcoat=0.3, clearcoat_gloss=0.7),
    "bone": Material((0.74, 0.67, 0.52), roughness=0.65, specular=0.3),
    "skin": Material((0.58, 0.38, 0.29), roughness=0.5, specular=0.35, sheen=0.3),
    "prop": Material((0.12, 0.05, 0.025), roughness=0.25, specular=0.5, clearcoat=0.6),
    "prop_metal": Material((0.62, 0.62, 0.64), roughness=0.28, specular=0.5, metallic=1.0),
}


@dataclass(frozen=True)
class Camera:
    framing: str = "motion"
    azimuth: float = 30.0
    elevation: float = 8.0
    fov: float = 30.0
    margin: float = 0.06
    position: tuple[float, float, float] | None = None
    look_at: tuple[float, float, float] | None = None
    focus: tuple[str, ...] = ()  # bones to frame (framing: motion); empty: body and props


@dataclass(frozen=True)
class Environment:
    type: str = "studio"
    intensity: float = 1.0
    color: tuple[float, float, float] = (1.0, 1.0, 1.0)


@dataclass(frozen=True)
class Light:
    """A rectangular area light ``distance`` metres from the subject's centre, seen from the
    subject at ``azimuth`` (relative to the camera's) and ``elevation``, facing the centre."""

    name: str
    azimuth: float
    elevation: float
    distance: float
    size: tuple[float, float]
    intensity: float
    color: tuple[float, float, float] = (1.0, 1.0, 1.0)


@dataclass(frozen=True)
class Floor:
    type: str = "cyclorama"
    color: tuple[float, float, float] = (0.3, 0.3, 0.3)
    roughness: float = 0.7


@dataclass(frozen=True)
class SceneConfig:
    """A validated scene: plain data, no renderer objects."""

    path: Path | None
    camera: Camera = field(default_factory=Camera)
    environment: Environment = field(default_factory=Environment)
    lights: tuple[Light, ...] = ()
    floor: Floor = field(default_factory=Floor)
    materials: dict[str, Material] = field(default_factory=lambda: dict(DEFAULT_MATERIALS))
    looks: dict[str, dict[str, dict[str, Any]]] = field(default_factory=dict)
    max_depth: int = 8

    def material(self, tissue: str, look: str | None = None) -> Material:
        """The material of ``tissue`` with ``look``'s overrides from the scene applied."""
        base = self.materials[tissue]
        overrides = self.looks.get(look or "", {}).get(tissue, {})
        return replace(base, **overrides) if overrides else base


def resolve_scene_path(scene: str | Path | None, motion_scene: Path | None) -> Path:
    """``--scene`` (a path, or a bare name such as ``studio`` in the bundled ``scenes/``), else
    the motion's ``scene:``, else the bundled default."""
    if scene is not None:
        text = str(scene)
        if "/" not in text and not text.endswith((".yaml", ".yml")):
            return SCENES_DIR / f"{text}.yaml"
        return Path(text)
    return motion_scene if motion_scene is not None else DEFAULT_SCENE


def load_scene(path: str | Path, looks: tuple[str, ...] = ("anatomy", "skin", "xray")
               ) -> SceneConfig:
    """Load and validate the scene file ``path``."""
    doc = load_yaml(path)
    return _Checker(doc, looks).scene(Path(path))


class _Checker:
    def __init__(self, doc: Document, looks: tuple[str, ...]):
        self.doc = doc
        self.looks = looks

    # -- primitives -----------------------------------------------------------------------------
    def error(self, path: KeyPath, reason: str) -> UserError:
        return self.doc.error(path, reason)

    def mapping(self, path: KeyPath, value: Any, allowed: tuple[str, ...]) -> dict:
        if value is None:
            return {}
        if not isinstance(value, dict):
            raise self.error(path, f"must be a mapping, not {describe_value(value)}")
        for key in value:
            if key not in allowed:
                close = difflib.get_close_matches(key, allowed, n=1)
                hint = f"did you mean {close[0]!r}?" if close else f"allowed: {', '.join(allowed)}"
                raise self.error(path + (key,), f"unknown key ({hint})")
        return value

    def number(self, path: KeyPath, value: Any, lo: float = -math.inf, hi: float = math.inf,
               strict_lo: bool = False) -> float:
        if not is_finite_number(value):
            raise self.error(path, f"must be a finite number, not {describe_value(value)}")
        if value < lo or value > hi or (strict_lo and value == lo):
            bound = (f"> {lo:g}" if math.isinf(hi) else f"in ({lo:g}, {hi:g}]") if strict_lo \
                else (f">= {lo:g}" if math.isinf(hi) else f"in {lo:g}..{hi:g}")
            raise self.error(path, f"{value} must be {bound}")
        return float(value)

    def vector(self, path: KeyPath, value: Any, n: int, lo: float = -math.inf,
               hi: float = math.inf) -> tuple[float, ...]:
        if not isinstance(value, list) or len(value) != n:
            raise self.error(path, f"must be a list of {n} numbers, not {describe_value(value)}")
        return tuple(self.number(path + (i,), v, lo, hi) for i, v in enumerate(value))

    def choice(self, path: KeyPath, value: Any, options: tuple[str, ...]) -> str:
        if value not in options or not isinstance(value, str):
            raise self.error(path, f"must be one of {', '.join(options)}, not {describe_value(value)}")
        return value

    # -- sections -------------------------------------------------------------------------------
    def scene(self, path: Path) -> SceneConfig:
        data = self.doc.data
        if not isinstance(data, dict):
            raise self.error((), f"a scene file must be a mapping, not {describe_value(data)}")
        data = self.mapping((), data, ("muscletrace_scene", "name", "description", "camera",
                                       "environment", "lights", "floor", "materials", "looks",
                                       "integrator"))
        if data.get("muscletrace_scene") != SCHEMA_VERSION:
            raise self.error(("muscletrace_scene",),
                             f"must be {SCHEMA_VERSION} (the scene schema version), not "
                             f"{describe_value(data.get('muscletrace_scene'))}")
        materials = self.materials(data.get("materials"))
        integrator = self.mapping(("integrator",), data.get("integrator"), ("max_depth",))
        max_depth = integrator.get("max_depth", 8)
        if isinstance(max_depth, bool) or not isinstance(max_depth, int) \
                or not 1 <= max_depth <= 64:
            raise self.error(("integrator", "max_depth"), "must be an integer in 1..64")
        return SceneConfig(path=path, camera=self.camera(data.get("camera")),
                           environment=self.environment(data.get("environment")),
                           lights=self.lights(data.get("lights")),
                           floor=self.floor(data.get("floor")),
                           materials=materials, looks=self.look_overrides(data.get("looks")),
                           max_depth=max_depth)

    def camera(self, value: Any) -> Camera:
        p = ("camera",)
        d = self.mapping(p, value, ("framing", "azimuth", "elevation", "fov", "margin", "position",
                                    "look_at", "focus"))
        framing = self.choice(p + ("framing",), d.get("framing", "motion"), FRAMINGS)
        position = look_at = None
        if framing == "fixed":
            for key in ("position", "look_at"):
                if key not in d:
                    raise self.error(p + (key,), "required when framing is fixed")
            position = self.vector(p + ("position",), d["position"], 3)
            look_at = self.vector(p + ("look_at",), d["look_at"], 3)
            if math.dist(position, look_at) < 1e-6:
                raise self.error(p + ("look_at",), "must differ from position")
        elif "position" in d or "look_at" in d:
            key = "position" if "position" in d else "look_at"
            raise self.error(p + (key,), "only allowed with framing: fixed")
        focus: tuple[str, ...] = ()
        if "focus" in d:
            if framing != "motion":
                raise self.error(p + ("focus",), "only allowed with framing: motion")
            value = d["focus"]
            if not isinstance(value, list) or not value or not all(
                    isinstance(x, str) for x in value):
                raise self.error(p + ("focus",), f"must be a list of bone names, not "
                                                 f"{describe_value(value)}")
            focus = tuple(value)
        return Camera(framing=framing,
                      azimuth=self.number(p + ("azimuth",), d.get("azimuth", 30.0), -360, 360),
                      elevation=self.number(p + ("elevation",), d.get("elevation", 8.0), -80, 80),
                      fov=self.number(p + ("fov",), d.get("fov", 30.0), 1, 120),
                      margin=self.number(p + ("margin",), d.get("margin", 0.06), 0, 0.45),
                      position=position, look_at=look_at, focus=focus)

    def environment(self, value: Any) -> Environment:
        p = ("environment",)
        d = self.mapping(p, value, ("type", "intensity", "color"))
        return Environment(type=self.choice(p + ("type",), d.get("type", "studio"), ENVIRONMENTS),
                           intensity=self.number(p + ("intensity",), d.get("intensity", 1.0), 0),
                           color=self.vector(p + ("color",), d.get("color", [1, 1, 1]), 3, 0))

    def lights(self, value: Any) -> tuple[Light, ...]:
        if value is None:
            return ()
        if not isinstance(value, list):
            raise self.error(("lights",), f"must be a list of lights, not {describe_value(value)}")
        out, names = [], set()
        for i, item in enumerate(value):
            p: KeyPath = ("lights", i)
            d = self.mapping(p, item, ("name", "azimuth", "elevation", "distance", "size",
                                       "intensity", "color"))
            for key in ("azimuth", "elevation", "distance", "size", "intensity"):
                if key not in d:
                    raise self.error(p + (key,), "required key is missing")
            name = d.get("name", f"light{i + 1}")
            if not isinstance(name, str) or not name.isidentifier():
                raise self.error(p + ("name",), f"must be an identifier, not {describe_value(name)}")
            if name in names:
                raise self.error(p + ("name",), f"duplicate light name {name!r}")
            names.add(name)
            size = self.vector(p + ("size",), d["size"], 2, 1e-3)
            out.append(Light(name=name,
                             azimuth=self.number(p + ("azimuth",), d["azimuth"], -360, 360),
                             elevation=self.number(p + ("elevation",), d["elevation"], -89, 89),
                             distance=self.number(p + ("distance",), d["distance"], 0, 100,
                                                  strict_lo=True),
                             size=(size[0], size[1]),
                             intensity=self.number(p + ("intensity",), d["intensity"], 0),
                             color=self.vector(p + ("color",), d.get("color", [1, 1, 1]), 3, 0)))
        return tuple(out)

    def floor(self, value: Any) -> Floor:
        p = ("floor",)
        d = self.mapping(p, value, ("type", "color", "roughness"))
        return Floor(type=self.choice(p + ("type",), d.get("type", "cyclorama"), FLOORS),
                     color=self.vector(p + ("color",), d.get("color", [0.3, 0.3, 0.3]), 3, 0, 1),
                     roughness=self.number(p + ("roughness",), d.get("roughness", 0.7), 0, 1))

    def material_fields(self, path: KeyPath, value: Any) -> dict[str, Any]:
        d = self.mapping(path, value, MATERIAL_KEYS)
        out: dict[str, Any] = {}
        for key, v in d.items():
            if key == "color":
                out[key] = self.vector(path + (key,), v, 3, 0, 1)
            else:
                lo, hi = MATERIAL_RANGES[key]
                out[key] = self.number(path + (key,), v, lo, hi)
        return out

    def materials(self, value: Any) -> dict[str, Material]:
        d = self.mapping(("materials",), value, MATERIALS)
        out = dict(DEFAULT_MATERIALS)
        for tissue, spec in d.items():
            out[tissue] = replace(DEFAULT_MATERIALS[tissue],
                                  **self.material_fields(("materials", tissue), spec))
        return out

    def look_overrides(self, value: Any) -> dict[str, dict[str, dict[str, Any]]]:
        d = self.mapping(("looks",), value, self.looks)
        out: dict[str, dict[str, dict[str, Any]]] = {}
        for look, tissues in d.items():
            t = self.mapping(("looks", look), tissues, MATERIALS)
            out[look] = {tissue: self.material_fields(("looks", look, tissue), spec)
                         for tissue, spec in t.items()}
        return out
