"""The skin: rest mesh, bound distance queries, the per-frame film, self-intersections, export.

Everything runs at the coarse resolution (about 6.7k vertices) with a private cache folder, so the
first test builds the rest skin and the binding (about 20 s) and the rest reuse them. Checks that
need every frame of the bundled motions or the default resolution are marked ``slow``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from muscletrace.cache import cache_dir
from muscletrace.mesh import is_closed_oriented, vertex_normals
from muscletrace.skin import RECORD_KEYS, skin_for_frame, skin_record
from muscletrace.skin.intersections import count_self_intersections, intersecting_pairs
from muscletrace.skin.queries import GridSDF, closest_on_triangles, inside_depth, inside_points

ROOT = Path(__file__).resolve().parents[1]
ELBOW = ROOT / "motions" / "elbow_bend.yaml"
WAVE = ROOT / "motions" / "example_wave.yaml"
KICK = ROOT / "motions" / "knee_kick.yaml"
NUNCHAKU = ROOT / "motions" / "nunchaku.yaml"
ALL_MOTIONS = [ELBOW, WAVE, KICK, NUNCHAKU]
ALL_IDS = ["elbow_bend", "example_wave", "knee_kick", "nunchaku"]
RES = "coarse"


@pytest.fixture(scope="module", autouse=True)
def skin_cache(tmp_path_factory):
    """A private cache folder for this module (the first test builds, the others reuse), and no
    skin model kept from other modules in this process."""
    from muscletrace.skin.film import SkinModel

    mp = pytest.MonkeyPatch()
    mp.setenv("XDG_CACHE_HOME", str(tmp_path_factory.mktemp("cache")))
    SkinModel._instances.clear()
    yield
    SkinModel._instances.clear()
    mp.undo()


@pytest.fixture(scope="module")
def body():
    from muscletrace.frame import Body

    return Body.default()


@pytest.fixture(scope="module")
def model(body, skin_cache):
    from muscletrace.skin.film import SkinModel

    return SkinModel.get(body, RES)


def _pose(body, **dofs):
    sk = body.skeleton
    v = sk.zero_pose()[0].copy()
    for name, value in dofs.items():
        v[sk.channel_index[name.replace("__", ".")]] = value
    return v


def _skin(body, values, settings=None, stats=True):
    frame = body.frame(values)
    mesh, st = skin_for_frame(body, frame, settings, resolution=RES, values=values, stats=stats)
    return frame, mesh, st


# the arms hang 8° out from the sides, as in the bundled motions (at 0° the hands sink 14 mm into
# the thighs' vastus lateralis, and their skins cross there whatever the crease does)
ELBOW_140 = {"shoulder_r__flexion": 12, "shoulder_r__abduction": 8, "elbow_r__flexion": 140,
             "elbow_r__pronation": -75, "wrist_r__flexion": 15, "shoulder_l__abduction": 8}
KNEE_150 = {"knee_r__flexion": 150, "shoulder_r__abduction": 8, "shoulder_l__abduction": 8}


# -- small geometry ------------------------------------------------------------------------------

def test_closest_on_triangles_matches_trimesh():
    rng = np.random.default_rng(1)
    sphere = trimesh.creation.icosphere(2)
    p = rng.normal(size=(500, 3))
    tri = sphere.vertices[sphere.faces]
    f = rng.integers(0, len(tri), 500)
    cp, bary = closest_on_triangles(p, tri[f, 0], tri[f, 1], tri[f, 2])
    ref = trimesh.triangles.closest_point(tri[f], p)
    assert np.allclose(cp, ref, atol=1e-12)
    assert np.allclose(bary.sum(1), 1.0) and (bary >= -1e-12).all()


def test_inside_points_and_grid_sdf_are_exact_enough():
    sphere = trimesh.creation.icosphere(3)
    v, f = np.asarray(sphere.vertices), np.asarray(sphere.faces)
    p = np.random.default_rng(2).uniform(-1.3, 1.3, size=(3000, 3))
    assert (inside_points(p, v, f) == sphere.contains(p)).all()
    sd = trimesh.proximity.signed_distance(sphere, p) * -1.0  # trimesh: positive inside
    near = np.abs(sd) < 0.3
    grid = GridSDF.from_meshes([(v, f)], 0.02, band=0.5, near_band=0.35)  # exact samples
    d, _ = grid.sample(p[near])
    assert np.abs(d - sd[near]).max() < 0.002
    grid = GridSDF.from_meshes([(v, f)], 0.02, band=0.5, near_band=0.05)  # voxel-accurate beyond
    d, _ = grid.sample(p[near])
    assert np.abs(d - sd[near]).max() < 1.5 * 0.02
    depth = inside_depth(p, [(v, f)])
    assert np.allclose(depth, np.maximum(-sd, 0.0), atol=1e-9)


def test_fan_distances_are_exact_against_the_fan_meshes(body):
    """The per-frame distance to a fan is the signed distance to its own mesh: points round
    every fan of a posed body, compared with the closest point over all the fan's faces and
    ray parity (the fan meshes fold over themselves near their insertions, where a normal-based
    sign fails)."""
    from muscletrace.skin.fans import FanMeshes

    frame = body.frame(_pose(body, shoulder_r__abduction=80, hip_l__flexion=70))
    names = [n for n, m in body.muscles.items() if m.shape == "fan"]
    meshes = [frame.muscle_states[n].mesh for n in names]
    offsets = np.cumsum([0] + [len(m.vertices) for m in meshes])
    fans = FanMeshes([m.faces + o for m, o in zip(meshes, offsets)])
    pose = fans.pose(np.concatenate([m.vertices for m in meshes]))
    rng = np.random.default_rng(7)
    points, which = [], []
    for j, m in enumerate(meshes):
        n = vertex_normals(m.vertices, m.faces)
        pick = rng.integers(0, len(m.vertices), 150)
        points.append(m.vertices[pick] + n[pick] * rng.uniform(-0.01, 0.03, (150, 1))
                      + rng.normal(scale=0.003, size=(150, 3)))
        which.append(np.full(150, j))
    points, which = np.concatenate(points), np.concatenate(which)
    d, g = pose.pairs(points, which)
    exact = np.empty(len(points))
    for j, m in enumerate(meshes):
        sel = which == j
        # brute force: every point against every face of its fan
        p = np.repeat(points[sel], len(m.faces), axis=0)
        tri = np.tile(m.vertices[m.faces], (int(sel.sum()), 1, 1))
        cp, _ = closest_on_triangles(p, tri[:, 0], tri[:, 1], tri[:, 2])
        dist = np.linalg.norm(p - cp, axis=1).reshape(-1, len(m.faces)).min(1)
        exact[sel] = np.where(inside_points(points[sel], m.vertices, m.faces), -dist, dist)
    # the same side always; the distance exact but where the nearest face has none of the
    # CANDIDATES samples nearest the point (measured: 7 of 1800, then at most 1.5 mm too far)
    assert np.array_equal(np.sign(d), np.sign(exact))
    err = np.abs(d) - np.abs(exact)
    assert err.min() > -1e-12 and err.max() < 0.002 and np.mean(err < 1e-12) > 0.99
    assert np.allclose(np.linalg.norm(g, axis=1), 1.0)
    assert (d < 0).sum() > 100  # points inside the fans were tested too


def test_exposed_tissue_finds_a_muscle_through_the_skin():
    """A 'muscle' sphere pushed half out of a 'skin' sphere: the vertices outside and how far
    out, exactly; a muscle well inside is not reported."""
    from muscletrace.mesh import Mesh
    from muscletrace.skin import exposed_tissue

    s = trimesh.creation.icosphere(4)
    skin = Mesh(np.asarray(s.vertices), np.asarray(s.faces))
    m = trimesh.creation.icosphere(3)  # other vertices than the skin's: no ray through a vertex
    v, f = np.asarray(m.vertices) @ trimesh.transformations.rotation_matrix(
        0.3, [1.0, 2.0, 3.0])[:3, :3].T, np.asarray(m.faces)
    inner = Mesh(0.3 * v + [0.013, 0.007, 0.0], f)
    poking = Mesh(0.3 * v + [0.9, 0.0, 0.0], f)
    out = exposed_tissue(skin, {"inner": inner, "poking": poking})
    assert set(out) == {"poking"}
    frac, far = out["poking"]
    # the vertices beyond the unit sphere: |x| > 1
    expected = float(np.mean(np.linalg.norm(poking.vertices, axis=1) > 1.0))
    assert frac == pytest.approx(expected, abs=0.01)
    assert far == pytest.approx(0.2, abs=0.005)  # the far pole at x = 1.2


def test_self_intersections_counted_exactly():
    s = trimesh.creation.icosphere(2)
    v, f = np.asarray(s.vertices), np.asarray(s.faces)
    assert count_self_intersections(v, f) == 0
    v2 = np.concatenate([v, 0.8 * v + [1.3, 0.2, 0.0]])
    f2 = np.concatenate([f, f + len(v)])
    pairs = intersecting_pairs(v2, f2)
    assert len(pairs) > 0
    # every counted pair joins the two spheres, and testing all pairs finds the same ones
    assert ((pairs[:, 0] < len(f)) != (pairs[:, 1] < len(f))).all()
    from muscletrace.skin import intersections as ix

    i, j = np.triu_indices(len(f2), 1)
    mp = pytest.MonkeyPatch()
    mp.setattr(ix, "candidate_face_pairs", lambda *a, **k: np.stack([i, j], 1))
    try:
        brute = ix.intersecting_pairs(v2, f2)
    finally:
        mp.undo()
    assert np.array_equal(np.sort(brute, axis=0), np.sort(pairs, axis=0))
    # only the pairs with one of some faces: those of the pairs found, and no others
    among = np.zeros(len(f2), bool)
    among[pairs[::3, 0]] = True
    some = intersecting_pairs(v2, f2, among=among)
    assert _pair_set(some) == _pair_set(pairs[among[pairs].any(1)])


# -- the rest skin ----------------------------------------------------------------------------

def test_rest_skin_is_a_closed_outward_manifold(model):
    rest = model.rest
    v, f = rest.vertices, rest.faces
    assert len(v) <= 8000 and len(f) == 2 * len(v) - 4  # closed, genus 0: V - E + F = 2
    assert is_closed_oriented(f)
    tm = trimesh.Trimesh(v, f, process=False)
    assert tm.is_watertight and tm.is_winding_consistent and tm.volume > 0.04
    assert tm.euler_number == 2
    assert count_self_intersections(v, f) == 0
    # well-shaped triangles: 99 % have no angle below 20 degrees
    p = v[f]
    ang = []
    for k in range(3):
        a, b = p[:, (k + 1) % 3] - p[:, k], p[:, (k + 2) % 3] - p[:, k]
        c = np.einsum("ij,ij->i", a, b) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
        ang.append(np.degrees(np.arccos(np.clip(c, -1, 1))))
    assert np.percentile(np.min(ang, axis=0), 1) > 20.0
    # the whole body: head to feet, hand to hand
    lo, hi = v.min(0), v.max(0)
    assert hi[1] - lo[1] > 1.70 and lo[1] < 0.02


def test_rest_skin_is_cached_on_disk(model, body):
    from muscletrace.skin import rest

    files = list(cache_dir().glob("rest-skin-coarse-*.npz"))
    assert len(files) == 1
    again = rest.rest_skin(body, RES)
    assert np.array_equal(again.vertices, model.rest.vertices)
    assert np.array_equal(again.faces, model.rest.faces)


def test_regional_thickness(model, body):
    """Thicker over the face (evenly: the cheeks and the chin as the rest of it), belly and
    buttocks, thinner over the nose, eyelids, lips, ears, crown, shins and hands."""
    from muscletrace.skin.rest import thickness_factor

    frame = body.frame(model.rest.bind_values)
    rot, trans = frame.node_rotations, frame.node_translations
    sk = body.skeleton

    def at(node, local):
        n = sk.node_index[node]
        return thickness_factor(np.array([trans[n] + rot[n] @ np.array(local)]), sk, rot,
                                trans)[0]

    assert at("head", [-0.045, -0.01, 0.07]) == pytest.approx(1.1, abs=0.005)
    assert at("head", [0, -0.085, 0.1]) > 1.04
    assert at("head", [0, -0.003, 0.127]) < 0.5 and at("head", [0.031, 0.03, 0.1]) < 0.85
    assert at("head", [0, -0.045, 0.115]) < 0.85
    assert at("head", [0.07, 0.012, -0.006]) < 0.5 and at("head", [0, 0.12, 0]) < 0.7
    assert at("lumbar", [0, 0.02, 0.15]) > 2.0
    assert at("pelvis", [-0.08, -0.12, -0.11]) > 1.7
    assert at("knee_r", [0, -0.22, 0.035]) < 0.7 and at("wrist_l", [-0.03, -0.09, 0.01]) < 0.7
    assert at("thorax", [0.0, 0.1, -0.1]) == pytest.approx(1.0)


def _filler_names(specs) -> list[str]:
    """The name of each filler mesh in :func:`filler_meshes` order: an ``_r`` filler's left twin
    follows it (called "l")."""
    return [n for spec in specs
            for n in [spec["name"]] + (["l"] if spec["name"].endswith("_r") else [])]


def test_fillers_mirrored_and_turned(body):
    """``_r`` fillers get a left twin (x -> -x, still outward; a hull's from the ``_l`` bones),
    and ``rotate`` turns an ellipsoid: the nasal dorsum's long axis runs down and forward, 37°
    from the vertical."""
    from muscletrace.mesh import signed_volume
    from muscletrace.skin.rest import _thickness_data, bind_values, filler_meshes

    frame = body.frame(bind_values(body.skeleton))
    meshes = filler_meshes(body, frame)
    names = _filler_names(_thickness_data()["fillers"])
    assert len(meshes) == len(names)
    n = body.skeleton.node_index["head"]
    rot, trans = frame.node_rotations[n], frame.node_translations[n]
    i = names.index("eyeball_r")
    right, left = ((v - trans) @ rot for v, _ in meshes[i:i + 2])
    assert np.allclose(right.mean(0), [-0.031, 0.03, 0.09], atol=1e-4)
    assert np.allclose(left.mean(0), [0.031, 0.03, 0.09], atol=1e-4)
    assert signed_volume(*meshes[i]) > 0 and signed_volume(*meshes[i + 1]) > 0
    # an ``_r`` hull's twin is the hull of the ``_l`` bones: the left scapula's
    i = names.index("rotator_cuff_r")
    (vr, fr), (vl, fl) = meshes[i], meshes[i + 1]
    left = frame.bones["scapula_l"].vertices
    assert np.min(np.linalg.norm(vl[:, None] - left[None], axis=2), axis=1).max() < 1e-12
    assert np.allclose(vl.mean(0), vr.mean(0) * [-1, 1, 1], atol=1e-6)
    assert signed_volume(vr, fr) > 0 and signed_volume(vl, fl) > 0
    v = (meshes[names.index("nasal_dorsum")][0] - trans) @ rot
    c = v - v.mean(0)
    axis = np.linalg.eigh(c.T @ c)[1][:, -1]
    t = np.radians(-37.0)
    assert abs(abs(axis @ [0.0, np.cos(t), np.sin(t)]) - 1.0) < 1e-6


def test_hull_filler_spans_the_chosen_bone_vertices(body):
    """A hull filler is the convex hull of the bone vertices its parts choose: the face mask's
    corners are skull vertices at or below 15 mm and at or in front of 0 mm (head-local), or
    mandible vertices in front of 0 mm, and it reaches the chin and both jaw angles."""
    from muscletrace.skin.rest import _thickness_data, bind_values, filler_meshes

    frame = body.frame(bind_values(body.skeleton))
    names = _filler_names(_thickness_data()["fillers"])
    v, _ = filler_meshes(body, frame)[names.index("face_mask")]
    n = body.skeleton.node_index["head"]
    local = (v - frame.node_translations[n]) @ frame.node_rotations[n]
    skull, jaw = body.bones["skull"].mesh.vertices, body.bones["mandible"].mesh.vertices
    chosen = np.concatenate([skull[(skull[:, 1] <= 0.015) & (skull[:, 2] >= 0.0)],
                             jaw[jaw[:, 2] >= 0.0]])
    d = np.min(np.linalg.norm(local[:, None] - chosen[None], axis=2), axis=1)
    assert d.max() < 1e-9
    assert local[:, 2].min() >= 0.0 and local[:, 1].max() <= 0.015
    hull_span = local.max(0) - local.min(0)
    assert np.allclose(hull_span, chosen.max(0) - chosen.min(0), atol=1e-12)


def test_the_film_keeps_the_face_the_rest_skin_gave_it(body, model):
    """In the bind pose the film moves no vertex of the face (the relief region) more than
    0.3 mm from the rest skin: its distance term weighs RELIEF_DISTANCE_GAIN times more there
    (coarse, measured 0.15 mm; 1.2 mm at an even weight, which blunted the nose)."""
    from muscletrace.skin.rest import relief_weight

    frame = body.frame(model.rest.bind_values)
    face = relief_weight(body, frame, model.rest.vertices) > 0.99
    assert face.sum() > 100
    x = model.solve(frame).vertices
    moved = np.linalg.norm(x - model.rest.vertices, axis=1)[face]
    assert moved.max() < 0.0003


def _face_profile(body, skin):
    """Skin depths (m, along the head's +z) at head-local (x, y) points of the face, by rays cast
    from the front."""
    frame = body.frame(skin.bind_values)
    n = body.skeleton.node_index["head"]
    rot, trans = frame.node_rotations[n], frame.node_translations[n]
    tm = trimesh.Trimesh((skin.vertices - trans) @ rot, skin.faces, process=False)
    points = {"nose_tip": (0, -0.01), "nasion": (0, 0.04), "eye_r": (-0.031, 0.03),
              "eye_l": (0.031, 0.03), "brow_r": (-0.031, 0.05), "upper_lip": (0, -0.04),
              "below_lips": (0, -0.07)}
    out = {}
    for name, (x, y) in points.items():
        loc, _, _ = tm.ray.intersects_location([[x, y, 0.5]], [[0, 0, -1]])
        out[name] = float(loc[:, 2].max())
    return out


def test_the_face_has_relief(model, body):
    """The rest skin keeps the face's relief (coarse: measured 18 mm from the nasion to the
    nose tip, 26 mm from the eyes; the upper lip 6.8 mm in front of the skin below the lips); the
    whole-body closing alone gave an egg (0 and 8 mm)."""
    z = _face_profile(body, model.rest)
    assert z["nose_tip"] - z["nasion"] > 0.012
    assert z["nose_tip"] - max(z["eye_r"], z["eye_l"]) > 0.02
    assert z["upper_lip"] - z["below_lips"] > 0.004


# -- the film -------------------------------------------------------------------------------------

def test_record_has_the_pinned_keys(body):
    _, mesh, st = _skin(body, _pose(body))
    rec = skin_record(st)
    assert tuple(rec) == RECORD_KEYS
    assert rec["vertices"] == len(mesh.vertices) and rec["faces"] == len(mesh.faces)
    assert rec["watertight"] is True and rec["iterations"] >= 1 and rec["area"] > 1.5
    assert 0.004 < rec["mean_distance"] < 0.015


def test_inspect_json_reports_the_skin(model, capsys):
    """``inspect --json`` carries the pinned ``"skin"`` object per frame; ``--no-skin`` drops it."""
    import json

    from muscletrace.cli import main

    assert main(["inspect", str(ELBOW), "-f", "1,31", "--json", "--skin-resolution", RES]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert len(lines) == 2
    for line, frame in zip(lines, (1, 31)):
        rec = json.loads(line)
        assert rec["frame"] == frame and list(rec)[-2:] == ["skin", "props"]
        skin = rec["skin"]
        assert tuple(skin) == RECORD_KEYS
        assert skin["vertices"] == len(model.rest.vertices)
        assert skin["faces"] == len(model.faces) and skin["watertight"] is True
        assert 0 < skin["mean_distance"] < skin["max_distance"] and skin["max_penetration"] >= 0
        assert isinstance(skin["self_intersections"], int) and skin["self_intersections"] >= 0
    assert main(["inspect", str(ELBOW), "-f", "1", "--json", "--no-skin"]) == 0
    assert "skin" not in json.loads(capsys.readouterr().out)


def test_factorised_once_and_frames_independent(model, body):
    a, b = _pose(body, elbow_r__flexion=60), _pose(body, knee_r__flexion=40)
    fa = body.frame(a)
    first = model.solve(fa, values=a)
    model.solve(body.frame(b), values=b)
    again = model.solve(fa, values=a)
    assert np.array_equal(first.vertices, again.vertices)
    assert len(model._factors) == 1


@pytest.mark.parametrize("frames", [(ELBOW, (1, 16, 31)), (WAVE, (1, 7, 13))],
                         ids=["elbow_bend", "example_wave"])
def test_bundled_motion_frames_closed_with_fixed_counts(body, model, frames):
    from muscletrace.frame import evaluate
    from muscletrace.motion import load_motion

    path, numbers = frames
    motion = load_motion(path)
    for f in numbers:
        frame = evaluate(motion, f, body=body)
        mesh, st = skin_for_frame(body, frame, motion.body.skin, resolution=RES,
                                  values=motion.channel_values(np.array([f]))[0], stats=False)
        assert st["watertight"] and np.isfinite(mesh.vertices).all()
        assert np.array_equal(mesh.faces, model.rest.faces)
        assert trimesh.Trimesh(mesh.vertices, mesh.faces, process=False).is_watertight


def test_energy_lower_than_the_starting_guess(body):
    for values in (_pose(body), _pose(body, **ELBOW_140), _pose(body, **KNEE_150)):
        _, _, st = _skin(body, values, stats=False)
        assert st["energy"] < st["initial_energy"]


def test_film_reports_where_its_time_went(body, model):
    """The stages timed in FilmResult.timings are the whole solve: each is positive and they
    add up to the time the solve took (to the bookkeeping around them)."""
    import time

    frame = body.frame(_pose(body, elbow_r__flexion=70))
    t = time.perf_counter()
    r = model.solve(frame)
    total = time.perf_counter() - t
    assert list(r.timings) == ["start", "film", "contact", "clearance"]
    assert all(v > 0 for v in r.timings.values())
    assert sum(r.timings.values()) == pytest.approx(total, rel=0.02, abs=0.005)


def test_weights_steer_the_film(body, model):
    """Raising distance_weight brings the skin nearer its target offset surface; raising
    curvature_weight makes it smoother (lower curvature energy)."""
    values = _pose(body, elbow_r__flexion=70)
    frame = body.frame(values)
    h = model.thickness(0.006)
    runs = {}
    for eps1, eps2 in ((1.0, 2.0), (1.0, 10.0), (1.0, 100.0), (10.0, 10.0)):
        r = model.solve(frame, eps1, eps2, 0.006, values=values)
        runs[eps1, eps2] = (np.mean(np.abs(r.distance - h)), r.energy_curvature)
    assert runs[1.0, 2.0][0] > runs[1.0, 10.0][0] > runs[1.0, 100.0][0]
    assert runs[10.0, 10.0][1] < runs[1.0, 10.0][1]


@pytest.mark.xfail(strict=True, reason="measured: the mean distance to the tissue grows with "
                   "distance_weight (8.50 -> 8.96 -> 9.09 mm for 2 -> 10 -> 100 with the elbow "
                   "at 70°, coarse): the distance term pulls to the thickness offset, and "
                   "the membrane term alone pulls the skin inwards")
def test_distance_weight_reduces_the_mean_distance_literally(body):
    from muscletrace.motion.schema import SkinSettings

    values = _pose(body, elbow_r__flexion=70)
    _, _, lo = _skin(body, values, SkinSettings(distance_weight=10.0), stats=False)
    _, _, hi = _skin(body, values, SkinSettings(distance_weight=100.0), stats=False)
    assert hi["mean_distance"] < lo["mean_distance"]


def _arm_girth(body, frame, mesh) -> float:
    """Perimeter of the skin's section through the middle of the right upper arm (the loop
    around the humerus), perpendicular to the humerus."""
    n = body.skeleton.node_index["shoulder_r"]
    rot, t = frame.node_rotations[n], frame.node_translations[n]
    point = t + rot @ np.array([-0.012, -0.17, 0.0])
    normal = rot @ np.array([0.0, -1.0, 0.0])
    tm = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    seg = trimesh.intersections.mesh_plane(tm, normal, point)
    key = np.round(seg.reshape(-1, 3) / 1e-7).astype(np.int64)
    _, inv = np.unique(key, axis=0, return_inverse=True)
    e = inv.ravel().reshape(-1, 2)
    from scipy import sparse

    m = int(e.max()) + 1
    _, label = sparse.csgraph.connected_components(
        sparse.coo_matrix((np.ones(len(e)), (e[:, 0], e[:, 1])), shape=(m, m)), directed=False)
    u = np.cross(normal, [0.0, 0.0, 1.0])
    u /= np.linalg.norm(u)
    w = np.cross(normal, u)
    best = None
    for lab in np.unique(label[e[:, 0]]):
        s = seg[label[e[:, 0]] == lab]
        a = np.stack([(s[:, 0] - point) @ u, (s[:, 0] - point) @ w], 1)
        b = np.stack([(s[:, 1] - point) @ u, (s[:, 1] - point) @ w], 1)
        crosses = (a[:, 1] > 0) != (b[:, 1] > 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            x = a[:, 0] - a[:, 1] * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        if (crosses & (x > 0)).sum() % 2:
            length = float(np.linalg.norm(s[:, 1] - s[:, 0], axis=1).sum())
            best = length if best is None else min(best, length)
    assert best is not None
    return best


@pytest.fixture(scope="module")
def arm_girths(body, model):
    """The upper-arm girth (m) of elbow_bend's first and last frames for k = 1.0 and 1.5."""
    from muscletrace.frame import evaluate
    from muscletrace.motion import load_motion

    girth = {}
    for k in ("1.0", "1.5"):
        motion = load_motion(ELBOW, overrides=[f"body.k={k}"])
        for f in (1, 31):
            frame = evaluate(motion, f, body=body)
            mesh, _ = skin_for_frame(body, frame, motion.body.skin, resolution=RES, stats=False)
            girth[k, f] = _arm_girth(body, frame, mesh)
    return girth


def test_biceps_bulge_shows_in_the_skin(arm_girths):
    """The upper arm's girth grows from 0° to 140° with either k (coarse: measured 15.1 and
    23.8 mm), and the thicker build is thicker throughout."""
    girth = arm_girths
    for k in ("1.0", "1.5"):
        assert girth[k, 31] - girth[k, 1] > 0.005
    assert girth["1.5", 1] > girth["1.0", 1] + 0.03


def test_biceps_bulge_grows_more_with_k(arm_girths):
    """The upper arm's girth grows more from 0° to 140° with k = 1.5 than with k = 1.0 (coarse:
    measured 23.8 vs 15.1 mm). At the default resolution it does not (14.5 vs 3.8 mm, see the
    slow test there): the section's girth at 140° moves with what the skin does round the
    crease and against the chest, and the two resolutions move it opposite ways."""
    girth = arm_girths
    assert girth["1.5", 31] - girth["1.5", 1] > girth["1.0", 31] - girth["1.0", 1]


@pytest.fixture(scope="module")
def elbow_140(body):
    """The skin's stats at 140° elbow flexion (coarse)."""
    return _skin(body, _pose(body, **ELBOW_140))[2]


def test_no_penetration_at_140_degree_elbow(elbow_140):
    """The skin in the crease of a 140° elbow stays out of the tissue (coarse: 0 mm; 0.53 mm
    before the last check against the exact meshes, 1.3 mm before crossing sheets could come
    as near their tissue as pressed ones)."""
    assert elbow_140["max_penetration"] <= 0.001


def test_no_self_intersection_at_140_degree_elbow(elbow_140):
    """The forearm's and the upper arm's skins meet in the crease of a 140° elbow without
    crossing (coarse: 0 face pairs; 25 with four contact rounds, 46 before the own tissue was
    cut at the elbow and the contact held against all foreign tissue, 56 before the crease's
    relaxation)."""
    assert elbow_140["self_intersections"] == 0


@pytest.fixture(scope="module")
def knee_150(body):
    """The skin's stats at 150° knee flexion (coarse)."""
    return _skin(body, _pose(body, **KNEE_150))[2]


def test_no_penetration_at_150_degree_knee(knee_150):
    """Where the calf folds onto the hamstrings and those muscles overlap by up to 17 mm, the
    skin still stays out of every muscle and bone mesh (coarse: 0 mm after the last check
    against the exact meshes; 2.1 mm before it)."""
    assert knee_150["max_penetration"] <= 0.001


@pytest.mark.xfail(strict=True, reason="measured at the coarse resolution: 150° knee flexion "
                   "leaves 241 self-intersecting face pairs where the calf folds onto the "
                   "hamstrings (225 before the own tissue was cut at the knee, 330 before the "
                   "crease's relaxation): the calf's and the hamstrings' muscle meshes "
                   "themselves overlap there by 1-2 cm (the gastrocnemius holds 55 vertices of "
                   "the semitendinosus, up to 15 mm deep), so the two skins have no room "
                   "between them")
def test_no_self_intersection_at_150_degree_knee(knee_150):
    assert knee_150["self_intersections"] == 0


def _pair_set(pairs) -> set:
    return {tuple(p) for p in np.sort(np.asarray(pairs), axis=1).tolist()}


def test_crossing_tracker_finds_what_a_new_broad_phase_finds(body, model):
    """After the first round the self-contact pass searches only round the moved vertices; it
    must find every crossing pair that a broad phase over the whole skin finds, and only pairs
    that do cross (the exact test over all pairs of the skin's faces)."""
    from muscletrace.skin.contact import CrossingTracker

    frame = body.frame(_pose(body, **KNEE_150))
    x = model.solve(frame).vertices
    rng = np.random.default_rng(3)
    tracker = CrossingTracker(model.contact, x)
    assert len(tracker.pairs)
    assert _pair_set(tracker.pairs) == _pair_set(model.contact.crossing(x))
    # twice: jitter the skin within 3 cm of a corner of a crossing face by about 8 mm
    for _ in range(2):
        moved = np.zeros(len(x), bool)
        centre = x[rng.choice(model.faces[tracker.pairs].ravel())]
        moved[np.linalg.norm(x - centre, axis=1) < 0.03] = True
        x = x.copy()
        x[moved] += rng.normal(scale=0.008, size=(int(moved.sum()), 3))
        found = _pair_set(tracker.update(x, moved))
        assert _pair_set(model.contact.crossing(x)) <= found
        assert found <= _pair_set(intersecting_pairs(x, model.faces)) and found


def test_relaxation_smooths_only_round_the_crossings(body, model):
    """The crease's relaxation moves the corners of the crossing faces and two rings round them,
    nothing else, and leaves them smoother (a smaller umbrella Laplacian)."""
    from muscletrace.skin.contact import RELAX_RINGS

    x = model.solve(body.frame(_pose(body, **KNEE_150))).vertices
    c = model.contact
    pairs = c.crossing(x)
    assert len(pairs)
    y, moved = c.relax(x, pairs)
    region = np.zeros(len(x), bool)
    region[np.unique(model.faces[pairs.ravel()])] = True
    edges = c.edges
    for _ in range(RELAX_RINGS):
        grow = region.copy()
        grow[edges[region[edges[:, 0]], 1]] = True
        grow[edges[region[edges[:, 1]], 0]] = True
        region = grow
    np.testing.assert_array_equal(moved, region)
    np.testing.assert_array_equal(y[~region], x[~region])
    assert np.all(np.linalg.norm(y[region] - x[region], axis=1) > 0)

    def umbrella(p):
        return np.linalg.norm((c.adjacency[region] @ p) / c.degree[region, None] - p[region],
                              axis=1).sum()

    assert umbrella(y) < 0.8 * umbrella(x)


def test_tube_pruning_changes_no_distance(body, model, monkeypatch):
    """The tube bounds hold for every bound pair (lower <= distance <= upper), and the query
    with the far tube pairs skipped gives the same distances, gradients and kept pairs as the
    query of every pair."""
    from muscletrace.skin.queries import KIND_TUBE, Binding, FrameQuery

    frame = body.frame(_pose(body, **KNEE_150))
    tm = model.tissue
    pose = tm.pose(model._muscle_vertices(frame), frame.node_rotations, frame.node_translations)
    x = model._lbs(frame.node_rotations, frame.node_translations)
    b = model.binding
    tube = b.kind == KIND_TUBE
    v, p = b.vertex[tube], b.prim[tube]
    d, _ = tm.tube_pairs(pose, x[v], p)
    lo, hi = tm.tube_bounds(pose, x[v], p)
    assert np.all(lo <= d + 1e-12) and np.all(d <= hi + 1e-12)
    # and most of the pairs are skipped (the whole-muscle binding; measured: 266,305 -> 43,670
    # at the coarse resolution, 1,534,763 -> 251,764 at the default)
    kind, _, gv, gp, start, gid, _ = next(g for g in b.groups if g[0] == KIND_TUBE)
    kept = Binding._prune_tubes(tm, pose, x, gv, gp, start, gid, FrameQuery.MARGIN)[0]
    assert len(kept) < 0.6 * len(gv)
    pruned_q = FrameQuery(b, tm, pose)
    q1 = pruned_q.refresh(x)
    monkeypatch.setattr(Binding, "_prune_tubes", staticmethod(
        lambda model, pose, points, v, p, start, gid, keep: (v, p, start, gid)))
    full_q = FrameQuery(b, tm, pose)
    q2 = full_q.refresh(x)
    for a, c in zip(q1, q2):
        np.testing.assert_array_equal(a, c)
    assert len(pruned_q.active.groups) == len(full_q.active.groups)
    for g1, g2 in zip(pruned_q.active.groups, full_q.active.groups):
        np.testing.assert_array_equal(g1[2], g2[2])
        np.testing.assert_array_equal(g1[3], g2[3])


def test_tube_distances_see_the_whole_muscle(body, model):
    """A vertex bound to a tube muscle is bound to all of its segments, so in any pose its
    bound distance is that to the muscle's nearest segment: against the muscle meshes, for skin
    vertices within 1 cm of them at 150° knee flexion, 140° elbow flexion and the arm raised
    150°, the bound distance of every tube muscle is at most 3.5 mm further out than the mesh
    (measured 2.6 mm; bound to the segments near them in the binding poses only, the
    semitendinosus was 24.6 mm further, the biceps 16.8 mm), and 8 mm for the flat rectus
    abdominis, whose sections' radial distance overstates the normal one (measured 7.3 mm)."""
    from muscletrace.skin.queries import KIND_TUBE, RayParity, unsigned_distance

    tm, b = model.tissue, model.binding
    tube = np.flatnonzero(b.kind == KIND_TUBE)
    muscle = tm.segment_muscle[b.prim[tube]]
    per_muscle = np.bincount(tm.segment_muscle, minlength=len(tm.muscle_names))
    _, count = np.unique(b.vertex[tube] * len(tm.muscle_names) + muscle, return_counts=True)
    pairs = np.unique(b.vertex[tube] * len(tm.muscle_names) + muscle)
    assert np.array_equal(count, per_muscle[pairs % len(tm.muscle_names)])
    for dofs in (KNEE_150, ELBOW_140, {"shoulder_r__flexion": 150, "elbow_r__flexion": 60}):
        frame = body.frame(_pose(body, **dofs))
        x = model.solve(frame).vertices
        pose = tm.pose(model._muscle_vertices(frame), frame.node_rotations,
                       frame.node_translations)
        d, _ = tm.pairs(pose, x[b.vertex[tube]], b.kind[tube], b.prim[tube])
        for mi in np.unique(muscle):
            name = tm.muscle_names[mi]
            sel = muscle == mi
            bound = np.full(len(x), np.inf)
            np.minimum.at(bound, b.vertex[tube][sel], d[sel])
            v = np.unique(b.vertex[tube][sel])
            mesh = frame.muscles[name]
            exact = unsigned_distance(x[v], [(mesh.vertices, mesh.faces)], limit=0.1, k=8)
            exact = np.where(RayParity(mesh.vertices, mesh.faces).inside(x[v]), -exact, exact)
            near = np.abs(exact) < 0.01
            limit = 0.008 if name.startswith("rectus_abdominis") else 0.0035
            assert (bound[v] - exact)[near].max(initial=0.0) <= limit, (dofs, name)


def test_frame_query_after_a_refresh_matches_the_full_query(body, model):
    """The query on the pairs kept at a refresh gives the full query's distances and gradients
    (to the last bits of rounding: a matrix product over fewer points may round differently),
    for points moved less than its reach and (queried in full) further."""
    from muscletrace.skin.queries import FrameQuery

    frame = body.frame(_pose(body, elbow_r__flexion=100, knee_l__flexion=60))
    x = model.solve(frame).vertices
    pose = model.tissue.pose(model._muscle_vertices(frame), frame.node_rotations,
                             frame.node_translations)
    query = FrameQuery(model.binding, model.tissue, pose)
    full = model.binding.split(model.tissue, pose, x)
    for a, b in zip(query.refresh(x), full):
        assert np.array_equal(a, b)
    assert len(query.active.vertex) < len(model.binding.vertex)
    rng = np.random.default_rng(5)
    step = rng.normal(size=x.shape)
    step /= np.linalg.norm(step, axis=1, keepdims=True)
    length = rng.uniform(0.0, 1.0, len(x)) * query.reach
    length[::7] = 3 * query.reach  # beyond the reach: queried against all pairs
    y = x + step * length[:, None]
    mask = rng.uniform(size=len(x)) < 0.8
    for a, b in zip(query(y, mask=mask), model.binding.split(model.tissue, pose, y, mask=mask)):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=0.0)
    # a partial refresh re-anchors only the points beyond the reach, and still gives the full
    # query, there and at points moved again from either anchor
    far = length > query.reach
    anchor = query.anchor.copy()
    yfull = model.binding.split(model.tissue, pose, y)
    for a, b in zip(query.refresh(y, partial=True), yfull):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=0.0)
    assert np.array_equal(query.anchor[far], y[far])
    assert np.array_equal(query.anchor[~far], anchor[~far])
    z = query.anchor + step[::-1] * (0.9 * query.reach)
    for a, b in zip(query(z), model.binding.split(model.tissue, pose, z)):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=0.0)
    # two points moved far: most kinds of pair then have none of theirs to query in full
    z = query.anchor.copy()
    z[[0, len(z) // 2]] += 3 * query.reach
    for a, b in zip(query.refresh(z, partial=True), model.binding.split(model.tissue, pose, z)):
        np.testing.assert_allclose(a, b, rtol=1e-12, atol=0.0)


def test_coverage_moves_the_skin_out_over_tissue_through_it(body, model):
    """A tissue point 2 cm outside the skin along a vertex's normal makes the COVER_NEAREST
    vertices nearest to it move out along their normals until it is their thickness inside; a
    point within COVER_BEYOND of the skin or inside it moves nothing."""
    from scipy.spatial import cKDTree

    from muscletrace.mesh import vertex_normals as normals
    from muscletrace.skin.film import COVER_BEYOND, COVER_NEAREST

    frame = body.frame(_pose(body))
    x = model.solve(frame).vertices
    h = model.thickness(0.006)
    n = normals(x, model.faces)
    v = int(np.argmax(x[:, 1]))  # the crown of the head
    point = x[v] + 0.02 * n[v]
    verts, out, normal = model._coverage(x, point[None], h)
    _, near = cKDTree(x).query(point, k=COVER_NEAREST)
    assert sorted(verts.tolist()) == sorted(near.tolist()) and v in verts
    assert np.allclose(out, np.einsum("ij,ij->i", point - x[verts], n[verts]) + h[verts])
    assert out[verts == v][0] == pytest.approx(0.02 + h[v], abs=1e-9)
    assert np.allclose(normal, n[verts])
    close = np.array([x[v] + 0.5 * COVER_BEYOND * n[v], x[v] - 0.01 * n[v]])
    assert len(model._coverage(x, close, h)[0]) == 0


def test_muscle_through_the_skin_is_covered(body, model, monkeypatch):
    """The arm raised forward (example_wave frame 7): the shortened deltoid comes out through
    the skin between its vertices unless the film covers it."""
    from muscletrace.frame import evaluate
    from muscletrace.motion import load_motion
    from muscletrace.skin import exposed_tissue
    from muscletrace.skin.film import SkinModel

    motion = load_motion(WAVE)
    frame = evaluate(motion, 7, body=body)

    def worst():
        skin = model.solve(frame).mesh
        return max(far for _, far in exposed_tissue(skin, frame.muscles).values())

    covered = worst()
    monkeypatch.setattr(SkinModel, "_coverage", lambda self, x, tissue, h: (
        np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 3))))
    bare = worst()
    assert bare > 0.03 and covered < 0.7 * bare


def test_bind_pose_is_clean(body, model):
    _, _, st = _skin(body, model.rest.bind_values.copy())
    assert st["self_intersections"] == 0 and st["max_penetration"] <= 0.001


def test_own_tissue_is_cut_at_the_elbows_and_knees(body, model):
    """Each vertex's own bones and muscle segments lie on one side of each crease joint (by the
    bone nearest each in the bind pose), and the skin over the joints has the other limb's
    tissue as foreign: the skin round each elbow and knee sees both limbs, one as its own."""
    from muscletrace.skin.film import CREASE_JOINTS, _primitive_node
    from muscletrace.skin.queries import KIND_BONE, KIND_TUBE

    b, tm = model.binding, model.tissue
    bind = body.frame(model.rest.bind_values)
    pose = tm.pose(model._muscle_vertices(bind), bind.node_rotations, bind.node_translations)
    known = (b.kind == KIND_BONE) | (b.kind == KIND_TUBE)
    n_seg = len(tm.segments)
    seg_node = _primitive_node(tm, pose, np.full(n_seg, KIND_TUBE), np.arange(n_seg))
    kind, prim = b.kind[known], b.prim[known]
    node = np.where(kind == KIND_BONE, prim, seg_node[np.where(kind == KIND_TUBE, prim, 0)])
    vertex, own = b.vertex[known], b.own[known]
    for name in CREASE_JOINTS:
        sub = model._subtree(name)
        side = sub[node].astype(np.int64)
        for sort in (own, ~own):
            lo = np.full(b.n_vertices, 2)
            hi = np.full(b.n_vertices, -1)
            np.minimum.at(lo, vertex[sort], side[sort])
            np.maximum.at(hi, vertex[sort], side[sort])
            if sort is own:
                # one side only
                assert np.all((hi < 0) | (lo == hi)), name
                own_side = np.where(hi >= 0, hi, -1)
            else:
                # foreign tissue across the joint from the vertex's own
                across = (hi >= 0) & (own_side >= 0) & ((lo != own_side) | (hi != own_side))
        assert across.sum() > 100, name


def test_bind_pose_nearest_tissue_is_own_and_the_torso_stays(body, model):
    """In the bind pose every skin vertex's nearest tissue is its own (the frames' measure: fans
    as whole meshes, not their sheet lenses), so the film there keeps the rest skin: the torso
    moves by at most 5 mm. (With the lenses deciding, the rectus abdominis was foreign to the
    skin over the lower belly and the film dragged it 3 cm sideways into a ragged crease.)"""
    from muscletrace.skin.queries import FrameQuery

    values = model.rest.bind_values.copy()
    frame, mesh, _ = _skin(body, values, stats=False)
    pose = model.tissue.pose(model._muscle_vertices(frame), frame.node_rotations,
                             frame.node_translations)
    do, _, df, _ = FrameQuery(model.binding, model.tissue, pose)(model.rest.vertices)
    assert np.all(do <= df)
    v0 = model.rest.vertices
    torso = (np.abs(v0[:, 0]) < 0.17) & (v0[:, 1] > 0.8) & (v0[:, 1] < 1.5)
    moved = np.linalg.norm(mesh.vertices - v0, axis=1)
    assert moved[torso].max() < 0.005


# -- export -----------------------------------------------------------------------------------

def _export(argv):
    from muscletrace.cli import _Parser
    from muscletrace.commands import export

    parser = _Parser(prog="muscletrace")
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)
    export.register(sub)
    args = parser.parse_args(["export"] + [str(a) for a in argv])
    return args.func(args)


def test_export_writes_named_meshes(tmp_path, model):
    out = tmp_path / "out"
    assert _export([ELBOW, "-f", "11", "-o", out, "--skin-resolution", RES]) == 0
    skin = trimesh.load(out / "skin.0011.ply", process=False)
    assert len(skin.vertices) == len(model.rest.vertices) and skin.is_watertight
    assert (out / "biceps_brachii_r.0011.ply").exists() and (out / "humerus_r.0011.ply").exists()
    assert _export([ELBOW, "-f", "11", "-o", tmp_path / "g", "--format", "glb",
                    "--parts", "skin", "--skin-resolution", RES]) == 0
    scene = trimesh.load(tmp_path / "g" / "elbow_bend.0011.glb")
    assert list(scene.geometry) == ["skin"]


def test_export_user_errors(tmp_path):
    from muscletrace.errors import UserError

    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(UserError, match="not a folder"):
        _export([ELBOW, "-f", "1", "-o", f])
    with pytest.raises(UserError, match="unknown part"):
        _export([ELBOW, "-f", "1", "-o", tmp_path / "o", "--parts", "skin,hair"])
    with pytest.raises(SystemExit) as exc:
        _export([ELBOW, "-o", tmp_path / "o", "--format", "stl"])
    assert exc.value.code == 2


# -- slow: every bundled frame; the default resolution -------------------------------------------

@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="measured at the coarse resolution (every third frame): "
                   "elbow_bend has 5-12 crossing face pairs (the coarse thumb folding on "
                   "itself, and up to about 30° 2-5 pairs within the forearm's skin halfway "
                   "down it, which the cut of the own tissue at the elbows and knees brought; "
                   "6-53 with the elbow's crease before the cut), example_wave 0-43 (the raised arm's shoulder), knee_kick "
                   "61-302 (the chambered knee, the groin, the guard's elbow), nunchaku 7-126 "
                   "(the arm across the chest); 4229 in all (6428 before the cut, 10130 before "
                   "the creases' relaxation)")
@pytest.mark.parametrize("path", ALL_MOTIONS, ids=ALL_IDS)
def test_every_bundled_frame_clean(body, path):
    from muscletrace.frame import evaluate
    from muscletrace.motion import load_motion

    motion = load_motion(path)
    for f in motion.frames:
        frame = evaluate(motion, f, body=body)
        _, st = skin_for_frame(body, frame, motion.body.skin, resolution=RES)
        assert st["self_intersections"] == 0 and st["max_penetration"] <= 0.001


@pytest.mark.slow
@pytest.mark.parametrize("path", ALL_MOTIONS, ids=ALL_IDS)
def test_no_penetration_in_any_frame(body, path):
    """The skin of every frame of every bundled motion stays out of every muscle and bone mesh
    (coarse, every third frame: under 0.01 mm deep; before the last check against the exact
    meshes 241 vertices were more than 1 mm inside, the deepest 8.8 mm)."""
    from muscletrace.frame import evaluate
    from muscletrace.motion import load_motion

    motion = load_motion(path)
    for f in motion.frames:
        frame = evaluate(motion, f, body=body)
        _, st = skin_for_frame(body, frame, motion.body.skin, resolution=RES)
        assert st["max_penetration"] <= 0.001, f


@pytest.mark.slow
@pytest.mark.parametrize("path", ALL_MOTIONS, ids=ALL_IDS)
def test_every_bundled_frame(body, model, path):
    from muscletrace.frame import evaluate
    from muscletrace.motion import load_motion

    motion = load_motion(path)
    for f in motion.frames:
        frame = evaluate(motion, f, body=body)
        mesh, st = skin_for_frame(body, frame, motion.body.skin, resolution=RES, stats=False)
        assert st["watertight"] and np.array_equal(mesh.faces, model.rest.faces)
        assert st["energy"] < st["initial_energy"]


@pytest.mark.slow
def test_default_resolution_rest_skin(body):
    """The default rest skin: closed, genus 0, 30k-60k vertices, its face refined to about half
    the edge length of the body (measured 3.7 against 7.6 mm) and in relief: the nose 22 mm in
    front of the nasion, the eyes 3.2 mm behind the brow, the upper lip 6.9 mm in front of the
    skin below the lips."""
    from muscletrace.skin.film import SkinModel

    m = SkinModel.get(body, "default")
    assert 30000 <= len(m.rest.vertices) <= 60000 and is_closed_oriented(m.rest.faces)
    # genus 0 (V - E + F = 2): no tunnel through the pelvic outlet or the groin (there were two
    # before the pelvic-floor and groin fillers)
    assert len(m.rest.faces) == 2 * len(m.rest.vertices) - 4
    assert count_self_intersections(m.rest.vertices, m.rest.faces) == 0
    frame = body.frame(m.rest.bind_values)
    n = body.skeleton.node_index["head"]
    local = (m.rest.vertices - frame.node_translations[n]) @ frame.node_rotations[n]
    centre = local[m.rest.faces].mean(1)
    face = (centre[:, 2] > 0.06) & (np.abs(centre[:, 0]) < 0.05) & (np.abs(centre[:, 1]) < 0.08)
    edge = np.linalg.norm(m.rest.vertices[m.rest.faces[:, 0]] - m.rest.vertices[m.rest.faces[:, 1]],
                          axis=1)
    assert np.median(edge[face]) < 0.6 * np.median(edge[np.linalg.norm(centre, axis=1) > 0.3])
    z = _face_profile(body, m.rest)
    assert z["nose_tip"] - z["nasion"] > 0.015
    assert z["brow_r"] - max(z["eye_r"], z["eye_l"]) > 0.003
    assert z["upper_lip"] - z["below_lips"] > 0.005
    _, st = skin_for_frame(body, body.frame(_pose(body)), resolution="default")
    assert st["watertight"]



def _bone_exposure(frame, mesh, bone: str) -> tuple[float, float]:
    """Of a bone's vertices: the fraction more than 5 mm outside the skin ``mesh`` (anything
    with vertices and faces), and the most (m) any lies outside."""
    from muscletrace.skin.queries import RayParity, unsigned_distance

    pts = frame.bones[bone].vertices
    out = ~RayParity(mesh.vertices, mesh.faces).inside(pts)
    far = unsigned_distance(pts[out], [(mesh.vertices, mesh.faces)], limit=1.0)
    return float(np.count_nonzero(far > 0.005)) / len(pts), float(far.max(initial=0.0))


def test_forearm_twist_is_spread_along_the_forearm(body, model):
    """The skin's weight on the elbow and radioulnar nodes goes from all on the elbow node at the
    elbow to all on the radioulnar node at the wrist, growing along the forearm, and the
    weights still sum to 1."""
    sk = body.skeleton
    w, nodes = model.weights, model.weight_nodes
    assert np.allclose(w.sum(1), 1.0)
    for side in "rl":
        e, r = sk.node_index[f"elbow_{side}"], sk.node_index[f"radioulnar_{side}"]
        a, b = model.bind_translations[e], model.bind_translations[sk.node_index[f"wrist_{side}"]]
        we = np.where(nodes == e, w, 0.0).sum(1)
        wr = np.where(nodes == r, w, 0.0).sum(1)
        u = (model.rest.vertices - a) @ (b - a) / ((b - a) @ (b - a))
        both = (we + wr) > 0.5
        share = wr[both] / (we + wr)[both]
        assert np.all(share[u[both] <= 0.0] < 1e-9) and np.all(share[u[both] >= 1.0] > 1 - 1e-9)
        mid = both & (u > 0.0) & (u < 1.0)
        order = np.argsort(u[mid])
        assert np.all(np.diff((wr[mid] / (we + wr)[mid])[order]) >= -1e-9)


def test_coarse_rest_skin_has_hands_and_toes(body, model):
    """The coarse grid (2 cm) is coarser than a hand is thick; meshed dilated there and put back,
    the coarse rest skin still covers the hands and the toes: at most 15 % of a hand bone's
    vertices more than 5 mm outside it and none over 25 mm, the feet's within 1 cm (measured
    10 % and 17 mm, 5.3 mm; undilated the skin ended at the wrists, 90 mm short, and left the
    toes 23 mm out)."""
    frame = body.frame(model.rest.bind_values)
    for side in "rl":
        frac, worst = _bone_exposure(frame, model.rest, f"hand_{side}")
        assert frac < 0.15 and worst < 0.025
        _, worst = _bone_exposure(frame, model.rest, f"foot_{side}")
        assert worst < 0.01


def test_the_tissue_model_curls_the_hand_with_the_grip(body, model):
    """The skin's bone distances follow the phalanges on their finger nodes: in a closed fist
    every vertex of the posed hand bone lies on the bone surface the skin sees (to the grid)."""
    values = _pose(body, wrist_r__grip=1.0, wrist_l__grip=1.0)
    frame = body.frame(values)
    pose = model.tissue.pose(model._muscle_vertices(frame), frame.node_rotations,
                             frame.node_translations)
    sk = body.skeleton
    for side in "rl":
        pts = frame.bones[f"hand_{side}"].vertices
        pieces = body.bones[f"hand_{side}"].node_meshes()
        nodes = np.concatenate([np.full(len(m.vertices), sk.node_index[n]) for n, m in pieces])
        assert len(set(nodes.tolist())) == 15  # the wrist and 14 phalanges
        d, _ = model.tissue.bone_pairs(pose, pts, nodes)
        assert np.abs(d).max() < model.res.bone_spacing


@pytest.mark.slow
def test_default_resolution_supinated_forearm_keeps_its_skin(body):
    """The forearm turned 70° (elbow_bend's first frame): the twist spread along the forearm
    leaves at most 25 crossing face pairs in the skin (measured 15; 59 when the skin's weights
    split the forearm round its circumference, the radius's side turning and the ulna's not)."""
    values = _pose(body, shoulder_r__flexion=5, shoulder_r__abduction=8, shoulder_l__abduction=8,
                   elbow_r__pronation=-70, wrist_r__grip=1.0)
    _, st = skin_for_frame(body, body.frame(values), resolution="default", values=values)
    assert st["self_intersections"] <= 25


@pytest.mark.slow
def test_default_resolution_fist_is_covered(body):
    """At the default resolution the skin closes round the fist with the finger bones: at grip 1
    (elbow_bend's first frame) at most 5 % of the hand bone's vertices lie over 5 mm outside the
    skin, none over 20 mm (measured 2.6 % and 12 mm; 41 % and 47 mm when the skin's tissue model
    held the hand open on the wrist node)."""
    values = _pose(body, shoulder_r__flexion=5, shoulder_r__abduction=8,
                   elbow_r__pronation=-70, wrist_r__grip=1.0)
    frame = body.frame(values)
    mesh, _ = skin_for_frame(body, frame, resolution="default", values=values, stats=False)
    frac, worst = _bone_exposure(frame, mesh, "hand_r")
    assert frac < 0.05 and worst < 0.02


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="measured at the default resolution: the upper-arm girth "
                   "grows 14.5 mm (30.2 -> 31.7 cm) from 0° to 140° with k = 1.0 but only 3.8 mm "
                   "(38.7 -> 39.1 cm) with k = 1.5 (6.8 mm before the own tissue was cut at the "
                   "elbow and the contact held against all foreign tissue, 10.9 mm before that; "
                   "at the coarse resolution 15.1 vs 23.8 mm). At k = 1.5 the skin near that "
                   "section is pressed against the chest (2 vertices at 0°, 5 at 140°; none at "
                   "k = 1). Measured earlier: the skin keeps 4-10 mm from the muscles "
                   "all round that section; the muscles' convex hull there grows more with k "
                   "(21.8 vs 26.1 mm) but the triceps thins much more (its section's hull "
                   "perimeter 14.0 -> 12.3 cm at k = 1, 20.4 -> 15.9 cm at k = 1.5), and the "
                   "skin, smooth over only about 3 mm at the default weights, follows the sulci "
                   "between the heads rather than the hull")
def test_biceps_bulge_grows_more_with_k_at_the_default_resolution(body):
    from muscletrace.frame import evaluate
    from muscletrace.motion import load_motion

    grow = {}
    for k in ("1.0", "1.5"):
        motion = load_motion(ELBOW, overrides=[f"body.k={k}"])
        g = []
        for f in (1, 31):
            frame = evaluate(motion, f, body=body)
            mesh, _ = skin_for_frame(body, frame, motion.body.skin, stats=False)
            g.append(_arm_girth(body, frame, mesh))
        grow[k] = g[1] - g[0]
    assert grow["1.0"] > 0.005 and grow["1.5"] > grow["1.0"]
