"""Rotations for lesson 9: a rotation about an axis, and the best rotations of the ARAP local step.

:func:`rotation_about` is Rodrigues' formula (the handle's turn in the editing lesson).
:func:`best_rotations` solves the orthogonal Procrustes problem max_R tr(Rᵀ C_i) over the
rotations for a whole stack of covariances C_i; :class:`geolab.LaplacianEditor` calls it once
per local step, on one matrix per vertex.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..checks import as_float_array

if TYPE_CHECKING:
    from numpy.typing import ArrayLike, NDArray

__all__ = ["best_rotations", "rotation_about"]


def rotation_about(axis: ArrayLike, angle: float) -> NDArray[np.float64]:
    """The rotation matrix (3, 3) by ``angle`` radians about ``axis`` (Rodrigues' formula).

    With a = axis / ‖axis‖ and K the cross-product matrix of a (K x = a × x),

        R = I + sin(angle) K + (1 − cos(angle)) K²,

    which turns every point anticlockwise about a, seen from the tip of a.

    Parameters
    ----------
    axis : (3,) float array, nonzero
    angle : float, radians

    Returns
    -------
    R : (3, 3) float64 array, orthogonal with determinant 1

    Examples
    --------
    >>> import numpy as np
    >>> R = rotation_about([0.0, 0.0, 2.0], np.pi / 2)
    >>> np.round(R @ [1.0, 0.0, 0.0], 12).tolist()
    [0.0, 1.0, 0.0]
    """
    a = as_float_array(axis, "axis")
    if a.shape != (3,):
        raise ValueError(f"axis must be a 3-D vector, shape (3,), got shape {a.shape}")
    length = float(np.linalg.norm(a))
    if not length > 0.0:
        raise ValueError("axis must not be the zero vector: a rotation needs a direction")
    theta = as_float_array(angle, "angle")
    if theta.shape != ():
        raise ValueError(f"angle must be one number (radians), got shape {theta.shape}")
    a = a / length
    K = np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])
    return np.eye(3) + np.sin(float(theta)) * K + (1.0 - np.cos(float(theta))) * (K @ K)


_POLAR_BLOCK = 8192   # matrices per block: the nine rows and their temporaries stay in cache


def _polar_rotations(C, tol=1e-13, max_iter=40):
    """The orthogonal polar factors of a stack C (k, 3, 3), by Newton's iteration with scaling.

    X ← ½ (γ X + X⁻ᵀ / γ), γ = |det X|^(−1/3) (Higham 1986), with X⁻ᵀ = cof(X) / det X written
    out entry by entry, so that each step is a few dozen elementwise operations on arrays of
    length k. Returns (R, ok): ok marks the matrices with det C > 0 that converged; for them
    R equals U Vᵀ of the SVD C = U Σ Vᵀ. The stack is processed in blocks of ``_POLAR_BLOCK``
    matrices, the rows of the cofactors written into reused buffers: on 100,000 matrices this
    is about three times faster than one pass over arrays that do not fit in the cache.
    """
    k = C.shape[0]
    R = np.empty((k, 3, 3))
    ok = np.empty(k, dtype=bool)
    for start in range(0, k, _POLAR_BLOCK):
        block = slice(start, start + _POLAR_BLOCK)
        R[block], ok[block] = _polar_block(C[block], tol, max_iter)
    return R, ok


def _polar_block(C, tol, max_iter):
    X = C.reshape(-1, 9).T.copy()                  # the nine entries, each an array of length k
    norm = np.sqrt(np.einsum("ij,ij->j", X, X))
    a, b, c, d, e, f, g, h, i = X
    det0 = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g)
    ok = det0 > 1e-10 * norm ** 3                   # well-conditioned, no reflection
    converged = ~ok
    cof = np.empty_like(X)
    tmp = np.empty(X.shape[1])
    for step in range(max_iter):
        a, b, c, d, e, f, g, h, i = X
        for row, (p1, p2, m1, m2) in enumerate(((e, i, f, h), (f, g, d, i), (d, h, e, g),
                                                (c, h, b, i), (a, i, c, g), (b, g, a, h),
                                                (b, f, c, e), (c, d, a, f), (a, e, b, d))):
            np.multiply(p1, p2, out=cof[row])
            np.multiply(m1, m2, out=tmp)
            cof[row] -= tmp
        det = a * cof[0]
        det += b * cof[1]
        det += c * cof[2]
        det[~ok] = 1.0
        gamma = np.abs(det) ** (-1.0 / 3.0)
        cof *= 0.5 / (gamma * det)
        cof += (0.5 * gamma) * X                     # the new X: ½ (γ X + cof(X) / (γ det X))
        if step >= 3:            # (a rotation is a fixed point: the first steps go unchecked)
            np.subtract(cof, X, out=X)
            converged |= np.abs(X).max(axis=0) < tol
        X, cof = cof, X
        if step >= 3 and converged.all():
            break
    return X.T.reshape(-1, 3, 3), ok & converged


def best_rotations(C: ArrayLike) -> NDArray[np.float64]:
    """The rotations R_i maximising tr(R_iᵀ C_i), for a stack C of shape (k, 3, 3).

    With the SVD C_i = U_i Σ_i V_iᵀ the maximiser is R_i = U_i V_iᵀ, unless that has determinant
    −1 (a reflection); then the column of U_i belonging to the smallest singular value changes
    sign first (Sorkine & Alexa 2007, § 2.1; the orthogonal Procrustes problem). Where
    det C_i > 0, U_i V_iᵀ is the orthogonal polar factor of C_i, found for all such matrices at
    once by a vectorised Newton iteration (several times faster than LAPACK's SVD on many small
    matrices); the others (reflections, rank-deficient C_i) go to one batched ``np.linalg.svd``.

    Examples
    --------
    >>> import numpy as np
    >>> R = best_rotations(np.diag([1.0, 1.0, -1.0])[None])   # a reflection's best rotation
    >>> R[0].round(12).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    """
    C = np.asarray(C, dtype=float)
    R, ok = _polar_rotations(C)
    rest = np.flatnonzero(~ok)
    if rest.size:
        U, _, Vt = np.linalg.svd(C[rest])
        R_rest = U @ Vt
        flip = np.linalg.det(R_rest) < 0
        if np.any(flip):
            U[flip, :, 2] *= -1.0
            R_rest[flip] = U[flip] @ Vt[flip]
        R[rest] = R_rest
    return R
