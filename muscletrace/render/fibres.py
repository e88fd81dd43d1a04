"""Texture coordinates that carry a muscle's fibre direction into Mitsuba's shading frame.

Mitsuba derives a triangle's shading tangent ``s`` from ``dp/du``, the direction along which ``v``
stays constant; an anisotropic BSDF (the muscle's and tendon's ``anisotropic`` sheen) stretches its
highlight along ``s``. Fibres reflect like fine cylinders, whose highlight runs *across* them, so we
want ``s`` across the fibres, i.e. ``∇v`` along them: ``v`` is the fibre arclength potential, the
least-squares solution of ``v_j - v_i = f_ij · (p_j - p_i)`` over the mesh edges (a graph Poisson
problem whose matrix, ``DᵀD`` + a tiny diagonal, depends only on the fixed topology and is
factorised once). ``u`` only has to keep every triangle's UV map non-degenerate: a fixed
pseudo-random value per vertex. Solved per frame from that frame's positions and fibre field, so
a frame renders the same whatever sequence it belongs to.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


class FibreUV:
    """Per-topology solver: ``FibreUV(faces, n).texcoords(vertices, fibre) -> (n, 2) float32``."""

    def __init__(self, faces: np.ndarray, n_vertices: int):
        faces = np.asarray(faces, dtype=np.int64)
        edges = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
        edges = np.unique(np.sort(edges, axis=1), axis=0)
        self.edges = edges
        m = len(edges)
        rows = np.repeat(np.arange(m), 2)
        d = sp.csr_matrix((np.tile([-1.0, 1.0], m), (rows, edges.ravel())), shape=(m, n_vertices))
        self.dt = d.T.tocsr()
        laplacian = (d.T @ d + 1e-8 * sp.identity(n_vertices)).tocsc()
        self.solve = spla.factorized(laplacian)
        self.u = np.random.default_rng(0x5EED).random(n_vertices)

    def texcoords(self, vertices: np.ndarray, fibre: np.ndarray) -> np.ndarray:
        i, j = self.edges[:, 0], self.edges[:, 1]
        f = fibre[i] + fibre[j]
        f /= np.maximum(np.linalg.norm(f, axis=1, keepdims=True), 1e-12)
        target = np.einsum("ij,ij->i", f, vertices[j] - vertices[i])
        v = self.solve(self.dt @ target)
        return np.stack([self.u, v - v.mean()], axis=1).astype(np.float32)
