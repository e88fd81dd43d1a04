"""The skin: a thin film over the muscles and bones (Imai & Morita §2.4; METHOD.md §1.5, §3, §3b).

``rest``
    the rest skin, one closed mesh around the whole body, built once per body and resolution
    and cached on disk;
``queries``
    bound, vectorised distances from skin vertices to the tissue;
``film``
    the per-frame solve (:class:`~.film.SkinModel`);
``intersections``
    counting self-intersecting face pairs.

Per frame::

    mesh, stats = skin_for_frame(body, frame, motion.body.skin, values=channel_values)
    record = skin_record(stats)   # the pinned ``"skin"`` object of ``inspect --json``
"""

from __future__ import annotations

import numpy as np

from ..mesh import Mesh, is_closed_oriented
from ..report import metres, significant

#: the pinned keys of the per-frame ``"skin"`` record, in order
RECORD_KEYS = ("vertices", "faces", "watertight", "area", "mean_distance", "max_distance",
               "max_penetration", "self_intersections", "energy", "iterations")


def skin_model(body, resolution: str = "default"):
    """The :class:`~.film.SkinModel` of ``body`` at ``resolution`` (built once per process; the
    rest skin, binding and bone grids come from the disk cache when they are there)."""
    from .film import SkinModel

    return SkinModel.get(body, resolution)


def frame_stats(model, result, frame, exact: bool = True) -> dict:
    """Measurements of one frame's skin: counts, closedness, area, the distances from the skin's
    vertices to the nearest muscle or bone surface, the deepest vertex inside any of them and the
    self-intersecting face pairs (all exact, against the real meshes, when ``exact``; otherwise
    the distances come from the film's bound queries, which saturate 5 cm out, and the
    self-intersections are -1), the film's energy and iterations."""
    from .intersections import count_self_intersections
    from .queries import inside_depth, unsigned_distance

    x, faces = result.vertices, result.faces
    mesh = Mesh(x, faces)
    finite = bool(np.isfinite(x).all())
    if exact:
        tissue = [(m.vertices, m.faces) for m in frame.bones.values()]
        tissue += [(st.mesh.vertices, st.mesh.faces) for st in frame.muscle_states.values()]
        # exact (unbounded) distances to the real meshes: the bound queries saturate far out
        distance = unsigned_distance(x, tissue, limit=1.0, k=8)
        penetration = float(inside_depth(x, tissue).max())
        crossings = count_self_intersections(x, faces)
    else:
        distance = result.distance
        penetration = float(max(0.0, -np.min(result.distance)))
        crossings = -1
    return {
        "vertices": int(len(x)),
        "faces": int(len(faces)),
        # the model's fixed topology is checked once (``model.closed``)
        "watertight": bool((model.closed if faces is model.faces else is_closed_oriented(faces))
                           and finite and mesh.volume > 0),
        "area": float(mesh.area),
        "mean_distance": float(np.mean(distance)),
        "max_distance": float(np.max(distance)),
        "energy": float(result.energy),
        "iterations": int(result.iterations),
        "initial_energy": float(result.initial_energy),
        "energy_curvature": float(result.energy_curvature),
        "energy_distance": float(result.energy_distance),
        "max_penetration": penetration,
        "self_intersections": crossings,
    }


def skin_for_frame(body, frame, settings=None, resolution: str = "default",
                   values: np.ndarray | None = None, stats: bool = True,
                   continuation: bool = False) -> tuple[Mesh, dict]:
    """The skin of one frame and its measurements.

    Parameters
    ----------
    body
        The :class:`muscletrace.frame.Body`.
    frame
        A :class:`muscletrace.frame.Frame` evaluated with muscles.
    settings
        ``motion.body.skin`` (:class:`muscletrace.motion.schema.SkinSettings`); defaults if None.
    resolution
        ``"default"`` (about 40k vertices) or ``"coarse"`` (about 6.7k).
    values
        The frame's channel values; only needed with ``continuation`` (default
        ``frame.channel_values`` when the frame carries them).
    stats
        Also measure the exact penetration and the self-intersections (a few tenths of a
        second); otherwise ``max_penetration`` comes from the bound queries and
        ``self_intersections`` is -1.
    continuation
        Reach deep flexions from the bind pose in steps (METHOD.md §3b); several times slower,
        and measured not to help the deep creases (see :mod:`.film`).
    """
    from ..motion.schema import SkinSettings

    settings = settings or SkinSettings()
    if not frame.muscle_states:
        raise ValueError("the skin needs the frame's muscles (evaluate with muscles=True)")
    model = skin_model(body, resolution)
    result = model.solve(frame, settings.curvature_weight, settings.distance_weight,
                         settings.thickness, values=values, continuation=continuation)
    return result.mesh, frame_stats(model, result, frame, exact=stats)


def exposed_tissue(skin: Mesh, meshes: dict[str, Mesh]) -> dict[str, tuple[float, float]]:
    """Tissue the skin fails to cover: for each of ``meshes`` (name -> closed mesh) with a
    vertex outside the closed ``skin``, the fraction of its vertices outside and how far the
    farthest lies outside (m). It sees what ``max_penetration`` (skin vertices inside tissue)
    does not: a muscle coming through between the skin's vertices. Inside is by ray parity, which
    is only approximate where the skin crosses itself."""
    from .queries import RayParity, face_tree, unsigned_distance

    surface = [(skin.vertices, skin.faces)]
    parity = RayParity(skin.vertices, skin.faces)  # built once for all the meshes ...
    tree = None  # ... as is the skin's face tree
    out = {}
    for name, m in meshes.items():
        outside = ~parity.inside(m.vertices)
        if outside.any():
            tree = tree or face_tree(surface)
            far = unsigned_distance(m.vertices[outside], surface, limit=1.0, tree=tree)
            out[name] = (float(outside.mean()), float(far.max()))
    return out


def skin_record(stats: dict) -> dict:
    """The pinned ``"skin"`` object of ``inspect --json`` from :func:`skin_for_frame`'s stats:
    lengths to the micrometre, area and energy to 6 significant digits."""
    return {
        "vertices": int(stats["vertices"]),
        "faces": int(stats["faces"]),
        "watertight": bool(stats["watertight"]),
        "area": significant(stats["area"]),
        "mean_distance": metres(stats["mean_distance"]),
        "max_distance": metres(stats["max_distance"]),
        "max_penetration": metres(stats["max_penetration"]),
        "self_intersections": int(stats["self_intersections"]),
        "energy": significant(stats["energy"]),
        "iterations": int(stats["iterations"]),
    }


__all__ = ["RECORD_KEYS", "frame_stats", "skin_for_frame", "skin_model", "skin_record"]
