"""Local refinement of a closed triangle mesh: red-green subdivision (Bank, Sherman & Weiser,
"Refinement algorithms and data structures for regular local mesh refinement", 1983).

The marked faces are split in four at their edge midpoints ("red"); so that the mesh stays
conforming (no vertex in the middle of a neighbour's edge), a face with two or three split edges
is made red too, repeatedly, and a face with one split edge is split in two ("green"). The rest
skin uses it to give the face about twice the linear resolution of the rest of the body
(:mod:`.rest`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class Refined:
    """A refined mesh: ``vertices`` (old ones first, then one per split edge at its midpoint),
    ``faces``, for each new face the old ``parent`` face, and which new faces are ``red``
    children (a quarter of their parent; the others are green halves or unsplit faces)."""

    vertices: np.ndarray
    faces: np.ndarray
    parent: np.ndarray
    red: np.ndarray


def _edge_ids(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique undirected edges (E, 2) and, per face, the id of its edge k from corner k to
    corner k+1 (F, 3)."""
    he = np.stack([faces, np.roll(faces, -1, axis=1)], axis=2).reshape(-1, 2)
    edges, inv = np.unique(np.sort(he, axis=1), axis=0, return_inverse=True)
    return edges, inv.reshape(-1, 3)


def refine(vertices: np.ndarray, faces: np.ndarray, mark: np.ndarray) -> Refined:
    """Red-green refinement of the faces ``mark`` (F,) bool; orientation is kept."""
    edges, fe = _edge_ids(faces)
    red = np.asarray(mark, bool).copy()
    while True:
        split = np.zeros(len(edges), bool)
        split[fe[red].ravel()] = True
        more = ~red & (split[fe].sum(1) >= 2)
        if not more.any():
            break
        red |= more
    mid = np.full(len(edges), -1, np.int64)
    mid[split] = len(vertices) + np.arange(split.sum())
    new_v = np.concatenate([vertices, 0.5 * (vertices[edges[split, 0]] +
                                             vertices[edges[split, 1]])])
    a, b, c = faces[:, 0], faces[:, 1], faces[:, 2]
    mab, mbc, mca = mid[fe[:, 0]], mid[fe[:, 1]], mid[fe[:, 2]]
    out, parent, is_red = [], [], []
    r = np.flatnonzero(red)
    for tri in ((a, mab, mca), (mab, b, mbc), (mca, mbc, c), (mab, mbc, mca)):
        out.append(np.stack([t[r] for t in tri], 1))
        parent.append(r)
        is_red.append(np.ones(len(r), bool))
    green = ~red & (split[fe].sum(1) == 1)
    for k in range(3):
        g = np.flatnonzero(green & split[fe[:, k]])
        p0, p1, p2 = faces[g, k], faces[g, (k + 1) % 3], faces[g, (k + 2) % 3]
        m = mid[fe[g, k]]
        out += [np.stack([p0, m, p2], 1), np.stack([m, p1, p2], 1)]
        parent += [g, g]
        is_red += [np.zeros(len(g), bool)] * 2
    keep = np.flatnonzero(~red & ~green)
    out.append(faces[keep])
    parent.append(keep)
    is_red.append(np.zeros(len(keep), bool))
    return Refined(new_v, np.concatenate(out).astype(np.int64), np.concatenate(parent),
                   np.concatenate(is_red))


__all__ = ["Refined", "refine"]
