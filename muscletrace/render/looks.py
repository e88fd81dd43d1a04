"""Looks: which tissue classes a render shows, and with which material changes.

The renderer takes whatever meshes a frame provides, sorted into tissue classes
(``skin``, ``muscle``, ``tendon``, ``bone``, ``prop``; see :func:`frame_items`); a look chooses the
classes that are visible and adjusts their materials:

- ``anatomy`` - bones, muscles (with their tendons), separate tendons and props; no skin. The
  paper's figures.
- ``skin`` - the skin and props. The render job computes the skin for the looks that show it
  (:mod:`muscletrace.skin`); a frame without one is a :class:`~muscletrace.errors.UserError`,
  never a silent substitute.
- ``xray`` - muscles and bones seen through a faint, translucent skin; the muscles are partly
  transparent too, so the bones show through them.

A scene file may override any look's materials (``looks: {xray: {skin: {opacity: 0.2}}}``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import UserError
from ..mesh import Mesh

TISSUES = ("skin", "muscle", "tendon", "bone", "prop")


@dataclass(frozen=True)
class Look:
    name: str
    visible: tuple[str, ...]
    requires: tuple[str, ...] = ()
    materials: dict[str, dict[str, Any]] = field(default_factory=dict)
    description: str = ""


LOOKS: dict[str, Look] = {
    "anatomy": Look("anatomy", ("bone", "muscle", "tendon", "prop"),
                    description="bones and muscles, no skin (the paper's figures)"),
    "skin": Look("skin", ("skin", "prop"), requires=("skin",), description="the skin"),
    "xray": Look("xray", ("skin", "muscle", "tendon", "bone", "prop"),
                 materials={"skin": {"opacity": 0.25}, "muscle": {"opacity": 0.55},
                            "tendon": {"opacity": 0.7}},
                 description="muscles and bones through a translucent skin"),
}


@dataclass(frozen=True)
class Item:
    """One renderable mesh of a frame: a unique ``name`` (the object name in ``id.I``), its tissue
    class, the mesh (world space; topology fixed over the sequence) and, where it differs from the
    tissue's, the name of its material in the scene (a prop's chain: ``prop_metal``)."""

    name: str
    tissue: str
    mesh: Mesh
    material: str | None = None

    @property
    def material_name(self) -> str:
        return self.material or self.tissue


def get_look(name: str) -> Look:
    """The look called ``name``; a :class:`UserError` naming ``--look`` otherwise."""
    try:
        return LOOKS[name]
    except KeyError:
        raise UserError(f"unknown look {name!r} (choose from {', '.join(LOOKS)})",
                        key="--look") from None


def frame_items(frame: Any) -> list[Item]:
    """The meshes of a :class:`muscletrace.frame.Frame`, by tissue class, in a stable order.

    Reads ``frame.skin`` (a mesh or None), ``frame.muscles``, ``frame.tendons`` (if the frame has
    separate tendon meshes), ``frame.bones`` and ``frame.props`` (name -> mesh; entries that are not
    meshes are ignored; a prop mesh's ``material`` attribute, if any, names its scene material).
    Names must be unique across classes.
    """
    groups: list[tuple[str, dict[str, Mesh]]] = [
        ("skin", {"skin": frame.skin} if getattr(frame, "skin", None) is not None else {}),
        ("muscle", dict(getattr(frame, "muscles", {}) or {})),
        ("tendon", dict(getattr(frame, "tendons", {}) or {})),
        ("bone", dict(getattr(frame, "bones", {}) or {})),
        ("prop", {k: v for k, v in (getattr(frame, "props", {}) or {}).items()
                  if isinstance(v, Mesh)}),
    ]
    items, seen = [], set()
    for tissue, meshes in groups:
        for name, mesh in meshes.items():
            if name in seen:
                raise ValueError(f"two meshes are called {name!r}")
            seen.add(name)
            material = getattr(mesh, "material", None) if tissue == "prop" else None
            items.append(Item(name, tissue, mesh, material if material != tissue else None))
    return items


def select(look: Look, items: list[Item]) -> list[Item]:
    """The items ``look`` shows; a :class:`UserError` when a class it needs is missing."""
    present = {item.tissue for item in items}
    for tissue in look.requires:
        if tissue not in present:
            raise UserError(f"look {look.name!r} needs {tissue} meshes, and the frame has none",
                            key="--look")
    shown = [item for item in items if item.tissue in look.visible]
    if not shown:
        raise UserError(f"look {look.name!r} shows nothing: the frame has no "
                        f"{'/'.join(look.visible)} meshes", key="--look")
    return shown


def bounds(items: list[Item]) -> tuple[np.ndarray, np.ndarray]:
    """Axis-aligned bounding box (lo, hi) of the items' vertices."""
    lo = np.min([item.mesh.vertices.min(axis=0) for item in items], axis=0)
    hi = np.max([item.mesh.vertices.max(axis=0) for item in items], axis=0)
    return lo, hi
