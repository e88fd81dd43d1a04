"""The last check of the skin against the exact tissue meshes (muscletrace.skin.clearance)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from muscletrace.skin.clearance import MARCH_REACH, MARGIN, RigidBones, Tissue, clear_tissue


def _sphere(centre, radius, subdivisions=3):
    s = trimesh.creation.icosphere(subdivisions, radius=radius)
    return np.asarray(s.vertices) + centre, np.asarray(s.faces)


def _cloud(n=400, seed=0):
    """Points of a small 'skin' (its faces are only used for normals in the march)."""
    rng = np.random.default_rng(seed)
    skin = trimesh.creation.icosphere(2, radius=0.05)
    x = np.asarray(skin.vertices) + rng.normal(scale=0.012, size=skin.vertices.shape)
    return x, np.asarray(skin.faces)


def test_a_vertex_inside_one_mesh_moves_to_just_outside_it():
    v, f = _sphere(np.zeros(3), 0.05)
    tissue = Tissue([(v, f)])
    x, faces = _cloud()
    r = np.linalg.norm(x, axis=1)
    inside = tissue.inside(x)[:, 0]
    assert inside.sum() > 50 and (~inside).sum() > 50
    out, moved = clear_tissue(x, faces, tissue)
    assert set(moved.tolist()) == set(np.flatnonzero(inside).tolist())
    assert not tissue.inside(out).any()
    # untouched where outside; where inside, out along the radius to just beyond the polyhedron
    # (whose faces lie within 0.3 mm inside the 5 cm sphere at this subdivision)
    np.testing.assert_array_equal(out[~inside], x[~inside])
    r2 = np.linalg.norm(out[inside], axis=1)
    assert np.all((r2 > 0.0497) & (r2 < 0.05 + MARGIN + 1e-6))
    cosine = np.einsum("ij,ij->i", out[inside], x[inside]) / (r2 * r[inside])
    assert cosine.min() > 0.999


def test_a_vertex_in_the_lens_of_two_overlapping_meshes_leaves_both():
    a = _sphere(np.array([-0.02, 0.0, 0.0]), 0.03)
    b = _sphere(np.array([0.02, 0.0, 0.0]), 0.03)
    tissue = Tissue([a, b])
    rng = np.random.default_rng(2)
    x = rng.uniform(-0.01, 0.01, size=(60, 3)) * [0.5, 0.8, 0.8]
    ins = tissue.inside(x)
    assert ins.all()  # every point is in both spheres
    skin = trimesh.creation.icosphere(1, radius=0.01)
    faces = np.asarray(skin.faces)[np.asarray(skin.faces).max(1) < len(x)]
    out, moved = clear_tissue(x, faces, tissue)
    assert len(moved) == len(x)
    assert not tissue.inside(out).any()
    # about the shortest way out of the union: against a dense search over 1000 directions of
    # the exact spheres, at most a tenth and a millimetre further (the march samples 66 or so
    # directions every 2 mm, then back along the nearest every half millimetre)
    rng = np.random.default_rng(3)
    dirs = rng.normal(size=(1000, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    steps = np.arange(1, 201) * 0.00025
    q = x[:, None, None] + steps[None, None, :, None] * dirs[None, :, None]
    free = ((np.linalg.norm(q - [-0.02, 0, 0], axis=-1) > 0.03)
            & (np.linalg.norm(q - [0.02, 0, 0], axis=-1) > 0.03))
    shortest = np.where(free.any(2), steps[np.argmax(free, axis=2)], np.inf).min(1)
    moved_by = np.linalg.norm(out - x, axis=1)
    assert np.all(moved_by < 1.1 * shortest + 0.001)


def test_only_the_candidates_are_tested():
    v, f = _sphere(np.zeros(3), 0.05)
    tissue = Tissue([(v, f)])
    x, faces = _cloud()
    inside = np.flatnonzero(tissue.inside(x)[:, 0])
    out, moved = clear_tissue(x, faces, tissue, candidates=inside[:10])
    np.testing.assert_array_equal(np.sort(moved), np.sort(inside[:10]))
    np.testing.assert_array_equal(out[inside[10:]], x[inside[10:]])


def test_a_vertex_with_no_way_out_within_reach_keeps_its_place():
    v, f = _sphere(np.zeros(3), 4 * MARCH_REACH, subdivisions=2)
    tissue = Tissue([(v, f)])
    x, faces = _cloud()
    out, moved = clear_tissue(x, faces, tissue)
    np.testing.assert_array_equal(out, x)
    assert len(moved) == len(x)


def test_rigid_bones_answer_as_the_posed_meshes(body_frame):
    """The rigid bones' inside tests and nearest points, built once in node-local coordinates,
    agree with those of the frame's posed world-space meshes."""
    body, frame = body_frame
    rigid = RigidBones(body)
    assert rigid.names and len(rigid.names) < len(body.bones)  # the hands' bones are posed
    world = Tissue.of_frame(frame)
    local = Tissue.of_frame(frame, rigid)
    assert len(world) == len(local)
    rng = np.random.default_rng(5)
    bones = list(frame.bones)
    for name in rigid.names[:6]:
        m = frame.bones[name]
        p = m.vertices[rng.choice(len(m.vertices), 200)] + rng.normal(scale=0.006, size=(200, 3))
        jw, jl = bones.index(name), rigid.names.index(name)
        a, b = world.inside(p)[:, jw], local.inside(p)[:, jl]
        assert a.any() and (~a).any()
        np.testing.assert_array_equal(a, b)
        np.testing.assert_allclose(world.nearest(p, jw), local.nearest(p, jl), atol=1e-12)


@pytest.fixture(scope="module")
def body_frame():
    from muscletrace.frame import Body

    body = Body.default()
    values = body.skeleton.zero_pose()[0].copy()
    sk = body.skeleton
    values[sk.channel_index["elbow_r.flexion"]] = 100
    values[sk.channel_index["knee_l.flexion"]] = 60
    return body, body.frame(values)


def test_a_vertex_with_only_a_thin_gap_out_stops_in_the_gap():
    """Out of a 1.9 mm ball whose only way out within reach is a 0.2 mm gap before a thick
    shell: the nearest exit plus the margin lies in the shell, so the vertex marches; the free
    sample it finds is in the gap, and the margin beyond it would reach into the shell again, so
    it stays at the free sample (it ended 0.9 mm inside a muscle so, at the coarse resolution,
    knee_kick frame 11)."""
    ball = _sphere(np.zeros(3), 0.0019, subdivisions=4)
    outer, inner = _sphere(np.zeros(3), 0.06), _sphere(np.zeros(3), 0.0021, subdivisions=4)
    shell = (np.concatenate([outer[0], inner[0]]),
             np.concatenate([outer[1], inner[1][:, ::-1] + len(outer[0])]))
    tissue = Tissue([ball, shell])
    # one vertex in the ball, two of its triangle's corners far off in the shell (not tested)
    x = np.array([[1e-4, 2e-4, 0.0], [0.03, 0.0, 0.0], [0.0, 0.03, 0.0]])
    out, moved = clear_tissue(x, np.array([[0, 1, 2]]), tissue, candidates=np.array([0]))
    assert moved.tolist() == [0]
    assert not tissue.inside_any(out[:1]).any()
    r = np.linalg.norm(out[0])
    assert 0.0019 < r < 0.0021
