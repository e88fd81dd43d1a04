"""The nunchaku: one stick held in a hand, the other and the chain simulated under gravity.

Stick A is rigid in the named hand: its pose is the hand node's transform times a fixed grip
offset (the stick's axis runs through the fist closed by the ``grip`` DOF, the chain end out of
the thumb side). The chain and stick B are simulated with position-based dynamics in its
extended, sub-stepped form (XPBD: Macklin, Müller and Chentanez, "XPBD: Position-Based Simulation
of Compliant Constrained Dynamics", MIG 2016; Macklin et al., "Small Steps in Physics Simulation",
SCA 2019: many small substeps rather than many iterations per step):

- The chain is ``links`` rigid links between ``links + 1`` joint points; the first joint is stick
  A's ferrule (driven by the hand), the last is stick B's chain end. Each link is a hard
  (zero-compliance) distance constraint, so the chain does not stretch. The few hard constraints
  (links, stick length, stick midpoint) are projected together, each substep, by Newton steps on
  their mass-weighted linearisation solved directly (the "global" alternative to Gauss-Seidel
  sweeps, as in Goldenthal et al., "Efficient Simulation of Inextensible Cloth", SIGGRAPH 2007),
  which leaves no residual stretch whatever the mass ratio of the heavy stick and the light
  links.
- Stick B is a rigid rod of mass ``m`` and length ``L``, modelled by three particles (both ends,
  ``m/6`` each, and the centre, ``2m/3``), which gives the rod's true mass and transverse moment of
  inertia ``m L^2 / 12``; a hard length constraint and a hard midpoint constraint keep it straight.
  (Its spin about its own axis is not modelled: the stick is round.)
- Contacts: every chain joint (a sphere of the link's half width) and stick B (a capsule of the
  stick's radius) are kept outside the body's collision capsules (:mod:`muscletrace.body.capsules`,
  moving with the skeleton at every substep), outside stick A and above the floor, with Coulomb
  friction applied to the positional correction (Müller et al., "Detailed Rigid Body Simulation
  with Extended Position Based Dynamics", SCA 2020, section 3.5). Velocities are damped a little
  (air drag).

A catch (``catch: {frame, joint}`` in the prop) clamps stick B: at that frame it must
touch the catching body part (within :data:`CATCH_REACH` of a collision capsule riding the joint's
node, e.g. the upper arm for ``shoulder_r``), and from then on it rides rigidly with that part,
pressed against the body, while the chain stays simulated between the two sticks. The catch is
the animator's cue, like the ``grip`` DOF that holds stick A; the simulation refuses a catch the
stick does not reach.

The run starts from the motion's first frame with stick B hanging still below the hand, settles
for :data:`PREROLL_SECONDS` with the body held in that pose, then follows the motion. Everything is
numpy, deterministic for a given motion, and simulated once per motion (cached in memory and on
disk, :mod:`muscletrace.cache`, keyed by a hash of everything the result depends on), so any
frame can then be looked up alone, in this process or a later one.
"""

from __future__ import annotations

import hashlib
import logging
import time
from dataclasses import dataclass
from functools import cache
from importlib import resources
from pathlib import Path

import numpy as np

from ..body.capsules import Capsules, default_capsules, segment_closest, segment_distance
from ..body.skeleton import Skeleton, default_skeleton, mirror_points
from ..cache import cache_dir, load_cached, save_cached
from ..errors import UserError

log = logging.getLogger(__name__)

#: bump when the simulation changes, so cached tracks are recomputed
SIM_VERSION = 2
GRAVITY = np.array([0.0, -9.81, 0.0])
#: substeps per frame (at 24 fps: 0.65 ms)
SUBSTEPS = 64
#: seconds of settling in the first frame's pose before the motion starts
PREROLL_SECONDS = 1.0
#: velocity damping per second while the motion runs, and while settling
DAMPING = 0.08
PREROLL_DAMPING = 6.0
#: constraint error (m) at which the final projection of a substep stops iterating, and the most
#: Newton iterations it may take (one or two as a rule; a whip of the chain at 20+ m/s needs more)
PROJECTION_TOLERANCE = 2e-5
MAX_PROJECTIONS = 30
#: friction coefficients (static, dynamic) against the body, the floor and stick A
FRICTION = (0.6, 0.4)
#: how close (m) stick B must come to the catching body part's capsule for a catch to hold it
CATCH_REACH = 0.03
#: hardwood stick density (kg/m^3) and chain mass per metre (kg/m)
WOOD_DENSITY = 750.0
CHAIN_MASS_PER_METRE = 0.35
#: a chain link's wire radius relative to the stick radius, and the joints' contact radius
WIRE_FRACTION = 0.11
#: the fist around stick A, in the right wrist node's frame at zero pose: the grip centre (on the
#: stick's axis, relative to the wrist pivot) and the axis toward the chain end (thumb side)
GRIP_CENTRE = np.array([0.0229, -0.0723, 0.0])
GRIP_AXIS = np.array([-0.088, -0.446, 0.891])
#: how far stick A's far end sticks out below the little finger's side of the grip centre (m)
GRIP_FROM_FAR_END = 0.07


@dataclass(frozen=True)
class NunchakuSpec:
    """Geometry and masses of one nunchaku (metres, kilograms)."""

    hand: str = "right"
    stick_length: float = 0.30
    stick_radius: float = 0.0125
    chain_length: float = 0.10
    links: int = 8
    catch_frame: int | None = None  # stick B is clamped from this frame on
    catch_joint: str | None = None  # by the body part this joint moves

    @classmethod
    def from_prop(cls, prop) -> NunchakuSpec:
        catch = prop.catch
        return cls(hand=prop.hand, stick_length=prop.stick_length,
                   stick_radius=prop.stick_radius, chain_length=prop.chain_length,
                   catch_frame=catch.frame if catch else None,
                   catch_joint=catch.joint if catch else None)

    @property
    def hand_node(self) -> str:
        return "wrist_r" if self.hand == "right" else "wrist_l"

    @property
    def stick_mass(self) -> float:
        return WOOD_DENSITY * np.pi * self.stick_radius ** 2 * self.stick_length

    @property
    def wire(self) -> float:
        return WIRE_FRACTION * self.stick_radius

    @property
    def joint_radius(self) -> float:
        """Contact radius of a chain joint: half the link's outer width."""
        return 3.5 * self.wire

    @property
    def pitch(self) -> float:
        return self.chain_length / self.links

    def grip(self) -> tuple[np.ndarray, np.ndarray]:
        """Grip centre and unit axis (toward the chain end) in the hand node's frame."""
        centre, axis = GRIP_CENTRE.copy(), GRIP_AXIS / np.linalg.norm(GRIP_AXIS)
        if self.hand == "left":
            centre, axis = mirror_points(centre), mirror_points(axis)
        return centre, axis

    def stick_a_local(self) -> tuple[np.ndarray, np.ndarray]:
        """Stick A's chain end and far end in the hand node's frame."""
        centre, axis = self.grip()
        far = centre - axis * GRIP_FROM_FAR_END
        return far + axis * self.stick_length, far


@dataclass(frozen=True)
class NunchakuState:
    """Positions and velocities of the simulated points: chain joints 1..links (the last is stick
    B's chain end), then stick B's centre and far end."""

    x: np.ndarray  # (links + 2, 3)
    v: np.ndarray  # (links + 2, 3)


@dataclass(frozen=True)
class NunchakuTrack:
    """The simulated nunchaku at each frame of ``frames``.

    ``stick_a`` / ``stick_b``: (F, 2, 3) world end points, chain end first; ``chain``: (F, links + 1,
    3) chain joints from stick A's ferrule to stick B's; ``energy``: (F,) the free part's (chain and
    stick B) kinetic plus potential energy (J, height from the floor); ``stretch``: (F,) the largest
    relative stretch of any link at that frame; ``max_stretch``: the largest over every substep.
    """

    spec: NunchakuSpec
    frames: np.ndarray
    stick_a: np.ndarray
    stick_b: np.ndarray
    chain: np.ndarray
    energy: np.ndarray
    stretch: np.ndarray
    max_stretch: float
    seconds: float
    final: NunchakuState | None = None  # the state after the last frame (to continue from)

    def index(self, frame: int) -> int:
        i = int(np.searchsorted(self.frames, frame))
        if i >= len(self.frames) or self.frames[i] != frame:
            raise KeyError(f"frame {frame} was not simulated ({self.frames[0]}..{self.frames[-1]})")
        return i


# ------------------------------------------------------------------------------------------------
# the solver
# ------------------------------------------------------------------------------------------------

class _Solver:
    """Sub-stepped XPBD of the chain and stick B (see the module docstring).

    The state is one array of points: row 0 the anchor (stick A's ferrule, kinematic, inverse
    mass 0), rows 1..n the chain joints (row n is stick B's chain end), row n + 1 stick B's centre
    and row n + 2 its far end.
    """

    def __init__(self, spec: NunchakuSpec, floor_y: float = 0.0):
        self.spec = spec
        n = spec.links
        self.n = n
        m_chain = CHAIN_MASS_PER_METRE * spec.chain_length / n
        m = spec.stick_mass
        self.mass = np.concatenate([[np.inf], np.full(n - 1, m_chain),
                                    [m / 6 + 0.5 * m_chain, 2 * m / 3, m / 6]])
        self.w = 1.0 / self.mass  # 0 for the anchor
        self.radius = np.concatenate([[0.0], np.full(n, spec.joint_radius),
                                      [spec.stick_radius] * 2])
        self.floor = floor_y
        self.caught = False
        self.pitch = spec.pitch
        self.length = spec.stick_length
        # constraint Jacobian (links + 4 rows: links, stick length, stick midpoint x/y/z); the
        # midpoint rows are constant
        self._links_rows = np.arange(n)
        self._jac = np.zeros((n + 4, n + 3, 3))
        for i in range(3):
            self._jac[n + 1 + i, n + 1, i] = 1.0
            self._jac[n + 1 + i, n, i] = -0.5
            self._jac[n + 1 + i, n + 2, i] = -0.5

    def catch(self) -> None:
        """Make stick B kinematic (clamped by the body): its particles get no corrections."""
        self.caught = True
        self.w = self.w.copy()
        self.w[self.n:] = 0.0

    def energy(self, x: np.ndarray, v: np.ndarray) -> float:
        m = self.mass[1:]
        return float(0.5 * np.sum(m * np.einsum("ij,ij->i", v[1:], v[1:]))
                     + np.sum(m * -GRAVITY[1] * (x[1:, 1] - self.floor)))

    def stretch(self, x: np.ndarray) -> float:
        """The largest relative stretch of any link."""
        lengths = np.linalg.norm(np.diff(x[:self.n + 1], axis=0), axis=1)
        return float(np.max(lengths / self.pitch - 1.0))

    # -- constraints ----------------------------------------------------------------------------
    def _project(self, x: np.ndarray, iterations: int, tolerance: float = 0.0) -> None:
        """Project onto all hard constraints at once: the chain links, stick B's length and its
        midpoint. Each iteration is one Newton step on the linearised constraints, the
        mass-weighted (``J W J^T``) system solved directly; the chain is short, so the dense
        (links + 4)-square system costs less than many Gauss-Seidel sweeps and leaves no
        residual stretch, whatever the mass ratio of stick and links."""
        n = self.n
        m = n if self.caught else n + 4  # a caught stick B is kinematic: only the links remain
        jac = self._jac
        c = np.empty(n + 4)
        for _ in range(iterations):
            d = x[1:n + 1] - x[:n]
            length = np.sqrt(np.einsum("ij,ij->i", d, d))
            u = d / length[:, None]
            dr = x[n + 2] - x[n]
            lr = float(np.sqrt(dr @ dr))
            ur = dr / lr
            jac[self._links_rows, self._links_rows] = -u
            jac[self._links_rows, self._links_rows + 1] = u
            jac[n, n] = -ur
            jac[n, n + 2] = ur
            c[:n] = length - self.pitch
            c[n] = lr - self.length
            c[n + 1:] = x[n + 1] - 0.5 * (x[n] + x[n + 2])
            if tolerance and np.max(np.abs(c[:m])) < tolerance:
                return
            wj = jac[:m] * self.w[None, :, None]
            a = np.einsum("cpi,dpi->cd", wj, jac[:m])
            lam = np.linalg.solve(a, -c[:m])
            x += np.einsum("c,cpi->pi", lam, wj)

    def _joint_contacts(self, x, x0, cap_a, cap_b, cap_a0, cap_b0, radius) -> None:
        """Chain joints (spheres) against every capsule: the deepest contact of each joint, with
        friction relative to the capsule's own motion over the substep."""
        mu_s, mu_k = FRICTION
        rows = np.arange(1, self.n)
        p = x[rows]
        ab = cap_b - cap_a
        t = np.clip(np.einsum("jci,ci->jc", p[:, None] - cap_a[None], ab)
                    / np.maximum(np.einsum("ci,ci->c", ab, ab), 1e-12), 0.0, 1.0)
        q = cap_a[None] + t[..., None] * ab[None]
        diff = p[:, None] - q
        dist = np.sqrt(np.einsum("jci,jci->jc", diff, diff))
        depth = radius[None] + self.radius[rows, None] - dist
        c = np.argmax(depth, axis=1)
        j = np.flatnonzero(depth[np.arange(len(rows)), c] > 0)
        if not len(j):
            return
        c = c[j]
        dep = depth[j, c][:, None]
        normal = diff[j, c] / np.maximum(dist[j, c], 1e-12)[:, None]
        r = rows[j]
        x[r] += dep * normal
        surf0 = cap_a0[c] + t[j, c, None] * (cap_b0[c] - cap_a0[c])
        rel = (x[r] - x0[r]) - (q[j, c] - surf0)
        tangent = rel - np.einsum("ij,ij->i", rel, normal)[:, None] * normal
        tl = np.sqrt(np.einsum("ij,ij->i", tangent, tangent))[:, None]
        scale = np.where(tl < mu_s * dep, 1.0, np.minimum(mu_k * dep / np.maximum(tl, 1e-12), 1.0))
        x[r] -= scale * tangent

    def _rod_contacts(self, x, x0, cap_a, cap_b, cap_a0, cap_b0, radius, passes: int = 2) -> None:
        """Stick B (a capsule through its chain end and far end) against every capsule: the
        deepest contact, ``passes`` times; the correction and friction act on the rod's particles
        with the generalised inverse mass of the contact point."""
        mu_s, mu_k = FRICTION
        a, c, b = self.n, self.n + 1, self.n + 2
        for _ in range(passes):
            s, t, dist = segment_closest(x[a][None], x[b][None], cap_a, cap_b)
            depth = radius + self.radius[c] - dist
            k = int(np.argmax(depth))
            dep = float(depth[k])
            if dep <= 0:
                return
            sk, tk = float(s[k]), float(t[k])
            on_rod = x[a] + sk * (x[b] - x[a])
            on_cap = cap_a[k] + tk * (cap_b[k] - cap_a[k])
            normal = on_rod - on_cap
            nl = float(np.sqrt(normal @ normal))
            normal = normal / nl if nl > 1e-9 else np.array([0.0, 1.0, 0.0])
            # the contact point as a combination of two of the rod's three particles
            if sk < 0.5:
                idx, bw = np.array([a, c]), np.array([1 - 2 * sk, 2 * sk])
            else:
                idx, bw = np.array([c, b]), np.array([2 - 2 * sk, 2 * sk - 1])
            wb = self.w[idx] * bw
            wsum = float(wb @ bw)
            moved = bw @ (x[idx] - x0[idx]) + dep * normal
            x[idx] += (dep / wsum) * wb[:, None] * normal
            rel = moved - (on_cap - (cap_a0[k] + tk * (cap_b0[k] - cap_a0[k])))
            tangent = rel - (rel @ normal) * normal
            tl = float(np.sqrt(tangent @ tangent))
            if tl > 1e-12:
                cut = tangent if tl < mu_s * dep else tangent * min(mu_k * dep / tl, 1.0)
                x[idx] -= (1.0 / wsum) * wb[:, None] * cut

    def _floor(self, x: np.ndarray, x0: np.ndarray) -> None:
        mu_s, mu_k = FRICTION
        depth = self.floor + self.radius[1:] - x[1:, 1]
        depth[self.w[1:] == 0] = 0.0  # a caught stick B moves with the body
        hit = np.flatnonzero(depth > 0) + 1
        if len(hit):
            dep = depth[hit - 1][:, None]
            x[hit, 1] += dep[:, 0]
            rel = x[hit] - x0[hit]
            rel[:, 1] = 0.0
            tl = np.sqrt(np.einsum("ij,ij->i", rel, rel))[:, None]
            scale = np.where(tl < mu_s * dep, 1.0,
                             np.minimum(mu_k * dep / np.maximum(tl, 1e-12), 1.0))
            x[hit] -= scale * rel

    # -- stepping -------------------------------------------------------------------------------
    def step(self, x: np.ndarray, v: np.ndarray, dt: float, damping: float, anchor: np.ndarray,
             colliders: tuple, held: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """One substep from positions ``x`` and velocities ``v`` (rows as in the class doc; row 0
        is replaced by ``anchor``, and once stick B is caught its three rows by ``held``);
        returns the new positions and velocities."""
        cap_a, cap_b, cap_a0, cap_b0, radius = colliders
        v = v * np.exp(-damping * dt)
        v[1:] += GRAVITY * dt
        x0 = x
        x = x + v * dt
        x[0] = anchor
        if held is not None:
            x[self.n:] = held
        self._project(x, 2)
        self._joint_contacts(x, x0, cap_a, cap_b, cap_a0, cap_b0, radius)
        if not self.caught:
            self._rod_contacts(x, x0, cap_a, cap_b, cap_a0, cap_b0, radius)
        self._floor(x, x0)
        self._project(x, MAX_PROJECTIONS, tolerance=PROJECTION_TOLERANCE)
        v = (x - x0) / dt
        return x, v


# ------------------------------------------------------------------------------------------------
# driving the solver with a motion
# ------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class HandPath:
    """Kinematic inputs at every substep: stick A's end points, the body capsules, and the
    catching node's transform (when the prop has a catch)."""

    stick_a: np.ndarray  # (S, 2, 3) chain end, far end
    cap_a: np.ndarray  # (S, C, 3)
    cap_b: np.ndarray  # (S, C, 3)
    catch_rot: np.ndarray | None = None  # (S, 3, 3)
    catch_trans: np.ndarray | None = None  # (S, 3)


def hand_path(skeleton: Skeleton, capsules: Capsules, spec: NunchakuSpec,
              values: np.ndarray, chunk: int = 2048) -> HandPath:
    """Forward kinematics of channel values (S, C) -> stick A and capsules per substep."""
    node = skeleton.node_index[spec.hand_node]
    catcher = skeleton.node_index[spec.catch_joint] if spec.catch_joint else None
    chain_end, far_end = spec.stick_a_local()
    sticks, caps_a, caps_b, c_rot, c_trans = [], [], [], [], []
    for start in range(0, len(values), chunk):
        pose = skeleton.forward(values[start:start + chunk])
        rot, trans = pose.rotations[:, node], pose.translations[:, node]
        ends = np.stack([chain_end, far_end])
        sticks.append(np.einsum("sij,kj->ski", rot, ends) + trans[:, None])
        a, b = capsules.world(pose)
        caps_a.append(a)
        caps_b.append(b)
        if catcher is not None:
            c_rot.append(pose.rotations[:, catcher])
            c_trans.append(pose.translations[:, catcher])
    return HandPath(np.concatenate(sticks), np.concatenate(caps_a), np.concatenate(caps_b),
                    np.concatenate(c_rot) if c_rot else None,
                    np.concatenate(c_trans) if c_trans else None)


def straight_state(spec: NunchakuSpec, anchor: np.ndarray,
                   direction: np.ndarray) -> NunchakuState:
    """The chain and stick B in a straight line from ``anchor`` along the unit ``direction``, at
    rest."""
    direction = np.asarray(direction, float)
    joints = anchor + direction * spec.pitch * np.arange(1, spec.links + 1)[:, None]
    end = joints[-1]
    x = np.concatenate([joints, [end + direction * spec.stick_length / 2,
                                 end + direction * spec.stick_length]])
    return NunchakuState(x, np.zeros_like(x))


def hanging_state(spec: NunchakuSpec, anchor: np.ndarray) -> NunchakuState:
    """The chain and stick B hanging straight down from ``anchor``, at rest."""
    return straight_state(spec, anchor, np.array([0.0, -1.0, 0.0]))


class CatchMissed(Exception):
    """Stick B was too far from the catching body part at the catch."""

    def __init__(self, distance: float, capsule: str):
        super().__init__(f"stick B is {distance * 100:.1f} cm from {capsule}")
        self.distance = distance
        self.capsule = capsule


def run(spec: NunchakuSpec, path: HandPath, capsules: Capsules, substeps: int, fps: float,
        state: NunchakuState, damping: np.ndarray, floor_y: float = 0.0,
        exclude: tuple[int, ...] = (), measure_from: int = 0, catch_step: int | None = None,
        catch_capsules: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Integrate over the substeps of ``path`` (S + 1 samples: S substeps), recording every
    ``substeps``-th sample (sample 0 is the initial state).

    ``damping`` (S,) per-substep velocity damping (1/s); ``exclude``: capsules left out. From
    sample ``catch_step`` on, stick B rides with the catching node (``path.catch_rot`` /
    ``catch_trans``); at that sample it must lie within :data:`CATCH_REACH` of one of the
    ``catch_capsules``, or :class:`CatchMissed` is raised. Returns the recorded points (R,
    links + 3, 3) (row 0: the anchor), energies (R,), the largest link stretch at each record (R,)
    and over all substeps from ``measure_from`` on.
    """
    keep = np.setdiff1d(np.arange(len(capsules.names)), np.array(exclude, dtype=int))
    radius = np.concatenate([capsules.radius[keep], [spec.stick_radius]])
    solver = _Solver(spec, floor_y)
    dt = 1.0 / (fps * substeps)
    x = np.concatenate([path.stick_a[0, :1], state.x])
    v = np.concatenate([np.zeros((1, 3)), state.v])
    steps = len(path.stick_a) - 1
    n_rec = steps // substeps + 1
    rec_x = np.empty((n_rec,) + x.shape)
    rec_e = np.empty(n_rec)
    rec_s = np.empty(n_rec)
    rec_x[0], rec_e[0], rec_s[0] = x, solver.energy(x, v), solver.stretch(x)
    worst = rec_s[0] if measure_from == 0 else 0.0
    worst_step = 0
    # stick A as a collider: from its far end to just short of its ferrule, where the chain hangs
    short = 1.0 - 1.5 * spec.stick_radius / spec.stick_length
    tips = path.stick_a[:, 1] + short * (path.stick_a[:, 0] - path.stick_a[:, 1])
    col_a = np.concatenate([path.cap_a[:, keep], path.stick_a[:, 1:]], axis=1)
    col_b = np.concatenate([path.cap_b[:, keep], tips[:, None]], axis=1)
    held_local = None  # stick B's rows in the catching node's frame, once caught
    n = spec.links
    for k in range(steps + 1):
        if k == catch_step:
            _check_catch(x[n:], spec, path.cap_a[k, catch_capsules], path.cap_b[k, catch_capsules],
                         capsules.radius[catch_capsules],
                         [capsules.names[i] for i in catch_capsules])
            held_local = (x[n:] - path.catch_trans[k]) @ path.catch_rot[k]
            solver.catch()
        if k == steps:
            break
        held = (None if held_local is None
                else held_local @ path.catch_rot[k + 1].T + path.catch_trans[k + 1])
        x, v = solver.step(x, v, dt, float(damping[k]), path.stick_a[k + 1, 0],
                           (col_a[k + 1], col_b[k + 1], col_a[k], col_b[k], radius), held)
        stretch = solver.stretch(x)
        if stretch > worst and k >= measure_from:
            worst, worst_step = stretch, k
        if (k + 1) % substeps == 0:
            r = (k + 1) // substeps
            rec_x[r], rec_e[r], rec_s[r] = x, solver.energy(x, v), stretch
    return {"x": rec_x, "energy": rec_e, "stretch": rec_s, "max_stretch": float(worst),
            "worst_step": worst_step,
            "final": NunchakuState(x[1:].copy(), v[1:].copy())}


def _check_catch(rod: np.ndarray, spec: NunchakuSpec, cap_a: np.ndarray, cap_b: np.ndarray,
                 radius: np.ndarray, names: list[str]) -> None:
    """Raise :class:`CatchMissed` unless stick B (``rod``: chain end, centre, far end) is within
    :data:`CATCH_REACH` of one of the catching part's capsules."""
    gap = segment_distance(rod[None, 0], rod[None, 2], cap_a, cap_b) - radius - spec.stick_radius
    k = int(np.argmin(gap))
    if gap[k] > CATCH_REACH:
        raise CatchMissed(float(gap[k]), names[k])


def simulate(motion, body=None, prop: int = 0, frames: tuple[int, int] | None = None,
             initial: NunchakuState | None = None, preroll: float = PREROLL_SECONDS,
             substeps: int = SUBSTEPS) -> NunchakuTrack:
    """Simulate the ``prop``-th prop (a nunchaku) of ``motion`` over its frame range.

    Parameters
    ----------
    motion : muscletrace.motion.Motion
    body : muscletrace.frame.Body, optional
        Its skeleton drives the hand and the collision capsules (default body).
    frames : (first, last), optional
        Frame range to simulate (default: the motion's frames and keys).
    initial : NunchakuState, optional
        Start state at the first frame (default: hanging still, then ``preroll`` seconds of
        settling in the first frame's pose). A catch (see the module docstring) is applied when
        its frame lies in the simulated range.
    """
    skeleton = body.skeleton if body is not None else default_skeleton()
    capsules = default_capsules()
    spec = NunchakuSpec.from_prop(motion.props[prop])
    first, last = frames or frame_span(motion)
    t0 = time.perf_counter()
    n_pre = int(round(preroll * motion.fps)) * substeps if initial is None else 0
    main = np.linspace(first, last, (last - first) * substeps + 1)
    times = np.concatenate([np.full(n_pre, float(first)), main])
    values = motion.channel_values(times)
    path = hand_path(skeleton, capsules, spec, values)
    state = initial or hanging_state(spec, path.stick_a[0, 0])
    damping = np.where(np.arange(len(times) - 1) < n_pre, PREROLL_DAMPING, DAMPING)
    catch_step, catchers = None, None
    if spec.catch_frame is not None and first <= spec.catch_frame <= last:
        catch_step = n_pre + (spec.catch_frame - first) * substeps
        catchers = capsules.on_node(skeleton.node_index[spec.catch_joint])
    try:
        out = run(spec, path, capsules, substeps, motion.fps, state, damping, floor_y=0.0,
                  measure_from=n_pre, catch_step=catch_step, catch_capsules=catchers)
    except CatchMissed as missed:
        raise UserError(f"at frame {spec.catch_frame} stick B is {missed.distance * 100:.1f} cm "
                        f"from the body part of {spec.catch_joint} (capsule {missed.capsule}); a "
                        f"catch must be within {CATCH_REACH * 100:.0f} cm",
                        file=str(motion.path) if motion.path else None,
                        key=f"props[{prop}].nunchaku.catch") from None
    rec = out["x"][n_pre // substeps:]
    energy = out["energy"][n_pre // substeps:]
    stretch = out["stretch"][n_pre // substeps:]
    sticks_a = path.stick_a[n_pre::substeps]
    n = spec.links
    chain = rec[:, :n + 1]
    stick_b = np.stack([rec[:, n], rec[:, n + 2]], axis=1)
    seconds = time.perf_counter() - t0
    log.info("nunchaku simulated: frames %d-%d, %d substeps in %.2f s, chain stretch <= %.3f%% "
             "(at frame %.2f)", first, last, len(times) - 1, seconds,
             100 * float(out["max_stretch"]), first + (out["worst_step"] + 1 - n_pre) / substeps)
    return NunchakuTrack(spec, np.arange(first, last + 1), sticks_a, stick_b, chain, energy,
                         stretch, float(out["max_stretch"]), seconds, out["final"])


def frame_span(motion) -> tuple[int, int]:
    """First and last frame to simulate: the motion's frame range and its keys."""
    frames = list(motion.frames) + [k.frame for k in motion.keys]
    return int(min(frames)), int(max(frames))


# ------------------------------------------------------------------------------------------------
# the per-motion cache
# ------------------------------------------------------------------------------------------------

def motion_digest(motion, prop: int, frames: tuple[int, int], skeleton=None) -> str:
    """A hash of everything a simulation depends on: the motion's curves over the simulated range
    (so ``--set`` overrides count), the prop, the frame range, the solver version, the skeleton
    and the collision capsules."""
    first, last = frames
    h = hashlib.sha256()
    h.update(repr((SIM_VERSION, SUBSTEPS, PREROLL_SECONDS, motion.fps, first, last,
                   motion.props[prop], motion.interpolation, motion.keys)).encode())
    skeleton = skeleton or default_skeleton()
    h.update(np.ascontiguousarray(skeleton.pivots, np.float64).tobytes())
    h.update(_capsules_data())
    return h.hexdigest()


@cache
def _capsules_data() -> bytes:
    """The collision capsules' data file (read once: the digest is taken every frame)."""
    return resources.files("muscletrace.body").joinpath("data/capsules.yaml").read_bytes()


_CACHE: dict[tuple[str, str], NunchakuTrack] = {}


def track_for(motion, prop: int = 0, frame: int | None = None, body=None) -> NunchakuTrack:
    """The cached simulation of ``motion``'s ``prop``, covering ``frame`` (simulated on first
    use; a frame outside the motion's range extends the simulated range)."""
    first, last = frame_span(motion)
    if frame is not None:
        first, last = min(first, int(frame)), max(last, int(frame))
    skeleton = body.skeleton if body is not None else default_skeleton()
    digest = motion_digest(motion, prop, (first, last), skeleton)
    key = (str(motion.path.resolve()) if motion.path else "", digest)
    track = _CACHE.get(key)
    if track is None:
        path = cache_dir() / f"nunchaku-{digest[:24]}.npz"
        track = _load_track(path, NunchakuSpec.from_prop(motion.props[prop]))
        if track is None:
            track = simulate(motion, body, prop, frames=(first, last))
            _save_track(path, track)
        else:
            log.info("nunchaku simulation loaded from %s", path)
        _CACHE[key] = track
    return track


_TRACK_ARRAYS = ("frames", "stick_a", "stick_b", "chain", "energy", "stretch")


def _save_track(path: Path, track: NunchakuTrack) -> None:
    arrays = {k: getattr(track, k) for k in _TRACK_ARRAYS}
    arrays["max_stretch"] = np.array(track.max_stretch)
    arrays["seconds"] = np.array(track.seconds)
    if track.final is not None:
        arrays["final_x"], arrays["final_v"] = track.final.x, track.final.v
    save_cached(path, arrays)


def _load_track(path: Path, spec: NunchakuSpec) -> NunchakuTrack | None:
    data = load_cached(path)
    if data is None or any(k not in data for k in _TRACK_ARRAYS):
        return None
    final = NunchakuState(data["final_x"], data["final_v"]) if "final_x" in data else None
    return NunchakuTrack(spec, *(data[k] for k in _TRACK_ARRAYS), float(data["max_stretch"]),
                         float(data["seconds"]), final)


def clear_cache() -> None:
    _CACHE.clear()

