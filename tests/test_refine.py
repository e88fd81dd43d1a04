"""Red-green refinement (muscletrace.skin.refine)."""

from __future__ import annotations

import numpy as np
import trimesh

from muscletrace.mesh import is_closed_oriented, signed_volume
from muscletrace.skin.refine import refine


def _areas(v, f):
    return 0.5 * np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1)


def test_refine_keeps_the_mesh_closed_and_the_surface_unchanged():
    s = trimesh.creation.icosphere(subdivisions=2)
    v, f = np.asarray(s.vertices), np.asarray(s.faces, np.int64)
    mark = v[f].mean(1)[:, 2] > 0.3
    r = refine(v, f, mark)
    assert is_closed_oriented(r.faces)
    # every split face becomes 4 red quarters; each neighbour with one split edge 2 green halves
    red = np.bincount(r.parent[r.red], minlength=len(f))
    other = np.bincount(r.parent[~r.red], minlength=len(f))
    assert set(np.unique(red)) == {0, 4} and (red[mark] == 4).all()
    assert set(np.unique(other[red == 0])) == {1, 2} and (other[red == 4] == 0).all()
    assert len(r.faces) == len(f) + 3 * (red == 4).sum() + (other == 2).sum()
    assert len(r.vertices) == len(v) + (len(r.faces) - len(f)) // 2
    # the new vertices are edge midpoints: the triangles tile the old ones exactly
    assert np.allclose(np.bincount(r.parent, weights=_areas(r.vertices, r.faces)), _areas(v, f))
    assert np.isclose(signed_volume(r.vertices, r.faces), signed_volume(v, f))
    assert np.allclose(r.vertices[:len(v)], v)
    red_area = _areas(r.vertices, r.faces)[r.red]
    assert np.allclose(red_area, _areas(v, f)[r.parent[r.red]] / 4)


def test_refine_closes_faces_with_two_split_edges():
    """A face whose two neighbours are split would get two midpoints: it is split in four too."""
    s = trimesh.creation.icosphere(subdivisions=1)
    v, f = np.asarray(s.vertices), np.asarray(s.faces, np.int64)
    adj = trimesh.Trimesh(v, f, process=False).face_adjacency
    a = 0
    nbrs = np.concatenate([adj[adj[:, 0] == a, 1], adj[adj[:, 1] == a, 0]])
    mark = np.zeros(len(f), bool)
    mark[nbrs[:2]] = True
    r = refine(v, f, mark)
    assert a in set(r.parent[r.red].tolist())
    assert is_closed_oriented(r.faces)


def test_refine_nothing_marked_is_the_identity():
    s = trimesh.creation.icosphere(subdivisions=1)
    v, f = np.asarray(s.vertices), np.asarray(s.faces, np.int64)
    r = refine(v, f, np.zeros(len(f), bool))
    assert np.array_equal(r.vertices, v) and np.array_equal(r.faces, f) and not r.red.any()
