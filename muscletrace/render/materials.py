"""Tissue materials as Mitsuba BSDF dictionaries.

Every tissue is Mitsuba's ``principled`` BSDF (there is no built-in subsurface scattering, METHOD.md
§4). A muscle is one mesh from origin tendon through belly to insertion tendon: its BSDF is a
``blendbsdf`` of the muscle (red belly) and tendon (pearly white) materials, weighted per point by
the mesh attribute ``vertex_tendon`` (the frame's ``tendon`` weight, 1 = tendon). Muscle and tendon
carry an ``anisotropic`` sheen whose tangent follows the fibres (see :mod:`.fibres`). An
``opacity`` below 1 wraps the BSDF in ``mask`` (see-through surfaces of the xray look).
"""

from __future__ import annotations

from dataclasses import replace

from .config import Material, SceneConfig
from .looks import Look

TENDON_ATTRIBUTE = "vertex_tendon"


def resolve(config: SceneConfig, look: Look, tissue: str) -> Material:
    """``tissue``'s material in ``look``: the scene's, then the look's defaults, then the scene's
    overrides for that look."""
    material = config.materials[tissue]
    scene_overrides = config.looks.get(look.name, {}).get(tissue, {})
    for overrides in (look.materials.get(tissue, {}), scene_overrides):
        if overrides:
            material = replace(material, **overrides)
    return material


def principled(m: Material) -> dict:
    return {"type": "principled",
            "base_color": {"type": "rgb", "value": list(m.color)},
            "roughness": m.roughness, "specular": m.specular, "anisotropic": m.anisotropic,
            "sheen": m.sheen, "sheen_tint": m.sheen_tint, "clearcoat": m.clearcoat,
            "clearcoat_gloss": m.clearcoat_gloss, "spec_tint": m.spec_tint, "metallic": m.metallic}


def _with_opacity(bsdf: dict, opacity: float) -> dict:
    if opacity >= 1.0:
        return bsdf
    return {"type": "mask", "opacity": {"type": "uniform", "value": opacity}, "material": bsdf}


def tissue_bsdf(config: SceneConfig, look: Look, tissue: str) -> dict:
    """The BSDF dictionary of ``tissue`` or of another scene material such as ``prop_metal``
    (``muscle`` blends in ``tendon`` by vertex attribute)."""
    m = resolve(config, look, tissue)
    if tissue == "muscle":
        t = resolve(config, look, "tendon")
        bsdf = {"type": "blendbsdf",
                "weight": {"type": "mesh_attribute", "name": TENDON_ATTRIBUTE},
                "bsdf_0": principled(m), "bsdf_1": principled(t)}
    else:
        bsdf = principled(m)
    return _with_opacity(bsdf, m.opacity)


def floor_bsdf(color: tuple[float, float, float], roughness: float) -> dict:
    return {"type": "twosided", "material": {
        "type": "principled", "base_color": {"type": "rgb", "value": list(color)},
        "roughness": roughness, "specular": 0.2}}
